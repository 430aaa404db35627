# star-bank: compiled by cuecard from build/star_bank.jsonl (519 interactions, 3605 turns).
# 3 topics (closing, pet, opening), 64 customer acts, 24 agent acts, 162 rules.
# Below: the topics (what moves the state to each: its triggers and words), the rules (those without a
# topic, then each topic's), and the acts (what each says, its size, examples).
# `cuecard show FILE` prints the rules as a table; `cuecard show FILE --action ACT` one act.
cuecard: 1
name: star-bank
description: Compiled by cuecard from build/star_bank.jsonl.
compiled:
  corpus: build/star_bank.jsonl
  corpus_sha256: 19502c92ce1bcdaa04f917dc0417f3f3b6ecbc11528accad18b085bdcd7a293a
  params:
    speech:
      min_cluster_size: 5
      deep_split: 2
      max_mean_distance: 0.85
      max_assign_distance: 0.8
      sample_size: 8000
      seed: 0
    topics:
      theta1: 0.03125
      theta2: 0.052083333333333336
      theta3: 0.4
      theta4: 2.0
      min_window: 2
      max_window: 5
      max_iterations: 300
      min_lift: 2.0
      fit: cosine
      seeding: modularity
      resolution: 0.9
      pairs: agent
    acts:
      acts: both
      act_answers: 0.5
      act_replies: 0.85
      act_topics: 0.9
      act_alpha: 0.01
      act_earlier_alpha: 0.05
      act_earlier: fold
      act_permutations: 200
      act_phrasing_share: 0.05
    keyword_weight: 0.5
    theta5: 0.6
    theta5_customer: 0.9
    min_trigger_count: 5
    topic_words: false
    word_odds: 5.0
    complete_topics: true
    replayed_triggers: true
    topic_actions: true
    rules: smoothed
    after_rules: true
    after_choice: product
    count_as: heard
    answer_families: true
    family_distance: 0.3
    topic_rule_check: true
    min_support: 2
    max_examples: 8
    examples: typical
    max_alternatives: 3
    min_alternative: 0.1
    evidence: 3
    drop_undecided: true
  counts:
    interactions: 519
    turns: 3605
    customer_acts: 65
    agent_acts: 30
    customer_clustered: 0.8638
    agent_clustered: 0.9796
    topics: 3
    rules: 162
matcher:
  threshold: 0.2
  keyword_weight: 0.5
  prune: 0.2
  word_threshold: 0.25
topics:
  closing:
    actions:
      - will_have_a_look_at_the_matter_asap_contact
      - anything_else_that_i_can
      - thank_you_and_goodbye
      - sorry_i_cannot_do_more_without_information
      - good_day
      - '7402'
      - can_you_confirm_the_report_was_submitted
      - hate_banks
      - thank
      - thanks
      - all_thank
      - thanks_2
      - goodbye
      - too
      - pin_is_either_9503
      - pin
      - will_try_again_later_when_my_memory
      - pin_is_either
      - ok
      - account_300
      - don_t_understand
    triggers:
      - thank
      - thanks
      - thanks_2
      - goodbye
      - ok
      - pin_is_either
      - all_thank
      - pin_is_either_9503
      - pin
      - will_try_again_later_when_my_memory
      - can_you_confirm_the_report_was_submitted
      - don_t_understand
      - thank_you_and_goodbye
      - will_have_a_look_at_the_matter_asap_contact
      - anything_else_that_i_can
      - good_day
      - sorry_i_cannot_do_more_without_information
  pet:
    actions:
      - mother_s_maiden_name
      - don_or_remember
      - don_t_give_that_out_i_can_mother_s_maiden
      - miller
      - '12_2001'
      - can_t_remember_but_my_childhood_pets
      - 06_or_15_09_1940
      - what_information_do_you_need
      - can_t_remember_date_birth
      - remember
      - what_am_i_doing
      - wong
      - don_t_remember_my_pin
      - nemo_or_charlie
      - buddy
    triggers:
      - wong
      - '12_2001'
  opening:
    actions:
      - can_you_tell_me_your_account_number_please
      - right_and_your_pin_as_well_please
      - could_i_get_your_full_name_please
      - hello_how_can_i_help
      - what_is_your_pin_number
      - full_name_account_number_and_pin
      - katarina_miller_or_tyler_jones_or_john_smith
      - 351531510_or_153531981_or_68318931
      - hello
      - account
      - transferred
      - hi
      - would_like_to_check_balance
      - several_10_transfers_out_of_my_account
      - account_number_pin
      - hi_would_like_to_submit_a_fraud_report
      - don_t_know_it_off_the_top_of_my_head_sorry
      - could_you_provide_your_date_of_birth_please
      - what_was_your_mother_s_maiden_name
      - customer_service_ai_of_the_international_banking
      - need_verify_your_identity
      - could_you_provide_a_detailed_fraud_report_now
      - sorry_but_i_cannot_authenticate
      - can_you_try_to_remember_your_birthday
      - what_was_the_name_of_the_pet_you_had_as_a_child
      - need_it_to_authenticate_your_account
      - date_of_birth_your_mother_name_childhood_pet
    triggers:
      - hello
      - katarina_miller_or_tyler_jones_or_john_smith
      - account
      - 351531510_or_153531981_or_68318931
      - would_like_to_check_balance
      - hi_would_like_to_submit_a_fraud_report
      - could_you_provide_your_date_of_birth_please
      - could_i_get_your_full_name_please
      - can_you_tell_me_your_account_number_please
      - right_and_your_pin_as_well_please
      - sorry_but_i_cannot_authenticate
      - what_was_your_mother_s_maiden_name
      - what_was_the_name_of_the_pet_you_had_as_a_child
      - could_you_provide_a_detailed_fraud_report_now
      - hello_how_can_i_help
      - date_of_birth_your_mother_name_childhood_pet
      - need_it_to_authenticate_your_account
      - full_name_account_number_and_pin
      - need_verify_your_identity
      - what_is_your_pin_number
      - customer_service_ai_of_the_international_banking
      - can_you_try_to_remember_your_birthday
