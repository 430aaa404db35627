# star-bank: compiled by cuecard from build/star_bank.jsonl (519 interactions, 3605 turns).
# 3 topics (closing, authenticate, opening), 59 customer acts, 23 agent acts, 161 rules.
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
    customer_acts: 59
    agent_acts: 30
    customer_clustered: 0.8638
    agent_clustered: 0.9796
    topics: 3
    rules: 161
matcher:
  threshold: 0.2
  keyword_weight: 0.5
  prune: 0.2
  word_threshold: 0.25
topics:
  closing:
    actions:
      - report_has_been_successfully_submitted_we_will
      - anything_else_that_i_can
      - thank_you_and_goodbye
      - sorry_i_m_only_able_to_file_a_fraud_report
      - sorry_i_cannot_do_more_without_information
      - good_day
      - '7402'
      - sorry_i_don_t_quite_understand_what_you_mean
      - can_you_confirm_the_report_was_submitted
      - hate_banks
      - thank
      - thanks
      - all_thank
      - thanks_2
      - good_bye
      - too
      - pin_it_s_either
      - pin_is_either
      - ok
      - noticed_suspicious_activity_on_my_account_over
      - don_t_understand
    triggers:
      - thank
      - thanks
      - thanks_2
      - good_bye
      - ok
      - pin_is_either
      - all_thank
      - pin_it_s_either
      - can_you_confirm_the_report_was_submitted
      - don_t_understand
      - thank_you_and_goodbye
      - report_has_been_successfully_submitted_we_will
      - anything_else_that_i_can
      - sorry_i_don_t_quite_understand_what_you_mean
      - good_day
      - sorry_i_m_only_able_to_file_a_fraud_report
      - sorry_i_cannot_do_more_without_information
  authenticate:
    actions:
      - mother_s_maiden_name_is_cooper
      - don_t_know
      - don_t_give_that_out_i_can_mother_s_maiden
      - miller
      - '12_2001'
      - can_t_remember_but_my_childhood_pets
      - 06_or_15_09_1940
      - what_information_do_you_need
      - can_t_remember_date_much_less_birth
      - remember
      - what_am_i_doing
      - wong
      - charlie_or_nemo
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
      - tyler_jones_or_john_smith_or_jane_doe
      - 351531510_or_68318931_or_9931939443153
      - hello
      - account
      - someone_or_transfers
      - hi
      - name_fraud_report
      - account_number_pin
      - hi_would_like_to_submit_a_fraud_report
      - don_t_know_it_off_the_top_of_my_head
      - could_you_provide_your_date_of_birth_please
      - what_was_your_mother_s_maiden_name
      - customer_service_ai_of_the_international_banking
      - need_verify_your_identity
      - sorry_but_i_cannot_authenticate
      - what_was_the_name_of_the_pet_you_had_as_a_child
      - need_it_to_authenticate_your_account
    triggers:
      - hello
      - tyler_jones_or_john_smith_or_jane_doe
      - account
      - 351531510_or_68318931_or_9931939443153
      - name_fraud_report
      - hi_would_like_to_submit_a_fraud_report
      - could_you_provide_your_date_of_birth_please
      - could_i_get_your_full_name_please
      - can_you_tell_me_your_account_number_please
      - right_and_your_pin_as_well_please
      - sorry_but_i_cannot_authenticate
      - what_was_your_mother_s_maiden_name
      - what_was_the_name_of_the_pet_you_had_as_a_child
      - hello_how_can_i_help
      - need_it_to_authenticate_your_account
      - need_verify_your_identity
      - what_is_your_pin_number
      - customer_service_ai_of_the_international_banking
