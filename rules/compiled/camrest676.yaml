# camrest676: compiled by cuecard from build/camrest676.jsonl (676 interactions, 2744 turns).
# 10 topics (pizzeria, bangkok, bennys, curry, chiquito, hut, lucky, binh, nirala, chop), 121 customer acts, 73 agent acts, 269 rules.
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
    agent_acts: 96
    customer_clustered: 0.9974
    agent_clustered: 0.9909
    topics: 10
    rules: 269
matcher:
  threshold: 0.2
  keyword_weight: 0.5
  prune: 0.2
  word_threshold: 0.25
topics:
  pizzeria:
    actions:
      - da_vinci_pizzeria_cheap_price_range
      - da_vinci_pizzeria_20_milton_road
      - address_is_victoria_avenue_chesterton_and_phone
      - want_to_find_a_cheap_restaurant_part_of_town
      - two_they_are_da_vinci_pizzeria_and_royal_spice
    triggers:
      - da_vinci_pizzeria_cheap_price_range
      - da_vinci_pizzeria_20_milton_road
      - two_they_are_da_vinci_pizzeria_and_royal_spice
      - address_is_victoria_avenue_chesterton_and_phone
  bangkok:
    actions:
      - bangkok_city_serves_thai_food_in_the_centre
      - city_24_green_phone_number_is_01223
      - can_i_have_a_thai_instead
      - how_about_thai_food
    triggers:
      - bangkok_city_serves_thai_food_in_the_centre
      - city_24_green_phone_number_is_01223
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
      - what_type_of_food_are_you_looking
      - looking_restaurant_part_of_town
      - phone_number_is_01223_566388
      - yu_garden_s_address_is_529_newmarket_road
      - yu_garden_is_a_chinese_restaurant_in_the_east
      - 529_newmarket_road_fen_01223_248882
      - grafton_hotel_619_newmarket_road_fen
      - pizza_hut_fen_ditton_their_phone_number
    triggers:
      - what_type_of_food_are_you_looking
      - curry_451_newmarket_road_fen_ditton
      - grafton_hotel_619_newmarket_road_fen
      - phone_number_is_01223_566388
      - yu_garden_is_a_chinese_restaurant_in_the_east
      - 529_newmarket_road_fen_01223_248882
      - pizza_hut_fen_ditton_their_phone_number
      - yu_garden_s_address_is_529_newmarket_road
  chiquito:
    actions:
      - restaurant_bar_2g_cambridge_leisure_park
      - chiquito_restaurant_bar_serves_mexican_food
    triggers:
      - restaurant_bar_2g_cambridge_leisure_park
      - chiquito_restaurant_bar_serves_mexican_food
  hut:
    actions:
      - south_part_of_town_and_is_in_the_moderate_price
      - g4_cambridge_leisure_park_clifton_way
      - moderately_priced_restaurant_in_the_south_part
      - address_is_cambridge_leisure_park_clifton_way_2
      - cow_pizza_kitchen_and_bar_centre_number
      - restaurant
      - price_range
      - address_is_quayside_off_bridge_street
    triggers:
      - south_part_of_town_and_is_in_the_moderate_price
      - g4_cambridge_leisure_park_clifton_way
      - restaurant
      - price_range
      - cow_pizza_kitchen_and_bar_centre_number
      - address_is_cambridge_leisure_park_clifton_way_2
      - address_is_quayside_off_bridge_street
  lucky:
    actions:
      - lucky_star_is_also_a_cheap_restaurant
      - cambridge_leisure_park_clifton_way_cherry
      - two_restaurants_serving_portuguese_food_nandos
      - nandos_address_phone_number_is_01223_327908
      - no_restaurants_would
      - phone_number_for_the_lucky_star_is_01223_244277
    triggers:
      - nandos_address_phone_number_is_01223_327908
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
      - phone_number_road
      - meghna_restaurant_in_the_west_part_of_town
      - thompsons_lane_fen_phone_number_is_01223
    triggers:
      - meghna_restaurant_in_the_west_part_of_town
      - phone_number_road
      - saint_johns_chop_house_serves_british
      - thompsons_lane_fen_phone_number_is_01223
