# camera-shop: compiled by cuecard from build/camera-shop.jsonl (2000 interactions, 26129 turns).
# 8 topics (closing, opening, canon, nikon, sony, closing_3, closing_2, opening_2), 177 customer acts, 183 agent acts, 573 rules.
# Below: the topics (what moves the state to each: its triggers and words), the rules (those without a
# topic, then each topic's), and the acts (what each says, its size, examples).
# `cuecard show FILE` prints the rules as a table; `cuecard show FILE --action ACT` one act.
cuecard: 1
name: camera-shop
description: Compiled by cuecard from build/camera-shop.jsonl.
compiled:
  corpus: build/camera-shop.jsonl
  corpus_sha256: 08adad246deb0f292064427769843b9ec165f406d19d72b2402b96c7f41ceb63
  params:
    speech:
      min_cluster_size: 5
      deep_split: 2
      max_mean_distance: 0.85
      max_assign_distance: 0.6
      sample_size: 25000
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
    interactions: 2000
    turns: 26129
    customer_clusters: 252
    agent_clusters: 240
    customer_clustered: 0.9017
    agent_clustered: 0.8482
    topics: 8
    rules: 573
matcher:
  threshold: 0.4
  keyword_weight: 0.5
  prune: 0.2
  word_threshold: 0.25
locations:
  - counter
  - middle
  - nikon
  - canon
  - sony
topics:
  closing:
    actions:
      - time-at-sony
      - thanks_2-at-sony
      - counter-at-sony
      - buy
      - think_for_stopping-at-sony
    triggers:
      - buy
      - time-at-sony
      - thanks_2-at-sony
      - counter-at-sony
      - think_for_stopping-at-sony
  opening:
    actions:
      - nikon_the_sony_and_the_canon-at-middle
      - how_can_i_help-at-middle
      - let-at-middle
      - what-at-middle
      - let_me_know-at-middle
      - hi
      - camera
      - good_afternoon
      - family_pictures
      - hi_2
      - come_tell
      - subject
      - what_but_nikon
      - about
      - thank_much_or_excuse_or_help
      - no_idea_yet_or_not_sure
      - look
      - come
      - help-at-middle
      - version_or_shoot_afternoon
      - if
      - let_me_know-at-counter
      - how_cats_i_help-at-middle
    triggers:
      - hi_2
      - good_afternoon
      - hi
      - look
      - family_pictures
      - how_can_i_help-at-middle
      - nikon_the_sony_and_the_canon-at-middle
      - let-at-middle
      - what-at-middle
      - let_me_know-at-middle
      - let_me_know-at-counter
      - help-at-middle
      - how_cats_i_help-at-middle
  canon:
    actions:
      - not_really_no-at-canon
      - canon_2-at-canon
      - anything_else-at-canon
      - great_at_high_iso_which_makes_it_suitable-at-canon
      - equipped-at-canon
      - expensive_side-at-canon
      - fully_manual_if_you_want-at-canon
      - dslr_one-at-canon
      - quite_heavy-at-canon
      - no_it_is_not_equipped_with_many_autofocus_points-at-canon
      - no_not_very_light-at-canon
      - how_autofocus
      - dslr_camera
      - no_it_is_not_available_in_red-at-canon
      - canon_a_dslr
      - mirrorless_cameras
      - iso_on_this_canon
      - available-at-canon
      - no_it_is_not_a_point_and_shoot_camera-at-canon
      - control_manually_on_the_canon
      - no_it_is_not_quite_cheap-at-canon
      - no_not_available_in_silver-at-canon
      - full_frame_camera-at-canon
      - no_not_full_of_preset_modes-at-canon
      - come_in_silver
      - able_to_do_long_exposures_one-at-canon
      - dslr
      - one
      - preset_modes
      - no_not_equipped_with_glamour_retouch_effects-at-canon
      - weigh_a_lot
      - artistic_modes
      - come_in_white
      - control_manually
      - heavy
      - how_heavy
      - no_it_is_not_available_in_pink-at-canon
      - no_it_is_not_a_mirrorless_camera-at-canon
      - camera_do_bulb
      - no_not_available_in_lots_of_colors-at-canon
      - camera_in_black
      - something_great_at_high_iso_instead
      - no_it_is_not_full_of_artistic_modes-at-canon
      - let-at-canon
      - iso
      - not_all_no-at-canon
      - no_it_is_not_available-at-canon
      - now_unfortunately_this_one_is_not_available-at-canon
      - what_kind_of_photos_do_you_like_to_take-at-canon
      - what-at-canon
      - ring_you_up_at_the_counter-at-canon
      - which_makes_it_good_or_art_school-at-canon
      - one_nice_thing_is_that_it_is_fully_manual-at-canon
      - light_2-at-canon
      - lot_really_no-at-canon
      - no_not_available_in_white-at-canon
      - want_quite_cheap-at-nikon
      - not_suitable_in_white-at-canon
      - sony_full_modes-at-sony
      - one_of_our_most_popular_models-at-canon
      - thanks_3-at-canon
    triggers:
      - canon_2-at-canon
      - not_really_no-at-canon
      - no_not_very_light-at-canon
      - expensive_side-at-canon
      - full_frame_camera-at-canon
      - available-at-canon
      - no_it_is_not_a_point_and_shoot_camera-at-canon
      - no_not_equipped_with_glamour_retouch_effects-at-canon
      - dslr_one-at-canon
      - no_it_is_not_available_in_red-at-canon
      - anything_else-at-canon
      - not_all_no-at-canon
      - no_it_is_not_available-at-canon
      - no_not_available_in_lots_of_colors-at-canon
      - no_it_is_not_a_mirrorless_camera-at-canon
      - now_unfortunately_this_one_is_not_available-at-canon
      - quite_heavy-at-canon
      - great_at_high_iso_which_makes_it_suitable-at-canon
      - what_kind_of_photos_do_you_like_to_take-at-canon
      - what-at-canon
      - let-at-canon
      - fully_manual_if_you_want-at-canon
      - no_it_is_not_quite_cheap-at-canon
      - equipped-at-canon
      - no_not_available_in_silver-at-canon
      - ring_you_up_at_the_counter-at-canon
      - no_not_full_of_preset_modes-at-canon
      - able_to_do_long_exposures_one-at-canon
      - no_it_is_not_available_in_pink-at-canon
      - no_it_is_not_full_of_artistic_modes-at-canon
      - which_makes_it_good_or_art_school-at-canon
      - no_it_is_not_equipped_with_many_autofocus_points-at-canon
      - one_nice_thing_is_that_it_is_fully_manual-at-canon
      - light_2-at-canon
      - lot_really_no-at-canon
      - no_not_available_in_white-at-canon
      - thanks_3-at-canon
      - want_quite_cheap-at-nikon
      - not_suitable_in_white-at-canon
      - sony_full_modes-at-sony
      - one_of_our_most_popular_models-at-canon
    words:
      - canon
      - eos
  nikon:
    actions:
      - not_really_no-at-nikon
      - nikon_2-at-nikon
      - anything_else-at-nikon
      - light_2-at-nikon
      - one_of_those_mirrorless_cameras
      - available_in_red-at-nikon
      - about_the_nikon
      - no_it_is_not_a_mirrorless_camera-at-nikon
      - want_the_nikon_it_is_available-at-nikon
      - available_in_lots_of_colors-at-nikon
      - camera_or_one
      - heavy_is_the_nikon
      - full_frame
      - equipped_with_glamour_retouch_effects-at-nikon
      - point_and_shoot_camera-at-nikon
      - equipped_with_many_autofocus_points-at-nikon
      - available_in_pink-at-nikon
      - one_is_full_of_preset_modes-at-nikon
      - quite_cheap-at-nikon
      - no_not_fully_manual_if_you_want-at-nikon
      - not_all_no-at-nikon
      - available_silver-at-nikon
      - camera_is_all_in_red-at-nikon
      - no_it_is_not_quite_heavy-at-nikon
      - available_in_purple-at-nikon
      - no_it_is_not_equipped_with_a_bulb_mode-at-nikon
      - no_it_is_not_great_at_high_iso-at-nikon
      - should_mention_it_is_available_in_black-at-nikon
      - available-at-nikon
      - now-at-nikon
      - no_it_is_not_full_of_artistic_modes-at-nikon
      - no_not_available_in_white-at-nikon
      - no_it_is_not_able_to_do_long_exposures-at-nikon
      - no_it_is_not_a_dslr-at-nikon
      - no_not_a_full_frame_camera-at-nikon
      - sony_it_is_available_in_white-at-sony
      - no_unfortunately_this_one_is_not_quite_heavy-at-nikon
      - one_nice_thing_is_that_it_is_available_in_black-at-nikon
      - what-at-nikon
      - what_kind_of_photos_do_you_like_to_take-at-nikon
      - no_unfortunately_this_one_is_not-at-nikon
      - ring_you_up_at_the_counter-at-nikon
      - manual_in_black-at-nikon
      - quite_great-at-nikon
      - coming-at-nikon
      - one_of_our_most_popular_models-at-nikon
      - camera_is_very_light-at-nikon
      - no_it_is_not_on_the_expensive_side-at-nikon
      - equipped_with_many_autofocus_points_sony-at-sony
      - expensive_side-at-nikon
      - many_autofocus_points-at-nikon
      - sony_2-at-nikon
      - camera_is_equipped_with_glamour_retouch_effects-at-nikon
      - available_an_pink-at-nikon
      - want_the_canon_it_is_able-at-sony
      - want_the_canon_available-at-canon
      - want_the_canon_it_is_on_the_expensive_side-at-canon
      - want_the_nikon_it_is_available-at-canon
      - let-at-nikon
      - want_the_sony_it_is_fully_manual-at-sony
    triggers:
      - about_the_nikon
      - equipped_with_many_autofocus_points-at-nikon
      - no_not_fully_manual_if_you_want-at-nikon
      - anything_else-at-nikon
      - equipped_with_glamour_retouch_effects-at-nikon
      - not_all_no-at-nikon
      - one_is_full_of_preset_modes-at-nikon
      - point_and_shoot_camera-at-nikon
      - nikon_2-at-nikon
      - want_the_canon_it_is_able-at-sony
      - light_2-at-nikon
      - available_silver-at-nikon
      - want_the_canon_available-at-canon
      - want_the_nikon_it_is_available-at-nikon
      - camera_is_all_in_red-at-nikon
      - no_it_is_not_quite_heavy-at-nikon
      - available_in_purple-at-nikon
      - not_really_no-at-nikon
      - no_it_is_not_equipped_with_a_bulb_mode-at-nikon
      - no_it_is_not_great_at_high_iso-at-nikon
      - should_mention_it_is_available_in_black-at-nikon
      - quite_cheap-at-nikon
      - available-at-nikon
      - now-at-nikon
      - available_in_red-at-nikon
      - available_in_lots_of_colors-at-nikon
      - no_it_is_not_full_of_artistic_modes-at-nikon
      - no_not_available_in_white-at-nikon
      - no_it_is_not_able_to_do_long_exposures-at-nikon
      - no_it_is_not_a_dslr-at-nikon
      - no_it_is_not_a_mirrorless_camera-at-nikon
      - available_in_pink-at-nikon
      - no_not_a_full_frame_camera-at-nikon
      - sony_it_is_available_in_white-at-sony
      - want_the_canon_it_is_on_the_expensive_side-at-canon
      - want_the_nikon_it_is_available-at-canon
      - no_unfortunately_this_one_is_not_quite_heavy-at-nikon
      - one_nice_thing_is_that_it_is_available_in_black-at-nikon
      - what-at-nikon
      - let-at-nikon
      - what_kind_of_photos_do_you_like_to_take-at-nikon
      - no_unfortunately_this_one_is_not-at-nikon
      - ring_you_up_at_the_counter-at-nikon
      - manual_in_black-at-nikon
      - quite_great-at-nikon
      - coming-at-nikon
      - one_of_our_most_popular_models-at-nikon
      - camera_is_very_light-at-nikon
      - no_it_is_not_on_the_expensive_side-at-nikon
      - want_the_sony_it_is_fully_manual-at-sony
      - equipped_with_many_autofocus_points_sony-at-sony
      - expensive_side-at-nikon
      - many_autofocus_points-at-nikon
      - sony_2-at-nikon
      - camera_is_equipped_with_glamour_retouch_effects-at-nikon
      - available_an_pink-at-nikon
    words:
      - nikon
      - coolpix
      - available
  sony:
    actions:
      - not_really_no-at-sony
      - sony_2-at-sony
      - anything_else-at-sony
      - no_not_equipped_with_glamour_retouch_effects-at-sony
      - equipped_with_many_autofocus_points-at-sony
      - about_the_sony
      - sony_retouch
      - no_it_is_not_great_at_high_iso-at-sony
      - able_to_do_long_exposures_one-at-sony
      - point_and_shoot
      - no_it_is_not_available-at-sony
      - light_2-at-sony
      - no_unfortunately_this_one_is_not_quite_heavy-at-sony
      - tell_me_about_2
      - available_silver-at-sony
      - quite_cheap-at-sony
      - can_this_do_beauty_retouching
      - full_of_artistic_modes_which_makes_it_great-at-sony
      - retouch_effects
      - no_it_is_not_a_dslr-at-sony
      - tell_he_about
      - purple
      - fully_manual_if_you_want-at-sony
      - available-at-sony
      - mirrorless_camera-at-sony
      - no_not_available_in_lots_of_colors-at-sony
      - available_in_white-at-sony
      - one_is_full_of_preset_modes-at-sony
      - no_it_is_not_a_point_and_shoot_camera-at-sony
      - ring_you_up_at_the_counter-at-sony
      - no_it_is_not_on_the_expensive_side-at-sony
      - no_it_is_not_available_in_red-at-sony
      - what-at-sony
      - no_unfortunately_this_one_is_not-at-sony
      - no_it_is_not_quite_heavy-at-sony
      - one_of_our_most_popular_models-at-sony
      - full_of_preset_modes_which_makes-at-sony
      - no_not_a_full_frame_camera-at-sony
      - nikon_is_the_one_that_is_equipped_with_glamour-at-nikon
      - nikon_2-at-sony
      - expensive_side-at-sony
      - no_it_is_not-at-sony
      - no_it_is_not_equipped_with_a_bulb_mode-at-sony
      - canon_fully_manual_if_you_want-at-canon
      - excellent_choice_let_s_go-at-sony
      - which_makes_it_good_or_art_school-at-sony
      - no_unfortunately_this_one_is_not_2-at-sony
      - available_black-at-sony
      - no_it_is_not_available_in_pink-at-sony
      - let-at-sony
      - one_2-at-sony
      - want_the_canon_it_is_able-at-canon
      - what_kind_of_photos_do_you_like_to_take-at-sony
      - lot_really_no-at-sony
      - available_fine-at-sony
    triggers:
      - about_the_sony
      - light_2-at-sony
      - sony_2-at-sony
      - able_to_do_long_exposures_one-at-sony
      - fully_manual_if_you_want-at-sony
      - no_it_is_not_great_at_high_iso-at-sony
      - equipped_with_many_autofocus_points-at-sony
      - available-at-sony
      - mirrorless_camera-at-sony
      - one_is_full_of_preset_modes-at-sony
      - no_unfortunately_this_one_is_not_quite_heavy-at-sony
      - available_silver-at-sony
      - not_really_no-at-sony
      - no_not_available_in_lots_of_colors-at-sony
      - no_unfortunately_this_one_is_not_2-at-sony
      - available_in_white-at-sony
      - available_black-at-sony
      - no_not_equipped_with_glamour_retouch_effects-at-sony
      - anything_else-at-sony
      - no_it_is_not_a_dslr-at-sony
      - full_of_artistic_modes_which_makes_it_great-at-sony
      - no_it_is_not_available-at-sony
      - quite_cheap-at-sony
      - no_it_is_not_available_in_pink-at-sony
      - canon_fully_manual_if_you_want-at-canon
      - no_it_is_not_a_point_and_shoot_camera-at-sony
      - ring_you_up_at_the_counter-at-sony
      - let-at-sony
      - no_it_is_not_on_the_expensive_side-at-sony
      - no_it_is_not_available_in_red-at-sony
      - what-at-sony
      - no_unfortunately_this_one_is_not-at-sony
      - no_it_is_not_quite_heavy-at-sony
      - one_of_our_most_popular_models-at-sony
      - full_of_preset_modes_which_makes-at-sony
      - no_not_a_full_frame_camera-at-sony
      - one_2-at-sony
      - nikon_is_the_one_that_is_equipped_with_glamour-at-nikon
      - nikon_2-at-sony
      - want_the_canon_it_is_able-at-canon
      - expensive_side-at-sony
      - no_it_is_not-at-sony
      - no_it_is_not_equipped_with_a_bulb_mode-at-sony
      - what_kind_of_photos_do_you_like_to_take-at-sony
      - lot_really_no-at-sony
      - available_fine-at-sony
      - excellent_choice_let_s_go-at-sony
      - which_makes_it_good_or_art_school-at-sony
    words:
      - sony
      - alpha
  closing_3:
    actions:
      - time-at-canon
      - thanks_2-at-canon
      - counter-at-canon
      - ll_canon
      - thank_which
      - want_to_buy_the_eos
      - coming-at-canon
    triggers:
      - ll_canon
      - thanks_2-at-canon
      - counter-at-canon
      - time-at-canon
      - coming-at-canon
  closing_2:
    actions:
      - time-at-nikon
      - thanks_2-at-nikon
      - counter-at-nikon
      - ll
      - thank_about
      - thank_3
      - thanks_for_your_time_have_a_preset_afternoon-at-nikon
    triggers:
      - ll
      - counter-at-nikon
      - thanks_2-at-nikon
      - time-at-nikon
      - thanks_for_your_time_have_a_preset_afternoon-at-nikon
  opening_2:
    actions:
      - nikon_the_sony_and_the_canon-at-counter
      - let-at-counter
    triggers:
      - let-at-counter
      - nikon_the_sony_and_the_canon-at-counter