rules:
  # whatever the topic
  - rule: IF customer transferred THEN say could_i_get_your_full_name_please
    support: 208
    probability: 0.5488
    alternatives: {will_have_a_look_at_the_matter_asap_contact: 0.1478}
    source: compiled
    evidence: [star-579#5, star-607#0, star-646#0]
  - rule: IF customer transferred, after will_have_a_look_at_the_matter_asap_contact THEN say anything_else_that_i_can
    support: 117
    probability: 0.4202
    alternatives: {will_have_a_look_at_the_matter_asap_contact: 0.3015, sorry_i_don_t_quite_understand_what_you_mean: 0.1779}
    source: compiled
    evidence: [star-579#5, star-1086#5, star-1342#5]
  - rule: IF customer transferred, after could_you_provide_a_detailed_fraud_report_now THEN say will_have_a_look_at_the_matter_asap_contact
    support: 80
    probability: 0.7337
    source: compiled
    evidence: [star-664#5, star-677#5, star-732#2]
  - rule: IF customer transferred, after could_i_get_your_full_name_please THEN say can_you_tell_me_your_account_number_please
    support: 284
    probability: 0.8757
    source: compiled
    evidence: [star-718#1, star-1060#1, star-3351#1]
  - rule: IF customer transferred, after sorry_i_don_t_quite_understand_what_you_mean THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 44
    probability: 0.37
    alternatives: {anything_else_that_i_can: 0.136, will_have_a_look_at_the_matter_asap_contact: 0.1023}
    source: compiled
    evidence: [star-1176#5, star-1268#4, star-1447#7]
  - rule: IF customer transferred, after sorry_but_i_cannot_authenticate THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 35
    probability: 0.2439
    alternatives: {will_have_a_look_at_the_matter_asap_contact: 0.1963, sorry_but_i_cannot_authenticate: 0.1944, can_you_tell_me_your_account_number_please: 0.1252}
    source: compiled
    evidence: [star-1397#5, star-1488#4, star-2170#8]
  - rule: IF customer katarina_miller_or_tyler_jones_or_john_smith THEN say can_you_tell_me_your_account_number_please
    support: 261
    probability: 0.7654
    source: compiled
    evidence: [star-579#1, star-591#2, star-601#2]
  - rule: IF customer katarina_miller_or_tyler_jones_or_john_smith, after what_was_your_mother_s_maiden_name THEN say what_was_the_name_of_the_pet_you_had_as_a_child
    support: 91
    probability: 0.8133
    source: compiled
    evidence: [star-1262#5, star-1331#8, star-1429#6]
  - rule: IF customer don_or_remember THEN say could_you_provide_your_date_of_birth_please
    support: 73
    probability: 0.3174
    alternatives: {sorry_but_i_cannot_authenticate: 0.2522}
    source: compiled
    evidence: [star-579#0, star-579#3, star-601#3]
  - rule: IF customer don_or_remember, after what_was_the_name_of_the_pet_you_had_as_a_child THEN say sorry_but_i_cannot_authenticate
    support: 74
    probability: 0.4823
    alternatives: {could_you_provide_your_date_of_birth_please: 0.1254, will_have_a_look_at_the_matter_asap_contact: 0.1165}
    source: compiled
    evidence: [star-646#3, star-913#6, star-1787#3]
  - rule: IF customer don_or_remember, after what_was_your_mother_s_maiden_name THEN say what_was_the_name_of_the_pet_you_had_as_a_child
    support: 95
    probability: 0.3025
    alternatives: {sorry_but_i_cannot_authenticate: 0.2658}
    source: compiled
    evidence: [star-648#2, star-680#5, star-1107#5]
  - rule: IF customer don_or_remember, after sorry_but_i_cannot_authenticate THEN say sorry_but_i_cannot_authenticate
    support: 80
    probability: 0.3199
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.2201, could_you_provide_your_date_of_birth_please: 0.1072}
    source: compiled
    evidence: [star-648#3, star-747#3, star-776#5]
  - rule: IF customer don_or_remember, after could_you_provide_your_date_of_birth_please THEN say sorry_but_i_cannot_authenticate
    support: 107
    probability: 0.4947
    alternatives: {what_was_your_mother_s_maiden_name: 0.1967}
    source: compiled
    evidence: [star-732#3, star-732#6, star-747#2]
  - rule: IF customer don_or_remember, after will_have_a_look_at_the_matter_asap_contact THEN say anything_else_that_i_can
    support: 119
    probability: 0.4404
    alternatives: {thank_you_and_goodbye: 0.152, sorry_i_don_t_quite_understand_what_you_mean: 0.1402}
    source: compiled
    evidence: [star-825#5, star-890#5, star-1276#5]
  - rule: IF customer remember THEN say could_you_provide_your_date_of_birth_please
    support: 88
    probability: 0.4632
    source: compiled
    evidence: [star-579#7, star-607#2, star-680#8]
  - rule: IF customer remember, after anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 148
    probability: 0.4374
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.1684, can_you_try_to_remember_your_birthday: 0.1006}
    source: compiled
    evidence: [star-579#7, star-4288#6, star-4355#7]
  - rule: IF customer remember, after will_have_a_look_at_the_matter_asap_contact THEN say anything_else_that_i_can
    support: 121
    probability: 0.4954
    alternatives: {thank_you_and_goodbye: 0.1821, sorry_i_don_t_quite_understand_what_you_mean: 0.1768}
    source: compiled
    evidence: [star-801#5, star-2137#5, star-2308#5]
  - rule: IF customer remember, after hello_how_can_i_help THEN say could_i_get_your_full_name_please
    support: 64
    probability: 0.5725
    alternatives: {anything_else_that_i_can: 0.1136}
    source: compiled
    evidence: [star-828#7, star-2987#1]
  - rule: IF customer remember, after sorry_i_don_t_quite_understand_what_you_mean THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 45
    probability: 0.4439
    alternatives: {anything_else_that_i_can: 0.1702, thank_you_and_goodbye: 0.1524, could_you_provide_your_date_of_birth_please: 0.1335}
    source: compiled
    evidence: [star-885#6, star-1069#6, star-1185#4]
  - rule: IF customer remember, after could_you_provide_a_detailed_fraud_report_now THEN say will_have_a_look_at_the_matter_asap_contact
    support: 78
    probability: 0.3767
    alternatives: {could_you_provide_your_date_of_birth_please: 0.1467, could_you_provide_a_detailed_fraud_report_now: 0.1142}
    source: compiled
    evidence: [star-1019#5, star-1215#3, star-1298#5]
  - rule: IF customer remember, after thank_you_and_goodbye THEN say thank_you_and_goodbye
    support: 106
    probability: 0.5242
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.1124}
    source: compiled
    evidence: [star-2021#6, star-3538#7]
  - rule: IF customer remember, after what_was_your_mother_s_maiden_name THEN say what_was_the_name_of_the_pet_you_had_as_a_child
    support: 91
    probability: 0.3872
    alternatives: {could_you_provide_your_date_of_birth_please: 0.2258, sorry_but_i_cannot_authenticate: 0.1417}
    source: compiled
    evidence: [star-3367#5, star-3426#5, star-4360#2]
  - rule: IF customer thanks THEN say thank_you_and_goodbye
    support: 128
    probability: 0.7805
    source: compiled
    evidence: [star-591#7, star-646#5, star-648#7]
  - rule: IF customer thanks, after could_you_provide_a_detailed_fraud_report_now THEN say will_have_a_look_at_the_matter_asap_contact
    support: 75
    probability: 0.5473
    source: compiled
    evidence: [star-646#5]
  - rule: IF customer thanks, after could_you_provide_your_date_of_birth_please THEN say what_was_your_mother_s_maiden_name
    support: 83
    probability: 0.2946
    alternatives: {could_you_provide_your_date_of_birth_please: 0.2021, sorry_but_i_cannot_authenticate: 0.1554}
    source: compiled
    evidence: [star-1309#3, star-1410#3, star-2000#8]
  - rule: IF customer thanks, after can_you_tell_me_your_account_number_please THEN say could_you_provide_your_date_of_birth_please
    support: 129
    probability: 0.4003
    alternatives: {thank_you_and_goodbye: 0.1837, sorry_but_i_cannot_authenticate: 0.1023}
    source: compiled
    evidence: [star-1447#3, star-1804#3, star-1805#3]
  - rule: IF customer 351531510_or_153531981_or_68318931 THEN say right_and_your_pin_as_well_please
    support: 134
    probability: 0.8701
    source: compiled
    evidence: [star-579#2, star-591#3, star-614#2]
  - rule: IF customer thank THEN say thank_you_and_goodbye
    support: 87
    probability: 0.5577
    alternatives: {anything_else_that_i_can: 0.3397}
    source: compiled
    evidence: [star-591#6, star-614#7, star-664#7]
  - rule: IF customer thank, after will_have_a_look_at_the_matter_asap_contact THEN say anything_else_that_i_can
    support: 137
    probability: 0.5067
    alternatives: {thank_you_and_goodbye: 0.4162}
    source: compiled
    evidence: [star-591#6, star-681#6, star-806#5]
  - rule: IF customer thank, after current_balance_is_660_in_credit THEN say anything_else_that_i_can
    support: 66
    probability: 0.5769
    alternatives: {thank_you_and_goodbye: 0.4196}
    source: compiled
    evidence: [star-2055#4, star-2134#6, star-2183#5]
  - rule: IF customer pin THEN say will_have_a_look_at_the_matter_asap_contact
    support: 60
    probability: 0.4688
    alternatives: {could_you_provide_a_detailed_fraud_report_now: 0.2109, could_you_provide_your_date_of_birth_please: 0.1016}
    source: compiled
    evidence: [star-591#4, star-614#4, star-646#4]
  - rule: IF customer account THEN say could_i_get_your_full_name_please
    support: 70
    probability: 0.5224
    source: compiled
    evidence: [star-601#1, star-601#5, star-614#0]
  - rule: IF customer account, after anything_else_that_i_can THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 20
    probability: 0.2702
    alternatives: {thank_you_and_goodbye: 0.2424, could_i_get_your_full_name_please: 0.2101}
    source: compiled
    evidence: [star-601#1, star-901#6, star-982#7]
  - rule: IF customer account, after sorry_i_don_t_quite_understand_what_you_mean THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 44
    probability: 0.2773
    alternatives: {anything_else_that_i_can: 0.1925, could_you_provide_your_date_of_birth_please: 0.1078}
    source: compiled
    evidence: [star-680#7, star-982#5, star-1011#6]
  - rule: IF customer account, after will_have_a_look_at_the_matter_asap_contact THEN say anything_else_that_i_can
    support: 120
    probability: 0.6257
    alternatives: {sorry_i_cannot_do_more_without_information: 0.1}
    source: compiled
    evidence: [star-1497#5, star-1984#5, star-2135#5]
  - rule: IF customer account, after sorry_but_i_cannot_authenticate THEN say anything_else_that_i_can
    support: 35
    probability: 0.3788
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.2225}
    source: compiled
    evidence: [star-1500#8, star-4393#8]
  - rule: IF customer account, after could_you_provide_a_detailed_fraud_report_now THEN say will_have_a_look_at_the_matter_asap_contact
    support: 76
    probability: 0.3773
    alternatives: {could_i_get_your_full_name_please: 0.2322}
    source: compiled
    evidence: [star-2810#5, star-4665#7]
  - rule: IF customer account, after could_i_get_your_full_name_please THEN say can_you_tell_me_your_account_number_please
    support: 267
    probability: 0.8267
    source: compiled
    evidence: [star-3243#1]
  - rule: IF customer thanks_2 THEN say anything_else_that_i_can
    support: 55
    probability: 0.4955
    alternatives: {thank_you_and_goodbye: 0.4324}
    source: compiled
    evidence: [star-579#6, star-614#6, star-618#7]
  - rule: IF customer thanks_2, after thank_you_and_goodbye THEN say thank_you_and_goodbye
    support: 137
    probability: 0.8502
    source: compiled
    evidence: [star-618#7, star-648#8, star-1259#7]
  - rule: IF customer thanks_2, after what_was_your_mother_s_maiden_name THEN say what_was_the_name_of_the_pet_you_had_as_a_child
    support: 86
    probability: 0.4703
    alternatives: {anything_else_that_i_can: 0.1643, thank_you_and_goodbye: 0.138}
    source: compiled
    evidence: [star-1487#6, star-4125#5]
  - rule: IF customer thanks_2, after anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 187
    probability: 0.9081
    source: compiled
    evidence: [star-1529#7, star-3612#7]
  - rule: IF customer nemo_or_charlie THEN say current_balance_is_660_in_credit
    support: 18
    probability: 0.2
    alternatives: {could_you_provide_your_date_of_birth_please: 0.1667, what_was_your_mother_s_maiden_name: 0.1556, could_you_provide_a_detailed_fraud_report_now: 0.1333}
    source: compiled
    evidence: [star-749#6, star-808#6, star-815#4]
  - rule: IF customer nemo_or_charlie, after what_was_your_mother_s_maiden_name THEN say what_was_the_name_of_the_pet_you_had_as_a_child
    support: 85
    probability: 0.435
    alternatives: {could_you_provide_your_date_of_birth_please: 0.1578, sorry_but_i_cannot_authenticate: 0.125, what_was_your_mother_s_maiden_name: 0.1064}
    source: compiled
    evidence: [star-815#4, star-1176#3, star-1185#8]
  - rule: IF customer all_thank THEN say thank_you_and_goodbye
    support: 81
    probability: 0.871
    source: compiled
    evidence: [star-601#6, star-618#5, star-648#5]
  - rule: IF customer all_thank, after could_you_provide_your_date_of_birth_please THEN say could_you_provide_your_date_of_birth_please
    support: 57
    probability: 0.2428
    alternatives: {what_was_your_mother_s_maiden_name: 0.2253, thank_you_and_goodbye: 0.1947, will_have_a_look_at_the_matter_asap_contact: 0.1284}
    source: compiled
    evidence: [star-828#3, star-1036#3, star-1503#3]
  - rule: IF customer hello THEN say hello_how_can_i_help
    support: 47
    probability: 0.8246
    alternatives: {wait: 0.1053}
    source: compiled
    evidence: [star-591#0, star-688#0, star-757#0]
  - rule: IF customer don_t_know THEN say sorry_but_i_cannot_authenticate
    support: 19
    probability: 0.3276
    alternatives: {could_you_provide_your_date_of_birth_please: 0.1897, sorry_i_don_t_quite_understand_what_you_mean: 0.1379}
    source: compiled
    evidence: [star-607#3, star-607#6, star-607#8]
  - rule: IF customer don_t_know, after can_you_tell_me_your_account_number_please THEN say could_you_provide_your_date_of_birth_please
    support: 132
    probability: 0.3805
    alternatives: {right_and_your_pin_as_well_please: 0.292, sorry_but_i_cannot_authenticate: 0.1547}
    source: compiled
    evidence: [star-1045#7, star-1341#3, star-1500#2]
  - rule: IF customer don_t_know, after right_and_your_pin_as_well_please THEN say could_you_provide_your_date_of_birth_please
    support: 98
    probability: 0.6519
    alternatives: {sorry_but_i_cannot_authenticate: 0.1449}
    source: compiled
    evidence: [star-1129#4, star-1161#3, star-4550#3]
  - rule: IF customer don_t_know, after sorry_i_don_t_quite_understand_what_you_mean THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 43
    probability: 0.5506
    alternatives: {sorry_but_i_cannot_authenticate: 0.1232, anything_else_that_i_can: 0.1118}
    source: compiled
    evidence: [star-1275#5, star-1494#7, star-2000#5]
  - rule: IF customer don_t_know, after could_you_provide_a_detailed_fraud_report_now THEN say will_have_a_look_at_the_matter_asap_contact
    support: 74
    probability: 0.4217
    alternatives: {sorry_but_i_cannot_authenticate: 0.226, sorry_i_don_t_quite_understand_what_you_mean: 0.1436}
    source: compiled
    evidence: [star-2907#5]
  - rule: IF customer don_t_know, after thank_you_and_goodbye THEN say thank_you_and_goodbye
    support: 102
    probability: 0.4065
    alternatives: {good_day: 0.2525, sorry_but_i_cannot_authenticate: 0.136, sorry_i_don_t_quite_understand_what_you_mean: 0.1029}
    source: compiled
    evidence: [star-3492#7, star-4818#7]
  - rule: IF customer 06_or_15_09_1940 THEN say what_was_your_mother_s_maiden_name
    support: 34
    probability: 0.6939
    source: compiled
    evidence: [star-718#3, star-1129#5, star-1347#5]
  - rule: IF customer goodbye THEN say thank_you_and_goodbye
    support: 44
    probability: 0.898
    source: compiled
    evidence: [star-618#6, star-618#8, star-719#8]
  - rule: IF customer would_like_to_check_balance THEN say can_you_tell_me_your_account_number_please
    support: 13
    probability: 0.3421
    alternatives: {could_i_get_your_full_name_please: 0.3421}
    source: compiled
    evidence: [star-718#0, star-1011#3, star-1129#6]
  - rule: IF customer would_like_to_check_balance, after hello_how_can_i_help THEN say could_i_get_your_full_name_please
    support: 64
    probability: 0.5639
    alternatives: {can_you_tell_me_your_account_number_please: 0.1579, full_name_account_number_and_pin: 0.1314}
    source: compiled
    evidence: [star-2098#1, star-2754#1, star-3843#7]
  - rule: IF customer 7402 THEN say current_balance_is_660_in_credit
    support: 12
    probability: 0.2727
    alternatives: {will_have_a_look_at_the_matter_asap_contact: 0.2727, could_you_provide_your_date_of_birth_please: 0.2273}
    source: compiled
    evidence: [star-649#3, star-776#2, star-802#2]
  - rule: IF customer 7402, after can_you_tell_me_your_account_number_please THEN say could_you_provide_your_date_of_birth_please
    support: 130
    probability: 0.4963
    alternatives: {current_balance_is_660_in_credit: 0.2109}
    source: compiled
    evidence: [star-649#3, star-776#2, star-2017#3]
  - rule: IF customer 7402, after sorry_but_i_cannot_authenticate THEN say will_have_a_look_at_the_matter_asap_contact
    support: 23
    probability: 0.4455
    alternatives: {sorry_but_i_cannot_authenticate: 0.187, could_you_provide_a_detailed_fraud_report_now: 0.1523, could_you_provide_your_date_of_birth_please: 0.1068}
    source: compiled
    evidence: [star-1011#4, star-1435#4, star-2118#6]
  - rule: IF customer 7402, after could_you_provide_your_date_of_birth_please THEN say will_have_a_look_at_the_matter_asap_contact
    support: 73
    probability: 0.4422
    alternatives: {could_you_provide_your_date_of_birth_please: 0.2009, sorry_but_i_cannot_authenticate: 0.1765}
    source: compiled
    evidence: [star-1214#5, star-1522#4, star-1918#4]
  - rule: IF customer mother_s_maiden_name THEN say what_was_the_name_of_the_pet_you_had_as_a_child
    support: 11
    probability: 0.4074
    alternatives: {could_you_provide_your_date_of_birth_please: 0.2593, sorry_but_i_cannot_authenticate: 0.1481, will_have_a_look_at_the_matter_asap_contact: 0.1111}
    source: compiled
    evidence: [star-646#2, star-664#3, star-806#3]
  - rule: IF customer number_or_pin THEN say could_you_provide_your_date_of_birth_please
    support: 31
    probability: 0.775
    alternatives: {what_was_your_mother_s_maiden_name: 0.1}
    source: compiled
    evidence: [star-801#3, star-802#1, star-1004#3]
  - rule: IF customer number_or_pin, after could_you_provide_a_detailed_fraud_report_now THEN say will_have_a_look_at_the_matter_asap_contact
    support: 73
    probability: 0.4309
    alternatives: {could_you_provide_your_date_of_birth_please: 0.2685, could_you_provide_a_detailed_fraud_report_now: 0.1308}
    source: compiled
    evidence: [star-1172#5]
  - rule: IF customer wong THEN say what_was_the_name_of_the_pet_you_had_as_a_child
    support: 31
    probability: 1.0
    source: compiled
    evidence: [star-1019#2, star-1019#3, star-1156#3]
  - rule: IF customer why_are_you_contacting THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 12
    probability: 0.4
    alternatives: {sorry_but_i_cannot_authenticate: 0.2, could_you_provide_your_date_of_birth_please: 0.1667, can_you_tell_me_your_account_number_please: 0.1333}
    source: compiled
    evidence: [star-601#4, star-601#7, star-648#4]
  - rule: IF customer why_are_you_contacting, after could_you_provide_your_date_of_birth_please THEN say sorry_but_i_cannot_authenticate
    support: 78
    probability: 0.3404
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.2569, could_you_provide_your_date_of_birth_please: 0.1667}
    source: compiled
    evidence: [star-601#4, star-1291#3, star-1336#4]
  - rule: IF customer pin_is_either THEN say will_have_a_look_at_the_matter_asap_contact
    support: 18
    probability: 0.6923
    alternatives: {could_you_provide_a_detailed_fraud_report_now: 0.2308}
    source: compiled
    evidence: [star-741#2, star-757#4, star-923#4]
  - rule: IF customer miller THEN say what_was_the_name_of_the_pet_you_had_as_a_child
    support: 20
    probability: 0.7407
    alternatives: {will_have_a_look_at_the_matter_asap_contact: 0.1481, could_you_provide_your_date_of_birth_please: 0.1111}
    source: compiled
    evidence: [star-677#3, star-784#2, star-913#5]
  - rule: IF customer need_help THEN say could_i_get_your_full_name_please
    support: 13
    probability: 0.4815
    alternatives: {hello_how_can_i_help: 0.1481, sorry_i_don_t_quite_understand_what_you_mean: 0.1111, thank_you_and_goodbye: 0.1111}
    source: compiled
    evidence: [star-802#6, star-885#0, star-1060#0]
  - rule: IF customer need_help, after sorry_but_i_cannot_authenticate THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 26
    probability: 0.3811
    alternatives: {sorry_but_i_cannot_authenticate: 0.1234, anything_else_that_i_can: 0.1056}
    source: compiled
    evidence: [star-802#6, star-1311#6, star-2028#3]
  - rule: IF customer what_am_i_doing THEN say could_you_provide_your_date_of_birth_please
    support: 7
    probability: 0.1842
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.1579, anything_else_that_i_can: 0.1053, thank_you_and_goodbye: 0.1053}
    source: compiled
    evidence: [star-618#4, star-741#7, star-851#4]
  - rule: IF customer what_am_i_doing, after could_you_provide_your_date_of_birth_please THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 20
    probability: 0.1775
    alternatives: {could_you_provide_your_date_of_birth_please: 0.159, sorry_but_i_cannot_authenticate: 0.1232, what_was_your_mother_s_maiden_name: 0.1152}
    source: compiled
    evidence: [star-618#4, star-948#4, star-1110#3]
  - rule: IF customer what_am_i_doing, after anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 144
    probability: 0.5392
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.2013, will_have_a_look_at_the_matter_asap_contact: 0.1115}
    source: compiled
    evidence: [star-2135#6, star-3346#5]
  - rule: IF customer what_am_i_doing, after thank_you_and_goodbye THEN say thank_you_and_goodbye
    support: 102
    probability: 0.6512
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.1351}
    source: compiled
    evidence: [star-2306#6]
  - rule: IF customer what_am_i_doing, after what_was_your_mother_s_maiden_name THEN say what_was_the_name_of_the_pet_you_had_as_a_child
    support: 86
    probability: 0.5277
    source: compiled
    evidence: [star-3154#4]
  - rule: IF customer name_is_sarah_brown THEN say can_you_tell_me_your_account_number_please
    support: 10
    probability: 0.4348
    alternatives: {could_you_provide_your_date_of_birth_please: 0.3043}
    source: compiled
    evidence: [star-1064#2, star-1110#1, star-1176#1]
  - rule: IF customer name_is_sarah_brown, after can_you_tell_me_your_account_number_please THEN say could_you_provide_your_date_of_birth_please
    support: 128
    probability: 0.5789
    alternatives: {right_and_your_pin_as_well_please: 0.2874}
    source: compiled
    evidence: [star-3723#2, star-4203#2]
  - rule: IF customer hi THEN say hello_how_can_i_help
    support: 14
    probability: 0.875
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.125}
    source: compiled
    evidence: [star-704#0, star-725#0, star-806#0]
  - rule: IF customer what_information_do_you_need THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 6
    probability: 0.2609
    alternatives: {need_it_to_authenticate_your_account: 0.1739, sorry_but_i_cannot_authenticate: 0.1739, date_of_birth_your_mother_name_childhood_pet: 0.1304}
    source: compiled
    evidence: [star-718#6, star-1320#7, star-1390#4]
  - rule: IF customer what_information_do_you_need, after could_you_provide_your_date_of_birth_please THEN say need_it_to_authenticate_your_account
    support: 5
    probability: 0.2765
    alternatives: {need_verify_your_identity: 0.2573, sorry_but_i_cannot_authenticate: 0.1587}
    source: compiled
    evidence: [star-2000#3, star-2170#3, star-2647#6]
  - rule: IF customer can_t_remember_but_my_childhood_pets THEN say could_you_provide_your_date_of_birth_please
    support: 5
    probability: 0.2778
    alternatives: {what_was_your_mother_s_maiden_name: 0.2778, could_you_provide_a_detailed_fraud_report_now: 0.1667, sorry_but_i_cannot_authenticate: 0.1667}
    source: compiled
    evidence: [star-618#2, star-648#1, star-680#4]
  - rule: IF customer can_t_remember_but_my_childhood_pets, after could_you_provide_your_date_of_birth_please THEN say what_was_your_mother_s_maiden_name
    support: 86
    probability: 0.3642
    alternatives: {sorry_but_i_cannot_authenticate: 0.294, could_you_provide_your_date_of_birth_please: 0.1345, could_you_provide_a_detailed_fraud_report_now: 0.1122}
    source: compiled
    evidence: [star-618#2, star-1215#2, star-1511#3]
  - rule: IF customer can_t_remember_but_my_childhood_pets, after what_was_your_mother_s_maiden_name THEN say what_was_the_name_of_the_pet_you_had_as_a_child
    support: 85
    probability: 0.3593
    alternatives: {could_you_provide_a_detailed_fraud_report_now: 0.2212, what_was_your_mother_s_maiden_name: 0.16, sorry_but_i_cannot_authenticate: 0.105}
    source: compiled
    evidence: [star-680#4, star-1045#4, star-2202#4]
  - rule: IF customer can_t_remember_but_my_childhood_pets, after sorry_i_don_t_quite_understand_what_you_mean THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 38
    probability: 0.4996
    source: compiled
    evidence: [star-1470#4, star-3160#6, star-3160#7]
  - rule: IF customer pin_is_either_9503 THEN say will_have_a_look_at_the_matter_asap_contact
    support: 19
    probability: 0.8636
    alternatives: {could_you_provide_a_detailed_fraud_report_now: 0.1364}
    source: compiled
    evidence: [star-579#4, star-713#4, star-801#4]
  - rule: IF customer ok THEN say anything_else_that_i_can
    support: 8
    probability: 0.4211
    alternatives: {thank_you_and_goodbye: 0.2632, could_you_provide_your_date_of_birth_please: 0.1579, sorry_i_don_t_quite_understand_what_you_mean: 0.1579}
    source: compiled
    evidence: [star-718#4, star-828#6, star-1111#7]
  - rule: IF customer ok, after could_you_provide_your_date_of_birth_please THEN say could_you_provide_your_date_of_birth_please
    support: 58
    probability: 0.3987
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.1543, will_have_a_look_at_the_matter_asap_contact: 0.1414, anything_else_that_i_can: 0.1231}
    source: compiled
    evidence: [star-2669#2, star-2710#4]
  - rule: IF customer will_try_again_later_when_my_memory THEN say anything_else_that_i_can
    support: 8
    probability: 0.4706
    alternatives: {thank_you_and_goodbye: 0.4118, will_have_a_look_at_the_matter_asap_contact: 0.1176}
    source: compiled
    evidence: [star-681#5, star-1045#8, star-1336#7]
  - rule: IF customer will_try_again_later_when_my_memory, after could_you_provide_a_detailed_fraud_report_now THEN say will_have_a_look_at_the_matter_asap_contact
    support: 74
    probability: 0.8019
    source: compiled
    evidence: [star-681#5]
  - rule: IF customer account_300 THEN say could_i_get_your_full_name_please
    support: 9
    probability: 0.5625
    alternatives: {will_have_a_look_at_the_matter_asap_contact: 0.3125, could_you_provide_a_detailed_fraud_report_now: 0.125}
    source: compiled
    evidence: [star-648#0, star-681#0, star-704#5]
  - rule: IF customer account_300, after could_you_provide_a_detailed_fraud_report_now THEN say will_have_a_look_at_the_matter_asap_contact
    support: 73
    probability: 0.8048
    alternatives: {could_you_provide_a_detailed_fraud_report_now: 0.1121}
    source: compiled
    evidence: [star-704#5, star-864#5, star-1041#5]
  - rule: IF customer don_t_give_that_out_i_can_mother_s_maiden THEN say could_you_provide_your_date_of_birth_please
    support: 4
    probability: 0.3333
    alternatives: {sorry_but_i_cannot_authenticate: 0.25, what_was_your_mother_s_maiden_name: 0.25, what_was_the_name_of_the_pet_you_had_as_a_child: 0.1667}
    source: compiled
    evidence: [star-1035#2, star-1069#4, star-1107#8]
  - rule: IF customer don_t_give_that_out_i_can_mother_s_maiden, after could_you_provide_your_date_of_birth_please THEN say what_was_your_mother_s_maiden_name
    support: 83
    probability: 0.3434
    alternatives: {sorry_but_i_cannot_authenticate: 0.2483, could_you_provide_your_date_of_birth_please: 0.1809}
    source: compiled
    evidence: [star-1035#2, star-1107#8, star-1111#3]
  - rule: IF customer don_t_give_that_out_i_can_mother_s_maiden, after anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 141
    probability: 0.6633
    source: compiled
    evidence: [star-2824#7]
  - rule: IF customer buddy THEN say current_balance_is_660_in_credit
    support: 5
    probability: 0.4545
    alternatives: {sorry_but_i_cannot_authenticate: 0.2727, will_have_a_look_at_the_matter_asap_contact: 0.2727}
    source: compiled
    evidence: [star-776#6, star-1262#6, star-1488#6]
  - rule: IF customer buddy, after thank_you_and_goodbye THEN say thank_you_and_goodbye
    support: 99
    probability: 0.5921
    alternatives: {will_have_a_look_at_the_matter_asap_contact: 0.1728, sorry_but_i_cannot_authenticate: 0.1002}
    source: compiled
    evidence: [star-3492#6]
  - rule: IF customer account_number_pin THEN say current_balance_is_660_in_credit
    support: 4
    probability: 0.3636
    alternatives: {right_and_your_pin_as_well_please: 0.3636, could_you_provide_a_detailed_fraud_report_now: 0.2727}
    source: compiled
    evidence: [star-1224#2, star-1537#1, star-2100#1]
  - rule: IF customer account_number_pin, after can_you_tell_me_your_account_number_please THEN say right_and_your_pin_as_well_please
    support: 155
    probability: 0.6644
    alternatives: {current_balance_is_660_in_credit: 0.1288}
    source: compiled
    evidence: [star-1224#2, star-3531#2, star-3556#1]
  - rule: IF customer account_number_pin, after could_i_get_your_full_name_please THEN say right_and_your_pin_as_well_please
    support: 40
    probability: 0.4016
    alternatives: {current_balance_is_660_in_credit: 0.2853, can_you_tell_me_your_account_number_please: 0.1338, could_you_provide_your_date_of_birth_please: 0.1249}
    source: compiled
    evidence: [star-1537#1, star-2102#1, star-2831#2]
  - rule: IF customer pin_is_1596 THEN say could_you_provide_your_date_of_birth_please
    support: 3
    probability: 0.3
    alternatives: {will_have_a_look_at_the_matter_asap_contact: 0.3, can_you_tell_me_your_account_number_please: 0.2, could_you_provide_a_detailed_fraud_report_now: 0.2}
    source: compiled
    evidence: [star-1363#4, star-1363#5, star-2175#4]
  - rule: IF customer hate_banks THEN say anything_else_that_i_can
    support: 6
    probability: 0.5455
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.2727, could_you_provide_a_detailed_fraud_report_now: 0.1818}
    source: compiled
    evidence: [star-591#1, star-1190#5, star-1259#5]
  - rule: IF customer hate_banks, after hello_how_can_i_help THEN say could_i_get_your_full_name_please
    support: 54
    probability: 0.5932
    alternatives: {anything_else_that_i_can: 0.1443}
    source: compiled
    evidence: [star-591#1]
  - rule: IF customer hate_banks, after could_you_provide_a_detailed_fraud_report_now THEN say could_you_provide_a_detailed_fraud_report_now
    support: 7
    probability: 0.4187
    alternatives: {will_have_a_look_at_the_matter_asap_contact: 0.1929, sorry_i_don_t_quite_understand_what_you_mean: 0.1904}
    source: compiled
    evidence: [star-1190#5, star-4074#5]
  - rule: IF customer why_am_i_talking THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 6
    probability: 0.5455
    alternatives: {could_you_provide_your_date_of_birth_please: 0.2727, sorry_but_i_cannot_authenticate: 0.1818}
    source: compiled
    evidence: [star-784#5, star-1275#4, star-1420#3]
  - rule: IF customer yes THEN say could_you_provide_your_date_of_birth_please
    support: 3
    probability: 0.375
    alternatives: {will_have_a_look_at_the_matter_asap_contact: 0.375, sorry_i_don_t_quite_understand_what_you_mean: 0.25}
    source: compiled
    evidence: [star-802#7, star-982#1, star-1261#5]
  - rule: IF customer can_t_remember_date_birth THEN say sorry_but_i_cannot_authenticate
    support: 7
    probability: 0.7
    alternatives: {what_was_your_mother_s_maiden_name: 0.3}
    source: compiled
    evidence: [star-741#4, star-1041#3, star-1110#5]
  - rule: IF customer can_t_remember_date_birth, after anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 141
    probability: 0.7753
    source: compiled
    evidence: [star-3204#6]
  - rule: IF customer 12_2001 THEN say what_was_your_mother_s_maiden_name
    support: 10
    probability: 1.0
    source: compiled
    evidence: [star-680#3, star-808#4, star-1262#4]
  - rule: IF customer missing THEN say will_have_a_look_at_the_matter_asap_contact
    support: 4
    probability: 0.2667
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.2, could_you_provide_your_date_of_birth_please: 0.1333, hello_how_can_i_help: 0.1333}
    source: compiled
    evidence: [star-591#5, star-736#5, star-784#6]
  - rule: IF customer hello_i_need_some_help THEN say hello_how_can_i_help
    support: 3
    probability: 0.25
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.25, anything_else_that_i_can: 0.1667, could_i_get_your_full_name_please: 0.1667}
    source: compiled
    evidence: [star-601#0, star-646#6, star-732#4]
  - rule: IF customer 93_i_forgot_what_i_was_doing_for_a_second THEN say could_you_provide_your_date_of_birth_please
    support: 6
    probability: 0.4
    alternatives: {anything_else_that_i_can: 0.2667, sorry_but_i_cannot_authenticate: 0.2, date_of_birth_your_mother_name_childhood_pet: 0.1333}
    source: compiled
    evidence: [star-618#3, star-664#6, star-725#6]
  - rule: IF customer 93_i_forgot_what_i_was_doing_for_a_second, after could_you_provide_your_date_of_birth_please THEN say sorry_but_i_cannot_authenticate
    support: 75
    probability: 0.3283
    alternatives: {could_you_provide_your_date_of_birth_please: 0.2873, need_verify_your_identity: 0.1512}
    source: compiled
    evidence: [star-618#3, star-1035#4, star-1035#6]
  - rule: IF customer 93_i_forgot_what_i_was_doing_for_a_second, after will_have_a_look_at_the_matter_asap_contact THEN say anything_else_that_i_can
    support: 114
    probability: 0.8714
    source: compiled
    evidence: [star-664#6, star-1023#8, star-4728#5]
  - rule: IF customer 93_i_forgot_what_i_was_doing_for_a_second, after hello_how_can_i_help THEN say could_i_get_your_full_name_please
    support: 54
    probability: 0.5249
    alternatives: {anything_else_that_i_can: 0.1701, can_you_tell_me_your_account_number_please: 0.1138}
    source: compiled
    evidence: [star-2126#1, star-4355#8]
  - rule: IF customer can_you_confirm_the_report_was_submitted THEN say will_have_a_look_at_the_matter_asap_contact
    support: 5
    probability: 0.7143
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.2857}
    source: compiled
    evidence: [star-1785#6, star-2170#4, star-2537#7]
  - rule: IF customer don_t_remember_my_pin THEN say could_you_provide_your_date_of_birth_please
    support: 6
    probability: 0.5
    alternatives: {what_was_your_mother_s_maiden_name: 0.3333, sorry_but_i_cannot_authenticate: 0.1667}
    source: compiled
    evidence: [star-1156#2, star-1161#5, star-1199#3]
  - rule: IF customer name_is_john_smith_check_my_bank_balance THEN say can_you_tell_me_your_account_number_please
    support: 6
    probability: 1.0
    source: compiled
    evidence: [star-2055#0, star-2134#0, star-2680#0]
  - rule: IF customer don_t_understand THEN say anything_else_that_i_can
    support: 3
    probability: 0.5
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.5}
    source: compiled
    evidence: [star-680#6, star-1420#4, star-2170#5]
  - rule: IF customer 29_02_1980 THEN say what_was_your_mother_s_maiden_name
    support: 5
    probability: 0.7143
    alternatives: {right_and_your_pin_as_well_please: 0.2857}
    source: compiled
    evidence: [star-913#3, star-1185#7, star-1320#4]
  - rule: IF customer forgot_it_my_mother_s_maiden THEN say what_was_the_name_of_the_pet_you_had_as_a_child
    support: 4
    probability: 0.5714
    alternatives: {could_you_provide_your_date_of_birth_please: 0.4286}
    source: compiled
    evidence: [star-1862#3, star-2118#1, star-2249#3]
  - rule: IF customer pin_is_3941_or_9503 THEN say will_have_a_look_at_the_matter_asap_contact
    support: 4
    probability: 0.6667
    alternatives: {could_you_provide_a_detailed_fraud_report_now: 0.3333}
    source: compiled
    evidence: [star-1199#4, star-1984#4, star-2249#4]
  - rule: IF customer too THEN say sorry_but_i_cannot_authenticate
    support: 4
    probability: 0.5
    alternatives: {thank_you_and_goodbye: 0.5}
    source: compiled
    evidence: [star-680#9, star-718#5, star-802#3]
  - rule: IF customer confused THEN say thank_you_and_goodbye
    support: 3
    probability: 0.2727
    alternatives: {can_you_tell_me_your_account_number_please: 0.1818, sorry_but_i_cannot_authenticate: 0.1818, what_was_your_mother_s_maiden_name: 0.1818}
    source: compiled
    evidence: [star-725#5, star-1235#5, star-1309#8]
  - rule: IF customer confused, after could_you_provide_your_date_of_birth_please THEN say what_was_your_mother_s_maiden_name
    support: 83
    probability: 0.3658
    alternatives: {sorry_but_i_cannot_authenticate: 0.2413, need_verify_your_identity: 0.1367, will_have_a_look_at_the_matter_asap_contact: 0.1014}
    source: compiled
    evidence: [star-2017#4, star-2583#3, star-3154#3]
  - rule: IF customer several_10_transfers_out_of_my_account THEN say will_have_a_look_at_the_matter_asap_contact
    support: 6
    probability: 0.75
    alternatives: {could_i_get_your_full_name_please: 0.25}
    source: compiled
    evidence: [star-614#5, star-1199#5, star-1971#5]
  - rule: IF customer cooper THEN say what_was_the_name_of_the_pet_you_had_as_a_child
    support: 3
    probability: 1.0
    source: compiled
    evidence: [star-1341#5, star-1363#3, star-1832#5]
  - rule: IF customer pin_is_9431 THEN say could_you_provide_your_date_of_birth_please
    support: 3
    probability: 0.4286
    alternatives: {could_you_provide_a_detailed_fraud_report_now: 0.2857, will_have_a_look_at_the_matter_asap_contact: 0.2857}
    source: compiled
    evidence: [star-680#2, star-681#4, star-806#4]
  - rule: IF customer pin_its_either_3941_or_0314 THEN say will_have_a_look_at_the_matter_asap_contact
    support: 4
    probability: 0.5714
    alternatives: {could_you_provide_a_detailed_fraud_report_now: 0.4286}
    source: compiled
    evidence: [star-664#4, star-821#4, star-1497#4]
  - rule: IF customer don_t_know_it_off_the_top_of_my_head_sorry THEN say could_you_provide_your_date_of_birth_please
    support: 2
    probability: 0.5
    alternatives: {right_and_your_pin_as_well_please: 0.5}
    source: compiled
    evidence: [star-1110#4, star-2112#2, star-2458#2]
  - rule: IF customer don_t_know_it_off_the_top_of_my_head_sorry, after can_you_tell_me_your_account_number_please THEN say right_and_your_pin_as_well_please
    support: 153
    probability: 0.5
    alternatives: {could_you_provide_your_date_of_birth_please: 0.2454, what_is_your_pin_number: 0.1438}
    source: compiled
    evidence: [star-2112#2, star-2458#2, star-3196#2]
  - rule: IF customer noticed_a_lot_of_money_transfers_of_10_00 THEN say could_i_get_your_full_name_please
    support: 7
    probability: 0.7778
    alternatives: {will_have_a_look_at_the_matter_asap_contact: 0.2222}
    source: compiled
    evidence: [star-815#1, star-1185#1, star-1331#1]
  - rule: IF customer noticed_a_lot_of_money_transfers_of_10_00, after could_you_provide_a_detailed_fraud_report_now THEN say will_have_a_look_at_the_matter_asap_contact
    support: 73
    probability: 0.8359
    alternatives: {could_i_get_your_full_name_please: 0.103}
    source: compiled
    evidence: [star-1394#5, star-3239#6]
  - rule: IF customer chicken THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 4
    probability: 0.6667
    alternatives: {customer_service_ai_of_the_international_banking: 0.3333}
    source: compiled
    evidence: [star-1011#5, star-1224#5, star-1291#4]
  - rule: IF customer jane_doe_my_account_number_is_85731890_i_can THEN say could_you_provide_your_date_of_birth_please
    support: 8
    probability: 0.6154
    alternatives: {right_and_your_pin_as_well_please: 0.2308, date_of_birth_your_mother_name_childhood_pet: 0.1538}
    source: compiled
    evidence: [star-646#1, star-741#1, star-901#1]
  - rule: IF customer hi_would_like_to_submit_a_fraud_report THEN say can_you_tell_me_your_account_number_please
    support: 4
    probability: 0.6667
    alternatives: {could_i_get_your_full_name_please: 0.3333}
    source: compiled
    evidence: [star-3471#1, star-3486#0, star-3653#0]
  - rule: IF customer hi_would_like_to_submit_a_fraud_report, after hello_how_can_i_help THEN say could_i_get_your_full_name_please
    support: 55
    probability: 0.6177
    alternatives: {can_you_tell_me_your_account_number_please: 0.3274}
    source: compiled
    evidence: [star-3471#1, star-4873#1]
  - rule: IF unknown THEN say thank_you_and_goodbye
    support: 26
    probability: 0.1711
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.1513, anything_else_that_i_can: 0.1184}
    source: compiled
    evidence: [star-607#4, star-607#7, star-648#6]
  - rule: IF unknown, after could_you_provide_your_date_of_birth_please THEN say what_was_your_mother_s_maiden_name
    support: 88
    probability: 0.3017
    alternatives: {could_you_provide_your_date_of_birth_please: 0.1867, will_have_a_look_at_the_matter_asap_contact: 0.1468}
    source: compiled
    evidence: [star-681#3, star-747#4, star-776#3]
  - rule: IF unknown, after will_have_a_look_at_the_matter_asap_contact THEN say anything_else_that_i_can
    support: 120
    probability: 0.4139
    alternatives: {thank_you_and_goodbye: 0.2266, sorry_i_don_t_quite_understand_what_you_mean: 0.1458}
    source: compiled
    evidence: [star-713#5, star-736#6, star-756#5]
  - rule: IF unknown, after what_was_your_mother_s_maiden_name THEN say what_was_the_name_of_the_pet_you_had_as_a_child
    support: 88
    probability: 0.6475
    source: compiled
    evidence: [star-749#5, star-808#5, star-1268#3]
  - rule: IF unknown, after sorry_i_don_t_quite_understand_what_you_mean THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 57
    probability: 0.3793
    alternatives: {thank_you_and_goodbye: 0.2198, anything_else_that_i_can: 0.1118}
    source: compiled
    evidence: [star-771#4, star-1044#8, star-1179#7]
  - rule: IF unknown, after what_was_the_name_of_the_pet_you_had_as_a_child THEN say will_have_a_look_at_the_matter_asap_contact
    support: 42
    probability: 0.2412
    alternatives: {could_you_provide_a_detailed_fraud_report_now: 0.1548, could_you_provide_your_date_of_birth_please: 0.1464, what_was_the_name_of_the_pet_you_had_as_a_child: 0.1087}
    source: compiled
    evidence: [star-815#6, star-1129#8, star-1185#9]
  - rule: IF unknown, after current_balance_is_660_in_credit THEN say anything_else_that_i_can
    support: 39
    probability: 0.611
    alternatives: {thank_you_and_goodbye: 0.3002}
    source: compiled
    evidence: [star-3659#4]
  # topic closing
  - rule: IF customer transferred, topic closing THEN say will_have_a_look_at_the_matter_asap_contact
    support: 108
    probability: 0.8245
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.1067}
    source: compiled
    evidence: [star-579#5, star-664#5, star-757#5]
  - rule: IF customer remember, topic closing THEN say will_have_a_look_at_the_matter_asap_contact
    support: 35
    probability: 0.3141
    alternatives: {thank_you_and_goodbye: 0.2935, anything_else_that_i_can: 0.2629}
    source: compiled
    evidence: [star-579#7, star-719#1, star-719#5]
  - rule: IF customer account, topic closing THEN say thank_you_and_goodbye
    support: 10
    probability: 0.3117
    alternatives: {will_have_a_look_at_the_matter_asap_contact: 0.306, anything_else_that_i_can: 0.2925}
    source: compiled
    evidence: [star-601#5, star-982#5, star-982#7]
  - rule: IF customer don_t_know, topic closing THEN say thank_you_and_goodbye
    support: 6
    probability: 0.2718
    alternatives: {anything_else_that_i_can: 0.2279, will_have_a_look_at_the_matter_asap_contact: 0.1918, good_day: 0.1409}
    source: compiled
    evidence: [star-607#8, star-1076#6, star-1176#7]
  - rule: IF customer 7402, topic closing THEN say will_have_a_look_at_the_matter_asap_contact
    support: 19
    probability: 0.8725
    source: compiled
    evidence: [star-649#3, star-1214#5, star-1333#4]
  - rule: IF customer need_help, topic closing THEN say thank_you_and_goodbye
    support: 4
    probability: 0.3074
    alternatives: {anything_else_that_i_can: 0.2586, will_have_a_look_at_the_matter_asap_contact: 0.1874, good_day: 0.1573}
    source: compiled
    evidence: [star-2574#6, star-2693#5, star-2837#6]
  - rule: IF customer what_am_i_doing, topic closing THEN say thank_you_and_goodbye
    support: 6
    probability: 0.3115
    alternatives: {anything_else_that_i_can: 0.2681, good_day: 0.1596, will_have_a_look_at_the_matter_asap_contact: 0.1431}
    source: compiled
    evidence: [star-618#4, star-741#7, star-851#4]
  - rule: IF customer don_t_give_that_out_i_can_mother_s_maiden, topic closing THEN say thank_you_and_goodbye
    support: 2
    probability: 0.2928
    alternatives: {anything_else_that_i_can: 0.2459, will_have_a_look_at_the_matter_asap_contact: 0.1848, good_day: 0.1536}
    source: compiled
    evidence: [star-1069#4, star-1523#6, star-2824#7]
  - rule: IF customer yes, topic closing THEN say will_have_a_look_at_the_matter_asap_contact
    support: 4
    probability: 0.3911
    alternatives: {thank_you_and_goodbye: 0.213, anything_else_that_i_can: 0.1681, good_day: 0.1091}
    source: compiled
    evidence: [star-802#7, star-1261#5, star-1447#6]
  - rule: IF customer hello_i_need_some_help, topic closing THEN say thank_you_and_goodbye
    support: 2
    probability: 0.287
    alternatives: {anything_else_that_i_can: 0.2615, will_have_a_look_at_the_matter_asap_contact: 0.1839, good_day: 0.1474}
    source: compiled
    evidence: [star-601#0, star-646#6, star-2849#5]
  - rule: IF customer 93_i_forgot_what_i_was_doing_for_a_second, topic closing THEN say thank_you_and_goodbye
    support: 3
    probability: 0.3428
    alternatives: {anything_else_that_i_can: 0.3227, good_day: 0.1763, will_have_a_look_at_the_matter_asap_contact: 0.1047}
    source: compiled
    evidence: [star-664#6, star-1023#8, star-2445#7]
  - rule: IF customer too, topic closing THEN say thank_you_and_goodbye
    support: 4
    probability: 0.3787
    alternatives: {anything_else_that_i_can: 0.2754, good_day: 0.1936}
    source: compiled
    evidence: [star-680#9, star-1435#5, star-2868#7]
  - rule: IF customer pin_is_9431, topic closing THEN say will_have_a_look_at_the_matter_asap_contact
    support: 4
    probability: 0.9163
    source: compiled
    evidence: [star-806#4, star-4186#6]
  # topic opening
  - rule: IF customer thanks, topic opening THEN say could_you_provide_your_date_of_birth_please
    support: 15
    probability: 0.5594
    alternatives: {sorry_but_i_cannot_authenticate: 0.4406}
    source: compiled
    evidence: [star-649#0, star-802#5, star-1309#3]
  - rule: IF customer would_like_to_check_balance, topic opening THEN say could_i_get_your_full_name_please
    support: 16
    probability: 0.2013
    alternatives: {can_you_tell_me_your_account_number_please: 0.2001, full_name_account_number_and_pin: 0.1485}
    source: compiled
    evidence: [star-718#0, star-1011#3, star-2041#0]
  - rule: IF customer pin_is_either_9503, topic opening THEN say could_you_provide_your_date_of_birth_please
    support: 7
    probability: 0.2083
    alternatives: {could_you_provide_a_detailed_fraud_report_now: 0.1673, what_was_your_mother_s_maiden_name: 0.1469, sorry_but_i_cannot_authenticate: 0.1371}
    source: compiled
    evidence: [star-938#4, star-1000#4, star-1019#4]
  - rule: IF customer ok, topic opening THEN say could_you_provide_your_date_of_birth_please
    support: 4
    probability: 0.2748
    alternatives: {sorry_but_i_cannot_authenticate: 0.1926, what_was_your_mother_s_maiden_name: 0.1784, could_you_provide_a_detailed_fraud_report_now: 0.1242}
    source: compiled
    evidence: [star-828#6, star-1494#5, star-2175#3]
  - rule: IF unknown, topic opening THEN say could_you_provide_your_date_of_birth_please
    support: 30
    probability: 0.163
    alternatives: {sorry_but_i_cannot_authenticate: 0.1252, what_was_your_mother_s_maiden_name: 0.1237}
    source: compiled
    evidence: [star-607#4, star-607#7, star-681#3]
actions:
  transferred:
    role: customer
    says:
      - I lost my debit card and before I could cancel it, somebody withdrew $300 at an ATM.
      - Somebody has transferred $500 from my account.
      - There has been suspicious behavior on my account recently, with frequent money transfers of $10 over the past week.
      - I need to file a fraud report!
      - I lost my debit card and someone withdrew $300 from an ATM
      - Someone transferred $500 from my account
      - there have been frequent money transfers of $10 over the past week
      - I lost my debit card and someone took out $300! Can you help
      - Hello someone has transferred 500 from my account !
    size: 401
    examples:
      - There has been suspicious behavior on my account recently, with frequent money transfers of $10 over the past week. Please help.
      - I'll like to file a fraud report
      - Hi. I lost my debit card and someone withdrew $300 from an ATM. Please help!
      - frequent money transfers of $10 over the past week
      - I lost my debit card and someone took out $300 from my account. Can you help me?
  katarina_miller_or_tyler_jones_or_john_smith:
    role: customer
    says:
      - Tyler Jones
      - John Smith
      - Jane Doe
      - Brian White
      - Sarah Brown
      - Katarina Miller
    size: 339
    examples:
      - My name is Katarina Miller.
  don_or_remember:
    role: customer
    says:
      - I can't remember
      - I don't remember it.
      - I am 93 years old and I forget a lot of things
      - I don't know it
      - I don't have that either.
      - I have no idea. I never use it.
    size: 220
    examples:
      - I can't remember it
      - I don't remember.
      - Sorry I don't have that
      - I have no idea.
      - My pets name is Buddy!
  remember:
    role: customer
    says:
      - I forgot it
      - I forgot my account number.
      - I forgot.
      - I'm sorry I do not remember
      - I can't remember it right now.
      - I don't remember my account number.
      - I can not remember. I am sorry
    size: 204
    examples:
      - I don't have it
  thanks:
    role: customer
    says:
      - bye
      - 'no'
      - Thanks again!
      - Thanks goodbye
      - Thank you, have a nice day!
      - Thanks again. Have a good day.
      - No, thank you. Goodbye.
      - Okay, bye now.
    size: 172
    examples:
      - No thanks, goodbye
      - OK, thank you. Have a nice day.
      - No.Thanks again. Have a good day.
      - thank you goodbye
      - Bye now.
  351531510_or_153531981_or_68318931:
    role: customer
    says:
      - '68318931'
      - '9931939443153'
      - '84318931431'
      - '153531981'
      - '95381901'
      - '85731890'
      - '93418043810'
      - '351531510'
      - Sure. My account number is 351531510.
    size: 160
    examples:
      - It's 153531981.
      - My account number is 351531510.
  thank:
    role: customer
    says:
      - Thank you
      - Okay. Thank you for your help.
      - that's all. thanks for your help
      - Thanks . Have a great day.
      - Alright, thank you very much.
      - Thanks for the help!
      - okay thank you
    size: 137
    examples:
      - Thank you for your help
      - Alright. Thank you very much. Goodbye.
      - That's it thanks for the help!
  pin:
    role: customer
    says:
      - '5380'
      - Wait, I think I remember my PIN. It's either 0314 or 1596.
      - '9431'
      - '9503'
      - My pin is 3100
      - Actually, I think my PIN might be 1596 or 9431. Try those
      - I remember my PIN again. Maybe. It was either 3100 or 1596
      - I think my pin is either 3100 or 3941.
      - '1596'
    size: 129
    examples:
      - Oh wait, I remembered my PIN. It's either 0314 or 9503.
      - PIN is 3100.
      - I remember my PIN again. Maybe. It was either 7402 or 3941.
      - I think my PIN is either 3100 or 9431
  account:
    role: customer
    says:
      - I want to report fraud on my account
      - I need to check my bank balance.
      - There has been suspicious activity in my account. Can you help me?
      - Hi, I need help with my account
    size: 114
    examples:
      - Hi I want to report fraud on my account
      - Hello, I need to check my bank balance, please.
      - Someone took 500 out of my account
      - I need help with my account.
      - Hello, I want to report fraud on my bank account.
      - I need to check my bank balance, can you help me?
  thanks_2:
    role: customer
    says:
      - Thanks
      - Thank you so much!
      - Oh great thank you!
      - Thanks for all of your help.
      - wow that was fast!
    size: 98
    examples:
      - Great. Thank you
      - Great. Thanks for all of your help. Bye!
      - That was fast
      - Great thanks
  nemo_or_charlie:
    role: customer
    says:
      - Charlie
      - Nemo
      - Poppy
      - Molly
    size: 93
    examples:
      - That is Nemo
  all_thank:
    role: customer
    says:
      - That's all. Thank you
      - No thank you
      - That is all thank you
      - I'm good.
      - No goodbye
      - That is all for today. Thanks
    size: 70
    examples:
      - that's all thanks
  hello:
    role: customer
    says: Hello
    size: 59
  don_t_know:
    role: customer
    says: I don't know what it is.
    size: 53
    examples:
      - I don't know
  06_or_15_09_1940:
    role: customer
    says:
      - 06/08/1985
      - 15/09/1940
      - 31/06/1996
      - 04/04/1990
      - 25/03/1998
    size: 52
    examples:
      - I don't remember my account number or pin. My birthday is 15/09/1940.
  goodbye:
    role: customer
    says:
      - Goodbye
      - Good bye.
    size: 44
    examples:
      - Ok. Goodbye.
  would_like_to_check_balance:
    role: customer
    says:
      - Hi, I would like to check my bank balance.
      - My name is Tyler Jones and I want to submit a fraud report.
    size: 43
    examples:
      - My name is Tyler Jones and I'd like to submit a fraud report.
      - Hi I would like to check my balance.
      - My name is Brian White and I want to submit a fraud report.
      - Hello. I would like to check my bank balance please.
      - Hi! I would like to check my balance please
  '7402':
    role: customer
    says:
      - '7402'
      - '3941'
      - My PIN is 7402
    size: 40
  mother_s_maiden_name:
    role: customer
    says: My mother's maiden name is Cooper.
    size: 36
    examples:
      - My mother's maiden name is Sanchez.
      - Mother's maiden name is Cooper
      - I forgot it, my mother's maiden name is Cooper
      - My mothers maiden name is Sanders.
      - My mother's maiden name is Sanders.
  number_or_pin:
    role: customer
    says:
      - I forgot my PIN
      - I don't have my account number or PIN, sorry.
      - I've forgotten it
    size: 35
    examples:
      - I don't have my account number or pin number :(
      - I want to check my account, but I don't have my account number or PIN.
      - I forgot my pin number
      - 93418043810, but I forgot my PIN.
  wong:
    role: customer
    says:
      - Wong
      - Sanders
    size: 35
    examples:
      - It is Wong.
  why_are_you_contacting:
    role: customer
    says: why are you contacting me?
    size: 30
  pin_is_either:
    role: customer
    says:
      - I think my PIN is either 0314 or 9431
      - My pin is either 1596 or 3100
    size: 29
    examples:
      - My PIN is either 0314 or 7402.
      - My Pin is either 1596 or 7402.
      - It was either 0314 or 9431
  miller:
    role: customer
    says:
      - Miller
      - Sanchez
    size: 29
  need_help:
    role: customer
    says: I need help.
    size: 28
    examples:
      - Hi i need help
      - I need help please
      - Hello! I need help please
      - Yes, I need help, somebody stole my money and I need help!
  what_am_i_doing:
    role: customer
    says: What am I doing on this chat?
    size: 23
    examples:
      - What am I doing?
  name_is_sarah_brown:
    role: customer
    says:
      - My name is Sarah Brown.
      - My name is Brian White. My PIN is 9431 I do not remember my account number.
    size: 23
    examples:
      - Yes my name is Sarah Brown.
      - My name is Sarah Brown, I don't remember my PIN
  hi:
    role: customer
    says: Hi
    size: 21
    examples:
      - Hi THere!
  what_information_do_you_need:
    role: customer
    says: What information do you need?
    size: 21
  can_t_remember_but_my_childhood_pets:
    role: customer
    says: I can't remember but my childhood pets name was Buddy
    size: 20
    examples:
      - I can't remember. But my childhood pet was Charlie.
  pin_is_either_9503:
    role: customer
    says:
      - Wait, I think my PIN is either 9503 or 3941
      - My PIN is either 7402 or 3941.
    size: 19
    examples:
      - Actually, I think my PIN is either 9503 or 1596
      - My PIN is either 7402 or 1596.
      - My PIN is either 9503 or 1596.
      - my pin is either 9503 or 5380
      - Actually, I think my PIN is either 9431 or 3941
  ok:
    role: customer
    says: ok
    size: 17
  will_try_again_later_when_my_memory:
    role: customer
    says:
      - Ok, I will try again later when my memory works better.
      - Great, that's more than I thought! Thanks for the help, that is all I needed.
    size: 16
  account_300:
    role: customer
    says:
      - $300 was debited from my account with my debit card stolen
      - I have noticed suspicious activity on my account over the past week.
    size: 16
  don_t_give_that_out_i_can_mother_s_maiden:
    role: customer
    says: Yeah, I don't give that out. I can give you my mother's maiden name if that helps.
    size: 15
  buddy:
    role: customer
    says: Buddy
    size: 15
  account_number_pin:
    role: customer
    says:
      - Katarina Miller. account number is 85731890 and PIN is 7402
      - Jane Doe, account number is 9931939443153 and PIN is 9431
    size: 15
    examples:
      - My account is 9931939443153 and PIN is 5380.
      - My account number is 85731890 and my pin is 9431
      - My account number is 9931939443153
  pin_is_1596:
    role: customer
    says: My pin is 1596.
    size: 14
    examples:
      - I think my pin is 1596
      - 84318931431 and my pin is 1596
  hate_banks:
    role: customer
    says: I hate banks
    size: 14
    examples:
      - I hate banks so much
      - Thanks a lot, I hate banks!
      - That is all, I hate banks so much
      - I really hate banks
  why_am_i_talking:
    role: customer
    says: Why am I talking to you?
    size: 14
  'yes':
    role: customer
    says: 'Yes'
    size: 13
  can_t_remember_date_birth:
    role: customer
    says: I can't remember today's date much less my date of birth.
    size: 12
    examples:
      - I can't remember my date of birth
  '12_2001':
    role: customer
    says: 12/12/2001
    size: 12
    examples:
      - Yes it is 12/12/2001
  missing:
    role: customer
    says: I am missing money
    size: 11
    examples:
      - I am missing $500
  hello_i_need_some_help:
    role: customer
    says: Hello, I need some help!
    size: 11
  93_i_forgot_what_i_was_doing_for_a_second:
    role: customer
    says: oh I'm 93. I forgot what I was doing for a second.
    size: 11
  can_you_confirm_the_report_was_submitted:
    role: customer
    says: OK, can you confirm the report was submitted?
    size: 10
  don_t_remember_my_pin:
    role: customer
    says: I don't remember my pin
    size: 9
    examples:
      - I don't remember my PIN either.
      - I don't remember, my PIN is 9431
      - 85731890 but I don't remember my PIN
  name_is_john_smith_check_my_bank_balance:
    role: customer
    says: My name is John Smith and I want to check my bank balance.
    size: 9
    examples:
      - hello!! my name is brian and i want to check my bank balance
      - My name is John Smith and I need to check my bank balance. I forgot my account number and pin, though
  don_t_understand:
    role: customer
    says: I don't understand
    size: 8
  '29_02_1980':
    role: customer
    says: 29/02/1980
    size: 7
    examples:
      - My birthday is 29/02/1980
  forgot_it_my_mother_s_maiden:
    role: customer
    says: I forgot it, my mother's maiden is Sanchez
    size: 7
    examples:
      - I forgot it, my mother's maiden is Sanders
      - I forgot my PIN, my mother's maiden is Sanchez
      - My mother's maiden is Miller
  pin_is_3941_or_9503:
    role: customer
    says: I just remembered! my PIN is 3941 or 9503
    size: 7
    examples:
      - Oh wait, I think my pin is 3941 or 9503
  too:
    role: customer
    says: You too. Goodbye
    size: 7
    examples:
      - you too
  confused:
    role: customer
    says: I'm so confused.
    size: 7
  several_10_transfers_out_of_my_account:
    role: customer
    says: There have been several $10 transfers out of my account that I haven't made.
    size: 7
  cooper:
    role: customer
    says: Cooper
    size: 6
    examples:
      - It was Cooper
  pin_is_9431:
    role: customer
    says: my pin is 9431
    size: 6
    examples:
      - My pin is 9431 or 9503, I just remembered
  pin_its_either_3941_or_0314:
    role: customer
    says: oh i remember my pin! its either 3941 or 0314
    size: 6
    examples:
      - My pin is either 3941 or 0314
  don_t_know_it_off_the_top_of_my_head_sorry:
    role: customer
    says: I don't know it off the top of my head. Sorry.
    size: 6
    examples:
      - Sorry, I don't know it off the top of my head.
      - I do not remember it off the top of my head
  noticed_a_lot_of_money_transfers_of_10_00:
    role: customer
    says: I have noticed a lot of money transfers of 10.00 have been coming out of my account that I did not authorize
    size: 6
  chicken:
    role: customer
    says: I like chicken.
    size: 5
    examples:
      - Don't you like chicken?
  jane_doe_my_account_number_is_85731890_i_can:
    role: customer
    says: Yes it is Jane Doe. My account number is 85731890. I can't remember my PIN though!
    size: 5
    examples:
      - My name is Jane Doe. My account number is 85731890, but I can't remember my PIN.
  hi_would_like_to_submit_a_fraud_report:
    role: customer
    says: Hi, I am Katarina Miller and would like to submit a fraud report.
    size: 5
    examples:
      - Hi I am Sarah Brown and would like to submit a fraud report.
  thank_you_and_goodbye:
    role: agent
    says: Thank you and goodbye.
    size: 477
  could_you_provide_your_date_of_birth_please:
    role: agent
    says: Could you provide your date of birth, please?
    size: 405
  can_you_tell_me_your_account_number_please:
    role: agent
    says: Can you tell me your account number, please?
    size: 387
  could_i_get_your_full_name_please:
    role: agent
    says: Could I get your full name, please?
    size: 367
  will_have_a_look_at_the_matter_asap_contact:
    role: agent
    says: Your report has been successfully submitted. We will have a look at the matter ASAP and will contact you with details in due course.
    size: 295
    examples:
      - We will have a look at the matter ASAP and will contact you with details in due course.
  anything_else_that_i_can:
    role: agent
    says: Is there anything else that I can do for you?
    size: 226
    examples:
      - Is there anything else I can do for you?
      - Is there anything else that I can help with?
  right_and_your_pin_as_well_please:
    role: agent
    says: Right, and your PIN as well please.
    size: 220
  sorry_but_i_cannot_authenticate:
    role: agent
    says: I am sorry, but I cannot authenticate you with the information you have provided.
    size: 201
  what_was_your_mother_s_maiden_name:
    role: agent
    says: What was your mother's maiden name?
    size: 169
    examples:
      - What is your mother's maiden name?
      - do you have your mother's maiden name?
  sorry_i_don_t_quite_understand_what_you_mean:
    role: agent
    says: I am sorry, I don't quite understand what you mean. I am only able to help you issue fraud reports.
    size: 165
  what_was_the_name_of_the_pet_you_had_as_a_child:
    role: agent
    says: And what was the name of the pet you had as a child?
    size: 140
  could_you_provide_a_detailed_fraud_report_now:
    role: agent
    says: Could you provide a detailed fraud report now, please?
    size: 114
  hello_how_can_i_help:
    role: agent
    says: Hello, how can I help?
    size: 95
  current_balance_is_660_in_credit:
    role: agent
    says: Your current balance is 660 in credit.
    size: 63
  full_name_account_number_and_pin:
    role: agent
    says:
      - May I have your full name, account number and PIN please?
      - Can I get your full name, account number and PIN please?
    size: 35
    examples:
      - May I have your full name, your account number and your PIN please?
      - Hello. Can I get your full name, account number and PIN please?
      - May I have your full name, account number and PIN?
      - Can you provide your full name, account number and PIN please?
      - May I have your account number and PIN, please?
      - I can help with that. Can I get your full name, account number and PIN?
      - Hello, Can I have your full name, account number, and PIN?
  date_of_birth_your_mother_name_childhood_pet:
    role: agent
    says: May I have your date of birth, your mother's maiden name and the name of your childhood pet?
    size: 29
    examples:
      - your date of birth and the name of your childhood pet
      - May I have your date of birth, mother's maiden name and the name of your childhood pet?
      - In that case, may I have your date of birth, your mother's maiden name and the name of your childhood pet please?
      - May I have your mother's maiden name and the name of your childhood pet?
      - May I have your date of birth, mother's maiden name and the name of your childhood pet please?
      - May I have your date of birth, your mother's maiden name and your childhood pet's name?
      - Could I get your date of birth, your mother's maiden name and the name of your childhood pet please?
  need_it_to_authenticate_your_account:
    role: agent
    says: I need it to authenticate your account.
    size: 16
    examples:
      - to authenticate your account
      - I need that to authenticate your account.
  good_day:
    role: agent
    says: Have a good day.
    size: 14
  need_verify_your_identity:
    role: agent
    says: I need information to verify your identity.
    size: 10
    examples:
      - I need to verify your identity
  sorry_i_cannot_do_more_without_information:
    role: agent
    says: I'm sorry, I cannot do more without more information.
    size: 10
  what_is_your_pin_number:
    role: agent
    says: What is your PIN number?
    size: 9
  customer_service_ai_of_the_international_banking:
    role: agent
    says: I am the customer service AI of the international banking system, i can issue fraud reports.
    size: 8
    examples:
      - Im a customer service AI of the international banking system. I am only able to help you issue fraud reports.
      - I am the customer service AI of the international banking system.
  can_you_try_to_remember_your_birthday:
    role: agent
    says: Can you try to remember your birthday?
    size: 6
  wait:
    role: agent
    says: ''
    motion: wait