rules:
  # whatever the topic
  - rule: IF customer someone_or_transfers THEN say could_i_get_your_full_name_please
    support: 214
    probability: 0.5978
    alternatives: {report_has_been_successfully_submitted_we_will: 0.1592}
    source: compiled
    evidence: [star-579#5, star-607#0, star-614#5]
  - rule: IF customer someone_or_transfers, after report_has_been_successfully_submitted_we_will THEN say anything_else_that_i_can
    support: 118
    probability: 0.4644
    alternatives: {report_has_been_successfully_submitted_we_will: 0.2615, sorry_i_don_t_quite_understand_what_you_mean: 0.1727}
    source: compiled
    evidence: [star-579#5, star-1086#5, star-1342#5]
  - rule: IF customer someone_or_transfers, after could_you_provide_a_detailed_fraud_report_now THEN say report_has_been_successfully_submitted_we_will
    support: 79
    probability: 0.7606
    source: compiled
    evidence: [star-614#5, star-664#5, star-677#5]
  - rule: IF customer someone_or_transfers, after sorry_i_don_t_quite_understand_what_you_mean THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 43
    probability: 0.3238
    alternatives: {anything_else_that_i_can: 0.1526, sorry_but_i_cannot_authenticate: 0.1139, report_has_been_successfully_submitted_we_will: 0.1133}
    source: compiled
    evidence: [star-680#7, star-1176#5, star-1268#4]
  - rule: IF customer someone_or_transfers, after could_i_get_your_full_name_please THEN say can_you_tell_me_your_account_number_please
    support: 278
    probability: 0.7307
    source: compiled
    evidence: [star-718#1, star-1060#1, star-1156#6]
  - rule: IF customer someone_or_transfers, after sorry_but_i_cannot_authenticate THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 33
    probability: 0.2245
    alternatives: {report_has_been_successfully_submitted_we_will: 0.2033, sorry_but_i_cannot_authenticate: 0.1956, can_you_tell_me_your_account_number_please: 0.1098}
    source: compiled
    evidence: [star-1397#5, star-1488#4, star-2170#8]
  - rule: IF customer tyler_jones_or_john_smith_or_jane_doe THEN say can_you_tell_me_your_account_number_please
    support: 257
    probability: 0.7718
    source: compiled
    evidence: [star-579#1, star-591#2, star-601#2]
  - rule: IF customer tyler_jones_or_john_smith_or_jane_doe, after what_was_your_mother_s_maiden_name THEN say what_was_the_name_of_the_pet_you_had_as_a_child
    support: 91
    probability: 0.8247
    source: compiled
    evidence: [star-1262#5, star-1331#8, star-1429#6]
  - rule: IF customer don_t_know THEN say could_you_provide_your_date_of_birth_please
    support: 76
    probability: 0.2846
    alternatives: {sorry_but_i_cannot_authenticate: 0.2622}
    source: compiled
    evidence: [star-579#3, star-601#3, star-607#3]
  - rule: IF customer don_t_know, after could_you_provide_your_date_of_birth_please THEN say sorry_but_i_cannot_authenticate
    support: 113
    probability: 0.4802
    alternatives: {what_was_your_mother_s_maiden_name: 0.1682}
    source: compiled
    evidence: [star-607#3, star-732#3, star-747#2]
  - rule: IF customer don_t_know, after what_was_your_mother_s_maiden_name THEN say sorry_but_i_cannot_authenticate
    support: 77
    probability: 0.3556
    alternatives: {what_was_the_name_of_the_pet_you_had_as_a_child: 0.2167, could_you_provide_your_date_of_birth_please: 0.131}
    source: compiled
    evidence: [star-607#8, star-648#2, star-680#5]
  - rule: IF customer don_t_know, after what_was_the_name_of_the_pet_you_had_as_a_child THEN say sorry_but_i_cannot_authenticate
    support: 84
    probability: 0.499
    alternatives: {could_you_provide_your_date_of_birth_please: 0.1399}
    source: compiled
    evidence: [star-646#3, star-815#5, star-913#6]
  - rule: IF customer don_t_know, after sorry_but_i_cannot_authenticate THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 40
    probability: 0.2709
    alternatives: {sorry_but_i_cannot_authenticate: 0.2663, could_you_provide_your_date_of_birth_please: 0.1128}
    source: compiled
    evidence: [star-648#3, star-747#3, star-776#5]
  - rule: IF customer don_t_know, after report_has_been_successfully_submitted_we_will THEN say anything_else_that_i_can
    support: 122
    probability: 0.4525
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.1887, thank_you_and_goodbye: 0.1552}
    source: compiled
    evidence: [star-825#5, star-890#5, star-1276#5]
  - rule: IF customer don_t_know, after thank_you_and_goodbye THEN say good_day
    support: 9
    probability: 0.3379
    alternatives: {thank_you_and_goodbye: 0.2266, sorry_but_i_cannot_authenticate: 0.145, sorry_i_don_t_quite_understand_what_you_mean: 0.1381}
    source: compiled
    evidence: [star-943#6, star-3273#6, star-3492#7]
  - rule: IF customer don_t_know, after sorry_i_don_t_quite_understand_what_you_mean THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 52
    probability: 0.4711
    alternatives: {could_you_provide_your_date_of_birth_please: 0.1572, sorry_but_i_cannot_authenticate: 0.1333, anything_else_that_i_can: 0.1313}
    source: compiled
    evidence: [star-1275#5, star-1494#7, star-2000#5]
  - rule: IF customer don_t_know, after may_mother_s_maiden_name_childhood_pet THEN say sorry_but_i_cannot_authenticate
    support: 73
    probability: 0.5875
    alternatives: {could_you_provide_your_date_of_birth_please: 0.2325}
    source: compiled
    evidence: [star-2196#6, star-2491#4, star-3439#9]
  - rule: IF customer don_t_know, after could_you_provide_a_detailed_fraud_report_now THEN say report_has_been_successfully_submitted_we_will
    support: 80
    probability: 0.4159
    alternatives: {sorry_but_i_cannot_authenticate: 0.2324, could_you_provide_your_date_of_birth_please: 0.1048}
    source: compiled
    evidence: [star-2907#5]
  - rule: IF customer remember THEN say could_you_provide_your_date_of_birth_please
    support: 105
    probability: 0.4688
    source: compiled
    evidence: [star-579#7, star-607#2, star-680#8]
  - rule: IF customer remember, after anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 149
    probability: 0.445
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.1542}
    source: compiled
    evidence: [star-579#7, star-4288#6, star-4355#7]
  - rule: IF customer remember, after could_you_provide_your_date_of_birth_please THEN say sorry_but_i_cannot_authenticate
    support: 81
    probability: 0.2874
    alternatives: {could_you_provide_your_date_of_birth_please: 0.2473, what_was_your_mother_s_maiden_name: 0.1664}
    source: compiled
    evidence: [star-732#6, star-784#3, star-901#2]
  - rule: IF customer remember, after report_has_been_successfully_submitted_we_will THEN say anything_else_that_i_can
    support: 121
    probability: 0.5248
    alternatives: {thank_you_and_goodbye: 0.1718, sorry_i_don_t_quite_understand_what_you_mean: 0.1561}
    source: compiled
    evidence: [star-801#5, star-2137#5, star-2308#5]
  - rule: IF customer remember, after could_you_provide_a_detailed_fraud_report_now THEN say report_has_been_successfully_submitted_we_will
    support: 78
    probability: 0.3538
    alternatives: {could_you_provide_your_date_of_birth_please: 0.1615, could_you_provide_a_detailed_fraud_report_now: 0.1222}
    source: compiled
    evidence: [star-1019#5, star-1215#3, star-1298#5]
  - rule: IF customer remember, after sorry_i_don_t_quite_understand_what_you_mean THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 46
    probability: 0.3533
    alternatives: {thank_you_and_goodbye: 0.1946, anything_else_that_i_can: 0.1605, could_you_provide_your_date_of_birth_please: 0.1349}
    source: compiled
    evidence: [star-1044#8, star-1069#6, star-1185#4]
  - rule: IF customer remember, after thank_you_and_goodbye THEN say thank_you_and_goodbye
    support: 107
    probability: 0.4764
    source: compiled
    evidence: [star-2021#6, star-3538#7]
  - rule: IF customer remember, after hello_how_can_i_help THEN say could_i_get_your_full_name_please
    support: 72
    probability: 0.6061
    alternatives: {could_you_provide_your_date_of_birth_please: 0.1173}
    source: compiled
    evidence: [star-2987#1]
  - rule: IF customer remember, after what_was_your_mother_s_maiden_name THEN say what_was_the_name_of_the_pet_you_had_as_a_child
    support: 95
    probability: 0.4416
    alternatives: {could_you_provide_your_date_of_birth_please: 0.2033, sorry_but_i_cannot_authenticate: 0.1389}
    source: compiled
    evidence: [star-3367#5, star-3426#5, star-4360#2]
  - rule: IF customer thanks THEN say thank_you_and_goodbye
    support: 142
    probability: 0.6995
    source: compiled
    evidence: [star-591#7, star-646#5, star-648#7]
  - rule: IF customer thanks, after could_you_provide_a_detailed_fraud_report_now THEN say report_has_been_successfully_submitted_we_will
    support: 77
    probability: 0.5745
    source: compiled
    evidence: [star-646#5]
  - rule: IF customer thanks, after can_you_tell_me_your_account_number_please THEN say could_you_provide_your_date_of_birth_please
    support: 122
    probability: 0.5195
    alternatives: {sorry_but_i_cannot_authenticate: 0.1437, thank_you_and_goodbye: 0.1065}
    source: compiled
    evidence: [star-802#4, star-828#2, star-1023#2]
  - rule: IF customer thanks, after what_was_your_mother_s_maiden_name THEN say what_was_the_name_of_the_pet_you_had_as_a_child
    support: 86
    probability: 0.2379
    alternatives: {thank_you_and_goodbye: 0.179, could_you_provide_your_date_of_birth_please: 0.1338, sorry_i_don_t_quite_understand_what_you_mean: 0.1065}
    source: compiled
    evidence: [star-1107#5, star-1804#6, star-2505#7]
  - rule: IF customer thanks, after could_you_provide_your_date_of_birth_please THEN say sorry_but_i_cannot_authenticate
    support: 81
    probability: 0.2137
    alternatives: {could_you_provide_your_date_of_birth_please: 0.2093, what_was_your_mother_s_maiden_name: 0.1582, sorry_i_don_t_quite_understand_what_you_mean: 0.1365}
    source: compiled
    evidence: [star-1107#8, star-1410#3, star-1503#3]
  - rule: IF customer thanks, after right_and_your_pin_as_well_please THEN say could_you_provide_your_date_of_birth_please
    support: 102
    probability: 0.5855
    alternatives: {could_you_provide_a_detailed_fraud_report_now: 0.1225}
    source: compiled
    evidence: [star-1500#3, star-1522#3, star-1529#4]
  - rule: IF customer 351531510_or_68318931_or_9931939443153 THEN say right_and_your_pin_as_well_please
    support: 133
    probability: 0.875
    source: compiled
    evidence: [star-579#2, star-591#3, star-614#2]
  - rule: IF customer pin_it_s_either THEN say report_has_been_successfully_submitted_we_will
    support: 67
    probability: 0.4621
    alternatives: {could_you_provide_a_detailed_fraud_report_now: 0.1931, could_you_provide_your_date_of_birth_please: 0.1103}
    source: compiled
    evidence: [star-591#4, star-614#4, star-646#4]
  - rule: IF customer pin_it_s_either, after could_i_get_your_full_name_please THEN say could_you_provide_your_date_of_birth_please
    support: 63
    probability: 0.3939
    alternatives: {can_you_tell_me_your_account_number_please: 0.303, could_you_provide_a_detailed_fraud_report_now: 0.1394}
    source: compiled
    evidence: [star-2669#1, star-4114#2, star-4295#2]
  - rule: IF customer thank THEN say thank_you_and_goodbye
    support: 85
    probability: 0.5484
    alternatives: {anything_else_that_i_can: 0.3484}
    source: compiled
    evidence: [star-591#6, star-614#7, star-664#7]
  - rule: IF customer thank, after report_has_been_successfully_submitted_we_will THEN say anything_else_that_i_can
    support: 142
    probability: 0.4779
    alternatives: {thank_you_and_goodbye: 0.4404}
    source: compiled
    evidence: [star-591#6, star-681#6, star-806#5]
  - rule: IF customer thank, after current_balance_is_660_in_credit THEN say anything_else_that_i_can
    support: 67
    probability: 0.604
    alternatives: {thank_you_and_goodbye: 0.3926}
    source: compiled
    evidence: [star-2055#4, star-2134#6, star-2183#5]
  - rule: IF customer account THEN say could_i_get_your_full_name_please
    support: 98
    probability: 0.5833
    source: compiled
    evidence: [star-601#1, star-614#0, star-618#0]
  - rule: IF customer account, after anything_else_that_i_can THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 24
    probability: 0.2629
    alternatives: {could_i_get_your_full_name_please: 0.2394, sorry_i_cannot_do_more_without_information: 0.162, thank_you_and_goodbye: 0.1615}
    source: compiled
    evidence: [star-601#1, star-982#7, star-1044#5]
  - rule: IF customer account, after could_you_provide_a_detailed_fraud_report_now THEN say report_has_been_successfully_submitted_we_will
    support: 74
    probability: 0.3566
    alternatives: {could_i_get_your_full_name_please: 0.1835, what_was_your_mother_s_maiden_name: 0.1247}
    source: compiled
    evidence: [star-725#6, star-732#2, star-1537#5]
  - rule: IF customer account, after sorry_i_don_t_quite_understand_what_you_mean THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 45
    probability: 0.3386
    alternatives: {anything_else_that_i_can: 0.1989, sorry_i_m_only_able_to_file_a_fraud_report: 0.1234}
    source: compiled
    evidence: [star-982#5, star-1011#6, star-1076#7]
  - rule: IF customer account, after could_you_provide_your_date_of_birth_please THEN say could_you_provide_your_date_of_birth_please
    support: 61
    probability: 0.2226
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.1716, sorry_but_i_cannot_authenticate: 0.1445, what_was_your_mother_s_maiden_name: 0.1362}
    source: compiled
    evidence: [star-1035#3, star-1076#4, star-1494#3]
  - rule: IF customer account, after report_has_been_successfully_submitted_we_will THEN say anything_else_that_i_can
    support: 119
    probability: 0.6611
    alternatives: {thank_you_and_goodbye: 0.104}
    source: compiled
    evidence: [star-1285#5, star-1497#5, star-1529#6]
  - rule: IF customer account, after could_i_get_your_full_name_please THEN say can_you_tell_me_your_account_number_please
    support: 266
    probability: 0.7064
    source: compiled
    evidence: [star-3243#1]
  - rule: IF customer thanks_2 THEN say anything_else_that_i_can
    support: 57
    probability: 0.4914
    alternatives: {thank_you_and_goodbye: 0.431}
    source: compiled
    evidence: [star-579#6, star-614#6, star-618#7]
  - rule: IF customer thanks_2, after thank_you_and_goodbye THEN say thank_you_and_goodbye
    support: 139
    probability: 0.8508
    source: compiled
    evidence: [star-618#7, star-648#8, star-1259#7]
  - rule: IF customer thanks_2, after what_was_your_mother_s_maiden_name THEN say what_was_the_name_of_the_pet_you_had_as_a_child
    support: 86
    probability: 0.4601
    alternatives: {anything_else_that_i_can: 0.1657, thank_you_and_goodbye: 0.1399}
    source: compiled
    evidence: [star-1487#6, star-4125#5]
  - rule: IF customer thanks_2, after anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 189
    probability: 0.905
    source: compiled
    evidence: [star-1529#7, star-3612#7]
  - rule: IF customer charlie_or_nemo THEN say current_balance_is_660_in_credit
    support: 18
    probability: 0.1978
    alternatives: {could_you_provide_your_date_of_birth_please: 0.1648, what_was_your_mother_s_maiden_name: 0.1648, could_you_provide_a_detailed_fraud_report_now: 0.1319}
    source: compiled
    evidence: [star-749#6, star-808#6, star-815#4]
  - rule: IF customer charlie_or_nemo, after what_was_your_mother_s_maiden_name THEN say what_was_the_name_of_the_pet_you_had_as_a_child
    support: 85
    probability: 0.4346
    alternatives: {could_you_provide_your_date_of_birth_please: 0.1577, what_was_your_mother_s_maiden_name: 0.1098, report_has_been_successfully_submitted_we_will: 0.1095}
    source: compiled
    evidence: [star-815#4, star-1185#8, star-1268#6]
  - rule: IF customer charlie_or_nemo, after may_mother_s_maiden_name_childhood_pet THEN say what_was_your_mother_s_maiden_name
    support: 16
    probability: 0.263
    alternatives: {could_you_provide_your_date_of_birth_please: 0.1912, may_mother_s_maiden_name_childhood_pet: 0.1884, current_balance_is_660_in_credit: 0.1286}
    source: compiled
    evidence: [star-2196#2, star-2270#5, star-2491#6]
  - rule: IF customer charlie_or_nemo, after could_you_provide_your_date_of_birth_please THEN say what_was_your_mother_s_maiden_name
    support: 96
    probability: 0.3322
    alternatives: {could_you_provide_your_date_of_birth_please: 0.1809, report_has_been_successfully_submitted_we_will: 0.1363, could_you_provide_a_detailed_fraud_report_now: 0.1203}
    source: compiled
    evidence: [star-2445#2, star-3061#5, star-3328#3]
  - rule: IF customer 06_or_15_09_1940 THEN say what_was_your_mother_s_maiden_name
    support: 38
    probability: 0.6032
    alternatives: {could_you_provide_your_date_of_birth_please: 0.1746}
    source: compiled
    evidence: [star-718#3, star-1129#5, star-1156#2]
  - rule: IF customer hello THEN say hello_how_can_i_help
    support: 47
    probability: 0.8246
    alternatives: {wait: 0.1053}
    source: compiled
    evidence: [star-591#0, star-688#0, star-757#0]
  - rule: IF customer all_thank THEN say thank_you_and_goodbye
    support: 68
    probability: 0.9067
    source: compiled
    evidence: [star-601#6, star-618#5, star-648#5]
  - rule: IF customer good_bye THEN say thank_you_and_goodbye
    support: 45
    probability: 0.9375
    source: compiled
    evidence: [star-618#6, star-618#8, star-719#8]
  - rule: IF customer name_fraud_report THEN say can_you_tell_me_your_account_number_please
    support: 15
    probability: 0.4054
    alternatives: {could_i_get_your_full_name_please: 0.4054}
    source: compiled
    evidence: [star-718#0, star-1011#3, star-1129#6]
  - rule: IF customer name_fraud_report, after hello_how_can_i_help THEN say could_i_get_your_full_name_please
    support: 74
    probability: 0.7054
    alternatives: {can_you_tell_me_your_account_number_please: 0.1675}
    source: compiled
    evidence: [star-2098#1, star-2754#1, star-4344#1]
  - rule: IF customer 7402 THEN say current_balance_is_660_in_credit
    support: 12
    probability: 0.2727
    alternatives: {could_you_provide_your_date_of_birth_please: 0.25, report_has_been_successfully_submitted_we_will: 0.25}
    source: compiled
    evidence: [star-649#3, star-776#2, star-802#2]
  - rule: IF customer 7402, after can_you_tell_me_your_account_number_please THEN say could_you_provide_your_date_of_birth_please
    support: 121
    probability: 0.5445
    alternatives: {current_balance_is_660_in_credit: 0.1478}
    source: compiled
    evidence: [star-649#3, star-2017#3, star-2091#1]
  - rule: IF customer 7402, after sorry_but_i_cannot_authenticate THEN say report_has_been_successfully_submitted_we_will
    support: 23
    probability: 0.3939
    alternatives: {sorry_but_i_cannot_authenticate: 0.2009, could_you_provide_a_detailed_fraud_report_now: 0.1635, could_you_provide_your_date_of_birth_please: 0.126}
    source: compiled
    evidence: [star-1011#4, star-1435#4, star-2118#6]
  - rule: IF customer 7402, after could_you_provide_your_date_of_birth_please THEN say report_has_been_successfully_submitted_we_will
    support: 72
    probability: 0.4249
    alternatives: {could_you_provide_your_date_of_birth_please: 0.2151, sorry_but_i_cannot_authenticate: 0.1776}
    source: compiled
    evidence: [star-1214#5, star-1522#4, star-1918#4]
  - rule: IF customer mother_s_maiden_name_is_cooper THEN say what_was_the_name_of_the_pet_you_had_as_a_child
    support: 13
    probability: 0.4194
    alternatives: {could_you_provide_your_date_of_birth_please: 0.2581, sorry_but_i_cannot_authenticate: 0.1613}
    source: compiled
    evidence: [star-646#2, star-664#3, star-806#3]
  - rule: IF customer mother_s_maiden_name_is_cooper, after sorry_but_i_cannot_authenticate THEN say sorry_but_i_cannot_authenticate
    support: 28
    probability: 0.4536
    alternatives: {what_was_the_name_of_the_pet_you_had_as_a_child: 0.1301, could_you_provide_your_date_of_birth_please: 0.124}
    source: compiled
    evidence: [star-2420#2, star-4831#3]
  - rule: IF customer wong THEN say what_was_the_name_of_the_pet_you_had_as_a_child
    support: 31
    probability: 0.9394
    source: compiled
    evidence: [star-1019#2, star-1019#3, star-1156#3]
  - rule: IF customer why_are_you_contacting THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 12
    probability: 0.3636
    alternatives: {sorry_but_i_cannot_authenticate: 0.1818, can_you_tell_me_your_account_number_please: 0.1212, could_you_provide_your_date_of_birth_please: 0.1212}
    source: compiled
    evidence: [star-601#4, star-601#7, star-648#4]
  - rule: IF customer why_are_you_contacting, after could_you_provide_your_date_of_birth_please THEN say sorry_but_i_cannot_authenticate
    support: 78
    probability: 0.3382
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.2558, need_verify_your_identity: 0.1609, could_you_provide_your_date_of_birth_please: 0.1024}
    source: compiled
    evidence: [star-601#4, star-1291#3, star-1336#4]
  - rule: IF customer pin_is_either THEN say report_has_been_successfully_submitted_we_will
    support: 21
    probability: 0.7241
    alternatives: {could_you_provide_a_detailed_fraud_report_now: 0.2069}
    source: compiled
    evidence: [star-741#2, star-801#4, star-890#4]
  - rule: IF customer miller THEN say what_was_the_name_of_the_pet_you_had_as_a_child
    support: 20
    probability: 0.7692
    alternatives: {could_you_provide_your_date_of_birth_please: 0.1154, report_has_been_successfully_submitted_we_will: 0.1154}
    source: compiled
    evidence: [star-677#3, star-784#2, star-913#5]
  - rule: IF customer need_help THEN say could_i_get_your_full_name_please
    support: 11
    probability: 0.4231
    alternatives: {hello_how_can_i_help: 0.1538, anything_else_that_i_can: 0.1154, sorry_i_don_t_quite_understand_what_you_mean: 0.1154}
    source: compiled
    evidence: [star-771#5, star-802#6, star-885#0]
  - rule: IF customer need_help, after sorry_but_i_cannot_authenticate THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 26
    probability: 0.3471
    alternatives: {anything_else_that_i_can: 0.192, sorry_but_i_cannot_authenticate: 0.1124}
    source: compiled
    evidence: [star-802#6, star-1311#6, star-1500#8]
  - rule: IF customer forgot_my_pin THEN say could_you_provide_your_date_of_birth_please
    support: 20
    probability: 0.6897
    alternatives: {what_was_your_mother_s_maiden_name: 0.1034}
    source: compiled
    evidence: [star-801#3, star-802#1, star-1004#3]
  - rule: IF customer forgot_my_pin, after could_you_provide_a_detailed_fraud_report_now THEN say report_has_been_successfully_submitted_we_will
    support: 73
    probability: 0.4804
    alternatives: {could_you_provide_your_date_of_birth_please: 0.2004, could_you_provide_a_detailed_fraud_report_now: 0.1499}
    source: compiled
    evidence: [star-1172#5]
  - rule: IF customer what_am_i_doing THEN say could_you_provide_your_date_of_birth_please
    support: 7
    probability: 0.2
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.1714, thank_you_and_goodbye: 0.1143}
    source: compiled
    evidence: [star-618#4, star-741#7, star-948#4]
  - rule: IF customer what_am_i_doing, after could_you_provide_your_date_of_birth_please THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 20
    probability: 0.1875
    alternatives: {could_you_provide_your_date_of_birth_please: 0.169, sorry_but_i_cannot_authenticate: 0.1319, what_was_your_mother_s_maiden_name: 0.1232}
    source: compiled
    evidence: [star-618#4, star-948#4, star-1110#3]
  - rule: IF customer what_am_i_doing, after anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 144
    probability: 0.5449
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.2039, report_has_been_successfully_submitted_we_will: 0.1119}
    source: compiled
    evidence: [star-2135#6, star-3346#5]
  - rule: IF customer what_am_i_doing, after thank_you_and_goodbye THEN say thank_you_and_goodbye
    support: 102
    probability: 0.6627
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.1378}
    source: compiled
    evidence: [star-2306#6]
  - rule: IF customer name_is_sarah_brown THEN say could_you_provide_your_date_of_birth_please
    support: 9
    probability: 0.4286
    alternatives: {can_you_tell_me_your_account_number_please: 0.381}
    source: compiled
    evidence: [star-1064#2, star-1110#1, star-1176#1]
  - rule: IF customer name_is_sarah_brown, after could_i_get_your_full_name_please THEN say can_you_tell_me_your_account_number_please
    support: 261
    probability: 0.4099
    alternatives: {could_you_provide_your_date_of_birth_please: 0.2379, may_mother_s_maiden_name_childhood_pet: 0.1115}
    source: compiled
    evidence: [star-1110#1, star-1176#1, star-1298#1]
  - rule: IF customer hi THEN say hello_how_can_i_help
    support: 14
    probability: 0.7368
    alternatives: {could_i_get_your_full_name_please: 0.1579, sorry_i_don_t_quite_understand_what_you_mean: 0.1053}
    source: compiled
    evidence: [star-648#0, star-704#0, star-725#0]
  - rule: IF customer what_information_do_you_need THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 5
    probability: 0.2632
    alternatives: {sorry_but_i_cannot_authenticate: 0.2105, may_mother_s_maiden_name_childhood_pet: 0.1579, need_it_to_authenticate_your_account: 0.1579}
    source: compiled
    evidence: [star-718#6, star-1320#7, star-1390#4]
  - rule: IF customer what_information_do_you_need, after could_you_provide_your_date_of_birth_please THEN say need_it_to_authenticate_your_account
    support: 5
    probability: 0.2368
    alternatives: {sorry_but_i_cannot_authenticate: 0.2185, need_verify_your_identity: 0.1635, could_you_provide_a_detailed_fraud_report_now: 0.1187}
    source: compiled
    evidence: [star-2170#3, star-2647#6, star-3054#4]
  - rule: IF customer can_t_remember_but_my_childhood_pets THEN say could_you_provide_your_date_of_birth_please
    support: 5
    probability: 0.2273
    alternatives: {could_you_provide_a_detailed_fraud_report_now: 0.1818, what_was_your_mother_s_maiden_name: 0.1818, sorry_but_i_cannot_authenticate: 0.1364}
    source: compiled
    evidence: [star-618#2, star-648#1, star-677#4]
  - rule: IF customer can_t_remember_but_my_childhood_pets, after could_you_provide_your_date_of_birth_please THEN say sorry_but_i_cannot_authenticate
    support: 75
    probability: 0.3153
    alternatives: {what_was_your_mother_s_maiden_name: 0.2794, could_you_provide_your_date_of_birth_please: 0.1448, could_you_provide_a_detailed_fraud_report_now: 0.139}
    source: compiled
    evidence: [star-618#2, star-1215#2, star-1511#3]
  - rule: IF customer can_t_remember_but_my_childhood_pets, after what_was_your_mother_s_maiden_name THEN say what_was_the_name_of_the_pet_you_had_as_a_child
    support: 85
    probability: 0.4985
    alternatives: {could_you_provide_a_detailed_fraud_report_now: 0.2047, what_was_your_mother_s_maiden_name: 0.1162}
    source: compiled
    evidence: [star-680#4, star-1045#4, star-2202#4]
  - rule: IF customer can_t_remember_but_my_childhood_pets, after sorry_i_don_t_quite_understand_what_you_mean THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 38
    probability: 0.4855
    alternatives: {could_you_provide_a_detailed_fraud_report_now: 0.1207}
    source: compiled
    evidence: [star-1470#4, star-3160#6, star-3160#7]
  - rule: IF customer ok THEN say anything_else_that_i_can
    support: 8
    probability: 0.4211
    alternatives: {thank_you_and_goodbye: 0.2632, could_you_provide_your_date_of_birth_please: 0.1579, sorry_i_don_t_quite_understand_what_you_mean: 0.1579}
    source: compiled
    evidence: [star-718#4, star-828#6, star-1111#7]
  - rule: IF customer ok, after could_you_provide_your_date_of_birth_please THEN say could_you_provide_your_date_of_birth_please
    support: 58
    probability: 0.3987
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.1543, report_has_been_successfully_submitted_we_will: 0.1414, anything_else_that_i_can: 0.1231}
    source: compiled
    evidence: [star-2669#2, star-2710#4]
  - rule: IF customer ok, after good_day THEN say thank_you_and_goodbye
    support: 9
    probability: 0.5551
    alternatives: {anything_else_that_i_can: 0.334}
    source: compiled
    evidence: [star-3307#7]
  - rule: IF customer can_you_confirm_the_report_was_submitted THEN say report_has_been_successfully_submitted_we_will
    support: 15
    probability: 0.7143
    source: compiled
    evidence: [star-579#4, star-713#4, star-1000#4]
  - rule: IF customer noticed_suspicious_activity_on_my_account_over THEN say could_i_get_your_full_name_please
    support: 9
    probability: 0.5
    alternatives: {report_has_been_successfully_submitted_we_will: 0.3889, could_you_provide_a_detailed_fraud_report_now: 0.1111}
    source: compiled
    evidence: [star-579#0, star-704#5, star-825#6]
  - rule: IF customer noticed_suspicious_activity_on_my_account_over, after could_you_provide_a_detailed_fraud_report_now THEN say report_has_been_successfully_submitted_we_will
    support: 74
    probability: 0.8447
    source: compiled
    evidence: [star-704#5, star-864#5, star-1041#5]
  - rule: IF customer don_t_give_that_out_i_can_mother_s_maiden THEN say could_you_provide_your_date_of_birth_please
    support: 4
    probability: 0.4444
    alternatives: {what_was_your_mother_s_maiden_name: 0.3333, sorry_but_i_cannot_authenticate: 0.2222}
    source: compiled
    evidence: [star-1035#2, star-1111#3, star-1176#2]
  - rule: IF customer don_t_give_that_out_i_can_mother_s_maiden, after could_you_provide_your_date_of_birth_please THEN say what_was_your_mother_s_maiden_name
    support: 83
    probability: 0.402
    alternatives: {could_you_provide_your_date_of_birth_please: 0.207, sorry_but_i_cannot_authenticate: 0.1818}
    source: compiled
    evidence: [star-1035#2, star-1111#3, star-1176#2]
  - rule: IF customer don_t_give_that_out_i_can_mother_s_maiden, after anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 141
    probability: 0.6997
    source: compiled
    evidence: [star-2824#7]
  - rule: IF customer buddy THEN say current_balance_is_660_in_credit
    support: 6
    probability: 0.4615
    alternatives: {sorry_but_i_cannot_authenticate: 0.2308, could_you_provide_your_date_of_birth_please: 0.1538, report_has_been_successfully_submitted_we_will: 0.1538}
    source: compiled
    evidence: [star-776#6, star-1262#6, star-1488#6]
  - rule: IF customer buddy, after thank_you_and_goodbye THEN say thank_you_and_goodbye
    support: 99
    probability: 0.6191
    alternatives: {report_has_been_successfully_submitted_we_will: 0.1288, sorry_but_i_cannot_authenticate: 0.1056}
    source: compiled
    evidence: [star-3492#6]
  - rule: IF customer account_number_pin THEN say current_balance_is_660_in_credit
    support: 4
    probability: 0.25
    alternatives: {right_and_your_pin_as_well_please: 0.25, could_you_provide_a_detailed_fraud_report_now: 0.1875, could_you_provide_your_date_of_birth_please: 0.1875}
    source: compiled
    evidence: [star-1069#1, star-1224#2, star-1341#3]
  - rule: IF customer account_number_pin, after could_i_get_your_full_name_please THEN say may_mother_s_maiden_name_childhood_pet
    support: 12
    probability: 0.2408
    alternatives: {right_and_your_pin_as_well_please: 0.228, current_balance_is_660_in_credit: 0.2049, could_you_provide_a_detailed_fraud_report_now: 0.133}
    source: compiled
    evidence: [star-1069#1, star-1537#1, star-2102#1]
  - rule: IF customer account_number_pin, after can_you_tell_me_your_account_number_please THEN say right_and_your_pin_as_well_please
    support: 154
    probability: 0.5647
    alternatives: {could_you_provide_your_date_of_birth_please: 0.2115, current_balance_is_660_in_credit: 0.105}
    source: compiled
    evidence: [star-1224#2, star-3524#2, star-3531#2]
  - rule: IF customer pin_is_1596 THEN say could_you_provide_a_detailed_fraud_report_now
    support: 4
    probability: 0.3077
    alternatives: {report_has_been_successfully_submitted_we_will: 0.3077, could_you_provide_your_date_of_birth_please: 0.2308, can_you_tell_me_your_account_number_please: 0.1538}
    source: compiled
    evidence: [star-1363#4, star-1363#5, star-2175#4]
  - rule: IF customer hate_banks THEN say anything_else_that_i_can
    support: 6
    probability: 0.5455
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.2727, could_you_provide_a_detailed_fraud_report_now: 0.1818}
    source: compiled
    evidence: [star-591#1, star-1190#5, star-1259#5]
  - rule: IF customer hate_banks, after hello_how_can_i_help THEN say could_i_get_your_full_name_please
    support: 62
    probability: 0.6069
    alternatives: {anything_else_that_i_can: 0.1371}
    source: compiled
    evidence: [star-591#1]
  - rule: IF customer why_am_i_talking THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 6
    probability: 0.5455
    alternatives: {could_you_provide_your_date_of_birth_please: 0.2727, sorry_but_i_cannot_authenticate: 0.1818}
    source: compiled
    evidence: [star-784#5, star-1275#4, star-1420#3]
  - rule: IF customer yes THEN say could_you_provide_your_date_of_birth_please
    support: 3
    probability: 0.375
    alternatives: {report_has_been_successfully_submitted_we_will: 0.375, sorry_i_don_t_quite_understand_what_you_mean: 0.25}
    source: compiled
    evidence: [star-802#7, star-982#1, star-1261#5]
  - rule: IF customer can_t_remember_date_much_less_birth THEN say sorry_but_i_cannot_authenticate
    support: 6
    probability: 0.6667
    alternatives: {what_was_your_mother_s_maiden_name: 0.3333}
    source: compiled
    evidence: [star-741#4, star-1041#3, star-1110#5]
  - rule: IF customer can_t_remember_date_much_less_birth, after anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 141
    probability: 0.7815
    source: compiled
    evidence: [star-3204#6]
  - rule: IF customer 12_2001 THEN say what_was_your_mother_s_maiden_name
    support: 10
    probability: 1.0
    source: compiled
    evidence: [star-680#3, star-808#4, star-1262#4]
  - rule: IF customer missing_money THEN say report_has_been_successfully_submitted_we_will
    support: 4
    probability: 0.3077
    alternatives: {could_you_provide_your_date_of_birth_please: 0.2308, right_and_your_pin_as_well_please: 0.1538, sorry_i_don_t_quite_understand_what_you_mean: 0.1538}
    source: compiled
    evidence: [star-591#5, star-736#5, star-784#6]
  - rule: IF customer hello_i_need_some_help THEN say could_i_get_your_full_name_please
    support: 3
    probability: 0.1765
    alternatives: {hello_how_can_i_help: 0.1765, sorry_i_don_t_quite_understand_what_you_mean: 0.1765, anything_else_that_i_can: 0.1176}
    source: compiled
    evidence: [star-601#0, star-646#6, star-732#4]
  - rule: IF customer 93_i_forgot_what_i_was_doing_for_a_second THEN say could_you_provide_your_date_of_birth_please
    support: 6
    probability: 0.4615
    alternatives: {anything_else_that_i_can: 0.3077, sorry_but_i_cannot_authenticate: 0.2308}
    source: compiled
    evidence: [star-618#3, star-664#6, star-1023#8]
  - rule: IF customer 93_i_forgot_what_i_was_doing_for_a_second, after could_you_provide_your_date_of_birth_please THEN say sorry_but_i_cannot_authenticate
    support: 75
    probability: 0.3359
    alternatives: {could_you_provide_your_date_of_birth_please: 0.2931, need_verify_your_identity: 0.1556}
    source: compiled
    evidence: [star-618#3, star-1035#4, star-1035#6]
  - rule: IF customer 93_i_forgot_what_i_was_doing_for_a_second, after report_has_been_successfully_submitted_we_will THEN say anything_else_that_i_can
    support: 114
    probability: 0.8731
    source: compiled
    evidence: [star-664#6, star-1023#8, star-4728#5]
  - rule: IF customer 93_i_forgot_what_i_was_doing_for_a_second, after hello_how_can_i_help THEN say could_i_get_your_full_name_please
    support: 62
    probability: 0.6132
    alternatives: {anything_else_that_i_can: 0.1795}
    source: compiled
    evidence: [star-2126#1, star-4355#8]
  - rule: IF customer name_is_john_smith_check_my_bank_balance THEN say can_you_tell_me_your_account_number_please
    support: 4
    probability: 0.6667
    alternatives: {could_i_get_your_full_name_please: 0.3333}
    source: compiled
    evidence: [star-2055#0, star-2134#0, star-2731#1]
  - rule: IF customer don_t_understand THEN say anything_else_that_i_can
    support: 3
    probability: 0.5
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.5}
    source: compiled
    evidence: [star-680#6, star-1420#4, star-2170#5]
  - rule: IF customer 29_02_1980 THEN say what_was_your_mother_s_maiden_name
    support: 6
    probability: 0.75
    alternatives: {right_and_your_pin_as_well_please: 0.25}
    source: compiled
    evidence: [star-913#3, star-1185#7, star-1320#4]
  - rule: IF customer pin_is_3941_or_9503 THEN say report_has_been_successfully_submitted_we_will
    support: 4
    probability: 1.0
    source: compiled
    evidence: [star-1984#4, star-2249#4, star-2610#4]
  - rule: IF customer too THEN say sorry_but_i_cannot_authenticate
    support: 4
    probability: 0.5
    alternatives: {thank_you_and_goodbye: 0.5}
    source: compiled
    evidence: [star-680#9, star-718#5, star-802#3]
  - rule: IF customer confused THEN say can_you_tell_me_your_account_number_please
    support: 2
    probability: 0.1667
    alternatives: {report_has_been_successfully_submitted_we_will: 0.1667, sorry_but_i_cannot_authenticate: 0.1667, sorry_i_don_t_quite_understand_what_you_mean: 0.1667}
    source: compiled
    evidence: [star-725#5, star-756#5, star-1235#5]
  - rule: IF customer confused, after could_you_provide_your_date_of_birth_please THEN say what_was_your_mother_s_maiden_name
    support: 83
    probability: 0.3541
    alternatives: {sorry_but_i_cannot_authenticate: 0.2323, need_verify_your_identity: 0.1291}
    source: compiled
    evidence: [star-2017#4, star-2583#3, star-3154#3]
  - rule: IF customer confused, after thank_you_and_goodbye THEN say thank_you_and_goodbye
    support: 100
    probability: 0.673
    source: compiled
    evidence: [star-3445#8]
  - rule: IF customer cooper THEN say what_was_the_name_of_the_pet_you_had_as_a_child
    support: 3
    probability: 1.0
    source: compiled
    evidence: [star-1341#5, star-1363#3, star-1832#5]
  - rule: IF customer pin_is_9431 THEN say report_has_been_successfully_submitted_we_will
    support: 3
    probability: 0.4286
    alternatives: {could_you_provide_a_detailed_fraud_report_now: 0.2857, could_you_provide_your_date_of_birth_please: 0.2857}
    source: compiled
    evidence: [star-680#2, star-681#4, star-806#4]
  - rule: IF customer pin_its_either_3941_or_0314 THEN say report_has_been_successfully_submitted_we_will
    support: 5
    probability: 0.625
    alternatives: {could_you_provide_a_detailed_fraud_report_now: 0.375}
    source: compiled
    evidence: [star-664#4, star-821#4, star-1497#4]
  - rule: IF customer don_t_know_it_off_the_top_of_my_head THEN say could_you_provide_your_date_of_birth_please
    support: 2
    probability: 0.5
    alternatives: {right_and_your_pin_as_well_please: 0.5}
    source: compiled
    evidence: [star-1110#4, star-2112#2, star-2458#2]
  - rule: IF customer don_t_know_it_off_the_top_of_my_head, after can_you_tell_me_your_account_number_please THEN say right_and_your_pin_as_well_please
    support: 152
    probability: 0.5087
    alternatives: {could_you_provide_your_date_of_birth_please: 0.236, what_is_your_pin_number: 0.1462}
    source: compiled
    evidence: [star-2112#2, star-2458#2, star-3196#2]
  - rule: IF customer money_coming_out_of_my_account_that_i_did_not THEN say could_i_get_your_full_name_please
    support: 3
    probability: 0.5
    alternatives: {report_has_been_successfully_submitted_we_will: 0.5}
    source: compiled
    evidence: [star-815#1, star-1185#1, star-1342#1]
  - rule: IF customer money_coming_out_of_my_account_that_i_did_not, after could_you_provide_a_detailed_fraud_report_now THEN say report_has_been_successfully_submitted_we_will
    support: 73
    probability: 0.8503
    source: compiled
    evidence: [star-1342#1, star-1394#5, star-1971#5]
  - rule: IF customer chicken THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 4
    probability: 0.6667
    alternatives: {customer_service_ai_of_the_international_banking: 0.3333}
    source: compiled
    evidence: [star-1011#5, star-1224#5, star-1291#4]
  - rule: IF customer great_that_s_more_than_i_thought_thanks THEN say anything_else_that_i_can
    support: 2
    probability: 0.5
    alternatives: {thank_you_and_goodbye: 0.5}
    source: compiled
    evidence: [star-681#5, star-2296#3, star-2318#5]
  - rule: IF customer great_that_s_more_than_i_thought_thanks, after could_you_provide_a_detailed_fraud_report_now THEN say report_has_been_successfully_submitted_we_will
    support: 73
    probability: 0.845
    source: compiled
    evidence: [star-681#5]
  - rule: IF customer jane_doe_my_account_85731890_i_can_t_remember THEN say could_you_provide_your_date_of_birth_please
    support: 7
    probability: 0.7
    alternatives: {right_and_your_pin_as_well_please: 0.3}
    source: compiled
    evidence: [star-614#3, star-646#1, star-741#1]
  - rule: IF customer hi_would_like_to_submit_a_fraud_report THEN say can_you_tell_me_your_account_number_please
    support: 3
    probability: 0.6
    alternatives: {could_i_get_your_full_name_please: 0.4}
    source: compiled
    evidence: [star-2100#0, star-3471#1, star-3486#0]
  - rule: IF customer hi_would_like_to_submit_a_fraud_report, after hello_how_can_i_help THEN say could_i_get_your_full_name_please
    support: 63
    probability: 0.6875
    alternatives: {can_you_tell_me_your_account_number_please: 0.2492}
    source: compiled
    evidence: [star-3471#1, star-4873#1]
  - rule: IF unknown THEN say thank_you_and_goodbye
    support: 27
    probability: 0.1698
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.1384, anything_else_that_i_can: 0.1069, what_was_your_mother_s_maiden_name: 0.1006}
    source: compiled
    evidence: [star-601#5, star-607#4, star-607#7]
  - rule: IF unknown, after could_you_provide_your_date_of_birth_please THEN say what_was_your_mother_s_maiden_name
    support: 89
    probability: 0.3269
    alternatives: {could_you_provide_your_date_of_birth_please: 0.1672, report_has_been_successfully_submitted_we_will: 0.1324}
    source: compiled
    evidence: [star-681#3, star-747#4, star-776#3]
  - rule: IF unknown, after report_has_been_successfully_submitted_we_will THEN say anything_else_that_i_can
    support: 120
    probability: 0.4287
    alternatives: {thank_you_and_goodbye: 0.1992, sorry_i_don_t_quite_understand_what_you_mean: 0.1326, report_has_been_successfully_submitted_we_will: 0.1048}
    source: compiled
    evidence: [star-704#6, star-713#5, star-736#6]
  - rule: IF unknown, after what_was_your_mother_s_maiden_name THEN say what_was_the_name_of_the_pet_you_had_as_a_child
    support: 89
    probability: 0.6486
    source: compiled
    evidence: [star-749#5, star-808#5, star-1268#3]
  - rule: IF unknown, after sorry_i_don_t_quite_understand_what_you_mean THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 57
    probability: 0.3592
    alternatives: {thank_you_and_goodbye: 0.2458, anything_else_that_i_can: 0.1195}
    source: compiled
    evidence: [star-771#4, star-885#6, star-1179#7]
  - rule: IF unknown, after what_was_the_name_of_the_pet_you_had_as_a_child THEN say report_has_been_successfully_submitted_we_will
    support: 44
    probability: 0.2662
    alternatives: {could_you_provide_a_detailed_fraud_report_now: 0.1562, sorry_but_i_cannot_authenticate: 0.1171, what_was_the_name_of_the_pet_you_had_as_a_child: 0.1165}
    source: compiled
    evidence: [star-815#6, star-1129#8, star-1185#9]
  - rule: IF unknown, after current_balance_is_660_in_credit THEN say anything_else_that_i_can
    support: 38
    probability: 0.5888
    alternatives: {thank_you_and_goodbye: 0.3154}
    source: compiled
    evidence: [star-3659#4]
  # topic closing
  - rule: IF customer someone_or_transfers, topic closing THEN say report_has_been_successfully_submitted_we_will
    support: 107
    probability: 0.6472
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.2434}
    source: compiled
    evidence: [star-579#5, star-614#5, star-664#5]
  - rule: IF customer don_t_know, topic closing THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 46
    probability: 0.2161
    alternatives: {report_has_been_successfully_submitted_we_will: 0.2034, thank_you_and_goodbye: 0.1911, anything_else_that_i_can: 0.181}
    source: compiled
    evidence: [star-607#8, star-719#4, star-725#8]
  - rule: IF customer account, topic closing THEN say report_has_been_successfully_submitted_we_will
    support: 29
    probability: 0.3682
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.2967, anything_else_that_i_can: 0.2953}
    source: compiled
    evidence: [star-982#5, star-982#7, star-1011#6]
  - rule: IF customer 7402, topic closing THEN say report_has_been_successfully_submitted_we_will
    support: 18
    probability: 0.6705
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.1427, could_you_provide_a_detailed_fraud_report_now: 0.1081}
    source: compiled
    evidence: [star-649#3, star-1214#5, star-1333#4]
  - rule: IF customer need_help, topic closing THEN say thank_you_and_goodbye
    support: 5
    probability: 0.2844
    alternatives: {anything_else_that_i_can: 0.2489, good_day: 0.1465, sorry_i_don_t_quite_understand_what_you_mean: 0.1407}
    source: compiled
    evidence: [star-1311#6, star-1500#8, star-2196#4]
  - rule: IF customer what_am_i_doing, topic closing THEN say thank_you_and_goodbye
    support: 6
    probability: 0.2534
    alternatives: {anything_else_that_i_can: 0.2201, sorry_i_don_t_quite_understand_what_you_mean: 0.1837, report_has_been_successfully_submitted_we_will: 0.1319}
    source: compiled
    evidence: [star-618#4, star-741#7, star-982#3]
  - rule: IF customer hi, topic closing THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 2
    probability: 0.8693
    alternatives: {wait: 0.1307}
    source: compiled
    evidence: [star-3540#6, star-4052#5]
  - rule: IF customer can_t_remember_but_my_childhood_pets, topic closing THEN say report_has_been_successfully_submitted_we_will
    support: 6
    probability: 0.4884
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.3345, could_you_provide_a_detailed_fraud_report_now: 0.1042}
    source: compiled
    evidence: [star-677#4, star-1470#4, star-3160#6]
  - rule: IF customer noticed_suspicious_activity_on_my_account_over, topic closing THEN say report_has_been_successfully_submitted_we_will
    support: 10
    probability: 0.6723
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.1973}
    source: compiled
    evidence: [star-704#5, star-825#6, star-864#5]
  - rule: IF customer yes, topic closing THEN say report_has_been_successfully_submitted_we_will
    support: 4
    probability: 0.3141
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.2111, thank_you_and_goodbye: 0.1706, anything_else_that_i_can: 0.1415}
    source: compiled
    evidence: [star-802#7, star-1261#5, star-1447#6]
  - rule: IF customer hello_i_need_some_help, topic closing THEN say thank_you_and_goodbye
    support: 3
    probability: 0.2598
    alternatives: {anything_else_that_i_can: 0.2291, sorry_i_don_t_quite_understand_what_you_mean: 0.1657, good_day: 0.1343}
    source: compiled
    evidence: [star-601#0, star-646#6, star-1044#6]
  - rule: IF customer too, topic closing THEN say thank_you_and_goodbye
    support: 4
    probability: 0.3294
    alternatives: {anything_else_that_i_can: 0.2434, good_day: 0.1691}
    source: compiled
    evidence: [star-680#9, star-1069#4, star-1179#4]
  # topic opening
  - rule: IF customer thanks, topic opening THEN say could_you_provide_your_date_of_birth_please
    support: 23
    probability: 0.3993
    alternatives: {sorry_but_i_cannot_authenticate: 0.3218, what_was_your_mother_s_maiden_name: 0.2789}
    source: compiled
    evidence: [star-649#0, star-802#4, star-802#5]
  - rule: IF customer ok, topic opening THEN say could_you_provide_your_date_of_birth_please
    support: 4
    probability: 0.4014
    alternatives: {sorry_but_i_cannot_authenticate: 0.2895, what_was_your_mother_s_maiden_name: 0.261}
    source: compiled
    evidence: [star-828#6, star-2175#3, star-2669#2]
  - rule: IF customer confused, topic opening THEN say could_you_provide_your_date_of_birth_please
    support: 4
    probability: 0.1811
    alternatives: {sorry_but_i_cannot_authenticate: 0.1476, what_was_your_mother_s_maiden_name: 0.1412, can_you_tell_me_your_account_number_please: 0.1152}
    source: compiled
    evidence: [star-725#5, star-1235#5, star-1312#4]
  - rule: IF customer pin_is_9431, topic opening THEN say could_you_provide_your_date_of_birth_please
    support: 4
    probability: 0.2222
    alternatives: {what_was_your_mother_s_maiden_name: 0.146, sorry_but_i_cannot_authenticate: 0.1392, can_you_tell_me_your_account_number_please: 0.1127}
    source: compiled
    evidence: [star-680#2, star-1035#7, star-1036#5]
  - rule: IF unknown, topic opening THEN say could_you_provide_your_date_of_birth_please
    support: 34
    probability: 0.2097
    alternatives: {sorry_but_i_cannot_authenticate: 0.1697, what_was_your_mother_s_maiden_name: 0.1629, what_was_the_name_of_the_pet_you_had_as_a_child: 0.1047}
    source: compiled
    evidence: [star-607#4, star-607#7, star-681#3]
actions:
  someone_or_transfers:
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
    size: 408
    examples:
      - Hi, I need to file a fraud report, please
      - Hi. I lost my debit card and someone withdrew $300 from an ATM. Please help!
      - Hi, there have been frequent money transfers of 10 over the past week
      - I lost my debit card and someone took out $300 from my account. Can you help me?
  tyler_jones_or_john_smith_or_jane_doe:
    role: customer
    says:
      - Tyler Jones
      - John Smith
      - Jane Doe
      - Brian White
      - Sarah Brown
      - Katarina Miller
    size: 339
  don_t_know:
    role: customer
    says:
      - I can't remember
      - I don't know what it is.
      - I don't remember it.
      - I am 93 years old and I forget a lot of things
      - I don't know it
    size: 273
    examples:
      - I don't know
  remember:
    role: customer
    says:
      - I forgot it
      - I forgot my account number.
      - I forgot.
      - I'm sorry I do not remember
      - I can't remember it right now.
      - I don't remember my account number.
      - I don't have it.
      - I can not remember. I am sorry
      - I don't remember it, I'm sorry
    size: 218
    examples:
      - I'm sorry. I do not remember what it is.
      - Sorry but I can not remember that.
  thanks:
    role: customer
    says:
      - bye
      - 'no'
      - Thanks again!
      - Thanks goodbye
      - I'm good.
      - Thank you, have a nice day!
      - Thanks again. Have a good day.
      - No, thank you. Goodbye.
    size: 184
    examples:
      - OK, thank you. Have a nice day.
      - No.Thanks again. Have a good day.
  351531510_or_68318931_or_9931939443153:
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
      - My account number is 351531510.
  pin_it_s_either:
    role: customer
    says:
      - '5380'
      - Wait, I think I remember my PIN. It's either 0314 or 1596.
      - '9431'
      - '9503'
      - My pin is 3100
      - My pin is either 1596 or 3100
      - Actually, I think my PIN might be 1596 or 9431. Try those
      - I remember my PIN again. Maybe. It was either 3100 or 1596
      - I think my pin is either 3100 or 3941.
      - I remember now my pin is either 1596 or 9431
    size: 149
    examples:
      - Oh wait, I remembered my PIN. It's either 0314 or 9503.
      - PIN is 3100.
      - My Pin is either 1596 or 7402.
      - I remember my PIN again. Maybe. It was either 7402 or 3941.
      - I think my PIN is either 3100 or 9431
      - I remember now. My pin is 3100
  thank:
    role: customer
    says:
      - Thank you
      - Okay. Thank you for your help.
      - that's all. thanks for your help
      - Ok, I will try again later when my memory works better.
      - Thanks . Have a great day.
      - Alright, thank you very much.
      - Thanks for the help!
    size: 148
    examples:
      - Thank you for your help
      - have a great day
      - Alright. Thank you very much. Goodbye.
      - That's it thanks for the help!
  account:
    role: customer
    says:
      - I want to report fraud on my account
      - I need to check my bank balance.
      - Someone took $500 out of my account
      - There has been suspicious activity in my account. Can you help me?
      - Someone stole $500 from me!
      - Hi, I need help with my account
      - Someone transferred money out of my account
    size: 114
    examples:
      - Hi I want to report fraud on my account
      - Hello, I need to check my bank balance, please.
      - Hi, there is fraud activity in my account. Can you help?
      - Help! Someone stole $500 from me!
      - I need help with my account.
      - I want to report fraud on my account $500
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
  charlie_or_nemo:
    role: customer
    says:
      - Charlie
      - Nemo
      - Poppy
      - Molly
    size: 93
  06_or_15_09_1940:
    role: customer
    says:
      - 06/08/1985
      - 15/09/1940
      - 31/06/1996
      - 04/04/1990
      - I don't remember my pin
      - 25/03/1998
    size: 61
    examples:
      - date of birth is 06/08/1985
      - I don't remember my account number or pin. My birthday is 15/09/1940.
      - My pets name was Buddy and my date of birth is 04/04/1990.
  hello:
    role: customer
    says: Hello
    size: 59
  all_thank:
    role: customer
    says:
      - That's all. Thank you
      - No thank you
      - That is all thank you
      - No goodbye
      - That is all for today. Thanks
    size: 58
    examples:
      - that's all thanks
  good_bye:
    role: customer
    says:
      - Goodbye
      - Good bye.
    size: 44
  name_fraud_report:
    role: customer
    says:
      - Hi, I would like to check my bank balance.
      - My name is Tyler Jones and I want to submit a fraud report.
      - My name is Sarah Brown and I would like to report fraud
    size: 43
    examples:
      - My name is Tyler Jones and I want to submit a fraud report. Someone took $500 from me!
      - My name is Sarah Brown and I would like to report fraud on my bank account. I lost my debit card, and before I could cancel it, someone withdrew $300 at an ATM.
      - Hi I would like to check my balance.
      - My name is Tyler Jones and I'd like to submit a fraud report.
      - Hello. I would like to check my bank balance please.
      - My name is Brian White and I want to submit a fraud report.
      - Hi! I would like to check my balance please
  '7402':
    role: customer
    says:
      - '7402'
      - '3941'
      - My PIN is 7402
    size: 40
  mother_s_maiden_name_is_cooper:
    role: customer
    says: My mother's maiden name is Cooper.
    size: 36
    examples:
      - Mother's maiden name is Cooper
      - I forgot it, my mother's maiden name is Cooper
      - Poppy. Mother's maiden name is Cooper.
      - My mother's maiden name is Sanchez.
  wong:
    role: customer
    says:
      - Wong
      - Sanders
    size: 35
  why_are_you_contacting:
    role: customer
    says: why are you contacting me?
    size: 30
  pin_is_either:
    role: customer
    says:
      - I think my PIN is either 0314 or 9431
      - Wait, I think my PIN is either 9503 or 3941
    size: 29
    examples:
      - My PIN is either 0314 or 7402.
      - Actually, I think my PIN is either 9503 or 1596
      - It was either 0314 or 9431
      - My PIN is either 9503 or 1596.
      - my pin is either 9503 or 5380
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
  forgot_my_pin:
    role: customer
    says:
      - I forgot my PIN
      - I've forgotten it
    size: 28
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
  what_information_do_you_need:
    role: customer
    says: What information do you need?
    size: 21
    examples:
      - Let's see... what information do you need again?
      - What other information do you need?
  can_t_remember_but_my_childhood_pets:
    role: customer
    says: I can't remember but my childhood pets name was Buddy
    size: 20
    examples:
      - I can't remember. But my childhood pet was Charlie.
  ok:
    role: customer
    says: ok
    size: 17
  can_you_confirm_the_report_was_submitted:
    role: customer
    says:
      - OK, can you confirm the report was submitted?
      - My PIN is either 7402 or 3941.
    size: 17
    examples:
      - Can you just confirm again that the report was submitted?
      - My PIN is either 7402 or 1596.
  noticed_suspicious_activity_on_my_account_over:
    role: customer
    says:
      - $300 was debited from my account with my debit card stolen
      - I have noticed suspicious activity on my account over the past week.
    size: 16
    examples:
      - I have noticed suspicious activity in my account. Over the past week, there have been frequent $10 transfers from my account.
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
      - My account number is 85731890 and my pin is 9503.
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
      - God I hate banks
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
  can_t_remember_date_much_less_birth:
    role: customer
    says: I can't remember today's date much less my date of birth.
    size: 12
    examples:
      - I can't remember my date of birth
      - I can barely remember my name, much less my date of birth!
  '12_2001':
    role: customer
    says: 12/12/2001
    size: 12
    examples:
      - Yes it is 12/12/2001
      - I don't remember, or my pin. my DOB is 12/12/2001
  missing_money:
    role: customer
    says: I am missing money
    size: 11
    examples:
      - I am missing money can you help
      - I am missing $500
  hello_i_need_some_help:
    role: customer
    says: Hello, I need some help!
    size: 11
  93_i_forgot_what_i_was_doing_for_a_second:
    role: customer
    says: oh I'm 93. I forgot what I was doing for a second.
    size: 11
  name_is_john_smith_check_my_bank_balance:
    role: customer
    says: My name is John Smith and I want to check my bank balance.
    size: 9
    examples:
      - hello!! my name is brian and i want to check my bank balance
      - Hello. I want to check my bank balance.
      - My name is John Smith and I need to check my bank balance. I forgot my account number and pin, though
      - Hello, can you check my bank balance for me? My name is John Smith.
  don_t_understand:
    role: customer
    says: I don't understand
    size: 8
    examples:
      - I don't understand what's the matter
  '29_02_1980':
    role: customer
    says: 29/02/1980
    size: 7
    examples:
      - My birthday is 29/02/1980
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
      - sorry my pin is 9431
      - I just remembered my pin is 9431 or 9503
      - I just remembered my pin is 9431 or 3941
      - My pin is 9431 or 9503, I just remembered
  pin_its_either_3941_or_0314:
    role: customer
    says: oh i remember my pin! its either 3941 or 0314
    size: 6
    examples:
      - My pin is either 3941 or 0314
  don_t_know_it_off_the_top_of_my_head:
    role: customer
    says: I don't know it off the top of my head. Sorry.
    size: 6
    examples:
      - Sorry, I don't know it off the top of my head.
      - I don't know it off the top of my head - I do have my pin though
      - I do not remember it off the top of my head
      - I don't remember it off the top of my head. Can I tell you my security questions or pin number?
  money_coming_out_of_my_account_that_i_did_not:
    role: customer
    says: I have noticed a lot of money transfers of 10.00 have been coming out of my account that I did not authorize
    size: 6
    examples:
      - Money keeps coming out of my account that I did not authorize
  chicken:
    role: customer
    says: I like chicken.
    size: 5
    examples:
      - Don't you like chicken?
  great_that_s_more_than_i_thought_thanks:
    role: customer
    says: Great, that's more than I thought! Thanks for the help, that is all I needed.
    size: 5
  jane_doe_my_account_85731890_i_can_t_remember:
    role: customer
    says: Yes it is Jane Doe. My account number is 85731890. I can't remember my PIN though!
    size: 5
    examples:
      - My name is Jane Doe. My account number is 85731890, but I can't remember my PIN.
      - Jane Doe. My account is 85731890. I can't remember my PIN for the life of me!
  hi_would_like_to_submit_a_fraud_report:
    role: customer
    says: Hi, I am Katarina Miller and would like to submit a fraud report.
    size: 5
    examples:
      - My name Katarina Miller and would like to submit a fraud report.
      - Hi I am Sarah Brown and would like to submit a fraud report.
  thank_you_and_goodbye:
    role: agent
    says: Thank you and goodbye.
    size: 477
  could_you_provide_your_date_of_birth_please:
    role: agent
    says: Could you provide your date of birth, please?
    size: 405
  could_i_get_your_full_name_please:
    role: agent
    says: Could I get your full name, please?
    size: 402
  can_you_tell_me_your_account_number_please:
    role: agent
    says: Can you tell me your account number, please?
    size: 370
  report_has_been_successfully_submitted_we_will:
    role: agent
    says: Your report has been successfully submitted. We will have a look at the matter ASAP and will contact you with details in due course.
    size: 295
  anything_else_that_i_can:
    role: agent
    says: Is there anything else that I can do for you?
    size: 226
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
  may_mother_s_maiden_name_childhood_pet:
    role: agent
    says: May I have your date of birth, your mother's maiden name and the name of your childhood pet?
    size: 29
    examples:
      - May I have your date of birth, mother's maiden name and the name of your childhood pet?
      - May I have your mother's maiden name and the name of your childhood pet?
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
    examples:
      - Okay, great. Have a good day.
      - You're welcome, have a good day.
      - Sorry I am not able to help with the information provided. Have a good day
  need_verify_your_identity:
    role: agent
    says: I need information to verify your identity.
    size: 10
    examples:
      - I need to verify your identity
  sorry_i_m_only_able_to_file_a_fraud_report:
    role: agent
    says: I'm sorry. I'm only able to file a fraud report.
    size: 10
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
      - I am the customer service AI of the international banking system.
      - Im a customer service AI of the international banking system. I am only able to help you issue fraud reports.
  wait:
    role: agent
    says: ''
    motion: wait
