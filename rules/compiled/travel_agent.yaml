# travel-agent: compiled by cuecard from build/travel-agent.jsonl (192 interactions, 2528 turns).
# 5 topics (closing, london, opening, desert, antarctica), 46 customer acts, 31 agent acts, 109 rules.
# Below: the topics (what moves the state to each: its triggers and words), the rules (those without a
# topic, then each topic's), and the acts (what each says, its size, examples).
# `cuecard show FILE` prints the rules as a table; `cuecard show FILE --action ACT` one act.
cuecard: 1
name: travel-agent
description: Compiled by cuecard from build/travel-agent.jsonl.
compiled:
  corpus: build/travel-agent.jsonl
  corpus_sha256: f3c666be0cb94822729d07cd20379e246a600723e506926665af295d3a37427d
  params:
    speech:
      min_cluster_size: 5
      deep_split: 2
      max_mean_distance: 0.85
      max_assign_distance: 0.6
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
      act_replies: 0.5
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
    topic_words: true
    word_odds: 5.0
    complete_topics: true
    replayed_triggers: true
    topic_actions: true
    rules: smoothed
    min_support: 2
    max_examples: 8
    examples: typical
    max_alternatives: 3
    min_alternative: 0.1
    evidence: 3
    drop_undecided: true
  counts:
    interactions: 192
    turns: 2528
    customer_acts: 51
    agent_acts: 33
    customer_clustered: 0.9157
    agent_clustered: 0.8877
    topics: 5
    rules: 109
matcher:
  threshold: 0.4
  keyword_weight: 0.5
  prune: 0.2
  word_threshold: 0.25
topics:
  closing:
    actions:
      - wonderful_let
      - thanks_2
      - sure_come_back
      - let_s_book_london
      - thanks
      - guess_i_ll_go
      - let_s_book
      - ll
      - let_me_think_it_over
    triggers:
      - thanks
      - guess_i_ll_go
      - let_me_think_it_over
      - let_s_book_london
      - let_s_book
      - thanks_2
      - wonderful_let
      - sure_come_back
  london:
    actions:
      - travel_on_your_own_with_a_city_guide
      - museums_a_west_end_show_and_a_cruise
      - central_london_in_england
      - five_nights
      - flights_a_central_hotel_and_one_theater_ticket
      - twelve_hundred_dollars
      - how_much
      - how_long
      - london_trip_central_england
      - what_can_i_do_on_that_package
      - how_much_2
      - what
    triggers:
      - travel_on_your_own_with_a_city_guide
      - museums_a_west_end_show_and_a_cruise
      - london_trip_central_england
      - five_nights
      - flights_a_central_hotel_and_one_theater_ticket
      - central_london_in_england
      - twelve_hundred_dollars
    words:
      - london
      - city
      - break
  opening:
    actions:
      - trips_the_sahara_desert_london_antarctic_cruise
      - sure_no_or_understand_or_see
      - how_can_i_help
      - good_or_hey
      - something_or_love_adventure_and_extreme
      - what_3
      - budget_is_pretty_small
      - hello_how
    triggers:
      - hello_how
      - what_3
      - something_or_love_adventure_and_extreme
      - how_can_i_help
      - trips_the_sahara_desert_london_antarctic_cruise
      - sure_no_or_understand_or_see
  desert:
    actions:
      - group_of_eight_travelers_with_a_desert_survival
      - fourteen_nights
      - sahara_desert_in_morocco_starting_in_marrakesh
      - camel_trekking_sandboarding_and_stargazing
      - three_thousand_dollars
      - flights_the_camel_tent_camps_and_all_meals
      - sahara_desert_trip_morocco_starting_in_marrakesh
      - desert
      - where
      - where_is_the_trip_again
      - what_one
      - what_comes
      - who
    triggers:
      - group_of_eight_travelers_with_a_desert_survival
      - sahara_desert_trip_morocco_starting_in_marrakesh
      - fourteen_nights
      - sahara_desert_in_morocco_starting_in_marrakesh
      - camel_trekking_sandboarding_and_stargazing
      - three_thousand_dollars
      - flights_the_camel_tent_camps_and_all_meals
    words:
      - desert
      - sahara
  antarctica:
    actions:
      - about_a_hundred_passengers_and_a_team
      - antarctic_peninsula_sailing_from_ushuaia
      - penguin_watching_kayaking_among_icebergs
      - eight_thousand_dollars
      - cabin_all_meals_and_the_expedition_gear
      - ten_days
      - about_a_hundred_passengers_and_a_team_can
      - about_a_hundred_passengers_and_a_team_decide
      - lasts_ten_days
      - antarctic_cruise_peninsula_sailing_from_ushuaia
      - boat_cruise_to_antarctica
      - how_long_is_that_one
    triggers:
      - antarctic_cruise_peninsula_sailing_from_ushuaia
      - about_a_hundred_passengers_and_a_team
      - antarctic_peninsula_sailing_from_ushuaia
      - penguin_watching_kayaking_among_icebergs
      - eight_thousand_dollars
      - cabin_all_meals_and_the_expedition_gear
      - ten_days
      - about_a_hundred_passengers_and_a_team_can
      - about_a_hundred_passengers_and_a_team_decide
      - lasts_ten_days
    words:
      - antarctica
      - cruise
      - boat
      - antarctic
