# star-hotel: compiled by cuecard from build/star_hotel.jsonl (635 interactions, 3860 turns).
# 5 topics (rated, closing, opening, category, door), 149 customer acts, 86 agent acts, 392 rules.
# Below: the topics (what moves the state to each: its triggers and words), the rules (those without a
# topic, then each topic's), and the acts (what each says, its size, examples).
# `cuecard show FILE` prints the rules as a table; `cuecard show FILE --action ACT` one act.
cuecard: 1
name: star-hotel
description: Compiled by cuecard from build/star_hotel.jsonl.
compiled:
  corpus: build/star_hotel.jsonl
  corpus_sha256: ef7df1bc6a936813a3c22ff9f36f85e52073da0d31f40139dad0d185bc2d4149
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
    interactions: 635
    turns: 3860
    customer_acts: 154
    agent_acts: 98
    customer_clustered: 0.9145
    agent_clustered: 0.9963
    topics: 5
    rules: 392
matcher:
  threshold: 0.2
  keyword_weight: 0.5
  prune: 0.2
  word_threshold: 0.25
topics:
  rated:
    actions:
      - goodbye
      - sorry_i_don_t_quite_understand_what_you_mean
      - old_town_inn_has_an_average_rating
      - shadyside_inn_has_an_average_rating
      - hyatt_hotel_rating
      - hilton_hotel_has_an_average_rating
      - thanks_for_your_help
      - what_s_it_s_rating
      - thanks_goodbye_no
      - hilton_hotel_part_of_town
      - can_shadyside_inn_in_the_north_now
      - what_about_the_one
      - rating_hotel_part_of_town
      - what_can_you_tell_me_about_east
      - rating_of_the_hilton_hotel_in_the_south_part
      - partner_is_not_a_fan_of_the_franchise_can
      - no_that_s_all_i_needed
      - moderate_price_range
      - rating_of_old_town_inn_near_the_south
      - hi_what_is_the_rating_center
      - what_is_the_rating_for_hyatt_hotel_near
      - what_about_the_shadyside_inn_part_of_town
      - remembered_west_is_a_bit_noisy_can_you_check
      - hotel_is_south
      - what_is_the_rating_inn_in_the_west_part_of_town
      - hilton_hotel_near_the_east_part_of_town
      - want_to_know_the_rating
      - actually_my_wife_hates_old_town_inns
      - heard_the_west_part_of_town_is_quite_trendy
      - what_about_hear_that_part_is_very_trendy
      - would_like_to_request_a_rating_for_the_hyatt
      - partner_actually_doesn_t_like_hilton_what_about
      - hyatt_hotel_in_the_west_rating
      - shadyside_inn_in_the_east_part_of_town
      - remembered_that_the_west_part_of_town_is_pretty
      - can_you_get_the_rating_town_near_part
    triggers:
      - goodbye
      - old_town_inn_has_an_average_rating
      - sorry_i_don_t_quite_understand_what_you_mean
      - shadyside_inn_has_an_average_rating
      - hilton_hotel_has_an_average_rating
      - hyatt_hotel_rating
      - hotel_is_south
      - moderate_price_range
      - hyatt_hotel_in_the_west_rating
  closing:
    actions:
      - ve_successfully_completed_this_hotel_booking
      - thank_you_and_goodbye
      - alright_the_old_town_inn_ticks_all
      - sorry_but_your_booking_request_failed
      - sorry_but_there_is_no_room_available
      - can_i_book_this_room
      - alright_the_hilton_hotel_ticks_all_of_your_boxes
      - sorry_but_there_is_no_room_available_dates
      - sorry_but_there_is_no_room_available_requested
      - sorry_i_don_t_quite_understand_what
      - unfortunately_there_are_no_hotels_that_match
      - actually_it_was_an_old_town_in_in_a_different
      - thanks_goodbye
      - thank_2
      - please
      - thank
      - thanks_anyway
      - would_like_two_beds_please
      - may_23rd
      - sorry_but_there_is_no_room_available_at_the_old
      - starting_on_may_6th_to_the_29th
      - alright_the_shadyside_inn_ticks_all
      - would_like_to_request_extra_towels_please
      - 'no'
      - sure_it_s_mark
      - would_love_to_have_a_balcony_please
      - ben_you_know_what_i_just_remembered_my_friend
      - great_travel_blog_that_i_rely
      - now_i_just_got_a_text_from_my_partner_saying
      - ve_changed_my_mind_and_want_to_stay
      - would_like_to_change_my_reservation_to_9th_26th
      - don_t_really_want_to_go_to_london_brother
      - want_to_stay_at_the_hilton_instead
      - no_omg_i_just_got_a_text_the_wedding_in_london
      - can_we_try_old_town_inn_instead
      - wait_i_just_remembered_a_friend_recommended
      - alright_i_read_on_a_blog_that_the_hilton_hotel
      - would_like_to_change_that_to_the_old_town_inn
      - actually_i_need_to_change_it_to_the_11th_22nd
      - actually_i_change_my_mind_i_want_to_stay
      - may_14th_to_17th
      - changed_my_mind_get_me_hilton_hotel
      - actually_my_friend_recommended_instead
      - may_30th
      - appreciate
      - thanks
      - available_would_you_like_me_to_book
      - available_then_should_i_book
      - can_i_help_you_with_anything_else
      - good_bye
    triggers:
      - now_i_just_got_a_text_from_my_partner_saying
      - no_omg_i_just_got_a_text_the_wedding_in_london
      - thanks_anyway
      - thanks_goodbye
      - please
      - don_t_really_want_to_go_to_london_brother
      - can_we_try_old_town_inn_instead
      - actually_it_was_an_old_town_in_in_a_different
      - thank_you_and_goodbye
      - ve_successfully_completed_this_hotel_booking
      - sorry_but_your_booking_request_failed
      - sorry_but_there_is_no_room_available_at_the_old
      - alright_the_old_town_inn_ticks_all
      - sorry_but_there_is_no_room_available
      - can_i_book_this_room
      - alright_the_hilton_hotel_ticks_all_of_your_boxes
      - alright_the_shadyside_inn_ticks_all
      - sorry_but_there_is_no_room_available_dates
      - sorry_but_there_is_no_room_available_requested
      - available_would_you_like_me_to_book
      - sorry_i_don_t_quite_understand_what
      - unfortunately_there_are_no_hotels_that_match
      - request_has_been_submitted_successfully_a_member
      - request_has_been_submitted_successfully_a_member_450
      - can_i_help_you_with_anything_else
      - available_then_should_i_book
      - request_has_been_submitted_successfully_a_member_301
      - good_bye
  opening:
    actions:
      - may_i_have_your_name
      - when_are_you_arriving
      - hello_how_can_i_help
      - what_hotel_would_you_like_to_stay
      - when_will_you_be_leaving_again
      - any_special_requests
      - found_located_west_it_is_in_the_expensive_price
      - any_particular_location_you_would_like_to_stay
      - any_requests
      - hello
      - name_is_john
      - hi
      - need_reservation
      - book_a_room_at_at_old_town_inn_from_may
      - room
      - name_is_john_i_want_a_reservation_at_hilton
      - hello_can_you_help_hotel
      - hi_can_you_help_me_reserve_a_room
      - reserve_a_room_at_hyatt_hotel_from_may_4th
      - dope_blog_and_it_said_to_check_out
      - hello_my_name_is_angela_and_i_would_like_to_make
      - want_a_room_at_the_hilton
      - hey_i_need_a_rating_for_a_hotel_please
      - hi_find_a_moderate_hotel_with_a_rating_higher
      - may_5th_actually_a_friend_recommended
      - what_is_your_name
      - any_other_requests
      - any_customer_requests
      - can_i_have_your_name_please
      - start_and_end_dates
      - found_inn_located_south_it_is_in_the_moderate
      - hotel_is_called
    triggers:
      - hello
      - need_reservation
      - want_a_room_at_the_hilton
      - hello_can_you_help_hotel
      - hey_i_need_a_rating_for_a_hotel_please
      - may_i_have_your_name
      - hello_how_can_i_help
      - when_are_you_arriving
      - what_hotel_would_you_like_to_stay
      - when_will_you_be_leaving_again
      - any_special_requests
      - any_particular_location_you_would_like_to_stay
      - found_located_west_it_is_in_the_expensive_price
      - can_i_have_your_name_please
      - any_requests
      - any_customer_requests
      - start_and_end_dates
      - any_other_requests
      - found_inn_located_south_it_is_in_the_moderate
      - what_is_your_name
      - hotel_is_called
  category:
    actions:
      - found_located_north_price_category
      - found_inn_located_north_it_is_in_the_expensive
      - found_inn_located_south_it_is_in_the_cheap_price
      - found_inn_located_west_it_is_in_the_cheap_price
      - found_inn_located_north_it_is_in_the_cheap_price
      - thank_3
      - great_thanks_for_your_help
    triggers:
      - found_located_north_price_category
      - found_inn_located_north_it_is_in_the_expensive
      - found_inn_located_west_it_is_in_the_cheap_price
      - found_inn_located_south_it_is_in_the_cheap_price
      - found_inn_located_north_it_is_in_the_cheap_price
  door:
    actions:
      - what_hotel_are_you_currently_staying
      - what_time_would_you_like_us_to_provide
      - could_i_get_your_name_please
      - right_please_let_us_know_your_request_now
      - sorry_to_inform_you_that_your_request_could_not
      - request_has_been_submitted_successfully_a_member_450
      - request_has_been_submitted_successfully_a_member
      - could_you_provide_your_room_number_please
      - request_has_been_submitted_successfully_a_member_483
      - request_has_been_submitted_successfully_a_member_301
      - need_to_make_a_service_request
      - hilton_in_room_301
      - medium_rare_steak_and_glass_of_red_wine
      - need_it_fixed_immediately
      - would_like_to_make_a_service_request
      - need_more_towels
      - name_is_angela_and_i_am_staying_in_room_351
      - shadyside_inn_359
      - staying_in_room_450_at_old_town_inn
      - pm_please
      - order_a_cheeseburger_fries_and_two_beers
      - staying_in_room_483
      - old_town_inn_room
      - request_has_been_submitted_successfully_a_member_359
      - unfortunately_there_are_no_services_available
    triggers:
      - medium_rare_steak_and_glass_of_red_wine
      - would_like_to_make_a_service_request
      - what_hotel_are_you_currently_staying
      - what_time_would_you_like_us_to_provide
      - could_i_get_your_name_please
      - right_please_let_us_know_your_request_now
      - sorry_to_inform_you_that_your_request_could_not
      - could_you_provide_your_room_number_please
      - request_has_been_submitted_successfully_a_member_483
      - request_has_been_submitted_successfully_a_member_359
      - unfortunately_there_are_no_services_available
