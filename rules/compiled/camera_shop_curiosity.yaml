# camera-shop-curiosity: compiled by cuecard from build/camera-shop.jsonl (2000 interactions, 26129 turns).
# 8 topics (closing, opening, canon, nikon, sony, closing_3, closing_2, opening_2), 188 customer acts, 216 agent acts, 1427 rules.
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
    customer_acts: 210
    agent_acts: 244
    customer_clustered: 0.9017
    agent_clustered: 0.8482
    topics: 8
    rules: 1427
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
      - hi_or_hello
      - camera
      - family_pictures
      - come
      - subject
      - what_but_nikon
      - about
      - thank_much_or_excuse_or_snapshots
      - no_idea_yet_or_not_sure
      - look
      - mode_one_fine
      - help_or_high_or_osaka
      - version_or_shoot_afternoon
      - points
      - let_s_have_a_look-at-middle
      - what-at-counter
      - let_me_know-at-counter
      - how_cats_i_help-at-middle
      - not_all_no-at-middle
      - let_me_shot-at-middle
      - thing_2-at-middle
      - sure_i_have_just_the_think-at-middle
    triggers:
      - hi_or_hello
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
      - how_cats_i_help-at-middle
      - thing_2-at-middle
      - let_s_have_a_look-at-middle
      - sure_i_have_just_the_think-at-middle
  canon:
    actions:
      - not_really_no-at-canon
      - canon_2-at-canon
      - anything_else-at-canon
      - great_at_high_iso-at-canon
      - equipped-at-canon
      - expensive_side-at-canon
      - fully_manual_if_you_want-at-canon
      - dslr_one-at-canon
      - quite_heavy-at-canon
      - no_it_is_not_equipped_with_many_autofocus_points-at-canon
      - one_nice_thing_is_that_it_is_equipped-at-canon
      - no_not_very_light-at-canon
      - canon_eos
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
      - one_expensive
      - modes
      - camera_is_on_the_expensive_side-at-canon
      - no_not_equipped_with_glamour_retouch_effects-at-canon
      - weigh_a_lot_2
      - art_filters_on_that_one
      - artistic_modes
      - canon
      - control_manually_on_this_one
      - available_i_back-at-canon
      - camera_is_a_dslr-at-canon
      - heavy
      - light
      - no_it_is_not_available_in_pink-at-canon
      - no_it_is_not_a_mirrorless_camera-at-canon
      - camera_do_bulb
      - no_not_available_in_lots_of_colors-at-canon
      - black
      - something_great_at_high_iso_instead
      - no_it_is_not_full_of_artistic_modes-at-canon
      - let-at-canon
      - iso
      - not_all_no-at-canon
      - no_it_is_not_available-at-canon
      - now_unfortunately_this_one_is_not_available-at-canon
      - what_kind_of_photos_do_you_like_to_take-at-canon
      - what-at-canon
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
      - one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon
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
      - great_at_high_iso-at-canon
      - what_kind_of_photos_do_you_like_to_take-at-canon
      - what-at-canon
      - let-at-canon
      - fully_manual_if_you_want-at-canon
      - no_it_is_not_quite_cheap-at-canon
      - equipped-at-canon
      - no_not_available_in_silver-at-canon
      - no_not_full_of_preset_modes-at-canon
      - able_to_do_long_exposures_one-at-canon
      - no_it_is_not_available_in_pink-at-canon
      - no_it_is_not_full_of_artistic_modes-at-canon
      - which_makes_it_good_or_art_school-at-canon
      - camera_is_on_the_expensive_side-at-canon
      - no_it_is_not_equipped_with_many_autofocus_points-at-canon
      - one_nice_thing_is_that_it_is_fully_manual-at-canon
      - available_i_back-at-canon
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
      - one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon
    words:
      - canon
      - eos
  nikon:
    actions:
      - not_really_no-at-nikon
      - nikon_3-at-nikon
      - anything_else-at-nikon
      - light_2-at-nikon
      - one_of_those_mirrorless_cameras
      - available_in_red-at-nikon
      - about_the_nikon
      - can_i_control_everything_manually
      - no_it_is_not_a_mirrorless_camera-at-nikon
      - want_the_nikon_it_is_available-at-nikon
      - available_in_lots_of_colors-at-nikon
      - one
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
      - available_i_back-at-nikon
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
      - available_fine-at-nikon
      - one_nice_thing_is_that_it_is_available_in_black-at-nikon
      - what-at-nikon
      - what_kind_of_photos_do_you_like_to_take-at-nikon
      - no_unfortunately_this_one_is_not-at-nikon
      - camera_is_available_in_red-at-nikon
      - manual_in_black-at-nikon
      - quite_great-at-nikon
      - coming-at-nikon
      - one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon
      - camera_is_very_light-at-nikon
      - no_it_is_not_on_the_expensive_side-at-nikon
      - equipped_with_many_autofocus_points_sony-at-sony
      - expensive_side-at-nikon
      - many_autofocus_points-at-nikon
      - sony_3-at-nikon
      - camera_is_equipped_with_glamour_retouch_effects-at-nikon
      - available_an_pink-at-nikon
      - want_the_canon_it_is_able-at-sony
      - canon_is_the_one-at-canon
      - want_the_canon_it_is_on_the_expensive_side-at-canon
      - let-at-nikon
      - not_suitable_in_white-at-nikon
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
      - nikon_3-at-nikon
      - want_the_canon_it_is_able-at-sony
      - light_2-at-nikon
      - available_silver-at-nikon
      - canon_is_the_one-at-canon
      - want_the_nikon_it_is_available-at-nikon
      - camera_is_all_in_red-at-nikon
      - no_it_is_not_quite_heavy-at-nikon
      - available_in_purple-at-nikon
      - not_really_no-at-nikon
      - no_it_is_not_equipped_with_a_bulb_mode-at-nikon
      - no_it_is_not_great_at_high_iso-at-nikon
      - available_i_back-at-nikon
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
      - no_unfortunately_this_one_is_not_quite_heavy-at-nikon
      - available_fine-at-nikon
      - one_nice_thing_is_that_it_is_available_in_black-at-nikon
      - what-at-nikon
      - let-at-nikon
      - what_kind_of_photos_do_you_like_to_take-at-nikon
      - no_unfortunately_this_one_is_not-at-nikon
      - camera_is_available_in_red-at-nikon
      - not_suitable_in_white-at-nikon
      - manual_in_black-at-nikon
      - quite_great-at-nikon
      - coming-at-nikon
      - one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon
      - camera_is_very_light-at-nikon
      - no_it_is_not_on_the_expensive_side-at-nikon
      - want_the_sony_it_is_fully_manual-at-sony
      - equipped_with_many_autofocus_points_sony-at-sony
      - expensive_side-at-nikon
      - many_autofocus_points-at-nikon
      - sony_3-at-nikon
      - camera_is_equipped_with_glamour_retouch_effects-at-nikon
      - available_an_pink-at-nikon
    words:
      - nikon
      - coolpix
      - available
  sony:
    actions:
      - not_really_no-at-sony
      - sony_3-at-sony
      - anything_else-at-sony
      - no_not_equipped_with_glamour_retouch_effects-at-sony
      - equipped_with_many_autofocus_points-at-sony
      - about_the_sony
      - alpha
      - no_it_is_not_great_at_high_iso-at-sony
      - able_to_do_long_exposures_one-at-sony
      - point_and_shoot
      - no_it_is_not_available-at-sony
      - light_2-at-sony
      - no_unfortunately_this_one_is_not_quite_heavy-at-sony
      - tell_me_about_2
      - available_silver-at-sony
      - quite_cheap-at-sony
      - retouch
      - full_of_artistic_modes_which_makes_it_great-at-sony
      - no_it_is_not_a_dslr-at-sony
      - tell_he_about
      - come_in_purple
      - not_suitable_in_white-at-sony
      - fully_manual_if_you_want-at-sony
      - available-at-sony
      - mirrorless_camera-at-sony
      - no_not_available_in_lots_of_colors-at-sony
      - available_in_white-at-sony
      - no_know_available-at-sony
      - one_is_full_of_preset_modes-at-sony
      - no_it_is_not_a_point_and_shoot_camera-at-sony
      - no_it_is_not_on_the_expensive_side-at-sony
      - no_it_is_not_available_in_red-at-sony
      - what-at-sony
      - no_unfortunately_this_one_is_not-at-sony
      - no_it_is_not_quite_heavy-at-sony
      - one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony
      - full_of_preset_modes_which_makes-at-sony
      - no_not_a_full_frame_camera-at-sony
      - camera_is_very_light-at-sony
      - nikon_is_the_one_that_is_equipped_with_glamour-at-nikon
      - nikon_3-at-sony
      - expensive_side-at-sony
      - available_i_back-at-sony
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
      - one_3-at-sony
      - want_the_canon_it_is_able-at-canon
      - dslr_one-at-sony
      - what_kind_of_photos_do_you_like_to_take-at-sony
      - lot_really_no-at-sony
      - available_fine-at-sony
      - take_your_fine-at-sony
    triggers:
      - about_the_sony
      - light_2-at-sony
      - sony_3-at-sony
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
      - no_know_available-at-sony
      - quite_cheap-at-sony
      - no_it_is_not_available_in_pink-at-sony
      - canon_fully_manual_if_you_want-at-canon
      - no_it_is_not_a_point_and_shoot_camera-at-sony
      - no_it_is_not_available-at-sony
      - let-at-sony
      - no_it_is_not_on_the_expensive_side-at-sony
      - no_it_is_not_available_in_red-at-sony
      - what-at-sony
      - no_unfortunately_this_one_is_not-at-sony
      - no_it_is_not_quite_heavy-at-sony
      - one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony
      - full_of_preset_modes_which_makes-at-sony
      - no_not_a_full_frame_camera-at-sony
      - take_your_fine-at-sony
      - camera_is_very_light-at-sony
      - one_3-at-sony
      - nikon_is_the_one_that_is_equipped_with_glamour-at-nikon
      - nikon_3-at-sony
      - want_the_canon_it_is_able-at-canon
      - expensive_side-at-sony
      - available_i_back-at-sony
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
    support: 683
    probability: 0.5793
    alternatives: {let-at-counter: 0.1603, let-at-canon: 0.0237, let-at-sony: 0.0212, how_can_i_help-at-middle: 0.0136}
    source: compiled
    evidence: [camera-shop-0-000002#2, camera-shop-0-000004#3, camera-shop-0-000006#2]
  - rule: IF customer thank THEN say thanks_2-at-canon
    support: 378
    probability: 0.327
    alternatives: {thanks_2-at-sony: 0.3166, thanks_2-at-nikon: 0.2993, coming-at-canon: 0.0052, think_for_stopping-at-sony: 0.0043}
    source: compiled
    evidence: [camera-shop-0-000001#10, camera-shop-0-000002#11, camera-shop-0-000003#5]
  - rule: IF customer hi_or_hello THEN say how_can_i_help-at-middle
    support: 1069
    probability: 0.9336
    alternatives: {let-at-middle: 0.0114, sony_3-at-sony: 0.0044, time-at-nikon: 0.0044, canon_2-at-canon: 0.0035}
    source: compiled
    evidence: [camera-shop-0-000000#1, camera-shop-0-000001#1, camera-shop-0-000002#1]
  - rule: IF customer think_about THEN say time-at-canon
    support: 258
    probability: 0.3496
    alternatives: {time-at-sony: 0.3144, time-at-nikon: 0.3089, counter-at-sony: 0.0041, take_your_fine-at-sony: 0.0041}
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
  - rule: IF customer about_the_nikon THEN say nikon_3-at-nikon
    support: 277
    probability: 0.8549
    alternatives: {one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon: 0.0463, sony_3-at-sony: 0.0278, sony_3-at-nikon: 0.0247, canon_2-at-nikon: 0.0185}
    source: compiled
    evidence: [camera-shop-0-000003#3, camera-shop-0-000006#4, camera-shop-0-000017#1]
  - rule: IF customer about THEN say canon_2-at-canon
    support: 287
    probability: 0.8804
    alternatives: {nikon_3-at-canon: 0.0215, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.0215, sony_3-at-canon: 0.0215, sony_3-at-sony: 0.0184}
    source: compiled
    evidence: [camera-shop-0-000000#3, camera-shop-0-000028#15, camera-shop-0-000029#2]
  - rule: IF customer thank_much_or_excuse_or_snapshots THEN say how_can_i_help-at-middle
    support: 32
    probability: 0.1275
    alternatives: {let-at-middle: 0.0956, thanks_2-at-canon: 0.0598, thanks_2-at-nikon: 0.0478, thanks_2-at-sony: 0.0438}
    source: compiled
    evidence: [camera-shop-0-000003#4, camera-shop-0-000007#28, camera-shop-0-000015#1]
  - rule: IF customer about_the_sony THEN say sony_3-at-sony
    support: 249
    probability: 0.8799
    alternatives: {nikon_3-at-sony: 0.0353, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony: 0.0353, canon_2-at-sony: 0.0177, let_me_retouch-at-sony: 0.0106}
    source: compiled
    evidence: [camera-shop-0-000001#6, camera-shop-0-000004#8, camera-shop-0-000008#4]
  - rule: IF customer point_and_shoot THEN say point_and_shoot_camera-at-nikon
    support: 73
    probability: 0.2684
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-sony: 0.2537, no_it_is_not_a_point_and_shoot_camera-at-canon: 0.1728, not_really_no-at-sony: 0.1507, not_really_no-at-canon: 0.1066}
    source: compiled
    evidence: [camera-shop-0-000002#8, camera-shop-0-000007#9, camera-shop-0-000007#14]
  - rule: IF customer how_autofocus THEN say equipped_with_many_autofocus_points-at-nikon
    support: 70
    probability: 0.2692
    alternatives: {equipped_with_many_autofocus_points-at-sony: 0.2615, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.2385, not_really_no-at-canon: 0.1731, equipped_with_many_autofocus_points-at-canon: 0.0192}
    source: compiled
    evidence: [camera-shop-0-000004#4, camera-shop-0-000005#10, camera-shop-0-000007#13]
  - rule: IF customer retouch THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 64
    probability: 0.2656
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-sony: 0.2282, no_not_equipped_with_glamour_retouch_effects-at-canon: 0.2116, not_really_no-at-canon: 0.1286, not_really_no-at-sony: 0.1245}
    source: compiled
    evidence: [camera-shop-0-000007#22, camera-shop-0-000007#29, camera-shop-0-000007#35]
  - rule: IF customer iso THEN say great_at_high_iso-at-canon
    support: 63
    probability: 0.352
    alternatives: {no_it_is_not_great_at_high_iso-at-sony: 0.2179, no_it_is_not_great_at_high_iso-at-nikon: 0.1676, not_really_no-at-sony: 0.1453, not_really_no-at-nikon: 0.095}
    source: compiled
    evidence: [camera-shop-0-000012#5, camera-shop-0-000015#4, camera-shop-0-000016#18]
  - rule: IF customer ll THEN say counter-at-nikon
    support: 167
    probability: 0.933
    alternatives: {counter-at-sony: 0.0391, counter-at-canon: 0.0168, how_can_i_help-at-middle: 0.0112}
    source: compiled
    evidence: [camera-shop-0-000002#10, camera-shop-0-000021#12, camera-shop-0-000026#15]
  - rule: IF customer artistic_modes THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 53
    probability: 0.3232
    alternatives: {full_of_artistic_modes_which_makes_it_great-at-sony: 0.2134, no_it_is_not_full_of_artistic_modes-at-canon: 0.189, not_really_no-at-canon: 0.128, not_really_no-at-nikon: 0.128}
    source: compiled
    evidence: [camera-shop-0-000001#8, camera-shop-0-000007#34, camera-shop-0-000014#4]
  - rule: IF customer one THEN say not_really_no-at-nikon
    support: 39
    probability: 0.4062
    alternatives: {now-at-nikon: 0.0521, no_it_is_not_a_dslr-at-nikon: 0.0417, no_it_is_not_quite_heavy-at-nikon: 0.0417, not_really_no-at-sony: 0.0417}
    source: compiled
    evidence: [camera-shop-0-000003#2, camera-shop-0-000022#13, camera-shop-0-000026#1]
  - rule: IF customer can_long_exposure THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 56
    probability: 0.3457
    alternatives: {able_to_do_long_exposures_one-at-canon: 0.2716, able_to_do_long_exposures_one-at-sony: 0.2716, not_really_no-at-nikon: 0.0988, no_it_is_not_able_to_do_long_exposures-at-canon: 0.0123}
    source: compiled
    evidence: [camera-shop-0-000028#9, camera-shop-0-000044#4, camera-shop-0-000058#9]
  - rule: IF customer ll_canon THEN say counter-at-canon
    support: 145
    probability: 0.9236
    alternatives: {counter-at-nikon: 0.0382, counter-at-sony: 0.0255, great_ring_you_but_at_the_counter-at-canon: 0.0127}
    source: compiled
    evidence: [camera-shop-0-000008#9, camera-shop-0-000009#12, camera-shop-0-000034#4]
  - rule: IF customer look THEN say let_me_know-at-middle
    support: 105
    probability: 0.7095
    alternatives: {let_me_know-at-counter: 0.1554, how_can_i_help-at-middle: 0.027, not_really_no-at-nikon: 0.0203, thanks_2-at-canon: 0.0203}
    source: compiled
    evidence: [camera-shop-0-000009#2, camera-shop-0-000012#3, camera-shop-0-000016#2]
  - rule: IF customer come_in_purple THEN say available_in_purple-at-nikon
    support: 38
    probability: 0.2452
    alternatives: {no_it_is_not_available-at-canon: 0.2452, no_it_is_not_available-at-sony: 0.2, not_really_no-at-sony: 0.1161, not_really_no-at-canon: 0.071}
    source: compiled
    evidence: [camera-shop-0-000007#36, camera-shop-0-000008#5, camera-shop-0-000018#3]
  - rule: IF customer buy THEN say counter-at-sony
    support: 132
    probability: 0.9362
    alternatives: {excellent_choice_let_s_go-at-sony: 0.0355, counter-at-canon: 0.0142, counter-at-nikon: 0.0142}
    source: compiled
    evidence: [camera-shop-0-000006#11, camera-shop-0-000016#26, camera-shop-0-000051#9]
  - rule: IF customer no_idea_yet_or_not_sure THEN say let-at-middle
    support: 43
    probability: 0.3805
    alternatives: {let-at-nikon: 0.0796, let-at-canon: 0.0619, let-at-counter: 0.0531, canon_2-at-canon: 0.0354}
    source: compiled
    evidence: [camera-shop-0-000007#40, camera-shop-0-000067#2, camera-shop-0-000077#4]
  - rule: IF customer light THEN say light_2-at-sony
    support: 39
    probability: 0.3047
    alternatives: {light_2-at-nikon: 0.25, no_not_very_light-at-canon: 0.2188, not_really_no-at-canon: 0.1641, anything_else-at-canon: 0.0156}
    source: compiled
    evidence: [camera-shop-0-000002#5, camera-shop-0-000022#28, camera-shop-0-000038#9]
  - rule: IF customer preset_modes THEN say one_is_full_of_preset_modes-at-sony
    support: 45
    probability: 0.3571
    alternatives: {one_is_full_of_preset_modes-at-nikon: 0.3413, not_really_no-at-canon: 0.1349, no_not_full_of_preset_modes-at-canon: 0.127, full_of_preset_modes_which_makes-at-sony: 0.0238}
    source: compiled
    evidence: [camera-shop-0-000006#6, camera-shop-0-000026#5, camera-shop-0-000049#6]
  - rule: IF customer control_manually_on_this_one THEN say fully_manual_if_you_want-at-canon
    support: 45
    probability: 0.3169
    alternatives: {no_not_fully_manual_if_you_want-at-nikon: 0.3099, fully_manual_if_you_want-at-sony: 0.2676, not_really_no-at-nikon: 0.0775, fully_manual_if_you_want-at-nikon: 0.0141}
    source: compiled
    evidence: [camera-shop-0-000005#14, camera-shop-0-000013#4, camera-shop-0-000016#10]
  - rule: IF customer come_in_pink THEN say available_in_pink-at-nikon
    support: 38
    probability: 0.314
    alternatives: {no_it_is_not_available_in_pink-at-canon: 0.2479, no_it_is_not_available_in_pink-at-sony: 0.1983, not_really_no-at-sony: 0.124, not_really_no-at-canon: 0.1157}
    source: compiled
    evidence: [camera-shop-0-000007#21, camera-shop-0-000029#9, camera-shop-0-000045#10]
  - rule: IF customer scene_modes THEN say no_not_full_of_preset_modes-at-canon
    support: 45
    probability: 0.3659
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.2683, one_is_full_of_preset_modes-at-nikon: 0.2602, not_really_no-at-canon: 0.0488, one_is_full_of_preset_modes-at-canon: 0.0244}
    source: compiled
    evidence: [camera-shop-0-000007#20, camera-shop-0-000022#23, camera-shop-0-000028#5]
  - rule: IF customer full_frame_sensor THEN say no_not_a_full_frame_camera-at-sony
    support: 38
    probability: 0.3519
    alternatives: {full_frame_camera-at-canon: 0.2315, no_not_a_full_frame_camera-at-nikon: 0.213, not_really_no-at-sony: 0.1019, not_really_no-at-nikon: 0.0833}
    source: compiled
    evidence: [camera-shop-0-000029#4, camera-shop-0-000039#6, camera-shop-0-000049#16]
  - rule: IF customer help_or_high_or_osaka THEN say how_can_i_help-at-middle
    support: 22
    probability: 0.2619
    alternatives: {time-at-canon: 0.131, let-at-middle: 0.0714, not_really_no-at-canon: 0.0714, anything_else-at-nikon: 0.0476}
    source: compiled
    evidence: [camera-shop-0-000004#1, camera-shop-0-000017#2, camera-shop-0-000049#9]
  - rule: IF customer expensive_or_sony THEN say not_really_no-at-sony
    support: 22
    probability: 0.2529
    alternatives: {not_really_no-at-nikon: 0.2184, expensive_side-at-canon: 0.1264, no_unfortunately_this_one_is_not-at-sony: 0.0575, not_really_no-at-canon: 0.046}
    source: compiled
    evidence: [camera-shop-0-000012#6, camera-shop-0-000013#6, camera-shop-0-000022#17]
  - rule: IF customer red THEN say no_it_is_not_available_in_red-at-canon
    support: 27
    probability: 0.25
    alternatives: {available_in_red-at-nikon: 0.2222, no_it_is_not_available_in_red-at-sony: 0.2222, not_really_no-at-canon: 0.1389, not_really_no-at-sony: 0.1389}
    source: compiled
    evidence: [camera-shop-0-000007#32, camera-shop-0-000042#17, camera-shop-0-000049#17]
  - rule: IF customer come_in_silver THEN say available_silver-at-sony
    support: 34
    probability: 0.3469
    alternatives: {available_silver-at-nikon: 0.3061, no_not_available_in_silver-at-canon: 0.2551, not_really_no-at-canon: 0.0918}
    source: compiled
    evidence: [camera-shop-0-000007#8, camera-shop-0-000007#26, camera-shop-0-000022#21]
  - rule: IF customer come_in_white THEN say no_not_available_in_white-at-nikon
    support: 32
    probability: 0.3441
    alternatives: {no_not_available_in_white-at-canon: 0.1935, available_in_white-at-sony: 0.172, not_really_no-at-canon: 0.1183, not_really_no-at-nikon: 0.0968}
    source: compiled
    evidence: [camera-shop-0-000029#11, camera-shop-0-000045#14, camera-shop-0-000108#3]
  - rule: IF customer can_i_control_everything_manually THEN say fully_manual_if_you_want-at-sony
    support: 35
    probability: 0.3646
    alternatives: {fully_manual_if_you_want-at-canon: 0.25, not_really_no-at-nikon: 0.25, no_not_fully_manual_if_you_want-at-nikon: 0.1146, fully_manual_if_you_want-at-nikon: 0.0208}
    source: compiled
    evidence: [camera-shop-0-000005#6, camera-shop-0-000049#4, camera-shop-0-000091#6]
  - rule: IF customer canon_eos THEN say expensive_side-at-canon
    support: 12
    probability: 0.3636
    alternatives: {available-at-canon: 0.1515, no_not_available_in_white-at-canon: 0.0909, not_really_no-at-canon: 0.0909, lot_really_no-at-canon: 0.0606}
    source: compiled
    evidence: [camera-shop-0-000002#7, camera-shop-0-000094#10, camera-shop-0-000094#12]
  - rule: IF customer modes THEN say not_really_no-at-canon
    support: 34
    probability: 0.4359
    alternatives: {one_is_full_of_preset_modes-at-nikon: 0.1795, one_is_full_of_preset_modes-at-sony: 0.1154, no_not_full_of_preset_modes-at-canon: 0.1026, not_really_no-at-nikon: 0.0513}
    source: compiled
    evidence: [camera-shop-0-000001#5, camera-shop-0-000029#3, camera-shop-0-000077#16]
  - rule: IF customer how_much THEN say quite_cheap-at-nikon
    support: 21
    probability: 0.3182
    alternatives: {no_it_is_not_quite_cheap-at-canon: 0.2273, quite_cheap-at-sony: 0.2121, not_really_no-at-canon: 0.1818, time-at-nikon: 0.0303}
    source: compiled
    evidence: [camera-shop-0-000022#25, camera-shop-0-000031#8, camera-shop-0-000053#13]
  - rule: IF customer dslr_camera THEN say no_it_is_not_a_dslr-at-sony
    support: 18
    probability: 0.2466
    alternatives: {not_really_no-at-sony: 0.2192, dslr_one-at-canon: 0.1918, no_it_is_not_a_dslr-at-nikon: 0.1918, not_really_no-at-nikon: 0.0959}
    source: compiled
    evidence: [camera-shop-0-000007#31, camera-shop-0-000010#9, camera-shop-0-000052#8]
  - rule: IF customer black THEN say available-at-canon
    support: 34
    probability: 0.425
    alternatives: {available-at-nikon: 0.3625, available-at-sony: 0.1875, available_fine-at-nikon: 0.025}
    source: compiled
    evidence: [camera-shop-0-000022#11, camera-shop-0-000022#16, camera-shop-0-000105#16]
  - rule: IF customer alpha THEN say anything_else-at-sony
    support: 3
    probability: 0.1111
    alternatives: {nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.1111, not_really_no-at-sony: 0.1111, available-at-sony: 0.0741, equipped_with_glamour_retouch_effects-at-nikon: 0.0741}
    source: compiled
    evidence: [camera-shop-0-000009#11, camera-shop-0-000010#5, camera-shop-0-000099#7]
  - rule: IF customer one_2 THEN say quite_cheap-at-sony
    support: 29
    probability: 0.3671
    alternatives: {no_it_is_not_quite_cheap-at-canon: 0.2405, not_really_no-at-canon: 0.2025, quite_cheap-at-nikon: 0.1899}
    source: compiled
    evidence: [camera-shop-0-000021#11, camera-shop-0-000048#4, camera-shop-0-000079#14]
  - rule: IF customer mirrorless_cameras THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.2794
    alternatives: {no_it_is_not_a_mirrorless_camera-at-nikon: 0.2647, no_it_is_not_a_mirrorless_camera-at-canon: 0.2206, not_really_no-at-canon: 0.1765, not_really_no-at-nikon: 0.0588}
    source: compiled
    evidence: [camera-shop-0-000007#16, camera-shop-0-000016#14, camera-shop-0-000018#4]
  - rule: IF customer one_expensive THEN say expensive_side-at-canon
    support: 21
    probability: 0.3231
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.2, no_unfortunately_this_one_is_not-at-sony: 0.1385, no_it_is_not_on_the_expensive_side-at-sony: 0.1231, no_unfortunately_this_one_is_not-at-nikon: 0.0462}
    source: compiled
    evidence: [camera-shop-0-000007#30, camera-shop-0-000042#15, camera-shop-0-000077#14]
  - rule: IF customer full_frame THEN say full_frame_camera-at-canon
    support: 27
    probability: 0.3971
    alternatives: {no_not_a_full_frame_camera-at-nikon: 0.1912, not_really_no-at-nikon: 0.1912, no_not_a_full_frame_camera-at-sony: 0.1176, not_really_no-at-sony: 0.1029}
    source: compiled
    evidence: [camera-shop-0-000007#38, camera-shop-0-000107#7, camera-shop-0-000184#10]
  - rule: IF customer control_manually_on_the_canon THEN say fully_manual_if_you_want-at-canon
    support: 40
    probability: 0.7547
    alternatives: {fully_manual_if_you_want-at-sony: 0.2075, not_really_no-at-nikon: 0.0377}
    source: compiled
    evidence: [camera-shop-0-000025#9, camera-shop-0-000027#2, camera-shop-0-000037#7]
  - rule: IF customer modes_on_the_nikon THEN say one_is_full_of_preset_modes-at-nikon
    support: 57
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer high_iso THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 22
    probability: 0.3729
    alternatives: {not_really_no-at-sony: 0.1864, great_at_high_iso-at-canon: 0.1525, not_really_no-at-nikon: 0.1525, no_it_is_not_great_at_high_iso-at-nikon: 0.1356}
    source: compiled
    evidence: [camera-shop-0-000005#8, camera-shop-0-000053#9, camera-shop-0-000082#5]
  - rule: IF customer come_in_different_colors THEN say available_in_lots_of_colors-at-nikon
    support: 22
    probability: 0.4231
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.2115, no_not_available_in_lots_of_colors-at-sony: 0.1538, not_really_no-at-canon: 0.1154, not_really_no-at-sony: 0.0962}
    source: compiled
    evidence: [camera-shop-0-000025#3, camera-shop-0-000042#7, camera-shop-0-000067#4]
  - rule: IF customer nikon_a_point_and_shoot THEN say point_and_shoot_camera-at-nikon
    support: 53
    probability: 0.9636
    alternatives: {point_and_shot_camera-at-nikon: 0.0364}
    source: compiled
    evidence: [camera-shop-0-000007#24, camera-shop-0-000025#8, camera-shop-0-000054#5]
  - rule: IF customer modes_on_the_sony THEN say one_is_full_of_preset_modes-at-sony
    support: 47
    probability: 0.8545
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.0727, not_really_no-at-canon: 0.0364, one_is_full_of_preset_modes-at-nikon: 0.0364}
    source: compiled
    evidence: [camera-shop-0-000069#4, camera-shop-0-000082#7, camera-shop-0-000137#2]
  - rule: IF customer iso_on_this_canon THEN say great_at_high_iso-at-canon
    support: 48
    probability: 0.96
    alternatives: {no_it_is_not_great_at_high_iso-at-sony: 0.04}
    source: compiled
    evidence: [camera-shop-0-000019#2, camera-shop-0-000039#3, camera-shop-0-000045#8]
  - rule: IF customer can_long_exposure_canon THEN say able_to_do_long_exposures_one-at-canon
    support: 39
    probability: 0.8478
    alternatives: {able_to_do_long_exposures_one-at-sony: 0.0652, equipped-at-canon: 0.0435, no_it_is_not_able_to_do_long_exposures-at-nikon: 0.0435}
    source: compiled
    evidence: [camera-shop-0-000049#8, camera-shop-0-000102#6, camera-shop-0-000117#11]
  - rule: IF customer art_filters_on_this_one THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 12
    probability: 0.2667
    alternatives: {full_of_artistic_modes_which_makes_it_great-at-sony: 0.2444, not_really_no-at-canon: 0.1778, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1333, not_really_no-at-nikon: 0.0889}
    source: compiled
    evidence: [camera-shop-0-000079#4, camera-shop-0-000130#5, camera-shop-0-000187#16]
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
  - rule: IF customer tell_me_about THEN say nikon_3-at-nikon
    support: 17
    probability: 0.5
    alternatives: {canon_2-at-canon: 0.1765, sony_3-at-sony: 0.1471, how_can_i_help-at-middle: 0.0588, let_me_know-at-middle: 0.0588}
    source: compiled
    evidence: [camera-shop-0-000028#12, camera-shop-0-000075#7, camera-shop-0-000180#2]
  - rule: IF customer can_it_do_long_exposure THEN say able_to_do_long_exposures_one-at-sony
    support: 35
    probability: 0.875
    alternatives: {no_it_is_not_able_to_do_long_exposures-at-nikon: 0.075, able_to_do_long_exposures_one-at-canon: 0.05}
    source: compiled
    evidence: [camera-shop-0-000002#4, camera-shop-0-000005#3, camera-shop-0-000097#5]
  - rule: IF customer black_2 THEN say available-at-sony
    support: 18
    probability: 0.5806
    alternatives: {available-at-canon: 0.2258, available-at-nikon: 0.129, available_fine-at-sony: 0.0645}
    source: compiled
    evidence: [camera-shop-0-000005#11, camera-shop-0-000031#10, camera-shop-0-000066#7]
  - rule: IF customer one_of_those_mirrorless_cameras THEN say mirrorless_camera-at-sony
    support: 17
    probability: 0.4722
    alternatives: {not_really_no-at-nikon: 0.3056, no_it_is_not_a_mirrorless_camera-at-nikon: 0.1389, not_really_no-at-canon: 0.0833}
    source: compiled
    evidence: [camera-shop-0-000006#10, camera-shop-0-000009#8, camera-shop-0-000022#12]
  - rule: IF customer weigh_a_lot THEN say no_it_is_not_quite_heavy-at-nikon
    support: 10
    probability: 0.2273
    alternatives: {not_really_no-at-nikon: 0.2273, quite_heavy-at-canon: 0.2273, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.1364, no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.1136}
    source: compiled
    evidence: [camera-shop-0-000105#42, camera-shop-0-000144#14, camera-shop-0-000238#27]
  - rule: IF customer how_autofocus_on_the_nikon THEN say equipped_with_many_autofocus_points-at-nikon
    support: 40
    probability: 0.9524
    alternatives: {equipped_with_many_autofocus_points-at-sony: 0.0476}
    source: compiled
    evidence: [camera-shop-0-000000#4, camera-shop-0-000115#4, camera-shop-0-000118#3]
  - rule: IF customer what_colors_come THEN say no_not_available_in_lots_of_colors-at-sony
    support: 13
    probability: 0.325
    alternatives: {not_really_no-at-sony: 0.275, available_in_lots_of_colors-at-nikon: 0.225, no_not_available_in_lots_of_colors-at-canon: 0.1, not_really_no-at-canon: 0.075}
    source: compiled
    evidence: [camera-shop-0-000048#6, camera-shop-0-000088#15, camera-shop-0-000105#14]
  - rule: IF customer alpha_2 THEN say full_of_artistic_modes_which_makes_it_great-at-sony
    support: 28
    probability: 0.9032
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.0968}
    source: compiled
    evidence: [camera-shop-0-000016#9, camera-shop-0-000086#5, camera-shop-0-000086#14]
  - rule: IF customer something_camera_instead THEN say sony_it_is_available_in_white-at-sony
    support: 20
    probability: 0.5128
    alternatives: {want_the_nikon_it_is_available-at-nikon: 0.2821, sony_is_the_one-at-sony: 0.0769, want_the_canon-at-canon: 0.0769, canon_is_the_one-at-canon: 0.0513}
    source: compiled
    evidence: [camera-shop-0-000025#4, camera-shop-0-000077#19, camera-shop-0-000223#4]
  - rule: IF customer come_in_silver_2 THEN say no_not_available_in_silver-at-canon
    support: 12
    probability: 0.4286
    alternatives: {available_silver-at-nikon: 0.2857, available_silver-at-sony: 0.0714, no_not_very_light-at-canon: 0.0714, not_really_no-at-canon: 0.0714}
    source: compiled
    evidence: [camera-shop-0-000028#16, camera-shop-0-000049#19, camera-shop-0-000187#6]
  - rule: IF customer nikon_retouching THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 35
    probability: 0.9459
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-nikon: 0.0541}
    source: compiled
    evidence: [camera-shop-0-000056#7, camera-shop-0-000197#12, camera-shop-0-000199#4]
  - rule: IF customer full_frame_eos THEN say full_frame_camera-at-canon
    support: 32
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer tell_me_about_2 THEN say sony_3-at-sony
    support: 15
    probability: 0.5
    alternatives: {canon_2-at-canon: 0.2333, nikon_3-at-nikon: 0.2, how_can_i_help-at-middle: 0.0667}
    source: compiled
    evidence: [camera-shop-0-000067#3, camera-shop-0-000080#7, camera-shop-0-000148#4]
  - rule: IF customer art_filters_on_the_canon THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 29
    probability: 0.8286
    alternatives: {not_really_no-at-canon: 0.1714}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer something_dslr_instead THEN say want_the_nikon_it_is_available-at-nikon
    support: 14
    probability: 0.5385
    alternatives: {sony_is_the_one-at-sony: 0.1538, want_the_canon-at-canon: 0.1538, canon_is_the_one-at-canon: 0.0769, dslr_one-at-canon: 0.0769}
    source: compiled
    evidence: [camera-shop-0-000011#9, camera-shop-0-000086#12, camera-shop-0-000161#7]
  - rule: IF customer nikon THEN say quite_cheap-at-nikon
    support: 26
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000081#3, camera-shop-0-000136#3, camera-shop-0-000158#4]
  - rule: IF customer version_or_shoot_afternoon THEN say how_can_i_help-at-middle
    support: 18
    probability: 0.7826
    alternatives: {anything_else-at-sony: 0.1304, anything_else-at-nikon: 0.087}
    source: compiled
    evidence: [camera-shop-0-000075#8, camera-shop-0-000133#13, camera-shop-0-000159#1]
  - rule: IF customer black_3 THEN say available-at-nikon
    support: 8
    probability: 0.25
    alternatives: {available-at-canon: 0.1562, available-at-sony: 0.1562, available_in_red-at-nikon: 0.1562, no_it_is_not_available_in_red-at-canon: 0.0938}
    source: compiled
    evidence: [camera-shop-0-000002#6, camera-shop-0-000007#12, camera-shop-0-000194#13]
  - rule: IF customer thank_2 THEN say thanks_2-at-canon
    support: 6
    probability: 0.3
    alternatives: {thanks_2-at-nikon: 0.3, thanks_2-at-sony: 0.25, how_can_i_help-at-middle: 0.15}
    source: compiled
    evidence: [camera-shop-0-000050#2, camera-shop-0-000177#22, camera-shop-0-000206#8]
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
  - rule: IF customer sony_2 THEN say light_2-at-sony
    support: 25
    probability: 0.9259
    alternatives: {time-at-sony: 0.0741}
    source: compiled
    evidence: [camera-shop-0-000000#7, camera-shop-0-000054#4, camera-shop-0-000081#7]
  - rule: IF customer bulb_mode THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.2857
    alternatives: {not_really_no-at-sony: 0.2143, equipped-at-canon: 0.1786, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1786, not_really_no-at-nikon: 0.1429}
    source: compiled
    evidence: [camera-shop-0-000027#3, camera-shop-0-000086#26, camera-shop-0-000105#10]
  - rule: IF customer more_available THEN say want_the_nikon_it_is_available-at-nikon
    support: 26
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000007#17, camera-shop-0-000049#15, camera-shop-0-000067#8]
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
  - rule: IF customer camera_mirrorless THEN say how_can_i_help-at-middle
    support: 6
    probability: 0.4
    alternatives: {not_really_no-at-nikon: 0.2, mirrorless_camera-at-sony: 0.1333, no_it_is_not_a_mirrorless_camera-at-canon: 0.1333, not_really_no-at-sony: 0.1333}
    source: compiled
    evidence: [camera-shop-0-000038#5, camera-shop-0-000082#8, camera-shop-0-000138#1]
  - rule: IF customer much THEN say thanks_2-at-sony
    support: 13
    probability: 0.4815
    alternatives: {thanks_2-at-nikon: 0.3704, thanks_2-at-canon: 0.1481}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000160#12, camera-shop-0-000166#12]
  - rule: IF customer bulb THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 12
    probability: 0.5455
    alternatives: {equipped-at-canon: 0.3182, not_really_no-at-sony: 0.1364}
    source: compiled
    evidence: [camera-shop-0-000244#9, camera-shop-0-000245#5, camera-shop-0-000320#8]
  - rule: IF customer canon THEN say quite_heavy-at-canon
    support: 19
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000014#8, camera-shop-0-000098#6, camera-shop-0-000103#6]
  - rule: IF customer can_that_one_do_long_exposure THEN say able_to_do_long_exposures_one-at-sony
    support: 11
    probability: 0.55
    alternatives: {able_to_do_long_exposures_one-at-canon: 0.35, no_it_is_not_able_to_do_long_exposures-at-nikon: 0.1}
    source: compiled
    evidence: [camera-shop-0-000026#4, camera-shop-0-000054#6, camera-shop-0-000062#20]
  - rule: IF customer dslr THEN say dslr_one-at-canon
    support: 11
    probability: 0.5789
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.2105, no_it_is_not_a_dslr-at-nikon: 0.1053, not_really_no-at-sony: 0.1053}
    source: compiled
    evidence: [camera-shop-0-000062#13, camera-shop-0-000083#5, camera-shop-0-000101#5]
  - rule: IF customer come_in_silver_3 THEN say available_silver-at-nikon
    support: 15
    probability: 0.6522
    alternatives: {available_silver-at-sony: 0.2609, not_really_no-at-canon: 0.087}
    source: compiled
    evidence: [camera-shop-0-000005#13, camera-shop-0-000159#4, camera-shop-0-000185#8]
  - rule: IF customer can_the_canon_eos_do_beauty_retouching THEN say no_not_equipped_with_glamour_retouch_effects-at-canon
    support: 16
    probability: 0.7273
    alternatives: {not_really_no-at-canon: 0.2727}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer modes_on_the_eos THEN say no_not_full_of_preset_modes-at-canon
    support: 13
    probability: 0.65
    alternatives: {not_really_no-at-canon: 0.25, one_is_full_of_preset_modes-at-sony: 0.1}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer canon_a_dslr THEN say dslr_one-at-canon
    support: 23
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer weigh_a_lot_2 THEN say quite_heavy-at-canon
    support: 9
    probability: 0.4286
    alternatives: {not_really_no-at-sony: 0.2857, no_it_is_not_quite_heavy-at-sony: 0.1429, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.1429}
    source: compiled
    evidence: [camera-shop-0-000021#6, camera-shop-0-000123#9, camera-shop-0-000282#4]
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
  - rule: IF customer come_in_different_colors_2 THEN say not_really_no-at-canon
    support: 8
    probability: 0.4
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.3, no_not_available_in_lots_of_colors-at-sony: 0.3}
    source: compiled
    evidence: [camera-shop-0-000010#11, camera-shop-0-000027#4, camera-shop-0-000107#8]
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
    support: 10
    probability: 0.8333
    alternatives: {nikon_3-at-nikon: 0.1667}
    source: compiled
    evidence: [camera-shop-0-000052#1, camera-shop-0-000106#1, camera-shop-0-000194#23]
  - rule: IF customer nikon_come_in_red THEN say available_in_red-at-nikon
    support: 13
    probability: 0.7647
    alternatives: {no_it_is_not_available_in_red-at-sony: 0.1176, not_really_no-at-sony: 0.1176}
    source: compiled
    evidence: [camera-shop-0-000042#6, camera-shop-0-000114#4, camera-shop-0-000176#3]
  - rule: IF customer can_i_get_this_nikon THEN say available-at-nikon
    support: 12
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer sony_mirrorless THEN say mirrorless_camera-at-sony
    support: 19
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000044#6, camera-shop-0-000190#12, camera-shop-0-000221#17]
  - rule: IF customer sony_come_in_pink THEN say no_it_is_not_available_in_pink-at-sony
    support: 9
    probability: 0.6
    alternatives: {available_in_pink-at-nikon: 0.2667, no_it_is_not_available_in_pink-at-canon: 0.1333}
    source: compiled
    evidence: [camera-shop-0-000128#3, camera-shop-0-000195#3, camera-shop-0-000390#4]
  - rule: IF customer nikon_come_colors THEN say available_in_lots_of_colors-at-nikon
    support: 18
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer want_to_buy_the_eos THEN say counter-at-canon
    support: 10
    probability: 0.7692
    alternatives: {counter-at-nikon: 0.2308}
    source: compiled
    evidence: [camera-shop-0-000085#3, camera-shop-0-000115#11, camera-shop-0-000269#7]
  - rule: IF customer art_filters_on_that_one THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 6
    probability: 0.3
    alternatives: {no_it_is_not_full_of_artistic_modes-at-nikon: 0.25, not_really_no-at-canon: 0.25, full_of_artistic_modes_which_makes_it_great-at-sony: 0.1, not_really_no-at-nikon: 0.1}
    source: compiled
    evidence: [camera-shop-0-000140#4, camera-shop-0-000278#11, camera-shop-0-000390#12]
  - rule: IF customer thank_i_ll_buy THEN say counter-at-canon
    support: 4
    probability: 0.3636
    alternatives: {counter-at-sony: 0.3636, counter-at-nikon: 0.2727}
    source: compiled
    evidence: [camera-shop-0-000093#13, camera-shop-0-000107#12, camera-shop-0-000239#4]
  - rule: IF customer sony_points_and_shoot THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 11
    probability: 0.7857
    alternatives: {not_really_no-at-sony: 0.2143}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000424#5, camera-shop-0-000605#10]
  - rule: IF customer most_right_see_out THEN say how_can_i_help-at-middle
    support: 3
    probability: 0.2727
    alternatives: {let-at-middle: 0.1818, nikon_3-at-nikon: 0.1818, nikon_the_sony_and_the_canon-at-middle: 0.1818, thanks_2-at-sony: 0.1818}
    source: compiled
    evidence: [camera-shop-0-000114#10, camera-shop-0-000324#3, camera-shop-0-000362#16]
  - rule: IF customer mode_one_fine THEN say how_can_i_help-at-middle
    support: 2
    probability: 0.5
    alternatives: {not_suitable_in_white-at-nikon: 0.5}
    source: compiled
    evidence: [camera-shop-0-000022#15, camera-shop-0-000052#11, camera-shop-0-000128#1]
  - rule: IF customer coolpix_a_dslr THEN say no_it_is_not_a_dslr-at-nikon
    support: 13
    probability: 0.8667
    alternatives: {not_really_no-at-nikon: 0.1333}
    source: compiled
    evidence: [camera-shop-0-000057#8, camera-shop-0-000320#4, camera-shop-0-000425#6]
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
  - rule: IF customer white_version THEN say available_in_white-at-sony
    support: 3
    probability: 0.375
    alternatives: {no_not_available_in_white-at-canon: 0.375, no_not_available_in_white-at-nikon: 0.25}
    source: compiled
    evidence: [camera-shop-0-000076#8, camera-shop-0-000362#14, camera-shop-0-000439#11]
  - rule: IF customer one_that_is_more_quite THEN say canon_is_the_one-at-canon
    support: 9
    probability: 0.6
    alternatives: {want_quite_cheap-at-nikon: 0.2667, sony_is_the_one-at-sony: 0.1333}
    source: compiled
    evidence: [camera-shop-0-000094#8, camera-shop-0-000184#8, camera-shop-0-000213#13]
  - rule: IF customer canon_one_of_those_mirrorless_cameras THEN say no_it_is_not_a_mirrorless_camera-at-canon
    support: 7
    probability: 0.7
    alternatives: {not_really_no-at-canon: 0.3}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer points THEN say how_can_i_help-at-middle
    support: 7
    probability: 0.7778
    alternatives: {thanks_2-at-sony: 0.2222}
    source: compiled
    evidence: [camera-shop-0-000006#1, camera-shop-0-000012#1, camera-shop-0-000030#1]
  - rule: IF customer what_colors_does_this_canon_come THEN say no_not_available_in_lots_of_colors-at-canon
    support: 9
    probability: 0.6923
    alternatives: {not_really_no-at-canon: 0.3077}
    source: compiled
    evidence: [camera-shop-0-000094#13, camera-shop-0-000192#8, camera-shop-0-000556#20]
  - rule: IF customer sony_come THEN say available_in_white-at-sony
    support: 10
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000082#6, camera-shop-0-000088#8]
  - rule: IF customer can_i_control_everything_manually_on_the_nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 9
    probability: 0.8182
    alternatives: {not_really_no-at-nikon: 0.1818}
    source: compiled
    evidence: [camera-shop-0-000464#3, camera-shop-0-000504#5, camera-shop-0-000539#7]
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
    probability: 0.0456
    source: compiled
    evidence: [camera-shop-0-000013#5, camera-shop-0-000552#15, camera-shop-0-000612#5]
  - rule: IF customer purple THEN say available_in_purple-at-nikon
    support: 9
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000007#41, camera-shop-0-000026#13, camera-shop-0-000112#3]
  - rule: IF customer one_that_is_more_equipped THEN say want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon
    support: 4
    probability: 0.4444
    alternatives: {nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.3333, equipped_with_glamour_retouch_effects-at-nikon: 0.2222}
    source: compiled
    evidence: [camera-shop-0-000184#13, camera-shop-0-000213#7, camera-shop-0-000283#10]
  - rule: IF customer um THEN say light_2-at-sony
    support: 3
    probability: 0.4286
    alternatives: {how_can_i_help-at-middle: 0.2857, not_really_no-at-sony: 0.2857}
    source: compiled
    evidence: [camera-shop-0-000247#11, camera-shop-0-000535#1, camera-shop-0-000598#33]
  - rule: IF customer something_full_of_preset_modes_instead THEN say sony_full_modes-at-sony
    support: 4
    probability: 0.4444
    alternatives: {one_that_is_full_of_preset_modes-at-nikon: 0.3333, one_that_is_full_of_preset_modes-at-sony: 0.2222}
    source: compiled
    evidence: [camera-shop-0-000229#15, camera-shop-0-000355#6, camera-shop-0-000439#3]
  - rule: IF customer something_great_at_high_iso_instead THEN say canon_is_the_one_that_is_great_at_high_iso-at-canon
    support: 6
    probability: 0.6667
    alternatives: {great_at_high_iso-at-canon: 0.3333}
    source: compiled
    evidence: [camera-shop-0-000452#3, camera-shop-0-000455#4, camera-shop-0-000519#21]
  - rule: IF customer nikon_have_artistic_modes THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 8
    probability: 0.8
    alternatives: {not_really_no-at-nikon: 0.2}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer shot_photos_canon THEN say sony_3-at-sony
    support: 2
    probability: 0.5
    alternatives: {thanks_2-at-nikon: 0.5}
    source: compiled
    evidence: [camera-shop-0-000083#3, camera-shop-0-000239#1, camera-shop-0-000276#8]
  - rule: IF customer nikon_2 THEN say no_it_is_not_on_the_expensive_side-at-nikon
    support: 5
    probability: 0.7143
    alternatives: {no_unfortunately_this_one_is_not-at-nikon: 0.2857}
    source: compiled
    evidence: [camera-shop-0-000040#4, camera-shop-0-000257#14, camera-shop-0-000440#3]
  - rule: IF customer tell_he_about THEN say sony_3-at-sony
    support: 5
    probability: 0.5556
    alternatives: {nikon_3-at-nikon: 0.4444}
    source: compiled
    evidence: [camera-shop-0-000569#3, camera-shop-0-000595#3, camera-shop-0-000657#4]
  - rule: IF customer one_expensive_side THEN say expensive_side-at-canon
    support: 5
    probability: 0.5
    alternatives: {want_the_canon_it_is_on_the_expensive_side-at-canon: 0.5}
    source: compiled
    evidence: [camera-shop-0-000001#7, camera-shop-0-000088#21, camera-shop-0-000464#4]
  - rule: IF customer nikon_mirrorless THEN say no_it_is_not_a_mirrorless_camera-at-nikon
    support: 9
    probability: 0.6923
    alternatives: {not_really_no-at-nikon: 0.3077}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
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
  - rule: IF customer canon_have_bulb THEN say equipped-at-canon
    support: 10
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer nikon_bulb THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer sony_alpha_have_retouch THEN say not_really_no-at-sony
    support: 4
    probability: 0.6667
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-sony: 0.3333}
    source: compiled
    evidence: [camera-shop-0-000123#14, camera-shop-0-000205#5, camera-shop-0-000658#7]
  - rule: IF customer one_a_proper_dslr_camera THEN say no_it_is_not_a_dslr-at-nikon
    support: 3
    probability: 0.375
    alternatives: {not_really_no-at-sony: 0.375, no_it_is_not_a_dslr-at-sony: 0.25}
    source: compiled
    evidence: [camera-shop-0-000197#4, camera-shop-0-000221#20, camera-shop-0-000407#4]
  - rule: IF customer come THEN say how_can_i_help-at-middle
    support: 3
    probability: 0.6
    alternatives: {thanks_2-at-canon: 0.4}
    source: compiled
    evidence: [camera-shop-0-000024#1, camera-shop-0-000399#1, camera-shop-0-000466#16]
  - rule: IF customer thank_which THEN say thanks_2-at-canon
    support: 6
    probability: 0.6
    alternatives: {thanks_2-at-sony: 0.4}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer can_long_exposure_2 THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 7
    probability: 0.7
    alternatives: {not_really_no-at-nikon: 0.3}
    source: compiled
    evidence: [camera-shop-0-000059#7, camera-shop-0-000448#11, camera-shop-0-000652#3]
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
  - rule: IF customer camera_expensive THEN say expensive_side-at-canon
    support: 6
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000061#5, camera-shop-0-000331#25, camera-shop-0-000404#17]
  - rule: IF customer sony_have_a_full_frame_sensor THEN say no_not_a_full_frame_camera-at-sony
    support: 7
    probability: 0.7778
    alternatives: {not_really_no-at-sony: 0.2222}
    source: compiled
    evidence: [camera-shop-0-000428#5, camera-shop-0-000546#3, camera-shop-0-000712#11]
  - rule: IF customer eos_cheap THEN say no_it_is_not_quite_cheap-at-canon
    support: 5
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000025#11, camera-shop-0-000429#4, camera-shop-0-000682#8]
  - rule: IF customer can_it_do_bulb_exposures THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 3
    probability: 0.4286
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.2857, not_really_no-at-sony: 0.2857}
    source: compiled
    evidence: [camera-shop-0-000016#24, camera-shop-0-000080#8, camera-shop-0-000241#2]
  - rule: IF customer white_version_of_the_eos THEN say available_in_white-at-sony
    support: 3
    probability: 0.6
    alternatives: {not_really_no-at-canon: 0.4}
    source: compiled
    evidence: [camera-shop-0-000440#8, camera-shop-0-000819#18, camera-shop-0-001073#2]
  - rule: IF customer nikon_coolpix_come_in_pink THEN say available_in_pink-at-nikon
    support: 8
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer sony_heavy THEN say no_unfortunately_this_one_is_not_quite_heavy-at-sony
    support: 4
    probability: 0.6667
    alternatives: {not_really_no-at-sony: 0.3333}
    source: compiled
    evidence: [camera-shop-0-000004#7, camera-shop-0-000007#6, camera-shop-0-000105#4]
  - rule: IF customer you THEN say anything_else-at-nikon
    support: 2
    probability: 0.5
    alternatives: {thanks_2-at-nikon: 0.5}
    source: compiled
    evidence: [camera-shop-0-000508#1, camera-shop-0-001118#8, camera-shop-0-001132#8]
  - rule: IF customer how_is_the_iso_on_this_sony THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 4
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000007#7, camera-shop-0-000223#19, camera-shop-0-000448#14]
  - rule: IF customer canon_eos_pricey THEN say expensive_side-at-canon
    support: 7
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000105#21, camera-shop-0-000750#5]
  - rule: IF customer something_quite_cheap_instead THEN say want_quite_cheap-at-nikon
    support: 3
    probability: 0.6
    alternatives: {want_quite_cheap-at-sony: 0.4}
    source: compiled
    evidence: [camera-shop-0-000238#35, camera-shop-0-000445#17, camera-shop-0-000675#15]
  - rule: IF customer white_version_of_the_nikon THEN say no_not_available_in_white-at-nikon
    support: 4
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000369#7, camera-shop-0-000651#5, camera-shop-0-000722#8]
  - rule: IF customer and THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000258#22, camera-shop-0-000388#16, camera-shop-0-000762#4]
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
  - rule: IF customer night_iso THEN say great_at_high_iso-at-canon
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
  - rule: IF customer how_much_is_this_canon THEN say not_really_no-at-canon
    support: 5
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000042#9, camera-shop-0-000849#5, camera-shop-0-001438#1]
  - rule: IF customer thanks THEN say thanks_2-at-sony
    support: 3
    probability: 0.2044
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
  - rule: IF customer point_any_shoot THEN say point_and_shoot_camera-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000816#11, camera-shop-0-001520#20, camera-shop-0-001534#4]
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
  - rule: IF customer alpha_expensive THEN say no_it_is_not_on_the_expensive_side-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000394#6, camera-shop-0-000665#13, camera-shop-0-000848#15]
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
  - rule: IF customer how_easy THEN say light_2-at-sony
    support: 3
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000564#4, camera-shop-0-000885#4, camera-shop-0-001631#6]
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
  - rule: IF customer sony_come_in_black THEN say available-at-sony
    support: 5
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000086#19, camera-shop-0-000134#2, camera-shop-0-000194#21]
  - rule: IF customer other_see_modes_on_this_canon THEN say not_really_no-at-canon
    support: 2
    probability: 0.5
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.5}
    source: compiled
    evidence: [camera-shop-0-000130#13, camera-shop-0-000144#8, camera-shop-0-000268#3]
  - rule: IF customer nikon_coolpix_pricey THEN say no_unfortunately_this_one_is_not-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000231#1, camera-shop-0-001023#3, camera-shop-0-001864#3]
  - rule: IF customer sony_have_high_iso THEN say know-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000777#10, camera-shop-0-001592#11]
  - rule: IF silence THEN say wait-at-counter
    support: 4387
    probability: 0.6739
    alternatives: {what-at-middle: 0.027, what_kind_of_photos_do_you_like_to_take-at-middle: 0.0086, one_is_full_of_preset_modes-at-sony: 0.0066, what-at-counter: 0.0065}
    source: compiled
    evidence: [camera-shop-0-000000#0, camera-shop-0-000000#10, camera-shop-0-000001#0]
  - rule: IF unknown THEN say let-at-middle
    support: 78
    probability: 0.0514
    alternatives: {how_can_i_help-at-middle: 0.0455, not_really_no-at-nikon: 0.0382, not_really_no-at-canon: 0.0316, nikon_the_sony_and_the_canon-at-middle: 0.0303}
    source: compiled
    evidence: [camera-shop-0-000000#5, camera-shop-0-000007#5, camera-shop-0-000007#10]
  # topic closing
  - rule: IF customer family_pictures, topic closing THEN say let-at-middle
    support: 683
    probability: 0.3678
    alternatives: {let-at-counter: 0.1018, counter-at-sony: 0.2325, thanks_2-at-sony: 0.1929, time-at-sony: 0.1051}
    source: compiled
    evidence: [camera-shop-0-000039#9, camera-shop-0-000047#5, camera-shop-0-000101#11]
  - rule: IF customer thank, topic closing THEN say thanks_2-at-sony
    support: 1125
    probability: 0.6504
    alternatives: {think_for_stopping-at-sony: 0.3324, counter-at-sony: 0.0021, time-at-sony: 0.0012}
    source: compiled
    evidence: [camera-shop-0-000004#11, camera-shop-0-000010#15, camera-shop-0-000012#8]
  - rule: IF customer hi_or_hello, topic closing THEN say how_can_i_help-at-middle
    support: 1069
    probability: 0.4849
    alternatives: {time-at-sony: 0.2174, counter-at-sony: 0.1285, thanks_2-at-sony: 0.1119, think_for_stopping-at-sony: 0.0572}
    source: compiled
    evidence: [camera-shop-0-000027#9, camera-shop-0-000202#13, camera-shop-0-000799#8]
  - rule: IF customer think_about, topic closing THEN say time-at-sony
    support: 717
    probability: 0.9181
    alternatives: {counter-at-sony: 0.0653, thanks_2-at-sony: 0.011, think_for_stopping-at-sony: 0.0056}
    source: compiled
    evidence: [camera-shop-0-000000#8, camera-shop-0-000010#14, camera-shop-0-000012#7]
  - rule: IF customer huh_or_see, topic closing THEN say anything_else-at-canon
    support: 200
    probability: 0.2257
    alternatives: {anything_else-at-sony: 0.2065, anything_else-at-nikon: 0.202, counter-at-sony: 0.1991, thanks_2-at-sony: 0.1667}
    source: compiled
    evidence: [camera-shop-0-000052#24, camera-shop-0-000304#4, camera-shop-0-000336#8]
  - rule: IF customer camera, topic closing THEN say nikon_the_sony_and_the_canon-at-middle
    support: 376
    probability: 0.3963
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.1202, time-at-sony: 0.2721, thanks_2-at-sony: 0.1406, think_for_stopping-at-sony: 0.0709}
    source: compiled
    evidence: [camera-shop-0-001851#6]
  - rule: IF customer about_the_nikon, topic closing THEN say nikon_3-at-nikon
    support: 277
    probability: 0.4623
    alternatives: {time-at-sony: 0.2442, counter-at-sony: 0.2253, thanks_2-at-sony: 0.0452, think_for_stopping-at-sony: 0.023}
    source: compiled
    evidence: [camera-shop-0-000003#3, camera-shop-0-000006#4, camera-shop-0-000017#1]
  - rule: IF customer about, topic closing THEN say canon_2-at-canon
    support: 287
    probability: 0.47
    alternatives: {counter-at-sony: 0.2499, time-at-sony: 0.1714, thanks_2-at-sony: 0.072, think_for_stopping-at-sony: 0.0367}
    source: compiled
    evidence: [camera-shop-0-000000#3, camera-shop-0-000028#15, camera-shop-0-000029#2]
  - rule: IF customer thank_much_or_excuse_or_snapshots, topic closing THEN say thanks_2-at-sony
    support: 38
    probability: 0.4862
    alternatives: {think_for_stopping-at-sony: 0.2485, counter-at-sony: 0.1279, time-at-sony: 0.1237}
    source: compiled
    evidence: [camera-shop-0-000244#12, camera-shop-0-000393#7, camera-shop-0-000517#7]
  - rule: IF customer about_the_sony, topic closing THEN say sony_3-at-sony
    support: 249
    probability: 0.4696
    alternatives: {counter-at-sony: 0.2727, time-at-sony: 0.1817, thanks_2-at-sony: 0.0504, think_for_stopping-at-sony: 0.0256}
    source: compiled
    evidence: [camera-shop-0-000245#4, camera-shop-0-000670#6, camera-shop-0-001135#6]
  - rule: IF customer point_and_shoot, topic closing THEN say point_and_shoot_camera-at-nikon
    support: 73
    probability: 0.2597
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-sony: 0.2455, no_it_is_not_a_point_and_shoot_camera-at-canon: 0.1672, not_really_no-at-sony: 0.1458, time-at-sony: 0.1819}
    source: compiled
    evidence: [camera-shop-0-000002#8, camera-shop-0-000007#9, camera-shop-0-000007#14]
  - rule: IF customer how_autofocus, topic closing THEN say equipped_with_many_autofocus_points-at-nikon
    support: 70
    probability: 0.2437
    alternatives: {equipped_with_many_autofocus_points-at-sony: 0.2368, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.2159, not_really_no-at-canon: 0.1567, think_for_stopping-at-sony: 0.1469}
    source: compiled
    evidence: [camera-shop-0-000004#4, camera-shop-0-000005#10, camera-shop-0-000007#13]
  - rule: IF customer retouch, topic closing THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 64
    probability: 0.2556
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-sony: 0.2196, no_not_equipped_with_glamour_retouch_effects-at-canon: 0.2036, not_really_no-at-canon: 0.1237, think_for_stopping-at-sony: 0.1975}
    source: compiled
    evidence: [camera-shop-0-000549#7, camera-shop-0-001174#5, camera-shop-0-001901#15]
  - rule: IF customer iso, topic closing THEN say great_at_high_iso-at-canon
    support: 63
    probability: 0.3171
    alternatives: {no_it_is_not_great_at_high_iso-at-sony: 0.1963, no_it_is_not_great_at_high_iso-at-nikon: 0.151, not_really_no-at-sony: 0.1309, counter-at-sony: 0.2046}
    source: compiled
    evidence: [camera-shop-0-001865#5]
  - rule: IF customer ll, topic closing THEN say counter-at-sony
    support: 171
    probability: 0.9084
    alternatives: {time-at-sony: 0.0789, thanks_2-at-sony: 0.0085, think_for_stopping-at-sony: 0.0042}
    source: compiled
    evidence: [camera-shop-0-000408#28, camera-shop-0-000541#13, camera-shop-0-000955#11]
  - rule: IF customer artistic_modes, topic closing THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 53
    probability: 0.3232
    alternatives: {full_of_artistic_modes_which_makes_it_great-at-sony: 0.2134, no_it_is_not_full_of_artistic_modes-at-canon: 0.189, not_really_no-at-canon: 0.128, time-at-sony: 0.1078}
    source: compiled
    evidence: [camera-shop-0-000285#12]
  - rule: IF customer one, topic closing THEN say not_really_no-at-nikon
    support: 39
    probability: 0.4062
    alternatives: {think_for_stopping-at-sony: 0.2217, counter-at-sony: 0.1668, time-at-sony: 0.1609}
    source: compiled
    evidence: [camera-shop-0-000494#5, camera-shop-0-001439#9]
  - rule: IF customer can_long_exposure, topic closing THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 56
    probability: 0.3075
    alternatives: {able_to_do_long_exposures_one-at-canon: 0.2416, able_to_do_long_exposures_one-at-sony: 0.2416, think_for_stopping-at-sony: 0.167, time-at-sony: 0.0424}
    source: compiled
    evidence: [camera-shop-0-000457#8]
  - rule: IF customer ll_canon, topic closing THEN say counter-at-sony
    support: 145
    probability: 0.9013
    alternatives: {time-at-sony: 0.0776, thanks_2-at-sony: 0.014, think_for_stopping-at-sony: 0.0071}
    source: compiled
    evidence: [camera-shop-0-001054#8, camera-shop-0-001172#4, camera-shop-0-001278#10]
  - rule: IF customer look, topic closing THEN say let_me_know-at-middle
    support: 105
    probability: 0.3856
    alternatives: {let_me_know-at-counter: 0.0845, thanks_2-at-sony: 0.3446, think_for_stopping-at-sony: 0.1761, counter-at-sony: 0.0092}
    source: compiled
    evidence: [camera-shop-0-001428#9, camera-shop-0-001668#11]
  - rule: IF customer come_in_purple, topic closing THEN say available_in_purple-at-nikon
    support: 38
    probability: 0.2452
    alternatives: {no_it_is_not_available-at-canon: 0.2452, no_it_is_not_available-at-sony: 0.2, not_really_no-at-sony: 0.1161, counter-at-sony: 0.1087}
    source: compiled
    evidence: [camera-shop-0-001048#4]
  - rule: IF customer buy, topic closing THEN say counter-at-sony
    support: 140
    probability: 0.9181
    alternatives: {time-at-sony: 0.0734, thanks_2-at-sony: 0.0057, think_for_stopping-at-sony: 0.0028}
    source: compiled
    evidence: [camera-shop-0-000006#11, camera-shop-0-000051#9, camera-shop-0-000060#14]
  - rule: IF customer no_idea_yet_or_not_sure, topic closing THEN say thanks_2-at-sony
    support: 7
    probability: 0.3645
    alternatives: {counter-at-sony: 0.2621, time-at-sony: 0.1875, think_for_stopping-at-sony: 0.186}
    source: compiled
    evidence: [camera-shop-0-000329#7, camera-shop-0-000458#9, camera-shop-0-000466#18]
  - rule: IF customer light, topic closing THEN say light_2-at-sony
    support: 39
    probability: 0.2835
    alternatives: {light_2-at-nikon: 0.2326, no_not_very_light-at-canon: 0.2036, not_really_no-at-canon: 0.1527, time-at-sony: 0.1277}
    source: compiled
    evidence: [camera-shop-0-000355#8]
  - rule: IF customer preset_modes, topic closing THEN say one_is_full_of_preset_modes-at-sony
    support: 45
    probability: 0.2903
    alternatives: {one_is_full_of_preset_modes-at-nikon: 0.2775, not_really_no-at-canon: 0.1097, no_not_full_of_preset_modes-at-canon: 0.1033, counter-at-sony: 0.2192}
    source: compiled
    evidence: [camera-shop-0-001048#6]
  - rule: IF customer control_manually_on_this_one, topic closing THEN say fully_manual_if_you_want-at-canon
    support: 45
    probability: 0.3169
    alternatives: {no_not_fully_manual_if_you_want-at-nikon: 0.3099, fully_manual_if_you_want-at-sony: 0.2676, thanks_2-at-sony: 0.0486, think_for_stopping-at-sony: 0.0246}
    source: compiled
    evidence: [camera-shop-0-000005#14, camera-shop-0-000013#4, camera-shop-0-000016#10]
  - rule: IF customer come_in_pink, topic closing THEN say available_in_pink-at-nikon
    support: 38
    probability: 0.2826
    alternatives: {no_it_is_not_available_in_pink-at-canon: 0.2231, no_it_is_not_available_in_pink-at-sony: 0.1785, not_really_no-at-sony: 0.1116, think_for_stopping-at-sony: 0.2043}
    source: compiled
    evidence: [camera-shop-0-000007#21, camera-shop-0-000029#9, camera-shop-0-000045#10]
  - rule: IF customer scene_modes, topic closing THEN say no_not_full_of_preset_modes-at-canon
    support: 45
    probability: 0.2896
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.2124, one_is_full_of_preset_modes-at-nikon: 0.2059, think_for_stopping-at-sony: 0.2246, counter-at-sony: 0.0675}
    source: compiled
    evidence: [camera-shop-0-001580#15, camera-shop-0-001789#9]
  - rule: IF customer full_frame_sensor, topic closing THEN say no_not_a_full_frame_camera-at-sony
    support: 38
    probability: 0.3154
    alternatives: {full_frame_camera-at-canon: 0.2075, no_not_a_full_frame_camera-at-nikon: 0.1909, not_really_no-at-sony: 0.0913, think_for_stopping-at-sony: 0.1948}
    source: compiled
    evidence: [camera-shop-0-000029#4, camera-shop-0-000039#6, camera-shop-0-000049#16]
  - rule: IF customer help_or_high_or_osaka, topic closing THEN say time-at-sony
    support: 17
    probability: 0.6928
    alternatives: {thanks_2-at-sony: 0.1323, counter-at-sony: 0.1074, think_for_stopping-at-sony: 0.0675}
    source: compiled
    evidence: [camera-shop-0-000247#15, camera-shop-0-001846#12]
  - rule: IF customer expensive_or_sony, topic closing THEN say counter-at-sony
    support: 6
    probability: 0.5121
    alternatives: {thanks_2-at-sony: 0.218, time-at-sony: 0.1585, think_for_stopping-at-sony: 0.1113}
    source: compiled
    evidence: [camera-shop-0-000710#9, camera-shop-0-001827#4]
  - rule: IF customer red, topic closing THEN say no_it_is_not_available_in_red-at-canon
    support: 27
    probability: 0.25
    alternatives: {available_in_red-at-nikon: 0.2222, no_it_is_not_available_in_red-at-sony: 0.2222, not_really_no-at-canon: 0.1389, thanks_2-at-sony: 0.0722}
    source: compiled
    evidence: [camera-shop-0-000007#32, camera-shop-0-000042#17, camera-shop-0-000049#17]
  - rule: IF customer come_in_silver, topic closing THEN say available_silver-at-sony
    support: 34
    probability: 0.2725
    alternatives: {available_silver-at-nikon: 0.2404, no_not_available_in_silver-at-canon: 0.2004, thanks_2-at-sony: 0.1799, time-at-sony: 0.1068}
    source: compiled
    evidence: [camera-shop-0-000030#3]
  - rule: IF customer come_in_white, topic closing THEN say no_not_available_in_white-at-nikon
    support: 32
    probability: 0.3441
    alternatives: {no_not_available_in_white-at-canon: 0.1935, available_in_white-at-sony: 0.172, not_really_no-at-canon: 0.1183, thanks_2-at-sony: 0.0887}
    source: compiled
    evidence: [camera-shop-0-000029#11, camera-shop-0-000045#14, camera-shop-0-000108#3]
  - rule: IF customer can_i_control_everything_manually, topic closing THEN say fully_manual_if_you_want-at-sony
    support: 35
    probability: 0.3358
    alternatives: {fully_manual_if_you_want-at-canon: 0.2303, not_really_no-at-nikon: 0.2303, no_not_fully_manual_if_you_want-at-nikon: 0.1055, time-at-sony: 0.0981}
    source: compiled
    evidence: [camera-shop-0-000005#6, camera-shop-0-000049#4, camera-shop-0-000091#6]
  - rule: IF customer canon_eos, topic closing THEN say expensive_side-at-canon
    support: 12
    probability: 0.3636
    alternatives: {available-at-canon: 0.1515, thanks_2-at-sony: 0.2075, think_for_stopping-at-sony: 0.1074, time-at-sony: 0.0774}
    source: compiled
    evidence: [camera-shop-0-000002#7, camera-shop-0-000094#10, camera-shop-0-000094#12]
  - rule: IF customer modes, topic closing THEN say counter-at-sony
    support: 5
    probability: 0.823
    alternatives: {time-at-sony: 0.1096, thanks_2-at-sony: 0.0448, think_for_stopping-at-sony: 0.0226}
    source: compiled
    evidence: [camera-shop-0-001646#12]
  - rule: IF customer how_much, topic closing THEN say quite_cheap-at-nikon
    support: 21
    probability: 0.2623
    alternatives: {no_it_is_not_quite_cheap-at-canon: 0.1874, quite_cheap-at-sony: 0.1749, not_really_no-at-canon: 0.1499, thanks_2-at-sony: 0.2255}
    source: compiled
    evidence: [camera-shop-0-000053#13]
  - rule: IF customer dslr_camera, topic closing THEN say no_it_is_not_a_dslr-at-sony
    support: 18
    probability: 0.2466
    alternatives: {not_really_no-at-sony: 0.2192, dslr_one-at-canon: 0.1918, no_it_is_not_a_dslr-at-nikon: 0.1918, thanks_2-at-sony: 0.1062}
    source: compiled
    evidence: [camera-shop-0-000102#8]
  - rule: IF customer black, topic closing THEN say available-at-canon
    support: 34
    probability: 0.3133
    alternatives: {available-at-nikon: 0.2672, available-at-sony: 0.1382, think_for_stopping-at-sony: 0.21, counter-at-sony: 0.0712}
    source: compiled
    evidence: [camera-shop-0-000934#7]
  - rule: IF customer one_2, topic closing THEN say quite_cheap-at-sony
    support: 29
    probability: 0.2873
    alternatives: {no_it_is_not_quite_cheap-at-canon: 0.1882, not_really_no-at-canon: 0.1585, quite_cheap-at-nikon: 0.1486, thanks_2-at-sony: 0.2175}
    source: compiled
    evidence: [camera-shop-0-000021#11, camera-shop-0-000048#4, camera-shop-0-000079#14]
  - rule: IF customer mirrorless_cameras, topic closing THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.2432
    alternatives: {no_it_is_not_a_mirrorless_camera-at-nikon: 0.2304, no_it_is_not_a_mirrorless_camera-at-canon: 0.192, not_really_no-at-canon: 0.1536, think_for_stopping-at-sony: 0.1809}
    source: compiled
    evidence: [camera-shop-0-000007#16, camera-shop-0-000016#14, camera-shop-0-000018#4]
  - rule: IF customer one_expensive, topic closing THEN say expensive_side-at-canon
    support: 21
    probability: 0.3231
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.2, no_unfortunately_this_one_is_not-at-sony: 0.1385, no_it_is_not_on_the_expensive_side-at-sony: 0.1231, counter-at-sony: 0.2123}
    source: compiled
    evidence: [camera-shop-0-000764#8]
  - rule: IF customer full_frame, topic closing THEN say full_frame_camera-at-canon
    support: 27
    probability: 0.3498
    alternatives: {no_not_a_full_frame_camera-at-nikon: 0.1684, not_really_no-at-nikon: 0.1684, no_not_a_full_frame_camera-at-sony: 0.1036, think_for_stopping-at-sony: 0.2097}
    source: compiled
    evidence: [camera-shop-0-000007#38, camera-shop-0-000107#7, camera-shop-0-000184#10]
  - rule: IF customer control_manually_on_the_canon, topic closing THEN say fully_manual_if_you_want-at-canon
    support: 40
    probability: 0.6816
    alternatives: {fully_manual_if_you_want-at-sony: 0.1874, time-at-sony: 0.0865, thanks_2-at-sony: 0.0296, think_for_stopping-at-sony: 0.015}
    source: compiled
    evidence: [camera-shop-0-000025#9, camera-shop-0-000027#2, camera-shop-0-000037#7]
  - rule: IF customer modes_on_the_nikon, topic closing THEN say one_is_full_of_preset_modes-at-nikon
    support: 57
    probability: 0.5049
    alternatives: {counter-at-sony: 0.4186, time-at-sony: 0.0362, thanks_2-at-sony: 0.0267, think_for_stopping-at-sony: 0.0135}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer high_iso, topic closing THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 22
    probability: 0.357
    alternatives: {not_really_no-at-sony: 0.1784, great_at_high_iso-at-canon: 0.146, not_really_no-at-nikon: 0.146, time-at-sony: 0.1727}
    source: compiled
    evidence: [camera-shop-0-000005#8, camera-shop-0-000053#9, camera-shop-0-000082#5]
  - rule: IF customer come_in_different_colors, topic closing THEN say available_in_lots_of_colors-at-nikon
    support: 22
    probability: 0.321
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.1605, no_not_available_in_lots_of_colors-at-sony: 0.1167, not_really_no-at-canon: 0.0876, counter-at-sony: 0.3142}
    source: compiled
    evidence: [camera-shop-0-000025#3, camera-shop-0-000042#7, camera-shop-0-000067#4]
  - rule: IF customer nikon_a_point_and_shoot, topic closing THEN say point_and_shoot_camera-at-nikon
    support: 53
    probability: 0.4949
    alternatives: {counter-at-sony: 0.4165, time-at-sony: 0.0622, thanks_2-at-sony: 0.0175, think_for_stopping-at-sony: 0.0089}
    source: compiled
    evidence: [camera-shop-0-000007#24, camera-shop-0-000025#8, camera-shop-0-000054#5]
  - rule: IF customer modes_on_the_sony, topic closing THEN say one_is_full_of_preset_modes-at-sony
    support: 47
    probability: 0.4674
    alternatives: {counter-at-sony: 0.4199, time-at-sony: 0.0468, thanks_2-at-sony: 0.0438, think_for_stopping-at-sony: 0.0221}
    source: compiled
    evidence: [camera-shop-0-000069#4, camera-shop-0-000082#7, camera-shop-0-000137#2]
  - rule: IF customer iso_on_this_canon, topic closing THEN say great_at_high_iso-at-canon
    support: 48
    probability: 0.4981
    alternatives: {counter-at-sony: 0.4049, time-at-sony: 0.0407, thanks_2-at-sony: 0.0374, think_for_stopping-at-sony: 0.0189}
    source: compiled
    evidence: [camera-shop-0-000019#2, camera-shop-0-000039#3, camera-shop-0-000045#8]
  - rule: IF customer can_long_exposure_canon, topic closing THEN say able_to_do_long_exposures_one-at-canon
    support: 39
    probability: 0.4622
    alternatives: {counter-at-sony: 0.391, thanks_2-at-sony: 0.0732, think_for_stopping-at-sony: 0.037, time-at-sony: 0.0366}
    source: compiled
    evidence: [camera-shop-0-000049#8, camera-shop-0-000102#6, camera-shop-0-000117#11]
  - rule: IF customer art_filters_on_this_one, topic closing THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 12
    probability: 0.2482
    alternatives: {full_of_artistic_modes_which_makes_it_great-at-sony: 0.2274, not_really_no-at-canon: 0.1655, no_it_is_not_full_of_artistic_modes-at-nikon: 0.124, think_for_stopping-at-sony: 0.2349}
    source: compiled
    evidence: [camera-shop-0-001815#4]
  - rule: IF customer camera_do_bulb, topic closing THEN say equipped-at-canon
    support: 21
    probability: 0.3964
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1699, not_really_no-at-sony: 0.1699, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.1321, time-at-sony: 0.1317}
    source: compiled
    evidence: [camera-shop-0-000011#4, camera-shop-0-000144#26, camera-shop-0-000177#12]
  - rule: IF customer iso_on_the_nikon, topic closing THEN say no_it_is_not_great_at_high_iso-at-nikon
    support: 39
    probability: 0.3882
    alternatives: {not_really_no-at-nikon: 0.1194, counter-at-sony: 0.3092, time-at-sony: 0.17, thanks_2-at-sony: 0.0132}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer tell_me_about, topic closing THEN say nikon_3-at-nikon
    support: 17
    probability: 0.4371
    alternatives: {canon_2-at-canon: 0.1543, sony_3-at-sony: 0.1286, counter-at-sony: 0.1805, thanks_2-at-sony: 0.0995}
    source: compiled
    evidence: [camera-shop-0-000028#12, camera-shop-0-000075#7, camera-shop-0-000180#2]
  - rule: IF customer can_it_do_long_exposure, topic closing THEN say able_to_do_long_exposures_one-at-sony
    support: 35
    probability: 0.47
    alternatives: {counter-at-sony: 0.431, time-at-sony: 0.0575, thanks_2-at-sony: 0.0275, think_for_stopping-at-sony: 0.014}
    source: compiled
    evidence: [camera-shop-0-000002#4, camera-shop-0-000005#3, camera-shop-0-000097#5]
  - rule: IF customer black_2, topic closing THEN say available-at-sony
    support: 18
    probability: 0.3278
    alternatives: {available-at-canon: 0.1275, available-at-nikon: 0.0728, counter-at-sony: 0.313, time-at-sony: 0.1589}
    source: compiled
    evidence: [camera-shop-0-000005#11, camera-shop-0-000031#10, camera-shop-0-000066#7]
  - rule: IF customer one_of_those_mirrorless_cameras, topic closing THEN say mirrorless_camera-at-sony
    support: 17
    probability: 0.3528
    alternatives: {not_really_no-at-nikon: 0.2283, no_it_is_not_a_mirrorless_camera-at-nikon: 0.1038, think_for_stopping-at-sony: 0.1879, counter-at-sony: 0.1271}
    source: compiled
    evidence: [camera-shop-0-000006#10, camera-shop-0-000009#8, camera-shop-0-000022#12]
  - rule: IF customer weigh_a_lot, topic closing THEN say no_it_is_not_quite_heavy-at-nikon
    support: 10
    probability: 0.2273
    alternatives: {not_really_no-at-nikon: 0.2273, quite_heavy-at-canon: 0.2273, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.1364, time-at-sony: 0.1397}
    source: compiled
    evidence: [camera-shop-0-000105#42, camera-shop-0-000144#14, camera-shop-0-000238#27]
  - rule: IF customer how_autofocus_on_the_nikon, topic closing THEN say equipped_with_many_autofocus_points-at-nikon
    support: 40
    probability: 0.5249
    alternatives: {counter-at-sony: 0.3856, time-at-sony: 0.0397, thanks_2-at-sony: 0.033, think_for_stopping-at-sony: 0.0168}
    source: compiled
    evidence: [camera-shop-0-000000#4, camera-shop-0-000115#4, camera-shop-0-000118#3]
  - rule: IF customer what_colors_come, topic closing THEN say no_not_available_in_lots_of_colors-at-sony
    support: 13
    probability: 0.2699
    alternatives: {not_really_no-at-sony: 0.2284, available_in_lots_of_colors-at-nikon: 0.1869, no_not_available_in_lots_of_colors-at-canon: 0.083, time-at-sony: 0.2318}
    source: compiled
    evidence: [camera-shop-0-000048#6, camera-shop-0-000088#15, camera-shop-0-000105#14]
  - rule: IF customer alpha_2, topic closing THEN say full_of_artistic_modes_which_makes_it_great-at-sony
    support: 28
    probability: 0.4789
    alternatives: {thanks_2-at-sony: 0.3292, think_for_stopping-at-sony: 0.1682, counter-at-sony: 0.0214, time-at-sony: 0.0023}
    source: compiled
    evidence: [camera-shop-0-001132#6]
  - rule: IF customer something_camera_instead, topic closing THEN say sony_it_is_available_in_white-at-sony
    support: 20
    probability: 0.3041
    alternatives: {want_the_nikon_it_is_available-at-nikon: 0.1673, thanks_2-at-sony: 0.2642, think_for_stopping-at-sony: 0.1333, counter-at-sony: 0.1311}
    source: compiled
    evidence: [camera-shop-0-000025#4, camera-shop-0-000077#19, camera-shop-0-000223#4]
  - rule: IF customer come_in_silver_2, topic closing THEN say no_not_available_in_silver-at-canon
    support: 12
    probability: 0.3996
    alternatives: {available_silver-at-nikon: 0.2664, think_for_stopping-at-sony: 0.2948, counter-at-sony: 0.0277, time-at-sony: 0.0115}
    source: compiled
    evidence: [camera-shop-0-000028#16, camera-shop-0-000049#19, camera-shop-0-000187#6]
  - rule: IF customer nikon_retouching, topic closing THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 35
    probability: 0.5135
    alternatives: {counter-at-sony: 0.3698, time-at-sony: 0.0516, thanks_2-at-sony: 0.0431, think_for_stopping-at-sony: 0.0219}
    source: compiled
    evidence: [camera-shop-0-000056#7, camera-shop-0-000197#12, camera-shop-0-000199#4]
  - rule: IF customer full_frame_eos, topic closing THEN say full_frame_camera-at-canon
    support: 32
    probability: 0.5139
    alternatives: {counter-at-sony: 0.2321, thanks_2-at-sony: 0.1351, think_for_stopping-at-sony: 0.0696, time-at-sony: 0.0493}
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer tell_me_about_2, topic closing THEN say sony_3-at-sony
    support: 15
    probability: 0.4086
    alternatives: {canon_2-at-canon: 0.1906, nikon_3-at-nikon: 0.1634, time-at-sony: 0.2236, thanks_2-at-sony: 0.0138}
    source: compiled
    evidence: [camera-shop-0-001798#9]
  - rule: IF customer art_filters_on_the_canon, topic closing THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 29
    probability: 0.4307
    alternatives: {not_really_no-at-canon: 0.0891, counter-at-sony: 0.381, time-at-sony: 0.056, thanks_2-at-sony: 0.0432}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer nikon, topic closing THEN say quite_cheap-at-nikon
    support: 26
    probability: 0.5052
    alternatives: {thanks_2-at-sony: 0.2989, think_for_stopping-at-sony: 0.1525, counter-at-sony: 0.0388, time-at-sony: 0.0046}
    source: compiled
    evidence: [camera-shop-0-000081#3, camera-shop-0-000136#3, camera-shop-0-000158#4]
  - rule: IF customer version_or_shoot_afternoon, topic closing THEN say how_can_i_help-at-middle
    support: 18
    probability: 0.4223
    alternatives: {anything_else-at-sony: 0.0704, thanks_2-at-sony: 0.2073, time-at-sony: 0.1941, think_for_stopping-at-sony: 0.1059}
    source: compiled
    evidence: [camera-shop-0-000519#29]
  - rule: IF customer black_3, topic closing THEN say available-at-nikon
    support: 8
    probability: 0.25
    alternatives: {available-at-canon: 0.1562, available-at-sony: 0.1562, available_in_red-at-nikon: 0.1562, thanks_2-at-sony: 0.0653}
    source: compiled
    evidence: [camera-shop-0-000002#6, camera-shop-0-000007#12, camera-shop-0-000194#13]
  - rule: IF customer thank_2, topic closing THEN say thanks_2-at-sony
    support: 17
    probability: 0.6151
    alternatives: {think_for_stopping-at-sony: 0.3143, time-at-sony: 0.0374, counter-at-sony: 0.0332}
    source: compiled
    evidence: [camera-shop-0-000462#4, camera-shop-0-000817#5, camera-shop-0-000957#9]
  - rule: IF customer sony, topic closing THEN say quite_cheap-at-sony
    support: 32
    probability: 0.5073
    alternatives: {counter-at-sony: 0.1927, thanks_2-at-sony: 0.166, think_for_stopping-at-sony: 0.0837, time-at-sony: 0.0503}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_point_and_shoot, topic closing THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 25
    probability: 0.3736
    alternatives: {not_really_no-at-canon: 0.1494, counter-at-sony: 0.3559, time-at-sony: 0.0684, thanks_2-at-sony: 0.0527}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer sony_2, topic closing THEN say light_2-at-sony
    support: 25
    probability: 0.4828
    alternatives: {time-at-sony: 0.2679, thanks_2-at-sony: 0.1392, think_for_stopping-at-sony: 0.0711, counter-at-sony: 0.039}
    source: compiled
    evidence: [camera-shop-0-001381#18, camera-shop-0-001510#4]
  - rule: IF customer bulb_mode, topic closing THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.2857
    alternatives: {not_really_no-at-sony: 0.2143, equipped-at-canon: 0.1786, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1786, time-at-sony: 0.0908}
    source: compiled
    evidence: [camera-shop-0-000260#8]
  - rule: IF customer more_available, topic closing THEN say want_the_nikon_it_is_available-at-nikon
    support: 26
    probability: 0.5084
    alternatives: {thanks_2-at-sony: 0.2324, think_for_stopping-at-sony: 0.1173, counter-at-sony: 0.094, time-at-sony: 0.0479}
    source: compiled
    evidence: [camera-shop-0-000007#17, camera-shop-0-000049#15, camera-shop-0-000067#8]
  - rule: IF customer heavy_is_the_nikon, topic closing THEN say light_2-at-nikon
    support: 25
    probability: 0.5054
    alternatives: {counter-at-sony: 0.4248, time-at-sony: 0.0531, thanks_2-at-sony: 0.0111, think_for_stopping-at-sony: 0.0056}
    source: compiled
    evidence: [camera-shop-0-000005#12, camera-shop-0-000117#5, camera-shop-0-000147#9]
  - rule: IF customer how_autofocus_sony, topic closing THEN say equipped_with_many_autofocus_points-at-sony
    support: 28
    probability: 0.5063
    alternatives: {counter-at-sony: 0.2556, thanks_2-at-sony: 0.1432, think_for_stopping-at-sony: 0.0744, time-at-sony: 0.0205}
    source: compiled
    evidence: [camera-shop-0-000047#3]
  - rule: IF customer camera_mirrorless, topic closing THEN say thanks_2-at-sony
    support: 2
    probability: 0.6225
    alternatives: {think_for_stopping-at-sony: 0.3179, counter-at-sony: 0.0452, time-at-sony: 0.0143}
    source: compiled
    evidence: [camera-shop-0-000418#20]
  - rule: IF customer much, topic closing THEN say thanks_2-at-sony
    support: 27
    probability: 0.6508
    alternatives: {think_for_stopping-at-sony: 0.3324, counter-at-sony: 0.0008, time-at-sony: 0.0002}
    source: compiled
    evidence: [camera-shop-0-000160#12, camera-shop-0-000200#11, camera-shop-0-000528#5]
  - rule: IF customer bulb, topic closing THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 12
    probability: 0.4664
    alternatives: {equipped-at-canon: 0.272, not_really_no-at-sony: 0.1166, time-at-sony: 0.1173, thanks_2-at-sony: 0.0277}
    source: compiled
    evidence: [camera-shop-0-000244#9, camera-shop-0-000245#5, camera-shop-0-000320#8]
  - rule: IF customer canon, topic closing THEN say quite_heavy-at-canon
    support: 19
    probability: 0.5038
    alternatives: {counter-at-sony: 0.3924, time-at-sony: 0.0881, thanks_2-at-sony: 0.0104, think_for_stopping-at-sony: 0.0052}
    source: compiled
    evidence: [camera-shop-0-000014#8, camera-shop-0-000098#6, camera-shop-0-000103#6]
  - rule: IF customer can_that_one_do_long_exposure, topic closing THEN say able_to_do_long_exposures_one-at-sony
    support: 11
    probability: 0.41
    alternatives: {able_to_do_long_exposures_one-at-canon: 0.2609, no_it_is_not_able_to_do_long_exposures-at-nikon: 0.0746, thanks_2-at-sony: 0.1685, think_for_stopping-at-sony: 0.086}
    source: compiled
    evidence: [camera-shop-0-000026#4, camera-shop-0-000054#6, camera-shop-0-000062#20]
  - rule: IF customer dslr, topic closing THEN say dslr_one-at-canon
    support: 11
    probability: 0.4444
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.1616, no_it_is_not_a_dslr-at-nikon: 0.0808, not_really_no-at-sony: 0.0808, think_for_stopping-at-sony: 0.2323}
    source: compiled
    evidence: [camera-shop-0-000062#13, camera-shop-0-000083#5, camera-shop-0-000101#5]
  - rule: IF customer come_in_silver_3, topic closing THEN say available_silver-at-nikon
    support: 15
    probability: 0.3768
    alternatives: {available_silver-at-sony: 0.1507, counter-at-sony: 0.297, time-at-sony: 0.1376, thanks_2-at-sony: 0.0379}
    source: compiled
    evidence: [camera-shop-0-000005#13, camera-shop-0-000159#4, camera-shop-0-000185#8]
  - rule: IF customer can_the_canon_eos_do_beauty_retouching, topic closing THEN say no_not_equipped_with_glamour_retouch_effects-at-canon
    support: 16
    probability: 0.385
    alternatives: {not_really_no-at-canon: 0.1444, counter-at-sony: 0.362, time-at-sony: 0.0587, thanks_2-at-sony: 0.0499}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer modes_on_the_eos, topic closing THEN say no_not_full_of_preset_modes-at-canon
    support: 13
    probability: 0.371
    alternatives: {not_really_no-at-canon: 0.1427, one_is_full_of_preset_modes-at-sony: 0.0571, counter-at-sony: 0.2738, thanks_2-at-sony: 0.1555}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer canon_a_dslr, topic closing THEN say dslr_one-at-canon
    support: 23
    probability: 0.5035
    alternatives: {counter-at-sony: 0.3041, time-at-sony: 0.172, thanks_2-at-sony: 0.0135, think_for_stopping-at-sony: 0.0068}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer weigh_a_lot_2, topic closing THEN say quite_heavy-at-canon
    support: 9
    probability: 0.369
    alternatives: {not_really_no-at-sony: 0.246, no_it_is_not_quite_heavy-at-sony: 0.123, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.123, time-at-sony: 0.139}
    source: compiled
    evidence: [camera-shop-0-000021#6, camera-shop-0-000123#9, camera-shop-0-000282#4]
  - rule: IF customer sony_full_manual_control, topic closing THEN say fully_manual_if_you_want-at-sony
    support: 22
    probability: 0.5073
    alternatives: {counter-at-sony: 0.407, time-at-sony: 0.0561, thanks_2-at-sony: 0.0196, think_for_stopping-at-sony: 0.0099}
    source: compiled
    evidence: [camera-shop-0-000051#5, camera-shop-0-000052#20, camera-shop-0-000460#3]
  - rule: IF customer much_2, topic closing THEN say thanks_2-at-sony
    support: 11
    probability: 0.6396
    alternatives: {think_for_stopping-at-sony: 0.3267, time-at-sony: 0.0241, counter-at-sony: 0.0095}
    source: compiled
    evidence: [camera-shop-0-000007#25, camera-shop-0-000044#10, camera-shop-0-000236#11]
  - rule: IF customer come_in_different_colors_2, topic closing THEN say not_really_no-at-canon
    support: 8
    probability: 0.3042
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.2282, no_not_available_in_lots_of_colors-at-sony: 0.2282, time-at-sony: 0.1583, thanks_2-at-sony: 0.081}
    source: compiled
    evidence: [camera-shop-0-000010#11, camera-shop-0-000027#4, camera-shop-0-000107#8]
  - rule: IF customer thank_3, topic closing THEN say thanks_2-at-sony
    support: 20
    probability: 0.6441
    alternatives: {think_for_stopping-at-sony: 0.3291, counter-at-sony: 0.0245, time-at-sony: 0.0023}
    source: compiled
    evidence: [camera-shop-0-000847#9, camera-shop-0-001678#6, camera-shop-0-001778#16]
  - rule: IF customer nikon_come_in_red, topic closing THEN say available_in_red-at-nikon
    support: 13
    probability: 0.4093
    alternatives: {no_it_is_not_available_in_red-at-sony: 0.0629, not_really_no-at-sony: 0.0629, counter-at-sony: 0.2814, time-at-sony: 0.1834}
    source: compiled
    evidence: [camera-shop-0-000042#6, camera-shop-0-000114#4, camera-shop-0-000176#3]
  - rule: IF customer can_i_get_this_nikon, topic closing THEN say available-at-nikon
    support: 12
    probability: 0.5074
    alternatives: {counter-at-sony: 0.326, time-at-sony: 0.1291, thanks_2-at-sony: 0.0249, think_for_stopping-at-sony: 0.0126}
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer sony_mirrorless, topic closing THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.5073
    alternatives: {counter-at-sony: 0.4017, time-at-sony: 0.0578, thanks_2-at-sony: 0.022, think_for_stopping-at-sony: 0.0112}
    source: compiled
    evidence: [camera-shop-0-000044#6, camera-shop-0-000190#12, camera-shop-0-000221#17]
  - rule: IF customer sony_come_in_pink, topic closing THEN say no_it_is_not_available_in_pink-at-sony
    support: 9
    probability: 0.319
    alternatives: {available_in_pink-at-nikon: 0.1418, no_it_is_not_available_in_pink-at-canon: 0.0709, counter-at-sony: 0.2588, time-at-sony: 0.2094}
    source: compiled
    evidence: [camera-shop-0-000128#3, camera-shop-0-000195#3, camera-shop-0-000390#4]
  - rule: IF customer nikon_come_colors, topic closing THEN say available_in_lots_of_colors-at-nikon
    support: 18
    probability: 0.5212
    alternatives: {time-at-sony: 0.2838, counter-at-sony: 0.1788, thanks_2-at-sony: 0.0108, think_for_stopping-at-sony: 0.0054}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer want_to_buy_the_eos, topic closing THEN say counter-at-sony
    support: 13
    probability: 0.9184
    alternatives: {time-at-sony: 0.0785, thanks_2-at-sony: 0.0022, think_for_stopping-at-sony: 0.001}
    source: compiled
    evidence: [camera-shop-0-000900#8]
  - rule: IF customer art_filters_on_that_one, topic closing THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 6
    probability: 0.2957
    alternatives: {no_it_is_not_full_of_artistic_modes-at-nikon: 0.2464, not_really_no-at-canon: 0.2464, full_of_artistic_modes_which_makes_it_great-at-sony: 0.0986, time-at-sony: 0.1128}
    source: compiled
    evidence: [camera-shop-0-000140#4, camera-shop-0-000278#11, camera-shop-0-000390#12]
  - rule: IF customer thank_i_ll_buy, topic closing THEN say counter-at-sony
    support: 11
    probability: 0.7882
    alternatives: {thanks_2-at-sony: 0.0963, time-at-sony: 0.0663, think_for_stopping-at-sony: 0.0491}
    source: compiled
    evidence: [camera-shop-0-000239#4, camera-shop-0-000577#4, camera-shop-0-001449#4]
  - rule: IF customer sony_points_and_shoot, topic closing THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 11
    probability: 0.4005
    alternatives: {not_really_no-at-sony: 0.1092, counter-at-sony: 0.3893, time-at-sony: 0.0881, thanks_2-at-sony: 0.0128}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000424#5, camera-shop-0-000605#10]
  - rule: IF customer most_right_see_out, topic closing THEN say thanks_2-at-sony
    support: 2
    probability: 0.4891
    alternatives: {think_for_stopping-at-sony: 0.2497, counter-at-sony: 0.2253, time-at-sony: 0.0359}
    source: compiled
    evidence: [camera-shop-0-000362#16, camera-shop-0-001589#11]
  - rule: IF customer coolpix_a_dslr, topic closing THEN say no_it_is_not_a_dslr-at-nikon
    support: 13
    probability: 0.4425
    alternatives: {not_really_no-at-nikon: 0.0681, counter-at-sony: 0.4154, time-at-sony: 0.0574, thanks_2-at-sony: 0.0166}
    source: compiled
    evidence: [camera-shop-0-000057#8, camera-shop-0-000320#4, camera-shop-0-000425#6]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want, topic closing THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 8
    probability: 0.3845
    alternatives: {canon_fully_manual_if_you_want-at-canon: 0.3365, thanks_2-at-sony: 0.1643, think_for_stopping-at-sony: 0.0827, time-at-sony: 0.032}
    source: compiled
    evidence: [camera-shop-0-000007#27, camera-shop-0-000060#6, camera-shop-0-000238#20]
  - rule: IF customer able_to_do_long_exposures, topic closing THEN say want_the_canon_it_is_able-at-canon
    support: 5
    probability: 0.3182
    alternatives: {want_the_canon_it_is_able-at-sony: 0.3182, able_to_do_long_exposures_one-at-sony: 0.1909, time-at-sony: 0.0935, thanks_2-at-sony: 0.0792}
    source: compiled
    evidence: [camera-shop-0-000004#6, camera-shop-0-000147#7, camera-shop-0-000187#13]
  - rule: IF customer one_that_is_more_quite, topic closing THEN say canon_is_the_one-at-canon
    support: 9
    probability: 0.326
    alternatives: {want_quite_cheap-at-nikon: 0.1449, sony_is_the_one-at-sony: 0.0724, thanks_2-at-sony: 0.3035, think_for_stopping-at-sony: 0.1531}
    source: compiled
    evidence: [camera-shop-0-000094#8, camera-shop-0-000184#8, camera-shop-0-000213#13]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic closing THEN say no_it_is_not_a_mirrorless_camera-at-canon
    support: 7
    probability: 0.5501
    alternatives: {not_really_no-at-canon: 0.2357, time-at-sony: 0.0884, thanks_2-at-sony: 0.0836, think_for_stopping-at-sony: 0.0422}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer points, topic closing THEN say thanks_2-at-sony
    support: 2
    probability: 0.6495
    alternatives: {think_for_stopping-at-sony: 0.3317, counter-at-sony: 0.0148, time-at-sony: 0.0041}
    source: compiled
    evidence: [camera-shop-0-000462#5, camera-shop-0-001688#22]
  - rule: IF customer what_colors_does_this_canon_come, topic closing THEN say no_not_available_in_lots_of_colors-at-canon
    support: 9
    probability: 0.3664
    alternatives: {not_really_no-at-canon: 0.1629, counter-at-sony: 0.2893, time-at-sony: 0.1336, thanks_2-at-sony: 0.0478}
    source: compiled
    evidence: [camera-shop-0-000094#13, camera-shop-0-000192#8, camera-shop-0-000556#20]
  - rule: IF customer sony_come, topic closing THEN say available_in_white-at-sony
    support: 10
    probability: 0.5108
    alternatives: {counter-at-sony: 0.2994, time-at-sony: 0.1704, thanks_2-at-sony: 0.0129, think_for_stopping-at-sony: 0.0065}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000082#6, camera-shop-0-000088#8]
  - rule: IF customer can_i_control_everything_manually_on_the_nikon, topic closing THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 9
    probability: 0.445
    alternatives: {not_really_no-at-nikon: 0.0989, counter-at-sony: 0.1606, time-at-sony: 0.1488, thanks_2-at-sony: 0.1467}
    source: compiled
    evidence: [camera-shop-0-000464#3, camera-shop-0-000504#5, camera-shop-0-000539#7]
  - rule: IF customer something_equipped_with_many_autofocus_points, topic closing THEN say equipped_with_many_autofocus_points_sony-at-sony
    support: 5
    probability: 0.375
    alternatives: {want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon: 0.225, equipped_with_many_autofocus_points_sony-at-nikon: 0.15, think_for_stopping-at-sony: 0.2485, counter-at-sony: 0.0015}
    source: compiled
    evidence: [camera-shop-0-000491#4, camera-shop-0-000510#6, camera-shop-0-001183#3]
  - rule: IF customer purple, topic closing THEN say available_in_purple-at-nikon
    support: 9
    probability: 0.5076
    alternatives: {counter-at-sony: 0.302, time-at-sony: 0.15, thanks_2-at-sony: 0.0267, think_for_stopping-at-sony: 0.0136}
    source: compiled
    evidence: [camera-shop-0-000007#41, camera-shop-0-000026#13, camera-shop-0-000112#3]
  - rule: IF customer something_great_at_high_iso_instead, topic closing THEN say canon_is_the_one_that_is_great_at_high_iso-at-canon
    support: 6
    probability: 0.5186
    alternatives: {great_at_high_iso-at-canon: 0.2593, time-at-sony: 0.1118, thanks_2-at-sony: 0.0733, think_for_stopping-at-sony: 0.037}
    source: compiled
    evidence: [camera-shop-0-000452#3, camera-shop-0-000455#4, camera-shop-0-000519#21]
  - rule: IF customer nikon_have_artistic_modes, topic closing THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 8
    probability: 0.6941
    alternatives: {not_really_no-at-nikon: 0.1735, time-at-sony: 0.0759, thanks_2-at-sony: 0.0375, think_for_stopping-at-sony: 0.019}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer nikon_2, topic closing THEN say no_it_is_not_on_the_expensive_side-at-nikon
    support: 5
    probability: 0.3609
    alternatives: {no_unfortunately_this_one_is_not-at-nikon: 0.1444, thanks_2-at-sony: 0.3112, think_for_stopping-at-sony: 0.159, counter-at-sony: 0.0245}
    source: compiled
    evidence: [camera-shop-0-000257#14]
  - rule: IF customer tell_he_about, topic closing THEN say sony_3-at-sony
    support: 5
    probability: 0.2807
    alternatives: {nikon_3-at-nikon: 0.2245, counter-at-sony: 0.2645, time-at-sony: 0.2149, thanks_2-at-sony: 0.0154}
    source: compiled
    evidence: [camera-shop-0-000569#3, camera-shop-0-000595#3, camera-shop-0-000657#4]
  - rule: IF customer one_expensive_side, topic closing THEN say expensive_side-at-canon
    support: 5
    probability: 0.3715
    alternatives: {want_the_canon_it_is_on_the_expensive_side-at-canon: 0.3715, think_for_stopping-at-sony: 0.2416, counter-at-sony: 0.0135, time-at-sony: 0.0018}
    source: compiled
    evidence: [camera-shop-0-000001#7, camera-shop-0-000088#21, camera-shop-0-000464#4]
  - rule: IF customer nikon_mirrorless, topic closing THEN say no_it_is_not_a_mirrorless_camera-at-nikon
    support: 9
    probability: 0.6011
    alternatives: {not_really_no-at-nikon: 0.2672, time-at-sony: 0.0836, thanks_2-at-sony: 0.0319, think_for_stopping-at-sony: 0.0162}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer heavy, topic closing THEN say quite_heavy-at-canon
    support: 5
    probability: 0.6065
    alternatives: {no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.2426, time-at-sony: 0.1125, thanks_2-at-sony: 0.0255, think_for_stopping-at-sony: 0.013}
    source: compiled
    evidence: [camera-shop-0-000170#7, camera-shop-0-000258#7, camera-shop-0-000680#12]
  - rule: IF customer how_heavy_is_the_canon, topic closing THEN say no_not_very_light-at-canon
    support: 6
    probability: 0.3898
    alternatives: {not_really_no-at-canon: 0.1299, counter-at-sony: 0.3781, time-at-sony: 0.0617, thanks_2-at-sony: 0.0405}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer canon_have_bulb, topic closing THEN say equipped-at-canon
    support: 10
    probability: 0.508
    alternatives: {counter-at-sony: 0.4193, time-at-sony: 0.0479, thanks_2-at-sony: 0.0164, think_for_stopping-at-sony: 0.0084}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer nikon_bulb, topic closing THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.5052
    alternatives: {time-at-sony: 0.1454, thanks_2-at-sony: 0.1454, counter-at-sony: 0.1281, think_for_stopping-at-sony: 0.0759}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer thank_which, topic closing THEN say thanks_2-at-sony
    support: 10
    probability: 0.6504
    alternatives: {think_for_stopping-at-sony: 0.3325, counter-at-sony: 0.0008, time-at-sony: 0.0002}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer can_long_exposure_2, topic closing THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 7
    probability: 0.6269
    alternatives: {not_really_no-at-nikon: 0.2687, time-at-sony: 0.0675, thanks_2-at-sony: 0.0245, think_for_stopping-at-sony: 0.0124}
    source: compiled
    evidence: [camera-shop-0-000059#7, camera-shop-0-000448#11, camera-shop-0-000652#3]
  - rule: IF customer thank_about, topic closing THEN say thanks_2-at-sony
    support: 4
    probability: 0.4433
    alternatives: {time-at-sony: 0.3083, think_for_stopping-at-sony: 0.2264, counter-at-sony: 0.022}
    source: compiled
    evidence: [camera-shop-0-001520#34, camera-shop-0-001593#9, camera-shop-0-001862#8]
  - rule: IF customer one_that_is_more_full_modes, topic closing THEN say sony_full_modes-at-sony
    support: 6
    probability: 0.519
    alternatives: {thanks_2-at-sony: 0.2426, think_for_stopping-at-sony: 0.1224, counter-at-sony: 0.0932, time-at-sony: 0.0227}
    source: compiled
    evidence: [camera-shop-0-000194#12, camera-shop-0-000448#10, camera-shop-0-000581#18]
  - rule: IF customer camera_expensive, topic closing THEN say expensive_side-at-canon
    support: 6
    probability: 0.5041
    alternatives: {time-at-sony: 0.255, thanks_2-at-sony: 0.1193, think_for_stopping-at-sony: 0.0639, counter-at-sony: 0.0577}
    source: compiled
    evidence: [camera-shop-0-000061#5, camera-shop-0-000331#25, camera-shop-0-000404#17]
  - rule: IF customer sony_have_a_full_frame_sensor, topic closing THEN say no_not_a_full_frame_camera-at-sony
    support: 7
    probability: 0.4075
    alternatives: {not_really_no-at-sony: 0.1164, counter-at-sony: 0.3841, time-at-sony: 0.0737, thanks_2-at-sony: 0.0182}
    source: compiled
    evidence: [camera-shop-0-000428#5, camera-shop-0-000546#3, camera-shop-0-000712#11]
  - rule: IF customer eos_cheap, topic closing THEN say no_it_is_not_quite_cheap-at-canon
    support: 5
    probability: 0.5072
    alternatives: {counter-at-sony: 0.2512, thanks_2-at-sony: 0.1432, think_for_stopping-at-sony: 0.0721, time-at-sony: 0.0264}
    source: compiled
    evidence: [camera-shop-0-000025#11, camera-shop-0-000429#4, camera-shop-0-000682#8]
  - rule: IF customer nikon_coolpix_come_in_pink, topic closing THEN say available_in_pink-at-nikon
    support: 8
    probability: 0.5179
    alternatives: {counter-at-sony: 0.2878, time-at-sony: 0.175, thanks_2-at-sony: 0.0128, think_for_stopping-at-sony: 0.0065}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer you, topic closing THEN say thanks_2-at-sony
    support: 3
    probability: 0.6508
    alternatives: {think_for_stopping-at-sony: 0.3324, counter-at-sony: 0.0023, time-at-sony: 0.0013}
    source: compiled
    evidence: [camera-shop-0-001132#8]
  - rule: IF customer canon_eos_pricey, topic closing THEN say expensive_side-at-canon
    support: 7
    probability: 0.5061
    alternatives: {counter-at-sony: 0.3756, thanks_2-at-sony: 0.0563, time-at-sony: 0.0334, think_for_stopping-at-sony: 0.0285}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000105#21, camera-shop-0-000750#5]
  - rule: IF customer how_much_is_this_canon, topic closing THEN say not_really_no-at-canon
    support: 5
    probability: 0.5116
    alternatives: {counter-at-sony: 0.3137, thanks_2-at-sony: 0.0729, time-at-sony: 0.0651, think_for_stopping-at-sony: 0.0368}
    source: compiled
    evidence: [camera-shop-0-000042#9, camera-shop-0-000849#5, camera-shop-0-001438#1]
  - rule: IF customer thanks, topic closing THEN say thanks_2-at-sony
    support: 3
    probability: 0.6507
    alternatives: {think_for_stopping-at-sony: 0.3326, time-at-sony: 0.0035, counter-at-sony: 0.0014}
    source: compiled
    evidence: [camera-shop-0-000829#9]
  - rule: IF customer uh, topic closing THEN say anything_else-at-sony
    support: 3
    probability: 0.5043
    alternatives: {thanks_2-at-sony: 0.324, think_for_stopping-at-sony: 0.1655, counter-at-sony: 0.0042, time-at-sony: 0.002}
    source: compiled
    evidence: [camera-shop-0-000015#7, camera-shop-0-000016#12, camera-shop-0-000307#9]
  - rule: IF customer thank_you_everyday_much, topic closing THEN say thanks_2-at-sony
    support: 3
    probability: 0.6504
    alternatives: {think_for_stopping-at-sony: 0.3324, time-at-sony: 0.0018, counter-at-sony: 0.0009}
    source: compiled
    evidence: [camera-shop-0-000819#23]
  - rule: IF customer ll_think_over, topic closing THEN say time-at-sony
    support: 5
    probability: 0.937
    alternatives: {counter-at-sony: 0.0625, thanks_2-at-sony: 0.0004, think_for_stopping-at-sony: 0.0001}
    source: compiled
    evidence: [camera-shop-0-000588#13]
  - rule: IF customer sony_come_in_black, topic closing THEN say available-at-sony
    support: 5
    probability: 0.5083
    alternatives: {counter-at-sony: 0.2648, time-at-sony: 0.1783, thanks_2-at-sony: 0.0323, think_for_stopping-at-sony: 0.0164}
    source: compiled
    evidence: [camera-shop-0-000086#19, camera-shop-0-000134#2, camera-shop-0-000194#21]
  - rule: IF silence, topic closing THEN say wait-at-counter
    support: 4387
    probability: 0.6739
    alternatives: {time-at-sony: 0.0029, thanks_2-at-sony: 0.0029, counter-at-sony: 0.0028, think_for_stopping-at-sony: 0.0015}
    source: compiled
    evidence: [camera-shop-0-000000#10, camera-shop-0-000004#12, camera-shop-0-000006#13]
  - rule: IF unknown, topic closing THEN say thanks_2-at-sony
    support: 137
    probability: 0.3579
    alternatives: {time-at-sony: 0.272, think_for_stopping-at-sony: 0.1828, counter-at-sony: 0.177}
    source: compiled
    evidence: [camera-shop-0-000018#11, camera-shop-0-000029#13, camera-shop-0-000040#10]
  # topic opening
  - rule: IF customer family_pictures, topic opening THEN say let-at-middle
    support: 896
    probability: 0.463
    alternatives: {let_s_have_a_look-at-middle: 0.1416, what-at-counter: 0.1407, thing_2-at-middle: 0.0783, sure_i_have_just_the_think-at-middle: 0.061}
    source: compiled
    evidence: [camera-shop-0-000002#2, camera-shop-0-000004#3, camera-shop-0-000006#2]
  - rule: IF customer thank, topic opening THEN say thanks_2-at-canon
    support: 378
    probability: 0.2283
    alternatives: {thanks_2-at-sony: 0.2211, thanks_2-at-nikon: 0.209, let_me_know-at-middle: 0.1732, let_me_know-at-counter: 0.1684}
    source: compiled
    evidence: [camera-shop-0-000001#10, camera-shop-0-000002#11, camera-shop-0-000003#5]
  - rule: IF customer hi_or_hello, topic opening THEN say how_can_i_help-at-middle
    support: 1076
    probability: 0.5958
    alternatives: {what-at-middle: 0.1911, how_cats_i_help-at-middle: 0.184, not_all_no-at-middle: 0.0197, nikon_the_sony_and_the_canon-at-middle: 0.0095}
    source: compiled
    evidence: [camera-shop-0-000000#1, camera-shop-0-000001#1, camera-shop-0-000002#1]
  - rule: IF customer think_about, topic opening THEN say time-at-canon
    support: 258
    probability: 0.2542
    alternatives: {time-at-sony: 0.2286, time-at-nikon: 0.2246, let-at-middle: 0.1725, nikon_the_sony_and_the_canon-at-middle: 0.12}
    source: compiled
    evidence: [camera-shop-0-000008#1]
  - rule: IF customer huh_or_see, topic opening THEN say anything_else-at-canon
    support: 200
    probability: 0.2423
    alternatives: {anything_else-at-sony: 0.2217, anything_else-at-nikon: 0.2169, let-at-middle: 0.199, nikon_the_sony_and_the_canon-at-middle: 0.1201}
    source: compiled
    evidence: [camera-shop-0-000001#2, camera-shop-0-000168#2, camera-shop-0-000168#3]
  - rule: IF customer camera, topic opening THEN say nikon_the_sony_and_the_canon-at-middle
    support: 487
    probability: 0.689
    alternatives: {what-at-middle: 0.1851, let_me_know-at-middle: 0.0437, let_me_know-at-counter: 0.0417, let-at-middle: 0.0405}
    source: compiled
    evidence: [camera-shop-0-000000#2, camera-shop-0-000002#3, camera-shop-0-000006#3]
  - rule: IF customer about_the_nikon, topic opening THEN say nikon_3-at-nikon
    support: 277
    probability: 0.5269
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2199, what-at-middle: 0.155, how_can_i_help-at-middle: 0.0541, let-at-middle: 0.0441}
    source: compiled
    evidence: [camera-shop-0-000003#3, camera-shop-0-000006#4, camera-shop-0-000017#1]
  - rule: IF customer about, topic opening THEN say canon_2-at-canon
    support: 287
    probability: 0.5263
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2269, what-at-middle: 0.1675, how_can_i_help-at-middle: 0.0528, let-at-middle: 0.0264}
    source: compiled
    evidence: [camera-shop-0-000000#3, camera-shop-0-000028#15, camera-shop-0-000029#2]
  - rule: IF customer thank_much_or_excuse_or_snapshots, topic opening THEN say how_can_i_help-at-middle
    support: 33
    probability: 0.2583
    alternatives: {let-at-middle: 0.1728, what-at-middle: 0.1104, how_cats_i_help-at-middle: 0.0798, nikon_the_sony_and_the_canon-at-middle: 0.0709}
    source: compiled
    evidence: [camera-shop-0-000015#1, camera-shop-0-000070#2, camera-shop-0-000093#1]
  - rule: IF customer about_the_sony, topic opening THEN say sony_3-at-sony
    support: 249
    probability: 0.5293
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2233, what-at-middle: 0.159, how_can_i_help-at-middle: 0.056, let-at-middle: 0.0324}
    source: compiled
    evidence: [camera-shop-0-000001#6, camera-shop-0-000004#8, camera-shop-0-000008#4]
  - rule: IF customer point_and_shoot, topic opening THEN say point_and_shoot_camera-at-nikon
    support: 73
    probability: 0.2482
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-sony: 0.2347, no_it_is_not_a_point_and_shoot_camera-at-canon: 0.1598, not_really_no-at-sony: 0.1394, let-at-middle: 0.2179}
    source: compiled
    evidence: [camera-shop-0-001655#4]
  - rule: IF customer how_autofocus, topic opening THEN say equipped_with_many_autofocus_points-at-nikon
    support: 70
    probability: 0.247
    alternatives: {equipped_with_many_autofocus_points-at-sony: 0.2399, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.2188, not_really_no-at-canon: 0.1588, how_can_i_help-at-middle: 0.1355}
    source: compiled
    evidence: [camera-shop-0-000939#4]
  - rule: IF customer retouch, topic opening THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 64
    probability: 0.2478
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-sony: 0.2129, no_not_equipped_with_glamour_retouch_effects-at-canon: 0.1974, not_really_no-at-canon: 0.12, how_can_i_help-at-middle: 0.222}
    source: compiled
    evidence: [camera-shop-0-000739#1, camera-shop-0-000846#1, camera-shop-0-000987#1]
  - rule: IF customer iso, topic opening THEN say great_at_high_iso-at-canon
    support: 63
    probability: 0.3038
    alternatives: {no_it_is_not_great_at_high_iso-at-sony: 0.1881, no_it_is_not_great_at_high_iso-at-nikon: 0.1446, not_really_no-at-sony: 0.1254, nikon_the_sony_and_the_canon-at-middle: 0.2381}
    source: compiled
    evidence: [camera-shop-0-000221#3, camera-shop-0-001563#1]
  - rule: IF customer ll, topic opening THEN say counter-at-nikon
    support: 167
    probability: 0.5842
    alternatives: {let-at-middle: 0.1795, how_can_i_help-at-middle: 0.1137, what-at-counter: 0.0677, let_s_have_a_look-at-middle: 0.0549}
    source: compiled
    evidence: [camera-shop-0-000605#1, camera-shop-0-000776#1]
  - rule: IF customer artistic_modes, topic opening THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 53
    probability: 0.2994
    alternatives: {full_of_artistic_modes_which_makes_it_great-at-sony: 0.1977, no_it_is_not_full_of_artistic_modes-at-canon: 0.1751, not_really_no-at-canon: 0.1186, let-at-middle: 0.2093}
    source: compiled
    evidence: [camera-shop-0-000001#8, camera-shop-0-000007#34, camera-shop-0-000014#4]
  - rule: IF customer one, topic opening THEN say not_really_no-at-nikon
    support: 39
    probability: 0.3781
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.1905, how_can_i_help-at-middle: 0.1876, let-at-middle: 0.1242, what-at-middle: 0.1196}
    source: compiled
    evidence: [camera-shop-0-000026#1]
  - rule: IF customer can_long_exposure, topic opening THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 56
    probability: 0.2422
    alternatives: {able_to_do_long_exposures_one-at-canon: 0.1903, able_to_do_long_exposures_one-at-sony: 0.1903, nikon_the_sony_and_the_canon-at-middle: 0.2312, let-at-middle: 0.1459}
    source: compiled
    evidence: [camera-shop-0-000028#9, camera-shop-0-000044#4, camera-shop-0-000058#9]
  - rule: IF customer ll_canon, topic opening THEN say counter-at-canon
    support: 145
    probability: 0.5512
    alternatives: {let-at-middle: 0.2446, what-at-counter: 0.0883, let_s_have_a_look-at-middle: 0.0746, thing_2-at-middle: 0.0413}
    source: compiled
    evidence: [camera-shop-0-000008#9, camera-shop-0-000009#12, camera-shop-0-000034#4]
  - rule: IF customer look, topic opening THEN say let_me_know-at-middle
    support: 129
    probability: 0.3857
    alternatives: {let_me_know-at-counter: 0.3776, not_all_no-at-middle: 0.1432, what-at-middle: 0.0663, nikon_the_sony_and_the_canon-at-middle: 0.0272}
    source: compiled
    evidence: [camera-shop-0-000009#2, camera-shop-0-000012#3, camera-shop-0-000016#2]
  - rule: IF customer come_in_purple, topic opening THEN say available_in_purple-at-nikon
    support: 38
    probability: 0.2354
    alternatives: {no_it_is_not_available-at-canon: 0.2354, no_it_is_not_available-at-sony: 0.192, not_really_no-at-sony: 0.1115, how_can_i_help-at-middle: 0.2257}
    source: compiled
    evidence: [camera-shop-0-001204#1, camera-shop-0-001384#1, camera-shop-0-001712#3]
  - rule: IF customer buy, topic opening THEN say counter-at-sony
    support: 132
    probability: 0.5495
    alternatives: {let-at-middle: 0.2435, what-at-counter: 0.0913, let_s_have_a_look-at-middle: 0.0746, thing_2-at-middle: 0.0411}
    source: compiled
    evidence: [camera-shop-0-000006#11, camera-shop-0-000016#26, camera-shop-0-000051#9]
  - rule: IF customer no_idea_yet_or_not_sure, topic opening THEN say let-at-middle
    support: 58
    probability: 0.459
    alternatives: {let_s_have_a_look-at-middle: 0.1403, what-at-counter: 0.1393, thing_2-at-middle: 0.0785, sure_i_have_just_the_think-at-middle: 0.0601}
    source: compiled
    evidence: [camera-shop-0-000122#3, camera-shop-0-000216#3, camera-shop-0-000228#3]
  - rule: IF customer light, topic opening THEN say light_2-at-sony
    support: 39
    probability: 0.2843
    alternatives: {light_2-at-nikon: 0.2333, no_not_very_light-at-canon: 0.2042, not_really_no-at-canon: 0.1531, what-at-middle: 0.1251}
    source: compiled
    evidence: [camera-shop-0-000342#3, camera-shop-0-000437#4]
  - rule: IF customer preset_modes, topic opening THEN say one_is_full_of_preset_modes-at-sony
    support: 45
    probability: 0.2981
    alternatives: {one_is_full_of_preset_modes-at-nikon: 0.2849, not_really_no-at-canon: 0.1126, no_not_full_of_preset_modes-at-canon: 0.106, nikon_the_sony_and_the_canon-at-middle: 0.1984}
    source: compiled
    evidence: [camera-shop-0-000006#6, camera-shop-0-000026#5, camera-shop-0-000049#6]
  - rule: IF customer control_manually_on_this_one, topic opening THEN say fully_manual_if_you_want-at-canon
    support: 45
    probability: 0.2844
    alternatives: {no_not_fully_manual_if_you_want-at-nikon: 0.2782, fully_manual_if_you_want-at-sony: 0.2402, let_s_have_a_look-at-middle: 0.0994, what-at-counter: 0.0978}
    source: compiled
    evidence: [camera-shop-0-001562#2, camera-shop-0-001905#2]
  - rule: IF customer come_in_pink, topic opening THEN say available_in_pink-at-nikon
    support: 38
    probability: 0.2735
    alternatives: {no_it_is_not_available_in_pink-at-canon: 0.2159, no_it_is_not_available_in_pink-at-sony: 0.1727, not_really_no-at-sony: 0.108, nikon_the_sony_and_the_canon-at-middle: 0.2298}
    source: compiled
    evidence: [camera-shop-0-000969#4, camera-shop-0-001959#4]
  - rule: IF customer scene_modes, topic opening THEN say no_not_full_of_preset_modes-at-canon
    support: 45
    probability: 0.2864
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.21, one_is_full_of_preset_modes-at-nikon: 0.2037, nikon_the_sony_and_the_canon-at-middle: 0.1756, let-at-middle: 0.1243}
    source: compiled
    evidence: [camera-shop-0-000007#20, camera-shop-0-000022#23, camera-shop-0-000028#5]
  - rule: IF customer full_frame_sensor, topic opening THEN say no_not_a_full_frame_camera-at-sony
    support: 38
    probability: 0.2997
    alternatives: {full_frame_camera-at-canon: 0.1972, no_not_a_full_frame_camera-at-nikon: 0.1814, not_really_no-at-sony: 0.0868, how_can_i_help-at-middle: 0.2349}
    source: compiled
    evidence: [camera-shop-0-000102#5, camera-shop-0-001471#1]
  - rule: IF customer help_or_high_or_osaka, topic opening THEN say how_can_i_help-at-middle
    support: 22
    probability: 0.4685
    alternatives: {what-at-middle: 0.1677, how_cats_i_help-at-middle: 0.1447, let-at-middle: 0.1178, nikon_the_sony_and_the_canon-at-middle: 0.0601}
    source: compiled
    evidence: [camera-shop-0-000004#1, camera-shop-0-000077#3, camera-shop-0-000130#1]
  - rule: IF customer expensive_or_sony, topic opening THEN say not_really_no-at-sony
    support: 22
    probability: 0.2439
    alternatives: {not_really_no-at-nikon: 0.2107, expensive_side-at-canon: 0.1219, how_can_i_help-at-middle: 0.2333, let-at-middle: 0.1902}
    source: compiled
    evidence: [camera-shop-0-000150#2, camera-shop-0-000468#1, camera-shop-0-000533#2]
  - rule: IF customer red, topic opening THEN say no_it_is_not_available_in_red-at-canon
    support: 27
    probability: 0.2344
    alternatives: {available_in_red-at-nikon: 0.2083, no_it_is_not_available_in_red-at-sony: 0.2083, not_really_no-at-canon: 0.1302, let-at-middle: 0.2187}
    source: compiled
    evidence: [camera-shop-0-000007#32, camera-shop-0-000042#17, camera-shop-0-000049#17]
  - rule: IF customer come_in_silver, topic opening THEN say available_silver-at-sony
    support: 34
    probability: 0.2687
    alternatives: {available_silver-at-nikon: 0.2371, no_not_available_in_silver-at-canon: 0.1976, nikon_the_sony_and_the_canon-at-middle: 0.1703, let-at-middle: 0.1263}
    source: compiled
    evidence: [camera-shop-0-000007#8, camera-shop-0-000007#26, camera-shop-0-000022#21]
  - rule: IF customer come_in_white, topic opening THEN say no_not_available_in_white-at-nikon
    support: 32
    probability: 0.3169
    alternatives: {no_not_available_in_white-at-canon: 0.1782, available_in_white-at-sony: 0.1584, not_really_no-at-canon: 0.1089, nikon_the_sony_and_the_canon-at-middle: 0.2376}
    source: compiled
    evidence: [camera-shop-0-000029#11, camera-shop-0-000045#14, camera-shop-0-000108#3]
  - rule: IF customer can_i_control_everything_manually, topic opening THEN say fully_manual_if_you_want-at-sony
    support: 35
    probability: 0.2813
    alternatives: {fully_manual_if_you_want-at-canon: 0.1929, not_really_no-at-nikon: 0.1929, no_not_fully_manual_if_you_want-at-nikon: 0.0884, nikon_the_sony_and_the_canon-at-middle: 0.2445}
    source: compiled
    evidence: [camera-shop-0-000005#6, camera-shop-0-000049#4, camera-shop-0-000091#6]
  - rule: IF customer canon_eos, topic opening THEN say expensive_side-at-canon
    support: 12
    probability: 0.332
    alternatives: {available-at-canon: 0.1383, nikon_the_sony_and_the_canon-at-middle: 0.2553, let-at-middle: 0.1674, what-at-middle: 0.107}
    source: compiled
    evidence: [camera-shop-0-000002#7, camera-shop-0-000094#10, camera-shop-0-000094#12]
  - rule: IF customer modes, topic opening THEN say not_really_no-at-canon
    support: 34
    probability: 0.3957
    alternatives: {one_is_full_of_preset_modes-at-nikon: 0.1629, one_is_full_of_preset_modes-at-sony: 0.1048, no_not_full_of_preset_modes-at-canon: 0.0931, how_can_i_help-at-middle: 0.2435}
    source: compiled
    evidence: [camera-shop-0-000720#1, camera-shop-0-001704#2, camera-shop-0-001873#1]
  - rule: IF customer how_much, topic opening THEN say quite_cheap-at-nikon
    support: 21
    probability: 0.2574
    alternatives: {no_it_is_not_quite_cheap-at-canon: 0.1838, quite_cheap-at-sony: 0.1715, not_really_no-at-canon: 0.147, nikon_the_sony_and_the_canon-at-middle: 0.2402}
    source: compiled
    evidence: [camera-shop-0-000022#25, camera-shop-0-000031#8, camera-shop-0-000053#13]
  - rule: IF customer dslr_camera, topic opening THEN say no_it_is_not_a_dslr-at-sony
    support: 18
    probability: 0.2405
    alternatives: {not_really_no-at-sony: 0.2138, dslr_one-at-canon: 0.1871, no_it_is_not_a_dslr-at-nikon: 0.1871, nikon_the_sony_and_the_canon-at-middle: 0.1715}
    source: compiled
    evidence: [camera-shop-0-000879#1, camera-shop-0-001649#1]
  - rule: IF customer black, topic opening THEN say available-at-canon
    support: 34
    probability: 0.2832
    alternatives: {available-at-nikon: 0.2415, available-at-sony: 0.1249, nikon_the_sony_and_the_canon-at-middle: 0.2295, let-at-middle: 0.1209}
    source: compiled
    evidence: [camera-shop-0-000022#11, camera-shop-0-000022#16, camera-shop-0-000105#16]
  - rule: IF customer alpha, topic opening THEN say anything_else-at-sony
    support: 3
    probability: 0.1111
    alternatives: {nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.1111, not_really_no-at-sony: 0.1111, let_s_have_a_look-at-middle: 0.0958, what-at-counter: 0.0947}
    source: compiled
    evidence: [camera-shop-0-000009#11, camera-shop-0-000010#5, camera-shop-0-000099#7]
  - rule: IF customer one_2, topic opening THEN say quite_cheap-at-sony
    support: 29
    probability: 0.2717
    alternatives: {no_it_is_not_quite_cheap-at-canon: 0.178, not_really_no-at-canon: 0.1498, quite_cheap-at-nikon: 0.1405, let-at-middle: 0.26}
    source: compiled
    evidence: [camera-shop-0-001707#2]
  - rule: IF customer mirrorless_cameras, topic opening THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.2394
    alternatives: {no_it_is_not_a_mirrorless_camera-at-nikon: 0.2268, no_it_is_not_a_mirrorless_camera-at-canon: 0.189, not_really_no-at-canon: 0.1512, let-at-middle: 0.1935}
    source: compiled
    evidence: [camera-shop-0-001420#1]
  - rule: IF customer one_expensive, topic opening THEN say expensive_side-at-canon
    support: 21
    probability: 0.3231
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.2, no_unfortunately_this_one_is_not-at-sony: 0.1385, no_it_is_not_on_the_expensive_side-at-sony: 0.1231, nikon_the_sony_and_the_canon-at-middle: 0.1697}
    source: compiled
    evidence: [camera-shop-0-001428#1, camera-shop-0-001448#1]
  - rule: IF customer full_frame, topic opening THEN say full_frame_camera-at-canon
    support: 27
    probability: 0.3891
    alternatives: {no_not_a_full_frame_camera-at-nikon: 0.1873, not_really_no-at-nikon: 0.1873, no_not_a_full_frame_camera-at-sony: 0.1152, what-at-middle: 0.1211}
    source: compiled
    evidence: [camera-shop-0-000560#3]
  - rule: IF customer control_manually_on_the_canon, topic opening THEN say fully_manual_if_you_want-at-canon
    support: 40
    probability: 0.4847
    alternatives: {fully_manual_if_you_want-at-sony: 0.1333, nikon_the_sony_and_the_canon-at-middle: 0.193, let-at-middle: 0.131, what-at-middle: 0.058}
    source: compiled
    evidence: [camera-shop-0-000025#9, camera-shop-0-000027#2, camera-shop-0-000037#7]
  - rule: IF customer modes_on_the_nikon, topic opening THEN say one_is_full_of_preset_modes-at-nikon
    support: 57
    probability: 0.6073
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.1468, what-at-middle: 0.0927, let-at-middle: 0.0872, how_can_i_help-at-middle: 0.0661}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer high_iso, topic opening THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 22
    probability: 0.3163
    alternatives: {not_really_no-at-sony: 0.1581, great_at_high_iso-at-canon: 0.1294, not_really_no-at-nikon: 0.1294, nikon_the_sony_and_the_canon-at-middle: 0.2668}
    source: compiled
    evidence: [camera-shop-0-000005#8, camera-shop-0-000053#9, camera-shop-0-000082#5]
  - rule: IF customer come_in_different_colors, topic opening THEN say available_in_lots_of_colors-at-nikon
    support: 22
    probability: 0.327
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.1635, no_not_available_in_lots_of_colors-at-sony: 0.1189, not_really_no-at-canon: 0.0892, how_can_i_help-at-middle: 0.3015}
    source: compiled
    evidence: [camera-shop-0-001074#1]
  - rule: IF customer nikon_a_point_and_shoot, topic opening THEN say point_and_shoot_camera-at-nikon
    support: 53
    probability: 0.6365
    alternatives: {let-at-middle: 0.175, let_me_know-at-middle: 0.0649, let_me_know-at-counter: 0.0634, let_s_have_a_look-at-middle: 0.0602}
    source: compiled
    evidence: [camera-shop-0-000007#24, camera-shop-0-000025#8, camera-shop-0-000054#5]
  - rule: IF customer modes_on_the_sony, topic opening THEN say one_is_full_of_preset_modes-at-sony
    support: 47
    probability: 0.576
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.1596, let-at-middle: 0.111, what-at-middle: 0.0957, how_can_i_help-at-middle: 0.0577}
    source: compiled
    evidence: [camera-shop-0-000069#4, camera-shop-0-000082#7, camera-shop-0-000137#2]
  - rule: IF customer iso_on_this_canon, topic opening THEN say great_at_high_iso-at-canon
    support: 48
    probability: 0.5917
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2103, let-at-middle: 0.1011, what-at-middle: 0.0627, let_s_have_a_look-at-middle: 0.0341}
    source: compiled
    evidence: [camera-shop-0-000019#2, camera-shop-0-000039#3, camera-shop-0-000045#8]
  - rule: IF customer can_long_exposure_canon, topic opening THEN say able_to_do_long_exposures_one-at-canon
    support: 39
    probability: 0.5445
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2278, let-at-middle: 0.1261, what-at-middle: 0.0631, let_s_have_a_look-at-middle: 0.0384}
    source: compiled
    evidence: [camera-shop-0-000049#8, camera-shop-0-000102#6, camera-shop-0-000117#11]
  - rule: IF customer art_filters_on_this_one, topic opening THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 12
    probability: 0.2553
    alternatives: {full_of_artistic_modes_which_makes_it_great-at-sony: 0.2339, not_really_no-at-canon: 0.1702, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1276, nikon_the_sony_and_the_canon-at-middle: 0.213}
    source: compiled
    evidence: [camera-shop-0-000079#4, camera-shop-0-000130#5, camera-shop-0-000187#16]
  - rule: IF customer camera_do_bulb, topic opening THEN say equipped-at-canon
    support: 21
    probability: 0.3446
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1477, not_really_no-at-sony: 0.1477, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.1149, let-at-middle: 0.2451}
    source: compiled
    evidence: [camera-shop-0-000011#4, camera-shop-0-000144#26, camera-shop-0-000177#12]
  - rule: IF customer iso_on_the_nikon, topic opening THEN say no_it_is_not_great_at_high_iso-at-nikon
    support: 39
    probability: 0.4722
    alternatives: {not_really_no-at-nikon: 0.1453, nikon_the_sony_and_the_canon-at-middle: 0.201, let-at-middle: 0.1209, what-at-middle: 0.0605}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer can_it_do_long_exposure, topic opening THEN say able_to_do_long_exposures_one-at-sony
    support: 35
    probability: 0.5681
    alternatives: {how_can_i_help-at-middle: 0.1827, let-at-middle: 0.1068, what-at-middle: 0.0768, nikon_the_sony_and_the_canon-at-middle: 0.0656}
    source: compiled
    evidence: [camera-shop-0-000295#1]
  - rule: IF customer black_2, topic opening THEN say available-at-sony
    support: 18
    probability: 0.3962
    alternatives: {available-at-canon: 0.1541, available-at-nikon: 0.088, nikon_the_sony_and_the_canon-at-middle: 0.2387, let-at-middle: 0.123}
    source: compiled
    evidence: [camera-shop-0-000005#11, camera-shop-0-000031#10, camera-shop-0-000066#7]
  - rule: IF customer one_of_those_mirrorless_cameras, topic opening THEN say mirrorless_camera-at-sony
    support: 17
    probability: 0.3285
    alternatives: {not_really_no-at-nikon: 0.2126, no_it_is_not_a_mirrorless_camera-at-nikon: 0.0966, nikon_the_sony_and_the_canon-at-middle: 0.2308, let-at-middle: 0.1315}
    source: compiled
    evidence: [camera-shop-0-000006#10, camera-shop-0-000009#8, camera-shop-0-000022#12]
  - rule: IF customer weigh_a_lot, topic opening THEN say no_it_is_not_quite_heavy-at-nikon
    support: 10
    probability: 0.2273
    alternatives: {not_really_no-at-nikon: 0.2273, quite_heavy-at-canon: 0.2273, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.1364, let-at-middle: 0.1569}
    source: compiled
    evidence: [camera-shop-0-000884#4, camera-shop-0-001575#4]
  - rule: IF customer how_autofocus_on_the_nikon, topic opening THEN say equipped_with_many_autofocus_points-at-nikon
    support: 40
    probability: 0.5778
    alternatives: {how_can_i_help-at-middle: 0.1815, what-at-middle: 0.1002, nikon_the_sony_and_the_canon-at-middle: 0.0853, how_cats_i_help-at-middle: 0.0551}
    source: compiled
    evidence: [camera-shop-0-000000#4, camera-shop-0-000115#4, camera-shop-0-000118#3]
  - rule: IF customer what_colors_come, topic opening THEN say no_not_available_in_lots_of_colors-at-sony
    support: 13
    probability: 0.2982
    alternatives: {not_really_no-at-sony: 0.2523, available_in_lots_of_colors-at-nikon: 0.2065, no_not_available_in_lots_of_colors-at-canon: 0.0918, let-at-middle: 0.1512}
    source: compiled
    evidence: [camera-shop-0-000048#6, camera-shop-0-000088#15, camera-shop-0-000105#14]
  - rule: IF customer alpha_2, topic opening THEN say full_of_artistic_modes_which_makes_it_great-at-sony
    support: 28
    probability: 0.5259
    alternatives: {how_can_i_help-at-middle: 0.2638, what-at-middle: 0.096, how_cats_i_help-at-middle: 0.0814, let-at-middle: 0.0328}
    source: compiled
    evidence: [camera-shop-0-000843#1]
  - rule: IF customer something_camera_instead, topic opening THEN say sony_it_is_available_in_white-at-sony
    support: 20
    probability: 0.3709
    alternatives: {want_the_nikon_it_is_available-at-nikon: 0.204, nikon_the_sony_and_the_canon-at-middle: 0.2928, what-at-middle: 0.0802, let-at-middle: 0.052}
    source: compiled
    evidence: [camera-shop-0-000025#4, camera-shop-0-000077#19, camera-shop-0-000223#4]
  - rule: IF customer come_in_silver_2, topic opening THEN say no_not_available_in_silver-at-canon
    support: 12
    probability: 0.3504
    alternatives: {available_silver-at-nikon: 0.2335, nikon_the_sony_and_the_canon-at-middle: 0.1891, what-at-middle: 0.1157, let-at-middle: 0.1114}
    source: compiled
    evidence: [camera-shop-0-000028#16, camera-shop-0-000049#19, camera-shop-0-000187#6]
  - rule: IF customer nikon_retouching, topic opening THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 35
    probability: 0.5589
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2506, let_me_shot-at-middle: 0.068, let-at-middle: 0.0614, what-at-middle: 0.0611}
    source: compiled
    evidence: [camera-shop-0-000056#7, camera-shop-0-000197#12, camera-shop-0-000199#4]
  - rule: IF customer full_frame_eos, topic opening THEN say full_frame_camera-at-canon
    support: 32
    probability: 0.5852
    alternatives: {how_can_i_help-at-middle: 0.1944, let-at-middle: 0.0898, what-at-middle: 0.0705, how_cats_i_help-at-middle: 0.0601}
    source: compiled
    evidence: [camera-shop-0-001186#1]
  - rule: IF customer tell_me_about_2, topic opening THEN say sony_3-at-sony
    support: 15
    probability: 0.357
    alternatives: {canon_2-at-canon: 0.1666, nikon_3-at-nikon: 0.1428, how_can_i_help-at-middle: 0.1974, let-at-middle: 0.1361}
    source: compiled
    evidence: [camera-shop-0-001453#1, camera-shop-0-001914#2, camera-shop-0-001937#1]
  - rule: IF customer art_filters_on_the_canon, topic opening THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 29
    probability: 0.5409
    alternatives: {not_really_no-at-canon: 0.1119, let-at-middle: 0.1483, nikon_the_sony_and_the_canon-at-middle: 0.1292, what-at-middle: 0.0698}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer something_dslr_instead, topic opening THEN say want_the_nikon_it_is_available-at-nikon
    support: 14
    probability: 0.4211
    alternatives: {sony_is_the_one-at-sony: 0.1203, want_the_canon-at-canon: 0.1203, how_can_i_help-at-middle: 0.2299, let-at-middle: 0.1084}
    source: compiled
    evidence: [camera-shop-0-000971#1]
  - rule: IF customer nikon, topic opening THEN say quite_cheap-at-nikon
    support: 26
    probability: 0.615
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.1491, let-at-middle: 0.1373, what-at-counter: 0.0571, what-at-middle: 0.0416}
    source: compiled
    evidence: [camera-shop-0-000081#3, camera-shop-0-000136#3, camera-shop-0-000158#4]
  - rule: IF customer version_or_shoot_afternoon, topic opening THEN say how_can_i_help-at-middle
    support: 18
    probability: 0.5964
    alternatives: {what-at-middle: 0.1906, how_cats_i_help-at-middle: 0.1842, not_all_no-at-middle: 0.0196, nikon_the_sony_and_the_canon-at-middle: 0.0092}
    source: compiled
    evidence: [camera-shop-0-000159#1, camera-shop-0-000161#1, camera-shop-0-000286#1]
  - rule: IF customer black_3, topic opening THEN say available-at-nikon
    support: 8
    probability: 0.25
    alternatives: {available-at-canon: 0.1562, available-at-sony: 0.1562, available_in_red-at-nikon: 0.1562, let-at-middle: 0.1902}
    source: compiled
    evidence: [camera-shop-0-000002#6, camera-shop-0-000007#12, camera-shop-0-000194#13]
  - rule: IF customer thank_2, topic opening THEN say how_can_i_help-at-middle
    support: 3
    probability: 0.4321
    alternatives: {what-at-middle: 0.1817, how_cats_i_help-at-middle: 0.1332, let_me_know-at-middle: 0.128, let_me_know-at-counter: 0.1251}
    source: compiled
    evidence: [camera-shop-0-000050#2, camera-shop-0-000772#1, camera-shop-0-000950#2]
  - rule: IF customer sony, topic opening THEN say quite_cheap-at-sony
    support: 32
    probability: 0.5854
    alternatives: {let-at-middle: 0.229, what-at-counter: 0.0756, let_s_have_a_look-at-middle: 0.0697, thing_2-at-middle: 0.0404}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_point_and_shoot, topic opening THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 25
    probability: 0.4901
    alternatives: {not_really_no-at-canon: 0.196, let-at-middle: 0.1626, nikon_the_sony_and_the_canon-at-middle: 0.0952, let_me_know-at-middle: 0.0561}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer sony_2, topic opening THEN say light_2-at-sony
    support: 25
    probability: 0.5964
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.1936, let-at-middle: 0.1123, what-at-middle: 0.0628, let_s_have_a_look-at-middle: 0.0348}
    source: compiled
    evidence: [camera-shop-0-000000#7, camera-shop-0-000054#4, camera-shop-0-000081#7]
  - rule: IF customer bulb_mode, topic opening THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.276
    alternatives: {not_really_no-at-sony: 0.207, equipped-at-canon: 0.1725, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1725, let-at-middle: 0.1721}
    source: compiled
    evidence: [camera-shop-0-000027#3, camera-shop-0-000086#26, camera-shop-0-000105#10]
  - rule: IF customer more_available, topic opening THEN say want_the_nikon_it_is_available-at-nikon
    support: 26
    probability: 0.5809
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2856, what-at-middle: 0.0732, let-at-middle: 0.0455, let_s_have_a_look-at-middle: 0.0148}
    source: compiled
    evidence: [camera-shop-0-000007#17, camera-shop-0-000049#15, camera-shop-0-000067#8]
  - rule: IF customer heavy_is_the_nikon, topic opening THEN say light_2-at-nikon
    support: 25
    probability: 0.5868
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2155, let-at-middle: 0.106, what-at-middle: 0.059, let_s_have_a_look-at-middle: 0.0328}
    source: compiled
    evidence: [camera-shop-0-000005#12, camera-shop-0-000117#5, camera-shop-0-000147#9]
  - rule: IF customer how_autofocus_sony, topic opening THEN say equipped_with_many_autofocus_points-at-sony
    support: 28
    probability: 0.6168
    alternatives: {how_can_i_help-at-middle: 0.1554, let-at-middle: 0.0864, what-at-middle: 0.0828, nikon_the_sony_and_the_canon-at-middle: 0.0586}
    source: compiled
    evidence: [camera-shop-0-000040#7, camera-shop-0-000047#3, camera-shop-0-000108#10]
  - rule: IF customer camera_mirrorless, topic opening THEN say how_can_i_help-at-middle
    support: 6
    probability: 0.5854
    alternatives: {what-at-middle: 0.1909, how_cats_i_help-at-middle: 0.1819, nikon_the_sony_and_the_canon-at-middle: 0.0219, not_all_no-at-middle: 0.0199}
    source: compiled
    evidence: [camera-shop-0-000138#1, camera-shop-0-000376#1, camera-shop-0-000494#1]
  - rule: IF customer much, topic opening THEN say thanks_2-at-sony
    support: 13
    probability: 0.3038
    alternatives: {thanks_2-at-nikon: 0.2337, thanks_2-at-canon: 0.0934, let_me_know-at-middle: 0.1872, let_me_know-at-counter: 0.1819}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000160#12, camera-shop-0-000166#12]
  - rule: IF customer bulb, topic opening THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 12
    probability: 0.3662
    alternatives: {equipped-at-canon: 0.2136, not_really_no-at-sony: 0.0916, nikon_the_sony_and_the_canon-at-middle: 0.2389, let-at-middle: 0.0897}
    source: compiled
    evidence: [camera-shop-0-000244#9, camera-shop-0-000245#5, camera-shop-0-000320#8]
  - rule: IF customer canon, topic opening THEN say quite_heavy-at-canon
    support: 19
    probability: 0.5486
    alternatives: {how_can_i_help-at-middle: 0.251, what-at-middle: 0.0923, how_cats_i_help-at-middle: 0.0775, nikon_the_sony_and_the_canon-at-middle: 0.0306}
    source: compiled
    evidence: [camera-shop-0-001260#1]
  - rule: IF customer can_that_one_do_long_exposure, topic opening THEN say able_to_do_long_exposures_one-at-sony
    support: 11
    probability: 0.3567
    alternatives: {able_to_do_long_exposures_one-at-canon: 0.227, no_it_is_not_able_to_do_long_exposures-at-nikon: 0.0649, nikon_the_sony_and_the_canon-at-middle: 0.2172, let-at-middle: 0.1342}
    source: compiled
    evidence: [camera-shop-0-000026#4, camera-shop-0-000054#6, camera-shop-0-000062#20]
  - rule: IF customer dslr, topic opening THEN say dslr_one-at-canon
    support: 11
    probability: 0.4181
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.152, no_it_is_not_a_dslr-at-nikon: 0.076, not_really_no-at-sony: 0.076, nikon_the_sony_and_the_canon-at-middle: 0.2778}
    source: compiled
    evidence: [camera-shop-0-000062#13, camera-shop-0-000083#5, camera-shop-0-000101#5]
  - rule: IF customer come_in_silver_3, topic opening THEN say available_silver-at-nikon
    support: 15
    probability: 0.4523
    alternatives: {available_silver-at-sony: 0.1809, nikon_the_sony_and_the_canon-at-middle: 0.1502, what-at-middle: 0.1144, let-at-middle: 0.1022}
    source: compiled
    evidence: [camera-shop-0-000005#13, camera-shop-0-000159#4, camera-shop-0-000185#8]
  - rule: IF customer can_the_canon_eos_do_beauty_retouching, topic opening THEN say no_not_equipped_with_glamour_retouch_effects-at-canon
    support: 16
    probability: 0.4595
    alternatives: {not_really_no-at-canon: 0.1723, nikon_the_sony_and_the_canon-at-middle: 0.1972, let-at-middle: 0.1007, what-at-middle: 0.0703}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer modes_on_the_eos, topic opening THEN say no_not_full_of_preset_modes-at-canon
    support: 13
    probability: 0.4553
    alternatives: {not_really_no-at-canon: 0.1751, one_is_full_of_preset_modes-at-sony: 0.07, nikon_the_sony_and_the_canon-at-middle: 0.1735, let-at-middle: 0.126}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer canon_a_dslr, topic opening THEN say dslr_one-at-canon
    support: 23
    probability: 0.5729
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2627, let-at-middle: 0.0732, what-at-middle: 0.0681, let_s_have_a_look-at-middle: 0.0232}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer weigh_a_lot_2, topic opening THEN say quite_heavy-at-canon
    support: 9
    probability: 0.3377
    alternatives: {not_really_no-at-sony: 0.2251, no_it_is_not_quite_heavy-at-sony: 0.1126, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.1126, nikon_the_sony_and_the_canon-at-middle: 0.212}
    source: compiled
    evidence: [camera-shop-0-000021#6, camera-shop-0-000123#9, camera-shop-0-000282#4]
  - rule: IF customer sony_full_manual_control, topic opening THEN say fully_manual_if_you_want-at-sony
    support: 22
    probability: 0.5991
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2051, let-at-middle: 0.1074, what-at-middle: 0.0554, let_s_have_a_look-at-middle: 0.0329}
    source: compiled
    evidence: [camera-shop-0-000051#5, camera-shop-0-000052#20, camera-shop-0-000460#3]
  - rule: IF customer much_2, topic opening THEN say thanks_2-at-nikon
    support: 7
    probability: 0.3191
    alternatives: {anything_else-at-nikon: 0.2279, thanks_2-at-canon: 0.1367, what-at-sony: 0.1367, let_me_know-at-middle: 0.1795}
    source: compiled
    evidence: [camera-shop-0-000007#25, camera-shop-0-000044#10, camera-shop-0-000236#11]
  - rule: IF customer come_in_different_colors_2, topic opening THEN say not_really_no-at-canon
    support: 8
    probability: 0.274
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.2055, no_not_available_in_lots_of_colors-at-sony: 0.2055, nikon_the_sony_and_the_canon-at-middle: 0.1959, let-at-middle: 0.1191}
    source: compiled
    evidence: [camera-shop-0-000010#11, camera-shop-0-000027#4, camera-shop-0-000107#8]
  - rule: IF customer thank_3, topic opening THEN say thanks_2-at-nikon
    support: 12
    probability: 0.3911
    alternatives: {thanks_2-at-canon: 0.1304, thanks_2-at-sony: 0.1304, let_me_know-at-middle: 0.1766, let_me_know-at-counter: 0.1716}
    source: compiled
    evidence: [camera-shop-0-000031#12, camera-shop-0-000057#10, camera-shop-0-000119#13]
  - rule: IF customer subject, topic opening THEN say how_can_i_help-at-middle
    support: 2
    probability: 0.2107
    alternatives: {let-at-middle: 0.1669, what-at-middle: 0.0991, nikon_the_sony_and_the_canon-at-middle: 0.0758, let_me_know-at-middle: 0.0702}
    source: compiled
    evidence: [camera-shop-0-000040#3, camera-shop-0-000257#1, camera-shop-0-000463#1]
  - rule: IF customer what_but_nikon, topic opening THEN say how_can_i_help-at-middle
    support: 10
    probability: 0.5949
    alternatives: {what-at-middle: 0.1914, how_cats_i_help-at-middle: 0.1837, not_all_no-at-middle: 0.0192, nikon_the_sony_and_the_canon-at-middle: 0.0109}
    source: compiled
    evidence: [camera-shop-0-000052#1, camera-shop-0-000106#1, camera-shop-0-000966#1]
  - rule: IF customer nikon_come_in_red, topic opening THEN say available_in_red-at-nikon
    support: 13
    probability: 0.5051
    alternatives: {no_it_is_not_available_in_red-at-sony: 0.0777, not_really_no-at-sony: 0.0777, nikon_the_sony_and_the_canon-at-middle: 0.2241, let-at-middle: 0.1155}
    source: compiled
    evidence: [camera-shop-0-000042#6, camera-shop-0-000114#4, camera-shop-0-000176#3]
  - rule: IF customer can_i_get_this_nikon, topic opening THEN say available-at-nikon
    support: 12
    probability: 0.5861
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2046, let-at-middle: 0.1128, what-at-middle: 0.0614, what-at-counter: 0.0351}
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer sony_mirrorless, topic opening THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.5791
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2302, let-at-middle: 0.1011, what-at-middle: 0.058, let_s_have_a_look-at-middle: 0.0316}
    source: compiled
    evidence: [camera-shop-0-000044#6, camera-shop-0-000190#12, camera-shop-0-000221#17]
  - rule: IF customer sony_come_in_pink, topic opening THEN say no_it_is_not_available_in_pink-at-sony
    support: 9
    probability: 0.4245
    alternatives: {available_in_pink-at-nikon: 0.1887, no_it_is_not_available_in_pink-at-canon: 0.0943, nikon_the_sony_and_the_canon-at-middle: 0.1618, what-at-middle: 0.1306}
    source: compiled
    evidence: [camera-shop-0-000128#3, camera-shop-0-000195#3, camera-shop-0-000390#4]
  - rule: IF customer nikon_come_colors, topic opening THEN say available_in_lots_of_colors-at-nikon
    support: 18
    probability: 0.5676
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2451, what-at-middle: 0.116, let-at-middle: 0.0483, how_can_i_help-at-middle: 0.0231}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer want_to_buy_the_eos, topic opening THEN say counter-at-canon
    support: 10
    probability: 0.4533
    alternatives: {counter-at-nikon: 0.136, let-at-middle: 0.2448, what-at-counter: 0.091, let_s_have_a_look-at-middle: 0.0748}
    source: compiled
    evidence: [camera-shop-0-000085#3, camera-shop-0-000115#11, camera-shop-0-000269#7]
  - rule: IF customer art_filters_on_that_one, topic opening THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 6
    probability: 0.2663
    alternatives: {no_it_is_not_full_of_artistic_modes-at-nikon: 0.222, not_really_no-at-canon: 0.222, full_of_artistic_modes_which_makes_it_great-at-sony: 0.0888, nikon_the_sony_and_the_canon-at-middle: 0.201}
    source: compiled
    evidence: [camera-shop-0-000140#4, camera-shop-0-000278#11, camera-shop-0-000390#12]
  - rule: IF customer sony_points_and_shoot, topic opening THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 11
    probability: 0.5278
    alternatives: {not_really_no-at-sony: 0.144, let-at-middle: 0.1673, nikon_the_sony_and_the_canon-at-middle: 0.1047, let_s_have_a_look-at-middle: 0.0562}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000424#5, camera-shop-0-000605#10]
  - rule: IF customer most_right_see_out, topic opening THEN say how_can_i_help-at-middle
    support: 3
    probability: 0.2503
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.1723, let-at-middle: 0.1668, what-at-middle: 0.1286, how_cats_i_help-at-middle: 0.0772}
    source: compiled
    evidence: [camera-shop-0-000712#1, camera-shop-0-000760#3, camera-shop-0-000823#3]
  - rule: IF customer coolpix_a_dslr, topic opening THEN say no_it_is_not_a_dslr-at-nikon
    support: 13
    probability: 0.5201
    alternatives: {not_really_no-at-nikon: 0.08, nikon_the_sony_and_the_canon-at-middle: 0.2433, let-at-middle: 0.0918, what-at-middle: 0.0648}
    source: compiled
    evidence: [camera-shop-0-000057#8, camera-shop-0-000320#4, camera-shop-0-000425#6]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want, topic opening THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 8
    probability: 0.3281
    alternatives: {canon_fully_manual_if_you_want-at-canon: 0.2871, let-at-middle: 0.2391, let_s_have_a_look-at-middle: 0.0733, what-at-counter: 0.0725}
    source: compiled
    evidence: [camera-shop-0-000007#27, camera-shop-0-000060#6, camera-shop-0-000238#20]
  - rule: IF customer able_to_do_long_exposures, topic opening THEN say want_the_canon_it_is_able-at-canon
    support: 5
    probability: 0.2584
    alternatives: {want_the_canon_it_is_able-at-sony: 0.2584, able_to_do_long_exposures_one-at-sony: 0.1551, nikon_the_sony_and_the_canon-at-middle: 0.2294, let-at-middle: 0.0988}
    source: compiled
    evidence: [camera-shop-0-000004#6, camera-shop-0-000147#7, camera-shop-0-000187#13]
  - rule: IF customer one_that_is_more_quite, topic opening THEN say canon_is_the_one-at-canon
    support: 9
    probability: 0.3703
    alternatives: {want_quite_cheap-at-nikon: 0.1646, sony_is_the_one-at-sony: 0.0823, nikon_the_sony_and_the_canon-at-middle: 0.3103, what-at-middle: 0.0725}
    source: compiled
    evidence: [camera-shop-0-000094#8, camera-shop-0-000184#8, camera-shop-0-000213#13]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic opening THEN say no_it_is_not_a_mirrorless_camera-at-canon
    support: 7
    probability: 0.4284
    alternatives: {not_really_no-at-canon: 0.1836, nikon_the_sony_and_the_canon-at-middle: 0.2059, let-at-middle: 0.1172, what-at-middle: 0.065}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer points, topic opening THEN say how_can_i_help-at-middle
    support: 7
    probability: 0.5279
    alternatives: {what-at-middle: 0.1836, how_cats_i_help-at-middle: 0.163, let-at-middle: 0.0604, nikon_the_sony_and_the_canon-at-middle: 0.0593}
    source: compiled
    evidence: [camera-shop-0-000006#1, camera-shop-0-000012#1, camera-shop-0-000030#1]
  - rule: IF customer what_colors_does_this_canon_come, topic opening THEN say no_not_available_in_lots_of_colors-at-canon
    support: 9
    probability: 0.4323
    alternatives: {not_really_no-at-canon: 0.1921, nikon_the_sony_and_the_canon-at-middle: 0.1824, let-at-middle: 0.0984, what-at-middle: 0.0947}
    source: compiled
    evidence: [camera-shop-0-000094#13, camera-shop-0-000192#8, camera-shop-0-000556#20]
  - rule: IF customer sony_come, topic opening THEN say available_in_white-at-sony
    support: 10
    probability: 0.6335
    alternatives: {let-at-middle: 0.1268, nikon_the_sony_and_the_canon-at-middle: 0.1005, what-at-middle: 0.0791, how_can_i_help-at-middle: 0.06}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000082#6, camera-shop-0-000088#8]
  - rule: IF customer can_i_control_everything_manually_on_the_nikon, topic opening THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 9
    probability: 0.5116
    alternatives: {not_really_no-at-nikon: 0.1137, nikon_the_sony_and_the_canon-at-middle: 0.1859, let-at-middle: 0.1277, what-at-middle: 0.0611}
    source: compiled
    evidence: [camera-shop-0-000464#3, camera-shop-0-000504#5, camera-shop-0-000539#7]
  - rule: IF customer something_equipped_with_many_autofocus_points, topic opening THEN say equipped_with_many_autofocus_points_sony-at-sony
    support: 5
    probability: 0.3695
    alternatives: {want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon: 0.2217, equipped_with_many_autofocus_points_sony-at-nikon: 0.1478, nikon_the_sony_and_the_canon-at-middle: 0.1847, let_me_know-at-middle: 0.0762}
    source: compiled
    evidence: [camera-shop-0-000491#4, camera-shop-0-000510#6, camera-shop-0-001183#3]
  - rule: IF customer purple, topic opening THEN say available_in_purple-at-nikon
    support: 9
    probability: 0.5939
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.1966, let-at-middle: 0.1091, what-at-middle: 0.0665, let_s_have_a_look-at-middle: 0.034}
    source: compiled
    evidence: [camera-shop-0-000007#41, camera-shop-0-000026#13, camera-shop-0-000112#3]
  - rule: IF customer something_great_at_high_iso_instead, topic opening THEN say canon_is_the_one_that_is_great_at_high_iso-at-canon
    support: 6
    probability: 0.4182
    alternatives: {great_at_high_iso-at-canon: 0.2091, let-at-middle: 0.1728, nikon_the_sony_and_the_canon-at-middle: 0.1468, let_s_have_a_look-at-middle: 0.0531}
    source: compiled
    evidence: [camera-shop-0-001013#2]
  - rule: IF customer nikon_have_artistic_modes, topic opening THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 8
    probability: 0.5114
    alternatives: {not_really_no-at-nikon: 0.1278, nikon_the_sony_and_the_canon-at-middle: 0.1512, let-at-middle: 0.1482, what-at-middle: 0.0613}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer shot_photos_canon, topic opening THEN say sony_3-at-sony
    support: 2
    probability: 0.3138
    alternatives: {thanks_2-at-nikon: 0.3138, how_can_i_help-at-middle: 0.1677, nikon_the_sony_and_the_canon-at-middle: 0.1181, what-at-middle: 0.0867}
    source: compiled
    evidence: [camera-shop-0-000239#1, camera-shop-0-000611#2]
  - rule: IF customer nikon_2, topic opening THEN say no_it_is_not_on_the_expensive_side-at-nikon
    support: 5
    probability: 0.4658
    alternatives: {no_unfortunately_this_one_is_not-at-nikon: 0.1863, nikon_the_sony_and_the_canon-at-middle: 0.1905, let-at-middle: 0.0963, what-at-middle: 0.061}
    source: compiled
    evidence: [camera-shop-0-000040#4, camera-shop-0-000257#14, camera-shop-0-000440#3]
  - rule: IF customer tell_he_about, topic opening THEN say sony_3-at-sony
    support: 5
    probability: 0.32
    alternatives: {nikon_3-at-nikon: 0.256, nikon_the_sony_and_the_canon-at-middle: 0.2132, what-at-middle: 0.1553, how_can_i_help-at-middle: 0.0555}
    source: compiled
    evidence: [camera-shop-0-000569#3, camera-shop-0-000595#3, camera-shop-0-000657#4]
  - rule: IF customer one_expensive_side, topic opening THEN say expensive_side-at-canon
    support: 5
    probability: 0.3208
    alternatives: {want_the_canon_it_is_on_the_expensive_side-at-canon: 0.3208, nikon_the_sony_and_the_canon-at-middle: 0.2235, let-at-middle: 0.0716, what-at-middle: 0.0634}
    source: compiled
    evidence: [camera-shop-0-000001#7, camera-shop-0-000088#21, camera-shop-0-000464#4]
  - rule: IF customer nikon_mirrorless, topic opening THEN say no_it_is_not_a_mirrorless_camera-at-nikon
    support: 9
    probability: 0.4165
    alternatives: {not_really_no-at-nikon: 0.1851, nikon_the_sony_and_the_canon-at-middle: 0.2245, let-at-middle: 0.1128, what-at-middle: 0.0611}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer heavy, topic opening THEN say quite_heavy-at-canon
    support: 5
    probability: 0.4577
    alternatives: {no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.1831, let-at-middle: 0.1671, nikon_the_sony_and_the_canon-at-middle: 0.1319, what-at-middle: 0.0602}
    source: compiled
    evidence: [camera-shop-0-000170#7, camera-shop-0-000258#7, camera-shop-0-000680#12]
  - rule: IF customer how_heavy_is_the_canon, topic opening THEN say no_not_very_light-at-canon
    support: 6
    probability: 0.4727
    alternatives: {not_really_no-at-canon: 0.1576, nikon_the_sony_and_the_canon-at-middle: 0.1853, let-at-middle: 0.1154, what-at-middle: 0.069}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer canon_have_bulb, topic opening THEN say equipped-at-canon
    support: 10
    probability: 0.562
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2416, let_me_shot-at-middle: 0.1068, what-at-middle: 0.0575, let-at-middle: 0.0321}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer nikon_bulb, topic opening THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.5954
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2043, let-at-middle: 0.0832, what-at-middle: 0.0617, let_me_shot-at-middle: 0.0554}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer come, topic opening THEN say how_can_i_help-at-middle
    support: 3
    probability: 0.5928
    alternatives: {what-at-middle: 0.1918, how_cats_i_help-at-middle: 0.183, not_all_no-at-middle: 0.0201, nikon_the_sony_and_the_canon-at-middle: 0.0123}
    source: compiled
    evidence: [camera-shop-0-000024#1, camera-shop-0-000399#1, camera-shop-0-000677#1]
  - rule: IF customer thank_which, topic opening THEN say thanks_2-at-canon
    support: 6
    probability: 0.3533
    alternatives: {thanks_2-at-sony: 0.2355, let_me_know-at-middle: 0.1766, let_me_know-at-counter: 0.1717, nikon_the_sony_and_the_canon-at-middle: 0.063}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer can_long_exposure_2, topic opening THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 7
    probability: 0.4304
    alternatives: {not_really_no-at-nikon: 0.1845, nikon_the_sony_and_the_canon-at-middle: 0.1944, let-at-middle: 0.1334, what-at-middle: 0.0573}
    source: compiled
    evidence: [camera-shop-0-000059#7, camera-shop-0-000448#11, camera-shop-0-000652#3]
  - rule: IF customer thank_about, topic opening THEN say thanks_2-at-sony
    support: 2
    probability: 0.3124
    alternatives: {time-at-nikon: 0.3124, let_me_know-at-middle: 0.1366, let_me_know-at-counter: 0.1327, nikon_the_sony_and_the_canon-at-middle: 0.1058}
    source: compiled
    evidence: [camera-shop-0-000070#8, camera-shop-0-000303#9, camera-shop-0-000414#15]
  - rule: IF customer one_that_is_more_full_modes, topic opening THEN say sony_full_modes-at-sony
    support: 6
    probability: 0.6529
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.187, let-at-middle: 0.0815, what-at-middle: 0.0524, let_s_have_a_look-at-middle: 0.0262}
    source: compiled
    evidence: [camera-shop-0-000194#12, camera-shop-0-000448#10, camera-shop-0-000581#18]
  - rule: IF customer camera_expensive, topic opening THEN say expensive_side-at-canon
    support: 6
    probability: 0.6006
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2039, let-at-middle: 0.099, what-at-middle: 0.0652, let_s_have_a_look-at-middle: 0.0314}
    source: compiled
    evidence: [camera-shop-0-000061#5, camera-shop-0-000331#25, camera-shop-0-000404#17]
  - rule: IF customer sony_have_a_full_frame_sensor, topic opening THEN say no_not_a_full_frame_camera-at-sony
    support: 7
    probability: 0.5055
    alternatives: {not_really_no-at-sony: 0.1444, nikon_the_sony_and_the_canon-at-middle: 0.1816, let-at-middle: 0.1074, what-at-middle: 0.0611}
    source: compiled
    evidence: [camera-shop-0-000428#5, camera-shop-0-000546#3, camera-shop-0-000712#11]
  - rule: IF customer eos_cheap, topic opening THEN say no_it_is_not_quite_cheap-at-canon
    support: 5
    probability: 0.5969
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.1674, let-at-middle: 0.1345, what-at-counter: 0.0588, what-at-middle: 0.0424}
    source: compiled
    evidence: [camera-shop-0-000025#11, camera-shop-0-000429#4, camera-shop-0-000682#8]
  - rule: IF customer can_it_do_bulb_exposures, topic opening THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 3
    probability: 0.286
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.1907, not_really_no-at-sony: 0.1907, nikon_the_sony_and_the_canon-at-middle: 0.2267, let-at-middle: 0.1059}
    source: compiled
    evidence: [camera-shop-0-000016#24, camera-shop-0-000080#8, camera-shop-0-000241#2]
  - rule: IF customer nikon_coolpix_come_in_pink, topic opening THEN say available_in_pink-at-nikon
    support: 8
    probability: 0.603
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.1468, what-at-middle: 0.1099, let-at-middle: 0.0722, how_can_i_help-at-middle: 0.0682}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer you, topic opening THEN say anything_else-at-nikon
    support: 2
    probability: 0.3643
    alternatives: {thanks_2-at-nikon: 0.3643, what-at-middle: 0.1306, how_cats_i_help-at-middle: 0.1248, not_all_no-at-middle: 0.0159}
    source: compiled
    evidence: [camera-shop-0-000508#1]
  - rule: IF customer canon_eos_pricey, topic opening THEN say expensive_side-at-canon
    support: 7
    probability: 0.5852
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.2312, let-at-middle: 0.0939, what-at-middle: 0.061, let_s_have_a_look-at-middle: 0.0287}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000105#21, camera-shop-0-000750#5]
  - rule: IF customer and, topic opening THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 2
    probability: 0.5133
    alternatives: {how_can_i_help-at-middle: 0.2928, what-at-middle: 0.094, how_cats_i_help-at-middle: 0.0904, not_all_no-at-middle: 0.0095}
    source: compiled
    evidence: [camera-shop-0-001551#1]
  - rule: IF customer say_, topic opening THEN say how_can_i_help-at-middle
    support: 2
    probability: 0.5898
    alternatives: {what-at-middle: 0.1928, how_cats_i_help-at-middle: 0.1821, not_all_no-at-middle: 0.02, nikon_the_sony_and_the_canon-at-middle: 0.0152}
    source: compiled
    evidence: [camera-shop-0-000363#1, camera-shop-0-001027#1]
  - rule: IF customer many_outdoors_points, topic opening THEN say equipped_with_many_autofocus_points-at-sony
    support: 4
    probability: 0.5944
    alternatives: {how_can_i_help-at-middle: 0.148, nikon_the_sony_and_the_canon-at-middle: 0.1067, what-at-middle: 0.0899, let-at-middle: 0.0609}
    source: compiled
    evidence: [camera-shop-0-000505#11, camera-shop-0-000581#17, camera-shop-0-000907#17]
  - rule: IF customer night_iso, topic opening THEN say great_at_high_iso-at-canon
    support: 2
    probability: 0.5125
    alternatives: {how_can_i_help-at-middle: 0.2933, what-at-middle: 0.0941, how_cats_i_help-at-middle: 0.0906, not_all_no-at-middle: 0.0095}
    source: compiled
    evidence: [camera-shop-0-001785#1]
  - rule: IF customer how_much_is_this_canon, topic opening THEN say not_really_no-at-canon
    support: 5
    probability: 0.616
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.1502, let-at-middle: 0.1258, what-at-middle: 0.0684, let_s_have_a_look-at-middle: 0.0397}
    source: compiled
    evidence: [camera-shop-0-000042#9, camera-shop-0-000849#5, camera-shop-0-001438#1]
  - rule: IF customer thanks, topic opening THEN say thanks_2-at-sony
    support: 3
    probability: 0.2044
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.1078, not_all_no-at-middle: 0.1066, what-at-middle: 0.0592, let-at-middle: 0.0263}
    source: compiled
    evidence: [camera-shop-0-000522#4, camera-shop-0-000580#15, camera-shop-0-000829#9]
  - rule: IF customer i, topic opening THEN say anything_else-at-sony
    support: 3
    probability: 0.5289
    alternatives: {how_can_i_help-at-middle: 0.1927, nikon_the_sony_and_the_canon-at-middle: 0.1258, what-at-middle: 0.0932, how_cats_i_help-at-middle: 0.0594}
    source: compiled
    evidence: [camera-shop-0-000248#3, camera-shop-0-001899#1]
  - rule: IF customer i_2, topic opening THEN say anything_else-at-nikon
    support: 2
    probability: 0.6045
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.1677, let-at-middle: 0.1307, what-at-middle: 0.0568, what-at-counter: 0.0402}
    source: compiled
    evidence: [camera-shop-0-000232#4, camera-shop-0-000526#13, camera-shop-0-001324#21]
  - rule: IF customer point_any_shoot, topic opening THEN say point_and_shoot_camera-at-nikon
    support: 3
    probability: 0.6404
    alternatives: {let-at-middle: 0.171, let_me_know-at-middle: 0.0656, let_me_know-at-counter: 0.0641, let_s_have_a_look-at-middle: 0.0589}
    source: compiled
    evidence: [camera-shop-0-000816#11, camera-shop-0-001520#20, camera-shop-0-001534#4]
  - rule: IF customer one_come_in_fine, topic opening THEN say available_in_pink-at-nikon
    support: 2
    probability: 0.5965
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.1565, what-at-middle: 0.0853, how_can_i_help-at-middle: 0.084, let-at-middle: 0.0777}
    source: compiled
    evidence: [camera-shop-0-000226#4, camera-shop-0-000605#8, camera-shop-0-001426#4]
  - rule: IF customer uh, topic opening THEN say anything_else-at-sony
    support: 3
    probability: 0.6236
    alternatives: {let-at-middle: 0.1113, let_me_know-at-middle: 0.1049, let_me_know-at-counter: 0.1019, nikon_the_sony_and_the_canon-at-middle: 0.0583}
    source: compiled
    evidence: [camera-shop-0-000015#7, camera-shop-0-000016#12, camera-shop-0-000307#9]
  - rule: IF customer sony_come_in_black, topic opening THEN say available-at-sony
    support: 5
    probability: 0.5998
    alternatives: {nikon_the_sony_and_the_canon-at-middle: 0.1868, let-at-middle: 0.1182, what-at-middle: 0.0584, what-at-counter: 0.0369}
    source: compiled
    evidence: [camera-shop-0-000086#19, camera-shop-0-000134#2, camera-shop-0-000194#21]
  - rule: IF silence, topic opening THEN say wait-at-counter
    support: 4387
    probability: 0.6739
    alternatives: {what-at-middle: 0.0886, let-at-middle: 0.0805, how_can_i_help-at-middle: 0.0793, what_kind_of_photos_do_you_like_to_take-at-middle: 0.076}
    source: compiled
    evidence: [camera-shop-0-000004#2, camera-shop-0-000007#3, camera-shop-0-000008#2]
  - rule: IF unknown, topic opening THEN say let-at-middle
    support: 125
    probability: 0.2575
    alternatives: {how_can_i_help-at-middle: 0.2031, nikon_the_sony_and_the_canon-at-middle: 0.1272, what-at-middle: 0.1091, let_s_have_a_look-at-middle: 0.0791}
    source: compiled
    evidence: [camera-shop-0-000014#3, camera-shop-0-000028#1, camera-shop-0-000030#2]
  # topic canon (its words: canon, eos)
  - rule: IF customer family_pictures, topic canon THEN say let-at-canon
    support: 536
    probability: 0.455
    alternatives: {not_really_no-at-canon: 0.2417, not_all_no-at-canon: 0.1097, canon_2-at-canon: 0.1001, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.0936}
    source: compiled
    evidence: [camera-shop-0-000007#15, camera-shop-0-000025#7, camera-shop-0-000079#8]
  - rule: IF customer thank, topic canon THEN say thanks_3-at-canon
    support: 495
    probability: 0.2862
    alternatives: {how_can_i_help-at-canon: 0.126, could_for_coming-at-canon: 0.0951, not_really_no-at-canon: 0.2592, let-at-canon: 0.2335}
    source: compiled
    evidence: [camera-shop-0-000019#4, camera-shop-0-000129#8, camera-shop-0-000149#8]
  - rule: IF customer hi_or_hello, topic canon THEN say how_can_i_help-at-middle
    support: 1069
    probability: 0.7834
    alternatives: {not_really_no-at-canon: 0.0767, canon_2-at-canon: 0.0574, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.0468, not_all_no-at-canon: 0.0357}
    source: compiled
    evidence: [camera-shop-0-000049#13, camera-shop-0-000182#12, camera-shop-0-000206#5]
  - rule: IF customer think_about, topic canon THEN say what_kind_of_photos_do_you_like_to_take-at-canon
    support: 73
    probability: 0.3082
    alternatives: {counter_2-at-canon: 0.1034, often_course-at-canon: 0.0767, canon_2-at-canon: 0.2838, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.2279}
    source: compiled
    evidence: [camera-shop-0-000294#5, camera-shop-0-000411#18, camera-shop-0-000893#17]
  - rule: IF customer huh_or_see, topic canon THEN say anything_else-at-canon
    support: 565
    probability: 0.607
    alternatives: {what-at-canon: 0.3166, what_kind_of_photos_do_you_like_to_take-at-canon: 0.036, not_really_no-at-canon: 0.029, not_all_no-at-canon: 0.0114}
    source: compiled
    evidence: [camera-shop-0-000007#33, camera-shop-0-000007#37, camera-shop-0-000018#6]
  - rule: IF customer camera, topic canon THEN say nikon_the_sony_and_the_canon-at-middle
    support: 376
    probability: 0.6419
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.1947, not_really_no-at-canon: 0.069, canon_2-at-canon: 0.0498, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.0446}
    source: compiled
    evidence: [camera-shop-0-000518#6, camera-shop-0-001239#12, camera-shop-0-001689#3]
  - rule: IF customer about_the_nikon, topic canon THEN say canon_2-at-canon
    support: 310
    probability: 0.4228
    alternatives: {one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.3067, not_suitable_in_white-at-canon: 0.1058, not_real_no-at-canon: 0.093, not_all_no-at-canon: 0.0496}
    source: compiled
    evidence: [camera-shop-0-000266#3, camera-shop-0-000471#4, camera-shop-0-000536#9]
  - rule: IF customer about, topic canon THEN say canon_2-at-canon
    support: 315
    probability: 0.4206
    alternatives: {one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.3054, not_suitable_in_white-at-canon: 0.1057, not_real_no-at-canon: 0.0926, not_all_no-at-canon: 0.0502}
    source: compiled
    evidence: [camera-shop-0-000000#3, camera-shop-0-000028#15, camera-shop-0-000029#2]
  - rule: IF customer thank_much_or_excuse_or_snapshots, topic canon THEN say not_really_no-at-canon
    support: 29
    probability: 0.0934
    alternatives: {canon_2-at-canon: 0.0549, anything_else-at-canon: 0.0508, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.0468, not_all_no-at-canon: 0.0421}
    source: compiled
    evidence: [camera-shop-0-000007#28, camera-shop-0-000073#5, camera-shop-0-000107#11]
  - rule: IF customer about_the_sony, topic canon THEN say canon_2-at-canon
    support: 273
    probability: 0.4215
    alternatives: {one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.306, not_suitable_in_white-at-canon: 0.1058, not_real_no-at-canon: 0.093, not_all_no-at-canon: 0.0503}
    source: compiled
    evidence: [camera-shop-0-000302#7, camera-shop-0-001288#5]
  - rule: IF customer point_and_shoot, topic canon THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 205
    probability: 0.357
    alternatives: {not_really_no-at-canon: 0.3495, not_all_no-at-canon: 0.1256, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.0844, no_not_full_of_preset_modes-at-canon: 0.0836}
    source: compiled
    evidence: [camera-shop-0-000007#14, camera-shop-0-000025#10, camera-shop-0-000045#6]
  - rule: IF customer how_autofocus, topic canon THEN say not_really_no-at-canon
    support: 98
    probability: 0.3586
    alternatives: {no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.3238, not_all_no-at-canon: 0.1377, no_not_full_of_preset_modes-at-canon: 0.091, no_it_is_not_quite_cheap-at-canon: 0.0889}
    source: compiled
    evidence: [camera-shop-0-000007#13, camera-shop-0-000022#18, camera-shop-0-000025#5]
  - rule: IF customer retouch, topic canon THEN say no_not_equipped_with_glamour_retouch_effects-at-canon
    support: 179
    probability: 0.3429
    alternatives: {not_really_no-at-canon: 0.3275, lot_really_no-at-canon: 0.1229, not_all_no-at-canon: 0.1196, no_not_full_of_preset_modes-at-canon: 0.0871}
    source: compiled
    evidence: [camera-shop-0-000007#29, camera-shop-0-000007#35, camera-shop-0-000058#13]
  - rule: IF customer iso, topic canon THEN say great_at_high_iso-at-canon
    support: 143
    probability: 0.4634
    alternatives: {not_really_no-at-canon: 0.209, which_makes_it_good_or_art_school-at-canon: 0.1753, not_all_no-at-canon: 0.0795, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.0728}
    source: compiled
    evidence: [camera-shop-0-000037#11, camera-shop-0-000057#5, camera-shop-0-000070#4]
  - rule: IF customer ll, topic canon THEN say counter-at-nikon
    support: 167
    probability: 0.7746
    alternatives: {canon_2-at-canon: 0.0704, not_really_no-at-canon: 0.0611, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.0574, not_suitable_in_white-at-canon: 0.0365}
    source: compiled
    evidence: [camera-shop-0-000002#10, camera-shop-0-000021#12, camera-shop-0-000026#15]
  - rule: IF customer artistic_modes, topic canon THEN say not_really_no-at-canon
    support: 59
    probability: 0.2932
    alternatives: {no_it_is_not_full_of_artistic_modes-at-canon: 0.2754, no_not_full_of_preset_modes-at-canon: 0.1251, not_all_no-at-canon: 0.1183, lot_really_no-at-canon: 0.0997}
    source: compiled
    evidence: [camera-shop-0-000001#8, camera-shop-0-000007#34, camera-shop-0-000014#4]
  - rule: IF customer one, topic canon THEN say not_really_no-at-canon
    support: 27
    probability: 0.1293
    alternatives: {fully_manual_if_you_want-at-canon: 0.0617, full_frame_camera-at-canon: 0.0587, not_all_no-at-canon: 0.054, great_at_high_iso-at-canon: 0.0516}
    source: compiled
    evidence: [camera-shop-0-000003#2, camera-shop-0-000077#18, camera-shop-0-000078#6]
  - rule: IF customer can_long_exposure, topic canon THEN say able_to_do_long_exposures_one-at-canon
    support: 148
    probability: 0.6555
    alternatives: {not_all_no-at-canon: 0.094, equipped-at-canon: 0.1038, not_really_no-at-canon: 0.0996, fully_manual_if_you_want-at-canon: 0.047}
    source: compiled
    evidence: [camera-shop-0-000058#9, camera-shop-0-000192#11, camera-shop-0-000208#5]
  - rule: IF customer ll_canon, topic canon THEN say not_suitable_in_white-at-canon
    support: 18
    probability: 0.2327
    alternatives: {able_to_do_long_exposures_one-at-canon: 0.2197, not_all_no-at-canon: 0.2112, let-at-canon: 0.1816, not_real_no-at-canon: 0.1548}
    source: compiled
    evidence: [camera-shop-0-000356#4, camera-shop-0-000361#6, camera-shop-0-000385#4]
  - rule: IF customer look, topic canon THEN say let_me_know-at-middle
    support: 105
    probability: 0.6777
    alternatives: {let_me_know-at-counter: 0.1484, not_really_no-at-canon: 0.0795, canon_2-at-canon: 0.0514, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.043}
    source: compiled
    evidence: [camera-shop-0-000044#7, camera-shop-0-000117#10, camera-shop-0-000264#5]
  - rule: IF customer come_in_purple, topic canon THEN say not_really_no-at-canon
    support: 41
    probability: 0.215
    alternatives: {no_it_is_not_available-at-canon: 0.198, available-at-canon: 0.1167, no_it_is_not_available_in_red-at-canon: 0.1048, not_all_no-at-canon: 0.0815}
    source: compiled
    evidence: [camera-shop-0-000007#36, camera-shop-0-000018#3, camera-shop-0-000053#4]
  - rule: IF customer buy, topic canon THEN say counter-at-sony
    support: 132
    probability: 0.7734
    alternatives: {canon_2-at-canon: 0.0676, not_really_no-at-canon: 0.0664, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.0554, let-at-canon: 0.0372}
    source: compiled
    evidence: [camera-shop-0-000006#11, camera-shop-0-000016#26, camera-shop-0-000051#9]
  - rule: IF customer no_idea_yet_or_not_sure, topic canon THEN say canon_2-at-canon
    support: 12
    probability: 0.2428
    alternatives: {not_really_no-at-canon: 0.2356, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.1947, let-at-canon: 0.178, fully_manual_if_you_want-at-canon: 0.1375}
    source: compiled
    evidence: [camera-shop-0-000077#4, camera-shop-0-000079#3, camera-shop-0-000181#3]
  - rule: IF customer light, topic canon THEN say not_really_no-at-canon
    support: 40
    probability: 0.2329
    alternatives: {no_not_very_light-at-canon: 0.1894, quite_heavy-at-canon: 0.0976, no_it_is_not_quite_cheap-at-canon: 0.0859, not_all_no-at-canon: 0.0817}
    source: compiled
    evidence: [camera-shop-0-000002#5, camera-shop-0-000038#9, camera-shop-0-000061#3]
  - rule: IF customer preset_modes, topic canon THEN say not_really_no-at-canon
    support: 48
    probability: 0.2655
    alternatives: {no_not_full_of_preset_modes-at-canon: 0.2434, not_all_no-at-canon: 0.1267, no_it_is_not_full_of_artistic_modes-at-canon: 0.1081, lot_really_no-at-canon: 0.0895}
    source: compiled
    evidence: [camera-shop-0-000006#6, camera-shop-0-000062#9, camera-shop-0-000151#8]
  - rule: IF customer control_manually_on_this_one, topic canon THEN say fully_manual_if_you_want-at-canon
    support: 130
    probability: 0.5298
    alternatives: {one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.3031, not_really_no-at-canon: 0.0768, full_frame_camera-at-canon: 0.0552, not_all_no-at-canon: 0.0352}
    source: compiled
    evidence: [camera-shop-0-000039#4, camera-shop-0-000058#7, camera-shop-0-000105#20]
  - rule: IF customer come_in_pink, topic canon THEN say not_really_no-at-canon
    support: 36
    probability: 0.2638
    alternatives: {no_it_is_not_available_in_pink-at-canon: 0.2409, now_unfortunately_this_one_is_not_available-at-canon: 0.1134, no_not_available_in_silver-at-canon: 0.1053, not_all_no-at-canon: 0.0993}
    source: compiled
    evidence: [camera-shop-0-000088#4, camera-shop-0-000182#3, camera-shop-0-000184#17]
  - rule: IF customer scene_modes, topic canon THEN say no_not_full_of_preset_modes-at-canon
    support: 114
    probability: 0.2648
    alternatives: {not_really_no-at-canon: 0.2451, not_all_no-at-canon: 0.1223, no_it_is_not_full_of_artistic_modes-at-canon: 0.1078, lot_really_no-at-canon: 0.0868}
    source: compiled
    evidence: [camera-shop-0-000040#6, camera-shop-0-000042#12, camera-shop-0-000094#9]
  - rule: IF customer full_frame_sensor, topic canon THEN say full_frame_camera-at-canon
    support: 88
    probability: 0.5815
    alternatives: {not_really_no-at-canon: 0.1677, fully_manual_if_you_want-at-canon: 0.0906, light_2-at-canon: 0.0867, great_ring_you_but_at_the_counter-at-canon: 0.0735}
    source: compiled
    evidence: [camera-shop-0-000029#4, camera-shop-0-000039#6, camera-shop-0-000086#4]
  - rule: IF customer help_or_high_or_osaka, topic canon THEN say not_really_no-at-canon
    support: 14
    probability: 0.1078
    alternatives: {anything_else-at-canon: 0.0582, canon_2-at-canon: 0.0488, not_all_no-at-canon: 0.0466, great_at_high_iso-at-canon: 0.0458}
    source: compiled
    evidence: [camera-shop-0-000049#9, camera-shop-0-000049#12, camera-shop-0-000161#5]
  - rule: IF customer expensive_or_sony, topic canon THEN say not_really_no-at-canon
    support: 30
    probability: 0.111
    alternatives: {expensive_side-at-canon: 0.0592, not_all_no-at-canon: 0.0438, great_at_high_iso-at-canon: 0.0369, no_it_is_not_full_of_artistic_modes-at-canon: 0.0322}
    source: compiled
    evidence: [camera-shop-0-000013#6, camera-shop-0-000022#17, camera-shop-0-000057#6]
  - rule: IF customer red, topic canon THEN say not_really_no-at-canon
    support: 35
    probability: 0.2381
    alternatives: {no_it_is_not_available_in_red-at-canon: 0.1632, available-at-canon: 0.1109, no_it_is_not_available-at-canon: 0.1108, not_all_no-at-canon: 0.0906}
    source: compiled
    evidence: [camera-shop-0-000007#32, camera-shop-0-000042#17, camera-shop-0-000092#2]
  - rule: IF customer come_in_silver, topic canon THEN say no_not_available_in_silver-at-canon
    support: 85
    probability: 0.3332
    alternatives: {not_really_no-at-canon: 0.272, no_it_is_not_available_in_pink-at-canon: 0.1134, not_all_no-at-canon: 0.1016, no_it_is_not_available-at-canon: 0.0998}
    source: compiled
    evidence: [camera-shop-0-000077#17, camera-shop-0-000177#6, camera-shop-0-000238#13]
  - rule: IF customer come_in_white, topic canon THEN say not_really_no-at-canon
    support: 27
    probability: 0.2264
    alternatives: {no_not_available_in_white-at-canon: 0.1603, not_all_no-at-canon: 0.1071, now_unfortunately_this_one_is_not_available-at-canon: 0.081, no_it_is_not_available-at-canon: 0.0786}
    source: compiled
    evidence: [camera-shop-0-000130#16, camera-shop-0-000203#2, camera-shop-0-000238#29]
  - rule: IF customer can_i_control_everything_manually, topic canon THEN say fully_manual_if_you_want-at-canon
    support: 77
    probability: 0.4755
    alternatives: {one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.2673, not_really_no-at-canon: 0.1269, full_frame_camera-at-canon: 0.0747, not_all_no-at-canon: 0.0556}
    source: compiled
    evidence: [camera-shop-0-000232#7, camera-shop-0-000384#11, camera-shop-0-000453#8]
  - rule: IF customer canon_eos, topic canon THEN say not_really_no-at-canon
    support: 10
    probability: 0.1236
    alternatives: {expensive_side-at-canon: 0.0808, not_all_no-at-canon: 0.0514, no_not_full_of_preset_modes-at-canon: 0.0457, available-at-canon: 0.0454}
    source: compiled
    evidence: [camera-shop-0-000002#7, camera-shop-0-000094#10, camera-shop-0-000094#12]
  - rule: IF customer modes, topic canon THEN say not_really_no-at-canon
    support: 47
    probability: 0.1684
    alternatives: {no_not_full_of_preset_modes-at-canon: 0.0863, not_all_no-at-canon: 0.0708, no_it_is_not_full_of_artistic_modes-at-canon: 0.0562, lot_really_no-at-canon: 0.0494}
    source: compiled
    evidence: [camera-shop-0-000029#3, camera-shop-0-000077#16, camera-shop-0-000153#3]
  - rule: IF customer how_much, topic canon THEN say not_really_no-at-canon
    support: 24
    probability: 0.2925
    alternatives: {no_it_is_not_quite_cheap-at-canon: 0.2085, not_all_no-at-canon: 0.1045, no_not_very_light-at-canon: 0.0972, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.0856}
    source: compiled
    evidence: [camera-shop-0-000132#7, camera-shop-0-000220#7, camera-shop-0-000226#5]
  - rule: IF customer dslr_camera, topic canon THEN say dslr_one-at-canon
    support: 48
    probability: 0.239
    alternatives: {not_really_no-at-canon: 0.188, not_all_no-at-canon: 0.0703, expensive_side-at-canon: 0.0675, great_at_high_iso-at-canon: 0.0607}
    source: compiled
    evidence: [camera-shop-0-000007#31, camera-shop-0-000062#7, camera-shop-0-000133#7]
  - rule: IF customer black, topic canon THEN say available-at-canon
    support: 78
    probability: 0.3517
    alternatives: {available_i_back-at-canon: 0.2219, no_it_is_not_available_in_red-at-canon: 0.1436, no_it_is_not_available-at-canon: 0.1434, not_really_no-at-canon: 0.1296}
    source: compiled
    evidence: [camera-shop-0-000022#16, camera-shop-0-000178#5, camera-shop-0-000238#28]
  - rule: IF customer alpha, topic canon THEN say not_really_no-at-canon
    support: 8
    probability: 0.1072
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-canon: 0.0496, not_all_no-at-canon: 0.0415, great_at_high_iso-at-canon: 0.0408, anything_else-at-canon: 0.0373}
    source: compiled
    evidence: [camera-shop-0-000009#11, camera-shop-0-000099#7, camera-shop-0-000782#9]
  - rule: IF customer one_2, topic canon THEN say not_really_no-at-canon
    support: 30
    probability: 0.296
    alternatives: {no_it_is_not_quite_cheap-at-canon: 0.2078, not_all_no-at-canon: 0.1046, no_not_very_light-at-canon: 0.0989, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.0874}
    source: compiled
    evidence: [camera-shop-0-000079#14, camera-shop-0-000094#21, camera-shop-0-000118#9]
  - rule: IF customer mirrorless_cameras, topic canon THEN say not_really_no-at-canon
    support: 21
    probability: 0.2933
    alternatives: {no_it_is_not_a_mirrorless_camera-at-canon: 0.2045, not_all_no-at-canon: 0.1108, no_it_is_not_quite_cheap-at-canon: 0.0834, expensive_side-at-canon: 0.0823}
    source: compiled
    evidence: [camera-shop-0-000007#16, camera-shop-0-000018#4, camera-shop-0-000049#11]
  - rule: IF customer one_expensive, topic canon THEN say expensive_side-at-canon
    support: 49
    probability: 0.4646
    alternatives: {not_really_no-at-canon: 0.2106, camera_is_on_the_expensive_side-at-canon: 0.1384, no_it_is_not_quite_cheap-at-canon: 0.0959, no_not_very_light-at-canon: 0.0905}
    source: compiled
    evidence: [camera-shop-0-000007#30, camera-shop-0-000042#15, camera-shop-0-000077#14]
  - rule: IF customer full_frame, topic canon THEN say full_frame_camera-at-canon
    support: 52
    probability: 0.4212
    alternatives: {not_really_no-at-canon: 0.1632, fully_manual_if_you_want-at-canon: 0.0803, light_2-at-canon: 0.0697, great_at_high_iso-at-canon: 0.0656}
    source: compiled
    evidence: [camera-shop-0-000007#38, camera-shop-0-000107#7, camera-shop-0-000258#11]
  - rule: IF customer control_manually_on_the_canon, topic canon THEN say fully_manual_if_you_want-at-canon
    support: 52
    probability: 0.5451
    alternatives: {one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.3092, not_really_no-at-canon: 0.0638, full_frame_camera-at-canon: 0.0515, not_all_no-at-canon: 0.0304}
    source: compiled
    evidence: [camera-shop-0-000025#9, camera-shop-0-000027#2, camera-shop-0-000037#7]
  - rule: IF customer modes_on_the_nikon, topic canon THEN say no_not_full_of_preset_modes-at-canon
    support: 56
    probability: 0.2818
    alternatives: {not_really_no-at-canon: 0.2318, not_all_no-at-canon: 0.1207, no_it_is_not_full_of_artistic_modes-at-canon: 0.1039, lot_really_no-at-canon: 0.0855}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer high_iso, topic canon THEN say great_at_high_iso-at-canon
    support: 44
    probability: 0.4394
    alternatives: {not_really_no-at-canon: 0.2295, which_makes_it_good_or_art_school-at-canon: 0.1677, not_all_no-at-canon: 0.0874, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.0754}
    source: compiled
    evidence: [camera-shop-0-000140#6, camera-shop-0-000211#3, camera-shop-0-000221#4]
  - rule: IF customer come_in_different_colors, topic canon THEN say not_really_no-at-canon
    support: 15
    probability: 0.2804
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.2424, no_it_is_not_available-at-canon: 0.1088, not_all_no-at-canon: 0.1034, no_not_available_in_silver-at-canon: 0.0864}
    source: compiled
    evidence: [camera-shop-0-000120#6, camera-shop-0-000238#21, camera-shop-0-000353#4]
  - rule: IF customer nikon_a_point_and_shoot, topic canon THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 55
    probability: 0.5192
    alternatives: {not_really_no-at-canon: 0.2703, not_all_no-at-canon: 0.0893, no_it_is_not_quite_cheap-at-canon: 0.0622, expensive_side-at-canon: 0.059}
    source: compiled
    evidence: [camera-shop-0-001503#13, camera-shop-0-001892#3]
  - rule: IF customer modes_on_the_sony, topic canon THEN say no_not_full_of_preset_modes-at-canon
    support: 52
    probability: 0.2657
    alternatives: {not_really_no-at-canon: 0.2425, not_all_no-at-canon: 0.1217, no_it_is_not_full_of_artistic_modes-at-canon: 0.1104, lot_really_no-at-canon: 0.0866}
    source: compiled
    evidence: [camera-shop-0-000510#8, camera-shop-0-000579#18]
  - rule: IF customer iso_on_this_canon, topic canon THEN say great_at_high_iso-at-canon
    support: 51
    probability: 0.5424
    alternatives: {which_makes_it_good_or_art_school-at-canon: 0.2024, not_really_no-at-canon: 0.1405, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.0629, not_all_no-at-canon: 0.0519}
    source: compiled
    evidence: [camera-shop-0-000019#2, camera-shop-0-000039#3, camera-shop-0-000045#8]
  - rule: IF customer can_long_exposure_canon, topic canon THEN say able_to_do_long_exposures_one-at-canon
    support: 45
    probability: 0.6675
    alternatives: {equipped-at-canon: 0.1187, not_all_no-at-canon: 0.0894, not_really_no-at-canon: 0.0823, no_not_equipped_with_glamour_retouch_effects-at-canon: 0.0421}
    source: compiled
    evidence: [camera-shop-0-000049#8, camera-shop-0-000102#6, camera-shop-0-000117#11]
  - rule: IF customer art_filters_on_this_one, topic canon THEN say not_really_no-at-canon
    support: 18
    probability: 0.2834
    alternatives: {no_it_is_not_full_of_artistic_modes-at-canon: 0.2341, no_not_full_of_preset_modes-at-canon: 0.1326, not_all_no-at-canon: 0.1154, lot_really_no-at-canon: 0.0942}
    source: compiled
    evidence: [camera-shop-0-000079#4, camera-shop-0-000187#16, camera-shop-0-000473#5]
  - rule: IF customer camera_do_bulb, topic canon THEN say equipped-at-canon
    support: 37
    probability: 0.4529
    alternatives: {not_really_no-at-canon: 0.2516, not_all_no-at-canon: 0.1093, no_not_full_of_preset_modes-at-canon: 0.0933, able_to_do_long_exposures_one-at-canon: 0.0929}
    source: compiled
    evidence: [camera-shop-0-000192#9, camera-shop-0-000255#7, camera-shop-0-000560#7]
  - rule: IF customer iso_on_the_nikon, topic canon THEN say great_at_high_iso-at-canon
    support: 41
    probability: 0.4868
    alternatives: {not_really_no-at-canon: 0.1864, which_makes_it_good_or_art_school-at-canon: 0.1841, not_all_no-at-canon: 0.0724, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.0703}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer tell_me_about, topic canon THEN say canon_2-at-canon
    support: 31
    probability: 0.4193
    alternatives: {one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.3049, not_suitable_in_white-at-canon: 0.1058, not_real_no-at-canon: 0.0932, not_all_no-at-canon: 0.0524}
    source: compiled
    evidence: [camera-shop-0-000878#5, camera-shop-0-000892#3, camera-shop-0-001008#7]
  - rule: IF customer can_it_do_long_exposure, topic canon THEN say able_to_do_long_exposures_one-at-canon
    support: 41
    probability: 0.6998
    alternatives: {not_all_no-at-canon: 0.0873, equipped-at-canon: 0.0997, not_really_no-at-canon: 0.0714, no_not_equipped_with_glamour_retouch_effects-at-canon: 0.0418}
    source: compiled
    evidence: [camera-shop-0-000510#7, camera-shop-0-000892#8]
  - rule: IF customer black_2, topic canon THEN say available-at-canon
    support: 30
    probability: 0.3027
    alternatives: {available_i_back-at-canon: 0.1849, not_really_no-at-canon: 0.1691, no_it_is_not_available-at-canon: 0.1359, no_it_is_not_available_in_red-at-canon: 0.1301}
    source: compiled
    evidence: [camera-shop-0-000079#6, camera-shop-0-000109#11, camera-shop-0-000556#27]
  - rule: IF customer one_of_those_mirrorless_cameras, topic canon THEN say not_really_no-at-canon
    support: 11
    probability: 0.1738
    alternatives: {no_it_is_not_a_mirrorless_camera-at-canon: 0.1037, not_all_no-at-canon: 0.0675, expensive_side-at-canon: 0.0563, no_not_very_light-at-canon: 0.0532}
    source: compiled
    evidence: [camera-shop-0-000502#10, camera-shop-0-001164#12, camera-shop-0-001372#10]
  - rule: IF customer weigh_a_lot, topic canon THEN say quite_heavy-at-canon
    support: 27
    probability: 0.2208
    alternatives: {not_really_no-at-canon: 0.1857, no_not_very_light-at-canon: 0.102, not_all_no-at-canon: 0.0691, great_at_high_iso-at-canon: 0.0685}
    source: compiled
    evidence: [camera-shop-0-000238#27, camera-shop-0-000331#26, camera-shop-0-000626#4]
  - rule: IF customer how_autofocus_on_the_nikon, topic canon THEN say no_it_is_not_equipped_with_many_autofocus_points-at-canon
    support: 42
    probability: 0.401
    alternatives: {not_really_no-at-canon: 0.3159, not_all_no-at-canon: 0.1206, great_at_high_iso-at-canon: 0.0844, no_it_is_not_quite_cheap-at-canon: 0.0781}
    source: compiled
    evidence: [camera-shop-0-001286#15]
  - rule: IF customer what_colors_come, topic canon THEN say not_really_no-at-canon
    support: 14
    probability: 0.2372
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.1637, not_all_no-at-canon: 0.0883, no_it_is_not_available-at-canon: 0.083, no_not_available_in_silver-at-canon: 0.0676}
    source: compiled
    evidence: [camera-shop-0-000117#9, camera-shop-0-000468#10, camera-shop-0-000469#8]
  - rule: IF customer alpha_2, topic canon THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 27
    probability: 0.3002
    alternatives: {not_really_no-at-canon: 0.2309, no_not_full_of_preset_modes-at-canon: 0.1369, not_all_no-at-canon: 0.0979, lot_really_no-at-canon: 0.0877}
    source: compiled
    evidence: [camera-shop-0-000086#5, camera-shop-0-000429#7]
  - rule: IF customer something_camera_instead, topic canon THEN say want_quite_cheap-at-nikon
    support: 9
    probability: 0.2858
    alternatives: {sony_full_modes-at-sony: 0.2534, sony_is_the_one-at-sony: 0.133, no_not_available_in_silver-at-canon: 0.176, no_not_available_in_white-at-canon: 0.1519}
    source: compiled
    evidence: [camera-shop-0-000923#5, camera-shop-0-001009#18]
  - rule: IF customer come_in_silver_2, topic canon THEN say no_not_available_in_silver-at-canon
    support: 22
    probability: 0.29
    alternatives: {not_really_no-at-canon: 0.2673, no_it_is_not_available_in_pink-at-canon: 0.1094, not_all_no-at-canon: 0.0998, no_it_is_not_available-at-canon: 0.0904}
    source: compiled
    evidence: [camera-shop-0-000028#16, camera-shop-0-000187#6, camera-shop-0-000445#6]
  - rule: IF customer nikon_retouching, topic canon THEN say no_not_equipped_with_glamour_retouch_effects-at-canon
    support: 35
    probability: 0.4953
    alternatives: {not_really_no-at-canon: 0.2388, lot_really_no-at-canon: 0.12, not_all_no-at-canon: 0.081, what-at-canon: 0.0649}
    source: compiled
    evidence: [camera-shop-0-000056#7, camera-shop-0-000197#12, camera-shop-0-000199#4]
  - rule: IF customer full_frame_eos, topic canon THEN say full_frame_camera-at-canon
    support: 33
    probability: 0.6816
    alternatives: {light_2-at-canon: 0.0867, not_really_no-at-canon: 0.0838, great_ring_you_but_at_the_counter-at-canon: 0.0799, fully_manual_if_you_want-at-canon: 0.0679}
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer tell_me_about_2, topic canon THEN say canon_2-at-canon
    support: 28
    probability: 0.4196
    alternatives: {one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.305, not_suitable_in_white-at-canon: 0.1059, not_real_no-at-canon: 0.0934, not_all_no-at-canon: 0.0534}
    source: compiled
    evidence: [camera-shop-0-000080#7, camera-shop-0-000148#4, camera-shop-0-000224#3]
  - rule: IF customer art_filters_on_the_canon, topic canon THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 31
    probability: 0.2975
    alternatives: {not_really_no-at-canon: 0.282, no_not_full_of_preset_modes-at-canon: 0.1232, not_all_no-at-canon: 0.1125, lot_really_no-at-canon: 0.0978}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer something_dslr_instead, topic canon THEN say dslr_one-at-canon
    support: 3
    probability: 0.262
    alternatives: {want_quite_cheap-at-nikon: 0.2452, sony_full_modes-at-sony: 0.2066, sony_is_the_one-at-sony: 0.1127, canon_2-at-canon: 0.1735}
    source: compiled
    evidence: [camera-shop-0-000739#6, camera-shop-0-000968#6, camera-shop-0-001009#24]
  - rule: IF customer nikon, topic canon THEN say no_it_is_not_quite_cheap-at-canon
    support: 27
    probability: 0.3359
    alternatives: {not_really_no-at-canon: 0.3112, no_not_very_light-at-canon: 0.1408, expensive_side-at-canon: 0.1124, not_all_no-at-canon: 0.0996}
    source: compiled
    evidence: [camera-shop-0-000081#3, camera-shop-0-000136#3, camera-shop-0-000158#4]
  - rule: IF customer version_or_shoot_afternoon, topic canon THEN say anything_else-at-canon
    support: 5
    probability: 0.4189
    alternatives: {what-at-canon: 0.2299, not_really_no-at-canon: 0.1563, great_at_high_iso-at-canon: 0.103, fully_manual_if_you_want-at-canon: 0.0919}
    source: compiled
    evidence: [camera-shop-0-000280#4, camera-shop-0-001413#4, camera-shop-0-001650#3]
  - rule: IF customer black_3, topic canon THEN say available-at-canon
    support: 21
    probability: 0.2088
    alternatives: {not_really_no-at-canon: 0.1612, no_it_is_not_available_in_red-at-canon: 0.1332, available_i_back-at-canon: 0.1268, no_it_is_not_available-at-canon: 0.1202}
    source: compiled
    evidence: [camera-shop-0-000002#6, camera-shop-0-000007#12, camera-shop-0-000414#9]
  - rule: IF customer thank_2, topic canon THEN say no_it_is_not_quite_cheap-at-canon
    support: 2
    probability: 0.2893
    alternatives: {thanks_3-at-canon: 0.0799, what-at-canon: 0.2373, not_all_no-at-canon: 0.1982, no_not_available_in_silver-at-canon: 0.1954}
    source: compiled
    evidence: [camera-shop-0-000444#10, camera-shop-0-000859#4, camera-shop-0-001105#19]
  - rule: IF customer sony, topic canon THEN say no_it_is_not_quite_cheap-at-canon
    support: 31
    probability: 0.3544
    alternatives: {not_really_no-at-canon: 0.2976, no_not_very_light-at-canon: 0.1293, expensive_side-at-canon: 0.1245, not_all_no-at-canon: 0.0943}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_point_and_shoot, topic canon THEN say not_really_no-at-canon
    support: 14
    probability: 0.3595
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-canon: 0.3192, not_all_no-at-canon: 0.1309, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.0933, no_not_full_of_preset_modes-at-canon: 0.097}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer sony_2, topic canon THEN say no_not_very_light-at-canon
    support: 22
    probability: 0.3057
    alternatives: {not_really_no-at-canon: 0.2527, quite_heavy-at-canon: 0.151, no_it_is_not_quite_cheap-at-canon: 0.1133, expensive_side-at-canon: 0.0923}
    source: compiled
    evidence: [camera-shop-0-000000#7, camera-shop-0-000054#4, camera-shop-0-000081#7]
  - rule: IF customer bulb_mode, topic canon THEN say equipped-at-canon
    support: 18
    probability: 0.2363
    alternatives: {not_really_no-at-canon: 0.1913, not_all_no-at-canon: 0.081, no_not_full_of_preset_modes-at-canon: 0.0721, no_it_is_not_full_of_artistic_modes-at-canon: 0.0602}
    source: compiled
    evidence: [camera-shop-0-000027#3, camera-shop-0-000404#14, camera-shop-0-000681#11]
  - rule: IF customer more_available, topic canon THEN say want_quite_cheap-at-nikon
    support: 7
    probability: 0.2948
    alternatives: {sony_full_modes-at-sony: 0.2592, sony_is_the_one-at-sony: 0.117, no_it_is_not_available_in_pink-at-canon: 0.173, not_all_no-at-canon: 0.1559}
    source: compiled
    evidence: [camera-shop-0-000007#17, camera-shop-0-000049#15, camera-shop-0-000067#8]
  - rule: IF customer heavy_is_the_nikon, topic canon THEN say no_not_very_light-at-canon
    support: 23
    probability: 0.317
    alternatives: {not_really_no-at-canon: 0.2332, quite_heavy-at-canon: 0.1675, no_it_is_not_quite_cheap-at-canon: 0.1079, expensive_side-at-canon: 0.0896}
    source: compiled
    evidence: [camera-shop-0-000005#12, camera-shop-0-000117#5, camera-shop-0-000147#9]
  - rule: IF customer how_autofocus_sony, topic canon THEN say no_it_is_not_equipped_with_many_autofocus_points-at-canon
    support: 27
    probability: 0.4108
    alternatives: {not_really_no-at-canon: 0.308, not_all_no-at-canon: 0.1172, great_at_high_iso-at-canon: 0.086, no_it_is_not_quite_cheap-at-canon: 0.0781}
    source: compiled
    evidence: [camera-shop-0-000040#7, camera-shop-0-000047#3, camera-shop-0-000108#10]
  - rule: IF customer camera_mirrorless, topic canon THEN say not_really_no-at-canon
    support: 4
    probability: 0.1117
    alternatives: {no_it_is_not_a_mirrorless_camera-at-canon: 0.0506, not_all_no-at-canon: 0.0459, great_at_high_iso-at-canon: 0.039, expensive_side-at-canon: 0.0335}
    source: compiled
    evidence: [camera-shop-0-000868#14, camera-shop-0-001039#8, camera-shop-0-001568#9]
  - rule: IF customer much, topic canon THEN say thanks_3-at-canon
    support: 12
    probability: 0.3388
    alternatives: {how_can_i_help-at-canon: 0.1455, could_for_coming-at-canon: 0.1164, let-at-canon: 0.2584, light_2-at-canon: 0.141}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000160#12, camera-shop-0-000166#12]
  - rule: IF customer bulb, topic canon THEN say equipped-at-canon
    support: 19
    probability: 0.4898
    alternatives: {not_really_no-at-canon: 0.218, no_not_equipped_with_glamour_retouch_effects-at-canon: 0.0923, able_to_do_long_exposures_one-at-canon: 0.1022, not_all_no-at-canon: 0.0977}
    source: compiled
    evidence: [camera-shop-0-000338#13, camera-shop-0-000537#4, camera-shop-0-000625#6]
  - rule: IF customer canon, topic canon THEN say quite_heavy-at-canon
    support: 21
    probability: 0.4293
    alternatives: {no_not_very_light-at-canon: 0.1797, not_really_no-at-canon: 0.1714, not_suitable_in_white-at-canon: 0.1082, expensive_side-at-canon: 0.0974}
    source: compiled
    evidence: [camera-shop-0-000014#8, camera-shop-0-000098#6, camera-shop-0-000211#5]
  - rule: IF customer can_that_one_do_long_exposure, topic canon THEN say able_to_do_long_exposures_one-at-canon
    support: 21
    probability: 0.6964
    alternatives: {not_all_no-at-canon: 0.0875, equipped-at-canon: 0.1018, not_really_no-at-canon: 0.0739, no_not_equipped_with_glamour_retouch_effects-at-canon: 0.0404}
    source: compiled
    evidence: [camera-shop-0-000147#12, camera-shop-0-000177#7, camera-shop-0-000464#5]
  - rule: IF customer dslr, topic canon THEN say dslr_one-at-canon
    support: 18
    probability: 0.4668
    alternatives: {not_really_no-at-canon: 0.2478, great_at_high_iso-at-canon: 0.0989, expensive_side-at-canon: 0.0945, not_all_no-at-canon: 0.0919}
    source: compiled
    evidence: [camera-shop-0-000062#13, camera-shop-0-000083#5, camera-shop-0-000301#11]
  - rule: IF customer come_in_silver_3, topic canon THEN say no_not_available_in_silver-at-canon
    support: 20
    probability: 0.3323
    alternatives: {not_really_no-at-canon: 0.2759, no_it_is_not_available_in_pink-at-canon: 0.1119, not_all_no-at-canon: 0.1023, no_it_is_not_available-at-canon: 0.0985}
    source: compiled
    evidence: [camera-shop-0-000737#5, camera-shop-0-000896#7]
  - rule: IF customer can_the_canon_eos_do_beauty_retouching, topic canon THEN say not_really_no-at-canon
    support: 8
    probability: 0.3372
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-canon: 0.3162, not_all_no-at-canon: 0.1241, lot_really_no-at-canon: 0.1224, no_not_full_of_preset_modes-at-canon: 0.0968}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer modes_on_the_eos, topic canon THEN say not_really_no-at-canon
    support: 9
    probability: 0.2858
    alternatives: {no_not_full_of_preset_modes-at-canon: 0.2226, not_all_no-at-canon: 0.1308, no_it_is_not_full_of_artistic_modes-at-canon: 0.107, lot_really_no-at-canon: 0.0917}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer canon_a_dslr, topic canon THEN say dslr_one-at-canon
    support: 23
    probability: 0.6436
    alternatives: {one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.0946, not_really_no-at-canon: 0.1306, expensive_side-at-canon: 0.0749, no_not_very_light-at-canon: 0.0563}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer weigh_a_lot_2, topic canon THEN say not_really_no-at-canon
    support: 6
    probability: 0.1969
    alternatives: {quite_heavy-at-canon: 0.1905, no_not_very_light-at-canon: 0.0984, not_all_no-at-canon: 0.0714, expensive_side-at-canon: 0.0637}
    source: compiled
    evidence: [camera-shop-0-000021#6, camera-shop-0-000123#9, camera-shop-0-000829#5]
  - rule: IF customer sony_full_manual_control, topic canon THEN say fully_manual_if_you_want-at-canon
    support: 22
    probability: 0.554
    alternatives: {one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.312, not_really_no-at-canon: 0.0564, full_frame_camera-at-canon: 0.0503, not_all_no-at-canon: 0.0273}
    source: compiled
    evidence: [camera-shop-0-000051#5, camera-shop-0-000052#20, camera-shop-0-000460#3]
  - rule: IF customer much_2, topic canon THEN say anything_else-at-canon
    support: 7
    probability: 0.5573
    alternatives: {what-at-canon: 0.2968, not_really_no-at-canon: 0.0592, no_it_is_not_quite_cheap-at-canon: 0.0527, what_kind_of_photos_do_you_like_to_take-at-canon: 0.0341}
    source: compiled
    evidence: [camera-shop-0-000558#4, camera-shop-0-001426#9, camera-shop-0-001616#18]
  - rule: IF customer come_in_different_colors_2, topic canon THEN say not_really_no-at-canon
    support: 11
    probability: 0.1894
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.0969, not_all_no-at-canon: 0.0713, no_it_is_not_available-at-canon: 0.056, no_not_full_of_preset_modes-at-canon: 0.0547}
    source: compiled
    evidence: [camera-shop-0-000010#11, camera-shop-0-000027#4, camera-shop-0-000107#8]
  - rule: IF customer thank_3, topic canon THEN say thanks_3-at-canon
    support: 9
    probability: 0.3332
    alternatives: {how_can_i_help-at-canon: 0.1381, could_for_coming-at-canon: 0.1095, let-at-canon: 0.265, not_really_no-at-canon: 0.1542}
    source: compiled
    evidence: [camera-shop-0-000031#12, camera-shop-0-000057#10, camera-shop-0-000119#13]
  - rule: IF customer subject, topic canon THEN say anything_else-at-canon
    support: 2
    probability: 0.1986
    alternatives: {what-at-canon: 0.1137, not_really_no-at-canon: 0.1013, canon_2-at-canon: 0.09, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.0734}
    source: compiled
    evidence: [camera-shop-0-000040#3, camera-shop-0-000160#6, camera-shop-0-000176#4]
  - rule: IF customer what_but_nikon, topic canon THEN say canon_2-at-canon
    support: 2
    probability: 0.3427
    alternatives: {one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.2582, anything_else-at-canon: 0.161, not_really_no-at-canon: 0.139, not_suitable_in_white-at-canon: 0.099}
    source: compiled
    evidence: [camera-shop-0-000685#5, camera-shop-0-001266#8]
  - rule: IF customer nikon_come_in_red, topic canon THEN say no_it_is_not_available_in_red-at-canon
    support: 14
    probability: 0.2265
    alternatives: {not_really_no-at-canon: 0.2112, available-at-canon: 0.1421, no_it_is_not_available-at-canon: 0.1393, not_all_no-at-canon: 0.0836}
    source: compiled
    evidence: [camera-shop-0-000042#6, camera-shop-0-000114#4, camera-shop-0-000176#3]
  - rule: IF customer can_i_get_this_nikon, topic canon THEN say available-at-canon
    support: 13
    probability: 0.3228
    alternatives: {available_i_back-at-canon: 0.2101, no_it_is_not_available_in_red-at-canon: 0.1409, no_it_is_not_available-at-canon: 0.1366, not_really_no-at-canon: 0.1175}
    source: compiled
    evidence: [camera-shop-0-001384#20]
  - rule: IF customer sony_mirrorless, topic canon THEN say no_it_is_not_a_mirrorless_camera-at-canon
    support: 17
    probability: 0.3949
    alternatives: {not_really_no-at-canon: 0.2889, expensive_side-at-canon: 0.1189, not_all_no-at-canon: 0.0991, no_it_is_not_quite_cheap-at-canon: 0.0983}
    source: compiled
    evidence: [camera-shop-0-001237#19]
  - rule: IF customer sony_come_in_pink, topic canon THEN say no_it_is_not_available_in_pink-at-canon
    support: 14
    probability: 0.3633
    alternatives: {not_really_no-at-canon: 0.2049, now_unfortunately_this_one_is_not_available-at-canon: 0.1635, no_not_available_in_silver-at-canon: 0.1264, no_it_is_not_available-at-canon: 0.1244}
    source: compiled
    evidence: [camera-shop-0-000411#17, camera-shop-0-000582#6, camera-shop-0-001105#25]
  - rule: IF customer nikon_come_colors, topic canon THEN say no_not_available_in_lots_of_colors-at-canon
    support: 17
    probability: 0.4009
    alternatives: {not_really_no-at-canon: 0.2589, no_it_is_not_available-at-canon: 0.1358, no_not_available_in_silver-at-canon: 0.106, no_not_available_in_white-at-canon: 0.0984}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer want_to_buy_the_eos, topic canon THEN say counter-at-canon
    support: 10
    probability: 0.6267
    alternatives: {counter-at-nikon: 0.1881, canon_2-at-canon: 0.068, not_really_no-at-canon: 0.0615, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.0557}
    source: compiled
    evidence: [camera-shop-0-000085#3, camera-shop-0-000115#11, camera-shop-0-000269#7]
  - rule: IF customer art_filters_on_that_one, topic canon THEN say not_really_no-at-canon
    support: 9
    probability: 0.3139
    alternatives: {no_it_is_not_full_of_artistic_modes-at-canon: 0.2481, not_all_no-at-canon: 0.1245, no_not_full_of_preset_modes-at-canon: 0.1244, lot_really_no-at-canon: 0.1013}
    source: compiled
    evidence: [camera-shop-0-000140#4, camera-shop-0-000278#11, camera-shop-0-000390#12]
  - rule: IF customer thank_i_ll_buy, topic canon THEN say counter-at-canon
    support: 4
    probability: 0.3115
    alternatives: {counter-at-sony: 0.3115, counter-at-nikon: 0.2337, not_really_no-at-canon: 0.0762, expensive_side-at-canon: 0.0671}
    source: compiled
    evidence: [camera-shop-0-000906#7]
  - rule: IF customer sony_points_and_shoot, topic canon THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 13
    probability: 0.4106
    alternatives: {not_really_no-at-canon: 0.3245, not_all_no-at-canon: 0.1133, expensive_side-at-canon: 0.0776, no_it_is_not_available-at-canon: 0.0741}
    source: compiled
    evidence: [camera-shop-0-001620#12]
  - rule: IF customer coolpix_a_dslr, topic canon THEN say dslr_one-at-canon
    support: 13
    probability: 0.5182
    alternatives: {not_really_no-at-canon: 0.223, expensive_side-at-canon: 0.0973, not_all_no-at-canon: 0.0834, no_not_very_light-at-canon: 0.0781}
    source: compiled
    evidence: [camera-shop-0-000320#4]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want, topic canon THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 8
    probability: 0.3814
    alternatives: {canon_fully_manual_if_you_want-at-canon: 0.3338, fully_manual_if_you_want-at-canon: 0.15, one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.0822, want_quite_cheap-at-nikon: 0.0527}
    source: compiled
    evidence: [camera-shop-0-000007#27, camera-shop-0-000060#6, camera-shop-0-000238#20]
  - rule: IF customer able_to_do_long_exposures, topic canon THEN say able_to_do_long_exposures_one-at-canon
    support: 5
    probability: 0.5267
    alternatives: {not_really_no-at-canon: 0.1998, not_all_no-at-canon: 0.1202, equipped-at-canon: 0.0939, no_not_full_of_preset_modes-at-canon: 0.0594}
    source: compiled
    evidence: [camera-shop-0-000870#32, camera-shop-0-001180#13, camera-shop-0-001341#16]
  - rule: IF customer white_version, topic canon THEN say not_really_no-at-canon
    support: 3
    probability: 0.2578
    alternatives: {no_not_available_in_white-at-canon: 0.1812, not_all_no-at-canon: 0.1211, now_unfortunately_this_one_is_not_available-at-canon: 0.0982, no_it_is_not_available-at-canon: 0.08}
    source: compiled
    evidence: [camera-shop-0-000439#11, camera-shop-0-000750#12, camera-shop-0-001009#8]
  - rule: IF customer one_that_is_more_quite, topic canon THEN say want_quite_cheap-at-nikon
    support: 9
    probability: 0.4434
    alternatives: {sony_full_modes-at-sony: 0.2026, sony_is_the_one-at-sony: 0.1031, not_really_no-at-canon: 0.1679, expensive_side-at-canon: 0.0831}
    source: compiled
    evidence: [camera-shop-0-000213#13, camera-shop-0-000225#13, camera-shop-0-000232#8]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic canon THEN say not_really_no-at-canon
    support: 4
    probability: 0.2666
    alternatives: {no_it_is_not_a_mirrorless_camera-at-canon: 0.1629, not_all_no-at-canon: 0.0992, no_it_is_not_quite_cheap-at-canon: 0.0887, no_not_full_of_preset_modes-at-canon: 0.076}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer points, topic canon THEN say how_can_i_help-at-middle
    support: 7
    probability: 0.5995
    alternatives: {thanks_2-at-sony: 0.1713, able_to_do_long_exposures_one-at-canon: 0.0943, not_really_no-at-canon: 0.0748, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.0601}
    source: compiled
    evidence: [camera-shop-0-000006#1, camera-shop-0-000012#1, camera-shop-0-000030#1]
  - rule: IF customer what_colors_does_this_canon_come, topic canon THEN say not_really_no-at-canon
    support: 5
    probability: 0.2692
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.1832, not_all_no-at-canon: 0.1008, no_it_is_not_available-at-canon: 0.0846, no_not_full_of_preset_modes-at-canon: 0.0765}
    source: compiled
    evidence: [camera-shop-0-000094#13, camera-shop-0-000192#8, camera-shop-0-000611#5]
  - rule: IF customer sony_come, topic canon THEN say no_not_available_in_white-at-canon
    support: 9
    probability: 0.2788
    alternatives: {not_really_no-at-canon: 0.2204, now_unfortunately_this_one_is_not_available-at-canon: 0.1427, not_all_no-at-canon: 0.1241, no_not_available_in_silver-at-canon: 0.098}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000082#6, camera-shop-0-000088#8]
  - rule: IF customer can_i_control_everything_manually_on_the_nikon, topic canon THEN say fully_manual_if_you_want-at-canon
    support: 9
    probability: 0.4862
    alternatives: {one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.2825, not_really_no-at-canon: 0.1154, full_frame_camera-at-canon: 0.0638, not_all_no-at-canon: 0.0522}
    source: compiled
    evidence: [camera-shop-0-000464#3, camera-shop-0-000504#5, camera-shop-0-000539#7]
  - rule: IF customer something_equipped_with_many_autofocus_points, topic canon THEN say equipped_with_many_autofocus_points_sony-at-sony
    support: 5
    probability: 0.4321
    alternatives: {want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon: 0.2592, equipped_with_many_autofocus_points_sony-at-nikon: 0.1728, not_really_no-at-canon: 0.0802, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.0557}
    source: compiled
    evidence: [camera-shop-0-000491#4]
  - rule: IF customer something_fully_manual_if_you_want_instead, topic canon THEN say canon_fully_manual_if_you_want-at-canon
    support: 4
    probability: 0.352
    alternatives: {want_the_sony_it_is_fully_manual-at-sony: 0.352, fully_manual_if_you_want-at-canon: 0.1541, one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.0856, sony_full_modes-at-sony: 0.0564}
    source: compiled
    evidence: [camera-shop-0-000147#6, camera-shop-0-000412#7]
  - rule: IF customer most_thank_exposure, topic canon THEN say nikon_the_sony_and_the_canon-at-counter
    support: 2
    probability: 0.0456
    alternatives: {no_not_very_light-at-canon: 0.0348, not_all_no-at-canon: 0.0341, no_it_is_not_a_mirrorless_camera-at-canon: 0.0301, expensive_side-at-canon: 0.0293}
    source: compiled
    evidence: [camera-shop-0-000859#5, camera-shop-0-000920#8]
  - rule: IF customer purple, topic canon THEN say no_it_is_not_available-at-canon
    support: 9
    probability: 0.2492
    alternatives: {not_really_no-at-canon: 0.216, available-at-canon: 0.1465, no_it_is_not_available_in_red-at-canon: 0.1317, no_not_available_in_lots_of_colors-at-canon: 0.0837}
    source: compiled
    evidence: [camera-shop-0-001892#9]
  - rule: IF customer one_that_is_more_equipped, topic canon THEN say no_not_equipped_with_glamour_retouch_effects-at-canon
    support: 2
    probability: 0.286
    alternatives: {equipped-at-canon: 0.2538, not_really_no-at-canon: 0.221, no_it_is_not_available_in_red-at-canon: 0.0968, lot_really_no-at-canon: 0.0925}
    source: compiled
    evidence: [camera-shop-0-000345#6]
  - rule: IF customer um, topic canon THEN say not_really_no-at-canon
    support: 3
    probability: 0.177
    alternatives: {no_not_very_light-at-canon: 0.0967, no_it_is_not_quite_cheap-at-canon: 0.0669, expensive_side-at-canon: 0.0659, not_all_no-at-canon: 0.0633}
    source: compiled
    evidence: [camera-shop-0-000616#5, camera-shop-0-001641#4]
  - rule: IF customer something_full_of_preset_modes_instead, topic canon THEN say sony_full_modes-at-sony
    support: 6
    probability: 0.3526
    alternatives: {no_not_full_of_preset_modes-at-canon: 0.2029, not_really_no-at-canon: 0.2146, no_it_is_not_full_of_artistic_modes-at-canon: 0.1236, not_all_no-at-canon: 0.1063}
    source: compiled
    evidence: [camera-shop-0-000355#6, camera-shop-0-000521#9, camera-shop-0-000909#10]
  - rule: IF customer nikon_have_artistic_modes, topic canon THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 8
    probability: 0.3093
    alternatives: {not_really_no-at-canon: 0.2693, no_not_full_of_preset_modes-at-canon: 0.1219, not_all_no-at-canon: 0.1104, lot_really_no-at-canon: 0.0987}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer shot_photos_canon, topic canon THEN say canon_2-at-canon
    support: 2
    probability: 0.2149
    alternatives: {one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.159, anything_else-at-canon: 0.1186, fully_manual_if_you_want-at-canon: 0.1082, equipped-at-canon: 0.076}
    source: compiled
    evidence: [camera-shop-0-001034#6, camera-shop-0-001089#14]
  - rule: IF customer nikon_2, topic canon THEN say expensive_side-at-canon
    support: 6
    probability: 0.3678
    alternatives: {not_really_no-at-canon: 0.186, camera_is_on_the_expensive_side-at-canon: 0.1182, no_it_is_not_a_mirrorless_camera-at-canon: 0.0852, no_it_is_not_quite_cheap-at-canon: 0.0836}
    source: compiled
    evidence: [camera-shop-0-000040#4, camera-shop-0-000257#14, camera-shop-0-000440#3]
  - rule: IF customer tell_he_about, topic canon THEN say canon_2-at-canon
    support: 10
    probability: 0.4233
    alternatives: {one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.3069, not_suitable_in_white-at-canon: 0.1056, not_real_no-at-canon: 0.0928, not_all_no-at-canon: 0.0487}
    source: compiled
    evidence: [camera-shop-0-001341#15]
  - rule: IF customer one_expensive_side, topic canon THEN say expensive_side-at-canon
    support: 6
    probability: 0.4841
    alternatives: {not_really_no-at-canon: 0.1716, camera_is_on_the_expensive_side-at-canon: 0.137, dslr_one-at-canon: 0.1197, no_it_is_not_quite_cheap-at-canon: 0.0876}
    source: compiled
    evidence: [camera-shop-0-000464#4, camera-shop-0-001072#9, camera-shop-0-001570#7]
  - rule: IF customer nikon_mirrorless, topic canon THEN say not_really_no-at-canon
    support: 3
    probability: 0.2142
    alternatives: {no_it_is_not_a_mirrorless_camera-at-canon: 0.1749, not_all_no-at-canon: 0.0811, expensive_side-at-canon: 0.0803, great_at_high_iso-at-canon: 0.0782}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer can_i_control_nothing_manually, topic canon THEN say fully_manual_if_you_want-at-canon
    support: 3
    probability: 0.4963
    alternatives: {one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.2818, dslr_one-at-canon: 0.1034, not_really_no-at-canon: 0.0711, full_frame_camera-at-canon: 0.0473}
    source: compiled
    evidence: [camera-shop-0-000077#10, camera-shop-0-000221#11, camera-shop-0-001284#9]
  - rule: IF customer camera_heavy, topic canon THEN say quite_heavy-at-canon
    support: 5
    probability: 0.2121
    alternatives: {not_really_no-at-canon: 0.1831, no_not_very_light-at-canon: 0.1281, no_it_is_not_a_point_and_shoot_camera-at-canon: 0.0837, expensive_side-at-canon: 0.0777}
    source: compiled
    evidence: [camera-shop-0-000206#6, camera-shop-0-000246#7, camera-shop-0-000293#7]
  - rule: IF customer heavy, topic canon THEN say quite_heavy-at-canon
    support: 8
    probability: 0.444
    alternatives: {not_really_no-at-canon: 0.2012, no_not_very_light-at-canon: 0.1731, not_suitable_in_white-at-canon: 0.0978, expensive_side-at-canon: 0.0839}
    source: compiled
    evidence: [camera-shop-0-000258#7, camera-shop-0-000680#12, camera-shop-0-000837#5]
  - rule: IF customer how_heavy_is_the_canon, topic canon THEN say not_really_no-at-canon
    support: 3
    probability: 0.2544
    alternatives: {no_not_very_light-at-canon: 0.1898, quite_heavy-at-canon: 0.0957, not_all_no-at-canon: 0.0899, no_it_is_not_quite_cheap-at-canon: 0.0862}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer canon_have_bulb, topic canon THEN say equipped-at-canon
    support: 10
    probability: 0.6158
    alternatives: {not_really_no-at-canon: 0.1324, able_to_do_long_exposures_one-at-canon: 0.1092, no_not_full_of_preset_modes-at-canon: 0.073, not_all_no-at-canon: 0.0696}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer nikon_bulb, topic canon THEN say equipped-at-canon
    support: 7
    probability: 0.4892
    alternatives: {not_really_no-at-canon: 0.2031, able_to_do_long_exposures_one-at-canon: 0.1169, not_all_no-at-canon: 0.0972, no_not_full_of_preset_modes-at-canon: 0.0937}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer one_a_proper_dslr_camera, topic canon THEN say not_really_no-at-canon
    support: 3
    probability: 0.1595
    alternatives: {dslr_one-at-canon: 0.1554, not_all_no-at-canon: 0.0631, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.0566, expensive_side-at-canon: 0.0545}
    source: compiled
    evidence: [camera-shop-0-001209#16]
  - rule: IF customer thank_which, topic canon THEN say thanks_3-at-canon
    support: 4
    probability: 0.3391
    alternatives: {how_can_i_help-at-canon: 0.1502, could_for_coming-at-canon: 0.1141, let-at-canon: 0.2533, light_2-at-canon: 0.1433}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer can_long_exposure_2, topic canon THEN say able_to_do_long_exposures_one-at-canon
    support: 7
    probability: 0.4447
    alternatives: {not_really_no-at-canon: 0.1516, not_all_no-at-canon: 0.0964, equipped-at-canon: 0.0844, fully_manual_if_you_want-at-canon: 0.0788}
    source: compiled
    evidence: [camera-shop-0-000059#7, camera-shop-0-000448#11, camera-shop-0-000652#3]
  - rule: IF customer thank_about, topic canon THEN say thanks_2-at-sony
    support: 2
    probability: 0.3918
    alternatives: {time-at-nikon: 0.3918, canon_2-at-canon: 0.0879, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.069, not_really_no-at-canon: 0.0596}
    source: compiled
    evidence: [camera-shop-0-001005#9]
  - rule: IF customer one_that_is_more_full_modes, topic canon THEN say sony_full_modes-at-sony
    support: 6
    probability: 0.4968
    alternatives: {want_quite_cheap-at-nikon: 0.1178, not_really_no-at-canon: 0.1588, no_it_is_not_full_of_artistic_modes-at-canon: 0.1291, no_not_full_of_preset_modes-at-canon: 0.0974}
    source: compiled
    evidence: [camera-shop-0-000194#12, camera-shop-0-000448#10, camera-shop-0-000581#18]
  - rule: IF customer camera_expensive, topic canon THEN say expensive_side-at-canon
    support: 7
    probability: 0.4615
    alternatives: {not_really_no-at-canon: 0.2211, camera_is_on_the_expensive_side-at-canon: 0.1368, no_it_is_not_quite_cheap-at-canon: 0.0951, no_not_very_light-at-canon: 0.0855}
    source: compiled
    evidence: [camera-shop-0-000061#5, camera-shop-0-000331#25, camera-shop-0-000404#17]
  - rule: IF customer sony_have_a_full_frame_sensor, topic canon THEN say full_frame_camera-at-canon
    support: 7
    probability: 0.5615
    alternatives: {not_really_no-at-canon: 0.2013, light_2-at-canon: 0.0878, not_all_no-at-canon: 0.0766, great_ring_you_but_at_the_counter-at-canon: 0.0727}
    source: compiled
    evidence: [camera-shop-0-000428#5, camera-shop-0-000546#3, camera-shop-0-000712#11]
  - rule: IF customer eos_cheap, topic canon THEN say no_it_is_not_quite_cheap-at-canon
    support: 6
    probability: 0.3676
    alternatives: {not_really_no-at-canon: 0.2943, no_not_very_light-at-canon: 0.129, expensive_side-at-canon: 0.1162, not_all_no-at-canon: 0.0929}
    source: compiled
    evidence: [camera-shop-0-000025#11, camera-shop-0-000429#4, camera-shop-0-000682#8]
  - rule: IF customer can_it_do_bulb_exposures, topic canon THEN say equipped-at-canon
    support: 6
    probability: 0.3752
    alternatives: {not_really_no-at-canon: 0.262, not_all_no-at-canon: 0.1108, no_not_full_of_preset_modes-at-canon: 0.0917, great_at_high_iso-at-canon: 0.0842}
    source: compiled
    evidence: [camera-shop-0-000080#8]
  - rule: IF customer white_version_of_the_eos, topic canon THEN say not_really_no-at-canon
    support: 3
    probability: 0.2052
    alternatives: {no_not_available_in_white-at-canon: 0.106, not_all_no-at-canon: 0.0902, no_not_full_of_preset_modes-at-canon: 0.0609, no_not_available_in_silver-at-canon: 0.0555}
    source: compiled
    evidence: [camera-shop-0-000819#18, camera-shop-0-001243#7, camera-shop-0-001494#11]
  - rule: IF customer nikon_coolpix_come_in_pink, topic canon THEN say no_it_is_not_available_in_pink-at-canon
    support: 8
    probability: 0.3937
    alternatives: {not_really_no-at-canon: 0.2034, now_unfortunately_this_one_is_not_available-at-canon: 0.1756, no_not_available_in_silver-at-canon: 0.1365, no_not_available_in_white-at-canon: 0.0908}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer you, topic canon THEN say anything_else-at-nikon
    support: 2
    probability: 0.3761
    alternatives: {thanks_2-at-nikon: 0.3761, what-at-canon: 0.2126, what_kind_of_photos_do_you_like_to_take-at-canon: 0.0239, thanks_3-at-canon: 0.0112}
    source: compiled
    evidence: [camera-shop-0-000508#1, camera-shop-0-001118#8, camera-shop-0-001132#8]
  - rule: IF customer how_is_the_iso_on_this_sony, topic canon THEN say great_at_high_iso-at-canon
    support: 5
    probability: 0.539
    alternatives: {which_makes_it_good_or_art_school-at-canon: 0.2015, not_really_no-at-canon: 0.1431, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.0607, not_all_no-at-canon: 0.0557}
    source: compiled
    evidence: [camera-shop-0-000223#19]
  - rule: IF customer canon_eos_pricey, topic canon THEN say expensive_side-at-canon
    support: 7
    probability: 0.5145
    alternatives: {not_really_no-at-canon: 0.1652, camera_is_on_the_expensive_side-at-canon: 0.1554, no_it_is_not_quite_cheap-at-canon: 0.0877, no_not_very_light-at-canon: 0.0773}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000105#21, camera-shop-0-000750#5]
  - rule: IF customer something_quite_cheap_instead, topic canon THEN say want_quite_cheap-at-nikon
    support: 5
    probability: 0.434
    alternatives: {no_it_is_not_quite_cheap-at-canon: 0.1925, sony_full_modes-at-sony: 0.1159, not_really_no-at-canon: 0.1818, expensive_side-at-canon: 0.0759}
    source: compiled
    evidence: [camera-shop-0-000238#35, camera-shop-0-000933#8, camera-shop-0-001312#10]
  - rule: IF customer white_version_of_the_nikon, topic canon THEN say no_not_available_in_white-at-canon
    support: 5
    probability: 0.2585
    alternatives: {not_really_no-at-canon: 0.2469, now_unfortunately_this_one_is_not_available-at-canon: 0.133, not_all_no-at-canon: 0.1327, no_not_available_in_silver-at-canon: 0.0923}
    source: compiled
    evidence: [camera-shop-0-000369#7, camera-shop-0-000651#5, camera-shop-0-000722#8]
  - rule: IF customer and, topic canon THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 2
    probability: 0.6513
    alternatives: {anything_else-at-canon: 0.1336, great_at_high_iso-at-canon: 0.1053, what-at-canon: 0.0703, which_makes_it_good_or_art_school-at-canon: 0.0394}
    source: compiled
    evidence: [camera-shop-0-000762#4, camera-shop-0-001884#39]
  - rule: IF customer say_, topic canon THEN say anything_else-at-canon
    support: 3
    probability: 0.3388
    alternatives: {canon_2-at-canon: 0.2107, what-at-canon: 0.1765, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.1533, not_suitable_in_white-at-canon: 0.0529}
    source: compiled
    evidence: [camera-shop-0-000703#14, camera-shop-0-001094#4]
  - rule: IF customer many_outdoors_points, topic canon THEN say no_it_is_not_equipped_with_many_autofocus_points-at-canon
    support: 4
    probability: 0.2674
    alternatives: {not_really_no-at-canon: 0.2356, great_at_high_iso-at-canon: 0.1744, not_all_no-at-canon: 0.0895, available-at-canon: 0.0861}
    source: compiled
    evidence: [camera-shop-0-000581#17, camera-shop-0-001237#14]
  - rule: IF customer night_iso, topic canon THEN say great_at_high_iso-at-canon
    support: 3
    probability: 0.4039
    alternatives: {anything_else-at-canon: 0.1659, which_makes_it_good_or_art_school-at-canon: 0.1506, not_really_no-at-canon: 0.1179, what-at-canon: 0.0927}
    source: compiled
    evidence: [camera-shop-0-000511#10, camera-shop-0-000598#8]
  - rule: IF customer one_that_is_more_equipped_autofocus_points, topic canon THEN say no_it_is_not_equipped_with_many_autofocus_points-at-canon
    support: 2
    probability: 0.3755
    alternatives: {not_really_no-at-canon: 0.305, equipped_with_many_autofocus_points_sony-at-nikon: 0.1264, not_all_no-at-canon: 0.1172, no_it_is_not_quite_cheap-at-canon: 0.076}
    source: compiled
    evidence: [camera-shop-0-000018#7]
  - rule: IF customer camera_come_in_red, topic canon THEN say no_it_is_not_available_in_red-at-sony
    support: 3
    probability: 0.7727
    alternatives: {not_really_no-at-canon: 0.0941, no_it_is_not_available_in_red-at-canon: 0.0576, no_it_is_not_available-at-canon: 0.0396, not_all_no-at-canon: 0.036}
    source: compiled
    evidence: [camera-shop-0-000038#8]
  - rule: IF customer how_much_is_this_canon, topic canon THEN say not_really_no-at-canon
    support: 5
    probability: 0.1839
    alternatives: {not_all_no-at-canon: 0.0702, no_not_full_of_preset_modes-at-canon: 0.0586, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.0537, no_it_is_not_quite_cheap-at-canon: 0.0534}
    source: compiled
    evidence: [camera-shop-0-000042#9, camera-shop-0-000849#5, camera-shop-0-001438#1]
  - rule: IF customer thanks, topic canon THEN say thanks_2-at-sony
    support: 3
    probability: 0.2044
    alternatives: {canon_2-at-canon: 0.1007, thanks_3-at-canon: 0.0927, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.0769, let-at-canon: 0.0721}
    source: compiled
    evidence: [camera-shop-0-000522#4, camera-shop-0-000580#15, camera-shop-0-000829#9]
  - rule: IF customer i, topic canon THEN say anything_else-at-canon
    support: 4
    probability: 0.6221
    alternatives: {what-at-canon: 0.3248, what_kind_of_photos_do_you_like_to_take-at-canon: 0.0353, not_really_no-at-canon: 0.0104, let-at-canon: 0.0075}
    source: compiled
    evidence: [camera-shop-0-000061#4]
  - rule: IF customer i_2, topic canon THEN say anything_else-at-canon
    support: 3
    probability: 0.5312
    alternatives: {what-at-canon: 0.2788, able_to_do_long_exposures_one-at-canon: 0.1215, not_really_no-at-canon: 0.0344, what_kind_of_photos_do_you_like_to_take-at-canon: 0.034}
    source: compiled
    evidence: [camera-shop-0-000232#4]
  - rule: IF customer point_any_shoot, topic canon THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 3
    probability: 0.5328
    alternatives: {not_really_no-at-canon: 0.2667, not_all_no-at-canon: 0.0879, expensive_side-at-canon: 0.057, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.0556}
    source: compiled
    evidence: [camera-shop-0-000816#11, camera-shop-0-001520#20, camera-shop-0-001534#4]
  - rule: IF customer one_come_in_fine, topic canon THEN say available_in_pink-at-nikon
    support: 2
    probability: 0.733
    alternatives: {no_it_is_not_available_in_pink-at-canon: 0.0714, not_really_no-at-canon: 0.0668, available-at-canon: 0.0645, no_it_is_not_available-at-canon: 0.0643}
    source: compiled
    evidence: [camera-shop-0-000605#8]
  - rule: IF customer one_come_in_purple, topic canon THEN say no_it_is_not_available-at-sony
    support: 2
    probability: 0.4012
    alternatives: {not_really_no-at-sony: 0.4012, not_really_no-at-canon: 0.0882, no_it_is_not_available-at-canon: 0.0711, available-at-canon: 0.0383}
    source: compiled
    evidence: [camera-shop-0-001884#14]
  - rule: IF customer can_this_do_dog_exposure, topic canon THEN say able_to_do_long_exposures_one-at-canon
    support: 4
    probability: 0.4746
    alternatives: {not_really_no-at-canon: 0.2098, not_all_no-at-canon: 0.1193, equipped-at-canon: 0.0983, great_at_high_iso-at-canon: 0.0782}
    source: compiled
    evidence: [camera-shop-0-000926#1]
  - rule: IF customer bulb_mode_2, topic canon THEN say equipped-at-canon
    support: 4
    probability: 0.6008
    alternatives: {not_really_no-at-canon: 0.1457, able_to_do_long_exposures_one-at-canon: 0.0995, no_not_full_of_preset_modes-at-canon: 0.0797, not_all_no-at-canon: 0.0744}
    source: compiled
    evidence: [camera-shop-0-000042#13, camera-shop-0-000630#20]
  - rule: IF customer uh, topic canon THEN say anything_else-at-canon
    support: 3
    probability: 0.6208
    alternatives: {what-at-canon: 0.3268, what_kind_of_photos_do_you_like_to_take-at-canon: 0.0351, let-at-canon: 0.009, thanks_3-at-canon: 0.0083}
    source: compiled
    evidence: [camera-shop-0-000015#7, camera-shop-0-000016#12, camera-shop-0-000307#9]
  - rule: IF customer this, topic canon THEN say quite_heavy-at-canon
    support: 2
    probability: 0.2933
    alternatives: {not_really_no-at-canon: 0.1986, no_it_is_not_full_of_artistic_modes-at-canon: 0.1568, no_not_very_light-at-canon: 0.1197, not_all_no-at-canon: 0.074}
    source: compiled
    evidence: [camera-shop-0-000107#9, camera-shop-0-000519#17]
  - rule: IF customer thank_you_everyday_much, topic canon THEN say thanks_2-at-canon
    support: 2
    probability: 0.838
    alternatives: {thanks_3-at-canon: 0.0486, not_really_no-at-canon: 0.0472, let-at-canon: 0.0384, light_2-at-canon: 0.0278}
    source: compiled
    evidence: [camera-shop-0-000590#14, camera-shop-0-000819#23, camera-shop-0-001288#7]
  - rule: IF customer proper_mostly_camera, topic canon THEN say dslr_one-at-canon
    support: 3
    probability: 0.4815
    alternatives: {full_frame_camera-at-canon: 0.2629, not_really_no-at-canon: 0.1262, expensive_side-at-canon: 0.0716, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.0578}
    source: compiled
    evidence: [camera-shop-0-000021#7, camera-shop-0-000897#13]
  - rule: IF customer ll_think_over, topic canon THEN say time-at-canon
    support: 4
    probability: 0.6956
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-canon: 0.1171, canon_2-at-canon: 0.0894, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.0699, let-at-canon: 0.028}
    source: compiled
    evidence: [camera-shop-0-000028#17, camera-shop-0-000414#14, camera-shop-0-000588#13]
  - rule: IF customer how_easy, topic canon THEN say no_not_very_light-at-canon
    support: 4
    probability: 0.3225
    alternatives: {not_really_no-at-canon: 0.2353, quite_heavy-at-canon: 0.1559, no_it_is_not_quite_cheap-at-canon: 0.1112, expensive_side-at-canon: 0.0881}
    source: compiled
    evidence: [camera-shop-0-000564#4]
  - rule: IF customer canon_come_in_silver, topic canon THEN say no_not_available_in_silver-at-canon
    support: 4
    probability: 0.4122
    alternatives: {not_all_no-at-canon: 0.1672, no_it_is_not_available_in_pink-at-canon: 0.1461, no_it_is_not_available-at-canon: 0.1379, no_not_available_in_white-at-canon: 0.1366}
    source: compiled
    evidence: [camera-shop-0-000159#5, camera-shop-0-000466#4, camera-shop-0-000618#3]
  - rule: IF customer other_see_modes_on_this_canon, topic canon THEN say not_really_no-at-canon
    support: 3
    probability: 0.1893
    alternatives: {no_not_full_of_preset_modes-at-canon: 0.1028, not_all_no-at-canon: 0.0794, no_it_is_not_full_of_artistic_modes-at-canon: 0.0641, lot_really_no-at-canon: 0.0561}
    source: compiled
    evidence: [camera-shop-0-000130#13, camera-shop-0-000388#4]
  - rule: IF silence, topic canon THEN say wait-at-counter
    support: 4387
    probability: 0.2901
    alternatives: {not_really_no-at-canon: 0.2133, should_mention_it_is_quite_heavy-at-canon: 0.1835, camera_is_a_dslr-at-canon: 0.1566, one_nice_thing_is_that_it_is_equipped-at-canon: 0.1566}
    source: compiled
    evidence: [camera-shop-0-000006#7, camera-shop-0-000014#5, camera-shop-0-000014#6]
  - rule: IF unknown, topic canon THEN say not_really_no-at-canon
    support: 192
    probability: 0.0948
    alternatives: {canon_2-at-canon: 0.0504, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon: 0.0437, not_all_no-at-canon: 0.0428, no_not_full_of_preset_modes-at-canon: 0.0336}
    source: compiled
    evidence: [camera-shop-0-000008#8, camera-shop-0-000019#3, camera-shop-0-000022#30]
  # topic nikon (its words: nikon, coolpix, available)
  - rule: IF customer family_pictures, topic nikon THEN say let-at-nikon
    support: 315
    probability: 0.3952
    alternatives: {not_really_no-at-nikon: 0.2473, nikon_3-at-nikon: 0.1308, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon: 0.1149, sony_3-at-nikon: 0.1118}
    source: compiled
    evidence: [camera-shop-0-000032#8, camera-shop-0-000079#25, camera-shop-0-000080#5]
  - rule: IF customer thank, topic nikon THEN say coming-at-nikon
    support: 748
    probability: 0.3725
    alternatives: {coming-at-sony: 0.0733, full_frame_camera-at-nikon: 0.0679, anything_else-at-nikon: 0.2848, not_really_no-at-nikon: 0.2015}
    source: compiled
    evidence: [camera-shop-0-000587#14, camera-shop-0-000615#11, camera-shop-0-000704#10]
  - rule: IF customer hi_or_hello, topic nikon THEN say how_can_i_help-at-middle
    support: 1069
    probability: 0.806
    alternatives: {nikon_3-at-nikon: 0.0529, not_really_no-at-nikon: 0.05, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon: 0.0466, sony_3-at-nikon: 0.0445}
    source: compiled
    evidence: [camera-shop-0-000026#12, camera-shop-0-000086#22, camera-shop-0-000258#17]
  - rule: IF customer think_about, topic nikon THEN say time-at-canon
    support: 258
    probability: 0.307
    alternatives: {time-at-sony: 0.2761, time-at-nikon: 0.2712, nikon_3-at-nikon: 0.0775, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon: 0.0682}
    source: compiled
    evidence: [camera-shop-0-000001#3, camera-shop-0-000422#20, camera-shop-0-000576#10]
  - rule: IF customer huh_or_see, topic nikon THEN say anything_else-at-nikon
    support: 561
    probability: 0.4995
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-nikon: 0.2648, what-at-nikon: 0.2055, not_really_no-at-nikon: 0.0197, let-at-nikon: 0.0105}
    source: compiled
    evidence: [camera-shop-0-000000#6, camera-shop-0-000022#8, camera-shop-0-000029#6]
  - rule: IF customer camera, topic nikon THEN say nikon_the_sony_and_the_canon-at-middle
    support: 376
    probability: 0.6608
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.2004, not_really_no-at-nikon: 0.0579, want_the_nikon_it_is_available-at-nikon: 0.0445, sony_it_is_available_in_white-at-sony: 0.0364}
    source: compiled
    evidence: [camera-shop-0-000676#4, camera-shop-0-000816#10, camera-shop-0-000949#6]
  - rule: IF customer about_the_nikon, topic nikon THEN say nikon_3-at-nikon
    support: 317
    probability: 0.343
    alternatives: {one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon: 0.2988, sony_3-at-nikon: 0.2826, not_all_no-at-nikon: 0.0485, not_suitable_in_white-at-nikon: 0.0271}
    source: compiled
    evidence: [camera-shop-0-000003#3, camera-shop-0-000006#4, camera-shop-0-000017#1]
  - rule: IF customer about, topic nikon THEN say nikon_3-at-nikon
    support: 306
    probability: 0.3429
    alternatives: {one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon: 0.299, sony_3-at-nikon: 0.2825, not_all_no-at-nikon: 0.0482, not_suitable_in_white-at-nikon: 0.0274}
    source: compiled
    evidence: [camera-shop-0-000084#5, camera-shop-0-000662#15, camera-shop-0-000739#5]
  - rule: IF customer thank_much_or_excuse_or_snapshots, topic nikon THEN say not_really_no-at-nikon
    support: 26
    probability: 0.0716
    alternatives: {nikon_3-at-nikon: 0.051, anything_else-at-nikon: 0.0491, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon: 0.0453, sony_3-at-nikon: 0.0434}
    source: compiled
    evidence: [camera-shop-0-000026#9, camera-shop-0-000043#4, camera-shop-0-000072#4]
  - rule: IF customer about_the_sony, topic nikon THEN say nikon_3-at-nikon
    support: 270
    probability: 0.3429
    alternatives: {one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon: 0.2988, sony_3-at-nikon: 0.2824, not_all_no-at-nikon: 0.0485, not_suitable_in_white-at-nikon: 0.0274}
    source: compiled
    evidence: [camera-shop-0-000456#7]
  - rule: IF customer point_and_shoot, topic nikon THEN say point_and_shoot_camera-at-nikon
    support: 210
    probability: 0.5097
    alternatives: {camera_is_very_light-at-nikon: 0.2401, not_really_no-at-nikon: 0.1464, quite_cheap-at-nikon: 0.0522, light_2-at-nikon: 0.0516}
    source: compiled
    evidence: [camera-shop-0-000002#8, camera-shop-0-000022#7, camera-shop-0-000027#5]
  - rule: IF customer how_autofocus, topic nikon THEN say equipped_with_many_autofocus_points-at-nikon
    support: 218
    probability: 0.4084
    alternatives: {many_autofocus_points-at-nikon: 0.3686, not_really_no-at-nikon: 0.1059, no_it_is_not_great_at_high_iso-at-nikon: 0.0603, equipped_with_many_autofocus_points_sony-at-sony: 0.0567}
    source: compiled
    evidence: [camera-shop-0-000004#4, camera-shop-0-000007#19, camera-shop-0-000086#24]
  - rule: IF customer retouch, topic nikon THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 179
    probability: 0.448
    alternatives: {camera_is_equipped_with_glamour_retouch_effects-at-nikon: 0.2221, not_really_no-at-nikon: 0.1516, now-at-nikon: 0.0874, manual_in_black-at-nikon: 0.0719}
    source: compiled
    evidence: [camera-shop-0-000007#22, camera-shop-0-000022#5, camera-shop-0-000026#10]
  - rule: IF customer iso, topic nikon THEN say no_it_is_not_great_at_high_iso-at-nikon
    support: 141
    probability: 0.3557
    alternatives: {not_really_no-at-nikon: 0.3479, now-at-nikon: 0.1009, not_all_no-at-nikon: 0.1004, no_not_fully_manual_if_you_want-at-nikon: 0.0824}
    source: compiled
    evidence: [camera-shop-0-000015#4, camera-shop-0-000049#18, camera-shop-0-000105#27]
  - rule: IF customer ll, topic nikon THEN say counter-at-nikon
    support: 167
    probability: 0.7938
    alternatives: {not_really_no-at-nikon: 0.0575, nikon_3-at-nikon: 0.0545, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon: 0.0482, sony_3-at-nikon: 0.046}
    source: compiled
    evidence: [camera-shop-0-000438#4, camera-shop-0-000635#8, camera-shop-0-001590#10]
  - rule: IF customer artistic_modes, topic nikon THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 126
    probability: 0.3281
    alternatives: {not_really_no-at-nikon: 0.3024, one_is_full_of_preset_modes-at-nikon: 0.157, now-at-nikon: 0.107, no_it_is_not_great_at_high_iso-at-nikon: 0.0876}
    source: compiled
    evidence: [camera-shop-0-000036#2, camera-shop-0-000105#43, camera-shop-0-000144#23]
  - rule: IF customer one, topic nikon THEN say not_really_no-at-nikon
    support: 52
    probability: 0.1461
    alternatives: {now-at-nikon: 0.051, no_not_fully_manual_if_you_want-at-nikon: 0.0509, no_it_is_not_great_at_high_iso-at-nikon: 0.0478, no_not_a_full_frame_camera-at-nikon: 0.0443}
    source: compiled
    evidence: [camera-shop-0-000022#13, camera-shop-0-000029#5, camera-shop-0-000031#7]
  - rule: IF customer can_long_exposure, topic nikon THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 147
    probability: 0.4288
    alternatives: {now-at-nikon: 0.2478, not_really_no-at-nikon: 0.2116, want_the_canon_it_is_able-at-sony: 0.0575, no_not_fully_manual_if_you_want-at-nikon: 0.0543}
    source: compiled
    evidence: [camera-shop-0-000091#4, camera-shop-0-000094#7, camera-shop-0-000105#41]
  - rule: IF customer ll_canon, topic nikon THEN say expensive_side-at-nikon
    support: 16
    probability: 0.7812
    alternatives: {fine_of_our_most_popular_models-at-nikon: 0.2188}
    source: compiled
    evidence: [camera-shop-0-000008#9, camera-shop-0-000009#12, camera-shop-0-000034#4]
  - rule: IF customer look, topic nikon THEN say let_me_know-at-middle
    support: 105
    probability: 0.6906
    alternatives: {let_me_know-at-counter: 0.1513, not_really_no-at-nikon: 0.0743, nikon_3-at-nikon: 0.0444, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon: 0.0394}
    source: compiled
    evidence: [camera-shop-0-000026#14, camera-shop-0-000177#18, camera-shop-0-000307#4]
  - rule: IF customer come_in_purple, topic nikon THEN say available_in_purple-at-nikon
    support: 111
    probability: 0.1716
    alternatives: {available-at-nikon: 0.1272, manual_in_black-at-nikon: 0.1083, available_in_red-at-nikon: 0.106, available_fine-at-nikon: 0.0898}
    source: compiled
    evidence: [camera-shop-0-000022#14, camera-shop-0-000045#19, camera-shop-0-000252#6]
  - rule: IF customer buy, topic nikon THEN say counter-at-sony
    support: 132
    probability: 0.7914
    alternatives: {not_really_no-at-nikon: 0.0561, nikon_3-at-nikon: 0.0559, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon: 0.0494, sony_3-at-nikon: 0.0472}
    source: compiled
    evidence: [camera-shop-0-000006#11, camera-shop-0-000016#26, camera-shop-0-000051#9]
  - rule: IF customer no_idea_yet_or_not_sure, topic nikon THEN say nikon_3-at-nikon
    support: 12
    probability: 0.2176
    alternatives: {one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon: 0.1912, sony_3-at-nikon: 0.1826, not_really_no-at-nikon: 0.1718, let-at-nikon: 0.1434}
    source: compiled
    evidence: [camera-shop-0-000007#40, camera-shop-0-000115#8, camera-shop-0-000183#4]
  - rule: IF customer light, topic nikon THEN say light_2-at-nikon
    support: 98
    probability: 0.3497
    alternatives: {not_really_no-at-nikon: 0.2112, quite_cheap-at-nikon: 0.1353, no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.0939, equipped_with_many_autofocus_points-at-nikon: 0.0788}
    source: compiled
    evidence: [camera-shop-0-000103#7, camera-shop-0-000182#11, camera-shop-0-000270#13]
  - rule: IF customer preset_modes, topic nikon THEN say one_is_full_of_preset_modes-at-nikon
    support: 113
    probability: 0.496
    alternatives: {camera_is_all_in_red-at-nikon: 0.1597, not_really_no-at-nikon: 0.1419, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1335, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.069}
    source: compiled
    evidence: [camera-shop-0-000049#6, camera-shop-0-000067#11, camera-shop-0-000130#6]
  - rule: IF customer control_manually_on_this_one, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 129
    probability: 0.4232
    alternatives: {not_really_no-at-nikon: 0.3295, now-at-nikon: 0.0945, no_not_a_full_frame_camera-at-nikon: 0.0801, no_it_is_not_great_at_high_iso-at-nikon: 0.0727}
    source: compiled
    evidence: [camera-shop-0-000005#14, camera-shop-0-000167#15, camera-shop-0-000184#4]
  - rule: IF customer come_in_pink, topic nikon THEN say available_in_pink-at-nikon
    support: 95
    probability: 0.3502
    alternatives: {not_really_no-at-nikon: 0.1431, available_silver-at-nikon: 0.1321, available_an_pink-at-nikon: 0.1031, available_in_purple-at-nikon: 0.0804}
    source: compiled
    evidence: [camera-shop-0-000007#21, camera-shop-0-000217#9, camera-shop-0-000275#5]
  - rule: IF customer scene_modes, topic nikon THEN say one_is_full_of_preset_modes-at-nikon
    support: 114
    probability: 0.5181
    alternatives: {camera_is_all_in_red-at-nikon: 0.1635, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1303, not_really_no-at-nikon: 0.122, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.0661}
    source: compiled
    evidence: [camera-shop-0-000007#20, camera-shop-0-000144#20, camera-shop-0-000147#10]
  - rule: IF customer full_frame_sensor, topic nikon THEN say not_really_no-at-nikon
    support: 36
    probability: 0.354
    alternatives: {no_not_a_full_frame_camera-at-nikon: 0.3393, not_all_no-at-nikon: 0.1042, no_not_fully_manual_if_you_want-at-nikon: 0.1064, no_it_is_not_great_at_high_iso-at-nikon: 0.0961}
    source: compiled
    evidence: [camera-shop-0-000049#16, camera-shop-0-000114#7, camera-shop-0-000121#6]
  - rule: IF customer help_or_high_or_osaka, topic nikon THEN say not_really_no-at-nikon
    support: 12
    probability: 0.083
    alternatives: {anything_else-at-nikon: 0.0589, nikon_3-at-nikon: 0.0481, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon: 0.0429, what-at-nikon: 0.0428}
    source: compiled
    evidence: [camera-shop-0-000262#8, camera-shop-0-000490#14, camera-shop-0-000590#3]
  - rule: IF customer expensive_or_sony, topic nikon THEN say not_really_no-at-nikon
    support: 38
    probability: 0.1104
    alternatives: {no_it_is_not_great_at_high_iso-at-nikon: 0.0385, now-at-nikon: 0.0365, no_not_fully_manual_if_you_want-at-nikon: 0.0319, no_it_is_not_on_the_expensive_side-at-nikon: 0.0311}
    source: compiled
    evidence: [camera-shop-0-000254#14, camera-shop-0-000266#5, camera-shop-0-000485#6]
  - rule: IF customer red, topic nikon THEN say available_in_red-at-nikon
    support: 77
    probability: 0.1831
    alternatives: {available-at-nikon: 0.1345, available_in_purple-at-nikon: 0.1067, manual_in_black-at-nikon: 0.1007, not_really_no-at-nikon: 0.1}
    source: compiled
    evidence: [camera-shop-0-000049#17, camera-shop-0-000094#6, camera-shop-0-000248#5]
  - rule: IF customer come_in_silver, topic nikon THEN say available_silver-at-nikon
    support: 85
    probability: 0.481
    alternatives: {available_in_pink-at-nikon: 0.1464, available_an_pink-at-nikon: 0.1392, available_fine-at-nikon: 0.1064, not_really_no-at-nikon: 0.127}
    source: compiled
    evidence: [camera-shop-0-000007#26, camera-shop-0-000031#9, camera-shop-0-000045#17]
  - rule: IF customer come_in_white, topic nikon THEN say no_not_available_in_white-at-nikon
    support: 70
    probability: 0.1955
    alternatives: {not_really_no-at-nikon: 0.1361, one_nice_thing_is_that_it_is_available_in_black-at-nikon: 0.106, available_silver-at-nikon: 0.0683, available-at-nikon: 0.0613}
    source: compiled
    evidence: [camera-shop-0-000045#14, camera-shop-0-000108#3, camera-shop-0-000167#13]
  - rule: IF customer can_i_control_everything_manually, topic nikon THEN say not_really_no-at-nikon
    support: 44
    probability: 0.3618
    alternatives: {no_not_fully_manual_if_you_want-at-nikon: 0.3392, now-at-nikon: 0.1093, no_not_a_full_frame_camera-at-nikon: 0.0937, no_it_is_not_great_at_high_iso-at-nikon: 0.096}
    source: compiled
    evidence: [camera-shop-0-000049#4, camera-shop-0-000091#6, camera-shop-0-000115#5]
  - rule: IF customer canon_eos, topic nikon THEN say not_really_no-at-nikon
    support: 6
    probability: 0.0729
    alternatives: {available-at-nikon: 0.0559, one_is_full_of_preset_modes-at-nikon: 0.0478, manual_in_black-at-nikon: 0.0431, available_in_purple-at-nikon: 0.0397}
    source: compiled
    evidence: [camera-shop-0-000002#7, camera-shop-0-000094#10, camera-shop-0-000094#12]
  - rule: IF customer modes, topic nikon THEN say one_is_full_of_preset_modes-at-nikon
    support: 41
    probability: 0.1429
    alternatives: {not_really_no-at-nikon: 0.1088, no_it_is_not_full_of_artistic_modes-at-nikon: 0.0602, camera_is_all_in_red-at-nikon: 0.0518, equipped_with_many_autofocus_points-at-nikon: 0.0364}
    source: compiled
    evidence: [camera-shop-0-000001#5, camera-shop-0-000105#34, camera-shop-0-000224#9]
  - rule: IF customer how_much, topic nikon THEN say quite_cheap-at-nikon
    support: 54
    probability: 0.3554
    alternatives: {quite_great-at-nikon: 0.1911, not_really_no-at-nikon: 0.1779, light_2-at-nikon: 0.1139, equipped_with_many_autofocus_points-at-nikon: 0.0739}
    source: compiled
    evidence: [camera-shop-0-000031#8, camera-shop-0-000072#5, camera-shop-0-000105#36]
  - rule: IF customer dslr_camera, topic nikon THEN say not_really_no-at-nikon
    support: 24
    probability: 0.2268
    alternatives: {no_it_is_not_a_dslr-at-nikon: 0.1818, no_it_is_not_great_at_high_iso-at-nikon: 0.0723, point_and_shoot_camera-at-nikon: 0.0674, now-at-nikon: 0.0636}
    source: compiled
    evidence: [camera-shop-0-000052#8, camera-shop-0-000203#4, camera-shop-0-000217#8]
  - rule: IF customer black, topic nikon THEN say available-at-nikon
    support: 77
    probability: 0.2451
    alternatives: {available_i_back-at-nikon: 0.1917, manual_in_black-at-nikon: 0.1677, available_fine-at-nikon: 0.1253, available_in_purple-at-nikon: 0.1179}
    source: compiled
    evidence: [camera-shop-0-000022#11, camera-shop-0-000170#5, camera-shop-0-000197#8]
  - rule: IF customer alpha, topic nikon THEN say not_really_no-at-nikon
    support: 6
    probability: 0.066
    alternatives: {equipped_with_glamour_retouch_effects-at-nikon: 0.0547, available-at-nikon: 0.0347, anything_else-at-nikon: 0.0333, available_in_purple-at-nikon: 0.033}
    source: compiled
    evidence: [camera-shop-0-000144#16, camera-shop-0-001070#3, camera-shop-0-001735#6]
  - rule: IF customer one_2, topic nikon THEN say quite_cheap-at-nikon
    support: 65
    probability: 0.3316
    alternatives: {quite_great-at-nikon: 0.1782, not_really_no-at-nikon: 0.1691, light_2-at-nikon: 0.1108, equipped_with_many_autofocus_points-at-nikon: 0.0722}
    source: compiled
    evidence: [camera-shop-0-000021#11, camera-shop-0-000048#4, camera-shop-0-000144#29]
  - rule: IF customer mirrorless_cameras, topic nikon THEN say no_it_is_not_a_mirrorless_camera-at-nikon
    support: 51
    probability: 0.3554
    alternatives: {not_really_no-at-nikon: 0.3279, not_all_no-at-nikon: 0.1247, quite_cheap-at-nikon: 0.0987, light_2-at-nikon: 0.0934}
    source: compiled
    evidence: [camera-shop-0-000086#23, camera-shop-0-000105#31, camera-shop-0-000252#7]
  - rule: IF customer one_expensive, topic nikon THEN say not_really_no-at-nikon
    support: 13
    probability: 0.2871
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.2692, no_unfortunately_this_one_is_not-at-nikon: 0.2257, light_2-at-nikon: 0.1107, quite_cheap-at-nikon: 0.1073}
    source: compiled
    evidence: [camera-shop-0-000144#21, camera-shop-0-000341#5, camera-shop-0-000436#12]
  - rule: IF customer full_frame, topic nikon THEN say not_really_no-at-nikon
    support: 29
    probability: 0.3447
    alternatives: {no_not_a_full_frame_camera-at-nikon: 0.2662, no_not_fully_manual_if_you_want-at-nikon: 0.1049, no_it_is_not_great_at_high_iso-at-nikon: 0.1007, not_all_no-at-nikon: 0.0971}
    source: compiled
    evidence: [camera-shop-0-000198#9, camera-shop-0-000232#10, camera-shop-0-000240#6]
  - rule: IF customer control_manually_on_the_canon, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 51
    probability: 0.4441
    alternatives: {not_really_no-at-nikon: 0.3209, now-at-nikon: 0.0916, no_not_a_full_frame_camera-at-nikon: 0.0768, no_it_is_not_great_at_high_iso-at-nikon: 0.0666}
    source: compiled
    evidence: [camera-shop-0-000065#3, camera-shop-0-000430#3, camera-shop-0-000435#3]
  - rule: IF customer modes_on_the_nikon, topic nikon THEN say one_is_full_of_preset_modes-at-nikon
    support: 57
    probability: 0.5316
    alternatives: {camera_is_all_in_red-at-nikon: 0.1673, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1237, not_really_no-at-nikon: 0.1119, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.0654}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer high_iso, topic nikon THEN say not_really_no-at-nikon
    support: 25
    probability: 0.3647
    alternatives: {no_it_is_not_great_at_high_iso-at-nikon: 0.3322, now-at-nikon: 0.107, not_all_no-at-nikon: 0.1016, no_not_fully_manual_if_you_want-at-nikon: 0.0925}
    source: compiled
    evidence: [camera-shop-0-000114#9, camera-shop-0-000167#14, camera-shop-0-000184#7]
  - rule: IF customer come_in_different_colors, topic nikon THEN say available_in_lots_of_colors-at-nikon
    support: 42
    probability: 0.2825
    alternatives: {not_really_no-at-nikon: 0.1037, available_in_purple-at-nikon: 0.0956, available_in_red-at-nikon: 0.087, available-at-nikon: 0.0812}
    source: compiled
    evidence: [camera-shop-0-000042#7, camera-shop-0-000076#5, camera-shop-0-000105#40]
  - rule: IF customer nikon_a_point_and_shoot, topic nikon THEN say point_and_shoot_camera-at-nikon
    support: 57
    probability: 0.5989
    alternatives: {camera_is_very_light-at-nikon: 0.2799, not_really_no-at-nikon: 0.0555, quite_cheap-at-nikon: 0.0359, equipped_with_many_autofocus_points-at-nikon: 0.0297}
    source: compiled
    evidence: [camera-shop-0-000007#24, camera-shop-0-000025#8, camera-shop-0-000054#5]
  - rule: IF customer modes_on_the_sony, topic nikon THEN say one_is_full_of_preset_modes-at-nikon
    support: 52
    probability: 0.5154
    alternatives: {camera_is_all_in_red-at-nikon: 0.1625, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1326, not_really_no-at-nikon: 0.1229, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.0665}
    source: compiled
    evidence: [camera-shop-0-000214#18, camera-shop-0-001348#7]
  - rule: IF customer iso_on_this_canon, topic nikon THEN say no_it_is_not_great_at_high_iso-at-nikon
    support: 49
    probability: 0.4422
    alternatives: {not_really_no-at-nikon: 0.305, not_all_no-at-nikon: 0.0934, now-at-nikon: 0.0813, equipped_with_many_autofocus_points-at-nikon: 0.0781}
    source: compiled
    evidence: [camera-shop-0-001933#34]
  - rule: IF customer can_long_exposure_canon, topic nikon THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 44
    probability: 0.4623
    alternatives: {now-at-nikon: 0.255, not_really_no-at-nikon: 0.1705, want_the_canon_it_is_able-at-sony: 0.0614, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.0508}
    source: compiled
    evidence: [camera-shop-0-000498#7, camera-shop-0-001761#4]
  - rule: IF customer art_filters_on_this_one, topic nikon THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 31
    probability: 0.2799
    alternatives: {not_really_no-at-nikon: 0.2649, one_is_full_of_preset_modes-at-nikon: 0.1928, now-at-nikon: 0.0924, no_it_is_not_great_at_high_iso-at-nikon: 0.0764}
    source: compiled
    evidence: [camera-shop-0-000130#5, camera-shop-0-000204#12, camera-shop-0-000252#8]
  - rule: IF customer camera_do_bulb, topic nikon THEN say not_really_no-at-nikon
    support: 13
    probability: 0.3461
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.2933, now-at-nikon: 0.1425, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1095, no_it_is_not_great_at_high_iso-at-nikon: 0.1087}
    source: compiled
    evidence: [camera-shop-0-000011#4, camera-shop-0-000144#26, camera-shop-0-000177#12]
  - rule: IF customer iso_on_the_nikon, topic nikon THEN say not_really_no-at-nikon
    support: 22
    probability: 0.3549
    alternatives: {no_it_is_not_great_at_high_iso-at-nikon: 0.3502, now-at-nikon: 0.102, not_all_no-at-nikon: 0.0994, no_not_fully_manual_if_you_want-at-nikon: 0.0935}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer tell_me_about, topic nikon THEN say nikon_3-at-nikon
    support: 31
    probability: 0.3421
    alternatives: {one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon: 0.2982, sony_3-at-nikon: 0.282, not_all_no-at-nikon: 0.049, not_suitable_in_white-at-nikon: 0.0288}
    source: compiled
    evidence: [camera-shop-0-000028#12, camera-shop-0-000075#7, camera-shop-0-000191#4]
  - rule: IF customer can_it_do_long_exposure, topic nikon THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 40
    probability: 0.4637
    alternatives: {now-at-nikon: 0.2556, not_really_no-at-nikon: 0.1754, want_the_canon_it_is_able-at-sony: 0.0632, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.0421}
    source: compiled
    evidence: [camera-shop-0-000097#5, camera-shop-0-000818#5, camera-shop-0-000833#43]
  - rule: IF customer black_2, topic nikon THEN say available-at-nikon
    support: 29
    probability: 0.2292
    alternatives: {available_i_back-at-nikon: 0.1755, manual_in_black-at-nikon: 0.1592, available_fine-at-nikon: 0.1193, available_in_purple-at-nikon: 0.1165}
    source: compiled
    evidence: [camera-shop-0-000031#10, camera-shop-0-000334#9, camera-shop-0-000394#16]
  - rule: IF customer one_of_those_mirrorless_cameras, topic nikon THEN say not_really_no-at-nikon
    support: 17
    probability: 0.1862
    alternatives: {no_it_is_not_a_mirrorless_camera-at-nikon: 0.1245, not_all_no-at-nikon: 0.0593, no_it_is_not_great_at_high_iso-at-nikon: 0.0571, no_not_fully_manual_if_you_want-at-nikon: 0.0534}
    source: compiled
    evidence: [camera-shop-0-000022#12, camera-shop-0-000257#5, camera-shop-0-000283#8]
  - rule: IF customer weigh_a_lot, topic nikon THEN say not_really_no-at-nikon
    support: 16
    probability: 0.2169
    alternatives: {no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.1225, no_it_is_not_quite_heavy-at-nikon: 0.1208, light_2-at-nikon: 0.074, no_it_is_not_great_at_high_iso-at-nikon: 0.07}
    source: compiled
    evidence: [camera-shop-0-000105#42, camera-shop-0-000270#10, camera-shop-0-000288#10]
  - rule: IF customer how_autofocus_on_the_nikon, topic nikon THEN say equipped_with_many_autofocus_points-at-nikon
    support: 44
    probability: 0.4348
    alternatives: {many_autofocus_points-at-nikon: 0.3922, not_really_no-at-nikon: 0.0637, equipped_with_many_autofocus_points_sony-at-sony: 0.0598, no_it_is_not_great_at_high_iso-at-nikon: 0.0494}
    source: compiled
    evidence: [camera-shop-0-000000#4, camera-shop-0-000115#4, camera-shop-0-000118#3]
  - rule: IF customer what_colors_come, topic nikon THEN say available_in_lots_of_colors-at-nikon
    support: 28
    probability: 0.2065
    alternatives: {not_really_no-at-nikon: 0.123, available_in_purple-at-nikon: 0.0792, available_in_red-at-nikon: 0.0753, available-at-nikon: 0.0695}
    source: compiled
    evidence: [camera-shop-0-000293#5, camera-shop-0-000482#4, camera-shop-0-000870#7]
  - rule: IF customer alpha_2, topic nikon THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 25
    probability: 0.3336
    alternatives: {not_really_no-at-nikon: 0.2097, one_is_full_of_preset_modes-at-nikon: 0.2072, now-at-nikon: 0.0785, camera_is_all_in_red-at-nikon: 0.0753}
    source: compiled
    evidence: [camera-shop-0-000233#6]
  - rule: IF customer something_camera_instead, topic nikon THEN say want_the_nikon_it_is_available-at-nikon
    support: 28
    probability: 0.2789
    alternatives: {sony_it_is_available_in_white-at-sony: 0.2394, canon_is_the_one-at-canon: 0.2083, want_the_sony_it_is_fully_manual-at-sony: 0.0916, want_the_canon_it_is_on_the_expensive_side-at-canon: 0.0637}
    source: compiled
    evidence: [camera-shop-0-000077#19, camera-shop-0-000223#4, camera-shop-0-000245#11]
  - rule: IF customer come_in_silver_2, topic nikon THEN say available_silver-at-nikon
    support: 22
    probability: 0.3546
    alternatives: {available_in_pink-at-nikon: 0.1235, not_really_no-at-nikon: 0.1222, available_an_pink-at-nikon: 0.1089, available_in_lots_of_colors-at-nikon: 0.0802}
    source: compiled
    evidence: [camera-shop-0-000049#19, camera-shop-0-000556#7, camera-shop-0-000589#5]
  - rule: IF customer nikon_retouching, topic nikon THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 36
    probability: 0.5279
    alternatives: {camera_is_equipped_with_glamour_retouch_effects-at-nikon: 0.2645, not_really_no-at-nikon: 0.0772, now-at-nikon: 0.0706, manual_in_black-at-nikon: 0.0598}
    source: compiled
    evidence: [camera-shop-0-000056#7, camera-shop-0-000197#12, camera-shop-0-000199#4]
  - rule: IF customer full_frame_eos, topic nikon THEN say no_not_a_full_frame_camera-at-nikon
    support: 31
    probability: 0.4152
    alternatives: {not_really_no-at-nikon: 0.3233, not_all_no-at-nikon: 0.1024, no_not_fully_manual_if_you_want-at-nikon: 0.0904, no_it_is_not_great_at_high_iso-at-nikon: 0.0688}
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer tell_me_about_2, topic nikon THEN say nikon_3-at-nikon
    support: 28
    probability: 0.3425
    alternatives: {one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon: 0.2984, sony_3-at-nikon: 0.2822, not_all_no-at-nikon: 0.0488, not_suitable_in_white-at-nikon: 0.028}
    source: compiled
    evidence: [camera-shop-0-000238#16, camera-shop-0-000831#8, camera-shop-0-001362#2]
  - rule: IF customer art_filters_on_the_canon, topic nikon THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 29
    probability: 0.3683
    alternatives: {not_really_no-at-nikon: 0.2595, one_is_full_of_preset_modes-at-nikon: 0.1677, now-at-nikon: 0.0939, camera_is_all_in_red-at-nikon: 0.0684}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer something_dslr_instead, topic nikon THEN say want_the_nikon_it_is_available-at-nikon
    support: 18
    probability: 0.2748
    alternatives: {sony_it_is_available_in_white-at-sony: 0.2233, canon_is_the_one-at-canon: 0.2088, want_the_sony_it_is_fully_manual-at-sony: 0.093, want_the_canon_it_is_on_the_expensive_side-at-canon: 0.0634}
    source: compiled
    evidence: [camera-shop-0-000011#9, camera-shop-0-000086#12, camera-shop-0-000161#7]
  - rule: IF customer nikon, topic nikon THEN say quite_cheap-at-nikon
    support: 29
    probability: 0.4302
    alternatives: {quite_great-at-nikon: 0.2328, not_really_no-at-nikon: 0.1411, light_2-at-nikon: 0.1311, no_it_is_not_a_mirrorless_camera-at-nikon: 0.0648}
    source: compiled
    evidence: [camera-shop-0-000081#3, camera-shop-0-000136#3, camera-shop-0-000158#4]
  - rule: IF customer version_or_shoot_afternoon, topic nikon THEN say anything_else-at-nikon
    support: 5
    probability: 0.3912
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-nikon: 0.2077, what-at-nikon: 0.1846, not_really_no-at-nikon: 0.1447, no_it_is_not_great_at_high_iso-at-nikon: 0.0718}
    source: compiled
    evidence: [camera-shop-0-000075#8, camera-shop-0-000197#9, camera-shop-0-001829#5]
  - rule: IF customer black_3, topic nikon THEN say available-at-nikon
    support: 21
    probability: 0.1792
    alternatives: {available_i_back-at-nikon: 0.1316, manual_in_black-at-nikon: 0.1265, available_in_red-at-nikon: 0.1208, available_in_purple-at-nikon: 0.106}
    source: compiled
    evidence: [camera-shop-0-000225#15, camera-shop-0-000318#13, camera-shop-0-000318#15]
  - rule: IF customer thank_2, topic nikon THEN say quite_cheap-at-nikon
    support: 2
    probability: 0.2592
    alternatives: {coming-at-nikon: 0.0568, anything_else-at-nikon: 0.2354, sony_it_is_available_in_white-at-sony: 0.2258, not_really_no-at-nikon: 0.2228}
    source: compiled
    evidence: [camera-shop-0-001205#10, camera-shop-0-001813#11]
  - rule: IF customer sony, topic nikon THEN say quite_cheap-at-nikon
    support: 31
    probability: 0.4258
    alternatives: {quite_great-at-nikon: 0.2327, not_really_no-at-nikon: 0.1279, light_2-at-nikon: 0.1141, no_it_is_not_on_the_expensive_side-at-nikon: 0.0646}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_point_and_shoot, topic nikon THEN say point_and_shoot_camera-at-nikon
    support: 26
    probability: 0.4953
    alternatives: {camera_is_very_light-at-nikon: 0.2315, not_really_no-at-nikon: 0.1408, equipped_with_many_autofocus_points-at-nikon: 0.0698, many_autofocus_points-at-nikon: 0.0626}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer sony_2, topic nikon THEN say light_2-at-nikon
    support: 23
    probability: 0.4561
    alternatives: {not_really_no-at-nikon: 0.2046, quite_cheap-at-nikon: 0.1484, no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.1091, not_all_no-at-nikon: 0.0817}
    source: compiled
    evidence: [camera-shop-0-000000#7, camera-shop-0-000054#4, camera-shop-0-000081#7]
  - rule: IF customer bulb_mode, topic nikon THEN say not_really_no-at-nikon
    support: 10
    probability: 0.2148
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.1426, now-at-nikon: 0.0821, one_is_full_of_preset_modes-at-nikon: 0.0766, no_it_is_not_great_at_high_iso-at-nikon: 0.0711}
    source: compiled
    evidence: [camera-shop-0-000086#26, camera-shop-0-000236#14, camera-shop-0-000402#7]
  - rule: IF customer more_available, topic nikon THEN say want_the_nikon_it_is_available-at-nikon
    support: 26
    probability: 0.2877
    alternatives: {sony_it_is_available_in_white-at-sony: 0.232, canon_is_the_one-at-canon: 0.2132, want_the_sony_it_is_fully_manual-at-sony: 0.0942, want_the_canon_it_is_on_the_expensive_side-at-canon: 0.0644}
    source: compiled
    evidence: [camera-shop-0-000007#17, camera-shop-0-000049#15, camera-shop-0-000067#8]
  - rule: IF customer heavy_is_the_nikon, topic nikon THEN say light_2-at-nikon
    support: 25
    probability: 0.4644
    alternatives: {not_really_no-at-nikon: 0.2046, quite_cheap-at-nikon: 0.141, no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.1093, not_all_no-at-nikon: 0.0807}
    source: compiled
    evidence: [camera-shop-0-000005#12, camera-shop-0-000117#5, camera-shop-0-000147#9]
  - rule: IF customer how_autofocus_sony, topic nikon THEN say equipped_with_many_autofocus_points-at-nikon
    support: 27
    probability: 0.436
    alternatives: {many_autofocus_points-at-nikon: 0.3933, not_really_no-at-nikon: 0.0612, equipped_with_many_autofocus_points_sony-at-sony: 0.0599, no_it_is_not_great_at_high_iso-at-nikon: 0.0496}
    source: compiled
    evidence: [camera-shop-0-000040#7, camera-shop-0-000047#3, camera-shop-0-000108#10]
  - rule: IF customer camera_mirrorless, topic nikon THEN say not_really_no-at-nikon
    support: 5
    probability: 0.1132
    alternatives: {no_it_is_not_a_mirrorless_camera-at-nikon: 0.0582, no_it_is_not_great_at_high_iso-at-nikon: 0.0381, not_all_no-at-nikon: 0.0354, now-at-nikon: 0.035}
    source: compiled
    evidence: [camera-shop-0-000038#5, camera-shop-0-000082#8, camera-shop-0-000232#11]
  - rule: IF customer much, topic nikon THEN say coming-at-nikon
    support: 18
    probability: 0.3575
    alternatives: {coming-at-sony: 0.0702, full_frame_camera-at-nikon: 0.0659, what-at-nikon: 0.3006, anything_else-at-nikon: 0.2058}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000160#12, camera-shop-0-000166#12]
  - rule: IF customer bulb, topic nikon THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 18
    probability: 0.317
    alternatives: {not_really_no-at-nikon: 0.3113, now-at-nikon: 0.1425, equipped_with_glamour_retouch_effects-at-nikon: 0.1273, one_is_full_of_preset_modes-at-nikon: 0.1018}
    source: compiled
    evidence: [camera-shop-0-000630#8, camera-shop-0-000774#10]
  - rule: IF customer canon, topic nikon THEN say not_really_no-at-nikon
    support: 4
    probability: 0.2454
    alternatives: {no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.2301, no_it_is_not_quite_heavy-at-nikon: 0.2294, light_2-at-nikon: 0.1834, not_all_no-at-nikon: 0.0826}
    source: compiled
    evidence: [camera-shop-0-000103#6, camera-shop-0-001020#4, camera-shop-0-001100#8]
  - rule: IF customer can_that_one_do_long_exposure, topic nikon THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 20
    probability: 0.4559
    alternatives: {now-at-nikon: 0.254, not_really_no-at-nikon: 0.185, want_the_canon_it_is_able-at-sony: 0.0616, no_not_fully_manual_if_you_want-at-nikon: 0.0434}
    source: compiled
    evidence: [camera-shop-0-000054#6, camera-shop-0-000371#23, camera-shop-0-001206#5]
  - rule: IF customer dslr, topic nikon THEN say no_it_is_not_a_dslr-at-nikon
    support: 17
    probability: 0.3591
    alternatives: {not_really_no-at-nikon: 0.3384, no_it_is_not_great_at_high_iso-at-nikon: 0.1158, point_and_shoot_camera-at-nikon: 0.0957, no_it_is_not_a_mirrorless_camera-at-nikon: 0.091}
    source: compiled
    evidence: [camera-shop-0-000254#13, camera-shop-0-000907#9, camera-shop-0-001823#5]
  - rule: IF customer come_in_silver_3, topic nikon THEN say available_silver-at-nikon
    support: 20
    probability: 0.4864
    alternatives: {available_in_pink-at-nikon: 0.1432, available_an_pink-at-nikon: 0.1395, available_fine-at-nikon: 0.1022, not_really_no-at-nikon: 0.1287}
    source: compiled
    evidence: [camera-shop-0-000005#13, camera-shop-0-000159#4, camera-shop-0-000185#8]
  - rule: IF customer can_the_canon_eos_do_beauty_retouching, topic nikon THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 16
    probability: 0.3988
    alternatives: {camera_is_equipped_with_glamour_retouch_effects-at-nikon: 0.1982, not_really_no-at-nikon: 0.1328, now-at-nikon: 0.0765, manual_in_black-at-nikon: 0.062}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer modes_on_the_eos, topic nikon THEN say one_is_full_of_preset_modes-at-nikon
    support: 17
    probability: 0.4708
    alternatives: {not_really_no-at-nikon: 0.1689, camera_is_all_in_red-at-nikon: 0.1544, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1367, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.0692}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer canon_a_dslr, topic nikon THEN say no_it_is_not_a_dslr-at-nikon
    support: 21
    probability: 0.4917
    alternatives: {not_really_no-at-nikon: 0.2737, no_it_is_not_a_mirrorless_camera-at-nikon: 0.0867, not_all_no-at-nikon: 0.0766, quite_cheap-at-nikon: 0.0713}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer weigh_a_lot_2, topic nikon THEN say not_really_no-at-nikon
    support: 7
    probability: 0.2124
    alternatives: {no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.115, no_it_is_not_quite_heavy-at-nikon: 0.1067, light_2-at-nikon: 0.0944, no_it_is_not_great_at_high_iso-at-nikon: 0.0718}
    source: compiled
    evidence: [camera-shop-0-001609#8]
  - rule: IF customer sony_full_manual_control, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 22
    probability: 0.462
    alternatives: {not_really_no-at-nikon: 0.3145, now-at-nikon: 0.0875, no_not_a_full_frame_camera-at-nikon: 0.075, no_it_is_not_great_at_high_iso-at-nikon: 0.061}
    source: compiled
    evidence: [camera-shop-0-001194#5]
  - rule: IF customer much_2, topic nikon THEN say anything_else-at-nikon
    support: 7
    probability: 0.4454
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-nikon: 0.2365, what-at-nikon: 0.1936, quite_cheap-at-nikon: 0.0667, not_really_no-at-nikon: 0.0375}
    source: compiled
    evidence: [camera-shop-0-000007#25, camera-shop-0-000236#11, camera-shop-0-000929#4]
  - rule: IF customer come_in_different_colors_2, topic nikon THEN say available_in_lots_of_colors-at-nikon
    support: 14
    probability: 0.1264
    alternatives: {not_really_no-at-nikon: 0.0858, available_in_purple-at-nikon: 0.0544, available-at-nikon: 0.0527, available_in_red-at-nikon: 0.0508}
    source: compiled
    evidence: [camera-shop-0-000524#4, camera-shop-0-000658#16, camera-shop-0-001869#5]
  - rule: IF customer thank_3, topic nikon THEN say coming-at-nikon
    support: 13
    probability: 0.3465
    alternatives: {coming-at-sony: 0.0689, full_frame_camera-at-nikon: 0.0633, what-at-nikon: 0.3062, anything_else-at-nikon: 0.2151}
    source: compiled
    evidence: [camera-shop-0-000031#12, camera-shop-0-000057#10, camera-shop-0-000119#13]
  - rule: IF customer subject, topic nikon THEN say anything_else-at-nikon
    support: 2
    probability: 0.1895
    alternatives: {what-at-nikon: 0.1047, what_kind_of_photos_do_you_like_to_take-at-nikon: 0.1003, nikon_3-at-nikon: 0.0811, not_really_no-at-nikon: 0.0752}
    source: compiled
    evidence: [camera-shop-0-000160#6, camera-shop-0-000176#4, camera-shop-0-001491#19]
  - rule: IF customer what_but_nikon, topic nikon THEN say nikon_3-at-nikon
    support: 2
    probability: 0.2652
    alternatives: {one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon: 0.2327, sony_3-at-nikon: 0.221, not_really_no-at-nikon: 0.1425, anything_else-at-nikon: 0.1305}
    source: compiled
    evidence: [camera-shop-0-000225#18, camera-shop-0-000394#14, camera-shop-0-001493#5]
  - rule: IF customer nikon_come_in_red, topic nikon THEN say available_in_red-at-nikon
    support: 16
    probability: 0.2154
    alternatives: {available-at-nikon: 0.1429, available_in_purple-at-nikon: 0.116, manual_in_black-at-nikon: 0.1055, available_i_back-at-nikon: 0.086}
    source: compiled
    evidence: [camera-shop-0-000042#6, camera-shop-0-000114#4, camera-shop-0-000176#3]
  - rule: IF customer can_i_get_this_nikon, topic nikon THEN say available-at-nikon
    support: 14
    probability: 0.2407
    alternatives: {available_i_back-at-nikon: 0.1912, manual_in_black-at-nikon: 0.1647, available_fine-at-nikon: 0.1225, available_in_purple-at-nikon: 0.1165}
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer sony_mirrorless, topic nikon THEN say no_it_is_not_a_mirrorless_camera-at-nikon
    support: 18
    probability: 0.4511
    alternatives: {not_really_no-at-nikon: 0.2673, not_all_no-at-nikon: 0.1236, quite_cheap-at-nikon: 0.0805, light_2-at-nikon: 0.0775}
    source: compiled
    evidence: [camera-shop-0-000044#6, camera-shop-0-000190#12, camera-shop-0-000221#17]
  - rule: IF customer sony_come_in_pink, topic nikon THEN say available_in_pink-at-nikon
    support: 15
    probability: 0.484
    alternatives: {available_silver-at-nikon: 0.1586, available_an_pink-at-nikon: 0.1367, available_in_purple-at-nikon: 0.1262, available_in_red-at-nikon: 0.0945}
    source: compiled
    evidence: [camera-shop-0-000566#3, camera-shop-0-000567#6, camera-shop-0-000742#7]
  - rule: IF customer nikon_come_colors, topic nikon THEN say available_in_lots_of_colors-at-nikon
    support: 18
    probability: 0.5243
    alternatives: {available_in_purple-at-nikon: 0.1362, available_an_pink-at-nikon: 0.1009, available_in_red-at-nikon: 0.1244, available-at-nikon: 0.1142}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer want_to_buy_the_eos, topic nikon THEN say counter-at-canon
    support: 10
    probability: 0.6463
    alternatives: {counter-at-nikon: 0.1939, not_really_no-at-nikon: 0.059, nikon_3-at-nikon: 0.0535, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon: 0.0473}
    source: compiled
    evidence: [camera-shop-0-000085#3, camera-shop-0-000115#11, camera-shop-0-000269#7]
  - rule: IF customer art_filters_on_that_one, topic nikon THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 14
    probability: 0.2766
    alternatives: {not_really_no-at-nikon: 0.2725, one_is_full_of_preset_modes-at-nikon: 0.1421, now-at-nikon: 0.0951, no_it_is_not_great_at_high_iso-at-nikon: 0.0788}
    source: compiled
    evidence: [camera-shop-0-000492#5, camera-shop-0-000803#10, camera-shop-0-000870#3]
  - rule: IF customer thank_i_ll_buy, topic nikon THEN say counter-at-canon
    support: 4
    probability: 0.3096
    alternatives: {counter-at-sony: 0.3096, counter-at-nikon: 0.2322, point_and_shoot_camera-at-nikon: 0.0867, not_really_no-at-nikon: 0.0618}
    source: compiled
    evidence: [camera-shop-0-001748#6]
  - rule: IF customer sony_points_and_shoot, topic nikon THEN say point_and_shoot_camera-at-nikon
    support: 13
    probability: 0.5349
    alternatives: {camera_is_very_light-at-nikon: 0.2517, not_really_no-at-nikon: 0.1215, available_in_purple-at-nikon: 0.049, no_it_is_not_a_dslr-at-nikon: 0.0428}
    source: compiled
    evidence: [camera-shop-0-001557#6]
  - rule: IF customer most_right_see_out, topic nikon THEN say nikon_3-at-nikon
    support: 2
    probability: 0.1108
    alternatives: {not_really_no-at-nikon: 0.1095, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon: 0.0974, sony_3-at-nikon: 0.0932, no_it_is_not_able_to_do_long_exposures-at-nikon: 0.05}
    source: compiled
    evidence: [camera-shop-0-000324#3, camera-shop-0-000767#3, camera-shop-0-001437#4]
  - rule: IF customer mode_one_fine, topic nikon THEN say how_can_i_help-at-middle
    support: 2
    probability: 0.4206
    alternatives: {not_suitable_in_white-at-nikon: 0.4206, anything_else-at-nikon: 0.0714, not_really_no-at-nikon: 0.0478, what-at-nikon: 0.0395}
    source: compiled
    evidence: [camera-shop-0-000052#11, camera-shop-0-000260#10, camera-shop-0-000674#17]
  - rule: IF customer coolpix_a_dslr, topic nikon THEN say no_it_is_not_a_dslr-at-nikon
    support: 14
    probability: 0.3841
    alternatives: {not_really_no-at-nikon: 0.3405, no_it_is_not_great_at_high_iso-at-nikon: 0.0963, no_it_is_not_a_mirrorless_camera-at-nikon: 0.0915, now-at-nikon: 0.0875}
    source: compiled
    evidence: [camera-shop-0-000057#8, camera-shop-0-000425#6, camera-shop-0-000489#7]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want, topic nikon THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 16
    probability: 0.3224
    alternatives: {want_the_nikon_it_is_available-at-nikon: 0.2321, canon_is_the_one-at-canon: 0.1962, sony_it_is_available_in_white-at-sony: 0.1827, want_the_canon_it_is_on_the_expensive_side-at-canon: 0.0666}
    source: compiled
    evidence: [camera-shop-0-000007#27, camera-shop-0-000394#17, camera-shop-0-000579#6]
  - rule: IF customer able_to_do_long_exposures, topic nikon THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 5
    probability: 0.2156
    alternatives: {want_the_nikon_it_is_available-at-nikon: 0.1479, now-at-nikon: 0.1315, want_the_canon_it_is_able-at-sony: 0.1306, sony_it_is_available_in_white-at-sony: 0.1258}
    source: compiled
    evidence: [camera-shop-0-000004#6, camera-shop-0-000147#7, camera-shop-0-000690#15]
  - rule: IF customer white_version, topic nikon THEN say no_not_available_in_white-at-nikon
    support: 8
    probability: 0.2385
    alternatives: {not_really_no-at-nikon: 0.175, one_nice_thing_is_that_it_is_available_in_black-at-nikon: 0.1252, available_silver-at-nikon: 0.0813, available_in_pink-at-nikon: 0.0677}
    source: compiled
    evidence: [camera-shop-0-000076#8, camera-shop-0-001503#6, camera-shop-0-001893#4]
  - rule: IF customer one_that_is_more_quite, topic nikon THEN say want_the_nikon_it_is_available-at-nikon
    support: 9
    probability: 0.27
    alternatives: {canon_is_the_one-at-canon: 0.2267, sony_it_is_available_in_white-at-sony: 0.2175, want_the_sony_it_is_fully_manual-at-sony: 0.1003, want_the_canon_it_is_on_the_expensive_side-at-canon: 0.0661}
    source: compiled
    evidence: [camera-shop-0-000094#8, camera-shop-0-000184#8, camera-shop-0-000280#6]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic nikon THEN say no_it_is_not_a_mirrorless_camera-at-nikon
    support: 7
    probability: 0.2673
    alternatives: {not_really_no-at-nikon: 0.2594, quite_cheap-at-nikon: 0.1281, not_all_no-at-nikon: 0.0982, light_2-at-nikon: 0.0919}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer points, topic nikon THEN say how_can_i_help-at-middle
    support: 7
    probability: 0.6108
    alternatives: {thanks_2-at-sony: 0.1745, equipped_with_many_autofocus_points-at-nikon: 0.0798, many_autofocus_points-at-nikon: 0.072, no_it_is_not_able_to_do_long_exposures-at-nikon: 0.0628}
    source: compiled
    evidence: [camera-shop-0-000604#8, camera-shop-0-001634#4]
  - rule: IF customer what_colors_does_this_canon_come, topic nikon THEN say available_in_lots_of_colors-at-nikon
    support: 10
    probability: 0.2325
    alternatives: {not_really_no-at-nikon: 0.1043, available_in_purple-at-nikon: 0.0787, available_in_red-at-nikon: 0.0735, available_silver-at-nikon: 0.0709}
    source: compiled
    evidence: [camera-shop-0-000094#13, camera-shop-0-000192#8, camera-shop-0-000556#20]
  - rule: IF customer sony_come, topic nikon THEN say no_not_available_in_white-at-nikon
    support: 9
    probability: 0.4257
    alternatives: {one_nice_thing_is_that_it_is_available_in_black-at-nikon: 0.215, not_really_no-at-nikon: 0.1385, available_silver-at-nikon: 0.1201, available_fine-at-nikon: 0.0866}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000082#6, camera-shop-0-000088#8]
  - rule: IF customer can_i_control_everything_manually_on_the_nikon, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 10
    probability: 0.3616
    alternatives: {not_really_no-at-nikon: 0.3494, now-at-nikon: 0.1148, no_it_is_not_great_at_high_iso-at-nikon: 0.0879, no_not_a_full_frame_camera-at-nikon: 0.0863}
    source: compiled
    evidence: [camera-shop-0-000464#3, camera-shop-0-000504#5, camera-shop-0-000539#7]
  - rule: IF customer something_equipped_with_many_autofocus_points, topic nikon THEN say equipped_with_many_autofocus_points_sony-at-sony
    support: 7
    probability: 0.3152
    alternatives: {want_the_nikon_it_is_available-at-nikon: 0.2263, sony_it_is_available_in_white-at-sony: 0.1916, canon_is_the_one-at-canon: 0.1772, want_the_sony_it_is_fully_manual-at-sony: 0.0896}
    source: compiled
    evidence: [camera-shop-0-001183#3, camera-shop-0-001190#5, camera-shop-0-001257#12]
  - rule: IF customer something_fully_manual_if_you_want_instead, topic nikon THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 8
    probability: 0.3077
    alternatives: {want_the_nikon_it_is_available-at-nikon: 0.2367, canon_is_the_one-at-canon: 0.1991, sony_it_is_available_in_white-at-sony: 0.1875, want_the_canon_it_is_on_the_expensive_side-at-canon: 0.0675}
    source: compiled
    evidence: [camera-shop-0-000455#5, camera-shop-0-000588#4, camera-shop-0-001386#16]
  - rule: IF customer purple, topic nikon THEN say available_in_purple-at-nikon
    support: 10
    probability: 0.2
    alternatives: {available-at-nikon: 0.1458, manual_in_black-at-nikon: 0.1227, available_in_red-at-nikon: 0.1202, available_fine-at-nikon: 0.1029}
    source: compiled
    evidence: [camera-shop-0-000007#41, camera-shop-0-000026#13, camera-shop-0-000112#3]
  - rule: IF customer one_that_is_more_equipped, topic nikon THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 2
    probability: 0.1911
    alternatives: {want_the_nikon_it_is_available-at-nikon: 0.1557, sony_it_is_available_in_white-at-sony: 0.1273, canon_is_the_one-at-canon: 0.1235, camera_is_equipped_with_glamour_retouch_effects-at-nikon: 0.0932}
    source: compiled
    evidence: [camera-shop-0-000283#10, camera-shop-0-000354#4, camera-shop-0-000507#4]
  - rule: IF customer um, topic nikon THEN say not_really_no-at-nikon
    support: 2
    probability: 0.1185
    alternatives: {light_2-at-nikon: 0.1147, quite_cheap-at-nikon: 0.0733, no_it_is_not_great_at_high_iso-at-nikon: 0.0439, no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.0419}
    source: compiled
    evidence: [camera-shop-0-000774#14, camera-shop-0-001084#8]
  - rule: IF customer something_full_of_preset_modes_instead, topic nikon THEN say sony_full_modes-at-sony
    support: 4
    probability: 0.3627
    alternatives: {one_that_is_full_of_preset_modes-at-nikon: 0.272, one_that_is_full_of_preset_modes-at-sony: 0.1814, want_the_nikon_it_is_available-at-nikon: 0.0995, sony_it_is_available_in_white-at-sony: 0.0844}
    source: compiled
    evidence: [camera-shop-0-001387#5]
  - rule: IF customer something_great_at_high_iso_instead, topic nikon THEN say no_it_is_not_great_at_high_iso-at-nikon
    support: 3
    probability: 0.3366
    alternatives: {not_really_no-at-nikon: 0.2397, canon_is_the_one_that_is_great_at_high_iso-at-canon: 0.2102, want_the_nikon_it_is_available-at-nikon: 0.1115, sony_it_is_available_in_white-at-sony: 0.102}
    source: compiled
    evidence: [camera-shop-0-000703#21, camera-shop-0-001424#10]
  - rule: IF customer nikon_have_artistic_modes, topic nikon THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 8
    probability: 0.3435
    alternatives: {not_really_no-at-nikon: 0.3057, one_is_full_of_preset_modes-at-nikon: 0.1391, now-at-nikon: 0.1072, no_not_fully_manual_if_you_want-at-nikon: 0.0862}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer nikon_2, topic nikon THEN say not_really_no-at-nikon
    support: 2
    probability: 0.2389
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.1866, no_unfortunately_this_one_is_not-at-nikon: 0.1594, no_it_is_not_a_mirrorless_camera-at-nikon: 0.1101, quite_cheap-at-nikon: 0.0771}
    source: compiled
    evidence: [camera-shop-0-000040#4, camera-shop-0-000440#3, camera-shop-0-000663#5]
  - rule: IF customer tell_he_about, topic nikon THEN say nikon_3-at-nikon
    support: 10
    probability: 0.3397
    alternatives: {one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon: 0.296, sony_3-at-nikon: 0.2798, not_all_no-at-nikon: 0.0472, anything_else-at-nikon: 0.0373}
    source: compiled
    evidence: [camera-shop-0-000595#3, camera-shop-0-000848#10, camera-shop-0-001740#2]
  - rule: IF customer one_expensive_side, topic nikon THEN say expensive_side-at-canon
    support: 5
    probability: 0.413
    alternatives: {want_the_canon_it_is_on_the_expensive_side-at-canon: 0.413, want_the_nikon_it_is_available-at-nikon: 0.0655, not_really_no-at-nikon: 0.0546, sony_it_is_available_in_white-at-sony: 0.054}
    source: compiled
    evidence: [camera-shop-0-000088#21, camera-shop-0-000862#10, camera-shop-0-001648#12]
  - rule: IF customer nikon_mirrorless, topic nikon THEN say not_really_no-at-nikon
    support: 5
    probability: 0.2423
    alternatives: {no_it_is_not_a_mirrorless_camera-at-nikon: 0.1927, not_all_no-at-nikon: 0.0799, no_it_is_not_great_at_high_iso-at-nikon: 0.0741, no_not_fully_manual_if_you_want-at-nikon: 0.0705}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer can_i_control_nothing_manually, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 3
    probability: 0.4067
    alternatives: {not_really_no-at-nikon: 0.3173, no_it_is_not_a_dslr-at-nikon: 0.1164, now-at-nikon: 0.0865, no_not_a_full_frame_camera-at-nikon: 0.073}
    source: compiled
    evidence: [camera-shop-0-000077#10, camera-shop-0-000221#11, camera-shop-0-001089#1]
  - rule: IF customer camera_heavy, topic nikon THEN say not_really_no-at-nikon
    support: 2
    probability: 0.1737
    alternatives: {light_2-at-nikon: 0.126, point_and_shoot_camera-at-nikon: 0.1095, no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.1012, no_it_is_not_quite_heavy-at-nikon: 0.0871}
    source: compiled
    evidence: [camera-shop-0-001323#11, camera-shop-0-001531#22]
  - rule: IF customer heavy, topic nikon THEN say not_really_no-at-nikon
    support: 2
    probability: 0.2851
    alternatives: {no_it_is_not_quite_heavy-at-nikon: 0.2355, no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.2319, light_2-at-nikon: 0.1433, no_it_is_not_great_at_high_iso-at-nikon: 0.083}
    source: compiled
    evidence: [camera-shop-0-000170#7, camera-shop-0-000746#17, camera-shop-0-001008#5]
  - rule: IF customer how_heavy_is_the_canon, topic nikon THEN say light_2-at-nikon
    support: 6
    probability: 0.3159
    alternatives: {not_really_no-at-nikon: 0.2138, quite_cheap-at-nikon: 0.1248, no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.09, equipped_with_many_autofocus_points-at-nikon: 0.0896}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer canon_have_bulb, topic nikon THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 9
    probability: 0.4241
    alternatives: {not_really_no-at-nikon: 0.2293, now-at-nikon: 0.1294, one_is_full_of_preset_modes-at-nikon: 0.1184, no_it_is_not_able_to_do_long_exposures-at-nikon: 0.0987}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer nikon_bulb, topic nikon THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.3191
    alternatives: {not_really_no-at-nikon: 0.3061, now-at-nikon: 0.1451, no_it_is_not_able_to_do_long_exposures-at-nikon: 0.1078, one_is_full_of_preset_modes-at-nikon: 0.1182}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer one_a_proper_dslr_camera, topic nikon THEN say not_really_no-at-nikon
    support: 3
    probability: 0.152
    alternatives: {no_it_is_not_a_dslr-at-nikon: 0.1038, no_it_is_not_great_at_high_iso-at-nikon: 0.0509, now-at-nikon: 0.0445, point_and_shoot_camera-at-nikon: 0.0445}
    source: compiled
    evidence: [camera-shop-0-000407#4, camera-shop-0-000485#12, camera-shop-0-000722#6]
  - rule: IF customer thank_which, topic nikon THEN say coming-at-nikon
    support: 7
    probability: 0.3527
    alternatives: {coming-at-sony: 0.0697, full_frame_camera-at-nikon: 0.0639, what-at-nikon: 0.3079, anything_else-at-nikon: 0.2058}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer can_long_exposure_2, topic nikon THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 7
    probability: 0.3065
    alternatives: {not_really_no-at-nikon: 0.2686, now-at-nikon: 0.2027, no_not_fully_manual_if_you_want-at-nikon: 0.0811, no_it_is_not_great_at_high_iso-at-nikon: 0.077}
    source: compiled
    evidence: [camera-shop-0-000059#7, camera-shop-0-000448#11, camera-shop-0-000652#3]
  - rule: IF customer thank_about, topic nikon THEN say thanks_2-at-sony
    support: 2
    probability: 0.3841
    alternatives: {time-at-nikon: 0.3841, nikon_3-at-nikon: 0.0858, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon: 0.0749, sony_3-at-nikon: 0.0711}
    source: compiled
    evidence: [camera-shop-0-000070#8, camera-shop-0-000303#9, camera-shop-0-000414#15]
  - rule: IF customer one_that_is_more_full_modes, topic nikon THEN say sony_full_modes-at-sony
    support: 6
    probability: 0.6731
    alternatives: {want_the_nikon_it_is_available-at-nikon: 0.1082, sony_it_is_available_in_white-at-sony: 0.0893, canon_is_the_one-at-canon: 0.0863, want_the_sony_it_is_fully_manual-at-sony: 0.0431}
    source: compiled
    evidence: [camera-shop-0-000194#12, camera-shop-0-000448#10, camera-shop-0-000581#18]
  - rule: IF customer camera_expensive, topic nikon THEN say expensive_side-at-canon
    support: 6
    probability: 0.7881
    alternatives: {not_really_no-at-nikon: 0.071, no_it_is_not_on_the_expensive_side-at-nikon: 0.0622, no_unfortunately_this_one_is_not-at-nikon: 0.0524, quite_cheap-at-nikon: 0.0263}
    source: compiled
    evidence: [camera-shop-0-000061#5, camera-shop-0-000331#25, camera-shop-0-000404#17]
  - rule: IF customer sony_have_a_full_frame_sensor, topic nikon THEN say not_really_no-at-nikon
    support: 3
    probability: 0.3528
    alternatives: {no_not_a_full_frame_camera-at-nikon: 0.3485, not_all_no-at-nikon: 0.1053, no_it_is_not_great_at_high_iso-at-nikon: 0.0986, no_not_fully_manual_if_you_want-at-nikon: 0.0947}
    source: compiled
    evidence: [camera-shop-0-000428#5, camera-shop-0-000546#3, camera-shop-0-000712#11]
  - rule: IF customer eos_cheap, topic nikon THEN say quite_cheap-at-nikon
    support: 5
    probability: 0.442
    alternatives: {quite_great-at-nikon: 0.2372, not_really_no-at-nikon: 0.1364, light_2-at-nikon: 0.1189, no_it_is_not_on_the_expensive_side-at-nikon: 0.0656}
    source: compiled
    evidence: [camera-shop-0-000025#11, camera-shop-0-000429#4, camera-shop-0-000682#8]
  - rule: IF customer can_it_do_bulb_exposures, topic nikon THEN say not_really_no-at-nikon
    support: 3
    probability: 0.3638
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.2617, now-at-nikon: 0.142, no_it_is_not_great_at_high_iso-at-nikon: 0.1193, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1109}
    source: compiled
    evidence: [camera-shop-0-000241#2, camera-shop-0-001671#9, camera-shop-0-001945#6]
  - rule: IF customer nikon_coolpix_come_in_pink, topic nikon THEN say available_in_pink-at-nikon
    support: 8
    probability: 0.5259
    alternatives: {available_silver-at-nikon: 0.165, available_an_pink-at-nikon: 0.1457, available_in_lots_of_colors-at-nikon: 0.0848, no_not_available_in_white-at-nikon: 0.0786}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer you, topic nikon THEN say anything_else-at-nikon
    support: 2
    probability: 0.5026
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-nikon: 0.2654, what-at-nikon: 0.2093, coming-at-nikon: 0.0113, let-at-nikon: 0.0095}
    source: compiled
    evidence: [camera-shop-0-001118#8, camera-shop-0-001818#6]
  - rule: IF customer how_is_the_iso_on_this_sony, topic nikon THEN say no_it_is_not_great_at_high_iso-at-nikon
    support: 5
    probability: 0.4461
    alternatives: {not_really_no-at-nikon: 0.3082, not_all_no-at-nikon: 0.093, now-at-nikon: 0.0814, equipped_with_many_autofocus_points-at-nikon: 0.0713}
    source: compiled
    evidence: [camera-shop-0-000448#14]
  - rule: IF customer canon_eos_pricey, topic nikon THEN say no_it_is_not_on_the_expensive_side-at-nikon
    support: 6
    probability: 0.2923
    alternatives: {not_really_no-at-nikon: 0.2521, no_unfortunately_this_one_is_not-at-nikon: 0.2455, quite_cheap-at-nikon: 0.1079, light_2-at-nikon: 0.1021}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000105#21, camera-shop-0-000750#5]
  - rule: IF customer something_quite_cheap_instead, topic nikon THEN say want_quite_cheap-at-nikon
    support: 3
    probability: 0.4194
    alternatives: {want_quite_cheap-at-sony: 0.2796, want_the_nikon_it_is_available-at-nikon: 0.1129, canon_is_the_one-at-canon: 0.0959, sony_it_is_available_in_white-at-sony: 0.0923}
    source: compiled
    evidence: [camera-shop-0-000445#17, camera-shop-0-000675#15, camera-shop-0-001424#7]
  - rule: IF customer white_version_of_the_nikon, topic nikon THEN say no_not_available_in_white-at-nikon
    support: 6
    probability: 0.3816
    alternatives: {not_really_no-at-nikon: 0.2259, one_nice_thing_is_that_it_is_available_in_black-at-nikon: 0.1867, available_silver-at-nikon: 0.1021, sony_it_is_available_in_white-at-sony: 0.0807}
    source: compiled
    evidence: [camera-shop-0-000369#7, camera-shop-0-000651#5, camera-shop-0-000722#8]
  - rule: IF customer say_, topic nikon THEN say anything_else-at-nikon
    support: 3
    probability: 0.2756
    alternatives: {nikon_3-at-nikon: 0.1641, what_kind_of_photos_do_you_like_to_take-at-nikon: 0.146, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon: 0.1439, sony_3-at-nikon: 0.1352}
    source: compiled
    evidence: [camera-shop-0-000257#6, camera-shop-0-000783#9]
  - rule: IF customer night_iso, topic nikon THEN say no_it_is_not_great_at_high_iso-at-nikon
    support: 3
    probability: 0.259
    alternatives: {anything_else-at-nikon: 0.1869, not_really_no-at-nikon: 0.1831, what-at-nikon: 0.1055, what_kind_of_photos_do_you_like_to_take-at-nikon: 0.0987}
    source: compiled
    evidence: [camera-shop-0-000905#3, camera-shop-0-001513#13]
  - rule: IF customer one_that_is_more_equipped_autofocus_points, topic nikon THEN say equipped_with_many_autofocus_points-at-nikon
    support: 2
    probability: 0.2598
    alternatives: {equipped_with_many_autofocus_points_sony-at-sony: 0.2527, many_autofocus_points-at-nikon: 0.2355, want_the_nikon_it_is_available-at-nikon: 0.1192, sony_it_is_available_in_white-at-sony: 0.1027}
    source: compiled
    evidence: [camera-shop-0-000411#13, camera-shop-0-000416#7, camera-shop-0-000630#11]
  - rule: IF customer camera_come_in_red, topic nikon THEN say available_in_red-at-nikon
    support: 3
    probability: 0.2159
    alternatives: {available-at-nikon: 0.1382, available_in_purple-at-nikon: 0.1174, manual_in_black-at-nikon: 0.1045, not_really_no-at-nikon: 0.1044}
    source: compiled
    evidence: [camera-shop-0-000038#8, camera-shop-0-000674#8, camera-shop-0-000995#12]
  - rule: IF customer thanks, topic nikon THEN say thanks_2-at-sony
    support: 3
    probability: 0.2044
    alternatives: {coming-at-nikon: 0.093, what-at-nikon: 0.0902, nikon_3-at-nikon: 0.0901, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon: 0.079}
    source: compiled
    evidence: [camera-shop-0-000522#4, camera-shop-0-000580#15, camera-shop-0-000829#9]
  - rule: IF customer i, topic nikon THEN say anything_else-at-nikon
    support: 4
    probability: 0.5065
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-nikon: 0.2692, what-at-nikon: 0.2053, let-at-nikon: 0.0096, not_really_no-at-nikon: 0.0093}
    source: compiled
    evidence: [camera-shop-0-000061#4, camera-shop-0-000248#3, camera-shop-0-000618#16]
  - rule: IF customer i_2, topic nikon THEN say anything_else-at-nikon
    support: 3
    probability: 0.4356
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-nikon: 0.23, what-at-nikon: 0.2003, no_it_is_not_able_to_do_long_exposures-at-nikon: 0.0766, now-at-nikon: 0.0472}
    source: compiled
    evidence: [camera-shop-0-000526#13, camera-shop-0-001324#21, camera-shop-0-001491#7]
  - rule: IF customer point_any_shoot, topic nikon THEN say point_and_shoot_camera-at-nikon
    support: 3
    probability: 0.6098
    alternatives: {camera_is_very_light-at-nikon: 0.2846, not_really_no-at-nikon: 0.0494, equipped_with_many_autofocus_points-at-nikon: 0.0281, quite_cheap-at-nikon: 0.028}
    source: compiled
    evidence: [camera-shop-0-000816#11, camera-shop-0-001520#20, camera-shop-0-001534#4]
  - rule: IF customer one_come_in_fine, topic nikon THEN say available_in_pink-at-nikon
    support: 2
    probability: 0.1263
    alternatives: {available-at-nikon: 0.1149, available_in_purple-at-nikon: 0.0987, manual_in_black-at-nikon: 0.0889, available_i_back-at-nikon: 0.078}
    source: compiled
    evidence: [camera-shop-0-001426#4, camera-shop-0-001584#13, camera-shop-0-001764#6]
  - rule: IF customer one_come_in_purple, topic nikon THEN say available_in_purple-at-nikon
    support: 4
    probability: 0.146
    alternatives: {available-at-nikon: 0.0999, not_really_no-at-nikon: 0.0959, manual_in_black-at-nikon: 0.0885, available_in_red-at-nikon: 0.0854}
    source: compiled
    evidence: [camera-shop-0-001970#6]
  - rule: IF customer can_this_do_dog_exposure, topic nikon THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 4
    probability: 0.3308
    alternatives: {not_really_no-at-nikon: 0.2857, now-at-nikon: 0.2196, no_it_is_not_great_at_high_iso-at-nikon: 0.0848, no_not_fully_manual_if_you_want-at-nikon: 0.0792}
    source: compiled
    evidence: [camera-shop-0-000556#8, camera-shop-0-001457#8]
  - rule: IF customer bulb_mode_2, topic nikon THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 4
    probability: 0.2473
    alternatives: {want_the_nikon_it_is_available-at-nikon: 0.1844, canon_is_the_one-at-canon: 0.1614, sony_it_is_available_in_white-at-sony: 0.1478, not_really_no-at-nikon: 0.1437}
    source: compiled
    evidence: [camera-shop-0-000526#12, camera-shop-0-001332#14, camera-shop-0-001673#13]
  - rule: IF customer one_have_full_manual, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 4
    probability: 0.3657
    alternatives: {not_really_no-at-nikon: 0.3518, now-at-nikon: 0.1033, no_not_a_full_frame_camera-at-nikon: 0.0898, no_it_is_not_great_at_high_iso-at-nikon: 0.0894}
    source: compiled
    evidence: [camera-shop-0-000238#40, camera-shop-0-000748#14, camera-shop-0-001609#6]
  - rule: IF customer uh, topic nikon THEN say anything_else-at-nikon
    support: 3
    probability: 0.5074
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-nikon: 0.2704, what-at-nikon: 0.2063, let-at-nikon: 0.0093, not_really_no-at-nikon: 0.0066}
    source: compiled
    evidence: [camera-shop-0-000015#7, camera-shop-0-000016#12, camera-shop-0-000307#9]
  - rule: IF customer this, topic nikon THEN say quite_heavy-at-canon
    support: 2
    probability: 0.7725
    alternatives: {not_really_no-at-nikon: 0.0728, no_it_is_not_full_of_artistic_modes-at-nikon: 0.0603, no_unfortunately_this_one_is_not_quite_heavy-at-nikon: 0.0476, no_it_is_not_quite_heavy-at-nikon: 0.0469}
    source: compiled
    evidence: [camera-shop-0-001351#6]
  - rule: IF customer proper_mostly_camera, topic nikon THEN say no_it_is_not_a_dslr-at-nikon
    support: 3
    probability: 0.3866
    alternatives: {not_really_no-at-nikon: 0.2882, no_not_a_full_frame_camera-at-nikon: 0.1679, not_all_no-at-nikon: 0.081, no_it_is_not_a_mirrorless_camera-at-nikon: 0.0764}
    source: compiled
    evidence: [camera-shop-0-000836#6, camera-shop-0-000927#9]
  - rule: IF customer ll_think_over, topic nikon THEN say time-at-canon
    support: 4
    probability: 0.709
    alternatives: {nikon_3-at-nikon: 0.0816, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon: 0.0715, what-at-nikon: 0.0709, sony_3-at-nikon: 0.0671}
    source: compiled
    evidence: [camera-shop-0-000028#17, camera-shop-0-000414#14, camera-shop-0-000588#13]
  - rule: IF customer nikon_coolpix_pricey, topic nikon THEN say no_unfortunately_this_one_is_not-at-nikon
    support: 3
    probability: 0.3718
    alternatives: {not_really_no-at-nikon: 0.2728, quite_cheap-at-nikon: 0.1302, light_2-at-nikon: 0.1218, no_it_is_not_a_mirrorless_camera-at-nikon: 0.1034}
    source: compiled
    evidence: [camera-shop-0-000231#1, camera-shop-0-001023#3, camera-shop-0-001864#3]
  - rule: IF silence, topic nikon THEN say wait-at-counter
    support: 4387
    probability: 0.2635
    alternatives: {not_really_no-at-nikon: 0.2091, one_nice_thing_is_that_it_is_available_in_silver-at-nikon: 0.1851, one_is_full_of_preset_modes-at-nikon: 0.181, camera_is_available_in_red-at-nikon: 0.1613}
    source: compiled
    evidence: [camera-shop-0-000001#4, camera-shop-0-000002#9, camera-shop-0-000004#5]
  - rule: IF unknown, topic nikon THEN say not_really_no-at-nikon
    support: 183
    probability: 0.0728
    alternatives: {nikon_3-at-nikon: 0.0454, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon: 0.0403, sony_3-at-nikon: 0.0388, one_is_full_of_preset_modes-at-nikon: 0.0317}
    source: compiled
    evidence: [camera-shop-0-000000#5, camera-shop-0-000007#11, camera-shop-0-000008#6]
  # topic sony (its words: sony, alpha)
  - rule: IF customer family_pictures, topic sony THEN say let-at-sony
    support: 482
    probability: 0.4242
    alternatives: {not_really_no-at-sony: 0.2435, sony_3-at-sony: 0.1192, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony: 0.1129, nikon_3-at-sony: 0.1002}
    source: compiled
    evidence: [camera-shop-0-000029#12, camera-shop-0-000043#3, camera-shop-0-000045#9]
  - rule: IF customer thank, topic sony THEN say take_your_fine-at-sony
    support: 150
    probability: 0.2603
    alternatives: {dslr_one-at-sony: 0.2191, thanks_3-at-sony: 0.2096, coming-at-sony: 0.1182, not_really_no-at-sony: 0.1928}
    source: compiled
    evidence: [camera-shop-0-000063#5, camera-shop-0-000565#5, camera-shop-0-000720#8]
  - rule: IF customer hi_or_hello, topic sony THEN say how_can_i_help-at-middle
    support: 1069
    probability: 0.7836
    alternatives: {not_really_no-at-sony: 0.0588, sony_3-at-sony: 0.0571, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony: 0.0527, nikon_3-at-sony: 0.0477}
    source: compiled
    evidence: [camera-shop-0-000016#25, camera-shop-0-000184#11, camera-shop-0-000389#3]
  - rule: IF customer think_about, topic sony THEN say what-at-sony
    support: 104
    probability: 0.257
    alternatives: {take_your_fine-at-sony: 0.1722, sony_3-at-sony: 0.2094, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony: 0.1876, nikon_3-at-sony: 0.1737}
    source: compiled
    evidence: [camera-shop-0-000246#9, camera-shop-0-000314#5, camera-shop-0-000393#6]
  - rule: IF customer huh_or_see, topic sony THEN say anything_else-at-sony
    support: 559
    probability: 0.6078
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-sony: 0.2125, what-at-sony: 0.132, now-at-sony: 0.0256, not_really_no-at-sony: 0.0221}
    source: compiled
    evidence: [camera-shop-0-000010#7, camera-shop-0-000010#13, camera-shop-0-000016#17]
  - rule: IF customer camera, topic sony THEN say nikon_the_sony_and_the_canon-at-middle
    support: 376
    probability: 0.6453
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.1957, not_really_no-at-sony: 0.0701, sony_3-at-sony: 0.046, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony: 0.0429}
    source: compiled
    evidence: [camera-shop-0-000686#4, camera-shop-0-001286#7]
  - rule: IF customer about_the_nikon, topic sony THEN say sony_3-at-sony
    support: 313
    probability: 0.3334
    alternatives: {one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony: 0.2972, nikon_3-at-sony: 0.2761, lot_really_no-at-sony: 0.0713, not_really_no-at-sony: 0.022}
    source: compiled
    evidence: [camera-shop-0-000309#7, camera-shop-0-000532#9, camera-shop-0-000833#4]
  - rule: IF customer about, topic sony THEN say sony_3-at-sony
    support: 312
    probability: 0.3329
    alternatives: {one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony: 0.297, nikon_3-at-sony: 0.2762, lot_really_no-at-sony: 0.071, not_really_no-at-sony: 0.0229}
    source: compiled
    evidence: [camera-shop-0-000197#3, camera-shop-0-000252#2, camera-shop-0-000619#5]
  - rule: IF customer thank_much_or_excuse_or_snapshots, topic sony THEN say not_really_no-at-sony
    support: 26
    probability: 0.0726
    alternatives: {sony_3-at-sony: 0.0547, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony: 0.051, anything_else-at-sony: 0.046, nikon_3-at-sony: 0.0459}
    source: compiled
    evidence: [camera-shop-0-000021#3, camera-shop-0-000062#17, camera-shop-0-000105#7]
  - rule: IF customer about_the_sony, topic sony THEN say sony_3-at-sony
    support: 275
    probability: 0.3325
    alternatives: {one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony: 0.2966, nikon_3-at-sony: 0.2757, lot_really_no-at-sony: 0.0713, not_really_no-at-sony: 0.024}
    source: compiled
    evidence: [camera-shop-0-000001#6, camera-shop-0-000004#8, camera-shop-0-000008#4]
  - rule: IF customer point_and_shoot, topic sony THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 210
    probability: 0.3611
    alternatives: {not_really_no-at-sony: 0.3594, expensive_side-at-sony: 0.1274, no_it_is_not_great_at_high_iso-at-sony: 0.0777, no_unfortunately_this_one_is_not-at-sony: 0.0744}
    source: compiled
    evidence: [camera-shop-0-000007#9, camera-shop-0-000022#26, camera-shop-0-000028#10]
  - rule: IF customer how_autofocus, topic sony THEN say equipped_with_many_autofocus_points-at-sony
    support: 219
    probability: 0.5523
    alternatives: {not_really_no-at-sony: 0.1797, expensive_side-at-sony: 0.0957, quite_cheap-at-sony: 0.0872, light_2-at-sony: 0.0852}
    source: compiled
    evidence: [camera-shop-0-000005#10, camera-shop-0-000052#16, camera-shop-0-000071#5]
  - rule: IF customer retouch, topic sony THEN say no_not_equipped_with_glamour_retouch_effects-at-sony
    support: 179
    probability: 0.391
    alternatives: {not_really_no-at-sony: 0.3484, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0959, no_it_is_not_great_at_high_iso-at-sony: 0.0836, no_it_is_not_available-at-sony: 0.0811}
    source: compiled
    evidence: [camera-shop-0-000010#6, camera-shop-0-000025#2, camera-shop-0-000052#12]
  - rule: IF customer iso, topic sony THEN say not_really_no-at-sony
    support: 67
    probability: 0.3708
    alternatives: {no_it_is_not_great_at_high_iso-at-sony: 0.3553, no_unfortunately_this_one_is_not_2-at-sony: 0.0855, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0998, light_2-at-sony: 0.0887}
    source: compiled
    evidence: [camera-shop-0-000012#5, camera-shop-0-000016#18, camera-shop-0-000028#11]
  - rule: IF customer ll, topic sony THEN say excellent_choice_let_s_go-at-sony
    support: 156
    probability: 0.223
    alternatives: {sony_3-at-sony: 0.2187, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony: 0.1988, nikon_3-at-sony: 0.1829, not_really_no-at-sony: 0.1766}
    source: compiled
    evidence: [camera-shop-0-000002#10, camera-shop-0-000021#12, camera-shop-0-000026#15]
  - rule: IF customer artistic_modes, topic sony THEN say full_of_artistic_modes_which_makes_it_great-at-sony
    support: 124
    probability: 0.3811
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.2089, not_really_no-at-sony: 0.1866, full_of_preset_modes_which_makes-at-sony: 0.1585, no_it_is_not_great_at_high_iso-at-sony: 0.0649}
    source: compiled
    evidence: [camera-shop-0-000138#7, camera-shop-0-000196#6, camera-shop-0-000197#5]
  - rule: IF customer one, topic sony THEN say not_really_no-at-sony
    support: 33
    probability: 0.1374
    alternatives: {fully_manual_if_you_want-at-sony: 0.0543, no_it_is_not_great_at_high_iso-at-sony: 0.047, no_not_a_full_frame_camera-at-sony: 0.0454, able_to_do_long_exposures_one-at-sony: 0.0437}
    source: compiled
    evidence: [camera-shop-0-000309#16, camera-shop-0-000495#4, camera-shop-0-000511#44]
  - rule: IF customer can_long_exposure, topic sony THEN say able_to_do_long_exposures_one-at-sony
    support: 147
    probability: 0.5637
    alternatives: {which_makes_it_good_or_art_school-at-sony: 0.1347, want_the_canon_it_is_able-at-canon: 0.104, not_really_no-at-sony: 0.0889, one_3-at-sony: 0.0662}
    source: compiled
    evidence: [camera-shop-0-000028#9, camera-shop-0-000044#4, camera-shop-0-000109#5]
  - rule: IF customer ll_canon, topic sony THEN say excellent_choice_let_s_go-at-sony
    support: 137
    probability: 0.323
    alternatives: {able_to_do_long_exposures_one-at-sony: 0.2255, let-at-sony: 0.1651, lot_really_no-at-sony: 0.1511, what-at-sony: 0.1353}
    source: compiled
    evidence: [camera-shop-0-000008#9, camera-shop-0-000009#12, camera-shop-0-000034#4]
  - rule: IF customer look, topic sony THEN say let_me_know-at-middle
    support: 105
    probability: 0.6797
    alternatives: {let_me_know-at-counter: 0.1489, not_really_no-at-sony: 0.0704, sony_3-at-sony: 0.0524, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony: 0.0486}
    source: compiled
    evidence: [camera-shop-0-000223#13, camera-shop-0-000340#6, camera-shop-0-000503#11]
  - rule: IF customer come_in_purple, topic sony THEN say not_really_no-at-sony
    support: 49
    probability: 0.1944
    alternatives: {no_it_is_not_available-at-sony: 0.1679, available-at-sony: 0.1166, no_it_is_not_available_in_red-at-sony: 0.1027, available_fine-at-sony: 0.0877}
    source: compiled
    evidence: [camera-shop-0-000008#5, camera-shop-0-000032#5, camera-shop-0-000052#14]
  - rule: IF customer buy, topic sony THEN say excellent_choice_let_s_go-at-sony
    support: 116
    probability: 0.362
    alternatives: {let-at-sony: 0.2055, able_to_do_long_exposures_one-at-sony: 0.1526, lot_really_no-at-sony: 0.1417, what-at-sony: 0.1382}
    source: compiled
    evidence: [camera-shop-0-000016#26, camera-shop-0-000133#15, camera-shop-0-000529#5]
  - rule: IF customer no_idea_yet_or_not_sure, topic sony THEN say sony_3-at-sony
    support: 12
    probability: 0.2199
    alternatives: {one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony: 0.2008, nikon_3-at-sony: 0.1835, not_really_no-at-sony: 0.1634, let-at-sony: 0.132}
    source: compiled
    evidence: [camera-shop-0-000190#11, camera-shop-0-000217#10, camera-shop-0-000935#8]
  - rule: IF customer light, topic sony THEN say light_2-at-sony
    support: 98
    probability: 0.2996
    alternatives: {not_really_no-at-sony: 0.1622, quite_cheap-at-sony: 0.1135, no_it_is_not_quite_heavy-at-sony: 0.1084, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.0798}
    source: compiled
    evidence: [camera-shop-0-000022#28, camera-shop-0-000052#15, camera-shop-0-000202#10]
  - rule: IF customer preset_modes, topic sony THEN say one_is_full_of_preset_modes-at-sony
    support: 113
    probability: 0.4078
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.3495, full_of_artistic_modes_which_makes_it_great-at-sony: 0.1096, not_really_no-at-sony: 0.0891, one_3-at-sony: 0.0402}
    source: compiled
    evidence: [camera-shop-0-000026#5, camera-shop-0-000062#19, camera-shop-0-000086#17]
  - rule: IF customer control_manually_on_this_one, topic sony THEN say fully_manual_if_you_want-at-sony
    support: 129
    probability: 0.706
    alternatives: {not_really_no-at-sony: 0.1324, no_not_a_full_frame_camera-at-sony: 0.0701, no_not_equipped_with_glamour_retouch_effects-at-sony: 0.0469, one_is_full_of_preset_modes-at-sony: 0.0446}
    source: compiled
    evidence: [camera-shop-0-000013#4, camera-shop-0-000016#10, camera-shop-0-000018#10]
  - rule: IF customer come_in_pink, topic sony THEN say no_it_is_not_available_in_pink-at-sony
    support: 94
    probability: 0.307
    alternatives: {not_really_no-at-sony: 0.2897, available_silver-at-sony: 0.1148, no_it_is_not_available-at-sony: 0.105, one_3-at-sony: 0.0898}
    source: compiled
    evidence: [camera-shop-0-000029#9, camera-shop-0-000045#10, camera-shop-0-000247#14]
  - rule: IF customer scene_modes, topic sony THEN say one_is_full_of_preset_modes-at-sony
    support: 114
    probability: 0.4237
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.3638, full_of_artistic_modes_which_makes_it_great-at-sony: 0.1091, not_really_no-at-sony: 0.0681, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.0352}
    source: compiled
    evidence: [camera-shop-0-000022#23, camera-shop-0-000028#5, camera-shop-0-000076#9]
  - rule: IF customer full_frame_sensor, topic sony THEN say no_not_a_full_frame_camera-at-sony
    support: 88
    probability: 0.4228
    alternatives: {not_really_no-at-sony: 0.2852, lot_really_no-at-sony: 0.1108, fully_manual_if_you_want-at-sony: 0.0872, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0787}
    source: compiled
    evidence: [camera-shop-0-000123#12, camera-shop-0-000125#10, camera-shop-0-000144#12]
  - rule: IF customer help_or_high_or_osaka, topic sony THEN say not_really_no-at-sony
    support: 13
    probability: 0.0886
    alternatives: {anything_else-at-sony: 0.0564, sony_3-at-sony: 0.0519, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony: 0.049, nikon_3-at-sony: 0.0437}
    source: compiled
    evidence: [camera-shop-0-000202#7, camera-shop-0-000353#8, camera-shop-0-000598#32]
  - rule: IF customer expensive_or_sony, topic sony THEN say not_really_no-at-sony
    support: 40
    probability: 0.1127
    alternatives: {no_unfortunately_this_one_is_not-at-sony: 0.0404, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.037, no_it_is_not_great_at_high_iso-at-sony: 0.0348, no_it_is_not_on_the_expensive_side-at-sony: 0.0332}
    source: compiled
    evidence: [camera-shop-0-000012#6, camera-shop-0-000045#11, camera-shop-0-000088#11]
  - rule: IF customer red, topic sony THEN say not_really_no-at-sony
    support: 38
    probability: 0.2308
    alternatives: {no_it_is_not_available_in_red-at-sony: 0.1705, available-at-sony: 0.1226, no_it_is_not_available-at-sony: 0.1146, available_fine-at-sony: 0.0937}
    source: compiled
    evidence: [camera-shop-0-000113#5, camera-shop-0-000134#12, camera-shop-0-000213#10]
  - rule: IF customer come_in_silver, topic sony THEN say available_silver-at-sony
    support: 83
    probability: 0.4689
    alternatives: {not_really_no-at-sony: 0.1525, no_it_is_not_available_in_pink-at-sony: 0.1063, one_3-at-sony: 0.1062, available_in_white-at-sony: 0.0856}
    source: compiled
    evidence: [camera-shop-0-000007#8, camera-shop-0-000022#21, camera-shop-0-000463#6]
  - rule: IF customer come_in_white, topic sony THEN say available_in_white-at-sony
    support: 67
    probability: 0.218
    alternatives: {not_really_no-at-sony: 0.1565, one_3-at-sony: 0.1372, available-at-sony: 0.0734, no_it_is_not_available-at-sony: 0.0679}
    source: compiled
    evidence: [camera-shop-0-000029#11, camera-shop-0-000353#14, camera-shop-0-000444#15]
  - rule: IF customer can_i_control_everything_manually, topic sony THEN say fully_manual_if_you_want-at-sony
    support: 77
    probability: 0.5821
    alternatives: {not_really_no-at-sony: 0.1963, no_not_a_full_frame_camera-at-sony: 0.0853, no_it_is_not_great_at_high_iso-at-sony: 0.0704, full_of_artistic_modes_which_makes_it_great-at-sony: 0.0659}
    source: compiled
    evidence: [camera-shop-0-000005#6, camera-shop-0-000105#13, camera-shop-0-000109#4]
  - rule: IF customer canon_eos, topic sony THEN say not_really_no-at-sony
    support: 8
    probability: 0.0925
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.0585, full_of_preset_modes_which_makes-at-sony: 0.0476, no_unfortunately_this_one_is_not-at-sony: 0.0474, available-at-sony: 0.0468}
    source: compiled
    evidence: [camera-shop-0-000665#7]
  - rule: IF customer modes, topic sony THEN say one_is_full_of_preset_modes-at-sony
    support: 42
    probability: 0.161
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.1355, not_really_no-at-sony: 0.1176, full_of_artistic_modes_which_makes_it_great-at-sony: 0.0613, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0399}
    source: compiled
    evidence: [camera-shop-0-000202#12, camera-shop-0-000388#21, camera-shop-0-000491#12]
  - rule: IF customer how_much, topic sony THEN say quite_cheap-at-sony
    support: 54
    probability: 0.4059
    alternatives: {not_really_no-at-sony: 0.2031, light_2-at-sony: 0.1384, no_unfortunately_this_one_is_not-at-sony: 0.0854, equipped_with_many_autofocus_points-at-sony: 0.0806}
    source: compiled
    evidence: [camera-shop-0-000022#25, camera-shop-0-000081#5, camera-shop-0-000144#15]
  - rule: IF customer dslr_camera, topic sony THEN say not_really_no-at-sony
    support: 29
    probability: 0.2536
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.1531, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0888, no_unfortunately_this_one_is_not_2-at-sony: 0.0721, no_it_is_not_great_at_high_iso-at-sony: 0.07}
    source: compiled
    evidence: [camera-shop-0-000010#9, camera-shop-0-000052#13, camera-shop-0-000204#6]
  - rule: IF customer black, topic sony THEN say available-at-sony
    support: 74
    probability: 0.2566
    alternatives: {available_fine-at-sony: 0.1731, available_i_back-at-sony: 0.1476, no_it_is_not_available-at-sony: 0.1091, not_really_no-at-sony: 0.1044}
    source: compiled
    evidence: [camera-shop-0-000105#16, camera-shop-0-000144#6, camera-shop-0-000271#6]
  - rule: IF customer alpha, topic sony THEN say not_really_no-at-sony
    support: 9
    probability: 0.0975
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-sony: 0.0481, no_it_is_not_available-at-sony: 0.035, available-at-sony: 0.0335, anything_else-at-sony: 0.0332}
    source: compiled
    evidence: [camera-shop-0-000010#5, camera-shop-0-000149#3, camera-shop-0-000158#3]
  - rule: IF customer one_2, topic sony THEN say quite_cheap-at-sony
    support: 66
    probability: 0.4075
    alternatives: {not_really_no-at-sony: 0.1966, light_2-at-sony: 0.143, no_unfortunately_this_one_is_not-at-sony: 0.0852, equipped_with_many_autofocus_points-at-sony: 0.0831}
    source: compiled
    evidence: [camera-shop-0-000101#9, camera-shop-0-000105#15, camera-shop-0-000142#4]
  - rule: IF customer mirrorless_cameras, topic sony THEN say mirrorless_camera-at-sony
    support: 51
    probability: 0.3884
    alternatives: {not_really_no-at-sony: 0.22, quite_cheap-at-sony: 0.0901, light_2-at-sony: 0.0895, expensive_side-at-sony: 0.0819}
    source: compiled
    evidence: [camera-shop-0-000016#14, camera-shop-0-000247#3, camera-shop-0-000320#7]
  - rule: IF customer one_expensive, topic sony THEN say no_unfortunately_this_one_is_not-at-sony
    support: 47
    probability: 0.1938
    alternatives: {no_it_is_not_on_the_expensive_side-at-sony: 0.1763, not_really_no-at-sony: 0.1713, no_it_is_not-at-sony: 0.1128, expensive_side-at-sony: 0.0824}
    source: compiled
    evidence: [camera-shop-0-000101#4, camera-shop-0-000245#8, camera-shop-0-000309#13]
  - rule: IF customer full_frame, topic sony THEN say no_not_a_full_frame_camera-at-sony
    support: 50
    probability: 0.3193
    alternatives: {not_really_no-at-sony: 0.2708, lot_really_no-at-sony: 0.0881, fully_manual_if_you_want-at-sony: 0.0831, no_it_is_not_great_at_high_iso-at-sony: 0.0797}
    source: compiled
    evidence: [camera-shop-0-000184#10, camera-shop-0-000466#14, camera-shop-0-000541#12]
  - rule: IF customer control_manually_on_the_canon, topic sony THEN say fully_manual_if_you_want-at-sony
    support: 52
    probability: 0.7384
    alternatives: {not_really_no-at-sony: 0.1105, no_not_a_full_frame_camera-at-sony: 0.0667, which_makes_it_good_or_art_school-at-sony: 0.044, one_is_full_of_preset_modes-at-sony: 0.0404}
    source: compiled
    evidence: [camera-shop-0-000598#26, camera-shop-0-000676#6, camera-shop-0-000955#9]
  - rule: IF customer modes_on_the_nikon, topic sony THEN say one_is_full_of_preset_modes-at-sony
    support: 56
    probability: 0.4342
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.3737, full_of_artistic_modes_which_makes_it_great-at-sony: 0.1035, not_really_no-at-sony: 0.0542, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.0344}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer high_iso, topic sony THEN say not_really_no-at-sony
    support: 25
    probability: 0.3858
    alternatives: {no_it_is_not_great_at_high_iso-at-sony: 0.332, no_unfortunately_this_one_is_not_2-at-sony: 0.0862, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.1071, expensive_side-at-sony: 0.0889}
    source: compiled
    evidence: [camera-shop-0-000005#8, camera-shop-0-000053#9, camera-shop-0-000082#5]
  - rule: IF customer come_in_different_colors, topic sony THEN say not_really_no-at-sony
    support: 15
    probability: 0.2388
    alternatives: {no_not_available_in_lots_of_colors-at-sony: 0.2048, no_it_is_not_available-at-sony: 0.1093, available-at-sony: 0.0953, no_it_is_not_available_in_red-at-sony: 0.0906}
    source: compiled
    evidence: [camera-shop-0-000025#3, camera-shop-0-000067#4, camera-shop-0-000098#5]
  - rule: IF customer nikon_a_point_and_shoot, topic sony THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 56
    probability: 0.4561
    alternatives: {not_really_no-at-sony: 0.303, expensive_side-at-sony: 0.1283, no_unfortunately_this_one_is_not-at-sony: 0.0576, no_it_is_not_a_dslr-at-sony: 0.0551}
    source: compiled
    evidence: [camera-shop-0-000101#2, camera-shop-0-000452#2]
  - rule: IF customer modes_on_the_sony, topic sony THEN say one_is_full_of_preset_modes-at-sony
    support: 53
    probability: 0.4264
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.3661, full_of_artistic_modes_which_makes_it_great-at-sony: 0.1106, not_really_no-at-sony: 0.062, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.035}
    source: compiled
    evidence: [camera-shop-0-000069#4, camera-shop-0-000082#7, camera-shop-0-000137#2]
  - rule: IF customer iso_on_this_canon, topic sony THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 49
    probability: 0.4477
    alternatives: {not_really_no-at-sony: 0.3066, equipped_with_many_autofocus_points-at-sony: 0.0868, quite_cheap-at-sony: 0.0812, no_unfortunately_this_one_is_not_2-at-sony: 0.0778}
    source: compiled
    evidence: [camera-shop-0-000332#5, camera-shop-0-000690#22, camera-shop-0-001791#7]
  - rule: IF customer can_long_exposure_canon, topic sony THEN say able_to_do_long_exposures_one-at-sony
    support: 44
    probability: 0.58
    alternatives: {which_makes_it_good_or_art_school-at-sony: 0.1371, want_the_canon_it_is_able-at-canon: 0.107, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.0683, not_really_no-at-sony: 0.0671}
    source: compiled
    evidence: [camera-shop-0-000320#6, camera-shop-0-001378#7, camera-shop-0-001799#4]
  - rule: IF customer art_filters_on_this_one, topic sony THEN say full_of_artistic_modes_which_makes_it_great-at-sony
    support: 32
    probability: 0.324
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.2401, full_of_preset_modes_which_makes-at-sony: 0.1891, not_really_no-at-sony: 0.1814, no_it_is_not_great_at_high_iso-at-sony: 0.0593}
    source: compiled
    evidence: [camera-shop-0-000223#12, camera-shop-0-000353#7, camera-shop-0-000490#11]
  - rule: IF customer camera_do_bulb, topic sony THEN say not_really_no-at-sony
    support: 15
    probability: 0.365
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.3021, no_not_equipped_with_glamour_retouch_effects-at-sony: 0.1136, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.1096, one_is_full_of_preset_modes-at-sony: 0.1096}
    source: compiled
    evidence: [camera-shop-0-000371#15, camera-shop-0-000412#12, camera-shop-0-000422#13]
  - rule: IF customer iso_on_the_nikon, topic sony THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 40
    probability: 0.3939
    alternatives: {not_really_no-at-sony: 0.347, light_2-at-sony: 0.0886, no_unfortunately_this_one_is_not_2-at-sony: 0.0855, equipped_with_many_autofocus_points-at-sony: 0.0849}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer tell_me_about, topic sony THEN say sony_3-at-sony
    support: 31
    probability: 0.33
    alternatives: {one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony: 0.2945, nikon_3-at-sony: 0.2735, lot_really_no-at-sony: 0.0714, not_really_no-at-sony: 0.0306}
    source: compiled
    evidence: [camera-shop-0-000387#6, camera-shop-0-000520#2, camera-shop-0-000595#11]
  - rule: IF customer can_it_do_long_exposure, topic sony THEN say able_to_do_long_exposures_one-at-sony
    support: 42
    probability: 0.6091
    alternatives: {which_makes_it_good_or_art_school-at-sony: 0.1435, want_the_canon_it_is_able-at-canon: 0.114, one_3-at-sony: 0.0674, not_really_no-at-sony: 0.0661}
    source: compiled
    evidence: [camera-shop-0-000002#4, camera-shop-0-000005#3, camera-shop-0-000123#15]
  - rule: IF customer black_2, topic sony THEN say available-at-sony
    support: 31
    probability: 0.2356
    alternatives: {available_fine-at-sony: 0.1602, available_i_back-at-sony: 0.1307, not_really_no-at-sony: 0.1145, no_it_is_not_available-at-sony: 0.1042}
    source: compiled
    evidence: [camera-shop-0-000005#11, camera-shop-0-000066#7, camera-shop-0-000081#12]
  - rule: IF customer one_of_those_mirrorless_cameras, topic sony THEN say mirrorless_camera-at-sony
    support: 25
    probability: 0.1812
    alternatives: {not_really_no-at-sony: 0.1394, light_2-at-sony: 0.054, quite_cheap-at-sony: 0.0492, one_is_full_of_preset_modes-at-sony: 0.0488}
    source: compiled
    evidence: [camera-shop-0-000006#10, camera-shop-0-000009#8, camera-shop-0-000101#7]
  - rule: IF customer weigh_a_lot, topic sony THEN say not_really_no-at-sony
    support: 12
    probability: 0.1934
    alternatives: {no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.1118, light_2-at-sony: 0.0885, no_it_is_not_quite_heavy-at-sony: 0.0873, no_it_is_not_great_at_high_iso-at-sony: 0.0623}
    source: compiled
    evidence: [camera-shop-0-000144#14, camera-shop-0-001126#7, camera-shop-0-001129#9]
  - rule: IF customer how_autofocus_on_the_nikon, topic sony THEN say equipped_with_many_autofocus_points-at-sony
    support: 43
    probability: 0.6564
    alternatives: {expensive_side-at-sony: 0.0882, not_really_no-at-sony: 0.1139, quite_cheap-at-sony: 0.0716, light_2-at-sony: 0.0698}
    source: compiled
    evidence: [camera-shop-0-000630#4, camera-shop-0-001042#7]
  - rule: IF customer what_colors_come, topic sony THEN say not_really_no-at-sony
    support: 17
    probability: 0.1923
    alternatives: {no_not_available_in_lots_of_colors-at-sony: 0.1173, no_it_is_not_available-at-sony: 0.0725, no_it_is_not_available_in_red-at-sony: 0.0624, available-at-sony: 0.0618}
    source: compiled
    evidence: [camera-shop-0-000048#6, camera-shop-0-000088#15, camera-shop-0-000105#14]
  - rule: IF customer alpha_2, topic sony THEN say full_of_artistic_modes_which_makes_it_great-at-sony
    support: 29
    probability: 0.4162
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.2545, full_of_preset_modes_which_makes-at-sony: 0.1981, not_really_no-at-sony: 0.0839, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.0472}
    source: compiled
    evidence: [camera-shop-0-000016#9, camera-shop-0-000086#14, camera-shop-0-000164#7]
  - rule: IF customer something_camera_instead, topic sony THEN say canon_fully_manual_if_you_want-at-canon
    support: 6
    probability: 0.2951
    alternatives: {available_black-at-sony: 0.1792, want_the_canon-at-canon: 0.1511, nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.1345, not_really_no-at-sony: 0.2401}
    source: compiled
    evidence: [camera-shop-0-000025#4, camera-shop-0-000288#13, camera-shop-0-000332#7]
  - rule: IF customer come_in_silver_2, topic sony THEN say available_silver-at-sony
    support: 19
    probability: 0.3742
    alternatives: {not_really_no-at-sony: 0.1516, no_it_is_not_available_in_pink-at-sony: 0.0998, one_3-at-sony: 0.0929, available_in_white-at-sony: 0.075}
    source: compiled
    evidence: [camera-shop-0-000285#15, camera-shop-0-000403#10, camera-shop-0-001000#4]
  - rule: IF customer nikon_retouching, topic sony THEN say no_not_equipped_with_glamour_retouch_effects-at-sony
    support: 34
    probability: 0.5383
    alternatives: {not_really_no-at-sony: 0.2828, nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.064, anything_else-at-sony: 0.059, no_it_is_not_great_at_high_iso-at-sony: 0.0559}
    source: compiled
    evidence: [camera-shop-0-000556#17, camera-shop-0-000951#12]
  - rule: IF customer full_frame_eos, topic sony THEN say no_not_a_full_frame_camera-at-sony
    support: 31
    probability: 0.5232
    alternatives: {not_really_no-at-sony: 0.2055, lot_really_no-at-sony: 0.1238, now-at-sony: 0.0746, fully_manual_if_you_want-at-sony: 0.0729}
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer tell_me_about_2, topic sony THEN say sony_3-at-sony
    support: 29
    probability: 0.3316
    alternatives: {one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony: 0.2959, nikon_3-at-sony: 0.2748, lot_really_no-at-sony: 0.0712, not_really_no-at-sony: 0.0265}
    source: compiled
    evidence: [camera-shop-0-000067#3, camera-shop-0-000229#4, camera-shop-0-000291#3]
  - rule: IF customer art_filters_on_the_canon, topic sony THEN say full_of_artistic_modes_which_makes_it_great-at-sony
    support: 30
    probability: 0.4236
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.2134, full_of_preset_modes_which_makes-at-sony: 0.1607, not_really_no-at-sony: 0.1533, no_not_equipped_with_glamour_retouch_effects-at-sony: 0.049}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer something_dslr_instead, topic sony THEN say canon_fully_manual_if_you_want-at-canon
    support: 4
    probability: 0.2734
    alternatives: {want_the_canon-at-canon: 0.1636, no_it_is_not_a_dslr-at-sony: 0.1445, nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.1199, not_really_no-at-sony: 0.269}
    source: compiled
    evidence: [camera-shop-0-000213#8, camera-shop-0-000809#12, camera-shop-0-001370#8]
  - rule: IF customer nikon, topic sony THEN say quite_cheap-at-sony
    support: 27
    probability: 0.5146
    alternatives: {light_2-at-sony: 0.1656, not_really_no-at-sony: 0.1553, no_unfortunately_this_one_is_not-at-sony: 0.0874, mirrorless_camera-at-sony: 0.0771}
    source: compiled
    evidence: [camera-shop-0-000194#19, camera-shop-0-001462#1]
  - rule: IF customer version_or_shoot_afternoon, topic sony THEN say anything_else-at-sony
    support: 5
    probability: 0.4593
    alternatives: {not_really_no-at-sony: 0.1717, what_kind_of_photos_do_you_like_to_take-at-sony: 0.1698, what-at-sony: 0.1142, light_2-at-sony: 0.0849}
    source: compiled
    evidence: [camera-shop-0-000133#13, camera-shop-0-001252#20, camera-shop-0-001284#33]
  - rule: IF customer black_3, topic sony THEN say available-at-sony
    support: 21
    probability: 0.1832
    alternatives: {not_really_no-at-sony: 0.1404, available_fine-at-sony: 0.1275, no_it_is_not_available_in_red-at-sony: 0.1134, no_it_is_not_available-at-sony: 0.1055}
    source: compiled
    evidence: [camera-shop-0-000194#13, camera-shop-0-000257#12, camera-shop-0-000428#6]
  - rule: IF customer thank_2, topic sony THEN say quite_cheap-at-sony
    support: 2
    probability: 0.2697
    alternatives: {what-at-sony: 0.1195, sony_3-at-sony: 0.2118, anything_else-at-sony: 0.2053, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony: 0.1936}
    source: compiled
    evidence: [camera-shop-0-001348#12, camera-shop-0-001447#18, camera-shop-0-001456#4]
  - rule: IF customer sony, topic sony THEN say quite_cheap-at-sony
    support: 33
    probability: 0.5402
    alternatives: {light_2-at-sony: 0.1502, no_unfortunately_this_one_is_not-at-sony: 0.0945, not_really_no-at-sony: 0.1385, no_it_is_not_on_the_expensive_side-at-sony: 0.0767}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_point_and_shoot, topic sony THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 26
    probability: 0.3528
    alternatives: {not_really_no-at-sony: 0.334, expensive_side-at-sony: 0.1243, one_is_full_of_preset_modes-at-sony: 0.0823, light_2-at-sony: 0.0766}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer sony_2, topic sony THEN say light_2-at-sony
    support: 25
    probability: 0.4123
    alternatives: {not_really_no-at-sony: 0.1525, no_it_is_not_quite_heavy-at-sony: 0.1387, quite_cheap-at-sony: 0.1274, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.0971}
    source: compiled
    evidence: [camera-shop-0-000000#7, camera-shop-0-000054#4, camera-shop-0-000081#7]
  - rule: IF customer bulb_mode, topic sony THEN say not_really_no-at-sony
    support: 11
    probability: 0.2432
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1556, one_is_full_of_preset_modes-at-sony: 0.0893, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0737, no_it_is_not_great_at_high_iso-at-sony: 0.0723}
    source: compiled
    evidence: [camera-shop-0-000105#10, camera-shop-0-000223#6, camera-shop-0-000309#14]
  - rule: IF customer more_available, topic sony THEN say canon_fully_manual_if_you_want-at-canon
    support: 5
    probability: 0.333
    alternatives: {nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.1401, available_black-at-sony: 0.1287, want_the_canon_it_is_able-at-canon: 0.128, not_really_no-at-sony: 0.2702}
    source: compiled
    evidence: [camera-shop-0-000007#17, camera-shop-0-000049#15, camera-shop-0-000067#8]
  - rule: IF customer heavy_is_the_nikon, topic sony THEN say light_2-at-sony
    support: 23
    probability: 0.4085
    alternatives: {no_it_is_not_quite_heavy-at-sony: 0.1468, not_really_no-at-sony: 0.1427, quite_cheap-at-sony: 0.125, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.1042}
    source: compiled
    evidence: [camera-shop-0-000005#12, camera-shop-0-000117#5, camera-shop-0-000147#9]
  - rule: IF customer how_autofocus_sony, topic sony THEN say equipped_with_many_autofocus_points-at-sony
    support: 28
    probability: 0.6683
    alternatives: {not_really_no-at-sony: 0.1033, expensive_side-at-sony: 0.0865, quite_cheap-at-sony: 0.0721, light_2-at-sony: 0.0698}
    source: compiled
    evidence: [camera-shop-0-000040#7, camera-shop-0-000108#10, camera-shop-0-000144#3]
  - rule: IF customer camera_mirrorless, topic sony THEN say not_really_no-at-sony
    support: 5
    probability: 0.1024
    alternatives: {mirrorless_camera-at-sony: 0.0711, one_3-at-sony: 0.033, no_it_is_not_great_at_high_iso-at-sony: 0.0324, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.031}
    source: compiled
    evidence: [camera-shop-0-000511#33, camera-shop-0-001087#7, camera-shop-0-001519#4]
  - rule: IF customer much, topic sony THEN say take_your_fine-at-sony
    support: 3
    probability: 0.2709
    alternatives: {thanks_3-at-sony: 0.2325, dslr_one-at-sony: 0.2241, coming-at-sony: 0.1326, anything_else-at-sony: 0.1398}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000160#12, camera-shop-0-000166#12]
  - rule: IF customer bulb, topic sony THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 19
    probability: 0.3365
    alternatives: {not_really_no-at-sony: 0.3224, no_not_equipped_with_glamour_retouch_effects-at-sony: 0.1266, able_to_do_long_exposures_one-at-sony: 0.113, one_is_full_of_preset_modes-at-sony: 0.1013}
    source: compiled
    evidence: [camera-shop-0-000244#9, camera-shop-0-000245#5, camera-shop-0-000320#8]
  - rule: IF customer canon, topic sony THEN say no_unfortunately_this_one_is_not_quite_heavy-at-sony
    support: 18
    probability: 0.2378
    alternatives: {not_really_no-at-sony: 0.2186, light_2-at-sony: 0.2069, no_it_is_not_quite_heavy-at-sony: 0.2042, not_suitable_in_white-at-sony: 0.0997}
    source: compiled
    evidence: [camera-shop-0-000641#8]
  - rule: IF customer can_that_one_do_long_exposure, topic sony THEN say able_to_do_long_exposures_one-at-sony
    support: 21
    probability: 0.6073
    alternatives: {which_makes_it_good_or_art_school-at-sony: 0.1434, want_the_canon_it_is_able-at-canon: 0.1132, not_really_no-at-sony: 0.0704, one_3-at-sony: 0.0657}
    source: compiled
    evidence: [camera-shop-0-000026#4, camera-shop-0-000062#20, camera-shop-0-000113#6]
  - rule: IF customer dslr, topic sony THEN say not_really_no-at-sony
    support: 7
    probability: 0.3442
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.2787, no_unfortunately_this_one_is_not_2-at-sony: 0.1122, no_it_is_not_great_at_high_iso-at-sony: 0.1022, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.1187}
    source: compiled
    evidence: [camera-shop-0-000101#5, camera-shop-0-000247#10, camera-shop-0-000440#5]
  - rule: IF customer come_in_silver_3, topic sony THEN say available_silver-at-sony
    support: 19
    probability: 0.5051
    alternatives: {not_really_no-at-sony: 0.1693, one_3-at-sony: 0.1149, no_it_is_not_available_in_pink-at-sony: 0.1143, available_in_white-at-sony: 0.0933}
    source: compiled
    evidence: [camera-shop-0-000229#16, camera-shop-0-000498#6, camera-shop-0-000582#10]
  - rule: IF customer can_the_canon_eos_do_beauty_retouching, topic sony THEN say no_not_equipped_with_glamour_retouch_effects-at-sony
    support: 16
    probability: 0.3961
    alternatives: {not_really_no-at-sony: 0.3286, one_is_full_of_preset_modes-at-sony: 0.1058, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.087, full_of_preset_modes_which_makes-at-sony: 0.0825}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer modes_on_the_eos, topic sony THEN say one_is_full_of_preset_modes-at-sony
    support: 17
    probability: 0.3873
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.331, not_really_no-at-sony: 0.1203, full_of_artistic_modes_which_makes_it_great-at-sony: 0.111, one_3-at-sony: 0.0471}
    source: compiled
    evidence: [camera-shop-0-000584#2, camera-shop-0-000730#3]
  - rule: IF customer canon_a_dslr, topic sony THEN say no_it_is_not_a_dslr-at-sony
    support: 22
    probability: 0.405
    alternatives: {not_really_no-at-sony: 0.2838, no_unfortunately_this_one_is_not_2-at-sony: 0.1278, now-at-sony: 0.0957, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0877}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer weigh_a_lot_2, topic sony THEN say not_really_no-at-sony
    support: 9
    probability: 0.1998
    alternatives: {no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.0949, light_2-at-sony: 0.0848, no_it_is_not_quite_heavy-at-sony: 0.0816, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0691}
    source: compiled
    evidence: [camera-shop-0-000282#4, camera-shop-0-000388#11, camera-shop-0-000394#4]
  - rule: IF customer sony_full_manual_control, topic sony THEN say fully_manual_if_you_want-at-sony
    support: 23
    probability: 0.7602
    alternatives: {not_really_no-at-sony: 0.096, no_not_a_full_frame_camera-at-sony: 0.0638, which_makes_it_good_or_art_school-at-sony: 0.0411, what-at-sony: 0.0388}
    source: compiled
    evidence: [camera-shop-0-000051#5, camera-shop-0-000052#20, camera-shop-0-000460#3]
  - rule: IF customer much_2, topic sony THEN say anything_else-at-sony
    support: 7
    probability: 0.5166
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-sony: 0.1829, what-at-sony: 0.1596, quite_cheap-at-sony: 0.0946, not_really_no-at-sony: 0.0392}
    source: compiled
    evidence: [camera-shop-0-000742#20, camera-shop-0-000750#19, camera-shop-0-000911#12]
  - rule: IF customer come_in_different_colors_2, topic sony THEN say not_really_no-at-sony
    support: 8
    probability: 0.1467
    alternatives: {no_not_available_in_lots_of_colors-at-sony: 0.0906, no_it_is_not_available-at-sony: 0.059, available-at-sony: 0.0563, no_it_is_not_available_in_red-at-sony: 0.0502}
    source: compiled
    evidence: [camera-shop-0-000587#11, camera-shop-0-001123#6, camera-shop-0-001206#19]
  - rule: IF customer thank_3, topic sony THEN say take_your_fine-at-sony
    support: 2
    probability: 0.2665
    alternatives: {thanks_3-at-sony: 0.2267, dslr_one-at-sony: 0.2242, coming-at-sony: 0.1303, anything_else-at-sony: 0.1524}
    source: compiled
    evidence: [camera-shop-0-000031#12, camera-shop-0-000057#10, camera-shop-0-000119#13]
  - rule: IF customer subject, topic sony THEN say anything_else-at-sony
    support: 2
    probability: 0.1694
    alternatives: {not_really_no-at-sony: 0.1021, sony_3-at-sony: 0.0877, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony: 0.081, nikon_3-at-sony: 0.0735}
    source: compiled
    evidence: [camera-shop-0-001201#4, camera-shop-0-001322#4, camera-shop-0-001547#23]
  - rule: IF customer what_but_nikon, topic sony THEN say sony_3-at-sony
    support: 2
    probability: 0.2815
    alternatives: {one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony: 0.2536, nikon_3-at-sony: 0.2344, anything_else-at-sony: 0.1189, not_really_no-at-sony: 0.1115}
    source: compiled
    evidence: [camera-shop-0-000052#1, camera-shop-0-000106#1, camera-shop-0-000194#23]
  - rule: IF customer nikon_come_in_red, topic sony THEN say not_really_no-at-sony
    support: 5
    probability: 0.2084
    alternatives: {no_it_is_not_available_in_red-at-sony: 0.2017, available-at-sony: 0.1349, no_it_is_not_available-at-sony: 0.1251, available_fine-at-sony: 0.1032}
    source: compiled
    evidence: [camera-shop-0-000182#16, camera-shop-0-000951#13, camera-shop-0-001245#7]
  - rule: IF customer can_i_get_this_nikon, topic sony THEN say available-at-sony
    support: 13
    probability: 0.2523
    alternatives: {available_fine-at-sony: 0.17, available_i_back-at-sony: 0.1499, no_it_is_not_available-at-sony: 0.1112, not_really_no-at-sony: 0.1039}
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer sony_mirrorless, topic sony THEN say mirrorless_camera-at-sony
    support: 20
    probability: 0.5721
    alternatives: {not_really_no-at-sony: 0.1729, no_unfortunately_this_one_is_not-at-sony: 0.0875, quite_cheap-at-sony: 0.0845, light_2-at-sony: 0.0831}
    source: compiled
    evidence: [camera-shop-0-000044#6, camera-shop-0-000190#12, camera-shop-0-000221#17]
  - rule: IF customer sony_come_in_pink, topic sony THEN say no_it_is_not_available_in_pink-at-sony
    support: 15
    probability: 0.4231
    alternatives: {not_really_no-at-sony: 0.216, no_it_is_not_available-at-sony: 0.134, available_silver-at-sony: 0.1273, available-at-sony: 0.0996}
    source: compiled
    evidence: [camera-shop-0-000128#3, camera-shop-0-000195#3, camera-shop-0-000390#4]
  - rule: IF customer nikon_come_colors, topic sony THEN say no_not_available_in_lots_of_colors-at-sony
    support: 17
    probability: 0.3366
    alternatives: {not_really_no-at-sony: 0.2257, no_it_is_not_available-at-sony: 0.1365, no_know_available-at-sony: 0.1261, available-at-sony: 0.1259}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer want_to_buy_the_eos, topic sony THEN say excellent_choice_let_s_go-at-sony
    support: 12
    probability: 0.2404
    alternatives: {one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony: 0.2287, not_really_no-at-sony: 0.2127, nikon_3-at-sony: 0.2103, let-at-sony: 0.1079}
    source: compiled
    evidence: [camera-shop-0-000085#3, camera-shop-0-000115#11, camera-shop-0-000269#7]
  - rule: IF customer art_filters_on_that_one, topic sony THEN say full_of_artistic_modes_which_makes_it_great-at-sony
    support: 14
    probability: 0.312
    alternatives: {not_really_no-at-sony: 0.1932, one_is_full_of_preset_modes-at-sony: 0.1816, full_of_preset_modes_which_makes-at-sony: 0.1383, no_it_is_not_great_at_high_iso-at-sony: 0.0618}
    source: compiled
    evidence: [camera-shop-0-000986#5, camera-shop-0-001252#13]
  - rule: IF customer thank_i_ll_buy, topic sony THEN say counter-at-canon
    support: 4
    probability: 0.3136
    alternatives: {counter-at-sony: 0.3136, counter-at-nikon: 0.2352, not_really_no-at-sony: 0.0791, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0585}
    source: compiled
    evidence: [camera-shop-0-000444#14]
  - rule: IF customer sony_points_and_shoot, topic sony THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 13
    probability: 0.3748
    alternatives: {not_really_no-at-sony: 0.3518, expensive_side-at-sony: 0.1249, no_it_is_not_available-at-sony: 0.0758, no_it_is_not_great_at_high_iso-at-sony: 0.0727}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000424#5, camera-shop-0-000605#10]
  - rule: IF customer coolpix_a_dslr, topic sony THEN say not_really_no-at-sony
    support: 4
    probability: 0.3466
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.3231, no_unfortunately_this_one_is_not_2-at-sony: 0.1264, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.1065, no_unfortunately_this_one_is_not-at-sony: 0.0975}
    source: compiled
    evidence: [camera-shop-0-001586#21]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want, topic sony THEN say canon_fully_manual_if_you_want-at-canon
    support: 16
    probability: 0.7311
    alternatives: {fully_manual_if_you_want-at-sony: 0.1179, nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.0598, want_the_canon_it_is_able-at-canon: 0.0568, available_black-at-sony: 0.0345}
    source: compiled
    evidence: [camera-shop-0-000238#20, camera-shop-0-000506#14, camera-shop-0-000728#13]
  - rule: IF customer able_to_do_long_exposures, topic sony THEN say able_to_do_long_exposures_one-at-sony
    support: 6
    probability: 0.4714
    alternatives: {want_the_canon_it_is_able-at-canon: 0.2475, not_really_no-at-sony: 0.1094, which_makes_it_good_or_art_school-at-sony: 0.1071, one_3-at-sony: 0.0646}
    source: compiled
    evidence: [camera-shop-0-000187#13, camera-shop-0-000311#7, camera-shop-0-000519#18]
  - rule: IF customer white_version, topic sony THEN say available_in_white-at-sony
    support: 8
    probability: 0.2601
    alternatives: {not_really_no-at-sony: 0.2119, one_3-at-sony: 0.162, no_it_is_not_available-at-sony: 0.0758, available-at-sony: 0.0739}
    source: compiled
    evidence: [camera-shop-0-000362#14, camera-shop-0-000490#5, camera-shop-0-001206#16]
  - rule: IF customer one_that_is_more_quite, topic sony THEN say canon_fully_manual_if_you_want-at-canon
    support: 3
    probability: 0.3944
    alternatives: {nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.1566, want_the_canon_it_is_able-at-canon: 0.1423, not_really_no-at-sony: 0.179, mirrorless_camera-at-sony: 0.105}
    source: compiled
    evidence: [camera-shop-0-000094#8, camera-shop-0-000184#8, camera-shop-0-000213#13]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic sony THEN say mirrorless_camera-at-sony
    support: 7
    probability: 0.2418
    alternatives: {not_really_no-at-sony: 0.1663, quite_cheap-at-sony: 0.1002, light_2-at-sony: 0.0756, expensive_side-at-sony: 0.0622}
    source: compiled
    evidence: [camera-shop-0-000432#4]
  - rule: IF customer points, topic sony THEN say how_can_i_help-at-middle
    support: 7
    probability: 0.5929
    alternatives: {thanks_2-at-sony: 0.1694, able_to_do_long_exposures_one-at-sony: 0.0978, equipped_with_many_autofocus_points-at-sony: 0.0837, available_in_white-at-sony: 0.0562}
    source: compiled
    evidence: [camera-shop-0-000940#10]
  - rule: IF customer sony_come, topic sony THEN say available_in_white-at-sony
    support: 10
    probability: 0.4323
    alternatives: {one_3-at-sony: 0.2394, not_really_no-at-sony: 0.1539, available_silver-at-sony: 0.0894, available_black-at-sony: 0.085}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000082#6, camera-shop-0-000088#8]
  - rule: IF customer can_i_control_everything_manually_on_the_nikon, topic sony THEN say fully_manual_if_you_want-at-sony
    support: 9
    probability: 0.6008
    alternatives: {not_really_no-at-sony: 0.1825, no_not_a_full_frame_camera-at-sony: 0.0769, able_to_do_long_exposures_one-at-sony: 0.0762, no_it_is_not_great_at_high_iso-at-sony: 0.0635}
    source: compiled
    evidence: [camera-shop-0-000464#3, camera-shop-0-000504#5, camera-shop-0-000539#7]
  - rule: IF customer something_equipped_with_many_autofocus_points, topic sony THEN say equipped_with_many_autofocus_points_sony-at-sony
    support: 5
    probability: 0.4144
    alternatives: {want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon: 0.2486, equipped_with_many_autofocus_points_sony-at-nikon: 0.1657, equipped_with_many_autofocus_points-at-sony: 0.0904, nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.0809}
    source: compiled
    evidence: [camera-shop-0-000510#6, camera-shop-0-001999#12]
  - rule: IF customer something_fully_manual_if_you_want_instead, topic sony THEN say canon_fully_manual_if_you_want-at-canon
    support: 8
    probability: 0.6727
    alternatives: {fully_manual_if_you_want-at-sony: 0.1728, nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.0579, want_the_canon_it_is_able-at-canon: 0.0552, not_really_no-at-sony: 0.0413}
    source: compiled
    evidence: [camera-shop-0-000240#8, camera-shop-0-000546#12, camera-shop-0-001350#15]
  - rule: IF customer purple, topic sony THEN say no_it_is_not_available-at-sony
    support: 9
    probability: 0.2003
    alternatives: {not_really_no-at-sony: 0.1689, available-at-sony: 0.1366, no_it_is_not_available_in_red-at-sony: 0.1167, available_fine-at-sony: 0.1021}
    source: compiled
    evidence: [camera-shop-0-000007#41, camera-shop-0-000026#13, camera-shop-0-000112#3]
  - rule: IF customer one_that_is_more_equipped, topic sony THEN say no_not_equipped_with_glamour_retouch_effects-at-sony
    support: 2
    probability: 0.2667
    alternatives: {not_really_no-at-sony: 0.2051, nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.1906, want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon: 0.1168, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1165}
    source: compiled
    evidence: [camera-shop-0-000184#13, camera-shop-0-000213#7, camera-shop-0-000424#6]
  - rule: IF customer um, topic sony THEN say not_really_no-at-sony
    support: 3
    probability: 0.1347
    alternatives: {light_2-at-sony: 0.1201, quite_cheap-at-sony: 0.0741, no_it_is_not_quite_heavy-at-sony: 0.0481, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0477}
    source: compiled
    evidence: [camera-shop-0-000247#11, camera-shop-0-000598#33, camera-shop-0-000843#15]
  - rule: IF customer something_full_of_preset_modes_instead, topic sony THEN say sony_full_modes-at-sony
    support: 4
    probability: 0.3283
    alternatives: {one_that_is_full_of_preset_modes-at-nikon: 0.2462, one_that_is_full_of_preset_modes-at-sony: 0.1641, one_is_full_of_preset_modes-at-sony: 0.1401, full_of_preset_modes_which_makes-at-sony: 0.1214}
    source: compiled
    evidence: [camera-shop-0-000229#15, camera-shop-0-000439#3, camera-shop-0-000775#4]
  - rule: IF customer something_great_at_high_iso_instead, topic sony THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 3
    probability: 0.3644
    alternatives: {canon_is_the_one_that_is_great_at_high_iso-at-canon: 0.2688, not_really_no-at-sony: 0.2418, equipped_with_many_autofocus_points-at-sony: 0.0627, no_unfortunately_this_one_is_not_2-at-sony: 0.0624}
    source: compiled
    evidence: [camera-shop-0-000519#21, camera-shop-0-000961#9, camera-shop-0-001332#11]
  - rule: IF customer nikon_have_artistic_modes, topic sony THEN say full_of_artistic_modes_which_makes_it_great-at-sony
    support: 7
    probability: 0.4071
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.2044, not_really_no-at-sony: 0.1682, full_of_preset_modes_which_makes-at-sony: 0.1534, fully_manual_if_you_want-at-sony: 0.0668}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer nikon_2, topic sony THEN say no_unfortunately_this_one_is_not-at-sony
    support: 5
    probability: 0.1696
    alternatives: {not_really_no-at-sony: 0.1583, no_it_is_not_on_the_expensive_side-at-sony: 0.1537, no_it_is_not-at-sony: 0.1004, mirrorless_camera-at-sony: 0.0985}
    source: compiled
    evidence: [camera-shop-0-000040#4, camera-shop-0-000257#14, camera-shop-0-000440#3]
  - rule: IF customer tell_he_about, topic sony THEN say sony_3-at-sony
    support: 10
    probability: 0.3259
    alternatives: {one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony: 0.2906, nikon_3-at-sony: 0.27, lot_really_no-at-sony: 0.0694, anything_else-at-sony: 0.0339}
    source: compiled
    evidence: [camera-shop-0-000569#3, camera-shop-0-000657#4, camera-shop-0-001023#7]
  - rule: IF customer one_expensive_side, topic sony THEN say no_unfortunately_this_one_is_not-at-sony
    support: 5
    probability: 0.2116
    alternatives: {no_it_is_not_on_the_expensive_side-at-sony: 0.1918, not_really_no-at-sony: 0.1739, no_it_is_not-at-sony: 0.1219, expensive_side-at-sony: 0.0869}
    source: compiled
    evidence: [camera-shop-0-000001#7]
  - rule: IF customer nikon_mirrorless, topic sony THEN say mirrorless_camera-at-sony
    support: 9
    probability: 0.2955
    alternatives: {not_really_no-at-sony: 0.1829, light_2-at-sony: 0.0711, no_unfortunately_this_one_is_not-at-sony: 0.0678, quite_cheap-at-sony: 0.0663}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer can_i_control_nothing_manually, topic sony THEN say fully_manual_if_you_want-at-sony
    support: 3
    probability: 0.6562
    alternatives: {not_really_no-at-sony: 0.143, no_it_is_not_a_dslr-at-sony: 0.0954, no_not_a_full_frame_camera-at-sony: 0.0629, no_unfortunately_this_one_is_not_2-at-sony: 0.0425}
    source: compiled
    evidence: [camera-shop-0-000077#10, camera-shop-0-000221#11, camera-shop-0-001089#1]
  - rule: IF customer camera_heavy, topic sony THEN say not_really_no-at-sony
    support: 3
    probability: 0.1665
    alternatives: {light_2-at-sony: 0.1145, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.0958, no_it_is_not_quite_heavy-at-sony: 0.0934, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0822}
    source: compiled
    evidence: [camera-shop-0-000388#13, camera-shop-0-000868#12, camera-shop-0-000928#10]
  - rule: IF customer heavy, topic sony THEN say no_unfortunately_this_one_is_not_quite_heavy-at-sony
    support: 8
    probability: 0.2456
    alternatives: {not_really_no-at-sony: 0.245, no_it_is_not_quite_heavy-at-sony: 0.1928, light_2-at-sony: 0.1763, not_suitable_in_white-at-sony: 0.0974}
    source: compiled
    evidence: [camera-shop-0-001819#8, camera-shop-0-001853#14]
  - rule: IF customer how_heavy_is_the_canon, topic sony THEN say light_2-at-sony
    support: 6
    probability: 0.2881
    alternatives: {not_really_no-at-sony: 0.1915, quite_cheap-at-sony: 0.114, no_it_is_not_quite_heavy-at-sony: 0.1094, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.0831}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer canon_have_bulb, topic sony THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 9
    probability: 0.4494
    alternatives: {not_really_no-at-sony: 0.2035, able_to_do_long_exposures_one-at-sony: 0.131, one_is_full_of_preset_modes-at-sony: 0.1199, full_of_preset_modes_which_makes-at-sony: 0.0961}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer nikon_bulb, topic sony THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 7
    probability: 0.3459
    alternatives: {not_really_no-at-sony: 0.2582, one_is_full_of_preset_modes-at-sony: 0.1426, able_to_do_long_exposures_one-at-sony: 0.1393, full_of_preset_modes_which_makes-at-sony: 0.114}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer sony_alpha_have_retouch, topic sony THEN say not_really_no-at-sony
    support: 5
    probability: 0.1682
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-sony: 0.0809, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0581, no_unfortunately_this_one_is_not-at-sony: 0.0518, no_it_is_not_great_at_high_iso-at-sony: 0.0463}
    source: compiled
    evidence: [camera-shop-0-000123#14, camera-shop-0-000205#5, camera-shop-0-000658#7]
  - rule: IF customer one_a_proper_dslr_camera, topic sony THEN say not_really_no-at-sony
    support: 4
    probability: 0.1545
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.0771, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.053, no_it_is_not_great_at_high_iso-at-sony: 0.0439, expensive_side-at-sony: 0.0399}
    source: compiled
    evidence: [camera-shop-0-000197#4, camera-shop-0-000221#20, camera-shop-0-000418#16]
  - rule: IF customer come, topic sony THEN say available_silver-at-sony
    support: 3
    probability: 0.2525
    alternatives: {sony_3-at-sony: 0.135, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony: 0.1224, nikon_3-at-sony: 0.1126, not_really_no-at-sony: 0.0915}
    source: compiled
    evidence: [camera-shop-0-000466#16, camera-shop-0-001261#9]
  - rule: IF customer thank_which, topic sony THEN say thanks_2-at-canon
    support: 6
    probability: 0.4486
    alternatives: {thanks_2-at-sony: 0.2991, what-at-sony: 0.117, take_your_fine-at-sony: 0.0744, dslr_one-at-sony: 0.061}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer can_long_exposure_2, topic sony THEN say able_to_do_long_exposures_one-at-sony
    support: 7
    probability: 0.4213
    alternatives: {not_really_no-at-sony: 0.1395, which_makes_it_good_or_art_school-at-sony: 0.1043, want_the_canon_it_is_able-at-canon: 0.0768, one_3-at-sony: 0.065}
    source: compiled
    evidence: [camera-shop-0-000059#7, camera-shop-0-000448#11, camera-shop-0-000652#3]
  - rule: IF customer one_that_is_more_full_modes, topic sony THEN say sony_full_modes-at-sony
    support: 6
    probability: 0.761
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.0724, full_of_preset_modes_which_makes-at-sony: 0.0609, canon_fully_manual_if_you_want-at-canon: 0.0543, full_of_artistic_modes_which_makes_it_great-at-sony: 0.0514}
    source: compiled
    evidence: [camera-shop-0-000194#12, camera-shop-0-000448#10, camera-shop-0-000581#18]
  - rule: IF customer camera_expensive, topic sony THEN say not_really_no-at-sony
    support: 2
    probability: 0.2228
    alternatives: {no_unfortunately_this_one_is_not-at-sony: 0.2133, no_it_is_not_on_the_expensive_side-at-sony: 0.1908, no_it_is_not-at-sony: 0.1224, expensive_side-at-sony: 0.097}
    source: compiled
    evidence: [camera-shop-0-000500#6, camera-shop-0-000723#9, camera-shop-0-001368#9]
  - rule: IF customer sony_have_a_full_frame_sensor, topic sony THEN say no_not_a_full_frame_camera-at-sony
    support: 7
    probability: 0.3944
    alternatives: {not_really_no-at-sony: 0.317, lot_really_no-at-sony: 0.1078, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0974, no_it_is_not_great_at_high_iso-at-sony: 0.0825}
    source: compiled
    evidence: [camera-shop-0-000428#5, camera-shop-0-000546#3, camera-shop-0-000712#11]
  - rule: IF customer eos_cheap, topic sony THEN say quite_cheap-at-sony
    support: 5
    probability: 0.5368
    alternatives: {light_2-at-sony: 0.1521, no_unfortunately_this_one_is_not-at-sony: 0.0929, not_really_no-at-sony: 0.143, no_it_is_not_on_the_expensive_side-at-sony: 0.0751}
    source: compiled
    evidence: [camera-shop-0-000025#11, camera-shop-0-000429#4, camera-shop-0-000682#8]
  - rule: IF customer can_it_do_bulb_exposures, topic sony THEN say not_really_no-at-sony
    support: 3
    probability: 0.354
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.2446, no_not_equipped_with_glamour_retouch_effects-at-sony: 0.1058, no_it_is_not_great_at_high_iso-at-sony: 0.1028, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.1099}
    source: compiled
    evidence: [camera-shop-0-000016#24, camera-shop-0-000359#7, camera-shop-0-000698#4]
  - rule: IF customer white_version_of_the_eos, topic sony THEN say available_in_white-at-sony
    support: 4
    probability: 0.1693
    alternatives: {not_really_no-at-sony: 0.1433, one_3-at-sony: 0.1072, one_is_full_of_preset_modes-at-sony: 0.0562, no_it_is_not_available-at-sony: 0.0515}
    source: compiled
    evidence: [camera-shop-0-000440#8, camera-shop-0-001073#2, camera-shop-0-001523#5]
  - rule: IF customer nikon_coolpix_come_in_pink, topic sony THEN say no_it_is_not_available_in_pink-at-sony
    support: 8
    probability: 0.4583
    alternatives: {not_really_no-at-sony: 0.213, available_silver-at-sony: 0.1359, no_it_is_not_available-at-sony: 0.0998, available_in_white-at-sony: 0.093}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer sony_heavy, topic sony THEN say not_really_no-at-sony
    support: 3
    probability: 0.1966
    alternatives: {no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.0914, no_it_is_not_great_at_high_iso-at-sony: 0.0782, light_2-at-sony: 0.0726, no_it_is_not_quite_heavy-at-sony: 0.0726}
    source: compiled
    evidence: [camera-shop-0-000004#7, camera-shop-0-000007#6, camera-shop-0-000105#4]
  - rule: IF customer you, topic sony THEN say anything_else-at-nikon
    support: 2
    probability: 0.3743
    alternatives: {thanks_2-at-nikon: 0.3743, what_kind_of_photos_do_you_like_to_take-at-sony: 0.141, what-at-sony: 0.0945, now-at-sony: 0.0158}
    source: compiled
    evidence: [camera-shop-0-000508#1, camera-shop-0-001118#8, camera-shop-0-001132#8]
  - rule: IF customer how_is_the_iso_on_this_sony, topic sony THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 5
    probability: 0.4637
    alternatives: {not_really_no-at-sony: 0.3018, equipped_with_many_autofocus_points-at-sony: 0.0801, one_is_full_of_preset_modes-at-sony: 0.0784, no_unfortunately_this_one_is_not_2-at-sony: 0.0761}
    source: compiled
    evidence: [camera-shop-0-000007#7, camera-shop-0-000784#4, camera-shop-0-001832#4]
  - rule: IF customer canon_eos_pricey, topic sony THEN say no_unfortunately_this_one_is_not-at-sony
    support: 6
    probability: 0.2549
    alternatives: {no_it_is_not_on_the_expensive_side-at-sony: 0.2318, not_really_no-at-sony: 0.1815, no_it_is_not-at-sony: 0.1486, expensive_side-at-sony: 0.0992}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000105#21, camera-shop-0-000750#5]
  - rule: IF customer something_quite_cheap_instead, topic sony THEN say want_quite_cheap-at-nikon
    support: 3
    probability: 0.4684
    alternatives: {want_quite_cheap-at-sony: 0.3122, quite_cheap-at-sony: 0.1316, canon_fully_manual_if_you_want-at-canon: 0.0441, not_really_no-at-sony: 0.0436}
    source: compiled
    evidence: [camera-shop-0-000238#35, camera-shop-0-000445#17, camera-shop-0-000675#15]
  - rule: IF customer white_version_of_the_nikon, topic sony THEN say available_in_white-at-sony
    support: 5
    probability: 0.4022
    alternatives: {one_3-at-sony: 0.2326, not_really_no-at-sony: 0.1943, available_silver-at-sony: 0.089, available_black-at-sony: 0.0819}
    source: compiled
    evidence: [camera-shop-0-001901#9]
  - rule: IF customer and, topic sony THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 2
    probability: 0.2991
    alternatives: {not_really_no-at-sony: 0.2338, what_kind_of_photos_do_you_like_to_take-at-sony: 0.2326, what-at-sony: 0.1425, light_2-at-sony: 0.092}
    source: compiled
    evidence: [camera-shop-0-000388#16, camera-shop-0-001329#5]
  - rule: IF customer say_, topic sony THEN say anything_else-at-sony
    support: 3
    probability: 0.2751
    alternatives: {sony_3-at-sony: 0.187, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony: 0.1667, nikon_3-at-sony: 0.1553, what_kind_of_photos_do_you_like_to_take-at-sony: 0.0964}
    source: compiled
    evidence: [camera-shop-0-000221#14]
  - rule: IF customer many_outdoors_points, topic sony THEN say equipped_with_many_autofocus_points-at-sony
    support: 4
    probability: 0.4783
    alternatives: {not_really_no-at-sony: 0.1397, no_it_is_not_great_at_high_iso-at-sony: 0.1179, available-at-sony: 0.0846, expensive_side-at-sony: 0.0728}
    source: compiled
    evidence: [camera-shop-0-000505#11, camera-shop-0-000907#17, camera-shop-0-001960#3]
  - rule: IF customer night_iso, topic sony THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 3
    probability: 0.3054
    alternatives: {not_really_no-at-sony: 0.2389, anything_else-at-sony: 0.2258, no_it_is_not_available_in_red-at-sony: 0.1029, what_kind_of_photos_do_you_like_to_take-at-sony: 0.0904}
    source: compiled
    evidence: [camera-shop-0-000757#10]
  - rule: IF customer camera_come_in_red, topic sony THEN say no_it_is_not_available_in_red-at-sony
    support: 3
    probability: 0.3254
    alternatives: {available-at-sony: 0.1982, no_it_is_not_available-at-sony: 0.1961, available_fine-at-sony: 0.1564, no_not_available_in_lots_of_colors-at-sony: 0.1239}
    source: compiled
    evidence: [camera-shop-0-000674#8, camera-shop-0-000995#12, camera-shop-0-001252#16]
  - rule: IF customer thanks, topic sony THEN say thanks_2-at-sony
    support: 3
    probability: 0.2044
    alternatives: {what-at-sony: 0.1188, sony_3-at-sony: 0.1027, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony: 0.0911, nikon_3-at-sony: 0.0851}
    source: compiled
    evidence: [camera-shop-0-000522#4, camera-shop-0-000580#15, camera-shop-0-000829#9]
  - rule: IF customer i, topic sony THEN say anything_else-at-sony
    support: 4
    probability: 0.6232
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-sony: 0.2136, what-at-sony: 0.1326, now-at-sony: 0.0234, not_really_no-at-sony: 0.0072}
    source: compiled
    evidence: [camera-shop-0-000618#16, camera-shop-0-001294#17, camera-shop-0-001900#11]
  - rule: IF customer i_2, topic sony THEN say anything_else-at-sony
    support: 3
    probability: 0.5235
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-sony: 0.1839, able_to_do_long_exposures_one-at-sony: 0.1405, what-at-sony: 0.1178, which_makes_it_good_or_art_school-at-sony: 0.0344}
    source: compiled
    evidence: [camera-shop-0-000232#4, camera-shop-0-000526#13, camera-shop-0-001324#21]
  - rule: IF customer one_come_in_purple, topic sony THEN say not_really_no-at-sony
    support: 3
    probability: 0.1898
    alternatives: {no_it_is_not_available-at-sony: 0.1267, available-at-sony: 0.0802, no_it_is_not_available_in_red-at-sony: 0.0762, available_fine-at-sony: 0.0611}
    source: compiled
    evidence: [camera-shop-0-000394#11, camera-shop-0-000754#12, camera-shop-0-001102#14]
  - rule: IF customer can_this_do_dog_exposure, topic sony THEN say able_to_do_long_exposures_one-at-sony
    support: 4
    probability: 0.4043
    alternatives: {not_really_no-at-sony: 0.1945, which_makes_it_good_or_art_school-at-sony: 0.1003, want_the_canon_it_is_able-at-canon: 0.0757, one_3-at-sony: 0.0721}
    source: compiled
    evidence: [camera-shop-0-000066#8, camera-shop-0-001552#6, camera-shop-0-001616#12]
  - rule: IF customer bulb_mode_2, topic sony THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 4
    probability: 0.4399
    alternatives: {not_really_no-at-sony: 0.2085, one_is_full_of_preset_modes-at-sony: 0.1307, able_to_do_long_exposures_one-at-sony: 0.1156, full_of_preset_modes_which_makes-at-sony: 0.1053}
    source: compiled
    evidence: [camera-shop-0-001529#10]
  - rule: IF customer one_have_full_manual, topic sony THEN say fully_manual_if_you_want-at-sony
    support: 4
    probability: 0.6226
    alternatives: {not_really_no-at-sony: 0.1773, no_not_a_full_frame_camera-at-sony: 0.0811, no_it_is_not_great_at_high_iso-at-sony: 0.0627, one_is_full_of_preset_modes-at-sony: 0.0563}
    source: compiled
    evidence: [camera-shop-0-000408#20, camera-shop-0-000511#40]
  - rule: IF customer alpha_expensive, topic sony THEN say no_unfortunately_this_one_is_not-at-sony
    support: 3
    probability: 0.252
    alternatives: {no_it_is_not_on_the_expensive_side-at-sony: 0.2366, no_it_is_not-at-sony: 0.1505, not_really_no-at-sony: 0.1416, expensive_side-at-sony: 0.0872}
    source: compiled
    evidence: [camera-shop-0-000394#6, camera-shop-0-000665#13, camera-shop-0-000848#15]
  - rule: IF customer uh, topic sony THEN say anything_else-at-sony
    support: 3
    probability: 0.6236
    alternatives: {what_kind_of_photos_do_you_like_to_take-at-sony: 0.2124, what-at-sony: 0.1349, now-at-sony: 0.0228, let-at-sony: 0.0063}
    source: compiled
    evidence: [camera-shop-0-000015#7, camera-shop-0-000016#12, camera-shop-0-001701#21]
  - rule: IF customer this, topic sony THEN say quite_heavy-at-canon
    support: 2
    probability: 0.7862
    alternatives: {full_of_artistic_modes_which_makes_it_great-at-sony: 0.0644, not_really_no-at-sony: 0.0547, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.0518, no_it_is_not_quite_heavy-at-sony: 0.0429}
    source: compiled
    evidence: [camera-shop-0-000081#13]
  - rule: IF customer thank_you_everyday_much, topic sony THEN say thanks_2-at-canon
    support: 2
    probability: 0.7926
    alternatives: {what-at-sony: 0.0716, mirrorless_camera-at-sony: 0.0465, quite_cheap-at-sony: 0.0455, light_2-at-sony: 0.0437}
    source: compiled
    evidence: [camera-shop-0-000590#14, camera-shop-0-000819#23, camera-shop-0-001288#7]
  - rule: IF customer ll_think_over, topic sony THEN say time-at-canon
    support: 4
    probability: 0.7045
    alternatives: {what-at-sony: 0.0949, sony_3-at-sony: 0.0702, take_your_fine-at-sony: 0.0683, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony: 0.0622}
    source: compiled
    evidence: [camera-shop-0-000028#17, camera-shop-0-000414#14, camera-shop-0-000588#13]
  - rule: IF customer how_easy, topic sony THEN say light_2-at-sony
    support: 4
    probability: 0.4243
    alternatives: {no_it_is_not_quite_heavy-at-sony: 0.1435, not_really_no-at-sony: 0.1333, quite_cheap-at-sony: 0.1286, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.0991}
    source: compiled
    evidence: [camera-shop-0-000885#4, camera-shop-0-001631#6, camera-shop-0-001711#6]
  - rule: IF customer alpha_heavy, topic sony THEN say no_it_is_not_quite_heavy-at-sony
    support: 3
    probability: 0.2753
    alternatives: {no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.2342, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.1683, not_suitable_in_white-at-sony: 0.1624, no_unfortunately_this_one_is_not-at-sony: 0.1597}
    source: compiled
    evidence: [camera-shop-0-000119#8, camera-shop-0-000491#6, camera-shop-0-000672#4]
  - rule: IF customer sony_come_in_black, topic sony THEN say available-at-sony
    support: 5
    probability: 0.2493
    alternatives: {available_fine-at-sony: 0.1677, available_i_back-at-sony: 0.1369, no_it_is_not_available-at-sony: 0.1005, not_really_no-at-sony: 0.0946}
    source: compiled
    evidence: [camera-shop-0-000086#19, camera-shop-0-000134#2, camera-shop-0-000194#21]
  - rule: IF customer other_see_modes_on_this_canon, topic sony THEN say one_is_full_of_preset_modes-at-sony
    support: 3
    probability: 0.2032
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.1717, not_really_no-at-sony: 0.1208, full_of_artistic_modes_which_makes_it_great-at-sony: 0.0725, equipped_with_many_autofocus_points-at-sony: 0.0416}
    source: compiled
    evidence: [camera-shop-0-000144#8, camera-shop-0-000268#3]
  - rule: IF customer sony_have_high_iso, topic sony THEN say know-at-sony
    support: 2
    probability: 0.3468
    alternatives: {no_unfortunately_this_one_is_not_2-at-sony: 0.2017, no_not_equipped_with_glamour_retouch_effects-at-sony: 0.1617, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.1478, one_is_full_of_preset_modes-at-sony: 0.142}
    source: compiled
    evidence: [camera-shop-0-000777#10, camera-shop-0-001592#11]
  - rule: IF silence, topic sony THEN say wait-at-counter
    support: 4387
    probability: 0.2773
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.2085, not_really_no-at-sony: 0.1861, full_of_preset_modes_which_makes-at-sony: 0.1749, camera_is_very_light-at-sony: 0.1531}
    source: compiled
    evidence: [camera-shop-0-000005#4, camera-shop-0-000005#5, camera-shop-0-000005#7]
  - rule: IF unknown, topic sony THEN say not_really_no-at-sony
    support: 183
    probability: 0.0763
    alternatives: {sony_3-at-sony: 0.0501, one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony: 0.0471, nikon_3-at-sony: 0.0421, one_is_full_of_preset_modes-at-sony: 0.0379}
    source: compiled
    evidence: [camera-shop-0-000007#5, camera-shop-0-000007#10, camera-shop-0-000011#7]
  # topic closing_3
  - rule: IF customer family_pictures, topic closing_3 THEN say let-at-middle
    support: 683
    probability: 0.3698
    alternatives: {let-at-counter: 0.1023, counter-at-canon: 0.1948, thanks_2-at-canon: 0.1789, coming-at-canon: 0.1541}
    source: compiled
    evidence: [camera-shop-0-000014#9, camera-shop-0-000111#5, camera-shop-0-000117#21]
  - rule: IF customer thank, topic closing_3 THEN say thanks_2-at-canon
    support: 1126
    probability: 0.5361
    alternatives: {coming-at-canon: 0.4555, counter-at-canon: 0.003, time-at-canon: 0.0013}
    source: compiled
    evidence: [camera-shop-0-000001#10, camera-shop-0-000008#10, camera-shop-0-000009#13]
  - rule: IF customer hi_or_hello, topic closing_3 THEN say how_can_i_help-at-middle
    support: 1069
    probability: 0.4893
    alternatives: {time-at-canon: 0.205, counter-at-canon: 0.1188, thanks_2-at-canon: 0.0992, coming-at-canon: 0.0877}
    source: compiled
    evidence: [camera-shop-0-000293#8, camera-shop-0-000623#17, camera-shop-0-001689#5]
  - rule: IF customer think_about, topic closing_3 THEN say time-at-canon
    support: 716
    probability: 0.8995
    alternatives: {counter-at-canon: 0.0683, coming-at-canon: 0.022, thanks_2-at-canon: 0.0102}
    source: compiled
    evidence: [camera-shop-0-000022#31, camera-shop-0-000025#12, camera-shop-0-000037#12]
  - rule: IF customer huh_or_see, topic closing_3 THEN say anything_else-at-canon
    support: 200
    probability: 0.2316
    alternatives: {anything_else-at-sony: 0.2119, anything_else-at-nikon: 0.2073, counter-at-canon: 0.2001, thanks_2-at-canon: 0.1491}
    source: compiled
    evidence: [camera-shop-0-000228#7, camera-shop-0-000395#5, camera-shop-0-000962#9]
  - rule: IF customer camera, topic closing_3 THEN say nikon_the_sony_and_the_canon-at-middle
    support: 376
    probability: 0.3953
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.1199, time-at-canon: 0.266, thanks_2-at-canon: 0.1161, coming-at-canon: 0.1027}
    source: compiled
    evidence: [camera-shop-0-001812#7]
  - rule: IF customer about_the_nikon, topic closing_3 THEN say nikon_3-at-nikon
    support: 277
    probability: 0.4614
    alternatives: {time-at-canon: 0.2545, counter-at-canon: 0.1917, thanks_2-at-canon: 0.0465, coming-at-canon: 0.0458}
    source: compiled
    evidence: [camera-shop-0-000792#9]
  - rule: IF customer about, topic closing_3 THEN say canon_2-at-canon
    support: 287
    probability: 0.4689
    alternatives: {counter-at-canon: 0.2218, time-at-canon: 0.178, thanks_2-at-canon: 0.0682, coming-at-canon: 0.063}
    source: compiled
    evidence: [camera-shop-0-000483#15, camera-shop-0-000496#15, camera-shop-0-001260#26]
  - rule: IF customer thank_much_or_excuse_or_snapshots, topic closing_3 THEN say thanks_2-at-canon
    support: 39
    probability: 0.4104
    alternatives: {coming-at-canon: 0.3508, counter-at-canon: 0.1174, time-at-canon: 0.115}
    source: compiled
    evidence: [camera-shop-0-000227#5, camera-shop-0-000313#8, camera-shop-0-000338#24]
  - rule: IF customer about_the_sony, topic closing_3 THEN say sony_3-at-sony
    support: 249
    probability: 0.4686
    alternatives: {counter-at-canon: 0.2388, time-at-canon: 0.1936, thanks_2-at-canon: 0.0506, coming-at-canon: 0.0484}
    source: compiled
    evidence: [camera-shop-0-000001#6, camera-shop-0-000004#8, camera-shop-0-000008#4]
  - rule: IF customer point_and_shoot, topic closing_3 THEN say point_and_shoot_camera-at-nikon
    support: 73
    probability: 0.2538
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-sony: 0.2399, no_it_is_not_a_point_and_shoot_camera-at-canon: 0.1634, not_really_no-at-sony: 0.1425, time-at-canon: 0.2003}
    source: compiled
    evidence: [camera-shop-0-000002#8, camera-shop-0-000007#9, camera-shop-0-000007#14]
  - rule: IF customer how_autofocus, topic closing_3 THEN say equipped_with_many_autofocus_points-at-nikon
    support: 70
    probability: 0.2251
    alternatives: {equipped_with_many_autofocus_points-at-sony: 0.2186, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.1994, not_really_no-at-canon: 0.1447, coming-at-canon: 0.2122}
    source: compiled
    evidence: [camera-shop-0-000468#19, camera-shop-0-000662#25]
  - rule: IF customer retouch, topic closing_3 THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 64
    probability: 0.2624
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-sony: 0.2255, no_not_equipped_with_glamour_retouch_effects-at-canon: 0.2091, not_really_no-at-canon: 0.1271, counter-at-canon: 0.176}
    source: compiled
    evidence: [camera-shop-0-000480#6, camera-shop-0-001392#5]
  - rule: IF customer iso, topic closing_3 THEN say great_at_high_iso-at-canon
    support: 63
    probability: 0.3206
    alternatives: {no_it_is_not_great_at_high_iso-at-sony: 0.1985, no_it_is_not_great_at_high_iso-at-nikon: 0.1527, not_really_no-at-sony: 0.1323, counter-at-canon: 0.1959}
    source: compiled
    evidence: [camera-shop-0-001088#8]
  - rule: IF customer ll, topic closing_3 THEN say counter-at-canon
    support: 173
    probability: 0.8996
    alternatives: {time-at-canon: 0.0798, coming-at-canon: 0.0114, thanks_2-at-canon: 0.0091}
    source: compiled
    evidence: [camera-shop-0-000640#9, camera-shop-0-001315#12, camera-shop-0-001496#5]
  - rule: IF customer artistic_modes, topic closing_3 THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 53
    probability: 0.3232
    alternatives: {full_of_artistic_modes_which_makes_it_great-at-sony: 0.2134, no_it_is_not_full_of_artistic_modes-at-canon: 0.189, not_really_no-at-canon: 0.128, time-at-canon: 0.1128}
    source: compiled
    evidence: [camera-shop-0-000001#8, camera-shop-0-000007#34, camera-shop-0-000014#4]
  - rule: IF customer one, topic closing_3 THEN say not_really_no-at-nikon
    support: 39
    probability: 0.2911
    alternatives: {thanks_2-at-canon: 0.2629, coming-at-canon: 0.2254, counter-at-canon: 0.1134, time-at-canon: 0.1072}
    source: compiled
    evidence: [camera-shop-0-001877#7]
  - rule: IF customer can_long_exposure, topic closing_3 THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 56
    probability: 0.2395
    alternatives: {able_to_do_long_exposures_one-at-canon: 0.1882, able_to_do_long_exposures_one-at-sony: 0.1882, thanks_2-at-canon: 0.2071, coming-at-canon: 0.1771}
    source: compiled
    evidence: [camera-shop-0-000028#9, camera-shop-0-000044#4, camera-shop-0-000058#9]
  - rule: IF customer ll_canon, topic closing_3 THEN say counter-at-canon
    support: 155
    probability: 0.8944
    alternatives: {time-at-canon: 0.0763, coming-at-canon: 0.0154, thanks_2-at-canon: 0.0139}
    source: compiled
    evidence: [camera-shop-0-000008#9, camera-shop-0-000009#12, camera-shop-0-000034#4]
  - rule: IF customer look, topic closing_3 THEN say let_me_know-at-middle
    support: 105
    probability: 0.384
    alternatives: {let_me_know-at-counter: 0.0841, thanks_2-at-canon: 0.283, coming-at-canon: 0.2406, counter-at-canon: 0.0084}
    source: compiled
    evidence: [camera-shop-0-000147#17, camera-shop-0-000609#15, camera-shop-0-001178#17]
  - rule: IF customer come_in_purple, topic closing_3 THEN say available_in_purple-at-nikon
    support: 38
    probability: 0.2452
    alternatives: {no_it_is_not_available-at-canon: 0.2452, no_it_is_not_available-at-sony: 0.2, not_really_no-at-sony: 0.1161, counter-at-canon: 0.0949}
    source: compiled
    evidence: [camera-shop-0-000038#11]
  - rule: IF customer buy, topic closing_3 THEN say counter-at-canon
    support: 131
    probability: 0.9062
    alternatives: {time-at-canon: 0.0772, coming-at-canon: 0.0096, thanks_2-at-canon: 0.007}
    source: compiled
    evidence: [camera-shop-0-000943#5, camera-shop-0-001388#16]
  - rule: IF customer no_idea_yet_or_not_sure, topic closing_3 THEN say thanks_2-at-canon
    support: 7
    probability: 0.313
    alternatives: {coming-at-canon: 0.2693, counter-at-canon: 0.2398, time-at-canon: 0.1779}
    source: compiled
    evidence: [camera-shop-0-000674#25, camera-shop-0-000735#12, camera-shop-0-000742#39]
  - rule: IF customer light, topic closing_3 THEN say light_2-at-sony
    support: 39
    probability: 0.2859
    alternatives: {light_2-at-nikon: 0.2346, no_not_very_light-at-canon: 0.2053, not_really_no-at-canon: 0.154, time-at-canon: 0.1201}
    source: compiled
    evidence: [camera-shop-0-001497#10]
  - rule: IF customer preset_modes, topic closing_3 THEN say one_is_full_of_preset_modes-at-sony
    support: 45
    probability: 0.2755
    alternatives: {one_is_full_of_preset_modes-at-nikon: 0.2633, not_really_no-at-canon: 0.1041, no_not_full_of_preset_modes-at-canon: 0.098, coming-at-canon: 0.2591}
    source: compiled
    evidence: [camera-shop-0-000006#6, camera-shop-0-000026#5, camera-shop-0-000049#6]
  - rule: IF customer control_manually_on_this_one, topic closing_3 THEN say fully_manual_if_you_want-at-canon
    support: 45
    probability: 0.3169
    alternatives: {no_not_fully_manual_if_you_want-at-nikon: 0.3099, fully_manual_if_you_want-at-sony: 0.2676, coming-at-canon: 0.046, thanks_2-at-canon: 0.0432}
    source: compiled
    evidence: [camera-shop-0-000423#5]
  - rule: IF customer come_in_pink, topic closing_3 THEN say available_in_pink-at-nikon
    support: 38
    probability: 0.2938
    alternatives: {no_it_is_not_available_in_pink-at-canon: 0.232, no_it_is_not_available_in_pink-at-sony: 0.1855, not_really_no-at-sony: 0.116, counter-at-canon: 0.1727}
    source: compiled
    evidence: [camera-shop-0-000007#21, camera-shop-0-000029#9, camera-shop-0-000045#10]
  - rule: IF customer scene_modes, topic closing_3 THEN say no_not_full_of_preset_modes-at-canon
    support: 45
    probability: 0.361
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.2647, one_is_full_of_preset_modes-at-nikon: 0.2567, counter-at-canon: 0.0619, time-at-canon: 0.0557}
    source: compiled
    evidence: [camera-shop-0-001856#15]
  - rule: IF customer full_frame_sensor, topic closing_3 THEN say no_not_a_full_frame_camera-at-sony
    support: 38
    probability: 0.2905
    alternatives: {full_frame_camera-at-canon: 0.1911, no_not_a_full_frame_camera-at-nikon: 0.1759, not_really_no-at-sony: 0.0841, coming-at-canon: 0.2583}
    source: compiled
    evidence: [camera-shop-0-000029#4, camera-shop-0-000039#6, camera-shop-0-000049#16]
  - rule: IF customer help_or_high_or_osaka, topic closing_3 THEN say time-at-canon
    support: 17
    probability: 0.6676
    alternatives: {thanks_2-at-canon: 0.1172, coming-at-canon: 0.1097, counter-at-canon: 0.104}
    source: compiled
    evidence: [camera-shop-0-000129#7, camera-shop-0-000295#7, camera-shop-0-000299#10]
  - rule: IF customer expensive_or_sony, topic closing_3 THEN say counter-at-canon
    support: 6
    probability: 0.4979
    alternatives: {thanks_2-at-canon: 0.1884, coming-at-canon: 0.1638, time-at-canon: 0.1498}
    source: compiled
    evidence: [camera-shop-0-000149#7, camera-shop-0-000653#12, camera-shop-0-001496#6]
  - rule: IF customer red, topic closing_3 THEN say no_it_is_not_available_in_red-at-canon
    support: 27
    probability: 0.2311
    alternatives: {available_in_red-at-nikon: 0.2054, no_it_is_not_available_in_red-at-sony: 0.2054, not_really_no-at-canon: 0.1284, time-at-canon: 0.2297}
    source: compiled
    evidence: [camera-shop-0-000007#32, camera-shop-0-000042#17, camera-shop-0-000049#17]
  - rule: IF customer come_in_silver, topic closing_3 THEN say available_silver-at-sony
    support: 34
    probability: 0.2659
    alternatives: {available_silver-at-nikon: 0.2346, no_not_available_in_silver-at-canon: 0.1955, thanks_2-at-canon: 0.163, coming-at-canon: 0.141}
    source: compiled
    evidence: [camera-shop-0-000007#8, camera-shop-0-000007#26, camera-shop-0-000022#21]
  - rule: IF customer come_in_white, topic closing_3 THEN say no_not_available_in_white-at-nikon
    support: 32
    probability: 0.2948
    alternatives: {no_not_available_in_white-at-canon: 0.1658, available_in_white-at-sony: 0.1474, not_really_no-at-canon: 0.1014, time-at-canon: 0.2906}
    source: compiled
    evidence: [camera-shop-0-000029#11, camera-shop-0-000045#14, camera-shop-0-000108#3]
  - rule: IF customer can_i_control_everything_manually, topic closing_3 THEN say fully_manual_if_you_want-at-sony
    support: 35
    probability: 0.3378
    alternatives: {fully_manual_if_you_want-at-canon: 0.2316, not_really_no-at-nikon: 0.2316, no_not_fully_manual_if_you_want-at-nikon: 0.1062, time-at-canon: 0.0929}
    source: compiled
    evidence: [camera-shop-0-000005#6, camera-shop-0-000049#4, camera-shop-0-000091#6]
  - rule: IF customer canon_eos, topic closing_3 THEN say expensive_side-at-canon
    support: 12
    probability: 0.3636
    alternatives: {available-at-canon: 0.1515, thanks_2-at-canon: 0.1806, coming-at-canon: 0.1567, time-at-canon: 0.0754}
    source: compiled
    evidence: [camera-shop-0-001105#33]
  - rule: IF customer modes, topic closing_3 THEN say counter-at-canon
    support: 5
    probability: 0.8127
    alternatives: {time-at-canon: 0.1101, thanks_2-at-canon: 0.0396, coming-at-canon: 0.0376}
    source: compiled
    evidence: [camera-shop-0-000432#11, camera-shop-0-000789#9, camera-shop-0-001290#10]
  - rule: IF customer how_much, topic closing_3 THEN say quite_cheap-at-nikon
    support: 21
    probability: 0.2709
    alternatives: {no_it_is_not_quite_cheap-at-canon: 0.1935, quite_cheap-at-sony: 0.1806, not_really_no-at-canon: 0.1548, thanks_2-at-canon: 0.2001}
    source: compiled
    evidence: [camera-shop-0-000022#25, camera-shop-0-000031#8, camera-shop-0-000053#13]
  - rule: IF customer dslr_camera, topic closing_3 THEN say no_it_is_not_a_dslr-at-sony
    support: 18
    probability: 0.2466
    alternatives: {not_really_no-at-sony: 0.2192, dslr_one-at-canon: 0.1918, no_it_is_not_a_dslr-at-nikon: 0.1918, thanks_2-at-canon: 0.0975}
    source: compiled
    evidence: [camera-shop-0-000007#31, camera-shop-0-000010#9, camera-shop-0-000052#8]
  - rule: IF customer black, topic closing_3 THEN say available-at-canon
    support: 34
    probability: 0.2913
    alternatives: {available-at-nikon: 0.2484, available-at-sony: 0.1285, coming-at-canon: 0.2713, counter-at-canon: 0.0605}
    source: compiled
    evidence: [camera-shop-0-000022#11, camera-shop-0-000022#16, camera-shop-0-000105#16]
  - rule: IF customer one_2, topic closing_3 THEN say quite_cheap-at-sony
    support: 29
    probability: 0.2956
    alternatives: {no_it_is_not_quite_cheap-at-canon: 0.1937, not_really_no-at-canon: 0.1631, quite_cheap-at-nikon: 0.1529, thanks_2-at-canon: 0.1947}
    source: compiled
    evidence: [camera-shop-0-000021#11, camera-shop-0-000048#4, camera-shop-0-000079#14]
  - rule: IF customer mirrorless_cameras, topic closing_3 THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.23
    alternatives: {no_it_is_not_a_mirrorless_camera-at-nikon: 0.2179, no_it_is_not_a_mirrorless_camera-at-canon: 0.1816, not_really_no-at-canon: 0.1453, coming-at-canon: 0.2252}
    source: compiled
    evidence: [camera-shop-0-000007#16, camera-shop-0-000016#14, camera-shop-0-000018#4]
  - rule: IF customer one_expensive, topic closing_3 THEN say expensive_side-at-canon
    support: 21
    probability: 0.3231
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.2, no_unfortunately_this_one_is_not-at-sony: 0.1385, no_it_is_not_on_the_expensive_side-at-sony: 0.1231, counter-at-canon: 0.2147}
    source: compiled
    evidence: [camera-shop-0-001521#6]
  - rule: IF customer full_frame, topic closing_3 THEN say full_frame_camera-at-canon
    support: 27
    probability: 0.3208
    alternatives: {no_not_a_full_frame_camera-at-nikon: 0.1545, not_really_no-at-nikon: 0.1545, no_not_a_full_frame_camera-at-sony: 0.095, coming-at-canon: 0.2752}
    source: compiled
    evidence: [camera-shop-0-000007#38, camera-shop-0-000107#7, camera-shop-0-000184#10]
  - rule: IF customer control_manually_on_the_canon, topic closing_3 THEN say fully_manual_if_you_want-at-canon
    support: 40
    probability: 0.6764
    alternatives: {fully_manual_if_you_want-at-sony: 0.186, time-at-canon: 0.0813, thanks_2-at-canon: 0.0286, coming-at-canon: 0.0277}
    source: compiled
    evidence: [camera-shop-0-000025#9, camera-shop-0-000027#2, camera-shop-0-000037#7]
  - rule: IF customer modes_on_the_nikon, topic closing_3 THEN say one_is_full_of_preset_modes-at-nikon
    support: 57
    probability: 0.5027
    alternatives: {counter-at-canon: 0.4121, time-at-canon: 0.0424, thanks_2-at-canon: 0.0221, coming-at-canon: 0.0206}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer high_iso, topic closing_3 THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 22
    probability: 0.3566
    alternatives: {not_really_no-at-sony: 0.1783, great_at_high_iso-at-canon: 0.1458, not_really_no-at-nikon: 0.1458, time-at-canon: 0.1734}
    source: compiled
    evidence: [camera-shop-0-000005#8, camera-shop-0-000053#9, camera-shop-0-000082#5]
  - rule: IF customer come_in_different_colors, topic closing_3 THEN say available_in_lots_of_colors-at-nikon
    support: 22
    probability: 0.3246
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.1623, no_not_available_in_lots_of_colors-at-sony: 0.118, not_really_no-at-canon: 0.0885, counter-at-canon: 0.3066}
    source: compiled
    evidence: [camera-shop-0-000025#3, camera-shop-0-000042#7, camera-shop-0-000067#4]
  - rule: IF customer nikon_a_point_and_shoot, topic closing_3 THEN say point_and_shoot_camera-at-nikon
    support: 53
    probability: 0.4999
    alternatives: {counter-at-canon: 0.3804, time-at-canon: 0.0771, thanks_2-at-canon: 0.0218, coming-at-canon: 0.0207}
    source: compiled
    evidence: [camera-shop-0-000007#24, camera-shop-0-000025#8, camera-shop-0-000054#5]
  - rule: IF customer modes_on_the_sony, topic closing_3 THEN say one_is_full_of_preset_modes-at-sony
    support: 47
    probability: 0.4652
    alternatives: {counter-at-canon: 0.3989, time-at-canon: 0.0565, thanks_2-at-canon: 0.0418, coming-at-canon: 0.0375}
    source: compiled
    evidence: [camera-shop-0-000069#4, camera-shop-0-000082#7, camera-shop-0-000137#2]
  - rule: IF customer iso_on_this_canon, topic closing_3 THEN say great_at_high_iso-at-canon
    support: 48
    probability: 0.4951
    alternatives: {counter-at-canon: 0.3784, thanks_2-at-canon: 0.0452, time-at-canon: 0.0412, coming-at-canon: 0.0401}
    source: compiled
    evidence: [camera-shop-0-000019#2, camera-shop-0-000039#3, camera-shop-0-000045#8]
  - rule: IF customer can_long_exposure_canon, topic closing_3 THEN say able_to_do_long_exposures_one-at-canon
    support: 39
    probability: 0.4601
    alternatives: {counter-at-canon: 0.4034, thanks_2-at-canon: 0.0541, coming-at-canon: 0.0478, time-at-canon: 0.0345}
    source: compiled
    evidence: [camera-shop-0-000049#8, camera-shop-0-000102#6, camera-shop-0-000117#11]
  - rule: IF customer art_filters_on_this_one, topic closing_3 THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 12
    probability: 0.2667
    alternatives: {full_of_artistic_modes_which_makes_it_great-at-sony: 0.2444, not_really_no-at-canon: 0.1778, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1333, counter-at-canon: 0.1709}
    source: compiled
    evidence: [camera-shop-0-000079#4, camera-shop-0-000130#5, camera-shop-0-000187#16]
  - rule: IF customer camera_do_bulb, topic closing_3 THEN say equipped-at-canon
    support: 21
    probability: 0.3931
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1685, not_really_no-at-sony: 0.1685, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.131, time-at-canon: 0.139}
    source: compiled
    evidence: [camera-shop-0-000011#4, camera-shop-0-000144#26, camera-shop-0-000177#12]
  - rule: IF customer iso_on_the_nikon, topic closing_3 THEN say no_it_is_not_great_at_high_iso-at-nikon
    support: 39
    probability: 0.3912
    alternatives: {not_really_no-at-nikon: 0.1204, counter-at-canon: 0.3041, time-at-canon: 0.167, coming-at-canon: 0.0174}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer tell_me_about, topic closing_3 THEN say nikon_3-at-nikon
    support: 17
    probability: 0.4508
    alternatives: {canon_2-at-canon: 0.1591, sony_3-at-sony: 0.1326, counter-at-canon: 0.1686, thanks_2-at-canon: 0.0889}
    source: compiled
    evidence: [camera-shop-0-000028#12, camera-shop-0-000075#7, camera-shop-0-000180#2]
  - rule: IF customer can_it_do_long_exposure, topic closing_3 THEN say able_to_do_long_exposures_one-at-sony
    support: 35
    probability: 0.469
    alternatives: {counter-at-canon: 0.4305, time-at-canon: 0.0508, thanks_2-at-canon: 0.0258, coming-at-canon: 0.0239}
    source: compiled
    evidence: [camera-shop-0-000002#4, camera-shop-0-000005#3, camera-shop-0-000097#5]
  - rule: IF customer black_2, topic closing_3 THEN say available-at-sony
    support: 18
    probability: 0.3347
    alternatives: {available-at-canon: 0.1302, available-at-nikon: 0.0744, counter-at-canon: 0.3032, time-at-canon: 0.1575}
    source: compiled
    evidence: [camera-shop-0-000005#11, camera-shop-0-000031#10, camera-shop-0-000066#7]
  - rule: IF customer one_of_those_mirrorless_cameras, topic closing_3 THEN say mirrorless_camera-at-sony
    support: 17
    probability: 0.2833
    alternatives: {not_really_no-at-nikon: 0.1834, no_it_is_not_a_mirrorless_camera-at-nikon: 0.0833, thanks_2-at-canon: 0.2428, coming-at-canon: 0.2072}
    source: compiled
    evidence: [camera-shop-0-000750#11]
  - rule: IF customer weigh_a_lot, topic closing_3 THEN say no_it_is_not_quite_heavy-at-nikon
    support: 10
    probability: 0.2273
    alternatives: {not_really_no-at-nikon: 0.2273, quite_heavy-at-canon: 0.2273, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.1364, time-at-canon: 0.1262}
    source: compiled
    evidence: [camera-shop-0-000105#42, camera-shop-0-000144#14, camera-shop-0-000238#27]
  - rule: IF customer how_autofocus_on_the_nikon, topic closing_3 THEN say equipped_with_many_autofocus_points-at-nikon
    support: 40
    probability: 0.4918
    alternatives: {counter-at-canon: 0.3715, time-at-canon: 0.0481, thanks_2-at-canon: 0.0469, coming-at-canon: 0.0416}
    source: compiled
    evidence: [camera-shop-0-000000#4, camera-shop-0-000115#4, camera-shop-0-000118#3]
  - rule: IF customer what_colors_come, topic closing_3 THEN say no_not_available_in_lots_of_colors-at-sony
    support: 13
    probability: 0.2706
    alternatives: {not_really_no-at-sony: 0.229, available_in_lots_of_colors-at-nikon: 0.1874, no_not_available_in_lots_of_colors-at-canon: 0.0833, time-at-canon: 0.2297}
    source: compiled
    evidence: [camera-shop-0-000048#6, camera-shop-0-000088#15, camera-shop-0-000105#14]
  - rule: IF customer alpha_2, topic closing_3 THEN say full_of_artistic_modes_which_makes_it_great-at-sony
    support: 28
    probability: 0.477
    alternatives: {thanks_2-at-canon: 0.2727, coming-at-canon: 0.2318, counter-at-canon: 0.0165, time-at-canon: 0.0021}
    source: compiled
    evidence: [camera-shop-0-000107#13]
  - rule: IF customer something_camera_instead, topic closing_3 THEN say sony_it_is_available_in_white-at-sony
    support: 20
    probability: 0.3093
    alternatives: {want_the_nikon_it_is_available-at-nikon: 0.1702, thanks_2-at-canon: 0.2235, coming-at-canon: 0.1909, counter-at-canon: 0.1061}
    source: compiled
    evidence: [camera-shop-0-000025#4, camera-shop-0-000077#19, camera-shop-0-000223#4]
  - rule: IF customer come_in_silver_2, topic closing_3 THEN say no_not_available_in_silver-at-canon
    support: 12
    probability: 0.4286
    alternatives: {available_silver-at-nikon: 0.2857, counter-at-canon: 0.0225, time-at-canon: 0.0104}
    source: compiled
    evidence: [camera-shop-0-000892#6, camera-shop-0-001953#15]
  - rule: IF customer nikon_retouching, topic closing_3 THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 35
    probability: 0.4889
    alternatives: {counter-at-canon: 0.3629, time-at-canon: 0.0645, thanks_2-at-canon: 0.0442, coming-at-canon: 0.0395}
    source: compiled
    evidence: [camera-shop-0-000056#7, camera-shop-0-000197#12, camera-shop-0-000199#4]
  - rule: IF customer full_frame_eos, topic closing_3 THEN say full_frame_camera-at-canon
    support: 32
    probability: 0.5053
    alternatives: {counter-at-canon: 0.2085, thanks_2-at-canon: 0.1297, coming-at-canon: 0.1113, time-at-canon: 0.0451}
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer tell_me_about_2, topic closing_3 THEN say sony_3-at-sony
    support: 15
    probability: 0.395
    alternatives: {canon_2-at-canon: 0.1843, nikon_3-at-nikon: 0.158, time-at-canon: 0.2382, coming-at-canon: 0.0245}
    source: compiled
    evidence: [camera-shop-0-000067#3, camera-shop-0-000080#7, camera-shop-0-000148#4]
  - rule: IF customer art_filters_on_the_canon, topic closing_3 THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 29
    probability: 0.4362
    alternatives: {not_really_no-at-canon: 0.0902, counter-at-canon: 0.3687, time-at-canon: 0.062, thanks_2-at-canon: 0.0428}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer nikon, topic closing_3 THEN say quite_cheap-at-nikon
    support: 26
    probability: 0.5071
    alternatives: {thanks_2-at-canon: 0.2459, coming-at-canon: 0.209, counter-at-canon: 0.0346, time-at-canon: 0.0034}
    source: compiled
    evidence: [camera-shop-0-000469#18]
  - rule: IF customer version_or_shoot_afternoon, topic closing_3 THEN say how_can_i_help-at-middle
    support: 18
    probability: 0.4214
    alternatives: {anything_else-at-sony: 0.0702, time-at-canon: 0.1825, thanks_2-at-canon: 0.1747, coming-at-canon: 0.1512}
    source: compiled
    evidence: [camera-shop-0-001684#5]
  - rule: IF customer black_3, topic closing_3 THEN say available-at-nikon
    support: 8
    probability: 0.25
    alternatives: {available-at-canon: 0.1562, available-at-sony: 0.1562, available_in_red-at-nikon: 0.1562, time-at-canon: 0.2468}
    source: compiled
    evidence: [camera-shop-0-000002#6, camera-shop-0-000007#12, camera-shop-0-000194#13]
  - rule: IF customer thank_2, topic closing_3 THEN say thanks_2-at-canon
    support: 17
    probability: 0.5062
    alternatives: {coming-at-canon: 0.4308, time-at-canon: 0.0337, counter-at-canon: 0.0294}
    source: compiled
    evidence: [camera-shop-0-000206#8, camera-shop-0-000255#9, camera-shop-0-000394#24]
  - rule: IF customer sony, topic closing_3 THEN say quite_cheap-at-sony
    support: 32
    probability: 0.5209
    alternatives: {counter-at-canon: 0.1738, thanks_2-at-canon: 0.1426, coming-at-canon: 0.1221, time-at-canon: 0.0406}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_point_and_shoot, topic closing_3 THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 25
    probability: 0.383
    alternatives: {not_really_no-at-canon: 0.1532, counter-at-canon: 0.3272, time-at-canon: 0.0783, thanks_2-at-canon: 0.0584}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer sony_2, topic closing_3 THEN say light_2-at-sony
    support: 25
    probability: 0.4852
    alternatives: {time-at-canon: 0.2509, thanks_2-at-canon: 0.1206, coming-at-canon: 0.1063, counter-at-canon: 0.037}
    source: compiled
    evidence: [camera-shop-0-000000#7, camera-shop-0-000054#4, camera-shop-0-000081#7]
  - rule: IF customer bulb_mode, topic closing_3 THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.2857
    alternatives: {not_really_no-at-sony: 0.2143, equipped-at-canon: 0.1786, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1786, time-at-canon: 0.0948}
    source: compiled
    evidence: [camera-shop-0-000027#3, camera-shop-0-000086#26, camera-shop-0-000105#10]
  - rule: IF customer more_available, topic closing_3 THEN say want_the_nikon_it_is_available-at-nikon
    support: 26
    probability: 0.5069
    alternatives: {thanks_2-at-canon: 0.1945, coming-at-canon: 0.1667, counter-at-canon: 0.0788, time-at-canon: 0.0531}
    source: compiled
    evidence: [camera-shop-0-000007#17, camera-shop-0-000049#15, camera-shop-0-000067#8]
  - rule: IF customer heavy_is_the_nikon, topic closing_3 THEN say light_2-at-nikon
    support: 25
    probability: 0.5521
    alternatives: {counter-at-canon: 0.3843, time-at-canon: 0.0394, thanks_2-at-canon: 0.0121, coming-at-canon: 0.012}
    source: compiled
    evidence: [camera-shop-0-000005#12, camera-shop-0-000117#5, camera-shop-0-000147#9]
  - rule: IF customer how_autofocus_sony, topic closing_3 THEN say equipped_with_many_autofocus_points-at-sony
    support: 28
    probability: 0.5015
    alternatives: {counter-at-canon: 0.2352, thanks_2-at-canon: 0.1307, coming-at-canon: 0.1121, time-at-canon: 0.0205}
    source: compiled
    evidence: [camera-shop-0-000040#7, camera-shop-0-000047#3, camera-shop-0-000108#10]
  - rule: IF customer camera_mirrorless, topic closing_3 THEN say how_can_i_help-at-middle
    support: 6
    probability: 0.4
    alternatives: {not_really_no-at-nikon: 0.2, mirrorless_camera-at-sony: 0.1333, no_it_is_not_a_mirrorless_camera-at-canon: 0.1333, counter-at-canon: 0.0405}
    source: compiled
    evidence: [camera-shop-0-000038#5, camera-shop-0-000082#8, camera-shop-0-000138#1]
  - rule: IF customer much, topic closing_3 THEN say thanks_2-at-canon
    support: 27
    probability: 0.5361
    alternatives: {coming-at-canon: 0.4556, counter-at-canon: 0.0018, time-at-canon: 0.0004}
    source: compiled
    evidence: [camera-shop-0-000248#10, camera-shop-0-000415#12, camera-shop-0-001484#13]
  - rule: IF customer bulb, topic closing_3 THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 12
    probability: 0.4602
    alternatives: {equipped-at-canon: 0.2685, not_really_no-at-sony: 0.1151, time-at-canon: 0.1241, thanks_2-at-canon: 0.0322}
    source: compiled
    evidence: [camera-shop-0-000244#9, camera-shop-0-000245#5, camera-shop-0-000320#8]
  - rule: IF customer canon, topic closing_3 THEN say quite_heavy-at-canon
    support: 19
    probability: 0.5067
    alternatives: {counter-at-canon: 0.3925, time-at-canon: 0.078, coming-at-canon: 0.012, thanks_2-at-canon: 0.0108}
    source: compiled
    evidence: [camera-shop-0-000014#8, camera-shop-0-000098#6, camera-shop-0-000103#6]
  - rule: IF customer can_that_one_do_long_exposure, topic closing_3 THEN say able_to_do_long_exposures_one-at-sony
    support: 11
    probability: 0.3979
    alternatives: {able_to_do_long_exposures_one-at-canon: 0.2532, no_it_is_not_able_to_do_long_exposures-at-nikon: 0.0723, thanks_2-at-canon: 0.1488, coming-at-canon: 0.1278}
    source: compiled
    evidence: [camera-shop-0-000026#4, camera-shop-0-000054#6, camera-shop-0-000062#20]
  - rule: IF customer dslr, topic closing_3 THEN say dslr_one-at-canon
    support: 11
    probability: 0.3877
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.141, no_it_is_not_a_dslr-at-nikon: 0.0705, not_really_no-at-sony: 0.0705, thanks_2-at-canon: 0.3302}
    source: compiled
    evidence: [camera-shop-0-000802#7]
  - rule: IF customer come_in_silver_3, topic closing_3 THEN say available_silver-at-nikon
    support: 15
    probability: 0.3872
    alternatives: {available_silver-at-sony: 0.1549, counter-at-canon: 0.2597, time-at-canon: 0.1538, thanks_2-at-canon: 0.0444}
    source: compiled
    evidence: [camera-shop-0-000005#13, camera-shop-0-000159#4, camera-shop-0-000185#8]
  - rule: IF customer can_the_canon_eos_do_beauty_retouching, topic closing_3 THEN say no_not_equipped_with_glamour_retouch_effects-at-canon
    support: 16
    probability: 0.3856
    alternatives: {not_really_no-at-canon: 0.1446, counter-at-canon: 0.3554, time-at-canon: 0.0646, thanks_2-at-canon: 0.0499}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer modes_on_the_eos, topic closing_3 THEN say no_not_full_of_preset_modes-at-canon
    support: 13
    probability: 0.3867
    alternatives: {not_really_no-at-canon: 0.1487, one_is_full_of_preset_modes-at-sony: 0.0595, counter-at-canon: 0.2579, thanks_2-at-canon: 0.1472}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer canon_a_dslr, topic closing_3 THEN say dslr_one-at-canon
    support: 23
    probability: 0.5064
    alternatives: {counter-at-canon: 0.2944, time-at-canon: 0.1658, coming-at-canon: 0.0174, thanks_2-at-canon: 0.016}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer weigh_a_lot_2, topic closing_3 THEN say quite_heavy-at-canon
    support: 9
    probability: 0.3711
    alternatives: {not_really_no-at-sony: 0.2474, no_it_is_not_quite_heavy-at-sony: 0.1237, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.1237, time-at-canon: 0.134}
    source: compiled
    evidence: [camera-shop-0-000021#6, camera-shop-0-000123#9, camera-shop-0-000282#4]
  - rule: IF customer sony_full_manual_control, topic closing_3 THEN say fully_manual_if_you_want-at-sony
    support: 22
    probability: 0.502
    alternatives: {counter-at-canon: 0.4101, time-at-canon: 0.0525, thanks_2-at-canon: 0.018, coming-at-canon: 0.0173}
    source: compiled
    evidence: [camera-shop-0-000051#5, camera-shop-0-000052#20, camera-shop-0-000460#3]
  - rule: IF customer much_2, topic closing_3 THEN say thanks_2-at-canon
    support: 11
    probability: 0.5232
    alternatives: {coming-at-canon: 0.4449, time-at-canon: 0.0218, counter-at-canon: 0.0102}
    source: compiled
    evidence: [camera-shop-0-000536#11, camera-shop-0-001105#34, camera-shop-0-001997#4]
  - rule: IF customer come_in_different_colors_2, topic closing_3 THEN say not_really_no-at-canon
    support: 8
    probability: 0.3057
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.2293, no_not_available_in_lots_of_colors-at-sony: 0.2293, time-at-canon: 0.1555, thanks_2-at-canon: 0.0802}
    source: compiled
    evidence: [camera-shop-0-000010#11, camera-shop-0-000027#4, camera-shop-0-000107#8]
  - rule: IF customer thank_3, topic closing_3 THEN say thanks_2-at-canon
    support: 20
    probability: 0.5259
    alternatives: {coming-at-canon: 0.447, counter-at-canon: 0.0248, time-at-canon: 0.0024}
    source: compiled
    evidence: [camera-shop-0-000119#13, camera-shop-0-000430#15, camera-shop-0-000752#5]
  - rule: IF customer subject, topic closing_3 THEN say anything_else-at-nikon
    support: 2
    probability: 0.2235
    alternatives: {how_can_i_help-at-middle: 0.2235, let-at-middle: 0.2235, counter-at-canon: 0.2093, thanks_2-at-canon: 0.1201}
    source: compiled
    evidence: [camera-shop-0-000040#3, camera-shop-0-000160#6, camera-shop-0-000176#4]
  - rule: IF customer what_but_nikon, topic closing_3 THEN say how_can_i_help-at-middle
    support: 10
    probability: 0.7444
    alternatives: {nikon_3-at-nikon: 0.1489, time-at-canon: 0.0897, coming-at-canon: 0.0098, thanks_2-at-canon: 0.0071}
    source: compiled
    evidence: [camera-shop-0-000052#1, camera-shop-0-000106#1, camera-shop-0-000194#23]
  - rule: IF customer nikon_come_in_red, topic closing_3 THEN say available_in_red-at-nikon
    support: 13
    probability: 0.42
    alternatives: {no_it_is_not_available_in_red-at-sony: 0.0646, not_really_no-at-sony: 0.0646, counter-at-canon: 0.2711, time-at-canon: 0.1797}
    source: compiled
    evidence: [camera-shop-0-000042#6, camera-shop-0-000114#4, camera-shop-0-000176#3]
  - rule: IF customer can_i_get_this_nikon, topic closing_3 THEN say available-at-nikon
    support: 12
    probability: 0.5099
    alternatives: {counter-at-canon: 0.318, time-at-canon: 0.1246, thanks_2-at-canon: 0.0241, coming-at-canon: 0.0234}
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer sony_mirrorless, topic closing_3 THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.614
    alternatives: {counter-at-canon: 0.3129, time-at-canon: 0.0392, thanks_2-at-canon: 0.0175, coming-at-canon: 0.0164}
    source: compiled
    evidence: [camera-shop-0-000044#6, camera-shop-0-000190#12, camera-shop-0-000221#17]
  - rule: IF customer sony_come_in_pink, topic closing_3 THEN say no_it_is_not_available_in_pink-at-sony
    support: 9
    probability: 0.3162
    alternatives: {available_in_pink-at-nikon: 0.1406, no_it_is_not_available_in_pink-at-canon: 0.0703, time-at-canon: 0.246, counter-at-canon: 0.227}
    source: compiled
    evidence: [camera-shop-0-000128#3, camera-shop-0-000195#3, camera-shop-0-000390#4]
  - rule: IF customer nikon_come_colors, topic closing_3 THEN say available_in_lots_of_colors-at-nikon
    support: 18
    probability: 0.5087
    alternatives: {time-at-canon: 0.2686, counter-at-canon: 0.1938, coming-at-canon: 0.0159, thanks_2-at-canon: 0.013}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer want_to_buy_the_eos, topic closing_3 THEN say counter-at-canon
    support: 14
    probability: 0.9118
    alternatives: {time-at-canon: 0.0779, coming-at-canon: 0.0067, thanks_2-at-canon: 0.0036}
    source: compiled
    evidence: [camera-shop-0-000085#3, camera-shop-0-000115#11, camera-shop-0-000269#7]
  - rule: IF customer art_filters_on_that_one, topic closing_3 THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 6
    probability: 0.2941
    alternatives: {no_it_is_not_full_of_artistic_modes-at-nikon: 0.2451, not_really_no-at-canon: 0.2451, full_of_artistic_modes_which_makes_it_great-at-sony: 0.098, time-at-canon: 0.1176}
    source: compiled
    evidence: [camera-shop-0-000140#4, camera-shop-0-000278#11, camera-shop-0-000390#12]
  - rule: IF customer thank_i_ll_buy, topic closing_3 THEN say counter-at-canon
    support: 11
    probability: 0.772
    alternatives: {thanks_2-at-canon: 0.0855, coming-at-canon: 0.0758, time-at-canon: 0.0666}
    source: compiled
    evidence: [camera-shop-0-000093#13, camera-shop-0-000107#12, camera-shop-0-000809#16]
  - rule: IF customer sony_points_and_shoot, topic closing_3 THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 11
    probability: 0.4046
    alternatives: {not_really_no-at-sony: 0.1104, counter-at-canon: 0.3676, time-at-canon: 0.101, coming-at-canon: 0.0164}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000424#5, camera-shop-0-000605#10]
  - rule: IF customer coolpix_a_dslr, topic closing_3 THEN say no_it_is_not_a_dslr-at-nikon
    support: 13
    probability: 0.4466
    alternatives: {not_really_no-at-nikon: 0.0687, counter-at-canon: 0.4138, time-at-canon: 0.0528, thanks_2-at-canon: 0.0181}
    source: compiled
    evidence: [camera-shop-0-000057#8, camera-shop-0-000320#4, camera-shop-0-000425#6]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want, topic closing_3 THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 8
    probability: 0.2761
    alternatives: {canon_fully_manual_if_you_want-at-canon: 0.2416, counter-at-canon: 0.2396, thanks_2-at-canon: 0.1306, coming-at-canon: 0.1121}
    source: compiled
    evidence: [camera-shop-0-000007#27, camera-shop-0-000060#6, camera-shop-0-000238#20]
  - rule: IF customer able_to_do_long_exposures, topic closing_3 THEN say want_the_canon_it_is_able-at-canon
    support: 5
    probability: 0.3221
    alternatives: {want_the_canon_it_is_able-at-sony: 0.3221, able_to_do_long_exposures_one-at-sony: 0.1933, time-at-canon: 0.0953, thanks_2-at-canon: 0.0673}
    source: compiled
    evidence: [camera-shop-0-000004#6, camera-shop-0-000147#7, camera-shop-0-000187#13]
  - rule: IF customer one_that_is_more_quite, topic closing_3 THEN say canon_is_the_one-at-canon
    support: 9
    probability: 0.3253
    alternatives: {want_quite_cheap-at-nikon: 0.1446, sony_is_the_one-at-sony: 0.0723, thanks_2-at-canon: 0.2471, coming-at-canon: 0.2107}
    source: compiled
    evidence: [camera-shop-0-000094#8, camera-shop-0-000184#8, camera-shop-0-000213#13]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic closing_3 THEN say no_it_is_not_a_mirrorless_camera-at-canon
    support: 7
    probability: 0.3837
    alternatives: {not_really_no-at-canon: 0.1645, counter-at-canon: 0.3559, time-at-canon: 0.0504, thanks_2-at-canon: 0.0455}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer points, topic closing_3 THEN say how_can_i_help-at-middle
    support: 7
    probability: 0.3914
    alternatives: {thanks_2-at-sony: 0.1118, thanks_2-at-canon: 0.2651, coming-at-canon: 0.2253, counter-at-canon: 0.0064}
    source: compiled
    evidence: [camera-shop-0-000006#1, camera-shop-0-000012#1, camera-shop-0-000030#1]
  - rule: IF customer what_colors_does_this_canon_come, topic closing_3 THEN say no_not_available_in_lots_of_colors-at-canon
    support: 9
    probability: 0.3684
    alternatives: {not_really_no-at-canon: 0.1637, counter-at-canon: 0.2869, time-at-canon: 0.1323, thanks_2-at-canon: 0.0487}
    source: compiled
    evidence: [camera-shop-0-000094#13, camera-shop-0-000192#8, camera-shop-0-000556#20]
  - rule: IF customer sony_come, topic closing_3 THEN say available_in_white-at-sony
    support: 10
    probability: 0.5093
    alternatives: {counter-at-canon: 0.2943, time-at-canon: 0.1657, coming-at-canon: 0.016, thanks_2-at-canon: 0.0147}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000082#6, camera-shop-0-000088#8]
  - rule: IF customer can_i_control_everything_manually_on_the_nikon, topic closing_3 THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 9
    probability: 0.4581
    alternatives: {not_really_no-at-nikon: 0.1018, counter-at-canon: 0.158, time-at-canon: 0.1515, thanks_2-at-canon: 0.1305}
    source: compiled
    evidence: [camera-shop-0-000464#3, camera-shop-0-000504#5, camera-shop-0-000539#7]
  - rule: IF customer something_equipped_with_many_autofocus_points, topic closing_3 THEN say equipped_with_many_autofocus_points_sony-at-sony
    support: 5
    probability: 0.3434
    alternatives: {want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon: 0.206, equipped_with_many_autofocus_points_sony-at-nikon: 0.1374, coming-at-canon: 0.3116, counter-at-canon: 0.0016}
    source: compiled
    evidence: [camera-shop-0-001211#10]
  - rule: IF customer purple, topic closing_3 THEN say available_in_purple-at-nikon
    support: 9
    probability: 0.5085
    alternatives: {counter-at-canon: 0.2965, time-at-canon: 0.1448, thanks_2-at-canon: 0.0254, coming-at-canon: 0.0248}
    source: compiled
    evidence: [camera-shop-0-000007#41, camera-shop-0-000026#13, camera-shop-0-000112#3]
  - rule: IF customer something_great_at_high_iso_instead, topic closing_3 THEN say canon_is_the_one_that_is_great_at_high_iso-at-canon
    support: 6
    probability: 0.3521
    alternatives: {great_at_high_iso-at-canon: 0.176, counter-at-canon: 0.3358, time-at-canon: 0.0805, thanks_2-at-canon: 0.0555}
    source: compiled
    evidence: [camera-shop-0-000452#3, camera-shop-0-000455#4, camera-shop-0-000519#21]
  - rule: IF customer nikon_have_artistic_modes, topic closing_3 THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 8
    probability: 0.6846
    alternatives: {not_really_no-at-nikon: 0.1711, time-at-canon: 0.0776, thanks_2-at-canon: 0.0343, coming-at-canon: 0.0324}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer shot_photos_canon, topic closing_3 THEN say thanks_2-at-canon
    support: 3
    probability: 0.524
    alternatives: {coming-at-canon: 0.4455, counter-at-canon: 0.0179, time-at-canon: 0.0126}
    source: compiled
    evidence: [camera-shop-0-000276#8]
  - rule: IF customer nikon_2, topic closing_3 THEN say no_it_is_not_on_the_expensive_side-at-nikon
    support: 5
    probability: 0.3598
    alternatives: {no_unfortunately_this_one_is_not-at-nikon: 0.1439, thanks_2-at-canon: 0.2549, coming-at-canon: 0.2167, counter-at-canon: 0.0247}
    source: compiled
    evidence: [camera-shop-0-000040#4, camera-shop-0-000257#14, camera-shop-0-000440#3]
  - rule: IF customer tell_he_about, topic closing_3 THEN say sony_3-at-sony
    support: 5
    probability: 0.2842
    alternatives: {nikon_3-at-nikon: 0.2273, time-at-canon: 0.2326, counter-at-canon: 0.2304, coming-at-canon: 0.0255}
    source: compiled
    evidence: [camera-shop-0-000569#3, camera-shop-0-000595#3, camera-shop-0-000657#4]
  - rule: IF customer one_expensive_side, topic closing_3 THEN say expensive_side-at-canon
    support: 5
    probability: 0.341
    alternatives: {want_the_canon_it_is_on_the_expensive_side-at-canon: 0.341, coming-at-canon: 0.304, counter-at-canon: 0.0122, time-at-canon: 0.0017}
    source: compiled
    evidence: [camera-shop-0-000001#7, camera-shop-0-000088#21, camera-shop-0-000464#4]
  - rule: IF customer nikon_mirrorless, topic closing_3 THEN say no_it_is_not_a_mirrorless_camera-at-nikon
    support: 9
    probability: 0.6065
    alternatives: {not_really_no-at-nikon: 0.2695, time-at-canon: 0.0671, thanks_2-at-canon: 0.0292, coming-at-canon: 0.0277}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer heavy, topic closing_3 THEN say quite_heavy-at-canon
    support: 5
    probability: 0.6106
    alternatives: {no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.2442, time-at-canon: 0.0947, thanks_2-at-canon: 0.0254, coming-at-canon: 0.025}
    source: compiled
    evidence: [camera-shop-0-000170#7, camera-shop-0-000258#7, camera-shop-0-000680#12]
  - rule: IF customer how_heavy_is_the_canon, topic closing_3 THEN say no_not_very_light-at-canon
    support: 6
    probability: 0.4072
    alternatives: {not_really_no-at-canon: 0.1357, counter-at-canon: 0.36, time-at-canon: 0.0575, thanks_2-at-canon: 0.0395}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer canon_have_bulb, topic closing_3 THEN say equipped-at-canon
    support: 10
    probability: 0.5032
    alternatives: {counter-at-canon: 0.3882, time-at-canon: 0.0635, thanks_2-at-canon: 0.0233, coming-at-canon: 0.0218}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer nikon_bulb, topic closing_3 THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.5025
    alternatives: {time-at-canon: 0.1468, thanks_2-at-canon: 0.1279, counter-at-canon: 0.1114, coming-at-canon: 0.1114}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer come, topic closing_3 THEN say thanks_2-at-canon
    support: 2
    probability: 0.532
    alternatives: {coming-at-canon: 0.4522, counter-at-canon: 0.0092, time-at-canon: 0.0066}
    source: compiled
    evidence: [camera-shop-0-001010#5, camera-shop-0-001507#21]
  - rule: IF customer thank_which, topic closing_3 THEN say thanks_2-at-canon
    support: 10
    probability: 0.5361
    alternatives: {coming-at-canon: 0.4555, counter-at-canon: 0.0018, time-at-canon: 0.0004}
    source: compiled
    evidence: [camera-shop-0-001165#15, camera-shop-0-001276#4, camera-shop-0-001457#16]
  - rule: IF customer can_long_exposure_2, topic closing_3 THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 7
    probability: 0.6253
    alternatives: {not_really_no-at-nikon: 0.268, time-at-canon: 0.0607, thanks_2-at-canon: 0.0232, coming-at-canon: 0.0228}
    source: compiled
    evidence: [camera-shop-0-000059#7, camera-shop-0-000448#11, camera-shop-0-000652#3]
  - rule: IF customer thank_about, topic closing_3 THEN say thanks_2-at-canon
    support: 4
    probability: 0.3731
    alternatives: {coming-at-canon: 0.3213, time-at-canon: 0.2834, counter-at-canon: 0.0222}
    source: compiled
    evidence: [camera-shop-0-000414#15]
  - rule: IF customer one_that_is_more_full_modes, topic closing_3 THEN say sony_full_modes-at-sony
    support: 6
    probability: 0.5099
    alternatives: {thanks_2-at-canon: 0.2325, coming-at-canon: 0.1976, counter-at-canon: 0.0372, time-at-canon: 0.0227}
    source: compiled
    evidence: [camera-shop-0-000194#12, camera-shop-0-000448#10, camera-shop-0-000581#18]
  - rule: IF customer camera_expensive, topic closing_3 THEN say expensive_side-at-canon
    support: 6
    probability: 0.5026
    alternatives: {time-at-canon: 0.2461, thanks_2-at-canon: 0.1042, coming-at-canon: 0.0925, counter-at-canon: 0.0546}
    source: compiled
    evidence: [camera-shop-0-000061#5, camera-shop-0-000331#25, camera-shop-0-000404#17]
  - rule: IF customer sony_have_a_full_frame_sensor, topic closing_3 THEN say no_not_a_full_frame_camera-at-sony
    support: 7
    probability: 0.4009
    alternatives: {not_really_no-at-sony: 0.1145, counter-at-canon: 0.3889, time-at-canon: 0.0748, thanks_2-at-canon: 0.0208}
    source: compiled
    evidence: [camera-shop-0-000428#5, camera-shop-0-000546#3, camera-shop-0-000712#11]
  - rule: IF customer eos_cheap, topic closing_3 THEN say no_it_is_not_quite_cheap-at-canon
    support: 5
    probability: 0.5273
    alternatives: {counter-at-canon: 0.2396, thanks_2-at-canon: 0.1148, coming-at-canon: 0.0983, time-at-canon: 0.02}
    source: compiled
    evidence: [camera-shop-0-000025#11, camera-shop-0-000429#4, camera-shop-0-000682#8]
  - rule: IF customer nikon_coolpix_come_in_pink, topic closing_3 THEN say available_in_pink-at-nikon
    support: 8
    probability: 0.5072
    alternatives: {counter-at-canon: 0.2729, time-at-canon: 0.1941, coming-at-canon: 0.0139, thanks_2-at-canon: 0.0119}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer you, topic closing_3 THEN say thanks_2-at-canon
    support: 3
    probability: 0.5361
    alternatives: {coming-at-canon: 0.4556, counter-at-canon: 0.0034, time-at-canon: 0.0016}
    source: compiled
    evidence: [camera-shop-0-000508#1, camera-shop-0-001118#8, camera-shop-0-001132#8]
  - rule: IF customer canon_eos_pricey, topic closing_3 THEN say expensive_side-at-canon
    support: 7
    probability: 0.5092
    alternatives: {counter-at-canon: 0.3784, thanks_2-at-canon: 0.0426, coming-at-canon: 0.0379, time-at-canon: 0.0319}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000105#21, camera-shop-0-000750#5]
  - rule: IF customer many_outdoors_points, topic closing_3 THEN say equipped_with_many_autofocus_points-at-sony
    support: 4
    probability: 0.5046
    alternatives: {counter-at-canon: 0.3767, time-at-canon: 0.0629, thanks_2-at-canon: 0.029, coming-at-canon: 0.0267}
    source: compiled
    evidence: [camera-shop-0-000505#11, camera-shop-0-000581#17, camera-shop-0-000907#17]
  - rule: IF customer camera_come_in_red, topic closing_3 THEN say no_it_is_not_available_in_red-at-sony
    support: 3
    probability: 0.5101
    alternatives: {counter-at-canon: 0.2795, time-at-canon: 0.1257, thanks_2-at-canon: 0.0443, coming-at-canon: 0.0404}
    source: compiled
    evidence: [camera-shop-0-000038#8, camera-shop-0-000674#8, camera-shop-0-000995#12]
  - rule: IF customer how_much_is_this_canon, topic closing_3 THEN say not_really_no-at-canon
    support: 5
    probability: 0.5121
    alternatives: {counter-at-canon: 0.2897, thanks_2-at-canon: 0.0706, time-at-canon: 0.0657, coming-at-canon: 0.0619}
    source: compiled
    evidence: [camera-shop-0-000042#9, camera-shop-0-000849#5, camera-shop-0-001438#1]
  - rule: IF customer i_2, topic closing_3 THEN say anything_else-at-nikon
    support: 2
    probability: 0.5022
    alternatives: {time-at-canon: 0.1792, thanks_2-at-canon: 0.13, coming-at-canon: 0.1135, counter-at-canon: 0.075}
    source: compiled
    evidence: [camera-shop-0-000232#4, camera-shop-0-000526#13, camera-shop-0-001324#21]
  - rule: IF customer point_any_shoot, topic closing_3 THEN say point_and_shoot_camera-at-nikon
    support: 3
    probability: 0.5066
    alternatives: {counter-at-canon: 0.3992, time-at-canon: 0.073, coming-at-canon: 0.011, thanks_2-at-canon: 0.0103}
    source: compiled
    evidence: [camera-shop-0-000816#11, camera-shop-0-001520#20, camera-shop-0-001534#4]
  - rule: IF customer can_this_do_dog_exposure, topic closing_3 THEN say able_to_do_long_exposures_one-at-sony
    support: 2
    probability: 0.5033
    alternatives: {counter-at-canon: 0.4182, time-at-canon: 0.051, thanks_2-at-canon: 0.0138, coming-at-canon: 0.0137}
    source: compiled
    evidence: [camera-shop-0-000066#8, camera-shop-0-000556#8, camera-shop-0-000926#1]
  - rule: IF customer thank_you_everyday_much, topic closing_3 THEN say thanks_2-at-canon
    support: 3
    probability: 0.5303
    alternatives: {coming-at-canon: 0.4507, counter-at-canon: 0.0019, time-at-canon: 0.0018}
    source: compiled
    evidence: [camera-shop-0-000590#14, camera-shop-0-001288#7, camera-shop-0-001350#19]
  - rule: IF customer ll_think_over, topic closing_3 THEN say time-at-canon
    support: 5
    probability: 0.9191
    alternatives: {counter-at-canon: 0.0659, coming-at-canon: 0.0143, thanks_2-at-canon: 0.0007}
    source: compiled
    evidence: [camera-shop-0-000028#17, camera-shop-0-000414#14, camera-shop-0-001286#17]
  - rule: IF customer sony_come_in_black, topic closing_3 THEN say available-at-sony
    support: 5
    probability: 0.5101
    alternatives: {counter-at-canon: 0.2561, time-at-canon: 0.1736, thanks_2-at-canon: 0.0306, coming-at-canon: 0.0296}
    source: compiled
    evidence: [camera-shop-0-000086#19, camera-shop-0-000134#2, camera-shop-0-000194#21]
  - rule: IF silence, topic closing_3 THEN say wait-at-counter
    support: 4387
    probability: 0.6739
    alternatives: {time-at-canon: 0.0031, thanks_2-at-canon: 0.0029, counter-at-canon: 0.0027, coming-at-canon: 0.0025}
    source: compiled
    evidence: [camera-shop-0-000001#11, camera-shop-0-000008#11, camera-shop-0-000009#14]
  - rule: IF unknown, topic closing_3 THEN say thanks_2-at-canon
    support: 137
    probability: 0.3073
    alternatives: {coming-at-canon: 0.2654, time-at-canon: 0.2559, counter-at-canon: 0.1667}
    source: compiled
    evidence: [camera-shop-0-000024#7, camera-shop-0-000033#3, camera-shop-0-000036#4]
  # topic closing_2
  - rule: IF customer family_pictures, topic closing_2 THEN say let-at-middle
    support: 683
    probability: 0.3704
    alternatives: {let-at-counter: 0.1025, counter-at-nikon: 0.2149, thanks_2-at-nikon: 0.1998, time-at-nikon: 0.1124}
    source: compiled
    evidence: [camera-shop-0-000189#5, camera-shop-0-000189#6, camera-shop-0-000567#8]
  - rule: IF customer thank, topic closing_2 THEN say thanks_2-at-nikon
    support: 1127
    probability: 0.6415
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3451, counter-at-nikon: 0.003, time-at-nikon: 0.0014}
    source: compiled
    evidence: [camera-shop-0-000002#11, camera-shop-0-000003#5, camera-shop-0-000005#16]
  - rule: IF customer hi_or_hello, topic closing_2 THEN say how_can_i_help-at-middle
    support: 1069
    probability: 0.4845
    alternatives: {time-at-nikon: 0.2121, counter-at-nikon: 0.1338, thanks_2-at-nikon: 0.1101, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0595}
    source: compiled
    evidence: [camera-shop-0-000180#6, camera-shop-0-000191#5, camera-shop-0-000380#7]
  - rule: IF customer think_about, topic closing_2 THEN say time-at-nikon
    support: 715
    probability: 0.9028
    alternatives: {counter-at-nikon: 0.0785, thanks_2-at-nikon: 0.0111, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0076}
    source: compiled
    evidence: [camera-shop-0-000005#15, camera-shop-0-000020#4, camera-shop-0-000045#20]
  - rule: IF customer huh_or_see, topic closing_2 THEN say anything_else-at-canon
    support: 200
    probability: 0.2217
    alternatives: {anything_else-at-sony: 0.2028, anything_else-at-nikon: 0.1984, counter-at-nikon: 0.2131, thanks_2-at-nikon: 0.164}
    source: compiled
    evidence: [camera-shop-0-000319#5, camera-shop-0-000370#5, camera-shop-0-000975#5]
  - rule: IF customer camera, topic closing_2 THEN say nikon_the_sony_and_the_canon-at-middle
    support: 376
    probability: 0.3967
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.1203, time-at-nikon: 0.2826, thanks_2-at-nikon: 0.1298, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0705}
    source: compiled
    evidence: [camera-shop-0-000000#2, camera-shop-0-000002#3, camera-shop-0-000006#3]
  - rule: IF customer about_the_nikon, topic closing_2 THEN say nikon_3-at-nikon
    support: 277
    probability: 0.462
    alternatives: {time-at-nikon: 0.2708, counter-at-nikon: 0.1941, thanks_2-at-nikon: 0.0473, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0258}
    source: compiled
    evidence: [camera-shop-0-001764#5, camera-shop-0-001776#9]
  - rule: IF customer about, topic closing_2 THEN say canon_2-at-canon
    support: 287
    probability: 0.4695
    alternatives: {counter-at-nikon: 0.2255, time-at-nikon: 0.1924, thanks_2-at-nikon: 0.073, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0396}
    source: compiled
    evidence: [camera-shop-0-000000#3, camera-shop-0-000028#15, camera-shop-0-000029#2]
  - rule: IF customer thank_much_or_excuse_or_snapshots, topic closing_2 THEN say thanks_2-at-nikon
    support: 39
    probability: 0.4753
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2559, counter-at-nikon: 0.1366, time-at-nikon: 0.1221}
    source: compiled
    evidence: [camera-shop-0-000003#4, camera-shop-0-000456#10, camera-shop-0-000680#17]
  - rule: IF customer about_the_sony, topic closing_2 THEN say sony_3-at-sony
    support: 249
    probability: 0.4692
    alternatives: {counter-at-nikon: 0.2467, time-at-nikon: 0.2042, thanks_2-at-nikon: 0.0518, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0281}
    source: compiled
    evidence: [camera-shop-0-000001#6, camera-shop-0-000004#8, camera-shop-0-000008#4]
  - rule: IF customer point_and_shoot, topic closing_2 THEN say point_and_shoot_camera-at-nikon
    support: 73
    probability: 0.2474
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-sony: 0.2338, no_it_is_not_a_point_and_shoot_camera-at-canon: 0.1593, not_really_no-at-sony: 0.1389, time-at-nikon: 0.2206}
    source: compiled
    evidence: [camera-shop-0-000002#8, camera-shop-0-000007#9, camera-shop-0-000007#14]
  - rule: IF customer how_autofocus, topic closing_2 THEN say equipped_with_many_autofocus_points-at-nikon
    support: 70
    probability: 0.2385
    alternatives: {equipped_with_many_autofocus_points-at-sony: 0.2317, no_it_is_not_equipped_with_many_autofocus_points-at-canon: 0.2113, not_really_no-at-canon: 0.1534, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.165}
    source: compiled
    evidence: [camera-shop-0-000004#4, camera-shop-0-000005#10, camera-shop-0-000007#13]
  - rule: IF customer retouch, topic closing_2 THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 64
    probability: 0.2524
    alternatives: {no_not_equipped_with_glamour_retouch_effects-at-sony: 0.2168, no_not_equipped_with_glamour_retouch_effects-at-canon: 0.2011, not_really_no-at-canon: 0.1222, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2075}
    source: compiled
    evidence: [camera-shop-0-000833#36, camera-shop-0-001083#9, camera-shop-0-001612#4]
  - rule: IF customer iso, topic closing_2 THEN say great_at_high_iso-at-canon
    support: 63
    probability: 0.3208
    alternatives: {no_it_is_not_great_at_high_iso-at-sony: 0.1986, no_it_is_not_great_at_high_iso-at-nikon: 0.1528, not_really_no-at-sony: 0.1324, counter-at-nikon: 0.1954}
    source: compiled
    evidence: [camera-shop-0-000419#10, camera-shop-0-001564#6]
  - rule: IF customer ll, topic closing_2 THEN say counter-at-nikon
    support: 177
    probability: 0.9093
    alternatives: {time-at-nikon: 0.0782, thanks_2-at-nikon: 0.0083, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0041}
    source: compiled
    evidence: [camera-shop-0-000002#10, camera-shop-0-000021#12, camera-shop-0-000026#15]
  - rule: IF customer artistic_modes, topic closing_2 THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 53
    probability: 0.3232
    alternatives: {full_of_artistic_modes_which_makes_it_great-at-sony: 0.2134, no_it_is_not_full_of_artistic_modes-at-canon: 0.189, not_really_no-at-canon: 0.128, time-at-nikon: 0.1227}
    source: compiled
    evidence: [camera-shop-0-000001#8, camera-shop-0-000007#34, camera-shop-0-000014#4]
  - rule: IF customer one, topic closing_2 THEN say not_really_no-at-nikon
    support: 39
    probability: 0.4062
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2354, time-at-nikon: 0.1631, counter-at-nikon: 0.1551}
    source: compiled
    evidence: [camera-shop-0-000699#5]
  - rule: IF customer can_long_exposure, topic closing_2 THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 56
    probability: 0.3043
    alternatives: {able_to_do_long_exposures_one-at-canon: 0.2391, able_to_do_long_exposures_one-at-sony: 0.2391, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1736, time-at-nikon: 0.044}
    source: compiled
    evidence: [camera-shop-0-000028#9, camera-shop-0-000044#4, camera-shop-0-000058#9]
  - rule: IF customer ll_canon, topic closing_2 THEN say counter-at-nikon
    support: 152
    probability: 0.9031
    alternatives: {time-at-nikon: 0.0767, thanks_2-at-nikon: 0.0133, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0068}
    source: compiled
    evidence: [camera-shop-0-000071#8, camera-shop-0-000569#6, camera-shop-0-000929#7]
  - rule: IF customer look, topic closing_2 THEN say let_me_know-at-middle
    support: 105
    probability: 0.3851
    alternatives: {let_me_know-at-counter: 0.0843, thanks_2-at-nikon: 0.3395, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1828, counter-at-nikon: 0.0083}
    source: compiled
    evidence: [camera-shop-0-001656#5]
  - rule: IF customer come_in_purple, topic closing_2 THEN say available_in_purple-at-nikon
    support: 38
    probability: 0.2452
    alternatives: {no_it_is_not_available-at-canon: 0.2452, no_it_is_not_available-at-sony: 0.2, not_really_no-at-sony: 0.1161, counter-at-nikon: 0.0972}
    source: compiled
    evidence: [camera-shop-0-000231#3, camera-shop-0-000238#17, camera-shop-0-001490#10]
  - rule: IF customer buy, topic closing_2 THEN say counter-at-nikon
    support: 135
    probability: 0.9148
    alternatives: {time-at-nikon: 0.0763, thanks_2-at-nikon: 0.0061, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0029}
    source: compiled
    evidence: [camera-shop-0-001375#10, camera-shop-0-001959#8]
  - rule: IF customer no_idea_yet_or_not_sure, topic closing_2 THEN say thanks_2-at-nikon
    support: 8
    probability: 0.3552
    alternatives: {counter-at-nikon: 0.2662, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1914, time-at-nikon: 0.1872}
    source: compiled
    evidence: [camera-shop-0-000307#8, camera-shop-0-000678#6, camera-shop-0-000758#8]
  - rule: IF customer light, topic closing_2 THEN say light_2-at-sony
    support: 39
    probability: 0.284
    alternatives: {light_2-at-nikon: 0.233, no_not_very_light-at-canon: 0.2039, not_really_no-at-canon: 0.1529, time-at-nikon: 0.1262}
    source: compiled
    evidence: [camera-shop-0-000002#5, camera-shop-0-000022#28, camera-shop-0-000038#9]
  - rule: IF customer preset_modes, topic closing_2 THEN say one_is_full_of_preset_modes-at-sony
    support: 45
    probability: 0.2944
    alternatives: {one_is_full_of_preset_modes-at-nikon: 0.2814, not_really_no-at-canon: 0.1112, no_not_full_of_preset_modes-at-canon: 0.1047, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2084}
    source: compiled
    evidence: [camera-shop-0-000006#6, camera-shop-0-000026#5, camera-shop-0-000049#6]
  - rule: IF customer control_manually_on_this_one, topic closing_2 THEN say fully_manual_if_you_want-at-canon
    support: 45
    probability: 0.3169
    alternatives: {no_not_fully_manual_if_you_want-at-nikon: 0.3099, fully_manual_if_you_want-at-sony: 0.2676, thanks_2-at-nikon: 0.0522, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0298}
    source: compiled
    evidence: [camera-shop-0-000005#14, camera-shop-0-000013#4, camera-shop-0-000016#10]
  - rule: IF customer come_in_pink, topic closing_2 THEN say available_in_pink-at-nikon
    support: 38
    probability: 0.2808
    alternatives: {no_it_is_not_available_in_pink-at-canon: 0.2217, no_it_is_not_available_in_pink-at-sony: 0.1773, not_really_no-at-sony: 0.1109, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2093}
    source: compiled
    evidence: [camera-shop-0-000007#21, camera-shop-0-000029#9, camera-shop-0-000045#10]
  - rule: IF customer scene_modes, topic closing_2 THEN say no_not_full_of_preset_modes-at-canon
    support: 45
    probability: 0.2901
    alternatives: {one_is_full_of_preset_modes-at-sony: 0.2127, one_is_full_of_preset_modes-at-nikon: 0.2063, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2396, counter-at-nikon: 0.0513}
    source: compiled
    evidence: [camera-shop-0-000007#20, camera-shop-0-000022#23, camera-shop-0-000028#5]
  - rule: IF customer full_frame_sensor, topic closing_2 THEN say no_not_a_full_frame_camera-at-sony
    support: 38
    probability: 0.3095
    alternatives: {full_frame_camera-at-canon: 0.2036, no_not_a_full_frame_camera-at-nikon: 0.1873, not_really_no-at-sony: 0.0896, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.21}
    source: compiled
    evidence: [camera-shop-0-000029#4, camera-shop-0-000039#6, camera-shop-0-000049#16]
  - rule: IF customer help_or_high_or_osaka, topic closing_2 THEN say time-at-nikon
    support: 17
    probability: 0.6784
    alternatives: {thanks_2-at-nikon: 0.1319, counter-at-nikon: 0.1175, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0722}
    source: compiled
    evidence: [camera-shop-0-000017#2, camera-shop-0-000631#3, camera-shop-0-000924#15]
  - rule: IF customer expensive_or_sony, topic closing_2 THEN say counter-at-nikon
    support: 6
    probability: 0.5327
    alternatives: {thanks_2-at-nikon: 0.2043, time-at-nikon: 0.1526, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1104}
    source: compiled
    evidence: [camera-shop-0-000615#10, camera-shop-0-001171#11]
  - rule: IF customer red, topic closing_2 THEN say no_it_is_not_available_in_red-at-canon
    support: 27
    probability: 0.25
    alternatives: {available_in_red-at-nikon: 0.2222, no_it_is_not_available_in_red-at-sony: 0.2222, not_really_no-at-canon: 0.1389, thanks_2-at-nikon: 0.0821}
    source: compiled
    evidence: [camera-shop-0-000007#32, camera-shop-0-000042#17, camera-shop-0-000049#17]
  - rule: IF customer come_in_silver, topic closing_2 THEN say available_silver-at-sony
    support: 34
    probability: 0.2701
    alternatives: {available_silver-at-nikon: 0.2384, no_not_available_in_silver-at-canon: 0.1987, thanks_2-at-nikon: 0.1827, time-at-nikon: 0.1102}
    source: compiled
    evidence: [camera-shop-0-000007#8, camera-shop-0-000007#26, camera-shop-0-000022#21]
  - rule: IF customer come_in_white, topic closing_2 THEN say no_not_available_in_white-at-nikon
    support: 32
    probability: 0.3441
    alternatives: {no_not_available_in_white-at-canon: 0.1935, available_in_white-at-sony: 0.172, not_really_no-at-canon: 0.1183, thanks_2-at-nikon: 0.0948}
    source: compiled
    evidence: [camera-shop-0-000029#11, camera-shop-0-000045#14, camera-shop-0-000108#3]
  - rule: IF customer can_i_control_everything_manually, topic closing_2 THEN say fully_manual_if_you_want-at-sony
    support: 35
    probability: 0.3321
    alternatives: {fully_manual_if_you_want-at-canon: 0.2277, not_really_no-at-nikon: 0.2277, no_not_fully_manual_if_you_want-at-nikon: 0.1044, time-at-nikon: 0.108}
    source: compiled
    evidence: [camera-shop-0-000005#6, camera-shop-0-000049#4, camera-shop-0-000091#6]
  - rule: IF customer canon_eos, topic closing_2 THEN say expensive_side-at-canon
    support: 12
    probability: 0.3636
    alternatives: {available-at-canon: 0.1515, thanks_2-at-nikon: 0.1952, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1075, time-at-nikon: 0.0816}
    source: compiled
    evidence: [camera-shop-0-000002#7, camera-shop-0-000094#10, camera-shop-0-000094#12]
  - rule: IF customer modes, topic closing_2 THEN say not_really_no-at-canon
    support: 34
    probability: 0.4359
    alternatives: {one_is_full_of_preset_modes-at-nikon: 0.1795, one_is_full_of_preset_modes-at-sony: 0.1154, no_not_full_of_preset_modes-at-canon: 0.1026, time-at-nikon: 0.1099}
    source: compiled
    evidence: [camera-shop-0-000001#5, camera-shop-0-000029#3, camera-shop-0-000077#16]
  - rule: IF customer how_much, topic closing_2 THEN say quite_cheap-at-nikon
    support: 21
    probability: 0.2618
    alternatives: {no_it_is_not_quite_cheap-at-canon: 0.187, quite_cheap-at-sony: 0.1745, not_really_no-at-canon: 0.1496, thanks_2-at-nikon: 0.2272}
    source: compiled
    evidence: [camera-shop-0-000289#5, camera-shop-0-000292#4]
  - rule: IF customer dslr_camera, topic closing_2 THEN say no_it_is_not_a_dslr-at-sony
    support: 18
    probability: 0.2466
    alternatives: {not_really_no-at-sony: 0.2192, dslr_one-at-canon: 0.1918, no_it_is_not_a_dslr-at-nikon: 0.1918, thanks_2-at-nikon: 0.1096}
    source: compiled
    evidence: [camera-shop-0-000007#31, camera-shop-0-000010#9, camera-shop-0-000052#8]
  - rule: IF customer black, topic closing_2 THEN say available-at-canon
    support: 34
    probability: 0.3109
    alternatives: {available-at-nikon: 0.2651, available-at-sony: 0.1371, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2172, counter-at-nikon: 0.0696}
    source: compiled
    evidence: [camera-shop-0-000668#6]
  - rule: IF customer one_2, topic closing_2 THEN say quite_cheap-at-sony
    support: 29
    probability: 0.2803
    alternatives: {no_it_is_not_quite_cheap-at-canon: 0.1836, not_really_no-at-canon: 0.1546, quite_cheap-at-nikon: 0.145, thanks_2-at-nikon: 0.2365}
    source: compiled
    evidence: [camera-shop-0-000021#11, camera-shop-0-000048#4, camera-shop-0-000079#14]
  - rule: IF customer mirrorless_cameras, topic closing_2 THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.2352
    alternatives: {no_it_is_not_a_mirrorless_camera-at-nikon: 0.2228, no_it_is_not_a_mirrorless_camera-at-canon: 0.1857, not_really_no-at-canon: 0.1486, counter-at-nikon: 0.2077}
    source: compiled
    evidence: [camera-shop-0-001192#36]
  - rule: IF customer one_expensive, topic closing_2 THEN say expensive_side-at-canon
    support: 21
    probability: 0.3226
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.1997, no_unfortunately_this_one_is_not-at-sony: 0.1383, no_it_is_not_on_the_expensive_side-at-sony: 0.1229, counter-at-nikon: 0.2164}
    source: compiled
    evidence: [camera-shop-0-000007#30, camera-shop-0-000042#15, camera-shop-0-000077#14]
  - rule: IF customer full_frame, topic closing_2 THEN say full_frame_camera-at-canon
    support: 27
    probability: 0.3439
    alternatives: {no_not_a_full_frame_camera-at-nikon: 0.1656, not_really_no-at-nikon: 0.1656, no_not_a_full_frame_camera-at-sony: 0.1018, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2231}
    source: compiled
    evidence: [camera-shop-0-000818#4]
  - rule: IF customer control_manually_on_the_canon, topic closing_2 THEN say fully_manual_if_you_want-at-canon
    support: 40
    probability: 0.664
    alternatives: {fully_manual_if_you_want-at-sony: 0.1826, time-at-nikon: 0.0972, thanks_2-at-nikon: 0.036, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0202}
    source: compiled
    evidence: [camera-shop-0-000025#9, camera-shop-0-000027#2, camera-shop-0-000037#7]
  - rule: IF customer modes_on_the_nikon, topic closing_2 THEN say one_is_full_of_preset_modes-at-nikon
    support: 57
    probability: 0.5022
    alternatives: {counter-at-nikon: 0.4054, time-at-nikon: 0.0589, thanks_2-at-nikon: 0.0216, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.012}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer high_iso, topic closing_2 THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 22
    probability: 0.3526
    alternatives: {not_really_no-at-sony: 0.1762, great_at_high_iso-at-canon: 0.1442, not_really_no-at-nikon: 0.1442, time-at-nikon: 0.1829}
    source: compiled
    evidence: [camera-shop-0-000005#8, camera-shop-0-000053#9, camera-shop-0-000082#5]
  - rule: IF customer come_in_different_colors, topic closing_2 THEN say available_in_lots_of_colors-at-nikon
    support: 22
    probability: 0.3231
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.1615, no_not_available_in_lots_of_colors-at-sony: 0.1175, not_really_no-at-canon: 0.0881, counter-at-nikon: 0.3097}
    source: compiled
    evidence: [camera-shop-0-000025#3, camera-shop-0-000042#7, camera-shop-0-000067#4]
  - rule: IF customer nikon_a_point_and_shoot, topic closing_2 THEN say point_and_shoot_camera-at-nikon
    support: 53
    probability: 0.4933
    alternatives: {counter-at-nikon: 0.3619, time-at-nikon: 0.0976, thanks_2-at-nikon: 0.0295, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0176}
    source: compiled
    evidence: [camera-shop-0-000007#24, camera-shop-0-000025#8, camera-shop-0-000054#5]
  - rule: IF customer modes_on_the_sony, topic closing_2 THEN say one_is_full_of_preset_modes-at-sony
    support: 47
    probability: 0.4635
    alternatives: {counter-at-nikon: 0.3953, time-at-nikon: 0.0721, thanks_2-at-nikon: 0.0444, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0247}
    source: compiled
    evidence: [camera-shop-0-000069#4, camera-shop-0-000082#7, camera-shop-0-000137#2]
  - rule: IF customer iso_on_this_canon, topic closing_2 THEN say great_at_high_iso-at-canon
    support: 48
    probability: 0.4919
    alternatives: {counter-at-nikon: 0.3914, time-at-nikon: 0.047, thanks_2-at-nikon: 0.0449, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0247}
    source: compiled
    evidence: [camera-shop-0-000019#2, camera-shop-0-000039#3, camera-shop-0-000045#8]
  - rule: IF customer can_long_exposure_canon, topic closing_2 THEN say able_to_do_long_exposures_one-at-canon
    support: 39
    probability: 0.4601
    alternatives: {counter-at-nikon: 0.3916, thanks_2-at-nikon: 0.07, time-at-nikon: 0.0405, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0379}
    source: compiled
    evidence: [camera-shop-0-000049#8, camera-shop-0-000102#6, camera-shop-0-000117#11]
  - rule: IF customer art_filters_on_this_one, topic closing_2 THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 12
    probability: 0.2665
    alternatives: {full_of_artistic_modes_which_makes_it_great-at-sony: 0.2442, not_really_no-at-canon: 0.1776, no_it_is_not_full_of_artistic_modes-at-nikon: 0.1332, counter-at-nikon: 0.1786}
    source: compiled
    evidence: [camera-shop-0-000079#4, camera-shop-0-000130#5, camera-shop-0-000187#16]
  - rule: IF customer camera_do_bulb, topic closing_2 THEN say equipped-at-canon
    support: 21
    probability: 0.3824
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1639, not_really_no-at-sony: 0.1639, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.1275, time-at-nikon: 0.1623}
    source: compiled
    evidence: [camera-shop-0-000011#4, camera-shop-0-000144#26, camera-shop-0-000177#12]
  - rule: IF customer iso_on_the_nikon, topic closing_2 THEN say no_it_is_not_great_at_high_iso-at-nikon
    support: 39
    probability: 0.3872
    alternatives: {not_really_no-at-nikon: 0.1191, counter-at-nikon: 0.2895, time-at-nikon: 0.1885, thanks_2-at-nikon: 0.0156}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer tell_me_about, topic closing_2 THEN say nikon_3-at-nikon
    support: 17
    probability: 0.4462
    alternatives: {canon_2-at-canon: 0.1575, sony_3-at-sony: 0.1313, counter-at-nikon: 0.1667, thanks_2-at-nikon: 0.0983}
    source: compiled
    evidence: [camera-shop-0-001177#10, camera-shop-0-001871#6]
  - rule: IF customer can_it_do_long_exposure, topic closing_2 THEN say able_to_do_long_exposures_one-at-sony
    support: 35
    probability: 0.4676
    alternatives: {counter-at-nikon: 0.4211, time-at-nikon: 0.0629, thanks_2-at-nikon: 0.0315, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0169}
    source: compiled
    evidence: [camera-shop-0-000002#4, camera-shop-0-000005#3, camera-shop-0-000097#5]
  - rule: IF customer black_2, topic closing_2 THEN say available-at-sony
    support: 18
    probability: 0.3273
    alternatives: {available-at-canon: 0.1273, available-at-nikon: 0.0727, counter-at-nikon: 0.3056, time-at-nikon: 0.167}
    source: compiled
    evidence: [camera-shop-0-000005#11, camera-shop-0-000031#10, camera-shop-0-000066#7]
  - rule: IF customer one_of_those_mirrorless_cameras, topic closing_2 THEN say mirrorless_camera-at-sony
    support: 17
    probability: 0.3518
    alternatives: {not_really_no-at-nikon: 0.2277, no_it_is_not_a_mirrorless_camera-at-nikon: 0.1035, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2055, counter-at-nikon: 0.1115}
    source: compiled
    evidence: [camera-shop-0-000006#10, camera-shop-0-000009#8, camera-shop-0-000022#12]
  - rule: IF customer weigh_a_lot, topic closing_2 THEN say no_it_is_not_quite_heavy-at-nikon
    support: 10
    probability: 0.2273
    alternatives: {not_really_no-at-nikon: 0.2273, quite_heavy-at-canon: 0.2273, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.1364, time-at-nikon: 0.1575}
    source: compiled
    evidence: [camera-shop-0-000105#42, camera-shop-0-000144#14, camera-shop-0-000238#27]
  - rule: IF customer how_autofocus_on_the_nikon, topic closing_2 THEN say equipped_with_many_autofocus_points-at-nikon
    support: 40
    probability: 0.4898
    alternatives: {counter-at-nikon: 0.3773, time-at-nikon: 0.0535, thanks_2-at-nikon: 0.0513, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0281}
    source: compiled
    evidence: [camera-shop-0-000000#4, camera-shop-0-000115#4, camera-shop-0-000118#3]
  - rule: IF customer what_colors_come, topic closing_2 THEN say no_not_available_in_lots_of_colors-at-sony
    support: 13
    probability: 0.2635
    alternatives: {not_really_no-at-sony: 0.223, available_in_lots_of_colors-at-nikon: 0.1824, no_not_available_in_lots_of_colors-at-canon: 0.0811, time-at-nikon: 0.25}
    source: compiled
    evidence: [camera-shop-0-000048#6, camera-shop-0-000088#15, camera-shop-0-000105#14]
  - rule: IF customer alpha_2, topic closing_2 THEN say full_of_artistic_modes_which_makes_it_great-at-sony
    support: 28
    probability: 0.4779
    alternatives: {thanks_2-at-nikon: 0.3273, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1762, counter-at-nikon: 0.0161, time-at-nikon: 0.0026}
    source: compiled
    evidence: [camera-shop-0-000016#9, camera-shop-0-000086#5, camera-shop-0-000086#14]
  - rule: IF customer something_camera_instead, topic closing_2 THEN say sony_it_is_available_in_white-at-sony
    support: 20
    probability: 0.3018
    alternatives: {want_the_nikon_it_is_available-at-nikon: 0.166, thanks_2-at-nikon: 0.2809, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1571, counter-at-nikon: 0.0942}
    source: compiled
    evidence: [camera-shop-0-000025#4, camera-shop-0-000077#19, camera-shop-0-000223#4]
  - rule: IF customer come_in_silver_2, topic closing_2 THEN say no_not_available_in_silver-at-canon
    support: 12
    probability: 0.3964
    alternatives: {available_silver-at-nikon: 0.2643, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3078, counter-at-nikon: 0.0208, time-at-nikon: 0.0107}
    source: compiled
    evidence: [camera-shop-0-000028#16, camera-shop-0-000049#19, camera-shop-0-000187#6]
  - rule: IF customer nikon_retouching, topic closing_2 THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 35
    probability: 0.4879
    alternatives: {counter-at-nikon: 0.3655, time-at-nikon: 0.0601, thanks_2-at-nikon: 0.0562, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0303}
    source: compiled
    evidence: [camera-shop-0-000056#7, camera-shop-0-000197#12, camera-shop-0-000199#4]
  - rule: IF customer full_frame_eos, topic closing_2 THEN say full_frame_camera-at-canon
    support: 32
    probability: 0.5023
    alternatives: {counter-at-nikon: 0.2143, thanks_2-at-nikon: 0.1509, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0819, time-at-nikon: 0.0506}
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer tell_me_about_2, topic closing_2 THEN say sony_3-at-sony
    support: 15
    probability: 0.3993
    alternatives: {canon_2-at-canon: 0.1863, nikon_3-at-nikon: 0.1597, time-at-nikon: 0.2398, thanks_2-at-nikon: 0.0149}
    source: compiled
    evidence: [camera-shop-0-000067#3, camera-shop-0-000080#7, camera-shop-0-000148#4]
  - rule: IF customer art_filters_on_the_canon, topic closing_2 THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 29
    probability: 0.4281
    alternatives: {not_really_no-at-canon: 0.0886, counter-at-nikon: 0.3592, time-at-nikon: 0.0748, thanks_2-at-nikon: 0.0493}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer nikon, topic closing_2 THEN say quite_cheap-at-nikon
    support: 26
    probability: 0.5043
    alternatives: {thanks_2-at-nikon: 0.2968, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1599, counter-at-nikon: 0.0347, time-at-nikon: 0.0042}
    source: compiled
    evidence: [camera-shop-0-000081#3, camera-shop-0-000136#3, camera-shop-0-000158#4]
  - rule: IF customer version_or_shoot_afternoon, topic closing_2 THEN say how_can_i_help-at-middle
    support: 18
    probability: 0.4227
    alternatives: {anything_else-at-sony: 0.0704, thanks_2-at-nikon: 0.2058, time-at-nikon: 0.1899, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1111}
    source: compiled
    evidence: [camera-shop-0-000075#8, camera-shop-0-000133#13, camera-shop-0-000159#1]
  - rule: IF customer black_3, topic closing_2 THEN say available-at-nikon
    support: 8
    probability: 0.25
    alternatives: {available-at-canon: 0.1562, available-at-sony: 0.1562, available_in_red-at-nikon: 0.1562, thanks_2-at-nikon: 0.0726}
    source: compiled
    evidence: [camera-shop-0-000002#6, camera-shop-0-000007#12, camera-shop-0-000194#13]
  - rule: IF customer thank_2, topic closing_2 THEN say thanks_2-at-nikon
    support: 17
    probability: 0.6031
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3245, time-at-nikon: 0.0365, counter-at-nikon: 0.0359}
    source: compiled
    evidence: [camera-shop-0-000177#22, camera-shop-0-001192#38, camera-shop-0-001212#15]
  - rule: IF customer sony, topic closing_2 THEN say quite_cheap-at-sony
    support: 32
    probability: 0.5071
    alternatives: {thanks_2-at-nikon: 0.178, counter-at-nikon: 0.1709, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0961, time-at-nikon: 0.048}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_point_and_shoot, topic closing_2 THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 25
    probability: 0.3733
    alternatives: {not_really_no-at-canon: 0.1493, counter-at-nikon: 0.3156, time-at-nikon: 0.0935, thanks_2-at-nikon: 0.0683}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer sony_2, topic closing_2 THEN say light_2-at-sony
    support: 25
    probability: 0.4825
    alternatives: {time-at-nikon: 0.2615, thanks_2-at-nikon: 0.1404, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0762, counter-at-nikon: 0.0394}
    source: compiled
    evidence: [camera-shop-0-000425#8]
  - rule: IF customer bulb_mode, topic closing_2 THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.2857
    alternatives: {not_really_no-at-sony: 0.2143, equipped-at-canon: 0.1786, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1786, time-at-nikon: 0.0974}
    source: compiled
    evidence: [camera-shop-0-000027#3, camera-shop-0-000086#26, camera-shop-0-000105#10]
  - rule: IF customer more_available, topic closing_2 THEN say want_the_nikon_it_is_available-at-nikon
    support: 26
    probability: 0.5072
    alternatives: {thanks_2-at-nikon: 0.2389, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.13, counter-at-nikon: 0.0702, time-at-nikon: 0.0537}
    source: compiled
    evidence: [camera-shop-0-000007#17, camera-shop-0-000049#15, camera-shop-0-000067#8]
  - rule: IF customer heavy_is_the_nikon, topic closing_2 THEN say light_2-at-nikon
    support: 25
    probability: 0.5013
    alternatives: {counter-at-nikon: 0.4167, time-at-nikon: 0.0464, thanks_2-at-nikon: 0.0195, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0161}
    source: compiled
    evidence: [camera-shop-0-000005#12, camera-shop-0-000117#5, camera-shop-0-000147#9]
  - rule: IF customer how_autofocus_sony, topic closing_2 THEN say equipped_with_many_autofocus_points-at-sony
    support: 28
    probability: 0.5015
    alternatives: {counter-at-nikon: 0.2639, thanks_2-at-nikon: 0.1375, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0744, time-at-nikon: 0.0227}
    source: compiled
    evidence: [camera-shop-0-000040#7, camera-shop-0-000047#3, camera-shop-0-000108#10]
  - rule: IF customer much, topic closing_2 THEN say thanks_2-at-nikon
    support: 27
    probability: 0.6415
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3451, counter-at-nikon: 0.0015, time-at-nikon: 0.0004}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000166#12, camera-shop-0-000225#21]
  - rule: IF customer bulb, topic closing_2 THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 12
    probability: 0.4445
    alternatives: {equipped-at-canon: 0.2593, not_really_no-at-sony: 0.1111, time-at-nikon: 0.1447, thanks_2-at-nikon: 0.0404}
    source: compiled
    evidence: [camera-shop-0-000244#9, camera-shop-0-000245#5, camera-shop-0-000320#8]
  - rule: IF customer canon, topic closing_2 THEN say quite_heavy-at-canon
    support: 19
    probability: 0.5012
    alternatives: {counter-at-nikon: 0.3843, time-at-nikon: 0.0887, thanks_2-at-nikon: 0.0142, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0116}
    source: compiled
    evidence: [camera-shop-0-000014#8, camera-shop-0-000098#6, camera-shop-0-000103#6]
  - rule: IF customer can_that_one_do_long_exposure, topic closing_2 THEN say able_to_do_long_exposures_one-at-sony
    support: 11
    probability: 0.3983
    alternatives: {able_to_do_long_exposures_one-at-canon: 0.2535, no_it_is_not_able_to_do_long_exposures-at-nikon: 0.0724, thanks_2-at-nikon: 0.1799, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.096}
    source: compiled
    evidence: [camera-shop-0-000026#4, camera-shop-0-000054#6, camera-shop-0-000062#20]
  - rule: IF customer dslr, topic closing_2 THEN say dslr_one-at-canon
    support: 11
    probability: 0.4392
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.1597, no_it_is_not_a_dslr-at-nikon: 0.0799, not_really_no-at-sony: 0.0799, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2413}
    source: compiled
    evidence: [camera-shop-0-000062#13, camera-shop-0-000083#5, camera-shop-0-000101#5]
  - rule: IF customer come_in_silver_3, topic closing_2 THEN say available_silver-at-nikon
    support: 15
    probability: 0.3607
    alternatives: {available_silver-at-sony: 0.1443, counter-at-nikon: 0.2722, time-at-nikon: 0.1747, thanks_2-at-nikon: 0.048}
    source: compiled
    evidence: [camera-shop-0-000005#13, camera-shop-0-000159#4, camera-shop-0-000185#8]
  - rule: IF customer can_the_canon_eos_do_beauty_retouching, topic closing_2 THEN say no_not_equipped_with_glamour_retouch_effects-at-canon
    support: 16
    probability: 0.3774
    alternatives: {not_really_no-at-canon: 0.1415, counter-at-nikon: 0.3505, time-at-nikon: 0.0724, thanks_2-at-nikon: 0.0582}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer modes_on_the_eos, topic closing_2 THEN say no_not_full_of_preset_modes-at-canon
    support: 13
    probability: 0.3772
    alternatives: {not_really_no-at-canon: 0.1451, one_is_full_of_preset_modes-at-sony: 0.058, counter-at-nikon: 0.2462, thanks_2-at-nikon: 0.1734}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer canon_a_dslr, topic closing_2 THEN say dslr_one-at-canon
    support: 23
    probability: 0.5019
    alternatives: {counter-at-nikon: 0.2866, time-at-nikon: 0.1839, thanks_2-at-nikon: 0.0163, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0112}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer weigh_a_lot_2, topic closing_2 THEN say quite_heavy-at-canon
    support: 9
    probability: 0.3619
    alternatives: {not_really_no-at-sony: 0.2412, no_it_is_not_quite_heavy-at-sony: 0.1206, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.1206, time-at-nikon: 0.1556}
    source: compiled
    evidence: [camera-shop-0-000021#6, camera-shop-0-000123#9, camera-shop-0-000282#4]
  - rule: IF customer sony_full_manual_control, topic closing_2 THEN say fully_manual_if_you_want-at-sony
    support: 22
    probability: 0.5019
    alternatives: {counter-at-nikon: 0.3969, time-at-nikon: 0.0643, thanks_2-at-nikon: 0.0239, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.013}
    source: compiled
    evidence: [camera-shop-0-000051#5, camera-shop-0-000052#20, camera-shop-0-000460#3]
  - rule: IF customer much_2, topic closing_2 THEN say thanks_2-at-nikon
    support: 11
    probability: 0.6271
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3373, time-at-nikon: 0.0247, counter-at-nikon: 0.0109}
    source: compiled
    evidence: [camera-shop-0-000044#10, camera-shop-0-000251#13, camera-shop-0-000366#9]
  - rule: IF customer come_in_different_colors_2, topic closing_2 THEN say not_really_no-at-canon
    support: 8
    probability: 0.2943
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.2207, no_not_available_in_lots_of_colors-at-sony: 0.2207, time-at-nikon: 0.1716, thanks_2-at-nikon: 0.0926}
    source: compiled
    evidence: [camera-shop-0-000010#11, camera-shop-0-000027#4, camera-shop-0-000107#8]
  - rule: IF customer thank_3, topic closing_2 THEN say thanks_2-at-nikon
    support: 20
    probability: 0.6297
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3387, counter-at-nikon: 0.0289, time-at-nikon: 0.0027}
    source: compiled
    evidence: [camera-shop-0-000031#12, camera-shop-0-000057#10, camera-shop-0-000504#7]
  - rule: IF customer subject, topic closing_2 THEN say anything_else-at-nikon
    support: 2
    probability: 0.2549
    alternatives: {how_can_i_help-at-middle: 0.2549, let-at-middle: 0.2549, thanks_2-at-nikon: 0.1526, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0828}
    source: compiled
    evidence: [camera-shop-0-000040#3, camera-shop-0-000160#6, camera-shop-0-000176#4]
  - rule: IF customer what_but_nikon, topic closing_2 THEN say counter-at-nikon
    support: 2
    probability: 0.8924
    alternatives: {time-at-nikon: 0.0972, thanks_2-at-nikon: 0.007, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0035}
    source: compiled
    evidence: [camera-shop-0-000785#9]
  - rule: IF customer nikon_come_in_red, topic closing_2 THEN say available_in_red-at-nikon
    support: 13
    probability: 0.4074
    alternatives: {no_it_is_not_available_in_red-at-sony: 0.0627, not_really_no-at-sony: 0.0627, counter-at-nikon: 0.2715, time-at-nikon: 0.1958}
    source: compiled
    evidence: [camera-shop-0-000042#6, camera-shop-0-000114#4, camera-shop-0-000176#3]
  - rule: IF customer can_i_get_this_nikon, topic closing_2 THEN say available-at-nikon
    support: 12
    probability: 0.5015
    alternatives: {counter-at-nikon: 0.3205, time-at-nikon: 0.1343, thanks_2-at-nikon: 0.0283, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0154}
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer sony_mirrorless, topic closing_2 THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.5029
    alternatives: {counter-at-nikon: 0.284, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0995, thanks_2-at-nikon: 0.0664, time-at-nikon: 0.0472}
    source: compiled
    evidence: [camera-shop-0-000044#6, camera-shop-0-000190#12, camera-shop-0-000221#17]
  - rule: IF customer sony_come_in_pink, topic closing_2 THEN say no_it_is_not_available_in_pink-at-sony
    support: 9
    probability: 0.3694
    alternatives: {available_in_pink-at-nikon: 0.1642, no_it_is_not_available_in_pink-at-canon: 0.0821, time-at-nikon: 0.2125, counter-at-nikon: 0.1718}
    source: compiled
    evidence: [camera-shop-0-000128#3, camera-shop-0-000195#3, camera-shop-0-000390#4]
  - rule: IF customer nikon_come_colors, topic closing_2 THEN say available_in_lots_of_colors-at-nikon
    support: 18
    probability: 0.5013
    alternatives: {time-at-nikon: 0.2881, counter-at-nikon: 0.1925, thanks_2-at-nikon: 0.0111, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0069}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer want_to_buy_the_eos, topic closing_2 THEN say counter-at-nikon
    support: 14
    probability: 0.9181
    alternatives: {time-at-nikon: 0.0777, thanks_2-at-nikon: 0.003, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0012}
    source: compiled
    evidence: [camera-shop-0-000724#12, camera-shop-0-000977#7, camera-shop-0-001719#10]
  - rule: IF customer art_filters_on_that_one, topic closing_2 THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 6
    probability: 0.2867
    alternatives: {no_it_is_not_full_of_artistic_modes-at-nikon: 0.2389, not_really_no-at-canon: 0.2389, full_of_artistic_modes_which_makes_it_great-at-sony: 0.0956, time-at-nikon: 0.14}
    source: compiled
    evidence: [camera-shop-0-000140#4, camera-shop-0-000278#11, camera-shop-0-000390#12]
  - rule: IF customer thank_i_ll_buy, topic closing_2 THEN say counter-at-nikon
    support: 11
    probability: 0.8005
    alternatives: {thanks_2-at-nikon: 0.0857, time-at-nikon: 0.068, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0458}
    source: compiled
    evidence: [camera-shop-0-000964#5, camera-shop-0-001680#11, camera-shop-0-001735#10]
  - rule: IF customer sony_points_and_shoot, topic closing_2 THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 11
    probability: 0.3992
    alternatives: {not_really_no-at-sony: 0.1089, counter-at-nikon: 0.353, time-at-nikon: 0.1193, thanks_2-at-nikon: 0.0195}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000424#5, camera-shop-0-000605#10]
  - rule: IF customer coolpix_a_dslr, topic closing_2 THEN say no_it_is_not_a_dslr-at-nikon
    support: 13
    probability: 0.4411
    alternatives: {not_really_no-at-nikon: 0.0678, counter-at-nikon: 0.4081, time-at-nikon: 0.062, thanks_2-at-nikon: 0.021}
    source: compiled
    evidence: [camera-shop-0-000057#8, camera-shop-0-000320#4, camera-shop-0-000425#6]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want, topic closing_2 THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 8
    probability: 0.2757
    alternatives: {canon_fully_manual_if_you_want-at-canon: 0.2412, counter-at-nikon: 0.2575, thanks_2-at-nikon: 0.146, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0795}
    source: compiled
    evidence: [camera-shop-0-000007#27, camera-shop-0-000060#6, camera-shop-0-000238#20]
  - rule: IF customer able_to_do_long_exposures, topic closing_2 THEN say want_the_canon_it_is_able-at-canon
    support: 5
    probability: 0.3095
    alternatives: {want_the_canon_it_is_able-at-sony: 0.3095, able_to_do_long_exposures_one-at-sony: 0.1857, time-at-nikon: 0.1098, thanks_2-at-nikon: 0.0854}
    source: compiled
    evidence: [camera-shop-0-000004#6, camera-shop-0-000147#7, camera-shop-0-000187#13]
  - rule: IF customer one_that_is_more_quite, topic closing_2 THEN say canon_is_the_one-at-canon
    support: 9
    probability: 0.3193
    alternatives: {want_quite_cheap-at-nikon: 0.1419, sony_is_the_one-at-sony: 0.0709, thanks_2-at-nikon: 0.3017, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1661}
    source: compiled
    evidence: [camera-shop-0-000094#8, camera-shop-0-000184#8, camera-shop-0-000213#13]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic closing_2 THEN say no_it_is_not_a_mirrorless_camera-at-canon
    support: 7
    probability: 0.3671
    alternatives: {not_really_no-at-canon: 0.1573, counter-at-nikon: 0.3536, thanks_2-at-nikon: 0.0621, time-at-nikon: 0.0599}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer points, topic closing_2 THEN say how_can_i_help-at-middle
    support: 7
    probability: 0.3924
    alternatives: {thanks_2-at-sony: 0.1121, thanks_2-at-nikon: 0.3178, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.171, counter-at-nikon: 0.0066}
    source: compiled
    evidence: [camera-shop-0-000006#1, camera-shop-0-000012#1, camera-shop-0-000030#1]
  - rule: IF customer what_colors_does_this_canon_come, topic closing_2 THEN say no_not_available_in_lots_of_colors-at-canon
    support: 9
    probability: 0.3588
    alternatives: {not_really_no-at-canon: 0.1595, counter-at-nikon: 0.2802, time-at-nikon: 0.1462, thanks_2-at-nikon: 0.0553}
    source: compiled
    evidence: [camera-shop-0-000094#13, camera-shop-0-000192#8, camera-shop-0-000556#20]
  - rule: IF customer sony_come, topic closing_2 THEN say available_in_white-at-sony
    support: 10
    probability: 0.5062
    alternatives: {counter-at-nikon: 0.2968, time-at-nikon: 0.1761, thanks_2-at-nikon: 0.0132, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0078}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000082#6, camera-shop-0-000088#8]
  - rule: IF customer can_i_control_everything_manually_on_the_nikon, topic closing_2 THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 9
    probability: 0.4446
    alternatives: {not_really_no-at-nikon: 0.0988, counter-at-nikon: 0.1566, time-at-nikon: 0.1507, thanks_2-at-nikon: 0.1494}
    source: compiled
    evidence: [camera-shop-0-000464#3, camera-shop-0-000504#5, camera-shop-0-000539#7]
  - rule: IF customer something_equipped_with_many_autofocus_points, topic closing_2 THEN say equipped_with_many_autofocus_points_sony-at-sony
    support: 5
    probability: 0.3715
    alternatives: {want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon: 0.2229, equipped_with_many_autofocus_points_sony-at-nikon: 0.1486, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2556, counter-at-nikon: 0.0015}
    source: compiled
    evidence: [camera-shop-0-000491#4, camera-shop-0-000510#6, camera-shop-0-001183#3]
  - rule: IF customer purple, topic closing_2 THEN say available_in_purple-at-nikon
    support: 9
    probability: 0.5014
    alternatives: {counter-at-nikon: 0.291, time-at-nikon: 0.1611, thanks_2-at-nikon: 0.0297, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0167}
    source: compiled
    evidence: [camera-shop-0-000007#41, camera-shop-0-000026#13, camera-shop-0-000112#3]
  - rule: IF customer something_great_at_high_iso_instead, topic closing_2 THEN say canon_is_the_one_that_is_great_at_high_iso-at-canon
    support: 6
    probability: 0.3457
    alternatives: {great_at_high_iso-at-canon: 0.1728, counter-at-nikon: 0.3296, time-at-nikon: 0.0958, thanks_2-at-nikon: 0.0561}
    source: compiled
    evidence: [camera-shop-0-000452#3, camera-shop-0-000455#4, camera-shop-0-000519#21]
  - rule: IF customer nikon_have_artistic_modes, topic closing_2 THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 8
    probability: 0.673
    alternatives: {not_really_no-at-nikon: 0.1682, time-at-nikon: 0.0951, thanks_2-at-nikon: 0.0395, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0242}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer shot_photos_canon, topic closing_2 THEN say thanks_2-at-nikon
    support: 3
    probability: 0.6289
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3382, counter-at-nikon: 0.0185, time-at-nikon: 0.0144}
    source: compiled
    evidence: [camera-shop-0-000498#15, camera-shop-0-001719#11]
  - rule: IF customer nikon_2, topic closing_2 THEN say no_it_is_not_on_the_expensive_side-at-nikon
    support: 5
    probability: 0.3603
    alternatives: {no_unfortunately_this_one_is_not-at-nikon: 0.1441, thanks_2-at-nikon: 0.3061, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1651, counter-at-nikon: 0.0244}
    source: compiled
    evidence: [camera-shop-0-000040#4, camera-shop-0-000257#14, camera-shop-0-000440#3]
  - rule: IF customer tell_he_about, topic closing_2 THEN say sony_3-at-sony
    support: 5
    probability: 0.2811
    alternatives: {nikon_3-at-nikon: 0.2248, time-at-nikon: 0.2466, counter-at-nikon: 0.2299, thanks_2-at-nikon: 0.0177}
    source: compiled
    evidence: [camera-shop-0-000569#3, camera-shop-0-000595#3, camera-shop-0-000657#4]
  - rule: IF customer one_expensive_side, topic closing_2 THEN say expensive_side-at-canon
    support: 5
    probability: 0.368
    alternatives: {want_the_canon_it_is_on_the_expensive_side-at-canon: 0.368, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2488, counter-at-nikon: 0.0132, time-at-nikon: 0.002}
    source: compiled
    evidence: [camera-shop-0-001402#11]
  - rule: IF customer nikon_mirrorless, topic closing_2 THEN say no_it_is_not_a_mirrorless_camera-at-nikon
    support: 9
    probability: 0.5539
    alternatives: {not_really_no-at-nikon: 0.2462, time-at-nikon: 0.0762, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0669, thanks_2-at-nikon: 0.0569}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer heavy, topic closing_2 THEN say quite_heavy-at-canon
    support: 5
    probability: 0.5865
    alternatives: {no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.2346, time-at-nikon: 0.1152, thanks_2-at-nikon: 0.0356, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0281}
    source: compiled
    evidence: [camera-shop-0-000170#7, camera-shop-0-000258#7, camera-shop-0-000680#12]
  - rule: IF customer how_heavy_is_the_canon, topic closing_2 THEN say no_not_very_light-at-canon
    support: 6
    probability: 0.388
    alternatives: {not_really_no-at-canon: 0.1293, counter-at-nikon: 0.3639, time-at-nikon: 0.0692, thanks_2-at-nikon: 0.0496}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer canon_have_bulb, topic closing_2 THEN say equipped-at-canon
    support: 10
    probability: 0.5032
    alternatives: {counter-at-nikon: 0.3579, time-at-nikon: 0.0833, thanks_2-at-nikon: 0.0359, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0198}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer nikon_bulb, topic closing_2 THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.5027
    alternatives: {thanks_2-at-nikon: 0.1518, time-at-nikon: 0.151, counter-at-nikon: 0.1121, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0823}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer thank_which, topic closing_2 THEN say thanks_2-at-nikon
    support: 10
    probability: 0.6416
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3451, counter-at-nikon: 0.0015, time-at-nikon: 0.0004}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer can_long_exposure_2, topic closing_2 THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 7
    probability: 0.6174
    alternatives: {not_really_no-at-nikon: 0.2646, time-at-nikon: 0.0724, thanks_2-at-nikon: 0.0285, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0171}
    source: compiled
    evidence: [camera-shop-0-000059#7, camera-shop-0-000448#11, camera-shop-0-000652#3]
  - rule: IF customer thank_about, topic closing_2 THEN say thanks_2-at-nikon
    support: 4
    probability: 0.4359
    alternatives: {time-at-nikon: 0.3027, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.235, counter-at-nikon: 0.0264}
    source: compiled
    evidence: [camera-shop-0-000070#8, camera-shop-0-000303#9, camera-shop-0-000513#13]
  - rule: IF customer one_that_is_more_full_modes, topic closing_2 THEN say sony_full_modes-at-sony
    support: 6
    probability: 0.5128
    alternatives: {thanks_2-at-nikon: 0.28, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1523, counter-at-nikon: 0.03, time-at-nikon: 0.0249}
    source: compiled
    evidence: [camera-shop-0-000194#12, camera-shop-0-000448#10, camera-shop-0-000581#18]
  - rule: IF customer camera_expensive, topic closing_2 THEN say expensive_side-at-canon
    support: 6
    probability: 0.502
    alternatives: {time-at-nikon: 0.2541, thanks_2-at-nikon: 0.1183, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0655, counter-at-nikon: 0.0601}
    source: compiled
    evidence: [camera-shop-0-000061#5, camera-shop-0-000331#25, camera-shop-0-000404#17]
  - rule: IF customer sony_have_a_full_frame_sensor, topic closing_2 THEN say no_not_a_full_frame_camera-at-sony
    support: 7
    probability: 0.3975
    alternatives: {not_really_no-at-sony: 0.1136, counter-at-nikon: 0.3773, time-at-nikon: 0.0854, thanks_2-at-nikon: 0.0263}
    source: compiled
    evidence: [camera-shop-0-000428#5, camera-shop-0-000546#3, camera-shop-0-000712#11]
  - rule: IF customer eos_cheap, topic closing_2 THEN say no_it_is_not_quite_cheap-at-canon
    support: 5
    probability: 0.5066
    alternatives: {counter-at-nikon: 0.2357, thanks_2-at-nikon: 0.1509, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0817, time-at-nikon: 0.0252}
    source: compiled
    evidence: [camera-shop-0-000025#11, camera-shop-0-000429#4, camera-shop-0-000682#8]
  - rule: IF customer nikon_coolpix_come_in_pink, topic closing_2 THEN say available_in_pink-at-nikon
    support: 8
    probability: 0.5866
    alternatives: {counter-at-nikon: 0.2143, time-at-nikon: 0.1848, thanks_2-at-nikon: 0.009, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0053}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer you, topic closing_2 THEN say thanks_2-at-nikon
    support: 3
    probability: 0.6416
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3451, counter-at-nikon: 0.0034, time-at-nikon: 0.0013}
    source: compiled
    evidence: [camera-shop-0-001461#7, camera-shop-0-001847#10]
  - rule: IF customer canon_eos_pricey, topic closing_2 THEN say expensive_side-at-canon
    support: 7
    probability: 0.5022
    alternatives: {counter-at-nikon: 0.3663, thanks_2-at-nikon: 0.0587, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.039, time-at-nikon: 0.0338}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000105#21, camera-shop-0-000750#5]
  - rule: IF customer say_, topic closing_2 THEN say anything_else-at-nikon
    support: 2
    probability: 0.2457
    alternatives: {canon_2-at-canon: 0.2457, how_can_i_help-at-middle: 0.2457, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2404, counter-at-nikon: 0.0225}
    source: compiled
    evidence: [camera-shop-0-001887#6]
  - rule: IF customer how_much_is_this_canon, topic closing_2 THEN say not_really_no-at-canon
    support: 5
    probability: 0.5035
    alternatives: {counter-at-nikon: 0.2848, thanks_2-at-nikon: 0.0855, time-at-nikon: 0.0782, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.048}
    source: compiled
    evidence: [camera-shop-0-000042#9, camera-shop-0-000849#5, camera-shop-0-001438#1]
  - rule: IF customer thanks, topic closing_2 THEN say thanks_2-at-nikon
    support: 3
    probability: 0.6413
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3453, time-at-nikon: 0.0036, counter-at-nikon: 0.0023}
    source: compiled
    evidence: [camera-shop-0-000580#15]
  - rule: IF customer i_2, topic closing_2 THEN say anything_else-at-nikon
    support: 2
    probability: 0.5022
    alternatives: {time-at-nikon: 0.1784, thanks_2-at-nikon: 0.1541, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0833, counter-at-nikon: 0.0819}
    source: compiled
    evidence: [camera-shop-0-000232#4, camera-shop-0-000526#13, camera-shop-0-001324#21]
  - rule: IF customer one_come_in_fine, topic closing_2 THEN say available_in_pink-at-nikon
    support: 2
    probability: 0.5333
    alternatives: {time-at-nikon: 0.2263, counter-at-nikon: 0.2058, thanks_2-at-nikon: 0.0222, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0125}
    source: compiled
    evidence: [camera-shop-0-000226#4, camera-shop-0-000605#8, camera-shop-0-001426#4]
  - rule: IF customer one_come_in_purple, topic closing_2 THEN say no_it_is_not_available-at-sony
    support: 2
    probability: 0.3695
    alternatives: {not_really_no-at-sony: 0.3695, time-at-nikon: 0.2162, thanks_2-at-nikon: 0.0282, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0166}
    source: compiled
    evidence: [camera-shop-0-000394#11, camera-shop-0-000754#12, camera-shop-0-001102#14]
  - rule: IF customer uh, topic closing_2 THEN say anything_else-at-sony
    support: 3
    probability: 0.5033
    alternatives: {thanks_2-at-nikon: 0.3185, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1713, counter-at-nikon: 0.0051, time-at-nikon: 0.0019}
    source: compiled
    evidence: [camera-shop-0-000307#9]
  - rule: IF customer ll_think_over, topic closing_2 THEN say time-at-nikon
    support: 5
    probability: 0.9214
    alternatives: {counter-at-nikon: 0.0761, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.002, thanks_2-at-nikon: 0.0005}
    source: compiled
    evidence: [camera-shop-0-000028#17, camera-shop-0-000414#14, camera-shop-0-000588#13]
  - rule: IF customer sony_come_in_black, topic closing_2 THEN say available-at-sony
    support: 5
    probability: 0.5016
    alternatives: {counter-at-nikon: 0.2613, time-at-nikon: 0.1838, thanks_2-at-nikon: 0.0344, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.019}
    source: compiled
    evidence: [camera-shop-0-000086#19, camera-shop-0-000134#2, camera-shop-0-000194#21]
  - rule: IF silence, topic closing_2 THEN say wait-at-counter
    support: 4387
    probability: 0.6739
    alternatives: {time-at-nikon: 0.0029, thanks_2-at-nikon: 0.0029, counter-at-nikon: 0.0027, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0016}
    source: compiled
    evidence: [camera-shop-0-000002#12, camera-shop-0-000003#6, camera-shop-0-000005#17]
  - rule: IF unknown, topic closing_2 THEN say thanks_2-at-nikon
    support: 137
    probability: 0.3488
    alternatives: {time-at-nikon: 0.2643, counter-at-nikon: 0.1907, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1881}
    source: compiled
    evidence: [camera-shop-0-000007#42, camera-shop-0-000054#10, camera-shop-0-000071#9]
  # topic opening_2
  - rule: IF customer family_pictures, topic opening_2 THEN say let-at-counter
    support: 828
    probability: 0.936
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.064}
    source: compiled
    evidence: [camera-shop-0-000007#4, camera-shop-0-000009#5, camera-shop-0-000016#6]
  - rule: IF customer hi_or_hello, topic opening_2 THEN say how_can_i_help-at-middle
    support: 1069
    probability: 0.4839
    alternatives: {let-at-counter: 0.4019, nikon_the_sony_and_the_canon-at-counter: 0.1142}
    source: compiled
    evidence: [camera-shop-0-000000#1, camera-shop-0-000001#1, camera-shop-0-000002#1]
  - rule: IF customer camera, topic opening_2 THEN say nikon_the_sony_and_the_canon-at-counter
    support: 472
    probability: 0.9401
    alternatives: {let-at-counter: 0.0599}
    source: compiled
    evidence: [camera-shop-0-000025#1, camera-shop-0-000036#1, camera-shop-0-000050#5]
  - rule: IF customer about_the_nikon, topic opening_2 THEN say nikon_3-at-nikon
    support: 277
    probability: 0.4638
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.4199, let-at-counter: 0.1164}
    source: compiled
    evidence: [camera-shop-0-000003#3, camera-shop-0-000006#4, camera-shop-0-000017#1]
  - rule: IF customer about, topic opening_2 THEN say canon_2-at-canon
    support: 287
    probability: 0.4705
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.4599, let-at-counter: 0.0696}
    source: compiled
    evidence: [camera-shop-0-000504#2]
  - rule: IF customer thank_much_or_excuse_or_snapshots, topic opening_2 THEN say let-at-counter
    support: 27
    probability: 0.7163
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.2837}
    source: compiled
    evidence: [camera-shop-0-000155#3, camera-shop-0-000309#6, camera-shop-0-000343#1]
  - rule: IF customer about_the_sony, topic opening_2 THEN say sony_3-at-sony
    support: 249
    probability: 0.4709
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.4393, let-at-counter: 0.0898}
    source: compiled
    evidence: [camera-shop-0-000001#6, camera-shop-0-000004#8, camera-shop-0-000008#4]
  - rule: IF customer iso, topic opening_2 THEN say great_at_high_iso-at-canon
    support: 63
    probability: 0.3123
    alternatives: {no_it_is_not_great_at_high_iso-at-sony: 0.1933, no_it_is_not_great_at_high_iso-at-nikon: 0.1487, not_really_no-at-sony: 0.1289, let-at-counter: 0.2168}
    source: compiled
    evidence: [camera-shop-0-001207#2]
  - rule: IF customer ll, topic opening_2 THEN say counter-at-nikon
    support: 167
    probability: 0.933
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.0485}
    source: compiled
    evidence: [camera-shop-0-000002#10, camera-shop-0-000021#12, camera-shop-0-000026#15]
  - rule: IF customer one, topic opening_2 THEN say not_really_no-at-nikon
    support: 39
    probability: 0.4062
    alternatives: {let-at-counter: 0.3703}
    source: compiled
    evidence: [camera-shop-0-000003#2, camera-shop-0-000022#13, camera-shop-0-000026#1]
  - rule: IF customer ll_canon, topic opening_2 THEN say counter-at-canon
    support: 145
    probability: 0.9236
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.0659}
    source: compiled
    evidence: [camera-shop-0-000008#9, camera-shop-0-000009#12, camera-shop-0-000034#4]
  - rule: IF customer look, topic opening_2 THEN say let_me_know-at-middle
    support: 105
    probability: 0.3855
    alternatives: {let_me_know-at-counter: 0.0844, nikon_the_sony_and_the_canon-at-counter: 0.3288, let-at-counter: 0.2013}
    source: compiled
    evidence: [camera-shop-0-001916#1]
  - rule: IF customer buy, topic opening_2 THEN say counter-at-sony
    support: 132
    probability: 0.9362
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.0505}
    source: compiled
    evidence: [camera-shop-0-000006#11, camera-shop-0-000016#26, camera-shop-0-000051#9]
  - rule: IF customer no_idea_yet_or_not_sure, topic opening_2 THEN say let-at-counter
    support: 51
    probability: 0.886
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.114}
    source: compiled
    evidence: [camera-shop-0-000067#2, camera-shop-0-000400#2, camera-shop-0-000545#2]
  - rule: IF customer light, topic opening_2 THEN say light_2-at-sony
    support: 39
    probability: 0.2694
    alternatives: {light_2-at-nikon: 0.2211, no_not_very_light-at-canon: 0.1935, not_really_no-at-canon: 0.1451, let-at-counter: 0.171}
    source: compiled
    evidence: [camera-shop-0-000002#5, camera-shop-0-000022#28, camera-shop-0-000038#9]
  - rule: IF customer control_manually_on_this_one, topic opening_2 THEN say fully_manual_if_you_want-at-canon
    support: 45
    probability: 0.2858
    alternatives: {no_not_fully_manual_if_you_want-at-nikon: 0.2795, fully_manual_if_you_want-at-sony: 0.2414, nikon_the_sony_and_the_canon-at-counter: 0.1933}
    source: compiled
    evidence: [camera-shop-0-000005#14, camera-shop-0-000013#4, camera-shop-0-000016#10]
  - rule: IF customer full_frame_sensor, topic opening_2 THEN say no_not_a_full_frame_camera-at-sony
    support: 38
    probability: 0.292
    alternatives: {full_frame_camera-at-canon: 0.1921, no_not_a_full_frame_camera-at-nikon: 0.1767, not_really_no-at-sony: 0.0845, let-at-counter: 0.2547}
    source: compiled
    evidence: [camera-shop-0-000029#4, camera-shop-0-000039#6, camera-shop-0-000049#16]
  - rule: IF customer help_or_high_or_osaka, topic opening_2 THEN say let-at-counter
    support: 7
    probability: 0.6762
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3238}
    source: compiled
    evidence: [camera-shop-0-000291#1, camera-shop-0-000334#2]
  - rule: IF customer modes, topic opening_2 THEN say not_really_no-at-canon
    support: 34
    probability: 0.3448
    alternatives: {one_is_full_of_preset_modes-at-nikon: 0.142, one_is_full_of_preset_modes-at-sony: 0.0913, no_not_full_of_preset_modes-at-canon: 0.0812, let-at-counter: 0.3407}
    source: compiled
    evidence: [camera-shop-0-000001#5, camera-shop-0-000029#3, camera-shop-0-000077#16]
  - rule: IF customer black, topic opening_2 THEN say available-at-canon
    support: 34
    probability: 0.324
    alternatives: {available-at-nikon: 0.2764, available-at-sony: 0.1429, let-at-counter: 0.2567}
    source: compiled
    evidence: [camera-shop-0-000022#11, camera-shop-0-000022#16, camera-shop-0-000105#16]
  - rule: IF customer one_2, topic opening_2 THEN say quite_cheap-at-sony
    support: 29
    probability: 0.2972
    alternatives: {no_it_is_not_quite_cheap-at-canon: 0.1947, not_really_no-at-canon: 0.1639, quite_cheap-at-nikon: 0.1537, nikon_the_sony_and_the_canon-at-counter: 0.1905}
    source: compiled
    evidence: [camera-shop-0-000021#11, camera-shop-0-000048#4, camera-shop-0-000079#14]
  - rule: IF customer one_expensive, topic opening_2 THEN say expensive_side-at-canon
    support: 21
    probability: 0.3231
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.2, no_unfortunately_this_one_is_not-at-sony: 0.1385, no_it_is_not_on_the_expensive_side-at-sony: 0.1231, let-at-counter: 0.1346}
    source: compiled
    evidence: [camera-shop-0-001897#2]
  - rule: IF customer full_frame, topic opening_2 THEN say full_frame_camera-at-canon
    support: 27
    probability: 0.3628
    alternatives: {no_not_a_full_frame_camera-at-nikon: 0.1747, not_really_no-at-nikon: 0.1747, no_not_a_full_frame_camera-at-sony: 0.1074, let-at-counter: 0.1804}
    source: compiled
    evidence: [camera-shop-0-000007#38, camera-shop-0-000107#7, camera-shop-0-000184#10]
  - rule: IF customer control_manually_on_the_canon, topic opening_2 THEN say fully_manual_if_you_want-at-canon
    support: 40
    probability: 0.3882
    alternatives: {fully_manual_if_you_want-at-sony: 0.1067, nikon_the_sony_and_the_canon-at-counter: 0.3083, let-at-counter: 0.1968}
    source: compiled
    evidence: [camera-shop-0-000025#9, camera-shop-0-000027#2, camera-shop-0-000037#7]
  - rule: IF customer modes_on_the_nikon, topic opening_2 THEN say one_is_full_of_preset_modes-at-nikon
    support: 57
    probability: 0.5027
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3356, let-at-counter: 0.1617}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer high_iso, topic opening_2 THEN say no_it_is_not_great_at_high_iso-at-sony
    support: 22
    probability: 0.3077
    alternatives: {not_really_no-at-sony: 0.1538, great_at_high_iso-at-canon: 0.1258, not_really_no-at-nikon: 0.1258, let-at-counter: 0.2869}
    source: compiled
    evidence: [camera-shop-0-000005#8, camera-shop-0-000053#9, camera-shop-0-000082#5]
  - rule: IF customer come_in_different_colors, topic opening_2 THEN say available_in_lots_of_colors-at-nikon
    support: 22
    probability: 0.3551
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.1775, no_not_available_in_lots_of_colors-at-sony: 0.1291, not_really_no-at-canon: 0.0969, let-at-counter: 0.2414}
    source: compiled
    evidence: [camera-shop-0-000025#3, camera-shop-0-000042#7, camera-shop-0-000067#4]
  - rule: IF customer nikon_a_point_and_shoot, topic opening_2 THEN say point_and_shoot_camera-at-nikon
    support: 53
    probability: 0.4921
    alternatives: {let-at-counter: 0.3379, nikon_the_sony_and_the_canon-at-counter: 0.17}
    source: compiled
    evidence: [camera-shop-0-000007#24, camera-shop-0-000025#8, camera-shop-0-000054#5]
  - rule: IF customer modes_on_the_sony, topic opening_2 THEN say one_is_full_of_preset_modes-at-sony
    support: 47
    probability: 0.4634
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3376, let-at-counter: 0.199}
    source: compiled
    evidence: [camera-shop-0-000069#4, camera-shop-0-000082#7, camera-shop-0-000137#2]
  - rule: IF customer iso_on_this_canon, topic opening_2 THEN say great_at_high_iso-at-canon
    support: 48
    probability: 0.493
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3623, let-at-counter: 0.1446}
    source: compiled
    evidence: [camera-shop-0-000019#2, camera-shop-0-000039#3, camera-shop-0-000045#8]
  - rule: IF customer can_long_exposure_canon, topic opening_2 THEN say able_to_do_long_exposures_one-at-canon
    support: 39
    probability: 0.4654
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3127, let-at-counter: 0.2218}
    source: compiled
    evidence: [camera-shop-0-000049#8, camera-shop-0-000102#6, camera-shop-0-000117#11]
  - rule: IF customer camera_do_bulb, topic opening_2 THEN say equipped-at-canon
    support: 21
    probability: 0.3428
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1469, not_really_no-at-sony: 0.1469, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.1143, nikon_the_sony_and_the_canon-at-counter: 0.2491}
    source: compiled
    evidence: [camera-shop-0-001845#1]
  - rule: IF customer iso_on_the_nikon, topic opening_2 THEN say no_it_is_not_great_at_high_iso-at-nikon
    support: 39
    probability: 0.385
    alternatives: {not_really_no-at-nikon: 0.1185, nikon_the_sony_and_the_canon-at-counter: 0.322, let-at-counter: 0.1746}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer tell_me_about, topic opening_2 THEN say nikon_3-at-nikon
    support: 17
    probability: 0.5
    alternatives: {canon_2-at-canon: 0.1765, sony_3-at-sony: 0.1471, let-at-counter: 0.1193}
    source: compiled
    evidence: [camera-shop-0-000028#12, camera-shop-0-000075#7, camera-shop-0-000180#2]
  - rule: IF customer can_it_do_long_exposure, topic opening_2 THEN say able_to_do_long_exposures_one-at-sony
    support: 35
    probability: 0.4701
    alternatives: {let-at-counter: 0.3496, nikon_the_sony_and_the_canon-at-counter: 0.1803}
    source: compiled
    evidence: [camera-shop-0-000002#4, camera-shop-0-000005#3, camera-shop-0-000097#5]
  - rule: IF customer black_2, topic opening_2 THEN say available-at-sony
    support: 18
    probability: 0.4609
    alternatives: {available-at-canon: 0.1792, available-at-nikon: 0.1024, let-at-counter: 0.2575}
    source: compiled
    evidence: [camera-shop-0-000005#11, camera-shop-0-000031#10, camera-shop-0-000066#7]
  - rule: IF customer one_of_those_mirrorless_cameras, topic opening_2 THEN say mirrorless_camera-at-sony
    support: 17
    probability: 0.376
    alternatives: {not_really_no-at-nikon: 0.2433, no_it_is_not_a_mirrorless_camera-at-nikon: 0.1106, let-at-counter: 0.2701}
    source: compiled
    evidence: [camera-shop-0-000006#10, camera-shop-0-000009#8, camera-shop-0-000022#12]
  - rule: IF customer how_autofocus_on_the_nikon, topic opening_2 THEN say equipped_with_many_autofocus_points-at-nikon
    support: 40
    probability: 0.4911
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.325, let-at-counter: 0.1839}
    source: compiled
    evidence: [camera-shop-0-000000#4, camera-shop-0-000115#4, camera-shop-0-000118#3]
  - rule: IF customer what_colors_come, topic opening_2 THEN say no_not_available_in_lots_of_colors-at-sony
    support: 13
    probability: 0.2645
    alternatives: {not_really_no-at-sony: 0.2238, available_in_lots_of_colors-at-nikon: 0.1831, no_not_available_in_lots_of_colors-at-canon: 0.0814, let-at-counter: 0.2473}
    source: compiled
    evidence: [camera-shop-0-000048#6, camera-shop-0-000088#15, camera-shop-0-000105#14]
  - rule: IF customer alpha_2, topic opening_2 THEN say full_of_artistic_modes_which_makes_it_great-at-sony
    support: 28
    probability: 0.4763
    alternatives: {let-at-counter: 0.34, nikon_the_sony_and_the_canon-at-counter: 0.1837}
    source: compiled
    evidence: [camera-shop-0-000016#9, camera-shop-0-000086#5, camera-shop-0-000086#14]
  - rule: IF customer something_camera_instead, topic opening_2 THEN say sony_it_is_available_in_white-at-sony
    support: 20
    probability: 0.5128
    alternatives: {want_the_nikon_it_is_available-at-nikon: 0.2821, let-at-counter: 0.1591}
    source: compiled
    evidence: [camera-shop-0-000025#4, camera-shop-0-000077#19, camera-shop-0-000223#4]
  - rule: IF customer come_in_silver_2, topic opening_2 THEN say no_not_available_in_silver-at-canon
    support: 12
    probability: 0.4138
    alternatives: {available_silver-at-nikon: 0.2758, let-at-counter: 0.3104}
    source: compiled
    evidence: [camera-shop-0-000028#16, camera-shop-0-000049#19, camera-shop-0-000187#6]
  - rule: IF customer nikon_retouching, topic opening_2 THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 35
    probability: 0.4915
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3958, let-at-counter: 0.1127}
    source: compiled
    evidence: [camera-shop-0-000056#7, camera-shop-0-000197#12, camera-shop-0-000199#4]
  - rule: IF customer full_frame_eos, topic opening_2 THEN say full_frame_camera-at-canon
    support: 32
    probability: 0.5009
    alternatives: {let-at-counter: 0.3777, nikon_the_sony_and_the_canon-at-counter: 0.1213}
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer tell_me_about_2, topic opening_2 THEN say sony_3-at-sony
    support: 15
    probability: 0.4653
    alternatives: {canon_2-at-canon: 0.2171, nikon_3-at-nikon: 0.1861, nikon_the_sony_and_the_canon-at-counter: 0.1314}
    source: compiled
    evidence: [camera-shop-0-000431#1]
  - rule: IF customer art_filters_on_the_canon, topic opening_2 THEN say no_it_is_not_full_of_artistic_modes-at-canon
    support: 29
    probability: 0.4157
    alternatives: {not_really_no-at-canon: 0.086, let-at-counter: 0.2865, nikon_the_sony_and_the_canon-at-counter: 0.2117}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer something_dslr_instead, topic opening_2 THEN say want_the_nikon_it_is_available-at-nikon
    support: 14
    probability: 0.4357
    alternatives: {sony_is_the_one-at-sony: 0.1245, want_the_canon-at-canon: 0.1245, nikon_the_sony_and_the_canon-at-counter: 0.3153}
    source: compiled
    evidence: [camera-shop-0-000011#9, camera-shop-0-000086#12, camera-shop-0-000161#7]
  - rule: IF customer nikon, topic opening_2 THEN say quite_cheap-at-nikon
    support: 26
    probability: 0.5034
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.2833, let-at-counter: 0.2133}
    source: compiled
    evidence: [camera-shop-0-000081#3, camera-shop-0-000136#3, camera-shop-0-000158#4]
  - rule: IF customer version_or_shoot_afternoon, topic opening_2 THEN say how_can_i_help-at-middle
    support: 18
    probability: 0.4101
    alternatives: {anything_else-at-sony: 0.0683, let-at-counter: 0.4059, nikon_the_sony_and_the_canon-at-counter: 0.1156}
    source: compiled
    evidence: [camera-shop-0-000075#8, camera-shop-0-000133#13, camera-shop-0-000159#1]
  - rule: IF customer thank_2, topic opening_2 THEN say thanks_2-at-canon
    support: 6
    probability: 0.2697
    alternatives: {thanks_2-at-nikon: 0.2697, thanks_2-at-sony: 0.2248, how_can_i_help-at-middle: 0.1349, let-at-counter: 0.101}
    source: compiled
    evidence: [camera-shop-0-000050#2, camera-shop-0-000177#22, camera-shop-0-000206#8]
  - rule: IF customer sony, topic opening_2 THEN say quite_cheap-at-sony
    support: 32
    probability: 0.5006
    alternatives: {let-at-counter: 0.4218, nikon_the_sony_and_the_canon-at-counter: 0.0776}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_point_and_shoot, topic opening_2 THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 25
    probability: 0.3584
    alternatives: {not_really_no-at-canon: 0.1433, let-at-counter: 0.2969, nikon_the_sony_and_the_canon-at-counter: 0.2014}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer sony_2, topic opening_2 THEN say light_2-at-sony
    support: 25
    probability: 0.4841
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.342, let-at-counter: 0.1739}
    source: compiled
    evidence: [camera-shop-0-000000#7, camera-shop-0-000054#4, camera-shop-0-000081#7]
  - rule: IF customer more_available, topic opening_2 THEN say want_the_nikon_it_is_available-at-nikon
    support: 26
    probability: 0.5017
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.4238, let-at-counter: 0.0745}
    source: compiled
    evidence: [camera-shop-0-000007#17, camera-shop-0-000049#15, camera-shop-0-000067#8]
  - rule: IF customer heavy_is_the_nikon, topic opening_2 THEN say light_2-at-nikon
    support: 25
    probability: 0.5046
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3435, let-at-counter: 0.1519}
    source: compiled
    evidence: [camera-shop-0-000005#12, camera-shop-0-000117#5, camera-shop-0-000147#9]
  - rule: IF customer how_autofocus_sony, topic opening_2 THEN say equipped_with_many_autofocus_points-at-sony
    support: 28
    probability: 0.5017
    alternatives: {let-at-counter: 0.2956, nikon_the_sony_and_the_canon-at-counter: 0.2027}
    source: compiled
    evidence: [camera-shop-0-000040#7, camera-shop-0-000047#3, camera-shop-0-000108#10]
  - rule: IF customer camera_mirrorless, topic opening_2 THEN say how_can_i_help-at-middle
    support: 6
    probability: 0.3331
    alternatives: {not_really_no-at-nikon: 0.1666, mirrorless_camera-at-sony: 0.111, no_it_is_not_a_mirrorless_camera-at-canon: 0.111, let-at-counter: 0.2783}
    source: compiled
    evidence: [camera-shop-0-000038#5, camera-shop-0-000082#8, camera-shop-0-000138#1]
  - rule: IF customer much, topic opening_2 THEN say thanks_2-at-sony
    support: 13
    probability: 0.3841
    alternatives: {thanks_2-at-nikon: 0.2955, thanks_2-at-canon: 0.1181, let-at-counter: 0.2023}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000160#12, camera-shop-0-000166#12]
  - rule: IF customer bulb, topic opening_2 THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 12
    probability: 0.4263
    alternatives: {equipped-at-canon: 0.2487, not_really_no-at-sony: 0.1066, let-at-counter: 0.2185}
    source: compiled
    evidence: [camera-shop-0-000244#9, camera-shop-0-000245#5, camera-shop-0-000320#8]
  - rule: IF customer canon, topic opening_2 THEN say quite_heavy-at-canon
    support: 19
    probability: 0.5028
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.2911, let-at-counter: 0.2061}
    source: compiled
    evidence: [camera-shop-0-000014#8, camera-shop-0-000098#6, camera-shop-0-000103#6]
  - rule: IF customer can_that_one_do_long_exposure, topic opening_2 THEN say able_to_do_long_exposures_one-at-sony
    support: 11
    probability: 0.2784
    alternatives: {able_to_do_long_exposures_one-at-canon: 0.1772, no_it_is_not_able_to_do_long_exposures-at-nikon: 0.0506, nikon_the_sony_and_the_canon-at-counter: 0.2767, let-at-counter: 0.2171}
    source: compiled
    evidence: [camera-shop-0-000026#4, camera-shop-0-000054#6, camera-shop-0-000062#20]
  - rule: IF customer dslr, topic opening_2 THEN say dslr_one-at-canon
    support: 11
    probability: 0.4641
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.1687, no_it_is_not_a_dslr-at-nikon: 0.0844, not_really_no-at-sony: 0.0844, let-at-counter: 0.1984}
    source: compiled
    evidence: [camera-shop-0-000062#13, camera-shop-0-000083#5, camera-shop-0-000101#5]
  - rule: IF customer come_in_silver_3, topic opening_2 THEN say available_silver-at-nikon
    support: 15
    probability: 0.3428
    alternatives: {available_silver-at-sony: 0.1371, nikon_the_sony_and_the_canon-at-counter: 0.3347, let-at-counter: 0.1853}
    source: compiled
    evidence: [camera-shop-0-000005#13, camera-shop-0-000159#4, camera-shop-0-000185#8]
  - rule: IF customer can_the_canon_eos_do_beauty_retouching, topic opening_2 THEN say no_not_equipped_with_glamour_retouch_effects-at-canon
    support: 16
    probability: 0.3666
    alternatives: {not_really_no-at-canon: 0.1375, nikon_the_sony_and_the_canon-at-counter: 0.318, let-at-counter: 0.1779}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer modes_on_the_eos, topic opening_2 THEN say no_not_full_of_preset_modes-at-canon
    support: 13
    probability: 0.327
    alternatives: {not_really_no-at-canon: 0.1258, one_is_full_of_preset_modes-at-sony: 0.0503, nikon_the_sony_and_the_canon-at-counter: 0.2953, let-at-counter: 0.2017}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer canon_a_dslr, topic opening_2 THEN say dslr_one-at-canon
    support: 23
    probability: 0.5037
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3938, let-at-counter: 0.1026}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer weigh_a_lot_2, topic opening_2 THEN say quite_heavy-at-canon
    support: 9
    probability: 0.3127
    alternatives: {not_really_no-at-sony: 0.2084, no_it_is_not_quite_heavy-at-sony: 0.1043, no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.1043, let-at-counter: 0.2703}
    source: compiled
    evidence: [camera-shop-0-000021#6, camera-shop-0-000123#9, camera-shop-0-000282#4]
  - rule: IF customer sony_full_manual_control, topic opening_2 THEN say fully_manual_if_you_want-at-sony
    support: 22
    probability: 0.5051
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3351, let-at-counter: 0.1598}
    source: compiled
    evidence: [camera-shop-0-000051#5, camera-shop-0-000052#20, camera-shop-0-000460#3]
  - rule: IF customer come_in_different_colors_2, topic opening_2 THEN say not_really_no-at-canon
    support: 8
    probability: 0.2942
    alternatives: {no_not_available_in_lots_of_colors-at-canon: 0.2207, no_not_available_in_lots_of_colors-at-sony: 0.2207, let-at-counter: 0.2644}
    source: compiled
    evidence: [camera-shop-0-000010#11, camera-shop-0-000027#4, camera-shop-0-000107#8]
  - rule: IF customer thank_3, topic opening_2 THEN say thanks_2-at-nikon
    support: 12
    probability: 0.3058
    alternatives: {thanks_2-at-canon: 0.1019, thanks_2-at-sony: 0.1019, nikon_the_sony_and_the_canon-at-counter: 0.2858, let-at-counter: 0.2046}
    source: compiled
    evidence: [camera-shop-0-000031#12, camera-shop-0-000057#10, camera-shop-0-000119#13]
  - rule: IF customer subject, topic opening_2 THEN say let-at-counter
    support: 2
    probability: 0.6817
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.314}
    source: compiled
    evidence: [camera-shop-0-001645#7]
  - rule: IF customer what_but_nikon, topic opening_2 THEN say how_can_i_help-at-middle
    support: 10
    probability: 0.4188
    alternatives: {nikon_3-at-nikon: 0.0838, let-at-counter: 0.2663, nikon_the_sony_and_the_canon-at-counter: 0.2312}
    source: compiled
    evidence: [camera-shop-0-000052#1, camera-shop-0-000106#1, camera-shop-0-000194#23]
  - rule: IF customer nikon_come_in_red, topic opening_2 THEN say available_in_red-at-nikon
    support: 13
    probability: 0.386
    alternatives: {no_it_is_not_available_in_red-at-sony: 0.0594, not_really_no-at-sony: 0.0594, nikon_the_sony_and_the_canon-at-counter: 0.3355, let-at-counter: 0.1598}
    source: compiled
    evidence: [camera-shop-0-000042#6, camera-shop-0-000114#4, camera-shop-0-000176#3]
  - rule: IF customer can_i_get_this_nikon, topic opening_2 THEN say available-at-nikon
    support: 12
    probability: 0.5069
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.313, let-at-counter: 0.1801}
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer sony_mirrorless, topic opening_2 THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.5038
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3502, let-at-counter: 0.146}
    source: compiled
    evidence: [camera-shop-0-000044#6, camera-shop-0-000190#12, camera-shop-0-000221#17]
  - rule: IF customer sony_come_in_pink, topic opening_2 THEN say no_it_is_not_available_in_pink-at-sony
    support: 9
    probability: 0.4554
    alternatives: {available_in_pink-at-nikon: 0.2024, no_it_is_not_available_in_pink-at-canon: 0.1012, let-at-counter: 0.241}
    source: compiled
    evidence: [camera-shop-0-000128#3, camera-shop-0-000195#3, camera-shop-0-000390#4]
  - rule: IF customer nikon_come_colors, topic opening_2 THEN say available_in_lots_of_colors-at-nikon
    support: 18
    probability: 0.5011
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.4229, let-at-counter: 0.0761}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer want_to_buy_the_eos, topic opening_2 THEN say counter-at-canon
    support: 10
    probability: 0.7347
    alternatives: {counter-at-nikon: 0.2205, nikon_the_sony_and_the_canon-at-counter: 0.0448}
    source: compiled
    evidence: [camera-shop-0-000085#3, camera-shop-0-000115#11, camera-shop-0-000269#7]
  - rule: IF customer sony_points_and_shoot, topic opening_2 THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 11
    probability: 0.3944
    alternatives: {not_really_no-at-sony: 0.1076, let-at-counter: 0.2759, nikon_the_sony_and_the_canon-at-counter: 0.222}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000424#5, camera-shop-0-000605#10]
  - rule: IF customer coolpix_a_dslr, topic opening_2 THEN say no_it_is_not_a_dslr-at-nikon
    support: 13
    probability: 0.4365
    alternatives: {not_really_no-at-nikon: 0.0671, nikon_the_sony_and_the_canon-at-counter: 0.3758, let-at-counter: 0.1206}
    source: compiled
    evidence: [camera-shop-0-000057#8, camera-shop-0-000320#4, camera-shop-0-000425#6]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want, topic opening_2 THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 8
    probability: 0.4823
    alternatives: {canon_fully_manual_if_you_want-at-canon: 0.422, nikon_the_sony_and_the_canon-at-counter: 0.0957}
    source: compiled
    evidence: [camera-shop-0-000060#6]
  - rule: IF customer able_to_do_long_exposures, topic opening_2 THEN say want_the_canon_it_is_able-at-canon
    support: 5
    probability: 0.2898
    alternatives: {want_the_canon_it_is_able-at-sony: 0.2898, able_to_do_long_exposures_one-at-sony: 0.1739, let-at-counter: 0.2465}
    source: compiled
    evidence: [camera-shop-0-000004#6, camera-shop-0-000147#7, camera-shop-0-000187#13]
  - rule: IF customer one_that_is_more_quite, topic opening_2 THEN say canon_is_the_one-at-canon
    support: 9
    probability: 0.5336
    alternatives: {want_quite_cheap-at-nikon: 0.2372, sony_is_the_one-at-sony: 0.1185, let-at-counter: 0.1107}
    source: compiled
    evidence: [camera-shop-0-000094#8, camera-shop-0-000184#8, camera-shop-0-000213#13]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic opening_2 THEN say no_it_is_not_a_mirrorless_camera-at-canon
    support: 7
    probability: 0.3524
    alternatives: {not_really_no-at-canon: 0.151, nikon_the_sony_and_the_canon-at-counter: 0.3246, let-at-counter: 0.1719}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer points, topic opening_2 THEN say how_can_i_help-at-middle
    support: 7
    probability: 0.3901
    alternatives: {thanks_2-at-sony: 0.1114, let-at-counter: 0.2589, nikon_the_sony_and_the_canon-at-counter: 0.2396}
    source: compiled
    evidence: [camera-shop-0-000006#1, camera-shop-0-000012#1, camera-shop-0-000030#1]
  - rule: IF customer what_colors_does_this_canon_come, topic opening_2 THEN say no_not_available_in_lots_of_colors-at-canon
    support: 9
    probability: 0.3475
    alternatives: {not_really_no-at-canon: 0.1545, nikon_the_sony_and_the_canon-at-counter: 0.3292, let-at-counter: 0.1689}
    source: compiled
    evidence: [camera-shop-0-000094#13, camera-shop-0-000192#8, camera-shop-0-000556#20]
  - rule: IF customer sony_come, topic opening_2 THEN say available_in_white-at-sony
    support: 10
    probability: 0.502
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.2581, let-at-counter: 0.2399}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000082#6, camera-shop-0-000088#8]
  - rule: IF customer can_i_control_everything_manually_on_the_nikon, topic opening_2 THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 9
    probability: 0.4123
    alternatives: {not_really_no-at-nikon: 0.0916, nikon_the_sony_and_the_canon-at-counter: 0.2953, let-at-counter: 0.2008}
    source: compiled
    evidence: [camera-shop-0-000464#3, camera-shop-0-000504#5, camera-shop-0-000539#7]
  - rule: IF customer something_equipped_with_many_autofocus_points, topic opening_2 THEN say equipped_with_many_autofocus_points_sony-at-sony
    support: 5
    probability: 0.3966
    alternatives: {want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon: 0.2379, equipped_with_many_autofocus_points_sony-at-nikon: 0.1586, let-at-counter: 0.2069}
    source: compiled
    evidence: [camera-shop-0-000491#4, camera-shop-0-000510#6, camera-shop-0-001183#3]
  - rule: IF customer purple, topic opening_2 THEN say available_in_purple-at-nikon
    support: 9
    probability: 0.505
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3272, let-at-counter: 0.1678}
    source: compiled
    evidence: [camera-shop-0-000007#41, camera-shop-0-000026#13, camera-shop-0-000112#3]
  - rule: IF customer something_great_at_high_iso_instead, topic opening_2 THEN say canon_is_the_one_that_is_great_at_high_iso-at-canon
    support: 6
    probability: 0.3343
    alternatives: {great_at_high_iso-at-canon: 0.1671, let-at-counter: 0.2535, nikon_the_sony_and_the_canon-at-counter: 0.245}
    source: compiled
    evidence: [camera-shop-0-001532#6]
  - rule: IF customer nikon_have_artistic_modes, topic opening_2 THEN say no_it_is_not_full_of_artistic_modes-at-nikon
    support: 8
    probability: 0.4019
    alternatives: {not_really_no-at-nikon: 0.1005, let-at-counter: 0.26, nikon_the_sony_and_the_canon-at-counter: 0.2376}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer nikon_2, topic opening_2 THEN say no_it_is_not_on_the_expensive_side-at-nikon
    support: 5
    probability: 0.3601
    alternatives: {no_unfortunately_this_one_is_not-at-nikon: 0.144, nikon_the_sony_and_the_canon-at-counter: 0.3423, let-at-counter: 0.1535}
    source: compiled
    evidence: [camera-shop-0-000040#4, camera-shop-0-000257#14, camera-shop-0-000440#3]
  - rule: IF customer tell_he_about, topic opening_2 THEN say sony_3-at-sony
    support: 5
    probability: 0.4795
    alternatives: {nikon_3-at-nikon: 0.3835, let-at-counter: 0.137}
    source: compiled
    evidence: [camera-shop-0-000569#3, camera-shop-0-000595#3, camera-shop-0-000657#4]
  - rule: IF customer one_expensive_side, topic opening_2 THEN say expensive_side-at-canon
    support: 5
    probability: 0.4126
    alternatives: {want_the_canon_it_is_on_the_expensive_side-at-canon: 0.4126, let-at-counter: 0.1747}
    source: compiled
    evidence: [camera-shop-0-000001#7, camera-shop-0-000088#21, camera-shop-0-000464#4]
  - rule: IF customer nikon_mirrorless, topic opening_2 THEN say no_it_is_not_a_mirrorless_camera-at-nikon
    support: 9
    probability: 0.3487
    alternatives: {not_really_no-at-nikon: 0.155, nikon_the_sony_and_the_canon-at-counter: 0.3365, let-at-counter: 0.1599}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer heavy, topic opening_2 THEN say quite_heavy-at-canon
    support: 5
    probability: 0.3592
    alternatives: {no_unfortunately_this_one_is_not_quite_heavy-at-sony: 0.1437, nikon_the_sony_and_the_canon-at-counter: 0.2718, let-at-counter: 0.2253}
    source: compiled
    evidence: [camera-shop-0-000170#7, camera-shop-0-000258#7, camera-shop-0-000680#12]
  - rule: IF customer how_heavy_is_the_canon, topic opening_2 THEN say no_not_very_light-at-canon
    support: 6
    probability: 0.3773
    alternatives: {not_really_no-at-canon: 0.1258, nikon_the_sony_and_the_canon-at-counter: 0.3154, let-at-counter: 0.1815}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer canon_have_bulb, topic opening_2 THEN say equipped-at-canon
    support: 10
    probability: 0.5068
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.4062, let-at-counter: 0.087}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer nikon_bulb, topic opening_2 THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.5042
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3393, let-at-counter: 0.1565}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer thank_which, topic opening_2 THEN say thanks_2-at-canon
    support: 6
    probability: 0.4766
    alternatives: {thanks_2-at-sony: 0.3177, let-at-counter: 0.2057}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer can_long_exposure_2, topic opening_2 THEN say no_it_is_not_able_to_do_long_exposures-at-nikon
    support: 7
    probability: 0.3535
    alternatives: {not_really_no-at-nikon: 0.1515, nikon_the_sony_and_the_canon-at-counter: 0.2825, let-at-counter: 0.2125}
    source: compiled
    evidence: [camera-shop-0-000059#7, camera-shop-0-000448#11, camera-shop-0-000652#3]
  - rule: IF customer one_that_is_more_full_modes, topic opening_2 THEN say sony_full_modes-at-sony
    support: 6
    probability: 0.5011
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3277, let-at-counter: 0.1712}
    source: compiled
    evidence: [camera-shop-0-000194#12, camera-shop-0-000448#10, camera-shop-0-000581#18]
  - rule: IF customer camera_expensive, topic opening_2 THEN say expensive_side-at-canon
    support: 6
    probability: 0.5034
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3606, let-at-counter: 0.136}
    source: compiled
    evidence: [camera-shop-0-000061#5, camera-shop-0-000331#25, camera-shop-0-000404#17]
  - rule: IF customer sony_have_a_full_frame_sensor, topic opening_2 THEN say no_not_a_full_frame_camera-at-sony
    support: 7
    probability: 0.3913
    alternatives: {not_really_no-at-sony: 0.1118, nikon_the_sony_and_the_canon-at-counter: 0.3338, let-at-counter: 0.1631}
    source: compiled
    evidence: [camera-shop-0-000428#5, camera-shop-0-000546#3, camera-shop-0-000712#11]
  - rule: IF customer eos_cheap, topic opening_2 THEN say no_it_is_not_quite_cheap-at-canon
    support: 5
    probability: 0.5033
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3, let-at-counter: 0.1968}
    source: compiled
    evidence: [camera-shop-0-000025#11, camera-shop-0-000429#4, camera-shop-0-000682#8]
  - rule: IF customer nikon_coolpix_come_in_pink, topic opening_2 THEN say available_in_pink-at-nikon
    support: 8
    probability: 0.5026
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3694, let-at-counter: 0.128}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer canon_eos_pricey, topic opening_2 THEN say expensive_side-at-canon
    support: 7
    probability: 0.5033
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3858, let-at-counter: 0.1108}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000105#21, camera-shop-0-000750#5]
  - rule: IF customer how_much_is_this_canon, topic opening_2 THEN say not_really_no-at-canon
    support: 5
    probability: 0.5026
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.2774, let-at-counter: 0.22}
    source: compiled
    evidence: [camera-shop-0-000042#9, camera-shop-0-000849#5, camera-shop-0-001438#1]
  - rule: IF customer uh, topic opening_2 THEN say anything_else-at-sony
    support: 3
    probability: 0.5042
    alternatives: {let-at-counter: 0.3175, nikon_the_sony_and_the_canon-at-counter: 0.1783}
    source: compiled
    evidence: [camera-shop-0-000015#7, camera-shop-0-000016#12, camera-shop-0-000307#9]
  - rule: IF customer sony_come_in_black, topic opening_2 THEN say available-at-sony
    support: 5
    probability: 0.5065
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3097, let-at-counter: 0.1838}
    source: compiled
    evidence: [camera-shop-0-000086#19, camera-shop-0-000134#2, camera-shop-0-000194#21]
  - rule: IF unknown, topic opening_2 THEN say let-at-counter
    support: 117
    probability: 0.6772
    alternatives: {nikon_the_sony_and_the_canon-at-counter: 0.3228}
    source: compiled
    evidence: [camera-shop-0-000037#6, camera-shop-0-000044#1, camera-shop-0-000050#4]
actions:
  family_pictures:
    role: customer
    says: for family pictures
    size: 1448
  thank:
    role: customer
    says:
      - thank you
      - thanks bye
      - okay thanks for the information
      - thank you very much
    size: 1430
  hi_or_hello:
    role: customer
    says:
      - hi
      - hello
      - good afternoon
      - hi there
      - excuse me
    size: 1391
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
      - what's the nikon like
      - what about the nikon coolpix
      - what's the nikon coolpix like
      - what's the coolpix like
      - tell me about the coolpix
    size: 391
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
  thank_much_or_excuse_or_snapshots:
    role: customer
    says:
      - excuse he
      - makes snapshots
      - dslr frame which art hi
      - the else in red
      - thank could very much
      - thank would very much
      - its unfortunately quite
      - problem so nice
      - easy there know scene
      - what's sony love
      - fancy shoot
    size: 348
    examples:
      - excuse
      - snapshots
      - thank could very much so
      - thank would very retouch
      - fancy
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
  point_and_shoot:
    role: customer
    says:
      - and is this easy to just point and shoot
      - um is it a point and shoot
      - is it easy to just point and shoot
      - is that camera easy to just point and shoot
      - um is that one a point and shoot
      - and is this camera easy to just point and shoot
      - um is this camera a point and shoot
      - and is this one easy to just point and shoot
      - is that camera a point and shoot
      - is this one a point and shoot
    size: 331
    examples:
      - and is it easy to just point and shoot
      - is that one a point and shoot
      - is this one easy to just point and shoot
      - um is that camera a point and shoot
      - um is this one a point and shoot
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
    size: 320
    examples:
      - and how good is the autofocus on this one
      - how good is the autofocus on that cameras
      - and how good is the autofocus on it
      - um how many autofocus points does that camera have
      - how many autofocus points does this one have
  retouch:
    role: customer
    says:
      - does this have retouch effects
      - and can this do beauty retouching
      - does it have retouch effects
      - can this one do beauty retouching
      - does this camera have retouch effects
      - does that camera have retouch effects
      - can that one do beauty retouching
      - and can that camera do beauty retouching
      - and can it do beauty retouching
      - um does this one have retouch effects
    size: 295
    examples:
      - um does it have retouch effects
      - um does that camera have retouch effects
  iso:
    role: customer
    says:
      - um how is the iso on this camera
      - how is the iso on that one
      - and does that one have high iso
      - and is thing one pricey
      - how is the iso on that camera
      - how is the iso on it
      - does this camera have high iso
      - does this one have high iso
      - um how is the iso on this one
    size: 241
    examples:
      - does that one have high iso
      - is thing one pricey
      - um how is the iso on that camera
      - um how is the iso on it
      - and does this camera have high iso
      - this one have high iso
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
  artistic_modes:
    role: customer
    says:
      - does this have artistic modes
      - are there art filters on this
      - are there art filters on it
      - does that one have artistic modes
      - and are there art filters on that camera
      - does it have artistic modes
      - um does this camera have artistic modes
    size: 212
    examples:
      - and are there art filters on it
      - does it have artistic mode
      - um does this cameras have artistic modes
  one:
    role: customer
    says:
      - does that one have bulb mode
      - does at games come white
      - and does that one weigh a lot
      - eh come available tokyo
      - um is the nikon heavy
    size: 212
    examples:
      - um does that one have bulb mode
      - does that one weigh a lot
      - is the nikon heavy
  can_long_exposure:
    role: customer
    says:
      - and can i take long exposure shots with this one
      - um can this do long exposure
      - can i take long exposure shots with it
      - can this camera do long exposure
      - and can i take long exposure shots with that camera
      - can this one do long exposure
    size: 204
    examples:
      - can i take long exposure shots with this one
      - and can i take long exposure shots with it
      - can this cameras do long exposure
      - um can this one do long exposure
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
    size: 204
  look:
    role: customer
    says:
      - i'm just browsing
      - i'm just having a look around
      - just looking thanks
    size: 199
  come_in_purple:
    role: customer
    says:
      - can i get this in purple
      - um does it come in purple
      - can i get it in purple
      - um does this come i purple
      - um does this come in purple
      - does that camera come in purple
    size: 192
    examples:
      - and can i get this in purple
      - does it come in purple
      - and can i get it in purple
      - um does this sony come i purple
      - does this come in purple
      - um does it come purple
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
    size: 180
  no_idea_yet_or_not_sure:
    role: customer
    says:
      - no idea yet
      - not sure really
      - hmm hard to say
    size: 171
  light:
    role: customer
    says:
      - is this light
      - and how heavy is this
      - um is that camera light
      - is it light
      - how heavy is this camera
      - and how heavy is that camera
      - and how heavy is it
      - is this camera light
      - how heavy is this one
      - um is that one light
    size: 166
    examples:
      - um is this light
      - and how heavy is this camera
      - um is that cameras light
      - how heavy is this
      - how heavy is it
      - um is this camera light
      - is that one light
  preset_modes:
    role: customer
    says:
      - um does it have preset modes
      - and are there scene modes on that camera
      - um does this one have preset modes
      - um does this camera have preset modes
      - and are there scene modes on this one
      - um does that one have preset modes
    size: 165
  control_manually_on_this_one:
    role: customer
    says:
      - can i control everything manually on this one
      - does this have full manual control
      - um does this one have full manual control
      - um does that one have full manual control
    size: 160
  come_in_pink:
    role: customer
    says:
      - is there a pink one
      - um does it come in pink
      - does that one come in pink
      - um does that camera come in pink
      - um does this camera come in pink
      - does this one come in pink
    size: 154
    examples:
      - does it come in pink
      - um does that one come in pink
      - does that camera come in pink
      - um does this cameras come in pink
      - um does this one come in pink
  scene_modes:
    role: customer
    says:
      - are there scene modes on this camera
      - um does this have preset modes
      - are there scene modes on that one
    size: 149
  full_frame_sensor:
    role: customer
    says:
      - um is this full frame
      - does this have a full frame sensor
      - is this camera full frame
      - and does this one have a full frame sensor
      - does that camera have a full frame sensor
      - and does it have a full frame sensor
      - and does that one have a full frame sensor
    size: 145
    examples:
      - is this full frame
      - and does this have a full frame sensor
      - um is this camera full frame
      - does this one have a full frame sensor
      - does it have a full frame sensor
      - does that one have a full frame sensor
  help_or_high_or_osaka:
    role: customer
    says:
      - help
      - high there
      - some osaka
      - good a often
      - its that later exposure
      - um does that come have buy mode
      - can i this if red uh
    size: 139
    examples:
      - get help
      - high
      - osaka
      - later exposures
      - um does that have buy mode
  expensive_or_sony:
    role: customer
    says:
      - is this expensive
      - and does this weigh a lot
      - and is it pricey
      - does this sony some in pink
      - um is it expensive
      - are there at filters on the sony
    size: 132
    examples:
      - does this weigh a lot
      - is it pricey
      - us does this sony some in red
      - is it expensive
      - are there at filters on this camera
  red:
    role: customer
    says:
      - does this come in red
      - and can i get that one in red
      - does that one come in red
      - um does this camera come in red
      - can i get this camera in red
      - does this one come in red
      - and can i get this one in red
      - and can i get it in red
    size: 130
    examples:
      - um does this come in red
      - can i get that one in red
      - does this camera come in red
      - can i get this cameras in red
      - um does this one come in red
      - can i get this one in red
      - can i get it in red
  come_in_silver:
    role: customer
    says:
      - is there a silver one
      - um does that one come in silver
      - um does that camera come in silver
    size: 129
    examples:
      - does that one come in silver
      - does that camera come in silver
  come_in_white:
    role: customer
    says:
      - is there a white version of this one
      - um does this come in white
      - is there a white version of that camera
      - does it come in white
      - does that camera come in white
      - does this one come in white
      - does that one come in white
    size: 123
    examples:
      - does this come in white
      - and is there a white version of that camera
      - um does it come in white
      - um does that camera come in white
      - um does this one come in white
      - um does that one come in white
  can_i_control_everything_manually:
    role: customer
    says:
      - um does it have full manual control
      - and can i control everything manually on it
      - does this camera have full manual control
      - and can i control everything manually on that camera
      - does that camera have full manual control
      - can i control everything manually on that one
    size: 123
    examples:
      - can i control everything manually on it
      - can i control everything manually on that camera
      - does that cameras have full manual control
      - and can i control everything manually on that one
      - can i control everything manually on its
  canon_eos:
    role: customer
    says:
      - are there scene modes on the canon eos
      - does the canon eos come in
      - is the canon eos expensive
    size: 122
    examples:
      - and are there scene modes on the canon eos
      - does the canon eos come in black
      - um is the canon eos expensive
      - are there scene modes on the canon
      - does the canon eos come in white
      - um is the canon you eos expensive
      - and are there scene modes on the canon
      - um does the canon eos come
  modes:
    role: customer
    says:
      - um does that camera have preset modes
      - are there scene modes on it
      - um does this camera come in white
      - does thing have art modes
      - does this one have pet modes
      - is that camera all point and shoot
    size: 110
    examples:
      - does this camera come in white
      - does this canon have art modes
      - does that camera have pet modes
      - is all point and shoot
  how_much:
    role: customer
    says:
      - um is it cheap
      - how much is this
      - how much is that camera
      - um is that camera cheap
      - how much is it
      - um is this camera cheap
    size: 108
    examples:
      - and how much is that camera
      - and how much is it
      - is this camera cheap
  dslr_camera:
    role: customer
    says:
      - and is this a proper dslr camera
      - is this a dslr
      - um is this camera a dslr
      - is that camera a dslr
      - um is that one a dslr
      - is this camera a proper dslr camera
    size: 104
    examples:
      - um is this a dslr
      - is this camera a dslr
      - um is that camera a dslr
      - is that one a dslr
      - this camera a proper dslr camera
  black:
    role: customer
    says:
      - and can i get this camera in black
      - does the eos come in black
      - can i get it in black
      - can i get that camera in black
      - does that one come in black
      - um does this one come in black
    size: 100
    examples:
      - can i get this camera in black
      - um does the canon eos come in black
      - and can i get it in black
      - and can i get that camera in black
      - um does that one come in black
      - does this one come in black
      - and can i get this camera in simple
      - does this come in black
  alpha:
    role: customer
    says:
      - is there something equipped with glamour retouch effects instead of that camera
      - is the alpha
      - how is the iso on the sony
      - can you tell me glamour this sony
      - um is the sony full frame
      - is the sony alpha a point and shoot
      - um does the alpha come in red
      - can i get the sony alpha in black
      - and is the alpha pricey
    size: 100
    examples:
      - is there something equipped with glamour retouch effects instead of that one
      - um is the alpha
      - um how is the iso on the sony
      - can you tell me glamour the coolpix
      - is the sony full frame
      - does the alpha come in red
      - can i get the sony alpha in purple
      - is the alpha pricey
  one_2:
    role: customer
    says:
      - and how much is this
      - is this cheap
      - how much is that one
      - is that one cheap
      - is this one cheap
      - how much is this one
    size: 95
    examples:
      - um is this cheap
      - um is this one cheap
      - and how much is this one
  mirrorless_cameras:
    role: customer
    says:
      - is this mirrorless
      - is this one of those mirrorless cameras
      - and is that camera one of those mirrorless cameras
      - is this camera mirrorless
      - is it mirrorless
    size: 94
    examples:
      - um is this mirrorless
      - and is this one of those mirrorless cameras
      - is that camera one of those mirrorless cameras
      - um is this camera mirrorless
      - um is it mirrorless
  one_expensive:
    role: customer
    says:
      - is this pricey
      - is that camera pricey
      - is that one expensive
      - is this one expensive
      - is this one pricey
    size: 88
    examples:
      - um is that one expensive
      - um is this one expensive
      - and is this one pricey
  full_frame:
    role: customer
    says:
      - um is it full frame
      - um is that camera full frame
      - um is this one full frame
      - is that one full frame
      - does this camera have a full frame sensor
    size: 87
    examples:
      - is this one full frame
      - and does this camera have a full frame sensor
  control_manually_on_the_canon:
    role: customer
    says:
      - and can i control everything manually on the canon
      - um does the eos have full manual control
      - can i control everything manually on the eos
      - does this canon have full manual control
      - um does the canon have full manual control
    size: 79
    examples:
      - can i control everything manually on the canon
      - um does the canon eos have full manual control
      - and can i control everything manually on the eos
      - um does this canon have full manual control
      - does the canon have full manual control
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
  high_iso:
    role: customer
    says:
      - and does this have high iso
      - does it have high iso
    size: 71
    examples:
      - does this have high iso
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
  art_filters_on_this_one:
    role: customer
    says:
      - um does this one have artistic modes
      - are there art filters on this one
      - um does that camera have artistic modes
    size: 61
    examples:
      - and are there art filters on this one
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
    size: 56
    examples:
      - um can this sony do long exposure
      - can the sony alpha do long exposure
      - and can i take long exposure shots with the sony alpha
      - and can i take long exposure shots with the alpha
      - this sony do long exposure
      - the sony alpha do long exposure
  black_2:
    role: customer
    says:
      - um does that camera in black
      - does this camera come in black
      - can i get that one in black
      - can i get this one in black
      - um does it come in black
    size: 55
    examples:
      - do that camera in black
      - um does this camera come in black
      - and can i get that one in black
      - and can i get this one in black
      - does it come in black
      - um does that camera have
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
  weigh_a_lot:
    role: customer
    says:
      - is this one heavy
      - does that camera weigh a lot
      - and does this one weigh a lot
      - does it weigh a lot
    size: 53
    examples:
      - that camera weigh a lot
      - does this one weigh a lot
      - and does it weigh a lot
      - and does that camera weigh a lot
      - one weigh a lot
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
  what_colors_come:
    role: customer
    says:
      - and what colors does this sony come in
      - what colors does it come in
      - and what colors does that one come in
    size: 48
    examples:
      - and what colors does the sony come in
      - and what colors does it come in
      - what colors does that one come in
      - and what colors does this come in
      - and what colors does this camera come in
  alpha_2:
    role: customer
    says:
      - are there art filters on the sony alpha
      - does the alpha have artistic modes
      - does have mode
    size: 47
    examples:
      - and are there art filters on the sony alpha
      - um does the alpha have artistic modes
      - are there art filters on the sony
  something_camera_instead:
    role: customer
    says:
      - is there something mirrorless camera instead of this one
      - do you have one that is more available in white
      - do you have one that is more available in silver
      - is there something available in silver instead of this
    size: 47
    examples:
      - is there something mirrorless camera instead of
      - is there something available in silver instead of this one
      - is there something mirrorless camera instead of it
      - is there something mirrorless camera instead of that one
      - is there something camera instead of this one
  come_in_silver_2:
    role: customer
    says:
      - um does it come in silver
      - and how heavy is that one
      - does this camera come in silver
      - um does this one come in silver
      - um does this camera have
    size: 47
    examples:
      - does it come in silver
      - how heavy is that one
      - um does this camera come in silver
      - does this one come in silver
      - does this camera have
  nikon_retouching:
    role: customer
    says:
      - can the nikon coolpix do beauty retouching
      - and can the nikon do beauty retouching
      - um does the nikon have retouch effects
      - does the coolpix have retouch effects
      - um does the nikon coolpix have retouch effects
      - um does this nikon have retouch effects
    size: 46
    examples:
      - and can the nikon coolpix do beauty retouching
      - can the nikon do beauty retouching
      - does the nikon have retouch effects
      - um does the coolpix have retouch effects
      - does the nikon coolpix have retouch effects
      - does this nikon have retouch effects
      - and can the nikon coolpix do beauty
      - and can this nikon do beauty retouching
  full_frame_eos:
    role: customer
    says:
      - is this canon full frame
      - and does the eos have a full frame sensor
      - and does the canon have a full frame sensor
      - um is the eos full frame
      - is the canon eos full frame
      - is this canon light
    size: 44
    examples:
      - um is this canon full frame
      - does the eos have a full frame sensor
      - does the canon have a full frame sensor
      - is the eos full frame
      - um is the canon eos full frame
      - is this canon
      - is this canon full
      - the eos have a full frame sensor
  tell_me_about_2:
    role: customer
    says:
      - tell me about the
      - what this many
    size: 43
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
    size: 43
    examples:
      - and are there art filters on the canon
      - um does this canon have artistic modes
      - and are there art filters on this canon
      - are there art filters on the canon eos
      - and are there art filters on the canon eos
  something_dslr_instead:
    role: customer
    says:
      - do you have one that is more very light
      - is there something dslr instead of this
    size: 42
    examples:
      - do you have one that is more
      - is there something dslr instead of this one
      - do you have one that is more dslr
      - is there something dslr instead of it
      - is there something dslr instead of that one
      - is other something dslr instead of this camera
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
  black_3:
    role: customer
    says:
      - and can i get this canon in black
      - um does that camera come in black
    size: 40
    examples:
      - can i get this canon in black
      - does that camera come in black
      - and can i get this canon in red
      - um does that camera come and in black
      - can i get this canon in red
      - and can i get this in black
  thank_2:
    role: customer
    says:
      - thank
      - everything
    size: 39
    examples:
      - thanks
      - okay everything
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
  sony_2:
    role: customer
    says:
      - how heavy is the sony alpha
      - um is this sony light
      - is the alpha light
      - um does this sony come in red
    size: 37
    examples:
      - and how heavy is the sony alpha
      - is this sony light
      - is the sony alpha light
      - does this sony come in red
      - and how heavy is the sony
      - um is the sony light
      - the sony alpha light
  bulb_mode:
    role: customer
    says:
      - um does this have bulb mode
      - um does this one have bulb mode
    size: 37
    examples:
      - does this have bulb mode
      - does this one have bulb mode
  more_available:
    role: customer
    says:
      - do you have one that is more available in purple
      - do you have one that is more available in red
      - do you have one that is more available in pink
      - do you have one that is more available in lots of colors
      - is there something available in purple instead of that camera
    size: 37
    examples:
      - do you have it one that is more available in purple
      - you have one that is more available in red
      - that is more available in pink
      - do your had one that is more available in lots of colors
      - is there something available in purple instead of that one
      - do um you have is more available in pink
      - is the there something available in purple instead of that camera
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
  much:
    role: customer
    says:
      - you very much
      - okay for the information
    size: 31
  bulb:
    role: customer
    says:
      - can this one do bulb exposures
      - um does the sony alpha have bulb mode
    size: 31
    examples:
      - and can this one do bulb exposures
      - does the sony alpha have bulb mode
      - and one do bulb exposures
      - um does the alpha have bulb mode
      - and can this one do bulb i exposures um
      - does the alpha have bulb mode
  canon:
    role: customer
    says:
      - is this heavy
      - and does this canon weigh a lot
      - um is the canon heavy
    size: 31
    examples:
      - um is this heavy
      - does this canon weigh a lot
      - is the canon heavy you
      - and does this canon weigh
      - um is the canon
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
  come_in_silver_3:
    role: customer
    says: does this come in silver
    size: 28
  can_the_canon_eos_do_beauty_retouching:
    role: customer
    says:
      - can the canon eos do beauty retouching
      - um does the eos have retouch effects
    size: 28
    examples:
      - and can the canon eos do beauty retouching
  modes_on_the_eos:
    role: customer
    says:
      - are there scene modes on the eos
      - um does the canon eos have preset modes
      - does the canon have preset modes
    size: 28
    examples:
      - and are there scene modes on the eos
      - does the canon eos have preset modes
      - are there scene modes on the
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
  weigh_a_lot_2:
    role: customer
    says:
      - um is this camera heavy
      - does this camera weigh a lot
      - does the alpha weigh a lot
    size: 27
    examples:
      - is this camera heavy
      - and does this camera weigh a lot
      - and does the alpha weigh a lot
      - does this camera weigh a long
      - does the sony alpha weigh a lot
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
  come_in_different_colors_2:
    role: customer
    says: does this come in different colors
    size: 25
    examples:
      - um does this come in different colors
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
  nikon_come_in_red:
    role: customer
    says:
      - um does it come in red
      - does the nikon come in red
    size: 24
    examples:
      - does it come in red
      - um does the nikon come in red
      - this nikon come in red
  can_i_get_this_nikon:
    role: customer
    says:
      - can i get this nikon in black
      - does the nikon come in black
      - and can i get the nikon in black
      - can i get the coolpix in black
    size: 24
    examples:
      - and can i get this nikon in black
      - um does the nikon come in black
      - can i get the nikon in black
      - can i get the coolpix in red
      - can i get the nikon in purple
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
  sony_come_in_pink:
    role: customer
    says: um does the sony come in pink
    size: 23
    examples:
      - does the sony come in pink
      - um does this sony come in pink
      - does this sony come in pink
      - um does the sony alpha come in pink
      - does the sony alpha come in pink
      - um does the come in pink
  nikon_come_colors:
    role: customer
    says:
      - um does the nikon come in different colors
      - and what colors does the coolpix come in
    size: 22
    examples:
      - does the nikon come in different colors
      - what colors does the coolpix come in
      - um does the nikon come in different colors a
      - and what colors does the nikon coolpix come in
      - um does this nikon come in different colors
      - and what colors does the nikon come in
  want_to_buy_the_eos:
    role: customer
    says: i want to buy the eos
    size: 21
  art_filters_on_that_one:
    role: customer
    says: are there art filters on that one
    size: 21
  thank_i_ll_buy:
    role: customer
    says:
      - is the that one a colors
      - okay i thank i'll buy this canon
      - i'll the nikon
    size: 21
    examples:
      - um is that one a colors
      - okay i thank i'll buy this nikon
      - okay i thank i'll buy sony
  sony_points_and_shoot:
    role: customer
    says:
      - and is they sony easy to out points and shoot
      - is this sony a point and shoot
      - is the alpha a point and shoot
    size: 21
    examples:
      - and is this sony easy to out point shoot
      - um is this sony a point and shoot
      - um is the alpha a point and shoot
      - is the sony alpha easy to out point and shoot
      - this sony a point and shoot
      - um its the alpha a point and shoot
      - hard is this you sony easy to out point and shoot
      - its this sony a point and shoot
  most_right_see_out:
    role: customer
    says: most right most see out of
    size: 20
  mode_one_fine:
    role: customer
    says: does mode one fine
    size: 19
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
  white_version:
    role: customer
    says: is there a white version of it
    size: 17
    examples:
      - and is there a white version of it
      - is there a white version of
  one_that_is_more_quite:
    role: customer
    says: do you have one that is more quite cheap
    size: 17
    examples:
      - do you have one that is more quite heavy
  canon_one_of_those_mirrorless_cameras:
    role: customer
    says:
      - is the canon one of those mirrorless cameras
      - is the eos heavy
    size: 17
    examples:
      - and is the canon one of those mirrorless cameras
      - is this canon one of those mirrorless cameras
  points:
    role: customer
    says:
      - points
      - if
    size: 17
    examples:
      - point
  what_colors_does_this_canon_come:
    role: customer
    says:
      - what colors does this canon come in
      - and what colors does the eos come in
    size: 16
    examples:
      - and what colors does this canon come in
      - what colors does the eos come in
      - what colors does the canon come in
      - and what colors does the canon come in
  sony_come:
    role: customer
    says:
      - and is there a white version of the sony
      - does this sony come in white
      - does the sony come in red
    size: 16
    examples:
      - is there a white version of the sony
      - does the sony come in white
      - do the sony come in red
      - um dog this sony come in white
      - does the sony come in purple
      - us does sony come in white
  can_i_control_everything_manually_on_the_nikon:
    role: customer
    says: can i control everything manually on the nikon coolpix
    size: 15
    examples:
      - and can i control everything manually on the nikon coolpix
      - can i control everything manually on the nikon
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
  purple:
    role: customer
    says:
      - does this nikon come in purple
      - and can i get that one in purple
      - the coolpix camera an black
    size: 14
    examples:
      - um does this nikon come in purple
      - can i get that one in purple
  one_that_is_more_equipped:
    role: customer
    says: do you have one that is more equipped with bulb mode
    size: 13
    examples:
      - do you have one that is more equipped cameras
      - do you have one that is more equipped with glamour retouch effects
  um:
    role: customer
    says: um is this
    size: 13
    examples:
      - um is
      - is this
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
  nikon_have_artistic_modes:
    role: customer
    says: does this nikon have artistic modes
    size: 13
    examples:
      - um does this nikon have artistic modes
  shot_photos_canon:
    role: customer
    says: shot photos canon
    size: 13
  nikon_2:
    role: customer
    says:
      - is the nikon coolpix mirrorless
      - is the nikon expensive
      - and its the nikon pricey
    size: 13
    examples:
      - um is the nikon coolpix mirrorless
      - um is the nikon expensive
      - is the nikon pricey
      - but as the nikon coolpix mirrorless
      - and is the nikon pricey and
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
  nikon_mirrorless:
    role: customer
    says:
      - is this nikon mirrorless
      - and is the nikon one of those mirrorless cameras
    size: 13
    examples:
      - um is this nikon mirrorless
      - is the nikon one of those mirrorless cameras
      - is this nikon mirrorless oh
      - is this nikon one of those mirrorless cameras
      - is the nikon mirrorless
      - um is the nikon mirrorless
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
  sony_alpha_have_retouch:
    role: customer
    says:
      - um does the sony alpha have retouch effects
      - and is the sony pricey
    size: 11
    examples:
      - does the sony alpha have retouch perfect
      - and is this sony pricey
      - modes the sony alpha have retouch you effects
  one_a_proper_dslr_camera:
    role: customer
    says: is this one a proper dslr camera
    size: 11
    examples:
      - and is this one a proper dslr camera
  come:
    role: customer
    says: tell come the
    size: 11
    examples:
      - come the
  thank_which:
    role: customer
    says:
      - thank you very which
      - thank you here much
    size: 11
  can_long_exposure_2:
    role: customer
    says:
      - can the coolpix do long exposure
      - can this nikon do long exposure
    size: 11
    examples:
      - um can the coolpix do long exposure
      - um can this nikon do long exposure
      - the coolpix do long exposure
      - can this nikon do exposures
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
  camera_expensive:
    role: customer
    says: is that camera expensive
    size: 10
    examples:
      - um is that camera expensive
      - that camera expensive
      - is this camera expensive
  sony_have_a_full_frame_sensor:
    role: customer
    says: and does this sony have a full frame sensor
    size: 10
    examples:
      - does this sony have a full frame sensor
      - and does the sony have a full frame sensor
  eos_cheap:
    role: customer
    says: is the eos cheap
    size: 9
    examples:
      - um is the eos cheap
      - as the eos cheap
      - is the canon eos cheap
  can_it_do_bulb_exposures:
    role: customer
    says: and can it do bulb exposures
    size: 9
    examples:
      - can it do bulb exposures
  white_version_of_the_eos:
    role: customer
    says: is there a white version of the eos
    size: 9
    examples:
      - and is there a white version of the eos
      - is there a white version of the alpha
      - any is there a white version of the eos i
  nikon_coolpix_come_in_pink:
    role: customer
    says:
      - does the nikon coolpix come in pink
      - does the coolpix come pink
    size: 9
    examples:
      - um does the nikon coolpix come in pink
  sony_heavy:
    role: customer
    says:
      - is the sony heavy
      - is this sony heavy
    size: 9
    examples:
      - um is the sony heavy
      - does the sony heavy high iso
  you:
    role: customer
    says: you
    size: 8
  how_is_the_iso_on_this_sony:
    role: customer
    says: how is the iso on this sony
    size: 8
    examples:
      - um how is the iso on this sony
      - know as the iso on this sony
  canon_eos_pricey:
    role: customer
    says: and is the canon eos pricey
    size: 8
    examples:
      - is the canon eos pricey
      - and is the canon pricey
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
  white_version_of_the_nikon:
    role: customer
    says: and is there a white version of the nikon coolpix
    size: 8
    examples:
      - is there a white version of the nikon
      - and is there a white version of the nikon stopping
      - white version of the nikon
      - hard is there white version of the nikon coolpix
  and:
    role: customer
    says: and
    size: 8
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
  how_much_is_this_canon:
    role: customer
    says:
      - and how much is this canon
      - um is the canon a point
    size: 7
    examples:
      - how much is this canon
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
  point_any_shoot:
    role: customer
    says: is it a point any shoot
    size: 6
    examples:
      - as canon the a point any shoot
      - um is this fine a point any shoot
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
  alpha_expensive:
    role: customer
    says: is the alpha expensive
    size: 5
    examples:
      - um is the alpha expensive
      - is the sony alpha expensive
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
  how_easy:
    role: customer
    says: how easy is the sony
    size: 5
    examples:
      - and how easy is the canon eos
      - and how easy is this
      - how easy is this long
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
  sony_come_in_black:
    role: customer
    says: does this sony come in black
    size: 5
    examples:
      - the sony come in black
      - um does the sony come in black
      - um does these sony come in black
  other_see_modes_on_this_canon:
    role: customer
    says: and are other see modes on this canon
    size: 5
  nikon_coolpix_pricey:
    role: customer
    says: is the nikon coolpix pricey
    size: 4
    examples:
      - and is the nikon coolpix pricey
  sony_have_high_iso:
    role: customer
    says: does the sony have high iso
    size: 3
    examples:
      - does this sony have high iso
      - does sony have high iso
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
    size: 1345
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
    size: 914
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
    says:
      - it is equipped with glamour retouch effects
      - yeah this one is equipped with glamour retouch effects
      - yes it is equipped with glamour retouch effects which makes it great for pet pictures
    location: nikon
    size: 141
    examples:
      - it is equipped with glamour retouch effects which makes it great for pet pictures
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
  sony_3-at-sony:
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
    size: 1293
  thanks_2-at-canon:
    role: agent
    says:
      - great thanks for your time have a great afternoon
      - have a nice day
      - thank you for coming
      - thanks for stopping by
    location: canon
    size: 1480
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
    size: 636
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
  nikon_3-at-nikon:
    role: agent
    says:
      - this is the nikon it is a great camera
      - the nikon is one of our most popular models
      - let me introduce the nikon
    location: nikon
    size: 397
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
  able_to_do_long_exposures_one-at-sony:
    role: agent
    says:
      - yes it is able to do long exposures
      - yeah this one is able to do long exposures
    location: sony
    size: 277
  available-at-sony:
    role: agent
    says:
      - it is available in black
      - yeah this one is available in black
      - yes it iso available in look
    location: sony
    size: 200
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
    size: 914
  full_frame_camera-at-canon:
    role: agent
    says:
      - yes it is a full frame camera
      - yeah this one is a full frame camera
    location: canon
    size: 130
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
    size: 636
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
    size: 1293
  no_not_available_in_lots_of_colors-at-sony:
    role: agent
    says:
      - no unfortunately this one is not available in lots of colors
      - no it is not available in lots of colors
    location: sony
    size: 77
  canon_is_the_one-at-canon:
    role: agent
    says: the canon is the one that is quite heavy
    location: canon
    size: 24
    examples:
      - canon is the one i that is quite heavy
      - the canon is the one that is a dslr
      - the canon is the one that is available in black
  available-at-canon:
    role: agent
    says:
      - it is available in black
      - yeah this one is available in black
      - yes it iso available in look
    location: canon
    size: 200
  no_it_is_not_a_point_and_shoot_camera-at-canon:
    role: agent
    says:
      - no it is not a point and shoot camera
      - no unfortunately this one is not a point and shoot camera
    location: canon
    size: 191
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
    size: 1345
  want_the_nikon_it_is_available-at-nikon:
    role: agent
    says:
      - then you want the nikon it is available in red
      - the nikon is the one that is available in purple
      - then you want the nikon it is very light
    location: nikon
    size: 75
    examples:
      - then you want the nikon it is available
      - then you want the sony it is very light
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
    location: canon
    size: 102
    examples:
      - no it is not available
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
    size: 1293
  one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon:
    role: agent
    says:
      - the is one of our most popular models
      - this is the sony it is all great camera
      - let make introduce nikon
    location: canon
    size: 51
    examples:
      - is one of our most popular models
      - this the sony it is all great camera
      - let make introduce sony
      - one of our most popular models
  counter-at-canon:
    role: agent
    says:
      - excellent choice let's go to the counter
      - great i'll ring you up at the counter
      - thank you i'll get one for you
    location: canon
    size: 636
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
  no_know_available-at-sony:
    role: agent
    says: no unfortunately this one is know available in purple
    location: sony
    size: 8
    examples:
      - not unfortunately this one is know available in lots of
      - no i is know available in purple
      - no it is know available in pink
      - no unfortunately this one know available in pink
      - no is know available in real
      - no unfortunately this so on is uh know available in purple
  quite_cheap-at-sony:
    role: agent
    says:
      - yes it is quite cheap
      - yeah this one is quite cheap
    location: sony
    size: 213
  great_at_high_iso-at-canon:
    role: agent
    says:
      - yes it is great at high iso
      - yes it is great at high iso which an expert like you will appreciate
      - yeah this one is great at high iso
    location: canon
    size: 186
    examples:
      - it is great at high iso which an expert like you will appreciate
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
  available_i_back-at-nikon:
    role: agent
    says:
      - i should mention it is available in black
      - it is available i back
    location: nikon
    size: 52
    examples:
      - nice thing is that it is available i back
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
    size: 200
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
    size: 914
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
    size: 191
  no_not_available_in_silver-at-canon:
    role: agent
    says:
      - no unfortunately this one is not available in silver
      - no it is not available in silver
    location: canon
    size: 54
  no_it_is_not_available-at-sony:
    role: agent
    says:
      - no it is not available in purple
      - no unfortunately this one is not available in purple
      - no it is not available in
    location: sony
    size: 102
  thanks_3-at-sony:
    role: agent
    says: thanks for by
    location: sony
    size: 17
    examples:
      - thanks for by and
      - thanks for
  no_it_is_not_full_of_artistic_modes-at-nikon:
    role: agent
    says:
      - no it is not full of artistic modes
      - no unfortunately this one is not full of artistic modes
    location: nikon
    size: 184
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
    size: 277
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
    size: 184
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
  sony_3-at-canon:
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
  available_i_back-at-canon:
    role: agent
    says:
      - i should mention it is available in black
      - it is available i back
    location: canon
    size: 52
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
  sony_3-at-nikon:
    role: agent
    says:
      - the sony is one of our most popular models
      - this is the sony it is a great camera
      - let me introduce the sony
    location: nikon
    size: 393
  available_fine-at-nikon:
    role: agent
    says: yes it is available fine what
    location: nikon
    size: 23
    examples:
      - yes it is available fine
      - it is available fine back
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
  one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony:
    role: agent
    says:
      - the is one of our most popular models
      - this is the sony it is all great camera
      - let make introduce nikon
    location: sony
    size: 51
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
  take_your_fine-at-sony:
    role: agent
    says: take your fine
    location: sony
    size: 17
    examples:
      - exposure take your fine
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
  one_3-at-sony:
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
  canon_2-at-nikon:
    role: agent
    says:
      - this is the canon it is a great camera
      - let me introduce the canon
      - the canon is one of our most popular models
    location: nikon
    size: 394
  one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon:
    role: agent
    says:
      - the is one of our most popular models
      - this is the sony it is all great camera
      - let make introduce nikon
    location: nikon
    size: 51
  sony_is_the_one-at-sony:
    role: agent
    says: the sony is the one that is very light
    location: sony
    size: 13
    examples:
      - the sony is the one that is a
      - the sony is the one that is quite cheap
  nikon_is_the_one_that_is_equipped_with_glamour-at-nikon:
    role: agent
    says: the nikon is the one that is equipped with glamour retouch effects
    location: nikon
    size: 6
    examples:
      - the nikon is he one that is equipped with glamour retouch
  nikon_3-at-sony:
    role: agent
    says:
      - this is the nikon it is a great camera
      - the nikon is one of our most popular models
      - let me introduce the nikon
    location: sony
    size: 397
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
  available_i_back-at-sony:
    role: agent
    says:
      - i should mention it is available in black
      - it is available i back
    location: sony
    size: 52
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
  dslr_one-at-sony:
    role: agent
    says:
      - yes it is a dslr
      - yeah this one is a dslr
    location: sony
    size: 76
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
  camera_is_very_light-at-nikon:
    role: agent
    says: this camera is very light
    location: nikon
    size: 29
  full_frame_camera-at-nikon:
    role: agent
    says:
      - yes it is a full frame camera
      - yeah this one is a full frame camera
    location: nikon
    size: 130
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
  point_and_shot_camera-at-nikon:
    role: agent
    says:
      - yeah this one is a point and shot camera
      - no it is not a point any shoot camera
    location: nikon
    size: 14
    examples:
      - no it is a point and shots camera
      - not is not a point any shoot camera
      - this one is a point and shot camera which it suitable sports
      - no oh i is not a point any shoot camera
      - no unfortunately this one not a point and shots camera i
      - then the you want the hiking it is a point any shoot camera
      - this come is a point and shot camera which make it suitable for travel
      - yeah this one is a point any shot camera
  no_it_is_not_on_the_expensive_side-at-nikon:
    role: agent
    says: no it is not on the expensive side
    location: nikon
    size: 41
  available_fine-at-sony:
    role: agent
    says: yes it is available fine what
    location: sony
    size: 23
  great_ring_you_but_at_the_counter-at-canon:
    role: agent
    says: great i'll ring you but at the counter
    location: canon
    size: 11
    examples:
      - great i'll ring you but at counter
      - great here ring you but at the counter
      - great different ring you but at the counter
      - real i'll ring you but at them counter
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
  know-at-sony:
    role: agent
    says: know really no
    location: sony
    size: 10
    examples:
      - know really
      - know really and
      - know really not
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
  fine_of_our_most_popular_models-at-nikon:
    role: agent
    says: the canon is fine of our most popular models
    location: nikon
    size: 9
    examples:
      - canon is fine of our most popular
      - the sony is fine of our most popular models
      - the nikon is fine of our most popular models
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
  nikon_3-at-canon:
    role: agent
    says:
      - this is the nikon it is a great camera
      - the nikon is one of our most popular models
      - let me introduce the nikon
    location: canon
    size: 397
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
    sha256: ad43c41c47f90dc953908dbd68fcbf16bb77dd734896b5dbbf2ac97fa2ee8c2c
