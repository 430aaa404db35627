# camera-shop-curiosity: compiled by cuecard from build/camera-shop.jsonl (2000 interactions, 26129 turns).
# 8 topics (closing, opening, canon, nikon, sony, closing_3, closing_2, opening_2), 188 customer acts, 224 agent acts, 1426 rules.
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
    agent_acts: 246
    customer_clustered: 0.9017
    agent_clustered: 0.8482
    topics: 8
    rules: 1426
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
      - ll_3-at-sony
      - buy
      - think_for_stopping-at-sony
    triggers:
      - buy
      - time-at-sony
      - thanks_2-at-sony
      - ll_3-at-sony
      - think_for_stopping-at-sony
  opening:
    actions:
      - nikon_the_sony-at-middle
      - can_i_help-at-middle
      - let-at-middle
      - what-at-middle
      - what_kind_of_photos-at-middle
      - let_me_know-at-middle
      - hi_or_hello
      - camera
      - family_pictures
      - come
      - coming_before_a_camera
      - what_but_nikon
      - tell_me_about
      - excuse_or_snapshots
      - idea_yet_or_hard_to_say
      - having_a_look_around
      - mode_one_fine
      - thank_would_or_high_or_osaka
      - points
      - version
      - let_s_have_a_look-at-middle
      - what-at-counter
      - let_me_know-at-counter
      - how_cats_i_help-at-middle
      - all_no-at-middle
      - let_me_shot-at-middle
      - thing_2-at-middle
      - sure_i_have_just_the_think-at-middle
    triggers:
      - hi_or_hello
      - having_a_look_around
      - family_pictures
      - can_i_help-at-middle
      - nikon_the_sony-at-middle
      - let-at-middle
      - all_no-at-middle
      - what-at-middle
      - let_me_know-at-middle
      - what-at-counter
      - what_kind_of_photos-at-middle
      - let_me_know-at-counter
      - let_me_shot-at-middle
      - how_cats_i_help-at-middle
      - thing_2-at-middle
      - let_s_have_a_look-at-middle
      - sure_i_have_just_the_think-at-middle
  canon:
    actions:
      - not_really_no-at-canon
      - canon_it_is_a_great_camera-at-canon
      - anything_else-at-canon
      - great_at_high_iso-at-canon
      - equipped_with_a_bulb-at-canon
      - expensive_side-at-canon
      - fully_manual_if_you_want-at-canon
      - dslr_2-at-canon
      - quite_heavy-at-canon
      - not_equipped_with_many_autofocus_points-at-canon
      - one_nice_thing_bulb-at-canon
      - not_very_light-at-canon
      - canon_eos
      - how_autofocus
      - dslr_camera
      - not_available_in_red-at-canon
      - canon_a_dslr
      - mirrorless
      - iso_on_this_canon
      - available_in_black-at-canon
      - no_it_is_not_a_point_and_shoot_camera-at-canon
      - control_manually_on_the_canon
      - not_quite_cheap-at-canon
      - no_unfortunately_this_one_is_not_available-at-canon
      - full_frame_camera-at-canon
      - no_not_full_of_preset-at-canon
      - silver_one
      - able_to_do_long_exposures_2-at-canon
      - dslr
      - pricey
      - modes
      - camera_is_on_the_expensive_side-at-canon
      - no_not_equipped_with_glamour_retouch-at-canon
      - weigh_a_lot
      - art_filters_on_that_one
      - artistic_modes
      - canon_weigh_a_lot
      - full_manual_control
      - should_mention_it_is_available-at-canon
      - camera_is_a_dslr-at-canon
      - heavy
      - how_heavy
      - no_it_is_not_available_in_pink-at-canon
      - not_a_mirrorless_camera-at-canon
      - can_this_do_bulb
      - no_not_available_in_lots-at-canon
      - black
      - something_great_at_high_iso_instead
      - not_full_of_artistic_modes-at-canon
      - let-at-canon
      - how_is_the_iso
      - all_no-at-canon
      - not_available_in_purple-at-canon
      - now_unfortunately_this_one_is_not_available-at-canon
      - what_kind_of_photos-at-canon
      - what-at-canon
      - ring_you_up_at_the_counter-at-canon
      - which_makes_it_good_or_art_school-at-canon
      - one_nice_thing_is_that_it_is_fully_manual-at-canon
      - light_2-at-canon
      - should_mention_it_is_quite_heavy-at-canon
      - full_frame_camera_which_makes_it_good-at-canon
      - lot-at-canon
      - not_real_no-at-canon
      - not_available_in_white-at-canon
      - want_quite_cheap-at-nikon
      - not_suitable_in_white-at-canon
      - great_i_ll_ring_you_but_at_the_counter-at-canon
      - sony_is_the_one_that_is_full_modes-at-sony
      - one_of_our_most_popular_models-at-canon
      - thanks_3-at-canon
    triggers:
      - canon_it_is_a_great_camera-at-canon
      - not_really_no-at-canon
      - not_very_light-at-canon
      - expensive_side-at-canon
      - full_frame_camera-at-canon
      - available_in_black-at-canon
      - no_it_is_not_a_point_and_shoot_camera-at-canon
      - no_not_equipped_with_glamour_retouch-at-canon
      - dslr_2-at-canon
      - not_available_in_red-at-canon
      - anything_else-at-canon
      - all_no-at-canon
      - not_available_in_purple-at-canon
      - no_not_available_in_lots-at-canon
      - not_a_mirrorless_camera-at-canon
      - now_unfortunately_this_one_is_not_available-at-canon
      - quite_heavy-at-canon
      - great_at_high_iso-at-canon
      - what_kind_of_photos-at-canon
      - what-at-canon
      - let-at-canon
      - fully_manual_if_you_want-at-canon
      - not_quite_cheap-at-canon
      - equipped_with_a_bulb-at-canon
      - no_unfortunately_this_one_is_not_available-at-canon
      - ring_you_up_at_the_counter-at-canon
      - no_not_full_of_preset-at-canon
      - able_to_do_long_exposures_2-at-canon
      - no_it_is_not_available_in_pink-at-canon
      - not_full_of_artistic_modes-at-canon
      - which_makes_it_good_or_art_school-at-canon
      - camera_is_on_the_expensive_side-at-canon
      - not_equipped_with_many_autofocus_points-at-canon
      - one_nice_thing_is_that_it_is_fully_manual-at-canon
      - should_mention_it_is_available-at-canon
      - light_2-at-canon
      - should_mention_it_is_quite_heavy-at-canon
      - camera_is_a_dslr-at-canon
      - full_frame_camera_which_makes_it_good-at-canon
      - lot-at-canon
      - one_nice_thing_bulb-at-canon
      - not_real_no-at-canon
      - not_available_in_white-at-canon
      - thanks_3-at-canon
      - want_quite_cheap-at-nikon
      - not_suitable_in_white-at-canon
      - great_i_ll_ring_you_but_at_the_counter-at-canon
      - sony_is_the_one_that_is_full_modes-at-sony
      - one_of_our_most_popular_models-at-canon
    words:
      - canon
      - eos
  nikon:
    actions:
      - not_really_no-at-nikon
      - nikon_4-at-nikon
      - anything_else-at-nikon
      - light_2-at-nikon
      - one_of_those_mirrorless_cameras
      - available_in_red-at-nikon
      - about_the_nikon
      - manual_control
      - not_a_mirrorless_camera-at-nikon
      - nikon_it_is_available-at-nikon
      - available_in_lots_of_colors-at-nikon
      - one_or_weigh_a_lot
      - nikon_light
      - full_frame
      - equipped_with_glamour_retouch_effects-at-nikon
      - point_and_shoot_camera-at-nikon
      - equipped_with_many_autofocus_points-at-nikon
      - available_in_pink-at-nikon
      - full_of_preset_modes-at-nikon
      - quite_cheap-at-nikon
      - no_not_fully_manual_if_you_want-at-nikon
      - all_no-at-nikon
      - light_which_makes_it_good_for_the_outdoors-at-nikon
      - available_in_silver-at-nikon
      - all_in_red-at-nikon
      - no_it_is_not_quite_heavy-at-nikon
      - available_in_purple-at-nikon
      - no_it_is_not_equipped_with_a_bulb_mode-at-nikon
      - not_great_at_high_iso-at-nikon
      - should_mention_it_is_available-at-nikon
      - available_in_black-at-nikon
      - now-at-nikon
      - not_full_of_artistic_modes-at-nikon
      - not_available_in_white-at-nikon
      - no_it_is_not_able-at-nikon
      - no_it_is_not_a_dslr-at-nikon
      - one_nice_thing_is_that_it_is_available_in_silver-at-nikon
      - not_a_full_frame_camera-at-nikon
      - sony_it_is_available-at-sony
      - want_the_canon_it_is_on_the_expensive_side-at-canon
      - no_unfortunately_this_one_quite_heavy-at-nikon
      - nice_thing_is_that_it_is_available-at-nikon
      - what-at-nikon
      - what_kind_of_photos-at-nikon
      - one_is_not_on_the_expensive_side-at-nikon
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
      - sony_3-at-nikon
      - camera_is_equipped_retouch_effects-at-nikon
      - available_an_pink-at-nikon
      - want_the_canon_it_is_able-at-sony
      - canon_is_the_one-at-canon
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
      - all_no-at-nikon
      - full_of_preset_modes-at-nikon
      - point_and_shoot_camera-at-nikon
      - nikon_4-at-nikon
      - want_the_canon_it_is_able-at-sony
      - light_which_makes_it_good_for_the_outdoors-at-nikon
      - available_in_silver-at-nikon
      - canon_is_the_one-at-canon
      - nikon_it_is_available-at-nikon
      - all_in_red-at-nikon
      - no_it_is_not_quite_heavy-at-nikon
      - available_in_purple-at-nikon
      - not_really_no-at-nikon
      - no_it_is_not_equipped_with_a_bulb_mode-at-nikon
      - light_2-at-nikon
      - not_great_at_high_iso-at-nikon
      - should_mention_it_is_available-at-nikon
      - quite_cheap-at-nikon
      - available_in_black-at-nikon
      - now-at-nikon
      - available_in_red-at-nikon
      - available_in_lots_of_colors-at-nikon
      - not_full_of_artistic_modes-at-nikon
      - not_available_in_white-at-nikon
      - no_it_is_not_able-at-nikon
      - no_it_is_not_a_dslr-at-nikon
      - not_a_mirrorless_camera-at-nikon
      - available_in_pink-at-nikon
      - one_nice_thing_is_that_it_is_available_in_silver-at-nikon
      - not_a_full_frame_camera-at-nikon
      - sony_it_is_available-at-sony
      - want_the_canon_it_is_on_the_expensive_side-at-canon
      - no_unfortunately_this_one_quite_heavy-at-nikon
      - nice_thing_is_that_it_is_available-at-nikon
      - what-at-nikon
      - let-at-nikon
      - what_kind_of_photos-at-nikon
      - one_is_not_on_the_expensive_side-at-nikon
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
      - sony_3-at-nikon
      - camera_is_equipped_retouch_effects-at-nikon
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
      - no_not_equipped_with_glamour_retouch-at-sony
      - equipped_with_many_autofocus_points-at-sony
      - about_the_sony
      - sony
      - not_great_at_high_iso-at-sony
      - able_to_do_long_exposures_2-at-sony
      - point_and_shoot
      - not_available_in_purple-at-sony
      - light_2-at-sony
      - no_unfortunately_this_one_quite_heavy-at-sony
      - tell_me_about_2
      - available_in_silver-at-sony
      - quite_cheap-at-sony
      - retouch
      - full_of_artistic_modes-at-sony
      - no_it_is_not_a_dslr-at-sony
      - tell_me_about_sony
      - come_in_purple
      - not_suitable_in_white-at-sony
      - fully_manual_if_you_want-at-sony
      - available_in_black-at-sony
      - mirrorless_camera-at-sony
      - full_of_preset_modes-at-sony
      - no_not_available_in_lots-at-sony
      - available_in_white-at-sony
      - no_know_available-at-sony
      - no_it_is_not_a_point_and_shoot_camera-at-sony
      - ring_you_up_at_the_counter-at-sony
      - no_it_is_not_on_the_expensive_side-at-sony
      - not_available_in_red-at-sony
      - what-at-sony
      - one_is_not_on_the_expensive_side-at-sony
      - no_it_is_not_quite_heavy-at-sony
      - one_of_our_most_popular_models-at-sony
      - full_of_preset_modes_which_makes-at-sony
      - not_a_full_frame_camera-at-sony
      - camera_is_very_light-at-sony
      - light_which_makes_it_good_for_the_outdoors-at-sony
      - nikon_is_the_one_that_is_equipped_with_glamour-at-nikon
      - nikon_4-at-sony
      - expensive_side-at-sony
      - should_mention_it_is_available-at-sony
      - no_it_is_not-at-sony
      - no_it_is_not_equipped_with_a_bulb_mode-at-sony
      - canon_fully_manual_if_you_want-at-canon
      - now-at-sony
      - available_fine-at-sony
      - excellent_choice_let_s_go-at-sony
      - which_makes_it_good_or_art_school-at-sony
      - no_unfortunately_this_one-at-sony
      - available-at-sony
      - no_it_is_not_available_in_pink-at-sony
      - let-at-sony
      - one_2-at-sony
      - want_the_canon_it_is_able-at-canon
      - dslr_2-at-sony
      - what_kind_of_photos-at-sony
      - lot-at-sony
      - take_your_fine-at-sony
    triggers:
      - about_the_sony
      - light_2-at-sony
      - sony_3-at-sony
      - not_suitable_in_white-at-sony
      - able_to_do_long_exposures_2-at-sony
      - fully_manual_if_you_want-at-sony
      - not_great_at_high_iso-at-sony
      - equipped_with_many_autofocus_points-at-sony
      - available_in_black-at-sony
      - mirrorless_camera-at-sony
      - full_of_preset_modes-at-sony
      - no_unfortunately_this_one_quite_heavy-at-sony
      - available_in_silver-at-sony
      - not_really_no-at-sony
      - no_not_available_in_lots-at-sony
      - no_unfortunately_this_one-at-sony
      - available_in_white-at-sony
      - available-at-sony
      - no_not_equipped_with_glamour_retouch-at-sony
      - anything_else-at-sony
      - no_it_is_not_a_dslr-at-sony
      - full_of_artistic_modes-at-sony
      - no_know_available-at-sony
      - quite_cheap-at-sony
      - no_it_is_not_available_in_pink-at-sony
      - canon_fully_manual_if_you_want-at-canon
      - no_it_is_not_a_point_and_shoot_camera-at-sony
      - not_available_in_purple-at-sony
      - ring_you_up_at_the_counter-at-sony
      - let-at-sony
      - no_it_is_not_on_the_expensive_side-at-sony
      - not_available_in_red-at-sony
      - what-at-sony
      - one_is_not_on_the_expensive_side-at-sony
      - no_it_is_not_quite_heavy-at-sony
      - one_of_our_most_popular_models-at-sony
      - full_of_preset_modes_which_makes-at-sony
      - not_a_full_frame_camera-at-sony
      - take_your_fine-at-sony
      - camera_is_very_light-at-sony
      - one_2-at-sony
      - light_which_makes_it_good_for_the_outdoors-at-sony
      - nikon_is_the_one_that_is_equipped_with_glamour-at-nikon
      - nikon_4-at-sony
      - want_the_canon_it_is_able-at-canon
      - expensive_side-at-sony
      - should_mention_it_is_available-at-sony
      - no_it_is_not-at-sony
      - dslr_2-at-sony
      - no_it_is_not_equipped_with_a_bulb_mode-at-sony
      - what_kind_of_photos-at-sony
      - lot-at-sony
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
      - ll_3-at-canon
      - ll
      - thank_which
      - coming-at-canon
    triggers:
      - ll
      - thanks_2-at-canon
      - ll_3-at-canon
      - time-at-canon
      - coming-at-canon
  closing_2:
    actions:
      - time-at-nikon
      - thanks_2-at-nikon
      - ll_3-at-nikon
      - ll_2
      - thank_about
      - thank_3
      - thanks_for_your_time_have_a_preset_afternoon-at-nikon
    triggers:
      - ll_2
      - ll_3-at-nikon
      - thanks_2-at-nikon
      - time-at-nikon
      - thanks_for_your_time_have_a_preset_afternoon-at-nikon
  opening_2:
    actions:
      - nikon_the_sony-at-counter
      - let-at-counter
    triggers:
      - let-at-counter
      - nikon_the_sony-at-counter
rules:
  # whatever the topic
  - rule: IF customer family_pictures THEN say let-at-middle
    support: 683
    probability: 0.5798
    alternatives: {let-at-counter: 0.1604, let-at-canon: 0.0238, let-at-sony: 0.0212, can_i_help-at-middle: 0.0136}
    source: compiled
    evidence: [camera-shop-0-000002#2, camera-shop-0-000004#3, camera-shop-0-000006#2]
  - rule: IF customer thank THEN say thanks_2-at-canon
    support: 380
    probability: 0.3282
    alternatives: {thanks_2-at-sony: 0.3169, thanks_2-at-nikon: 0.2997, coming-at-canon: 0.0052, think_for_stopping-at-sony: 0.0043}
    source: compiled
    evidence: [camera-shop-0-000001#10, camera-shop-0-000002#11, camera-shop-0-000003#5]
  - rule: IF customer hi_or_hello THEN say can_i_help-at-middle
    support: 1069
    probability: 0.9369
    alternatives: {let-at-middle: 0.0114, sony_3-at-sony: 0.0044, time-at-nikon: 0.0044, canon_it_is_a_great_camera-at-canon: 0.0035}
    source: compiled
    evidence: [camera-shop-0-000000#1, camera-shop-0-000001#1, camera-shop-0-000002#1]
  - rule: IF customer think_about THEN say time-at-canon
    support: 258
    probability: 0.3501
    alternatives: {time-at-sony: 0.3148, time-at-nikon: 0.3094, take_your_fine-at-sony: 0.0041, thanks_2-at-nikon: 0.0041}
    source: compiled
    evidence: [camera-shop-0-000000#8, camera-shop-0-000001#3, camera-shop-0-000005#15]
  - rule: IF customer huh_or_see THEN say anything_else-at-canon
    support: 200
    probability: 0.2981
    alternatives: {anything_else-at-sony: 0.2727, anything_else-at-nikon: 0.2668, what-at-canon: 0.0179, let-at-middle: 0.0134}
    source: compiled
    evidence: [camera-shop-0-000000#6, camera-shop-0-000001#2, camera-shop-0-000007#33]
  - rule: IF customer camera THEN say nikon_the_sony-at-middle
    support: 376
    probability: 0.7535
    alternatives: {nikon_the_sony-at-counter: 0.2285, nikon_the_long_and_the_canon-at-middle: 0.006, can_i_help-at-middle: 0.004, nikon_the_long_and_the_canon-at-counter: 0.004}
    source: compiled
    evidence: [camera-shop-0-000000#2, camera-shop-0-000002#3, camera-shop-0-000006#3]
  - rule: IF customer about_the_nikon THEN say nikon_4-at-nikon
    support: 277
    probability: 0.8549
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.0463, sony_3-at-sony: 0.0278, sony_3-at-nikon: 0.0247, canon_it_is_a_great_camera-at-nikon: 0.0185}
    source: compiled
    evidence: [camera-shop-0-000003#3, camera-shop-0-000006#4, camera-shop-0-000017#1]
  - rule: IF customer tell_me_about THEN say canon_it_is_a_great_camera-at-canon
    support: 287
    probability: 0.8804
    alternatives: {nikon_4-at-canon: 0.0215, one_of_our_most_popular_models-at-canon: 0.0215, sony_3-at-canon: 0.0215, sony_3-at-sony: 0.0184}
    source: compiled
    evidence: [camera-shop-0-000000#3, camera-shop-0-000028#15, camera-shop-0-000029#2]
  - rule: IF customer about_the_sony THEN say sony_3-at-sony
    support: 249
    probability: 0.8799
    alternatives: {nikon_4-at-sony: 0.0353, one_of_our_most_popular_models-at-sony: 0.0353, canon_it_is_a_great_camera-at-sony: 0.0177, let_me_retouch-at-sony: 0.0106}
    source: compiled
    evidence: [camera-shop-0-000001#6, camera-shop-0-000004#8, camera-shop-0-000008#4]
  - rule: IF customer point_and_shoot THEN say point_and_shoot_camera-at-nikon
    support: 71
    probability: 0.2649
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-sony: 0.2575, no_it_is_not_a_point_and_shoot_camera-at-canon: 0.1716, not_really_no-at-sony: 0.153, not_really_no-at-canon: 0.1082}
    source: compiled
    evidence: [camera-shop-0-000002#8, camera-shop-0-000007#9, camera-shop-0-000007#14]
  - rule: IF customer how_autofocus THEN say equipped_with_many_autofocus_points-at-nikon
    support: 68
    probability: 0.2764
    alternatives: {not_equipped_with_many_autofocus_points-at-canon: 0.252, equipped_with_many_autofocus_points-at-sony: 0.2398, not_really_no-at-canon: 0.1748, many_autofocus_points-at-nikon: 0.0203}
    source: compiled
    evidence: [camera-shop-0-000004#4, camera-shop-0-000005#10, camera-shop-0-000007#13]
  - rule: IF customer retouch THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 64
    probability: 0.2735
    alternatives: {no_not_equipped_with_glamour_retouch-at-canon: 0.2179, no_not_equipped_with_glamour_retouch-at-sony: 0.2137, not_really_no-at-canon: 0.1325, not_really_no-at-sony: 0.1197}
    source: compiled
    evidence: [camera-shop-0-000007#22, camera-shop-0-000007#29, camera-shop-0-000007#35]
  - rule: IF customer expensive_or_frame THEN say not_really_no-at-sony
    support: 34
    probability: 0.1858
    alternatives: {not_really_no-at-nikon: 0.1257, expensive_side-at-canon: 0.0601, can_i_help-at-middle: 0.0546, let-at-middle: 0.0383}
    source: compiled
    evidence: [camera-shop-0-000003#4, camera-shop-0-000012#6, camera-shop-0-000013#6]
  - rule: IF customer how_is_the_iso THEN say great_at_high_iso-at-canon
    support: 63
    probability: 0.352
    alternatives: {not_great_at_high_iso-at-sony: 0.2179, not_great_at_high_iso-at-nikon: 0.1676, not_really_no-at-sony: 0.1453, not_really_no-at-nikon: 0.095}
    source: compiled
    evidence: [camera-shop-0-000012#5, camera-shop-0-000015#4, camera-shop-0-000016#18]
  - rule: IF customer ll THEN say ll_3-at-canon
    support: 150
    probability: 0.8772
    alternatives: {ll_3-at-nikon: 0.0526, ll_3-at-sony: 0.0292, ring_you_up_at_the_counter-at-canon: 0.0292, great_i_ll_ring_you_but_at_the_counter-at-canon: 0.0117}
    source: compiled
    evidence: [camera-shop-0-000008#9, camera-shop-0-000009#12, camera-shop-0-000034#4]
  - rule: IF customer thank_would_or_high_or_osaka THEN say can_i_help-at-middle
    support: 30
    probability: 0.2
    alternatives: {time-at-canon: 0.08, thanks_2-at-canon: 0.06, not_really_no-at-canon: 0.0533, thanks_2-at-nikon: 0.0533}
    source: compiled
    evidence: [camera-shop-0-000004#1, camera-shop-0-000015#1, camera-shop-0-000017#2]
  - rule: IF customer ll_2 THEN say ll_3-at-nikon
    support: 161
    probability: 0.8994
    alternatives: {ll_3-at-sony: 0.0391, ring_you_up_at_the_counter-at-nikon: 0.0335, ll_3-at-canon: 0.0168, can_i_help-at-middle: 0.0112}
    source: compiled
    evidence: [camera-shop-0-000002#10, camera-shop-0-000021#12, camera-shop-0-000026#15]
  - rule: IF customer artistic_modes THEN say not_full_of_artistic_modes-at-nikon
    support: 53
    probability: 0.3232
    alternatives: {full_of_artistic_modes-at-sony: 0.2134, not_full_of_artistic_modes-at-canon: 0.189, not_really_no-at-canon: 0.128, not_really_no-at-nikon: 0.128}
    source: compiled
    evidence: [camera-shop-0-000001#8, camera-shop-0-000007#34, camera-shop-0-000014#4]
  - rule: IF customer having_a_look_around THEN say let_me_know-at-middle
    support: 105
    probability: 0.7095
    alternatives: {let_me_know-at-counter: 0.1554, can_i_help-at-middle: 0.027, not_really_no-at-nikon: 0.0203, thanks_2-at-canon: 0.0203}
    source: compiled
    evidence: [camera-shop-0-000009#2, camera-shop-0-000012#3, camera-shop-0-000016#2]
  - rule: IF customer excuse_or_snapshots THEN say can_i_help-at-middle
    support: 28
    probability: 0.2478
    alternatives: {let-at-middle: 0.1504, nikon_the_sony-at-middle: 0.0531, not_really_no-at-canon: 0.0531, anything_else-at-nikon: 0.0442}
    source: compiled
    evidence: [camera-shop-0-000007#28, camera-shop-0-000026#9, camera-shop-0-000043#4]
  - rule: IF customer can_long_exposure THEN say no_it_is_not_able-at-nikon
    support: 49
    probability: 0.3245
    alternatives: {able_to_do_long_exposures_2-at-sony: 0.298, able_to_do_long_exposures_2-at-canon: 0.2715, not_really_no-at-nikon: 0.0927, no_it_is_not_able-at-canon: 0.0132}
    source: compiled
    evidence: [camera-shop-0-000028#9, camera-shop-0-000044#4, camera-shop-0-000058#9]
  - rule: IF customer come_in_purple THEN say available_in_purple-at-nikon
    support: 38
    probability: 0.2452
    alternatives: {not_available_in_purple-at-canon: 0.2452, not_available_in_purple-at-sony: 0.2, not_really_no-at-sony: 0.1161, not_really_no-at-canon: 0.071}
    source: compiled
    evidence: [camera-shop-0-000007#36, camera-shop-0-000008#5, camera-shop-0-000018#3]
  - rule: IF customer idea_yet_or_hard_to_say THEN say let-at-middle
    support: 46
    probability: 0.377
    alternatives: {let-at-nikon: 0.0738, let-at-canon: 0.0574, let-at-counter: 0.0492, can_i_help-at-middle: 0.041}
    source: compiled
    evidence: [camera-shop-0-000007#40, camera-shop-0-000067#2, camera-shop-0-000077#4]
  - rule: IF customer buy THEN say ll_3-at-sony
    support: 128
    probability: 0.9143
    alternatives: {excellent_choice_let_s_go-at-sony: 0.0357, ring_you_up_at_the_counter-at-sony: 0.0214, ll_3-at-canon: 0.0143, ll_3-at-nikon: 0.0143}
    source: compiled
    evidence: [camera-shop-0-000006#11, camera-shop-0-000016#26, camera-shop-0-000051#9]
  - rule: IF customer one_or_weigh_a_lot THEN say not_really_no-at-nikon
    support: 48
    probability: 0.4248
    alternatives: {no_it_is_not_quite_heavy-at-nikon: 0.1239, quite_heavy-at-canon: 0.0885, no_unfortunately_this_one_quite_heavy-at-nikon: 0.0531, no_unfortunately_this_one_quite_heavy-at-sony: 0.0531}
    source: compiled
    evidence: [camera-shop-0-000031#7, camera-shop-0-000048#5, camera-shop-0-000062#4]
  - rule: IF customer preset_modes THEN say full_of_preset_modes-at-sony
    support: 45
    probability: 0.3571
    alternatives: {full_of_preset_modes-at-nikon: 0.3413, not_really_no-at-canon: 0.1349, no_not_full_of_preset-at-canon: 0.127, full_of_preset_modes_which_makes-at-sony: 0.0238}
    source: compiled
    evidence: [camera-shop-0-000006#6, camera-shop-0-000026#5, camera-shop-0-000049#6]
  - rule: IF customer full_manual_control THEN say fully_manual_if_you_want-at-canon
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
  - rule: IF customer scene_modes THEN say no_not_full_of_preset-at-canon
    support: 45
    probability: 0.3659
    alternatives: {full_of_preset_modes-at-sony: 0.2683, full_of_preset_modes-at-nikon: 0.2602, not_really_no-at-canon: 0.0488, full_of_preset_modes-at-canon: 0.0244}
    source: compiled
    evidence: [camera-shop-0-000007#20, camera-shop-0-000022#23, camera-shop-0-000028#5]
  - rule: IF customer red THEN say not_available_in_red-at-canon
    support: 27
    probability: 0.25
    alternatives: {available_in_red-at-nikon: 0.2222, not_available_in_red-at-sony: 0.2222, not_really_no-at-canon: 0.1389, not_really_no-at-sony: 0.1389}
    source: compiled
    evidence: [camera-shop-0-000007#32, camera-shop-0-000042#17, camera-shop-0-000049#17]
  - rule: IF customer silver_one THEN say available_in_silver-at-sony
    support: 34
    probability: 0.3469
    alternatives: {available_in_silver-at-nikon: 0.3061, no_unfortunately_this_one_is_not_available-at-canon: 0.2551, not_really_no-at-canon: 0.0918}
    source: compiled
    evidence: [camera-shop-0-000007#8, camera-shop-0-000007#26, camera-shop-0-000022#21]
  - rule: IF customer full_frame_sensor THEN say not_a_full_frame_camera-at-sony
    support: 36
    probability: 0.383
    alternatives: {not_a_full_frame_camera-at-nikon: 0.2234, full_frame_camera-at-canon: 0.1915, not_really_no-at-nikon: 0.0851, not_really_no-at-sony: 0.0638}
    source: compiled
    evidence: [camera-shop-0-000029#4, camera-shop-0-000039#6, camera-shop-0-000049#16]
  - rule: IF customer come_in_white THEN say not_available_in_white-at-nikon
    support: 32
    probability: 0.3441
    alternatives: {not_available_in_white-at-canon: 0.1935, available_in_white-at-sony: 0.172, not_really_no-at-canon: 0.1183, not_really_no-at-nikon: 0.0968}
    source: compiled
    evidence: [camera-shop-0-000029#11, camera-shop-0-000045#14, camera-shop-0-000108#3]
  - rule: IF customer manual_control THEN say fully_manual_if_you_want-at-sony
    support: 35
    probability: 0.3646
    alternatives: {fully_manual_if_you_want-at-canon: 0.25, not_really_no-at-nikon: 0.25, no_not_fully_manual_if_you_want-at-nikon: 0.1146, fully_manual_if_you_want-at-nikon: 0.0208}
    source: compiled
    evidence: [camera-shop-0-000005#6, camera-shop-0-000049#4, camera-shop-0-000091#6]
  - rule: IF customer canon_eos THEN say expensive_side-at-canon
    support: 12
    probability: 0.3636
    alternatives: {available_in_black-at-canon: 0.1515, not_available_in_white-at-canon: 0.0909, not_really_no-at-canon: 0.0909, all_no-at-canon: 0.0606}
    source: compiled
    evidence: [camera-shop-0-000002#7, camera-shop-0-000094#10, camera-shop-0-000094#12]
  - rule: IF customer how_heavy THEN say light_2-at-sony
    support: 30
    probability: 0.3261
    alternatives: {light_2-at-nikon: 0.2391, not_really_no-at-canon: 0.1522, not_very_light-at-canon: 0.1196, light_which_makes_it_good_for_the_outdoors-at-nikon: 0.0978}
    source: compiled
    evidence: [camera-shop-0-000005#12, camera-shop-0-000022#28, camera-shop-0-000052#15]
  - rule: IF customer dslr_camera THEN say no_it_is_not_a_dslr-at-sony
    support: 20
    probability: 0.2439
    alternatives: {not_really_no-at-sony: 0.2317, no_it_is_not_a_dslr-at-nikon: 0.2073, dslr_2-at-canon: 0.1707, not_really_no-at-nikon: 0.0976}
    source: compiled
    evidence: [camera-shop-0-000007#31, camera-shop-0-000010#9, camera-shop-0-000052#8]
  - rule: IF customer sony THEN say not_really_no-at-sony
    support: 10
    probability: 0.3226
    alternatives: {no_not_equipped_with_glamour_retouch-at-sony: 0.2903, anything_else-at-sony: 0.0968, one_is_not_on_the_expensive_side-at-sony: 0.0968, available_in_black-at-sony: 0.0645}
    source: compiled
    evidence: [camera-shop-0-000009#11, camera-shop-0-000010#5, camera-shop-0-000099#7]
  - rule: IF customer modes THEN say not_really_no-at-canon
    support: 34
    probability: 0.4359
    alternatives: {full_of_preset_modes-at-nikon: 0.1795, full_of_preset_modes-at-sony: 0.1154, no_not_full_of_preset-at-canon: 0.1026, not_really_no-at-nikon: 0.0513}
    source: compiled
    evidence: [camera-shop-0-000001#5, camera-shop-0-000029#3, camera-shop-0-000077#16]
  - rule: IF customer how_much THEN say quite_cheap-at-nikon
    support: 21
    probability: 0.3182
    alternatives: {not_quite_cheap-at-canon: 0.2273, quite_cheap-at-sony: 0.2121, not_really_no-at-canon: 0.1818, time-at-nikon: 0.0303}
    source: compiled
    evidence: [camera-shop-0-000022#25, camera-shop-0-000031#8, camera-shop-0-000053#13]
  - rule: IF customer nikon THEN say now-at-nikon
    support: 4
    probability: 0.2667
    alternatives: {quite_cheap-at-nikon: 0.2, equipped_with_glamour_retouch_effects-at-nikon: 0.1333, no_it_is_not_able_2-at-nikon: 0.1333, one_is_not_full_or_artistic_mode-at-nikon: 0.1333}
    source: compiled
    evidence: [camera-shop-0-000003#2, camera-shop-0-000022#13, camera-shop-0-000026#1]
  - rule: IF customer black THEN say available_in_black-at-canon
    support: 34
    probability: 0.4359
    alternatives: {available_in_black-at-nikon: 0.3718, available_in_black-at-sony: 0.1923}
    source: compiled
    evidence: [camera-shop-0-000022#11, camera-shop-0-000022#16, camera-shop-0-000105#16]
  - rule: IF customer how_much_2 THEN say quite_cheap-at-sony
    support: 29
    probability: 0.3671
    alternatives: {not_quite_cheap-at-canon: 0.2405, not_really_no-at-canon: 0.2025, quite_cheap-at-nikon: 0.1899}
    source: compiled
    evidence: [camera-shop-0-000021#11, camera-shop-0-000048#4, camera-shop-0-000079#14]
  - rule: IF customer mirrorless THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.2794
    alternatives: {not_a_mirrorless_camera-at-nikon: 0.2647, not_a_mirrorless_camera-at-canon: 0.2206, not_really_no-at-canon: 0.1765, not_really_no-at-nikon: 0.0588}
    source: compiled
    evidence: [camera-shop-0-000007#16, camera-shop-0-000016#14, camera-shop-0-000018#4]
  - rule: IF customer pricey THEN say expensive_side-at-canon
    support: 21
    probability: 0.3231
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.2, one_is_not_on_the_expensive_side-at-sony: 0.1385, no_it_is_not_on_the_expensive_side-at-sony: 0.1231, not_really_no-at-sony: 0.0462}
    source: compiled
    evidence: [camera-shop-0-000007#30, camera-shop-0-000042#15, camera-shop-0-000077#14]
  - rule: IF customer full_frame THEN say full_frame_camera-at-canon
    support: 22
    probability: 0.3235
    alternatives: {not_a_full_frame_camera-at-nikon: 0.1912, not_really_no-at-nikon: 0.1912, not_a_full_frame_camera-at-sony: 0.1176, not_really_no-at-sony: 0.1029}
    source: compiled
    evidence: [camera-shop-0-000007#38, camera-shop-0-000107#7, camera-shop-0-000184#10]
  - rule: IF customer high_iso THEN say not_great_at_high_iso-at-sony
    support: 26
    probability: 0.4062
    alternatives: {not_really_no-at-sony: 0.1719, great_at_high_iso-at-canon: 0.1406, not_great_at_high_iso-at-nikon: 0.1406, not_really_no-at-nikon: 0.1406}
    source: compiled
    evidence: [camera-shop-0-000005#8, camera-shop-0-000007#7, camera-shop-0-000053#9]
  - rule: IF customer control_manually_on_the_canon THEN say fully_manual_if_you_want-at-canon
    support: 40
    probability: 0.7547
    alternatives: {fully_manual_if_you_want-at-sony: 0.2075, not_really_no-at-nikon: 0.0377}
    source: compiled
    evidence: [camera-shop-0-000025#9, camera-shop-0-000027#2, camera-shop-0-000037#7]
  - rule: IF customer modes_on_the_nikon THEN say full_of_preset_modes-at-nikon
    support: 57
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer come_in_different_colors THEN say available_in_lots_of_colors-at-nikon
    support: 22
    probability: 0.4231
    alternatives: {no_not_available_in_lots-at-canon: 0.2115, no_not_available_in_lots-at-sony: 0.1538, not_really_no-at-canon: 0.1154, not_really_no-at-sony: 0.0962}
    source: compiled
    evidence: [camera-shop-0-000025#3, camera-shop-0-000042#7, camera-shop-0-000067#4]
  - rule: IF customer nikon_a_point_and_shoot THEN say point_and_shoot_camera-at-nikon
    support: 53
    probability: 0.9636
    alternatives: {point_and_shot_camera-at-nikon: 0.0364}
    source: compiled
    evidence: [camera-shop-0-000007#24, camera-shop-0-000025#8, camera-shop-0-000054#5]
  - rule: IF customer modes_on_the_sony THEN say full_of_preset_modes-at-sony
    support: 47
    probability: 0.8545
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.0727, full_of_preset_modes-at-nikon: 0.0364, not_really_no-at-canon: 0.0364}
    source: compiled
    evidence: [camera-shop-0-000069#4, camera-shop-0-000082#7, camera-shop-0-000137#2]
  - rule: IF customer iso_on_this_canon THEN say great_at_high_iso-at-canon
    support: 48
    probability: 0.96
    alternatives: {not_great_at_high_iso-at-sony: 0.04}
    source: compiled
    evidence: [camera-shop-0-000019#2, camera-shop-0-000039#3, camera-shop-0-000045#8]
  - rule: IF customer can_long_exposure_canon THEN say able_to_do_long_exposures_2-at-canon
    support: 40
    probability: 0.8511
    alternatives: {able_to_do_long_exposures_2-at-sony: 0.0638, equipped_with_a_bulb-at-canon: 0.0426, no_it_is_not_able-at-nikon: 0.0426}
    source: compiled
    evidence: [camera-shop-0-000049#8, camera-shop-0-000102#6, camera-shop-0-000117#11]
  - rule: IF customer one THEN say not_full_of_artistic_modes-at-canon
    support: 12
    probability: 0.2667
    alternatives: {full_of_artistic_modes-at-sony: 0.2444, not_really_no-at-canon: 0.1778, not_full_of_artistic_modes-at-nikon: 0.1333, full_of_preset_modes-at-sony: 0.0889}
    source: compiled
    evidence: [camera-shop-0-000079#4, camera-shop-0-000130#5, camera-shop-0-000187#16]
  - rule: IF customer light THEN say not_very_light-at-canon
    support: 19
    probability: 0.4634
    alternatives: {not_really_no-at-canon: 0.1951, light_2-at-nikon: 0.122, light_2-at-sony: 0.122, anything_else-at-canon: 0.0488}
    source: compiled
    evidence: [camera-shop-0-000002#5, camera-shop-0-000038#9, camera-shop-0-000061#3]
  - rule: IF customer can_this_do_bulb THEN say equipped_with_a_bulb-at-canon
    support: 21
    probability: 0.42
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.18, not_really_no-at-sony: 0.18, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.14, not_really_no-at-nikon: 0.08}
    source: compiled
    evidence: [camera-shop-0-000011#4, camera-shop-0-000144#26, camera-shop-0-000177#12]
  - rule: IF customer iso_on_the_nikon THEN say not_great_at_high_iso-at-nikon
    support: 39
    probability: 0.7647
    alternatives: {not_really_no-at-nikon: 0.2353}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer can_it_do_long_exposure THEN say able_to_do_long_exposures_2-at-sony
    support: 35
    probability: 0.875
    alternatives: {no_it_is_not_able-at-nikon: 0.075, able_to_do_long_exposures_2-at-canon: 0.05}
    source: compiled
    evidence: [camera-shop-0-000002#4, camera-shop-0-000005#3, camera-shop-0-000097#5]
  - rule: IF customer black_2 THEN say available_in_black-at-sony
    support: 18
    probability: 0.5806
    alternatives: {available_in_black-at-canon: 0.2258, available_in_black-at-nikon: 0.129, available_um_i_black-at-sony: 0.0645}
    source: compiled
    evidence: [camera-shop-0-000005#11, camera-shop-0-000031#10, camera-shop-0-000066#7]
  - rule: IF customer one_of_those_mirrorless_cameras THEN say mirrorless_camera-at-sony
    support: 17
    probability: 0.4722
    alternatives: {not_really_no-at-nikon: 0.3056, not_a_mirrorless_camera-at-nikon: 0.1389, not_really_no-at-canon: 0.0833}
    source: compiled
    evidence: [camera-shop-0-000006#10, camera-shop-0-000009#8, camera-shop-0-000022#12]
  - rule: IF customer how_autofocus_on_the_nikon THEN say equipped_with_many_autofocus_points-at-nikon
    support: 40
    probability: 0.9524
    alternatives: {equipped_with_many_autofocus_points-at-sony: 0.0476}
    source: compiled
    evidence: [camera-shop-0-000000#4, camera-shop-0-000115#4, camera-shop-0-000118#3]
  - rule: IF customer tell_about THEN say nikon_4-at-nikon
    support: 13
    probability: 0.4643
    alternatives: {canon_it_is_a_great_camera-at-canon: 0.2143, sony_3-at-sony: 0.1071, can_i_help-at-middle: 0.0714, let_me_know-at-middle: 0.0714}
    source: compiled
    evidence: [camera-shop-0-000028#12, camera-shop-0-000180#2, camera-shop-0-000191#4]
  - rule: IF customer what_colors_come THEN say no_not_available_in_lots-at-sony
    support: 13
    probability: 0.325
    alternatives: {not_really_no-at-sony: 0.275, available_in_lots_of_colors-at-nikon: 0.225, no_not_available_in_lots-at-canon: 0.1, not_really_no-at-canon: 0.075}
    source: compiled
    evidence: [camera-shop-0-000048#6, camera-shop-0-000088#15, camera-shop-0-000105#14]
  - rule: IF customer alpha THEN say full_of_artistic_modes-at-sony
    support: 28
    probability: 0.9032
    alternatives: {full_of_preset_modes-at-sony: 0.0968}
    source: compiled
    evidence: [camera-shop-0-000016#9, camera-shop-0-000086#5, camera-shop-0-000086#14]
  - rule: IF customer one_that_is_more_available THEN say sony_it_is_available-at-sony
    support: 20
    probability: 0.5128
    alternatives: {nikon_it_is_available-at-nikon: 0.2821, sony_is_the_one-at-sony: 0.0769, want_the_canon-at-canon: 0.0769, canon_is_the_one-at-canon: 0.0513}
    source: compiled
    evidence: [camera-shop-0-000025#4, camera-shop-0-000077#19, camera-shop-0-000223#4]
  - rule: IF customer nikon_retouching THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 35
    probability: 0.9459
    alternatives: {no_not_equipped_with_glamour_retouch-at-nikon: 0.0541}
    source: compiled
    evidence: [camera-shop-0-000056#7, camera-shop-0-000197#12, camera-shop-0-000199#4]
  - rule: IF customer full_frame_canon THEN say full_frame_camera-at-canon
    support: 31
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer tell_me_about_2 THEN say sony_3-at-sony
    support: 15
    probability: 0.5
    alternatives: {canon_it_is_a_great_camera-at-canon: 0.2333, nikon_4-at-nikon: 0.2, can_i_help-at-middle: 0.0667}
    source: compiled
    evidence: [camera-shop-0-000067#3, camera-shop-0-000080#7, camera-shop-0-000148#4]
  - rule: IF customer canon THEN say not_full_of_artistic_modes-at-canon
    support: 29
    probability: 0.8286
    alternatives: {not_really_no-at-canon: 0.1714}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer something_dslr_instead THEN say nikon_it_is_available-at-nikon
    support: 14
    probability: 0.5385
    alternatives: {sony_is_the_one-at-sony: 0.1538, want_the_canon-at-canon: 0.1538, canon_is_the_one-at-canon: 0.0769, dslr_2-at-canon: 0.0769}
    source: compiled
    evidence: [camera-shop-0-000011#9, camera-shop-0-000086#12, camera-shop-0-000161#7]
  - rule: IF customer nikon_2 THEN say quite_cheap-at-nikon
    support: 26
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000081#3, camera-shop-0-000136#3, camera-shop-0-000158#4]
  - rule: IF customer black_camera THEN say available_in_black-at-nikon
    support: 8
    probability: 0.25
    alternatives: {available_in_black-at-canon: 0.1562, available_in_black-at-sony: 0.1562, available_in_red-at-nikon: 0.1562, not_available_in_red-at-canon: 0.0938}
    source: compiled
    evidence: [camera-shop-0-000002#6, camera-shop-0-000007#12, camera-shop-0-000194#13]
  - rule: IF customer how_much_3 THEN say quite_cheap-at-sony
    support: 32
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_easy_to_just_point THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 25
    probability: 0.7143
    alternatives: {not_really_no-at-canon: 0.2857}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer sony_2 THEN say light_2-at-sony
    support: 22
    probability: 0.8148
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-sony: 0.1111, time-at-sony: 0.0741}
    source: compiled
    evidence: [camera-shop-0-000000#7, camera-shop-0-000054#4, camera-shop-0-000081#7]
  - rule: IF customer bulb_mode THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.2857
    alternatives: {not_really_no-at-sony: 0.2143, equipped_with_a_bulb-at-canon: 0.1786, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1786, not_really_no-at-nikon: 0.1429}
    source: compiled
    evidence: [camera-shop-0-000027#3, camera-shop-0-000086#26, camera-shop-0-000105#10]
  - rule: IF customer one_that_is_more_available_2 THEN say nikon_it_is_available-at-nikon
    support: 26
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000007#17, camera-shop-0-000049#15, camera-shop-0-000067#8]
  - rule: IF customer how_autofocus_sony THEN say equipped_with_many_autofocus_points-at-sony
    support: 28
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000040#7, camera-shop-0-000047#3, camera-shop-0-000108#10]
  - rule: IF customer camera_mirrorless THEN say can_i_help-at-middle
    support: 6
    probability: 0.4
    alternatives: {not_really_no-at-nikon: 0.2, mirrorless_camera-at-sony: 0.1333, not_a_mirrorless_camera-at-canon: 0.1333, not_really_no-at-sony: 0.1333}
    source: compiled
    evidence: [camera-shop-0-000038#5, camera-shop-0-000082#8, camera-shop-0-000138#1]
  - rule: IF customer thank_2 THEN say thanks_2-at-canon
    support: 5
    probability: 0.2941
    alternatives: {thanks_2-at-nikon: 0.2941, thanks_2-at-sony: 0.2941, can_i_help-at-middle: 0.1176}
    source: compiled
    evidence: [camera-shop-0-000050#2, camera-shop-0-000177#22, camera-shop-0-000206#8]
  - rule: IF customer much THEN say thanks_2-at-sony
    support: 13
    probability: 0.4815
    alternatives: {thanks_2-at-nikon: 0.3704, thanks_2-at-canon: 0.1481}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000160#12, camera-shop-0-000166#12]
  - rule: IF customer bulb_exposures THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 12
    probability: 0.5455
    alternatives: {equipped_with_a_bulb-at-canon: 0.3182, not_really_no-at-sony: 0.1364}
    source: compiled
    evidence: [camera-shop-0-000244#9, camera-shop-0-000245#5, camera-shop-0-000320#8]
  - rule: IF customer canon_weigh_a_lot THEN say quite_heavy-at-canon
    support: 19
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000014#8, camera-shop-0-000098#6, camera-shop-0-000103#6]
  - rule: IF customer one_do_long_exposure THEN say able_to_do_long_exposures_2-at-sony
    support: 12
    probability: 0.5714
    alternatives: {able_to_do_long_exposures_2-at-canon: 0.3333, no_it_is_not_able-at-nikon: 0.0952}
    source: compiled
    evidence: [camera-shop-0-000026#4, camera-shop-0-000054#6, camera-shop-0-000062#20]
  - rule: IF customer dslr THEN say dslr_2-at-canon
    support: 11
    probability: 0.5789
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.2105, no_it_is_not_a_dslr-at-nikon: 0.1053, not_really_no-at-sony: 0.1053}
    source: compiled
    evidence: [camera-shop-0-000062#13, camera-shop-0-000083#5, camera-shop-0-000101#5]
  - rule: IF customer nikon_light THEN say light_2-at-nikon
    support: 18
    probability: 0.8571
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-nikon: 0.1429}
    source: compiled
    evidence: [camera-shop-0-000117#5, camera-shop-0-000147#9, camera-shop-0-000233#8]
  - rule: IF customer can_long_exposure_2 THEN say no_it_is_not_able-at-nikon
    support: 14
    probability: 0.6087
    alternatives: {not_really_no-at-nikon: 0.2174, able_to_do_long_exposures_2-at-canon: 0.1739}
    source: compiled
    evidence: [camera-shop-0-000059#7, camera-shop-0-000201#9, camera-shop-0-000382#7]
  - rule: IF customer come_in_silver THEN say available_in_silver-at-nikon
    support: 15
    probability: 0.6522
    alternatives: {available_in_silver-at-sony: 0.2609, not_really_no-at-canon: 0.087}
    source: compiled
    evidence: [camera-shop-0-000005#13, camera-shop-0-000159#4, camera-shop-0-000185#8]
  - rule: IF customer eos_do_beauty_retouching THEN say no_not_equipped_with_glamour_retouch-at-canon
    support: 16
    probability: 0.7273
    alternatives: {not_really_no-at-canon: 0.2727}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer version THEN say can_i_help-at-middle
    support: 13
    probability: 0.8125
    alternatives: {anything_else-at-sony: 0.1875}
    source: compiled
    evidence: [camera-shop-0-000075#8, camera-shop-0-000133#13, camera-shop-0-000159#1]
  - rule: IF customer canon_eos_have_preset_modes THEN say no_not_full_of_preset-at-canon
    support: 13
    probability: 0.65
    alternatives: {not_really_no-at-canon: 0.25, full_of_preset_modes-at-sony: 0.1}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer canon_a_dslr THEN say dslr_2-at-canon
    support: 23
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer weigh_a_lot THEN say quite_heavy-at-canon
    support: 9
    probability: 0.4286
    alternatives: {not_really_no-at-sony: 0.2857, no_it_is_not_quite_heavy-at-sony: 0.1429, no_unfortunately_this_one_quite_heavy-at-sony: 0.1429}
    source: compiled
    evidence: [camera-shop-0-000021#6, camera-shop-0-000123#9, camera-shop-0-000282#4]
  - rule: IF customer how_many_points THEN say equipped_with_many_autofocus_points-at-sony
    support: 13
    probability: 0.7647
    alternatives: {equipped_with_many_autofocus_points-at-nikon: 0.1176, not_really_no-at-canon: 0.1176}
    source: compiled
    evidence: [camera-shop-0-000287#13, camera-shop-0-000371#18, camera-shop-0-000408#27]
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
    alternatives: {no_not_available_in_lots-at-canon: 0.3, no_not_available_in_lots-at-sony: 0.3}
    source: compiled
    evidence: [camera-shop-0-000010#11, camera-shop-0-000027#4, camera-shop-0-000107#8]
  - rule: IF customer thank_3 THEN say thanks_2-at-nikon
    support: 12
    probability: 0.6
    alternatives: {thanks_2-at-canon: 0.2, thanks_2-at-sony: 0.2}
    source: compiled
    evidence: [camera-shop-0-000031#12, camera-shop-0-000057#10, camera-shop-0-000119#13]
  - rule: IF customer coming_before_a_camera THEN say anything_else-at-nikon
    support: 2
    probability: 0.3333
    alternatives: {can_i_help-at-middle: 0.3333, let-at-middle: 0.3333}
    source: compiled
    evidence: [camera-shop-0-000040#3, camera-shop-0-000160#6, camera-shop-0-000176#4]
  - rule: IF customer what_but_nikon THEN say can_i_help-at-middle
    support: 10
    probability: 0.8333
    alternatives: {nikon_4-at-nikon: 0.1667}
    source: compiled
    evidence: [camera-shop-0-000052#1, camera-shop-0-000106#1, camera-shop-0-000194#23]
  - rule: IF customer come_in_red THEN say available_in_red-at-nikon
    support: 13
    probability: 0.7647
    alternatives: {not_available_in_red-at-sony: 0.1176, not_really_no-at-sony: 0.1176}
    source: compiled
    evidence: [camera-shop-0-000042#6, camera-shop-0-000114#4, camera-shop-0-000176#3]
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
  - rule: IF customer art_filters_on_that_one THEN say not_full_of_artistic_modes-at-canon
    support: 6
    probability: 0.3
    alternatives: {not_full_of_artistic_modes-at-nikon: 0.25, not_really_no-at-canon: 0.25, full_of_artistic_modes-at-sony: 0.1, not_really_no-at-nikon: 0.1}
    source: compiled
    evidence: [camera-shop-0-000140#4, camera-shop-0-000278#11, camera-shop-0-000390#12]
  - rule: IF customer come_in_silver_2 THEN say no_unfortunately_this_one_is_not_available-at-canon
    support: 7
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000028#16, camera-shop-0-000285#15, camera-shop-0-000403#10]
  - rule: IF customer mode_one_fine THEN say can_i_help-at-middle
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
  - rule: IF customer can_i_get_this_nikon_in_black THEN say available_in_black-at-nikon
    support: 12
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 8
    probability: 0.5333
    alternatives: {canon_fully_manual_if_you_want-at-canon: 0.4667}
    source: compiled
    evidence: [camera-shop-0-000007#27, camera-shop-0-000060#6, camera-shop-0-000238#20]
  - rule: IF customer able_to_do_long_exposures THEN say want_the_canon_it_is_able-at-canon
    support: 5
    probability: 0.3846
    alternatives: {want_the_canon_it_is_able-at-sony: 0.3846, able_to_do_long_exposures_2-at-sony: 0.2308}
    source: compiled
    evidence: [camera-shop-0-000004#6, camera-shop-0-000147#7, camera-shop-0-000187#13]
  - rule: IF customer camera_come_in_silver THEN say available_in_silver-at-nikon
    support: 7
    probability: 0.5
    alternatives: {no_unfortunately_this_one_is_not_available-at-canon: 0.3571, available_in_silver-at-sony: 0.1429}
    source: compiled
    evidence: [camera-shop-0-000049#19, camera-shop-0-000526#24, camera-shop-0-000556#7]
  - rule: IF customer white_version THEN say available_in_white-at-sony
    support: 3
    probability: 0.375
    alternatives: {not_available_in_white-at-canon: 0.375, not_available_in_white-at-nikon: 0.25}
    source: compiled
    evidence: [camera-shop-0-000076#8, camera-shop-0-000362#14, camera-shop-0-000439#11]
  - rule: IF customer one_that_is_more_quite THEN say canon_is_the_one-at-canon
    support: 9
    probability: 0.6
    alternatives: {want_quite_cheap-at-nikon: 0.2667, sony_is_the_one-at-sony: 0.1333}
    source: compiled
    evidence: [camera-shop-0-000094#8, camera-shop-0-000184#8, camera-shop-0-000213#13]
  - rule: IF customer canon_one_of_those_mirrorless_cameras THEN say not_a_mirrorless_camera-at-canon
    support: 7
    probability: 0.7
    alternatives: {not_really_no-at-canon: 0.3}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer points THEN say can_i_help-at-middle
    support: 7
    probability: 0.7778
    alternatives: {thanks_2-at-sony: 0.2222}
    source: compiled
    evidence: [camera-shop-0-000006#1, camera-shop-0-000012#1, camera-shop-0-000030#1]
  - rule: IF customer what_colors_does_this_canon_come THEN say no_not_available_in_lots-at-canon
    support: 9
    probability: 0.6923
    alternatives: {not_really_no-at-canon: 0.3077}
    source: compiled
    evidence: [camera-shop-0-000094#13, camera-shop-0-000192#8, camera-shop-0-000556#20]
  - rule: IF customer white_sony THEN say available_in_white-at-sony
    support: 10
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000082#6, camera-shop-0-000088#8]
  - rule: IF customer can_i_control_everything_manually_coolpix THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 9
    probability: 0.8182
    alternatives: {not_really_no-at-nikon: 0.1818}
    source: compiled
    evidence: [camera-shop-0-000464#3, camera-shop-0-000504#5, camera-shop-0-000539#7]
  - rule: IF customer can_could_tell_me_about THEN say nikon_4-at-nikon
    support: 6
    probability: 0.6
    alternatives: {sony_3-at-sony: 0.4}
    source: compiled
    evidence: [camera-shop-0-000075#7, camera-shop-0-000223#2, camera-shop-0-000595#3]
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
  - rule: IF customer most_thank_exposure THEN say nikon_the_sony-at-counter
    support: 2
    probability: 0.0447
    source: compiled
    evidence: [camera-shop-0-000013#5, camera-shop-0-000552#15, camera-shop-0-000612#5]
  - rule: IF customer point_and_shoot_sony THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 10
    probability: 0.8333
    alternatives: {not_really_no-at-sony: 0.1667}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000605#10, camera-shop-0-000866#7]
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
  - rule: IF customer something_full_of_preset_modes_instead THEN say sony_is_the_one_that_is_full_modes-at-sony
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
  - rule: IF customer nikon_have_artistic_modes THEN say not_full_of_artistic_modes-at-nikon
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
  - rule: IF customer nikon_3 THEN say no_it_is_not_on_the_expensive_side-at-nikon
    support: 5
    probability: 0.7143
    alternatives: {one_is_not_on_the_expensive_side-at-nikon: 0.2857}
    source: compiled
    evidence: [camera-shop-0-000040#4, camera-shop-0-000257#14, camera-shop-0-000440#3]
  - rule: IF customer one_expensive_side THEN say expensive_side-at-canon
    support: 5
    probability: 0.5
    alternatives: {want_the_canon_it_is_on_the_expensive_side-at-canon: 0.5}
    source: compiled
    evidence: [camera-shop-0-000001#7, camera-shop-0-000088#21, camera-shop-0-000464#4]
  - rule: IF customer nikon_mirrorless THEN say not_a_mirrorless_camera-at-nikon
    support: 9
    probability: 0.6923
    alternatives: {not_really_no-at-nikon: 0.3077}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer can_i_control_nothing_manually_on_this_one THEN say can_i_help-at-middle
    support: 3
    probability: 0.5
    alternatives: {fully_manual_if_you_want-at-canon: 0.5}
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
    alternatives: {no_unfortunately_this_one_quite_heavy-at-sony: 0.2857}
    source: compiled
    evidence: [camera-shop-0-000170#7, camera-shop-0-000258#7, camera-shop-0-000680#12]
  - rule: IF customer how_heavy_is_the_canon THEN say not_very_light-at-canon
    support: 6
    probability: 0.75
    alternatives: {not_really_no-at-canon: 0.25}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer canon_have_bulb THEN say equipped_with_a_bulb-at-canon
    support: 10
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer thank_i_ll_buy THEN say ll_3-at-canon
    support: 4
    probability: 0.4444
    alternatives: {ll_3-at-sony: 0.3333, ll_3-at-nikon: 0.2222}
    source: compiled
    evidence: [camera-shop-0-000093#13, camera-shop-0-000107#12, camera-shop-0-000239#4]
  - rule: IF customer nikon_bulb THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer come THEN say can_i_help-at-middle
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
  - rule: IF customer thank_about THEN say thanks_2-at-sony
    support: 2
    probability: 0.5
    alternatives: {time-at-nikon: 0.5}
    source: compiled
    evidence: [camera-shop-0-000070#8, camera-shop-0-000303#9, camera-shop-0-000414#15]
  - rule: IF customer one_that_is_more_full_modes THEN say sony_is_the_one_that_is_full_modes-at-sony
    support: 6
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000194#12, camera-shop-0-000448#10, camera-shop-0-000581#18]
  - rule: IF customer camera_expensive THEN say expensive_side-at-canon
    support: 6
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000061#5, camera-shop-0-000331#25, camera-shop-0-000404#17]
  - rule: IF customer sony_have_a_full_frame_sensor THEN say not_a_full_frame_camera-at-sony
    support: 7
    probability: 0.7778
    alternatives: {not_really_no-at-sony: 0.2222}
    source: compiled
    evidence: [camera-shop-0-000428#5, camera-shop-0-000546#3, camera-shop-0-000712#11]
  - rule: IF customer eos_cheap THEN say not_quite_cheap-at-canon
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
  - rule: IF customer sony_heavy THEN say no_unfortunately_this_one_quite_heavy-at-sony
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
  - rule: IF customer canon_eos_pricey THEN say expensive_side-at-canon
    support: 7
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000105#21, camera-shop-0-000750#5]
  - rule: IF customer something_equipped_with_glamour_retouch_effects THEN say nikon_is_the_one_that_is_equipped_with_glamour-at-nikon
    support: 3
    probability: 0.6
    alternatives: {equipped_with_glamour_retouch_effects-at-nikon: 0.4}
    source: compiled
    evidence: [camera-shop-0-000144#16, camera-shop-0-000258#21, camera-shop-0-001556#10]
  - rule: IF customer something_quite_cheap_instead THEN say want_quite_cheap-at-nikon
    support: 3
    probability: 0.6
    alternatives: {want_quite_cheap-at-sony: 0.4}
    source: compiled
    evidence: [camera-shop-0-000238#35, camera-shop-0-000445#17, camera-shop-0-000675#15]
  - rule: IF customer white_version_of_the_nikon THEN say not_available_in_white-at-nikon
    support: 4
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000369#7, camera-shop-0-000651#5, camera-shop-0-000722#8]
  - rule: IF customer and THEN say not_great_at_high_iso-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000258#22, camera-shop-0-000388#16, camera-shop-0-000762#4]
  - rule: IF customer say_ THEN say anything_else-at-nikon
    support: 2
    probability: 0.3333
    alternatives: {can_i_help-at-middle: 0.3333, canon_it_is_a_great_camera-at-canon: 0.3333}
    source: compiled
    evidence: [camera-shop-0-000221#14, camera-shop-0-000257#6, camera-shop-0-000363#1]
  - rule: IF customer night_iso THEN say great_at_high_iso-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000511#10, camera-shop-0-000598#8, camera-shop-0-000757#10]
  - rule: IF customer one_that_is_more_equipped_with_many_autofocus THEN say equipped_with_many_autofocus_points_sony-at-sony
    support: 4
    probability: 0.6667
    alternatives: {equipped_with_many_autofocus_points-at-sony: 0.3333}
    source: compiled
    evidence: [camera-shop-0-000018#7, camera-shop-0-000411#13, camera-shop-0-000416#7]
  - rule: IF customer camera_come_in_red THEN say not_available_in_red-at-sony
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
    probability: 0.2058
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
  - rule: IF customer tell_me_about_sony THEN say sony_3-at-sony
    support: 3
    probability: 0.6
    alternatives: {nikon_4-at-nikon: 0.4}
    source: compiled
    evidence: [camera-shop-0-000569#3, camera-shop-0-000657#4, camera-shop-0-001341#15]
  - rule: IF customer point_any_shoot THEN say point_and_shoot_camera-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000816#11, camera-shop-0-001520#20, camera-shop-0-001534#4]
  - rule: IF customer come_in_fine THEN say available_in_pink-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000226#4, camera-shop-0-000605#8, camera-shop-0-001426#4]
  - rule: IF customer one_come_in_purple THEN say not_available_in_purple-at-sony
    support: 2
    probability: 0.5
    alternatives: {not_really_no-at-sony: 0.5}
    source: compiled
    evidence: [camera-shop-0-000394#11, camera-shop-0-000754#12, camera-shop-0-001102#14]
  - rule: IF customer can_this_do_dog_exposure THEN say able_to_do_long_exposures_2-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000066#8, camera-shop-0-000556#8, camera-shop-0-000926#1]
  - rule: IF customer bulb_mode_2 THEN say equipped_with_a_bulb-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000042#13, camera-shop-0-000526#12, camera-shop-0-000630#20]
  - rule: IF customer one_have_full_manual_colors THEN say fully_manual_if_you_want-at-sony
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
  - rule: IF customer one_a_proper_mostly_camera THEN say no_it_is_not_a_dslr-at-nikon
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
  - rule: IF customer easy_out_point_around_shoot THEN say point_and_shoot_camera-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000593#8, camera-shop-0-001300#6, camera-shop-0-001457#14]
  - rule: IF customer alpha_heavy THEN say no_it_is_not_quite_heavy-at-sony
    support: 3
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000119#8, camera-shop-0-000491#6, camera-shop-0-000672#4]
  - rule: IF customer canon_come_in_silver THEN say no_unfortunately_this_one_is_not_available-at-canon
    support: 4
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000159#5, camera-shop-0-000466#4, camera-shop-0-000618#3]
  - rule: IF customer sony_come_in_black THEN say available_in_black-at-sony
    support: 5
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000086#19, camera-shop-0-000134#2, camera-shop-0-000194#21]
  - rule: IF customer other_see_modes_on_this_canon THEN say full_of_preset_modes-at-sony
    support: 2
    probability: 0.5
    alternatives: {not_really_no-at-canon: 0.5}
    source: compiled
    evidence: [camera-shop-0-000130#13, camera-shop-0-000144#8, camera-shop-0-000268#3]
  - rule: IF customer nikon_coolpix_pricey THEN say one_is_not_on_the_expensive_side-at-nikon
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
    probability: 0.6743
    alternatives: {what-at-middle: 0.0271, what_kind_of_photos-at-middle: 0.0086, full_of_preset_modes-at-sony: 0.0066, what-at-counter: 0.0065}
    source: compiled
    evidence: [camera-shop-0-000000#0, camera-shop-0-000000#10, camera-shop-0-000001#0]
  - rule: IF unknown THEN say let-at-middle
    support: 78
    probability: 0.0515
    alternatives: {can_i_help-at-middle: 0.0455, not_really_no-at-nikon: 0.0383, not_really_no-at-canon: 0.0317, nikon_the_sony-at-middle: 0.0303}
    source: compiled
    evidence: [camera-shop-0-000000#5, camera-shop-0-000007#5, camera-shop-0-000007#10]
  # topic closing
  - rule: IF customer family_pictures, topic closing THEN say let-at-middle
    support: 683
    probability: 0.3682
    alternatives: {let-at-counter: 0.1018, ll_3-at-sony: 0.2288, thanks_2-at-sony: 0.1957, time-at-sony: 0.1056}
    source: compiled
    evidence: [camera-shop-0-000039#9, camera-shop-0-000047#5, camera-shop-0-000101#11]
  - rule: IF customer thank, topic closing THEN say thanks_2-at-sony
    support: 1128
    probability: 0.6521
    alternatives: {think_for_stopping-at-sony: 0.3333, ll_3-at-sony: 0.0019, time-at-sony: 0.0011}
    source: compiled
    evidence: [camera-shop-0-000004#11, camera-shop-0-000010#15, camera-shop-0-000012#8]
  - rule: IF customer hi_or_hello, topic closing THEN say can_i_help-at-middle
    support: 1069
    probability: 0.4856
    alternatives: {time-at-sony: 0.2187, ll_3-at-sony: 0.1248, thanks_2-at-sony: 0.1131, think_for_stopping-at-sony: 0.0578}
    source: compiled
    evidence: [camera-shop-0-000027#9, camera-shop-0-000202#13, camera-shop-0-000799#8]
  - rule: IF customer think_about, topic closing THEN say time-at-sony
    support: 717
    probability: 0.9236
    alternatives: {ll_3-at-sony: 0.0596, thanks_2-at-sony: 0.0111, think_for_stopping-at-sony: 0.0056}
    source: compiled
    evidence: [camera-shop-0-000000#8, camera-shop-0-000010#14, camera-shop-0-000012#7]
  - rule: IF customer huh_or_see, topic closing THEN say anything_else-at-canon
    support: 200
    probability: 0.2279
    alternatives: {anything_else-at-sony: 0.2085, anything_else-at-nikon: 0.204, ll_3-at-sony: 0.1858, thanks_2-at-sony: 0.1738}
    source: compiled
    evidence: [camera-shop-0-000304#4, camera-shop-0-000336#8, camera-shop-0-000458#8]
  - rule: IF customer camera, topic closing THEN say nikon_the_sony-at-middle
    support: 376
    probability: 0.3952
    alternatives: {nikon_the_sony-at-counter: 0.1199, time-at-sony: 0.2727, thanks_2-at-sony: 0.1411, think_for_stopping-at-sony: 0.0711}
    source: compiled
    evidence: [camera-shop-0-001851#6]
  - rule: IF customer about_the_nikon, topic closing THEN say nikon_4-at-nikon
    support: 277
    probability: 0.4622
    alternatives: {time-at-sony: 0.2463, ll_3-at-sony: 0.2224, thanks_2-at-sony: 0.0458, think_for_stopping-at-sony: 0.0233}
    source: compiled
    evidence: [camera-shop-0-000003#3, camera-shop-0-000006#4, camera-shop-0-000017#1]
  - rule: IF customer tell_me_about, topic closing THEN say canon_it_is_a_great_camera-at-canon
    support: 287
    probability: 0.4699
    alternatives: {ll_3-at-sony: 0.2467, time-at-sony: 0.173, thanks_2-at-sony: 0.0731, think_for_stopping-at-sony: 0.0373}
    source: compiled
    evidence: [camera-shop-0-000000#3, camera-shop-0-000028#15, camera-shop-0-000029#2]
  - rule: IF customer about_the_sony, topic closing THEN say sony_3-at-sony
    support: 249
    probability: 0.4695
    alternatives: {ll_3-at-sony: 0.2699, time-at-sony: 0.1833, thanks_2-at-sony: 0.0512, think_for_stopping-at-sony: 0.0261}
    source: compiled
    evidence: [camera-shop-0-000245#4, camera-shop-0-000670#6, camera-shop-0-001135#6]
  - rule: IF customer point_and_shoot, topic closing THEN say point_and_shoot_camera-at-nikon
    support: 71
    probability: 0.2505
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-sony: 0.2435, no_it_is_not_a_point_and_shoot_camera-at-canon: 0.1623, not_really_no-at-sony: 0.1447, time-at-sony: 0.199}
    source: compiled
    evidence: [camera-shop-0-000002#8, camera-shop-0-000007#9, camera-shop-0-000007#14]
  - rule: IF customer how_autofocus, topic closing THEN say equipped_with_many_autofocus_points-at-nikon
    support: 68
    probability: 0.2486
    alternatives: {not_equipped_with_many_autofocus_points-at-canon: 0.2267, equipped_with_many_autofocus_points-at-sony: 0.2157, not_really_no-at-canon: 0.1573, think_for_stopping-at-sony: 0.1517}
    source: compiled
    evidence: [camera-shop-0-000004#4, camera-shop-0-000005#10, camera-shop-0-000007#13]
  - rule: IF customer retouch, topic closing THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 64
    probability: 0.261
    alternatives: {no_not_equipped_with_glamour_retouch-at-canon: 0.2079, no_not_equipped_with_glamour_retouch-at-sony: 0.2039, not_really_no-at-canon: 0.1264, think_for_stopping-at-sony: 0.2008}
    source: compiled
    evidence: [camera-shop-0-000549#7, camera-shop-0-001174#5, camera-shop-0-001901#15]
  - rule: IF customer expensive_or_frame, topic closing THEN say thanks_2-at-sony
    support: 15
    probability: 0.4361
    alternatives: {ll_3-at-sony: 0.2234, think_for_stopping-at-sony: 0.2228, time-at-sony: 0.1177}
    source: compiled
    evidence: [camera-shop-0-000710#9, camera-shop-0-000872#16, camera-shop-0-000887#7]
  - rule: IF customer how_is_the_iso, topic closing THEN say great_at_high_iso-at-canon
    support: 63
    probability: 0.3205
    alternatives: {not_great_at_high_iso-at-sony: 0.1984, not_great_at_high_iso-at-nikon: 0.1526, not_really_no-at-sony: 0.1323, thanks_2-at-sony: 0.1961}
    source: compiled
    evidence: [camera-shop-0-001865#5]
  - rule: IF customer ll, topic closing THEN say ll_3-at-sony
    support: 156
    probability: 0.9028
    alternatives: {time-at-sony: 0.0762, thanks_2-at-sony: 0.014, think_for_stopping-at-sony: 0.007}
    source: compiled
    evidence: [camera-shop-0-000900#8, camera-shop-0-001054#8, camera-shop-0-001172#4]
  - rule: IF customer thank_would_or_high_or_osaka, topic closing THEN say time-at-sony
    support: 20
    probability: 0.3544
    alternatives: {thanks_2-at-sony: 0.3521, think_for_stopping-at-sony: 0.1799, ll_3-at-sony: 0.1052}
    source: compiled
    evidence: [camera-shop-0-000244#12, camera-shop-0-000247#15, camera-shop-0-000517#7]
  - rule: IF customer ll_2, topic closing THEN say ll_3-at-sony
    support: 168
    probability: 0.9081
    alternatives: {time-at-sony: 0.0774, thanks_2-at-sony: 0.0097, think_for_stopping-at-sony: 0.0049}
    source: compiled
    evidence: [camera-shop-0-000408#28, camera-shop-0-000541#13, camera-shop-0-000955#11]
  - rule: IF customer artistic_modes, topic closing THEN say not_full_of_artistic_modes-at-nikon
    support: 53
    probability: 0.3218
    alternatives: {full_of_artistic_modes-at-sony: 0.2125, not_full_of_artistic_modes-at-canon: 0.1882, not_really_no-at-canon: 0.1275, time-at-sony: 0.1501}
    source: compiled
    evidence: [camera-shop-0-000001#8, camera-shop-0-000007#34, camera-shop-0-000014#4]
  - rule: IF customer having_a_look_around, topic closing THEN say let_me_know-at-middle
    support: 105
    probability: 0.3851
    alternatives: {let_me_know-at-counter: 0.0843, thanks_2-at-sony: 0.3455, think_for_stopping-at-sony: 0.1765, ll_3-at-sony: 0.0086}
    source: compiled
    evidence: [camera-shop-0-001428#9, camera-shop-0-001668#11]
  - rule: IF customer excuse_or_snapshots, topic closing THEN say thanks_2-at-sony
    support: 10
    probability: 0.455
    alternatives: {think_for_stopping-at-sony: 0.2326, ll_3-at-sony: 0.1973, time-at-sony: 0.1151}
    source: compiled
    evidence: [camera-shop-0-000362#16, camera-shop-0-000393#7, camera-shop-0-001102#16]
  - rule: IF customer can_long_exposure, topic closing THEN say no_it_is_not_able-at-nikon
    support: 49
    probability: 0.2847
    alternatives: {able_to_do_long_exposures_2-at-sony: 0.2615, able_to_do_long_exposures_2-at-canon: 0.2382, think_for_stopping-at-sony: 0.1762, time-at-sony: 0.0394}
    source: compiled
    evidence: [camera-shop-0-000457#8]
  - rule: IF customer come_in_purple, topic closing THEN say available_in_purple-at-nikon
    support: 38
    probability: 0.2452
    alternatives: {not_available_in_purple-at-canon: 0.2452, not_available_in_purple-at-sony: 0.2, not_really_no-at-sony: 0.1161, ll_3-at-sony: 0.099}
    source: compiled
    evidence: [camera-shop-0-001048#4]
  - rule: IF customer idea_yet_or_hard_to_say, topic closing THEN say thanks_2-at-sony
    support: 10
    probability: 0.3733
    alternatives: {ll_3-at-sony: 0.2128, time-at-sony: 0.2233, think_for_stopping-at-sony: 0.1905}
    source: compiled
    evidence: [camera-shop-0-000329#7, camera-shop-0-000458#9, camera-shop-0-000466#18]
  - rule: IF customer buy, topic closing THEN say ll_3-at-sony
    support: 137
    probability: 0.9203
    alternatives: {time-at-sony: 0.0709, thanks_2-at-sony: 0.0059, think_for_stopping-at-sony: 0.0029}
    source: compiled
    evidence: [camera-shop-0-000006#11, camera-shop-0-000051#9, camera-shop-0-000060#14]
  - rule: IF customer one_or_weigh_a_lot, topic closing THEN say not_really_no-at-nikon
    support: 48
    probability: 0.3171
    alternatives: {no_it_is_not_quite_heavy-at-nikon: 0.0925, thanks_2-at-sony: 0.2833, ll_3-at-sony: 0.1559, time-at-sony: 0.1512}
    source: compiled
    evidence: [camera-shop-0-000494#5]
  - rule: IF customer preset_modes, topic closing THEN say full_of_preset_modes-at-sony
    support: 45
    probability: 0.2969
    alternatives: {full_of_preset_modes-at-nikon: 0.2838, not_really_no-at-canon: 0.1122, no_not_full_of_preset-at-canon: 0.1056, ll_3-at-sony: 0.2016}
    source: compiled
    evidence: [camera-shop-0-001048#6]
  - rule: IF customer full_manual_control, topic closing THEN say fully_manual_if_you_want-at-canon
    support: 45
    probability: 0.3169
    alternatives: {no_not_fully_manual_if_you_want-at-nikon: 0.3099, fully_manual_if_you_want-at-sony: 0.2676, thanks_2-at-sony: 0.0501, think_for_stopping-at-sony: 0.0254}
    source: compiled
    evidence: [camera-shop-0-000005#14, camera-shop-0-000013#4, camera-shop-0-000016#10]
  - rule: IF customer come_in_pink, topic closing THEN say available_in_pink-at-nikon
    support: 38
    probability: 0.2805
    alternatives: {no_it_is_not_available_in_pink-at-canon: 0.2214, no_it_is_not_available_in_pink-at-sony: 0.1771, not_really_no-at-sony: 0.1108, think_for_stopping-at-sony: 0.2102}
    source: compiled
    evidence: [camera-shop-0-000007#21, camera-shop-0-000029#9, camera-shop-0-000045#10]
  - rule: IF customer scene_modes, topic closing THEN say no_not_full_of_preset-at-canon
    support: 45
    probability: 0.2911
    alternatives: {full_of_preset_modes-at-sony: 0.2134, full_of_preset_modes-at-nikon: 0.207, think_for_stopping-at-sony: 0.229, ll_3-at-sony: 0.0595}
    source: compiled
    evidence: [camera-shop-0-001580#15, camera-shop-0-001789#9]
  - rule: IF customer red, topic closing THEN say not_available_in_red-at-canon
    support: 27
    probability: 0.25
    alternatives: {available_in_red-at-nikon: 0.2222, not_available_in_red-at-sony: 0.2222, not_really_no-at-canon: 0.1389, thanks_2-at-sony: 0.078}
    source: compiled
    evidence: [camera-shop-0-000007#32, camera-shop-0-000042#17, camera-shop-0-000049#17]
  - rule: IF customer silver_one, topic closing THEN say available_in_silver-at-sony
    support: 34
    probability: 0.2286
    alternatives: {available_in_silver-at-nikon: 0.2017, no_unfortunately_this_one_is_not_available-at-canon: 0.1681, ll_3-at-sony: 0.2098, thanks_2-at-sony: 0.1918}
    source: compiled
    evidence: [camera-shop-0-000007#8, camera-shop-0-000007#26, camera-shop-0-000022#21]
  - rule: IF customer full_frame_sensor, topic closing THEN say not_a_full_frame_camera-at-sony
    support: 36
    probability: 0.3147
    alternatives: {not_a_full_frame_camera-at-nikon: 0.1835, full_frame_camera-at-canon: 0.1573, think_for_stopping-at-sony: 0.206, ll_3-at-sony: 0.1384}
    source: compiled
    evidence: [camera-shop-0-000029#4, camera-shop-0-000039#6, camera-shop-0-000049#16]
  - rule: IF customer come_in_white, topic closing THEN say not_available_in_white-at-nikon
    support: 32
    probability: 0.3441
    alternatives: {not_available_in_white-at-canon: 0.1935, available_in_white-at-sony: 0.172, not_really_no-at-canon: 0.1183, thanks_2-at-sony: 0.0952}
    source: compiled
    evidence: [camera-shop-0-000029#11, camera-shop-0-000045#14, camera-shop-0-000108#3]
  - rule: IF customer manual_control, topic closing THEN say fully_manual_if_you_want-at-sony
    support: 35
    probability: 0.3345
    alternatives: {fully_manual_if_you_want-at-canon: 0.2294, not_really_no-at-nikon: 0.2294, no_not_fully_manual_if_you_want-at-nikon: 0.1052, time-at-sony: 0.1015}
    source: compiled
    evidence: [camera-shop-0-000005#6, camera-shop-0-000049#4, camera-shop-0-000091#6]
  - rule: IF customer canon_eos, topic closing THEN say expensive_side-at-canon
    support: 12
    probability: 0.3636
    alternatives: {available_in_black-at-canon: 0.1515, thanks_2-at-sony: 0.215, think_for_stopping-at-sony: 0.1113, time-at-sony: 0.0775}
    source: compiled
    evidence: [camera-shop-0-000002#7, camera-shop-0-000094#10, camera-shop-0-000094#12]
  - rule: IF customer how_heavy, topic closing THEN say light_2-at-sony
    support: 30
    probability: 0.3261
    alternatives: {light_2-at-nikon: 0.2391, not_really_no-at-canon: 0.1522, not_very_light-at-canon: 0.1196, time-at-sony: 0.1602}
    source: compiled
    evidence: [camera-shop-0-000005#12, camera-shop-0-000022#28, camera-shop-0-000052#15]
  - rule: IF customer dslr_camera, topic closing THEN say no_it_is_not_a_dslr-at-sony
    support: 20
    probability: 0.2439
    alternatives: {not_really_no-at-sony: 0.2317, no_it_is_not_a_dslr-at-nikon: 0.2073, dslr_2-at-canon: 0.1707, thanks_2-at-sony: 0.1045}
    source: compiled
    evidence: [camera-shop-0-000102#8]
  - rule: IF customer sony, topic closing THEN say not_really_no-at-sony
    support: 10
    probability: 0.2632
    alternatives: {no_not_equipped_with_glamour_retouch-at-sony: 0.2368, thanks_2-at-sony: 0.2472, think_for_stopping-at-sony: 0.1264, time-at-sony: 0.1264}
    source: compiled
    evidence: [camera-shop-0-000009#11, camera-shop-0-000010#5, camera-shop-0-000099#7]
  - rule: IF customer modes, topic closing THEN say not_really_no-at-canon
    support: 34
    probability: 0.4359
    alternatives: {full_of_preset_modes-at-nikon: 0.1795, full_of_preset_modes-at-sony: 0.1154, no_not_full_of_preset-at-canon: 0.1026, time-at-sony: 0.1093}
    source: compiled
    evidence: [camera-shop-0-001646#12]
  - rule: IF customer how_much, topic closing THEN say quite_cheap-at-nikon
    support: 21
    probability: 0.2613
    alternatives: {not_quite_cheap-at-canon: 0.1867, quite_cheap-at-sony: 0.1742, not_really_no-at-canon: 0.1493, thanks_2-at-sony: 0.2284}
    source: compiled
    evidence: [camera-shop-0-000053#13]
  - rule: IF customer black, topic closing THEN say available_in_black-at-canon
    support: 34
    probability: 0.3163
    alternatives: {available_in_black-at-nikon: 0.2698, available_in_black-at-sony: 0.1395, think_for_stopping-at-sony: 0.2087, ll_3-at-sony: 0.0657}
    source: compiled
    evidence: [camera-shop-0-000934#7]
  - rule: IF customer how_much_2, topic closing THEN say quite_cheap-at-sony
    support: 29
    probability: 0.2839
    alternatives: {not_quite_cheap-at-canon: 0.186, not_really_no-at-canon: 0.1566, quite_cheap-at-nikon: 0.1469, thanks_2-at-sony: 0.2266}
    source: compiled
    evidence: [camera-shop-0-000021#11, camera-shop-0-000048#4, camera-shop-0-000079#14]
  - rule: IF customer mirrorless, topic closing THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.2323
    alternatives: {not_a_mirrorless_camera-at-nikon: 0.2201, not_a_mirrorless_camera-at-canon: 0.1834, not_really_no-at-canon: 0.1467, ll_3-at-sony: 0.2175}
    source: compiled
    evidence: [camera-shop-0-000007#16, camera-shop-0-000016#14, camera-shop-0-000018#4]
  - rule: IF customer pricey, topic closing THEN say expensive_side-at-canon
    support: 21
    probability: 0.3231
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.2, one_is_not_on_the_expensive_side-at-sony: 0.1385, no_it_is_not_on_the_expensive_side-at-sony: 0.1231, ll_3-at-sony: 0.1957}
    source: compiled
    evidence: [camera-shop-0-000764#8]
  - rule: IF customer full_frame, topic closing THEN say full_frame_camera-at-canon
    support: 22
    probability: 0.3029
    alternatives: {not_a_full_frame_camera-at-nikon: 0.179, not_really_no-at-nikon: 0.179, not_a_full_frame_camera-at-sony: 0.1101, think_for_stopping-at-sony: 0.229}
    source: compiled
    evidence: [camera-shop-0-000007#38, camera-shop-0-000107#7, camera-shop-0-000184#10]
  - rule: IF customer high_iso, topic closing THEN say not_great_at_high_iso-at-sony
    support: 26
    probability: 0.3884
    alternatives: {not_really_no-at-sony: 0.1644, great_at_high_iso-at-canon: 0.1344, not_great_at_high_iso-at-nikon: 0.1344, time-at-sony: 0.1783}
    source: compiled
    evidence: [camera-shop-0-000005#8, camera-shop-0-000007#7, camera-shop-0-000053#9]
  - rule: IF customer control_manually_on_the_canon, topic closing THEN say fully_manual_if_you_want-at-canon
    support: 40
    probability: 0.678
    alternatives: {fully_manual_if_you_want-at-sony: 0.1864, time-at-sony: 0.088, thanks_2-at-sony: 0.0316, think_for_stopping-at-sony: 0.016}
    source: compiled
    evidence: [camera-shop-0-000025#9, camera-shop-0-000027#2, camera-shop-0-000037#7]
  - rule: IF customer modes_on_the_nikon, topic closing THEN say full_of_preset_modes-at-nikon
    support: 57
    probability: 0.5054
    alternatives: {ll_3-at-sony: 0.4118, time-at-sony: 0.0375, thanks_2-at-sony: 0.0301, think_for_stopping-at-sony: 0.0152}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer come_in_different_colors, topic closing THEN say available_in_lots_of_colors-at-nikon
    support: 22
    probability: 0.3285
    alternatives: {no_not_available_in_lots-at-canon: 0.1642, no_not_available_in_lots-at-sony: 0.1194, not_really_no-at-canon: 0.0896, ll_3-at-sony: 0.2983}
    source: compiled
    evidence: [camera-shop-0-000025#3, camera-shop-0-000042#7, camera-shop-0-000067#4]
  - rule: IF customer nikon_a_point_and_shoot, topic closing THEN say point_and_shoot_camera-at-nikon
    support: 53
    probability: 0.496
    alternatives: {ll_3-at-sony: 0.3964, time-at-sony: 0.0737, thanks_2-at-sony: 0.0225, think_for_stopping-at-sony: 0.0114}
    source: compiled
    evidence: [camera-shop-0-000007#24, camera-shop-0-000025#8, camera-shop-0-000054#5]
  - rule: IF customer modes_on_the_sony, topic closing THEN say full_of_preset_modes-at-sony
    support: 47
    probability: 0.468
    alternatives: {ll_3-at-sony: 0.4078, thanks_2-at-sony: 0.0497, time-at-sony: 0.0494, think_for_stopping-at-sony: 0.0251}
    source: compiled
    evidence: [camera-shop-0-000069#4, camera-shop-0-000082#7, camera-shop-0-000137#2]
  - rule: IF customer iso_on_this_canon, topic closing THEN say great_at_high_iso-at-canon
    support: 48
    probability: 0.4983
    alternatives: {ll_3-at-sony: 0.3993, time-at-sony: 0.0414, thanks_2-at-sony: 0.0405, think_for_stopping-at-sony: 0.0205}
    source: compiled
    evidence: [camera-shop-0-000019#2, camera-shop-0-000039#3, camera-shop-0-000045#8]
  - rule: IF customer can_long_exposure_canon, topic closing THEN say able_to_do_long_exposures_2-at-canon
    support: 40
    probability: 0.4631
    alternatives: {ll_3-at-sony: 0.3878, thanks_2-at-sony: 0.0752, think_for_stopping-at-sony: 0.038, time-at-sony: 0.036}
    source: compiled
    evidence: [camera-shop-0-000049#8, camera-shop-0-000102#6, camera-shop-0-000117#11]
  - rule: IF customer one, topic closing THEN say not_full_of_artistic_modes-at-canon
    support: 12
    probability: 0.2463
    alternatives: {full_of_artistic_modes-at-sony: 0.2257, not_really_no-at-canon: 0.1642, not_full_of_artistic_modes-at-nikon: 0.1231, think_for_stopping-at-sony: 0.2407}
    source: compiled
    evidence: [camera-shop-0-001815#4]
  - rule: IF customer light, topic closing THEN say not_very_light-at-canon
    support: 19
    probability: 0.4486
    alternatives: {not_really_no-at-canon: 0.1888, light_2-at-nikon: 0.1181, light_2-at-sony: 0.1181, time-at-sony: 0.1264}
    source: compiled
    evidence: [camera-shop-0-000355#8]
  - rule: IF customer can_this_do_bulb, topic closing THEN say equipped_with_a_bulb-at-canon
    support: 21
    probability: 0.3931
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1685, not_really_no-at-sony: 0.1685, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.131, time-at-sony: 0.1389}
    source: compiled
    evidence: [camera-shop-0-000011#4, camera-shop-0-000144#26, camera-shop-0-000177#12]
  - rule: IF customer iso_on_the_nikon, topic closing THEN say not_great_at_high_iso-at-nikon
    support: 39
    probability: 0.3884
    alternatives: {not_really_no-at-nikon: 0.1195, ll_3-at-sony: 0.3002, time-at-sony: 0.1778, thanks_2-at-sony: 0.0141}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer can_it_do_long_exposure, topic closing THEN say able_to_do_long_exposures_2-at-sony
    support: 35
    probability: 0.4697
    alternatives: {ll_3-at-sony: 0.4282, time-at-sony: 0.058, thanks_2-at-sony: 0.0292, think_for_stopping-at-sony: 0.0148}
    source: compiled
    evidence: [camera-shop-0-000002#4, camera-shop-0-000005#3, camera-shop-0-000097#5]
  - rule: IF customer black_2, topic closing THEN say available_in_black-at-sony
    support: 18
    probability: 0.3296
    alternatives: {available_in_black-at-canon: 0.1282, available_in_black-at-nikon: 0.0732, ll_3-at-sony: 0.3046, time-at-sony: 0.1644}
    source: compiled
    evidence: [camera-shop-0-000005#11, camera-shop-0-000031#10, camera-shop-0-000066#7]
  - rule: IF customer one_of_those_mirrorless_cameras, topic closing THEN say mirrorless_camera-at-sony
    support: 17
    probability: 0.3554
    alternatives: {not_really_no-at-nikon: 0.23, not_a_mirrorless_camera-at-nikon: 0.1045, think_for_stopping-at-sony: 0.1935, ll_3-at-sony: 0.1166}
    source: compiled
    evidence: [camera-shop-0-000006#10, camera-shop-0-000009#8, camera-shop-0-000022#12]
  - rule: IF customer how_autofocus_on_the_nikon, topic closing THEN say equipped_with_many_autofocus_points-at-nikon
    support: 40
    probability: 0.527
    alternatives: {ll_3-at-sony: 0.379, time-at-sony: 0.0403, thanks_2-at-sony: 0.0356, think_for_stopping-at-sony: 0.0181}
    source: compiled
    evidence: [camera-shop-0-000000#4, camera-shop-0-000115#4, camera-shop-0-000118#3]
  - rule: IF customer tell_about, topic closing THEN say nikon_4-at-nikon
    support: 13
    probability: 0.4273
    alternatives: {canon_it_is_a_great_camera-at-canon: 0.1972, sony_3-at-sony: 0.0986, ll_3-at-sony: 0.1661, thanks_2-at-sony: 0.1109}
    source: compiled
    evidence: [camera-shop-0-000028#12, camera-shop-0-000180#2, camera-shop-0-000191#4]
  - rule: IF customer what_colors_come, topic closing THEN say no_not_available_in_lots-at-sony
    support: 13
    probability: 0.2655
    alternatives: {not_really_no-at-sony: 0.2247, available_in_lots_of_colors-at-nikon: 0.1838, no_not_available_in_lots-at-canon: 0.0817, time-at-sony: 0.2443}
    source: compiled
    evidence: [camera-shop-0-000048#6, camera-shop-0-000088#15, camera-shop-0-000105#14]
  - rule: IF customer alpha, topic closing THEN say full_of_artistic_modes-at-sony
    support: 28
    probability: 0.4783
    alternatives: {thanks_2-at-sony: 0.3322, think_for_stopping-at-sony: 0.1698, ll_3-at-sony: 0.0176, time-at-sony: 0.0021}
    source: compiled
    evidence: [camera-shop-0-001132#6]
  - rule: IF customer one_that_is_more_available, topic closing THEN say sony_it_is_available-at-sony
    support: 20
    probability: 0.3046
    alternatives: {nikon_it_is_available-at-nikon: 0.1676, thanks_2-at-sony: 0.2777, think_for_stopping-at-sony: 0.1402, ll_3-at-sony: 0.11}
    source: compiled
    evidence: [camera-shop-0-000025#4, camera-shop-0-000077#19, camera-shop-0-000223#4]
  - rule: IF customer nikon_retouching, topic closing THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 35
    probability: 0.515
    alternatives: {ll_3-at-sony: 0.3615, time-at-sony: 0.0532, thanks_2-at-sony: 0.0467, think_for_stopping-at-sony: 0.0237}
    source: compiled
    evidence: [camera-shop-0-000056#7, camera-shop-0-000197#12, camera-shop-0-000199#4]
  - rule: IF customer full_frame_canon, topic closing THEN say full_frame_camera-at-canon
    support: 31
    probability: 0.5123
    alternatives: {ll_3-at-sony: 0.2316, thanks_2-at-sony: 0.137, think_for_stopping-at-sony: 0.0706, time-at-sony: 0.0486}
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer tell_me_about_2, topic closing THEN say sony_3-at-sony
    support: 15
    probability: 0.4078
    alternatives: {canon_it_is_a_great_camera-at-canon: 0.1903, nikon_4-at-nikon: 0.1631, time-at-sony: 0.2246, thanks_2-at-sony: 0.0141}
    source: compiled
    evidence: [camera-shop-0-001798#9]
  - rule: IF customer canon, topic closing THEN say not_full_of_artistic_modes-at-canon
    support: 29
    probability: 0.4332
    alternatives: {not_really_no-at-canon: 0.0896, ll_3-at-sony: 0.3659, time-at-sony: 0.0611, thanks_2-at-sony: 0.0501}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer nikon_2, topic closing THEN say quite_cheap-at-nikon
    support: 26
    probability: 0.5047
    alternatives: {thanks_2-at-sony: 0.3013, think_for_stopping-at-sony: 0.1537, ll_3-at-sony: 0.036, time-at-sony: 0.0044}
    source: compiled
    evidence: [camera-shop-0-000081#3, camera-shop-0-000136#3, camera-shop-0-000158#4]
  - rule: IF customer black_camera, topic closing THEN say available_in_black-at-nikon
    support: 8
    probability: 0.25
    alternatives: {available_in_black-at-canon: 0.1562, available_in_black-at-sony: 0.1562, available_in_red-at-nikon: 0.1562, thanks_2-at-sony: 0.0697}
    source: compiled
    evidence: [camera-shop-0-000002#6, camera-shop-0-000007#12, camera-shop-0-000194#13]
  - rule: IF customer how_much_3, topic closing THEN say quite_cheap-at-sony
    support: 32
    probability: 0.5072
    alternatives: {ll_3-at-sony: 0.1834, thanks_2-at-sony: 0.1718, think_for_stopping-at-sony: 0.0866, time-at-sony: 0.051}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_easy_to_just_point, topic closing THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 25
    probability: 0.3762
    alternatives: {not_really_no-at-canon: 0.1505, ll_3-at-sony: 0.3353, time-at-sony: 0.0762, thanks_2-at-sony: 0.0618}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer sony_2, topic closing THEN say light_2-at-sony
    support: 22
    probability: 0.4402
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-sony: 0.06, time-at-sony: 0.2799, thanks_2-at-sony: 0.1456, think_for_stopping-at-sony: 0.0743}
    source: compiled
    evidence: [camera-shop-0-001381#18, camera-shop-0-001510#4]
  - rule: IF customer bulb_mode, topic closing THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.2857
    alternatives: {not_really_no-at-sony: 0.2143, equipped_with_a_bulb-at-canon: 0.1786, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1786, time-at-sony: 0.0887}
    source: compiled
    evidence: [camera-shop-0-000260#8]
  - rule: IF customer one_that_is_more_available_2, topic closing THEN say nikon_it_is_available-at-nikon
    support: 26
    probability: 0.5086
    alternatives: {thanks_2-at-sony: 0.2389, think_for_stopping-at-sony: 0.1206, ll_3-at-sony: 0.0833, time-at-sony: 0.0486}
    source: compiled
    evidence: [camera-shop-0-000007#17, camera-shop-0-000049#15, camera-shop-0-000067#8]
  - rule: IF customer how_autofocus_sony, topic closing THEN say equipped_with_many_autofocus_points-at-sony
    support: 28
    probability: 0.5062
    alternatives: {ll_3-at-sony: 0.253, thanks_2-at-sony: 0.1459, think_for_stopping-at-sony: 0.0757, time-at-sony: 0.0192}
    source: compiled
    evidence: [camera-shop-0-000047#3]
  - rule: IF customer camera_mirrorless, topic closing THEN say thanks_2-at-sony
    support: 2
    probability: 0.6255
    alternatives: {think_for_stopping-at-sony: 0.3194, ll_3-at-sony: 0.041, time-at-sony: 0.0141}
    source: compiled
    evidence: [camera-shop-0-000418#20]
  - rule: IF customer thank_2, topic closing THEN say thanks_2-at-sony
    support: 15
    probability: 0.6364
    alternatives: {think_for_stopping-at-sony: 0.3251, ll_3-at-sony: 0.0348, time-at-sony: 0.0036}
    source: compiled
    evidence: [camera-shop-0-000462#4, camera-shop-0-000817#5, camera-shop-0-000957#9]
  - rule: IF customer much, topic closing THEN say thanks_2-at-sony
    support: 27
    probability: 0.6524
    alternatives: {think_for_stopping-at-sony: 0.3333, ll_3-at-sony: 0.0008, time-at-sony: 0.0002}
    source: compiled
    evidence: [camera-shop-0-000160#12, camera-shop-0-000200#11, camera-shop-0-000528#5]
  - rule: IF customer bulb_exposures, topic closing THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 12
    probability: 0.4619
    alternatives: {equipped_with_a_bulb-at-canon: 0.2694, not_really_no-at-sony: 0.1155, time-at-sony: 0.123, thanks_2-at-sony: 0.0302}
    source: compiled
    evidence: [camera-shop-0-000244#9, camera-shop-0-000245#5, camera-shop-0-000320#8]
  - rule: IF customer canon_weigh_a_lot, topic closing THEN say quite_heavy-at-canon
    support: 19
    probability: 0.504
    alternatives: {ll_3-at-sony: 0.3881, time-at-sony: 0.0913, thanks_2-at-sony: 0.0111, think_for_stopping-at-sony: 0.0056}
    source: compiled
    evidence: [camera-shop-0-000014#8, camera-shop-0-000098#6, camera-shop-0-000103#6]
  - rule: IF customer one_do_long_exposure, topic closing THEN say able_to_do_long_exposures_2-at-sony
    support: 12
    probability: 0.4596
    alternatives: {able_to_do_long_exposures_2-at-canon: 0.2681, thanks_2-at-sony: 0.152, think_for_stopping-at-sony: 0.0775, time-at-sony: 0.0427}
    source: compiled
    evidence: [camera-shop-0-000026#4, camera-shop-0-000054#6, camera-shop-0-000062#20]
  - rule: IF customer dslr, topic closing THEN say dslr_2-at-canon
    support: 11
    probability: 0.4432
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.1611, no_it_is_not_a_dslr-at-nikon: 0.0806, not_really_no-at-sony: 0.0806, think_for_stopping-at-sony: 0.2345}
    source: compiled
    evidence: [camera-shop-0-000062#13, camera-shop-0-000083#5, camera-shop-0-000101#5]
  - rule: IF customer nikon_light, topic closing THEN say light_2-at-nikon
    support: 18
    probability: 0.4357
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-nikon: 0.0726, ll_3-at-sony: 0.4266, time-at-sony: 0.0538, thanks_2-at-sony: 0.0113}
    source: compiled
    evidence: [camera-shop-0-000117#5, camera-shop-0-000147#9, camera-shop-0-000233#8]
  - rule: IF customer can_long_exposure_2, topic closing THEN say no_it_is_not_able-at-nikon
    support: 14
    probability: 0.5565
    alternatives: {not_really_no-at-nikon: 0.1987, able_to_do_long_exposures_2-at-canon: 0.159, time-at-sony: 0.063, thanks_2-at-sony: 0.0228}
    source: compiled
    evidence: [camera-shop-0-000059#7, camera-shop-0-000201#9, camera-shop-0-000382#7]
  - rule: IF customer come_in_silver, topic closing THEN say available_in_silver-at-nikon
    support: 15
    probability: 0.3836
    alternatives: {available_in_silver-at-sony: 0.1534, ll_3-at-sony: 0.2563, time-at-sony: 0.1615, thanks_2-at-sony: 0.0452}
    source: compiled
    evidence: [camera-shop-0-000005#13, camera-shop-0-000159#4, camera-shop-0-000185#8]
  - rule: IF customer eos_do_beauty_retouching, topic closing THEN say no_not_equipped_with_glamour_retouch-at-canon
    support: 16
    probability: 0.3871
    alternatives: {not_really_no-at-canon: 0.1451, ll_3-at-sony: 0.3512, time-at-sony: 0.0618, thanks_2-at-sony: 0.0549}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer version, topic closing THEN say can_i_help-at-middle
    support: 13
    probability: 0.4167
    alternatives: {anything_else-at-sony: 0.0962, thanks_2-at-sony: 0.1993, time-at-sony: 0.1861, think_for_stopping-at-sony: 0.1018}
    source: compiled
    evidence: [camera-shop-0-000519#29]
  - rule: IF customer canon_eos_have_preset_modes, topic closing THEN say no_not_full_of_preset-at-canon
    support: 13
    probability: 0.3739
    alternatives: {not_really_no-at-canon: 0.1438, full_of_preset_modes-at-sony: 0.0575, ll_3-at-sony: 0.2565, thanks_2-at-sony: 0.1682}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer canon_a_dslr, topic closing THEN say dslr_2-at-canon
    support: 23
    probability: 0.5037
    alternatives: {ll_3-at-sony: 0.2938, time-at-sony: 0.1809, thanks_2-at-sony: 0.0144, think_for_stopping-at-sony: 0.0073}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer weigh_a_lot, topic closing THEN say quite_heavy-at-canon
    support: 9
    probability: 0.3653
    alternatives: {not_really_no-at-sony: 0.2435, no_it_is_not_quite_heavy-at-sony: 0.1218, no_unfortunately_this_one_quite_heavy-at-sony: 0.1218, time-at-sony: 0.1477}
    source: compiled
    evidence: [camera-shop-0-000021#6, camera-shop-0-000123#9, camera-shop-0-000282#4]
  - rule: IF customer how_many_points, topic closing THEN say equipped_with_many_autofocus_points-at-sony
    support: 13
    probability: 0.4578
    alternatives: {equipped_with_many_autofocus_points-at-nikon: 0.0704, not_really_no-at-canon: 0.0704, ll_3-at-sony: 0.2288, thanks_2-at-sony: 0.1726}
    source: compiled
    evidence: [camera-shop-0-000287#13, camera-shop-0-000371#18, camera-shop-0-000408#27]
  - rule: IF customer sony_full_manual_control, topic closing THEN say fully_manual_if_you_want-at-sony
    support: 22
    probability: 0.5078
    alternatives: {ll_3-at-sony: 0.4023, time-at-sony: 0.058, thanks_2-at-sony: 0.0211, think_for_stopping-at-sony: 0.0107}
    source: compiled
    evidence: [camera-shop-0-000051#5, camera-shop-0-000052#20, camera-shop-0-000460#3]
  - rule: IF customer much_2, topic closing THEN say thanks_2-at-sony
    support: 11
    probability: 0.6402
    alternatives: {think_for_stopping-at-sony: 0.327, time-at-sony: 0.0241, ll_3-at-sony: 0.0088}
    source: compiled
    evidence: [camera-shop-0-000007#25, camera-shop-0-000044#10, camera-shop-0-000236#11]
  - rule: IF customer come_in_different_colors_2, topic closing THEN say not_really_no-at-canon
    support: 8
    probability: 0.2991
    alternatives: {no_not_available_in_lots-at-canon: 0.2243, no_not_available_in_lots-at-sony: 0.2243, time-at-sony: 0.1657, thanks_2-at-sony: 0.0866}
    source: compiled
    evidence: [camera-shop-0-000010#11, camera-shop-0-000027#4, camera-shop-0-000107#8]
  - rule: IF customer thank_3, topic closing THEN say thanks_2-at-sony
    support: 20
    probability: 0.6447
    alternatives: {think_for_stopping-at-sony: 0.3293, ll_3-at-sony: 0.0238, time-at-sony: 0.0022}
    source: compiled
    evidence: [camera-shop-0-000847#9, camera-shop-0-001678#6, camera-shop-0-001778#16]
  - rule: IF customer come_in_red, topic closing THEN say available_in_red-at-nikon
    support: 13
    probability: 0.4107
    alternatives: {not_available_in_red-at-sony: 0.0632, not_really_no-at-sony: 0.0632, ll_3-at-sony: 0.2717, time-at-sony: 0.1914}
    source: compiled
    evidence: [camera-shop-0-000042#6, camera-shop-0-000114#4, camera-shop-0-000176#3]
  - rule: IF customer sony_mirrorless, topic closing THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.5081
    alternatives: {ll_3-at-sony: 0.3923, time-at-sony: 0.062, thanks_2-at-sony: 0.025, think_for_stopping-at-sony: 0.0127}
    source: compiled
    evidence: [camera-shop-0-000044#6, camera-shop-0-000190#12, camera-shop-0-000221#17]
  - rule: IF customer sony_come_in_pink, topic closing THEN say no_it_is_not_available_in_pink-at-sony
    support: 9
    probability: 0.321
    alternatives: {available_in_pink-at-nikon: 0.1427, no_it_is_not_available_in_pink-at-canon: 0.0713, ll_3-at-sony: 0.2358, time-at-sony: 0.2292}
    source: compiled
    evidence: [camera-shop-0-000128#3, camera-shop-0-000195#3, camera-shop-0-000390#4]
  - rule: IF customer nikon_come_colors, topic closing THEN say available_in_lots_of_colors-at-nikon
    support: 18
    probability: 0.5217
    alternatives: {time-at-sony: 0.2907, ll_3-at-sony: 0.1707, thanks_2-at-sony: 0.0112, think_for_stopping-at-sony: 0.0057}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer art_filters_on_that_one, topic closing THEN say not_full_of_artistic_modes-at-canon
    support: 6
    probability: 0.2932
    alternatives: {not_full_of_artistic_modes-at-nikon: 0.2443, not_really_no-at-canon: 0.2443, full_of_artistic_modes-at-sony: 0.0977, time-at-sony: 0.1205}
    source: compiled
    evidence: [camera-shop-0-000140#4, camera-shop-0-000278#11, camera-shop-0-000390#12]
  - rule: IF customer come_in_silver_2, topic closing THEN say no_unfortunately_this_one_is_not_available-at-canon
    support: 7
    probability: 0.5049
    alternatives: {thanks_2-at-sony: 0.3187, think_for_stopping-at-sony: 0.163, ll_3-at-sony: 0.0085, time-at-sony: 0.0049}
    source: compiled
    evidence: [camera-shop-0-000028#16, camera-shop-0-000285#15, camera-shop-0-000403#10]
  - rule: IF customer coolpix_a_dslr, topic closing THEN say no_it_is_not_a_dslr-at-nikon
    support: 13
    probability: 0.4434
    alternatives: {not_really_no-at-nikon: 0.0682, ll_3-at-sony: 0.4093, time-at-sony: 0.0607, thanks_2-at-sony: 0.0185}
    source: compiled
    evidence: [camera-shop-0-000057#8, camera-shop-0-000320#4, camera-shop-0-000425#6]
  - rule: IF customer can_i_get_this_nikon_in_black, topic closing THEN say available_in_black-at-nikon
    support: 12
    probability: 0.5075
    alternatives: {ll_3-at-sony: 0.3243, time-at-sony: 0.1258, thanks_2-at-sony: 0.0282, think_for_stopping-at-sony: 0.0143}
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want, topic closing THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 8
    probability: 0.3822
    alternatives: {canon_fully_manual_if_you_want-at-canon: 0.3345, thanks_2-at-sony: 0.1678, think_for_stopping-at-sony: 0.0845, time-at-sony: 0.0309}
    source: compiled
    evidence: [camera-shop-0-000007#27, camera-shop-0-000060#6, camera-shop-0-000238#20]
  - rule: IF customer able_to_do_long_exposures, topic closing THEN say want_the_canon_it_is_able-at-canon
    support: 5
    probability: 0.3151
    alternatives: {want_the_canon_it_is_able-at-sony: 0.3151, able_to_do_long_exposures_2-at-sony: 0.1891, time-at-sony: 0.0959, thanks_2-at-sony: 0.0847}
    source: compiled
    evidence: [camera-shop-0-000004#6, camera-shop-0-000147#7, camera-shop-0-000187#13]
  - rule: IF customer camera_come_in_silver, topic closing THEN say available_in_silver-at-nikon
    support: 7
    probability: 0.3745
    alternatives: {no_unfortunately_this_one_is_not_available-at-canon: 0.2675, available_in_silver-at-sony: 0.107, think_for_stopping-at-sony: 0.2419, ll_3-at-sony: 0.0091}
    source: compiled
    evidence: [camera-shop-0-000049#19, camera-shop-0-000526#24, camera-shop-0-000556#7]
  - rule: IF customer one_that_is_more_quite, topic closing THEN say canon_is_the_one-at-canon
    support: 9
    probability: 0.3231
    alternatives: {want_quite_cheap-at-nikon: 0.1436, sony_is_the_one-at-sony: 0.0718, thanks_2-at-sony: 0.3067, think_for_stopping-at-sony: 0.1547}
    source: compiled
    evidence: [camera-shop-0-000094#8, camera-shop-0-000184#8, camera-shop-0-000213#13]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic closing THEN say not_a_mirrorless_camera-at-canon
    support: 7
    probability: 0.3654
    alternatives: {not_really_no-at-canon: 0.1566, ll_3-at-sony: 0.3575, time-at-sony: 0.0608, thanks_2-at-sony: 0.0597}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer points, topic closing THEN say thanks_2-at-sony
    support: 2
    probability: 0.6499
    alternatives: {think_for_stopping-at-sony: 0.3319, ll_3-at-sony: 0.0142, time-at-sony: 0.004}
    source: compiled
    evidence: [camera-shop-0-000462#5, camera-shop-0-001688#22]
  - rule: IF customer what_colors_does_this_canon_come, topic closing THEN say no_not_available_in_lots-at-canon
    support: 9
    probability: 0.3681
    alternatives: {not_really_no-at-canon: 0.1636, ll_3-at-sony: 0.2732, time-at-sony: 0.1431, thanks_2-at-sony: 0.052}
    source: compiled
    evidence: [camera-shop-0-000094#13, camera-shop-0-000192#8, camera-shop-0-000556#20]
  - rule: IF customer white_sony, topic closing THEN say available_in_white-at-sony
    support: 10
    probability: 0.5116
    alternatives: {ll_3-at-sony: 0.2844, time-at-sony: 0.1828, thanks_2-at-sony: 0.0141, think_for_stopping-at-sony: 0.0071}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000082#6, camera-shop-0-000088#8]
  - rule: IF customer can_i_control_everything_manually_coolpix, topic closing THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 9
    probability: 0.446
    alternatives: {not_really_no-at-nikon: 0.0991, time-at-sony: 0.1526, thanks_2-at-sony: 0.1514, ll_3-at-sony: 0.1509}
    source: compiled
    evidence: [camera-shop-0-000464#3, camera-shop-0-000504#5, camera-shop-0-000539#7]
  - rule: IF customer can_could_tell_me_about, topic closing THEN say nikon_4-at-nikon
    support: 6
    probability: 0.3031
    alternatives: {sony_3-at-sony: 0.202, ll_3-at-sony: 0.2591, time-at-sony: 0.2203, thanks_2-at-sony: 0.0155}
    source: compiled
    evidence: [camera-shop-0-000075#7, camera-shop-0-000223#2, camera-shop-0-000595#3]
  - rule: IF customer something_equipped_with_many_autofocus_points, topic closing THEN say equipped_with_many_autofocus_points_sony-at-sony
    support: 5
    probability: 0.3748
    alternatives: {want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon: 0.2249, equipped_with_many_autofocus_points_sony-at-nikon: 0.1499, think_for_stopping-at-sony: 0.2491, ll_3-at-sony: 0.0013}
    source: compiled
    evidence: [camera-shop-0-000491#4, camera-shop-0-000510#6, camera-shop-0-001183#3]
  - rule: IF customer point_and_shoot_sony, topic closing THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 10
    probability: 0.4262
    alternatives: {not_really_no-at-sony: 0.0853, ll_3-at-sony: 0.3749, time-at-sony: 0.0984, thanks_2-at-sony: 0.0152}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000605#10, camera-shop-0-000866#7]
  - rule: IF customer purple, topic closing THEN say available_in_purple-at-nikon
    support: 9
    probability: 0.5077
    alternatives: {ll_3-at-sony: 0.3044, time-at-sony: 0.1449, thanks_2-at-sony: 0.0285, think_for_stopping-at-sony: 0.0145}
    source: compiled
    evidence: [camera-shop-0-000007#41, camera-shop-0-000026#13, camera-shop-0-000112#3]
  - rule: IF customer something_great_at_high_iso_instead, topic closing THEN say canon_is_the_one_that_is_great_at_high_iso-at-canon
    support: 6
    probability: 0.5158
    alternatives: {great_at_high_iso-at-canon: 0.2579, time-at-sony: 0.1126, thanks_2-at-sony: 0.0756, think_for_stopping-at-sony: 0.0382}
    source: compiled
    evidence: [camera-shop-0-000452#3, camera-shop-0-000455#4, camera-shop-0-000519#21]
  - rule: IF customer nikon_have_artistic_modes, topic closing THEN say not_full_of_artistic_modes-at-nikon
    support: 8
    probability: 0.6833
    alternatives: {not_really_no-at-nikon: 0.1708, time-at-sony: 0.0806, thanks_2-at-sony: 0.0433, think_for_stopping-at-sony: 0.0219}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer nikon_3, topic closing THEN say no_it_is_not_on_the_expensive_side-at-nikon
    support: 5
    probability: 0.3605
    alternatives: {one_is_not_on_the_expensive_side-at-nikon: 0.1442, thanks_2-at-sony: 0.3129, think_for_stopping-at-sony: 0.1598, ll_3-at-sony: 0.0225}
    source: compiled
    evidence: [camera-shop-0-000257#14]
  - rule: IF customer one_expensive_side, topic closing THEN say expensive_side-at-canon
    support: 5
    probability: 0.3717
    alternatives: {want_the_canon_it_is_on_the_expensive_side-at-canon: 0.3717, think_for_stopping-at-sony: 0.2429, ll_3-at-sony: 0.012, time-at-sony: 0.0017}
    source: compiled
    evidence: [camera-shop-0-000001#7, camera-shop-0-000088#21, camera-shop-0-000464#4]
  - rule: IF customer nikon_mirrorless, topic closing THEN say not_a_mirrorless_camera-at-nikon
    support: 9
    probability: 0.5962
    alternatives: {not_really_no-at-nikon: 0.265, time-at-sony: 0.0862, thanks_2-at-sony: 0.0349, think_for_stopping-at-sony: 0.0177}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer heavy, topic closing THEN say quite_heavy-at-canon
    support: 5
    probability: 0.5999
    alternatives: {no_unfortunately_this_one_quite_heavy-at-sony: 0.2399, time-at-sony: 0.1181, thanks_2-at-sony: 0.0279, think_for_stopping-at-sony: 0.0142}
    source: compiled
    evidence: [camera-shop-0-000170#7, camera-shop-0-000258#7, camera-shop-0-000680#12]
  - rule: IF customer how_heavy_is_the_canon, topic closing THEN say not_very_light-at-canon
    support: 6
    probability: 0.3912
    alternatives: {not_really_no-at-canon: 0.1304, ll_3-at-sony: 0.3685, time-at-sony: 0.0652, thanks_2-at-sony: 0.0447}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer canon_have_bulb, topic closing THEN say equipped_with_a_bulb-at-canon
    support: 10
    probability: 0.5087
    alternatives: {ll_3-at-sony: 0.4139, time-at-sony: 0.05, thanks_2-at-sony: 0.0182, think_for_stopping-at-sony: 0.0092}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer thank_i_ll_buy, topic closing THEN say ll_3-at-sony
    support: 9
    probability: 0.9229
    alternatives: {time-at-sony: 0.0748, thanks_2-at-sony: 0.0016, think_for_stopping-at-sony: 0.0007}
    source: compiled
    evidence: [camera-shop-0-000239#4, camera-shop-0-000577#4, camera-shop-0-001668#10]
  - rule: IF customer nikon_bulb, topic closing THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.5052
    alternatives: {thanks_2-at-sony: 0.1495, time-at-sony: 0.1487, ll_3-at-sony: 0.1186, think_for_stopping-at-sony: 0.078}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer thank_which, topic closing THEN say thanks_2-at-sony
    support: 10
    probability: 0.6521
    alternatives: {think_for_stopping-at-sony: 0.3333, ll_3-at-sony: 0.0008, time-at-sony: 0.0002}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer thank_about, topic closing THEN say thanks_2-at-sony
    support: 4
    probability: 0.4443
    alternatives: {time-at-sony: 0.3085, think_for_stopping-at-sony: 0.227, ll_3-at-sony: 0.0202}
    source: compiled
    evidence: [camera-shop-0-001520#34, camera-shop-0-001593#9, camera-shop-0-001862#8]
  - rule: IF customer one_that_is_more_full_modes, topic closing THEN say sony_is_the_one_that_is_full_modes-at-sony
    support: 6
    probability: 0.5204
    alternatives: {thanks_2-at-sony: 0.2656, think_for_stopping-at-sony: 0.134, ll_3-at-sony: 0.057, time-at-sony: 0.023}
    source: compiled
    evidence: [camera-shop-0-000194#12, camera-shop-0-000448#10, camera-shop-0-000581#18]
  - rule: IF customer camera_expensive, topic closing THEN say expensive_side-at-canon
    support: 6
    probability: 0.5041
    alternatives: {time-at-sony: 0.2584, thanks_2-at-sony: 0.121, think_for_stopping-at-sony: 0.0647, ll_3-at-sony: 0.0518}
    source: compiled
    evidence: [camera-shop-0-000061#5, camera-shop-0-000331#25, camera-shop-0-000404#17]
  - rule: IF customer sony_have_a_full_frame_sensor, topic closing THEN say not_a_full_frame_camera-at-sony
    support: 7
    probability: 0.4094
    alternatives: {not_really_no-at-sony: 0.117, ll_3-at-sony: 0.3745, time-at-sony: 0.0789, thanks_2-at-sony: 0.0203}
    source: compiled
    evidence: [camera-shop-0-000428#5, camera-shop-0-000546#3, camera-shop-0-000712#11]
  - rule: IF customer eos_cheap, topic closing THEN say not_quite_cheap-at-canon
    support: 5
    probability: 0.5074
    alternatives: {ll_3-at-sony: 0.2416, thanks_2-at-sony: 0.1495, think_for_stopping-at-sony: 0.0753, time-at-sony: 0.0262}
    source: compiled
    evidence: [camera-shop-0-000025#11, camera-shop-0-000429#4, camera-shop-0-000682#8]
  - rule: IF customer nikon_coolpix_come_in_pink, topic closing THEN say available_in_pink-at-nikon
    support: 8
    probability: 0.5196
    alternatives: {ll_3-at-sony: 0.2685, time-at-sony: 0.1906, thanks_2-at-sony: 0.0142, think_for_stopping-at-sony: 0.0072}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer you, topic closing THEN say thanks_2-at-sony
    support: 3
    probability: 0.6525
    alternatives: {think_for_stopping-at-sony: 0.3332, ll_3-at-sony: 0.0022, time-at-sony: 0.0013}
    source: compiled
    evidence: [camera-shop-0-001132#8]
  - rule: IF customer canon_eos_pricey, topic closing THEN say expensive_side-at-canon
    support: 7
    probability: 0.5065
    alternatives: {ll_3-at-sony: 0.366, thanks_2-at-sony: 0.062, time-at-sony: 0.034, think_for_stopping-at-sony: 0.0314}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000105#21, camera-shop-0-000750#5]
  - rule: IF customer how_much_is_this_canon, topic closing THEN say not_really_no-at-canon
    support: 5
    probability: 0.5126
    alternatives: {ll_3-at-sony: 0.2968, thanks_2-at-sony: 0.0806, time-at-sony: 0.0693, think_for_stopping-at-sony: 0.0407}
    source: compiled
    evidence: [camera-shop-0-000042#9, camera-shop-0-000849#5, camera-shop-0-001438#1]
  - rule: IF customer thanks, topic closing THEN say thanks_2-at-sony
    support: 3
    probability: 0.6522
    alternatives: {think_for_stopping-at-sony: 0.3334, time-at-sony: 0.0035, ll_3-at-sony: 0.0014}
    source: compiled
    evidence: [camera-shop-0-000829#9]
  - rule: IF customer thank_you_everyday_much, topic closing THEN say thanks_2-at-sony
    support: 3
    probability: 0.6521
    alternatives: {think_for_stopping-at-sony: 0.3333, time-at-sony: 0.0018, ll_3-at-sony: 0.0009}
    source: compiled
    evidence: [camera-shop-0-000819#23]
  - rule: IF customer ll_think_over, topic closing THEN say time-at-sony
    support: 5
    probability: 0.942
    alternatives: {ll_3-at-sony: 0.0575, thanks_2-at-sony: 0.0004, think_for_stopping-at-sony: 0.0001}
    source: compiled
    evidence: [camera-shop-0-000588#13]
  - rule: IF customer sony_come_in_black, topic closing THEN say available_in_black-at-sony
    support: 5
    probability: 0.5086
    alternatives: {ll_3-at-sony: 0.2545, time-at-sony: 0.1857, thanks_2-at-sony: 0.034, think_for_stopping-at-sony: 0.0172}
    source: compiled
    evidence: [camera-shop-0-000086#19, camera-shop-0-000134#2, camera-shop-0-000194#21]
  - rule: IF silence, topic closing THEN say wait-at-counter
    support: 4387
    probability: 0.6743
    alternatives: {thanks_2-at-sony: 0.003, time-at-sony: 0.0029, ll_3-at-sony: 0.0026, think_for_stopping-at-sony: 0.0015}
    source: compiled
    evidence: [camera-shop-0-000000#10, camera-shop-0-000004#12, camera-shop-0-000006#13]
  - rule: IF unknown, topic closing THEN say thanks_2-at-sony
    support: 138
    probability: 0.3626
    alternatives: {time-at-sony: 0.2726, think_for_stopping-at-sony: 0.1853, ll_3-at-sony: 0.1705}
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
    support: 380
    probability: 0.2288
    alternatives: {thanks_2-at-sony: 0.2209, thanks_2-at-nikon: 0.209, let_me_know-at-middle: 0.1731, let_me_know-at-counter: 0.1682}
    source: compiled
    evidence: [camera-shop-0-000001#10, camera-shop-0-000002#11, camera-shop-0-000003#5]
  - rule: IF customer hi_or_hello, topic opening THEN say can_i_help-at-middle
    support: 1076
    probability: 0.5958
    alternatives: {what-at-middle: 0.1911, how_cats_i_help-at-middle: 0.184, all_no-at-middle: 0.0197, nikon_the_sony-at-middle: 0.0095}
    source: compiled
    evidence: [camera-shop-0-000000#1, camera-shop-0-000001#1, camera-shop-0-000002#1]
  - rule: IF customer think_about, topic opening THEN say time-at-canon
    support: 258
    probability: 0.2543
    alternatives: {time-at-sony: 0.2287, time-at-nikon: 0.2248, let-at-middle: 0.172, nikon_the_sony-at-middle: 0.1202}
    source: compiled
    evidence: [camera-shop-0-000008#1]
  - rule: IF customer huh_or_see, topic opening THEN say anything_else-at-canon
    support: 200
    probability: 0.2423
    alternatives: {anything_else-at-sony: 0.2216, anything_else-at-nikon: 0.2168, let-at-middle: 0.199, nikon_the_sony-at-middle: 0.1202}
    source: compiled
    evidence: [camera-shop-0-000001#2, camera-shop-0-000168#2, camera-shop-0-000168#3]
  - rule: IF customer camera, topic opening THEN say nikon_the_sony-at-middle
    support: 487
    probability: 0.689
    alternatives: {what-at-middle: 0.1851, let_me_know-at-middle: 0.0437, let_me_know-at-counter: 0.0417, let-at-middle: 0.0405}
    source: compiled
    evidence: [camera-shop-0-000000#2, camera-shop-0-000002#3, camera-shop-0-000006#3]
  - rule: IF customer about_the_nikon, topic opening THEN say nikon_4-at-nikon
    support: 277
    probability: 0.5269
    alternatives: {nikon_the_sony-at-middle: 0.2199, what-at-middle: 0.155, can_i_help-at-middle: 0.0541, let-at-middle: 0.0441}
    source: compiled
    evidence: [camera-shop-0-000003#3, camera-shop-0-000006#4, camera-shop-0-000017#1]
  - rule: IF customer tell_me_about, topic opening THEN say canon_it_is_a_great_camera-at-canon
    support: 287
    probability: 0.5263
    alternatives: {nikon_the_sony-at-middle: 0.2269, what-at-middle: 0.1676, can_i_help-at-middle: 0.0529, let-at-middle: 0.0264}
    source: compiled
    evidence: [camera-shop-0-000000#3, camera-shop-0-000028#15, camera-shop-0-000029#2]
  - rule: IF customer about_the_sony, topic opening THEN say sony_3-at-sony
    support: 249
    probability: 0.5293
    alternatives: {nikon_the_sony-at-middle: 0.2233, what-at-middle: 0.1591, can_i_help-at-middle: 0.056, let-at-middle: 0.0324}
    source: compiled
    evidence: [camera-shop-0-000001#6, camera-shop-0-000004#8, camera-shop-0-000008#4]
  - rule: IF customer point_and_shoot, topic opening THEN say point_and_shoot_camera-at-nikon
    support: 71
    probability: 0.2445
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-sony: 0.2377, no_it_is_not_a_point_and_shoot_camera-at-canon: 0.1584, not_really_no-at-sony: 0.1412, let-at-middle: 0.2182}
    source: compiled
    evidence: [camera-shop-0-001655#4]
  - rule: IF customer how_autofocus, topic opening THEN say equipped_with_many_autofocus_points-at-nikon
    support: 68
    probability: 0.2431
    alternatives: {not_equipped_with_many_autofocus_points-at-canon: 0.2216, equipped_with_many_autofocus_points-at-sony: 0.2109, not_really_no-at-canon: 0.1537, nikon_the_sony-at-middle: 0.1706}
    source: compiled
    evidence: [camera-shop-0-000004#4, camera-shop-0-000005#10, camera-shop-0-000007#13]
  - rule: IF customer retouch, topic opening THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 64
    probability: 0.2537
    alternatives: {no_not_equipped_with_glamour_retouch-at-canon: 0.2021, no_not_equipped_with_glamour_retouch-at-sony: 0.1982, not_really_no-at-canon: 0.1229, can_i_help-at-middle: 0.2231}
    source: compiled
    evidence: [camera-shop-0-000739#1, camera-shop-0-000846#1, camera-shop-0-000987#1]
  - rule: IF customer expensive_or_frame, topic opening THEN say can_i_help-at-middle
    support: 10
    probability: 0.3443
    alternatives: {let-at-middle: 0.266, what-at-middle: 0.1556, nikon_the_sony-at-middle: 0.1276, how_cats_i_help-at-middle: 0.1064}
    source: compiled
    evidence: [camera-shop-0-000150#2, camera-shop-0-000348#2, camera-shop-0-000468#1]
  - rule: IF customer how_is_the_iso, topic opening THEN say great_at_high_iso-at-canon
    support: 63
    probability: 0.3035
    alternatives: {not_great_at_high_iso-at-sony: 0.1879, not_great_at_high_iso-at-nikon: 0.1445, not_really_no-at-sony: 0.1253, nikon_the_sony-at-middle: 0.2389}
    source: compiled
    evidence: [camera-shop-0-000221#3, camera-shop-0-001563#1]
  - rule: IF customer ll, topic opening THEN say ll_3-at-canon
    support: 150
    probability: 0.5382
    alternatives: {let-at-middle: 0.2516, what-at-counter: 0.091, let_s_have_a_look-at-middle: 0.0768, thing_2-at-middle: 0.0424}
    source: compiled
    evidence: [camera-shop-0-000008#9, camera-shop-0-000009#12, camera-shop-0-000034#4]
  - rule: IF customer thank_would_or_high_or_osaka, topic opening THEN say can_i_help-at-middle
    support: 30
    probability: 0.481
    alternatives: {what-at-middle: 0.1787, how_cats_i_help-at-middle: 0.1485, let-at-middle: 0.1055, nikon_the_sony-at-middle: 0.082}
    source: compiled
    evidence: [camera-shop-0-000004#1, camera-shop-0-000015#1, camera-shop-0-000077#3]
  - rule: IF customer ll_2, topic opening THEN say ll_3-at-nikon
    support: 161
    probability: 0.5754
    alternatives: {let-at-middle: 0.1827, can_i_help-at-middle: 0.1171, what-at-counter: 0.0689, let_s_have_a_look-at-middle: 0.0558}
    source: compiled
    evidence: [camera-shop-0-000605#1, camera-shop-0-000776#1]
  - rule: IF customer artistic_modes, topic opening THEN say not_full_of_artistic_modes-at-nikon
    support: 53
    probability: 0.2987
    alternatives: {full_of_artistic_modes-at-sony: 0.1972, not_full_of_artistic_modes-at-canon: 0.1746, not_really_no-at-canon: 0.1183, nikon_the_sony-at-middle: 0.2112}
    source: compiled
    evidence: [camera-shop-0-000001#8, camera-shop-0-000007#34, camera-shop-0-000014#4]
  - rule: IF customer having_a_look_around, topic opening THEN say let_me_know-at-middle
    support: 129
    probability: 0.3857
    alternatives: {let_me_know-at-counter: 0.3776, all_no-at-middle: 0.1432, what-at-middle: 0.0664, nikon_the_sony-at-middle: 0.0272}
    source: compiled
    evidence: [camera-shop-0-000009#2, camera-shop-0-000012#3, camera-shop-0-000016#2]
  - rule: IF customer excuse_or_snapshots, topic opening THEN say can_i_help-at-middle
    support: 28
    probability: 0.3002
    alternatives: {let-at-middle: 0.1642, what-at-middle: 0.1218, how_cats_i_help-at-middle: 0.0927, nikon_the_sony-at-middle: 0.0722}
    source: compiled
    evidence: [camera-shop-0-000070#2, camera-shop-0-000135#2, camera-shop-0-000204#2]
  - rule: IF customer can_long_exposure, topic opening THEN say no_it_is_not_able-at-nikon
    support: 49
    probability: 0.2711
    alternatives: {able_to_do_long_exposures_2-at-sony: 0.2489, able_to_do_long_exposures_2-at-canon: 0.2268, let-at-middle: 0.1737, what-at-middle: 0.0796}
    source: compiled
    evidence: [camera-shop-0-000028#9, camera-shop-0-000044#4, camera-shop-0-000058#9]
  - rule: IF customer come_in_purple, topic opening THEN say available_in_purple-at-nikon
    support: 38
    probability: 0.2353
    alternatives: {not_available_in_purple-at-canon: 0.2353, not_available_in_purple-at-sony: 0.1919, not_really_no-at-sony: 0.1114, can_i_help-at-middle: 0.2262}
    source: compiled
    evidence: [camera-shop-0-001204#1, camera-shop-0-001384#1, camera-shop-0-001712#3]
  - rule: IF customer idea_yet_or_hard_to_say, topic opening THEN say let-at-middle
    support: 61
    probability: 0.4593
    alternatives: {let_s_have_a_look-at-middle: 0.1404, what-at-counter: 0.1394, thing_2-at-middle: 0.0785, sure_i_have_just_the_think-at-middle: 0.0602}
    source: compiled
    evidence: [camera-shop-0-000122#3, camera-shop-0-000169#2, camera-shop-0-000216#3]
  - rule: IF customer buy, topic opening THEN say ll_3-at-sony
    support: 128
    probability: 0.5437
    alternatives: {let-at-middle: 0.2465, what-at-counter: 0.0926, let_s_have_a_look-at-middle: 0.0755, thing_2-at-middle: 0.0416}
    source: compiled
    evidence: [camera-shop-0-000006#11, camera-shop-0-000016#26, camera-shop-0-000051#9]
  - rule: IF customer one_or_weigh_a_lot, topic opening THEN say not_really_no-at-nikon
    support: 48
    probability: 0.3582
    alternatives: {no_it_is_not_quite_heavy-at-nikon: 0.1045, nikon_the_sony-at-middle: 0.2905, let-at-middle: 0.1535, what-at-middle: 0.0932}
    source: compiled
    evidence: [camera-shop-0-000884#4, camera-shop-0-001575#4]
  - rule: IF customer preset_modes, topic opening THEN say full_of_preset_modes-at-sony
    support: 45
    probability: 0.2977
    alternatives: {full_of_preset_modes-at-nikon: 0.2845, not_really_no-at-canon: 0.1125, no_not_full_of_preset-at-canon: 0.1059, nikon_the_sony-at-middle: 0.1995}
    source: compiled
    evidence: [camera-shop-0-000006#6, camera-shop-0-000026#5, camera-shop-0-000049#6]
  - rule: IF customer full_manual_control, topic opening THEN say fully_manual_if_you_want-at-canon
    support: 45
    probability: 0.2843
    alternatives: {no_not_fully_manual_if_you_want-at-nikon: 0.278, fully_manual_if_you_want-at-sony: 0.2401, let_s_have_a_look-at-middle: 0.0996, what-at-counter: 0.098}
    source: compiled
    evidence: [camera-shop-0-001562#2, camera-shop-0-001905#2]
  - rule: IF customer come_in_pink, topic opening THEN say available_in_pink-at-nikon
    support: 38
    probability: 0.2729
    alternatives: {no_it_is_not_available_in_pink-at-canon: 0.2154, no_it_is_not_available_in_pink-at-sony: 0.1723, not_really_no-at-sony: 0.1078, nikon_the_sony-at-middle: 0.2316}
    source: compiled
    evidence: [camera-shop-0-000969#4, camera-shop-0-001959#4]
  - rule: IF customer scene_modes, topic opening THEN say no_not_full_of_preset-at-canon
    support: 45
    probability: 0.2858
    alternatives: {full_of_preset_modes-at-sony: 0.2096, full_of_preset_modes-at-nikon: 0.2033, nikon_the_sony-at-middle: 0.1764, let-at-middle: 0.1249}
    source: compiled
    evidence: [camera-shop-0-000007#20, camera-shop-0-000022#23, camera-shop-0-000028#5]
  - rule: IF customer red, topic opening THEN say not_available_in_red-at-canon
    support: 27
    probability: 0.2342
    alternatives: {available_in_red-at-nikon: 0.2082, not_available_in_red-at-sony: 0.2082, not_really_no-at-canon: 0.1301, let-at-middle: 0.2194}
    source: compiled
    evidence: [camera-shop-0-000007#32, camera-shop-0-000042#17, camera-shop-0-000049#17]
  - rule: IF customer silver_one, topic opening THEN say available_in_silver-at-sony
    support: 34
    probability: 0.2684
    alternatives: {available_in_silver-at-nikon: 0.2368, no_unfortunately_this_one_is_not_available-at-canon: 0.1973, nikon_the_sony-at-middle: 0.1738, let-at-middle: 0.1237}
    source: compiled
    evidence: [camera-shop-0-000007#8, camera-shop-0-000007#26, camera-shop-0-000022#21]
  - rule: IF customer full_frame_sensor, topic opening THEN say not_a_full_frame_camera-at-sony
    support: 36
    probability: 0.3036
    alternatives: {not_a_full_frame_camera-at-nikon: 0.1771, full_frame_camera-at-canon: 0.1518, nikon_the_sony-at-middle: 0.2443, let-at-middle: 0.1232}
    source: compiled
    evidence: [camera-shop-0-000102#5]
  - rule: IF customer come_in_white, topic opening THEN say not_available_in_white-at-nikon
    support: 32
    probability: 0.3165
    alternatives: {not_available_in_white-at-canon: 0.178, available_in_white-at-sony: 0.1582, not_really_no-at-canon: 0.1088, nikon_the_sony-at-middle: 0.2385}
    source: compiled
    evidence: [camera-shop-0-000029#11, camera-shop-0-000045#14, camera-shop-0-000108#3]
  - rule: IF customer manual_control, topic opening THEN say fully_manual_if_you_want-at-sony
    support: 35
    probability: 0.2807
    alternatives: {fully_manual_if_you_want-at-canon: 0.1925, not_really_no-at-nikon: 0.1925, no_not_fully_manual_if_you_want-at-nikon: 0.0882, nikon_the_sony-at-middle: 0.2461}
    source: compiled
    evidence: [camera-shop-0-000005#6, camera-shop-0-000049#4, camera-shop-0-000091#6]
  - rule: IF customer canon_eos, topic opening THEN say expensive_side-at-canon
    support: 12
    probability: 0.3309
    alternatives: {available_in_black-at-canon: 0.1379, nikon_the_sony-at-middle: 0.2562, let-at-middle: 0.1678, what-at-middle: 0.1073}
    source: compiled
    evidence: [camera-shop-0-000002#7, camera-shop-0-000094#10, camera-shop-0-000094#12]
  - rule: IF customer how_heavy, topic opening THEN say light_2-at-sony
    support: 30
    probability: 0.3261
    alternatives: {light_2-at-nikon: 0.2391, not_really_no-at-canon: 0.1522, not_very_light-at-canon: 0.1196, what-at-middle: 0.1335}
    source: compiled
    evidence: [camera-shop-0-000437#4]
  - rule: IF customer dslr_camera, topic opening THEN say no_it_is_not_a_dslr-at-sony
    support: 20
    probability: 0.234
    alternatives: {not_really_no-at-sony: 0.2223, no_it_is_not_a_dslr-at-nikon: 0.1989, dslr_2-at-canon: 0.1638, nikon_the_sony-at-middle: 0.181}
    source: compiled
    evidence: [camera-shop-0-000879#1, camera-shop-0-001649#1]
  - rule: IF customer sony, topic opening THEN say not_really_no-at-sony
    support: 10
    probability: 0.2774
    alternatives: {no_not_equipped_with_glamour_retouch-at-sony: 0.2496, let-at-middle: 0.2453, nikon_the_sony-at-middle: 0.1509, let_s_have_a_look-at-middle: 0.0767}
    source: compiled
    evidence: [camera-shop-0-000009#11, camera-shop-0-000010#5, camera-shop-0-000099#7]
  - rule: IF customer modes, topic opening THEN say not_really_no-at-canon
    support: 34
    probability: 0.3953
    alternatives: {full_of_preset_modes-at-nikon: 0.1628, full_of_preset_modes-at-sony: 0.1047, no_not_full_of_preset-at-canon: 0.0931, can_i_help-at-middle: 0.2442}
    source: compiled
    evidence: [camera-shop-0-000720#1, camera-shop-0-001704#2, camera-shop-0-001873#1]
  - rule: IF customer how_much, topic opening THEN say quite_cheap-at-nikon
    support: 21
    probability: 0.2572
    alternatives: {not_quite_cheap-at-canon: 0.1837, quite_cheap-at-sony: 0.1714, not_really_no-at-canon: 0.1469, nikon_the_sony-at-middle: 0.2407}
    source: compiled
    evidence: [camera-shop-0-000022#25, camera-shop-0-000031#8, camera-shop-0-000053#13]
  - rule: IF customer black, topic opening THEN say available_in_black-at-canon
    support: 34
    probability: 0.2856
    alternatives: {available_in_black-at-nikon: 0.2436, available_in_black-at-sony: 0.126, nikon_the_sony-at-middle: 0.2257, let-at-middle: 0.119}
    source: compiled
    evidence: [camera-shop-0-000022#11, camera-shop-0-000022#16, camera-shop-0-000105#16]
  - rule: IF customer how_much_2, topic opening THEN say quite_cheap-at-sony
    support: 29
    probability: 0.2715
    alternatives: {not_quite_cheap-at-canon: 0.1778, not_really_no-at-canon: 0.1497, quite_cheap-at-nikon: 0.1404, let-at-middle: 0.2605}
    source: compiled
    evidence: [camera-shop-0-001707#2]
  - rule: IF customer mirrorless, topic opening THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.2393
    alternatives: {not_a_mirrorless_camera-at-nikon: 0.2267, not_a_mirrorless_camera-at-canon: 0.1889, not_really_no-at-canon: 0.1512, let-at-middle: 0.1939}
    source: compiled
    evidence: [camera-shop-0-001420#1]
  - rule: IF customer pricey, topic opening THEN say expensive_side-at-canon
    support: 21
    probability: 0.3231
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.2, one_is_not_on_the_expensive_side-at-sony: 0.1385, no_it_is_not_on_the_expensive_side-at-sony: 0.1231, nikon_the_sony-at-middle: 0.1701}
    source: compiled
    evidence: [camera-shop-0-001428#1, camera-shop-0-001448#1]
  - rule: IF customer full_frame, topic opening THEN say full_frame_camera-at-canon
    support: 22
    probability: 0.3235
    alternatives: {not_a_full_frame_camera-at-nikon: 0.1912, not_really_no-at-nikon: 0.1912, not_a_full_frame_camera-at-sony: 0.1176, what-at-middle: 0.1248}
    source: compiled
    evidence: [camera-shop-0-000560#3]
  - rule: IF customer high_iso, topic opening THEN say not_great_at_high_iso-at-sony
    support: 26
    probability: 0.3462
    alternatives: {not_really_no-at-sony: 0.1465, great_at_high_iso-at-canon: 0.1198, not_great_at_high_iso-at-nikon: 0.1198, nikon_the_sony-at-middle: 0.2675}
    source: compiled
    evidence: [camera-shop-0-000005#8, camera-shop-0-000007#7, camera-shop-0-000053#9]
  - rule: IF customer control_manually_on_the_canon, topic opening THEN say fully_manual_if_you_want-at-canon
    support: 40
    probability: 0.4834
    alternatives: {fully_manual_if_you_want-at-sony: 0.1329, nikon_the_sony-at-middle: 0.1938, let-at-middle: 0.1316, what-at-middle: 0.0583}
    source: compiled
    evidence: [camera-shop-0-000025#9, camera-shop-0-000027#2, camera-shop-0-000037#7]
  - rule: IF customer modes_on_the_nikon, topic opening THEN say full_of_preset_modes-at-nikon
    support: 57
    probability: 0.6054
    alternatives: {nikon_the_sony-at-middle: 0.1474, what-at-middle: 0.0931, let-at-middle: 0.0876, can_i_help-at-middle: 0.0665}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer come_in_different_colors, topic opening THEN say available_in_lots_of_colors-at-nikon
    support: 22
    probability: 0.3268
    alternatives: {no_not_available_in_lots-at-canon: 0.1634, no_not_available_in_lots-at-sony: 0.1188, not_really_no-at-canon: 0.0891, can_i_help-at-middle: 0.3019}
    source: compiled
    evidence: [camera-shop-0-001074#1]
  - rule: IF customer nikon_a_point_and_shoot, topic opening THEN say point_and_shoot_camera-at-nikon
    support: 53
    probability: 0.6361
    alternatives: {let-at-middle: 0.1752, let_me_know-at-middle: 0.065, let_me_know-at-counter: 0.0635, let_s_have_a_look-at-middle: 0.0602}
    source: compiled
    evidence: [camera-shop-0-000007#24, camera-shop-0-000025#8, camera-shop-0-000054#5]
  - rule: IF customer modes_on_the_sony, topic opening THEN say full_of_preset_modes-at-sony
    support: 47
    probability: 0.5737
    alternatives: {nikon_the_sony-at-middle: 0.1604, let-at-middle: 0.1116, what-at-middle: 0.0962, can_i_help-at-middle: 0.058}
    source: compiled
    evidence: [camera-shop-0-000069#4, camera-shop-0-000082#7, camera-shop-0-000137#2]
  - rule: IF customer iso_on_this_canon, topic opening THEN say great_at_high_iso-at-canon
    support: 48
    probability: 0.5896
    alternatives: {nikon_the_sony-at-middle: 0.2114, let-at-middle: 0.1017, what-at-middle: 0.0631, let_s_have_a_look-at-middle: 0.0343}
    source: compiled
    evidence: [camera-shop-0-000019#2, camera-shop-0-000039#3, camera-shop-0-000045#8]
  - rule: IF customer can_long_exposure_canon, topic opening THEN say able_to_do_long_exposures_2-at-canon
    support: 40
    probability: 0.5454
    alternatives: {nikon_the_sony-at-middle: 0.227, let-at-middle: 0.1263, what-at-middle: 0.0629, let_s_have_a_look-at-middle: 0.0385}
    source: compiled
    evidence: [camera-shop-0-000049#8, camera-shop-0-000102#6, camera-shop-0-000117#11]
  - rule: IF customer one, topic opening THEN say not_full_of_artistic_modes-at-canon
    support: 12
    probability: 0.255
    alternatives: {full_of_artistic_modes-at-sony: 0.2337, not_really_no-at-canon: 0.17, not_full_of_artistic_modes-at-nikon: 0.1274, nikon_the_sony-at-middle: 0.2139}
    source: compiled
    evidence: [camera-shop-0-000079#4, camera-shop-0-000130#5, camera-shop-0-000187#16]
  - rule: IF customer light, topic opening THEN say not_very_light-at-canon
    support: 19
    probability: 0.342
    alternatives: {not_really_no-at-canon: 0.144, light_2-at-nikon: 0.09, light_2-at-sony: 0.09, nikon_the_sony-at-middle: 0.3339}
    source: compiled
    evidence: [camera-shop-0-000342#3]
  - rule: IF customer can_this_do_bulb, topic opening THEN say equipped_with_a_bulb-at-canon
    support: 21
    probability: 0.3444
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1476, not_really_no-at-sony: 0.1476, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.1148, let-at-middle: 0.2456}
    source: compiled
    evidence: [camera-shop-0-000011#4, camera-shop-0-000144#26, camera-shop-0-000177#12]
  - rule: IF customer iso_on_the_nikon, topic opening THEN say not_great_at_high_iso-at-nikon
    support: 39
    probability: 0.4705
    alternatives: {not_really_no-at-nikon: 0.1448, nikon_the_sony-at-middle: 0.2022, let-at-middle: 0.1216, what-at-middle: 0.0609}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer can_it_do_long_exposure, topic opening THEN say able_to_do_long_exposures_2-at-sony
    support: 35
    probability: 0.5677
    alternatives: {can_i_help-at-middle: 0.1836, let-at-middle: 0.1064, what-at-middle: 0.077, nikon_the_sony-at-middle: 0.0652}
    source: compiled
    evidence: [camera-shop-0-000295#1]
  - rule: IF customer black_2, topic opening THEN say available_in_black-at-sony
    support: 18
    probability: 0.396
    alternatives: {available_in_black-at-canon: 0.154, available_in_black-at-nikon: 0.088, nikon_the_sony-at-middle: 0.239, let-at-middle: 0.1231}
    source: compiled
    evidence: [camera-shop-0-000005#11, camera-shop-0-000031#10, camera-shop-0-000066#7]
  - rule: IF customer one_of_those_mirrorless_cameras, topic opening THEN say mirrorless_camera-at-sony
    support: 17
    probability: 0.3273
    alternatives: {not_really_no-at-nikon: 0.2118, not_a_mirrorless_camera-at-nikon: 0.0963, nikon_the_sony-at-middle: 0.2322, let-at-middle: 0.1323}
    source: compiled
    evidence: [camera-shop-0-000006#10, camera-shop-0-000009#8, camera-shop-0-000022#12]
  - rule: IF customer how_autofocus_on_the_nikon, topic opening THEN say equipped_with_many_autofocus_points-at-nikon
    support: 40
    probability: 0.5811
    alternatives: {can_i_help-at-middle: 0.1801, what-at-middle: 0.0995, nikon_the_sony-at-middle: 0.0846, how_cats_i_help-at-middle: 0.0547}
    source: compiled
    evidence: [camera-shop-0-000000#4, camera-shop-0-000115#4, camera-shop-0-000118#3]
  - rule: IF customer what_colors_come, topic opening THEN say no_not_available_in_lots-at-sony
    support: 13
    probability: 0.298
    alternatives: {not_really_no-at-sony: 0.2521, available_in_lots_of_colors-at-nikon: 0.2063, no_not_available_in_lots-at-canon: 0.0917, let-at-middle: 0.1519}
    source: compiled
    evidence: [camera-shop-0-000048#6, camera-shop-0-000088#15, camera-shop-0-000105#14]
  - rule: IF customer alpha, topic opening THEN say full_of_artistic_modes-at-sony
    support: 28
    probability: 0.5255
    alternatives: {can_i_help-at-middle: 0.264, what-at-middle: 0.0961, how_cats_i_help-at-middle: 0.0815, let-at-middle: 0.0328}
    source: compiled
    evidence: [camera-shop-0-000843#1]
  - rule: IF customer one_that_is_more_available, topic opening THEN say sony_it_is_available-at-sony
    support: 20
    probability: 0.335
    alternatives: {nikon_it_is_available-at-nikon: 0.1843, nikon_the_sony-at-middle: 0.3312, what-at-middle: 0.0908, let-at-middle: 0.0588}
    source: compiled
    evidence: [camera-shop-0-000025#4, camera-shop-0-000077#19, camera-shop-0-000223#4]
  - rule: IF customer nikon_retouching, topic opening THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 35
    probability: 0.5582
    alternatives: {nikon_the_sony-at-middle: 0.251, let_me_shot-at-middle: 0.0681, let-at-middle: 0.0615, what-at-middle: 0.0612}
    source: compiled
    evidence: [camera-shop-0-000056#7, camera-shop-0-000197#12, camera-shop-0-000199#4]
  - rule: IF customer full_frame_canon, topic opening THEN say full_frame_camera-at-canon
    support: 31
    probability: 0.583
    alternatives: {can_i_help-at-middle: 0.196, let-at-middle: 0.0897, what-at-middle: 0.0707, how_cats_i_help-at-middle: 0.0606}
    source: compiled
    evidence: [camera-shop-0-001186#1]
  - rule: IF customer tell_me_about_2, topic opening THEN say sony_3-at-sony
    support: 15
    probability: 0.357
    alternatives: {canon_it_is_a_great_camera-at-canon: 0.1666, nikon_4-at-nikon: 0.1428, can_i_help-at-middle: 0.1975, let-at-middle: 0.1361}
    source: compiled
    evidence: [camera-shop-0-001453#1, camera-shop-0-001914#2, camera-shop-0-001937#1]
  - rule: IF customer canon, topic opening THEN say not_full_of_artistic_modes-at-canon
    support: 29
    probability: 0.5399
    alternatives: {not_really_no-at-canon: 0.1117, let-at-middle: 0.1488, nikon_the_sony-at-middle: 0.1296, what-at-middle: 0.0701}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer something_dslr_instead, topic opening THEN say nikon_it_is_available-at-nikon
    support: 14
    probability: 0.4154
    alternatives: {sony_is_the_one-at-sony: 0.1186, want_the_canon-at-canon: 0.1186, can_i_help-at-middle: 0.2361, let-at-middle: 0.1113}
    source: compiled
    evidence: [camera-shop-0-000971#1]
  - rule: IF customer nikon_2, topic opening THEN say quite_cheap-at-nikon
    support: 26
    probability: 0.6126
    alternatives: {nikon_the_sony-at-middle: 0.1499, let-at-middle: 0.1382, what-at-counter: 0.0575, what-at-middle: 0.0419}
    source: compiled
    evidence: [camera-shop-0-000081#3, camera-shop-0-000136#3, camera-shop-0-000158#4]
  - rule: IF customer black_camera, topic opening THEN say available_in_black-at-nikon
    support: 8
    probability: 0.25
    alternatives: {available_in_black-at-canon: 0.1562, available_in_black-at-sony: 0.1562, available_in_red-at-nikon: 0.1562, let-at-middle: 0.1909}
    source: compiled
    evidence: [camera-shop-0-000002#6, camera-shop-0-000007#12, camera-shop-0-000194#13]
  - rule: IF customer how_much_3, topic opening THEN say quite_cheap-at-sony
    support: 32
    probability: 0.5847
    alternatives: {let-at-middle: 0.2293, what-at-counter: 0.0757, let_s_have_a_look-at-middle: 0.0698, thing_2-at-middle: 0.0405}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_easy_to_just_point, topic opening THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 25
    probability: 0.4896
    alternatives: {not_really_no-at-canon: 0.1958, let-at-middle: 0.1629, nikon_the_sony-at-middle: 0.0954, let_me_know-at-middle: 0.0562}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer sony_2, topic opening THEN say light_2-at-sony
    support: 22
    probability: 0.5399
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-sony: 0.0736, nikon_the_sony-at-middle: 0.2054, let-at-middle: 0.1145, what-at-middle: 0.0665}
    source: compiled
    evidence: [camera-shop-0-000000#7, camera-shop-0-000054#4, camera-shop-0-000081#7]
  - rule: IF customer bulb_mode, topic opening THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.2757
    alternatives: {not_really_no-at-sony: 0.2068, equipped_with_a_bulb-at-canon: 0.1723, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1723, let-at-middle: 0.1728}
    source: compiled
    evidence: [camera-shop-0-000027#3, camera-shop-0-000086#26, camera-shop-0-000105#10]
  - rule: IF customer one_that_is_more_available_2, topic opening THEN say nikon_it_is_available-at-nikon
    support: 26
    probability: 0.5572
    alternatives: {nikon_the_sony-at-middle: 0.3018, what-at-middle: 0.0773, let-at-middle: 0.0481, let_s_have_a_look-at-middle: 0.0157}
    source: compiled
    evidence: [camera-shop-0-000007#17, camera-shop-0-000049#15, camera-shop-0-000067#8]
  - rule: IF customer how_autofocus_sony, topic opening THEN say equipped_with_many_autofocus_points-at-sony
    support: 28
    probability: 0.6197
    alternatives: {can_i_help-at-middle: 0.1543, let-at-middle: 0.0856, what-at-middle: 0.0822, nikon_the_sony-at-middle: 0.0582}
    source: compiled
    evidence: [camera-shop-0-000040#7, camera-shop-0-000047#3, camera-shop-0-000108#10]
  - rule: IF customer camera_mirrorless, topic opening THEN say can_i_help-at-middle
    support: 6
    probability: 0.5855
    alternatives: {what-at-middle: 0.1908, how_cats_i_help-at-middle: 0.1819, nikon_the_sony-at-middle: 0.0219, all_no-at-middle: 0.0199}
    source: compiled
    evidence: [camera-shop-0-000138#1, camera-shop-0-000376#1, camera-shop-0-000494#1]
  - rule: IF customer thank_2, topic opening THEN say can_i_help-at-middle
    support: 2
    probability: 0.3692
    alternatives: {what-at-middle: 0.1729, let_me_know-at-middle: 0.159, let_me_know-at-counter: 0.1554, nikon_the_sony-at-middle: 0.1435}
    source: compiled
    evidence: [camera-shop-0-000050#2, camera-shop-0-000772#1, camera-shop-0-000950#2]
  - rule: IF customer much, topic opening THEN say thanks_2-at-sony
    support: 13
    probability: 0.3038
    alternatives: {thanks_2-at-nikon: 0.2337, thanks_2-at-canon: 0.0934, let_me_know-at-middle: 0.1871, let_me_know-at-counter: 0.1819}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000160#12, camera-shop-0-000166#12]
  - rule: IF customer bulb_exposures, topic opening THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 12
    probability: 0.3656
    alternatives: {equipped_with_a_bulb-at-canon: 0.2133, not_really_no-at-sony: 0.0914, nikon_the_sony-at-middle: 0.2397, let-at-middle: 0.09}
    source: compiled
    evidence: [camera-shop-0-000244#9, camera-shop-0-000245#5, camera-shop-0-000320#8]
  - rule: IF customer canon_weigh_a_lot, topic opening THEN say quite_heavy-at-canon
    support: 19
    probability: 0.5483
    alternatives: {can_i_help-at-middle: 0.2512, what-at-middle: 0.0924, how_cats_i_help-at-middle: 0.0776, nikon_the_sony-at-middle: 0.0305}
    source: compiled
    evidence: [camera-shop-0-001260#1]
  - rule: IF customer one_do_long_exposure, topic opening THEN say able_to_do_long_exposures_2-at-sony
    support: 12
    probability: 0.3701
    alternatives: {able_to_do_long_exposures_2-at-canon: 0.2159, nikon_the_sony-at-middle: 0.2159, let-at-middle: 0.1363, what-at-middle: 0.0618}
    source: compiled
    evidence: [camera-shop-0-000026#4, camera-shop-0-000054#6, camera-shop-0-000062#20]
  - rule: IF customer dslr, topic opening THEN say dslr_2-at-canon
    support: 11
    probability: 0.4157
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.1512, no_it_is_not_a_dslr-at-nikon: 0.0756, not_really_no-at-sony: 0.0756, nikon_the_sony-at-middle: 0.2819}
    source: compiled
    evidence: [camera-shop-0-000062#13, camera-shop-0-000083#5, camera-shop-0-000101#5]
  - rule: IF customer nikon_light, topic opening THEN say light_2-at-nikon
    support: 18
    probability: 0.5176
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-nikon: 0.0863, nikon_the_sony-at-middle: 0.2272, let-at-middle: 0.1077, what-at-middle: 0.0611}
    source: compiled
    evidence: [camera-shop-0-000117#5, camera-shop-0-000147#9, camera-shop-0-000233#8]
  - rule: IF customer can_long_exposure_2, topic opening THEN say no_it_is_not_able-at-nikon
    support: 14
    probability: 0.3981
    alternatives: {not_really_no-at-nikon: 0.1422, able_to_do_long_exposures_2-at-canon: 0.1137, nikon_the_sony-at-middle: 0.2042, let-at-middle: 0.1418}
    source: compiled
    evidence: [camera-shop-0-000059#7, camera-shop-0-000201#9, camera-shop-0-000382#7]
  - rule: IF customer come_in_silver, topic opening THEN say available_in_silver-at-nikon
    support: 15
    probability: 0.4492
    alternatives: {available_in_silver-at-sony: 0.1797, nikon_the_sony-at-middle: 0.1522, what-at-middle: 0.1156, let-at-middle: 0.1033}
    source: compiled
    evidence: [camera-shop-0-000005#13, camera-shop-0-000159#4, camera-shop-0-000185#8]
  - rule: IF customer eos_do_beauty_retouching, topic opening THEN say no_not_equipped_with_glamour_retouch-at-canon
    support: 16
    probability: 0.4589
    alternatives: {not_really_no-at-canon: 0.172, nikon_the_sony-at-middle: 0.1976, let-at-middle: 0.1009, what-at-middle: 0.0705}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer version, topic opening THEN say can_i_help-at-middle
    support: 13
    probability: 0.5958
    alternatives: {what-at-middle: 0.1907, how_cats_i_help-at-middle: 0.184, all_no-at-middle: 0.0199, nikon_the_sony-at-middle: 0.0096}
    source: compiled
    evidence: [camera-shop-0-000159#1, camera-shop-0-000161#1, camera-shop-0-000335#1]
  - rule: IF customer canon_eos_have_preset_modes, topic opening THEN say no_not_full_of_preset-at-canon
    support: 13
    probability: 0.4545
    alternatives: {not_really_no-at-canon: 0.1748, full_of_preset_modes-at-sony: 0.0699, nikon_the_sony-at-middle: 0.1742, let-at-middle: 0.1266}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer canon_a_dslr, topic opening THEN say dslr_2-at-canon
    support: 23
    probability: 0.5671
    alternatives: {nikon_the_sony-at-middle: 0.2663, let-at-middle: 0.0742, what-at-middle: 0.069, let_s_have_a_look-at-middle: 0.0235}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer weigh_a_lot, topic opening THEN say quite_heavy-at-canon
    support: 9
    probability: 0.3374
    alternatives: {not_really_no-at-sony: 0.2249, no_it_is_not_quite_heavy-at-sony: 0.1125, no_unfortunately_this_one_quite_heavy-at-sony: 0.1125, nikon_the_sony-at-middle: 0.2126}
    source: compiled
    evidence: [camera-shop-0-000021#6, camera-shop-0-000123#9, camera-shop-0-000282#4]
  - rule: IF customer how_many_points, topic opening THEN say equipped_with_many_autofocus_points-at-sony
    support: 13
    probability: 0.4518
    alternatives: {equipped_with_many_autofocus_points-at-nikon: 0.0695, not_really_no-at-canon: 0.0695, nikon_the_sony-at-middle: 0.315, what-at-middle: 0.0942}
    source: compiled
    evidence: [camera-shop-0-000939#4]
  - rule: IF customer sony_full_manual_control, topic opening THEN say fully_manual_if_you_want-at-sony
    support: 22
    probability: 0.5976
    alternatives: {nikon_the_sony-at-middle: 0.2059, let-at-middle: 0.1079, what-at-middle: 0.0556, let_s_have_a_look-at-middle: 0.033}
    source: compiled
    evidence: [camera-shop-0-000051#5, camera-shop-0-000052#20, camera-shop-0-000460#3]
  - rule: IF customer much_2, topic opening THEN say thanks_2-at-nikon
    support: 7
    probability: 0.319
    alternatives: {anything_else-at-nikon: 0.2279, thanks_2-at-canon: 0.1367, what-at-sony: 0.1367, let_me_know-at-middle: 0.1797}
    source: compiled
    evidence: [camera-shop-0-000007#25, camera-shop-0-000044#10, camera-shop-0-000236#11]
  - rule: IF customer come_in_different_colors_2, topic opening THEN say not_really_no-at-canon
    support: 8
    probability: 0.2736
    alternatives: {no_not_available_in_lots-at-canon: 0.2052, no_not_available_in_lots-at-sony: 0.2052, nikon_the_sony-at-middle: 0.1965, let-at-middle: 0.1195}
    source: compiled
    evidence: [camera-shop-0-000010#11, camera-shop-0-000027#4, camera-shop-0-000107#8]
  - rule: IF customer thank_3, topic opening THEN say thanks_2-at-nikon
    support: 12
    probability: 0.391
    alternatives: {thanks_2-at-canon: 0.1303, thanks_2-at-sony: 0.1303, let_me_know-at-middle: 0.1766, let_me_know-at-counter: 0.1717}
    source: compiled
    evidence: [camera-shop-0-000031#12, camera-shop-0-000057#10, camera-shop-0-000119#13]
  - rule: IF customer coming_before_a_camera, topic opening THEN say can_i_help-at-middle
    support: 2
    probability: 0.2109
    alternatives: {let-at-middle: 0.167, what-at-middle: 0.0992, nikon_the_sony-at-middle: 0.0758, let_me_know-at-middle: 0.0702}
    source: compiled
    evidence: [camera-shop-0-000040#3, camera-shop-0-000257#1, camera-shop-0-000463#1]
  - rule: IF customer what_but_nikon, topic opening THEN say can_i_help-at-middle
    support: 10
    probability: 0.5948
    alternatives: {what-at-middle: 0.1914, how_cats_i_help-at-middle: 0.1837, all_no-at-middle: 0.0192, nikon_the_sony-at-middle: 0.0109}
    source: compiled
    evidence: [camera-shop-0-000052#1, camera-shop-0-000106#1, camera-shop-0-000966#1]
  - rule: IF customer come_in_red, topic opening THEN say available_in_red-at-nikon
    support: 13
    probability: 0.5045
    alternatives: {not_available_in_red-at-sony: 0.0776, not_really_no-at-sony: 0.0776, nikon_the_sony-at-middle: 0.2246, let-at-middle: 0.1157}
    source: compiled
    evidence: [camera-shop-0-000042#6, camera-shop-0-000114#4, camera-shop-0-000176#3]
  - rule: IF customer sony_mirrorless, topic opening THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.5759
    alternatives: {nikon_the_sony-at-middle: 0.2319, let-at-middle: 0.1019, what-at-middle: 0.0585, let_s_have_a_look-at-middle: 0.0319}
    source: compiled
    evidence: [camera-shop-0-000044#6, camera-shop-0-000190#12, camera-shop-0-000221#17]
  - rule: IF customer sony_come_in_pink, topic opening THEN say no_it_is_not_available_in_pink-at-sony
    support: 9
    probability: 0.4224
    alternatives: {available_in_pink-at-nikon: 0.1878, no_it_is_not_available_in_pink-at-canon: 0.0938, nikon_the_sony-at-middle: 0.1637, what-at-middle: 0.1322}
    source: compiled
    evidence: [camera-shop-0-000128#3, camera-shop-0-000195#3, camera-shop-0-000390#4]
  - rule: IF customer nikon_come_colors, topic opening THEN say available_in_lots_of_colors-at-nikon
    support: 18
    probability: 0.5672
    alternatives: {nikon_the_sony-at-middle: 0.2449, what-at-middle: 0.1161, let-at-middle: 0.0486, can_i_help-at-middle: 0.0232}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer art_filters_on_that_one, topic opening THEN say not_full_of_artistic_modes-at-canon
    support: 6
    probability: 0.266
    alternatives: {not_full_of_artistic_modes-at-nikon: 0.2217, not_really_no-at-canon: 0.2217, full_of_artistic_modes-at-sony: 0.0887, nikon_the_sony-at-middle: 0.2019}
    source: compiled
    evidence: [camera-shop-0-000140#4, camera-shop-0-000278#11, camera-shop-0-000390#12]
  - rule: IF customer come_in_silver_2, topic opening THEN say no_unfortunately_this_one_is_not_available-at-canon
    support: 7
    probability: 0.6305
    alternatives: {nikon_the_sony-at-middle: 0.1455, what-at-middle: 0.0879, let-at-middle: 0.0865, let_me_know-at-middle: 0.0495}
    source: compiled
    evidence: [camera-shop-0-000028#16, camera-shop-0-000285#15, camera-shop-0-000403#10]
  - rule: IF customer coolpix_a_dslr, topic opening THEN say no_it_is_not_a_dslr-at-nikon
    support: 13
    probability: 0.5155
    alternatives: {not_really_no-at-nikon: 0.0793, nikon_the_sony-at-middle: 0.2465, let-at-middle: 0.093, what-at-middle: 0.0657}
    source: compiled
    evidence: [camera-shop-0-000057#8, camera-shop-0-000320#4, camera-shop-0-000425#6]
  - rule: IF customer can_i_get_this_nikon_in_black, topic opening THEN say available_in_black-at-nikon
    support: 12
    probability: 0.5866
    alternatives: {nikon_the_sony-at-middle: 0.201, let-at-middle: 0.1153, what-at-middle: 0.0611, what-at-counter: 0.036}
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want, topic opening THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 8
    probability: 0.3273
    alternatives: {canon_fully_manual_if_you_want-at-canon: 0.2864, let-at-middle: 0.24, let_s_have_a_look-at-middle: 0.0735, what-at-counter: 0.0728}
    source: compiled
    evidence: [camera-shop-0-000007#27, camera-shop-0-000060#6, camera-shop-0-000238#20]
  - rule: IF customer able_to_do_long_exposures, topic opening THEN say want_the_canon_it_is_able-at-canon
    support: 5
    probability: 0.2517
    alternatives: {want_the_canon_it_is_able-at-sony: 0.2517, able_to_do_long_exposures_2-at-sony: 0.1511, nikon_the_sony-at-middle: 0.242, let-at-middle: 0.1035}
    source: compiled
    evidence: [camera-shop-0-000004#6, camera-shop-0-000147#7, camera-shop-0-000187#13]
  - rule: IF customer camera_come_in_silver, topic opening THEN say available_in_silver-at-nikon
    support: 7
    probability: 0.3636
    alternatives: {no_unfortunately_this_one_is_not_available-at-canon: 0.2597, available_in_silver-at-sony: 0.1039, nikon_the_sony-at-middle: 0.1518, what-at-middle: 0.121}
    source: compiled
    evidence: [camera-shop-0-000049#19, camera-shop-0-000526#24, camera-shop-0-000556#7]
  - rule: IF customer one_that_is_more_quite, topic opening THEN say canon_is_the_one-at-canon
    support: 9
    probability: 0.351
    alternatives: {want_quite_cheap-at-nikon: 0.156, sony_is_the_one-at-sony: 0.078, nikon_the_sony-at-middle: 0.3364, what-at-middle: 0.0786}
    source: compiled
    evidence: [camera-shop-0-000094#8, camera-shop-0-000184#8, camera-shop-0-000213#13]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic opening THEN say not_a_mirrorless_camera-at-canon
    support: 7
    probability: 0.4274
    alternatives: {not_really_no-at-canon: 0.1832, nikon_the_sony-at-middle: 0.2067, let-at-middle: 0.1176, what-at-middle: 0.0652}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer points, topic opening THEN say can_i_help-at-middle
    support: 7
    probability: 0.5288
    alternatives: {what-at-middle: 0.1839, how_cats_i_help-at-middle: 0.1633, let-at-middle: 0.0605, nikon_the_sony-at-middle: 0.0594}
    source: compiled
    evidence: [camera-shop-0-000006#1, camera-shop-0-000012#1, camera-shop-0-000030#1]
  - rule: IF customer what_colors_does_this_canon_come, topic opening THEN say no_not_available_in_lots-at-canon
    support: 9
    probability: 0.4317
    alternatives: {not_really_no-at-canon: 0.1919, nikon_the_sony-at-middle: 0.1828, let-at-middle: 0.0987, what-at-middle: 0.095}
    source: compiled
    evidence: [camera-shop-0-000094#13, camera-shop-0-000192#8, camera-shop-0-000556#20]
  - rule: IF customer white_sony, topic opening THEN say available_in_white-at-sony
    support: 10
    probability: 0.6294
    alternatives: {let-at-middle: 0.1282, nikon_the_sony-at-middle: 0.1016, what-at-middle: 0.08, can_i_help-at-middle: 0.0607}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000082#6, camera-shop-0-000088#8]
  - rule: IF customer can_i_control_everything_manually_coolpix, topic opening THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 9
    probability: 0.51
    alternatives: {not_really_no-at-nikon: 0.1133, nikon_the_sony-at-middle: 0.1869, let-at-middle: 0.1284, what-at-middle: 0.0614}
    source: compiled
    evidence: [camera-shop-0-000464#3, camera-shop-0-000504#5, camera-shop-0-000539#7]
  - rule: IF customer can_could_tell_me_about, topic opening THEN say nikon_4-at-nikon
    support: 6
    probability: 0.346
    alternatives: {sony_3-at-sony: 0.2307, nikon_the_sony-at-middle: 0.213, what-at-middle: 0.1543, can_i_help-at-middle: 0.056}
    source: compiled
    evidence: [camera-shop-0-000075#7, camera-shop-0-000223#2, camera-shop-0-000595#3]
  - rule: IF customer something_equipped_with_many_autofocus_points, topic opening THEN say equipped_with_many_autofocus_points_sony-at-sony
    support: 5
    probability: 0.3531
    alternatives: {want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon: 0.2119, equipped_with_many_autofocus_points_sony-at-nikon: 0.1413, nikon_the_sony-at-middle: 0.2079, let_me_know-at-middle: 0.0858}
    source: compiled
    evidence: [camera-shop-0-000491#4, camera-shop-0-000510#6, camera-shop-0-001183#3]
  - rule: IF customer point_and_shoot_sony, topic opening THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 10
    probability: 0.5626
    alternatives: {not_really_no-at-sony: 0.1125, let-at-middle: 0.1719, nikon_the_sony-at-middle: 0.0951, let_s_have_a_look-at-middle: 0.0579}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000605#10, camera-shop-0-000866#7]
  - rule: IF customer purple, topic opening THEN say available_in_purple-at-nikon
    support: 9
    probability: 0.5895
    alternatives: {nikon_the_sony-at-middle: 0.2096, let-at-middle: 0.1023, what-at-middle: 0.0669, let_s_have_a_look-at-middle: 0.0318}
    source: compiled
    evidence: [camera-shop-0-000007#41, camera-shop-0-000026#13, camera-shop-0-000112#3]
  - rule: IF customer something_full_of_preset_modes_instead, topic opening THEN say sony_is_the_one_that_is_full_modes-at-sony
    support: 4
    probability: 0.299
    alternatives: {one_that_is_full_of_preset_modes-at-nikon: 0.2242, one_that_is_full_of_preset_modes-at-sony: 0.1495, nikon_the_sony-at-middle: 0.2051, let-at-middle: 0.1222}
    source: compiled
    evidence: [camera-shop-0-000229#15, camera-shop-0-000355#6, camera-shop-0-000439#3]
  - rule: IF customer something_great_at_high_iso_instead, topic opening THEN say canon_is_the_one_that_is_great_at_high_iso-at-canon
    support: 6
    probability: 0.4171
    alternatives: {great_at_high_iso-at-canon: 0.2085, let-at-middle: 0.1736, nikon_the_sony-at-middle: 0.1475, let_s_have_a_look-at-middle: 0.0534}
    source: compiled
    evidence: [camera-shop-0-001013#2]
  - rule: IF customer nikon_have_artistic_modes, topic opening THEN say not_full_of_artistic_modes-at-nikon
    support: 8
    probability: 0.51
    alternatives: {not_really_no-at-nikon: 0.1275, nikon_the_sony-at-middle: 0.1519, let-at-middle: 0.1489, what-at-middle: 0.0616}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer shot_photos_canon, topic opening THEN say sony_3-at-sony
    support: 2
    probability: 0.3137
    alternatives: {thanks_2-at-nikon: 0.3137, can_i_help-at-middle: 0.1678, nikon_the_sony-at-middle: 0.1181, what-at-middle: 0.0867}
    source: compiled
    evidence: [camera-shop-0-000239#1, camera-shop-0-000611#2]
  - rule: IF customer nikon_3, topic opening THEN say no_it_is_not_on_the_expensive_side-at-nikon
    support: 5
    probability: 0.4641
    alternatives: {one_is_not_on_the_expensive_side-at-nikon: 0.1856, nikon_the_sony-at-middle: 0.1918, let-at-middle: 0.097, what-at-middle: 0.0615}
    source: compiled
    evidence: [camera-shop-0-000040#4, camera-shop-0-000257#14, camera-shop-0-000440#3]
  - rule: IF customer one_expensive_side, topic opening THEN say expensive_side-at-canon
    support: 5
    probability: 0.3136
    alternatives: {want_the_canon_it_is_on_the_expensive_side-at-canon: 0.3136, nikon_the_sony-at-middle: 0.2324, let-at-middle: 0.0744, what-at-middle: 0.066}
    source: compiled
    evidence: [camera-shop-0-000001#7, camera-shop-0-000088#21, camera-shop-0-000464#4]
  - rule: IF customer nikon_mirrorless, topic opening THEN say not_a_mirrorless_camera-at-nikon
    support: 9
    probability: 0.4151
    alternatives: {not_really_no-at-nikon: 0.1845, nikon_the_sony-at-middle: 0.2257, let-at-middle: 0.1134, what-at-middle: 0.0614}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer heavy, topic opening THEN say quite_heavy-at-canon
    support: 5
    probability: 0.4574
    alternatives: {no_unfortunately_this_one_quite_heavy-at-sony: 0.1829, let-at-middle: 0.1673, nikon_the_sony-at-middle: 0.132, what-at-middle: 0.0603}
    source: compiled
    evidence: [camera-shop-0-000170#7, camera-shop-0-000258#7, camera-shop-0-000680#12]
  - rule: IF customer how_heavy_is_the_canon, topic opening THEN say not_very_light-at-canon
    support: 6
    probability: 0.4716
    alternatives: {not_really_no-at-canon: 0.1572, nikon_the_sony-at-middle: 0.186, let-at-middle: 0.1159, what-at-middle: 0.0693}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer canon_have_bulb, topic opening THEN say equipped_with_a_bulb-at-canon
    support: 10
    probability: 0.5616
    alternatives: {nikon_the_sony-at-middle: 0.2418, let_me_shot-at-middle: 0.1069, what-at-middle: 0.0576, let-at-middle: 0.0322}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer nikon_bulb, topic opening THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.5943
    alternatives: {nikon_the_sony-at-middle: 0.2049, let-at-middle: 0.0834, what-at-middle: 0.0619, let_me_shot-at-middle: 0.0556}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer come, topic opening THEN say can_i_help-at-middle
    support: 3
    probability: 0.5928
    alternatives: {what-at-middle: 0.1917, how_cats_i_help-at-middle: 0.1831, all_no-at-middle: 0.0201, nikon_the_sony-at-middle: 0.0123}
    source: compiled
    evidence: [camera-shop-0-000024#1, camera-shop-0-000399#1, camera-shop-0-000677#1]
  - rule: IF customer thank_which, topic opening THEN say thanks_2-at-canon
    support: 6
    probability: 0.3534
    alternatives: {thanks_2-at-sony: 0.2356, let_me_know-at-middle: 0.1766, let_me_know-at-counter: 0.1717, nikon_the_sony-at-middle: 0.0628}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer thank_about, topic opening THEN say thanks_2-at-sony
    support: 2
    probability: 0.3124
    alternatives: {time-at-nikon: 0.3124, let_me_know-at-middle: 0.1366, let_me_know-at-counter: 0.1327, nikon_the_sony-at-middle: 0.1058}
    source: compiled
    evidence: [camera-shop-0-000070#8, camera-shop-0-000303#9, camera-shop-0-000414#15]
  - rule: IF customer one_that_is_more_full_modes, topic opening THEN say sony_is_the_one_that_is_full_modes-at-sony
    support: 6
    probability: 0.583
    alternatives: {nikon_the_sony-at-middle: 0.2247, let-at-middle: 0.0979, what-at-middle: 0.063, let_s_have_a_look-at-middle: 0.0315}
    source: compiled
    evidence: [camera-shop-0-000194#12, camera-shop-0-000448#10, camera-shop-0-000581#18]
  - rule: IF customer camera_expensive, topic opening THEN say expensive_side-at-canon
    support: 6
    probability: 0.5975
    alternatives: {nikon_the_sony-at-middle: 0.2054, let-at-middle: 0.0998, what-at-middle: 0.0657, let_s_have_a_look-at-middle: 0.0316}
    source: compiled
    evidence: [camera-shop-0-000061#5, camera-shop-0-000331#25, camera-shop-0-000404#17]
  - rule: IF customer sony_have_a_full_frame_sensor, topic opening THEN say not_a_full_frame_camera-at-sony
    support: 7
    probability: 0.5022
    alternatives: {not_really_no-at-sony: 0.1435, nikon_the_sony-at-middle: 0.1838, let-at-middle: 0.1088, what-at-middle: 0.0618}
    source: compiled
    evidence: [camera-shop-0-000428#5, camera-shop-0-000546#3, camera-shop-0-000712#11]
  - rule: IF customer eos_cheap, topic opening THEN say not_quite_cheap-at-canon
    support: 5
    probability: 0.594
    alternatives: {nikon_the_sony-at-middle: 0.1686, let-at-middle: 0.1355, what-at-counter: 0.0593, what-at-middle: 0.0427}
    source: compiled
    evidence: [camera-shop-0-000025#11, camera-shop-0-000429#4, camera-shop-0-000682#8]
  - rule: IF customer can_it_do_bulb_exposures, topic opening THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 3
    probability: 0.2855
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.1903, not_really_no-at-sony: 0.1903, nikon_the_sony-at-middle: 0.2276, let-at-middle: 0.1064}
    source: compiled
    evidence: [camera-shop-0-000016#24, camera-shop-0-000080#8, camera-shop-0-000241#2]
  - rule: IF customer nikon_coolpix_come_in_pink, topic opening THEN say available_in_pink-at-nikon
    support: 8
    probability: 0.5985
    alternatives: {nikon_the_sony-at-middle: 0.1484, what-at-middle: 0.1111, let-at-middle: 0.073, can_i_help-at-middle: 0.069}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer you, topic opening THEN say anything_else-at-nikon
    support: 2
    probability: 0.3643
    alternatives: {thanks_2-at-nikon: 0.3643, what-at-middle: 0.1307, how_cats_i_help-at-middle: 0.1249, all_no-at-middle: 0.0159}
    source: compiled
    evidence: [camera-shop-0-000508#1]
  - rule: IF customer canon_eos_pricey, topic opening THEN say expensive_side-at-canon
    support: 7
    probability: 0.5797
    alternatives: {nikon_the_sony-at-middle: 0.2342, let-at-middle: 0.0951, what-at-middle: 0.0619, let_s_have_a_look-at-middle: 0.0291}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000105#21, camera-shop-0-000750#5]
  - rule: IF customer and, topic opening THEN say not_great_at_high_iso-at-sony
    support: 2
    probability: 0.5131
    alternatives: {can_i_help-at-middle: 0.2929, what-at-middle: 0.094, how_cats_i_help-at-middle: 0.0905, all_no-at-middle: 0.0095}
    source: compiled
    evidence: [camera-shop-0-001551#1]
  - rule: IF customer say_, topic opening THEN say can_i_help-at-middle
    support: 2
    probability: 0.5899
    alternatives: {what-at-middle: 0.1928, how_cats_i_help-at-middle: 0.1821, all_no-at-middle: 0.02, nikon_the_sony-at-middle: 0.0152}
    source: compiled
    evidence: [camera-shop-0-000363#1, camera-shop-0-001027#1]
  - rule: IF customer night_iso, topic opening THEN say great_at_high_iso-at-canon
    support: 2
    probability: 0.5123
    alternatives: {can_i_help-at-middle: 0.2935, what-at-middle: 0.0942, how_cats_i_help-at-middle: 0.0906, all_no-at-middle: 0.0095}
    source: compiled
    evidence: [camera-shop-0-001785#1]
  - rule: IF customer how_much_is_this_canon, topic opening THEN say not_really_no-at-canon
    support: 5
    probability: 0.6146
    alternatives: {nikon_the_sony-at-middle: 0.1507, let-at-middle: 0.1263, what-at-middle: 0.0686, let_s_have_a_look-at-middle: 0.0398}
    source: compiled
    evidence: [camera-shop-0-000042#9, camera-shop-0-000849#5, camera-shop-0-001438#1]
  - rule: IF customer thanks, topic opening THEN say thanks_2-at-sony
    support: 3
    probability: 0.2058
    alternatives: {nikon_the_sony-at-middle: 0.1079, all_no-at-middle: 0.1065, what-at-middle: 0.0592, let-at-middle: 0.0263}
    source: compiled
    evidence: [camera-shop-0-000522#4, camera-shop-0-000580#15, camera-shop-0-000829#9]
  - rule: IF customer i, topic opening THEN say anything_else-at-sony
    support: 3
    probability: 0.5288
    alternatives: {can_i_help-at-middle: 0.1928, nikon_the_sony-at-middle: 0.1258, what-at-middle: 0.0932, how_cats_i_help-at-middle: 0.0594}
    source: compiled
    evidence: [camera-shop-0-000248#3, camera-shop-0-001899#1]
  - rule: IF customer i_2, topic opening THEN say anything_else-at-nikon
    support: 2
    probability: 0.6043
    alternatives: {nikon_the_sony-at-middle: 0.1678, let-at-middle: 0.1308, what-at-middle: 0.0569, what-at-counter: 0.0403}
    source: compiled
    evidence: [camera-shop-0-000232#4, camera-shop-0-000526#13, camera-shop-0-001324#21]
  - rule: IF customer point_any_shoot, topic opening THEN say point_and_shoot_camera-at-nikon
    support: 3
    probability: 0.6402
    alternatives: {let-at-middle: 0.1711, let_me_know-at-middle: 0.0657, let_me_know-at-counter: 0.0641, let_s_have_a_look-at-middle: 0.0589}
    source: compiled
    evidence: [camera-shop-0-000816#11, camera-shop-0-001520#20, camera-shop-0-001534#4]
  - rule: IF customer come_in_fine, topic opening THEN say available_in_pink-at-nikon
    support: 2
    probability: 0.5915
    alternatives: {nikon_the_sony-at-middle: 0.1584, what-at-middle: 0.0864, can_i_help-at-middle: 0.0851, let-at-middle: 0.0787}
    source: compiled
    evidence: [camera-shop-0-000226#4, camera-shop-0-000605#8, camera-shop-0-001426#4]
  - rule: IF customer uh, topic opening THEN say anything_else-at-sony
    support: 3
    probability: 0.6236
    alternatives: {let-at-middle: 0.1112, let_me_know-at-middle: 0.1049, let_me_know-at-counter: 0.1019, nikon_the_sony-at-middle: 0.0585}
    source: compiled
    evidence: [camera-shop-0-000015#7, camera-shop-0-000016#12, camera-shop-0-000307#9]
  - rule: IF customer thank_you_everyday_much, topic opening THEN say thanks_2-at-canon
    support: 2
    probability: 0.5934
    alternatives: {let_me_know-at-middle: 0.1495, let_me_know-at-counter: 0.1453, nikon_the_sony-at-middle: 0.0571, all_no-at-middle: 0.0546}
    source: compiled
    evidence: [camera-shop-0-000590#14, camera-shop-0-000819#23, camera-shop-0-001288#7]
  - rule: IF customer sony_come_in_black, topic opening THEN say available_in_black-at-sony
    support: 5
    probability: 0.5991
    alternatives: {nikon_the_sony-at-middle: 0.1871, let-at-middle: 0.1184, what-at-middle: 0.0585, what-at-counter: 0.037}
    source: compiled
    evidence: [camera-shop-0-000086#19, camera-shop-0-000134#2, camera-shop-0-000194#21]
  - rule: IF silence, topic opening THEN say wait-at-counter
    support: 4387
    probability: 0.6743
    alternatives: {what-at-middle: 0.0877, let-at-middle: 0.0798, can_i_help-at-middle: 0.0782, what_kind_of_photos-at-middle: 0.0753}
    source: compiled
    evidence: [camera-shop-0-000004#2, camera-shop-0-000007#3, camera-shop-0-000008#2]
  - rule: IF unknown, topic opening THEN say let-at-middle
    support: 125
    probability: 0.258
    alternatives: {can_i_help-at-middle: 0.2028, nikon_the_sony-at-middle: 0.1274, what-at-middle: 0.1091, let_s_have_a_look-at-middle: 0.0792}
    source: compiled
    evidence: [camera-shop-0-000014#3, camera-shop-0-000028#1, camera-shop-0-000030#2]
  # topic canon (its words: canon, eos)
  - rule: IF customer family_pictures, topic canon THEN say let-at-canon
    support: 536
    probability: 0.4551
    alternatives: {not_really_no-at-canon: 0.2415, all_no-at-canon: 0.1097, canon_it_is_a_great_camera-at-canon: 0.1, one_of_our_most_popular_models-at-canon: 0.0936}
    source: compiled
    evidence: [camera-shop-0-000007#15, camera-shop-0-000025#7, camera-shop-0-000079#8]
  - rule: IF customer thank, topic canon THEN say thanks_3-at-canon
    support: 496
    probability: 0.2885
    alternatives: {can_i_help-at-canon: 0.1252, thank_could_for_coming-at-canon: 0.0943, not_really_no-at-canon: 0.2577, let-at-canon: 0.2343}
    source: compiled
    evidence: [camera-shop-0-000019#4, camera-shop-0-000129#8, camera-shop-0-000149#8]
  - rule: IF customer hi_or_hello, topic canon THEN say can_i_help-at-middle
    support: 1069
    probability: 0.7879
    alternatives: {not_really_no-at-canon: 0.0751, canon_it_is_a_great_camera-at-canon: 0.0562, one_of_our_most_popular_models-at-canon: 0.0458, all_no-at-canon: 0.035}
    source: compiled
    evidence: [camera-shop-0-000049#13, camera-shop-0-000182#12, camera-shop-0-000206#5]
  - rule: IF customer think_about, topic canon THEN say what_kind_of_photos-at-canon
    support: 73
    probability: 0.3082
    alternatives: {counter-at-canon: 0.1032, often_course-at-canon: 0.0767, canon_it_is_a_great_camera-at-canon: 0.2838, one_of_our_most_popular_models-at-canon: 0.2282}
    source: compiled
    evidence: [camera-shop-0-000294#5, camera-shop-0-000411#18, camera-shop-0-000893#17]
  - rule: IF customer huh_or_see, topic canon THEN say anything_else-at-canon
    support: 565
    probability: 0.6069
    alternatives: {what-at-canon: 0.3165, what_kind_of_photos-at-canon: 0.036, not_really_no-at-canon: 0.0292, all_no-at-canon: 0.0115}
    source: compiled
    evidence: [camera-shop-0-000007#33, camera-shop-0-000007#37, camera-shop-0-000018#6]
  - rule: IF customer camera, topic canon THEN say nikon_the_sony-at-middle
    support: 376
    probability: 0.6437
    alternatives: {nikon_the_sony-at-counter: 0.1952, not_really_no-at-canon: 0.068, canon_it_is_a_great_camera-at-canon: 0.0491, one_of_our_most_popular_models-at-canon: 0.044}
    source: compiled
    evidence: [camera-shop-0-000518#6, camera-shop-0-001239#12, camera-shop-0-001689#3]
  - rule: IF customer about_the_nikon, topic canon THEN say canon_it_is_a_great_camera-at-canon
    support: 310
    probability: 0.4223
    alternatives: {one_of_our_most_popular_models-at-canon: 0.3064, not_suitable_in_white-at-canon: 0.1057, not_real_no-at-canon: 0.0929, all_no-at-canon: 0.0496}
    source: compiled
    evidence: [camera-shop-0-000266#3, camera-shop-0-000471#4, camera-shop-0-000536#9]
  - rule: IF customer tell_me_about, topic canon THEN say canon_it_is_a_great_camera-at-canon
    support: 315
    probability: 0.4202
    alternatives: {one_of_our_most_popular_models-at-canon: 0.305, not_suitable_in_white-at-canon: 0.1056, not_real_no-at-canon: 0.0925, all_no-at-canon: 0.0501}
    source: compiled
    evidence: [camera-shop-0-000000#3, camera-shop-0-000028#15, camera-shop-0-000029#2]
  - rule: IF customer about_the_sony, topic canon THEN say canon_it_is_a_great_camera-at-canon
    support: 273
    probability: 0.421
    alternatives: {one_of_our_most_popular_models-at-canon: 0.3056, not_suitable_in_white-at-canon: 0.1057, not_real_no-at-canon: 0.0929, all_no-at-canon: 0.0503}
    source: compiled
    evidence: [camera-shop-0-000302#7, camera-shop-0-001288#5]
  - rule: IF customer point_and_shoot, topic canon THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 202
    probability: 0.3549
    alternatives: {not_really_no-at-canon: 0.3504, all_no-at-canon: 0.1261, not_equipped_with_many_autofocus_points-at-canon: 0.0847, no_not_full_of_preset-at-canon: 0.084}
    source: compiled
    evidence: [camera-shop-0-000007#14, camera-shop-0-000025#10, camera-shop-0-000045#6]
  - rule: IF customer how_autofocus, topic canon THEN say not_really_no-at-canon
    support: 93
    probability: 0.3589
    alternatives: {not_equipped_with_many_autofocus_points-at-canon: 0.3233, all_no-at-canon: 0.1377, no_not_full_of_preset-at-canon: 0.0912, not_quite_cheap-at-canon: 0.0889}
    source: compiled
    evidence: [camera-shop-0-000007#13, camera-shop-0-000022#18, camera-shop-0-000025#5]
  - rule: IF customer retouch, topic canon THEN say no_not_equipped_with_glamour_retouch-at-canon
    support: 174
    probability: 0.3423
    alternatives: {not_really_no-at-canon: 0.3277, lot-at-canon: 0.1229, all_no-at-canon: 0.1198, no_not_full_of_preset-at-canon: 0.0874}
    source: compiled
    evidence: [camera-shop-0-000007#29, camera-shop-0-000007#35, camera-shop-0-000058#13]
  - rule: IF customer expensive_or_frame, topic canon THEN say not_really_no-at-canon
    support: 47
    probability: 0.1046
    alternatives: {expensive_side-at-canon: 0.046, all_no-at-canon: 0.0418, full_frame_camera-at-canon: 0.0339, great_at_high_iso-at-canon: 0.0339}
    source: compiled
    evidence: [camera-shop-0-000013#6, camera-shop-0-000022#17, camera-shop-0-000057#6]
  - rule: IF customer how_is_the_iso, topic canon THEN say great_at_high_iso-at-canon
    support: 143
    probability: 0.4634
    alternatives: {not_really_no-at-canon: 0.209, which_makes_it_good_or_art_school-at-canon: 0.1753, all_no-at-canon: 0.0795, not_equipped_with_many_autofocus_points-at-canon: 0.0728}
    source: compiled
    evidence: [camera-shop-0-000037#11, camera-shop-0-000057#5, camera-shop-0-000070#4]
  - rule: IF customer ll, topic canon THEN say ring_you_up_at_the_counter-at-canon
    support: 116
    probability: 0.2781
    alternatives: {not_suitable_in_white-at-canon: 0.1431, one_of_our_most_popular_models-at-canon: 0.2334, not_really_no-at-canon: 0.216, able_to_do_long_exposures_2-at-canon: 0.1294}
    source: compiled
    evidence: [camera-shop-0-000356#4, camera-shop-0-000361#6, camera-shop-0-000382#9]
  - rule: IF customer thank_would_or_high_or_osaka, topic canon THEN say not_really_no-at-canon
    support: 19
    probability: 0.1015
    alternatives: {anything_else-at-canon: 0.0625, canon_it_is_a_great_camera-at-canon: 0.0601, one_of_our_most_popular_models-at-canon: 0.0507, all_no-at-canon: 0.0452}
    source: compiled
    evidence: [camera-shop-0-000049#9, camera-shop-0-000049#12, camera-shop-0-000161#5]
  - rule: IF customer ll_2, topic canon THEN say ring_you_up_at_the_counter-at-canon
    support: 127
    probability: 0.3264
    alternatives: {canon_it_is_a_great_camera-at-canon: 0.2047, not_really_no-at-canon: 0.1763, one_of_our_most_popular_models-at-canon: 0.1702, let-at-canon: 0.1224}
    source: compiled
    evidence: [camera-shop-0-000002#10, camera-shop-0-000021#12, camera-shop-0-000026#15]
  - rule: IF customer artistic_modes, topic canon THEN say not_really_no-at-canon
    support: 59
    probability: 0.2936
    alternatives: {not_full_of_artistic_modes-at-canon: 0.2754, no_not_full_of_preset-at-canon: 0.1251, all_no-at-canon: 0.1184, lot-at-canon: 0.0997}
    source: compiled
    evidence: [camera-shop-0-000001#8, camera-shop-0-000007#34, camera-shop-0-000014#4]
  - rule: IF customer having_a_look_around, topic canon THEN say let_me_know-at-middle
    support: 105
    probability: 0.6809
    alternatives: {let_me_know-at-counter: 0.1491, not_really_no-at-canon: 0.0777, canon_it_is_a_great_camera-at-canon: 0.0502, one_of_our_most_popular_models-at-canon: 0.0421}
    source: compiled
    evidence: [camera-shop-0-000044#7, camera-shop-0-000117#10, camera-shop-0-000264#5]
  - rule: IF customer excuse_or_snapshots, topic canon THEN say not_really_no-at-canon
    support: 15
    probability: 0.0944
    alternatives: {canon_it_is_a_great_camera-at-canon: 0.0625, one_of_our_most_popular_models-at-canon: 0.0526, all_no-at-canon: 0.0434, expensive_side-at-canon: 0.0365}
    source: compiled
    evidence: [camera-shop-0-000007#28, camera-shop-0-000107#11, camera-shop-0-000117#15]
  - rule: IF customer can_long_exposure, topic canon THEN say able_to_do_long_exposures_2-at-canon
    support: 138
    probability: 0.6604
    alternatives: {all_no-at-canon: 0.0933, equipped_with_a_bulb-at-canon: 0.1034, not_really_no-at-canon: 0.0968, no_not_equipped_with_glamour_retouch-at-canon: 0.0461}
    source: compiled
    evidence: [camera-shop-0-000058#9, camera-shop-0-000192#11, camera-shop-0-000208#5]
  - rule: IF customer come_in_purple, topic canon THEN say not_really_no-at-canon
    support: 41
    probability: 0.215
    alternatives: {not_available_in_purple-at-canon: 0.1983, available_in_black-at-canon: 0.117, not_available_in_red-at-canon: 0.1049, all_no-at-canon: 0.0815}
    source: compiled
    evidence: [camera-shop-0-000007#36, camera-shop-0-000018#3, camera-shop-0-000053#4]
  - rule: IF customer idea_yet_or_hard_to_say, topic canon THEN say not_really_no-at-canon
    support: 10
    probability: 0.2215
    alternatives: {canon_it_is_a_great_camera-at-canon: 0.2045, one_of_our_most_popular_models-at-canon: 0.1657, let-at-canon: 0.1563, anything_else-at-canon: 0.1235}
    source: compiled
    evidence: [camera-shop-0-000077#4, camera-shop-0-000079#3, camera-shop-0-000181#3]
  - rule: IF customer buy, topic canon THEN say ring_you_up_at_the_counter-at-canon
    support: 104
    probability: 0.2923
    alternatives: {canon_it_is_a_great_camera-at-canon: 0.2066, not_really_no-at-canon: 0.2008, one_of_our_most_popular_models-at-canon: 0.1719, let-at-canon: 0.1283}
    source: compiled
    evidence: [camera-shop-0-000006#11, camera-shop-0-000016#26, camera-shop-0-000051#9]
  - rule: IF customer one_or_weigh_a_lot, topic canon THEN say not_really_no-at-canon
    support: 31
    probability: 0.1375
    alternatives: {quite_heavy-at-canon: 0.0783, fully_manual_if_you_want-at-canon: 0.0587, full_frame_camera-at-canon: 0.0577, great_at_high_iso-at-canon: 0.0559}
    source: compiled
    evidence: [camera-shop-0-000077#18, camera-shop-0-000078#6, camera-shop-0-000238#27]
  - rule: IF customer preset_modes, topic canon THEN say not_really_no-at-canon
    support: 48
    probability: 0.2655
    alternatives: {no_not_full_of_preset-at-canon: 0.2434, all_no-at-canon: 0.1267, not_full_of_artistic_modes-at-canon: 0.108, lot-at-canon: 0.0895}
    source: compiled
    evidence: [camera-shop-0-000006#6, camera-shop-0-000062#9, camera-shop-0-000151#8]
  - rule: IF customer full_manual_control, topic canon THEN say fully_manual_if_you_want-at-canon
    support: 130
    probability: 0.5267
    alternatives: {one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.3013, not_really_no-at-canon: 0.0763, full_frame_camera-at-canon: 0.0538, full_frame_camera_which_makes_it_good-at-canon: 0.0418}
    source: compiled
    evidence: [camera-shop-0-000039#4, camera-shop-0-000058#7, camera-shop-0-000105#20]
  - rule: IF customer come_in_pink, topic canon THEN say not_really_no-at-canon
    support: 36
    probability: 0.2638
    alternatives: {no_it_is_not_available_in_pink-at-canon: 0.2409, now_unfortunately_this_one_is_not_available-at-canon: 0.1134, no_unfortunately_this_one_is_not_available-at-canon: 0.1052, all_no-at-canon: 0.0993}
    source: compiled
    evidence: [camera-shop-0-000088#4, camera-shop-0-000182#3, camera-shop-0-000184#17]
  - rule: IF customer scene_modes, topic canon THEN say no_not_full_of_preset-at-canon
    support: 114
    probability: 0.2647
    alternatives: {not_really_no-at-canon: 0.2452, all_no-at-canon: 0.1224, not_full_of_artistic_modes-at-canon: 0.1078, lot-at-canon: 0.0868}
    source: compiled
    evidence: [camera-shop-0-000040#6, camera-shop-0-000042#12, camera-shop-0-000094#9]
  - rule: IF customer red, topic canon THEN say not_really_no-at-canon
    support: 35
    probability: 0.238
    alternatives: {not_available_in_red-at-canon: 0.1633, available_in_black-at-canon: 0.1112, not_available_in_purple-at-canon: 0.1109, all_no-at-canon: 0.0906}
    source: compiled
    evidence: [camera-shop-0-000007#32, camera-shop-0-000042#17, camera-shop-0-000092#2]
  - rule: IF customer silver_one, topic canon THEN say no_unfortunately_this_one_is_not_available-at-canon
    support: 85
    probability: 0.3333
    alternatives: {not_really_no-at-canon: 0.2724, no_it_is_not_available_in_pink-at-canon: 0.1134, all_no-at-canon: 0.1017, not_available_in_purple-at-canon: 0.0993}
    source: compiled
    evidence: [camera-shop-0-000077#17, camera-shop-0-000177#6, camera-shop-0-000238#13]
  - rule: IF customer full_frame_sensor, topic canon THEN say full_frame_camera-at-canon
    support: 79
    probability: 0.4129
    alternatives: {full_frame_camera_which_makes_it_good-at-canon: 0.3418, not_really_no-at-canon: 0.106, fully_manual_if_you_want-at-canon: 0.0653, light_2-at-canon: 0.06}
    source: compiled
    evidence: [camera-shop-0-000029#4, camera-shop-0-000039#6, camera-shop-0-000086#4]
  - rule: IF customer come_in_white, topic canon THEN say not_really_no-at-canon
    support: 27
    probability: 0.2265
    alternatives: {not_available_in_white-at-canon: 0.1605, all_no-at-canon: 0.1072, now_unfortunately_this_one_is_not_available-at-canon: 0.0811, not_available_in_purple-at-canon: 0.0783}
    source: compiled
    evidence: [camera-shop-0-000130#16, camera-shop-0-000203#2, camera-shop-0-000238#29]
  - rule: IF customer manual_control, topic canon THEN say fully_manual_if_you_want-at-canon
    support: 77
    probability: 0.4752
    alternatives: {one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.2671, not_really_no-at-canon: 0.1269, full_frame_camera-at-canon: 0.0728, full_frame_camera_which_makes_it_good-at-canon: 0.0579}
    source: compiled
    evidence: [camera-shop-0-000232#7, camera-shop-0-000384#11, camera-shop-0-000453#8]
  - rule: IF customer canon_eos, topic canon THEN say not_really_no-at-canon
    support: 10
    probability: 0.1236
    alternatives: {expensive_side-at-canon: 0.0808, all_no-at-canon: 0.0514, no_not_full_of_preset-at-canon: 0.0457, available_in_black-at-canon: 0.0455}
    source: compiled
    evidence: [camera-shop-0-000002#7, camera-shop-0-000094#10, camera-shop-0-000094#12]
  - rule: IF customer how_heavy, topic canon THEN say not_really_no-at-canon
    support: 28
    probability: 0.2694
    alternatives: {not_very_light-at-canon: 0.2266, quite_heavy-at-canon: 0.1171, not_quite_cheap-at-canon: 0.1021, all_no-at-canon: 0.0934}
    source: compiled
    evidence: [camera-shop-0-000062#11, camera-shop-0-000070#5, camera-shop-0-000109#10]
  - rule: IF customer dslr_camera, topic canon THEN say dslr_2-at-canon
    support: 54
    probability: 0.2335
    alternatives: {not_really_no-at-canon: 0.1893, all_no-at-canon: 0.0713, expensive_side-at-canon: 0.0676, great_at_high_iso-at-canon: 0.0616}
    source: compiled
    evidence: [camera-shop-0-000007#31, camera-shop-0-000062#7, camera-shop-0-000133#7]
  - rule: IF customer sony, topic canon THEN say not_really_no-at-canon
    support: 13
    probability: 0.1288
    alternatives: {no_not_equipped_with_glamour_retouch-at-canon: 0.0638, all_no-at-canon: 0.0487, great_at_high_iso-at-canon: 0.0435, expensive_side-at-canon: 0.042}
    source: compiled
    evidence: [camera-shop-0-000009#11, camera-shop-0-000099#7, camera-shop-0-000782#9]
  - rule: IF customer modes, topic canon THEN say not_really_no-at-canon
    support: 47
    probability: 0.1685
    alternatives: {no_not_full_of_preset-at-canon: 0.0863, all_no-at-canon: 0.0708, not_full_of_artistic_modes-at-canon: 0.0562, lot-at-canon: 0.0495}
    source: compiled
    evidence: [camera-shop-0-000029#3, camera-shop-0-000077#16, camera-shop-0-000153#3]
  - rule: IF customer how_much, topic canon THEN say not_really_no-at-canon
    support: 24
    probability: 0.2924
    alternatives: {not_quite_cheap-at-canon: 0.2085, all_no-at-canon: 0.1044, not_very_light-at-canon: 0.0974, not_equipped_with_many_autofocus_points-at-canon: 0.0856}
    source: compiled
    evidence: [camera-shop-0-000132#7, camera-shop-0-000220#7, camera-shop-0-000226#5]
  - rule: IF customer nikon, topic canon THEN say not_really_no-at-canon
    support: 5
    probability: 0.0894
    alternatives: {able_to_do_long_exposures_2-at-canon: 0.0443, all_no-at-canon: 0.0407, fully_manual_if_you_want-at-canon: 0.0387, not_full_of_artistic_modes-at-canon: 0.038}
    source: compiled
    evidence: [camera-shop-0-000003#2, camera-shop-0-001384#20]
  - rule: IF customer black, topic canon THEN say available_in_black-at-canon
    support: 77
    probability: 0.3523
    alternatives: {should_mention_it_is_available-at-canon: 0.2224, not_available_in_red-at-canon: 0.1435, not_available_in_purple-at-canon: 0.143, not_really_no-at-canon: 0.129}
    source: compiled
    evidence: [camera-shop-0-000022#16, camera-shop-0-000178#5, camera-shop-0-000238#28]
  - rule: IF customer how_much_2, topic canon THEN say not_really_no-at-canon
    support: 30
    probability: 0.2959
    alternatives: {not_quite_cheap-at-canon: 0.2078, all_no-at-canon: 0.1045, not_very_light-at-canon: 0.0991, not_equipped_with_many_autofocus_points-at-canon: 0.0874}
    source: compiled
    evidence: [camera-shop-0-000079#14, camera-shop-0-000094#21, camera-shop-0-000118#9]
  - rule: IF customer mirrorless, topic canon THEN say not_really_no-at-canon
    support: 21
    probability: 0.2935
    alternatives: {not_a_mirrorless_camera-at-canon: 0.2047, all_no-at-canon: 0.1109, not_quite_cheap-at-canon: 0.0835, expensive_side-at-canon: 0.0824}
    source: compiled
    evidence: [camera-shop-0-000007#16, camera-shop-0-000018#4, camera-shop-0-000049#11]
  - rule: IF customer pricey, topic canon THEN say expensive_side-at-canon
    support: 49
    probability: 0.4645
    alternatives: {not_really_no-at-canon: 0.2106, camera_is_on_the_expensive_side-at-canon: 0.1383, not_quite_cheap-at-canon: 0.096, not_very_light-at-canon: 0.0906}
    source: compiled
    evidence: [camera-shop-0-000007#30, camera-shop-0-000042#15, camera-shop-0-000077#14]
  - rule: IF customer full_frame, topic canon THEN say full_frame_camera-at-canon
    support: 51
    probability: 0.306
    alternatives: {full_frame_camera_which_makes_it_good-at-canon: 0.2545, not_really_no-at-canon: 0.125, fully_manual_if_you_want-at-canon: 0.0608, light_2-at-canon: 0.0517}
    source: compiled
    evidence: [camera-shop-0-000007#38, camera-shop-0-000107#7, camera-shop-0-000258#11]
  - rule: IF customer high_iso, topic canon THEN say great_at_high_iso-at-canon
    support: 49
    probability: 0.4476
    alternatives: {not_really_no-at-canon: 0.2228, which_makes_it_good_or_art_school-at-canon: 0.1704, all_no-at-canon: 0.085, not_equipped_with_many_autofocus_points-at-canon: 0.0743}
    source: compiled
    evidence: [camera-shop-0-000140#6, camera-shop-0-000211#3, camera-shop-0-000221#4]
  - rule: IF customer control_manually_on_the_canon, topic canon THEN say fully_manual_if_you_want-at-canon
    support: 52
    probability: 0.5411
    alternatives: {one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.3069, not_really_no-at-canon: 0.0633, full_frame_camera-at-canon: 0.0502, full_frame_camera_which_makes_it_good-at-canon: 0.0385}
    source: compiled
    evidence: [camera-shop-0-000025#9, camera-shop-0-000027#2, camera-shop-0-000037#7]
  - rule: IF customer modes_on_the_nikon, topic canon THEN say no_not_full_of_preset-at-canon
    support: 56
    probability: 0.2818
    alternatives: {not_really_no-at-canon: 0.2318, all_no-at-canon: 0.1208, not_full_of_artistic_modes-at-canon: 0.1039, lot-at-canon: 0.0855}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer come_in_different_colors, topic canon THEN say not_really_no-at-canon
    support: 15
    probability: 0.2805
    alternatives: {no_not_available_in_lots-at-canon: 0.2426, not_available_in_purple-at-canon: 0.1089, all_no-at-canon: 0.1034, no_unfortunately_this_one_is_not_available-at-canon: 0.0864}
    source: compiled
    evidence: [camera-shop-0-000120#6, camera-shop-0-000238#21, camera-shop-0-000353#4]
  - rule: IF customer nikon_a_point_and_shoot, topic canon THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 55
    probability: 0.519
    alternatives: {not_really_no-at-canon: 0.2703, all_no-at-canon: 0.0894, not_quite_cheap-at-canon: 0.0623, expensive_side-at-canon: 0.059}
    source: compiled
    evidence: [camera-shop-0-001503#13, camera-shop-0-001892#3]
  - rule: IF customer modes_on_the_sony, topic canon THEN say no_not_full_of_preset-at-canon
    support: 52
    probability: 0.2657
    alternatives: {not_really_no-at-canon: 0.2425, all_no-at-canon: 0.1217, not_full_of_artistic_modes-at-canon: 0.1104, lot-at-canon: 0.0866}
    source: compiled
    evidence: [camera-shop-0-000510#8, camera-shop-0-000579#18]
  - rule: IF customer iso_on_this_canon, topic canon THEN say great_at_high_iso-at-canon
    support: 51
    probability: 0.5424
    alternatives: {which_makes_it_good_or_art_school-at-canon: 0.2023, not_really_no-at-canon: 0.1405, not_equipped_with_many_autofocus_points-at-canon: 0.0629, all_no-at-canon: 0.0519}
    source: compiled
    evidence: [camera-shop-0-000019#2, camera-shop-0-000039#3, camera-shop-0-000045#8]
  - rule: IF customer can_long_exposure_canon, topic canon THEN say able_to_do_long_exposures_2-at-canon
    support: 45
    probability: 0.67
    alternatives: {equipped_with_a_bulb-at-canon: 0.1177, all_no-at-canon: 0.0892, not_really_no-at-canon: 0.0814, no_not_equipped_with_glamour_retouch-at-canon: 0.0417}
    source: compiled
    evidence: [camera-shop-0-000049#8, camera-shop-0-000102#6, camera-shop-0-000117#11]
  - rule: IF customer one, topic canon THEN say not_really_no-at-canon
    support: 18
    probability: 0.2836
    alternatives: {not_full_of_artistic_modes-at-canon: 0.2342, no_not_full_of_preset-at-canon: 0.1327, all_no-at-canon: 0.1155, lot-at-canon: 0.0942}
    source: compiled
    evidence: [camera-shop-0-000079#4, camera-shop-0-000187#16, camera-shop-0-000473#5]
  - rule: IF customer light, topic canon THEN say not_really_no-at-canon
    support: 14
    probability: 0.2393
    alternatives: {not_very_light-at-canon: 0.1818, quite_heavy-at-canon: 0.0938, all_no-at-canon: 0.086, not_quite_cheap-at-canon: 0.0837}
    source: compiled
    evidence: [camera-shop-0-000002#5, camera-shop-0-000038#9, camera-shop-0-000061#3]
  - rule: IF customer can_this_do_bulb, topic canon THEN say equipped_with_a_bulb-at-canon
    support: 37
    probability: 0.4527
    alternatives: {not_really_no-at-canon: 0.2518, all_no-at-canon: 0.1094, no_not_full_of_preset-at-canon: 0.0934, able_to_do_long_exposures_2-at-canon: 0.0927}
    source: compiled
    evidence: [camera-shop-0-000192#9, camera-shop-0-000255#7, camera-shop-0-000560#7]
  - rule: IF customer iso_on_the_nikon, topic canon THEN say great_at_high_iso-at-canon
    support: 41
    probability: 0.4869
    alternatives: {not_really_no-at-canon: 0.1863, which_makes_it_good_or_art_school-at-canon: 0.1841, all_no-at-canon: 0.0724, not_equipped_with_many_autofocus_points-at-canon: 0.0703}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer can_it_do_long_exposure, topic canon THEN say able_to_do_long_exposures_2-at-canon
    support: 41
    probability: 0.7009
    alternatives: {all_no-at-canon: 0.0871, equipped_with_a_bulb-at-canon: 0.0994, not_really_no-at-canon: 0.071, no_not_equipped_with_glamour_retouch-at-canon: 0.0416}
    source: compiled
    evidence: [camera-shop-0-000510#7, camera-shop-0-000892#8]
  - rule: IF customer black_2, topic canon THEN say available_in_black-at-canon
    support: 30
    probability: 0.3038
    alternatives: {should_mention_it_is_available-at-canon: 0.1855, not_really_no-at-canon: 0.1683, not_available_in_purple-at-canon: 0.1355, not_available_in_red-at-canon: 0.1298}
    source: compiled
    evidence: [camera-shop-0-000079#6, camera-shop-0-000109#11, camera-shop-0-000556#27]
  - rule: IF customer one_of_those_mirrorless_cameras, topic canon THEN say not_really_no-at-canon
    support: 11
    probability: 0.1677
    alternatives: {not_a_mirrorless_camera-at-canon: 0.1001, all_no-at-canon: 0.0651, expensive_side-at-canon: 0.0544, not_very_light-at-canon: 0.0514}
    source: compiled
    evidence: [camera-shop-0-000502#10, camera-shop-0-001164#12, camera-shop-0-001372#10]
  - rule: IF customer how_autofocus_on_the_nikon, topic canon THEN say not_equipped_with_many_autofocus_points-at-canon
    support: 42
    probability: 0.4009
    alternatives: {not_really_no-at-canon: 0.3159, all_no-at-canon: 0.1207, great_at_high_iso-at-canon: 0.0844, not_quite_cheap-at-canon: 0.0781}
    source: compiled
    evidence: [camera-shop-0-001286#15]
  - rule: IF customer tell_about, topic canon THEN say canon_it_is_a_great_camera-at-canon
    support: 25
    probability: 0.4179
    alternatives: {one_of_our_most_popular_models-at-canon: 0.3041, not_suitable_in_white-at-canon: 0.1058, not_real_no-at-canon: 0.0932, all_no-at-canon: 0.0532}
    source: compiled
    evidence: [camera-shop-0-000878#5, camera-shop-0-000892#3, camera-shop-0-001008#7]
  - rule: IF customer what_colors_come, topic canon THEN say not_really_no-at-canon
    support: 14
    probability: 0.2373
    alternatives: {no_not_available_in_lots-at-canon: 0.1638, all_no-at-canon: 0.0883, not_available_in_purple-at-canon: 0.0831, no_unfortunately_this_one_is_not_available-at-canon: 0.0676}
    source: compiled
    evidence: [camera-shop-0-000117#9, camera-shop-0-000468#10, camera-shop-0-000469#8]
  - rule: IF customer alpha, topic canon THEN say not_full_of_artistic_modes-at-canon
    support: 27
    probability: 0.3004
    alternatives: {not_really_no-at-canon: 0.2311, no_not_full_of_preset-at-canon: 0.137, all_no-at-canon: 0.0979, lot-at-canon: 0.0878}
    source: compiled
    evidence: [camera-shop-0-000086#5, camera-shop-0-000429#7]
  - rule: IF customer one_that_is_more_available, topic canon THEN say want_quite_cheap-at-nikon
    support: 9
    probability: 0.2857
    alternatives: {sony_is_the_one_that_is_full_modes-at-sony: 0.2535, sony_is_the_one-at-sony: 0.1329, no_unfortunately_this_one_is_not_available-at-canon: 0.1761, not_available_in_white-at-canon: 0.1519}
    source: compiled
    evidence: [camera-shop-0-000923#5, camera-shop-0-001009#18]
  - rule: IF customer nikon_retouching, topic canon THEN say no_not_equipped_with_glamour_retouch-at-canon
    support: 35
    probability: 0.4952
    alternatives: {not_really_no-at-canon: 0.2388, lot-at-canon: 0.12, all_no-at-canon: 0.0811, what-at-canon: 0.0649}
    source: compiled
    evidence: [camera-shop-0-000056#7, camera-shop-0-000197#12, camera-shop-0-000199#4]
  - rule: IF customer full_frame_canon, topic canon THEN say full_frame_camera-at-canon
    support: 33
    probability: 0.4543
    alternatives: {full_frame_camera_which_makes_it_good-at-canon: 0.3751, light_2-at-canon: 0.0584, not_really_no-at-canon: 0.0574, great_i_ll_ring_you_but_at_the_counter-at-canon: 0.0548}
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer tell_me_about_2, topic canon THEN say canon_it_is_a_great_camera-at-canon
    support: 28
    probability: 0.4191
    alternatives: {one_of_our_most_popular_models-at-canon: 0.3047, not_suitable_in_white-at-canon: 0.1058, not_real_no-at-canon: 0.0933, all_no-at-canon: 0.0533}
    source: compiled
    evidence: [camera-shop-0-000080#7, camera-shop-0-000148#4, camera-shop-0-000224#3]
  - rule: IF customer canon, topic canon THEN say not_full_of_artistic_modes-at-canon
    support: 31
    probability: 0.2977
    alternatives: {not_really_no-at-canon: 0.2822, no_not_full_of_preset-at-canon: 0.1232, all_no-at-canon: 0.1126, lot-at-canon: 0.0978}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer something_dslr_instead, topic canon THEN say dslr_2-at-canon
    support: 3
    probability: 0.2621
    alternatives: {want_quite_cheap-at-nikon: 0.245, sony_is_the_one_that_is_full_modes-at-sony: 0.2067, sony_is_the_one-at-sony: 0.1126, canon_it_is_a_great_camera-at-canon: 0.1736}
    source: compiled
    evidence: [camera-shop-0-000739#6, camera-shop-0-000968#6, camera-shop-0-001009#24]
  - rule: IF customer nikon_2, topic canon THEN say not_quite_cheap-at-canon
    support: 27
    probability: 0.3359
    alternatives: {not_really_no-at-canon: 0.3112, not_very_light-at-canon: 0.1409, expensive_side-at-canon: 0.1124, all_no-at-canon: 0.0996}
    source: compiled
    evidence: [camera-shop-0-000081#3, camera-shop-0-000136#3, camera-shop-0-000158#4]
  - rule: IF customer black_camera, topic canon THEN say available_in_black-at-canon
    support: 21
    probability: 0.2094
    alternatives: {not_really_no-at-canon: 0.1609, not_available_in_red-at-canon: 0.1333, should_mention_it_is_available-at-canon: 0.1271, not_available_in_purple-at-canon: 0.1202}
    source: compiled
    evidence: [camera-shop-0-000002#6, camera-shop-0-000007#12, camera-shop-0-000414#9]
  - rule: IF customer how_much_3, topic canon THEN say not_quite_cheap-at-canon
    support: 31
    probability: 0.3543
    alternatives: {not_really_no-at-canon: 0.2974, not_very_light-at-canon: 0.1296, expensive_side-at-canon: 0.1245, all_no-at-canon: 0.0942}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_easy_to_just_point, topic canon THEN say not_really_no-at-canon
    support: 14
    probability: 0.3596
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-canon: 0.319, all_no-at-canon: 0.131, not_equipped_with_many_autofocus_points-at-canon: 0.0933, no_not_full_of_preset-at-canon: 0.097}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer sony_2, topic canon THEN say not_very_light-at-canon
    support: 21
    probability: 0.3062
    alternatives: {not_really_no-at-canon: 0.2524, quite_heavy-at-canon: 0.1509, not_quite_cheap-at-canon: 0.1131, expensive_side-at-canon: 0.0922}
    source: compiled
    evidence: [camera-shop-0-000000#7, camera-shop-0-000054#4, camera-shop-0-000081#7]
  - rule: IF customer bulb_mode, topic canon THEN say equipped_with_a_bulb-at-canon
    support: 18
    probability: 0.2495
    alternatives: {not_really_no-at-canon: 0.2021, all_no-at-canon: 0.0856, no_not_full_of_preset-at-canon: 0.0761, not_full_of_artistic_modes-at-canon: 0.0636}
    source: compiled
    evidence: [camera-shop-0-000027#3, camera-shop-0-000404#14, camera-shop-0-000681#11]
  - rule: IF customer one_that_is_more_available_2, topic canon THEN say want_quite_cheap-at-nikon
    support: 7
    probability: 0.2947
    alternatives: {sony_is_the_one_that_is_full_modes-at-sony: 0.2592, sony_is_the_one-at-sony: 0.117, no_it_is_not_available_in_pink-at-canon: 0.1731, all_no-at-canon: 0.156}
    source: compiled
    evidence: [camera-shop-0-000007#17, camera-shop-0-000049#15, camera-shop-0-000067#8]
  - rule: IF customer how_autofocus_sony, topic canon THEN say not_equipped_with_many_autofocus_points-at-canon
    support: 27
    probability: 0.4108
    alternatives: {not_really_no-at-canon: 0.308, all_no-at-canon: 0.1172, great_at_high_iso-at-canon: 0.086, not_quite_cheap-at-canon: 0.0781}
    source: compiled
    evidence: [camera-shop-0-000040#7, camera-shop-0-000047#3, camera-shop-0-000108#10]
  - rule: IF customer camera_mirrorless, topic canon THEN say not_really_no-at-canon
    support: 4
    probability: 0.1092
    alternatives: {not_a_mirrorless_camera-at-canon: 0.0495, all_no-at-canon: 0.0449, great_at_high_iso-at-canon: 0.0381, expensive_side-at-canon: 0.0327}
    source: compiled
    evidence: [camera-shop-0-000868#14, camera-shop-0-001039#8, camera-shop-0-001568#9]
  - rule: IF customer thank_2, topic canon THEN say thanks_3-at-canon
    support: 7
    probability: 0.4883
    alternatives: {can_i_help-at-canon: 0.2051, thank_could_for_coming-at-canon: 0.1508, canon_it_is_a_great_camera-at-canon: 0.0835, not_really_no-at-canon: 0.0722}
    source: compiled
    evidence: [camera-shop-0-000859#4, camera-shop-0-001105#19]
  - rule: IF customer much, topic canon THEN say thanks_3-at-canon
    support: 12
    probability: 0.3401
    alternatives: {can_i_help-at-canon: 0.1439, thank_could_for_coming-at-canon: 0.1149, let-at-canon: 0.2582, light_2-at-canon: 0.1429}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000160#12, camera-shop-0-000166#12]
  - rule: IF customer bulb_exposures, topic canon THEN say equipped_with_a_bulb-at-canon
    support: 19
    probability: 0.4897
    alternatives: {not_really_no-at-canon: 0.2181, no_not_equipped_with_glamour_retouch-at-canon: 0.0923, able_to_do_long_exposures_2-at-canon: 0.1021, all_no-at-canon: 0.0978}
    source: compiled
    evidence: [camera-shop-0-000338#13, camera-shop-0-000537#4, camera-shop-0-000625#6]
  - rule: IF customer canon_weigh_a_lot, topic canon THEN say quite_heavy-at-canon
    support: 21
    probability: 0.4295
    alternatives: {not_very_light-at-canon: 0.18, not_really_no-at-canon: 0.1711, not_suitable_in_white-at-canon: 0.1081, expensive_side-at-canon: 0.0973}
    source: compiled
    evidence: [camera-shop-0-000014#8, camera-shop-0-000098#6, camera-shop-0-000211#5]
  - rule: IF customer one_do_long_exposure, topic canon THEN say able_to_do_long_exposures_2-at-canon
    support: 22
    probability: 0.7005
    alternatives: {all_no-at-canon: 0.0872, equipped_with_a_bulb-at-canon: 0.1005, not_really_no-at-canon: 0.072, no_not_equipped_with_glamour_retouch-at-canon: 0.0398}
    source: compiled
    evidence: [camera-shop-0-000147#12, camera-shop-0-000177#7, camera-shop-0-000464#5]
  - rule: IF customer dslr, topic canon THEN say dslr_2-at-canon
    support: 18
    probability: 0.4669
    alternatives: {not_really_no-at-canon: 0.2478, great_at_high_iso-at-canon: 0.0989, expensive_side-at-canon: 0.0945, all_no-at-canon: 0.0919}
    source: compiled
    evidence: [camera-shop-0-000062#13, camera-shop-0-000083#5, camera-shop-0-000301#11]
  - rule: IF customer nikon_light, topic canon THEN say not_very_light-at-canon
    support: 18
    probability: 0.3247
    alternatives: {not_really_no-at-canon: 0.2265, quite_heavy-at-canon: 0.167, not_quite_cheap-at-canon: 0.1082, expensive_side-at-canon: 0.0885}
    source: compiled
    evidence: [camera-shop-0-000117#5, camera-shop-0-000147#9, camera-shop-0-000233#8]
  - rule: IF customer can_long_exposure_2, topic canon THEN say able_to_do_long_exposures_2-at-canon
    support: 19
    probability: 0.5865
    alternatives: {not_really_no-at-canon: 0.1401, all_no-at-canon: 0.1043, equipped_with_a_bulb-at-canon: 0.0982, fully_manual_if_you_want-at-canon: 0.0709}
    source: compiled
    evidence: [camera-shop-0-000382#7, camera-shop-0-000748#16, camera-shop-0-000809#15]
  - rule: IF customer come_in_silver, topic canon THEN say no_unfortunately_this_one_is_not_available-at-canon
    support: 20
    probability: 0.3322
    alternatives: {not_really_no-at-canon: 0.276, no_it_is_not_available_in_pink-at-canon: 0.1119, all_no-at-canon: 0.1023, not_available_in_purple-at-canon: 0.0986}
    source: compiled
    evidence: [camera-shop-0-000737#5, camera-shop-0-000896#7]
  - rule: IF customer eos_do_beauty_retouching, topic canon THEN say not_really_no-at-canon
    support: 8
    probability: 0.3373
    alternatives: {no_not_equipped_with_glamour_retouch-at-canon: 0.3161, all_no-at-canon: 0.1241, lot-at-canon: 0.1224, no_not_full_of_preset-at-canon: 0.0968}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer version, topic canon THEN say anything_else-at-canon
    support: 4
    probability: 0.3884
    alternatives: {what-at-canon: 0.2161, not_really_no-at-canon: 0.1735, great_at_high_iso-at-canon: 0.1176, fully_manual_if_you_want-at-canon: 0.1045}
    source: compiled
    evidence: [camera-shop-0-000280#4, camera-shop-0-001413#4, camera-shop-0-001650#3]
  - rule: IF customer canon_eos_have_preset_modes, topic canon THEN say not_really_no-at-canon
    support: 9
    probability: 0.2858
    alternatives: {no_not_full_of_preset-at-canon: 0.2225, all_no-at-canon: 0.1308, not_full_of_artistic_modes-at-canon: 0.107, lot-at-canon: 0.0917}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer canon_a_dslr, topic canon THEN say dslr_2-at-canon
    support: 23
    probability: 0.6435
    alternatives: {one_of_our_most_popular_models-at-canon: 0.0946, not_really_no-at-canon: 0.1305, expensive_side-at-canon: 0.0749, not_very_light-at-canon: 0.0564}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer weigh_a_lot, topic canon THEN say not_really_no-at-canon
    support: 6
    probability: 0.1971
    alternatives: {quite_heavy-at-canon: 0.191, not_very_light-at-canon: 0.0988, all_no-at-canon: 0.0715, expensive_side-at-canon: 0.0638}
    source: compiled
    evidence: [camera-shop-0-000021#6, camera-shop-0-000123#9, camera-shop-0-000829#5]
  - rule: IF customer how_many_points, topic canon THEN say not_really_no-at-canon
    support: 6
    probability: 0.3323
    alternatives: {not_equipped_with_many_autofocus_points-at-canon: 0.3248, all_no-at-canon: 0.128, great_at_high_iso-at-canon: 0.1134, not_quite_cheap-at-canon: 0.0841}
    source: compiled
    evidence: [camera-shop-0-000444#9, camera-shop-0-000581#17, camera-shop-0-000742#36]
  - rule: IF customer sony_full_manual_control, topic canon THEN say fully_manual_if_you_want-at-canon
    support: 22
    probability: 0.5486
    alternatives: {one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.309, not_really_no-at-canon: 0.0559, full_frame_camera-at-canon: 0.049, full_frame_camera_which_makes_it_good-at-canon: 0.0375}
    source: compiled
    evidence: [camera-shop-0-000051#5, camera-shop-0-000052#20, camera-shop-0-000460#3]
  - rule: IF customer much_2, topic canon THEN say anything_else-at-canon
    support: 7
    probability: 0.5572
    alternatives: {what-at-canon: 0.2967, not_really_no-at-canon: 0.0592, not_quite_cheap-at-canon: 0.0527, what_kind_of_photos-at-canon: 0.0341}
    source: compiled
    evidence: [camera-shop-0-000558#4, camera-shop-0-001426#9, camera-shop-0-001616#18]
  - rule: IF customer come_in_different_colors_2, topic canon THEN say not_really_no-at-canon
    support: 11
    probability: 0.1895
    alternatives: {no_not_available_in_lots-at-canon: 0.097, all_no-at-canon: 0.0713, not_available_in_purple-at-canon: 0.056, no_not_full_of_preset-at-canon: 0.0547}
    source: compiled
    evidence: [camera-shop-0-000010#11, camera-shop-0-000027#4, camera-shop-0-000107#8]
  - rule: IF customer thank_3, topic canon THEN say thanks_3-at-canon
    support: 9
    probability: 0.3377
    alternatives: {can_i_help-at-canon: 0.1361, thank_could_for_coming-at-canon: 0.1078, let-at-canon: 0.2657, not_really_no-at-canon: 0.1528}
    source: compiled
    evidence: [camera-shop-0-000031#12, camera-shop-0-000057#10, camera-shop-0-000119#13]
  - rule: IF customer coming_before_a_camera, topic canon THEN say anything_else-at-canon
    support: 2
    probability: 0.1983
    alternatives: {what-at-canon: 0.1136, not_really_no-at-canon: 0.1017, canon_it_is_a_great_camera-at-canon: 0.0899, one_of_our_most_popular_models-at-canon: 0.0734}
    source: compiled
    evidence: [camera-shop-0-000040#3, camera-shop-0-000160#6, camera-shop-0-000176#4]
  - rule: IF customer what_but_nikon, topic canon THEN say canon_it_is_a_great_camera-at-canon
    support: 2
    probability: 0.3428
    alternatives: {one_of_our_most_popular_models-at-canon: 0.2583, anything_else-at-canon: 0.1609, not_really_no-at-canon: 0.1387, not_suitable_in_white-at-canon: 0.0993}
    source: compiled
    evidence: [camera-shop-0-000685#5, camera-shop-0-001266#8]
  - rule: IF customer come_in_red, topic canon THEN say not_available_in_red-at-canon
    support: 14
    probability: 0.2265
    alternatives: {not_really_no-at-canon: 0.211, available_in_black-at-canon: 0.1424, not_available_in_purple-at-canon: 0.1393, all_no-at-canon: 0.0834}
    source: compiled
    evidence: [camera-shop-0-000042#6, camera-shop-0-000114#4, camera-shop-0-000176#3]
  - rule: IF customer sony_mirrorless, topic canon THEN say not_a_mirrorless_camera-at-canon
    support: 17
    probability: 0.3948
    alternatives: {not_really_no-at-canon: 0.2889, expensive_side-at-canon: 0.1189, all_no-at-canon: 0.099, not_quite_cheap-at-canon: 0.0984}
    source: compiled
    evidence: [camera-shop-0-001237#19]
  - rule: IF customer sony_come_in_pink, topic canon THEN say no_it_is_not_available_in_pink-at-canon
    support: 14
    probability: 0.3632
    alternatives: {not_really_no-at-canon: 0.2049, now_unfortunately_this_one_is_not_available-at-canon: 0.1634, no_unfortunately_this_one_is_not_available-at-canon: 0.1264, not_available_in_purple-at-canon: 0.1245}
    source: compiled
    evidence: [camera-shop-0-000411#17, camera-shop-0-000582#6, camera-shop-0-001105#25]
  - rule: IF customer nikon_come_colors, topic canon THEN say no_not_available_in_lots-at-canon
    support: 17
    probability: 0.4008
    alternatives: {not_really_no-at-canon: 0.2591, not_available_in_purple-at-canon: 0.1359, no_unfortunately_this_one_is_not_available-at-canon: 0.1059, not_available_in_white-at-canon: 0.0984}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer art_filters_on_that_one, topic canon THEN say not_really_no-at-canon
    support: 9
    probability: 0.3142
    alternatives: {not_full_of_artistic_modes-at-canon: 0.2482, all_no-at-canon: 0.1246, no_not_full_of_preset-at-canon: 0.1245, lot-at-canon: 0.1014}
    source: compiled
    evidence: [camera-shop-0-000140#4, camera-shop-0-000278#11, camera-shop-0-000390#12]
  - rule: IF customer come_in_silver_2, topic canon THEN say no_unfortunately_this_one_is_not_available-at-canon
    support: 8
    probability: 0.2039
    alternatives: {not_really_no-at-canon: 0.1995, no_it_is_not_available_in_pink-at-canon: 0.0887, all_no-at-canon: 0.0779, no_not_full_of_preset-at-canon: 0.0695}
    source: compiled
    evidence: [camera-shop-0-000028#16, camera-shop-0-000445#6, camera-shop-0-000533#5]
  - rule: IF customer coolpix_a_dslr, topic canon THEN say dslr_2-at-canon
    support: 13
    probability: 0.5181
    alternatives: {not_really_no-at-canon: 0.223, expensive_side-at-canon: 0.0973, all_no-at-canon: 0.0834, not_very_light-at-canon: 0.0782}
    source: compiled
    evidence: [camera-shop-0-000320#4]
  - rule: IF customer can_i_get_this_nikon_in_black, topic canon THEN say available_in_black-at-canon
    support: 11
    probability: 0.3212
    alternatives: {should_mention_it_is_available-at-canon: 0.2071, not_available_in_red-at-canon: 0.1415, not_available_in_purple-at-canon: 0.1367, not_really_no-at-canon: 0.1182}
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want, topic canon THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 8
    probability: 0.3838
    alternatives: {canon_fully_manual_if_you_want-at-canon: 0.3358, fully_manual_if_you_want-at-canon: 0.1476, one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.0809, want_quite_cheap-at-nikon: 0.0519}
    source: compiled
    evidence: [camera-shop-0-000007#27, camera-shop-0-000060#6, camera-shop-0-000238#20]
  - rule: IF customer able_to_do_long_exposures, topic canon THEN say able_to_do_long_exposures_2-at-canon
    support: 5
    probability: 0.5286
    alternatives: {not_really_no-at-canon: 0.1987, all_no-at-canon: 0.1199, equipped_with_a_bulb-at-canon: 0.0936, no_not_full_of_preset-at-canon: 0.0591}
    source: compiled
    evidence: [camera-shop-0-000870#32, camera-shop-0-001180#13, camera-shop-0-001341#16]
  - rule: IF customer camera_come_in_silver, topic canon THEN say no_unfortunately_this_one_is_not_available-at-canon
    support: 14
    probability: 0.381
    alternatives: {not_really_no-at-canon: 0.2208, no_it_is_not_available_in_pink-at-canon: 0.1195, not_available_in_purple-at-canon: 0.1001, not_available_in_white-at-canon: 0.097}
    source: compiled
    evidence: [camera-shop-0-000526#24, camera-shop-0-001192#14, camera-shop-0-001300#10]
  - rule: IF customer white_version, topic canon THEN say not_really_no-at-canon
    support: 3
    probability: 0.2578
    alternatives: {not_available_in_white-at-canon: 0.1812, all_no-at-canon: 0.1211, now_unfortunately_this_one_is_not_available-at-canon: 0.0982, not_available_in_purple-at-canon: 0.0801}
    source: compiled
    evidence: [camera-shop-0-000439#11, camera-shop-0-000750#12, camera-shop-0-001009#8]
  - rule: IF customer one_that_is_more_quite, topic canon THEN say want_quite_cheap-at-nikon
    support: 9
    probability: 0.4431
    alternatives: {sony_is_the_one_that_is_full_modes-at-sony: 0.2026, sony_is_the_one-at-sony: 0.103, not_really_no-at-canon: 0.168, expensive_side-at-canon: 0.0832}
    source: compiled
    evidence: [camera-shop-0-000213#13, camera-shop-0-000225#13, camera-shop-0-000232#8]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic canon THEN say not_really_no-at-canon
    support: 4
    probability: 0.2667
    alternatives: {not_a_mirrorless_camera-at-canon: 0.1629, all_no-at-canon: 0.0992, not_quite_cheap-at-canon: 0.0887, no_not_full_of_preset-at-canon: 0.076}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer points, topic canon THEN say can_i_help-at-middle
    support: 7
    probability: 0.6006
    alternatives: {thanks_2-at-sony: 0.1716, able_to_do_long_exposures_2-at-canon: 0.0944, not_really_no-at-canon: 0.074, not_equipped_with_many_autofocus_points-at-canon: 0.0594}
    source: compiled
    evidence: [camera-shop-0-000006#1, camera-shop-0-000012#1, camera-shop-0-000030#1]
  - rule: IF customer what_colors_does_this_canon_come, topic canon THEN say not_really_no-at-canon
    support: 5
    probability: 0.2693
    alternatives: {no_not_available_in_lots-at-canon: 0.1834, all_no-at-canon: 0.1008, not_available_in_purple-at-canon: 0.0847, no_not_full_of_preset-at-canon: 0.0765}
    source: compiled
    evidence: [camera-shop-0-000094#13, camera-shop-0-000192#8, camera-shop-0-000611#5]
  - rule: IF customer white_sony, topic canon THEN say not_available_in_white-at-canon
    support: 9
    probability: 0.2788
    alternatives: {not_really_no-at-canon: 0.2204, now_unfortunately_this_one_is_not_available-at-canon: 0.1427, all_no-at-canon: 0.1241, no_unfortunately_this_one_is_not_available-at-canon: 0.098}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000082#6, camera-shop-0-000088#8]
  - rule: IF customer can_i_control_everything_manually_coolpix, topic canon THEN say fully_manual_if_you_want-at-canon
    support: 9
    probability: 0.4868
    alternatives: {one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.2829, not_really_no-at-canon: 0.1155, full_frame_camera-at-canon: 0.0625, all_no-at-canon: 0.0523}
    source: compiled
    evidence: [camera-shop-0-000464#3, camera-shop-0-000504#5, camera-shop-0-000539#7]
  - rule: IF customer can_could_tell_me_about, topic canon THEN say canon_it_is_a_great_camera-at-canon
    support: 10
    probability: 0.423
    alternatives: {one_of_our_most_popular_models-at-canon: 0.3067, not_suitable_in_white-at-canon: 0.1055, not_real_no-at-canon: 0.0927, all_no-at-canon: 0.0486}
    source: compiled
    evidence: [camera-shop-0-000075#7, camera-shop-0-000223#2, camera-shop-0-000595#3]
  - rule: IF customer something_equipped_with_many_autofocus_points, topic canon THEN say equipped_with_many_autofocus_points_sony-at-sony
    support: 5
    probability: 0.4326
    alternatives: {want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon: 0.2596, equipped_with_many_autofocus_points_sony-at-nikon: 0.1731, not_really_no-at-canon: 0.0795, not_equipped_with_many_autofocus_points-at-canon: 0.0553}
    source: compiled
    evidence: [camera-shop-0-000491#4]
  - rule: IF customer something_fully_manual_if_you_want_instead, topic canon THEN say canon_fully_manual_if_you_want-at-canon
    support: 4
    probability: 0.3545
    alternatives: {want_the_sony_it_is_fully_manual-at-sony: 0.3545, fully_manual_if_you_want-at-canon: 0.1514, one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.0841, sony_is_the_one_that_is_full_modes-at-sony: 0.0554}
    source: compiled
    evidence: [camera-shop-0-000147#6, camera-shop-0-000412#7]
  - rule: IF customer most_thank_exposure, topic canon THEN say nikon_the_sony-at-counter
    support: 2
    probability: 0.0447
    alternatives: {not_very_light-at-canon: 0.0339, all_no-at-canon: 0.0336, not_a_mirrorless_camera-at-canon: 0.0295, expensive_side-at-canon: 0.0288}
    source: compiled
    evidence: [camera-shop-0-000859#5, camera-shop-0-000920#8]
  - rule: IF customer point_and_shoot_sony, topic canon THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 10
    probability: 0.4321
    alternatives: {not_really_no-at-canon: 0.3139, all_no-at-canon: 0.1087, expensive_side-at-canon: 0.0757, not_quite_cheap-at-canon: 0.0696}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000605#10, camera-shop-0-000866#7]
  - rule: IF customer purple, topic canon THEN say not_available_in_purple-at-canon
    support: 9
    probability: 0.252
    alternatives: {not_really_no-at-canon: 0.2157, available_in_black-at-canon: 0.1459, not_available_in_red-at-canon: 0.1319, no_not_available_in_lots-at-canon: 0.0837}
    source: compiled
    evidence: [camera-shop-0-001892#9]
  - rule: IF customer one_that_is_more_equipped, topic canon THEN say no_not_equipped_with_glamour_retouch-at-canon
    support: 2
    probability: 0.286
    alternatives: {equipped_with_a_bulb-at-canon: 0.2537, not_really_no-at-canon: 0.2211, not_available_in_red-at-canon: 0.0969, lot-at-canon: 0.0925}
    source: compiled
    evidence: [camera-shop-0-000345#6]
  - rule: IF customer something_full_of_preset_modes_instead, topic canon THEN say sony_is_the_one_that_is_full_modes-at-sony
    support: 6
    probability: 0.3526
    alternatives: {no_not_full_of_preset-at-canon: 0.2029, not_really_no-at-canon: 0.2146, not_full_of_artistic_modes-at-canon: 0.1236, all_no-at-canon: 0.1063}
    source: compiled
    evidence: [camera-shop-0-000355#6, camera-shop-0-000521#9, camera-shop-0-000909#10]
  - rule: IF customer nikon_have_artistic_modes, topic canon THEN say not_full_of_artistic_modes-at-canon
    support: 8
    probability: 0.3092
    alternatives: {not_really_no-at-canon: 0.2693, no_not_full_of_preset-at-canon: 0.122, all_no-at-canon: 0.1105, lot-at-canon: 0.0987}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer shot_photos_canon, topic canon THEN say canon_it_is_a_great_camera-at-canon
    support: 2
    probability: 0.2147
    alternatives: {one_of_our_most_popular_models-at-canon: 0.1589, anything_else-at-canon: 0.1185, fully_manual_if_you_want-at-canon: 0.1081, equipped_with_a_bulb-at-canon: 0.0759}
    source: compiled
    evidence: [camera-shop-0-001034#6, camera-shop-0-001089#14]
  - rule: IF customer nikon_3, topic canon THEN say expensive_side-at-canon
    support: 6
    probability: 0.369
    alternatives: {not_really_no-at-canon: 0.1865, camera_is_on_the_expensive_side-at-canon: 0.1185, not_a_mirrorless_camera-at-canon: 0.0855, not_quite_cheap-at-canon: 0.0839}
    source: compiled
    evidence: [camera-shop-0-000040#4, camera-shop-0-000257#14, camera-shop-0-000440#3]
  - rule: IF customer one_expensive_side, topic canon THEN say expensive_side-at-canon
    support: 6
    probability: 0.4841
    alternatives: {not_really_no-at-canon: 0.1716, camera_is_on_the_expensive_side-at-canon: 0.137, dslr_2-at-canon: 0.1197, not_quite_cheap-at-canon: 0.0877}
    source: compiled
    evidence: [camera-shop-0-000464#4, camera-shop-0-001072#9, camera-shop-0-001570#7]
  - rule: IF customer can_i_control_nothing_manually_on_this_one, topic canon THEN say fully_manual_if_you_want-at-canon
    support: 3
    probability: 0.4966
    alternatives: {one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.282, dslr_2-at-canon: 0.1036, not_really_no-at-canon: 0.0712, full_frame_camera-at-canon: 0.0466}
    source: compiled
    evidence: [camera-shop-0-000077#10, camera-shop-0-000221#11, camera-shop-0-001284#9]
  - rule: IF customer camera_heavy, topic canon THEN say quite_heavy-at-canon
    support: 5
    probability: 0.2116
    alternatives: {not_really_no-at-canon: 0.1831, not_very_light-at-canon: 0.128, no_it_is_not_a_point_and_shoot_camera-at-canon: 0.0835, expensive_side-at-canon: 0.0778}
    source: compiled
    evidence: [camera-shop-0-000206#6, camera-shop-0-000246#7, camera-shop-0-000293#7]
  - rule: IF customer heavy, topic canon THEN say quite_heavy-at-canon
    support: 8
    probability: 0.4442
    alternatives: {not_really_no-at-canon: 0.2008, not_very_light-at-canon: 0.1733, not_suitable_in_white-at-canon: 0.0979, expensive_side-at-canon: 0.0838}
    source: compiled
    evidence: [camera-shop-0-000258#7, camera-shop-0-000680#12, camera-shop-0-000837#5]
  - rule: IF customer how_heavy_is_the_canon, topic canon THEN say not_really_no-at-canon
    support: 3
    probability: 0.254
    alternatives: {not_very_light-at-canon: 0.1905, quite_heavy-at-canon: 0.0958, all_no-at-canon: 0.0897, not_quite_cheap-at-canon: 0.0862}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer canon_have_bulb, topic canon THEN say equipped_with_a_bulb-at-canon
    support: 10
    probability: 0.6159
    alternatives: {not_really_no-at-canon: 0.1325, able_to_do_long_exposures_2-at-canon: 0.1089, no_not_full_of_preset-at-canon: 0.0731, all_no-at-canon: 0.0697}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer thank_i_ll_buy, topic canon THEN say ring_you_up_at_the_counter-at-canon
    support: 6
    probability: 0.3037
    alternatives: {canon_it_is_a_great_camera-at-canon: 0.2116, not_really_no-at-canon: 0.1867, one_of_our_most_popular_models-at-canon: 0.1758, let-at-canon: 0.1222}
    source: compiled
    evidence: [camera-shop-0-000093#13, camera-shop-0-000107#12, camera-shop-0-000239#4]
  - rule: IF customer nikon_bulb, topic canon THEN say equipped_with_a_bulb-at-canon
    support: 7
    probability: 0.4888
    alternatives: {not_really_no-at-canon: 0.2031, able_to_do_long_exposures_2-at-canon: 0.1173, all_no-at-canon: 0.0972, no_not_full_of_preset-at-canon: 0.0936}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer come, topic canon THEN say no_unfortunately_this_one_is_not_available-at-canon
    support: 3
    probability: 0.1988
    alternatives: {canon_it_is_a_great_camera-at-canon: 0.1689, not_really_no-at-canon: 0.1459, one_of_our_most_popular_models-at-canon: 0.1324, expensive_side-at-canon: 0.1047}
    source: compiled
    evidence: [camera-shop-0-001310#4, camera-shop-0-001516#8]
  - rule: IF customer thank_which, topic canon THEN say thanks_3-at-canon
    support: 4
    probability: 0.3399
    alternatives: {can_i_help-at-canon: 0.1495, thank_could_for_coming-at-canon: 0.1127, let-at-canon: 0.253, light_2-at-canon: 0.145}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer thank_about, topic canon THEN say thanks_2-at-sony
    support: 2
    probability: 0.3934
    alternatives: {time-at-nikon: 0.3934, canon_it_is_a_great_camera-at-canon: 0.0866, one_of_our_most_popular_models-at-canon: 0.0679, not_really_no-at-canon: 0.0587}
    source: compiled
    evidence: [camera-shop-0-001005#9]
  - rule: IF customer one_that_is_more_full_modes, topic canon THEN say sony_is_the_one_that_is_full_modes-at-sony
    support: 6
    probability: 0.4968
    alternatives: {want_quite_cheap-at-nikon: 0.1178, not_really_no-at-canon: 0.1588, not_full_of_artistic_modes-at-canon: 0.1291, no_not_full_of_preset-at-canon: 0.0974}
    source: compiled
    evidence: [camera-shop-0-000194#12, camera-shop-0-000448#10, camera-shop-0-000581#18]
  - rule: IF customer camera_expensive, topic canon THEN say expensive_side-at-canon
    support: 7
    probability: 0.4614
    alternatives: {not_really_no-at-canon: 0.221, camera_is_on_the_expensive_side-at-canon: 0.1368, not_quite_cheap-at-canon: 0.0952, not_very_light-at-canon: 0.0856}
    source: compiled
    evidence: [camera-shop-0-000061#5, camera-shop-0-000331#25, camera-shop-0-000404#17]
  - rule: IF customer sony_have_a_full_frame_sensor, topic canon THEN say full_frame_camera-at-canon
    support: 7
    probability: 0.4004
    alternatives: {full_frame_camera_which_makes_it_good-at-canon: 0.3295, not_really_no-at-canon: 0.1495, light_2-at-canon: 0.0637, all_no-at-canon: 0.0569}
    source: compiled
    evidence: [camera-shop-0-000428#5, camera-shop-0-000546#3, camera-shop-0-000712#11]
  - rule: IF customer eos_cheap, topic canon THEN say not_quite_cheap-at-canon
    support: 6
    probability: 0.3675
    alternatives: {not_really_no-at-canon: 0.2941, not_very_light-at-canon: 0.1293, expensive_side-at-canon: 0.1162, all_no-at-canon: 0.0929}
    source: compiled
    evidence: [camera-shop-0-000025#11, camera-shop-0-000429#4, camera-shop-0-000682#8]
  - rule: IF customer can_it_do_bulb_exposures, topic canon THEN say equipped_with_a_bulb-at-canon
    support: 6
    probability: 0.375
    alternatives: {not_really_no-at-canon: 0.2621, all_no-at-canon: 0.1109, no_not_full_of_preset-at-canon: 0.0917, great_at_high_iso-at-canon: 0.0842}
    source: compiled
    evidence: [camera-shop-0-000080#8]
  - rule: IF customer white_version_of_the_eos, topic canon THEN say not_really_no-at-canon
    support: 3
    probability: 0.2053
    alternatives: {not_available_in_white-at-canon: 0.106, all_no-at-canon: 0.0902, no_not_full_of_preset-at-canon: 0.0609, no_unfortunately_this_one_is_not_available-at-canon: 0.0555}
    source: compiled
    evidence: [camera-shop-0-000819#18, camera-shop-0-001243#7, camera-shop-0-001494#11]
  - rule: IF customer nikon_coolpix_come_in_pink, topic canon THEN say no_it_is_not_available_in_pink-at-canon
    support: 8
    probability: 0.3937
    alternatives: {not_really_no-at-canon: 0.2034, now_unfortunately_this_one_is_not_available-at-canon: 0.1756, no_unfortunately_this_one_is_not_available-at-canon: 0.1364, not_available_in_white-at-canon: 0.0908}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer canon_eos_pricey, topic canon THEN say expensive_side-at-canon
    support: 7
    probability: 0.5144
    alternatives: {not_really_no-at-canon: 0.1651, camera_is_on_the_expensive_side-at-canon: 0.1553, not_quite_cheap-at-canon: 0.0877, not_very_light-at-canon: 0.0775}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000105#21, camera-shop-0-000750#5]
  - rule: IF customer something_equipped_with_glamour_retouch_effects, topic canon THEN say no_not_equipped_with_glamour_retouch-at-canon
    support: 2
    probability: 0.5082
    alternatives: {not_really_no-at-canon: 0.2333, lot-at-canon: 0.1209, all_no-at-canon: 0.0788, equipped_with_a_bulb-at-canon: 0.0588}
    source: compiled
    evidence: [camera-shop-0-000144#16, camera-shop-0-000258#21, camera-shop-0-001556#10]
  - rule: IF customer something_quite_cheap_instead, topic canon THEN say want_quite_cheap-at-nikon
    support: 5
    probability: 0.4337
    alternatives: {not_quite_cheap-at-canon: 0.1926, sony_is_the_one_that_is_full_modes-at-sony: 0.1158, not_really_no-at-canon: 0.1819, expensive_side-at-canon: 0.076}
    source: compiled
    evidence: [camera-shop-0-000238#35, camera-shop-0-000933#8, camera-shop-0-001312#10]
  - rule: IF customer white_version_of_the_nikon, topic canon THEN say not_available_in_white-at-canon
    support: 5
    probability: 0.2585
    alternatives: {not_really_no-at-canon: 0.2469, now_unfortunately_this_one_is_not_available-at-canon: 0.1329, all_no-at-canon: 0.1327, no_unfortunately_this_one_is_not_available-at-canon: 0.0923}
    source: compiled
    evidence: [camera-shop-0-000369#7, camera-shop-0-000651#5, camera-shop-0-000722#8]
  - rule: IF customer and, topic canon THEN say not_great_at_high_iso-at-sony
    support: 2
    probability: 0.654
    alternatives: {anything_else-at-canon: 0.1325, great_at_high_iso-at-canon: 0.1045, what-at-canon: 0.0698, which_makes_it_good_or_art_school-at-canon: 0.0391}
    source: compiled
    evidence: [camera-shop-0-000762#4, camera-shop-0-001884#39]
  - rule: IF customer night_iso, topic canon THEN say great_at_high_iso-at-canon
    support: 3
    probability: 0.4029
    alternatives: {anything_else-at-canon: 0.1654, which_makes_it_good_or_art_school-at-canon: 0.1502, not_really_no-at-canon: 0.1177, what-at-canon: 0.0925}
    source: compiled
    evidence: [camera-shop-0-000511#10, camera-shop-0-000598#8]
  - rule: IF customer one_that_is_more_equipped_with_many_autofocus, topic canon THEN say not_equipped_with_many_autofocus_points-at-canon
    support: 2
    probability: 0.3755
    alternatives: {not_really_no-at-canon: 0.305, equipped_with_many_autofocus_points_sony-at-nikon: 0.1263, all_no-at-canon: 0.1172, not_quite_cheap-at-canon: 0.076}
    source: compiled
    evidence: [camera-shop-0-000018#7]
  - rule: IF customer camera_come_in_red, topic canon THEN say not_available_in_red-at-sony
    support: 3
    probability: 0.7742
    alternatives: {not_really_no-at-canon: 0.0934, not_available_in_red-at-canon: 0.0572, not_available_in_purple-at-canon: 0.0394, all_no-at-canon: 0.0357}
    source: compiled
    evidence: [camera-shop-0-000038#8]
  - rule: IF customer how_much_is_this_canon, topic canon THEN say not_really_no-at-canon
    support: 5
    probability: 0.1839
    alternatives: {all_no-at-canon: 0.0702, no_not_full_of_preset-at-canon: 0.0586, not_equipped_with_many_autofocus_points-at-canon: 0.0537, not_quite_cheap-at-canon: 0.0534}
    source: compiled
    evidence: [camera-shop-0-000042#9, camera-shop-0-000849#5, camera-shop-0-001438#1]
  - rule: IF customer thanks, topic canon THEN say thanks_2-at-sony
    support: 3
    probability: 0.2058
    alternatives: {canon_it_is_a_great_camera-at-canon: 0.097, thanks_3-at-canon: 0.0904, one_of_our_most_popular_models-at-canon: 0.0743, let-at-canon: 0.07}
    source: compiled
    evidence: [camera-shop-0-000522#4, camera-shop-0-000580#15, camera-shop-0-000829#9]
  - rule: IF customer i, topic canon THEN say anything_else-at-canon
    support: 4
    probability: 0.622
    alternatives: {what-at-canon: 0.3247, what_kind_of_photos-at-canon: 0.0353, not_really_no-at-canon: 0.0104, let-at-canon: 0.0075}
    source: compiled
    evidence: [camera-shop-0-000061#4]
  - rule: IF customer i_2, topic canon THEN say anything_else-at-canon
    support: 3
    probability: 0.5304
    alternatives: {what-at-canon: 0.2784, able_to_do_long_exposures_2-at-canon: 0.123, not_really_no-at-canon: 0.0343, what_kind_of_photos-at-canon: 0.034}
    source: compiled
    evidence: [camera-shop-0-000232#4]
  - rule: IF customer tell_me_about_sony, topic canon THEN say canon_it_is_a_great_camera-at-canon
    support: 6
    probability: 0.4229
    alternatives: {one_of_our_most_popular_models-at-canon: 0.3066, not_suitable_in_white-at-canon: 0.1055, not_real_no-at-canon: 0.0926, all_no-at-canon: 0.0485}
    source: compiled
    evidence: [camera-shop-0-001341#15]
  - rule: IF customer point_any_shoot, topic canon THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 3
    probability: 0.5326
    alternatives: {not_really_no-at-canon: 0.2668, all_no-at-canon: 0.088, expensive_side-at-canon: 0.057, not_equipped_with_many_autofocus_points-at-canon: 0.0557}
    source: compiled
    evidence: [camera-shop-0-000816#11, camera-shop-0-001520#20, camera-shop-0-001534#4]
  - rule: IF customer one_come_in_purple, topic canon THEN say not_available_in_purple-at-sony
    support: 2
    probability: 0.4023
    alternatives: {not_really_no-at-sony: 0.4023, not_really_no-at-canon: 0.0871, not_available_in_purple-at-canon: 0.0703, available_in_black-at-canon: 0.0379}
    source: compiled
    evidence: [camera-shop-0-001884#14]
  - rule: IF customer can_this_do_dog_exposure, topic canon THEN say able_to_do_long_exposures_2-at-canon
    support: 4
    probability: 0.4769
    alternatives: {not_really_no-at-canon: 0.2087, all_no-at-canon: 0.1191, equipped_with_a_bulb-at-canon: 0.098, great_at_high_iso-at-canon: 0.0779}
    source: compiled
    evidence: [camera-shop-0-000926#1]
  - rule: IF customer bulb_mode_2, topic canon THEN say equipped_with_a_bulb-at-canon
    support: 4
    probability: 0.6008
    alternatives: {not_really_no-at-canon: 0.1458, able_to_do_long_exposures_2-at-canon: 0.0992, no_not_full_of_preset-at-canon: 0.0797, all_no-at-canon: 0.0744}
    source: compiled
    evidence: [camera-shop-0-000042#13, camera-shop-0-000630#20]
  - rule: IF customer uh, topic canon THEN say anything_else-at-canon
    support: 3
    probability: 0.6207
    alternatives: {what-at-canon: 0.3268, what_kind_of_photos-at-canon: 0.0351, let-at-canon: 0.009, thanks_3-at-canon: 0.0084}
    source: compiled
    evidence: [camera-shop-0-000015#7, camera-shop-0-000016#12, camera-shop-0-000307#9]
  - rule: IF customer this, topic canon THEN say quite_heavy-at-canon
    support: 2
    probability: 0.2937
    alternatives: {not_really_no-at-canon: 0.1984, not_full_of_artistic_modes-at-canon: 0.1564, not_very_light-at-canon: 0.1199, all_no-at-canon: 0.0739}
    source: compiled
    evidence: [camera-shop-0-000107#9, camera-shop-0-000519#17]
  - rule: IF customer thank_you_everyday_much, topic canon THEN say thanks_2-at-canon
    support: 2
    probability: 0.8404
    alternatives: {thanks_3-at-canon: 0.048, not_really_no-at-canon: 0.0462, let-at-canon: 0.0378, light_2-at-canon: 0.0276}
    source: compiled
    evidence: [camera-shop-0-000590#14, camera-shop-0-000819#23, camera-shop-0-001288#7]
  - rule: IF customer one_a_proper_mostly_camera, topic canon THEN say dslr_2-at-canon
    support: 3
    probability: 0.449
    alternatives: {full_frame_camera-at-canon: 0.1976, full_frame_camera_which_makes_it_good-at-canon: 0.1731, not_really_no-at-canon: 0.1142, expensive_side-at-canon: 0.0661}
    source: compiled
    evidence: [camera-shop-0-000021#7, camera-shop-0-000897#13]
  - rule: IF customer ll_think_over, topic canon THEN say time-at-canon
    support: 4
    probability: 0.7001
    alternatives: {what_kind_of_photos-at-canon: 0.1152, canon_it_is_a_great_camera-at-canon: 0.088, one_of_our_most_popular_models-at-canon: 0.0688, let-at-canon: 0.0279}
    source: compiled
    evidence: [camera-shop-0-000028#17, camera-shop-0-000414#14, camera-shop-0-000588#13]
  - rule: IF customer how_easy, topic canon THEN say not_very_light-at-canon
    support: 4
    probability: 0.3248
    alternatives: {not_really_no-at-canon: 0.2344, quite_heavy-at-canon: 0.1545, not_quite_cheap-at-canon: 0.1114, expensive_side-at-canon: 0.0871}
    source: compiled
    evidence: [camera-shop-0-000564#4]
  - rule: IF customer easy_out_point_around_shoot, topic canon THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 4
    probability: 0.5283
    alternatives: {not_really_no-at-canon: 0.2683, all_no-at-canon: 0.0883, expensive_side-at-canon: 0.0586, not_quite_cheap-at-canon: 0.0565}
    source: compiled
    evidence: [camera-shop-0-001300#6, camera-shop-0-001457#14]
  - rule: IF customer canon_come_in_silver, topic canon THEN say no_unfortunately_this_one_is_not_available-at-canon
    support: 4
    probability: 0.412
    alternatives: {all_no-at-canon: 0.1673, no_it_is_not_available_in_pink-at-canon: 0.1461, not_available_in_purple-at-canon: 0.1381, not_available_in_white-at-canon: 0.1366}
    source: compiled
    evidence: [camera-shop-0-000159#5, camera-shop-0-000466#4, camera-shop-0-000618#3]
  - rule: IF customer other_see_modes_on_this_canon, topic canon THEN say not_really_no-at-canon
    support: 3
    probability: 0.1883
    alternatives: {no_not_full_of_preset-at-canon: 0.1023, all_no-at-canon: 0.079, not_full_of_artistic_modes-at-canon: 0.0637, lot-at-canon: 0.0558}
    source: compiled
    evidence: [camera-shop-0-000130#13, camera-shop-0-000388#4]
  - rule: IF silence, topic canon THEN say wait-at-counter
    support: 4387
    probability: 0.295
    alternatives: {not_really_no-at-canon: 0.2111, should_mention_it_is_quite_heavy-at-canon: 0.1824, camera_is_a_dslr-at-canon: 0.1557, one_nice_thing_bulb-at-canon: 0.1557}
    source: compiled
    evidence: [camera-shop-0-000006#7, camera-shop-0-000014#5, camera-shop-0-000014#6]
  - rule: IF unknown, topic canon THEN say not_really_no-at-canon
    support: 192
    probability: 0.0927
    alternatives: {canon_it_is_a_great_camera-at-canon: 0.0493, one_of_our_most_popular_models-at-canon: 0.0427, all_no-at-canon: 0.0419, no_not_full_of_preset-at-canon: 0.0328}
    source: compiled
    evidence: [camera-shop-0-000008#8, camera-shop-0-000019#3, camera-shop-0-000022#30]
  # topic nikon (its words: nikon, coolpix, available)
  - rule: IF customer family_pictures, topic nikon THEN say let-at-nikon
    support: 315
    probability: 0.3953
    alternatives: {not_really_no-at-nikon: 0.247, nikon_4-at-nikon: 0.1309, one_of_our_most_popular_models-at-nikon: 0.115, sony_3-at-nikon: 0.1119}
    source: compiled
    evidence: [camera-shop-0-000032#8, camera-shop-0-000079#25, camera-shop-0-000080#5]
  - rule: IF customer thank, topic nikon THEN say coming-at-nikon
    support: 749
    probability: 0.3728
    alternatives: {coming-at-sony: 0.0731, full_frame_camera-at-nikon: 0.0679, anything_else-at-nikon: 0.2845, not_really_no-at-nikon: 0.2017}
    source: compiled
    evidence: [camera-shop-0-000587#14, camera-shop-0-000615#11, camera-shop-0-000704#10]
  - rule: IF customer hi_or_hello, topic nikon THEN say can_i_help-at-middle
    support: 1069
    probability: 0.8094
    alternatives: {nikon_4-at-nikon: 0.052, not_really_no-at-nikon: 0.0489, one_of_our_most_popular_models-at-nikon: 0.0459, sony_3-at-nikon: 0.0438}
    source: compiled
    evidence: [camera-shop-0-000026#12, camera-shop-0-000086#22, camera-shop-0-000258#17]
  - rule: IF customer think_about, topic nikon THEN say time-at-canon
    support: 258
    probability: 0.3081
    alternatives: {time-at-sony: 0.2771, time-at-nikon: 0.2723, nikon_4-at-nikon: 0.0758, one_of_our_most_popular_models-at-nikon: 0.0667}
    source: compiled
    evidence: [camera-shop-0-000001#3, camera-shop-0-000422#20, camera-shop-0-000576#10]
  - rule: IF customer huh_or_see, topic nikon THEN say anything_else-at-nikon
    support: 561
    probability: 0.4995
    alternatives: {what_kind_of_photos-at-nikon: 0.2648, what-at-nikon: 0.2055, not_really_no-at-nikon: 0.0198, let-at-nikon: 0.0105}
    source: compiled
    evidence: [camera-shop-0-000000#6, camera-shop-0-000022#8, camera-shop-0-000029#6]
  - rule: IF customer camera, topic nikon THEN say nikon_the_sony-at-middle
    support: 376
    probability: 0.6622
    alternatives: {nikon_the_sony-at-counter: 0.2008, not_really_no-at-nikon: 0.0571, nikon_it_is_available-at-nikon: 0.044, sony_it_is_available-at-sony: 0.0359}
    source: compiled
    evidence: [camera-shop-0-000676#4, camera-shop-0-000816#10, camera-shop-0-000949#6]
  - rule: IF customer about_the_nikon, topic nikon THEN say nikon_4-at-nikon
    support: 317
    probability: 0.343
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.2987, sony_3-at-nikon: 0.2826, all_no-at-nikon: 0.0486, not_suitable_in_white-at-nikon: 0.0271}
    source: compiled
    evidence: [camera-shop-0-000003#3, camera-shop-0-000006#4, camera-shop-0-000017#1]
  - rule: IF customer tell_me_about, topic nikon THEN say nikon_4-at-nikon
    support: 306
    probability: 0.3429
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.299, sony_3-at-nikon: 0.2825, all_no-at-nikon: 0.0482, not_suitable_in_white-at-nikon: 0.0274}
    source: compiled
    evidence: [camera-shop-0-000084#5, camera-shop-0-000739#5, camera-shop-0-001595#11]
  - rule: IF customer about_the_sony, topic nikon THEN say nikon_4-at-nikon
    support: 270
    probability: 0.3428
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.2988, sony_3-at-nikon: 0.2824, all_no-at-nikon: 0.0485, not_suitable_in_white-at-nikon: 0.0274}
    source: compiled
    evidence: [camera-shop-0-000456#7]
  - rule: IF customer point_and_shoot, topic nikon THEN say point_and_shoot_camera-at-nikon
    support: 207
    probability: 0.508
    alternatives: {camera_is_very_light-at-nikon: 0.2393, not_really_no-at-nikon: 0.1477, quite_cheap-at-nikon: 0.0525, light_2-at-nikon: 0.0525}
    source: compiled
    evidence: [camera-shop-0-000002#8, camera-shop-0-000022#7, camera-shop-0-000027#5]
  - rule: IF customer how_autofocus, topic nikon THEN say equipped_with_many_autofocus_points-at-nikon
    support: 206
    probability: 0.4083
    alternatives: {many_autofocus_points-at-nikon: 0.3684, not_really_no-at-nikon: 0.1062, not_great_at_high_iso-at-nikon: 0.0604, equipped_with_many_autofocus_points_sony-at-sony: 0.0566}
    source: compiled
    evidence: [camera-shop-0-000004#4, camera-shop-0-000007#19, camera-shop-0-000086#24]
  - rule: IF customer retouch, topic nikon THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 174
    probability: 0.4484
    alternatives: {camera_is_equipped_retouch_effects-at-nikon: 0.2224, not_really_no-at-nikon: 0.1512, now-at-nikon: 0.0873, manual_in_black-at-nikon: 0.0717}
    source: compiled
    evidence: [camera-shop-0-000007#22, camera-shop-0-000022#5, camera-shop-0-000026#10]
  - rule: IF customer expensive_or_frame, topic nikon THEN say not_really_no-at-nikon
    support: 55
    probability: 0.1022
    alternatives: {not_great_at_high_iso-at-nikon: 0.0355, now-at-nikon: 0.0342, not_a_full_frame_camera-at-nikon: 0.0318, not_full_of_artistic_modes-at-nikon: 0.0296}
    source: compiled
    evidence: [camera-shop-0-000151#2, camera-shop-0-000254#14, camera-shop-0-000266#5]
  - rule: IF customer how_is_the_iso, topic nikon THEN say not_great_at_high_iso-at-nikon
    support: 141
    probability: 0.3557
    alternatives: {not_really_no-at-nikon: 0.3479, now-at-nikon: 0.1008, all_no-at-nikon: 0.1004, no_not_fully_manual_if_you_want-at-nikon: 0.0824}
    source: compiled
    evidence: [camera-shop-0-000015#4, camera-shop-0-000049#18, camera-shop-0-000105#27]
  - rule: IF customer ll, topic nikon THEN say ring_you_up_at_the_counter-at-nikon
    support: 101
    probability: 0.2433
    alternatives: {expensive_side-at-nikon: 0.1013, not_really_no-at-nikon: 0.2264, one_of_our_most_popular_models-at-nikon: 0.2193, sony_3-at-nikon: 0.2096}
    source: compiled
    evidence: [camera-shop-0-000008#9, camera-shop-0-000009#12, camera-shop-0-000034#4]
  - rule: IF customer thank_would_or_high_or_osaka, topic nikon THEN say not_really_no-at-nikon
    support: 16
    probability: 0.0781
    alternatives: {anything_else-at-nikon: 0.0635, nikon_4-at-nikon: 0.059, one_of_our_most_popular_models-at-nikon: 0.0524, sony_3-at-nikon: 0.0501}
    source: compiled
    evidence: [camera-shop-0-000072#4, camera-shop-0-000262#8, camera-shop-0-000490#14]
  - rule: IF customer ll_2, topic nikon THEN say ring_you_up_at_the_counter-at-nikon
    support: 121
    probability: 0.3555
    alternatives: {expensive_side-at-nikon: 0.1337, great_i_ll_ring_you_but_at_the_counter-at-nikon: 0.11, not_really_no-at-nikon: 0.2053, nikon_4-at-nikon: 0.1956}
    source: compiled
    evidence: [camera-shop-0-000214#19, camera-shop-0-000438#4, camera-shop-0-000635#8]
  - rule: IF customer artistic_modes, topic nikon THEN say not_full_of_artistic_modes-at-nikon
    support: 126
    probability: 0.3279
    alternatives: {not_really_no-at-nikon: 0.3026, full_of_preset_modes-at-nikon: 0.1569, now-at-nikon: 0.1069, not_great_at_high_iso-at-nikon: 0.0876}
    source: compiled
    evidence: [camera-shop-0-000036#2, camera-shop-0-000105#43, camera-shop-0-000144#23]
  - rule: IF customer having_a_look_around, topic nikon THEN say let_me_know-at-middle
    support: 105
    probability: 0.6929
    alternatives: {let_me_know-at-counter: 0.1518, not_really_no-at-nikon: 0.073, nikon_4-at-nikon: 0.0436, one_of_our_most_popular_models-at-nikon: 0.0387}
    source: compiled
    evidence: [camera-shop-0-000026#14, camera-shop-0-000177#18, camera-shop-0-000307#4]
  - rule: IF customer excuse_or_snapshots, topic nikon THEN say not_really_no-at-nikon
    support: 14
    probability: 0.0755
    alternatives: {nikon_4-at-nikon: 0.0593, one_of_our_most_popular_models-at-nikon: 0.0525, sony_3-at-nikon: 0.0504, anything_else-at-nikon: 0.0339}
    source: compiled
    evidence: [camera-shop-0-000026#9, camera-shop-0-000043#4, camera-shop-0-000099#5]
  - rule: IF customer can_long_exposure, topic nikon THEN say no_it_is_not_able-at-nikon
    support: 138
    probability: 0.4306
    alternatives: {now-at-nikon: 0.2483, not_really_no-at-nikon: 0.2099, want_the_canon_it_is_able-at-sony: 0.0578, no_not_fully_manual_if_you_want-at-nikon: 0.0534}
    source: compiled
    evidence: [camera-shop-0-000091#4, camera-shop-0-000094#7, camera-shop-0-000105#41]
  - rule: IF customer come_in_purple, topic nikon THEN say available_in_purple-at-nikon
    support: 111
    probability: 0.1686
    alternatives: {available_in_black-at-nikon: 0.1241, manual_in_black-at-nikon: 0.1059, available_in_red-at-nikon: 0.1041, not_really_no-at-nikon: 0.0814}
    source: compiled
    evidence: [camera-shop-0-000022#14, camera-shop-0-000045#19, camera-shop-0-000252#6]
  - rule: IF customer idea_yet_or_hard_to_say, topic nikon THEN say nikon_4-at-nikon
    support: 12
    probability: 0.1868
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.1644, not_really_no-at-nikon: 0.1597, sony_3-at-nikon: 0.1569, let-at-nikon: 0.1269}
    source: compiled
    evidence: [camera-shop-0-000007#40, camera-shop-0-000115#8, camera-shop-0-000183#4]
  - rule: IF customer buy, topic nikon THEN say ring_you_up_at_the_counter-at-nikon
    support: 98
    probability: 0.3292
    alternatives: {great_i_ll_ring_you_but_at_the_counter-at-nikon: 0.1258, expensive_side-at-nikon: 0.116, nikon_4-at-nikon: 0.2163, not_really_no-at-nikon: 0.2127}
    source: compiled
    evidence: [camera-shop-0-000006#11, camera-shop-0-000016#26, camera-shop-0-000051#9]
  - rule: IF customer one_or_weigh_a_lot, topic nikon THEN say not_really_no-at-nikon
    support: 63
    probability: 0.1724
    alternatives: {no_unfortunately_this_one_quite_heavy-at-nikon: 0.0575, no_not_fully_manual_if_you_want-at-nikon: 0.057, not_great_at_high_iso-at-nikon: 0.0567, now-at-nikon: 0.0543}
    source: compiled
    evidence: [camera-shop-0-000031#7, camera-shop-0-000048#5, camera-shop-0-000062#4]
  - rule: IF customer preset_modes, topic nikon THEN say full_of_preset_modes-at-nikon
    support: 113
    probability: 0.4959
    alternatives: {all_in_red-at-nikon: 0.1597, not_really_no-at-nikon: 0.142, not_full_of_artistic_modes-at-nikon: 0.1335, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.069}
    source: compiled
    evidence: [camera-shop-0-000049#6, camera-shop-0-000067#11, camera-shop-0-000130#6]
  - rule: IF customer full_manual_control, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 129
    probability: 0.4231
    alternatives: {not_really_no-at-nikon: 0.3295, now-at-nikon: 0.0945, not_a_full_frame_camera-at-nikon: 0.0802, not_great_at_high_iso-at-nikon: 0.0727}
    source: compiled
    evidence: [camera-shop-0-000005#14, camera-shop-0-000167#15, camera-shop-0-000184#4]
  - rule: IF customer come_in_pink, topic nikon THEN say available_in_pink-at-nikon
    support: 95
    probability: 0.3506
    alternatives: {not_really_no-at-nikon: 0.1432, available_in_silver-at-nikon: 0.1321, available_an_pink-at-nikon: 0.1031, available_in_purple-at-nikon: 0.08}
    source: compiled
    evidence: [camera-shop-0-000007#21, camera-shop-0-000217#9, camera-shop-0-000275#5]
  - rule: IF customer scene_modes, topic nikon THEN say full_of_preset_modes-at-nikon
    support: 114
    probability: 0.5181
    alternatives: {all_in_red-at-nikon: 0.1635, not_full_of_artistic_modes-at-nikon: 0.1303, not_really_no-at-nikon: 0.122, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.0661}
    source: compiled
    evidence: [camera-shop-0-000007#20, camera-shop-0-000144#20, camera-shop-0-000147#10]
  - rule: IF customer red, topic nikon THEN say available_in_red-at-nikon
    support: 77
    probability: 0.1802
    alternatives: {available_in_black-at-nikon: 0.1318, available_in_purple-at-nikon: 0.1046, manual_in_black-at-nikon: 0.0987, not_really_no-at-nikon: 0.0984}
    source: compiled
    evidence: [camera-shop-0-000049#17, camera-shop-0-000094#6, camera-shop-0-000248#5]
  - rule: IF customer silver_one, topic nikon THEN say available_in_silver-at-nikon
    support: 86
    probability: 0.4841
    alternatives: {available_in_pink-at-nikon: 0.1469, available_an_pink-at-nikon: 0.1393, available_fine-at-nikon: 0.1021, not_really_no-at-nikon: 0.1277}
    source: compiled
    evidence: [camera-shop-0-000007#26, camera-shop-0-000031#9, camera-shop-0-000045#17]
  - rule: IF customer full_frame_sensor, topic nikon THEN say not_a_full_frame_camera-at-nikon
    support: 78
    probability: 0.3513
    alternatives: {not_really_no-at-nikon: 0.348, all_no-at-nikon: 0.1032, no_not_fully_manual_if_you_want-at-nikon: 0.106, not_great_at_high_iso-at-nikon: 0.0915}
    source: compiled
    evidence: [camera-shop-0-000049#16, camera-shop-0-000114#7, camera-shop-0-000121#6]
  - rule: IF customer come_in_white, topic nikon THEN say not_available_in_white-at-nikon
    support: 70
    probability: 0.1988
    alternatives: {not_really_no-at-nikon: 0.1382, nice_thing_is_that_it_is_available-at-nikon: 0.1078, available_in_silver-at-nikon: 0.0695, available_in_black-at-nikon: 0.0607}
    source: compiled
    evidence: [camera-shop-0-000045#14, camera-shop-0-000108#3, camera-shop-0-000167#13]
  - rule: IF customer manual_control, topic nikon THEN say not_really_no-at-nikon
    support: 44
    probability: 0.3618
    alternatives: {no_not_fully_manual_if_you_want-at-nikon: 0.3391, now-at-nikon: 0.1092, not_a_full_frame_camera-at-nikon: 0.0939, not_great_at_high_iso-at-nikon: 0.096}
    source: compiled
    evidence: [camera-shop-0-000049#4, camera-shop-0-000091#6, camera-shop-0-000115#5]
  - rule: IF customer canon_eos, topic nikon THEN say not_really_no-at-nikon
    support: 6
    probability: 0.071
    alternatives: {available_in_black-at-nikon: 0.0541, full_of_preset_modes-at-nikon: 0.0466, manual_in_black-at-nikon: 0.0418, available_in_purple-at-nikon: 0.0384}
    source: compiled
    evidence: [camera-shop-0-000002#7, camera-shop-0-000094#10, camera-shop-0-000094#12]
  - rule: IF customer how_heavy, topic nikon THEN say light_2-at-nikon
    support: 73
    probability: 0.2693
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-nikon: 0.2327, not_really_no-at-nikon: 0.1572, quite_cheap-at-nikon: 0.1062, no_unfortunately_this_one_quite_heavy-at-nikon: 0.0716}
    source: compiled
    evidence: [camera-shop-0-000005#12, camera-shop-0-000103#7, camera-shop-0-000270#13]
  - rule: IF customer dslr_camera, topic nikon THEN say not_really_no-at-nikon
    support: 28
    probability: 0.2031
    alternatives: {no_it_is_not_a_dslr-at-nikon: 0.1598, not_great_at_high_iso-at-nikon: 0.0651, point_and_shoot_camera-at-nikon: 0.0602, now-at-nikon: 0.0572}
    source: compiled
    evidence: [camera-shop-0-000052#8, camera-shop-0-000203#4, camera-shop-0-000217#8]
  - rule: IF customer sony, topic nikon THEN say not_really_no-at-nikon
    support: 10
    probability: 0.0806
    alternatives: {equipped_with_glamour_retouch_effects-at-nikon: 0.0729, point_and_shoot_camera-at-nikon: 0.0414, camera_is_equipped_retouch_effects-at-nikon: 0.0342, not_great_at_high_iso-at-nikon: 0.0332}
    source: compiled
    evidence: [camera-shop-0-001070#3, camera-shop-0-001557#6]
  - rule: IF customer modes, topic nikon THEN say full_of_preset_modes-at-nikon
    support: 41
    probability: 0.1427
    alternatives: {not_really_no-at-nikon: 0.1087, not_full_of_artistic_modes-at-nikon: 0.0601, all_in_red-at-nikon: 0.0517, equipped_with_many_autofocus_points-at-nikon: 0.0364}
    source: compiled
    evidence: [camera-shop-0-000001#5, camera-shop-0-000105#34, camera-shop-0-000224#9]
  - rule: IF customer how_much, topic nikon THEN say quite_cheap-at-nikon
    support: 54
    probability: 0.325
    alternatives: {quite_great-at-nikon: 0.1748, not_really_no-at-nikon: 0.1626, light_2-at-nikon: 0.1039, light_which_makes_it_good_for_the_outdoors-at-nikon: 0.0847}
    source: compiled
    evidence: [camera-shop-0-000031#8, camera-shop-0-000072#5, camera-shop-0-000105#36]
  - rule: IF customer nikon, topic nikon THEN say not_really_no-at-nikon
    support: 6
    probability: 0.0657
    alternatives: {nikon_it_is_available-at-nikon: 0.0475, sony_it_is_available-at-sony: 0.0415, canon_is_the_one-at-canon: 0.0368, now-at-nikon: 0.0338}
    source: compiled
    evidence: [camera-shop-0-000022#13, camera-shop-0-000029#5, camera-shop-0-000058#4]
  - rule: IF customer black, topic nikon THEN say available_in_black-at-nikon
    support: 77
    probability: 0.2388
    alternatives: {should_mention_it_is_available-at-nikon: 0.1872, manual_in_black-at-nikon: 0.1632, available_in_purple-at-nikon: 0.1142, available_in_red-at-nikon: 0.1082}
    source: compiled
    evidence: [camera-shop-0-000022#11, camera-shop-0-000170#5, camera-shop-0-000197#8]
  - rule: IF customer how_much_2, topic nikon THEN say quite_cheap-at-nikon
    support: 65
    probability: 0.304
    alternatives: {quite_great-at-nikon: 0.1634, not_really_no-at-nikon: 0.1549, light_2-at-nikon: 0.1013, light_which_makes_it_good_for_the_outdoors-at-nikon: 0.0827}
    source: compiled
    evidence: [camera-shop-0-000021#11, camera-shop-0-000048#4, camera-shop-0-000144#29]
  - rule: IF customer mirrorless, topic nikon THEN say not_a_mirrorless_camera-at-nikon
    support: 51
    probability: 0.3495
    alternatives: {not_really_no-at-nikon: 0.3224, all_no-at-nikon: 0.1227, quite_cheap-at-nikon: 0.097, light_2-at-nikon: 0.0932}
    source: compiled
    evidence: [camera-shop-0-000086#23, camera-shop-0-000105#31, camera-shop-0-000252#7]
  - rule: IF customer pricey, topic nikon THEN say not_really_no-at-nikon
    support: 13
    probability: 0.2866
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.2687, one_is_not_on_the_expensive_side-at-nikon: 0.2253, light_2-at-nikon: 0.1123, quite_cheap-at-nikon: 0.1071}
    source: compiled
    evidence: [camera-shop-0-000144#21, camera-shop-0-000341#5, camera-shop-0-000436#12]
  - rule: IF customer full_frame, topic nikon THEN say not_really_no-at-nikon
    support: 28
    probability: 0.3448
    alternatives: {not_a_full_frame_camera-at-nikon: 0.2659, no_not_fully_manual_if_you_want-at-nikon: 0.1049, not_great_at_high_iso-at-nikon: 0.1009, all_no-at-nikon: 0.0971}
    source: compiled
    evidence: [camera-shop-0-000198#9, camera-shop-0-000232#10, camera-shop-0-000240#6]
  - rule: IF customer high_iso, topic nikon THEN say not_really_no-at-nikon
    support: 27
    probability: 0.36
    alternatives: {not_great_at_high_iso-at-nikon: 0.3391, now-at-nikon: 0.105, all_no-at-nikon: 0.1008, no_not_fully_manual_if_you_want-at-nikon: 0.0901}
    source: compiled
    evidence: [camera-shop-0-000114#9, camera-shop-0-000167#14, camera-shop-0-000184#7]
  - rule: IF customer control_manually_on_the_canon, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 51
    probability: 0.4439
    alternatives: {not_really_no-at-nikon: 0.3209, now-at-nikon: 0.0916, not_a_full_frame_camera-at-nikon: 0.077, not_great_at_high_iso-at-nikon: 0.0666}
    source: compiled
    evidence: [camera-shop-0-000065#3, camera-shop-0-000430#3, camera-shop-0-000435#3]
  - rule: IF customer modes_on_the_nikon, topic nikon THEN say full_of_preset_modes-at-nikon
    support: 57
    probability: 0.5316
    alternatives: {all_in_red-at-nikon: 0.1673, not_full_of_artistic_modes-at-nikon: 0.1237, not_really_no-at-nikon: 0.1119, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.0654}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer come_in_different_colors, topic nikon THEN say available_in_lots_of_colors-at-nikon
    support: 42
    probability: 0.3036
    alternatives: {not_really_no-at-nikon: 0.1113, available_in_purple-at-nikon: 0.1023, available_in_red-at-nikon: 0.0932, available_in_black-at-nikon: 0.0865}
    source: compiled
    evidence: [camera-shop-0-000042#7, camera-shop-0-000076#5, camera-shop-0-000105#40]
  - rule: IF customer nikon_a_point_and_shoot, topic nikon THEN say point_and_shoot_camera-at-nikon
    support: 57
    probability: 0.5987
    alternatives: {camera_is_very_light-at-nikon: 0.2798, not_really_no-at-nikon: 0.0556, quite_cheap-at-nikon: 0.0359, light_2-at-nikon: 0.03}
    source: compiled
    evidence: [camera-shop-0-000007#24, camera-shop-0-000025#8, camera-shop-0-000054#5]
  - rule: IF customer modes_on_the_sony, topic nikon THEN say full_of_preset_modes-at-nikon
    support: 52
    probability: 0.5155
    alternatives: {all_in_red-at-nikon: 0.1625, not_full_of_artistic_modes-at-nikon: 0.1325, not_really_no-at-nikon: 0.1229, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.0665}
    source: compiled
    evidence: [camera-shop-0-000214#18, camera-shop-0-001348#7]
  - rule: IF customer iso_on_this_canon, topic nikon THEN say not_great_at_high_iso-at-nikon
    support: 49
    probability: 0.4421
    alternatives: {not_really_no-at-nikon: 0.3051, all_no-at-nikon: 0.0934, now-at-nikon: 0.0813, equipped_with_many_autofocus_points-at-nikon: 0.078}
    source: compiled
    evidence: [camera-shop-0-001933#34]
  - rule: IF customer can_long_exposure_canon, topic nikon THEN say no_it_is_not_able-at-nikon
    support: 44
    probability: 0.462
    alternatives: {now-at-nikon: 0.2549, not_really_no-at-nikon: 0.1709, want_the_canon_it_is_able-at-sony: 0.0614, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.0509}
    source: compiled
    evidence: [camera-shop-0-000498#7, camera-shop-0-001761#4]
  - rule: IF customer one, topic nikon THEN say not_full_of_artistic_modes-at-nikon
    support: 31
    probability: 0.2798
    alternatives: {not_really_no-at-nikon: 0.265, full_of_preset_modes-at-nikon: 0.1927, now-at-nikon: 0.0923, not_great_at_high_iso-at-nikon: 0.0765}
    source: compiled
    evidence: [camera-shop-0-000130#5, camera-shop-0-000204#12, camera-shop-0-000252#8]
  - rule: IF customer light, topic nikon THEN say light_2-at-nikon
    support: 29
    probability: 0.2207
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-nikon: 0.1905, not_really_no-at-nikon: 0.1665, quite_cheap-at-nikon: 0.0903, no_unfortunately_this_one_quite_heavy-at-nikon: 0.0658}
    source: compiled
    evidence: [camera-shop-0-000182#11, camera-shop-0-000364#4, camera-shop-0-000536#3]
  - rule: IF customer can_this_do_bulb, topic nikon THEN say not_really_no-at-nikon
    support: 13
    probability: 0.3463
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.2932, now-at-nikon: 0.1424, not_full_of_artistic_modes-at-nikon: 0.1095, not_great_at_high_iso-at-nikon: 0.1087}
    source: compiled
    evidence: [camera-shop-0-000011#4, camera-shop-0-000144#26, camera-shop-0-000177#12]
  - rule: IF customer iso_on_the_nikon, topic nikon THEN say not_really_no-at-nikon
    support: 22
    probability: 0.355
    alternatives: {not_great_at_high_iso-at-nikon: 0.3501, now-at-nikon: 0.1019, all_no-at-nikon: 0.0995, no_not_fully_manual_if_you_want-at-nikon: 0.0935}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer can_it_do_long_exposure, topic nikon THEN say no_it_is_not_able-at-nikon
    support: 40
    probability: 0.4625
    alternatives: {now-at-nikon: 0.2553, not_really_no-at-nikon: 0.1763, want_the_canon_it_is_able-at-sony: 0.0632, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.0423}
    source: compiled
    evidence: [camera-shop-0-000097#5, camera-shop-0-000818#5, camera-shop-0-000833#43]
  - rule: IF customer black_2, topic nikon THEN say available_in_black-at-nikon
    support: 29
    probability: 0.2236
    alternatives: {should_mention_it_is_available-at-nikon: 0.1713, manual_in_black-at-nikon: 0.1553, available_in_purple-at-nikon: 0.113, available_in_red-at-nikon: 0.1065}
    source: compiled
    evidence: [camera-shop-0-000031#10, camera-shop-0-000334#9, camera-shop-0-000394#16]
  - rule: IF customer one_of_those_mirrorless_cameras, topic nikon THEN say not_really_no-at-nikon
    support: 17
    probability: 0.1796
    alternatives: {not_a_mirrorless_camera-at-nikon: 0.1201, all_no-at-nikon: 0.0572, not_great_at_high_iso-at-nikon: 0.0551, no_not_fully_manual_if_you_want-at-nikon: 0.0515}
    source: compiled
    evidence: [camera-shop-0-000022#12, camera-shop-0-000257#5, camera-shop-0-000283#8]
  - rule: IF customer how_autofocus_on_the_nikon, topic nikon THEN say equipped_with_many_autofocus_points-at-nikon
    support: 44
    probability: 0.4348
    alternatives: {many_autofocus_points-at-nikon: 0.3922, not_really_no-at-nikon: 0.0637, equipped_with_many_autofocus_points_sony-at-sony: 0.0598, not_great_at_high_iso-at-nikon: 0.0494}
    source: compiled
    evidence: [camera-shop-0-000000#4, camera-shop-0-000115#4, camera-shop-0-000118#3]
  - rule: IF customer tell_about, topic nikon THEN say nikon_4-at-nikon
    support: 25
    probability: 0.3418
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.2979, sony_3-at-nikon: 0.2817, all_no-at-nikon: 0.0493, not_suitable_in_white-at-nikon: 0.0293}
    source: compiled
    evidence: [camera-shop-0-000028#12, camera-shop-0-000191#4, camera-shop-0-000201#5]
  - rule: IF customer what_colors_come, topic nikon THEN say available_in_lots_of_colors-at-nikon
    support: 28
    probability: 0.2197
    alternatives: {not_really_no-at-nikon: 0.1308, available_in_purple-at-nikon: 0.0837, available_in_red-at-nikon: 0.0799, available_in_black-at-nikon: 0.0732}
    source: compiled
    evidence: [camera-shop-0-000293#5, camera-shop-0-000482#4, camera-shop-0-000870#7]
  - rule: IF customer alpha, topic nikon THEN say not_full_of_artistic_modes-at-nikon
    support: 25
    probability: 0.3336
    alternatives: {not_really_no-at-nikon: 0.2098, full_of_preset_modes-at-nikon: 0.2072, now-at-nikon: 0.0785, all_in_red-at-nikon: 0.0753}
    source: compiled
    evidence: [camera-shop-0-000233#6]
  - rule: IF customer one_that_is_more_available, topic nikon THEN say nikon_it_is_available-at-nikon
    support: 28
    probability: 0.2783
    alternatives: {sony_it_is_available-at-sony: 0.2389, canon_is_the_one-at-canon: 0.2079, want_the_sony_it_is_fully_manual-at-sony: 0.0914, want_the_canon_it_is_on_the_expensive_side-at-canon: 0.0635}
    source: compiled
    evidence: [camera-shop-0-000077#19, camera-shop-0-000223#4, camera-shop-0-000245#11]
  - rule: IF customer nikon_retouching, topic nikon THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 36
    probability: 0.528
    alternatives: {camera_is_equipped_retouch_effects-at-nikon: 0.2645, not_really_no-at-nikon: 0.0772, now-at-nikon: 0.0706, manual_in_black-at-nikon: 0.0597}
    source: compiled
    evidence: [camera-shop-0-000056#7, camera-shop-0-000197#12, camera-shop-0-000199#4]
  - rule: IF customer full_frame_canon, topic nikon THEN say not_a_full_frame_camera-at-nikon
    support: 30
    probability: 0.4154
    alternatives: {not_really_no-at-nikon: 0.323, all_no-at-nikon: 0.1024, no_not_fully_manual_if_you_want-at-nikon: 0.0903, not_great_at_high_iso-at-nikon: 0.0689}
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer tell_me_about_2, topic nikon THEN say nikon_4-at-nikon
    support: 28
    probability: 0.3425
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.2984, sony_3-at-nikon: 0.2822, all_no-at-nikon: 0.0488, not_suitable_in_white-at-nikon: 0.0281}
    source: compiled
    evidence: [camera-shop-0-000238#16, camera-shop-0-000831#8, camera-shop-0-001362#2]
  - rule: IF customer canon, topic nikon THEN say not_full_of_artistic_modes-at-nikon
    support: 29
    probability: 0.3682
    alternatives: {not_really_no-at-nikon: 0.2596, full_of_preset_modes-at-nikon: 0.1677, now-at-nikon: 0.0938, all_in_red-at-nikon: 0.0683}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer something_dslr_instead, topic nikon THEN say nikon_it_is_available-at-nikon
    support: 18
    probability: 0.2741
    alternatives: {sony_it_is_available-at-sony: 0.2226, canon_is_the_one-at-canon: 0.2082, want_the_sony_it_is_fully_manual-at-sony: 0.0927, want_the_canon_it_is_on_the_expensive_side-at-canon: 0.0632}
    source: compiled
    evidence: [camera-shop-0-000011#9, camera-shop-0-000086#12, camera-shop-0-000161#7]
  - rule: IF customer nikon_2, topic nikon THEN say quite_cheap-at-nikon
    support: 29
    probability: 0.3981
    alternatives: {quite_great-at-nikon: 0.2154, not_really_no-at-nikon: 0.1306, light_2-at-nikon: 0.1204, light_which_makes_it_good_for_the_outdoors-at-nikon: 0.0992}
    source: compiled
    evidence: [camera-shop-0-000081#3, camera-shop-0-000136#3, camera-shop-0-000158#4]
  - rule: IF customer black_camera, topic nikon THEN say available_in_black-at-nikon
    support: 21
    probability: 0.1754
    alternatives: {should_mention_it_is_available-at-nikon: 0.129, manual_in_black-at-nikon: 0.1238, available_in_red-at-nikon: 0.1185, available_in_purple-at-nikon: 0.1036}
    source: compiled
    evidence: [camera-shop-0-000225#15, camera-shop-0-000318#13, camera-shop-0-000318#15]
  - rule: IF customer how_much_3, topic nikon THEN say quite_cheap-at-nikon
    support: 31
    probability: 0.4259
    alternatives: {quite_great-at-nikon: 0.2328, not_really_no-at-nikon: 0.1279, light_2-at-nikon: 0.1139, light_which_makes_it_good_for_the_outdoors-at-nikon: 0.093}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_easy_to_just_point, topic nikon THEN say point_and_shoot_camera-at-nikon
    support: 26
    probability: 0.4953
    alternatives: {camera_is_very_light-at-nikon: 0.2315, not_really_no-at-nikon: 0.1408, equipped_with_many_autofocus_points-at-nikon: 0.0698, many_autofocus_points-at-nikon: 0.0626}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer sony_2, topic nikon THEN say light_2-at-nikon
    support: 23
    probability: 0.3406
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-nikon: 0.2938, not_really_no-at-nikon: 0.157, quite_cheap-at-nikon: 0.1134, no_unfortunately_this_one_quite_heavy-at-nikon: 0.0826}
    source: compiled
    evidence: [camera-shop-0-000000#7, camera-shop-0-000054#4, camera-shop-0-000081#7]
  - rule: IF customer bulb_mode, topic nikon THEN say not_really_no-at-nikon
    support: 10
    probability: 0.2149
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.1426, now-at-nikon: 0.0821, full_of_preset_modes-at-nikon: 0.0766, not_great_at_high_iso-at-nikon: 0.0711}
    source: compiled
    evidence: [camera-shop-0-000086#26, camera-shop-0-000236#14, camera-shop-0-000402#7]
  - rule: IF customer one_that_is_more_available_2, topic nikon THEN say nikon_it_is_available-at-nikon
    support: 26
    probability: 0.2875
    alternatives: {sony_it_is_available-at-sony: 0.2318, canon_is_the_one-at-canon: 0.213, want_the_sony_it_is_fully_manual-at-sony: 0.0942, want_the_canon_it_is_on_the_expensive_side-at-canon: 0.0643}
    source: compiled
    evidence: [camera-shop-0-000007#17, camera-shop-0-000049#15, camera-shop-0-000067#8]
  - rule: IF customer how_autofocus_sony, topic nikon THEN say equipped_with_many_autofocus_points-at-nikon
    support: 27
    probability: 0.4361
    alternatives: {many_autofocus_points-at-nikon: 0.3933, not_really_no-at-nikon: 0.0612, equipped_with_many_autofocus_points_sony-at-sony: 0.0599, not_great_at_high_iso-at-nikon: 0.0496}
    source: compiled
    evidence: [camera-shop-0-000040#7, camera-shop-0-000047#3, camera-shop-0-000108#10]
  - rule: IF customer camera_mirrorless, topic nikon THEN say not_really_no-at-nikon
    support: 5
    probability: 0.1156
    alternatives: {not_a_mirrorless_camera-at-nikon: 0.0594, not_great_at_high_iso-at-nikon: 0.0389, all_no-at-nikon: 0.0362, now-at-nikon: 0.0357}
    source: compiled
    evidence: [camera-shop-0-000038#5, camera-shop-0-000082#8, camera-shop-0-000232#11]
  - rule: IF customer thank_2, topic nikon THEN say coming-at-nikon
    support: 10
    probability: 0.661
    alternatives: {coming-at-sony: 0.1158, full_frame_camera-at-nikon: 0.105, nikon_it_is_available-at-nikon: 0.0649, sony_it_is_available-at-sony: 0.0533}
    source: compiled
    evidence: [camera-shop-0-001205#10, camera-shop-0-001813#11]
  - rule: IF customer much, topic nikon THEN say coming-at-nikon
    support: 18
    probability: 0.3575
    alternatives: {coming-at-sony: 0.0701, full_frame_camera-at-nikon: 0.0659, what-at-nikon: 0.3007, anything_else-at-nikon: 0.2059}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000160#12, camera-shop-0-000166#12]
  - rule: IF customer bulb_exposures, topic nikon THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 18
    probability: 0.3169
    alternatives: {not_really_no-at-nikon: 0.3116, now-at-nikon: 0.1423, equipped_with_glamour_retouch_effects-at-nikon: 0.1273, full_of_preset_modes-at-nikon: 0.1018}
    source: compiled
    evidence: [camera-shop-0-000630#8, camera-shop-0-000774#10]
  - rule: IF customer canon_weigh_a_lot, topic nikon THEN say not_really_no-at-nikon
    support: 4
    probability: 0.2135
    alternatives: {no_unfortunately_this_one_quite_heavy-at-nikon: 0.2001, no_it_is_not_quite_heavy-at-nikon: 0.1999, light_2-at-nikon: 0.155, light_which_makes_it_good_for_the_outdoors-at-nikon: 0.1344}
    source: compiled
    evidence: [camera-shop-0-000103#6, camera-shop-0-001020#4, camera-shop-0-001100#8]
  - rule: IF customer one_do_long_exposure, topic nikon THEN say no_it_is_not_able-at-nikon
    support: 21
    probability: 0.4565
    alternatives: {now-at-nikon: 0.2541, not_really_no-at-nikon: 0.1842, want_the_canon_it_is_able-at-sony: 0.0616, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.0432}
    source: compiled
    evidence: [camera-shop-0-000054#6, camera-shop-0-000371#23, camera-shop-0-001206#5]
  - rule: IF customer dslr, topic nikon THEN say no_it_is_not_a_dslr-at-nikon
    support: 17
    probability: 0.3591
    alternatives: {not_really_no-at-nikon: 0.3385, not_great_at_high_iso-at-nikon: 0.1158, point_and_shoot_camera-at-nikon: 0.0957, not_a_mirrorless_camera-at-nikon: 0.091}
    source: compiled
    evidence: [camera-shop-0-000254#13, camera-shop-0-000907#9, camera-shop-0-001823#5]
  - rule: IF customer nikon_light, topic nikon THEN say light_2-at-nikon
    support: 20
    probability: 0.3547
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-nikon: 0.3088, not_really_no-at-nikon: 0.1368, quite_cheap-at-nikon: 0.108, no_unfortunately_this_one_quite_heavy-at-nikon: 0.0804}
    source: compiled
    evidence: [camera-shop-0-000117#5, camera-shop-0-000147#9, camera-shop-0-000233#8]
  - rule: IF customer can_long_exposure_2, topic nikon THEN say no_it_is_not_able-at-nikon
    support: 20
    probability: 0.3724
    alternatives: {not_really_no-at-nikon: 0.2559, now-at-nikon: 0.2307, no_not_fully_manual_if_you_want-at-nikon: 0.0731, not_great_at_high_iso-at-nikon: 0.0679}
    source: compiled
    evidence: [camera-shop-0-000059#7, camera-shop-0-000201#9, camera-shop-0-000448#11]
  - rule: IF customer come_in_silver, topic nikon THEN say available_in_silver-at-nikon
    support: 20
    probability: 0.488
    alternatives: {available_in_pink-at-nikon: 0.1434, available_an_pink-at-nikon: 0.1394, available_fine-at-nikon: 0.1003, not_really_no-at-nikon: 0.1288}
    source: compiled
    evidence: [camera-shop-0-000005#13, camera-shop-0-000159#4, camera-shop-0-000185#8]
  - rule: IF customer eos_do_beauty_retouching, topic nikon THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 16
    probability: 0.3989
    alternatives: {camera_is_equipped_retouch_effects-at-nikon: 0.1982, not_really_no-at-nikon: 0.1328, now-at-nikon: 0.0765, manual_in_black-at-nikon: 0.0618}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer version, topic nikon THEN say anything_else-at-nikon
    support: 4
    probability: 0.3746
    alternatives: {what_kind_of_photos-at-nikon: 0.199, what-at-nikon: 0.1813, not_really_no-at-nikon: 0.1618, not_great_at_high_iso-at-nikon: 0.0833}
    source: compiled
    evidence: [camera-shop-0-000075#8, camera-shop-0-000197#9, camera-shop-0-001853#25]
  - rule: IF customer canon_eos_have_preset_modes, topic nikon THEN say full_of_preset_modes-at-nikon
    support: 17
    probability: 0.4708
    alternatives: {not_really_no-at-nikon: 0.1689, all_in_red-at-nikon: 0.1544, not_full_of_artistic_modes-at-nikon: 0.1367, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.0692}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer canon_a_dslr, topic nikon THEN say no_it_is_not_a_dslr-at-nikon
    support: 21
    probability: 0.4916
    alternatives: {not_really_no-at-nikon: 0.2738, not_a_mirrorless_camera-at-nikon: 0.0867, all_no-at-nikon: 0.0766, quite_cheap-at-nikon: 0.0713}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer weigh_a_lot, topic nikon THEN say not_really_no-at-nikon
    support: 7
    probability: 0.1972
    alternatives: {no_unfortunately_this_one_quite_heavy-at-nikon: 0.1067, no_it_is_not_quite_heavy-at-nikon: 0.0992, light_2-at-nikon: 0.0862, light_which_makes_it_good_for_the_outdoors-at-nikon: 0.0725}
    source: compiled
    evidence: [camera-shop-0-001609#8]
  - rule: IF customer how_many_points, topic nikon THEN say equipped_with_many_autofocus_points-at-nikon
    support: 16
    probability: 0.405
    alternatives: {many_autofocus_points-at-nikon: 0.3653, not_really_no-at-nikon: 0.1012, not_great_at_high_iso-at-nikon: 0.0714, equipped_with_many_autofocus_points_sony-at-sony: 0.0571}
    source: compiled
    evidence: [camera-shop-0-001212#7, camera-shop-0-001374#8]
  - rule: IF customer sony_full_manual_control, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 22
    probability: 0.4618
    alternatives: {not_really_no-at-nikon: 0.3146, now-at-nikon: 0.0875, not_a_full_frame_camera-at-nikon: 0.0751, not_great_at_high_iso-at-nikon: 0.061}
    source: compiled
    evidence: [camera-shop-0-001194#5]
  - rule: IF customer much_2, topic nikon THEN say anything_else-at-nikon
    support: 7
    probability: 0.4453
    alternatives: {what_kind_of_photos-at-nikon: 0.2364, what-at-nikon: 0.1936, quite_cheap-at-nikon: 0.0668, not_really_no-at-nikon: 0.0376}
    source: compiled
    evidence: [camera-shop-0-000007#25, camera-shop-0-000236#11, camera-shop-0-000929#4]
  - rule: IF customer come_in_different_colors_2, topic nikon THEN say available_in_lots_of_colors-at-nikon
    support: 14
    probability: 0.1283
    alternatives: {not_really_no-at-nikon: 0.087, available_in_purple-at-nikon: 0.055, available_in_black-at-nikon: 0.053, available_in_red-at-nikon: 0.0515}
    source: compiled
    evidence: [camera-shop-0-000524#4, camera-shop-0-000658#16, camera-shop-0-001869#5]
  - rule: IF customer thank_3, topic nikon THEN say coming-at-nikon
    support: 13
    probability: 0.3477
    alternatives: {coming-at-sony: 0.0687, full_frame_camera-at-nikon: 0.0633, what-at-nikon: 0.3059, anything_else-at-nikon: 0.2144}
    source: compiled
    evidence: [camera-shop-0-000031#12, camera-shop-0-000057#10, camera-shop-0-000119#13]
  - rule: IF customer coming_before_a_camera, topic nikon THEN say anything_else-at-nikon
    support: 2
    probability: 0.1822
    alternatives: {what-at-nikon: 0.1007, what_kind_of_photos-at-nikon: 0.0964, nikon_4-at-nikon: 0.0781, not_really_no-at-nikon: 0.0725}
    source: compiled
    evidence: [camera-shop-0-000160#6, camera-shop-0-000176#4, camera-shop-0-001491#19]
  - rule: IF customer what_but_nikon, topic nikon THEN say nikon_4-at-nikon
    support: 2
    probability: 0.2618
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.2297, sony_3-at-nikon: 0.2182, not_really_no-at-nikon: 0.1405, anything_else-at-nikon: 0.1288}
    source: compiled
    evidence: [camera-shop-0-000225#18, camera-shop-0-000394#14, camera-shop-0-001493#5]
  - rule: IF customer come_in_red, topic nikon THEN say available_in_red-at-nikon
    support: 16
    probability: 0.2118
    alternatives: {available_in_black-at-nikon: 0.1398, available_in_purple-at-nikon: 0.1135, manual_in_black-at-nikon: 0.1033, should_mention_it_is_available-at-nikon: 0.0842}
    source: compiled
    evidence: [camera-shop-0-000042#6, camera-shop-0-000114#4, camera-shop-0-000176#3]
  - rule: IF customer sony_mirrorless, topic nikon THEN say not_a_mirrorless_camera-at-nikon
    support: 18
    probability: 0.4502
    alternatives: {not_really_no-at-nikon: 0.2668, all_no-at-nikon: 0.1234, quite_cheap-at-nikon: 0.0803, light_2-at-nikon: 0.0792}
    source: compiled
    evidence: [camera-shop-0-000044#6, camera-shop-0-000190#12, camera-shop-0-000221#17]
  - rule: IF customer sony_come_in_pink, topic nikon THEN say available_in_pink-at-nikon
    support: 15
    probability: 0.4846
    alternatives: {available_in_silver-at-nikon: 0.1585, available_an_pink-at-nikon: 0.1367, available_in_purple-at-nikon: 0.1259, available_in_red-at-nikon: 0.0943}
    source: compiled
    evidence: [camera-shop-0-000566#3, camera-shop-0-000567#6, camera-shop-0-000742#7]
  - rule: IF customer nikon_come_colors, topic nikon THEN say available_in_lots_of_colors-at-nikon
    support: 18
    probability: 0.5255
    alternatives: {available_in_purple-at-nikon: 0.1359, available_an_pink-at-nikon: 0.1008, available_in_red-at-nikon: 0.1244, available_in_black-at-nikon: 0.1134}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer art_filters_on_that_one, topic nikon THEN say not_full_of_artistic_modes-at-nikon
    support: 14
    probability: 0.2766
    alternatives: {not_really_no-at-nikon: 0.2725, full_of_preset_modes-at-nikon: 0.142, now-at-nikon: 0.095, not_great_at_high_iso-at-nikon: 0.0788}
    source: compiled
    evidence: [camera-shop-0-000492#5, camera-shop-0-000803#10, camera-shop-0-000870#3]
  - rule: IF customer come_in_silver_2, topic nikon THEN say available_in_silver-at-nikon
    support: 8
    probability: 0.2898
    alternatives: {available_in_pink-at-nikon: 0.1193, not_really_no-at-nikon: 0.1133, available_an_pink-at-nikon: 0.0917, full_of_preset_modes-at-nikon: 0.0817}
    source: compiled
    evidence: [camera-shop-0-001256#9]
  - rule: IF customer mode_one_fine, topic nikon THEN say can_i_help-at-middle
    support: 2
    probability: 0.4219
    alternatives: {not_suitable_in_white-at-nikon: 0.4219, anything_else-at-nikon: 0.0703, not_really_no-at-nikon: 0.0471, what-at-nikon: 0.0388}
    source: compiled
    evidence: [camera-shop-0-000052#11, camera-shop-0-000260#10, camera-shop-0-000674#17]
  - rule: IF customer coolpix_a_dslr, topic nikon THEN say no_it_is_not_a_dslr-at-nikon
    support: 14
    probability: 0.3841
    alternatives: {not_really_no-at-nikon: 0.3405, not_great_at_high_iso-at-nikon: 0.0963, not_a_mirrorless_camera-at-nikon: 0.0915, now-at-nikon: 0.0875}
    source: compiled
    evidence: [camera-shop-0-000057#8, camera-shop-0-000425#6, camera-shop-0-000489#7]
  - rule: IF customer can_i_get_this_nikon_in_black, topic nikon THEN say available_in_black-at-nikon
    support: 12
    probability: 0.2339
    alternatives: {should_mention_it_is_available-at-nikon: 0.1837, manual_in_black-at-nikon: 0.1598, available_in_purple-at-nikon: 0.1134, available_in_red-at-nikon: 0.1098}
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want, topic nikon THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 16
    probability: 0.3224
    alternatives: {nikon_it_is_available-at-nikon: 0.2321, canon_is_the_one-at-canon: 0.1962, sony_it_is_available-at-sony: 0.1827, want_the_canon_it_is_on_the_expensive_side-at-canon: 0.0666}
    source: compiled
    evidence: [camera-shop-0-000007#27, camera-shop-0-000394#17, camera-shop-0-000579#6]
  - rule: IF customer able_to_do_long_exposures, topic nikon THEN say no_it_is_not_able-at-nikon
    support: 5
    probability: 0.2134
    alternatives: {nikon_it_is_available-at-nikon: 0.1475, now-at-nikon: 0.1304, want_the_canon_it_is_able-at-sony: 0.1297, sony_it_is_available-at-sony: 0.1254}
    source: compiled
    evidence: [camera-shop-0-000004#6, camera-shop-0-000147#7, camera-shop-0-000690#15]
  - rule: IF customer camera_come_in_silver, topic nikon THEN say available_in_silver-at-nikon
    support: 14
    probability: 0.5019
    alternatives: {available_in_pink-at-nikon: 0.1491, available_an_pink-at-nikon: 0.1466, available_fine-at-nikon: 0.1006, available_in_lots_of_colors-at-nikon: 0.1018}
    source: compiled
    evidence: [camera-shop-0-000049#19, camera-shop-0-000556#7, camera-shop-0-000589#5]
  - rule: IF customer white_version, topic nikon THEN say not_available_in_white-at-nikon
    support: 8
    probability: 0.2409
    alternatives: {not_really_no-at-nikon: 0.1768, nice_thing_is_that_it_is_available-at-nikon: 0.1266, available_in_silver-at-nikon: 0.0823, available_in_pink-at-nikon: 0.0683}
    source: compiled
    evidence: [camera-shop-0-000076#8, camera-shop-0-001503#6, camera-shop-0-001893#4]
  - rule: IF customer one_that_is_more_quite, topic nikon THEN say nikon_it_is_available-at-nikon
    support: 9
    probability: 0.2696
    alternatives: {canon_is_the_one-at-canon: 0.2264, sony_it_is_available-at-sony: 0.2172, want_the_sony_it_is_fully_manual-at-sony: 0.1002, want_the_canon_it_is_on_the_expensive_side-at-canon: 0.066}
    source: compiled
    evidence: [camera-shop-0-000094#8, camera-shop-0-000184#8, camera-shop-0-000280#6]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic nikon THEN say not_a_mirrorless_camera-at-nikon
    support: 7
    probability: 0.2669
    alternatives: {not_really_no-at-nikon: 0.259, quite_cheap-at-nikon: 0.1279, all_no-at-nikon: 0.098, light_2-at-nikon: 0.0926}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer points, topic nikon THEN say can_i_help-at-middle
    support: 7
    probability: 0.6133
    alternatives: {thanks_2-at-sony: 0.1752, equipped_with_many_autofocus_points-at-nikon: 0.0787, many_autofocus_points-at-nikon: 0.0711, no_it_is_not_able-at-nikon: 0.0616}
    source: compiled
    evidence: [camera-shop-0-000604#8, camera-shop-0-001634#4]
  - rule: IF customer what_colors_does_this_canon_come, topic nikon THEN say available_in_lots_of_colors-at-nikon
    support: 10
    probability: 0.2473
    alternatives: {not_really_no-at-nikon: 0.1108, available_in_purple-at-nikon: 0.0832, available_in_red-at-nikon: 0.078, available_in_silver-at-nikon: 0.0753}
    source: compiled
    evidence: [camera-shop-0-000094#13, camera-shop-0-000192#8, camera-shop-0-000556#20]
  - rule: IF customer white_sony, topic nikon THEN say not_available_in_white-at-nikon
    support: 9
    probability: 0.4256
    alternatives: {nice_thing_is_that_it_is_available-at-nikon: 0.2151, not_really_no-at-nikon: 0.1384, available_in_silver-at-nikon: 0.1204, available_in_pink-at-nikon: 0.0858}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000082#6, camera-shop-0-000088#8]
  - rule: IF customer can_i_control_everything_manually_coolpix, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 10
    probability: 0.3616
    alternatives: {not_really_no-at-nikon: 0.3494, now-at-nikon: 0.1147, not_great_at_high_iso-at-nikon: 0.0879, not_a_full_frame_camera-at-nikon: 0.0865}
    source: compiled
    evidence: [camera-shop-0-000464#3, camera-shop-0-000504#5, camera-shop-0-000539#7]
  - rule: IF customer can_could_tell_me_about, topic nikon THEN say nikon_4-at-nikon
    support: 10
    probability: 0.3397
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.296, sony_3-at-nikon: 0.2798, all_no-at-nikon: 0.0473, anything_else-at-nikon: 0.0372}
    source: compiled
    evidence: [camera-shop-0-000075#7, camera-shop-0-000223#2, camera-shop-0-000595#3]
  - rule: IF customer something_equipped_with_many_autofocus_points, topic nikon THEN say equipped_with_many_autofocus_points_sony-at-sony
    support: 7
    probability: 0.3151
    alternatives: {nikon_it_is_available-at-nikon: 0.2263, sony_it_is_available-at-sony: 0.1917, canon_is_the_one-at-canon: 0.1772, want_the_sony_it_is_fully_manual-at-sony: 0.0897}
    source: compiled
    evidence: [camera-shop-0-001183#3, camera-shop-0-001190#5, camera-shop-0-001257#12]
  - rule: IF customer something_fully_manual_if_you_want_instead, topic nikon THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 8
    probability: 0.3077
    alternatives: {nikon_it_is_available-at-nikon: 0.2367, canon_is_the_one-at-canon: 0.1991, sony_it_is_available-at-sony: 0.1875, want_the_canon_it_is_on_the_expensive_side-at-canon: 0.0675}
    source: compiled
    evidence: [camera-shop-0-000455#5, camera-shop-0-000588#4, camera-shop-0-001386#16]
  - rule: IF customer point_and_shoot_sony, topic nikon THEN say point_and_shoot_camera-at-nikon
    support: 10
    probability: 0.5513
    alternatives: {camera_is_very_light-at-nikon: 0.2589, not_really_no-at-nikon: 0.1093, no_it_is_not_a_dslr-at-nikon: 0.0406, light_2-at-nikon: 0.0399}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000605#10, camera-shop-0-000866#7]
  - rule: IF customer purple, topic nikon THEN say available_in_purple-at-nikon
    support: 10
    probability: 0.2222
    alternatives: {available_in_black-at-nikon: 0.158, manual_in_black-at-nikon: 0.1337, available_in_red-at-nikon: 0.132, should_mention_it_is_available-at-nikon: 0.0968}
    source: compiled
    evidence: [camera-shop-0-000007#41, camera-shop-0-000026#13, camera-shop-0-000112#3]
  - rule: IF customer one_that_is_more_equipped, topic nikon THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 2
    probability: 0.1911
    alternatives: {nikon_it_is_available-at-nikon: 0.1557, sony_it_is_available-at-sony: 0.1273, canon_is_the_one-at-canon: 0.1235, camera_is_equipped_retouch_effects-at-nikon: 0.0932}
    source: compiled
    evidence: [camera-shop-0-000283#10, camera-shop-0-000354#4, camera-shop-0-000507#4]
  - rule: IF customer something_full_of_preset_modes_instead, topic nikon THEN say sony_is_the_one_that_is_full_modes-at-sony
    support: 4
    probability: 0.3635
    alternatives: {one_that_is_full_of_preset_modes-at-nikon: 0.2726, one_that_is_full_of_preset_modes-at-sony: 0.1818, nikon_it_is_available-at-nikon: 0.0985, sony_it_is_available-at-sony: 0.0836}
    source: compiled
    evidence: [camera-shop-0-001387#5]
  - rule: IF customer something_great_at_high_iso_instead, topic nikon THEN say not_great_at_high_iso-at-nikon
    support: 3
    probability: 0.3366
    alternatives: {not_really_no-at-nikon: 0.2398, canon_is_the_one_that_is_great_at_high_iso-at-canon: 0.2101, nikon_it_is_available-at-nikon: 0.1115, sony_it_is_available-at-sony: 0.102}
    source: compiled
    evidence: [camera-shop-0-000703#21, camera-shop-0-001424#10]
  - rule: IF customer nikon_have_artistic_modes, topic nikon THEN say not_full_of_artistic_modes-at-nikon
    support: 8
    probability: 0.3434
    alternatives: {not_really_no-at-nikon: 0.3059, full_of_preset_modes-at-nikon: 0.1391, now-at-nikon: 0.1072, no_not_fully_manual_if_you_want-at-nikon: 0.0863}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer shot_photos_canon, topic nikon THEN say nikon_4-at-nikon
    support: 2
    probability: 0.1898
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.1662, sony_3-at-nikon: 0.1572, anything_else-at-nikon: 0.1059, not_really_no-at-nikon: 0.0701}
    source: compiled
    evidence: [camera-shop-0-001602#4, camera-shop-0-001635#3]
  - rule: IF customer nikon_3, topic nikon THEN say not_really_no-at-nikon
    support: 2
    probability: 0.2384
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.1863, one_is_not_on_the_expensive_side-at-nikon: 0.1591, not_a_mirrorless_camera-at-nikon: 0.1099, light_2-at-nikon: 0.0769}
    source: compiled
    evidence: [camera-shop-0-000040#4, camera-shop-0-000440#3, camera-shop-0-000663#5]
  - rule: IF customer one_expensive_side, topic nikon THEN say expensive_side-at-canon
    support: 5
    probability: 0.4145
    alternatives: {want_the_canon_it_is_on_the_expensive_side-at-canon: 0.4145, nikon_it_is_available-at-nikon: 0.0643, not_really_no-at-nikon: 0.0536, sony_it_is_available-at-sony: 0.053}
    source: compiled
    evidence: [camera-shop-0-000088#21, camera-shop-0-000862#10, camera-shop-0-001648#12]
  - rule: IF customer nikon_mirrorless, topic nikon THEN say not_really_no-at-nikon
    support: 5
    probability: 0.2422
    alternatives: {not_a_mirrorless_camera-at-nikon: 0.1927, all_no-at-nikon: 0.0799, not_great_at_high_iso-at-nikon: 0.0741, no_not_fully_manual_if_you_want-at-nikon: 0.0705}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer can_i_control_nothing_manually_on_this_one, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 3
    probability: 0.4066
    alternatives: {not_really_no-at-nikon: 0.3174, no_it_is_not_a_dslr-at-nikon: 0.1163, now-at-nikon: 0.0866, not_a_full_frame_camera-at-nikon: 0.0732}
    source: compiled
    evidence: [camera-shop-0-000077#10, camera-shop-0-000221#11, camera-shop-0-001089#1]
  - rule: IF customer camera_heavy, topic nikon THEN say not_really_no-at-nikon
    support: 2
    probability: 0.1577
    alternatives: {light_2-at-nikon: 0.1114, point_and_shoot_camera-at-nikon: 0.0993, light_which_makes_it_good_for_the_outdoors-at-nikon: 0.0949, no_unfortunately_this_one_quite_heavy-at-nikon: 0.0915}
    source: compiled
    evidence: [camera-shop-0-001323#11, camera-shop-0-001531#22]
  - rule: IF customer heavy, topic nikon THEN say not_really_no-at-nikon
    support: 2
    probability: 0.2554
    alternatives: {no_it_is_not_quite_heavy-at-nikon: 0.2111, no_unfortunately_this_one_quite_heavy-at-nikon: 0.2077, light_2-at-nikon: 0.1254, light_which_makes_it_good_for_the_outdoors-at-nikon: 0.1073}
    source: compiled
    evidence: [camera-shop-0-000170#7, camera-shop-0-000746#17, camera-shop-0-001008#5]
  - rule: IF customer how_heavy_is_the_canon, topic nikon THEN say light_2-at-nikon
    support: 6
    probability: 0.2442
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-nikon: 0.2116, not_really_no-at-nikon: 0.1701, quite_cheap-at-nikon: 0.0989, equipped_with_many_autofocus_points-at-nikon: 0.0713}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer canon_have_bulb, topic nikon THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 9
    probability: 0.4242
    alternatives: {not_really_no-at-nikon: 0.2296, now-at-nikon: 0.1293, full_of_preset_modes-at-nikon: 0.1185, no_it_is_not_able-at-nikon: 0.0984}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer thank_i_ll_buy, topic nikon THEN say ring_you_up_at_the_counter-at-nikon
    support: 6
    probability: 0.3329
    alternatives: {expensive_side-at-nikon: 0.1236, great_i_ll_ring_you_but_at_the_counter-at-nikon: 0.1055, not_really_no-at-nikon: 0.2227, nikon_4-at-nikon: 0.2153}
    source: compiled
    evidence: [camera-shop-0-000093#13, camera-shop-0-000107#12, camera-shop-0-000239#4]
  - rule: IF customer nikon_bulb, topic nikon THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.3191
    alternatives: {not_really_no-at-nikon: 0.3064, now-at-nikon: 0.145, no_it_is_not_able-at-nikon: 0.1074, full_of_preset_modes-at-nikon: 0.1182}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer thank_which, topic nikon THEN say coming-at-nikon
    support: 7
    probability: 0.3522
    alternatives: {coming-at-sony: 0.0693, full_frame_camera-at-nikon: 0.0637, what-at-nikon: 0.3087, anything_else-at-nikon: 0.206}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer thank_about, topic nikon THEN say thanks_2-at-sony
    support: 2
    probability: 0.3857
    alternatives: {time-at-nikon: 0.3857, nikon_4-at-nikon: 0.0846, one_of_our_most_popular_models-at-nikon: 0.0739, sony_3-at-nikon: 0.0701}
    source: compiled
    evidence: [camera-shop-0-000070#8, camera-shop-0-000303#9, camera-shop-0-000414#15]
  - rule: IF customer one_that_is_more_full_modes, topic nikon THEN say sony_is_the_one_that_is_full_modes-at-sony
    support: 6
    probability: 0.6753
    alternatives: {nikon_it_is_available-at-nikon: 0.1074, sony_it_is_available-at-sony: 0.0887, canon_is_the_one-at-canon: 0.0858, want_the_sony_it_is_fully_manual-at-sony: 0.0428}
    source: compiled
    evidence: [camera-shop-0-000194#12, camera-shop-0-000448#10, camera-shop-0-000581#18]
  - rule: IF customer camera_expensive, topic nikon THEN say expensive_side-at-canon
    support: 6
    probability: 0.7929
    alternatives: {not_really_no-at-nikon: 0.0694, no_it_is_not_on_the_expensive_side-at-nikon: 0.0608, one_is_not_on_the_expensive_side-at-nikon: 0.0513, quite_cheap-at-nikon: 0.0257}
    source: compiled
    evidence: [camera-shop-0-000061#5, camera-shop-0-000331#25, camera-shop-0-000404#17]
  - rule: IF customer eos_cheap, topic nikon THEN say quite_cheap-at-nikon
    support: 5
    probability: 0.4285
    alternatives: {quite_great-at-nikon: 0.23, not_really_no-at-nikon: 0.1321, light_2-at-nikon: 0.1154, light_which_makes_it_good_for_the_outdoors-at-nikon: 0.094}
    source: compiled
    evidence: [camera-shop-0-000025#11, camera-shop-0-000429#4, camera-shop-0-000682#8]
  - rule: IF customer can_it_do_bulb_exposures, topic nikon THEN say not_really_no-at-nikon
    support: 3
    probability: 0.364
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.2616, now-at-nikon: 0.1418, not_great_at_high_iso-at-nikon: 0.1193, not_full_of_artistic_modes-at-nikon: 0.1109}
    source: compiled
    evidence: [camera-shop-0-000241#2, camera-shop-0-001671#9, camera-shop-0-001945#6]
  - rule: IF customer nikon_coolpix_come_in_pink, topic nikon THEN say available_in_pink-at-nikon
    support: 8
    probability: 0.5263
    alternatives: {available_in_silver-at-nikon: 0.1649, available_an_pink-at-nikon: 0.1456, available_in_lots_of_colors-at-nikon: 0.0847, not_available_in_white-at-nikon: 0.0785}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer you, topic nikon THEN say anything_else-at-nikon
    support: 2
    probability: 0.5026
    alternatives: {what_kind_of_photos-at-nikon: 0.2654, what-at-nikon: 0.2093, coming-at-nikon: 0.0114, let-at-nikon: 0.0095}
    source: compiled
    evidence: [camera-shop-0-001118#8, camera-shop-0-001818#6]
  - rule: IF customer canon_eos_pricey, topic nikon THEN say no_it_is_not_on_the_expensive_side-at-nikon
    support: 6
    probability: 0.2917
    alternatives: {not_really_no-at-nikon: 0.2515, one_is_not_on_the_expensive_side-at-nikon: 0.2451, quite_cheap-at-nikon: 0.1076, light_2-at-nikon: 0.104}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000105#21, camera-shop-0-000750#5]
  - rule: IF customer something_quite_cheap_instead, topic nikon THEN say want_quite_cheap-at-nikon
    support: 3
    probability: 0.4217
    alternatives: {want_quite_cheap-at-sony: 0.2811, nikon_it_is_available-at-nikon: 0.1114, canon_is_the_one-at-canon: 0.0947, sony_it_is_available-at-sony: 0.0911}
    source: compiled
    evidence: [camera-shop-0-000445#17, camera-shop-0-000675#15, camera-shop-0-001424#7]
  - rule: IF customer white_version_of_the_nikon, topic nikon THEN say not_available_in_white-at-nikon
    support: 6
    probability: 0.3562
    alternatives: {not_really_no-at-nikon: 0.2109, nice_thing_is_that_it_is_available-at-nikon: 0.1744, available_in_silver-at-nikon: 0.0956, sony_it_is_available-at-sony: 0.0754}
    source: compiled
    evidence: [camera-shop-0-000369#7, camera-shop-0-000651#5, camera-shop-0-000722#8]
  - rule: IF customer say_, topic nikon THEN say anything_else-at-nikon
    support: 3
    probability: 0.2756
    alternatives: {nikon_4-at-nikon: 0.1642, what_kind_of_photos-at-nikon: 0.1461, one_of_our_most_popular_models-at-nikon: 0.144, sony_3-at-nikon: 0.1352}
    source: compiled
    evidence: [camera-shop-0-000257#6, camera-shop-0-000783#9]
  - rule: IF customer night_iso, topic nikon THEN say not_great_at_high_iso-at-nikon
    support: 3
    probability: 0.259
    alternatives: {anything_else-at-nikon: 0.1869, not_really_no-at-nikon: 0.1831, what-at-nikon: 0.1055, what_kind_of_photos-at-nikon: 0.0987}
    source: compiled
    evidence: [camera-shop-0-000905#3, camera-shop-0-001513#13]
  - rule: IF customer one_that_is_more_equipped_with_many_autofocus, topic nikon THEN say equipped_with_many_autofocus_points-at-nikon
    support: 2
    probability: 0.2598
    alternatives: {equipped_with_many_autofocus_points_sony-at-sony: 0.2526, many_autofocus_points-at-nikon: 0.2355, nikon_it_is_available-at-nikon: 0.1192, sony_it_is_available-at-sony: 0.1027}
    source: compiled
    evidence: [camera-shop-0-000411#13, camera-shop-0-000416#7, camera-shop-0-000630#11]
  - rule: IF customer camera_come_in_red, topic nikon THEN say available_in_red-at-nikon
    support: 3
    probability: 0.2246
    alternatives: {available_in_black-at-nikon: 0.143, available_in_purple-at-nikon: 0.1216, not_really_no-at-nikon: 0.1085, manual_in_black-at-nikon: 0.1082}
    source: compiled
    evidence: [camera-shop-0-000038#8, camera-shop-0-000674#8, camera-shop-0-000995#12]
  - rule: IF customer i, topic nikon THEN say anything_else-at-nikon
    support: 4
    probability: 0.5065
    alternatives: {what_kind_of_photos-at-nikon: 0.2692, what-at-nikon: 0.2053, let-at-nikon: 0.0096, not_really_no-at-nikon: 0.0093}
    source: compiled
    evidence: [camera-shop-0-000061#4, camera-shop-0-000248#3, camera-shop-0-000618#16]
  - rule: IF customer i_2, topic nikon THEN say anything_else-at-nikon
    support: 3
    probability: 0.4349
    alternatives: {what_kind_of_photos-at-nikon: 0.2296, what-at-nikon: 0.2, no_it_is_not_able-at-nikon: 0.0761, now-at-nikon: 0.047}
    source: compiled
    evidence: [camera-shop-0-000526#13, camera-shop-0-001324#21, camera-shop-0-001491#7]
  - rule: IF customer tell_me_about_sony, topic nikon THEN say nikon_4-at-nikon
    support: 6
    probability: 0.3434
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.2992, sony_3-at-nikon: 0.2829, all_no-at-nikon: 0.0477, not_suitable_in_white-at-nikon: 0.0268}
    source: compiled
    evidence: [camera-shop-0-001740#2, camera-shop-0-001759#11]
  - rule: IF customer point_any_shoot, topic nikon THEN say point_and_shoot_camera-at-nikon
    support: 3
    probability: 0.6097
    alternatives: {camera_is_very_light-at-nikon: 0.2847, not_really_no-at-nikon: 0.0495, equipped_with_many_autofocus_points-at-nikon: 0.0281, quite_cheap-at-nikon: 0.028}
    source: compiled
    evidence: [camera-shop-0-000816#11, camera-shop-0-001520#20, camera-shop-0-001534#4]
  - rule: IF customer come_in_fine, topic nikon THEN say available_in_pink-at-nikon
    support: 2
    probability: 0.1245
    alternatives: {available_in_black-at-nikon: 0.1126, available_in_purple-at-nikon: 0.0969, manual_in_black-at-nikon: 0.0871, should_mention_it_is_available-at-nikon: 0.0765}
    source: compiled
    evidence: [camera-shop-0-001426#4, camera-shop-0-001584#13, camera-shop-0-001764#6]
  - rule: IF customer one_come_in_purple, topic nikon THEN say available_in_purple-at-nikon
    support: 4
    probability: 0.1438
    alternatives: {available_in_black-at-nikon: 0.0977, not_really_no-at-nikon: 0.0945, manual_in_black-at-nikon: 0.0867, available_in_red-at-nikon: 0.084}
    source: compiled
    evidence: [camera-shop-0-001970#6]
  - rule: IF customer can_this_do_dog_exposure, topic nikon THEN say no_it_is_not_able-at-nikon
    support: 4
    probability: 0.3296
    alternatives: {not_really_no-at-nikon: 0.2865, now-at-nikon: 0.2193, not_great_at_high_iso-at-nikon: 0.0851, no_not_fully_manual_if_you_want-at-nikon: 0.0794}
    source: compiled
    evidence: [camera-shop-0-000556#8, camera-shop-0-001457#8]
  - rule: IF customer bulb_mode_2, topic nikon THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 4
    probability: 0.2472
    alternatives: {nikon_it_is_available-at-nikon: 0.1844, canon_is_the_one-at-canon: 0.1615, sony_it_is_available-at-sony: 0.1479, not_really_no-at-nikon: 0.1438}
    source: compiled
    evidence: [camera-shop-0-000526#12, camera-shop-0-001332#14, camera-shop-0-001673#13]
  - rule: IF customer one_have_full_manual_colors, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 4
    probability: 0.3655
    alternatives: {not_really_no-at-nikon: 0.3518, now-at-nikon: 0.1033, not_a_full_frame_camera-at-nikon: 0.09, not_great_at_high_iso-at-nikon: 0.0894}
    source: compiled
    evidence: [camera-shop-0-000238#40, camera-shop-0-000748#14, camera-shop-0-001609#6]
  - rule: IF customer uh, topic nikon THEN say anything_else-at-nikon
    support: 3
    probability: 0.5074
    alternatives: {what_kind_of_photos-at-nikon: 0.2704, what-at-nikon: 0.2063, let-at-nikon: 0.0093, not_really_no-at-nikon: 0.0066}
    source: compiled
    evidence: [camera-shop-0-000015#7, camera-shop-0-000016#12, camera-shop-0-000307#9]
  - rule: IF customer this, topic nikon THEN say quite_heavy-at-canon
    support: 2
    probability: 0.7792
    alternatives: {not_really_no-at-nikon: 0.0707, not_full_of_artistic_modes-at-nikon: 0.0585, no_unfortunately_this_one_quite_heavy-at-nikon: 0.0461, no_it_is_not_quite_heavy-at-nikon: 0.0455}
    source: compiled
    evidence: [camera-shop-0-001351#6]
  - rule: IF customer one_a_proper_mostly_camera, topic nikon THEN say no_it_is_not_a_dslr-at-nikon
    support: 3
    probability: 0.4059
    alternatives: {not_really_no-at-nikon: 0.2835, not_a_full_frame_camera-at-nikon: 0.1537, all_no-at-nikon: 0.079, not_a_mirrorless_camera-at-nikon: 0.0778}
    source: compiled
    evidence: [camera-shop-0-000836#6, camera-shop-0-000927#9]
  - rule: IF customer ll_think_over, topic nikon THEN say time-at-canon
    support: 4
    probability: 0.7129
    alternatives: {nikon_4-at-nikon: 0.0805, one_of_our_most_popular_models-at-nikon: 0.0705, what-at-nikon: 0.0699, sony_3-at-nikon: 0.0662}
    source: compiled
    evidence: [camera-shop-0-000028#17, camera-shop-0-000414#14, camera-shop-0-000588#13]
  - rule: IF customer easy_out_point_around_shoot, topic nikon THEN say point_and_shoot_camera-at-nikon
    support: 4
    probability: 0.6085
    alternatives: {camera_is_very_light-at-nikon: 0.2839, not_really_no-at-nikon: 0.0512, quite_cheap-at-nikon: 0.0283, equipped_with_many_autofocus_points-at-nikon: 0.0281}
    source: compiled
    evidence: [camera-shop-0-000593#8, camera-shop-0-001586#5]
  - rule: IF customer nikon_coolpix_pricey, topic nikon THEN say one_is_not_on_the_expensive_side-at-nikon
    support: 3
    probability: 0.3707
    alternatives: {not_really_no-at-nikon: 0.2719, quite_cheap-at-nikon: 0.1298, light_2-at-nikon: 0.1245, not_a_mirrorless_camera-at-nikon: 0.1031}
    source: compiled
    evidence: [camera-shop-0-000231#1, camera-shop-0-001023#3, camera-shop-0-001864#3]
  - rule: IF silence, topic nikon THEN say wait-at-counter
    support: 4387
    probability: 0.2698
    alternatives: {not_really_no-at-nikon: 0.2062, one_nice_thing_is_that_it_is_available_in_silver-at-nikon: 0.184, full_of_preset_modes-at-nikon: 0.1797, camera_is_available_in_red-at-nikon: 0.1604}
    source: compiled
    evidence: [camera-shop-0-000001#4, camera-shop-0-000002#9, camera-shop-0-000004#5]
  - rule: IF unknown, topic nikon THEN say not_really_no-at-nikon
    support: 183
    probability: 0.0713
    alternatives: {nikon_4-at-nikon: 0.0444, one_of_our_most_popular_models-at-nikon: 0.0395, sony_3-at-nikon: 0.038, full_of_preset_modes-at-nikon: 0.031}
    source: compiled
    evidence: [camera-shop-0-000000#5, camera-shop-0-000007#11, camera-shop-0-000008#6]
  # topic sony (its words: sony, alpha)
  - rule: IF customer family_pictures, topic sony THEN say let-at-sony
    support: 482
    probability: 0.4241
    alternatives: {not_really_no-at-sony: 0.2437, sony_3-at-sony: 0.1192, one_of_our_most_popular_models-at-sony: 0.1129, nikon_4-at-sony: 0.1002}
    source: compiled
    evidence: [camera-shop-0-000029#12, camera-shop-0-000043#3, camera-shop-0-000045#9]
  - rule: IF customer thank, topic sony THEN say take_your_fine-at-sony
    support: 150
    probability: 0.2604
    alternatives: {dslr_2-at-sony: 0.2193, thanks_3-at-sony: 0.2095, coming-at-sony: 0.1181, not_really_no-at-sony: 0.1928}
    source: compiled
    evidence: [camera-shop-0-000063#5, camera-shop-0-000565#5, camera-shop-0-000720#8]
  - rule: IF customer hi_or_hello, topic sony THEN say can_i_help-at-middle
    support: 1069
    probability: 0.7881
    alternatives: {not_really_no-at-sony: 0.0576, sony_3-at-sony: 0.056, one_of_our_most_popular_models-at-sony: 0.0516, nikon_4-at-sony: 0.0468}
    source: compiled
    evidence: [camera-shop-0-000016#25, camera-shop-0-000184#11, camera-shop-0-000389#3]
  - rule: IF customer think_about, topic sony THEN say what-at-sony
    support: 104
    probability: 0.2593
    alternatives: {take_your_fine-at-sony: 0.1724, sony_3-at-sony: 0.2084, one_of_our_most_popular_models-at-sony: 0.187, nikon_4-at-sony: 0.173}
    source: compiled
    evidence: [camera-shop-0-000246#9, camera-shop-0-000314#5, camera-shop-0-000393#6]
  - rule: IF customer huh_or_see, topic sony THEN say anything_else-at-sony
    support: 559
    probability: 0.6076
    alternatives: {what_kind_of_photos-at-sony: 0.2125, what-at-sony: 0.1321, now-at-sony: 0.0256, not_really_no-at-sony: 0.0222}
    source: compiled
    evidence: [camera-shop-0-000010#7, camera-shop-0-000010#13, camera-shop-0-000016#17]
  - rule: IF customer camera, topic sony THEN say nikon_the_sony-at-middle
    support: 376
    probability: 0.6474
    alternatives: {nikon_the_sony-at-counter: 0.1963, not_really_no-at-sony: 0.0689, sony_3-at-sony: 0.0452, one_of_our_most_popular_models-at-sony: 0.0422}
    source: compiled
    evidence: [camera-shop-0-000686#4, camera-shop-0-001286#7]
  - rule: IF customer about_the_nikon, topic sony THEN say sony_3-at-sony
    support: 313
    probability: 0.3334
    alternatives: {one_of_our_most_popular_models-at-sony: 0.2972, nikon_4-at-sony: 0.2761, lot-at-sony: 0.0713, not_really_no-at-sony: 0.022}
    source: compiled
    evidence: [camera-shop-0-000309#7, camera-shop-0-000532#9, camera-shop-0-000833#4]
  - rule: IF customer tell_me_about, topic sony THEN say sony_3-at-sony
    support: 312
    probability: 0.3329
    alternatives: {one_of_our_most_popular_models-at-sony: 0.297, nikon_4-at-sony: 0.2761, lot-at-sony: 0.071, not_really_no-at-sony: 0.0229}
    source: compiled
    evidence: [camera-shop-0-000197#3, camera-shop-0-000252#2, camera-shop-0-000619#5]
  - rule: IF customer about_the_sony, topic sony THEN say sony_3-at-sony
    support: 275
    probability: 0.3325
    alternatives: {one_of_our_most_popular_models-at-sony: 0.2966, nikon_4-at-sony: 0.2756, lot-at-sony: 0.0713, not_really_no-at-sony: 0.024}
    source: compiled
    evidence: [camera-shop-0-000001#6, camera-shop-0-000004#8, camera-shop-0-000008#4]
  - rule: IF customer point_and_shoot, topic sony THEN say not_really_no-at-sony
    support: 112
    probability: 0.3602
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-sony: 0.3598, expensive_side-at-sony: 0.1273, not_great_at_high_iso-at-sony: 0.0781, one_is_not_on_the_expensive_side-at-sony: 0.0746}
    source: compiled
    evidence: [camera-shop-0-000007#9, camera-shop-0-000022#26, camera-shop-0-000028#10]
  - rule: IF customer how_autofocus, topic sony THEN say equipped_with_many_autofocus_points-at-sony
    support: 207
    probability: 0.5514
    alternatives: {not_really_no-at-sony: 0.1804, expensive_side-at-sony: 0.0957, quite_cheap-at-sony: 0.0872, light_2-at-sony: 0.0853}
    source: compiled
    evidence: [camera-shop-0-000005#10, camera-shop-0-000052#16, camera-shop-0-000071#5]
  - rule: IF customer retouch, topic sony THEN say no_not_equipped_with_glamour_retouch-at-sony
    support: 173
    probability: 0.3919
    alternatives: {not_really_no-at-sony: 0.3481, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0957, not_great_at_high_iso-at-sony: 0.0833, not_available_in_purple-at-sony: 0.081}
    source: compiled
    evidence: [camera-shop-0-000010#6, camera-shop-0-000025#2, camera-shop-0-000052#12]
  - rule: IF customer expensive_or_frame, topic sony THEN say not_really_no-at-sony
    support: 61
    probability: 0.0995
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0331, one_is_not_on_the_expensive_side-at-sony: 0.032, not_great_at_high_iso-at-sony: 0.0304, light_2-at-sony: 0.0298}
    source: compiled
    evidence: [camera-shop-0-000012#6, camera-shop-0-000021#3, camera-shop-0-000045#11]
  - rule: IF customer how_is_the_iso, topic sony THEN say not_really_no-at-sony
    support: 67
    probability: 0.3713
    alternatives: {not_great_at_high_iso-at-sony: 0.3556, no_unfortunately_this_one-at-sony: 0.0856, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.1, light_2-at-sony: 0.0875}
    source: compiled
    evidence: [camera-shop-0-000012#5, camera-shop-0-000016#18, camera-shop-0-000028#11]
  - rule: IF customer ll, topic sony THEN say ring_you_up_at_the_counter-at-sony
    support: 72
    probability: 0.2354
    alternatives: {excellent_choice_let_s_go-at-sony: 0.2276, nikon_4-at-sony: 0.2238, not_really_no-at-sony: 0.1965, able_to_do_long_exposures_2-at-sony: 0.1167}
    source: compiled
    evidence: [camera-shop-0-000008#9, camera-shop-0-000009#12, camera-shop-0-000034#4]
  - rule: IF customer thank_would_or_high_or_osaka, topic sony THEN say not_really_no-at-sony
    support: 17
    probability: 0.0823
    alternatives: {sony_3-at-sony: 0.0638, anything_else-at-sony: 0.0605, one_of_our_most_popular_models-at-sony: 0.0594, nikon_4-at-sony: 0.0535}
    source: compiled
    evidence: [camera-shop-0-000202#7, camera-shop-0-000305#3, camera-shop-0-000353#8]
  - rule: IF customer ll_2, topic sony THEN say ring_you_up_at_the_counter-at-sony
    support: 75
    probability: 0.248
    alternatives: {excellent_choice_let_s_go-at-sony: 0.2452, sony_3-at-sony: 0.1817, one_of_our_most_popular_models-at-sony: 0.1661, not_really_no-at-sony: 0.159}
    source: compiled
    evidence: [camera-shop-0-000002#10, camera-shop-0-000021#12, camera-shop-0-000026#15]
  - rule: IF customer artistic_modes, topic sony THEN say full_of_artistic_modes-at-sony
    support: 124
    probability: 0.3808
    alternatives: {full_of_preset_modes-at-sony: 0.2088, not_really_no-at-sony: 0.187, full_of_preset_modes_which_makes-at-sony: 0.1584, not_great_at_high_iso-at-sony: 0.0649}
    source: compiled
    evidence: [camera-shop-0-000138#7, camera-shop-0-000196#6, camera-shop-0-000197#5]
  - rule: IF customer having_a_look_around, topic sony THEN say let_me_know-at-middle
    support: 105
    probability: 0.6825
    alternatives: {let_me_know-at-counter: 0.1495, not_really_no-at-sony: 0.069, sony_3-at-sony: 0.0514, one_of_our_most_popular_models-at-sony: 0.0477}
    source: compiled
    evidence: [camera-shop-0-000223#13, camera-shop-0-000340#6, camera-shop-0-000503#11]
  - rule: IF customer excuse_or_snapshots, topic sony THEN say not_really_no-at-sony
    support: 13
    probability: 0.0717
    alternatives: {sony_3-at-sony: 0.063, one_of_our_most_popular_models-at-sony: 0.0584, nikon_4-at-sony: 0.0528, full_of_preset_modes-at-sony: 0.0328}
    source: compiled
    evidence: [camera-shop-0-000105#7, camera-shop-0-000200#7, camera-shop-0-000278#19]
  - rule: IF customer can_long_exposure, topic sony THEN say able_to_do_long_exposures_2-at-sony
    support: 138
    probability: 0.5926
    alternatives: {which_makes_it_good_or_art_school-at-sony: 0.1388, want_the_canon_it_is_able-at-canon: 0.1099, not_really_no-at-sony: 0.0906, one_2-at-sony: 0.068}
    source: compiled
    evidence: [camera-shop-0-000028#9, camera-shop-0-000044#4, camera-shop-0-000109#5]
  - rule: IF customer come_in_purple, topic sony THEN say not_really_no-at-sony
    support: 49
    probability: 0.1982
    alternatives: {not_available_in_purple-at-sony: 0.1711, available_in_black-at-sony: 0.1162, not_available_in_red-at-sony: 0.1043, no_not_available_in_lots-at-sony: 0.0714}
    source: compiled
    evidence: [camera-shop-0-000008#5, camera-shop-0-000032#5, camera-shop-0-000052#14]
  - rule: IF customer idea_yet_or_hard_to_say, topic sony THEN say sony_3-at-sony
    support: 12
    probability: 0.1912
    alternatives: {one_of_our_most_popular_models-at-sony: 0.175, nikon_4-at-sony: 0.1597, not_really_no-at-sony: 0.156, let-at-sony: 0.1198}
    source: compiled
    evidence: [camera-shop-0-000190#11, camera-shop-0-000217#10, camera-shop-0-000732#5]
  - rule: IF customer buy, topic sony THEN say ring_you_up_at_the_counter-at-sony
    support: 60
    probability: 0.2275
    alternatives: {excellent_choice_let_s_go-at-sony: 0.2135, sony_3-at-sony: 0.1993, one_of_our_most_popular_models-at-sony: 0.1825, not_really_no-at-sony: 0.1772}
    source: compiled
    evidence: [camera-shop-0-000016#26, camera-shop-0-000133#15, camera-shop-0-000193#5]
  - rule: IF customer one_or_weigh_a_lot, topic sony THEN say not_really_no-at-sony
    support: 41
    probability: 0.1437
    alternatives: {fully_manual_if_you_want-at-sony: 0.0496, not_great_at_high_iso-at-sony: 0.0491, no_unfortunately_this_one_quite_heavy-at-sony: 0.0473, light_2-at-sony: 0.0466}
    source: compiled
    evidence: [camera-shop-0-000144#14, camera-shop-0-000309#16, camera-shop-0-000511#44]
  - rule: IF customer preset_modes, topic sony THEN say full_of_preset_modes-at-sony
    support: 113
    probability: 0.4077
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.3494, full_of_artistic_modes-at-sony: 0.1096, not_really_no-at-sony: 0.0892, one_2-at-sony: 0.0402}
    source: compiled
    evidence: [camera-shop-0-000026#5, camera-shop-0-000062#19, camera-shop-0-000086#17]
  - rule: IF customer full_manual_control, topic sony THEN say fully_manual_if_you_want-at-sony
    support: 129
    probability: 0.7056
    alternatives: {not_really_no-at-sony: 0.1325, not_a_full_frame_camera-at-sony: 0.0704, no_not_equipped_with_glamour_retouch-at-sony: 0.0469, full_of_preset_modes-at-sony: 0.0446}
    source: compiled
    evidence: [camera-shop-0-000013#4, camera-shop-0-000016#10, camera-shop-0-000018#10]
  - rule: IF customer come_in_pink, topic sony THEN say no_it_is_not_available_in_pink-at-sony
    support: 94
    probability: 0.307
    alternatives: {not_really_no-at-sony: 0.2898, available_in_silver-at-sony: 0.1148, not_available_in_purple-at-sony: 0.1048, one_2-at-sony: 0.0899}
    source: compiled
    evidence: [camera-shop-0-000029#9, camera-shop-0-000045#10, camera-shop-0-000247#14]
  - rule: IF customer scene_modes, topic sony THEN say full_of_preset_modes-at-sony
    support: 114
    probability: 0.4237
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.3638, full_of_artistic_modes-at-sony: 0.1091, not_really_no-at-sony: 0.0682, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.0352}
    source: compiled
    evidence: [camera-shop-0-000022#23, camera-shop-0-000028#5, camera-shop-0-000076#9]
  - rule: IF customer red, topic sony THEN say not_really_no-at-sony
    support: 38
    probability: 0.2355
    alternatives: {not_available_in_red-at-sony: 0.1737, available_in_black-at-sony: 0.1225, not_available_in_purple-at-sony: 0.1167, available_fine-at-sony: 0.0763}
    source: compiled
    evidence: [camera-shop-0-000113#5, camera-shop-0-000134#12, camera-shop-0-000213#10]
  - rule: IF customer silver_one, topic sony THEN say available_in_silver-at-sony
    support: 83
    probability: 0.4412
    alternatives: {not_really_no-at-sony: 0.1437, no_it_is_not_available_in_pink-at-sony: 0.0999, one_2-at-sony: 0.0998, available_in_white-at-sony: 0.0806}
    source: compiled
    evidence: [camera-shop-0-000007#8, camera-shop-0-000022#21, camera-shop-0-000030#3]
  - rule: IF customer full_frame_sensor, topic sony THEN say not_a_full_frame_camera-at-sony
    support: 79
    probability: 0.4454
    alternatives: {not_really_no-at-sony: 0.262, lot-at-sony: 0.1132, fully_manual_if_you_want-at-sony: 0.089, now-at-sony: 0.0707}
    source: compiled
    evidence: [camera-shop-0-000123#12, camera-shop-0-000125#10, camera-shop-0-000144#12]
  - rule: IF customer come_in_white, topic sony THEN say available_in_white-at-sony
    support: 67
    probability: 0.2179
    alternatives: {not_really_no-at-sony: 0.1559, one_2-at-sony: 0.1371, available_in_black-at-sony: 0.0714, not_available_in_purple-at-sony: 0.0673}
    source: compiled
    evidence: [camera-shop-0-000029#11, camera-shop-0-000353#14, camera-shop-0-000444#15]
  - rule: IF customer manual_control, topic sony THEN say fully_manual_if_you_want-at-sony
    support: 77
    probability: 0.5817
    alternatives: {not_really_no-at-sony: 0.1964, not_a_full_frame_camera-at-sony: 0.0857, not_great_at_high_iso-at-sony: 0.0704, full_of_artistic_modes-at-sony: 0.0658}
    source: compiled
    evidence: [camera-shop-0-000005#6, camera-shop-0-000105#13, camera-shop-0-000109#4]
  - rule: IF customer canon_eos, topic sony THEN say not_really_no-at-sony
    support: 8
    probability: 0.0899
    alternatives: {full_of_preset_modes-at-sony: 0.0569, full_of_preset_modes_which_makes-at-sony: 0.0463, one_is_not_on_the_expensive_side-at-sony: 0.0461, available_in_black-at-sony: 0.0444}
    source: compiled
    evidence: [camera-shop-0-000665#7]
  - rule: IF customer how_heavy, topic sony THEN say light_2-at-sony
    support: 73
    probability: 0.2591
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-sony: 0.1974, not_really_no-at-sony: 0.135, quite_cheap-at-sony: 0.0995, no_it_is_not_quite_heavy-at-sony: 0.0938}
    source: compiled
    evidence: [camera-shop-0-000022#28, camera-shop-0-000052#15, camera-shop-0-000202#10]
  - rule: IF customer dslr_camera, topic sony THEN say not_really_no-at-sony
    support: 34
    probability: 0.2446
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.1443, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0854, no_unfortunately_this_one-at-sony: 0.0686, not_great_at_high_iso-at-sony: 0.0677}
    source: compiled
    evidence: [camera-shop-0-000010#9, camera-shop-0-000052#13, camera-shop-0-000197#4]
  - rule: IF customer sony, topic sony THEN say not_really_no-at-sony
    support: 18
    probability: 0.1157
    alternatives: {no_not_equipped_with_glamour_retouch-at-sony: 0.0569, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0435, not_great_at_high_iso-at-sony: 0.0346, not_available_in_purple-at-sony: 0.0343}
    source: compiled
    evidence: [camera-shop-0-000010#5, camera-shop-0-000106#3, camera-shop-0-000123#14]
  - rule: IF customer modes, topic sony THEN say full_of_preset_modes-at-sony
    support: 42
    probability: 0.1548
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.1304, not_really_no-at-sony: 0.1131, full_of_artistic_modes-at-sony: 0.059, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0384}
    source: compiled
    evidence: [camera-shop-0-000202#12, camera-shop-0-000388#21, camera-shop-0-000491#12]
  - rule: IF customer how_much, topic sony THEN say quite_cheap-at-sony
    support: 54
    probability: 0.3691
    alternatives: {not_really_no-at-sony: 0.1847, light_2-at-sony: 0.1247, light_which_makes_it_good_for_the_outdoors-at-sony: 0.0932, one_is_not_on_the_expensive_side-at-sony: 0.0776}
    source: compiled
    evidence: [camera-shop-0-000022#25, camera-shop-0-000081#5, camera-shop-0-000144#15]
  - rule: IF customer nikon, topic sony THEN say not_really_no-at-sony
    support: 5
    probability: 0.0742
    alternatives: {able_to_do_long_exposures_2-at-sony: 0.045, quite_cheap-at-sony: 0.0339, sony_3-at-sony: 0.0336, available_in_black-at-sony: 0.033}
    source: compiled
    evidence: [camera-shop-0-000495#4, camera-shop-0-000706#5, camera-shop-0-001026#4]
  - rule: IF customer black, topic sony THEN say available_in_black-at-sony
    support: 74
    probability: 0.2659
    alternatives: {should_mention_it_is_available-at-sony: 0.1562, available_fine-at-sony: 0.1214, not_available_in_purple-at-sony: 0.115, not_really_no-at-sony: 0.1108}
    source: compiled
    evidence: [camera-shop-0-000105#16, camera-shop-0-000144#6, camera-shop-0-000271#6]
  - rule: IF customer how_much_2, topic sony THEN say quite_cheap-at-sony
    support: 66
    probability: 0.3694
    alternatives: {not_really_no-at-sony: 0.1782, light_2-at-sony: 0.1283, light_which_makes_it_good_for_the_outdoors-at-sony: 0.096, one_is_not_on_the_expensive_side-at-sony: 0.0772}
    source: compiled
    evidence: [camera-shop-0-000101#9, camera-shop-0-000105#15, camera-shop-0-000142#4]
  - rule: IF customer mirrorless, topic sony THEN say mirrorless_camera-at-sony
    support: 51
    probability: 0.3892
    alternatives: {not_really_no-at-sony: 0.2205, quite_cheap-at-sony: 0.0902, light_2-at-sony: 0.0877, expensive_side-at-sony: 0.082}
    source: compiled
    evidence: [camera-shop-0-000016#14, camera-shop-0-000247#3, camera-shop-0-000320#7]
  - rule: IF customer pricey, topic sony THEN say one_is_not_on_the_expensive_side-at-sony
    support: 47
    probability: 0.1835
    alternatives: {no_it_is_not_on_the_expensive_side-at-sony: 0.1668, not_really_no-at-sony: 0.1622, no_it_is_not-at-sony: 0.1067, expensive_side-at-sony: 0.078}
    source: compiled
    evidence: [camera-shop-0-000101#4, camera-shop-0-000245#8, camera-shop-0-000309#13]
  - rule: IF customer full_frame, topic sony THEN say not_a_full_frame_camera-at-sony
    support: 49
    probability: 0.3185
    alternatives: {not_really_no-at-sony: 0.2714, lot-at-sony: 0.088, fully_manual_if_you_want-at-sony: 0.0831, not_great_at_high_iso-at-sony: 0.08}
    source: compiled
    evidence: [camera-shop-0-000184#10, camera-shop-0-000466#14, camera-shop-0-000541#12]
  - rule: IF customer high_iso, topic sony THEN say not_really_no-at-sony
    support: 26
    probability: 0.3813
    alternatives: {not_great_at_high_iso-at-sony: 0.3414, no_unfortunately_this_one-at-sony: 0.0858, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.1043, expensive_side-at-sony: 0.0872}
    source: compiled
    evidence: [camera-shop-0-000005#8, camera-shop-0-000007#7, camera-shop-0-000053#9]
  - rule: IF customer control_manually_on_the_canon, topic sony THEN say fully_manual_if_you_want-at-sony
    support: 52
    probability: 0.7381
    alternatives: {not_really_no-at-sony: 0.1106, not_a_full_frame_camera-at-sony: 0.0669, which_makes_it_good_or_art_school-at-sony: 0.044, full_of_preset_modes-at-sony: 0.0404}
    source: compiled
    evidence: [camera-shop-0-000598#26, camera-shop-0-000676#6, camera-shop-0-000955#9]
  - rule: IF customer modes_on_the_nikon, topic sony THEN say full_of_preset_modes-at-sony
    support: 56
    probability: 0.4342
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.3737, full_of_artistic_modes-at-sony: 0.1035, not_really_no-at-sony: 0.0543, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.0344}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer come_in_different_colors, topic sony THEN say not_really_no-at-sony
    support: 15
    probability: 0.2582
    alternatives: {no_not_available_in_lots-at-sony: 0.2214, not_available_in_purple-at-sony: 0.1179, available_in_black-at-sony: 0.101, not_available_in_red-at-sony: 0.0976}
    source: compiled
    evidence: [camera-shop-0-000025#3, camera-shop-0-000067#4, camera-shop-0-000098#5]
  - rule: IF customer nikon_a_point_and_shoot, topic sony THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 56
    probability: 0.4556
    alternatives: {not_really_no-at-sony: 0.303, expensive_side-at-sony: 0.1282, one_is_not_on_the_expensive_side-at-sony: 0.0576, ring_you_up_at_the_counter-at-sony: 0.0556}
    source: compiled
    evidence: [camera-shop-0-000101#2, camera-shop-0-000452#2]
  - rule: IF customer modes_on_the_sony, topic sony THEN say full_of_preset_modes-at-sony
    support: 53
    probability: 0.4264
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.366, full_of_artistic_modes-at-sony: 0.1106, not_really_no-at-sony: 0.062, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.035}
    source: compiled
    evidence: [camera-shop-0-000069#4, camera-shop-0-000082#7, camera-shop-0-000137#2]
  - rule: IF customer iso_on_this_canon, topic sony THEN say not_great_at_high_iso-at-sony
    support: 49
    probability: 0.4477
    alternatives: {not_really_no-at-sony: 0.3066, equipped_with_many_autofocus_points-at-sony: 0.0868, quite_cheap-at-sony: 0.0812, no_unfortunately_this_one-at-sony: 0.0778}
    source: compiled
    evidence: [camera-shop-0-000332#5, camera-shop-0-000690#22, camera-shop-0-001791#7]
  - rule: IF customer can_long_exposure_canon, topic sony THEN say able_to_do_long_exposures_2-at-sony
    support: 44
    probability: 0.5912
    alternatives: {which_makes_it_good_or_art_school-at-sony: 0.1371, want_the_canon_it_is_able-at-canon: 0.1096, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.0693, not_really_no-at-sony: 0.0679}
    source: compiled
    evidence: [camera-shop-0-000320#6, camera-shop-0-001378#7, camera-shop-0-001799#4]
  - rule: IF customer one, topic sony THEN say full_of_artistic_modes-at-sony
    support: 32
    probability: 0.3239
    alternatives: {full_of_preset_modes-at-sony: 0.2401, full_of_preset_modes_which_makes-at-sony: 0.189, not_really_no-at-sony: 0.1815, not_great_at_high_iso-at-sony: 0.0594}
    source: compiled
    evidence: [camera-shop-0-000223#12, camera-shop-0-000353#7, camera-shop-0-000490#11]
  - rule: IF customer light, topic sony THEN say light_2-at-sony
    support: 29
    probability: 0.2391
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-sony: 0.182, not_really_no-at-sony: 0.1557, quite_cheap-at-sony: 0.0952, no_it_is_not_quite_heavy-at-sony: 0.0902}
    source: compiled
    evidence: [camera-shop-0-000466#13, camera-shop-0-000963#5, camera-shop-0-001064#7]
  - rule: IF customer can_this_do_bulb, topic sony THEN say not_really_no-at-sony
    support: 15
    probability: 0.3651
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.3019, no_not_equipped_with_glamour_retouch-at-sony: 0.1137, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.1097, full_of_preset_modes-at-sony: 0.1096}
    source: compiled
    evidence: [camera-shop-0-000371#15, camera-shop-0-000412#12, camera-shop-0-000422#13]
  - rule: IF customer iso_on_the_nikon, topic sony THEN say not_great_at_high_iso-at-sony
    support: 40
    probability: 0.3943
    alternatives: {not_really_no-at-sony: 0.3475, light_2-at-sony: 0.0875, no_unfortunately_this_one-at-sony: 0.0856, equipped_with_many_autofocus_points-at-sony: 0.085}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer can_it_do_long_exposure, topic sony THEN say able_to_do_long_exposures_2-at-sony
    support: 41
    probability: 0.611
    alternatives: {which_makes_it_good_or_art_school-at-sony: 0.1412, want_the_canon_it_is_able-at-canon: 0.1149, one_2-at-sony: 0.0665, not_really_no-at-sony: 0.0664}
    source: compiled
    evidence: [camera-shop-0-000002#4, camera-shop-0-000005#3, camera-shop-0-000123#15]
  - rule: IF customer black_2, topic sony THEN say available_in_black-at-sony
    support: 31
    probability: 0.2436
    alternatives: {should_mention_it_is_available-at-sony: 0.1378, not_really_no-at-sony: 0.1213, available_fine-at-sony: 0.1112, not_available_in_purple-at-sony: 0.1094}
    source: compiled
    evidence: [camera-shop-0-000005#11, camera-shop-0-000066#7, camera-shop-0-000081#12]
  - rule: IF customer one_of_those_mirrorless_cameras, topic sony THEN say mirrorless_camera-at-sony
    support: 25
    probability: 0.1736
    alternatives: {not_really_no-at-sony: 0.1337, light_2-at-sony: 0.0505, quite_cheap-at-sony: 0.0471, full_of_preset_modes-at-sony: 0.0468}
    source: compiled
    evidence: [camera-shop-0-000006#10, camera-shop-0-000009#8, camera-shop-0-000101#7]
  - rule: IF customer how_autofocus_on_the_nikon, topic sony THEN say equipped_with_many_autofocus_points-at-sony
    support: 43
    probability: 0.656
    alternatives: {expensive_side-at-sony: 0.0881, not_really_no-at-sony: 0.1139, quite_cheap-at-sony: 0.0716, light_2-at-sony: 0.0704}
    source: compiled
    evidence: [camera-shop-0-000630#4, camera-shop-0-001042#7]
  - rule: IF customer tell_about, topic sony THEN say sony_3-at-sony
    support: 25
    probability: 0.329
    alternatives: {one_of_our_most_popular_models-at-sony: 0.2937, nikon_4-at-sony: 0.2727, lot-at-sony: 0.0714, not_really_no-at-sony: 0.0331}
    source: compiled
    evidence: [camera-shop-0-000387#6, camera-shop-0-000520#2, camera-shop-0-000595#11]
  - rule: IF customer what_colors_come, topic sony THEN say not_really_no-at-sony
    support: 17
    probability: 0.1942
    alternatives: {no_not_available_in_lots-at-sony: 0.1184, not_available_in_purple-at-sony: 0.073, not_available_in_red-at-sony: 0.0628, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0616}
    source: compiled
    evidence: [camera-shop-0-000048#6, camera-shop-0-000088#15, camera-shop-0-000105#14]
  - rule: IF customer alpha, topic sony THEN say full_of_artistic_modes-at-sony
    support: 29
    probability: 0.4161
    alternatives: {full_of_preset_modes-at-sony: 0.2545, full_of_preset_modes_which_makes-at-sony: 0.1981, not_really_no-at-sony: 0.084, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.0472}
    source: compiled
    evidence: [camera-shop-0-000016#9, camera-shop-0-000086#14, camera-shop-0-000164#7]
  - rule: IF customer one_that_is_more_available, topic sony THEN say canon_fully_manual_if_you_want-at-canon
    support: 6
    probability: 0.2949
    alternatives: {available-at-sony: 0.1794, want_the_canon-at-canon: 0.1511, nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.1344, not_really_no-at-sony: 0.2402}
    source: compiled
    evidence: [camera-shop-0-000025#4, camera-shop-0-000288#13, camera-shop-0-000332#7]
  - rule: IF customer nikon_retouching, topic sony THEN say no_not_equipped_with_glamour_retouch-at-sony
    support: 34
    probability: 0.5381
    alternatives: {not_really_no-at-sony: 0.2829, nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.064, anything_else-at-sony: 0.059, not_great_at_high_iso-at-sony: 0.0559}
    source: compiled
    evidence: [camera-shop-0-000556#17, camera-shop-0-000951#12]
  - rule: IF customer full_frame_canon, topic sony THEN say not_a_full_frame_camera-at-sony
    support: 31
    probability: 0.5253
    alternatives: {not_really_no-at-sony: 0.2035, lot-at-sony: 0.1243, now-at-sony: 0.0743, fully_manual_if_you_want-at-sony: 0.0725}
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer tell_me_about_2, topic sony THEN say sony_3-at-sony
    support: 29
    probability: 0.3316
    alternatives: {one_of_our_most_popular_models-at-sony: 0.2959, nikon_4-at-sony: 0.2748, lot-at-sony: 0.0712, not_really_no-at-sony: 0.0265}
    source: compiled
    evidence: [camera-shop-0-000067#3, camera-shop-0-000229#4, camera-shop-0-000291#3]
  - rule: IF customer canon, topic sony THEN say full_of_artistic_modes-at-sony
    support: 30
    probability: 0.4235
    alternatives: {full_of_preset_modes-at-sony: 0.2134, full_of_preset_modes_which_makes-at-sony: 0.1607, not_really_no-at-sony: 0.1535, no_not_equipped_with_glamour_retouch-at-sony: 0.049}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer something_dslr_instead, topic sony THEN say canon_fully_manual_if_you_want-at-canon
    support: 4
    probability: 0.2733
    alternatives: {want_the_canon-at-canon: 0.1637, no_it_is_not_a_dslr-at-sony: 0.1448, nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.1198, not_really_no-at-sony: 0.2699}
    source: compiled
    evidence: [camera-shop-0-000213#8, camera-shop-0-000809#12, camera-shop-0-001370#8]
  - rule: IF customer nikon_2, topic sony THEN say quite_cheap-at-sony
    support: 27
    probability: 0.4931
    alternatives: {light_2-at-sony: 0.1575, not_really_no-at-sony: 0.1489, light_which_makes_it_good_for_the_outdoors-at-sony: 0.1167, one_is_not_on_the_expensive_side-at-sony: 0.0838}
    source: compiled
    evidence: [camera-shop-0-000194#19, camera-shop-0-001462#1]
  - rule: IF customer black_camera, topic sony THEN say available_in_black-at-sony
    support: 21
    probability: 0.1859
    alternatives: {not_really_no-at-sony: 0.1465, not_available_in_red-at-sony: 0.1174, not_available_in_purple-at-sony: 0.1093, should_mention_it_is_available-at-sony: 0.1039}
    source: compiled
    evidence: [camera-shop-0-000194#13, camera-shop-0-000257#12, camera-shop-0-000428#6]
  - rule: IF customer how_much_3, topic sony THEN say quite_cheap-at-sony
    support: 33
    probability: 0.5236
    alternatives: {light_2-at-sony: 0.1444, one_is_not_on_the_expensive_side-at-sony: 0.0914, not_really_no-at-sony: 0.1341, light_which_makes_it_good_for_the_outdoors-at-sony: 0.1065}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_easy_to_just_point, topic sony THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 26
    probability: 0.3348
    alternatives: {not_really_no-at-sony: 0.3172, expensive_side-at-sony: 0.1179, full_of_preset_modes-at-sony: 0.0781, light_2-at-sony: 0.0716}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer sony_2, topic sony THEN say light_2-at-sony
    support: 24
    probability: 0.3121
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-sony: 0.2379, not_really_no-at-sony: 0.1179, no_it_is_not_quite_heavy-at-sony: 0.1059, quite_cheap-at-sony: 0.098}
    source: compiled
    evidence: [camera-shop-0-000000#7, camera-shop-0-000054#4, camera-shop-0-000081#7]
  - rule: IF customer bulb_mode, topic sony THEN say not_really_no-at-sony
    support: 11
    probability: 0.2433
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1556, full_of_preset_modes-at-sony: 0.0893, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0738, not_great_at_high_iso-at-sony: 0.0723}
    source: compiled
    evidence: [camera-shop-0-000105#10, camera-shop-0-000223#6, camera-shop-0-000309#14]
  - rule: IF customer one_that_is_more_available_2, topic sony THEN say canon_fully_manual_if_you_want-at-canon
    support: 5
    probability: 0.3331
    alternatives: {nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.1401, available-at-sony: 0.1286, want_the_canon_it_is_able-at-canon: 0.1277, not_really_no-at-sony: 0.2704}
    source: compiled
    evidence: [camera-shop-0-000007#17, camera-shop-0-000049#15, camera-shop-0-000067#8]
  - rule: IF customer how_autofocus_sony, topic sony THEN say equipped_with_many_autofocus_points-at-sony
    support: 28
    probability: 0.6679
    alternatives: {not_really_no-at-sony: 0.1032, expensive_side-at-sony: 0.0864, quite_cheap-at-sony: 0.0721, light_2-at-sony: 0.0704}
    source: compiled
    evidence: [camera-shop-0-000040#7, camera-shop-0-000108#10, camera-shop-0-000144#3]
  - rule: IF customer camera_mirrorless, topic sony THEN say not_really_no-at-sony
    support: 5
    probability: 0.1004
    alternatives: {mirrorless_camera-at-sony: 0.0698, one_2-at-sony: 0.0324, not_great_at_high_iso-at-sony: 0.0317, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0304}
    source: compiled
    evidence: [camera-shop-0-000511#33, camera-shop-0-001087#7, camera-shop-0-001519#4]
  - rule: IF customer thank_2, topic sony THEN say thanks_2-at-canon
    support: 5
    probability: 0.2716
    alternatives: {thanks_2-at-nikon: 0.2716, thanks_2-at-sony: 0.2716, can_i_help-at-middle: 0.1086, sony_3-at-sony: 0.0765}
    source: compiled
    evidence: [camera-shop-0-001456#4]
  - rule: IF customer much, topic sony THEN say take_your_fine-at-sony
    support: 3
    probability: 0.2708
    alternatives: {thanks_3-at-sony: 0.2323, dslr_2-at-sony: 0.2242, coming-at-sony: 0.1327, anything_else-at-sony: 0.14}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000160#12, camera-shop-0-000166#12]
  - rule: IF customer bulb_exposures, topic sony THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 19
    probability: 0.3354
    alternatives: {not_really_no-at-sony: 0.3217, no_not_equipped_with_glamour_retouch-at-sony: 0.1263, able_to_do_long_exposures_2-at-sony: 0.1155, full_of_preset_modes-at-sony: 0.101}
    source: compiled
    evidence: [camera-shop-0-000244#9, camera-shop-0-000245#5, camera-shop-0-000320#8]
  - rule: IF customer canon_weigh_a_lot, topic sony THEN say no_unfortunately_this_one_quite_heavy-at-sony
    support: 18
    probability: 0.2057
    alternatives: {not_really_no-at-sony: 0.1888, no_it_is_not_quite_heavy-at-sony: 0.1763, light_2-at-sony: 0.1747, light_which_makes_it_good_for_the_outdoors-at-sony: 0.14}
    source: compiled
    evidence: [camera-shop-0-000641#8]
  - rule: IF customer one_do_long_exposure, topic sony THEN say able_to_do_long_exposures_2-at-sony
    support: 22
    probability: 0.6106
    alternatives: {which_makes_it_good_or_art_school-at-sony: 0.1415, want_the_canon_it_is_able-at-canon: 0.1141, not_really_no-at-sony: 0.069, one_2-at-sony: 0.0648}
    source: compiled
    evidence: [camera-shop-0-000026#4, camera-shop-0-000062#20, camera-shop-0-000113#6]
  - rule: IF customer dslr, topic sony THEN say not_really_no-at-sony
    support: 7
    probability: 0.3443
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.2787, no_unfortunately_this_one-at-sony: 0.1122, not_great_at_high_iso-at-sony: 0.1022, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.1188}
    source: compiled
    evidence: [camera-shop-0-000101#5, camera-shop-0-000247#10, camera-shop-0-000440#5]
  - rule: IF customer nikon_light, topic sony THEN say light_2-at-sony
    support: 19
    probability: 0.3162
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-sony: 0.2402, no_it_is_not_quite_heavy-at-sony: 0.1125, not_really_no-at-sony: 0.1018, quite_cheap-at-sony: 0.0965}
    source: compiled
    evidence: [camera-shop-0-000117#5, camera-shop-0-000147#9, camera-shop-0-000233#8]
  - rule: IF customer can_long_exposure_2, topic sony THEN say able_to_do_long_exposures_2-at-sony
    support: 19
    probability: 0.5417
    alternatives: {which_makes_it_good_or_art_school-at-sony: 0.1296, not_really_no-at-sony: 0.1291, want_the_canon_it_is_able-at-canon: 0.0991, one_2-at-sony: 0.0736}
    source: compiled
    evidence: [camera-shop-0-000059#7, camera-shop-0-000201#9, camera-shop-0-000382#7]
  - rule: IF customer come_in_silver, topic sony THEN say available_in_silver-at-sony
    support: 19
    probability: 0.4721
    alternatives: {not_really_no-at-sony: 0.1585, one_2-at-sony: 0.1074, no_it_is_not_available_in_pink-at-sony: 0.1069, available_in_white-at-sony: 0.0873}
    source: compiled
    evidence: [camera-shop-0-000229#16, camera-shop-0-000498#6, camera-shop-0-000582#10]
  - rule: IF customer eos_do_beauty_retouching, topic sony THEN say no_not_equipped_with_glamour_retouch-at-sony
    support: 16
    probability: 0.396
    alternatives: {not_really_no-at-sony: 0.3288, full_of_preset_modes-at-sony: 0.1057, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0871, full_of_preset_modes_which_makes-at-sony: 0.0824}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer version, topic sony THEN say anything_else-at-sony
    support: 4
    probability: 0.4374
    alternatives: {not_really_no-at-sony: 0.1906, what_kind_of_photos-at-sony: 0.1626, what-at-sony: 0.1119, available_in_silver-at-sony: 0.0975}
    source: compiled
    evidence: [camera-shop-0-000133#13, camera-shop-0-001252#20, camera-shop-0-001348#22]
  - rule: IF customer canon_eos_have_preset_modes, topic sony THEN say full_of_preset_modes-at-sony
    support: 17
    probability: 0.3873
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.3309, not_really_no-at-sony: 0.1204, full_of_artistic_modes-at-sony: 0.111, one_2-at-sony: 0.0471}
    source: compiled
    evidence: [camera-shop-0-000584#2, camera-shop-0-000730#3]
  - rule: IF customer canon_a_dslr, topic sony THEN say no_it_is_not_a_dslr-at-sony
    support: 22
    probability: 0.405
    alternatives: {not_really_no-at-sony: 0.2838, no_unfortunately_this_one-at-sony: 0.1278, now-at-sony: 0.0957, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0877}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer weigh_a_lot, topic sony THEN say not_really_no-at-sony
    support: 9
    probability: 0.1877
    alternatives: {no_unfortunately_this_one_quite_heavy-at-sony: 0.0892, light_2-at-sony: 0.078, no_it_is_not_quite_heavy-at-sony: 0.0766, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.065}
    source: compiled
    evidence: [camera-shop-0-000282#4, camera-shop-0-000388#11, camera-shop-0-000394#4]
  - rule: IF customer how_many_points, topic sony THEN say equipped_with_many_autofocus_points-at-sony
    support: 16
    probability: 0.5649
    alternatives: {not_really_no-at-sony: 0.1671, not_great_at_high_iso-at-sony: 0.0928, expensive_side-at-sony: 0.092, quite_cheap-at-sony: 0.0832}
    source: compiled
    evidence: [camera-shop-0-000287#13, camera-shop-0-000371#18, camera-shop-0-000408#27]
  - rule: IF customer sony_full_manual_control, topic sony THEN say fully_manual_if_you_want-at-sony
    support: 23
    probability: 0.76
    alternatives: {not_really_no-at-sony: 0.0961, not_a_full_frame_camera-at-sony: 0.064, which_makes_it_good_or_art_school-at-sony: 0.0411, what-at-sony: 0.0388}
    source: compiled
    evidence: [camera-shop-0-000051#5, camera-shop-0-000052#20, camera-shop-0-000460#3]
  - rule: IF customer much_2, topic sony THEN say anything_else-at-sony
    support: 7
    probability: 0.5164
    alternatives: {what_kind_of_photos-at-sony: 0.1829, what-at-sony: 0.1597, quite_cheap-at-sony: 0.0946, not_really_no-at-sony: 0.0393}
    source: compiled
    evidence: [camera-shop-0-000742#20, camera-shop-0-000750#19, camera-shop-0-000911#12]
  - rule: IF customer come_in_different_colors_2, topic sony THEN say not_really_no-at-sony
    support: 8
    probability: 0.1483
    alternatives: {no_not_available_in_lots-at-sony: 0.0916, not_available_in_purple-at-sony: 0.0595, available_in_black-at-sony: 0.0558, not_available_in_red-at-sony: 0.0505}
    source: compiled
    evidence: [camera-shop-0-000587#11, camera-shop-0-001123#6, camera-shop-0-001206#19]
  - rule: IF customer thank_3, topic sony THEN say take_your_fine-at-sony
    support: 2
    probability: 0.2667
    alternatives: {dslr_2-at-sony: 0.2261, thanks_3-at-sony: 0.2257, coming-at-sony: 0.1298, anything_else-at-sony: 0.1517}
    source: compiled
    evidence: [camera-shop-0-000031#12, camera-shop-0-000057#10, camera-shop-0-000119#13]
  - rule: IF customer coming_before_a_camera, topic sony THEN say anything_else-at-sony
    support: 2
    probability: 0.1619
    alternatives: {not_really_no-at-sony: 0.0981, sony_3-at-sony: 0.0839, one_of_our_most_popular_models-at-sony: 0.0775, nikon_4-at-sony: 0.0703}
    source: compiled
    evidence: [camera-shop-0-001201#4, camera-shop-0-001322#4, camera-shop-0-001547#23]
  - rule: IF customer what_but_nikon, topic sony THEN say sony_3-at-sony
    support: 2
    probability: 0.2815
    alternatives: {one_of_our_most_popular_models-at-sony: 0.2536, nikon_4-at-sony: 0.2344, anything_else-at-sony: 0.1189, not_really_no-at-sony: 0.1117}
    source: compiled
    evidence: [camera-shop-0-000052#1, camera-shop-0-000106#1, camera-shop-0-000194#23]
  - rule: IF customer come_in_red, topic sony THEN say not_really_no-at-sony
    support: 5
    probability: 0.2132
    alternatives: {not_available_in_red-at-sony: 0.2062, available_in_black-at-sony: 0.1353, not_available_in_purple-at-sony: 0.1278, available_fine-at-sony: 0.0836}
    source: compiled
    evidence: [camera-shop-0-000182#16, camera-shop-0-000951#13, camera-shop-0-001245#7]
  - rule: IF customer sony_mirrorless, topic sony THEN say mirrorless_camera-at-sony
    support: 20
    probability: 0.5734
    alternatives: {not_really_no-at-sony: 0.1734, one_is_not_on_the_expensive_side-at-sony: 0.0877, quite_cheap-at-sony: 0.0846, light_2-at-sony: 0.0809}
    source: compiled
    evidence: [camera-shop-0-000044#6, camera-shop-0-000190#12, camera-shop-0-000221#17]
  - rule: IF customer sony_come_in_pink, topic sony THEN say no_it_is_not_available_in_pink-at-sony
    support: 15
    probability: 0.4241
    alternatives: {not_really_no-at-sony: 0.2165, not_available_in_purple-at-sony: 0.134, available_in_silver-at-sony: 0.1274, available_in_black-at-sony: 0.098}
    source: compiled
    evidence: [camera-shop-0-000128#3, camera-shop-0-000195#3, camera-shop-0-000390#4]
  - rule: IF customer nikon_come_colors, topic sony THEN say no_not_available_in_lots-at-sony
    support: 17
    probability: 0.3378
    alternatives: {not_really_no-at-sony: 0.2266, not_available_in_purple-at-sony: 0.1365, no_know_available-at-sony: 0.1265, available_in_black-at-sony: 0.1233}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer art_filters_on_that_one, topic sony THEN say full_of_artistic_modes-at-sony
    support: 14
    probability: 0.3119
    alternatives: {not_really_no-at-sony: 0.1934, full_of_preset_modes-at-sony: 0.1815, full_of_preset_modes_which_makes-at-sony: 0.1382, not_great_at_high_iso-at-sony: 0.0618}
    source: compiled
    evidence: [camera-shop-0-000986#5, camera-shop-0-001252#13]
  - rule: IF customer come_in_silver_2, topic sony THEN say available_in_silver-at-sony
    support: 7
    probability: 0.3059
    alternatives: {not_really_no-at-sony: 0.1325, no_it_is_not_available_in_pink-at-sony: 0.0957, full_of_preset_modes-at-sony: 0.0895, one_2-at-sony: 0.081}
    source: compiled
    evidence: [camera-shop-0-000285#15, camera-shop-0-000403#10]
  - rule: IF customer coolpix_a_dslr, topic sony THEN say not_really_no-at-sony
    support: 4
    probability: 0.3467
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.323, no_unfortunately_this_one-at-sony: 0.1264, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.1065, one_is_not_on_the_expensive_side-at-sony: 0.0974}
    source: compiled
    evidence: [camera-shop-0-001586#21]
  - rule: IF customer can_i_get_this_nikon_in_black, topic sony THEN say available_in_black-at-sony
    support: 11
    probability: 0.261
    alternatives: {should_mention_it_is_available-at-sony: 0.1585, available_fine-at-sony: 0.1199, not_available_in_purple-at-sony: 0.1168, not_really_no-at-sony: 0.1096}
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want, topic sony THEN say canon_fully_manual_if_you_want-at-canon
    support: 16
    probability: 0.7311
    alternatives: {fully_manual_if_you_want-at-sony: 0.1179, nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.0598, want_the_canon_it_is_able-at-canon: 0.0567, available-at-sony: 0.0345}
    source: compiled
    evidence: [camera-shop-0-000238#20, camera-shop-0-000506#14, camera-shop-0-000728#13]
  - rule: IF customer able_to_do_long_exposures, topic sony THEN say able_to_do_long_exposures_2-at-sony
    support: 6
    probability: 0.4755
    alternatives: {want_the_canon_it_is_able-at-canon: 0.2456, not_really_no-at-sony: 0.1089, which_makes_it_good_or_art_school-at-sony: 0.1061, one_2-at-sony: 0.064}
    source: compiled
    evidence: [camera-shop-0-000187#13, camera-shop-0-000311#7, camera-shop-0-000519#18]
  - rule: IF customer camera_come_in_silver, topic sony THEN say available_in_silver-at-sony
    support: 12
    probability: 0.5334
    alternatives: {not_really_no-at-sony: 0.1368, no_it_is_not_available_in_pink-at-sony: 0.1184, one_2-at-sony: 0.1139, available_in_white-at-sony: 0.0939}
    source: compiled
    evidence: [camera-shop-0-001000#4, camera-shop-0-001120#13]
  - rule: IF customer white_version, topic sony THEN say available_in_white-at-sony
    support: 8
    probability: 0.2585
    alternatives: {not_really_no-at-sony: 0.2104, one_2-at-sony: 0.1611, not_available_in_purple-at-sony: 0.0754, available_fine-at-sony: 0.0742}
    source: compiled
    evidence: [camera-shop-0-000362#14, camera-shop-0-000490#5, camera-shop-0-001206#16]
  - rule: IF customer one_that_is_more_quite, topic sony THEN say canon_fully_manual_if_you_want-at-canon
    support: 3
    probability: 0.3946
    alternatives: {nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.1567, want_the_canon_it_is_able-at-canon: 0.142, not_really_no-at-sony: 0.1791, mirrorless_camera-at-sony: 0.105}
    source: compiled
    evidence: [camera-shop-0-000094#8, camera-shop-0-000184#8, camera-shop-0-000213#13]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic sony THEN say mirrorless_camera-at-sony
    support: 7
    probability: 0.2284
    alternatives: {not_really_no-at-sony: 0.1571, quite_cheap-at-sony: 0.0946, light_2-at-sony: 0.07, expensive_side-at-sony: 0.0587}
    source: compiled
    evidence: [camera-shop-0-000432#4]
  - rule: IF customer points, topic sony THEN say can_i_help-at-middle
    support: 7
    probability: 0.5954
    alternatives: {thanks_2-at-sony: 0.1701, able_to_do_long_exposures_2-at-sony: 0.0974, equipped_with_many_autofocus_points-at-sony: 0.0819, available_in_white-at-sony: 0.0551}
    source: compiled
    evidence: [camera-shop-0-000940#10]
  - rule: IF customer white_sony, topic sony THEN say available_in_white-at-sony
    support: 10
    probability: 0.4185
    alternatives: {one_2-at-sony: 0.2319, not_really_no-at-sony: 0.149, available_fine-at-sony: 0.0972, available_in_silver-at-sony: 0.0863}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000082#6, camera-shop-0-000088#8]
  - rule: IF customer can_i_control_everything_manually_coolpix, topic sony THEN say fully_manual_if_you_want-at-sony
    support: 9
    probability: 0.5996
    alternatives: {not_really_no-at-sony: 0.1823, able_to_do_long_exposures_2-at-sony: 0.0776, not_a_full_frame_camera-at-sony: 0.0771, not_great_at_high_iso-at-sony: 0.0634}
    source: compiled
    evidence: [camera-shop-0-000464#3, camera-shop-0-000504#5, camera-shop-0-000539#7]
  - rule: IF customer can_could_tell_me_about, topic sony THEN say sony_3-at-sony
    support: 10
    probability: 0.3259
    alternatives: {one_of_our_most_popular_models-at-sony: 0.2905, nikon_4-at-sony: 0.27, lot-at-sony: 0.0695, anything_else-at-sony: 0.0339}
    source: compiled
    evidence: [camera-shop-0-000899#3, camera-shop-0-001023#7, camera-shop-0-001102#12]
  - rule: IF customer something_equipped_with_many_autofocus_points, topic sony THEN say equipped_with_many_autofocus_points_sony-at-sony
    support: 5
    probability: 0.4156
    alternatives: {want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon: 0.2494, equipped_with_many_autofocus_points_sony-at-nikon: 0.1663, equipped_with_many_autofocus_points-at-sony: 0.0891, nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.0797}
    source: compiled
    evidence: [camera-shop-0-000510#6, camera-shop-0-001999#12]
  - rule: IF customer something_fully_manual_if_you_want_instead, topic sony THEN say canon_fully_manual_if_you_want-at-canon
    support: 8
    probability: 0.6727
    alternatives: {fully_manual_if_you_want-at-sony: 0.1728, nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.0579, want_the_canon_it_is_able-at-canon: 0.0552, not_really_no-at-sony: 0.0414}
    source: compiled
    evidence: [camera-shop-0-000240#8, camera-shop-0-000546#12, camera-shop-0-001350#15]
  - rule: IF customer most_thank_exposure, topic sony THEN say nikon_the_sony-at-counter
    support: 2
    probability: 0.0447
    alternatives: {nikon_4-at-sony: 0.0417, light_2-at-sony: 0.0395, what_kind_of_photos-at-sony: 0.0372, mirrorless_camera-at-sony: 0.0353}
    source: compiled
    evidence: [camera-shop-0-000612#5]
  - rule: IF customer point_and_shoot_sony, topic sony THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 11
    probability: 0.3926
    alternatives: {not_really_no-at-sony: 0.3433, expensive_side-at-sony: 0.1264, not_great_at_high_iso-at-sony: 0.0693, one_is_not_on_the_expensive_side-at-sony: 0.0684}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000605#10, camera-shop-0-000866#7]
  - rule: IF customer purple, topic sony THEN say not_available_in_purple-at-sony
    support: 9
    probability: 0.2071
    alternatives: {not_really_no-at-sony: 0.1734, available_in_black-at-sony: 0.1355, not_available_in_red-at-sony: 0.1193, available_fine-at-sony: 0.082}
    source: compiled
    evidence: [camera-shop-0-000007#41, camera-shop-0-000026#13, camera-shop-0-000112#3]
  - rule: IF customer one_that_is_more_equipped, topic sony THEN say no_not_equipped_with_glamour_retouch-at-sony
    support: 2
    probability: 0.2667
    alternatives: {not_really_no-at-sony: 0.2052, nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.1906, want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon: 0.1167, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1165}
    source: compiled
    evidence: [camera-shop-0-000184#13, camera-shop-0-000213#7, camera-shop-0-000424#6]
  - rule: IF customer something_full_of_preset_modes_instead, topic sony THEN say sony_is_the_one_that_is_full_modes-at-sony
    support: 4
    probability: 0.3296
    alternatives: {one_that_is_full_of_preset_modes-at-nikon: 0.2472, one_that_is_full_of_preset_modes-at-sony: 0.1648, full_of_preset_modes-at-sony: 0.1385, full_of_preset_modes_which_makes-at-sony: 0.12}
    source: compiled
    evidence: [camera-shop-0-000229#15, camera-shop-0-000439#3, camera-shop-0-000775#4]
  - rule: IF customer something_great_at_high_iso_instead, topic sony THEN say not_great_at_high_iso-at-sony
    support: 3
    probability: 0.3645
    alternatives: {canon_is_the_one_that_is_great_at_high_iso-at-canon: 0.2686, not_really_no-at-sony: 0.2419, equipped_with_many_autofocus_points-at-sony: 0.0627, no_unfortunately_this_one-at-sony: 0.0624}
    source: compiled
    evidence: [camera-shop-0-000519#21, camera-shop-0-000961#9, camera-shop-0-001332#11]
  - rule: IF customer nikon_have_artistic_modes, topic sony THEN say full_of_artistic_modes-at-sony
    support: 7
    probability: 0.407
    alternatives: {full_of_preset_modes-at-sony: 0.2043, not_really_no-at-sony: 0.1685, full_of_preset_modes_which_makes-at-sony: 0.1533, fully_manual_if_you_want-at-sony: 0.0668}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer nikon_3, topic sony THEN say one_is_not_on_the_expensive_side-at-sony
    support: 5
    probability: 0.1609
    alternatives: {not_really_no-at-sony: 0.1503, no_it_is_not_on_the_expensive_side-at-sony: 0.1458, no_it_is_not-at-sony: 0.0953, mirrorless_camera-at-sony: 0.0935}
    source: compiled
    evidence: [camera-shop-0-000040#4, camera-shop-0-000257#14, camera-shop-0-000440#3]
  - rule: IF customer one_expensive_side, topic sony THEN say one_is_not_on_the_expensive_side-at-sony
    support: 5
    probability: 0.2116
    alternatives: {no_it_is_not_on_the_expensive_side-at-sony: 0.1918, not_really_no-at-sony: 0.174, no_it_is_not-at-sony: 0.1219, expensive_side-at-sony: 0.0868}
    source: compiled
    evidence: [camera-shop-0-000001#7]
  - rule: IF customer nikon_mirrorless, topic sony THEN say mirrorless_camera-at-sony
    support: 9
    probability: 0.2953
    alternatives: {not_really_no-at-sony: 0.183, light_2-at-sony: 0.0693, one_is_not_on_the_expensive_side-at-sony: 0.0677, quite_cheap-at-sony: 0.0663}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer camera_heavy, topic sony THEN say not_really_no-at-sony
    support: 3
    probability: 0.1535
    alternatives: {light_2-at-sony: 0.1036, no_unfortunately_this_one_quite_heavy-at-sony: 0.088, no_it_is_not_quite_heavy-at-sony: 0.0857, light_which_makes_it_good_for_the_outdoors-at-sony: 0.0819}
    source: compiled
    evidence: [camera-shop-0-000388#13, camera-shop-0-000868#12, camera-shop-0-000928#10]
  - rule: IF customer heavy, topic sony THEN say no_unfortunately_this_one_quite_heavy-at-sony
    support: 8
    probability: 0.2165
    alternatives: {not_really_no-at-sony: 0.2157, no_it_is_not_quite_heavy-at-sony: 0.1696, light_2-at-sony: 0.1516, light_which_makes_it_good_for_the_outdoors-at-sony: 0.1231}
    source: compiled
    evidence: [camera-shop-0-001819#8, camera-shop-0-001853#14]
  - rule: IF customer how_heavy_is_the_canon, topic sony THEN say light_2-at-sony
    support: 6
    probability: 0.2347
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-sony: 0.1785, not_really_no-at-sony: 0.1587, quite_cheap-at-sony: 0.0942, no_it_is_not_quite_heavy-at-sony: 0.0899}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer canon_have_bulb, topic sony THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 9
    probability: 0.4476
    alternatives: {not_really_no-at-sony: 0.203, able_to_do_long_exposures_2-at-sony: 0.1343, full_of_preset_modes-at-sony: 0.1194, full_of_preset_modes_which_makes-at-sony: 0.0957}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer thank_i_ll_buy, topic sony THEN say ring_you_up_at_the_counter-at-sony
    support: 4
    probability: 0.2363
    alternatives: {excellent_choice_let_s_go-at-sony: 0.2311, sony_3-at-sony: 0.1911, one_of_our_most_popular_models-at-sony: 0.1748, not_really_no-at-sony: 0.1667}
    source: compiled
    evidence: [camera-shop-0-000093#13, camera-shop-0-000107#12, camera-shop-0-000239#4]
  - rule: IF customer nikon_bulb, topic sony THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 7
    probability: 0.3448
    alternatives: {not_really_no-at-sony: 0.2577, full_of_preset_modes-at-sony: 0.1421, able_to_do_long_exposures_2-at-sony: 0.1419, full_of_preset_modes_which_makes-at-sony: 0.1136}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer come, topic sony THEN say available_in_silver-at-sony
    support: 3
    probability: 0.2432
    alternatives: {sony_3-at-sony: 0.1302, one_of_our_most_popular_models-at-sony: 0.1181, nikon_4-at-sony: 0.1086, not_really_no-at-sony: 0.0883}
    source: compiled
    evidence: [camera-shop-0-000466#16, camera-shop-0-001261#9]
  - rule: IF customer thank_which, topic sony THEN say thanks_2-at-canon
    support: 6
    probability: 0.4516
    alternatives: {thanks_2-at-sony: 0.3011, what-at-sony: 0.1143, take_your_fine-at-sony: 0.0731, dslr_2-at-sony: 0.0599}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer one_that_is_more_full_modes, topic sony THEN say sony_is_the_one_that_is_full_modes-at-sony
    support: 6
    probability: 0.7648
    alternatives: {full_of_preset_modes-at-sony: 0.0713, full_of_preset_modes_which_makes-at-sony: 0.0599, canon_fully_manual_if_you_want-at-canon: 0.0534, full_of_artistic_modes-at-sony: 0.0506}
    source: compiled
    evidence: [camera-shop-0-000194#12, camera-shop-0-000448#10, camera-shop-0-000581#18]
  - rule: IF customer camera_expensive, topic sony THEN say not_really_no-at-sony
    support: 2
    probability: 0.2229
    alternatives: {one_is_not_on_the_expensive_side-at-sony: 0.2133, no_it_is_not_on_the_expensive_side-at-sony: 0.1908, no_it_is_not-at-sony: 0.1223, expensive_side-at-sony: 0.097}
    source: compiled
    evidence: [camera-shop-0-000500#6, camera-shop-0-000723#9, camera-shop-0-001368#9]
  - rule: IF customer sony_have_a_full_frame_sensor, topic sony THEN say not_a_full_frame_camera-at-sony
    support: 7
    probability: 0.3959
    alternatives: {not_really_no-at-sony: 0.3156, lot-at-sony: 0.1079, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.097, not_great_at_high_iso-at-sony: 0.082}
    source: compiled
    evidence: [camera-shop-0-000428#5, camera-shop-0-000546#3, camera-shop-0-000712#11]
  - rule: IF customer eos_cheap, topic sony THEN say quite_cheap-at-sony
    support: 5
    probability: 0.5186
    alternatives: {light_2-at-sony: 0.1459, one_is_not_on_the_expensive_side-at-sony: 0.0897, not_really_no-at-sony: 0.1381, light_which_makes_it_good_for_the_outdoors-at-sony: 0.1077}
    source: compiled
    evidence: [camera-shop-0-000025#11, camera-shop-0-000429#4, camera-shop-0-000682#8]
  - rule: IF customer can_it_do_bulb_exposures, topic sony THEN say not_really_no-at-sony
    support: 3
    probability: 0.3541
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.2444, no_not_equipped_with_glamour_retouch-at-sony: 0.1058, not_great_at_high_iso-at-sony: 0.1028, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.11}
    source: compiled
    evidence: [camera-shop-0-000016#24, camera-shop-0-000359#7, camera-shop-0-000698#4]
  - rule: IF customer white_version_of_the_eos, topic sony THEN say available_in_white-at-sony
    support: 4
    probability: 0.1687
    alternatives: {not_really_no-at-sony: 0.1427, one_2-at-sony: 0.1069, full_of_preset_modes-at-sony: 0.0559, not_available_in_purple-at-sony: 0.0513}
    source: compiled
    evidence: [camera-shop-0-000440#8, camera-shop-0-001073#2, camera-shop-0-001523#5]
  - rule: IF customer nikon_coolpix_come_in_pink, topic sony THEN say no_it_is_not_available_in_pink-at-sony
    support: 8
    probability: 0.4586
    alternatives: {not_really_no-at-sony: 0.2131, available_in_silver-at-sony: 0.1358, not_available_in_purple-at-sony: 0.0995, available_in_white-at-sony: 0.093}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer sony_heavy, topic sony THEN say not_really_no-at-sony
    support: 3
    probability: 0.1862
    alternatives: {no_unfortunately_this_one_quite_heavy-at-sony: 0.0866, not_great_at_high_iso-at-sony: 0.074, no_it_is_not_quite_heavy-at-sony: 0.0687, light_2-at-sony: 0.0674}
    source: compiled
    evidence: [camera-shop-0-000004#7, camera-shop-0-000007#6, camera-shop-0-000105#4]
  - rule: IF customer you, topic sony THEN say anything_else-at-nikon
    support: 2
    probability: 0.3755
    alternatives: {thanks_2-at-nikon: 0.3755, what_kind_of_photos-at-sony: 0.1397, what-at-sony: 0.0936, now-at-sony: 0.0157}
    source: compiled
    evidence: [camera-shop-0-000508#1, camera-shop-0-001118#8, camera-shop-0-001132#8]
  - rule: IF customer canon_eos_pricey, topic sony THEN say one_is_not_on_the_expensive_side-at-sony
    support: 6
    probability: 0.2549
    alternatives: {no_it_is_not_on_the_expensive_side-at-sony: 0.2318, not_really_no-at-sony: 0.1816, no_it_is_not-at-sony: 0.1486, expensive_side-at-sony: 0.0992}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000105#21, camera-shop-0-000750#5]
  - rule: IF customer something_equipped_with_glamour_retouch_effects, topic sony THEN say no_not_equipped_with_glamour_retouch-at-sony
    support: 2
    probability: 0.4346
    alternatives: {nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.2721, not_really_no-at-sony: 0.2091, canon_fully_manual_if_you_want-at-canon: 0.0428, not_great_at_high_iso-at-sony: 0.0414}
    source: compiled
    evidence: [camera-shop-0-000258#21, camera-shop-0-001556#10, camera-shop-0-001822#9]
  - rule: IF customer something_quite_cheap_instead, topic sony THEN say want_quite_cheap-at-nikon
    support: 3
    probability: 0.4727
    alternatives: {want_quite_cheap-at-sony: 0.3151, quite_cheap-at-sony: 0.1273, canon_fully_manual_if_you_want-at-canon: 0.0427, not_really_no-at-sony: 0.0422}
    source: compiled
    evidence: [camera-shop-0-000238#35, camera-shop-0-000445#17, camera-shop-0-000675#15]
  - rule: IF customer white_version_of_the_nikon, topic sony THEN say available_in_white-at-sony
    support: 5
    probability: 0.3942
    alternatives: {one_2-at-sony: 0.2282, not_really_no-at-sony: 0.1904, available_fine-at-sony: 0.0937, available_in_silver-at-sony: 0.0871}
    source: compiled
    evidence: [camera-shop-0-001901#9]
  - rule: IF customer and, topic sony THEN say not_great_at_high_iso-at-sony
    support: 2
    probability: 0.2994
    alternatives: {not_really_no-at-sony: 0.2341, what_kind_of_photos-at-sony: 0.2328, what-at-sony: 0.1427, no_unfortunately_this_one_quite_heavy-at-sony: 0.091}
    source: compiled
    evidence: [camera-shop-0-000388#16, camera-shop-0-001329#5]
  - rule: IF customer say_, topic sony THEN say anything_else-at-sony
    support: 3
    probability: 0.2751
    alternatives: {sony_3-at-sony: 0.187, one_of_our_most_popular_models-at-sony: 0.1668, nikon_4-at-sony: 0.1553, what_kind_of_photos-at-sony: 0.0964}
    source: compiled
    evidence: [camera-shop-0-000221#14]
  - rule: IF customer night_iso, topic sony THEN say not_great_at_high_iso-at-sony
    support: 3
    probability: 0.3055
    alternatives: {not_really_no-at-sony: 0.2389, anything_else-at-sony: 0.2257, not_available_in_red-at-sony: 0.1028, what_kind_of_photos-at-sony: 0.0904}
    source: compiled
    evidence: [camera-shop-0-000757#10]
  - rule: IF customer camera_come_in_red, topic sony THEN say not_available_in_red-at-sony
    support: 3
    probability: 0.3368
    alternatives: {not_available_in_purple-at-sony: 0.2028, available_in_black-at-sony: 0.2009, available_fine-at-sony: 0.1317, no_not_available_in_lots-at-sony: 0.1279}
    source: compiled
    evidence: [camera-shop-0-000674#8, camera-shop-0-000995#12, camera-shop-0-001252#16]
  - rule: IF customer i, topic sony THEN say anything_else-at-sony
    support: 4
    probability: 0.6212
    alternatives: {what_kind_of_photos-at-sony: 0.2129, what-at-sony: 0.1322, now-at-sony: 0.0233, ring_you_up_at_the_counter-at-sony: 0.0104}
    source: compiled
    evidence: [camera-shop-0-000618#16, camera-shop-0-001294#17, camera-shop-0-001900#11]
  - rule: IF customer i_2, topic sony THEN say anything_else-at-sony
    support: 3
    probability: 0.5221
    alternatives: {what_kind_of_photos-at-sony: 0.1835, able_to_do_long_exposures_2-at-sony: 0.1427, what-at-sony: 0.1175, which_makes_it_good_or_art_school-at-sony: 0.0343}
    source: compiled
    evidence: [camera-shop-0-000232#4, camera-shop-0-000526#13, camera-shop-0-001324#21]
  - rule: IF customer tell_me_about_sony, topic sony THEN say sony_3-at-sony
    support: 6
    probability: 0.3341
    alternatives: {one_of_our_most_popular_models-at-sony: 0.2979, nikon_4-at-sony: 0.2768, lot-at-sony: 0.0711, not_really_no-at-sony: 0.02}
    source: compiled
    evidence: [camera-shop-0-000569#3, camera-shop-0-000657#4, camera-shop-0-001938#10]
  - rule: IF customer come_in_fine, topic sony THEN say no_it_is_not_available_in_pink-at-sony
    support: 2
    probability: 0.1373
    alternatives: {not_really_no-at-sony: 0.1212, available_in_black-at-sony: 0.1209, not_available_in_purple-at-sony: 0.1072, not_available_in_red-at-sony: 0.0742}
    source: compiled
    evidence: [camera-shop-0-000226#4]
  - rule: IF customer one_come_in_purple, topic sony THEN say not_really_no-at-sony
    support: 3
    probability: 0.1921
    alternatives: {not_available_in_purple-at-sony: 0.1281, available_in_black-at-sony: 0.0796, not_available_in_red-at-sony: 0.0768, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.0594}
    source: compiled
    evidence: [camera-shop-0-000394#11, camera-shop-0-000754#12, camera-shop-0-001102#14]
  - rule: IF customer can_this_do_dog_exposure, topic sony THEN say able_to_do_long_exposures_2-at-sony
    support: 4
    probability: 0.4118
    alternatives: {not_really_no-at-sony: 0.195, which_makes_it_good_or_art_school-at-sony: 0.1002, want_the_canon_it_is_able-at-canon: 0.0775, one_2-at-sony: 0.0722}
    source: compiled
    evidence: [camera-shop-0-000066#8, camera-shop-0-001552#6, camera-shop-0-001616#12]
  - rule: IF customer bulb_mode_2, topic sony THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 4
    probability: 0.4384
    alternatives: {not_really_no-at-sony: 0.2081, full_of_preset_modes-at-sony: 0.1303, able_to_do_long_exposures_2-at-sony: 0.1183, full_of_preset_modes_which_makes-at-sony: 0.105}
    source: compiled
    evidence: [camera-shop-0-001529#10]
  - rule: IF customer one_have_full_manual_colors, topic sony THEN say fully_manual_if_you_want-at-sony
    support: 4
    probability: 0.6222
    alternatives: {not_really_no-at-sony: 0.1774, not_a_full_frame_camera-at-sony: 0.0814, not_great_at_high_iso-at-sony: 0.0627, full_of_preset_modes-at-sony: 0.0563}
    source: compiled
    evidence: [camera-shop-0-000408#20, camera-shop-0-000511#40]
  - rule: IF customer alpha_expensive, topic sony THEN say one_is_not_on_the_expensive_side-at-sony
    support: 3
    probability: 0.252
    alternatives: {no_it_is_not_on_the_expensive_side-at-sony: 0.2366, no_it_is_not-at-sony: 0.1506, not_really_no-at-sony: 0.1417, expensive_side-at-sony: 0.0872}
    source: compiled
    evidence: [camera-shop-0-000394#6, camera-shop-0-000665#13, camera-shop-0-000848#15]
  - rule: IF customer uh, topic sony THEN say anything_else-at-sony
    support: 3
    probability: 0.621
    alternatives: {what_kind_of_photos-at-sony: 0.2116, what-at-sony: 0.1344, now-at-sony: 0.0227, ring_you_up_at_the_counter-at-sony: 0.0103}
    source: compiled
    evidence: [camera-shop-0-000015#7, camera-shop-0-000016#12, camera-shop-0-001701#21]
  - rule: IF customer this, topic sony THEN say quite_heavy-at-canon
    support: 2
    probability: 0.7948
    alternatives: {full_of_artistic_modes-at-sony: 0.0618, not_really_no-at-sony: 0.0526, no_unfortunately_this_one_quite_heavy-at-sony: 0.0497, no_it_is_not_quite_heavy-at-sony: 0.0411}
    source: compiled
    evidence: [camera-shop-0-000081#13]
  - rule: IF customer ll_think_over, topic sony THEN say time-at-canon
    support: 4
    probability: 0.7185
    alternatives: {what-at-sony: 0.0911, sony_3-at-sony: 0.0665, take_your_fine-at-sony: 0.0649, one_of_our_most_popular_models-at-sony: 0.059}
    source: compiled
    evidence: [camera-shop-0-000028#17, camera-shop-0-000414#14, camera-shop-0-000588#13]
  - rule: IF customer how_easy, topic sony THEN say light_2-at-sony
    support: 4
    probability: 0.3382
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-sony: 0.2563, no_it_is_not_quite_heavy-at-sony: 0.1149, not_really_no-at-sony: 0.1072, quite_cheap-at-sony: 0.1042}
    source: compiled
    evidence: [camera-shop-0-000885#4, camera-shop-0-001631#6, camera-shop-0-001711#6]
  - rule: IF customer easy_out_point_around_shoot, topic sony THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 4
    probability: 0.459
    alternatives: {not_really_no-at-sony: 0.2994, expensive_side-at-sony: 0.1287, one_is_not_on_the_expensive_side-at-sony: 0.0573, ring_you_up_at_the_counter-at-sony: 0.0557}
    source: compiled
    evidence: [camera-shop-0-000593#8, camera-shop-0-001300#6, camera-shop-0-001457#14]
  - rule: IF customer alpha_heavy, topic sony THEN say no_it_is_not_quite_heavy-at-sony
    support: 3
    probability: 0.2555
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-sony: 0.22, no_unfortunately_this_one_quite_heavy-at-sony: 0.2175, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.1564, not_suitable_in_white-at-sony: 0.1507}
    source: compiled
    evidence: [camera-shop-0-000119#8, camera-shop-0-000491#6, camera-shop-0-000672#4]
  - rule: IF customer sony_come_in_black, topic sony THEN say available_in_black-at-sony
    support: 5
    probability: 0.2587
    alternatives: {should_mention_it_is_available-at-sony: 0.1448, available_fine-at-sony: 0.1154, not_available_in_purple-at-sony: 0.106, not_really_no-at-sony: 0.1006}
    source: compiled
    evidence: [camera-shop-0-000086#19, camera-shop-0-000134#2, camera-shop-0-000194#21]
  - rule: IF customer other_see_modes_on_this_canon, topic sony THEN say full_of_preset_modes-at-sony
    support: 3
    probability: 0.1937
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.1637, not_really_no-at-sony: 0.1152, full_of_artistic_modes-at-sony: 0.0692, equipped_with_many_autofocus_points-at-sony: 0.0397}
    source: compiled
    evidence: [camera-shop-0-000144#8, camera-shop-0-000268#3]
  - rule: IF customer sony_have_high_iso, topic sony THEN say know-at-sony
    support: 2
    probability: 0.3466
    alternatives: {no_unfortunately_this_one-at-sony: 0.2017, no_not_equipped_with_glamour_retouch-at-sony: 0.1618, no_it_is_not_a_point_and_shoot_camera-at-sony: 0.148, full_of_preset_modes-at-sony: 0.142}
    source: compiled
    evidence: [camera-shop-0-000777#10, camera-shop-0-001592#11]
  - rule: IF silence, topic sony THEN say wait-at-counter
    support: 4387
    probability: 0.2778
    alternatives: {full_of_preset_modes-at-sony: 0.2088, not_really_no-at-sony: 0.1849, full_of_preset_modes_which_makes-at-sony: 0.1751, camera_is_very_light-at-sony: 0.1534}
    source: compiled
    evidence: [camera-shop-0-000005#4, camera-shop-0-000005#5, camera-shop-0-000005#7]
  - rule: IF unknown, topic sony THEN say not_really_no-at-sony
    support: 183
    probability: 0.0742
    alternatives: {sony_3-at-sony: 0.0487, one_of_our_most_popular_models-at-sony: 0.0457, nikon_4-at-sony: 0.0409, full_of_preset_modes-at-sony: 0.0368}
    source: compiled
    evidence: [camera-shop-0-000007#5, camera-shop-0-000007#10, camera-shop-0-000011#7]
  # topic closing_3
  - rule: IF customer family_pictures, topic closing_3 THEN say let-at-middle
    support: 683
    probability: 0.3701
    alternatives: {let-at-counter: 0.1024, ll_3-at-canon: 0.1904, thanks_2-at-canon: 0.181, coming-at-canon: 0.156}
    source: compiled
    evidence: [camera-shop-0-000014#9, camera-shop-0-000111#5, camera-shop-0-000117#21]
  - rule: IF customer thank, topic closing_3 THEN say thanks_2-at-canon
    support: 1128
    probability: 0.537
    alternatives: {coming-at-canon: 0.4567, ll_3-at-canon: 0.0022, time-at-canon: 0.0012}
    source: compiled
    evidence: [camera-shop-0-000001#10, camera-shop-0-000008#10, camera-shop-0-000009#13]
  - rule: IF customer hi_or_hello, topic closing_3 THEN say can_i_help-at-middle
    support: 1069
    probability: 0.49
    alternatives: {time-at-canon: 0.2058, ll_3-at-canon: 0.1162, thanks_2-at-canon: 0.0997, coming-at-canon: 0.0882}
    source: compiled
    evidence: [camera-shop-0-000293#8, camera-shop-0-000623#17, camera-shop-0-001689#5]
  - rule: IF customer think_about, topic closing_3 THEN say time-at-canon
    support: 716
    probability: 0.9006
    alternatives: {ll_3-at-canon: 0.067, coming-at-canon: 0.0221, thanks_2-at-canon: 0.0102}
    source: compiled
    evidence: [camera-shop-0-000022#31, camera-shop-0-000025#12, camera-shop-0-000037#12]
  - rule: IF customer huh_or_see, topic closing_3 THEN say anything_else-at-canon
    support: 200
    probability: 0.2336
    alternatives: {anything_else-at-sony: 0.2137, anything_else-at-nikon: 0.2091, ll_3-at-canon: 0.1902, thanks_2-at-canon: 0.1534}
    source: compiled
    evidence: [camera-shop-0-000228#7, camera-shop-0-000395#5, camera-shop-0-000962#9]
  - rule: IF customer camera, topic closing_3 THEN say nikon_the_sony-at-middle
    support: 376
    probability: 0.3949
    alternatives: {nikon_the_sony-at-counter: 0.1198, time-at-canon: 0.2667, thanks_2-at-canon: 0.116, coming-at-canon: 0.1026}
    source: compiled
    evidence: [camera-shop-0-001812#7]
  - rule: IF customer about_the_nikon, topic closing_3 THEN say nikon_4-at-nikon
    support: 277
    probability: 0.4614
    alternatives: {time-at-canon: 0.2563, ll_3-at-canon: 0.1895, thanks_2-at-canon: 0.0467, coming-at-canon: 0.0461}
    source: compiled
    evidence: [camera-shop-0-000792#9]
  - rule: IF customer tell_me_about, topic closing_3 THEN say canon_it_is_a_great_camera-at-canon
    support: 287
    probability: 0.4688
    alternatives: {ll_3-at-canon: 0.2195, time-at-canon: 0.1794, thanks_2-at-canon: 0.0688, coming-at-canon: 0.0635}
    source: compiled
    evidence: [camera-shop-0-000483#15, camera-shop-0-000496#15, camera-shop-0-001260#26]
  - rule: IF customer about_the_sony, topic closing_3 THEN say sony_3-at-sony
    support: 249
    probability: 0.4686
    alternatives: {ll_3-at-canon: 0.2361, time-at-canon: 0.1954, thanks_2-at-canon: 0.051, coming-at-canon: 0.0488}
    source: compiled
    evidence: [camera-shop-0-000001#6, camera-shop-0-000004#8, camera-shop-0-000008#4]
  - rule: IF customer point_and_shoot, topic closing_3 THEN say point_and_shoot_camera-at-nikon
    support: 71
    probability: 0.2495
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-sony: 0.2425, no_it_is_not_a_point_and_shoot_camera-at-canon: 0.1616, not_really_no-at-sony: 0.1441, time-at-canon: 0.2023}
    source: compiled
    evidence: [camera-shop-0-000002#8, camera-shop-0-000007#9, camera-shop-0-000007#14]
  - rule: IF customer how_autofocus, topic closing_3 THEN say equipped_with_many_autofocus_points-at-nikon
    support: 68
    probability: 0.2306
    alternatives: {not_equipped_with_many_autofocus_points-at-canon: 0.2102, equipped_with_many_autofocus_points-at-sony: 0.2, not_really_no-at-canon: 0.1458, coming-at-canon: 0.2134}
    source: compiled
    evidence: [camera-shop-0-000468#19, camera-shop-0-000662#25]
  - rule: IF customer retouch, topic closing_3 THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 64
    probability: 0.2708
    alternatives: {no_not_equipped_with_glamour_retouch-at-canon: 0.2157, no_not_equipped_with_glamour_retouch-at-sony: 0.2116, not_really_no-at-canon: 0.1312, ll_3-at-canon: 0.1708}
    source: compiled
    evidence: [camera-shop-0-000480#6, camera-shop-0-001392#5]
  - rule: IF customer expensive_or_frame, topic closing_3 THEN say thanks_2-at-canon
    support: 15
    probability: 0.3661
    alternatives: {coming-at-canon: 0.3136, ll_3-at-canon: 0.2107, time-at-canon: 0.1097}
    source: compiled
    evidence: [camera-shop-0-000149#7, camera-shop-0-000313#8, camera-shop-0-000338#24]
  - rule: IF customer how_is_the_iso, topic closing_3 THEN say great_at_high_iso-at-canon
    support: 63
    probability: 0.3216
    alternatives: {not_great_at_high_iso-at-sony: 0.1991, not_great_at_high_iso-at-nikon: 0.1531, not_really_no-at-sony: 0.1327, ll_3-at-canon: 0.1936}
    source: compiled
    evidence: [camera-shop-0-001088#8]
  - rule: IF customer ll, topic closing_3 THEN say ll_3-at-canon
    support: 167
    probability: 0.8943
    alternatives: {time-at-canon: 0.0773, coming-at-canon: 0.0149, thanks_2-at-canon: 0.0134}
    source: compiled
    evidence: [camera-shop-0-000008#9, camera-shop-0-000009#12, camera-shop-0-000034#4]
  - rule: IF customer thank_would_or_high_or_osaka, topic closing_3 THEN say time-at-canon
    support: 20
    probability: 0.3321
    alternatives: {thanks_2-at-canon: 0.3009, coming-at-canon: 0.2611, ll_3-at-canon: 0.1024}
    source: compiled
    evidence: [camera-shop-0-000129#7, camera-shop-0-000295#7, camera-shop-0-000299#10]
  - rule: IF customer ll_2, topic closing_3 THEN say ll_3-at-canon
    support: 170
    probability: 0.8977
    alternatives: {time-at-canon: 0.0809, coming-at-canon: 0.0118, thanks_2-at-canon: 0.0097}
    source: compiled
    evidence: [camera-shop-0-000640#9, camera-shop-0-001315#12, camera-shop-0-001496#5]
  - rule: IF customer artistic_modes, topic closing_3 THEN say not_full_of_artistic_modes-at-nikon
    support: 53
    probability: 0.3227
    alternatives: {full_of_artistic_modes-at-sony: 0.2131, not_full_of_artistic_modes-at-canon: 0.1887, not_really_no-at-canon: 0.1278, time-at-canon: 0.1477}
    source: compiled
    evidence: [camera-shop-0-000001#8, camera-shop-0-000007#34, camera-shop-0-000014#4]
  - rule: IF customer having_a_look_around, topic closing_3 THEN say let_me_know-at-middle
    support: 105
    probability: 0.3835
    alternatives: {let_me_know-at-counter: 0.084, thanks_2-at-canon: 0.2833, coming-at-canon: 0.2411, ll_3-at-canon: 0.008}
    source: compiled
    evidence: [camera-shop-0-000147#17, camera-shop-0-000609#15, camera-shop-0-001178#17]
  - rule: IF customer excuse_or_snapshots, topic closing_3 THEN say thanks_2-at-canon
    support: 10
    probability: 0.3826
    alternatives: {coming-at-canon: 0.3276, ll_3-at-canon: 0.1818, time-at-canon: 0.108}
    source: compiled
    evidence: [camera-shop-0-000227#5, camera-shop-0-000407#11, camera-shop-0-000965#12]
  - rule: IF customer can_long_exposure, topic closing_3 THEN say no_it_is_not_able-at-nikon
    support: 49
    probability: 0.2192
    alternatives: {able_to_do_long_exposures_2-at-sony: 0.2013, able_to_do_long_exposures_2-at-canon: 0.1834, thanks_2-at-canon: 0.2135, coming-at-canon: 0.1826}
    source: compiled
    evidence: [camera-shop-0-000028#9, camera-shop-0-000044#4, camera-shop-0-000058#9]
  - rule: IF customer come_in_purple, topic closing_3 THEN say available_in_purple-at-nikon
    support: 38
    probability: 0.2452
    alternatives: {not_available_in_purple-at-canon: 0.2452, not_available_in_purple-at-sony: 0.2, not_really_no-at-sony: 0.1161, ll_3-at-canon: 0.0928}
    source: compiled
    evidence: [camera-shop-0-000038#11]
  - rule: IF customer idea_yet_or_hard_to_say, topic closing_3 THEN say thanks_2-at-canon
    support: 9
    probability: 0.3188
    alternatives: {coming-at-canon: 0.2748, ll_3-at-canon: 0.1951, time-at-canon: 0.2113}
    source: compiled
    evidence: [camera-shop-0-000674#25, camera-shop-0-000735#12, camera-shop-0-000742#39]
  - rule: IF customer buy, topic closing_3 THEN say ll_3-at-canon
    support: 128
    probability: 0.9063
    alternatives: {time-at-canon: 0.0776, coming-at-canon: 0.0093, thanks_2-at-canon: 0.0068}
    source: compiled
    evidence: [camera-shop-0-000943#5, camera-shop-0-001388#16]
  - rule: IF customer one_or_weigh_a_lot, topic closing_3 THEN say not_really_no-at-nikon
    support: 48
    probability: 0.3139
    alternatives: {no_it_is_not_quite_heavy-at-nikon: 0.0916, thanks_2-at-canon: 0.2348, coming-at-canon: 0.2022, ll_3-at-canon: 0.1575}
    source: compiled
    evidence: [camera-shop-0-001877#7]
  - rule: IF customer preset_modes, topic closing_3 THEN say full_of_preset_modes-at-sony
    support: 45
    probability: 0.275
    alternatives: {full_of_preset_modes-at-nikon: 0.2628, not_really_no-at-canon: 0.1039, no_not_full_of_preset-at-canon: 0.0978, coming-at-canon: 0.2605}
    source: compiled
    evidence: [camera-shop-0-000006#6, camera-shop-0-000026#5, camera-shop-0-000049#6]
  - rule: IF customer full_manual_control, topic closing_3 THEN say fully_manual_if_you_want-at-canon
    support: 45
    probability: 0.3169
    alternatives: {no_not_fully_manual_if_you_want-at-nikon: 0.3099, fully_manual_if_you_want-at-sony: 0.2676, coming-at-canon: 0.0462, thanks_2-at-canon: 0.0434}
    source: compiled
    evidence: [camera-shop-0-000423#5]
  - rule: IF customer come_in_pink, topic closing_3 THEN say available_in_pink-at-nikon
    support: 38
    probability: 0.2947
    alternatives: {no_it_is_not_available_in_pink-at-canon: 0.2326, no_it_is_not_available_in_pink-at-sony: 0.1861, not_really_no-at-sony: 0.1164, ll_3-at-canon: 0.1703}
    source: compiled
    evidence: [camera-shop-0-000007#21, camera-shop-0-000029#9, camera-shop-0-000045#10]
  - rule: IF customer scene_modes, topic closing_3 THEN say no_not_full_of_preset-at-canon
    support: 45
    probability: 0.3615
    alternatives: {full_of_preset_modes-at-sony: 0.2651, full_of_preset_modes-at-nikon: 0.2571, ll_3-at-canon: 0.0605, time-at-canon: 0.0558}
    source: compiled
    evidence: [camera-shop-0-001856#15]
  - rule: IF customer red, topic closing_3 THEN say not_available_in_red-at-canon
    support: 27
    probability: 0.25
    alternatives: {available_in_red-at-nikon: 0.2222, not_available_in_red-at-sony: 0.2222, not_really_no-at-canon: 0.1389, thanks_2-at-canon: 0.0757}
    source: compiled
    evidence: [camera-shop-0-000007#32, camera-shop-0-000042#17, camera-shop-0-000049#17]
  - rule: IF customer silver_one, topic closing_3 THEN say available_in_silver-at-sony
    support: 34
    probability: 0.2352
    alternatives: {available_in_silver-at-nikon: 0.2076, no_unfortunately_this_one_is_not_available-at-canon: 0.173, ll_3-at-canon: 0.2136, thanks_2-at-canon: 0.1707}
    source: compiled
    evidence: [camera-shop-0-000007#8, camera-shop-0-000007#26, camera-shop-0-000022#21]
  - rule: IF customer full_frame_sensor, topic closing_3 THEN say not_a_full_frame_camera-at-sony
    support: 36
    probability: 0.29
    alternatives: {not_a_full_frame_camera-at-nikon: 0.1692, full_frame_camera-at-canon: 0.145, coming-at-canon: 0.2662, ll_3-at-canon: 0.1296}
    source: compiled
    evidence: [camera-shop-0-000029#4, camera-shop-0-000039#6, camera-shop-0-000049#16]
  - rule: IF customer come_in_white, topic closing_3 THEN say not_available_in_white-at-nikon
    support: 32
    probability: 0.2936
    alternatives: {not_available_in_white-at-canon: 0.1651, available_in_white-at-sony: 0.1468, not_really_no-at-canon: 0.1009, time-at-canon: 0.2936}
    source: compiled
    evidence: [camera-shop-0-000029#11, camera-shop-0-000045#14, camera-shop-0-000108#3]
  - rule: IF customer manual_control, topic closing_3 THEN say fully_manual_if_you_want-at-sony
    support: 35
    probability: 0.3374
    alternatives: {fully_manual_if_you_want-at-canon: 0.2314, not_really_no-at-nikon: 0.2314, no_not_fully_manual_if_you_want-at-nikon: 0.1061, time-at-canon: 0.0938}
    source: compiled
    evidence: [camera-shop-0-000005#6, camera-shop-0-000049#4, camera-shop-0-000091#6]
  - rule: IF customer canon_eos, topic closing_3 THEN say expensive_side-at-canon
    support: 12
    probability: 0.3636
    alternatives: {available_in_black-at-canon: 0.1515, thanks_2-at-canon: 0.1837, coming-at-canon: 0.1595, time-at-canon: 0.0762}
    source: compiled
    evidence: [camera-shop-0-001105#33]
  - rule: IF customer how_heavy, topic closing_3 THEN say light_2-at-sony
    support: 30
    probability: 0.3261
    alternatives: {light_2-at-nikon: 0.2391, not_really_no-at-canon: 0.1522, not_very_light-at-canon: 0.1196, time-at-canon: 0.1278}
    source: compiled
    evidence: [camera-shop-0-000005#12, camera-shop-0-000022#28, camera-shop-0-000052#15]
  - rule: IF customer dslr_camera, topic closing_3 THEN say no_it_is_not_a_dslr-at-sony
    support: 20
    probability: 0.2439
    alternatives: {not_really_no-at-sony: 0.2317, no_it_is_not_a_dslr-at-nikon: 0.2073, dslr_2-at-canon: 0.1707, thanks_2-at-canon: 0.094}
    source: compiled
    evidence: [camera-shop-0-000007#31, camera-shop-0-000010#9, camera-shop-0-000052#8]
  - rule: IF customer sony, topic closing_3 THEN say not_really_no-at-sony
    support: 10
    probability: 0.2593
    alternatives: {no_not_equipped_with_glamour_retouch-at-sony: 0.2333, thanks_2-at-canon: 0.2101, coming-at-canon: 0.1813, time-at-canon: 0.116}
    source: compiled
    evidence: [camera-shop-0-000009#11, camera-shop-0-000010#5, camera-shop-0-000099#7]
  - rule: IF customer modes, topic closing_3 THEN say ll_3-at-canon
    support: 5
    probability: 0.811
    alternatives: {time-at-canon: 0.1115, thanks_2-at-canon: 0.0397, coming-at-canon: 0.0377}
    source: compiled
    evidence: [camera-shop-0-000432#11, camera-shop-0-000789#9, camera-shop-0-001290#10]
  - rule: IF customer how_much, topic closing_3 THEN say quite_cheap-at-nikon
    support: 21
    probability: 0.2708
    alternatives: {not_quite_cheap-at-canon: 0.1934, quite_cheap-at-sony: 0.1805, not_really_no-at-canon: 0.1547, thanks_2-at-canon: 0.2006}
    source: compiled
    evidence: [camera-shop-0-000022#25, camera-shop-0-000031#8, camera-shop-0-000053#13]
  - rule: IF customer black, topic closing_3 THEN say available_in_black-at-canon
    support: 34
    probability: 0.2937
    alternatives: {available_in_black-at-nikon: 0.2505, available_in_black-at-sony: 0.1296, coming-at-canon: 0.2682, ll_3-at-canon: 0.058}
    source: compiled
    evidence: [camera-shop-0-000022#11, camera-shop-0-000022#16, camera-shop-0-000105#16]
  - rule: IF customer how_much_2, topic closing_3 THEN say quite_cheap-at-sony
    support: 29
    probability: 0.2953
    alternatives: {not_quite_cheap-at-canon: 0.1934, not_really_no-at-canon: 0.1629, quite_cheap-at-nikon: 0.1527, thanks_2-at-canon: 0.1957}
    source: compiled
    evidence: [camera-shop-0-000021#11, camera-shop-0-000048#4, camera-shop-0-000079#14]
  - rule: IF customer mirrorless, topic closing_3 THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.2294
    alternatives: {not_a_mirrorless_camera-at-nikon: 0.2174, not_a_mirrorless_camera-at-canon: 0.1812, not_really_no-at-canon: 0.1449, coming-at-canon: 0.2271}
    source: compiled
    evidence: [camera-shop-0-000007#16, camera-shop-0-000016#14, camera-shop-0-000018#4]
  - rule: IF customer pricey, topic closing_3 THEN say expensive_side-at-canon
    support: 21
    probability: 0.3231
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.2, one_is_not_on_the_expensive_side-at-sony: 0.1385, no_it_is_not_on_the_expensive_side-at-sony: 0.1231, ll_3-at-canon: 0.2122}
    source: compiled
    evidence: [camera-shop-0-001521#6]
  - rule: IF customer full_frame, topic closing_3 THEN say full_frame_camera-at-canon
    support: 22
    probability: 0.3137
    alternatives: {not_a_full_frame_camera-at-nikon: 0.1854, not_really_no-at-nikon: 0.1854, not_a_full_frame_camera-at-sony: 0.1141, ll_3-at-canon: 0.2013}
    source: compiled
    evidence: [camera-shop-0-000007#38, camera-shop-0-000107#7, camera-shop-0-000184#10]
  - rule: IF customer high_iso, topic closing_3 THEN say not_great_at_high_iso-at-sony
    support: 26
    probability: 0.3906
    alternatives: {not_really_no-at-sony: 0.1653, great_at_high_iso-at-canon: 0.1352, not_great_at_high_iso-at-nikon: 0.1352, time-at-canon: 0.1738}
    source: compiled
    evidence: [camera-shop-0-000005#8, camera-shop-0-000007#7, camera-shop-0-000053#9]
  - rule: IF customer control_manually_on_the_canon, topic closing_3 THEN say fully_manual_if_you_want-at-canon
    support: 40
    probability: 0.6756
    alternatives: {fully_manual_if_you_want-at-sony: 0.1857, time-at-canon: 0.0821, thanks_2-at-canon: 0.0288, coming-at-canon: 0.0278}
    source: compiled
    evidence: [camera-shop-0-000025#9, camera-shop-0-000027#2, camera-shop-0-000037#7]
  - rule: IF customer modes_on_the_nikon, topic closing_3 THEN say full_of_preset_modes-at-nikon
    support: 57
    probability: 0.5027
    alternatives: {ll_3-at-canon: 0.4115, time-at-canon: 0.0429, thanks_2-at-canon: 0.0222, coming-at-canon: 0.0207}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer come_in_different_colors, topic closing_3 THEN say available_in_lots_of_colors-at-nikon
    support: 22
    probability: 0.3257
    alternatives: {no_not_available_in_lots-at-canon: 0.1628, no_not_available_in_lots-at-sony: 0.1184, not_really_no-at-canon: 0.0888, ll_3-at-canon: 0.3043}
    source: compiled
    evidence: [camera-shop-0-000025#3, camera-shop-0-000042#7, camera-shop-0-000067#4]
  - rule: IF customer nikon_a_point_and_shoot, topic closing_3 THEN say point_and_shoot_camera-at-nikon
    support: 53
    probability: 0.5
    alternatives: {ll_3-at-canon: 0.379, time-at-canon: 0.0783, thanks_2-at-canon: 0.0219, coming-at-canon: 0.0208}
    source: compiled
    evidence: [camera-shop-0-000007#24, camera-shop-0-000025#8, camera-shop-0-000054#5]
  - rule: IF customer modes_on_the_sony, topic closing_3 THEN say full_of_preset_modes-at-sony
    support: 47
    probability: 0.4652
    alternatives: {ll_3-at-canon: 0.3975, time-at-canon: 0.0572, thanks_2-at-canon: 0.0423, coming-at-canon: 0.0379}
    source: compiled
    evidence: [camera-shop-0-000069#4, camera-shop-0-000082#7, camera-shop-0-000137#2]
  - rule: IF customer iso_on_this_canon, topic closing_3 THEN say great_at_high_iso-at-canon
    support: 48
    probability: 0.4951
    alternatives: {ll_3-at-canon: 0.3771, thanks_2-at-canon: 0.0456, time-at-canon: 0.0417, coming-at-canon: 0.0405}
    source: compiled
    evidence: [camera-shop-0-000019#2, camera-shop-0-000039#3, camera-shop-0-000045#8]
  - rule: IF customer can_long_exposure_canon, topic closing_3 THEN say able_to_do_long_exposures_2-at-canon
    support: 40
    probability: 0.461
    alternatives: {ll_3-at-canon: 0.4028, thanks_2-at-canon: 0.054, coming-at-canon: 0.0477, time-at-canon: 0.0345}
    source: compiled
    evidence: [camera-shop-0-000049#8, camera-shop-0-000102#6, camera-shop-0-000117#11]
  - rule: IF customer one, topic closing_3 THEN say not_full_of_artistic_modes-at-canon
    support: 12
    probability: 0.2667
    alternatives: {full_of_artistic_modes-at-sony: 0.2444, not_really_no-at-canon: 0.1778, not_full_of_artistic_modes-at-nikon: 0.1333, ll_3-at-canon: 0.1673}
    source: compiled
    evidence: [camera-shop-0-000079#4, camera-shop-0-000130#5, camera-shop-0-000187#16]
  - rule: IF customer light, topic closing_3 THEN say not_very_light-at-canon
    support: 19
    probability: 0.4462
    alternatives: {not_really_no-at-canon: 0.1878, light_2-at-nikon: 0.1175, light_2-at-sony: 0.1175, time-at-canon: 0.1311}
    source: compiled
    evidence: [camera-shop-0-000002#5, camera-shop-0-000038#9, camera-shop-0-000061#3]
  - rule: IF customer can_this_do_bulb, topic closing_3 THEN say equipped_with_a_bulb-at-canon
    support: 21
    probability: 0.3924
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1682, not_really_no-at-sony: 0.1682, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.1308, time-at-canon: 0.1404}
    source: compiled
    evidence: [camera-shop-0-000011#4, camera-shop-0-000144#26, camera-shop-0-000177#12]
  - rule: IF customer iso_on_the_nikon, topic closing_3 THEN say not_great_at_high_iso-at-nikon
    support: 39
    probability: 0.3912
    alternatives: {not_really_no-at-nikon: 0.1204, ll_3-at-canon: 0.3021, time-at-canon: 0.1689, coming-at-canon: 0.0174}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer can_it_do_long_exposure, topic closing_3 THEN say able_to_do_long_exposures_2-at-sony
    support: 35
    probability: 0.469
    alternatives: {ll_3-at-canon: 0.429, time-at-canon: 0.0515, thanks_2-at-canon: 0.0263, coming-at-canon: 0.0242}
    source: compiled
    evidence: [camera-shop-0-000002#4, camera-shop-0-000005#3, camera-shop-0-000097#5]
  - rule: IF customer black_2, topic closing_3 THEN say available_in_black-at-sony
    support: 18
    probability: 0.3353
    alternatives: {available_in_black-at-canon: 0.1304, available_in_black-at-nikon: 0.0745, ll_3-at-canon: 0.3024, time-at-canon: 0.1573}
    source: compiled
    evidence: [camera-shop-0-000005#11, camera-shop-0-000031#10, camera-shop-0-000066#7]
  - rule: IF customer one_of_those_mirrorless_cameras, topic closing_3 THEN say mirrorless_camera-at-sony
    support: 17
    probability: 0.2827
    alternatives: {not_really_no-at-nikon: 0.1829, not_a_mirrorless_camera-at-nikon: 0.0831, thanks_2-at-canon: 0.2434, coming-at-canon: 0.2078}
    source: compiled
    evidence: [camera-shop-0-000750#11]
  - rule: IF customer how_autofocus_on_the_nikon, topic closing_3 THEN say equipped_with_many_autofocus_points-at-nikon
    support: 40
    probability: 0.4918
    alternatives: {ll_3-at-canon: 0.3702, time-at-canon: 0.0486, thanks_2-at-canon: 0.0474, coming-at-canon: 0.042}
    source: compiled
    evidence: [camera-shop-0-000000#4, camera-shop-0-000115#4, camera-shop-0-000118#3]
  - rule: IF customer tell_about, topic closing_3 THEN say nikon_4-at-nikon
    support: 13
    probability: 0.4396
    alternatives: {canon_it_is_a_great_camera-at-canon: 0.2029, sony_3-at-sony: 0.1014, ll_3-at-canon: 0.1588, thanks_2-at-canon: 0.0973}
    source: compiled
    evidence: [camera-shop-0-000028#12, camera-shop-0-000180#2, camera-shop-0-000191#4]
  - rule: IF customer what_colors_come, topic closing_3 THEN say no_not_available_in_lots-at-sony
    support: 13
    probability: 0.2699
    alternatives: {not_really_no-at-sony: 0.2284, available_in_lots_of_colors-at-nikon: 0.1869, no_not_available_in_lots-at-canon: 0.0831, time-at-canon: 0.2317}
    source: compiled
    evidence: [camera-shop-0-000048#6, camera-shop-0-000088#15, camera-shop-0-000105#14]
  - rule: IF customer alpha, topic closing_3 THEN say full_of_artistic_modes-at-sony
    support: 28
    probability: 0.4765
    alternatives: {thanks_2-at-canon: 0.2731, coming-at-canon: 0.2324, ll_3-at-canon: 0.0159, time-at-canon: 0.002}
    source: compiled
    evidence: [camera-shop-0-000107#13]
  - rule: IF customer one_that_is_more_available, topic closing_3 THEN say sony_it_is_available-at-sony
    support: 20
    probability: 0.3094
    alternatives: {nikon_it_is_available-at-nikon: 0.1702, thanks_2-at-canon: 0.2244, coming-at-canon: 0.1919, ll_3-at-canon: 0.1041}
    source: compiled
    evidence: [camera-shop-0-000025#4, camera-shop-0-000077#19, camera-shop-0-000223#4]
  - rule: IF customer nikon_retouching, topic closing_3 THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 35
    probability: 0.4889
    alternatives: {ll_3-at-canon: 0.3612, time-at-canon: 0.0653, thanks_2-at-canon: 0.0447, coming-at-canon: 0.0399}
    source: compiled
    evidence: [camera-shop-0-000056#7, camera-shop-0-000197#12, camera-shop-0-000199#4]
  - rule: IF customer full_frame_canon, topic closing_3 THEN say full_frame_camera-at-canon
    support: 31
    probability: 0.5049
    alternatives: {ll_3-at-canon: 0.2128, thanks_2-at-canon: 0.1279, coming-at-canon: 0.1099, time-at-canon: 0.0445}
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer tell_me_about_2, topic closing_3 THEN say sony_3-at-sony
    support: 15
    probability: 0.3936
    alternatives: {canon_it_is_a_great_camera-at-canon: 0.1837, nikon_4-at-nikon: 0.1575, time-at-canon: 0.2407, coming-at-canon: 0.0245}
    source: compiled
    evidence: [camera-shop-0-000067#3, camera-shop-0-000080#7, camera-shop-0-000148#4]
  - rule: IF customer canon, topic closing_3 THEN say not_full_of_artistic_modes-at-canon
    support: 29
    probability: 0.4364
    alternatives: {not_really_no-at-canon: 0.0903, ll_3-at-canon: 0.3675, time-at-canon: 0.0627, thanks_2-at-canon: 0.0432}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer nikon_2, topic closing_3 THEN say quite_cheap-at-nikon
    support: 26
    probability: 0.5068
    alternatives: {thanks_2-at-canon: 0.2464, coming-at-canon: 0.2096, ll_3-at-canon: 0.0339, time-at-canon: 0.0033}
    source: compiled
    evidence: [camera-shop-0-000469#18]
  - rule: IF customer black_camera, topic closing_3 THEN say available_in_black-at-nikon
    support: 8
    probability: 0.25
    alternatives: {available_in_black-at-canon: 0.1562, available_in_black-at-sony: 0.1562, available_in_red-at-nikon: 0.1562, time-at-canon: 0.2499}
    source: compiled
    evidence: [camera-shop-0-000002#6, camera-shop-0-000007#12, camera-shop-0-000194#13]
  - rule: IF customer how_much_3, topic closing_3 THEN say quite_cheap-at-sony
    support: 32
    probability: 0.5211
    alternatives: {ll_3-at-canon: 0.1717, thanks_2-at-canon: 0.1434, coming-at-canon: 0.1228, time-at-canon: 0.0409}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_easy_to_just_point, topic closing_3 THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 25
    probability: 0.3833
    alternatives: {not_really_no-at-canon: 0.1533, ll_3-at-canon: 0.3249, time-at-canon: 0.0794, thanks_2-at-canon: 0.0591}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer sony_2, topic closing_3 THEN say light_2-at-sony
    support: 22
    probability: 0.4423
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-sony: 0.0603, time-at-canon: 0.2611, thanks_2-at-canon: 0.1255, coming-at-canon: 0.1107}
    source: compiled
    evidence: [camera-shop-0-000000#7, camera-shop-0-000054#4, camera-shop-0-000081#7]
  - rule: IF customer bulb_mode, topic closing_3 THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.2857
    alternatives: {not_really_no-at-sony: 0.2143, equipped_with_a_bulb-at-canon: 0.1786, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1786, time-at-canon: 0.0943}
    source: compiled
    evidence: [camera-shop-0-000027#3, camera-shop-0-000086#26, camera-shop-0-000105#10]
  - rule: IF customer one_that_is_more_available_2, topic closing_3 THEN say nikon_it_is_available-at-nikon
    support: 26
    probability: 0.5068
    alternatives: {thanks_2-at-canon: 0.1952, coming-at-canon: 0.1674, ll_3-at-canon: 0.0772, time-at-canon: 0.0533}
    source: compiled
    evidence: [camera-shop-0-000007#17, camera-shop-0-000049#15, camera-shop-0-000067#8]
  - rule: IF customer how_autofocus_sony, topic closing_3 THEN say equipped_with_many_autofocus_points-at-sony
    support: 28
    probability: 0.5009
    alternatives: {ll_3-at-canon: 0.2312, thanks_2-at-canon: 0.1335, coming-at-canon: 0.1146, time-at-canon: 0.0198}
    source: compiled
    evidence: [camera-shop-0-000040#7, camera-shop-0-000047#3, camera-shop-0-000108#10]
  - rule: IF customer camera_mirrorless, topic closing_3 THEN say can_i_help-at-middle
    support: 6
    probability: 0.4
    alternatives: {not_really_no-at-nikon: 0.2, mirrorless_camera-at-sony: 0.1333, not_a_mirrorless_camera-at-canon: 0.1333, ll_3-at-canon: 0.0394}
    source: compiled
    evidence: [camera-shop-0-000038#5, camera-shop-0-000082#8, camera-shop-0-000138#1]
  - rule: IF customer thank_2, topic closing_3 THEN say thanks_2-at-canon
    support: 15
    probability: 0.5223
    alternatives: {coming-at-canon: 0.4444, ll_3-at-canon: 0.0297, time-at-canon: 0.0036}
    source: compiled
    evidence: [camera-shop-0-000206#8, camera-shop-0-000394#24, camera-shop-0-001168#5]
  - rule: IF customer much, topic closing_3 THEN say thanks_2-at-canon
    support: 27
    probability: 0.537
    alternatives: {coming-at-canon: 0.4567, ll_3-at-canon: 0.0014, time-at-canon: 0.0004}
    source: compiled
    evidence: [camera-shop-0-000248#10, camera-shop-0-000415#12, camera-shop-0-001484#13]
  - rule: IF customer bulb_exposures, topic closing_3 THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 12
    probability: 0.4595
    alternatives: {equipped_with_a_bulb-at-canon: 0.2681, not_really_no-at-sony: 0.1149, time-at-canon: 0.1252, thanks_2-at-canon: 0.0323}
    source: compiled
    evidence: [camera-shop-0-000244#9, camera-shop-0-000245#5, camera-shop-0-000320#8]
  - rule: IF customer canon_weigh_a_lot, topic closing_3 THEN say quite_heavy-at-canon
    support: 19
    probability: 0.5067
    alternatives: {ll_3-at-canon: 0.3924, time-at-canon: 0.0784, coming-at-canon: 0.0118, thanks_2-at-canon: 0.0107}
    source: compiled
    evidence: [camera-shop-0-000014#8, camera-shop-0-000098#6, camera-shop-0-000103#6]
  - rule: IF customer one_do_long_exposure, topic closing_3 THEN say able_to_do_long_exposures_2-at-sony
    support: 12
    probability: 0.4526
    alternatives: {able_to_do_long_exposures_2-at-canon: 0.264, thanks_2-at-canon: 0.132, coming-at-canon: 0.1139, time-at-canon: 0.0375}
    source: compiled
    evidence: [camera-shop-0-000026#4, camera-shop-0-000054#6, camera-shop-0-000062#20]
  - rule: IF customer dslr, topic closing_3 THEN say dslr_2-at-canon
    support: 11
    probability: 0.3873
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.1408, no_it_is_not_a_dslr-at-nikon: 0.0704, not_really_no-at-sony: 0.0704, thanks_2-at-canon: 0.331}
    source: compiled
    evidence: [camera-shop-0-000802#7]
  - rule: IF customer nikon_light, topic closing_3 THEN say light_2-at-nikon
    support: 18
    probability: 0.4898
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-nikon: 0.0817, ll_3-at-canon: 0.3777, time-at-canon: 0.0391, thanks_2-at-canon: 0.0118}
    source: compiled
    evidence: [camera-shop-0-000117#5, camera-shop-0-000147#9, camera-shop-0-000233#8]
  - rule: IF customer can_long_exposure_2, topic closing_3 THEN say no_it_is_not_able-at-nikon
    support: 14
    probability: 0.5609
    alternatives: {not_really_no-at-nikon: 0.2003, able_to_do_long_exposures_2-at-canon: 0.1602, time-at-canon: 0.0583, coming-at-canon: 0.0202}
    source: compiled
    evidence: [camera-shop-0-000059#7, camera-shop-0-000201#9, camera-shop-0-000382#7]
  - rule: IF customer come_in_silver, topic closing_3 THEN say available_in_silver-at-nikon
    support: 15
    probability: 0.3877
    alternatives: {available_in_silver-at-sony: 0.1551, ll_3-at-canon: 0.2551, time-at-canon: 0.1573, thanks_2-at-canon: 0.0448}
    source: compiled
    evidence: [camera-shop-0-000005#13, camera-shop-0-000159#4, camera-shop-0-000185#8]
  - rule: IF customer eos_do_beauty_retouching, topic closing_3 THEN say no_not_equipped_with_glamour_retouch-at-canon
    support: 16
    probability: 0.3858
    alternatives: {not_really_no-at-canon: 0.1446, ll_3-at-canon: 0.3538, time-at-canon: 0.0654, thanks_2-at-canon: 0.0504}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer version, topic closing_3 THEN say can_i_help-at-middle
    support: 13
    probability: 0.4164
    alternatives: {anything_else-at-sony: 0.0961, time-at-canon: 0.1747, thanks_2-at-canon: 0.1676, coming-at-canon: 0.1452}
    source: compiled
    evidence: [camera-shop-0-001684#5]
  - rule: IF customer canon_eos_have_preset_modes, topic closing_3 THEN say no_not_full_of_preset-at-canon
    support: 13
    probability: 0.3873
    alternatives: {not_really_no-at-canon: 0.149, full_of_preset_modes-at-sony: 0.0596, ll_3-at-canon: 0.2555, thanks_2-at-canon: 0.1486}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer canon_a_dslr, topic closing_3 THEN say dslr_2-at-canon
    support: 23
    probability: 0.5064
    alternatives: {ll_3-at-canon: 0.2927, time-at-canon: 0.1675, coming-at-canon: 0.0173, thanks_2-at-canon: 0.016}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer weigh_a_lot, topic closing_3 THEN say quite_heavy-at-canon
    support: 9
    probability: 0.3706
    alternatives: {not_really_no-at-sony: 0.247, no_it_is_not_quite_heavy-at-sony: 0.1236, no_unfortunately_this_one_quite_heavy-at-sony: 0.1236, time-at-canon: 0.1353}
    source: compiled
    evidence: [camera-shop-0-000021#6, camera-shop-0-000123#9, camera-shop-0-000282#4]
  - rule: IF customer how_many_points, topic closing_3 THEN say equipped_with_many_autofocus_points-at-sony
    support: 13
    probability: 0.471
    alternatives: {equipped_with_many_autofocus_points-at-nikon: 0.0724, not_really_no-at-canon: 0.0724, ll_3-at-canon: 0.2067, thanks_2-at-canon: 0.1774}
    source: compiled
    evidence: [camera-shop-0-000287#13, camera-shop-0-000371#18, camera-shop-0-000408#27]
  - rule: IF customer sony_full_manual_control, topic closing_3 THEN say fully_manual_if_you_want-at-sony
    support: 22
    probability: 0.502
    alternatives: {ll_3-at-canon: 0.4092, time-at-canon: 0.0531, thanks_2-at-canon: 0.0182, coming-at-canon: 0.0174}
    source: compiled
    evidence: [camera-shop-0-000051#5, camera-shop-0-000052#20, camera-shop-0-000460#3]
  - rule: IF customer much_2, topic closing_3 THEN say thanks_2-at-canon
    support: 11
    probability: 0.5234
    alternatives: {coming-at-canon: 0.4455, time-at-canon: 0.0217, ll_3-at-canon: 0.0094}
    source: compiled
    evidence: [camera-shop-0-000536#11, camera-shop-0-001105#34, camera-shop-0-001997#4]
  - rule: IF customer come_in_different_colors_2, topic closing_3 THEN say not_really_no-at-canon
    support: 8
    probability: 0.305
    alternatives: {no_not_available_in_lots-at-canon: 0.2287, no_not_available_in_lots-at-sony: 0.2287, time-at-canon: 0.1569, thanks_2-at-canon: 0.0806}
    source: compiled
    evidence: [camera-shop-0-000010#11, camera-shop-0-000027#4, camera-shop-0-000107#8]
  - rule: IF customer thank_3, topic closing_3 THEN say thanks_2-at-canon
    support: 20
    probability: 0.5262
    alternatives: {coming-at-canon: 0.4477, ll_3-at-canon: 0.0238, time-at-canon: 0.0023}
    source: compiled
    evidence: [camera-shop-0-000119#13, camera-shop-0-000430#15, camera-shop-0-000752#5]
  - rule: IF customer coming_before_a_camera, topic closing_3 THEN say anything_else-at-nikon
    support: 2
    probability: 0.2241
    alternatives: {can_i_help-at-middle: 0.2241, let-at-middle: 0.2241, ll_3-at-canon: 0.2055, thanks_2-at-canon: 0.1221}
    source: compiled
    evidence: [camera-shop-0-000040#3, camera-shop-0-000160#6, camera-shop-0-000176#4]
  - rule: IF customer what_but_nikon, topic closing_3 THEN say can_i_help-at-middle
    support: 10
    probability: 0.7447
    alternatives: {nikon_4-at-nikon: 0.149, time-at-canon: 0.0903, coming-at-canon: 0.0093, thanks_2-at-canon: 0.0067}
    source: compiled
    evidence: [camera-shop-0-000052#1, camera-shop-0-000106#1, camera-shop-0-000194#23]
  - rule: IF customer come_in_red, topic closing_3 THEN say available_in_red-at-nikon
    support: 13
    probability: 0.4203
    alternatives: {not_available_in_red-at-sony: 0.0646, not_really_no-at-sony: 0.0646, ll_3-at-canon: 0.2688, time-at-canon: 0.1816}
    source: compiled
    evidence: [camera-shop-0-000042#6, camera-shop-0-000114#4, camera-shop-0-000176#3]
  - rule: IF customer sony_mirrorless, topic closing_3 THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.6153
    alternatives: {ll_3-at-canon: 0.3113, time-at-canon: 0.0395, thanks_2-at-canon: 0.0175, coming-at-canon: 0.0164}
    source: compiled
    evidence: [camera-shop-0-000044#6, camera-shop-0-000190#12, camera-shop-0-000221#17]
  - rule: IF customer sony_come_in_pink, topic closing_3 THEN say no_it_is_not_available_in_pink-at-sony
    support: 9
    probability: 0.3163
    alternatives: {available_in_pink-at-nikon: 0.1406, no_it_is_not_available_in_pink-at-canon: 0.0703, time-at-canon: 0.2479, ll_3-at-canon: 0.225}
    source: compiled
    evidence: [camera-shop-0-000128#3, camera-shop-0-000195#3, camera-shop-0-000390#4]
  - rule: IF customer nikon_come_colors, topic closing_3 THEN say available_in_lots_of_colors-at-nikon
    support: 18
    probability: 0.5097
    alternatives: {time-at-canon: 0.2686, ll_3-at-canon: 0.1929, coming-at-canon: 0.0159, thanks_2-at-canon: 0.013}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer art_filters_on_that_one, topic closing_3 THEN say not_full_of_artistic_modes-at-canon
    support: 6
    probability: 0.2938
    alternatives: {not_full_of_artistic_modes-at-nikon: 0.2448, not_really_no-at-canon: 0.2448, full_of_artistic_modes-at-sony: 0.0979, time-at-canon: 0.1187}
    source: compiled
    evidence: [camera-shop-0-000140#4, camera-shop-0-000278#11, camera-shop-0-000390#12]
  - rule: IF customer come_in_silver_2, topic closing_3 THEN say no_unfortunately_this_one_is_not_available-at-canon
    support: 7
    probability: 0.5026
    alternatives: {thanks_2-at-canon: 0.2624, coming-at-canon: 0.2232, ll_3-at-canon: 0.0076, time-at-canon: 0.0042}
    source: compiled
    evidence: [camera-shop-0-001953#15]
  - rule: IF customer coolpix_a_dslr, topic closing_3 THEN say no_it_is_not_a_dslr-at-nikon
    support: 13
    probability: 0.4467
    alternatives: {not_really_no-at-nikon: 0.0687, ll_3-at-canon: 0.4131, time-at-canon: 0.0534, thanks_2-at-canon: 0.0182}
    source: compiled
    evidence: [camera-shop-0-000057#8, camera-shop-0-000320#4, camera-shop-0-000425#6]
  - rule: IF customer can_i_get_this_nikon_in_black, topic closing_3 THEN say available_in_black-at-nikon
    support: 12
    probability: 0.5098
    alternatives: {ll_3-at-canon: 0.3198, time-at-canon: 0.1187, thanks_2-at-canon: 0.0264, coming-at-canon: 0.0253}
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want, topic closing_3 THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 8
    probability: 0.2762
    alternatives: {canon_fully_manual_if_you_want-at-canon: 0.2417, ll_3-at-canon: 0.2348, thanks_2-at-canon: 0.1331, coming-at-canon: 0.1143}
    source: compiled
    evidence: [camera-shop-0-000007#27, camera-shop-0-000060#6, camera-shop-0-000238#20]
  - rule: IF customer able_to_do_long_exposures, topic closing_3 THEN say want_the_canon_it_is_able-at-canon
    support: 5
    probability: 0.3214
    alternatives: {want_the_canon_it_is_able-at-sony: 0.3214, able_to_do_long_exposures_2-at-sony: 0.1929, time-at-canon: 0.0963, thanks_2-at-canon: 0.0681}
    source: compiled
    evidence: [camera-shop-0-000004#6, camera-shop-0-000147#7, camera-shop-0-000187#13]
  - rule: IF customer camera_come_in_silver, topic closing_3 THEN say available_in_silver-at-nikon
    support: 7
    probability: 0.3433
    alternatives: {no_unfortunately_this_one_is_not_available-at-canon: 0.2452, available_in_silver-at-sony: 0.0981, coming-at-canon: 0.3048, ll_3-at-canon: 0.0085}
    source: compiled
    evidence: [camera-shop-0-000892#6]
  - rule: IF customer one_that_is_more_quite, topic closing_3 THEN say canon_is_the_one-at-canon
    support: 9
    probability: 0.3251
    alternatives: {want_quite_cheap-at-nikon: 0.1445, sony_is_the_one-at-sony: 0.0722, thanks_2-at-canon: 0.2473, coming-at-canon: 0.2109}
    source: compiled
    evidence: [camera-shop-0-000094#8, camera-shop-0-000184#8, camera-shop-0-000213#13]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic closing_3 THEN say not_a_mirrorless_camera-at-canon
    support: 7
    probability: 0.3839
    alternatives: {not_really_no-at-canon: 0.1645, ll_3-at-canon: 0.3553, time-at-canon: 0.0507, thanks_2-at-canon: 0.0456}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer points, topic closing_3 THEN say can_i_help-at-middle
    support: 7
    probability: 0.391
    alternatives: {thanks_2-at-sony: 0.1117, thanks_2-at-canon: 0.2654, coming-at-canon: 0.2258, ll_3-at-canon: 0.006}
    source: compiled
    evidence: [camera-shop-0-000006#1, camera-shop-0-000012#1, camera-shop-0-000030#1]
  - rule: IF customer what_colors_does_this_canon_come, topic closing_3 THEN say no_not_available_in_lots-at-canon
    support: 9
    probability: 0.3685
    alternatives: {not_really_no-at-canon: 0.1638, ll_3-at-canon: 0.2848, time-at-canon: 0.1339, thanks_2-at-canon: 0.049}
    source: compiled
    evidence: [camera-shop-0-000094#13, camera-shop-0-000192#8, camera-shop-0-000556#20]
  - rule: IF customer white_sony, topic closing_3 THEN say available_in_white-at-sony
    support: 10
    probability: 0.5094
    alternatives: {ll_3-at-canon: 0.2917, time-at-canon: 0.168, coming-at-canon: 0.016, thanks_2-at-canon: 0.0148}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000082#6, camera-shop-0-000088#8]
  - rule: IF customer can_i_control_everything_manually_coolpix, topic closing_3 THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 9
    probability: 0.4581
    alternatives: {not_really_no-at-nikon: 0.1018, ll_3-at-canon: 0.1558, time-at-canon: 0.1523, thanks_2-at-canon: 0.132}
    source: compiled
    evidence: [camera-shop-0-000464#3, camera-shop-0-000504#5, camera-shop-0-000539#7]
  - rule: IF customer can_could_tell_me_about, topic closing_3 THEN say nikon_4-at-nikon
    support: 6
    probability: 0.3069
    alternatives: {sony_3-at-sony: 0.2046, time-at-canon: 0.2384, ll_3-at-canon: 0.2246, coming-at-canon: 0.0255}
    source: compiled
    evidence: [camera-shop-0-000075#7, camera-shop-0-000223#2, camera-shop-0-000595#3]
  - rule: IF customer something_equipped_with_many_autofocus_points, topic closing_3 THEN say equipped_with_many_autofocus_points_sony-at-sony
    support: 5
    probability: 0.3432
    alternatives: {want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon: 0.2059, equipped_with_many_autofocus_points_sony-at-nikon: 0.1373, coming-at-canon: 0.3124, ll_3-at-canon: 0.0012}
    source: compiled
    evidence: [camera-shop-0-001211#10]
  - rule: IF customer point_and_shoot_sony, topic closing_3 THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 10
    probability: 0.4295
    alternatives: {not_really_no-at-sony: 0.0859, ll_3-at-canon: 0.3667, time-at-canon: 0.1015, coming-at-canon: 0.0165}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000605#10, camera-shop-0-000866#7]
  - rule: IF customer purple, topic closing_3 THEN say available_in_purple-at-nikon
    support: 9
    probability: 0.5078
    alternatives: {ll_3-at-canon: 0.3078, time-at-canon: 0.1341, thanks_2-at-canon: 0.0256, coming-at-canon: 0.0247}
    source: compiled
    evidence: [camera-shop-0-000007#41, camera-shop-0-000026#13, camera-shop-0-000112#3]
  - rule: IF customer something_great_at_high_iso_instead, topic closing_3 THEN say canon_is_the_one_that_is_great_at_high_iso-at-canon
    support: 6
    probability: 0.3524
    alternatives: {great_at_high_iso-at-canon: 0.1762, ll_3-at-canon: 0.3329, time-at-canon: 0.082, thanks_2-at-canon: 0.0565}
    source: compiled
    evidence: [camera-shop-0-000452#3, camera-shop-0-000455#4, camera-shop-0-000519#21]
  - rule: IF customer nikon_have_artistic_modes, topic closing_3 THEN say not_full_of_artistic_modes-at-nikon
    support: 8
    probability: 0.6838
    alternatives: {not_really_no-at-nikon: 0.171, time-at-canon: 0.0783, thanks_2-at-canon: 0.0345, coming-at-canon: 0.0324}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer shot_photos_canon, topic closing_3 THEN say thanks_2-at-canon
    support: 3
    probability: 0.5243
    alternatives: {coming-at-canon: 0.4462, ll_3-at-canon: 0.0169, time-at-canon: 0.0126}
    source: compiled
    evidence: [camera-shop-0-000276#8]
  - rule: IF customer nikon_3, topic closing_3 THEN say no_it_is_not_on_the_expensive_side-at-nikon
    support: 5
    probability: 0.3595
    alternatives: {one_is_not_on_the_expensive_side-at-nikon: 0.1438, thanks_2-at-canon: 0.2554, coming-at-canon: 0.2173, ll_3-at-canon: 0.024}
    source: compiled
    evidence: [camera-shop-0-000040#4, camera-shop-0-000257#14, camera-shop-0-000440#3]
  - rule: IF customer one_expensive_side, topic closing_3 THEN say expensive_side-at-canon
    support: 5
    probability: 0.3409
    alternatives: {want_the_canon_it_is_on_the_expensive_side-at-canon: 0.3409, coming-at-canon: 0.3049, ll_3-at-canon: 0.0117, time-at-canon: 0.0017}
    source: compiled
    evidence: [camera-shop-0-000001#7, camera-shop-0-000088#21, camera-shop-0-000464#4]
  - rule: IF customer nikon_mirrorless, topic closing_3 THEN say not_a_mirrorless_camera-at-nikon
    support: 9
    probability: 0.606
    alternatives: {not_really_no-at-nikon: 0.2694, time-at-canon: 0.0676, thanks_2-at-canon: 0.0293, coming-at-canon: 0.0277}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer heavy, topic closing_3 THEN say quite_heavy-at-canon
    support: 5
    probability: 0.6101
    alternatives: {no_unfortunately_this_one_quite_heavy-at-sony: 0.244, time-at-canon: 0.0956, thanks_2-at-canon: 0.0254, coming-at-canon: 0.0249}
    source: compiled
    evidence: [camera-shop-0-000170#7, camera-shop-0-000258#7, camera-shop-0-000680#12]
  - rule: IF customer how_heavy_is_the_canon, topic closing_3 THEN say not_very_light-at-canon
    support: 6
    probability: 0.408
    alternatives: {not_really_no-at-canon: 0.136, ll_3-at-canon: 0.3572, time-at-canon: 0.0586, thanks_2-at-canon: 0.0403}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer canon_have_bulb, topic closing_3 THEN say equipped_with_a_bulb-at-canon
    support: 10
    probability: 0.5031
    alternatives: {ll_3-at-canon: 0.3873, time-at-canon: 0.0643, thanks_2-at-canon: 0.0234, coming-at-canon: 0.0219}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer thank_i_ll_buy, topic closing_3 THEN say ll_3-at-canon
    support: 9
    probability: 0.9133
    alternatives: {time-at-canon: 0.0783, coming-at-canon: 0.0058, thanks_2-at-canon: 0.0026}
    source: compiled
    evidence: [camera-shop-0-000093#13, camera-shop-0-000107#12, camera-shop-0-000809#16]
  - rule: IF customer nikon_bulb, topic closing_3 THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.5018
    alternatives: {time-at-canon: 0.1472, thanks_2-at-canon: 0.129, coming-at-canon: 0.1124, ll_3-at-canon: 0.1096}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer come, topic closing_3 THEN say thanks_2-at-canon
    support: 2
    probability: 0.5321
    alternatives: {coming-at-canon: 0.4527, ll_3-at-canon: 0.0085, time-at-canon: 0.0066}
    source: compiled
    evidence: [camera-shop-0-001010#5, camera-shop-0-001507#21]
  - rule: IF customer thank_which, topic closing_3 THEN say thanks_2-at-canon
    support: 10
    probability: 0.537
    alternatives: {coming-at-canon: 0.4567, ll_3-at-canon: 0.0014, time-at-canon: 0.0004}
    source: compiled
    evidence: [camera-shop-0-001165#15, camera-shop-0-001276#4, camera-shop-0-001457#16]
  - rule: IF customer thank_about, topic closing_3 THEN say thanks_2-at-canon
    support: 4
    probability: 0.3734
    alternatives: {coming-at-canon: 0.3218, time-at-canon: 0.2831, ll_3-at-canon: 0.0216}
    source: compiled
    evidence: [camera-shop-0-000414#15]
  - rule: IF customer one_that_is_more_full_modes, topic closing_3 THEN say sony_is_the_one_that_is_full_modes-at-sony
    support: 6
    probability: 0.5099
    alternatives: {thanks_2-at-canon: 0.2335, coming-at-canon: 0.1986, ll_3-at-canon: 0.0352, time-at-canon: 0.0229}
    source: compiled
    evidence: [camera-shop-0-000194#12, camera-shop-0-000448#10, camera-shop-0-000581#18]
  - rule: IF customer camera_expensive, topic closing_3 THEN say expensive_side-at-canon
    support: 6
    probability: 0.5015
    alternatives: {time-at-canon: 0.2459, thanks_2-at-canon: 0.1054, coming-at-canon: 0.0936, ll_3-at-canon: 0.0536}
    source: compiled
    evidence: [camera-shop-0-000061#5, camera-shop-0-000331#25, camera-shop-0-000404#17]
  - rule: IF customer sony_have_a_full_frame_sensor, topic closing_3 THEN say not_a_full_frame_camera-at-sony
    support: 7
    probability: 0.401
    alternatives: {not_really_no-at-sony: 0.1145, ll_3-at-canon: 0.3879, time-at-canon: 0.0756, thanks_2-at-canon: 0.021}
    source: compiled
    evidence: [camera-shop-0-000428#5, camera-shop-0-000546#3, camera-shop-0-000712#11]
  - rule: IF customer eos_cheap, topic closing_3 THEN say not_quite_cheap-at-canon
    support: 5
    probability: 0.5275
    alternatives: {ll_3-at-canon: 0.2382, thanks_2-at-canon: 0.1153, coming-at-canon: 0.0988, time-at-canon: 0.0201}
    source: compiled
    evidence: [camera-shop-0-000025#11, camera-shop-0-000429#4, camera-shop-0-000682#8]
  - rule: IF customer nikon_coolpix_come_in_pink, topic closing_3 THEN say available_in_pink-at-nikon
    support: 8
    probability: 0.5072
    alternatives: {ll_3-at-canon: 0.272, time-at-canon: 0.1951, coming-at-canon: 0.0139, thanks_2-at-canon: 0.0118}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer you, topic closing_3 THEN say thanks_2-at-canon
    support: 3
    probability: 0.537
    alternatives: {coming-at-canon: 0.4567, ll_3-at-canon: 0.0029, time-at-canon: 0.0016}
    source: compiled
    evidence: [camera-shop-0-000508#1, camera-shop-0-001118#8, camera-shop-0-001132#8]
  - rule: IF customer canon_eos_pricey, topic closing_3 THEN say expensive_side-at-canon
    support: 7
    probability: 0.5093
    alternatives: {ll_3-at-canon: 0.3774, thanks_2-at-canon: 0.043, coming-at-canon: 0.0382, time-at-canon: 0.0322}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000105#21, camera-shop-0-000750#5]
  - rule: IF customer camera_come_in_red, topic closing_3 THEN say not_available_in_red-at-sony
    support: 3
    probability: 0.5102
    alternatives: {ll_3-at-canon: 0.2772, time-at-canon: 0.1273, thanks_2-at-canon: 0.0447, coming-at-canon: 0.0408}
    source: compiled
    evidence: [camera-shop-0-000038#8, camera-shop-0-000674#8, camera-shop-0-000995#12]
  - rule: IF customer everything, topic closing_3 THEN say thanks_2-at-canon
    support: 2
    probability: 0.4146
    alternatives: {coming-at-canon: 0.3558, time-at-canon: 0.2111, ll_3-at-canon: 0.0186}
    source: compiled
    evidence: [camera-shop-0-000255#9]
  - rule: IF customer how_much_is_this_canon, topic closing_3 THEN say not_really_no-at-canon
    support: 5
    probability: 0.5122
    alternatives: {ll_3-at-canon: 0.2876, thanks_2-at-canon: 0.0713, time-at-canon: 0.0665, coming-at-canon: 0.0625}
    source: compiled
    evidence: [camera-shop-0-000042#9, camera-shop-0-000849#5, camera-shop-0-001438#1]
  - rule: IF customer point_any_shoot, topic closing_3 THEN say point_and_shoot_camera-at-nikon
    support: 3
    probability: 0.5067
    alternatives: {ll_3-at-canon: 0.3981, time-at-canon: 0.0741, coming-at-canon: 0.0109, thanks_2-at-canon: 0.0103}
    source: compiled
    evidence: [camera-shop-0-000816#11, camera-shop-0-001520#20, camera-shop-0-001534#4]
  - rule: IF customer can_this_do_dog_exposure, topic closing_3 THEN say able_to_do_long_exposures_2-at-sony
    support: 2
    probability: 0.5033
    alternatives: {ll_3-at-canon: 0.4177, time-at-canon: 0.0514, thanks_2-at-canon: 0.0139, coming-at-canon: 0.0137}
    source: compiled
    evidence: [camera-shop-0-000066#8, camera-shop-0-000556#8, camera-shop-0-000926#1]
  - rule: IF customer thank_you_everyday_much, topic closing_3 THEN say thanks_2-at-canon
    support: 3
    probability: 0.5312
    alternatives: {coming-at-canon: 0.4518, time-at-canon: 0.0018, ll_3-at-canon: 0.0014}
    source: compiled
    evidence: [camera-shop-0-000590#14, camera-shop-0-001288#7, camera-shop-0-001350#19]
  - rule: IF customer ll_think_over, topic closing_3 THEN say time-at-canon
    support: 5
    probability: 0.9198
    alternatives: {ll_3-at-canon: 0.0652, coming-at-canon: 0.0143, thanks_2-at-canon: 0.0007}
    source: compiled
    evidence: [camera-shop-0-000028#17, camera-shop-0-000414#14, camera-shop-0-001286#17]
  - rule: IF customer sony_come_in_black, topic closing_3 THEN say available_in_black-at-sony
    support: 5
    probability: 0.5101
    alternatives: {ll_3-at-canon: 0.2534, time-at-canon: 0.1755, thanks_2-at-canon: 0.031, coming-at-canon: 0.03}
    source: compiled
    evidence: [camera-shop-0-000086#19, camera-shop-0-000134#2, camera-shop-0-000194#21]
  - rule: IF silence, topic closing_3 THEN say wait-at-counter
    support: 4387
    probability: 0.6743
    alternatives: {time-at-canon: 0.0031, thanks_2-at-canon: 0.0029, ll_3-at-canon: 0.0026, coming-at-canon: 0.0025}
    source: compiled
    evidence: [camera-shop-0-000001#11, camera-shop-0-000008#11, camera-shop-0-000009#14]
  - rule: IF unknown, topic closing_3 THEN say thanks_2-at-canon
    support: 138
    probability: 0.3103
    alternatives: {coming-at-canon: 0.2682, time-at-canon: 0.2564, ll_3-at-canon: 0.1615}
    source: compiled
    evidence: [camera-shop-0-000024#7, camera-shop-0-000033#3, camera-shop-0-000061#6]
  # topic closing_2
  - rule: IF customer family_pictures, topic closing_2 THEN say let-at-middle
    support: 683
    probability: 0.3711
    alternatives: {let-at-counter: 0.1027, ll_3-at-nikon: 0.2109, thanks_2-at-nikon: 0.2019, time-at-nikon: 0.1135}
    source: compiled
    evidence: [camera-shop-0-000189#5, camera-shop-0-000189#6, camera-shop-0-000369#1]
  - rule: IF customer thank, topic closing_2 THEN say thanks_2-at-nikon
    support: 1129
    probability: 0.6411
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3455, ll_3-at-nikon: 0.002, time-at-nikon: 0.0013}
    source: compiled
    evidence: [camera-shop-0-000002#11, camera-shop-0-000003#5, camera-shop-0-000005#16]
  - rule: IF customer hi_or_hello, topic closing_2 THEN say can_i_help-at-middle
    support: 1069
    probability: 0.4854
    alternatives: {time-at-nikon: 0.2132, ll_3-at-nikon: 0.1309, thanks_2-at-nikon: 0.1106, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0599}
    source: compiled
    evidence: [camera-shop-0-000180#6, camera-shop-0-000191#5, camera-shop-0-000380#7]
  - rule: IF customer think_about, topic closing_2 THEN say time-at-nikon
    support: 715
    probability: 0.9041
    alternatives: {ll_3-at-nikon: 0.0772, thanks_2-at-nikon: 0.0111, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0077}
    source: compiled
    evidence: [camera-shop-0-000005#15, camera-shop-0-000020#4, camera-shop-0-000045#20]
  - rule: IF customer huh_or_see, topic closing_2 THEN say anything_else-at-canon
    support: 200
    probability: 0.2236
    alternatives: {anything_else-at-sony: 0.2046, anything_else-at-nikon: 0.2002, ll_3-at-nikon: 0.203, thanks_2-at-nikon: 0.1687}
    source: compiled
    evidence: [camera-shop-0-000319#5, camera-shop-0-000370#5, camera-shop-0-000975#5]
  - rule: IF customer camera, topic closing_2 THEN say nikon_the_sony-at-middle
    support: 376
    probability: 0.3962
    alternatives: {nikon_the_sony-at-counter: 0.1201, time-at-nikon: 0.2825, thanks_2-at-nikon: 0.1303, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0709}
    source: compiled
    evidence: [camera-shop-0-000000#2, camera-shop-0-000002#3, camera-shop-0-000006#3]
  - rule: IF customer about_the_nikon, topic closing_2 THEN say nikon_4-at-nikon
    support: 277
    probability: 0.462
    alternatives: {time-at-nikon: 0.2728, ll_3-at-nikon: 0.1916, thanks_2-at-nikon: 0.0475, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0261}
    source: compiled
    evidence: [camera-shop-0-001764#5, camera-shop-0-001776#9]
  - rule: IF customer tell_me_about, topic closing_2 THEN say canon_it_is_a_great_camera-at-canon
    support: 287
    probability: 0.4695
    alternatives: {ll_3-at-nikon: 0.2228, time-at-nikon: 0.1941, thanks_2-at-nikon: 0.0736, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.04}
    source: compiled
    evidence: [camera-shop-0-000000#3, camera-shop-0-000028#15, camera-shop-0-000029#2]
  - rule: IF customer about_the_sony, topic closing_2 THEN say sony_3-at-sony
    support: 249
    probability: 0.4692
    alternatives: {ll_3-at-nikon: 0.2437, time-at-nikon: 0.2063, thanks_2-at-nikon: 0.0523, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0285}
    source: compiled
    evidence: [camera-shop-0-000001#6, camera-shop-0-000004#8, camera-shop-0-000008#4]
  - rule: IF customer point_and_shoot, topic closing_2 THEN say point_and_shoot_camera-at-nikon
    support: 71
    probability: 0.243
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-sony: 0.2362, no_it_is_not_a_point_and_shoot_camera-at-canon: 0.1574, not_really_no-at-sony: 0.1404, time-at-nikon: 0.223}
    source: compiled
    evidence: [camera-shop-0-000002#8, camera-shop-0-000007#9, camera-shop-0-000007#14]
  - rule: IF customer how_autofocus, topic closing_2 THEN say equipped_with_many_autofocus_points-at-nikon
    support: 68
    probability: 0.2444
    alternatives: {not_equipped_with_many_autofocus_points-at-canon: 0.2229, equipped_with_many_autofocus_points-at-sony: 0.2121, not_really_no-at-canon: 0.1546, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.166}
    source: compiled
    evidence: [camera-shop-0-000004#4, camera-shop-0-000005#10, camera-shop-0-000007#13]
  - rule: IF customer retouch, topic closing_2 THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 64
    probability: 0.2584
    alternatives: {no_not_equipped_with_glamour_retouch-at-canon: 0.2059, no_not_equipped_with_glamour_retouch-at-sony: 0.2019, not_really_no-at-canon: 0.1252, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2087}
    source: compiled
    evidence: [camera-shop-0-000833#36, camera-shop-0-001083#9, camera-shop-0-001612#4]
  - rule: IF customer expensive_or_frame, topic closing_2 THEN say thanks_2-at-nikon
    support: 15
    probability: 0.4189
    alternatives: {ll_3-at-nikon: 0.2392, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2261, time-at-nikon: 0.1158}
    source: compiled
    evidence: [camera-shop-0-000003#4, camera-shop-0-000615#10, camera-shop-0-001171#11]
  - rule: IF customer how_is_the_iso, topic closing_2 THEN say great_at_high_iso-at-canon
    support: 63
    probability: 0.3208
    alternatives: {not_great_at_high_iso-at-sony: 0.1986, not_great_at_high_iso-at-nikon: 0.1527, not_really_no-at-sony: 0.1324, thanks_2-at-nikon: 0.1955}
    source: compiled
    evidence: [camera-shop-0-000419#10, camera-shop-0-001564#6]
  - rule: IF customer ll, topic closing_2 THEN say ll_3-at-nikon
    support: 164
    probability: 0.9027
    alternatives: {time-at-nikon: 0.0778, thanks_2-at-nikon: 0.0128, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0066}
    source: compiled
    evidence: [camera-shop-0-000071#8, camera-shop-0-000569#6, camera-shop-0-000724#12]
  - rule: IF customer thank_would_or_high_or_osaka, topic closing_2 THEN say thanks_2-at-nikon
    support: 19
    probability: 0.3443
    alternatives: {time-at-nikon: 0.3437, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1861, ll_3-at-nikon: 0.118}
    source: compiled
    evidence: [camera-shop-0-000017#2, camera-shop-0-000456#10, camera-shop-0-000631#3]
  - rule: IF customer ll_2, topic closing_2 THEN say ll_3-at-nikon
    support: 175
    probability: 0.9072
    alternatives: {time-at-nikon: 0.0794, thanks_2-at-nikon: 0.0089, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0045}
    source: compiled
    evidence: [camera-shop-0-000002#10, camera-shop-0-000021#12, camera-shop-0-000026#15]
  - rule: IF customer artistic_modes, topic closing_2 THEN say not_full_of_artistic_modes-at-nikon
    support: 53
    probability: 0.3169
    alternatives: {full_of_artistic_modes-at-sony: 0.2092, not_full_of_artistic_modes-at-canon: 0.1853, not_really_no-at-canon: 0.1255, time-at-nikon: 0.163}
    source: compiled
    evidence: [camera-shop-0-000001#8, camera-shop-0-000007#34, camera-shop-0-000014#4]
  - rule: IF customer having_a_look_around, topic closing_2 THEN say let_me_know-at-middle
    support: 105
    probability: 0.3851
    alternatives: {let_me_know-at-counter: 0.0843, thanks_2-at-nikon: 0.3395, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1831, ll_3-at-nikon: 0.0079}
    source: compiled
    evidence: [camera-shop-0-001656#5]
  - rule: IF customer excuse_or_snapshots, topic closing_2 THEN say thanks_2-at-nikon
    support: 10
    probability: 0.4394
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2371, ll_3-at-nikon: 0.208, time-at-nikon: 0.1155}
    source: compiled
    evidence: [camera-shop-0-000114#10, camera-shop-0-001068#9, camera-shop-0-001883#18]
  - rule: IF customer can_long_exposure, topic closing_2 THEN say no_it_is_not_able-at-nikon
    support: 49
    probability: 0.2824
    alternatives: {able_to_do_long_exposures_2-at-sony: 0.2594, able_to_do_long_exposures_2-at-canon: 0.2363, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1804, time-at-nikon: 0.0415}
    source: compiled
    evidence: [camera-shop-0-000028#9, camera-shop-0-000044#4, camera-shop-0-000058#9]
  - rule: IF customer come_in_purple, topic closing_2 THEN say available_in_purple-at-nikon
    support: 38
    probability: 0.2452
    alternatives: {not_available_in_purple-at-canon: 0.2452, not_available_in_purple-at-sony: 0.2, not_really_no-at-sony: 0.1161, ll_3-at-nikon: 0.0949}
    source: compiled
    evidence: [camera-shop-0-000231#3, camera-shop-0-000238#17, camera-shop-0-001490#10]
  - rule: IF customer idea_yet_or_hard_to_say, topic closing_2 THEN say thanks_2-at-nikon
    support: 10
    probability: 0.3637
    alternatives: {ll_3-at-nikon: 0.2181, time-at-nikon: 0.2218, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1964}
    source: compiled
    evidence: [camera-shop-0-000307#8, camera-shop-0-000678#6, camera-shop-0-000758#8]
  - rule: IF customer buy, topic closing_2 THEN say ll_3-at-nikon
    support: 132
    probability: 0.9145
    alternatives: {time-at-nikon: 0.0768, thanks_2-at-nikon: 0.0058, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0029}
    source: compiled
    evidence: [camera-shop-0-001375#10, camera-shop-0-001959#8]
  - rule: IF customer one_or_weigh_a_lot, topic closing_2 THEN say not_really_no-at-nikon
    support: 48
    probability: 0.318
    alternatives: {no_it_is_not_quite_heavy-at-nikon: 0.0928, thanks_2-at-nikon: 0.2811, ll_3-at-nikon: 0.1554, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1527}
    source: compiled
    evidence: [camera-shop-0-000699#5]
  - rule: IF customer preset_modes, topic closing_2 THEN say full_of_preset_modes-at-sony
    support: 45
    probability: 0.294
    alternatives: {full_of_preset_modes-at-nikon: 0.281, not_really_no-at-canon: 0.1111, no_not_full_of_preset-at-canon: 0.1046, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2094}
    source: compiled
    evidence: [camera-shop-0-000006#6, camera-shop-0-000026#5, camera-shop-0-000049#6]
  - rule: IF customer full_manual_control, topic closing_2 THEN say fully_manual_if_you_want-at-canon
    support: 45
    probability: 0.3169
    alternatives: {no_not_fully_manual_if_you_want-at-nikon: 0.3099, fully_manual_if_you_want-at-sony: 0.2676, thanks_2-at-nikon: 0.0525, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0301}
    source: compiled
    evidence: [camera-shop-0-000005#14, camera-shop-0-000013#4, camera-shop-0-000016#10]
  - rule: IF customer come_in_pink, topic closing_2 THEN say available_in_pink-at-nikon
    support: 38
    probability: 0.2804
    alternatives: {no_it_is_not_available_in_pink-at-canon: 0.2214, no_it_is_not_available_in_pink-at-sony: 0.1771, not_really_no-at-sony: 0.1107, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2103}
    source: compiled
    evidence: [camera-shop-0-000007#21, camera-shop-0-000029#9, camera-shop-0-000045#10]
  - rule: IF customer scene_modes, topic closing_2 THEN say no_not_full_of_preset-at-canon
    support: 45
    probability: 0.2902
    alternatives: {full_of_preset_modes-at-sony: 0.2128, full_of_preset_modes-at-nikon: 0.2064, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2405, ll_3-at-nikon: 0.0501}
    source: compiled
    evidence: [camera-shop-0-000007#20, camera-shop-0-000022#23, camera-shop-0-000028#5]
  - rule: IF customer red, topic closing_2 THEN say not_available_in_red-at-canon
    support: 27
    probability: 0.25
    alternatives: {available_in_red-at-nikon: 0.2222, not_available_in_red-at-sony: 0.2222, not_really_no-at-canon: 0.1389, thanks_2-at-nikon: 0.0828}
    source: compiled
    evidence: [camera-shop-0-000007#32, camera-shop-0-000042#17, camera-shop-0-000049#17]
  - rule: IF customer silver_one, topic closing_2 THEN say available_in_silver-at-sony
    support: 34
    probability: 0.2252
    alternatives: {available_in_silver-at-nikon: 0.1987, no_unfortunately_this_one_is_not_available-at-canon: 0.1656, ll_3-at-nikon: 0.2231, thanks_2-at-nikon: 0.1874}
    source: compiled
    evidence: [camera-shop-0-000007#8, camera-shop-0-000007#26, camera-shop-0-000022#21]
  - rule: IF customer full_frame_sensor, topic closing_2 THEN say not_a_full_frame_camera-at-sony
    support: 36
    probability: 0.3105
    alternatives: {not_a_full_frame_camera-at-nikon: 0.1811, full_frame_camera-at-canon: 0.1552, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2165, ll_3-at-nikon: 0.1366}
    source: compiled
    evidence: [camera-shop-0-000029#4, camera-shop-0-000039#6, camera-shop-0-000049#16]
  - rule: IF customer come_in_white, topic closing_2 THEN say not_available_in_white-at-nikon
    support: 32
    probability: 0.3441
    alternatives: {not_available_in_white-at-canon: 0.1935, available_in_white-at-sony: 0.172, not_really_no-at-canon: 0.1183, thanks_2-at-nikon: 0.0954}
    source: compiled
    evidence: [camera-shop-0-000029#11, camera-shop-0-000045#14, camera-shop-0-000108#3]
  - rule: IF customer manual_control, topic closing_2 THEN say fully_manual_if_you_want-at-sony
    support: 35
    probability: 0.3316
    alternatives: {fully_manual_if_you_want-at-canon: 0.2274, not_really_no-at-nikon: 0.2274, no_not_fully_manual_if_you_want-at-nikon: 0.1042, time-at-nikon: 0.1094}
    source: compiled
    evidence: [camera-shop-0-000005#6, camera-shop-0-000049#4, camera-shop-0-000091#6]
  - rule: IF customer canon_eos, topic closing_2 THEN say expensive_side-at-canon
    support: 12
    probability: 0.3636
    alternatives: {available_in_black-at-canon: 0.1515, thanks_2-at-nikon: 0.1982, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1094, time-at-nikon: 0.0825}
    source: compiled
    evidence: [camera-shop-0-000002#7, camera-shop-0-000094#10, camera-shop-0-000094#12]
  - rule: IF customer how_heavy, topic closing_2 THEN say light_2-at-sony
    support: 30
    probability: 0.3261
    alternatives: {light_2-at-nikon: 0.2391, not_really_no-at-canon: 0.1522, not_very_light-at-canon: 0.1196, time-at-nikon: 0.1594}
    source: compiled
    evidence: [camera-shop-0-000005#12, camera-shop-0-000022#28, camera-shop-0-000052#15]
  - rule: IF customer dslr_camera, topic closing_2 THEN say no_it_is_not_a_dslr-at-sony
    support: 20
    probability: 0.2439
    alternatives: {not_really_no-at-sony: 0.2317, no_it_is_not_a_dslr-at-nikon: 0.2073, dslr_2-at-canon: 0.1707, thanks_2-at-nikon: 0.1047}
    source: compiled
    evidence: [camera-shop-0-000007#31, camera-shop-0-000010#9, camera-shop-0-000052#8]
  - rule: IF customer sony, topic closing_2 THEN say not_really_no-at-sony
    support: 10
    probability: 0.2623
    alternatives: {no_not_equipped_with_glamour_retouch-at-sony: 0.236, thanks_2-at-nikon: 0.2414, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1307, time-at-nikon: 0.1297}
    source: compiled
    evidence: [camera-shop-0-000009#11, camera-shop-0-000010#5, camera-shop-0-000099#7]
  - rule: IF customer modes, topic closing_2 THEN say not_really_no-at-canon
    support: 34
    probability: 0.4359
    alternatives: {full_of_preset_modes-at-nikon: 0.1795, full_of_preset_modes-at-sony: 0.1154, no_not_full_of_preset-at-canon: 0.1026, time-at-nikon: 0.1115}
    source: compiled
    evidence: [camera-shop-0-000001#5, camera-shop-0-000029#3, camera-shop-0-000077#16]
  - rule: IF customer how_much, topic closing_2 THEN say quite_cheap-at-nikon
    support: 21
    probability: 0.2617
    alternatives: {not_quite_cheap-at-canon: 0.1869, quite_cheap-at-sony: 0.1744, not_really_no-at-canon: 0.1495, thanks_2-at-nikon: 0.2274}
    source: compiled
    evidence: [camera-shop-0-000289#5, camera-shop-0-000292#4]
  - rule: IF customer black, topic closing_2 THEN say available_in_black-at-canon
    support: 34
    probability: 0.3134
    alternatives: {available_in_black-at-nikon: 0.2673, available_in_black-at-sony: 0.1382, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2144, ll_3-at-nikon: 0.0666}
    source: compiled
    evidence: [camera-shop-0-000668#6]
  - rule: IF customer how_much_2, topic closing_2 THEN say quite_cheap-at-sony
    support: 29
    probability: 0.2799
    alternatives: {not_quite_cheap-at-canon: 0.1834, not_really_no-at-canon: 0.1544, quite_cheap-at-nikon: 0.1448, thanks_2-at-nikon: 0.2375}
    source: compiled
    evidence: [camera-shop-0-000021#11, camera-shop-0-000048#4, camera-shop-0-000079#14]
  - rule: IF customer mirrorless, topic closing_2 THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.2356
    alternatives: {not_a_mirrorless_camera-at-nikon: 0.2232, not_a_mirrorless_camera-at-canon: 0.186, not_really_no-at-canon: 0.1488, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2064}
    source: compiled
    evidence: [camera-shop-0-001192#36]
  - rule: IF customer pricey, topic closing_2 THEN say expensive_side-at-canon
    support: 21
    probability: 0.3231
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.2, one_is_not_on_the_expensive_side-at-sony: 0.1385, no_it_is_not_on_the_expensive_side-at-sony: 0.1231, ll_3-at-nikon: 0.2145}
    source: compiled
    evidence: [camera-shop-0-000007#30, camera-shop-0-000042#15, camera-shop-0-000077#14]
  - rule: IF customer full_frame, topic closing_2 THEN say full_frame_camera-at-canon
    support: 22
    probability: 0.2988
    alternatives: {not_a_full_frame_camera-at-nikon: 0.1766, not_really_no-at-nikon: 0.1766, not_a_full_frame_camera-at-sony: 0.1086, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2394}
    source: compiled
    evidence: [camera-shop-0-000818#4]
  - rule: IF customer high_iso, topic closing_2 THEN say not_great_at_high_iso-at-sony
    support: 26
    probability: 0.3859
    alternatives: {not_really_no-at-sony: 0.1633, great_at_high_iso-at-canon: 0.1336, not_great_at_high_iso-at-nikon: 0.1336, time-at-nikon: 0.1837}
    source: compiled
    evidence: [camera-shop-0-000005#8, camera-shop-0-000007#7, camera-shop-0-000053#9]
  - rule: IF customer control_manually_on_the_canon, topic closing_2 THEN say fully_manual_if_you_want-at-canon
    support: 40
    probability: 0.6621
    alternatives: {fully_manual_if_you_want-at-sony: 0.1821, time-at-nikon: 0.0988, thanks_2-at-nikon: 0.0364, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0206}
    source: compiled
    evidence: [camera-shop-0-000025#9, camera-shop-0-000027#2, camera-shop-0-000037#7]
  - rule: IF customer modes_on_the_nikon, topic closing_2 THEN say full_of_preset_modes-at-nikon
    support: 57
    probability: 0.5022
    alternatives: {ll_3-at-nikon: 0.4046, time-at-nikon: 0.0595, thanks_2-at-nikon: 0.0216, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0121}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer come_in_different_colors, topic closing_2 THEN say available_in_lots_of_colors-at-nikon
    support: 22
    probability: 0.3253
    alternatives: {no_not_available_in_lots-at-canon: 0.1626, no_not_available_in_lots-at-sony: 0.1182, not_really_no-at-canon: 0.0887, ll_3-at-nikon: 0.3051}
    source: compiled
    evidence: [camera-shop-0-000025#3, camera-shop-0-000042#7, camera-shop-0-000067#4]
  - rule: IF customer nikon_a_point_and_shoot, topic closing_2 THEN say point_and_shoot_camera-at-nikon
    support: 53
    probability: 0.4934
    alternatives: {ll_3-at-nikon: 0.3598, time-at-nikon: 0.0992, thanks_2-at-nikon: 0.0297, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0179}
    source: compiled
    evidence: [camera-shop-0-000007#24, camera-shop-0-000025#8, camera-shop-0-000054#5]
  - rule: IF customer modes_on_the_sony, topic closing_2 THEN say full_of_preset_modes-at-sony
    support: 47
    probability: 0.4635
    alternatives: {ll_3-at-nikon: 0.394, time-at-nikon: 0.0729, thanks_2-at-nikon: 0.0447, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0249}
    source: compiled
    evidence: [camera-shop-0-000069#4, camera-shop-0-000082#7, camera-shop-0-000137#2]
  - rule: IF customer iso_on_this_canon, topic closing_2 THEN say great_at_high_iso-at-canon
    support: 48
    probability: 0.492
    alternatives: {ll_3-at-nikon: 0.3903, time-at-nikon: 0.0475, thanks_2-at-nikon: 0.0452, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.025}
    source: compiled
    evidence: [camera-shop-0-000019#2, camera-shop-0-000039#3, camera-shop-0-000045#8]
  - rule: IF customer can_long_exposure_canon, topic closing_2 THEN say able_to_do_long_exposures_2-at-canon
    support: 40
    probability: 0.461
    alternatives: {ll_3-at-nikon: 0.3912, thanks_2-at-nikon: 0.0696, time-at-nikon: 0.0403, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0378}
    source: compiled
    evidence: [camera-shop-0-000049#8, camera-shop-0-000102#6, camera-shop-0-000117#11]
  - rule: IF customer one, topic closing_2 THEN say not_full_of_artistic_modes-at-canon
    support: 12
    probability: 0.2667
    alternatives: {full_of_artistic_modes-at-sony: 0.2444, not_really_no-at-canon: 0.1778, not_full_of_artistic_modes-at-nikon: 0.1333, ll_3-at-nikon: 0.1744}
    source: compiled
    evidence: [camera-shop-0-000079#4, camera-shop-0-000130#5, camera-shop-0-000187#16]
  - rule: IF customer light, topic closing_2 THEN say not_very_light-at-canon
    support: 19
    probability: 0.4479
    alternatives: {not_really_no-at-canon: 0.1886, light_2-at-nikon: 0.1179, light_2-at-sony: 0.1179, time-at-nikon: 0.1278}
    source: compiled
    evidence: [camera-shop-0-000002#5, camera-shop-0-000038#9, camera-shop-0-000061#3]
  - rule: IF customer can_this_do_bulb, topic closing_2 THEN say equipped_with_a_bulb-at-canon
    support: 21
    probability: 0.3816
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1635, not_really_no-at-sony: 0.1635, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.1272, time-at-nikon: 0.1641}
    source: compiled
    evidence: [camera-shop-0-000011#4, camera-shop-0-000144#26, camera-shop-0-000177#12]
  - rule: IF customer iso_on_the_nikon, topic closing_2 THEN say not_great_at_high_iso-at-nikon
    support: 39
    probability: 0.3872
    alternatives: {not_really_no-at-nikon: 0.1191, ll_3-at-nikon: 0.2878, time-at-nikon: 0.1902, thanks_2-at-nikon: 0.0156}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer can_it_do_long_exposure, topic closing_2 THEN say able_to_do_long_exposures_2-at-sony
    support: 35
    probability: 0.4677
    alternatives: {ll_3-at-nikon: 0.4203, time-at-nikon: 0.0633, thanks_2-at-nikon: 0.0316, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0171}
    source: compiled
    evidence: [camera-shop-0-000002#4, camera-shop-0-000005#3, camera-shop-0-000097#5]
  - rule: IF customer black_2, topic closing_2 THEN say available_in_black-at-sony
    support: 18
    probability: 0.3278
    alternatives: {available_in_black-at-canon: 0.1275, available_in_black-at-nikon: 0.0728, ll_3-at-nikon: 0.3049, time-at-nikon: 0.1669}
    source: compiled
    evidence: [camera-shop-0-000005#11, camera-shop-0-000031#10, camera-shop-0-000066#7]
  - rule: IF customer one_of_those_mirrorless_cameras, topic closing_2 THEN say mirrorless_camera-at-sony
    support: 17
    probability: 0.3522
    alternatives: {not_really_no-at-nikon: 0.2279, not_a_mirrorless_camera-at-nikon: 0.1036, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2065, ll_3-at-nikon: 0.1098}
    source: compiled
    evidence: [camera-shop-0-000006#10, camera-shop-0-000009#8, camera-shop-0-000022#12]
  - rule: IF customer how_autofocus_on_the_nikon, topic closing_2 THEN say equipped_with_many_autofocus_points-at-nikon
    support: 40
    probability: 0.4899
    alternatives: {ll_3-at-nikon: 0.3759, time-at-nikon: 0.0541, thanks_2-at-nikon: 0.0517, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0284}
    source: compiled
    evidence: [camera-shop-0-000000#4, camera-shop-0-000115#4, camera-shop-0-000118#3]
  - rule: IF customer tell_about, topic closing_2 THEN say nikon_4-at-nikon
    support: 13
    probability: 0.4342
    alternatives: {canon_it_is_a_great_camera-at-canon: 0.2004, sony_3-at-sony: 0.1001, ll_3-at-nikon: 0.157, thanks_2-at-nikon: 0.1083}
    source: compiled
    evidence: [camera-shop-0-001177#10, camera-shop-0-001871#6]
  - rule: IF customer what_colors_come, topic closing_2 THEN say no_not_available_in_lots-at-sony
    support: 13
    probability: 0.2623
    alternatives: {not_really_no-at-sony: 0.222, available_in_lots_of_colors-at-nikon: 0.1816, no_not_available_in_lots-at-canon: 0.0807, time-at-nikon: 0.2534}
    source: compiled
    evidence: [camera-shop-0-000048#6, camera-shop-0-000088#15, camera-shop-0-000105#14]
  - rule: IF customer alpha, topic closing_2 THEN say full_of_artistic_modes-at-sony
    support: 28
    probability: 0.4779
    alternatives: {thanks_2-at-nikon: 0.3275, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1766, ll_3-at-nikon: 0.0155, time-at-nikon: 0.0026}
    source: compiled
    evidence: [camera-shop-0-000016#9, camera-shop-0-000086#5, camera-shop-0-000086#14]
  - rule: IF customer one_that_is_more_available, topic closing_2 THEN say sony_it_is_available-at-sony
    support: 20
    probability: 0.3018
    alternatives: {nikon_it_is_available-at-nikon: 0.166, thanks_2-at-nikon: 0.2831, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1586, ll_3-at-nikon: 0.0904}
    source: compiled
    evidence: [camera-shop-0-000025#4, camera-shop-0-000077#19, camera-shop-0-000223#4]
  - rule: IF customer nikon_retouching, topic closing_2 THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 35
    probability: 0.488
    alternatives: {ll_3-at-nikon: 0.3608, time-at-nikon: 0.0618, thanks_2-at-nikon: 0.058, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0314}
    source: compiled
    evidence: [camera-shop-0-000056#7, camera-shop-0-000197#12, camera-shop-0-000199#4]
  - rule: IF customer full_frame_canon, topic closing_2 THEN say full_frame_camera-at-canon
    support: 31
    probability: 0.5023
    alternatives: {ll_3-at-nikon: 0.2189, thanks_2-at-nikon: 0.1483, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0807, time-at-nikon: 0.0499}
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer tell_me_about_2, topic closing_2 THEN say sony_3-at-sony
    support: 15
    probability: 0.3978
    alternatives: {canon_it_is_a_great_camera-at-canon: 0.1856, nikon_4-at-nikon: 0.1591, time-at-nikon: 0.2426, thanks_2-at-nikon: 0.0149}
    source: compiled
    evidence: [camera-shop-0-000067#3, camera-shop-0-000080#7, camera-shop-0-000148#4]
  - rule: IF customer canon, topic closing_2 THEN say not_full_of_artistic_modes-at-canon
    support: 29
    probability: 0.4283
    alternatives: {not_really_no-at-canon: 0.0886, ll_3-at-nikon: 0.3578, time-at-nikon: 0.0757, thanks_2-at-nikon: 0.0497}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer nikon_2, topic closing_2 THEN say quite_cheap-at-nikon
    support: 26
    probability: 0.5043
    alternatives: {thanks_2-at-nikon: 0.297, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1603, ll_3-at-nikon: 0.0341, time-at-nikon: 0.0043}
    source: compiled
    evidence: [camera-shop-0-000081#3, camera-shop-0-000136#3, camera-shop-0-000158#4]
  - rule: IF customer black_camera, topic closing_2 THEN say available_in_black-at-nikon
    support: 8
    probability: 0.25
    alternatives: {available_in_black-at-canon: 0.1562, available_in_black-at-sony: 0.1562, available_in_red-at-nikon: 0.1562, thanks_2-at-nikon: 0.0732}
    source: compiled
    evidence: [camera-shop-0-000002#6, camera-shop-0-000007#12, camera-shop-0-000194#13]
  - rule: IF customer how_much_3, topic closing_2 THEN say quite_cheap-at-sony
    support: 32
    probability: 0.5071
    alternatives: {thanks_2-at-nikon: 0.1785, ll_3-at-nikon: 0.1694, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0965, time-at-nikon: 0.0484}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_easy_to_just_point, topic closing_2 THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 25
    probability: 0.3735
    alternatives: {not_really_no-at-canon: 0.1494, ll_3-at-nikon: 0.3129, time-at-nikon: 0.0949, thanks_2-at-nikon: 0.0693}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer sony_2, topic closing_2 THEN say light_2-at-sony
    support: 22
    probability: 0.4416
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-sony: 0.0602, time-at-nikon: 0.2726, thanks_2-at-nikon: 0.1461, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0795}
    source: compiled
    evidence: [camera-shop-0-000425#8]
  - rule: IF customer bulb_mode, topic closing_2 THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.2857
    alternatives: {not_really_no-at-sony: 0.2143, equipped_with_a_bulb-at-canon: 0.1786, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1786, time-at-nikon: 0.0972}
    source: compiled
    evidence: [camera-shop-0-000027#3, camera-shop-0-000086#26, camera-shop-0-000105#10]
  - rule: IF customer one_that_is_more_available_2, topic closing_2 THEN say nikon_it_is_available-at-nikon
    support: 26
    probability: 0.5072
    alternatives: {thanks_2-at-nikon: 0.2408, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1313, ll_3-at-nikon: 0.0668, time-at-nikon: 0.0538}
    source: compiled
    evidence: [camera-shop-0-000007#17, camera-shop-0-000049#15, camera-shop-0-000067#8]
  - rule: IF customer how_autofocus_sony, topic closing_2 THEN say equipped_with_many_autofocus_points-at-sony
    support: 28
    probability: 0.5016
    alternatives: {ll_3-at-nikon: 0.2604, thanks_2-at-nikon: 0.1401, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0759, time-at-nikon: 0.0221}
    source: compiled
    evidence: [camera-shop-0-000040#7, camera-shop-0-000047#3, camera-shop-0-000108#10]
  - rule: IF customer thank_2, topic closing_2 THEN say thanks_2-at-nikon
    support: 15
    probability: 0.6233
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3359, ll_3-at-nikon: 0.0365, time-at-nikon: 0.0043}
    source: compiled
    evidence: [camera-shop-0-000177#22, camera-shop-0-001212#15, camera-shop-0-001331#9]
  - rule: IF customer much, topic closing_2 THEN say thanks_2-at-nikon
    support: 27
    probability: 0.6411
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3455, ll_3-at-nikon: 0.001, time-at-nikon: 0.0004}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000166#12, camera-shop-0-000225#21]
  - rule: IF customer bulb_exposures, topic closing_2 THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 12
    probability: 0.4436
    alternatives: {equipped_with_a_bulb-at-canon: 0.2587, not_really_no-at-sony: 0.1109, time-at-nikon: 0.1463, thanks_2-at-nikon: 0.0405}
    source: compiled
    evidence: [camera-shop-0-000244#9, camera-shop-0-000245#5, camera-shop-0-000320#8]
  - rule: IF customer canon_weigh_a_lot, topic closing_2 THEN say quite_heavy-at-canon
    support: 19
    probability: 0.5012
    alternatives: {ll_3-at-nikon: 0.3842, time-at-nikon: 0.089, thanks_2-at-nikon: 0.014, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0115}
    source: compiled
    evidence: [camera-shop-0-000014#8, camera-shop-0-000098#6, camera-shop-0-000103#6]
  - rule: IF customer one_do_long_exposure, topic closing_2 THEN say able_to_do_long_exposures_2-at-sony
    support: 12
    probability: 0.4501
    alternatives: {able_to_do_long_exposures_2-at-canon: 0.2625, thanks_2-at-nikon: 0.1574, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0842, time-at-nikon: 0.0459}
    source: compiled
    evidence: [camera-shop-0-000026#4, camera-shop-0-000054#6, camera-shop-0-000062#20]
  - rule: IF customer dslr, topic closing_2 THEN say dslr_2-at-canon
    support: 11
    probability: 0.4389
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.1596, no_it_is_not_a_dslr-at-nikon: 0.0798, not_really_no-at-sony: 0.0798, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2418}
    source: compiled
    evidence: [camera-shop-0-000062#13, camera-shop-0-000083#5, camera-shop-0-000101#5]
  - rule: IF customer nikon_light, topic closing_2 THEN say light_2-at-nikon
    support: 18
    probability: 0.4368
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-nikon: 0.0728, ll_3-at-nikon: 0.425, time-at-nikon: 0.0458, thanks_2-at-nikon: 0.0196}
    source: compiled
    evidence: [camera-shop-0-000117#5, camera-shop-0-000147#9, camera-shop-0-000233#8]
  - rule: IF customer can_long_exposure_2, topic closing_2 THEN say no_it_is_not_able-at-nikon
    support: 14
    probability: 0.5517
    alternatives: {not_really_no-at-nikon: 0.197, able_to_do_long_exposures_2-at-canon: 0.1576, time-at-nikon: 0.069, thanks_2-at-nikon: 0.0247}
    source: compiled
    evidence: [camera-shop-0-000059#7, camera-shop-0-000201#9, camera-shop-0-000382#7]
  - rule: IF customer come_in_silver, topic closing_2 THEN say available_in_silver-at-nikon
    support: 15
    probability: 0.3609
    alternatives: {available_in_silver-at-sony: 0.1444, ll_3-at-nikon: 0.2681, time-at-nikon: 0.1783, thanks_2-at-nikon: 0.0484}
    source: compiled
    evidence: [camera-shop-0-000005#13, camera-shop-0-000159#4, camera-shop-0-000185#8]
  - rule: IF customer eos_do_beauty_retouching, topic closing_2 THEN say no_not_equipped_with_glamour_retouch-at-canon
    support: 16
    probability: 0.3777
    alternatives: {not_really_no-at-canon: 0.1416, ll_3-at-nikon: 0.3473, time-at-nikon: 0.0739, thanks_2-at-nikon: 0.0594}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer version, topic closing_2 THEN say can_i_help-at-middle
    support: 13
    probability: 0.418
    alternatives: {anything_else-at-sony: 0.0965, thanks_2-at-nikon: 0.197, time-at-nikon: 0.1819, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1066}
    source: compiled
    evidence: [camera-shop-0-000075#8, camera-shop-0-000133#13, camera-shop-0-000159#1]
  - rule: IF customer canon_eos_have_preset_modes, topic closing_2 THEN say no_not_full_of_preset-at-canon
    support: 13
    probability: 0.378
    alternatives: {not_really_no-at-canon: 0.1454, full_of_preset_modes-at-sony: 0.0581, ll_3-at-nikon: 0.2426, thanks_2-at-nikon: 0.1759}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer canon_a_dslr, topic closing_2 THEN say dslr_2-at-canon
    support: 23
    probability: 0.5019
    alternatives: {ll_3-at-nikon: 0.2848, time-at-nikon: 0.1857, thanks_2-at-nikon: 0.0163, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0113}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer weigh_a_lot, topic closing_2 THEN say quite_heavy-at-canon
    support: 9
    probability: 0.3611
    alternatives: {not_really_no-at-sony: 0.2407, no_it_is_not_quite_heavy-at-sony: 0.1204, no_unfortunately_this_one_quite_heavy-at-sony: 0.1204, time-at-nikon: 0.1574}
    source: compiled
    evidence: [camera-shop-0-000021#6, camera-shop-0-000123#9, camera-shop-0-000282#4]
  - rule: IF customer how_many_points, topic closing_2 THEN say equipped_with_many_autofocus_points-at-sony
    support: 13
    probability: 0.4577
    alternatives: {equipped_with_many_autofocus_points-at-nikon: 0.0704, not_really_no-at-canon: 0.0704, thanks_2-at-nikon: 0.2016, ll_3-at-nikon: 0.1999}
    source: compiled
    evidence: [camera-shop-0-000287#13, camera-shop-0-000371#18, camera-shop-0-000408#27]
  - rule: IF customer sony_full_manual_control, topic closing_2 THEN say fully_manual_if_you_want-at-sony
    support: 22
    probability: 0.502
    alternatives: {ll_3-at-nikon: 0.3943, time-at-nikon: 0.0659, thanks_2-at-nikon: 0.0244, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0134}
    source: compiled
    evidence: [camera-shop-0-000051#5, camera-shop-0-000052#20, camera-shop-0-000460#3]
  - rule: IF customer much_2, topic closing_2 THEN say thanks_2-at-nikon
    support: 11
    probability: 0.6273
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.338, time-at-nikon: 0.0247, ll_3-at-nikon: 0.01}
    source: compiled
    evidence: [camera-shop-0-000044#10, camera-shop-0-000251#13, camera-shop-0-000366#9]
  - rule: IF customer come_in_different_colors_2, topic closing_2 THEN say not_really_no-at-canon
    support: 8
    probability: 0.2931
    alternatives: {no_not_available_in_lots-at-canon: 0.2198, no_not_available_in_lots-at-sony: 0.2198, time-at-nikon: 0.1738, thanks_2-at-nikon: 0.0935}
    source: compiled
    evidence: [camera-shop-0-000010#11, camera-shop-0-000027#4, camera-shop-0-000107#8]
  - rule: IF customer thank_3, topic closing_2 THEN say thanks_2-at-nikon
    support: 20
    probability: 0.6302
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3395, ll_3-at-nikon: 0.0276, time-at-nikon: 0.0027}
    source: compiled
    evidence: [camera-shop-0-000031#12, camera-shop-0-000057#10, camera-shop-0-000504#7]
  - rule: IF customer come_in_red, topic closing_2 THEN say available_in_red-at-nikon
    support: 13
    probability: 0.4076
    alternatives: {not_available_in_red-at-sony: 0.0627, not_really_no-at-sony: 0.0627, ll_3-at-nikon: 0.269, time-at-nikon: 0.1981}
    source: compiled
    evidence: [camera-shop-0-000042#6, camera-shop-0-000114#4, camera-shop-0-000176#3]
  - rule: IF customer sony_mirrorless, topic closing_2 THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.503
    alternatives: {ll_3-at-nikon: 0.2822, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1004, thanks_2-at-nikon: 0.0669, time-at-nikon: 0.0476}
    source: compiled
    evidence: [camera-shop-0-000044#6, camera-shop-0-000190#12, camera-shop-0-000221#17]
  - rule: IF customer sony_come_in_pink, topic closing_2 THEN say no_it_is_not_available_in_pink-at-sony
    support: 9
    probability: 0.3697
    alternatives: {available_in_pink-at-nikon: 0.1643, no_it_is_not_available_in_pink-at-canon: 0.0821, time-at-nikon: 0.2137, ll_3-at-nikon: 0.1703}
    source: compiled
    evidence: [camera-shop-0-000128#3, camera-shop-0-000195#3, camera-shop-0-000390#4]
  - rule: IF customer nikon_come_colors, topic closing_2 THEN say available_in_lots_of_colors-at-nikon
    support: 18
    probability: 0.5013
    alternatives: {time-at-nikon: 0.2929, ll_3-at-nikon: 0.1874, thanks_2-at-nikon: 0.0113, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0071}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer art_filters_on_that_one, topic closing_2 THEN say not_full_of_artistic_modes-at-canon
    support: 6
    probability: 0.2862
    alternatives: {not_full_of_artistic_modes-at-nikon: 0.2385, not_really_no-at-canon: 0.2385, full_of_artistic_modes-at-sony: 0.0954, time-at-nikon: 0.1415}
    source: compiled
    evidence: [camera-shop-0-000140#4, camera-shop-0-000278#11, camera-shop-0-000390#12]
  - rule: IF customer come_in_silver_2, topic closing_2 THEN say no_unfortunately_this_one_is_not_available-at-canon
    support: 7
    probability: 0.5038
    alternatives: {thanks_2-at-nikon: 0.3144, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1695, ll_3-at-nikon: 0.0076, time-at-nikon: 0.0048}
    source: compiled
    evidence: [camera-shop-0-000028#16, camera-shop-0-000285#15, camera-shop-0-000403#10]
  - rule: IF customer coolpix_a_dslr, topic closing_2 THEN say no_it_is_not_a_dslr-at-nikon
    support: 13
    probability: 0.4411
    alternatives: {not_really_no-at-nikon: 0.0678, ll_3-at-nikon: 0.4073, time-at-nikon: 0.0627, thanks_2-at-nikon: 0.021}
    source: compiled
    evidence: [camera-shop-0-000057#8, camera-shop-0-000320#4, camera-shop-0-000425#6]
  - rule: IF customer can_i_get_this_nikon_in_black, topic closing_2 THEN say available_in_black-at-nikon
    support: 12
    probability: 0.5016
    alternatives: {ll_3-at-nikon: 0.3227, time-at-nikon: 0.1285, thanks_2-at-nikon: 0.0306, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0167}
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want, topic closing_2 THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 8
    probability: 0.2758
    alternatives: {canon_fully_manual_if_you_want-at-canon: 0.2414, ll_3-at-nikon: 0.2468, thanks_2-at-nikon: 0.1527, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0834}
    source: compiled
    evidence: [camera-shop-0-000007#27, camera-shop-0-000060#6, camera-shop-0-000238#20]
  - rule: IF customer able_to_do_long_exposures, topic closing_2 THEN say want_the_canon_it_is_able-at-canon
    support: 5
    probability: 0.3088
    alternatives: {want_the_canon_it_is_able-at-sony: 0.3088, able_to_do_long_exposures_2-at-sony: 0.1853, time-at-nikon: 0.1106, thanks_2-at-nikon: 0.0864}
    source: compiled
    evidence: [camera-shop-0-000004#6, camera-shop-0-000147#7, camera-shop-0-000187#13]
  - rule: IF customer camera_come_in_silver, topic closing_2 THEN say available_in_silver-at-nikon
    support: 7
    probability: 0.3706
    alternatives: {no_unfortunately_this_one_is_not_available-at-canon: 0.2647, available_in_silver-at-sony: 0.1059, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2498, ll_3-at-nikon: 0.0091}
    source: compiled
    evidence: [camera-shop-0-000049#19, camera-shop-0-000526#24, camera-shop-0-000556#7]
  - rule: IF customer one_that_is_more_quite, topic closing_2 THEN say canon_is_the_one-at-canon
    support: 9
    probability: 0.3186
    alternatives: {want_quite_cheap-at-nikon: 0.1416, sony_is_the_one-at-sony: 0.0708, thanks_2-at-nikon: 0.3023, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1667}
    source: compiled
    evidence: [camera-shop-0-000094#8, camera-shop-0-000184#8, camera-shop-0-000213#13]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic closing_2 THEN say not_a_mirrorless_camera-at-canon
    support: 7
    probability: 0.3671
    alternatives: {not_really_no-at-canon: 0.1573, ll_3-at-nikon: 0.3532, thanks_2-at-nikon: 0.0621, time-at-nikon: 0.0602}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer points, topic closing_2 THEN say can_i_help-at-middle
    support: 7
    probability: 0.3924
    alternatives: {thanks_2-at-sony: 0.1121, thanks_2-at-nikon: 0.3179, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1714, ll_3-at-nikon: 0.0062}
    source: compiled
    evidence: [camera-shop-0-000006#1, camera-shop-0-000012#1, camera-shop-0-000030#1]
  - rule: IF customer what_colors_does_this_canon_come, topic closing_2 THEN say no_not_available_in_lots-at-canon
    support: 9
    probability: 0.359
    alternatives: {not_really_no-at-canon: 0.1596, ll_3-at-nikon: 0.2761, time-at-nikon: 0.1491, thanks_2-at-nikon: 0.0562}
    source: compiled
    evidence: [camera-shop-0-000094#13, camera-shop-0-000192#8, camera-shop-0-000556#20]
  - rule: IF customer white_sony, topic closing_2 THEN say available_in_white-at-sony
    support: 10
    probability: 0.5062
    alternatives: {ll_3-at-nikon: 0.2948, time-at-nikon: 0.178, thanks_2-at-nikon: 0.0132, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0078}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000082#6, camera-shop-0-000088#8]
  - rule: IF customer can_i_control_everything_manually_coolpix, topic closing_2 THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 9
    probability: 0.4449
    alternatives: {not_really_no-at-nikon: 0.0989, ll_3-at-nikon: 0.1537, time-at-nikon: 0.1521, thanks_2-at-nikon: 0.1504}
    source: compiled
    evidence: [camera-shop-0-000464#3, camera-shop-0-000504#5, camera-shop-0-000539#7]
  - rule: IF customer can_could_tell_me_about, topic closing_2 THEN say nikon_4-at-nikon
    support: 6
    probability: 0.3035
    alternatives: {sony_3-at-sony: 0.2023, time-at-nikon: 0.2525, ll_3-at-nikon: 0.2241, thanks_2-at-nikon: 0.0176}
    source: compiled
    evidence: [camera-shop-0-000075#7, camera-shop-0-000223#2, camera-shop-0-000595#3]
  - rule: IF customer something_equipped_with_many_autofocus_points, topic closing_2 THEN say equipped_with_many_autofocus_points_sony-at-sony
    support: 5
    probability: 0.3714
    alternatives: {want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon: 0.2229, equipped_with_many_autofocus_points_sony-at-nikon: 0.1486, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2561, ll_3-at-nikon: 0.001}
    source: compiled
    evidence: [camera-shop-0-000491#4, camera-shop-0-000510#6, camera-shop-0-001183#3]
  - rule: IF customer point_and_shoot_sony, topic closing_2 THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 10
    probability: 0.4237
    alternatives: {not_really_no-at-sony: 0.0848, ll_3-at-nikon: 0.3506, time-at-nikon: 0.1212, thanks_2-at-nikon: 0.0197}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000605#10, camera-shop-0-000866#7]
  - rule: IF customer purple, topic closing_2 THEN say available_in_purple-at-nikon
    support: 9
    probability: 0.5014
    alternatives: {ll_3-at-nikon: 0.3018, time-at-nikon: 0.1502, thanks_2-at-nikon: 0.0298, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0168}
    source: compiled
    evidence: [camera-shop-0-000007#41, camera-shop-0-000026#13, camera-shop-0-000112#3]
  - rule: IF customer something_great_at_high_iso_instead, topic closing_2 THEN say canon_is_the_one_that_is_great_at_high_iso-at-canon
    support: 6
    probability: 0.3459
    alternatives: {great_at_high_iso-at-canon: 0.1729, ll_3-at-nikon: 0.3268, time-at-nikon: 0.0973, thanks_2-at-nikon: 0.057}
    source: compiled
    evidence: [camera-shop-0-000452#3, camera-shop-0-000455#4, camera-shop-0-000519#21]
  - rule: IF customer nikon_have_artistic_modes, topic closing_2 THEN say not_full_of_artistic_modes-at-nikon
    support: 8
    probability: 0.6721
    alternatives: {not_really_no-at-nikon: 0.168, time-at-nikon: 0.096, thanks_2-at-nikon: 0.0395, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0243}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer shot_photos_canon, topic closing_2 THEN say thanks_2-at-nikon
    support: 3
    probability: 0.6291
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.339, ll_3-at-nikon: 0.0175, time-at-nikon: 0.0144}
    source: compiled
    evidence: [camera-shop-0-000498#15, camera-shop-0-001719#11]
  - rule: IF customer nikon_3, topic closing_2 THEN say no_it_is_not_on_the_expensive_side-at-nikon
    support: 5
    probability: 0.3603
    alternatives: {one_is_not_on_the_expensive_side-at-nikon: 0.1441, thanks_2-at-nikon: 0.3063, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1655, ll_3-at-nikon: 0.0238}
    source: compiled
    evidence: [camera-shop-0-000040#4, camera-shop-0-000257#14, camera-shop-0-000440#3]
  - rule: IF customer one_expensive_side, topic closing_2 THEN say expensive_side-at-canon
    support: 5
    probability: 0.368
    alternatives: {want_the_canon_it_is_on_the_expensive_side-at-canon: 0.368, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2494, ll_3-at-nikon: 0.0126, time-at-nikon: 0.002}
    source: compiled
    evidence: [camera-shop-0-001402#11]
  - rule: IF customer nikon_mirrorless, topic closing_2 THEN say not_a_mirrorless_camera-at-nikon
    support: 9
    probability: 0.5531
    alternatives: {not_really_no-at-nikon: 0.2458, time-at-nikon: 0.0768, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0673, thanks_2-at-nikon: 0.057}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer heavy, topic closing_2 THEN say quite_heavy-at-canon
    support: 5
    probability: 0.5858
    alternatives: {no_unfortunately_this_one_quite_heavy-at-sony: 0.2343, time-at-nikon: 0.1162, thanks_2-at-nikon: 0.0355, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0282}
    source: compiled
    evidence: [camera-shop-0-000170#7, camera-shop-0-000258#7, camera-shop-0-000680#12]
  - rule: IF customer how_heavy_is_the_canon, topic closing_2 THEN say not_very_light-at-canon
    support: 6
    probability: 0.3882
    alternatives: {not_really_no-at-canon: 0.1294, ll_3-at-nikon: 0.3622, time-at-nikon: 0.0701, thanks_2-at-nikon: 0.0501}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer canon_have_bulb, topic closing_2 THEN say equipped_with_a_bulb-at-canon
    support: 10
    probability: 0.5032
    alternatives: {ll_3-at-nikon: 0.3563, time-at-nikon: 0.0844, thanks_2-at-nikon: 0.0361, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.02}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer thank_i_ll_buy, topic closing_2 THEN say ll_3-at-nikon
    support: 9
    probability: 0.9193
    alternatives: {time-at-nikon: 0.0779, thanks_2-at-nikon: 0.002, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0008}
    source: compiled
    evidence: [camera-shop-0-001680#11, camera-shop-0-001735#10]
  - rule: IF customer nikon_bulb, topic closing_2 THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.5028
    alternatives: {thanks_2-at-nikon: 0.1524, time-at-nikon: 0.1519, ll_3-at-nikon: 0.1102, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0828}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer thank_which, topic closing_2 THEN say thanks_2-at-nikon
    support: 10
    probability: 0.6412
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3456, ll_3-at-nikon: 0.001, time-at-nikon: 0.0004}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer thank_about, topic closing_2 THEN say thanks_2-at-nikon
    support: 4
    probability: 0.4359
    alternatives: {time-at-nikon: 0.3028, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2356, ll_3-at-nikon: 0.0258}
    source: compiled
    evidence: [camera-shop-0-000070#8, camera-shop-0-000303#9, camera-shop-0-000513#13]
  - rule: IF customer one_that_is_more_full_modes, topic closing_2 THEN say sony_is_the_one_that_is_full_modes-at-sony
    support: 6
    probability: 0.5128
    alternatives: {thanks_2-at-nikon: 0.281, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1531, ll_3-at-nikon: 0.0283, time-at-nikon: 0.0249}
    source: compiled
    evidence: [camera-shop-0-000194#12, camera-shop-0-000448#10, camera-shop-0-000581#18]
  - rule: IF customer camera_expensive, topic closing_2 THEN say expensive_side-at-canon
    support: 6
    probability: 0.502
    alternatives: {time-at-nikon: 0.2549, thanks_2-at-nikon: 0.1184, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0657, ll_3-at-nikon: 0.0591}
    source: compiled
    evidence: [camera-shop-0-000061#5, camera-shop-0-000331#25, camera-shop-0-000404#17]
  - rule: IF customer sony_have_a_full_frame_sensor, topic closing_2 THEN say not_a_full_frame_camera-at-sony
    support: 7
    probability: 0.3976
    alternatives: {not_really_no-at-sony: 0.1136, ll_3-at-nikon: 0.3758, time-at-nikon: 0.0865, thanks_2-at-nikon: 0.0265}
    source: compiled
    evidence: [camera-shop-0-000428#5, camera-shop-0-000546#3, camera-shop-0-000712#11]
  - rule: IF customer eos_cheap, topic closing_2 THEN say not_quite_cheap-at-canon
    support: 5
    probability: 0.5066
    alternatives: {ll_3-at-nikon: 0.2345, thanks_2-at-nikon: 0.1514, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0821, time-at-nikon: 0.0254}
    source: compiled
    evidence: [camera-shop-0-000025#11, camera-shop-0-000429#4, camera-shop-0-000682#8]
  - rule: IF customer nikon_coolpix_come_in_pink, topic closing_2 THEN say available_in_pink-at-nikon
    support: 8
    probability: 0.5866
    alternatives: {ll_3-at-nikon: 0.214, time-at-nikon: 0.1853, thanks_2-at-nikon: 0.0089, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0053}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer you, topic closing_2 THEN say thanks_2-at-nikon
    support: 3
    probability: 0.6412
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3455, ll_3-at-nikon: 0.0027, time-at-nikon: 0.0013}
    source: compiled
    evidence: [camera-shop-0-001461#7, camera-shop-0-001847#10]
  - rule: IF customer canon_eos_pricey, topic closing_2 THEN say expensive_side-at-canon
    support: 7
    probability: 0.5022
    alternatives: {ll_3-at-nikon: 0.365, thanks_2-at-nikon: 0.0592, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0395, time-at-nikon: 0.0341}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000105#21, camera-shop-0-000750#5]
  - rule: IF customer say_, topic closing_2 THEN say anything_else-at-nikon
    support: 2
    probability: 0.2458
    alternatives: {can_i_help-at-middle: 0.2458, canon_it_is_a_great_camera-at-canon: 0.2458, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2411, ll_3-at-nikon: 0.0216}
    source: compiled
    evidence: [camera-shop-0-001887#6]
  - rule: IF customer everything, topic closing_2 THEN say thanks_2-at-nikon
    support: 2
    probability: 0.4892
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2639, time-at-nikon: 0.2252, ll_3-at-nikon: 0.0217}
    source: compiled
    evidence: [camera-shop-0-001192#38]
  - rule: IF customer how_much_is_this_canon, topic closing_2 THEN say not_really_no-at-canon
    support: 5
    probability: 0.5035
    alternatives: {ll_3-at-nikon: 0.282, thanks_2-at-nikon: 0.0865, time-at-nikon: 0.0793, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0487}
    source: compiled
    evidence: [camera-shop-0-000042#9, camera-shop-0-000849#5, camera-shop-0-001438#1]
  - rule: IF customer thanks, topic closing_2 THEN say thanks_2-at-nikon
    support: 3
    probability: 0.641
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3457, time-at-nikon: 0.0036, ll_3-at-nikon: 0.0016}
    source: compiled
    evidence: [camera-shop-0-000580#15]
  - rule: IF customer come_in_fine, topic closing_2 THEN say available_in_pink-at-nikon
    support: 2
    probability: 0.5335
    alternatives: {time-at-nikon: 0.2282, ll_3-at-nikon: 0.2034, thanks_2-at-nikon: 0.0223, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0126}
    source: compiled
    evidence: [camera-shop-0-000226#4, camera-shop-0-000605#8, camera-shop-0-001426#4]
  - rule: IF customer one_come_in_purple, topic closing_2 THEN say not_available_in_purple-at-sony
    support: 2
    probability: 0.3683
    alternatives: {not_really_no-at-sony: 0.3683, time-at-nikon: 0.2185, thanks_2-at-nikon: 0.0282, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0167}
    source: compiled
    evidence: [camera-shop-0-000394#11, camera-shop-0-000754#12, camera-shop-0-001102#14]
  - rule: IF customer uh, topic closing_2 THEN say anything_else-at-sony
    support: 3
    probability: 0.5033
    alternatives: {thanks_2-at-nikon: 0.3186, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1716, ll_3-at-nikon: 0.0046, time-at-nikon: 0.0019}
    source: compiled
    evidence: [camera-shop-0-000307#9]
  - rule: IF customer ll_think_over, topic closing_2 THEN say time-at-nikon
    support: 5
    probability: 0.9219
    alternatives: {ll_3-at-nikon: 0.0755, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.002, thanks_2-at-nikon: 0.0005}
    source: compiled
    evidence: [camera-shop-0-000028#17, camera-shop-0-000414#14, camera-shop-0-000588#13]
  - rule: IF customer sony_come_in_black, topic closing_2 THEN say available_in_black-at-sony
    support: 5
    probability: 0.5016
    alternatives: {ll_3-at-nikon: 0.2586, time-at-nikon: 0.186, thanks_2-at-nikon: 0.0346, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0192}
    source: compiled
    evidence: [camera-shop-0-000086#19, camera-shop-0-000134#2, camera-shop-0-000194#21]
  - rule: IF silence, topic closing_2 THEN say wait-at-counter
    support: 4387
    probability: 0.6743
    alternatives: {thanks_2-at-nikon: 0.0029, time-at-nikon: 0.0029, ll_3-at-nikon: 0.0025, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.0016}
    source: compiled
    evidence: [camera-shop-0-000002#12, camera-shop-0-000003#6, camera-shop-0-000005#17]
  - rule: IF unknown, topic closing_2 THEN say thanks_2-at-nikon
    support: 138
    probability: 0.3519
    alternatives: {time-at-nikon: 0.2649, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1902, ll_3-at-nikon: 0.1848}
    source: compiled
    evidence: [camera-shop-0-000007#42, camera-shop-0-000054#10, camera-shop-0-000071#9]
  # topic opening_2
  - rule: IF customer family_pictures, topic opening_2 THEN say let-at-counter
    support: 828
    probability: 0.936
    alternatives: {nikon_the_sony-at-counter: 0.064}
    source: compiled
    evidence: [camera-shop-0-000007#4, camera-shop-0-000009#5, camera-shop-0-000016#6]
  - rule: IF customer hi_or_hello, topic opening_2 THEN say can_i_help-at-middle
    support: 1069
    probability: 0.4837
    alternatives: {let-at-counter: 0.402, nikon_the_sony-at-counter: 0.1143}
    source: compiled
    evidence: [camera-shop-0-000000#1, camera-shop-0-000001#1, camera-shop-0-000002#1]
  - rule: IF customer camera, topic opening_2 THEN say nikon_the_sony-at-counter
    support: 472
    probability: 0.9401
    alternatives: {let-at-counter: 0.0599}
    source: compiled
    evidence: [camera-shop-0-000025#1, camera-shop-0-000036#1, camera-shop-0-000050#5]
  - rule: IF customer about_the_nikon, topic opening_2 THEN say nikon_4-at-nikon
    support: 277
    probability: 0.4609
    alternatives: {nikon_the_sony-at-counter: 0.4221, let-at-counter: 0.117}
    source: compiled
    evidence: [camera-shop-0-000003#3, camera-shop-0-000006#4, camera-shop-0-000017#1]
  - rule: IF customer tell_me_about, topic opening_2 THEN say canon_it_is_a_great_camera-at-canon
    support: 287
    probability: 0.4682
    alternatives: {nikon_the_sony-at-counter: 0.462, let-at-counter: 0.0698}
    source: compiled
    evidence: [camera-shop-0-000504#2]
  - rule: IF customer about_the_sony, topic opening_2 THEN say sony_3-at-sony
    support: 249
    probability: 0.4681
    alternatives: {nikon_the_sony-at-counter: 0.4417, let-at-counter: 0.0903}
    source: compiled
    evidence: [camera-shop-0-000001#6, camera-shop-0-000004#8, camera-shop-0-000008#4]
  - rule: IF customer expensive_or_frame, topic opening_2 THEN say let-at-counter
    support: 10
    probability: 0.673
    alternatives: {nikon_the_sony-at-counter: 0.327}
    source: compiled
    evidence: [camera-shop-0-000155#3, camera-shop-0-000799#6, camera-shop-0-000940#4]
  - rule: IF customer how_is_the_iso, topic opening_2 THEN say great_at_high_iso-at-canon
    support: 63
    probability: 0.3114
    alternatives: {not_great_at_high_iso-at-sony: 0.1928, not_great_at_high_iso-at-nikon: 0.1483, not_really_no-at-sony: 0.1285, let-at-counter: 0.219}
    source: compiled
    evidence: [camera-shop-0-001207#2]
  - rule: IF customer ll, topic opening_2 THEN say ll_3-at-canon
    support: 150
    probability: 0.8772
    alternatives: {nikon_the_sony-at-counter: 0.0647}
    source: compiled
    evidence: [camera-shop-0-000008#9, camera-shop-0-000009#12, camera-shop-0-000034#4]
  - rule: IF customer thank_would_or_high_or_osaka, topic opening_2 THEN say let-at-counter
    support: 8
    probability: 0.5758
    alternatives: {nikon_the_sony-at-counter: 0.4242}
    source: compiled
    evidence: [camera-shop-0-000291#1, camera-shop-0-000334#2]
  - rule: IF customer ll_2, topic opening_2 THEN say ll_3-at-nikon
    support: 161
    probability: 0.8994
    alternatives: {nikon_the_sony-at-counter: 0.0485}
    source: compiled
    evidence: [camera-shop-0-000002#10, camera-shop-0-000021#12, camera-shop-0-000026#15]
  - rule: IF customer having_a_look_around, topic opening_2 THEN say let_me_know-at-middle
    support: 105
    probability: 0.3805
    alternatives: {let_me_know-at-counter: 0.0833, nikon_the_sony-at-counter: 0.3326, let-at-counter: 0.2037}
    source: compiled
    evidence: [camera-shop-0-001916#1]
  - rule: IF customer excuse_or_snapshots, topic opening_2 THEN say let-at-counter
    support: 19
    probability: 0.7012
    alternatives: {nikon_the_sony-at-counter: 0.2988}
    source: compiled
    evidence: [camera-shop-0-000309#6, camera-shop-0-000343#1, camera-shop-0-000698#2]
  - rule: IF customer idea_yet_or_hard_to_say, topic opening_2 THEN say let-at-counter
    support: 54
    probability: 0.8876
    alternatives: {nikon_the_sony-at-counter: 0.1124}
    source: compiled
    evidence: [camera-shop-0-000067#2, camera-shop-0-000400#2, camera-shop-0-000545#2]
  - rule: IF customer buy, topic opening_2 THEN say ll_3-at-sony
    support: 128
    probability: 0.9143
    alternatives: {nikon_the_sony-at-counter: 0.0503}
    source: compiled
    evidence: [camera-shop-0-000006#11, camera-shop-0-000016#26, camera-shop-0-000051#9]
  - rule: IF customer one_or_weigh_a_lot, topic opening_2 THEN say not_really_no-at-nikon
    support: 48
    probability: 0.4248
    alternatives: {no_it_is_not_quite_heavy-at-nikon: 0.1239, let-at-counter: 0.3074}
    source: compiled
    evidence: [camera-shop-0-000031#7, camera-shop-0-000048#5, camera-shop-0-000062#4]
  - rule: IF customer full_manual_control, topic opening_2 THEN say fully_manual_if_you_want-at-canon
    support: 45
    probability: 0.2856
    alternatives: {no_not_fully_manual_if_you_want-at-nikon: 0.2792, fully_manual_if_you_want-at-sony: 0.2411, nikon_the_sony-at-counter: 0.1941}
    source: compiled
    evidence: [camera-shop-0-000005#14, camera-shop-0-000013#4, camera-shop-0-000016#10]
  - rule: IF customer full_frame_sensor, topic opening_2 THEN say not_a_full_frame_camera-at-sony
    support: 36
    probability: 0.3467
    alternatives: {not_a_full_frame_camera-at-nikon: 0.2023, full_frame_camera-at-canon: 0.1734, let-at-counter: 0.2776}
    source: compiled
    evidence: [camera-shop-0-000029#4, camera-shop-0-000039#6, camera-shop-0-000049#16]
  - rule: IF customer how_heavy, topic opening_2 THEN say light_2-at-sony
    support: 30
    probability: 0.3129
    alternatives: {light_2-at-nikon: 0.2294, not_really_no-at-canon: 0.146, not_very_light-at-canon: 0.1147, let-at-counter: 0.197}
    source: compiled
    evidence: [camera-shop-0-000005#12, camera-shop-0-000022#28, camera-shop-0-000052#15]
  - rule: IF customer black, topic opening_2 THEN say available_in_black-at-canon
    support: 34
    probability: 0.3235
    alternatives: {available_in_black-at-nikon: 0.276, available_in_black-at-sony: 0.1427, let-at-counter: 0.2578}
    source: compiled
    evidence: [camera-shop-0-000022#11, camera-shop-0-000022#16, camera-shop-0-000105#16]
  - rule: IF customer how_much_2, topic opening_2 THEN say quite_cheap-at-sony
    support: 29
    probability: 0.2969
    alternatives: {not_quite_cheap-at-canon: 0.1945, not_really_no-at-canon: 0.1638, quite_cheap-at-nikon: 0.1536, nikon_the_sony-at-counter: 0.1912}
    source: compiled
    evidence: [camera-shop-0-000021#11, camera-shop-0-000048#4, camera-shop-0-000079#14]
  - rule: IF customer pricey, topic opening_2 THEN say expensive_side-at-canon
    support: 21
    probability: 0.3231
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.2, one_is_not_on_the_expensive_side-at-sony: 0.1385, no_it_is_not_on_the_expensive_side-at-sony: 0.1231, let-at-counter: 0.1363}
    source: compiled
    evidence: [camera-shop-0-001897#2]
  - rule: IF customer full_frame, topic opening_2 THEN say full_frame_camera-at-canon
    support: 22
    probability: 0.3155
    alternatives: {not_a_full_frame_camera-at-nikon: 0.1865, not_really_no-at-nikon: 0.1865, not_a_full_frame_camera-at-sony: 0.1147, let-at-counter: 0.1968}
    source: compiled
    evidence: [camera-shop-0-000007#38, camera-shop-0-000107#7, camera-shop-0-000184#10]
  - rule: IF customer high_iso, topic opening_2 THEN say not_great_at_high_iso-at-sony
    support: 26
    probability: 0.3346
    alternatives: {not_really_no-at-sony: 0.1416, great_at_high_iso-at-canon: 0.1158, not_great_at_high_iso-at-nikon: 0.1158, let-at-counter: 0.2922}
    source: compiled
    evidence: [camera-shop-0-000005#8, camera-shop-0-000007#7, camera-shop-0-000053#9]
  - rule: IF customer control_manually_on_the_canon, topic opening_2 THEN say fully_manual_if_you_want-at-canon
    support: 40
    probability: 0.3846
    alternatives: {fully_manual_if_you_want-at-sony: 0.1058, nikon_the_sony-at-counter: 0.311, let-at-counter: 0.1986}
    source: compiled
    evidence: [camera-shop-0-000025#9, camera-shop-0-000027#2, camera-shop-0-000037#7]
  - rule: IF customer modes_on_the_nikon, topic opening_2 THEN say full_of_preset_modes-at-nikon
    support: 57
    probability: 0.5
    alternatives: {nikon_the_sony-at-counter: 0.3374, let-at-counter: 0.1626}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer come_in_different_colors, topic opening_2 THEN say available_in_lots_of_colors-at-nikon
    support: 22
    probability: 0.3544
    alternatives: {no_not_available_in_lots-at-canon: 0.1771, no_not_available_in_lots-at-sony: 0.1288, not_really_no-at-canon: 0.0967, let-at-counter: 0.243}
    source: compiled
    evidence: [camera-shop-0-000025#3, camera-shop-0-000042#7, camera-shop-0-000067#4]
  - rule: IF customer nikon_a_point_and_shoot, topic opening_2 THEN say point_and_shoot_camera-at-nikon
    support: 53
    probability: 0.4907
    alternatives: {let-at-counter: 0.3388, nikon_the_sony-at-counter: 0.1705}
    source: compiled
    evidence: [camera-shop-0-000007#24, camera-shop-0-000025#8, camera-shop-0-000054#5]
  - rule: IF customer modes_on_the_sony, topic opening_2 THEN say full_of_preset_modes-at-sony
    support: 47
    probability: 0.4608
    alternatives: {nikon_the_sony-at-counter: 0.3392, let-at-counter: 0.2}
    source: compiled
    evidence: [camera-shop-0-000069#4, camera-shop-0-000082#7, camera-shop-0-000137#2]
  - rule: IF customer iso_on_this_canon, topic opening_2 THEN say great_at_high_iso-at-canon
    support: 48
    probability: 0.4898
    alternatives: {nikon_the_sony-at-counter: 0.3646, let-at-counter: 0.1456}
    source: compiled
    evidence: [camera-shop-0-000019#2, camera-shop-0-000039#3, camera-shop-0-000045#8]
  - rule: IF customer can_long_exposure_canon, topic opening_2 THEN say able_to_do_long_exposures_2-at-canon
    support: 40
    probability: 0.4598
    alternatives: {nikon_the_sony-at-counter: 0.3151, let-at-counter: 0.2251}
    source: compiled
    evidence: [camera-shop-0-000049#8, camera-shop-0-000102#6, camera-shop-0-000117#11]
  - rule: IF customer light, topic opening_2 THEN say not_very_light-at-canon
    support: 19
    probability: 0.4228
    alternatives: {not_really_no-at-canon: 0.178, light_2-at-nikon: 0.1113, light_2-at-sony: 0.1113, let-at-counter: 0.1767}
    source: compiled
    evidence: [camera-shop-0-000002#5, camera-shop-0-000038#9, camera-shop-0-000061#3]
  - rule: IF customer can_this_do_bulb, topic opening_2 THEN say equipped_with_a_bulb-at-canon
    support: 21
    probability: 0.3422
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1466, not_really_no-at-sony: 0.1466, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.1141, nikon_the_sony-at-counter: 0.2505}
    source: compiled
    evidence: [camera-shop-0-001845#1]
  - rule: IF customer iso_on_the_nikon, topic opening_2 THEN say not_great_at_high_iso-at-nikon
    support: 39
    probability: 0.3824
    alternatives: {not_really_no-at-nikon: 0.1177, nikon_the_sony-at-counter: 0.3242, let-at-counter: 0.1758}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer can_it_do_long_exposure, topic opening_2 THEN say able_to_do_long_exposures_2-at-sony
    support: 35
    probability: 0.4667
    alternatives: {let-at-counter: 0.3524, nikon_the_sony-at-counter: 0.1809}
    source: compiled
    evidence: [camera-shop-0-000002#4, camera-shop-0-000005#3, camera-shop-0-000097#5]
  - rule: IF customer black_2, topic opening_2 THEN say available_in_black-at-sony
    support: 18
    probability: 0.4585
    alternatives: {available_in_black-at-canon: 0.1783, available_in_black-at-nikon: 0.1019, let-at-counter: 0.2613}
    source: compiled
    evidence: [camera-shop-0-000005#11, camera-shop-0-000031#10, camera-shop-0-000066#7]
  - rule: IF customer one_of_those_mirrorless_cameras, topic opening_2 THEN say mirrorless_camera-at-sony
    support: 17
    probability: 0.3745
    alternatives: {not_really_no-at-nikon: 0.2424, not_a_mirrorless_camera-at-nikon: 0.1102, let-at-counter: 0.273}
    source: compiled
    evidence: [camera-shop-0-000006#10, camera-shop-0-000009#8, camera-shop-0-000022#12]
  - rule: IF customer how_autofocus_on_the_nikon, topic opening_2 THEN say equipped_with_many_autofocus_points-at-nikon
    support: 40
    probability: 0.4878
    alternatives: {nikon_the_sony-at-counter: 0.3271, let-at-counter: 0.1851}
    source: compiled
    evidence: [camera-shop-0-000000#4, camera-shop-0-000115#4, camera-shop-0-000118#3]
  - rule: IF customer tell_about, topic opening_2 THEN say nikon_4-at-nikon
    support: 13
    probability: 0.4643
    alternatives: {canon_it_is_a_great_camera-at-canon: 0.2143, sony_3-at-sony: 0.1071, let-at-counter: 0.1202}
    source: compiled
    evidence: [camera-shop-0-000028#12, camera-shop-0-000180#2, camera-shop-0-000191#4]
  - rule: IF customer what_colors_come, topic opening_2 THEN say no_not_available_in_lots-at-sony
    support: 13
    probability: 0.2638
    alternatives: {not_really_no-at-sony: 0.2232, available_in_lots_of_colors-at-nikon: 0.1826, no_not_available_in_lots-at-canon: 0.0812, let-at-counter: 0.2491}
    source: compiled
    evidence: [camera-shop-0-000048#6, camera-shop-0-000088#15, camera-shop-0-000105#14]
  - rule: IF customer alpha, topic opening_2 THEN say full_of_artistic_modes-at-sony
    support: 28
    probability: 0.4746
    alternatives: {let-at-counter: 0.3412, nikon_the_sony-at-counter: 0.1843}
    source: compiled
    evidence: [camera-shop-0-000016#9, camera-shop-0-000086#5, camera-shop-0-000086#14]
  - rule: IF customer one_that_is_more_available, topic opening_2 THEN say sony_it_is_available-at-sony
    support: 20
    probability: 0.5128
    alternatives: {nikon_it_is_available-at-nikon: 0.2821, let-at-counter: 0.1603}
    source: compiled
    evidence: [camera-shop-0-000025#4, camera-shop-0-000077#19, camera-shop-0-000223#4]
  - rule: IF customer nikon_retouching, topic opening_2 THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 35
    probability: 0.4861
    alternatives: {nikon_the_sony-at-counter: 0.4, let-at-counter: 0.1139}
    source: compiled
    evidence: [camera-shop-0-000056#7, camera-shop-0-000197#12, camera-shop-0-000199#4]
  - rule: IF customer full_frame_canon, topic opening_2 THEN say full_frame_camera-at-canon
    support: 31
    probability: 0.5
    alternatives: {let-at-counter: 0.3825, nikon_the_sony-at-counter: 0.1175}
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer tell_me_about_2, topic opening_2 THEN say sony_3-at-sony
    support: 15
    probability: 0.4652
    alternatives: {canon_it_is_a_great_camera-at-canon: 0.2171, nikon_4-at-nikon: 0.1861, nikon_the_sony-at-counter: 0.1316}
    source: compiled
    evidence: [camera-shop-0-000431#1]
  - rule: IF customer canon, topic opening_2 THEN say not_full_of_artistic_modes-at-canon
    support: 29
    probability: 0.4143
    alternatives: {not_really_no-at-canon: 0.0857, let-at-counter: 0.2877, nikon_the_sony-at-counter: 0.2123}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer something_dslr_instead, topic opening_2 THEN say nikon_it_is_available-at-nikon
    support: 14
    probability: 0.4352
    alternatives: {sony_is_the_one-at-sony: 0.1243, want_the_canon-at-canon: 0.1243, nikon_the_sony-at-counter: 0.3163}
    source: compiled
    evidence: [camera-shop-0-000011#9, camera-shop-0-000086#12, camera-shop-0-000161#7]
  - rule: IF customer nikon_2, topic opening_2 THEN say quite_cheap-at-nikon
    support: 26
    probability: 0.5
    alternatives: {nikon_the_sony-at-counter: 0.285, let-at-counter: 0.215}
    source: compiled
    evidence: [camera-shop-0-000081#3, camera-shop-0-000136#3, camera-shop-0-000158#4]
  - rule: IF customer how_much_3, topic opening_2 THEN say quite_cheap-at-sony
    support: 32
    probability: 0.5
    alternatives: {let-at-counter: 0.4223, nikon_the_sony-at-counter: 0.0777}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_easy_to_just_point, topic opening_2 THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 25
    probability: 0.3572
    alternatives: {not_really_no-at-canon: 0.1429, let-at-counter: 0.2979, nikon_the_sony-at-counter: 0.2021}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer sony_2, topic opening_2 THEN say light_2-at-sony
    support: 22
    probability: 0.4231
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-sony: 0.0577, nikon_the_sony-at-counter: 0.3487, let-at-counter: 0.1705}
    source: compiled
    evidence: [camera-shop-0-000000#7, camera-shop-0-000054#4, camera-shop-0-000081#7]
  - rule: IF customer one_that_is_more_available_2, topic opening_2 THEN say nikon_it_is_available-at-nikon
    support: 26
    probability: 0.5
    alternatives: {nikon_the_sony-at-counter: 0.4252, let-at-counter: 0.0748}
    source: compiled
    evidence: [camera-shop-0-000007#17, camera-shop-0-000049#15, camera-shop-0-000067#8]
  - rule: IF customer how_autofocus_sony, topic opening_2 THEN say equipped_with_many_autofocus_points-at-sony
    support: 28
    probability: 0.5
    alternatives: {let-at-counter: 0.2965, nikon_the_sony-at-counter: 0.2035}
    source: compiled
    evidence: [camera-shop-0-000040#7, camera-shop-0-000047#3, camera-shop-0-000108#10]
  - rule: IF customer camera_mirrorless, topic opening_2 THEN say can_i_help-at-middle
    support: 6
    probability: 0.3317
    alternatives: {not_really_no-at-nikon: 0.1658, mirrorless_camera-at-sony: 0.1105, not_a_mirrorless_camera-at-canon: 0.1105, let-at-counter: 0.2815}
    source: compiled
    evidence: [camera-shop-0-000038#5, camera-shop-0-000082#8, camera-shop-0-000138#1]
  - rule: IF customer thank_2, topic opening_2 THEN say thanks_2-at-canon
    support: 5
    probability: 0.2654
    alternatives: {thanks_2-at-nikon: 0.2654, thanks_2-at-sony: 0.2654, can_i_help-at-middle: 0.1061, let-at-counter: 0.0977}
    source: compiled
    evidence: [camera-shop-0-000050#2, camera-shop-0-000177#22, camera-shop-0-000206#8]
  - rule: IF customer much, topic opening_2 THEN say thanks_2-at-sony
    support: 13
    probability: 0.3803
    alternatives: {thanks_2-at-nikon: 0.2925, thanks_2-at-canon: 0.117, let-at-counter: 0.2102}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000160#12, camera-shop-0-000166#12]
  - rule: IF customer bulb_exposures, topic opening_2 THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 12
    probability: 0.4244
    alternatives: {equipped_with_a_bulb-at-canon: 0.2476, not_really_no-at-sony: 0.1061, let-at-counter: 0.2219}
    source: compiled
    evidence: [camera-shop-0-000244#9, camera-shop-0-000245#5, camera-shop-0-000320#8]
  - rule: IF customer canon_weigh_a_lot, topic opening_2 THEN say quite_heavy-at-canon
    support: 19
    probability: 0.5
    alternatives: {nikon_the_sony-at-counter: 0.2927, let-at-counter: 0.2073}
    source: compiled
    evidence: [camera-shop-0-000014#8, camera-shop-0-000098#6, camera-shop-0-000103#6]
  - rule: IF customer one_do_long_exposure, topic opening_2 THEN say able_to_do_long_exposures_2-at-sony
    support: 12
    probability: 0.3
    alternatives: {able_to_do_long_exposures_2-at-canon: 0.175, nikon_the_sony-at-counter: 0.2912, let-at-counter: 0.2338}
    source: compiled
    evidence: [camera-shop-0-000026#4, camera-shop-0-000054#6, camera-shop-0-000062#20]
  - rule: IF customer dslr, topic opening_2 THEN say dslr_2-at-canon
    support: 11
    probability: 0.4627
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.1683, no_it_is_not_a_dslr-at-nikon: 0.0842, not_really_no-at-sony: 0.0842, let-at-counter: 0.2007}
    source: compiled
    evidence: [camera-shop-0-000062#13, camera-shop-0-000083#5, camera-shop-0-000101#5]
  - rule: IF customer nikon_light, topic opening_2 THEN say light_2-at-nikon
    support: 18
    probability: 0.4286
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-nikon: 0.0715, nikon_the_sony-at-counter: 0.3529, let-at-counter: 0.147}
    source: compiled
    evidence: [camera-shop-0-000117#5, camera-shop-0-000147#9, camera-shop-0-000233#8]
  - rule: IF customer can_long_exposure_2, topic opening_2 THEN say no_it_is_not_able-at-nikon
    support: 14
    probability: 0.3044
    alternatives: {not_really_no-at-nikon: 0.1087, able_to_do_long_exposures_2-at-canon: 0.087, nikon_the_sony-at-counter: 0.2792, let-at-counter: 0.2208}
    source: compiled
    evidence: [camera-shop-0-000059#7, camera-shop-0-000201#9, camera-shop-0-000382#7]
  - rule: IF customer come_in_silver, topic opening_2 THEN say available_in_silver-at-nikon
    support: 15
    probability: 0.3409
    alternatives: {available_in_silver-at-sony: 0.1364, nikon_the_sony-at-counter: 0.3367, let-at-counter: 0.186}
    source: compiled
    evidence: [camera-shop-0-000005#13, camera-shop-0-000159#4, camera-shop-0-000185#8]
  - rule: IF customer eos_do_beauty_retouching, topic opening_2 THEN say no_not_equipped_with_glamour_retouch-at-canon
    support: 16
    probability: 0.3637
    alternatives: {not_really_no-at-canon: 0.1364, nikon_the_sony-at-counter: 0.3206, let-at-counter: 0.1794}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer version, topic opening_2 THEN say can_i_help-at-middle
    support: 13
    probability: 0.4063
    alternatives: {anything_else-at-sony: 0.0938, let-at-counter: 0.3906, nikon_the_sony-at-counter: 0.1094}
    source: compiled
    evidence: [camera-shop-0-000075#8, camera-shop-0-000133#13, camera-shop-0-000159#1]
  - rule: IF customer canon_eos_have_preset_modes, topic opening_2 THEN say no_not_full_of_preset-at-canon
    support: 13
    probability: 0.325
    alternatives: {not_really_no-at-canon: 0.125, full_of_preset_modes-at-sony: 0.05, nikon_the_sony-at-counter: 0.2971, let-at-counter: 0.2029}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer canon_a_dslr, topic opening_2 THEN say dslr_2-at-canon
    support: 23
    probability: 0.5
    alternatives: {nikon_the_sony-at-counter: 0.3967, let-at-counter: 0.1033}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer weigh_a_lot, topic opening_2 THEN say quite_heavy-at-canon
    support: 9
    probability: 0.3116
    alternatives: {not_really_no-at-sony: 0.2077, no_it_is_not_quite_heavy-at-sony: 0.1039, no_unfortunately_this_one_quite_heavy-at-sony: 0.1039, let-at-counter: 0.2729}
    source: compiled
    evidence: [camera-shop-0-000021#6, camera-shop-0-000123#9, camera-shop-0-000282#4]
  - rule: IF customer how_many_points, topic opening_2 THEN say equipped_with_many_autofocus_points-at-sony
    support: 13
    probability: 0.7007
    alternatives: {equipped_with_many_autofocus_points-at-nikon: 0.1078, not_really_no-at-canon: 0.1078, let-at-counter: 0.0838}
    source: compiled
    evidence: [camera-shop-0-000287#13, camera-shop-0-000371#18, camera-shop-0-000408#27]
  - rule: IF customer sony_full_manual_control, topic opening_2 THEN say fully_manual_if_you_want-at-sony
    support: 22
    probability: 0.5
    alternatives: {nikon_the_sony-at-counter: 0.3385, let-at-counter: 0.1615}
    source: compiled
    evidence: [camera-shop-0-000051#5, camera-shop-0-000052#20, camera-shop-0-000460#3]
  - rule: IF customer come_in_different_colors_2, topic opening_2 THEN say not_really_no-at-canon
    support: 8
    probability: 0.2935
    alternatives: {no_not_available_in_lots-at-canon: 0.2201, no_not_available_in_lots-at-sony: 0.2201, let-at-counter: 0.2662}
    source: compiled
    evidence: [camera-shop-0-000010#11, camera-shop-0-000027#4, camera-shop-0-000107#8]
  - rule: IF customer thank_3, topic opening_2 THEN say thanks_2-at-nikon
    support: 12
    probability: 0.3
    alternatives: {thanks_2-at-canon: 0.1, thanks_2-at-sony: 0.1, nikon_the_sony-at-counter: 0.2921, let-at-counter: 0.2078}
    source: compiled
    evidence: [camera-shop-0-000031#12, camera-shop-0-000057#10, camera-shop-0-000119#13]
  - rule: IF customer coming_before_a_camera, topic opening_2 THEN say let-at-counter
    support: 2
    probability: 0.6847
    alternatives: {nikon_the_sony-at-counter: 0.3153}
    source: compiled
    evidence: [camera-shop-0-001645#7]
  - rule: IF customer what_but_nikon, topic opening_2 THEN say can_i_help-at-middle
    support: 10
    probability: 0.4167
    alternatives: {nikon_4-at-nikon: 0.0834, let-at-counter: 0.2677, nikon_the_sony-at-counter: 0.2323}
    source: compiled
    evidence: [camera-shop-0-000052#1, camera-shop-0-000106#1, camera-shop-0-000194#23]
  - rule: IF customer come_in_red, topic opening_2 THEN say available_in_red-at-nikon
    support: 13
    probability: 0.3824
    alternatives: {not_available_in_red-at-sony: 0.0588, not_really_no-at-sony: 0.0588, nikon_the_sony-at-counter: 0.3387, let-at-counter: 0.1613}
    source: compiled
    evidence: [camera-shop-0-000042#6, camera-shop-0-000114#4, camera-shop-0-000176#3]
  - rule: IF customer sony_mirrorless, topic opening_2 THEN say mirrorless_camera-at-sony
    support: 19
    probability: 0.5
    alternatives: {nikon_the_sony-at-counter: 0.3529, let-at-counter: 0.1471}
    source: compiled
    evidence: [camera-shop-0-000044#6, camera-shop-0-000190#12, camera-shop-0-000221#17]
  - rule: IF customer sony_come_in_pink, topic opening_2 THEN say no_it_is_not_available_in_pink-at-sony
    support: 9
    probability: 0.4541
    alternatives: {available_in_pink-at-nikon: 0.2019, no_it_is_not_available_in_pink-at-canon: 0.1009, let-at-counter: 0.2431}
    source: compiled
    evidence: [camera-shop-0-000128#3, camera-shop-0-000195#3, camera-shop-0-000390#4]
  - rule: IF customer nikon_come_colors, topic opening_2 THEN say available_in_lots_of_colors-at-nikon
    support: 18
    probability: 0.5
    alternatives: {nikon_the_sony-at-counter: 0.4234, let-at-counter: 0.0766}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer come_in_silver_2, topic opening_2 THEN say no_unfortunately_this_one_is_not_available-at-canon
    support: 7
    probability: 0.5
    alternatives: {nikon_the_sony-at-counter: 0.3336, let-at-counter: 0.1664}
    source: compiled
    evidence: [camera-shop-0-000028#16, camera-shop-0-000285#15, camera-shop-0-000403#10]
  - rule: IF customer coolpix_a_dslr, topic opening_2 THEN say no_it_is_not_a_dslr-at-nikon
    support: 13
    probability: 0.4334
    alternatives: {not_really_no-at-nikon: 0.0667, nikon_the_sony-at-counter: 0.3785, let-at-counter: 0.1215}
    source: compiled
    evidence: [camera-shop-0-000057#8, camera-shop-0-000320#4, camera-shop-0-000425#6]
  - rule: IF customer can_i_get_this_nikon_in_black, topic opening_2 THEN say available_in_black-at-nikon
    support: 12
    probability: 0.5
    alternatives: {nikon_the_sony-at-counter: 0.3139, let-at-counter: 0.1861}
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want, topic opening_2 THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 8
    probability: 0.4822
    alternatives: {canon_fully_manual_if_you_want-at-canon: 0.422, nikon_the_sony-at-counter: 0.0958}
    source: compiled
    evidence: [camera-shop-0-000060#6]
  - rule: IF customer able_to_do_long_exposures, topic opening_2 THEN say want_the_canon_it_is_able-at-canon
    support: 5
    probability: 0.2889
    alternatives: {want_the_canon_it_is_able-at-sony: 0.2889, able_to_do_long_exposures_2-at-sony: 0.1734, let-at-counter: 0.2488}
    source: compiled
    evidence: [camera-shop-0-000004#6, camera-shop-0-000147#7, camera-shop-0-000187#13]
  - rule: IF customer camera_come_in_silver, topic opening_2 THEN say available_in_silver-at-nikon
    support: 7
    probability: 0.3929
    alternatives: {no_unfortunately_this_one_is_not_available-at-canon: 0.2806, available_in_silver-at-sony: 0.1123, let-at-counter: 0.2142}
    source: compiled
    evidence: [camera-shop-0-000049#19, camera-shop-0-000526#24, camera-shop-0-000556#7]
  - rule: IF customer one_that_is_more_quite, topic opening_2 THEN say canon_is_the_one-at-canon
    support: 9
    probability: 0.5332
    alternatives: {want_quite_cheap-at-nikon: 0.237, sony_is_the_one-at-sony: 0.1185, let-at-counter: 0.1113}
    source: compiled
    evidence: [camera-shop-0-000094#8, camera-shop-0-000184#8, camera-shop-0-000213#13]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic opening_2 THEN say not_a_mirrorless_camera-at-canon
    support: 7
    probability: 0.35
    alternatives: {not_really_no-at-canon: 0.15, nikon_the_sony-at-counter: 0.3269, let-at-counter: 0.1731}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer points, topic opening_2 THEN say can_i_help-at-middle
    support: 7
    probability: 0.3889
    alternatives: {thanks_2-at-sony: 0.1111, let-at-counter: 0.2597, nikon_the_sony-at-counter: 0.2403}
    source: compiled
    evidence: [camera-shop-0-000006#1, camera-shop-0-000012#1, camera-shop-0-000030#1]
  - rule: IF customer what_colors_does_this_canon_come, topic opening_2 THEN say no_not_available_in_lots-at-canon
    support: 9
    probability: 0.3462
    alternatives: {not_really_no-at-canon: 0.1539, nikon_the_sony-at-counter: 0.3305, let-at-counter: 0.1695}
    source: compiled
    evidence: [camera-shop-0-000094#13, camera-shop-0-000192#8, camera-shop-0-000556#20]
  - rule: IF customer white_sony, topic opening_2 THEN say available_in_white-at-sony
    support: 10
    probability: 0.5
    alternatives: {nikon_the_sony-at-counter: 0.2591, let-at-counter: 0.2409}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000082#6, camera-shop-0-000088#8]
  - rule: IF customer can_i_control_everything_manually_coolpix, topic opening_2 THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 9
    probability: 0.4091
    alternatives: {not_really_no-at-nikon: 0.0909, nikon_the_sony-at-counter: 0.2976, let-at-counter: 0.2024}
    source: compiled
    evidence: [camera-shop-0-000464#3, camera-shop-0-000504#5, camera-shop-0-000539#7]
  - rule: IF customer can_could_tell_me_about, topic opening_2 THEN say nikon_4-at-nikon
    support: 6
    probability: 0.5152
    alternatives: {sony_3-at-sony: 0.3434, let-at-counter: 0.1414}
    source: compiled
    evidence: [camera-shop-0-000075#7, camera-shop-0-000223#2, camera-shop-0-000595#3]
  - rule: IF customer something_equipped_with_many_autofocus_points, topic opening_2 THEN say equipped_with_many_autofocus_points_sony-at-sony
    support: 5
    probability: 0.3955
    alternatives: {want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon: 0.2373, equipped_with_many_autofocus_points_sony-at-nikon: 0.1582, let-at-counter: 0.2091}
    source: compiled
    evidence: [camera-shop-0-000491#4, camera-shop-0-000510#6, camera-shop-0-001183#3]
  - rule: IF customer point_and_shoot_sony, topic opening_2 THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 10
    probability: 0.4167
    alternatives: {not_really_no-at-sony: 0.0834, let-at-counter: 0.2902, nikon_the_sony-at-counter: 0.2098}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000605#10, camera-shop-0-000866#7]
  - rule: IF customer purple, topic opening_2 THEN say available_in_purple-at-nikon
    support: 9
    probability: 0.5
    alternatives: {nikon_the_sony-at-counter: 0.346, let-at-counter: 0.154}
    source: compiled
    evidence: [camera-shop-0-000007#41, camera-shop-0-000026#13, camera-shop-0-000112#3]
  - rule: IF customer something_great_at_high_iso_instead, topic opening_2 THEN say canon_is_the_one_that_is_great_at_high_iso-at-canon
    support: 6
    probability: 0.3334
    alternatives: {great_at_high_iso-at-canon: 0.1667, let-at-counter: 0.2543, nikon_the_sony-at-counter: 0.2457}
    source: compiled
    evidence: [camera-shop-0-001532#6]
  - rule: IF customer nikon_have_artistic_modes, topic opening_2 THEN say not_full_of_artistic_modes-at-nikon
    support: 8
    probability: 0.4
    alternatives: {not_really_no-at-nikon: 0.1, let-at-counter: 0.2612, nikon_the_sony-at-counter: 0.2388}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer nikon_3, topic opening_2 THEN say no_it_is_not_on_the_expensive_side-at-nikon
    support: 5
    probability: 0.3572
    alternatives: {one_is_not_on_the_expensive_side-at-nikon: 0.1429, nikon_the_sony-at-counter: 0.3452, let-at-counter: 0.1548}
    source: compiled
    evidence: [camera-shop-0-000040#4, camera-shop-0-000257#14, camera-shop-0-000440#3]
  - rule: IF customer one_expensive_side, topic opening_2 THEN say expensive_side-at-canon
    support: 5
    probability: 0.4116
    alternatives: {want_the_canon_it_is_on_the_expensive_side-at-canon: 0.4116, let-at-counter: 0.1767}
    source: compiled
    evidence: [camera-shop-0-000001#7, camera-shop-0-000088#21, camera-shop-0-000464#4]
  - rule: IF customer nikon_mirrorless, topic opening_2 THEN say not_a_mirrorless_camera-at-nikon
    support: 9
    probability: 0.3462
    alternatives: {not_really_no-at-nikon: 0.1539, nikon_the_sony-at-counter: 0.3389, let-at-counter: 0.1611}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer heavy, topic opening_2 THEN say quite_heavy-at-canon
    support: 5
    probability: 0.3572
    alternatives: {no_unfortunately_this_one_quite_heavy-at-sony: 0.1429, nikon_the_sony-at-counter: 0.2734, let-at-counter: 0.2266}
    source: compiled
    evidence: [camera-shop-0-000170#7, camera-shop-0-000258#7, camera-shop-0-000680#12]
  - rule: IF customer how_heavy_is_the_canon, topic opening_2 THEN say not_very_light-at-canon
    support: 6
    probability: 0.375
    alternatives: {not_really_no-at-canon: 0.125, nikon_the_sony-at-counter: 0.3173, let-at-counter: 0.1827}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer canon_have_bulb, topic opening_2 THEN say equipped_with_a_bulb-at-canon
    support: 10
    probability: 0.5
    alternatives: {nikon_the_sony-at-counter: 0.4118, let-at-counter: 0.0882}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer nikon_bulb, topic opening_2 THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.5
    alternatives: {nikon_the_sony-at-counter: 0.3422, let-at-counter: 0.1578}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer thank_which, topic opening_2 THEN say thanks_2-at-canon
    support: 6
    probability: 0.4715
    alternatives: {thanks_2-at-sony: 0.3143, let-at-counter: 0.2142}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer one_that_is_more_full_modes, topic opening_2 THEN say sony_is_the_one_that_is_full_modes-at-sony
    support: 6
    probability: 0.5
    alternatives: {nikon_the_sony-at-counter: 0.3284, let-at-counter: 0.1716}
    source: compiled
    evidence: [camera-shop-0-000194#12, camera-shop-0-000448#10, camera-shop-0-000581#18]
  - rule: IF customer camera_expensive, topic opening_2 THEN say expensive_side-at-canon
    support: 6
    probability: 0.5
    alternatives: {nikon_the_sony-at-counter: 0.3631, let-at-counter: 0.1369}
    source: compiled
    evidence: [camera-shop-0-000061#5, camera-shop-0-000331#25, camera-shop-0-000404#17]
  - rule: IF customer sony_have_a_full_frame_sensor, topic opening_2 THEN say not_a_full_frame_camera-at-sony
    support: 7
    probability: 0.3889
    alternatives: {not_really_no-at-sony: 0.1111, nikon_the_sony-at-counter: 0.3359, let-at-counter: 0.1641}
    source: compiled
    evidence: [camera-shop-0-000428#5, camera-shop-0-000546#3, camera-shop-0-000712#11]
  - rule: IF customer eos_cheap, topic opening_2 THEN say not_quite_cheap-at-canon
    support: 5
    probability: 0.5
    alternatives: {nikon_the_sony-at-counter: 0.3019, let-at-counter: 0.1981}
    source: compiled
    evidence: [camera-shop-0-000025#11, camera-shop-0-000429#4, camera-shop-0-000682#8]
  - rule: IF customer nikon_coolpix_come_in_pink, topic opening_2 THEN say available_in_pink-at-nikon
    support: 8
    probability: 0.5
    alternatives: {nikon_the_sony-at-counter: 0.3713, let-at-counter: 0.1287}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer canon_eos_pricey, topic opening_2 THEN say expensive_side-at-canon
    support: 7
    probability: 0.5
    alternatives: {nikon_the_sony-at-counter: 0.3884, let-at-counter: 0.1116}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000105#21, camera-shop-0-000750#5]
  - rule: IF customer how_much_is_this_canon, topic opening_2 THEN say not_really_no-at-canon
    support: 5
    probability: 0.5
    alternatives: {nikon_the_sony-at-counter: 0.2788, let-at-counter: 0.2212}
    source: compiled
    evidence: [camera-shop-0-000042#9, camera-shop-0-000849#5, camera-shop-0-001438#1]
  - rule: IF customer uh, topic opening_2 THEN say anything_else-at-sony
    support: 3
    probability: 0.5
    alternatives: {let-at-counter: 0.3199, nikon_the_sony-at-counter: 0.1801}
    source: compiled
    evidence: [camera-shop-0-000015#7, camera-shop-0-000016#12, camera-shop-0-000307#9]
  - rule: IF customer sony_come_in_black, topic opening_2 THEN say available_in_black-at-sony
    support: 5
    probability: 0.5
    alternatives: {nikon_the_sony-at-counter: 0.3138, let-at-counter: 0.1862}
    source: compiled
    evidence: [camera-shop-0-000086#19, camera-shop-0-000134#2, camera-shop-0-000194#21]
  - rule: IF unknown, topic opening_2 THEN say let-at-counter
    support: 117
    probability: 0.6772
    alternatives: {nikon_the_sony-at-counter: 0.3228}
    source: compiled
    evidence: [camera-shop-0-000037#6, camera-shop-0-000044#1, camera-shop-0-000050#4]
actions:
  family_pictures:
    role: customer
    says: for family pictures
    size: 1448
    examples:
      - family pictures
      - for the family pictures
  thank:
    role: customer
    says:
      - thank you
      - thanks bye
      - okay thanks for the information
      - thank you very much
    size: 1430
    examples:
      - thanks you
      - thank bye
      - thanks for the information
      - thank i you very much
      - thank you a
      - thanks bye uh
      - say thanks for the information
      - thank um you very much
  hi_or_hello:
    role: customer
    says:
      - hi
      - hello
      - good afternoon
      - hi there
      - excuse me
    size: 1391
    examples:
      - hello a
      - afternoon
      - hi there you
      - excuse me i
      - hello so
  think_about:
    role: customer
    says:
      - maybe i'll come back later
      - i'll think it over
      - i need to think about it
      - let me think about it
    size: 906
    examples:
      - maybe i'll come back
      - i'll think it
      - i need to think about
      - let me think about
      - i'll come back later
      - think it over
      - need to think about it
      - let me think about i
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
    examples:
      - much huh
      - let's see
  camera:
    role: customer
    says:
      - i need a new camera
      - can you show me some cameras
      - i'm looking for a camera
      - what cameras do you have
    size: 621
    examples:
      - i need a new
      - can you show me some
      - do you have
      - i need a new come
      - can about show me some cameras
      - looking for a camera
      - what do you have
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
    examples:
      - can you tell me about the nikon
      - an you tell me about the nikon
      - tell me about this
      - you tell me about the nikon coolpix
      - what about the nikon colors
      - had about the nikon coolpix
  tell_me_about:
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
    examples:
      - can you tell me about the canon
      - what's this canon give
      - what about the
      - you tell me about the canon eos
      - what's the canon
      - you tell me about the eos
      - tell me about the canon does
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
    examples:
      - can you tell me about the sony alpha
      - you tell me about the alpha
      - what's the sony
      - about the alpha
      - the sony alpha like
      - what about um the sony alpha
      - you tell me about the sony
      - what about the sony uh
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
    size: 326
    examples:
      - is this easy to just point and shoot
      - is it a point and shoot
      - and is it easy to just point and shoot
      - and is that camera easy to just point and shoot
      - is that one a point and shoot
      - is this camera easy to just point and shoot
      - is this camera a point and shoot
      - is this one easy to just point and shoot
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
      - um how many autofocus points does this camera have
      - um how many autofocus points does this one have
    size: 302
    examples:
      - and how good is the autofocus on this
      - um how many autofocus points does this have
      - how many autofocus points does it have
      - and how good is the autofocus on that one
      - and how good is the autofocus on that camera
      - and how good is the autofocus on it
      - um how many autofocus points does that one have
      - how many autofocus points does this camera have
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
    size: 288
    examples:
      - um does this have retouch effects
      - can this do beauty retouching
      - um does it have retouch effects
      - and can this one do beauty retouching
      - um does this camera have retouch effects
      - um does that camera have retouch effects
      - and can that one do beauty retouching
      - can that camera do beauty retouching
  expensive_or_frame:
    role: customer
    says:
      - is this expensive
      - dslr frame which art hi
      - and does this weigh a lot
      - problem so nice
      - is this camera full frame
      - and is it pricey
      - um is it expensive
      - um is this
    size: 260
    examples:
      - um is this expensive
      - does this weigh a lot
      - um is this camera full frame
      - is it pricey
      - is it expensive
  how_is_the_iso:
    role: customer
    says:
      - um how is the iso on this camera
      - how is the iso on that one
      - and does that one have high iso
      - how is the iso on that camera
      - how is the iso on it
      - does this camera have high iso
      - does this one have high iso
      - um how is the iso on this one
    size: 241
    examples:
      - how is the iso on this camera
      - um how is the iso on that one
      - does that one have high iso
      - um how is the iso on that camera
      - um how is the iso on it
      - and does this camera have high iso
      - and does this one have high iso
  ll:
    role: customer
    says:
      - i'll take the canon
      - okay i think i'll buy the eos
      - i want to buy the canon eos
      - okay i think i'll buy the canon eos
      - i want to buy the eos
      - i'll take this canon
      - okay i think i'll buy this canon
      - i want to buy this canon
      - i'll take the eos
    size: 225
    examples:
      - i'll take the canon eos
      - okay i think i'll buy the
      - i want to buy the canon
      - okay i think i'll buy the canon
      - i want to buy the
      - i'll take this
  thank_would_or_high_or_osaka:
    role: customer
    says:
      - help
      - thank would very much
      - high there
      - some osaka
      - fancy shoot
      - never those
      - good a often
    size: 224
    examples:
      - thank would very retouch
      - high
      - osaka
  ll_2:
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
    examples:
      - i'll take
      - i want to buy the nikon
      - i'll take the nikon
      - okay i think i'll buy this
      - okay i think i'll buy the nikon
      - okay i think i'll by the coolpix
      - i want to buy this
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
      - um does this have artistic modes
      - and are there art filters on this camera
      - and are there art filters on it
      - um does that one have artistic modes
      - are there art filters on that camera
      - um does it have artistic modes
      - does this camera have artistic modes
      - does the eos have artistic modes
  having_a_look_around:
    role: customer
    says:
      - i'm just browsing
      - i'm just having a look around
      - just looking thanks
    size: 199
    examples:
      - just having a look around
      - just looking
      - having a look around
  excuse_or_snapshots:
    role: customer
    says:
      - excuse he
      - makes snapshots
      - its unfortunately quite
      - most right most see out of
      - shoot afternoon
    size: 193
    examples:
      - excuse
      - snapshots
  can_long_exposure:
    role: customer
    says:
      - and can i take long exposure shots with this one
      - um can this do long exposure
      - can i take long exposure shots with it
      - can this camera do long exposure
      - and can i take long exposure shots with that camera
      - can this one do long exposure
    size: 192
    examples:
      - can i take long exposure shots with this
      - can this do long exposure
      - and can i take long exposure shots with it
      - um can this camera do long exposure
      - can i take long exposure shots with that camera
      - um can this one do long exposure
      - and can i take long exposure shots with this camera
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
      - and can i get this canon in purple
      - um does the coolpix come in purple
      - and can i get it in purple
      - um does this sony come i purple
      - does this come in purple
      - um does that camera come in purple
      - and can i get this in purple
      - does it come in purple
  idea_yet_or_hard_to_say:
    role: customer
    says:
      - no idea yet
      - not sure really
      - hmm hard to say
    size: 188
    examples:
      - idea yet
      - hmm hard a to say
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
    examples:
      - i want to buy the sony alpha
      - i'll take the sony
      - okay i think i'll buy the sony
      - want to buy the alpha
  one_or_weigh_a_lot:
    role: customer
    says:
      - is this one heavy
      - does that one have bulb mode
      - does at games come white
      - does that camera weigh a lot
      - and does that one weigh a lot
      - and does this one weigh a lot
      - um is the nikon heavy
      - does it weigh a lot
      - and does the nikon have a full frame sensor
    size: 173
    examples:
      - um is this one heavy
      - um does that one have bulb mode
      - and does that camera weigh a lot
      - does that one weigh a lot
      - does this one weigh a lot
      - is the nikon heavy
      - and does it weigh a lot
      - does the nikon have a full frame sensor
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
    examples:
      - does it have preset modes
      - are there scene modes on that camera
      - does this one have preset modes
      - does this camera have preset modes
      - are there scene modes on this one
      - does that one have preset modes
      - um does it have preset
      - there scene modes on that camera
  full_manual_control:
    role: customer
    says:
      - can i control everything manually on this one
      - does this have full manual control
      - um does this one have full manual control
      - um does that one have full manual control
    size: 160
    examples:
      - can i control everything manually on this
      - um does this have full manual control
      - does this one have full manual control
      - does that one have full manual control
      - and can i control everything manually on this
      - um does this nikon have full manual control
      - this one have full manual control
      - and can i control everything manually on this camera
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
      - and is there a pink one
      - does it come in pink
      - um does that one come in pink
      - does that camera come in pink
      - does this camera come in pink
      - um does this one come in pink
      - is there a pink
      - there a pink one
  scene_modes:
    role: customer
    says:
      - are there scene modes on this camera
      - um does this have preset modes
      - are there scene modes on that one
    size: 149
    examples:
      - are there scene modes on this
      - does this have preset modes
      - and are there scene modes on that one
      - and are there scene modes on this
      - and are there scene modes on this camera
      - um does this canon have preset modes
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
      - um does that one come in red
      - does this camera come in red
      - and can i get this camera in red
      - um does this one come in red
      - can i get this one in red
      - can i get it in red
  silver_one:
    role: customer
    says:
      - is there a silver one
      - um does that one come in silver
      - um does that camera come in silver
    size: 129
    examples:
      - and is there a silver one
      - does that one come in silver
      - does that camera come in silver
      - there a silver one
      - is there a silver
      - iso there a silver one
  full_frame_sensor:
    role: customer
    says:
      - um is this full frame
      - does this have a full frame sensor
      - and does this one have a full frame sensor
      - does that camera have a full frame sensor
      - and does it have a full frame sensor
      - and does that one have a full frame sensor
    size: 125
    examples:
      - is this full frame
      - and does this have a full frame sensor
      - does this one have a full frame sensor
      - and does that camera have a full frame sensor
      - does it have a full frame sensor
      - does that one have a full frame sensor
      - is this full
      - does the alpha have a full frame sensor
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
      - and is there a white version of this one
      - does this come in white
      - and is there a white version of that camera
      - um does it come in white
      - um does that camera come in white
      - um does this one come in white
      - um does that one come in white
      - is there a white version of this camera
  manual_control:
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
      - does it have full manual control
      - can i control everything manually on it
      - um does this camera have full manual control
      - can i control everything manually on that camera
      - um does that camera have full manual control
      - and can i control everything manually on that one
      - does the nikon have full manual control
      - and can i control everything manually on
  canon_eos:
    role: customer
    says:
      - are there scene modes on the canon eos
      - is the canon eos expensive
    size: 122
    examples:
      - um is the canon eos expensive
      - is the eos expensive
      - and are there scene modes on the canon
  how_heavy:
    role: customer
    says:
      - and how heavy is this sony
      - um is that camera light
      - is it light
      - how heavy is this camera
      - and how heavy is that camera
      - and how heavy is it
      - um is that one light
      - um is this one light
    size: 119
    examples:
      - and how heavy is this
      - is that camera light
      - um is it light
      - how heavy is this
      - how heavy is that camera
      - how heavy is it
      - is that one light
      - is this one light
  dslr_camera:
    role: customer
    says:
      - and is this a proper dslr camera
      - is this a dslr
      - um is this camera a dslr
      - is that camera a dslr
      - is this one a proper dslr camera
      - um is that one a dslr
      - is this camera a proper dslr camera
    size: 115
    examples:
      - um is this a dslr
      - is this camera a dslr
      - um is that camera a dslr
      - is that one a dslr
      - this camera a proper dslr camera
      - is this a proper dslr camera
  sony:
    role: customer
    says:
      - and can this sony do beauty retouching
      - how is the iso on the sony
      - can you tell me glamour this sony
    size: 113
    examples:
      - can this sony do beauty retouching
      - and is this sony easy to out point shoot
      - um how is the iso on the sony
      - can you tell me glamour the coolpix
      - and can the sony do beauty retouching
  modes:
    role: customer
    says:
      - um does that camera have preset modes
      - are there scene modes on it
      - um does this camera come in white
      - does thing have art modes
      - does this one have pet modes
    size: 110
    examples:
      - does that camera have preset modes
      - and are there scene modes on it
      - does this camera come in white
      - does this canon have art modes
      - does that camera have pet modes
      - that camera have preset modes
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
      - is it cheap
      - how much is this camera
      - and how much is that camera
      - is that camera cheap
      - and how much is it
      - is this camera cheap
      - it cheap
      - how much is the canon eos
  nikon:
    role: customer
    says:
      - and are there art filters on the nikon
      - does the nikon coolpix come in red
      - is there something available in lots of colors instead of this
    size: 102
    examples:
      - are there art filters on the nikon
      - is there something available in black instead of this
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
      - does this come in black
      - and can i get it in black
      - and can i get that camera in black
      - um does that one come in black
      - does this one come in black
      - and can i get the nikon in black
      - um does the canon eos come in black
  how_much_2:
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
      - and how much is this camera
      - um is this cheap
      - and how much is that one
      - um is that one cheap
      - um is this one cheap
      - and how much is this one
      - and how much is
  mirrorless:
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
      - this mirrorless
      - is the sony one of those mirrorless cameras
  pricey:
    role: customer
    says:
      - is this pricey
      - is that camera pricey
      - is that one expensive
      - is this one expensive
      - is this one pricey
    size: 88
    examples:
      - and is this pricey
      - and is that camera pricey
      - um is that one expensive
      - um is this one expensive
      - is that one pricey
      - that camera pricey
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
      - is it full frame
      - is that camera full frame
      - is this one full frame
      - um is that one full frame
      - and does this camera have a full frame sensor
      - um is it full
      - as that camera full frame
      - this one full frame
  high_iso:
    role: customer
    says:
      - and does this have high iso
      - does it have high iso
      - how is the iso on this sony
    size: 79
    examples:
      - does this have high iso
      - and does it have high iso
      - um how is the iso on this sony
      - and does the alpha have high iso
      - and does it have high
      - have high iso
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
      - and can i control everything manually on the canon eos
      - um does the canon eos have full manual control
      - and can i control everything manually on the eos
      - um does this canon have full manual control
      - does the canon have full manual control
      - and can i control everything manually on the sony
      - does the canon eos have full manual control
      - can i control everything manually on the sony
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
      - and are there scene modes on the nikon coolpix
      - um does the coolpix have preset modes
      - um does the nikon coolpix have preset modes
      - are there scene modes on the coolpix
      - and are there scene modes on this nikon
      - does this nikon have preset modes
      - um does the nikon have preset modes
      - and are there scene modes on the nikon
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
      - and what colors does this one come in
      - does that one come in different colors
      - does this one come in different colors
      - um does this camera come in different colors
      - and what colors does that camera come if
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
      - and is the nikon easy to just point and shoot
      - is the nikon coolpix a point and shoot
      - and is this nikon easy to just point and shoot
      - and is the nikon coolpix easy to just points and shoot
      - um is this nikon a point and shoot
      - the nikon a point and shoot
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
      - and are there scene modes on the sony
      - um does the alpha have preset modes
      - and are there scene modes on this sony
      - does this sony have preset modes
      - does the sony have preset modes
      - are there scene modes on the alpha
      - are there scene modes on the sony alpha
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
      - um how is the iso on the canon eos
      - and does the canon have high iso
      - does the canon eos have high iso
      - and does the eos have high iso
      - does this canon have high iso
      - um how is it the iso on this canon
      - um how is the iso on the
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
      - and can i take long exposure shots with the canon eos
      - um can the eos do long exposure
      - um can that camera do long exposure
      - um can the canon do long exposure
      - can this canon do long exposure
      - can i take long exposure shots with the canon
  one:
    role: customer
    says:
      - um does this one have artistic modes
      - are there art filters on this one
      - um does that camera have artistic modes
    size: 61
    examples:
      - does this one have artistic modes
      - and are there art filters on this one
      - does that camera have artistic modes
      - art filters on this one
      - does that camera have artistic
      - does this one have artistic
      - are there art filters an this one
  light:
    role: customer
    says:
      - is this light
      - is this camera light
      - how heavy is this one
      - and how heavy is that one
    size: 61
    examples:
      - um is this light
      - um is this camera light
      - and how heavy is this one
      - how heavy is that one
      - um iso this camera light
      - heavy is this nikon
  can_this_do_bulb:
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
      - can that camera do bulb exposures
      - does this camera have bulb mode
      - and can that one do bulb exposures
      - um does that camera have bulb mode
      - and can this do bulb expert
      - can this camera do bulb exposures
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
      - um how is the iso on the nikon coolpix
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
      - um can it do long exposure
      - um can this sony do long exposure
      - um can the alpha do long exposure
      - and can i take long exposure shots with the sony alpha
      - and can i take long exposure shots with the alpha
      - this sony do long exposure
      - can the sony alpha do long exposure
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
      - camera come in black
      - can i get that one in back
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
      - and is this camera one of those mirrorless cameras
      - is that one one of those mirrorless cameras
      - and is this one one of those mirrorless cameras
      - his it one of those mirrorless cameras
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
  tell_about:
    role: customer
    says:
      - tell about this nikon
      - can you tell be about the nikon
    size: 50
    examples:
      - what around this nikon
      - what about then coolpix
      - tell about this sony
  what_colors_come:
    role: customer
    says:
      - and what colors does this sony come in
      - what colors does it come in
      - and what colors does that one come in
    size: 48
    examples:
      - and what colors does this come in
      - and what colors does it come in
      - what colors does that one come in
      - and what colors does this camera come in
      - what colors does this come in
      - what colors does this camera come in
  alpha:
    role: customer
    says:
      - are there art filters on the sony alpha
      - does the alpha have artistic modes
    size: 47
    examples:
      - are there art filters on the sony
      - um does the alpha have artistic modes
      - and are there art filters on the sony alpha
      - does the sony alpha have artistic modes
      - and are there art filters on the sony
      - are there art filters on the alpha
  one_that_is_more_available:
    role: customer
    says:
      - do you have one that is more available in white
      - do you have one that is more available in silver
      - is there something available in silver instead of this
    size: 47
    examples:
      - is there something mirrorless camera instead of that one
      - you have one that is more available in white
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
      - can the nikon do beauty retouching
      - does the nikon have retouch effects
      - um does the coolpix have retouch effects
      - does this nikon have retouch effects
      - and can the nikon coolpix do beauty
      - and can this nikon do beauty retouching
  full_frame_canon:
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
      - is the canon full frame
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
      - tell me about the in
      - tell me about the camera
      - tell me about the sorry
      - tell me about the stopping
      - tell me
  canon:
    role: customer
    says:
      - are there art filters on the canon
      - does this canon have artistic modes
      - are there art filters on this canon
      - does the canon eos have artistic modes
    size: 43
    examples:
      - are there art filters on the canon eos
      - um does this canon have artistic modes
      - and are there art filters on this canon
      - and are there art filters on the canon
      - does the canon have artistic modes
      - and are there art filters on the canon eos
      - um this canon have artistic modes
  something_dslr_instead:
    role: customer
    says:
      - do you have one that is more very light
      - is there something dslr instead of this
    size: 42
    examples:
      - do you have one that is more available in black
      - is there something dslr instead of it
      - do you have one that is more mirrorless camera
      - is there something dslr instead of that one
      - do you have one that is more
      - is other something dslr instead of this camera
  nikon_2:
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
      - how much is the coolpix
      - how much is this nikon
      - um is the nikon cheap
      - is this nikon cheap
      - is the nikon coolpix cheap
      - how much is the nikon coolpix
      - much is this nikon
  black_camera:
    role: customer
    says:
      - and can i get this canon in black
      - um does that camera come in black
    size: 40
    examples:
      - does that camera come in black
      - um does that camera come and in black
      - can i get this canon in black
      - and can i get this in black
  how_much_3:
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
      - and how much is the alpha
      - is this sony cheap
      - how much is the sony alpha
      - is the sony alpha cheap
      - how much is the sony also
  canon_easy_to_just_point:
    role: customer
    says:
      - is this canon easy to just point and shoot
      - and is the canon easy to just point and shoot
      - um is this canon a point and shoot
    size: 38
    examples:
      - and is this canon easy to just point and shoot
      - is the canon easy to just point and shoot
      - is this canon a point and shoot
      - this canon easy to just point and shoot
      - is this canon a point and
      - is this canon easy to just point and
      - is canon easy to just point and
  sony_2:
    role: customer
    says:
      - how heavy is the sony alpha
      - um is this sony light
      - is the alpha light
      - um does this sony come in red
    size: 37
    examples:
      - how heavy is the alpha
      - is this sony light
      - is the sony alpha light
      - does this sony come in red
      - and how heavy is the sony alpha
      - um is the sony light
      - the sony alpha light
      - and how heavy is the sony
  bulb_mode:
    role: customer
    says:
      - um does this have bulb mode
      - um does this one have bulb mode
    size: 37
    examples:
      - does this have bulb mode
      - does this one have bulb mode
      - um does the nikon coolpix have bulb mode
      - um does this one have bulb mode and
      - um does this sony have bulb mode
      - does this one have bulb more
      - um does the coolpix have bulb mode
      - does have bulb mode
  one_that_is_more_available_2:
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
      - do your had one that is more available in lots of colors
      - is there something available in purple instead of that one
      - is the there something available in purple instead of that camera
  how_autofocus_sony:
    role: customer
    says:
      - how many autofocus points does the sony alpha have
      - how good is the autofocus on the alpha
      - and how good is the autofocus on the sony alpha
      - how many autofocus points does the sony have
    size: 36
    examples:
      - how many autofocus points does the alpha have
      - and how good is the autofocus on the alpha
      - and how good is the autofocus on the sony
      - um how many autofocus points does the sony have
      - um how many autofocus points does the sony alpha have
  camera_mirrorless:
    role: customer
    says:
      - his
      - is that camera mirrorless
    size: 33
    examples:
      - his there
      - um is that camera mirrorless
  thank_2:
    role: customer
    says: thank
    size: 32
    examples:
      - thanks
  much:
    role: customer
    says:
      - you very much
      - okay for the information
    size: 31
    examples:
      - that you very much
      - than you very much
      - very much
  bulb_exposures:
    role: customer
    says:
      - can this one do bulb exposures
      - um does the sony alpha have bulb mode
    size: 31
    examples:
      - and can this one do bulb exposures
      - does the sony alpha have bulb mode
      - and one do bulb exposures
      - can this one bulb exposures
      - um does the eos have bulb mode
      - can this sony do bulb exposures
      - and can this sony do bulb exposures
  canon_weigh_a_lot:
    role: customer
    says:
      - is this heavy
      - and does this canon weigh a lot
      - um is the canon heavy
    size: 31
    examples:
      - um is this heavy
      - and does the canon weigh a lot
      - does this canon weigh a lot
  one_do_long_exposure:
    role: customer
    says:
      - um can that one do long exposure
      - and can i take long exposure shots with that one
    size: 30
    examples:
      - can that one do long exposure
      - can i take long exposure shots with that one
      - um can that one do long
      - an i you take long exposure shot with that one
      - um can that one do exposure
      - um that one do long exposure
      - um that one do long exposures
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
      - is it a proper
      - one a dslr
      - um is it a
  nikon_light:
    role: customer
    says:
      - and how heavy is the nikon coolpix
      - um is this nikon light
      - um is the nikon coolpix light
    size: 29
    examples:
      - how heavy is the nikon coolpix
      - is this nikon light
      - and how heavy is the coolpix
      - um is the nikon light
      - and how heavy is the nikon
      - is the nikon light
  can_long_exposure_2:
    role: customer
    says:
      - and can i take long exposure shots with the coolpix
      - can the coolpix do long exposure
      - can this nikon do long exposure
    size: 28
    examples:
      - can i take long exposure shots with the coolpix
      - um can the coolpix do long exposure
      - um can this nikon do long exposure
      - an i take long exposure shots with the coolpix
      - the coolpix do long exposure
      - i take long exposure shots with the else
      - and can take long shots with the coolpix
  come_in_silver:
    role: customer
    says: does this come in silver
    size: 28
    examples:
      - um does this come in silver
      - does this sony come in silver
      - um does this nikon come in silver
      - does this nikon come in silver
      - um does the nikon come in silver
  eos_do_beauty_retouching:
    role: customer
    says:
      - can the canon eos do beauty retouching
      - um does the eos have retouch effects
    size: 28
    examples:
      - and can the canon eos do beauty retouching
      - does the eos have retouch effects
      - can the eos do beauty retouching
      - the canon eos do beauty retouching
      - and can the canon um eos do beauty retouching
      - an the eos do beauty retouching
  version:
    role: customer
    says:
      - version
      - the then
      - she
    size: 28
    examples:
      - good version
      - then
  canon_eos_have_preset_modes:
    role: customer
    says:
      - are there scene modes on the eos
      - um does the canon eos have preset modes
    size: 28
    examples:
      - and are there scene modes on the eos
      - does the canon eos have preset modes
      - um does they canon eos have preset modes
  canon_a_dslr:
    role: customer
    says:
      - is the canon a dslr
      - is this canon a proper dslr camera
      - and is the canon eos a proper dslr camera
    size: 28
    examples:
      - is the canon eos a dslr
      - and is this canon a proper dslr camera
      - and is the eos a proper dslr camera
      - um is the canon a dslr
      - is the canon a proper dslr camera
      - is the canon eos a proper dslr camera
      - is this canon a dslr
      - its this canon a proper dslr camera
  weigh_a_lot:
    role: customer
    says:
      - um is this camera heavy
      - does this camera weigh a lot
      - does the alpha weigh a lot
    size: 27
    examples:
      - is this camera heavy
      - and does this camera weigh a lot
      - does the sony alpha weigh a lot
      - um the is this camera heavy
      - does this camera weigh a long
      - and does the alpha weigh a lot
  how_many_points:
    role: customer
    says:
      - how many autofocus points does that camera have
      - um how many outdoors points does this sony give
    size: 26
    examples:
      - um many outdoors points does the canon have
      - how many autofocus points does that
      - um how many autofocus points does that camera
      - um how autofocus points does that camera have
      - uh how many autofocus its does that camera have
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
      - does the alpha have full manual control
      - um does the sony alpha have and full manual control
  much_2:
    role: customer
    says:
      - uh much
      - take bye
    size: 25
    examples:
      - much
  come_in_different_colors_2:
    role: customer
    says: does this come in different colors
    size: 25
    examples:
      - does the eos come in different colors
      - um does this come in different colors
      - does this canon come in different colors
      - um does this sony come in different colors
  thank_3:
    role: customer
    says:
      - thank you very
      - bye
    size: 25
    examples:
      - thank you very uh
      - than bye
      - thank you very retouch
      - thank you very uh much
  coming_before_a_camera:
    role: customer
    says:
      - about subject
      - i'm coming before a camera
    size: 25
  what_but_nikon:
    role: customer
    says:
      - good
      - what but nikon
    size: 24
    examples:
      - what but the nikon
  come_in_red:
    role: customer
    says:
      - um does it come in red
      - does the nikon come in red
    size: 24
    examples:
      - does it come in red
      - um does the nikon come in red
      - um does the coolpix come in red
      - this nikon come in red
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
      - um does this come in pink
      - does this come in pink
      - does the sony come in pink
      - um does this sony come in pink
      - does this sony come in pink
  nikon_come_colors:
    role: customer
    says:
      - um does the nikon come in different colors
      - and what colors does the coolpix come in
    size: 22
    examples:
      - does the nikon come in different colors
      - what colors does the coolpix come in
      - um does this nikon come in different colors
      - and what colors does the nikon coolpix come in
      - um does the nikon coolpix come in different colors
      - and what colors does the nikon come in
      - does the nikon coolpix come in different colors
      - what colors does the nikon come in
  art_filters_on_that_one:
    role: customer
    says: are there art filters on that one
    size: 21
    examples:
      - and are there art filters on that one
      - there art filters on that one
      - and hard there art filters on that one
  come_in_silver_2:
    role: customer
    says:
      - um does it come in silver
      - um does this camera have
    size: 20
    examples:
      - does it come in silver
      - does this camera have
      - um does the eos come in silver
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
      - is the coolpix a dslr
      - and is that camera a proper dslr camera
      - um is the nikon coolpix a dslr
  can_i_get_this_nikon_in_black:
    role: customer
    says:
      - can i get this nikon in black
      - does the nikon come in black
    size: 19
    examples:
      - and can i get this nikon in black
      - um does the nikon come in black
      - can i get the coolpix in red
      - an can i get this a nikon in black
  one_that_is_more_fully_manual_if_you_want:
    role: customer
    says: do you have one that is more fully manual if you want
    size: 18
    examples:
      - do you have one that is more fully manual if your want
  able_to_do_long_exposures:
    role: customer
    says: do you have one that is more able to do long exposures
    size: 18
    examples:
      - is there something able to do long exposures instead of this camera
      - have one that is more able to do long exposures
      - is there something able to do long exposures instead of this
      - do about have one that is able to do long excuse
      - is there something able to do long exposures instead of that one
      - is there something able to do long exposures instead of
      - is there something able to do long exposures instead of that camera
  camera_come_in_silver:
    role: customer
    says:
      - does this camera come in silver
      - um does this one come in silver
    size: 18
    examples:
      - um does this camera come in silver
      - does this one come in silver
      - this camera come in silver
  white_version:
    role: customer
    says: is there a white version of it
    size: 17
    examples:
      - and is there a white version of it
      - is there a white version of
      - and is a white version of it
      - and is there a white version of the canon
  one_that_is_more_quite:
    role: customer
    says: do you have one that is more quite cheap
    size: 17
    examples:
      - do you have one that is more quite heavy
      - have one that is more quite heavy
      - do you have one thank is more quite can
  canon_one_of_those_mirrorless_cameras:
    role: customer
    says: is the canon one of those mirrorless cameras
    size: 17
    examples:
      - is this canon one of those mirrorless cameras
      - and is the canon one of those mirrorless cameras
      - is the canon one of those
  points:
    role: customer
    says:
      - points
      - if
    size: 17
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
  white_sony:
    role: customer
    says:
      - and is there a white version of the sony
      - does this sony come in white
    size: 16
    examples:
      - is there a white version of the sony
      - does the sony come in white
      - um dog this sony come in white
      - does the sony come in purple
      - us does sony come in white
  can_i_control_everything_manually_coolpix:
    role: customer
    says: can i control everything manually on the nikon coolpix
    size: 15
    examples:
      - can i control everything manually on the nikon
      - and can i control everything manually on the nikon coolpix
      - can i control everything manually on the coolpix
      - and can i control everything manually on the coolpix
      - and can i control everything manually on the nikon
      - can i control everything manually long the coolpix
  can_could_tell_me_about:
    role: customer
    says:
      - can could tell me about the coolpix
      - can you tell he about the sony
    size: 15
    examples:
      - can could tell me about the sony
      - can could tell me about the alpha
      - tell he about the canon
      - can could tell me about this nikon
      - can tell he about the coolpix
      - can could tell about the eos
  something_equipped_with_many_autofocus_points:
    role: customer
    says: is there something equipped with many autofocus points instead of this one
    size: 14
    examples:
      - is there something equipped with many autofocus points instead of this
      - there something equipped with many autofocus points instead of this
      - is there something equipped with many autofocus points instead of that
      - is there something equipped with bulb mode instead of this
      - is there something equipped with bulb mode instead of this camera
  something_fully_manual_if_you_want_instead:
    role: customer
    says: is there something fully manual if you want instead of this one
    size: 14
    examples:
      - is there something fully manual if you want instead of this camera
      - is there something fully manual if you want instead of it
      - is there something fully manual if you want instead of that one
      - is there something fully manual if you want instead of that come
      - is there something fully manual if your want instead of this
  most_thank_exposure:
    role: customer
    says: most thank exposure exposure
    size: 14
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
  purple:
    role: customer
    says:
      - does this nikon come in purple
      - and can i get that one in purple
    size: 14
    examples:
      - um does this nikon come in purple
      - can i get that one in purple
  one_that_is_more_equipped:
    role: customer
    says: do you have one that is more equipped with bulb mode
    size: 13
    examples:
      - do you have one that is more equipped with glamour retouch effects
  something_full_of_preset_modes_instead:
    role: customer
    says: is there something full of preset modes instead of this camera
    size: 13
    examples:
      - is there something full of artistic modes instead of this
      - is there something full of preset modes instead of this
      - is there something full of preset modes instead of this one
      - is there something full of preset modes instead of that camera
      - there something full of preset modes instead of that camera
      - is there something full of artistic modes instead of this one
  something_great_at_high_iso_instead:
    role: customer
    says: is there something great at high iso instead of this one
    size: 13
    examples:
      - is there something great at high iso instead of this
      - is there something great at high iso instead of it
      - is there something great at high iso instead of that one
      - is other something great at high iso instead of this camera
  nikon_have_artistic_modes:
    role: customer
    says: does this nikon have artistic modes
    size: 13
    examples:
      - um does this nikon have artistic modes
      - does the nikon have artistic modes
      - this nikon have artistic modes
      - um does the nikon have artistic modes
      - up does the nikon have artistic modes
  shot_photos_canon:
    role: customer
    says: shot photos canon
    size: 13
  nikon_3:
    role: customer
    says:
      - is the nikon expensive
      - and its the nikon pricey
    size: 13
    examples:
      - um is the nikon coolpix mirrorless
      - um is the nikon expensive
      - is the nikon pricey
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
  nikon_mirrorless:
    role: customer
    says:
      - is this nikon mirrorless
      - and is the nikon one of those mirrorless cameras
    size: 13
    examples:
      - is the nikon mirrorless
      - is this nikon one of those mirrorless cameras
      - um is this nikon mirrorless
      - is the nikon one of those mirrorless cameras
      - um is the nikon mirrorless
  can_i_control_nothing_manually_on_this_one:
    role: customer
    says: can i control nothing manually on this one
    size: 13
    examples:
      - can i control nothing manually on that one
      - an i control nothing manually on it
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
      - how heavy is the eos
      - and how heavy is the canon eos
      - and how heavy is the canon
      - how heavy is the canon eos
  canon_have_bulb:
    role: customer
    says:
      - does this canon have bulb mode
      - can the canon do bulb exposures
    size: 12
    examples:
      - um does this canon have bulb mode
      - and can the canon do bulb exposures
      - does the canon have bulb mode
      - can this canon do bulb exposures
      - does them canon have bulb mode
      - and can this canon do bulb exposures
  thank_i_ll_buy:
    role: customer
    says:
      - okay i thank i'll buy this canon
      - i'll the nikon
    size: 12
    examples:
      - okay i thank i'll buy this nikon
      - day i thank i'll buy the canon
      - okay in thank i'll buy this sony
  nikon_bulb:
    role: customer
    says: and can the nikon coolpix do bulb exposures
    size: 12
    examples:
      - does the nikon have bulb mode
      - um does this nikon have bulb mode
      - does this nikon have bulb mode
      - do these nikon have bulb mode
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
      - do you have one that is more full of preset
      - do you have one that is more full of preset modes
      - do about have one that is more full of preset modes
  camera_expensive:
    role: customer
    says: is that camera expensive
    size: 10
    examples:
      - um is that camera expensive
      - is this camera expensive
      - that camera expensive
      - um is this camera expensive
  sony_have_a_full_frame_sensor:
    role: customer
    says: and does this sony have a full frame sensor
    size: 10
    examples:
      - does this sony have a full frame sensor
      - and does the sony have a full frame sensor
      - do the sony have a full frame sensor
  eos_cheap:
    role: customer
    says: is the eos cheap
    size: 9
    examples:
      - is the canon eos cheap
      - um is the eos cheap
      - as the eos cheap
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
  you:
    role: customer
    says: you
    size: 8
  canon_eos_pricey:
    role: customer
    says: and is the canon eos pricey
    size: 8
    examples:
      - is the canon eos pricey
      - and is the canon pricey
  something_equipped_with_glamour_retouch_effects:
    role: customer
    says: is there something equipped with glamour retouch effects instead of that camera
    size: 8
    examples:
      - is there something equipped with glamour retouch effects instead of that one
      - is there something equipped with glamour retouch effects instead of this camera
      - is there something equipped with glamour retouch effects instead of it
      - is you there something equipped with glamour retouch effects instead of that camera
      - is these something equipped with glamour retouch effects instead of this camera
  something_quite_cheap_instead:
    role: customer
    says: is there something quite cheap instead of this
    size: 8
    examples:
      - is there something quite cheap instead of this one
      - is there something quite cheap instead of it
      - is there something quite cheap instead of that one
  white_version_of_the_nikon:
    role: customer
    says: and is there a white version of the nikon coolpix
    size: 8
    examples:
      - is there a white version of the nikon
      - white version of the nikon
  and:
    role: customer
    says: and
    size: 8
  say_:
    role: customer
    says: say okay
    size: 8
  night_iso:
    role: customer
    says: does this have night iso
    size: 8
    examples:
      - and does it have night iso
      - and does the canon have night iso
      - modes that have night iso
  one_that_is_more_equipped_with_many_autofocus:
    role: customer
    says: do you have one that is more equipped with many autofocus points
    size: 7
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
  i:
    role: customer
    says: i
    size: 6
  i_2:
    role: customer
    says: i here
    size: 6
  tell_me_about_sony:
    role: customer
    says: tell me about his sony
    size: 6
    examples:
      - can you tell me about his sony
      - all me about his sony
      - tell me about his canon
  point_any_shoot:
    role: customer
    says: is it a point any shoot
    size: 6
    examples:
      - um is this fine a point any shoot
  come_in_fine:
    role: customer
    says: um does this one come in fine
    size: 6
    examples:
      - do the come in fine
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
  one_have_full_manual_colors:
    role: customer
    says: does that one have full manual colors
    size: 6
  alpha_expensive:
    role: customer
    says: is the alpha expensive
    size: 5
    examples:
      - is the sony alpha expensive
  uh:
    role: customer
    says: uh
    size: 5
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
  one_a_proper_mostly_camera:
    role: customer
    says: and is this one a proper mostly camera
    size: 5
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
  easy_out_point_around_shoot:
    role: customer
    says: is the easy easy so out point around shoot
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
  sony_come_in_black:
    role: customer
    says: does this sony come in black
    size: 5
    examples:
      - the sony come in black
      - um does the sony come in black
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
  can_i_help-at-middle:
    role: agent
    says:
      - hi are you looking for anything in particular
      - hello can i help you
      - welcome how can i help
      - good afternoon how can i help today
    location: middle
    size: 1345
    examples:
      - hi are you looking for anything in
      - hello can i help
      - welcome how can i
      - afternoon how can i help today
      - hi are you looking for anything in particular uh
      - hello can i you
      - welcome how can
      - shoot afternoon how can i help today
  nikon_the_sony-at-middle:
    role: agent
    says:
      - over here we have the nikon, the sony and the canon
      - we have three cameras the nikon, the sony and the canon
    location: middle
    size: 606
    examples:
      - over here we have the nikon, the sony and
      - we have three cameras the nikon, the sony and the
      - over here we have the nikon, the sony
      - have three cameras the nikon, the sony and the canon
      - over here we have the nikon, the sony and the
      - we three cameras the nikon, the sony and the canon
      - here we have the nikon, the sony and the canon
      - we have three camera the nikon, the sony and the
  canon_it_is_a_great_camera-at-canon:
    role: agent
    says: this is the canon it is a great camera
    location: canon
    size: 394
    examples:
      - this is the canon it is a great
      - this is the canon it is a
      - his is the canon it is a great camera
      - this is the canon it is
      - this is the canon it a great cameras
      - this is the canon it a great camera
      - this is the canon is a great camera
  equipped_with_many_autofocus_points-at-nikon:
    role: agent
    says:
      - yes it is equipped with many autofocus points
      - yeah this one is equipped with many autofocus points
    location: nikon
    size: 292
    examples:
      - it is equipped with many autofocus points
      - this one is equipped with many autofocus points
      - at is equipped with many autofocus points
      - yeah these one is equipped with many autofocus points
      - is equipped with many autofocus points
      - mention it is equipped with many autofocus points
      - pets it is equipped with many autofocus points
      - yes it is equipped with many autofocus lots
  no_not_fully_manual_if_you_want-at-nikon:
    role: agent
    says:
      - no unfortunately this one is not fully manual if you want
      - no it is not fully manual if you want
    location: nikon
    size: 90
    examples:
      - unfortunately this one is not fully manual if you want
      - not fully manual if you want
      - this one is not fully manual if you want
      - no its is not fully manual if you and want
      - no unfortunately this is not fully manual if you want
      - no it its not fully manual if you want
      - no unfortunately this one is not fully manual if your want
      - no is not fully manual you want
  anything_else-at-nikon:
    role: agent
    says:
      - is there anything else you'd like to know
      - anything else i can help with
      - any other questions
    location: nikon
    size: 724
    examples:
      - is there anything else you'd like to
      - else i can help with
      - any other
      - is there anything else you'd like
      - anything else i can help
      - other questions
      - is there anything else you'd like to no
      - anything else i can help high
  light_2-at-sony:
    role: agent
    says: yes it is very light
    location: sony
    size: 170
    examples:
      - it is very light
      - is very light
      - does it is very light
      - pets it is very light
      - if is very light
      - it is very
      - it oh is very light
  time-at-sony:
    role: agent
    says:
      - of course
      - no problem come back any time
      - sure take your time
    location: sony
    size: 914
    examples:
      - course
      - problem come back any time
      - sure take your time uh
      - no problem come back any
      - do problem come back any time
  let-at-middle:
    role: agent
    says:
      - okay i see
      - okay let me show you
      - sure i have just the thing
      - great let's have a look
    location: middle
    size: 1320
    examples:
      - okay i i see
      - okay let me show
      - sure have just the thing
      - great let's have look
      - i see
      - let me show you
      - sure i have just thing
      - great let's have as look
  equipped_with_glamour_retouch_effects-at-nikon:
    role: agent
    says:
      - it is equipped with glamour retouch effects
      - yeah this one is equipped with glamour retouch effects
    location: nikon
    size: 141
    examples:
      - yes it is equipped with glamour retouch effects
      - yeah this one is glamour retouch effects
      - then you want the nikon it is equipped with glamour retouch effects
      - it is equipped with glamour retouch
      - i is equipped with glamour retouch effects
      - it is equipped with glamour retouch expert
  all_no-at-nikon:
    role: agent
    says: not all no
    location: nikon
    size: 30
    examples:
      - all no
  full_of_preset_modes-at-nikon:
    role: agent
    says:
      - yes it is full of preset modes
      - yeah this one is full of preset modes
    location: nikon
    size: 445
    examples:
      - it is full of preset modes
      - this one is full of preset modes
      - is full of preset modes
      - yeah this one is full of preset mode
      - yes it is full of preset mode
      - yeah this one is full of preset modes which
      - yes it is full of preset
      - is that it is full of preset modes
  sony_3-at-sony:
    role: agent
    says:
      - the sony is one of our most popular models
      - this is the sony it is a great camera
      - let me introduce the sony
    location: sony
    size: 393
    examples:
      - the sony is one of our most popular
      - this is the sony it is a great
      - me introduce the sony
      - sony is one of our most popular models
      - this is the sony it is a great come
      - let introduce the sony
      - the sony is of our most popular models
      - this is the sony its is a great camera
  not_really_no-at-canon:
    role: agent
    says: not really no
    location: canon
    size: 1293
    examples:
      - not really no you
      - not really no oh
      - not really no it
      - not really no the
      - not really no so
      - not really no and
      - not really no uh
  thanks_2-at-canon:
    role: agent
    says:
      - great thanks for your time have a great afternoon
      - have a nice day
      - thank you for coming
      - thanks for stopping by
    location: canon
    size: 1485
    examples:
      - great thanks for your time have a
      - a nice day
      - thanks you for coming
      - thank for stopping by
      - great thanks for your time have a great
      - had a nice day
  not_very_light-at-canon:
    role: agent
    says:
      - no unfortunately this one is not very light
      - no it is not very light
    location: canon
    size: 56
    examples:
      - unfortunately this one is not very light
      - it is not very light
      - no unfortunately fine is not very light
      - is not very light
      - no unfortunately this one is no very light
      - no you it its not very light
  expensive_side-at-canon:
    role: agent
    says:
      - yes it is on the expensive side
      - yeah this one is on the expensive side
    location: canon
    size: 103
    examples:
      - it is on the expensive side
      - yeah these one is on the expensive side
      - the canon is the one that is on the expensive side
      - one is on the expensive side
      - yes it is on the expensive side it
      - yeah this one is on the expensive
      - go it is on the expensive side
      - yes i is on the expensive side
  point_and_shoot_camera-at-nikon:
    role: agent
    says:
      - it is a point and shoot camera
      - yeah this one is a point and shoot camera
    location: nikon
    size: 177
    examples:
      - yes it is a point and shoot camera
      - yeah thing one is a point and shoot camera
      - this camera is a point and shoot camera
      - point and shoot camera
      - its is a point and shoot camera
      - is a point and shoot camera
      - a point and shoot camera
  ll_3-at-nikon:
    role: agent
    says:
      - excellent choice let's go to the counter
      - great i'll ring you up at the counter
      - thank you i'll get one for you
    location: nikon
    size: 608
    examples:
      - choice let's go to the counter
      - i'll ring you up at the counter
      - thank you i'll get one for
      - excellent choice a let's go to the counter
      - great i'll ring you up at the
      - i'll get one for you
      - excellent choice let's go to them counter
      - great i'll ring you up at
  thanks_2-at-nikon:
    role: agent
    says:
      - great thanks for your time have a great afternoon
      - have a nice day
      - thank you for coming
      - thanks for stopping by
    location: nikon
    size: 1485
  all_no-at-middle:
    role: agent
    says: not all no
    location: middle
    size: 30
  nikon_4-at-nikon:
    role: agent
    says:
      - this is the nikon it is a great camera
      - the nikon is one of our most popular models
      - let me introduce the nikon
    location: nikon
    size: 397
    examples:
      - this is the nikon it is a
      - nikon is one of our most popular models
      - let me introduce the
      - this is the nikon it is a great
      - the nikon is one of our most
      - let me introduce the hiking
      - the nikon it is a great camera
  what-at-middle:
    role: agent
    says:
      - what sort of pictures do you take
      - what will you mostly use the camera for
    location: middle
    size: 366
    examples:
      - sort of pictures do you take
      - will you mostly use the camera for
      - what sort of pictures do
      - what will you mostly use
      - what sort of pictures do you
      - what you mostly use the camera for
      - what sort of pictures do you make
      - what will you mostly use he camera for
  want_the_canon_it_is_able-at-sony:
    role: agent
    says: then you want the canon it is able to do long exposures
    location: sony
    size: 12
    examples:
      - then you want the sony it is able to do long exposures
      - then you want the canon it is able to
      - then you want the canon it is able
      - then you and want the it is able to do long exposures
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
    size: 1485
  able_to_do_long_exposures_2-at-sony:
    role: agent
    says:
      - yes it is able to do long exposures
      - yeah this one is able to do long exposures
    location: sony
    size: 284
    examples:
      - it is able to do long exposures
      - this one is able to do long exposures
      - is able to do long exposures
      - one is able to do long exposures
      - to do long exposures
      - yeah this one is able to do coming exposures
      - the sony is the one that is able to do long exposures
      - mention it is able to do long exposures
  available_in_black-at-sony:
    role: agent
    says:
      - it is available in black
      - yeah this one is available in black
      - yes it iso available in look
    location: sony
    size: 200
    examples:
      - yes it is available in black
      - yeah this one is available in
      - it iso available in
      - is available in black
      - yeah this one is available
      - available in black
      - this one is available in black
      - it is available in black uh
  fully_manual_if_you_want-at-sony:
    role: agent
    says:
      - yes it is fully manual if you want
      - yeah this one is fully manual if you want
    location: sony
    size: 309
    examples:
      - it is fully manual if you want
      - this one is fully manual if you want
      - is fully manual if you want
      - one is fully manual if you want
      - fully manual if you want
      - yeah this one is fully manual if you
      - yes it is fully manual if you
      - it is fully manual if you
  not_great_at_high_iso-at-sony:
    role: agent
    says:
      - no it is not great at high iso
      - no unfortunately this one is not great at high iso
    location: sony
    size: 187
    examples:
      - is not great at high iso
      - unfortunately this one is not great at high iso
      - no it is not great at high
      - no unfortunately this one is not great at high
      - not great at high iso
      - no unfortunately this one is not great at high into
      - this one is not great at high iso
      - no unfortunately this one is you not great at high iso
  equipped_with_many_autofocus_points-at-sony:
    role: agent
    says:
      - yes it is equipped with many autofocus points
      - yeah this one is equipped with many autofocus points
    location: sony
    size: 292
  light_which_makes_it_good_for_the_outdoors-at-nikon:
    role: agent
    says: yes it is very light which makes it good for the outdoors
    location: nikon
    size: 26
    examples:
      - yeah this one is very light which makes it good for the outdoors
      - it is very light which makes it good for the outdoors
      - this camera is very light which makes it good for the outdoors
      - i should mention it is very light which makes it good for the outdoors
      - one nice thing is that it is very light which makes it good for the outdoors
      - yeah this one is very light which makes good for the outdoors
  available_in_silver-at-nikon:
    role: agent
    says:
      - it is available in silver
      - yeah this one is available in silver
      - it is available in
    location: nikon
    size: 158
    examples:
      - yes it is available in silver
      - one is available in silver
      - it is available in give
      - available in silver
      - yeah one is available in silver
      - is that it is available in silver
      - thing one is available in silver
      - in silver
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
    size: 107
    examples:
      - it is a full frame camera
      - yeah this one is at full frame camera
      - no it is a full frame camera
      - yeah this one is a full frame camera which makes you at look for sort
      - it is a full frame
      - it is a full frame i
  mirrorless_camera-at-sony:
    role: agent
    says:
      - it is a mirrorless camera
      - yeah this one is a mirrorless camera
    location: sony
    size: 71
    examples:
      - yes it is a mirrorless camera
      - this one is a mirrorless camera
      - is a mirrorless camera
      - one is a mirrorless camera
      - it is a mirrorless
      - yeah this one is a mirrorless
      - yes it is a mirrorless
      - yeah this is a mirrorless camera
  ll_3-at-sony:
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
  full_of_preset_modes-at-sony:
    role: agent
    says:
      - yes it is full of preset modes
      - yeah this one is full of preset modes
    location: sony
    size: 445
  no_unfortunately_this_one_quite_heavy-at-sony:
    role: agent
    says: no unfortunately this one is not quite heavy
    location: sony
    size: 35
    examples:
      - unfortunately this one is not quite heavy
      - no this one is not quite heavy
      - no unfortunately this one its not quite heavy
      - no unfortunately this one is know quite heavy
  available_in_silver-at-sony:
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
  no_not_available_in_lots-at-sony:
    role: agent
    says:
      - no unfortunately this one is not available in lots of colors
      - no it is not available in lots of colors
    location: sony
    size: 77
    examples:
      - no unfortunately this one is not available in lots of
      - no it is not available in lots
      - this one is not available in lots of colors
      - no its is not available in lots of course
      - no unfortunately this one is not available in lots
      - no counter this is not available in lots of colors
      - go unfortunately this one is not available in lots of colors
      - no it is not available in of colors
  canon_is_the_one-at-canon:
    role: agent
    says:
      - the canon is the one that is quite heavy
      - then you want the canon it is quite heavy
    location: canon
    size: 24
    examples:
      - the canon is the one that is a dslr
      - then you want the canon it is available in black
      - the canon is the one that is available in black
      - canon is the one i that is quite heavy
      - the canon is the one that is uh in
  available_in_black-at-canon:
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
      - it is not a point and shoot camera
      - no unfortunately this one is not a point and shoot
      - no it is not a point and shoot cameras
      - this one is not a point and shoot camera
      - no its is not a point and shoot camera
      - no unfortunately this is not a point and shoot cameras
      - no it is not a point and shoot
      - no unfortunately one is not a point and shoot camera
  can_i_help-at-canon:
    role: agent
    says:
      - hi are you looking for anything in particular
      - hello can i help you
      - welcome how can i help
      - good afternoon how can i help today
    location: canon
    size: 1345
  nikon_it_is_available-at-nikon:
    role: agent
    says:
      - then you want the nikon it is available in red
      - the nikon is the one that is available in purple
      - then you want the nikon it is very light
    location: nikon
    size: 75
    examples:
      - then you want the nikon it is available in black
      - the nikon is the one that is available in pink
      - then you want the sony it is very light
      - then you want the nikon it is available in silver
      - the nikon is the one that is available in red
      - then you want the nikon it is available in pink
      - the nikon is the one that is available in lots of colors
      - then you want the nikon it is available in purple
  all_in_red-at-nikon:
    role: agent
    says: this camera is all in red
    location: nikon
    size: 12
    examples:
      - it its all in red
  want_the_sony_it_is_fully_manual-at-sony:
    role: agent
    says:
      - then you want the sony it is fully manual if you want
      - the sony is the one that is fully manual if you want
    location: sony
    size: 15
  no_not_equipped_with_glamour_retouch-at-canon:
    role: agent
    says:
      - no unfortunately this one is not equipped with glamour retouch effects
      - no it is not equipped with glamour retouch effects
    location: canon
    size: 185
    examples:
      - no unfortunately this one is not equipped with glamour retouch pets
      - no it not equipped with glamour retouch effects
      - unfortunately this one is not equipped with glamour retouch effects
      - no it is not equipped with it glamour retouch effects
      - no unfortunately this one is not equipped with glamour
      - is not equipped with glamour retouch effects
      - go unfortunately this one is not equipped with glamour retouch effects
      - no it is not equipped with glamour retouch
  dslr_2-at-canon:
    role: agent
    says:
      - yes it is a dslr
      - yeah this one is a dslr
    location: canon
    size: 76
    examples:
      - it is a dslr
      - this one is a dslr
      - is a dslr
      - one is a dslr
      - does it is a dslr
      - a dslr
      - no it is a dslr you
  not_available_in_red-at-canon:
    role: agent
    says:
      - no it is not available in red
      - no unfortunately this one is not available in red
    location: canon
    size: 79
    examples:
      - it is not available in red
      - unfortunately this one is not available in red
      - is not available in red
      - no unfortunately um this one is not available in red
      - no is not available in red
      - no unfortunately this is no available in red
  anything_else-at-canon:
    role: agent
    says:
      - is there anything else you'd like to know
      - anything else i can help with
      - any other questions
    location: canon
    size: 724
  all_no-at-canon:
    role: agent
    says: not all no
    location: canon
    size: 30
  not_available_in_purple-at-canon:
    role: agent
    says:
      - no it is not available in purple
      - no unfortunately this one is not available in purple
      - no it is not available in
    location: canon
    size: 102
    examples:
      - go it is not available in purple
      - unfortunately this one is not available in purple
      - no it is not available
      - no it not available in purple
      - do unfortunately this one is not available in purple
      - no it is not available purple
      - do unfortunately this is not available in purple
      - no it is not available uh in purple
  no_it_is_not_quite_heavy-at-nikon:
    role: agent
    says: no it is not quite heavy
    location: nikon
    size: 37
    examples:
      - it is not quite heavy
      - no it not quite heavy
      - no it is it not quite heavy
      - no it is not quite and heavy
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
      - yes it is available in purple
      - this one is available in purple
      - yes it his available in purple
      - yeah this one is available purple
  no_unfortunately_this_one-at-sony:
    role: agent
    says: no unfortunately this one is not
    location: sony
    size: 10
    examples:
      - no unfortunately this one is
      - no unfortunately this one is not a
      - no unfortunately this one
  not_really_no-at-nikon:
    role: agent
    says: not really no
    location: nikon
    size: 1293
  one_of_our_most_popular_models-at-canon:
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
      - the any is one of our most popular models
      - the nikon one of our most popular models
      - the nikon his one of our most popular models
      - the is one of our most models
  ll_3-at-canon:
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
    examples:
      - no problem i'll be at
      - okay get me know if you need help
      - your time let me know if you have questions
      - problem i'll be at the counter
      - let me know if you need help
      - sure take your time let me know if you
      - no problem i'll be at the control
      - okay let me know if you need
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
    examples:
      - yes it is available in white
      - no it is available in white
      - it it is available in white
      - in white
  available-at-sony:
    role: agent
    says: yes it as available in black
    location: sony
    size: 12
    examples:
      - it as available in
      - it as available in white
      - it as available an black
  no_not_equipped_with_glamour_retouch-at-sony:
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
    examples:
      - no if is not a dslr
      - no unfortunately this one is not and a dslr
      - no it is not
      - no unfortunately this one not a dslr
      - is not a dslr
      - no unfortunately this on is not a dslr
      - no it is not a
      - not it is not a dslr
  no_not_available_in_lots-at-canon:
    role: agent
    says:
      - no unfortunately this one is not available in lots of colors
      - no it is not available in lots of colors
    location: canon
    size: 77
  not_a_mirrorless_camera-at-canon:
    role: agent
    says:
      - no it is not a mirrorless camera
      - no unfortunately this one is not a mirrorless camera
    location: canon
    size: 92
    examples:
      - it is not a mirrorless camera
      - no unfortunately this one is not a mirrorless games
      - not it is not a mirrorless camera
      - no unfortunately this one is not i a mirrorless camera a
      - do it is not a mirrorless camera
      - no you it um is not a mirrorless camera
  no_it_is_not_equipped_with_a_bulb_mode-at-nikon:
    role: agent
    says:
      - no it is not equipped with a bulb mode
      - no unfortunately this one is not equipped with a bulb mode
    location: nikon
    size: 77
    examples:
      - not equipped with a bulb mode
      - no this one is not equipped with a bulb mode
      - no this is not equipped with a bulb mode
      - no unfortunately this one is not equipped a bulb mode
      - no it is not equipped with at bulb mode
      - no unfortunately this fine is not equipped with a bulb mode
      - this camera his equipped with a bulb mode
  now_unfortunately_this_one_is_not_available-at-canon:
    role: agent
    says: now unfortunately this one is not available which
    location: canon
    size: 7
    examples:
      - now unfortunately this is not available in
      - now unfortunately this one is and not available in white
  quite_heavy-at-canon:
    role: agent
    says:
      - yes it is quite heavy
      - yeah this one is quite heavy
    location: canon
    size: 64
    examples:
      - it is quite heavy
      - yeah this come is quite heavy
      - is quite heavy
      - years it is quite heavy
  light_2-at-nikon:
    role: agent
    says: yes it is very light
    location: nikon
    size: 170
  not_great_at_high_iso-at-nikon:
    role: agent
    says:
      - no it is not great at high iso
      - no unfortunately this one is not great at high iso
    location: nikon
    size: 187
  full_of_artistic_modes-at-sony:
    role: agent
    says:
      - it is full of artistic modes
      - yeah this one is full of artistic modes
      - yes it is full of artistic modes which makes it great for pet pictures
      - yeah this one is full of artistic modes which makes it great for family and friends
    location: sony
    size: 114
    examples:
      - yes it is full of artistic modes
      - this one is full of artistic modes
      - it is full of artistic modes which makes it great for pet pictures
      - it is full of artistic modes which makes it great for family and friends
      - is full of artistic modes
      - yeah this one is full if artistic modes
      - yeah this one is full of artistic modes which makes it great for pet pictures
      - yes it is full of artistic modes which makes it great for family and friends
  no_know_available-at-sony:
    role: agent
    says: no unfortunately this one is know available in purple
    location: sony
    size: 8
    examples:
      - not unfortunately this one is know available in lots of
      - no i is know available in purple
      - no it is know available in pink
      - no is know available in real
  quite_cheap-at-sony:
    role: agent
    says:
      - yes it is quite cheap
      - yeah this one is quite cheap
    location: sony
    size: 213
    examples:
      - it is quite cheap
      - real this one is quite cheap
      - is quite cheap
      - yeah their one is quite cheap
      - this is quite cheap
      - i is quite cheap
      - this camera it is quite cheap
      - thing is quite cheap
  great_at_high_iso-at-canon:
    role: agent
    says:
      - yes it is great at high iso
      - yes it is great at high iso which makes it suitable for night shots
      - yeah this one is great at high iso
    location: canon
    size: 186
    examples:
      - it is great at high iso
      - yeah this one is great at high iso which makes it suitable for night shots
      - one is great at high iso
      - this camera is great at high iso
      - it is great at high iso which makes it suitable for night shots
      - then you want the canon it is great at high iso
      - yes it is great at high iso which makes it
      - great at high iso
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
  what_kind_of_photos-at-canon:
    role: agent
    says: what kind of photos do you like to take
    location: canon
    size: 129
    examples:
      - kind of photos do you like to take
      - what kind of photos do you like
      - what kind photos do you like to take
      - what kind of photos do you into take
      - what kind of photos do you like to
      - of photos do you like to take
      - photos do you like to take
  should_mention_it_is_available-at-nikon:
    role: agent
    says:
      - i should mention it is available in black
      - it is available i back
    location: nikon
    size: 52
    examples:
      - i should mention it is available in
      - nice thing is that it is available i back
      - i should mention it is available
      - i should mention it is available black
      - i should mention it is available in uh black
  quite_cheap-at-nikon:
    role: agent
    says:
      - yes it is quite cheap
      - yeah this one is quite cheap
    location: nikon
    size: 213
  what_kind_of_photos-at-middle:
    role: agent
    says: what kind of photos do you like to take
    location: middle
    size: 129
  available_in_black-at-nikon:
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
    examples:
      - is not available in pink
      - not available in pink
      - no it a is not available in pink
      - no it is not available so in pink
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
  nikon_the_sony-at-counter:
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
      - then you want the canon it is a full frame camera
      - them you want the canon it is a dslr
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
  not_quite_cheap-at-canon:
    role: agent
    says:
      - no it is not quite cheap
      - no unfortunately this one is not quite cheap
    location: canon
    size: 58
    examples:
      - it is not quite cheap
      - no unfortunately this one is not quite
      - no it is not quite the cheap
      - unfortunately this one is not quite
      - now if is not quite cheap
  now-at-nikon:
    role: agent
    says: not really now
    location: nikon
    size: 37
    examples:
      - no really now
      - lot really now
  available_in_red-at-nikon:
    role: agent
    says:
      - yes it is available in red
      - yeah this one is available in red
    location: nikon
    size: 68
    examples:
      - it is available in red
      - is available in red
      - if is available in red
  equipped_with_a_bulb-at-canon:
    role: agent
    says:
      - yes it is equipped with a bulb mode
      - yeah this one is equipped with a bulb mode
      - it is equipped with an
    location: canon
    size: 81
    examples:
      - it is equipped with a bulb mode
      - yeah this one is equipped with a bulb models
      - it is equipped with
      - yes it is equipped with a bulb
      - yeah this one is equipped with a bulb more
      - the canon is the one that is equipped with a bulb mode
      - that it is equipped with a bulb mode
      - is that it is equipped with a bulb mode
  available_in_lots_of_colors-at-nikon:
    role: agent
    says:
      - it is available in lots of colors
      - yeah this one is available in lots of colors
    location: nikon
    size: 70
    examples:
      - yes it is available in lots of colors
      - yeah one is available in lots of colors
      - is available in lots of colors
      - yeah this and one is available in lots of colors
      - available in lots of colors
      - yeah this one you is available in lots of colors
      - it is available in lots of
      - yeah this is available in lots of colors
  no_it_is_not_a_point_and_shoot_camera-at-sony:
    role: agent
    says:
      - no it is not a point and shoot camera
      - no unfortunately this one is not a point and shoot camera
    location: sony
    size: 191
  no_unfortunately_this_one_is_not_available-at-canon:
    role: agent
    says:
      - no unfortunately this one is not available in silver
      - no it is not available in silver
    location: canon
    size: 54
    examples:
      - no unfortunately this one is not available
      - it is not available in silver
      - no unfortunately this one is not available in
      - no unfortunately this one is not available in silver i
      - no unfortunately this one is not available in point
  not_available_in_purple-at-sony:
    role: agent
    says:
      - no it is not available in purple
      - no unfortunately this one is not available in purple
      - no it is not available in
    location: sony
    size: 102
  ring_you_up_at_the_counter-at-sony:
    role: agent
    says: get ring you up at the counter
    location: sony
    size: 28
    examples:
      - ring you up at the counter
      - you up at the counter
      - great ring you up at the counter
      - great us ring you up at the counter
  thanks_3-at-sony:
    role: agent
    says: thanks for by
    location: sony
    size: 17
    examples:
      - thanks for
  not_full_of_artistic_modes-at-nikon:
    role: agent
    says:
      - no it is not full of artistic modes
      - no unfortunately this one is not full of artistic modes
    location: nikon
    size: 184
    examples:
      - it is not full of artistic modes
      - unfortunately this one is not full of artistic modes
      - no it is not full of artistic
      - this one is not full of artistic modes
      - no it is not full of artistic modes you
      - no unfortunately this is not full of artistic modes
      - go it is not full of artistic modes
      - now it is not full of artistic modes
  ring_you_up_at_the_counter-at-canon:
    role: agent
    says: get ring you up at the counter
    location: canon
    size: 28
  no_not_full_of_preset-at-canon:
    role: agent
    says:
      - no unfortunately this one is not full of preset modes
      - no it is not full of preset modes
    location: canon
    size: 102
    examples:
      - no unfortunately this one is not full of preset
      - no it is not full of preset
      - unfortunately this one is not full of preset modes
      - do it is not full of preset modes
      - no unfortunately this on is not full of preset modes
      - no it is not full of
      - no unfortunately this one is not full if preset modes
      - no it his not full of preset modes
  full_of_preset_modes-at-canon:
    role: agent
    says:
      - yes it is full of preset modes
      - yeah this one is full of preset modes
    location: canon
    size: 445
  able_to_do_long_exposures_2-at-canon:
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
  not_full_of_artistic_modes-at-canon:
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
  not_available_in_white-at-nikon:
    role: agent
    says:
      - no unfortunately this one is not available in white
      - no it is not available in white
    location: nikon
    size: 87
    examples:
      - no counter this one is not available in white
      - it is not available in white
      - no before this one is not available in white
      - is not available in white
      - no unfortunately this one is not in white
      - not available in white
      - no it its not available in white
  no_it_is_not_able-at-nikon:
    role: agent
    says:
      - no it is not able to do long exposures
      - no unfortunately this one is not able to do long exposures
    location: nikon
    size: 99
    examples:
      - no its is not able to do long exposures
      - no unfortunately this one is not able to do
      - no it is not able to do long
      - no unfortunately one is not able to do long exposures
      - not able to do long exposures
      - no unfortunately this one is not able to
      - no it is not able to do
      - no unfortunately this one is not able to do exposures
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
    examples:
      - it is not on the expensive side
      - no it is not on the expensive side i
      - no it not on the expensive side
      - no i is not on the expensive side
      - no it as not on the expensive side
      - no it is not on it the expensive side
      - no it is not on expensive side
  camera_is_on_the_expensive_side-at-canon:
    role: agent
    says: this camera is on the expensive side
    location: canon
    size: 14
    examples:
      - these camera is on the expensive side
      - this camera is on the so expensive side
      - this camera is on the experienced side
  not_available_in_red-at-sony:
    role: agent
    says:
      - no it is not available in red
      - no unfortunately this one is not available in red
    location: sony
    size: 79
  one_is_not_full_or_artistic_mode-at-nikon:
    role: agent
    says: no unfortunately this one is not full or artistic mode
    location: nikon
    size: 5
    examples:
      - this one is not full or artistic modes
      - no counter this one is not full or artistic modes
      - unfortunately this long is not full or artistic modes
  not_equipped_with_many_autofocus_points-at-canon:
    role: agent
    says:
      - no it is not equipped with many autofocus points
      - no unfortunately this one is not equipped with many autofocus points
    location: canon
    size: 82
    examples:
      - now it is not equipped with many autofocus points
      - no unfortunately this one is not equipped with many autofocus point
      - it is not equipped with many autofocus points
      - no unfortunately this one is not equipped with
      - is not equipped with many autofocus points
      - no unfortunately his one is not equipped with many autofocus point
      - not equipped with many autofocus points
  one_nice_thing_is_that_it_is_fully_manual-at-canon:
    role: agent
    says: one nice thing is that it is fully manual if you want
    location: canon
    size: 31
    examples:
      - one nice thing is that it is fully manual if
      - one nice thing is that it its fully manual you want
  not_a_mirrorless_camera-at-nikon:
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
    examples:
      - yes it is available in pink
      - one is available in pink
      - it and is available in pink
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
    examples:
      - fine nice thing is that it is available in silver
      - one nice thing is thank it is available in silver
      - one nice thing as that if is available in silver
  not_a_full_frame_camera-at-nikon:
    role: agent
    says:
      - no unfortunately this one is not a full frame camera
      - no it is not a full frame camera
    location: nikon
    size: 121
    examples:
      - unfortunately this one is not a full frame camera
      - not it is not a full frame camera
      - no unfortunately this one is not a full frame
      - no it iso not a full frame camera i
      - this one is not a full frame camera
      - no it as not a full frame
      - one is not a full frame camera
      - not it is not a full frame later
  should_mention_it_is_available-at-canon:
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
    size: 170
  should_mention_it_is_quite_heavy-at-canon:
    role: agent
    says: i should mention it is quite heavy
    location: canon
    size: 29
    examples:
      - i should mention is quite heavy
      - i should mention i is quite heavy
  camera_is_a_dslr-at-canon:
    role: agent
    says: this camera is a dslr
    location: canon
    size: 24
    examples:
      - thing camera is a dslr
  sony_it_is_available-at-sony:
    role: agent
    says:
      - then you want the sony it is available in white
      - the sony is the one that is available in white
    location: sony
    size: 26
    examples:
      - then you want the sony it is a mirrorless camera
      - the sony is the one that is available in silver
      - you want the sony it is available in white
      - the sony is the one that is available in black
      - then you want the sony it is available in black
      - the mention is the one that is available in pink
      - then you want the sony it is available in silver
  what-at-sony:
    role: agent
    says:
      - what sort of pictures do you take
      - what will you mostly use the camera for
    location: sony
    size: 366
  one_is_not_on_the_expensive_side-at-sony:
    role: agent
    says: no unfortunately this one is not on the expensive side
    location: sony
    size: 40
    examples:
      - this one is not on the expensive side
  want_the_canon_it_is_on_the_expensive_side-at-canon:
    role: agent
    says: then you want the canon it is on the expensive side
    location: canon
    size: 6
    examples:
      - you want the canon it is on the expensive side
      - then you want the canon it his on the expensive side
      - then you any the canon it is on the expensive side
  full_frame_camera_which_makes_it_good-at-canon:
    role: agent
    says: yes it is a full frame camera which makes it good for art school
    location: canon
    size: 23
    examples:
      - it is a full frame camera which makes it good for art school
      - this camera is a full frame camera which makes it good for art school
      - yeah this one is a full frame camera which makes it good for art school
      - is a full frame camera which makes it good for art school
      - camera is a full frame camera which makes it good for art school
      - i should mention it is a full frame camera which makes it good for art school
      - one nice thing is that it is a full frame camera which makes it good for art school
  let_me_shot-at-middle:
    role: agent
    says: okay let me shot you
    location: middle
    size: 6
    examples:
      - only let me shot you
      - day let me shots your
  lot-at-canon:
    role: agent
    says: lot really no
    location: canon
    size: 16
    examples:
      - lot really
  one_nice_thing_bulb-at-canon:
    role: agent
    says: one nice thing is that it is equipped with a bulb mode
    location: canon
    size: 24
    examples:
      - one nice thing is that it is equipped with an bulb
      - one nice thing is that it its purple with a bulb mode
      - one uh thing is that if is equipped with a bulb mode
  no_it_is_not_quite_heavy-at-sony:
    role: agent
    says: no it is not quite heavy
    location: sony
    size: 37
  no_unfortunately_this_one_quite_heavy-at-nikon:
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
  nice_thing_is_that_it_is_available-at-nikon:
    role: agent
    says: one nice thing is that it is available in black
    location: nikon
    size: 57
    examples:
      - one nice thing is that it is available in
      - one nice thing is that it is available
      - thing is that it is available in black
      - on nice thing is that it is available in black
      - one nice thing is that it is in black
      - one nice thing is that it its available in black
      - nice thing is that it is available in thank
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
  not_a_full_frame_camera-at-sony:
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
  not_available_in_white-at-canon:
    role: agent
    says:
      - no unfortunately this one is not available in white
      - no it is not available in white
    location: canon
    size: 87
  what_kind_of_photos-at-nikon:
    role: agent
    says: what kind of photos do you like to take
    location: nikon
    size: 129
  camera_is_very_light-at-sony:
    role: agent
    says: this camera is very light
    location: sony
    size: 29
    examples:
      - camera is very light
      - this camera is very night
  one_is_not_on_the_expensive_side-at-nikon:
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
  light_which_makes_it_good_for_the_outdoors-at-sony:
    role: agent
    says: yes it is very light which makes it good for the outdoors
    location: sony
    size: 26
  canon_it_is_a_great_camera-at-nikon:
    role: agent
    says: this is the canon it is a great camera
    location: nikon
    size: 394
  one_of_our_most_popular_models-at-nikon:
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
      - the sony is the one that is quite cheap
      - the sony is the one that is a mirrorless camera
      - the sony is the one that is a
  nikon_is_the_one_that_is_equipped_with_glamour-at-nikon:
    role: agent
    says: the nikon is the one that is equipped with glamour retouch effects
    location: nikon
    size: 6
    examples:
      - the nikon is he one that is equipped with glamour retouch
  nikon_4-at-sony:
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
    examples:
      - this camera is available red
      - this camera is available uh in red
  expensive_side-at-sony:
    role: agent
    says:
      - yes it is on the expensive side
      - yeah this one is on the expensive side
    location: sony
    size: 103
  sony_is_the_one_that_is_full_modes-at-sony:
    role: agent
    says: the sony is the one that is full of artistic modes
    location: sony
    size: 12
    examples:
      - the sony is the one that is full of
      - the sony is the one that its full of artistic mode
      - the sony is the one that as full of modes
  how_cats_i_help-at-middle:
    role: agent
    says: good afternoon how cats i help today
    location: middle
    size: 6
    examples:
      - welcome how cats i help
  should_mention_it_is_available-at-sony:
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
  ring_you_up_at_the_counter-at-nikon:
    role: agent
    says: get ring you up at the counter
    location: nikon
    size: 28
  dslr_2-at-sony:
    role: agent
    says:
      - yes it is a dslr
      - yeah this one is a dslr
    location: sony
    size: 76
  great_i_ll_ring_you_but_at_the_counter-at-nikon:
    role: agent
    says: great i'll ring you but at the counter
    location: nikon
    size: 11
    examples:
      - great i'll ring you but at counter
      - real i'll ring you but at them counter
  no_it_is_not_equipped_with_a_bulb_mode-at-sony:
    role: agent
    says:
      - no it is not equipped with a bulb mode
      - no unfortunately this one is not equipped with a bulb mode
    location: sony
    size: 77
  what_kind_of_photos-at-sony:
    role: agent
    says: what kind of photos do you like to take
    location: sony
    size: 129
  not_suitable_in_white-at-nikon:
    role: agent
    says: no it is not suitable in white
    location: nikon
    size: 26
  no_not_equipped_with_glamour_retouch-at-nikon:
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
  thank_could_for_coming-at-canon:
    role: agent
    says: thank could for coming
    location: canon
    size: 5
  lot-at-sony:
    role: agent
    says: lot really no
    location: sony
    size: 16
  canon_it_is_a_great_camera-at-sony:
    role: agent
    says: this is the canon it is a great camera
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
    examples:
      - for coming
      - that you for coming
      - think you for coming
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
    size: 107
  counter-at-canon:
    role: agent
    says: of counter
    location: canon
    size: 12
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
      - no oh i is not a point any shoot camera
      - this one is a point and shot camera which it suitable sports
      - then the you want the hiking it is a point any shoot camera
      - no unfortunately this one not a point and shots camera i
      - this come is a point and shot camera which make it suitable for travel
      - yeah this one is a point any shot camera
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
  available_fine-at-sony:
    role: agent
    says: yes it is available fine what
    location: sony
    size: 15
  great_i_ll_ring_you_but_at_the_counter-at-canon:
    role: agent
    says: great i'll ring you but at the counter
    location: canon
    size: 11
  coming-at-sony:
    role: agent
    says: you for coming
    location: sony
    size: 26
  no_it_is_not_able_2-at-nikon:
    role: agent
    says: no it is not able in need
    location: nikon
    size: 7
    examples:
      - it is not able in need
      - no it is not able in white
      - no it is not able in pink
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
  nikon_the_long_and_the_canon-at-counter:
    role: agent
    says: here we have the nikon, the long and the canon
    location: counter
    size: 5
    examples:
      - three the nikon, the long and the canon
      - me have three cameras the nikon, the long and the canon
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
  let_s_have_a_look-at-middle:
    role: agent
    says: let's have a look
    location: middle
    size: 13
    examples:
      - preset let's have a look
      - real let's have a look
      - great a let's have a look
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
  camera_is_equipped_retouch_effects-at-nikon:
    role: agent
    says: this camera is equipped with glamour retouch effects
    location: nikon
    size: 13
    examples:
      - this camera is equipped with games retouch effects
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
  available_um_i_black-at-sony:
    role: agent
    says: yes it is available um i black
    location: sony
    size: 8
  available_an_pink-at-nikon:
    role: agent
    says: yeah this one is available an pink the
    location: nikon
    size: 5
    examples:
      - yeah this on is available an pink
  no_it_is_not_able-at-canon:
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
  often_course-at-canon:
    role: agent
    says: often course
    location: canon
    size: 8
  nikon_4-at-canon:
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
    sha256: 2bcfafad27202617604d9389c025c90031612b0bc26df4b93fdd6d7ff4c5d9f5