rules:
  # whatever the topic
  - rule: IF customer thank THEN say thank_3
    support: 327
    probability: 0.6827
    source: compiled
    evidence: [camrest-train-3#3, camrest-train-4#3, camrest-train-5#3]
  - rule: IF customer looking_restaurant_part_of_town THEN say what_type_of_food_are_you_looking
    support: 128
    probability: 0.6667
    alternatives: {no_restaurants_would: 0.1354}
    source: compiled
    evidence: [camrest-train-4#0, camrest-train-6#0, camrest-train-8#0]
  - rule: IF customer restaurant_that_serves_food THEN say no_restaurants_would
    support: 87
    probability: 0.635
    alternatives: {what_type_of_food_are_you_looking: 0.1314}
    source: compiled
    evidence: [camrest-train-2#0, camrest-train-5#0, camrest-train-10#0]
  - rule: IF customer how_about_modern_european_food THEN say what_type_of_food_are_you_looking
    support: 27
    probability: 0.3506
    alternatives: {price_range: 0.2468}
    source: compiled
    evidence: [camrest-train-0#1, camrest-train-7#1, camrest-train-19#1]
  - rule: IF customer how_about_modern_european_food, after no_restaurants_would THEN say price_range
    support: 43
    probability: 0.4027
    alternatives: {what_type_of_food_are_you_looking: 0.1592}
    source: compiled
    evidence: [camrest-train-48#1, camrest-train-63#1, camrest-train-117#1]
  - rule: IF customer how_about_modern_european_food, after price_range THEN say price_range
    support: 26
    probability: 0.403
    alternatives: {thompsons_lane_fen_phone_number_is_01223: 0.2216}
    source: compiled
    evidence: [camrest-train-294#2, camrest-train-359#3, camrest-val-500#1]
  - rule: IF customer thank_all THEN say thank_3
    support: 43
    probability: 0.6615
    source: compiled
    evidence: [camrest-train-1#4, camrest-train-22#6, camrest-train-46#4]
  - rule: IF customer anything_else THEN say what_type_of_food_are_you_looking
    support: 10
    probability: 0.2857
    alternatives: {no_restaurants_would: 0.1429, lucky_star_is_also_a_cheap_restaurant: 0.1143}
    source: compiled
    evidence: [camrest-train-26#1, camrest-train-65#1, camrest-train-69#2]
  - rule: IF customer anything_else, after thompsons_lane_fen_phone_number_is_01223 THEN say thank_3
    support: 97
    probability: 0.4
    alternatives: {thompsons_lane_fen_phone_number_is_01223: 0.148, what_type_of_food_are_you_looking: 0.1297, no_restaurants_would: 0.1009}
    source: compiled
    evidence: [camrest-train-128#3, camrest-train-300#4, camrest-val-509#3]
  - rule: IF customer what_is_the_address_and_phone_number THEN say thompsons_lane_fen_phone_number_is_01223
    support: 13
    probability: 0.3939
    alternatives: {city_24_green_phone_number_is_01223: 0.1212}
    source: compiled
    evidence: [camrest-train-5#2, camrest-train-26#2, camrest-train-54#2]
  - rule: IF customer what_is_the_address_and_phone_number, after what_type_of_food_are_you_looking THEN say golden_wok_191_histon_road_chesterton
    support: 23
    probability: 0.1817
    alternatives: {curry_451_newmarket_road_fen_ditton: 0.1653, phone_number_is_01223_566388: 0.1643, thompsons_lane_fen_phone_number_is_01223: 0.1548}
    source: compiled
    evidence: [camrest-train-5#2, camrest-train-75#3, camrest-train-106#1]
  - rule: IF customer what_is_the_address_and_phone_number, after da_vinci_pizzeria_cheap_price_range THEN say da_vinci_pizzeria_20_milton_road
    support: 13
    probability: 0.9407
    source: compiled
    evidence: [camrest-train-26#2, camrest-train-211#3]
  - rule: IF customer what_is_the_address_and_phone_number, after bangkok_city_serves_thai_food_in_the_centre THEN say city_24_green_phone_number_is_01223
    support: 13
    probability: 0.9583
    source: compiled
    evidence: [camrest-train-239#1, camrest-train-280#1, camrest-val-493#2]
  - rule: IF customer what_is_the_address_and_phone_number, after thanh_binh_is_a_vietnamese_west_of_town THEN say address_is_17_magdalene_street_city_centre
    support: 10
    probability: 0.8734
    source: compiled
    evidence: [camrest-train-247#2, camrest-val-490#1]
  - rule: IF customer what_is_the_phone_number THEN say thompsons_lane_fen_phone_number_is_01223
    support: 7
    probability: 0.2059
    alternatives: {phone_number_is_01223_302010: 0.1765}
    source: compiled
    evidence: [camrest-train-6#2, camrest-train-50#3, camrest-train-119#1]
  - rule: IF customer what_is_the_phone_number, after da_vinci_pizzeria_20_milton_road THEN say da_vinci_pizzeria_cheap_price_range
    support: 2
    probability: 0.6003
    alternatives: {anything_else_i_can_help: 0.1686}
    source: compiled
    evidence: [camrest-train-6#2, camrest-train-139#2]
  - rule: IF customer what_is_the_phone_number, after what_type_of_food_are_you_looking THEN say phone_number_is_01223_302010
    support: 12
    probability: 0.2541
    alternatives: {golden_wok_191_histon_road_chesterton: 0.172, anything_else_i_can_help: 0.1288, phone_number_is_01223_566388: 0.1075}
    source: compiled
    evidence: [camrest-train-50#3, camrest-train-241#1, camrest-train-329#1]
  - rule: IF customer restaurant_town THEN say no_restaurants_would
    support: 22
    probability: 0.5366
    alternatives: {what_type_of_food_are_you_looking: 0.4146}
    source: compiled
    evidence: [camrest-train-1#0, camrest-train-22#0, camrest-train-23#0]
  - rule: IF customer restaurant_town, after what_type_of_food_are_you_looking THEN say what_type_of_food_are_you_looking
    support: 91
    probability: 0.4803
    alternatives: {no_restaurants_would: 0.2109}
    source: compiled
    evidence: [camrest-train-94#1, camrest-test-542#1]
  - rule: IF customer can_i_get_the_address_and_phone_number_please THEN say thompsons_lane_fen_phone_number_is_01223
    support: 11
    probability: 0.6111
    alternatives: {g4_cambridge_leisure_park_clifton_way: 0.1667, nandos_address_phone_number_is_01223_327908: 0.1111, no_restaurants_would: 0.1111}
    source: compiled
    evidence: [camrest-train-20#2, camrest-train-41#0, camrest-train-47#3]
  - rule: IF customer can_i_get_the_address_and_phone_number_please, after yu_garden_is_a_chinese_restaurant_in_the_east THEN say 529_newmarket_road_fen_01223_248882
    support: 7
    probability: 0.8249
    source: compiled
    evidence: [camrest-val-439#3]
  - rule: IF customer can_i_get_the_address_and_phone_number_please, after bangkok_city_serves_thai_food_in_the_centre THEN say city_24_green_phone_number_is_01223
    support: 13
    probability: 0.8349
    alternatives: {thompsons_lane_fen_phone_number_is_01223: 0.1008}
    source: compiled
    evidence: [camrest-test-598#3]
  - rule: IF customer what_is_the_address THEN say cambridge_leisure_park_clifton_way_cherry
    support: 5
    probability: 0.1562
    source: compiled
    evidence: [camrest-train-4#2, camrest-train-13#2, camrest-train-19#4]
  - rule: IF customer what_is_the_address, after what_type_of_food_are_you_looking THEN say grafton_hotel_619_newmarket_road_fen
    support: 12
    probability: 0.2475
    alternatives: {phone_number_is_01223_566388: 0.1726, golden_wok_191_histon_road_chesterton: 0.1393}
    source: compiled
    evidence: [camrest-train-4#2, camrest-train-142#2, camrest-train-150#1]
  - rule: IF customer what_is_the_address, after thanh_binh_is_a_vietnamese_west_of_town THEN say address_is_17_magdalene_street_city_centre
    support: 10
    probability: 0.9267
    source: compiled
    evidence: [camrest-train-13#2, camrest-test-616#2]
  - rule: IF customer what_is_the_address, after da_vinci_pizzeria_cheap_price_range THEN say da_vinci_pizzeria_20_milton_road
    support: 14
    probability: 0.9509
    source: compiled
    evidence: [camrest-train-139#3, camrest-test-614#2]
  - rule: IF customer what_is_the_address, after la_spanish_restaurant_centre_price THEN say thompsons_lane_fen_phone_number_is_01223
    support: 9
    probability: 0.6584
    source: compiled
    evidence: [camrest-train-369#1]
  - rule: IF customer chinese THEN say what_type_of_food_are_you_looking
    support: 12
    probability: 0.4
    alternatives: {yu_garden_is_a_chinese_restaurant_in_the_east: 0.2333, price_range: 0.2, no_restaurants_would: 0.1667}
    source: compiled
    evidence: [camrest-train-1#1, camrest-train-16#1, camrest-train-28#1]
  - rule: IF customer chinese, after what_type_of_food_are_you_looking THEN say yu_garden_is_a_chinese_restaurant_in_the_east
    support: 10
    probability: 0.3137
    alternatives: {what_type_of_food_are_you_looking: 0.2981, price_range: 0.1023}
    source: compiled
    evidence: [camrest-train-16#1, camrest-train-387#1, camrest-val-428#1]
  - rule: IF customer any_other THEN say what_type_of_food_are_you_looking
    support: 7
    probability: 0.28
    alternatives: {no_restaurants_would: 0.24}
    source: compiled
    evidence: [camrest-train-11#3, camrest-train-14#1, camrest-train-48#2]
  - rule: IF customer any_other, after bangkok_city_serves_thai_food_in_the_centre THEN say city_24_green_phone_number_is_01223
    support: 13
    probability: 0.8941
    source: compiled
    evidence: [camrest-train-48#2]
  - rule: IF customer any_other, after phone_number_is_01223_302010 THEN say thank_3
    support: 17
    probability: 0.5038
    source: compiled
    evidence: [camrest-train-90#3]
  - rule: IF customer any_other, after price_range THEN say restaurant_two_serves_french_food_and_is_located
    support: 3
    probability: 0.3299
    alternatives: {pizza_hut_fen_ditton_their_phone_number: 0.1492, serves_food_is_located_part_of_town: 0.1287}
    source: compiled
    evidence: [camrest-train-137#3, camrest-train-291#2, camrest-train-341#1]
  - rule: IF customer not_care THEN say price_range
    support: 9
    probability: 0.4286
    alternatives: {no_restaurants_would: 0.2857, what_type_of_food_are_you_looking: 0.1905}
    source: compiled
    evidence: [camrest-train-3#1, camrest-train-21#2, camrest-train-46#1]
  - rule: IF customer looking_for_a_restaurant THEN say no_restaurants_would
    support: 10
    probability: 0.4348
    alternatives: {ali_baba_is_a_lebanese_restaurant_centre_town: 0.1739, located_in_the_centre_part_of_town: 0.1304, thompsons_lane_fen_phone_number_is_01223: 0.1304}
    source: compiled
    evidence: [camrest-train-20#0, camrest-train-56#0, camrest-train-79#2]
  - rule: IF customer doesn_t_matter THEN say what_type_of_food_are_you_looking
    support: 6
    probability: 0.6
    alternatives: {no_restaurants_would: 0.2, restaurant: 0.2}
    source: compiled
    evidence: [camrest-train-94#2, camrest-train-115#1, camrest-train-214#2]
  - rule: IF customer can_you_please_give_me_the_address THEN say thompsons_lane_fen_phone_number_is_01223
    support: 6
    probability: 0.5455
    alternatives: {phone_number_road: 0.2727, anything_else_i_can_help: 0.1818}
    source: compiled
    evidence: [camrest-train-11#2, camrest-train-22#3, camrest-train-22#5]
  - rule: IF customer can_you_please_give_me_the_address, after meghna_restaurant_in_the_west_part_of_town THEN say phone_number_road
    support: 14
    probability: 0.7999
    alternatives: {meghna_restaurant_in_the_west_part_of_town: 0.1359}
    source: compiled
    evidence: [camrest-train-11#2, camrest-train-22#3, camrest-train-116#4]
  - rule: IF customer can_you_please_give_me_the_address, after da_vinci_pizzeria_cheap_price_range THEN say da_vinci_pizzeria_20_milton_road
    support: 13
    probability: 0.9227
    source: compiled
    evidence: [camrest-train-296#2]
  - rule: IF customer can_you_please_give_me_the_address, after bangkok_city_serves_thai_food_in_the_centre THEN say city_24_green_phone_number_is_01223
    support: 13
    probability: 0.8923
    source: compiled
    evidence: [camrest-val-497#2]
  - rule: IF customer goodbye THEN say thank_3
    support: 22
    probability: 0.9167
    source: compiled
    evidence: [camrest-train-2#3, camrest-train-90#4, camrest-train-129#2]
  - rule: IF customer moderately_priced_restaurant_in_the_south_part THEN say what_type_of_food_are_you_looking
    support: 11
    probability: 0.4074
    alternatives: {south_part_of_town_and_is_in_the_moderate_price: 0.3704, g4_cambridge_leisure_park_clifton_way: 0.1481}
    source: compiled
    evidence: [camrest-train-69#0, camrest-train-88#0, camrest-train-115#0]
  - rule: IF customer looking_restaurant_in_the_west_part_of_town THEN say what_type_of_food_are_you_looking
    support: 13
    probability: 0.619
    alternatives: {la_margherita_is_an_italian_restaurant_west: 0.1429, meghna_restaurant_in_the_west_part_of_town: 0.1429}
    source: compiled
    evidence: [camrest-train-11#0, camrest-train-30#0, camrest-train-32#0]
  - rule: IF customer how_about_indian_food THEN say what_type_of_food_are_you_looking
    support: 10
    probability: 0.7143
    alternatives: {serve_italian_food: 0.1429, thompsons_lane_fen_phone_number_is_01223: 0.1429}
    source: compiled
    evidence: [camrest-train-41#1, camrest-train-118#1, camrest-train-141#1]
  - rule: IF customer how_about_asian_oriental_food THEN say saigon_city_serves_asian_oriental_food
    support: 15
    probability: 0.75
    alternatives: {thompsons_lane_fen_phone_number_is_01223: 0.15, what_type_of_food_are_you_looking: 0.1}
    source: compiled
    evidence: [camrest-train-5#1, camrest-train-55#1, camrest-train-128#1]
  - rule: IF customer please THEN say chesterton_do_you_need_any_other_information
    support: 2
    probability: 0.3333
    alternatives: {thompsons_lane_fen_phone_number_is_01223: 0.3333, what_type_of_food_are_you_looking: 0.3333}
    source: compiled
    evidence: [camrest-train-75#1, camrest-train-99#2, camrest-train-116#3]
  - rule: IF customer please, after la_spanish_restaurant_centre_price THEN say thompsons_lane_fen_phone_number_is_01223
    support: 8
    probability: 0.6837
    source: compiled
    evidence: [camrest-train-220#1]
  - rule: IF customer please, after da_vinci_pizzeria_cheap_price_range THEN say da_vinci_pizzeria_20_milton_road
    support: 13
    probability: 0.898
    source: compiled
    evidence: [camrest-test-642#1]
  - rule: IF customer will_be_all_thank THEN say thank_3
    support: 13
    probability: 0.7647
    alternatives: {re_welcome_enjoy: 0.1176, thank_you_and_good_bye_2: 0.1176}
    source: compiled
    evidence: [camrest-train-6#3, camrest-train-127#2, camrest-train-130#2]
  - rule: IF customer could_you_tell_phone_number THEN say thompsons_lane_fen_phone_number_is_01223
    support: 12
    probability: 0.7059
    alternatives: {golden_wok_191_histon_road_chesterton: 0.1765, phone_number_is_01223_566388: 0.1176}
    source: compiled
    evidence: [camrest-train-33#0, camrest-train-46#3, camrest-train-55#2]
  - rule: IF customer could_you_tell_phone_number, after thanh_binh_is_a_vietnamese_west_of_town THEN say address_is_17_magdalene_street_city_centre
    support: 10
    probability: 0.7921
    alternatives: {thompsons_lane_fen_phone_number_is_01223: 0.171}
    source: compiled
    evidence: [camrest-train-238#3]
  - rule: IF customer what_phone_number_and_price_range THEN say city_24_green_phone_number_is_01223
    support: 4
    probability: 0.3636
    alternatives: {thompsons_lane_fen_phone_number_is_01223: 0.2727, anything_else_i_can_help: 0.1818, phone_number_is_01223_302010: 0.1818}
    source: compiled
    evidence: [camrest-train-51#2, camrest-train-78#3, camrest-train-80#2]
  - rule: IF customer what_phone_number_and_price_range, after little_seoul_restaurant_korean THEN say thompsons_lane_fen_phone_number_is_01223
    support: 12
    probability: 0.7136
    alternatives: {anything_else_i_can_help: 0.1687}
    source: compiled
    evidence: [camrest-train-391#2]
  - rule: IF customer what_is_the_address_phone_number_and_postcode THEN say address_is_14_16_bridge_street_phone
    support: 4
    probability: 0.5
    alternatives: {529_newmarket_road_fen_01223_248882: 0.25, thompsons_lane_fen_phone_number_is_01223: 0.25}
    source: compiled
    evidence: [camrest-train-14#2, camrest-train-15#1, camrest-train-15#2]
  - rule: IF customer what_is_the_address_phone_number_and_postcode, after yu_garden_is_a_chinese_restaurant_in_the_east THEN say 529_newmarket_road_fen_01223_248882
    support: 7
    probability: 0.979
    source: compiled
    evidence: [camrest-train-233#2, camrest-train-252#2]
  - rule: IF customer what_is_the_address_phone_number_and_postcode, after little_seoul_restaurant_korean THEN say thompsons_lane_fen_phone_number_is_01223
    support: 11
    probability: 0.8223
    source: compiled
    evidence: [camrest-val-478#1]
  - rule: IF customer phone_number_and_postcode_please THEN say postcode
    support: 4
    probability: 1.0
    source: compiled
    evidence: [camrest-train-62#1, camrest-train-100#2, camrest-train-325#3]
  - rule: IF customer phone_number_and_postcode_please, after yu_garden_is_a_chinese_restaurant_in_the_east THEN say 529_newmarket_road_fen_01223_248882
    support: 7
    probability: 0.9596
    source: compiled
    evidence: [camrest-test-597#2]
  - rule: IF customer what_is_the_phone_number_and_area THEN say located_in_the_north_part_of_town
    support: 6
    probability: 0.75
    alternatives: {thompsons_lane_fen_phone_number_is_01223: 0.25}
    source: compiled
    evidence: [camrest-train-1#3, camrest-train-19#5, camrest-train-47#4]
  - rule: IF customer what_is_the_phone_number_and_area, after saigon_city_serves_asian_oriental_food THEN say thompsons_lane_fen_phone_number_is_01223
    support: 15
    probability: 0.4981
    alternatives: {located_in_the_north_part_of_town: 0.4656}
    source: compiled
    evidence: [camrest-train-334#2, camrest-train-355#2, camrest-val-466#2]
  - rule: IF customer can_you_give_me_the_address THEN say cambridge_leisure_park_clifton_way_cherry
    support: 2
    probability: 0.25
    alternatives: {curry_451_newmarket_road_fen_ditton: 0.25, phone_number_is_01223_368786_may_i_help: 0.25, what_type_of_food_are_you_looking: 0.25}
    source: compiled
    evidence: [camrest-train-6#1, camrest-train-9#1, camrest-train-12#2]
  - rule: IF customer can_you_give_me_the_address, after what_type_of_food_are_you_looking THEN say curry_451_newmarket_road_fen_ditton
    support: 12
    probability: 0.2737
    alternatives: {phone_number_is_01223_368786_may_i_help: 0.1578, golden_wok_191_histon_road_chesterton: 0.1265}
    source: compiled
    evidence: [camrest-train-6#1, camrest-train-9#1, camrest-train-12#2]
  - rule: IF customer thank_you_very_much THEN say thank_3
    support: 14
    probability: 0.875
    alternatives: {welcome_good_bye: 0.125}
    source: compiled
    evidence: [camrest-train-9#2, camrest-train-18#2, camrest-train-48#3]
  - rule: IF customer how_about_italian THEN say la_margherita_is_an_italian_restaurant_west
    support: 4
    probability: 0.3333
    alternatives: {da_vinci_pizzeria_cheap_price_range: 0.25, frankie_and_bennys_italian_south_part_of_town: 0.25, no_restaurants_would: 0.1667}
    source: compiled
    evidence: [camrest-train-27#1, camrest-train-45#2, camrest-train-54#1]
  - rule: IF customer what_type_of_food_do_they_serve THEN say serve_italian_food
    support: 5
    probability: 1.0
    source: compiled
    evidence: [camrest-train-4#1, camrest-train-62#2, camrest-train-66#3]
  - rule: IF customer may_i_have_the_address_and_phone_number_please THEN say thompsons_lane_fen_phone_number_is_01223
    support: 5
    probability: 0.5556
    alternatives: {da_vinci_pizzeria_20_milton_road: 0.2222, g4_cambridge_leisure_park_clifton_way: 0.2222}
    source: compiled
    evidence: [camrest-train-36#1, camrest-train-85#2, camrest-train-192#3]
  - rule: IF customer may_i_have_the_address_and_phone_number_please, after da_vinci_pizzeria_cheap_price_range THEN say da_vinci_pizzeria_20_milton_road
    support: 13
    probability: 0.9747
    source: compiled
    evidence: [camrest-train-36#1, camrest-test-675#2]
  - rule: IF customer may_i_have_the_address_and_phone_number_please, after bangkok_city_serves_thai_food_in_the_centre THEN say city_24_green_phone_number_is_01223
    support: 13
    probability: 0.9163
    source: compiled
    evidence: [camrest-val-498#2]
  - rule: IF customer thank_good THEN say thank_3
    support: 15
    probability: 0.8333
    alternatives: {no_restaurants_would: 0.1667}
    source: compiled
    evidence: [camrest-train-21#5, camrest-train-57#0, camrest-train-78#4]
  - rule: IF customer looking_for_a_restaurant_the_serves_spanish_food THEN say la_spanish_restaurant_centre_price
    support: 9
    probability: 0.6
    alternatives: {no_restaurants_would: 0.2, what_type_of_food_are_you_looking: 0.2}
    source: compiled
    evidence: [camrest-train-17#0, camrest-train-54#0, camrest-train-81#0]
  - rule: IF customer how_about_a_restaurant_that_serves_european_food THEN say restaurant
    support: 4
    probability: 0.5
    alternatives: {no_restaurants_would: 0.25, what_type_of_food_are_you_looking: 0.25}
    source: compiled
    evidence: [camrest-train-13#0, camrest-train-49#1, camrest-train-85#1]
  - rule: IF customer need_the_address_and_phone_number THEN say thompsons_lane_fen_phone_number_is_01223
    support: 3
    probability: 0.4286
    alternatives: {no_restaurants_would: 0.2857, what_type_of_food_are_you_looking: 0.2857}
    source: compiled
    evidence: [camrest-train-19#0, camrest-train-32#2, camrest-train-73#3]
  - rule: IF customer can_i_have_the_address THEN say phone_number_is_01223_566388
    support: 3
    probability: 0.2308
    alternatives: {anything_else_i_can_help: 0.1538, cambridge_leisure_park_clifton_way_cherry: 0.1538, g4_cambridge_leisure_park_clifton_way: 0.1538}
    source: compiled
    evidence: [camrest-train-87#3, camrest-train-123#2, camrest-train-177#1]
  - rule: IF customer can_i_have_the_address, after no_restaurants_would THEN say nandos_address_phone_number_is_01223_327908
    support: 5
    probability: 0.2672
    alternatives: {cow_pizza_kitchen_and_bar_centre_number: 0.1369, phone_number_road: 0.1187}
    source: compiled
    evidence: [camrest-train-177#1, camrest-train-288#2, camrest-train-352#1]
  - rule: IF customer would_like_the_address_and_phone_number THEN say thompsons_lane_fen_phone_number_is_01223
    support: 7
    probability: 0.3333
    alternatives: {g4_cambridge_leisure_park_clifton_way: 0.2381, no_restaurants_would: 0.2381}
    source: compiled
    evidence: [camrest-train-8#2, camrest-train-23#2, camrest-train-81#2]
  - rule: IF customer would_like_the_address_and_phone_number, after what_type_of_food_are_you_looking THEN say no_restaurants_would
    support: 29
    probability: 0.2488
    alternatives: {golden_wok_191_histon_road_chesterton: 0.235, g4_cambridge_leisure_park_clifton_way: 0.1101}
    source: compiled
    evidence: [camrest-train-88#1, camrest-train-175#1, camrest-train-262#1]
  - rule: IF customer would_like_the_address_and_phone_number, after da_vinci_pizzeria_cheap_price_range THEN say da_vinci_pizzeria_20_milton_road
    support: 13
    probability: 0.8991
    source: compiled
    evidence: [camrest-train-198#2]
  - rule: IF customer what_is_their_address_and_phone_number THEN say thompsons_lane_fen_phone_number_is_01223
    support: 5
    probability: 0.7143
    alternatives: {nandos_address_phone_number_is_01223_327908: 0.2857}
    source: compiled
    evidence: [camrest-train-56#1, camrest-train-118#2, camrest-train-149#2]
  - rule: IF customer what_is_their_address_and_phone_number, after cheap_price_range THEN say nandos_address_phone_number_is_01223_327908
    support: 4
    probability: 0.8254
    source: compiled
    evidence: [camrest-train-299#4, camrest-test-606#2]
  - rule: IF customer what_is_their_address_and_phone_number, after thanh_binh_is_a_vietnamese_west_of_town THEN say address_is_17_magdalene_street_city_centre
    support: 10
    probability: 0.8804
    source: compiled
    evidence: [camrest-train-386#1]
  - rule: IF customer what_is_their_address_and_phone_number, after da_vinci_pizzeria_cheap_price_range THEN say da_vinci_pizzeria_20_milton_road
    support: 13
    probability: 0.942
    source: compiled
    evidence: [camrest-val-425#3]
  - rule: IF customer what_is_their_phone_number THEN say phone_number_is_01223_302010
    support: 3
    probability: 0.4286
    alternatives: {address_is_14_16_bridge_street_phone: 0.2857, golden_wok_191_histon_road_chesterton: 0.2857}
    source: compiled
    evidence: [camrest-train-42#1, camrest-train-65#3, camrest-train-112#1]
  - rule: IF customer what_is_the_postcode THEN say postcode
    support: 7
    probability: 0.5385
    alternatives: {postcode_2: 0.4615}
    source: compiled
    evidence: [camrest-train-57#1, camrest-train-69#3, camrest-train-156#3]
  - rule: IF customer what_is_the_price_range THEN say cheap_price_range
    support: 5
    probability: 0.625
    alternatives: {price_range: 0.375}
    source: compiled
    evidence: [camrest-train-19#3, camrest-train-21#4, camrest-train-34#1]
  - rule: IF customer would_like_a_cheap_restaurant_that_serves_food THEN say no_restaurants_would
    support: 9
    probability: 0.6429
    alternatives: {what_type_of_food_are_you_looking: 0.3571}
    source: compiled
    evidence: [camrest-train-84#0, camrest-train-87#2, camrest-train-93#0]
  - rule: IF customer want_don_t_care_about_the_price_range THEN say restaurant
    support: 3
    probability: 0.6
    alternatives: {no_restaurants_would: 0.4}
    source: compiled
    evidence: [camrest-train-71#0, camrest-train-79#1, camrest-train-107#2]
  - rule: IF customer want_don_t_care_about_the_price_range, after thank_3 THEN say thank_3
    support: 39
    probability: 0.4647
    alternatives: {thank_you_for_using_the_cambridge_system_good: 0.4204}
    source: compiled
    evidence: [camrest-train-267#4]
  - rule: IF customer any_will THEN say no_restaurants_would
    support: 5
    probability: 0.4545
    alternatives: {da_vinci_pizzeria_cheap_price_range: 0.1818, price_range: 0.1818, restaurant: 0.1818}
    source: compiled
    evidence: [camrest-train-158#1, camrest-train-209#1, camrest-train-289#2]
  - rule: IF customer any_will, after restaurant_bar_2g_cambridge_leisure_park THEN say thank_3
    support: 9
    probability: 0.5338
    alternatives: {no_restaurants_would: 0.1163}
    source: compiled
    evidence: [camrest-train-385#3]
  - rule: IF customer please_give_me_their_address THEN say thompsons_lane_fen_phone_number_is_01223
    support: 3
    probability: 0.3333
    alternatives: {address_is_17_magdalene_street_city_centre: 0.2222, golden_wok_191_histon_road_chesterton: 0.2222, phone_number_is_01223_302010: 0.2222}
    source: compiled
    evidence: [camrest-train-127#0, camrest-train-164#0, camrest-train-178#2]
  - rule: IF customer please_give_me_their_address, after thanh_binh_is_a_vietnamese_west_of_town THEN say address_is_17_magdalene_street_city_centre
    support: 11
    probability: 0.9448
    source: compiled
    evidence: [camrest-test-631#4]
  - rule: IF customer west_part_of_town THEN say meghna_restaurant_in_the_west_part_of_town
    support: 8
    probability: 0.381
    alternatives: {what_type_of_food_are_you_looking: 0.2381}
    source: compiled
    evidence: [camrest-train-11#1, camrest-train-22#1, camrest-train-51#0]
  - rule: IF customer would_like_a_restaurant_in_the_centre_of_town THEN say no_restaurants_would
    support: 5
    probability: 0.5
    alternatives: {three_restaurants_serving_turkish_food: 0.3, bangkok_city_serves_thai_food_in_the_centre: 0.2}
    source: compiled
    evidence: [camrest-train-25#0, camrest-train-80#0, camrest-train-107#0]
  - rule: IF customer want_to_find_a_cheap_restaurant_part_of_town THEN say what_type_of_food_are_you_looking
    support: 5
    probability: 0.4167
    alternatives: {thompsons_lane_fen_phone_number_is_01223: 0.25, da_vinci_pizzeria_20_milton_road: 0.1667, da_vinci_pizzeria_cheap_price_range: 0.1667}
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
    probability: 0.5
    alternatives: {thompsons_lane_fen_phone_number_is_01223: 0.5}
    source: compiled
    evidence: [camrest-train-0#2, camrest-train-16#2, camrest-train-93#1]
  - rule: IF customer what_is_their_address, after yu_garden_is_a_chinese_restaurant_in_the_east THEN say 529_newmarket_road_fen_01223_248882
    support: 7
    probability: 0.952
    source: compiled
    evidence: [camrest-train-16#2]
  - rule: IF customer what_is_their_address, after da_vinci_pizzeria_cheap_price_range THEN say da_vinci_pizzeria_20_milton_road
    support: 13
    probability: 0.9443
    source: compiled
    evidence: [camrest-train-93#1]
  - rule: IF customer what_is_their_address, after little_seoul_restaurant_korean THEN say thompsons_lane_fen_phone_number_is_01223
    support: 11
    probability: 0.7296
    alternatives: {anything_else_i_can_help: 0.1284}
    source: compiled
    evidence: [camrest-train-250#2]
  - rule: IF customer not_have_a_preference THEN say what_type_of_food_are_you_looking
    support: 3
    probability: 1.0
    source: compiled
    evidence: [camrest-train-87#1, camrest-train-235#2, camrest-train-256#1]
  - rule: IF customer any_restaurants_that_serve_british_food THEN say what_type_of_food_are_you_looking
    support: 8
    probability: 0.4706
    alternatives: {no_restaurants_would: 0.1765, gourmet_burger_kitchen_expensive_price_range: 0.1176, no_jamaican_restaurants_would_you_care: 0.1176}
    source: compiled
    evidence: [camrest-train-13#1, camrest-train-21#1, camrest-train-28#4]
  - rule: IF customer how_about_mediterranean THEN say mediterranean_restaurants_in_the_centre_of_town
    support: 7
    probability: 0.7778
    alternatives: {what_type_of_food_are_you_looking: 0.2222}
    source: compiled
    evidence: [camrest-train-37#0, camrest-train-70#1, camrest-train-97#2]
  - rule: IF customer find_an_expensive_restaurant_part_of_town THEN say what_type_of_food_are_you_looking
    support: 19
    probability: 0.8261
    alternatives: {no_restaurants_would: 0.1739}
    source: compiled
    evidence: [camrest-train-0#0, camrest-train-16#0, camrest-train-73#0]
  - rule: IF customer how_about_thai_food THEN say bangkok_city_serves_thai_food_in_the_centre
    support: 4
    probability: 0.6667
    alternatives: {gourmet_burger_kitchen_expensive_price_range: 0.3333}
    source: compiled
    evidence: [camrest-train-51#1, camrest-train-186#3, camrest-train-196#1]
  - rule: IF customer about_turkish_food THEN say anatolia_and_efes_restaurant_are_moderately
    support: 2
    probability: 0.25
    alternatives: {no_restaurants_would: 0.25, three_restaurants_serving_turkish_food: 0.25, what_type_of_food_are_you_looking: 0.25}
    source: compiled
    evidence: [camrest-train-143#0, camrest-train-186#2, camrest-train-207#1]
  - rule: IF customer about_turkish_food, after what_type_of_food_are_you_looking THEN say what_type_of_food_are_you_looking
    support: 76
    probability: 0.3432
    alternatives: {anatolia_and_efes_restaurant_are_moderately: 0.1805, three_restaurants_serving_turkish_food: 0.1121}
    source: compiled
    evidence: [camrest-train-186#2, camrest-train-221#1, camrest-test-673#2]
  - rule: IF customer about_turkish_food, after no_restaurants_would THEN say three_restaurants_serving_turkish_food
    support: 3
    probability: 0.328
    alternatives: {anatolia_and_efes_restaurant_are_moderately: 0.2141, what_type_of_food_are_you_looking: 0.1123, anatolia_is_located_at_30_bridge_street_city: 0.1091}
    source: compiled
    evidence: [camrest-train-207#1, camrest-train-292#1, camrest-val-415#2]
  - rule: IF customer how_about_portuguese_food THEN say no_restaurants_would
    support: 4
    probability: 0.4
    alternatives: {price_range: 0.3, two_restaurants_serving_portuguese_food_nandos: 0.3}
    source: compiled
    evidence: [camrest-train-286#0, camrest-train-364#1, camrest-train-376#1]
  - rule: IF customer how_about_portuguese_food, after no_restaurants_would THEN say two_restaurants_serving_portuguese_food_nandos
    support: 4
    probability: 0.3445
    alternatives: {price_range: 0.3256, no_restaurants_would: 0.1621}
    source: compiled
    evidence: [camrest-train-364#1, camrest-train-376#1, camrest-val-406#1]
  - rule: IF customer phone_number_and_address_please THEN say g4_cambridge_leisure_park_clifton_way
    support: 3
    probability: 0.6
    alternatives: {cambridge_leisure_park_clifton_way_cherry: 0.4}
    source: compiled
    evidence: [camrest-train-25#1, camrest-train-101#1, camrest-train-145#1]
  - rule: IF customer phone_number_and_address_please, after bangkok_city_serves_thai_food_in_the_centre THEN say city_24_green_phone_number_is_01223
    support: 13
    probability: 0.9491
    source: compiled
    evidence: [camrest-train-25#1]
  - rule: IF customer what_is_the_address_one THEN say thompsons_lane_fen_phone_number_is_01223
    support: 4
    probability: 0.5
    alternatives: {curry_451_newmarket_road_fen_ditton: 0.25, g4_cambridge_leisure_park_clifton_way: 0.25}
    source: compiled
    evidence: [camrest-train-240#3, camrest-train-261#1, camrest-train-293#1]
  - rule: IF customer what_is_their_phone_number_and_post_code THEN say thompsons_lane_fen_phone_number_is_01223
    support: 3
    probability: 0.4286
    alternatives: {529_newmarket_road_fen_01223_248882: 0.2857, grafton_hotel_619_newmarket_road_fen: 0.2857}
    source: compiled
    evidence: [camrest-train-33#2, camrest-train-35#1, camrest-train-86#2]
  - rule: IF customer what_is_their_phone_number_and_post_code, after what_type_of_food_are_you_looking THEN say grafton_hotel_619_newmarket_road_fen
    support: 12
    probability: 0.4815
    alternatives: {529_newmarket_road_fen_01223_248882: 0.1487, address_is_cambridge_leisure_park_clifton_way_2: 0.1069}
    source: compiled
    evidence: [camrest-train-35#1, camrest-train-86#2, camrest-train-161#2]
  - rule: IF customer what_is_their_phone_number_and_post_code, after yu_garden_is_a_chinese_restaurant_in_the_east THEN say 529_newmarket_road_fen_01223_248882
    support: 8
    probability: 0.7351
    alternatives: {yu_garden_s_address_is_529_newmarket_road: 0.2535}
    source: compiled
    evidence: [camrest-test-551#3]
  - rule: IF customer good_bye THEN say thank_3
    support: 8
    probability: 0.8
    alternatives: {re_welcome_enjoy: 0.2}
    source: compiled
    evidence: [camrest-train-65#5, camrest-train-71#3, camrest-train-71#4]
  - rule: IF customer dont_care THEN say meghna_restaurant_in_the_west_part_of_town
    support: 2
    probability: 0.5
    alternatives: {what_type_of_food_are_you_looking: 0.5}
    source: compiled
    evidence: [camrest-train-30#1, camrest-train-32#1, camrest-train-162#1]
  - rule: IF customer how_about_korean_food THEN say little_seoul_restaurant_korean
    support: 7
    probability: 1.0
    source: compiled
    evidence: [camrest-train-46#2, camrest-train-99#1, camrest-train-250#1]
  - rule: IF customer how_about_british THEN say what_type_of_food_are_you_looking
    support: 3
    probability: 0.6
    alternatives: {price_range: 0.4}
    source: compiled
    evidence: [camrest-train-2#1, camrest-train-12#1, camrest-train-125#1]
  - rule: IF customer how_about_british, after no_restaurants_would THEN say price_range
    support: 30
    probability: 0.2875
    alternatives: {what_type_of_food_are_you_looking: 0.2151, fitzbillies_restaurant_serves_british_food: 0.1831}
    source: compiled
    evidence: [camrest-train-2#1, camrest-train-125#1, camrest-train-277#1]
  - rule: IF customer what_is_the_phone_number_and_postcode THEN say thompsons_lane_fen_phone_number_is_01223
    support: 6
    probability: 0.75
    alternatives: {postcode: 0.25}
    source: compiled
    evidence: [camrest-train-17#1, camrest-train-72#0, camrest-train-133#1]
  - rule: IF customer no_preference THEN say price_range
    support: 2
    probability: 0.1122
    source: compiled
    evidence: [camrest-train-81#1, camrest-train-122#1, camrest-train-207#2]
  - rule: IF customer bye THEN say thank_3
    support: 3
    probability: 0.6
    alternatives: {thank_you_for_using_the_cambridge_system_good: 0.4}
    source: compiled
    evidence: [camrest-train-157#5, camrest-train-178#4, camrest-train-330#4]
  - rule: IF customer bye, after thank_3 THEN say thank_you_for_using_the_cambridge_system_good
    support: 3
    probability: 0.3569
    alternatives: {thank_3: 0.2775, good_evening: 0.1617}
    source: compiled
    evidence: [camrest-train-157#5, camrest-train-178#4, camrest-train-330#4]
  - rule: IF customer can_i_have_a_thai_instead THEN say bangkok_city_serves_thai_food_in_the_centre
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-66#1, camrest-train-212#1, camrest-train-343#2]
  - rule: IF customer address_and_phone_number_please THEN say thompsons_lane_fen_phone_number_is_01223
    support: 4
    probability: 1.0
    source: compiled
    evidence: [camrest-train-10#2, camrest-train-21#3, camrest-train-27#2]
  - rule: IF customer address_and_phone_number_please, after bangkok_city_serves_thai_food_in_the_centre THEN say city_24_green_phone_number_is_01223
    support: 13
    probability: 0.915
    source: compiled
    evidence: [camrest-train-66#2]
  - rule: IF customer address_and_phone_number_please, after anatolia_and_efes_restaurant_are_moderately THEN say anatolia_is_located_at_30_bridge_street_city
    support: 4
    probability: 0.8653
    source: compiled
    evidence: [camrest-train-156#2]
  - rule: IF customer address_and_phone_number_please, after da_vinci_pizzeria_cheap_price_range THEN say da_vinci_pizzeria_20_milton_road
    support: 13
    probability: 0.9256
    source: compiled
    evidence: [camrest-train-394#2]
  - rule: IF customer can_i_have_the_address_please THEN say thompsons_lane_fen_phone_number_is_01223
    support: 3
    probability: 1.0
    source: compiled
    evidence: [camrest-train-124#2, camrest-train-226#4, camrest-train-294#3]
  - rule: IF customer can_i_have_the_address_please, after thanh_binh_is_a_vietnamese_west_of_town THEN say address_is_17_magdalene_street_city_centre
    support: 10
    probability: 0.9209
    source: compiled
    evidence: [camrest-train-124#2]
  - rule: IF customer phone_number THEN say no_restaurants_would
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-97#1, camrest-train-197#2, camrest-train-275#1]
  - rule: IF customer phone_number, after saigon_city_serves_asian_oriental_food THEN say thompsons_lane_fen_phone_number_is_01223
    support: 15
    probability: 0.6988
    alternatives: {no_restaurants_would: 0.156}
    source: compiled
    evidence: [camrest-train-197#2, camrest-val-434#1]
  - rule: IF customer thanks_so_much THEN say thank_3
    support: 4
    probability: 0.6667
    alternatives: {anything_else_i_can_help: 0.3333}
    source: compiled
    evidence: [camrest-train-72#1, camrest-train-120#4, camrest-train-125#3]
  - rule: IF customer no_that_is_it_thank THEN say thank_3
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-40#3, camrest-train-69#4, camrest-train-155#2]
  - rule: IF customer sounds_good_what_is_their_phone_number THEN say thompsons_lane_fen_phone_number_is_01223
    support: 3
    probability: 0.6
    alternatives: {golden_wok_191_histon_road_chesterton: 0.4}
    source: compiled
    evidence: [camrest-train-3#2, camrest-train-135#3, camrest-train-146#2]
  - rule: IF customer address_and_phone_number_please_postcode THEN say no_restaurants_would
    support: 2
    probability: 0.5
    alternatives: {what_type_of_food_are_you_looking: 0.5}
    source: compiled
    evidence: [camrest-train-37#1, camrest-train-128#0, camrest-train-184#1]
  - rule: IF customer address_and_phone_number_please_postcode, after mediterranean_restaurants_in_the_centre_of_town THEN say thompsons_lane_fen_phone_number_is_01223
    support: 10
    probability: 0.7477
    source: compiled
    evidence: [camrest-train-37#1]
  - rule: IF customer could_you_give_me_the_phone_number THEN say golden_wok_191_histon_road_chesterton
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-7#2, camrest-train-79#3, camrest-train-83#1]
  - rule: IF customer course THEN say address_is_quayside_off_bridge_street
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-63#2, camrest-train-130#1, camrest-train-154#1]
  - rule: IF customer course, after bangkok_city_serves_thai_food_in_the_centre THEN say city_24_green_phone_number_is_01223
    support: 13
    probability: 0.9566
    source: compiled
    evidence: [camrest-train-154#1]
  - rule: IF customer course, after saigon_city_serves_asian_oriental_food THEN say thompsons_lane_fen_phone_number_is_01223
    support: 15
    probability: 0.8397
    source: compiled
    evidence: [camrest-train-173#2]
  - rule: IF customer thank_you_for_the_information THEN say thank_3
    support: 5
    probability: 1.0
    source: compiled
    evidence: [camrest-train-190#4, camrest-train-206#2, camrest-train-306#3]
  - rule: IF customer which_part_of_town THEN say located_in_the_north_part_of_town
    support: 5
    probability: 0.7143
    alternatives: {what_type_of_food_are_you_looking: 0.2857}
    source: compiled
    evidence: [camrest-train-34#0, camrest-train-52#1, camrest-train-88#2]
  - rule: IF customer centre_part_of_town THEN say no_restaurants_would
    support: 2
    probability: 0.0547
    source: compiled
    evidence: [camrest-train-44#0, camrest-train-78#0, camrest-train-196#3]
  - rule: IF customer want_moderately_priced_restaurant_part_of_town THEN say what_type_of_food_are_you_looking
    support: 7
    probability: 0.7778
    alternatives: {specific_looking: 0.2222}
    source: compiled
    evidence: [camrest-train-7#0, camrest-train-9#0, camrest-train-29#0]
  - rule: IF customer looking_for_an_expensive_french_restaurant THEN say what_type_of_food_are_you_looking
    support: 3
    probability: 0.6
    alternatives: {restaurant_two_serves_french_food_and_is_located: 0.4}
    source: compiled
    evidence: [camrest-train-22#2, camrest-train-52#0, camrest-train-95#0]
  - rule: IF customer how_about_european_food THEN say what_type_of_food_are_you_looking
    support: 3
    probability: 0.6
    alternatives: {restaurant: 0.4}
    source: compiled
    evidence: [camrest-train-313#1, camrest-train-347#1, camrest-val-443#1]
  - rule: IF customer what_is_the_food_type_of_that_restaurant THEN say serve_italian_food
    support: 5
    probability: 1.0
    source: compiled
    evidence: [camrest-train-241#2, camrest-train-284#4, camrest-train-299#2]
  - rule: IF customer address_for_anatolia THEN say anatolia_is_located_at_30_bridge_street_city
    support: 5
    probability: 1.0
    source: compiled
    evidence: [camrest-train-143#5, camrest-train-207#3, camrest-train-230#1]
  - rule: IF customer may_i_have_the_phone_number THEN say phone_number_is_01223_566388
    support: 3
    probability: 0.3333
    alternatives: {anything_else_i_can_help: 0.2222, price_range: 0.2222, thompsons_lane_fen_phone_number_is_01223: 0.2222}
    source: compiled
    evidence: [camrest-train-12#3, camrest-train-180#3, camrest-train-197#3]
  - rule: IF customer may_i_have_the_phone_number, after price_range THEN say price_range
    support: 9
    probability: 0.3409
    alternatives: {thompsons_lane_fen_phone_number_is_01223: 0.2176, anything_else_i_can_help: 0.2129, nandos_address_phone_number_is_01223_327908: 0.1313}
    source: compiled
    evidence: [camrest-train-12#3, camrest-val-443#3, camrest-test-586#3]
  - rule: IF customer may_phone_number THEN say g4_cambridge_leisure_park_clifton_way
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-90#1, camrest-train-115#2, camrest-train-117#2]
  - rule: IF customer phone_number_please THEN say golden_wok_191_histon_road_chesterton
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-1#2, camrest-train-189#2, camrest-train-234#2]
  - rule: IF customer could_i_have_the_address_and_phone_number THEN say phone_number_is_01223_362456
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-95#3, camrest-train-157#3, camrest-val-410#2]
  - rule: IF customer would_like_to_know_phone_number THEN say thompsons_lane_fen_phone_number_is_01223
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-35#2, camrest-train-104#1, camrest-train-165#1]
  - rule: IF customer also_postcode_please THEN say postcode_2
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-238#4, camrest-train-268#3, camrest-val-446#3]
  - rule: IF customer european_please THEN say restaurant
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-271#0, camrest-val-445#3, camrest-val-457#1]
  - rule: IF customer nope_that_ll_do_it_thank THEN say thank_3
    support: 4
    probability: 0.598
    source: compiled
    evidence: [camrest-train-0#4, camrest-train-122#2, camrest-train-194#4]
  - rule: IF customer thank_you_and_good_bye THEN say thank_3
    support: 6
    probability: 1.0
    source: compiled
    evidence: [camrest-train-199#3, camrest-train-209#4, camrest-train-219#3]
  - rule: IF customer thank_you_and_goodbye THEN say thank_3
    support: 7
    probability: 1.0
    source: compiled
    evidence: [camrest-train-96#3, camrest-train-241#3, camrest-train-316#2]
  - rule: IF customer too THEN say thank_3
    support: 3
    probability: 1.0
    source: compiled
    evidence: [camrest-train-166#5, camrest-train-359#4, camrest-train-359#7]
  - rule: IF customer no_any_price_range_is_fine THEN say price_range
    support: 3
    probability: 1.0
    source: compiled
    evidence: [camrest-train-38#0, camrest-train-77#0, camrest-train-107#4]
  - rule: IF customer want_an_expensive_restaurant_and_serves_food THEN say sorry_there_is_no_restaurant_serving_fusion_food
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-163#0, camrest-val-440#1, camrest-val-466#0]
  - rule: IF customer looking_for_a_moderately_priced_restaurant THEN say no_restaurants_would
    support: 9
    probability: 0.4737
    alternatives: {what_type_of_food_are_you_looking: 0.4211, sorry_there_is_no_restaurant_serving_fusion_food: 0.1053}
    source: compiled
    evidence: [camrest-train-47#1, camrest-train-136#1, camrest-train-178#1]
  - rule: IF customer looking_for_a_moderately_priced_restaurant, after what_type_of_food_are_you_looking THEN say what_type_of_food_are_you_looking
    support: 82
    probability: 0.4753
    alternatives: {no_restaurants_would: 0.2631, thanh_binh_is_a_vietnamese_west_of_town: 0.1021}
    source: compiled
    evidence: [camrest-train-47#1, camrest-train-136#1, camrest-train-178#1]
  - rule: IF customer another_one THEN say what_type_of_food_are_you_looking
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-242#2, camrest-train-260#1, camrest-train-267#1]
  - rule: IF customer can_i_please_have_their_address THEN say phone_number_road
    support: 2
    probability: 0.5
    alternatives: {thompsons_lane_fen_phone_number_is_01223: 0.5}
    source: compiled
    evidence: [camrest-train-58#0, camrest-train-345#1, camrest-val-512#1]
  - rule: IF customer address_and_postcode_please THEN say thompsons_lane_fen_phone_number_is_01223
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-97#3, camrest-train-378#1, camrest-val-467#1]
  - rule: IF customer no THEN say what_type_of_food_are_you_looking
    support: 2
    probability: 0.1433
    source: compiled
    evidence: [camrest-train-33#1, camrest-train-272#1, camrest-val-420#1]
  - rule: IF customer thank_2 THEN say thank_3
    support: 3
    probability: 1.0
    source: compiled
    evidence: [camrest-train-106#2, camrest-train-151#1, camrest-train-183#2]
  - rule: IF customer thanks_again THEN say thank_3
    support: 5
    probability: 1.0
    source: compiled
    evidence: [camrest-train-94#5, camrest-train-192#5, camrest-test-576#5]
  - rule: IF customer thank_you_for_all_your_help_and_have_a_nice THEN say thank_3
    support: 3
    probability: 0.6538
    source: compiled
    evidence: [camrest-train-145#2, camrest-train-379#5, camrest-test-572#3]
  - rule: IF customer any_long_as_it_s_moderately_priced_part_of_town THEN say meghna_restaurant_in_the_west_part_of_town
    support: 2
    probability: 0.5
    alternatives: {what_type_of_food_are_you_looking: 0.5}
    source: compiled
    evidence: [camrest-train-160#1, camrest-val-454#3, camrest-test-585#1]
  - rule: IF customer any_long_as_it_s_moderately_priced_part_of_town, after what_type_of_food_are_you_looking THEN say what_type_of_food_are_you_looking
    support: 76
    probability: 0.3932
    alternatives: {meghna_restaurant_in_the_west_part_of_town: 0.3557}
    source: compiled
    evidence: [camrest-train-160#1, camrest-test-585#1, camrest-test-603#1]
  - rule: IF customer find_me_a_corsica_restaurant THEN say no_restaurants_would
    support: 3
    probability: 0.5
    alternatives: {what_type_of_food_are_you_looking: 0.5}
    source: compiled
    evidence: [camrest-train-21#0, camrest-train-119#0, camrest-train-155#1]
  - rule: IF customer how_about_french THEN say price_range
    support: 2
    probability: 0.5
    alternatives: {restaurant_two_serves_french_food_and_is_located: 0.5}
    source: compiled
    evidence: [camrest-train-47#2, camrest-train-137#1, camrest-train-189#1]
  - rule: IF customer how_about_an_italian_restaurant THEN say what_type_of_food_are_you_looking
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-222#1, camrest-train-245#1, camrest-train-251#1]
  - rule: IF customer what_is_the_food_type THEN say serve_italian_food
    support: 3
    probability: 1.0
    source: compiled
    evidence: [camrest-train-0#3, camrest-train-22#4, camrest-train-52#2]
  - rule: IF customer address_phone_number_and_type_of_food THEN say phone_number_is_01223_566388
    support: 2
    probability: 0.5
    alternatives: {what_type_of_food_are_you_looking: 0.5}
    source: compiled
    evidence: [camrest-train-73#1, camrest-train-166#2, camrest-train-172#2]
  - rule: IF customer please_and_the_address THEN say phone_number_road
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-43#2, camrest-train-89#1, camrest-train-215#2]
  - rule: IF customer please_and_the_address, after thanh_binh_is_a_vietnamese_west_of_town THEN say address_is_17_magdalene_street_city_centre
    support: 10
    probability: 0.9454
    source: compiled
    evidence: [camrest-train-272#3]
  - rule: IF customer address_please THEN say cambridge_leisure_park_clifton_way_cherry
    support: 2
    probability: 0.0947
    source: compiled
    evidence: [camrest-train-292#3, camrest-train-353#2, camrest-train-362#3]
  - rule: IF customer will_need_their_address THEN say thompsons_lane_fen_phone_number_is_01223
    support: 3
    probability: 0.1495
    source: compiled
    evidence: [camrest-train-196#4, camrest-train-235#3, camrest-val-522#0]
  - rule: IF customer phone_number_address THEN say phone_number_is_01223_302010
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-74#1, camrest-train-182#2, camrest-train-290#1]
  - rule: IF customer would_like_their_phone_number_please THEN say golden_wok_191_histon_road_chesterton
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-28#3, camrest-val-406#3, camrest-val-463#3]
  - rule: IF customer would_like_their_phone_number_please, after yu_garden_is_a_chinese_restaurant_in_the_east THEN say 529_newmarket_road_fen_01223_248882
    support: 7
    probability: 0.9697
    source: compiled
    evidence: [camrest-val-463#3]
  - rule: IF unknown THEN say what_type_of_food_are_you_looking
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camrest-train-96#2, camrest-train-118#4, camrest-train-247#1]
  - rule: IF unknown, after da_vinci_pizzeria_cheap_price_range THEN say da_vinci_pizzeria_20_milton_road
    support: 13
    probability: 0.9423
    source: compiled
    evidence: [camrest-test-562#2]
  - rule: IF customer think_that_does_it_thanks, after phone_number_is_01223_302010 THEN say thank_3
    support: 17
    probability: 0.7438
    source: compiled
    evidence: [camrest-train-95#4]
  # topic pizzeria
  - rule: IF customer what_is_the_address_and_phone_number, topic pizzeria THEN say da_vinci_pizzeria_20_milton_road
    support: 24
    probability: 0.4112
    alternatives: {address_is_victoria_avenue_chesterton_and_phone: 0.2701, da_vinci_pizzeria_cheap_price_range: 0.1505, two_they_are_da_vinci_pizzeria_and_royal_spice: 0.1494}
    source: compiled
    evidence: [camrest-train-26#2, camrest-train-211#3, camrest-test-650#2]
  - rule: IF customer what_is_the_address, topic pizzeria THEN say da_vinci_pizzeria_20_milton_road
    support: 20
    probability: 0.3921
    alternatives: {address_is_victoria_avenue_chesterton_and_phone: 0.2431, da_vinci_pizzeria_cheap_price_range: 0.1814, two_they_are_da_vinci_pizzeria_and_royal_spice: 0.1589}
    source: compiled
    evidence: [camrest-train-139#3, camrest-train-211#2, camrest-train-229#2]
  - rule: IF customer can_you_please_give_me_the_address, topic pizzeria THEN say da_vinci_pizzeria_20_milton_road
    support: 10
    probability: 0.4054
    alternatives: {address_is_victoria_avenue_chesterton_and_phone: 0.258, da_vinci_pizzeria_cheap_price_range: 0.1612, two_they_are_da_vinci_pizzeria_and_royal_spice: 0.1566}
    source: compiled
    evidence: [camrest-train-296#2]
  - rule: IF customer please, topic pizzeria THEN say da_vinci_pizzeria_20_milton_road
    support: 6
    probability: 0.3229
    alternatives: {address_is_victoria_avenue_chesterton_and_phone: 0.2036, da_vinci_pizzeria_cheap_price_range: 0.1909, two_they_are_da_vinci_pizzeria_and_royal_spice: 0.1853}
    source: compiled
    evidence: [camrest-train-185#2, camrest-test-642#1]
  - rule: IF customer may_i_have_the_address_and_phone_number_please, topic pizzeria THEN say da_vinci_pizzeria_20_milton_road
    support: 9
    probability: 0.4164
    alternatives: {address_is_victoria_avenue_chesterton_and_phone: 0.2617, da_vinci_pizzeria_cheap_price_range: 0.1548, two_they_are_da_vinci_pizzeria_and_royal_spice: 0.1491}
    source: compiled
    evidence: [camrest-train-36#1, camrest-test-675#2]
  - rule: IF customer would_like_the_address_and_phone_number, topic pizzeria THEN say da_vinci_pizzeria_20_milton_road
    support: 13
    probability: 0.3881
    alternatives: {address_is_victoria_avenue_chesterton_and_phone: 0.2475, da_vinci_pizzeria_cheap_price_range: 0.1867, two_they_are_da_vinci_pizzeria_and_royal_spice: 0.1604}
    source: compiled
    evidence: [camrest-train-198#2]
  - rule: IF customer what_is_their_address_and_phone_number, topic pizzeria THEN say da_vinci_pizzeria_20_milton_road
    support: 8
    probability: 0.414
    alternatives: {address_is_victoria_avenue_chesterton_and_phone: 0.2632, da_vinci_pizzeria_cheap_price_range: 0.1548, two_they_are_da_vinci_pizzeria_and_royal_spice: 0.1505}
    source: compiled
    evidence: [camrest-val-425#3]
  - rule: IF customer what_is_their_address, topic pizzeria THEN say da_vinci_pizzeria_20_milton_road
    support: 7
    probability: 0.4076
    alternatives: {address_is_victoria_avenue_chesterton_and_phone: 0.2571, da_vinci_pizzeria_cheap_price_range: 0.1604, two_they_are_da_vinci_pizzeria_and_royal_spice: 0.1559}
    source: compiled
    evidence: [camrest-train-93#1, camrest-test-642#2]
  - rule: IF customer what_is_the_address_one, topic pizzeria THEN say da_vinci_pizzeria_20_milton_road
    support: 7
    probability: 0.4095
    alternatives: {address_is_victoria_avenue_chesterton_and_phone: 0.2602, da_vinci_pizzeria_cheap_price_range: 0.1595, two_they_are_da_vinci_pizzeria_and_royal_spice: 0.1529}
    source: compiled
    evidence: [camrest-train-261#1]
  - rule: IF customer address_and_phone_number_please, topic pizzeria THEN say da_vinci_pizzeria_20_milton_road
    support: 8
    probability: 0.4018
    alternatives: {address_is_victoria_avenue_chesterton_and_phone: 0.2693, da_vinci_pizzeria_cheap_price_range: 0.156, two_they_are_da_vinci_pizzeria_and_royal_spice: 0.1502}
    source: compiled
    evidence: [camrest-train-188#3, camrest-train-394#2]
  # topic bangkok
  - rule: IF customer how_about_modern_european_food, topic bangkok THEN say bangkok_city_serves_thai_food_in_the_centre
    support: 14
    probability: 0.6939
    alternatives: {city_24_green_phone_number_is_01223: 0.3061}
    source: compiled
    evidence: [camrest-train-48#1, camrest-train-196#2, camrest-test-598#2]
  - rule: IF customer anything_else, topic bangkok THEN say bangkok_city_serves_thai_food_in_the_centre
    support: 5
    probability: 0.557
    alternatives: {city_24_green_phone_number_is_01223: 0.3895}
    source: compiled
    evidence: [camrest-val-498#1]
  - rule: IF customer what_is_the_address_and_phone_number, topic bangkok THEN say city_24_green_phone_number_is_01223
    support: 27
    probability: 1.0
    source: compiled
    evidence: [camrest-train-239#1, camrest-train-280#1, camrest-val-493#2]
  - rule: IF customer can_i_get_the_address_and_phone_number_please, topic bangkok THEN say city_24_green_phone_number_is_01223
    support: 19
    probability: 1.0
    source: compiled
    evidence: [camrest-test-598#3]
  - rule: IF customer can_you_please_give_me_the_address, topic bangkok THEN say city_24_green_phone_number_is_01223
    support: 11
    probability: 1.0
    source: compiled
    evidence: [camrest-val-497#2]
  - rule: IF customer may_i_have_the_address_and_phone_number_please, topic bangkok THEN say city_24_green_phone_number_is_01223
    support: 9
    probability: 1.0
    source: compiled
    evidence: [camrest-val-498#2]
  - rule: IF customer phone_number_and_address_please, topic bangkok THEN say city_24_green_phone_number_is_01223
    support: 7
    probability: 1.0
    source: compiled
    evidence: [camrest-train-25#1]
  - rule: IF customer address_and_phone_number_please, topic bangkok THEN say city_24_green_phone_number_is_01223
    support: 9
    probability: 1.0
    source: compiled
    evidence: [camrest-train-66#2]
  - rule: IF customer will_need_their_address, topic bangkok THEN say city_24_green_phone_number_is_01223
    support: 3
    probability: 1.0
    source: compiled
    evidence: [camrest-train-196#4]
  # topic bennys
  - rule: IF customer what_is_the_address_and_phone_number, topic bennys THEN say address_is_cambridge_leisure_park_clifton_way
    support: 17
    probability: 0.7271
    alternatives: {postcode: 0.2729}
    source: compiled
    evidence: [camrest-train-395#1]
  - rule: IF customer can_you_please_give_me_the_address, topic bennys THEN say address_is_cambridge_leisure_park_clifton_way
    support: 8
    probability: 0.7281
    alternatives: {postcode: 0.2719}
    source: compiled
    evidence: [camrest-train-380#3]
  - rule: IF customer what_is_their_phone_number, topic bennys THEN say address_is_cambridge_leisure_park_clifton_way
    support: 5
    probability: 0.6812
    alternatives: {postcode: 0.3188}
    source: compiled
    evidence: [camrest-val-523#2]
  - rule: IF customer address_and_phone_number_please, topic bennys THEN say address_is_cambridge_leisure_park_clifton_way
    support: 6
    probability: 0.7334
    alternatives: {postcode: 0.2666}
    source: compiled
    evidence: [camrest-train-27#2]
  # topic curry
  - rule: IF customer restaurant_town, topic curry THEN say what_type_of_food_are_you_looking
    support: 32
    probability: 0.6667
    alternatives: {yu_garden_is_a_chinese_restaurant_in_the_east: 0.1531}
    source: compiled
    evidence: [camrest-train-23#0, camrest-train-49#0, camrest-train-94#1]
  - rule: IF customer please, topic curry THEN say what_type_of_food_are_you_looking
    support: 4
    probability: 0.3014
    alternatives: {phone_number_is_01223_566388: 0.1059, curry_451_newmarket_road_fen_ditton: 0.1003}
    source: compiled
    evidence: [camrest-train-75#1, camrest-train-277#3, camrest-train-321#1]
  - rule: IF customer could_you_tell_phone_number, topic curry THEN say phone_number_is_01223_566388
    support: 15
    probability: 0.1716
    alternatives: {curry_451_newmarket_road_fen_ditton: 0.1624, grafton_hotel_619_newmarket_road_fen: 0.1557, what_type_of_food_are_you_looking: 0.1387}
    source: compiled
    evidence: [camrest-train-284#3, camrest-train-351#2, camrest-test-665#1]
  - rule: IF customer what_phone_number_and_price_range, topic curry THEN say what_type_of_food_are_you_looking
    support: 2
    probability: 0.1759
    alternatives: {phone_number_is_01223_566388: 0.1588, curry_451_newmarket_road_fen_ditton: 0.1501, grafton_hotel_619_newmarket_road_fen: 0.1452}
    source: compiled
    evidence: [camrest-train-111#1, camrest-train-203#1, camrest-train-314#1]
  - rule: IF customer can_you_give_me_the_address, topic curry THEN say what_type_of_food_are_you_looking
    support: 4
    probability: 0.2788
    alternatives: {phone_number_is_01223_566388: 0.132, curry_451_newmarket_road_fen_ditton: 0.1277, grafton_hotel_619_newmarket_road_fen: 0.1203}
    source: compiled
    evidence: [camrest-train-18#1, camrest-train-129#1, camrest-train-244#2]
  - rule: IF customer what_type_of_food_do_they_serve, topic curry THEN say what_type_of_food_are_you_looking
    support: 3
    probability: 0.328
    source: compiled
    evidence: [camrest-train-4#1, camrest-train-120#3, camrest-train-202#1]
  - rule: IF customer phone_number_and_address_please, topic curry THEN say phone_number_is_01223_566388
    support: 7
    probability: 0.2012
    alternatives: {curry_451_newmarket_road_fen_ditton: 0.192, grafton_hotel_619_newmarket_road_fen: 0.1846, 529_newmarket_road_fen_01223_248882: 0.1133}
    source: compiled
    evidence: [camrest-train-101#1, camrest-train-221#2]
  - rule: IF customer address_and_phone_number_please, topic curry THEN say phone_number_is_01223_566388
    support: 9
    probability: 0.1648
    alternatives: {what_type_of_food_are_you_looking: 0.1647, curry_451_newmarket_road_fen_ditton: 0.1587, grafton_hotel_619_newmarket_road_fen: 0.1522}
    source: compiled
    evidence: [camrest-train-10#2, camrest-train-110#0, camrest-train-199#2]
  - rule: IF customer looking_for_a_moderately_priced_restaurant, topic curry THEN say what_type_of_food_are_you_looking
    support: 14
    probability: 0.6702
    alternatives: {yu_garden_is_a_chinese_restaurant_in_the_east: 0.1511}
    source: compiled
    evidence: [camrest-train-178#1, camrest-train-221#0, camrest-train-269#1]
  - rule: IF customer how_about_french, topic curry THEN say what_type_of_food_are_you_looking
    support: 2
    probability: 0.4832
    alternatives: {yu_garden_is_a_chinese_restaurant_in_the_east: 0.1118}
    source: compiled
    evidence: [camrest-train-137#1, camrest-train-189#1]
  # topic chiquito
  - rule: IF customer what_is_the_address_and_phone_number, topic chiquito THEN say restaurant_bar_2g_cambridge_leisure_park
    support: 25
    probability: 1.0
    source: compiled
    evidence: [camrest-train-279#2, camrest-test-630#2]
  - rule: IF customer please, topic chiquito THEN say restaurant_bar_2g_cambridge_leisure_park
    support: 7
    probability: 0.7255
    alternatives: {chiquito_restaurant_bar_serves_mexican_food: 0.169}
    source: compiled
    evidence: [camrest-train-170#2, camrest-train-170#3]
  - rule: IF customer what_is_the_address_phone_number_and_postcode, topic chiquito THEN say restaurant_bar_2g_cambridge_leisure_park
    support: 5
    probability: 1.0
    source: compiled
    evidence: [camrest-train-340#1]
  - rule: IF customer may_phone_number, topic chiquito THEN say restaurant_bar_2g_cambridge_leisure_park
    support: 4
    probability: 1.0
    source: compiled
    evidence: [camrest-train-210#2]
  # topic hut
  - rule: IF customer how_about_modern_european_food, topic hut THEN say price_range
    support: 35
    probability: 0.3285
    alternatives: {restaurant: 0.143, south_part_of_town_and_is_in_the_moderate_price: 0.1369, g4_cambridge_leisure_park_clifton_way: 0.1338}
    source: compiled
    evidence: [camrest-train-50#1, camrest-train-63#1, camrest-train-69#1]
  - rule: IF customer what_is_the_address_and_phone_number, topic hut THEN say g4_cambridge_leisure_park_clifton_way
    support: 27
    probability: 0.3674
    alternatives: {price_range: 0.1611, cow_pizza_kitchen_and_bar_centre_number: 0.1548, address_is_quayside_off_bridge_street: 0.1127}
    source: compiled
    evidence: [camrest-train-54#2, camrest-train-103#1, camrest-train-254#3]
  - rule: IF customer what_is_the_phone_number, topic hut THEN say g4_cambridge_leisure_park_clifton_way
    support: 18
    probability: 0.2829
    alternatives: {price_range: 0.171, cow_pizza_kitchen_and_bar_centre_number: 0.1189}
    source: compiled
    evidence: [camrest-train-276#2, camrest-test-548#2, camrest-test-651#2]
  - rule: IF customer what_is_the_address, topic hut THEN say g4_cambridge_leisure_park_clifton_way
    support: 20
    probability: 0.2945
    alternatives: {price_range: 0.2266, cow_pizza_kitchen_and_bar_centre_number: 0.1265}
    source: compiled
    evidence: [camrest-train-19#4, camrest-train-40#2, camrest-train-143#4]
  - rule: IF customer please, topic hut THEN say price_range
    support: 4
    probability: 0.2296
    alternatives: {g4_cambridge_leisure_park_clifton_way: 0.2189, restaurant: 0.1056, south_part_of_town_and_is_in_the_moderate_price: 0.1027}
    source: compiled
    evidence: [camrest-train-209#3, camrest-train-245#3, camrest-train-376#2]
  - rule: IF customer may_i_have_the_address_and_phone_number_please, topic hut THEN say g4_cambridge_leisure_park_clifton_way
    support: 10
    probability: 0.3708
    alternatives: {price_range: 0.1667, cow_pizza_kitchen_and_bar_centre_number: 0.1518, address_is_quayside_off_bridge_street: 0.1104}
    source: compiled
    evidence: [camrest-val-451#1, camrest-test-668#1]
  - rule: IF customer can_i_have_the_address, topic hut THEN say g4_cambridge_leisure_park_clifton_way
    support: 12
    probability: 0.2754
    alternatives: {price_range: 0.1649, cow_pizza_kitchen_and_bar_centre_number: 0.1226}
    source: compiled
    evidence: [camrest-train-123#2, camrest-train-213#2, camrest-train-224#1]
  - rule: IF customer would_like_the_address_and_phone_number, topic hut THEN say g4_cambridge_leisure_park_clifton_way
    support: 17
    probability: 0.2754
    alternatives: {price_range: 0.1996, cow_pizza_kitchen_and_bar_centre_number: 0.1204}
    source: compiled
    evidence: [camrest-train-88#1, camrest-train-137#4, camrest-train-193#2]
  - rule: IF customer what_is_their_address, topic hut THEN say g4_cambridge_leisure_park_clifton_way
    support: 7
    probability: 0.343
    alternatives: {price_range: 0.1853, cow_pizza_kitchen_and_bar_centre_number: 0.1403, address_is_quayside_off_bridge_street: 0.1019}
    source: compiled
    evidence: [camrest-test-547#3, camrest-test-640#1]
  - rule: IF customer not_have_a_preference, topic hut THEN say price_range
    support: 2
    probability: 0.3707
    alternatives: {restaurant: 0.1885, south_part_of_town_and_is_in_the_moderate_price: 0.1735, g4_cambridge_leisure_park_clifton_way: 0.1231}
    source: compiled
    evidence: [camrest-train-263#2]
  - rule: IF customer what_is_the_address_one, topic hut THEN say g4_cambridge_leisure_park_clifton_way
    support: 8
    probability: 0.3688
    alternatives: {price_range: 0.175, cow_pizza_kitchen_and_bar_centre_number: 0.1515, address_is_quayside_off_bridge_street: 0.1078}
    source: compiled
    evidence: [camrest-train-293#1, camrest-train-303#1]
  - rule: IF customer could_you_give_me_the_phone_number, topic hut THEN say g4_cambridge_leisure_park_clifton_way
    support: 5
    probability: 0.2885
    alternatives: {price_range: 0.1667, cow_pizza_kitchen_and_bar_centre_number: 0.1213}
    source: compiled
    evidence: [camrest-val-496#2]
  - rule: IF customer may_i_have_the_phone_number, topic hut THEN say price_range
    support: 3
    probability: 0.2602
    alternatives: {g4_cambridge_leisure_park_clifton_way: 0.2324, cow_pizza_kitchen_and_bar_centre_number: 0.1042}
    source: compiled
    evidence: [camrest-train-12#3, camrest-val-443#3, camrest-test-586#3]
  - rule: IF customer phone_number_please, topic hut THEN say g4_cambridge_leisure_park_clifton_way
    support: 5
    probability: 0.3631
    alternatives: {price_range: 0.1703, cow_pizza_kitchen_and_bar_centre_number: 0.1455}
    source: compiled
    evidence: [camrest-test-587#1]
  - rule: IF customer could_i_have_the_address_and_phone_number, topic hut THEN say g4_cambridge_leisure_park_clifton_way
    support: 6
    probability: 0.3534
    alternatives: {cow_pizza_kitchen_and_bar_centre_number: 0.1603, price_range: 0.1527, address_is_quayside_off_bridge_street: 0.1025}
    source: compiled
    evidence: [camrest-train-95#3, camrest-val-410#2, camrest-val-532#3]
  - rule: IF customer please_and_the_address, topic hut THEN say g4_cambridge_leisure_park_clifton_way
    support: 4
    probability: 0.3695
    alternatives: {price_range: 0.176, cow_pizza_kitchen_and_bar_centre_number: 0.1506, address_is_quayside_off_bridge_street: 0.1063}
    source: compiled
    evidence: [camrest-val-489#3]
  - rule: IF customer would_like_their_phone_number_please, topic hut THEN say g4_cambridge_leisure_park_clifton_way
    support: 3
    probability: 0.3655
    alternatives: {price_range: 0.1506, cow_pizza_kitchen_and_bar_centre_number: 0.1452, address_is_quayside_off_bridge_street: 0.1095}
    source: compiled
    evidence: [camrest-test-646#2]
  # topic lucky
  - rule: IF customer any_other, topic lucky THEN say no_restaurants_would
    support: 13
    probability: 0.6327
    source: compiled
    evidence: [camrest-train-14#1, camrest-train-95#1, camrest-train-132#1]
  - rule: IF customer can_i_have_the_address, topic lucky THEN say nandos_address_phone_number_is_01223_327908
    support: 10
    probability: 0.2404
    alternatives: {no_restaurants_would: 0.2334, cambridge_leisure_park_clifton_way_cherry: 0.2272}
    source: compiled
    evidence: [camrest-train-87#3, camrest-train-177#1, camrest-train-352#1]
  - rule: IF customer phone_number_and_address_please, topic lucky THEN say cambridge_leisure_park_clifton_way_cherry
    support: 6
    probability: 0.33
    alternatives: {nandos_address_phone_number_is_01223_327908: 0.318, phone_number_for_the_lucky_star_is_01223_244277: 0.1136}
    source: compiled
    evidence: [camrest-val-450#2, camrest-test-607#2]
  - rule: IF customer may_i_have_the_phone_number, topic lucky THEN say nandos_address_phone_number_is_01223_327908
    support: 5
    probability: 0.2297
    alternatives: {no_restaurants_would: 0.2215, cambridge_leisure_park_clifton_way_cherry: 0.2029}
    source: compiled
    evidence: [camrest-test-608#2]
  - rule: IF customer no, topic lucky THEN say no_restaurants_would
    support: 2
    probability: 0.6774
    source: compiled
    evidence: [camrest-train-33#1]
  # topic binh
  - rule: IF customer what_is_the_address_and_phone_number, topic binh THEN say address_is_17_magdalene_street_city_centre
    support: 24
    probability: 0.6106
    alternatives: {phone_number_is_01223_362456: 0.332}
    source: compiled
    evidence: [camrest-train-247#2, camrest-val-490#1]
  - rule: IF customer what_is_the_address, topic binh THEN say address_is_17_magdalene_street_city_centre
    support: 19
    probability: 0.6219
    alternatives: {phone_number_is_01223_362456: 0.3244}
    source: compiled
    evidence: [camrest-train-13#2, camrest-test-616#2]
  - rule: IF customer could_you_tell_phone_number, topic binh THEN say address_is_17_magdalene_street_city_centre
    support: 13
    probability: 0.5865
    alternatives: {phone_number_is_01223_362456: 0.3513}
    source: compiled
    evidence: [camrest-train-238#3]
  - rule: IF customer phone_number_and_postcode_please, topic binh THEN say phone_number_is_01223_362456
    support: 3
    probability: 0.4847
    alternatives: {address_is_17_magdalene_street_city_centre: 0.4584}
    source: compiled
    evidence: [camrest-train-100#2]
  - rule: IF customer need_the_address_and_phone_number, topic binh THEN say address_is_17_magdalene_street_city_centre
    support: 6
    probability: 0.6221
    alternatives: {phone_number_is_01223_362456: 0.3266}
    source: compiled
    evidence: [camrest-train-136#3]
  - rule: IF customer what_is_their_address_and_phone_number, topic binh THEN say address_is_17_magdalene_street_city_centre
    support: 8
    probability: 0.6136
    alternatives: {phone_number_is_01223_362456: 0.3299}
    source: compiled
    evidence: [camrest-train-386#1]
  - rule: IF customer please_give_me_their_address, topic binh THEN say address_is_17_magdalene_street_city_centre
    support: 9
    probability: 0.5832
    alternatives: {phone_number_is_01223_362456: 0.3582}
    source: compiled
    evidence: [camrest-train-346#1, camrest-test-631#4]
  # topic nirala
  - rule: IF customer anything_else, topic nirala THEN say golden_wok_191_histon_road_chesterton
    support: 11
    probability: 0.5507
    alternatives: {nirala_is_a_moderately_priced_restaurant: 0.3451}
    source: compiled
    evidence: [camrest-train-65#1, camrest-train-374#3, camrest-val-437#1]
  - rule: IF customer what_is_the_phone_number, topic nirala THEN say golden_wok_191_histon_road_chesterton
    support: 19
    probability: 0.9508
    source: compiled
    evidence: [camrest-train-372#3, camrest-train-374#2, camrest-test-584#4]
  - rule: IF customer can_i_get_the_address_and_phone_number_please, topic nirala THEN say golden_wok_191_histon_road_chesterton
    support: 18
    probability: 0.9541
    source: compiled
    evidence: [camrest-train-200#1]
  - rule: IF customer phone_number_and_postcode_please, topic nirala THEN say golden_wok_191_histon_road_chesterton
    support: 4
    probability: 0.8476
    alternatives: {postcode_2: 0.1524}
    source: compiled
    evidence: [camrest-test-612#2]
  - rule: IF customer what_is_their_phone_number, topic nirala THEN say golden_wok_191_histon_road_chesterton
    support: 7
    probability: 0.9504
    source: compiled
    evidence: [camrest-train-65#3, camrest-val-449#3]
  - rule: IF customer phone_number, topic nirala THEN say golden_wok_191_histon_road_chesterton
    support: 3
    probability: 0.795
    alternatives: {nirala_is_a_moderately_priced_restaurant: 0.1639}
    source: compiled
    evidence: [camrest-train-366#1]
  - rule: IF customer sounds_good_what_is_their_phone_number, topic nirala THEN say golden_wok_191_histon_road_chesterton
    support: 5
    probability: 0.97
    source: compiled
    evidence: [camrest-train-160#3, camrest-test-603#3]
  # topic chop
  - rule: IF customer restaurant_that_serves_food, topic chop THEN say thompsons_lane_fen_phone_number_is_01223
    support: 15
    probability: 0.3635
    alternatives: {phone_number_road: 0.3139, meghna_restaurant_in_the_west_part_of_town: 0.2136, saint_johns_chop_house_serves_british: 0.109}
    source: compiled
    evidence: [camrest-train-53#0, camrest-train-70#2, camrest-train-128#2]
  - rule: IF customer how_about_asian_oriental_food, topic chop THEN say thompsons_lane_fen_phone_number_is_01223
    support: 3
    probability: 0.5398
    alternatives: {phone_number_road: 0.4602}
    source: compiled
    evidence: [camrest-train-128#1, camrest-train-243#2, camrest-train-243#3]
  - rule: IF customer what_type_of_food_do_they_serve, topic chop THEN say thompsons_lane_fen_phone_number_is_01223
    support: 3
    probability: 0.4331
    alternatives: {phone_number_road: 0.3743}
    source: compiled
    evidence: [camrest-val-460#5, camrest-val-485#2, camrest-test-629#3]
  - rule: IF customer can_i_have_the_address, topic chop THEN say thompsons_lane_fen_phone_number_is_01223
    support: 12
    probability: 0.5084
    alternatives: {phone_number_road: 0.4376}
    source: compiled
    evidence: [camrest-train-288#2, camrest-test-653#1, camrest-test-666#1]
  - rule: IF customer looking_for_an_expensive_french_restaurant, topic chop THEN say meghna_restaurant_in_the_west_part_of_town
    support: 3
    probability: 0.4756
    alternatives: {thompsons_lane_fen_phone_number_is_01223: 0.3098, saint_johns_chop_house_serves_british: 0.1952}
    source: compiled
    evidence: [camrest-train-22#2]
  - rule: IF customer may_i_have_the_phone_number, topic chop THEN say thompsons_lane_fen_phone_number_is_01223
    support: 6
    probability: 0.4909
    alternatives: {phone_number_road: 0.4194}
    source: compiled
    evidence: [camrest-train-197#3, camrest-train-226#3]
actions:
  thank:
    role: customer
    says:
      - Thank you, goodbye.
      - Thank you good bye.
      - Thank you
      - No, thank you, goodbye.
    size: 521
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
      - Is that in the east part of town?
    size: 303
    examples:
      - I'm looking for a cheap restaurant in the north part of town.
      - looking for a restaurant in the moderately priced range
      - I am looking for a cheap restaurant in the south part of town.
      - I'm looking for an expensive restaurant in the east part of town.
      - Hello, I am looking for a moderately priced restaurant on the east part of town.
      - I am looking for a moderately priced restaurant in the east part of town.
      - East part of town.
  restaurant_that_serves_food:
    role: customer
    says:
      - Hello, I am looking for a restaurant that serves African food.
      - I am looking for a cheap restaurant that serves Cuban food.
      - Hello, I am looking for an expensive restaurant that serves european food.
      - I want to find a restaurant in the centre part of town and serves persian food.
      - I would like a restaurant in the north part of town that serves korean food
      - looking for a restaurant in the expensive price range
      - I want to find a cheap restaurant serving hungarian food.
      - I'm looking for an austrian restaurant.
      - i would like an expensive restaurant that serves irish food
      - I need a restaurant that serves Turkish food.
    size: 196
    examples:
      - Hello, I am looking for a restaurant that serves vegetarian food.
      - I am looking for a cheap restaurant.
      - Hello, I am looking for a moderately priced restaurant that serves european food.
      - I want to find a restaurant in the centre part of town and serves british food.
      - I would like a restaurant in the north part of town that serves french food
      - I am looking for a restaurant in the expensive price range that serves Australasian food.
      - I want to find a cheap restaurant serving swedish food
      - I would like a restaurant that serves irish food
  how_about_modern_european_food:
    role: customer
    says:
      - I don't care.
      - How about modern european food?
    size: 101
    examples:
      - Yes, how about modern European food?
  thank_all:
    role: customer
    says:
      - Thank you for your help.
      - No, thank you, that is all I need. Goodbye!
      - That's it. Thank you, goodbye
    size: 58
    examples:
      - Thank you, that is all I need. Goodbye!
      - OK thank you for your help!
      - No, thank you. That is all I needed.
      - Okay, thank you for your help!
      - No, thank you. That is all.
  anything_else:
    role: customer
    says: Is there anything else?
    size: 57
  what_is_the_address_and_phone_number:
    role: customer
    says: What is the address and phone number?
    size: 45
  what_is_the_phone_number:
    role: customer
    says: What is the phone number?
    size: 38
  restaurant_town:
    role: customer
    says:
      - Hi. Can you help me find an inexpensive restaurant on the West side of town?
      - Hello, I am looking for a cheap restaurant on the south side of town.
      - I want a restaurant that is moderately priced.
      - I want something cheap in the west part of town.
    size: 37
    examples:
      - Hi Can you help me find a restauant in the west side of the city?>
      - Hello, I am looking for a moderately priced restaurant on the south side of town.
      - I want a restaurant that is moderately priced and located in the south.
      - I'm looking for something cheap in the south part of town.
      - Hello, I am looking for an expensive restaurant on the south side of town.
      - I am looking for a restaurant that is moderately priced and in the north part of town.
  can_i_get_the_address_and_phone_number_please:
    role: customer
    says: Can I get the address and phone number, please?
    size: 36
    examples:
      - Can I get the address and phone number?
      - Okay, can I get the address and phone number please?
  what_is_the_address:
    role: customer
    says: What is the address?
    size: 36
  chinese:
    role: customer
    says:
      - How about chinese food?
      - Is there a chinese restaurant in the south part of town?
    size: 32
  any_other:
    role: customer
    says: Are there any other restaurants?
    size: 30
    examples:
      - Are there any others?
      - Is there any other restaurant?
      - Are there any other places?
      - Are there any other options?
  not_care:
    role: customer
    says:
      - I do not care about the price range.
      - I'm looking for a restaurant that serves international food.
    size: 30
    examples:
      - I do not care about the price range or area.
      - I am looking for a restaurant that serves international food!
      - I do not care about the price range or location.
      - Hello, I am looking for a restaurant that serves international food.
      - I do not care about the location.
      - Find me expensive restaurant that serves international food.
      - I do not care.
  looking_for_a_restaurant:
    role: customer
    says:
      - I am looking for a restaurant in any area that serves Lebanese food.
      - I am looking for a Japanese restaurant in the centre of town.
    size: 30
    examples:
      - Hello, I am looking for a restaurant in any area that serves danish food.
      - I'm looking for a japanese restaurant in town.
      - I am looking for a restaurant in any area that serves spanish food, what is available?
      - I am looking for a restaurant in the Centre.
      - I would like a restaurant in any area that serves scandinavian food
      - Hello, I am looking for a Lebanese restaurant in the centre of town.
  doesn_t_matter:
    role: customer
    says: It doesn't matter.
    size: 23
  can_you_please_give_me_the_address:
    role: customer
    says: Can you please give me the address and phone number?
    size: 22
    examples:
      - Can you please give me the address?
      - Great! can you please give me the address and phone number?
      - Thank you, can you please give me the address and phone number?
      - could you please give me the address and phone number ?
      - please give me the address and postcode
      - great, can you please give me its address and phone number?
  goodbye:
    role: customer
    says: Goodbye.
    size: 21
  moderately_priced_restaurant_in_the_south_part:
    role: customer
    says: I am looking for a moderately priced restaurant in the south part of town.
    size: 21
    examples:
      - I am looking for a moderately priced restaurant in the south part of town, please.
      - Hello, I am looking for a moderately priced restaurant in the south part of town.
      - Hi, I'm looking for a moderately priced restaurant in the south part of town.
      - I would like a moderately priced restaurant in the south part of town
  looking_restaurant_in_the_west_part_of_town:
    role: customer
    says: I am looking for a German restaurant in the west part of town.
    size: 21
    examples:
      - I am looking for a restaurant in the west part of town
      - I am looking for a moderately priced restaurant in the west part of town.
      - Yes. I am looking for a moderately priced restaurant in the west part of town.
  how_about_indian_food:
    role: customer
    says: How about indian food?
    size: 20
    examples:
      - Yes, how about indian food
      - How about Indian food instead?
  how_about_asian_oriental_food:
    role: customer
    says: How about asian oriental food?
    size: 20
    examples:
      - how about asian oriental?
      - How about asian oriental type of food?
  please:
    role: customer
    says: Yes, please.
    size: 20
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
  could_you_tell_phone_number:
    role: customer
    says:
      - Could you tell me the address and phone number please?
      - Yes, I would like their address and phone number.
    size: 19
    examples:
      - Yes, thank you. Could you tell me the address and phone number of that restaurant?
      - Could you tell me the phone number of Graffiti?
      - Yes. I would like their address and phone number, please.
      - Yes, please. Could you tell me both the address and phone number?
      - Could you tell me the phone number of Saigon City?
      - Please tell me the address and phone number of the indian restaurant
  what_phone_number_and_price_range:
    role: customer
    says: What is the address, phone number, and price range?
    size: 18
    examples:
      - What is the phone number and price range?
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
      - Phone number and postcode please
      - Yes, I would like to have the phone number and postcode please.
      - address, phone number, and postcode, please
      - phone number and postcode
      - Great! Can I have the phone number and postcode please?
  what_is_the_phone_number_and_area:
    role: customer
    says: What is the phone number and area?
    size: 17
    examples:
      - What is the address, phone number, and area?
  can_you_give_me_the_address:
    role: customer
    says: Can you give me the address and phone number?
    size: 17
    examples:
      - Can you give me the address?
      - Yes, can you give me the address?
      - Can you give me the phone numbers please
      - OK. Can you give me the address and phone number for Restaurant Alimentum?
      - Can you give me the address, phone number, and area code?
      - Italian, please. Can you give me the address?
      - Moderate is fine, can you give me the address and postcode?
  thank_you_very_much:
    role: customer
    says: Thank you very much.
    size: 16
    examples:
      - Thank you very much. bye.
      - Thank you very much! Goodbye!
      - Great! Thank you very much.
  how_about_italian:
    role: customer
    says: How about italian food?
    size: 16
    examples:
      - How about italian?
  what_type_of_food_do_they_serve:
    role: customer
    says: What type of food do they serve?
    size: 16
    examples:
      - Sorry what type of food do they serve?
  may_i_have_the_address_and_phone_number_please:
    role: customer
    says: May I have the address and phone number please?
    size: 16
    examples:
      - May I have the address and phone number?
      - Yes, may I have the address and phone number please?
      - Perfect, may I have the address and phone number please?
      - May I have the address and phone number of Nandos?
      - That sounds lovely. May I have the address and phone number, please?
  thank_good:
    role: customer
    says:
      - Thank you. That is all I needed to know. Good bye.
      - That sounds good. Thank you.
    size: 16
    examples:
      - Thank you! That is all I needed to know. Good night.
      - That sounds good. Thank you for your help.
      - Thank you. That is all I needed to know. Bye bye!
      - Okay, that sounds good. Thank you for your help.
      - No, thank you. That is all I wanted to know. Good bye.
      - Thank you. That sounds good.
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
      - How about a restaurant that serves British food?
      - Yes, how about a restaurant that serves modern european food?
  need_the_address_and_phone_number:
    role: customer
    says: I need the address and phone number.
    size: 15
    examples:
      - I need the address and phone number, please.
      - I need the address.
      - I need the address and phone number of a restaurant in the south part of town.
      - I need the address and phone number of a restaurant that serves polish.
      - Yes. I need the address please.
  can_i_have_the_address:
    role: customer
    says: Can I have the address and phone number please?
    size: 15
    examples:
      - Can I have the address and phone number?
      - Can I have the phone number please?
      - Can I have the address and postcode.
  would_like_the_address_and_phone_number:
    role: customer
    says: Yes, I would like the address and phone number, please.
    size: 15
    examples:
      - Yes, I would like the address and phone number.
      - Yes please, I would like the address and phone number.
      - Yes, I would like the address and phone number for each.
      - I would like the address please.
      - Yes please, I would like the address and the phone number.
      - Yes. I would like the location and the phone number, please.
      - Yes. I would like the address of the Nirala please?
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
      - Yes, what is their phone number and address?
      - Sound perfect! What is their phone number?
  what_is_the_postcode:
    role: customer
    says: What is the postcode?
    size: 14
  what_is_the_price_range:
    role: customer
    says: what is the price range ?
    size: 14
  would_like_a_cheap_restaurant_that_serves_food:
    role: customer
    says: I would like a cheap restaurant that serves greek food
    size: 14
    examples:
      - I would like a cheap restaurant.
      - I would like a cheap restaurant that serves mediterranean food
      - I would like a cheap restaurant that serves vietnamese food
  want_don_t_care_about_the_price_range:
    role: customer
    says: I want to find a restaurant that serves european food and I don't care about the price range.
    size: 13
    examples:
      - I want a restaurant serving mediterranean food and I don't care about the price range.
      - I want to find a restaurant serving basque food. I don't care about the price range
      - I don't care about the price range.
      - I want portuguese food and I don't care about the price range. What is the address and phone number?
  any_will:
    role: customer
    says: Any price range will be fine.
    size: 13
    examples:
      - Any price range will do.
      - THAT WILL BE FINE.
      - Any price range would be fine.
      - Any area will be fine.
  please_give_me_their_address:
    role: customer
    says: Yes, please give me their address and phone number.
    size: 13
    examples:
      - Yes, please give me their address.
      - Can you please give me their address and phone number
      - Yes, please give me their number.
      - Can you give me their address and phone number?
      - vietnamese, please. Give me their address and phone number as well.
      - Could you please give me their address and postcode?
      - A moderately priced restaurant in the west part of town, please. Give me their address and phone number, too.
  west_part_of_town:
    role: customer
    says: Is it in the west part of town?
    size: 13
    examples:
      - west part of town.
      - Yes, in the west part of town please.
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
      - I want to find a cheap restaurant in the north part of town. What is the address and phone number?
      - I want to find a cheap restaurant in the west part of town. What is the address and food?
      - I want to find a cheap restaurant in the north part of town. What is the phone number?
      - I want to find a cheap restaurant in the north part of town.
      - I want to find a cheap restaurant in the east part of town. What is the address and postcode?
      - I want to find a cheap restaurant in the south part of town.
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
      - What is their address please?
      - What is their address and postcode?
  not_have_a_preference:
    role: customer
    says: I do not have a preference.
    size: 11
  any_restaurants_that_serve_british_food:
    role: customer
    says: Is there any restaurants that serve british food?
    size: 11
    examples:
      - yes please, is there any restaurant serve british food?
      - Is there any restaurants that serve Vietnamese food?
  how_about_mediterranean:
    role: customer
    says: How about mediterranean food?
    size: 11
    examples:
      - How about mediterranean?
      - mediterranean food.
  find_an_expensive_restaurant_part_of_town:
    role: customer
    says: I want to find an expensive restaurant in the east part of town.
    size: 11
    examples:
      - I would like to find an expensive restaurant in the east part of town.
      - I'd like to find an expensive restaurant in the east part of town.
      - I want to find an expensive restaurant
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
      - How about Portuguese food instead?
      - portuguese food
      - alright then. how about portuguese?
  phone_number_and_address_please:
    role: customer
    says: Can I have the phone number and address please?
    size: 11
    examples:
      - could i have the phone number and address please?
      - phone number and address, please.
      - Okay. May I have the phone number and address please?
      - Yes, phone number and address please.
  what_is_the_address_one:
    role: customer
    says: What is the address and phone number of one of them?
    size: 11
    examples:
      - What is the phone number of one of them?
      - What are the address and phone number of one of them ?
      - What is the address of one of them?
  what_is_their_phone_number_and_post_code:
    role: customer
    says: What is their phone number and post code?
    size: 11
    examples:
      - What is the address, phone number, and post code?
      - What is the phone number and post code of Pipasha restaurant?
      - Okay, may I have the address, phone number and post code please?
      - What is the address of Backstreet bistro? Phone number and post code?
  good_bye:
    role: customer
    says: Good bye
    size: 10
    examples:
      - Thanks, good bye
  dont_care:
    role: customer
    says: i dont care.
    size: 10
    examples:
      - No, i dont care about the cuisine.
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
      - What about British food?
  what_is_the_phone_number_and_postcode:
    role: customer
    says: What is the phone number and postcode?
    size: 10
    examples:
      - What is the phone number and postcode of Curry Prince?
  no_preference:
    role: customer
    says: I have no preference.
    size: 10
    examples:
      - No preference
      - I have no preference. Can I get the phone number and address of one?
      - I have no preference. can i please have the address and phone number of one of them ?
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
    examples:
      - address and phone number
      - Yes, the address and phone number please.
      - I'd like their address and phone number please.
  can_i_have_the_address_please:
    role: customer
    says: Can I have the address please?
    size: 9
    examples:
      - Thank you. Can I have the address please?
  phone_number:
    role: customer
    says: Do you have a phone number for them?
    size: 9
  thanks_so_much:
    role: customer
    says: Thanks so much!
    size: 8
    examples:
      - Thanks so much. Bye bye.
      - Thank you so much.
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
      - That sounds good. What is their phone number and postcode?
      - That sounds good. What is the address and phone number?
      - Sounds good. What is the phone number?
      - Sounds good. What is the postcode and phone number?
  address_and_phone_number_please_postcode:
    role: customer
    says: Yes, I'd like the address and phone number please.
    size: 8
    examples:
      - Yes, I'd like the address, phone number and postcode please.
  could_you_give_me_the_phone_number:
    role: customer
    says: could you give me the phone number and postcode ?
    size: 8
    examples:
      - Could you give me just the phone number and postcode please?
      - Yes could you give me the phone number for The Nirala?
      - Could you give me the phone number and address of the Nandos in City Center?
      - Could you give me the address and phone number of the one in the north?
  course:
    role: customer
    says: Of course!
    size: 8
  thank_you_for_the_information:
    role: customer
    says: Thank you for the information. Goodbye.
    size: 7
    examples:
      - No, thank you for the information. Goodbye.
      - Okay, thank you for the information.
      - Perfect. Thanks for the information. Goodbye.
      - Thank you for the information. Bye now
      - That's all I'm looking for. Thank you for the information.
  which_part_of_town:
    role: customer
    says: Which part of town it is in ?
    size: 7
  centre_part_of_town:
    role: customer
    says: Please find me a restaurant in the centre part of town.
    size: 7
    examples:
      - Centre part of town.
  want_moderately_priced_restaurant_part_of_town:
    role: customer
    says: I want to find a moderately priced restaurant in the north part of town. What is the phone number?
    size: 7
    examples:
      - I want to find a moderately priced restaurant in the south part of town. What is the phone number and address?
      - I want to find a moderately priced restaurant in the west part of town. What is the address?
      - I want a moderately priced restaurant in the north part of town. What is the address?
      - I want to find a moderately priced restaurant in the south part of town.
      - I want a moderately priced restaurant in the east part of town. What is the phone number?
  looking_for_an_expensive_french_restaurant:
    role: customer
    says: I am looking for an expensive French restaurant in town.
    size: 7
    examples:
      - I am looking for an expensive French restaurant.
      - Is there an expensive French restaurant in town?
  how_about_european_food:
    role: customer
    says: How about European food instead?
    size: 7
    examples:
      - Yes, how about european food instead.
      - How about European food?
      - How about European food in any price range?
  what_is_the_food_type_of_that_restaurant:
    role: customer
    says: what is the food type of that restaurant ?
    size: 7
    examples:
      - sorry what is the food type of that restaurant ?
  address_for_anatolia:
    role: customer
    says: May I have the address for Anatolia?
    size: 7
    examples:
      - May I have the address of Anatolia?
      - address for anatolia please
      - could i have the address for the anatolia?
  may_i_have_the_phone_number:
    role: customer
    says: May I have the phone number?
    size: 7
    examples:
      - May I have the phone number, please?
      - May I have the phone number and postcode?
      - May I have the phone number and address for the south location?
  may_phone_number:
    role: customer
    says: May I have their address and phone number please?
    size: 7
    examples:
      - May I have their address and phone number?
      - Yes, please. May I have their address and phone number?
      - May I have their address please?
      - May I have their phone number, please?
      - Thank you. May I have their phone number?
  phone_number_please:
    role: customer
    says: Phone number please
    size: 7
    examples:
      - Their phone number please.
      - Yes. phone number please
      - Phone number?
  could_i_have_the_address_and_phone_number:
    role: customer
    says: could I have the address and phone number please?
    size: 7
    examples:
      - could i have the phone number please?
      - Could I have the address and phone number for the British restaurant?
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
  european_please:
    role: customer
    says: European, please.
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
      - No, thank you, that does it. Thank you and goodbye!
      - No, that does it. Thank you and goodbye!
  too:
    role: customer
    says: You too!
    size: 6
    examples:
      - Thanks! You too!
  no_any_price_range_is_fine:
    role: customer
    says: No, any price range is fine.
    size: 6
    examples:
      - Any price range is fine.
      - No, any price range is fine. Can you recommend one of the restaurants?
      - No, any price range is fine. I would just like to know the address and price range of one of the restaurants.
  want_an_expensive_restaurant_and_serves_food:
    role: customer
    says: I want an expensive restaurant and serves european food. What is the phone number?
    size: 6
    examples:
      - I want an expensive restaurant and serves danish food.
  looking_for_a_moderately_priced_restaurant:
    role: customer
    says: I'm looking for a moderately priced restaurant.
    size: 6
    examples:
      - Hi. I'm looking for a moderately priced restaurant.
      - I am looking for a moderately priced restaurant.
      - I'm looking for a moderately priced restaurant serving cuban food.
      - I'm looking for a moderately priced Japanese restaurant.
      - I'm looking for a moderately priced polish food restaurant.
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
      - Can i please have the phone number and address ?
      - Great! Can I have their address and phone number?
  address_and_postcode_please:
    role: customer
    says: yes, and the address and postcode please.
    size: 6
    examples:
      - address and postcode please
      - What are the address and postcode, please?
  'no':
    role: customer
    says: No.
    size: 5
  thank_2:
    role: customer
    says: Ok, thank you
    size: 5
    examples:
      - Ok. Thanks.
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
    examples:
      - No, I think that does it. Thank you for the info.
  any_long_as_it_s_moderately_priced_part_of_town:
    role: customer
    says: any type of food will be fine as long as it's moderately priced and in the north part of town.
    size: 5
    examples:
      - any type of food will be fine as long as it is moderately priced and in the west part of town.
      - Any kind of food will be fine as long as it is moderately priced and in the north part of town.
      - I don't have a preference as long as it's moderately priced and in the west part of town.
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
      - How about French type food?
      - French food.
  how_about_an_italian_restaurant:
    role: customer
    says: Ok, how about an Italian restaurant?
    size: 5
    examples:
      - How about an Italian restaurant in the south?
      - How about an Italian restaurant? I will need the phone number and postcode of the restaurant.
  what_is_the_food_type:
    role: customer
    says: What is the food type they serve ?
    size: 5
    examples:
      - what is the food type they are good at ?
  address_phone_number_and_type_of_food:
    role: customer
    says: What is the address, phone number, and type of food?
    size: 5
    examples:
      - What is the address, phone number, and type of food of one of them?
      - I want to know their address, phone number, and type of food, please
      - Can I have the address, phone number, and type of food served by Restaurant Alimentum?
  please_and_the_address:
    role: customer
    says: Yes please. And the address as well.
    size: 5
    examples:
      - Yes, please, and the address and postcode also.
  address_please:
    role: customer
    says: Address, please.
    size: 5
    examples:
      - Just their address, please.
  will_need_their_address:
    role: customer
    says: Yes, I will need their address and phone number.
    size: 5
    examples:
      - Yes, also I will need their address.
      - I need their address and phone number please
  phone_number_address:
    role: customer
    says: Could I have their phone number and address?
    size: 5
    examples:
      - Yes, could I have their phone number?
      - Can I have their phone number?
      - I'd like to have their phone number and address.
  would_like_their_phone_number_please:
    role: customer
    says: Yes, I would like their phone number and postcode, please.
    size: 5
    examples:
      - Yes, I would like their address, phone number and postcode, please.
      - I would like their phone number, please.
      - I would like their phone number and address, please.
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
  what_type_of_food_are_you_looking:
    role: agent
    says: What type of food are you looking for?
    size: 392
  no_restaurants_would:
    role: agent
    says:
      - There are no restaurants matching your request. Would you like a different restaurant?
      - I'm sorry, there are no restaurants matching your request. Would you like to try something else?
      - There are no Caribbean restaurants. Would you like something else?
      - There are no matching records found for that request.
      - There are no restaurants serving vegetarian food.
    size: 265
    examples:
      - There are no restaurants matching your request. Would you like a different one?
      - I'm sorry, there is not restaurants matching your request. Would you like to try something else?
      - There are no Caribbean restaurants in the south of town. Would you like something else?
      - There are no mathcing records found for that request
      - There is not a restaurant matching your request. Would you like a different restaurant?
      - I'm sorry, there are no restaurants serving catalan food in your price range. Would you like to try something else?
      - There are no moderately priced Caribbean restaurants. Would you like something different?
  thompsons_lane_fen_phone_number_is_01223:
    role: agent
    says:
      - Their address is Thompsons Lane Fen Ditton and their phone number is 01223 362525.
      - The Gardenia is located at 2 Rose Crescent City Centre and their phone number is 01223 356354.
    size: 170
    examples:
      - La mimosa serves Mediterranean food. Their phone number is 01223 362525, their address is Thompsons Lane Fen Ditton and their postcode is C.B 5, 8 A.Q.
      - Certainly, The Gardenia is located at 2 Rose Crescent City Centre and can be reached at 01223 356354. May I be of further assistance?
      - There is an expensive restaurant that serves mediterranean food located at Thompsons Lane Fen Ditton. Their phone number is 01223 362525.
      - La Mimosa's address is Thompsons Lane Fen Ditton, phone number 01223362525.
  price_range:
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
      - Cote is a French restaurant in the city centre in the expensive price range.
      - Nandos is cheap restaurant in the south part of town serving Portuguese food. Would you like their phone number?
      - May I recommend Bloomsbury Restaurant which is an International restaurant in the centre and is moderately priced?
      - There are three restaurants in the south part of town that serve Chinese food. What price range would you like?
      - Does the price range matter?
      - Cote is a French restaurant in the centre part of town, and it is in the expensive price range. Is that price range okay for you?
      - Nandos is a nice restaurant in the South part of town. It is in the cheap price range and serves Portuguese food.
  g4_cambridge_leisure_park_clifton_way:
    role: agent
    says:
      - restaurant Alimentum is located at 152 - 154 Hills Road and the phone number is 01223 413000.
      - pizza hut cherry hinton is at G4 Cambridge Leisure Park Clifton Way Cherry Hinton and phone number is 01223 323737.
      - Their address is G4 Cambridge Leisure Park Clifton Way Cherry Hinton.
    size: 59
    examples:
      - 152 - 154 Hills Road
      - Pizza hut cherry hinton is at G4 Cambridge Leisure Park Clifton Way Cherry Hinton and its number is 01223 323737.
      - They serve Italian food. The address is G4 Cambridge Leisure Park Clifton Way Cherry Hinton.
      - They serve modern European food and are located at 152 - 154 Hills Road. Their number is 01223 413000.
      - Pizza Hut cherry hinton is at G4 Cambridge Leisure Park Clifton Way Cherry Hinton with phone number 01223 323737
      - restaurant alimentum is a moderately price restaurant in the south area of town. their phone number is 01223 413000 and their address is 152 - 154 Hills Road.
      - The address for pizza hut cherry hinton is G4 Cambridge Leisure Park Clifton Way Cherry Hinton and the phone number is 01223 323737
  golden_wok_191_histon_road_chesterton:
    role: agent
    says:
      - The Golden Wok is located at 191 Histon Road Chesterton. Is there anything else I can help you with today?
      - golden wok is in the north area, its phone number is 01223 350688. Their address is 191 Histon Road Chesterton
      - golden wok's phone number is 01223 350688
    size: 45
    examples:
      - The golden wok is located at 191 histon road chesterton
      - their phone number is 01223 350688 and their address is 191 Histon Road Chesterton
      - The Golden Wok's phone number is 01223 350688. Is there anything else I can help you with?
      - The Golden Wok's phone number is 01223 350688 and they are located at 191 Histon Road Chesterton. Is there anything else I can help you with today?
      - The address for Golden Wok is 191 Histon Road Chesterton and the phone number is 01223 350688.
      - golden wok is located at 191 histon road chesterton and its phone number is 01223350688. Is there anything else I can help you with?
      - The golden wok is located at 191 Histon Road Chesterton and their phone number is 01223 350688. May I help you with anything else?
      - The Golden Wok is located at 191 histon road Chesterton. It's phone number is 01223350688.
  anything_else_i_can_help:
    role: agent
    says: The phone number is 01223 244955. Is there anything else I can help you with?
    size: 41
    examples:
      - the phone number is 01223 244955, Is there anything I can help you with?
      - Is there anything else I can help you with?
      - Certainly. The address for Rajmahal is 7 Barnwell Road Fen Ditton and their phone number is 01223 244955. Is there anything else I can help you with today?
      - Is there anything else I can help you with today?
      - Their phone number is 01223 277977. Is there anything else I can help you with?
  restaurant:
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
      - There are multiple gastropub restaurants. What area are you looking for?
  phone_number_road:
    role: agent
    says:
      - The phone number for meghna is 01223 727410 and they are located at 205 Victoria Road Chesterton. Can I help you with anything else today?
      - prezzo's address is 21 - 24 Northampton Road, their phone number is 01799 521260.
      - Saint Johns Chop House is a British restaurant located at 21 - 24 Northampton Street.
    size: 34
    examples:
      - The phone number for Meghna is 01223 727410 and is located at 205 Victoria Road Chesterton
      - Their phone number is 01799 521260 and their address is 21 - 24 Northampton Road.
      - saint johns chop house phone number is 01223 353110 and is located at 21 - 24 Northampton Street
      - meghna is located at 205 Victoria Road Chesterton. Can I help you with anything else?
      - Thier address is 21 - 24 Northampton Road and phone number is 01799 521260
      - The phone number for meghna is 01223 727410 and they are located at 205 Victoria Road Chesterton. The postcode is C.B 4, 3 L.F.
      - Prezzo is an Italian restaurant in the west of town, and is in the moderate price range. The address is 21 - 24 Northampton Road and the phone number is 01799 521260.
      - Okay, Meghna's phone number is 01223 727410 and they are located at 205 Victoria Road Chesterton. Is there anything else I can do for you?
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
  south_part_of_town_and_is_in_the_moderate_price:
    role: agent
    says:
      - Pizza hut cherry hinton is in the south part of town and in the moderate price range. Would you like their location?
      - There is restaurant alimentum which is a modern european restaurant located in the south part of town and is in the moderate price range.
      - 'There are two restaurants: Pizza Hut Cherry Hinton and Restaurant Alimentum.'
    size: 30
    examples:
      - Pizza Hut Cherry Hinton is in the south part of town and in the moderate price range.
      - Restaurant Alimentum serves modern European food and is located in the south part of town and is in the moderate price range.
      - I have two restaurants. They are Pizza Hut Cherry Hinton and Restaurant Alimentum.
      - the pizza hut cherry hinton is moderately priced and in the south part of town. Would you like their location?
      - Restaurant Alimentum is also located in the south part of town and is in the moderate price range.
      - pizza hut cherry hinton is located in the south part of town and is in the moderate price range. Would you like more information for them?
      - Pizza Hut Cherry Hinton is an Italian restaurant, it is on the south part of town, and it is in the moderate price range. Would you like the address and phone number?
  phone_number_is_01223_566388:
    role: agent
    says:
      - Their number is 01223 311911. Will that be all today?
      - The phone number is 01223 566388.
    size: 29
    examples:
      - Their phone number is 01223 566388.
      - The phone number is 01223 566388 and the postcode is CB58JJ.
      - The phone number for Curry Prince is 01223 566388.
  re_welcome_enjoy:
    role: agent
    says:
      - Thank you and have a great day!
      - You're welcome, enjoy your food.
    size: 28
    examples:
      - you're welcome, enjoy!
      - You're welcome. Enjoy your meal!
  da_vinci_pizzeria_20_milton_road:
    role: agent
    says:
      - da vinci pizzeria is located at 20 milton road chesterton and the phone number is 01223 351707.
      - Da Vinci Pizzeria is in the north part of town. The address is 20 Milton Road Chesterton.
    size: 25
    examples:
      - Da Vinci Pizzeria is at 20 Milton Road Chesterton, and their phone number is 01223 351707.
      - da vinci pizzeria is in the north part of town their address is 20 Milton Road Chesterton.
      - How about Da Vinci Pizzeria? It is located at 20 Milton Road Chesterton and the phone number is 01223 351707.
      - The address of Da Vinci Pizzeria is 20 Milton Road Chesterton.
      - da vinci pizzeria is located at 20 Milton Road Chesterton and their phone number is 01223 351707. May I help you with anything else?
      - Da Vinci Pizzeria is a cheap Italian restaurant in the north. It's address is 20 Milton Road, Chesterton.
      - The address for Da Vinci Pizzeria is 20 Milton Road Chesterton and the phone number is 01223 351707.
      - da vinci pizzeria is located at 20 Milton Road Chesterton and their phone number is 01223 351707. Can I help you with anything else today?
  phone_number_is_01223_302010:
    role: agent
    says:
      - Their phone number is 01223 302010.
      - Their number is 01223 400170. Is there anything else I can do for you?
    size: 25
    examples:
      - cotto's phone number is 01223 302010.
      - Is there anything else I can do for you?
  nandos_address_phone_number_is_01223_327908:
    role: agent
    says:
      - Nandos is located in the south area. Address is Cambridge Leisure Park Clifton Way and phone number is 01223 327908.
      - The address is 3-34 Saint Andrews Street, and the phone number is 01223 327908. Do you need anything else?
    size: 21
    examples:
      - Nandos' address is Cambridge Leisure Park Clifton Way and their phone number is 01223 327908.
      - Nandos is a portuguese restaurant in the south part of town. Their address is Cambridge Leisure Park Clifton Way and their phone number is 01223 327908
      - Nandos is a cheap Portuguese restaurant in the south area. The phone number is 01223 327908 and the address is Cambridge Leisure Park Clifton Way
      - nandos is a portuguese restaurant in the cheap price range located in the south part of town. The address is cambridge leisure park clifton way and the phone number is 01223 327908
      - Nandos is located on the south side at Cambridge Leisure Park Clifton Way and the phone number is 01223 327908.
      - Nandos's address is Cambridge Leisure Park Clifton Way and the phone number is 01223 327908. Is there anything else I can help you with?
  city_24_green_phone_number_is_01223:
    role: agent
    says:
      - Bangkok City is located in 24 Green Street City Centre and their phone number is 01223 354382.
      - Sala Thong is an expensive restaurant located at 35 Newnham Road Newnham. Their number is 01223 323178. Is there anything else I can help you with?
    size: 21
    examples:
      - bangkok city's address is 24 Green Street City Centre and their phone number is 01223 354382
      - Sala thong is an expensive restaurant located at 35 Newnham Road Newnham. The phone number is 01223 323178.
      - Bangkok City is at 24 Green street city and phone number is 01223 354382.
      - Sala Thong is located at 35 Newnham Road Newnham and their phone number is 01223 323178. Is there anything else I can do for you today?
      - The address is 24 Green Street City Centre, and the phone number is 01223 354382.
      - Sala Thong is quite expensive. The address is 35 Newnham Road Newnham and phone number is 01223 323178. Can I help you with anything else?
      - Sure, bangkok city is located at 24 green street city centre and its phone number is 01223 354382. Is there anything else I can help you with?
      - Bangkok City is at 24 Green Street City Centre, and the phone number is 01223 354382. Can I help you with anything else?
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
  da_vinci_pizzeria_cheap_price_range:
    role: agent
    says: Da vinci pizzeria serves Italian food in the cheap price range and is in the North part of town.
    size: 20
    examples:
      - Da vinci pizzeria serves Italian food in the cheap price range and it is in the North part of town.
      - Da vinci pizzeria serves italian food, is in the north part of town and is in the cheap price range.
      - da vinci pizzeria serves italian food in the cheap price range and in the centre of town, is there anything else i can help you with?
      - Da vinci pizzeria serves is in the north part of town and in the cheap price range. Would you like their location?
      - Da vinci pizzeria is located in the north part of town and in the cheap price range.
      - Da Vinci pizzeria is in the north part of town and in the cheap price range. Would you like their location?
      - da vinci pizzeria is in the north part of town and in the cheap price range. Their phone number is 01223 351707
  bangkok_city_serves_thai_food_in_the_centre:
    role: agent
    says: bangkok city serves thai food in the centre of town.
    size: 20
    examples:
      - Bangkok city serves Thai food in the centre of town. Would you like their phone number or address?
      - Bangkok city serves Thai food and is in the expensive price range.
      - Bangkok City serves Thai food in the centre of town. Would you like an additional information regarding this restaurant?
  postcode:
    role: agent
    says: The postcode is C.B. 1 7 D.Y
    size: 20
    examples:
      - Their postcode is C.B. 1 7 D.Y
      - The phone number is 01223 327908 and the postcode is C.B 1, 7 D.Y
      - The postcode is C.B 1, 7 D.Y and the phone number is 01223 412430
      - The postcode is C B 1 7 D Y and the phone number is 01223 400170.
      - The phone number is 01223 412430. The postcode is C.B 1, 7 D.Y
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
      - Curry prince is moderately priced and located at 451 Newmarket Road Fen Ditton 01223 566388.
  thanh_binh_is_a_vietnamese_west_of_town:
    role: agent
    says:
      - Thanh Binh is a Vietnamese restaurant in the west of town, and is in the cheap price range.
      - Thanh Binh serves Vietnamese food and is located in the west part of town. Would you like more info on it?
    size: 20
    examples:
      - Thanh Binh is a Vietnamese restaurant in the west of town and is in the cheap price range. The phone number is 01223 362456.
      - Yes thanh binh serves vietnamese food and it is in the west part of town can i help you with anything else?
      - Thanh binh is a vietnamese restaurant in the west part of town. Would you like their location?
      - Thanh Binh is a good vietnamese restaurant in the cheap price range
      - Thanh binh is located in the west part of town and is in the cheap price range. Would you like their information?
      - Thanh Binh is a Vietnamese restaurant, it is in the cheap price range, and it is on the west side of town. Would you like the address and phone number?
      - Thanh binh is a nice restaurant that serves Vietnamese food and is in the cheap price range.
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
      - Saigon city serves Asian oriental food as is in the north part of town.
      - Saigon city serves Asian oriental food, is in the north part of town and in the expensive price range.
  address_is_14_16_bridge_street_phone:
    role: agent
    says: The address is 14 - 16 Bridge Street, the postcode is CB21UF, and the phone number is 01223 464630.
    size: 19
    examples:
      - Their phone number is 01223 464630, their address is 14 -16 Bridge Street and their postcode is C.B 2, 1 U.F.
      - Their address is 14 -16 Bridge Street in the Centre area. Their phone number is 01223 464630. Can I help with anything else?
  thank_you_for_using_the_cambridge_system_good:
    role: agent
    says: Thank you for using the Cambridge restaurant system. Good bye.
    size: 18
    examples:
      - Thank you for using Cambridge restaurant system. Good bye.
      - Thank you for using the system. Good bye.
  restaurant_bar_2g_cambridge_leisure_park:
    role: agent
    says: Chiquito restaurant bar is located at 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton and their phone number is 01223 400170.
    size: 18
    examples:
      - Chiquito restaurant bar is at 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton and their phone number is 01223 400170.
      - Chiquito Restaurant Bar is located at 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton. The phone number is 01223 400170.
      - chiquito restaurant bar is located at 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton and can be reached at 01223 400170.
      - The address for the Mexican restaurant chiquito restaurant bar is 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton and their phone number is 01223 400170.
      - Ciquito Restaurant Bar is at 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton. The phone number is 01223 400170.
      - Chiquito restaurant bar is in the south part of town. It's address is 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton, and it's phone number is 01223 400170.
      - Chiquito restaurant bar is located at 2G Cambridge leisure park cherry hinton road cherry hinton. Its phone number is 01223 400170 and the postcode is CB17DY. Is there anything else I can help with?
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
      - Yes, Little Seoul is a Korean restaurant in the expensive price range.
      - Little Seoul is an expensive restaurant in the Centre area. Would you like the address?
      - Little Seoul is a korean restaurant in the centre of town. Would you like their phone number?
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
      - The address for the vietnamese restaurant Thanh Binh is 17 Magdalene Street City Centre and their phone number is 01223 362456.
      - thanh binh is located at 17 Magdalene Street City Centre and phone number is 01223 362456.
      - The address is 17 Magdalene Street City Centre.
      - Yes, the restaurant name is Thanh Binh, the phone number is 01223 362456. The address is 17 Magdalene Street City Centre
  grafton_hotel_619_newmarket_road_fen:
    role: agent
    says: Grafton Hotel 619 Newmarket road Fen Ditton. The phone number is 01223 241387.
    size: 15
    examples:
      - Grafton Hotel 619 Newmarket Road Fen Ditton
      - Their address is Grafton Hotel 619 Newmarket Road Fen Ditton
      - grafton hotel restaurant is located at grafton hotel 619 newmarket road fen ditton and the phone number is 01223 241387. Is there anything else I can help you with?
      - The Grafton Hotel restaurant serves British food. It is located at Grafton Hotel 619 Newmarket Road Fen Ditton, and it's phone number is 01223 241387.
      - grafton hotel restaurant is an expensive british restaurant in the east part of town. Their address is Grafton Hotel 619 Newmarket road Fen Ditton and their phone number is 01223 241387
      - The address of the Grafton Hotel Restaurant is Grafton Hotel 619 Newmarket Road Fen Ditton.
      - grafton hotel restaurant's address is 619 Newmarket Road Fen Ditton their phone number is 01223 241387 and it is listed in the expensive price range
  located_in_the_centre_part_of_town:
    role: agent
    says: it is located in the centre part of town
    size: 14
    examples:
      - It is in the centre part of town.
      - La tasca is located in the Centre part of town.
      - There are several cheap restaurants located in the centre part of town.
  restaurant_two_serves_french_food_and_is_located:
    role: agent
    says: Restaurant Two Two serves French food, and is located in the north part of town.
    size: 14
    examples:
      - Restaurant Two Two serves French food. Would you like the location information?
      - Restaurant two two is a nice place that serves French food in the expensive price range and is in the North part of town.
  mediterranean_restaurants_in_the_centre_of_town:
    role: agent
    says:
      - La mimosa is an expensive mediterranean restaurant in the centre part of town. Would you like their location?
      - There are three Mediterranean restaurants in the centre of town. Would you prefer an expensive or a cheap restaurant?
    size: 14
    examples:
      - la mimosa is a nice Mediterranean restaurant in the centre.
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
      - Yes, yu garden is in the east part of town.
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
      - Yes there are three restaurants serving Turkish food in the center of town in the moderate and expensive price range. Which price range would you prefer?
  phone_number_is_01223_368786_may_i_help:
    role: agent
    says: Their phone number is 01223 368786. May I help you with anything else?
    size: 13
  no_jamaican_restaurants_would_you_care:
    role: agent
    says: There are no jamaican restaurants, would you care for another type of food?
    size: 12
  cow_pizza_kitchen_and_bar_centre_number:
    role: agent
    says: the cow pizza kitchen and bar is a moderately priced gastropub in the centre of town. It's located on Corn Exchange Street, and the phone number is 01223 308871.
    size: 12
    examples:
      - The Cow Pizza Kitchen and Bar is a moderately priced gastropub in the centre area. Would you like their address and phone number?
      - The Cow Pizza Kitchen and Bar is located in the city centre on Corn Exchange Street and the number there is 01223 308871. How else may I help you?
      - The cow pizza kitchen and bar serves gastropub food, is located in the centre part of town and is in the moderate price range. Their phone number is 01223 308871. The address is Corn Exchange Street and the postcode is C.B 2, 3QF
      - The phone number for the cow pizza kitchen and bar is 01223 308871 and they are located at the Corn Exchange Street. Can I help you with anything else?
  anatolia_is_located_at_30_bridge_street_city:
    role: agent
    says: Anatolia is located at 30 bridge street city centre. Is there anything else I can help you with?
    size: 12
    examples:
      - Anatolia is located at 30 Bridge Street City Centre.
      - Anatolia is located at 30 Bridge Street City Centre, phone number is 01223 362372
      - the anatolia is located at 30 Bridge Street City Centre. Is there any other information you need?
      - Anatolia is in the moderate price range and is located at 30 Bridge Street City Centre.
      - anatolia is a turkish restaurant in the moderate price range and in the centre. It is located at 30 bridge street city centre and its phone number is 01223 362372. Is there anything else I can help you with?
  postcode_2:
    role: agent
    says: Their postcode is C.B 2, 1 U.J.
    size: 11
    examples:
      - The postcode is C.B 2, 1 U.J.
      - The postcode is Anatolia is C.B 2, 1 U.J.
      - The postcode of the nirala is C.B 2, 1 U.J.
      - The postcode of grafton hotel restaurant is C.B 2, 1 U.J.
  529_newmarket_road_fen_01223_248882:
    role: agent
    says: Their address is 529 Newmarket Road Fen Ditton, their phone number is 01223 248882 and their postcode is C.B 5, 8 P.A.
    size: 11
    examples:
      - The address is 529 Newmarket Road Fen Ditton, the postcode is C.B 5, 8 P.A and the phone number is 01223 248882.
      - Yu Garden is a Chinese restaurant in the east part of town. Their address is 529 Newmarket Road Fen Ditton, phone number 01223 248882 and postcode C.B 5, 8 P.A.
      - 01223 248882, and the postcode is C.B 5, 8 P A
      - Phone is 01223 248882, address and postcode are 529 Newmarket Road Fen Ditton C.B 5, 8 P.A
      - Yu Garden is at 529 Newmarket Road Fen Ditton, postcode C.B 5, 8 P.A. The phone number is 01223 248882.
      - Yu Garden is located at 529 Newmarket Road Fen Ditton and their number is 01223 248882. Also, their postcode is C.B 5, 8 P.A. Is there anything else I can help you with?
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
      - The Nirala is moderately priced restaurant in the north of town as well.
  frankie_and_bennys_italian_south_part_of_town:
    role: agent
    says: Frankie and Bennys is an expensive Italian restaurant in the south part of town. Would you like their address?
    size: 10
    examples:
      - Frankie and Bennys is an expensive Italian restaurant in the south part of town.
      - frankie and bennys is an italian restaurant in the south part of town. Would you like their location?
      - Frankie and Bennys is an Italian restaurant in the south part of town and is in the expensive price range.
      - frankie and bennys is in the south part of town.
      - Frankie and Bennys is an expensive Italian eatery in the south part of town. Would you like any additional information about this restaurant?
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
      - nandos city centre serves portuguese food. They are in the centre of town and are in the cheap price range.
  welcome_good_bye:
    role: agent
    says: You're very welcome. Good bye.
    size: 9
    examples:
      - You're very welcome.
      - You are very welcome. Good bye.
  sorry_there_is_no_restaurant_serving_fusion_food:
    role: agent
    says: I am sorry, there is no restaurant serving fusion food in the moderate price range. Would you like any other type of food or different price range?
    size: 9
  two_they_are_da_vinci_pizzeria_and_royal_spice:
    role: agent
    says: I have found two. They are Da Vinci pizzeria and Royal Spice.
    size: 9
    examples:
      - The two restaurants are Da Vinci Pizzeria and Royal Spice.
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
      - frankie and bennys address is Cambridge Leisure Park Clifton Way Cherry Hinton. Their phone number is 01223 412430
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
  specific_looking:
    role: agent
    says: Is there a specific price range you are looking for?
    size: 7
    examples:
      - Ok. Is there a specific restaurant you are looking for?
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
  ali_baba_is_a_lebanese_restaurant_centre_town:
    role: agent
    says: Ali baba is a lebanese restaurant in the moderate price range in the Centre part of town.
    size: 7
    examples:
      - There is a Lebanese restaurant in the centre of town called Ali Baba. Would you like their address?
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
  address_is_cambridge_leisure_park_clifton_way_2:
    role: agent
    says: Nandos's address is Cambridge Leisure Park Clifton Way C.B 1, 7 D.Y
    size: 6
    examples:
      - The address is Cambridge Leisure Park Clifton Way, C.B 1, 7 D.Y.
      - Nandos address is Cambridge Leisure Park Clifton Way and thier post code is C.B 1, 7 D.Y
      - Post code is C.B 1, 7 D.Y , phone number is 01223 323737, and address is G4 Cambridge Leisure Park Clifton Way Cherry Hinton.
      - Pizza hut cherry hinton is located at G4 Cambridge Leisure Park Clifton Way Cherry Hinton, postcode C.B 1, 7 D.Y.
  yu_garden_s_address_is_529_newmarket_road:
    role: agent
    says: Yu Garden's address is 529 Newmarket Road Fen Ditton. Is there anything else I can help you with today?
    size: 6
  phone_number_for_the_lucky_star_is_01223_244277:
    role: agent
    says: The phone number for The Lucky Star is 01223 244277. May I help you with anything else?
    size: 5
    examples:
      - The phone number for the Lucky Star is 01223 244277. Is there anything I can help you with?
      - The phone number of The Lucky Star is 01223 244277.
  address_is_quayside_off_bridge_street:
    role: agent
    says: their address is Quayside Off Bridge Street and their phone number is 01223 307030
    size: 5