rules:
  # whatever the topic
  - rule: IF customer family_pictures THEN say let-at-middle
    support: 685
    probability: 0.5718
    alternatives: {let-at-counter: 0.1578}
    source: compiled
    evidence: [camera-shop-0-000002#2, camera-shop-0-000004#3, camera-shop-0-000006#2]
  - rule: IF customer thank THEN say thanks_2-at-canon
    support: 378
    probability: 0.327
    alternatives: {thanks_2-at-sony: 0.3166, thanks_2-at-nikon: 0.2993}
    source: compiled
    evidence: [camera-shop-0-000001#10, camera-shop-0-000002#11, camera-shop-0-000003#5]
  - rule: IF customer think_about THEN say time-at-canon
    support: 258
    probability: 0.3496
    alternatives: {time-at-sony: 0.3184, time-at-nikon: 0.3103}
    source: compiled
    evidence: [camera-shop-0-000000#8, camera-shop-0-000001#3, camera-shop-0-000005#15]
  - rule: IF customer huh_or_see THEN say anything_else-at-canon
    support: 200
    probability: 0.2981
    alternatives: {anything_else-at-sony: 0.2727, anything_else-at-nikon: 0.2668}
    source: compiled
    evidence: [camera-shop-0-000000#6, camera-shop-0-000001#2, camera-shop-0-000007#33]
  - rule: IF customer camera THEN say nikon_the_sony_and_the_canon-at-middle
    support: 376
    probability: 0.7535
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.2285}
    source: compiled
    evidence: [camera-shop-0-000000#2, camera-shop-0-000002#3, camera-shop-0-000006#3]
  - rule: IF customer good_afternoon THEN say how_can_i_help-at-middle
    support: 407
    probability: 0.9167
    source: compiled
    evidence: [camera-shop-0-000002#1, camera-shop-0-000009#1, camera-shop-0-000016#1]
  - rule: IF customer hi THEN say how_can_i_help-at-middle
    support: 407
    probability: 0.9465
    source: compiled
    evidence: [camera-shop-0-000000#1, camera-shop-0-000001#1, camera-shop-0-000003#1]
  - rule: IF customer thank_much_or_excuse_or_help THEN say how_can_i_help-at-middle
    support: 50
    probability: 0.1397
    source: compiled
    evidence: [camera-shop-0-000003#4, camera-shop-0-000004#1, camera-shop-0-000007#28]
  - rule: IF customer about THEN say canon_2-at-canon
    support: 287
    probability: 0.8804
    source: compiled
    evidence: [camera-shop-0-000000#3, camera-shop-0-000028#15, camera-shop-0-000029#2]
  - rule: IF customer about_the_nikon THEN say nikon_2-at-nikon
    support: 280
    probability: 0.8615
    source: compiled
    evidence: [camera-shop-0-000003#3, camera-shop-0-000006#4, camera-shop-0-000017#1]
  - rule: IF customer point_and_shoot THEN say point_and_shoot_camera-at-nikon
    support: 73
    probability: 0.2635
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-sony: 0.2527, no_it_is_not_a_point_and_shoot_camera-at-canon: 0.1769, not_really_no-at-sony: 0.1516}
    source: compiled
    evidence: [camera-shop-0-000002#8, camera-shop-0-000007#9, camera-shop-0-000007#14]
  - rule: IF customer about_the_sony THEN say sony_2-at-sony
    support: 249
    probability: 0.8799
    source: compiled
    evidence: [camera-shop-0-000001#6, camera-shop-0-000004#8, camera-shop-0-000008#4]
  - rule: IF customer how_autofocus THEN say equipped_with_many_autofocus_points-at-nikon
    support: 70
    probability: 0.2692
    alternatives: {equipped_with_many_autofocus_points-at-sony: 0.2615, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.2385, not_really_no-at-canon: 0.1731}
    source: compiled
    evidence: [camera-shop-0-000002#7, camera-shop-0-000004#4, camera-shop-0-000005#10]
  - rule: IF customer hi_2 THEN say how_can_i_help-at-middle
    support: 218
    probability: 0.8617
    source: compiled
    evidence: [camera-shop-0-000010#1, camera-shop-0-000013#1, camera-shop-0-000014#1]
  - rule: IF customer control_manually THEN say fully_manual_if_you_want-at-sony
    support: 73
    probability: 0.3067
    alternatives: {fully_manual_if_you_want-at-canon: 0.2899, no_not_fully_manual_if_you_want-at-nikon: 0.2311, not_really_no-at-nikon: 0.1471}
    source: compiled
    evidence: [camera-shop-0-000005#6, camera-shop-0-000005#14, camera-shop-0-000013#4]
  - rule: IF customer iso THEN say great_at_high_iso_which_makes_it_suitable-at-canon
    support: 63
    probability: 0.352
    alternatives: {no_it_is_not_great_at_high_iso-at-sony: 0.2179, no_it_is_not_great_at_high_iso-at-nikon: 0.1676, not_really_no-at-sony: 0.1453}
    source: compiled
    evidence: [camera-shop-0-000012#5, camera-shop-0-000015#4, camera-shop-0-000016#18]
  - rule: IF customer artistic_modes THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 57
    probability: 0.3257
    alternatives: {no_it_is_not_full_of_artistic_modes-at-canon: 0.1771, full_of_artistic_modes_which_makes_it_great-at-sony: 0.1714, not_really_no-at-canon: 0.1486}
    source: compiled
    evidence: [camera-shop-0-000001#8, camera-shop-0-000007#34, camera-shop-0-000014#4]
  - rule: IF customer ll THEN say counter-at-nikon
    support: 161
    probability: 0.8994
    source: compiled
    evidence: [camera-shop-0-000002#10, camera-shop-0-000021#12, camera-shop-0-000026#15]
  - rule: IF customer cheap THEN say quite_cheap-at-sony
    support: 43
    probability: 0.2792
    alternatives: {no_it_is_not_quite_cheap-at-canon: 0.2532, quite_cheap-at-nikon: 0.2338, not_really_no-at-canon: 0.1818}
    source: compiled
    evidence: [camera-shop-0-000021#11, camera-shop-0-000022#25, camera-shop-0-000025#11]
  - rule: IF customer purple THEN say available_in_purple-at-nikon
    support: 38
    probability: 0.2317
    alternatives: {no_it_is_not_available-at-canon: 0.2317, no_it_is_not_available-at-sony: 0.2012, not_really_no-at-sony: 0.1159}
    source: compiled
    evidence: [camera-shop-0-000007#36, camera-shop-0-000008#5, camera-shop-0-000018#3]
  - rule: IF customer ll_canon THEN say counter-at-canon
    support: 141
    probability: 0.8868
    source: compiled
    evidence: [camera-shop-0-000008#9, camera-shop-0-000009#12, camera-shop-0-000034#4]
  - rule: IF customer weigh_a_lot_or_expensive THEN say not_really_no-at-sony
    support: 23
    probability: 0.1667
    alternatives: {not_really_no-at-nikon: 0.1594}
    source: compiled
    evidence: [camera-shop-0-000031#7, camera-shop-0-000040#4, camera-shop-0-000045#11]
  - rule: IF customer preset_modes THEN say no_not_full_of_preset_modes-at-canon
    support: 42
    probability: 0.2857
    alternatives: {one_is_full_of_preset_modes-at-nikon: 0.2245, one_is_full_of_preset_modes-at-sony: 0.2245, not_really_no-at-canon: 0.2041}
    source: compiled
    evidence: [camera-shop-0-000001#5, camera-shop-0-000006#6, camera-shop-0-000007#20]
  - rule: IF customer look THEN say let_me_know-at-middle
    support: 105
    probability: 0.7095
    alternatives: {let_me_know-at-counter: 0.1554}
    source: compiled
    evidence: [camera-shop-0-000009#2, camera-shop-0-000012#3, camera-shop-0-000016#2]
  - rule: IF customer modes THEN say one_is_full_of_preset_modes-at-nikon
    support: 51
    probability: 0.3592
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.3239, no_not_full_of_preset_modes-at-canon: 0.1761, not_really_no-at-canon: 0.1056}
    source: compiled
    evidence: [camera-shop-0-000022#23, camera-shop-0-000026#5, camera-shop-0-000049#6]
  - rule: IF customer buy THEN say counter-at-sony
    support: 128
    probability: 0.9143
    source: compiled
    evidence: [camera-shop-0-000006#11, camera-shop-0-000016#26, camera-shop-0-000051#9]
  - rule: IF customer no_idea_yet_or_not_sure THEN say let-at-middle
    support: 43
    probability: 0.3805
    source: compiled
    evidence: [camera-shop-0-000007#40, camera-shop-0-000067#2, camera-shop-0-000077#4]
  - rule: IF customer come_in_silver THEN say available_silver-at-nikon
    support: 45
    probability: 0.3543
    alternatives: {available_silver-at-sony: 0.315, no_not_available_in_silver-at-canon: 0.2283}
    source: compiled
    evidence: [camera-shop-0-000005#13, camera-shop-0-000007#8, camera-shop-0-000007#26]
  - rule: IF customer can_this_do_beauty_retouching THEN say no_not_equipped_with_glamour_retouch_effects-at-sony
    support: 28
    probability: 0.2393
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-canon: 0.2308, not_really_no-at-sony: 0.1709, equipped_with_glamour_retouch_effects-at-nikon: 0.1538}
    source: compiled
    evidence: [camera-shop-0-000007#35, camera-shop-0-000026#10, camera-shop-0-000048#7]
  - rule: IF customer retouch_effects THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 46
    probability: 0.377
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-sony: 0.2295, no_not_equipped_with_glamour_retouch_effects-at-canon: 0.1967, not_really_no-at-canon: 0.1066}
    source: compiled
    evidence: [camera-shop-0-000007#22, camera-shop-0-000007#29, camera-shop-0-000010#6]
  - rule: IF customer red THEN say available_in_red-at-nikon
    support: 28
    probability: 0.2478
    alternatives: {no_it_is_not_available_in_red-at-canon: 0.2389, no_it_is_not_available_in_red-at-sony: 0.2124, not_really_no-at-canon: 0.1327}
    source: compiled
    evidence: [camera-shop-0-000007#32, camera-shop-0-000042#17, camera-shop-0-000049#17]
  - rule: IF customer camera_or_one THEN say not_really_no-at-nikon
    support: 44
    probability: 0.4272
    source: compiled
    evidence: [camera-shop-0-000028#16, camera-shop-0-000048#5, camera-shop-0-000076#7]
  - rule: IF customer come_in_white THEN say no_not_available_in_white-at-nikon
    support: 33
    probability: 0.3028
    alternatives: {no_not_available_in_white-at-canon: 0.1835, available_in_white-at-sony: 0.156, not_really_no-at-canon: 0.156}
    source: compiled
    evidence: [camera-shop-0-000029#11, camera-shop-0-000045#14, camera-shop-0-000108#3]
  - rule: IF customer camera_in_black THEN say available-at-canon
    support: 34
    probability: 0.3579
    alternatives: {available-at-nikon: 0.3158, available-at-sony: 0.2}
    source: compiled
    evidence: [camera-shop-0-000007#12, camera-shop-0-000022#11, camera-shop-0-000022#16]
  - rule: IF customer full_frame THEN say full_frame_camera-at-canon
    support: 39
    probability: 0.4105
    alternatives: {no_not_a_full_frame_camera-at-nikon: 0.1895, no_not_a_full_frame_camera-at-sony: 0.1789, not_really_no-at-nikon: 0.1368}
    source: compiled
    evidence: [camera-shop-0-000007#38, camera-shop-0-000039#6, camera-shop-0-000086#4]
  - rule: IF customer can_long_exposure THEN say able_to_do_long_exposures_one-at-canon
    support: 34
    probability: 0.3434
    alternatives: {able_to_do_long_exposures_one-at-sony: 0.2727, no_it_is_not_able_to_do_long_exposures-at-nikon: 0.2727}
    source: compiled
    evidence: [camera-shop-0-000091#4, camera-shop-0-000094#7, camera-shop-0-000105#41]
  - rule: IF customer full_frame_sensor THEN say no_not_a_full_frame_camera-at-sony
    support: 29
    probability: 0.3494
    alternatives: {no_not_a_full_frame_camera-at-nikon: 0.2169, full_frame_camera-at-canon: 0.1687, not_really_no-at-sony: 0.1205}
    source: compiled
    evidence: [camera-shop-0-000029#4, camera-shop-0-000049#16, camera-shop-0-000114#7]
  - rule: IF customer come_in_pink THEN say available_in_pink-at-nikon
    support: 29
    probability: 0.3152
    alternatives: {no_it_is_not_available_in_pink-at-sony: 0.25, no_it_is_not_available_in_pink-at-canon: 0.2391}
    source: compiled
    evidence: [camera-shop-0-000007#21, camera-shop-0-000029#9, camera-shop-0-000088#4]
  - rule: IF customer how_heavy THEN say light_2-at-sony
    support: 34
    probability: 0.3864
    alternatives: {light_2-at-nikon: 0.3068, not_really_no-at-canon: 0.1591, no_not_very_light-at-canon: 0.125}
    source: compiled
    evidence: [camera-shop-0-000022#28, camera-shop-0-000052#15, camera-shop-0-000062#11]
  - rule: IF customer one_that_is_more_available THEN say want_the_nikon_it_is_available-at-nikon
    support: 48
    probability: 0.6234
    alternatives: {sony_it_is_available_in_white-at-sony: 0.1558}
    source: compiled
    evidence: [camera-shop-0-000007#17, camera-shop-0-000011#9, camera-shop-0-000049#15]
  - rule: IF customer can_this_do_long_exposure THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 38
    probability: 0.4634
    alternatives: {able_to_do_long_exposures_one-at-sony: 0.2073, not_really_no-at-nikon: 0.1707, able_to_do_long_exposures_one-at-canon: 0.122}
    source: compiled
    evidence: [camera-shop-0-000028#9, camera-shop-0-000044#4, camera-shop-0-000058#9]
  - rule: IF customer mirrorless_cameras THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.2794
    alternatives: {no_it_is_not_a_mirrorless_camera-at-nikon: 0.2647, no_it_is_not_a_mirrorless_camera-at-canon: 0.2206, not_really_no-at-canon: 0.1765}
    source: compiled
    evidence: [camera-shop-0-000007#16, camera-shop-0-000016#14, camera-shop-0-000018#4]
  - rule: IF customer high_iso THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 28
    probability: 0.4118
    alternatives: {not_really_no-at-sony: 0.1618, great_at_high_iso_which_makes_it_suitable-at-canon: 0.1324, no_it_is_not_great_at_high_iso-at-nikon: 0.1324}
    source: compiled
    evidence: [camera-shop-0-000005#8, camera-shop-0-000007#7, camera-shop-0-000053#9]
  - rule: IF customer control_manually_on_the_canon THEN say fully_manual_if_you_want-at-canon
    support: 40
    probability: 0.7407
    alternatives: {fully_manual_if_you_want-at-sony: 0.2222}
    source: compiled
    evidence: [camera-shop-0-000025#9, camera-shop-0-000027#2, camera-shop-0-000037#7]
  - rule: IF customer dslr_camera THEN say no_it_is_not_a_dslr-at-sony
    support: 17
    probability: 0.2881
    alternatives: {not_really_no-at-sony: 0.2712, dslr_one-at-canon: 0.1864, no_it_is_not_a_dslr-at-nikon: 0.1695}
    source: compiled
    evidence: [camera-shop-0-000007#31, camera-shop-0-000010#9, camera-shop-0-000052#13]
  - rule: IF customer art_filters THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 19
    probability: 0.3016
    alternatives: {full_of_artistic_modes_which_makes_it_great-at-sony: 0.2857, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1429, not_really_no-at-canon: 0.127}
    source: compiled
    evidence: [camera-shop-0-000079#4, camera-shop-0-000130#5, camera-shop-0-000144#23]
  - rule: IF customer one THEN say expensive_side-at-canon
    support: 27
    probability: 0.4219
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.1406, no_unfortunately_this_one_is_not-at-sony: 0.125}
    source: compiled
    evidence: [camera-shop-0-000007#30, camera-shop-0-000012#6, camera-shop-0-000022#17]
  - rule: IF customer modes_on_the_nikon THEN say one_is_full_of_preset_modes-at-nikon
    support: 57
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer come_in_different_colors THEN say available_in_lots_of_colors-at-nikon
    support: 22
    probability: 0.4231
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.2115, no_not_available_in_lots_of_colors-at-sony: 0.1538, not_really_no-at-canon: 0.1154}
    source: compiled
    evidence: [camera-shop-0-000025#3, camera-shop-0-000042#7, camera-shop-0-000067#4]
  - rule: IF customer nikon_a_point_and_shoot THEN say point_and_shoot_camera-at-nikon
    support: 53
    probability: 0.9636
    source: compiled
    evidence: [camera-shop-0-000007#24, camera-shop-0-000025#8, camera-shop-0-000054#5]
  - rule: IF customer modes_on_the_sony THEN say one_is_full_of_preset_modes-at-sony
    support: 47
    probability: 0.8545
    source: compiled
    evidence: [camera-shop-0-000069#4, camera-shop-0-000082#7, camera-shop-0-000137#2]
  - rule: IF customer iso_on_this_canon THEN say great_at_high_iso_which_makes_it_suitable-at-canon
    support: 48
    probability: 0.96
    source: compiled
    evidence: [camera-shop-0-000019#2, camera-shop-0-000039#3, camera-shop-0-000045#8]
  - rule: IF customer light THEN say no_not_very_light-at-canon
    support: 19
    probability: 0.4634
    alternatives: {not_really_no-at-canon: 0.2195, light_2-at-nikon: 0.1463, light_2-at-sony: 0.122}
    source: compiled
    evidence: [camera-shop-0-000002#5, camera-shop-0-000038#9, camera-shop-0-000061#3]
  - rule: IF customer can_long_exposure_canon THEN say able_to_do_long_exposures_one-at-canon
    support: 40
    probability: 0.8511
    source: compiled
    evidence: [camera-shop-0-000049#8, camera-shop-0-000102#6, camera-shop-0-000117#11]
  - rule: IF customer camera_do_bulb THEN say equipped-at-canon
    support: 21
    probability: 0.42
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.18, not_really_no-at-sony: 0.18, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.14}
    source: compiled
    evidence: [camera-shop-0-000011#4, camera-shop-0-000144#26, camera-shop-0-000177#12]
  - rule: IF customer iso_on_the_nikon THEN say no_it_is_not_great_at_high_iso-at-nikon
    support: 39
    probability: 0.7647
    alternatives: {not_really_no-at-nikon: 0.2353}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer tell_me_about THEN say nikon_2-at-nikon
    support: 17
    probability: 0.5
    alternatives: {canon_2-at-canon: 0.1765, sony_2-at-sony: 0.1471}
    source: compiled
    evidence: [camera-shop-0-000028#12, camera-shop-0-000075#7, camera-shop-0-000180#2]
  - rule: IF customer can_it_do_long_exposure THEN say able_to_do_long_exposures_one-at-sony
    support: 36
    probability: 0.878
    source: compiled
    evidence: [camera-shop-0-000002#4, camera-shop-0-000005#3, camera-shop-0-000097#5]
  - rule: IF customer what_colors_come THEN say not_really_no-at-canon
    support: 17
    probability: 0.425
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.4, no_not_available_in_lots_of_colors-at-sony: 0.175}
    source: compiled
    evidence: [camera-shop-0-000010#11, camera-shop-0-000027#4, camera-shop-0-000094#13]
  - rule: IF customer what_colors_does_this_come THEN say no_not_available_in_lots_of_colors-at-sony
    support: 13
    probability: 0.3023
    alternatives: {not_really_no-at-sony: 0.3023, available_in_lots_of_colors-at-nikon: 0.2093}
    source: compiled
    evidence: [camera-shop-0-000048#6, camera-shop-0-000088#15, camera-shop-0-000105#14]
  - rule: IF customer come_in_pink_2 THEN say no_it_is_not_available_in_pink-at-sony
    support: 11
    probability: 0.3235
    alternatives: {not_really_no-at-canon: 0.1765, not_really_no-at-sony: 0.1471, available_in_pink-at-nikon: 0.1176}
    source: compiled
    evidence: [camera-shop-0-000013#6, camera-shop-0-000173#3, camera-shop-0-000195#3]
  - rule: IF customer weigh_a_lot THEN say quite_heavy-at-canon
    support: 19
    probability: 0.475
    alternatives: {not_really_no-at-sony: 0.2, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.175, no_it_is_not_quite_heavy-at-sony: 0.1}
    source: compiled
    evidence: [camera-shop-0-000004#7, camera-shop-0-000007#6, camera-shop-0-000014#8]
  - rule: IF customer one_of_those_mirrorless_cameras THEN say mirrorless_camera-at-sony
    support: 17
    probability: 0.4722
    alternatives: {not_really_no-at-nikon: 0.3056, no_it_is_not_a_mirrorless_camera-at-nikon: 0.1389}
    source: compiled
    evidence: [camera-shop-0-000006#10, camera-shop-0-000009#8, camera-shop-0-000022#12]
  - rule: IF customer nikon_retouching THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 37
    probability: 0.9487
    source: compiled
    evidence: [camera-shop-0-000056#7, camera-shop-0-000197#12, camera-shop-0-000199#4]
  - rule: IF customer how_autofocus_on_the_nikon THEN say equipped_with_many_autofocus_points-at-nikon
    support: 40
    probability: 0.9524
    source: compiled
    evidence: [camera-shop-0-000000#4, camera-shop-0-000115#4, camera-shop-0-000118#3]
  - rule: IF customer tell_me_about_2 THEN say sony_2-at-sony
    support: 15
    probability: 0.5357
    alternatives: {canon_2-at-canon: 0.25, nikon_2-at-nikon: 0.2143}
    source: compiled
    evidence: [camera-shop-0-000067#3, camera-shop-0-000080#7, camera-shop-0-000148#4]
  - rule: IF customer art_filters_on_the_canon THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 30
    probability: 0.8333
    alternatives: {not_really_no-at-canon: 0.1667}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer come THEN say available_in_red-at-nikon
    support: 4
    probability: 0.3077
    alternatives: {quite_cheap-at-nikon: 0.2308, anything_else-at-nikon: 0.1538, how_can_i_help-at-middle: 0.1538}
    source: compiled
    evidence: [camera-shop-0-000003#2, camera-shop-0-000022#13, camera-shop-0-000022#15]
  - rule: IF customer nikon THEN say quite_cheap-at-nikon
    support: 26
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000081#3, camera-shop-0-000136#3, camera-shop-0-000158#4]
  - rule: IF customer version_or_shoot_afternoon THEN say how_can_i_help-at-middle
    support: 15
    probability: 0.6522
    alternatives: {anything_else-at-sony: 0.1304, help-at-middle: 0.1304}
    source: compiled
    evidence: [camera-shop-0-000075#8, camera-shop-0-000133#13, camera-shop-0-000159#1]
  - rule: IF customer full_frame_canon THEN say full_frame_camera-at-canon
    support: 32
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer sony THEN say quite_cheap-at-sony
    support: 32
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_point_and_shoot THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 25
    probability: 0.7143
    alternatives: {not_really_no-at-canon: 0.2857}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer white_version THEN say available_in_white-at-sony
    support: 6
    probability: 0.3333
    alternatives: {no_not_available_in_white-at-canon: 0.2222, not_really_no-at-canon: 0.2222, no_not_available_in_white-at-nikon: 0.1111}
    source: compiled
    evidence: [camera-shop-0-000076#8, camera-shop-0-000342#12, camera-shop-0-000362#14]
  - rule: IF customer bulb_mode THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.2857
    alternatives: {not_really_no-at-sony: 0.2143, equipped-at-canon: 0.1786, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1786}
    source: compiled
    evidence: [camera-shop-0-000027#3, camera-shop-0-000086#26, camera-shop-0-000105#10]
  - rule: IF customer heavy_is_the_nikon THEN say light_2-at-nikon
    support: 25
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000005#12, camera-shop-0-000117#5, camera-shop-0-000147#9]
  - rule: IF customer how_autofocus_sony THEN say equipped_with_many_autofocus_points-at-sony
    support: 28
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000040#7, camera-shop-0-000047#3, camera-shop-0-000108#10]
  - rule: IF customer alpha THEN say full_of_artistic_modes_which_makes_it_great-at-sony
    support: 26
    probability: 0.8966
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.1034}
    source: compiled
    evidence: [camera-shop-0-000016#9, camera-shop-0-000086#14, camera-shop-0-000164#7]
  - rule: IF customer glamour THEN say nikon_is_the_one_that_is_equipped_with_glamour-at-nikon
    support: 3
    probability: 0.3333
    alternatives: {equipped_with_glamour_retouch_effects-at-nikon: 0.2222, full_of_artistic_modes_which_makes_it_great-at-sony: 0.2222, what_kind_of_photos_do_you_like_to_take-at-sony: 0.2222}
    source: compiled
    evidence: [camera-shop-0-000086#5, camera-shop-0-000099#7, camera-shop-0-000107#13]
  - rule: IF customer thank_2 THEN say thanks_2-at-canon
    support: 5
    probability: 0.2778
    alternatives: {thanks_2-at-nikon: 0.2778, thanks_2-at-sony: 0.2778, how_can_i_help-at-middle: 0.1667}
    source: compiled
    evidence: [camera-shop-0-000026#1, camera-shop-0-000050#2, camera-shop-0-000177#22]
  - rule: IF customer camera_mirrorless THEN say how_can_i_help-at-middle
    support: 6
    probability: 0.4
    alternatives: {not_really_no-at-nikon: 0.2, mirrorless_camera-at-sony: 0.1333, no_it_is_not_a_mirrorless_camera-at-canon: 0.1333}
    source: compiled
    evidence: [camera-shop-0-000038#5, camera-shop-0-000082#8, camera-shop-0-000138#1]
  - rule: IF customer sony_light THEN say light_2-at-sony
    support: 24
    probability: 0.9231
    source: compiled
    evidence: [camera-shop-0-000000#7, camera-shop-0-000054#4, camera-shop-0-000081#7]
  - rule: IF customer bulb THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 12
    probability: 0.5455
    alternatives: {equipped-at-canon: 0.3182, not_really_no-at-sony: 0.1364}
    source: compiled
    evidence: [camera-shop-0-000244#9, camera-shop-0-000245#5, camera-shop-0-000320#8]
  - rule: IF customer can_i_get THEN say available-at-sony
    support: 5
    probability: 0.2273
    alternatives: {available_in_red-at-nikon: 0.2273, available-at-canon: 0.1818, available-at-nikon: 0.1364}
    source: compiled
    evidence: [camera-shop-0-000002#6, camera-shop-0-000138#8, camera-shop-0-000194#13]
  - rule: IF customer much THEN say thanks_2-at-sony
    support: 13
    probability: 0.4815
    alternatives: {thanks_2-at-nikon: 0.3704, thanks_2-at-canon: 0.1481}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000160#12, camera-shop-0-000166#12]
  - rule: IF customer modes_canon THEN say one_is_full_of_preset_modes-at-sony
    support: 10
    probability: 0.4348
    alternatives: {not_really_no-at-canon: 0.2609, one_is_full_of_preset_modes-at-nikon: 0.2174}
    source: compiled
    evidence: [camera-shop-0-000105#12, camera-shop-0-000130#13, camera-shop-0-000144#8]
  - rule: IF customer can_that_one_do_long_exposure THEN say able_to_do_long_exposures_one-at-sony
    support: 12
    probability: 0.5714
    alternatives: {able_to_do_long_exposures_one-at-canon: 0.3333}
    source: compiled
    evidence: [camera-shop-0-000026#4, camera-shop-0-000054#6, camera-shop-0-000062#20]
  - rule: IF customer dslr THEN say dslr_one-at-canon
    support: 11
    probability: 0.5789
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.2105, no_it_is_not_a_dslr-at-nikon: 0.1053, not_really_no-at-sony: 0.1053}
    source: compiled
    evidence: [camera-shop-0-000062#13, camera-shop-0-000083#5, camera-shop-0-000101#5]
  - rule: IF customer come_in_pink_3 THEN say available_in_pink-at-nikon
    support: 9
    probability: 0.3913
    alternatives: {no_it_is_not_available_in_pink-at-canon: 0.3478, not_really_no-at-canon: 0.1304, not_really_no-at-sony: 0.1304}
    source: compiled
    evidence: [camera-shop-0-000045#10, camera-shop-0-000184#17, camera-shop-0-000309#8]
  - rule: IF customer canon THEN say expensive_side-at-canon
    support: 18
    probability: 0.9
    alternatives: {quite_heavy-at-canon: 0.1}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000094#10, camera-shop-0-000098#6]
  - rule: IF customer canon_modes THEN say no_not_full_of_preset_modes-at-canon
    support: 15
    probability: 0.6818
    alternatives: {not_really_no-at-canon: 0.2273}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer can_the_canon_eos_do_beauty_retouching THEN say no_not_equipped_with_glamour_retouch_effects-at-canon
    support: 17
    probability: 0.7391
    alternatives: {not_really_no-at-canon: 0.2609}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer black THEN say available-at-sony
    support: 15
    probability: 0.7143
    alternatives: {available-at-canon: 0.1429, available-at-nikon: 0.1429}
    source: compiled
    evidence: [camera-shop-0-000005#11, camera-shop-0-000031#10, camera-shop-0-000066#7]
  - rule: IF customer canon_a_dslr THEN say dslr_one-at-canon
    support: 23
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer sony_full_manual_control THEN say fully_manual_if_you_want-at-sony
    support: 22
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000051#5, camera-shop-0-000052#20, camera-shop-0-000460#3]
  - rule: IF customer much_2 THEN say thanks_2-at-nikon
    support: 7
    probability: 0.35
    alternatives: {anything_else-at-nikon: 0.25, thanks_2-at-canon: 0.15, what-at-sony: 0.15}
    source: compiled
    evidence: [camera-shop-0-000007#25, camera-shop-0-000044#10, camera-shop-0-000236#11]
  - rule: IF customer thank_3 THEN say thanks_2-at-nikon
    support: 12
    probability: 0.6
    alternatives: {thanks_2-at-canon: 0.2, thanks_2-at-sony: 0.2}
    source: compiled
    evidence: [camera-shop-0-000031#12, camera-shop-0-000057#10, camera-shop-0-000119#13]
  - rule: IF customer subject THEN say anything_else-at-nikon
    support: 2
    probability: 0.3333
    alternatives: {how_can_i_help-at-middle: 0.3333, let-at-middle: 0.3333}
    source: compiled
    evidence: [camera-shop-0-000040#3, camera-shop-0-000160#6, camera-shop-0-000176#4]
  - rule: IF customer what_but_nikon THEN say how_can_i_help-at-middle
    support: 9
    probability: 0.8182
    alternatives: {nikon_2-at-nikon: 0.1818}
    source: compiled
    evidence: [camera-shop-0-000052#1, camera-shop-0-000106#1, camera-shop-0-000194#23]
  - rule: IF customer sony_mirrorless THEN say mirrorless_camera-at-sony
    support: 19
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000044#6, camera-shop-0-000190#12, camera-shop-0-000221#17]
  - rule: IF customer nikon_come_colors THEN say available_in_lots_of_colors-at-nikon
    support: 19
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer how_easy THEN say light_2-at-sony
    support: 6
    probability: 0.375
    alternatives: {full_frame_camera-at-canon: 0.125, how_can_i_help-at-middle: 0.125, no_not_very_light-at-canon: 0.125}
    source: compiled
    evidence: [camera-shop-0-000247#11, camera-shop-0-000535#1, camera-shop-0-000564#4]
  - rule: IF customer want_to_buy_the_eos THEN say counter-at-canon
    support: 9
    probability: 0.75
    alternatives: {counter-at-nikon: 0.25}
    source: compiled
    evidence: [camera-shop-0-000085#3, camera-shop-0-000115#11, camera-shop-0-000269#7]
  - rule: IF customer one_dslr THEN say no_it_is_not_a_dslr-at-nikon
    support: 5
    probability: 0.3846
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.2308, not_really_no-at-sony: 0.2308, not_really_no-at-nikon: 0.1538}
    source: compiled
    evidence: [camera-shop-0-000052#8, camera-shop-0-000197#4, camera-shop-0-000221#20]
  - rule: IF customer coolpix_a_dslr THEN say no_it_is_not_a_dslr-at-nikon
    support: 13
    probability: 0.8667
    alternatives: {not_really_no-at-nikon: 0.1333}
    source: compiled
    evidence: [camera-shop-0-000057#8, camera-shop-0-000320#4, camera-shop-0-000425#6]
  - rule: IF customer one_that_is_more THEN say sony_is_the_one-at-sony
    support: 4
    probability: 0.5
    alternatives: {dslr_one-at-canon: 0.25, sony_is_the_one-at-nikon: 0.25}
    source: compiled
    evidence: [camera-shop-0-000161#7, camera-shop-0-000213#8, camera-shop-0-000519#6]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 8
    probability: 0.5333
    alternatives: {canon_fully_manual_if_you_want-at-canon: 0.4667}
    source: compiled
    evidence: [camera-shop-0-000007#27, camera-shop-0-000060#6, camera-shop-0-000238#20]
  - rule: IF customer able_to_do_long_exposures THEN say want_the_canon_it_is_able-at-canon
    support: 5
    probability: 0.3846
    alternatives: {want_the_canon_it_is_able-at-sony: 0.3846, able_to_do_long_exposures_one-at-sony: 0.2308}
    source: compiled
    evidence: [camera-shop-0-000004#6, camera-shop-0-000147#7, camera-shop-0-000187#13]
  - rule: IF customer come_in_silver_camera THEN say available_silver-at-nikon
    support: 7
    probability: 0.5
    alternatives: {no_not_available_in_silver-at-canon: 0.3571, available_silver-at-sony: 0.1429}
    source: compiled
    evidence: [camera-shop-0-000049#19, camera-shop-0-000526#24, camera-shop-0-000556#7]
  - rule: IF customer art_filters_on_the_nikon THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 9
    probability: 0.75
    alternatives: {not_really_no-at-nikon: 0.25}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer control_manually_coolpix THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 10
    probability: 0.8333
    alternatives: {not_really_no-at-nikon: 0.1667}
    source: compiled
    evidence: [camera-shop-0-000246#4, camera-shop-0-000464#3, camera-shop-0-000504#5]
  - rule: IF customer can_i_get_black THEN say available-at-nikon
    support: 12
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer something_available_in_black_instead THEN say sony_it_is_available_in_white-at-sony
    support: 10
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000025#4, camera-shop-0-000081#4, camera-shop-0-000223#4]
  - rule: IF customer come_tell THEN say how_can_i_help-at-middle
    support: 3
    probability: 0.6
    alternatives: {thanks_2-at-canon: 0.4}
    source: compiled
    evidence: [camera-shop-0-000024#1, camera-shop-0-000368#5, camera-shop-0-000399#1]
  - rule: IF customer something_equipped_with_many_autofocus_points THEN say equipped_with_many_autofocus_points_sony-at-sony
    support: 5
    probability: 0.5
    alternatives: {want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon: 0.3, equipped_with_many_autofocus_points_sony-at-nikon: 0.2}
    source: compiled
    evidence: [camera-shop-0-000491#4, camera-shop-0-000510#6, camera-shop-0-001183#3]
  - rule: IF customer something_fully_manual_if_you_want_instead THEN say canon_fully_manual_if_you_want-at-canon
    support: 4
    probability: 0.5
    alternatives: {want_the_sony_it_is_fully_manual-at-sony: 0.5}
    source: compiled
    evidence: [camera-shop-0-000147#6, camera-shop-0-000240#8, camera-shop-0-000412#7]
  - rule: IF customer most_thank_exposure THEN say nikon_the_sony_and_the_canon-at-counter
    support: 2
    probability: 0.0444
    source: compiled
    evidence: [camera-shop-0-000013#5, camera-shop-0-000552#15, camera-shop-0-000612#5]
  - rule: IF customer canon_one_of_those_mirrorless_cameras THEN say no_it_is_not_a_mirrorless_camera-at-canon
    support: 7
    probability: 0.7
    alternatives: {not_really_no-at-canon: 0.3}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer point_and_shoot_sony THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 10
    probability: 0.8333
    alternatives: {not_really_no-at-sony: 0.1667}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000605#10, camera-shop-0-000866#7]
  - rule: IF customer nikon_mirrorless THEN say no_it_is_not_a_mirrorless_camera-at-nikon
    support: 10
    probability: 0.7143
    alternatives: {not_really_no-at-nikon: 0.2857}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer one_that_is_more_equipped THEN say want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon
    support: 4
    probability: 0.4444
    alternatives: {nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.3333, equipped_with_glamour_retouch_effects-at-nikon: 0.2222}
    source: compiled
    evidence: [camera-shop-0-000184#13, camera-shop-0-000213#7, camera-shop-0-000283#10]
  - rule: IF customer one_that_is_more_quite THEN say want_quite_cheap-at-nikon
    support: 4
    probability: 0.3636
    alternatives: {want_the_nikon_it_is_available-at-canon: 0.2727, sony_is_the_one-at-sony: 0.1818, want_the_canon_available-at-canon: 0.1818}
    source: compiled
    evidence: [camera-shop-0-000094#8, camera-shop-0-000184#8, camera-shop-0-000213#13]
  - rule: IF customer something_full_of_preset_modes_instead THEN say sony_full_modes-at-sony
    support: 4
    probability: 0.4444
    alternatives: {one_that_is_full_of_preset_modes-at-nikon: 0.3333, one_that_is_full_of_preset_modes-at-sony: 0.2222}
    source: compiled
    evidence: [camera-shop-0-000229#15, camera-shop-0-000355#6, camera-shop-0-000439#3]
  - rule: IF customer something_great_at_high_iso_instead THEN say canon_is_the_one_that_is_great_at_high_iso-at-canon
    support: 6
    probability: 0.6667
    alternatives: {great_at_high_iso_which_makes_it_suitable-at-canon: 0.3333}
    source: compiled
    evidence: [camera-shop-0-000452#3, camera-shop-0-000455#4, camera-shop-0-000519#21]
  - rule: IF customer shot_photos_canon THEN say sony_2-at-sony
    support: 2
    probability: 0.5
    alternatives: {thanks_2-at-nikon: 0.5}
    source: compiled
    evidence: [camera-shop-0-000083#3, camera-shop-0-000239#1, camera-shop-0-000276#8]
  - rule: IF customer tell_he_about THEN say sony_2-at-sony
    support: 5
    probability: 0.5556
    alternatives: {nikon_2-at-nikon: 0.4444}
    source: compiled
    evidence: [camera-shop-0-000569#3, camera-shop-0-000595#3, camera-shop-0-000657#4]
  - rule: IF customer one_expensive_side THEN say expensive_side-at-canon
    support: 5
    probability: 0.5
    alternatives: {want_the_canon_it_is_on_the_expensive_side-at-canon: 0.5}
    source: compiled
    evidence: [camera-shop-0-000001#7, camera-shop-0-000088#21, camera-shop-0-000464#4]
  - rule: IF customer can_i_control_nothing_manually THEN say fully_manual_if_you_want-at-canon
    support: 3
    probability: 0.5
    alternatives: {how_can_i_help-at-middle: 0.5}
    source: compiled
    evidence: [camera-shop-0-000077#10, camera-shop-0-000221#11, camera-shop-0-001089#1]
  - rule: IF customer camera_heavy THEN say quite_heavy-at-canon
    support: 3
    probability: 0.6
    alternatives: {no_it_is_not_quite_heavy-at-sony: 0.4}
    source: compiled
    evidence: [camera-shop-0-000206#6, camera-shop-0-000246#7, camera-shop-0-000293#7]
  - rule: IF customer heavy THEN say quite_heavy-at-canon
    support: 5
    probability: 0.7143
    alternatives: {no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.2857}
    source: compiled
    evidence: [camera-shop-0-000170#7, camera-shop-0-000258#7, camera-shop-0-000680#12]
  - rule: IF customer how_heavy_is_the_canon THEN say no_not_very_light-at-canon
    support: 6
    probability: 0.75
    alternatives: {not_really_no-at-canon: 0.25}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer come_in_red THEN say available_in_red-at-nikon
    support: 4
    probability: 0.5
    alternatives: {no_it_is_not_available_in_red-at-sony: 0.25, not_really_no-at-sony: 0.25}
    source: compiled
    evidence: [camera-shop-0-000182#16, camera-shop-0-000204#13, camera-shop-0-000526#15]
  - rule: IF customer later_exposure THEN say how_can_i_help-at-middle
    support: 3
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000295#7, camera-shop-0-000315#1, camera-shop-0-000334#2]
  - rule: IF customer purple_nikon THEN say available_in_purple-at-nikon
    support: 8
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000007#41, camera-shop-0-000026#13, camera-shop-0-000112#3]
  - rule: IF customer canon_have_bulb THEN say equipped-at-canon
    support: 10
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer thank_i_ll_buy THEN say counter-at-canon
    support: 4
    probability: 0.4444
    alternatives: {counter-at-sony: 0.3333, counter-at-nikon: 0.2222}
    source: compiled
    evidence: [camera-shop-0-000093#13, camera-shop-0-000107#12, camera-shop-0-000239#4]
  - rule: IF customer point_any_shoot THEN say point_and_shoot_camera-at-nikon
    support: 4
    probability: 0.6667
    alternatives: {not_really_no-at-canon: 0.3333}
    source: compiled
    evidence: [camera-shop-0-000300#5, camera-shop-0-000432#11, camera-shop-0-000675#6]
  - rule: IF customer sony_come_in_white THEN say available_in_white-at-sony
    support: 9
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000088#8, camera-shop-0-000146#3]
  - rule: IF customer nikon_bulb THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer thank_which THEN say thanks_2-at-canon
    support: 6
    probability: 0.6
    alternatives: {thanks_2-at-sony: 0.4}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer thank_about THEN say thanks_2-at-sony
    support: 2
    probability: 0.5
    alternatives: {time-at-nikon: 0.5}
    source: compiled
    evidence: [camera-shop-0-000070#8, camera-shop-0-000303#9, camera-shop-0-000414#15]
  - rule: IF customer one_that_is_more_full_modes THEN say sony_full_modes-at-sony
    support: 6
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000194#12, camera-shop-0-000448#10, camera-shop-0-000581#18]
  - rule: IF customer one_come_in_black THEN say available-at-canon
    support: 6
    probability: 0.75
    alternatives: {available-at-nikon: 0.25}
    source: compiled
    evidence: [camera-shop-0-000296#7, camera-shop-0-000581#10, camera-shop-0-000625#10]
  - rule: IF customer sony_have_a_full_frame_sensor THEN say no_not_a_full_frame_camera-at-sony
    support: 7
    probability: 0.7778
    alternatives: {not_really_no-at-sony: 0.2222}
    source: compiled
    evidence: [camera-shop-0-000428#5, camera-shop-0-000546#3, camera-shop-0-000712#11]
  - rule: IF customer points THEN say how_can_i_help-at-middle
    support: 3
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000006#1, camera-shop-0-000012#1, camera-shop-0-000030#1]
  - rule: IF customer white_version_of_the_nikon THEN say no_not_available_in_white-at-nikon
    support: 5
    probability: 0.7143
    alternatives: {not_really_no-at-nikon: 0.2857}
    source: compiled
    evidence: [camera-shop-0-000369#7, camera-shop-0-000651#5, camera-shop-0-000722#8]
  - rule: IF customer can_it_do_bulb_exposures THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 3
    probability: 0.4286
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.2857, not_really_no-at-sony: 0.2857}
    source: compiled
    evidence: [camera-shop-0-000016#24, camera-shop-0-000080#8, camera-shop-0-000241#2]
  - rule: IF customer coolpix_come THEN say available_in_pink-at-nikon
    support: 8
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer can_i_get_black_2 THEN say available-at-canon
    support: 5
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000251#2, camera-shop-0-001209#22, camera-shop-0-001348#25]
  - rule: IF customer sony_black THEN say available-at-sony
    support: 7
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000086#19, camera-shop-0-000134#2, camera-shop-0-000194#21]
  - rule: IF customer if THEN say how_can_i_help-at-middle
    support: 3
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000357#1, camera-shop-0-000462#5, camera-shop-0-000466#3]
  - rule: IF customer you THEN say anything_else-at-nikon
    support: 2
    probability: 0.5
    alternatives: {thanks_2-at-nikon: 0.5}
    source: compiled
    evidence: [camera-shop-0-000508#1, camera-shop-0-001118#8, camera-shop-0-001132#8]
  - rule: IF customer something_quite_cheap_instead THEN say want_quite_cheap-at-nikon
    support: 3
    probability: 0.6
    alternatives: {want_quite_cheap-at-sony: 0.4}
    source: compiled
    evidence: [camera-shop-0-000238#35, camera-shop-0-000445#17, camera-shop-0-000675#15]
  - rule: IF customer and THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000258#22, camera-shop-0-000388#16, camera-shop-0-000762#4]
  - rule: IF customer canon_weigh_a_lot THEN say quite_heavy-at-canon
    support: 7
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000789#6, camera-shop-0-000831#5, camera-shop-0-000920#9]
  - rule: IF customer say_ THEN say anything_else-at-nikon
    support: 2
    probability: 0.3333
    alternatives: {canon_2-at-canon: 0.3333, how_can_i_help-at-middle: 0.3333}
    source: compiled
    evidence: [camera-shop-0-000221#14, camera-shop-0-000257#6, camera-shop-0-000363#1]
  - rule: IF customer many_outdoors_points THEN say equipped_with_many_autofocus_points-at-sony
    support: 4
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000505#11, camera-shop-0-000581#17, camera-shop-0-000907#17]
  - rule: IF customer night_iso THEN say great_at_high_iso_which_makes_it_suitable-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000511#10, camera-shop-0-000598#8, camera-shop-0-000757#10]
  - rule: IF customer one_that_is_more_equipped_autofocus_points THEN say equipped_with_many_autofocus_points_sony-at-sony
    support: 4
    probability: 0.6667
    alternatives: {equipped_with_many_autofocus_points-at-sony: 0.3333}
    source: compiled
    evidence: [camera-shop-0-000018#7, camera-shop-0-000411#13, camera-shop-0-000416#7]
  - rule: IF customer camera_come_in_red THEN say no_it_is_not_available_in_red-at-sony
    support: 3
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000038#8, camera-shop-0-000674#8, camera-shop-0-000995#12]
  - rule: IF customer sony_retouch THEN say no_not_equipped_with_glamour_retouch_effects-at-sony
    support: 3
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000009#11, camera-shop-0-000742#19, camera-shop-0-001195#4]
  - rule: IF customer thanks THEN say thanks_2-at-sony
    support: 3
    probability: 0.2034
    source: compiled
    evidence: [camera-shop-0-000522#4, camera-shop-0-000580#15, camera-shop-0-000829#9]
  - rule: IF customer i THEN say anything_else-at-sony
    support: 3
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000061#4, camera-shop-0-000248#3, camera-shop-0-000618#16]
  - rule: IF customer i_2 THEN say anything_else-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000232#4, camera-shop-0-000526#13, camera-shop-0-001324#21]
  - rule: IF customer one_come_in_fine THEN say available_in_pink-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000226#4, camera-shop-0-000605#8, camera-shop-0-001426#4]
  - rule: IF customer one_come_in_purple THEN say no_it_is_not_available-at-sony
    support: 2
    probability: 0.5
    alternatives: {not_really_no-at-sony: 0.5}
    source: compiled
    evidence: [camera-shop-0-000394#11, camera-shop-0-000754#12, camera-shop-0-001102#14]
  - rule: IF customer can_this_do_dog_exposure THEN say able_to_do_long_exposures_one-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000066#8, camera-shop-0-000556#8, camera-shop-0-000926#1]
  - rule: IF customer bulb_mode_2 THEN say equipped-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000042#13, camera-shop-0-000526#12, camera-shop-0-000630#20]
  - rule: IF customer one_have_full_manual THEN say fully_manual_if_you_want-at-sony
    support: 2
    probability: 0.5
    alternatives: {no_not_fully_manual_if_you_want-at-nikon: 0.5}
    source: compiled
    evidence: [camera-shop-0-000238#40, camera-shop-0-000408#20, camera-shop-0-000511#40]
  - rule: IF customer uh THEN say anything_else-at-sony
    support: 3
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000015#7, camera-shop-0-000016#12, camera-shop-0-000307#9]
  - rule: IF customer this THEN say quite_heavy-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000007#1, camera-shop-0-000081#13, camera-shop-0-000107#9]
  - rule: IF customer thank_you_everyday_much THEN say thanks_2-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000590#14, camera-shop-0-000819#23, camera-shop-0-001288#7]
  - rule: IF customer proper_mostly_camera THEN say no_it_is_not_a_dslr-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000021#7, camera-shop-0-000836#6, camera-shop-0-000897#13]
  - rule: IF customer ll_think_over THEN say time-at-canon
    support: 4
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000028#17, camera-shop-0-000414#14, camera-shop-0-000588#13]
  - rule: IF customer alpha_heavy THEN say no_it_is_not_quite_heavy-at-sony
    support: 3
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000119#8, camera-shop-0-000491#6, camera-shop-0-000672#4]
  - rule: IF customer canon_come_in_silver THEN say no_not_available_in_silver-at-canon
    support: 4
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000159#5, camera-shop-0-000466#4, camera-shop-0-000618#3]
  - rule: IF silence THEN say wait-at-counter
    support: 4387
    probability: 0.6737
    source: compiled
    evidence: [camera-shop-0-000000#0, camera-shop-0-000000#10, camera-shop-0-000001#0]
  - rule: IF unknown THEN say let-at-middle
    support: 78
    probability: 0.0513
    source: compiled
    evidence: [camera-shop-0-000000#5, camera-shop-0-000007#5, camera-shop-0-000007#10]
  # topic closing
  - rule: IF customer thank, topic closing THEN say thanks_2-at-sony
    support: 1125
    probability: 0.6496
    alternatives: {think_for_stopping-at-sony: 0.332}
    source: compiled
    evidence: [camera-shop-0-000004#11, camera-shop-0-000010#15, camera-shop-0-000012#8]
  - rule: IF customer think_about, topic closing THEN say time-at-sony
    support: 720
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000000#8, camera-shop-0-000010#14, camera-shop-0-000012#7]
  - rule: IF customer thank_much_or_excuse_or_help, topic closing THEN say thanks_2-at-sony
    support: 40
    probability: 0.4076
    alternatives: {time-at-sony: 0.2552, think_for_stopping-at-sony: 0.2083, counter-at-sony: 0.1163}
    source: compiled
    evidence: [camera-shop-0-000244#12, camera-shop-0-000247#15, camera-shop-0-000393#7]
  - rule: IF customer ll, topic closing THEN say counter-at-sony
    support: 168
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000408#28, camera-shop-0-000541#13, camera-shop-0-000955#11]
  - rule: IF customer ll_canon, topic closing THEN say counter-at-sony
    support: 144
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-001054#8, camera-shop-0-001172#4, camera-shop-0-001278#10]
  - rule: IF customer weigh_a_lot_or_expensive, topic closing THEN say counter-at-sony
    support: 6
    probability: 0.9923
    source: compiled
    evidence: [camera-shop-0-000494#5, camera-shop-0-000710#9, camera-shop-0-000764#8]
  - rule: IF customer no_idea_yet_or_not_sure, topic closing THEN say thanks_2-at-sony
    support: 7
    probability: 0.5899
    alternatives: {counter-at-sony: 0.4101}
    source: compiled
    evidence: [camera-shop-0-000329#7, camera-shop-0-000458#9, camera-shop-0-000466#18]
  - rule: IF customer thank_2, topic closing THEN say thanks_2-at-sony
    support: 15
    probability: 0.6497
    alternatives: {think_for_stopping-at-sony: 0.332}
    source: compiled
    evidence: [camera-shop-0-000462#4, camera-shop-0-000817#5, camera-shop-0-000957#9]
  - rule: IF customer camera_mirrorless, topic closing THEN say thanks_2-at-sony
    support: 2
    probability: 0.6531
    alternatives: {think_for_stopping-at-sony: 0.3336}
    source: compiled
    evidence: [camera-shop-0-000418#20]
  - rule: IF customer much_2, topic closing THEN say thanks_2-at-sony
    support: 11
    probability: 0.6494
    alternatives: {think_for_stopping-at-sony: 0.3317}
    source: compiled
    evidence: [camera-shop-0-000007#25, camera-shop-0-000044#10, camera-shop-0-000236#11]
  - rule: IF customer thank_3, topic closing THEN say thanks_2-at-sony
    support: 20
    probability: 0.6497
    alternatives: {think_for_stopping-at-sony: 0.3319}
    source: compiled
    evidence: [camera-shop-0-000847#9, camera-shop-0-001678#6, camera-shop-0-001778#16]
  - rule: IF customer want_to_buy_the_eos, topic closing THEN say counter-at-sony
    support: 13
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000900#8]
  - rule: IF customer shot_photos_canon, topic closing THEN say thanks_2-at-sony
    support: 3
    probability: 0.6494
    alternatives: {think_for_stopping-at-sony: 0.3318}
    source: compiled
    evidence: [camera-shop-0-000083#3, camera-shop-0-000239#1, camera-shop-0-000276#8]
  - rule: IF customer thank_i_ll_buy, topic closing THEN say counter-at-sony
    support: 9
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000239#4, camera-shop-0-000577#4, camera-shop-0-001668#10]
  - rule: IF customer thank_which, topic closing THEN say thanks_2-at-sony
    support: 10
    probability: 0.6496
    alternatives: {think_for_stopping-at-sony: 0.332}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer you, topic closing THEN say thanks_2-at-sony
    support: 3
    probability: 0.6499
    alternatives: {think_for_stopping-at-sony: 0.3319}
    source: compiled
    evidence: [camera-shop-0-001132#8]
  - rule: IF customer thank_you_everyday_much, topic closing THEN say thanks_2-at-sony
    support: 3
    probability: 0.6495
    alternatives: {think_for_stopping-at-sony: 0.332}
    source: compiled
    evidence: [camera-shop-0-000819#23]
  - rule: IF customer ll_think_over, topic closing THEN say time-at-sony
    support: 5
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000588#13]
  - rule: IF unknown, topic closing THEN say thanks_2-at-sony
    support: 137
    probability: 0.3555
    alternatives: {time-at-sony: 0.2829, think_for_stopping-at-sony: 0.1816, counter-at-sony: 0.1691}
    source: compiled
    evidence: [camera-shop-0-000018#11, camera-shop-0-000029#13, camera-shop-0-000040#10]
  # topic opening
  - rule: IF customer weigh_a_lot_or_expensive, topic opening THEN say how_can_i_help-at-middle
    support: 5
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000150#2, camera-shop-0-000468#1, camera-shop-0-000533#2]
  - rule: IF customer thank_2, topic opening THEN say how_can_i_help-at-middle
    support: 3
    probability: 0.5293
    alternatives: {help-at-middle: 0.4674}
    source: compiled
    evidence: [camera-shop-0-000026#1, camera-shop-0-000050#2, camera-shop-0-000772#1]
  - rule: IF customer subject, topic opening THEN say how_can_i_help-at-middle
    support: 2
    probability: 0.1776
    alternatives: {help-at-middle: 0.1572, let-at-middle: 0.1407}
    source: compiled
    evidence: [camera-shop-0-000040#3, camera-shop-0-000257#1, camera-shop-0-000463#1]
  - rule: IF customer how_easy, topic opening THEN say how_can_i_help-at-middle
    support: 2
    probability: 0.5295
    alternatives: {help-at-middle: 0.4674}
    source: compiled
    evidence: [camera-shop-0-000535#1, camera-shop-0-001660#1]
  - rule: IF customer most_thank_exposure, topic opening THEN say nikon_the_sony_and_the_canon-at-middle
    support: 2
    probability: 0.3114
    alternatives: {how_can_i_help-at-middle: 0.2405, help-at-middle: 0.2124, what-at-middle: 0.1574}
    source: compiled
    evidence: [camera-shop-0-001294#1, camera-shop-0-001621#4]
  - rule: IF customer say_, topic opening THEN say how_can_i_help-at-middle
    support: 2
    probability: 0.3961
    alternatives: {help-at-middle: 0.3497, what-at-middle: 0.1295, how_cats_i_help-at-middle: 0.1224}
    source: compiled
    evidence: [camera-shop-0-000363#1, camera-shop-0-001027#1]
  # topic canon (its words: canon, eos)
  - rule: IF customer family_pictures, topic canon THEN say let-at-canon
    support: 539
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000007#15, camera-shop-0-000025#7, camera-shop-0-000079#8]
  - rule: IF customer thank, topic canon THEN say thanks_3-at-canon
    support: 495
    probability: 0.5431
    alternatives: {how_can_i_help-at-canon: 0.1882, could_for_coming-at-canon: 0.1778}
    source: compiled
    evidence: [camera-shop-0-000019#4, camera-shop-0-000129#8, camera-shop-0-000149#8]
  - rule: IF customer think_about, topic canon THEN say what_kind_of_photos_do_you_like_to_take-at-canon
    support: 73
    probability: 0.6319
    alternatives: {counter_2-at-canon: 0.2108, often_course-at-canon: 0.1573}
    source: compiled
    evidence: [camera-shop-0-000294#5, camera-shop-0-000411#18, camera-shop-0-000893#17]
  - rule: IF customer thank_much_or_excuse_or_help, topic canon THEN say not_really_no-at-canon
    support: 42
    probability: 0.0929
    source: compiled
    evidence: [camera-shop-0-000007#28, camera-shop-0-000049#9, camera-shop-0-000049#12]
  - rule: IF customer about_the_nikon, topic canon THEN say canon_2-at-canon
    support: 311
    probability: 0.4143
    alternatives: {one_of_our_most_popular_models-at-canon: 0.3222, not_suitable_in_white-at-canon: 0.1034}
    source: compiled
    evidence: [camera-shop-0-000266#3, camera-shop-0-000471#4, camera-shop-0-000536#9]
  - rule: IF customer point_and_shoot, topic canon THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 210
    probability: 0.4193
    alternatives: {not_really_no-at-canon: 0.4071, not_all_no-at-canon: 0.146}
    source: compiled
    evidence: [camera-shop-0-000007#14, camera-shop-0-000025#10, camera-shop-0-000045#6]
  - rule: IF customer about_the_sony, topic canon THEN say canon_2-at-canon
    support: 273
    probability: 0.4131
    alternatives: {one_of_our_most_popular_models-at-canon: 0.3213, not_suitable_in_white-at-canon: 0.1035}
    source: compiled
    evidence: [camera-shop-0-000302#7, camera-shop-0-001288#5]
  - rule: IF customer how_autofocus, topic canon THEN say not_really_no-at-canon
    support: 98
    probability: 0.39
    alternatives: {no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.3514, not_all_no-at-canon: 0.1495}
    source: compiled
    evidence: [camera-shop-0-000002#7, camera-shop-0-000007#13, camera-shop-0-000022#18]
  - rule: IF customer control_manually, topic canon THEN say fully_manual_if_you_want-at-canon
    support: 207
    probability: 0.568
    alternatives: {one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.3228, not_really_no-at-canon: 0.1092}
    source: compiled
    evidence: [camera-shop-0-000039#4, camera-shop-0-000058#7, camera-shop-0-000105#20]
  - rule: IF customer artistic_modes, topic canon THEN say not_really_no-at-canon
    support: 65
    probability: 0.2991
    alternatives: {no_it_is_not_full_of_artistic_modes-at-canon: 0.2666, no_not_full_of_preset_modes-at-canon: 0.1266, not_all_no-at-canon: 0.1208}
    source: compiled
    evidence: [camera-shop-0-000001#8, camera-shop-0-000007#34, camera-shop-0-000014#4]
  - rule: IF customer ll, topic canon THEN say ring_you_up_at_the_counter-at-canon
    support: 127
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000002#10, camera-shop-0-000021#12, camera-shop-0-000026#15]
  - rule: IF customer cheap, topic canon THEN say not_really_no-at-canon
    support: 55
    probability: 0.2928
    alternatives: {no_it_is_not_quite_cheap-at-canon: 0.21, not_all_no-at-canon: 0.1035}
    source: compiled
    evidence: [camera-shop-0-000025#11, camera-shop-0-000079#14, camera-shop-0-000094#21]
  - rule: IF customer purple, topic canon THEN say not_really_no-at-canon
    support: 46
    probability: 0.2207
    alternatives: {no_it_is_not_available-at-canon: 0.1949, available-at-canon: 0.1145, no_it_is_not_available_in_red-at-canon: 0.1061}
    source: compiled
    evidence: [camera-shop-0-000007#36, camera-shop-0-000018#3, camera-shop-0-000053#4]
  - rule: IF customer ll_canon, topic canon THEN say ring_you_up_at_the_counter-at-canon
    support: 106
    probability: 0.6529
    alternatives: {not_suitable_in_white-at-canon: 0.3471}
    source: compiled
    evidence: [camera-shop-0-000361#6, camera-shop-0-000382#9, camera-shop-0-000385#4]
  - rule: IF customer weigh_a_lot_or_expensive, topic canon THEN say not_really_no-at-canon
    support: 32
    probability: 0.1144
    source: compiled
    evidence: [camera-shop-0-000057#6, camera-shop-0-000250#12, camera-shop-0-000381#3]
  - rule: IF customer preset_modes, topic canon THEN say not_really_no-at-canon
    support: 62
    probability: 0.2796
    alternatives: {no_not_full_of_preset_modes-at-canon: 0.2259, not_all_no-at-canon: 0.1287, no_it_is_not_full_of_artistic_modes-at-canon: 0.1144}
    source: compiled
    evidence: [camera-shop-0-000006#6, camera-shop-0-000029#3, camera-shop-0-000040#6]
  - rule: IF customer modes, topic canon THEN say not_really_no-at-canon
    support: 50
    probability: 0.2575
    alternatives: {no_not_full_of_preset_modes-at-canon: 0.2502, not_all_no-at-canon: 0.1246, no_it_is_not_full_of_artistic_modes-at-canon: 0.1127}
    source: compiled
    evidence: [camera-shop-0-000062#9, camera-shop-0-000125#5, camera-shop-0-000151#8]
  - rule: IF customer buy, topic canon THEN say ring_you_up_at_the_counter-at-canon
    support: 104
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000006#11, camera-shop-0-000016#26, camera-shop-0-000051#9]
  - rule: IF customer no_idea_yet_or_not_sure, topic canon THEN say canon_2-at-canon
    support: 12
    probability: 0.2417
    alternatives: {not_really_no-at-canon: 0.2331, one_of_our_most_popular_models-at-canon: 0.2023, let-at-canon: 0.1763}
    source: compiled
    evidence: [camera-shop-0-000077#4, camera-shop-0-000079#3, camera-shop-0-000181#3]
  - rule: IF customer come_in_silver, topic canon THEN say no_not_available_in_silver-at-canon
    support: 109
    probability: 0.3311
    alternatives: {not_really_no-at-canon: 0.2734, no_it_is_not_available_in_pink-at-canon: 0.1125, no_it_is_not_available-at-canon: 0.1016}
    source: compiled
    evidence: [camera-shop-0-000077#17, camera-shop-0-000177#6, camera-shop-0-000238#13]
  - rule: IF customer can_this_do_beauty_retouching, topic canon THEN say not_really_no-at-canon
    support: 43
    probability: 0.353
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-canon: 0.3119, not_all_no-at-canon: 0.13, lot_really_no-at-canon: 0.1259}
    source: compiled
    evidence: [camera-shop-0-000007#35, camera-shop-0-000048#7, camera-shop-0-000062#12]
  - rule: IF customer retouch_effects, topic canon THEN say no_not_equipped_with_glamour_retouch_effects-at-canon
    support: 101
    probability: 0.4059
    alternatives: {not_really_no-at-canon: 0.3357, lot_really_no-at-canon: 0.1333, not_all_no-at-canon: 0.121}
    source: compiled
    evidence: [camera-shop-0-000007#29, camera-shop-0-000058#13, camera-shop-0-000088#5]
  - rule: IF customer red, topic canon THEN say not_really_no-at-canon
    support: 36
    probability: 0.2534
    alternatives: {no_it_is_not_available_in_red-at-canon: 0.1758, no_it_is_not_available-at-canon: 0.1274, available-at-canon: 0.117}
    source: compiled
    evidence: [camera-shop-0-000007#32, camera-shop-0-000042#17, camera-shop-0-000092#2]
  - rule: IF customer camera_or_one, topic canon THEN say not_really_no-at-canon
    support: 29
    probability: 0.1453
    source: compiled
    evidence: [camera-shop-0-000028#16, camera-shop-0-000077#18, camera-shop-0-000078#6]
  - rule: IF customer come_in_white, topic canon THEN say not_really_no-at-canon
    support: 36
    probability: 0.219
    alternatives: {no_not_available_in_white-at-canon: 0.1313}
    source: compiled
    evidence: [camera-shop-0-000130#16, camera-shop-0-000153#3, camera-shop-0-000203#2]
  - rule: IF customer full_frame_sensor, topic canon THEN say full_frame_camera-at-canon
    support: 65
    probability: 0.5138
    alternatives: {not_really_no-at-canon: 0.1719}
    source: compiled
    evidence: [camera-shop-0-000029#4, camera-shop-0-000117#13, camera-shop-0-000278#13]
  - rule: IF customer come_in_pink, topic canon THEN say no_it_is_not_available_in_pink-at-canon
    support: 75
    probability: 0.2552
    alternatives: {not_really_no-at-canon: 0.2505, now_unfortunately_this_one_is_not_available-at-canon: 0.1192, no_not_available_in_silver-at-canon: 0.1049}
    source: compiled
    evidence: [camera-shop-0-000088#4, camera-shop-0-000182#3, camera-shop-0-000229#9]
  - rule: IF customer how_heavy, topic canon THEN say not_really_no-at-canon
    support: 28
    probability: 0.2727
    alternatives: {no_not_very_light-at-canon: 0.2245, quite_heavy-at-canon: 0.1159, no_it_is_not_quite_cheap-at-canon: 0.1024}
    source: compiled
    evidence: [camera-shop-0-000062#11, camera-shop-0-000070#5, camera-shop-0-000109#10]
  - rule: IF customer one_that_is_more_available, topic canon THEN say want_quite_cheap-at-nikon
    support: 19
    probability: 0.3483
    alternatives: {sony_full_modes-at-sony: 0.3029, sony_is_the_one-at-sony: 0.1496, sony_is_the_one-at-nikon: 0.142}
    source: compiled
    evidence: [camera-shop-0-000923#5, camera-shop-0-001009#18]
  - rule: IF customer can_this_do_long_exposure, topic canon THEN say able_to_do_long_exposures_one-at-canon
    support: 70
    probability: 0.6261
    alternatives: {not_really_no-at-canon: 0.1405, equipped-at-canon: 0.1108, not_all_no-at-canon: 0.1082}
    source: compiled
    evidence: [camera-shop-0-000058#9, camera-shop-0-000229#24, camera-shop-0-000338#8]
  - rule: IF customer mirrorless_cameras, topic canon THEN say not_really_no-at-canon
    support: 21
    probability: 0.2955
    alternatives: {no_it_is_not_a_mirrorless_camera-at-canon: 0.2044, not_all_no-at-canon: 0.1121}
    source: compiled
    evidence: [camera-shop-0-000007#16, camera-shop-0-000018#4, camera-shop-0-000049#11]
  - rule: IF customer high_iso, topic canon THEN say great_at_high_iso_which_makes_it_suitable-at-canon
    support: 52
    probability: 0.4808
    alternatives: {not_really_no-at-canon: 0.233, which_makes_it_good_or_art_school-at-canon: 0.1829}
    source: compiled
    evidence: [camera-shop-0-000140#6, camera-shop-0-000211#3, camera-shop-0-000221#4]
  - rule: IF customer dslr_camera, topic canon THEN say dslr_one-at-canon
    support: 40
    probability: 0.2857
    alternatives: {not_really_no-at-canon: 0.232}
    source: compiled
    evidence: [camera-shop-0-000007#31, camera-shop-0-000062#7, camera-shop-0-000238#24]
  - rule: IF customer art_filters, topic canon THEN say not_really_no-at-canon
    support: 23
    probability: 0.2869
    alternatives: {no_it_is_not_full_of_artistic_modes-at-canon: 0.2715, no_not_full_of_preset_modes-at-canon: 0.1375, not_all_no-at-canon: 0.1175}
    source: compiled
    evidence: [camera-shop-0-000079#4, camera-shop-0-000187#16, camera-shop-0-000287#24]
  - rule: IF customer modes_on_the_nikon, topic canon THEN say no_not_full_of_preset_modes-at-canon
    support: 56
    probability: 0.2811
    alternatives: {not_really_no-at-canon: 0.2304, not_all_no-at-canon: 0.1202, no_it_is_not_full_of_artistic_modes-at-canon: 0.1097}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer come_in_different_colors, topic canon THEN say not_really_no-at-canon
    support: 15
    probability: 0.2812
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.2407, no_it_is_not_available-at-canon: 0.1116, not_all_no-at-canon: 0.1032}
    source: compiled
    evidence: [camera-shop-0-000120#6, camera-shop-0-000238#21, camera-shop-0-000353#4]
  - rule: IF customer nikon_a_point_and_shoot, topic canon THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 55
    probability: 0.6334
    alternatives: {not_really_no-at-canon: 0.3255}
    source: compiled
    evidence: [camera-shop-0-001503#13, camera-shop-0-001892#3]
  - rule: IF customer modes_on_the_sony, topic canon THEN say no_not_full_of_preset_modes-at-canon
    support: 52
    probability: 0.265
    alternatives: {not_really_no-at-canon: 0.2411, not_all_no-at-canon: 0.1212, no_it_is_not_full_of_artistic_modes-at-canon: 0.116}
    source: compiled
    evidence: [camera-shop-0-000510#8, camera-shop-0-000579#18]
  - rule: IF customer light, topic canon THEN say not_really_no-at-canon
    support: 15
    probability: 0.2441
    alternatives: {no_not_very_light-at-canon: 0.1777}
    source: compiled
    evidence: [camera-shop-0-000002#5, camera-shop-0-000038#9, camera-shop-0-000061#3]
  - rule: IF customer iso_on_the_nikon, topic canon THEN say great_at_high_iso_which_makes_it_suitable-at-canon
    support: 41
    probability: 0.5581
    alternatives: {not_really_no-at-canon: 0.2149, which_makes_it_good_or_art_school-at-canon: 0.2111}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer tell_me_about, topic canon THEN say canon_2-at-canon
    support: 31
    probability: 0.4108
    alternatives: {one_of_our_most_popular_models-at-canon: 0.3201, not_suitable_in_white-at-canon: 0.1036}
    source: compiled
    evidence: [camera-shop-0-000878#5, camera-shop-0-000892#3, camera-shop-0-001008#7]
  - rule: IF customer can_it_do_long_exposure, topic canon THEN say able_to_do_long_exposures_one-at-canon
    support: 41
    probability: 0.8716
    alternatives: {not_all_no-at-canon: 0.1082}
    source: compiled
    evidence: [camera-shop-0-000510#7, camera-shop-0-000892#8]
  - rule: IF customer what_colors_does_this_come, topic canon THEN say not_really_no-at-canon
    support: 16
    probability: 0.2185
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.1357}
    source: compiled
    evidence: [camera-shop-0-000117#9, camera-shop-0-000468#10, camera-shop-0-000469#8]
  - rule: IF customer come_in_pink_2, topic canon THEN say not_really_no-at-canon
    support: 12
    probability: 0.2013
    alternatives: {no_it_is_not_available_in_pink-at-canon: 0.1225}
    source: compiled
    evidence: [camera-shop-0-000013#6, camera-shop-0-000411#17, camera-shop-0-000582#6]
  - rule: IF customer one_of_those_mirrorless_cameras, topic canon THEN say not_really_no-at-canon
    support: 11
    probability: 0.175
    alternatives: {no_it_is_not_a_mirrorless_camera-at-canon: 0.1037}
    source: compiled
    evidence: [camera-shop-0-000502#10, camera-shop-0-001164#12, camera-shop-0-001372#10]
  - rule: IF customer nikon_retouching, topic canon THEN say no_not_equipped_with_glamour_retouch_effects-at-canon
    support: 37
    probability: 0.5778
    alternatives: {not_really_no-at-canon: 0.2773, lot_really_no-at-canon: 0.14}
    source: compiled
    evidence: [camera-shop-0-000056#7, camera-shop-0-000197#12, camera-shop-0-000199#4]
  - rule: IF customer how_autofocus_on_the_nikon, topic canon THEN say no_it_is_not_equipped_with_many_autofocus_points-at-canon
    support: 42
    probability: 0.4525
    alternatives: {not_really_no-at-canon: 0.3553, not_all_no-at-canon: 0.1357}
    source: compiled
    evidence: [camera-shop-0-001286#15]
  - rule: IF customer tell_me_about_2, topic canon THEN say canon_2-at-canon
    support: 30
    probability: 0.4109
    alternatives: {one_of_our_most_popular_models-at-canon: 0.3202, not_suitable_in_white-at-canon: 0.1036}
    source: compiled
    evidence: [camera-shop-0-000080#7, camera-shop-0-000148#4, camera-shop-0-000224#3]
  - rule: IF customer come, topic canon THEN say not_really_no-at-canon
    support: 2
    probability: 0.0965
    source: compiled
    evidence: [camera-shop-0-000003#2, camera-shop-0-000022#15]
  - rule: IF customer nikon, topic canon THEN say no_it_is_not_quite_cheap-at-canon
    support: 27
    probability: 0.3984
    alternatives: {not_really_no-at-canon: 0.3699, no_not_very_light-at-canon: 0.1675}
    source: compiled
    evidence: [camera-shop-0-000081#3, camera-shop-0-000136#3, camera-shop-0-000158#4]
  - rule: IF customer version_or_shoot_afternoon, topic canon THEN say anything_else-at-canon
    support: 5
    probability: 0.6409
    alternatives: {what-at-canon: 0.3518}
    source: compiled
    evidence: [camera-shop-0-000280#4, camera-shop-0-001413#4, camera-shop-0-001650#3]
  - rule: IF customer sony, topic canon THEN say no_it_is_not_quite_cheap-at-canon
    support: 31
    probability: 0.368
    alternatives: {not_really_no-at-canon: 0.3096, no_not_very_light-at-canon: 0.1347, expensive_side-at-canon: 0.1294}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_point_and_shoot, topic canon THEN say not_really_no-at-canon
    support: 14
    probability: 0.4309
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-canon: 0.3858, not_all_no-at-canon: 0.1566}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer white_version, topic canon THEN say not_really_no-at-canon
    support: 8
    probability: 0.2229
    alternatives: {no_not_available_in_white-at-canon: 0.1167}
    source: compiled
    evidence: [camera-shop-0-000342#12, camera-shop-0-000439#11, camera-shop-0-000500#10]
  - rule: IF customer bulb_mode, topic canon THEN say equipped-at-canon
    support: 18
    probability: 0.2363
    alternatives: {not_really_no-at-canon: 0.1927}
    source: compiled
    evidence: [camera-shop-0-000027#3, camera-shop-0-000404#14, camera-shop-0-000681#11]
  - rule: IF customer heavy_is_the_nikon, topic canon THEN say no_not_very_light-at-canon
    support: 23
    probability: 0.3158
    alternatives: {not_really_no-at-canon: 0.235, quite_heavy-at-canon: 0.1669, no_it_is_not_quite_cheap-at-canon: 0.1078}
    source: compiled
    evidence: [camera-shop-0-000005#12, camera-shop-0-000117#5, camera-shop-0-000147#9]
  - rule: IF customer how_autofocus_sony, topic canon THEN say no_it_is_not_equipped_with_many_autofocus_points-at-canon
    support: 27
    probability: 0.5342
    alternatives: {not_really_no-at-canon: 0.3988}
    source: compiled
    evidence: [camera-shop-0-000040#7, camera-shop-0-000047#3, camera-shop-0-000108#10]
  - rule: IF customer alpha, topic canon THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 25
    probability: 0.3315
    alternatives: {not_really_no-at-canon: 0.2419, no_not_full_of_preset_modes-at-canon: 0.1438, not_all_no-at-canon: 0.1024}
    source: compiled
    evidence: [camera-shop-0-000016#9, camera-shop-0-000086#14, camera-shop-0-000164#7]
  - rule: IF customer glamour, topic canon THEN say not_really_no-at-canon
    support: 2
    probability: 0.1122
    source: compiled
    evidence: [camera-shop-0-000086#5, camera-shop-0-000099#7, camera-shop-0-000429#7]
  - rule: IF customer thank_2, topic canon THEN say thanks_3-at-canon
    support: 7
    probability: 0.5541
    alternatives: {how_can_i_help-at-canon: 0.1856, could_for_coming-at-canon: 0.1715}
    source: compiled
    evidence: [camera-shop-0-000859#4, camera-shop-0-001105#19]
  - rule: IF customer camera_mirrorless, topic canon THEN say not_really_no-at-canon
    support: 4
    probability: 0.1112
    source: compiled
    evidence: [camera-shop-0-000868#14, camera-shop-0-001039#8, camera-shop-0-001568#9]
  - rule: IF customer sony_light, topic canon THEN say no_not_very_light-at-canon
    support: 21
    probability: 0.3047
    alternatives: {not_really_no-at-canon: 0.2559, quite_heavy-at-canon: 0.1506, no_it_is_not_quite_cheap-at-canon: 0.1134}
    source: compiled
    evidence: [camera-shop-0-000000#7, camera-shop-0-000054#4, camera-shop-0-000081#7]
  - rule: IF customer bulb, topic canon THEN say equipped-at-canon
    support: 19
    probability: 0.6061
    alternatives: {not_really_no-at-canon: 0.2707, no_not_equipped_with_glamour_retouch_effects-at-canon: 0.1139}
    source: compiled
    evidence: [camera-shop-0-000338#13, camera-shop-0-000537#4, camera-shop-0-000625#6]
  - rule: IF customer can_i_get, topic canon THEN say available-at-canon
    support: 14
    probability: 0.2052
    alternatives: {not_really_no-at-canon: 0.1965, no_it_is_not_available_in_red-at-canon: 0.1593, no_it_is_not_available-at-canon: 0.1451}
    source: compiled
    evidence: [camera-shop-0-000002#6, camera-shop-0-000138#8, camera-shop-0-000414#9]
  - rule: IF customer much, topic canon THEN say thanks_3-at-canon
    support: 12
    probability: 0.5399
    alternatives: {could_for_coming-at-canon: 0.1833, how_can_i_help-at-canon: 0.1831}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000160#12, camera-shop-0-000166#12]
  - rule: IF customer modes_canon, topic canon THEN say not_really_no-at-canon
    support: 11
    probability: 0.2554
    alternatives: {no_not_full_of_preset_modes-at-canon: 0.1886, not_all_no-at-canon: 0.1161}
    source: compiled
    evidence: [camera-shop-0-000130#13, camera-shop-0-000278#12, camera-shop-0-000388#4]
  - rule: IF customer can_that_one_do_long_exposure, topic canon THEN say able_to_do_long_exposures_one-at-canon
    support: 21
    probability: 0.8699
    alternatives: {not_all_no-at-canon: 0.1099}
    source: compiled
    evidence: [camera-shop-0-000147#12, camera-shop-0-000177#7, camera-shop-0-000464#5]
  - rule: IF customer come_in_pink_3, topic canon THEN say not_really_no-at-canon
    support: 7
    probability: 0.2375
    alternatives: {no_it_is_not_available_in_pink-at-canon: 0.2048}
    source: compiled
    evidence: [camera-shop-0-000184#17, camera-shop-0-000502#11, camera-shop-0-000682#16]
  - rule: IF customer canon_modes, topic canon THEN say not_really_no-at-canon
    support: 10
    probability: 0.2688
    alternatives: {no_not_full_of_preset_modes-at-canon: 0.2159, not_all_no-at-canon: 0.1234, no_it_is_not_full_of_artistic_modes-at-canon: 0.1148}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer can_the_canon_eos_do_beauty_retouching, topic canon THEN say not_really_no-at-canon
    support: 9
    probability: 0.3693
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-canon: 0.3559, lot_really_no-at-canon: 0.1358, not_all_no-at-canon: 0.1354}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer black, topic canon THEN say available-at-canon
    support: 20
    probability: 0.4316
    alternatives: {no_it_is_not_available-at-canon: 0.1925, no_it_is_not_available_in_red-at-canon: 0.1848, not_really_no-at-canon: 0.1813}
    source: compiled
    evidence: [camera-shop-0-000079#6, camera-shop-0-000556#27, camera-shop-0-000782#13]
  - rule: IF customer sony_full_manual_control, topic canon THEN say fully_manual_if_you_want-at-canon
    support: 22
    probability: 0.6397
    alternatives: {one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.3603}
    source: compiled
    evidence: [camera-shop-0-000051#5, camera-shop-0-000052#20, camera-shop-0-000460#3]
  - rule: IF customer much_2, topic canon THEN say anything_else-at-canon
    support: 7
    probability: 0.5895
    alternatives: {what-at-canon: 0.3139}
    source: compiled
    evidence: [camera-shop-0-000558#4, camera-shop-0-001426#9, camera-shop-0-001616#18]
  - rule: IF customer thank_3, topic canon THEN say thanks_3-at-canon
    support: 9
    probability: 0.5541
    alternatives: {how_can_i_help-at-canon: 0.1784, could_for_coming-at-canon: 0.1771}
    source: compiled
    evidence: [camera-shop-0-000031#12, camera-shop-0-000057#10, camera-shop-0-000119#13]
  - rule: IF customer subject, topic canon THEN say anything_else-at-canon
    support: 2
    probability: 0.1977
    alternatives: {what-at-canon: 0.1132, not_really_no-at-canon: 0.1018}
    source: compiled
    evidence: [camera-shop-0-000040#3, camera-shop-0-000160#6, camera-shop-0-000176#4]
  - rule: IF customer what_but_nikon, topic canon THEN say canon_2-at-canon
    support: 2
    probability: 0.471
    alternatives: {one_of_our_most_popular_models-at-canon: 0.3768}
    source: compiled
    evidence: [camera-shop-0-000685#5, camera-shop-0-001266#8]
  - rule: IF customer sony_mirrorless, topic canon THEN say no_it_is_not_a_mirrorless_camera-at-canon
    support: 17
    probability: 0.5727
    alternatives: {not_really_no-at-canon: 0.4205}
    source: compiled
    evidence: [camera-shop-0-001237#19]
  - rule: IF customer nikon_come_colors, topic canon THEN say no_not_available_in_lots_of_colors-at-canon
    support: 18
    probability: 0.4843
    alternatives: {not_really_no-at-canon: 0.3162, no_it_is_not_available-at-canon: 0.1685}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer how_easy, topic canon THEN say not_really_no-at-canon
    support: 4
    probability: 0.1957
    alternatives: {no_not_very_light-at-canon: 0.1416}
    source: compiled
    evidence: [camera-shop-0-000564#4, camera-shop-0-000596#3, camera-shop-0-000616#5]
  - rule: IF customer want_to_buy_the_eos, topic canon THEN say ring_you_up_at_the_counter-at-canon
    support: 10
    probability: 0.725
    alternatives: {not_suitable_in_white-at-canon: 0.275}
    source: compiled
    evidence: [camera-shop-0-001747#26]
  - rule: IF customer one_dslr, topic canon THEN say dslr_one-at-canon
    support: 8
    probability: 0.185
    alternatives: {not_really_no-at-canon: 0.1675}
    source: compiled
    evidence: [camera-shop-0-001164#10, camera-shop-0-001209#16]
  - rule: IF customer coolpix_a_dslr, topic canon THEN say dslr_one-at-canon
    support: 13
    probability: 0.6859
    alternatives: {not_really_no-at-canon: 0.2978}
    source: compiled
    evidence: [camera-shop-0-000320#4]
  - rule: IF customer one_that_is_more, topic canon THEN say dslr_one-at-canon
    support: 2
    probability: 0.2326
    alternatives: {canon_2-at-canon: 0.1881, one_of_our_most_popular_models-at-canon: 0.1676, want_quite_cheap-at-nikon: 0.1237}
    source: compiled
    evidence: [camera-shop-0-000523#6, camera-shop-0-000616#8, camera-shop-0-000739#6]
  - rule: IF customer able_to_do_long_exposures, topic canon THEN say able_to_do_long_exposures_one-at-canon
    support: 5
    probability: 0.6943
    alternatives: {not_really_no-at-canon: 0.2613}
    source: compiled
    evidence: [camera-shop-0-000870#32, camera-shop-0-001180#13, camera-shop-0-001341#16]
  - rule: IF customer come_in_silver_camera, topic canon THEN say no_not_available_in_silver-at-canon
    support: 14
    probability: 0.379
    alternatives: {not_really_no-at-canon: 0.2217, no_it_is_not_available_in_pink-at-canon: 0.119, no_it_is_not_available-at-canon: 0.1022}
    source: compiled
    evidence: [camera-shop-0-000526#24, camera-shop-0-001192#14, camera-shop-0-001300#10]
  - rule: IF customer art_filters_on_the_nikon, topic canon THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 9
    probability: 0.2751
    alternatives: {not_really_no-at-canon: 0.2576, no_not_full_of_preset_modes-at-canon: 0.1178, not_all_no-at-canon: 0.1065}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer control_manually_coolpix, topic canon THEN say fully_manual_if_you_want-at-canon
    support: 11
    probability: 0.5561
    alternatives: {one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.3232, not_really_no-at-canon: 0.1207}
    source: compiled
    evidence: [camera-shop-0-000246#4, camera-shop-0-000464#3, camera-shop-0-000504#5]
  - rule: IF customer can_i_get_black, topic canon THEN say available-at-canon
    support: 11
    probability: 0.5192
    alternatives: {no_it_is_not_available-at-canon: 0.2379, no_it_is_not_available_in_red-at-canon: 0.2347}
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic canon THEN say not_really_no-at-canon
    support: 4
    probability: 0.3261
    alternatives: {no_it_is_not_a_mirrorless_camera-at-canon: 0.2085, not_all_no-at-canon: 0.1207}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer point_and_shoot_sony, topic canon THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 10
    probability: 0.5602
    alternatives: {not_really_no-at-canon: 0.4031}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000605#10, camera-shop-0-000866#7]
  - rule: IF customer one_that_is_more_equipped, topic canon THEN say no_not_equipped_with_glamour_retouch_effects-at-canon
    support: 2
    probability: 0.2815
    alternatives: {equipped-at-canon: 0.2501, not_really_no-at-canon: 0.2197}
    source: compiled
    evidence: [camera-shop-0-000345#6]
  - rule: IF customer shot_photos_canon, topic canon THEN say canon_2-at-canon
    support: 2
    probability: 0.213
    alternatives: {one_of_our_most_popular_models-at-canon: 0.1681, anything_else-at-canon: 0.1174, fully_manual_if_you_want-at-canon: 0.107}
    source: compiled
    evidence: [camera-shop-0-001034#6, camera-shop-0-001089#14]
  - rule: IF customer tell_he_about, topic canon THEN say canon_2-at-canon
    support: 10
    probability: 0.4148
    alternatives: {one_of_our_most_popular_models-at-canon: 0.3224, not_suitable_in_white-at-canon: 0.1032}
    source: compiled
    evidence: [camera-shop-0-001341#15]
  - rule: IF customer how_heavy_is_the_canon, topic canon THEN say not_really_no-at-canon
    support: 3
    probability: 0.2554
    alternatives: {no_not_very_light-at-canon: 0.1898}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer purple_nikon, topic canon THEN say no_it_is_not_available-at-canon
    support: 8
    probability: 0.2723
    alternatives: {not_really_no-at-canon: 0.2444, available-at-canon: 0.1467, no_it_is_not_available_in_red-at-canon: 0.1464}
    source: compiled
    evidence: [camera-shop-0-001892#9]
  - rule: IF customer thank_i_ll_buy, topic canon THEN say ring_you_up_at_the_counter-at-canon
    support: 6
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000093#13, camera-shop-0-000107#12, camera-shop-0-000239#4]
  - rule: IF customer point_any_shoot, topic canon THEN say not_really_no-at-canon
    support: 3
    probability: 0.2859
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-canon: 0.221, not_all_no-at-canon: 0.1054}
    source: compiled
    evidence: [camera-shop-0-000300#5, camera-shop-0-000675#6]
  - rule: IF customer sony_come_in_white, topic canon THEN say no_not_available_in_white-at-canon
    support: 8
    probability: 0.3199
    alternatives: {not_really_no-at-canon: 0.229, now_unfortunately_this_one_is_not_available-at-canon: 0.165, not_all_no-at-canon: 0.1346}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000088#8, camera-shop-0-000146#3]
  - rule: IF customer nikon_bulb, topic canon THEN say equipped-at-canon
    support: 7
    probability: 0.5326
    alternatives: {not_really_no-at-canon: 0.2221, able_to_do_long_exposures_one-at-canon: 0.1277, not_all_no-at-canon: 0.1062}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer thank_which, topic canon THEN say thanks_3-at-canon
    support: 4
    probability: 0.5409
    alternatives: {how_can_i_help-at-canon: 0.189, could_for_coming-at-canon: 0.1796}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer sony_have_a_full_frame_sensor, topic canon THEN say full_frame_camera-at-canon
    support: 7
    probability: 0.6444
    alternatives: {not_really_no-at-canon: 0.2292, light_2-at-canon: 0.1014}
    source: compiled
    evidence: [camera-shop-0-000428#5, camera-shop-0-000546#3, camera-shop-0-000712#11]
  - rule: IF customer can_it_do_bulb_exposures, topic canon THEN say equipped-at-canon
    support: 6
    probability: 0.3741
    alternatives: {not_really_no-at-canon: 0.2632, not_all_no-at-canon: 0.1111}
    source: compiled
    evidence: [camera-shop-0-000080#8]
  - rule: IF customer coolpix_come, topic canon THEN say no_it_is_not_available_in_pink-at-canon
    support: 8
    probability: 0.426
    alternatives: {not_really_no-at-canon: 0.2224, now_unfortunately_this_one_is_not_available-at-canon: 0.1899, no_not_available_in_silver-at-canon: 0.1482}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer sony_black, topic canon THEN say available-at-canon
    support: 6
    probability: 0.3429
    alternatives: {no_it_is_not_available-at-canon: 0.1833, not_really_no-at-canon: 0.1609, no_it_is_not_available_in_red-at-canon: 0.1517}
    source: compiled
    evidence: [camera-shop-0-000086#19, camera-shop-0-000134#2, camera-shop-0-000194#21]
  - rule: IF customer say_, topic canon THEN say anything_else-at-canon
    support: 3
    probability: 0.3351
    alternatives: {canon_2-at-canon: 0.2087, what-at-canon: 0.1745, one_of_our_most_popular_models-at-canon: 0.1627}
    source: compiled
    evidence: [camera-shop-0-000703#14, camera-shop-0-001094#4]
  - rule: IF customer many_outdoors_points, topic canon THEN say no_it_is_not_equipped_with_many_autofocus_points-at-canon
    support: 4
    probability: 0.2818
    alternatives: {not_really_no-at-canon: 0.2477, great_at_high_iso_which_makes_it_suitable-at-canon: 0.1838}
    source: compiled
    evidence: [camera-shop-0-000581#17, camera-shop-0-001237#14]
  - rule: IF customer one_that_is_more_equipped_autofocus_points, topic canon THEN say no_it_is_not_equipped_with_many_autofocus_points-at-canon
    support: 2
    probability: 0.4324
    alternatives: {not_really_no-at-canon: 0.3498, equipped_with_many_autofocus_points_sony-at-nikon: 0.1456}
    source: compiled
    evidence: [camera-shop-0-000018#7]
  - rule: IF customer sony_retouch, topic canon THEN say not_really_no-at-canon
    support: 2
    probability: 0.2788
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-canon: 0.2125, not_all_no-at-canon: 0.1028}
    source: compiled
    evidence: [camera-shop-0-000009#11]
  - rule: IF customer i, topic canon THEN say anything_else-at-canon
    support: 4
    probability: 0.6523
    alternatives: {what-at-canon: 0.3405}
    source: compiled
    evidence: [camera-shop-0-000061#4]
  - rule: IF customer i_2, topic canon THEN say anything_else-at-canon
    support: 3
    probability: 0.5636
    alternatives: {what-at-canon: 0.2958, able_to_do_long_exposures_one-at-canon: 0.131}
    source: compiled
    evidence: [camera-shop-0-000232#4]
  - rule: IF customer can_this_do_dog_exposure, topic canon THEN say able_to_do_long_exposures_one-at-canon
    support: 4
    probability: 0.4806
    alternatives: {not_really_no-at-canon: 0.2117, not_all_no-at-canon: 0.1209}
    source: compiled
    evidence: [camera-shop-0-000926#1]
  - rule: IF customer uh, topic canon THEN say anything_else-at-canon
    support: 3
    probability: 0.6443
    alternatives: {what-at-canon: 0.3392}
    source: compiled
    evidence: [camera-shop-0-000015#7, camera-shop-0-000016#12, camera-shop-0-000307#9]
  - rule: IF customer proper_mostly_camera, topic canon THEN say dslr_one-at-canon
    support: 3
    probability: 0.6252
    alternatives: {full_frame_camera-at-canon: 0.3489}
    source: compiled
    evidence: [camera-shop-0-000021#7, camera-shop-0-000897#13]
  - rule: IF unknown, topic canon THEN say not_really_no-at-canon
    support: 194
    probability: 0.0945
    source: compiled
    evidence: [camera-shop-0-000019#3, camera-shop-0-000022#30, camera-shop-0-000034#3]
  # topic nikon (its words: nikon, coolpix, available)
  - rule: IF customer family_pictures, topic nikon THEN say let-at-nikon
    support: 316
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000032#8, camera-shop-0-000079#25, camera-shop-0-000080#5]
  - rule: IF customer thank, topic nikon THEN say coming-at-nikon
    support: 748
    probability: 0.6937
    alternatives: {full_frame_camera-at-nikon: 0.1705, coming-at-sony: 0.1358}
    source: compiled
    evidence: [camera-shop-0-000587#14, camera-shop-0-000615#11, camera-shop-0-000704#10]
  - rule: IF customer huh_or_see, topic nikon THEN say anything_else-at-nikon
    support: 561
    probability: 0.5112
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-nikon: 0.271, what-at-nikon: 0.2103}
    source: compiled
    evidence: [camera-shop-0-000000#6, camera-shop-0-000022#8, camera-shop-0-000029#6]
  - rule: IF customer thank_much_or_excuse_or_help, topic nikon THEN say not_really_no-at-nikon
    support: 38
    probability: 0.0732
    source: compiled
    evidence: [camera-shop-0-000026#9, camera-shop-0-000043#4, camera-shop-0-000072#4]
  - rule: IF customer about, topic nikon THEN say nikon_2-at-nikon
    support: 306
    probability: 0.3451
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.3074, sony_2-at-nikon: 0.2844}
    source: compiled
    evidence: [camera-shop-0-000084#5, camera-shop-0-000662#15, camera-shop-0-000739#5]
  - rule: IF customer about_the_sony, topic nikon THEN say nikon_2-at-nikon
    support: 271
    probability: 0.3453
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.3075, sony_2-at-nikon: 0.2846}
    source: compiled
    evidence: [camera-shop-0-000456#7]
  - rule: IF customer control_manually, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 204
    probability: 0.4523
    alternatives: {not_really_no-at-nikon: 0.4029, now-at-nikon: 0.1182}
    source: compiled
    evidence: [camera-shop-0-000005#14, camera-shop-0-000049#4, camera-shop-0-000091#6]
  - rule: IF customer iso, topic nikon THEN say no_it_is_not_great_at_high_iso-at-nikon
    support: 141
    probability: 0.3554
    alternatives: {not_really_no-at-nikon: 0.3481, now-at-nikon: 0.1007, not_all_no-at-nikon: 0.1005}
    source: compiled
    evidence: [camera-shop-0-000015#4, camera-shop-0-000049#18, camera-shop-0-000105#27]
  - rule: IF customer ll, topic nikon THEN say ring_you_up_at_the_counter-at-nikon
    support: 121
    probability: 0.5655
    alternatives: {expensive_side-at-nikon: 0.2125, great_ring_you_but_at_the_counter-at-nikon: 0.175}
    source: compiled
    evidence: [camera-shop-0-000214#19, camera-shop-0-000438#4, camera-shop-0-000635#8]
  - rule: IF customer cheap, topic nikon THEN say quite_cheap-at-nikon
    support: 125
    probability: 0.3558
    alternatives: {quite_great-at-nikon: 0.1914, not_really_no-at-nikon: 0.1775, light_2-at-nikon: 0.1157}
    source: compiled
    evidence: [camera-shop-0-000021#11, camera-shop-0-000031#8, camera-shop-0-000048#4]
  - rule: IF customer ll_canon, topic nikon THEN say ring_you_up_at_the_counter-at-nikon
    support: 93
    probability: 0.6657
    alternatives: {expensive_side-at-nikon: 0.2768}
    source: compiled
    evidence: [camera-shop-0-000008#9, camera-shop-0-000009#12, camera-shop-0-000034#4]
  - rule: IF customer weigh_a_lot_or_expensive, topic nikon THEN say not_really_no-at-nikon
    support: 45
    probability: 0.1181
    source: compiled
    evidence: [camera-shop-0-000031#7, camera-shop-0-000040#4, camera-shop-0-000062#4]
  - rule: IF customer preset_modes, topic nikon THEN say one_is_full_of_preset_modes-at-nikon
    support: 119
    probability: 0.4993
    alternatives: {not_really_no-at-nikon: 0.1728, camera_is_all_in_red-at-nikon: 0.1631, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1467}
    source: compiled
    evidence: [camera-shop-0-000001#5, camera-shop-0-000007#20, camera-shop-0-000144#20]
  - rule: IF customer buy, topic nikon THEN say ring_you_up_at_the_counter-at-nikon
    support: 98
    probability: 0.545
    alternatives: {great_ring_you_but_at_the_counter-at-nikon: 0.2083, expensive_side-at-nikon: 0.1921}
    source: compiled
    evidence: [camera-shop-0-000006#11, camera-shop-0-000016#26, camera-shop-0-000051#9]
  - rule: IF customer no_idea_yet_or_not_sure, topic nikon THEN say nikon_2-at-nikon
    support: 12
    probability: 0.2175
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.1958, sony_2-at-nikon: 0.1826, not_really_no-at-nikon: 0.1701}
    source: compiled
    evidence: [camera-shop-0-000007#40, camera-shop-0-000115#8, camera-shop-0-000183#4]
  - rule: IF customer can_this_do_beauty_retouching, topic nikon THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 80
    probability: 0.3975
    alternatives: {camera_is_equipped_with_glamour_retouch_effects-at-nikon: 0.1952, not_really_no-at-nikon: 0.1718}
    source: compiled
    evidence: [camera-shop-0-000026#10, camera-shop-0-000364#7, camera-shop-0-000595#4]
  - rule: IF customer camera_in_black, topic nikon THEN say available-at-nikon
    support: 87
    probability: 0.2183
    alternatives: {should_mention_it_is_available_in_black-at-nikon: 0.1654, manual_in_black-at-nikon: 0.1505, available_in_purple-at-nikon: 0.1082}
    source: compiled
    evidence: [camera-shop-0-000022#11, camera-shop-0-000170#5, camera-shop-0-000197#8]
  - rule: IF customer full_frame, topic nikon THEN say not_really_no-at-nikon
    support: 35
    probability: 0.4458
    alternatives: {no_not_a_full_frame_camera-at-nikon: 0.3883, not_all_no-at-nikon: 0.1286}
    source: compiled
    evidence: [camera-shop-0-000198#9, camera-shop-0-000240#6, camera-shop-0-000328#10]
  - rule: IF customer can_long_exposure, topic nikon THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 90
    probability: 0.443
    alternatives: {now-at-nikon: 0.2542, not_really_no-at-nikon: 0.2126}
    source: compiled
    evidence: [camera-shop-0-000091#4, camera-shop-0-000094#7, camera-shop-0-000105#41]
  - rule: IF customer full_frame_sensor, topic nikon THEN say not_really_no-at-nikon
    support: 30
    probability: 0.4098
    alternatives: {no_not_a_full_frame_camera-at-nikon: 0.3589, not_all_no-at-nikon: 0.1197}
    source: compiled
    evidence: [camera-shop-0-000049#16, camera-shop-0-000114#7, camera-shop-0-000121#6]
  - rule: IF customer how_heavy, topic nikon THEN say light_2-at-nikon
    support: 71
    probability: 0.3547
    alternatives: {not_really_no-at-nikon: 0.2044, quite_cheap-at-nikon: 0.1377}
    source: compiled
    evidence: [camera-shop-0-000103#7, camera-shop-0-000270#13, camera-shop-0-000288#8]
  - rule: IF customer mirrorless_cameras, topic nikon THEN say no_it_is_not_a_mirrorless_camera-at-nikon
    support: 51
    probability: 0.3808
    alternatives: {not_really_no-at-nikon: 0.3584, not_all_no-at-nikon: 0.1363, quite_cheap-at-nikon: 0.1066}
    source: compiled
    evidence: [camera-shop-0-000086#23, camera-shop-0-000105#31, camera-shop-0-000217#5]
  - rule: IF customer high_iso, topic nikon THEN say not_really_no-at-nikon
    support: 27
    probability: 0.3569
    alternatives: {no_it_is_not_great_at_high_iso-at-nikon: 0.3429, now-at-nikon: 0.1035, not_all_no-at-nikon: 0.1002}
    source: compiled
    evidence: [camera-shop-0-000114#9, camera-shop-0-000167#14, camera-shop-0-000184#7]
  - rule: IF customer control_manually_on_the_canon, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 52
    probability: 0.5583
    alternatives: {not_really_no-at-nikon: 0.4081}
    source: compiled
    evidence: [camera-shop-0-000065#3, camera-shop-0-000430#3, camera-shop-0-000435#3]
  - rule: IF customer dslr_camera, topic nikon THEN say not_really_no-at-nikon
    support: 19
    probability: 0.2533
    alternatives: {no_it_is_not_a_dslr-at-nikon: 0.2117}
    source: compiled
    evidence: [camera-shop-0-000203#4, camera-shop-0-000217#8, camera-shop-0-000270#9]
  - rule: IF customer art_filters, topic nikon THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 47
    probability: 0.3037
    alternatives: {not_really_no-at-nikon: 0.2598, one_is_full_of_preset_modes-at-nikon: 0.1807}
    source: compiled
    evidence: [camera-shop-0-000130#5, camera-shop-0-000144#23, camera-shop-0-000204#12]
  - rule: IF customer one, topic nikon THEN say not_really_no-at-nikon
    support: 16
    probability: 0.2808
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.2181, no_unfortunately_this_one_is_not-at-nikon: 0.1839}
    source: compiled
    evidence: [camera-shop-0-000144#21, camera-shop-0-000436#12, camera-shop-0-000746#7]
  - rule: IF customer modes_on_the_sony, topic nikon THEN say one_is_full_of_preset_modes-at-nikon
    support: 52
    probability: 0.5426
    alternatives: {camera_is_all_in_red-at-nikon: 0.1711, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1403, not_really_no-at-nikon: 0.1296}
    source: compiled
    evidence: [camera-shop-0-000214#18, camera-shop-0-001348#7]
  - rule: IF customer iso_on_this_canon, topic nikon THEN say no_it_is_not_great_at_high_iso-at-nikon
    support: 49
    probability: 0.4695
    alternatives: {not_really_no-at-nikon: 0.3234}
    source: compiled
    evidence: [camera-shop-0-001933#34]
  - rule: IF customer light, topic nikon THEN say light_2-at-nikon
    support: 30
    probability: 0.279
    alternatives: {not_really_no-at-nikon: 0.1996, quite_cheap-at-nikon: 0.112}
    source: compiled
    evidence: [camera-shop-0-000182#11, camera-shop-0-000364#4, camera-shop-0-000536#3]
  - rule: IF customer can_long_exposure_canon, topic nikon THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 44
    probability: 0.4708
    alternatives: {now-at-nikon: 0.2597, not_really_no-at-nikon: 0.1737}
    source: compiled
    evidence: [camera-shop-0-000498#7, camera-shop-0-001761#4]
  - rule: IF customer camera_do_bulb, topic nikon THEN say not_really_no-at-nikon
    support: 13
    probability: 0.4343
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.3678, now-at-nikon: 0.1782}
    source: compiled
    evidence: [camera-shop-0-000011#4, camera-shop-0-000144#26, camera-shop-0-000177#12]
  - rule: IF customer iso_on_the_nikon, topic nikon THEN say not_really_no-at-nikon
    support: 22
    probability: 0.3552
    alternatives: {no_it_is_not_great_at_high_iso-at-nikon: 0.3502, now-at-nikon: 0.1018}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer can_it_do_long_exposure, topic nikon THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 41
    probability: 0.4693
    alternatives: {now-at-nikon: 0.2581, not_really_no-at-nikon: 0.1758}
    source: compiled
    evidence: [camera-shop-0-000097#5, camera-shop-0-000818#5, camera-shop-0-000833#43]
  - rule: IF customer what_colors_come, topic nikon THEN say available_in_lots_of_colors-at-nikon
    support: 26
    probability: 0.1234
    source: compiled
    evidence: [camera-shop-0-000524#4, camera-shop-0-000658#16, camera-shop-0-001869#5]
  - rule: IF customer what_colors_does_this_come, topic nikon THEN say available_in_lots_of_colors-at-nikon
    support: 29
    probability: 0.1616
    alternatives: {not_really_no-at-nikon: 0.1105}
    source: compiled
    evidence: [camera-shop-0-000293#5, camera-shop-0-000482#4, camera-shop-0-000870#7]
  - rule: IF customer come_in_pink_2, topic nikon THEN say available_in_pink-at-nikon
    support: 20
    probability: 0.1561
    alternatives: {not_really_no-at-nikon: 0.1033}
    source: compiled
    evidence: [camera-shop-0-000566#3, camera-shop-0-000567#6, camera-shop-0-000742#7]
  - rule: IF customer weigh_a_lot, topic nikon THEN say not_really_no-at-nikon
    support: 11
    probability: 0.2747
    alternatives: {no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.174, no_it_is_not_quite_heavy-at-nikon: 0.1655, light_2-at-nikon: 0.1377}
    source: compiled
    evidence: [camera-shop-0-000103#6, camera-shop-0-001020#4, camera-shop-0-001609#8]
  - rule: IF customer one_of_those_mirrorless_cameras, topic nikon THEN say not_really_no-at-nikon
    support: 17
    probability: 0.1864
    alternatives: {no_it_is_not_a_mirrorless_camera-at-nikon: 0.1243}
    source: compiled
    evidence: [camera-shop-0-000022#12, camera-shop-0-000257#5, camera-shop-0-000283#8]
  - rule: IF customer tell_me_about_2, topic nikon THEN say nikon_2-at-nikon
    support: 30
    probability: 0.3451
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.3073, sony_2-at-nikon: 0.2845}
    source: compiled
    evidence: [camera-shop-0-000238#16, camera-shop-0-000831#8, camera-shop-0-001362#2]
  - rule: IF customer art_filters_on_the_canon, topic nikon THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 30
    probability: 0.3714
    alternatives: {not_really_no-at-nikon: 0.259, one_is_full_of_preset_modes-at-nikon: 0.172}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer come, topic nikon THEN say anything_else-at-nikon
    support: 3
    probability: 0.0719
    source: compiled
    evidence: [camera-shop-0-000022#13, camera-shop-0-000029#5, camera-shop-0-000042#6]
  - rule: IF customer version_or_shoot_afternoon, topic nikon THEN say anything_else-at-nikon
    support: 5
    probability: 0.4993
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-nikon: 0.265, what-at-nikon: 0.2357}
    source: compiled
    evidence: [camera-shop-0-000075#8, camera-shop-0-000197#9, camera-shop-0-001829#5]
  - rule: IF customer full_frame_canon, topic nikon THEN say no_not_a_full_frame_camera-at-nikon
    support: 30
    probability: 0.4701
    alternatives: {not_really_no-at-nikon: 0.366, not_all_no-at-nikon: 0.1159}
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer sony, topic nikon THEN say quite_cheap-at-nikon
    support: 31
    probability: 0.4258
    alternatives: {quite_great-at-nikon: 0.2327, not_really_no-at-nikon: 0.128, light_2-at-nikon: 0.114}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_point_and_shoot, topic nikon THEN say point_and_shoot_camera-at-nikon
    support: 26
    probability: 0.5143
    alternatives: {camera_is_very_light-at-nikon: 0.2405, not_really_no-at-nikon: 0.1479}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer white_version, topic nikon THEN say no_not_available_in_white-at-nikon
    support: 13
    probability: 0.1472
    alternatives: {not_really_no-at-nikon: 0.1467}
    source: compiled
    evidence: [camera-shop-0-000076#8, camera-shop-0-001284#18, camera-shop-0-001503#6]
  - rule: IF customer bulb_mode, topic nikon THEN say not_really_no-at-nikon
    support: 10
    probability: 0.2154
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.1429}
    source: compiled
    evidence: [camera-shop-0-000086#26, camera-shop-0-000236#14, camera-shop-0-000402#7]
  - rule: IF customer how_autofocus_sony, topic nikon THEN say equipped_with_many_autofocus_points-at-nikon
    support: 27
    probability: 0.5196
    alternatives: {many_autofocus_points-at-nikon: 0.4686}
    source: compiled
    evidence: [camera-shop-0-000040#7, camera-shop-0-000047#3, camera-shop-0-000108#10]
  - rule: IF customer alpha, topic nikon THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 23
    probability: 0.3778
    alternatives: {not_really_no-at-nikon: 0.2217, one_is_full_of_preset_modes-at-nikon: 0.2137}
    source: compiled
    evidence: [camera-shop-0-000016#9, camera-shop-0-000086#14, camera-shop-0-000164#7]
  - rule: IF customer glamour, topic nikon THEN say not_really_no-at-nikon
    support: 2
    probability: 0.0865
    source: compiled
    evidence: [camera-shop-0-000144#16, camera-shop-0-000233#6, camera-shop-0-001735#6]
  - rule: IF customer thank_2, topic nikon THEN say coming-at-nikon
    support: 10
    probability: 0.719
    alternatives: {full_frame_camera-at-nikon: 0.1549, coming-at-sony: 0.1261}
    source: compiled
    evidence: [camera-shop-0-001205#10, camera-shop-0-001813#11]
  - rule: IF customer camera_mirrorless, topic nikon THEN say not_really_no-at-nikon
    support: 5
    probability: 0.1136
    source: compiled
    evidence: [camera-shop-0-000038#5, camera-shop-0-000082#8, camera-shop-0-000232#11]
  - rule: IF customer sony_light, topic nikon THEN say light_2-at-nikon
    support: 22
    probability: 0.4879
    alternatives: {not_really_no-at-nikon: 0.2199, quite_cheap-at-nikon: 0.159, no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.1169}
    source: compiled
    evidence: [camera-shop-0-000000#7, camera-shop-0-000054#4, camera-shop-0-000081#7]
  - rule: IF customer bulb, topic nikon THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 18
    probability: 0.3483
    alternatives: {not_really_no-at-nikon: 0.34, now-at-nikon: 0.1543, equipped_with_glamour_retouch_effects-at-nikon: 0.1394}
    source: compiled
    evidence: [camera-shop-0-000630#8, camera-shop-0-000774#10]
  - rule: IF customer can_i_get, topic nikon THEN say available-at-nikon
    support: 15
    probability: 0.1588
    alternatives: {available_in_red-at-nikon: 0.1208, manual_in_black-at-nikon: 0.113, should_mention_it_is_available_in_black-at-nikon: 0.1114}
    source: compiled
    evidence: [camera-shop-0-000318#13, camera-shop-0-000449#2, camera-shop-0-000932#10]
  - rule: IF customer much, topic nikon THEN say coming-at-nikon
    support: 18
    probability: 0.6933
    alternatives: {full_frame_camera-at-nikon: 0.1712, coming-at-sony: 0.1355}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000160#12, camera-shop-0-000166#12]
  - rule: IF customer modes_canon, topic nikon THEN say one_is_full_of_preset_modes-at-nikon
    support: 19
    probability: 0.3943
    alternatives: {not_really_no-at-nikon: 0.1525, camera_is_all_in_red-at-nikon: 0.1315, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1201}
    source: compiled
    evidence: [camera-shop-0-000682#7, camera-shop-0-000951#5, camera-shop-0-001070#6]
  - rule: IF customer can_that_one_do_long_exposure, topic nikon THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 21
    probability: 0.4603
    alternatives: {now-at-nikon: 0.2565, not_really_no-at-nikon: 0.1865}
    source: compiled
    evidence: [camera-shop-0-000054#6, camera-shop-0-000371#23, camera-shop-0-001206#5]
  - rule: IF customer dslr, topic nikon THEN say no_it_is_not_a_dslr-at-nikon
    support: 17
    probability: 0.4288
    alternatives: {not_really_no-at-nikon: 0.4048, no_it_is_not_great_at_high_iso-at-nikon: 0.138}
    source: compiled
    evidence: [camera-shop-0-000254#13, camera-shop-0-000907#9, camera-shop-0-001823#5]
  - rule: IF customer canon, topic nikon THEN say not_really_no-at-nikon
    support: 4
    probability: 0.2665
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.2586, no_unfortunately_this_one_is_not-at-nikon: 0.2176, light_2-at-nikon: 0.1139}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000094#10, camera-shop-0-000098#6]
  - rule: IF customer canon_modes, topic nikon THEN say one_is_full_of_preset_modes-at-nikon
    support: 18
    probability: 0.4937
    alternatives: {not_really_no-at-nikon: 0.1734, camera_is_all_in_red-at-nikon: 0.1611, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1532}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer can_the_canon_eos_do_beauty_retouching, topic nikon THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 17
    probability: 0.451
    alternatives: {camera_is_equipped_with_glamour_retouch_effects-at-nikon: 0.2242, not_really_no-at-nikon: 0.1463}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer black, topic nikon THEN say available-at-nikon
    support: 20
    probability: 0.2469
    alternatives: {should_mention_it_is_available_in_black-at-nikon: 0.186, manual_in_black-at-nikon: 0.1685, available_in_purple-at-nikon: 0.1172}
    source: compiled
    evidence: [camera-shop-0-000031#10, camera-shop-0-000334#9, camera-shop-0-000394#16]
  - rule: IF customer canon_a_dslr, topic nikon THEN say no_it_is_not_a_dslr-at-nikon
    support: 21
    probability: 0.6178
    alternatives: {not_really_no-at-nikon: 0.343}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer sony_full_manual_control, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 22
    probability: 0.5743
    alternatives: {not_really_no-at-nikon: 0.3902}
    source: compiled
    evidence: [camera-shop-0-001194#5]
  - rule: IF customer much_2, topic nikon THEN say anything_else-at-nikon
    support: 7
    probability: 0.4451
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-nikon: 0.2363, what-at-nikon: 0.1934}
    source: compiled
    evidence: [camera-shop-0-000007#25, camera-shop-0-000236#11, camera-shop-0-000929#4]
  - rule: IF customer thank_3, topic nikon THEN say coming-at-nikon
    support: 13
    probability: 0.6938
    alternatives: {full_frame_camera-at-nikon: 0.1694, coming-at-sony: 0.1368}
    source: compiled
    evidence: [camera-shop-0-000031#12, camera-shop-0-000057#10, camera-shop-0-000119#13]
  - rule: IF customer what_but_nikon, topic nikon THEN say nikon_2-at-nikon
    support: 2
    probability: 0.2604
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.2338, sony_2-at-nikon: 0.2171, not_really_no-at-nikon: 0.1396}
    source: compiled
    evidence: [camera-shop-0-000225#18, camera-shop-0-000394#14, camera-shop-0-001493#5]
  - rule: IF customer sony_mirrorless, topic nikon THEN say no_it_is_not_a_mirrorless_camera-at-nikon
    support: 18
    probability: 0.5306
    alternatives: {not_really_no-at-nikon: 0.3151, not_all_no-at-nikon: 0.1454}
    source: compiled
    evidence: [camera-shop-0-000044#6, camera-shop-0-000190#12, camera-shop-0-000221#17]
  - rule: IF customer how_easy, topic nikon THEN say light_2-at-nikon
    support: 9
    probability: 0.2002
    alternatives: {not_really_no-at-nikon: 0.1696, quite_cheap-at-nikon: 0.1171}
    source: compiled
    evidence: [camera-shop-0-000774#14, camera-shop-0-001084#8]
  - rule: IF customer want_to_buy_the_eos, topic nikon THEN say ring_you_up_at_the_counter-at-nikon
    support: 9
    probability: 0.6807
    alternatives: {expensive_side-at-nikon: 0.2618}
    source: compiled
    evidence: [camera-shop-0-000085#3, camera-shop-0-000115#11, camera-shop-0-000269#7]
  - rule: IF customer one_dslr, topic nikon THEN say not_really_no-at-nikon
    support: 5
    probability: 0.1769
    alternatives: {no_it_is_not_a_dslr-at-nikon: 0.128}
    source: compiled
    evidence: [camera-shop-0-000052#8, camera-shop-0-000407#4, camera-shop-0-000485#12]
  - rule: IF customer one_that_is_more, topic nikon THEN say want_the_nikon_it_is_available-at-nikon
    support: 4
    probability: 0.1864
    alternatives: {sony_it_is_available_in_white-at-sony: 0.1551, want_the_nikon_it_is_available-at-canon: 0.1395, want_the_canon_available-at-canon: 0.1231}
    source: compiled
    evidence: [camera-shop-0-000161#7, camera-shop-0-000519#6, camera-shop-0-000742#27]
  - rule: IF customer able_to_do_long_exposures, topic nikon THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 5
    probability: 0.1997
    alternatives: {want_the_nikon_it_is_available-at-nikon: 0.1312, now-at-nikon: 0.1218, want_the_canon_it_is_able-at-sony: 0.1203}
    source: compiled
    evidence: [camera-shop-0-000004#6, camera-shop-0-000147#7, camera-shop-0-000690#15]
  - rule: IF customer come_tell, topic nikon THEN say available_silver-at-nikon
    support: 3
    probability: 0.1185
    source: compiled
    evidence: [camera-shop-0-000727#4]
  - rule: IF customer something_fully_manual_if_you_want_instead, topic nikon THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 8
    probability: 0.2719
    alternatives: {want_the_nikon_it_is_available-at-nikon: 0.1997, sony_it_is_available_in_white-at-sony: 0.1612, want_the_nikon_it_is_available-at-canon: 0.1605}
    source: compiled
    evidence: [camera-shop-0-000455#5, camera-shop-0-000588#4, camera-shop-0-001386#16]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic nikon THEN say no_it_is_not_a_mirrorless_camera-at-nikon
    support: 7
    probability: 0.347
    alternatives: {not_really_no-at-nikon: 0.3202, not_all_no-at-nikon: 0.1181, quite_cheap-at-nikon: 0.1078}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer point_and_shoot_sony, topic nikon THEN say point_and_shoot_camera-at-nikon
    support: 10
    probability: 0.5822
    alternatives: {camera_is_very_light-at-nikon: 0.2734, not_really_no-at-nikon: 0.1159}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000605#10, camera-shop-0-000866#7]
  - rule: IF customer nikon_mirrorless, topic nikon THEN say not_really_no-at-nikon
    support: 6
    probability: 0.2913
    alternatives: {no_it_is_not_a_mirrorless_camera-at-nikon: 0.2434}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer one_that_is_more_equipped, topic nikon THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 2
    probability: 0.1779
    alternatives: {want_the_nikon_it_is_available-at-nikon: 0.1375, sony_it_is_available_in_white-at-sony: 0.114, want_the_nikon_it_is_available-at-canon: 0.1029}
    source: compiled
    evidence: [camera-shop-0-000283#10, camera-shop-0-000354#4, camera-shop-0-000507#4]
  - rule: IF customer one_that_is_more_quite, topic nikon THEN say want_the_nikon_it_is_available-at-nikon
    support: 6
    probability: 0.2279
    alternatives: {sony_it_is_available_in_white-at-sony: 0.1866, want_the_nikon_it_is_available-at-canon: 0.1767, want_the_canon_available-at-canon: 0.1578}
    source: compiled
    evidence: [camera-shop-0-000094#8, camera-shop-0-000184#8, camera-shop-0-000280#6]
  - rule: IF customer something_great_at_high_iso_instead, topic nikon THEN say no_it_is_not_great_at_high_iso-at-nikon
    support: 3
    probability: 0.4084
    alternatives: {not_really_no-at-nikon: 0.2906, canon_is_the_one_that_is_great_at_high_iso-at-canon: 0.2549}
    source: compiled
    evidence: [camera-shop-0-000703#21, camera-shop-0-001424#10]
  - rule: IF customer shot_photos_canon, topic nikon THEN say nikon_2-at-nikon
    support: 2
    probability: 0.1891
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.1695, sony_2-at-nikon: 0.1566, anything_else-at-nikon: 0.1052}
    source: compiled
    evidence: [camera-shop-0-001602#4, camera-shop-0-001635#3]
  - rule: IF customer tell_he_about, topic nikon THEN say nikon_2-at-nikon
    support: 10
    probability: 0.3457
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.3079, sony_2-at-nikon: 0.2848}
    source: compiled
    evidence: [camera-shop-0-000595#3, camera-shop-0-000848#10, camera-shop-0-001740#2]
  - rule: IF customer can_i_control_nothing_manually, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 3
    probability: 0.4646
    alternatives: {not_really_no-at-nikon: 0.3619, no_it_is_not_a_dslr-at-nikon: 0.1329}
    source: compiled
    evidence: [camera-shop-0-000077#10, camera-shop-0-000221#11, camera-shop-0-001089#1]
  - rule: IF customer camera_heavy, topic nikon THEN say not_really_no-at-nikon
    support: 2
    probability: 0.1738
    alternatives: {light_2-at-nikon: 0.1258, point_and_shoot_camera-at-nikon: 0.1093, no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.1011}
    source: compiled
    evidence: [camera-shop-0-001323#11, camera-shop-0-001531#22]
  - rule: IF customer heavy, topic nikon THEN say not_really_no-at-nikon
    support: 2
    probability: 0.2855
    alternatives: {no_it_is_not_quite_heavy-at-nikon: 0.2355, no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.2319, light_2-at-nikon: 0.1431}
    source: compiled
    evidence: [camera-shop-0-000170#7, camera-shop-0-000746#17, camera-shop-0-001008#5]
  - rule: IF customer how_heavy_is_the_canon, topic nikon THEN say light_2-at-nikon
    support: 6
    probability: 0.3153
    alternatives: {not_really_no-at-nikon: 0.2143, quite_cheap-at-nikon: 0.1246}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer canon_have_bulb, topic nikon THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 9
    probability: 0.5248
    alternatives: {not_really_no-at-nikon: 0.2834, now-at-nikon: 0.1597}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer thank_i_ll_buy, topic nikon THEN say ring_you_up_at_the_counter-at-nikon
    support: 6
    probability: 0.5624
    alternatives: {expensive_side-at-nikon: 0.2088, great_ring_you_but_at_the_counter-at-nikon: 0.1783}
    source: compiled
    evidence: [camera-shop-0-000093#13, camera-shop-0-000107#12, camera-shop-0-000239#4]
  - rule: IF customer sony_come_in_white, topic nikon THEN say no_not_available_in_white-at-nikon
    support: 8
    probability: 0.5519
    alternatives: {one_nice_thing_is_that_it_is_available_in_black-at-nikon: 0.2744, available_silver-at-nikon: 0.1465}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000088#8, camera-shop-0-000146#3]
  - rule: IF customer thank_which, topic nikon THEN say coming-at-nikon
    support: 7
    probability: 0.6948
    alternatives: {full_frame_camera-at-nikon: 0.1686, coming-at-sony: 0.1367}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer one_come_in_black, topic nikon THEN say available-at-nikon
    support: 8
    probability: 0.251
    alternatives: {should_mention_it_is_available_in_black-at-nikon: 0.192, manual_in_black-at-nikon: 0.1704, available_in_purple-at-nikon: 0.1137}
    source: compiled
    evidence: [camera-shop-0-000581#10, camera-shop-0-000801#4, camera-shop-0-001060#17]
  - rule: IF customer can_it_do_bulb_exposures, topic nikon THEN say not_really_no-at-nikon
    support: 3
    probability: 0.366
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.263, now-at-nikon: 0.1423, no_it_is_not_great_at_high_iso-at-nikon: 0.1193}
    source: compiled
    evidence: [camera-shop-0-000241#2, camera-shop-0-001671#9, camera-shop-0-001945#6]
  - rule: IF customer can_i_get_black_2, topic nikon THEN say available-at-nikon
    support: 5
    probability: 0.2415
    alternatives: {should_mention_it_is_available_in_black-at-nikon: 0.1876, manual_in_black-at-nikon: 0.1647, available_in_purple-at-nikon: 0.1153}
    source: compiled
    evidence: [camera-shop-0-000251#2, camera-shop-0-001209#22, camera-shop-0-001348#25]
  - rule: IF customer sony_black, topic nikon THEN say available-at-nikon
    support: 6
    probability: 0.219
    alternatives: {should_mention_it_is_available_in_black-at-nikon: 0.1612, manual_in_black-at-nikon: 0.1525, available_in_purple-at-nikon: 0.1201}
    source: compiled
    evidence: [camera-shop-0-000086#19, camera-shop-0-000134#2, camera-shop-0-000194#21]
  - rule: IF customer canon_weigh_a_lot, topic nikon THEN say no_it_is_not_quite_heavy-at-nikon
    support: 5
    probability: 0.2854
    alternatives: {no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.272, not_really_no-at-nikon: 0.24, light_2-at-nikon: 0.1728}
    source: compiled
    evidence: [camera-shop-0-001100#8]
  - rule: IF customer night_iso, topic nikon THEN say no_it_is_not_great_at_high_iso-at-nikon
    support: 3
    probability: 0.2585
    alternatives: {anything_else-at-nikon: 0.1868, not_really_no-at-nikon: 0.1827, what-at-nikon: 0.1055}
    source: compiled
    evidence: [camera-shop-0-000905#3, camera-shop-0-001513#13]
  - rule: IF customer one_that_is_more_equipped_autofocus_points, topic nikon THEN say equipped_with_many_autofocus_points-at-nikon
    support: 2
    probability: 0.2615
    alternatives: {equipped_with_many_autofocus_points_sony-at-sony: 0.2537, many_autofocus_points-at-nikon: 0.2371, want_the_nikon_it_is_available-at-nikon: 0.1148}
    source: compiled
    evidence: [camera-shop-0-000411#13, camera-shop-0-000416#7, camera-shop-0-000630#11]
  - rule: IF customer camera_come_in_red, topic nikon THEN say available_in_red-at-nikon
    support: 3
    probability: 0.2227
    alternatives: {available-at-nikon: 0.1443, available_in_purple-at-nikon: 0.1209, not_really_no-at-nikon: 0.1091}
    source: compiled
    evidence: [camera-shop-0-000038#8, camera-shop-0-000674#8, camera-shop-0-000995#12]
  - rule: IF customer i, topic nikon THEN say anything_else-at-nikon
    support: 4
    probability: 0.5127
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-nikon: 0.2726, what-at-nikon: 0.2077}
    source: compiled
    evidence: [camera-shop-0-000061#4, camera-shop-0-000248#3, camera-shop-0-000618#16]
  - rule: IF customer one_come_in_purple, topic nikon THEN say available_in_purple-at-nikon
    support: 4
    probability: 0.146
    alternatives: {available-at-nikon: 0.1015}
    source: compiled
    evidence: [camera-shop-0-001970#6]
  - rule: IF customer can_this_do_dog_exposure, topic nikon THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 4
    probability: 0.3333
    alternatives: {not_really_no-at-nikon: 0.2893, now-at-nikon: 0.2215}
    source: compiled
    evidence: [camera-shop-0-000556#8, camera-shop-0-001457#8]
  - rule: IF customer bulb_mode_2, topic nikon THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 4
    probability: 0.2411
    alternatives: {want_the_nikon_it_is_available-at-nikon: 0.1517, not_really_no-at-nikon: 0.1381, want_the_nikon_it_is_available-at-canon: 0.1251}
    source: compiled
    evidence: [camera-shop-0-001332#14, camera-shop-0-001673#13]
  - rule: IF customer one_have_full_manual, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 4
    probability: 0.4344
    alternatives: {not_really_no-at-nikon: 0.4182, now-at-nikon: 0.1225}
    source: compiled
    evidence: [camera-shop-0-000238#40, camera-shop-0-000748#14, camera-shop-0-001609#6]
  - rule: IF customer uh, topic nikon THEN say anything_else-at-nikon
    support: 3
    probability: 0.5098
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-nikon: 0.2718, what-at-nikon: 0.2073}
    source: compiled
    evidence: [camera-shop-0-000015#7, camera-shop-0-000016#12, camera-shop-0-000307#9]
  - rule: IF customer canon_come_in_silver, topic nikon THEN say available_silver-at-nikon
    support: 4
    probability: 0.3477
    alternatives: {not_really_no-at-nikon: 0.1316, available_in_pink-at-nikon: 0.1114, available_an_pink-at-nikon: 0.1055}
    source: compiled
    evidence: [camera-shop-0-000159#5, camera-shop-0-000466#4, camera-shop-0-000618#3]
  - rule: IF unknown, topic nikon THEN say not_really_no-at-nikon
    support: 185
    probability: 0.0717
    source: compiled
    evidence: [camera-shop-0-000000#5, camera-shop-0-000007#11, camera-shop-0-000008#6]
  # topic sony (its words: sony, alpha)
  - rule: IF customer family_pictures, topic sony THEN say let-at-sony
    support: 484
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000029#12, camera-shop-0-000043#3, camera-shop-0-000045#9]
  - rule: IF customer think_about, topic sony THEN say what-at-sony
    support: 104
    probability: 0.8924
    alternatives: {camera_its_a_fully_frame-at-sony: 0.1076}
    source: compiled
    evidence: [camera-shop-0-000246#9, camera-shop-0-000314#5, camera-shop-0-000393#6]
  - rule: IF customer huh_or_see, topic sony THEN say anything_else-at-sony
    support: 559
    probability: 0.6332
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-sony: 0.2214, what-at-sony: 0.1375}
    source: compiled
    evidence: [camera-shop-0-000010#7, camera-shop-0-000010#13, camera-shop-0-000016#17]
  - rule: IF customer thank_much_or_excuse_or_help, topic sony THEN say not_really_no-at-sony
    support: 39
    probability: 0.0739
    source: compiled
    evidence: [camera-shop-0-000021#3, camera-shop-0-000062#17, camera-shop-0-000082#6]
  - rule: IF customer about, topic sony THEN say sony_2-at-sony
    support: 313
    probability: 0.334
    alternatives: {one_of_our_most_popular_models-at-sony: 0.2942, nikon_2-at-sony: 0.29}
    source: compiled
    evidence: [camera-shop-0-000197#3, camera-shop-0-000252#2, camera-shop-0-000619#5]
  - rule: IF customer about_the_nikon, topic sony THEN say sony_2-at-sony
    support: 314
    probability: 0.3341
    alternatives: {one_of_our_most_popular_models-at-sony: 0.2941, nikon_2-at-sony: 0.2898}
    source: compiled
    evidence: [camera-shop-0-000309#7, camera-shop-0-000532#9, camera-shop-0-000833#4]
  - rule: IF customer point_and_shoot, topic sony THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 214
    probability: 0.3888
    alternatives: {not_really_no-at-sony: 0.386, expensive_side-at-sony: 0.1362}
    source: compiled
    evidence: [camera-shop-0-000007#9, camera-shop-0-000022#26, camera-shop-0-000028#10]
  - rule: IF customer how_autofocus, topic sony THEN say equipped_with_many_autofocus_points-at-sony
    support: 219
    probability: 0.6607
    alternatives: {not_really_no-at-sony: 0.2167, expensive_side-at-sony: 0.1149}
    source: compiled
    evidence: [camera-shop-0-000005#10, camera-shop-0-000052#16, camera-shop-0-000071#5]
  - rule: IF customer iso, topic sony THEN say not_really_no-at-sony
    support: 67
    probability: 0.4372
    alternatives: {no_it_is_not_great_at_high_iso-at-sony: 0.4187, no_unfortunately_this_one_is_not_2-at-sony: 0.1004}
    source: compiled
    evidence: [camera-shop-0-000012#5, camera-shop-0-000016#18, camera-shop-0-000028#11]
  - rule: IF customer artistic_modes, topic sony THEN say full_of_artistic_modes_which_makes_it_great-at-sony
    support: 126
    probability: 0.3659
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.2066, not_really_no-at-sony: 0.1968, full_of_preset_modes_which_makes-at-sony: 0.1572}
    source: compiled
    evidence: [camera-shop-0-000138#7, camera-shop-0-000196#6, camera-shop-0-000197#5]
  - rule: IF customer ll, topic sony THEN say ring_you_up_at_the_counter-at-sony
    support: 75
    probability: 0.5026
    alternatives: {excellent_choice_let_s_go-at-sony: 0.4974}
    source: compiled
    evidence: [camera-shop-0-000002#10, camera-shop-0-000021#12, camera-shop-0-000026#15]
  - rule: IF customer purple, topic sony THEN say not_really_no-at-sony
    support: 53
    probability: 0.2132
    alternatives: {no_it_is_not_available-at-sony: 0.184, available-at-sony: 0.1206, no_it_is_not_available_in_red-at-sony: 0.1094}
    source: compiled
    evidence: [camera-shop-0-000008#5, camera-shop-0-000032#5, camera-shop-0-000052#14]
  - rule: IF customer ll_canon, topic sony THEN say ring_you_up_at_the_counter-at-sony
    support: 67
    probability: 0.5078
    alternatives: {excellent_choice_let_s_go-at-sony: 0.4922}
    source: compiled
    evidence: [camera-shop-0-000008#9, camera-shop-0-000009#12, camera-shop-0-000034#4]
  - rule: IF customer preset_modes, topic sony THEN say one_is_full_of_preset_modes-at-sony
    support: 120
    probability: 0.3903
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.3336, not_really_no-at-sony: 0.1134, full_of_artistic_modes_which_makes_it_great-at-sony: 0.1127}
    source: compiled
    evidence: [camera-shop-0-000028#5, camera-shop-0-000076#9, camera-shop-0-000190#8]
  - rule: IF customer modes, topic sony THEN say one_is_full_of_preset_modes-at-sony
    support: 131
    probability: 0.4284
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.3675, full_of_artistic_modes_which_makes_it_great-at-sony: 0.1125}
    source: compiled
    evidence: [camera-shop-0-000022#23, camera-shop-0-000026#5, camera-shop-0-000062#19]
  - rule: IF customer buy, topic sony THEN say ring_you_up_at_the_counter-at-sony
    support: 60
    probability: 0.5156
    alternatives: {excellent_choice_let_s_go-at-sony: 0.4844}
    source: compiled
    evidence: [camera-shop-0-000016#26, camera-shop-0-000133#15, camera-shop-0-000193#5]
  - rule: IF customer no_idea_yet_or_not_sure, topic sony THEN say sony_2-at-sony
    support: 12
    probability: 0.2193
    alternatives: {one_of_our_most_popular_models-at-sony: 0.1984, nikon_2-at-sony: 0.191, not_really_no-at-sony: 0.1614}
    source: compiled
    evidence: [camera-shop-0-000190#11, camera-shop-0-000217#10, camera-shop-0-000935#8]
  - rule: IF customer come_in_silver, topic sony THEN say available_silver-at-sony
    support: 106
    probability: 0.411
    alternatives: {not_really_no-at-sony: 0.1385}
    source: compiled
    evidence: [camera-shop-0-000007#8, camera-shop-0-000022#21, camera-shop-0-000030#3]
  - rule: IF customer can_this_do_beauty_retouching, topic sony THEN say not_really_no-at-sony
    support: 46
    probability: 0.3076
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-sony: 0.2945}
    source: compiled
    evidence: [camera-shop-0-000052#12, camera-shop-0-000060#10, camera-shop-0-000088#9]
  - rule: IF customer retouch_effects, topic sony THEN say no_not_equipped_with_glamour_retouch_effects-at-sony
    support: 100
    probability: 0.544
    alternatives: {not_really_no-at-sony: 0.424}
    source: compiled
    evidence: [camera-shop-0-000010#6, camera-shop-0-000025#2, camera-shop-0-000194#20]
  - rule: IF customer red, topic sony THEN say not_really_no-at-sony
    support: 40
    probability: 0.2641
    alternatives: {no_it_is_not_available_in_red-at-sony: 0.1959, no_it_is_not_available-at-sony: 0.1388, available-at-sony: 0.1357}
    source: compiled
    evidence: [camera-shop-0-000113#5, camera-shop-0-000134#12, camera-shop-0-000213#10]
  - rule: IF customer camera_or_one, topic sony THEN say not_really_no-at-sony
    support: 38
    probability: 0.1458
    source: compiled
    evidence: [camera-shop-0-000144#14, camera-shop-0-001043#19, camera-shop-0-001126#7]
  - rule: IF customer come_in_white, topic sony THEN say available_in_white-at-sony
    support: 73
    probability: 0.1821
    alternatives: {not_really_no-at-sony: 0.1603, one_2-at-sony: 0.1192}
    source: compiled
    evidence: [camera-shop-0-000029#11, camera-shop-0-000353#14, camera-shop-0-000444#15]
  - rule: IF customer camera_in_black, topic sony THEN say available-at-sony
    support: 84
    probability: 0.2731
    alternatives: {not_really_no-at-sony: 0.1416, no_it_is_not_available-at-sony: 0.1345, available_fine-at-sony: 0.1269}
    source: compiled
    evidence: [camera-shop-0-000105#16, camera-shop-0-000144#6, camera-shop-0-000257#12]
  - rule: IF customer full_frame, topic sony THEN say no_not_a_full_frame_camera-at-sony
    support: 75
    probability: 0.3755
    alternatives: {not_really_no-at-sony: 0.2712}
    source: compiled
    evidence: [camera-shop-0-000123#12, camera-shop-0-000184#10, camera-shop-0-000247#13]
  - rule: IF customer can_long_exposure, topic sony THEN say able_to_do_long_exposures_one-at-sony
    support: 91
    probability: 0.6231
    alternatives: {which_makes_it_good_or_art_school-at-sony: 0.1512, want_the_canon_it_is_able-at-canon: 0.113}
    source: compiled
    evidence: [camera-shop-0-000109#5, camera-shop-0-000147#8, camera-shop-0-000187#10]
  - rule: IF customer come_in_pink, topic sony THEN say no_it_is_not_available_in_pink-at-sony
    support: 75
    probability: 0.3256
    alternatives: {not_really_no-at-sony: 0.2778, available_silver-at-sony: 0.1154, no_it_is_not_available-at-sony: 0.1065}
    source: compiled
    evidence: [camera-shop-0-000029#9, camera-shop-0-000247#14, camera-shop-0-000287#12]
  - rule: IF customer one_that_is_more_available, topic sony THEN say canon_fully_manual_if_you_want-at-canon
    support: 13
    probability: 0.3365
    alternatives: {available_black-at-sony: 0.1517, nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.1467, want_the_canon-at-canon: 0.1429}
    source: compiled
    evidence: [camera-shop-0-000288#13, camera-shop-0-000332#7, camera-shop-0-000706#5]
  - rule: IF customer can_this_do_long_exposure, topic sony THEN say able_to_do_long_exposures_one-at-sony
    support: 69
    probability: 0.5074
    alternatives: {which_makes_it_good_or_art_school-at-sony: 0.1253, not_really_no-at-sony: 0.1117}
    source: compiled
    evidence: [camera-shop-0-000028#9, camera-shop-0-000044#4, camera-shop-0-000164#8]
  - rule: IF customer high_iso, topic sony THEN say not_really_no-at-sony
    support: 27
    probability: 0.4448
    alternatives: {no_it_is_not_great_at_high_iso-at-sony: 0.4086}
    source: compiled
    evidence: [camera-shop-0-000005#8, camera-shop-0-000007#7, camera-shop-0-000053#9]
  - rule: IF customer control_manually_on_the_canon, topic sony THEN say fully_manual_if_you_want-at-sony
    support: 53
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000285#15, camera-shop-0-000403#10, camera-shop-0-000598#26]
  - rule: IF customer dslr_camera, topic sony THEN say not_really_no-at-sony
    support: 25
    probability: 0.2622
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.1536}
    source: compiled
    evidence: [camera-shop-0-000010#9, camera-shop-0-000052#13, camera-shop-0-000204#6]
  - rule: IF customer art_filters, topic sony THEN say full_of_artistic_modes_which_makes_it_great-at-sony
    support: 49
    probability: 0.3765
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.2445, full_of_preset_modes_which_makes-at-sony: 0.1902, not_really_no-at-sony: 0.1714}
    source: compiled
    evidence: [camera-shop-0-000204#4, camera-shop-0-000223#12, camera-shop-0-000353#7]
  - rule: IF customer one, topic sony THEN say not_really_no-at-sony
    support: 17
    probability: 0.1961
    alternatives: {no_unfortunately_this_one_is_not-at-sony: 0.1842, no_it_is_not_on_the_expensive_side-at-sony: 0.1657, no_it_is_not-at-sony: 0.1057}
    source: compiled
    evidence: [camera-shop-0-000012#6, camera-shop-0-000245#8, camera-shop-0-000309#13]
  - rule: IF customer modes_on_the_nikon, topic sony THEN say one_is_full_of_preset_modes-at-sony
    support: 56
    probability: 0.4744
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.4083, full_of_artistic_modes_which_makes_it_great-at-sony: 0.1129}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer come_in_different_colors, topic sony THEN say not_really_no-at-sony
    support: 15
    probability: 0.283
    alternatives: {no_not_available_in_lots_of_colors-at-sony: 0.2386, no_it_is_not_available-at-sony: 0.1409, available-at-sony: 0.1093}
    source: compiled
    evidence: [camera-shop-0-000025#3, camera-shop-0-000067#4, camera-shop-0-000098#5]
  - rule: IF customer nikon_a_point_and_shoot, topic sony THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 57
    probability: 0.4974
    alternatives: {not_really_no-at-sony: 0.3269, expensive_side-at-sony: 0.1388}
    source: compiled
    evidence: [camera-shop-0-000101#2, camera-shop-0-000452#2]
  - rule: IF customer iso_on_this_canon, topic sony THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 49
    probability: 0.5115
    alternatives: {not_really_no-at-sony: 0.3488}
    source: compiled
    evidence: [camera-shop-0-000332#5, camera-shop-0-000690#22, camera-shop-0-001791#7]
  - rule: IF customer light, topic sony THEN say light_2-at-sony
    support: 29
    probability: 0.2931
    alternatives: {not_really_no-at-sony: 0.1907, quite_cheap-at-sony: 0.1158, no_it_is_not_quite_heavy-at-sony: 0.1096}
    source: compiled
    evidence: [camera-shop-0-000466#13, camera-shop-0-000963#5, camera-shop-0-001064#7]
  - rule: IF customer can_long_exposure_canon, topic sony THEN say able_to_do_long_exposures_one-at-sony
    support: 45
    probability: 0.5833
    alternatives: {which_makes_it_good_or_art_school-at-sony: 0.1404, want_the_canon_it_is_able-at-canon: 0.1058}
    source: compiled
    evidence: [camera-shop-0-000320#6, camera-shop-0-001378#7, camera-shop-0-001799#4]
  - rule: IF customer camera_do_bulb, topic sony THEN say not_really_no-at-sony
    support: 15
    probability: 0.4603
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.381, no_not_equipped_with_glamour_retouch_effects-at-sony: 0.1427}
    source: compiled
    evidence: [camera-shop-0-000371#15, camera-shop-0-000412#12, camera-shop-0-000422#13]
  - rule: IF customer iso_on_the_nikon, topic sony THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 40
    probability: 0.4552
    alternatives: {not_really_no-at-sony: 0.4004}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer tell_me_about, topic sony THEN say sony_2-at-sony
    support: 32
    probability: 0.3336
    alternatives: {one_of_our_most_popular_models-at-sony: 0.294, nikon_2-at-sony: 0.2895}
    source: compiled
    evidence: [camera-shop-0-000387#6, camera-shop-0-000520#2, camera-shop-0-000595#11]
  - rule: IF customer what_colors_come, topic sony THEN say not_really_no-at-sony
    support: 15
    probability: 0.153
    source: compiled
    evidence: [camera-shop-0-000556#20, camera-shop-0-000587#11, camera-shop-0-001123#6]
  - rule: IF customer what_colors_does_this_come, topic sony THEN say not_really_no-at-sony
    support: 20
    probability: 0.2074
    alternatives: {no_not_available_in_lots_of_colors-at-sony: 0.1152}
    source: compiled
    evidence: [camera-shop-0-000048#6, camera-shop-0-000088#15, camera-shop-0-000105#14]
  - rule: IF customer come_in_pink_2, topic sony THEN say not_really_no-at-sony
    support: 12
    probability: 0.1747
    alternatives: {no_it_is_not_available_in_pink-at-sony: 0.1294}
    source: compiled
    evidence: [camera-shop-0-000173#3, camera-shop-0-000195#3, camera-shop-0-000285#6]
  - rule: IF customer weigh_a_lot, topic sony THEN say not_really_no-at-sony
    support: 14
    probability: 0.2424
    alternatives: {no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.1418, no_it_is_not_quite_heavy-at-sony: 0.1207, light_2-at-sony: 0.1201}
    source: compiled
    evidence: [camera-shop-0-000004#7, camera-shop-0-000007#6, camera-shop-0-000167#17]
  - rule: IF customer nikon_retouching, topic sony THEN say no_not_equipped_with_glamour_retouch_effects-at-sony
    support: 36
    probability: 0.635
    alternatives: {not_really_no-at-sony: 0.3307}
    source: compiled
    evidence: [camera-shop-0-000556#17, camera-shop-0-000951#12]
  - rule: IF customer how_autofocus_on_the_nikon, topic sony THEN say equipped_with_many_autofocus_points-at-sony
    support: 43
    probability: 0.8746
    alternatives: {expensive_side-at-sony: 0.1173}
    source: compiled
    evidence: [camera-shop-0-000630#4, camera-shop-0-001042#7]
  - rule: IF customer art_filters_on_the_canon, topic sony THEN say full_of_artistic_modes_which_makes_it_great-at-sony
    support: 31
    probability: 0.4305
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.2241, full_of_preset_modes_which_makes-at-sony: 0.1696, not_really_no-at-sony: 0.1559}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer come, topic sony THEN say not_really_no-at-sony
    support: 2
    probability: 0.0813
    source: compiled
    evidence: [camera-shop-0-000321#5, camera-shop-0-000521#15, camera-shop-0-000872#13]
  - rule: IF customer nikon, topic sony THEN say quite_cheap-at-sony
    support: 27
    probability: 0.609
    alternatives: {light_2-at-sony: 0.1958, not_really_no-at-sony: 0.1832}
    source: compiled
    evidence: [camera-shop-0-000194#19, camera-shop-0-001462#1]
  - rule: IF customer version_or_shoot_afternoon, topic sony THEN say anything_else-at-sony
    support: 5
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000133#13, camera-shop-0-001252#20, camera-shop-0-001284#33]
  - rule: IF customer full_frame_canon, topic sony THEN say no_not_a_full_frame_camera-at-sony
    support: 31
    probability: 0.536
    alternatives: {not_really_no-at-sony: 0.2095, lot_really_no-at-sony: 0.1268}
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer canon_point_and_shoot, topic sony THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 26
    probability: 0.3369
    alternatives: {not_really_no-at-sony: 0.3182, expensive_side-at-sony: 0.118}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer bulb_mode, topic sony THEN say not_really_no-at-sony
    support: 11
    probability: 0.2423
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.155}
    source: compiled
    evidence: [camera-shop-0-000105#10, camera-shop-0-000223#6, camera-shop-0-000309#14]
  - rule: IF customer heavy_is_the_nikon, topic sony THEN say light_2-at-sony
    support: 23
    probability: 0.409
    alternatives: {no_it_is_not_quite_heavy-at-sony: 0.147, not_really_no-at-sony: 0.1427, quite_cheap-at-sony: 0.1252}
    source: compiled
    evidence: [camera-shop-0-000005#12, camera-shop-0-000117#5, camera-shop-0-000147#9]
  - rule: IF customer glamour, topic sony THEN say not_really_no-at-sony
    support: 2
    probability: 0.0877
    source: compiled
    evidence: [camera-shop-0-000158#3, camera-shop-0-000223#9, camera-shop-0-000258#21]
  - rule: IF customer camera_mirrorless, topic sony THEN say not_really_no-at-sony
    support: 4
    probability: 0.1022
    source: compiled
    evidence: [camera-shop-0-000511#33, camera-shop-0-001087#7, camera-shop-0-001519#4]
  - rule: IF customer dslr, topic sony THEN say not_really_no-at-sony
    support: 7
    probability: 0.3436
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.278, no_unfortunately_this_one_is_not_2-at-sony: 0.1116, no_it_is_not_great_at_high_iso-at-sony: 0.1016}
    source: compiled
    evidence: [camera-shop-0-000101#5, camera-shop-0-000247#10, camera-shop-0-000440#5]
  - rule: IF customer come_in_pink_3, topic sony THEN say not_really_no-at-sony
    support: 8
    probability: 0.2356
    alternatives: {no_it_is_not_available_in_pink-at-sony: 0.2312}
    source: compiled
    evidence: [camera-shop-0-000045#10, camera-shop-0-000309#8, camera-shop-0-000870#11]
  - rule: IF customer canon, topic sony THEN say no_unfortunately_this_one_is_not-at-sony
    support: 15
    probability: 0.1889
    alternatives: {no_it_is_not_on_the_expensive_side-at-sony: 0.1705, not_really_no-at-sony: 0.1602, no_it_is_not-at-sony: 0.1096}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000094#10, camera-shop-0-000098#6]
  - rule: IF customer canon_modes, topic sony THEN say one_is_full_of_preset_modes-at-sony
    support: 18
    probability: 0.3873
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.3305, full_of_artistic_modes_which_makes_it_great-at-sony: 0.1203, not_really_no-at-sony: 0.1125}
    source: compiled
    evidence: [camera-shop-0-000584#2, camera-shop-0-000665#7, camera-shop-0-000730#3]
  - rule: IF customer can_the_canon_eos_do_beauty_retouching, topic sony THEN say no_not_equipped_with_glamour_retouch_effects-at-sony
    support: 17
    probability: 0.4689
    alternatives: {not_really_no-at-sony: 0.3816, one_is_full_of_preset_modes-at-sony: 0.1198}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer canon_a_dslr, topic sony THEN say no_it_is_not_a_dslr-at-sony
    support: 22
    probability: 0.4228
    alternatives: {not_really_no-at-sony: 0.295, no_unfortunately_this_one_is_not_2-at-sony: 0.1331}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer much_2, topic sony THEN say anything_else-at-sony
    support: 7
    probability: 0.5255
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-sony: 0.1861, what-at-sony: 0.1617}
    source: compiled
    evidence: [camera-shop-0-000742#20, camera-shop-0-000750#19, camera-shop-0-000911#12]
  - rule: IF customer subject, topic sony THEN say anything_else-at-sony
    support: 2
    probability: 0.1658
    source: compiled
    evidence: [camera-shop-0-001201#4, camera-shop-0-001322#4, camera-shop-0-001547#23]
  - rule: IF customer what_but_nikon, topic sony THEN say sony_2-at-sony
    support: 2
    probability: 0.3522
    alternatives: {one_of_our_most_popular_models-at-sony: 0.3139, nikon_2-at-sony: 0.3066}
    source: compiled
    evidence: [camera-shop-0-000052#1, camera-shop-0-000106#1, camera-shop-0-000194#23]
  - rule: IF customer nikon_come_colors, topic sony THEN say no_not_available_in_lots_of_colors-at-sony
    support: 18
    probability: 0.377
    alternatives: {not_really_no-at-sony: 0.258, no_it_is_not_available-at-sony: 0.1713, available-at-sony: 0.1383}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer want_to_buy_the_eos, topic sony THEN say ring_you_up_at_the_counter-at-sony
    support: 6
    probability: 0.5047
    alternatives: {excellent_choice_let_s_go-at-sony: 0.4953}
    source: compiled
    evidence: [camera-shop-0-000085#3, camera-shop-0-000115#11, camera-shop-0-000269#7]
  - rule: IF customer one_dslr, topic sony THEN say not_really_no-at-sony
    support: 6
    probability: 0.1786
    source: compiled
    evidence: [camera-shop-0-000197#4, camera-shop-0-000221#20, camera-shop-0-000418#16]
  - rule: IF customer coolpix_a_dslr, topic sony THEN say not_really_no-at-sony
    support: 4
    probability: 0.3537
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.3298, no_unfortunately_this_one_is_not_2-at-sony: 0.1286}
    source: compiled
    evidence: [camera-shop-0-001586#21]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want, topic sony THEN say canon_fully_manual_if_you_want-at-canon
    support: 16
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000238#20, camera-shop-0-000506#14, camera-shop-0-000728#13]
  - rule: IF customer able_to_do_long_exposures, topic sony THEN say able_to_do_long_exposures_one-at-sony
    support: 6
    probability: 0.6339
    alternatives: {want_the_canon_it_is_able-at-canon: 0.3308}
    source: compiled
    evidence: [camera-shop-0-000187#13, camera-shop-0-000311#7, camera-shop-0-000519#18]
  - rule: IF customer come_in_silver_camera, topic sony THEN say available_silver-at-sony
    support: 12
    probability: 0.5318
    alternatives: {not_really_no-at-sony: 0.1404, no_it_is_not_available_in_pink-at-sony: 0.1186, one_2-at-sony: 0.114}
    source: compiled
    evidence: [camera-shop-0-001000#4, camera-shop-0-001120#13]
  - rule: IF customer art_filters_on_the_nikon, topic sony THEN say full_of_artistic_modes_which_makes_it_great-at-sony
    support: 9
    probability: 0.3499
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.1889, not_really_no-at-sony: 0.1684, full_of_preset_modes_which_makes-at-sony: 0.1431}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer control_manually_coolpix, topic sony THEN say fully_manual_if_you_want-at-sony
    support: 11
    probability: 0.7842
    alternatives: {not_really_no-at-sony: 0.2158}
    source: compiled
    evidence: [camera-shop-0-000246#4, camera-shop-0-000464#3, camera-shop-0-000504#5]
  - rule: IF customer can_i_get_black, topic sony THEN say available-at-sony
    support: 11
    probability: 0.3073
    alternatives: {no_it_is_not_available-at-sony: 0.1444, available_fine-at-sony: 0.1415, not_really_no-at-sony: 0.1314}
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer come_tell, topic sony THEN say available_silver-at-sony
    support: 3
    probability: 0.1415
    source: compiled
    evidence: [camera-shop-0-000466#16, camera-shop-0-001261#9, camera-shop-0-001645#8]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic sony THEN say mirrorless_camera-at-sony
    support: 7
    probability: 0.3474
    alternatives: {not_really_no-at-sony: 0.2251}
    source: compiled
    evidence: [camera-shop-0-000432#4]
  - rule: IF customer nikon_mirrorless, topic sony THEN say mirrorless_camera-at-sony
    support: 10
    probability: 0.3405
    alternatives: {not_really_no-at-sony: 0.199}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer one_that_is_more_equipped, topic sony THEN say no_not_equipped_with_glamour_retouch_effects-at-sony
    support: 2
    probability: 0.2666
    alternatives: {not_really_no-at-sony: 0.2047, nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.1912, want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon: 0.1173}
    source: compiled
    evidence: [camera-shop-0-000184#13, camera-shop-0-000213#7, camera-shop-0-000424#6]
  - rule: IF customer something_great_at_high_iso_instead, topic sony THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 3
    probability: 0.3864
    alternatives: {canon_is_the_one_that_is_great_at_high_iso-at-canon: 0.2849, not_really_no-at-sony: 0.2552}
    source: compiled
    evidence: [camera-shop-0-000519#21, camera-shop-0-000961#9, camera-shop-0-001332#11]
  - rule: IF customer one_expensive_side, topic sony THEN say no_unfortunately_this_one_is_not-at-sony
    support: 5
    probability: 0.2118
    alternatives: {no_it_is_not_on_the_expensive_side-at-sony: 0.192, not_really_no-at-sony: 0.1737, no_it_is_not-at-sony: 0.122}
    source: compiled
    evidence: [camera-shop-0-000001#7]
  - rule: IF customer can_i_control_nothing_manually, topic sony THEN say fully_manual_if_you_want-at-sony
    support: 3
    probability: 0.7002
    alternatives: {not_really_no-at-sony: 0.1529, no_it_is_not_a_dslr-at-sony: 0.1018}
    source: compiled
    evidence: [camera-shop-0-000077#10, camera-shop-0-000221#11, camera-shop-0-001089#1]
  - rule: IF customer camera_heavy, topic sony THEN say not_really_no-at-sony
    support: 3
    probability: 0.1665
    alternatives: {light_2-at-sony: 0.1145}
    source: compiled
    evidence: [camera-shop-0-000388#13, camera-shop-0-000868#12, camera-shop-0-000928#10]
  - rule: IF customer heavy, topic sony THEN say no_unfortunately_this_one_is_not_quite_heavy-at-sony
    support: 8
    probability: 0.2456
    alternatives: {not_really_no-at-sony: 0.2449, no_it_is_not_quite_heavy-at-sony: 0.1927, light_2-at-sony: 0.1761}
    source: compiled
    evidence: [camera-shop-0-001819#8, camera-shop-0-001853#14]
  - rule: IF customer how_heavy_is_the_canon, topic sony THEN say light_2-at-sony
    support: 6
    probability: 0.2882
    alternatives: {not_really_no-at-sony: 0.1924, quite_cheap-at-sony: 0.114, no_it_is_not_quite_heavy-at-sony: 0.1095}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer come_in_red, topic sony THEN say not_really_no-at-sony
    support: 3
    probability: 0.2011
    alternatives: {no_it_is_not_available_in_red-at-sony: 0.1483, no_it_is_not_available-at-sony: 0.1041, available-at-sony: 0.1009}
    source: compiled
    evidence: [camera-shop-0-000182#16, camera-shop-0-000951#13, camera-shop-0-001245#7]
  - rule: IF customer purple_nikon, topic sony THEN say no_it_is_not_available-at-sony
    support: 8
    probability: 0.2436
    alternatives: {not_really_no-at-sony: 0.2065, available-at-sony: 0.1464, no_it_is_not_available_in_red-at-sony: 0.1378}
    source: compiled
    evidence: [camera-shop-0-000007#41, camera-shop-0-000026#13, camera-shop-0-000112#3]
  - rule: IF customer canon_have_bulb, topic sony THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 9
    probability: 0.6672
    alternatives: {not_really_no-at-sony: 0.3003}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer thank_i_ll_buy, topic sony THEN say ring_you_up_at_the_counter-at-sony
    support: 4
    probability: 0.5053
    alternatives: {excellent_choice_let_s_go-at-sony: 0.4947}
    source: compiled
    evidence: [camera-shop-0-000093#13, camera-shop-0-000107#12, camera-shop-0-000239#4]
  - rule: IF customer nikon_bulb, topic sony THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 7
    probability: 0.384
    alternatives: {not_really_no-at-sony: 0.286, one_is_full_of_preset_modes-at-sony: 0.1581, able_to_do_long_exposures_one-at-sony: 0.1545}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer one_come_in_black, topic sony THEN say available-at-sony
    support: 8
    probability: 0.3171
    alternatives: {available_fine-at-sony: 0.1431, no_it_is_not_available-at-sony: 0.1384, not_really_no-at-sony: 0.1306}
    source: compiled
    evidence: [camera-shop-0-000296#7, camera-shop-0-000581#10, camera-shop-0-000625#10]
  - rule: IF customer white_version_of_the_nikon, topic sony THEN say available_in_white-at-sony
    support: 6
    probability: 0.3635
    alternatives: {not_really_no-at-sony: 0.2358, one_2-at-sony: 0.2192}
    source: compiled
    evidence: [camera-shop-0-001901#9]
  - rule: IF customer can_it_do_bulb_exposures, topic sony THEN say not_really_no-at-sony
    support: 3
    probability: 0.3297
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.2277}
    source: compiled
    evidence: [camera-shop-0-000016#24, camera-shop-0-000359#7, camera-shop-0-000698#4]
  - rule: IF customer coolpix_come, topic sony THEN say no_it_is_not_available_in_pink-at-sony
    support: 8
    probability: 0.6724
    alternatives: {not_really_no-at-sony: 0.3276}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer can_i_get_black_2, topic sony THEN say available-at-sony
    support: 5
    probability: 0.313
    alternatives: {no_it_is_not_available-at-sony: 0.1458, available_fine-at-sony: 0.1417, not_really_no-at-sony: 0.1305}
    source: compiled
    evidence: [camera-shop-0-000251#2, camera-shop-0-001209#22, camera-shop-0-001348#25]
  - rule: IF customer canon_weigh_a_lot, topic sony THEN say no_unfortunately_this_one_is_not_quite_heavy-at-sony
    support: 6
    probability: 0.2606
    alternatives: {no_it_is_not_quite_heavy-at-sony: 0.2105, not_really_no-at-sony: 0.2032, light_2-at-sony: 0.1887}
    source: compiled
    evidence: [camera-shop-0-000789#6, camera-shop-0-000831#5, camera-shop-0-000920#9]
  - rule: IF customer say_, topic sony THEN say anything_else-at-sony
    support: 3
    probability: 0.2737
    alternatives: {sony_2-at-sony: 0.186, one_of_our_most_popular_models-at-sony: 0.1638, nikon_2-at-sony: 0.1617}
    source: compiled
    evidence: [camera-shop-0-000221#14]
  - rule: IF customer night_iso, topic sony THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 3
    probability: 0.3056
    alternatives: {not_really_no-at-sony: 0.2384, anything_else-at-sony: 0.2263, no_it_is_not_available_in_red-at-sony: 0.1025}
    source: compiled
    evidence: [camera-shop-0-000757#10]
  - rule: IF customer sony_retouch, topic sony THEN say not_really_no-at-sony
    support: 2
    probability: 0.2624
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-sony: 0.2286}
    source: compiled
    evidence: [camera-shop-0-000742#19, camera-shop-0-001195#4, camera-shop-0-001238#4]
  - rule: IF customer i_2, topic sony THEN say anything_else-at-sony
    support: 3
    probability: 0.5352
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-sony: 0.188, able_to_do_long_exposures_one-at-sony: 0.1447, what-at-sony: 0.1202}
    source: compiled
    evidence: [camera-shop-0-000232#4, camera-shop-0-000526#13, camera-shop-0-001324#21]
  - rule: IF customer one_come_in_fine, topic sony THEN say no_it_is_not_available_in_pink-at-sony
    support: 2
    probability: 0.1524
    alternatives: {not_really_no-at-sony: 0.1393, available-at-sony: 0.1289, no_it_is_not_available-at-sony: 0.123}
    source: compiled
    evidence: [camera-shop-0-000226#4]
  - rule: IF customer one_come_in_purple, topic sony THEN say not_really_no-at-sony
    support: 3
    probability: 0.2087
    alternatives: {no_it_is_not_available-at-sony: 0.1438}
    source: compiled
    evidence: [camera-shop-0-000394#11, camera-shop-0-000754#12, camera-shop-0-001102#14]
  - rule: IF customer bulb_mode_2, topic sony THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 4
    probability: 0.6536
    alternatives: {not_really_no-at-sony: 0.3069}
    source: compiled
    evidence: [camera-shop-0-001529#10]
  - rule: IF customer proper_mostly_camera, topic sony THEN say no_it_is_not_a_dslr-at-sony
    support: 3
    probability: 0.2857
    alternatives: {not_really_no-at-sony: 0.2456, no_not_a_full_frame_camera-at-sony: 0.182, no_unfortunately_this_one_is_not_2-at-sony: 0.1063}
    source: compiled
    evidence: [camera-shop-0-000021#7, camera-shop-0-000836#6, camera-shop-0-000897#13]
  - rule: IF unknown, topic sony THEN say not_really_no-at-sony
    support: 184
    probability: 0.077
    source: compiled
    evidence: [camera-shop-0-000007#5, camera-shop-0-000007#10, camera-shop-0-000011#7]
  # topic closing_3
  - rule: IF customer thank_much_or_excuse_or_help, topic closing_3 THEN say thanks_2-at-canon
    support: 41
    probability: 0.3491
    alternatives: {coming-at-canon: 0.3004, time-at-canon: 0.2342, counter-at-canon: 0.1108}
    source: compiled
    evidence: [camera-shop-0-000129#7, camera-shop-0-000227#5, camera-shop-0-000299#10]
  - rule: IF customer ll, topic closing_3 THEN say counter-at-canon
    support: 170
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000640#9, camera-shop-0-001315#12, camera-shop-0-001496#5]
  - rule: IF customer weigh_a_lot_or_expensive, topic closing_3 THEN say counter-at-canon
    support: 7
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000149#7, camera-shop-0-000653#12, camera-shop-0-001496#6]
  - rule: IF customer buy, topic closing_3 THEN say counter-at-canon
    support: 128
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000943#5, camera-shop-0-001388#16]
  - rule: IF customer no_idea_yet_or_not_sure, topic closing_3 THEN say thanks_2-at-canon
    support: 7
    probability: 0.3839
    alternatives: {coming-at-canon: 0.3303, counter-at-canon: 0.2858}
    source: compiled
    evidence: [camera-shop-0-000674#25, camera-shop-0-000735#12, camera-shop-0-000742#39]
  - rule: IF customer much, topic closing_3 THEN say thanks_2-at-canon
    support: 27
    probability: 0.5361
    alternatives: {coming-at-canon: 0.4556}
    source: compiled
    evidence: [camera-shop-0-000248#10, camera-shop-0-000415#12, camera-shop-0-001484#13]
  - rule: IF customer much_2, topic closing_3 THEN say thanks_2-at-canon
    support: 11
    probability: 0.5359
    alternatives: {coming-at-canon: 0.4557}
    source: compiled
    evidence: [camera-shop-0-000536#11, camera-shop-0-001105#34, camera-shop-0-001997#4]
  - rule: IF customer thank_3, topic closing_3 THEN say thanks_2-at-canon
    support: 20
    probability: 0.5361
    alternatives: {coming-at-canon: 0.4556}
    source: compiled
    evidence: [camera-shop-0-000119#13, camera-shop-0-000430#15, camera-shop-0-000752#5]
  - rule: IF customer come_tell, topic closing_3 THEN say thanks_2-at-canon
    support: 2
    probability: 0.5359
    alternatives: {coming-at-canon: 0.4556}
    source: compiled
    evidence: [camera-shop-0-001010#5, camera-shop-0-001507#21]
  - rule: IF customer shot_photos_canon, topic closing_3 THEN say thanks_2-at-canon
    support: 3
    probability: 0.5359
    alternatives: {coming-at-canon: 0.4557}
    source: compiled
    evidence: [camera-shop-0-000276#8]
  - rule: IF customer thank_about, topic closing_3 THEN say thanks_2-at-canon
    support: 4
    probability: 0.3801
    alternatives: {coming-at-canon: 0.3273, time-at-canon: 0.2867}
    source: compiled
    evidence: [camera-shop-0-000414#15]
  - rule: IF customer you, topic closing_3 THEN say thanks_2-at-canon
    support: 3
    probability: 0.5361
    alternatives: {coming-at-canon: 0.4556}
    source: compiled
    evidence: [camera-shop-0-000508#1, camera-shop-0-001118#8, camera-shop-0-001132#8]
  - rule: IF customer everything, topic closing_3 THEN say thanks_2-at-canon
    support: 2
    probability: 0.4203
    alternatives: {coming-at-canon: 0.3603, time-at-canon: 0.2129}
    source: compiled
    evidence: [camera-shop-0-000255#9]
  - rule: IF unknown, topic closing_3 THEN say thanks_2-at-canon
    support: 137
    probability: 0.3072
    alternatives: {coming-at-canon: 0.2653, time-at-canon: 0.2613, counter-at-canon: 0.1615}
    source: compiled
    evidence: [camera-shop-0-000024#7, camera-shop-0-000033#3, camera-shop-0-000061#6]
  # topic closing_2
  - rule: IF customer thank, topic closing_2 THEN say thanks_2-at-nikon
    support: 1126
    probability: 0.6415
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3451}
    source: compiled
    evidence: [camera-shop-0-000002#11, camera-shop-0-000003#5, camera-shop-0-000005#16]
  - rule: IF customer think_about, topic closing_2 THEN say time-at-nikon
    support: 717
    probability: 0.9979
    source: compiled
    evidence: [camera-shop-0-000005#15, camera-shop-0-000020#4, camera-shop-0-000045#20]
  - rule: IF customer thank_much_or_excuse_or_help, topic closing_2 THEN say thanks_2-at-nikon
    support: 41
    probability: 0.4014
    alternatives: {time-at-nikon: 0.246, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2164, counter-at-nikon: 0.1273}
    source: compiled
    evidence: [camera-shop-0-000003#4, camera-shop-0-000017#2, camera-shop-0-000456#10]
  - rule: IF customer ll_canon, topic closing_2 THEN say counter-at-nikon
    support: 151
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000071#8, camera-shop-0-000569#6, camera-shop-0-000929#7]
  - rule: IF customer weigh_a_lot_or_expensive, topic closing_2 THEN say counter-at-nikon
    support: 6
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000615#10, camera-shop-0-000699#5, camera-shop-0-001171#11]
  - rule: IF customer buy, topic closing_2 THEN say counter-at-nikon
    support: 132
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-001375#10, camera-shop-0-001959#8]
  - rule: IF customer no_idea_yet_or_not_sure, topic closing_2 THEN say thanks_2-at-nikon
    support: 8
    probability: 0.5768
    alternatives: {counter-at-nikon: 0.4197}
    source: compiled
    evidence: [camera-shop-0-000307#8, camera-shop-0-000678#6, camera-shop-0-000758#8]
  - rule: IF customer thank_2, topic closing_2 THEN say thanks_2-at-nikon
    support: 15
    probability: 0.6415
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3451}
    source: compiled
    evidence: [camera-shop-0-000177#22, camera-shop-0-001212#15, camera-shop-0-001331#9]
  - rule: IF customer much, topic closing_2 THEN say thanks_2-at-nikon
    support: 27
    probability: 0.6415
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3451}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000166#12, camera-shop-0-000225#21]
  - rule: IF customer want_to_buy_the_eos, topic closing_2 THEN say counter-at-nikon
    support: 13
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000724#12, camera-shop-0-000977#7, camera-shop-0-001719#10]
  - rule: IF customer shot_photos_canon, topic closing_2 THEN say thanks_2-at-nikon
    support: 3
    probability: 0.6416
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3451}
    source: compiled
    evidence: [camera-shop-0-000498#15, camera-shop-0-001719#11]
  - rule: IF customer thank_i_ll_buy, topic closing_2 THEN say counter-at-nikon
    support: 9
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-001680#11, camera-shop-0-001735#10]
  - rule: IF customer thank_which, topic closing_2 THEN say thanks_2-at-nikon
    support: 10
    probability: 0.6416
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3451}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer thank_about, topic closing_2 THEN say thanks_2-at-nikon
    support: 4
    probability: 0.4431
    alternatives: {time-at-nikon: 0.308, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.239}
    source: compiled
    evidence: [camera-shop-0-000070#8, camera-shop-0-000303#9, camera-shop-0-000513#13]
  - rule: IF customer you, topic closing_2 THEN say thanks_2-at-nikon
    support: 3
    probability: 0.6416
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3451}
    source: compiled
    evidence: [camera-shop-0-001461#7, camera-shop-0-001847#10]
  - rule: IF customer everything, topic closing_2 THEN say thanks_2-at-nikon
    support: 2
    probability: 0.495
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2666, time-at-nikon: 0.2277}
    source: compiled
    evidence: [camera-shop-0-001192#38]
  - rule: IF customer thanks, topic closing_2 THEN say thanks_2-at-nikon
    support: 3
    probability: 0.6413
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3453}
    source: compiled
    evidence: [camera-shop-0-000580#15]
  - rule: IF customer ll_think_over, topic closing_2 THEN say time-at-nikon
    support: 5
    probability: 0.998
    source: compiled
    evidence: [camera-shop-0-000028#17, camera-shop-0-000414#14, camera-shop-0-000588#13]
  - rule: IF unknown, topic closing_2 THEN say thanks_2-at-nikon
    support: 137
    probability: 0.3483
    alternatives: {time-at-nikon: 0.2714, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1879, counter-at-nikon: 0.1845}
    source: compiled
    evidence: [camera-shop-0-000007#42, camera-shop-0-000054#10, camera-shop-0-000071#9]
  # topic opening_2
  - rule: IF customer family_pictures, topic opening_2 THEN say let-at-counter
    support: 831
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000007#4, camera-shop-0-000009#5, camera-shop-0-000016#6]
  - rule: IF customer camera, topic opening_2 THEN say nikon_the_sony_and_the_canon-at-counter
    support: 472
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000025#1, camera-shop-0-000036#1, camera-shop-0-000050#5]
  - rule: IF customer thank_much_or_excuse_or_help, topic opening_2 THEN say let-at-counter
    support: 34
    probability: 0.7206
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.2794}
    source: compiled
    evidence: [camera-shop-0-000155#3, camera-shop-0-000291#1, camera-shop-0-000309#6]
  - rule: IF customer no_idea_yet_or_not_sure, topic opening_2 THEN say let-at-counter
    support: 51
    probability: 0.886
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.114}
    source: compiled
    evidence: [camera-shop-0-000067#2, camera-shop-0-000400#2, camera-shop-0-000545#2]
  - rule: IF customer subject, topic opening_2 THEN say let-at-counter
    support: 2
    probability: 0.6847
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3153}
    source: compiled
    evidence: [camera-shop-0-001645#7]
  - rule: IF unknown, topic opening_2 THEN say let-at-counter
    support: 117
    probability: 0.6771
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3229}
    source: compiled
    evidence: [camera-shop-0-000037#6, camera-shop-0-000044#1, camera-shop-0-000050#4]
actions:
  family_pictures:
    role: customer
    says: for family pictures
    size: 1468
  thank:
    role: customer
    says:
      - thank you
      - thanks bye
      - okay thanks for the information
      - thank you very much
    size: 1431
  think_about:
    role: customer
    says:
      - maybe i'll come back later
      - i'll think it over
      - i need to think about it
      - let me think about it
    size: 906
  huh_or_see:
    role: customer
    says:
      - right
      - huh
      - i see
      - okay
      - uh huh
      - okay let's see
    size: 834
  camera:
    role: customer
    says:
      - i need a new camera
      - can you show me some cameras
      - i'm looking for a camera
      - what cameras do you have
    size: 621
  good_afternoon:
    role: customer
    says:
      - hello
      - good afternoon
    size: 572
  hi:
    role: customer
    says:
      - hi there
      - excuse me
    size: 497
  thank_much_or_excuse_or_help:
    role: customer
    says:
      - excuse he
      - help
      - makes snapshots
      - dslr frame which art hi
      - the else in red
      - high there
      - thank could very much
      - thank would very much
      - its unfortunately quite
      - some osaka
    size: 482
    examples:
      - excuse
      - get help
      - snapshots
      - high
      - thank could very much so
      - thank would very retouch
      - osaka
  about:
    role: customer
    says:
      - can you tell me about the canon eos
      - can you tell me about the eos
      - what's this canon like
      - what about the eos
      - tell me about the canon eos
      - what's the canon like
      - what about the canon
      - tell me about the eos
      - tell me about the canon
      - what's the eos like
      - what's the canon eos like
      - tell me about this canon
      - what about the canon eos
    size: 391
  about_the_nikon:
    role: customer
    says:
      - can you tell me about the nikon coolpix
      - tell me about the nikon
      - tell me about this nikon
      - what about this nikon
      - what's this nikon like
      - tell me about the nikon coolpix
      - can you tell me about this nikon
      - what about the nikon
      - what about the nikon coolpix
      - what's the nikon like
      - what's the nikon coolpix like
      - what's the coolpix like
      - tell me about the coolpix
    size: 390
  point_and_shoot:
    role: customer
    says:
      - and is this easy to just point and shoot
      - is it a point and shoot
      - is it easy to just point and shoot
      - is that camera easy to just point and shoot
      - um is that one a point and shoot
      - and is this camera easy to just point and shoot
      - um is this camera a point and shoot
      - and is this one easy to just point and shoot
      - is that camera a point and shoot
    size: 354
    examples:
      - and is it easy to just point and shoot
      - is that one a point and shoot
      - is this one easy to just point and shoot
      - um is that camera a point and shoot
  about_the_sony:
    role: customer
    says:
      - can you tell me about the sony
      - tell me about the alpha
      - what's the sony like
      - what about the alpha
      - what's the sony alpha like
      - what about the sony alpha
      - tell me about the sony
      - what about the sony
      - what about this sony
      - what's the alpha like
      - tell me about this sony
      - tell me about the sony alpha
    size: 347
  how_autofocus:
    role: customer
    says:
      - how good is the autofocus on this one
      - how many autofocus points does this have
      - um how many autofocus points does it have
      - how good is the autofocus on that one
      - how good is the autofocus on that camera
      - how good is the autofocus on it
      - how many autofocus points does that one have
      - how many autofocus points does that camera have
      - um how many autofocus points does this camera have
      - um how many autofocus points does this one have
    size: 328
    examples:
      - and how good is the autofocus on this one
      - how good is the autofocus on that cameras
      - and how good is the autofocus on it
      - um how many autofocus points does that camera have
      - how many autofocus points does this one have
  hi_2:
    role: customer
    says: hi
    size: 322
  control_manually:
    role: customer
    says:
      - can i control everything manually on this one
      - does this have full manual control
      - um does this one have full manual control
      - and can i control everything manually on it
      - um does it have full manual control
      - um does that one have full manual control
      - does this camera have full manual control
      - and can i control everything manually on that camera
      - does that camera have full manual control
    size: 286
    examples:
      - can i control everything manually on it
      - can i control everything manually on that camera
      - does that cameras have full manual control
  iso:
    role: customer
    says:
      - how is the iso on this camera
      - how is the iso on that one
      - and does that one have high iso
      - and is thing one pricey
      - how is the iso on that camera
      - how is the iso on it
      - does this camera have high iso
      - does this one have high iso
      - um how is the iso on this one
    size: 245
    examples:
      - does that one have high iso
      - is thing one pricey
      - um how is the iso on that camera
      - um how is the iso on it
      - and does this camera have high iso
      - this one have high iso
  artistic_modes:
    role: customer
    says:
      - does this have artistic modes
      - are there art filters on it
      - are there art filters on this
      - does that one have artistic modes
      - are there art filters on that one
      - does it have artistic modes
      - um does this camera have artistic modes
    size: 229
    examples:
      - and are there art filters on it
      - does it have artistic mode
      - um does this cameras have artistic modes
  ll:
    role: customer
    says:
      - i'll take the coolpix
      - i want to buy the nikon coolpix
      - i'll take the nikon coolpix
      - okay i think i'll buy this nikon
      - okay i think i'll buy the nikon coolpix
      - i want to buy the coolpix
      - okay i think i'll buy the coolpix
      - i want to buy this nikon
      - i'll take this nikon
    size: 221
  cheap:
    role: customer
    says:
      - um is it cheap
      - and how much is this
      - how much is this
      - is this one cheap
      - how much is that camera
      - um is that camera cheap
      - how much is that one
      - is that one cheap
      - is this cheap
    size: 217
    examples:
      - um is this one cheap
      - and how much is that camera
      - um is this cheap
  purple:
    role: customer
    says:
      - can i get this in purple
      - um does it come in purple
      - um does this come in purple
      - can i get it in purple
      - um does this in purple
      - does that camera come in purple
    size: 209
    examples:
      - and can i get this in purple
      - does it come in purple
      - does this come in purple
      - and can i get it in purple
      - um does it come purple
  ll_canon:
    role: customer
    says:
      - i'll take the canon
      - okay i think i'll buy the eos
      - i want to buy the canon eos
      - okay i think i'll buy the canon eos
      - i'll take this canon
      - okay i think i'll buy this canon
      - i want to buy this canon
      - i'll take the eos
    size: 205
  weigh_a_lot_or_expensive:
    role: customer
    says:
      - is this expensive
      - is this pricey
      - and does this weigh a lot
      - does at games come white
      - um is it expensive
      - and does that one weigh a lot
      - are um there at filters on this one
    size: 203
    examples:
      - does this weigh a lot
      - is it expensive
      - does that one weigh a lot
      - are there at filters on this camera
  preset_modes:
    role: customer
    says:
      - are there scene modes on this
      - um does this have preset modes
      - um does that camera have preset modes
    size: 201
  look:
    role: customer
    says:
      - i'm just browsing
      - i'm just having a look around
      - just looking thanks
    size: 199
  modes:
    role: customer
    says:
      - um does it have preset modes
      - and are there scene modes on that camera
      - and are there scene modes on it
      - um does this camera have preset modes
      - are there scene modes on that one
      - and are there scene modes on this one
      - um does that one have preset modes
    size: 188
  buy:
    role: customer
    says:
      - i want to buy the sony
      - i'll take the sony alpha
      - okay i think i'll buy the sony alpha
      - okay i think i'll buy the alpha
      - i want to buy the alpha
      - i'll take this sony
      - i'll take the alpha
      - i want to buy this sony
      - okay i think i'll buy this sony
    size: 177
  no_idea_yet_or_not_sure:
    role: customer
    says:
      - no idea yet
      - not sure really
      - hmm hard to say
    size: 171
  come_in_silver:
    role: customer
    says:
      - is there a silver one
      - does this come in silver
      - um does that one come in silver
      - um does that camera come in silver
    size: 165
    examples:
      - does that one come in silver
      - does that camera come in silver
  can_this_do_beauty_retouching:
    role: customer
    says:
      - does this have retouch effects
      - can this do beauty retouching
      - can this one do beauty retouching
    size: 163
    examples:
      - and can this do beauty retouching
  retouch_effects:
    role: customer
    says:
      - does this camera have retouch effects
      - does that camera have retouch effects
      - can that one do beauty retouching
      - and can that camera do beauty retouching
      - and can it do beauty retouching
      - um does this one have retouch effects
      - does it have retouch effects
      - and can this camera do beauty retouching
      - um does that one have retouch effects
    size: 156
    examples:
      - um does that camera have retouch effects
      - um does it have retouch effects
      - does that one have retouch effects
  red:
    role: customer
    says:
      - um does this come in red
      - and can i get that one in red
      - does that one come in red
      - um does this camera come in red
      - can i get this camera in red
      - does this one come in red
      - and can i get this one in red
      - and can i get it in red
    size: 154
    examples:
      - does this come in red
      - can i get that one in red
      - does this camera come in red
      - can i get this cameras in red
      - um does this one come in red
      - can i get this one in red
      - can i get it in red
  camera_or_one:
    role: customer
    says:
      - is this one heavy
      - does that one have bulb mode
      - is this camera a dslr
      - does that camera weigh a lot
      - um is the nikon heavy
      - and does this one weigh a lot
      - does it weigh a lot
      - um does it come in silver
      - and does the nikon have a full frame sensor
      - is the nikon coolpix a proper dslr camera
      - is the nikon a proper dslr camera
      - is that one a proper dslr camera
      - is the nikon full frame
    size: 152
    examples:
      - um does that one have bulb mode
      - is this cameras a dslr
      - that camera weigh a lot
      - is the nikon heavy
      - does this one weigh a lot
      - and does it weigh a lot
      - does it come in silver
      - does the nikon have a full frame sensor
  come_in_white:
    role: customer
    says:
      - is there a white version of this one
      - um does this come in white
      - is there a white version of that camera
      - does it come in white
      - does that camera come in white
      - does this camera come in white
      - does this one come in white
      - does that one come in white
    size: 149
    examples:
      - does this come in white
      - and is there a white version of that camera
      - um does it come in white
      - um does that camera come in white
      - um does this camera come in white
      - um does this one come in white
      - um does that one come in white
      - um does this come in white oh
  camera_in_black:
    role: customer
    says:
      - and can i get this camera in black
      - does this come in black
      - and can i get it in black
      - um does that camera in black
      - does this camera come in black
      - can i get that camera in black
      - does that one come in black
      - um does that camera come in black
    size: 143
    examples:
      - can i get this camera in black
      - um does this come in black
      - can i get it in black
      - do that camera in black
      - um does this camera come in black
      - and can i get that camera in black
      - um does that one come in black
      - does that camera come in black
  full_frame:
    role: customer
    says:
      - um is that camera full frame
      - um is this one full frame
      - um is it full frame
      - is this camera full frame
      - is that one full frame
      - does that camera have a full frame sensor
      - and does it have a full frame sensor
      - does this camera have a full frame sensor
    size: 125
    examples:
      - is this one full frame
      - um is this camera full frame
      - does it have a full frame sensor
      - and does this camera have a full frame sensor
  can_long_exposure:
    role: customer
    says:
      - and can i take long exposure shots with this one
      - can this camera do long exposure
      - and can i take long exposure shots with that camera
      - can this one do long exposure
    size: 123
    examples:
      - can i take long exposure shots with this one
      - can this cameras do long exposure
      - um can this one do long exposure
  full_frame_sensor:
    role: customer
    says:
      - um is this full frame
      - does this have a full frame sensor
      - and does this one have a full frame sensor
      - and does that one have a full frame sensor
    size: 123
    examples:
      - is this full frame
      - and does this have a full frame sensor
      - does this one have a full frame sensor
      - does that one have a full frame sensor
  come_in_pink:
    role: customer
    says:
      - is there a pink one
      - does that one come in pink
      - um does this camera come in pink
    size: 118
    examples:
      - um does that one come in pink
      - um does this cameras come in pink
  how_heavy:
    role: customer
    says:
      - and how heavy is this
      - um is that camera light
      - is it light
      - how heavy is this camera
      - and how heavy is that camera
      - and how heavy is it
      - um is that one light
      - um is this one light
    size: 115
    examples:
      - and how heavy is this camera
      - um is that cameras light
      - how heavy is this
      - how heavy is it
      - is that one light
      - is this one light
  one_that_is_more_available:
    role: customer
    says:
      - is there something dslr instead of this
      - is there something mirrorless camera instead of this one
      - do you have one that is more available in black
      - do you have one that is more available in purple
      - do you have one that is more available in red
      - do you have one that is more available in pink
      - do you have one that is more available in lots of colors
      - is there something available in purple instead of that camera
      - do you have one that is more available in silver
    size: 114
    examples:
      - is there something dslr instead of this one
      - is there something mirrorless camera instead of
      - do you have one that is more available in
      - do you have it one that is more available in purple
      - you have one that is more available in red
      - that is more available in pink
      - do your had one that is more available in lots of colors
      - is there something available in purple instead of that one
  can_this_do_long_exposure:
    role: customer
    says:
      - um can this do long exposure
      - can i take long exposure shots with it
      - can the coolpix do long exposure
    size: 112
    examples:
      - and can i take long exposure shots with it
      - um can the coolpix do long exposure
  mirrorless_cameras:
    role: customer
    says:
      - is this mirrorless
      - is this one of those mirrorless cameras
      - and is that camera one of those mirrorless cameras
      - is this camera mirrorless
      - is it mirrorless
    size: 98
    examples:
      - um is this mirrorless
      - and is this one of those mirrorless cameras
      - is that camera one of those mirrorless cameras
      - um is this camera mirrorless
      - um is it mirrorless
  high_iso:
    role: customer
    says:
      - does this have high iso
      - does it have high iso
      - how is the iso on this sony
    size: 88
    examples:
      - this have high iso
      - um how is the iso on this sony
  control_manually_on_the_canon:
    role: customer
    says:
      - and can i control everything manually on the canon
      - um does the eos have full manual control
      - can i control everything manually on the eos
      - does this canon have full manual control
      - um does this camera have
      - um does the canon have full manual control
    size: 86
    examples:
      - can i control everything manually on the canon
      - um does the canon eos have full manual control
      - and can i control everything manually on the eos
      - um does this canon have full manual control
      - does this camera have
      - does the canon have full manual control
  dslr_camera:
    role: customer
    says:
      - and is this a proper dslr camera
      - is this a dslr
      - is that camera a dslr
      - is this camera a proper dslr camera
    size: 86
    examples:
      - um is this a dslr
      - um is that camera a dslr
      - this camera a proper dslr camera
  art_filters:
    role: customer
    says:
      - and are there art filters on that camera
      - um does this one have artistic modes
      - are there art filters on this one
      - um does that camera have artistic modes
    size: 84
    examples:
      - and are there art filters on this one
  one:
    role: customer
    says:
      - is that camera pricey
      - is that one expensive
      - is this one pricey
      - is this one expensive
      - and is it pricey
      - is that camera expensive
    size: 77
    examples:
      - um is that one expensive
      - and is this one pricey
      - um is this one expensive
      - is it pricey
      - um is that camera expensive
  modes_on_the_nikon:
    role: customer
    says:
      - are there scene modes on the nikon
      - does the coolpix have preset modes
      - does the nikon coolpix have preset modes
      - and are there scene modes on the coolpix
      - are there scene modes on this nikon
      - um does this nikon have preset modes
      - does the nikon have preset modes
    size: 72
    examples:
      - and are there scene modes on the nikon
      - um does the coolpix have preset modes
      - are there scene modes on the coolpix
      - and are there scene modes on this nikon
      - does this nikon have preset modes
      - um does the nikon have preset modes
  come_in_different_colors:
    role: customer
    says:
      - um does that camera come in different colors
      - does it come in different colors
      - what colors does that camera come in
      - what colors does this one come in
      - um does that one come in different colors
      - um does this one come in different colors
    size: 69
    examples:
      - does that camera come in different colors
      - um does it come in different colors
      - and what colors does that camera come in
      - what colors does this one come
      - does that one come in different colors
      - does this one come in different colors
      - um does this camera come in different colors
  nikon_a_point_and_shoot:
    role: customer
    says:
      - is the nikon a point and shoot
      - and is the coolpix easy to just point and shoot
      - is the nikon easy to just point and shoot
      - um is the nikon coolpix a point and shoot
      - is this nikon easy to just point and shoot
      - is the nikon coolpix easy to just point and shoot
      - is this nikon a point and shoot
    size: 69
    examples:
      - um is the nikon a point and shoot
      - is the coolpix easy to just point and shoot
      - is the nikon coolpix a point and shoot
      - and is this nikon easy to just point and shoot
      - and is the nikon coolpix easy to just points and shoot
      - um is this nikon a point and shoot
  modes_on_the_sony:
    role: customer
    says:
      - and are there scene modes on the sony alpha
      - um does the sony alpha have preset modes
      - are there scene modes on this sony
      - um does this sony have preset modes
      - um does the sony have preset modes
      - and are there scene modes on the alpha
      - um does this have pricey modes
    size: 65
    examples:
      - are there scene modes on the sony alpha
      - um does the alpha have preset modes
      - and are there scene modes on this sony
      - does this sony have preset modes
      - does the sony have preset modes
      - are there scene modes on the alpha
      - does it have pricey modes
  iso_on_this_canon:
    role: customer
    says:
      - um how is the iso on this canon
      - um how is the iso on the canon
      - does the canon have high iso
      - and does the canon eos have high iso
      - does the eos have high iso
      - and does this canon have high iso
    size: 64
    examples:
      - how is the iso on this canon
      - how is the iso on the canon
      - and does the canon have high iso
      - does the canon eos have high iso
      - and does the eos have high iso
      - does this canon have high iso
      - um how is the iso on the canon eos
  light:
    role: customer
    says:
      - is this light
      - is this camera light
      - how heavy is this one
      - and how heavy is that one
    size: 64
    examples:
      - um is this light
      - um is this camera light
      - how heavy is that one
  can_long_exposure_canon:
    role: customer
    says:
      - and can i take long exposure shots with the canon
      - can the eos do long exposure
      - can that camera do long exposure
      - can the canon do long exposure
      - um can this canon do long exposure
    size: 61
    examples:
      - can i take long exposure shots with the canon
      - um can the eos do long exposure
      - um can that camera do long exposure
      - um can the canon do long exposure
      - can this canon do long exposure
      - and can i take long exposure shots with the canon eos
      - can the canon eos do long exposure
  camera_do_bulb:
    role: customer
    says:
      - can this do bulb exposures
      - and can this camera do bulb exposures
      - um does this camera have bulb mode
      - can that one do bulb exposures
      - does that camera have bulb mode
    size: 60
    examples:
      - and can this do bulb exposures
      - can this camera do bulb exposures
      - does this camera have bulb mode
      - and can that one do bulb exposures
      - um does that camera have bulb mode
      - camera have bulb mode
  iso_on_the_nikon:
    role: customer
    says:
      - um how is the iso on the nikon
      - how is the iso on this nikon
      - how is the iso on the coolpix
      - does the coolpix have high iso
      - does this nikon have high iso
      - does the nikon coolpix have high iso
    size: 59
    examples:
      - how is the iso on the nikon
      - um how is the iso on this nikon
      - um how is the iso on the coolpix
      - and does the coolpix have high iso
      - and does this nikon have high iso
      - and does the nikon coolpix have high iso
  tell_me_about:
    role: customer
    says:
      - tell around this nikon
      - what about then sony
      - can could tell me about the coolpix
      - tell about this nikon
      - can you tell be about the nikon
    size: 58
    examples:
      - at around this nikon
      - what about then coolpix
      - can could tell me about the sony
      - tell about this sony
      - can you tell be about the sony
      - what around this nikon
  can_it_do_long_exposure:
    role: customer
    says:
      - can it do long exposure
      - can this sony do long exposure
      - um can the sony alpha do long exposure
      - can i take long exposure shots with the sony alpha
      - can i take long exposure shots with the alpha
    size: 55
    examples:
      - um can this sony do long exposure
      - can the sony alpha do long exposure
      - and can i take long exposure shots with the sony alpha
      - and can i take long exposure shots with the alpha
      - this sony do long exposure
      - the sony alpha do long exposure
  what_colors_come:
    role: customer
    says:
      - does this come in different colors
      - what colors does this canon come in
      - and what colors does the eos come in
      - and how much is this canon
    size: 54
    examples:
      - um does this come in different colors
      - and what colors does this canon come in
      - what colors does the eos come in
      - how much is this canon
  what_colors_does_this_come:
    role: customer
    says:
      - and what colors does this come in
      - what colors does it come in
      - and what colors does that one come in
    size: 54
    examples:
      - what colors does this come in
      - and what colors does it come in
      - what colors does that one come in
      - what colors does this come
      - and what colors does this camera come in
  come_in_pink_2:
    role: customer
    says:
      - um does this come in pink
      - does this sony some in pink
      - is here a silver come
    size: 54
    examples:
      - does this come in pink
      - us does this sony some in red
      - is here a silver on
      - does come in pink
      - um does come in pink
  weigh_a_lot:
    role: customer
    says:
      - um is this heavy
      - um is this camera heavy
      - does this camera weigh a lot
      - does the alpha weigh a lot
    size: 54
    examples:
      - is this heavy
      - is this camera heavy
      - and does this camera weigh a lot
      - and does the alpha weigh a lot
  one_of_those_mirrorless_cameras:
    role: customer
    says:
      - is it one of those mirrorless cameras
      - um is this one mirrorless
      - um is that one heavy
      - is this camera one of those mirrorless cameras
      - and is that one one of those mirrorless cameras
      - is this one one of those mirrorless cameras
    size: 54
    examples:
      - and is it one of those mirrorless cameras
      - is this one mirrorless
      - is that one heavy
      - this camera one of those mirrorless cameras
      - is that one one of those mirrorless cameras
      - and is this one one of those mirrorless cameras
      - his it one of those mirrorless cameras
  nikon_retouching:
    role: customer
    says:
      - can the nikon coolpix do beauty retouching
      - and can the nikon do beauty retouching
      - um does the nikon have retouch effects
      - can the coolpix do beauty retouching
      - does the coolpix have retouch effects
      - um does the nikon coolpix have retouch effects
      - um does this nikon have retouch effects
    size: 52
    examples:
      - and can the nikon coolpix do beauty retouching
      - can the nikon do beauty retouching
      - does the nikon have retouch effects
      - and can the coolpix do beauty retouching
      - um does the coolpix have retouch effects
      - does the nikon coolpix have retouch effects
      - does this nikon have retouch effects
      - and can the nikon coolpix do beauty
  how_autofocus_on_the_nikon:
    role: customer
    says:
      - how good is the autofocus on the nikon coolpix
      - how good is the autofocus on this nikon
      - um how many autofocus points does the nikon coolpix have
      - um how many autofocus points does this nikon have
      - how many autofocus points does the nikon have
    size: 51
    examples:
      - and how good is the autofocus on the nikon coolpix
      - and how good is the autofocus on this nikon
      - how many autofocus points does the nikon coolpix have
      - how many autofocus points does this nikon have
      - um how many autofocus points does the nikon have
      - how good is the autofocus on the nikon
      - um how many autofocus points does the coolpix have
  tell_me_about_2:
    role: customer
    says:
      - tell me about the
      - what this many
    size: 44
    examples:
      - tell me about
      - what about this many
  art_filters_on_the_canon:
    role: customer
    says:
      - are there art filters on the canon
      - does this canon have artistic modes
      - are there art filters on this canon
      - does the canon eos have artistic modes
    size: 44
    examples:
      - and are there art filters on the canon
      - um does this canon have artistic modes
      - and are there art filters on this canon
      - are there art filters on the canon eos
      - and are there art filters on the canon eos
  come:
    role: customer
    says:
      - does mode one fine
      - eh come available tokyo
      - does the nikon come in red
      - us is the coolpix cheap
    size: 42
    examples:
      - um does the nikon come in red
      - is the coolpix cheap
  nikon:
    role: customer
    says:
      - how much is the nikon
      - and how much is this nikon
      - is the nikon cheap
      - um is this nikon cheap
      - um is the nikon coolpix cheap
      - and is this long one of pictures cameras
    size: 42
    examples:
      - how much is the nikon coolpix
      - how much is this nikon
      - um is the nikon cheap
      - is this nikon cheap
      - is the nikon coolpix cheap
      - is this long one of these mirrorless cameras
      - and how much is the nikon coolpix
      - much is this nikon
  version_or_shoot_afternoon:
    role: customer
    says:
      - shoot afternoon
      - version
      - the then
      - she
    size: 41
    examples:
      - version cameras
      - then
      - is she
      - good version
      - version maybe
  full_frame_canon:
    role: customer
    says:
      - is this canon full frame
      - and does the eos have a full frame sensor
      - and does the canon have a full frame sensor
      - um is the eos full frame
      - is the canon eos full frame
    size: 41
    examples:
      - um is this canon full frame
      - does the eos have a full frame sensor
      - does the canon have a full frame sensor
      - is the eos full frame
      - um is the canon eos full frame
      - is this canon full
      - the eos have a full frame sensor
      - and does this canon have a full frame sensor
  sony:
    role: customer
    says:
      - how much is the sony
      - is the alpha cheap
      - um is the sony cheap
      - how much is the alpha
      - um is this sony cheap
    size: 39
    examples:
      - and how much is the sony
      - um is the alpha cheap
      - is the sony cheap
      - and how much is the alpha
      - is this sony cheap
      - is the sony alpha cheap
  canon_point_and_shoot:
    role: customer
    says:
      - is this canon easy to just point and shoot
      - and is the canon easy to just point and shoot
      - um is this canon a point and shoot
    size: 38
    examples:
      - is the canon easy to just point and shoot
      - is this canon a point and shoot
      - is this canon a point and
  white_version:
    role: customer
    says:
      - is there a white version of it
      - is there a white version of the eos
      - does thing have art modes
    size: 38
    examples:
      - and is there a white version of it
      - and is there a white version of the eos
      - does this canon have art modes
      - is there a white version of
      - is there a white version of the alpha
  bulb_mode:
    role: customer
    says:
      - um does this have bulb mode
      - um does this one have bulb mode
    size: 37
    examples:
      - does this have bulb mode
      - does this one have bulb mode
  heavy_is_the_nikon:
    role: customer
    says:
      - and how heavy is the nikon coolpix
      - um is this nikon light
      - how heavy is this nikon
      - um is the nikon coolpix light
    size: 36
    examples:
      - how heavy is the nikon coolpix
      - is this nikon light
      - and how heavy is this nikon
      - um it is the nikon coolpix light
      - and how heavy is the nikon
      - heavy is this nikon
      - how heavy is the nikon
  how_autofocus_sony:
    role: customer
    says:
      - how many autofocus points does the sony alpha have
      - how good is the autofocus on the alpha
      - and how good is the autofocus on the sony alpha
      - how many autofocus points does the sony have
    size: 36
    examples:
      - um how many autofocus points does the sony alpha have
      - and how good is the autofocus on the alpha
      - how good is the autofocus on the sony alpha
      - um how many autofocus points does the sony have
      - um how many autofocus points does the sony alpha have it
      - and how good is the autofocus on the sony
      - how many autofocus points does the alpha have
  alpha:
    role: customer
    says:
      - are there art filters on the sony alpha
      - does the alpha have artistic modes
    size: 35
    examples:
      - and are there art filters on the sony alpha
      - um does the alpha have artistic modes
      - are there art filters on the sony
  glamour:
    role: customer
    says:
      - does have mode
      - is there something equipped with glamour retouch effects instead of that camera
      - is the alpha
      - can you tell me glamour this sony
    size: 34
    examples:
      - is there something equipped with glamour retouch effects instead of that one
      - um is the alpha
      - can you tell me glamour the coolpix
      - is there something equipped with glamour retouch effects instead of this camera
  thank_2:
    role: customer
    says: thank
    size: 33
    examples:
      - thanks
  camera_mirrorless:
    role: customer
    says:
      - his
      - is that camera mirrorless
    size: 33
    examples:
      - his there
      - is that cameras mirrorless
      - um is that camera mirrorless
  sony_light:
    role: customer
    says:
      - how heavy is the sony alpha
      - um is this sony light
      - is the alpha light
    size: 33
    examples:
      - and how heavy is the sony alpha
      - is this sony light
      - is the sony alpha light
      - and how heavy is the sony
      - um is the sony light
      - the sony alpha light
  bulb:
    role: customer
    says:
      - can this one do bulb exposures
      - um does the sony alpha have bulb mode
    size: 32
    examples:
      - and can this one do bulb exposures
      - does the sony alpha have bulb mode
      - and one do bulb exposures
      - um does the alpha have bulb mode
      - and can this one do bulb i exposures um
  can_i_get:
    role: customer
    says: can i get this in red
    size: 32
    examples:
      - and can i get this in red
      - can i get this in black
      - and can i get this in black
      - can i get this in friends
  much:
    role: customer
    says:
      - you very much
      - okay for the information
    size: 31
  modes_canon:
    role: customer
    says:
      - um does this one have preset modes
      - and are other see modes on this canon
    size: 30
  can_that_one_do_long_exposure:
    role: customer
    says:
      - um can that one do long exposure
      - and can i take long exposure shots with that one
    size: 30
    examples:
      - um can that one do long
      - can i take long exposure shots with that one
  dslr:
    role: customer
    says:
      - and is it a proper dslr camera
      - is this one a dslr
      - is it a dslr
    size: 30
    examples:
      - is it a proper dslr camera
      - um is this one a dslr
      - um is it a dslr
      - one a dslr
      - um is it a
  come_in_pink_3:
    role: customer
    says:
      - um does it come in pink
      - um does that camera come in pink
      - does this one come in pink
    size: 30
    examples:
      - does it come in pink
      - does that camera come in pink
      - um does this one come in pink
      - um does one come in pink
  canon:
    role: customer
    says:
      - and is the canon eos pricey
      - is the canon eos expensive
      - um is this canon expensive
      - and is the eos pricey
      - um is the canon heavy
    size: 30
    examples:
      - is the canon eos pricey
      - um is the canon eos expensive
      - is this canon expensive
      - is the eos pricey
      - is the canon heavy you
      - and is the canon pricey
      - um is the canon you eos expensive
      - is the canon expensive
  canon_modes:
    role: customer
    says:
      - are there scene modes on the eos
      - um does the canon eos have preset modes
      - are there scene modes on the canon
      - does the canon have preset modes
    size: 29
    examples:
      - and are there scene modes on the eos
      - does the canon eos have preset modes
      - um does the canon have preset modes
      - are there scene modes on the
  can_the_canon_eos_do_beauty_retouching:
    role: customer
    says:
      - can the canon eos do beauty retouching
      - um does the eos have retouch effects
    size: 29
    examples:
      - and can the canon eos do beauty retouching
  black:
    role: customer
    says:
      - can i get that one in black
      - can i get this one in black
      - um does it come in black
    size: 28
    examples:
      - and can i get that one in black
      - and can i get this one in black
      - does it come in black
      - um dog it come in black
  canon_a_dslr:
    role: customer
    says:
      - is the canon a dslr
      - is this canon a proper dslr camera
      - and is the canon eos a proper dslr camera
    size: 28
    examples:
      - um is the canon a dslr
      - and is this canon a proper dslr camera
      - is the canon eos a proper dslr camera
      - is this canon a dslr
      - its this canon a proper dslr camera
      - and is the eos a proper dslr camera
      - is the canon eos a dslr
      - is the canon a proper dslr camera
  sony_full_manual_control:
    role: customer
    says:
      - um does the sony alpha have full manual control
      - um does this sony have full manual control
      - does the sony have full manual control
    size: 26
    examples:
      - does the sony alpha have full manual control
      - does this sony have full manual control
      - um does the sony have full manual control
      - um does the alpha have full manual control
      - um this sony have full manually control
      - does sony have full manual control
  much_2:
    role: customer
    says:
      - uh much
      - take bye
    size: 25
    examples:
      - much
      - would very uh much
  thank_3:
    role: customer
    says:
      - thank you very
      - bye
    size: 25
    examples:
      - thank you very uh
      - than bye
  subject:
    role: customer
    says:
      - about subject
      - i'm coming before a camera
    size: 25
    examples:
      - subject
  what_but_nikon:
    role: customer
    says:
      - good
      - what but nikon
    size: 24
    examples:
      - what but the nikon
  sony_mirrorless:
    role: customer
    says:
      - um is the sony alpha mirrorless
      - um is that one mirrorless
      - um is the sony mirrorless
      - is the alpha mirrorless
    size: 24
    examples:
      - is the sony alpha mirrorless
      - is that one mirrorless
      - the sony mirrorless
      - um is the alpha mirrorless
      - um oh is the sony alpha mirrorless
      - is uh the sony mirrorless
  nikon_come_colors:
    role: customer
    says:
      - um does the nikon come in different colors
      - and what colors does the coolpix come in
    size: 23
    examples:
      - does the nikon come in different colors
      - what colors does the coolpix come in
      - um does the nikon come in different colors a
      - and what colors does the nikon coolpix come in
      - um does this nikon come in different colors
      - and what colors does the nikon come in
  how_easy:
    role: customer
    says:
      - um is this
      - how easy is the sony
    size: 22
    examples:
      - um is
      - and how easy is the canon eos
      - is this
      - and how easy is this
  want_to_buy_the_eos:
    role: customer
    says: i want to buy the eos
    size: 21
  one_dslr:
    role: customer
    says:
      - is this one a proper dslr camera
      - um is that one a dslr
    size: 20
    examples:
      - and is this one a proper dslr camera
      - is that one a dslr
      - up is that one a dslr
  coolpix_a_dslr:
    role: customer
    says:
      - is the nikon coolpix a dslr
      - is that camera a proper dslr camera
    size: 19
    examples:
      - um is the nikon coolpix a dslr
      - and is that camera a proper dslr camera
      - is the coolpix a dslr
  one_that_is_more:
    role: customer
    says: do you have one that is more very light
    size: 18
    examples:
      - do you have one that is more
      - do you have one that is more dslr
  one_that_is_more_fully_manual_if_you_want:
    role: customer
    says: do you have one that is more fully manual if you want
    size: 18
  able_to_do_long_exposures:
    role: customer
    says:
      - is there something able to do long exposures instead of this one
      - do you have one that is more able to do long exposures
    size: 18
    examples:
      - is there something able to do long exposures instead of this
      - have one that is more able to do long exposures
      - is there something able to do long exposures instead of
      - do you have one that is able to do look exposures
      - is there something able to do long exposures instead of this camera
      - do about have one that is able to do long excuse
      - is there something able to do long exposures instead of that one
  come_in_silver_camera:
    role: customer
    says:
      - does this camera come in silver
      - um does this one come in silver
    size: 18
    examples:
      - um does this camera come in silver
      - does this one come in silver
  art_filters_on_the_nikon:
    role: customer
    says:
      - does this nikon have artistic modes
      - are there art filters on the nikon
    size: 17
    examples:
      - um does this nikon have artistic modes
      - and are there art filters on the nikon
      - are there art filters on the nikon coolpix
  control_manually_coolpix:
    role: customer
    says:
      - can i control everything manually on the nikon coolpix
      - does the coolpix have full manual control
    size: 17
    examples:
      - and can i control everything manually on the nikon coolpix
      - um does the coolpix have full manual control
      - can i control everything manually on the nikon
  can_i_get_black:
    role: customer
    says:
      - can i get this nikon in black
      - does the nikon come in black
      - can i get the coolpix in black
    size: 17
    examples:
      - and can i get this nikon in black
      - um does the nikon come in black
      - and can i get the coolpix in black
  something_available_in_black_instead:
    role: customer
    says:
      - do you have one that is more available in white
      - is there something available in black instead of this
    size: 15
    examples:
      - is there something available in black instead of this camera
      - is there something available in black instead of this one
  come_tell:
    role: customer
    says: tell come the
    size: 15
    examples:
      - come the
  something_equipped_with_many_autofocus_points:
    role: customer
    says: is there something equipped with many autofocus points instead of this one
    size: 14
    examples:
      - is there something equipped with many autofocus points instead of this
      - there something equipped with many autofocus points instead of this
      - is there something equipped with many autofocus points instead of that
      - is other something equipped with many autofocus oh points instead of that camera
      - is there something equipped with bulb mode instead of this
  something_fully_manual_if_you_want_instead:
    role: customer
    says: is there something fully manual if you want instead of this one
    size: 14
    examples:
      - is there something fully manual if you want instead of this
      - is there something fully manual if you want instead of this camera
      - is there something fully manual if you want instead of it
      - is there something fully manual if you want instead of that one
      - is there something fully manual if you want instead of that come
      - is there something fully manual if you want instead on it
      - is there something fully manual if your want instead of this
  most_thank_exposure:
    role: customer
    says: most thank exposure exposure
    size: 14
  canon_one_of_those_mirrorless_cameras:
    role: customer
    says:
      - is the canon one of those mirrorless cameras
      - is the eos mirrorless
    size: 14
    examples:
      - and is the canon one of those mirrorless cameras
      - um is the canon eos mirrorless
      - is this canon one of those mirrorless cameras
  point_and_shoot_sony:
    role: customer
    says:
      - is this sony a point and shoot
      - is the alpha a point and shoot
    size: 14
    examples:
      - um is this sony a point and shoot
      - um is the alpha a point and shoot
      - this sony a point and shoot
      - um its the alpha a point and shoot
      - its this sony a point and shoot
  nikon_mirrorless:
    role: customer
    says:
      - is this nikon mirrorless
      - and is the nikon one of those mirrorless cameras
      - is the nikon coolpix mirrorless
    size: 14
    examples:
      - um is this nikon mirrorless
      - is the nikon one of those mirrorless cameras
      - um is the nikon coolpix mirrorless
      - is this nikon mirrorless oh
      - is this nikon one of those mirrorless cameras
      - is the nikon mirrorless
      - um is the nikon mirrorless
  one_that_is_more_equipped:
    role: customer
    says: do you have one that is more equipped with bulb mode
    size: 13
    examples:
      - do you have one that is more equipped cameras
      - do you have one that is more equipped with glamour retouch effects
  one_that_is_more_quite:
    role: customer
    says: do you have one that is more quite cheap
    size: 13
    examples:
      - do you have one that is more quite heavy
  something_full_of_preset_modes_instead:
    role: customer
    says: is there something full of preset modes instead of this camera
    size: 13
    examples:
      - is there something full of preset modes instead of this
      - is there something full of preset modes instead of this one
      - is there something full of preset modes instead of that camera
      - there something full of preset modes instead of that camera
  something_great_at_high_iso_instead:
    role: customer
    says: is there something great at high iso instead of this one
    size: 13
    examples:
      - is there something great at high iso instead of this
      - is there something great at high iso instead of it
      - is there something great at high iso instead of that one
      - is other something great at high iso instead of this camera
      - is there something great at high is instead of this one
      - is there something great you at high iso and instead of that one
  shot_photos_canon:
    role: customer
    says: shot photos canon
    size: 13
  tell_he_about:
    role: customer
    says:
      - can you tell he about the sony
      - tell me about his sony
    size: 13
    examples:
      - can you tell he about the sorry alpha
      - can you tell me about his sony
      - tell he about the canon
      - all me about his sony
      - can tell he about the coolpix
      - tell me about his canon
  one_expensive_side:
    role: customer
    says:
      - do you have one that is more on the expensive side
      - is there something on the expensive side instead of this one
    size: 13
    examples:
      - do uh you have one that is more on the expensive side
      - is there something on the expensive side instead of it
      - is there something on the expensive side instead of that one
      - his her something on them expensive side instead of that one
  can_i_control_nothing_manually:
    role: customer
    says:
      - can i control nothing manually on this one
      - is the can a
    size: 13
    examples:
      - can i control nothing manually on that one
      - an i control nothing manually on it
      - and can i control nothing manually in this
  camera_heavy:
    role: customer
    says: um is that camera heavy
    size: 12
    examples:
      - is that camera heavy
  heavy:
    role: customer
    says: um is it heavy
    size: 12
    examples:
      - is it heavy
  how_heavy_is_the_canon:
    role: customer
    says: how heavy is the canon
    size: 12
    examples:
      - and how heavy is the canon
      - how heavy is the canon eos
      - and how heavy is the canon eos
  come_in_red:
    role: customer
    says: um does it come in red
    size: 12
    examples:
      - does it come in red
  later_exposure:
    role: customer
    says: its that later exposure
    size: 12
    examples:
      - later exposures
  purple_nikon:
    role: customer
    says:
      - does this nikon come in purple
      - and can i get that one in purple
    size: 12
    examples:
      - um does this nikon come in purple
      - can i get that one in purple
  canon_have_bulb:
    role: customer
    says:
      - does this canon have bulb mode
      - can the canon do bulb exposures
    size: 12
    examples:
      - um does this canon have bulb mode
      - and can the canon do bulb exposures
      - does this canon have bulb mode um
      - can this canon do bulb exposures
      - does the canon have bulb mode
      - and can this canon do bulb exposures
      - does them canon have bulb mode
  thank_i_ll_buy:
    role: customer
    says:
      - okay i thank i'll buy this canon
      - i'll the nikon
    size: 12
    examples:
      - okay i thank i'll buy this nikon
      - okay i thank i'll buy sony
      - okay i thanks i'll buy eos
      - day i thank i'll buy the canon
  point_any_shoot:
    role: customer
    says:
      - is it a point any shoot
      - is that camera all point and shoot
    size: 12
    examples:
      - as canon the a point any shoot
      - is all point and shoot
      - um is this fine a point any shoot
  sony_come_in_white:
    role: customer
    says:
      - and is there a white version of the sony
      - does this sony come in white
    size: 12
    examples:
      - is there a white version of the sony
      - does the sony come in white
      - um dog this sony come in white
      - us does sony come in white
  nikon_bulb:
    role: customer
    says:
      - and can the nikon coolpix do bulb exposures
      - um does the nikon have bulb mode
    size: 12
    examples:
      - can the nikon coolpix do bulb exposures
      - does the nikon have bulb mode
      - can the coolpix do bulb exposures
      - um does this nikon have bulb mode
      - and can the nikon do bulb exposures
      - does this nikon have bulb mode
      - do these nikon have bulb mode
  thank_which:
    role: customer
    says:
      - thank you very which
      - thank you here much
    size: 11
  thank_about:
    role: customer
    says: thank about
    size: 10
    examples:
      - thanks about
  one_that_is_more_full_modes:
    role: customer
    says: do you have one that is more full of artistic modes
    size: 10
    examples:
      - have one that is more full of artistic modes
      - do you have one that is more full of modes
      - do you have one that is more full of preset
      - do you have one that is more full of preset modes
      - do about have one that is more full of preset modes
  one_come_in_black:
    role: customer
    says: um does this one come in black
    size: 10
    examples:
      - does this one come in black
      - um does this one come in black you
  sony_have_a_full_frame_sensor:
    role: customer
    says: and does this sony have a full frame sensor
    size: 10
    examples:
      - does this sony have a full frame sensor
      - and does the sony have a full frame sensor
  points:
    role: customer
    says: points
    size: 10
    examples:
      - point
  white_version_of_the_nikon:
    role: customer
    says:
      - and is there a white version of the nikon coolpix
      - um does the nikon coolpix come in red
    size: 9
    examples:
      - is there a white version of the nikon
      - does the nikon coolpix come in red
      - and is there a white version of the nikon stopping
      - white version of the nikon
      - hard is there white version of the nikon coolpix
  can_it_do_bulb_exposures:
    role: customer
    says: and can it do bulb exposures
    size: 9
    examples:
      - can it do bulb exposures
  coolpix_come:
    role: customer
    says:
      - does the nikon coolpix come in pink
      - does the coolpix come in purple
    size: 9
    examples:
      - um does the nikon coolpix come in pink
      - um does the coolpix come in purple
  can_i_get_black_2:
    role: customer
    says:
      - can i get the canon in black
      - does this canon come in pink
      - and can i get the nikon in black
    size: 8
    examples:
      - and can i get the canon in black
      - does this canon come in
      - can i get the nikon in black
      - can i get the canon in purple
  sony_black:
    role: customer
    says:
      - does this sony come in black
      - and can i get the sony alpha in black
      - can i get the sony in black
    size: 8
    examples:
      - the sony come in black
      - can i get the sony alpha in black
      - and can i get the sony in black
      - um does the sony come in black
      - and can i get the sony alpha in purple
      - um does these sony come in black
  if:
    role: customer
    says: if
    size: 8
  you:
    role: customer
    says: you
    size: 8
  something_quite_cheap_instead:
    role: customer
    says: is there something quite cheap instead of this
    size: 8
    examples:
      - is there something quite cheap instead of this one
      - is there something quite cheap instead of it
      - iso there something quite cheap instead of this
      - is there something quite cheap instead of that one
      - is there something quite cheap instead it
  and:
    role: customer
    says: and
    size: 8
  canon_weigh_a_lot:
    role: customer
    says: and does this canon weigh a lot
    size: 8
    examples:
      - does this canon weigh a lot
      - and does this canon weigh
      - and does the canon weigh a lot
      - does the canon weigh a lot
      - does this canon weigh lot
  say_:
    role: customer
    says: say okay
    size: 8
    examples:
      - say
  many_outdoors_points:
    role: customer
    says: um how many outdoors points does this sony give
    size: 8
    examples:
      - um many outdoors points does the canon have
  night_iso:
    role: customer
    says: does this have night iso
    size: 8
    examples:
      - and does it have night iso
      - does the coolpix have night iso
      - and does the canon have night iso
      - modes that have night iso
  one_that_is_more_equipped_autofocus_points:
    role: customer
    says: do you have one that is more equipped with many autofocus points
    size: 7
    examples:
      - does you a have one that is more equipped with many autofocus points a
      - do you have one that is before equipped with many autofocus points
      - do you have that is more equipped with many action points
      - do you have one that is more equipped white and autofocus points
  camera_come_in_red:
    role: customer
    says: does that camera come in red
    size: 7
    examples:
      - um does that camera come in red
      - do his camera come in red
  everything:
    role: customer
    says: everything
    size: 7
    examples:
      - okay everything
  sony_retouch:
    role: customer
    says:
      - um does the sony alpha have retouch effects
      - and can this sony do beauty retouching
    size: 6
    examples:
      - does the sony alpha have retouch effects
      - can this sony do beauty retouching
      - does the sony alpha have retouch perfect
      - and can the sony do beauty retouching
      - modes the sony alpha have retouch you effects
  thanks:
    role: customer
    says: thanks be
    size: 6
    examples:
      - thank be
      - be
  i:
    role: customer
    says: i
    size: 6
  i_2:
    role: customer
    says: i here
    size: 6
    examples:
      - here
  one_come_in_fine:
    role: customer
    says: um does this one come in fine
    size: 6
    examples:
      - do the come in fine
      - um does this one come fine black
  one_come_in_purple:
    role: customer
    says: um does this one come in purple
    size: 6
  can_this_do_dog_exposure:
    role: customer
    says: can this do dog exposure
    size: 6
    examples:
      - can this one do dog exposure
  bulb_mode_2:
    role: customer
    says: um does it have bulb mode
    size: 6
    examples:
      - does it have bulb mode
      - does the it have bulb mode
  one_have_full_manual:
    role: customer
    says: does that one have full manual colors
    size: 6
    examples:
      - does that one have full
      - um does that one have full manual oh control
  uh:
    role: customer
    says: uh
    size: 5
    examples:
      - uh uh
  this:
    role: customer
    says: this on really
    size: 5
  thank_you_everyday_much:
    role: customer
    says: thank you everyday much
    size: 5
    examples:
      - thank you everyday much a
  proper_mostly_camera:
    role: customer
    says: and is this one a proper mostly camera
    size: 5
    examples:
      - and his if a proper mostly camera
      - as this the fine a proper mostly camera
  ll_think_over:
    role: customer
    says: i'll think over
    size: 5
  alpha_heavy:
    role: customer
    says: um is the alpha heavy
    size: 5
    examples:
      - um is the sony alpha heavy
  canon_come_in_silver:
    role: customer
    says: does this canon come in silver
    size: 5
    examples:
      - um does this canon come in silver
      - does the canon come in silver
  wait-at-counter:
    role: agent
    says: ''
    motion: wait
    location: counter
  how_can_i_help-at-middle:
    role: agent
    says:
      - hi are you looking for anything in particular
      - hello can i help you
      - welcome how can i help
      - good afternoon how can i help today
    location: middle
    size: 1287
  nikon_the_sony_and_the_canon-at-middle:
    role: agent
    says:
      - over here we have the nikon, the sony and the canon
      - we have three cameras the nikon, the sony and the canon
    location: middle
    size: 606
  canon_2-at-canon:
    role: agent
    says:
      - this is the canon it is a great camera
      - let me introduce the canon
      - the canon is one of our most popular models
    location: canon
    size: 394
  equipped_with_many_autofocus_points-at-nikon:
    role: agent
    says:
      - yes it is equipped with many autofocus points
      - yeah this one is equipped with many autofocus points
    location: nikon
    size: 292
  no_not_fully_manual_if_you_want-at-nikon:
    role: agent
    says:
      - no unfortunately this one is not fully manual if you want
      - no it is not fully manual if you want
    location: nikon
    size: 90
  anything_else-at-nikon:
    role: agent
    says:
      - is there anything else you'd like to know
      - anything else i can help with
      - any other questions
    location: nikon
    size: 724
  light_2-at-sony:
    role: agent
    says: yes it is very light
    location: sony
    size: 196
  time-at-sony:
    role: agent
    says:
      - of course
      - no problem come back any time
      - sure take your time
    location: sony
    size: 931
  let-at-middle:
    role: agent
    says:
      - okay i see
      - okay let me show you
      - sure i have just the thing
      - great let's have a look
    location: middle
    size: 1320
  equipped_with_glamour_retouch_effects-at-nikon:
    role: agent
    says: it is equipped with glamour retouch effects
    location: nikon
    size: 141
  not_all_no-at-nikon:
    role: agent
    says: not all no
    location: nikon
    size: 30
  one_is_full_of_preset_modes-at-nikon:
    role: agent
    says:
      - yes it is full of preset modes
      - yeah this one is full of preset modes
    location: nikon
    size: 445
    examples:
      - yeah this one is full of preset mode
  sony_2-at-sony:
    role: agent
    says:
      - the sony is one of our most popular models
      - this is the sony it is a great camera
      - let me introduce the sony
    location: sony
    size: 393
  not_really_no-at-canon:
    role: agent
    says: not really no
    location: canon
    size: 1302
  thanks_2-at-canon:
    role: agent
    says:
      - great thanks for your time have a great afternoon
      - have a nice day
      - thank you for coming
      - thanks for stopping by
    location: canon
    size: 1480
  able_to_do_long_exposures_one-at-sony:
    role: agent
    says:
      - yes it is able to do long exposures
      - yeah this one is able to do long exposures
    location: sony
    size: 284
  no_not_very_light-at-canon:
    role: agent
    says:
      - no unfortunately this one is not very light
      - no it is not very light
    location: canon
    size: 56
  expensive_side-at-canon:
    role: agent
    says:
      - yes it is on the expensive side
      - yeah this one is on the expensive side
    location: canon
    size: 103
  point_and_shoot_camera-at-nikon:
    role: agent
    says:
      - it is a point and shoot camera
      - yes it is a point and shoot camera which is perfect for a beginner
      - yeah this one is a point and shoot camera
    location: nikon
    size: 177
    examples:
      - it is a point and shoot camera which is perfect for a beginner
  counter-at-nikon:
    role: agent
    says:
      - excellent choice let's go to the counter
      - great i'll ring you up at the counter
      - thank you i'll get one for you
    location: nikon
    size: 608
  thanks_2-at-nikon:
    role: agent
    says:
      - great thanks for your time have a great afternoon
      - have a nice day
      - thank you for coming
      - thanks for stopping by
    location: nikon
    size: 1480
  nikon_2-at-nikon:
    role: agent
    says:
      - this is the nikon it is a great camera
      - the nikon is one of our most popular models
      - let me introduce the nikon
    location: nikon
    size: 404
  what-at-middle:
    role: agent
    says:
      - what sort of pictures do you take
      - what will you mostly use the camera for
    location: middle
    size: 366
  want_the_canon_it_is_able-at-sony:
    role: agent
    says: then you want the canon it is able to do long exposures
    location: sony
    size: 12
    examples:
      - then you want the canon it is able to
      - then you want the canon it is able
      - then you want the sony it is able to do long exposures
  thanks_2-at-sony:
    role: agent
    says:
      - great thanks for your time have a great afternoon
      - have a nice day
      - thank you for coming
      - thanks for stopping by
    location: sony
    size: 1480
  available-at-sony:
    role: agent
    says:
      - it is available in black
      - yeah this one is available in black
      - yes it iso available in look
    location: sony
    size: 206
    examples:
      - it iso available in
  fully_manual_if_you_want-at-sony:
    role: agent
    says:
      - yes it is fully manual if you want
      - yeah this one is fully manual if you want
    location: sony
    size: 309
  no_it_is_not_great_at_high_iso-at-sony:
    role: agent
    says:
      - no it is not great at high iso
      - no unfortunately this one is not great at high iso
    location: sony
    size: 187
  equipped_with_many_autofocus_points-at-sony:
    role: agent
    says:
      - yes it is equipped with many autofocus points
      - yeah this one is equipped with many autofocus points
    location: sony
    size: 292
  light_2-at-nikon:
    role: agent
    says: yes it is very light
    location: nikon
    size: 196
  available_silver-at-nikon:
    role: agent
    says:
      - it is available in silver
      - yeah this one is available in silver
      - it is available in
    location: nikon
    size: 158
    examples:
      - is available in
  time-at-nikon:
    role: agent
    says:
      - of course
      - no problem come back any time
      - sure take your time
    location: nikon
    size: 931
  full_frame_camera-at-canon:
    role: agent
    says:
      - yes it is a full frame camera
      - yeah this one is a full frame camera
    location: canon
    size: 135
  mirrorless_camera-at-sony:
    role: agent
    says:
      - it is a mirrorless camera
      - yeah this one is a mirrorless camera
    location: sony
    size: 71
  counter-at-sony:
    role: agent
    says:
      - excellent choice let's go to the counter
      - great i'll ring you up at the counter
      - thank you i'll get one for you
    location: sony
    size: 608
  let-at-counter:
    role: agent
    says:
      - okay i see
      - okay let me show you
      - sure i have just the thing
      - great let's have a look
    location: counter
    size: 1320
  one_is_full_of_preset_modes-at-sony:
    role: agent
    says:
      - yes it is full of preset modes
      - yeah this one is full of preset modes
    location: sony
    size: 445
  no_unfortunately_this_one_is_not_quite_heavy-at-sony:
    role: agent
    says: no unfortunately this one is not quite heavy
    location: sony
    size: 35
  available_silver-at-sony:
    role: agent
    says:
      - it is available in silver
      - yeah this one is available in silver
      - it is available in
    location: sony
    size: 158
  not_really_no-at-sony:
    role: agent
    says: not really no
    location: sony
    size: 1302
  no_not_available_in_lots_of_colors-at-sony:
    role: agent
    says:
      - no unfortunately this one is not available in lots of colors
      - no it is not available in lots of colors
    location: sony
    size: 77
  want_the_canon_available-at-canon:
    role: agent
    says: then you want the canon it is quite heavy
    location: canon
    size: 11
    examples:
      - then you want the canon it is available in black
  available-at-canon:
    role: agent
    says:
      - it is available in black
      - yeah this one is available in black
      - yes it iso available in look
    location: canon
    size: 206
  no_it_is_not_a_point_and_shoot_camera-at-canon:
    role: agent
    says:
      - no it is not a point and shoot camera
      - no unfortunately this one is not a point and shoot camera
    location: canon
    size: 196
    examples:
      - no it is not a point and shoot cameras
  how_can_i_help-at-canon:
    role: agent
    says:
      - hi are you looking for anything in particular
      - hello can i help you
      - welcome how can i help
      - good afternoon how can i help today
    location: canon
    size: 1287
  want_the_nikon_it_is_available-at-nikon:
    role: agent
    says:
      - then you want the nikon it is available in red
      - the nikon is the one that is available in purple
      - the canon is the one that is quite heavy
    location: nikon
    size: 82
    examples:
      - then you want the nikon it is available
      - canon is the one i that is quite heavy
      - then you want the nikon it is available in black
  camera_is_all_in_red-at-nikon:
    role: agent
    says: this camera is all in red
    location: nikon
    size: 12
    examples:
      - this camera is all red
      - it its all in red
  want_the_sony_it_is_fully_manual-at-sony:
    role: agent
    says:
      - then you want the sony it is fully manual if you want
      - the sony is the one that is fully manual if you want
    location: sony
    size: 15
  no_not_equipped_with_glamour_retouch_effects-at-canon:
    role: agent
    says:
      - no unfortunately this one is not equipped with glamour retouch effects
      - no it is not equipped with glamour retouch effects
    location: canon
    size: 185
  dslr_one-at-canon:
    role: agent
    says:
      - yes it is a dslr
      - yeah this one is a dslr
    location: canon
    size: 76
  no_it_is_not_available_in_red-at-canon:
    role: agent
    says:
      - no it is not available in red
      - no unfortunately this one is not available in red
    location: canon
    size: 79
  anything_else-at-canon:
    role: agent
    says:
      - is there anything else you'd like to know
      - anything else i can help with
      - any other questions
    location: canon
    size: 724
  not_all_no-at-canon:
    role: agent
    says: not all no
    location: canon
    size: 30
  no_it_is_not_available-at-canon:
    role: agent
    says:
      - no it is not available in purple
      - no unfortunately this one is not available in purple
      - no it is not available in
      - no unfortunately this one is know available in purple
    location: canon
    size: 110
    examples:
      - no it is not available
      - not unfortunately this one is know available in lots of
  no_it_is_not_quite_heavy-at-nikon:
    role: agent
    says: no it is not quite heavy
    location: nikon
    size: 37
  available_in_purple-at-nikon:
    role: agent
    says:
      - it is available in purple
      - yeah this one is available in purple
      - yeah this one his able in purple
      - yes it his available in black
    location: nikon
    size: 72
    examples:
      - yes it his available in purple
  no_unfortunately_this_one_is_not_2-at-sony:
    role: agent
    says: no unfortunately this one is not
    location: sony
    size: 10
    examples:
      - no unfortunately this one is not a
      - no unfortunately this one is
      - no unfortunately this one
      - no unfortunately this one is not great a also
  not_really_no-at-nikon:
    role: agent
    says: not really no
    location: nikon
    size: 1302
  counter-at-canon:
    role: agent
    says:
      - excellent choice let's go to the counter
      - great i'll ring you up at the counter
      - thank you i'll get one for you
    location: canon
    size: 608
  let_me_know-at-middle:
    role: agent
    says:
      - no problem i'll be at the counter
      - okay let me know if you need help
      - sure take your time let me know if you have questions
    location: middle
    size: 156
  available_in_white-at-sony:
    role: agent
    says:
      - it is available in white
      - yeah this one is available in white
    location: sony
    size: 55
  available_black-at-sony:
    role: agent
    says: yes it as available in black
    location: sony
    size: 12
    examples:
      - it as available in
      - it as available in white
      - it as available an black
  no_not_equipped_with_glamour_retouch_effects-at-sony:
    role: agent
    says:
      - no unfortunately this one is not equipped with glamour retouch effects
      - no it is not equipped with glamour retouch effects
    location: sony
    size: 185
  anything_else-at-sony:
    role: agent
    says:
      - is there anything else you'd like to know
      - anything else i can help with
      - any other questions
    location: sony
    size: 724
  no_it_is_not_a_dslr-at-sony:
    role: agent
    says:
      - no it is not a dslr
      - no unfortunately this one is not a dslr
    location: sony
    size: 83
  no_not_available_in_lots_of_colors-at-canon:
    role: agent
    says:
      - no unfortunately this one is not available in lots of colors
      - no it is not available in lots of colors
    location: canon
    size: 77
  no_it_is_not_a_mirrorless_camera-at-canon:
    role: agent
    says:
      - no it is not a mirrorless camera
      - no unfortunately this one is not a mirrorless camera
    location: canon
    size: 92
    examples:
      - no its is not a mirrorless cameras
  no_it_is_not_equipped_with_a_bulb_mode-at-nikon:
    role: agent
    says:
      - no it is not equipped with a bulb mode
      - no unfortunately this one is not equipped with a bulb mode
    location: nikon
    size: 77
  now_unfortunately_this_one_is_not_available-at-canon:
    role: agent
    says: now unfortunately this one is not available which
    location: canon
    size: 7
    examples:
      - now unfortunately this one is not available in fine
      - now unfortunately this is not available in
      - now unfortunately this one is and not available in white
  quite_heavy-at-canon:
    role: agent
    says:
      - yes it is quite heavy
      - yeah this one is quite heavy
    location: canon
    size: 64
  no_it_is_not_great_at_high_iso-at-nikon:
    role: agent
    says:
      - no it is not great at high iso
      - no unfortunately this one is not great at high iso
    location: nikon
    size: 187
  full_of_artistic_modes_which_makes_it_great-at-sony:
    role: agent
    says:
      - it is full of artistic modes
      - yeah this one is full of artistic modes
      - yes it is full of artistic modes which makes it great for pet pictures
      - yeah this one is full of artistic modes which makes it great for family and friends
    location: sony
    size: 114
    examples:
      - it is full of artistic modes which makes it great for pet pictures
      - it is full of artistic modes which makes it great for family and friends
  no_it_is_not_available-at-sony:
    role: agent
    says:
      - no it is not available in purple
      - no unfortunately this one is not available in purple
      - no it is not available in
      - no unfortunately this one is know available in purple
    location: sony
    size: 110
  quite_cheap-at-sony:
    role: agent
    says:
      - yes it is quite cheap
      - yeah this one is quite cheap
    location: sony
    size: 213
  great_at_high_iso_which_makes_it_suitable-at-canon:
    role: agent
    says:
      - yes it is great at high iso
      - yes it is great at high iso which makes it suitable for night shots
      - yeah this one is great at high iso
    location: canon
    size: 186
    examples:
      - it is great at high iso which makes it suitable for night shots
      - great at high iso which makes it suitable for night shots
  equipped_with_many_autofocus_points_sony-at-nikon:
    role: agent
    says:
      - the sony is the one that is equipped with many autofocus points
      - then you want the sony it is equipped with many autofocus points
    location: nikon
    size: 16
    examples:
      - the nikon is the one that is equipped with many autofocus points
      - then you want the sony it is equipped with many autofocus lots
      - then you want the nikon it is equipped with many autofocus points
      - them you want then sony it is equipped with many autofocus points
  what_kind_of_photos_do_you_like_to_take-at-canon:
    role: agent
    says: what kind of photos do you like to take
    location: canon
    size: 129
  should_mention_it_is_available_in_black-at-nikon:
    role: agent
    says: i should mention it is available in black
    location: nikon
    size: 46
  quite_cheap-at-nikon:
    role: agent
    says:
      - yes it is quite cheap
      - yeah this one is quite cheap
    location: nikon
    size: 213
  available-at-nikon:
    role: agent
    says:
      - it is available in black
      - yeah this one is available in black
      - yes it iso available in look
    location: nikon
    size: 206
  no_it_is_not_available_in_pink-at-sony:
    role: agent
    says:
      - no it is not available in pink
      - no unfortunately this one is not available in pink
    location: sony
    size: 87
  canon_fully_manual_if_you_want-at-canon:
    role: agent
    says:
      - the canon is the one that is fully manual if you want
      - then you want the canon it is fully manual if you want
    location: canon
    size: 16
    examples:
      - the canon is the one that is fully manually if you want
      - then you want the canon its is fully manual if you want
      - the canon is the one that is fully manual if
      - they canon is the one that is fully um an if you want
  time-at-canon:
    role: agent
    says:
      - of course
      - no problem come back any time
      - sure take your time
    location: canon
    size: 931
  let_me_know-at-counter:
    role: agent
    says:
      - no problem i'll be at the counter
      - okay let me know if you need help
      - sure take your time let me know if you have questions
    location: counter
    size: 156
  nikon_the_sony_and_the_canon-at-counter:
    role: agent
    says:
      - over here we have the nikon, the sony and the canon
      - we have three cameras the nikon, the sony and the canon
    location: counter
    size: 606
  want_the_canon-at-canon:
    role: agent
    says: then you want the canon it is a dslr
    location: canon
    size: 12
    examples:
      - them you want the canon it is a dslr
      - then you want the canon it is a full frame camera
      - then you want the canon it is full from camera
  what-at-canon:
    role: agent
    says:
      - what sort of pictures do you take
      - what will you mostly use the camera for
    location: canon
    size: 366
  let-at-canon:
    role: agent
    says:
      - okay i see
      - okay let me show you
      - sure i have just the thing
      - great let's have a look
    location: canon
    size: 1320
  fully_manual_if_you_want-at-canon:
    role: agent
    says:
      - yes it is fully manual if you want
      - yeah this one is fully manual if you want
    location: canon
    size: 309
  no_it_is_not_quite_cheap-at-canon:
    role: agent
    says:
      - no it is not quite cheap
      - no unfortunately this one is not quite cheap
    location: canon
    size: 58
  now-at-nikon:
    role: agent
    says: not really now
    location: nikon
    size: 37
    examples:
      - no really now
  available_in_red-at-nikon:
    role: agent
    says:
      - yes it is available in red
      - yeah this one is available in red
    location: nikon
    size: 68
  equipped-at-canon:
    role: agent
    says:
      - yes it is equipped with a bulb mode
      - yeah this one is equipped with a bulb mode
      - it is equipped with an
    location: canon
    size: 81
    examples:
      - it is equipped with
  available_in_lots_of_colors-at-nikon:
    role: agent
    says:
      - it is available in lots of colors
      - yeah this one is available in lots of colors
    location: nikon
    size: 70
  no_it_is_not_a_point_and_shoot_camera-at-sony:
    role: agent
    says:
      - no it is not a point and shoot camera
      - no unfortunately this one is not a point and shoot camera
    location: sony
    size: 196
  no_not_available_in_silver-at-canon:
    role: agent
    says:
      - no unfortunately this one is not available in silver
      - no it is not available in silver
    location: canon
    size: 54
  ring_you_up_at_the_counter-at-sony:
    role: agent
    says: get ring you up at the counter
    location: sony
    size: 28
    examples:
      - ring you up at the counter
      - you up at the counter
  no_it_is_not_full_of_artistic_modes-at-nikon:
    role: agent
    says:
      - no it is not full of artistic modes
      - no unfortunately this one is not full of artistic modes
    location: nikon
    size: 190
  ring_you_up_at_the_counter-at-canon:
    role: agent
    says: get ring you up at the counter
    location: canon
    size: 28
  no_not_full_of_preset_modes-at-canon:
    role: agent
    says:
      - no unfortunately this one is not full of preset modes
      - no it is not full of preset modes
    location: canon
    size: 102
  able_to_do_long_exposures_one-at-canon:
    role: agent
    says:
      - yes it is able to do long exposures
      - yeah this one is able to do long exposures
    location: canon
    size: 284
  thanks_for_your_time_have_a_preset_afternoon-at-nikon:
    role: agent
    says: get thanks for your time have a preset afternoon
    location: nikon
    size: 9
    examples:
      - great thanks your time have a preset afternoon
      - great thanks for your time a preset afternoon
      - get than for your time a preset afternoon
  no_it_is_not_available_in_pink-at-canon:
    role: agent
    says:
      - no it is not available in pink
      - no unfortunately this one is not available in pink
    location: canon
    size: 87
  no_it_is_not_full_of_artistic_modes-at-canon:
    role: agent
    says:
      - no it is not full of artistic modes
      - no unfortunately this one is not full of artistic modes
    location: canon
    size: 190
  let-at-sony:
    role: agent
    says:
      - okay i see
      - okay let me show you
      - sure i have just the thing
      - great let's have a look
    location: sony
    size: 1320
  no_not_available_in_white-at-nikon:
    role: agent
    says:
      - no unfortunately this one is not available in white
      - no it is not available in white
    location: nikon
    size: 87
  no_it_is_not_able_to_do_long_exposures-at-nikon:
    role: agent
    says:
      - no it is not able to do long exposures
      - no unfortunately this one is not able to do long exposures
    location: nikon
    size: 99
    examples:
      - no its is not able to do long exposures
  no_it_is_not_a_dslr-at-nikon:
    role: agent
    says:
      - no it is not a dslr
      - no unfortunately this one is not a dslr
    location: nikon
    size: 83
  which_makes_it_good_or_art_school-at-canon:
    role: agent
    says: yes it is able to do long which makes it good or art school
    location: canon
    size: 14
    examples:
      - camera is able do do long exposures which makes it good or art school
      - yes it quite cheap which makes it good or art school
      - it is great at high you is which makes it good or art school a
  full_frame_camera-at-nikon:
    role: agent
    says:
      - yes it is a full frame camera
      - yeah this one is a full frame camera
    location: nikon
    size: 135
  no_it_is_not_on_the_expensive_side-at-sony:
    role: agent
    says: no it is not on the expensive side
    location: sony
    size: 41
  no_it_is_not_available_in_red-at-sony:
    role: agent
    says:
      - no it is not available in red
      - no unfortunately this one is not available in red
    location: sony
    size: 79
  no_it_is_not_equipped_with_many_autofocus_points-at-canon:
    role: agent
    says:
      - no it is not equipped with many autofocus points
      - no unfortunately this one is not equipped with many autofocus points
    location: canon
    size: 82
    examples:
      - no unfortunately this one is not equipped with many autofocus point
  one_nice_thing_is_that_it_is_fully_manual-at-canon:
    role: agent
    says: one nice thing is that it is fully manual if you want
    location: canon
    size: 31
  no_it_is_not_a_mirrorless_camera-at-nikon:
    role: agent
    says:
      - no it is not a mirrorless camera
      - no unfortunately this one is not a mirrorless camera
    location: nikon
    size: 92
  available_in_pink-at-nikon:
    role: agent
    says:
      - it is available in pink
      - yeah this one is available in pink
    location: nikon
    size: 66
  no_not_a_full_frame_camera-at-nikon:
    role: agent
    says:
      - no unfortunately this one is not a full frame camera
      - no it is not a full frame camera
    location: nikon
    size: 121
  light_2-at-canon:
    role: agent
    says: yes it is very light
    location: canon
    size: 196
  sony_it_is_available_in_white-at-sony:
    role: agent
    says:
      - then you want the sony it is available in white
      - the sony is the one that is available in white
    location: sony
    size: 26
    examples:
      - you want the sony it is available in white
      - the sony is the one that is available in black
      - the sony is the one that is available in silver
  what-at-sony:
    role: agent
    says:
      - what sort of pictures do you take
      - what will you mostly use the camera for
    location: sony
    size: 366
  no_unfortunately_this_one_is_not-at-sony:
    role: agent
    says: no unfortunately this one is not on the expensive side
    location: sony
    size: 40
  want_the_canon_it_is_on_the_expensive_side-at-canon:
    role: agent
    says: then you want the canon it is on the expensive side
    location: canon
    size: 6
    examples:
      - you want the canon it is on the expensive side
      - then you want the canon it his on the expensive side
      - then you any the canon it is on the expensive side
  want_the_nikon_it_is_available-at-canon:
    role: agent
    says:
      - then you want the nikon it is available in red
      - the nikon is the one that is available in purple
      - the canon is the one that is quite heavy
    location: canon
    size: 82
  lot_really_no-at-canon:
    role: agent
    says: lot really no
    location: canon
    size: 16
  no_it_is_not_quite_heavy-at-sony:
    role: agent
    says: no it is not quite heavy
    location: sony
    size: 37
  no_unfortunately_this_one_is_not_quite_heavy-at-nikon:
    role: agent
    says: no unfortunately this one is not quite heavy
    location: nikon
    size: 35
  sony_2-at-nikon:
    role: agent
    says:
      - the sony is one of our most popular models
      - this is the sony it is a great camera
      - let me introduce the sony
    location: nikon
    size: 393
  one_nice_thing_is_that_it_is_available_in_black-at-nikon:
    role: agent
    says: one nice thing is that it is available in black
    location: nikon
    size: 57
  what-at-nikon:
    role: agent
    says:
      - what sort of pictures do you take
      - what will you mostly use the camera for
    location: nikon
    size: 366
  let-at-nikon:
    role: agent
    says:
      - okay i see
      - okay let me show you
      - sure i have just the thing
      - great let's have a look
    location: nikon
    size: 1320
  canon_is_the_one_that_is_great_at_high_iso-at-canon:
    role: agent
    says: the canon is the one that is great at high iso
    location: canon
    size: 9
    examples:
      - the canon is the one so that great at high iso
  one_of_our_most_popular_models-at-sony:
    role: agent
    says:
      - the is one of our most popular models
      - this is the sony it is all great camera
      - the canon is one of or most popular models
    location: sony
    size: 51
    examples:
      - is one of our most popular models
      - this the sony it is all great camera
      - the control is one of or most popular models
      - one of our most popular models
  full_of_preset_modes_which_makes-at-sony:
    role: agent
    says: yes it is full of preset modes which makes it good
    location: sony
    size: 13
    examples:
      - yes it is full of preset modes which makes
      - it is full of preset modes which makes it
      - it is full of preset modes which makes
      - yes it is full of preset modes which makes it suitable
      - yeah this one is full of preset modes which makes it good
      - this camera is full of preset modes which makes it good
      - it is full of preset modes which makes it great for
  no_not_a_full_frame_camera-at-sony:
    role: agent
    says:
      - no unfortunately this one is not a full frame camera
      - no it is not a full frame camera
    location: sony
    size: 121
  no_not_available_in_white-at-canon:
    role: agent
    says:
      - no unfortunately this one is not available in white
      - no it is not available in white
    location: canon
    size: 87
  what_kind_of_photos_do_you_like_to_take-at-nikon:
    role: agent
    says: what kind of photos do you like to take
    location: nikon
    size: 129
  no_unfortunately_this_one_is_not-at-nikon:
    role: agent
    says: no unfortunately this one is not on the expensive side
    location: nikon
    size: 40
  one_2-at-sony:
    role: agent
    says: yeah this one is
    location: sony
    size: 14
    examples:
      - yeah this one
      - yeah this one is able
  thanks_3-at-canon:
    role: agent
    says: thanks for by
    location: canon
    size: 17
    examples:
      - thanks for by and
      - thanks for
  help-at-middle:
    role: agent
    says:
      - are you looking for anything in particular
      - can i help
      - welcome how canon i help
      - welcome how i help
      - hello can if help you
    location: middle
    size: 58
    examples:
      - you looking for anything in particular
      - can i help you
      - welcome how canon i her
      - how i help
      - can if help you
      - his are you looking for anything in particular
      - excuse can i help
      - looking for anything in particular
  sony_is_the_one-at-sony:
    role: agent
    says:
      - the sony is the one that is very light
      - then you want the nikon it is very light
    location: sony
    size: 19
    examples:
      - the sony is the one that is a
      - then you want the sony it is very light
      - the sony is the one that is quite cheap
  nikon_is_the_one_that_is_equipped_with_glamour-at-nikon:
    role: agent
    says: the nikon is the one that is equipped with glamour retouch effects
    location: nikon
    size: 6
    examples:
      - the nikon is he one that is equipped with glamour retouch
  nikon_2-at-sony:
    role: agent
    says:
      - this is the nikon it is a great camera
      - the nikon is one of our most popular models
      - let me introduce the nikon
    location: sony
    size: 404
  want_the_canon_it_is_able-at-canon:
    role: agent
    says: then you want the canon it is able to do long exposures
    location: canon
    size: 12
  expensive_side-at-sony:
    role: agent
    says:
      - yes it is on the expensive side
      - yeah this one is on the expensive side
    location: sony
    size: 103
  sony_full_modes-at-sony:
    role: agent
    says:
      - the sony is the one that is full of artistic modes
      - then you want the sony it is full of artistic modes
    location: sony
    size: 12
    examples:
      - the sony is the one that is full of
      - then you want the sony it is full of preset modes
      - the sony is the one that its full of artistic mode
      - then you want the sony it is full of preset
      - the sony is the one that as full of modes
  how_cats_i_help-at-middle:
    role: agent
    says: good afternoon how cats i help today
    location: middle
    size: 6
    examples:
      - welcome how cats i help
  no_it_is_not-at-sony:
    role: agent
    says: no it is not on the excuse
    location: sony
    size: 6
    examples:
      - no it is not on the
      - no it is not on
  want_quite_cheap-at-nikon:
    role: agent
    says: then you want the nikon it is quite cheap
    location: nikon
    size: 9
    examples:
      - then you want the sony it is quite cheap
  ring_you_up_at_the_counter-at-nikon:
    role: agent
    says: get ring you up at the counter
    location: nikon
    size: 28
  one_of_our_most_popular_models-at-canon:
    role: agent
    says:
      - the is one of our most popular models
      - this is the sony it is all great camera
      - the canon is one of or most popular models
    location: canon
    size: 51
  great_ring_you_but_at_the_counter-at-nikon:
    role: agent
    says: great i'll ring you but at the counter
    location: nikon
    size: 11
    examples:
      - great i'll ring you but at counter
      - great here ring you but at the counter
      - great different ring you but at the counter
      - real i'll ring you but at them counter
  no_it_is_not_equipped_with_a_bulb_mode-at-sony:
    role: agent
    says:
      - no it is not equipped with a bulb mode
      - no unfortunately this one is not equipped with a bulb mode
    location: sony
    size: 77
  what_kind_of_photos_do_you_like_to_take-at-sony:
    role: agent
    says: what kind of photos do you like to take
    location: sony
    size: 129
  sony_is_the_one-at-nikon:
    role: agent
    says:
      - the sony is the one that is very light
      - then you want the nikon it is very light
    location: nikon
    size: 19
  manual_in_black-at-nikon:
    role: agent
    says: yes it is manual in black
    location: nikon
    size: 10
    examples:
      - is manual in black
      - i would mention it is manual in black
  camera_its_a_fully_frame-at-sony:
    role: agent
    says: this camera its a fully frame camera
    location: sony
    size: 8
    examples:
      - no it as a fully frame camera
  quite_great-at-nikon:
    role: agent
    says: this camera is quite great
    location: nikon
    size: 6
    examples:
      - it is quite great
      - yes it is quite great
      - this camera is quite can
  could_for_coming-at-canon:
    role: agent
    says: thank could for coming
    location: canon
    size: 5
    examples:
      - than could for coming
  lot_really_no-at-sony:
    role: agent
    says: lot really no
    location: sony
    size: 16
  not_suitable_in_white-at-canon:
    role: agent
    says: no it is not suitable in white
    location: canon
    size: 26
    examples:
      - it is not suitable in white
      - do it is not suitable in
  coming-at-nikon:
    role: agent
    says: you for coming
    location: nikon
    size: 26
  want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon:
    role: agent
    says: then you want the canon it is equipped with a bulb mode
    location: canon
    size: 8
    examples:
      - you want the canon it is equipped with a bulb mode
      - then you want the can if is equipped with a bulb mode
  one_of_our_most_popular_models-at-nikon:
    role: agent
    says:
      - the is one of our most popular models
      - this is the sony it is all great camera
      - the canon is one of or most popular models
    location: nikon
    size: 51
  camera_is_very_light-at-nikon:
    role: agent
    says: this camera is very light
    location: nikon
    size: 29
  counter_2-at-canon:
    role: agent
    says: of counter
    location: canon
    size: 12
    examples:
      - counter
  coming-at-canon:
    role: agent
    says: you for coming
    location: canon
    size: 26
  no_it_is_not_on_the_expensive_side-at-nikon:
    role: agent
    says: no it is not on the expensive side
    location: nikon
    size: 41
  available_fine-at-sony:
    role: agent
    says: yes it is available fine what
    location: sony
    size: 15
    examples:
      - yes it is available fine
      - it is available fine back
  coming-at-sony:
    role: agent
    says: you for coming
    location: sony
    size: 26
  equipped_with_many_autofocus_points_sony-at-sony:
    role: agent
    says:
      - the sony is the one that is equipped with many autofocus points
      - then you want the sony it is equipped with many autofocus points
    location: sony
    size: 16
  expensive_side-at-nikon:
    role: agent
    says:
      - yes it is on the expensive side
      - yeah this one is on the expensive side
    location: nikon
    size: 103
  one_that_is_full_of_preset_modes-at-nikon:
    role: agent
    says: the nikon is the one that is full of preset modes
    location: nikon
    size: 5
    examples:
      - is the one that is full of preset modes
      - the sony is the one that is full of preset modes
  many_autofocus_points-at-nikon:
    role: agent
    says:
      - no it is not equipped which many autofocus points
      - this one is experienced with many autofocus points
    location: nikon
    size: 18
    examples:
      - it is equipped which many autofocus points
      - it is experienced with many autofocus points
      - yeah this one is equipped which many autofocus points
      - no counter this one is experienced with many autofocus points
      - yes it is equipped which many autofocus points which makes it real for pictures
      - yeah this one is experienced with many autofocus point which makes it suitable for sports
      - i should mention it is experienced with many autofocus points
  one_that_is_full_of_preset_modes-at-sony:
    role: agent
    says: the nikon is the one that is full of preset modes
    location: sony
    size: 5
  excellent_choice_let_s_go-at-sony:
    role: agent
    says: excellent choice let's go the counter
    location: sony
    size: 7
    examples:
      - excellent choice let's go go the counter
      - excuse choice let's go the counter
      - excellent choice let's go the control
      - excellent choice let's go go the control
  camera_is_equipped_with_glamour_retouch_effects-at-nikon:
    role: agent
    says: this camera is equipped with glamour retouch effects
    location: nikon
    size: 13
  want_quite_cheap-at-sony:
    role: agent
    says: then you want the nikon it is quite cheap
    location: sony
    size: 9
  available_an_pink-at-nikon:
    role: agent
    says: yeah this one is available an pink the
    location: nikon
    size: 5
    examples:
      - yeah this on is available an pink
  often_course-at-canon:
    role: agent
    says: often course
    location: canon
    size: 8
  think_for_stopping-at-sony:
    role: agent
    says: think for stopping by
    location: sony
    size: 8
    examples:
      - think for oh stopping by
  which_makes_it_good_or_art_school-at-sony:
    role: agent
    says: yes it is able to do long which makes it good or art school
    location: sony
    size: 14
