# camera-shop-curiosity: compiled by cuecard from build/camera-shop.jsonl (2000 interactions, 26129 turns).
# 8 topics (closing, opening, canon, nikon, sony, closing_3, closing_2, opening_2), 177 customer acts, 217 agent acts, 1392 rules.
# Below: the topics (what moves the state to each: its triggers and words), the rules (those without a
# topic, then each topic's), and the acts (what each says, its size, examples).
# `cuecard show FILE` prints the rules as a table; `cuecard show FILE --action ACT` one act.
cuecard: 1
name: camera-shop-curiosity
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
    plugin_alternatives: 4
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
    rules: 1392
matcher:
  threshold: 0.4
  keyword_weight: 0.5
  prune: 0.2
  word_threshold: 0.25
locations:
  - counter
  - middle
  - canon
  - nikon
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
      - what_kind_of_photos_do_you_like_to_take-at-middle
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
      - let_s_have_a_look-at-middle
      - what-at-counter
      - let_me_know-at-counter
      - how_cats_i_help-at-middle
      - not_all_no-at-middle
      - let_me_shot-at-middle
      - thing_2-at-middle
      - sure_i_have_just_the_think-at-middle
    triggers:
      - hi_2
      - good_afternoon
      - hi
      - look
      - family_pictures
      - how_can_i_help-at-middle
      - nikon_the_sony_and_the_canon-at-middle
      - let-at-middle
      - not_all_no-at-middle
      - what-at-middle
      - let_me_know-at-middle
      - what-at-counter
      - what_kind_of_photos_do_you_like_to_take-at-middle
      - let_me_know-at-counter
      - let_me_shot-at-middle
      - help-at-middle
      - how_cats_i_help-at-middle
      - thing_2-at-middle
      - let_s_have_a_look-at-middle
      - sure_i_have_just_the_think-at-middle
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
      - one_nice_thing_is_that_it_is_equipped-at-canon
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
      - camera_is_on_the_expensive_side-at-canon
      - no_not_equipped_with_glamour_retouch_effects-at-canon
      - weigh_a_lot
      - artistic_modes
      - come_in_white
      - control_manually
      - camera_is_a_dslr-at-canon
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
      - should_mention_it_is_quite_heavy-at-canon
      - lot_really_no-at-canon
      - not_real_no-at-canon
      - no_not_available_in_white-at-canon
      - want_quite_cheap-at-nikon
      - not_suitable_in_white-at-canon
      - great_ring_you_but_at_the_counter-at-canon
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
      - camera_is_on_the_expensive_side-at-canon
      - no_it_is_not_equipped_with_many_autofocus_points-at-canon
      - one_nice_thing_is_that_it_is_fully_manual-at-canon
      - light_2-at-canon
      - should_mention_it_is_quite_heavy-at-canon
      - camera_is_a_dslr-at-canon
      - lot_really_no-at-canon
      - one_nice_thing_is_that_it_is_equipped-at-canon
      - not_real_no-at-canon
      - no_not_available_in_white-at-canon
      - thanks_3-at-canon
      - want_quite_cheap-at-nikon
      - not_suitable_in_white-at-canon
      - great_ring_you_but_at_the_counter-at-canon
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
      - one_nice_thing_is_that_it_is_available_in_silver-at-nikon
      - no_not_a_full_frame_camera-at-nikon
      - sony_it_is_available_in_white-at-sony
      - no_unfortunately_this_one_is_not_quite_heavy-at-nikon
      - one_nice_thing_is_that_it_is_available_in_black-at-nikon
      - what-at-nikon
      - what_kind_of_photos_do_you_like_to_take-at-nikon
      - no_unfortunately_this_one_is_not-at-nikon
      - camera_is_available_in_red-at-nikon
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
      - not_suitable_in_white-at-nikon
      - available_fine-at-nikon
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
      - one_nice_thing_is_that_it_is_available_in_silver-at-nikon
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
      - camera_is_available_in_red-at-nikon
      - ring_you_up_at_the_counter-at-nikon
      - not_suitable_in_white-at-nikon
      - manual_in_black-at-nikon
      - quite_great-at-nikon
      - coming-at-nikon
      - one_of_our_most_popular_models-at-nikon
      - camera_is_very_light-at-nikon
      - no_it_is_not_on_the_expensive_side-at-nikon
      - available_fine-at-nikon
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
      - not_suitable_in_white-at-sony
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
      - camera_is_very_light-at-sony
      - nikon_is_the_one_that_is_equipped_with_glamour-at-nikon
      - nikon_2-at-sony
      - expensive_side-at-sony
      - no_it_is_not-at-sony
      - no_it_is_not_equipped_with_a_bulb_mode-at-sony
      - canon_fully_manual_if_you_want-at-canon
      - now-at-sony
      - excellent_choice_let_s_go-at-sony
      - which_makes_it_good_or_art_school-at-sony
      - no_unfortunately_this_one_is_not_2-at-sony
      - available_black-at-sony
      - no_it_is_not_available_in_pink-at-sony
      - let-at-sony
      - one_2-at-sony
      - want_the_canon_it_is_able-at-canon
      - dslr_one-at-sony
      - what_kind_of_photos_do_you_like_to_take-at-sony
      - lot_really_no-at-sony
      - available_fine-at-sony
    triggers:
      - about_the_sony
      - light_2-at-sony
      - sony_2-at-sony
      - not_suitable_in_white-at-sony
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
      - camera_is_very_light-at-sony
      - one_2-at-sony
      - nikon_is_the_one_that_is_equipped_with_glamour-at-nikon
      - nikon_2-at-sony
      - want_the_canon_it_is_able-at-canon
      - expensive_side-at-sony
      - no_it_is_not-at-sony
      - dslr_one-at-sony
      - no_it_is_not_equipped_with_a_bulb_mode-at-sony
      - what_kind_of_photos_do_you_like_to_take-at-sony
      - lot_really_no-at-sony
      - now-at-sony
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
    alternatives: {let-at-counter: 0.1578, let-at-canon: 0.0242, let-at-sony: 0.0209, how_can_i_help-at-middle: 0.0159}
    source: compiled
    evidence: [camera-shop-0-000002#2, camera-shop-0-000004#3, camera-shop-0-000006#2]
  - rule: IF customer thank THEN say thanks_2-at-canon
    support: 378
    probability: 0.327
    alternatives: {thanks_2-at-sony: 0.3166, thanks_2-at-nikon: 0.2993, coming-at-canon: 0.0052, think_for_stopping-at-sony: 0.0043}
    source: compiled
    evidence: [camera-shop-0-000001#10, camera-shop-0-000002#11, camera-shop-0-000003#5]
  - rule: IF customer think_about THEN say time-at-canon
    support: 258
    probability: 0.3496
    alternatives: {time-at-sony: 0.3184, time-at-nikon: 0.3103, thanks_2-at-nikon: 0.0041, what-at-sony: 0.0041}
    source: compiled
    evidence: [camera-shop-0-000000#8, camera-shop-0-000001#3, camera-shop-0-000005#15]
  - rule: IF customer huh_or_see THEN say anything_else-at-canon
    support: 200
    probability: 0.2981
    alternatives: {anything_else-at-sony: 0.2727, anything_else-at-nikon: 0.2668, what-at-canon: 0.0179, let-at-middle: 0.0134}
    source: compiled
    evidence: [camera-shop-0-000000#6, camera-shop-0-000001#2, camera-shop-0-000007#33]
  - rule: IF customer camera THEN say nikon_the_sony_and_the_canon-at-middle
    support: 376
    probability: 0.7535
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.2285, nikon_the_long_and_the_canon-at-middle: 0.006, how_can_i_help-at-middle: 0.004, nikon_the_long_and_the_canon-at-counter: 0.004}
    source: compiled
    evidence: [camera-shop-0-000000#2, camera-shop-0-000002#3, camera-shop-0-000006#3]
  - rule: IF customer good_afternoon THEN say how_can_i_help-at-middle
    support: 407
    probability: 0.9167
    alternatives: {help-at-middle: 0.018, let-at-middle: 0.0135, equipped_with_glamour_retouch_effects-at-nikon: 0.0068, canon_2-at-canon: 0.0045}
    source: compiled
    evidence: [camera-shop-0-000002#1, camera-shop-0-000009#1, camera-shop-0-000016#1]
  - rule: IF customer hi THEN say how_can_i_help-at-middle
    support: 407
    probability: 0.9465
    alternatives: {help-at-middle: 0.0349, let-at-middle: 0.0093, not_really_no-at-middle: 0.0047, what-at-middle: 0.0047}
    source: compiled
    evidence: [camera-shop-0-000000#1, camera-shop-0-000001#1, camera-shop-0-000003#1]
  - rule: IF customer thank_much_or_excuse_or_help THEN say how_can_i_help-at-middle
    support: 50
    probability: 0.1397
    alternatives: {let-at-middle: 0.0838, thanks_2-at-canon: 0.0475, not_really_no-at-canon: 0.0419, anything_else-at-nikon: 0.0391}
    source: compiled
    evidence: [camera-shop-0-000003#4, camera-shop-0-000004#1, camera-shop-0-000007#28]
  - rule: IF customer about THEN say canon_2-at-canon
    support: 287
    probability: 0.8804
    alternatives: {nikon_2-at-canon: 0.0245, one_of_our_most_popular_models-at-canon: 0.0245, sony_2-at-canon: 0.0215, sony_2-at-sony: 0.0184}
    source: compiled
    evidence: [camera-shop-0-000000#3, camera-shop-0-000028#15, camera-shop-0-000029#2]
  - rule: IF customer about_the_nikon THEN say nikon_2-at-nikon
    support: 280
    probability: 0.8615
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.04, sony_2-at-sony: 0.0277, sony_2-at-nikon: 0.0246, canon_2-at-nikon: 0.0185}
    source: compiled
    evidence: [camera-shop-0-000003#3, camera-shop-0-000006#4, camera-shop-0-000017#1]
  - rule: IF customer point_and_shoot THEN say point_and_shoot_camera-at-nikon
    support: 73
    probability: 0.2635
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-sony: 0.2527, no_it_is_not_a_point_and_shoot_camera-at-canon: 0.1769, not_really_no-at-sony: 0.1516, not_really_no-at-canon: 0.1047}
    source: compiled
    evidence: [camera-shop-0-000002#8, camera-shop-0-000007#9, camera-shop-0-000007#14]
  - rule: IF customer about_the_sony THEN say sony_2-at-sony
    support: 249
    probability: 0.8799
    alternatives: {nikon_2-at-sony: 0.0389, one_of_our_most_popular_models-at-sony: 0.0318, canon_2-at-sony: 0.0177, let_me_retouch-at-sony: 0.0106}
    source: compiled
    evidence: [camera-shop-0-000001#6, camera-shop-0-000004#8, camera-shop-0-000008#4]
  - rule: IF customer how_autofocus THEN say equipped_with_many_autofocus_points-at-nikon
    support: 70
    probability: 0.2692
    alternatives: {equipped_with_many_autofocus_points-at-sony: 0.2615, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.2385, not_really_no-at-canon: 0.1731, equipped_with_many_autofocus_points-at-canon: 0.0192}
    source: compiled
    evidence: [camera-shop-0-000002#7, camera-shop-0-000004#4, camera-shop-0-000005#10]
  - rule: IF customer hi_2 THEN say how_can_i_help-at-middle
    support: 218
    probability: 0.8617
    alternatives: {help-at-middle: 0.0553, let-at-middle: 0.0119, sony_2-at-sony: 0.0119, time-at-nikon: 0.0119}
    source: compiled
    evidence: [camera-shop-0-000010#1, camera-shop-0-000013#1, camera-shop-0-000014#1]
  - rule: IF customer control_manually THEN say fully_manual_if_you_want-at-sony
    support: 73
    probability: 0.3067
    alternatives: {fully_manual_if_you_want-at-canon: 0.2899, no_not_fully_manual_if_you_want-at-nikon: 0.2311, not_really_no-at-nikon: 0.1471, fully_manual_if_you_want-at-nikon: 0.0168}
    source: compiled
    evidence: [camera-shop-0-000005#6, camera-shop-0-000005#14, camera-shop-0-000013#4]
  - rule: IF customer iso THEN say great_at_high_iso_which_makes_it_suitable-at-canon
    support: 63
    probability: 0.352
    alternatives: {no_it_is_not_great_at_high_iso-at-sony: 0.2179, no_it_is_not_great_at_high_iso-at-nikon: 0.1676, not_really_no-at-sony: 0.1453, not_really_no-at-nikon: 0.095}
    source: compiled
    evidence: [camera-shop-0-000012#5, camera-shop-0-000015#4, camera-shop-0-000016#18]
  - rule: IF customer artistic_modes THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 57
    probability: 0.3257
    alternatives: {no_it_is_not_full_of_artistic_modes-at-canon: 0.1771, full_of_artistic_modes_which_makes_it_great-at-sony: 0.1714, not_really_no-at-canon: 0.1486, not_really_no-at-nikon: 0.1257}
    source: compiled
    evidence: [camera-shop-0-000001#8, camera-shop-0-000007#34, camera-shop-0-000014#4]
  - rule: IF customer ll THEN say counter-at-nikon
    support: 161
    probability: 0.8994
    alternatives: {counter-at-sony: 0.0391, ring_you_up_at_the_counter-at-nikon: 0.0335, counter-at-canon: 0.0168, how_can_i_help-at-middle: 0.0112}
    source: compiled
    evidence: [camera-shop-0-000002#10, camera-shop-0-000021#12, camera-shop-0-000026#15]
  - rule: IF customer cheap THEN say quite_cheap-at-sony
    support: 43
    probability: 0.2792
    alternatives: {no_it_is_not_quite_cheap-at-canon: 0.2532, quite_cheap-at-nikon: 0.2338, not_really_no-at-canon: 0.1818, let-at-sony: 0.013}
    source: compiled
    evidence: [camera-shop-0-000021#11, camera-shop-0-000022#25, camera-shop-0-000025#11]
  - rule: IF customer purple THEN say available_in_purple-at-nikon
    support: 38
    probability: 0.2317
    alternatives: {no_it_is_not_available-at-canon: 0.2317, no_it_is_not_available-at-sony: 0.2012, not_really_no-at-sony: 0.1159, not_really_no-at-canon: 0.0793}
    source: compiled
    evidence: [camera-shop-0-000007#36, camera-shop-0-000008#5, camera-shop-0-000018#3]
  - rule: IF customer ll_canon THEN say counter-at-canon
    support: 141
    probability: 0.8868
    alternatives: {counter-at-nikon: 0.0377, counter-at-sony: 0.0252, ring_you_up_at_the_counter-at-canon: 0.0252, canon_2-at-canon: 0.0126}
    source: compiled
    evidence: [camera-shop-0-000008#9, camera-shop-0-000009#12, camera-shop-0-000034#4]
  - rule: IF customer weigh_a_lot_or_expensive THEN say not_really_no-at-sony
    support: 23
    probability: 0.1667
    alternatives: {not_really_no-at-nikon: 0.1594, expensive_side-at-canon: 0.0797, no_unfortunately_this_one_is_not-at-sony: 0.0797, no_it_is_not_on_the_expensive_side-at-nikon: 0.0725}
    source: compiled
    evidence: [camera-shop-0-000031#7, camera-shop-0-000040#4, camera-shop-0-000045#11]
  - rule: IF customer preset_modes THEN say no_not_full_of_preset_modes-at-canon
    support: 42
    probability: 0.2857
    alternatives: {one_is_full_of_preset_modes-at-nikon: 0.2245, one_is_full_of_preset_modes-at-sony: 0.2245, not_really_no-at-canon: 0.2041, one_is_full_of_preset_modes-at-canon: 0.0204}
    source: compiled
    evidence: [camera-shop-0-000001#5, camera-shop-0-000006#6, camera-shop-0-000007#20]
  - rule: IF customer look THEN say let_me_know-at-middle
    support: 105
    probability: 0.7095
    alternatives: {let_me_know-at-counter: 0.1554, how_can_i_help-at-middle: 0.027, not_really_no-at-nikon: 0.0203, thanks_2-at-canon: 0.0203}
    source: compiled
    evidence: [camera-shop-0-000009#2, camera-shop-0-000012#3, camera-shop-0-000016#2]
  - rule: IF customer modes THEN say one_is_full_of_preset_modes-at-nikon
    support: 51
    probability: 0.3592
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.3239, no_not_full_of_preset_modes-at-canon: 0.1761, not_really_no-at-canon: 0.1056, full_of_preset_modes_which_makes-at-sony: 0.0211}
    source: compiled
    evidence: [camera-shop-0-000022#23, camera-shop-0-000026#5, camera-shop-0-000049#6]
  - rule: IF customer buy THEN say counter-at-sony
    support: 128
    probability: 0.9143
    alternatives: {excellent_choice_let_s_go-at-sony: 0.0357, ring_you_up_at_the_counter-at-sony: 0.0214, counter-at-canon: 0.0143, counter-at-nikon: 0.0143}
    source: compiled
    evidence: [camera-shop-0-000006#11, camera-shop-0-000016#26, camera-shop-0-000051#9]
  - rule: IF customer no_idea_yet_or_not_sure THEN say let-at-middle
    support: 43
    probability: 0.3805
    alternatives: {let-at-nikon: 0.0796, let-at-canon: 0.0619, let-at-counter: 0.0531, canon_2-at-canon: 0.0354}
    source: compiled
    evidence: [camera-shop-0-000007#40, camera-shop-0-000067#2, camera-shop-0-000077#4]
  - rule: IF customer come_in_silver THEN say available_silver-at-nikon
    support: 45
    probability: 0.3543
    alternatives: {available_silver-at-sony: 0.315, no_not_available_in_silver-at-canon: 0.2283, not_really_no-at-canon: 0.0866, light_2-at-sony: 0.0157}
    source: compiled
    evidence: [camera-shop-0-000005#13, camera-shop-0-000007#8, camera-shop-0-000007#26]
  - rule: IF customer can_this_do_beauty_retouching THEN say no_not_equipped_with_glamour_retouch_effects-at-sony
    support: 28
    probability: 0.2393
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-canon: 0.2308, not_really_no-at-sony: 0.1709, equipped_with_glamour_retouch_effects-at-nikon: 0.1538, not_really_no-at-canon: 0.1538}
    source: compiled
    evidence: [camera-shop-0-000007#35, camera-shop-0-000026#10, camera-shop-0-000048#7]
  - rule: IF customer retouch_effects THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 46
    probability: 0.377
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-sony: 0.2295, no_not_equipped_with_glamour_retouch_effects-at-canon: 0.1967, not_really_no-at-canon: 0.1066, not_really_no-at-sony: 0.0902}
    source: compiled
    evidence: [camera-shop-0-000007#22, camera-shop-0-000007#29, camera-shop-0-000010#6]
  - rule: IF customer red THEN say available_in_red-at-nikon
    support: 28
    probability: 0.2478
    alternatives: {no_it_is_not_available_in_red-at-canon: 0.2389, no_it_is_not_available_in_red-at-sony: 0.2124, not_really_no-at-canon: 0.1327, not_really_no-at-sony: 0.1327}
    source: compiled
    evidence: [camera-shop-0-000007#32, camera-shop-0-000042#17, camera-shop-0-000049#17]
  - rule: IF customer camera_or_one THEN say not_really_no-at-nikon
    support: 44
    probability: 0.4272
    alternatives: {quite_heavy-at-canon: 0.0971, no_it_is_not_quite_heavy-at-nikon: 0.0874, no_it_is_not_a_dslr-at-nikon: 0.0583, no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.0583}
    source: compiled
    evidence: [camera-shop-0-000028#16, camera-shop-0-000048#5, camera-shop-0-000076#7]
  - rule: IF customer come_in_white THEN say no_not_available_in_white-at-nikon
    support: 33
    probability: 0.3028
    alternatives: {no_not_available_in_white-at-canon: 0.1835, available_in_white-at-sony: 0.156, not_really_no-at-canon: 0.156, not_really_no-at-nikon: 0.1193}
    source: compiled
    evidence: [camera-shop-0-000029#11, camera-shop-0-000045#14, camera-shop-0-000108#3]
  - rule: IF customer camera_in_black THEN say available-at-canon
    support: 34
    probability: 0.3579
    alternatives: {available-at-nikon: 0.3158, available-at-sony: 0.2, available_in_purple-at-nikon: 0.0316, manual_in_black-at-nikon: 0.0316}
    source: compiled
    evidence: [camera-shop-0-000007#12, camera-shop-0-000022#11, camera-shop-0-000022#16]
  - rule: IF customer full_frame THEN say full_frame_camera-at-canon
    support: 39
    probability: 0.4105
    alternatives: {no_not_a_full_frame_camera-at-nikon: 0.1895, no_not_a_full_frame_camera-at-sony: 0.1789, not_really_no-at-nikon: 0.1368, not_really_no-at-sony: 0.0842}
    source: compiled
    evidence: [camera-shop-0-000007#38, camera-shop-0-000039#6, camera-shop-0-000086#4]
  - rule: IF customer can_long_exposure THEN say able_to_do_long_exposures_one-at-canon
    support: 34
    probability: 0.3434
    alternatives: {able_to_do_long_exposures_one-at-sony: 0.2727, no_it_is_not_able_to_do_long_exposures-at-nikon: 0.2727, not_really_no-at-nikon: 0.0909, no_it_is_not_able_to_do_long_exposures-at-canon: 0.0202}
    source: compiled
    evidence: [camera-shop-0-000091#4, camera-shop-0-000094#7, camera-shop-0-000105#41]
  - rule: IF customer full_frame_sensor THEN say no_not_a_full_frame_camera-at-sony
    support: 29
    probability: 0.3494
    alternatives: {no_not_a_full_frame_camera-at-nikon: 0.2169, full_frame_camera-at-canon: 0.1687, not_really_no-at-sony: 0.1205, not_really_no-at-nikon: 0.1084}
    source: compiled
    evidence: [camera-shop-0-000029#4, camera-shop-0-000049#16, camera-shop-0-000114#7]
  - rule: IF customer come_in_pink THEN say available_in_pink-at-nikon
    support: 29
    probability: 0.3152
    alternatives: {no_it_is_not_available_in_pink-at-sony: 0.25, no_it_is_not_available_in_pink-at-canon: 0.2391, not_really_no-at-canon: 0.0978, not_really_no-at-sony: 0.0978}
    source: compiled
    evidence: [camera-shop-0-000007#21, camera-shop-0-000029#9, camera-shop-0-000088#4]
  - rule: IF customer how_heavy THEN say light_2-at-sony
    support: 34
    probability: 0.3864
    alternatives: {light_2-at-nikon: 0.3068, not_really_no-at-canon: 0.1591, no_not_very_light-at-canon: 0.125, quite_cheap-at-sony: 0.0227}
    source: compiled
    evidence: [camera-shop-0-000022#28, camera-shop-0-000052#15, camera-shop-0-000062#11]
  - rule: IF customer one_that_is_more_available THEN say want_the_nikon_it_is_available-at-nikon
    support: 48
    probability: 0.6234
    alternatives: {sony_it_is_available_in_white-at-sony: 0.1558, want_the_canon-at-canon: 0.0779, want_the_nikon_it_is_available-at-canon: 0.0649, sony_is_the_one-at-sony: 0.0519}
    source: compiled
    evidence: [camera-shop-0-000007#17, camera-shop-0-000011#9, camera-shop-0-000049#15]
  - rule: IF customer can_this_do_long_exposure THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 38
    probability: 0.4634
    alternatives: {able_to_do_long_exposures_one-at-sony: 0.2073, not_really_no-at-nikon: 0.1707, able_to_do_long_exposures_one-at-canon: 0.122, now-at-nikon: 0.0366}
    source: compiled
    evidence: [camera-shop-0-000028#9, camera-shop-0-000044#4, camera-shop-0-000058#9]
  - rule: IF customer mirrorless_cameras THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.2794
    alternatives: {no_it_is_not_a_mirrorless_camera-at-nikon: 0.2647, no_it_is_not_a_mirrorless_camera-at-canon: 0.2206, not_really_no-at-canon: 0.1765, not_really_no-at-nikon: 0.0588}
    source: compiled
    evidence: [camera-shop-0-000007#16, camera-shop-0-000016#14, camera-shop-0-000018#4]
  - rule: IF customer high_iso THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 28
    probability: 0.4118
    alternatives: {not_really_no-at-sony: 0.1618, great_at_high_iso_which_makes_it_suitable-at-canon: 0.1324, no_it_is_not_great_at_high_iso-at-nikon: 0.1324, not_really_no-at-nikon: 0.1324}
    source: compiled
    evidence: [camera-shop-0-000005#8, camera-shop-0-000007#7, camera-shop-0-000053#9]
  - rule: IF customer control_manually_on_the_canon THEN say fully_manual_if_you_want-at-canon
    support: 40
    probability: 0.7407
    alternatives: {fully_manual_if_you_want-at-sony: 0.2222, not_really_no-at-nikon: 0.037}
    source: compiled
    evidence: [camera-shop-0-000025#9, camera-shop-0-000027#2, camera-shop-0-000037#7]
  - rule: IF customer dslr_camera THEN say no_it_is_not_a_dslr-at-sony
    support: 17
    probability: 0.2881
    alternatives: {not_really_no-at-sony: 0.2712, dslr_one-at-canon: 0.1864, no_it_is_not_a_dslr-at-nikon: 0.1695, not_really_no-at-nikon: 0.0508}
    source: compiled
    evidence: [camera-shop-0-000007#31, camera-shop-0-000010#9, camera-shop-0-000052#13]
  - rule: IF customer art_filters THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 19
    probability: 0.3016
    alternatives: {full_of_artistic_modes_which_makes_it_great-at-sony: 0.2857, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1429, not_really_no-at-canon: 0.127, not_really_no-at-nikon: 0.0794}
    source: compiled
    evidence: [camera-shop-0-000079#4, camera-shop-0-000130#5, camera-shop-0-000144#23]
  - rule: IF customer one THEN say expensive_side-at-canon
    support: 27
    probability: 0.4219
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.1406, no_unfortunately_this_one_is_not-at-sony: 0.125, not_really_no-at-sony: 0.0938, no_it_is_not_on_the_expensive_side-at-sony: 0.0781}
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
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.2115, no_not_available_in_lots_of_colors-at-sony: 0.1538, not_really_no-at-canon: 0.1154, not_really_no-at-sony: 0.0962}
    source: compiled
    evidence: [camera-shop-0-000025#3, camera-shop-0-000042#7, camera-shop-0-000067#4]
  - rule: IF customer nikon_a_point_and_shoot THEN say point_and_shoot_camera-at-nikon
    support: 53
    probability: 0.9636
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0364}
    source: compiled
    evidence: [camera-shop-0-000007#24, camera-shop-0-000025#8, camera-shop-0-000054#5]
  - rule: IF customer modes_on_the_sony THEN say one_is_full_of_preset_modes-at-sony
    support: 47
    probability: 0.8545
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.0727, not_really_no-at-canon: 0.0364, one_is_full_of_preset_modes-at-nikon: 0.0364}
    source: compiled
    evidence: [camera-shop-0-000069#4, camera-shop-0-000082#7, camera-shop-0-000137#2]
  - rule: IF customer iso_on_this_canon THEN say great_at_high_iso_which_makes_it_suitable-at-canon
    support: 48
    probability: 0.96
    alternatives: {no_it_is_not_great_at_high_iso-at-sony: 0.04}
    source: compiled
    evidence: [camera-shop-0-000019#2, camera-shop-0-000039#3, camera-shop-0-000045#8]
  - rule: IF customer light THEN say no_not_very_light-at-canon
    support: 19
    probability: 0.4634
    alternatives: {not_really_no-at-canon: 0.2195, light_2-at-nikon: 0.1463, light_2-at-sony: 0.122, anything_else-at-canon: 0.0488}
    source: compiled
    evidence: [camera-shop-0-000002#5, camera-shop-0-000038#9, camera-shop-0-000061#3]
  - rule: IF customer can_long_exposure_canon THEN say able_to_do_long_exposures_one-at-canon
    support: 40
    probability: 0.8511
    alternatives: {able_to_do_long_exposures_one-at-sony: 0.0638, equipped-at-canon: 0.0426, no_it_is_not_able_to_do_long_exposures-at-nikon: 0.0426}
    source: compiled
    evidence: [camera-shop-0-000049#8, camera-shop-0-000102#6, camera-shop-0-000117#11]
  - rule: IF customer camera_do_bulb THEN say equipped-at-canon
    support: 21
    probability: 0.42
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.18, not_really_no-at-sony: 0.18, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.14, not_really_no-at-nikon: 0.08}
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
    alternatives: {canon_2-at-canon: 0.1765, sony_2-at-sony: 0.1471, how_can_i_help-at-middle: 0.0588, let_me_know-at-middle: 0.0588}
    source: compiled
    evidence: [camera-shop-0-000028#12, camera-shop-0-000075#7, camera-shop-0-000180#2]
  - rule: IF customer can_it_do_long_exposure THEN say able_to_do_long_exposures_one-at-sony
    support: 36
    probability: 0.878
    alternatives: {no_it_is_not_able_to_do_long_exposures-at-nikon: 0.0732, able_to_do_long_exposures_one-at-canon: 0.0488}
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
    alternatives: {not_really_no-at-sony: 0.3023, available_in_lots_of_colors-at-nikon: 0.2093, no_not_available_in_lots_of_colors-at-canon: 0.093, not_really_no-at-canon: 0.093}
    source: compiled
    evidence: [camera-shop-0-000048#6, camera-shop-0-000088#15, camera-shop-0-000105#14]
  - rule: IF customer come_in_pink_2 THEN say no_it_is_not_available_in_pink-at-sony
    support: 11
    probability: 0.3235
    alternatives: {not_really_no-at-canon: 0.1765, not_really_no-at-sony: 0.1471, available_in_pink-at-nikon: 0.1176, available_silver-at-sony: 0.0882}
    source: compiled
    evidence: [camera-shop-0-000013#6, camera-shop-0-000173#3, camera-shop-0-000195#3]
  - rule: IF customer weigh_a_lot THEN say quite_heavy-at-canon
    support: 19
    probability: 0.475
    alternatives: {not_really_no-at-sony: 0.2, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.175, no_it_is_not_quite_heavy-at-sony: 0.1, not_suitable_in_white-at-canon: 0.05}
    source: compiled
    evidence: [camera-shop-0-000004#7, camera-shop-0-000007#6, camera-shop-0-000014#8]
  - rule: IF customer one_of_those_mirrorless_cameras THEN say mirrorless_camera-at-sony
    support: 17
    probability: 0.4722
    alternatives: {not_really_no-at-nikon: 0.3056, no_it_is_not_a_mirrorless_camera-at-nikon: 0.1389, not_really_no-at-canon: 0.0833}
    source: compiled
    evidence: [camera-shop-0-000006#10, camera-shop-0-000009#8, camera-shop-0-000022#12]
  - rule: IF customer nikon_retouching THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 37
    probability: 0.9487
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-nikon: 0.0513}
    source: compiled
    evidence: [camera-shop-0-000056#7, camera-shop-0-000197#12, camera-shop-0-000199#4]
  - rule: IF customer how_autofocus_on_the_nikon THEN say equipped_with_many_autofocus_points-at-nikon
    support: 40
    probability: 0.9524
    alternatives: {equipped_with_many_autofocus_points-at-sony: 0.0476}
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
    alternatives: {quite_cheap-at-nikon: 0.2308, anything_else-at-nikon: 0.1538, how_can_i_help-at-middle: 0.1538, not_suitable_in_white-at-nikon: 0.1538}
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
    alternatives: {anything_else-at-sony: 0.1304, help-at-middle: 0.1304, anything_else-at-nikon: 0.087}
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
    alternatives: {no_not_available_in_white-at-canon: 0.2222, not_really_no-at-canon: 0.2222, no_not_available_in_white-at-nikon: 0.1111, not_really_no-at-nikon: 0.1111}
    source: compiled
    evidence: [camera-shop-0-000076#8, camera-shop-0-000342#12, camera-shop-0-000362#14]
  - rule: IF customer bulb_mode THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.2857
    alternatives: {not_really_no-at-sony: 0.2143, equipped-at-canon: 0.1786, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1786, not_really_no-at-nikon: 0.1429}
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
    alternatives: {not_really_no-at-nikon: 0.2, mirrorless_camera-at-sony: 0.1333, no_it_is_not_a_mirrorless_camera-at-canon: 0.1333, not_really_no-at-sony: 0.1333}
    source: compiled
    evidence: [camera-shop-0-000038#5, camera-shop-0-000082#8, camera-shop-0-000138#1]
  - rule: IF customer sony_light THEN say light_2-at-sony
    support: 24
    probability: 0.9231
    alternatives: {time-at-sony: 0.0769}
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
    alternatives: {available_in_red-at-nikon: 0.2273, available-at-canon: 0.1818, available-at-nikon: 0.1364, no_it_is_not_available_in_red-at-canon: 0.1364}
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
    alternatives: {not_really_no-at-canon: 0.2609, one_is_full_of_preset_modes-at-nikon: 0.2174, no_not_full_of_preset_modes-at-canon: 0.087}
    source: compiled
    evidence: [camera-shop-0-000105#12, camera-shop-0-000130#13, camera-shop-0-000144#8]
  - rule: IF customer can_that_one_do_long_exposure THEN say able_to_do_long_exposures_one-at-sony
    support: 12
    probability: 0.5714
    alternatives: {able_to_do_long_exposures_one-at-canon: 0.3333, no_it_is_not_able_to_do_long_exposures-at-nikon: 0.0952}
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
    alternatives: {not_really_no-at-canon: 0.2273, one_is_full_of_preset_modes-at-sony: 0.0909}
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
    alternatives: {anything_else-at-nikon: 0.25, thanks_2-at-canon: 0.15, what-at-sony: 0.15, anything_else-at-sony: 0.1}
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
    alternatives: {full_frame_camera-at-canon: 0.125, how_can_i_help-at-middle: 0.125, no_not_very_light-at-canon: 0.125, not_really_no-at-sony: 0.125}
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
    alternatives: {what-at-middle: 0.027, what_kind_of_photos_do_you_like_to_take-at-middle: 0.0086, one_is_full_of_preset_modes-at-sony: 0.0066, what-at-counter: 0.0064}
    source: compiled
    evidence: [camera-shop-0-000000#0, camera-shop-0-000000#10, camera-shop-0-000001#0]
  - rule: IF unknown THEN say let-at-middle
    support: 78
    probability: 0.0513
    alternatives: {how_can_i_help-at-middle: 0.0421, not_really_no-at-nikon: 0.0388, not_really_no-at-canon: 0.0322, nikon_the_sony_and_the_canon-at-middle: 0.0303}
    source: compiled
    evidence: [camera-shop-0-000000#5, camera-shop-0-000007#5, camera-shop-0-000007#10]
  # topic closing
  - rule: IF customer family_pictures, topic closing THEN say let-at-middle
    support: 685
    probability: 0.3668
    alternatives: {let-at-counter: 0.1012, counter-at-sony: 0.2256, thanks_2-at-sony: 0.2017, time-at-sony: 0.1046}
    source: compiled
    evidence: [camera-shop-0-000039#9, camera-shop-0-000047#5, camera-shop-0-000101#11]
  - rule: IF customer thank, topic closing THEN say thanks_2-at-sony
    support: 1125
    probability: 0.6496
    alternatives: {think_for_stopping-at-sony: 0.332, time-at-sony: 0.0024, counter-at-sony: 0.0019}
    source: compiled
    evidence: [camera-shop-0-000004#11, camera-shop-0-000010#15, camera-shop-0-000012#8]
  - rule: IF customer think_about, topic closing THEN say time-at-sony
    support: 720
    probability: 0.9247
    alternatives: {counter-at-sony: 0.059, thanks_2-at-sony: 0.0107, think_for_stopping-at-sony: 0.0055}
    source: compiled
    evidence: [camera-shop-0-000000#8, camera-shop-0-000010#14, camera-shop-0-000012#7]
  - rule: IF customer huh_or_see, topic closing THEN say anything_else-at-canon
    support: 200
    probability: 0.229
    alternatives: {anything_else-at-sony: 0.2095, anything_else-at-nikon: 0.205, counter-at-sony: 0.1841, thanks_2-at-sony: 0.1724}
    source: compiled
    evidence: [camera-shop-0-000304#4, camera-shop-0-000336#8, camera-shop-0-000458#8]
  - rule: IF customer camera, topic closing THEN say nikon_the_sony_and_the_canon-at-middle
    support: 376
    probability: 0.3953
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.1199, time-at-sony: 0.2774, thanks_2-at-sony: 0.138, think_for_stopping-at-sony: 0.0695}
    source: compiled
    evidence: [camera-shop-0-001851#6]
  - rule: IF customer good_afternoon, topic closing THEN say how_can_i_help-at-middle
    support: 407
    probability: 0.4806
    alternatives: {counter-at-sony: 0.1589, time-at-sony: 0.1529, thanks_2-at-sony: 0.1374, think_for_stopping-at-sony: 0.0702}
    source: compiled
    evidence: [camera-shop-0-000202#13, camera-shop-0-000799#8, camera-shop-0-001516#11]
  - rule: IF customer hi, topic closing THEN say how_can_i_help-at-middle
    support: 407
    probability: 0.4923
    alternatives: {thanks_2-at-sony: 0.2461, think_for_stopping-at-sony: 0.1264, time-at-sony: 0.0817, counter-at-sony: 0.0535}
    source: compiled
    evidence: [camera-shop-0-000000#1, camera-shop-0-000001#1, camera-shop-0-000003#1]
  - rule: IF customer thank_much_or_excuse_or_help, topic closing THEN say thanks_2-at-sony
    support: 40
    probability: 0.4076
    alternatives: {time-at-sony: 0.2552, think_for_stopping-at-sony: 0.2083, counter-at-sony: 0.1163}
    source: compiled
    evidence: [camera-shop-0-000244#12, camera-shop-0-000247#15, camera-shop-0-000393#7]
  - rule: IF customer about, topic closing THEN say canon_2-at-canon
    support: 287
    probability: 0.4701
    alternatives: {counter-at-sony: 0.244, time-at-sony: 0.1766, thanks_2-at-sony: 0.0724, think_for_stopping-at-sony: 0.0369}
    source: compiled
    evidence: [camera-shop-0-000000#3, camera-shop-0-000028#15, camera-shop-0-000029#2]
  - rule: IF customer about_the_nikon, topic closing THEN say nikon_2-at-nikon
    support: 280
    probability: 0.4642
    alternatives: {time-at-sony: 0.2492, counter-at-sony: 0.2186, thanks_2-at-sony: 0.045, think_for_stopping-at-sony: 0.0229}
    source: compiled
    evidence: [camera-shop-0-000003#3, camera-shop-0-000006#4, camera-shop-0-000017#1]
  - rule: IF customer point_and_shoot, topic closing THEN say point_and_shoot_camera-at-nikon
    support: 73
    probability: 0.2462
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-sony: 0.2361, no_it_is_not_a_point_and_shoot_camera-at-canon: 0.1653, not_really_no-at-sony: 0.1416, time-at-sony: 0.2109}
    source: compiled
    evidence: [camera-shop-0-000002#8, camera-shop-0-000007#9, camera-shop-0-000007#14]
  - rule: IF customer about_the_sony, topic closing THEN say sony_2-at-sony
    support: 249
    probability: 0.4696
    alternatives: {counter-at-sony: 0.2665, time-at-sony: 0.1875, thanks_2-at-sony: 0.0506, think_for_stopping-at-sony: 0.0258}
    source: compiled
    evidence: [camera-shop-0-000245#4, camera-shop-0-000670#6, camera-shop-0-001135#6]
  - rule: IF customer how_autofocus, topic closing THEN say equipped_with_many_autofocus_points-at-nikon
    support: 70
    probability: 0.2331
    alternatives: {equipped_with_many_autofocus_points-at-sony: 0.2264, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.2065, not_really_no-at-canon: 0.1499, time-at-sony: 0.184}
    source: compiled
    evidence: [camera-shop-0-000519#10]
  - rule: IF customer hi_2, topic closing THEN say how_can_i_help-at-middle
    support: 218
    probability: 0.4637
    alternatives: {time-at-sony: 0.4575, counter-at-sony: 0.0657, thanks_2-at-sony: 0.0087, think_for_stopping-at-sony: 0.0044}
    source: compiled
    evidence: [camera-shop-0-000027#9]
  - rule: IF customer control_manually, topic closing THEN say fully_manual_if_you_want-at-sony
    support: 73
    probability: 0.2997
    alternatives: {fully_manual_if_you_want-at-canon: 0.2833, no_not_fully_manual_if_you_want-at-nikon: 0.2258, not_really_no-at-nikon: 0.1437, thanks_2-at-sony: 0.0474}
    source: compiled
    evidence: [camera-shop-0-000005#6, camera-shop-0-000005#14, camera-shop-0-000013#4]
  - rule: IF customer iso, topic closing THEN say great_at_high_iso_which_makes_it_suitable-at-canon
    support: 63
    probability: 0.3218
    alternatives: {no_it_is_not_great_at_high_iso-at-sony: 0.1992, no_it_is_not_great_at_high_iso-at-nikon: 0.1532, not_really_no-at-sony: 0.1328, thanks_2-at-sony: 0.193}
    source: compiled
    evidence: [camera-shop-0-001865#5]
  - rule: IF customer artistic_modes, topic closing THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 57
    probability: 0.3257
    alternatives: {no_it_is_not_full_of_artistic_modes-at-canon: 0.1771, full_of_artistic_modes_which_makes_it_great-at-sony: 0.1714, not_really_no-at-canon: 0.1486, time-at-sony: 0.1403}
    source: compiled
    evidence: [camera-shop-0-000001#8, camera-shop-0-000007#34, camera-shop-0-000014#4]
  - rule: IF customer ll, topic closing THEN say counter-at-sony
    support: 168
    probability: 0.9074
    alternatives: {time-at-sony: 0.078, thanks_2-at-sony: 0.0097, think_for_stopping-at-sony: 0.0049}
    source: compiled
    evidence: [camera-shop-0-000408#28, camera-shop-0-000541#13, camera-shop-0-000955#11]
  - rule: IF customer cheap, topic closing THEN say quite_cheap-at-sony
    support: 43
    probability: 0.2278
    alternatives: {no_it_is_not_quite_cheap-at-canon: 0.2066, quite_cheap-at-nikon: 0.1907, not_really_no-at-canon: 0.1483, thanks_2-at-sony: 0.2266}
    source: compiled
    evidence: [camera-shop-0-000053#13]
  - rule: IF customer purple, topic closing THEN say available_in_purple-at-nikon
    support: 38
    probability: 0.2317
    alternatives: {no_it_is_not_available-at-canon: 0.2317, no_it_is_not_available-at-sony: 0.2012, not_really_no-at-sony: 0.1159, counter-at-sony: 0.1062}
    source: compiled
    evidence: [camera-shop-0-001048#4]
  - rule: IF customer ll_canon, topic closing THEN say counter-at-sony
    support: 144
    probability: 0.9011
    alternatives: {time-at-sony: 0.0766, thanks_2-at-sony: 0.0148, think_for_stopping-at-sony: 0.0075}
    source: compiled
    evidence: [camera-shop-0-001054#8, camera-shop-0-001172#4, camera-shop-0-001278#10]
  - rule: IF customer weigh_a_lot_or_expensive, topic closing THEN say counter-at-sony
    support: 6
    probability: 0.3217
    alternatives: {time-at-sony: 0.2824, thanks_2-at-sony: 0.262, think_for_stopping-at-sony: 0.1339}
    source: compiled
    evidence: [camera-shop-0-000494#5, camera-shop-0-000710#9, camera-shop-0-000764#8]
  - rule: IF customer preset_modes, topic closing THEN say no_not_full_of_preset_modes-at-canon
    support: 42
    probability: 0.2483
    alternatives: {one_is_full_of_preset_modes-at-nikon: 0.1951, one_is_full_of_preset_modes-at-sony: 0.1951, not_really_no-at-canon: 0.1774, think_for_stopping-at-sony: 0.1842}
    source: compiled
    evidence: [camera-shop-0-000566#5, camera-shop-0-001580#15, camera-shop-0-001789#9]
  - rule: IF customer look, topic closing THEN say let_me_know-at-middle
    support: 105
    probability: 0.386
    alternatives: {let_me_know-at-counter: 0.0845, thanks_2-at-sony: 0.3447, think_for_stopping-at-sony: 0.1762, counter-at-sony: 0.0086}
    source: compiled
    evidence: [camera-shop-0-001428#9, camera-shop-0-001668#11]
  - rule: IF customer modes, topic closing THEN say one_is_full_of_preset_modes-at-nikon
    support: 51
    probability: 0.276
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.2489, no_not_full_of_preset_modes-at-canon: 0.1353, not_really_no-at-canon: 0.0811, thanks_2-at-sony: 0.2587}
    source: compiled
    evidence: [camera-shop-0-001048#6, camera-shop-0-001646#12]
  - rule: IF customer buy, topic closing THEN say counter-at-sony
    support: 137
    probability: 0.9197
    alternatives: {time-at-sony: 0.0714, thanks_2-at-sony: 0.0059, think_for_stopping-at-sony: 0.003}
    source: compiled
    evidence: [camera-shop-0-000006#11, camera-shop-0-000051#9, camera-shop-0-000060#14]
  - rule: IF customer no_idea_yet_or_not_sure, topic closing THEN say thanks_2-at-sony
    support: 7
    probability: 0.3665
    alternatives: {counter-at-sony: 0.2548, time-at-sony: 0.1917, think_for_stopping-at-sony: 0.1871}
    source: compiled
    evidence: [camera-shop-0-000329#7, camera-shop-0-000458#9, camera-shop-0-000466#18]
  - rule: IF customer come_in_silver, topic closing THEN say available_silver-at-nikon
    support: 45
    probability: 0.2372
    alternatives: {available_silver-at-sony: 0.2109, no_not_available_in_silver-at-canon: 0.1528, counter-at-sony: 0.2168, thanks_2-at-sony: 0.1824}
    source: compiled
    evidence: [camera-shop-0-000005#13, camera-shop-0-000007#8, camera-shop-0-000007#26]
  - rule: IF customer can_this_do_beauty_retouching, topic closing THEN say no_not_equipped_with_glamour_retouch_effects-at-sony
    support: 28
    probability: 0.2371
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-canon: 0.2287, not_really_no-at-sony: 0.1694, equipped_with_glamour_retouch_effects-at-nikon: 0.1524, think_for_stopping-at-sony: 0.2124}
    source: compiled
    evidence: [camera-shop-0-000549#7]
  - rule: IF customer retouch_effects, topic closing THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 46
    probability: 0.3344
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-sony: 0.2036, no_not_equipped_with_glamour_retouch_effects-at-canon: 0.1745, not_really_no-at-canon: 0.0946, time-at-sony: 0.193}
    source: compiled
    evidence: [camera-shop-0-001174#5, camera-shop-0-001901#15]
  - rule: IF customer red, topic closing THEN say available_in_red-at-nikon
    support: 28
    probability: 0.2464
    alternatives: {no_it_is_not_available_in_red-at-canon: 0.2375, no_it_is_not_available_in_red-at-sony: 0.2112, not_really_no-at-canon: 0.1319, thanks_2-at-sony: 0.1729}
    source: compiled
    evidence: [camera-shop-0-000007#32, camera-shop-0-000042#17, camera-shop-0-000049#17]
  - rule: IF customer camera_or_one, topic closing THEN say not_really_no-at-nikon
    support: 44
    probability: 0.4272
    alternatives: {time-at-sony: 0.1412, thanks_2-at-sony: 0.0512, think_for_stopping-at-sony: 0.026}
    source: compiled
    evidence: [camera-shop-0-000028#16, camera-shop-0-000048#5, camera-shop-0-000076#7]
  - rule: IF customer come_in_white, topic closing THEN say no_not_available_in_white-at-nikon
    support: 33
    probability: 0.3028
    alternatives: {no_not_available_in_white-at-canon: 0.1835, available_in_white-at-sony: 0.156, not_really_no-at-canon: 0.156, thanks_2-at-sony: 0.1251}
    source: compiled
    evidence: [camera-shop-0-000029#11, camera-shop-0-000045#14, camera-shop-0-000108#3]
  - rule: IF customer camera_in_black, topic closing THEN say available-at-canon
    support: 34
    probability: 0.2856
    alternatives: {available-at-nikon: 0.252, available-at-sony: 0.1596, think_for_stopping-at-sony: 0.2155, counter-at-sony: 0.0874}
    source: compiled
    evidence: [camera-shop-0-000934#7]
  - rule: IF customer full_frame, topic closing THEN say full_frame_camera-at-canon
    support: 39
    probability: 0.3633
    alternatives: {no_not_a_full_frame_camera-at-nikon: 0.1677, no_not_a_full_frame_camera-at-sony: 0.1583, not_really_no-at-nikon: 0.1211, think_for_stopping-at-sony: 0.1897}
    source: compiled
    evidence: [camera-shop-0-000007#38, camera-shop-0-000039#6, camera-shop-0-000086#4]
  - rule: IF customer can_long_exposure, topic closing THEN say able_to_do_long_exposures_one-at-canon
    support: 34
    probability: 0.3423
    alternatives: {able_to_do_long_exposures_one-at-sony: 0.2719, no_it_is_not_able_to_do_long_exposures-at-nikon: 0.2719, time-at-sony: 0.0728, thanks_2-at-sony: 0.0411}
    source: compiled
    evidence: [camera-shop-0-000091#4, camera-shop-0-000094#7, camera-shop-0-000105#41]
  - rule: IF customer full_frame_sensor, topic closing THEN say no_not_a_full_frame_camera-at-sony
    support: 29
    probability: 0.318
    alternatives: {no_not_a_full_frame_camera-at-nikon: 0.1974, full_frame_camera-at-canon: 0.1535, not_really_no-at-sony: 0.1097, think_for_stopping-at-sony: 0.2213}
    source: compiled
    evidence: [camera-shop-0-000029#4, camera-shop-0-000049#16, camera-shop-0-000114#7]
  - rule: IF customer come_in_pink, topic closing THEN say available_in_pink-at-nikon
    support: 29
    probability: 0.2633
    alternatives: {no_it_is_not_available_in_pink-at-sony: 0.2088, no_it_is_not_available_in_pink-at-canon: 0.1997, think_for_stopping-at-sony: 0.2145, counter-at-sony: 0.1136}
    source: compiled
    evidence: [camera-shop-0-000007#21, camera-shop-0-000029#9, camera-shop-0-000088#4]
  - rule: IF customer how_heavy, topic closing THEN say light_2-at-sony
    support: 34
    probability: 0.3358
    alternatives: {light_2-at-nikon: 0.2666, not_really_no-at-canon: 0.1383, no_not_very_light-at-canon: 0.1086, time-at-sony: 0.1506}
    source: compiled
    evidence: [camera-shop-0-000022#28, camera-shop-0-000052#15, camera-shop-0-000062#11]
  - rule: IF customer one_that_is_more_available, topic closing THEN say want_the_nikon_it_is_available-at-nikon
    support: 48
    probability: 0.359
    alternatives: {sony_it_is_available_in_white-at-sony: 0.0897, thanks_2-at-sony: 0.3479, think_for_stopping-at-sony: 0.1775, counter-at-sony: 0.026}
    source: compiled
    evidence: [camera-shop-0-000007#17, camera-shop-0-000011#9, camera-shop-0-000049#15]
  - rule: IF customer can_this_do_long_exposure, topic closing THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 38
    probability: 0.3275
    alternatives: {able_to_do_long_exposures_one-at-sony: 0.1465, not_really_no-at-nikon: 0.1206, able_to_do_long_exposures_one-at-canon: 0.0862, thanks_2-at-sony: 0.3191}
    source: compiled
    evidence: [camera-shop-0-000457#8]
  - rule: IF customer mirrorless_cameras, topic closing THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.2556
    alternatives: {no_it_is_not_a_mirrorless_camera-at-nikon: 0.2421, no_it_is_not_a_mirrorless_camera-at-canon: 0.2018, not_really_no-at-canon: 0.1614, think_for_stopping-at-sony: 0.1391}
    source: compiled
    evidence: [camera-shop-0-000007#16, camera-shop-0-000016#14, camera-shop-0-000018#4]
  - rule: IF customer high_iso, topic closing THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 28
    probability: 0.3845
    alternatives: {not_really_no-at-sony: 0.1511, great_at_high_iso_which_makes_it_suitable-at-canon: 0.1236, no_it_is_not_great_at_high_iso-at-nikon: 0.1236, time-at-sony: 0.2172}
    source: compiled
    evidence: [camera-shop-0-000005#8, camera-shop-0-000007#7, camera-shop-0-000053#9]
  - rule: IF customer control_manually_on_the_canon, topic closing THEN say fully_manual_if_you_want-at-canon
    support: 40
    probability: 0.3844
    alternatives: {fully_manual_if_you_want-at-sony: 0.1153, thanks_2-at-sony: 0.2953, think_for_stopping-at-sony: 0.151, counter-at-sony: 0.054}
    source: compiled
    evidence: [camera-shop-0-000025#9, camera-shop-0-000027#2, camera-shop-0-000037#7]
  - rule: IF customer dslr_camera, topic closing THEN say no_it_is_not_a_dslr-at-sony
    support: 17
    probability: 0.2536
    alternatives: {not_really_no-at-sony: 0.2388, dslr_one-at-canon: 0.1641, no_it_is_not_a_dslr-at-nikon: 0.1492, counter-at-sony: 0.1942}
    source: compiled
    evidence: [camera-shop-0-000102#8]
  - rule: IF customer art_filters, topic closing THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 19
    probability: 0.274
    alternatives: {full_of_artistic_modes_which_makes_it_great-at-sony: 0.2595, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1298, not_really_no-at-canon: 0.1154, think_for_stopping-at-sony: 0.2214}
    source: compiled
    evidence: [camera-shop-0-001815#4]
  - rule: IF customer one, topic closing THEN say expensive_side-at-canon
    support: 27
    probability: 0.4104
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.1368, no_unfortunately_this_one_is_not-at-sony: 0.1216, counter-at-sony: 0.3108, thanks_2-at-sony: 0.0205}
    source: compiled
    evidence: [camera-shop-0-000723#9]
  - rule: IF customer modes_on_the_nikon, topic closing THEN say one_is_full_of_preset_modes-at-nikon
    support: 57
    probability: 0.5053
    alternatives: {counter-at-sony: 0.3934, time-at-sony: 0.0581, thanks_2-at-sony: 0.0287, think_for_stopping-at-sony: 0.0145}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer come_in_different_colors, topic closing THEN say available_in_lots_of_colors-at-nikon
    support: 22
    probability: 0.3294
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.1647, no_not_available_in_lots_of_colors-at-sony: 0.1197, not_really_no-at-canon: 0.0898, time-at-sony: 0.2963}
    source: compiled
    evidence: [camera-shop-0-000025#3, camera-shop-0-000042#7, camera-shop-0-000067#4]
  - rule: IF customer nikon_a_point_and_shoot, topic closing THEN say point_and_shoot_camera-at-nikon
    support: 53
    probability: 0.4962
    alternatives: {counter-at-sony: 0.3906, time-at-sony: 0.079, thanks_2-at-sony: 0.0227, think_for_stopping-at-sony: 0.0115}
    source: compiled
    evidence: [camera-shop-0-000007#24, camera-shop-0-000025#8, camera-shop-0-000054#5]
  - rule: IF customer modes_on_the_sony, topic closing THEN say one_is_full_of_preset_modes-at-sony
    support: 47
    probability: 0.468
    alternatives: {counter-at-sony: 0.3906, time-at-sony: 0.0704, thanks_2-at-sony: 0.0472, think_for_stopping-at-sony: 0.0239}
    source: compiled
    evidence: [camera-shop-0-000069#4, camera-shop-0-000082#7, camera-shop-0-000137#2]
  - rule: IF customer iso_on_this_canon, topic closing THEN say great_at_high_iso_which_makes_it_suitable-at-canon
    support: 48
    probability: 0.4987
    alternatives: {counter-at-sony: 0.3941, time-at-sony: 0.0474, thanks_2-at-sony: 0.0397, think_for_stopping-at-sony: 0.0201}
    source: compiled
    evidence: [camera-shop-0-000019#2, camera-shop-0-000039#3, camera-shop-0-000045#8]
  - rule: IF customer light, topic closing THEN say no_not_very_light-at-canon
    support: 19
    probability: 0.4256
    alternatives: {not_really_no-at-canon: 0.2016, light_2-at-nikon: 0.1344, light_2-at-sony: 0.1121, time-at-sony: 0.1263}
    source: compiled
    evidence: [camera-shop-0-000355#8]
  - rule: IF customer can_long_exposure_canon, topic closing THEN say able_to_do_long_exposures_one-at-canon
    support: 40
    probability: 0.4632
    alternatives: {counter-at-sony: 0.3872, thanks_2-at-sony: 0.074, time-at-sony: 0.0382, think_for_stopping-at-sony: 0.0374}
    source: compiled
    evidence: [camera-shop-0-000049#8, camera-shop-0-000102#6, camera-shop-0-000117#11]
  - rule: IF customer camera_do_bulb, topic closing THEN say equipped-at-canon
    support: 21
    probability: 0.3886
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1665, not_really_no-at-sony: 0.1665, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.1295, time-at-sony: 0.1488}
    source: compiled
    evidence: [camera-shop-0-000011#4, camera-shop-0-000144#26, camera-shop-0-000177#12]
  - rule: IF customer iso_on_the_nikon, topic closing THEN say no_it_is_not_great_at_high_iso-at-nikon
    support: 39
    probability: 0.3885
    alternatives: {not_really_no-at-nikon: 0.1195, counter-at-sony: 0.2959, time-at-sony: 0.1823, thanks_2-at-sony: 0.0138}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer tell_me_about, topic closing THEN say nikon_2-at-nikon
    support: 17
    probability: 0.4401
    alternatives: {canon_2-at-canon: 0.1553, sony_2-at-sony: 0.1295, counter-at-sony: 0.1764, thanks_2-at-sony: 0.0987}
    source: compiled
    evidence: [camera-shop-0-000028#12, camera-shop-0-000075#7, camera-shop-0-000180#2]
  - rule: IF customer can_it_do_long_exposure, topic closing THEN say able_to_do_long_exposures_one-at-sony
    support: 36
    probability: 0.471
    alternatives: {counter-at-sony: 0.4258, time-at-sony: 0.0602, thanks_2-at-sony: 0.0285, think_for_stopping-at-sony: 0.0145}
    source: compiled
    evidence: [camera-shop-0-000002#4, camera-shop-0-000005#3, camera-shop-0-000097#5]
  - rule: IF customer what_colors_come, topic closing THEN say not_really_no-at-canon
    support: 17
    probability: 0.3155
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.297, no_not_available_in_lots_of_colors-at-sony: 0.1299, time-at-sony: 0.1718, thanks_2-at-sony: 0.0858}
    source: compiled
    evidence: [camera-shop-0-000010#11, camera-shop-0-000027#4, camera-shop-0-000094#13]
  - rule: IF customer what_colors_does_this_come, topic closing THEN say no_not_available_in_lots_of_colors-at-sony
    support: 13
    probability: 0.2398
    alternatives: {not_really_no-at-sony: 0.2398, available_in_lots_of_colors-at-nikon: 0.1661, counter-at-sony: 0.1979, think_for_stopping-at-sony: 0.1564}
    source: compiled
    evidence: [camera-shop-0-000048#6, camera-shop-0-000088#15, camera-shop-0-000105#14]
  - rule: IF customer come_in_pink_2, topic closing THEN say no_it_is_not_available_in_pink-at-sony
    support: 11
    probability: 0.3235
    alternatives: {not_really_no-at-canon: 0.1765, not_really_no-at-sony: 0.1471, available_in_pink-at-nikon: 0.1176, think_for_stopping-at-sony: 0.1942}
    source: compiled
    evidence: [camera-shop-0-001252#22]
  - rule: IF customer weigh_a_lot, topic closing THEN say quite_heavy-at-canon
    support: 19
    probability: 0.4211
    alternatives: {not_really_no-at-sony: 0.1773, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.1551, no_it_is_not_quite_heavy-at-sony: 0.0886, time-at-sony: 0.1579}
    source: compiled
    evidence: [camera-shop-0-000004#7, camera-shop-0-000007#6, camera-shop-0-000014#8]
  - rule: IF customer one_of_those_mirrorless_cameras, topic closing THEN say mirrorless_camera-at-sony
    support: 17
    probability: 0.3563
    alternatives: {not_really_no-at-nikon: 0.2306, no_it_is_not_a_mirrorless_camera-at-nikon: 0.1048, think_for_stopping-at-sony: 0.1922, counter-at-sony: 0.1161}
    source: compiled
    evidence: [camera-shop-0-000006#10, camera-shop-0-000009#8, camera-shop-0-000022#12]
  - rule: IF customer nikon_retouching, topic closing THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 37
    probability: 0.5164
    alternatives: {counter-at-sony: 0.3584, time-at-sony: 0.0567, thanks_2-at-sony: 0.0454, think_for_stopping-at-sony: 0.0231}
    source: compiled
    evidence: [camera-shop-0-000056#7, camera-shop-0-000197#12, camera-shop-0-000199#4]
  - rule: IF customer how_autofocus_on_the_nikon, topic closing THEN say equipped_with_many_autofocus_points-at-nikon
    support: 40
    probability: 0.5262
    alternatives: {counter-at-sony: 0.3665, time-at-sony: 0.0559, thanks_2-at-sony: 0.0341, think_for_stopping-at-sony: 0.0173}
    source: compiled
    evidence: [camera-shop-0-000000#4, camera-shop-0-000115#4, camera-shop-0-000118#3]
  - rule: IF customer tell_me_about_2, topic closing THEN say sony_2-at-sony
    support: 15
    probability: 0.4101
    alternatives: {canon_2-at-canon: 0.1914, nikon_2-at-nikon: 0.1641, time-at-sony: 0.2213, thanks_2-at-sony: 0.0132}
    source: compiled
    evidence: [camera-shop-0-001798#9]
  - rule: IF customer art_filters_on_the_canon, topic closing THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 30
    probability: 0.4349
    alternatives: {not_really_no-at-canon: 0.087, counter-at-sony: 0.3603, time-at-sony: 0.0703, thanks_2-at-sony: 0.0475}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer nikon, topic closing THEN say quite_cheap-at-nikon
    support: 26
    probability: 0.5057
    alternatives: {thanks_2-at-sony: 0.3002, think_for_stopping-at-sony: 0.1532, counter-at-sony: 0.0357, time-at-sony: 0.0052}
    source: compiled
    evidence: [camera-shop-0-000081#3, camera-shop-0-000136#3, camera-shop-0-000158#4]
  - rule: IF customer version_or_shoot_afternoon, topic closing THEN say how_can_i_help-at-middle
    support: 15
    probability: 0.3925
    alternatives: {anything_else-at-sony: 0.0785, help-at-middle: 0.0785, thanks_2-at-sony: 0.2304, time-at-sony: 0.2202}
    source: compiled
    evidence: [camera-shop-0-000519#29]
  - rule: IF customer full_frame_canon, topic closing THEN say full_frame_camera-at-canon
    support: 32
    probability: 0.522
    alternatives: {counter-at-sony: 0.2481, thanks_2-at-sony: 0.1338, think_for_stopping-at-sony: 0.0698, time-at-sony: 0.0262}
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer sony, topic closing THEN say quite_cheap-at-sony
    support: 32
    probability: 0.5086
    alternatives: {counter-at-sony: 0.1814, thanks_2-at-sony: 0.1699, think_for_stopping-at-sony: 0.0857, time-at-sony: 0.0544}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_point_and_shoot, topic closing THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 25
    probability: 0.376
    alternatives: {not_really_no-at-canon: 0.1504, counter-at-sony: 0.3284, time-at-sony: 0.0852, thanks_2-at-sony: 0.06}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer white_version, topic closing THEN say available_in_white-at-sony
    support: 6
    probability: 0.3171
    alternatives: {no_not_available_in_white-at-canon: 0.2114, not_really_no-at-canon: 0.2114, no_not_available_in_white-at-nikon: 0.1057, time-at-sony: 0.1543}
    source: compiled
    evidence: [camera-shop-0-000076#8, camera-shop-0-000342#12, camera-shop-0-000362#14]
  - rule: IF customer bulb_mode, topic closing THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.2857
    alternatives: {not_really_no-at-sony: 0.2143, equipped-at-canon: 0.1786, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1786, time-at-sony: 0.0926}
    source: compiled
    evidence: [camera-shop-0-000260#8]
  - rule: IF customer heavy_is_the_nikon, topic closing THEN say light_2-at-nikon
    support: 25
    probability: 0.5057
    alternatives: {counter-at-sony: 0.4158, time-at-sony: 0.0609, thanks_2-at-sony: 0.0117, think_for_stopping-at-sony: 0.0059}
    source: compiled
    evidence: [camera-shop-0-000005#12, camera-shop-0-000117#5, camera-shop-0-000147#9]
  - rule: IF customer how_autofocus_sony, topic closing THEN say equipped_with_many_autofocus_points-at-sony
    support: 28
    probability: 0.5065
    alternatives: {counter-at-sony: 0.2518, thanks_2-at-sony: 0.1453, think_for_stopping-at-sony: 0.0754, time-at-sony: 0.021}
    source: compiled
    evidence: [camera-shop-0-000047#3]
  - rule: IF customer alpha, topic closing THEN say full_of_artistic_modes_which_makes_it_great-at-sony
    support: 26
    probability: 0.4543
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.0524, thanks_2-at-sony: 0.3097, think_for_stopping-at-sony: 0.1581, counter-at-sony: 0.0256}
    source: compiled
    evidence: [camera-shop-0-001132#6]
  - rule: IF customer thank_2, topic closing THEN say thanks_2-at-sony
    support: 15
    probability: 0.636
    alternatives: {think_for_stopping-at-sony: 0.325, counter-at-sony: 0.0348, time-at-sony: 0.0042}
    source: compiled
    evidence: [camera-shop-0-000462#4, camera-shop-0-000817#5, camera-shop-0-000957#9]
  - rule: IF customer camera_mirrorless, topic closing THEN say thanks_2-at-sony
    support: 2
    probability: 0.6244
    alternatives: {think_for_stopping-at-sony: 0.319, counter-at-sony: 0.0411, time-at-sony: 0.0156}
    source: compiled
    evidence: [camera-shop-0-000418#20]
  - rule: IF customer sony_light, topic closing THEN say light_2-at-sony
    support: 24
    probability: 0.4822
    alternatives: {time-at-sony: 0.2728, thanks_2-at-sony: 0.1391, think_for_stopping-at-sony: 0.071, counter-at-sony: 0.035}
    source: compiled
    evidence: [camera-shop-0-001381#18, camera-shop-0-001510#4]
  - rule: IF customer bulb, topic closing THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 12
    probability: 0.4561
    alternatives: {equipped-at-canon: 0.2661, not_really_no-at-sony: 0.1141, time-at-sony: 0.1342, thanks_2-at-sony: 0.0295}
    source: compiled
    evidence: [camera-shop-0-000244#9, camera-shop-0-000245#5, camera-shop-0-000320#8]
  - rule: IF customer can_i_get, topic closing THEN say available-at-sony
    support: 5
    probability: 0.2273
    alternatives: {available_in_red-at-nikon: 0.2273, available-at-canon: 0.1818, available-at-nikon: 0.1364, thanks_2-at-sony: 0.1417}
    source: compiled
    evidence: [camera-shop-0-000002#6, camera-shop-0-000138#8, camera-shop-0-000194#13]
  - rule: IF customer much, topic closing THEN say thanks_2-at-sony
    support: 27
    probability: 0.6499
    alternatives: {think_for_stopping-at-sony: 0.332, counter-at-sony: 0.0008, time-at-sony: 0.0007}
    source: compiled
    evidence: [camera-shop-0-000160#12, camera-shop-0-000200#11, camera-shop-0-000528#5]
  - rule: IF customer modes_canon, topic closing THEN say one_is_full_of_preset_modes-at-sony
    support: 10
    probability: 0.4216
    alternatives: {not_really_no-at-canon: 0.2529, one_is_full_of_preset_modes-at-nikon: 0.2108, time-at-sony: 0.0921, thanks_2-at-sony: 0.0226}
    source: compiled
    evidence: [camera-shop-0-000268#4]
  - rule: IF customer can_that_one_do_long_exposure, topic closing THEN say able_to_do_long_exposures_one-at-sony
    support: 12
    probability: 0.4561
    alternatives: {able_to_do_long_exposures_one-at-canon: 0.266, thanks_2-at-sony: 0.1554, think_for_stopping-at-sony: 0.0793, time-at-sony: 0.0432}
    source: compiled
    evidence: [camera-shop-0-000026#4, camera-shop-0-000054#6, camera-shop-0-000062#20]
  - rule: IF customer dslr, topic closing THEN say dslr_one-at-canon
    support: 11
    probability: 0.4438
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.1614, no_it_is_not_a_dslr-at-nikon: 0.0807, not_really_no-at-sony: 0.0807, think_for_stopping-at-sony: 0.2334}
    source: compiled
    evidence: [camera-shop-0-000062#13, camera-shop-0-000083#5, camera-shop-0-000101#5]
  - rule: IF customer come_in_pink_3, topic closing THEN say available_in_pink-at-nikon
    support: 9
    probability: 0.3139
    alternatives: {no_it_is_not_available_in_pink-at-canon: 0.279, not_really_no-at-canon: 0.1046, not_really_no-at-sony: 0.1046, time-at-sony: 0.1979}
    source: compiled
    evidence: [camera-shop-0-000045#10, camera-shop-0-000184#17, camera-shop-0-000309#8]
  - rule: IF customer canon, topic closing THEN say expensive_side-at-canon
    support: 18
    probability: 0.4713
    alternatives: {quite_heavy-at-canon: 0.0524, counter-at-sony: 0.362, thanks_2-at-sony: 0.0619, time-at-sony: 0.0524}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000094#10, camera-shop-0-000098#6]
  - rule: IF customer canon_modes, topic closing THEN say no_not_full_of_preset_modes-at-canon
    support: 15
    probability: 0.3846
    alternatives: {not_really_no-at-canon: 0.1282, counter-at-sony: 0.2876, thanks_2-at-sony: 0.1122, time-at-sony: 0.0874}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer can_the_canon_eos_do_beauty_retouching, topic closing THEN say no_not_equipped_with_glamour_retouch_effects-at-canon
    support: 17
    probability: 0.3928
    alternatives: {not_really_no-at-canon: 0.1387, counter-at-sony: 0.3461, time-at-sony: 0.07, thanks_2-at-sony: 0.0524}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer black, topic closing THEN say available-at-sony
    support: 15
    probability: 0.381
    alternatives: {available-at-canon: 0.0762, available-at-nikon: 0.0762, counter-at-sony: 0.2852, time-at-sony: 0.1813}
    source: compiled
    evidence: [camera-shop-0-000005#11, camera-shop-0-000031#10, camera-shop-0-000066#7]
  - rule: IF customer canon_a_dslr, topic closing THEN say dslr_one-at-canon
    support: 23
    probability: 0.5039
    alternatives: {counter-at-sony: 0.2856, time-at-sony: 0.1865, thanks_2-at-sony: 0.0159, think_for_stopping-at-sony: 0.0081}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer sony_full_manual_control, topic closing THEN say fully_manual_if_you_want-at-sony
    support: 22
    probability: 0.5078
    alternatives: {counter-at-sony: 0.396, time-at-sony: 0.0649, thanks_2-at-sony: 0.0208, think_for_stopping-at-sony: 0.0105}
    source: compiled
    evidence: [camera-shop-0-000051#5, camera-shop-0-000052#20, camera-shop-0-000460#3]
  - rule: IF customer much_2, topic closing THEN say thanks_2-at-sony
    support: 11
    probability: 0.6393
    alternatives: {think_for_stopping-at-sony: 0.3265, time-at-sony: 0.0253, counter-at-sony: 0.0088}
    source: compiled
    evidence: [camera-shop-0-000007#25, camera-shop-0-000044#10, camera-shop-0-000236#11]
  - rule: IF customer thank_3, topic closing THEN say thanks_2-at-sony
    support: 20
    probability: 0.6444
    alternatives: {think_for_stopping-at-sony: 0.3292, counter-at-sony: 0.0238, time-at-sony: 0.0026}
    source: compiled
    evidence: [camera-shop-0-000847#9, camera-shop-0-001678#6, camera-shop-0-001778#16]
  - rule: IF customer sony_mirrorless, topic closing THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.5081
    alternatives: {counter-at-sony: 0.3865, time-at-sony: 0.0684, thanks_2-at-sony: 0.0245, think_for_stopping-at-sony: 0.0125}
    source: compiled
    evidence: [camera-shop-0-000044#6, camera-shop-0-000190#12, camera-shop-0-000221#17]
  - rule: IF customer nikon_come_colors, topic closing THEN say available_in_lots_of_colors-at-nikon
    support: 19
    probability: 0.5217
    alternatives: {time-at-sony: 0.295, counter-at-sony: 0.1665, thanks_2-at-sony: 0.0111, think_for_stopping-at-sony: 0.0057}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer how_easy, topic closing THEN say light_2-at-sony
    support: 6
    probability: 0.375
    alternatives: {full_frame_camera-at-canon: 0.125, how_can_i_help-at-middle: 0.125, no_not_very_light-at-canon: 0.125, thanks_2-at-sony: 0.0575}
    source: compiled
    evidence: [camera-shop-0-000247#11, camera-shop-0-000535#1, camera-shop-0-000564#4]
  - rule: IF customer want_to_buy_the_eos, topic closing THEN say counter-at-sony
    support: 13
    probability: 0.9172
    alternatives: {time-at-sony: 0.0771, thanks_2-at-sony: 0.0039, think_for_stopping-at-sony: 0.0019}
    source: compiled
    evidence: [camera-shop-0-000900#8]
  - rule: IF customer one_dslr, topic closing THEN say no_it_is_not_a_dslr-at-nikon
    support: 5
    probability: 0.2946
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.1768, not_really_no-at-sony: 0.1768, not_really_no-at-nikon: 0.1178, time-at-sony: 0.234}
    source: compiled
    evidence: [camera-shop-0-000052#8, camera-shop-0-000197#4, camera-shop-0-000221#20]
  - rule: IF customer coolpix_a_dslr, topic closing THEN say no_it_is_not_a_dslr-at-nikon
    support: 13
    probability: 0.4434
    alternatives: {not_really_no-at-nikon: 0.0682, counter-at-sony: 0.4029, time-at-sony: 0.0674, thanks_2-at-sony: 0.0181}
    source: compiled
    evidence: [camera-shop-0-000057#8, camera-shop-0-000320#4, camera-shop-0-000425#6]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want, topic closing THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 8
    probability: 0.3818
    alternatives: {canon_fully_manual_if_you_want-at-canon: 0.3342, thanks_2-at-sony: 0.1678, think_for_stopping-at-sony: 0.0845, time-at-sony: 0.0317}
    source: compiled
    evidence: [camera-shop-0-000007#27, camera-shop-0-000060#6, camera-shop-0-000238#20]
  - rule: IF customer able_to_do_long_exposures, topic closing THEN say want_the_canon_it_is_able-at-canon
    support: 5
    probability: 0.3137
    alternatives: {want_the_canon_it_is_able-at-sony: 0.3137, able_to_do_long_exposures_one-at-sony: 0.1883, time-at-sony: 0.1031, thanks_2-at-sony: 0.0812}
    source: compiled
    evidence: [camera-shop-0-000004#6, camera-shop-0-000147#7, camera-shop-0-000187#13]
  - rule: IF customer come_in_silver_camera, topic closing THEN say available_silver-at-nikon
    support: 7
    probability: 0.3749
    alternatives: {no_not_available_in_silver-at-canon: 0.2677, available_silver-at-sony: 0.1071, think_for_stopping-at-sony: 0.241, time-at-sony: 0.0092}
    source: compiled
    evidence: [camera-shop-0-000049#19, camera-shop-0-000526#24, camera-shop-0-000556#7]
  - rule: IF customer art_filters_on_the_nikon, topic closing THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 9
    probability: 0.6309
    alternatives: {not_really_no-at-nikon: 0.2103, time-at-sony: 0.0983, thanks_2-at-sony: 0.0401, think_for_stopping-at-sony: 0.0204}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer control_manually_coolpix, topic closing THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 10
    probability: 0.4532
    alternatives: {not_really_no-at-nikon: 0.0907, time-at-sony: 0.1603, counter-at-sony: 0.1504, thanks_2-at-sony: 0.1454}
    source: compiled
    evidence: [camera-shop-0-000246#4, camera-shop-0-000464#3, camera-shop-0-000504#5]
  - rule: IF customer can_i_get_black, topic closing THEN say available-at-nikon
    support: 12
    probability: 0.5055
    alternatives: {counter-at-sony: 0.3272, time-at-sony: 0.1247, thanks_2-at-sony: 0.0283, think_for_stopping-at-sony: 0.0144}
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer something_available_in_black_instead, topic closing THEN say sony_it_is_available_in_white-at-sony
    support: 10
    probability: 0.5133
    alternatives: {thanks_2-at-sony: 0.1888, counter-at-sony: 0.1241, think_for_stopping-at-sony: 0.0953, time-at-sony: 0.0785}
    source: compiled
    evidence: [camera-shop-0-000025#4, camera-shop-0-000081#4, camera-shop-0-000223#4]
  - rule: IF customer something_equipped_with_many_autofocus_points, topic closing THEN say equipped_with_many_autofocus_points_sony-at-sony
    support: 5
    probability: 0.3752
    alternatives: {want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon: 0.2251, equipped_with_many_autofocus_points_sony-at-nikon: 0.1501, think_for_stopping-at-sony: 0.2482, counter-at-sony: 0.0013}
    source: compiled
    evidence: [camera-shop-0-000491#4, camera-shop-0-000510#6, camera-shop-0-001183#3]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic closing THEN say no_it_is_not_a_mirrorless_camera-at-canon
    support: 7
    probability: 0.3722
    alternatives: {not_really_no-at-canon: 0.1595, counter-at-sony: 0.3085, thanks_2-at-sony: 0.082, time-at-sony: 0.0778}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer point_and_shoot_sony, topic closing THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 10
    probability: 0.4262
    alternatives: {not_really_no-at-sony: 0.0853, counter-at-sony: 0.3704, time-at-sony: 0.1033, thanks_2-at-sony: 0.0149}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000605#10, camera-shop-0-000866#7]
  - rule: IF customer nikon_mirrorless, topic closing THEN say no_it_is_not_a_mirrorless_camera-at-nikon
    support: 10
    probability: 0.6093
    alternatives: {not_really_no-at-nikon: 0.2437, time-at-sony: 0.096, thanks_2-at-sony: 0.0338, think_for_stopping-at-sony: 0.0172}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer something_great_at_high_iso_instead, topic closing THEN say canon_is_the_one_that_is_great_at_high_iso-at-canon
    support: 6
    probability: 0.5137
    alternatives: {great_at_high_iso_which_makes_it_suitable-at-canon: 0.2568, time-at-sony: 0.1175, thanks_2-at-sony: 0.0744, think_for_stopping-at-sony: 0.0376}
    source: compiled
    evidence: [camera-shop-0-000452#3, camera-shop-0-000455#4, camera-shop-0-000519#21]
  - rule: IF customer shot_photos_canon, topic closing THEN say thanks_2-at-sony
    support: 3
    probability: 0.6399
    alternatives: {think_for_stopping-at-sony: 0.3269, counter-at-sony: 0.0194, time-at-sony: 0.0138}
    source: compiled
    evidence: [camera-shop-0-000083#3, camera-shop-0-000239#1, camera-shop-0-000276#8]
  - rule: IF customer tell_he_about, topic closing THEN say sony_2-at-sony
    support: 5
    probability: 0.2807
    alternatives: {nikon_2-at-nikon: 0.2245, counter-at-sony: 0.2586, time-at-sony: 0.2207, thanks_2-at-sony: 0.0154}
    source: compiled
    evidence: [camera-shop-0-000569#3, camera-shop-0-000595#3, camera-shop-0-000657#4]
  - rule: IF customer one_expensive_side, topic closing THEN say expensive_side-at-canon
    support: 5
    probability: 0.3719
    alternatives: {want_the_canon_it_is_on_the_expensive_side-at-canon: 0.3719, think_for_stopping-at-sony: 0.2419, counter-at-sony: 0.0119, time-at-sony: 0.0023}
    source: compiled
    evidence: [camera-shop-0-000001#7, camera-shop-0-000088#21, camera-shop-0-000464#4]
  - rule: IF customer heavy, topic closing THEN say quite_heavy-at-canon
    support: 5
    probability: 0.5937
    alternatives: {no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.2375, time-at-sony: 0.128, thanks_2-at-sony: 0.0271, think_for_stopping-at-sony: 0.0138}
    source: compiled
    evidence: [camera-shop-0-000170#7, camera-shop-0-000258#7, camera-shop-0-000680#12]
  - rule: IF customer how_heavy_is_the_canon, topic closing THEN say no_not_very_light-at-canon
    support: 6
    probability: 0.3909
    alternatives: {not_really_no-at-canon: 0.1303, counter-at-sony: 0.361, time-at-sony: 0.0747, thanks_2-at-sony: 0.0432}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer purple_nikon, topic closing THEN say available_in_purple-at-nikon
    support: 8
    probability: 0.5081
    alternatives: {counter-at-sony: 0.2912, time-at-sony: 0.1541, thanks_2-at-sony: 0.0309, think_for_stopping-at-sony: 0.0157}
    source: compiled
    evidence: [camera-shop-0-000007#41, camera-shop-0-000026#13, camera-shop-0-000112#3]
  - rule: IF customer canon_have_bulb, topic closing THEN say equipped-at-canon
    support: 10
    probability: 0.5087
    alternatives: {counter-at-sony: 0.4087, time-at-sony: 0.0555, thanks_2-at-sony: 0.0179, think_for_stopping-at-sony: 0.0091}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer thank_i_ll_buy, topic closing THEN say counter-at-sony
    support: 9
    probability: 0.9223
    alternatives: {time-at-sony: 0.0753, thanks_2-at-sony: 0.0016, think_for_stopping-at-sony: 0.0007}
    source: compiled
    evidence: [camera-shop-0-000239#4, camera-shop-0-000577#4, camera-shop-0-001668#10]
  - rule: IF customer sony_come_in_white, topic closing THEN say available_in_white-at-sony
    support: 9
    probability: 0.5121
    alternatives: {counter-at-sony: 0.274, time-at-sony: 0.1927, thanks_2-at-sony: 0.014, think_for_stopping-at-sony: 0.0071}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000088#8, camera-shop-0-000146#3]
  - rule: IF customer nikon_bulb, topic closing THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.5054
    alternatives: {time-at-sony: 0.1573, thanks_2-at-sony: 0.1456, counter-at-sony: 0.1158, think_for_stopping-at-sony: 0.076}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer thank_which, topic closing THEN say thanks_2-at-sony
    support: 10
    probability: 0.6496
    alternatives: {think_for_stopping-at-sony: 0.332, counter-at-sony: 0.0008, time-at-sony: 0.0007}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer thank_about, topic closing THEN say thanks_2-at-sony
    support: 4
    probability: 0.4415
    alternatives: {time-at-sony: 0.3128, think_for_stopping-at-sony: 0.2255, counter-at-sony: 0.0202}
    source: compiled
    evidence: [camera-shop-0-001520#34, camera-shop-0-001593#9, camera-shop-0-001862#8]
  - rule: IF customer one_that_is_more_full_modes, topic closing THEN say sony_full_modes-at-sony
    support: 6
    probability: 0.5209
    alternatives: {thanks_2-at-sony: 0.2635, think_for_stopping-at-sony: 0.133, counter-at-sony: 0.0566, time-at-sony: 0.026}
    source: compiled
    evidence: [camera-shop-0-000194#12, camera-shop-0-000448#10, camera-shop-0-000581#18]
  - rule: IF customer one_come_in_black, topic closing THEN say available-at-canon
    support: 6
    probability: 0.3833
    alternatives: {available-at-nikon: 0.1278, counter-at-sony: 0.3224, time-at-sony: 0.1485, thanks_2-at-sony: 0.0181}
    source: compiled
    evidence: [camera-shop-0-000296#7, camera-shop-0-000581#10, camera-shop-0-000625#10]
  - rule: IF customer sony_have_a_full_frame_sensor, topic closing THEN say no_not_a_full_frame_camera-at-sony
    support: 7
    probability: 0.4093
    alternatives: {not_really_no-at-sony: 0.1169, counter-at-sony: 0.3695, time-at-sony: 0.0843, thanks_2-at-sony: 0.0199}
    source: compiled
    evidence: [camera-shop-0-000428#5, camera-shop-0-000546#3, camera-shop-0-000712#11]
  - rule: IF customer points, topic closing THEN say how_can_i_help-at-middle
    support: 3
    probability: 0.5047
    alternatives: {thanks_2-at-sony: 0.3157, think_for_stopping-at-sony: 0.1612, counter-at-sony: 0.0147, time-at-sony: 0.0038}
    source: compiled
    evidence: [camera-shop-0-001688#22]
  - rule: IF customer white_version_of_the_nikon, topic closing THEN say no_not_available_in_white-at-nikon
    support: 5
    probability: 0.3676
    alternatives: {not_really_no-at-nikon: 0.147, counter-at-sony: 0.3495, time-at-sony: 0.1124, thanks_2-at-sony: 0.0235}
    source: compiled
    evidence: [camera-shop-0-000369#7, camera-shop-0-000651#5, camera-shop-0-000722#8]
  - rule: IF customer coolpix_come, topic closing THEN say available_in_pink-at-nikon
    support: 8
    probability: 0.5195
    alternatives: {counter-at-sony: 0.2657, time-at-sony: 0.1935, thanks_2-at-sony: 0.014, think_for_stopping-at-sony: 0.0072}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer can_i_get_black_2, topic closing THEN say available-at-canon
    support: 5
    probability: 0.5059
    alternatives: {counter-at-sony: 0.3523, time-at-sony: 0.1233, thanks_2-at-sony: 0.0123, think_for_stopping-at-sony: 0.0062}
    source: compiled
    evidence: [camera-shop-0-000251#2, camera-shop-0-001209#22, camera-shop-0-001348#25]
  - rule: IF customer sony_black, topic closing THEN say available-at-sony
    support: 7
    probability: 0.5082
    alternatives: {counter-at-sony: 0.26, time-at-sony: 0.1885, thanks_2-at-sony: 0.0287, think_for_stopping-at-sony: 0.0146}
    source: compiled
    evidence: [camera-shop-0-000086#19, camera-shop-0-000134#2, camera-shop-0-000194#21]
  - rule: IF customer if, topic closing THEN say how_can_i_help-at-middle
    support: 3
    probability: 0.5045
    alternatives: {thanks_2-at-sony: 0.3241, think_for_stopping-at-sony: 0.1655, counter-at-sony: 0.0038, time-at-sony: 0.0021}
    source: compiled
    evidence: [camera-shop-0-000462#5]
  - rule: IF customer you, topic closing THEN say thanks_2-at-sony
    support: 3
    probability: 0.6499
    alternatives: {think_for_stopping-at-sony: 0.3319, counter-at-sony: 0.0022, time-at-sony: 0.0017}
    source: compiled
    evidence: [camera-shop-0-001132#8]
  - rule: IF customer canon_weigh_a_lot, topic closing THEN say quite_heavy-at-canon
    support: 7
    probability: 0.5061
    alternatives: {counter-at-sony: 0.3777, time-at-sony: 0.0943, thanks_2-at-sony: 0.0145, think_for_stopping-at-sony: 0.0074}
    source: compiled
    evidence: [camera-shop-0-000789#6, camera-shop-0-000831#5, camera-shop-0-000920#9]
  - rule: IF customer thanks, topic closing THEN say thanks_2-at-sony
    support: 3
    probability: 0.6499
    alternatives: {think_for_stopping-at-sony: 0.3322, time-at-sony: 0.0044, counter-at-sony: 0.0014}
    source: compiled
    evidence: [camera-shop-0-000829#9]
  - rule: IF customer uh, topic closing THEN say anything_else-at-sony
    support: 3
    probability: 0.5046
    alternatives: {thanks_2-at-sony: 0.3238, think_for_stopping-at-sony: 0.1654, counter-at-sony: 0.0039, time-at-sony: 0.0022}
    source: compiled
    evidence: [camera-shop-0-000015#7, camera-shop-0-000016#12, camera-shop-0-000307#9]
  - rule: IF customer thank_you_everyday_much, topic closing THEN say thanks_2-at-sony
    support: 3
    probability: 0.6495
    alternatives: {think_for_stopping-at-sony: 0.332, time-at-sony: 0.0023, counter-at-sony: 0.0009}
    source: compiled
    evidence: [camera-shop-0-000819#23]
  - rule: IF customer proper_mostly_camera, topic closing THEN say no_it_is_not_a_dslr-at-nikon
    support: 2
    probability: 0.5047
    alternatives: {thanks_2-at-sony: 0.3252, think_for_stopping-at-sony: 0.1661, counter-at-sony: 0.0033, time-at-sony: 0.0007}
    source: compiled
    evidence: [camera-shop-0-000021#7, camera-shop-0-000836#6, camera-shop-0-000897#13]
  - rule: IF customer ll_think_over, topic closing THEN say time-at-sony
    support: 5
    probability: 0.942
    alternatives: {counter-at-sony: 0.0568, thanks_2-at-sony: 0.0007, think_for_stopping-at-sony: 0.0004}
    source: compiled
    evidence: [camera-shop-0-000588#13]
  - rule: IF silence, topic closing THEN say wait-at-counter
    support: 4387
    probability: 0.6737
    alternatives: {time-at-sony: 0.0036, thanks_2-at-sony: 0.0029, counter-at-sony: 0.0026, think_for_stopping-at-sony: 0.0015}
    source: compiled
    evidence: [camera-shop-0-000000#10, camera-shop-0-000004#12, camera-shop-0-000006#13]
  - rule: IF unknown, topic closing THEN say thanks_2-at-sony
    support: 137
    probability: 0.3555
    alternatives: {time-at-sony: 0.2829, think_for_stopping-at-sony: 0.1816, counter-at-sony: 0.1691}
    source: compiled
    evidence: [camera-shop-0-000018#11, camera-shop-0-000029#13, camera-shop-0-000040#10]
  # topic opening
  - rule: IF customer family_pictures, topic opening THEN say let-at-middle
    support: 899
    probability: 0.463
    alternatives: {let_s_have_a_look-at-middle: 0.1416, what-at-counter: 0.1407, thing_2-at-middle: 0.0783, sure_i_have_just_the_think-at-middle: 0.061}
    source: compiled
    evidence: [camera-shop-0-000002#2, camera-shop-0-000004#3, camera-shop-0-000006#2]
  - rule: IF customer thank, topic opening THEN say thanks_2-at-canon
    support: 378
    probability: 0.2286
    alternatives: {thanks_2-at-sony: 0.2213, thanks_2-at-nikon: 0.2092, let_me_know-at-middle: 0.1729, let_me_know-at-counter: 0.168}
    source: compiled
    evidence: [camera-shop-0-000001#10, camera-shop-0-000002#11, camera-shop-0-000003#5]
  - rule: IF customer think_about, topic opening THEN say time-at-canon
    support: 258
    probability: 0.26
    alternatives: {time-at-sony: 0.2368, time-at-nikon: 0.2308, let-at-middle: 0.1597, nikon_the_sony_and_the_canon-at-middle: 0.1127}
    source: compiled
    evidence: [camera-shop-0-000008#1]
  - rule: IF customer huh_or_see, topic opening THEN say anything_else-at-canon
    support: 200
    probability: 0.2495
    alternatives: {anything_else-at-sony: 0.2283, anything_else-at-nikon: 0.2233, let-at-middle: 0.1863, nikon_the_sony_and_the_canon-at-middle: 0.1126}
    source: compiled
    evidence: [camera-shop-0-000001#2, camera-shop-0-000168#2, camera-shop-0-000168#3]
  - rule: IF customer camera, topic opening THEN say nikon_the_sony_and_the_canon-at-middle
    support: 487
    probability: 0.6889
    alternatives: {what-at-middle: 0.1852, let_me_know-at-middle: 0.0437, let_me_know-at-counter: 0.0417, let-at-middle: 0.0405}
    source: compiled
    evidence: [camera-shop-0-000000#2, camera-shop-0-000002#3, camera-shop-0-000006#3]
  - rule: IF customer good_afternoon, topic opening THEN say how_can_i_help-at-middle
    support: 417
    probability: 0.3929
    alternatives: {help-at-middle: 0.3468, what-at-middle: 0.126, how_cats_i_help-at-middle: 0.1214, not_all_no-at-middle: 0.0129}
    source: compiled
    evidence: [camera-shop-0-000002#1, camera-shop-0-000009#1, camera-shop-0-000016#1]
  - rule: IF customer hi, topic opening THEN say how_can_i_help-at-middle
    support: 423
    probability: 0.3928
    alternatives: {help-at-middle: 0.3468, what-at-middle: 0.1259, how_cats_i_help-at-middle: 0.1215, not_all_no-at-middle: 0.0129}
    source: compiled
    evidence: [camera-shop-0-000000#1, camera-shop-0-000001#1, camera-shop-0-000003#1]
  - rule: IF customer thank_much_or_excuse_or_help, topic opening THEN say how_can_i_help-at-middle
    support: 51
    probability: 0.2393
    alternatives: {help-at-middle: 0.2113, let-at-middle: 0.1275, what-at-middle: 0.0961, how_cats_i_help-at-middle: 0.074}
    source: compiled
    evidence: [camera-shop-0-000004#1, camera-shop-0-000015#1, camera-shop-0-000070#2]
  - rule: IF customer about, topic opening THEN say canon_2-at-canon
    support: 287
    probability: 0.5345
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2134, what-at-middle: 0.1576, how_can_i_help-at-middle: 0.0496, help-at-middle: 0.0449}
    source: compiled
    evidence: [camera-shop-0-000000#3, camera-shop-0-000028#15, camera-shop-0-000029#2]
  - rule: IF customer about_the_nikon, topic opening THEN say nikon_2-at-nikon
    support: 280
    probability: 0.5453
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2094, what-at-middle: 0.1475, how_can_i_help-at-middle: 0.0514, help-at-middle: 0.0464}
    source: compiled
    evidence: [camera-shop-0-000003#3, camera-shop-0-000006#4, camera-shop-0-000017#1]
  - rule: IF customer point_and_shoot, topic opening THEN say point_and_shoot_camera-at-nikon
    support: 73
    probability: 0.2447
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-sony: 0.2347, no_it_is_not_a_point_and_shoot_camera-at-canon: 0.1643, not_really_no-at-sony: 0.1408, let-at-middle: 0.2155}
    source: compiled
    evidence: [camera-shop-0-001655#4]
  - rule: IF customer about_the_sony, topic opening THEN say sony_2-at-sony
    support: 249
    probability: 0.5403
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2098, what-at-middle: 0.1497, how_can_i_help-at-middle: 0.0527, help-at-middle: 0.0475}
    source: compiled
    evidence: [camera-shop-0-000001#6, camera-shop-0-000004#8, camera-shop-0-000008#4]
  - rule: IF customer how_autofocus, topic opening THEN say equipped_with_many_autofocus_points-at-nikon
    support: 70
    probability: 0.2276
    alternatives: {equipped_with_many_autofocus_points-at-sony: 0.2211, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.2017, not_really_no-at-canon: 0.1464, nikon_the_sony_and_the_canon-at-middle: 0.2032}
    source: compiled
    evidence: [camera-shop-0-000939#4]
  - rule: IF customer hi_2, topic opening THEN say how_can_i_help-at-middle
    support: 232
    probability: 0.3924
    alternatives: {help-at-middle: 0.3465, what-at-middle: 0.1263, how_cats_i_help-at-middle: 0.1214, not_all_no-at-middle: 0.0133}
    source: compiled
    evidence: [camera-shop-0-000010#1, camera-shop-0-000013#1, camera-shop-0-000014#1]
  - rule: IF customer control_manually, topic opening THEN say fully_manual_if_you_want-at-sony
    support: 73
    probability: 0.2723
    alternatives: {fully_manual_if_you_want-at-canon: 0.2574, no_not_fully_manual_if_you_want-at-nikon: 0.2052, not_really_no-at-nikon: 0.1306, nikon_the_sony_and_the_canon-at-middle: 0.1345}
    source: compiled
    evidence: [camera-shop-0-001562#2, camera-shop-0-001905#2]
  - rule: IF customer iso, topic opening THEN say great_at_high_iso_which_makes_it_suitable-at-canon
    support: 63
    probability: 0.3144
    alternatives: {no_it_is_not_great_at_high_iso-at-sony: 0.1946, no_it_is_not_great_at_high_iso-at-nikon: 0.1497, not_really_no-at-sony: 0.1298, nikon_the_sony_and_the_canon-at-middle: 0.2115}
    source: compiled
    evidence: [camera-shop-0-001563#1]
  - rule: IF customer artistic_modes, topic opening THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 57
    probability: 0.3126
    alternatives: {no_it_is_not_full_of_artistic_modes-at-canon: 0.17, full_of_artistic_modes_which_makes_it_great-at-sony: 0.1645, not_really_no-at-canon: 0.1426, nikon_the_sony_and_the_canon-at-middle: 0.2104}
    source: compiled
    evidence: [camera-shop-0-000001#8, camera-shop-0-000007#34, camera-shop-0-000014#4]
  - rule: IF customer ll, topic opening THEN say counter-at-nikon
    support: 161
    probability: 0.5861
    alternatives: {let-at-middle: 0.1602, how_can_i_help-at-middle: 0.1027, help-at-middle: 0.0906, what-at-counter: 0.0605}
    source: compiled
    evidence: [camera-shop-0-000605#1, camera-shop-0-000776#1]
  - rule: IF customer cheap, topic opening THEN say quite_cheap-at-sony
    support: 43
    probability: 0.2463
    alternatives: {no_it_is_not_quite_cheap-at-canon: 0.2234, quite_cheap-at-nikon: 0.2062, not_really_no-at-canon: 0.1604, nikon_the_sony_and_the_canon-at-middle: 0.1638}
    source: compiled
    evidence: [camera-shop-0-001707#2]
  - rule: IF customer purple, topic opening THEN say available_in_purple-at-nikon
    support: 38
    probability: 0.2317
    alternatives: {no_it_is_not_available-at-canon: 0.2317, no_it_is_not_available-at-sony: 0.2012, not_really_no-at-sony: 0.1159, how_can_i_help-at-middle: 0.1913}
    source: compiled
    evidence: [camera-shop-0-001204#1, camera-shop-0-001384#1, camera-shop-0-001712#3]
  - rule: IF customer ll_canon, topic opening THEN say counter-at-canon
    support: 141
    probability: 0.5417
    alternatives: {let-at-middle: 0.2498, what-at-counter: 0.0902, let_s_have_a_look-at-middle: 0.0762, thing_2-at-middle: 0.0421}
    source: compiled
    evidence: [camera-shop-0-000008#9, camera-shop-0-000009#12, camera-shop-0-000034#4]
  - rule: IF customer weigh_a_lot_or_expensive, topic opening THEN say how_can_i_help-at-middle
    support: 5
    probability: 0.321
    alternatives: {help-at-middle: 0.2834, let-at-middle: 0.167, what-at-middle: 0.1292, how_cats_i_help-at-middle: 0.0993}
    source: compiled
    evidence: [camera-shop-0-000150#2, camera-shop-0-000468#1, camera-shop-0-000533#2]
  - rule: IF customer preset_modes, topic opening THEN say no_not_full_of_preset_modes-at-canon
    support: 42
    probability: 0.2457
    alternatives: {one_is_full_of_preset_modes-at-nikon: 0.1931, one_is_full_of_preset_modes-at-sony: 0.1931, not_really_no-at-canon: 0.1756, nikon_the_sony_and_the_canon-at-middle: 0.1925}
    source: compiled
    evidence: [camera-shop-0-000001#5, camera-shop-0-000006#6, camera-shop-0-000007#20]
  - rule: IF customer look, topic opening THEN say let_me_know-at-middle
    support: 129
    probability: 0.3857
    alternatives: {let_me_know-at-counter: 0.3775, not_all_no-at-middle: 0.1433, what-at-middle: 0.0664, nikon_the_sony_and_the_canon-at-middle: 0.0272}
    source: compiled
    evidence: [camera-shop-0-000009#2, camera-shop-0-000012#3, camera-shop-0-000016#2]
  - rule: IF customer modes, topic opening THEN say one_is_full_of_preset_modes-at-nikon
    support: 51
    probability: 0.3153
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.2843, no_not_full_of_preset_modes-at-canon: 0.1546, not_really_no-at-canon: 0.0927, how_can_i_help-at-middle: 0.153}
    source: compiled
    evidence: [camera-shop-0-001704#2, camera-shop-0-001873#1]
  - rule: IF customer buy, topic opening THEN say counter-at-sony
    support: 128
    probability: 0.5444
    alternatives: {let-at-middle: 0.2461, what-at-counter: 0.0925, let_s_have_a_look-at-middle: 0.0754, thing_2-at-middle: 0.0416}
    source: compiled
    evidence: [camera-shop-0-000006#11, camera-shop-0-000016#26, camera-shop-0-000051#9]
  - rule: IF customer no_idea_yet_or_not_sure, topic opening THEN say let-at-middle
    support: 58
    probability: 0.459
    alternatives: {let_s_have_a_look-at-middle: 0.1403, what-at-counter: 0.1393, thing_2-at-middle: 0.0785, sure_i_have_just_the_think-at-middle: 0.0601}
    source: compiled
    evidence: [camera-shop-0-000122#3, camera-shop-0-000216#3, camera-shop-0-000228#3]
  - rule: IF customer come_in_silver, topic opening THEN say available_silver-at-nikon
    support: 45
    probability: 0.2844
    alternatives: {available_silver-at-sony: 0.2528, no_not_available_in_silver-at-canon: 0.1832, nikon_the_sony_and_the_canon-at-middle: 0.1633, what-at-middle: 0.1163}
    source: compiled
    evidence: [camera-shop-0-000005#13, camera-shop-0-000007#8, camera-shop-0-000007#26]
  - rule: IF customer can_this_do_beauty_retouching, topic opening THEN say no_not_equipped_with_glamour_retouch_effects-at-sony
    support: 28
    probability: 0.2383
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-canon: 0.2298, not_really_no-at-sony: 0.1702, equipped_with_glamour_retouch_effects-at-nikon: 0.1532, how_can_i_help-at-middle: 0.2085}
    source: compiled
    evidence: [camera-shop-0-000739#1, camera-shop-0-000846#1, camera-shop-0-000987#1]
  - rule: IF customer retouch_effects, topic opening THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 46
    probability: 0.3005
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-sony: 0.1829, no_not_equipped_with_glamour_retouch_effects-at-canon: 0.1568, not_really_no-at-canon: 0.085, nikon_the_sony_and_the_canon-at-middle: 0.2748}
    source: compiled
    evidence: [camera-shop-0-000007#22, camera-shop-0-000007#29, camera-shop-0-000010#6]
  - rule: IF customer red, topic opening THEN say available_in_red-at-nikon
    support: 28
    probability: 0.2344
    alternatives: {no_it_is_not_available_in_red-at-canon: 0.2259, no_it_is_not_available_in_red-at-sony: 0.2009, not_really_no-at-canon: 0.1255, let-at-middle: 0.2133}
    source: compiled
    evidence: [camera-shop-0-000007#32, camera-shop-0-000042#17, camera-shop-0-000049#17]
  - rule: IF customer camera_or_one, topic opening THEN say not_really_no-at-nikon
    support: 44
    probability: 0.3812
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.3203, let-at-middle: 0.15, what-at-middle: 0.0992, let_s_have_a_look-at-middle: 0.0493}
    source: compiled
    evidence: [camera-shop-0-000884#4, camera-shop-0-001575#4]
  - rule: IF customer come_in_white, topic opening THEN say no_not_available_in_white-at-nikon
    support: 33
    probability: 0.289
    alternatives: {no_not_available_in_white-at-canon: 0.1751, available_in_white-at-sony: 0.1489, not_really_no-at-canon: 0.1489, nikon_the_sony_and_the_canon-at-middle: 0.2381}
    source: compiled
    evidence: [camera-shop-0-000029#11, camera-shop-0-000045#14, camera-shop-0-000108#3]
  - rule: IF customer camera_in_black, topic opening THEN say available-at-canon
    support: 34
    probability: 0.2582
    alternatives: {available-at-nikon: 0.2278, available-at-sony: 0.1443, nikon_the_sony_and_the_canon-at-middle: 0.2446, let-at-middle: 0.1251}
    source: compiled
    evidence: [camera-shop-0-000007#12, camera-shop-0-000022#11, camera-shop-0-000022#16]
  - rule: IF customer full_frame, topic opening THEN say full_frame_camera-at-canon
    support: 39
    probability: 0.3603
    alternatives: {no_not_a_full_frame_camera-at-nikon: 0.1663, no_not_a_full_frame_camera-at-sony: 0.157, not_really_no-at-nikon: 0.1201, nikon_the_sony_and_the_canon-at-middle: 0.1964}
    source: compiled
    evidence: [camera-shop-0-000102#5, camera-shop-0-000560#3, camera-shop-0-001471#1]
  - rule: IF customer can_long_exposure, topic opening THEN say able_to_do_long_exposures_one-at-canon
    support: 34
    probability: 0.2411
    alternatives: {able_to_do_long_exposures_one-at-sony: 0.1915, no_it_is_not_able_to_do_long_exposures-at-nikon: 0.1915, nikon_the_sony_and_the_canon-at-middle: 0.2303, let-at-middle: 0.1457}
    source: compiled
    evidence: [camera-shop-0-000091#4, camera-shop-0-000094#7, camera-shop-0-000105#41]
  - rule: IF customer full_frame_sensor, topic opening THEN say no_not_a_full_frame_camera-at-sony
    support: 29
    probability: 0.306
    alternatives: {no_not_a_full_frame_camera-at-nikon: 0.1899, full_frame_camera-at-canon: 0.1477, not_really_no-at-sony: 0.1055, nikon_the_sony_and_the_canon-at-middle: 0.2509}
    source: compiled
    evidence: [camera-shop-0-000029#4, camera-shop-0-000049#16, camera-shop-0-000114#7]
  - rule: IF customer come_in_pink, topic opening THEN say available_in_pink-at-nikon
    support: 29
    probability: 0.2626
    alternatives: {no_it_is_not_available_in_pink-at-sony: 0.2083, no_it_is_not_available_in_pink-at-canon: 0.1992, nikon_the_sony_and_the_canon-at-middle: 0.204, let-at-middle: 0.126}
    source: compiled
    evidence: [camera-shop-0-000969#4, camera-shop-0-001959#4]
  - rule: IF customer how_heavy, topic opening THEN say light_2-at-sony
    support: 34
    probability: 0.3491
    alternatives: {light_2-at-nikon: 0.2772, not_really_no-at-canon: 0.1438, no_not_very_light-at-canon: 0.1129, what-at-middle: 0.117}
    source: compiled
    evidence: [camera-shop-0-000437#4]
  - rule: IF customer one_that_is_more_available, topic opening THEN say want_the_nikon_it_is_available-at-nikon
    support: 48
    probability: 0.448
    alternatives: {sony_it_is_available_in_white-at-sony: 0.112, how_can_i_help-at-middle: 0.1642, help-at-middle: 0.1451, nikon_the_sony_and_the_canon-at-middle: 0.1307}
    source: compiled
    evidence: [camera-shop-0-000971#1]
  - rule: IF customer can_this_do_long_exposure, topic opening THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 38
    probability: 0.366
    alternatives: {able_to_do_long_exposures_one-at-sony: 0.1637, not_really_no-at-nikon: 0.1348, able_to_do_long_exposures_one-at-canon: 0.0963, nikon_the_sony_and_the_canon-at-middle: 0.2392}
    source: compiled
    evidence: [camera-shop-0-000028#9, camera-shop-0-000044#4, camera-shop-0-000058#9]
  - rule: IF customer mirrorless_cameras, topic opening THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.2456
    alternatives: {no_it_is_not_a_mirrorless_camera-at-nikon: 0.2327, no_it_is_not_a_mirrorless_camera-at-canon: 0.1939, not_really_no-at-canon: 0.1552, let-at-middle: 0.1726}
    source: compiled
    evidence: [camera-shop-0-001420#1]
  - rule: IF customer high_iso, topic opening THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 28
    probability: 0.3606
    alternatives: {not_really_no-at-sony: 0.1417, great_at_high_iso_which_makes_it_suitable-at-canon: 0.1159, no_it_is_not_great_at_high_iso-at-nikon: 0.1159, nikon_the_sony_and_the_canon-at-middle: 0.2658}
    source: compiled
    evidence: [camera-shop-0-000005#8, camera-shop-0-000007#7, camera-shop-0-000053#9]
  - rule: IF customer control_manually_on_the_canon, topic opening THEN say fully_manual_if_you_want-at-canon
    support: 40
    probability: 0.4862
    alternatives: {fully_manual_if_you_want-at-sony: 0.1458, nikon_the_sony_and_the_canon-at-middle: 0.1853, let-at-middle: 0.1233, what-at-middle: 0.0594}
    source: compiled
    evidence: [camera-shop-0-000025#9, camera-shop-0-000027#2, camera-shop-0-000037#7]
  - rule: IF customer dslr_camera, topic opening THEN say no_it_is_not_a_dslr-at-sony
    support: 17
    probability: 0.2436
    alternatives: {not_really_no-at-sony: 0.2293, dslr_one-at-canon: 0.1576, no_it_is_not_a_dslr-at-nikon: 0.1433, how_can_i_help-at-middle: 0.2262}
    source: compiled
    evidence: [camera-shop-0-000879#1, camera-shop-0-001649#1]
  - rule: IF customer art_filters, topic opening THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 19
    probability: 0.2693
    alternatives: {full_of_artistic_modes_which_makes_it_great-at-sony: 0.2551, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1276, not_really_no-at-canon: 0.1134, how_can_i_help-at-middle: 0.2345}
    source: compiled
    evidence: [camera-shop-0-000720#1]
  - rule: IF customer one, topic opening THEN say expensive_side-at-canon
    support: 27
    probability: 0.4219
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.1406, no_unfortunately_this_one_is_not-at-sony: 0.125, what-at-middle: 0.1298, let-at-middle: 0.1059}
    source: compiled
    evidence: [camera-shop-0-000007#30, camera-shop-0-000012#6, camera-shop-0-000022#17]
  - rule: IF customer modes_on_the_nikon, topic opening THEN say one_is_full_of_preset_modes-at-nikon
    support: 57
    probability: 0.6291
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.1384, what-at-middle: 0.0876, let-at-middle: 0.0823, how_can_i_help-at-middle: 0.0626}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer come_in_different_colors, topic opening THEN say available_in_lots_of_colors-at-nikon
    support: 22
    probability: 0.3544
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.1771, no_not_available_in_lots_of_colors-at-sony: 0.1288, not_really_no-at-canon: 0.0967, how_can_i_help-at-middle: 0.243}
    source: compiled
    evidence: [camera-shop-0-001074#1]
  - rule: IF customer nikon_a_point_and_shoot, topic opening THEN say point_and_shoot_camera-at-nikon
    support: 53
    probability: 0.6379
    alternatives: {let-at-middle: 0.1735, let_me_know-at-middle: 0.0652, let_me_know-at-counter: 0.0637, let_s_have_a_look-at-middle: 0.0596}
    source: compiled
    evidence: [camera-shop-0-000007#24, camera-shop-0-000025#8, camera-shop-0-000054#5]
  - rule: IF customer modes_on_the_sony, topic opening THEN say one_is_full_of_preset_modes-at-sony
    support: 47
    probability: 0.5939
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.1529, let-at-middle: 0.1062, what-at-middle: 0.0917, how_can_i_help-at-middle: 0.0553}
    source: compiled
    evidence: [camera-shop-0-000069#4, camera-shop-0-000082#7, camera-shop-0-000137#2]
  - rule: IF customer iso_on_this_canon, topic opening THEN say great_at_high_iso_which_makes_it_suitable-at-canon
    support: 48
    probability: 0.5986
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2068, let-at-middle: 0.0994, what-at-middle: 0.0618, let_s_have_a_look-at-middle: 0.0335}
    source: compiled
    evidence: [camera-shop-0-000019#2, camera-shop-0-000039#3, camera-shop-0-000045#8]
  - rule: IF customer light, topic opening THEN say no_not_very_light-at-canon
    support: 19
    probability: 0.3695
    alternatives: {not_really_no-at-canon: 0.175, light_2-at-nikon: 0.1167, light_2-at-sony: 0.0973, nikon_the_sony_and_the_canon-at-middle: 0.2415}
    source: compiled
    evidence: [camera-shop-0-000342#3]
  - rule: IF customer can_long_exposure_canon, topic opening THEN say able_to_do_long_exposures_one-at-canon
    support: 40
    probability: 0.5488
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2251, let-at-middle: 0.1255, what-at-middle: 0.0624, let_s_have_a_look-at-middle: 0.0382}
    source: compiled
    evidence: [camera-shop-0-000049#8, camera-shop-0-000102#6, camera-shop-0-000117#11]
  - rule: IF customer camera_do_bulb, topic opening THEN say equipped-at-canon
    support: 21
    probability: 0.3451
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1479, not_really_no-at-sony: 0.1479, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.115, let-at-middle: 0.244}
    source: compiled
    evidence: [camera-shop-0-000011#4, camera-shop-0-000144#26, camera-shop-0-000177#12]
  - rule: IF customer iso_on_the_nikon, topic opening THEN say no_it_is_not_great_at_high_iso-at-nikon
    support: 39
    probability: 0.4758
    alternatives: {not_really_no-at-nikon: 0.1464, nikon_the_sony_and_the_canon-at-middle: 0.1981, let-at-middle: 0.1197, what-at-middle: 0.0599}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer tell_me_about, topic opening THEN say nikon_2-at-nikon
    support: 17
    probability: 0.4239
    alternatives: {canon_2-at-canon: 0.1496, sony_2-at-sony: 0.1247, how_can_i_help-at-middle: 0.1601, help-at-middle: 0.1417}
    source: compiled
    evidence: [camera-shop-0-000180#2, camera-shop-0-000556#1, camera-shop-0-000656#1]
  - rule: IF customer can_it_do_long_exposure, topic opening THEN say able_to_do_long_exposures_one-at-sony
    support: 36
    probability: 0.574
    alternatives: {how_can_i_help-at-middle: 0.1475, help-at-middle: 0.1302, let-at-middle: 0.0864, what-at-middle: 0.0619}
    source: compiled
    evidence: [camera-shop-0-000295#1]
  - rule: IF customer what_colors_come, topic opening THEN say not_really_no-at-canon
    support: 17
    probability: 0.2962
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.2788, no_not_available_in_lots_of_colors-at-sony: 0.122, nikon_the_sony_and_the_canon-at-middle: 0.1865, let-at-middle: 0.1166}
    source: compiled
    evidence: [camera-shop-0-000010#11, camera-shop-0-000027#4, camera-shop-0-000094#13]
  - rule: IF customer what_colors_does_this_come, topic opening THEN say no_not_available_in_lots_of_colors-at-sony
    support: 13
    probability: 0.2743
    alternatives: {not_really_no-at-sony: 0.2743, available_in_lots_of_colors-at-nikon: 0.1899, let-at-middle: 0.1464, what-at-middle: 0.115}
    source: compiled
    evidence: [camera-shop-0-000048#6, camera-shop-0-000088#15, camera-shop-0-000105#14]
  - rule: IF customer come_in_pink_2, topic opening THEN say no_it_is_not_available_in_pink-at-sony
    support: 11
    probability: 0.3235
    alternatives: {not_really_no-at-canon: 0.1765, not_really_no-at-sony: 0.1471, available_in_pink-at-nikon: 0.1176, how_can_i_help-at-middle: 0.2297}
    source: compiled
    evidence: [camera-shop-0-001436#2, camera-shop-0-001694#1]
  - rule: IF customer weigh_a_lot, topic opening THEN say quite_heavy-at-canon
    support: 19
    probability: 0.3913
    alternatives: {not_really_no-at-sony: 0.1648, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.1442, no_it_is_not_quite_heavy-at-sony: 0.0824, how_can_i_help-at-middle: 0.2174}
    source: compiled
    evidence: [camera-shop-0-001260#1]
  - rule: IF customer one_of_those_mirrorless_cameras, topic opening THEN say mirrorless_camera-at-sony
    support: 17
    probability: 0.331
    alternatives: {not_really_no-at-nikon: 0.2142, no_it_is_not_a_mirrorless_camera-at-nikon: 0.0974, nikon_the_sony_and_the_canon-at-middle: 0.2276, let-at-middle: 0.1299}
    source: compiled
    evidence: [camera-shop-0-000006#10, camera-shop-0-000009#8, camera-shop-0-000022#12]
  - rule: IF customer nikon_retouching, topic opening THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 37
    probability: 0.5628
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2486, let_me_shot-at-middle: 0.0678, what-at-middle: 0.0606, let-at-middle: 0.0602}
    source: compiled
    evidence: [camera-shop-0-000056#7, camera-shop-0-000197#12, camera-shop-0-000199#4]
  - rule: IF customer how_autofocus_on_the_nikon, topic opening THEN say equipped_with_many_autofocus_points-at-nikon
    support: 40
    probability: 0.5837
    alternatives: {how_can_i_help-at-middle: 0.1434, help-at-middle: 0.1264, what-at-middle: 0.0792, nikon_the_sony_and_the_canon-at-middle: 0.0674}
    source: compiled
    evidence: [camera-shop-0-000000#4, camera-shop-0-000115#4, camera-shop-0-000118#3]
  - rule: IF customer tell_me_about_2, topic opening THEN say sony_2-at-sony
    support: 15
    probability: 0.381
    alternatives: {canon_2-at-canon: 0.1778, nikon_2-at-nikon: 0.1524, how_can_i_help-at-middle: 0.1532, help-at-middle: 0.1356}
    source: compiled
    evidence: [camera-shop-0-001453#1, camera-shop-0-001914#2, camera-shop-0-001937#1]
  - rule: IF customer art_filters_on_the_canon, topic opening THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 30
    probability: 0.5529
    alternatives: {not_really_no-at-canon: 0.1106, let-at-middle: 0.1425, nikon_the_sony_and_the_canon-at-middle: 0.1262, what-at-middle: 0.0678}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer nikon, topic opening THEN say quite_cheap-at-nikon
    support: 26
    probability: 0.6171
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.1483, let-at-middle: 0.1365, what-at-counter: 0.0568, what-at-middle: 0.0414}
    source: compiled
    evidence: [camera-shop-0-000081#3, camera-shop-0-000136#3, camera-shop-0-000158#4]
  - rule: IF customer version_or_shoot_afternoon, topic opening THEN say how_can_i_help-at-middle
    support: 18
    probability: 0.3927
    alternatives: {help-at-middle: 0.3469, what-at-middle: 0.1257, how_cats_i_help-at-middle: 0.1217, not_all_no-at-middle: 0.013}
    source: compiled
    evidence: [camera-shop-0-000159#1, camera-shop-0-000161#1, camera-shop-0-000286#1]
  - rule: IF customer full_frame_canon, topic opening THEN say full_frame_camera-at-canon
    support: 32
    probability: 0.5341
    alternatives: {how_can_i_help-at-middle: 0.1836, help-at-middle: 0.1621, what-at-middle: 0.0634, how_cats_i_help-at-middle: 0.0568}
    source: compiled
    evidence: [camera-shop-0-001186#1]
  - rule: IF customer sony, topic opening THEN say quite_cheap-at-sony
    support: 32
    probability: 0.5862
    alternatives: {let-at-middle: 0.2285, what-at-counter: 0.0755, let_s_have_a_look-at-middle: 0.0695, thing_2-at-middle: 0.0403}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_point_and_shoot, topic opening THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 25
    probability: 0.4941
    alternatives: {not_really_no-at-canon: 0.1976, let-at-middle: 0.1597, nikon_the_sony_and_the_canon-at-middle: 0.094, let_me_know-at-middle: 0.0545}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer white_version, topic opening THEN say available_in_white-at-sony
    support: 6
    probability: 0.2985
    alternatives: {no_not_available_in_white-at-canon: 0.199, not_really_no-at-canon: 0.199, no_not_available_in_white-at-nikon: 0.0995, nikon_the_sony_and_the_canon-at-middle: 0.204}
    source: compiled
    evidence: [camera-shop-0-000076#8, camera-shop-0-000342#12, camera-shop-0-000362#14]
  - rule: IF customer bulb_mode, topic opening THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.2767
    alternatives: {not_really_no-at-sony: 0.2076, equipped-at-canon: 0.173, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.173, let-at-middle: 0.1698}
    source: compiled
    evidence: [camera-shop-0-000027#3, camera-shop-0-000086#26, camera-shop-0-000105#10]
  - rule: IF customer heavy_is_the_nikon, topic opening THEN say light_2-at-nikon
    support: 25
    probability: 0.5916
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2128, let-at-middle: 0.1048, what-at-middle: 0.0583, let_s_have_a_look-at-middle: 0.0324}
    source: compiled
    evidence: [camera-shop-0-000005#12, camera-shop-0-000117#5, camera-shop-0-000147#9]
  - rule: IF customer how_autofocus_sony, topic opening THEN say equipped_with_many_autofocus_points-at-sony
    support: 28
    probability: 0.6227
    alternatives: {how_can_i_help-at-middle: 0.1272, help-at-middle: 0.112, let-at-middle: 0.0704, what-at-middle: 0.0677}
    source: compiled
    evidence: [camera-shop-0-000040#7, camera-shop-0-000047#3, camera-shop-0-000108#10]
  - rule: IF customer alpha, topic opening THEN say full_of_artistic_modes_which_makes_it_great-at-sony
    support: 26
    probability: 0.614
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.0708, let-at-middle: 0.1536, nikon_the_sony_and_the_canon-at-middle: 0.0936, what-at-middle: 0.0681}
    source: compiled
    evidence: [camera-shop-0-000016#9, camera-shop-0-000086#14, camera-shop-0-000164#7]
  - rule: IF customer thank_2, topic opening THEN say how_can_i_help-at-middle
    support: 3
    probability: 0.3446
    alternatives: {help-at-middle: 0.3043, what-at-middle: 0.1444, how_cats_i_help-at-middle: 0.1063, let_me_know-at-middle: 0.1004}
    source: compiled
    evidence: [camera-shop-0-000026#1, camera-shop-0-000050#2, camera-shop-0-000772#1]
  - rule: IF customer camera_mirrorless, topic opening THEN say how_can_i_help-at-middle
    support: 6
    probability: 0.3911
    alternatives: {help-at-middle: 0.3455, what-at-middle: 0.1275, how_cats_i_help-at-middle: 0.1217, nikon_the_sony_and_the_canon-at-middle: 0.0142}
    source: compiled
    evidence: [camera-shop-0-000138#1, camera-shop-0-000376#1, camera-shop-0-000494#1]
  - rule: IF customer sony_light, topic opening THEN say light_2-at-sony
    support: 24
    probability: 0.6024
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.1906, let-at-middle: 0.1105, what-at-middle: 0.0621, let_s_have_a_look-at-middle: 0.0343}
    source: compiled
    evidence: [camera-shop-0-000000#7, camera-shop-0-000054#4, camera-shop-0-000081#7]
  - rule: IF customer bulb, topic opening THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 12
    probability: 0.3676
    alternatives: {equipped-at-canon: 0.2144, not_really_no-at-sony: 0.0919, nikon_the_sony_and_the_canon-at-middle: 0.2416, let-at-middle: 0.0846}
    source: compiled
    evidence: [camera-shop-0-000244#9, camera-shop-0-000245#5, camera-shop-0-000320#8]
  - rule: IF customer can_i_get, topic opening THEN say available-at-sony
    support: 5
    probability: 0.2273
    alternatives: {available_in_red-at-nikon: 0.2273, available-at-canon: 0.1818, available-at-nikon: 0.1364, let-at-middle: 0.1857}
    source: compiled
    evidence: [camera-shop-0-000002#6, camera-shop-0-000138#8, camera-shop-0-000194#13]
  - rule: IF customer much, topic opening THEN say thanks_2-at-sony
    support: 13
    probability: 0.3041
    alternatives: {thanks_2-at-nikon: 0.2339, thanks_2-at-canon: 0.0935, let_me_know-at-middle: 0.1869, let_me_know-at-counter: 0.1816}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000160#12, camera-shop-0-000166#12]
  - rule: IF customer modes_canon, topic opening THEN say one_is_full_of_preset_modes-at-sony
    support: 10
    probability: 0.3313
    alternatives: {not_really_no-at-canon: 0.1988, one_is_full_of_preset_modes-at-nikon: 0.1657, nikon_the_sony_and_the_canon-at-middle: 0.1611, let-at-middle: 0.1431}
    source: compiled
    evidence: [camera-shop-0-000105#12, camera-shop-0-000130#13, camera-shop-0-000144#8]
  - rule: IF customer can_that_one_do_long_exposure, topic opening THEN say able_to_do_long_exposures_one-at-sony
    support: 12
    probability: 0.3722
    alternatives: {able_to_do_long_exposures_one-at-canon: 0.2171, nikon_the_sony_and_the_canon-at-middle: 0.2164, let-at-middle: 0.1323, what-at-middle: 0.0619}
    source: compiled
    evidence: [camera-shop-0-000026#4, camera-shop-0-000054#6, camera-shop-0-000062#20]
  - rule: IF customer dslr, topic opening THEN say dslr_one-at-canon
    support: 11
    probability: 0.4196
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.1526, no_it_is_not_a_dslr-at-nikon: 0.0763, not_really_no-at-sony: 0.0763, nikon_the_sony_and_the_canon-at-middle: 0.2752}
    source: compiled
    evidence: [camera-shop-0-000062#13, camera-shop-0-000083#5, camera-shop-0-000101#5]
  - rule: IF customer come_in_pink_3, topic opening THEN say available_in_pink-at-nikon
    support: 9
    probability: 0.312
    alternatives: {no_it_is_not_available_in_pink-at-canon: 0.2773, not_really_no-at-canon: 0.104, not_really_no-at-sony: 0.104, nikon_the_sony_and_the_canon-at-middle: 0.2028}
    source: compiled
    evidence: [camera-shop-0-000045#10, camera-shop-0-000184#17, camera-shop-0-000309#8]
  - rule: IF customer canon, topic opening THEN say expensive_side-at-canon
    support: 18
    probability: 0.5597
    alternatives: {quite_heavy-at-canon: 0.0622, nikon_the_sony_and_the_canon-at-middle: 0.2027, let-at-middle: 0.1118, what-at-middle: 0.0637}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000094#10, camera-shop-0-000098#6]
  - rule: IF customer canon_modes, topic opening THEN say no_not_full_of_preset_modes-at-canon
    support: 15
    probability: 0.4806
    alternatives: {not_really_no-at-canon: 0.1602, nikon_the_sony_and_the_canon-at-middle: 0.1538, let-at-middle: 0.1211, what-at-middle: 0.0843}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer can_the_canon_eos_do_beauty_retouching, topic opening THEN say no_not_equipped_with_glamour_retouch_effects-at-canon
    support: 17
    probability: 0.4729
    alternatives: {not_really_no-at-canon: 0.1669, nikon_the_sony_and_the_canon-at-middle: 0.1946, let-at-middle: 0.097, what-at-middle: 0.0686}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer black, topic opening THEN say available-at-sony
    support: 15
    probability: 0.4722
    alternatives: {available-at-canon: 0.0945, available-at-nikon: 0.0945, nikon_the_sony_and_the_canon-at-middle: 0.2091, let-at-middle: 0.1298}
    source: compiled
    evidence: [camera-shop-0-000005#11, camera-shop-0-000031#10, camera-shop-0-000066#7]
  - rule: IF customer canon_a_dslr, topic opening THEN say dslr_one-at-canon
    support: 23
    probability: 0.5754
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.261, let-at-middle: 0.072, what-at-middle: 0.0688, let_s_have_a_look-at-middle: 0.0228}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer sony_full_manual_control, topic opening THEN say fully_manual_if_you_want-at-sony
    support: 22
    probability: 0.6027
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2033, let-at-middle: 0.1065, what-at-middle: 0.0549, let_s_have_a_look-at-middle: 0.0326}
    source: compiled
    evidence: [camera-shop-0-000051#5, camera-shop-0-000052#20, camera-shop-0-000460#3]
  - rule: IF customer much_2, topic opening THEN say thanks_2-at-nikon
    support: 7
    probability: 0.3197
    alternatives: {anything_else-at-nikon: 0.2284, thanks_2-at-canon: 0.137, what-at-sony: 0.137, let_me_know-at-middle: 0.1779}
    source: compiled
    evidence: [camera-shop-0-000007#25, camera-shop-0-000044#10, camera-shop-0-000236#11]
  - rule: IF customer thank_3, topic opening THEN say thanks_2-at-nikon
    support: 12
    probability: 0.3914
    alternatives: {thanks_2-at-canon: 0.1305, thanks_2-at-sony: 0.1305, let_me_know-at-middle: 0.1763, let_me_know-at-counter: 0.1714}
    source: compiled
    evidence: [camera-shop-0-000031#12, camera-shop-0-000057#10, camera-shop-0-000119#13]
  - rule: IF customer subject, topic opening THEN say how_can_i_help-at-middle
    support: 2
    probability: 0.1776
    alternatives: {help-at-middle: 0.1572, let-at-middle: 0.1407, what-at-middle: 0.0836, nikon_the_sony_and_the_canon-at-middle: 0.0639}
    source: compiled
    evidence: [camera-shop-0-000040#3, camera-shop-0-000257#1, camera-shop-0-000463#1]
  - rule: IF customer what_but_nikon, topic opening THEN say how_can_i_help-at-middle
    support: 10
    probability: 0.3926
    alternatives: {help-at-middle: 0.3467, what-at-middle: 0.1265, how_cats_i_help-at-middle: 0.1215, not_all_no-at-middle: 0.0127}
    source: compiled
    evidence: [camera-shop-0-000052#1, camera-shop-0-000106#1, camera-shop-0-000966#1]
  - rule: IF customer sony_mirrorless, topic opening THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.5818
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2286, let-at-middle: 0.1004, what-at-middle: 0.0577, let_s_have_a_look-at-middle: 0.0314}
    source: compiled
    evidence: [camera-shop-0-000044#6, camera-shop-0-000190#12, camera-shop-0-000221#17]
  - rule: IF customer nikon_come_colors, topic opening THEN say available_in_lots_of_colors-at-nikon
    support: 19
    probability: 0.5766
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2398, what-at-middle: 0.1138, let-at-middle: 0.0471, how_can_i_help-at-middle: 0.0227}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer how_easy, topic opening THEN say how_can_i_help-at-middle
    support: 2
    probability: 0.3884
    alternatives: {help-at-middle: 0.3429, what-at-middle: 0.1285, how_cats_i_help-at-middle: 0.12, nikon_the_sony_and_the_canon-at-middle: 0.0202}
    source: compiled
    evidence: [camera-shop-0-000535#1, camera-shop-0-001660#1]
  - rule: IF customer want_to_buy_the_eos, topic opening THEN say counter-at-canon
    support: 9
    probability: 0.4426
    alternatives: {counter-at-nikon: 0.1475, let-at-middle: 0.2443, what-at-counter: 0.0909, let_s_have_a_look-at-middle: 0.0746}
    source: compiled
    evidence: [camera-shop-0-000085#3, camera-shop-0-000115#11, camera-shop-0-000269#7]
  - rule: IF customer one_dslr, topic opening THEN say no_it_is_not_a_dslr-at-nikon
    support: 5
    probability: 0.2828
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.1697, not_really_no-at-sony: 0.1697, not_really_no-at-nikon: 0.1131, nikon_the_sony_and_the_canon-at-middle: 0.2646}
    source: compiled
    evidence: [camera-shop-0-000052#8, camera-shop-0-000197#4, camera-shop-0-000221#20]
  - rule: IF customer coolpix_a_dslr, topic opening THEN say no_it_is_not_a_dslr-at-nikon
    support: 13
    probability: 0.5223
    alternatives: {not_really_no-at-nikon: 0.0803, nikon_the_sony_and_the_canon-at-middle: 0.2416, let-at-middle: 0.0913, what-at-middle: 0.0645}
    source: compiled
    evidence: [camera-shop-0-000057#8, camera-shop-0-000320#4, camera-shop-0-000425#6]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want, topic opening THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 8
    probability: 0.3284
    alternatives: {canon_fully_manual_if_you_want-at-canon: 0.2874, let-at-middle: 0.2386, let_s_have_a_look-at-middle: 0.0731, what-at-counter: 0.0724}
    source: compiled
    evidence: [camera-shop-0-000007#27, camera-shop-0-000060#6, camera-shop-0-000238#20]
  - rule: IF customer able_to_do_long_exposures, topic opening THEN say want_the_canon_it_is_able-at-canon
    support: 5
    probability: 0.2606
    alternatives: {want_the_canon_it_is_able-at-sony: 0.2606, able_to_do_long_exposures_one-at-sony: 0.1564, nikon_the_sony_and_the_canon-at-middle: 0.224, let-at-middle: 0.0985}
    source: compiled
    evidence: [camera-shop-0-000004#6, camera-shop-0-000147#7, camera-shop-0-000187#13]
  - rule: IF customer come_in_silver_camera, topic opening THEN say available_silver-at-nikon
    support: 7
    probability: 0.374
    alternatives: {no_not_available_in_silver-at-canon: 0.2671, available_silver-at-sony: 0.1069, nikon_the_sony_and_the_canon-at-middle: 0.1401, what-at-middle: 0.1118}
    source: compiled
    evidence: [camera-shop-0-000049#19, camera-shop-0-000526#24, camera-shop-0-000556#7]
  - rule: IF customer art_filters_on_the_nikon, topic opening THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 9
    probability: 0.4842
    alternatives: {not_really_no-at-nikon: 0.1614, nikon_the_sony_and_the_canon-at-middle: 0.1514, let-at-middle: 0.1424, what-at-middle: 0.0606}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer control_manually_coolpix, topic opening THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 10
    probability: 0.5303
    alternatives: {not_really_no-at-nikon: 0.1061, nikon_the_sony_and_the_canon-at-middle: 0.18, let-at-middle: 0.1225, what-at-middle: 0.0612}
    source: compiled
    evidence: [camera-shop-0-000246#4, camera-shop-0-000464#3, camera-shop-0-000504#5]
  - rule: IF customer can_i_get_black, topic opening THEN say available-at-nikon
    support: 12
    probability: 0.5869
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2029, let-at-middle: 0.1163, what-at-middle: 0.0575, what-at-counter: 0.0365}
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer something_available_in_black_instead, topic opening THEN say sony_it_is_available_in_white-at-sony
    support: 10
    probability: 0.6331
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2355, what-at-middle: 0.0674, let-at-middle: 0.0367, how_can_i_help-at-middle: 0.0273}
    source: compiled
    evidence: [camera-shop-0-000025#4, camera-shop-0-000081#4, camera-shop-0-000223#4]
  - rule: IF customer come_tell, topic opening THEN say how_can_i_help-at-middle
    support: 3
    probability: 0.392
    alternatives: {help-at-middle: 0.3461, what-at-middle: 0.1274, how_cats_i_help-at-middle: 0.1211, not_all_no-at-middle: 0.0134}
    source: compiled
    evidence: [camera-shop-0-000024#1, camera-shop-0-000399#1, camera-shop-0-000677#1]
  - rule: IF customer something_equipped_with_many_autofocus_points, topic opening THEN say equipped_with_many_autofocus_points_sony-at-sony
    support: 5
    probability: 0.3718
    alternatives: {want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon: 0.2231, equipped_with_many_autofocus_points_sony-at-nikon: 0.1487, nikon_the_sony_and_the_canon-at-middle: 0.1815, let_me_know-at-middle: 0.0749}
    source: compiled
    evidence: [camera-shop-0-000491#4, camera-shop-0-000510#6, camera-shop-0-001183#3]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic opening THEN say no_it_is_not_a_mirrorless_camera-at-canon
    support: 7
    probability: 0.4324
    alternatives: {not_really_no-at-canon: 0.1853, nikon_the_sony_and_the_canon-at-middle: 0.203, let-at-middle: 0.1162, what-at-middle: 0.063}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer point_and_shoot_sony, topic opening THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 10
    probability: 0.5646
    alternatives: {not_really_no-at-sony: 0.1129, let-at-middle: 0.1709, nikon_the_sony_and_the_canon-at-middle: 0.0941, let_s_have_a_look-at-middle: 0.0575}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000605#10, camera-shop-0-000866#7]
  - rule: IF customer nikon_mirrorless, topic opening THEN say no_it_is_not_a_mirrorless_camera-at-nikon
    support: 10
    probability: 0.4315
    alternatives: {not_really_no-at-nikon: 0.1726, nikon_the_sony_and_the_canon-at-middle: 0.2239, let-at-middle: 0.1114, what-at-middle: 0.0607}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer something_great_at_high_iso_instead, topic opening THEN say canon_is_the_one_that_is_great_at_high_iso-at-canon
    support: 6
    probability: 0.4194
    alternatives: {great_at_high_iso_which_makes_it_suitable-at-canon: 0.2096, let-at-middle: 0.172, nikon_the_sony_and_the_canon-at-middle: 0.1461, let_s_have_a_look-at-middle: 0.0529}
    source: compiled
    evidence: [camera-shop-0-001013#2]
  - rule: IF customer shot_photos_canon, topic opening THEN say sony_2-at-sony
    support: 2
    probability: 0.3206
    alternatives: {thanks_2-at-nikon: 0.3206, how_can_i_help-at-middle: 0.1387, help-at-middle: 0.1225, nikon_the_sony_and_the_canon-at-middle: 0.0976}
    source: compiled
    evidence: [camera-shop-0-000239#1, camera-shop-0-000611#2]
  - rule: IF customer tell_he_about, topic opening THEN say sony_2-at-sony
    support: 5
    probability: 0.3314
    alternatives: {nikon_2-at-nikon: 0.2651, nikon_the_sony_and_the_canon-at-middle: 0.2027, what-at-middle: 0.148, how_can_i_help-at-middle: 0.0528}
    source: compiled
    evidence: [camera-shop-0-000569#3, camera-shop-0-000595#3, camera-shop-0-000657#4]
  - rule: IF customer one_expensive_side, topic opening THEN say expensive_side-at-canon
    support: 5
    probability: 0.3228
    alternatives: {want_the_canon_it_is_on_the_expensive_side-at-canon: 0.3228, nikon_the_sony_and_the_canon-at-middle: 0.2209, let-at-middle: 0.0708, what-at-middle: 0.0627}
    source: compiled
    evidence: [camera-shop-0-000001#7, camera-shop-0-000088#21, camera-shop-0-000464#4]
  - rule: IF customer heavy, topic opening THEN say quite_heavy-at-canon
    support: 5
    probability: 0.4613
    alternatives: {no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.1845, let-at-middle: 0.1649, nikon_the_sony_and_the_canon-at-middle: 0.1299, what-at-middle: 0.0595}
    source: compiled
    evidence: [camera-shop-0-000170#7, camera-shop-0-000258#7, camera-shop-0-000680#12]
  - rule: IF customer how_heavy_is_the_canon, topic opening THEN say no_not_very_light-at-canon
    support: 6
    probability: 0.4794
    alternatives: {not_really_no-at-canon: 0.1598, nikon_the_sony_and_the_canon-at-middle: 0.1811, let-at-middle: 0.1124, what-at-middle: 0.0673}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer later_exposure, topic opening THEN say how_can_i_help-at-middle
    support: 3
    probability: 0.3568
    alternatives: {help-at-middle: 0.315, what-at-middle: 0.1338, how_cats_i_help-at-middle: 0.1101, nikon_the_sony_and_the_canon-at-middle: 0.0807}
    source: compiled
    evidence: [camera-shop-0-000315#1, camera-shop-0-000469#1, camera-shop-0-001151#1]
  - rule: IF customer purple_nikon, topic opening THEN say available_in_purple-at-nikon
    support: 8
    probability: 0.6065
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.1869, let-at-middle: 0.1077, what-at-middle: 0.0654, let_s_have_a_look-at-middle: 0.0335}
    source: compiled
    evidence: [camera-shop-0-000007#41, camera-shop-0-000026#13, camera-shop-0-000112#3]
  - rule: IF customer canon_have_bulb, topic opening THEN say equipped-at-canon
    support: 10
    probability: 0.5641
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2404, let_me_shot-at-middle: 0.1063, what-at-middle: 0.0573, let-at-middle: 0.032}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer point_any_shoot, topic opening THEN say point_and_shoot_camera-at-nikon
    support: 4
    probability: 0.4511
    alternatives: {not_really_no-at-canon: 0.2255, let-at-middle: 0.1766, nikon_the_sony_and_the_canon-at-middle: 0.0894, let_s_have_a_look-at-middle: 0.0574}
    source: compiled
    evidence: [camera-shop-0-000300#5, camera-shop-0-000432#11, camera-shop-0-000675#6]
  - rule: IF customer sony_come_in_white, topic opening THEN say available_in_white-at-sony
    support: 9
    probability: 0.6552
    alternatives: {let-at-middle: 0.1224, nikon_the_sony_and_the_canon-at-middle: 0.0865, what-at-middle: 0.0761, how_can_i_help-at-middle: 0.0598}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000088#8, camera-shop-0-000146#3]
  - rule: IF customer nikon_bulb, topic opening THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.6012
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2013, let-at-middle: 0.082, what-at-middle: 0.0609, let_me_shot-at-middle: 0.0547}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer thank_which, topic opening THEN say thanks_2-at-canon
    support: 6
    probability: 0.3536
    alternatives: {thanks_2-at-sony: 0.2357, let_me_know-at-middle: 0.1764, let_me_know-at-counter: 0.1714, nikon_the_sony_and_the_canon-at-middle: 0.0629}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer thank_about, topic opening THEN say thanks_2-at-sony
    support: 2
    probability: 0.3149
    alternatives: {time-at-nikon: 0.3149, let_me_know-at-middle: 0.1345, let_me_know-at-counter: 0.1307, nikon_the_sony_and_the_canon-at-middle: 0.1051}
    source: compiled
    evidence: [camera-shop-0-000070#8, camera-shop-0-000303#9, camera-shop-0-000414#15]
  - rule: IF customer one_that_is_more_full_modes, topic opening THEN say sony_full_modes-at-sony
    support: 6
    probability: 0.6578
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.1843, let-at-middle: 0.0803, what-at-middle: 0.0517, let_s_have_a_look-at-middle: 0.0258}
    source: compiled
    evidence: [camera-shop-0-000194#12, camera-shop-0-000448#10, camera-shop-0-000581#18]
  - rule: IF customer one_come_in_black, topic opening THEN say available-at-canon
    support: 6
    probability: 0.4523
    alternatives: {available-at-nikon: 0.1508, nikon_the_sony_and_the_canon-at-middle: 0.2284, let-at-middle: 0.1057, what-at-middle: 0.0628}
    source: compiled
    evidence: [camera-shop-0-000296#7, camera-shop-0-000581#10, camera-shop-0-000625#10]
  - rule: IF customer sony_have_a_full_frame_sensor, topic opening THEN say no_not_a_full_frame_camera-at-sony
    support: 7
    probability: 0.5085
    alternatives: {not_really_no-at-sony: 0.1453, nikon_the_sony_and_the_canon-at-middle: 0.1793, let-at-middle: 0.1063, what-at-middle: 0.0606}
    source: compiled
    evidence: [camera-shop-0-000428#5, camera-shop-0-000546#3, camera-shop-0-000712#11]
  - rule: IF customer points, topic opening THEN say how_can_i_help-at-middle
    support: 4
    probability: 0.3669
    alternatives: {help-at-middle: 0.3242, what-at-middle: 0.1209, how_cats_i_help-at-middle: 0.1139, let-at-middle: 0.0714}
    source: compiled
    evidence: [camera-shop-0-000006#1, camera-shop-0-000012#1, camera-shop-0-000030#1]
  - rule: IF customer white_version_of_the_nikon, topic opening THEN say no_not_available_in_white-at-nikon
    support: 5
    probability: 0.4576
    alternatives: {not_really_no-at-nikon: 0.183, nikon_the_sony_and_the_canon-at-middle: 0.1693, let-at-middle: 0.1197, what-at-middle: 0.0704}
    source: compiled
    evidence: [camera-shop-0-000369#7, camera-shop-0-000651#5, camera-shop-0-000722#8]
  - rule: IF customer can_it_do_bulb_exposures, topic opening THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 3
    probability: 0.2875
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.1917, not_really_no-at-sony: 0.1917, nikon_the_sony_and_the_canon-at-middle: 0.2242, let-at-middle: 0.105}
    source: compiled
    evidence: [camera-shop-0-000016#24, camera-shop-0-000080#8, camera-shop-0-000241#2]
  - rule: IF customer coolpix_come, topic opening THEN say available_in_pink-at-nikon
    support: 8
    probability: 0.6254
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.1383, what-at-middle: 0.1038, let-at-middle: 0.068, how_can_i_help-at-middle: 0.0645}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer can_i_get_black_2, topic opening THEN say available-at-canon
    support: 5
    probability: 0.5866
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2158, let-at-middle: 0.1046, what-at-middle: 0.0609, let_s_have_a_look-at-middle: 0.032}
    source: compiled
    evidence: [camera-shop-0-000251#2, camera-shop-0-001209#22, camera-shop-0-001348#25]
  - rule: IF customer sony_black, topic opening THEN say available-at-sony
    support: 7
    probability: 0.603
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.1847, let-at-middle: 0.118, what-at-middle: 0.0574, what-at-counter: 0.0369}
    source: compiled
    evidence: [camera-shop-0-000086#19, camera-shop-0-000134#2, camera-shop-0-000194#21]
  - rule: IF customer if, topic opening THEN say how_can_i_help-at-middle
    support: 3
    probability: 0.3562
    alternatives: {help-at-middle: 0.3145, what-at-middle: 0.1336, how_cats_i_help-at-middle: 0.11, nikon_the_sony_and_the_canon-at-middle: 0.0823}
    source: compiled
    evidence: [camera-shop-0-000357#1, camera-shop-0-000466#3, camera-shop-0-001105#1]
  - rule: IF customer you, topic opening THEN say anything_else-at-nikon
    support: 2
    probability: 0.2745
    alternatives: {thanks_2-at-nikon: 0.2745, how_can_i_help-at-middle: 0.2044, help-at-middle: 0.1805, what-at-middle: 0.0661}
    source: compiled
    evidence: [camera-shop-0-000508#1]
  - rule: IF customer and, topic opening THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 2
    probability: 0.5119
    alternatives: {how_can_i_help-at-middle: 0.1942, help-at-middle: 0.1715, what-at-middle: 0.0624, how_cats_i_help-at-middle: 0.06}
    source: compiled
    evidence: [camera-shop-0-001551#1]
  - rule: IF customer canon_weigh_a_lot, topic opening THEN say quite_heavy-at-canon
    support: 7
    probability: 0.6165
    alternatives: {let-at-middle: 0.1674, nikon_the_sony_and_the_canon-at-middle: 0.1001, let_s_have_a_look-at-middle: 0.0603, what-at-middle: 0.0557}
    source: compiled
    evidence: [camera-shop-0-000789#6, camera-shop-0-000831#5, camera-shop-0-000920#9]
  - rule: IF customer say_, topic opening THEN say how_can_i_help-at-middle
    support: 2
    probability: 0.3918
    alternatives: {help-at-middle: 0.3458, what-at-middle: 0.1281, how_cats_i_help-at-middle: 0.1211, not_all_no-at-middle: 0.0133}
    source: compiled
    evidence: [camera-shop-0-000363#1, camera-shop-0-001027#1]
  - rule: IF customer many_outdoors_points, topic opening THEN say equipped_with_many_autofocus_points-at-sony
    support: 4
    probability: 0.6066
    alternatives: {how_can_i_help-at-middle: 0.1227, help-at-middle: 0.1082, nikon_the_sony_and_the_canon-at-middle: 0.0881, what-at-middle: 0.0744}
    source: compiled
    evidence: [camera-shop-0-000505#11, camera-shop-0-000581#17, camera-shop-0-000907#17]
  - rule: IF customer night_iso, topic opening THEN say great_at_high_iso_which_makes_it_suitable-at-canon
    support: 2
    probability: 0.5113
    alternatives: {how_can_i_help-at-middle: 0.1945, help-at-middle: 0.1717, what-at-middle: 0.0624, how_cats_i_help-at-middle: 0.0601}
    source: compiled
    evidence: [camera-shop-0-001785#1]
  - rule: IF customer thanks, topic opening THEN say thanks_2-at-sony
    support: 3
    probability: 0.2034
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.1074, not_all_no-at-middle: 0.1061, what-at-middle: 0.059, let-at-middle: 0.0262}
    source: compiled
    evidence: [camera-shop-0-000522#4, camera-shop-0-000580#15, camera-shop-0-000829#9]
  - rule: IF customer i, topic opening THEN say anything_else-at-sony
    support: 3
    probability: 0.5457
    alternatives: {how_can_i_help-at-middle: 0.1504, help-at-middle: 0.1329, nikon_the_sony_and_the_canon-at-middle: 0.0982, what-at-middle: 0.0728}
    source: compiled
    evidence: [camera-shop-0-000248#3, camera-shop-0-001899#1]
  - rule: IF customer i_2, topic opening THEN say anything_else-at-nikon
    support: 2
    probability: 0.614
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.1637, let-at-middle: 0.1276, what-at-middle: 0.0555, what-at-counter: 0.0393}
    source: compiled
    evidence: [camera-shop-0-000232#4, camera-shop-0-000526#13, camera-shop-0-001324#21]
  - rule: IF customer one_come_in_fine, topic opening THEN say available_in_pink-at-nikon
    support: 2
    probability: 0.6244
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.1454, what-at-middle: 0.0794, how_can_i_help-at-middle: 0.0781, let-at-middle: 0.0727}
    source: compiled
    evidence: [camera-shop-0-000226#4, camera-shop-0-000605#8, camera-shop-0-001426#4]
  - rule: IF customer uh, topic opening THEN say anything_else-at-sony
    support: 3
    probability: 0.6291
    alternatives: {let-at-middle: 0.1097, let_me_know-at-middle: 0.1033, let_me_know-at-counter: 0.1004, nikon_the_sony_and_the_canon-at-middle: 0.0575}
    source: compiled
    evidence: [camera-shop-0-000015#7, camera-shop-0-000016#12, camera-shop-0-000307#9]
  - rule: IF customer thank_you_everyday_much, topic opening THEN say thanks_2-at-canon
    support: 2
    probability: 0.6077
    alternatives: {let_me_know-at-middle: 0.1442, let_me_know-at-counter: 0.1402, nikon_the_sony_and_the_canon-at-middle: 0.0553, not_all_no-at-middle: 0.0527}
    source: compiled
    evidence: [camera-shop-0-000590#14, camera-shop-0-000819#23, camera-shop-0-001288#7]
  - rule: IF customer proper_mostly_camera, topic opening THEN say no_it_is_not_a_dslr-at-nikon
    support: 2
    probability: 0.6009
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.221, let-at-middle: 0.0677, what-at-middle: 0.0598, let_me_know-at-middle: 0.0506}
    source: compiled
    evidence: [camera-shop-0-000021#7, camera-shop-0-000836#6, camera-shop-0-000897#13]
  - rule: IF silence, topic opening THEN say wait-at-counter
    support: 4387
    probability: 0.6737
    alternatives: {what-at-middle: 0.0884, let-at-middle: 0.0803, how_can_i_help-at-middle: 0.0788, what_kind_of_photos_do_you_like_to_take-at-middle: 0.0759}
    source: compiled
    evidence: [camera-shop-0-000004#2, camera-shop-0-000007#3, camera-shop-0-000008#2]
  - rule: IF unknown, topic opening THEN say let-at-middle
    support: 126
    probability: 0.2262
    alternatives: {how_can_i_help-at-middle: 0.1762, help-at-middle: 0.1556, nikon_the_sony_and_the_canon-at-middle: 0.1117, what-at-middle: 0.0952}
    source: compiled
    evidence: [camera-shop-0-000014#3, camera-shop-0-000028#1, camera-shop-0-000030#2]
  # topic canon (its words: canon, eos)
  - rule: IF customer family_pictures, topic canon THEN say let-at-canon
    support: 539
    probability: 0.4428
    alternatives: {not_really_no-at-canon: 0.2427, not_all_no-at-canon: 0.1105, canon_2-at-canon: 0.1054, one_of_our_most_popular_models-at-canon: 0.0986}
    source: compiled
    evidence: [camera-shop-0-000007#15, camera-shop-0-000025#7, camera-shop-0-000079#8]
  - rule: IF customer thank, topic canon THEN say thanks_3-at-canon
    support: 495
    probability: 0.2963
    alternatives: {how_can_i_help-at-canon: 0.1027, could_for_coming-at-canon: 0.097, not_really_no-at-canon: 0.2634, let-at-canon: 0.2405}
    source: compiled
    evidence: [camera-shop-0-000019#4, camera-shop-0-000129#8, camera-shop-0-000149#8]
  - rule: IF customer think_about, topic canon THEN say what_kind_of_photos_do_you_like_to_take-at-canon
    support: 73
    probability: 0.3022
    alternatives: {counter_2-at-canon: 0.1008, often_course-at-canon: 0.0752, canon_2-at-canon: 0.2815, one_of_our_most_popular_models-at-canon: 0.2403}
    source: compiled
    evidence: [camera-shop-0-000294#5, camera-shop-0-000411#18, camera-shop-0-000893#17]
  - rule: IF customer huh_or_see, topic canon THEN say anything_else-at-canon
    support: 565
    probability: 0.6068
    alternatives: {what-at-canon: 0.3165, what_kind_of_photos_do_you_like_to_take-at-canon: 0.0359, not_really_no-at-canon: 0.0293, not_all_no-at-canon: 0.0115}
    source: compiled
    evidence: [camera-shop-0-000007#33, camera-shop-0-000007#37, camera-shop-0-000018#6]
  - rule: IF customer camera, topic canon THEN say nikon_the_sony_and_the_canon-at-middle
    support: 376
    probability: 0.6407
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.1943, not_really_no-at-canon: 0.0693, canon_2-at-canon: 0.0501, one_of_our_most_popular_models-at-canon: 0.0457}
    source: compiled
    evidence: [camera-shop-0-000518#6, camera-shop-0-001239#12, camera-shop-0-001689#3]
  - rule: IF customer good_afternoon, topic canon THEN say how_can_i_help-at-middle
    support: 407
    probability: 0.7949
    alternatives: {not_really_no-at-canon: 0.0818, canon_2-at-canon: 0.046, one_of_our_most_popular_models-at-canon: 0.0402, not_all_no-at-canon: 0.0371}
    source: compiled
    evidence: [camera-shop-0-000049#13, camera-shop-0-000206#5, camera-shop-0-000225#5]
  - rule: IF customer hi, topic canon THEN say how_can_i_help-at-middle
    support: 407
    probability: 0.799
    alternatives: {not_really_no-at-canon: 0.0777, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.053, let-at-canon: 0.0357, not_all_no-at-canon: 0.0346}
    source: compiled
    evidence: [camera-shop-0-000000#1, camera-shop-0-000001#1, camera-shop-0-000003#1]
  - rule: IF customer thank_much_or_excuse_or_help, topic canon THEN say not_really_no-at-canon
    support: 42
    probability: 0.0929
    alternatives: {canon_2-at-canon: 0.0509, anything_else-at-canon: 0.0509, one_of_our_most_popular_models-at-canon: 0.0449, not_all_no-at-canon: 0.0414}
    source: compiled
    evidence: [camera-shop-0-000007#28, camera-shop-0-000049#9, camera-shop-0-000049#12]
  - rule: IF customer about, topic canon THEN say canon_2-at-canon
    support: 316
    probability: 0.4123
    alternatives: {one_of_our_most_popular_models-at-canon: 0.3207, not_suitable_in_white-at-canon: 0.1033, not_real_no-at-canon: 0.0907, not_all_no-at-canon: 0.0491}
    source: compiled
    evidence: [camera-shop-0-000000#3, camera-shop-0-000028#15, camera-shop-0-000029#2]
  - rule: IF customer about_the_nikon, topic canon THEN say canon_2-at-canon
    support: 311
    probability: 0.4143
    alternatives: {one_of_our_most_popular_models-at-canon: 0.3222, not_suitable_in_white-at-canon: 0.1034, not_real_no-at-canon: 0.0912, not_all_no-at-canon: 0.0486}
    source: compiled
    evidence: [camera-shop-0-000266#3, camera-shop-0-000471#4, camera-shop-0-000536#9]
  - rule: IF customer point_and_shoot, topic canon THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 210
    probability: 0.3595
    alternatives: {not_really_no-at-canon: 0.3491, not_all_no-at-canon: 0.1252, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.0835, no_not_full_of_preset_modes-at-canon: 0.0826}
    source: compiled
    evidence: [camera-shop-0-000007#14, camera-shop-0-000025#10, camera-shop-0-000045#6]
  - rule: IF customer about_the_sony, topic canon THEN say canon_2-at-canon
    support: 273
    probability: 0.4131
    alternatives: {one_of_our_most_popular_models-at-canon: 0.3213, not_suitable_in_white-at-canon: 0.1035, not_real_no-at-canon: 0.0911, not_all_no-at-canon: 0.0492}
    source: compiled
    evidence: [camera-shop-0-000302#7, camera-shop-0-001288#5]
  - rule: IF customer how_autofocus, topic canon THEN say not_really_no-at-canon
    support: 98
    probability: 0.359
    alternatives: {no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.3235, not_all_no-at-canon: 0.1376, no_not_full_of_preset_modes-at-canon: 0.0907, no_it_is_not_quite_cheap-at-canon: 0.0891}
    source: compiled
    evidence: [camera-shop-0-000002#7, camera-shop-0-000007#13, camera-shop-0-000022#18]
  - rule: IF customer hi_2, topic canon THEN say how_can_i_help-at-middle
    support: 218
    probability: 0.7432
    alternatives: {canon_2-at-canon: 0.0782, not_really_no-at-canon: 0.0767, one_of_our_most_popular_models-at-canon: 0.0649, not_all_no-at-canon: 0.037}
    source: compiled
    evidence: [camera-shop-0-000182#12, camera-shop-0-000388#3, camera-shop-0-000537#5]
  - rule: IF customer control_manually, topic canon THEN say fully_manual_if_you_want-at-canon
    support: 207
    probability: 0.5072
    alternatives: {one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.2883, not_really_no-at-canon: 0.0975, full_frame_camera-at-canon: 0.0634, not_all_no-at-canon: 0.0436}
    source: compiled
    evidence: [camera-shop-0-000039#4, camera-shop-0-000058#7, camera-shop-0-000105#20]
  - rule: IF customer iso, topic canon THEN say great_at_high_iso_which_makes_it_suitable-at-canon
    support: 143
    probability: 0.4624
    alternatives: {not_really_no-at-canon: 0.2101, which_makes_it_good_or_art_school-at-canon: 0.1749, not_all_no-at-canon: 0.0799, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.0727}
    source: compiled
    evidence: [camera-shop-0-000037#11, camera-shop-0-000057#5, camera-shop-0-000070#4]
  - rule: IF customer artistic_modes, topic canon THEN say not_really_no-at-canon
    support: 65
    probability: 0.2991
    alternatives: {no_it_is_not_full_of_artistic_modes-at-canon: 0.2666, no_not_full_of_preset_modes-at-canon: 0.1266, not_all_no-at-canon: 0.1208, lot_really_no-at-canon: 0.101}
    source: compiled
    evidence: [camera-shop-0-000001#8, camera-shop-0-000007#34, camera-shop-0-000014#4]
  - rule: IF customer ll, topic canon THEN say ring_you_up_at_the_counter-at-canon
    support: 127
    probability: 0.3255
    alternatives: {canon_2-at-canon: 0.2027, not_really_no-at-canon: 0.1772, one_of_our_most_popular_models-at-canon: 0.1725, let-at-canon: 0.1222}
    source: compiled
    evidence: [camera-shop-0-000002#10, camera-shop-0-000021#12, camera-shop-0-000026#15]
  - rule: IF customer cheap, topic canon THEN say not_really_no-at-canon
    support: 55
    probability: 0.2928
    alternatives: {no_it_is_not_quite_cheap-at-canon: 0.21, not_all_no-at-canon: 0.1035, no_not_very_light-at-canon: 0.0985, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.0857}
    source: compiled
    evidence: [camera-shop-0-000025#11, camera-shop-0-000079#14, camera-shop-0-000094#21]
  - rule: IF customer purple, topic canon THEN say not_really_no-at-canon
    support: 46
    probability: 0.2207
    alternatives: {no_it_is_not_available-at-canon: 0.1949, available-at-canon: 0.1145, no_it_is_not_available_in_red-at-canon: 0.1061, not_all_no-at-canon: 0.0834}
    source: compiled
    evidence: [camera-shop-0-000007#36, camera-shop-0-000018#3, camera-shop-0-000053#4]
  - rule: IF customer ll_canon, topic canon THEN say ring_you_up_at_the_counter-at-canon
    support: 106
    probability: 0.2681
    alternatives: {not_suitable_in_white-at-canon: 0.1425, one_of_our_most_popular_models-at-canon: 0.247, not_really_no-at-canon: 0.2111, able_to_do_long_exposures_one-at-canon: 0.1312}
    source: compiled
    evidence: [camera-shop-0-000361#6, camera-shop-0-000382#9, camera-shop-0-000385#4]
  - rule: IF customer weigh_a_lot_or_expensive, topic canon THEN say not_really_no-at-canon
    support: 32
    probability: 0.1144
    alternatives: {expensive_side-at-canon: 0.0905, not_all_no-at-canon: 0.0451, great_at_high_iso_which_makes_it_suitable-at-canon: 0.0389, quite_heavy-at-canon: 0.0378}
    source: compiled
    evidence: [camera-shop-0-000057#6, camera-shop-0-000250#12, camera-shop-0-000381#3]
  - rule: IF customer preset_modes, topic canon THEN say not_really_no-at-canon
    support: 62
    probability: 0.2796
    alternatives: {no_not_full_of_preset_modes-at-canon: 0.2259, not_all_no-at-canon: 0.1287, no_it_is_not_full_of_artistic_modes-at-canon: 0.1144, lot_really_no-at-canon: 0.0917}
    source: compiled
    evidence: [camera-shop-0-000006#6, camera-shop-0-000029#3, camera-shop-0-000040#6]
  - rule: IF customer look, topic canon THEN say let_me_know-at-middle
    support: 105
    probability: 0.6755
    alternatives: {let_me_know-at-counter: 0.1479, not_really_no-at-canon: 0.0803, canon_2-at-canon: 0.0516, one_of_our_most_popular_models-at-canon: 0.0447}
    source: compiled
    evidence: [camera-shop-0-000044#7, camera-shop-0-000117#10, camera-shop-0-000264#5]
  - rule: IF customer modes, topic canon THEN say not_really_no-at-canon
    support: 50
    probability: 0.2575
    alternatives: {no_not_full_of_preset_modes-at-canon: 0.2502, not_all_no-at-canon: 0.1246, no_it_is_not_full_of_artistic_modes-at-canon: 0.1127, lot_really_no-at-canon: 0.0889}
    source: compiled
    evidence: [camera-shop-0-000062#9, camera-shop-0-000125#5, camera-shop-0-000151#8]
  - rule: IF customer buy, topic canon THEN say ring_you_up_at_the_counter-at-canon
    support: 104
    probability: 0.2912
    alternatives: {canon_2-at-canon: 0.2047, not_really_no-at-canon: 0.2016, one_of_our_most_popular_models-at-canon: 0.1745, let-at-canon: 0.128}
    source: compiled
    evidence: [camera-shop-0-000006#11, camera-shop-0-000016#26, camera-shop-0-000051#9]
  - rule: IF customer no_idea_yet_or_not_sure, topic canon THEN say canon_2-at-canon
    support: 12
    probability: 0.2417
    alternatives: {not_really_no-at-canon: 0.2331, one_of_our_most_popular_models-at-canon: 0.2023, let-at-canon: 0.1763, fully_manual_if_you_want-at-canon: 0.1358}
    source: compiled
    evidence: [camera-shop-0-000077#4, camera-shop-0-000079#3, camera-shop-0-000181#3]
  - rule: IF customer come_in_silver, topic canon THEN say no_not_available_in_silver-at-canon
    support: 109
    probability: 0.3311
    alternatives: {not_really_no-at-canon: 0.2734, no_it_is_not_available_in_pink-at-canon: 0.1125, no_it_is_not_available-at-canon: 0.1016, not_all_no-at-canon: 0.1016}
    source: compiled
    evidence: [camera-shop-0-000077#17, camera-shop-0-000177#6, camera-shop-0-000238#13]
  - rule: IF customer can_this_do_beauty_retouching, topic canon THEN say not_really_no-at-canon
    support: 43
    probability: 0.3475
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-canon: 0.307, not_all_no-at-canon: 0.128, lot_really_no-at-canon: 0.1239, no_not_full_of_preset_modes-at-canon: 0.0937}
    source: compiled
    evidence: [camera-shop-0-000007#35, camera-shop-0-000048#7, camera-shop-0-000062#12]
  - rule: IF customer retouch_effects, topic canon THEN say no_not_equipped_with_glamour_retouch_effects-at-canon
    support: 101
    probability: 0.375
    alternatives: {not_really_no-at-canon: 0.3101, lot_really_no-at-canon: 0.1232, not_all_no-at-canon: 0.1118, no_not_full_of_preset_modes-at-canon: 0.0799}
    source: compiled
    evidence: [camera-shop-0-000007#29, camera-shop-0-000058#13, camera-shop-0-000088#5]
  - rule: IF customer red, topic canon THEN say not_really_no-at-canon
    support: 36
    probability: 0.2534
    alternatives: {no_it_is_not_available_in_red-at-canon: 0.1758, no_it_is_not_available-at-canon: 0.1274, available-at-canon: 0.117, not_all_no-at-canon: 0.0957}
    source: compiled
    evidence: [camera-shop-0-000007#32, camera-shop-0-000042#17, camera-shop-0-000092#2]
  - rule: IF customer camera_or_one, topic canon THEN say not_really_no-at-canon
    support: 29
    probability: 0.1453
    alternatives: {quite_heavy-at-canon: 0.0781, full_frame_camera-at-canon: 0.0632, not_all_no-at-canon: 0.0569, fully_manual_if_you_want-at-canon: 0.0568}
    source: compiled
    evidence: [camera-shop-0-000028#16, camera-shop-0-000077#18, camera-shop-0-000078#6]
  - rule: IF customer come_in_white, topic canon THEN say not_really_no-at-canon
    support: 36
    probability: 0.219
    alternatives: {no_not_available_in_white-at-canon: 0.1313, not_all_no-at-canon: 0.0998, no_it_is_not_available-at-canon: 0.0713, now_unfortunately_this_one_is_not_available-at-canon: 0.0663}
    source: compiled
    evidence: [camera-shop-0-000130#16, camera-shop-0-000153#3, camera-shop-0-000203#2]
  - rule: IF customer camera_in_black, topic canon THEN say available-at-canon
    support: 87
    probability: 0.3794
    alternatives: {not_really_no-at-canon: 0.1884, no_it_is_not_available-at-canon: 0.183, no_it_is_not_available_in_red-at-canon: 0.1656, no_not_available_in_lots_of_colors-at-canon: 0.0805}
    source: compiled
    evidence: [camera-shop-0-000007#12, camera-shop-0-000022#16, camera-shop-0-000109#11]
  - rule: IF customer full_frame, topic canon THEN say full_frame_camera-at-canon
    support: 77
    probability: 0.5702
    alternatives: {not_really_no-at-canon: 0.1769, fully_manual_if_you_want-at-canon: 0.0912, light_2-at-canon: 0.0882, great_ring_you_but_at_the_counter-at-canon: 0.0736}
    source: compiled
    evidence: [camera-shop-0-000007#38, camera-shop-0-000039#6, camera-shop-0-000086#4]
  - rule: IF customer can_long_exposure, topic canon THEN say able_to_do_long_exposures_one-at-canon
    support: 91
    probability: 0.6675
    alternatives: {not_all_no-at-canon: 0.0935, equipped-at-canon: 0.0998, not_really_no-at-canon: 0.0942, fully_manual_if_you_want-at-canon: 0.045}
    source: compiled
    evidence: [camera-shop-0-000192#11, camera-shop-0-000208#5, camera-shop-0-000221#6]
  - rule: IF customer full_frame_sensor, topic canon THEN say full_frame_camera-at-canon
    support: 65
    probability: 0.5138
    alternatives: {not_really_no-at-canon: 0.1719, fully_manual_if_you_want-at-canon: 0.0876, light_2-at-canon: 0.0812, great_at_high_iso_which_makes_it_suitable-at-canon: 0.0672}
    source: compiled
    evidence: [camera-shop-0-000029#4, camera-shop-0-000117#13, camera-shop-0-000278#13]
  - rule: IF customer come_in_pink, topic canon THEN say no_it_is_not_available_in_pink-at-canon
    support: 75
    probability: 0.2552
    alternatives: {not_really_no-at-canon: 0.2505, now_unfortunately_this_one_is_not_available-at-canon: 0.1192, no_not_available_in_silver-at-canon: 0.1049, not_all_no-at-canon: 0.094}
    source: compiled
    evidence: [camera-shop-0-000088#4, camera-shop-0-000182#3, camera-shop-0-000229#9]
  - rule: IF customer how_heavy, topic canon THEN say not_really_no-at-canon
    support: 28
    probability: 0.2727
    alternatives: {no_not_very_light-at-canon: 0.2245, quite_heavy-at-canon: 0.1159, no_it_is_not_quite_cheap-at-canon: 0.1024, not_all_no-at-canon: 0.0944}
    source: compiled
    evidence: [camera-shop-0-000062#11, camera-shop-0-000070#5, camera-shop-0-000109#10]
  - rule: IF customer one_that_is_more_available, topic canon THEN say want_quite_cheap-at-nikon
    support: 19
    probability: 0.3096
    alternatives: {sony_full_modes-at-sony: 0.2692, sony_is_the_one-at-sony: 0.133, sony_is_the_one-at-nikon: 0.1262, not_all_no-at-canon: 0.162}
    source: compiled
    evidence: [camera-shop-0-000923#5, camera-shop-0-001009#18]
  - rule: IF customer can_this_do_long_exposure, topic canon THEN say able_to_do_long_exposures_one-at-canon
    support: 70
    probability: 0.5949
    alternatives: {not_really_no-at-canon: 0.1335, equipped-at-canon: 0.1053, not_all_no-at-canon: 0.1028, fully_manual_if_you_want-at-canon: 0.0635}
    source: compiled
    evidence: [camera-shop-0-000058#9, camera-shop-0-000229#24, camera-shop-0-000338#8]
  - rule: IF customer mirrorless_cameras, topic canon THEN say not_really_no-at-canon
    support: 21
    probability: 0.2955
    alternatives: {no_it_is_not_a_mirrorless_camera-at-canon: 0.2044, not_all_no-at-canon: 0.1121, no_it_is_not_quite_cheap-at-canon: 0.084, expensive_side-at-canon: 0.083}
    source: compiled
    evidence: [camera-shop-0-000007#16, camera-shop-0-000018#4, camera-shop-0-000049#11]
  - rule: IF customer high_iso, topic canon THEN say great_at_high_iso_which_makes_it_suitable-at-canon
    support: 52
    probability: 0.4522
    alternatives: {not_really_no-at-canon: 0.2191, which_makes_it_good_or_art_school-at-canon: 0.172, not_all_no-at-canon: 0.0834, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.0732}
    source: compiled
    evidence: [camera-shop-0-000140#6, camera-shop-0-000211#3, camera-shop-0-000221#4]
  - rule: IF customer control_manually_on_the_canon, topic canon THEN say fully_manual_if_you_want-at-canon
    support: 53
    probability: 0.538
    alternatives: {one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.3049, not_really_no-at-canon: 0.0718, full_frame_camera-at-canon: 0.0516, not_all_no-at-canon: 0.0338}
    source: compiled
    evidence: [camera-shop-0-000025#9, camera-shop-0-000027#2, camera-shop-0-000037#7]
  - rule: IF customer dslr_camera, topic canon THEN say dslr_one-at-canon
    support: 40
    probability: 0.2857
    alternatives: {not_really_no-at-canon: 0.232, not_all_no-at-canon: 0.0863, expensive_side-at-canon: 0.0806, great_at_high_iso_which_makes_it_suitable-at-canon: 0.071}
    source: compiled
    evidence: [camera-shop-0-000007#31, camera-shop-0-000062#7, camera-shop-0-000238#24]
  - rule: IF customer art_filters, topic canon THEN say not_really_no-at-canon
    support: 23
    probability: 0.2869
    alternatives: {no_it_is_not_full_of_artistic_modes-at-canon: 0.2715, no_not_full_of_preset_modes-at-canon: 0.1375, not_all_no-at-canon: 0.1175, lot_really_no-at-canon: 0.0989}
    source: compiled
    evidence: [camera-shop-0-000079#4, camera-shop-0-000187#16, camera-shop-0-000287#24]
  - rule: IF customer one, topic canon THEN say expensive_side-at-canon
    support: 49
    probability: 0.441
    alternatives: {not_really_no-at-canon: 0.2319, camera_is_on_the_expensive_side-at-canon: 0.1403, no_it_is_not_quite_cheap-at-canon: 0.0973, no_not_very_light-at-canon: 0.0895}
    source: compiled
    evidence: [camera-shop-0-000007#30, camera-shop-0-000022#17, camera-shop-0-000042#15]
  - rule: IF customer modes_on_the_nikon, topic canon THEN say no_not_full_of_preset_modes-at-canon
    support: 56
    probability: 0.2811
    alternatives: {not_really_no-at-canon: 0.2304, not_all_no-at-canon: 0.1202, no_it_is_not_full_of_artistic_modes-at-canon: 0.1097, lot_really_no-at-canon: 0.0857}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer come_in_different_colors, topic canon THEN say not_really_no-at-canon
    support: 15
    probability: 0.2812
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.2407, no_it_is_not_available-at-canon: 0.1116, not_all_no-at-canon: 0.1032, no_not_available_in_silver-at-canon: 0.0862}
    source: compiled
    evidence: [camera-shop-0-000120#6, camera-shop-0-000238#21, camera-shop-0-000353#4]
  - rule: IF customer nikon_a_point_and_shoot, topic canon THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 55
    probability: 0.5224
    alternatives: {not_really_no-at-canon: 0.2684, not_all_no-at-canon: 0.0886, no_it_is_not_quite_cheap-at-canon: 0.0618, expensive_side-at-canon: 0.0588}
    source: compiled
    evidence: [camera-shop-0-001503#13, camera-shop-0-001892#3]
  - rule: IF customer modes_on_the_sony, topic canon THEN say no_not_full_of_preset_modes-at-canon
    support: 52
    probability: 0.265
    alternatives: {not_really_no-at-canon: 0.2411, not_all_no-at-canon: 0.1212, no_it_is_not_full_of_artistic_modes-at-canon: 0.116, lot_really_no-at-canon: 0.0869}
    source: compiled
    evidence: [camera-shop-0-000510#8, camera-shop-0-000579#18]
  - rule: IF customer iso_on_this_canon, topic canon THEN say great_at_high_iso_which_makes_it_suitable-at-canon
    support: 51
    probability: 0.5423
    alternatives: {which_makes_it_good_or_art_school-at-canon: 0.2024, not_really_no-at-canon: 0.1406, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.0628, no_not_very_light-at-canon: 0.0519}
    source: compiled
    evidence: [camera-shop-0-000019#2, camera-shop-0-000039#3, camera-shop-0-000045#8]
  - rule: IF customer light, topic canon THEN say not_really_no-at-canon
    support: 15
    probability: 0.2441
    alternatives: {no_not_very_light-at-canon: 0.1777, quite_heavy-at-canon: 0.0918, not_all_no-at-canon: 0.0877, no_it_is_not_quite_cheap-at-canon: 0.0834}
    source: compiled
    evidence: [camera-shop-0-000002#5, camera-shop-0-000038#9, camera-shop-0-000061#3]
  - rule: IF customer can_long_exposure_canon, topic canon THEN say able_to_do_long_exposures_one-at-canon
    support: 46
    probability: 0.6698
    alternatives: {equipped-at-canon: 0.117, not_all_no-at-canon: 0.0899, not_really_no-at-canon: 0.0818, no_not_equipped_with_glamour_retouch_effects-at-canon: 0.0415}
    source: compiled
    evidence: [camera-shop-0-000049#8, camera-shop-0-000102#6, camera-shop-0-000117#11]
  - rule: IF customer camera_do_bulb, topic canon THEN say equipped-at-canon
    support: 37
    probability: 0.4517
    alternatives: {not_really_no-at-canon: 0.2527, not_all_no-at-canon: 0.1096, no_not_full_of_preset_modes-at-canon: 0.0933, able_to_do_long_exposures_one-at-canon: 0.0927}
    source: compiled
    evidence: [camera-shop-0-000192#9, camera-shop-0-000255#7, camera-shop-0-000560#7]
  - rule: IF customer iso_on_the_nikon, topic canon THEN say great_at_high_iso_which_makes_it_suitable-at-canon
    support: 41
    probability: 0.4861
    alternatives: {not_really_no-at-canon: 0.1872, which_makes_it_good_or_art_school-at-canon: 0.1838, not_all_no-at-canon: 0.0727, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.0703}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer tell_me_about, topic canon THEN say canon_2-at-canon
    support: 31
    probability: 0.4108
    alternatives: {one_of_our_most_popular_models-at-canon: 0.3201, not_suitable_in_white-at-canon: 0.1036, not_real_no-at-canon: 0.0914, not_all_no-at-canon: 0.0515}
    source: compiled
    evidence: [camera-shop-0-000878#5, camera-shop-0-000892#3, camera-shop-0-001008#7]
  - rule: IF customer can_it_do_long_exposure, topic canon THEN say able_to_do_long_exposures_one-at-canon
    support: 41
    probability: 0.7061
    alternatives: {not_all_no-at-canon: 0.0877, equipped-at-canon: 0.0988, not_really_no-at-canon: 0.0691, no_not_equipped_with_glamour_retouch_effects-at-canon: 0.0384}
    source: compiled
    evidence: [camera-shop-0-000510#7, camera-shop-0-000892#8]
  - rule: IF customer what_colors_come, topic canon THEN say not_really_no-at-canon
    support: 22
    probability: 0.1911
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.0926, not_all_no-at-canon: 0.0719, no_not_full_of_preset_modes-at-canon: 0.0562, no_it_is_not_available-at-canon: 0.0556}
    source: compiled
    evidence: [camera-shop-0-000010#11, camera-shop-0-000027#4, camera-shop-0-000094#13]
  - rule: IF customer what_colors_does_this_come, topic canon THEN say not_really_no-at-canon
    support: 16
    probability: 0.2185
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.1357, not_all_no-at-canon: 0.0813, no_it_is_not_available-at-canon: 0.0779, no_not_available_in_silver-at-canon: 0.0607}
    source: compiled
    evidence: [camera-shop-0-000117#9, camera-shop-0-000468#10, camera-shop-0-000469#8]
  - rule: IF customer come_in_pink_2, topic canon THEN say not_really_no-at-canon
    support: 12
    probability: 0.2013
    alternatives: {no_it_is_not_available_in_pink-at-canon: 0.1225, no_not_available_in_silver-at-canon: 0.0767, not_all_no-at-canon: 0.0766, no_it_is_not_available-at-canon: 0.0735}
    source: compiled
    evidence: [camera-shop-0-000013#6, camera-shop-0-000411#17, camera-shop-0-000582#6]
  - rule: IF customer weigh_a_lot, topic canon THEN say quite_heavy-at-canon
    support: 30
    probability: 0.2897
    alternatives: {not_really_no-at-canon: 0.234, no_not_very_light-at-canon: 0.1378, not_all_no-at-canon: 0.0855, not_suitable_in_white-at-canon: 0.0818}
    source: compiled
    evidence: [camera-shop-0-000014#8, camera-shop-0-000021#6, camera-shop-0-000123#9]
  - rule: IF customer one_of_those_mirrorless_cameras, topic canon THEN say not_really_no-at-canon
    support: 11
    probability: 0.175
    alternatives: {no_it_is_not_a_mirrorless_camera-at-canon: 0.1037, not_all_no-at-canon: 0.0678, expensive_side-at-canon: 0.0564, no_not_very_light-at-canon: 0.0535}
    source: compiled
    evidence: [camera-shop-0-000502#10, camera-shop-0-001164#12, camera-shop-0-001372#10]
  - rule: IF customer nikon_retouching, topic canon THEN say no_not_equipped_with_glamour_retouch_effects-at-canon
    support: 37
    probability: 0.4968
    alternatives: {not_really_no-at-canon: 0.2384, lot_really_no-at-canon: 0.1204, not_all_no-at-canon: 0.0808, what-at-canon: 0.0635}
    source: compiled
    evidence: [camera-shop-0-000056#7, camera-shop-0-000197#12, camera-shop-0-000199#4]
  - rule: IF customer how_autofocus_on_the_nikon, topic canon THEN say no_it_is_not_equipped_with_many_autofocus_points-at-canon
    support: 42
    probability: 0.4016
    alternatives: {not_really_no-at-canon: 0.3153, not_all_no-at-canon: 0.1204, great_at_high_iso_which_makes_it_suitable-at-canon: 0.0845, no_it_is_not_quite_cheap-at-canon: 0.0781}
    source: compiled
    evidence: [camera-shop-0-001286#15]
  - rule: IF customer tell_me_about_2, topic canon THEN say canon_2-at-canon
    support: 30
    probability: 0.4109
    alternatives: {one_of_our_most_popular_models-at-canon: 0.3202, not_suitable_in_white-at-canon: 0.1036, not_real_no-at-canon: 0.0916, not_all_no-at-canon: 0.0525}
    source: compiled
    evidence: [camera-shop-0-000080#7, camera-shop-0-000148#4, camera-shop-0-000224#3]
  - rule: IF customer art_filters_on_the_canon, topic canon THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 32
    probability: 0.2962
    alternatives: {not_really_no-at-canon: 0.2807, no_not_full_of_preset_modes-at-canon: 0.1264, not_all_no-at-canon: 0.1128, lot_really_no-at-canon: 0.0982}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer come, topic canon THEN say not_really_no-at-canon
    support: 2
    probability: 0.0965
    alternatives: {anything_else-at-canon: 0.0905, canon_2-at-canon: 0.0663, one_of_our_most_popular_models-at-canon: 0.057, full_frame_camera-at-canon: 0.0554}
    source: compiled
    evidence: [camera-shop-0-000003#2, camera-shop-0-000022#15]
  - rule: IF customer nikon, topic canon THEN say no_it_is_not_quite_cheap-at-canon
    support: 27
    probability: 0.3355
    alternatives: {not_really_no-at-canon: 0.3115, no_not_very_light-at-canon: 0.1411, expensive_side-at-canon: 0.1124, not_all_no-at-canon: 0.0995}
    source: compiled
    evidence: [camera-shop-0-000081#3, camera-shop-0-000136#3, camera-shop-0-000158#4]
  - rule: IF customer version_or_shoot_afternoon, topic canon THEN say anything_else-at-canon
    support: 5
    probability: 0.4185
    alternatives: {what-at-canon: 0.2297, not_really_no-at-canon: 0.1572, great_at_high_iso_which_makes_it_suitable-at-canon: 0.1028, fully_manual_if_you_want-at-canon: 0.0918}
    source: compiled
    evidence: [camera-shop-0-000280#4, camera-shop-0-001413#4, camera-shop-0-001650#3]
  - rule: IF customer full_frame_canon, topic canon THEN say full_frame_camera-at-canon
    support: 33
    probability: 0.6834
    alternatives: {light_2-at-canon: 0.0875, not_really_no-at-canon: 0.0824, great_ring_you_but_at_the_counter-at-canon: 0.0798, fully_manual_if_you_want-at-canon: 0.067}
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer sony, topic canon THEN say no_it_is_not_quite_cheap-at-canon
    support: 31
    probability: 0.354
    alternatives: {not_really_no-at-canon: 0.2978, no_not_very_light-at-canon: 0.1296, expensive_side-at-canon: 0.1245, not_all_no-at-canon: 0.0941}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_point_and_shoot, topic canon THEN say not_really_no-at-canon
    support: 14
    probability: 0.3592
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-canon: 0.3216, not_all_no-at-canon: 0.1305, no_not_full_of_preset_modes-at-canon: 0.0962, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.0925}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer white_version, topic canon THEN say not_really_no-at-canon
    support: 8
    probability: 0.2229
    alternatives: {no_not_available_in_white-at-canon: 0.1167, not_all_no-at-canon: 0.0998, no_it_is_not_full_of_artistic_modes-at-canon: 0.0705, no_not_full_of_preset_modes-at-canon: 0.0667}
    source: compiled
    evidence: [camera-shop-0-000342#12, camera-shop-0-000439#11, camera-shop-0-000500#10]
  - rule: IF customer bulb_mode, topic canon THEN say equipped-at-canon
    support: 18
    probability: 0.2363
    alternatives: {not_really_no-at-canon: 0.1927, not_all_no-at-canon: 0.0815, no_not_full_of_preset_modes-at-canon: 0.0723, no_it_is_not_full_of_artistic_modes-at-canon: 0.062}
    source: compiled
    evidence: [camera-shop-0-000027#3, camera-shop-0-000404#14, camera-shop-0-000681#11]
  - rule: IF customer heavy_is_the_nikon, topic canon THEN say no_not_very_light-at-canon
    support: 23
    probability: 0.3158
    alternatives: {not_really_no-at-canon: 0.235, quite_heavy-at-canon: 0.1669, no_it_is_not_quite_cheap-at-canon: 0.1078, expensive_side-at-canon: 0.0894}
    source: compiled
    evidence: [camera-shop-0-000005#12, camera-shop-0-000117#5, camera-shop-0-000147#9]
  - rule: IF customer how_autofocus_sony, topic canon THEN say no_it_is_not_equipped_with_many_autofocus_points-at-canon
    support: 27
    probability: 0.4116
    alternatives: {not_really_no-at-canon: 0.3073, not_all_no-at-canon: 0.1169, great_at_high_iso_which_makes_it_suitable-at-canon: 0.0861, no_it_is_not_quite_cheap-at-canon: 0.078}
    source: compiled
    evidence: [camera-shop-0-000040#7, camera-shop-0-000047#3, camera-shop-0-000108#10]
  - rule: IF customer alpha, topic canon THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 25
    probability: 0.3315
    alternatives: {not_really_no-at-canon: 0.2419, no_not_full_of_preset_modes-at-canon: 0.1438, not_all_no-at-canon: 0.1024, lot_really_no-at-canon: 0.0933}
    source: compiled
    evidence: [camera-shop-0-000016#9, camera-shop-0-000086#14, camera-shop-0-000164#7]
  - rule: IF customer glamour, topic canon THEN say not_really_no-at-canon
    support: 2
    probability: 0.1122
    alternatives: {anything_else-at-canon: 0.0608, no_it_is_not_full_of_artistic_modes-at-canon: 0.0588, equipped-at-canon: 0.0587, no_not_equipped_with_glamour_retouch_effects-at-canon: 0.0582}
    source: compiled
    evidence: [camera-shop-0-000086#5, camera-shop-0-000099#7, camera-shop-0-000429#7]
  - rule: IF customer thank_2, topic canon THEN say thanks_3-at-canon
    support: 7
    probability: 0.5122
    alternatives: {how_can_i_help-at-canon: 0.1716, could_for_coming-at-canon: 0.1585, canon_2-at-canon: 0.0844, not_really_no-at-canon: 0.0733}
    source: compiled
    evidence: [camera-shop-0-000859#4, camera-shop-0-001105#19]
  - rule: IF customer camera_mirrorless, topic canon THEN say not_really_no-at-canon
    support: 4
    probability: 0.1112
    alternatives: {no_it_is_not_a_mirrorless_camera-at-canon: 0.0502, not_all_no-at-canon: 0.0457, great_at_high_iso_which_makes_it_suitable-at-canon: 0.0385, expensive_side-at-canon: 0.0332}
    source: compiled
    evidence: [camera-shop-0-000868#14, camera-shop-0-001039#8, camera-shop-0-001568#9]
  - rule: IF customer sony_light, topic canon THEN say no_not_very_light-at-canon
    support: 21
    probability: 0.3047
    alternatives: {not_really_no-at-canon: 0.2559, quite_heavy-at-canon: 0.1506, no_it_is_not_quite_cheap-at-canon: 0.1134, expensive_side-at-canon: 0.0925}
    source: compiled
    evidence: [camera-shop-0-000000#7, camera-shop-0-000054#4, camera-shop-0-000081#7]
  - rule: IF customer bulb, topic canon THEN say equipped-at-canon
    support: 19
    probability: 0.4911
    alternatives: {not_really_no-at-canon: 0.2193, no_not_equipped_with_glamour_retouch_effects-at-canon: 0.0923, able_to_do_long_exposures_one-at-canon: 0.0994, not_all_no-at-canon: 0.0979}
    source: compiled
    evidence: [camera-shop-0-000338#13, camera-shop-0-000537#4, camera-shop-0-000625#6]
  - rule: IF customer can_i_get, topic canon THEN say available-at-canon
    support: 14
    probability: 0.2052
    alternatives: {not_really_no-at-canon: 0.1965, no_it_is_not_available_in_red-at-canon: 0.1593, no_it_is_not_available-at-canon: 0.1451, not_all_no-at-canon: 0.0755}
    source: compiled
    evidence: [camera-shop-0-000002#6, camera-shop-0-000138#8, camera-shop-0-000414#9]
  - rule: IF customer much, topic canon THEN say thanks_3-at-canon
    support: 12
    probability: 0.3501
    alternatives: {could_for_coming-at-canon: 0.1188, how_can_i_help-at-canon: 0.1187, let-at-canon: 0.2658, light_2-at-canon: 0.1465}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000160#12, camera-shop-0-000166#12]
  - rule: IF customer modes_canon, topic canon THEN say not_really_no-at-canon
    support: 11
    probability: 0.2554
    alternatives: {no_not_full_of_preset_modes-at-canon: 0.1886, not_all_no-at-canon: 0.1161, no_it_is_not_full_of_artistic_modes-at-canon: 0.0992, lot_really_no-at-canon: 0.0817}
    source: compiled
    evidence: [camera-shop-0-000130#13, camera-shop-0-000278#12, camera-shop-0-000388#4]
  - rule: IF customer can_that_one_do_long_exposure, topic canon THEN say able_to_do_long_exposures_one-at-canon
    support: 21
    probability: 0.6977
    alternatives: {not_all_no-at-canon: 0.0881, equipped-at-canon: 0.1006, not_really_no-at-canon: 0.0736, no_not_equipped_with_glamour_retouch_effects-at-canon: 0.0399}
    source: compiled
    evidence: [camera-shop-0-000147#12, camera-shop-0-000177#7, camera-shop-0-000464#5]
  - rule: IF customer dslr, topic canon THEN say dslr_one-at-canon
    support: 18
    probability: 0.4659
    alternatives: {not_really_no-at-canon: 0.249, great_at_high_iso_which_makes_it_suitable-at-canon: 0.0986, expensive_side-at-canon: 0.0944, not_all_no-at-canon: 0.092}
    source: compiled
    evidence: [camera-shop-0-000062#13, camera-shop-0-000083#5, camera-shop-0-000301#11]
  - rule: IF customer come_in_pink_3, topic canon THEN say not_really_no-at-canon
    support: 7
    probability: 0.2375
    alternatives: {no_it_is_not_available_in_pink-at-canon: 0.2048, no_not_available_in_silver-at-canon: 0.0974, now_unfortunately_this_one_is_not_available-at-canon: 0.0959, not_all_no-at-canon: 0.0889}
    source: compiled
    evidence: [camera-shop-0-000184#17, camera-shop-0-000502#11, camera-shop-0-000682#16]
  - rule: IF customer canon, topic canon THEN say expensive_side-at-canon
    support: 18
    probability: 0.465
    alternatives: {not_really_no-at-canon: 0.2038, camera_is_on_the_expensive_side-at-canon: 0.1379, quite_heavy-at-canon: 0.1002, no_it_is_not_quite_cheap-at-canon: 0.0931}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000094#10, camera-shop-0-000098#6]
  - rule: IF customer canon_modes, topic canon THEN say not_really_no-at-canon
    support: 10
    probability: 0.2688
    alternatives: {no_not_full_of_preset_modes-at-canon: 0.2159, not_all_no-at-canon: 0.1234, no_it_is_not_full_of_artistic_modes-at-canon: 0.1148, lot_really_no-at-canon: 0.0882}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer can_the_canon_eos_do_beauty_retouching, topic canon THEN say not_really_no-at-canon
    support: 9
    probability: 0.3353
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-canon: 0.3231, lot_really_no-at-canon: 0.1233, not_all_no-at-canon: 0.1229, no_not_full_of_preset_modes-at-canon: 0.0953}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer black, topic canon THEN say available-at-canon
    support: 20
    probability: 0.4001
    alternatives: {no_it_is_not_available-at-canon: 0.1784, no_it_is_not_available_in_red-at-canon: 0.1713, not_really_no-at-canon: 0.1681, no_not_available_in_lots_of_colors-at-canon: 0.0822}
    source: compiled
    evidence: [camera-shop-0-000079#6, camera-shop-0-000556#27, camera-shop-0-000782#13]
  - rule: IF customer canon_a_dslr, topic canon THEN say dslr_one-at-canon
    support: 23
    probability: 0.6504
    alternatives: {one_of_our_most_popular_models-at-canon: 0.0851, not_really_no-at-canon: 0.132, expensive_side-at-canon: 0.0756, no_not_very_light-at-canon: 0.0569}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer sony_full_manual_control, topic canon THEN say fully_manual_if_you_want-at-canon
    support: 22
    probability: 0.5536
    alternatives: {one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.3118, not_really_no-at-canon: 0.0567, full_frame_camera-at-canon: 0.0506, not_all_no-at-canon: 0.0274}
    source: compiled
    evidence: [camera-shop-0-000051#5, camera-shop-0-000052#20, camera-shop-0-000460#3]
  - rule: IF customer much_2, topic canon THEN say anything_else-at-canon
    support: 7
    probability: 0.5572
    alternatives: {what-at-canon: 0.2967, not_really_no-at-canon: 0.0593, no_it_is_not_quite_cheap-at-canon: 0.0526, what_kind_of_photos_do_you_like_to_take-at-canon: 0.0341}
    source: compiled
    evidence: [camera-shop-0-000558#4, camera-shop-0-001426#9, camera-shop-0-001616#18]
  - rule: IF customer thank_3, topic canon THEN say thanks_3-at-canon
    support: 9
    probability: 0.3473
    alternatives: {how_can_i_help-at-canon: 0.1118, could_for_coming-at-canon: 0.111, let-at-canon: 0.273, not_really_no-at-canon: 0.1568}
    source: compiled
    evidence: [camera-shop-0-000031#12, camera-shop-0-000057#10, camera-shop-0-000119#13]
  - rule: IF customer subject, topic canon THEN say anything_else-at-canon
    support: 2
    probability: 0.1977
    alternatives: {what-at-canon: 0.1132, not_really_no-at-canon: 0.1018, canon_2-at-canon: 0.0897, one_of_our_most_popular_models-at-canon: 0.0761}
    source: compiled
    evidence: [camera-shop-0-000040#3, camera-shop-0-000160#6, camera-shop-0-000176#4]
  - rule: IF customer what_but_nikon, topic canon THEN say canon_2-at-canon
    support: 2
    probability: 0.3369
    alternatives: {one_of_our_most_popular_models-at-canon: 0.2695, anything_else-at-canon: 0.1578, not_really_no-at-canon: 0.1383, not_suitable_in_white-at-canon: 0.0975}
    source: compiled
    evidence: [camera-shop-0-000685#5, camera-shop-0-001266#8]
  - rule: IF customer sony_mirrorless, topic canon THEN say no_it_is_not_a_mirrorless_camera-at-canon
    support: 17
    probability: 0.3944
    alternatives: {not_really_no-at-canon: 0.2896, expensive_side-at-canon: 0.1188, not_all_no-at-canon: 0.0989, no_it_is_not_quite_cheap-at-canon: 0.0983}
    source: compiled
    evidence: [camera-shop-0-001237#19]
  - rule: IF customer nikon_come_colors, topic canon THEN say no_not_available_in_lots_of_colors-at-canon
    support: 18
    probability: 0.3981
    alternatives: {not_really_no-at-canon: 0.2599, no_it_is_not_available-at-canon: 0.1385, no_not_available_in_silver-at-canon: 0.1055, no_not_available_in_white-at-canon: 0.098}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer how_easy, topic canon THEN say not_really_no-at-canon
    support: 4
    probability: 0.1957
    alternatives: {no_not_very_light-at-canon: 0.1416, no_it_is_not_quite_cheap-at-canon: 0.0857, full_frame_camera-at-canon: 0.0854, quite_heavy-at-canon: 0.0768}
    source: compiled
    evidence: [camera-shop-0-000564#4, camera-shop-0-000596#3, camera-shop-0-000616#5]
  - rule: IF customer want_to_buy_the_eos, topic canon THEN say ring_you_up_at_the_counter-at-canon
    support: 10
    probability: 0.3122
    alternatives: {not_suitable_in_white-at-canon: 0.1184, canon_2-at-canon: 0.2058, not_really_no-at-canon: 0.188, one_of_our_most_popular_models-at-canon: 0.1756}
    source: compiled
    evidence: [camera-shop-0-001747#26]
  - rule: IF customer one_dslr, topic canon THEN say dslr_one-at-canon
    support: 8
    probability: 0.185
    alternatives: {not_really_no-at-canon: 0.1675, not_all_no-at-canon: 0.0651, no_it_is_not_a_point_and_shoot_camera-at-canon: 0.0627, expensive_side-at-canon: 0.0599}
    source: compiled
    evidence: [camera-shop-0-001164#10, camera-shop-0-001209#16]
  - rule: IF customer coolpix_a_dslr, topic canon THEN say dslr_one-at-canon
    support: 13
    probability: 0.5166
    alternatives: {not_really_no-at-canon: 0.2243, expensive_side-at-canon: 0.0972, not_all_no-at-canon: 0.0836, no_not_very_light-at-canon: 0.0783}
    source: compiled
    evidence: [camera-shop-0-000320#4]
  - rule: IF customer one_that_is_more, topic canon THEN say dslr_one-at-canon
    support: 2
    probability: 0.2326
    alternatives: {canon_2-at-canon: 0.1881, one_of_our_most_popular_models-at-canon: 0.1676, want_quite_cheap-at-nikon: 0.1237, not_really_no-at-canon: 0.134}
    source: compiled
    evidence: [camera-shop-0-000523#6, camera-shop-0-000616#8, camera-shop-0-000739#6]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want, topic canon THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 8
    probability: 0.3845
    alternatives: {canon_fully_manual_if_you_want-at-canon: 0.3365, fully_manual_if_you_want-at-canon: 0.1469, one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.0805, want_quite_cheap-at-nikon: 0.0517}
    source: compiled
    evidence: [camera-shop-0-000007#27, camera-shop-0-000060#6, camera-shop-0-000238#20]
  - rule: IF customer able_to_do_long_exposures, topic canon THEN say able_to_do_long_exposures_one-at-canon
    support: 5
    probability: 0.5288
    alternatives: {not_really_no-at-canon: 0.199, not_all_no-at-canon: 0.1205, equipped-at-canon: 0.093, no_not_full_of_preset_modes-at-canon: 0.0587}
    source: compiled
    evidence: [camera-shop-0-000870#32, camera-shop-0-001180#13, camera-shop-0-001341#16]
  - rule: IF customer come_in_silver_camera, topic canon THEN say no_not_available_in_silver-at-canon
    support: 14
    probability: 0.379
    alternatives: {not_really_no-at-canon: 0.2217, no_it_is_not_available_in_pink-at-canon: 0.119, no_it_is_not_available-at-canon: 0.1022, no_not_available_in_white-at-canon: 0.0968}
    source: compiled
    evidence: [camera-shop-0-000526#24, camera-shop-0-001192#14, camera-shop-0-001300#10]
  - rule: IF customer art_filters_on_the_nikon, topic canon THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 9
    probability: 0.2751
    alternatives: {not_really_no-at-canon: 0.2576, no_not_full_of_preset_modes-at-canon: 0.1178, not_all_no-at-canon: 0.1065, lot_really_no-at-canon: 0.0936}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer control_manually_coolpix, topic canon THEN say fully_manual_if_you_want-at-canon
    support: 11
    probability: 0.4949
    alternatives: {one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.2876, not_really_no-at-canon: 0.1074, full_frame_camera-at-canon: 0.0613, not_all_no-at-canon: 0.0488}
    source: compiled
    evidence: [camera-shop-0-000246#4, camera-shop-0-000464#3, camera-shop-0-000504#5]
  - rule: IF customer can_i_get_black, topic canon THEN say available-at-canon
    support: 11
    probability: 0.4062
    alternatives: {no_it_is_not_available-at-canon: 0.1861, no_it_is_not_available_in_red-at-canon: 0.1836, not_really_no-at-canon: 0.1493, no_not_available_in_lots_of_colors-at-canon: 0.0747}
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer come_tell, topic canon THEN say how_can_i_help-at-middle
    support: 3
    probability: 0.4854
    alternatives: {thanks_2-at-canon: 0.3236, not_really_no-at-canon: 0.0715, no_not_available_in_silver-at-canon: 0.0683, canon_2-at-canon: 0.0512}
    source: compiled
    evidence: [camera-shop-0-000368#5, camera-shop-0-001310#4, camera-shop-0-001516#8]
  - rule: IF customer something_equipped_with_many_autofocus_points, topic canon THEN say equipped_with_many_autofocus_points_sony-at-sony
    support: 5
    probability: 0.4333
    alternatives: {want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon: 0.26, equipped_with_many_autofocus_points_sony-at-nikon: 0.1733, not_really_no-at-canon: 0.0786, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.0548}
    source: compiled
    evidence: [camera-shop-0-000491#4]
  - rule: IF customer something_fully_manual_if_you_want_instead, topic canon THEN say canon_fully_manual_if_you_want-at-canon
    support: 4
    probability: 0.3539
    alternatives: {want_the_sony_it_is_fully_manual-at-sony: 0.3539, fully_manual_if_you_want-at-canon: 0.1521, one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.0845, sony_full_modes-at-sony: 0.0557}
    source: compiled
    evidence: [camera-shop-0-000147#6, camera-shop-0-000412#7]
  - rule: IF customer most_thank_exposure, topic canon THEN say nikon_the_sony_and_the_canon-at-counter
    support: 2
    probability: 0.0444
    alternatives: {no_not_very_light-at-canon: 0.0347, not_all_no-at-canon: 0.0343, no_it_is_not_a_mirrorless_camera-at-canon: 0.03, expensive_side-at-canon: 0.0292}
    source: compiled
    evidence: [camera-shop-0-000859#5, camera-shop-0-000920#8]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic canon THEN say not_really_no-at-canon
    support: 4
    probability: 0.3261
    alternatives: {no_it_is_not_a_mirrorless_camera-at-canon: 0.2085, not_all_no-at-canon: 0.1207, no_not_full_of_preset_modes-at-canon: 0.0948, no_it_is_not_quite_cheap-at-canon: 0.0894}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer point_and_shoot_sony, topic canon THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 10
    probability: 0.4346
    alternatives: {not_really_no-at-canon: 0.3127, not_all_no-at-canon: 0.1081, expensive_side-at-canon: 0.0753, no_it_is_not_quite_cheap-at-canon: 0.0693}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000605#10, camera-shop-0-000866#7]
  - rule: IF customer one_that_is_more_equipped, topic canon THEN say no_not_equipped_with_glamour_retouch_effects-at-canon
    support: 2
    probability: 0.2815
    alternatives: {equipped-at-canon: 0.2501, not_really_no-at-canon: 0.2197, no_it_is_not_available_in_red-at-canon: 0.0965, lot_really_no-at-canon: 0.0917}
    source: compiled
    evidence: [camera-shop-0-000345#6]
  - rule: IF customer one_that_is_more_quite, topic canon THEN say want_quite_cheap-at-nikon
    support: 7
    probability: 0.4559
    alternatives: {sony_full_modes-at-sony: 0.1896, sony_is_the_one-at-sony: 0.1039, sony_is_the_one-at-nikon: 0.0964, not_really_no-at-canon: 0.1542}
    source: compiled
    evidence: [camera-shop-0-000213#13, camera-shop-0-000225#13, camera-shop-0-000232#8]
  - rule: IF customer something_full_of_preset_modes_instead, topic canon THEN say sony_full_modes-at-sony
    support: 6
    probability: 0.351
    alternatives: {no_not_full_of_preset_modes-at-canon: 0.2024, not_really_no-at-canon: 0.2132, no_it_is_not_full_of_artistic_modes-at-canon: 0.1276, not_all_no-at-canon: 0.1058}
    source: compiled
    evidence: [camera-shop-0-000355#6, camera-shop-0-000521#9, camera-shop-0-000909#10]
  - rule: IF customer shot_photos_canon, topic canon THEN say canon_2-at-canon
    support: 2
    probability: 0.213
    alternatives: {one_of_our_most_popular_models-at-canon: 0.1681, anything_else-at-canon: 0.1174, fully_manual_if_you_want-at-canon: 0.107, equipped-at-canon: 0.0752}
    source: compiled
    evidence: [camera-shop-0-001034#6, camera-shop-0-001089#14]
  - rule: IF customer tell_he_about, topic canon THEN say canon_2-at-canon
    support: 10
    probability: 0.4148
    alternatives: {one_of_our_most_popular_models-at-canon: 0.3224, not_suitable_in_white-at-canon: 0.1032, not_real_no-at-canon: 0.0909, not_all_no-at-canon: 0.0476}
    source: compiled
    evidence: [camera-shop-0-001341#15]
  - rule: IF customer one_expensive_side, topic canon THEN say expensive_side-at-canon
    support: 6
    probability: 0.4836
    alternatives: {not_really_no-at-canon: 0.1722, camera_is_on_the_expensive_side-at-canon: 0.1368, dslr_one-at-canon: 0.1197, no_it_is_not_quite_cheap-at-canon: 0.0876}
    source: compiled
    evidence: [camera-shop-0-000464#4, camera-shop-0-001072#9, camera-shop-0-001570#7]
  - rule: IF customer can_i_control_nothing_manually, topic canon THEN say fully_manual_if_you_want-at-canon
    support: 3
    probability: 0.4959
    alternatives: {one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.2816, dslr_one-at-canon: 0.1034, not_really_no-at-canon: 0.0715, full_frame_camera-at-canon: 0.0476}
    source: compiled
    evidence: [camera-shop-0-000077#10, camera-shop-0-000221#11, camera-shop-0-001284#9]
  - rule: IF customer camera_heavy, topic canon THEN say quite_heavy-at-canon
    support: 5
    probability: 0.2115
    alternatives: {not_really_no-at-canon: 0.1841, no_not_very_light-at-canon: 0.128, no_it_is_not_a_point_and_shoot_camera-at-canon: 0.0847, expensive_side-at-canon: 0.0776}
    source: compiled
    evidence: [camera-shop-0-000206#6, camera-shop-0-000246#7, camera-shop-0-000293#7]
  - rule: IF customer heavy, topic canon THEN say quite_heavy-at-canon
    support: 8
    probability: 0.443
    alternatives: {not_really_no-at-canon: 0.2023, no_not_very_light-at-canon: 0.173, not_suitable_in_white-at-canon: 0.0977, expensive_side-at-canon: 0.0838}
    source: compiled
    evidence: [camera-shop-0-000258#7, camera-shop-0-000680#12, camera-shop-0-000837#5]
  - rule: IF customer how_heavy_is_the_canon, topic canon THEN say not_really_no-at-canon
    support: 3
    probability: 0.2554
    alternatives: {no_not_very_light-at-canon: 0.1898, quite_heavy-at-canon: 0.0956, not_all_no-at-canon: 0.09, no_it_is_not_quite_cheap-at-canon: 0.0862}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer later_exposure, topic canon THEN say how_can_i_help-at-middle
    support: 3
    probability: 0.7778
    alternatives: {not_really_no-at-canon: 0.0944, expensive_side-at-canon: 0.0488, no_not_equipped_with_glamour_retouch_effects-at-canon: 0.0437, not_all_no-at-canon: 0.0354}
    source: compiled
    evidence: [camera-shop-0-000870#39, camera-shop-0-001016#11, camera-shop-0-001413#9]
  - rule: IF customer purple_nikon, topic canon THEN say no_it_is_not_available-at-canon
    support: 8
    probability: 0.2723
    alternatives: {not_really_no-at-canon: 0.2444, available-at-canon: 0.1467, no_it_is_not_available_in_red-at-canon: 0.1464, not_all_no-at-canon: 0.0918}
    source: compiled
    evidence: [camera-shop-0-001892#9]
  - rule: IF customer canon_have_bulb, topic canon THEN say equipped-at-canon
    support: 10
    probability: 0.6157
    alternatives: {not_really_no-at-canon: 0.1326, able_to_do_long_exposures_one-at-canon: 0.1089, no_not_full_of_preset_modes-at-canon: 0.0731, not_all_no-at-canon: 0.0697}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer thank_i_ll_buy, topic canon THEN say ring_you_up_at_the_counter-at-canon
    support: 6
    probability: 0.3027
    alternatives: {canon_2-at-canon: 0.2095, not_really_no-at-canon: 0.1877, one_of_our_most_popular_models-at-canon: 0.1782, let-at-canon: 0.1219}
    source: compiled
    evidence: [camera-shop-0-000093#13, camera-shop-0-000107#12, camera-shop-0-000239#4]
  - rule: IF customer point_any_shoot, topic canon THEN say not_really_no-at-canon
    support: 3
    probability: 0.2859
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-canon: 0.221, not_all_no-at-canon: 0.1054, no_not_full_of_preset_modes-at-canon: 0.0791, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.0755}
    source: compiled
    evidence: [camera-shop-0-000300#5, camera-shop-0-000675#6]
  - rule: IF customer sony_come_in_white, topic canon THEN say no_not_available_in_white-at-canon
    support: 8
    probability: 0.3199
    alternatives: {not_really_no-at-canon: 0.229, now_unfortunately_this_one_is_not_available-at-canon: 0.165, not_all_no-at-canon: 0.1346, no_not_available_in_silver-at-canon: 0.1066}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000088#8, camera-shop-0-000146#3]
  - rule: IF customer nikon_bulb, topic canon THEN say equipped-at-canon
    support: 7
    probability: 0.4882
    alternatives: {not_really_no-at-canon: 0.2036, able_to_do_long_exposures_one-at-canon: 0.1171, not_all_no-at-canon: 0.0974, no_not_full_of_preset_modes-at-canon: 0.0938}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer thank_which, topic canon THEN say thanks_3-at-canon
    support: 4
    probability: 0.3508
    alternatives: {how_can_i_help-at-canon: 0.1226, could_for_coming-at-canon: 0.1165, let-at-canon: 0.261, light_2-at-canon: 0.1491}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer thank_about, topic canon THEN say thanks_2-at-sony
    support: 2
    probability: 0.3913
    alternatives: {time-at-nikon: 0.3913, canon_2-at-canon: 0.0867, one_of_our_most_popular_models-at-canon: 0.0718, not_really_no-at-canon: 0.0589}
    source: compiled
    evidence: [camera-shop-0-001005#9]
  - rule: IF customer one_that_is_more_full_modes, topic canon THEN say sony_full_modes-at-sony
    support: 6
    probability: 0.4951
    alternatives: {want_quite_cheap-at-nikon: 0.1175, not_really_no-at-canon: 0.1581, no_it_is_not_full_of_artistic_modes-at-canon: 0.1316, no_not_full_of_preset_modes-at-canon: 0.0977}
    source: compiled
    evidence: [camera-shop-0-000194#12, camera-shop-0-000448#10, camera-shop-0-000581#18]
  - rule: IF customer one_come_in_black, topic canon THEN say available-at-canon
    support: 8
    probability: 0.428
    alternatives: {no_it_is_not_available-at-canon: 0.1762, no_it_is_not_available_in_red-at-canon: 0.169, not_really_no-at-canon: 0.1503, no_not_available_in_lots_of_colors-at-canon: 0.0765}
    source: compiled
    evidence: [camera-shop-0-000296#7, camera-shop-0-000625#10, camera-shop-0-000712#7]
  - rule: IF customer sony_have_a_full_frame_sensor, topic canon THEN say full_frame_camera-at-canon
    support: 7
    probability: 0.5628
    alternatives: {not_really_no-at-canon: 0.2002, light_2-at-canon: 0.0886, not_all_no-at-canon: 0.0757, great_ring_you_but_at_the_counter-at-canon: 0.0727}
    source: compiled
    evidence: [camera-shop-0-000428#5, camera-shop-0-000546#3, camera-shop-0-000712#11]
  - rule: IF customer points, topic canon THEN say how_can_i_help-at-middle
    support: 3
    probability: 0.7724
    alternatives: {not_really_no-at-canon: 0.1026, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.0502, not_all_no-at-canon: 0.042, no_not_available_in_white-at-canon: 0.0328}
    source: compiled
    evidence: [camera-shop-0-000042#9]
  - rule: IF customer white_version_of_the_nikon, topic canon THEN say no_not_available_in_white-at-nikon
    support: 5
    probability: 0.5764
    alternatives: {not_really_no-at-nikon: 0.2305, not_really_no-at-canon: 0.082, no_not_available_in_white-at-canon: 0.0696, not_all_no-at-canon: 0.0415}
    source: compiled
    evidence: [camera-shop-0-000369#7, camera-shop-0-000651#5, camera-shop-0-000722#8]
  - rule: IF customer can_it_do_bulb_exposures, topic canon THEN say equipped-at-canon
    support: 6
    probability: 0.3741
    alternatives: {not_really_no-at-canon: 0.2632, not_all_no-at-canon: 0.1111, no_not_full_of_preset_modes-at-canon: 0.0917, great_at_high_iso_which_makes_it_suitable-at-canon: 0.0836}
    source: compiled
    evidence: [camera-shop-0-000080#8]
  - rule: IF customer coolpix_come, topic canon THEN say no_it_is_not_available_in_pink-at-canon
    support: 8
    probability: 0.3915
    alternatives: {not_really_no-at-canon: 0.2044, now_unfortunately_this_one_is_not_available-at-canon: 0.1745, no_not_available_in_silver-at-canon: 0.1362, no_it_is_not_available-at-canon: 0.0934}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer can_i_get_black_2, topic canon THEN say available-at-canon
    support: 5
    probability: 0.4271
    alternatives: {no_it_is_not_available-at-canon: 0.183, no_it_is_not_available_in_red-at-canon: 0.1701, not_really_no-at-canon: 0.1466, no_not_available_in_lots_of_colors-at-canon: 0.0732}
    source: compiled
    evidence: [camera-shop-0-000251#2, camera-shop-0-001209#22, camera-shop-0-001348#25]
  - rule: IF customer sony_black, topic canon THEN say available-at-canon
    support: 6
    probability: 0.3429
    alternatives: {no_it_is_not_available-at-canon: 0.1833, not_really_no-at-canon: 0.1609, no_it_is_not_available_in_red-at-canon: 0.1517, no_not_available_in_lots_of_colors-at-canon: 0.0827}
    source: compiled
    evidence: [camera-shop-0-000086#19, camera-shop-0-000134#2, camera-shop-0-000194#21]
  - rule: IF customer if, topic canon THEN say how_can_i_help-at-middle
    support: 3
    probability: 0.641
    alternatives: {able_to_do_long_exposures_one-at-canon: 0.258, equipped-at-canon: 0.0361, not_all_no-at-canon: 0.0351, not_really_no-at-canon: 0.0298}
    source: compiled
    evidence: [camera-shop-0-000357#1, camera-shop-0-000462#5, camera-shop-0-000466#3]
  - rule: IF customer you, topic canon THEN say anything_else-at-nikon
    support: 2
    probability: 0.3768
    alternatives: {thanks_2-at-nikon: 0.3768, what-at-canon: 0.2114, what_kind_of_photos_do_you_like_to_take-at-canon: 0.0238, thanks_3-at-canon: 0.0113}
    source: compiled
    evidence: [camera-shop-0-000508#1, camera-shop-0-001118#8, camera-shop-0-001132#8]
  - rule: IF customer something_quite_cheap_instead, topic canon THEN say want_quite_cheap-at-nikon
    support: 5
    probability: 0.4281
    alternatives: {no_it_is_not_quite_cheap-at-canon: 0.1888, sony_full_modes-at-sony: 0.1213, not_really_no-at-canon: 0.1843, expensive_side-at-canon: 0.0774}
    source: compiled
    evidence: [camera-shop-0-000238#35, camera-shop-0-000933#8, camera-shop-0-001312#10]
  - rule: IF customer and, topic canon THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 2
    probability: 0.6519
    alternatives: {anything_else-at-canon: 0.1334, great_at_high_iso_which_makes_it_suitable-at-canon: 0.1051, what-at-canon: 0.0702, which_makes_it_good_or_art_school-at-canon: 0.0393}
    source: compiled
    evidence: [camera-shop-0-000762#4, camera-shop-0-001884#39]
  - rule: IF customer canon_weigh_a_lot, topic canon THEN say quite_heavy-at-canon
    support: 8
    probability: 0.4899
    alternatives: {no_not_very_light-at-canon: 0.1779, not_suitable_in_white-at-canon: 0.101, not_really_no-at-canon: 0.1591, expensive_side-at-canon: 0.0722}
    source: compiled
    evidence: [camera-shop-0-000789#6, camera-shop-0-000831#5, camera-shop-0-000920#9]
  - rule: IF customer say_, topic canon THEN say anything_else-at-canon
    support: 3
    probability: 0.3351
    alternatives: {canon_2-at-canon: 0.2087, what-at-canon: 0.1745, one_of_our_most_popular_models-at-canon: 0.1627, not_suitable_in_white-at-canon: 0.0523}
    source: compiled
    evidence: [camera-shop-0-000703#14, camera-shop-0-001094#4]
  - rule: IF customer many_outdoors_points, topic canon THEN say no_it_is_not_equipped_with_many_autofocus_points-at-canon
    support: 4
    probability: 0.2818
    alternatives: {not_really_no-at-canon: 0.2477, great_at_high_iso_which_makes_it_suitable-at-canon: 0.1838, not_all_no-at-canon: 0.0939, available-at-canon: 0.0866}
    source: compiled
    evidence: [camera-shop-0-000581#17, camera-shop-0-001237#14]
  - rule: IF customer night_iso, topic canon THEN say great_at_high_iso_which_makes_it_suitable-at-canon
    support: 3
    probability: 0.4033
    alternatives: {anything_else-at-canon: 0.1657, which_makes_it_good_or_art_school-at-canon: 0.1503, not_really_no-at-canon: 0.1194, what-at-canon: 0.0927}
    source: compiled
    evidence: [camera-shop-0-000511#10, camera-shop-0-000598#8]
  - rule: IF customer one_that_is_more_equipped_autofocus_points, topic canon THEN say no_it_is_not_equipped_with_many_autofocus_points-at-canon
    support: 2
    probability: 0.3762
    alternatives: {not_really_no-at-canon: 0.3043, equipped_with_many_autofocus_points_sony-at-nikon: 0.1267, not_all_no-at-canon: 0.1169, no_it_is_not_quite_cheap-at-canon: 0.0759}
    source: compiled
    evidence: [camera-shop-0-000018#7]
  - rule: IF customer camera_come_in_red, topic canon THEN say no_it_is_not_available_in_red-at-sony
    support: 3
    probability: 0.7658
    alternatives: {not_really_no-at-canon: 0.0963, no_it_is_not_available_in_red-at-canon: 0.0588, no_it_is_not_available-at-canon: 0.0425, not_all_no-at-canon: 0.0365}
    source: compiled
    evidence: [camera-shop-0-000038#8]
  - rule: IF customer sony_retouch, topic canon THEN say not_really_no-at-canon
    support: 2
    probability: 0.2788
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-canon: 0.2125, not_all_no-at-canon: 0.1028, lot_really_no-at-canon: 0.0951, no_not_full_of_preset_modes-at-canon: 0.0771}
    source: compiled
    evidence: [camera-shop-0-000009#11]
  - rule: IF customer thanks, topic canon THEN say thanks_2-at-sony
    support: 3
    probability: 0.2034
    alternatives: {canon_2-at-canon: 0.0981, thanks_3-at-canon: 0.0913, one_of_our_most_popular_models-at-canon: 0.0794, let-at-canon: 0.0707}
    source: compiled
    evidence: [camera-shop-0-000522#4, camera-shop-0-000580#15, camera-shop-0-000829#9]
  - rule: IF customer i, topic canon THEN say anything_else-at-canon
    support: 4
    probability: 0.622
    alternatives: {what-at-canon: 0.3247, what_kind_of_photos_do_you_like_to_take-at-canon: 0.0353, not_really_no-at-canon: 0.0104, let-at-canon: 0.0075}
    source: compiled
    evidence: [camera-shop-0-000061#4]
  - rule: IF customer i_2, topic canon THEN say anything_else-at-canon
    support: 3
    probability: 0.5301
    alternatives: {what-at-canon: 0.2782, able_to_do_long_exposures_one-at-canon: 0.1232, not_really_no-at-canon: 0.0346, what_kind_of_photos_do_you_like_to_take-at-canon: 0.0339}
    source: compiled
    evidence: [camera-shop-0-000232#4]
  - rule: IF customer one_come_in_fine, topic canon THEN say available_in_pink-at-nikon
    support: 2
    probability: 0.7235
    alternatives: {no_it_is_not_available_in_pink-at-canon: 0.0737, not_really_no-at-canon: 0.0703, no_it_is_not_available-at-canon: 0.0684, available-at-canon: 0.064}
    source: compiled
    evidence: [camera-shop-0-000605#8]
  - rule: IF customer one_come_in_purple, topic canon THEN say no_it_is_not_available-at-sony
    support: 2
    probability: 0.3995
    alternatives: {not_really_no-at-sony: 0.3995, not_really_no-at-canon: 0.0905, no_it_is_not_available-at-canon: 0.0723, available-at-canon: 0.0381}
    source: compiled
    evidence: [camera-shop-0-001884#14]
  - rule: IF customer bulb_mode_2, topic canon THEN say equipped-at-canon
    support: 4
    probability: 0.6025
    alternatives: {not_really_no-at-canon: 0.1444, able_to_do_long_exposures_one-at-canon: 0.1015, no_not_full_of_preset_modes-at-canon: 0.0775, not_all_no-at-canon: 0.074}
    source: compiled
    evidence: [camera-shop-0-000042#13, camera-shop-0-000630#20]
  - rule: IF customer uh, topic canon THEN say anything_else-at-canon
    support: 3
    probability: 0.6207
    alternatives: {what-at-canon: 0.3268, what_kind_of_photos_do_you_like_to_take-at-canon: 0.0351, let-at-canon: 0.009, thanks_3-at-canon: 0.0084}
    source: compiled
    evidence: [camera-shop-0-000015#7, camera-shop-0-000016#12, camera-shop-0-000307#9]
  - rule: IF customer this, topic canon THEN say quite_heavy-at-canon
    support: 2
    probability: 0.2922
    alternatives: {not_really_no-at-canon: 0.1993, no_it_is_not_full_of_artistic_modes-at-canon: 0.1577, no_not_very_light-at-canon: 0.1195, not_all_no-at-canon: 0.0744}
    source: compiled
    evidence: [camera-shop-0-000107#9, camera-shop-0-000519#17]
  - rule: IF customer thank_you_everyday_much, topic canon THEN say thanks_2-at-canon
    support: 2
    probability: 0.8385
    alternatives: {thanks_3-at-canon: 0.0485, not_really_no-at-canon: 0.0469, let-at-canon: 0.0382, light_2-at-canon: 0.0279}
    source: compiled
    evidence: [camera-shop-0-000590#14, camera-shop-0-000819#23, camera-shop-0-001288#7]
  - rule: IF customer proper_mostly_camera, topic canon THEN say dslr_one-at-canon
    support: 3
    probability: 0.4798
    alternatives: {full_frame_camera-at-canon: 0.2677, not_really_no-at-canon: 0.1263, expensive_side-at-canon: 0.0715, no_it_is_not_quite_cheap-at-canon: 0.0547}
    source: compiled
    evidence: [camera-shop-0-000021#7, camera-shop-0-000897#13]
  - rule: IF customer ll_think_over, topic canon THEN say time-at-canon
    support: 4
    probability: 0.6975
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-canon: 0.1136, canon_2-at-canon: 0.0876, one_of_our_most_popular_models-at-canon: 0.0736, let-at-canon: 0.0278}
    source: compiled
    evidence: [camera-shop-0-000028#17, camera-shop-0-000414#14, camera-shop-0-000588#13]
  - rule: IF customer canon_come_in_silver, topic canon THEN say no_not_available_in_silver-at-canon
    support: 4
    probability: 0.4095
    alternatives: {not_all_no-at-canon: 0.1669, no_it_is_not_available_in_pink-at-canon: 0.1454, no_it_is_not_available-at-canon: 0.1418, no_not_available_in_white-at-canon: 0.1364}
    source: compiled
    evidence: [camera-shop-0-000159#5, camera-shop-0-000466#4, camera-shop-0-000618#3]
  - rule: IF silence, topic canon THEN say wait-at-counter
    support: 4387
    probability: 0.2953
    alternatives: {not_really_no-at-canon: 0.2106, should_mention_it_is_quite_heavy-at-canon: 0.1825, camera_is_a_dslr-at-canon: 0.1558, one_nice_thing_is_that_it_is_equipped-at-canon: 0.1558}
    source: compiled
    evidence: [camera-shop-0-000006#7, camera-shop-0-000014#5, camera-shop-0-000014#6]
  - rule: IF unknown, topic canon THEN say not_really_no-at-canon
    support: 194
    probability: 0.0945
    alternatives: {canon_2-at-canon: 0.0501, one_of_our_most_popular_models-at-canon: 0.0444, not_all_no-at-canon: 0.0426, no_not_full_of_preset_modes-at-canon: 0.0333}
    source: compiled
    evidence: [camera-shop-0-000019#3, camera-shop-0-000022#30, camera-shop-0-000034#3]
  # topic nikon (its words: nikon, coolpix, available)
  - rule: IF customer family_pictures, topic nikon THEN say let-at-nikon
    support: 316
    probability: 0.3786
    alternatives: {not_really_no-at-nikon: 0.2469, nikon_2-at-nikon: 0.1358, one_of_our_most_popular_models-at-nikon: 0.1226, sony_2-at-nikon: 0.116}
    source: compiled
    evidence: [camera-shop-0-000032#8, camera-shop-0-000079#25, camera-shop-0-000080#5]
  - rule: IF customer thank, topic nikon THEN say coming-at-nikon
    support: 748
    probability: 0.3643
    alternatives: {full_frame_camera-at-nikon: 0.0895, coming-at-sony: 0.0713, anything_else-at-nikon: 0.2773, not_really_no-at-nikon: 0.1975}
    source: compiled
    evidence: [camera-shop-0-000587#14, camera-shop-0-000615#11, camera-shop-0-000704#10]
  - rule: IF customer think_about, topic nikon THEN say time-at-canon
    support: 258
    probability: 0.3045
    alternatives: {time-at-sony: 0.2773, time-at-nikon: 0.2703, nikon_2-at-nikon: 0.0777, one_of_our_most_popular_models-at-nikon: 0.0701}
    source: compiled
    evidence: [camera-shop-0-000001#3, camera-shop-0-000422#20, camera-shop-0-000587#13]
  - rule: IF customer huh_or_see, topic nikon THEN say anything_else-at-nikon
    support: 561
    probability: 0.4994
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-nikon: 0.2648, what-at-nikon: 0.2055, not_really_no-at-nikon: 0.0199, let-at-nikon: 0.0105}
    source: compiled
    evidence: [camera-shop-0-000000#6, camera-shop-0-000022#8, camera-shop-0-000029#6]
  - rule: IF customer camera, topic nikon THEN say nikon_the_sony_and_the_canon-at-middle
    support: 376
    probability: 0.6657
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.2019, not_really_no-at-nikon: 0.0566, want_the_nikon_it_is_available-at-nikon: 0.0415, sony_it_is_available_in_white-at-sony: 0.0343}
    source: compiled
    evidence: [camera-shop-0-000676#4, camera-shop-0-000816#10, camera-shop-0-000949#6]
  - rule: IF customer good_afternoon, topic nikon THEN say how_can_i_help-at-middle
    support: 407
    probability: 0.8283
    alternatives: {not_really_no-at-nikon: 0.0579, nikon_2-at-nikon: 0.0412, one_of_our_most_popular_models-at-nikon: 0.0375, sony_2-at-nikon: 0.0351}
    source: compiled
    evidence: [camera-shop-0-000026#12, camera-shop-0-000086#22, camera-shop-0-000449#3]
  - rule: IF customer hi, topic nikon THEN say how_can_i_help-at-middle
    support: 407
    probability: 0.8099
    alternatives: {equipped_with_many_autofocus_points-at-nikon: 0.0646, many_autofocus_points-at-nikon: 0.0581, nikon_2-at-nikon: 0.0356, one_of_our_most_popular_models-at-nikon: 0.0318}
    source: compiled
    evidence: [camera-shop-0-000000#1, camera-shop-0-000001#1, camera-shop-0-000003#1]
  - rule: IF customer thank_much_or_excuse_or_help, topic nikon THEN say not_really_no-at-nikon
    support: 38
    probability: 0.0732
    alternatives: {anything_else-at-nikon: 0.0507, nikon_2-at-nikon: 0.0489, one_of_our_most_popular_models-at-nikon: 0.0446, sony_2-at-nikon: 0.0417}
    source: compiled
    evidence: [camera-shop-0-000026#9, camera-shop-0-000043#4, camera-shop-0-000072#4]
  - rule: IF customer about, topic nikon THEN say nikon_2-at-nikon
    support: 306
    probability: 0.3406
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.3035, sony_2-at-nikon: 0.2808, not_all_no-at-nikon: 0.048, not_suitable_in_white-at-nikon: 0.0272}
    source: compiled
    evidence: [camera-shop-0-000084#5, camera-shop-0-000662#15, camera-shop-0-000739#5]
  - rule: IF customer about_the_nikon, topic nikon THEN say nikon_2-at-nikon
    support: 318
    probability: 0.3407
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.3033, sony_2-at-nikon: 0.2808, not_all_no-at-nikon: 0.0483, not_suitable_in_white-at-nikon: 0.0269}
    source: compiled
    evidence: [camera-shop-0-000003#3, camera-shop-0-000006#4, camera-shop-0-000017#1]
  - rule: IF customer point_and_shoot, topic nikon THEN say point_and_shoot_camera-at-nikon
    support: 214
    probability: 0.5087
    alternatives: {camera_is_very_light-at-nikon: 0.2396, not_really_no-at-nikon: 0.1475, quite_cheap-at-nikon: 0.0522, light_2-at-nikon: 0.052}
    source: compiled
    evidence: [camera-shop-0-000002#8, camera-shop-0-000022#7, camera-shop-0-000027#5]
  - rule: IF customer about_the_sony, topic nikon THEN say nikon_2-at-nikon
    support: 271
    probability: 0.3406
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.3033, sony_2-at-nikon: 0.2807, not_all_no-at-nikon: 0.0482, not_suitable_in_white-at-nikon: 0.0272}
    source: compiled
    evidence: [camera-shop-0-000456#7]
  - rule: IF customer how_autofocus, topic nikon THEN say equipped_with_many_autofocus_points-at-nikon
    support: 218
    probability: 0.4079
    alternatives: {many_autofocus_points-at-nikon: 0.3681, not_really_no-at-nikon: 0.1069, no_it_is_not_great_at_high_iso-at-nikon: 0.0604, equipped_with_many_autofocus_points_sony-at-sony: 0.0567}
    source: compiled
    evidence: [camera-shop-0-000004#4, camera-shop-0-000007#19, camera-shop-0-000086#24]
  - rule: IF customer hi_2, topic nikon THEN say how_can_i_help-at-middle
    support: 218
    probability: 0.761
    alternatives: {nikon_2-at-nikon: 0.0706, one_of_our_most_popular_models-at-nikon: 0.0634, sony_2-at-nikon: 0.0591, not_really_no-at-nikon: 0.0459}
    source: compiled
    evidence: [camera-shop-0-000258#17, camera-shop-0-001082#5, camera-shop-0-001113#10]
  - rule: IF customer control_manually, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 204
    probability: 0.3863
    alternatives: {not_really_no-at-nikon: 0.3441, now-at-nikon: 0.1009, no_not_a_full_frame_camera-at-nikon: 0.086, no_it_is_not_great_at_high_iso-at-nikon: 0.0828}
    source: compiled
    evidence: [camera-shop-0-000005#14, camera-shop-0-000049#4, camera-shop-0-000091#6]
  - rule: IF customer iso, topic nikon THEN say no_it_is_not_great_at_high_iso-at-nikon
    support: 141
    probability: 0.3554
    alternatives: {not_really_no-at-nikon: 0.3481, now-at-nikon: 0.1007, not_all_no-at-nikon: 0.1005, no_not_fully_manual_if_you_want-at-nikon: 0.0821}
    source: compiled
    evidence: [camera-shop-0-000015#4, camera-shop-0-000049#18, camera-shop-0-000105#27]
  - rule: IF customer artistic_modes, topic nikon THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 129
    probability: 0.3245
    alternatives: {not_really_no-at-nikon: 0.3073, one_is_full_of_preset_modes-at-nikon: 0.1576, now-at-nikon: 0.1088, no_it_is_not_great_at_high_iso-at-nikon: 0.0896}
    source: compiled
    evidence: [camera-shop-0-000036#2, camera-shop-0-000058#4, camera-shop-0-000105#43]
  - rule: IF customer ll, topic nikon THEN say ring_you_up_at_the_counter-at-nikon
    support: 121
    probability: 0.3554
    alternatives: {expensive_side-at-nikon: 0.1335, great_ring_you_but_at_the_counter-at-nikon: 0.11, not_really_no-at-nikon: 0.2055, nikon_2-at-nikon: 0.1957}
    source: compiled
    evidence: [camera-shop-0-000214#19, camera-shop-0-000438#4, camera-shop-0-000635#8]
  - rule: IF customer cheap, topic nikon THEN say quite_cheap-at-nikon
    support: 125
    probability: 0.3558
    alternatives: {quite_great-at-nikon: 0.1914, not_really_no-at-nikon: 0.1775, light_2-at-nikon: 0.1157, equipped_with_many_autofocus_points-at-nikon: 0.0745}
    source: compiled
    evidence: [camera-shop-0-000021#11, camera-shop-0-000031#8, camera-shop-0-000048#4]
  - rule: IF customer purple, topic nikon THEN say available_in_purple-at-nikon
    support: 115
    probability: 0.1628
    alternatives: {available-at-nikon: 0.1254, manual_in_black-at-nikon: 0.1058, available_in_red-at-nikon: 0.1027, not_really_no-at-nikon: 0.0829}
    source: compiled
    evidence: [camera-shop-0-000022#14, camera-shop-0-000045#19, camera-shop-0-000109#6]
  - rule: IF customer ll_canon, topic nikon THEN say ring_you_up_at_the_counter-at-nikon
    support: 93
    probability: 0.2641
    alternatives: {expensive_side-at-nikon: 0.1098, sony_2-at-nikon: 0.2467, not_really_no-at-nikon: 0.2435, no_it_is_not_able_to_do_long_exposures-at-nikon: 0.1359}
    source: compiled
    evidence: [camera-shop-0-000008#9, camera-shop-0-000009#12, camera-shop-0-000034#4]
  - rule: IF customer weigh_a_lot_or_expensive, topic nikon THEN say not_really_no-at-nikon
    support: 45
    probability: 0.1181
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.0439, no_it_is_not_great_at_high_iso-at-nikon: 0.0399, no_unfortunately_this_one_is_not-at-nikon: 0.0375, now-at-nikon: 0.0375}
    source: compiled
    evidence: [camera-shop-0-000031#7, camera-shop-0-000040#4, camera-shop-0-000062#4]
  - rule: IF customer preset_modes, topic nikon THEN say one_is_full_of_preset_modes-at-nikon
    support: 119
    probability: 0.4735
    alternatives: {not_really_no-at-nikon: 0.1639, camera_is_all_in_red-at-nikon: 0.1547, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1391, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.0688}
    source: compiled
    evidence: [camera-shop-0-000001#5, camera-shop-0-000007#20, camera-shop-0-000144#20]
  - rule: IF customer look, topic nikon THEN say let_me_know-at-middle
    support: 105
    probability: 0.6916
    alternatives: {let_me_know-at-counter: 0.1515, not_really_no-at-nikon: 0.0733, nikon_2-at-nikon: 0.0438, one_of_our_most_popular_models-at-nikon: 0.0399}
    source: compiled
    evidence: [camera-shop-0-000026#14, camera-shop-0-000177#18, camera-shop-0-000307#4]
  - rule: IF customer modes, topic nikon THEN say one_is_full_of_preset_modes-at-nikon
    support: 131
    probability: 0.5038
    alternatives: {camera_is_all_in_red-at-nikon: 0.1609, not_really_no-at-nikon: 0.1355, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1326, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.0672}
    source: compiled
    evidence: [camera-shop-0-000049#6, camera-shop-0-000067#11, camera-shop-0-000105#34]
  - rule: IF customer buy, topic nikon THEN say ring_you_up_at_the_counter-at-nikon
    support: 98
    probability: 0.3289
    alternatives: {great_ring_you_but_at_the_counter-at-nikon: 0.1257, expensive_side-at-nikon: 0.116, nikon_2-at-nikon: 0.2165, not_really_no-at-nikon: 0.2129}
    source: compiled
    evidence: [camera-shop-0-000006#11, camera-shop-0-000016#26, camera-shop-0-000051#9]
  - rule: IF customer no_idea_yet_or_not_sure, topic nikon THEN say nikon_2-at-nikon
    support: 12
    probability: 0.2175
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.1958, sony_2-at-nikon: 0.1826, not_really_no-at-nikon: 0.1701, let-at-nikon: 0.1418}
    source: compiled
    evidence: [camera-shop-0-000007#40, camera-shop-0-000115#8, camera-shop-0-000183#4]
  - rule: IF customer come_in_silver, topic nikon THEN say available_silver-at-nikon
    support: 110
    probability: 0.4068
    alternatives: {available_in_pink-at-nikon: 0.1228, available_an_pink-at-nikon: 0.1172, not_really_no-at-nikon: 0.1116, available_fine-at-nikon: 0.086}
    source: compiled
    evidence: [camera-shop-0-000005#13, camera-shop-0-000007#26, camera-shop-0-000031#9]
  - rule: IF customer can_this_do_beauty_retouching, topic nikon THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 80
    probability: 0.3975
    alternatives: {camera_is_equipped_with_glamour_retouch_effects-at-nikon: 0.1952, not_really_no-at-nikon: 0.1718, now-at-nikon: 0.0897, manual_in_black-at-nikon: 0.0708}
    source: compiled
    evidence: [camera-shop-0-000026#10, camera-shop-0-000364#7, camera-shop-0-000595#4]
  - rule: IF customer retouch_effects, topic nikon THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 101
    probability: 0.4645
    alternatives: {camera_is_equipped_with_glamour_retouch_effects-at-nikon: 0.2317, not_really_no-at-nikon: 0.1291, now-at-nikon: 0.0809, manual_in_black-at-nikon: 0.07}
    source: compiled
    evidence: [camera-shop-0-000007#22, camera-shop-0-000022#5, camera-shop-0-000028#14]
  - rule: IF customer red, topic nikon THEN say available_in_red-at-nikon
    support: 83
    probability: 0.1782
    alternatives: {available-at-nikon: 0.134, available_in_purple-at-nikon: 0.1052, manual_in_black-at-nikon: 0.1, not_really_no-at-nikon: 0.0962}
    source: compiled
    evidence: [camera-shop-0-000049#17, camera-shop-0-000094#6, camera-shop-0-000248#5]
  - rule: IF customer camera_or_one, topic nikon THEN say not_really_no-at-nikon
    support: 57
    probability: 0.175
    alternatives: {no_it_is_not_great_at_high_iso-at-nikon: 0.0567, no_not_fully_manual_if_you_want-at-nikon: 0.0562, no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.0558, now-at-nikon: 0.0534}
    source: compiled
    evidence: [camera-shop-0-000048#5, camera-shop-0-000076#7, camera-shop-0-000080#6]
  - rule: IF customer come_in_white, topic nikon THEN say no_not_available_in_white-at-nikon
    support: 75
    probability: 0.1556
    alternatives: {not_really_no-at-nikon: 0.137, one_nice_thing_is_that_it_is_available_in_black-at-nikon: 0.0847, available_silver-at-nikon: 0.0584, available-at-nikon: 0.0536}
    source: compiled
    evidence: [camera-shop-0-000045#14, camera-shop-0-000108#3, camera-shop-0-000167#13]
  - rule: IF customer camera_in_black, topic nikon THEN say available-at-nikon
    support: 87
    probability: 0.2183
    alternatives: {should_mention_it_is_available_in_black-at-nikon: 0.1654, manual_in_black-at-nikon: 0.1505, available_in_purple-at-nikon: 0.1082, available_in_red-at-nikon: 0.1004}
    source: compiled
    evidence: [camera-shop-0-000022#11, camera-shop-0-000170#5, camera-shop-0-000197#8]
  - rule: IF customer full_frame, topic nikon THEN say not_really_no-at-nikon
    support: 35
    probability: 0.3657
    alternatives: {no_not_a_full_frame_camera-at-nikon: 0.3186, not_all_no-at-nikon: 0.1055, no_not_fully_manual_if_you_want-at-nikon: 0.1089, no_it_is_not_great_at_high_iso-at-nikon: 0.1013}
    source: compiled
    evidence: [camera-shop-0-000198#9, camera-shop-0-000240#6, camera-shop-0-000328#10]
  - rule: IF customer can_long_exposure, topic nikon THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 90
    probability: 0.433
    alternatives: {now-at-nikon: 0.2485, not_really_no-at-nikon: 0.2078, want_the_canon_it_is_able-at-sony: 0.058, no_not_fully_manual_if_you_want-at-nikon: 0.0527}
    source: compiled
    evidence: [camera-shop-0-000091#4, camera-shop-0-000094#7, camera-shop-0-000105#41]
  - rule: IF customer full_frame_sensor, topic nikon THEN say not_really_no-at-nikon
    support: 30
    probability: 0.3629
    alternatives: {no_not_a_full_frame_camera-at-nikon: 0.3178, not_all_no-at-nikon: 0.106, no_not_fully_manual_if_you_want-at-nikon: 0.1101, no_it_is_not_great_at_high_iso-at-nikon: 0.1033}
    source: compiled
    evidence: [camera-shop-0-000049#16, camera-shop-0-000114#7, camera-shop-0-000121#6]
  - rule: IF customer come_in_pink, topic nikon THEN say available_in_pink-at-nikon
    support: 76
    probability: 0.4288
    alternatives: {available_silver-at-nikon: 0.1537, not_really_no-at-nikon: 0.1536, available_an_pink-at-nikon: 0.1226, available_in_purple-at-nikon: 0.0877}
    source: compiled
    evidence: [camera-shop-0-000007#21, camera-shop-0-000217#9, camera-shop-0-000275#5]
  - rule: IF customer how_heavy, topic nikon THEN say light_2-at-nikon
    support: 71
    probability: 0.3547
    alternatives: {not_really_no-at-nikon: 0.2044, quite_cheap-at-nikon: 0.1377, no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.0933, equipped_with_many_autofocus_points-at-nikon: 0.0769}
    source: compiled
    evidence: [camera-shop-0-000103#7, camera-shop-0-000270#13, camera-shop-0-000288#8]
  - rule: IF customer one_that_is_more_available, topic nikon THEN say want_the_nikon_it_is_available-at-nikon
    support: 64
    probability: 0.2427
    alternatives: {sony_it_is_available_in_white-at-sony: 0.2019, want_the_nikon_it_is_available-at-canon: 0.1719, want_the_canon_available-at-canon: 0.1485, want_the_sony_it_is_fully_manual-at-sony: 0.0794}
    source: compiled
    evidence: [camera-shop-0-000007#17, camera-shop-0-000011#9, camera-shop-0-000049#15]
  - rule: IF customer can_this_do_long_exposure, topic nikon THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 70
    probability: 0.3867
    alternatives: {not_really_no-at-nikon: 0.2453, now-at-nikon: 0.2372, no_not_fully_manual_if_you_want-at-nikon: 0.0682, no_it_is_not_great_at_high_iso-at-nikon: 0.0626}
    source: compiled
    evidence: [camera-shop-0-000059#7, camera-shop-0-000144#24, camera-shop-0-000177#10]
  - rule: IF customer mirrorless_cameras, topic nikon THEN say no_it_is_not_a_mirrorless_camera-at-nikon
    support: 51
    probability: 0.3511
    alternatives: {not_really_no-at-nikon: 0.3304, not_all_no-at-nikon: 0.1257, quite_cheap-at-nikon: 0.0983, now-at-nikon: 0.0945}
    source: compiled
    evidence: [camera-shop-0-000086#23, camera-shop-0-000105#31, camera-shop-0-000217#5]
  - rule: IF customer high_iso, topic nikon THEN say not_really_no-at-nikon
    support: 27
    probability: 0.3569
    alternatives: {no_it_is_not_great_at_high_iso-at-nikon: 0.3429, now-at-nikon: 0.1035, not_all_no-at-nikon: 0.1002, no_not_fully_manual_if_you_want-at-nikon: 0.0884}
    source: compiled
    evidence: [camera-shop-0-000114#9, camera-shop-0-000167#14, camera-shop-0-000184#7]
  - rule: IF customer control_manually_on_the_canon, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 52
    probability: 0.4415
    alternatives: {not_really_no-at-nikon: 0.3227, now-at-nikon: 0.0921, no_not_a_full_frame_camera-at-nikon: 0.0769, no_it_is_not_great_at_high_iso-at-nikon: 0.0668}
    source: compiled
    evidence: [camera-shop-0-000065#3, camera-shop-0-000430#3, camera-shop-0-000435#3]
  - rule: IF customer dslr_camera, topic nikon THEN say not_really_no-at-nikon
    support: 19
    probability: 0.2533
    alternatives: {no_it_is_not_a_dslr-at-nikon: 0.2117, no_it_is_not_great_at_high_iso-at-nikon: 0.0807, point_and_shoot_camera-at-nikon: 0.0774, now-at-nikon: 0.071}
    source: compiled
    evidence: [camera-shop-0-000203#4, camera-shop-0-000217#8, camera-shop-0-000270#9]
  - rule: IF customer art_filters, topic nikon THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 47
    probability: 0.3037
    alternatives: {not_really_no-at-nikon: 0.2598, one_is_full_of_preset_modes-at-nikon: 0.1807, now-at-nikon: 0.0915, no_it_is_not_great_at_high_iso-at-nikon: 0.0723}
    source: compiled
    evidence: [camera-shop-0-000130#5, camera-shop-0-000144#23, camera-shop-0-000204#12]
  - rule: IF customer one, topic nikon THEN say not_really_no-at-nikon
    support: 16
    probability: 0.2808
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.2181, no_unfortunately_this_one_is_not-at-nikon: 0.1839, quite_cheap-at-nikon: 0.0934, light_2-at-nikon: 0.0917}
    source: compiled
    evidence: [camera-shop-0-000144#21, camera-shop-0-000436#12, camera-shop-0-000746#7]
  - rule: IF customer modes_on_the_nikon, topic nikon THEN say one_is_full_of_preset_modes-at-nikon
    support: 57
    probability: 0.5312
    alternatives: {camera_is_all_in_red-at-nikon: 0.1673, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1242, not_really_no-at-nikon: 0.1119, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.0654}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer come_in_different_colors, topic nikon THEN say available_in_lots_of_colors-at-nikon
    support: 42
    probability: 0.3009
    alternatives: {not_really_no-at-nikon: 0.1125, available_in_purple-at-nikon: 0.1021, available_in_red-at-nikon: 0.0934, available-at-nikon: 0.088}
    source: compiled
    evidence: [camera-shop-0-000042#7, camera-shop-0-000076#5, camera-shop-0-000105#40]
  - rule: IF customer nikon_a_point_and_shoot, topic nikon THEN say point_and_shoot_camera-at-nikon
    support: 58
    probability: 0.599
    alternatives: {camera_is_very_light-at-nikon: 0.2799, not_really_no-at-nikon: 0.0556, quite_cheap-at-nikon: 0.0358, equipped_with_many_autofocus_points-at-nikon: 0.0297}
    source: compiled
    evidence: [camera-shop-0-000007#24, camera-shop-0-000025#8, camera-shop-0-000054#5]
  - rule: IF customer modes_on_the_sony, topic nikon THEN say one_is_full_of_preset_modes-at-nikon
    support: 52
    probability: 0.5149
    alternatives: {camera_is_all_in_red-at-nikon: 0.1624, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1332, not_really_no-at-nikon: 0.123, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.0665}
    source: compiled
    evidence: [camera-shop-0-000214#18, camera-shop-0-001348#7]
  - rule: IF customer iso_on_this_canon, topic nikon THEN say no_it_is_not_great_at_high_iso-at-nikon
    support: 49
    probability: 0.4425
    alternatives: {not_really_no-at-nikon: 0.3048, not_all_no-at-nikon: 0.0934, now-at-nikon: 0.0812, equipped_with_many_autofocus_points-at-nikon: 0.0781}
    source: compiled
    evidence: [camera-shop-0-001933#34]
  - rule: IF customer light, topic nikon THEN say light_2-at-nikon
    support: 30
    probability: 0.279
    alternatives: {not_really_no-at-nikon: 0.1996, quite_cheap-at-nikon: 0.112, no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.081, equipped_with_many_autofocus_points-at-nikon: 0.0731}
    source: compiled
    evidence: [camera-shop-0-000182#11, camera-shop-0-000364#4, camera-shop-0-000536#3]
  - rule: IF customer can_long_exposure_canon, topic nikon THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 44
    probability: 0.4623
    alternatives: {now-at-nikon: 0.255, not_really_no-at-nikon: 0.1706, want_the_canon_it_is_able-at-sony: 0.0614, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.0507}
    source: compiled
    evidence: [camera-shop-0-000498#7, camera-shop-0-001761#4]
  - rule: IF customer camera_do_bulb, topic nikon THEN say not_really_no-at-nikon
    support: 13
    probability: 0.3463
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.2933, now-at-nikon: 0.1421, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1102, no_it_is_not_great_at_high_iso-at-nikon: 0.1081}
    source: compiled
    evidence: [camera-shop-0-000011#4, camera-shop-0-000144#26, camera-shop-0-000177#12]
  - rule: IF customer iso_on_the_nikon, topic nikon THEN say not_really_no-at-nikon
    support: 22
    probability: 0.3552
    alternatives: {no_it_is_not_great_at_high_iso-at-nikon: 0.3502, now-at-nikon: 0.1018, not_all_no-at-nikon: 0.0995, no_not_fully_manual_if_you_want-at-nikon: 0.0933}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer tell_me_about, topic nikon THEN say nikon_2-at-nikon
    support: 32
    probability: 0.3397
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.3026, sony_2-at-nikon: 0.2801, not_all_no-at-nikon: 0.0489, not_suitable_in_white-at-nikon: 0.0287}
    source: compiled
    evidence: [camera-shop-0-000028#12, camera-shop-0-000075#7, camera-shop-0-000191#4]
  - rule: IF customer can_it_do_long_exposure, topic nikon THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 41
    probability: 0.465
    alternatives: {now-at-nikon: 0.2557, not_really_no-at-nikon: 0.1742, want_the_canon_it_is_able-at-sony: 0.0633, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.0419}
    source: compiled
    evidence: [camera-shop-0-000097#5, camera-shop-0-000818#5, camera-shop-0-000833#43]
  - rule: IF customer what_colors_come, topic nikon THEN say available_in_lots_of_colors-at-nikon
    support: 26
    probability: 0.1234
    alternatives: {not_really_no-at-nikon: 0.0897, available_in_purple-at-nikon: 0.0528, available-at-nikon: 0.0498, available_in_red-at-nikon: 0.0497}
    source: compiled
    evidence: [camera-shop-0-000524#4, camera-shop-0-000658#16, camera-shop-0-001869#5]
  - rule: IF customer what_colors_does_this_come, topic nikon THEN say available_in_lots_of_colors-at-nikon
    support: 29
    probability: 0.1616
    alternatives: {not_really_no-at-nikon: 0.1105, available_in_purple-at-nikon: 0.0688, available_in_red-at-nikon: 0.0642, available-at-nikon: 0.0606}
    source: compiled
    evidence: [camera-shop-0-000293#5, camera-shop-0-000482#4, camera-shop-0-000870#7]
  - rule: IF customer come_in_pink_2, topic nikon THEN say available_in_pink-at-nikon
    support: 20
    probability: 0.1561
    alternatives: {not_really_no-at-nikon: 0.1033, available_silver-at-nikon: 0.0863, available_in_purple-at-nikon: 0.0663, available-at-nikon: 0.0605}
    source: compiled
    evidence: [camera-shop-0-000566#3, camera-shop-0-000567#6, camera-shop-0-000742#7]
  - rule: IF customer weigh_a_lot, topic nikon THEN say not_really_no-at-nikon
    support: 11
    probability: 0.2747
    alternatives: {no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.174, no_it_is_not_quite_heavy-at-nikon: 0.1655, light_2-at-nikon: 0.1377, no_it_is_not_great_at_high_iso-at-nikon: 0.0883}
    source: compiled
    evidence: [camera-shop-0-000103#6, camera-shop-0-001020#4, camera-shop-0-001609#8]
  - rule: IF customer one_of_those_mirrorless_cameras, topic nikon THEN say not_really_no-at-nikon
    support: 17
    probability: 0.1864
    alternatives: {no_it_is_not_a_mirrorless_camera-at-nikon: 0.1243, not_all_no-at-nikon: 0.0593, no_it_is_not_great_at_high_iso-at-nikon: 0.0569, no_not_fully_manual_if_you_want-at-nikon: 0.0532}
    source: compiled
    evidence: [camera-shop-0-000022#12, camera-shop-0-000257#5, camera-shop-0-000283#8]
  - rule: IF customer nikon_retouching, topic nikon THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 38
    probability: 0.5282
    alternatives: {camera_is_equipped_with_glamour_retouch_effects-at-nikon: 0.2647, not_really_no-at-nikon: 0.0768, now-at-nikon: 0.0705, manual_in_black-at-nikon: 0.0599}
    source: compiled
    evidence: [camera-shop-0-000056#7, camera-shop-0-000197#12, camera-shop-0-000199#4]
  - rule: IF customer how_autofocus_on_the_nikon, topic nikon THEN say equipped_with_many_autofocus_points-at-nikon
    support: 44
    probability: 0.4348
    alternatives: {many_autofocus_points-at-nikon: 0.3922, not_really_no-at-nikon: 0.0637, equipped_with_many_autofocus_points_sony-at-sony: 0.0598, no_it_is_not_great_at_high_iso-at-nikon: 0.0494}
    source: compiled
    evidence: [camera-shop-0-000000#4, camera-shop-0-000115#4, camera-shop-0-000118#3]
  - rule: IF customer tell_me_about_2, topic nikon THEN say nikon_2-at-nikon
    support: 30
    probability: 0.3401
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.3029, sony_2-at-nikon: 0.2804, not_all_no-at-nikon: 0.0487, not_suitable_in_white-at-nikon: 0.0279}
    source: compiled
    evidence: [camera-shop-0-000238#16, camera-shop-0-000831#8, camera-shop-0-001362#2]
  - rule: IF customer art_filters_on_the_canon, topic nikon THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 30
    probability: 0.3714
    alternatives: {not_really_no-at-nikon: 0.259, one_is_full_of_preset_modes-at-nikon: 0.172, now-at-nikon: 0.0936, camera_is_all_in_red-at-nikon: 0.0697}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer come, topic nikon THEN say anything_else-at-nikon
    support: 3
    probability: 0.0719
    alternatives: {available_in_red-at-nikon: 0.0557, not_really_no-at-nikon: 0.0531, nikon_2-at-nikon: 0.0507, one_of_our_most_popular_models-at-nikon: 0.0463}
    source: compiled
    evidence: [camera-shop-0-000022#13, camera-shop-0-000029#5, camera-shop-0-000042#6]
  - rule: IF customer nikon, topic nikon THEN say quite_cheap-at-nikon
    support: 29
    probability: 0.4302
    alternatives: {quite_great-at-nikon: 0.2328, not_really_no-at-nikon: 0.1411, light_2-at-nikon: 0.1311, no_it_is_not_a_mirrorless_camera-at-nikon: 0.0648}
    source: compiled
    evidence: [camera-shop-0-000081#3, camera-shop-0-000136#3, camera-shop-0-000158#4]
  - rule: IF customer version_or_shoot_afternoon, topic nikon THEN say anything_else-at-nikon
    support: 5
    probability: 0.3912
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-nikon: 0.2076, what-at-nikon: 0.1847, not_really_no-at-nikon: 0.1449, no_it_is_not_great_at_high_iso-at-nikon: 0.0716}
    source: compiled
    evidence: [camera-shop-0-000075#8, camera-shop-0-000197#9, camera-shop-0-001829#5]
  - rule: IF customer full_frame_canon, topic nikon THEN say no_not_a_full_frame_camera-at-nikon
    support: 30
    probability: 0.4154
    alternatives: {not_really_no-at-nikon: 0.3234, not_all_no-at-nikon: 0.1024, no_not_fully_manual_if_you_want-at-nikon: 0.0903, no_it_is_not_great_at_high_iso-at-nikon: 0.0686}
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer sony, topic nikon THEN say quite_cheap-at-nikon
    support: 31
    probability: 0.4258
    alternatives: {quite_great-at-nikon: 0.2327, not_really_no-at-nikon: 0.128, light_2-at-nikon: 0.114, no_it_is_not_on_the_expensive_side-at-nikon: 0.0646}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_point_and_shoot, topic nikon THEN say point_and_shoot_camera-at-nikon
    support: 26
    probability: 0.4945
    alternatives: {camera_is_very_light-at-nikon: 0.2313, not_really_no-at-nikon: 0.1422, equipped_with_many_autofocus_points-at-nikon: 0.0696, many_autofocus_points-at-nikon: 0.0624}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer white_version, topic nikon THEN say no_not_available_in_white-at-nikon
    support: 13
    probability: 0.1472
    alternatives: {not_really_no-at-nikon: 0.1467, one_nice_thing_is_that_it_is_available_in_black-at-nikon: 0.0767, available_silver-at-nikon: 0.0562, no_it_is_not_full_of_artistic_modes-at-nikon: 0.0541}
    source: compiled
    evidence: [camera-shop-0-000076#8, camera-shop-0-001284#18, camera-shop-0-001503#6]
  - rule: IF customer bulb_mode, topic nikon THEN say not_really_no-at-nikon
    support: 10
    probability: 0.2154
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.1429, now-at-nikon: 0.0821, one_is_full_of_preset_modes-at-nikon: 0.0767, no_it_is_not_great_at_high_iso-at-nikon: 0.0709}
    source: compiled
    evidence: [camera-shop-0-000086#26, camera-shop-0-000236#14, camera-shop-0-000402#7]
  - rule: IF customer heavy_is_the_nikon, topic nikon THEN say light_2-at-nikon
    support: 25
    probability: 0.4643
    alternatives: {not_really_no-at-nikon: 0.2046, quite_cheap-at-nikon: 0.141, no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.1094, not_all_no-at-nikon: 0.0807}
    source: compiled
    evidence: [camera-shop-0-000005#12, camera-shop-0-000117#5, camera-shop-0-000147#9]
  - rule: IF customer how_autofocus_sony, topic nikon THEN say equipped_with_many_autofocus_points-at-nikon
    support: 27
    probability: 0.4361
    alternatives: {many_autofocus_points-at-nikon: 0.3933, not_really_no-at-nikon: 0.0612, equipped_with_many_autofocus_points_sony-at-sony: 0.0599, no_it_is_not_great_at_high_iso-at-nikon: 0.0495}
    source: compiled
    evidence: [camera-shop-0-000040#7, camera-shop-0-000047#3, camera-shop-0-000108#10]
  - rule: IF customer alpha, topic nikon THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 23
    probability: 0.3778
    alternatives: {not_really_no-at-nikon: 0.2217, one_is_full_of_preset_modes-at-nikon: 0.2137, now-at-nikon: 0.0827, camera_is_all_in_red-at-nikon: 0.078}
    source: compiled
    evidence: [camera-shop-0-000016#9, camera-shop-0-000086#14, camera-shop-0-000164#7]
  - rule: IF customer glamour, topic nikon THEN say not_really_no-at-nikon
    support: 2
    probability: 0.0865
    alternatives: {equipped_with_glamour_retouch_effects-at-nikon: 0.0703, anything_else-at-nikon: 0.055, no_it_is_not_full_of_artistic_modes-at-nikon: 0.0483, one_is_full_of_preset_modes-at-nikon: 0.0482}
    source: compiled
    evidence: [camera-shop-0-000144#16, camera-shop-0-000233#6, camera-shop-0-001735#6]
  - rule: IF customer thank_2, topic nikon THEN say coming-at-nikon
    support: 10
    probability: 0.638
    alternatives: {full_frame_camera-at-nikon: 0.1375, coming-at-sony: 0.1119, want_the_nikon_it_is_available-at-nikon: 0.0616, sony_it_is_available_in_white-at-sony: 0.0511}
    source: compiled
    evidence: [camera-shop-0-001205#10, camera-shop-0-001813#11]
  - rule: IF customer camera_mirrorless, topic nikon THEN say not_really_no-at-nikon
    support: 5
    probability: 0.1136
    alternatives: {no_it_is_not_a_mirrorless_camera-at-nikon: 0.0582, no_it_is_not_great_at_high_iso-at-nikon: 0.038, not_all_no-at-nikon: 0.0354, now-at-nikon: 0.0348}
    source: compiled
    evidence: [camera-shop-0-000038#5, camera-shop-0-000082#8, camera-shop-0-000232#11]
  - rule: IF customer sony_light, topic nikon THEN say light_2-at-nikon
    support: 22
    probability: 0.4554
    alternatives: {not_really_no-at-nikon: 0.2053, quite_cheap-at-nikon: 0.1484, no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.1091, not_all_no-at-nikon: 0.0818}
    source: compiled
    evidence: [camera-shop-0-000000#7, camera-shop-0-000054#4, camera-shop-0-000081#7]
  - rule: IF customer bulb, topic nikon THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 18
    probability: 0.3184
    alternatives: {not_really_no-at-nikon: 0.3108, now-at-nikon: 0.1411, equipped_with_glamour_retouch_effects-at-nikon: 0.1274, one_is_full_of_preset_modes-at-nikon: 0.1022}
    source: compiled
    evidence: [camera-shop-0-000630#8, camera-shop-0-000774#10]
  - rule: IF customer can_i_get, topic nikon THEN say available-at-nikon
    support: 15
    probability: 0.1588
    alternatives: {available_in_red-at-nikon: 0.1208, manual_in_black-at-nikon: 0.113, should_mention_it_is_available_in_black-at-nikon: 0.1114, available_in_purple-at-nikon: 0.099}
    source: compiled
    evidence: [camera-shop-0-000318#13, camera-shop-0-000449#2, camera-shop-0-000932#10]
  - rule: IF customer much, topic nikon THEN say coming-at-nikon
    support: 18
    probability: 0.3505
    alternatives: {full_frame_camera-at-nikon: 0.0865, coming-at-sony: 0.0685, what-at-nikon: 0.2935, anything_else-at-nikon: 0.201}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000160#12, camera-shop-0-000166#12]
  - rule: IF customer modes_canon, topic nikon THEN say one_is_full_of_preset_modes-at-nikon
    support: 19
    probability: 0.3943
    alternatives: {not_really_no-at-nikon: 0.1525, camera_is_all_in_red-at-nikon: 0.1315, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1201, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.0664}
    source: compiled
    evidence: [camera-shop-0-000682#7, camera-shop-0-000951#5, camera-shop-0-001070#6]
  - rule: IF customer can_that_one_do_long_exposure, topic nikon THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 21
    probability: 0.456
    alternatives: {now-at-nikon: 0.2541, not_really_no-at-nikon: 0.1847, want_the_canon_it_is_able-at-sony: 0.0618, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.0434}
    source: compiled
    evidence: [camera-shop-0-000054#6, camera-shop-0-000371#23, camera-shop-0-001206#5]
  - rule: IF customer dslr, topic nikon THEN say no_it_is_not_a_dslr-at-nikon
    support: 17
    probability: 0.3591
    alternatives: {not_really_no-at-nikon: 0.339, no_it_is_not_great_at_high_iso-at-nikon: 0.1156, point_and_shoot_camera-at-nikon: 0.0954, no_it_is_not_a_mirrorless_camera-at-nikon: 0.091}
    source: compiled
    evidence: [camera-shop-0-000254#13, camera-shop-0-000907#9, camera-shop-0-001823#5]
  - rule: IF customer come_in_pink_3, topic nikon THEN say available_in_pink-at-nikon
    support: 19
    probability: 0.3014
    alternatives: {not_really_no-at-nikon: 0.1315, available_silver-at-nikon: 0.1243, available_an_pink-at-nikon: 0.0926, available_in_purple-at-nikon: 0.0807}
    source: compiled
    evidence: [camera-shop-0-000536#7, camera-shop-0-001105#6, camera-shop-0-001262#12]
  - rule: IF customer canon, topic nikon THEN say not_really_no-at-nikon
    support: 4
    probability: 0.2665
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.2586, no_unfortunately_this_one_is_not-at-nikon: 0.2176, light_2-at-nikon: 0.1139, quite_cheap-at-nikon: 0.1094}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000094#10, camera-shop-0-000098#6]
  - rule: IF customer canon_modes, topic nikon THEN say one_is_full_of_preset_modes-at-nikon
    support: 18
    probability: 0.4687
    alternatives: {not_really_no-at-nikon: 0.1646, camera_is_all_in_red-at-nikon: 0.1529, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1454, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.0684}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer can_the_canon_eos_do_beauty_retouching, topic nikon THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 17
    probability: 0.451
    alternatives: {camera_is_equipped_with_glamour_retouch_effects-at-nikon: 0.2242, not_really_no-at-nikon: 0.1463, now-at-nikon: 0.0852, manual_in_black-at-nikon: 0.0697}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer black, topic nikon THEN say available-at-nikon
    support: 20
    probability: 0.2469
    alternatives: {should_mention_it_is_available_in_black-at-nikon: 0.186, manual_in_black-at-nikon: 0.1685, available_in_purple-at-nikon: 0.1172, available_in_red-at-nikon: 0.1147}
    source: compiled
    evidence: [camera-shop-0-000031#10, camera-shop-0-000334#9, camera-shop-0-000394#16]
  - rule: IF customer canon_a_dslr, topic nikon THEN say no_it_is_not_a_dslr-at-nikon
    support: 21
    probability: 0.4925
    alternatives: {not_really_no-at-nikon: 0.2734, no_it_is_not_a_mirrorless_camera-at-nikon: 0.0861, not_all_no-at-nikon: 0.0768, quite_cheap-at-nikon: 0.0711}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer sony_full_manual_control, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 22
    probability: 0.4626
    alternatives: {not_really_no-at-nikon: 0.3143, now-at-nikon: 0.0874, no_not_a_full_frame_camera-at-nikon: 0.0749, no_it_is_not_great_at_high_iso-at-nikon: 0.0607}
    source: compiled
    evidence: [camera-shop-0-001194#5]
  - rule: IF customer much_2, topic nikon THEN say anything_else-at-nikon
    support: 7
    probability: 0.4451
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-nikon: 0.2363, what-at-nikon: 0.1934, quite_cheap-at-nikon: 0.0666, not_really_no-at-nikon: 0.0376}
    source: compiled
    evidence: [camera-shop-0-000007#25, camera-shop-0-000236#11, camera-shop-0-000929#4]
  - rule: IF customer thank_3, topic nikon THEN say coming-at-nikon
    support: 13
    probability: 0.3408
    alternatives: {full_frame_camera-at-nikon: 0.0832, coming-at-sony: 0.0672, what-at-nikon: 0.299, anything_else-at-nikon: 0.2098}
    source: compiled
    evidence: [camera-shop-0-000031#12, camera-shop-0-000057#10, camera-shop-0-000119#13]
  - rule: IF customer subject, topic nikon THEN say anything_else-at-nikon
    support: 2
    probability: 0.189
    alternatives: {what-at-nikon: 0.1045, what_kind_of_photos_do_you_like_to_take-at-nikon: 0.1, nikon_2-at-nikon: 0.0812, not_really_no-at-nikon: 0.0752}
    source: compiled
    evidence: [camera-shop-0-000160#6, camera-shop-0-000176#4, camera-shop-0-001491#19]
  - rule: IF customer what_but_nikon, topic nikon THEN say nikon_2-at-nikon
    support: 2
    probability: 0.2604
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.2338, sony_2-at-nikon: 0.2171, not_really_no-at-nikon: 0.1396, anything_else-at-nikon: 0.1277}
    source: compiled
    evidence: [camera-shop-0-000225#18, camera-shop-0-000394#14, camera-shop-0-001493#5]
  - rule: IF customer sony_mirrorless, topic nikon THEN say no_it_is_not_a_mirrorless_camera-at-nikon
    support: 18
    probability: 0.4509
    alternatives: {not_really_no-at-nikon: 0.2678, not_all_no-at-nikon: 0.1236, quite_cheap-at-nikon: 0.0804, light_2-at-nikon: 0.0774}
    source: compiled
    evidence: [camera-shop-0-000044#6, camera-shop-0-000190#12, camera-shop-0-000221#17]
  - rule: IF customer nikon_come_colors, topic nikon THEN say available_in_lots_of_colors-at-nikon
    support: 19
    probability: 0.5234
    alternatives: {available_in_purple-at-nikon: 0.1358, available_an_pink-at-nikon: 0.1005, available_in_red-at-nikon: 0.1246, available-at-nikon: 0.1156}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer how_easy, topic nikon THEN say light_2-at-nikon
    support: 9
    probability: 0.2002
    alternatives: {not_really_no-at-nikon: 0.1696, quite_cheap-at-nikon: 0.1171, no_not_a_full_frame_camera-at-nikon: 0.0643, no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.0641}
    source: compiled
    evidence: [camera-shop-0-000774#14, camera-shop-0-001084#8]
  - rule: IF customer want_to_buy_the_eos, topic nikon THEN say ring_you_up_at_the_counter-at-nikon
    support: 9
    probability: 0.305
    alternatives: {expensive_side-at-nikon: 0.1173, not_really_no-at-nikon: 0.2106, nikon_2-at-nikon: 0.1925, one_of_our_most_popular_models-at-nikon: 0.1745}
    source: compiled
    evidence: [camera-shop-0-000085#3, camera-shop-0-000115#11, camera-shop-0-000269#7]
  - rule: IF customer one_dslr, topic nikon THEN say not_really_no-at-nikon
    support: 5
    probability: 0.1769
    alternatives: {no_it_is_not_a_dslr-at-nikon: 0.128, point_and_shoot_camera-at-nikon: 0.0683, no_it_is_not_great_at_high_iso-at-nikon: 0.0574, now-at-nikon: 0.0503}
    source: compiled
    evidence: [camera-shop-0-000052#8, camera-shop-0-000407#4, camera-shop-0-000485#12]
  - rule: IF customer coolpix_a_dslr, topic nikon THEN say no_it_is_not_a_dslr-at-nikon
    support: 14
    probability: 0.3841
    alternatives: {not_really_no-at-nikon: 0.3409, no_it_is_not_great_at_high_iso-at-nikon: 0.096, no_it_is_not_a_mirrorless_camera-at-nikon: 0.0915, now-at-nikon: 0.0874}
    source: compiled
    evidence: [camera-shop-0-000057#8, camera-shop-0-000425#6, camera-shop-0-000489#7]
  - rule: IF customer one_that_is_more, topic nikon THEN say want_the_nikon_it_is_available-at-nikon
    support: 4
    probability: 0.1864
    alternatives: {sony_it_is_available_in_white-at-sony: 0.1551, want_the_nikon_it_is_available-at-canon: 0.1395, want_the_canon_available-at-canon: 0.1231, want_the_sony_it_is_fully_manual-at-sony: 0.0696}
    source: compiled
    evidence: [camera-shop-0-000161#7, camera-shop-0-000519#6, camera-shop-0-000742#27]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want, topic nikon THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 16
    probability: 0.3004
    alternatives: {want_the_nikon_it_is_available-at-nikon: 0.2062, want_the_nikon_it_is_available-at-canon: 0.1664, sony_it_is_available_in_white-at-sony: 0.1655, want_the_canon_available-at-canon: 0.1472}
    source: compiled
    evidence: [camera-shop-0-000007#27, camera-shop-0-000394#17, camera-shop-0-000579#6]
  - rule: IF customer able_to_do_long_exposures, topic nikon THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 5
    probability: 0.1997
    alternatives: {want_the_nikon_it_is_available-at-nikon: 0.1312, now-at-nikon: 0.1218, want_the_canon_it_is_able-at-sony: 0.1203, sony_it_is_available_in_white-at-sony: 0.1134}
    source: compiled
    evidence: [camera-shop-0-000004#6, camera-shop-0-000147#7, camera-shop-0-000690#15]
  - rule: IF customer come_in_silver_camera, topic nikon THEN say available_silver-at-nikon
    support: 14
    probability: 0.5016
    alternatives: {available_in_pink-at-nikon: 0.1489, available_an_pink-at-nikon: 0.1466, available_fine-at-nikon: 0.101, available_in_lots_of_colors-at-nikon: 0.1019}
    source: compiled
    evidence: [camera-shop-0-000049#19, camera-shop-0-000556#7, camera-shop-0-000589#5]
  - rule: IF customer art_filters_on_the_nikon, topic nikon THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 10
    probability: 0.3219
    alternatives: {not_really_no-at-nikon: 0.3179, one_is_full_of_preset_modes-at-nikon: 0.1405, now-at-nikon: 0.1097, no_not_fully_manual_if_you_want-at-nikon: 0.0919}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer control_manually_coolpix, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 11
    probability: 0.375
    alternatives: {not_really_no-at-nikon: 0.3451, now-at-nikon: 0.1113, no_not_a_full_frame_camera-at-nikon: 0.0843, no_it_is_not_great_at_high_iso-at-nikon: 0.0843}
    source: compiled
    evidence: [camera-shop-0-000246#4, camera-shop-0-000464#3, camera-shop-0-000504#5]
  - rule: IF customer can_i_get_black, topic nikon THEN say available-at-nikon
    support: 12
    probability: 0.2486
    alternatives: {should_mention_it_is_available_in_black-at-nikon: 0.1908, manual_in_black-at-nikon: 0.1687, available_in_purple-at-nikon: 0.1175, available_in_red-at-nikon: 0.1141}
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer something_available_in_black_instead, topic nikon THEN say want_the_nikon_it_is_available-at-nikon
    support: 9
    probability: 0.2389
    alternatives: {sony_it_is_available_in_white-at-sony: 0.2133, want_the_nikon_it_is_available-at-canon: 0.1681, want_the_canon_available-at-canon: 0.1456, want_the_sony_it_is_fully_manual-at-sony: 0.0768}
    source: compiled
    evidence: [camera-shop-0-000081#4, camera-shop-0-000223#4, camera-shop-0-000245#11]
  - rule: IF customer something_equipped_with_many_autofocus_points, topic nikon THEN say equipped_with_many_autofocus_points_sony-at-sony
    support: 7
    probability: 0.2864
    alternatives: {want_the_nikon_it_is_available-at-nikon: 0.1964, sony_it_is_available_in_white-at-sony: 0.1691, want_the_nikon_it_is_available-at-canon: 0.147, want_the_canon_available-at-canon: 0.1267}
    source: compiled
    evidence: [camera-shop-0-001183#3, camera-shop-0-001190#5, camera-shop-0-001257#12]
  - rule: IF customer something_fully_manual_if_you_want_instead, topic nikon THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 8
    probability: 0.2719
    alternatives: {want_the_nikon_it_is_available-at-nikon: 0.1997, sony_it_is_available_in_white-at-sony: 0.1612, want_the_nikon_it_is_available-at-canon: 0.1605, want_the_canon_available-at-canon: 0.1413}
    source: compiled
    evidence: [camera-shop-0-000455#5, camera-shop-0-000588#4, camera-shop-0-001386#16]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic nikon THEN say no_it_is_not_a_mirrorless_camera-at-nikon
    support: 7
    probability: 0.347
    alternatives: {not_really_no-at-nikon: 0.3202, not_all_no-at-nikon: 0.1181, quite_cheap-at-nikon: 0.1078, one_is_full_of_preset_modes-at-nikon: 0.1016}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer point_and_shoot_sony, topic nikon THEN say point_and_shoot_camera-at-nikon
    support: 10
    probability: 0.5514
    alternatives: {camera_is_very_light-at-nikon: 0.2589, not_really_no-at-nikon: 0.1098, no_it_is_not_a_dslr-at-nikon: 0.0406, light_2-at-nikon: 0.0393}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000605#10, camera-shop-0-000866#7]
  - rule: IF customer nikon_mirrorless, topic nikon THEN say not_really_no-at-nikon
    support: 6
    probability: 0.2913
    alternatives: {no_it_is_not_a_mirrorless_camera-at-nikon: 0.2434, not_all_no-at-nikon: 0.0976, no_it_is_not_great_at_high_iso-at-nikon: 0.0879, no_not_fully_manual_if_you_want-at-nikon: 0.0832}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer one_that_is_more_equipped, topic nikon THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 2
    probability: 0.1779
    alternatives: {want_the_nikon_it_is_available-at-nikon: 0.1375, sony_it_is_available_in_white-at-sony: 0.114, want_the_nikon_it_is_available-at-canon: 0.1029, want_the_canon_available-at-canon: 0.0904}
    source: compiled
    evidence: [camera-shop-0-000283#10, camera-shop-0-000354#4, camera-shop-0-000507#4]
  - rule: IF customer one_that_is_more_quite, topic nikon THEN say want_the_nikon_it_is_available-at-nikon
    support: 6
    probability: 0.2279
    alternatives: {sony_it_is_available_in_white-at-sony: 0.1866, want_the_nikon_it_is_available-at-canon: 0.1767, want_the_canon_available-at-canon: 0.1578, want_the_sony_it_is_fully_manual-at-sony: 0.0851}
    source: compiled
    evidence: [camera-shop-0-000094#8, camera-shop-0-000184#8, camera-shop-0-000280#6]
  - rule: IF customer something_full_of_preset_modes_instead, topic nikon THEN say sony_full_modes-at-sony
    support: 4
    probability: 0.3689
    alternatives: {one_that_is_full_of_preset_modes-at-nikon: 0.2766, one_that_is_full_of_preset_modes-at-sony: 0.1844, want_the_nikon_it_is_available-at-nikon: 0.0914, sony_it_is_available_in_white-at-sony: 0.0787}
    source: compiled
    evidence: [camera-shop-0-001387#5]
  - rule: IF customer something_great_at_high_iso_instead, topic nikon THEN say no_it_is_not_great_at_high_iso-at-nikon
    support: 3
    probability: 0.3389
    alternatives: {not_really_no-at-nikon: 0.2411, canon_is_the_one_that_is_great_at_high_iso-at-canon: 0.2115, want_the_nikon_it_is_available-at-nikon: 0.1081, sony_it_is_available_in_white-at-sony: 0.1004}
    source: compiled
    evidence: [camera-shop-0-000703#21, camera-shop-0-001424#10]
  - rule: IF customer shot_photos_canon, topic nikon THEN say nikon_2-at-nikon
    support: 2
    probability: 0.1891
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.1695, sony_2-at-nikon: 0.1566, anything_else-at-nikon: 0.1052, not_really_no-at-nikon: 0.0697}
    source: compiled
    evidence: [camera-shop-0-001602#4, camera-shop-0-001635#3]
  - rule: IF customer tell_he_about, topic nikon THEN say nikon_2-at-nikon
    support: 10
    probability: 0.3375
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.3006, sony_2-at-nikon: 0.278, not_all_no-at-nikon: 0.047, anything_else-at-nikon: 0.037}
    source: compiled
    evidence: [camera-shop-0-000595#3, camera-shop-0-000848#10, camera-shop-0-001740#2]
  - rule: IF customer one_expensive_side, topic nikon THEN say expensive_side-at-canon
    support: 5
    probability: 0.4175
    alternatives: {want_the_canon_it_is_on_the_expensive_side-at-canon: 0.4175, want_the_nikon_it_is_available-at-nikon: 0.0607, not_really_no-at-nikon: 0.053, no_it_is_not_on_the_expensive_side-at-nikon: 0.0513}
    source: compiled
    evidence: [camera-shop-0-000088#21, camera-shop-0-000862#10, camera-shop-0-001648#12]
  - rule: IF customer can_i_control_nothing_manually, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 3
    probability: 0.4071
    alternatives: {not_really_no-at-nikon: 0.3171, no_it_is_not_a_dslr-at-nikon: 0.1164, now-at-nikon: 0.0865, no_not_a_full_frame_camera-at-nikon: 0.0729}
    source: compiled
    evidence: [camera-shop-0-000077#10, camera-shop-0-000221#11, camera-shop-0-001089#1]
  - rule: IF customer camera_heavy, topic nikon THEN say not_really_no-at-nikon
    support: 2
    probability: 0.1738
    alternatives: {light_2-at-nikon: 0.1258, point_and_shoot_camera-at-nikon: 0.1093, no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.1011, no_it_is_not_quite_heavy-at-nikon: 0.087}
    source: compiled
    evidence: [camera-shop-0-001323#11, camera-shop-0-001531#22]
  - rule: IF customer heavy, topic nikon THEN say not_really_no-at-nikon
    support: 2
    probability: 0.2855
    alternatives: {no_it_is_not_quite_heavy-at-nikon: 0.2355, no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.2319, light_2-at-nikon: 0.1431, no_it_is_not_great_at_high_iso-at-nikon: 0.0828}
    source: compiled
    evidence: [camera-shop-0-000170#7, camera-shop-0-000746#17, camera-shop-0-001008#5]
  - rule: IF customer how_heavy_is_the_canon, topic nikon THEN say light_2-at-nikon
    support: 6
    probability: 0.3153
    alternatives: {not_really_no-at-nikon: 0.2143, quite_cheap-at-nikon: 0.1246, no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.09, equipped_with_many_autofocus_points-at-nikon: 0.0894}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer come_in_red, topic nikon THEN say available_in_red-at-nikon
    support: 7
    probability: 0.1509
    alternatives: {available-at-nikon: 0.1053, available_in_purple-at-nikon: 0.0862, manual_in_black-at-nikon: 0.0794, not_really_no-at-nikon: 0.076}
    source: compiled
    evidence: [camera-shop-0-000204#13, camera-shop-0-000526#15, camera-shop-0-000556#10]
  - rule: IF customer later_exposure, topic nikon THEN say how_can_i_help-at-middle
    support: 3
    probability: 0.8269
    alternatives: {equipped_with_glamour_retouch_effects-at-nikon: 0.0628, not_really_no-at-nikon: 0.0576, camera_is_equipped_with_glamour_retouch_effects-at-nikon: 0.0299, no_it_is_not_on_the_expensive_side-at-nikon: 0.0229}
    source: compiled
    evidence: [camera-shop-0-000295#7, camera-shop-0-000315#1, camera-shop-0-000334#2]
  - rule: IF customer purple_nikon, topic nikon THEN say available_in_purple-at-nikon
    support: 8
    probability: 0.1984
    alternatives: {available-at-nikon: 0.1403, available_in_red-at-nikon: 0.1202, manual_in_black-at-nikon: 0.1191, should_mention_it_is_available_in_black-at-nikon: 0.0841}
    source: compiled
    evidence: [camera-shop-0-000007#41, camera-shop-0-000026#13, camera-shop-0-000112#3]
  - rule: IF customer canon_have_bulb, topic nikon THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 9
    probability: 0.4246
    alternatives: {not_really_no-at-nikon: 0.2293, now-at-nikon: 0.1292, one_is_full_of_preset_modes-at-nikon: 0.1185, no_it_is_not_able_to_do_long_exposures-at-nikon: 0.0983}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer thank_i_ll_buy, topic nikon THEN say ring_you_up_at_the_counter-at-nikon
    support: 6
    probability: 0.3328
    alternatives: {expensive_side-at-nikon: 0.1235, great_ring_you_but_at_the_counter-at-nikon: 0.1055, not_really_no-at-nikon: 0.2228, nikon_2-at-nikon: 0.2154}
    source: compiled
    evidence: [camera-shop-0-000093#13, camera-shop-0-000107#12, camera-shop-0-000239#4]
  - rule: IF customer point_any_shoot, topic nikon THEN say point_and_shoot_camera-at-nikon
    support: 4
    probability: 0.3882
    alternatives: {camera_is_very_light-at-nikon: 0.1832, not_really_no-at-nikon: 0.1283, equipped_with_many_autofocus_points-at-nikon: 0.0622, one_is_full_of_preset_modes-at-nikon: 0.0565}
    source: compiled
    evidence: [camera-shop-0-000816#11, camera-shop-0-001183#2, camera-shop-0-001520#20]
  - rule: IF customer sony_come_in_white, topic nikon THEN say no_not_available_in_white-at-nikon
    support: 8
    probability: 0.4468
    alternatives: {one_nice_thing_is_that_it_is_available_in_black-at-nikon: 0.2221, available_silver-at-nikon: 0.1186, not_really_no-at-nikon: 0.1272, sony_it_is_available_in_white-at-sony: 0.0853}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000088#8, camera-shop-0-000146#3]
  - rule: IF customer nikon_bulb, topic nikon THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.3205
    alternatives: {not_really_no-at-nikon: 0.3077, now-at-nikon: 0.1454, no_it_is_not_able_to_do_long_exposures-at-nikon: 0.1077, one_is_full_of_preset_modes-at-nikon: 0.1187}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer thank_which, topic nikon THEN say coming-at-nikon
    support: 7
    probability: 0.3461
    alternatives: {full_frame_camera-at-nikon: 0.084, coming-at-sony: 0.0681, what-at-nikon: 0.3007, anything_else-at-nikon: 0.2011}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer thank_about, topic nikon THEN say thanks_2-at-sony
    support: 2
    probability: 0.3847
    alternatives: {time-at-nikon: 0.3847, nikon_2-at-nikon: 0.0847, one_of_our_most_popular_models-at-nikon: 0.0758, sony_2-at-nikon: 0.0702}
    source: compiled
    evidence: [camera-shop-0-000070#8, camera-shop-0-000303#9, camera-shop-0-000414#15]
  - rule: IF customer one_that_is_more_full_modes, topic nikon THEN say sony_full_modes-at-sony
    support: 6
    probability: 0.6838
    alternatives: {want_the_nikon_it_is_available-at-nikon: 0.0973, sony_it_is_available_in_white-at-sony: 0.0815, want_the_nikon_it_is_available-at-canon: 0.0739, want_the_canon_available-at-canon: 0.0635}
    source: compiled
    evidence: [camera-shop-0-000194#12, camera-shop-0-000448#10, camera-shop-0-000581#18]
  - rule: IF customer one_come_in_black, topic nikon THEN say available-at-nikon
    support: 8
    probability: 0.251
    alternatives: {should_mention_it_is_available_in_black-at-nikon: 0.192, manual_in_black-at-nikon: 0.1704, available_in_purple-at-nikon: 0.1137, available_in_red-at-nikon: 0.1088}
    source: compiled
    evidence: [camera-shop-0-000581#10, camera-shop-0-000801#4, camera-shop-0-001060#17]
  - rule: IF customer points, topic nikon THEN say how_can_i_help-at-middle
    support: 3
    probability: 0.784
    alternatives: {equipped_with_many_autofocus_points-at-nikon: 0.0686, many_autofocus_points-at-nikon: 0.062, not_really_no-at-nikon: 0.0483, no_not_available_in_white-at-nikon: 0.0371}
    source: compiled
    evidence: [camera-shop-0-001634#4]
  - rule: IF customer white_version_of_the_nikon, topic nikon THEN say no_not_available_in_white-at-nikon
    support: 6
    probability: 0.3187
    alternatives: {not_really_no-at-nikon: 0.2829, one_nice_thing_is_that_it_is_available_in_black-at-nikon: 0.1548, available_silver-at-nikon: 0.0904, no_not_fully_manual_if_you_want-at-nikon: 0.0854}
    source: compiled
    evidence: [camera-shop-0-000369#7, camera-shop-0-000651#5, camera-shop-0-000722#8]
  - rule: IF customer can_it_do_bulb_exposures, topic nikon THEN say not_really_no-at-nikon
    support: 3
    probability: 0.3649
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.2622, now-at-nikon: 0.1419, no_it_is_not_great_at_high_iso-at-nikon: 0.1189, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1121}
    source: compiled
    evidence: [camera-shop-0-000241#2, camera-shop-0-001671#9, camera-shop-0-001945#6]
  - rule: IF customer coolpix_come, topic nikon THEN say available_in_pink-at-nikon
    support: 8
    probability: 0.5256
    alternatives: {available_silver-at-nikon: 0.1651, available_an_pink-at-nikon: 0.1456, available_in_lots_of_colors-at-nikon: 0.0848, no_not_available_in_white-at-nikon: 0.0789}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer can_i_get_black_2, topic nikon THEN say available-at-nikon
    support: 5
    probability: 0.2415
    alternatives: {should_mention_it_is_available_in_black-at-nikon: 0.1876, manual_in_black-at-nikon: 0.1647, available_in_purple-at-nikon: 0.1153, available_in_red-at-nikon: 0.1044}
    source: compiled
    evidence: [camera-shop-0-000251#2, camera-shop-0-001209#22, camera-shop-0-001348#25]
  - rule: IF customer sony_black, topic nikon THEN say available-at-nikon
    support: 6
    probability: 0.219
    alternatives: {should_mention_it_is_available_in_black-at-nikon: 0.1612, manual_in_black-at-nikon: 0.1525, available_in_purple-at-nikon: 0.1201, available_in_red-at-nikon: 0.1056}
    source: compiled
    evidence: [camera-shop-0-000086#19, camera-shop-0-000134#2, camera-shop-0-000194#21]
  - rule: IF customer if, topic nikon THEN say how_can_i_help-at-middle
    support: 3
    probability: 0.6882
    alternatives: {no_it_is_not_able_to_do_long_exposures-at-nikon: 0.1519, now-at-nikon: 0.084, not_really_no-at-nikon: 0.0554, want_the_canon_it_is_able-at-sony: 0.0204}
    source: compiled
    evidence: [camera-shop-0-000604#8]
  - rule: IF customer you, topic nikon THEN say anything_else-at-nikon
    support: 2
    probability: 0.5023
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-nikon: 0.2653, what-at-nikon: 0.2091, coming-at-nikon: 0.0114, let-at-nikon: 0.0095}
    source: compiled
    evidence: [camera-shop-0-001118#8, camera-shop-0-001818#6]
  - rule: IF customer something_quite_cheap_instead, topic nikon THEN say want_quite_cheap-at-nikon
    support: 3
    probability: 0.4346
    alternatives: {want_quite_cheap-at-sony: 0.2897, want_the_nikon_it_is_available-at-nikon: 0.1055, sony_it_is_available_in_white-at-sony: 0.0876, want_the_nikon_it_is_available-at-canon: 0.0826}
    source: compiled
    evidence: [camera-shop-0-000445#17, camera-shop-0-000675#15, camera-shop-0-001424#7]
  - rule: IF customer canon_weigh_a_lot, topic nikon THEN say no_it_is_not_quite_heavy-at-nikon
    support: 5
    probability: 0.2739
    alternatives: {no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.2611, not_really_no-at-nikon: 0.2304, light_2-at-nikon: 0.1659, not_all_no-at-nikon: 0.0688}
    source: compiled
    evidence: [camera-shop-0-001100#8]
  - rule: IF customer say_, topic nikon THEN say anything_else-at-nikon
    support: 3
    probability: 0.2742
    alternatives: {nikon_2-at-nikon: 0.1638, one_of_our_most_popular_models-at-nikon: 0.1471, what_kind_of_photos_do_you_like_to_take-at-nikon: 0.1453, sony_2-at-nikon: 0.135}
    source: compiled
    evidence: [camera-shop-0-000257#6, camera-shop-0-000783#9]
  - rule: IF customer night_iso, topic nikon THEN say no_it_is_not_great_at_high_iso-at-nikon
    support: 3
    probability: 0.2585
    alternatives: {anything_else-at-nikon: 0.1868, not_really_no-at-nikon: 0.1827, what-at-nikon: 0.1055, what_kind_of_photos_do_you_like_to_take-at-nikon: 0.0986}
    source: compiled
    evidence: [camera-shop-0-000905#3, camera-shop-0-001513#13]
  - rule: IF customer one_that_is_more_equipped_autofocus_points, topic nikon THEN say equipped_with_many_autofocus_points-at-nikon
    support: 2
    probability: 0.2615
    alternatives: {equipped_with_many_autofocus_points_sony-at-sony: 0.2537, many_autofocus_points-at-nikon: 0.2371, want_the_nikon_it_is_available-at-nikon: 0.1148, sony_it_is_available_in_white-at-sony: 0.1005}
    source: compiled
    evidence: [camera-shop-0-000411#13, camera-shop-0-000416#7, camera-shop-0-000630#11]
  - rule: IF customer camera_come_in_red, topic nikon THEN say available_in_red-at-nikon
    support: 3
    probability: 0.2227
    alternatives: {available-at-nikon: 0.1443, available_in_purple-at-nikon: 0.1209, not_really_no-at-nikon: 0.1091, manual_in_black-at-nikon: 0.1088}
    source: compiled
    evidence: [camera-shop-0-000038#8, camera-shop-0-000674#8, camera-shop-0-000995#12]
  - rule: IF customer thanks, topic nikon THEN say thanks_2-at-sony
    support: 3
    probability: 0.2034
    alternatives: {coming-at-nikon: 0.0894, nikon_2-at-nikon: 0.0866, what-at-nikon: 0.0864, one_of_our_most_popular_models-at-nikon: 0.078}
    source: compiled
    evidence: [camera-shop-0-000522#4, camera-shop-0-000580#15, camera-shop-0-000829#9]
  - rule: IF customer i, topic nikon THEN say anything_else-at-nikon
    support: 4
    probability: 0.5065
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-nikon: 0.2693, what-at-nikon: 0.2052, let-at-nikon: 0.0096, not_really_no-at-nikon: 0.0094}
    source: compiled
    evidence: [camera-shop-0-000061#4, camera-shop-0-000248#3, camera-shop-0-000618#16]
  - rule: IF customer i_2, topic nikon THEN say anything_else-at-nikon
    support: 3
    probability: 0.4359
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-nikon: 0.2301, what-at-nikon: 0.2004, no_it_is_not_able_to_do_long_exposures-at-nikon: 0.0762, now-at-nikon: 0.0471}
    source: compiled
    evidence: [camera-shop-0-000526#13, camera-shop-0-001324#21, camera-shop-0-001491#7]
  - rule: IF customer one_come_in_fine, topic nikon THEN say available_in_pink-at-nikon
    support: 2
    probability: 0.1182
    alternatives: {available-at-nikon: 0.1104, available_in_purple-at-nikon: 0.0928, manual_in_black-at-nikon: 0.0849, should_mention_it_is_available_in_black-at-nikon: 0.0735}
    source: compiled
    evidence: [camera-shop-0-001426#4, camera-shop-0-001584#13, camera-shop-0-001764#6]
  - rule: IF customer one_come_in_purple, topic nikon THEN say available_in_purple-at-nikon
    support: 4
    probability: 0.146
    alternatives: {available-at-nikon: 0.1015, not_really_no-at-nikon: 0.0976, manual_in_black-at-nikon: 0.0895, available_in_red-at-nikon: 0.0866}
    source: compiled
    evidence: [camera-shop-0-001970#6]
  - rule: IF customer can_this_do_dog_exposure, topic nikon THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 4
    probability: 0.3301
    alternatives: {not_really_no-at-nikon: 0.2866, now-at-nikon: 0.2194, no_it_is_not_great_at_high_iso-at-nikon: 0.0847, no_not_fully_manual_if_you_want-at-nikon: 0.0792}
    source: compiled
    evidence: [camera-shop-0-000556#8, camera-shop-0-001457#8]
  - rule: IF customer bulb_mode_2, topic nikon THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 4
    probability: 0.2411
    alternatives: {want_the_nikon_it_is_available-at-nikon: 0.1517, not_really_no-at-nikon: 0.1381, want_the_nikon_it_is_available-at-canon: 0.1251, sony_it_is_available_in_white-at-sony: 0.1232}
    source: compiled
    evidence: [camera-shop-0-001332#14, camera-shop-0-001673#13]
  - rule: IF customer one_have_full_manual, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 4
    probability: 0.3658
    alternatives: {not_really_no-at-nikon: 0.3522, now-at-nikon: 0.1032, no_not_a_full_frame_camera-at-nikon: 0.0897, no_it_is_not_great_at_high_iso-at-nikon: 0.0892}
    source: compiled
    evidence: [camera-shop-0-000238#40, camera-shop-0-000748#14, camera-shop-0-001609#6]
  - rule: IF customer uh, topic nikon THEN say anything_else-at-nikon
    support: 3
    probability: 0.5073
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-nikon: 0.2705, what-at-nikon: 0.2063, let-at-nikon: 0.0093, not_really_no-at-nikon: 0.0067}
    source: compiled
    evidence: [camera-shop-0-000015#7, camera-shop-0-000016#12, camera-shop-0-000307#9]
  - rule: IF customer this, topic nikon THEN say quite_heavy-at-canon
    support: 2
    probability: 0.7744
    alternatives: {not_really_no-at-nikon: 0.0722, no_it_is_not_full_of_artistic_modes-at-nikon: 0.0602, no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.047, no_it_is_not_quite_heavy-at-nikon: 0.0462}
    source: compiled
    evidence: [camera-shop-0-001351#6]
  - rule: IF customer proper_mostly_camera, topic nikon THEN say no_it_is_not_a_dslr-at-nikon
    support: 3
    probability: 0.3872
    alternatives: {not_really_no-at-nikon: 0.2882, no_not_a_full_frame_camera-at-nikon: 0.1673, not_all_no-at-nikon: 0.081, no_it_is_not_a_mirrorless_camera-at-nikon: 0.0764}
    source: compiled
    evidence: [camera-shop-0-000836#6, camera-shop-0-000927#9]
  - rule: IF customer ll_think_over, topic nikon THEN say time-at-canon
    support: 4
    probability: 0.7043
    alternatives: {nikon_2-at-nikon: 0.0823, one_of_our_most_popular_models-at-nikon: 0.074, what-at-nikon: 0.0718, sony_2-at-nikon: 0.0677}
    source: compiled
    evidence: [camera-shop-0-000028#17, camera-shop-0-000414#14, camera-shop-0-000588#13]
  - rule: IF customer alpha_heavy, topic nikon THEN say no_it_is_not_quite_heavy-at-sony
    support: 3
    probability: 0.8039
    alternatives: {not_really_no-at-nikon: 0.0702, quite_cheap-at-nikon: 0.0515, light_2-at-nikon: 0.0474, no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.027}
    source: compiled
    evidence: [camera-shop-0-000119#8, camera-shop-0-000491#6, camera-shop-0-000672#4]
  - rule: IF silence, topic nikon THEN say wait-at-counter
    support: 4387
    probability: 0.2755
    alternatives: {not_really_no-at-nikon: 0.2048, one_nice_thing_is_that_it_is_available_in_silver-at-nikon: 0.1826, one_is_full_of_preset_modes-at-nikon: 0.1781, camera_is_available_in_red-at-nikon: 0.1591}
    source: compiled
    evidence: [camera-shop-0-000001#4, camera-shop-0-000002#9, camera-shop-0-000004#5]
  - rule: IF unknown, topic nikon THEN say not_really_no-at-nikon
    support: 185
    probability: 0.0717
    alternatives: {nikon_2-at-nikon: 0.0446, one_of_our_most_popular_models-at-nikon: 0.0406, sony_2-at-nikon: 0.0382, one_is_full_of_preset_modes-at-nikon: 0.031}
    source: compiled
    evidence: [camera-shop-0-000000#5, camera-shop-0-000007#11, camera-shop-0-000008#6]
  # topic sony (its words: sony, alpha)
  - rule: IF customer family_pictures, topic sony THEN say let-at-sony
    support: 484
    probability: 0.4082
    alternatives: {not_really_no-at-sony: 0.2429, sony_2-at-sony: 0.1239, one_of_our_most_popular_models-at-sony: 0.1168, nikon_2-at-sony: 0.1082}
    source: compiled
    evidence: [camera-shop-0-000029#12, camera-shop-0-000043#3, camera-shop-0-000045#9]
  - rule: IF customer thank, topic sony THEN say thanks_2-at-canon
    support: 378
    probability: 0.296
    alternatives: {thanks_2-at-sony: 0.2866, thanks_2-at-nikon: 0.2709, what-at-sony: 0.1, not_really_no-at-sony: 0.0464}
    source: compiled
    evidence: [camera-shop-0-000063#5, camera-shop-0-000720#8, camera-shop-0-001054#9]
  - rule: IF customer think_about, topic sony THEN say what-at-sony
    support: 104
    probability: 0.2895
    alternatives: {camera_its_a_fully_frame-at-sony: 0.0349, sony_2-at-sony: 0.2449, one_of_our_most_popular_models-at-sony: 0.2174, nikon_2-at-sony: 0.2133}
    source: compiled
    evidence: [camera-shop-0-000246#9, camera-shop-0-000314#5, camera-shop-0-000393#6]
  - rule: IF customer huh_or_see, topic sony THEN say anything_else-at-sony
    support: 559
    probability: 0.6077
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-sony: 0.2125, what-at-sony: 0.132, now-at-sony: 0.0256, not_really_no-at-sony: 0.0223}
    source: compiled
    evidence: [camera-shop-0-000010#7, camera-shop-0-000010#13, camera-shop-0-000016#17]
  - rule: IF customer camera, topic sony THEN say nikon_the_sony_and_the_canon-at-middle
    support: 376
    probability: 0.6439
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.1952, not_really_no-at-sony: 0.0708, sony_2-at-sony: 0.0467, one_of_our_most_popular_models-at-sony: 0.0434}
    source: compiled
    evidence: [camera-shop-0-000686#4, camera-shop-0-001286#7]
  - rule: IF customer good_afternoon, topic sony THEN say how_can_i_help-at-middle
    support: 407
    probability: 0.8024
    alternatives: {not_really_no-at-sony: 0.0654, sony_2-at-sony: 0.0471, one_of_our_most_popular_models-at-sony: 0.0439, nikon_2-at-sony: 0.0411}
    source: compiled
    evidence: [camera-shop-0-000184#11, camera-shop-0-000742#16, camera-shop-0-001176#7]
  - rule: IF customer hi, topic sony THEN say how_can_i_help-at-middle
    support: 407
    probability: 0.8125
    alternatives: {equipped_with_many_autofocus_points-at-sony: 0.0663, sony_2-at-sony: 0.0437, one_of_our_most_popular_models-at-sony: 0.0395, nikon_2-at-sony: 0.0379}
    source: compiled
    evidence: [camera-shop-0-000000#1, camera-shop-0-000001#1, camera-shop-0-000003#1]
  - rule: IF customer thank_much_or_excuse_or_help, topic sony THEN say not_really_no-at-sony
    support: 39
    probability: 0.0739
    alternatives: {sony_2-at-sony: 0.0518, one_of_our_most_popular_models-at-sony: 0.0481, anything_else-at-sony: 0.0472, nikon_2-at-sony: 0.0453}
    source: compiled
    evidence: [camera-shop-0-000021#3, camera-shop-0-000062#17, camera-shop-0-000082#6]
  - rule: IF customer about, topic sony THEN say sony_2-at-sony
    support: 313
    probability: 0.3299
    alternatives: {one_of_our_most_popular_models-at-sony: 0.2906, nikon_2-at-sony: 0.2864, lot_really_no-at-sony: 0.0704, not_really_no-at-sony: 0.0227}
    source: compiled
    evidence: [camera-shop-0-000197#3, camera-shop-0-000252#2, camera-shop-0-000619#5]
  - rule: IF customer about_the_nikon, topic sony THEN say sony_2-at-sony
    support: 314
    probability: 0.3303
    alternatives: {one_of_our_most_popular_models-at-sony: 0.2908, nikon_2-at-sony: 0.2865, lot_really_no-at-sony: 0.0707, not_really_no-at-sony: 0.0218}
    source: compiled
    evidence: [camera-shop-0-000309#7, camera-shop-0-000532#9, camera-shop-0-000833#4]
  - rule: IF customer point_and_shoot, topic sony THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 214
    probability: 0.3622
    alternatives: {not_really_no-at-sony: 0.3595, expensive_side-at-sony: 0.1269, no_it_is_not_great_at_high_iso-at-sony: 0.0772, no_unfortunately_this_one_is_not-at-sony: 0.0742}
    source: compiled
    evidence: [camera-shop-0-000007#9, camera-shop-0-000022#26, camera-shop-0-000028#10]
  - rule: IF customer about_the_sony, topic sony THEN say sony_2-at-sony
    support: 275
    probability: 0.3295
    alternatives: {one_of_our_most_popular_models-at-sony: 0.2902, nikon_2-at-sony: 0.286, lot_really_no-at-sony: 0.0707, not_really_no-at-sony: 0.0237}
    source: compiled
    evidence: [camera-shop-0-000001#6, camera-shop-0-000004#8, camera-shop-0-000008#4]
  - rule: IF customer how_autofocus, topic sony THEN say equipped_with_many_autofocus_points-at-sony
    support: 219
    probability: 0.5509
    alternatives: {not_really_no-at-sony: 0.1807, expensive_side-at-sony: 0.0958, quite_cheap-at-sony: 0.0873, light_2-at-sony: 0.0854}
    source: compiled
    evidence: [camera-shop-0-000005#10, camera-shop-0-000052#16, camera-shop-0-000071#5]
  - rule: IF customer hi_2, topic sony THEN say how_can_i_help-at-middle
    support: 218
    probability: 0.7305
    alternatives: {sony_2-at-sony: 0.0749, one_of_our_most_popular_models-at-sony: 0.0678, nikon_2-at-sony: 0.0653, not_really_no-at-sony: 0.0615}
    source: compiled
    evidence: [camera-shop-0-000016#25, camera-shop-0-000389#3, camera-shop-0-000621#8]
  - rule: IF customer control_manually, topic sony THEN say fully_manual_if_you_want-at-sony
    support: 206
    probability: 0.6561
    alternatives: {not_really_no-at-sony: 0.1602, no_not_a_full_frame_camera-at-sony: 0.0766, no_it_is_not_great_at_high_iso-at-sony: 0.0544, one_is_full_of_preset_modes-at-sony: 0.0527}
    source: compiled
    evidence: [camera-shop-0-000005#6, camera-shop-0-000013#4, camera-shop-0-000016#10]
  - rule: IF customer iso, topic sony THEN say not_really_no-at-sony
    support: 67
    probability: 0.3711
    alternatives: {no_it_is_not_great_at_high_iso-at-sony: 0.3555, no_unfortunately_this_one_is_not_2-at-sony: 0.0852, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0996, light_2-at-sony: 0.0886}
    source: compiled
    evidence: [camera-shop-0-000012#5, camera-shop-0-000016#18, camera-shop-0-000028#11]
  - rule: IF customer artistic_modes, topic sony THEN say full_of_artistic_modes_which_makes_it_great-at-sony
    support: 126
    probability: 0.3659
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.2066, not_really_no-at-sony: 0.1968, full_of_preset_modes_which_makes-at-sony: 0.1572, no_it_is_not_great_at_high_iso-at-sony: 0.0673}
    source: compiled
    evidence: [camera-shop-0-000138#7, camera-shop-0-000196#6, camera-shop-0-000197#5]
  - rule: IF customer ll, topic sony THEN say ring_you_up_at_the_counter-at-sony
    support: 75
    probability: 0.2483
    alternatives: {excellent_choice_let_s_go-at-sony: 0.2457, sony_2-at-sony: 0.1819, one_of_our_most_popular_models-at-sony: 0.1645, not_really_no-at-sony: 0.1596}
    source: compiled
    evidence: [camera-shop-0-000002#10, camera-shop-0-000021#12, camera-shop-0-000026#15]
  - rule: IF customer cheap, topic sony THEN say quite_cheap-at-sony
    support: 126
    probability: 0.4108
    alternatives: {not_really_no-at-sony: 0.1975, light_2-at-sony: 0.1412, no_unfortunately_this_one_is_not-at-sony: 0.0854, equipped_with_many_autofocus_points-at-sony: 0.0813}
    source: compiled
    evidence: [camera-shop-0-000022#25, camera-shop-0-000081#5, camera-shop-0-000101#9]
  - rule: IF customer purple, topic sony THEN say not_really_no-at-sony
    support: 53
    probability: 0.2132
    alternatives: {no_it_is_not_available-at-sony: 0.184, available-at-sony: 0.1206, no_it_is_not_available_in_red-at-sony: 0.1094, no_not_available_in_lots_of_colors-at-sony: 0.078}
    source: compiled
    evidence: [camera-shop-0-000008#5, camera-shop-0-000032#5, camera-shop-0-000052#14]
  - rule: IF customer ll_canon, topic sony THEN say ring_you_up_at_the_counter-at-sony
    support: 67
    probability: 0.2679
    alternatives: {excellent_choice_let_s_go-at-sony: 0.2597, not_really_no-at-sony: 0.2276, able_to_do_long_exposures_one-at-sony: 0.1416, let-at-sony: 0.1032}
    source: compiled
    evidence: [camera-shop-0-000008#9, camera-shop-0-000009#12, camera-shop-0-000034#4]
  - rule: IF customer weigh_a_lot_or_expensive, topic sony THEN say not_really_no-at-sony
    support: 46
    probability: 0.1053
    alternatives: {no_unfortunately_this_one_is_not-at-sony: 0.0511, no_it_is_not_on_the_expensive_side-at-sony: 0.0437, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.034, expensive_side-at-sony: 0.0333}
    source: compiled
    evidence: [camera-shop-0-000045#11, camera-shop-0-000088#11, camera-shop-0-000101#4]
  - rule: IF customer preset_modes, topic sony THEN say one_is_full_of_preset_modes-at-sony
    support: 120
    probability: 0.3903
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.3336, not_really_no-at-sony: 0.1134, full_of_artistic_modes_which_makes_it_great-at-sony: 0.1127, one_2-at-sony: 0.0448}
    source: compiled
    evidence: [camera-shop-0-000028#5, camera-shop-0-000076#9, camera-shop-0-000190#8]
  - rule: IF customer look, topic sony THEN say let_me_know-at-middle
    support: 105
    probability: 0.6771
    alternatives: {let_me_know-at-counter: 0.1483, not_really_no-at-sony: 0.0719, sony_2-at-sony: 0.0534, one_of_our_most_popular_models-at-sony: 0.0493}
    source: compiled
    evidence: [camera-shop-0-000223#13, camera-shop-0-000340#6, camera-shop-0-000503#11]
  - rule: IF customer modes, topic sony THEN say one_is_full_of_preset_modes-at-sony
    support: 131
    probability: 0.414
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.3551, full_of_artistic_modes_which_makes_it_great-at-sony: 0.1087, not_really_no-at-sony: 0.0832, one_2-at-sony: 0.0389}
    source: compiled
    evidence: [camera-shop-0-000022#23, camera-shop-0-000026#5, camera-shop-0-000062#19]
  - rule: IF customer buy, topic sony THEN say ring_you_up_at_the_counter-at-sony
    support: 60
    probability: 0.2277
    alternatives: {excellent_choice_let_s_go-at-sony: 0.2139, sony_2-at-sony: 0.1996, one_of_our_most_popular_models-at-sony: 0.1809, not_really_no-at-sony: 0.1778}
    source: compiled
    evidence: [camera-shop-0-000016#26, camera-shop-0-000133#15, camera-shop-0-000193#5]
  - rule: IF customer no_idea_yet_or_not_sure, topic sony THEN say sony_2-at-sony
    support: 12
    probability: 0.2193
    alternatives: {one_of_our_most_popular_models-at-sony: 0.1984, nikon_2-at-sony: 0.191, not_really_no-at-sony: 0.1614, let-at-sony: 0.1307}
    source: compiled
    evidence: [camera-shop-0-000190#11, camera-shop-0-000217#10, camera-shop-0-000935#8]
  - rule: IF customer come_in_silver, topic sony THEN say available_silver-at-sony
    support: 106
    probability: 0.411
    alternatives: {not_really_no-at-sony: 0.1385, one_2-at-sony: 0.0943, no_it_is_not_available_in_pink-at-sony: 0.0939, available_in_white-at-sony: 0.0767}
    source: compiled
    evidence: [camera-shop-0-000007#8, camera-shop-0-000022#21, camera-shop-0-000030#3]
  - rule: IF customer can_this_do_beauty_retouching, topic sony THEN say not_really_no-at-sony
    support: 46
    probability: 0.3076
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-sony: 0.2945, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0902, no_it_is_not_great_at_high_iso-at-sony: 0.0787, no_it_is_not_available-at-sony: 0.0779}
    source: compiled
    evidence: [camera-shop-0-000052#12, camera-shop-0-000060#10, camera-shop-0-000088#9]
  - rule: IF customer retouch_effects, topic sony THEN say no_not_equipped_with_glamour_retouch_effects-at-sony
    support: 100
    probability: 0.4261
    alternatives: {not_really_no-at-sony: 0.3321, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0847, no_it_is_not_available-at-sony: 0.0813, no_it_is_not_great_at_high_iso-at-sony: 0.0758}
    source: compiled
    evidence: [camera-shop-0-000010#6, camera-shop-0-000025#2, camera-shop-0-000194#20]
  - rule: IF customer red, topic sony THEN say not_really_no-at-sony
    support: 40
    probability: 0.2641
    alternatives: {no_it_is_not_available_in_red-at-sony: 0.1959, no_it_is_not_available-at-sony: 0.1388, available-at-sony: 0.1357, no_not_available_in_lots_of_colors-at-sony: 0.0866}
    source: compiled
    evidence: [camera-shop-0-000113#5, camera-shop-0-000134#12, camera-shop-0-000213#10]
  - rule: IF customer camera_or_one, topic sony THEN say not_really_no-at-sony
    support: 38
    probability: 0.1458
    alternatives: {light_2-at-sony: 0.0493, no_it_is_not_great_at_high_iso-at-sony: 0.0486, fully_manual_if_you_want-at-sony: 0.0474, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.047}
    source: compiled
    evidence: [camera-shop-0-000144#14, camera-shop-0-001043#19, camera-shop-0-001126#7]
  - rule: IF customer come_in_white, topic sony THEN say available_in_white-at-sony
    support: 73
    probability: 0.1821
    alternatives: {not_really_no-at-sony: 0.1603, one_2-at-sony: 0.1192, no_it_is_not_available-at-sony: 0.0674, available-at-sony: 0.0645}
    source: compiled
    evidence: [camera-shop-0-000029#11, camera-shop-0-000353#14, camera-shop-0-000444#15]
  - rule: IF customer camera_in_black, topic sony THEN say available-at-sony
    support: 84
    probability: 0.2731
    alternatives: {not_really_no-at-sony: 0.1416, no_it_is_not_available-at-sony: 0.1345, available_fine-at-sony: 0.1269, no_it_is_not_available_in_red-at-sony: 0.1151}
    source: compiled
    evidence: [camera-shop-0-000105#16, camera-shop-0-000144#6, camera-shop-0-000257#12]
  - rule: IF customer full_frame, topic sony THEN say no_not_a_full_frame_camera-at-sony
    support: 75
    probability: 0.3755
    alternatives: {not_really_no-at-sony: 0.2712, lot_really_no-at-sony: 0.0997, fully_manual_if_you_want-at-sony: 0.0834, no_it_is_not_great_at_high_iso-at-sony: 0.0757}
    source: compiled
    evidence: [camera-shop-0-000123#12, camera-shop-0-000184#10, camera-shop-0-000247#13]
  - rule: IF customer can_long_exposure, topic sony THEN say able_to_do_long_exposures_one-at-sony
    support: 91
    probability: 0.5922
    alternatives: {which_makes_it_good_or_art_school-at-sony: 0.1437, want_the_canon_it_is_able-at-canon: 0.1074, not_really_no-at-sony: 0.0871, one_2-at-sony: 0.0696}
    source: compiled
    evidence: [camera-shop-0-000109#5, camera-shop-0-000147#8, camera-shop-0-000187#10]
  - rule: IF customer full_frame_sensor, topic sony THEN say no_not_a_full_frame_camera-at-sony
    support: 66
    probability: 0.3668
    alternatives: {not_really_no-at-sony: 0.2792, lot_really_no-at-sony: 0.1, fully_manual_if_you_want-at-sony: 0.0838, no_it_is_not_great_at_high_iso-at-sony: 0.0789}
    source: compiled
    evidence: [camera-shop-0-000125#10, camera-shop-0-000144#12, camera-shop-0-000258#3]
  - rule: IF customer come_in_pink, topic sony THEN say no_it_is_not_available_in_pink-at-sony
    support: 75
    probability: 0.3256
    alternatives: {not_really_no-at-sony: 0.2778, available_silver-at-sony: 0.1154, no_it_is_not_available-at-sony: 0.1065, one_2-at-sony: 0.0883}
    source: compiled
    evidence: [camera-shop-0-000029#9, camera-shop-0-000247#14, camera-shop-0-000287#12]
  - rule: IF customer how_heavy, topic sony THEN say light_2-at-sony
    support: 72
    probability: 0.3247
    alternatives: {not_really_no-at-sony: 0.1679, quite_cheap-at-sony: 0.1233, no_it_is_not_quite_heavy-at-sony: 0.1164, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.085}
    source: compiled
    evidence: [camera-shop-0-000022#28, camera-shop-0-000052#15, camera-shop-0-000202#10]
  - rule: IF customer one_that_is_more_available, topic sony THEN say canon_fully_manual_if_you_want-at-canon
    support: 13
    probability: 0.3162
    alternatives: {available_black-at-sony: 0.1426, nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.1379, want_the_canon-at-canon: 0.1343, not_really_no-at-sony: 0.2691}
    source: compiled
    evidence: [camera-shop-0-000288#13, camera-shop-0-000332#7, camera-shop-0-000706#5]
  - rule: IF customer can_this_do_long_exposure, topic sony THEN say able_to_do_long_exposures_one-at-sony
    support: 69
    probability: 0.5074
    alternatives: {which_makes_it_good_or_art_school-at-sony: 0.1253, not_really_no-at-sony: 0.1117, want_the_canon_it_is_able-at-canon: 0.0918, one_2-at-sony: 0.0683}
    source: compiled
    evidence: [camera-shop-0-000028#9, camera-shop-0-000044#4, camera-shop-0-000164#8]
  - rule: IF customer mirrorless_cameras, topic sony THEN say mirrorless_camera-at-sony
    support: 51
    probability: 0.3856
    alternatives: {not_really_no-at-sony: 0.2218, quite_cheap-at-sony: 0.0901, light_2-at-sony: 0.0899, expensive_side-at-sony: 0.0817}
    source: compiled
    evidence: [camera-shop-0-000016#14, camera-shop-0-000247#3, camera-shop-0-000320#7]
  - rule: IF customer high_iso, topic sony THEN say not_really_no-at-sony
    support: 27
    probability: 0.3789
    alternatives: {no_it_is_not_great_at_high_iso-at-sony: 0.3481, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.1022, expensive_side-at-sony: 0.0857, no_unfortunately_this_one_is_not_2-at-sony: 0.0851}
    source: compiled
    evidence: [camera-shop-0-000005#8, camera-shop-0-000007#7, camera-shop-0-000053#9]
  - rule: IF customer control_manually_on_the_canon, topic sony THEN say fully_manual_if_you_want-at-sony
    support: 53
    probability: 0.7169
    alternatives: {not_really_no-at-sony: 0.115, no_not_a_full_frame_camera-at-sony: 0.0654, one_is_full_of_preset_modes-at-sony: 0.0574, full_of_preset_modes_which_makes-at-sony: 0.0453}
    source: compiled
    evidence: [camera-shop-0-000285#15, camera-shop-0-000403#10, camera-shop-0-000598#26]
  - rule: IF customer dslr_camera, topic sony THEN say not_really_no-at-sony
    support: 25
    probability: 0.2622
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.1536, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.09, no_unfortunately_this_one_is_not_2-at-sony: 0.072, no_it_is_not_great_at_high_iso-at-sony: 0.0705}
    source: compiled
    evidence: [camera-shop-0-000010#9, camera-shop-0-000052#13, camera-shop-0-000204#6]
  - rule: IF customer art_filters, topic sony THEN say full_of_artistic_modes_which_makes_it_great-at-sony
    support: 49
    probability: 0.3622
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.2352, full_of_preset_modes_which_makes-at-sony: 0.183, not_really_no-at-sony: 0.1649, no_it_is_not_great_at_high_iso-at-sony: 0.0547}
    source: compiled
    evidence: [camera-shop-0-000204#4, camera-shop-0-000223#12, camera-shop-0-000353#7]
  - rule: IF customer one, topic sony THEN say not_really_no-at-sony
    support: 17
    probability: 0.1961
    alternatives: {no_unfortunately_this_one_is_not-at-sony: 0.1842, no_it_is_not_on_the_expensive_side-at-sony: 0.1657, no_it_is_not-at-sony: 0.1057, expensive_side-at-sony: 0.0846}
    source: compiled
    evidence: [camera-shop-0-000012#6, camera-shop-0-000245#8, camera-shop-0-000309#13]
  - rule: IF customer modes_on_the_nikon, topic sony THEN say one_is_full_of_preset_modes-at-sony
    support: 56
    probability: 0.4343
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.3738, full_of_artistic_modes_which_makes_it_great-at-sony: 0.1033, not_really_no-at-sony: 0.0543, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.0344}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer come_in_different_colors, topic sony THEN say not_really_no-at-sony
    support: 15
    probability: 0.283
    alternatives: {no_not_available_in_lots_of_colors-at-sony: 0.2386, no_it_is_not_available-at-sony: 0.1409, available-at-sony: 0.1093, no_it_is_not_available_in_red-at-sony: 0.1071}
    source: compiled
    evidence: [camera-shop-0-000025#3, camera-shop-0-000067#4, camera-shop-0-000098#5]
  - rule: IF customer nikon_a_point_and_shoot, topic sony THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 57
    probability: 0.4581
    alternatives: {not_really_no-at-sony: 0.3011, expensive_side-at-sony: 0.1278, no_unfortunately_this_one_is_not-at-sony: 0.0571, ring_you_up_at_the_counter-at-sony: 0.0559}
    source: compiled
    evidence: [camera-shop-0-000101#2, camera-shop-0-000452#2]
  - rule: IF customer modes_on_the_sony, topic sony THEN say one_is_full_of_preset_modes-at-sony
    support: 53
    probability: 0.4264
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.3661, full_of_artistic_modes_which_makes_it_great-at-sony: 0.1104, not_really_no-at-sony: 0.0621, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.035}
    source: compiled
    evidence: [camera-shop-0-000069#4, camera-shop-0-000082#7, camera-shop-0-000137#2]
  - rule: IF customer iso_on_this_canon, topic sony THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 49
    probability: 0.4485
    alternatives: {not_really_no-at-sony: 0.3058, equipped_with_many_autofocus_points-at-sony: 0.0869, quite_cheap-at-sony: 0.0812, no_unfortunately_this_one_is_not_2-at-sony: 0.0776}
    source: compiled
    evidence: [camera-shop-0-000332#5, camera-shop-0-000690#22, camera-shop-0-001791#7]
  - rule: IF customer light, topic sony THEN say light_2-at-sony
    support: 29
    probability: 0.2931
    alternatives: {not_really_no-at-sony: 0.1907, quite_cheap-at-sony: 0.1158, no_it_is_not_quite_heavy-at-sony: 0.1096, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.0829}
    source: compiled
    evidence: [camera-shop-0-000466#13, camera-shop-0-000963#5, camera-shop-0-001064#7]
  - rule: IF customer can_long_exposure_canon, topic sony THEN say able_to_do_long_exposures_one-at-sony
    support: 45
    probability: 0.5833
    alternatives: {which_makes_it_good_or_art_school-at-sony: 0.1404, want_the_canon_it_is_able-at-canon: 0.1058, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.0678, not_really_no-at-sony: 0.0666}
    source: compiled
    evidence: [camera-shop-0-000320#6, camera-shop-0-001378#7, camera-shop-0-001799#4]
  - rule: IF customer camera_do_bulb, topic sony THEN say not_really_no-at-sony
    support: 15
    probability: 0.3654
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.3024, no_not_equipped_with_glamour_retouch_effects-at-sony: 0.1133, one_is_full_of_preset_modes-at-sony: 0.1097, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.1092}
    source: compiled
    evidence: [camera-shop-0-000371#15, camera-shop-0-000412#12, camera-shop-0-000422#13]
  - rule: IF customer iso_on_the_nikon, topic sony THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 40
    probability: 0.3943
    alternatives: {not_really_no-at-sony: 0.3469, light_2-at-sony: 0.0885, no_unfortunately_this_one_is_not_2-at-sony: 0.0853, equipped_with_many_autofocus_points-at-sony: 0.085}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer tell_me_about, topic sony THEN say sony_2-at-sony
    support: 32
    probability: 0.3268
    alternatives: {one_of_our_most_popular_models-at-sony: 0.288, nikon_2-at-sony: 0.2836, lot_really_no-at-sony: 0.0708, not_really_no-at-sony: 0.0308}
    source: compiled
    evidence: [camera-shop-0-000387#6, camera-shop-0-000520#2, camera-shop-0-000595#11]
  - rule: IF customer can_it_do_long_exposure, topic sony THEN say able_to_do_long_exposures_one-at-sony
    support: 42
    probability: 0.6101
    alternatives: {which_makes_it_good_or_art_school-at-sony: 0.1464, want_the_canon_it_is_able-at-canon: 0.1123, one_2-at-sony: 0.0684, not_really_no-at-sony: 0.0629}
    source: compiled
    evidence: [camera-shop-0-000002#4, camera-shop-0-000005#3, camera-shop-0-000123#15]
  - rule: IF customer what_colors_come, topic sony THEN say not_really_no-at-sony
    support: 15
    probability: 0.153
    alternatives: {no_not_available_in_lots_of_colors-at-sony: 0.0907, no_it_is_not_available-at-sony: 0.065, one_is_full_of_preset_modes-at-sony: 0.0559, available-at-sony: 0.0532}
    source: compiled
    evidence: [camera-shop-0-000556#20, camera-shop-0-000587#11, camera-shop-0-001123#6]
  - rule: IF customer what_colors_does_this_come, topic sony THEN say not_really_no-at-sony
    support: 20
    probability: 0.2074
    alternatives: {no_not_available_in_lots_of_colors-at-sony: 0.1152, no_it_is_not_available-at-sony: 0.0842, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0662, no_it_is_not_available_in_red-at-sony: 0.0661}
    source: compiled
    evidence: [camera-shop-0-000048#6, camera-shop-0-000088#15, camera-shop-0-000105#14]
  - rule: IF customer come_in_pink_2, topic sony THEN say not_really_no-at-sony
    support: 12
    probability: 0.1747
    alternatives: {no_it_is_not_available_in_pink-at-sony: 0.1294, available_silver-at-sony: 0.0778, no_it_is_not_available-at-sony: 0.0726, one_2-at-sony: 0.0576}
    source: compiled
    evidence: [camera-shop-0-000173#3, camera-shop-0-000195#3, camera-shop-0-000285#6]
  - rule: IF customer weigh_a_lot, topic sony THEN say not_really_no-at-sony
    support: 14
    probability: 0.2424
    alternatives: {no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.1418, no_it_is_not_quite_heavy-at-sony: 0.1207, light_2-at-sony: 0.1201, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0809}
    source: compiled
    evidence: [camera-shop-0-000004#7, camera-shop-0-000007#6, camera-shop-0-000167#17]
  - rule: IF customer one_of_those_mirrorless_cameras, topic sony THEN say mirrorless_camera-at-sony
    support: 25
    probability: 0.1812
    alternatives: {not_really_no-at-sony: 0.1397, light_2-at-sony: 0.0539, quite_cheap-at-sony: 0.0492, one_is_full_of_preset_modes-at-sony: 0.0488}
    source: compiled
    evidence: [camera-shop-0-000006#10, camera-shop-0-000009#8, camera-shop-0-000101#7]
  - rule: IF customer nikon_retouching, topic sony THEN say no_not_equipped_with_glamour_retouch_effects-at-sony
    support: 36
    probability: 0.5405
    alternatives: {not_really_no-at-sony: 0.2815, nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.0643, no_it_is_not_available-at-sony: 0.0573, anything_else-at-sony: 0.0564}
    source: compiled
    evidence: [camera-shop-0-000556#17, camera-shop-0-000951#12]
  - rule: IF customer how_autofocus_on_the_nikon, topic sony THEN say equipped_with_many_autofocus_points-at-sony
    support: 43
    probability: 0.6569
    alternatives: {expensive_side-at-sony: 0.0881, not_really_no-at-sony: 0.1137, quite_cheap-at-sony: 0.0716, light_2-at-sony: 0.0698}
    source: compiled
    evidence: [camera-shop-0-000630#4, camera-shop-0-001042#7]
  - rule: IF customer tell_me_about_2, topic sony THEN say sony_2-at-sony
    support: 30
    probability: 0.3283
    alternatives: {one_of_our_most_popular_models-at-sony: 0.2894, nikon_2-at-sony: 0.2849, lot_really_no-at-sony: 0.0706, not_really_no-at-sony: 0.0268}
    source: compiled
    evidence: [camera-shop-0-000067#3, camera-shop-0-000229#4, camera-shop-0-000291#3]
  - rule: IF customer art_filters_on_the_canon, topic sony THEN say full_of_artistic_modes_which_makes_it_great-at-sony
    support: 31
    probability: 0.4181
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.2176, full_of_preset_modes_which_makes-at-sony: 0.1647, not_really_no-at-sony: 0.1514, no_not_equipped_with_glamour_retouch_effects-at-sony: 0.0482}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer come, topic sony THEN say not_really_no-at-sony
    support: 2
    probability: 0.0813
    alternatives: {anything_else-at-sony: 0.0803, sony_2-at-sony: 0.0643, quite_cheap-at-sony: 0.0618, one_of_our_most_popular_models-at-sony: 0.0589}
    source: compiled
    evidence: [camera-shop-0-000321#5, camera-shop-0-000521#15, camera-shop-0-000872#13]
  - rule: IF customer nikon, topic sony THEN say quite_cheap-at-sony
    support: 27
    probability: 0.515
    alternatives: {light_2-at-sony: 0.1656, not_really_no-at-sony: 0.1549, no_unfortunately_this_one_is_not-at-sony: 0.0874, mirrorless_camera-at-sony: 0.0771}
    source: compiled
    evidence: [camera-shop-0-000194#19, camera-shop-0-001462#1]
  - rule: IF customer version_or_shoot_afternoon, topic sony THEN say anything_else-at-sony
    support: 5
    probability: 0.4595
    alternatives: {not_really_no-at-sony: 0.172, what_kind_of_photos_do_you_like_to_take-at-sony: 0.1698, what-at-sony: 0.1141, light_2-at-sony: 0.0847}
    source: compiled
    evidence: [camera-shop-0-000133#13, camera-shop-0-001252#20, camera-shop-0-001284#33]
  - rule: IF customer full_frame_canon, topic sony THEN say no_not_a_full_frame_camera-at-sony
    support: 31
    probability: 0.5238
    alternatives: {not_really_no-at-sony: 0.2047, lot_really_no-at-sony: 0.1239, now-at-sony: 0.0746, fully_manual_if_you_want-at-sony: 0.073}
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer sony, topic sony THEN say quite_cheap-at-sony
    support: 33
    probability: 0.5406
    alternatives: {light_2-at-sony: 0.1501, no_unfortunately_this_one_is_not-at-sony: 0.0945, not_really_no-at-sony: 0.1381, no_it_is_not_on_the_expensive_side-at-sony: 0.0767}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_point_and_shoot, topic sony THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 26
    probability: 0.3369
    alternatives: {not_really_no-at-sony: 0.3182, expensive_side-at-sony: 0.118, one_is_full_of_preset_modes-at-sony: 0.0776, light_2-at-sony: 0.0731}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer white_version, topic sony THEN say available_in_white-at-sony
    support: 14
    probability: 0.1494
    alternatives: {not_really_no-at-sony: 0.1475, one_2-at-sony: 0.098, one_is_full_of_preset_modes-at-sony: 0.053, no_it_is_not_available-at-sony: 0.0528}
    source: compiled
    evidence: [camera-shop-0-000362#14, camera-shop-0-000440#8, camera-shop-0-000490#5]
  - rule: IF customer bulb_mode, topic sony THEN say not_really_no-at-sony
    support: 11
    probability: 0.2423
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.155, one_is_full_of_preset_modes-at-sony: 0.089, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0731, no_it_is_not_great_at_high_iso-at-sony: 0.0716}
    source: compiled
    evidence: [camera-shop-0-000105#10, camera-shop-0-000223#6, camera-shop-0-000309#14]
  - rule: IF customer heavy_is_the_nikon, topic sony THEN say light_2-at-sony
    support: 23
    probability: 0.409
    alternatives: {no_it_is_not_quite_heavy-at-sony: 0.147, not_really_no-at-sony: 0.1427, quite_cheap-at-sony: 0.1252, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.1044}
    source: compiled
    evidence: [camera-shop-0-000005#12, camera-shop-0-000117#5, camera-shop-0-000147#9]
  - rule: IF customer how_autofocus_sony, topic sony THEN say equipped_with_many_autofocus_points-at-sony
    support: 28
    probability: 0.6689
    alternatives: {not_really_no-at-sony: 0.1029, expensive_side-at-sony: 0.0864, quite_cheap-at-sony: 0.0721, light_2-at-sony: 0.0697}
    source: compiled
    evidence: [camera-shop-0-000040#7, camera-shop-0-000108#10, camera-shop-0-000144#3]
  - rule: IF customer alpha, topic sony THEN say full_of_artistic_modes_which_makes_it_great-at-sony
    support: 26
    probability: 0.442
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.2521, full_of_preset_modes_which_makes-at-sony: 0.1947, not_really_no-at-sony: 0.0774, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.0339}
    source: compiled
    evidence: [camera-shop-0-000016#9, camera-shop-0-000086#14, camera-shop-0-000164#7]
  - rule: IF customer glamour, topic sony THEN say not_really_no-at-sony
    support: 2
    probability: 0.0877
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.0598, no_not_equipped_with_glamour_retouch_effects-at-sony: 0.0562, anything_else-at-sony: 0.0548, full_of_artistic_modes_which_makes_it_great-at-sony: 0.0546}
    source: compiled
    evidence: [camera-shop-0-000158#3, camera-shop-0-000223#9, camera-shop-0-000258#21]
  - rule: IF customer thank_2, topic sony THEN say thanks_2-at-canon
    support: 5
    probability: 0.2556
    alternatives: {thanks_2-at-nikon: 0.2556, thanks_2-at-sony: 0.2556, how_can_i_help-at-middle: 0.1534, sony_2-at-sony: 0.0797}
    source: compiled
    evidence: [camera-shop-0-001456#4]
  - rule: IF customer camera_mirrorless, topic sony THEN say not_really_no-at-sony
    support: 4
    probability: 0.1022
    alternatives: {mirrorless_camera-at-sony: 0.0712, one_2-at-sony: 0.0333, no_it_is_not_great_at_high_iso-at-sony: 0.0322, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0308}
    source: compiled
    evidence: [camera-shop-0-000511#33, camera-shop-0-001087#7, camera-shop-0-001519#4]
  - rule: IF customer sony_light, topic sony THEN say light_2-at-sony
    support: 24
    probability: 0.4123
    alternatives: {not_really_no-at-sony: 0.1533, no_it_is_not_quite_heavy-at-sony: 0.1388, quite_cheap-at-sony: 0.1276, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.0973}
    source: compiled
    evidence: [camera-shop-0-000000#7, camera-shop-0-000054#4, camera-shop-0-000081#7]
  - rule: IF customer bulb, topic sony THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 19
    probability: 0.3384
    alternatives: {not_really_no-at-sony: 0.3241, no_not_equipped_with_glamour_retouch_effects-at-sony: 0.1269, able_to_do_long_exposures_one-at-sony: 0.1087, one_is_full_of_preset_modes-at-sony: 0.1019}
    source: compiled
    evidence: [camera-shop-0-000244#9, camera-shop-0-000245#5, camera-shop-0-000320#8]
  - rule: IF customer can_i_get, topic sony THEN say available-at-sony
    support: 15
    probability: 0.1876
    alternatives: {not_really_no-at-sony: 0.1704, no_it_is_not_available_in_red-at-sony: 0.1406, no_it_is_not_available-at-sony: 0.1288, available_fine-at-sony: 0.0968}
    source: compiled
    evidence: [camera-shop-0-000194#13, camera-shop-0-000428#6, camera-shop-0-000870#20]
  - rule: IF customer much, topic sony THEN say thanks_2-at-sony
    support: 13
    probability: 0.3857
    alternatives: {thanks_2-at-nikon: 0.2967, thanks_2-at-canon: 0.1186, what-at-sony: 0.1412, dslr_one-at-sony: 0.0577}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000160#12, camera-shop-0-000166#12]
  - rule: IF customer modes_canon, topic sony THEN say one_is_full_of_preset_modes-at-sony
    support: 19
    probability: 0.3472
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.2963, not_really_no-at-sony: 0.116, full_of_artistic_modes_which_makes_it_great-at-sony: 0.1018, equipped_with_many_autofocus_points-at-sony: 0.0489}
    source: compiled
    evidence: [camera-shop-0-000105#12, camera-shop-0-000144#8, camera-shop-0-000268#3]
  - rule: IF customer can_that_one_do_long_exposure, topic sony THEN say able_to_do_long_exposures_one-at-sony
    support: 21
    probability: 0.6067
    alternatives: {which_makes_it_good_or_art_school-at-sony: 0.1458, want_the_canon_it_is_able-at-canon: 0.1113, not_really_no-at-sony: 0.0693, one_2-at-sony: 0.0669}
    source: compiled
    evidence: [camera-shop-0-000026#4, camera-shop-0-000062#20, camera-shop-0-000113#6]
  - rule: IF customer dslr, topic sony THEN say not_really_no-at-sony
    support: 7
    probability: 0.3436
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.278, no_unfortunately_this_one_is_not_2-at-sony: 0.1116, no_it_is_not_great_at_high_iso-at-sony: 0.1016, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.1182}
    source: compiled
    evidence: [camera-shop-0-000101#5, camera-shop-0-000247#10, camera-shop-0-000440#5]
  - rule: IF customer come_in_pink_3, topic sony THEN say not_really_no-at-sony
    support: 8
    probability: 0.2356
    alternatives: {no_it_is_not_available_in_pink-at-sony: 0.2312, available_silver-at-sony: 0.0971, no_it_is_not_available-at-sony: 0.093, one_2-at-sony: 0.0727}
    source: compiled
    evidence: [camera-shop-0-000045#10, camera-shop-0-000309#8, camera-shop-0-000870#11]
  - rule: IF customer canon, topic sony THEN say no_unfortunately_this_one_is_not-at-sony
    support: 15
    probability: 0.1889
    alternatives: {no_it_is_not_on_the_expensive_side-at-sony: 0.1705, not_really_no-at-sony: 0.1602, no_it_is_not-at-sony: 0.1096, expensive_side-at-sony: 0.0797}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000094#10, camera-shop-0-000098#6]
  - rule: IF customer canon_modes, topic sony THEN say one_is_full_of_preset_modes-at-sony
    support: 18
    probability: 0.3873
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.3305, full_of_artistic_modes_which_makes_it_great-at-sony: 0.1203, not_really_no-at-sony: 0.1125, one_2-at-sony: 0.0441}
    source: compiled
    evidence: [camera-shop-0-000584#2, camera-shop-0-000665#7, camera-shop-0-000730#3]
  - rule: IF customer can_the_canon_eos_do_beauty_retouching, topic sony THEN say no_not_equipped_with_glamour_retouch_effects-at-sony
    support: 17
    probability: 0.4027
    alternatives: {not_really_no-at-sony: 0.3277, one_is_full_of_preset_modes-at-sony: 0.1029, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0855, no_it_is_not_available-at-sony: 0.0811}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer black, topic sony THEN say available-at-sony
    support: 21
    probability: 0.2929
    alternatives: {available_fine-at-sony: 0.1318, no_it_is_not_available-at-sony: 0.1287, not_really_no-at-sony: 0.1238, no_it_is_not_available_in_red-at-sony: 0.117}
    source: compiled
    evidence: [camera-shop-0-000005#11, camera-shop-0-000066#7, camera-shop-0-000081#12]
  - rule: IF customer canon_a_dslr, topic sony THEN say no_it_is_not_a_dslr-at-sony
    support: 22
    probability: 0.406
    alternatives: {not_really_no-at-sony: 0.2832, no_unfortunately_this_one_is_not_2-at-sony: 0.1278, now-at-sony: 0.0957, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0873}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer sony_full_manual_control, topic sony THEN say fully_manual_if_you_want-at-sony
    support: 23
    probability: 0.7604
    alternatives: {not_really_no-at-sony: 0.0959, no_not_a_full_frame_camera-at-sony: 0.0637, which_makes_it_good_or_art_school-at-sony: 0.0412, what-at-sony: 0.0388}
    source: compiled
    evidence: [camera-shop-0-000051#5, camera-shop-0-000052#20, camera-shop-0-000460#3]
  - rule: IF customer much_2, topic sony THEN say anything_else-at-sony
    support: 7
    probability: 0.5207
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-sony: 0.1844, what-at-sony: 0.1602, quite_cheap-at-sony: 0.0952, not_really_no-at-sony: 0.0394}
    source: compiled
    evidence: [camera-shop-0-000742#20, camera-shop-0-000750#19, camera-shop-0-000911#12]
  - rule: IF customer thank_3, topic sony THEN say thanks_2-at-nikon
    support: 12
    probability: 0.4978
    alternatives: {thanks_2-at-canon: 0.1659, thanks_2-at-sony: 0.1659, what-at-sony: 0.1207, dslr_one-at-sony: 0.0496}
    source: compiled
    evidence: [camera-shop-0-000031#12, camera-shop-0-000057#10, camera-shop-0-000119#13]
  - rule: IF customer subject, topic sony THEN say anything_else-at-sony
    support: 2
    probability: 0.1658
    alternatives: {not_really_no-at-sony: 0.1, sony_2-at-sony: 0.0858, one_of_our_most_popular_models-at-sony: 0.0786, nikon_2-at-sony: 0.075}
    source: compiled
    evidence: [camera-shop-0-001201#4, camera-shop-0-001322#4, camera-shop-0-001547#23]
  - rule: IF customer what_but_nikon, topic sony THEN say sony_2-at-sony
    support: 2
    probability: 0.2793
    alternatives: {one_of_our_most_popular_models-at-sony: 0.2489, nikon_2-at-sony: 0.2431, anything_else-at-sony: 0.1179, not_really_no-at-sony: 0.1108}
    source: compiled
    evidence: [camera-shop-0-000052#1, camera-shop-0-000106#1, camera-shop-0-000194#23]
  - rule: IF customer sony_mirrorless, topic sony THEN say mirrorless_camera-at-sony
    support: 20
    probability: 0.5724
    alternatives: {not_really_no-at-sony: 0.1727, no_unfortunately_this_one_is_not-at-sony: 0.0875, quite_cheap-at-sony: 0.0844, light_2-at-sony: 0.083}
    source: compiled
    evidence: [camera-shop-0-000044#6, camera-shop-0-000190#12, camera-shop-0-000221#17]
  - rule: IF customer nikon_come_colors, topic sony THEN say no_not_available_in_lots_of_colors-at-sony
    support: 18
    probability: 0.3519
    alternatives: {not_really_no-at-sony: 0.2408, no_it_is_not_available-at-sony: 0.1599, available-at-sony: 0.1291, no_it_is_not_available_in_red-at-sony: 0.1183}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer how_easy, topic sony THEN say light_2-at-sony
    support: 10
    probability: 0.1754
    alternatives: {not_really_no-at-sony: 0.1399, quite_cheap-at-sony: 0.0994, no_it_is_not_quite_heavy-at-sony: 0.0665, no_unfortunately_this_one_is_not-at-sony: 0.0523}
    source: compiled
    evidence: [camera-shop-0-000247#11, camera-shop-0-000598#33, camera-shop-0-000843#15]
  - rule: IF customer want_to_buy_the_eos, topic sony THEN say ring_you_up_at_the_counter-at-sony
    support: 6
    probability: 0.2413
    alternatives: {excellent_choice_let_s_go-at-sony: 0.2368, sony_2-at-sony: 0.1854, not_really_no-at-sony: 0.1687, one_of_our_most_popular_models-at-sony: 0.1679}
    source: compiled
    evidence: [camera-shop-0-000085#3, camera-shop-0-000115#11, camera-shop-0-000269#7]
  - rule: IF customer one_dslr, topic sony THEN say not_really_no-at-sony
    support: 6
    probability: 0.1786
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.0985, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0709, no_it_is_not_great_at_high_iso-at-sony: 0.05, no_unfortunately_this_one_is_not_2-at-sony: 0.0493}
    source: compiled
    evidence: [camera-shop-0-000197#4, camera-shop-0-000221#20, camera-shop-0-000418#16]
  - rule: IF customer coolpix_a_dslr, topic sony THEN say not_really_no-at-sony
    support: 4
    probability: 0.3468
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.3234, no_unfortunately_this_one_is_not_2-at-sony: 0.1261, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.1062, no_unfortunately_this_one_is_not-at-sony: 0.0974}
    source: compiled
    evidence: [camera-shop-0-001586#21]
  - rule: IF customer one_that_is_more, topic sony THEN say sony_is_the_one-at-sony
    support: 4
    probability: 0.432
    alternatives: {dslr_one-at-canon: 0.216, sony_is_the_one-at-nikon: 0.216, sony_2-at-sony: 0.0715, one_of_our_most_popular_models-at-sony: 0.0644}
    source: compiled
    evidence: [camera-shop-0-000213#8]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want, topic sony THEN say canon_fully_manual_if_you_want-at-canon
    support: 16
    probability: 0.7315
    alternatives: {fully_manual_if_you_want-at-sony: 0.1175, nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.0598, want_the_canon_it_is_able-at-canon: 0.0568, available_black-at-sony: 0.0344}
    source: compiled
    evidence: [camera-shop-0-000238#20, camera-shop-0-000506#14, camera-shop-0-000728#13]
  - rule: IF customer able_to_do_long_exposures, topic sony THEN say able_to_do_long_exposures_one-at-sony
    support: 6
    probability: 0.4704
    alternatives: {want_the_canon_it_is_able-at-canon: 0.2455, not_really_no-at-sony: 0.1093, which_makes_it_good_or_art_school-at-sony: 0.1091, one_2-at-sony: 0.0657}
    source: compiled
    evidence: [camera-shop-0-000187#13, camera-shop-0-000311#7, camera-shop-0-000519#18]
  - rule: IF customer come_in_silver_camera, topic sony THEN say available_silver-at-sony
    support: 12
    probability: 0.5318
    alternatives: {not_really_no-at-sony: 0.1404, no_it_is_not_available_in_pink-at-sony: 0.1186, one_2-at-sony: 0.114, available_in_white-at-sony: 0.0938}
    source: compiled
    evidence: [camera-shop-0-001000#4, camera-shop-0-001120#13]
  - rule: IF customer art_filters_on_the_nikon, topic sony THEN say full_of_artistic_modes_which_makes_it_great-at-sony
    support: 9
    probability: 0.3499
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.1889, not_really_no-at-sony: 0.1684, full_of_preset_modes_which_makes-at-sony: 0.1431, fully_manual_if_you_want-at-sony: 0.0678}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer control_manually_coolpix, topic sony THEN say fully_manual_if_you_want-at-sony
    support: 11
    probability: 0.6248
    alternatives: {not_really_no-at-sony: 0.1719, no_not_a_full_frame_camera-at-sony: 0.0745, able_to_do_long_exposures_one-at-sony: 0.0699, no_it_is_not_great_at_high_iso-at-sony: 0.0589}
    source: compiled
    evidence: [camera-shop-0-000246#4, camera-shop-0-000464#3, camera-shop-0-000504#5]
  - rule: IF customer can_i_get_black, topic sony THEN say available-at-sony
    support: 11
    probability: 0.3073
    alternatives: {no_it_is_not_available-at-sony: 0.1444, available_fine-at-sony: 0.1415, not_really_no-at-sony: 0.1314, no_it_is_not_available_in_red-at-sony: 0.1305}
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer something_available_in_black_instead, topic sony THEN say sony_it_is_available_in_white-at-sony
    support: 10
    probability: 0.7906
    alternatives: {canon_fully_manual_if_you_want-at-canon: 0.066, available_black-at-sony: 0.0538, available_in_white-at-sony: 0.0463, not_really_no-at-sony: 0.0434}
    source: compiled
    evidence: [camera-shop-0-000025#4, camera-shop-0-001649#7]
  - rule: IF customer come_tell, topic sony THEN say available_silver-at-sony
    support: 3
    probability: 0.1415
    alternatives: {not_really_no-at-sony: 0.0935, sony_2-at-sony: 0.0752, one_of_our_most_popular_models-at-sony: 0.0686, nikon_2-at-sony: 0.066}
    source: compiled
    evidence: [camera-shop-0-000466#16, camera-shop-0-001261#9, camera-shop-0-001645#8]
  - rule: IF customer something_equipped_with_many_autofocus_points, topic sony THEN say equipped_with_many_autofocus_points_sony-at-sony
    support: 5
    probability: 0.4135
    alternatives: {want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon: 0.2481, equipped_with_many_autofocus_points_sony-at-nikon: 0.1654, equipped_with_many_autofocus_points-at-sony: 0.0912, nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.0818}
    source: compiled
    evidence: [camera-shop-0-000510#6, camera-shop-0-001999#12]
  - rule: IF customer something_fully_manual_if_you_want_instead, topic sony THEN say canon_fully_manual_if_you_want-at-canon
    support: 8
    probability: 0.6733
    alternatives: {fully_manual_if_you_want-at-sony: 0.1723, nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.058, want_the_canon_it_is_able-at-canon: 0.0552, not_really_no-at-sony: 0.0412}
    source: compiled
    evidence: [camera-shop-0-000240#8, camera-shop-0-000546#12, camera-shop-0-001350#15]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic sony THEN say mirrorless_camera-at-sony
    support: 7
    probability: 0.3474
    alternatives: {not_really_no-at-sony: 0.2251, quite_cheap-at-sony: 0.0914, light_2-at-sony: 0.0895, one_is_full_of_preset_modes-at-sony: 0.0887}
    source: compiled
    evidence: [camera-shop-0-000432#4]
  - rule: IF customer point_and_shoot_sony, topic sony THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 11
    probability: 0.3948
    alternatives: {not_really_no-at-sony: 0.3425, expensive_side-at-sony: 0.126, no_it_is_not_great_at_high_iso-at-sony: 0.0687, no_unfortunately_this_one_is_not-at-sony: 0.0681}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000605#10, camera-shop-0-000866#7]
  - rule: IF customer nikon_mirrorless, topic sony THEN say mirrorless_camera-at-sony
    support: 10
    probability: 0.3405
    alternatives: {not_really_no-at-sony: 0.199, light_2-at-sony: 0.0785, no_unfortunately_this_one_is_not-at-sony: 0.0751, quite_cheap-at-sony: 0.0738}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer one_that_is_more_equipped, topic sony THEN say no_not_equipped_with_glamour_retouch_effects-at-sony
    support: 2
    probability: 0.2666
    alternatives: {not_really_no-at-sony: 0.2047, nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.1912, want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon: 0.1173, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1165}
    source: compiled
    evidence: [camera-shop-0-000184#13, camera-shop-0-000213#7, camera-shop-0-000424#6]
  - rule: IF customer one_that_is_more_quite, topic sony THEN say want_quite_cheap-at-nikon
    support: 4
    probability: 0.3231
    alternatives: {want_the_nikon_it_is_available-at-canon: 0.2423, sony_is_the_one-at-sony: 0.1615, want_the_canon_available-at-canon: 0.1615, canon_fully_manual_if_you_want-at-canon: 0.1115}
    source: compiled
    evidence: [camera-shop-0-000094#8, camera-shop-0-000184#8, camera-shop-0-000213#13]
  - rule: IF customer something_full_of_preset_modes_instead, topic sony THEN say sony_full_modes-at-sony
    support: 4
    probability: 0.3273
    alternatives: {one_that_is_full_of_preset_modes-at-nikon: 0.2455, one_that_is_full_of_preset_modes-at-sony: 0.1637, one_is_full_of_preset_modes-at-sony: 0.1412, full_of_preset_modes_which_makes-at-sony: 0.1224}
    source: compiled
    evidence: [camera-shop-0-000229#15, camera-shop-0-000439#3, camera-shop-0-000775#4]
  - rule: IF customer something_great_at_high_iso_instead, topic sony THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 3
    probability: 0.365
    alternatives: {canon_is_the_one_that_is_great_at_high_iso-at-canon: 0.2691, not_really_no-at-sony: 0.2411, equipped_with_many_autofocus_points-at-sony: 0.0627, no_unfortunately_this_one_is_not_2-at-sony: 0.0621}
    source: compiled
    evidence: [camera-shop-0-000519#21, camera-shop-0-000961#9, camera-shop-0-001332#11]
  - rule: IF customer tell_he_about, topic sony THEN say sony_2-at-sony
    support: 10
    probability: 0.323
    alternatives: {one_of_our_most_popular_models-at-sony: 0.2843, nikon_2-at-sony: 0.2803, lot_really_no-at-sony: 0.0688, anything_else-at-sony: 0.0335}
    source: compiled
    evidence: [camera-shop-0-000569#3, camera-shop-0-000657#4, camera-shop-0-001023#7]
  - rule: IF customer one_expensive_side, topic sony THEN say no_unfortunately_this_one_is_not-at-sony
    support: 5
    probability: 0.2118
    alternatives: {no_it_is_not_on_the_expensive_side-at-sony: 0.192, not_really_no-at-sony: 0.1737, no_it_is_not-at-sony: 0.122, expensive_side-at-sony: 0.0867}
    source: compiled
    evidence: [camera-shop-0-000001#7]
  - rule: IF customer can_i_control_nothing_manually, topic sony THEN say fully_manual_if_you_want-at-sony
    support: 3
    probability: 0.6559
    alternatives: {not_really_no-at-sony: 0.1432, no_it_is_not_a_dslr-at-sony: 0.0954, no_not_a_full_frame_camera-at-sony: 0.0628, what-at-sony: 0.0427}
    source: compiled
    evidence: [camera-shop-0-000077#10, camera-shop-0-000221#11, camera-shop-0-001089#1]
  - rule: IF customer camera_heavy, topic sony THEN say not_really_no-at-sony
    support: 3
    probability: 0.1665
    alternatives: {light_2-at-sony: 0.1145, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.0957, no_it_is_not_quite_heavy-at-sony: 0.0934, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0824}
    source: compiled
    evidence: [camera-shop-0-000388#13, camera-shop-0-000868#12, camera-shop-0-000928#10]
  - rule: IF customer heavy, topic sony THEN say no_unfortunately_this_one_is_not_quite_heavy-at-sony
    support: 8
    probability: 0.2456
    alternatives: {not_really_no-at-sony: 0.2449, no_it_is_not_quite_heavy-at-sony: 0.1927, light_2-at-sony: 0.1761, not_suitable_in_white-at-sony: 0.0977}
    source: compiled
    evidence: [camera-shop-0-001819#8, camera-shop-0-001853#14]
  - rule: IF customer how_heavy_is_the_canon, topic sony THEN say light_2-at-sony
    support: 6
    probability: 0.2882
    alternatives: {not_really_no-at-sony: 0.1924, quite_cheap-at-sony: 0.114, no_it_is_not_quite_heavy-at-sony: 0.1095, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.0831}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer come_in_red, topic sony THEN say not_really_no-at-sony
    support: 3
    probability: 0.2011
    alternatives: {no_it_is_not_available_in_red-at-sony: 0.1483, no_it_is_not_available-at-sony: 0.1041, available-at-sony: 0.1009, no_not_available_in_lots_of_colors-at-sony: 0.0656}
    source: compiled
    evidence: [camera-shop-0-000182#16, camera-shop-0-000951#13, camera-shop-0-001245#7]
  - rule: IF customer later_exposure, topic sony THEN say how_can_i_help-at-middle
    support: 3
    probability: 0.8109
    alternatives: {not_really_no-at-sony: 0.0793, no_not_equipped_with_glamour_retouch_effects-at-sony: 0.0498, no_unfortunately_this_one_is_not-at-sony: 0.0326, no_it_is_not_on_the_expensive_side-at-sony: 0.0274}
    source: compiled
    evidence: [camera-shop-0-001754#7]
  - rule: IF customer purple_nikon, topic sony THEN say no_it_is_not_available-at-sony
    support: 8
    probability: 0.2436
    alternatives: {not_really_no-at-sony: 0.2065, available-at-sony: 0.1464, no_it_is_not_available_in_red-at-sony: 0.1378, available_fine-at-sony: 0.091}
    source: compiled
    evidence: [camera-shop-0-000007#41, camera-shop-0-000026#13, camera-shop-0-000112#3]
  - rule: IF customer canon_have_bulb, topic sony THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 9
    probability: 0.4505
    alternatives: {not_really_no-at-sony: 0.2028, able_to_do_long_exposures_one-at-sony: 0.1304, one_is_full_of_preset_modes-at-sony: 0.1201, full_of_preset_modes_which_makes-at-sony: 0.0963}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer thank_i_ll_buy, topic sony THEN say ring_you_up_at_the_counter-at-sony
    support: 4
    probability: 0.2366
    alternatives: {excellent_choice_let_s_go-at-sony: 0.2316, sony_2-at-sony: 0.1914, one_of_our_most_popular_models-at-sony: 0.1732, not_really_no-at-sony: 0.1673}
    source: compiled
    evidence: [camera-shop-0-000093#13, camera-shop-0-000107#12, camera-shop-0-000239#4]
  - rule: IF customer sony_come_in_white, topic sony THEN say available_in_white-at-sony
    support: 9
    probability: 0.446
    alternatives: {one_2-at-sony: 0.242, available_fine-at-sony: 0.0963, not_really_no-at-sony: 0.1268, available_silver-at-sony: 0.0889}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000088#8, camera-shop-0-000146#3]
  - rule: IF customer nikon_bulb, topic sony THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 7
    probability: 0.3463
    alternatives: {not_really_no-at-sony: 0.2579, one_is_full_of_preset_modes-at-sony: 0.1426, able_to_do_long_exposures_one-at-sony: 0.1393, full_of_preset_modes_which_makes-at-sony: 0.114}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer thank_which, topic sony THEN say thanks_2-at-canon
    support: 6
    probability: 0.4607
    alternatives: {thanks_2-at-sony: 0.3072, what-at-sony: 0.1325, dslr_one-at-sony: 0.0566, anything_else-at-sony: 0.0429}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer one_that_is_more_full_modes, topic sony THEN say sony_full_modes-at-sony
    support: 6
    probability: 0.76
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.0727, full_of_preset_modes_which_makes-at-sony: 0.0611, canon_fully_manual_if_you_want-at-canon: 0.0547, full_of_artistic_modes_which_makes_it_great-at-sony: 0.0515}
    source: compiled
    evidence: [camera-shop-0-000194#12, camera-shop-0-000448#10, camera-shop-0-000581#18]
  - rule: IF customer one_come_in_black, topic sony THEN say available-at-sony
    support: 8
    probability: 0.3171
    alternatives: {available_fine-at-sony: 0.1431, no_it_is_not_available-at-sony: 0.1384, not_really_no-at-sony: 0.1306, no_it_is_not_available_in_red-at-sony: 0.1229}
    source: compiled
    evidence: [camera-shop-0-000296#7, camera-shop-0-000581#10, camera-shop-0-000625#10]
  - rule: IF customer sony_have_a_full_frame_sensor, topic sony THEN say no_not_a_full_frame_camera-at-sony
    support: 7
    probability: 0.3939
    alternatives: {not_really_no-at-sony: 0.3177, lot_really_no-at-sony: 0.1078, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0973, no_it_is_not_great_at_high_iso-at-sony: 0.0822}
    source: compiled
    evidence: [camera-shop-0-000428#5, camera-shop-0-000546#3, camera-shop-0-000712#11]
  - rule: IF customer points, topic sony THEN say how_can_i_help-at-middle
    support: 3
    probability: 0.783
    alternatives: {equipped_with_many_autofocus_points-at-sony: 0.0716, not_really_no-at-sony: 0.0663, available_in_white-at-sony: 0.046, one_2-at-sony: 0.033}
    source: compiled
    evidence: [camera-shop-0-000940#10]
  - rule: IF customer white_version_of_the_nikon, topic sony THEN say available_in_white-at-sony
    support: 6
    probability: 0.3635
    alternatives: {not_really_no-at-sony: 0.2358, one_2-at-sony: 0.2192, available_fine-at-sony: 0.0919, no_it_is_not_available-at-sony: 0.0853}
    source: compiled
    evidence: [camera-shop-0-001901#9]
  - rule: IF customer can_it_do_bulb_exposures, topic sony THEN say not_really_no-at-sony
    support: 3
    probability: 0.3297
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.2277, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.1019, no_not_equipped_with_glamour_retouch_effects-at-sony: 0.0981, no_it_is_not_great_at_high_iso-at-sony: 0.0951}
    source: compiled
    evidence: [camera-shop-0-000016#24, camera-shop-0-000359#7, camera-shop-0-000698#4]
  - rule: IF customer coolpix_come, topic sony THEN say no_it_is_not_available_in_pink-at-sony
    support: 8
    probability: 0.4503
    alternatives: {not_really_no-at-sony: 0.2194, available_silver-at-sony: 0.1339, no_it_is_not_available-at-sony: 0.1045, available_in_white-at-sony: 0.0919}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer can_i_get_black_2, topic sony THEN say available-at-sony
    support: 5
    probability: 0.313
    alternatives: {no_it_is_not_available-at-sony: 0.1458, available_fine-at-sony: 0.1417, not_really_no-at-sony: 0.1305, no_it_is_not_available_in_red-at-sony: 0.1221}
    source: compiled
    evidence: [camera-shop-0-000251#2, camera-shop-0-001209#22, camera-shop-0-001348#25]
  - rule: IF customer sony_black, topic sony THEN say available-at-sony
    support: 7
    probability: 0.278
    alternatives: {no_it_is_not_available-at-sony: 0.1441, not_really_no-at-sony: 0.128, available_fine-at-sony: 0.1275, no_it_is_not_available_in_red-at-sony: 0.1154}
    source: compiled
    evidence: [camera-shop-0-000086#19, camera-shop-0-000134#2, camera-shop-0-000194#21]
  - rule: IF customer if, topic sony THEN say how_can_i_help-at-middle
    support: 3
    probability: 0.6517
    alternatives: {able_to_do_long_exposures_one-at-sony: 0.2265, which_makes_it_good_or_art_school-at-sony: 0.055, want_the_canon_it_is_able-at-canon: 0.0405, not_really_no-at-sony: 0.0263}
    source: compiled
    evidence: [camera-shop-0-000357#1, camera-shop-0-000462#5, camera-shop-0-000466#3]
  - rule: IF customer you, topic sony THEN say anything_else-at-nikon
    support: 2
    probability: 0.3741
    alternatives: {thanks_2-at-nikon: 0.3741, what_kind_of_photos_do_you_like_to_take-at-sony: 0.1415, what-at-sony: 0.0944, now-at-sony: 0.0159}
    source: compiled
    evidence: [camera-shop-0-000508#1, camera-shop-0-001118#8, camera-shop-0-001132#8]
  - rule: IF customer something_quite_cheap_instead, topic sony THEN say want_quite_cheap-at-nikon
    support: 3
    probability: 0.4684
    alternatives: {want_quite_cheap-at-sony: 0.3123, quite_cheap-at-sony: 0.1266, canon_fully_manual_if_you_want-at-canon: 0.0495, not_really_no-at-sony: 0.0433}
    source: compiled
    evidence: [camera-shop-0-000238#35, camera-shop-0-000445#17, camera-shop-0-000675#15]
  - rule: IF customer and, topic sony THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 2
    probability: 0.2993
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-sony: 0.2331, not_really_no-at-sony: 0.233, what-at-sony: 0.1428, light_2-at-sony: 0.0919}
    source: compiled
    evidence: [camera-shop-0-000388#16, camera-shop-0-001329#5]
  - rule: IF customer canon_weigh_a_lot, topic sony THEN say no_unfortunately_this_one_is_not_quite_heavy-at-sony
    support: 6
    probability: 0.2606
    alternatives: {no_it_is_not_quite_heavy-at-sony: 0.2105, not_really_no-at-sony: 0.2032, light_2-at-sony: 0.1887, not_suitable_in_white-at-sony: 0.0967}
    source: compiled
    evidence: [camera-shop-0-000789#6, camera-shop-0-000831#5, camera-shop-0-000920#9]
  - rule: IF customer say_, topic sony THEN say anything_else-at-sony
    support: 3
    probability: 0.2737
    alternatives: {sony_2-at-sony: 0.186, one_of_our_most_popular_models-at-sony: 0.1638, nikon_2-at-sony: 0.1617, what_kind_of_photos_do_you_like_to_take-at-sony: 0.0959}
    source: compiled
    evidence: [camera-shop-0-000221#14]
  - rule: IF customer many_outdoors_points, topic sony THEN say equipped_with_many_autofocus_points-at-sony
    support: 4
    probability: 0.5366
    alternatives: {not_really_no-at-sony: 0.1554, no_it_is_not_great_at_high_iso-at-sony: 0.1319, available-at-sony: 0.0869, expensive_side-at-sony: 0.0813}
    source: compiled
    evidence: [camera-shop-0-000505#11, camera-shop-0-000907#17, camera-shop-0-001960#3]
  - rule: IF customer night_iso, topic sony THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 3
    probability: 0.3056
    alternatives: {not_really_no-at-sony: 0.2384, anything_else-at-sony: 0.2263, no_it_is_not_available_in_red-at-sony: 0.1025, what_kind_of_photos_do_you_like_to_take-at-sony: 0.0905}
    source: compiled
    evidence: [camera-shop-0-000757#10]
  - rule: IF customer camera_come_in_red, topic sony THEN say no_it_is_not_available_in_red-at-sony
    support: 3
    probability: 0.3345
    alternatives: {no_it_is_not_available-at-sony: 0.2108, available-at-sony: 0.1962, available_fine-at-sony: 0.1299, no_not_available_in_lots_of_colors-at-sony: 0.1286}
    source: compiled
    evidence: [camera-shop-0-000674#8, camera-shop-0-000995#12, camera-shop-0-001252#16]
  - rule: IF customer sony_retouch, topic sony THEN say not_really_no-at-sony
    support: 2
    probability: 0.2624
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-sony: 0.2286, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0797, no_it_is_not_available-at-sony: 0.0681, no_it_is_not_great_at_high_iso-at-sony: 0.0663}
    source: compiled
    evidence: [camera-shop-0-000742#19, camera-shop-0-001195#4, camera-shop-0-001238#4]
  - rule: IF customer thanks, topic sony THEN say thanks_2-at-sony
    support: 3
    probability: 0.2034
    alternatives: {what-at-sony: 0.1255, sony_2-at-sony: 0.1129, one_of_our_most_popular_models-at-sony: 0.099, nikon_2-at-sony: 0.0983}
    source: compiled
    evidence: [camera-shop-0-000522#4, camera-shop-0-000580#15, camera-shop-0-000829#9]
  - rule: IF customer i, topic sony THEN say anything_else-at-sony
    support: 4
    probability: 0.6213
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-sony: 0.2129, what-at-sony: 0.1321, now-at-sony: 0.0233, ring_you_up_at_the_counter-at-sony: 0.0104}
    source: compiled
    evidence: [camera-shop-0-000618#16, camera-shop-0-001294#17, camera-shop-0-001900#11]
  - rule: IF customer i_2, topic sony THEN say anything_else-at-sony
    support: 3
    probability: 0.5226
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-sony: 0.1836, able_to_do_long_exposures_one-at-sony: 0.1413, what-at-sony: 0.1174, which_makes_it_good_or_art_school-at-sony: 0.0352}
    source: compiled
    evidence: [camera-shop-0-000232#4, camera-shop-0-000526#13, camera-shop-0-001324#21]
  - rule: IF customer one_come_in_fine, topic sony THEN say no_it_is_not_available_in_pink-at-sony
    support: 2
    probability: 0.1524
    alternatives: {not_really_no-at-sony: 0.1393, available-at-sony: 0.1289, no_it_is_not_available-at-sony: 0.123, no_it_is_not_available_in_red-at-sony: 0.0828}
    source: compiled
    evidence: [camera-shop-0-000226#4]
  - rule: IF customer one_come_in_purple, topic sony THEN say not_really_no-at-sony
    support: 3
    probability: 0.2087
    alternatives: {no_it_is_not_available-at-sony: 0.1438, available-at-sony: 0.0846, no_it_is_not_available_in_red-at-sony: 0.0833, no_not_available_in_lots_of_colors-at-sony: 0.0648}
    source: compiled
    evidence: [camera-shop-0-000394#11, camera-shop-0-000754#12, camera-shop-0-001102#14]
  - rule: IF customer can_this_do_dog_exposure, topic sony THEN say able_to_do_long_exposures_one-at-sony
    support: 4
    probability: 0.4067
    alternatives: {not_really_no-at-sony: 0.1945, which_makes_it_good_or_art_school-at-sony: 0.1026, want_the_canon_it_is_able-at-canon: 0.0749, one_2-at-sony: 0.0738}
    source: compiled
    evidence: [camera-shop-0-000066#8, camera-shop-0-001552#6, camera-shop-0-001616#12]
  - rule: IF customer bulb_mode_2, topic sony THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 4
    probability: 0.4457
    alternatives: {not_really_no-at-sony: 0.2092, one_is_full_of_preset_modes-at-sony: 0.1254, able_to_do_long_exposures_one-at-sony: 0.119, full_of_preset_modes_which_makes-at-sony: 0.1007}
    source: compiled
    evidence: [camera-shop-0-001529#10]
  - rule: IF customer one_have_full_manual, topic sony THEN say fully_manual_if_you_want-at-sony
    support: 4
    probability: 0.6227
    alternatives: {not_really_no-at-sony: 0.1776, no_not_a_full_frame_camera-at-sony: 0.0808, no_it_is_not_great_at_high_iso-at-sony: 0.0626, one_is_full_of_preset_modes-at-sony: 0.0563}
    source: compiled
    evidence: [camera-shop-0-000408#20, camera-shop-0-000511#40]
  - rule: IF customer uh, topic sony THEN say anything_else-at-sony
    support: 3
    probability: 0.6212
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-sony: 0.2116, what-at-sony: 0.1342, now-at-sony: 0.0227, ring_you_up_at_the_counter-at-sony: 0.0103}
    source: compiled
    evidence: [camera-shop-0-000015#7, camera-shop-0-000016#12, camera-shop-0-001701#21]
  - rule: IF customer this, topic sony THEN say quite_heavy-at-canon
    support: 2
    probability: 0.7856
    alternatives: {full_of_artistic_modes_which_makes_it_great-at-sony: 0.0646, not_really_no-at-sony: 0.0549, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.0519, no_it_is_not_quite_heavy-at-sony: 0.043}
    source: compiled
    evidence: [camera-shop-0-000081#13]
  - rule: IF customer proper_mostly_camera, topic sony THEN say no_it_is_not_a_dslr-at-sony
    support: 3
    probability: 0.2857
    alternatives: {not_really_no-at-sony: 0.2456, no_not_a_full_frame_camera-at-sony: 0.182, no_unfortunately_this_one_is_not_2-at-sony: 0.1063, now-at-sony: 0.0876}
    source: compiled
    evidence: [camera-shop-0-000021#7, camera-shop-0-000836#6, camera-shop-0-000897#13]
  - rule: IF customer ll_think_over, topic sony THEN say time-at-canon
    support: 4
    probability: 0.6944
    alternatives: {what-at-sony: 0.0981, sony_2-at-sony: 0.0755, one_of_our_most_popular_models-at-sony: 0.0663, nikon_2-at-sony: 0.0657}
    source: compiled
    evidence: [camera-shop-0-000028#17, camera-shop-0-000414#14, camera-shop-0-000588#13]
  - rule: IF customer alpha_heavy, topic sony THEN say no_it_is_not_quite_heavy-at-sony
    support: 3
    probability: 0.2753
    alternatives: {no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.2342, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.1681, not_suitable_in_white-at-sony: 0.163, no_unfortunately_this_one_is_not-at-sony: 0.1595}
    source: compiled
    evidence: [camera-shop-0-000119#8, camera-shop-0-000491#6, camera-shop-0-000672#4]
  - rule: IF silence, topic sony THEN say wait-at-counter
    support: 4387
    probability: 0.2664
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.2124, not_really_no-at-sony: 0.1865, full_of_preset_modes_which_makes-at-sony: 0.1782, camera_is_very_light-at-sony: 0.1565}
    source: compiled
    evidence: [camera-shop-0-000005#4, camera-shop-0-000005#5, camera-shop-0-000005#7]
  - rule: IF unknown, topic sony THEN say not_really_no-at-sony
    support: 184
    probability: 0.077
    alternatives: {sony_2-at-sony: 0.0503, one_of_our_most_popular_models-at-sony: 0.047, nikon_2-at-sony: 0.044, one_is_full_of_preset_modes-at-sony: 0.0379}
    source: compiled
    evidence: [camera-shop-0-000007#5, camera-shop-0-000007#10, camera-shop-0-000011#7]
  # topic closing_3
  - rule: IF customer family_pictures, topic closing_3 THEN say let-at-middle
    support: 685
    probability: 0.366
    alternatives: {let-at-counter: 0.101, counter-at-canon: 0.1879, thanks_2-at-canon: 0.1855, coming-at-canon: 0.1596}
    source: compiled
    evidence: [camera-shop-0-000014#9, camera-shop-0-000111#5, camera-shop-0-000117#21]
  - rule: IF customer thank, topic closing_3 THEN say thanks_2-at-canon
    support: 1125
    probability: 0.5361
    alternatives: {coming-at-canon: 0.4555, counter-at-canon: 0.0023, time-at-canon: 0.0019}
    source: compiled
    evidence: [camera-shop-0-000001#10, camera-shop-0-000008#10, camera-shop-0-000009#13]
  - rule: IF customer think_about, topic closing_3 THEN say time-at-canon
    support: 719
    probability: 0.9012
    alternatives: {counter-at-canon: 0.0672, coming-at-canon: 0.0218, thanks_2-at-canon: 0.0099}
    source: compiled
    evidence: [camera-shop-0-000022#31, camera-shop-0-000025#12, camera-shop-0-000037#12]
  - rule: IF customer huh_or_see, topic closing_3 THEN say anything_else-at-canon
    support: 200
    probability: 0.2335
    alternatives: {anything_else-at-sony: 0.2136, anything_else-at-nikon: 0.209, counter-at-canon: 0.19, thanks_2-at-canon: 0.154}
    source: compiled
    evidence: [camera-shop-0-000228#7, camera-shop-0-000395#5, camera-shop-0-000962#9]
  - rule: IF customer camera, topic closing_3 THEN say nikon_the_sony_and_the_canon-at-middle
    support: 376
    probability: 0.3949
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.1198, time-at-canon: 0.2655, thanks_2-at-canon: 0.1167, coming-at-canon: 0.1031}
    source: compiled
    evidence: [camera-shop-0-001812#7]
  - rule: IF customer good_afternoon, topic closing_3 THEN say how_can_i_help-at-middle
    support: 407
    probability: 0.4822
    alternatives: {counter-at-canon: 0.1499, time-at-canon: 0.1413, thanks_2-at-canon: 0.1211, coming-at-canon: 0.1055}
    source: compiled
    evidence: [camera-shop-0-000293#8, camera-shop-0-000623#17]
  - rule: IF customer hi, topic closing_3 THEN say how_can_i_help-at-middle
    support: 407
    probability: 0.5089
    alternatives: {thanks_2-at-canon: 0.2137, coming-at-canon: 0.1826, time-at-canon: 0.0574, counter-at-canon: 0.0374}
    source: compiled
    evidence: [camera-shop-0-001689#5]
  - rule: IF customer thank_much_or_excuse_or_help, topic closing_3 THEN say thanks_2-at-canon
    support: 41
    probability: 0.3491
    alternatives: {coming-at-canon: 0.3004, time-at-canon: 0.2342, counter-at-canon: 0.1108}
    source: compiled
    evidence: [camera-shop-0-000129#7, camera-shop-0-000227#5, camera-shop-0-000299#10]
  - rule: IF customer about, topic closing_3 THEN say canon_2-at-canon
    support: 287
    probability: 0.4689
    alternatives: {counter-at-canon: 0.2195, time-at-canon: 0.179, thanks_2-at-canon: 0.0689, coming-at-canon: 0.0636}
    source: compiled
    evidence: [camera-shop-0-000483#15, camera-shop-0-000496#15, camera-shop-0-001260#26]
  - rule: IF customer about_the_nikon, topic closing_3 THEN say nikon_2-at-nikon
    support: 280
    probability: 0.4634
    alternatives: {time-at-canon: 0.2549, counter-at-canon: 0.189, thanks_2-at-canon: 0.0467, coming-at-canon: 0.046}
    source: compiled
    evidence: [camera-shop-0-000792#9]
  - rule: IF customer point_and_shoot, topic closing_3 THEN say point_and_shoot_camera-at-nikon
    support: 73
    probability: 0.2486
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-sony: 0.2385, no_it_is_not_a_point_and_shoot_camera-at-canon: 0.1669, not_really_no-at-sony: 0.1431, time-at-canon: 0.2029}
    source: compiled
    evidence: [camera-shop-0-000002#8, camera-shop-0-000007#9, camera-shop-0-000007#14]
  - rule: IF customer about_the_sony, topic closing_3 THEN say sony_2-at-sony
    support: 249
    probability: 0.4687
    alternatives: {counter-at-canon: 0.2361, time-at-canon: 0.1953, thanks_2-at-canon: 0.0511, coming-at-canon: 0.0489}
    source: compiled
    evidence: [camera-shop-0-000001#6, camera-shop-0-000004#8, camera-shop-0-000008#4]
  - rule: IF customer how_autofocus, topic closing_3 THEN say equipped_with_many_autofocus_points-at-nikon
    support: 70
    probability: 0.2238
    alternatives: {equipped_with_many_autofocus_points-at-sony: 0.2174, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.1983, not_really_no-at-canon: 0.1439, thanks_2-at-canon: 0.2166}
    source: compiled
    evidence: [camera-shop-0-000468#19, camera-shop-0-000662#25]
  - rule: IF customer hi_2, topic closing_3 THEN say how_can_i_help-at-middle
    support: 218
    probability: 0.4701
    alternatives: {time-at-canon: 0.442, counter-at-canon: 0.0655, coming-at-canon: 0.014, thanks_2-at-canon: 0.0084}
    source: compiled
    evidence: [camera-shop-0-000010#1, camera-shop-0-000013#1, camera-shop-0-000014#1]
  - rule: IF customer control_manually, topic closing_3 THEN say fully_manual_if_you_want-at-sony
    support: 73
    probability: 0.3009
    alternatives: {fully_manual_if_you_want-at-canon: 0.2844, no_not_fully_manual_if_you_want-at-nikon: 0.2267, not_really_no-at-nikon: 0.1443, coming-at-canon: 0.0437}
    source: compiled
    evidence: [camera-shop-0-000423#5]
  - rule: IF customer iso, topic closing_3 THEN say great_at_high_iso_which_makes_it_suitable-at-canon
    support: 63
    probability: 0.3211
    alternatives: {no_it_is_not_great_at_high_iso-at-sony: 0.1988, no_it_is_not_great_at_high_iso-at-nikon: 0.1529, not_really_no-at-sony: 0.1326, counter-at-canon: 0.1946}
    source: compiled
    evidence: [camera-shop-0-001088#8]
  - rule: IF customer artistic_modes, topic closing_3 THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 57
    probability: 0.3257
    alternatives: {no_it_is_not_full_of_artistic_modes-at-canon: 0.1771, full_of_artistic_modes_which_makes_it_great-at-sony: 0.1714, not_really_no-at-canon: 0.1486, time-at-canon: 0.123}
    source: compiled
    evidence: [camera-shop-0-000001#8, camera-shop-0-000007#34, camera-shop-0-000014#4]
  - rule: IF customer ll, topic closing_3 THEN say counter-at-canon
    support: 170
    probability: 0.8979
    alternatives: {time-at-canon: 0.0806, coming-at-canon: 0.0118, thanks_2-at-canon: 0.0097}
    source: compiled
    evidence: [camera-shop-0-000640#9, camera-shop-0-001315#12, camera-shop-0-001496#5]
  - rule: IF customer cheap, topic closing_3 THEN say quite_cheap-at-sony
    support: 43
    probability: 0.2355
    alternatives: {no_it_is_not_quite_cheap-at-canon: 0.2135, quite_cheap-at-nikon: 0.1972, not_really_no-at-canon: 0.1533, thanks_2-at-canon: 0.2005}
    source: compiled
    evidence: [camera-shop-0-000021#11, camera-shop-0-000022#25, camera-shop-0-000025#11]
  - rule: IF customer purple, topic closing_3 THEN say available_in_purple-at-nikon
    support: 38
    probability: 0.2317
    alternatives: {no_it_is_not_available-at-canon: 0.2317, no_it_is_not_available-at-sony: 0.2012, not_really_no-at-sony: 0.1159, counter-at-canon: 0.1002}
    source: compiled
    evidence: [camera-shop-0-000038#11]
  - rule: IF customer ll_canon, topic closing_3 THEN say counter-at-canon
    support: 154
    probability: 0.8934
    alternatives: {time-at-canon: 0.0769, coming-at-canon: 0.0156, thanks_2-at-canon: 0.0142}
    source: compiled
    evidence: [camera-shop-0-000008#9, camera-shop-0-000009#12, camera-shop-0-000034#4]
  - rule: IF customer weigh_a_lot_or_expensive, topic closing_3 THEN say counter-at-canon
    support: 7
    probability: 0.3214
    alternatives: {time-at-canon: 0.2584, thanks_2-at-canon: 0.2246, coming-at-canon: 0.1956}
    source: compiled
    evidence: [camera-shop-0-000149#7, camera-shop-0-000653#12, camera-shop-0-001496#6]
  - rule: IF customer preset_modes, topic closing_3 THEN say no_not_full_of_preset_modes-at-canon
    support: 42
    probability: 0.2528
    alternatives: {one_is_full_of_preset_modes-at-nikon: 0.1986, one_is_full_of_preset_modes-at-sony: 0.1986, not_really_no-at-canon: 0.1806, counter-at-canon: 0.1694}
    source: compiled
    evidence: [camera-shop-0-001290#10, camera-shop-0-001856#15]
  - rule: IF customer look, topic closing_3 THEN say let_me_know-at-middle
    support: 105
    probability: 0.384
    alternatives: {let_me_know-at-counter: 0.0841, thanks_2-at-canon: 0.2832, coming-at-canon: 0.2408, counter-at-canon: 0.008}
    source: compiled
    evidence: [camera-shop-0-000147#17, camera-shop-0-000609#15, camera-shop-0-001178#17]
  - rule: IF customer modes, topic closing_3 THEN say one_is_full_of_preset_modes-at-nikon
    support: 51
    probability: 0.2834
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.2556, no_not_full_of_preset_modes-at-canon: 0.139, not_really_no-at-canon: 0.0833, thanks_2-at-canon: 0.2387}
    source: compiled
    evidence: [camera-shop-0-000022#23, camera-shop-0-000026#5, camera-shop-0-000049#6]
  - rule: IF customer buy, topic closing_3 THEN say counter-at-canon
    support: 128
    probability: 0.9065
    alternatives: {time-at-canon: 0.0774, coming-at-canon: 0.0093, thanks_2-at-canon: 0.0068}
    source: compiled
    evidence: [camera-shop-0-000943#5, camera-shop-0-001388#16]
  - rule: IF customer no_idea_yet_or_not_sure, topic closing_3 THEN say thanks_2-at-canon
    support: 7
    probability: 0.3155
    alternatives: {coming-at-canon: 0.2715, counter-at-canon: 0.2349, time-at-canon: 0.1781}
    source: compiled
    evidence: [camera-shop-0-000674#25, camera-shop-0-000735#12, camera-shop-0-000742#39]
  - rule: IF customer come_in_silver, topic closing_3 THEN say available_silver-at-nikon
    support: 45
    probability: 0.2426
    alternatives: {available_silver-at-sony: 0.2157, no_not_available_in_silver-at-canon: 0.1563, counter-at-canon: 0.221, thanks_2-at-canon: 0.1643}
    source: compiled
    evidence: [camera-shop-0-000005#13, camera-shop-0-000007#8, camera-shop-0-000007#26]
  - rule: IF customer can_this_do_beauty_retouching, topic closing_3 THEN say no_not_equipped_with_glamour_retouch_effects-at-sony
    support: 28
    probability: 0.2393
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-canon: 0.2308, not_really_no-at-sony: 0.1709, equipped_with_glamour_retouch_effects-at-nikon: 0.1538, counter-at-canon: 0.1909}
    source: compiled
    evidence: [camera-shop-0-000480#6, camera-shop-0-001392#5]
  - rule: IF customer retouch_effects, topic closing_3 THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 46
    probability: 0.2988
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-sony: 0.1819, no_not_equipped_with_glamour_retouch_effects-at-canon: 0.1559, not_really_no-at-canon: 0.0845, thanks_2-at-canon: 0.2789}
    source: compiled
    evidence: [camera-shop-0-000007#22, camera-shop-0-000007#29, camera-shop-0-000010#6]
  - rule: IF customer red, topic closing_3 THEN say available_in_red-at-nikon
    support: 28
    probability: 0.233
    alternatives: {no_it_is_not_available_in_red-at-canon: 0.2246, no_it_is_not_available_in_red-at-sony: 0.1997, not_really_no-at-canon: 0.1248, time-at-canon: 0.2179}
    source: compiled
    evidence: [camera-shop-0-000007#32, camera-shop-0-000042#17, camera-shop-0-000049#17]
  - rule: IF customer camera_or_one, topic closing_3 THEN say not_really_no-at-nikon
    support: 44
    probability: 0.4272
    alternatives: {time-at-canon: 0.1124, thanks_2-at-canon: 0.047, coming-at-canon: 0.0437}
    source: compiled
    evidence: [camera-shop-0-000028#16, camera-shop-0-000048#5, camera-shop-0-000076#7]
  - rule: IF customer come_in_white, topic closing_3 THEN say no_not_available_in_white-at-nikon
    support: 33
    probability: 0.2815
    alternatives: {no_not_available_in_white-at-canon: 0.1706, available_in_white-at-sony: 0.145, not_really_no-at-canon: 0.145, time-at-canon: 0.2579}
    source: compiled
    evidence: [camera-shop-0-000029#11, camera-shop-0-000045#14, camera-shop-0-000108#3]
  - rule: IF customer camera_in_black, topic closing_3 THEN say available-at-canon
    support: 34
    probability: 0.344
    alternatives: {available-at-nikon: 0.3035, available-at-sony: 0.1922, counter-at-canon: 0.1013, time-at-canon: 0.059}
    source: compiled
    evidence: [camera-shop-0-000007#12, camera-shop-0-000022#11, camera-shop-0-000022#16]
  - rule: IF customer full_frame, topic closing_3 THEN say full_frame_camera-at-canon
    support: 39
    probability: 0.3226
    alternatives: {no_not_a_full_frame_camera-at-nikon: 0.1489, no_not_a_full_frame_camera-at-sony: 0.1406, not_really_no-at-nikon: 0.1075, thanks_2-at-canon: 0.2804}
    source: compiled
    evidence: [camera-shop-0-000007#38, camera-shop-0-000039#6, camera-shop-0-000086#4]
  - rule: IF customer can_long_exposure, topic closing_3 THEN say able_to_do_long_exposures_one-at-canon
    support: 34
    probability: 0.3434
    alternatives: {able_to_do_long_exposures_one-at-sony: 0.2727, no_it_is_not_able_to_do_long_exposures-at-nikon: 0.2727, time-at-canon: 0.0634, thanks_2-at-canon: 0.0326}
    source: compiled
    evidence: [camera-shop-0-000091#4, camera-shop-0-000094#7, camera-shop-0-000105#41]
  - rule: IF customer full_frame_sensor, topic closing_3 THEN say no_not_a_full_frame_camera-at-sony
    support: 29
    probability: 0.2916
    alternatives: {no_not_a_full_frame_camera-at-nikon: 0.181, full_frame_camera-at-canon: 0.1408, not_really_no-at-sony: 0.1006, coming-at-canon: 0.286}
    source: compiled
    evidence: [camera-shop-0-000029#4, camera-shop-0-000049#16, camera-shop-0-000114#7]
  - rule: IF customer come_in_pink, topic closing_3 THEN say available_in_pink-at-nikon
    support: 29
    probability: 0.3126
    alternatives: {no_it_is_not_available_in_pink-at-sony: 0.248, no_it_is_not_available_in_pink-at-canon: 0.2372, counter-at-canon: 0.1311, time-at-canon: 0.0711}
    source: compiled
    evidence: [camera-shop-0-000007#21, camera-shop-0-000029#9, camera-shop-0-000088#4]
  - rule: IF customer how_heavy, topic closing_3 THEN say light_2-at-sony
    support: 34
    probability: 0.3506
    alternatives: {light_2-at-nikon: 0.2783, not_really_no-at-canon: 0.1443, no_not_very_light-at-canon: 0.1134, time-at-canon: 0.1134}
    source: compiled
    evidence: [camera-shop-0-000022#28, camera-shop-0-000052#15, camera-shop-0-000062#11]
  - rule: IF customer one_that_is_more_available, topic closing_3 THEN say want_the_nikon_it_is_available-at-nikon
    support: 48
    probability: 0.3572
    alternatives: {sony_it_is_available_in_white-at-sony: 0.0893, thanks_2-at-canon: 0.2867, coming-at-canon: 0.2439, counter-at-canon: 0.0229}
    source: compiled
    evidence: [camera-shop-0-000311#9]
  - rule: IF customer can_this_do_long_exposure, topic closing_3 THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 38
    probability: 0.3477
    alternatives: {able_to_do_long_exposures_one-at-sony: 0.1555, not_really_no-at-nikon: 0.1281, able_to_do_long_exposures_one-at-canon: 0.0915, thanks_2-at-canon: 0.2771}
    source: compiled
    evidence: [camera-shop-0-000028#9, camera-shop-0-000044#4, camera-shop-0-000058#9]
  - rule: IF customer mirrorless_cameras, topic closing_3 THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.238
    alternatives: {no_it_is_not_a_mirrorless_camera-at-nikon: 0.2255, no_it_is_not_a_mirrorless_camera-at-canon: 0.1879, not_really_no-at-canon: 0.1504, thanks_2-at-canon: 0.1982}
    source: compiled
    evidence: [camera-shop-0-001669#5]
  - rule: IF customer high_iso, topic closing_3 THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 28
    probability: 0.3911
    alternatives: {not_really_no-at-sony: 0.1536, great_at_high_iso_which_makes_it_suitable-at-canon: 0.1257, no_it_is_not_great_at_high_iso-at-nikon: 0.1257, time-at-canon: 0.2038}
    source: compiled
    evidence: [camera-shop-0-000005#8, camera-shop-0-000007#7, camera-shop-0-000053#9]
  - rule: IF customer control_manually_on_the_canon, topic closing_3 THEN say fully_manual_if_you_want-at-canon
    support: 40
    probability: 0.3816
    alternatives: {fully_manual_if_you_want-at-sony: 0.1145, thanks_2-at-canon: 0.2442, coming-at-canon: 0.2077, counter-at-canon: 0.0519}
    source: compiled
    evidence: [camera-shop-0-001953#15]
  - rule: IF customer dslr_camera, topic closing_3 THEN say no_it_is_not_a_dslr-at-sony
    support: 17
    probability: 0.2501
    alternatives: {not_really_no-at-sony: 0.2355, dslr_one-at-canon: 0.1618, no_it_is_not_a_dslr-at-nikon: 0.1472, counter-at-canon: 0.2054}
    source: compiled
    evidence: [camera-shop-0-000007#31, camera-shop-0-000010#9, camera-shop-0-000052#13]
  - rule: IF customer art_filters, topic closing_3 THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 19
    probability: 0.2908
    alternatives: {full_of_artistic_modes_which_makes_it_great-at-sony: 0.2755, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1378, not_really_no-at-canon: 0.1225, counter-at-canon: 0.1734}
    source: compiled
    evidence: [camera-shop-0-000079#4, camera-shop-0-000130#5, camera-shop-0-000144#23]
  - rule: IF customer one, topic closing_3 THEN say expensive_side-at-canon
    support: 27
    probability: 0.3979
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.1326, no_unfortunately_this_one_is_not-at-sony: 0.1179, counter-at-canon: 0.3282, coming-at-canon: 0.0235}
    source: compiled
    evidence: [camera-shop-0-000007#30, camera-shop-0-000012#6, camera-shop-0-000022#17]
  - rule: IF customer modes_on_the_nikon, topic closing_3 THEN say one_is_full_of_preset_modes-at-nikon
    support: 57
    probability: 0.5028
    alternatives: {counter-at-canon: 0.4114, time-at-canon: 0.0428, thanks_2-at-canon: 0.0223, coming-at-canon: 0.0207}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer come_in_different_colors, topic closing_3 THEN say available_in_lots_of_colors-at-nikon
    support: 22
    probability: 0.3254
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.1627, no_not_available_in_lots_of_colors-at-sony: 0.1183, not_really_no-at-canon: 0.0887, counter-at-canon: 0.3049}
    source: compiled
    evidence: [camera-shop-0-000025#3, camera-shop-0-000042#7, camera-shop-0-000067#4]
  - rule: IF customer nikon_a_point_and_shoot, topic closing_3 THEN say point_and_shoot_camera-at-nikon
    support: 53
    probability: 0.5002
    alternatives: {counter-at-canon: 0.3765, time-at-canon: 0.0796, thanks_2-at-canon: 0.0225, coming-at-canon: 0.0213}
    source: compiled
    evidence: [camera-shop-0-000007#24, camera-shop-0-000025#8, camera-shop-0-000054#5]
  - rule: IF customer modes_on_the_sony, topic closing_3 THEN say one_is_full_of_preset_modes-at-sony
    support: 47
    probability: 0.4653
    alternatives: {counter-at-canon: 0.3976, time-at-canon: 0.057, thanks_2-at-canon: 0.0423, coming-at-canon: 0.0379}
    source: compiled
    evidence: [camera-shop-0-000069#4, camera-shop-0-000082#7, camera-shop-0-000137#2]
  - rule: IF customer iso_on_this_canon, topic closing_3 THEN say great_at_high_iso_which_makes_it_suitable-at-canon
    support: 48
    probability: 0.4952
    alternatives: {counter-at-canon: 0.3769, thanks_2-at-canon: 0.0458, time-at-canon: 0.0416, coming-at-canon: 0.0406}
    source: compiled
    evidence: [camera-shop-0-000019#2, camera-shop-0-000039#3, camera-shop-0-000045#8]
  - rule: IF customer light, topic closing_3 THEN say no_not_very_light-at-canon
    support: 19
    probability: 0.4255
    alternatives: {not_really_no-at-canon: 0.2015, light_2-at-nikon: 0.1343, light_2-at-sony: 0.112, time-at-canon: 0.1266}
    source: compiled
    evidence: [camera-shop-0-000002#5, camera-shop-0-000038#9, camera-shop-0-000061#3]
  - rule: IF customer can_long_exposure_canon, topic closing_3 THEN say able_to_do_long_exposures_one-at-canon
    support: 40
    probability: 0.461
    alternatives: {counter-at-canon: 0.4038, thanks_2-at-canon: 0.0535, coming-at-canon: 0.0472, time-at-canon: 0.0344}
    source: compiled
    evidence: [camera-shop-0-000049#8, camera-shop-0-000102#6, camera-shop-0-000117#11]
  - rule: IF customer camera_do_bulb, topic closing_3 THEN say equipped-at-canon
    support: 21
    probability: 0.3925
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1682, not_really_no-at-sony: 0.1682, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.1308, time-at-canon: 0.1402}
    source: compiled
    evidence: [camera-shop-0-000011#4, camera-shop-0-000144#26, camera-shop-0-000177#12]
  - rule: IF customer iso_on_the_nikon, topic closing_3 THEN say no_it_is_not_great_at_high_iso-at-nikon
    support: 39
    probability: 0.3912
    alternatives: {not_really_no-at-nikon: 0.1204, counter-at-canon: 0.3024, time-at-canon: 0.1685, coming-at-canon: 0.0175}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer tell_me_about, topic closing_3 THEN say nikon_2-at-nikon
    support: 17
    probability: 0.4507
    alternatives: {canon_2-at-canon: 0.1591, sony_2-at-sony: 0.1326, counter-at-canon: 0.1689, thanks_2-at-canon: 0.0886}
    source: compiled
    evidence: [camera-shop-0-000028#12, camera-shop-0-000075#7, camera-shop-0-000180#2]
  - rule: IF customer can_it_do_long_exposure, topic closing_3 THEN say able_to_do_long_exposures_one-at-sony
    support: 36
    probability: 0.4698
    alternatives: {counter-at-canon: 0.4289, time-at-canon: 0.0512, thanks_2-at-canon: 0.026, coming-at-canon: 0.024}
    source: compiled
    evidence: [camera-shop-0-000002#4, camera-shop-0-000005#3, camera-shop-0-000097#5]
  - rule: IF customer what_colors_come, topic closing_3 THEN say not_really_no-at-canon
    support: 17
    probability: 0.3248
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.3057, no_not_available_in_lots_of_colors-at-sony: 0.1337, time-at-canon: 0.1529, thanks_2-at-canon: 0.0829}
    source: compiled
    evidence: [camera-shop-0-000010#11, camera-shop-0-000027#4, camera-shop-0-000094#13]
  - rule: IF customer what_colors_does_this_come, topic closing_3 THEN say no_not_available_in_lots_of_colors-at-sony
    support: 13
    probability: 0.2234
    alternatives: {not_really_no-at-sony: 0.2234, available_in_lots_of_colors-at-nikon: 0.1547, coming-at-canon: 0.2147, counter-at-canon: 0.1838}
    source: compiled
    evidence: [camera-shop-0-000048#6, camera-shop-0-000088#15, camera-shop-0-000105#14]
  - rule: IF customer come_in_pink_2, topic closing_3 THEN say no_it_is_not_available_in_pink-at-sony
    support: 11
    probability: 0.2979
    alternatives: {not_really_no-at-canon: 0.1625, not_really_no-at-sony: 0.1354, available_in_pink-at-nikon: 0.1083, counter-at-canon: 0.2959}
    source: compiled
    evidence: [camera-shop-0-001383#9]
  - rule: IF customer weigh_a_lot, topic closing_3 THEN say quite_heavy-at-canon
    support: 19
    probability: 0.4334
    alternatives: {not_really_no-at-sony: 0.1825, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.1597, no_it_is_not_quite_heavy-at-sony: 0.0912, time-at-canon: 0.1332}
    source: compiled
    evidence: [camera-shop-0-000004#7, camera-shop-0-000007#6, camera-shop-0-000014#8]
  - rule: IF customer one_of_those_mirrorless_cameras, topic closing_3 THEN say mirrorless_camera-at-sony
    support: 17
    probability: 0.2829
    alternatives: {not_really_no-at-nikon: 0.1831, no_it_is_not_a_mirrorless_camera-at-nikon: 0.0832, thanks_2-at-canon: 0.2433, coming-at-canon: 0.2075}
    source: compiled
    evidence: [camera-shop-0-000750#11]
  - rule: IF customer nikon_retouching, topic closing_3 THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 37
    probability: 0.4897
    alternatives: {counter-at-canon: 0.362, time-at-canon: 0.0645, thanks_2-at-canon: 0.0443, coming-at-canon: 0.0395}
    source: compiled
    evidence: [camera-shop-0-000056#7, camera-shop-0-000197#12, camera-shop-0-000199#4]
  - rule: IF customer how_autofocus_on_the_nikon, topic closing_3 THEN say equipped_with_many_autofocus_points-at-nikon
    support: 40
    probability: 0.4919
    alternatives: {counter-at-canon: 0.3701, time-at-canon: 0.0485, thanks_2-at-canon: 0.0475, coming-at-canon: 0.0421}
    source: compiled
    evidence: [camera-shop-0-000000#4, camera-shop-0-000115#4, camera-shop-0-000118#3]
  - rule: IF customer tell_me_about_2, topic closing_3 THEN say sony_2-at-sony
    support: 15
    probability: 0.3989
    alternatives: {canon_2-at-canon: 0.1862, nikon_2-at-nikon: 0.1596, time-at-canon: 0.232, coming-at-canon: 0.0234}
    source: compiled
    evidence: [camera-shop-0-000067#3, camera-shop-0-000080#7, camera-shop-0-000148#4]
  - rule: IF customer art_filters_on_the_canon, topic closing_3 THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 30
    probability: 0.4384
    alternatives: {not_really_no-at-canon: 0.0877, counter-at-canon: 0.3703, time-at-canon: 0.0615, thanks_2-at-canon: 0.0421}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer nikon, topic closing_3 THEN say quite_cheap-at-nikon
    support: 26
    probability: 0.5071
    alternatives: {thanks_2-at-canon: 0.2464, coming-at-canon: 0.2094, counter-at-canon: 0.0338, time-at-canon: 0.0033}
    source: compiled
    evidence: [camera-shop-0-000469#18]
  - rule: IF customer version_or_shoot_afternoon, topic closing_3 THEN say how_can_i_help-at-middle
    support: 15
    probability: 0.4137
    alternatives: {anything_else-at-sony: 0.0827, help-at-middle: 0.0827, time-at-canon: 0.2144, thanks_2-at-canon: 0.2066}
    source: compiled
    evidence: [camera-shop-0-001684#5]
  - rule: IF customer full_frame_canon, topic closing_3 THEN say full_frame_camera-at-canon
    support: 32
    probability: 0.5073
    alternatives: {counter-at-canon: 0.2323, thanks_2-at-canon: 0.1298, coming-at-canon: 0.1111, time-at-canon: 0.0195}
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer sony, topic closing_3 THEN say quite_cheap-at-sony
    support: 32
    probability: 0.5211
    alternatives: {counter-at-canon: 0.1712, thanks_2-at-canon: 0.144, coming-at-canon: 0.1232, time-at-canon: 0.0406}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_point_and_shoot, topic closing_3 THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 25
    probability: 0.3833
    alternatives: {not_really_no-at-canon: 0.1533, counter-at-canon: 0.3254, time-at-canon: 0.079, thanks_2-at-canon: 0.059}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer white_version, topic closing_3 THEN say available_in_white-at-sony
    support: 6
    probability: 0.3198
    alternatives: {no_not_available_in_white-at-canon: 0.2132, not_really_no-at-canon: 0.2132, no_not_available_in_white-at-nikon: 0.1066, time-at-canon: 0.1473}
    source: compiled
    evidence: [camera-shop-0-000789#9]
  - rule: IF customer bulb_mode, topic closing_3 THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.2857
    alternatives: {not_really_no-at-sony: 0.2143, equipped-at-canon: 0.1786, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1786, time-at-canon: 0.0941}
    source: compiled
    evidence: [camera-shop-0-000027#3, camera-shop-0-000086#26, camera-shop-0-000105#10]
  - rule: IF customer heavy_is_the_nikon, topic closing_3 THEN say light_2-at-nikon
    support: 25
    probability: 0.5541
    alternatives: {counter-at-canon: 0.3811, time-at-canon: 0.0402, thanks_2-at-canon: 0.0124, coming-at-canon: 0.0122}
    source: compiled
    evidence: [camera-shop-0-000005#12, camera-shop-0-000117#5, camera-shop-0-000147#9]
  - rule: IF customer how_autofocus_sony, topic closing_3 THEN say equipped_with_many_autofocus_points-at-sony
    support: 28
    probability: 0.5015
    alternatives: {counter-at-canon: 0.2316, thanks_2-at-canon: 0.1331, coming-at-canon: 0.1141, time-at-canon: 0.0197}
    source: compiled
    evidence: [camera-shop-0-000040#7, camera-shop-0-000047#3, camera-shop-0-000108#10]
  - rule: IF customer alpha, topic closing_3 THEN say full_of_artistic_modes_which_makes_it_great-at-sony
    support: 26
    probability: 0.4516
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.0521, thanks_2-at-canon: 0.2557, coming-at-canon: 0.2174, counter-at-canon: 0.0232}
    source: compiled
    evidence: [camera-shop-0-000016#9, camera-shop-0-000086#14, camera-shop-0-000164#7]
  - rule: IF customer thank_2, topic closing_3 THEN say thanks_2-at-canon
    support: 15
    probability: 0.5225
    alternatives: {coming-at-canon: 0.4441, counter-at-canon: 0.0297, time-at-canon: 0.0036}
    source: compiled
    evidence: [camera-shop-0-000206#8, camera-shop-0-000394#24, camera-shop-0-001168#5]
  - rule: IF customer camera_mirrorless, topic closing_3 THEN say how_can_i_help-at-middle
    support: 6
    probability: 0.4
    alternatives: {not_really_no-at-nikon: 0.2, mirrorless_camera-at-sony: 0.1333, no_it_is_not_a_mirrorless_camera-at-canon: 0.1333, counter-at-canon: 0.0394}
    source: compiled
    evidence: [camera-shop-0-000038#5, camera-shop-0-000082#8, camera-shop-0-000138#1]
  - rule: IF customer sony_light, topic closing_3 THEN say light_2-at-sony
    support: 24
    probability: 0.4843
    alternatives: {time-at-canon: 0.2514, thanks_2-at-canon: 0.1218, coming-at-canon: 0.1073, counter-at-canon: 0.0352}
    source: compiled
    evidence: [camera-shop-0-000000#7, camera-shop-0-000054#4, camera-shop-0-000081#7]
  - rule: IF customer bulb, topic closing_3 THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 12
    probability: 0.4576
    alternatives: {equipped-at-canon: 0.2669, not_really_no-at-sony: 0.1144, time-at-canon: 0.1286, thanks_2-at-canon: 0.0326}
    source: compiled
    evidence: [camera-shop-0-000244#9, camera-shop-0-000245#5, camera-shop-0-000320#8]
  - rule: IF customer can_i_get, topic closing_3 THEN say available-at-sony
    support: 5
    probability: 0.2273
    alternatives: {available_in_red-at-nikon: 0.2273, available-at-canon: 0.1818, available-at-nikon: 0.1364, time-at-canon: 0.2187}
    source: compiled
    evidence: [camera-shop-0-000002#6, camera-shop-0-000138#8, camera-shop-0-000194#13]
  - rule: IF customer much, topic closing_3 THEN say thanks_2-at-canon
    support: 27
    probability: 0.5361
    alternatives: {coming-at-canon: 0.4556, counter-at-canon: 0.0014, time-at-canon: 0.0004}
    source: compiled
    evidence: [camera-shop-0-000248#10, camera-shop-0-000415#12, camera-shop-0-001484#13]
  - rule: IF customer modes_canon, topic closing_3 THEN say one_is_full_of_preset_modes-at-sony
    support: 10
    probability: 0.4209
    alternatives: {not_really_no-at-canon: 0.2526, one_is_full_of_preset_modes-at-nikon: 0.2105, time-at-canon: 0.0935, coming-at-canon: 0.0225}
    source: compiled
    evidence: [camera-shop-0-000105#12, camera-shop-0-000130#13, camera-shop-0-000144#8]
  - rule: IF customer can_that_one_do_long_exposure, topic closing_3 THEN say able_to_do_long_exposures_one-at-sony
    support: 12
    probability: 0.4475
    alternatives: {able_to_do_long_exposures_one-at-canon: 0.261, thanks_2-at-canon: 0.1373, coming-at-canon: 0.1182, time-at-canon: 0.036}
    source: compiled
    evidence: [camera-shop-0-000026#4, camera-shop-0-000054#6, camera-shop-0-000062#20]
  - rule: IF customer dslr, topic closing_3 THEN say dslr_one-at-canon
    support: 11
    probability: 0.3875
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.1409, no_it_is_not_a_dslr-at-nikon: 0.0705, not_really_no-at-sony: 0.0705, thanks_2-at-canon: 0.3306}
    source: compiled
    evidence: [camera-shop-0-000802#7]
  - rule: IF customer come_in_pink_3, topic closing_3 THEN say available_in_pink-at-nikon
    support: 9
    probability: 0.315
    alternatives: {no_it_is_not_available_in_pink-at-canon: 0.28, not_really_no-at-canon: 0.105, not_really_no-at-sony: 0.105, time-at-canon: 0.195}
    source: compiled
    evidence: [camera-shop-0-000045#10, camera-shop-0-000184#17, camera-shop-0-000309#8]
  - rule: IF customer canon, topic closing_3 THEN say expensive_side-at-canon
    support: 18
    probability: 0.4778
    alternatives: {quite_heavy-at-canon: 0.0531, counter-at-canon: 0.3809, thanks_2-at-canon: 0.0465, time-at-canon: 0.0417}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000094#10, camera-shop-0-000098#6]
  - rule: IF customer canon_modes, topic closing_3 THEN say no_not_full_of_preset_modes-at-canon
    support: 15
    probability: 0.3903
    alternatives: {not_really_no-at-canon: 0.1301, counter-at-canon: 0.283, thanks_2-at-canon: 0.1049, coming-at-canon: 0.0917}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer can_the_canon_eos_do_beauty_retouching, topic closing_3 THEN say no_not_equipped_with_glamour_retouch_effects-at-canon
    support: 17
    probability: 0.3917
    alternatives: {not_really_no-at-canon: 0.1383, counter-at-canon: 0.3558, time-at-canon: 0.0647, thanks_2-at-canon: 0.0495}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer black, topic closing_3 THEN say available-at-sony
    support: 15
    probability: 0.387
    alternatives: {available-at-canon: 0.0774, available-at-nikon: 0.0774, counter-at-canon: 0.2874, time-at-canon: 0.1708}
    source: compiled
    evidence: [camera-shop-0-000005#11, camera-shop-0-000031#10, camera-shop-0-000066#7]
  - rule: IF customer canon_a_dslr, topic closing_3 THEN say dslr_one-at-canon
    support: 23
    probability: 0.5068
    alternatives: {counter-at-canon: 0.2888, time-at-canon: 0.1677, coming-at-canon: 0.0189, thanks_2-at-canon: 0.0178}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer sony_full_manual_control, topic closing_3 THEN say fully_manual_if_you_want-at-sony
    support: 22
    probability: 0.5021
    alternatives: {counter-at-canon: 0.4094, time-at-canon: 0.053, thanks_2-at-canon: 0.0182, coming-at-canon: 0.0174}
    source: compiled
    evidence: [camera-shop-0-000051#5, camera-shop-0-000052#20, camera-shop-0-000460#3]
  - rule: IF customer much_2, topic closing_3 THEN say thanks_2-at-canon
    support: 11
    probability: 0.5237
    alternatives: {coming-at-canon: 0.4453, time-at-canon: 0.0216, counter-at-canon: 0.0094}
    source: compiled
    evidence: [camera-shop-0-000536#11, camera-shop-0-001105#34, camera-shop-0-001997#4]
  - rule: IF customer thank_3, topic closing_3 THEN say thanks_2-at-canon
    support: 20
    probability: 0.5265
    alternatives: {coming-at-canon: 0.4474, counter-at-canon: 0.0238, time-at-canon: 0.0023}
    source: compiled
    evidence: [camera-shop-0-000119#13, camera-shop-0-000430#15, camera-shop-0-000752#5]
  - rule: IF customer subject, topic closing_3 THEN say anything_else-at-nikon
    support: 2
    probability: 0.2242
    alternatives: {how_can_i_help-at-middle: 0.2242, let-at-middle: 0.2242, counter-at-canon: 0.2054, thanks_2-at-canon: 0.122}
    source: compiled
    evidence: [camera-shop-0-000040#3, camera-shop-0-000160#6, camera-shop-0-000176#4]
  - rule: IF customer what_but_nikon, topic closing_3 THEN say how_can_i_help-at-middle
    support: 9
    probability: 0.7314
    alternatives: {nikon_2-at-nikon: 0.1625, time-at-canon: 0.09, coming-at-canon: 0.0093, thanks_2-at-canon: 0.0067}
    source: compiled
    evidence: [camera-shop-0-000052#1, camera-shop-0-000106#1, camera-shop-0-000194#23]
  - rule: IF customer sony_mirrorless, topic closing_3 THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.6152
    alternatives: {counter-at-canon: 0.3114, time-at-canon: 0.0394, thanks_2-at-canon: 0.0176, coming-at-canon: 0.0164}
    source: compiled
    evidence: [camera-shop-0-000044#6, camera-shop-0-000190#12, camera-shop-0-000221#17]
  - rule: IF customer nikon_come_colors, topic closing_3 THEN say available_in_lots_of_colors-at-nikon
    support: 19
    probability: 0.5086
    alternatives: {time-at-canon: 0.271, counter-at-canon: 0.1914, coming-at-canon: 0.016, thanks_2-at-canon: 0.0131}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer how_easy, topic closing_3 THEN say light_2-at-sony
    support: 6
    probability: 0.375
    alternatives: {full_frame_camera-at-canon: 0.125, how_can_i_help-at-middle: 0.125, no_not_very_light-at-canon: 0.125, thanks_2-at-canon: 0.0519}
    source: compiled
    evidence: [camera-shop-0-000247#11, camera-shop-0-000535#1, camera-shop-0-000564#4]
  - rule: IF customer want_to_buy_the_eos, topic closing_3 THEN say counter-at-canon
    support: 14
    probability: 0.9088
    alternatives: {time-at-canon: 0.0784, coming-at-canon: 0.0078, thanks_2-at-canon: 0.005}
    source: compiled
    evidence: [camera-shop-0-000085#3, camera-shop-0-000115#11, camera-shop-0-000269#7]
  - rule: IF customer one_dslr, topic closing_3 THEN say no_it_is_not_a_dslr-at-nikon
    support: 5
    probability: 0.301
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.1806, not_really_no-at-sony: 0.1806, not_really_no-at-nikon: 0.1204, time-at-canon: 0.2174}
    source: compiled
    evidence: [camera-shop-0-000052#8, camera-shop-0-000197#4, camera-shop-0-000221#20]
  - rule: IF customer coolpix_a_dslr, topic closing_3 THEN say no_it_is_not_a_dslr-at-nikon
    support: 13
    probability: 0.4467
    alternatives: {not_really_no-at-nikon: 0.0687, counter-at-canon: 0.413, time-at-canon: 0.0534, thanks_2-at-canon: 0.0182}
    source: compiled
    evidence: [camera-shop-0-000057#8, camera-shop-0-000320#4, camera-shop-0-000425#6]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want, topic closing_3 THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 8
    probability: 0.2761
    alternatives: {canon_fully_manual_if_you_want-at-canon: 0.2416, counter-at-canon: 0.234, thanks_2-at-canon: 0.1336, coming-at-canon: 0.1146}
    source: compiled
    evidence: [camera-shop-0-000007#27, camera-shop-0-000060#6, camera-shop-0-000238#20]
  - rule: IF customer able_to_do_long_exposures, topic closing_3 THEN say want_the_canon_it_is_able-at-canon
    support: 5
    probability: 0.3226
    alternatives: {want_the_canon_it_is_able-at-sony: 0.3226, able_to_do_long_exposures_one-at-sony: 0.1936, time-at-canon: 0.0947, thanks_2-at-canon: 0.0666}
    source: compiled
    evidence: [camera-shop-0-000004#6, camera-shop-0-000147#7, camera-shop-0-000187#13]
  - rule: IF customer come_in_silver_camera, topic closing_3 THEN say available_silver-at-nikon
    support: 7
    probability: 0.3436
    alternatives: {no_not_available_in_silver-at-canon: 0.2454, available_silver-at-sony: 0.0982, coming-at-canon: 0.3043, counter-at-canon: 0.0085}
    source: compiled
    evidence: [camera-shop-0-000892#6]
  - rule: IF customer art_filters_on_the_nikon, topic closing_3 THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 9
    probability: 0.6381
    alternatives: {not_really_no-at-nikon: 0.2127, time-at-canon: 0.0839, thanks_2-at-canon: 0.0336, coming-at-canon: 0.0317}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer control_manually_coolpix, topic closing_3 THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 10
    probability: 0.4664
    alternatives: {not_really_no-at-nikon: 0.0933, counter-at-canon: 0.1596, time-at-canon: 0.1507, thanks_2-at-canon: 0.1299}
    source: compiled
    evidence: [camera-shop-0-000246#4, camera-shop-0-000464#3, camera-shop-0-000504#5]
  - rule: IF customer can_i_get_black, topic closing_3 THEN say available-at-nikon
    support: 12
    probability: 0.5083
    alternatives: {counter-at-canon: 0.3248, time-at-canon: 0.1151, thanks_2-at-canon: 0.0265, coming-at-canon: 0.0253}
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer something_available_in_black_instead, topic closing_3 THEN say sony_it_is_available_in_white-at-sony
    support: 10
    probability: 0.5162
    alternatives: {thanks_2-at-canon: 0.1566, coming-at-canon: 0.1347, counter-at-canon: 0.1182, time-at-canon: 0.0744}
    source: compiled
    evidence: [camera-shop-0-000025#4, camera-shop-0-000081#4, camera-shop-0-000223#4]
  - rule: IF customer come_tell, topic closing_3 THEN say thanks_2-at-canon
    support: 2
    probability: 0.53
    alternatives: {coming-at-canon: 0.4505, counter-at-canon: 0.0111, time-at-canon: 0.0084}
    source: compiled
    evidence: [camera-shop-0-001010#5, camera-shop-0-001507#21]
  - rule: IF customer something_equipped_with_many_autofocus_points, topic closing_3 THEN say equipped_with_many_autofocus_points_sony-at-sony
    support: 5
    probability: 0.3435
    alternatives: {want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon: 0.2061, equipped_with_many_autofocus_points_sony-at-nikon: 0.1374, coming-at-canon: 0.3118, counter-at-canon: 0.0012}
    source: compiled
    evidence: [camera-shop-0-001211#10]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic closing_3 THEN say no_it_is_not_a_mirrorless_camera-at-canon
    support: 7
    probability: 0.4059
    alternatives: {not_really_no-at-canon: 0.174, counter-at-canon: 0.2892, thanks_2-at-canon: 0.0698, coming-at-canon: 0.0611}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer point_and_shoot_sony, topic closing_3 THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 10
    probability: 0.4295
    alternatives: {not_really_no-at-sony: 0.0859, counter-at-canon: 0.3678, time-at-canon: 0.1005, coming-at-canon: 0.0164}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000605#10, camera-shop-0-000866#7]
  - rule: IF customer nikon_mirrorless, topic closing_3 THEN say no_it_is_not_a_mirrorless_camera-at-nikon
    support: 10
    probability: 0.6263
    alternatives: {not_really_no-at-nikon: 0.2505, time-at-canon: 0.0668, thanks_2-at-canon: 0.0291, coming-at-canon: 0.0274}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer something_great_at_high_iso_instead, topic closing_3 THEN say canon_is_the_one_that_is_great_at_high_iso-at-canon
    support: 6
    probability: 0.3525
    alternatives: {great_at_high_iso_which_makes_it_suitable-at-canon: 0.1762, counter-at-canon: 0.3329, time-at-canon: 0.0816, thanks_2-at-canon: 0.0567}
    source: compiled
    evidence: [camera-shop-0-000452#3, camera-shop-0-000455#4, camera-shop-0-000519#21]
  - rule: IF customer shot_photos_canon, topic closing_3 THEN say thanks_2-at-canon
    support: 3
    probability: 0.5245
    alternatives: {coming-at-canon: 0.446, counter-at-canon: 0.0169, time-at-canon: 0.0125}
    source: compiled
    evidence: [camera-shop-0-000276#8]
  - rule: IF customer tell_he_about, topic closing_3 THEN say sony_2-at-sony
    support: 5
    probability: 0.2843
    alternatives: {nikon_2-at-nikon: 0.2274, time-at-canon: 0.2339, counter-at-canon: 0.2289, coming-at-canon: 0.0256}
    source: compiled
    evidence: [camera-shop-0-000569#3, camera-shop-0-000595#3, camera-shop-0-000657#4]
  - rule: IF customer one_expensive_side, topic closing_3 THEN say expensive_side-at-canon
    support: 5
    probability: 0.3411
    alternatives: {want_the_canon_it_is_on_the_expensive_side-at-canon: 0.3411, coming-at-canon: 0.3043, counter-at-canon: 0.0117, time-at-canon: 0.0017}
    source: compiled
    evidence: [camera-shop-0-000001#7, camera-shop-0-000088#21, camera-shop-0-000464#4]
  - rule: IF customer heavy, topic closing_3 THEN say quite_heavy-at-canon
    support: 5
    probability: 0.6101
    alternatives: {no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.244, time-at-canon: 0.0955, thanks_2-at-canon: 0.0255, coming-at-canon: 0.0249}
    source: compiled
    evidence: [camera-shop-0-000170#7, camera-shop-0-000258#7, camera-shop-0-000680#12]
  - rule: IF customer how_heavy_is_the_canon, topic closing_3 THEN say no_not_very_light-at-canon
    support: 6
    probability: 0.4079
    alternatives: {not_really_no-at-canon: 0.136, counter-at-canon: 0.3577, time-at-canon: 0.0584, thanks_2-at-canon: 0.0401}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer purple_nikon, topic closing_3 THEN say available_in_purple-at-nikon
    support: 8
    probability: 0.5085
    alternatives: {counter-at-canon: 0.2965, time-at-canon: 0.1393, thanks_2-at-canon: 0.0285, coming-at-canon: 0.0273}
    source: compiled
    evidence: [camera-shop-0-000007#41, camera-shop-0-000026#13, camera-shop-0-000112#3]
  - rule: IF customer canon_have_bulb, topic closing_3 THEN say equipped-at-canon
    support: 10
    probability: 0.5032
    alternatives: {counter-at-canon: 0.3873, time-at-canon: 0.064, thanks_2-at-canon: 0.0235, coming-at-canon: 0.022}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer thank_i_ll_buy, topic closing_3 THEN say counter-at-canon
    support: 9
    probability: 0.9135
    alternatives: {time-at-canon: 0.0781, coming-at-canon: 0.0058, thanks_2-at-canon: 0.0026}
    source: compiled
    evidence: [camera-shop-0-000093#13, camera-shop-0-000107#12, camera-shop-0-000809#16]
  - rule: IF customer point_any_shoot, topic closing_3 THEN say point_and_shoot_camera-at-nikon
    support: 4
    probability: 0.6043
    alternatives: {not_really_no-at-canon: 0.3021, time-at-canon: 0.0746, coming-at-canon: 0.0105, thanks_2-at-canon: 0.0085}
    source: compiled
    evidence: [camera-shop-0-000432#11]
  - rule: IF customer sony_come_in_white, topic closing_3 THEN say available_in_white-at-sony
    support: 9
    probability: 0.5081
    alternatives: {counter-at-canon: 0.2874, time-at-canon: 0.1747, coming-at-canon: 0.0156, thanks_2-at-canon: 0.0142}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000088#8, camera-shop-0-000146#3]
  - rule: IF customer nikon_bulb, topic closing_3 THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.5025
    alternatives: {time-at-canon: 0.1469, thanks_2-at-canon: 0.1287, coming-at-canon: 0.1121, counter-at-canon: 0.1098}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer thank_which, topic closing_3 THEN say thanks_2-at-canon
    support: 10
    probability: 0.5361
    alternatives: {coming-at-canon: 0.4555, counter-at-canon: 0.0014, time-at-canon: 0.0004}
    source: compiled
    evidence: [camera-shop-0-001165#15, camera-shop-0-001276#4, camera-shop-0-001457#16]
  - rule: IF customer thank_about, topic closing_3 THEN say thanks_2-at-canon
    support: 4
    probability: 0.3741
    alternatives: {coming-at-canon: 0.3221, time-at-canon: 0.2822, counter-at-canon: 0.0216}
    source: compiled
    evidence: [camera-shop-0-000414#15]
  - rule: IF customer one_that_is_more_full_modes, topic closing_3 THEN say sony_full_modes-at-sony
    support: 6
    probability: 0.51
    alternatives: {thanks_2-at-canon: 0.2338, coming-at-canon: 0.1987, counter-at-canon: 0.0349, time-at-canon: 0.0226}
    source: compiled
    evidence: [camera-shop-0-000194#12, camera-shop-0-000448#10, camera-shop-0-000581#18]
  - rule: IF customer one_come_in_black, topic closing_3 THEN say available-at-canon
    support: 6
    probability: 0.3878
    alternatives: {available-at-nikon: 0.1293, counter-at-canon: 0.327, time-at-canon: 0.1382, coming-at-canon: 0.0177}
    source: compiled
    evidence: [camera-shop-0-000296#7, camera-shop-0-000581#10, camera-shop-0-000625#10]
  - rule: IF customer sony_have_a_full_frame_sensor, topic closing_3 THEN say no_not_a_full_frame_camera-at-sony
    support: 7
    probability: 0.401
    alternatives: {not_really_no-at-sony: 0.1146, counter-at-canon: 0.388, time-at-canon: 0.0755, thanks_2-at-canon: 0.0209}
    source: compiled
    evidence: [camera-shop-0-000428#5, camera-shop-0-000546#3, camera-shop-0-000712#11]
  - rule: IF customer white_version_of_the_nikon, topic closing_3 THEN say no_not_available_in_white-at-nikon
    support: 5
    probability: 0.3698
    alternatives: {not_really_no-at-nikon: 0.1479, counter-at-canon: 0.3665, time-at-canon: 0.0934, thanks_2-at-canon: 0.0225}
    source: compiled
    evidence: [camera-shop-0-000369#7, camera-shop-0-000651#5, camera-shop-0-000722#8]
  - rule: IF customer coolpix_come, topic closing_3 THEN say available_in_pink-at-nikon
    support: 8
    probability: 0.5072
    alternatives: {counter-at-canon: 0.2725, time-at-canon: 0.1946, coming-at-canon: 0.0139, thanks_2-at-canon: 0.0118}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer can_i_get_black_2, topic closing_3 THEN say available-at-canon
    support: 5
    probability: 0.5076
    alternatives: {counter-at-canon: 0.3533, time-at-canon: 0.1147, coming-at-canon: 0.0127, thanks_2-at-canon: 0.0117}
    source: compiled
    evidence: [camera-shop-0-000251#2, camera-shop-0-001209#22, camera-shop-0-001348#25]
  - rule: IF customer sony_black, topic closing_3 THEN say available-at-sony
    support: 7
    probability: 0.5099
    alternatives: {counter-at-canon: 0.2624, time-at-canon: 0.1753, thanks_2-at-canon: 0.0264, coming-at-canon: 0.026}
    source: compiled
    evidence: [camera-shop-0-000086#19, camera-shop-0-000134#2, camera-shop-0-000194#21]
  - rule: IF customer if, topic closing_3 THEN say how_can_i_help-at-middle
    support: 3
    probability: 0.5023
    alternatives: {thanks_2-at-canon: 0.2658, coming-at-canon: 0.2259, counter-at-canon: 0.0044, time-at-canon: 0.0016}
    source: compiled
    evidence: [camera-shop-0-000357#1, camera-shop-0-000462#5, camera-shop-0-000466#3]
  - rule: IF customer you, topic closing_3 THEN say thanks_2-at-canon
    support: 3
    probability: 0.5361
    alternatives: {coming-at-canon: 0.4556, counter-at-canon: 0.0029, time-at-canon: 0.0016}
    source: compiled
    evidence: [camera-shop-0-000508#1, camera-shop-0-001118#8, camera-shop-0-001132#8]
  - rule: IF customer canon_weigh_a_lot, topic closing_3 THEN say quite_heavy-at-canon
    support: 7
    probability: 0.5142
    alternatives: {counter-at-canon: 0.393, time-at-canon: 0.0668, coming-at-canon: 0.0131, thanks_2-at-canon: 0.013}
    source: compiled
    evidence: [camera-shop-0-000789#6, camera-shop-0-000831#5, camera-shop-0-000920#9]
  - rule: IF customer many_outdoors_points, topic closing_3 THEN say equipped_with_many_autofocus_points-at-sony
    support: 4
    probability: 0.5046
    alternatives: {counter-at-canon: 0.3765, time-at-canon: 0.0626, thanks_2-at-canon: 0.0293, coming-at-canon: 0.0269}
    source: compiled
    evidence: [camera-shop-0-000505#11, camera-shop-0-000581#17, camera-shop-0-000907#17]
  - rule: IF customer camera_come_in_red, topic closing_3 THEN say no_it_is_not_available_in_red-at-sony
    support: 3
    probability: 0.5103
    alternatives: {counter-at-canon: 0.2782, time-at-canon: 0.1266, thanks_2-at-canon: 0.0444, coming-at-canon: 0.0405}
    source: compiled
    evidence: [camera-shop-0-000038#8, camera-shop-0-000674#8, camera-shop-0-000995#12]
  - rule: IF customer everything, topic closing_3 THEN say thanks_2-at-canon
    support: 2
    probability: 0.4152
    alternatives: {coming-at-canon: 0.356, time-at-canon: 0.2104, counter-at-canon: 0.0184}
    source: compiled
    evidence: [camera-shop-0-000255#9]
  - rule: IF customer i_2, topic closing_3 THEN say anything_else-at-nikon
    support: 2
    probability: 0.5022
    alternatives: {time-at-canon: 0.1796, thanks_2-at-canon: 0.1311, coming-at-canon: 0.1144, counter-at-canon: 0.0726}
    source: compiled
    evidence: [camera-shop-0-000232#4, camera-shop-0-000526#13, camera-shop-0-001324#21]
  - rule: IF customer can_this_do_dog_exposure, topic closing_3 THEN say able_to_do_long_exposures_one-at-sony
    support: 2
    probability: 0.5033
    alternatives: {counter-at-canon: 0.4185, time-at-canon: 0.051, thanks_2-at-canon: 0.0137, coming-at-canon: 0.0136}
    source: compiled
    evidence: [camera-shop-0-000066#8, camera-shop-0-000556#8, camera-shop-0-000926#1]
  - rule: IF customer uh, topic closing_3 THEN say anything_else-at-sony
    support: 3
    probability: 0.5022
    alternatives: {thanks_2-at-canon: 0.2655, coming-at-canon: 0.2257, counter-at-canon: 0.0043, time-at-canon: 0.0023}
    source: compiled
    evidence: [camera-shop-0-000015#7, camera-shop-0-000016#12, camera-shop-0-000307#9]
  - rule: IF customer thank_you_everyday_much, topic closing_3 THEN say thanks_2-at-canon
    support: 3
    probability: 0.5303
    alternatives: {coming-at-canon: 0.4507, time-at-canon: 0.0018, counter-at-canon: 0.0014}
    source: compiled
    evidence: [camera-shop-0-000590#14, camera-shop-0-001288#7, camera-shop-0-001350#19]
  - rule: IF customer ll_think_over, topic closing_3 THEN say time-at-canon
    support: 5
    probability: 0.9195
    alternatives: {counter-at-canon: 0.0653, coming-at-canon: 0.0143, thanks_2-at-canon: 0.0008}
    source: compiled
    evidence: [camera-shop-0-000028#17, camera-shop-0-000414#14, camera-shop-0-001286#17]
  - rule: IF silence, topic closing_3 THEN say wait-at-counter
    support: 4387
    probability: 0.6737
    alternatives: {time-at-canon: 0.0037, thanks_2-at-canon: 0.0029, counter-at-canon: 0.0026, coming-at-canon: 0.0025}
    source: compiled
    evidence: [camera-shop-0-000001#11, camera-shop-0-000008#11, camera-shop-0-000009#14]
  - rule: IF unknown, topic closing_3 THEN say thanks_2-at-canon
    support: 137
    probability: 0.3072
    alternatives: {coming-at-canon: 0.2653, time-at-canon: 0.2613, counter-at-canon: 0.1615}
    source: compiled
    evidence: [camera-shop-0-000024#7, camera-shop-0-000033#3, camera-shop-0-000061#6]
  # topic closing_2
  - rule: IF customer family_pictures, topic closing_2 THEN say let-at-middle
    support: 685
    probability: 0.3687
    alternatives: {let-at-counter: 0.1018, counter-at-nikon: 0.2092, thanks_2-at-nikon: 0.2082, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1121}
    source: compiled
    evidence: [camera-shop-0-000114#10, camera-shop-0-000189#5, camera-shop-0-000189#6]
  - rule: IF customer thank, topic closing_2 THEN say thanks_2-at-nikon
    support: 1126
    probability: 0.6415
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3451, counter-at-nikon: 0.0021, time-at-nikon: 0.0021}
    source: compiled
    evidence: [camera-shop-0-000002#11, camera-shop-0-000003#5, camera-shop-0-000005#16]
  - rule: IF customer think_about, topic closing_2 THEN say time-at-nikon
    support: 717
    probability: 0.905
    alternatives: {counter-at-nikon: 0.0769, thanks_2-at-nikon: 0.0106, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0074}
    source: compiled
    evidence: [camera-shop-0-000005#15, camera-shop-0-000020#4, camera-shop-0-000045#20]
  - rule: IF customer huh_or_see, topic closing_2 THEN say anything_else-at-canon
    support: 200
    probability: 0.2236
    alternatives: {anything_else-at-sony: 0.2046, anything_else-at-nikon: 0.2002, counter-at-nikon: 0.2023, thanks_2-at-nikon: 0.1693}
    source: compiled
    evidence: [camera-shop-0-000319#5, camera-shop-0-000370#5, camera-shop-0-000975#5]
  - rule: IF customer camera, topic closing_2 THEN say nikon_the_sony_and_the_canon-at-middle
    support: 376
    probability: 0.3961
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.1201, time-at-nikon: 0.2843, thanks_2-at-nikon: 0.1293, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0702}
    source: compiled
    evidence: [camera-shop-0-000000#2, camera-shop-0-000002#3, camera-shop-0-000006#3]
  - rule: IF customer good_afternoon, topic closing_2 THEN say how_can_i_help-at-middle
    support: 407
    probability: 0.4799
    alternatives: {counter-at-nikon: 0.1687, time-at-nikon: 0.1461, thanks_2-at-nikon: 0.1333, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.072}
    source: compiled
    evidence: [camera-shop-0-000180#6, camera-shop-0-000380#7, camera-shop-0-000592#12]
  - rule: IF customer hi, topic closing_2 THEN say how_can_i_help-at-middle
    support: 407
    probability: 0.4905
    alternatives: {thanks_2-at-nikon: 0.2532, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1359, time-at-nikon: 0.076, counter-at-nikon: 0.0445}
    source: compiled
    evidence: [camera-shop-0-000000#1, camera-shop-0-000001#1, camera-shop-0-000003#1]
  - rule: IF customer thank_much_or_excuse_or_help, topic closing_2 THEN say thanks_2-at-nikon
    support: 41
    probability: 0.4014
    alternatives: {time-at-nikon: 0.246, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2164, counter-at-nikon: 0.1273}
    source: compiled
    evidence: [camera-shop-0-000003#4, camera-shop-0-000017#2, camera-shop-0-000456#10]
  - rule: IF customer about, topic closing_2 THEN say canon_2-at-canon
    support: 287
    probability: 0.4695
    alternatives: {counter-at-nikon: 0.2221, time-at-nikon: 0.195, thanks_2-at-nikon: 0.0736, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0399}
    source: compiled
    evidence: [camera-shop-0-000000#3, camera-shop-0-000028#15, camera-shop-0-000029#2]
  - rule: IF customer about_the_nikon, topic closing_2 THEN say nikon_2-at-nikon
    support: 280
    probability: 0.4639
    alternatives: {time-at-nikon: 0.2727, counter-at-nikon: 0.1903, thanks_2-at-nikon: 0.0473, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0259}
    source: compiled
    evidence: [camera-shop-0-001764#5, camera-shop-0-001776#9]
  - rule: IF customer point_and_shoot, topic closing_2 THEN say point_and_shoot_camera-at-nikon
    support: 73
    probability: 0.2422
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-sony: 0.2323, no_it_is_not_a_point_and_shoot_camera-at-canon: 0.1626, not_really_no-at-sony: 0.1394, time-at-nikon: 0.2235}
    source: compiled
    evidence: [camera-shop-0-000002#8, camera-shop-0-000007#9, camera-shop-0-000007#14]
  - rule: IF customer about_the_sony, topic closing_2 THEN say sony_2-at-sony
    support: 249
    probability: 0.4692
    alternatives: {counter-at-nikon: 0.2428, time-at-nikon: 0.2075, thanks_2-at-nikon: 0.0522, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0284}
    source: compiled
    evidence: [camera-shop-0-000001#6, camera-shop-0-000004#8, camera-shop-0-000008#4]
  - rule: IF customer how_autofocus, topic closing_2 THEN say equipped_with_many_autofocus_points-at-nikon
    support: 70
    probability: 0.2332
    alternatives: {equipped_with_many_autofocus_points-at-sony: 0.2265, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.2066, not_really_no-at-canon: 0.15, time-at-nikon: 0.1837}
    source: compiled
    evidence: [camera-shop-0-000002#7, camera-shop-0-000004#4, camera-shop-0-000005#10]
  - rule: IF customer hi_2, topic closing_2 THEN say how_can_i_help-at-middle
    support: 218
    probability: 0.4638
    alternatives: {time-at-nikon: 0.4522, counter-at-nikon: 0.0688, thanks_2-at-nikon: 0.0093, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0059}
    source: compiled
    evidence: [camera-shop-0-000191#5, camera-shop-0-000425#7, camera-shop-0-001431#12]
  - rule: IF customer control_manually, topic closing_2 THEN say fully_manual_if_you_want-at-sony
    support: 73
    probability: 0.2985
    alternatives: {fully_manual_if_you_want-at-canon: 0.2821, no_not_fully_manual_if_you_want-at-nikon: 0.2249, not_really_no-at-nikon: 0.1431, thanks_2-at-nikon: 0.0514}
    source: compiled
    evidence: [camera-shop-0-000005#6, camera-shop-0-000005#14, camera-shop-0-000013#4]
  - rule: IF customer iso, topic closing_2 THEN say great_at_high_iso_which_makes_it_suitable-at-canon
    support: 63
    probability: 0.3213
    alternatives: {no_it_is_not_great_at_high_iso-at-sony: 0.1989, no_it_is_not_great_at_high_iso-at-nikon: 0.153, not_really_no-at-sony: 0.1326, thanks_2-at-nikon: 0.1942}
    source: compiled
    evidence: [camera-shop-0-000419#10, camera-shop-0-001564#6]
  - rule: IF customer artistic_modes, topic closing_2 THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 57
    probability: 0.3257
    alternatives: {no_it_is_not_full_of_artistic_modes-at-canon: 0.1771, full_of_artistic_modes_which_makes_it_great-at-sony: 0.1714, not_really_no-at-canon: 0.1486, time-at-nikon: 0.1486}
    source: compiled
    evidence: [camera-shop-0-000001#8, camera-shop-0-000007#34, camera-shop-0-000014#4]
  - rule: IF customer ll, topic closing_2 THEN say counter-at-nikon
    support: 175
    probability: 0.9073
    alternatives: {time-at-nikon: 0.0792, thanks_2-at-nikon: 0.0089, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0045}
    source: compiled
    evidence: [camera-shop-0-000002#10, camera-shop-0-000021#12, camera-shop-0-000026#15]
  - rule: IF customer cheap, topic closing_2 THEN say quite_cheap-at-sony
    support: 43
    probability: 0.2433
    alternatives: {no_it_is_not_quite_cheap-at-canon: 0.2206, quite_cheap-at-nikon: 0.2037, not_really_no-at-canon: 0.1584, counter-at-nikon: 0.1739}
    source: compiled
    evidence: [camera-shop-0-000289#5, camera-shop-0-000292#4]
  - rule: IF customer purple, topic closing_2 THEN say available_in_purple-at-nikon
    support: 38
    probability: 0.2317
    alternatives: {no_it_is_not_available-at-canon: 0.2317, no_it_is_not_available-at-sony: 0.2012, not_really_no-at-sony: 0.1159, counter-at-nikon: 0.1022}
    source: compiled
    evidence: [camera-shop-0-000231#3, camera-shop-0-000238#17, camera-shop-0-001490#10]
  - rule: IF customer ll_canon, topic closing_2 THEN say counter-at-nikon
    support: 151
    probability: 0.9019
    alternatives: {time-at-nikon: 0.0774, thanks_2-at-nikon: 0.0136, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.007}
    source: compiled
    evidence: [camera-shop-0-000071#8, camera-shop-0-000569#6, camera-shop-0-000929#7]
  - rule: IF customer weigh_a_lot_or_expensive, topic closing_2 THEN say counter-at-nikon
    support: 6
    probability: 0.3488
    alternatives: {time-at-nikon: 0.2658, thanks_2-at-nikon: 0.2501, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1353}
    source: compiled
    evidence: [camera-shop-0-000615#10, camera-shop-0-000699#5, camera-shop-0-001171#11]
  - rule: IF customer preset_modes, topic closing_2 THEN say no_not_full_of_preset_modes-at-canon
    support: 42
    probability: 0.2459
    alternatives: {one_is_full_of_preset_modes-at-nikon: 0.1933, one_is_full_of_preset_modes-at-sony: 0.1933, not_really_no-at-canon: 0.1757, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1918}
    source: compiled
    evidence: [camera-shop-0-000001#5, camera-shop-0-000006#6, camera-shop-0-000007#20]
  - rule: IF customer look, topic closing_2 THEN say let_me_know-at-middle
    support: 105
    probability: 0.3851
    alternatives: {let_me_know-at-counter: 0.0844, thanks_2-at-nikon: 0.3397, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1829, counter-at-nikon: 0.0079}
    source: compiled
    evidence: [camera-shop-0-001656#5]
  - rule: IF customer modes, topic closing_2 THEN say one_is_full_of_preset_modes-at-nikon
    support: 51
    probability: 0.2758
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.2487, no_not_full_of_preset_modes-at-canon: 0.1352, not_really_no-at-canon: 0.0811, thanks_2-at-nikon: 0.2593}
    source: compiled
    evidence: [camera-shop-0-000022#23, camera-shop-0-000026#5, camera-shop-0-000049#6]
  - rule: IF customer buy, topic closing_2 THEN say counter-at-nikon
    support: 132
    probability: 0.9146
    alternatives: {time-at-nikon: 0.0767, thanks_2-at-nikon: 0.0058, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0029}
    source: compiled
    evidence: [camera-shop-0-001375#10, camera-shop-0-001959#8]
  - rule: IF customer no_idea_yet_or_not_sure, topic closing_2 THEN say thanks_2-at-nikon
    support: 8
    probability: 0.3579
    alternatives: {counter-at-nikon: 0.2604, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1928, time-at-nikon: 0.1888}
    source: compiled
    evidence: [camera-shop-0-000307#8, camera-shop-0-000678#6, camera-shop-0-000758#8]
  - rule: IF customer come_in_silver, topic closing_2 THEN say available_silver-at-nikon
    support: 45
    probability: 0.2322
    alternatives: {available_silver-at-sony: 0.2064, no_not_available_in_silver-at-canon: 0.1496, counter-at-nikon: 0.2306, thanks_2-at-nikon: 0.1812}
    source: compiled
    evidence: [camera-shop-0-000005#13, camera-shop-0-000007#8, camera-shop-0-000007#26]
  - rule: IF customer can_this_do_beauty_retouching, topic closing_2 THEN say no_not_equipped_with_glamour_retouch_effects-at-sony
    support: 28
    probability: 0.2347
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-canon: 0.2264, not_really_no-at-sony: 0.1676, equipped_with_glamour_retouch_effects-at-nikon: 0.1508, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2205}
    source: compiled
    evidence: [camera-shop-0-001083#9, camera-shop-0-001612#4]
  - rule: IF customer retouch_effects, topic closing_2 THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 46
    probability: 0.3327
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-sony: 0.2025, no_not_equipped_with_glamour_retouch_effects-at-canon: 0.1736, not_really_no-at-canon: 0.0941, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1971}
    source: compiled
    evidence: [camera-shop-0-000833#36]
  - rule: IF customer red, topic closing_2 THEN say available_in_red-at-nikon
    support: 28
    probability: 0.2448
    alternatives: {no_it_is_not_available_in_red-at-canon: 0.236, no_it_is_not_available_in_red-at-sony: 0.2098, not_really_no-at-canon: 0.1311, thanks_2-at-nikon: 0.1784}
    source: compiled
    evidence: [camera-shop-0-000007#32, camera-shop-0-000042#17, camera-shop-0-000049#17]
  - rule: IF customer camera_or_one, topic closing_2 THEN say not_really_no-at-nikon
    support: 44
    probability: 0.4272
    alternatives: {time-at-nikon: 0.1433, thanks_2-at-nikon: 0.0586, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0374}
    source: compiled
    evidence: [camera-shop-0-000028#16, camera-shop-0-000048#5, camera-shop-0-000076#7]
  - rule: IF customer come_in_white, topic closing_2 THEN say no_not_available_in_white-at-nikon
    support: 33
    probability: 0.3028
    alternatives: {no_not_available_in_white-at-canon: 0.1835, available_in_white-at-sony: 0.156, not_really_no-at-canon: 0.156, thanks_2-at-nikon: 0.1276}
    source: compiled
    evidence: [camera-shop-0-000029#11, camera-shop-0-000045#14, camera-shop-0-000108#3]
  - rule: IF customer camera_in_black, topic closing_2 THEN say available-at-canon
    support: 34
    probability: 0.2823
    alternatives: {available-at-nikon: 0.2491, available-at-sony: 0.1577, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2217, counter-at-nikon: 0.0892}
    source: compiled
    evidence: [camera-shop-0-000668#6]
  - rule: IF customer full_frame, topic closing_2 THEN say full_frame_camera-at-canon
    support: 39
    probability: 0.3578
    alternatives: {no_not_a_full_frame_camera-at-nikon: 0.1652, no_not_a_full_frame_camera-at-sony: 0.156, not_really_no-at-nikon: 0.1193, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2018}
    source: compiled
    evidence: [camera-shop-0-000818#4]
  - rule: IF customer can_long_exposure, topic closing_2 THEN say able_to_do_long_exposures_one-at-canon
    support: 34
    probability: 0.3402
    alternatives: {able_to_do_long_exposures_one-at-sony: 0.2702, no_it_is_not_able_to_do_long_exposures-at-nikon: 0.2702, time-at-nikon: 0.0773, thanks_2-at-nikon: 0.0421}
    source: compiled
    evidence: [camera-shop-0-000091#4, camera-shop-0-000094#7, camera-shop-0-000105#41]
  - rule: IF customer full_frame_sensor, topic closing_2 THEN say no_not_a_full_frame_camera-at-sony
    support: 29
    probability: 0.3129
    alternatives: {no_not_a_full_frame_camera-at-nikon: 0.1943, full_frame_camera-at-canon: 0.1511, not_really_no-at-sony: 0.1079, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2338}
    source: compiled
    evidence: [camera-shop-0-000029#4, camera-shop-0-000049#16, camera-shop-0-000114#7]
  - rule: IF customer come_in_pink, topic closing_2 THEN say available_in_pink-at-nikon
    support: 29
    probability: 0.2664
    alternatives: {no_it_is_not_available_in_pink-at-sony: 0.2113, no_it_is_not_available_in_pink-at-canon: 0.2021, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2178, counter-at-nikon: 0.1025}
    source: compiled
    evidence: [camera-shop-0-000007#21, camera-shop-0-000029#9, camera-shop-0-000088#4]
  - rule: IF customer how_heavy, topic closing_2 THEN say light_2-at-sony
    support: 34
    probability: 0.34
    alternatives: {light_2-at-nikon: 0.2699, not_really_no-at-canon: 0.14, no_not_very_light-at-canon: 0.11, time-at-nikon: 0.1401}
    source: compiled
    evidence: [camera-shop-0-000022#28, camera-shop-0-000052#15, camera-shop-0-000062#11]
  - rule: IF customer one_that_is_more_available, topic closing_2 THEN say want_the_nikon_it_is_available-at-nikon
    support: 48
    probability: 0.3577
    alternatives: {sony_it_is_available_in_white-at-sony: 0.0894, thanks_2-at-nikon: 0.3447, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1862, counter-at-nikon: 0.0221}
    source: compiled
    evidence: [camera-shop-0-000007#17, camera-shop-0-000011#9, camera-shop-0-000049#15]
  - rule: IF customer can_this_do_long_exposure, topic closing_2 THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 38
    probability: 0.3284
    alternatives: {able_to_do_long_exposures_one-at-sony: 0.1469, not_really_no-at-nikon: 0.121, able_to_do_long_exposures_one-at-canon: 0.0865, thanks_2-at-nikon: 0.3172}
    source: compiled
    evidence: [camera-shop-0-000028#9, camera-shop-0-000044#4, camera-shop-0-000058#9]
  - rule: IF customer mirrorless_cameras, topic closing_2 THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.229
    alternatives: {no_it_is_not_a_mirrorless_camera-at-nikon: 0.2169, no_it_is_not_a_mirrorless_camera-at-canon: 0.1808, not_really_no-at-canon: 0.1446, thanks_2-at-nikon: 0.2287}
    source: compiled
    evidence: [camera-shop-0-001192#36]
  - rule: IF customer high_iso, topic closing_2 THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 28
    probability: 0.3852
    alternatives: {not_really_no-at-sony: 0.1513, great_at_high_iso_which_makes_it_suitable-at-canon: 0.1238, no_it_is_not_great_at_high_iso-at-nikon: 0.1238, time-at-nikon: 0.2158}
    source: compiled
    evidence: [camera-shop-0-000005#8, camera-shop-0-000007#7, camera-shop-0-000053#9]
  - rule: IF customer control_manually_on_the_canon, topic closing_2 THEN say fully_manual_if_you_want-at-canon
    support: 40
    probability: 0.3831
    alternatives: {fully_manual_if_you_want-at-sony: 0.1149, thanks_2-at-nikon: 0.2922, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1572, counter-at-nikon: 0.0525}
    source: compiled
    evidence: [camera-shop-0-000025#9, camera-shop-0-000027#2, camera-shop-0-000037#7]
  - rule: IF customer dslr_camera, topic closing_2 THEN say no_it_is_not_a_dslr-at-sony
    support: 17
    probability: 0.2505
    alternatives: {not_really_no-at-sony: 0.2358, dslr_one-at-canon: 0.1621, no_it_is_not_a_dslr-at-nikon: 0.1474, counter-at-nikon: 0.2043}
    source: compiled
    evidence: [camera-shop-0-000007#31, camera-shop-0-000010#9, camera-shop-0-000052#13]
  - rule: IF customer art_filters, topic closing_2 THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 19
    probability: 0.2705
    alternatives: {full_of_artistic_modes_which_makes_it_great-at-sony: 0.2562, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1282, not_really_no-at-canon: 0.1139, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2312}
    source: compiled
    evidence: [camera-shop-0-000079#4, camera-shop-0-000130#5, camera-shop-0-000144#23]
  - rule: IF customer one, topic closing_2 THEN say expensive_side-at-canon
    support: 27
    probability: 0.3982
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.1327, no_unfortunately_this_one_is_not-at-sony: 0.118, counter-at-nikon: 0.3301, thanks_2-at-nikon: 0.0211}
    source: compiled
    evidence: [camera-shop-0-000007#30, camera-shop-0-000012#6, camera-shop-0-000022#17]
  - rule: IF customer modes_on_the_nikon, topic closing_2 THEN say one_is_full_of_preset_modes-at-nikon
    support: 57
    probability: 0.5022
    alternatives: {counter-at-nikon: 0.3972, time-at-nikon: 0.0675, thanks_2-at-nikon: 0.0213, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0119}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer come_in_different_colors, topic closing_2 THEN say available_in_lots_of_colors-at-nikon
    support: 22
    probability: 0.3258
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.1628, no_not_available_in_lots_of_colors-at-sony: 0.1184, not_really_no-at-canon: 0.0889, counter-at-nikon: 0.3041}
    source: compiled
    evidence: [camera-shop-0-000025#3, camera-shop-0-000042#7, camera-shop-0-000067#4]
  - rule: IF customer nikon_a_point_and_shoot, topic closing_2 THEN say point_and_shoot_camera-at-nikon
    support: 53
    probability: 0.4934
    alternatives: {counter-at-nikon: 0.3559, time-at-nikon: 0.1021, thanks_2-at-nikon: 0.0303, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0182}
    source: compiled
    evidence: [camera-shop-0-000007#24, camera-shop-0-000025#8, camera-shop-0-000054#5]
  - rule: IF customer modes_on_the_sony, topic closing_2 THEN say one_is_full_of_preset_modes-at-sony
    support: 47
    probability: 0.4635
    alternatives: {counter-at-nikon: 0.3874, time-at-nikon: 0.0808, thanks_2-at-nikon: 0.0439, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0244}
    source: compiled
    evidence: [camera-shop-0-000069#4, camera-shop-0-000082#7, camera-shop-0-000137#2]
  - rule: IF customer iso_on_this_canon, topic closing_2 THEN say great_at_high_iso_which_makes_it_suitable-at-canon
    support: 48
    probability: 0.492
    alternatives: {counter-at-nikon: 0.3891, time-at-nikon: 0.0488, thanks_2-at-nikon: 0.0452, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0249}
    source: compiled
    evidence: [camera-shop-0-000019#2, camera-shop-0-000039#3, camera-shop-0-000045#8]
  - rule: IF customer light, topic closing_2 THEN say no_not_very_light-at-canon
    support: 19
    probability: 0.4262
    alternatives: {not_really_no-at-canon: 0.2019, light_2-at-nikon: 0.1346, light_2-at-sony: 0.1122, time-at-nikon: 0.1251}
    source: compiled
    evidence: [camera-shop-0-000002#5, camera-shop-0-000038#9, camera-shop-0-000061#3]
  - rule: IF customer can_long_exposure_canon, topic closing_2 THEN say able_to_do_long_exposures_one-at-canon
    support: 40
    probability: 0.461
    alternatives: {counter-at-nikon: 0.3921, thanks_2-at-nikon: 0.0686, time-at-nikon: 0.0411, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0372}
    source: compiled
    evidence: [camera-shop-0-000049#8, camera-shop-0-000102#6, camera-shop-0-000117#11]
  - rule: IF customer camera_do_bulb, topic closing_2 THEN say equipped-at-canon
    support: 21
    probability: 0.3755
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1609, not_really_no-at-sony: 0.1609, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.1252, time-at-nikon: 0.1775}
    source: compiled
    evidence: [camera-shop-0-000011#4, camera-shop-0-000144#26, camera-shop-0-000177#12]
  - rule: IF customer iso_on_the_nikon, topic closing_2 THEN say no_it_is_not_great_at_high_iso-at-nikon
    support: 39
    probability: 0.3872
    alternatives: {not_really_no-at-nikon: 0.1191, counter-at-nikon: 0.2855, time-at-nikon: 0.1927, thanks_2-at-nikon: 0.0155}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer tell_me_about, topic closing_2 THEN say nikon_2-at-nikon
    support: 17
    probability: 0.4469
    alternatives: {canon_2-at-canon: 0.1578, sony_2-at-sony: 0.1315, counter-at-nikon: 0.1663, thanks_2-at-nikon: 0.0975}
    source: compiled
    evidence: [camera-shop-0-001177#10, camera-shop-0-001871#6]
  - rule: IF customer can_it_do_long_exposure, topic closing_2 THEN say able_to_do_long_exposures_one-at-sony
    support: 36
    probability: 0.4685
    alternatives: {counter-at-nikon: 0.4192, time-at-nikon: 0.064, thanks_2-at-nikon: 0.0314, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0169}
    source: compiled
    evidence: [camera-shop-0-000002#4, camera-shop-0-000005#3, camera-shop-0-000097#5]
  - rule: IF customer what_colors_come, topic closing_2 THEN say not_really_no-at-canon
    support: 17
    probability: 0.3108
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.2926, no_not_available_in_lots_of_colors-at-sony: 0.128, time-at-nikon: 0.1735, thanks_2-at-nikon: 0.0951}
    source: compiled
    evidence: [camera-shop-0-000010#11, camera-shop-0-000027#4, camera-shop-0-000094#13]
  - rule: IF customer what_colors_does_this_come, topic closing_2 THEN say no_not_available_in_lots_of_colors-at-sony
    support: 13
    probability: 0.2372
    alternatives: {not_really_no-at-sony: 0.2372, available_in_lots_of_colors-at-nikon: 0.1643, counter-at-nikon: 0.1888, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1724}
    source: compiled
    evidence: [camera-shop-0-000048#6, camera-shop-0-000088#15, camera-shop-0-000105#14]
  - rule: IF customer come_in_pink_2, topic closing_2 THEN say no_it_is_not_available_in_pink-at-sony
    support: 11
    probability: 0.3235
    alternatives: {not_really_no-at-canon: 0.1765, not_really_no-at-sony: 0.1471, available_in_pink-at-nikon: 0.1176, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1986}
    source: compiled
    evidence: [camera-shop-0-000013#6, camera-shop-0-000173#3, camera-shop-0-000195#3]
  - rule: IF customer weigh_a_lot, topic closing_2 THEN say quite_heavy-at-canon
    support: 19
    probability: 0.4227
    alternatives: {not_really_no-at-sony: 0.178, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.1557, no_it_is_not_quite_heavy-at-sony: 0.089, time-at-nikon: 0.1545}
    source: compiled
    evidence: [camera-shop-0-000004#7, camera-shop-0-000007#6, camera-shop-0-000014#8]
  - rule: IF customer one_of_those_mirrorless_cameras, topic closing_2 THEN say mirrorless_camera-at-sony
    support: 17
    probability: 0.3524
    alternatives: {not_really_no-at-nikon: 0.2281, no_it_is_not_a_mirrorless_camera-at-nikon: 0.1037, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2062, counter-at-nikon: 0.1097}
    source: compiled
    evidence: [camera-shop-0-000006#10, camera-shop-0-000009#8, camera-shop-0-000022#12]
  - rule: IF customer nikon_retouching, topic closing_2 THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 37
    probability: 0.4887
    alternatives: {counter-at-nikon: 0.3597, time-at-nikon: 0.0632, thanks_2-at-nikon: 0.0574, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.031}
    source: compiled
    evidence: [camera-shop-0-000056#7, camera-shop-0-000197#12, camera-shop-0-000199#4]
  - rule: IF customer how_autofocus_on_the_nikon, topic closing_2 THEN say equipped_with_many_autofocus_points-at-nikon
    support: 40
    probability: 0.4899
    alternatives: {counter-at-nikon: 0.3746, time-at-nikon: 0.0556, thanks_2-at-nikon: 0.0517, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0283}
    source: compiled
    evidence: [camera-shop-0-000000#4, camera-shop-0-000115#4, camera-shop-0-000118#3]
  - rule: IF customer tell_me_about_2, topic closing_2 THEN say sony_2-at-sony
    support: 15
    probability: 0.402
    alternatives: {canon_2-at-canon: 0.1876, nikon_2-at-nikon: 0.1608, time-at-nikon: 0.2356, thanks_2-at-nikon: 0.0141}
    source: compiled
    evidence: [camera-shop-0-000067#3, camera-shop-0-000080#7, camera-shop-0-000148#4]
  - rule: IF customer art_filters_on_the_canon, topic closing_2 THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 30
    probability: 0.4302
    alternatives: {not_really_no-at-canon: 0.0861, counter-at-nikon: 0.3572, time-at-nikon: 0.0787, thanks_2-at-nikon: 0.0478}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer nikon, topic closing_2 THEN say quite_cheap-at-nikon
    support: 26
    probability: 0.5043
    alternatives: {thanks_2-at-nikon: 0.2973, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1602, counter-at-nikon: 0.0339, time-at-nikon: 0.0043}
    source: compiled
    evidence: [camera-shop-0-000081#3, camera-shop-0-000136#3, camera-shop-0-000158#4]
  - rule: IF customer version_or_shoot_afternoon, topic closing_2 THEN say how_can_i_help-at-middle
    support: 15
    probability: 0.396
    alternatives: {anything_else-at-sony: 0.0792, help-at-middle: 0.0792, thanks_2-at-nikon: 0.2316, time-at-nikon: 0.214}
    source: compiled
    evidence: [camera-shop-0-000075#8, camera-shop-0-000133#13, camera-shop-0-000159#1]
  - rule: IF customer full_frame_canon, topic closing_2 THEN say full_frame_camera-at-canon
    support: 32
    probability: 0.5025
    alternatives: {counter-at-nikon: 0.2378, thanks_2-at-nikon: 0.1524, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0833, time-at-nikon: 0.0239}
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer sony, topic closing_2 THEN say quite_cheap-at-sony
    support: 32
    probability: 0.5071
    alternatives: {thanks_2-at-nikon: 0.1791, counter-at-nikon: 0.1687, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0967, time-at-nikon: 0.0485}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_point_and_shoot, topic closing_2 THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 25
    probability: 0.3734
    alternatives: {not_really_no-at-canon: 0.1493, counter-at-nikon: 0.3114, time-at-nikon: 0.0972, thanks_2-at-nikon: 0.0687}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer white_version, topic closing_2 THEN say available_in_white-at-sony
    support: 6
    probability: 0.3218
    alternatives: {no_not_available_in_white-at-canon: 0.2145, not_really_no-at-canon: 0.2145, no_not_available_in_white-at-nikon: 0.1073, time-at-nikon: 0.1419}
    source: compiled
    evidence: [camera-shop-0-000076#8, camera-shop-0-000342#12, camera-shop-0-000362#14]
  - rule: IF customer bulb_mode, topic closing_2 THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.2857
    alternatives: {not_really_no-at-sony: 0.2143, equipped-at-canon: 0.1786, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1786, time-at-nikon: 0.1008}
    source: compiled
    evidence: [camera-shop-0-000027#3, camera-shop-0-000086#26, camera-shop-0-000105#10]
  - rule: IF customer heavy_is_the_nikon, topic closing_2 THEN say light_2-at-nikon
    support: 25
    probability: 0.5013
    alternatives: {counter-at-nikon: 0.4154, time-at-nikon: 0.0475, thanks_2-at-nikon: 0.0195, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0163}
    source: compiled
    evidence: [camera-shop-0-000005#12, camera-shop-0-000117#5, camera-shop-0-000147#9]
  - rule: IF customer how_autofocus_sony, topic closing_2 THEN say equipped_with_many_autofocus_points-at-sony
    support: 28
    probability: 0.5016
    alternatives: {counter-at-nikon: 0.2602, thanks_2-at-nikon: 0.1403, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0759, time-at-nikon: 0.0221}
    source: compiled
    evidence: [camera-shop-0-000040#7, camera-shop-0-000047#3, camera-shop-0-000108#10]
  - rule: IF customer alpha, topic closing_2 THEN say full_of_artistic_modes_which_makes_it_great-at-sony
    support: 26
    probability: 0.4531
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.0523, thanks_2-at-nikon: 0.307, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1652, counter-at-nikon: 0.0224}
    source: compiled
    evidence: [camera-shop-0-000016#9, camera-shop-0-000086#14, camera-shop-0-000164#7]
  - rule: IF customer thank_2, topic closing_2 THEN say thanks_2-at-nikon
    support: 15
    probability: 0.6237
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3355, counter-at-nikon: 0.0364, time-at-nikon: 0.0043}
    source: compiled
    evidence: [camera-shop-0-000177#22, camera-shop-0-001212#15, camera-shop-0-001331#9]
  - rule: IF customer sony_light, topic closing_2 THEN say light_2-at-sony
    support: 24
    probability: 0.4817
    alternatives: {time-at-nikon: 0.2624, thanks_2-at-nikon: 0.1411, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0766, counter-at-nikon: 0.0383}
    source: compiled
    evidence: [camera-shop-0-000425#8]
  - rule: IF customer bulb, topic closing_2 THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 12
    probability: 0.4357
    alternatives: {equipped-at-canon: 0.2541, not_really_no-at-sony: 0.1089, time-at-nikon: 0.1619, thanks_2-at-nikon: 0.0394}
    source: compiled
    evidence: [camera-shop-0-000244#9, camera-shop-0-000245#5, camera-shop-0-000320#8]
  - rule: IF customer can_i_get, topic closing_2 THEN say available-at-sony
    support: 5
    probability: 0.2273
    alternatives: {available_in_red-at-nikon: 0.2273, available-at-canon: 0.1818, available-at-nikon: 0.1364, thanks_2-at-nikon: 0.147}
    source: compiled
    evidence: [camera-shop-0-000002#6, camera-shop-0-000138#8, camera-shop-0-000194#13]
  - rule: IF customer much, topic closing_2 THEN say thanks_2-at-nikon
    support: 27
    probability: 0.6415
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3451, counter-at-nikon: 0.001, time-at-nikon: 0.0004}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000166#12, camera-shop-0-000225#21]
  - rule: IF customer modes_canon, topic closing_2 THEN say one_is_full_of_preset_modes-at-sony
    support: 10
    probability: 0.4203
    alternatives: {not_really_no-at-canon: 0.2522, one_is_full_of_preset_modes-at-nikon: 0.2102, time-at-nikon: 0.0969, thanks_2-at-nikon: 0.0204}
    source: compiled
    evidence: [camera-shop-0-000105#12, camera-shop-0-000130#13, camera-shop-0-000144#8]
  - rule: IF customer can_that_one_do_long_exposure, topic closing_2 THEN say able_to_do_long_exposures_one-at-sony
    support: 12
    probability: 0.4449
    alternatives: {able_to_do_long_exposures_one-at-canon: 0.2595, thanks_2-at-nikon: 0.1636, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0874, time-at-nikon: 0.0446}
    source: compiled
    evidence: [camera-shop-0-000026#4, camera-shop-0-000054#6, camera-shop-0-000062#20]
  - rule: IF customer dslr, topic closing_2 THEN say dslr_one-at-canon
    support: 11
    probability: 0.4391
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.1597, no_it_is_not_a_dslr-at-nikon: 0.0799, not_really_no-at-sony: 0.0799, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2415}
    source: compiled
    evidence: [camera-shop-0-000062#13, camera-shop-0-000083#5, camera-shop-0-000101#5]
  - rule: IF customer come_in_pink_3, topic closing_2 THEN say available_in_pink-at-nikon
    support: 9
    probability: 0.3135
    alternatives: {no_it_is_not_available_in_pink-at-canon: 0.2787, not_really_no-at-canon: 0.1045, not_really_no-at-sony: 0.1045, time-at-nikon: 0.1989}
    source: compiled
    evidence: [camera-shop-0-000045#10, camera-shop-0-000184#17, camera-shop-0-000309#8]
  - rule: IF customer canon, topic closing_2 THEN say expensive_side-at-canon
    support: 18
    probability: 0.4705
    alternatives: {quite_heavy-at-canon: 0.0523, counter-at-nikon: 0.3684, thanks_2-at-nikon: 0.0621, time-at-nikon: 0.0467}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000094#10, camera-shop-0-000098#6]
  - rule: IF customer canon_modes, topic closing_2 THEN say no_not_full_of_preset_modes-at-canon
    support: 15
    probability: 0.3828
    alternatives: {not_really_no-at-canon: 0.1276, counter-at-nikon: 0.2738, thanks_2-at-nikon: 0.1186, time-at-nikon: 0.0971}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer can_the_canon_eos_do_beauty_retouching, topic closing_2 THEN say no_not_equipped_with_glamour_retouch_effects-at-canon
    support: 17
    probability: 0.3834
    alternatives: {not_really_no-at-canon: 0.1354, counter-at-nikon: 0.3473, time-at-nikon: 0.0759, thanks_2-at-nikon: 0.058}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer black, topic closing_2 THEN say available-at-sony
    support: 15
    probability: 0.3781
    alternatives: {available-at-canon: 0.0756, available-at-nikon: 0.0756, counter-at-nikon: 0.2884, time-at-nikon: 0.1822}
    source: compiled
    evidence: [camera-shop-0-000005#11, camera-shop-0-000031#10, camera-shop-0-000066#7]
  - rule: IF customer canon_a_dslr, topic closing_2 THEN say dslr_one-at-canon
    support: 23
    probability: 0.5021
    alternatives: {counter-at-nikon: 0.2806, time-at-nikon: 0.1864, thanks_2-at-nikon: 0.0183, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0125}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer sony_full_manual_control, topic closing_2 THEN say fully_manual_if_you_want-at-sony
    support: 22
    probability: 0.502
    alternatives: {counter-at-nikon: 0.3913, time-at-nikon: 0.0691, thanks_2-at-nikon: 0.0243, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0133}
    source: compiled
    evidence: [camera-shop-0-000051#5, camera-shop-0-000052#20, camera-shop-0-000460#3]
  - rule: IF customer much_2, topic closing_2 THEN say thanks_2-at-nikon
    support: 11
    probability: 0.6277
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3376, time-at-nikon: 0.0247, counter-at-nikon: 0.01}
    source: compiled
    evidence: [camera-shop-0-000044#10, camera-shop-0-000251#13, camera-shop-0-000366#9]
  - rule: IF customer thank_3, topic closing_2 THEN say thanks_2-at-nikon
    support: 20
    probability: 0.6306
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3392, counter-at-nikon: 0.0276, time-at-nikon: 0.0027}
    source: compiled
    evidence: [camera-shop-0-000031#12, camera-shop-0-000057#10, camera-shop-0-000504#7]
  - rule: IF customer subject, topic closing_2 THEN say anything_else-at-nikon
    support: 2
    probability: 0.2544
    alternatives: {how_can_i_help-at-middle: 0.2544, let-at-middle: 0.2544, thanks_2-at-nikon: 0.1534, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0833}
    source: compiled
    evidence: [camera-shop-0-000040#3, camera-shop-0-000160#6, camera-shop-0-000176#4]
  - rule: IF customer sony_mirrorless, topic closing_2 THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.503
    alternatives: {counter-at-nikon: 0.2812, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1004, thanks_2-at-nikon: 0.0668, time-at-nikon: 0.0486}
    source: compiled
    evidence: [camera-shop-0-000044#6, camera-shop-0-000190#12, camera-shop-0-000221#17]
  - rule: IF customer nikon_come_colors, topic closing_2 THEN say available_in_lots_of_colors-at-nikon
    support: 19
    probability: 0.5013
    alternatives: {time-at-nikon: 0.2968, counter-at-nikon: 0.1837, thanks_2-at-nikon: 0.0112, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.007}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer how_easy, topic closing_2 THEN say light_2-at-sony
    support: 6
    probability: 0.375
    alternatives: {full_frame_camera-at-canon: 0.125, how_can_i_help-at-middle: 0.125, no_not_very_light-at-canon: 0.125, thanks_2-at-nikon: 0.0695}
    source: compiled
    evidence: [camera-shop-0-000247#11, camera-shop-0-000535#1, camera-shop-0-000564#4]
  - rule: IF customer want_to_buy_the_eos, topic closing_2 THEN say counter-at-nikon
    support: 13
    probability: 0.9155
    alternatives: {time-at-nikon: 0.0783, thanks_2-at-nikon: 0.0043, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.002}
    source: compiled
    evidence: [camera-shop-0-000724#12, camera-shop-0-000977#7, camera-shop-0-001719#10]
  - rule: IF customer one_dslr, topic closing_2 THEN say no_it_is_not_a_dslr-at-nikon
    support: 5
    probability: 0.2918
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.1751, not_really_no-at-sony: 0.1751, not_really_no-at-nikon: 0.1167, time-at-nikon: 0.2412}
    source: compiled
    evidence: [camera-shop-0-000052#8, camera-shop-0-000197#4, camera-shop-0-000221#20]
  - rule: IF customer coolpix_a_dslr, topic closing_2 THEN say no_it_is_not_a_dslr-at-nikon
    support: 13
    probability: 0.4411
    alternatives: {not_really_no-at-nikon: 0.0678, counter-at-nikon: 0.4054, time-at-nikon: 0.0647, thanks_2-at-nikon: 0.021}
    source: compiled
    evidence: [camera-shop-0-000057#8, camera-shop-0-000320#4, camera-shop-0-000425#6]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want, topic closing_2 THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 8
    probability: 0.2759
    alternatives: {canon_fully_manual_if_you_want-at-canon: 0.2414, counter-at-nikon: 0.2473, thanks_2-at-nikon: 0.1523, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.083}
    source: compiled
    evidence: [camera-shop-0-000007#27, camera-shop-0-000060#6, camera-shop-0-000238#20]
  - rule: IF customer able_to_do_long_exposures, topic closing_2 THEN say want_the_canon_it_is_able-at-canon
    support: 5
    probability: 0.3094
    alternatives: {want_the_canon_it_is_able-at-sony: 0.3094, able_to_do_long_exposures_one-at-sony: 0.1857, time-at-nikon: 0.1115, thanks_2-at-nikon: 0.084}
    source: compiled
    evidence: [camera-shop-0-000004#6, camera-shop-0-000147#7, camera-shop-0-000187#13]
  - rule: IF customer come_in_silver_camera, topic closing_2 THEN say available_silver-at-nikon
    support: 7
    probability: 0.3707
    alternatives: {no_not_available_in_silver-at-canon: 0.2648, available_silver-at-sony: 0.1059, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2495, counter-at-nikon: 0.0091}
    source: compiled
    evidence: [camera-shop-0-000049#19, camera-shop-0-000526#24, camera-shop-0-000556#7]
  - rule: IF customer art_filters_on_the_nikon, topic closing_2 THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 9
    probability: 0.6224
    alternatives: {not_really_no-at-nikon: 0.2075, time-at-nikon: 0.1086, thanks_2-at-nikon: 0.038, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0235}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer control_manually_coolpix, topic closing_2 THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 10
    probability: 0.4525
    alternatives: {not_really_no-at-nikon: 0.0905, counter-at-nikon: 0.1561, time-at-nikon: 0.1528, thanks_2-at-nikon: 0.148}
    source: compiled
    evidence: [camera-shop-0-000246#4, camera-shop-0-000464#3, camera-shop-0-000504#5]
  - rule: IF customer can_i_get_black, topic closing_2 THEN say available-at-nikon
    support: 12
    probability: 0.501
    alternatives: {counter-at-nikon: 0.325, time-at-nikon: 0.1261, thanks_2-at-nikon: 0.031, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0169}
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer something_available_in_black_instead, topic closing_2 THEN say sony_it_is_available_in_white-at-sony
    support: 10
    probability: 0.5079
    alternatives: {thanks_2-at-nikon: 0.1984, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1101, counter-at-nikon: 0.106, time-at-nikon: 0.0776}
    source: compiled
    evidence: [camera-shop-0-000025#4, camera-shop-0-000081#4, camera-shop-0-000223#4]
  - rule: IF customer something_equipped_with_many_autofocus_points, topic closing_2 THEN say equipped_with_many_autofocus_points_sony-at-sony
    support: 5
    probability: 0.3716
    alternatives: {want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon: 0.2229, equipped_with_many_autofocus_points_sony-at-nikon: 0.1486, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2558, counter-at-nikon: 0.001}
    source: compiled
    evidence: [camera-shop-0-000491#4, camera-shop-0-000510#6, camera-shop-0-001183#3]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic closing_2 THEN say no_it_is_not_a_mirrorless_camera-at-canon
    support: 7
    probability: 0.3782
    alternatives: {not_really_no-at-canon: 0.1621, counter-at-nikon: 0.2871, thanks_2-at-nikon: 0.0979, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0747}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer point_and_shoot_sony, topic closing_2 THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 10
    probability: 0.4237
    alternatives: {not_really_no-at-sony: 0.0848, counter-at-nikon: 0.3493, time-at-nikon: 0.1226, thanks_2-at-nikon: 0.0196}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000605#10, camera-shop-0-000866#7]
  - rule: IF customer nikon_mirrorless, topic closing_2 THEN say no_it_is_not_a_mirrorless_camera-at-nikon
    support: 10
    probability: 0.5673
    alternatives: {not_really_no-at-nikon: 0.2269, time-at-nikon: 0.0782, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0697, thanks_2-at-nikon: 0.0578}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer something_great_at_high_iso_instead, topic closing_2 THEN say canon_is_the_one_that_is_great_at_high_iso-at-canon
    support: 6
    probability: 0.3459
    alternatives: {great_at_high_iso_which_makes_it_suitable-at-canon: 0.1729, counter-at-nikon: 0.3258, time-at-nikon: 0.0986, thanks_2-at-nikon: 0.0569}
    source: compiled
    evidence: [camera-shop-0-000452#3, camera-shop-0-000455#4, camera-shop-0-000519#21]
  - rule: IF customer shot_photos_canon, topic closing_2 THEN say thanks_2-at-nikon
    support: 3
    probability: 0.6294
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3386, counter-at-nikon: 0.0175, time-at-nikon: 0.0145}
    source: compiled
    evidence: [camera-shop-0-000498#15, camera-shop-0-001719#11]
  - rule: IF customer tell_he_about, topic closing_2 THEN say sony_2-at-sony
    support: 5
    probability: 0.2811
    alternatives: {nikon_2-at-nikon: 0.2248, time-at-nikon: 0.2494, counter-at-nikon: 0.227, thanks_2-at-nikon: 0.0177}
    source: compiled
    evidence: [camera-shop-0-000569#3, camera-shop-0-000595#3, camera-shop-0-000657#4]
  - rule: IF customer one_expensive_side, topic closing_2 THEN say expensive_side-at-canon
    support: 5
    probability: 0.3682
    alternatives: {want_the_canon_it_is_on_the_expensive_side-at-canon: 0.3682, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2491, counter-at-nikon: 0.0126, time-at-nikon: 0.002}
    source: compiled
    evidence: [camera-shop-0-001402#11]
  - rule: IF customer heavy, topic closing_2 THEN say quite_heavy-at-canon
    support: 5
    probability: 0.5838
    alternatives: {no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.2335, time-at-nikon: 0.1193, thanks_2-at-nikon: 0.0354, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0281}
    source: compiled
    evidence: [camera-shop-0-000170#7, camera-shop-0-000258#7, camera-shop-0-000680#12]
  - rule: IF customer how_heavy_is_the_canon, topic closing_2 THEN say no_not_very_light-at-canon
    support: 6
    probability: 0.388
    alternatives: {not_really_no-at-canon: 0.1293, counter-at-nikon: 0.3611, time-at-nikon: 0.072, thanks_2-at-nikon: 0.0496}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer later_exposure, topic closing_2 THEN say how_can_i_help-at-middle
    support: 3
    probability: 0.5022
    alternatives: {thanks_2-at-nikon: 0.1947, time-at-nikon: 0.1792, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1051, counter-at-nikon: 0.0187}
    source: compiled
    evidence: [camera-shop-0-000924#15]
  - rule: IF customer purple_nikon, topic closing_2 THEN say available_in_purple-at-nikon
    support: 8
    probability: 0.5015
    alternatives: {counter-at-nikon: 0.2891, time-at-nikon: 0.1583, thanks_2-at-nikon: 0.0327, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0184}
    source: compiled
    evidence: [camera-shop-0-000007#41, camera-shop-0-000026#13, camera-shop-0-000112#3]
  - rule: IF customer canon_have_bulb, topic closing_2 THEN say equipped-at-canon
    support: 10
    probability: 0.5029
    alternatives: {counter-at-nikon: 0.3287, time-at-nikon: 0.1166, thanks_2-at-nikon: 0.0333, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0185}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer thank_i_ll_buy, topic closing_2 THEN say counter-at-nikon
    support: 9
    probability: 0.9195
    alternatives: {time-at-nikon: 0.0777, thanks_2-at-nikon: 0.002, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0008}
    source: compiled
    evidence: [camera-shop-0-001680#11, camera-shop-0-001735#10]
  - rule: IF customer sony_come_in_white, topic closing_2 THEN say available_in_white-at-sony
    support: 9
    probability: 0.5075
    alternatives: {counter-at-nikon: 0.2885, time-at-nikon: 0.1847, thanks_2-at-nikon: 0.0122, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0072}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000088#8, camera-shop-0-000146#3]
  - rule: IF customer nikon_bulb, topic closing_2 THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.5027
    alternatives: {time-at-nikon: 0.1556, thanks_2-at-nikon: 0.1509, counter-at-nikon: 0.1089, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0818}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer thank_which, topic closing_2 THEN say thanks_2-at-nikon
    support: 10
    probability: 0.6416
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3451, counter-at-nikon: 0.001, time-at-nikon: 0.0004}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer thank_about, topic closing_2 THEN say thanks_2-at-nikon
    support: 4
    probability: 0.436
    alternatives: {time-at-nikon: 0.3031, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2352, counter-at-nikon: 0.0257}
    source: compiled
    evidence: [camera-shop-0-000070#8, camera-shop-0-000303#9, camera-shop-0-000513#13]
  - rule: IF customer one_that_is_more_full_modes, topic closing_2 THEN say sony_full_modes-at-sony
    support: 6
    probability: 0.5127
    alternatives: {thanks_2-at-nikon: 0.2796, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1521, counter-at-nikon: 0.0282, time-at-nikon: 0.0273}
    source: compiled
    evidence: [camera-shop-0-000194#12, camera-shop-0-000448#10, camera-shop-0-000581#18]
  - rule: IF customer one_come_in_black, topic closing_2 THEN say available-at-canon
    support: 6
    probability: 0.38
    alternatives: {available-at-nikon: 0.1267, counter-at-nikon: 0.3255, time-at-nikon: 0.1477, thanks_2-at-nikon: 0.02}
    source: compiled
    evidence: [camera-shop-0-000296#7, camera-shop-0-000581#10, camera-shop-0-000625#10]
  - rule: IF customer sony_have_a_full_frame_sensor, topic closing_2 THEN say no_not_a_full_frame_camera-at-sony
    support: 7
    probability: 0.3976
    alternatives: {not_really_no-at-sony: 0.1136, counter-at-nikon: 0.3734, time-at-nikon: 0.0891, thanks_2-at-nikon: 0.0264}
    source: compiled
    evidence: [camera-shop-0-000428#5, camera-shop-0-000546#3, camera-shop-0-000712#11]
  - rule: IF customer white_version_of_the_nikon, topic closing_2 THEN say no_not_available_in_white-at-nikon
    support: 5
    probability: 0.3652
    alternatives: {not_really_no-at-nikon: 0.1461, counter-at-nikon: 0.3563, time-at-nikon: 0.1073, thanks_2-at-nikon: 0.0251}
    source: compiled
    evidence: [camera-shop-0-000369#7, camera-shop-0-000651#5, camera-shop-0-000722#8]
  - rule: IF customer coolpix_come, topic closing_2 THEN say available_in_pink-at-nikon
    support: 8
    probability: 0.5865
    alternatives: {counter-at-nikon: 0.2131, time-at-nikon: 0.1862, thanks_2-at-nikon: 0.0089, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0053}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer can_i_get_black_2, topic closing_2 THEN say available-at-canon
    support: 5
    probability: 0.5011
    alternatives: {counter-at-nikon: 0.3521, time-at-nikon: 0.1241, thanks_2-at-nikon: 0.0146, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.008}
    source: compiled
    evidence: [camera-shop-0-000251#2, camera-shop-0-001209#22, camera-shop-0-001348#25]
  - rule: IF customer sony_black, topic closing_2 THEN say available-at-sony
    support: 7
    probability: 0.5015
    alternatives: {counter-at-nikon: 0.2633, time-at-nikon: 0.1887, thanks_2-at-nikon: 0.03, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0166}
    source: compiled
    evidence: [camera-shop-0-000086#19, camera-shop-0-000134#2, camera-shop-0-000194#21]
  - rule: IF customer if, topic closing_2 THEN say how_can_i_help-at-middle
    support: 3
    probability: 0.5034
    alternatives: {thanks_2-at-nikon: 0.3188, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1716, counter-at-nikon: 0.004, time-at-nikon: 0.0022}
    source: compiled
    evidence: [camera-shop-0-000357#1, camera-shop-0-000462#5, camera-shop-0-000466#3]
  - rule: IF customer you, topic closing_2 THEN say thanks_2-at-nikon
    support: 3
    probability: 0.6416
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3451, counter-at-nikon: 0.0027, time-at-nikon: 0.0013}
    source: compiled
    evidence: [camera-shop-0-001461#7, camera-shop-0-001847#10]
  - rule: IF customer canon_weigh_a_lot, topic closing_2 THEN say quite_heavy-at-canon
    support: 7
    probability: 0.5025
    alternatives: {counter-at-nikon: 0.3662, time-at-nikon: 0.0848, thanks_2-at-nikon: 0.0234, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.023}
    source: compiled
    evidence: [camera-shop-0-000789#6, camera-shop-0-000831#5, camera-shop-0-000920#9]
  - rule: IF customer say_, topic closing_2 THEN say anything_else-at-nikon
    support: 2
    probability: 0.2458
    alternatives: {canon_2-at-canon: 0.2458, how_can_i_help-at-middle: 0.2458, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2409, counter-at-nikon: 0.0215}
    source: compiled
    evidence: [camera-shop-0-001887#6]
  - rule: IF customer everything, topic closing_2 THEN say thanks_2-at-nikon
    support: 2
    probability: 0.4896
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2637, time-at-nikon: 0.2252, counter-at-nikon: 0.0215}
    source: compiled
    evidence: [camera-shop-0-001192#38]
  - rule: IF customer thanks, topic closing_2 THEN say thanks_2-at-nikon
    support: 3
    probability: 0.6413
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3453, time-at-nikon: 0.0036, counter-at-nikon: 0.0016}
    source: compiled
    evidence: [camera-shop-0-000580#15]
  - rule: IF customer i_2, topic closing_2 THEN say anything_else-at-nikon
    support: 2
    probability: 0.5022
    alternatives: {time-at-nikon: 0.1805, thanks_2-at-nikon: 0.1543, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0834, counter-at-nikon: 0.0796}
    source: compiled
    evidence: [camera-shop-0-000232#4, camera-shop-0-000526#13, camera-shop-0-001324#21]
  - rule: IF customer one_come_in_fine, topic closing_2 THEN say available_in_pink-at-nikon
    support: 2
    probability: 0.5332
    alternatives: {time-at-nikon: 0.2293, counter-at-nikon: 0.203, thanks_2-at-nikon: 0.0221, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0124}
    source: compiled
    evidence: [camera-shop-0-000226#4, camera-shop-0-000605#8, camera-shop-0-001426#4]
  - rule: IF customer one_come_in_purple, topic closing_2 THEN say no_it_is_not_available-at-sony
    support: 2
    probability: 0.3657
    alternatives: {not_really_no-at-sony: 0.3657, time-at-nikon: 0.2243, thanks_2-at-nikon: 0.0278, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0164}
    source: compiled
    evidence: [camera-shop-0-000394#11, camera-shop-0-000754#12, camera-shop-0-001102#14]
  - rule: IF customer uh, topic closing_2 THEN say anything_else-at-sony
    support: 3
    probability: 0.5033
    alternatives: {thanks_2-at-nikon: 0.3188, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1714, counter-at-nikon: 0.0046, time-at-nikon: 0.0019}
    source: compiled
    evidence: [camera-shop-0-000307#9]
  - rule: IF customer ll_think_over, topic closing_2 THEN say time-at-nikon
    support: 5
    probability: 0.9221
    alternatives: {counter-at-nikon: 0.0753, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.002, thanks_2-at-nikon: 0.0006}
    source: compiled
    evidence: [camera-shop-0-000028#17, camera-shop-0-000414#14, camera-shop-0-000588#13]
  - rule: IF silence, topic closing_2 THEN say wait-at-counter
    support: 4387
    probability: 0.6737
    alternatives: {time-at-nikon: 0.0035, thanks_2-at-nikon: 0.0029, counter-at-nikon: 0.0025, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0016}
    source: compiled
    evidence: [camera-shop-0-000002#12, camera-shop-0-000003#6, camera-shop-0-000005#17]
  - rule: IF unknown, topic closing_2 THEN say thanks_2-at-nikon
    support: 137
    probability: 0.3483
    alternatives: {time-at-nikon: 0.2714, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1879, counter-at-nikon: 0.1845}
    source: compiled
    evidence: [camera-shop-0-000007#42, camera-shop-0-000054#10, camera-shop-0-000071#9]
  # topic opening_2
  - rule: IF customer family_pictures, topic opening_2 THEN say let-at-counter
    support: 831
    probability: 0.9333
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.0667}
    source: compiled
    evidence: [camera-shop-0-000007#4, camera-shop-0-000009#5, camera-shop-0-000016#6]
  - rule: IF customer camera, topic opening_2 THEN say nikon_the_sony_and_the_canon-at-counter
    support: 472
    probability: 0.9401
    alternatives: {let-at-counter: 0.0599}
    source: compiled
    evidence: [camera-shop-0-000025#1, camera-shop-0-000036#1, camera-shop-0-000050#5]
  - rule: IF customer good_afternoon, topic opening_2 THEN say how_can_i_help-at-middle
    support: 407
    probability: 0.4783
    alternatives: {let-at-counter: 0.411, nikon_the_sony_and_the_canon-at-counter: 0.1108}
    source: compiled
    evidence: [camera-shop-0-000002#1, camera-shop-0-000009#1, camera-shop-0-000016#1]
  - rule: IF customer hi, topic opening_2 THEN say how_can_i_help-at-middle
    support: 407
    probability: 0.4863
    alternatives: {let-at-counter: 0.4428, nikon_the_sony_and_the_canon-at-counter: 0.0709}
    source: compiled
    evidence: [camera-shop-0-000000#1, camera-shop-0-000001#1, camera-shop-0-000003#1]
  - rule: IF customer thank_much_or_excuse_or_help, topic opening_2 THEN say let-at-counter
    support: 34
    probability: 0.7206
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.2794}
    source: compiled
    evidence: [camera-shop-0-000155#3, camera-shop-0-000291#1, camera-shop-0-000309#6]
  - rule: IF customer about, topic opening_2 THEN say canon_2-at-canon
    support: 287
    probability: 0.4682
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.4622, let-at-counter: 0.0696}
    source: compiled
    evidence: [camera-shop-0-000504#2]
  - rule: IF customer about_the_nikon, topic opening_2 THEN say nikon_2-at-nikon
    support: 280
    probability: 0.4628
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.4208, let-at-counter: 0.1164}
    source: compiled
    evidence: [camera-shop-0-000003#3, camera-shop-0-000006#4, camera-shop-0-000017#1]
  - rule: IF customer about_the_sony, topic opening_2 THEN say sony_2-at-sony
    support: 249
    probability: 0.4681
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.4411, let-at-counter: 0.0909}
    source: compiled
    evidence: [camera-shop-0-000001#6, camera-shop-0-000004#8, camera-shop-0-000008#4]
  - rule: IF customer hi_2, topic opening_2 THEN say how_can_i_help-at-middle
    support: 218
    probability: 0.4629
    alternatives: {let-at-counter: 0.3653, nikon_the_sony_and_the_canon-at-counter: 0.1718}
    source: compiled
    evidence: [camera-shop-0-000010#1, camera-shop-0-000013#1, camera-shop-0-000014#1]
  - rule: IF customer iso, topic opening_2 THEN say great_at_high_iso_which_makes_it_suitable-at-canon
    support: 63
    probability: 0.3114
    alternatives: {no_it_is_not_great_at_high_iso-at-sony: 0.1928, no_it_is_not_great_at_high_iso-at-nikon: 0.1483, not_really_no-at-sony: 0.1285, let-at-counter: 0.219}
    source: compiled
    evidence: [camera-shop-0-001207#2]
  - rule: IF customer ll, topic opening_2 THEN say counter-at-nikon
    support: 161
    probability: 0.8994
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.0485}
    source: compiled
    evidence: [camera-shop-0-000002#10, camera-shop-0-000021#12, camera-shop-0-000026#15]
  - rule: IF customer ll_canon, topic opening_2 THEN say counter-at-canon
    support: 141
    probability: 0.8868
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.0605}
    source: compiled
    evidence: [camera-shop-0-000008#9, camera-shop-0-000009#12, camera-shop-0-000034#4]
  - rule: IF customer look, topic opening_2 THEN say let_me_know-at-middle
    support: 105
    probability: 0.3805
    alternatives: {let_me_know-at-counter: 0.0833, nikon_the_sony_and_the_canon-at-counter: 0.3326, let-at-counter: 0.2037}
    source: compiled
    evidence: [camera-shop-0-001916#1]
  - rule: IF customer buy, topic opening_2 THEN say counter-at-sony
    support: 128
    probability: 0.9143
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.0503}
    source: compiled
    evidence: [camera-shop-0-000006#11, camera-shop-0-000016#26, camera-shop-0-000051#9]
  - rule: IF customer no_idea_yet_or_not_sure, topic opening_2 THEN say let-at-counter
    support: 51
    probability: 0.886
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.114}
    source: compiled
    evidence: [camera-shop-0-000067#2, camera-shop-0-000400#2, camera-shop-0-000545#2]
  - rule: IF customer retouch_effects, topic opening_2 THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 46
    probability: 0.312
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-sony: 0.1899, no_not_equipped_with_glamour_retouch_effects-at-canon: 0.1628, not_really_no-at-canon: 0.0882, let-at-counter: 0.247}
    source: compiled
    evidence: [camera-shop-0-000007#22, camera-shop-0-000007#29, camera-shop-0-000010#6]
  - rule: IF customer camera_or_one, topic opening_2 THEN say not_really_no-at-nikon
    support: 44
    probability: 0.4272
    alternatives: {let-at-counter: 0.2855}
    source: compiled
    evidence: [camera-shop-0-000028#16, camera-shop-0-000048#5, camera-shop-0-000076#7]
  - rule: IF customer camera_in_black, topic opening_2 THEN say available-at-canon
    support: 34
    probability: 0.2959
    alternatives: {available-at-nikon: 0.2611, available-at-sony: 0.1654, let-at-counter: 0.2776}
    source: compiled
    evidence: [camera-shop-0-000007#12, camera-shop-0-000022#11, camera-shop-0-000022#16]
  - rule: IF customer full_frame, topic opening_2 THEN say full_frame_camera-at-canon
    support: 39
    probability: 0.3656
    alternatives: {no_not_a_full_frame_camera-at-nikon: 0.1688, no_not_a_full_frame_camera-at-sony: 0.1594, not_really_no-at-nikon: 0.1219, let-at-counter: 0.1844}
    source: compiled
    evidence: [camera-shop-0-000007#38, camera-shop-0-000039#6, camera-shop-0-000086#4]
  - rule: IF customer full_frame_sensor, topic opening_2 THEN say no_not_a_full_frame_camera-at-sony
    support: 29
    probability: 0.2941
    alternatives: {no_not_a_full_frame_camera-at-nikon: 0.1826, full_frame_camera-at-canon: 0.142, not_really_no-at-sony: 0.1014, let-at-counter: 0.2799}
    source: compiled
    evidence: [camera-shop-0-000029#4, camera-shop-0-000049#16, camera-shop-0-000114#7]
  - rule: IF customer how_heavy, topic opening_2 THEN say light_2-at-sony
    support: 34
    probability: 0.3268
    alternatives: {light_2-at-nikon: 0.2595, not_really_no-at-canon: 0.1346, no_not_very_light-at-canon: 0.1057, let-at-counter: 0.1734}
    source: compiled
    evidence: [camera-shop-0-000022#28, camera-shop-0-000052#15, camera-shop-0-000062#11]
  - rule: IF customer one_that_is_more_available, topic opening_2 THEN say want_the_nikon_it_is_available-at-nikon
    support: 48
    probability: 0.6234
    alternatives: {sony_it_is_available_in_white-at-sony: 0.1558, let-at-counter: 0.174}
    source: compiled
    evidence: [camera-shop-0-000007#17, camera-shop-0-000011#9, camera-shop-0-000049#15]
  - rule: IF customer can_this_do_long_exposure, topic opening_2 THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 38
    probability: 0.3294
    alternatives: {able_to_do_long_exposures_one-at-sony: 0.1474, not_really_no-at-nikon: 0.1213, able_to_do_long_exposures_one-at-canon: 0.0867, let-at-counter: 0.3152}
    source: compiled
    evidence: [camera-shop-0-000028#9, camera-shop-0-000044#4, camera-shop-0-000058#9]
  - rule: IF customer high_iso, topic opening_2 THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 28
    probability: 0.3449
    alternatives: {not_really_no-at-sony: 0.1355, great_at_high_iso_which_makes_it_suitable-at-canon: 0.1109, no_it_is_not_great_at_high_iso-at-nikon: 0.1109, let-at-counter: 0.2978}
    source: compiled
    evidence: [camera-shop-0-000005#8, camera-shop-0-000007#7, camera-shop-0-000053#9]
  - rule: IF customer control_manually_on_the_canon, topic opening_2 THEN say fully_manual_if_you_want-at-canon
    support: 40
    probability: 0.3774
    alternatives: {fully_manual_if_you_want-at-sony: 0.1132, nikon_the_sony_and_the_canon-at-counter: 0.3141, let-at-counter: 0.1953}
    source: compiled
    evidence: [camera-shop-0-000025#9, camera-shop-0-000027#2, camera-shop-0-000037#7]
  - rule: IF customer dslr_camera, topic opening_2 THEN say no_it_is_not_a_dslr-at-sony
    support: 17
    probability: 0.2427
    alternatives: {not_really_no-at-sony: 0.2285, dslr_one-at-canon: 0.1571, no_it_is_not_a_dslr-at-nikon: 0.1428, let-at-counter: 0.2289}
    source: compiled
    evidence: [camera-shop-0-000007#31, camera-shop-0-000010#9, camera-shop-0-000052#13]
  - rule: IF customer one, topic opening_2 THEN say expensive_side-at-canon
    support: 27
    probability: 0.4219
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.1406, no_unfortunately_this_one_is_not-at-sony: 0.125, let-at-counter: 0.1561}
    source: compiled
    evidence: [camera-shop-0-001897#2]
  - rule: IF customer modes_on_the_nikon, topic opening_2 THEN say one_is_full_of_preset_modes-at-nikon
    support: 57
    probability: 0.5
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3373, let-at-counter: 0.1627}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer come_in_different_colors, topic opening_2 THEN say available_in_lots_of_colors-at-nikon
    support: 22
    probability: 0.3545
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.1772, no_not_available_in_lots_of_colors-at-sony: 0.1289, not_really_no-at-canon: 0.0967, let-at-counter: 0.2427}
    source: compiled
    evidence: [camera-shop-0-000025#3, camera-shop-0-000042#7, camera-shop-0-000067#4]
  - rule: IF customer nikon_a_point_and_shoot, topic opening_2 THEN say point_and_shoot_camera-at-nikon
    support: 53
    probability: 0.4907
    alternatives: {let-at-counter: 0.3401, nikon_the_sony_and_the_canon-at-counter: 0.1692}
    source: compiled
    evidence: [camera-shop-0-000007#24, camera-shop-0-000025#8, camera-shop-0-000054#5]
  - rule: IF customer modes_on_the_sony, topic opening_2 THEN say one_is_full_of_preset_modes-at-sony
    support: 47
    probability: 0.4608
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3394, let-at-counter: 0.1998}
    source: compiled
    evidence: [camera-shop-0-000069#4, camera-shop-0-000082#7, camera-shop-0-000137#2]
  - rule: IF customer iso_on_this_canon, topic opening_2 THEN say great_at_high_iso_which_makes_it_suitable-at-canon
    support: 48
    probability: 0.4898
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3647, let-at-counter: 0.1455}
    source: compiled
    evidence: [camera-shop-0-000019#2, camera-shop-0-000039#3, camera-shop-0-000045#8]
  - rule: IF customer light, topic opening_2 THEN say no_not_very_light-at-canon
    support: 19
    probability: 0.3455
    alternatives: {not_really_no-at-canon: 0.1636, light_2-at-nikon: 0.1091, light_2-at-sony: 0.091, let-at-counter: 0.2909}
    source: compiled
    evidence: [camera-shop-0-000002#5, camera-shop-0-000038#9, camera-shop-0-000061#3]
  - rule: IF customer can_long_exposure_canon, topic opening_2 THEN say able_to_do_long_exposures_one-at-canon
    support: 40
    probability: 0.4598
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3148, let-at-counter: 0.2254}
    source: compiled
    evidence: [camera-shop-0-000049#8, camera-shop-0-000102#6, camera-shop-0-000117#11]
  - rule: IF customer camera_do_bulb, topic opening_2 THEN say equipped-at-canon
    support: 21
    probability: 0.3424
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1467, not_really_no-at-sony: 0.1467, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.1141, nikon_the_sony_and_the_canon-at-counter: 0.2501}
    source: compiled
    evidence: [camera-shop-0-001845#1]
  - rule: IF customer iso_on_the_nikon, topic opening_2 THEN say no_it_is_not_great_at_high_iso-at-nikon
    support: 39
    probability: 0.3824
    alternatives: {not_really_no-at-nikon: 0.1177, nikon_the_sony_and_the_canon-at-counter: 0.3238, let-at-counter: 0.1762}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer tell_me_about, topic opening_2 THEN say nikon_2-at-nikon
    support: 17
    probability: 0.5
    alternatives: {canon_2-at-canon: 0.1765, sony_2-at-sony: 0.1471, let-at-counter: 0.1217}
    source: compiled
    evidence: [camera-shop-0-000028#12, camera-shop-0-000075#7, camera-shop-0-000180#2]
  - rule: IF customer can_it_do_long_exposure, topic opening_2 THEN say able_to_do_long_exposures_one-at-sony
    support: 36
    probability: 0.4675
    alternatives: {let-at-counter: 0.3541, nikon_the_sony_and_the_canon-at-counter: 0.1784}
    source: compiled
    evidence: [camera-shop-0-000002#4, camera-shop-0-000005#3, camera-shop-0-000097#5]
  - rule: IF customer what_colors_come, topic opening_2 THEN say not_really_no-at-canon
    support: 17
    probability: 0.3101
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.2919, no_not_available_in_lots_of_colors-at-sony: 0.1277, let-at-counter: 0.2702}
    source: compiled
    evidence: [camera-shop-0-000010#11, camera-shop-0-000027#4, camera-shop-0-000094#13]
  - rule: IF customer come_in_pink_2, topic opening_2 THEN say no_it_is_not_available_in_pink-at-sony
    support: 11
    probability: 0.3235
    alternatives: {not_really_no-at-canon: 0.1765, not_really_no-at-sony: 0.1471, available_in_pink-at-nikon: 0.1176, let-at-counter: 0.1794}
    source: compiled
    evidence: [camera-shop-0-000013#6, camera-shop-0-000173#3, camera-shop-0-000195#3]
  - rule: IF customer weigh_a_lot, topic opening_2 THEN say quite_heavy-at-canon
    support: 19
    probability: 0.3579
    alternatives: {not_really_no-at-sony: 0.1507, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.1319, no_it_is_not_quite_heavy-at-sony: 0.0753, let-at-counter: 0.2842}
    source: compiled
    evidence: [camera-shop-0-000004#7, camera-shop-0-000007#6, camera-shop-0-000014#8]
  - rule: IF customer one_of_those_mirrorless_cameras, topic opening_2 THEN say mirrorless_camera-at-sony
    support: 17
    probability: 0.3744
    alternatives: {not_really_no-at-nikon: 0.2423, no_it_is_not_a_mirrorless_camera-at-nikon: 0.1101, let-at-counter: 0.2731}
    source: compiled
    evidence: [camera-shop-0-000006#10, camera-shop-0-000009#8, camera-shop-0-000022#12]
  - rule: IF customer nikon_retouching, topic opening_2 THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 37
    probability: 0.4868
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.4001, let-at-counter: 0.1131}
    source: compiled
    evidence: [camera-shop-0-000056#7, camera-shop-0-000197#12, camera-shop-0-000199#4]
  - rule: IF customer how_autofocus_on_the_nikon, topic opening_2 THEN say equipped_with_many_autofocus_points-at-nikon
    support: 40
    probability: 0.4878
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3273, let-at-counter: 0.1848}
    source: compiled
    evidence: [camera-shop-0-000000#4, camera-shop-0-000115#4, camera-shop-0-000118#3]
  - rule: IF customer tell_me_about_2, topic opening_2 THEN say sony_2-at-sony
    support: 15
    probability: 0.4657
    alternatives: {canon_2-at-canon: 0.2173, nikon_2-at-nikon: 0.1863, nikon_the_sony_and_the_canon-at-counter: 0.1307}
    source: compiled
    evidence: [camera-shop-0-000431#1]
  - rule: IF customer art_filters_on_the_canon, topic opening_2 THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 30
    probability: 0.4167
    alternatives: {not_really_no-at-canon: 0.0834, let-at-counter: 0.2849, nikon_the_sony_and_the_canon-at-counter: 0.215}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer nikon, topic opening_2 THEN say quite_cheap-at-nikon
    support: 26
    probability: 0.5
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.2852, let-at-counter: 0.2147}
    source: compiled
    evidence: [camera-shop-0-000081#3, camera-shop-0-000136#3, camera-shop-0-000158#4]
  - rule: IF customer version_or_shoot_afternoon, topic opening_2 THEN say how_can_i_help-at-middle
    support: 15
    probability: 0.5752
    alternatives: {anything_else-at-sony: 0.115, help-at-middle: 0.115, nikon_the_sony_and_the_canon-at-counter: 0.1947}
    source: compiled
    evidence: [camera-shop-0-000075#8, camera-shop-0-000133#13, camera-shop-0-000159#1]
  - rule: IF customer full_frame_canon, topic opening_2 THEN say full_frame_camera-at-canon
    support: 32
    probability: 0.5
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3689, let-at-counter: 0.1311}
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer sony, topic opening_2 THEN say quite_cheap-at-sony
    support: 32
    probability: 0.5
    alternatives: {let-at-counter: 0.4223, nikon_the_sony_and_the_canon-at-counter: 0.0776}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_point_and_shoot, topic opening_2 THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 25
    probability: 0.3572
    alternatives: {not_really_no-at-canon: 0.1429, let-at-counter: 0.2971, nikon_the_sony_and_the_canon-at-counter: 0.2029}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer heavy_is_the_nikon, topic opening_2 THEN say light_2-at-nikon
    support: 25
    probability: 0.5
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3466, let-at-counter: 0.1534}
    source: compiled
    evidence: [camera-shop-0-000005#12, camera-shop-0-000117#5, camera-shop-0-000147#9]
  - rule: IF customer how_autofocus_sony, topic opening_2 THEN say equipped_with_many_autofocus_points-at-sony
    support: 28
    probability: 0.5
    alternatives: {let-at-counter: 0.2965, nikon_the_sony_and_the_canon-at-counter: 0.2034}
    source: compiled
    evidence: [camera-shop-0-000040#7, camera-shop-0-000047#3, camera-shop-0-000108#10]
  - rule: IF customer alpha, topic opening_2 THEN say full_of_artistic_modes_which_makes_it_great-at-sony
    support: 26
    probability: 0.4483
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.0517, let-at-counter: 0.3459, nikon_the_sony_and_the_canon-at-counter: 0.1541}
    source: compiled
    evidence: [camera-shop-0-000016#9, camera-shop-0-000086#14, camera-shop-0-000164#7]
  - rule: IF customer thank_2, topic opening_2 THEN say thanks_2-at-canon
    support: 5
    probability: 0.2506
    alternatives: {thanks_2-at-nikon: 0.2506, thanks_2-at-sony: 0.2506, how_can_i_help-at-middle: 0.1504, let-at-counter: 0.098}
    source: compiled
    evidence: [camera-shop-0-000026#1, camera-shop-0-000050#2, camera-shop-0-000177#22]
  - rule: IF customer camera_mirrorless, topic opening_2 THEN say how_can_i_help-at-middle
    support: 6
    probability: 0.33
    alternatives: {not_really_no-at-nikon: 0.165, mirrorless_camera-at-sony: 0.11, no_it_is_not_a_mirrorless_camera-at-canon: 0.11, let-at-counter: 0.285}
    source: compiled
    evidence: [camera-shop-0-000038#5, camera-shop-0-000082#8, camera-shop-0-000138#1]
  - rule: IF customer sony_light, topic opening_2 THEN say light_2-at-sony
    support: 24
    probability: 0.48
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3448, let-at-counter: 0.1751}
    source: compiled
    evidence: [camera-shop-0-000000#7, camera-shop-0-000054#4, camera-shop-0-000081#7]
  - rule: IF customer bulb, topic opening_2 THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 12
    probability: 0.4275
    alternatives: {equipped-at-canon: 0.2494, not_really_no-at-sony: 0.1069, let-at-counter: 0.2162}
    source: compiled
    evidence: [camera-shop-0-000244#9, camera-shop-0-000245#5, camera-shop-0-000320#8]
  - rule: IF customer much, topic opening_2 THEN say thanks_2-at-sony
    support: 13
    probability: 0.3802
    alternatives: {thanks_2-at-nikon: 0.2925, thanks_2-at-canon: 0.1169, let-at-counter: 0.2104}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000160#12, camera-shop-0-000166#12]
  - rule: IF customer can_that_one_do_long_exposure, topic opening_2 THEN say able_to_do_long_exposures_one-at-sony
    support: 12
    probability: 0.3
    alternatives: {able_to_do_long_exposures_one-at-canon: 0.175, nikon_the_sony_and_the_canon-at-counter: 0.2955, let-at-counter: 0.2295}
    source: compiled
    evidence: [camera-shop-0-000026#4, camera-shop-0-000054#6, camera-shop-0-000062#20]
  - rule: IF customer dslr, topic opening_2 THEN say dslr_one-at-canon
    support: 11
    probability: 0.4627
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.1683, no_it_is_not_a_dslr-at-nikon: 0.0842, not_really_no-at-sony: 0.0842, let-at-counter: 0.2006}
    source: compiled
    evidence: [camera-shop-0-000062#13, camera-shop-0-000083#5, camera-shop-0-000101#5]
  - rule: IF customer come_in_pink_3, topic opening_2 THEN say available_in_pink-at-nikon
    support: 9
    probability: 0.2876
    alternatives: {no_it_is_not_available_in_pink-at-canon: 0.2556, not_really_no-at-canon: 0.0958, not_really_no-at-sony: 0.0958, let-at-counter: 0.2652}
    source: compiled
    evidence: [camera-shop-0-000045#10, camera-shop-0-000184#17, camera-shop-0-000309#8]
  - rule: IF customer canon, topic opening_2 THEN say expensive_side-at-canon
    support: 18
    probability: 0.45
    alternatives: {quite_heavy-at-canon: 0.05, nikon_the_sony_and_the_canon-at-counter: 0.3571, let-at-counter: 0.1428}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000094#10, camera-shop-0-000098#6]
  - rule: IF customer canon_modes, topic opening_2 THEN say no_not_full_of_preset_modes-at-canon
    support: 15
    probability: 0.3571
    alternatives: {not_really_no-at-canon: 0.1191, nikon_the_sony_and_the_canon-at-counter: 0.2986, let-at-counter: 0.2252}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer can_the_canon_eos_do_beauty_retouching, topic opening_2 THEN say no_not_equipped_with_glamour_retouch_effects-at-canon
    support: 17
    probability: 0.3696
    alternatives: {not_really_no-at-canon: 0.1305, nikon_the_sony_and_the_canon-at-counter: 0.323, let-at-counter: 0.177}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer black, topic opening_2 THEN say available-at-sony
    support: 15
    probability: 0.3571
    alternatives: {available-at-canon: 0.0714, available-at-nikon: 0.0714, nikon_the_sony_and_the_canon-at-counter: 0.3095, let-at-counter: 0.1905}
    source: compiled
    evidence: [camera-shop-0-000005#11, camera-shop-0-000031#10, camera-shop-0-000066#7]
  - rule: IF customer canon_a_dslr, topic opening_2 THEN say dslr_one-at-canon
    support: 23
    probability: 0.5
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3971, let-at-counter: 0.1028}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer sony_full_manual_control, topic opening_2 THEN say fully_manual_if_you_want-at-sony
    support: 22
    probability: 0.5
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3385, let-at-counter: 0.1615}
    source: compiled
    evidence: [camera-shop-0-000051#5, camera-shop-0-000052#20, camera-shop-0-000460#3]
  - rule: IF customer thank_3, topic opening_2 THEN say thanks_2-at-nikon
    support: 12
    probability: 0.3
    alternatives: {thanks_2-at-canon: 0.1, thanks_2-at-sony: 0.1, nikon_the_sony_and_the_canon-at-counter: 0.2919, let-at-counter: 0.2081}
    source: compiled
    evidence: [camera-shop-0-000031#12, camera-shop-0-000057#10, camera-shop-0-000119#13]
  - rule: IF customer subject, topic opening_2 THEN say let-at-counter
    support: 2
    probability: 0.6847
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3153}
    source: compiled
    evidence: [camera-shop-0-001645#7]
  - rule: IF customer what_but_nikon, topic opening_2 THEN say how_can_i_help-at-middle
    support: 9
    probability: 0.4091
    alternatives: {nikon_2-at-nikon: 0.0909, let-at-counter: 0.2677, nikon_the_sony_and_the_canon-at-counter: 0.2322}
    source: compiled
    evidence: [camera-shop-0-000052#1, camera-shop-0-000106#1, camera-shop-0-000194#23]
  - rule: IF customer sony_mirrorless, topic opening_2 THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.5
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3529, let-at-counter: 0.1471}
    source: compiled
    evidence: [camera-shop-0-000044#6, camera-shop-0-000190#12, camera-shop-0-000221#17]
  - rule: IF customer nikon_come_colors, topic opening_2 THEN say available_in_lots_of_colors-at-nikon
    support: 19
    probability: 0.5
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.4239, let-at-counter: 0.0761}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer how_easy, topic opening_2 THEN say light_2-at-sony
    support: 6
    probability: 0.3427
    alternatives: {full_frame_camera-at-canon: 0.1142, how_can_i_help-at-middle: 0.1142, no_not_very_light-at-canon: 0.1142, let-at-counter: 0.3146}
    source: compiled
    evidence: [camera-shop-0-000247#11, camera-shop-0-000535#1, camera-shop-0-000564#4]
  - rule: IF customer want_to_buy_the_eos, topic opening_2 THEN say counter-at-canon
    support: 9
    probability: 0.7161
    alternatives: {counter-at-nikon: 0.2387, nikon_the_sony_and_the_canon-at-counter: 0.0451}
    source: compiled
    evidence: [camera-shop-0-000085#3, camera-shop-0-000115#11, camera-shop-0-000269#7]
  - rule: IF customer one_dslr, topic opening_2 THEN say no_it_is_not_a_dslr-at-nikon
    support: 5
    probability: 0.3012
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.1807, not_really_no-at-sony: 0.1807, not_really_no-at-nikon: 0.1204, let-at-counter: 0.217}
    source: compiled
    evidence: [camera-shop-0-000052#8, camera-shop-0-000197#4, camera-shop-0-000221#20]
  - rule: IF customer coolpix_a_dslr, topic opening_2 THEN say no_it_is_not_a_dslr-at-nikon
    support: 13
    probability: 0.4334
    alternatives: {not_really_no-at-nikon: 0.0667, nikon_the_sony_and_the_canon-at-counter: 0.3785, let-at-counter: 0.1215}
    source: compiled
    evidence: [camera-shop-0-000057#8, camera-shop-0-000320#4, camera-shop-0-000425#6]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want, topic opening_2 THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 8
    probability: 0.4822
    alternatives: {canon_fully_manual_if_you_want-at-canon: 0.422, nikon_the_sony_and_the_canon-at-counter: 0.0958}
    source: compiled
    evidence: [camera-shop-0-000060#6]
  - rule: IF customer able_to_do_long_exposures, topic opening_2 THEN say want_the_canon_it_is_able-at-canon
    support: 5
    probability: 0.2879
    alternatives: {want_the_canon_it_is_able-at-sony: 0.2879, able_to_do_long_exposures_one-at-sony: 0.1727, let-at-counter: 0.2515}
    source: compiled
    evidence: [camera-shop-0-000004#6, camera-shop-0-000147#7, camera-shop-0-000187#13]
  - rule: IF customer come_in_silver_camera, topic opening_2 THEN say available_silver-at-nikon
    support: 7
    probability: 0.3929
    alternatives: {no_not_available_in_silver-at-canon: 0.2806, available_silver-at-sony: 0.1123, let-at-counter: 0.2141}
    source: compiled
    evidence: [camera-shop-0-000049#19, camera-shop-0-000526#24, camera-shop-0-000556#7]
  - rule: IF customer art_filters_on_the_nikon, topic opening_2 THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 9
    probability: 0.375
    alternatives: {not_really_no-at-nikon: 0.125, let-at-counter: 0.2547, nikon_the_sony_and_the_canon-at-counter: 0.2453}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer control_manually_coolpix, topic opening_2 THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 10
    probability: 0.4167
    alternatives: {not_really_no-at-nikon: 0.0834, nikon_the_sony_and_the_canon-at-counter: 0.2988, let-at-counter: 0.2012}
    source: compiled
    evidence: [camera-shop-0-000246#4, camera-shop-0-000464#3, camera-shop-0-000504#5]
  - rule: IF customer can_i_get_black, topic opening_2 THEN say available-at-nikon
    support: 12
    probability: 0.5
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3124, let-at-counter: 0.1876}
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer something_available_in_black_instead, topic opening_2 THEN say sony_it_is_available_in_white-at-sony
    support: 10
    probability: 0.5
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.4279, let-at-counter: 0.0721}
    source: compiled
    evidence: [camera-shop-0-000025#4, camera-shop-0-000081#4, camera-shop-0-000223#4]
  - rule: IF customer something_equipped_with_many_autofocus_points, topic opening_2 THEN say equipped_with_many_autofocus_points_sony-at-sony
    support: 5
    probability: 0.3955
    alternatives: {want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon: 0.2373, equipped_with_many_autofocus_points_sony-at-nikon: 0.1582, let-at-counter: 0.209}
    source: compiled
    evidence: [camera-shop-0-000491#4, camera-shop-0-000510#6, camera-shop-0-001183#3]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic opening_2 THEN say no_it_is_not_a_mirrorless_camera-at-canon
    support: 7
    probability: 0.35
    alternatives: {not_really_no-at-canon: 0.15, nikon_the_sony_and_the_canon-at-counter: 0.3264, let-at-counter: 0.1736}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer point_and_shoot_sony, topic opening_2 THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 10
    probability: 0.4167
    alternatives: {not_really_no-at-sony: 0.0834, let-at-counter: 0.2906, nikon_the_sony_and_the_canon-at-counter: 0.2094}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000605#10, camera-shop-0-000866#7]
  - rule: IF customer nikon_mirrorless, topic opening_2 THEN say no_it_is_not_a_mirrorless_camera-at-nikon
    support: 10
    probability: 0.3572
    alternatives: {not_really_no-at-nikon: 0.1429, nikon_the_sony_and_the_canon-at-counter: 0.3399, let-at-counter: 0.1601}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer something_great_at_high_iso_instead, topic opening_2 THEN say canon_is_the_one_that_is_great_at_high_iso-at-canon
    support: 6
    probability: 0.3334
    alternatives: {great_at_high_iso_which_makes_it_suitable-at-canon: 0.1667, let-at-counter: 0.2543, nikon_the_sony_and_the_canon-at-counter: 0.2457}
    source: compiled
    evidence: [camera-shop-0-001532#6]
  - rule: IF customer shot_photos_canon, topic opening_2 THEN say sony_2-at-sony
    support: 2
    probability: 0.3715
    alternatives: {thanks_2-at-nikon: 0.3715, let-at-counter: 0.257}
    source: compiled
    evidence: [camera-shop-0-000083#3, camera-shop-0-000239#1, camera-shop-0-000276#8]
  - rule: IF customer tell_he_about, topic opening_2 THEN say sony_2-at-sony
    support: 5
    probability: 0.4788
    alternatives: {nikon_2-at-nikon: 0.3829, let-at-counter: 0.1383}
    source: compiled
    evidence: [camera-shop-0-000569#3, camera-shop-0-000595#3, camera-shop-0-000657#4]
  - rule: IF customer one_expensive_side, topic opening_2 THEN say expensive_side-at-canon
    support: 5
    probability: 0.4116
    alternatives: {want_the_canon_it_is_on_the_expensive_side-at-canon: 0.4116, let-at-counter: 0.1768}
    source: compiled
    evidence: [camera-shop-0-000001#7, camera-shop-0-000088#21, camera-shop-0-000464#4]
  - rule: IF customer heavy, topic opening_2 THEN say quite_heavy-at-canon
    support: 5
    probability: 0.3572
    alternatives: {no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.1429, nikon_the_sony_and_the_canon-at-counter: 0.2732, let-at-counter: 0.2268}
    source: compiled
    evidence: [camera-shop-0-000170#7, camera-shop-0-000258#7, camera-shop-0-000680#12]
  - rule: IF customer how_heavy_is_the_canon, topic opening_2 THEN say no_not_very_light-at-canon
    support: 6
    probability: 0.375
    alternatives: {not_really_no-at-canon: 0.125, nikon_the_sony_and_the_canon-at-counter: 0.3179, let-at-counter: 0.1821}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer later_exposure, topic opening_2 THEN say how_can_i_help-at-middle
    support: 3
    probability: 0.5
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.4583, let-at-counter: 0.0417}
    source: compiled
    evidence: [camera-shop-0-000334#2]
  - rule: IF customer purple_nikon, topic opening_2 THEN say available_in_purple-at-nikon
    support: 8
    probability: 0.5
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3218, let-at-counter: 0.1782}
    source: compiled
    evidence: [camera-shop-0-000007#41, camera-shop-0-000026#13, camera-shop-0-000112#3]
  - rule: IF customer canon_have_bulb, topic opening_2 THEN say equipped-at-canon
    support: 10
    probability: 0.5
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.4118, let-at-counter: 0.0882}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer sony_come_in_white, topic opening_2 THEN say available_in_white-at-sony
    support: 9
    probability: 0.5
    alternatives: {let-at-counter: 0.2511, nikon_the_sony_and_the_canon-at-counter: 0.2489}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000088#8, camera-shop-0-000146#3]
  - rule: IF customer nikon_bulb, topic opening_2 THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.5
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.342, let-at-counter: 0.158}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer thank_which, topic opening_2 THEN say thanks_2-at-canon
    support: 6
    probability: 0.4718
    alternatives: {thanks_2-at-sony: 0.3145, let-at-counter: 0.2137}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer one_that_is_more_full_modes, topic opening_2 THEN say sony_full_modes-at-sony
    support: 6
    probability: 0.5
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3284, let-at-counter: 0.1716}
    source: compiled
    evidence: [camera-shop-0-000194#12, camera-shop-0-000448#10, camera-shop-0-000581#18]
  - rule: IF customer one_come_in_black, topic opening_2 THEN say available-at-canon
    support: 6
    probability: 0.375
    alternatives: {available-at-nikon: 0.125, nikon_the_sony_and_the_canon-at-counter: 0.3402, let-at-counter: 0.1598}
    source: compiled
    evidence: [camera-shop-0-000296#7, camera-shop-0-000581#10, camera-shop-0-000625#10]
  - rule: IF customer sony_have_a_full_frame_sensor, topic opening_2 THEN say no_not_a_full_frame_camera-at-sony
    support: 7
    probability: 0.3889
    alternatives: {not_really_no-at-sony: 0.1111, nikon_the_sony_and_the_canon-at-counter: 0.3357, let-at-counter: 0.1643}
    source: compiled
    evidence: [camera-shop-0-000428#5, camera-shop-0-000546#3, camera-shop-0-000712#11]
  - rule: IF customer white_version_of_the_nikon, topic opening_2 THEN say no_not_available_in_white-at-nikon
    support: 5
    probability: 0.3572
    alternatives: {not_really_no-at-nikon: 0.1429, nikon_the_sony_and_the_canon-at-counter: 0.309, let-at-counter: 0.191}
    source: compiled
    evidence: [camera-shop-0-000369#7, camera-shop-0-000651#5, camera-shop-0-000722#8]
  - rule: IF customer coolpix_come, topic opening_2 THEN say available_in_pink-at-nikon
    support: 8
    probability: 0.5
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3713, let-at-counter: 0.1287}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer can_i_get_black_2, topic opening_2 THEN say available-at-canon
    support: 5
    probability: 0.5
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3296, let-at-counter: 0.1704}
    source: compiled
    evidence: [camera-shop-0-000251#2, camera-shop-0-001209#22, camera-shop-0-001348#25]
  - rule: IF customer sony_black, topic opening_2 THEN say available-at-sony
    support: 7
    probability: 0.5
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3102, let-at-counter: 0.1897}
    source: compiled
    evidence: [camera-shop-0-000086#19, camera-shop-0-000134#2, camera-shop-0-000194#21]
  - rule: IF customer canon_weigh_a_lot, topic opening_2 THEN say quite_heavy-at-canon
    support: 7
    probability: 0.5
    alternatives: {let-at-counter: 0.2515, nikon_the_sony_and_the_canon-at-counter: 0.2485}
    source: compiled
    evidence: [camera-shop-0-000789#6, camera-shop-0-000831#5, camera-shop-0-000920#9]
  - rule: IF customer uh, topic opening_2 THEN say anything_else-at-sony
    support: 3
    probability: 0.5
    alternatives: {let-at-counter: 0.3202, nikon_the_sony_and_the_canon-at-counter: 0.1798}
    source: compiled
    evidence: [camera-shop-0-000015#7, camera-shop-0-000016#12, camera-shop-0-000307#9]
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
  not_all_no-at-middle:
    role: agent
    says: not all no
    location: middle
    size: 30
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
  not_suitable_in_white-at-sony:
    role: agent
    says: no it is not suitable in white
    location: sony
    size: 26
    examples:
      - it is not suitable in white
      - do it is not suitable in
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
  nikon_2-at-canon:
    role: agent
    says:
      - this is the nikon it is a great camera
      - the nikon is one of our most popular models
      - let me introduce the nikon
    location: canon
    size: 404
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
  what-at-counter:
    role: agent
    says:
      - what sort of pictures do you take
      - what will you mostly use the camera for
    location: counter
    size: 366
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
  what_kind_of_photos_do_you_like_to_take-at-middle:
    role: agent
    says: what kind of photos do you like to take
    location: middle
    size: 129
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
  one_is_full_of_preset_modes-at-canon:
    role: agent
    says:
      - yes it is full of preset modes
      - yeah this one is full of preset modes
    location: canon
    size: 445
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
  camera_is_on_the_expensive_side-at-canon:
    role: agent
    says: this camera is on the expensive side
    location: canon
    size: 14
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
  sony_2-at-canon:
    role: agent
    says:
      - the sony is one of our most popular models
      - this is the sony it is a great camera
      - let me introduce the sony
    location: canon
    size: 393
  one_nice_thing_is_that_it_is_available_in_silver-at-nikon:
    role: agent
    says: one nice thing is that it is available in silver
    location: nikon
    size: 38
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
  should_mention_it_is_quite_heavy-at-canon:
    role: agent
    says: i should mention it is quite heavy
    location: canon
    size: 29
  camera_is_a_dslr-at-canon:
    role: agent
    says: this camera is a dslr
    location: canon
    size: 24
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
  let_me_shot-at-middle:
    role: agent
    says: okay let me shot you
    location: middle
    size: 6
    examples:
      - okay let me shots you
      - only let me shot you
      - day let me shots your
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
  one_nice_thing_is_that_it_is_equipped-at-canon:
    role: agent
    says: one nice thing is that it is equipped with a bulb mode
    location: canon
    size: 24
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
  not_real_no-at-canon:
    role: agent
    says: not real no
    location: canon
    size: 12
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
  camera_is_very_light-at-sony:
    role: agent
    says: this camera is very light
    location: sony
    size: 29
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
  canon_2-at-nikon:
    role: agent
    says:
      - this is the canon it is a great camera
      - let me introduce the canon
      - the canon is one of our most popular models
    location: nikon
    size: 394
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
  camera_is_available_in_red-at-nikon:
    role: agent
    says: this camera is available in red
    location: nikon
    size: 21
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
  not_really_no-at-middle:
    role: agent
    says: not really no
    location: middle
    size: 1302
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
  dslr_one-at-sony:
    role: agent
    says:
      - yes it is a dslr
      - yeah this one is a dslr
    location: sony
    size: 76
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
  not_suitable_in_white-at-nikon:
    role: agent
    says: no it is not suitable in white
    location: nikon
    size: 26
  no_not_equipped_with_glamour_retouch_effects-at-nikon:
    role: agent
    says:
      - no unfortunately this one is not equipped with glamour retouch effects
      - no it is not equipped with glamour retouch effects
    location: nikon
    size: 185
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
  fully_manual_if_you_want-at-nikon:
    role: agent
    says:
      - yes it is fully manual if you want
      - yeah this one is fully manual if you want
    location: nikon
    size: 309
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
  canon_2-at-sony:
    role: agent
    says:
      - this is the canon it is a great camera
      - let me introduce the canon
      - the canon is one of our most popular models
    location: sony
    size: 394
  not_suitable_in_white-at-canon:
    role: agent
    says: no it is not suitable in white
    location: canon
    size: 26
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
  now-at-sony:
    role: agent
    says: not really now
    location: sony
    size: 37
  thing_2-at-middle:
    role: agent
    says: sure i just the thing
    location: middle
    size: 6
    examples:
      - i just the thing
      - are i just the thing
      - just the thing
  no_it_is_not_on_the_expensive_side-at-nikon:
    role: agent
    says: no it is not on the expensive side
    location: nikon
    size: 41
  available_fine-at-nikon:
    role: agent
    says: yes it is available fine what
    location: nikon
    size: 15
    examples:
      - yes it is available fine
      - it is available fine back
  available_fine-at-sony:
    role: agent
    says: yes it is available fine what
    location: sony
    size: 15
  great_ring_you_but_at_the_counter-at-canon:
    role: agent
    says: great i'll ring you but at the counter
    location: canon
    size: 11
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
  let_me_retouch-at-sony:
    role: agent
    says: let me retouch the sony
    location: sony
    size: 6
    examples:
      - let me retouch the nikon
      - let me retouch the nikon uh
      - let me retouch then sony
  nikon_the_long_and_the_canon-at-counter:
    role: agent
    says: here we have the nikon, the long and the canon
    location: counter
    size: 5
    examples:
      - three the nikon, the long and the canon
      - me have three cameras the nikon, the long and the canon
      - even here we are nikon, the long and the canon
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
  equipped_with_many_autofocus_points-at-canon:
    role: agent
    says:
      - yes it is equipped with many autofocus points
      - yeah this one is equipped with many autofocus points
    location: canon
    size: 292
  let_s_have_a_look-at-middle:
    role: agent
    says: let's have a look
    location: middle
    size: 13
    examples:
      - preset let's have a look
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
  nikon_the_long_and_the_canon-at-middle:
    role: agent
    says: here we have the nikon, the long and the canon
    location: middle
    size: 5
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
  no_it_is_not_able_to_do_long_exposures-at-canon:
    role: agent
    says:
      - no it is not able to do long exposures
      - no unfortunately this one is not able to do long exposures
    location: canon
    size: 99
  sure_i_have_just_the_think-at-middle:
    role: agent
    says: sure i have just the think
    location: middle
    size: 7
    examples:
      - sure i just the think
      - sure i have the think
      - sure i have just the and think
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
plugins:
  - kind: curiosity-mlp
    path: camera_shop_curiosity.curiosity.yaml
    sha256: 06e4ee467650f78bc382cf3f3adb415b80937618a4d997f1203dc16108ae05bb
