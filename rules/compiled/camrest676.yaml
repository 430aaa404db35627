# camrest676: compiled by cuecard from build/camrest676.jsonl (676 interactions, 2744 turns).
# 10 topics (pizzeria, bangkok, bennys, curry, chiquito, hut, lucky, binh, nirala, chop), 122 customer acts, 71 agent acts, 294 rules.
# Below: the topics (what moves the state to each: its triggers and words), the rules (those without a
# topic, then each topic's), and the acts (what each says, its size, examples).
# `cuecard show FILE` prints the rules as a table; `cuecard show FILE --action ACT` one act.
cuecard: 1
name: camrest676
description: Compiled by cuecard from build/camrest676.jsonl.
compiled:
  corpus: build/camrest676.jsonl
  corpus_sha256: e1bd58d48fa9996f9be899063fb448e586f9a0a742c32c755b3813c803d9d081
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
    interactions: 676
    turns: 2744
    customer_acts: 131
    agent_acts: 97
    customer_clustered: 0.9974
    agent_clustered: 0.9909
    topics: 10
    rules: 294
matcher:
  threshold: 0.2
  keyword_weight: 0.5
  prune: 0.2
  word_threshold: 0.25
topics:
  pizzeria:
    actions:
      - da_vinci_pizzeria_cheap_price_town
      - da_vinci_20_milton_road_chesterton
      - address_is_victoria_avenue_chesterton_and_phone
      - want_to_find_a_cheap_restaurant_part_of_town
      - found_two_they_are_da_vinci_pizzeria_and_royal
    triggers:
      - da_vinci_pizzeria_cheap_price_town
      - da_vinci_20_milton_road_chesterton
      - found_two_they_are_da_vinci_pizzeria_and_royal
      - address_is_victoria_avenue_chesterton_and_phone
  bangkok:
    actions:
      - bangkok_city_serves_thai_food_in_the_centre
      - city_24_green_street_phone_number
      - can_i_have_a_thai_instead
      - how_about_thai_food
    triggers:
      - bangkok_city_serves_thai_food_in_the_centre
      - city_24_green_street_phone_number
  bennys:
    actions:
      - frankie_and_bennys_italian_south_part_of_town
      - address_is_cambridge_leisure_park_clifton_way
      - phone_number_and_postcode_please
      - what_is_the_postcode
    triggers:
      - frankie_and_bennys_italian_south_part_of_town
      - address_is_cambridge_leisure_park_clifton_way
  curry:
    actions:
      - curry_451_newmarket_road_fen_ditton
      - preference
      - looking_restaurant_part_of_town
      - finders_corner_newmarket_road_number_is_01223
      - yu_garden_s_address_is_529_newmarket_road
      - yu_garden_is_a_chinese_restaurant_in_the_east
      - 529_newmarket_road_fen_01223_248882
      - grafton_hotel_619_newmarket_road_fen
      - pizza_hut_fen_ditton_their_phone_number
    triggers:
      - preference
      - curry_451_newmarket_road_fen_ditton
      - grafton_hotel_619_newmarket_road_fen
      - finders_corner_newmarket_road_number_is_01223
      - yu_garden_is_a_chinese_restaurant_in_the_east
      - 529_newmarket_road_fen_01223_248882
      - pizza_hut_fen_ditton_their_phone_number
      - yu_garden_s_address_is_529_newmarket_road
  chiquito:
    actions:
      - 2g_cambridge_leisure_park_cherry_hinton
      - chiquito_restaurant_bar_serves_mexican_food
    triggers:
      - 2g_cambridge_leisure_park_cherry_hinton
      - chiquito_restaurant_bar_serves_mexican_food
  hut:
    actions:
      - south_part_of_town_and_in_the_moderate_price
      - hotel_139_huntingdon_road_city_centre
      - moderately_priced_restaurant_in_the_south_part
      - address_is_cambridge_leisure_park_clifton_way_nandos
      - cow_pizza_kitchen_and_bar_is_a_moderately_priced
      - european
      - restaurant_part_of_town
      - address_is_quayside_off_bridge_street
    triggers:
      - south_part_of_town_and_in_the_moderate_price
      - hotel_139_huntingdon_road_city_centre
      - european
      - restaurant_part_of_town
      - cow_pizza_kitchen_and_bar_is_a_moderately_priced
      - address_is_cambridge_leisure_park_clifton_way_nandos
      - address_is_quayside_off_bridge_street
  lucky:
    actions:
      - lucky_star_is_also_a_cheap_restaurant
      - cambridge_leisure_park_clifton_way_cherry
      - two_restaurants_serving_portuguese_food_nandos
      - address_is_cambridge_phone_number_is_01223
      - no_restaurants_would
      - phone_number_for_the_lucky_star_is_01223_244277
    triggers:
      - address_is_cambridge_phone_number_is_01223
      - lucky_star_is_also_a_cheap_restaurant
      - cambridge_leisure_park_clifton_way_cherry
      - no_restaurants_would
      - two_restaurants_serving_portuguese_food_nandos
      - phone_number_for_the_lucky_star_is_01223_244277
  binh:
    actions:
      - thanh_binh_is_a_vietnamese_west_of_town
      - address_is_17_magdalene_street_city_centre
      - how_about_vietnamese_food
      - phone_number_is_01223_362456
    triggers:
      - address_is_17_magdalene_street_city_centre
      - thanh_binh_is_a_vietnamese_west_of_town
      - phone_number_is_01223_362456
  nirala:
    actions:
      - golden_wok_191_histon_road_chesterton
      - nirala_is_a_moderately_priced_restaurant
    triggers:
      - golden_wok_191_histon_road_chesterton
      - nirala_is_a_moderately_priced_restaurant
  chop:
    actions:
      - saint_johns_chop_house_serves_british
      - number_01223_located
      - meghna_restaurant_in_the_west_part_of_town
      - street_phone_number_is_01223
    triggers:
      - meghna_restaurant_in_the_west_part_of_town
      - number_01223_located
      - saint_johns_chop_house_serves_british
      - street_phone_number_is_01223