rules:
  # whatever the topic
  - rule: IF customer thank THEN say thank_you_and_goodbye
    support: 63
    probability: 0.4809
    alternatives: {goodbye: 0.3511}
    source: compiled
    evidence: [star-7#7, star-39#4, star-75#7]
  - rule: IF customer thank, after any_other_requests THEN say sorry_but_there_is_no_room_available_requested
    support: 7
    probability: 0.276
    alternatives: {thank_you_and_goodbye: 0.2541, goodbye: 0.1854, may_i_have_your_name: 0.1069}
    source: compiled
    evidence: [star-399#2, star-413#2]
  - rule: IF customer thank, after any_requests THEN say alright_the_hilton_hotel_ticks_all_of_your_boxes
    support: 12
    probability: 0.5478
    alternatives: {thank_you_and_goodbye: 0.1751, goodbye: 0.1278}
    source: compiled
    evidence: [star-461#3, star-4131#3]
  - rule: IF customer thank, after hilton_hotel_has_an_average_rating THEN say goodbye
    support: 61
    probability: 0.7753
    alternatives: {anything_else_that_i_can: 0.1151}
    source: compiled
    evidence: [star-597#7, star-1236#7]
  - rule: IF customer thank, after would_you_like_to_search_for_any_more_hotels THEN say goodbye
    support: 51
    probability: 0.967
    source: compiled
    evidence: [star-690#8, star-1871#4, star-2684#8]
  - rule: IF customer thank, after goodbye THEN say goodbye
    support: 46
    probability: 0.7463
    alternatives: {anything_else_that_i_can: 0.1165}
    source: compiled
    evidence: [star-840#8, star-2203#9, star-3989#8]
  - rule: IF customer thank, after any_customer_requests THEN say alright_the_shadyside_inn_ticks_all
    support: 11
    probability: 0.4464
    alternatives: {thank_you_and_goodbye: 0.2144, goodbye: 0.1565, sorry_but_there_is_no_room_available_at_the_old: 0.1021}
    source: compiled
    evidence: [star-1234#2]
  - rule: IF customer room THEN say may_i_have_your_name
    support: 97
    probability: 0.6258
    source: compiled
    evidence: [star-86#1, star-122#0, star-127#1]
  - rule: IF customer room, after shadyside_inn_has_an_average_rating THEN say anything_else_that_i_can
    support: 26
    probability: 0.3726
    alternatives: {goodbye: 0.1146, would_you_like_to_search_for_any_more_hotels: 0.1033}
    source: compiled
    evidence: [star-754#5, star-1552#7]
  - rule: IF customer room, after any_requests THEN say alright_the_old_town_inn_ticks_all
    support: 21
    probability: 0.5959
    alternatives: {may_i_have_your_name: 0.1582, sorry_but_there_is_no_room_available_at_the_old: 0.1507}
    source: compiled
    evidence: [star-1769#3]
  - rule: IF customer hello THEN say hello_how_can_i_help
    support: 139
    probability: 0.8968
    source: compiled
    evidence: [star-7#0, star-35#0, star-68#0]
  - rule: IF customer don_t_really_want_to_go_to_london_brother THEN say anything_else_that_i_can
    support: 30
    probability: 0.2128
    alternatives: {ve_successfully_completed_this_hotel_booking: 0.1915, thank_you_and_goodbye: 0.1773, sorry_but_your_booking_request_failed: 0.1135}
    source: compiled
    evidence: [star-584#5, star-587#6, star-594#6]
  - rule: IF customer don_t_really_want_to_go_to_london_brother, after sorry_but_there_is_no_room_available_requested THEN say thank_you_and_goodbye
    support: 37
    probability: 0.3529
    alternatives: {anything_else_that_i_can: 0.2324, sorry_i_don_t_quite_understand_what: 0.1073}
    source: compiled
    evidence: [star-587#6, star-958#6, star-1136#6]
  - rule: IF customer don_t_really_want_to_go_to_london_brother, after when_are_you_arriving THEN say alright_the_hilton_hotel_ticks_all_of_your_boxes
    support: 29
    probability: 0.3793
    alternatives: {when_are_you_arriving: 0.1578, sorry_but_there_is_no_room_available_at_the_old: 0.1453}
    source: compiled
    evidence: [star-594#6, star-1400#6, star-2828#4]
  - rule: IF customer don_t_really_want_to_go_to_london_brother, after alright_the_old_town_inn_ticks_all THEN say ve_successfully_completed_this_hotel_booking
    support: 45
    probability: 0.4958
    alternatives: {sorry_but_your_booking_request_failed: 0.3958}
    source: compiled
    evidence: [star-663#6, star-734#6, star-2040#6]
  - rule: IF customer don_t_really_want_to_go_to_london_brother, after ve_successfully_completed_this_hotel_booking THEN say thank_you_and_goodbye
    support: 71
    probability: 0.4476
    alternatives: {anything_else_that_i_can: 0.2271, ve_successfully_completed_this_hotel_booking: 0.115}
    source: compiled
    evidence: [star-716#6, star-859#6, star-978#6]
  - rule: IF customer don_t_really_want_to_go_to_london_brother, after found_located_center_price_category THEN say would_you_like_to_search_for_any_more_hotels
    support: 10
    probability: 0.4213
    alternatives: {anything_else_that_i_can: 0.1829}
    source: compiled
    evidence: [star-855#5, star-3756#5]
  - rule: IF customer don_t_really_want_to_go_to_london_brother, after alright_the_shadyside_inn_ticks_all THEN say ve_successfully_completed_this_hotel_booking
    support: 46
    probability: 0.5159
    alternatives: {sorry_but_your_booking_request_failed: 0.2607}
    source: compiled
    evidence: [star-925#6, star-1247#6, star-2473#6]
  - rule: IF customer don_t_really_want_to_go_to_london_brother, after alright_the_hilton_hotel_ticks_all_of_your_boxes THEN say ve_successfully_completed_this_hotel_booking
    support: 42
    probability: 0.5021
    alternatives: {sorry_but_your_booking_request_failed: 0.2796, alright_the_hilton_hotel_ticks_all_of_your_boxes: 0.1479}
    source: compiled
    evidence: [star-971#6, star-1289#6, star-2082#6]
  - rule: IF customer don_t_really_want_to_go_to_london_brother, after sorry_but_your_booking_request_failed THEN say thank_you_and_goodbye
    support: 52
    probability: 0.356
    alternatives: {sorry_but_your_booking_request_failed: 0.2031, anything_else_that_i_can: 0.1283, ve_successfully_completed_this_hotel_booking: 0.1146}
    source: compiled
    evidence: [star-1021#6, star-1891#6, star-3876#6]
  - rule: IF customer don_t_really_want_to_go_to_london_brother, after can_i_book_this_room THEN say ve_successfully_completed_this_hotel_booking
    support: 40
    probability: 0.4394
    alternatives: {sorry_but_your_booking_request_failed: 0.2831}
    source: compiled
    evidence: [star-1153#6, star-1196#6, star-1859#6]
  - rule: IF customer don_t_really_want_to_go_to_london_brother, after any_requests THEN say can_i_book_this_room
    support: 18
    probability: 0.4479
    alternatives: {sorry_but_your_booking_request_failed: 0.2235, sorry_but_there_is_no_room_available_at_the_old: 0.1087}
    source: compiled
    evidence: [star-1343#6]
  - rule: IF customer rating_hotel_part_of_town THEN say hyatt_hotel_rating
    support: 96
    probability: 0.7059
    alternatives: {found_located_center_price_category: 0.1912, found_located_north_price_category: 0.1029}
    source: compiled
    evidence: [star-626#4, star-650#3, star-652#6]
  - rule: IF customer rating_hotel_part_of_town, after shadyside_inn_has_an_average_rating THEN say shadyside_inn_has_an_average_rating
    support: 135
    probability: 0.8466
    source: compiled
    evidence: [star-650#3, star-698#4, star-711#4]
  - rule: IF customer rating_hotel_part_of_town, after anything_else_that_i_can THEN say shadyside_inn_has_an_average_rating
    support: 152
    probability: 0.7527
    alternatives: {found_hotel_located_center: 0.1729}
    source: compiled
    evidence: [star-699#2, star-699#6, star-711#6]
  - rule: IF customer rating_hotel_part_of_town, after can_narrow_the_search_down_by_name_of_the_hotel THEN say found_hotel_located_east_it_is_in_the_moderate
    support: 36
    probability: 0.5715
    alternatives: {hilton_hotel_has_an_average_rating: 0.3178}
    source: compiled
    evidence: [star-739#6, star-1126#1, star-1438#1]
  - rule: IF customer rating_hotel_part_of_town, after old_town_inn_has_an_average_rating THEN say old_town_inn_has_an_average_rating
    support: 153
    probability: 0.8761
    source: compiled
    evidence: [star-836#2, star-879#4, star-897#3]
  - rule: IF customer rating_hotel_part_of_town, after found_located_center_price_category THEN say found_hotel_located_east_it_is_in_the_expensive
    support: 37
    probability: 0.4382
    alternatives: {old_town_inn_has_an_average_rating: 0.264, found_located_north_price_category: 0.1897}
    source: compiled
    evidence: [star-855#4, star-1271#3, star-2993#3]
  - rule: IF customer rating_hotel_part_of_town, after found_hotel_located_west_it_is_in_the_moderate THEN say found_inn_located_west_it_is_in_the_cheap_price
    support: 14
    probability: 0.5195
    alternatives: {found_located_center_price_category: 0.3072, old_town_inn_has_an_average_rating: 0.1047}
    source: compiled
    evidence: [star-1150#4, star-1236#2, star-4040#2]
  - rule: IF customer rating_hotel_part_of_town, after found_located_north_price_category THEN say found_inn_located_north_it_is_in_the_expensive
    support: 17
    probability: 0.4393
    alternatives: {hyatt_hotel_rating: 0.2585, found_hotel_located_center: 0.2488}
    source: compiled
    evidence: [star-1271#4, star-2074#4, star-2472#3]
  - rule: IF customer rating_hotel_part_of_town, after hello_how_can_i_help THEN say hilton_hotel_has_an_average_rating
    support: 114
    probability: 0.7969
    alternatives: {found_located_center_price_category: 0.1072}
    source: compiled
    evidence: [star-1994#7, star-3389#1, star-4278#1]
  - rule: IF customer rating_hotel_part_of_town, after goodbye THEN say shadyside_inn_has_an_average_rating
    support: 103
    probability: 0.8577
    alternatives: {wait: 0.1041}
    source: compiled
    evidence: [star-2044#6, star-2782#6]
  - rule: IF customer thanks_for_your_help THEN say goodbye
    support: 61
    probability: 0.4621
    alternatives: {anything_else_that_i_can: 0.2955, thank_you_and_goodbye: 0.1894}
    source: compiled
    evidence: [star-70#5, star-86#6, star-129#4]
  - rule: IF customer thanks_for_your_help, after request_has_been_submitted_successfully_a_member_450 THEN say thank_you_and_goodbye
    support: 29
    probability: 0.6292
    alternatives: {anything_else_that_i_can: 0.2978}
    source: compiled
    evidence: [star-70#5, star-2901#7]
  - rule: IF customer thanks_for_your_help, after sorry_but_there_is_no_room_available THEN say anything_else_that_i_can
    support: 61
    probability: 0.6295
    alternatives: {thank_you_and_goodbye: 0.3119}
    source: compiled
    evidence: [star-86#6, star-190#5, star-1526#6]
  - rule: IF customer thanks_for_your_help, after sorry_but_there_is_no_room_available_at_the_old THEN say anything_else_that_i_can
    support: 61
    probability: 0.6715
    alternatives: {thank_you_and_goodbye: 0.2493}
    source: compiled
    evidence: [star-129#4, star-3129#2]
  - rule: IF customer thanks_for_your_help, after request_has_been_submitted_successfully_a_member_301 THEN say thank_you_and_goodbye
    support: 28
    probability: 0.6516
    alternatives: {anything_else_that_i_can: 0.2628}
    source: compiled
    evidence: [star-166#5, star-535#6]
  - rule: IF customer thanks_for_your_help, after sorry_but_your_booking_request_failed THEN say thank_you_and_goodbye
    support: 49
    probability: 0.641
    alternatives: {anything_else_that_i_can: 0.3077}
    source: compiled
    evidence: [star-430#7, star-663#7, star-971#8]
  - rule: IF customer thanks_for_your_help, after ve_successfully_completed_this_hotel_booking THEN say thank_you_and_goodbye
    support: 71
    probability: 0.6501
    alternatives: {anything_else_that_i_can: 0.2392}
    source: compiled
    evidence: [star-594#8, star-927#7, star-1153#7]
  - rule: IF customer thanks_for_your_help, after sorry_but_there_is_no_room_available_dates THEN say anything_else_that_i_can
    support: 54
    probability: 0.6128
    alternatives: {thank_you_and_goodbye: 0.2173}
    source: compiled
    evidence: [star-958#2, star-2049#4, star-2728#3]
  - rule: IF customer thanks_for_your_help, after sorry_but_there_is_no_room_available_requested THEN say anything_else_that_i_can
    support: 52
    probability: 0.496
    alternatives: {thank_you_and_goodbye: 0.3861}
    source: compiled
    evidence: [star-1026#6, star-1234#7, star-4050#2]
  - rule: IF customer thanks THEN say anything_else_that_i_can
    support: 55
    probability: 0.5851
    alternatives: {would_you_like_to_search_for_any_more_hotels: 0.1064}
    source: compiled
    evidence: [star-127#7, star-266#4, star-288#5]
  - rule: IF customer thanks, after ve_successfully_completed_this_hotel_booking THEN say thank_you_and_goodbye
    support: 58
    probability: 0.5294
    alternatives: {anything_else_that_i_can: 0.3598}
    source: compiled
    evidence: [star-127#7, star-1308#6, star-2508#7]
  - rule: IF customer please THEN say ve_successfully_completed_this_hotel_booking
    support: 51
    probability: 0.4857
    alternatives: {sorry_but_your_booking_request_failed: 0.2762}
    source: compiled
    evidence: [star-70#4, star-75#3, star-122#5]
  - rule: IF customer please, after what_time_would_you_like_us_to_provide THEN say request_has_been_submitted_successfully_a_member
    support: 20
    probability: 0.8633
    source: compiled
    evidence: [star-70#4, star-535#5, star-2635#3]
  - rule: IF customer please, after anything_else_that_i_can THEN say hyatt_hotel_rating
    support: 77
    probability: 0.284
    alternatives: {ve_successfully_completed_this_hotel_booking: 0.2532, sorry_but_your_booking_request_failed: 0.2326}
    source: compiled
    evidence: [star-1375#6, star-1996#1]
  - rule: IF customer please, after any_special_requests THEN say alright_the_old_town_inn_ticks_all
    support: 10
    probability: 0.4102
    alternatives: {sorry_but_there_is_no_room_available_at_the_old: 0.2315, ve_successfully_completed_this_hotel_booking: 0.1523}
    source: compiled
    evidence: [star-2279#3, star-2828#6]
  - rule: IF customer great_travel_blog_that_i_rely THEN say anything_else_that_i_can
    support: 18
    probability: 0.2222
    alternatives: {can_i_book_this_room: 0.1852, sorry_but_your_booking_request_failed: 0.1111}
    source: compiled
    evidence: [star-583#5, star-587#4, star-651#4]
  - rule: IF customer great_travel_blog_that_i_rely, after can_i_book_this_room THEN say can_i_book_this_room
    support: 29
    probability: 0.2445
    alternatives: {ve_successfully_completed_this_hotel_booking: 0.2063, sorry_but_your_booking_request_failed: 0.1403, sorry_i_don_t_quite_understand_what: 0.1356}
    source: compiled
    evidence: [star-583#5, star-716#4, star-1108#4]
  - rule: IF customer great_travel_blog_that_i_rely, after alright_the_hilton_hotel_ticks_all_of_your_boxes THEN say sorry_but_your_booking_request_failed
    support: 20
    probability: 0.3033
    alternatives: {available_would_you_like_me_to_book: 0.2087, anything_else_that_i_can: 0.1465, ve_successfully_completed_this_hotel_booking: 0.1379}
    source: compiled
    evidence: [star-587#4, star-958#4, star-971#4]
  - rule: IF customer great_travel_blog_that_i_rely, after ve_successfully_completed_this_hotel_booking THEN say ve_successfully_completed_this_hotel_booking
    support: 20
    probability: 0.2543
    alternatives: {sorry_i_don_t_quite_understand_what: 0.1751, anything_else_that_i_can: 0.1569}
    source: compiled
    evidence: [star-651#4, star-1021#4, star-1147#4]
  - rule: IF customer great_travel_blog_that_i_rely, after alright_the_old_town_inn_ticks_all THEN say ve_successfully_completed_this_hotel_booking
    support: 29
    probability: 0.24
    alternatives: {sorry_but_your_booking_request_failed: 0.206, alright_the_old_town_inn_ticks_all: 0.1308, anything_else_that_i_can: 0.1207}
    source: compiled
    evidence: [star-663#4, star-1800#4, star-2064#4]
  - rule: IF customer great_travel_blog_that_i_rely, after alright_the_shadyside_inn_ticks_all THEN say sorry_but_your_booking_request_failed
    support: 18
    probability: 0.3084
    alternatives: {alright_the_shadyside_inn_ticks_all: 0.276, ve_successfully_completed_this_hotel_booking: 0.1482}
    source: compiled
    evidence: [star-772#4, star-965#4, star-1277#4]
  - rule: IF customer great_travel_blog_that_i_rely, after what_hotel_would_you_like_to_stay THEN say when_are_you_arriving
    support: 28
    probability: 0.457
    alternatives: {alright_the_old_town_inn_ticks_all: 0.1509}
    source: compiled
    evidence: [star-989#4, star-1418#4]
  - rule: IF customer great_travel_blog_that_i_rely, after when_are_you_arriving THEN say when_will_you_be_leaving_again
    support: 27
    probability: 0.3725
    alternatives: {alright_the_old_town_inn_ticks_all: 0.1653}
    source: compiled
    evidence: [star-3142#4, star-3876#4, star-4778#4]
  - rule: IF customer now_i_just_got_a_text_from_my_partner_saying THEN say can_i_book_this_room
    support: 34
    probability: 0.3617
    alternatives: {sorry_but_there_is_no_room_available: 0.3511, ve_successfully_completed_this_hotel_booking: 0.1383}
    source: compiled
    evidence: [star-583#4, star-583#6, star-641#4]
  - rule: IF customer now_i_just_got_a_text_from_my_partner_saying, after can_i_book_this_room THEN say sorry_but_there_is_no_room_available
    support: 42
    probability: 0.424
    alternatives: {alright_the_hilton_hotel_ticks_all_of_your_boxes: 0.2884, ve_successfully_completed_this_hotel_booking: 0.1437, sorry_but_your_booking_request_failed: 0.1217}
    source: compiled
    evidence: [star-583#6, star-787#3, star-1153#5]
  - rule: IF customer now_i_just_got_a_text_from_my_partner_saying, after alright_the_hilton_hotel_ticks_all_of_your_boxes THEN say alright_the_shadyside_inn_ticks_all
    support: 48
    probability: 0.4178
    alternatives: {ve_successfully_completed_this_hotel_booking: 0.2626, sorry_but_there_is_no_room_available_dates: 0.2213}
    source: compiled
    evidence: [star-641#4, star-791#3, star-1277#3]
  - rule: IF customer now_i_just_got_a_text_from_my_partner_saying, after anything_else_that_i_can THEN say sorry_but_there_is_no_room_available
    support: 47
    probability: 0.3779
    alternatives: {alright_the_hilton_hotel_ticks_all_of_your_boxes: 0.3183, ve_successfully_completed_this_hotel_booking: 0.136}
    source: compiled
    evidence: [star-651#5, star-859#5, star-958#5]
  - rule: IF customer now_i_just_got_a_text_from_my_partner_saying, after ve_successfully_completed_this_hotel_booking THEN say ve_successfully_completed_this_hotel_booking
    support: 25
    probability: 0.3876
    alternatives: {sorry_but_there_is_no_room_available_at_the_old: 0.2905, alright_the_old_town_inn_ticks_all: 0.1325, sorry_but_your_booking_request_failed: 0.1042}
    source: compiled
    evidence: [star-716#5, star-859#3, star-978#4]
  - rule: IF customer now_i_just_got_a_text_from_my_partner_saying, after sorry_but_your_booking_request_failed THEN say sorry_but_there_is_no_room_available_dates
    support: 41
    probability: 0.358
    alternatives: {alright_the_shadyside_inn_ticks_all: 0.2526, ve_successfully_completed_this_hotel_booking: 0.1626}
    source: compiled
    evidence: [star-965#5, star-1247#5, star-1486#3]
  - rule: IF customer now_i_just_got_a_text_from_my_partner_saying, after when_are_you_arriving THEN say when_will_you_be_leaving_again
    support: 28
    probability: 0.3765
    alternatives: {alright_the_hilton_hotel_ticks_all_of_your_boxes: 0.3299, sorry_but_there_is_no_room_available_at_the_old: 0.215}
    source: compiled
    evidence: [star-1343#4, star-1418#5, star-3030#4]
  - rule: IF customer now_i_just_got_a_text_from_my_partner_saying, after sorry_but_there_is_no_room_available_at_the_old THEN say alright_the_hilton_hotel_ticks_all_of_your_boxes
    support: 48
    probability: 0.5933
    alternatives: {sorry_but_there_is_no_room_available_at_the_old: 0.2954}
    source: compiled
    evidence: [star-2040#5, star-3812#3]
  - rule: IF customer now_i_just_got_a_text_from_my_partner_saying, after any_special_requests THEN say sorry_but_there_is_no_room_available_at_the_old
    support: 44
    probability: 0.5405
    alternatives: {alright_the_shadyside_inn_ticks_all: 0.431}
    source: compiled
    evidence: [star-2984#4, star-4628#3]
  - rule: IF customer now_i_just_got_a_text_from_my_partner_saying, after any_other_requests THEN say sorry_but_there_is_no_room_available_at_the_old
    support: 37
    probability: 0.5708
    alternatives: {hilton_is_available_for_those_dates: 0.2623, alright_the_old_town_inn_ticks_all: 0.1242}
    source: compiled
    evidence: [star-3546#3]
  - rule: IF customer thank_2 THEN say thank_you_and_goodbye
    support: 37
    probability: 0.3627
    alternatives: {anything_else_that_i_can: 0.2451, goodbye: 0.1961}
    source: compiled
    evidence: [star-68#4, star-78#5, star-160#5]
  - rule: IF customer thank_2, after hyatt_hotel_rating THEN say goodbye
    support: 37
    probability: 0.6067
    alternatives: {anything_else_that_i_can: 0.2403}
    source: compiled
    evidence: [star-1303#7, star-1983#7, star-1994#1]
  - rule: IF customer thank_2, after old_town_inn_has_an_average_rating THEN say anything_else_that_i_can
    support: 51
    probability: 0.5054
    alternatives: {goodbye: 0.3645}
    source: compiled
    evidence: [star-1362#1, star-1874#1, star-1964#1]
  - rule: IF customer thank_2, after shadyside_inn_has_an_average_rating THEN say goodbye
    support: 38
    probability: 0.5606
    alternatives: {anything_else_that_i_can: 0.3163}
    source: compiled
    evidence: [star-1362#7, star-2803#7]
  - rule: IF customer thank_2, after hilton_hotel_has_an_average_rating THEN say goodbye
    support: 35
    probability: 0.4887
    alternatives: {anything_else_that_i_can: 0.3752}
    source: compiled
    evidence: [star-1994#8, star-4387#7]
  - rule: IF customer thank_2, after found_hotel_located_north_average_rating THEN say anything_else_that_i_can
    support: 26
    probability: 0.4362
    alternatives: {goodbye: 0.286, would_you_like_to_search_for_any_more_hotels: 0.1691}
    source: compiled
    evidence: [star-2369#2, star-4379#7, star-4509#7]
  - rule: IF customer thank_2, after found_hotel_located_east_it_is_in_the_moderate THEN say anything_else_that_i_can
    support: 28
    probability: 0.6405
    alternatives: {would_you_like_to_search_for_any_more_hotels: 0.2251}
    source: compiled
    evidence: [star-3158#7, star-3406#1, star-4343#3]
  - rule: IF customer thank_2, after alright_the_old_town_inn_ticks_all THEN say ve_successfully_completed_this_hotel_booking
    support: 23
    probability: 0.429
    alternatives: {can_i_help_you_with_anything_else: 0.1341, anything_else_that_i_can: 0.1039}
    source: compiled
    evidence: [star-3507#4, star-3572#2, star-4069#3]
  - rule: IF customer need_reservation THEN say may_i_have_your_name
    support: 34
    probability: 0.6415
    alternatives: {what_hotel_would_you_like_to_stay: 0.1132}
    source: compiled
    evidence: [star-75#1, star-78#1, star-115#1]
  - rule: IF customer thanks_anyway THEN say thank_you_and_goodbye
    support: 21
    probability: 0.5122
    alternatives: {anything_else_that_i_can: 0.439}
    source: compiled
    evidence: [star-7#6, star-75#8, star-122#7]
  - rule: IF customer thanks_anyway, after sorry_but_there_is_no_room_available_at_the_old THEN say anything_else_that_i_can
    support: 38
    probability: 0.4994
    alternatives: {thank_you_and_goodbye: 0.4133}
    source: compiled
    evidence: [star-409#2, star-1940#6, star-2674#2]
  - rule: IF customer thanks_anyway, after sorry_but_there_is_no_room_available THEN say anything_else_that_i_can
    support: 38
    probability: 0.525
    alternatives: {thank_you_and_goodbye: 0.3754}
    source: compiled
    evidence: [star-583#7, star-1072#5, star-2150#2]
  - rule: IF customer no THEN say sorry_but_there_is_no_room_available_at_the_old
    support: 11
    probability: 0.2683
    alternatives: {thank_you_and_goodbye: 0.1951, alright_the_shadyside_inn_ticks_all: 0.122, found_hotel_located_south_it_is_in_the_expensive: 0.122}
    source: compiled
    evidence: [star-35#5, star-115#6, star-194#5]
  - rule: IF customer no, after anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 64
    probability: 0.5593
    alternatives: {goodbye: 0.2221}
    source: compiled
    evidence: [star-194#5, star-289#7, star-456#7]
  - rule: IF customer no, after any_other_requests THEN say sorry_but_there_is_no_room_available_requested
    support: 15
    probability: 0.7697
    source: compiled
    evidence: [star-424#2]
  - rule: IF customer what_about_the_old_town_inn THEN say old_town_inn_has_an_average_rating
    support: 16
    probability: 0.4571
    alternatives: {found_inn_located_east_it_is_in_the_moderate: 0.1714, alright_the_old_town_inn_ticks_all: 0.1143}
    source: compiled
    evidence: [star-127#3, star-626#6, star-650#6]
  - rule: IF customer what_about_the_old_town_inn, after anything_else_that_i_can THEN say hyatt_hotel_rating
    support: 89
    probability: 0.644
    alternatives: {found_located_center_price_category: 0.1025}
    source: compiled
    evidence: [star-626#6, star-650#6, star-902#6]
  - rule: IF customer what_about_the_old_town_inn, after any_customer_requests THEN say alright_the_old_town_inn_ticks_all
    support: 9
    probability: 0.5871
    alternatives: {sorry_but_there_is_no_room_available_at_the_old: 0.1461, old_town_inn_has_an_average_rating: 0.1148}
    source: compiled
    evidence: [star-1134#3]
  - rule: IF customer what_about_the_old_town_inn, after would_you_like_to_search_for_any_more_hotels THEN say found_inn_located_center_it_is_in_the_moderate
    support: 17
    probability: 0.3448
    alternatives: {old_town_inn_has_an_average_rating: 0.3403, found_inn_located_north_it_is_in_the_cheap_price: 0.2329}
    source: compiled
    evidence: [star-1471#7, star-2684#6, star-4003#2]
  - rule: IF customer what_about_the_old_town_inn, after sorry_but_there_is_no_room_available_dates THEN say alright_the_old_town_inn_ticks_all
    support: 12
    probability: 0.3929
    alternatives: {anything_else_that_i_can: 0.2666, sorry_but_there_is_no_room_available_at_the_old: 0.1501}
    source: compiled
    evidence: [star-4144#2, star-4178#3]
  - rule: IF customer thanks_goodbye THEN say thank_you_and_goodbye
    support: 39
    probability: 0.75
    alternatives: {anything_else_that_i_can: 0.25}
    source: compiled
    evidence: [star-35#7, star-115#7, star-166#6]
  - rule: IF customer remebered_a_friend_stayed_at_the_old_town_inn THEN say old_town_inn_has_an_average_rating
    support: 9
    probability: 0.75
    alternatives: {found_inn_located_east_it_is_in_the_expensive: 0.25}
    source: compiled
    evidence: [star-1101#6, star-1150#7, star-1764#6]
  - rule: IF customer remebered_a_friend_stayed_at_the_old_town_inn, after goodbye THEN say hilton_hotel_has_an_average_rating
    support: 15
    probability: 0.9113
    source: compiled
    evidence: [star-1101#6, star-1764#6]
  - rule: IF customer what_is_the_rating_inn_in_the_west_part_of_town THEN say shadyside_inn_has_an_average_rating
    support: 13
    probability: 0.52
    alternatives: {found_inn_located_west_it_is_in_the_moderate: 0.24, found_located_west_it_is_in_the_expensive_price: 0.16}
    source: compiled
    evidence: [star-855#2, star-974#4, star-1273#4]
  - rule: IF customer what_is_the_rating_inn_in_the_west_part_of_town, after hyatt_hotel_rating THEN say old_town_inn_has_an_average_rating
    support: 54
    probability: 0.6299
    alternatives: {found_located_center_price_category: 0.1099}
    source: compiled
    evidence: [star-2421#4, star-2519#4]
  - rule: IF customer hilton_hotel_part_of_town THEN say hilton_hotel_has_an_average_rating
    support: 22
    probability: 0.6286
    alternatives: {found_located_center_price_category: 0.3143}
    source: compiled
    evidence: [star-584#2, star-584#6, star-626#1]
  - rule: IF customer hilton_hotel_part_of_town, after can_narrow_the_search_down_by_name_of_the_hotel THEN say found_located_center_price_category
    support: 22
    probability: 0.6658
    alternatives: {old_town_inn_has_an_average_rating: 0.1837, found_located_west_it_is_in_the_expensive_price: 0.1208}
    source: compiled
    evidence: [star-946#2, star-3158#1]
  - rule: IF customer hilton_hotel_part_of_town, after found_located_center_price_category THEN say found_hotel_located_center
    support: 22
    probability: 0.714
    alternatives: {old_town_inn_has_an_average_rating: 0.1937}
    source: compiled
    evidence: [star-1330#4, star-3500#2]
  - rule: IF customer read_in_a_blog_the_west_of_town_is_trendy THEN say hilton_hotel_has_an_average_rating
    support: 9
    probability: 0.5
    alternatives: {found_hotel_located_east_it_is_in_the_expensive: 0.3889, alright_the_hilton_hotel_ticks_all_of_your_boxes: 0.1111}
    source: compiled
    evidence: [star-711#3, star-812#4, star-1134#4]
  - rule: IF customer read_in_a_blog_the_west_of_town_is_trendy, after alright_the_old_town_inn_ticks_all THEN say alright_the_hilton_hotel_ticks_all_of_your_boxes
    support: 14
    probability: 0.4212
    alternatives: {unfortunately_there_are_no_hotels_that_match: 0.1534}
    source: compiled
    evidence: [star-1134#4, star-1153#4]
  - rule: IF customer read_in_a_blog_the_west_of_town_is_trendy, after old_town_inn_has_an_average_rating THEN say old_town_inn_has_an_average_rating
    support: 71
    probability: 0.7145
    source: compiled
    evidence: [star-1301#3, star-3802#3]
  - rule: IF customer read_in_a_blog_the_west_of_town_is_trendy, after hyatt_hotel_rating THEN say hyatt_hotel_rating
    support: 50
    probability: 0.5203
    alternatives: {found_hotel_located_west_it_is_in_the_moderate: 0.2181, hyatt_hotel_in_the_west_rating: 0.1399}
    source: compiled
    evidence: [star-1407#3, star-1416#3, star-2179#3]
  - rule: IF customer no_omg_i_just_got_a_text_the_wedding_in_london THEN say alright_the_hilton_hotel_ticks_all_of_your_boxes
    support: 9
    probability: 0.45
    alternatives: {sorry_but_there_is_no_room_available_requested: 0.4, ve_successfully_completed_this_hotel_booking: 0.15}
    source: compiled
    evidence: [star-594#5, star-975#5, star-1196#5]
  - rule: IF customer no_omg_i_just_got_a_text_the_wedding_in_london, after can_i_book_this_room THEN say sorry_but_there_is_no_room_available
    support: 20
    probability: 0.3368
    alternatives: {can_i_book_this_room: 0.3182, ve_successfully_completed_this_hotel_booking: 0.1734}
    source: compiled
    evidence: [star-1196#5, star-1378#5, star-3812#5]
  - rule: IF customer no_omg_i_just_got_a_text_the_wedding_in_london, after any_customer_requests THEN say alright_the_shadyside_inn_ticks_all
    support: 14
    probability: 0.6755
    alternatives: {sorry_but_there_is_no_room_available_at_the_old: 0.2834}
    source: compiled
    evidence: [star-1451#5]
  - rule: IF customer thank_3 THEN say anything_else_that_i_can
    support: 22
    probability: 0.4889
    alternatives: {would_you_like_to_search_for_any_more_hotels: 0.2, thank_you_and_goodbye: 0.1778, goodbye: 0.1333}
    source: compiled
    evidence: [star-597#5, star-710#7, star-861#4]
  - rule: IF customer thank_3, after ve_successfully_completed_this_hotel_booking THEN say thank_you_and_goodbye
    support: 59
    probability: 0.6604
    alternatives: {anything_else_that_i_can: 0.2669}
    source: compiled
    evidence: [star-1913#4, star-4146#3, star-4530#4]
  - rule: IF customer mark THEN say alright_the_hilton_hotel_ticks_all_of_your_boxes
    support: 7
    probability: 0.25
    alternatives: {what_hotel_are_you_currently_staying: 0.1786, when_are_you_arriving: 0.1786, what_hotel_would_you_like_to_stay: 0.1429}
    source: compiled
    evidence: [star-220#2, star-262#2, star-434#4]
  - rule: IF customer mark, after may_i_have_your_name THEN say when_are_you_arriving
    support: 40
    probability: 0.2519
    alternatives: {alright_the_hilton_hotel_ticks_all_of_your_boxes: 0.2468, what_hotel_would_you_like_to_stay: 0.2168, sorry_but_there_is_no_room_available_at_the_old: 0.1178}
    source: compiled
    evidence: [star-220#2, star-461#2, star-594#2]
  - rule: IF customer mark, after could_i_get_your_name_please THEN say what_hotel_are_you_currently_staying
    support: 14
    probability: 0.5503
    alternatives: {sorry_to_inform_you_that_your_request_could_not: 0.1629, unfortunately_there_are_no_services_available: 0.1003}
    source: compiled
    evidence: [star-262#2, star-434#4, star-544#4]
  - rule: IF customer hi THEN say hello_how_can_i_help
    support: 25
    probability: 1.0
    source: compiled
    evidence: [star-75#0, star-129#0, star-232#0]
  - rule: IF customer would_like_to_request_extra_towels_please THEN say alright_the_shadyside_inn_ticks_all
    support: 8
    probability: 0.5333
    alternatives: {sorry_but_there_is_no_room_available: 0.2667, sorry_but_your_booking_request_failed: 0.2}
    source: compiled
    evidence: [star-194#3, star-232#4, star-456#4]
  - rule: IF customer would_like_to_request_extra_towels_please, after any_requests THEN say alright_the_hilton_hotel_ticks_all_of_your_boxes
    support: 14
    probability: 0.6801
    alternatives: {sorry_but_there_is_no_room_available_at_the_old: 0.1109, available_would_you_like_me_to_book: 0.1006}
    source: compiled
    evidence: [star-456#4, star-2665#2]
  - rule: IF customer would_like_to_request_extra_towels_please, after any_special_requests THEN say alright_the_old_town_inn_ticks_all
    support: 15
    probability: 0.6318
    alternatives: {sorry_but_there_is_no_room_available_at_the_old: 0.3288}
    source: compiled
    evidence: [star-1526#1, star-4345#1]
  - rule: IF customer would_like_to_request_extra_towels_please, after may_i_have_your_name THEN say alright_the_hilton_hotel_ticks_all_of_your_boxes
    support: 50
    probability: 0.5878
    alternatives: {sorry_but_there_is_no_room_available_at_the_old: 0.1953}
    source: compiled
    evidence: [star-1778#1, star-4470#3]
  - rule: IF customer what_about_the_one THEN say old_town_inn_has_an_average_rating
    support: 26
    probability: 0.6667
    alternatives: {found_located_center_price_category: 0.1795}
    source: compiled
    evidence: [star-626#2, star-626#3, star-690#1]
  - rule: IF customer what_about_the_one, after hilton_hotel_has_an_average_rating THEN say hilton_hotel_has_an_average_rating
    support: 80
    probability: 0.8366
    source: compiled
    evidence: [star-626#2, star-626#3, star-1301#5]
  - rule: IF customer what_about_the_one, after shadyside_inn_has_an_average_rating THEN say shadyside_inn_has_an_average_rating
    support: 68
    probability: 0.9114
    source: compiled
    evidence: [star-1186#3, star-1456#3, star-1456#4]
  - rule: IF customer what_about_the_one, after goodbye THEN say hyatt_hotel_rating
    support: 33
    probability: 0.8128
    alternatives: {found_located_west_it_is_in_the_expensive_price: 0.133}
    source: compiled
    evidence: [star-1764#2]
  - rule: IF customer hyatt THEN say when_are_you_arriving
    support: 5
    probability: 0.2941
    alternatives: {sorry_but_there_is_no_room_available: 0.2353, found_located_center_price_category: 0.1765, hyatt_hotel_rating: 0.1765}
    source: compiled
    evidence: [star-190#2, star-430#3, star-539#2]
  - rule: IF customer rating_of_the_hilton_hotel_in_the_south_part THEN say hilton_hotel_has_an_average_rating
    support: 15
    probability: 0.5
    alternatives: {found_hotel_located_south_it_is_in_the_cheap: 0.4333}
    source: compiled
    evidence: [star-652#1, star-652#2, star-699#3]
  - rule: IF customer rating_of_the_hilton_hotel_in_the_south_part, after can_narrow_the_search_down_by_name_of_the_hotel THEN say found_hotel_located_north_average_rating
    support: 22
    probability: 0.8182
    alternatives: {old_town_inn_has_an_average_rating: 0.1088}
    source: compiled
    evidence: [star-652#1, star-2369#1, star-4141#2]
  - rule: IF customer rating_of_the_hilton_hotel_in_the_south_part, after found_hotel_located_south_it_is_in_the_cheap THEN say found_hotel_located_east_it_is_in_the_cheap
    support: 14
    probability: 0.5396
    alternatives: {old_town_inn_has_an_average_rating: 0.1704, found_located_west_it_is_in_the_expensive_price: 0.1597, anything_else_that_i_can: 0.1006}
    source: compiled
    evidence: [star-652#2, star-699#4, star-766#6]
  - rule: IF customer rating_of_the_hilton_hotel_in_the_south_part, after found_hotel_located_north_average_rating THEN say found_hotel_located_south_it_is_in_the_expensive
    support: 15
    probability: 0.6272
    alternatives: {inn_is_in_the_cheap_price_range: 0.1803, old_town_inn_has_an_average_rating: 0.1402}
    source: compiled
    evidence: [star-766#4, star-3500#3]
  - rule: IF customer rating_of_the_hilton_hotel_in_the_south_part, after anything_else_that_i_can THEN say shadyside_inn_has_an_average_rating
    support: 86
    probability: 0.7243
    alternatives: {found_located_center_price_category: 0.2063}
    source: compiled
    evidence: [star-952#2, star-974#6, star-1043#6]
  - rule: IF customer rating_of_the_hilton_hotel_in_the_south_part, after found_hotel_located_center THEN say found_hotel_located_south_it_is_in_the_expensive
    support: 18
    probability: 0.8425
    alternatives: {old_town_inn_has_an_average_rating: 0.121}
    source: compiled
    evidence: [star-3170#2, star-4158#2]
  - rule: IF customer alexis THEN say when_are_you_arriving
    support: 8
    probability: 0.4211
    alternatives: {alright_the_shadyside_inn_ticks_all: 0.2632, sorry_but_there_is_no_room_available_at_the_old: 0.1579, what_hotel_would_you_like_to_stay: 0.1579}
    source: compiled
    evidence: [star-373#1, star-430#2, star-539#3]
  - rule: IF customer ben THEN say what_hotel_would_you_like_to_stay
    support: 6
    probability: 0.25
    alternatives: {can_i_book_this_room: 0.2083, sorry_but_there_is_no_room_available: 0.1667, what_hotel_are_you_currently_staying: 0.1667}
    source: compiled
    evidence: [star-75#2, star-160#1, star-289#2]
  - rule: IF customer ben, after could_i_get_your_name_please THEN say what_hotel_are_you_currently_staying
    support: 12
    probability: 0.7896
    alternatives: {what_time_would_you_like_us_to_provide: 0.1466}
    source: compiled
    evidence: [star-160#1, star-289#2, star-1777#1]
  - rule: IF customer john THEN say what_hotel_would_you_like_to_stay
    support: 6
    probability: 0.3158
    alternatives: {alright_the_hilton_hotel_ticks_all_of_your_boxes: 0.2105, sorry_but_there_is_no_room_available_dates: 0.2105, when_are_you_arriving: 0.1579}
    source: compiled
    evidence: [star-7#2, star-83#2, star-194#2]
  - rule: IF customer would_like_to_change_my_reservation_to_9th_26th THEN say sorry_but_there_is_no_room_available_dates
    support: 13
    probability: 0.619
    alternatives: {alright_the_old_town_inn_ticks_all: 0.2381, ve_successfully_completed_this_hotel_booking: 0.1429}
    source: compiled
    evidence: [star-78#4, star-587#5, star-589#5]
  - rule: IF customer would_like_to_change_my_reservation_to_9th_26th, after ve_successfully_completed_this_hotel_booking THEN say alright_the_old_town_inn_ticks_all
    support: 10
    probability: 0.2662
    alternatives: {ve_successfully_completed_this_hotel_booking: 0.2449, sorry_but_there_is_no_room_available_at_the_old: 0.2192, anything_else_i_can_help: 0.1179}
    source: compiled
    evidence: [star-3558#5, star-4526#5]
  - rule: IF customer alright_i_read_on_a_blog_that_the_hilton_hotel THEN say alright_the_hilton_hotel_ticks_all_of_your_boxes
    support: 7
    probability: 0.4118
    alternatives: {sorry_but_there_is_no_room_available_requested: 0.2941, ve_successfully_completed_this_hotel_booking: 0.1765, old_town_inn_has_an_average_rating: 0.1176}
    source: compiled
    evidence: [star-651#3, star-958#3, star-971#3]
  - rule: IF customer alright_i_read_on_a_blog_that_the_hilton_hotel, after sorry_but_there_is_no_room_available_dates THEN say sorry_but_there_is_no_room_available_requested
    support: 15
    probability: 0.4844
    alternatives: {alright_the_old_town_inn_ticks_all: 0.3565}
    source: compiled
    evidence: [star-2874#3, star-3682#4]
  - rule: IF customer sounds_good THEN say anything_else_that_i_can
    support: 12
    probability: 0.6
    alternatives: {would_you_like_to_search_for_any_more_hotels: 0.3, goodbye: 0.1}
    source: compiled
    evidence: [star-86#0, star-419#2, star-760#1]
  - rule: IF customer sounds_good, after found_located_north_price_category THEN say would_you_like_to_search_for_any_more_hotels
    support: 10
    probability: 0.5664
    alternatives: {anything_else_that_i_can: 0.2479}
    source: compiled
    evidence: [star-760#1, star-1096#5, star-4854#3]
  - rule: IF customer can_you_also_search_for_the_shadyside_inn THEN say shadyside_inn_has_an_average_rating
    support: 5
    probability: 0.7143
    alternatives: {found_inn_located_west_it_is_in_the_cheap_price: 0.2857}
    source: compiled
    evidence: [star-650#2, star-698#0, star-961#6]
  - rule: IF customer shadyside_inn THEN say anything_else_that_i_can
    support: 3
    probability: 0.1765
    alternatives: {sorry_but_there_is_no_room_available_dates: 0.1765, what_time_would_you_like_us_to_provide: 0.1765, could_i_get_your_name_please: 0.1176}
    source: compiled
    evidence: [star-35#2, star-115#4, star-122#2]
  - rule: IF customer shadyside_inn, after when_are_you_arriving THEN say when_will_you_be_leaving_again
    support: 27
    probability: 0.7143
    alternatives: {any_special_requests: 0.114}
    source: compiled
    evidence: [star-115#4, star-4589#4]
  - rule: IF customer shadyside_inn, after goodbye THEN say shadyside_inn_has_an_average_rating
    support: 9
    probability: 0.5338
    alternatives: {anything_else_that_i_can: 0.148}
    source: compiled
    evidence: [star-1874#6]
  - rule: IF customer shadyside_inn, after what_time_would_you_like_us_to_provide THEN say request_has_been_submitted_successfully_a_member_301
    support: 18
    probability: 0.5699
    alternatives: {what_time_would_you_like_us_to_provide: 0.1914, could_i_get_your_name_please: 0.1287}
    source: compiled
    evidence: [star-2014#4, star-3921#6, star-3946#5]
  - rule: IF customer would_love_to_have_a_balcony_please THEN say can_i_book_this_room
    support: 9
    probability: 0.5625
    alternatives:
      sorry_but_there_is_no_room_available_at_the_old: 0.1875
      sorry_but_your_booking_request_failed: 0.125
      'yes': 0.125
    source: compiled
    evidence: [star-220#5, star-373#5, star-409#1]
  - rule: IF customer would_love_to_have_a_balcony_please, after any_other_requests THEN say sorry_but_there_is_no_room_available_at_the_old
    support: 7
    probability: 0.5701
    alternatives: {alright_the_old_town_inn_ticks_all: 0.3347}
    source: compiled
    evidence: [star-409#1]
  - rule: IF customer would_love_to_have_a_balcony_please, after any_requests THEN say alright_the_old_town_inn_ticks_all
    support: 16
    probability: 0.6604
    alternatives: {available_would_you_like_me_to_book: 0.1844}
    source: compiled
    evidence: [star-989#6, star-3952#2]
  - rule: IF customer would_love_to_have_a_balcony_please, after any_customer_requests THEN say alright_the_shadyside_inn_ticks_all
    support: 14
    probability: 0.7251
    alternatives: {any_special_requests: 0.1255, sorry_but_there_is_no_room_available_at_the_old: 0.124}
    source: compiled
    evidence: [star-1032#2]
  - rule: IF customer angela THEN say sorry_but_there_is_no_room_available
    support: 5
    probability: 0.2941
    alternatives: {what_hotel_would_you_like_to_stay: 0.2353, alright_the_shadyside_inn_ticks_all: 0.1765, when_are_you_arriving: 0.1765}
    source: compiled
    evidence: [star-115#2, star-166#3, star-459#2]
  - rule: IF customer angela, after may_i_have_your_name THEN say what_hotel_would_you_like_to_stay
    support: 33
    probability: 0.27
    alternatives: {sorry_but_there_is_no_room_available: 0.2276, when_are_you_arriving: 0.1875, alright_the_shadyside_inn_ticks_all: 0.1426}
    source: compiled
    evidence: [star-115#2, star-459#2, star-927#2]
  - rule: IF customer ben_you_know_what_i_just_remembered_my_friend THEN say alright_the_hilton_hotel_ticks_all_of_your_boxes
    support: 6
    probability: 0.5455
    alternatives: {sorry_but_there_is_no_room_available_dates: 0.4545}
    source: compiled
    evidence: [star-430#5, star-641#3, star-1234#1]
  - rule: IF customer ben_you_know_what_i_just_remembered_my_friend, after may_i_have_your_name THEN say sorry_but_there_is_no_room_available_requested
    support: 40
    probability: 0.4433
    alternatives: {can_i_book_this_room: 0.3919, any_customer_requests: 0.1131}
    source: compiled
    evidence: [star-1234#1, star-2874#2, star-3655#1]
  - rule: IF customer ben_you_know_what_i_just_remembered_my_friend, after sorry_but_there_is_no_room_available_at_the_old THEN say alright_the_shadyside_inn_ticks_all
    support: 20
    probability: 0.5934
    alternatives: {sorry_but_there_is_no_room_available_at_the_old: 0.2563}
    source: compiled
    evidence: [star-1401#1, star-3842#2]
  - rule: IF customer hilton_hotel THEN say sorry_but_there_is_no_room_available_requested
    support: 5
    probability: 0.3125
    alternatives: {when_are_you_arriving: 0.3125, alright_the_hilton_hotel_ticks_all_of_your_boxes: 0.1875, hilton_hotel_has_an_average_rating: 0.1875}
    source: compiled
    evidence: [star-487#4, star-663#0, star-772#2]
  - rule: IF customer hilton_hotel, after what_hotel_would_you_like_to_stay THEN say when_are_you_arriving
    support: 28
    probability: 0.5928
    alternatives: {start_and_end_dates: 0.1188}
    source: compiled
    evidence: [star-812#2, star-1090#3, star-1135#2]
  - rule: IF customer partner_is_not_a_fan_of_the_franchise_can THEN say old_town_inn_has_an_average_rating
    support: 16
    probability: 0.4848
    alternatives: {found_hotel_located_south_it_is_in_the_cheap: 0.2424, found_inn_located_west_it_is_in_the_cheap_price: 0.1515}
    source: compiled
    evidence: [star-652#4, star-760#5, star-766#5]
  - rule: IF customer partner_is_not_a_fan_of_the_franchise_can, after found_hotel_located_south_it_is_in_the_expensive THEN say found_hotel_located_south_it_is_in_the_cheap
    support: 9
    probability: 0.4858
    alternatives: {found_located_north_price_category: 0.2103, old_town_inn_has_an_average_rating: 0.1358, found_located_west_it_is_in_the_expensive_price: 0.1047}
    source: compiled
    evidence: [star-766#5, star-3500#4]
  - rule: IF customer partner_is_not_a_fan_of_the_franchise_can, after hilton_hotel_has_an_average_rating THEN say hyatt_hotel_rating
    support: 69
    probability: 0.8487
    source: compiled
    evidence: [star-840#4, star-961#4, star-1101#4]
  - rule: IF customer partner_is_not_a_fan_of_the_franchise_can, after old_town_inn_has_an_average_rating THEN say hilton_hotel_has_an_average_rating
    support: 77
    probability: 0.7683
    alternatives: {found_hotel_located_center: 0.1157}
    source: compiled
    evidence: [star-1808#4, star-1874#4, star-2565#1]
  - rule: IF customer partner_is_not_a_fan_of_the_franchise_can, after can_narrow_the_search_down_by_name_of_the_hotel THEN say found_hotel_located_east_it_is_in_the_cheap
    support: 19
    probability: 0.6586
    alternatives: {old_town_inn_has_an_average_rating: 0.1793}
    source: compiled
    evidence: [star-4166#5]
  - rule: IF customer hilton_in_the_east THEN say hilton_hotel_has_an_average_rating
    support: 16
    probability: 0.6957
    alternatives: {found_hotel_located_east_it_is_in_the_moderate: 0.3043}
    source: compiled
    evidence: [star-640#2, star-740#3, star-740#6]
  - rule: IF customer hilton_in_the_east, after can_narrow_the_search_down_by_name_of_the_hotel THEN say found_hotel_located_east_it_is_in_the_cheap
    support: 18
    probability: 0.7261
    alternatives: {old_town_inn_has_an_average_rating: 0.2282}
    source: compiled
    evidence: [star-946#6]
  - rule: IF customer actually_my_friend_recommended_instead THEN say sorry_but_there_is_no_room_available_dates
    support: 11
    probability: 0.3793
    alternatives: {alright_the_old_town_inn_ticks_all: 0.1724, any_special_requests: 0.1724, when_are_you_arriving: 0.1379}
    source: compiled
    evidence: [star-675#3, star-965#1, star-971#2]
  - rule: IF customer actually_my_friend_recommended_instead, after when_are_you_arriving THEN say when_will_you_be_leaving_again
    support: 27
    probability: 0.2821
    alternatives: {any_special_requests: 0.2793, when_are_you_arriving: 0.1774, sorry_but_there_is_no_room_available_dates: 0.1393}
    source: compiled
    evidence: [star-965#1, star-1093#1, star-2414#2]
  - rule: IF customer actually_my_friend_recommended_instead, after alright_the_hilton_hotel_ticks_all_of_your_boxes THEN say sorry_but_there_is_no_room_available
    support: 21
    probability: 0.469
    alternatives: {alright_the_old_town_inn_ticks_all: 0.281, sorry_but_your_booking_request_failed: 0.1222, ve_successfully_completed_this_hotel_booking: 0.1059}
    source: compiled
    evidence: [star-1892#1, star-1982#2, star-4716#2]
  - rule: IF customer actually_my_friend_recommended_instead, after sorry_but_there_is_no_room_available_dates THEN say sorry_but_there_is_no_room_available_requested
    support: 21
    probability: 0.6047
    alternatives: {alright_the_old_town_inn_ticks_all: 0.1694}
    source: compiled
    evidence: [star-2945#2, star-3982#1]
  - rule: IF customer hi_what_is_the_rating_center THEN say old_town_inn_has_an_average_rating
    support: 15
    probability: 0.8333
    alternatives: {found_located_center_price_category: 0.1667}
    source: compiled
    evidence: [star-766#8, star-1188#7, star-1207#0]
  - rule: IF customer hi_what_is_the_rating_center, after goodbye THEN say hilton_hotel_has_an_average_rating
    support: 22
    probability: 0.9433
    source: compiled
    evidence: [star-2481#6]
  - rule: IF customer ve_changed_my_mind_and_want_to_stay THEN say sorry_but_there_is_no_room_available_at_the_old
    support: 8
    probability: 0.4211
    alternatives: {alright_the_hilton_hotel_ticks_all_of_your_boxes: 0.3684, any_special_requests: 0.1053, when_are_you_arriving: 0.1053}
    source: compiled
    evidence: [star-587#3, star-651#1, star-868#1]
  - rule: IF customer ve_changed_my_mind_and_want_to_stay, after anything_else_that_i_can THEN say sorry_but_there_is_no_room_available_dates
    support: 26
    probability: 0.4557
    alternatives: {alright_the_hilton_hotel_ticks_all_of_your_boxes: 0.372}
    source: compiled
    evidence: [star-587#3, star-925#3, star-2058#3]
  - rule: IF customer ve_changed_my_mind_and_want_to_stay, after alright_the_hilton_hotel_ticks_all_of_your_boxes THEN say alright_the_shadyside_inn_ticks_all
    support: 22
    probability: 0.5428
    alternatives: {sorry_but_there_is_no_room_available_at_the_old: 0.3995}
    source: compiled
    evidence: [star-651#1, star-2058#1, star-2665#3]
  - rule: IF customer want_to_stay_at_the_hilton_instead THEN say alright_the_hilton_hotel_ticks_all_of_your_boxes
    support: 5
    probability: 0.2632
    alternatives: {sorry_but_there_is_no_room_available: 0.2632, may_i_have_your_name: 0.1579, any_requests: 0.1053}
    source: compiled
    evidence: [star-594#4, star-663#2, star-711#5]
  - rule: IF customer hi_find_a_moderate_hotel_with_a_rating_higher THEN say found_hotel_located_south_it_is_in_the_moderate
    support: 5
    probability: 0.4167
    alternatives: {can_narrow_the_search_down_by_name_of_the_hotel: 0.25, any_particular_location_you_would_like_to_stay: 0.1667, found_located_west_it_is_in_the_expensive_price: 0.1667}
    source: compiled
    evidence: [star-1938#1, star-2337#0, star-2558#1]
  - rule: IF customer hi_find_a_moderate_hotel_with_a_rating_higher, after can_narrow_the_search_down_by_name_of_the_hotel THEN say found_hotel_located_west_it_is_in_the_moderate
    support: 15
    probability: 0.6185
    alternatives: {can_narrow_the_search_down_by_name_of_the_hotel: 0.2238, found_located_west_it_is_in_the_expensive_price: 0.1222}
    source: compiled
    evidence: [star-3206#1, star-4099#1]
  - rule: IF customer medium_rare_steak_and_glass_of_red_wine THEN say request_has_been_submitted_successfully_a_member_359
    support: 6
    probability: 0.4286
    alternatives: {what_hotel_are_you_currently_staying: 0.2143, what_time_would_you_like_us_to_provide: 0.2143, unfortunately_there_are_no_services_available: 0.1429}
    source: compiled
    evidence: [star-7#4, star-39#1, star-205#2]
  - rule: IF customer medium_rare_steak_and_glass_of_red_wine, after hello_how_can_i_help THEN say what_hotel_are_you_currently_staying
    support: 13
    probability: 0.4296
    alternatives: {request_has_been_submitted_successfully_a_member_450: 0.2111, could_i_get_your_name_please: 0.1597}
    source: compiled
    evidence: [star-39#1, star-539#1, star-2807#1]
  - rule: IF customer medium_rare_steak_and_glass_of_red_wine, after what_time_would_you_like_us_to_provide THEN say request_has_been_submitted_successfully_a_member_483
    support: 23
    probability: 0.7292
    alternatives: {unfortunately_there_are_no_services_available: 0.1137}
    source: compiled
    evidence: [star-3930#3]
  - rule: IF customer actually_now_that_i_think_about_it_my_friend THEN say alright_the_old_town_inn_ticks_all
    support: 7
    probability: 0.4118
    alternatives: {old_town_inn_has_an_average_rating: 0.2941, sorry_but_there_is_no_room_available_at_the_old: 0.2941}
    source: compiled
    evidence: [star-739#2, star-766#7, star-902#4]
  - rule: IF customer actually_now_that_i_think_about_it_my_friend, after anything_else_that_i_can THEN say hyatt_hotel_rating
    support: 78
    probability: 0.3756
    alternatives: {alright_the_old_town_inn_ticks_all: 0.261, moderate_price_range: 0.1339, sorry_but_there_is_no_room_available_at_the_old: 0.1119}
    source: compiled
    evidence: [star-766#7, star-1301#2, star-3535#3]
  - rule: IF customer actually_now_that_i_think_about_it_my_friend, after any_other_requests THEN say sorry_but_there_is_no_room_available_at_the_old
    support: 9
    probability: 0.6655
    alternatives: {alright_the_old_town_inn_ticks_all: 0.1984}
    source: compiled
    evidence: [star-2725#4]
  - rule: IF customer need_to_make_a_service_request THEN say could_i_get_your_name_please
    support: 5
    probability: 0.7143
    alternatives: {right_please_let_us_know_your_request_now: 0.2857}
    source: compiled
    evidence: [star-7#1, star-289#1, star-535#1]
  - rule: IF customer name_want_to_reserve_a_room_at_the_hilton_hotel THEN say sorry_but_there_is_no_room_available_requested
    support: 5
    probability: 0.625
    alternatives: {any_other_requests: 0.375}
    source: compiled
    evidence: [star-424#1, star-818#0, star-868#0]
  - rule: IF customer hi_there_i_am_looking_for_a_hilton_hotel_near THEN say found_hotel_located_center
    support: 3
    probability: 0.5
    alternatives: {hyatt_hotel_rating: 0.5}
    source: compiled
    evidence: [star-897#5, star-950#0, star-1188#0]
  - rule: IF customer remembered_west_is_a_bit_noisy_can_you_check THEN say old_town_inn_has_an_average_rating
    support: 6
    probability: 0.75
    alternatives: {found_hotel_located_center: 0.25}
    source: compiled
    evidence: [star-879#2, star-879#3, star-902#2]
  - rule: IF customer what_s_it_s_rating THEN say old_town_inn_has_an_average_rating
    support: 8
    probability: 0.8
    alternatives: {found_hotel_located_east_it_is_in_the_cheap: 0.2}
    source: compiled
    evidence: [star-122#6, star-698#1, star-1271#1]
  - rule: IF customer want_to_know_the_rating THEN say old_town_inn_has_an_average_rating
    support: 12
    probability: 0.8571
    alternatives: {any_particular_location_you_would_like_to_stay: 0.1429}
    source: compiled
    evidence: [star-1112#0, star-1112#3, star-1186#2]
  - rule: IF customer want_to_know_the_rating, after what_price_range_are_you_looking THEN say shadyside_inn_has_an_average_rating
    support: 13
    probability: 0.8143
    source: compiled
    evidence: [star-1186#2, star-1983#2]
  - rule: IF customer want_to_know_the_rating, after hello_how_can_i_help THEN say any_particular_location_you_would_like_to_stay
    support: 7
    probability: 0.5113
    alternatives: {old_town_inn_has_an_average_rating: 0.2576, can_narrow_the_search_down_by_name_of_the_hotel: 0.1218}
    source: compiled
    evidence: [star-1471#1, star-4141#1, star-4378#1]
  - rule: IF customer check_whether_part_of_town_and_note_down THEN say hilton_hotel_has_an_average_rating
    support: 7
    probability: 0.7778
    alternatives: {found_inn_located_north_it_is_in_the_expensive: 0.2222}
    source: compiled
    evidence: [star-754#2, star-1405#2, star-1405#3]
  - rule: IF customer check_whether_part_of_town_and_note_down, after would_you_like_to_search_for_any_more_hotels THEN say hyatt_hotel_rating
    support: 26
    probability: 0.4806
    alternatives: {found_inn_located_south_it_is_in_the_cheap_price: 0.4021}
    source: compiled
    evidence: [star-1405#2, star-2519#2, star-2604#2]
  - rule: IF customer search_near_part_of_town_and_note_its_rating THEN say shadyside_inn_has_an_average_rating
    support: 5
    probability: 0.625
    alternatives: {found_hotel_located_west_it_is_in_the_moderate: 0.375}
    source: compiled
    evidence: [star-699#0, star-760#0, star-1228#0]
  - rule: IF customer name_is_ben THEN say when_are_you_arriving
    support: 4
    probability: 0.3636
    alternatives: {what_hotel_are_you_currently_staying: 0.2727, alright_the_old_town_inn_ticks_all: 0.1818, sorry_but_there_is_no_room_available: 0.1818}
    source: compiled
    evidence: [star-86#2, star-321#2, star-663#1]
  - rule: IF customer name_is_ben, after could_i_get_your_name_please THEN say what_hotel_are_you_currently_staying
    support: 13
    probability: 0.615
    alternatives: {could_you_provide_your_room_number_please: 0.2358, request_has_been_submitted_successfully_a_member_450: 0.1221}
    source: compiled
    evidence: [star-321#2, star-2014#1, star-2901#6]
  - rule: IF customer need_to_find_a_hotel_can_you_help THEN say can_narrow_the_search_down_by_name_of_the_hotel
    support: 3
    probability: 0.2308
    alternatives: {found_hotel_located_east_it_is_in_the_moderate: 0.2308, sorry_i_don_t_quite_understand_what_you_mean: 0.2308, hilton_hotel_has_an_average_rating: 0.1538}
    source: compiled
    evidence: [star-652#0, star-690#5, star-739#0]
  - rule: IF customer need_to_find_a_hotel_can_you_help, after can_narrow_the_search_down_by_name_of_the_hotel THEN say found_hotel_located_east_it_is_in_the_moderate
    support: 14
    probability: 0.5421
    alternatives: {can_narrow_the_search_down_by_name_of_the_hotel: 0.3597}
    source: compiled
    evidence: [star-3302#1]
  - rule: IF customer actually_i_need_to_change_it_to_the_11th_22nd THEN say sorry_but_there_is_no_room_available
    support: 12
    probability: 0.5714
    alternatives: {can_i_book_this_room: 0.1905, ve_successfully_completed_this_hotel_booking: 0.1429}
    source: compiled
    evidence: [star-791#5, star-1093#5, star-1147#1]
  - rule: IF customer what_about_the_shadyside_inn_part_of_town THEN say shadyside_inn_has_an_average_rating
    support: 14
    probability: 0.7778
    alternatives: {found_inn_located_center_it_is_in_the_cheap: 0.2222}
    source: compiled
    evidence: [star-584#4, star-597#3, star-690#0]
  - rule: IF customer what_about_the_shadyside_inn_part_of_town, after hyatt_hotel_rating THEN say hyatt_hotel_rating
    support: 55
    probability: 0.8176
    source: compiled
    evidence: [star-597#3, star-3396#4]
  - rule: IF customer need_more_towels THEN say request_has_been_submitted_successfully_a_member_301
    support: 5
    probability: 0.5
    alternatives: {what_hotel_are_you_currently_staying: 0.3, what_time_would_you_like_us_to_provide: 0.2}
    source: compiled
    evidence: [star-35#4, star-289#5, star-289#6]
  - rule: IF customer need_more_towels, after right_please_let_us_know_your_request_now THEN say request_has_been_submitted_successfully_a_member
    support: 11
    probability: 0.5482
    alternatives: {what_time_would_you_like_us_to_provide: 0.1356, sorry_to_inform_you_that_your_request_could_not: 0.1283}
    source: compiled
    evidence: [star-35#4, star-289#5, star-2247#4]
  - rule: IF customer may_3rd_to_16th THEN say alright_the_shadyside_inn_ticks_all
    support: 4
    probability: 0.4
    alternatives: {may_i_have_your_name: 0.3, sorry_but_there_is_no_room_available_at_the_old: 0.3}
    source: compiled
    evidence: [star-86#3, star-220#4, star-364#3]
  - rule: IF customer may_3rd_to_16th, after when_are_you_arriving THEN say alright_the_old_town_inn_ticks_all
    support: 21
    probability: 0.3034
    alternatives: {may_i_have_your_name: 0.1967, sorry_but_there_is_no_room_available: 0.1507, when_are_you_arriving: 0.1252}
    source: compiled
    evidence: [star-364#3, star-364#4, star-430#4]
  - rule: IF customer what_about_hear_that_part_is_very_trendy THEN say old_town_inn_has_an_average_rating
    support: 10
    probability: 0.5882
    alternatives: {found_hotel_located_south_it_is_in_the_cheap: 0.2941, found_inn_located_north_it_is_in_the_cheap_price: 0.1176}
    source: compiled
    evidence: [star-902#3, star-998#2, star-1186#4]
  - rule: IF customer what_about_hear_that_part_is_very_trendy, after hyatt_hotel_rating THEN say hyatt_hotel_rating
    support: 51
    probability: 0.6602
    alternatives: {found_located_center_price_category: 0.2063}
    source: compiled
    evidence: [star-998#2, star-3189#3, star-4476#3]
  - rule: IF customer what_about_hear_that_part_is_very_trendy, after shadyside_inn_has_an_average_rating THEN say shadyside_inn_has_an_average_rating
    support: 56
    probability: 0.8
    source: compiled
    evidence: [star-1186#4, star-1273#3, star-3396#3]
  - rule: IF customer what_about_hear_that_part_is_very_trendy, after found_hotel_located_east_it_is_in_the_expensive THEN say found_hotel_located_center
    support: 10
    probability: 0.6572
    alternatives: {found_located_north_price_category: 0.1799, old_town_inn_has_an_average_rating: 0.1505}
    source: compiled
    evidence: [star-2277#3, star-4026#3]
  - rule: IF customer what_about_hear_that_part_is_very_trendy, after found_located_center_price_category THEN say found_hotel_located_south_it_is_in_the_cheap
    support: 16
    probability: 0.6306
    alternatives: {old_town_inn_has_an_average_rating: 0.1652, found_located_north_price_category: 0.138}
    source: compiled
    evidence: [star-4040#3, star-4509#3]
  - rule: IF customer what_is_the_rating_for_hyatt_hotel_near THEN say found_inn_located_north_it_is_in_the_expensive
    support: 2
    probability: 0.5
    alternatives: {hilton_hotel_has_an_average_rating: 0.5}
    source: compiled
    evidence: [star-889#0, star-1301#4, star-2472#2]
  - rule: IF customer can_we_try_old_town_inn_instead THEN say alright_the_old_town_inn_ticks_all
    support: 7
    probability: 0.6364
    alternatives: {sorry_but_there_is_no_room_available_at_the_old: 0.3636}
    source: compiled
    evidence: [star-663#3, star-946#4, star-1277#7]
  - rule: IF customer can_we_try_old_town_inn_instead, after found_hotel_located_east_it_is_in_the_expensive THEN say found_inn_located_east_it_is_in_the_moderate
    support: 7
    probability: 0.6724
    alternatives: {alright_the_old_town_inn_ticks_all: 0.1298}
    source: compiled
    evidence: [star-946#4]
  - rule: IF customer can_we_try_old_town_inn_instead, after sorry_but_there_is_no_room_available THEN say sorry_but_there_is_no_room_available_at_the_old
    support: 15
    probability: 0.562
    alternatives: {alright_the_old_town_inn_ticks_all: 0.3174}
    source: compiled
    evidence: [star-2742#4, star-2820#3, star-4809#2]
  - rule: IF customer old_town_inn_in_the_south_part THEN say old_town_inn_has_an_average_rating
    support: 12
    probability: 0.7059
    alternatives: {found_hotel_located_north_average_rating: 0.1765, when_are_you_arriving: 0.1176}
    source: compiled
    evidence: [star-115#3, star-692#3, star-861#3]
  - rule: IF customer old_town_inn_in_the_south_part, after what_hotel_would_you_like_to_stay THEN say when_are_you_arriving
    support: 27
    probability: 0.6275
    alternatives: {old_town_inn_has_an_average_rating: 0.2147}
    source: compiled
    evidence: [star-115#3, star-4589#3]
  - rule: IF customer shadyside_inn_in_the_east_part_of_town THEN say shadyside_inn_has_an_average_rating
    support: 9
    probability: 0.5294
    alternatives: {found_inn_located_east_it_is_in_the_cheap_price: 0.4706}
    source: compiled
    evidence: [star-640#4, star-698#3, star-739#1]
  - rule: IF customer shadyside_inn_in_the_east_part_of_town, after can_narrow_the_search_down_by_name_of_the_hotel THEN say found_inn_located_east_it_is_in_the_cheap_price
    support: 19
    probability: 0.776
    alternatives: {old_town_inn_has_an_average_rating: 0.1256}
    source: compiled
    evidence: [star-739#1]
  - rule: IF customer shadyside_inn_in_the_east_part_of_town, after old_town_inn_has_an_average_rating THEN say old_town_inn_has_an_average_rating
    support: 71
    probability: 0.7936
    source: compiled
    evidence: [star-754#4, star-1894#2]
  - rule: IF customer shadyside_inn_in_the_east_part_of_town, after found_hotel_located_east_it_is_in_the_expensive THEN say found_inn_located_east_it_is_in_the_cheap_price
    support: 14
    probability: 0.7766
    alternatives: {old_town_inn_has_an_average_rating: 0.1216}
    source: compiled
    evidence: [star-3158#4]
  - rule: IF customer what_can_you_tell_me_about_east THEN say old_town_inn_has_an_average_rating
    support: 8
    probability: 1.0
    source: compiled
    evidence: [star-640#0, star-710#4, star-710#6]
  - rule: IF customer book_a_room_at_at_old_town_inn_from_may THEN say any_other_requests
    support: 3
    probability: 0.6
    alternatives: {sorry_but_there_is_no_room_available_at_the_old: 0.4}
    source: compiled
    evidence: [star-75#6, star-399#1, star-1032#0]
  - rule: IF customer book_a_room_at_at_old_town_inn_from_may, after what_time_would_you_like_us_to_provide THEN say request_has_been_submitted_successfully_a_member_301
    support: 18
    probability: 0.6746
    alternatives: {could_i_get_your_name_please: 0.2633}
    source: compiled
    evidence: [star-1777#4, star-3765#3]
  - rule: IF customer ben_i_would_like_to_stay_at_the_hilton_hotel THEN say sorry_but_there_is_no_room_available
    support: 2
    probability: 0.5
    alternatives: {when_are_you_arriving: 0.5}
    source: compiled
    evidence: [star-226#1, star-640#1, star-1308#3]
  - rule: IF customer would_like_to_search_for_hyatt_hotel_near_part THEN say hyatt_hotel_rating
    support: 7
    probability: 0.4667
    alternatives: {found_located_center_price_category: 0.3333, what_price_range_are_you_looking: 0.2}
    source: compiled
    evidence: [star-584#1, star-1174#0, star-1271#0]
  - rule: IF customer ugh_ok_my_boyfriend_just_told_me_he_hates THEN say found_inn_located_north_it_is_in_the_cheap_price
    support: 2
    probability: 0.5
    alternatives: {hilton_hotel_has_an_average_rating: 0.5}
    source: compiled
    evidence: [star-1186#5, star-1207#4, star-1271#6]
  - rule: IF customer wow_ok_is_there_any_other_hilton_in_the_west THEN say found_hotel_located_south_it_is_in_the_cheap
    support: 2
    probability: 0.25
    alternatives: {found_located_west_it_is_in_the_expensive_price: 0.25, hyatt_hotel_rating: 0.25, would_you_like_to_search_for_any_more_hotels: 0.25}
    source: compiled
    evidence: [star-652#3, star-950#6, star-1188#1]
  - rule: IF customer heard_the_west_part_of_town_is_quite_trendy THEN say hilton_hotel_has_an_average_rating
    support: 13
    probability: 0.8125
    alternatives: {found_hotel_located_south_it_is_in_the_cheap: 0.1875}
    source: compiled
    evidence: [star-640#3, star-739#3, star-836#3]
  - rule: IF customer heard_the_west_part_of_town_is_quite_trendy, after shadyside_inn_has_an_average_rating THEN say shadyside_inn_has_an_average_rating
    support: 58
    probability: 0.8447
    source: compiled
    evidence: [star-739#3, star-1446#3, star-2782#3]
  - rule: IF customer heard_the_west_part_of_town_is_quite_trendy, after hyatt_hotel_rating THEN say hyatt_hotel_rating
    support: 54
    probability: 0.6725
    alternatives: {available_then_should_i_book: 0.162}
    source: compiled
    evidence: [star-1764#3, star-2452#4, star-3389#3]
  - rule: IF customer rating_of_old_town_inn_near_the_south THEN say old_town_inn_has_an_average_rating
    support: 10
    probability: 0.8333
    alternatives: {what_price_range_are_you_looking: 0.1667}
    source: compiled
    evidence: [star-754#0, star-879#1, star-897#1]
  - rule: IF customer order_a_cheeseburger_fries_and_two_beers THEN say request_has_been_submitted_successfully_a_member
    support: 6
    probability: 1.0
    source: compiled
    evidence: [star-160#3, star-246#1, star-247#1]
  - rule: IF customer order_a_cheeseburger_fries_and_two_beers, after right_please_let_us_know_your_request_now THEN say request_has_been_submitted_successfully_a_member_301
    support: 12
    probability: 0.52
    alternatives: {unfortunately_there_are_no_services_available: 0.2967}
    source: compiled
    evidence: [star-160#3, star-434#3, star-1897#3]
  - rule: IF customer name_is_angela THEN say sorry_but_there_is_no_room_available_at_the_old
    support: 5
    probability: 0.3571
    alternatives: {what_hotel_would_you_like_to_stay: 0.3571, alright_the_shadyside_inn_ticks_all: 0.1429, when_are_you_arriving: 0.1429}
    source: compiled
    evidence: [star-122#1, star-471#2, star-1358#1]
  - rule: IF customer name_is_angela, after may_i_have_your_name THEN say what_hotel_would_you_like_to_stay
    support: 35
    probability: 0.3931
    alternatives: {sorry_but_there_is_no_room_available_at_the_old: 0.3221, when_are_you_arriving: 0.1351}
    source: compiled
    evidence: [star-122#1, star-471#2, star-1358#1]
  - rule: IF customer would_like_to_change_that_to_the_old_town_inn THEN say alright_the_old_town_inn_ticks_all
    support: 6
    probability: 0.5455
    alternatives: {sorry_but_there_is_no_room_available_at_the_old: 0.2727, may_i_have_your_name: 0.1818}
    source: compiled
    evidence: [star-763#3, star-974#5, star-1118#2]
  - rule: IF customer not_the_biggest_fan_of_hilton_is_there_a_hyatt THEN say hyatt_hotel_rating
    support: 3
    probability: 1.0
    source: compiled
    evidence: [star-1407#1, star-2044#4, star-2452#5]
  - rule: IF customer would_like_two_beds_please THEN say alright_the_hilton_hotel_ticks_all_of_your_boxes
    support: 4
    probability: 0.4444
    alternatives: {sorry_but_there_is_no_room_available: 0.3333, may_i_have_your_name: 0.2222}
    source: compiled
    evidence: [star-86#4, star-86#5, star-965#2]
  - rule: IF customer would_like_two_beds_please, after any_special_requests THEN say sorry_but_there_is_no_room_available
    support: 13
    probability: 0.5768
    alternatives: {alright_the_old_town_inn_ticks_all: 0.3933}
    source: compiled
    evidence: [star-965#2, star-3378#2]
  - rule: IF customer ugh_i_just_remembered_my_boyfriend_doesn_hyatt THEN say hyatt_hotel_rating
    support: 6
    probability: 0.75
    alternatives: {found_located_north_price_category: 0.25}
    source: compiled
    evidence: [star-961#1, star-1043#4, star-1316#4]
  - rule: IF customer name_is_mark_i_want_to_reserve_a_room THEN say may_i_have_your_name
    support: 2
    probability: 1.0
    source: compiled
    evidence: [star-83#1, star-1856#0, star-1940#5]
  - rule: IF customer what_about_the_15th_to_the_23rd_i_have_to_go THEN say sorry_but_there_is_no_room_available
    support: 11
    probability: 0.5238
    alternatives: {alright_the_hilton_hotel_ticks_all_of_your_boxes: 0.381}
    source: compiled
    evidence: [star-640#6, star-663#5, star-843#5]
  - rule: IF customer what_about_the_15th_to_the_23rd_i_have_to_go, after ve_successfully_completed_this_hotel_booking THEN say sorry_but_there_is_no_room_available_at_the_old
    support: 15
    probability: 0.3532
    alternatives: {ve_successfully_completed_this_hotel_booking: 0.1747, alright_the_old_town_inn_ticks_all: 0.1657, sorry_i_don_t_quite_understand_what: 0.1241}
    source: compiled
    evidence: [star-1118#5, star-1800#5, star-3359#5]
  - rule: IF customer name_is_mark THEN say when_are_you_arriving
    support: 5
    probability: 0.5
    alternatives: {what_hotel_are_you_currently_staying: 0.3, alright_the_old_town_inn_ticks_all: 0.2}
    source: compiled
    evidence: [star-78#2, star-129#2, star-364#2]
  - rule: IF customer name_is_mark, after could_i_get_your_name_please THEN say what_hotel_are_you_currently_staying
    support: 13
    probability: 0.8965
    source: compiled
    evidence: [star-537#2, star-2807#2]
  - rule: IF customer try_to_find_hotel_in_the_same_part_of_town THEN say hyatt_hotel_rating
    support: 5
    probability: 0.5
    alternatives: {found_hotel_located_east_it_is_in_the_moderate: 0.3, what_price_range_are_you_looking: 0.2}
    source: compiled
    evidence: [star-2005#6, star-3121#2, star-3434#2]
  - rule: IF customer try_to_find_hotel_in_the_same_part_of_town, after found_located_center_price_category THEN say found_inn_located_center_it_is_in_the_moderate
    support: 14
    probability: 0.7302
    alternatives: {old_town_inn_has_an_average_rating: 0.1718}
    source: compiled
    evidence: [star-3121#2, star-4089#1]
  - rule: IF customer hilton_in_room_301 THEN say right_please_let_us_know_your_request_now
    support: 3
    probability: 0.4286
    alternatives: {what_hotel_are_you_currently_staying: 0.2857, what_time_would_you_like_us_to_provide: 0.2857}
    source: compiled
    evidence: [star-7#3, star-166#0, star-166#2]
  - rule: IF customer hi_i_need_help_looking_for_a_hotel THEN say any_particular_location_you_would_like_to_stay
    support: 2
    probability: 0.5
    alternatives: {what_is_your_name: 0.5}
    source: compiled
    evidence: [star-675#0, star-766#0, star-3169#0]
  - rule: IF customer would_like_to_make_a_service_request THEN say what_hotel_are_you_currently_staying
    support: 6
    probability: 0.4286
    alternatives: {could_i_get_your_name_please: 0.2857, request_has_been_submitted_successfully_a_member_450: 0.1429, right_please_let_us_know_your_request_now: 0.1429}
    source: compiled
    evidence: [star-35#1, star-70#1, star-205#1]
  - rule: IF customer want_a_room_at_the_hilton THEN say may_i_have_your_name
    support: 4
    probability: 0.5
    alternatives: {when_are_you_arriving: 0.5}
    source: compiled
    evidence: [star-1072#1, star-1090#1, star-1421#0]
  - rule: IF customer need_it_fixed_immediately THEN say what_time_would_you_like_us_to_provide
    support: 3
    probability: 0.4286
    alternatives: {request_has_been_submitted_successfully_a_member: 0.2857, what_hotel_are_you_currently_staying: 0.2857}
    source: compiled
    evidence: [star-7#5, star-68#2, star-321#4]
  - rule: IF customer sure_it_s_mark THEN say alright_the_old_town_inn_ticks_all
    support: 2
    probability: 1.0
    source: compiled
    evidence: [star-232#2, star-399#3, star-1136#2]
  - rule: IF customer would_like_to_request_a_rating_for_the_hyatt THEN say found_hotel_located_north_average_rating
    support: 6
    probability: 0.4615
    alternatives: {hyatt_hotel_rating: 0.3846, found_inn_located_south_it_is_in_the_moderate: 0.1538}
    source: compiled
    evidence: [star-597#2, star-950#1, star-1236#3]
  - rule: IF customer shadyside_inn_359 THEN say request_has_been_submitted_successfully_a_member
    support: 2
    probability: 0.3333
    alternatives: {right_please_let_us_know_your_request_now: 0.3333, when_are_you_arriving: 0.3333}
    source: compiled
    evidence: [star-39#2, star-1451#4, star-1828#0]
  - rule: IF customer shadyside_inn_359, after what_hotel_are_you_currently_staying THEN say right_please_let_us_know_your_request_now
    support: 9
    probability: 0.4253
    alternatives: {could_you_provide_your_room_number_please: 0.1832, could_i_get_your_name_please: 0.1697, what_time_would_you_like_us_to_provide: 0.1032}
    source: compiled
    evidence: [star-39#2, star-2014#2, star-2129#2]
  - rule: IF customer shadyside_inn_359, after what_hotel_would_you_like_to_stay THEN say when_are_you_arriving
    support: 27
    probability: 0.7686
    source: compiled
    evidence: [star-2725#2, star-3599#3]
  - rule: IF customer hi_i_m_looking_for_a_moderate_hotel_here_in_town THEN say what_hotel_would_you_like_to_stay
    support: 2
    probability: 1.0
    source: compiled
    evidence: [star-626#0, star-1416#5, star-2065#0]
  - rule: IF customer pm_please THEN say request_has_been_submitted_successfully_a_member_301
    support: 6
    probability: 0.75
    alternatives: {right_please_let_us_know_your_request_now: 0.25}
    source: compiled
    evidence: [star-166#4, star-266#3, star-1897#2]
  - rule: IF customer dope_blog_and_it_said_to_check_out THEN say anything_else_that_i_can
    support: 11
    probability: 0.4783
    alternatives: {when_are_you_arriving: 0.2174, sorry_i_don_t_quite_understand_what_you_mean: 0.1304}
    source: compiled
    evidence: [star-589#3, star-589#4, star-1234#5]
  - rule: IF customer dope_blog_and_it_said_to_check_out, after what_hotel_would_you_like_to_stay THEN say when_are_you_arriving
    support: 30
    probability: 0.7711
    alternatives: {when_will_you_be_leaving_again: 0.1184}
    source: compiled
    evidence: [star-589#3, star-2828#3, star-2857#3]
  - rule: IF customer dope_blog_and_it_said_to_check_out, after when_are_you_arriving THEN say when_are_you_arriving
    support: 18
    probability: 0.5005
    alternatives: {when_will_you_be_leaving_again: 0.356}
    source: compiled
    evidence: [star-589#4, star-3999#4]
  - rule: IF customer changed_my_mind_get_me_hilton_hotel THEN say alright_the_hilton_hotel_ticks_all_of_your_boxes
    support: 2
    probability: 1.0
    source: compiled
    evidence: [star-861#2, star-2231#3, star-4363#3]
  - rule: IF customer partner_actually_doesn_t_like_hilton_what_about THEN say old_town_inn_has_an_average_rating
    support: 4
    probability: 1.0
    source: compiled
    evidence: [star-1539#4, star-1863#4, star-1996#4]
  - rule: IF customer partner_actually_doesn_t_like_hilton_what_about, after old_town_inn_has_an_average_rating THEN say hyatt_hotel_rating
    support: 66
    probability: 0.6833
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.1894}
    source: compiled
    evidence: [star-1863#4, star-2889#3]
  - rule: IF customer can_you_get_the_rating_town_near_part THEN say old_town_inn_has_an_average_rating
    support: 9
    probability: 1.0
    source: compiled
    evidence: [star-746#0, star-974#0, star-1289#8]
  - rule: IF customer can_shadyside_inn_in_the_north_now THEN say shadyside_inn_has_an_average_rating
    support: 5
    probability: 0.4167
    alternatives: {found_located_north_price_category: 0.3333, found_hotel_located_east_it_is_in_the_expensive: 0.25}
    source: compiled
    evidence: [star-262#6, star-597#4, star-597#6]
  - rule: IF customer can_shadyside_inn_in_the_north_now, after found_hotel_located_east_it_is_in_the_expensive THEN say found_hotel_located_east_it_is_in_the_expensive
    support: 8
    probability: 0.5021
    alternatives: {found_located_north_price_category: 0.3877}
    source: compiled
    evidence: [star-746#2, star-746#3]
  - rule: IF customer can_shadyside_inn_in_the_north_now, after anything_else_that_i_can THEN say hyatt_hotel_rating
    support: 78
    probability: 0.4637
    alternatives: {found_located_north_price_category: 0.1456, sorry_but_there_is_no_room_available_requested: 0.1094, found_located_center_price_category: 0.1029}
    source: compiled
    evidence: [star-1026#5, star-1096#6, star-1416#2]
  - rule: IF customer name_is_ben_i_would_like_to_request_a_two_bed THEN say sorry_but_there_is_no_room_available_at_the_old
    support: 3
    probability: 1.0
    source: compiled
    evidence: [star-1289#3, star-3032#1, star-3134#1]
  - rule: IF customer name_is_ben_i_would_like_to_request_a_two_bed, after hello_how_can_i_help THEN say sorry_but_there_is_no_room_available
    support: 7
    probability: 0.3177
    alternatives: {what_hotel_would_you_like_to_stay: 0.1999, may_i_have_your_name: 0.1651}
    source: compiled
    evidence: [star-3134#1, star-3536#1]
  - rule: IF customer name_is_angela_and_i_am_staying_in_room_351 THEN say request_has_been_submitted_successfully_a_member
    support: 2
    probability: 0.5
    alternatives: {what_hotel_are_you_currently_staying: 0.5}
    source: compiled
    evidence: [star-39#0, star-68#1, star-443#1]
  - rule: IF customer may_12th_and_leaving_20th THEN say alright_the_old_town_inn_ticks_all
    support: 4
    probability: 0.3333
    alternatives: {sorry_but_there_is_no_room_available_at_the_old: 0.25, when_will_you_be_leaving_again: 0.25, any_requests: 0.1667}
    source: compiled
    evidence: [star-127#5, star-232#3, star-419#3]
  - rule: IF customer may_12th_and_leaving_20th, after when_are_you_arriving THEN say when_will_you_be_leaving_again
    support: 27
    probability: 0.4626
    alternatives: {alright_the_old_town_inn_ticks_all: 0.2453, any_requests: 0.1345, sorry_but_there_is_no_room_available_at_the_old: 0.1306}
    source: compiled
    evidence: [star-127#5, star-232#3, star-419#3]
  - rule: IF customer actually_it_was_an_old_town_in_in_a_different THEN say alright_the_hilton_hotel_ticks_all_of_your_boxes
    support: 3
    probability: 1.0
    source: compiled
    evidence: [star-1163#3, star-1400#3, star-2064#3]
  - rule: IF customer hi_can_you_help_me_reserve_a_room THEN say may_i_have_your_name
    support: 4
    probability: 0.5714
    alternatives: {what_hotel_would_you_like_to_stay: 0.4286}
    source: compiled
    evidence: [star-232#1, star-288#0, star-594#1]
  - rule: IF customer shadyside_inn_near_the_south_part_of_town THEN say found_hotel_located_north_average_rating
    support: 5
    probability: 0.5
    alternatives: {shadyside_inn_has_an_average_rating: 0.5}
    source: compiled
    evidence: [star-766#1, star-766#3, star-979#1]
  - rule: IF customer would_like_to_search_for_hilton_hotel THEN say found_hotel_located_east_it_is_in_the_expensive
    support: 5
    probability: 0.5556
    alternatives: {hilton_hotel_has_an_average_rating: 0.4444}
    source: compiled
    evidence: [star-650#4, star-650#5, star-692#6]
  - rule: IF customer staying_in_room_483 THEN say request_has_been_submitted_successfully_a_member_483
    support: 2
    probability: 0.5
    alternatives: {right_please_let_us_know_your_request_now: 0.5}
    source: compiled
    evidence: [star-262#3, star-321#3, star-487#1]
  - rule: IF customer won_t_do_i_ve_heard_good_things_about THEN say hyatt_hotel_rating
    support: 4
    probability: 0.5714
    alternatives: {would_you_like_to_search_for_any_more_hotels: 0.4286}
    source: compiled
    evidence: [star-946#1, star-1477#3, star-1871#3]
  - rule: IF customer won_t_do_i_ve_heard_good_things_about, after hyatt_hotel_rating THEN say hilton_hotel_has_an_average_rating
    support: 45
    probability: 0.5402
    alternatives:
      'yes': 0.152
      would_you_like_to_search_for_any_more_hotels: 0.1217
    source: compiled
    evidence: [star-2260#3, star-2260#4]
  - rule: IF customer may_30th THEN say sorry_but_there_is_no_room_available_at_the_old
    support: 5
    probability: 0.3571
    alternatives: {alright_the_hilton_hotel_ticks_all_of_your_boxes: 0.2857, may_i_have_your_name: 0.2143, when_will_you_be_leaving_again: 0.1429}
    source: compiled
    evidence: [star-190#3, star-373#4, star-583#2]
  - rule: IF customer may_30th, after when_are_you_arriving THEN say when_will_you_be_leaving_again
    support: 27
    probability: 0.4572
    alternatives: {sorry_but_there_is_no_room_available_dates: 0.1962, alright_the_hilton_hotel_ticks_all_of_your_boxes: 0.1909, may_i_have_your_name: 0.1049}
    source: compiled
    evidence: [star-583#2, star-843#2, star-1090#4]
  - rule: IF customer may_14th_to_17th THEN say any_customer_requests
    support: 2
    probability: 0.3333
    alternatives: {may_i_have_your_name: 0.3333, sorry_but_there_is_no_room_available: 0.3333}
    source: compiled
    evidence: [star-417#3, star-1533#2, star-1821#2]
  - rule: IF customer hello_can_you_help_hotel THEN say hello_how_can_i_help
    support: 3
    probability: 1.0
    source: compiled
    evidence: [star-246#0, star-2661#0, star-2673#0]
  - rule: IF customer great_thanks_a_lot THEN say thank_you_and_goodbye
    support: 3
    probability: 0.6
    alternatives: {anything_else_that_i_can: 0.4}
    source: compiled
    evidence: [star-729#8, star-760#7, star-961#7]
  - rule: IF customer actually_i_change_my_mind_i_want_to_stay THEN say can_i_book_this_room
    support: 5
    probability: 0.3333
    alternatives: {can_i_have_your_name_please: 0.2, sorry_but_there_is_no_room_available: 0.2, ve_successfully_completed_this_hotel_booking: 0.1333}
    source: compiled
    evidence: [star-594#3, star-812#3, star-1026#1]
  - rule: IF customer actually_i_change_my_mind_i_want_to_stay, after when_are_you_arriving THEN say when_are_you_arriving
    support: 15
    probability: 0.3448
    alternatives: {can_i_book_this_room: 0.3287, sorry_but_there_is_no_room_available_at_the_old: 0.1382, may_i_have_your_name: 0.1289}
    source: compiled
    evidence: [star-594#3, star-812#3, star-4508#3]
  - rule: IF customer remembered_that_center_is_kind_of_a_noisy THEN say hyatt_hotel_rating
    support: 4
    probability: 0.6667
    alternatives: {found_inn_located_center_it_is_in_the_cheap: 0.3333}
    source: compiled
    evidence: [star-711#2, star-1271#2, star-1994#2]
  - rule: IF customer what_part_of_town THEN say hotel_is_south
    support: 5
    probability: 1.0
    source: compiled
    evidence: [star-589#6, star-1350#1, star-2661#3]
  - rule: IF customer staying_in_room_450_at_old_town_inn THEN say what_time_would_you_like_us_to_provide
    support: 4
    probability: 0.6667
    alternatives: {could_i_get_your_name_please: 0.3333}
    source: compiled
    evidence: [star-70#2, star-539#4, star-2178#0]
  - rule: IF customer looking_for_the_hyatt_hotel_near_the_center THEN say found_hotel_located_center
    support: 3
    probability: 0.4286
    alternatives: {can_i_book_this_room: 0.2857, hilton_hotel_has_an_average_rating: 0.2857}
    source: compiled
    evidence: [star-597#0, star-950#3, star-1134#5]
  - rule: IF customer hey_i_need_a_rating_for_a_hotel_please THEN say what_hotel_would_you_like_to_stay
    support: 3
    probability: 1.0
    source: compiled
    evidence: [star-2413#0, star-2684#0, star-2886#0]
  - rule: IF customer wait_i_just_remembered_a_friend_recommended THEN say alright_the_old_town_inn_ticks_all
    support: 6
    probability: 0.5455
    alternatives: {when_are_you_arriving: 0.2727, anything_else_that_i_can: 0.1818}
    source: compiled
    evidence: [star-373#3, star-729#1, star-889#5]
  - rule: IF customer actually_my_wife_hates_old_town_inns THEN say shadyside_inn_has_an_average_rating
    support: 4
    probability: 0.5714
    alternatives: {found_hotel_located_center: 0.4286}
    source: compiled
    evidence: [star-692#4, star-836#4, star-1127#5]
  - rule: IF customer hilton_hotel_near_the_east_part_of_town THEN say hilton_hotel_has_an_average_rating
    support: 2
    probability: 1.0
    source: compiled
    evidence: [star-1279#1, star-2472#1, star-4133#1]
  - rule: IF customer remembered_that_the_west_part_of_town_is_pretty THEN say hilton_hotel_has_an_average_rating
    support: 10
    probability: 0.7143
    alternatives: {found_hotel_located_east_it_is_in_the_cheap: 0.1429, found_inn_located_south_it_is_in_the_cheap_price: 0.1429}
    source: compiled
    evidence: [star-690#2, star-710#2, star-1126#3]
  - rule: IF customer remembered_that_the_west_part_of_town_is_pretty, after shadyside_inn_has_an_average_rating THEN say shadyside_inn_has_an_average_rating
    support: 57
    probability: 0.7207
    alternatives: {any_particular_location_you_would_like_to_stay: 0.1097}
    source: compiled
    evidence: [star-710#2, star-1446#2, star-2421#2]
  - rule: IF customer remembered_that_the_west_part_of_town_is_pretty, after hyatt_hotel_rating THEN say hyatt_hotel_rating
    support: 50
    probability: 0.684
    alternatives: {found_hotel_located_north_average_rating: 0.1201, dates_do_you_want_to_book: 0.1179}
    source: compiled
    evidence: [star-1407#2, star-2286#5, star-4318#2]
  - rule: IF customer reserve_a_room_at_hyatt_hotel_from_may_4th THEN say any_special_requests
    support: 4
    probability: 0.4
    alternatives: {may_i_have_your_name: 0.4, sorry_but_there_is_no_room_available: 0.2}
    source: compiled
    evidence: [star-78#3, star-587#0, star-641#1]
  - rule: IF customer starting_on_may_6th_to_the_29th THEN say sorry_but_your_booking_request_failed
    support: 2
    probability: 1.0
    source: compiled
    evidence: [star-122#3, star-129#3, star-226#3]
  - rule: IF customer name_is_alexis THEN say any_requests
    support: 2
    probability: 0.25
    alternatives: {sorry_but_there_is_no_room_available_requested: 0.25, what_hotel_would_you_like_to_stay: 0.25, when_are_you_arriving: 0.25}
    source: compiled
    evidence: [star-1526#0, star-1982#1, star-2040#1]
  - rule: IF customer name_is_john THEN say what_hotel_would_you_like_to_stay
    support: 3
    probability: 0.6
    alternatives: {when_are_you_arriving: 0.4}
    source: compiled
    evidence: [star-35#3, star-70#3, star-127#2]
  - rule: IF customer name_s_angela_but_you_know_what_actually_i_think THEN say when_are_you_arriving
    support: 2
    probability: 1.0
    source: compiled
    evidence: [star-1757#6, star-2490#2, star-2961#1]
  - rule: IF customer need_to_search_for_a_hilton_in_the_north_part THEN say hilton_hotel_has_an_average_rating
    support: 4
    probability: 0.5714
    alternatives: {found_hotel_located_north_average_rating: 0.4286}
    source: compiled
    evidence: [star-698#6, star-740#1, star-946#0]
  - rule: IF customer may_5th_and_i_ll_be_staying_till_the_19th THEN say alright_the_hilton_hotel_ticks_all_of_your_boxes
    support: 4
    probability: 0.6667
    alternatives: {when_will_you_be_leaving_again: 0.3333}
    source: compiled
    evidence: [star-75#4, star-75#5, star-1093#2]
  - rule: IF customer may_5th_and_i_ll_be_staying_till_the_19th, after when_are_you_arriving THEN say when_will_you_be_leaving_again
    support: 27
    probability: 0.4956
    alternatives: {alright_the_shadyside_inn_ticks_all: 0.1424, any_special_requests: 0.1396, when_are_you_arriving: 0.1023}
    source: compiled
    evidence: [star-75#4, star-75#5, star-2269#2]
  - rule: IF customer no_that_s_all_i_needed THEN say goodbye
    support: 6
    probability: 0.6667
    alternatives: {thank_you_and_goodbye: 0.3333}
    source: compiled
    evidence: [star-690#7, star-840#7, star-1330#8]
  - rule: IF customer thank_you_very_much THEN say anything_else_that_i_can
    support: 4
    probability: 1.0
    source: compiled
    evidence: [star-39#3, star-216#2, star-998#5]
  - rule: IF customer great_thanks_for_your_help THEN say would_you_like_to_search_for_any_more_hotels
    support: 3
    probability: 0.4286
    alternatives: {anything_else_that_i_can: 0.2857, goodbye: 0.2857}
    source: compiled
    evidence: [star-1813#2, star-2421#7, star-2895#3]
  - rule: IF customer great_thanks_for_your_help, after request_has_been_submitted_successfully_a_member_301 THEN say thank_you_and_goodbye
    support: 5
    probability: 0.5733
    alternatives: {anything_else_that_i_can: 0.3072}
    source: compiled
    evidence: [star-3905#4]
  - rule: IF customer actually_the_west_of_town_is_trendy_search THEN say hilton_hotel_has_an_average_rating
    support: 3
    probability: 1.0
    source: compiled
    evidence: [star-1505#3, star-1532#3, star-2352#3]
  - rule: IF customer would_like_to_search_for_shadyside_inn_near THEN say shadyside_inn_has_an_average_rating
    support: 5
    probability: 1.0
    source: compiled
    evidence: [star-650#0, star-710#1, star-1894#1]
  - rule: IF customer can_you_give_me_rating_of_hilton_hotel THEN say hilton_hotel_has_an_average_rating
    support: 5
    probability: 1.0
    source: compiled
    evidence: [star-840#6, star-897#6, star-1456#8]
  - rule: IF customer hi_i_m_looking_for_the_rating_of_a_hotel THEN say hyatt_hotel_rating
    support: 2
    probability: 0.5
    alternatives: {would_you_like_to_search_for_any_more_hotels: 0.5}
    source: compiled
    evidence: [star-952#0, star-1279#4, star-3135#0]
  - rule: IF customer hello_my_name_is_angela_and_i_would_like_to_make THEN say alright_the_hilton_hotel_ticks_all_of_your_boxes
    support: 3
    probability: 0.4286
    alternatives: {any_other_requests: 0.2857, may_i_have_your_name: 0.2857}
    source: compiled
    evidence: [star-409#0, star-651#0, star-734#0]
  - rule: IF customer name_is_john_i_want_a_reservation_at_hilton THEN say alright_the_hilton_hotel_ticks_all_of_your_boxes
    support: 2
    probability: 1.0
    source: compiled
    evidence: [star-1796#2, star-3899#0, star-4385#2]
  - rule: IF customer can_you_help_me_make_a_reservation THEN say when_are_you_arriving
    support: 3
    probability: 0.6
    alternatives: {may_i_have_your_name: 0.4}
    source: compiled
    evidence: [star-791#0, star-1153#0, star-1196#0]
  - rule: IF customer thanks_goodbye_no THEN say goodbye
    support: 5
    probability: 1.0
    source: compiled
    evidence: [star-226#7, star-362#4, star-855#8]
  - rule: IF customer appreciate THEN say thank_you_and_goodbye
    support: 2
    probability: 1.0
    source: compiled
    evidence: [star-1108#7, star-1211#6, star-3634#3]
  - rule: IF customer fine_i_ve_just_read_on_a_blog_that_shayside_inn THEN say sorry_but_there_is_no_room_available_at_the_old
    support: 2
    probability: 1.0
    source: compiled
    evidence: [star-843#4, star-1358#4, star-1769#4]
  - rule: IF customer may_5th_actually_a_friend_recommended THEN say when_will_you_be_leaving_again
    support: 4
    probability: 1.0
    source: compiled
    evidence: [star-2473#3, star-3697#1, star-3725#1]
  - rule: IF customer old_town_inn_room THEN say what_time_would_you_like_us_to_provide
    support: 4
    probability: 0.5714
    alternatives: {right_please_let_us_know_your_request_now: 0.4286}
    source: compiled
    evidence: [star-220#3, star-266#2, star-289#3]
  - rule: IF customer old_town_inn_room, after what_hotel_are_you_currently_staying THEN say right_please_let_us_know_your_request_now
    support: 9
    probability: 0.3933
    alternatives: {what_time_would_you_like_us_to_provide: 0.3744, could_you_provide_your_room_number_please: 0.1162, could_i_get_your_name_please: 0.1092}
    source: compiled
    evidence: [star-289#3, star-434#2, star-537#3]
  - rule: IF customer looking_for_a_hilton_hotel_in_the_east_part THEN say hilton_hotel_has_an_average_rating
    support: 4
    probability: 0.6667
    alternatives: {found_hotel_located_north_average_rating: 0.3333}
    source: compiled
    evidence: [star-739#5, star-1101#2, star-1813#1]
  - rule: IF customer let_s_move_to_to_june_4th_to_27th THEN say sorry_but_there_is_no_room_available
    support: 2
    probability: 1.0
    source: compiled
    evidence: [star-1915#6, star-2828#5, star-3508#5]
  - rule: IF customer may_23rd THEN say may_i_have_your_name
    support: 2
    probability: 0.5
    alternatives: {sorry_but_your_booking_request_failed: 0.5}
    source: compiled
    evidence: [star-115#5, star-122#4, star-1135#3]
  - rule: IF unknown THEN say anything_else_that_i_can
    support: 25
    probability: 0.2155
    source: compiled
    evidence: [star-83#3, star-166#1, star-205#3]
  - rule: IF unknown, after what_time_would_you_like_us_to_provide THEN say request_has_been_submitted_successfully_a_member_450
    support: 20
    probability: 0.5994
    alternatives: {sorry_to_inform_you_that_your_request_could_not: 0.133}
    source: compiled
    evidence: [star-216#3, star-262#5, star-262#7]
  - rule: IF unknown, after when_will_you_be_leaving_again THEN say may_i_have_your_name
    support: 8
    probability: 0.2282
    alternatives: {available_would_you_like_me_to_book: 0.1964, sorry_but_there_is_no_room_available_at_the_old: 0.1585, alright_the_old_town_inn_ticks_all: 0.1217}
    source: compiled
    evidence: [star-729#4, star-2156#3, star-2857#5]
  - rule: IF unknown, after thank_you_and_goodbye THEN say thank_you_and_goodbye
    support: 10
    probability: 0.333
    alternatives: {sorry_but_there_is_no_room_available_at_the_old: 0.2037, good_bye: 0.1972}
    source: compiled
    evidence: [star-861#5, star-2014#11, star-2936#7]
  - rule: IF unknown, after what_price_range_are_you_looking THEN say any_preferences_ratingwise
    support: 3
    probability: 0.3588
    alternatives: {hotel_is_called: 0.2916, wait: 0.1281}
    source: compiled
    evidence: [star-1174#1, star-2203#2, star-3029#1]
  - rule: IF unknown, after found_located_north_price_category THEN say would_you_like_to_search_for_any_more_hotels
    support: 14
    probability: 0.5132
    alternatives: {anything_else_that_i_can: 0.1774, sorry_i_don_t_quite_understand_what_you_mean: 0.1011}
    source: compiled
    evidence: [star-1471#6, star-2074#5]
  - rule: IF unknown, after any_preferences_ratingwise THEN say what_price_range_are_you_looking
    support: 2
    probability: 0.5415
    source: compiled
    evidence: [star-1969#2, star-2203#1]
  - rule: IF unknown, after alright_the_shadyside_inn_ticks_all THEN say ve_successfully_completed_this_hotel_booking
    support: 25
    probability: 0.4228
    alternatives: {alright_the_old_town_inn_ticks_all: 0.1772, sorry_but_there_is_no_room_available_at_the_old: 0.1304, sorry_but_your_booking_request_failed: 0.1111}
    source: compiled
    evidence: [star-2160#6, star-4131#4]
  - rule: IF unknown, after any_requests THEN say sorry_but_there_is_no_room_available_at_the_old
    support: 10
    probability: 0.3231
    alternatives: {alright_the_old_town_inn_ticks_all: 0.2979, available_would_you_like_me_to_book: 0.1306}
    source: compiled
    evidence: [star-2231#1, star-4182#2]
  # topic rated
  - rule: IF customer thank, topic rated THEN say goodbye
    support: 97
    probability: 0.6338
    alternatives: {anything_else_that_i_can: 0.317}
    source: compiled
    evidence: [star-584#8, star-597#7, star-640#7]
  - rule: IF customer thank_2, topic rated THEN say goodbye
    support: 62
    probability: 0.567
    alternatives: {anything_else_that_i_can: 0.3722}
    source: compiled
    evidence: [star-946#7, star-1303#7, star-1362#1]
  - rule: IF customer no, topic rated THEN say goodbye
    support: 12
    probability: 0.2112
    alternatives: {hyatt_hotel_rating: 0.1335, anything_else_that_i_can: 0.1331, shadyside_inn_has_an_average_rating: 0.1288}
    source: compiled
    evidence: [star-1141#4, star-1303#1, star-1416#8]
  - rule: IF customer hyatt, topic rated THEN say hyatt_hotel_rating
    support: 6
    probability: 0.1905
    alternatives: {hilton_hotel_has_an_average_rating: 0.1733, shadyside_inn_has_an_average_rating: 0.1674, old_town_inn_has_an_average_rating: 0.1621}
    source: compiled
    evidence: [star-740#4, star-2565#4, star-3779#5]
  - rule: IF customer alright_i_read_on_a_blog_that_the_hilton_hotel, topic rated THEN say shadyside_inn_has_an_average_rating
    support: 2
    probability: 0.2076
    alternatives: {hilton_hotel_has_an_average_rating: 0.2072, hyatt_hotel_rating: 0.2022, old_town_inn_has_an_average_rating: 0.202}
    source: compiled
    evidence: [star-1127#2, star-1552#6]
  - rule: IF customer hilton_hotel, topic rated THEN say hilton_hotel_has_an_average_rating
    support: 5
    probability: 0.191
    alternatives: {hyatt_hotel_rating: 0.1715, shadyside_inn_has_an_average_rating: 0.1626, old_town_inn_has_an_average_rating: 0.1558}
    source: compiled
    evidence: [star-1141#2, star-1532#6, star-3098#2]
  - rule: IF customer want_to_stay_at_the_hilton_instead, topic rated THEN say hilton_hotel_has_an_average_rating
    support: 3
    probability: 0.1774
    alternatives: {hyatt_hotel_rating: 0.1692, shadyside_inn_has_an_average_rating: 0.1613, old_town_inn_has_an_average_rating: 0.1548}
    source: compiled
    evidence: [star-711#5, star-2352#6, star-4854#4]
  - rule: IF customer actually_now_that_i_think_about_it_my_friend, topic rated THEN say old_town_inn_has_an_average_rating
    support: 7
    probability: 0.1753
    alternatives: {shadyside_inn_has_an_average_rating: 0.1667, hyatt_hotel_rating: 0.1652, hilton_hotel_has_an_average_rating: 0.1555}
    source: compiled
    evidence: [star-739#2, star-766#7, star-902#4]
  - rule: IF customer actually_i_need_to_change_it_to_the_11th_22nd, topic rated THEN say hyatt_hotel_rating
    support: 3
    probability: 0.2571
    alternatives: {hilton_hotel_has_an_average_rating: 0.25, shadyside_inn_has_an_average_rating: 0.2364, old_town_inn_has_an_average_rating: 0.2242}
    source: compiled
    evidence: [star-2565#2]
  - rule: IF customer what_is_the_rating_for_hyatt_hotel_near, topic rated THEN say hyatt_hotel_rating
    support: 3
    probability: 0.1863
    alternatives: {hilton_hotel_has_an_average_rating: 0.1823, shadyside_inn_has_an_average_rating: 0.1717, old_town_inn_has_an_average_rating: 0.1654}
    source: compiled
    evidence: [star-889#0, star-1301#4, star-4379#6]
  - rule: IF customer ugh_ok_my_boyfriend_just_told_me_he_hates, topic rated THEN say hilton_hotel_has_an_average_rating
    support: 2
    probability: 0.1845
    alternatives: {shadyside_inn_has_an_average_rating: 0.1819, hyatt_hotel_rating: 0.1772, old_town_inn_has_an_average_rating: 0.1669}
    source: compiled
    evidence: [star-1186#5, star-1207#4]
  - rule: IF customer shadyside_inn_near_the_south_part_of_town, topic rated THEN say hyatt_hotel_rating
    support: 6
    probability: 0.1812
    alternatives: {shadyside_inn_has_an_average_rating: 0.1809, hilton_hotel_has_an_average_rating: 0.1727, old_town_inn_has_an_average_rating: 0.1718}
    source: compiled
    evidence: [star-1127#7, star-1894#6, star-2494#6]
  - rule: IF customer would_like_to_search_for_hilton_hotel, topic rated THEN say hyatt_hotel_rating
    support: 5
    probability: 0.1799
    alternatives: {hilton_hotel_has_an_average_rating: 0.1782, shadyside_inn_has_an_average_rating: 0.1607, old_town_inn_has_an_average_rating: 0.1552}
    source: compiled
    evidence: [star-650#4, star-650#5, star-692#6]
  - rule: IF customer great_thanks_a_lot, topic rated THEN say goodbye
    support: 5
    probability: 0.5379
    alternatives: {anything_else_that_i_can: 0.3833}
    source: compiled
    evidence: [star-961#7, star-2260#7, star-4278#7]
  - rule: IF customer thank_you_very_much, topic rated THEN say goodbye
    support: 3
    probability: 0.249
    alternatives: {anything_else_that_i_can: 0.2417, old_town_inn_has_an_average_rating: 0.1321, shadyside_inn_has_an_average_rating: 0.1156}
    source: compiled
    evidence: [star-998#5, star-4476#7]
  # topic closing
  - rule: IF customer room, topic closing THEN say sorry_but_there_is_no_room_available_at_the_old
    support: 41
    probability: 0.1371
    alternatives: {alright_the_old_town_inn_ticks_all: 0.1312, sorry_but_there_is_no_room_available: 0.1259, sorry_but_there_is_no_room_available_dates: 0.1235}
    source: compiled
    evidence: [star-373#6, star-472#1, star-861#1]
  - rule: IF customer thanks_for_your_help, topic closing THEN say thank_you_and_goodbye
    support: 93
    probability: 0.4521
    alternatives: {anything_else_that_i_can: 0.2361, good_bye: 0.1165}
    source: compiled
    evidence: [star-70#5, star-86#6, star-129#4]
  - rule: IF customer no, topic closing THEN say thank_you_and_goodbye
    support: 14
    probability: 0.0948
    source: compiled
    evidence: [star-35#5, star-115#6, star-194#5]
  - rule: IF customer what_about_the_old_town_inn, topic closing THEN say sorry_but_there_is_no_room_available_at_the_old
    support: 9
    probability: 0.1376
    alternatives: {alright_the_old_town_inn_ticks_all: 0.1368, alright_the_shadyside_inn_ticks_all: 0.1026}
    source: compiled
    evidence: [star-1126#7, star-1134#3, star-1778#4]
  - rule: IF customer thank_3, topic closing THEN say thank_you_and_goodbye
    support: 28
    probability: 0.3912
    alternatives: {anything_else_that_i_can: 0.2634, good_bye: 0.1006}
    source: compiled
    evidence: [star-861#4, star-861#6, star-1778#7]
  - rule: IF customer what_about_the_one, topic closing THEN say sorry_but_there_is_no_room_available
    support: 5
    probability: 0.127
    alternatives: {sorry_but_there_is_no_room_available_at_the_old: 0.1265, can_i_book_this_room: 0.1233, alright_the_old_town_inn_ticks_all: 0.1205}
    source: compiled
    evidence: [star-843#6, star-1167#4, star-1915#4]
  - rule: IF customer hyatt, topic closing THEN say sorry_but_there_is_no_room_available
    support: 8
    probability: 0.1074
    alternatives: {can_i_book_this_room: 0.1016}
    source: compiled
    evidence: [star-855#6, star-1167#3, star-2082#2]
  - rule: IF customer shadyside_inn, topic closing THEN say sorry_but_there_is_no_room_available_dates
    support: 5
    probability: 0.0885
    source: compiled
    evidence: [star-641#5, star-734#1, star-3899#3]
  - rule: IF customer partner_is_not_a_fan_of_the_franchise_can, topic closing THEN say sorry_but_there_is_no_room_available_at_the_old
    support: 4
    probability: 0.135
    alternatives: {alright_the_old_town_inn_ticks_all: 0.1263, alright_the_shadyside_inn_ticks_all: 0.1116, sorry_but_there_is_no_room_available: 0.1106}
    source: compiled
    evidence: [star-1778#5, star-2607#3]
  - rule: IF customer need_to_make_a_service_request, topic closing THEN say sorry_but_there_is_no_room_available_at_the_old
    support: 2
    probability: 0.1378
    alternatives: {alright_the_old_town_inn_ticks_all: 0.1283, sorry_but_there_is_no_room_available: 0.11, alright_the_shadyside_inn_ticks_all: 0.1095}
    source: compiled
    evidence: [star-2312#5]
  - rule: IF customer old_town_inn_in_the_south_part, topic closing THEN say sorry_but_there_is_no_room_available_at_the_old
    support: 5
    probability: 0.1798
    alternatives: {alright_the_old_town_inn_ticks_all: 0.1745, alright_the_shadyside_inn_ticks_all: 0.1288, sorry_but_there_is_no_room_available_dates: 0.125}
    source: compiled
    evidence: [star-861#3]
  - rule: IF customer name_is_mark_i_want_to_reserve_a_room, topic closing THEN say sorry_but_there_is_no_room_available_at_the_old
    support: 2
    probability: 0.0958
    source: compiled
    evidence: [star-1940#5, star-4370#1, star-4446#0]
  - rule: IF customer actually_i_change_my_mind_i_want_to_stay, topic closing THEN say sorry_but_there_is_no_room_available
    support: 6
    probability: 0.0969
    source: compiled
    evidence: [star-594#3, star-1168#3, star-1404#1]
  - rule: IF customer looking_for_the_hyatt_hotel_near_the_center, topic closing THEN say can_i_book_this_room
    support: 3
    probability: 0.1169
    alternatives: {sorry_but_there_is_no_room_available: 0.1056}
    source: compiled
    evidence: [star-1134#5, star-1875#5, star-2344#0]
  - rule: IF customer no_that_s_all_i_needed, topic closing THEN say thank_you_and_goodbye
    support: 8
    probability: 0.4855
    alternatives: {anything_else_that_i_can: 0.194, good_bye: 0.1254}
    source: compiled
    evidence: [star-3429#5, star-3725#7, star-4386#4]
  - rule: IF customer may_5th_actually_a_friend_recommended, topic closing THEN say alright_the_shadyside_inn_ticks_all
    support: 2
    probability: 0.134
    alternatives: {sorry_but_there_is_no_room_available_dates: 0.1314, sorry_but_there_is_no_room_available_at_the_old: 0.1215, sorry_but_there_is_no_room_available: 0.1186}
    source: compiled
    evidence: [star-2473#3, star-3781#1]
  # topic opening
  - rule: IF customer great_travel_blog_that_i_rely, topic opening THEN say may_i_have_your_name
    support: 8
    probability: 0.1549
    alternatives: {when_are_you_arriving: 0.1527, what_hotel_would_you_like_to_stay: 0.1186}
    source: compiled
    evidence: [star-925#4, star-989#4, star-1308#4]
  - rule: IF customer now_i_just_got_a_text_from_my_partner_saying, topic opening THEN say may_i_have_your_name
    support: 16
    probability: 0.1608
    alternatives: {when_are_you_arriving: 0.1543, what_hotel_would_you_like_to_stay: 0.1135}
    source: compiled
    evidence: [star-729#5, star-812#5, star-1343#4]
  - rule: IF customer alright_i_read_on_a_blog_that_the_hilton_hotel, topic opening THEN say when_are_you_arriving
    support: 5
    probability: 0.1623
    alternatives: {may_i_have_your_name: 0.1568, what_hotel_would_you_like_to_stay: 0.1134}
    source: compiled
    evidence: [star-1378#3, star-3142#3, star-4827#3]
  - rule: IF customer hilton_hotel, topic opening THEN say when_are_you_arriving
    support: 9
    probability: 0.1606
    alternatives: {may_i_have_your_name: 0.1576, what_hotel_would_you_like_to_stay: 0.1113}
    source: compiled
    evidence: [star-663#0, star-812#2, star-1090#3]
  - rule: IF customer ve_changed_my_mind_and_want_to_stay, topic opening THEN say when_are_you_arriving
    support: 7
    probability: 0.1673
    alternatives: {may_i_have_your_name: 0.1651, what_hotel_would_you_like_to_stay: 0.1134}
    source: compiled
    evidence: [star-868#1, star-1533#1, star-2743#1]
  - rule: IF customer want_to_stay_at_the_hilton_instead, topic opening THEN say may_i_have_your_name
    support: 6
    probability: 0.1743
    alternatives: {when_are_you_arriving: 0.1441, what_hotel_would_you_like_to_stay: 0.1051}
    source: compiled
    evidence: [star-663#2, star-791#1, star-843#3]
  - rule: IF customer need_to_find_a_hotel_can_you_help, topic opening THEN say what_hotel_would_you_like_to_stay
    support: 3
    probability: 0.1457
    alternatives: {when_are_you_arriving: 0.1303, may_i_have_your_name: 0.1285}
    source: compiled
    evidence: [star-1127#0, star-3098#0, star-4490#1]
  - rule: IF customer old_town_inn_in_the_south_part, topic opening THEN say when_are_you_arriving
    support: 4
    probability: 0.2046
    alternatives: {may_i_have_your_name: 0.1909, what_hotel_would_you_like_to_stay: 0.1353, any_special_requests: 0.107}
    source: compiled
    evidence: [star-115#3, star-2806#1, star-4117#2]
  - rule: IF customer shadyside_inn_359, topic opening THEN say when_are_you_arriving
    support: 4
    probability: 0.1611
    alternatives: {may_i_have_your_name: 0.1566, what_hotel_would_you_like_to_stay: 0.1128}
    source: compiled
    evidence: [star-1451#4, star-2725#2, star-3599#3]
  - rule: IF customer dope_blog_and_it_said_to_check_out, topic opening THEN say when_are_you_arriving
    support: 6
    probability: 0.1698
    alternatives: {may_i_have_your_name: 0.1506, what_hotel_would_you_like_to_stay: 0.1155}
    source: compiled
    evidence: [star-589#3, star-589#4, star-2828#3]
  - rule: IF customer wait_i_just_remembered_a_friend_recommended, topic opening THEN say when_are_you_arriving
    support: 6
    probability: 0.1769
    alternatives: {may_i_have_your_name: 0.1633, what_hotel_would_you_like_to_stay: 0.118}
    source: compiled
    evidence: [star-373#3, star-729#1, star-3030#3]
  - rule: IF customer reserve_a_room_at_hyatt_hotel_from_may_4th, topic opening THEN say may_i_have_your_name
    support: 6
    probability: 0.204
    alternatives: {when_are_you_arriving: 0.1382}
    source: compiled
    evidence: [star-78#3, star-587#0, star-641#1]
  - rule: IF customer hello_my_name_is_angela_and_i_would_like_to_make, topic opening THEN say may_i_have_your_name
    support: 3
    probability: 0.1985
    alternatives: {when_are_you_arriving: 0.1435}
    source: compiled
    evidence: [star-409#0, star-1778#0, star-2543#0]
  - rule: IF customer fine_i_ve_just_read_on_a_blog_that_shayside_inn, topic opening THEN say may_i_have_your_name
    support: 2
    probability: 0.181
    alternatives: {when_are_you_arriving: 0.1536, what_hotel_would_you_like_to_stay: 0.1029}
    source: compiled
    evidence: [star-843#4, star-3999#3, star-4259#3]
  # topic category
  - rule: IF customer rating_hotel_part_of_town, topic category THEN say found_located_north_price_category
    support: 50
    probability: 0.3076
    alternatives: {found_inn_located_north_it_is_in_the_expensive: 0.2113, found_inn_located_north_it_is_in_the_cheap_price: 0.1462}
    source: compiled
    evidence: [star-652#6, star-760#2, star-855#4]
  - rule: IF customer what_about_the_old_town_inn, topic category THEN say found_located_north_price_category
    support: 7
    probability: 0.2464
    alternatives: {found_inn_located_north_it_is_in_the_expensive: 0.2007, found_inn_located_north_it_is_in_the_cheap_price: 0.1487, found_inn_located_south_it_is_in_the_cheap_price: 0.1073}
    source: compiled
    evidence: [star-692#2, star-1471#7, star-2553#4]
  - rule: IF customer hilton_hotel_part_of_town, topic category THEN say found_located_north_price_category
    support: 13
    probability: 0.3133
    alternatives: {found_inn_located_north_it_is_in_the_expensive: 0.2037, found_inn_located_north_it_is_in_the_cheap_price: 0.1395}
    source: compiled
    evidence: [star-690#4, star-3756#3]
  - rule: IF customer what_about_the_one, topic category THEN say found_located_north_price_category
    support: 12
    probability: 0.2764
    alternatives: {found_inn_located_north_it_is_in_the_expensive: 0.2076, found_inn_located_north_it_is_in_the_cheap_price: 0.1436, found_inn_located_south_it_is_in_the_cheap_price: 0.1034}
    source: compiled
    evidence: [star-690#3, star-760#3, star-855#3]
  - rule: IF customer hyatt, topic category THEN say found_located_north_price_category
    support: 4
    probability: 0.334
    alternatives: {found_inn_located_north_it_is_in_the_expensive: 0.2041, found_inn_located_north_it_is_in_the_cheap_price: 0.1397}
    source: compiled
    evidence: [star-1096#4]
  - rule: IF customer can_you_also_search_for_the_shadyside_inn, topic category THEN say found_located_north_price_category
    support: 3
    probability: 0.2478
    alternatives: {found_inn_located_north_it_is_in_the_expensive: 0.1976, found_inn_located_west_it_is_in_the_cheap_price: 0.1822, found_inn_located_north_it_is_in_the_cheap_price: 0.1375}
    source: compiled
    evidence: [star-1150#6, star-4766#6]
  - rule: IF customer partner_is_not_a_fan_of_the_franchise_can, topic category THEN say found_located_north_price_category
    support: 8
    probability: 0.263
    alternatives: {found_inn_located_north_it_is_in_the_expensive: 0.1987, found_inn_located_north_it_is_in_the_cheap_price: 0.1354, found_inn_located_west_it_is_in_the_cheap_price: 0.1212}
    source: compiled
    evidence: [star-652#4, star-1405#4, star-2317#4]
  - rule: IF customer hilton_in_the_east, topic category THEN say found_located_north_price_category
    support: 8
    probability: 0.3208
    alternatives: {found_inn_located_north_it_is_in_the_expensive: 0.2051, found_inn_located_north_it_is_in_the_cheap_price: 0.1413}
    source: compiled
    evidence: [star-2203#6]
  - rule: IF customer check_whether_part_of_town_and_note_down, topic category THEN say found_located_north_price_category
    support: 3
    probability: 0.2705
    alternatives: {found_inn_located_north_it_is_in_the_expensive: 0.2207, found_inn_located_north_it_is_in_the_cheap_price: 0.1429, found_inn_located_south_it_is_in_the_cheap_price: 0.1345}
    source: compiled
    evidence: [star-1405#2, star-1405#3, star-3491#3]
  - rule: IF customer shadyside_inn_in_the_east_part_of_town, topic category THEN say found_located_north_price_category
    support: 4
    probability: 0.2466
    alternatives: {found_inn_located_north_it_is_in_the_expensive: 0.1996, found_inn_located_north_it_is_in_the_cheap_price: 0.1366, found_inn_located_south_it_is_in_the_cheap_price: 0.1271}
    source: compiled
    evidence: [star-3621#2, star-4026#2, star-4026#4]
  - rule: IF customer what_can_you_tell_me_about_east, topic category THEN say found_located_north_price_category
    support: 3
    probability: 0.274
    alternatives: {found_inn_located_north_it_is_in_the_expensive: 0.2094, found_inn_located_north_it_is_in_the_cheap_price: 0.1656, found_inn_located_south_it_is_in_the_cheap_price: 0.107}
    source: compiled
    evidence: [star-2203#5]
  - rule: IF customer ugh_i_just_remembered_my_boyfriend_doesn_hyatt, topic category THEN say found_located_north_price_category
    support: 5
    probability: 0.35
    alternatives: {found_inn_located_north_it_is_in_the_expensive: 0.2181, found_inn_located_north_it_is_in_the_cheap_price: 0.1464}
    source: compiled
    evidence: [star-1471#5, star-2999#4]
  - rule: IF customer remembered_that_the_west_part_of_town_is_pretty, topic category THEN say found_located_north_price_category
    support: 5
    probability: 0.2799
    alternatives: {found_inn_located_north_it_is_in_the_expensive: 0.1974, found_inn_located_north_it_is_in_the_cheap_price: 0.1324, found_inn_located_south_it_is_in_the_cheap_price: 0.1269}
    source: compiled
    evidence: [star-690#2, star-2553#2]
  # topic door
  - rule: IF customer what_about_the_old_town_inn, topic door THEN say what_time_would_you_like_us_to_provide
    support: 4
    probability: 0.3049
    alternatives: {could_i_get_your_name_please: 0.259, right_please_let_us_know_your_request_now: 0.2524, could_you_provide_your_room_number_please: 0.1668}
    source: compiled
    evidence: [star-2807#3, star-2901#5]
  - rule: IF customer mark, topic door THEN say what_hotel_are_you_currently_staying
    support: 9
    probability: 0.2029
    alternatives: {what_time_would_you_like_us_to_provide: 0.1086, right_please_let_us_know_your_request_now: 0.1058, request_has_been_submitted_successfully_a_member: 0.101}
    source: compiled
    evidence: [star-262#2, star-434#4, star-544#4]
  - rule: IF customer hyatt, topic door THEN say what_time_would_you_like_us_to_provide
    support: 3
    probability: 0.1876
    alternatives: {what_hotel_are_you_currently_staying: 0.1793, right_please_let_us_know_your_request_now: 0.165, could_i_get_your_name_please: 0.1545}
    source: compiled
    evidence: [star-539#2, star-2823#1]
  - rule: IF customer ben, topic door THEN say what_hotel_are_you_currently_staying
    support: 8
    probability: 0.2305
    alternatives: {what_time_would_you_like_us_to_provide: 0.1456, right_please_let_us_know_your_request_now: 0.1227, request_has_been_submitted_successfully_a_member: 0.1032}
    source: compiled
    evidence: [star-160#1, star-289#2, star-1777#1]
  - rule: IF customer shadyside_inn, topic door THEN say what_time_would_you_like_us_to_provide
    support: 5
    probability: 0.1594
    alternatives: {right_please_let_us_know_your_request_now: 0.1347, could_i_get_your_name_please: 0.1288, what_hotel_are_you_currently_staying: 0.1068}
    source: compiled
    evidence: [star-35#2, star-160#2, star-288#2]
  - rule: IF customer angela, topic door THEN say what_hotel_are_you_currently_staying
    support: 4
    probability: 0.2179
    alternatives: {what_time_would_you_like_us_to_provide: 0.1625, right_please_let_us_know_your_request_now: 0.1379, request_has_been_submitted_successfully_a_member: 0.1106}
    source: compiled
    evidence: [star-166#3, star-535#2]
  - rule: IF customer hilton_hotel, topic door THEN say what_time_would_you_like_us_to_provide
    support: 3
    probability: 0.206
    alternatives: {what_hotel_are_you_currently_staying: 0.2014, right_please_let_us_know_your_request_now: 0.1871, could_i_get_your_name_please: 0.1451}
    source: compiled
    evidence: [star-3930#2]
  - rule: IF customer name_is_ben, topic door THEN say what_hotel_are_you_currently_staying
    support: 5
    probability: 0.2312
    alternatives: {what_time_would_you_like_us_to_provide: 0.1222, right_please_let_us_know_your_request_now: 0.1164, request_has_been_submitted_successfully_a_member: 0.1036}
    source: compiled
    evidence: [star-86#2, star-321#2, star-2014#1]
  - rule: IF customer name_is_mark, topic door THEN say what_hotel_are_you_currently_staying
    support: 5
    probability: 0.2268
    alternatives: {what_time_would_you_like_us_to_provide: 0.1132, right_please_let_us_know_your_request_now: 0.1084}
    source: compiled
    evidence: [star-129#2, star-537#2, star-2372#0]
actions:
  thank:
    role: customer
    says:
      - No thank you. Goodbye.
      - That is all thanks.
      - No thank you
      - No thanks, bye!
      - No that's it. Thanks
      - That's all. thanks!
      - no that will be all
      - Nope, thank you.
    size: 184
    examples:
      - That is all.
      - thanks, bye
      - No thats it thanks! Bye!
      - thats all
      - No, that will be all today.
  room:
    role: customer
    says:
      - Hi I need to make a reservation at Shadyside Inn.
      - I want to reserve a room at the Shadyside Inn from May 9th to 18th.
      - HI I would like to make a reservation at the Hilton
      - Hi I would like to book a room at the Hyatt Hotel from May 9th to 25th
      - I want to make a reservation at Old Town Inn from May 5th to 25th.
      - I want to book a room at the Hyatt Hotel
      - Hi. I need a room at the Hyatt from 5/15 to 5/17 please
    size: 173
    examples:
      - I want to reserve a room at the Shadyside Inn.
      - I would like to make a reservation
      - I would like to book a room at the Shadyside inn
      - I'd like to reserve a room at the Hilton Hotel.
      - I want to book a room
  hello:
    role: customer
    says: Hello
    size: 161
    examples:
      - Hello there.
  don_t_really_want_to_go_to_london_brother:
    role: customer
    says:
      - Yes. I don't really want to go to London because my partner's brother is a bit of a show-off, but obviously I'll be going to the wedding.
      - That's too bad. I don't even want to go to London for this wedding, my girlfriends brother is such a show off, but we have to be there. Well, let me talk to my girlfriend and I will contact you later about making new reservations. Thanks
      - great! i really don't wont to go to this wedding but i guess since he is my brother
    size: 153
    examples:
      - I don't really want to go to London because my partner's brother is a bit of a show-off, but obviously I'll be going to the wedding.
      - That's too bad. I don't even want to go to London for this wedding, my boyfriends brother is such a show off, but we have to be there. Well, let me talk to my boyfriend and I will contact you later about making new reservations. Thanks
      - Yes, please. I don't really want to go to London because my partner's brother is a bit of a show-off, but obviously I'll be going to the wedding.
      - Please try again. I don't really want to go to London because my partner's brother is a bit of a show-off, but obviously I'll be going to the wedding.
      - Thanks.... I don't really want to go to London because my partner's brother is a bit of a show-off but obviously I'll be going to the wedding. Thanks for your help.
  rating_hotel_part_of_town:
    role: customer
    says:
      - Can you tell me the rating of the Hilton Hotel in the north part of town?
      - Please compare the rating of the Shadyside Inn to that of the Hyatt Hotel in the Center part of town
      - What is the rating of the Hyatt Hotel in the East part of town?
      - I just remembered my friend stayed at the Hyatt before. What is the rating of the Hyatt in the North?
      - My partner doesn't like the franchise that the Hyatt belongs to. What's the rating of the Shadyside Inn in the East?
      - North part of town is noisy, what about the east side?
    size: 153
    examples:
      - Now Can you tell me the rating of the Hilton Hotel in the center part of town?
      - I just remembered the Center is noisy. Is there a Shadyside Inn in the North?
  thanks_for_your_help:
    role: customer
    says:
      - Okay, thanks for your help.
      - Thanks so much!
      - Great, thanks for all your help.
      - Thank you for your help.
      - Thanks for all the help, that's all I need!
      - Thank you! That's all I needed. Goodbye--
      - Thank you for your help. Goodbye.
      - Ah good, thats it for now thanks for the info
    size: 116
    examples:
      - Thanks for your help
      - okay thanks so much
      - Great, thanks so much for your help!
      - Thanks for all the help!
      - No, thank you. That's all I needed. Goodbye.
  thanks:
    role: customer
    says:
      - thanks
      - I see.
      - ok great, thanks
      - That's too bad. Thanks anyways
      - ok
      - perfect thanks
    size: 99
    examples:
      - That's too bad.
  please:
    role: customer
    says:
      - Yes please.
      - 'yes'
      - Yes, please book it.
      - Yeah. I don't even wanna go to this stupid wedding. But yeah, book it please.
      - yes go ahead.
    size: 92
  great_travel_blog_that_i_rely:
    role: customer
    says: There is this great travel blog that I rely on and it has never let me down on my journeys.
    size: 84
    examples:
      - There's this great travel blog that I rely on and that it has never let me down on my journeys.
  now_i_just_got_a_text_from_my_partner_saying:
    role: customer
    says:
      - Well now I just got a text from my partner saying his brother invited us to his wedding in London on the 30th and he booked a flight! I guess we will have to change the reservation to the 12th-21st of the following month.
      - No, wait. I remember my friend stayed at a Hilton in another town, but I read on a blog that Shadyside Inn is the most authentic. Let's look at that one.
    size: 84
  thank_2:
    role: customer
    says:
      - Thank you
      - Thank you so much!
      - Thank you, have a great day!
    size: 73
  need_reservation:
    role: customer
    says:
      - Hi. I need a hotel reservation.
      - i want to make a reservation at Shadyside Inn from May 15th to 22nd.
      - I need to reserve a room at the Old Town Inn.
      - I wanna book a hotel please
    size: 58
    examples:
      - Hi i need a reservation
      - Hello. I'd like to make a reservation at Shadyside Inn from May 9th to 22nd.
      - Hi, I need to reserve a room at the Old Town Inn for May.
      - I'd like to book a hotel please
      - Hello, I need to reserve a room at the Shadyside Inn.
  thanks_anyway:
    role: customer
    says:
      - ok. Thanks anyway.
      - ok thats fine. goodbye
    size: 53
    examples:
      - thanks anyway
      - Ok that's fine
      - Oh, ok that's fine
      - ok thanks anyways
  'no':
    role: customer
    says: 'no'
    size: 44
  what_about_the_old_town_inn:
    role: customer
    says: What about the Old Town Inn in the East part of town
    size: 41
    examples:
      - What about the Old Town Inn in the East?
      - What about the Old Town Inn in the Center?
      - rating of the Old Town Inn in the Center part of town?
  thanks_goodbye:
    role: customer
    says:
      - goodbye
      - That's okay, thanks for trying. Goodbye
      - Thats okay. Thanks anyway. Goodbye.
      - OK, then nevermind. Good bye
    size: 41
    examples:
      - That is okay Thanks for trying. Goodbye.
      - Okay. Thanks anyway. Goodbye.
      - Okay. Goodbye
      - okay, thanks for trying
  remebered_a_friend_stayed_at_the_old_town_inn:
    role: customer
    says: Oh I remebered a friend stayed at the Old Town Inn before, how is the rating for that?
    size: 38
  what_is_the_rating_inn_in_the_west_part_of_town:
    role: customer
    says: What is the rating of the Shadyside Inn in the West part of town?
    size: 37
    examples:
      - What is the rating of Old Town Inn in the West part of town?
      - what's the rating of the Old Town Inn in the West part of town
      - Is there a Shadyside Inn in the West part of town?
      - Is there a Shadyside Inn in the West part of town and what is its rating?
      - What is the rating of Old Town Inn in the Center part of town?
  hilton_hotel_part_of_town:
    role: customer
    says:
      - What's the rating for the Hilton in the West?
      - Rating of Hilton Hotel in the Center part of town?
      - OH man, I just remember from a previous visit that the Center of town is typically very noisy. Make sure to check whether there is a Hilton Hotel in the East part of town and tell me its raiting
    size: 37
    examples:
      - What about the Hilton in the West?
      - Hilton Hotel. In the Center part of town.
      - just remember from a previous visit that the South of town is typically very noisy. Is there an Old Town Inn in the Center part of town and what the rating
      - rating of Hilton Hotel in the North part of town?
      - How about the Hilton Hotel in the Center part of town?
  read_in_a_blog_the_west_of_town_is_trendy:
    role: customer
    says: I read in a blog the West of town is trendy. Is there a Hyatt Hotel there?
    size: 36
  no_omg_i_just_got_a_text_the_wedding_in_london:
    role: customer
    says: No, omg I just got a text. The wedding in London has been moved. I need to change my reservation to June 11th through the 16th.
    size: 34
  thank_3:
    role: customer
    says:
      - okay, thank you
      - Okay cool. Thanks for the help.
      - Alright thanks
    size: 34
    examples:
      - Great.
      - cool thanks for your help
      - alright. Thank you
      - okay, great
      - okay thanks
  mark:
    role: customer
    says: Mark
    size: 32
  hi:
    role: customer
    says: Hi
    size: 32
    examples:
      - hi there
  would_like_to_request_extra_towels_please:
    role: customer
    says: I would like to request extra towels please.
    size: 31
  what_about_the_one:
    role: customer
    says: What about the one in the East?
    size: 31
    examples:
      - What about the one in the west
      - what about the one in the south?
      - What about the one in the North? I heard it's very trendy.
  hyatt:
    role: customer
    says: Hyatt
    size: 31
  rating_of_the_hilton_hotel_in_the_south_part:
    role: customer
    says: What about the rating of the Hilton Hotel in the South part of town?
    size: 30
    examples:
      - Hilton Hotel in the South part of town?
      - Rating of the Hyatt Hotel in the South part of town?
      - What is the rating of the Hilton Hotel near the South part of town?
      - I need to know the rating of the Hilton Hotel near the south part of town please.
  alexis:
    role: customer
    says: Alexis
    size: 29
  ben:
    role: customer
    says: Ben
    size: 28
    examples:
      - It's Ben.
  john:
    role: customer
    says: John
    size: 27
  would_like_to_change_my_reservation_to_9th_26th:
    role: customer
    says: I would like to change my reservation to 9th-26th the following month.
    size: 26
  alright_i_read_on_a_blog_that_the_hilton_hotel:
    role: customer
    says: It's alright. I read on a blog that the Hilton Hotel is better. I'd like to stay there instead.
    size: 26
  sounds_good:
    role: customer
    says: That sounds good.
    size: 25
    examples:
      - sounds good
      - That sounds good to me!
      - Ok that sounds good, thank you
  can_you_also_search_for_the_shadyside_inn:
    role: customer
    says: Oh okay can you also search for the Shadyside Inn on the west side?
    size: 25
  shadyside_inn:
    role: customer
    says: I am in the shadyside Inn
    size: 25
  would_love_to_have_a_balcony_please:
    role: customer
    says: I would love to have a balcony, please!
    size: 24
  angela:
    role: customer
    says: Angela
    size: 23
  ben_you_know_what_i_just_remembered_my_friend:
    role: customer
    says: Ben. You know what I just remembered my friend recommended the hilton. Can I look there instead?
    size: 23
  hilton_hotel:
    role: customer
    says: The Hilton Hotel.
    size: 22
    examples:
      - Hilton Hotel
      - The Hilton.
  partner_is_not_a_fan_of_the_franchise_can:
    role: customer
    says: My partner is not a fan of the franchise. Can you check the Hilton Hotel in the West?
    size: 22
    examples:
      - My partner is not a fan of the franchise. Can you check Old Town Inn in the West?
  hilton_in_the_east:
    role: customer
    says:
      - and the Hilton in the East?
      - 4 okay nice. I just remembered my partner isn't a fan of that franchise - what's the ratting of the hilton hotel in the west part?
    size: 21
    examples:
      - How about the Hilton in the East?
  actually_my_friend_recommended_instead:
    role: customer
    says: Actually, my friend recommended the Hyatt, book that instead
    size: 20
    examples:
      - Actually my friend recommends the Hilton instead.
  hi_what_is_the_rating_center:
    role: customer
    says: hi what is the rating of the old town inn in center
    size: 20
    examples:
      - hi, what is the rating of the hilton in center
      - yeah what is the rating of the old town inn in north
  ve_changed_my_mind_and_want_to_stay:
    role: customer
    says: I've changed my mind and want to stay at Shadyside Inn.
    size: 19
    examples:
      - I change my mind and want to stay at Shadyside Inn.
      - I've changed my mind and want to stay at the Hyatt.
      - I've changed my mind and want to stay at Old Town Inn.
      - I've changed my mind and want to stay at Hyatt Hotel
      - I've changed my mind and want to stay at Hilton Hotel.
      - I've changed your mind and want to stay at Shadyside Inn.
  want_to_stay_at_the_hilton_instead:
    role: customer
    says: I want to stay at the Hilton instead.
    size: 19
  hi_find_a_moderate_hotel_with_a_rating_higher:
    role: customer
    says: Hi I need to find a moderate hotel with a rating higher than 2.
    size: 17
    examples:
      - hi I want to find a moderate hotel with a rating higher than 5
  medium_rare_steak_and_glass_of_red_wine:
    role: customer
    says: I'd like to order a medium-rare steak and glass of red wine
    size: 17
    examples:
      - I'd like to order a medium-rare steak and glass of red wine for 4PM
      - I would like to order a medium rare steak and a glass of red wine
      - I need a medium rare steak and a glass of red wine, please.
  actually_now_that_i_think_about_it_my_friend:
    role: customer
    says: Actually now that I think about it, my friend stayed at Old Town Inn - can I stay there instead?
    size: 17
  need_to_make_a_service_request:
    role: customer
    says: I need to make a service request.
    size: 16
    examples:
      - I need to make a service request. Can you help?
      - Hi, I need to make a service request. Can you help me please?
  name_want_to_reserve_a_room_at_the_hilton_hotel:
    role: customer
    says: My name is Ben. I want to reserve a room at the Hilton Hotel from May 1st to 18th.
    size: 16
    examples:
      - My name is John and I want to reserve a room at the Hilton Hotel from May 1st to 30th.
  hi_there_i_am_looking_for_a_hilton_hotel_near:
    role: customer
    says: Hi there! I am looking for a Hilton Hotel near the west part of town.
    size: 16
  remembered_west_is_a_bit_noisy_can_you_check:
    role: customer
    says: Ah i just remembered west is a bit noisy can you check the center of the town please
    size: 16
  what_s_it_s_rating:
    role: customer
    says: What's it's rating?
    size: 15
  want_to_know_the_rating:
    role: customer
    says: I want to know the rating of the one on the center
    size: 15
    examples:
      - I wanted to know the rating of the Hilton Hotel
  check_whether_part_of_town_and_note_down:
    role: customer
    says: check whether there is a Shadyside Inn in the North part of town and note down its rating
    size: 15
    examples:
      - check whether there is a Shadyside Inn in the West part of town and note down its rating.
      - check whether there is a Old Town Inn in the South part of town and note down its rating
      - check whether there is a Hyatt Hotel in the South part of town and note down its rating
      - check whether there is a Hyatt Hotel in the West part of town and note down its rating
      - I remember reading on a blog that the North of town is very trendy at the moment, check whether there is a Old Town Inn in the North part of town and note down its rating
      - I remember reading on a blog that the North of town is very trendy at the moment, check whether there is a Hilton Hotel in the North part of town and note down its rating.
  search_near_part_of_town_and_note_its_rating:
    role: customer
    says: Search for Hyatt Hotel near the West part of town and note its rating
    size: 15
    examples:
      - Search for Shadyside Inn near the Center part of town and note its rating.
      - I want to search for Shadyside Inn near the south part of town and note its rating
  name_is_ben:
    role: customer
    says: My name is Ben.
    size: 15
  need_to_find_a_hotel_can_you_help:
    role: customer
    says: I need to find a hotel can you help me?
    size: 15
    examples:
      - I need to find a hotel.
      - I need to find out the rating of a hotel can you help me?
  actually_i_need_to_change_it_to_the_11th_22nd:
    role: customer
    says: Actually I need to change it to the 11th-22nd
    size: 15
  what_about_the_shadyside_inn_part_of_town:
    role: customer
    says: What about the Shadyside Inn in the Center part of town
    size: 15
    examples:
      - What about the Shadyside Inn in the North part of town and its rating
      - what about the Shadyside Inn near the west part of town
  need_more_towels:
    role: customer
    says: I need more towels, please.
    size: 14
    examples:
      - I need more towels
      - So I need more towels.
      - Hello. I need more towels in room 351
  may_3rd_to_16th:
    role: customer
    says: May 3rd to 16th
    size: 14
  what_about_hear_that_part_is_very_trendy:
    role: customer
    says: What about in the North? I hear that part is very trendy these days
    size: 14
    examples:
      - What about in the South? I hear that part is very trendy these days
  what_is_the_rating_for_hyatt_hotel_near:
    role: customer
    says: What is the rating for Hyatt Hotel near the North part of town?
    size: 14
  can_we_try_old_town_inn_instead:
    role: customer
    says: OK, can we try Old Town Inn instead then?
    size: 14
  old_town_inn_in_the_south_part:
    role: customer
    says: Hi, Is there an Old Town Inn in the south part of town?
    size: 13
    examples:
      - Is there an Old Town Inn in the South part of town? What is its rating?
      - Is there an Old Town Inn near the South part of Town?
      - is there an old town inn in south?
      - Is there an Old Town Inn in the Center part of town? What is its rating?
  shadyside_inn_in_the_east_part_of_town:
    role: customer
    says: Is there a Shadyside Inn in the East part of town?
    size: 13
  what_can_you_tell_me_about_east:
    role: customer
    says: What can you tell me about the Old Town Inn in the East?
    size: 13
    examples:
      - What can you tell me about the Hilton in the East?
      - Can you tell me about old town inn on the east part of town
  book_a_room_at_at_old_town_inn_from_may:
    role: customer
    says: I'd like to book a room at at Old Town Inn from May 5th to 21st.
    size: 13
  ben_i_would_like_to_stay_at_the_hilton_hotel:
    role: customer
    says: It's Ben. I would like to stay at the Hilton Hotel.
    size: 13
  would_like_to_search_for_hyatt_hotel_near_part:
    role: customer
    says: I would like to search for Hyatt Hotel near the West part of town and get its rating
    size: 13
    examples:
      - '*I would like to search for Hyatt Hotel near the East part of town'
      - I would like to search for a Hyatt Hotel near the Center part of town. What is its rating?
  ugh_ok_my_boyfriend_just_told_me_he_hates:
    role: customer
    says: ugh ok my boyfriend just told me he hates hiltons. is the shadyside inn in north a good option?
    size: 13
  wow_ok_is_there_any_other_hilton_in_the_west:
    role: customer
    says: Oh wow, ok, is there any other Hilton in the west part with a higher rating than 4?
    size: 12
  heard_the_west_part_of_town_is_quite_trendy:
    role: customer
    says: I heard the West part of town is quite trendy right now, is there a Hyatt there and what's its rating?
    size: 12
  rating_of_old_town_inn_near_the_south:
    role: customer
    says: What is the rating of Old Town Inn near the South part of town?
    size: 12
    examples:
      - What is the rating of Old Town Inn near the East?
      - I want to know the rating of Old Town Inn near the South part of town
      - I'd like to know the rating of Old Town Inn near the south part of town
      - I need the rating of Old Town Inn on the South part of town
  order_a_cheeseburger_fries_and_two_beers:
    role: customer
    says: I would like to order a cheeseburger, fries and two beers.
    size: 12
    examples:
      - I'd like to order a cheeseburger, fries and two beers..
  name_is_angela:
    role: customer
    says: My name is Angela.
    size: 12
    examples:
      - Sure my name is Angela.
  would_like_to_change_that_to_the_old_town_inn:
    role: customer
    says: I would like to change that to the Old Town Inn please
    size: 12
    examples:
      - Angela and i would like to change the hotel to the Old Town Inn
  not_the_biggest_fan_of_hilton_is_there_a_hyatt:
    role: customer
    says: I'm not the biggest fan of Hilton. Is there a Hyatt on the East and its rating?
    size: 12
  would_like_two_beds_please:
    role: customer
    says: Yes I would like two beds please
    size: 12
  ugh_i_just_remembered_my_boyfriend_doesn_hyatt:
    role: customer
    says: ugh I just remembered my boyfriend doesn't like the old town inns. How about the hyatt in north
    size: 12
    examples:
      - ugh I just remembered my boyfriend doesn't like that franchise. what is the rating of the hyatt in south
  name_is_mark_i_want_to_reserve_a_room:
    role: customer
    says: My name is Mark I want to reserve a room at the Shadyside Inn from May 13th to the 16th
    size: 12
  what_about_the_15th_to_the_23rd_i_have_to_go:
    role: customer
    says: okay what about the 15th to the 23rd I have to go to a wedding
    size: 12
  name_is_mark:
    role: customer
    says: My name is Mark.
    size: 11
  try_to_find_hotel_in_the_same_part_of_town:
    role: customer
    says: try to find another hotel in the same part of town, but with higher rating.
    size: 11
    examples:
      - Can we try to find a hotel in the same part of town but with a higher rating, please!
  hilton_in_room_301:
    role: customer
    says: I am at the Hilton in room 301
    size: 11
    examples:
      - The Hilton Hotel in room 301
  hi_i_need_help_looking_for_a_hotel:
    role: customer
    says: Hi, I need help looking for a hotel.
    size: 11
  would_like_to_make_a_service_request:
    role: customer
    says: I would like to make a service request for 3 pm.
    size: 11
    examples:
      - I would like to make a service request for 10pm
      - I would like to make a service request for more towels.
      - I would like to make a service request for 6 am
  want_a_room_at_the_hilton:
    role: customer
    says: I want a room at the Hilton.
    size: 11
    examples:
      - I want a room at the Shadyside.
      - I'm Alexis and I want a room at the Hilton Hotel.
  need_it_fixed_immediately:
    role: customer
    says: The AC isn't working in my room. I need it fixed immediately!.
    size: 11
    examples:
      - I need it fixed immediately!
  sure_it_s_mark:
    role: customer
    says: Sure, it's Mark.
    size: 11
  would_like_to_request_a_rating_for_the_hyatt:
    role: customer
    says: I would like to request a rating for the Hyatt hotel on the south side of town
    size: 11
  shadyside_inn_359:
    role: customer
    says: I'm at the Shadyside Inn, room 359.
    size: 11
    examples:
      - I'm at the Shadyside Inn
  hi_i_m_looking_for_a_moderate_hotel_here_in_town:
    role: customer
    says: Hi, I'm looking for a moderate hotel here in town.
    size: 11
  pm_please:
    role: customer
    says: 5 pm please.
    size: 10
  dope_blog_and_it_said_to_check_out:
    role: customer
    says: Well I follow this dope travel blog and it said to check out the Hilton Hotel
    size: 10
    examples:
      - I use this dope blog and it said to check out Old Town Inn.
  changed_my_mind_get_me_hilton_hotel:
    role: customer
    says: Sorry I changed my mind get me Hilton hotel
    size: 10
    examples:
      - I've changed my mind get me Hilton hotel
  partner_actually_doesn_t_like_hilton_what_about:
    role: customer
    says: My partner actually doesn't like Hilton. what about Old Town Inn in the West?
    size: 10
  can_you_get_the_rating_town_near_part:
    role: customer
    says: now can you get the rating for the Old Town Inn near the north part of town
    size: 10
    examples:
      - now can you get the rating for the Old Town Inn near the south part of town
      - can you get the rating for the Old Town Inn near the Center part of town
      - Can I get the rating for the Hyatt Hotel near the North part of town
  can_shadyside_inn_in_the_north_now:
    role: customer
    says: Can I get the rating of the Shadyside inn in the north now?
    size: 10
    examples:
      - Can you check the Shadyside Inn in the north now
  name_is_ben_i_would_like_to_request_a_two_bed:
    role: customer
    says: My name is Ben, I would like to request a two bed room from May 7th-19th.
    size: 10
  name_is_angela_and_i_am_staying_in_room_351:
    role: customer
    says: My name is Angela and I am staying in room 351. the AC is not working.
    size: 10
  may_12th_and_leaving_20th:
    role: customer
    says: May 12th and leaving on May 20th.
    size: 10
  actually_it_was_an_old_town_in_in_a_different:
    role: customer
    says: actually, it was an old town in in a different city, i whant Hyatt hotel its more authentic
    size: 10
  hi_can_you_help_me_reserve_a_room:
    role: customer
    says: Hi can you help me reserve a room?
    size: 9
    examples:
      - Hi, can you help me reserve a room at Old town Inn?
      - Can you help me reserve a room at the Old Town Inn.
  shadyside_inn_near_the_south_part_of_town:
    role: customer
    says: Shadyside Inn near the south part of town and please let me know the rating.
    size: 9
  would_like_to_search_for_hilton_hotel:
    role: customer
    says: I would like to search for Hilton Hotel on the East Side
    size: 9
  staying_in_room_483:
    role: customer
    says: Hi, my name is Ben and I'm staying in room 483 of the Hilton Hotel.
    size: 9
    examples:
      - I am staying in room 483 of the Shadyside Inn.
  won_t_do_i_ve_heard_good_things_about:
    role: customer
    says: That won't do. I've heard good things about the North side of town. Is there a Hyatt up there?
    size: 9
  may_30th:
    role: customer
    says: May 30th
    size: 9
  may_14th_to_17th:
    role: customer
    says: Ah, yes from May 14th to 17th
    size: 9
  hello_can_you_help_hotel:
    role: customer
    says: Hello, can you help me find a hotel?
    size: 8
    examples:
      - hello can you help me?
      - Hello can you help me at the Hyatt Hotel?
  great_thanks_a_lot:
    role: customer
    says: Great! Thanks a lot.
    size: 8
    examples:
      - Ok great thanks a lot
      - Thanks a lot!
  actually_i_change_my_mind_i_want_to_stay:
    role: customer
    says: Actually, I change my mind, I want to stay at the Hilton Hotel.
    size: 8
  remembered_that_center_is_kind_of_a_noisy:
    role: customer
    says: I just remembered that Center is kind of a noisy location. Is there a Hyatt in the East?
    size: 8
  what_part_of_town:
    role: customer
    says: what part of town is it in?
    size: 8
    examples:
      - What part of the town is it in?
      - What area of town is it in?
  staying_in_room_450_at_old_town_inn:
    role: customer
    says: I'm staying in room 450 at Old Town Inn.
    size: 8
  looking_for_the_hyatt_hotel_near_the_center:
    role: customer
    says: I'm looking for the Hyatt hotel near the center of town.
    size: 8
  hey_i_need_a_rating_for_a_hotel_please:
    role: customer
    says: Hey I need a rating for a hotel please!
    size: 8
  wait_i_just_remembered_a_friend_recommended:
    role: customer
    says: Wait I just remembered a friend recommended the Old Town Inn. I want to stay there.
    size: 8
  actually_my_wife_hates_old_town_inns:
    role: customer
    says: Actually my wife hates Old Town Inns, how is th Hyatt hotel in the west side
    size: 8
  hilton_hotel_near_the_east_part_of_town:
    role: customer
    says: Hilton Hotel near the East part of town. I also need to know the rating please.
    size: 8
  remembered_that_the_west_part_of_town_is_pretty:
    role: customer
    says: I just remembered that the West part of town is pretty noisy. Can you check and see if there is a Hyatt Hotel in the East part of town and let me know what its rating is?
    size: 8
  reserve_a_room_at_hyatt_hotel_from_may_4th:
    role: customer
    says: Hi I'd like to reserve a room at Hyatt Hotel from May 4th to 31st.
    size: 8
    examples:
      - I'll like to reserve a room at the Hilton Hotel from May 4th to 19th
      - My name is Mark. I want to reserve a room at the Hyatt Hotel from May 4th to 17th.
  starting_on_may_6th_to_the_29th:
    role: customer
    says: starting on May 6th to the 29th
    size: 8
  name_is_alexis:
    role: customer
    says: My name is Alexis
    size: 7
    examples:
      - I would like a reservation for Old Town Inn, My name is Alexis
  name_is_john:
    role: customer
    says: My name is John.
    size: 7
    examples:
      - Sure. My name is John.
  name_s_angela_but_you_know_what_actually_i_think:
    role: customer
    says: My name's Angela. But you know what, actually, I think I'd rather stay at the Hilton.
    size: 7
  need_to_search_for_a_hilton_in_the_north_part:
    role: customer
    says: I need to search for a hilton in the north part of town
    size: 7
  may_5th_and_i_ll_be_staying_till_the_19th:
    role: customer
    says: May 5th and I'll be staying till the 19th.
    size: 7
  no_that_s_all_i_needed:
    role: customer
    says: No, that's all I needed
    size: 6
    examples:
      - No, that's all I need.
      - No, that's all I needed. Goodbye robot!
      - Great, that's all I need to know.
  thank_you_very_much:
    role: customer
    says: Thank you very much.
    size: 6
    examples:
      - Thank you very much. Goodbye.
  great_thanks_for_your_help:
    role: customer
    says: okay great! Thanks for your help
    size: 6
    examples:
      - okay, great! thanks for your help today
      - That sounds great. Thanks for your help!
  actually_the_west_of_town_is_trendy_search:
    role: customer
    says: Actually the west of town is trendy. Search there
    size: 6
  would_like_to_search_for_shadyside_inn_near:
    role: customer
    says: I would like to search for Shadyside Inn near the Center part of town and get the rating
    size: 6
  can_you_give_me_rating_of_hilton_hotel:
    role: customer
    says: can you give me rating of Hilton Hotel in the West my friend likes it there
    size: 6
  hi_i_m_looking_for_the_rating_of_a_hotel:
    role: customer
    says: Hi, I'm looking for the rating of a hotel in the south part of town.
    size: 6
    examples:
      - Hi, I am looking for the rating of a hotel.
  hello_my_name_is_angela_and_i_would_like_to_make:
    role: customer
    says: Hello my name is Angela and i would like to make a reservation at Hilton Hotel from May 1st to 20th
    size: 6
  name_is_john_i_want_a_reservation_at_hilton:
    role: customer
    says: My name is John. I want a reservation at Hilton from May 2nd - 27th.
    size: 6
  can_you_help_me_make_a_reservation:
    role: customer
    says: Hi, can you help me make a reservation?
    size: 5
    examples:
      - Can you help me make a reservation at Shadyside Inn?
      - Hello, can you help me make a reservation at the Old Town Inn? My name is John.
  thanks_goodbye_no:
    role: customer
    says: No thanks. Goodbye!
    size: 5
    examples:
      - Thanks. Goodbye
  appreciate:
    role: customer
    says: That's it! I appreciate it.
    size: 5
  fine_i_ve_just_read_on_a_blog_that_shayside_inn:
    role: customer
    says: That's fine, I've just read on a blog that Shayside Inn is the place to stay! I want to stay there on the same dates.
    size: 5
  may_5th_actually_a_friend_recommended:
    role: customer
    says: May 5th. Actually a friend recommended the Shadyside Inn, let me do that one instead.
    size: 5
  old_town_inn_room:
    role: customer
    says: Old Town Inn room 351
    size: 5
    examples:
      - Old Town Inn room 359
  looking_for_a_hilton_hotel_in_the_east_part:
    role: customer
    says: I'm looking for a Hilton Hotel in the East part of town. Can you tell me its rating?
    size: 5
  let_s_move_to_to_june_4th_to_27th:
    role: customer
    says: Let's move to to June 4th to 27th
    size: 5
  may_23rd:
    role: customer
    says: May 23rd
    size: 5
  anything_else_that_i_can:
    role: agent
    says: Is there anything else that I can do for you?
    size: 333
  thank_you_and_goodbye:
    role: agent
    says: Thank you and goodbye.
    size: 254
  may_i_have_your_name:
    role: agent
    says: May I have your name, please?
    size: 200
    examples:
      - May I have your name ?
      - your name please
  hello_how_can_i_help:
    role: agent
    says: Hello, how can I help?
    size: 193
    examples:
      - Hello, how can I help you?
      - How can I help
      - How can I help you?
      - Hello, how can I help you today?
  goodbye:
    role: agent
    says: Goodbye!
    size: 169
  ve_successfully_completed_this_hotel_booking:
    role: agent
    says: OK, I've successfully completed this Hotel booking for you!
    size: 148
  old_town_inn_has_an_average_rating:
    role: agent
    says:
      - The 'Old Town Inn' has an average rating of 1
      - The 'Old Town Inn' has an average rating of 5
      - The 'Old Town Inn' has an average rating of 4
      - The 'Old Town Inn' has an average rating of 3
      - The 'Old Town Inn' has an average rating of 2
    size: 137
    examples:
      - Old Town Inn East has an average rating of 5.
  hilton_hotel_has_an_average_rating:
    role: agent
    says:
      - The 'Hilton Hotel' has an average rating of 4
      - The 'Hilton Hotel' has an average rating of 5
      - The 'Hilton Hotel' has an average rating of 1
      - The 'Hilton Hotel' has an average rating of 2
      - The 'Hilton Hotel' has an average rating of 3
      - The Hyatt in the East is rated a 4
    size: 134
    examples:
      - The Shadyside Inn in the East is rated a 5
  hyatt_hotel_rating:
    role: agent
    says:
      - The 'Hyatt Hotel' has an average rating of 1
      - The 'Hyatt Hotel' has an average rating of 2
      - The 'Hyatt Hotel' has an average rating of 3
      - The 'Hyatt Hotel' has an average rating of 5
      - The 'Hyatt Hotel' has an average rating of 4
      - The Hyatt has a rating of 4.
      - The Hyatt Hotel in the center of town has a rating of 5
    size: 130
    examples:
      - It has an average rating of 3.
      - Hyatt has a rating of 1
  shadyside_inn_has_an_average_rating:
    role: agent
    says:
      - The 'Shadyside Inn' has an average rating of 5
      - The 'Shadyside Inn' has an average rating of 2
      - The 'Shadyside Inn' has an average rating of 3
      - The 'Shadyside Inn' has an average rating of 1
      - The 'Shadyside Inn' has an average rating of 4
    size: 127
  when_are_you_arriving:
    role: agent
    says: When are you arriving?
    size: 117
    examples:
      - Yes. When are you arriving?
  sorry_but_your_booking_request_failed:
    role: agent
    says: I'm sorry, but your booking request failed.
    size: 90
  sorry_but_there_is_no_room_available_at_the_old:
    role: agent
    says: I'm very sorry, but there is no room available at the Old Town Inn for your requested dates.
    size: 81
  what_hotel_would_you_like_to_stay:
    role: agent
    says: What hotel would you like to stay at?
    size: 80
  alright_the_old_town_inn_ticks_all:
    role: agent
    says: Alright, the Old Town Inn ticks all of your boxes, can I book this room for you?
    size: 80
  sorry_but_there_is_no_room_available:
    role: agent
    says: I'm very sorry, but there is no room available at the Hyatt Hotel for your requested dates.
    size: 80
  would_you_like_to_search_for_any_more_hotels:
    role: agent
    says: Would you like to search for any more hotels?
    size: 76
  can_i_book_this_room:
    role: agent
    says: Alright, the Hyatt Hotel ticks all of your boxes, can I book this room for you?
    size: 76
    examples:
      - Can I book this room for you?
  alright_the_hilton_hotel_ticks_all_of_your_boxes:
    role: agent
    says: Alright, the Hilton Hotel ticks all of your boxes, can I book this room for you?
    size: 73
  alright_the_shadyside_inn_ticks_all:
    role: agent
    says: Alright, the Shadyside Inn ticks all of your boxes, can I book this room for you?
    size: 70
  sorry_but_there_is_no_room_available_dates:
    role: agent
    says: I'm very sorry, but there is no room available at the Shadyside Inn for your requested dates.
    size: 68
  sorry_but_there_is_no_room_available_requested:
    role: agent
    says: I'm very sorry, but there is no room available at the Hilton Hotel for your requested dates.
    size: 62
  what_hotel_are_you_currently_staying:
    role: agent
    says: At what hotel are you currently staying?
    size: 42
  when_will_you_be_leaving_again:
    role: agent
    says: When will you be leaving again?
    size: 40
  found_located_center_price_category:
    role: agent
    says:
      - OK, I have found the 'Hyatt Hotel', located Center. It is in the Cheap price category and has an average rating of 1.
      - OK, I have found the 'Hyatt Hotel', located Center. It is in the Moderate price category and has an average rating of 1.
      - OK, I have found the 'Shadyside Inn', located Center. It is in the Expensive price category and has an average rating of 4.
    size: 40
    examples:
      - OK, I have found the 'Hyatt Hotel', located Center. It is in the Cheap price category and has an average rating of 5.
      - OK, I have found the 'Hyatt Hotel', located Center. It is in the Moderate price category and has an average rating of 2.
      - OK, I have found the 'Shadyside Inn', located Center. It is in the Expensive price category and has an average rating of 1.
      - OK, I have found the 'Hyatt Hotel', located Center. It is in the Cheap price category and has an average rating of 2.
      - OK, I have found the 'Hilton Hotel', located Center. It is in the Moderate price category and has an average rating of 4.
      - OK, I have found the 'Old Town Inn', located Center. It is in the Expensive price category and has an average rating of 4.
      - OK, I have found the 'Hyatt Hotel', located Center. It is in the Cheap price category and has an average rating of 4.
      - OK, I have found the 'Hyatt Hotel', located Center. It is in the Cheap price category and has an average rating of 3.
  sorry_i_don_t_quite_understand_what_you_mean:
    role: agent
    says: I am sorry, I don't quite understand what you mean. I am only able to help you search for hotels.
    size: 35
  what_time_would_you_like_us_to_provide:
    role: agent
    says: At what time would you like us to provide the service?
    size: 35
  could_i_get_your_name_please:
    role: agent
    says: Could I get your name, please?
    size: 31
  found_located_north_price_category:
    role: agent
    says:
      - OK, I have found the 'Hyatt Hotel', located North. It is in the Cheap price category and has an average rating of 4.
      - OK, I have found the 'Hilton Hotel', located North. It is in the Moderate price category and has an average rating of 5.
    size: 31
    examples:
      - OK, I have found the 'Hyatt Hotel', located North. It is in the Cheap price category and has an average rating of 1.
      - OK, I have found the 'Hilton Hotel', located North. It is in the Moderate price category and has an average rating of 1.
      - OK, I have found the 'Hyatt Hotel', located North. It is in the Cheap price category and has an average rating of 5.
      - OK, I have found the 'Shadyside Inn', located North. It is in the Moderate price category and has an average rating of 5.
      - OK, I have found the 'Hyatt Hotel', located North. It is in the Cheap price category and has an average rating of 2.
      - OK, I have found the 'Hyatt Hotel', located North. It is in the Moderate price category and has an average rating of 4.
      - OK, I have found the 'Hilton Hotel', located North. It is in the Cheap price category and has an average rating of 4.
      - OK, I have found the 'Hyatt Hotel', located North. It is in the Moderate price category and has an average rating of 3.
  right_please_let_us_know_your_request_now:
    role: agent
    says: Right, please let us know your request now.
    size: 24
  any_special_requests:
    role: agent
    says: Do you have any special requests?
    size: 24
    examples:
      - Do you have any special requests for the room?
      - Do you have any special requests for your room?
  available_would_you_like_me_to_book:
    role: agent
    says: The room is available. Would you like me to book it?
    size: 23
    examples:
      - Your room is available. Would you like me to book it for you?
      - The Hyatt is available. Would you like me to book it?
      - Available would you like me to book
      - Would you like me to book it?
      - Alright. The Hyatt Hotel is available. Would you like me to book that for you?
  sorry_to_inform_you_that_your_request_could_not:
    role: agent
    says: I am sorry to inform you that your request could not be processed at this time.
    size: 21
  can_narrow_the_search_down_by_name_of_the_hotel:
    role: agent
    says: I can narrow the search down by name of the hotel, its location, price or rating.
    size: 21
  sorry_i_don_t_quite_understand_what:
    role: agent
    says: I am sorry, I don't quite understand what you mean. I am only able to help you reserve a hotel room.
    size: 20
  what_price_range_are_you_looking:
    role: agent
    says: What price range are you looking for?
    size: 19
  any_particular_location_you_would_like_to_stay:
    role: agent
    says: Any particular location you would like to stay at?
    size: 18
  found_located_west_it_is_in_the_expensive_price:
    role: agent
    says: OK, I have found the 'Hilton Hotel', located West. It is in the Expensive price category and has an average rating of 5.
    size: 18
    examples:
      - OK, I have found the 'Hilton Hotel', located West. It is in the Expensive price category and has an average rating of 4.
      - OK, I have found the 'Hilton Hotel', located West. It is in the Expensive price category and has an average rating of 3.
      - OK, I have found the 'Hyatt Hotel', located West. It is in the Expensive price category and has an average rating of 5.
      - OK, I have found the 'Hyatt Hotel', located West. It is in the Expensive price category and has an average rating of 2.
      - OK, I have found the 'Shadyside Inn', located West. It is in the Expensive price category and has an average rating of 1.
      - OK, I have found the 'Old Town Inn', located West. It is in the Expensive price category and has an average rating of 4.
      - OK, I have found the 'Hyatt Hotel', located West. It is in the Expensive price category and has an average rating of 3.
  found_hotel_located_south_it_is_in_the_cheap:
    role: agent
    says: OK, I have found the 'Hyatt Hotel', located South. It is in the Cheap price category and has an average rating of 3.
    size: 16
    examples:
      - OK, I have found the 'Hyatt Hotel', located South. It is in the Cheap price category and has an average rating of 5.
      - OK, I have found the 'Hyatt Hotel', located South. It is in the Cheap price category and has an average rating of 2.
      - OK, I have found the 'Hilton Hotel', located South. It is in the Cheap price category and has an average rating of 3.
      - OK, I have found the 'Hilton Hotel', located South. It is in the Cheap price category and has an average rating of 4.
      - OK, I have found the 'Hyatt Hotel', located South. It is in the Cheap price category and has an average rating of 4.
      - OK, I have found the 'Hilton Hotel', located South. It is in the Cheap price category and has an average rating of 5.
      - OK, I have found the 'Hilton Hotel', located South. It is in the Cheap price category and has an average rating of 1.
  found_hotel_located_north_average_rating:
    role: agent
    says:
      - OK, I have found the 'Hyatt Hotel', located North. It is in the Expensive price category and has an average rating of 5.
      - The Hyatt in the north has an average rating of 1. Can I look up anything else?
    size: 16
    examples:
      - OK, I have found the 'Hyatt Hotel', located North. It is in the Expensive price category and has an average rating of 3.
      - OK, I have found the 'Hyatt Hotel', located North. It is in the Expensive price category and has an average rating of 1.
      - OK, I have found the 'Hilton Hotel', located North. It is in the Expensive price category and has an average rating of 5.
      - OK, I have found the 'Hilton Hotel', located North. It is in the Expensive price category and has an average rating of 1.
  unfortunately_there_are_no_hotels_that_match:
    role: agent
    says: Unfortunately there are no hotels that match your search. Would you like to change any of your criteria?
    size: 15
  found_hotel_located_center:
    role: agent
    says: OK, I have found the 'Hyatt Hotel', located Center. It is in the Expensive price category and has an average rating of 4.
    size: 15
    examples:
      - OK, I have found the 'Hyatt Hotel', located Center. It is in the Expensive price category and has an average rating of 1.
      - OK, I have found the 'Hilton Hotel', located Center. It is in the Expensive price category and has an average rating of 1.
      - OK, I have found the 'Hilton Hotel', located Center. It is in the Expensive price category and has an average rating of 3.
      - OK, I have found the 'Hyatt Hotel', located Center. It is in the Expensive price category and has an average rating of 5.
      - OK, I have found the 'Hyatt Hotel', located Center. It is in the Expensive price category and has an average rating of 3.
      - OK, I have found the 'Hilton Hotel', located Center. It is in the Expensive price category and has an average rating of 4.
      - OK, I have found the 'Hilton Hotel', located Center. It is in the Expensive price category and has an average rating of 5.
  request_has_been_submitted_successfully_a_member:
    role: agent
    says: Your request has been submitted successfully. A member of the service team will knock on the door of room 351 at 6 am!
    size: 15
    examples:
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 351 at 9 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 351 at 4 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 351 at 6 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 351 at 5 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 351 at 3 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 351 at 8 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 351 at 12 am!
  can_i_have_your_name_please:
    role: agent
    says: Hello, can I have your name please?
    size: 14
    examples:
      - OK, can I have your name please?
      - Can I have your name, please.
  found_hotel_located_east_it_is_in_the_moderate:
    role: agent
    says: OK, I have found the 'Hyatt Hotel', located East. It is in the Moderate price category and has an average rating of 2.
    size: 14
    examples:
      - OK, I have found the 'Hyatt Hotel', located East. It is in the Moderate price category and has an average rating of 5.
      - OK, I have found the 'Hyatt Hotel', located East. It is in the Moderate price category and has an average rating of 3.
      - OK, I have found the 'Hilton Hotel', located East. It is in the Moderate price category and has an average rating of 4.
      - OK, I have found the 'Hyatt Hotel', located East. It is in the Moderate price category and has an average rating of 1.
      - OK, I have found the 'Hyatt Hotel', located East. It is in the Moderate price category and has an average rating of 4.
      - OK, I have found the 'Hilton Hotel', located East. It is in the Moderate price category and has an average rating of 5.
      - OK, I have found the 'Hilton Hotel', located East. It is in the Moderate price category and has an average rating of 1.
  'yes':
    role: agent
    says: 'Yes'
    size: 13
  any_requests:
    role: agent
    says: Do you have any requests?
    size: 13
    examples:
      - Do you have any requests for your room?
      - any requests
  anything_else_i_can_help:
    role: agent
    says: You're welcome. Is there anything else I can help you with?
    size: 13
    examples:
      - Is there anything else I can help you with?
      - Anything else I can help you with?
  hotel_is_south:
    role: agent
    says: The hotel is South
    size: 13
  request_has_been_submitted_successfully_a_member_450:
    role: agent
    says: Your request has been submitted successfully. A member of the service team will knock on the door of room 450 at 5 pm!
    size: 13
    examples:
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 450 at 1 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 450 at 6 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 450 at 9 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 450 at 1 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 450 at 4 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 450 at 3 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 450 at 6 am!
  can_i_help_you_with_anything_else:
    role: agent
    says: You're welcome. Can I help you with anything else?
    size: 12
    examples:
      - Can I help you with anything else?
      - Reservation confirmed. Can I help you with anything else?
  found_hotel_located_east_it_is_in_the_expensive:
    role: agent
    says: OK, I have found the 'Hilton Hotel', located East. It is in the Expensive price category and has an average rating of 3.
    size: 12
    examples:
      - OK, I have found the 'Hyatt Hotel', located East. It is in the Expensive price category and has an average rating of 3.
      - OK, I have found the 'Hilton Hotel', located East. It is in the Expensive price category and has an average rating of 5.
      - OK, I have found the 'Hilton Hotel', located East. It is in the Expensive price category and has an average rating of 1.
      - OK, I have found the 'Hilton Hotel', located East. It is in the Expensive price category and has an average rating of 4.
      - OK, I have found the 'Hyatt Hotel', located East. It is in the Expensive price category and has an average rating of 1.
      - OK, I have found the 'Hyatt Hotel', located East. It is in the Expensive price category and has an average rating of 4.
  dates_do_you_want_to_book:
    role: agent
    says: Yes, what dates do you want to book?
    size: 11
    examples:
      - Hyatt is available for those dates, do you want to book?
  any_customer_requests:
    role: agent
    says: Do you have any customer requests?
    size: 11
    examples:
      - Do you have any customer request?
  available_then_should_i_book:
    role: agent
    says: The Hyatt is available then. Should I book it for you?
    size: 11
    examples:
      - It is available should I book it?
  found_inn_located_east_it_is_in_the_cheap_price:
    role: agent
    says: OK, I have found the 'Shadyside Inn', located East. It is in the Cheap price category and has an average rating of 2.
    size: 11
    examples:
      - OK, I have found the 'Shadyside Inn', located East. It is in the Cheap price category and has an average rating of 1.
      - OK, I have found the 'Old Town Inn', located East. It is in the Cheap price category and has an average rating of 5.
      - OK, I have found the 'Shadyside Inn', located East. It is in the Cheap price category and has an average rating of 5.
      - OK, I have found the 'Shadyside Inn', located East. It is in the Cheap price category and has an average rating of 3.
      - OK, I have found the 'Old Town Inn', located East. It is in the Cheap price category and has an average rating of 2.
      - OK, I have found the 'Old Town Inn', located East. It is in the Cheap price category and has an average rating of 1.
      - OK, I have found the 'Old Town Inn', located East. It is in the Cheap price category and has an average rating of 3.
  found_hotel_located_south_it_is_in_the_expensive:
    role: agent
    says: OK, I have found the 'Hyatt Hotel', located South. It is in the Expensive price category and has an average rating of 5.
    size: 11
    examples:
      - OK, I have found the 'Hilton Hotel', located South. It is in the Expensive price category and has an average rating of 3.
      - OK, I have found the 'Hyatt Hotel', located South. It is in the Expensive price category and has an average rating of 1.
      - OK, I have found the 'Hyatt Hotel', located South. It is in the Expensive price category and has an average rating of 2.
      - OK, I have found the 'Hilton Hotel', located South. It is in the Expensive price category and has an average rating of 1.
      - OK, I have found the 'Hilton Hotel', located South. It is in the Expensive price category and has an average rating of 2.
  found_inn_located_north_it_is_in_the_expensive:
    role: agent
    says: OK, I have found the 'Shadyside Inn', located North. It is in the Expensive price category and has an average rating of 2.
    size: 11
    examples:
      - OK, I have found the 'Old Town Inn', located North. It is in the Expensive price category and has an average rating of 1.
      - OK, I have found the 'Shadyside Inn', located North. It is in the Expensive price category and has an average rating of 1.
      - OK, I have found the 'Shadyside Inn', located North. It is in the Expensive price category and has an average rating of 4.
      - OK, I have found the 'Shadyside Inn', located North. It is in the Expensive price category and has an average rating of 3.
      - OK, I have found the 'Old Town Inn', located North. It is in the Expensive price category and has an average rating of 2.
      - OK, I have found the 'Old Town Inn', located North. It is in the Expensive price category and has an average rating of 3.
  start_and_end_dates:
    role: agent
    says: start and end dates
    size: 10
    examples:
      - Start and end date?
      - Start and end day
  could_you_provide_your_room_number_please:
    role: agent
    says: Could you provide your room number, please?
    size: 10
  any_preferences_ratingwise:
    role: agent
    says: Do you have any preferences ratingwise?
    size: 10
  inn_is_in_the_cheap_price_range:
    role: agent
    says: The 'Old Town Inn' is in the Cheap price range
    size: 10
    examples:
      - The 'Hilton Hotel' is in the Cheap price range
      - The 'Shadyside Inn' is in the Cheap price range
      - The 'Old Town Inn' is in the Cheap price range, and has an average rating of 1.
  request_has_been_submitted_successfully_a_member_483:
    role: agent
    says: Your request has been submitted successfully. A member of the service team will knock on the door of room 483 at 3 am!
    size: 10
    examples:
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 483 at 3 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 483 at 4 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 483 at 1 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 483 at 8 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 483 at 7 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 483 at 8 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 483 at 11 pm!
  request_has_been_submitted_successfully_a_member_301:
    role: agent
    says: Your request has been submitted successfully. A member of the service team will knock on the door of room 301 at 1 pm!
    size: 10
    examples:
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 301 at 12 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 301 at 3 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 301 at 8 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 301 at 10 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 301 at 5 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 301 at 11 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 483 at 10 pm!
  request_has_been_submitted_successfully_a_member_359:
    role: agent
    says: Your request has been submitted successfully. A member of the service team will knock on the door of room 359 at 6 pm!
    size: 10
    examples:
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 359 at 6 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 359 at 3 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 359 at 1 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 359 at 2 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 359 at 9 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 359 at 4 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 359 at 11 am!
  moderate_price_range:
    role: agent
    says: The 'Old Town Inn' is in the Moderate price range
    size: 9
    examples:
      - The 'Shadyside Inn' is in the Moderate price range
      - The 'Hilton Hotel' is in the Moderate price range
      - The 'Hyatt Hotel' is in the Moderate price range
  found_hotel_located_west_it_is_in_the_moderate:
    role: agent
    says: OK, I have found the 'Hyatt Hotel', located West. It is in the Moderate price category and has an average rating of 2.
    size: 9
    examples:
      - OK, I have found the 'Hyatt Hotel', located West. It is in the Moderate price category and has an average rating of 5.
      - OK, I have found the 'Hyatt Hotel', located West. It is in the Moderate price category and has an average rating of 4.
      - OK, I have found the 'Hyatt Hotel', located West. It is in the Moderate price category and has an average rating of 3.
      - OK, I have found the 'Hilton Hotel', located West. It is in the Moderate price category and has an average rating of 2.
      - OK, I have found the 'Hilton Hotel', located West. It is in the Moderate price category and has an average rating of 3.
  found_inn_located_west_it_is_in_the_moderate:
    role: agent
    says: OK, I have found the 'Shadyside Inn', located West. It is in the Moderate price category and has an average rating of 2.
    size: 9
    examples:
      - OK, I have found the 'Old Town Inn', located West. It is in the Moderate price category and has an average rating of 3.
      - OK, I have found the 'Shadyside Inn', located West. It is in the Moderate price category and has an average rating of 4.
      - OK, I have found the 'Shadyside Inn', located West. It is in the Moderate price category and has an average rating of 3.
      - OK, I have found the 'Old Town Inn', located West. It is in the Moderate price category and has an average rating of 5.
      - OK, I have found the 'Old Town Inn', located West. It is in the Moderate price category and has an average rating of 4.
  found_inn_located_west_it_is_in_the_cheap_price:
    role: agent
    says: OK, I have found the 'Old Town Inn', located West. It is in the Cheap price category and has an average rating of 5.
    size: 9
    examples:
      - OK, I have found the 'Shadyside Inn', located West. It is in the Cheap price category and has an average rating of 2.
      - OK, I have found the 'Old Town Inn', located West. It is in the Cheap price category and has an average rating of 2.
      - OK, I have found the 'Old Town Inn', located West. It is in the Cheap price category and has an average rating of 3.
      - OK, I have found the 'Shadyside Inn', located West. It is in the Cheap price category and has an average rating of 1.
      - OK, I have found the 'Shadyside Inn', located West. It is in the Cheap price category and has an average rating of 3.
  found_hotel_located_east_it_is_in_the_cheap:
    role: agent
    says: OK, I have found the 'Hilton Hotel', located East. It is in the Cheap price category and has an average rating of 3.
    size: 9
    examples:
      - OK, I have found the 'Hilton Hotel', located East. It is in the Cheap price category and has an average rating of 5.
      - OK, I have found the 'Hyatt Hotel', located East. It is in the Cheap price category and has an average rating of 1.
      - OK, I have found the 'Hilton Hotel', located East. It is in the Cheap price category and has an average rating of 2.
      - OK, I have found the 'Hyatt Hotel', located East. It is in the Cheap price category and has an average rating of 3.
      - OK, I have found the 'Hyatt Hotel', located East. It is in the Cheap price category and has an average rating of 4.
  found_inn_located_center_it_is_in_the_moderate:
    role: agent
    says: OK, I have found the 'Old Town Inn', located Center. It is in the Moderate price category and has an average rating of 4.
    size: 9
    examples:
      - OK, I have found the 'Shadyside Inn', located Center. It is in the Moderate price category and has an average rating of 4.
      - OK, I have found the 'Old Town Inn', located Center. It is in the Moderate price category and has an average rating of 2.
      - OK, I have found the 'Old Town Inn', located Center. It is in the Moderate price category and has an average rating of 3.
      - OK, I have found the 'Shadyside Inn', located Center. It is in the Moderate price category and has an average rating of 5.
      - OK, I have found the 'Shadyside Inn', located Center. It is in the Moderate price category and has an average rating of 2.
  any_other_requests:
    role: agent
    says: Do you have any other requests?
    size: 8
    examples:
      - Any other requests?
  found_inn_located_east_it_is_in_the_moderate:
    role: agent
    says: OK, I have found the 'Shadyside Inn', located East. It is in the Moderate price category and has an average rating of 5.
    size: 8
    examples:
      - OK, I have found the 'Shadyside Inn', located East. It is in the Moderate price category and has an average rating of 2.
      - OK, I have found the 'Old Town Inn', located East. It is in the Moderate price category and has an average rating of 1.
      - OK, I have found the 'Old Town Inn', located East. It is in the Moderate price category and has an average rating of 2.
      - OK, I have found the 'Old Town Inn', located East. It is in the Moderate price category and has an average rating of 4.
      - OK, I have found the 'Old Town Inn', located East. It is in the Moderate price category and has an average rating of 3.
  found_hotel_located_south_it_is_in_the_moderate:
    role: agent
    says: OK, I have found the 'Hilton Hotel', located South. It is in the Moderate price category and has an average rating of 5.
    size: 8
    examples:
      - OK, I have found the 'Hilton Hotel', located South. It is in the Moderate price category and has an average rating of 3.
      - OK, I have found the 'Hyatt Hotel', located South. It is in the Moderate price category and has an average rating of 2.
      - OK, I have found the 'Hyatt Hotel', located South. It is in the Moderate price category and has an average rating of 3.
  found_inn_located_south_it_is_in_the_moderate:
    role: agent
    says: OK, I have found the 'Shadyside Inn', located South. It is in the Moderate price category and has an average rating of 1.
    size: 8
    examples:
      - OK, I have found the 'Old Town Inn', located South. It is in the Moderate price category and has an average rating of 2.
      - OK, I have found the 'Shadyside Inn', located South. It is in the Moderate price category and has an average rating of 5.
      - OK, I have found the 'Shadyside Inn', located South. It is in the Moderate price category and has an average rating of 3.
      - OK, I have found the 'Old Town Inn', located South. It is in the Moderate price category and has an average rating of 1.
  found_inn_located_south_it_is_in_the_cheap_price:
    role: agent
    says: OK, I have found the 'Shadyside Inn', located South. It is in the Cheap price category and has an average rating of 1.
    size: 8
    examples:
      - OK, I have found the 'Shadyside Inn', located South. It is in the Cheap price category and has an average rating of 4.
      - OK, I have found the 'Shadyside Inn', located South. It is in the Cheap price category and has an average rating of 3.
      - OK, I have found the 'Old Town Inn', located South. It is in the Cheap price category and has an average rating of 5.
      - OK, I have found the 'Old Town Inn', located South. It is in the Cheap price category and has an average rating of 2.
      - OK, I have found the 'Old Town Inn', located South. It is in the Cheap price category and has an average rating of 3.
  found_inn_located_north_it_is_in_the_cheap_price:
    role: agent
    says: OK, I have found the 'Shadyside Inn', located North. It is in the Cheap price category and has an average rating of 5.
    size: 8
    examples:
      - OK, I have found the 'Shadyside Inn', located North. It is in the Cheap price category and has an average rating of 4.
      - OK, I have found the 'Shadyside Inn', located North. It is in the Cheap price category and has an average rating of 2.
      - OK, I have found the 'Old Town Inn', located North. It is in the Cheap price category and has an average rating of 5.
      - OK, I have found the 'Old Town Inn', located North. It is in the Cheap price category and has an average rating of 1.
      - OK, I have found the 'Old Town Inn', located North. It is in the Cheap price category and has an average rating of 4.
  what_is_your_name:
    role: agent
    says: Hi, What is your name?
    size: 7
    examples:
      - Hello, What is your name?
  found_inn_located_east_it_is_in_the_expensive:
    role: agent
    says: OK, I have found the 'Shadyside Inn', located East. It is in the Expensive price category and has an average rating of 1.
    size: 7
    examples:
      - OK, I have found the 'Shadyside Inn', located East. It is in the Expensive price category and has an average rating of 5.
      - OK, I have found the 'Old Town Inn', located East. It is in the Expensive price category and has an average rating of 1.
      - OK, I have found the 'Old Town Inn', located East. It is in the Expensive price category and has an average rating of 5.
  found_inn_located_center_it_is_in_the_cheap:
    role: agent
    says: OK, I have found the 'Old Town Inn', located Center. It is in the Cheap price category and has an average rating of 2.
    size: 7
    examples:
      - OK, I have found the 'Old Town Inn', located Center. It is in the Cheap price category and has an average rating of 4.
      - OK, I have found the 'Shadyside Inn', located Center. It is in the Cheap price category and has an average rating of 2.
      - OK, I have found the 'Shadyside Inn', located Center. It is in the Cheap price category and has an average rating of 4.
      - OK, I have found the 'Shadyside Inn', located Center. It is in the Cheap price category and has an average rating of 3.
  hyatt_hotel_in_the_west_rating:
    role: agent
    says: The Hyatt Hotel in the West has an average rating of 5.
    size: 7
    examples:
      - The Hyatt Hotel in the West has a 5 rating.
      - The Hyatt West has an average rating of 5.
  good_bye:
    role: agent
    says: Good bye.
    size: 6
  unfortunately_there_are_no_services_available:
    role: agent
    says: Unfortunately there are no services available that match your search. Would you like to change any of your criteria?
    size: 6
  hilton_is_available_for_those_dates:
    role: agent
    says: The Hilton is available for those dates
    size: 6
    examples:
      - The Hilton is available for those dates. Can I book that for you?
  hotel_is_called:
    role: agent
    says: The hotel is called 'Old Town Inn'.
    size: 5
    examples:
      - The hotel is called 'Hyatt Hotel'.
  wait:
    role: agent
    says: ''
    motion: wait