rules:
  # whatever the topic
  - rule: IF customer thanks THEN say thanks_2
    support: 134
    probability: 0.9504
    source: compiled
    evidence: [travel-agent-0-000001#39, travel-agent-0-000002#0, travel-agent-0-000003#8]
  - rule: IF customer what THEN say museums_a_west_end_show_and_a_cruise
    support: 54
    probability: 0.4091
    alternatives: {camel_trekking_sandboarding_and_stargazing: 0.2879, penguin_watching_kayaking_among_icebergs: 0.2652}
    source: compiled
    evidence: [travel-agent-0-000001#36, travel-agent-0-000002#4, travel-agent-0-000007#8]
  - rule: IF customer nice_or_right_or_huh THEN say anything_else
    support: 98
    probability: 0.7717
    source: compiled
    evidence: [travel-agent-0-000001#13, travel-agent-0-000001#17, travel-agent-0-000001#22]
  - rule: IF customer good_or_hey THEN say how_can_i_help
    support: 81
    probability: 0.7431
    source: compiled
    evidence: [travel-agent-0-000000#0, travel-agent-0-000003#0, travel-agent-0-000005#0]
  - rule: IF customer how_much THEN say twelve_hundred_dollars
    support: 38
    probability: 0.3248
    alternatives: {eight_thousand_dollars: 0.2821, three_thousand_dollars: 0.265}
    source: compiled
    evidence: [travel-agent-0-000001#6, travel-agent-0-000001#18, travel-agent-0-000001#19]
  - rule: IF customer how_long THEN say fourteen_nights
    support: 48
    probability: 0.4486
    alternatives: {five_nights: 0.2991, ten_days: 0.215}
    source: compiled
    evidence: [travel-agent-0-000001#27, travel-agent-0-000001#29, travel-agent-0-000001#30]
  - rule: IF customer who THEN say travel_on_your_own_with_a_city_guide
    support: 43
    probability: 0.4135
    alternatives: {group_of_eight_travelers_with_a_desert_survival: 0.3558, about_a_hundred_passengers_and_a_team: 0.1731}
    source: compiled
    evidence: [travel-agent-0-000000#4, travel-agent-0-000000#7, travel-agent-0-000001#25]
  - rule: IF customer something_or_love_adventure_and_extreme THEN say sure_no_or_understand_or_see
    support: 68
    probability: 0.7473
    source: compiled
    evidence: [travel-agent-0-000000#1, travel-agent-0-000001#1, travel-agent-0-000001#15]
  - rule: IF customer what_2 THEN say flights_a_central_hotel_and_one_theater_ticket
    support: 38
    probability: 0.4634
    alternatives: {flights_the_camel_tent_camps_and_all_meals: 0.3171, cabin_all_meals_and_the_expedition_gear: 0.1707}
    source: compiled
    evidence: [travel-agent-0-000001#24, travel-agent-0-000002#1, travel-agent-0-000004#6]
  - rule: IF customer about_the_london THEN say london_trip_central_england
    support: 56
    probability: 0.6747
    alternatives: {antarctic_cruise_peninsula_sailing_from_ushuaia: 0.1807}
    source: compiled
    evidence: [travel-agent-0-000000#3, travel-agent-0-000000#6, travel-agent-0-000001#31]
  - rule: IF customer where THEN say central_london_in_england
    support: 31
    probability: 0.3924
    alternatives: {sahara_desert_in_morocco_starting_in_marrakesh: 0.3671, antarctic_peninsula_sailing_from_ushuaia: 0.2405}
    source: compiled
    evidence: [travel-agent-0-000001#21, travel-agent-0-000010#7, travel-agent-0-000011#5]
  - rule: IF customer what_3 THEN say trips_the_sahara_desert_london_antarctic_cruise
    support: 74
    probability: 0.9487
    source: compiled
    evidence: [travel-agent-0-000000#2, travel-agent-0-000001#2, travel-agent-0-000005#2]
  - rule: IF customer desert THEN say sahara_desert_trip_morocco_starting_in_marrakesh
    support: 56
    probability: 0.7273
    alternatives: {london_trip_central_england: 0.1039}
    source: compiled
    evidence: [travel-agent-0-000000#5, travel-agent-0-000001#8, travel-agent-0-000001#12]
  - rule: IF customer trip THEN say group_of_eight_travelers_with_a_desert_survival
    support: 21
    probability: 0.5
    alternatives: {travel_on_your_own_with_a_city_guide: 0.2143, about_a_hundred_passengers_and_a_team: 0.1667}
    source: compiled
    evidence: [travel-agent-0-000001#4, travel-agent-0-000001#11, travel-agent-0-000001#23]
  - rule: IF customer hello_how THEN say how_can_i_help
    support: 41
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000019#0, travel-agent-0-000020#0, travel-agent-0-000024#0]
  - rule: IF customer what_is_included THEN say cabin_all_meals_and_the_expedition_gear
    support: 19
    probability: 0.3958
    alternatives: {flights_the_camel_tent_camps_and_all_meals: 0.2708, flights_a_central_hotel_and_one_theater_ticket: 0.25}
    source: compiled
    evidence: [travel-agent-0-000001#26, travel-agent-0-000002#5, travel-agent-0-000007#1]
  - rule: IF customer cruise THEN say antarctic_cruise_peninsula_sailing_from_ushuaia
    support: 34
    probability: 0.9189
    source: compiled
    evidence: [travel-agent-0-000001#3, travel-agent-0-000006#5, travel-agent-0-000015#12]
  - rule: IF customer guess_i_ll_go THEN say wonderful_let
    support: 36
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000002#10, travel-agent-0-000005#6, travel-agent-0-000007#10]
  - rule: IF customer length THEN say five_nights
    support: 18
    probability: 0.6
    alternatives: {fourteen_nights: 0.2333, ten_days: 0.1}
    source: compiled
    evidence: [travel-agent-0-000023#6, travel-agent-0-000024#5, travel-agent-0-000035#5]
  - rule: IF customer ll THEN say sure_come_back
    support: 27
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000001#38, travel-agent-0-000003#7, travel-agent-0-000017#10]
  - rule: IF customer where_would_take THEN say central_london_in_england
    support: 11
    probability: 0.4783
    alternatives: {antarctic_peninsula_sailing_from_ushuaia: 0.3478, sahara_desert_in_morocco_starting_in_marrakesh: 0.1739}
    source: compiled
    evidence: [travel-agent-0-000001#37, travel-agent-0-000012#9, travel-agent-0-000018#7]
  - rule: IF customer budget_is_pretty_small THEN say sure_no_or_understand_or_see
    support: 13
    probability: 0.5909
    alternatives: {thanks_2: 0.1364}
    source: compiled
    evidence: [travel-agent-0-000001#16, travel-agent-0-000011#4, travel-agent-0-000015#0]
  - rule: IF customer let_s_book THEN say wonderful_let
    support: 19
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000009#1, travel-agent-0-000010#10, travel-agent-0-000016#13]
  - rule: IF customer where_is_the_trip_again THEN say sahara_desert_in_morocco_starting_in_marrakesh
    support: 14
    probability: 0.6667
    alternatives: {central_london_in_england: 0.1905, antarctic_peninsula_sailing_from_ushuaia: 0.1429}
    source: compiled
    evidence: [travel-agent-0-000004#4, travel-agent-0-000009#6, travel-agent-0-000022#7]
  - rule: IF customer need_some_time THEN say sure_come_back
    support: 11
    probability: 0.7857
    alternatives: {how_can_i_help: 0.2143}
    source: compiled
    evidence: [travel-agent-0-000001#0, travel-agent-0-000011#8, travel-agent-0-000024#6]
  - rule: IF customer let_me_think_it_over THEN say sure_come_back
    support: 14
    probability: 0.875
    alternatives: {anything_else: 0.125}
    source: compiled
    evidence: [travel-agent-0-000008#8, travel-agent-0-000054#7, travel-agent-0-000058#17]
  - rule: IF customer how_much_2 THEN say twelve_hundred_dollars
    support: 11
    probability: 0.5789
    alternatives: {three_thousand_dollars: 0.3158, eight_thousand_dollars: 0.1053}
    source: compiled
    evidence: [travel-agent-0-000001#32, travel-agent-0-000017#9, travel-agent-0-000020#6]
  - rule: IF customer what_is_the_price THEN say three_thousand_dollars
    support: 11
    probability: 0.6471
    alternatives: {eight_thousand_dollars: 0.3529}
    source: compiled
    evidence: [travel-agent-0-000012#8, travel-agent-0-000016#8, travel-agent-0-000023#9]
  - rule: IF customer let_s_book_london THEN say wonderful_let
    support: 14
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000000#8, travel-agent-0-000025#4, travel-agent-0-000028#12]
  - rule: IF customer what_one THEN say camel_trekking_sandboarding_and_stargazing
    support: 12
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000004#7, travel-agent-0-000007#9, travel-agent-0-000010#9]
  - rule: IF customer what_comes THEN say flights_the_camel_tent_camps_and_all_meals
    support: 11
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000014#4, travel-agent-0-000021#14, travel-agent-0-000045#1]
  - rule: IF customer how_long_is_that_one THEN say ten_days
    support: 6
    probability: 0.5
    alternatives: {fourteen_nights: 0.3333, five_nights: 0.1667}
    source: compiled
    evidence: [travel-agent-0-000022#14, travel-agent-0-000036#5, travel-agent-0-000037#3]
  - rule: IF customer where_exactly THEN say antarctic_peninsula_sailing_from_ushuaia
    support: 2
    probability: 0.3333
    alternatives: {central_london_in_england: 0.3333, sahara_desert_in_morocco_starting_in_marrakesh: 0.3333}
    source: compiled
    evidence: [travel-agent-0-000001#7, travel-agent-0-000040#6, travel-agent-0-000121#3]
  - rule: IF customer how_which_does_these_one_cost THEN say three_thousand_dollars
    support: 2
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000027#4, travel-agent-0-000035#1, travel-agent-0-000070#5]
  - rule: IF customer where_go THEN say antarctic_peninsula_sailing_from_ushuaia
    support: 5
    probability: 0.5556
    alternatives: {central_london_in_england: 0.2222, sahara_desert_in_morocco_starting_in_marrakesh: 0.2222}
    source: compiled
    evidence: [travel-agent-0-000021#5, travel-agent-0-000043#11, travel-agent-0-000062#7]
  - rule: IF customer how_much_is_the_desert THEN say three_thousand_dollars
    support: 6
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000028#1, travel-agent-0-000078#24, travel-agent-0-000080#6]
  - rule: IF customer what_would_i_do_on_that_trip THEN say camel_trekking_sandboarding_and_stargazing
    support: 3
    probability: 0.6
    alternatives: {penguin_watching_kayaking_among_icebergs: 0.4}
    source: compiled
    evidence: [travel-agent-0-000078#3, travel-agent-0-000083#3, travel-agent-0-000110#10]
  - rule: IF customer what_about THEN say sahara_desert_trip_morocco_starting_in_marrakesh
    support: 4
    probability: 0.4444
    alternatives: {london_trip_central_england: 0.3333, antarctic_cruise_peninsula_sailing_from_ushuaia: 0.2222}
    source: compiled
    evidence: [travel-agent-0-000036#2, travel-agent-0-000052#5, travel-agent-0-000063#2]
  - rule: IF customer what_can_i_do_on_that_package THEN say museums_a_west_end_show_and_a_cruise
    support: 4
    probability: 0.6667
    alternatives: {camel_trekking_sandboarding_and_stargazing: 0.3333}
    source: compiled
    evidence: [travel-agent-0-000015#10, travel-agent-0-000015#11, travel-agent-0-000053#10]
  - rule: IF customer sure_kind_or_cabin THEN say museums_a_west_end_show_and_a_cruise
    support: 2
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000004#0, travel-agent-0-000026#7, travel-agent-0-000100#7]
  - rule: IF customer boat_cruise_to_antarctica THEN say ten_days
    support: 4
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000019#7, travel-agent-0-000115#7, travel-agent-0-000132#5]
  - rule: IF customer gear_sahara_trip_includes_later THEN say trips_the_sahara_desert_london_antarctic_cruise
    support: 2
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000011#2, travel-agent-0-000035#2, travel-agent-0-000058#11]
  - rule: IF customer plenty THEN say sahara_desert_trip_morocco_starting_in_marrakesh
    support: 2
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000089#1, travel-agent-0-000105#6, travel-agent-0-000113#0]
  - rule: IF customer um THEN say how_can_i_help
    support: 2
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000022#0, travel-agent-0-000051#10, travel-agent-0-000055#14]
  - rule: IF customer what_is_her_to_no_on_this_one THEN say museums_a_west_end_show_and_a_cruise
    support: 3
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000043#2, travel-agent-0-000069#6, travel-agent-0-000084#0]
  - rule: IF customer what_boat_cruise_to_antarctica THEN say penguin_watching_kayaking_among_icebergs
    support: 3
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000001#5, travel-agent-0-000023#13, travel-agent-0-000061#3]
  - rule: IF unknown THEN say anything_else
    support: 14
    probability: 0.0761
    source: compiled
    evidence: [travel-agent-0-000001#9, travel-agent-0-000001#14, travel-agent-0-000001#20]
  # topic closing
  - rule: IF unknown, topic closing THEN say wonderful_let
    support: 14
    probability: 0.4658
    alternatives: {thanks_2: 0.3242, sure_come_back: 0.1786}
    source: compiled
    evidence: [travel-agent-0-000007#0, travel-agent-0-000030#7, travel-agent-0-000055#13]
  # topic london (its words: london, city, break)
  - rule: IF customer good_or_hey, topic london THEN say five_nights
    support: 10
    probability: 0.5287
    alternatives: {twelve_hundred_dollars: 0.4713}
    source: compiled
    evidence: [travel-agent-0-000012#14, travel-agent-0-000040#10, travel-agent-0-000046#3]
  - rule: IF customer how_long, topic london THEN say five_nights
    support: 90
    probability: 0.7913
    alternatives: {twelve_hundred_dollars: 0.1817}
    source: compiled
    evidence: [travel-agent-0-000001#30, travel-agent-0-000002#2, travel-agent-0-000010#5]
  - rule: IF customer desert, topic london THEN say london_trip_central_england
    support: 57
    probability: 0.8374
    alternatives: {central_london_in_england: 0.1626}
    source: compiled
    evidence: [travel-agent-0-000004#13, travel-agent-0-000026#8, travel-agent-0-000060#4]
  - rule: IF customer trip, topic london THEN say travel_on_your_own_with_a_city_guide
    support: 34
    probability: 0.8389
    alternatives: {museums_a_west_end_show_and_a_cruise: 0.1611}
    source: compiled
    evidence: [travel-agent-0-000040#8, travel-agent-0-000054#3, travel-agent-0-000083#7]
  - rule: IF customer what_is_included, topic london THEN say flights_a_central_hotel_and_one_theater_ticket
    support: 39
    probability: 0.8185
    alternatives: {museums_a_west_end_show_and_a_cruise: 0.1815}
    source: compiled
    evidence: [travel-agent-0-000002#5, travel-agent-0-000015#7, travel-agent-0-000055#7]
  - rule: IF customer cruise, topic london THEN say london_trip_central_england
    support: 28
    probability: 0.7176
    alternatives: {museums_a_west_end_show_and_a_cruise: 0.1463, central_london_in_england: 0.1361}
    source: compiled
    evidence: [travel-agent-0-000043#5]
  - rule: IF customer budget_is_pretty_small, topic london THEN say twelve_hundred_dollars
    support: 3
    probability: 0.1735
    alternatives: {museums_a_west_end_show_and_a_cruise: 0.161, central_london_in_england: 0.1472, london_trip_central_england: 0.1467}
    source: compiled
    evidence: [travel-agent-0-000040#11, travel-agent-0-000138#13, travel-agent-0-000138#16]
  - rule: IF customer where_is_the_trip_again, topic london THEN say central_london_in_england
    support: 19
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000024#7, travel-agent-0-000043#3, travel-agent-0-000056#8]
  - rule: IF customer what_is_the_price, topic london THEN say twelve_hundred_dollars
    support: 16
    probability: 0.6669
    alternatives: {five_nights: 0.163, museums_a_west_end_show_and_a_cruise: 0.14}
    source: compiled
    evidence: [travel-agent-0-000074#12, travel-agent-0-000112#9]
  - rule: IF customer what_one, topic london THEN say museums_a_west_end_show_and_a_cruise
    support: 11
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000176#19]
  - rule: IF customer what_comes, topic london THEN say flights_a_central_hotel_and_one_theater_ticket
    support: 11
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000014#4]
  - rule: IF customer how_long_is_that_one, topic london THEN say five_nights
    support: 10
    probability: 0.7948
    alternatives: {twelve_hundred_dollars: 0.1785}
    source: compiled
    evidence: [travel-agent-0-000036#5, travel-agent-0-000097#8]
  - rule: IF customer where_exactly, topic london THEN say central_london_in_england
    support: 5
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000040#6, travel-agent-0-000126#10]
  - rule: IF customer where_go, topic london THEN say central_london_in_england
    support: 8
    probability: 0.851
    alternatives: {flights_a_central_hotel_and_one_theater_ticket: 0.149}
    source: compiled
    evidence: [travel-agent-0-000021#5, travel-agent-0-000170#8, travel-agent-0-000181#15]
  - rule: IF customer how_much_is_the_desert, topic london THEN say twelve_hundred_dollars
    support: 5
    probability: 0.682
    alternatives: {five_nights: 0.2868}
    source: compiled
    evidence: [travel-agent-0-000091#4]
  - rule: IF customer what_would_i_do_on_that_trip, topic london THEN say museums_a_west_end_show_and_a_cruise
    support: 5
    probability: 0.5964
    alternatives: {central_london_in_england: 0.1558, flights_a_central_hotel_and_one_theater_ticket: 0.1315, five_nights: 0.1163}
    source: compiled
    evidence: [travel-agent-0-000083#3, travel-agent-0-000146#14]
  - rule: IF customer what_about, topic london THEN say london_trip_central_england
    support: 8
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000099#2, travel-agent-0-000158#1, travel-agent-0-000184#1]
  - rule: IF unknown, topic london THEN say museums_a_west_end_show_and_a_cruise
    support: 28
    probability: 0.1841
    alternatives: {travel_on_your_own_with_a_city_guide: 0.1501, flights_a_central_hotel_and_one_theater_ticket: 0.1344, london_trip_central_england: 0.1282}
    source: compiled
    evidence: [travel-agent-0-000008#1, travel-agent-0-000008#2, travel-agent-0-000010#1]
  # topic opening
  - rule: IF unknown, topic opening THEN say how_can_i_help
    support: 12
    probability: 0.3929
    alternatives: {trips_the_sahara_desert_london_antarctic_cruise: 0.3186, sure_no_or_understand_or_see: 0.2737}
    source: compiled
    evidence: [travel-agent-0-000006#0, travel-agent-0-000018#2, travel-agent-0-000020#1]
  # topic desert (its words: desert, sahara)
  - rule: IF customer what, topic desert THEN say camel_trekking_sandboarding_and_stargazing
    support: 115
    probability: 0.8306
    alternatives: {flights_the_camel_tent_camps_and_all_meals: 0.1694}
    source: compiled
    evidence: [travel-agent-0-000008#5, travel-agent-0-000012#11, travel-agent-0-000016#10]
  - rule: IF customer good_or_hey, topic desert THEN say fourteen_nights
    support: 10
    probability: 0.5753
    alternatives: {three_thousand_dollars: 0.4247}
    source: compiled
    evidence: [travel-agent-0-000003#0, travel-agent-0-000030#0, travel-agent-0-000031#2]
  - rule: IF customer how_much, topic desert THEN say three_thousand_dollars
    support: 97
    probability: 0.7702
    alternatives: {fourteen_nights: 0.1947}
    source: compiled
    evidence: [travel-agent-0-000001#18, travel-agent-0-000001#19, travel-agent-0-000001#28]
  - rule: IF customer who, topic desert THEN say group_of_eight_travelers_with_a_desert_survival
    support: 91
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000001#25, travel-agent-0-000006#2, travel-agent-0-000012#7]
  - rule: IF customer what_2, topic desert THEN say flights_the_camel_tent_camps_and_all_meals
    support: 69
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000001#24, travel-agent-0-000004#6, travel-agent-0-000004#11]
  - rule: IF customer about_the_london, topic desert THEN say sahara_desert_trip_morocco_starting_in_marrakesh
    support: 58
    probability: 0.8162
    alternatives: {sahara_desert_in_morocco_starting_in_marrakesh: 0.1838}
    source: compiled
    evidence: [travel-agent-0-000005#3, travel-agent-0-000107#4]
  - rule: IF customer where, topic desert THEN say sahara_desert_in_morocco_starting_in_marrakesh
    support: 70
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000001#21, travel-agent-0-000010#7, travel-agent-0-000012#3]
  - rule: IF customer what_is_included, topic desert THEN say flights_the_camel_tent_camps_and_all_meals
    support: 38
    probability: 0.8363
    alternatives: {three_thousand_dollars: 0.1637}
    source: compiled
    evidence: [travel-agent-0-000001#26, travel-agent-0-000019#16, travel-agent-0-000029#9]
  - rule: IF customer cruise, topic desert THEN say sahara_desert_trip_morocco_starting_in_marrakesh
    support: 29
    probability: 0.84
    alternatives: {sahara_desert_in_morocco_starting_in_marrakesh: 0.16}
    source: compiled
    evidence: [travel-agent-0-000081#2]
  - rule: IF customer length, topic desert THEN say fourteen_nights
    support: 26
    probability: 0.7156
    alternatives: {three_thousand_dollars: 0.177, sahara_desert_trip_morocco_starting_in_marrakesh: 0.102}
    source: compiled
    evidence: [travel-agent-0-000037#11, travel-agent-0-000056#3, travel-agent-0-000111#5]
  - rule: IF customer where_would_take, topic desert THEN say sahara_desert_in_morocco_starting_in_marrakesh
    support: 20
    probability: 0.7386
    alternatives: {three_thousand_dollars: 0.1364, sahara_desert_trip_morocco_starting_in_marrakesh: 0.1249}
    source: compiled
    evidence: [travel-agent-0-000012#9, travel-agent-0-000060#6, travel-agent-0-000072#13]
  - rule: IF customer let_s_book, topic desert THEN say sahara_desert_trip_morocco_starting_in_marrakesh
    support: 2
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000100#3]
  - rule: IF customer how_much_2, topic desert THEN say three_thousand_dollars
    support: 17
    probability: 0.7728
    alternatives: {fourteen_nights: 0.1921}
    source: compiled
    evidence: [travel-agent-0-000017#9, travel-agent-0-000109#4, travel-agent-0-000130#10]
  - rule: IF customer how_long_is_that_one, topic desert THEN say fourteen_nights
    support: 11
    probability: 0.8197
    alternatives: {three_thousand_dollars: 0.1755}
    source: compiled
    evidence: [travel-agent-0-000070#6, travel-agent-0-000078#20, travel-agent-0-000144#12]
  - rule: IF customer where_exactly, topic desert THEN say sahara_desert_in_morocco_starting_in_marrakesh
    support: 5
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000121#3, travel-agent-0-000183#22]
  - rule: IF customer how_which_does_these_one_cost, topic desert THEN say flights_the_camel_tent_camps_and_all_meals
    support: 2
    probability: 0.2279
    alternatives: {sahara_desert_trip_morocco_starting_in_marrakesh: 0.2272, three_thousand_dollars: 0.2262, camel_trekking_sandboarding_and_stargazing: 0.1373}
    source: compiled
    evidence: [travel-agent-0-000027#4, travel-agent-0-000070#5, travel-agent-0-000097#3]
  - rule: IF customer where_go, topic desert THEN say sahara_desert_in_morocco_starting_in_marrakesh
    support: 7
    probability: 0.8553
    alternatives: {flights_the_camel_tent_camps_and_all_meals: 0.1447}
    source: compiled
    evidence: [travel-agent-0-000133#9, travel-agent-0-000171#7]
  - rule: IF customer what_can_i_do_on_that_package, topic desert THEN say camel_trekking_sandboarding_and_stargazing
    support: 5
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000162#8, travel-agent-0-000183#10]
  - rule: IF customer sure_kind_or_cabin, topic desert THEN say camel_trekking_sandboarding_and_stargazing
    support: 3
    probability: 0.3642
    alternatives: {flights_the_camel_tent_camps_and_all_meals: 0.217, three_thousand_dollars: 0.1902, anything_else: 0.1337}
    source: compiled
    evidence: [travel-agent-0-000026#7, travel-agent-0-000100#7, travel-agent-0-000176#9]
  - rule: IF unknown, topic desert THEN say camel_trekking_sandboarding_and_stargazing
    support: 27
    probability: 0.1528
    alternatives: {group_of_eight_travelers_with_a_desert_survival: 0.1493, sahara_desert_trip_morocco_starting_in_marrakesh: 0.1405, fourteen_nights: 0.1348}
    source: compiled
    evidence: [travel-agent-0-000001#9, travel-agent-0-000001#14, travel-agent-0-000001#20]
  # topic antarctica (its words: antarctica, cruise, boat, antarctic)
  - rule: IF customer what, topic antarctica THEN say penguin_watching_kayaking_among_icebergs
    support: 112
    probability: 0.839
    alternatives: {about_a_hundred_passengers_and_a_team: 0.161}
    source: compiled
    evidence: [travel-agent-0-000007#8, travel-agent-0-000015#13, travel-agent-0-000018#8]
  - rule: IF customer good_or_hey, topic antarctica THEN say ten_days
    support: 10
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000020#4, travel-agent-0-000022#3, travel-agent-0-000092#3]
  - rule: IF customer how_much, topic antarctica THEN say eight_thousand_dollars
    support: 97
    probability: 0.8079
    alternatives: {ten_days: 0.1921}
    source: compiled
    evidence: [travel-agent-0-000001#6, travel-agent-0-000018#10, travel-agent-0-000022#8]
  - rule: IF customer how_long, topic antarctica THEN say ten_days
    support: 87
    probability: 0.6733
    alternatives: {lasts_ten_days: 0.1667, eight_thousand_dollars: 0.1601}
    source: compiled
    evidence: [travel-agent-0-000002#7, travel-agent-0-000006#4, travel-agent-0-000013#3]
  - rule: IF customer who, topic antarctica THEN say about_a_hundred_passengers_and_a_team
    support: 81
    probability: 0.4889
    alternatives: {about_a_hundred_passengers_and_a_team_can: 0.3262, about_a_hundred_passengers_and_a_team_decide: 0.1849}
    source: compiled
    evidence: [travel-agent-0-000000#4, travel-agent-0-000002#9, travel-agent-0-000015#14]
  - rule: IF customer what_2, topic antarctica THEN say cabin_all_meals_and_the_expedition_gear
    support: 64
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000008#4, travel-agent-0-000021#9, travel-agent-0-000023#8]
  - rule: IF customer about_the_london, topic antarctica THEN say antarctic_cruise_peninsula_sailing_from_ushuaia
    support: 60
    probability: 0.8141
    alternatives: {antarctic_peninsula_sailing_from_ushuaia: 0.1859}
    source: compiled
    evidence: [travel-agent-0-000000#3, travel-agent-0-000006#3, travel-agent-0-000025#2]
  - rule: IF customer where, topic antarctica THEN say antarctic_peninsula_sailing_from_ushuaia
    support: 64
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000019#6, travel-agent-0-000021#10, travel-agent-0-000022#13]
  - rule: IF customer desert, topic antarctica THEN say antarctic_cruise_peninsula_sailing_from_ushuaia
    support: 57
    probability: 0.8342
    alternatives: {antarctic_peninsula_sailing_from_ushuaia: 0.1658}
    source: compiled
    evidence: [travel-agent-0-000002#6, travel-agent-0-000009#5, travel-agent-0-000126#2]
  - rule: IF customer trip, topic antarctica THEN say about_a_hundred_passengers_and_a_team
    support: 33
    probability: 0.4862
    alternatives: {about_a_hundred_passengers_and_a_team_can: 0.3336, about_a_hundred_passengers_and_a_team_decide: 0.1802}
    source: compiled
    evidence: [travel-agent-0-000001#4, travel-agent-0-000019#5, travel-agent-0-000023#3]
  - rule: IF customer length, topic antarctica THEN say ten_days
    support: 22
    probability: 0.5764
    alternatives: {eight_thousand_dollars: 0.1627, lasts_ten_days: 0.1579, antarctic_cruise_peninsula_sailing_from_ushuaia: 0.1031}
    source: compiled
    evidence: [travel-agent-0-000023#6, travel-agent-0-000035#5, travel-agent-0-000054#4]
  - rule: IF customer where_would_take, topic antarctica THEN say antarctic_peninsula_sailing_from_ushuaia
    support: 20
    probability: 0.7338
    alternatives: {antarctic_cruise_peninsula_sailing_from_ushuaia: 0.1424, eight_thousand_dollars: 0.1238}
    source: compiled
    evidence: [travel-agent-0-000001#37, travel-agent-0-000018#7, travel-agent-0-000023#14]
  - rule: IF customer where_is_the_trip_again, topic antarctica THEN say antarctic_peninsula_sailing_from_ushuaia
    support: 16
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000009#6, travel-agent-0-000022#7, travel-agent-0-000129#9]
  - rule: IF customer how_much_2, topic antarctica THEN say eight_thousand_dollars
    support: 17
    probability: 0.8106
    alternatives: {ten_days: 0.1894}
    source: compiled
    evidence: [travel-agent-0-000020#6, travel-agent-0-000071#9]
  - rule: IF customer what_is_the_price, topic antarctica THEN say eight_thousand_dollars
    support: 17
    probability: 0.8055
    alternatives: {ten_days: 0.1945}
    source: compiled
    evidence: [travel-agent-0-000023#9, travel-agent-0-000073#4, travel-agent-0-000078#13]
  - rule: IF customer what_one, topic antarctica THEN say penguin_watching_kayaking_among_icebergs
    support: 12
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000007#9]
  - rule: IF customer what_comes, topic antarctica THEN say cabin_all_meals_and_the_expedition_gear
    support: 10
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000110#11]
  - rule: IF customer how_much_is_the_desert, topic antarctica THEN say eight_thousand_dollars
    support: 5
    probability: 0.7268
    alternatives: {ten_days: 0.2732}
    source: compiled
    evidence: [travel-agent-0-000028#1, travel-agent-0-000078#24, travel-agent-0-000080#6]
  - rule: IF customer what_would_i_do_on_that_trip, topic antarctica THEN say penguin_watching_kayaking_among_icebergs
    support: 5
    probability: 0.6839
    alternatives: {ten_days: 0.1735, antarctic_peninsula_sailing_from_ushuaia: 0.1426}
    source: compiled
    evidence: [travel-agent-0-000078#3, travel-agent-0-000116#15, travel-agent-0-000166#4]
  - rule: IF customer what_about, topic antarctica THEN say antarctic_cruise_peninsula_sailing_from_ushuaia
    support: 8
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000036#2, travel-agent-0-000162#3]
  - rule: IF customer what_can_i_do_on_that_package, topic antarctica THEN say penguin_watching_kayaking_among_icebergs
    support: 5
    probability: 1.0
    source: compiled
    evidence: [travel-agent-0-000015#10, travel-agent-0-000015#11, travel-agent-0-000053#10]
  - rule: IF unknown, topic antarctica THEN say penguin_watching_kayaking_among_icebergs
    support: 27
    probability: 0.1489
    alternatives: {about_a_hundred_passengers_and_a_team: 0.1259, antarctic_cruise_peninsula_sailing_from_ushuaia: 0.1253, ten_days: 0.103}
    source: compiled
    evidence: [travel-agent-0-000004#3, travel-agent-0-000005#1, travel-agent-0-000011#7]
actions:
  thanks:
    role: customer
    says:
      - thanks for your help
      - bye
      - thanks bye
      - thank you goodbye
    size: 172
    examples:
      - for your helps
      - goodbye
      - thanks for your
  what:
    role: customer
    says:
      - what activities are there on that
      - what is there to do on that
      - what can i do on that
      - so what would i do on that
      - what can i do on the trip
      - what activities are there on the desert trip
      - so what would i do on it
      - what activities are there on this one
      - so what would i do on the trip
    size: 159
    examples:
      - what activities are there on that trip
      - what is there to do on it
      - what can i do on that one
      - so what would i do on that package
      - what can i do on the london trip
      - what activities are there on the trip
      - so what would i do on antarctica
      - what activities are there on this package
  nice_or_right_or_huh:
    role: customer
    says:
      - oh nice
      - right
      - uh huh
      - i see
      - hmm okay
      - okay
    size: 154
    examples:
      - nice
  good_or_hey:
    role: customer
    says:
      - hey
      - hi
      - hello
      - good morning
    size: 130
    examples:
      - good
  how_much:
    role: customer
    says:
      - what is the price of that package
      - how much is that
      - so uh what does that trip cost
      - okay how much is the trip
      - so uh what does the trip cost
      - how much does that cost
      - okay how much is this package
      - so uh what does that one cost
      - how much does the trip cost
    size: 128
    examples:
      - what is the price of that one
      - okay how much is that
      - so uh what does that package cost
      - how much is the trip
      - so uh what does the antarctica trip cost
      - how much does it cost
      - how much is this package
      - uh what does that one cost
  how_long:
    role: customer
    says:
      - how long is that trip
      - how many nights is that trip
      - okay and how long is the trip
      - um how long would the trip be
      - and the length of the trip
      - how long is this package
    size: 127
    examples:
      - how long is that
      - how many nights is that one
      - okay and how long is that package
      - um how long would the sahara desert trip be
      - and the length of the trip to london
      - how long is this one
      - how long is it
      - how many nights is this package
  who:
    role: customer
    says:
      - who else goes on that one
      - will there be other people on that
      - is it a group trip
      - who else goes on the trip
      - who would i be with on the trip
      - will there be other people on this one
      - who would i be with on this one
      - is that one a group trip
      - who else goes on this one
    size: 123
    examples:
      - who else goes on that trip
      - will there be other people on that package
      - a group trip
      - who else goes on the trip to london
      - who would i be with on the desert package
      - will there be other people on this package
      - who would i be with on this package
      - is this one a group trip
  something_or_love_adventure_and_extreme:
    role: customer
    says:
      - i want something really adventurous
      - i haven't decided anything yet
      - i'm looking for a crazy vacation
      - i'm a student so i don't have much money
      - i love adventure and extreme stuff
      - i am looking for something cheap i'm a student
      - i'm not sure what i want
    size: 113
    examples:
      - i love adventure and extreme
      - am looking for something cheap i'm a student
      - i'm not sure what
  what_2:
    role: customer
    says:
      - what comes with that one
      - what do i get with that
      - what is included in the london trip
      - does that package include meals
      - what do i get with this one
      - what do i get with the trip
      - does that one include meals
    size: 104
    examples:
      - what comes with that trip
      - what do i get with that one
      - what is included in the trip
      - does this package include meals
      - what do i get with this package
      - does this one include meals
      - what comes with that
  about_the_london:
    role: customer
    says:
      - tell me about the london trip
      - can you tell me more about london
      - what about the city break in london
      - tell me about london
      - i'm interested in london
      - what about the trip to london
      - i'm interested in the london package
      - so um the london trip what is that like
      - what about the london package
      - so um the city break in london what is that like
      - what about london
    size: 98
    examples:
      - tell me about the london package
      - can you tell me more about antarctica
      - tell me about the city break in london
      - tell me about antarctica
      - i'm interested in
      - tell me about the trip to london
      - i'm interested in the london trip
      - so um the trip to london what is that like
  where:
    role: customer
    says:
      - where exactly is that
      - so where is that one
      - where is that again
      - where does that trip go
      - where does the trip go
      - uh where would that package take me
      - so where is that package
    size: 96
    examples:
      - where exactly is that trip
      - so where is that
      - where is that trip again
      - where does that go
      - where does the london trip go
      - so where is than package
      - where exactly is that package
      - so where is this one
  what_3:
    role: customer
    says:
      - uh what's available
      - what trips do you have
      - what kind of packages do you offer
      - what vacations do you have
    size: 92
    examples:
      - what's available
      - what trips do you
      - what kind of packages do
      - do you have
      - packages do you offer
  desert:
    role: customer
    says:
      - can you tell me more about the sahara desert
      - i'm interested in the desert trip
      - so um the sahara desert what is that like
      - tell me about the sahara desert trip
      - what about the sahara desert
      - tell me about the desert trip
      - so um the desert package what is that like
    size: 89
    examples:
      - can you tell me more about the desert package
      - i'm interested in the desert package
      - so um the sahara desert trip what is that like
      - tell me about the sahara
      - what about the sahara
      - tell me about the desert package
      - so um the london package what is that like
      - can you tell me more about the sahara
  trip:
    role: customer
    says:
      - who would i be with on that
      - will there be other people on the trip
      - is that package a group trip
      - is the trip a group trip
    size: 57
    examples:
      - who would i be with on that package
      - will there be other people on the trip to london
      - is this package a group trip
      - is the sahara desert trip a group trip
      - who would i be with on it
      - will there be other people on the sahara desert
      - is the desert package a group trip
      - who would i be with on that trip
  hello_how:
    role: customer
    says:
      - hello how are you
      - hi there
    size: 55
    examples:
      - hello how are
  what_is_included:
    role: customer
    says:
      - what is included in that one
      - does that trip include meals
      - what is included in this package
    size: 53
    examples:
      - what is included in that
      - does the trip include meals
      - what is included in this one
      - what is included in that package
      - what is included in that trip
      - at is included in that one
  cruise:
    role: customer
    says:
      - tell me about the antarctic cruise
      - tell me about the boat cruise to antarctica
      - so um the boat cruise to antarctica what is that like
      - what about the antarctica trip
      - so um the antarctic cruise what is that like
      - can you tell me more about the antarctica trip
    size: 51
    examples:
      - what about the antarctic cruise
      - what about the boat cruise to antarctica
      - so um antarctica what is that like
      - about the antarctica trip
      - so um the antarctic cruise what is
      - interested in the boat cruise to antarctica
  guess_i_ll_go:
    role: customer
    says:
      - okay i guess i'll go with the sahara desert
      - i'd like to book the london package
    size: 44
    examples:
      - okay i guess i'll go with the sahara desert trip
      - i'd like to book london
      - okay i guess i'll go with the sahara
      - i'd like to book the desert package
      - okay i guess i'll go with the antarctica trip
      - i'd like to book the cruise
      - okay i guess i'll go with the trip to london
      - okay i guess i'll go with
  length:
    role: customer
    says:
      - and the length of that one
      - um how long would that one be
      - okay and how is that
    size: 42
    examples:
      - and the length of that trip
      - um how long would that be
      - how is that
      - and the length of
      - um how long would that trip be
      - and the length of it
      - and the length of this package
  ll:
    role: customer
    says:
      - i'll come back later
      - i'll think about it
    size: 38
    examples:
      - come back later
      - i'll think about
      - i'll come back after
      - think about it
      - i'll come
  where_would_take:
    role: customer
    says:
      - uh where would that trip take me
      - uh where would this package take me
      - so where is the trip to london
    size: 37
    examples:
      - uh where would that one take me
      - uh where would the london package take me
      - where exactly is the trip to london
      - uh where would the antarctica trip take me
      - so where is the trip
      - uh where would the trip take me
  budget_is_pretty_small:
    role: customer
    says:
      - my budget is pretty small
      - i'm just collecting some information
    size: 35
  let_s_book:
    role: customer
    says:
      - let's book the sahara
      - i think i'll take the desert trip
    size: 28
    examples:
      - let's book the sahara desert
      - i think i'll take the desert package
      - let's book the sahara desert trip
      - i think i'll take the sahara desert
      - let's book the cruise
      - i think i'll take
      - let's book the desert trip
      - let's book the antarctica trip
  where_is_the_trip_again:
    role: customer
    says:
      - where is the trip again
      - so where is it
      - where does it go
    size: 23
    examples:
      - where is the desert trip again
      - where is the london trip again
  need_some_time:
    role: customer
    says: i need some time to decide
    size: 22
    examples:
      - i need some time to
      - i need some time
  let_me_think_it_over:
    role: customer
    says: let me think it over
    size: 21
    examples:
      - let come think it over
  how_much_2:
    role: customer
    says:
      - okay how much is it
      - how much does this package cost
    size: 20
    examples:
      - how much is it
      - know much does this package cost
      - how much does this one cost
  what_is_the_price:
    role: customer
    says:
      - what is the price of the trip
      - okay how much is that package
    size: 19
    examples:
      - what is the price of the sahara
      - how much is that package
      - what is the price of the desert trip
      - what is the price of the cruise
      - what is the price of the sahara desert trip
      - what is the price of the sahara desert
  let_s_book_london:
    role: customer
    says:
      - let's book the trip to london
      - let's book the city break in london
    size: 17
    examples:
      - let's book the london package
      - i'd like to book the city break in london
      - let's book the london trip
  what_one:
    role: customer
    says:
      - what can i do on this one
      - so what would i do on this package
    size: 16
    examples:
      - so what would i do on this one
  what_comes:
    role: customer
    says:
      - what comes with the trip
      - does the sahara desert include meals
    size: 15
    examples:
      - what comes with the sahara
      - does the sahara desert trip include meals
      - what comes with the desert trip
      - what comes with the it
      - what comes with the sahara desert trip
  how_long_is_that_one:
    role: customer
    says:
      - how long is that one
      - um how long would this package be
    size: 14
    examples:
      - okay and how long is that one
      - um how long would this one
      - and how long is that one
      - how long would this one be
  where_exactly:
    role: customer
    says: where exactly is this one
    size: 12
    examples:
      - where exactly is this package
  how_which_does_these_one_cost:
    role: customer
    says: how which does these one cost
    size: 11
  where_go:
    role: customer
    says: where does this package go
    size: 10
    examples:
      - where does this one go
  how_much_is_the_desert:
    role: customer
    says: how much is the desert package
    size: 9
    examples:
      - okay how much is the desert package
      - how much is the desert trip
      - how much is the desert you trip
      - how much is the sahara desert
      - okay how much is the sahara desert trip
  what_would_i_do_on_that_trip:
    role: customer
    says: so what would i do on that trip
    size: 9
    examples:
      - what would i do on that trip
  what_about:
    role: customer
    says: what about the desert
    size: 9
    examples:
      - what about the desert package
      - what about the
      - what about the cruise
      - what about the desert trip
      - what about the city
  what_can_i_do_on_that_package:
    role: customer
    says: what can i do on that package
    size: 8
    examples:
      - can i do on that package
      - what can do on that package
  sure_kind_or_cabin:
    role: customer
    says: sure kind or cabin him
    size: 7
  boat_cruise_to_antarctica:
    role: customer
    says: how many nights is the boat cruise to antarctica
    size: 6
    examples:
      - where is the boat cruise to antarctica again
  gear_sahara_trip_includes_later:
    role: customer
    says: gear sahara trip includes later
    size: 6
  plenty:
    role: customer
    says: the plenty of it
    size: 6
  um:
    role: customer
    says: um
    size: 6
  what_is_her_to_no_on_this_one:
    role: customer
    says: what is her to no on this one
    size: 5
  what_boat_cruise_to_antarctica:
    role: customer
    says: so what would i do on the boat cruise to antarctica
    size: 5
    examples:
      - what can i do on the boat cruise to antarctica
  thanks_2:
    role: agent
    says:
      - thanks for stopping by
      - thank you for coming have a great day
      - bye have a nice day
    size: 174
    examples:
      - for stopping by
      - thank you for coming have a great
      - have a nice day
      - thanks for
      - thank you for coming have a
      - bye have a day
      - you for coming have a great day
  how_can_i_help:
    role: agent
    says:
      - good morning what can i do for you
      - hello welcome how can i help
      - hi how can i help
      - hi there how can i help you today
    size: 160
    examples:
      - good morning what can i do for
      - hello welcome how can i
      - how can i help
      - hi there how can i help you
      - what can i do for you
      - hello welcome how can help
      - his how can i help
      - hi how can i help you today
  anything_else:
    role: agent
    says:
      - do you have any other questions
      - is there anything else you would like to know
      - anything else
    size: 140
    examples:
      - you have any other questions
      - there anything else you would like to know
      - do you have any other
      - is there anything else you would like to
      - have any other questions
      - is there anything else you would
  sure_no_or_understand_or_see:
    role: agent
    says:
      - i understand
      - okay i see
      - great let me help you with that
      - sure no problem
    size: 119
    examples:
      - okay i
      - sure no
      - no problem
  wonderful_let:
    role: agent
    says:
      - okay that's a great choice
      - wonderful let's get you booked
      - great choice i'll book it for you
    size: 98
    examples:
      - that's a great choice
      - wonderful let's get you looking
      - okay that's a great
      - wonderful let's get you
      - wonderful let's
  trips_the_sahara_desert_london_antarctic_cruise:
    role: agent
    says:
      - there are three trips the sahara desert trip, the london trip and the antarctic cruise
      - we have three packages the sahara desert trip, the london trip and the antarctic cruise
      - right now we offer the sahara desert trip, the london trip and the antarctic cruise
    size: 96
    examples:
      - three trips the sahara desert trip, the london trip and the antarctic cruise
      - three packages the sahara desert trip, the london trip and the antarctic cruise
      - right now we offer the sahara desert the london trip and the antarctic cruise so
      - there are three trips the sahara desert trip, the london trip and
      - we have three packages the sahara desert trip, the london trip and
      - we offer the sahara desert trip, the london trip and them antarctic cruise
      - there are three trips the sahara desert trip, london trip and the antarctic cruise
      - three packages the sahara desert the london trip and the antarctic cruise
  museums_a_west_end_show_and_a_cruise:
    role: agent
    says:
      - there is museums a west end show and a cruise on the thames
      - the highlights are museums a west end show and a cruise on the thames
      - you can enjoy museums a west end show and a cruise on the thames
      - there is museums a west end show and a cruise on the thames which is perfect for an adventurer
    size: 84
    examples:
      - museums a west end show and a cruise on the thames
      - the highlights are museums a west end she and a cruise on the thames
      - enjoy museums a west end show and a cruise on the thames
      - you can enjoy museums a west end show and a cruise on the thames which is perfect for an adventurer
      - there is museums a west end show and a cruise on the
  sahara_desert_trip_morocco_starting_in_marrakesh:
    role: agent
    says:
      - the sahara desert trip goes to the sahara desert in morocco starting in marrakesh it's a great trip
      - the sahara desert trip takes you to the sahara desert in morocco starting in marrakesh
    size: 82
    examples:
      - desert trip takes you to the sahara desert in morocco starting in marrakesh
      - the sahara desert trip takes you to the sahara desert in morocco
      - the ushuaia desert trip takes you to the sahara desert in morocco starting in marrakesh
      - the sahara desert trip thames you to the sahara desert in morocco starting in marrakesh
  fourteen_nights:
    role: agent
    says:
      - fourteen nights
      - the trip is fourteen nights
      - that is fourteen nights
      - it lasts fourteen nights
    size: 81
    examples:
      - nights
      - the trip is fourteen eight
      - that is fourteen
      - it lasts fourteen eight
      - fourteen nights a
  london_trip_central_england:
    role: agent
    says:
      - sure the london trip visits central london in england
      - the london trip goes to central london in england it's a great trip
      - the london trip takes you to central london in england
    size: 80
    examples:
      - sure the london trip visits central long in
      - the london trip takes you
      - the trip takes you to central london england
  three_thousand_dollars:
    role: agent
    says:
      - it costs three thousand dollars
      - that is three thousand dollars
      - three thousand dollars in total
      - the price is three thousand dollars
    size: 73
    examples:
      - fit costs three thousand dollars
      - three thousand dollars
      - three thousand dollars in
      - it costs three thousand dollars i
      - that is three thousand
  group_of_eight_travelers_with_a_desert_survival:
    role: agent
    says:
      - a group of eight travelers with a desert survival guide
      - you will be with a group of eight travelers with a desert survival guide
    size: 70
    examples:
      - it is a group of eight travelers with a desert survival guide
      - will be with a group of eight travelers with a desert survival guide
      - a group of eight travelers with a desert survival guide if that helps you decide
      - you will be with a group of eight travelers with a desert survival
      - fit is a group of eight travelers with a desert survival guide
      - it is a group of eight travelers with a desert survival guide if that helps you decide
      - a group on eight travelers with a desert survival guide
      - you will he with a group on eight travelers with a desert survival guide
  sure_come_back:
    role: agent
    says:
      - sure come back any time
      - of course here is a brochure
      - no problem take your time
    size: 70
    examples:
      - sure come back
  camel_trekking_sandboarding_and_stargazing:
    role: agent
    says:
      - camel trekking sandboarding and stargazing
      - there is camel trekking sandboarding and stargazing
      - you can enjoy camel trekking sandboarding and stargazing
    size: 70
    examples:
      - the highlights are camel trekking sandboarding and stargazing
      - you can enjoy camel trekking sandboarding end stargazing
      - camel trekking sandboarding
  travel_on_your_own_with_a_city_guide:
    role: agent
    says:
      - you travel on your own with a city guide on the first day
      - you will be with you travel on your own with a city guide on the first day
    size: 68
    examples:
      - it is you travel on your own with a city guide on the first day
      - your own with a city guide on the first day
      - you travel on your own with a city guide on the first day just so you can compare
  central_london_in_england:
    role: agent
    says:
      - central london in england
      - it goes to central london in england
      - that is central london in england
      - you would be in central london in england
    size: 68
    examples:
      - london in england
      - would be in central london in england
  antarctic_cruise_peninsula_sailing_from_ushuaia:
    role: agent
    says:
      - the antarctic cruise takes you to the antarctic peninsula sailing from ushuaia
      - sure the antarctic cruise visits the antarctic peninsula sailing from ushuaia
      - the antarctic cruise goes to the antarctic peninsula sailing from ushuaia it's a great trip
    size: 67
    examples:
      - them antarctic cruise takes you to the antarctic peninsula sailing from ushuaia
      - sure the antarctic cruise visits the antarctic peninsula
      - takes you to the antarctic peninsula sailing from ushuaia
      - are the antarctic cruise visits the antarctic peninsula sailing ushuaia
      - the antarctic cruise takes you to the antarctic peninsula sailing group ushuaia
  sahara_desert_in_morocco_starting_in_marrakesh:
    role: agent
    says:
      - it goes to the sahara desert in morocco starting in marrakesh
      - the sahara desert in morocco starting in marrakesh
      - that is the sahara desert in morocco starting in marrakesh
      - you would be in the sahara desert in morocco starting in marrakesh
      - the sahara desert in morocco starting in marrakesh which is perfect for an adventurer
      - it goes to the sahara desert in morocco starting in marrakesh so you will get plenty of adventure
    size: 67
    examples:
      - it a goes to the sahara desert in morocco starting in marrakesh
      - to the sahara desert in morocco starting in marrakesh
      - that is the sahara desert
      - it goes to the sahara desert in morocco starting in marrakesh which is perfect for an adventurer
      - the sahara desert in morocco starting in
  flights_a_central_hotel_and_one_theater_ticket:
    role: agent
    says:
      - you get flights a central hotel and one theater ticket
      - flights a central hotel and one theater ticket are included
      - that includes flights a central hotel and one theater ticket
      - it comes with flights a central hotel and one theater ticket
    size: 67
    examples:
      - flights a central hotel and one theater ticket
      - flights a central hotel and one theater ticket are included so it should fit your budget
      - that includes flights a central hotel and one
  flights_the_camel_tent_camps_and_all_meals:
    role: agent
    says:
      - it comes with flights the camel caravan tent camps and all meals
      - that includes flights the camel caravan tent camps and all meals
      - you get flights the camel caravan tent camps and all meals
    size: 65
    examples:
      - flights the camel caravan tent camps and all meals are included
      - get flights the camel caravan tent camps and all meals
      - that includes flights the camel tent camps and all meals
      - flights the camel caravan tent camps and all meals
  twelve_hundred_dollars:
    role: agent
    says:
      - the price is twelve hundred dollars
      - that is twelve hundred dollars
      - it costs twelve hundred dollars
      - twelve hundred dollars in total
    size: 64
    examples:
      - the price is there hundred dollars
      - that is twelve hundred
      - twelve hundred dollars in today
      - twelve hundred dollars total
  five_nights:
    role: agent
    says:
      - five nights
      - it lasts five nights
      - that is five nights
      - the trip is five nights
    size: 63
    examples:
      - lasts five nights
  penguin_watching_kayaking_among_icebergs:
    role: agent
    says:
      - penguin watching kayaking among icebergs and zodiac landings
      - the highlights are penguin watching kayaking among icebergs and zodiac landings
      - you can enjoy penguin watching kayaking among icebergs and zodiac landings
      - are penguin watching kayaking among icebergs and zodiac landings which is perfect for an adventurer
    size: 56
    examples:
      - there is penguin watching kayaking among icebergs and zodiac landings
      - then highlights are penguin watching kayaking among icebergs and zodiac london
      - enjoy penguin watching kayaking among icebergs and zodiac landings
      - penguin watching kayaking among icebergs and zodiac landings which is perfect for an adventurer
      - there is penguin watching kayaking among icebergs and today landings
      - there is penguin watching kayaking among
  eight_thousand_dollars:
    role: agent
    says:
      - that is eight thousand dollars
      - it costs eight thousand dollars
      - eight thousand dollars in total
      - the price is eight thousand dollars
    size: 52
    examples:
      - that eight thousand dollars
      - costs eight thousand dollars
      - eight thousand dollars in today
      - the price is eight thousand compare
  antarctic_peninsula_sailing_from_ushuaia:
    role: agent
    says:
      - the antarctic peninsula sailing from ushuaia
      - you would be in the antarctic peninsula sailing from ushuaia so you will get plenty of adventure
      - that is the antarctic peninsula sailing from ushuaia
    size: 49
    examples:
      - it goes to the antarctic peninsula sailing from ushuaia
      - you would be in the antarctic peninsula sailing from ushuaia
      - that is the antarctic peninsula sailing ushuaia
      - antarctic peninsula sailing from ushuaia
      - the antarctic peninsula sailing from ushuaia so you will get plenty of adventure
      - it goes the antarctic peninsula sailing from ushuaia
      - sailing from ushuaia
  ten_days:
    role: agent
    says:
      - ten days
      - that is ten days just so you can compare
      - that is ten days
      - the trip is ten days
    size: 48
    examples:
      - ten day
      - it lasts ten days just so you can compare
      - the trip is ten day
      - that his ten days just so you can compare
  cabin_all_meals_and_the_expedition_gear:
    role: agent
    says:
      - your cabin all meals and the expedition gear are included
      - you get your cabin all meals and the expedition gear
    size: 41
    examples:
      - that includes your cabin all meals and the expedition gear
      - it comes with your cabin all meals and the expedition gear
  about_a_hundred_passengers_and_a_team:
    role: agent
    says:
      - it is about a hundred passengers and a team of naturalist guides
      - you will be with about a hundred passengers and a team of naturalist guides
    size: 38
    examples:
      - about a hundred passengers and a team of naturalist guides
      - you will be about a hundred passengers and a team of naturalist guides
      - passengers and a team of naturalist guides
      - you will bye with about as hundred passengers and a team of naturalist guides
  about_a_hundred_passengers_and_a_team_can:
    role: agent
    says: it is about a hundred passengers and a team of naturalist guides just so you can compare
    size: 10
    examples:
      - about a hundred passengers and a team of naturalist guides just so you can compare
      - you will be with about a hundred passengers and a team of naturalist guides just so you can compare
  about_a_hundred_passengers_and_a_team_decide:
    role: agent
    says: about a hundred passengers and a team of naturalist guides if that helps you decide
    size: 6
    examples:
      - it is about a hundred passengers and a team of naturalist guides if that helps you decide
  lasts_ten_days:
    role: agent
    says: it lasts ten days
    size: 5
    examples:
      - lasts ten days