rules:
  # whatever the topic
  - rule: IF customer thank THEN say thank_3
    support: 334
    probability: 0.683
    source: compiled
    evidence: [camrest-train-3#3, camrest-train-4#3, camrest-train-5#3]
  - rule: IF customer looking_restaurant_part_of_town THEN say preference
    support: 124
    probability: 0.6169
    alternatives: {no_restaurants_would: 0.1841}
    source: compiled
    evidence: [camrest-train-4#0, camrest-train-6#0, camrest-train-8#0]
  - rule: IF customer restaurant_that_serves_food THEN say no_restaurants_would
    support: 54
    probability: 0.6136
    source: compiled
    evidence: [camrest-train-2#0, camrest-train-20#1, camrest-train-48#0]
  - rule: IF customer don_t_care THEN say preference
    support: 27
    probability: 0.3462
    alternatives: {restaurant_part_of_town: 0.2436}
    source: compiled
    evidence: [camrest-train-0#1, camrest-train-7#1, camrest-train-19#1]
  - rule: IF customer don_t_care, after no_restaurants_would THEN say restaurant_part_of_town
    support: 48
    probability: 0.3596
    alternatives: {preference: 0.1739}
    source: compiled
    evidence: [camrest-train-48#1, camrest-train-63#1, camrest-train-117#1]
  - rule: IF customer don_t_care, after thank_3 THEN say thank_3
    support: 39
    probability: 0.4695
    alternatives: {preference: 0.1244}
    source: compiled
    evidence: [camrest-train-267#4]
  - rule: IF customer don_t_care, after restaurant_part_of_town THEN say restaurant_part_of_town
    support: 26
    probability: 0.4001
    alternatives: {street_phone_number_is_01223: 0.2226}
    source: compiled
    evidence: [camrest-train-294#2, camrest-train-359#3, camrest-val-500#1]
  - rule: IF customer thank_help THEN say thank_3
    support: 11
    probability: 0.7857
    alternatives: {re_welcome_enjoy: 0.2143}
    source: compiled
    evidence: [camrest-train-1#4, camrest-train-47#5, camrest-train-49#2]
  - rule: IF customer anything_else THEN say preference
    support: 9
    probability: 0.2432
    alternatives: {no_restaurants_would: 0.1622, lucky_star_is_also_a_cheap_restaurant: 0.1081}
    source: compiled
    evidence: [camrest-train-26#1, camrest-train-28#4, camrest-train-65#1]
  - rule: IF customer anything_else, after street_phone_number_is_01223 THEN say thank_3
    support: 91
    probability: 0.4042
    alternatives: {no_restaurants_would: 0.1918, street_phone_number_is_01223: 0.1545}
    source: compiled
    evidence: [camrest-train-128#3, camrest-train-300#4, camrest-val-509#3]
  - rule: IF customer what_is_the_address_and_phone_number THEN say street_phone_number_is_01223
    support: 13
    probability: 0.3939
    alternatives: {city_24_green_street_phone_number: 0.1212}
    source: compiled
    evidence: [camrest-train-5#2, camrest-train-26#2, camrest-train-54#2]
  - rule: IF customer what_is_the_address_and_phone_number, after preference THEN say golden_wok_191_histon_road_chesterton
    support: 23
    probability: 0.1827
    alternatives: {curry_451_newmarket_road_fen_ditton: 0.1661, finders_corner_newmarket_road_number_is_01223: 0.1651, street_phone_number_is_01223: 0.1558}
    source: compiled
    evidence: [camrest-train-5#2, camrest-train-75#3, camrest-train-106#1]
  - rule: IF customer what_is_the_address_and_phone_number, after da_vinci_pizzeria_cheap_price_town THEN say da_vinci_20_milton_road_chesterton
    support: 13
    probability: 0.9408
    source: compiled
    evidence: [camrest-train-26#2, camrest-train-211#3]
  - rule: IF customer what_is_the_address_and_phone_number, after bangkok_city_serves_thai_food_in_the_centre THEN say city_24_green_street_phone_number
    support: 13
    probability: 0.9782
    source: compiled
    evidence: [camrest-train-239#1, camrest-train-280#1, camrest-val-493#2]
  - rule: IF customer what_is_the_address_and_phone_number, after thanh_binh_is_a_vietnamese_west_of_town THEN say address_is_17_magdalene_street_city_centre
    support: 10
    probability: 0.8674
    alternatives: {street_phone_number_is_01223: 0.1007}
    source: compiled
    evidence: [camrest-train-247#2, camrest-val-490#1]
  - rule: IF customer what_is_the_address_and_phone_number, after frankie_and_bennys_italian_south_part_of_town THEN say address_is_cambridge_leisure_park_clifton_way
    support: 5
    probability: 0.8944
    source: compiled
    evidence: [camrest-train-395#1]
  - rule: IF customer restaurant_on_the_west_town THEN say no_restaurants_would
    support: 20
    probability: 0.4651
    alternatives: {preference: 0.3953}
    source: compiled
    evidence: [camrest-train-1#0, camrest-train-11#0, camrest-train-23#0]
  - rule: IF customer what_is_the_phone_number THEN say street_phone_number_is_01223
    support: 7
    probability: 0.2188
    alternatives: {phone_number_is_01223_302010: 0.1562}
    source: compiled
    evidence: [camrest-train-6#2, camrest-train-50#3, camrest-train-119#1]
  - rule: IF customer what_is_the_phone_number, after da_vinci_20_milton_road_chesterton THEN say da_vinci_pizzeria_cheap_price_town
    support: 2
    probability: 0.6037
    alternatives: {anything_else_i_can_help: 0.1699}
    source: compiled
    evidence: [camrest-train-6#2, camrest-train-139#2]
  - rule: IF customer what_is_the_phone_number, after preference THEN say phone_number_is_01223_302010
    support: 11
    probability: 0.2143
    alternatives: {finders_corner_newmarket_road_number_is_01223: 0.1676, golden_wok_191_histon_road_chesterton: 0.1555, anything_else_i_can_help: 0.1136}
    source: compiled
    evidence: [camrest-train-50#3, camrest-train-218#1, camrest-train-234#2]
  - rule: IF customer can_i_get_the_address_and_phone_number THEN say street_phone_number_is_01223
    support: 9
    probability: 0.5
    alternatives: {hotel_139_huntingdon_road_city_centre: 0.1667, address_is_14_16_bridge_street_the_postcode: 0.1111, address_is_cambridge_phone_number_is_01223: 0.1111}
    source: compiled
    evidence: [camrest-train-20#2, camrest-train-41#0, camrest-train-47#3]
  - rule: IF customer can_i_get_the_address_and_phone_number, after yu_garden_is_a_chinese_restaurant_in_the_east THEN say 529_newmarket_road_fen_01223_248882
    support: 7
    probability: 0.8231
    source: compiled
    evidence: [camrest-val-439#3]
  - rule: IF customer can_i_get_the_address_and_phone_number, after bangkok_city_serves_thai_food_in_the_centre THEN say city_24_green_street_phone_number
    support: 13
    probability: 0.8243
    source: compiled
    evidence: [camrest-test-598#3]
  - rule: IF customer what_is_the_address THEN say cambridge_leisure_park_clifton_way_cherry
    support: 5
    probability: 0.1667
    alternatives: {da_vinci_20_milton_road_chesterton: 0.1, grafton_hotel_619_newmarket_road_fen: 0.1, restaurant_part_of_town: 0.1}
    source: compiled
    evidence: [camrest-train-4#2, camrest-train-13#2, camrest-train-19#4]
  - rule: IF customer what_is_the_address, after preference THEN say grafton_hotel_619_newmarket_road_fen
    support: 12
    probability: 0.2873
    alternatives: {golden_wok_191_histon_road_chesterton: 0.1598, finders_corner_newmarket_road_number_is_01223: 0.117}
    source: compiled
    evidence: [camrest-train-4#2, camrest-train-142#2, camrest-train-150#1]
  - rule: IF customer what_is_the_address, after thanh_binh_is_a_vietnamese_west_of_town THEN say address_is_17_magdalene_street_city_centre
    support: 10
    probability: 0.9337
    source: compiled
    evidence: [camrest-train-13#2, camrest-test-616#2]
  - rule: IF customer what_is_the_address, after da_vinci_pizzeria_cheap_price_town THEN say da_vinci_20_milton_road_chesterton
    support: 14
    probability: 0.956
    source: compiled
    evidence: [camrest-train-139#3, camrest-test-614#2]
  - rule: IF customer how_about_chinese THEN say preference
    support: 13
    probability: 0.4194
    alternatives: {yu_garden_is_a_chinese_restaurant_in_the_east: 0.2581, no_restaurants_would: 0.1613, restaurant_part_of_town: 0.1613}
    source: compiled
    evidence: [camrest-train-1#1, camrest-train-16#1, camrest-train-28#1]
  - rule: IF customer how_about_chinese, after preference THEN say yu_garden_is_a_chinese_restaurant_in_the_east
    support: 10
    probability: 0.411
    alternatives: {preference: 0.3185}
    source: compiled
    evidence: [camrest-train-16#1, camrest-train-216#1, camrest-train-387#1]
  - rule: IF customer any_other THEN say no_restaurants_would
    support: 6
    probability: 0.2609
    alternatives: {preference: 0.2609, restaurant_part_of_town: 0.1304}
    source: compiled
    evidence: [camrest-train-11#3, camrest-train-14#1, camrest-train-48#2]
  - rule: IF customer any_other, after bangkok_city_serves_thai_food_in_the_centre THEN say city_24_green_street_phone_number
    support: 13
    probability: 0.8967
    source: compiled
    evidence: [camrest-train-48#2]
  - rule: IF customer any_other, after preference THEN say preference
    support: 75
    probability: 0.2677
    alternatives: {nirala_is_a_moderately_priced_restaurant: 0.1295, restaurant_part_of_town: 0.1267, pizza_hut_fen_ditton_their_phone_number: 0.1236}
    source: compiled
    evidence: [camrest-train-59#1, camrest-train-214#1, camrest-train-349#2]
  - rule: IF customer any_other, after phone_number_is_01223_302010 THEN say thank_3
    support: 17
    probability: 0.509
    source: compiled
    evidence: [camrest-train-90#3]
  - rule: IF customer any_other, after restaurant_part_of_town THEN say restaurant_two_serves_french_food_and_is_located
    support: 3
    probability: 0.3265
    alternatives: {pizza_hut_fen_ditton_their_phone_number: 0.1463, serves_food_is_located_part_of_town: 0.1277, restaurant_part_of_town: 0.1233}
    source: compiled
    evidence: [camrest-train-137#3, camrest-train-291#2, camrest-train-341#1]
  - rule: IF customer doesn_t_matter THEN say preference
    support: 6
    probability: 0.6
    alternatives: {european: 0.2, no_restaurants_would: 0.2}
    source: compiled
    evidence: [camrest-train-94#2, camrest-train-115#1, camrest-train-204#1]
  - rule: IF customer doesn_t_matter, after no_restaurants_would THEN say no_restaurants_would
    support: 28
    probability: 0.1722
    alternatives: {preference: 0.125, saigon_city_serves_asian_oriental_food: 0.114}
    source: compiled
    evidence: [camrest-train-94#2, camrest-train-204#1, camrest-train-343#1]
  - rule: IF customer can_you_please_give_me_the_address THEN say street_phone_number_is_01223
    support: 6
    probability: 0.6667
    alternatives: {number_01223_located: 0.3333}
    source: compiled
    evidence: [camrest-train-11#2, camrest-train-22#3, camrest-train-22#5]
  - rule: IF customer can_you_please_give_me_the_address, after meghna_restaurant_in_the_west_part_of_town THEN say number_01223_located
    support: 14
    probability: 0.7976
    alternatives: {meghna_restaurant_in_the_west_part_of_town: 0.1357}
    source: compiled
    evidence: [camrest-train-11#2, camrest-train-22#3, camrest-train-116#4]
  - rule: IF customer can_you_please_give_me_the_address, after da_vinci_pizzeria_cheap_price_town THEN say da_vinci_20_milton_road_chesterton
    support: 13
    probability: 0.9202
    source: compiled
    evidence: [camrest-train-296#2]
  - rule: IF customer can_you_please_give_me_the_address, after frankie_and_bennys_italian_south_part_of_town THEN say address_is_cambridge_leisure_park_clifton_way
    support: 5
    probability: 0.9306
    source: compiled
    evidence: [camrest-train-380#3]
  - rule: IF customer can_you_please_give_me_the_address, after bangkok_city_serves_thai_food_in_the_centre THEN say city_24_green_street_phone_number
    support: 13
    probability: 0.9305
    source: compiled
    evidence: [camrest-val-497#2]
  - rule: IF customer goodbye THEN say thank_3
    support: 25
    probability: 0.9259
    source: compiled
    evidence: [camrest-train-2#3, camrest-train-90#4, camrest-train-125#4]
  - rule: IF customer moderately_priced_restaurant_in_the_south_part THEN say preference
    support: 12
    probability: 0.3333
    alternatives: {south_part_of_town_and_in_the_moderate_price: 0.3056, no_restaurants_would: 0.1111}
    source: compiled
    evidence: [camrest-train-27#0, camrest-train-69#0, camrest-train-88#0]
  - rule: IF customer looking_restaurant_in_the_west_part_of_town THEN say preference
    support: 11
    probability: 0.5789
    alternatives: {la_margherita_is_an_italian_restaurant_west: 0.1579, no_restaurants_would: 0.1579, european: 0.1053}
    source: compiled
    evidence: [camrest-train-30#0, camrest-train-32#0, camrest-train-39#0]
  - rule: IF customer how_about_indian_food THEN say preference
    support: 9
    probability: 0.6923
    alternatives: {serve_italian_food: 0.1538, street_phone_number_is_01223: 0.1538}
    source: compiled
    evidence: [camrest-train-41#1, camrest-train-118#1, camrest-train-127#1]
  - rule: IF customer how_about_asian_oriental THEN say saigon_city_serves_asian_oriental_food
    support: 14
    probability: 0.7368
    alternatives: {street_phone_number_is_01223: 0.1579, preference: 0.1053}
    source: compiled
    evidence: [camrest-train-5#1, camrest-train-55#1, camrest-train-128#1]
  - rule: IF customer please THEN say chesterton_do_you_need_any_other_information
    support: 2
    probability: 0.25
    alternatives: {golden_wok_191_histon_road_chesterton: 0.25, preference: 0.25, street_phone_number_is_01223: 0.25}
    source: compiled
    evidence: [camrest-train-75#1, camrest-train-96#2, camrest-train-99#2]
  - rule: IF customer please, after da_vinci_pizzeria_cheap_price_town THEN say da_vinci_20_milton_road_chesterton
    support: 13
    probability: 0.8942
    source: compiled
    evidence: [camrest-test-642#1]
  - rule: IF customer not_care_about THEN say restaurant_part_of_town
    support: 6
    probability: 0.5
    alternatives: {no_restaurants_would: 0.3333, preference: 0.1667}
    source: compiled
    evidence: [camrest-train-3#1, camrest-train-21#2, camrest-train-46#1]
  - rule: IF customer will_be_all_thank THEN say thank_3
    support: 17
    probability: 0.7083
    alternatives: {thank_you_and_good_bye_2: 0.125}
    source: compiled
    evidence: [camrest-train-6#3, camrest-train-127#2, camrest-train-130#2]
  - rule: IF customer tell_me_the_address_and_phone_number THEN say street_phone_number_is_01223
    support: 12
    probability: 0.6
    alternatives: {golden_wok_191_histon_road_chesterton: 0.2, finders_corner_newmarket_road_number_is_01223: 0.1, no_restaurants_would: 0.1}
    source: compiled
    evidence: [camrest-train-33#0, camrest-train-46#3, camrest-train-55#2]
  - rule: IF customer tell_me_the_address_and_phone_number, after preference THEN say golden_wok_191_histon_road_chesterton
    support: 24
    probability: 0.3379
    alternatives: {finders_corner_newmarket_road_number_is_01223: 0.1899, lucky_star_is_also_a_cheap_restaurant: 0.1158}
    source: compiled
    evidence: [camrest-train-92#2, camrest-val-461#1, camrest-val-505#2]
  - rule: IF customer tell_me_the_address_and_phone_number, after thanh_binh_is_a_vietnamese_west_of_town THEN say address_is_17_magdalene_street_city_centre
    support: 10
    probability: 0.778
    alternatives: {street_phone_number_is_01223: 0.1802}
    source: compiled
    evidence: [camrest-train-238#3]
  - rule: IF customer tell_me_the_address_and_phone_number, after yu_garden_is_a_chinese_restaurant_in_the_east THEN say 529_newmarket_road_fen_01223_248882
    support: 7
    probability: 0.9224
    source: compiled
    evidence: [camrest-val-463#3]
  - rule: IF customer what_is_the_address_price_range THEN say city_24_green_street_phone_number
    support: 4
    probability: 0.3636
    alternatives: {street_phone_number_is_01223: 0.2727, anything_else_i_can_help: 0.1818, phone_number_is_01223_302010: 0.1818}
    source: compiled
    evidence: [camrest-train-51#2, camrest-train-78#3, camrest-train-80#2]
  - rule: IF customer what_is_the_address_price_range, after little_seoul_restaurant_korean THEN say street_phone_number_is_01223
    support: 12
    probability: 0.7282
    alternatives: {anything_else_i_can_help: 0.1601}
    source: compiled
    evidence: [camrest-train-391#2]
  - rule: IF customer what_is_the_address_phone_number_and_postcode THEN say address_is_14_16_bridge_street_the_postcode
    support: 4
    probability: 0.5
    alternatives: {529_newmarket_road_fen_01223_248882: 0.25, street_phone_number_is_01223: 0.25}
    source: compiled
    evidence: [camrest-train-14#2, camrest-train-15#1, camrest-train-15#2]
  - rule: IF customer what_is_the_address_phone_number_and_postcode, after yu_garden_is_a_chinese_restaurant_in_the_east THEN say 529_newmarket_road_fen_01223_248882
    support: 7
    probability: 0.9791
    source: compiled
    evidence: [camrest-train-233#2, camrest-train-252#2]
  - rule: IF customer what_is_the_address_phone_number_and_postcode, after little_seoul_restaurant_korean THEN say street_phone_number_is_01223
    support: 11
    probability: 0.8323
    source: compiled
    evidence: [camrest-val-478#1]
  - rule: IF customer phone_number_and_postcode_please THEN say postcode
    support: 4
    probability: 0.6667
    alternatives: {address_is_14_16_bridge_street_the_postcode: 0.3333}
    source: compiled
    evidence: [camrest-train-62#1, camrest-train-100#2, camrest-train-325#3]
  - rule: IF customer phone_number_and_postcode_please, after yu_garden_is_a_chinese_restaurant_in_the_east THEN say 529_newmarket_road_fen_01223_248882
    support: 7
    probability: 0.9603
    source: compiled
    evidence: [camrest-test-597#2]
  - rule: IF customer what_is_the_phone_number_and_area THEN say located_in_the_north_part_of_town
    support: 6
    probability: 0.5
    alternatives: {little_seoul_restaurant_korean: 0.1667, phone_number_is_01223_302010: 0.1667, street_phone_number_is_01223: 0.1667}
    source: compiled
    evidence: [camrest-train-1#3, camrest-train-19#5, camrest-train-47#4]
  - rule: IF customer what_is_the_phone_number_and_area, after saigon_city_serves_asian_oriental_food THEN say street_phone_number_is_01223
    support: 15
    probability: 0.5093
    alternatives: {located_in_the_north_part_of_town: 0.4499}
    source: compiled
    evidence: [camrest-train-334#2, camrest-train-355#2, camrest-val-466#2]
  - rule: IF customer what_is_the_phone_number_and_area, after la_spanish_restaurant_centre_price THEN say address_is_14_16_bridge_street_the_postcode
    support: 8
    probability: 0.7735
    alternatives: {street_phone_number_is_01223: 0.169}
    source: compiled
    evidence: [camrest-test-618#1]
  - rule: IF customer can_you_give_me_the_address_and_phone_number THEN say cambridge_leisure_park_clifton_way_cherry
    support: 2
    probability: 0.2
    alternatives: {curry_451_newmarket_road_fen_ditton: 0.2, hotel_139_huntingdon_road_city_centre: 0.2, phone_number_is_01223_368786_may_i_help: 0.2}
    source: compiled
    evidence: [camrest-train-6#1, camrest-train-9#1, camrest-train-12#2]
  - rule: IF customer can_you_give_me_the_address_and_phone_number, after preference THEN say curry_451_newmarket_road_fen_ditton
    support: 12
    probability: 0.2773
    alternatives: {phone_number_is_01223_368786_may_i_help: 0.1587, golden_wok_191_histon_road_chesterton: 0.128}
    source: compiled
    evidence: [camrest-train-6#1, camrest-train-9#1, camrest-train-12#2]
  - rule: IF customer thank_you_very_much THEN say thank_3
    support: 14
    probability: 0.875
    alternatives: {re_very_welcome: 0.125}
    source: compiled
    evidence: [camrest-train-9#2, camrest-train-18#2, camrest-train-48#3]
  - rule: IF customer how_about_italian THEN say frankie_and_bennys_italian_south_part_of_town
    support: 4
    probability: 0.2667
    alternatives: {la_margherita_is_an_italian_restaurant_west: 0.2667, no_restaurants_would: 0.2667, da_vinci_pizzeria_cheap_price_town: 0.2}
    source: compiled
    evidence: [camrest-train-27#1, camrest-train-45#2, camrest-train-147#2]
  - rule: IF customer how_about_italian, after preference THEN say no_restaurants_would
    support: 24
    probability: 0.266
    alternatives: {la_margherita_is_an_italian_restaurant_west: 0.2044, da_vinci_pizzeria_cheap_price_town: 0.1655, south_part_of_town_and_in_the_moderate_price: 0.1178}
    source: compiled
    evidence: [camrest-train-388#2, camrest-test-567#1, camrest-test-620#1]
  - rule: IF customer what_type_of_food_do_they_serve THEN say serve_italian_food
    support: 5
    probability: 0.7143
    alternatives: {preference: 0.2857}
    source: compiled
    evidence: [camrest-train-4#1, camrest-train-62#2, camrest-train-66#3]
  - rule: IF customer what_type_of_food_do_they_serve, after preference THEN say preference
    support: 71
    probability: 0.2106
    alternatives: {finders_corner_newmarket_road_number_is_01223: 0.1579, serve_italian_food: 0.1498, 2g_cambridge_leisure_park_cherry_hinton: 0.1431}
    source: compiled
    evidence: [camrest-train-4#1, camrest-train-73#1, camrest-train-180#1]
  - rule: IF customer may_i_have_the_address_and_phone_number THEN say street_phone_number_is_01223
    support: 4
    probability: 0.5
    alternatives: {da_vinci_20_milton_road_chesterton: 0.25, hotel_139_huntingdon_road_city_centre: 0.25}
    source: compiled
    evidence: [camrest-train-12#3, camrest-train-36#1, camrest-train-85#2]
  - rule: IF customer may_i_have_the_address_and_phone_number, after da_vinci_pizzeria_cheap_price_town THEN say da_vinci_20_milton_road_chesterton
    support: 13
    probability: 0.9731
    source: compiled
    evidence: [camrest-train-36#1, camrest-test-675#2]
  - rule: IF customer may_i_have_the_address_and_phone_number, after bangkok_city_serves_thai_food_in_the_centre THEN say city_24_green_street_phone_number
    support: 13
    probability: 0.9491
    source: compiled
    evidence: [camrest-val-498#2]
  - rule: IF customer thank_you_that_is_all_i_needed_to_know_good THEN say thank_3
    support: 30
    probability: 0.7895
    source: compiled
    evidence: [camrest-train-21#5, camrest-train-22#6, camrest-train-46#4]
  - rule: IF customer looking_for_a_restaurant_the_serves_spanish_food THEN say la_spanish_restaurant_centre_price
    support: 10
    probability: 0.5882
    alternatives: {no_restaurants_would: 0.2941, preference: 0.1176}
    source: compiled
    evidence: [camrest-train-17#0, camrest-train-54#0, camrest-train-81#0]
  - rule: IF customer how_about_a_restaurant_that_serves_european_food THEN say european
    support: 5
    probability: 0.5556
    alternatives: {no_restaurants_would: 0.2222, preference: 0.2222}
    source: compiled
    evidence: [camrest-train-113#2, camrest-train-123#1, camrest-train-156#1]
  - rule: IF customer need_the_address_and_phone_number THEN say no_restaurants_would
    support: 3
    probability: 0.375
    alternatives: {street_phone_number_is_01223: 0.375, preference: 0.25}
    source: compiled
    evidence: [camrest-train-10#0, camrest-train-19#0, camrest-train-32#2]
  - rule: IF customer can_i_have_the_address_and_phone THEN say finders_corner_newmarket_road_number_is_01223
    support: 3
    probability: 0.3333
    alternatives: {anything_else_i_can_help: 0.2222, hotel_139_huntingdon_road_city_centre: 0.2222, number_01223_located: 0.2222}
    source: compiled
    evidence: [camrest-train-87#3, camrest-train-123#2, camrest-train-183#1]
  - rule: IF customer would_like_the_address_and_phone_number_please THEN say street_phone_number_is_01223
    support: 8
    probability: 0.4706
    alternatives: {hotel_139_huntingdon_road_city_centre: 0.2941, golden_wok_191_histon_road_chesterton: 0.1176, phone_number_is_01223_368786_may_i_help: 0.1176}
    source: compiled
    evidence: [camrest-train-8#2, camrest-train-23#2, camrest-train-81#2]
  - rule: IF customer would_like_the_address_and_phone_number_please, after preference THEN say golden_wok_191_histon_road_chesterton
    support: 22
    probability: 0.3092
    alternatives: {hotel_139_huntingdon_road_city_centre: 0.131}
    source: compiled
    evidence: [camrest-train-88#1, camrest-train-175#1, camrest-train-262#1]
  - rule: IF customer would_like_the_address_and_phone_number_please, after da_vinci_pizzeria_cheap_price_town THEN say da_vinci_20_milton_road_chesterton
    support: 13
    probability: 0.909
    source: compiled
    evidence: [camrest-train-198#2]
  - rule: IF customer what_is_their_address_and_phone_number THEN say street_phone_number_is_01223
    support: 5
    probability: 0.7143
    alternatives: {address_is_cambridge_phone_number_is_01223: 0.2857}
    source: compiled
    evidence: [camrest-train-56#1, camrest-train-118#2, camrest-train-149#2]
  - rule: IF customer what_is_their_address_and_phone_number, after cheap_price_range THEN say address_is_cambridge_phone_number_is_01223
    support: 4
    probability: 0.8245
    source: compiled
    evidence: [camrest-train-299#4, camrest-test-606#2]
  - rule: IF customer what_is_their_address_and_phone_number, after thanh_binh_is_a_vietnamese_west_of_town THEN say address_is_17_magdalene_street_city_centre
    support: 10
    probability: 0.8771
    source: compiled
    evidence: [camrest-train-386#1]
  - rule: IF customer what_is_their_address_and_phone_number, after da_vinci_pizzeria_cheap_price_town THEN say da_vinci_20_milton_road_chesterton
    support: 13
    probability: 0.945
    source: compiled
    evidence: [camrest-val-425#3]
  - rule: IF customer what_is_their_phone_number THEN say phone_number_is_01223_302010
    support: 3
    probability: 0.4286
    alternatives: {address_is_14_16_bridge_street_the_postcode: 0.2857, golden_wok_191_histon_road_chesterton: 0.2857}
    source: compiled
    evidence: [camrest-train-42#1, camrest-train-65#3, camrest-train-112#1]
  - rule: IF customer what_is_their_phone_number, after frankie_and_bennys_italian_south_part_of_town THEN say address_is_cambridge_leisure_park_clifton_way
    support: 5
    probability: 0.9519
    source: compiled
    evidence: [camrest-val-523#2]
  - rule: IF customer what_is_the_postcode THEN say postcode
    support: 6
    probability: 0.5
    alternatives: {postcode_2: 0.5}
    source: compiled
    evidence: [camrest-train-57#1, camrest-train-69#3, camrest-train-156#3]
  - rule: IF customer what_is_the_price_range THEN say cheap_price_range
    support: 5
    probability: 0.625
    alternatives: {restaurant_part_of_town: 0.375}
    source: compiled
    evidence: [camrest-train-19#3, camrest-train-21#4, camrest-train-34#1]
  - rule: IF customer would_like_a_cheap_restaurant THEN say no_restaurants_would
    support: 15
    probability: 0.8333
    alternatives: {preference: 0.1667}
    source: compiled
    evidence: [camrest-train-84#0, camrest-train-87#2, camrest-train-93#0]
  - rule: IF customer want_to_find_a_restaurant_that_serves_european THEN say european
    support: 5
    probability: 0.5
    alternatives: {no_restaurants_would: 0.5}
    source: compiled
    evidence: [camrest-train-5#0, camrest-train-13#0, camrest-train-71#0]
  - rule: IF customer any_price_range_will THEN say no_restaurants_would
    support: 7
    probability: 0.5
    alternatives: {da_vinci_pizzeria_cheap_price_town: 0.2143, european: 0.1429, restaurant_part_of_town: 0.1429}
    source: compiled
    evidence: [camrest-train-158#1, camrest-train-209#1, camrest-train-243#1]
  - rule: IF customer any_price_range_will, after preference THEN say da_vinci_pizzeria_cheap_price_town
    support: 7
    probability: 0.3184
    alternatives: {no_restaurants_would: 0.2532, european: 0.1966}
    source: compiled
    evidence: [camrest-train-158#1, camrest-val-422#1, camrest-test-561#1]
  - rule: IF customer any_price_range_will, after 2g_cambridge_leisure_park_cherry_hinton THEN say thank_3
    support: 9
    probability: 0.4866
    alternatives: {no_restaurants_would: 0.1428}
    source: compiled
    evidence: [camrest-train-385#3]
  - rule: IF customer please_give_me_their_address_and_phone_number THEN say address_is_17_magdalene_street_city_centre
    support: 2
    probability: 0.2
    alternatives: {hotel_139_huntingdon_road_city_centre: 0.2, phone_number_is_01223_302010: 0.2, preference: 0.2}
    source: compiled
    evidence: [camrest-train-127#0, camrest-train-164#0, camrest-train-178#2]
  - rule: IF customer please_give_me_their_address_and_phone_number, after restaurant_part_of_town THEN say street_phone_number_is_01223
    support: 17
    probability: 0.3576
    alternatives: {phone_number_is_01223_302010: 0.2495, address_is_cambridge_phone_number_is_01223: 0.1132}
    source: compiled
    evidence: [camrest-val-525#3, camrest-test-559#2]
  - rule: IF customer west_part_of_town THEN say meghna_restaurant_in_the_west_part_of_town
    support: 8
    probability: 0.6667
    alternatives: {la_margherita_is_an_italian_restaurant_west: 0.1667, preference: 0.1667}
    source: compiled
    evidence: [camrest-train-11#1, camrest-train-22#1, camrest-train-67#1]
  - rule: IF customer would_like_a_restaurant_in_the_centre_of_town THEN say no_restaurants_would
    support: 10
    probability: 0.5882
    alternatives: {three_restaurants_serving_turkish_food: 0.1765, bangkok_city_serves_thai_food_in_the_centre: 0.1176, preference: 0.1176}
    source: compiled
    evidence: [camrest-train-25#0, camrest-train-80#0, camrest-train-83#0]
  - rule: IF customer want_to_find_a_cheap_restaurant_part_of_town THEN say no_restaurants_would
    support: 10
    probability: 0.4545
    alternatives: {preference: 0.2273, missing_sock_fits_your_criteria_it_is_on_finders: 0.1364}
    source: compiled
    evidence: [camrest-train-31#0, camrest-train-47#0, camrest-train-106#0]
  - rule: IF customer how_about_vietnamese_food THEN say thanh_binh_is_a_vietnamese_west_of_town
    support: 7
    probability: 0.7778
    alternatives: {address_is_17_magdalene_street_city_centre: 0.2222}
    source: compiled
    evidence: [camrest-train-100#1, camrest-train-124#1, camrest-train-238#2]
  - rule: IF customer what_is_their_address THEN say cambridge_leisure_park_clifton_way_cherry
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-0#2, camrest-train-16#2, camrest-train-93#1]
  - rule: IF customer what_is_their_address, after yu_garden_is_a_chinese_restaurant_in_the_east THEN say 529_newmarket_road_fen_01223_248882
    support: 7
    probability: 0.957
    source: compiled
    evidence: [camrest-train-16#2]
  - rule: IF customer what_is_their_address, after da_vinci_pizzeria_cheap_price_town THEN say da_vinci_20_milton_road_chesterton
    support: 13
    probability: 0.9502
    source: compiled
    evidence: [camrest-train-93#1]
  - rule: IF customer not_have_a_preference THEN say preference
    support: 3
    probability: 1.0
    source: compiled
    evidence: [camrest-train-87#1, camrest-train-235#2, camrest-train-256#1]
  - rule: IF customer any_restaurants_that_serve_british_food THEN say preference
    support: 6
    probability: 0.3158
    alternatives: {no_restaurants_would: 0.2632, gourmet_burger_kitchen_expensive_price_range: 0.1053, no_jamaican_restaurants_would_you_care: 0.1053}
    source: compiled
    evidence: [camrest-train-13#1, camrest-train-21#1, camrest-train-63#0]
  - rule: IF customer how_about_mediterranean THEN say expensive_mediterranean_restaurant_in_the_centre
    support: 6
    probability: 1.0
    source: compiled
    evidence: [camrest-train-37#0, camrest-train-70#1, camrest-train-97#2]
  - rule: IF customer looking_for_a_restaurant_that_serves THEN say no_restaurants_would
    support: 9
    probability: 0.5294
    alternatives: {preference: 0.2353, restaurant_part_of_town: 0.2353}
    source: compiled
    evidence: [camrest-train-15#0, camrest-train-46#0, camrest-train-47#1]
  - rule: IF customer find_an_expensive_restaurant_part_of_town THEN say preference
    support: 22
    probability: 0.8148
    alternatives: {no_restaurants_would: 0.1852}
    source: compiled
    evidence: [camrest-train-0#0, camrest-train-16#0, camrest-train-73#0]
  - rule: IF customer how_about_thai_food THEN say bangkok_city_serves_thai_food_in_the_centre
    support: 4
    probability: 0.6667
    alternatives: {gourmet_burger_kitchen_expensive_price_range: 0.3333}
    source: compiled
    evidence: [camrest-train-51#1, camrest-train-186#3, camrest-train-196#1]
  - rule: IF customer about_turkish_food THEN say no_restaurants_would
    support: 4
    probability: 0.4444
    alternatives: {preference: 0.3333, three_restaurants_serving_turkish_food: 0.2222}
    source: compiled
    evidence: [camrest-train-44#2, camrest-train-143#0, camrest-train-156#0]
  - rule: IF customer about_turkish_food, after preference THEN say preference
    support: 72
    probability: 0.3967
    alternatives: {anatolia_and_efes_restaurant_are_moderately: 0.1263, no_restaurants_would: 0.1232, three_restaurants_serving_turkish_food: 0.1062}
    source: compiled
    evidence: [camrest-train-186#2, camrest-train-221#1, camrest-test-673#2]
  - rule: IF customer about_turkish_food, after no_restaurants_would THEN say three_restaurants_serving_turkish_food
    support: 3
    probability: 0.3157
    alternatives: {no_restaurants_would: 0.1524, preference: 0.151, anatolia_is_located_at_30_bridge_street_city: 0.1068}
    source: compiled
    evidence: [camrest-train-207#1, camrest-train-292#1, camrest-val-415#2]
  - rule: IF customer how_about_portuguese_food THEN say no_restaurants_would
    support: 4
    probability: 0.3333
    alternatives: {restaurant_part_of_town: 0.3333, two_restaurants_serving_portuguese_food_nandos: 0.3333}
    source: compiled
    evidence: [camrest-train-79#1, camrest-train-79#2, camrest-train-85#1]
  - rule: IF customer how_about_portuguese_food, after no_restaurants_would THEN say restaurant_part_of_town
    support: 35
    probability: 0.3546
    alternatives: {two_restaurants_serving_portuguese_food_nandos: 0.2973, no_restaurants_would: 0.1435}
    source: compiled
    evidence: [camrest-train-79#1, camrest-train-85#1, camrest-train-364#1]
  - rule: IF customer phone_number_and_address_please THEN say hotel_139_huntingdon_road_city_centre
    support: 3
    probability: 0.4286
    alternatives: {cambridge_leisure_park_clifton_way_cherry: 0.2857, street_phone_number_is_01223: 0.2857}
    source: compiled
    evidence: [camrest-train-25#1, camrest-train-101#1, camrest-train-145#1]
  - rule: IF customer phone_number_and_address_please, after bangkok_city_serves_thai_food_in_the_centre THEN say city_24_green_street_phone_number
    support: 13
    probability: 0.9541
    source: compiled
    evidence: [camrest-train-25#1]
  - rule: IF customer what_phone_number_of_one THEN say street_phone_number_is_01223
    support: 4
    probability: 0.4444
    alternatives: {hotel_139_huntingdon_road_city_centre: 0.3333, curry_451_newmarket_road_fen_ditton: 0.2222}
    source: compiled
    evidence: [camrest-train-122#1, camrest-train-240#3, camrest-train-261#1]
  - rule: IF customer what_is_their_phone_number_and_post_code THEN say street_phone_number_is_01223
    support: 3
    probability: 0.4286
    alternatives: {529_newmarket_road_fen_01223_248882: 0.2857, grafton_hotel_619_newmarket_road_fen: 0.2857}
    source: compiled
    evidence: [camrest-train-33#2, camrest-train-35#1, camrest-train-86#2]
  - rule: IF customer what_is_their_phone_number_and_post_code, after preference THEN say grafton_hotel_619_newmarket_road_fen
    support: 12
    probability: 0.4863
    alternatives: {529_newmarket_road_fen_01223_248882: 0.1498, address_is_cambridge_leisure_park_clifton_way_nandos: 0.1074}
    source: compiled
    evidence: [camrest-train-35#1, camrest-train-86#2, camrest-train-161#2]
  - rule: IF customer what_is_their_phone_number_and_post_code, after la_spanish_restaurant_centre_price THEN say address_is_14_16_bridge_street_the_postcode
    support: 8
    probability: 0.7386
    alternatives: {street_phone_number_is_01223: 0.2306}
    source: compiled
    evidence: [camrest-train-348#2]
  - rule: IF customer what_is_their_phone_number_and_post_code, after yu_garden_is_a_chinese_restaurant_in_the_east THEN say 529_newmarket_road_fen_01223_248882
    support: 8
    probability: 0.7351
    alternatives: {yu_garden_s_address_is_529_newmarket_road: 0.2535}
    source: compiled
    evidence: [camrest-test-551#3]
  - rule: IF customer good_bye THEN say thank_3
    support: 8
    probability: 1.0
    source: compiled
    evidence: [camrest-train-65#5, camrest-train-71#3, camrest-train-71#4]
  - rule: IF customer dont_care THEN say meghna_restaurant_in_the_west_part_of_town
    support: 2
    probability: 0.3333
    alternatives: {preference: 0.3333, south_part_of_town_and_in_the_moderate_price: 0.3333}
    source: compiled
    evidence: [camrest-train-30#1, camrest-train-32#1, camrest-train-162#1]
  - rule: IF customer how_about_korean_food THEN say little_seoul_restaurant_korean
    support: 6
    probability: 1.0
    source: compiled
    evidence: [camrest-train-46#2, camrest-train-99#1, camrest-train-250#1]
  - rule: IF customer how_about_british THEN say preference
    support: 3
    probability: 0.4286
    alternatives: {no_restaurants_would: 0.2857, restaurant_part_of_town: 0.2857}
    source: compiled
    evidence: [camrest-train-2#1, camrest-train-12#1, camrest-train-125#1]
  - rule: IF customer how_about_british, after no_restaurants_would THEN say restaurant_part_of_town
    support: 35
    probability: 0.2755
    alternatives: {preference: 0.249, fitzbillies_restaurant_serves_british_food: 0.1582, no_restaurants_would: 0.104}
    source: compiled
    evidence: [camrest-train-2#1, camrest-train-12#1, camrest-train-125#1]
  - rule: IF customer what_is_the_phone_number_and_postcode THEN say missing_sock_fits_your_criteria_it_is_on_finders
    support: 3
    probability: 0.4286
    alternatives: {address_is_14_16_bridge_street_the_postcode: 0.2857, postcode: 0.2857}
    source: compiled
    evidence: [camrest-train-17#1, camrest-train-72#0, camrest-train-133#1]
  - rule: IF customer what_is_the_phone_number_and_postcode, after la_spanish_restaurant_centre_price THEN say address_is_14_16_bridge_street_the_postcode
    support: 9
    probability: 0.9205
    source: compiled
    evidence: [camrest-train-17#1]
  - rule: IF customer bye THEN say thank_3
    support: 4
    probability: 0.6667
    alternatives: {thank_you_for_using_system_good_bye: 0.3333}
    source: compiled
    evidence: [camrest-train-157#5, camrest-train-178#4, camrest-train-330#4]
  - rule: IF customer bye, after thank_3 THEN say thank_you_for_using_system_good_bye
    support: 3
    probability: 0.3381
    alternatives: {thank_3: 0.3107, good_evening: 0.1537}
    source: compiled
    evidence: [camrest-train-157#5, camrest-train-178#4, camrest-train-330#4]
  - rule: IF customer can_i_have_a_thai_instead THEN say bangkok_city_serves_thai_food_in_the_centre
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-66#1, camrest-train-212#1, camrest-train-343#2]
  - rule: IF customer address_and_phone_number_please THEN say street_phone_number_is_01223
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-10#2, camrest-train-27#2, camrest-train-66#2]
  - rule: IF customer address_and_phone_number_please, after frankie_and_bennys_italian_south_part_of_town THEN say address_is_cambridge_leisure_park_clifton_way
    support: 5
    probability: 0.9462
    source: compiled
    evidence: [camrest-train-27#2]
  - rule: IF customer address_and_phone_number_please, after bangkok_city_serves_thai_food_in_the_centre THEN say city_24_green_street_phone_number
    support: 13
    probability: 0.9478
    source: compiled
    evidence: [camrest-train-66#2]
  - rule: IF customer address_and_phone_number_please, after da_vinci_pizzeria_cheap_price_town THEN say da_vinci_20_milton_road_chesterton
    support: 13
    probability: 0.9302
    source: compiled
    evidence: [camrest-train-394#2]
  - rule: IF customer can_i_have_the_address_please THEN say street_phone_number_is_01223
    support: 3
    probability: 1.0
    source: compiled
    evidence: [camrest-train-124#2, camrest-train-177#1, camrest-train-226#4]
  - rule: IF customer can_i_have_the_address_please, after thanh_binh_is_a_vietnamese_west_of_town THEN say address_is_17_magdalene_street_city_centre
    support: 10
    probability: 0.9091
    source: compiled
    evidence: [camrest-train-124#2]
  - rule: IF customer phone_number THEN say no_restaurants_would
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-97#1, camrest-train-197#2, camrest-train-275#1]
  - rule: IF customer phone_number, after saigon_city_serves_asian_oriental_food THEN say street_phone_number_is_01223
    support: 15
    probability: 0.7112
    alternatives: {no_restaurants_would: 0.1498}
    source: compiled
    evidence: [camrest-train-197#2, camrest-val-434#1]
  - rule: IF customer thanks_so_much THEN say thank_3
    support: 3
    probability: 0.6
    alternatives: {anything_else_i_can_help: 0.4}
    source: compiled
    evidence: [camrest-train-72#1, camrest-train-120#4, camrest-train-125#3]
  - rule: IF customer no_that_is_it_thank THEN say thank_3
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-40#3, camrest-train-69#4, camrest-train-155#2]
  - rule: IF customer sounds_good_what_is_their_phone_number THEN say golden_wok_191_histon_road_chesterton
    support: 2
    probability: 0.5
    alternatives: {street_phone_number_is_01223: 0.5}
    source: compiled
    evidence: [camrest-train-3#2, camrest-train-135#3, camrest-train-146#2]
  - rule: IF customer address_and_phone_number_please_2 THEN say street_phone_number_is_01223
    support: 3
    probability: 0.4286
    alternatives: {no_restaurants_would: 0.2857, preference: 0.2857}
    source: compiled
    evidence: [camrest-train-21#3, camrest-train-37#1, camrest-train-128#0]
  - rule: IF customer could_you_give_me_the_phone_number THEN say golden_wok_191_histon_road_chesterton
    support: 3
    probability: 0.6
    alternatives: {anything_else_i_can_help: 0.4}
    source: compiled
    evidence: [camrest-train-7#2, camrest-train-79#3, camrest-train-83#1]
  - rule: IF customer course THEN say address_is_quayside_off_bridge_street
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-63#2, camrest-train-130#1, camrest-train-154#1]
  - rule: IF customer course, after bangkok_city_serves_thai_food_in_the_centre THEN say city_24_green_street_phone_number
    support: 13
    probability: 0.9642
    source: compiled
    evidence: [camrest-train-154#1]
  - rule: IF customer course, after saigon_city_serves_asian_oriental_food THEN say street_phone_number_is_01223
    support: 15
    probability: 0.8475
    source: compiled
    evidence: [camrest-train-173#2]
  - rule: IF customer thank_you_for_the_information_goodbye THEN say thank_3
    support: 6
    probability: 1.0
    source: compiled
    evidence: [camrest-train-65#4, camrest-train-190#4, camrest-train-206#2]
  - rule: IF customer which_part_of_town THEN say located_in_the_north_part_of_town
    support: 5
    probability: 0.7143
    alternatives: {preference: 0.2857}
    source: compiled
    evidence: [camrest-train-34#0, camrest-train-52#1, camrest-train-88#2]
  - rule: IF customer please_find_me_a_restaurant_in_the_centre_part THEN say no_restaurants_would
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-20#0, camrest-train-44#0, camrest-train-196#3]
  - rule: IF customer want_moderately_priced_restaurant_part_of_town THEN say preference
    support: 6
    probability: 1.0
    source: compiled
    evidence: [camrest-train-7#0, camrest-train-9#0, camrest-train-29#0]
  - rule: IF customer looking_for_an_expensive_french_restaurant THEN say no_restaurants_would
    support: 4
    probability: 0.3333
    alternatives: {preference: 0.3333, restaurant_two_serves_french_food_and_is_located: 0.1667, street_phone_number_is_01223: 0.1667}
    source: compiled
    evidence: [camrest-train-22#2, camrest-train-52#0, camrest-train-95#0]
  - rule: IF customer how_about_european_food_instead THEN say preference
    support: 3
    probability: 0.6
    alternatives: {european: 0.4}
    source: compiled
    evidence: [camrest-train-313#1, camrest-train-347#1, camrest-val-443#1]
  - rule: IF customer how_about_european_food_instead, after no_restaurants_would THEN say european
    support: 8
    probability: 0.2329
    alternatives: {preference: 0.2301, what_part_of_town_would: 0.1595, restaurant_part_of_town: 0.106}
    source: compiled
    evidence: [camrest-train-347#1, camrest-val-443#1, camrest-val-445#2]
  - rule: IF customer what_is_the_food_type_of_that_restaurant THEN say serve_italian_food
    support: 5
    probability: 1.0
    source: compiled
    evidence: [camrest-train-241#2, camrest-train-284#4, camrest-train-299#2]
  - rule: IF customer may_i_have_the_address_for_anatolia THEN say anatolia_is_located_at_30_bridge_street_city
    support: 4
    probability: 1.0
    source: compiled
    evidence: [camrest-train-143#5, camrest-train-167#2, camrest-train-228#0]
  - rule: IF customer may_i_have_the_phone_number THEN say anything_else_i_can_help
    support: 2
    probability: 0.3333
    alternatives: {finders_corner_newmarket_road_number_is_01223: 0.3333, street_phone_number_is_01223: 0.3333}
    source: compiled
    evidence: [camrest-train-192#3, camrest-train-197#3, camrest-train-226#3]
  - rule: IF customer may_i_have_the_phone_number, after la_spanish_restaurant_centre_price THEN say address_is_14_16_bridge_street_the_postcode
    support: 8
    probability: 0.7919
    alternatives: {street_phone_number_is_01223: 0.1736}
    source: compiled
    evidence: [camrest-train-192#3]
  - rule: IF customer may_i_have_their_address_please THEN say hotel_139_huntingdon_road_city_centre
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-34#2, camrest-train-90#1, camrest-train-115#2]
  - rule: IF customer phone_number_please THEN say golden_wok_191_histon_road_chesterton
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-1#2, camrest-train-189#2, camrest-train-341#2]
  - rule: IF customer could_i_have_the_address_and_phone_number_please THEN say phone_number_is_01223_362456
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-95#3, camrest-train-157#3, camrest-val-410#2]
  - rule: IF customer could_i_have_the_address_and_phone_number_please, after la_spanish_restaurant_centre_price THEN say address_is_14_16_bridge_street_the_postcode
    support: 8
    probability: 0.9188
    source: compiled
    evidence: [camrest-train-157#3]
  - rule: IF customer would_like_to_know_phone_number THEN say street_phone_number_is_01223
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-35#2, camrest-train-104#1, camrest-train-165#1]
  - rule: IF customer also_postcode_please THEN say postcode
    support: 2
    probability: 0.5
    alternatives: {postcode_2: 0.5}
    source: compiled
    evidence: [camrest-train-215#2, camrest-train-238#4, camrest-train-245#4]
  - rule: IF customer nope_that_ll_do_it_thank THEN say thank_3
    support: 4
    probability: 0.5977
    source: compiled
    evidence: [camrest-train-0#4, camrest-train-122#2, camrest-train-194#4]
  - rule: IF customer thank_you_and_good_bye THEN say thank_3
    support: 6
    probability: 1.0
    source: compiled
    evidence: [camrest-train-199#3, camrest-train-209#4, camrest-train-219#3]
  - rule: IF customer thank_you_and_goodbye THEN say thank_3
    support: 9
    probability: 1.0
    source: compiled
    evidence: [camrest-train-84#4, camrest-train-96#3, camrest-train-241#3]
  - rule: IF customer too THEN say thank_3
    support: 3
    probability: 1.0
    source: compiled
    evidence: [camrest-train-166#5, camrest-train-359#4, camrest-train-359#7]
  - rule: IF customer no_any_price_range_is_fine THEN say restaurant_part_of_town
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-38#0, camrest-train-77#0, camrest-train-107#4]
  - rule: IF customer want_an_expensive_restaurant_and_serves_european THEN say no_restaurants_would
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-163#0, camrest-val-440#1, camrest-val-466#0]
  - rule: IF customer looking_for_a_moderately_priced_restaurant THEN say no_restaurants_would
    support: 13
    probability: 0.4643
    alternatives: {preference: 0.3214}
    source: compiled
    evidence: [camrest-train-50#0, camrest-train-56#0, camrest-train-70#0]
  - rule: IF customer looking_for_a_moderately_priced_restaurant, after preference THEN say preference
    support: 78
    probability: 0.4835
    alternatives: {no_restaurants_would: 0.1894, thanh_binh_is_a_vietnamese_west_of_town: 0.1043}
    source: compiled
    evidence: [camrest-train-136#1, camrest-train-178#1, camrest-test-625#2]
  - rule: IF customer another_one THEN say preference
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-242#2, camrest-train-260#1, camrest-train-267#1]
  - rule: IF customer can_i_please_have_their_address THEN say number_01223_located
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-58#0, camrest-val-512#1, camrest-test-585#2]
  - rule: IF customer address_and_postcode_please THEN say address_is_14_16_bridge_street_the_postcode
    support: 2
    probability: 0.3333
    alternatives: {number_01223_located: 0.3333, street_phone_number_is_01223: 0.3333}
    source: compiled
    evidence: [camrest-train-97#3, camrest-train-250#2, camrest-train-378#1]
  - rule: IF customer address_and_postcode_please, after little_seoul_restaurant_korean THEN say street_phone_number_is_01223
    support: 11
    probability: 0.8686
    source: compiled
    evidence: [camrest-train-250#2]
  - rule: IF customer address_and_postcode_please, after meghna_restaurant_in_the_west_part_of_town THEN say number_01223_located
    support: 13
    probability: 0.9005
    source: compiled
    evidence: [camrest-train-397#1, camrest-val-467#1]
  - rule: IF customer address_and_postcode_please, after saigon_city_serves_asian_oriental_food THEN say street_phone_number_is_01223
    support: 16
    probability: 0.9131
    source: compiled
    evidence: [camrest-test-594#2]
  - rule: IF customer no THEN say preference
    support: 2
    probability: 0.1399
    source: compiled
    evidence: [camrest-train-33#1, camrest-train-272#1, camrest-val-420#1]
  - rule: IF customer thank_2 THEN say thank_3
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-151#1, camrest-train-183#2, camrest-train-357#1]
  - rule: IF customer thanks_again THEN say thank_3
    support: 5
    probability: 1.0
    source: compiled
    evidence: [camrest-train-94#5, camrest-train-192#5, camrest-test-576#5]
  - rule: IF customer thank_you_for_all_your_help_and_have_a_nice THEN say thank_3
    support: 3
    probability: 0.6555
    source: compiled
    evidence: [camrest-train-145#2, camrest-train-379#5, camrest-test-572#3]
  - rule: IF customer any_food_will_be_fine_as_long_as_it_s_moderately THEN say meghna_restaurant_in_the_west_part_of_town
    support: 2
    probability: 0.5
    alternatives: {preference: 0.5}
    source: compiled
    evidence: [camrest-train-160#1, camrest-val-454#3, camrest-val-505#0]
  - rule: IF customer any_food_will_be_fine_as_long_as_it_s_moderately, after preference THEN say preference
    support: 71
    probability: 0.3944
    alternatives: {meghna_restaurant_in_the_west_part_of_town: 0.3301}
    source: compiled
    evidence: [camrest-train-160#1, camrest-test-585#1, camrest-test-603#1]
  - rule: IF customer find_me_a_corsica_restaurant THEN say no_restaurants_would
    support: 4
    probability: 1.0
    source: compiled
    evidence: [camrest-train-21#0, camrest-train-119#0, camrest-train-155#1]
  - rule: IF customer how_about_french THEN say restaurant_part_of_town
    support: 2
    probability: 0.5
    alternatives: {restaurant_two_serves_french_food_and_is_located: 0.5}
    source: compiled
    evidence: [camrest-train-47#2, camrest-train-54#1, camrest-train-137#1]
  - rule: IF customer what_is_the_food_type_they_serve THEN say serve_italian_food
    support: 3
    probability: 1.0
    source: compiled
    evidence: [camrest-train-0#3, camrest-train-22#4, camrest-train-52#2]
  - rule: IF customer what_is_the_address_phone_number_and_type THEN say finders_corner_newmarket_road_number_is_01223
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-166#2, camrest-train-172#2, camrest-train-223#2]
  - rule: IF customer please_and_the_address THEN say street_phone_number_is_01223
    support: 3
    probability: 0.1731
    source: compiled
    evidence: [camrest-train-43#2, camrest-train-243#4, camrest-train-272#3]
  - rule: IF customer please_and_the_address, after thanh_binh_is_a_vietnamese_west_of_town THEN say address_is_17_magdalene_street_city_centre
    support: 10
    probability: 0.9509
    source: compiled
    evidence: [camrest-train-272#3]
  - rule: IF customer sounds_great_may_i_have_their_address THEN say thank_3
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-108#2, camrest-train-291#3, camrest-train-350#2]
  - rule: IF customer could_i_have_their_phone_number THEN say phone_number_is_01223_302010
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-74#1, camrest-train-182#2, camrest-train-290#1]
  - rule: IF customer would_like_their_phone_number_please THEN say golden_wok_191_histon_road_chesterton
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-28#3, camrest-train-398#0, camrest-val-406#3]
  - rule: IF unknown THEN say preference
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-118#4, camrest-train-365#1, camrest-val-442#1]
  - rule: IF unknown, after da_vinci_pizzeria_cheap_price_town THEN say da_vinci_20_milton_road_chesterton
    support: 13
    probability: 0.9424
    source: compiled
    evidence: [camrest-test-562#2]
  - rule: IF customer think_that_does_it_thanks, after phone_number_is_01223_302010 THEN say thank_3
    support: 17
    probability: 0.757
    source: compiled
    evidence: [camrest-train-95#4]
  - rule: IF customer can_you_tell_me_what_type_of_food_they_serve, after frankie_and_bennys_italian_south_part_of_town THEN say address_is_cambridge_leisure_park_clifton_way
    support: 5
    probability: 0.9712
    source: compiled
    evidence: [camrest-train-285#2]
  # topic pizzeria
  - rule: IF customer what_is_the_address_and_phone_number, topic pizzeria THEN say da_vinci_20_milton_road_chesterton
    support: 24
    probability: 0.4133
    alternatives: {address_is_victoria_avenue_chesterton_and_phone: 0.2716, found_two_they_are_da_vinci_pizzeria_and_royal: 0.1483, da_vinci_pizzeria_cheap_price_town: 0.1478}
    source: compiled
    evidence: [camrest-train-26#2, camrest-train-211#3, camrest-test-650#2]
  - rule: IF customer what_is_the_address, topic pizzeria THEN say da_vinci_20_milton_road_chesterton
    support: 19
    probability: 0.3957
    alternatives: {address_is_victoria_avenue_chesterton_and_phone: 0.2457, da_vinci_pizzeria_cheap_price_town: 0.1768, found_two_they_are_da_vinci_pizzeria_and_royal: 0.1568}
    source: compiled
    evidence: [camrest-train-139#3, camrest-train-211#2, camrest-train-229#2]
  - rule: IF customer can_you_please_give_me_the_address, topic pizzeria THEN say da_vinci_20_milton_road_chesterton
    support: 11
    probability: 0.4078
    alternatives: {address_is_victoria_avenue_chesterton_and_phone: 0.2611, da_vinci_pizzeria_cheap_price_town: 0.158, found_two_they_are_da_vinci_pizzeria_and_royal: 0.1542}
    source: compiled
    evidence: [camrest-train-296#2]
  - rule: IF customer please, topic pizzeria THEN say da_vinci_20_milton_road_chesterton
    support: 7
    probability: 0.3272
    alternatives: {address_is_victoria_avenue_chesterton_and_phone: 0.2071, da_vinci_pizzeria_cheap_price_town: 0.1892, found_two_they_are_da_vinci_pizzeria_and_royal: 0.1846}
    source: compiled
    evidence: [camrest-train-185#2, camrest-test-642#1]
  - rule: IF customer may_i_have_the_address_and_phone_number, topic pizzeria THEN say da_vinci_20_milton_road_chesterton
    support: 9
    probability: 0.4141
    alternatives: {address_is_victoria_avenue_chesterton_and_phone: 0.2596, da_vinci_pizzeria_cheap_price_town: 0.156, found_two_they_are_da_vinci_pizzeria_and_royal: 0.152}
    source: compiled
    evidence: [camrest-train-36#1, camrest-test-675#2]
  - rule: IF customer would_like_the_address_and_phone_number_please, topic pizzeria THEN say da_vinci_20_milton_road_chesterton
    support: 14
    probability: 0.4019
    alternatives: {address_is_victoria_avenue_chesterton_and_phone: 0.2593, da_vinci_pizzeria_cheap_price_town: 0.1636, found_two_they_are_da_vinci_pizzeria_and_royal: 0.1573}
    source: compiled
    evidence: [camrest-train-198#2]
  - rule: IF customer what_is_their_address_and_phone_number, topic pizzeria THEN say da_vinci_20_milton_road_chesterton
    support: 8
    probability: 0.4163
    alternatives: {address_is_victoria_avenue_chesterton_and_phone: 0.2643, da_vinci_pizzeria_cheap_price_town: 0.1525, found_two_they_are_da_vinci_pizzeria_and_royal: 0.1497}
    source: compiled
    evidence: [camrest-val-425#3]
  - rule: IF customer what_is_their_address, topic pizzeria THEN say da_vinci_20_milton_road_chesterton
    support: 5
    probability: 0.4089
    alternatives: {address_is_victoria_avenue_chesterton_and_phone: 0.2554, da_vinci_pizzeria_cheap_price_town: 0.1606, found_two_they_are_da_vinci_pizzeria_and_royal: 0.1559}
    source: compiled
    evidence: [camrest-train-93#1, camrest-test-642#2]
  - rule: IF customer what_phone_number_of_one, topic pizzeria THEN say da_vinci_20_milton_road_chesterton
    support: 8
    probability: 0.411
    alternatives: {address_is_victoria_avenue_chesterton_and_phone: 0.2624, da_vinci_pizzeria_cheap_price_town: 0.1565, found_two_they_are_da_vinci_pizzeria_and_royal: 0.1521}
    source: compiled
    evidence: [camrest-train-261#1]
  - rule: IF customer address_and_phone_number_please, topic pizzeria THEN say da_vinci_20_milton_road_chesterton
    support: 7
    probability: 0.4019
    alternatives: {address_is_victoria_avenue_chesterton_and_phone: 0.2714, da_vinci_pizzeria_cheap_price_town: 0.154, found_two_they_are_da_vinci_pizzeria_and_royal: 0.149}
    source: compiled
    evidence: [camrest-train-188#3, camrest-train-394#2]
  - rule: IF customer how_about_an_italian_restaurant, topic pizzeria THEN say da_vinci_20_milton_road_chesterton
    support: 3
    probability: 0.3759
    alternatives: {address_is_victoria_avenue_chesterton_and_phone: 0.2225, da_vinci_pizzeria_cheap_price_town: 0.2218, found_two_they_are_da_vinci_pizzeria_and_royal: 0.155}
    source: compiled
    evidence: [camrest-val-412#5]
  # topic bangkok
  - rule: IF customer don_t_care, topic bangkok THEN say bangkok_city_serves_thai_food_in_the_centre
    support: 15
    probability: 0.7038
    alternatives: {city_24_green_street_phone_number: 0.2962}
    source: compiled
    evidence: [camrest-train-48#1, camrest-train-196#2, camrest-train-280#0]
  - rule: IF customer anything_else, topic bangkok THEN say bangkok_city_serves_thai_food_in_the_centre
    support: 5
    probability: 0.5469
    alternatives: {city_24_green_street_phone_number: 0.3902}
    source: compiled
    evidence: [camrest-val-498#1]
  - rule: IF customer what_is_the_address_and_phone_number, topic bangkok THEN say city_24_green_street_phone_number
    support: 27
    probability: 1.0
    source: compiled
    evidence: [camrest-train-239#1, camrest-train-280#1, camrest-val-493#2]
  - rule: IF customer can_i_get_the_address_and_phone_number, topic bangkok THEN say city_24_green_street_phone_number
    support: 18
    probability: 1.0
    source: compiled
    evidence: [camrest-test-598#3]
  - rule: IF customer can_you_please_give_me_the_address, topic bangkok THEN say city_24_green_street_phone_number
    support: 12
    probability: 1.0
    source: compiled
    evidence: [camrest-val-497#2]
  - rule: IF customer what_type_of_food_do_they_serve, topic bangkok THEN say bangkok_city_serves_thai_food_in_the_centre
    support: 2
    probability: 0.556
    alternatives: {city_24_green_street_phone_number: 0.444}
    source: compiled
    evidence: [camrest-train-66#3]
  - rule: IF customer may_i_have_the_address_and_phone_number, topic bangkok THEN say city_24_green_street_phone_number
    support: 9
    probability: 1.0
    source: compiled
    evidence: [camrest-val-498#2]
  - rule: IF customer phone_number_and_address_please, topic bangkok THEN say city_24_green_street_phone_number
    support: 8
    probability: 1.0
    source: compiled
    evidence: [camrest-train-25#1]
  - rule: IF customer address_and_phone_number_please, topic bangkok THEN say city_24_green_street_phone_number
    support: 8
    probability: 1.0
    source: compiled
    evidence: [camrest-train-66#2]
  - rule: IF customer how_about_an_italian_restaurant, topic bangkok THEN say city_24_green_street_phone_number
    support: 3
    probability: 0.7578
    alternatives: {bangkok_city_serves_thai_food_in_the_centre: 0.2422}
    source: compiled
    evidence: [camrest-val-507#1]
  - rule: IF customer will_need_their_address_and_phone_number, topic bangkok THEN say city_24_green_street_phone_number
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-196#4]
  # topic bennys
  - rule: IF customer what_is_the_address_and_phone_number, topic bennys THEN say address_is_cambridge_leisure_park_clifton_way
    support: 17
    probability: 0.7443
    alternatives: {postcode: 0.2557}
    source: compiled
    evidence: [camrest-train-395#1]
  - rule: IF customer can_you_please_give_me_the_address, topic bennys THEN say address_is_cambridge_leisure_park_clifton_way
    support: 8
    probability: 0.731
    alternatives: {postcode: 0.269}
    source: compiled
    evidence: [camrest-train-380#3]
  - rule: IF customer what_is_their_phone_number, topic bennys THEN say address_is_cambridge_leisure_park_clifton_way
    support: 5
    probability: 0.6673
    alternatives: {postcode: 0.3327}
    source: compiled
    evidence: [camrest-val-523#2]
  - rule: IF customer address_and_phone_number_please, topic bennys THEN say address_is_cambridge_leisure_park_clifton_way
    support: 5
    probability: 0.7535
    alternatives: {postcode: 0.2465}
    source: compiled
    evidence: [camrest-train-27#2]
  # topic curry
  - rule: IF customer restaurant_on_the_west_town, topic curry THEN say preference
    support: 32
    probability: 0.5877
    alternatives: {yu_garden_is_a_chinese_restaurant_in_the_east: 0.139}
    source: compiled
    evidence: [camrest-train-11#0, camrest-train-23#0, camrest-train-49#0]
  - rule: IF customer what_is_the_phone_number, topic curry THEN say finders_corner_newmarket_road_number_is_01223
    support: 20
    probability: 0.1659
    alternatives: {curry_451_newmarket_road_fen_ditton: 0.1519, grafton_hotel_619_newmarket_road_fen: 0.1466, preference: 0.1452}
    source: compiled
    evidence: [camrest-train-50#3, camrest-train-234#2, camrest-train-236#4]
  - rule: IF customer what_is_the_address, topic curry THEN say finders_corner_newmarket_road_number_is_01223
    support: 18
    probability: 0.1628
    alternatives: {curry_451_newmarket_road_fen_ditton: 0.1562, preference: 0.1544, grafton_hotel_619_newmarket_road_fen: 0.1515}
    source: compiled
    evidence: [camrest-train-142#2, camrest-train-150#1, camrest-train-176#2]
  - rule: IF customer any_other, topic curry THEN say preference
    support: 14
    probability: 0.5428
    alternatives: {yu_garden_is_a_chinese_restaurant_in_the_east: 0.1256}
    source: compiled
    evidence: [camrest-train-59#1, camrest-train-78#1, camrest-train-90#3]
  - rule: IF customer please, topic curry THEN say preference
    support: 5
    probability: 0.284
    alternatives: {finders_corner_newmarket_road_number_is_01223: 0.1109, curry_451_newmarket_road_fen_ditton: 0.1052, grafton_hotel_619_newmarket_road_fen: 0.1004}
    source: compiled
    evidence: [camrest-train-75#1, camrest-train-277#3, camrest-train-321#1]
  - rule: IF customer tell_me_the_address_and_phone_number, topic curry THEN say finders_corner_newmarket_road_number_is_01223
    support: 16
    probability: 0.1688
    alternatives: {curry_451_newmarket_road_fen_ditton: 0.1601, grafton_hotel_619_newmarket_road_fen: 0.1533, preference: 0.1472}
    source: compiled
    evidence: [camrest-train-284#3, camrest-train-351#2, camrest-val-463#3]
  - rule: IF customer what_is_the_address_price_range, topic curry THEN say preference
    support: 2
    probability: 0.1664
    alternatives: {finders_corner_newmarket_road_number_is_01223: 0.161, curry_451_newmarket_road_fen_ditton: 0.1524, grafton_hotel_619_newmarket_road_fen: 0.1473}
    source: compiled
    evidence: [camrest-train-111#1, camrest-train-203#1, camrest-train-314#1]
  - rule: IF customer can_you_give_me_the_address_and_phone_number, topic curry THEN say preference
    support: 4
    probability: 0.2698
    alternatives: {finders_corner_newmarket_road_number_is_01223: 0.1347, curry_451_newmarket_road_fen_ditton: 0.1303, grafton_hotel_619_newmarket_road_fen: 0.1224}
    source: compiled
    evidence: [camrest-train-18#1, camrest-train-129#1, camrest-train-244#2]
  - rule: IF customer what_type_of_food_do_they_serve, topic curry THEN say preference
    support: 4
    probability: 0.3219
    source: compiled
    evidence: [camrest-train-4#1, camrest-train-73#1, camrest-train-120#3]
  - rule: IF customer about_turkish_food, topic curry THEN say preference
    support: 6
    probability: 0.5125
    alternatives: {yu_garden_is_a_chinese_restaurant_in_the_east: 0.1189}
    source: compiled
    evidence: [camrest-train-186#2, camrest-train-221#1, camrest-train-363#0]
  - rule: IF customer phone_number_and_address_please, topic curry THEN say finders_corner_newmarket_road_number_is_01223
    support: 8
    probability: 0.2014
    alternatives: {curry_451_newmarket_road_fen_ditton: 0.1923, grafton_hotel_619_newmarket_road_fen: 0.1848, 529_newmarket_road_fen_01223_248882: 0.1135}
    source: compiled
    evidence: [camrest-train-101#1, camrest-train-221#2]
  - rule: IF customer no_preference, topic curry THEN say preference
    support: 2
    probability: 0.3778
    source: compiled
    evidence: [camrest-train-81#1]
  - rule: IF customer looking_for_an_expensive_french_restaurant, topic curry THEN say preference
    support: 8
    probability: 0.5078
    alternatives: {yu_garden_is_a_chinese_restaurant_in_the_east: 0.1179}
    source: compiled
    evidence: [camrest-train-137#0, camrest-train-176#1, camrest-train-291#0]
  - rule: IF customer looking_for_a_moderately_priced_restaurant, topic curry THEN say preference
    support: 18
    probability: 0.7014
    alternatives: {yu_garden_is_a_chinese_restaurant_in_the_east: 0.1619}
    source: compiled
    evidence: [camrest-train-50#0, camrest-train-178#1, camrest-train-221#0]
  - rule: IF customer any_food_will_be_fine_as_long_as_it_s_moderately, topic curry THEN say preference
    support: 3
    probability: 0.7128
    alternatives: {yu_garden_is_a_chinese_restaurant_in_the_east: 0.1641}
    source: compiled
    evidence: [camrest-train-160#1, camrest-test-603#1]
  - rule: IF customer how_about_french, topic curry THEN say preference
    support: 2
    probability: 0.4284
    alternatives: {yu_garden_is_a_chinese_restaurant_in_the_east: 0.1015}
    source: compiled
    evidence: [camrest-train-137#1, camrest-train-189#1, camrest-val-468#3]
  # topic chiquito
  - rule: IF customer what_is_the_address_and_phone_number, topic chiquito THEN say 2g_cambridge_leisure_park_cherry_hinton
    support: 26
    probability: 1.0
    source: compiled
    evidence: [camrest-train-279#2, camrest-test-630#2]
  - rule: IF customer please, topic chiquito THEN say 2g_cambridge_leisure_park_cherry_hinton
    support: 7
    probability: 0.7395
    alternatives: {chiquito_restaurant_bar_serves_mexican_food: 0.1614}
    source: compiled
    evidence: [camrest-train-170#2, camrest-train-170#3]
  - rule: IF customer what_is_the_address_phone_number_and_postcode, topic chiquito THEN say 2g_cambridge_leisure_park_cherry_hinton
    support: 5
    probability: 1.0
    source: compiled
    evidence: [camrest-train-340#1]
  - rule: IF customer may_i_have_their_address_please, topic chiquito THEN say 2g_cambridge_leisure_park_cherry_hinton
    support: 5
    probability: 1.0
    source: compiled
    evidence: [camrest-train-210#2]
  - rule: IF customer how_about_an_italian_restaurant, topic chiquito THEN say 2g_cambridge_leisure_park_cherry_hinton
    support: 2
    probability: 0.8166
    alternatives: {chiquito_restaurant_bar_serves_mexican_food: 0.1416}
    source: compiled
    evidence: [camrest-train-49#1, camrest-train-222#1, camrest-train-251#1]
  # topic hut
  - rule: IF customer don_t_care, topic hut THEN say restaurant_part_of_town
    support: 35
    probability: 0.3284
    alternatives: {european: 0.1411, south_part_of_town_and_in_the_moderate_price: 0.1372, hotel_139_huntingdon_road_city_centre: 0.1341}
    source: compiled
    evidence: [camrest-train-50#1, camrest-train-63#1, camrest-train-69#1]
  - rule: IF customer what_is_the_address_and_phone_number, topic hut THEN say hotel_139_huntingdon_road_city_centre
    support: 27
    probability: 0.3666
    alternatives: {restaurant_part_of_town: 0.1599, cow_pizza_kitchen_and_bar_is_a_moderately_priced: 0.1544, address_is_quayside_off_bridge_street: 0.1119}
    source: compiled
    evidence: [camrest-train-54#2, camrest-train-103#1, camrest-train-254#3]
  - rule: IF customer what_is_the_phone_number, topic hut THEN say hotel_139_huntingdon_road_city_centre
    support: 18
    probability: 0.3147
    alternatives: {restaurant_part_of_town: 0.1747, cow_pizza_kitchen_and_bar_is_a_moderately_priced: 0.1301}
    source: compiled
    evidence: [camrest-train-276#2, camrest-test-548#2, camrest-test-651#2]
  - rule: IF customer can_i_get_the_address_and_phone_number, topic hut THEN say hotel_139_huntingdon_road_city_centre
    support: 19
    probability: 0.3101
    alternatives: {restaurant_part_of_town: 0.1867, cow_pizza_kitchen_and_bar_is_a_moderately_priced: 0.1314}
    source: compiled
    evidence: [camrest-train-96#1, camrest-train-263#3, camrest-train-273#1]
  - rule: IF customer what_is_the_address, topic hut THEN say hotel_139_huntingdon_road_city_centre
    support: 19
    probability: 0.2936
    alternatives: {restaurant_part_of_town: 0.2257, cow_pizza_kitchen_and_bar_is_a_moderately_priced: 0.1255}
    source: compiled
    evidence: [camrest-train-19#4, camrest-train-40#2, camrest-train-143#4]
  - rule: IF customer please, topic hut THEN say hotel_139_huntingdon_road_city_centre
    support: 8
    probability: 0.2249
    alternatives: {restaurant_part_of_town: 0.2235, cow_pizza_kitchen_and_bar_is_a_moderately_priced: 0.1019, european: 0.1015}
    source: compiled
    evidence: [camrest-train-209#3, camrest-train-245#3, camrest-train-376#2]
  - rule: IF customer can_you_give_me_the_address_and_phone_number, topic hut THEN say hotel_139_huntingdon_road_city_centre
    support: 9
    probability: 0.2552
    alternatives: {restaurant_part_of_town: 0.2112, cow_pizza_kitchen_and_bar_is_a_moderately_priced: 0.1123}
    source: compiled
    evidence: [camrest-train-12#2, camrest-train-152#1, camrest-val-496#2]
  - rule: IF customer may_i_have_the_address_and_phone_number, topic hut THEN say hotel_139_huntingdon_road_city_centre
    support: 10
    probability: 0.349
    alternatives: {restaurant_part_of_town: 0.2139, cow_pizza_kitchen_and_bar_is_a_moderately_priced: 0.1463, address_is_quayside_off_bridge_street: 0.1012}
    source: compiled
    evidence: [camrest-train-12#3, camrest-val-451#1, camrest-test-668#1]
  - rule: IF customer can_i_have_the_address_and_phone, topic hut THEN say hotel_139_huntingdon_road_city_centre
    support: 9
    probability: 0.2719
    alternatives: {restaurant_part_of_town: 0.1616, cow_pizza_kitchen_and_bar_is_a_moderately_priced: 0.1229}
    source: compiled
    evidence: [camrest-train-123#2, camrest-train-213#2, camrest-train-224#1]
  - rule: IF customer would_like_the_address_and_phone_number_please, topic hut THEN say hotel_139_huntingdon_road_city_centre
    support: 17
    probability: 0.3515
    alternatives: {restaurant_part_of_town: 0.208, cow_pizza_kitchen_and_bar_is_a_moderately_priced: 0.1471}
    source: compiled
    evidence: [camrest-train-88#1, camrest-train-137#4, camrest-train-193#2]
  - rule: IF customer please_give_me_their_address_and_phone_number, topic hut THEN say hotel_139_huntingdon_road_city_centre
    support: 10
    probability: 0.3196
    alternatives: {restaurant_part_of_town: 0.179, cow_pizza_kitchen_and_bar_is_a_moderately_priced: 0.1332}
    source: compiled
    evidence: [camrest-train-319#1, camrest-test-587#2]
  - rule: IF customer not_have_a_preference, topic hut THEN say restaurant_part_of_town
    support: 2
    probability: 0.3708
    alternatives: {european: 0.1853, south_part_of_town_and_in_the_moderate_price: 0.1746, hotel_139_huntingdon_road_city_centre: 0.1234}
    source: compiled
    evidence: [camrest-train-263#2]
  - rule: IF customer what_phone_number_of_one, topic hut THEN say hotel_139_huntingdon_road_city_centre
    support: 9
    probability: 0.3717
    alternatives: {restaurant_part_of_town: 0.173, cow_pizza_kitchen_and_bar_is_a_moderately_priced: 0.1519, address_is_quayside_off_bridge_street: 0.1072}
    source: compiled
    evidence: [camrest-train-122#1, camrest-train-293#1, camrest-train-303#1]
  - rule: IF customer address_and_phone_number_please, topic hut THEN say hotel_139_huntingdon_road_city_centre
    support: 8
    probability: 0.3314
    alternatives: {restaurant_part_of_town: 0.1646, cow_pizza_kitchen_and_bar_is_a_moderately_priced: 0.137, address_is_quayside_off_bridge_street: 0.101}
    source: compiled
    evidence: [camrest-train-295#3]
  - rule: IF customer phone_number_please, topic hut THEN say hotel_139_huntingdon_road_city_centre
    support: 4
    probability: 0.2843
    alternatives: {restaurant_part_of_town: 0.1687, cow_pizza_kitchen_and_bar_is_a_moderately_priced: 0.1195}
    source: compiled
    evidence: [camrest-test-587#1]
  - rule: IF customer could_i_have_the_address_and_phone_number_please, topic hut THEN say hotel_139_huntingdon_road_city_centre
    support: 6
    probability: 0.3447
    alternatives: {cow_pizza_kitchen_and_bar_is_a_moderately_priced: 0.1577, restaurant_part_of_town: 0.1493, address_is_quayside_off_bridge_street: 0.1015}
    source: compiled
    evidence: [camrest-train-95#3, camrest-val-410#2, camrest-val-532#3]
  - rule: IF customer how_about_an_italian_restaurant, topic hut THEN say hotel_139_huntingdon_road_city_centre
    support: 2
    probability: 0.2288
    alternatives: {restaurant_part_of_town: 0.2208, cow_pizza_kitchen_and_bar_is_a_moderately_priced: 0.1057}
    source: compiled
    evidence: [camrest-train-49#1, camrest-train-222#1, camrest-train-251#1]
  - rule: IF customer what_is_the_address_phone_number_and_type, topic hut THEN say hotel_139_huntingdon_road_city_centre
    support: 3
    probability: 0.2962
    alternatives: {restaurant_part_of_town: 0.1665, cow_pizza_kitchen_and_bar_is_a_moderately_priced: 0.1215}
    source: compiled
    evidence: [camrest-train-172#2]
  - rule: IF customer please_and_the_address, topic hut THEN say hotel_139_huntingdon_road_city_centre
    support: 3
    probability: 0.3795
    alternatives: {restaurant_part_of_town: 0.1592, cow_pizza_kitchen_and_bar_is_a_moderately_priced: 0.1529, address_is_quayside_off_bridge_street: 0.1089}
    source: compiled
    evidence: [camrest-val-489#3]
  - rule: IF customer will_need_their_address_and_phone_number, topic hut THEN say hotel_139_huntingdon_road_city_centre
    support: 2
    probability: 0.2828
    alternatives: {restaurant_part_of_town: 0.1709, cow_pizza_kitchen_and_bar_is_a_moderately_priced: 0.1272, european: 0.103}
    source: compiled
    evidence: [camrest-train-196#4, camrest-val-522#0, camrest-test-582#4]
  - rule: IF customer would_like_their_phone_number_please, topic hut THEN say hotel_139_huntingdon_road_city_centre
    support: 3
    probability: 0.2854
    alternatives: {restaurant_part_of_town: 0.1574, cow_pizza_kitchen_and_bar_is_a_moderately_priced: 0.12}
    source: compiled
    evidence: [camrest-test-646#2]
  # topic lucky
  - rule: IF customer doesn_t_matter, topic lucky THEN say no_restaurants_would
    support: 7
    probability: 0.5913
    alternatives: {lucky_star_is_also_a_cheap_restaurant: 0.103}
    source: compiled
    evidence: [camrest-train-94#2, camrest-train-204#1, camrest-train-343#1]
  - rule: IF customer phone_number_and_address_please, topic lucky THEN say cambridge_leisure_park_clifton_way_cherry
    support: 7
    probability: 0.3229
    alternatives: {address_is_cambridge_phone_number_is_01223: 0.3146, phone_number_for_the_lucky_star_is_01223_244277: 0.1131}
    source: compiled
    evidence: [camrest-val-450#2, camrest-test-607#2]
  - rule: IF customer may_i_have_the_phone_number, topic lucky THEN say address_is_cambridge_phone_number_is_01223
    support: 5
    probability: 0.2268
    alternatives: {cambridge_leisure_park_clifton_way_cherry: 0.2, no_restaurants_would: 0.1951}
    source: compiled
    evidence: [camrest-train-265#2, camrest-test-608#2]
  - rule: IF customer no, topic lucky THEN say no_restaurants_would
    support: 2
    probability: 0.6771
    source: compiled
    evidence: [camrest-train-33#1]
  - rule: IF customer address_please, topic lucky THEN say cambridge_leisure_park_clifton_way_cherry
    support: 2
    probability: 0.3128
    alternatives: {address_is_cambridge_phone_number_is_01223: 0.2738, anatolia_is_located_at_30_bridge_street_city: 0.1016}
    source: compiled
    evidence: [camrest-train-292#3, camrest-test-573#2]
  # topic binh
  - rule: IF customer what_is_the_address_and_phone_number, topic binh THEN say address_is_17_magdalene_street_city_centre
    support: 24
    probability: 0.615
    alternatives: {phone_number_is_01223_362456: 0.3281}
    source: compiled
    evidence: [camrest-train-247#2, camrest-val-490#1]
  - rule: IF customer what_is_the_address, topic binh THEN say address_is_17_magdalene_street_city_centre
    support: 18
    probability: 0.6277
    alternatives: {phone_number_is_01223_362456: 0.3198}
    source: compiled
    evidence: [camrest-train-13#2, camrest-test-616#2]
  - rule: IF customer tell_me_the_address_and_phone_number, topic binh THEN say address_is_17_magdalene_street_city_centre
    support: 14
    probability: 0.5892
    alternatives: {phone_number_is_01223_362456: 0.3495}
    source: compiled
    evidence: [camrest-train-238#3]
  - rule: IF customer phone_number_and_postcode_please, topic binh THEN say phone_number_is_01223_362456
    support: 3
    probability: 0.5222
    alternatives: {address_is_17_magdalene_street_city_centre: 0.421}
    source: compiled
    evidence: [camrest-train-100#2]
  - rule: IF customer need_the_address_and_phone_number, topic binh THEN say address_is_17_magdalene_street_city_centre
    support: 6
    probability: 0.4556
    alternatives: {thanh_binh_is_a_vietnamese_west_of_town: 0.2659, phone_number_is_01223_362456: 0.24}
    source: compiled
    evidence: [camrest-train-136#3]
  - rule: IF customer what_is_their_address_and_phone_number, topic binh THEN say address_is_17_magdalene_street_city_centre
    support: 8
    probability: 0.6175
    alternatives: {phone_number_is_01223_362456: 0.3261}
    source: compiled
    evidence: [camrest-train-386#1]
  - rule: IF customer can_i_have_the_address_please, topic binh THEN say address_is_17_magdalene_street_city_centre
    support: 6
    probability: 0.6248
    alternatives: {phone_number_is_01223_362456: 0.3212}
    source: compiled
    evidence: [camrest-train-124#2]
  - rule: IF customer how_about_an_italian_restaurant, topic binh THEN say address_is_17_magdalene_street_city_centre
    support: 2
    probability: 0.6005
    alternatives: {phone_number_is_01223_362456: 0.3436}
    source: compiled
    evidence: [camrest-train-49#1, camrest-train-222#1, camrest-train-251#1]
  # topic nirala
  - rule: IF customer anything_else, topic nirala THEN say golden_wok_191_histon_road_chesterton
    support: 11
    probability: 0.5514
    alternatives: {nirala_is_a_moderately_priced_restaurant: 0.3384}
    source: compiled
    evidence: [camrest-train-28#4, camrest-train-65#1, camrest-train-374#3]
  - rule: IF customer what_is_the_phone_number, topic nirala THEN say golden_wok_191_histon_road_chesterton
    support: 19
    probability: 0.9531
    source: compiled
    evidence: [camrest-train-372#3, camrest-train-374#2, camrest-test-584#4]
  - rule: IF customer can_i_get_the_address_and_phone_number, topic nirala THEN say golden_wok_191_histon_road_chesterton
    support: 17
    probability: 0.9535
    source: compiled
    evidence: [camrest-train-200#1]
  - rule: IF customer phone_number_and_postcode_please, topic nirala THEN say golden_wok_191_histon_road_chesterton
    support: 4
    probability: 0.8295
    alternatives: {postcode_2: 0.1705}
    source: compiled
    evidence: [camrest-test-612#2]
  - rule: IF customer what_is_their_phone_number, topic nirala THEN say golden_wok_191_histon_road_chesterton
    support: 7
    probability: 0.9481
    source: compiled
    evidence: [camrest-train-65#3, camrest-val-449#3]
  - rule: IF customer phone_number, topic nirala THEN say golden_wok_191_histon_road_chesterton
    support: 3
    probability: 0.7958
    alternatives: {nirala_is_a_moderately_priced_restaurant: 0.1647}
    source: compiled
    evidence: [camrest-train-366#1]
  - rule: IF customer how_about_an_italian_restaurant, topic nirala THEN say golden_wok_191_histon_road_chesterton
    support: 2
    probability: 0.8917
    source: compiled
    evidence: [camrest-train-49#1, camrest-train-222#1, camrest-train-251#1]
  # topic chop
  - rule: IF customer anything_else, topic chop THEN say street_phone_number_is_01223
    support: 11
    probability: 0.3986
    alternatives: {number_01223_located: 0.3471, meghna_restaurant_in_the_west_part_of_town: 0.1049}
    source: compiled
    evidence: [camrest-train-128#3, camrest-val-441#1, camrest-val-509#3]
  - rule: IF customer how_about_asian_oriental, topic chop THEN say street_phone_number_is_01223
    support: 3
    probability: 0.538
    alternatives: {number_01223_located: 0.462}
    source: compiled
    evidence: [camrest-train-128#1, camrest-train-243#2, camrest-train-243#3]
  - rule: IF customer what_type_of_food_do_they_serve, topic chop THEN say street_phone_number_is_01223
    support: 5
    probability: 0.4409
    alternatives: {number_01223_located: 0.3832}
    source: compiled
    evidence: [camrest-val-460#5, camrest-val-485#2, camrest-test-629#3]
  - rule: IF customer need_the_address_and_phone_number, topic chop THEN say street_phone_number_is_01223
    support: 8
    probability: 0.4749
    alternatives: {number_01223_located: 0.4112}
    source: compiled
    evidence: [camrest-train-32#2, camrest-train-264#0, camrest-val-491#2]
  - rule: IF customer can_i_have_the_address_and_phone, topic chop THEN say street_phone_number_is_01223
    support: 10
    probability: 0.4889
    alternatives: {number_01223_located: 0.424}
    source: compiled
    evidence: [camrest-train-288#2, camrest-test-653#1, camrest-test-666#1]
  - rule: IF customer would_like_a_cheap_restaurant, topic chop THEN say street_phone_number_is_01223
    support: 2
    probability: 0.503
    alternatives: {meghna_restaurant_in_the_west_part_of_town: 0.3303, saint_johns_chop_house_serves_british: 0.1667}
    source: compiled
    evidence: [camrest-train-128#2]
  - rule: IF customer may_i_have_the_phone_number, topic chop THEN say street_phone_number_is_01223
    support: 6
    probability: 0.5076
    alternatives: {number_01223_located: 0.4364}
    source: compiled
    evidence: [camrest-train-197#3, camrest-train-226#3]
  - rule: IF customer how_about_an_italian_restaurant, topic chop THEN say street_phone_number_is_01223
    support: 3
    probability: 0.4708
    alternatives: {number_01223_located: 0.4061}
    source: compiled
    evidence: [camrest-train-49#1]
actions:
  thank:
    role: customer
    says:
      - Thank you, goodbye.
      - Thank you good bye.
      - No, thank you, goodbye.
    size: 521
    examples:
      - Thank You
  looking_restaurant_part_of_town:
    role: customer
    says:
      - I am looking for a cheap restaurant in the north part of town.
      - I would like a moderately priced restaurant in the north part of town.
      - looking for a restaurant in the moderate price range
      - I'm looking for a cheap restaurant in the south part of town.
      - I am looking for an expensive restaurant in the east part of town.
      - Hello, I am looking for a moderately priced restaurant on the east side of town.
      - I'm looking for a moderately priced restaurant in the east part of town.
    size: 285
    examples:
      - I'm looking for a cheap restaurant in the north part of town.
      - looking for a restaurant in the moderately priced range
      - I am looking for a cheap restaurant in the south part of town.
      - I am looking for an expensive restaurant that is in the east part of town.
      - Hello, I am looking for a moderately priced restaurant on the north side of town.
      - I am looking for a moderately priced restaurant in the east part of town.
      - East part of town.
  restaurant_that_serves_food:
    role: customer
    says:
      - I am looking for a cheap restaurant that serves Cuban food.
      - I want to find a restaurant in the centre part of town and serves persian food.
      - I would like a restaurant in the north part of town that serves korean food
    size: 236
    examples:
      - Hello, I am looking for a restaurant that serves vegetarian food.
      - Hello, I am looking for a restaurant in any area that serves danish food.
      - I want to find a restaurant in the centre part of town and serves british food.
  don_t_care:
    role: customer
    says:
      - I don't care.
      - How about modern european food?
    size: 101
    examples:
      - Yes, how about modern European food?
      - Don't care.
      - no, I don't care.
  thank_help:
    role: customer
    says: That's it. Thank you, goodbye
    size: 58
    examples:
      - Thank you for your help. Good bye.
      - Thank you for your help!
      - OK thank you for your help!
  anything_else:
    role: customer
    says: Is there anything else?
    size: 57
  what_is_the_address_and_phone_number:
    role: customer
    says: What is the address and phone number?
    size: 45
    examples:
      - No. What is the address and phone number?
  restaurant_on_the_west_town:
    role: customer
    says:
      - Hi. Can you help me find an inexpensive restaurant on the West side of town?
      - I want a restaurant that is moderately priced.
      - I would like a restaurant in the west part of town.
      - I want something cheap in the west part of town.
    size: 45
    examples:
      - I would like a cheap restaurant in the west part of town
      - I'm looking for something cheap in the south part of town.
  what_is_the_phone_number:
    role: customer
    says: What is the phone number?
    size: 38
    examples:
      - Great, What is the phone number?
      - No, what is the phone number?
  can_i_get_the_address_and_phone_number:
    role: customer
    says: Can I get the address and phone number, please?
    size: 36
    examples:
      - Can I get the address and phone number?
      - Can I get the address and postcode, please?
  what_is_the_address:
    role: customer
    says: What is the address?
    size: 36
    examples:
      - OK. What is the address?
  how_about_chinese:
    role: customer
    says:
      - How about chinese food?
      - Is there a chinese restaurant in the south part of town?
    size: 32
    examples:
      - How about chinese type of food?
      - how about chinese?
      - How about Chinese food on the east part of town?
      - chinese food
  any_other:
    role: customer
    says: Are there any other restaurants?
    size: 30
    examples:
      - Are there any other options?
      - Are there any other places?
  doesn_t_matter:
    role: customer
    says: It doesn't matter.
    size: 23
    examples:
      - no, it doesn't matter
  can_you_please_give_me_the_address:
    role: customer
    says: Can you please give me the address and phone number?
    size: 22
    examples:
      - Can you please give me the address?
      - please give me the address and postcode
  goodbye:
    role: customer
    says: Goodbye.
    size: 21
  moderately_priced_restaurant_in_the_south_part:
    role: customer
    says: I am looking for a moderately priced restaurant in the south part of town.
    size: 21
    examples:
      - I would like a moderately priced restaurant in the south part of town
      - I am looking for a moderately priced restaurant in the south part of town, please.
      - Hello, I am looking for a moderately priced restaurant in the south part of town.
      - Hi, I'm looking for a moderately priced restaurant in the south part of town.
      - I am looking for a danish restaurant in the south part of town.
      - I would like a moderately priced restaurant located in the south part of town.
  looking_restaurant_in_the_west_part_of_town:
    role: customer
    says: I am looking for a German restaurant in the west part of town.
    size: 21
    examples:
      - I am looking for a moderately priced restaurant in the west part of town.
      - I am looking for a restaurant in the west part of town.
      - Yes. I am looking for a moderately priced restaurant in the west part of town.
  how_about_indian_food:
    role: customer
    says: How about indian food?
    size: 20
    examples:
      - How about Indian food instead?
      - How about Indian food? Can I have the address and phone number?
      - Indian food
  how_about_asian_oriental:
    role: customer
    says: How about asian oriental food?
    size: 20
    examples:
      - How about asian oriental type of food?
      - how about asian oriental?
      - asian oriental
  please:
    role: customer
    says: Yes, please.
    size: 20
  not_care_about:
    role: customer
    says: I do not care about the price range.
    size: 19
    examples:
      - I do not care.
      - I do not care about the type of food.
      - I do not care about the area of town.
  will_be_all_thank:
    role: customer
    says:
      - That will be all, thank you!
      - Thank you bye bye
    size: 19
    examples:
      - That will be all, thank you. Goodbye.
      - No thank you. Bye bye!
      - No that will be all. Thank you, goodbye.
      - Thank you. Bye.
      - No, that will be all. Thanks!
      - No, that is all I needed. Thank you. Bye bye.
      - That will be all. Thank you very much!
      - No, that will be all. Thank you and goodbye!
  tell_me_the_address_and_phone_number:
    role: customer
    says:
      - Could you tell me the address and phone number please?
      - Yes, I would like their address and phone number.
    size: 19
    examples:
      - Yes, thank you. Could you tell me the address and phone number of that restaurant?
      - Please tell me the address and phone number of the indian restaurant
      - yes. I would like their address and phone number please.
  what_is_the_address_price_range:
    role: customer
    says: What is the address, phone number, and price range?
    size: 18
    examples:
      - What is the phone number and price range?
      - What is the address and price range?
  what_is_the_address_phone_number_and_postcode:
    role: customer
    says: What is the address, phone number, and postcode?
    size: 17
    examples:
      - What is their address, phone number, and postcode?
  phone_number_and_postcode_please:
    role: customer
    says: I would like the phone number and postcode, please.
    size: 17
    examples:
      - phone number and postcode, please.
      - Yes, I would like to have the phone number and postcode please.
      - phone number and postcode
  what_is_the_phone_number_and_area:
    role: customer
    says: What is the phone number and area?
    size: 17
    examples:
      - What is the address, phone number, and area?
  can_you_give_me_the_address_and_phone_number:
    role: customer
    says: Can you give me the address and phone number?
    size: 17
    examples:
      - OK. Can you give me the address and phone number for Restaurant Alimentum?
  thank_you_very_much:
    role: customer
    says: Thank you very much.
    size: 16
    examples:
      - Thank you very much. bye.
      - Great! Thank you very much.
      - Perfect. Thank you very much!
  how_about_italian:
    role: customer
    says: How about italian food?
    size: 16
    examples:
      - How about italian?
      - What about Italian food?
  what_type_of_food_do_they_serve:
    role: customer
    says: What type of food do they serve?
    size: 16
    examples:
      - Sorry what type of food do they serve?
      - What type of food?
  may_i_have_the_address_and_phone_number:
    role: customer
    says: May I have the address and phone number please?
    size: 16
    examples:
      - May I have the address and phone number?
      - Yes, may I have the address and phone number please?
      - That sounds lovely. May I have the address and phone number, please?
      - May I have the address and phone number of the Italian restaurant?
      - May I have the address and phone number of da vinci pizzeria?
  thank_you_that_is_all_i_needed_to_know_good:
    role: customer
    says:
      - Thank you. That is all I needed to know. Good bye.
      - That sounds good. Thank you.
    size: 16
    examples:
      - Thank you! That is all I needed to know. Good night.
      - That sounds good. Thank you for your help.
      - Thank you, that is all I needed to know. Have a good night.
  looking_for_a_restaurant_the_serves_spanish_food:
    role: customer
    says: I'm looking for a restaurant the serves spanish food.
    size: 15
    examples:
      - I'm looking for a restaurant that serves spanish food
      - I am looking for a restaurant serving Spanish food.
      - I am looking for a restaurant serving spanish food, please.
  how_about_a_restaurant_that_serves_european_food:
    role: customer
    says: How about a restaurant that serves European food?
    size: 15
    examples:
      - Yes. How about a restaurant that serves European food?
  need_the_address_and_phone_number:
    role: customer
    says: I need the address and phone number.
    size: 15
    examples:
      - I need the address and phone number, please.
      - I need the address and phone number of a restaurant in the south part of town.
      - I need the address and phone number of a restaurant that serves polish.
      - I need the address, too.
  can_i_have_the_address_and_phone:
    role: customer
    says: Can I have the address and phone number please?
    size: 15
    examples:
      - Can I have the address and phone number?
      - Can I have the phone number please?
      - can i have the phone and address ?
  would_like_the_address_and_phone_number_please:
    role: customer
    says: Yes, I would like the address and phone number, please.
    size: 15
    examples:
      - Yes please, I would like the address and phone number.
  what_is_their_address_and_phone_number:
    role: customer
    says: What is their address and phone number?
    size: 15
    examples:
      - Yes, what is their address and phone number?
  what_is_their_phone_number:
    role: customer
    says: What is their phone number?
    size: 15
    examples:
      - Okay. What is their phone number?
      - What is their phone number and postcode?
  what_is_the_postcode:
    role: customer
    says: What is the postcode?
    size: 14
    examples:
      - What is the postcode please?
  what_is_the_price_range:
    role: customer
    says: what is the price range ?
    size: 14
    examples:
      - Yes, what is the price range?
  would_like_a_cheap_restaurant:
    role: customer
    says: I would like a cheap restaurant that serves greek food
    size: 14
    examples:
      - I would like a cheap restaurant.
  want_to_find_a_restaurant_that_serves_european:
    role: customer
    says: I want to find a restaurant that serves european food and I don't care about the price range.
    size: 13
  any_price_range_will:
    role: customer
    says: Any price range will be fine.
    size: 13
    examples:
      - Any price range will do.
      - Any area will be fine.
  please_give_me_their_address_and_phone_number:
    role: customer
    says: Yes, please give me their address and phone number.
    size: 13
    examples:
      - Can you please give me their address and phone number
  west_part_of_town:
    role: customer
    says: Is it in the west part of town?
    size: 13
    examples:
      - west part of town.
      - No, the west part of town
      - malaysian food in the west part of town
  would_like_a_restaurant_in_the_centre_of_town:
    role: customer
    says: I would like a restaurant in the centre of town that serves thai food
    size: 12
    examples:
      - I would like a restaurant in the centre of town that serves caribbean food
      - I am looking for a place in the centre of town that serves Thai food.
      - I would like to find a restaurant in the centre of town that serves irish food
  want_to_find_a_cheap_restaurant_part_of_town:
    role: customer
    says: I want to find a cheap restaurant in the north part of town. What is the address and food?
    size: 12
    examples:
      - I want to find a cheap restaurant in the north part of town.
      - I want to find a cheap restaurant in the north part of town. What is the address and phone number?
      - I want to find a cheap restaurant in the north part of town. What is the phone number?
      - I want to find a cheap restaurant in the east part of town. What is the address and postcode?
      - I want to find a cheap restaurant in the east part of town.
  how_about_vietnamese_food:
    role: customer
    says: How about vietnamese food?
    size: 12
    examples:
      - ok, how about Vietnamese food?
      - How about vietnamese food, please?
      - vietnamese food
  what_is_their_address:
    role: customer
    says: What is their address?
    size: 12
    examples:
      - What is their address and postcode?
  not_have_a_preference:
    role: customer
    says: I do not have a preference.
    size: 11
  any_restaurants_that_serve_british_food:
    role: customer
    says: Is there any restaurants that serve british food?
    size: 11
  how_about_mediterranean:
    role: customer
    says: How about mediterranean food?
    size: 11
    examples:
      - How about mediterranean?
  looking_for_a_restaurant_that_serves:
    role: customer
    says: I'm looking for a restaurant that serves international food.
    size: 11
    examples:
      - Hello, I am looking for a restaurant that serves international food.
  find_an_expensive_restaurant_part_of_town:
    role: customer
    says: I want to find an expensive restaurant in the east part of town.
    size: 11
    examples:
      - I would like to find an expensive restaurant in the east part of town.
      - I'd like to find an expensive restaurant in the east part of town.
      - I want to find an expensive restaurant in the east part of town. What is the phone number and type of food?
      - I want to find an expensive restaurant in the south part of town. What is the address?
      - I want to find an expensive restaurant in the south part of town. What is the address and phone number?
      - I would like to find an expensive restaurant in the south part of town.
  how_about_thai_food:
    role: customer
    says: How about thai food?
    size: 11
    examples:
      - How about thai?
      - How about thai food instead?
      - How about Thai food in the west part of town?
  about_turkish_food:
    role: customer
    says: How about turkish food?
    size: 11
    examples:
      - Yes, what about Turkish food?
      - Turkish food.
  how_about_portuguese_food:
    role: customer
    says: How about portuguese food?
    size: 11
    examples:
      - Yes, how about portuguese food?
      - portuguese food
  phone_number_and_address_please:
    role: customer
    says: Can I have the phone number and address please?
    size: 11
    examples:
      - phone number and address, please.
      - Okay. May I have the phone number and address please?
  what_phone_number_of_one:
    role: customer
    says: What is the address and phone number of one of them?
    size: 11
    examples:
      - What is the phone number of one of them?
  what_is_their_phone_number_and_post_code:
    role: customer
    says: What is their phone number and post code?
    size: 11
    examples:
      - What is the phone number and post code of Pipasha restaurant?
      - Okay, may I have the address, phone number and post code please?
  good_bye:
    role: customer
    says: Good bye
    size: 10
  dont_care:
    role: customer
    says: i dont care.
    size: 10
  how_about_korean_food:
    role: customer
    says: How about korean food?
    size: 10
    examples:
      - How about Korean food in the Centre of town?
      - How about Korean food in the expensive price range?
  how_about_british:
    role: customer
    says: How about british food?
    size: 10
    examples:
      - How about british?
  what_is_the_phone_number_and_postcode:
    role: customer
    says: What is the phone number and postcode?
    size: 10
  no_preference:
    role: customer
    says: I have no preference.
    size: 10
  bye:
    role: customer
    says: Bye.
    size: 9
    examples:
      - Bye bye.
  can_i_have_a_thai_instead:
    role: customer
    says: Can i have a thai restaurant instead ?
    size: 9
    examples:
      - can i have a thai food instead?
  address_and_phone_number_please:
    role: customer
    says: address and phone number please
    size: 9
  can_i_have_the_address_please:
    role: customer
    says: Can I have the address please?
    size: 9
  phone_number:
    role: customer
    says: Do you have a phone number for them?
    size: 9
  thanks_so_much:
    role: customer
    says: Thanks so much!
    size: 8
    examples:
      - Thank you so much!
  no_that_is_it_thank:
    role: customer
    says: No, that is it. Thank you.
    size: 8
    examples:
      - That is it. Thank you.
      - No, This is it. Thank you
  sounds_good_what_is_their_phone_number:
    role: customer
    says: That sounds good. What is their phone number?
    size: 8
    examples:
      - Sounds good. What is the phone number?
      - Sounds good. What is the postcode and phone number?
  address_and_phone_number_please_2:
    role: customer
    says: Yes, I'd like the address and phone number please.
    size: 8
  could_you_give_me_the_phone_number:
    role: customer
    says: could you give me the phone number and postcode ?
    size: 8
    examples:
      - Yes could you give me the phone number for The Nirala?
      - Could you give me the address and phone number of the one in the north?
  course:
    role: customer
    says: Of course!
    size: 8
  thank_you_for_the_information_goodbye:
    role: customer
    says: Thank you for the information. Goodbye.
    size: 7
    examples:
      - No, thank you for the information. Goodbye.
      - Okay, thank you for the information.
  which_part_of_town:
    role: customer
    says: Which part of town it is in ?
    size: 7
  please_find_me_a_restaurant_in_the_centre_part:
    role: customer
    says: Please find me a restaurant in the centre part of town.
    size: 7
  want_moderately_priced_restaurant_part_of_town:
    role: customer
    says: I want to find a moderately priced restaurant in the north part of town. What is the phone number?
    size: 7
    examples:
      - I want a moderately priced restaurant in the east part of town. What is the phone number?
  looking_for_an_expensive_french_restaurant:
    role: customer
    says: I am looking for an expensive French restaurant in town.
    size: 7
    examples:
      - I am looking for an expensive French restaurant.
      - Is there an expensive French restaurant in town?
  how_about_european_food_instead:
    role: customer
    says: How about European food instead?
    size: 7
    examples:
      - Yes, how about european food instead.
      - How about european food?
  what_is_the_food_type_of_that_restaurant:
    role: customer
    says: what is the food type of that restaurant ?
    size: 7
  may_i_have_the_address_for_anatolia:
    role: customer
    says: May I have the address for Anatolia?
    size: 7
  may_i_have_the_phone_number:
    role: customer
    says: May I have the phone number?
    size: 7
    examples:
      - May I have the phone number and postcode?
  may_i_have_their_address_please:
    role: customer
    says: May I have their address and phone number please?
    size: 7
    examples:
      - May I have their address please?
  phone_number_please:
    role: customer
    says: Phone number please
    size: 7
    examples:
      - Their phone number please.
      - Phone number?
  could_i_have_the_address_and_phone_number_please:
    role: customer
    says: could I have the address and phone number please?
    size: 7
  would_like_to_know_phone_number:
    role: customer
    says: I would like to know one of the address and phone number.
    size: 7
    examples:
      - I would like to know the phone number please
  also_postcode_please:
    role: customer
    says: and also postcode please?
    size: 7
  nope_that_ll_do_it_thank:
    role: customer
    says: Nope, that'll do it, thank you for your help.
    size: 6
    examples:
      - Nope, that'll do it. Thank you very much!
  thank_you_and_good_bye:
    role: customer
    says: Ok thank you and good bye
    size: 6
    examples:
      - Thank you and good bye.
      - no, thank you and good bye
      - That's all I need.. Thank you and good bye.
      - No that would be all. Thank you and good bye.
  thank_you_and_goodbye:
    role: customer
    says: Thank you and goodbye!
    size: 6
    examples:
      - No, that does it. Thank you and goodbye!
      - No, thank you, that does it. Thank you and goodbye!
  too:
    role: customer
    says: You too!
    size: 6
  no_any_price_range_is_fine:
    role: customer
    says: No, any price range is fine.
    size: 6
    examples:
      - No, any price range is fine. Can you recommend one of the restaurants?
  want_an_expensive_restaurant_and_serves_european:
    role: customer
    says: I want an expensive restaurant and serves european food. What is the phone number?
    size: 6
  looking_for_a_moderately_priced_restaurant:
    role: customer
    says: I'm looking for a moderately priced restaurant.
    size: 6
    examples:
      - I am looking for a moderately priced restaurant.
  another_one:
    role: customer
    says: is there another one as well?
    size: 6
  can_i_please_have_their_address:
    role: customer
    says: Can I please have their address and phone number?
    size: 6
    examples:
      - Great, can I please have their address and postcode?
  address_and_postcode_please:
    role: customer
    says: yes, and the address and postcode please.
    size: 6
  can_you_tell_me_what_type_of_food_they_serve:
    role: customer
    says: Can you tell me what type of food they serve?
    size: 6
  'no':
    role: customer
    says: No.
    size: 5
  thank_2:
    role: customer
    says: Ok, thank you
    size: 5
  thanks_again:
    role: customer
    says: Thanks again!
    size: 5
    examples:
      - Thanks again. Goodbye!
  thank_you_for_all_your_help_and_have_a_nice:
    role: customer
    says: Thank you for all your help, and have a nice evening.
    size: 5
  think_that_does_it_thanks:
    role: customer
    says: Okay, I think that does it. Thanks for that.
    size: 5
  any_food_will_be_fine_as_long_as_it_s_moderately:
    role: customer
    says: any type of food will be fine as long as it's moderately priced and in the north part of town.
    size: 5
    examples:
      - any type of food will be fine as long as it is moderately priced and in the west part of town.
      - Any kind of food will be fine as long as it is moderately priced and in the north part of town.
  find_me_a_corsica_restaurant:
    role: customer
    says: Can you find me a corsica restaurant?
    size: 5
    examples:
      - Please find me a corsica restaurant.
  how_about_french:
    role: customer
    says: How about french food?
    size: 5
    examples:
      - How about french?
  how_about_an_italian_restaurant:
    role: customer
    says: Ok, how about an Italian restaurant?
    size: 5
  what_is_the_food_type_they_serve:
    role: customer
    says: What is the food type they serve ?
    size: 5
  what_is_the_address_phone_number_and_type:
    role: customer
    says: What is the address, phone number, and type of food?
    size: 5
    examples:
      - What is the address, phone number, and type of food of one of them?
      - I want to know their address, phone number, and type of food, please
  please_and_the_address:
    role: customer
    says: Yes please. And the address as well.
    size: 5
  address_please:
    role: customer
    says: Address, please.
    size: 5
  will_need_their_address_and_phone_number:
    role: customer
    says: Yes, I will need their address and phone number.
    size: 5
  sounds_great_may_i_have_their_address:
    role: customer
    says: That sounds great! May I have their address and postcode, please?
    size: 5
  could_i_have_their_phone_number:
    role: customer
    says: Could I have their phone number and address?
    size: 5
    examples:
      - Yes, could I have their phone number?
  would_like_their_phone_number_please:
    role: customer
    says: Yes, I would like their phone number and postcode, please.
    size: 5
    examples:
      - I would like their phone number, please.
  thank_3:
    role: agent
    says:
      - Thank you, goodbye.
      - You're welcome. Goodbye.
      - Thank you.
      - thank you good bye
      - You're welcome. Good bye.
      - You're welcome.
      - Thank you for using our system. Good bye
      - Thank you for using the Cambridge restaurant system. Goodbye.
      - enjoy your meal!
    size: 490
    examples:
      - your welcome good bye
  preference:
    role: agent
    says:
      - Do you have a preference on the price?
      - There are several restaurants in the east part of town. Do you have a preference for the type of food or price range?
    size: 365
    examples:
      - Do you have a preference on area?
      - Do you have a preference on the type of food?
  no_restaurants_would:
    role: agent
    says:
      - There are no restaurants matching your request. Would you like a different restaurant?
      - I'm sorry, there are no restaurants matching your request. Would you like to try something else?
      - There are no Caribbean restaurants. Would you like something else?
      - There are no matching records found for that request.
    size: 292
    examples:
      - There are no restaurants matching your request. Would you like a different one?
      - I'm sorry, there is not restaurants matching your request. Would you like to try something else?
      - There are no Caribbean restaurants in the south of town. Would you like something else?
      - There is not a restaurant matching your request. Would you like a different restaurant?
      - I'm sorry, there are no restaurants serving catalan food in your price range. Would you like to try something else?
  street_phone_number_is_01223:
    role: agent
    says:
      - Cote is located on Bridge Street City Centre, and their phone number is 01223 311053. Is there anything else I can help you with?
      - Their address is Thompsons Lane Fen Ditton and their phone number is 01223 362525.
      - Their address is 36 Saint Andrews Street and their phone number is 01223 462354.
    size: 156
    examples:
      - There is an expensive restaurant that serves mediterranean food located at Thompsons Lane Fen Ditton. Their phone number is 01223 362525.
      - Their phone number is 01223 462354 and their address is 36 Saint Andrews Street.
      - its address is 36 Saint Andrews Street and phone number is 01223 462354
  restaurant_part_of_town:
    role: agent
    says:
      - Cote is a French restaurant in the city centre and is in the expensive price range.
      - Nandos is a cheap restaurant in the south part of town, serving Portuguese food.
      - which area would you like?
      - bloomsbury restaurant is an international restaurant in the centre area.
      - There are three restaurants that serve Chinese food in the south part of town. What price range would you like?
      - Does the price range matter to you?
    size: 93
    examples:
      - Cote is an expensive French restaurant in the city centre.
      - Nandos is cheap restaurant in the south part of town serving Portuguese food. Would you like their phone number?
      - There are three restaurants in the south part of town that serve Chinese food. What price range would you like?
      - Does the price range matter?
      - Cote is a French restaurant located in the centre part of town and is in the expensive price range. Is there anything else I can help you with today?
      - Nandos is a nice restaurant in the South part of town. It is in the cheap price range and serves Portuguese food.
  hotel_139_huntingdon_road_city_centre:
    role: agent
    says:
      - The address is Cambridge Lodge Hotel 139 Huntingdon Road City Centre and the phone number is 01223 355166.
      - the cambridge lodge restaurant is located at Cambridge Lodge Hotel 139 Huntingdon Road City Centre and their phone number is 01223 355166.
    size: 59
    examples:
      - Cambridge lodge restaurant serves european food, their phone number is 01223 355166 and address is Cambridge Lodge Hotel 139 Huntingdon Road City Centre
      - Cambridge Lodge restaurant is located at Cambridge Lodge Hotel 139 Huntingdon Road City Centre and their phone number is 01223 355166.
      - Cambridge Lodge Restaurant serves European food and it is in the expensive price range. The phone number is 01223 355166 and the address is Cambridge Lodge Hotel 139 Huntingdon Road City Centre.
      - Cambridge Lodge Restaurant is in the west part of town, at Cambridge Lodge Hotel 139 Huntingdon Road City Centre. Their phone number is 01223 355166.
      - their address is Hotel 139 Huntingdon Road City Centre and their phone number is 01223 355166.
      - Cambridge Lodge Restaurant serves European food and is located at Cambridge Lodge Hotel 139 Huntingdon Road City Centre.
  golden_wok_191_histon_road_chesterton:
    role: agent
    says:
      - The Golden Wok is located at 191 Histon Road Chesterton. Is there anything else I can help you with today?
      - golden wok is in the north area, its phone number is 01223 350688. Their address is 191 Histon Road Chesterton
    size: 45
    examples:
      - The golden wok is located at 191 histon road chesterton
      - their phone number is 01223 350688 and their address is 191 Histon Road Chesterton
      - The Golden Wok's phone number is 01223 350688 and they are located at 191 Histon Road Chesterton. Is there anything else I can help you with today?
      - The address for Golden Wok is 191 Histon Road Chesterton and the phone number is 01223 350688.
      - The Golden Wok is located at 191 Histon Road Chesterton , and there address is 01223 350688. The Nirala is located at 7 Milton Road Chesterton, and their phone number is 01223 360966. Is there anything else I can help you with?
      - Golden Wok is located in the north part of town and is the moderate price range. Their address is 191 Histon Road Chesterton.
      - They are located at 191 Histon Road Chesterton
  anything_else_i_can_help:
    role: agent
    says: The phone number is 01223 244955. Is there anything else I can help you with?
    size: 41
    examples:
      - Is there anything else I can help you with?
      - the phone number is 01223 244955, Is there anything I can help you with?
      - Is there anything else I can help you with today?
  european:
    role: agent
    says:
      - The cambridge lodge restaurant serves european food in the west part of town
      - What area are you looking for?
      - The River Bar Steakhouse and Grill is in the cheap price range and features a modern European menu.
    size: 37
    examples:
      - cambridge lodge restaurant serves european food in the expensive price range.
      - The the river bar steakhouse and grill is cheap and serves modern european food
      - Cambridge Lodge Restaurant is in the west part of town, and it serves European food.
      - What area of town are you looking for?
      - The Cambridge lodge restaurant is in the cheap price range and in the west part of town.
      - What area are you interested in?
  number_01223_located:
    role: agent
    says:
      - The phone number for meghna is 01223 727410 and they are located at 205 Victoria Road Chesterton. Can I help you with anything else today?
      - prezzo's address is 21 - 24 Northampton Road, their phone number is 01799 521260.
      - Saint Johns Chop House is a British restaurant located at 21 - 24 Northampton Street.
    size: 34
    examples:
      - The phone number for Meghna is 01223 727410 and is located at 205 Victoria Road Chesterton
      - Prezzo is an Italian restaurant in the west of town, and is in the moderate price range. The address is 21 - 24 Northampton Road and the phone number is 01799 521260.
      - saint johns chop house phone number is 01223 353110 and is located at 21 - 24 Northampton Street
      - meghna is located at 205 Victoria Road Chesterton. Can I help you with anything else?
      - The phone number for meghna is 01223 727410 and they are located at 205 Victoria Road Chesterton. The postcode is C.B 4, 3 L.F.
      - Meghna is located at 205 Victoria Road Chesterton and their number is 01223 727410. Is there anything else I can do for you today?
  meghna_restaurant_in_the_west_part_of_town:
    role: agent
    says: Meghna is an indian restaurant in the west part of town and in the moderate price range.
    size: 30
    examples:
      - Meghna is an Indian restaurant in the west part of town and is in the moderate price range.
      - Meghna, is in the west part of town and in the moderate price range.
      - Meghna is an Italian restaurant in the west part of town, and is in the moderate price range.
      - Meghna is an Indian restaurant, it is in the moderate price range, and it is in the west part of town. Would you like the phone number?
      - Meghna is an Indian restaurant, it is in the moderate price range, and it is in the west part of town. The address is 205 Victoria Road Chesterton.
      - Meghna is a nice indian restaurant in the west part of town.
      - Meghna is located in the west part of town.
  south_part_of_town_and_in_the_moderate_price:
    role: agent
    says:
      - Pizza hut cherry hinton is in the south part of town and in the moderate price range. Would you like their location?
      - There is restaurant alimentum which is a modern european restaurant located in the south part of town and is in the moderate price range.
      - 'There are two restaurants: Pizza Hut Cherry Hinton and Restaurant Alimentum.'
    size: 30
    examples:
      - Pizza Hut Cherry Hinton is in the south part of town and in the moderate price range.
      - Restaurant Alimentum serves modern European food and is located in the south part of town and is in the moderate price range.
      - the pizza hut cherry hinton is moderately priced and in the south part of town. Would you like their location?
      - Restaurant Alimentum is also located in the south part of town and is in the moderate price range.
      - pizza hut cherry hinton is located in the south part of town and is in the moderate price range. Would you like more information for them?
      - Pizza Hut Cherry Hinton is an Italian restaurant, it is on the south part of town, and it is in the moderate price range. Would you like the address and phone number?
  finders_corner_newmarket_road_number_is_01223:
    role: agent
    says: The address for the Missing Sock is Finders Corner Newmarket Road and the phone number is 01223 812660.
    size: 29
    examples:
      - Their address is Finders Corner Newmarket Road.
      - the address of the missing sock is Finders Corner Newmarket Road and phone number is 01223 812660
      - the missing sock is located at Finders Corner Newmarket Road and their phone number is 01223 812660.
      - The phone number is 01223 812660 and the address is Finders Corner Newmarket Road.
      - Their phone number is 01223 812660 and their address is Finders Corner Newmarket Road.
      - They are at Finders Corner Newmarket Road, and their number is 01223 812660 .
  re_welcome_enjoy:
    role: agent
    says:
      - Thank you and have a great day!
      - You're welcome, enjoy your food.
    size: 28
    examples:
      - you're welcome, enjoy!
      - Thank you, have a great day!
      - You're welcome. Good bye and have a great day!
      - You're welcome. Enjoy your meal!
  address_is_14_16_bridge_street_the_postcode:
    role: agent
    says: The address is 14 - 16 Bridge Street, the postcode is CB21UF, and the phone number is 01223 464630.
    size: 27
  da_vinci_20_milton_road_chesterton:
    role: agent
    says:
      - da vinci pizzeria is located at 20 milton road chesterton and the phone number is 01223 351707.
      - Da Vinci Pizzeria is in the north part of town. The address is 20 Milton Road Chesterton.
    size: 25
    examples:
      - Da Vinci Pizzeria is at 20 Milton Road Chesterton, and their phone number is 01223 351707.
      - da vinci pizzeria is in the north part of town their address is 20 Milton Road Chesterton.
      - The address for Da Vinci Pizzeria is 20 Milton Road Chesterton and the phone number is 01223 351707.
      - Da Vinci Pizzeria is a cheap Italian restaurant in the north. It's address is 20 Milton Road, Chesterton.
      - da vinci pizzeria is located at 20 Milton Road Chesterton. Their phone number is 01223 351707. Is there anything else I can help you with?
      - their address is 20 Milton Road Chesterton
      - da vinci pizzeria is located at 20 milton road chesterton and they can be reached at 01223 351707
      - The address is 20 Milton Road Chesterton and the phone number is 01223 351707.
  phone_number_is_01223_302010:
    role: agent
    says:
      - Their phone number is 01223 302010.
      - Their number is 01223 400170. Is there anything else I can do for you?
    size: 25
    examples:
      - cotto's phone number is 01223 302010.
      - Is there anything else I can do for you?
  address_is_cambridge_phone_number_is_01223:
    role: agent
    says:
      - Nandos is located in the south area. Address is Cambridge Leisure Park Clifton Way and phone number is 01223 327908.
      - The address is 3-34 Saint Andrews Street, and the phone number is 01223 327908. Do you need anything else?
    size: 21
    examples:
      - Nandos' address is Cambridge Leisure Park Clifton Way and their phone number is 01223 327908.
      - Nandos is a portuguese restaurant in the south part of town. Their address is Cambridge Leisure Park Clifton Way and their phone number is 01223 327908
      - nandos is a portuguese restaurant in the cheap price range located in the south part of town. The address is cambridge leisure park clifton way and the phone number is 01223 327908
      - Nandos's address is Cambridge Leisure Park Clifton Way and the phone number is 01223 327908. Is there anything else I can help you with?
      - The address is Cambridge Leisure Park Clifton Way, and the phone number is 01223 327908. Can I help you with anything else?
      - Nandos is a Portuguese restaurant, it is in the cheap price range, and it is on the south side of town. The address is Cambridge Leisure Park Clifton Way, and the phone number is 01223 327908.
  city_24_green_street_phone_number:
    role: agent
    says: Bangkok City is located in 24 Green Street City Centre and their phone number is 01223 354382.
    size: 21
    examples:
      - bangkok city's address is 24 Green Street City Centre and their phone number is 01223 354382
      - Bangkok City is at 24 Green street city and phone number is 01223 354382.
      - The address is 24 Green Street City Centre, and the phone number is 01223 354382.
      - their phone number is 01223 354382 and address is 24 Green Street City Centre.
      - The phone number for Bangkok city is 01223 354382 and the address is 24 Green Street City Centre.
  thank_you_and_good_bye_2:
    role: agent
    says: Thank you and good bye
    size: 20
  serve_italian_food:
    role: agent
    says: They serve italian food.
    size: 20
    examples:
      - They serve italian food. Can I help you with anything else?
  da_vinci_pizzeria_cheap_price_town:
    role: agent
    says: Da vinci pizzeria serves Italian food in the cheap price range and is in the North part of town.
    size: 20
    examples:
      - Da vinci pizzeria serves Italian food in the cheap price range and it is in the North part of town.
      - Da vinci pizzeria serves italian food, is in the north part of town and is in the cheap price range.
      - da vinci pizzeria serves italian food in the cheap price range and in the centre of town, is there anything else i can help you with?
      - Da vinci pizzeria is located in the north part of town and in the cheap price range.
      - Da Vinci pizzeria is in the north part of town and in the cheap price range. Would you like their location?
      - da vinci pizzeria is in the north part of town and in the cheap price range. Their phone number is 01223 351707
      - Da Vinci Pizzeria is a restaurant serving Italian food in the north part of town. Would you like any additional information?
  bangkok_city_serves_thai_food_in_the_centre:
    role: agent
    says: bangkok city serves thai food in the centre of town.
    size: 20
    examples:
      - Bangkok city serves Thai food in the centre of town. Would you like their phone number or address?
      - Bangkok city serves Thai food and is in the expensive price range.
  postcode:
    role: agent
    says: The postcode is C.B. 1 7 D.Y
    size: 20
    examples:
      - Their postcode is C.B. 1 7 D.Y
      - The phone number is 01223 327908 and the postcode is C.B 1, 7 D.Y
      - The postcode is C.B 1, 7 D.Y and the phone number is 01223 412430
      - The postcode is C B 1 7 D Y and the phone number is 01223 400170.
      - The postcode for The Lucky Star is C.B. 1 7 D.Y
      - The postcode for frankie and bennys is C.B. 1 7 D.Y
      - The postcode for dojo noodle bar is C.B. 1 7 D.Y
  curry_451_newmarket_road_fen_ditton:
    role: agent
    says: Curry Prince is located at 451 Newmarket Road Fen Ditton; their phone number is 01223566388.
    size: 20
    examples:
      - Curry Prince is at 451 Newmarket Road Fen Ditton.
      - curry prince is located at 451 newmarket road fen ditton. Is there anything else I can help you with?
      - Yes, the Curry Prince is located at 451 Newmarket Road Fen Ditton and their phone number is 01223 566388. Can I help you with anything else?
      - The curry prince is located at 451 Newmarket Road Fen Ditton and their phone number is 01223 566388. Can I help you with anything else today?
      - the phone number for the curry prince is 01223 566388 and they are located at 451 Newmarket Road Fen Ditton.
      - 451 Newmarket Road Fen Ditton
  thanh_binh_is_a_vietnamese_west_of_town:
    role: agent
    says:
      - Thanh Binh is a Vietnamese restaurant in the west of town, and is in the cheap price range.
      - Thanh Binh serves Vietnamese food and is located in the west part of town. Would you like more info on it?
    size: 20
    examples:
      - Thanh Binh is a Vietnamese restaurant in the west of town and is in the cheap price range. The phone number is 01223 362456.
      - Thanh binh is a vietnamese restaurant in the west part of town. Would you like their location?
      - Thanh binh is located in the west part of town and is in the cheap price range. Would you like their information?
      - Thanh Binh is a Vietnamese restaurant, it is in the cheap price range, and it is on the west side of town. Would you like the address and phone number?
      - Thanh binh is a nice restaurant that serves Vietnamese food and is in the cheap price range.
      - Thanh binh is in the cheap price range and serves Vietnamese food.
  cambridge_leisure_park_clifton_way_cherry:
    role: agent
    says:
      - The Lucky Star is located at Cambridge Leisure Park Clifton Way Cherry Hinton. Is there anything else I can help you with today?
      - The address is Cambridge Leisure Park Clifton Way Cherry Hinton.
    size: 20
    examples:
      - The lucky star is located at cambridge leisure park clifton way cherry hinton. Is there anything else I can help you with?
      - Cambridge Leisure Park Clifton Way Cherry Hinton
      - The Lucky Star is located at Cambridge Leisure Park Clifton Way Cherry Hinton.
      - The address is Cambridge Leisure Park Clifton Way.
      - The address of the lucky star is, Cambridge Leisure Park Clifton Way Cherry Hinton. Is there anything else I can help you with?
      - Cambridge Leisure Park Clifton Way Cherry Hinton 01223 244277
      - The lucky star is located at Cambridge Leisure Park Clifton Way Cherry Hinton. Can I help you with anything else?
      - Nandos is located at Cambridge Leisure Park Clifton Way. Is there anything else I can help you with today?
  saigon_city_serves_asian_oriental_food:
    role: agent
    says: Saigon city serves asian oriental food and is located in the north part of town. Would you like their location?
    size: 20
    examples:
      - Saigon City serves Asian Oriental food and is in the north part of town. Would you like the address and phone number?
      - Saigon City is located in the north part of town and serves Asian Oriental food. Would you like their address?
      - Saigon city serves Asian oriental food, is in the north part of town and in the expensive price range.
  thank_you_for_using_system_good_bye:
    role: agent
    says: Thank you for using the Cambridge restaurant system. Good bye.
    size: 18
    examples:
      - Good bye. Thank you for using the system.
      - Thank you for using Cambridge restaurant system. Good bye.
      - Thank you for using the system. Good bye.
      - Thank you very much for using the Cambridge Restaurant System.
  2g_cambridge_leisure_park_cherry_hinton:
    role: agent
    says: Chiquito restaurant bar is located at 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton and their phone number is 01223 400170.
    size: 18
    examples:
      - Chiquito restaurant bar is at 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton and their phone number is 01223 400170.
      - Chiquito Restaurant Bar is located at 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton. The phone number is 01223 400170.
      - chiquito restaurant bar is located at 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton and can be reached at 01223 400170.
      - Chiquito restaurant bar is in the south part of town. It's address is 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton, and it's phone number is 01223 400170.
      - Chiquito restaurant bar is a mexican restaurant located in the south part of town in the expensive price range. Their phone number is 01223 400170 and their address is 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton.
      - The address is 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton.
      - chiquito restaurant bar is an expensive restaurant on the south part of town, their address is 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton
  little_seoul_restaurant_korean:
    role: agent
    says:
      - Little Seoul is an expensive restaurant that serves Korean food.
      - Little Seoul is a Korean restaurant in the epensive price range. It is located in the centre area.
    size: 17
    examples:
      - Little Seoul serves Korean food. It's an expensive restaurant that is located in the city centre.
      - Little Seoul is a Korean restaurant.
      - little seoul is in the centre and serves korean food
      - Little Seoul is a korean restaurant in the centre of town. Would you like their phone number?
      - Little Seoul is an expensive restaurant in the Centre area. Would you like the address?
  la_margherita_is_an_italian_restaurant_west:
    role: agent
    says:
      - la margherita is an italian restaurant in the area of west in the cheap price range.
      - What about La Margherita? They serve Italian.
    size: 16
    examples:
      - Prezzo is an italian restaurant in the area of west in the moderate price range.
      - How about La Margherita?
      - La Margherita is an Italian restaurant located in the west part of town in the cheap price range.
      - la margherita is an italian restaurant in the west part of town. Would you like their location?
  lucky_star_is_also_a_cheap_restaurant:
    role: agent
    says: The Lucky Star is also a cheap restaurant in the south part of town. It serves Chinese food.
    size: 15
  address_is_17_magdalene_street_city_centre:
    role: agent
    says: Thanh binh's address is 17 Magdalene Street City Centre and their phone number is 01223 362456.
    size: 15
    examples:
      - thanh binh's address is 17 Magdalene Street City Centre
      - The address is 17 Magdalene Street City Centre, and the phone number is 01223 362456.
      - its address is 17 Magdalene Street City Centre and the phone number is 01223 362456 .
      - thanh binh is located at 17 Magdalene Street City Centre and phone number is 01223 362456.
      - The address is 17 Magdalene Street City Centre.
      - 17 Magdalene Street City Centre
      - There is thanh binh in the west area at 17 Magdalene Street City Centre, phone number is 01223 362456.
  grafton_hotel_619_newmarket_road_fen:
    role: agent
    says: Grafton Hotel 619 Newmarket road Fen Ditton. The phone number is 01223 241387.
    size: 15
    examples:
      - Grafton Hotel 619 Newmarket Road Fen Ditton
      - Their address is Grafton Hotel 619 Newmarket Road Fen Ditton
      - The Grafton Hotel restaurant serves British food. It is located at Grafton Hotel 619 Newmarket Road Fen Ditton, and it's phone number is 01223 241387.
      - grafton hotel restaurant is an expensive british restaurant in the east part of town. Their address is Grafton Hotel 619 Newmarket road Fen Ditton and their phone number is 01223 241387
      - The address of the Grafton Hotel Restaurant is Grafton Hotel 619 Newmarket Road Fen Ditton.
  restaurant_two_serves_french_food_and_is_located:
    role: agent
    says: Restaurant Two Two serves French food, and is located in the north part of town.
    size: 14
    examples:
      - Restaurant Two Two serves French food. Would you like the location information?
      - Restaurant two two is a nice place that serves French food in the expensive price range and is in the North part of town.
  expensive_mediterranean_restaurant_in_the_centre:
    role: agent
    says:
      - La mimosa is an expensive mediterranean restaurant in the centre part of town. Would you like their location?
      - There are three Mediterranean restaurants in the centre of town. Would you prefer an expensive or a cheap restaurant?
    size: 14
  la_spanish_restaurant_centre_price:
    role: agent
    says:
      - la raza is a Spanish restaurant in the city centre that is in the cheap price range.
      - yes. la tasca is a nice spanish restaurant in the moderate price range.
    size: 14
    examples:
      - la raza is a spanish restaurant, in the cheap price range and in the centre part of town.
      - La Tasca is a moderately priced Spanish restaurant in Centre.
      - La Raza is a Spanish restaurant, it is in the cheap price range, and it is located in the centre part of town. Would you like the phone number?
      - La Raza is a cheap Spanish restaurant in the centre of town.
  yu_garden_is_a_chinese_restaurant_in_the_east:
    role: agent
    says: Yu Garden is a Chinese restaurant in the east part of town.
    size: 13
    examples:
      - yu garden is a chinese restaurant in the east of town.
      - Yu Garden is a chinese restaurant in the east area.
      - Yu Garden is a Chinese restaurant located in the east part of town and is in the expensive price range. Would you like their address?
  located_in_the_north_part_of_town:
    role: agent
    says: it is located in the north part of town
    size: 13
    examples:
      - it is located in the south part of town
      - The nirala is located in the north part of town and in the moderate price range.
  three_restaurants_serving_turkish_food:
    role: agent
    says: There are three restaurants serving Turkish food in the center of town. What price range would you like?
    size: 13
    examples:
      - There are three restaurants that serve Turkish food in the center of town. What price range would you like?
      - Yes, there are three restaurants serving Turkish food in the center of town.
  phone_number_is_01223_368786_may_i_help:
    role: agent
    says: Their phone number is 01223 368786. May I help you with anything else?
    size: 13
  no_jamaican_restaurants_would_you_care:
    role: agent
    says: There are no jamaican restaurants, would you care for another type of food?
    size: 12
  cow_pizza_kitchen_and_bar_is_a_moderately_priced:
    role: agent
    says: the cow pizza kitchen and bar is a moderately priced gastropub in the centre of town. It's located on Corn Exchange Street, and the phone number is 01223 308871.
    size: 12
    examples:
      - The Cow Pizza Kitchen and Bar is a moderately priced gastropub in the centre area. Would you like their address and phone number?
  anatolia_is_located_at_30_bridge_street_city:
    role: agent
    says: Anatolia is located at 30 bridge street city centre. Is there anything else I can help you with?
    size: 12
    examples:
      - Anatolia is located at 30 Bridge Street City Centre.
      - Anatolia is located at 30 Bridge Street City Centre, phone number is 01223 362372
      - the anatolia is located at 30 Bridge Street City Centre. Is there any other information you need?
      - Anatolia is in the moderate price range and is located at 30 Bridge Street City Centre.
  postcode_2:
    role: agent
    says: Their postcode is C.B 2, 1 U.J.
    size: 11
    examples:
      - The postcode is C.B 2, 1 U.J.
      - The postcode of the nirala is C.B 2, 1 U.J.
  529_newmarket_road_fen_01223_248882:
    role: agent
    says: Their address is 529 Newmarket Road Fen Ditton, their phone number is 01223 248882 and their postcode is C.B 5, 8 P.A.
    size: 11
    examples:
      - The address is 529 Newmarket Road Fen Ditton, the postcode is C.B 5, 8 P.A and the phone number is 01223 248882.
      - Yu Garden is a Chinese restaurant in the east part of town. Their address is 529 Newmarket Road Fen Ditton, phone number 01223 248882 and postcode C.B 5, 8 P.A.
      - 01223 248882, and the postcode is C.B 5, 8 P A
      - Yu Garden is at 529 Newmarket Road Fen Ditton, postcode C.B 5, 8 P.A. The phone number is 01223 248882.
      - Yu Garden is located at 529 Newmarket Road Fen Ditton, C.B 5, 8 P.A, and the number is 01223 248882.
  pizza_hut_fen_ditton_their_phone_number:
    role: agent
    says: There is Pizza Hut Fen Ditton, their phone number is Cambridge Retail Park Newmarket Road Fen Ditton and postal code is C.B 5, 8 W.R.
    size: 11
  nirala_is_a_moderately_priced_restaurant:
    role: agent
    says: the nirala is a moderately priced restaurant in the north part of town.
    size: 10
    examples:
      - The Nirala is a moderately priced restaurant in the north of town, and it serves Indian food. Would you like the phone number?
  frankie_and_bennys_italian_south_part_of_town:
    role: agent
    says: Frankie and Bennys is an expensive Italian restaurant in the south part of town. Would you like their address?
    size: 10
    examples:
      - Frankie and Bennys is an expensive Italian restaurant in the south part of town.
      - frankie and bennys is an italian restaurant in the south part of town. Would you like their location?
      - Frankie and Bennys is an Italian restaurant in the south part of town and is in the expensive price range.
      - frankie and bennys is in the south part of town.
  saint_johns_chop_house_serves_british:
    role: agent
    says: saint johns chop house serves british food, is in the west area of town and is in the moderate price range
    size: 10
    examples:
      - Saint johns chop house serves british food in the west part of town and is in the moderate price range. Would you like their location?
      - Saint Johns Chop House serves british food .
      - saint johns chop house ?
  cheap_price_range:
    role: agent
    says: They are in the cheap price range.
    size: 10
    examples:
      - They are in the expensive price range.
      - Nandos is in the cheap price range.
  re_very_welcome:
    role: agent
    says: You're very welcome. Good bye.
    size: 9
    examples:
      - You're very welcome.
      - You are very welcome. Good bye.
  found_two_they_are_da_vinci_pizzeria_and_royal:
    role: agent
    says: I have found two. They are Da Vinci pizzeria and Royal Spice.
    size: 9
  gourmet_burger_kitchen_expensive_price_range:
    role: agent
    says: Gourmet Burger Kitchen is a restaurant serving North American food and in the Expensive price range. The phone number is 01223 312598 and the address is Regent Street City Centre.
    size: 9
    examples:
      - gourmet burger kitchen is in the expensive price range their phone number is 01223 312598 and their address is Regent Street City Centre
  address_is_victoria_avenue_chesterton_and_phone:
    role: agent
    says: it's address is Victoria Avenue Chesterton, and phone number is 01733 553355.
    size: 9
    examples:
      - Their phone number is 01733 553355 and their address is Victoria Avenue Chesterton C.B 4, 1 E.H
  serves_food_is_located_part_of_town:
    role: agent
    says: the lucky star serves chinese food, is located in the south part of town and is in the cheap price range. Would you like more information for them?
    size: 8
    examples:
      - Yes, the lucky star serves chinese food, is located in the south part of town and is in the cheap price range. Would you like their location?
      - la raza serves spanish food, is located in the centre part of town and is in the cheap price range. Would you like more information for them?
  address_is_cambridge_leisure_park_clifton_way:
    role: agent
    says: The address is Cambridge Leisure Park Clifton Way Cherry Hinton and the phone number is 01223 412430.
    size: 8
    examples:
      - The address is Cambridge Leisure Park Clifton Way Cherry Hinton. The phone number is 01223 412430.
      - Their address is Cambridge Leisure Park Clifton Way Cherry Hinton and phone number is 01223 412430
      - The address is Cambridge Leisure Park Clifton Way Cherry Hinton, the postcode is CB17DY, and the phone number is 01223 412430.
      - Frankie and bennys is located in the south part of town and in the expensive price range. Their address is Cambridge Leisure Park Clifton Way Cherry Hinton and their phone number is 01223 412430.
  chesterton_do_you_need_any_other_information:
    role: agent
    says: It is at 20 Milton Road Chesterton. Do you need any other information.
    size: 8
    examples:
      - Royal spice is located at Victoria Avenue Chesterton. Do you need any other information?
  fitzbillies_restaurant_serves_british_food:
    role: agent
    says: fitzbillies restaurant serves British food, is located in the centre of town and is in the expensive price range.
    size: 8
    examples:
      - Fitzbillies restaurant serves British food, is located in the center of town and is in the expensive price range.
  good_evening:
    role: agent
    says: Have a good evening.
    size: 7
    examples:
      - Thank you, and have a good evening!
  chiquito_restaurant_bar_serves_mexican_food:
    role: agent
    says: chiquito restaurant bar serves mexican food, in the expensive price range and in the south part of town
    size: 7
    examples:
      - Yes. chiquito restaurant bar serves mexican food in the expensive price range and is located in the south part of town.
      - chiquito restaurant bar serves mexican food in the south part of town. Would you like their location?
      - chiquito restaurant bar serves mexican food, is located in the south part of town, and is in the expensive price range. Would you like their location?
      - Chiquito restaurant bar serves Mexican food.
      - Chiquito Restaurant Bar serves Mexican food. It's an expensive restaurant in the south part of town.
      - Chiquito Restaurant Bar serves expensive Mexican food in the south part of town. Would you like more info?
  anatolia_and_efes_restaurant_are_moderately:
    role: agent
    says: anatolia and efes restaurant are moderately priced, while meze bar restaurant is expensive.
    size: 7
  phone_number_is_01223_362456:
    role: agent
    says: The phone number is 01223 362456.
    size: 7
    examples:
      - thanh binh's phone number is 01223 362456
  two_restaurants_serving_portuguese_food_nandos:
    role: agent
    says: There are two restaurants serving portuguese food. Nandos in the South and Nandos in City Center. Would you like further information on either of those?
    size: 6
  missing_sock_fits_your_criteria_it_is_on_finders:
    role: agent
    says: The Missing Sock fits your criteria. It is on Finders Corner Newmarket Road, Postode isC.B 25, 9 A.Q
    size: 6
  address_is_cambridge_leisure_park_clifton_way_nandos:
    role: agent
    says: Nandos's address is Cambridge Leisure Park Clifton Way C.B 1, 7 D.Y
    size: 6
    examples:
      - The address is Cambridge Leisure Park Clifton Way, C.B 1, 7 D.Y.
  yu_garden_s_address_is_529_newmarket_road:
    role: agent
    says: Yu Garden's address is 529 Newmarket Road Fen Ditton. Is there anything else I can help you with today?
    size: 6
  what_part_of_town_would:
    role: agent
    says: What part of town would you like?
    size: 5
    examples:
      - In what part of town?
      - There are four restaurants that serve European food. What part of town would you like?
  phone_number_for_the_lucky_star_is_01223_244277:
    role: agent
    says: The phone number for The Lucky Star is 01223 244277. May I help you with anything else?
    size: 5
    examples:
      - The phone number of The Lucky Star is 01223 244277.
  address_is_quayside_off_bridge_street:
    role: agent
    says: their address is Quayside Off Bridge Street and their phone number is 01223 307030
    size: 5
