# camera-shop: compiled by cuecard from build/camera-shop.jsonl (2000 interactions, 26129 turns).
# 8 topics (closing, opening, canon, nikon, sony, closing_3, closing_2, opening_2), 188 customer acts, 193 agent acts, 606 rules.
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
    customer_acts: 210
    agent_acts: 246
    customer_clustered: 0.9017
    agent_clustered: 0.8482
    topics: 8
    rules: 606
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
      - let_me_know-at-counter
      - how_cats_i_help-at-middle
    triggers:
      - hi_or_hello
      - having_a_look_around
      - family_pictures
      - can_i_help-at-middle
      - nikon_the_sony-at-middle
      - let-at-middle
      - what-at-middle
      - let_me_know-at-middle
      - let_me_know-at-counter
      - how_cats_i_help-at-middle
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
      - full_frame_camera_which_makes_it_good-at-canon
      - lot-at-canon
      - not_available_in_white-at-canon
      - want_quite_cheap-at-nikon
      - not_suitable_in_white-at-canon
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
      - full_frame_camera_which_makes_it_good-at-canon
      - lot-at-canon
      - not_available_in_white-at-canon
      - thanks_3-at-canon
      - want_quite_cheap-at-nikon
      - not_suitable_in_white-at-canon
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
      - not_a_full_frame_camera-at-nikon
      - sony_it_is_available-at-sony
      - want_the_canon_it_is_on_the_expensive_side-at-canon
      - no_unfortunately_this_one_quite_heavy-at-nikon
      - nice_thing_is_that_it_is_available-at-nikon
      - what-at-nikon
      - what_kind_of_photos-at-nikon
      - one_is_not_on_the_expensive_side-at-nikon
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
      - not_a_full_frame_camera-at-nikon
      - sony_it_is_available-at-sony
      - want_the_canon_it_is_on_the_expensive_side-at-canon
      - no_unfortunately_this_one_quite_heavy-at-nikon
      - nice_thing_is_that_it_is_available-at-nikon
      - what-at-nikon
      - let-at-nikon
      - what_kind_of_photos-at-nikon
      - one_is_not_on_the_expensive_side-at-nikon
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
    alternatives: {let-at-counter: 0.1604}
    source: compiled
    evidence: [camera-shop-0-000002#2, camera-shop-0-000004#3, camera-shop-0-000006#2]
  - rule: IF customer thank THEN say thanks_2-at-canon
    support: 380
    probability: 0.3282
    alternatives: {thanks_2-at-sony: 0.3169, thanks_2-at-nikon: 0.2997}
    source: compiled
    evidence: [camera-shop-0-000001#10, camera-shop-0-000002#11, camera-shop-0-000003#5]
  - rule: IF customer hi_or_hello THEN say can_i_help-at-middle
    support: 1069
    probability: 0.9369
    source: compiled
    evidence: [camera-shop-0-000000#1, camera-shop-0-000001#1, camera-shop-0-000002#1]
  - rule: IF customer think_about THEN say time-at-canon
    support: 258
    probability: 0.3501
    alternatives: {time-at-sony: 0.3148, time-at-nikon: 0.3094}
    source: compiled
    evidence: [camera-shop-0-000000#8, camera-shop-0-000001#3, camera-shop-0-000005#15]
  - rule: IF customer huh_or_see THEN say anything_else-at-canon
    support: 200
    probability: 0.2981
    alternatives: {anything_else-at-sony: 0.2727, anything_else-at-nikon: 0.2668}
    source: compiled
    evidence: [camera-shop-0-000000#6, camera-shop-0-000001#2, camera-shop-0-000007#33]
  - rule: IF customer camera THEN say nikon_the_sony-at-middle
    support: 376
    probability: 0.7535
    alternatives: {nikon_the_sony-at-counter: 0.2285}
    source: compiled
    evidence: [camera-shop-0-000000#2, camera-shop-0-000002#3, camera-shop-0-000006#3]
  - rule: IF customer about_the_nikon THEN say nikon_4-at-nikon
    support: 277
    probability: 0.8549
    source: compiled
    evidence: [camera-shop-0-000003#3, camera-shop-0-000006#4, camera-shop-0-000017#1]
  - rule: IF customer tell_me_about THEN say canon_it_is_a_great_camera-at-canon
    support: 287
    probability: 0.8804
    source: compiled
    evidence: [camera-shop-0-000000#3, camera-shop-0-000028#15, camera-shop-0-000029#2]
  - rule: IF customer about_the_sony THEN say sony_3-at-sony
    support: 249
    probability: 0.8799
    source: compiled
    evidence: [camera-shop-0-000001#6, camera-shop-0-000004#8, camera-shop-0-000008#4]
  - rule: IF customer point_and_shoot THEN say point_and_shoot_camera-at-nikon
    support: 71
    probability: 0.2649
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-sony: 0.2575, no_it_is_not_a_point_and_shoot_camera-at-canon: 0.1716, not_really_no-at-sony: 0.153}
    source: compiled
    evidence: [camera-shop-0-000002#8, camera-shop-0-000007#9, camera-shop-0-000007#14]
  - rule: IF customer how_autofocus THEN say equipped_with_many_autofocus_points-at-nikon
    support: 68
    probability: 0.2764
    alternatives: {not_equipped_with_many_autofocus_points-at-canon: 0.252, equipped_with_many_autofocus_points-at-sony: 0.2398, not_really_no-at-canon: 0.1748}
    source: compiled
    evidence: [camera-shop-0-000004#4, camera-shop-0-000005#10, camera-shop-0-000007#13]
  - rule: IF customer retouch THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 64
    probability: 0.2735
    alternatives: {no_not_equipped_with_glamour_retouch-at-canon: 0.2179, no_not_equipped_with_glamour_retouch-at-sony: 0.2137, not_really_no-at-canon: 0.1325}
    source: compiled
    evidence: [camera-shop-0-000007#22, camera-shop-0-000007#29, camera-shop-0-000007#35]
  - rule: IF customer expensive_or_frame THEN say not_really_no-at-sony
    support: 34
    probability: 0.1858
    alternatives: {not_really_no-at-nikon: 0.1257}
    source: compiled
    evidence: [camera-shop-0-000003#4, camera-shop-0-000012#6, camera-shop-0-000013#6]
  - rule: IF customer how_is_the_iso THEN say great_at_high_iso-at-canon
    support: 63
    probability: 0.352
    alternatives: {not_great_at_high_iso-at-sony: 0.2179, not_great_at_high_iso-at-nikon: 0.1676, not_really_no-at-sony: 0.1453}
    source: compiled
    evidence: [camera-shop-0-000012#5, camera-shop-0-000015#4, camera-shop-0-000016#18]
  - rule: IF customer ll THEN say ll_3-at-canon
    support: 150
    probability: 0.8772
    source: compiled
    evidence: [camera-shop-0-000008#9, camera-shop-0-000009#12, camera-shop-0-000034#4]
  - rule: IF customer thank_would_or_high_or_osaka THEN say can_i_help-at-middle
    support: 30
    probability: 0.2
    source: compiled
    evidence: [camera-shop-0-000004#1, camera-shop-0-000015#1, camera-shop-0-000017#2]
  - rule: IF customer ll_2 THEN say ll_3-at-nikon
    support: 161
    probability: 0.8994
    source: compiled
    evidence: [camera-shop-0-000002#10, camera-shop-0-000021#12, camera-shop-0-000026#15]
  - rule: IF customer artistic_modes THEN say not_full_of_artistic_modes-at-nikon
    support: 53
    probability: 0.3232
    alternatives: {full_of_artistic_modes-at-sony: 0.2134, not_full_of_artistic_modes-at-canon: 0.189, not_really_no-at-canon: 0.128}
    source: compiled
    evidence: [camera-shop-0-000001#8, camera-shop-0-000007#34, camera-shop-0-000014#4]
  - rule: IF customer having_a_look_around THEN say let_me_know-at-middle
    support: 105
    probability: 0.7095
    alternatives: {let_me_know-at-counter: 0.1554}
    source: compiled
    evidence: [camera-shop-0-000009#2, camera-shop-0-000012#3, camera-shop-0-000016#2]
  - rule: IF customer excuse_or_snapshots THEN say can_i_help-at-middle
    support: 28
    probability: 0.2478
    alternatives: {let-at-middle: 0.1504}
    source: compiled
    evidence: [camera-shop-0-000007#28, camera-shop-0-000026#9, camera-shop-0-000043#4]
  - rule: IF customer can_long_exposure THEN say no_it_is_not_able-at-nikon
    support: 49
    probability: 0.3245
    alternatives: {able_to_do_long_exposures_2-at-sony: 0.298, able_to_do_long_exposures_2-at-canon: 0.2715}
    source: compiled
    evidence: [camera-shop-0-000028#9, camera-shop-0-000044#4, camera-shop-0-000058#9]
  - rule: IF customer come_in_purple THEN say available_in_purple-at-nikon
    support: 38
    probability: 0.2452
    alternatives: {not_available_in_purple-at-canon: 0.2452, not_available_in_purple-at-sony: 0.2, not_really_no-at-sony: 0.1161}
    source: compiled
    evidence: [camera-shop-0-000007#36, camera-shop-0-000008#5, camera-shop-0-000018#3]
  - rule: IF customer idea_yet_or_hard_to_say THEN say let-at-middle
    support: 46
    probability: 0.377
    source: compiled
    evidence: [camera-shop-0-000007#40, camera-shop-0-000067#2, camera-shop-0-000077#4]
  - rule: IF customer buy THEN say ll_3-at-sony
    support: 128
    probability: 0.9143
    source: compiled
    evidence: [camera-shop-0-000006#11, camera-shop-0-000016#26, camera-shop-0-000051#9]
  - rule: IF customer one_or_weigh_a_lot THEN say not_really_no-at-nikon
    support: 48
    probability: 0.4248
    alternatives: {no_it_is_not_quite_heavy-at-nikon: 0.1239}
    source: compiled
    evidence: [camera-shop-0-000031#7, camera-shop-0-000048#5, camera-shop-0-000062#4]
  - rule: IF customer preset_modes THEN say full_of_preset_modes-at-sony
    support: 45
    probability: 0.3571
    alternatives: {full_of_preset_modes-at-nikon: 0.3413, not_really_no-at-canon: 0.1349, no_not_full_of_preset-at-canon: 0.127}
    source: compiled
    evidence: [camera-shop-0-000006#6, camera-shop-0-000026#5, camera-shop-0-000049#6]
  - rule: IF customer full_manual_control THEN say fully_manual_if_you_want-at-canon
    support: 45
    probability: 0.3169
    alternatives: {no_not_fully_manual_if_you_want-at-nikon: 0.3099, fully_manual_if_you_want-at-sony: 0.2676}
    source: compiled
    evidence: [camera-shop-0-000005#14, camera-shop-0-000013#4, camera-shop-0-000016#10]
  - rule: IF customer come_in_pink THEN say available_in_pink-at-nikon
    support: 38
    probability: 0.314
    alternatives: {no_it_is_not_available_in_pink-at-canon: 0.2479, no_it_is_not_available_in_pink-at-sony: 0.1983, not_really_no-at-sony: 0.124}
    source: compiled
    evidence: [camera-shop-0-000007#21, camera-shop-0-000029#9, camera-shop-0-000045#10]
  - rule: IF customer scene_modes THEN say no_not_full_of_preset-at-canon
    support: 45
    probability: 0.3659
    alternatives: {full_of_preset_modes-at-sony: 0.2683, full_of_preset_modes-at-nikon: 0.2602}
    source: compiled
    evidence: [camera-shop-0-000007#20, camera-shop-0-000022#23, camera-shop-0-000028#5]
  - rule: IF customer red THEN say not_available_in_red-at-canon
    support: 27
    probability: 0.25
    alternatives: {available_in_red-at-nikon: 0.2222, not_available_in_red-at-sony: 0.2222, not_really_no-at-canon: 0.1389}
    source: compiled
    evidence: [camera-shop-0-000007#32, camera-shop-0-000042#17, camera-shop-0-000049#17]
  - rule: IF customer silver_one THEN say available_in_silver-at-sony
    support: 34
    probability: 0.3469
    alternatives: {available_in_silver-at-nikon: 0.3061, no_unfortunately_this_one_is_not_available-at-canon: 0.2551}
    source: compiled
    evidence: [camera-shop-0-000007#8, camera-shop-0-000007#26, camera-shop-0-000022#21]
  - rule: IF customer full_frame_sensor THEN say not_a_full_frame_camera-at-sony
    support: 36
    probability: 0.383
    alternatives: {not_a_full_frame_camera-at-nikon: 0.2234, full_frame_camera-at-canon: 0.1915}
    source: compiled
    evidence: [camera-shop-0-000029#4, camera-shop-0-000039#6, camera-shop-0-000049#16]
  - rule: IF customer come_in_white THEN say not_available_in_white-at-nikon
    support: 32
    probability: 0.3441
    alternatives: {not_available_in_white-at-canon: 0.1935, available_in_white-at-sony: 0.172, not_really_no-at-canon: 0.1183}
    source: compiled
    evidence: [camera-shop-0-000029#11, camera-shop-0-000045#14, camera-shop-0-000108#3]
  - rule: IF customer manual_control THEN say fully_manual_if_you_want-at-sony
    support: 35
    probability: 0.3646
    alternatives: {fully_manual_if_you_want-at-canon: 0.25, not_really_no-at-nikon: 0.25, no_not_fully_manual_if_you_want-at-nikon: 0.1146}
    source: compiled
    evidence: [camera-shop-0-000005#6, camera-shop-0-000049#4, camera-shop-0-000091#6]
  - rule: IF customer canon_eos THEN say expensive_side-at-canon
    support: 12
    probability: 0.3636
    alternatives: {available_in_black-at-canon: 0.1515}
    source: compiled
    evidence: [camera-shop-0-000002#7, camera-shop-0-000094#10, camera-shop-0-000094#12]
  - rule: IF customer how_heavy THEN say light_2-at-sony
    support: 30
    probability: 0.3261
    alternatives: {light_2-at-nikon: 0.2391, not_really_no-at-canon: 0.1522, not_very_light-at-canon: 0.1196}
    source: compiled
    evidence: [camera-shop-0-000005#12, camera-shop-0-000022#28, camera-shop-0-000052#15]
  - rule: IF customer dslr_camera THEN say no_it_is_not_a_dslr-at-sony
    support: 20
    probability: 0.2439
    alternatives: {not_really_no-at-sony: 0.2317, no_it_is_not_a_dslr-at-nikon: 0.2073, dslr_2-at-canon: 0.1707}
    source: compiled
    evidence: [camera-shop-0-000007#31, camera-shop-0-000010#9, camera-shop-0-000052#8]
  - rule: IF customer sony THEN say not_really_no-at-sony
    support: 10
    probability: 0.3226
    alternatives: {no_not_equipped_with_glamour_retouch-at-sony: 0.2903}
    source: compiled
    evidence: [camera-shop-0-000009#11, camera-shop-0-000010#5, camera-shop-0-000099#7]
  - rule: IF customer modes THEN say not_really_no-at-canon
    support: 34
    probability: 0.4359
    alternatives: {full_of_preset_modes-at-nikon: 0.1795, full_of_preset_modes-at-sony: 0.1154, no_not_full_of_preset-at-canon: 0.1026}
    source: compiled
    evidence: [camera-shop-0-000001#5, camera-shop-0-000029#3, camera-shop-0-000077#16]
  - rule: IF customer how_much THEN say quite_cheap-at-nikon
    support: 21
    probability: 0.3182
    alternatives: {not_quite_cheap-at-canon: 0.2273, quite_cheap-at-sony: 0.2121, not_really_no-at-canon: 0.1818}
    source: compiled
    evidence: [camera-shop-0-000022#25, camera-shop-0-000031#8, camera-shop-0-000053#13]
  - rule: IF customer nikon THEN say now-at-nikon
    support: 4
    probability: 0.2667
    alternatives: {quite_cheap-at-nikon: 0.2, equipped_with_glamour_retouch_effects-at-nikon: 0.1333, no_it_is_not_able_2-at-nikon: 0.1333}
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
    alternatives: {not_a_mirrorless_camera-at-nikon: 0.2647, not_a_mirrorless_camera-at-canon: 0.2206, not_really_no-at-canon: 0.1765}
    source: compiled
    evidence: [camera-shop-0-000007#16, camera-shop-0-000016#14, camera-shop-0-000018#4]
  - rule: IF customer pricey THEN say expensive_side-at-canon
    support: 21
    probability: 0.3231
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.2, one_is_not_on_the_expensive_side-at-sony: 0.1385, no_it_is_not_on_the_expensive_side-at-sony: 0.1231}
    source: compiled
    evidence: [camera-shop-0-000007#30, camera-shop-0-000042#15, camera-shop-0-000077#14]
  - rule: IF customer full_frame THEN say full_frame_camera-at-canon
    support: 22
    probability: 0.3235
    alternatives: {not_a_full_frame_camera-at-nikon: 0.1912, not_really_no-at-nikon: 0.1912, not_a_full_frame_camera-at-sony: 0.1176}
    source: compiled
    evidence: [camera-shop-0-000007#38, camera-shop-0-000107#7, camera-shop-0-000184#10]
  - rule: IF customer high_iso THEN say not_great_at_high_iso-at-sony
    support: 26
    probability: 0.4062
    alternatives: {not_really_no-at-sony: 0.1719, great_at_high_iso-at-canon: 0.1406, not_great_at_high_iso-at-nikon: 0.1406}
    source: compiled
    evidence: [camera-shop-0-000005#8, camera-shop-0-000007#7, camera-shop-0-000053#9]
  - rule: IF customer control_manually_on_the_canon THEN say fully_manual_if_you_want-at-canon
    support: 40
    probability: 0.7547
    alternatives: {fully_manual_if_you_want-at-sony: 0.2075}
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
    alternatives: {no_not_available_in_lots-at-canon: 0.2115, no_not_available_in_lots-at-sony: 0.1538, not_really_no-at-canon: 0.1154}
    source: compiled
    evidence: [camera-shop-0-000025#3, camera-shop-0-000042#7, camera-shop-0-000067#4]
  - rule: IF customer nikon_a_point_and_shoot THEN say point_and_shoot_camera-at-nikon
    support: 53
    probability: 0.9636
    source: compiled
    evidence: [camera-shop-0-000007#24, camera-shop-0-000025#8, camera-shop-0-000054#5]
  - rule: IF customer modes_on_the_sony THEN say full_of_preset_modes-at-sony
    support: 47
    probability: 0.8545
    source: compiled
    evidence: [camera-shop-0-000069#4, camera-shop-0-000082#7, camera-shop-0-000137#2]
  - rule: IF customer iso_on_this_canon THEN say great_at_high_iso-at-canon
    support: 48
    probability: 0.96
    source: compiled
    evidence: [camera-shop-0-000019#2, camera-shop-0-000039#3, camera-shop-0-000045#8]
  - rule: IF customer can_long_exposure_canon THEN say able_to_do_long_exposures_2-at-canon
    support: 40
    probability: 0.8511
    source: compiled
    evidence: [camera-shop-0-000049#8, camera-shop-0-000102#6, camera-shop-0-000117#11]
  - rule: IF customer one THEN say not_full_of_artistic_modes-at-canon
    support: 12
    probability: 0.2667
    alternatives: {full_of_artistic_modes-at-sony: 0.2444, not_really_no-at-canon: 0.1778, not_full_of_artistic_modes-at-nikon: 0.1333}
    source: compiled
    evidence: [camera-shop-0-000079#4, camera-shop-0-000130#5, camera-shop-0-000187#16]
  - rule: IF customer light THEN say not_very_light-at-canon
    support: 19
    probability: 0.4634
    alternatives: {not_really_no-at-canon: 0.1951, light_2-at-nikon: 0.122, light_2-at-sony: 0.122}
    source: compiled
    evidence: [camera-shop-0-000002#5, camera-shop-0-000038#9, camera-shop-0-000061#3]
  - rule: IF customer can_this_do_bulb THEN say equipped_with_a_bulb-at-canon
    support: 21
    probability: 0.42
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.18, not_really_no-at-sony: 0.18, no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.14}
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
    source: compiled
    evidence: [camera-shop-0-000002#4, camera-shop-0-000005#3, camera-shop-0-000097#5]
  - rule: IF customer black_2 THEN say available_in_black-at-sony
    support: 18
    probability: 0.5806
    alternatives: {available_in_black-at-canon: 0.2258, available_in_black-at-nikon: 0.129}
    source: compiled
    evidence: [camera-shop-0-000005#11, camera-shop-0-000031#10, camera-shop-0-000066#7]
  - rule: IF customer one_of_those_mirrorless_cameras THEN say mirrorless_camera-at-sony
    support: 17
    probability: 0.4722
    alternatives: {not_really_no-at-nikon: 0.3056, not_a_mirrorless_camera-at-nikon: 0.1389}
    source: compiled
    evidence: [camera-shop-0-000006#10, camera-shop-0-000009#8, camera-shop-0-000022#12]
  - rule: IF customer how_autofocus_on_the_nikon THEN say equipped_with_many_autofocus_points-at-nikon
    support: 40
    probability: 0.9524
    source: compiled
    evidence: [camera-shop-0-000000#4, camera-shop-0-000115#4, camera-shop-0-000118#3]
  - rule: IF customer tell_about THEN say nikon_4-at-nikon
    support: 13
    probability: 0.4643
    alternatives: {canon_it_is_a_great_camera-at-canon: 0.2143, sony_3-at-sony: 0.1071}
    source: compiled
    evidence: [camera-shop-0-000028#12, camera-shop-0-000180#2, camera-shop-0-000191#4]
  - rule: IF customer what_colors_come THEN say no_not_available_in_lots-at-sony
    support: 13
    probability: 0.325
    alternatives: {not_really_no-at-sony: 0.275, available_in_lots_of_colors-at-nikon: 0.225, no_not_available_in_lots-at-canon: 0.1}
    source: compiled
    evidence: [camera-shop-0-000048#6, camera-shop-0-000088#15, camera-shop-0-000105#14]
  - rule: IF customer alpha THEN say full_of_artistic_modes-at-sony
    support: 28
    probability: 0.9032
    source: compiled
    evidence: [camera-shop-0-000016#9, camera-shop-0-000086#5, camera-shop-0-000086#14]
  - rule: IF customer one_that_is_more_available THEN say sony_it_is_available-at-sony
    support: 20
    probability: 0.5128
    alternatives: {nikon_it_is_available-at-nikon: 0.2821}
    source: compiled
    evidence: [camera-shop-0-000025#4, camera-shop-0-000077#19, camera-shop-0-000223#4]
  - rule: IF customer nikon_retouching THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 35
    probability: 0.9459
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
    alternatives: {canon_it_is_a_great_camera-at-canon: 0.2333, nikon_4-at-nikon: 0.2}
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
    alternatives: {sony_is_the_one-at-sony: 0.1538, want_the_canon-at-canon: 0.1538}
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
    alternatives: {available_in_black-at-canon: 0.1562, available_in_black-at-sony: 0.1562, available_in_red-at-nikon: 0.1562}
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
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-sony: 0.1111}
    source: compiled
    evidence: [camera-shop-0-000000#7, camera-shop-0-000054#4, camera-shop-0-000081#7]
  - rule: IF customer bulb_mode THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 8
    probability: 0.2857
    alternatives: {not_really_no-at-sony: 0.2143, equipped_with_a_bulb-at-canon: 0.1786, no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1786}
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
    alternatives: {not_really_no-at-nikon: 0.2, mirrorless_camera-at-sony: 0.1333, not_a_mirrorless_camera-at-canon: 0.1333}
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
    alternatives: {able_to_do_long_exposures_2-at-canon: 0.3333}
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
    alternatives: {available_in_silver-at-sony: 0.2609}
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
    alternatives: {anything_else-at-nikon: 0.25, thanks_2-at-canon: 0.15, what-at-sony: 0.15}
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
    alternatives: {not_full_of_artistic_modes-at-nikon: 0.25, not_really_no-at-canon: 0.25, full_of_artistic_modes-at-sony: 0.1}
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
    source: compiled
    evidence: [camera-shop-0-000000#0, camera-shop-0-000000#10, camera-shop-0-000001#0]
  - rule: IF unknown THEN say let-at-middle
    support: 78
    probability: 0.0515
    source: compiled
    evidence: [camera-shop-0-000000#5, camera-shop-0-000007#5, camera-shop-0-000007#10]
  # topic closing
  - rule: IF customer thank, topic closing THEN say thanks_2-at-sony
    support: 1128
    probability: 0.6521
    alternatives: {think_for_stopping-at-sony: 0.3333}
    source: compiled
    evidence: [camera-shop-0-000004#11, camera-shop-0-000010#15, camera-shop-0-000012#8]
  - rule: IF customer think_about, topic closing THEN say time-at-sony
    support: 717
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000000#8, camera-shop-0-000010#14, camera-shop-0-000012#7]
  - rule: IF customer expensive_or_frame, topic closing THEN say thanks_2-at-sony
    support: 15
    probability: 0.4893
    alternatives: {ll_3-at-sony: 0.2507, think_for_stopping-at-sony: 0.25}
    source: compiled
    evidence: [camera-shop-0-000710#9, camera-shop-0-000872#16, camera-shop-0-000887#7]
  - rule: IF customer ll, topic closing THEN say ll_3-at-sony
    support: 156
    probability: 1.0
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
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000408#28, camera-shop-0-000541#13, camera-shop-0-000955#11]
  - rule: IF customer excuse_or_snapshots, topic closing THEN say thanks_2-at-sony
    support: 10
    probability: 0.507
    alternatives: {think_for_stopping-at-sony: 0.2592, ll_3-at-sony: 0.2199}
    source: compiled
    evidence: [camera-shop-0-000362#16, camera-shop-0-000393#7, camera-shop-0-001102#16]
  - rule: IF customer idea_yet_or_hard_to_say, topic closing THEN say thanks_2-at-sony
    support: 10
    probability: 0.6312
    alternatives: {ll_3-at-sony: 0.3598}
    source: compiled
    evidence: [camera-shop-0-000329#7, camera-shop-0-000458#9, camera-shop-0-000466#18]
  - rule: IF customer camera_mirrorless, topic closing THEN say thanks_2-at-sony
    support: 2
    probability: 0.654
    alternatives: {think_for_stopping-at-sony: 0.334}
    source: compiled
    evidence: [camera-shop-0-000418#20]
  - rule: IF customer thank_2, topic closing THEN say thanks_2-at-sony
    support: 15
    probability: 0.6522
    alternatives: {think_for_stopping-at-sony: 0.3332}
    source: compiled
    evidence: [camera-shop-0-000462#4, camera-shop-0-000817#5, camera-shop-0-000957#9]
  - rule: IF customer much_2, topic closing THEN say thanks_2-at-sony
    support: 11
    probability: 0.6523
    alternatives: {think_for_stopping-at-sony: 0.3332}
    source: compiled
    evidence: [camera-shop-0-000007#25, camera-shop-0-000044#10, camera-shop-0-000236#11]
  - rule: IF customer thank_3, topic closing THEN say thanks_2-at-sony
    support: 20
    probability: 0.6523
    alternatives: {think_for_stopping-at-sony: 0.3332}
    source: compiled
    evidence: [camera-shop-0-000847#9, camera-shop-0-001678#6, camera-shop-0-001778#16]
  - rule: IF customer points, topic closing THEN say thanks_2-at-sony
    support: 2
    probability: 0.6548
    alternatives: {think_for_stopping-at-sony: 0.3344}
    source: compiled
    evidence: [camera-shop-0-000462#5, camera-shop-0-001688#22]
  - rule: IF customer thank_i_ll_buy, topic closing THEN say ll_3-at-sony
    support: 9
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000239#4, camera-shop-0-000577#4, camera-shop-0-001668#10]
  - rule: IF customer thank_which, topic closing THEN say thanks_2-at-sony
    support: 10
    probability: 0.6521
    alternatives: {think_for_stopping-at-sony: 0.3333}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer you, topic closing THEN say thanks_2-at-sony
    support: 3
    probability: 0.6525
    alternatives: {think_for_stopping-at-sony: 0.3332}
    source: compiled
    evidence: [camera-shop-0-001132#8]
  - rule: IF customer thank_you_everyday_much, topic closing THEN say thanks_2-at-sony
    support: 3
    probability: 0.6521
    alternatives: {think_for_stopping-at-sony: 0.3333}
    source: compiled
    evidence: [camera-shop-0-000819#23]
  - rule: IF customer ll_think_over, topic closing THEN say time-at-sony
    support: 5
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000588#13]
  - rule: IF unknown, topic closing THEN say thanks_2-at-sony
    support: 138
    probability: 0.3626
    alternatives: {time-at-sony: 0.2726, think_for_stopping-at-sony: 0.1853, ll_3-at-sony: 0.1705}
    source: compiled
    evidence: [camera-shop-0-000018#11, camera-shop-0-000029#13, camera-shop-0-000040#10]
  # topic opening
  - rule: IF customer expensive_or_frame, topic opening THEN say can_i_help-at-middle
    support: 10
    probability: 0.5641
    alternatives: {let-at-middle: 0.4359}
    source: compiled
    evidence: [camera-shop-0-000150#2, camera-shop-0-000348#2, camera-shop-0-000468#1]
  - rule: IF customer thank_2, topic opening THEN say can_i_help-at-middle
    support: 2
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000050#2, camera-shop-0-000772#1, camera-shop-0-000950#2]
  - rule: IF customer coming_before_a_camera, topic opening THEN say can_i_help-at-middle
    support: 2
    probability: 0.2109
    alternatives: {let-at-middle: 0.167}
    source: compiled
    evidence: [camera-shop-0-000040#3, camera-shop-0-000257#1, camera-shop-0-000463#1]
  - rule: IF customer most_thank_exposure, topic opening THEN say nikon_the_sony-at-middle
    support: 2
    probability: 0.3953
    alternatives: {can_i_help-at-middle: 0.3054, what-at-middle: 0.1998}
    source: compiled
    evidence: [camera-shop-0-001294#1, camera-shop-0-001621#4]
  - rule: IF customer say_, topic opening THEN say can_i_help-at-middle
    support: 2
    probability: 0.6092
    alternatives: {what-at-middle: 0.1991, how_cats_i_help-at-middle: 0.1881}
    source: compiled
    evidence: [camera-shop-0-000363#1, camera-shop-0-001027#1]
  # topic canon (its words: canon, eos)
  - rule: IF customer family_pictures, topic canon THEN say let-at-canon
    support: 536
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000007#15, camera-shop-0-000025#7, camera-shop-0-000079#8]
  - rule: IF customer thank, topic canon THEN say thanks_3-at-canon
    support: 496
    probability: 0.5186
    alternatives: {can_i_help-at-canon: 0.2251, thank_could_for_coming-at-canon: 0.1695}
    source: compiled
    evidence: [camera-shop-0-000019#4, camera-shop-0-000129#8, camera-shop-0-000149#8]
  - rule: IF customer think_about, topic canon THEN say what_kind_of_photos-at-canon
    support: 73
    probability: 0.6314
    alternatives: {counter-at-canon: 0.2114, often_course-at-canon: 0.1571}
    source: compiled
    evidence: [camera-shop-0-000294#5, camera-shop-0-000411#18, camera-shop-0-000893#17]
  - rule: IF customer about_the_nikon, topic canon THEN say canon_it_is_a_great_camera-at-canon
    support: 310
    probability: 0.4223
    alternatives: {one_of_our_most_popular_models-at-canon: 0.3064, not_suitable_in_white-at-canon: 0.1057}
    source: compiled
    evidence: [camera-shop-0-000266#3, camera-shop-0-000471#4, camera-shop-0-000536#9]
  - rule: IF customer about_the_sony, topic canon THEN say canon_it_is_a_great_camera-at-canon
    support: 273
    probability: 0.421
    alternatives: {one_of_our_most_popular_models-at-canon: 0.3056, not_suitable_in_white-at-canon: 0.1057}
    source: compiled
    evidence: [camera-shop-0-000302#7, camera-shop-0-001288#5]
  - rule: IF customer point_and_shoot, topic canon THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 202
    probability: 0.4125
    alternatives: {not_really_no-at-canon: 0.4072, all_no-at-canon: 0.1465}
    source: compiled
    evidence: [camera-shop-0-000007#14, camera-shop-0-000025#10, camera-shop-0-000045#6]
  - rule: IF customer how_autofocus, topic canon THEN say not_really_no-at-canon
    support: 93
    probability: 0.3902
    alternatives: {not_equipped_with_many_autofocus_points-at-canon: 0.3515, all_no-at-canon: 0.1497}
    source: compiled
    evidence: [camera-shop-0-000007#13, camera-shop-0-000022#18, camera-shop-0-000025#5]
  - rule: IF customer retouch, topic canon THEN say no_not_equipped_with_glamour_retouch-at-canon
    support: 174
    probability: 0.3736
    alternatives: {not_really_no-at-canon: 0.3576, lot-at-canon: 0.1341, all_no-at-canon: 0.1307}
    source: compiled
    evidence: [camera-shop-0-000007#29, camera-shop-0-000007#35, camera-shop-0-000058#13]
  - rule: IF customer expensive_or_frame, topic canon THEN say not_really_no-at-canon
    support: 47
    probability: 0.1046
    source: compiled
    evidence: [camera-shop-0-000013#6, camera-shop-0-000022#17, camera-shop-0-000057#6]
  - rule: IF customer ll, topic canon THEN say ring_you_up_at_the_counter-at-canon
    support: 116
    probability: 0.6602
    alternatives: {not_suitable_in_white-at-canon: 0.3398}
    source: compiled
    evidence: [camera-shop-0-000356#4, camera-shop-0-000361#6, camera-shop-0-000382#9]
  - rule: IF customer thank_would_or_high_or_osaka, topic canon THEN say not_really_no-at-canon
    support: 19
    probability: 0.1015
    source: compiled
    evidence: [camera-shop-0-000049#9, camera-shop-0-000049#12, camera-shop-0-000161#5]
  - rule: IF customer ll_2, topic canon THEN say ring_you_up_at_the_counter-at-canon
    support: 127
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000002#10, camera-shop-0-000021#12, camera-shop-0-000026#15]
  - rule: IF customer artistic_modes, topic canon THEN say not_really_no-at-canon
    support: 59
    probability: 0.2936
    alternatives: {not_full_of_artistic_modes-at-canon: 0.2754, no_not_full_of_preset-at-canon: 0.1251, all_no-at-canon: 0.1184}
    source: compiled
    evidence: [camera-shop-0-000001#8, camera-shop-0-000007#34, camera-shop-0-000014#4]
  - rule: IF customer excuse_or_snapshots, topic canon THEN say not_really_no-at-canon
    support: 15
    probability: 0.0944
    source: compiled
    evidence: [camera-shop-0-000007#28, camera-shop-0-000107#11, camera-shop-0-000117#15]
  - rule: IF customer can_long_exposure, topic canon THEN say able_to_do_long_exposures_2-at-canon
    support: 138
    probability: 0.845
    alternatives: {all_no-at-canon: 0.1194}
    source: compiled
    evidence: [camera-shop-0-000058#9, camera-shop-0-000192#11, camera-shop-0-000208#5]
  - rule: IF customer come_in_purple, topic canon THEN say not_really_no-at-canon
    support: 41
    probability: 0.215
    alternatives: {not_available_in_purple-at-canon: 0.1983, available_in_black-at-canon: 0.117, not_available_in_red-at-canon: 0.1049}
    source: compiled
    evidence: [camera-shop-0-000007#36, camera-shop-0-000018#3, camera-shop-0-000053#4]
  - rule: IF customer idea_yet_or_hard_to_say, topic canon THEN say not_really_no-at-canon
    support: 10
    probability: 0.2215
    alternatives: {canon_it_is_a_great_camera-at-canon: 0.2045, one_of_our_most_popular_models-at-canon: 0.1657, let-at-canon: 0.1563}
    source: compiled
    evidence: [camera-shop-0-000077#4, camera-shop-0-000079#3, camera-shop-0-000181#3]
  - rule: IF customer buy, topic canon THEN say ring_you_up_at_the_counter-at-canon
    support: 104
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000006#11, camera-shop-0-000016#26, camera-shop-0-000051#9]
  - rule: IF customer one_or_weigh_a_lot, topic canon THEN say not_really_no-at-canon
    support: 31
    probability: 0.1375
    source: compiled
    evidence: [camera-shop-0-000077#18, camera-shop-0-000078#6, camera-shop-0-000238#27]
  - rule: IF customer preset_modes, topic canon THEN say not_really_no-at-canon
    support: 48
    probability: 0.2655
    alternatives: {no_not_full_of_preset-at-canon: 0.2434, all_no-at-canon: 0.1267, not_full_of_artistic_modes-at-canon: 0.108}
    source: compiled
    evidence: [camera-shop-0-000006#6, camera-shop-0-000062#9, camera-shop-0-000151#8]
  - rule: IF customer come_in_pink, topic canon THEN say not_really_no-at-canon
    support: 36
    probability: 0.2638
    alternatives: {no_it_is_not_available_in_pink-at-canon: 0.2409, now_unfortunately_this_one_is_not_available-at-canon: 0.1134, no_unfortunately_this_one_is_not_available-at-canon: 0.1052}
    source: compiled
    evidence: [camera-shop-0-000088#4, camera-shop-0-000182#3, camera-shop-0-000184#17]
  - rule: IF customer red, topic canon THEN say not_really_no-at-canon
    support: 35
    probability: 0.238
    alternatives: {not_available_in_red-at-canon: 0.1633, available_in_black-at-canon: 0.1112, not_available_in_purple-at-canon: 0.1109}
    source: compiled
    evidence: [camera-shop-0-000007#32, camera-shop-0-000042#17, camera-shop-0-000092#2]
  - rule: IF customer silver_one, topic canon THEN say no_unfortunately_this_one_is_not_available-at-canon
    support: 85
    probability: 0.3333
    alternatives: {not_really_no-at-canon: 0.2724, no_it_is_not_available_in_pink-at-canon: 0.1134}
    source: compiled
    evidence: [camera-shop-0-000077#17, camera-shop-0-000177#6, camera-shop-0-000238#13]
  - rule: IF customer full_frame_sensor, topic canon THEN say full_frame_camera-at-canon
    support: 79
    probability: 0.4129
    alternatives: {full_frame_camera_which_makes_it_good-at-canon: 0.3418, not_really_no-at-canon: 0.106}
    source: compiled
    evidence: [camera-shop-0-000029#4, camera-shop-0-000039#6, camera-shop-0-000086#4]
  - rule: IF customer come_in_white, topic canon THEN say not_really_no-at-canon
    support: 27
    probability: 0.2265
    alternatives: {not_available_in_white-at-canon: 0.1605, all_no-at-canon: 0.1072}
    source: compiled
    evidence: [camera-shop-0-000130#16, camera-shop-0-000203#2, camera-shop-0-000238#29]
  - rule: IF customer manual_control, topic canon THEN say fully_manual_if_you_want-at-canon
    support: 77
    probability: 0.5045
    alternatives: {one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.2836, not_really_no-at-canon: 0.1347}
    source: compiled
    evidence: [camera-shop-0-000232#7, camera-shop-0-000384#11, camera-shop-0-000453#8]
  - rule: IF customer canon_eos, topic canon THEN say not_really_no-at-canon
    support: 10
    probability: 0.1236
    source: compiled
    evidence: [camera-shop-0-000002#7, camera-shop-0-000094#10, camera-shop-0-000094#12]
  - rule: IF customer how_heavy, topic canon THEN say not_really_no-at-canon
    support: 28
    probability: 0.2694
    alternatives: {not_very_light-at-canon: 0.2266, quite_heavy-at-canon: 0.1171, not_quite_cheap-at-canon: 0.1021}
    source: compiled
    evidence: [camera-shop-0-000062#11, camera-shop-0-000070#5, camera-shop-0-000109#10]
  - rule: IF customer dslr_camera, topic canon THEN say dslr_2-at-canon
    support: 54
    probability: 0.2335
    alternatives: {not_really_no-at-canon: 0.1893}
    source: compiled
    evidence: [camera-shop-0-000007#31, camera-shop-0-000062#7, camera-shop-0-000133#7]
  - rule: IF customer sony, topic canon THEN say not_really_no-at-canon
    support: 13
    probability: 0.1288
    source: compiled
    evidence: [camera-shop-0-000009#11, camera-shop-0-000099#7, camera-shop-0-000782#9]
  - rule: IF customer how_much, topic canon THEN say not_really_no-at-canon
    support: 24
    probability: 0.2924
    alternatives: {not_quite_cheap-at-canon: 0.2085, all_no-at-canon: 0.1044}
    source: compiled
    evidence: [camera-shop-0-000132#7, camera-shop-0-000220#7, camera-shop-0-000226#5]
  - rule: IF customer nikon, topic canon THEN say not_really_no-at-canon
    support: 5
    probability: 0.0894
    source: compiled
    evidence: [camera-shop-0-000003#2, camera-shop-0-001384#20]
  - rule: IF customer how_much_2, topic canon THEN say not_really_no-at-canon
    support: 30
    probability: 0.2959
    alternatives: {not_quite_cheap-at-canon: 0.2078, all_no-at-canon: 0.1045}
    source: compiled
    evidence: [camera-shop-0-000079#14, camera-shop-0-000094#21, camera-shop-0-000118#9]
  - rule: IF customer mirrorless, topic canon THEN say not_really_no-at-canon
    support: 21
    probability: 0.2935
    alternatives: {not_a_mirrorless_camera-at-canon: 0.2047, all_no-at-canon: 0.1109}
    source: compiled
    evidence: [camera-shop-0-000007#16, camera-shop-0-000018#4, camera-shop-0-000049#11]
  - rule: IF customer high_iso, topic canon THEN say great_at_high_iso-at-canon
    support: 49
    probability: 0.4766
    alternatives: {not_really_no-at-canon: 0.2372, which_makes_it_good_or_art_school-at-canon: 0.1815}
    source: compiled
    evidence: [camera-shop-0-000140#6, camera-shop-0-000211#3, camera-shop-0-000221#4]
  - rule: IF customer modes_on_the_nikon, topic canon THEN say no_not_full_of_preset-at-canon
    support: 56
    probability: 0.2818
    alternatives: {not_really_no-at-canon: 0.2318, all_no-at-canon: 0.1208, not_full_of_artistic_modes-at-canon: 0.1039}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer come_in_different_colors, topic canon THEN say not_really_no-at-canon
    support: 15
    probability: 0.2805
    alternatives: {no_not_available_in_lots-at-canon: 0.2426, not_available_in_purple-at-canon: 0.1089, all_no-at-canon: 0.1034}
    source: compiled
    evidence: [camera-shop-0-000120#6, camera-shop-0-000238#21, camera-shop-0-000353#4]
  - rule: IF customer nikon_a_point_and_shoot, topic canon THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 55
    probability: 0.6236
    alternatives: {not_really_no-at-canon: 0.3248}
    source: compiled
    evidence: [camera-shop-0-001503#13, camera-shop-0-001892#3]
  - rule: IF customer modes_on_the_sony, topic canon THEN say no_not_full_of_preset-at-canon
    support: 52
    probability: 0.2657
    alternatives: {not_really_no-at-canon: 0.2425, all_no-at-canon: 0.1217, not_full_of_artistic_modes-at-canon: 0.1104}
    source: compiled
    evidence: [camera-shop-0-000510#8, camera-shop-0-000579#18]
  - rule: IF customer one, topic canon THEN say not_really_no-at-canon
    support: 18
    probability: 0.2836
    alternatives: {not_full_of_artistic_modes-at-canon: 0.2342, no_not_full_of_preset-at-canon: 0.1327, all_no-at-canon: 0.1155}
    source: compiled
    evidence: [camera-shop-0-000079#4, camera-shop-0-000187#16, camera-shop-0-000473#5]
  - rule: IF customer light, topic canon THEN say not_really_no-at-canon
    support: 14
    probability: 0.2393
    alternatives: {not_very_light-at-canon: 0.1818}
    source: compiled
    evidence: [camera-shop-0-000002#5, camera-shop-0-000038#9, camera-shop-0-000061#3]
  - rule: IF customer iso_on_the_nikon, topic canon THEN say great_at_high_iso-at-canon
    support: 41
    probability: 0.5589
    alternatives: {not_really_no-at-canon: 0.2139, which_makes_it_good_or_art_school-at-canon: 0.2113}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer can_it_do_long_exposure, topic canon THEN say able_to_do_long_exposures_2-at-canon
    support: 41
    probability: 0.8576
    alternatives: {all_no-at-canon: 0.1066}
    source: compiled
    evidence: [camera-shop-0-000510#7, camera-shop-0-000892#8]
  - rule: IF customer black_2, topic canon THEN say available_in_black-at-canon
    support: 30
    probability: 0.3038
    alternatives: {should_mention_it_is_available-at-canon: 0.1855, not_really_no-at-canon: 0.1683, not_available_in_purple-at-canon: 0.1355}
    source: compiled
    evidence: [camera-shop-0-000079#6, camera-shop-0-000109#11, camera-shop-0-000556#27]
  - rule: IF customer one_of_those_mirrorless_cameras, topic canon THEN say not_really_no-at-canon
    support: 11
    probability: 0.1677
    alternatives: {not_a_mirrorless_camera-at-canon: 0.1001}
    source: compiled
    evidence: [camera-shop-0-000502#10, camera-shop-0-001164#12, camera-shop-0-001372#10]
  - rule: IF customer how_autofocus_on_the_nikon, topic canon THEN say not_equipped_with_many_autofocus_points-at-canon
    support: 42
    probability: 0.4518
    alternatives: {not_really_no-at-canon: 0.356, all_no-at-canon: 0.136}
    source: compiled
    evidence: [camera-shop-0-001286#15]
  - rule: IF customer tell_about, topic canon THEN say canon_it_is_a_great_camera-at-canon
    support: 25
    probability: 0.4179
    alternatives: {one_of_our_most_popular_models-at-canon: 0.3041, not_suitable_in_white-at-canon: 0.1058}
    source: compiled
    evidence: [camera-shop-0-000878#5, camera-shop-0-000892#3, camera-shop-0-001008#7]
  - rule: IF customer what_colors_come, topic canon THEN say not_really_no-at-canon
    support: 14
    probability: 0.2373
    alternatives: {no_not_available_in_lots-at-canon: 0.1638}
    source: compiled
    evidence: [camera-shop-0-000117#9, camera-shop-0-000468#10, camera-shop-0-000469#8]
  - rule: IF customer alpha, topic canon THEN say not_full_of_artistic_modes-at-canon
    support: 27
    probability: 0.3004
    alternatives: {not_really_no-at-canon: 0.2311, no_not_full_of_preset-at-canon: 0.137}
    source: compiled
    evidence: [camera-shop-0-000086#5, camera-shop-0-000429#7]
  - rule: IF customer one_that_is_more_available, topic canon THEN say want_quite_cheap-at-nikon
    support: 9
    probability: 0.3959
    alternatives: {sony_is_the_one_that_is_full_modes-at-sony: 0.3513, sony_is_the_one-at-sony: 0.1842}
    source: compiled
    evidence: [camera-shop-0-000923#5, camera-shop-0-001009#18]
  - rule: IF customer nikon_retouching, topic canon THEN say no_not_equipped_with_glamour_retouch-at-canon
    support: 35
    probability: 0.5771
    alternatives: {not_really_no-at-canon: 0.2783, lot-at-canon: 0.1398}
    source: compiled
    evidence: [camera-shop-0-000056#7, camera-shop-0-000197#12, camera-shop-0-000199#4]
  - rule: IF customer tell_me_about_2, topic canon THEN say canon_it_is_a_great_camera-at-canon
    support: 28
    probability: 0.4191
    alternatives: {one_of_our_most_popular_models-at-canon: 0.3047, not_suitable_in_white-at-canon: 0.1058}
    source: compiled
    evidence: [camera-shop-0-000080#7, camera-shop-0-000148#4, camera-shop-0-000224#3]
  - rule: IF customer something_dslr_instead, topic canon THEN say dslr_2-at-canon
    support: 3
    probability: 0.303
    alternatives: {want_quite_cheap-at-nikon: 0.2832, sony_is_the_one_that_is_full_modes-at-sony: 0.2389, sony_is_the_one-at-sony: 0.1302}
    source: compiled
    evidence: [camera-shop-0-000739#6, camera-shop-0-000968#6, camera-shop-0-001009#24]
  - rule: IF customer nikon_2, topic canon THEN say not_quite_cheap-at-canon
    support: 27
    probability: 0.3988
    alternatives: {not_really_no-at-canon: 0.3695, not_very_light-at-canon: 0.1673}
    source: compiled
    evidence: [camera-shop-0-000081#3, camera-shop-0-000136#3, camera-shop-0-000158#4]
  - rule: IF customer black_camera, topic canon THEN say available_in_black-at-canon
    support: 21
    probability: 0.2094
    alternatives: {not_really_no-at-canon: 0.1609, not_available_in_red-at-canon: 0.1333, should_mention_it_is_available-at-canon: 0.1271}
    source: compiled
    evidence: [camera-shop-0-000002#6, camera-shop-0-000007#12, camera-shop-0-000414#9]
  - rule: IF customer how_much_3, topic canon THEN say not_quite_cheap-at-canon
    support: 31
    probability: 0.3683
    alternatives: {not_really_no-at-canon: 0.3092, not_very_light-at-canon: 0.1347, expensive_side-at-canon: 0.1294}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_easy_to_just_point, topic canon THEN say not_really_no-at-canon
    support: 14
    probability: 0.3868
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-canon: 0.3431, all_no-at-canon: 0.1409, not_equipped_with_many_autofocus_points-at-canon: 0.1004}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer sony_2, topic canon THEN say not_very_light-at-canon
    support: 21
    probability: 0.3062
    alternatives: {not_really_no-at-canon: 0.2524, quite_heavy-at-canon: 0.1509, not_quite_cheap-at-canon: 0.1131}
    source: compiled
    evidence: [camera-shop-0-000000#7, camera-shop-0-000054#4, camera-shop-0-000081#7]
  - rule: IF customer bulb_mode, topic canon THEN say equipped_with_a_bulb-at-canon
    support: 18
    probability: 0.2495
    alternatives: {not_really_no-at-canon: 0.2021}
    source: compiled
    evidence: [camera-shop-0-000027#3, camera-shop-0-000404#14, camera-shop-0-000681#11]
  - rule: IF customer one_that_is_more_available_2, topic canon THEN say want_quite_cheap-at-nikon
    support: 7
    probability: 0.4095
    alternatives: {sony_is_the_one_that_is_full_modes-at-sony: 0.3602, sony_is_the_one-at-sony: 0.1626}
    source: compiled
    evidence: [camera-shop-0-000007#17, camera-shop-0-000049#15, camera-shop-0-000067#8]
  - rule: IF customer how_autofocus_sony, topic canon THEN say not_equipped_with_many_autofocus_points-at-canon
    support: 27
    probability: 0.5333
    alternatives: {not_really_no-at-canon: 0.3998}
    source: compiled
    evidence: [camera-shop-0-000040#7, camera-shop-0-000047#3, camera-shop-0-000108#10]
  - rule: IF customer camera_mirrorless, topic canon THEN say not_really_no-at-canon
    support: 4
    probability: 0.1092
    source: compiled
    evidence: [camera-shop-0-000868#14, camera-shop-0-001039#8, camera-shop-0-001568#9]
  - rule: IF customer thank_2, topic canon THEN say thanks_3-at-canon
    support: 7
    probability: 0.5294
    alternatives: {can_i_help-at-canon: 0.2223, thank_could_for_coming-at-canon: 0.1635}
    source: compiled
    evidence: [camera-shop-0-000859#4, camera-shop-0-001105#19]
  - rule: IF customer much, topic canon THEN say thanks_3-at-canon
    support: 12
    probability: 0.5169
    alternatives: {can_i_help-at-canon: 0.2188, thank_could_for_coming-at-canon: 0.1747}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000160#12, camera-shop-0-000166#12]
  - rule: IF customer bulb_exposures, topic canon THEN say equipped_with_a_bulb-at-canon
    support: 19
    probability: 0.6063
    alternatives: {not_really_no-at-canon: 0.27, no_not_equipped_with_glamour_retouch-at-canon: 0.1143}
    source: compiled
    evidence: [camera-shop-0-000338#13, camera-shop-0-000537#4, camera-shop-0-000625#6]
  - rule: IF customer one_do_long_exposure, topic canon THEN say able_to_do_long_exposures_2-at-canon
    support: 22
    probability: 0.8575
    alternatives: {all_no-at-canon: 0.1067}
    source: compiled
    evidence: [camera-shop-0-000147#12, camera-shop-0-000177#7, camera-shop-0-000464#5]
  - rule: IF customer nikon_light, topic canon THEN say not_very_light-at-canon
    support: 18
    probability: 0.3247
    alternatives: {not_really_no-at-canon: 0.2265, quite_heavy-at-canon: 0.167, not_quite_cheap-at-canon: 0.1082}
    source: compiled
    evidence: [camera-shop-0-000117#5, camera-shop-0-000147#9, camera-shop-0-000233#8]
  - rule: IF customer can_long_exposure_2, topic canon THEN say able_to_do_long_exposures_2-at-canon
    support: 19
    probability: 0.6848
    alternatives: {not_really_no-at-canon: 0.1636, all_no-at-canon: 0.1218}
    source: compiled
    evidence: [camera-shop-0-000382#7, camera-shop-0-000748#16, camera-shop-0-000809#15]
  - rule: IF customer come_in_silver, topic canon THEN say no_unfortunately_this_one_is_not_available-at-canon
    support: 20
    probability: 0.3322
    alternatives: {not_really_no-at-canon: 0.276, no_it_is_not_available_in_pink-at-canon: 0.1119}
    source: compiled
    evidence: [camera-shop-0-000737#5, camera-shop-0-000896#7]
  - rule: IF customer eos_do_beauty_retouching, topic canon THEN say not_really_no-at-canon
    support: 8
    probability: 0.3373
    alternatives: {no_not_equipped_with_glamour_retouch-at-canon: 0.3161, all_no-at-canon: 0.1241, lot-at-canon: 0.1224}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer version, topic canon THEN say anything_else-at-canon
    support: 4
    probability: 0.4965
    alternatives: {what-at-canon: 0.2762, not_really_no-at-canon: 0.2218}
    source: compiled
    evidence: [camera-shop-0-000280#4, camera-shop-0-001413#4, camera-shop-0-001650#3]
  - rule: IF customer canon_eos_have_preset_modes, topic canon THEN say not_really_no-at-canon
    support: 9
    probability: 0.2858
    alternatives: {no_not_full_of_preset-at-canon: 0.2225, all_no-at-canon: 0.1308, not_full_of_artistic_modes-at-canon: 0.107}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer weigh_a_lot, topic canon THEN say not_really_no-at-canon
    support: 6
    probability: 0.1971
    alternatives: {quite_heavy-at-canon: 0.191}
    source: compiled
    evidence: [camera-shop-0-000021#6, camera-shop-0-000123#9, camera-shop-0-000829#5]
  - rule: IF customer how_many_points, topic canon THEN say not_really_no-at-canon
    support: 6
    probability: 0.3323
    alternatives: {not_equipped_with_many_autofocus_points-at-canon: 0.3248, all_no-at-canon: 0.128, great_at_high_iso-at-canon: 0.1134}
    source: compiled
    evidence: [camera-shop-0-000444#9, camera-shop-0-000581#17, camera-shop-0-000742#36]
  - rule: IF customer sony_full_manual_control, topic canon THEN say fully_manual_if_you_want-at-canon
    support: 22
    probability: 0.6397
    alternatives: {one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.3603}
    source: compiled
    evidence: [camera-shop-0-000051#5, camera-shop-0-000052#20, camera-shop-0-000460#3]
  - rule: IF customer much_2, topic canon THEN say anything_else-at-canon
    support: 7
    probability: 0.5889
    alternatives: {what-at-canon: 0.3136}
    source: compiled
    evidence: [camera-shop-0-000558#4, camera-shop-0-001426#9, camera-shop-0-001616#18]
  - rule: IF customer thank_3, topic canon THEN say thanks_3-at-canon
    support: 9
    probability: 0.5304
    alternatives: {can_i_help-at-canon: 0.2137, thank_could_for_coming-at-canon: 0.1693}
    source: compiled
    evidence: [camera-shop-0-000031#12, camera-shop-0-000057#10, camera-shop-0-000119#13]
  - rule: IF customer coming_before_a_camera, topic canon THEN say anything_else-at-canon
    support: 2
    probability: 0.1983
    alternatives: {what-at-canon: 0.1136, not_really_no-at-canon: 0.1017}
    source: compiled
    evidence: [camera-shop-0-000040#3, camera-shop-0-000160#6, camera-shop-0-000176#4]
  - rule: IF customer what_but_nikon, topic canon THEN say canon_it_is_a_great_camera-at-canon
    support: 2
    probability: 0.4804
    alternatives: {one_of_our_most_popular_models-at-canon: 0.362}
    source: compiled
    evidence: [camera-shop-0-000685#5, camera-shop-0-001266#8]
  - rule: IF customer come_in_red, topic canon THEN say not_available_in_red-at-canon
    support: 14
    probability: 0.2265
    alternatives: {not_really_no-at-canon: 0.211, available_in_black-at-canon: 0.1424, not_available_in_purple-at-canon: 0.1393}
    source: compiled
    evidence: [camera-shop-0-000042#6, camera-shop-0-000114#4, camera-shop-0-000176#3]
  - rule: IF customer sony_mirrorless, topic canon THEN say not_a_mirrorless_camera-at-canon
    support: 17
    probability: 0.5652
    alternatives: {not_really_no-at-canon: 0.4135}
    source: compiled
    evidence: [camera-shop-0-001237#19]
  - rule: IF customer sony_come_in_pink, topic canon THEN say no_it_is_not_available_in_pink-at-canon
    support: 14
    probability: 0.3632
    alternatives: {not_really_no-at-canon: 0.2049, now_unfortunately_this_one_is_not_available-at-canon: 0.1634, no_unfortunately_this_one_is_not_available-at-canon: 0.1264}
    source: compiled
    evidence: [camera-shop-0-000411#17, camera-shop-0-000582#6, camera-shop-0-001105#25]
  - rule: IF customer nikon_come_colors, topic canon THEN say no_not_available_in_lots-at-canon
    support: 17
    probability: 0.4879
    alternatives: {not_really_no-at-canon: 0.3154, not_available_in_purple-at-canon: 0.1654}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer art_filters_on_that_one, topic canon THEN say not_really_no-at-canon
    support: 9
    probability: 0.3142
    alternatives: {not_full_of_artistic_modes-at-canon: 0.2482, all_no-at-canon: 0.1246, no_not_full_of_preset-at-canon: 0.1245}
    source: compiled
    evidence: [camera-shop-0-000140#4, camera-shop-0-000278#11, camera-shop-0-000390#12]
  - rule: IF customer coolpix_a_dslr, topic canon THEN say dslr_2-at-canon
    support: 13
    probability: 0.6277
    alternatives: {not_really_no-at-canon: 0.2702}
    source: compiled
    evidence: [camera-shop-0-000320#4]
  - rule: IF customer can_i_get_this_nikon_in_black, topic canon THEN say available_in_black-at-canon
    support: 11
    probability: 0.3212
    alternatives: {should_mention_it_is_available-at-canon: 0.2071, not_available_in_red-at-canon: 0.1415, not_available_in_purple-at-canon: 0.1367}
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer able_to_do_long_exposures, topic canon THEN say able_to_do_long_exposures_2-at-canon
    support: 5
    probability: 0.6978
    alternatives: {not_really_no-at-canon: 0.2623}
    source: compiled
    evidence: [camera-shop-0-000870#32, camera-shop-0-001180#13, camera-shop-0-001341#16]
  - rule: IF customer camera_come_in_silver, topic canon THEN say no_unfortunately_this_one_is_not_available-at-canon
    support: 14
    probability: 0.381
    alternatives: {not_really_no-at-canon: 0.2208, no_it_is_not_available_in_pink-at-canon: 0.1195, not_available_in_purple-at-canon: 0.1001}
    source: compiled
    evidence: [camera-shop-0-000526#24, camera-shop-0-001192#14, camera-shop-0-001300#10]
  - rule: IF customer white_version, topic canon THEN say not_really_no-at-canon
    support: 3
    probability: 0.2578
    alternatives: {not_available_in_white-at-canon: 0.1812, all_no-at-canon: 0.1211}
    source: compiled
    evidence: [camera-shop-0-000439#11, camera-shop-0-000750#12, camera-shop-0-001009#8]
  - rule: IF customer one_that_is_more_quite, topic canon THEN say want_quite_cheap-at-nikon
    support: 9
    probability: 0.5691
    alternatives: {sony_is_the_one_that_is_full_modes-at-sony: 0.2601, sony_is_the_one-at-sony: 0.1323}
    source: compiled
    evidence: [camera-shop-0-000213#13, camera-shop-0-000225#13, camera-shop-0-000232#8]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic canon THEN say not_really_no-at-canon
    support: 4
    probability: 0.2667
    alternatives: {not_a_mirrorless_camera-at-canon: 0.1629}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer what_colors_does_this_canon_come, topic canon THEN say not_really_no-at-canon
    support: 5
    probability: 0.2693
    alternatives: {no_not_available_in_lots-at-canon: 0.1834, all_no-at-canon: 0.1008}
    source: compiled
    evidence: [camera-shop-0-000094#13, camera-shop-0-000192#8, camera-shop-0-000611#5]
  - rule: IF customer white_sony, topic canon THEN say not_available_in_white-at-canon
    support: 9
    probability: 0.2788
    alternatives: {not_really_no-at-canon: 0.2204, now_unfortunately_this_one_is_not_available-at-canon: 0.1427, all_no-at-canon: 0.1241}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000082#6, camera-shop-0-000088#8]
  - rule: IF customer can_i_control_everything_manually_coolpix, topic canon THEN say fully_manual_if_you_want-at-canon
    support: 9
    probability: 0.55
    alternatives: {one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.3196, not_really_no-at-canon: 0.1305}
    source: compiled
    evidence: [camera-shop-0-000464#3, camera-shop-0-000504#5, camera-shop-0-000539#7]
  - rule: IF customer can_could_tell_me_about, topic canon THEN say canon_it_is_a_great_camera-at-canon
    support: 10
    probability: 0.423
    alternatives: {one_of_our_most_popular_models-at-canon: 0.3067, not_suitable_in_white-at-canon: 0.1055}
    source: compiled
    evidence: [camera-shop-0-000075#7, camera-shop-0-000223#2, camera-shop-0-000595#3]
  - rule: IF customer point_and_shoot_sony, topic canon THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 10
    probability: 0.5528
    alternatives: {not_really_no-at-canon: 0.4015}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000605#10, camera-shop-0-000866#7]
  - rule: IF customer purple, topic canon THEN say not_available_in_purple-at-canon
    support: 9
    probability: 0.252
    alternatives: {not_really_no-at-canon: 0.2157, available_in_black-at-canon: 0.1459, not_available_in_red-at-canon: 0.1319}
    source: compiled
    evidence: [camera-shop-0-001892#9]
  - rule: IF customer one_that_is_more_equipped, topic canon THEN say no_not_equipped_with_glamour_retouch-at-canon
    support: 2
    probability: 0.286
    alternatives: {equipped_with_a_bulb-at-canon: 0.2537, not_really_no-at-canon: 0.2211}
    source: compiled
    evidence: [camera-shop-0-000345#6]
  - rule: IF customer nikon_have_artistic_modes, topic canon THEN say not_full_of_artistic_modes-at-canon
    support: 8
    probability: 0.3092
    alternatives: {not_really_no-at-canon: 0.2693, no_not_full_of_preset-at-canon: 0.122, all_no-at-canon: 0.1105}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer shot_photos_canon, topic canon THEN say canon_it_is_a_great_camera-at-canon
    support: 2
    probability: 0.2147
    alternatives: {one_of_our_most_popular_models-at-canon: 0.1589, anything_else-at-canon: 0.1185, fully_manual_if_you_want-at-canon: 0.1081}
    source: compiled
    evidence: [camera-shop-0-001034#6, camera-shop-0-001089#14]
  - rule: IF customer nikon_3, topic canon THEN say expensive_side-at-canon
    support: 6
    probability: 0.369
    alternatives: {not_really_no-at-canon: 0.1865, camera_is_on_the_expensive_side-at-canon: 0.1185}
    source: compiled
    evidence: [camera-shop-0-000040#4, camera-shop-0-000257#14, camera-shop-0-000440#3]
  - rule: IF customer can_i_control_nothing_manually_on_this_one, topic canon THEN say fully_manual_if_you_want-at-canon
    support: 3
    probability: 0.5568
    alternatives: {one_nice_thing_is_that_it_is_fully_manual-at-canon: 0.3161, dslr_2-at-canon: 0.1161}
    source: compiled
    evidence: [camera-shop-0-000077#10, camera-shop-0-000221#11, camera-shop-0-001284#9]
  - rule: IF customer how_heavy_is_the_canon, topic canon THEN say not_really_no-at-canon
    support: 3
    probability: 0.254
    alternatives: {not_very_light-at-canon: 0.1905}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer thank_i_ll_buy, topic canon THEN say ring_you_up_at_the_counter-at-canon
    support: 6
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000093#13, camera-shop-0-000107#12, camera-shop-0-000239#4]
  - rule: IF customer nikon_bulb, topic canon THEN say equipped_with_a_bulb-at-canon
    support: 7
    probability: 0.5331
    alternatives: {not_really_no-at-canon: 0.2215, able_to_do_long_exposures_2-at-canon: 0.1279, all_no-at-canon: 0.106}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer come, topic canon THEN say no_unfortunately_this_one_is_not_available-at-canon
    support: 3
    probability: 0.1988
    alternatives: {canon_it_is_a_great_camera-at-canon: 0.1689, not_really_no-at-canon: 0.1459, one_of_our_most_popular_models-at-canon: 0.1324}
    source: compiled
    evidence: [camera-shop-0-001310#4, camera-shop-0-001516#8]
  - rule: IF customer thank_which, topic canon THEN say thanks_3-at-canon
    support: 4
    probability: 0.5159
    alternatives: {can_i_help-at-canon: 0.2269, thank_could_for_coming-at-canon: 0.171}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer sony_have_a_full_frame_sensor, topic canon THEN say full_frame_camera-at-canon
    support: 7
    probability: 0.4132
    alternatives: {full_frame_camera_which_makes_it_good-at-canon: 0.34, not_really_no-at-canon: 0.1543}
    source: compiled
    evidence: [camera-shop-0-000428#5, camera-shop-0-000546#3, camera-shop-0-000712#11]
  - rule: IF customer can_it_do_bulb_exposures, topic canon THEN say equipped_with_a_bulb-at-canon
    support: 6
    probability: 0.375
    alternatives: {not_really_no-at-canon: 0.2621, all_no-at-canon: 0.1109}
    source: compiled
    evidence: [camera-shop-0-000080#8]
  - rule: IF customer white_version_of_the_eos, topic canon THEN say not_really_no-at-canon
    support: 3
    probability: 0.2053
    alternatives: {not_available_in_white-at-canon: 0.106}
    source: compiled
    evidence: [camera-shop-0-000819#18, camera-shop-0-001243#7, camera-shop-0-001494#11]
  - rule: IF customer nikon_coolpix_come_in_pink, topic canon THEN say no_it_is_not_available_in_pink-at-canon
    support: 8
    probability: 0.4254
    alternatives: {not_really_no-at-canon: 0.2198, now_unfortunately_this_one_is_not_available-at-canon: 0.1897, no_unfortunately_this_one_is_not_available-at-canon: 0.1474}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer something_equipped_with_glamour_retouch_effects, topic canon THEN say no_not_equipped_with_glamour_retouch-at-canon
    support: 2
    probability: 0.6569
    alternatives: {not_really_no-at-canon: 0.3016}
    source: compiled
    evidence: [camera-shop-0-000144#16, camera-shop-0-000258#21, camera-shop-0-001556#10]
  - rule: IF customer white_version_of_the_nikon, topic canon THEN say not_available_in_white-at-canon
    support: 5
    probability: 0.2585
    alternatives: {not_really_no-at-canon: 0.2469, now_unfortunately_this_one_is_not_available-at-canon: 0.1329, all_no-at-canon: 0.1327}
    source: compiled
    evidence: [camera-shop-0-000369#7, camera-shop-0-000651#5, camera-shop-0-000722#8]
  - rule: IF customer one_that_is_more_equipped_with_many_autofocus, topic canon THEN say not_equipped_with_many_autofocus_points-at-canon
    support: 2
    probability: 0.4318
    alternatives: {not_really_no-at-canon: 0.3508, equipped_with_many_autofocus_points_sony-at-nikon: 0.1452}
    source: compiled
    evidence: [camera-shop-0-000018#7]
  - rule: IF customer i, topic canon THEN say anything_else-at-canon
    support: 4
    probability: 0.6522
    alternatives: {what-at-canon: 0.3405}
    source: compiled
    evidence: [camera-shop-0-000061#4]
  - rule: IF customer i_2, topic canon THEN say anything_else-at-canon
    support: 3
    probability: 0.5638
    alternatives: {what-at-canon: 0.2959, able_to_do_long_exposures_2-at-canon: 0.1307}
    source: compiled
    evidence: [camera-shop-0-000232#4]
  - rule: IF customer tell_me_about_sony, topic canon THEN say canon_it_is_a_great_camera-at-canon
    support: 6
    probability: 0.4229
    alternatives: {one_of_our_most_popular_models-at-canon: 0.3066, not_suitable_in_white-at-canon: 0.1055}
    source: compiled
    evidence: [camera-shop-0-001341#15]
  - rule: IF customer point_any_shoot, topic canon THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 3
    probability: 0.6315
    alternatives: {not_really_no-at-canon: 0.3163}
    source: compiled
    evidence: [camera-shop-0-000816#11, camera-shop-0-001520#20, camera-shop-0-001534#4]
  - rule: IF customer can_this_do_dog_exposure, topic canon THEN say able_to_do_long_exposures_2-at-canon
    support: 4
    probability: 0.4769
    alternatives: {not_really_no-at-canon: 0.2087, all_no-at-canon: 0.1191}
    source: compiled
    evidence: [camera-shop-0-000926#1]
  - rule: IF customer uh, topic canon THEN say anything_else-at-canon
    support: 3
    probability: 0.6443
    alternatives: {what-at-canon: 0.3392}
    source: compiled
    evidence: [camera-shop-0-000015#7, camera-shop-0-000016#12, camera-shop-0-000307#9]
  - rule: IF customer one_a_proper_mostly_camera, topic canon THEN say dslr_2-at-canon
    support: 3
    probability: 0.5334
    alternatives: {full_frame_camera-at-canon: 0.2348, full_frame_camera_which_makes_it_good-at-canon: 0.2057}
    source: compiled
    evidence: [camera-shop-0-000021#7, camera-shop-0-000897#13]
  - rule: IF customer how_easy, topic canon THEN say not_very_light-at-canon
    support: 4
    probability: 0.3248
    alternatives: {not_really_no-at-canon: 0.2344, quite_heavy-at-canon: 0.1545, not_quite_cheap-at-canon: 0.1114}
    source: compiled
    evidence: [camera-shop-0-000564#4]
  - rule: IF customer easy_out_point_around_shoot, topic canon THEN say no_it_is_not_a_point_and_shoot_camera-at-canon
    support: 4
    probability: 0.6259
    alternatives: {not_really_no-at-canon: 0.3178}
    source: compiled
    evidence: [camera-shop-0-001300#6, camera-shop-0-001457#14]
  - rule: IF customer other_see_modes_on_this_canon, topic canon THEN say not_really_no-at-canon
    support: 3
    probability: 0.1883
    alternatives: {no_not_full_of_preset-at-canon: 0.1023}
    source: compiled
    evidence: [camera-shop-0-000130#13, camera-shop-0-000388#4]
  - rule: IF unknown, topic canon THEN say not_really_no-at-canon
    support: 192
    probability: 0.0927
    source: compiled
    evidence: [camera-shop-0-000008#8, camera-shop-0-000019#3, camera-shop-0-000022#30]
  # topic nikon (its words: nikon, coolpix, available)
  - rule: IF customer family_pictures, topic nikon THEN say let-at-nikon
    support: 315
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000032#8, camera-shop-0-000079#25, camera-shop-0-000080#5]
  - rule: IF customer thank, topic nikon THEN say coming-at-nikon
    support: 749
    probability: 0.7256
    alternatives: {coming-at-sony: 0.1423, full_frame_camera-at-nikon: 0.1321}
    source: compiled
    evidence: [camera-shop-0-000587#14, camera-shop-0-000615#11, camera-shop-0-000704#10]
  - rule: IF customer huh_or_see, topic nikon THEN say anything_else-at-nikon
    support: 561
    probability: 0.5112
    alternatives: {what_kind_of_photos-at-nikon: 0.271, what-at-nikon: 0.2103}
    source: compiled
    evidence: [camera-shop-0-000000#6, camera-shop-0-000022#8, camera-shop-0-000029#6]
  - rule: IF customer tell_me_about, topic nikon THEN say nikon_4-at-nikon
    support: 306
    probability: 0.3476
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.3031, sony_3-at-nikon: 0.2864}
    source: compiled
    evidence: [camera-shop-0-000084#5, camera-shop-0-000739#5, camera-shop-0-001595#11]
  - rule: IF customer about_the_sony, topic nikon THEN say nikon_4-at-nikon
    support: 270
    probability: 0.3478
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.3031, sony_3-at-nikon: 0.2865}
    source: compiled
    evidence: [camera-shop-0-000456#7]
  - rule: IF customer expensive_or_frame, topic nikon THEN say not_really_no-at-nikon
    support: 55
    probability: 0.1022
    source: compiled
    evidence: [camera-shop-0-000151#2, camera-shop-0-000254#14, camera-shop-0-000266#5]
  - rule: IF customer how_is_the_iso, topic nikon THEN say not_great_at_high_iso-at-nikon
    support: 141
    probability: 0.3557
    alternatives: {not_really_no-at-nikon: 0.3479, now-at-nikon: 0.1008, all_no-at-nikon: 0.1004}
    source: compiled
    evidence: [camera-shop-0-000015#4, camera-shop-0-000049#18, camera-shop-0-000105#27]
  - rule: IF customer ll, topic nikon THEN say ring_you_up_at_the_counter-at-nikon
    support: 101
    probability: 0.6785
    alternatives: {expensive_side-at-nikon: 0.2826}
    source: compiled
    evidence: [camera-shop-0-000008#9, camera-shop-0-000009#12, camera-shop-0-000034#4]
  - rule: IF customer thank_would_or_high_or_osaka, topic nikon THEN say not_really_no-at-nikon
    support: 16
    probability: 0.0781
    source: compiled
    evidence: [camera-shop-0-000072#4, camera-shop-0-000262#8, camera-shop-0-000490#14]
  - rule: IF customer ll_2, topic nikon THEN say ring_you_up_at_the_counter-at-nikon
    support: 121
    probability: 0.5744
    alternatives: {expensive_side-at-nikon: 0.216, great_i_ll_ring_you_but_at_the_counter-at-nikon: 0.1777}
    source: compiled
    evidence: [camera-shop-0-000214#19, camera-shop-0-000438#4, camera-shop-0-000635#8]
  - rule: IF customer excuse_or_snapshots, topic nikon THEN say not_really_no-at-nikon
    support: 14
    probability: 0.0755
    source: compiled
    evidence: [camera-shop-0-000026#9, camera-shop-0-000043#4, camera-shop-0-000099#5]
  - rule: IF customer idea_yet_or_hard_to_say, topic nikon THEN say nikon_4-at-nikon
    support: 12
    probability: 0.1868
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.1644, not_really_no-at-nikon: 0.1597, sony_3-at-nikon: 0.1569}
    source: compiled
    evidence: [camera-shop-0-000007#40, camera-shop-0-000115#8, camera-shop-0-000183#4]
  - rule: IF customer buy, topic nikon THEN say ring_you_up_at_the_counter-at-nikon
    support: 98
    probability: 0.555
    alternatives: {great_i_ll_ring_you_but_at_the_counter-at-nikon: 0.2121, expensive_side-at-nikon: 0.1956}
    source: compiled
    evidence: [camera-shop-0-000006#11, camera-shop-0-000016#26, camera-shop-0-000051#9]
  - rule: IF customer preset_modes, topic nikon THEN say full_of_preset_modes-at-nikon
    support: 113
    probability: 0.5225
    alternatives: {all_in_red-at-nikon: 0.1682, not_really_no-at-nikon: 0.1496, not_full_of_artistic_modes-at-nikon: 0.1406}
    source: compiled
    evidence: [camera-shop-0-000049#6, camera-shop-0-000067#11, camera-shop-0-000130#6]
  - rule: IF customer full_manual_control, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 129
    probability: 0.5438
    alternatives: {not_really_no-at-nikon: 0.4235}
    source: compiled
    evidence: [camera-shop-0-000005#14, camera-shop-0-000167#15, camera-shop-0-000184#4]
  - rule: IF customer scene_modes, topic nikon THEN say full_of_preset_modes-at-nikon
    support: 114
    probability: 0.545
    alternatives: {all_in_red-at-nikon: 0.172, not_full_of_artistic_modes-at-nikon: 0.1371, not_really_no-at-nikon: 0.1284}
    source: compiled
    evidence: [camera-shop-0-000007#20, camera-shop-0-000144#20, camera-shop-0-000147#10]
  - rule: IF customer red, topic nikon THEN say available_in_red-at-nikon
    support: 77
    probability: 0.1802
    alternatives: {available_in_black-at-nikon: 0.1318, available_in_purple-at-nikon: 0.1046}
    source: compiled
    evidence: [camera-shop-0-000049#17, camera-shop-0-000094#6, camera-shop-0-000248#5]
  - rule: IF customer silver_one, topic nikon THEN say available_in_silver-at-nikon
    support: 86
    probability: 0.5065
    alternatives: {available_in_pink-at-nikon: 0.1537, available_an_pink-at-nikon: 0.1458, available_fine-at-nikon: 0.1068}
    source: compiled
    evidence: [camera-shop-0-000007#26, camera-shop-0-000031#9, camera-shop-0-000045#17]
  - rule: IF customer full_frame_sensor, topic nikon THEN say not_a_full_frame_camera-at-nikon
    support: 78
    probability: 0.4183
    alternatives: {not_really_no-at-nikon: 0.4143, all_no-at-nikon: 0.1229}
    source: compiled
    evidence: [camera-shop-0-000049#16, camera-shop-0-000114#7, camera-shop-0-000121#6]
  - rule: IF customer manual_control, topic nikon THEN say not_really_no-at-nikon
    support: 44
    probability: 0.3919
    alternatives: {no_not_fully_manual_if_you_want-at-nikon: 0.3673, now-at-nikon: 0.1183, not_a_full_frame_camera-at-nikon: 0.1017}
    source: compiled
    evidence: [camera-shop-0-000049#4, camera-shop-0-000091#6, camera-shop-0-000115#5]
  - rule: IF customer canon_eos, topic nikon THEN say not_really_no-at-nikon
    support: 6
    probability: 0.071
    source: compiled
    evidence: [camera-shop-0-000002#7, camera-shop-0-000094#10, camera-shop-0-000094#12]
  - rule: IF customer how_heavy, topic nikon THEN say light_2-at-nikon
    support: 73
    probability: 0.2693
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-nikon: 0.2327, not_really_no-at-nikon: 0.1572, quite_cheap-at-nikon: 0.1062}
    source: compiled
    evidence: [camera-shop-0-000005#12, camera-shop-0-000103#7, camera-shop-0-000270#13]
  - rule: IF customer dslr_camera, topic nikon THEN say not_really_no-at-nikon
    support: 28
    probability: 0.2031
    alternatives: {no_it_is_not_a_dslr-at-nikon: 0.1598}
    source: compiled
    evidence: [camera-shop-0-000052#8, camera-shop-0-000203#4, camera-shop-0-000217#8]
  - rule: IF customer sony, topic nikon THEN say not_really_no-at-nikon
    support: 10
    probability: 0.0806
    source: compiled
    evidence: [camera-shop-0-001070#3, camera-shop-0-001557#6]
  - rule: IF customer modes, topic nikon THEN say full_of_preset_modes-at-nikon
    support: 41
    probability: 0.1427
    alternatives: {not_really_no-at-nikon: 0.1087}
    source: compiled
    evidence: [camera-shop-0-000001#5, camera-shop-0-000105#34, camera-shop-0-000224#9]
  - rule: IF customer nikon, topic nikon THEN say not_really_no-at-nikon
    support: 6
    probability: 0.0657
    source: compiled
    evidence: [camera-shop-0-000022#13, camera-shop-0-000029#5, camera-shop-0-000058#4]
  - rule: IF customer black, topic nikon THEN say available_in_black-at-nikon
    support: 77
    probability: 0.2388
    alternatives: {should_mention_it_is_available-at-nikon: 0.1872, manual_in_black-at-nikon: 0.1632, available_in_purple-at-nikon: 0.1142}
    source: compiled
    evidence: [camera-shop-0-000022#11, camera-shop-0-000170#5, camera-shop-0-000197#8]
  - rule: IF customer how_much_2, topic nikon THEN say quite_cheap-at-nikon
    support: 65
    probability: 0.304
    alternatives: {quite_great-at-nikon: 0.1634, not_really_no-at-nikon: 0.1549, light_2-at-nikon: 0.1013}
    source: compiled
    evidence: [camera-shop-0-000021#11, camera-shop-0-000048#4, camera-shop-0-000144#29]
  - rule: IF customer mirrorless, topic nikon THEN say not_a_mirrorless_camera-at-nikon
    support: 51
    probability: 0.3495
    alternatives: {not_really_no-at-nikon: 0.3224, all_no-at-nikon: 0.1227}
    source: compiled
    evidence: [camera-shop-0-000086#23, camera-shop-0-000105#31, camera-shop-0-000252#7]
  - rule: IF customer pricey, topic nikon THEN say not_really_no-at-nikon
    support: 13
    probability: 0.2866
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.2687, one_is_not_on_the_expensive_side-at-nikon: 0.2253, light_2-at-nikon: 0.1123}
    source: compiled
    evidence: [camera-shop-0-000144#21, camera-shop-0-000341#5, camera-shop-0-000436#12]
  - rule: IF customer full_frame, topic nikon THEN say not_really_no-at-nikon
    support: 28
    probability: 0.3448
    alternatives: {not_a_full_frame_camera-at-nikon: 0.2659, no_not_fully_manual_if_you_want-at-nikon: 0.1049, not_great_at_high_iso-at-nikon: 0.1009}
    source: compiled
    evidence: [camera-shop-0-000198#9, camera-shop-0-000232#10, camera-shop-0-000240#6]
  - rule: IF customer high_iso, topic nikon THEN say not_really_no-at-nikon
    support: 27
    probability: 0.36
    alternatives: {not_great_at_high_iso-at-nikon: 0.3391, now-at-nikon: 0.105, all_no-at-nikon: 0.1008}
    source: compiled
    evidence: [camera-shop-0-000114#9, camera-shop-0-000167#14, camera-shop-0-000184#7]
  - rule: IF customer control_manually_on_the_canon, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 51
    probability: 0.5608
    alternatives: {not_really_no-at-nikon: 0.4054}
    source: compiled
    evidence: [camera-shop-0-000065#3, camera-shop-0-000430#3, camera-shop-0-000435#3]
  - rule: IF customer modes_on_the_sony, topic nikon THEN say full_of_preset_modes-at-nikon
    support: 52
    probability: 0.5414
    alternatives: {all_in_red-at-nikon: 0.1707, not_full_of_artistic_modes-at-nikon: 0.1392, not_really_no-at-nikon: 0.1291}
    source: compiled
    evidence: [camera-shop-0-000214#18, camera-shop-0-001348#7]
  - rule: IF customer iso_on_this_canon, topic nikon THEN say not_great_at_high_iso-at-nikon
    support: 49
    probability: 0.4691
    alternatives: {not_really_no-at-nikon: 0.3237}
    source: compiled
    evidence: [camera-shop-0-001933#34]
  - rule: IF customer can_long_exposure_canon, topic nikon THEN say no_it_is_not_able-at-nikon
    support: 44
    probability: 0.4656
    alternatives: {now-at-nikon: 0.2569, not_really_no-at-nikon: 0.1722}
    source: compiled
    evidence: [camera-shop-0-000498#7, camera-shop-0-001761#4]
  - rule: IF customer one, topic nikon THEN say not_full_of_artistic_modes-at-nikon
    support: 31
    probability: 0.2798
    alternatives: {not_really_no-at-nikon: 0.265, full_of_preset_modes-at-nikon: 0.1927}
    source: compiled
    evidence: [camera-shop-0-000130#5, camera-shop-0-000204#12, camera-shop-0-000252#8]
  - rule: IF customer light, topic nikon THEN say light_2-at-nikon
    support: 29
    probability: 0.2207
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-nikon: 0.1905, not_really_no-at-nikon: 0.1665}
    source: compiled
    evidence: [camera-shop-0-000182#11, camera-shop-0-000364#4, camera-shop-0-000536#3]
  - rule: IF customer can_this_do_bulb, topic nikon THEN say not_really_no-at-nikon
    support: 13
    probability: 0.4316
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.3655, now-at-nikon: 0.1775}
    source: compiled
    evidence: [camera-shop-0-000011#4, camera-shop-0-000144#26, camera-shop-0-000177#12]
  - rule: IF customer iso_on_the_nikon, topic nikon THEN say not_really_no-at-nikon
    support: 22
    probability: 0.3551
    alternatives: {not_great_at_high_iso-at-nikon: 0.3502, now-at-nikon: 0.1019}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer can_it_do_long_exposure, topic nikon THEN say no_it_is_not_able-at-nikon
    support: 40
    probability: 0.4625
    alternatives: {now-at-nikon: 0.2553, not_really_no-at-nikon: 0.1763}
    source: compiled
    evidence: [camera-shop-0-000097#5, camera-shop-0-000818#5, camera-shop-0-000833#43]
  - rule: IF customer black_2, topic nikon THEN say available_in_black-at-nikon
    support: 29
    probability: 0.2236
    alternatives: {should_mention_it_is_available-at-nikon: 0.1713, manual_in_black-at-nikon: 0.1553, available_in_purple-at-nikon: 0.113}
    source: compiled
    evidence: [camera-shop-0-000031#10, camera-shop-0-000334#9, camera-shop-0-000394#16]
  - rule: IF customer one_of_those_mirrorless_cameras, topic nikon THEN say not_really_no-at-nikon
    support: 17
    probability: 0.1796
    alternatives: {not_a_mirrorless_camera-at-nikon: 0.1201}
    source: compiled
    evidence: [camera-shop-0-000022#12, camera-shop-0-000257#5, camera-shop-0-000283#8]
  - rule: IF customer what_colors_come, topic nikon THEN say available_in_lots_of_colors-at-nikon
    support: 28
    probability: 0.2197
    alternatives: {not_really_no-at-nikon: 0.1308}
    source: compiled
    evidence: [camera-shop-0-000293#5, camera-shop-0-000482#4, camera-shop-0-000870#7]
  - rule: IF customer alpha, topic nikon THEN say not_full_of_artistic_modes-at-nikon
    support: 25
    probability: 0.3336
    alternatives: {not_really_no-at-nikon: 0.2098, full_of_preset_modes-at-nikon: 0.2072}
    source: compiled
    evidence: [camera-shop-0-000233#6]
  - rule: IF customer full_frame_canon, topic nikon THEN say not_a_full_frame_camera-at-nikon
    support: 30
    probability: 0.4677
    alternatives: {not_really_no-at-nikon: 0.3636, all_no-at-nikon: 0.1153}
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer tell_me_about_2, topic nikon THEN say nikon_4-at-nikon
    support: 28
    probability: 0.3477
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.303, sony_3-at-nikon: 0.2865}
    source: compiled
    evidence: [camera-shop-0-000238#16, camera-shop-0-000831#8, camera-shop-0-001362#2]
  - rule: IF customer canon, topic nikon THEN say not_full_of_artistic_modes-at-nikon
    support: 29
    probability: 0.3682
    alternatives: {not_really_no-at-nikon: 0.2596, full_of_preset_modes-at-nikon: 0.1677}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer how_much_3, topic nikon THEN say quite_cheap-at-nikon
    support: 31
    probability: 0.4259
    alternatives: {quite_great-at-nikon: 0.2328, not_really_no-at-nikon: 0.1279, light_2-at-nikon: 0.1139}
    source: compiled
    evidence: [camera-shop-0-000016#19, camera-shop-0-000050#6, camera-shop-0-000103#10]
  - rule: IF customer canon_easy_to_just_point, topic nikon THEN say point_and_shoot_camera-at-nikon
    support: 26
    probability: 0.5159
    alternatives: {camera_is_very_light-at-nikon: 0.2411, not_really_no-at-nikon: 0.1467}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer sony_2, topic nikon THEN say light_2-at-nikon
    support: 23
    probability: 0.3406
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-nikon: 0.2938, not_really_no-at-nikon: 0.157, quite_cheap-at-nikon: 0.1134}
    source: compiled
    evidence: [camera-shop-0-000000#7, camera-shop-0-000054#4, camera-shop-0-000081#7]
  - rule: IF customer bulb_mode, topic nikon THEN say not_really_no-at-nikon
    support: 10
    probability: 0.2149
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.1426}
    source: compiled
    evidence: [camera-shop-0-000086#26, camera-shop-0-000236#14, camera-shop-0-000402#7]
  - rule: IF customer how_autofocus_sony, topic nikon THEN say equipped_with_many_autofocus_points-at-nikon
    support: 27
    probability: 0.5196
    alternatives: {many_autofocus_points-at-nikon: 0.4686}
    source: compiled
    evidence: [camera-shop-0-000040#7, camera-shop-0-000047#3, camera-shop-0-000108#10]
  - rule: IF customer camera_mirrorless, topic nikon THEN say not_really_no-at-nikon
    support: 5
    probability: 0.1156
    source: compiled
    evidence: [camera-shop-0-000038#5, camera-shop-0-000082#8, camera-shop-0-000232#11]
  - rule: IF customer thank_2, topic nikon THEN say coming-at-nikon
    support: 10
    probability: 0.7496
    alternatives: {coming-at-sony: 0.1313, full_frame_camera-at-nikon: 0.1191}
    source: compiled
    evidence: [camera-shop-0-001205#10, camera-shop-0-001813#11]
  - rule: IF customer much, topic nikon THEN say coming-at-nikon
    support: 18
    probability: 0.7245
    alternatives: {coming-at-sony: 0.142, full_frame_camera-at-nikon: 0.1336}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000160#12, camera-shop-0-000166#12]
  - rule: IF customer bulb_exposures, topic nikon THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 18
    probability: 0.3447
    alternatives: {not_really_no-at-nikon: 0.3389, now-at-nikon: 0.1548, equipped_with_glamour_retouch_effects-at-nikon: 0.1385}
    source: compiled
    evidence: [camera-shop-0-000630#8, camera-shop-0-000774#10]
  - rule: IF customer canon_weigh_a_lot, topic nikon THEN say not_really_no-at-nikon
    support: 4
    probability: 0.2135
    alternatives: {no_unfortunately_this_one_quite_heavy-at-nikon: 0.2001, no_it_is_not_quite_heavy-at-nikon: 0.1999, light_2-at-nikon: 0.155}
    source: compiled
    evidence: [camera-shop-0-000103#6, camera-shop-0-001020#4, camera-shop-0-001100#8]
  - rule: IF customer one_do_long_exposure, topic nikon THEN say no_it_is_not_able-at-nikon
    support: 21
    probability: 0.4565
    alternatives: {now-at-nikon: 0.2541, not_really_no-at-nikon: 0.1842}
    source: compiled
    evidence: [camera-shop-0-000054#6, camera-shop-0-000371#23, camera-shop-0-001206#5]
  - rule: IF customer dslr, topic nikon THEN say no_it_is_not_a_dslr-at-nikon
    support: 17
    probability: 0.4257
    alternatives: {not_really_no-at-nikon: 0.4013, not_great_at_high_iso-at-nikon: 0.1373}
    source: compiled
    evidence: [camera-shop-0-000254#13, camera-shop-0-000907#9, camera-shop-0-001823#5]
  - rule: IF customer eos_do_beauty_retouching, topic nikon THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 16
    probability: 0.3989
    alternatives: {camera_is_equipped_retouch_effects-at-nikon: 0.1982, not_really_no-at-nikon: 0.1328}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer version, topic nikon THEN say anything_else-at-nikon
    support: 4
    probability: 0.4086
    alternatives: {what_kind_of_photos-at-nikon: 0.2171, what-at-nikon: 0.1978, not_really_no-at-nikon: 0.1765}
    source: compiled
    evidence: [camera-shop-0-000075#8, camera-shop-0-000197#9, camera-shop-0-001853#25]
  - rule: IF customer canon_eos_have_preset_modes, topic nikon THEN say full_of_preset_modes-at-nikon
    support: 17
    probability: 0.4949
    alternatives: {not_really_no-at-nikon: 0.1776, all_in_red-at-nikon: 0.1623, not_full_of_artistic_modes-at-nikon: 0.1437}
    source: compiled
    evidence: [camera-shop-0-000117#7, camera-shop-0-000140#7, camera-shop-0-000258#6]
  - rule: IF customer canon_a_dslr, topic nikon THEN say no_it_is_not_a_dslr-at-nikon
    support: 21
    probability: 0.6102
    alternatives: {not_really_no-at-nikon: 0.3398}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer weigh_a_lot, topic nikon THEN say not_really_no-at-nikon
    support: 7
    probability: 0.1972
    alternatives: {no_unfortunately_this_one_quite_heavy-at-nikon: 0.1067}
    source: compiled
    evidence: [camera-shop-0-001609#8]
  - rule: IF customer how_many_points, topic nikon THEN say equipped_with_many_autofocus_points-at-nikon
    support: 16
    probability: 0.4253
    alternatives: {many_autofocus_points-at-nikon: 0.3836, not_really_no-at-nikon: 0.1063}
    source: compiled
    evidence: [camera-shop-0-001212#7, camera-shop-0-001374#8]
  - rule: IF customer sony_full_manual_control, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 22
    probability: 0.5737
    alternatives: {not_really_no-at-nikon: 0.3908}
    source: compiled
    evidence: [camera-shop-0-001194#5]
  - rule: IF customer much_2, topic nikon THEN say anything_else-at-nikon
    support: 7
    probability: 0.4453
    alternatives: {what_kind_of_photos-at-nikon: 0.2364, what-at-nikon: 0.1936}
    source: compiled
    evidence: [camera-shop-0-000007#25, camera-shop-0-000236#11, camera-shop-0-000929#4]
  - rule: IF customer come_in_different_colors_2, topic nikon THEN say available_in_lots_of_colors-at-nikon
    support: 14
    probability: 0.1283
    source: compiled
    evidence: [camera-shop-0-000524#4, camera-shop-0-000658#16, camera-shop-0-001869#5]
  - rule: IF customer thank_3, topic nikon THEN say coming-at-nikon
    support: 13
    probability: 0.7248
    alternatives: {coming-at-sony: 0.1432, full_frame_camera-at-nikon: 0.132}
    source: compiled
    evidence: [camera-shop-0-000031#12, camera-shop-0-000057#10, camera-shop-0-000119#13]
  - rule: IF customer what_but_nikon, topic nikon THEN say nikon_4-at-nikon
    support: 2
    probability: 0.2618
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.2297, sony_3-at-nikon: 0.2182, not_really_no-at-nikon: 0.1405}
    source: compiled
    evidence: [camera-shop-0-000225#18, camera-shop-0-000394#14, camera-shop-0-001493#5]
  - rule: IF customer sony_mirrorless, topic nikon THEN say not_a_mirrorless_camera-at-nikon
    support: 18
    probability: 0.5227
    alternatives: {not_really_no-at-nikon: 0.3098, all_no-at-nikon: 0.1433}
    source: compiled
    evidence: [camera-shop-0-000044#6, camera-shop-0-000190#12, camera-shop-0-000221#17]
  - rule: IF customer sony_come_in_pink, topic nikon THEN say available_in_pink-at-nikon
    support: 15
    probability: 0.535
    alternatives: {available_in_silver-at-nikon: 0.175, available_an_pink-at-nikon: 0.1509, available_in_purple-at-nikon: 0.139}
    source: compiled
    evidence: [camera-shop-0-000566#3, camera-shop-0-000567#6, camera-shop-0-000742#7]
  - rule: IF customer art_filters_on_that_one, topic nikon THEN say not_full_of_artistic_modes-at-nikon
    support: 14
    probability: 0.2766
    alternatives: {not_really_no-at-nikon: 0.2725, full_of_preset_modes-at-nikon: 0.142}
    source: compiled
    evidence: [camera-shop-0-000492#5, camera-shop-0-000803#10, camera-shop-0-000870#3]
  - rule: IF customer come_in_silver_2, topic nikon THEN say available_in_silver-at-nikon
    support: 8
    probability: 0.2898
    alternatives: {available_in_pink-at-nikon: 0.1193, not_really_no-at-nikon: 0.1133}
    source: compiled
    evidence: [camera-shop-0-001256#9]
  - rule: IF customer able_to_do_long_exposures, topic nikon THEN say no_it_is_not_able-at-nikon
    support: 5
    probability: 0.2134
    alternatives: {nikon_it_is_available-at-nikon: 0.1475, now-at-nikon: 0.1304, want_the_canon_it_is_able-at-sony: 0.1297}
    source: compiled
    evidence: [camera-shop-0-000004#6, camera-shop-0-000147#7, camera-shop-0-000690#15]
  - rule: IF customer white_version, topic nikon THEN say not_available_in_white-at-nikon
    support: 8
    probability: 0.2409
    alternatives: {not_really_no-at-nikon: 0.1768, nice_thing_is_that_it_is_available-at-nikon: 0.1266}
    source: compiled
    evidence: [camera-shop-0-000076#8, camera-shop-0-001503#6, camera-shop-0-001893#4]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic nikon THEN say not_a_mirrorless_camera-at-nikon
    support: 7
    probability: 0.2669
    alternatives: {not_really_no-at-nikon: 0.259, quite_cheap-at-nikon: 0.1279}
    source: compiled
    evidence: [camera-shop-0-000011#2, camera-shop-0-000110#2, camera-shop-0-000190#13]
  - rule: IF customer what_colors_does_this_canon_come, topic nikon THEN say available_in_lots_of_colors-at-nikon
    support: 10
    probability: 0.2473
    alternatives: {not_really_no-at-nikon: 0.1108}
    source: compiled
    evidence: [camera-shop-0-000094#13, camera-shop-0-000192#8, camera-shop-0-000556#20]
  - rule: IF customer white_sony, topic nikon THEN say not_available_in_white-at-nikon
    support: 9
    probability: 0.4256
    alternatives: {nice_thing_is_that_it_is_available-at-nikon: 0.2151, not_really_no-at-nikon: 0.1384, available_in_silver-at-nikon: 0.1204}
    source: compiled
    evidence: [camera-shop-0-000009#6, camera-shop-0-000082#6, camera-shop-0-000088#8]
  - rule: IF customer something_fully_manual_if_you_want_instead, topic nikon THEN say want_the_sony_it_is_fully_manual-at-sony
    support: 8
    probability: 0.3077
    alternatives: {nikon_it_is_available-at-nikon: 0.2367, canon_is_the_one-at-canon: 0.1991, sony_it_is_available-at-sony: 0.1875}
    source: compiled
    evidence: [camera-shop-0-000455#5, camera-shop-0-000588#4, camera-shop-0-001386#16]
  - rule: IF customer point_and_shoot_sony, topic nikon THEN say point_and_shoot_camera-at-nikon
    support: 10
    probability: 0.5833
    alternatives: {camera_is_very_light-at-nikon: 0.2739, not_really_no-at-nikon: 0.1157}
    source: compiled
    evidence: [camera-shop-0-000230#2, camera-shop-0-000605#10, camera-shop-0-000866#7]
  - rule: IF customer one_that_is_more_equipped, topic nikon THEN say equipped_with_glamour_retouch_effects-at-nikon
    support: 2
    probability: 0.1911
    alternatives: {nikon_it_is_available-at-nikon: 0.1557, sony_it_is_available-at-sony: 0.1273, canon_is_the_one-at-canon: 0.1235}
    source: compiled
    evidence: [camera-shop-0-000283#10, camera-shop-0-000354#4, camera-shop-0-000507#4]
  - rule: IF customer something_great_at_high_iso_instead, topic nikon THEN say not_great_at_high_iso-at-nikon
    support: 3
    probability: 0.405
    alternatives: {not_really_no-at-nikon: 0.2885, canon_is_the_one_that_is_great_at_high_iso-at-canon: 0.2528}
    source: compiled
    evidence: [camera-shop-0-000703#21, camera-shop-0-001424#10]
  - rule: IF customer shot_photos_canon, topic nikon THEN say nikon_4-at-nikon
    support: 2
    probability: 0.1898
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.1662, sony_3-at-nikon: 0.1572, anything_else-at-nikon: 0.1059}
    source: compiled
    evidence: [camera-shop-0-001602#4, camera-shop-0-001635#3]
  - rule: IF customer nikon_3, topic nikon THEN say not_really_no-at-nikon
    support: 2
    probability: 0.2384
    alternatives: {no_it_is_not_on_the_expensive_side-at-nikon: 0.1863, one_is_not_on_the_expensive_side-at-nikon: 0.1591, not_a_mirrorless_camera-at-nikon: 0.1099}
    source: compiled
    evidence: [camera-shop-0-000040#4, camera-shop-0-000440#3, camera-shop-0-000663#5]
  - rule: IF customer nikon_mirrorless, topic nikon THEN say not_really_no-at-nikon
    support: 5
    probability: 0.2422
    alternatives: {not_a_mirrorless_camera-at-nikon: 0.1927}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer can_i_control_nothing_manually_on_this_one, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 3
    probability: 0.4642
    alternatives: {not_really_no-at-nikon: 0.3624, no_it_is_not_a_dslr-at-nikon: 0.1328}
    source: compiled
    evidence: [camera-shop-0-000077#10, camera-shop-0-000221#11, camera-shop-0-001089#1]
  - rule: IF customer camera_heavy, topic nikon THEN say not_really_no-at-nikon
    support: 2
    probability: 0.1577
    alternatives: {light_2-at-nikon: 0.1114}
    source: compiled
    evidence: [camera-shop-0-001323#11, camera-shop-0-001531#22]
  - rule: IF customer heavy, topic nikon THEN say not_really_no-at-nikon
    support: 2
    probability: 0.2554
    alternatives: {no_it_is_not_quite_heavy-at-nikon: 0.2111, no_unfortunately_this_one_quite_heavy-at-nikon: 0.2077, light_2-at-nikon: 0.1254}
    source: compiled
    evidence: [camera-shop-0-000170#7, camera-shop-0-000746#17, camera-shop-0-001008#5]
  - rule: IF customer how_heavy_is_the_canon, topic nikon THEN say light_2-at-nikon
    support: 6
    probability: 0.2442
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-nikon: 0.2116, not_really_no-at-nikon: 0.1701}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer canon_have_bulb, topic nikon THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 9
    probability: 0.5196
    alternatives: {not_really_no-at-nikon: 0.2812, now-at-nikon: 0.1584}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer thank_i_ll_buy, topic nikon THEN say ring_you_up_at_the_counter-at-nikon
    support: 6
    probability: 0.572
    alternatives: {expensive_side-at-nikon: 0.2124, great_i_ll_ring_you_but_at_the_counter-at-nikon: 0.1813}
    source: compiled
    evidence: [camera-shop-0-000093#13, camera-shop-0-000107#12, camera-shop-0-000239#4]
  - rule: IF customer thank_which, topic nikon THEN say coming-at-nikon
    support: 7
    probability: 0.7258
    alternatives: {coming-at-sony: 0.1429, full_frame_camera-at-nikon: 0.1313}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer eos_cheap, topic nikon THEN say quite_cheap-at-nikon
    support: 5
    probability: 0.458
    alternatives: {quite_great-at-nikon: 0.2458, not_really_no-at-nikon: 0.1412, light_2-at-nikon: 0.1233}
    source: compiled
    evidence: [camera-shop-0-000025#11, camera-shop-0-000429#4, camera-shop-0-000682#8]
  - rule: IF customer can_it_do_bulb_exposures, topic nikon THEN say not_really_no-at-nikon
    support: 3
    probability: 0.364
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-nikon: 0.2616, now-at-nikon: 0.1418, not_great_at_high_iso-at-nikon: 0.1193}
    source: compiled
    evidence: [camera-shop-0-000241#2, camera-shop-0-001671#9, camera-shop-0-001945#6]
  - rule: IF customer canon_eos_pricey, topic nikon THEN say no_it_is_not_on_the_expensive_side-at-nikon
    support: 6
    probability: 0.3457
    alternatives: {not_really_no-at-nikon: 0.298, one_is_not_on_the_expensive_side-at-nikon: 0.2904}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000105#21, camera-shop-0-000750#5]
  - rule: IF customer night_iso, topic nikon THEN say not_great_at_high_iso-at-nikon
    support: 3
    probability: 0.259
    alternatives: {anything_else-at-nikon: 0.1869, not_really_no-at-nikon: 0.1831, what-at-nikon: 0.1055}
    source: compiled
    evidence: [camera-shop-0-000905#3, camera-shop-0-001513#13]
  - rule: IF customer one_that_is_more_equipped_with_many_autofocus, topic nikon THEN say equipped_with_many_autofocus_points-at-nikon
    support: 2
    probability: 0.2598
    alternatives: {equipped_with_many_autofocus_points_sony-at-sony: 0.2526, many_autofocus_points-at-nikon: 0.2355, nikon_it_is_available-at-nikon: 0.1192}
    source: compiled
    evidence: [camera-shop-0-000411#13, camera-shop-0-000416#7, camera-shop-0-000630#11]
  - rule: IF customer camera_come_in_red, topic nikon THEN say available_in_red-at-nikon
    support: 3
    probability: 0.2246
    alternatives: {available_in_black-at-nikon: 0.143, available_in_purple-at-nikon: 0.1216, not_really_no-at-nikon: 0.1085}
    source: compiled
    evidence: [camera-shop-0-000038#8, camera-shop-0-000674#8, camera-shop-0-000995#12]
  - rule: IF customer i, topic nikon THEN say anything_else-at-nikon
    support: 4
    probability: 0.5126
    alternatives: {what_kind_of_photos-at-nikon: 0.2725, what-at-nikon: 0.2078}
    source: compiled
    evidence: [camera-shop-0-000061#4, camera-shop-0-000248#3, camera-shop-0-000618#16]
  - rule: IF customer tell_me_about_sony, topic nikon THEN say nikon_4-at-nikon
    support: 6
    probability: 0.3483
    alternatives: {one_of_our_most_popular_models-at-nikon: 0.3034, sony_3-at-nikon: 0.2869}
    source: compiled
    evidence: [camera-shop-0-001740#2, camera-shop-0-001759#11]
  - rule: IF customer one_come_in_purple, topic nikon THEN say available_in_purple-at-nikon
    support: 4
    probability: 0.1438
    source: compiled
    evidence: [camera-shop-0-001970#6]
  - rule: IF customer can_this_do_dog_exposure, topic nikon THEN say no_it_is_not_able-at-nikon
    support: 4
    probability: 0.3305
    alternatives: {not_really_no-at-nikon: 0.2873, now-at-nikon: 0.2199}
    source: compiled
    evidence: [camera-shop-0-000556#8, camera-shop-0-001457#8]
  - rule: IF customer bulb_mode_2, topic nikon THEN say no_it_is_not_equipped_with_a_bulb_mode-at-nikon
    support: 4
    probability: 0.2472
    alternatives: {nikon_it_is_available-at-nikon: 0.1844, canon_is_the_one-at-canon: 0.1615, sony_it_is_available-at-sony: 0.1479}
    source: compiled
    evidence: [camera-shop-0-000526#12, camera-shop-0-001332#14, camera-shop-0-001673#13]
  - rule: IF customer one_have_full_manual_colors, topic nikon THEN say no_not_fully_manual_if_you_want-at-nikon
    support: 4
    probability: 0.4344
    alternatives: {not_really_no-at-nikon: 0.4181, now-at-nikon: 0.1227}
    source: compiled
    evidence: [camera-shop-0-000238#40, camera-shop-0-000748#14, camera-shop-0-001609#6]
  - rule: IF customer uh, topic nikon THEN say anything_else-at-nikon
    support: 3
    probability: 0.5098
    alternatives: {what_kind_of_photos-at-nikon: 0.2717, what-at-nikon: 0.2073}
    source: compiled
    evidence: [camera-shop-0-000015#7, camera-shop-0-000016#12, camera-shop-0-000307#9]
  - rule: IF unknown, topic nikon THEN say not_really_no-at-nikon
    support: 183
    probability: 0.0713
    source: compiled
    evidence: [camera-shop-0-000000#5, camera-shop-0-000007#11, camera-shop-0-000008#6]
  # topic sony (its words: sony, alpha)
  - rule: IF customer family_pictures, topic sony THEN say let-at-sony
    support: 482
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000029#12, camera-shop-0-000043#3, camera-shop-0-000045#9]
  - rule: IF customer thank, topic sony THEN say take_your_fine-at-sony
    support: 150
    probability: 0.3225
    alternatives: {dslr_2-at-sony: 0.2717, thanks_3-at-sony: 0.2595, coming-at-sony: 0.1463}
    source: compiled
    evidence: [camera-shop-0-000063#5, camera-shop-0-000565#5, camera-shop-0-000720#8]
  - rule: IF customer think_about, topic sony THEN say what-at-sony
    support: 104
    probability: 0.5619
    alternatives: {take_your_fine-at-sony: 0.3736}
    source: compiled
    evidence: [camera-shop-0-000246#9, camera-shop-0-000314#5, camera-shop-0-000393#6]
  - rule: IF customer huh_or_see, topic sony THEN say anything_else-at-sony
    support: 559
    probability: 0.6331
    alternatives: {what_kind_of_photos-at-sony: 0.2214, what-at-sony: 0.1376}
    source: compiled
    evidence: [camera-shop-0-000010#7, camera-shop-0-000010#13, camera-shop-0-000016#17]
  - rule: IF customer about_the_nikon, topic sony THEN say sony_3-at-sony
    support: 313
    probability: 0.3373
    alternatives: {one_of_our_most_popular_models-at-sony: 0.3007, nikon_4-at-sony: 0.2793}
    source: compiled
    evidence: [camera-shop-0-000309#7, camera-shop-0-000532#9, camera-shop-0-000833#4]
  - rule: IF customer tell_me_about, topic sony THEN say sony_3-at-sony
    support: 312
    probability: 0.3371
    alternatives: {one_of_our_most_popular_models-at-sony: 0.3007, nikon_4-at-sony: 0.2796}
    source: compiled
    evidence: [camera-shop-0-000197#3, camera-shop-0-000252#2, camera-shop-0-000619#5]
  - rule: IF customer point_and_shoot, topic sony THEN say not_really_no-at-sony
    support: 112
    probability: 0.3863
    alternatives: {no_it_is_not_a_point_and_shoot_camera-at-sony: 0.3858, expensive_side-at-sony: 0.1365}
    source: compiled
    evidence: [camera-shop-0-000007#9, camera-shop-0-000022#26, camera-shop-0-000028#10]
  - rule: IF customer how_autofocus, topic sony THEN say equipped_with_many_autofocus_points-at-sony
    support: 207
    probability: 0.6612
    alternatives: {not_really_no-at-sony: 0.2163, expensive_side-at-sony: 0.1148}
    source: compiled
    evidence: [camera-shop-0-000005#10, camera-shop-0-000052#16, camera-shop-0-000071#5]
  - rule: IF customer retouch, topic sony THEN say no_not_equipped_with_glamour_retouch-at-sony
    support: 173
    probability: 0.5133
    alternatives: {not_really_no-at-sony: 0.4559}
    source: compiled
    evidence: [camera-shop-0-000010#6, camera-shop-0-000025#2, camera-shop-0-000052#12]
  - rule: IF customer how_is_the_iso, topic sony THEN say not_really_no-at-sony
    support: 67
    probability: 0.437
    alternatives: {not_great_at_high_iso-at-sony: 0.4185, no_unfortunately_this_one-at-sony: 0.1007}
    source: compiled
    evidence: [camera-shop-0-000012#5, camera-shop-0-000016#18, camera-shop-0-000028#11]
  - rule: IF customer ll, topic sony THEN say ring_you_up_at_the_counter-at-sony
    support: 72
    probability: 0.5084
    alternatives: {excellent_choice_let_s_go-at-sony: 0.4916}
    source: compiled
    evidence: [camera-shop-0-000008#9, camera-shop-0-000009#12, camera-shop-0-000034#4]
  - rule: IF customer thank_would_or_high_or_osaka, topic sony THEN say not_really_no-at-sony
    support: 17
    probability: 0.0823
    source: compiled
    evidence: [camera-shop-0-000202#7, camera-shop-0-000305#3, camera-shop-0-000353#8]
  - rule: IF customer ll_2, topic sony THEN say ring_you_up_at_the_counter-at-sony
    support: 75
    probability: 0.5029
    alternatives: {excellent_choice_let_s_go-at-sony: 0.4971}
    source: compiled
    evidence: [camera-shop-0-000002#10, camera-shop-0-000021#12, camera-shop-0-000026#15]
  - rule: IF customer artistic_modes, topic sony THEN say full_of_artistic_modes-at-sony
    support: 124
    probability: 0.4007
    alternatives: {full_of_preset_modes-at-sony: 0.2197, not_really_no-at-sony: 0.1968, full_of_preset_modes_which_makes-at-sony: 0.1667}
    source: compiled
    evidence: [camera-shop-0-000138#7, camera-shop-0-000196#6, camera-shop-0-000197#5]
  - rule: IF customer excuse_or_snapshots, topic sony THEN say not_really_no-at-sony
    support: 13
    probability: 0.0717
    source: compiled
    evidence: [camera-shop-0-000105#7, camera-shop-0-000200#7, camera-shop-0-000278#19]
  - rule: IF customer can_long_exposure, topic sony THEN say able_to_do_long_exposures_2-at-sony
    support: 138
    probability: 0.6315
    alternatives: {which_makes_it_good_or_art_school-at-sony: 0.1479, want_the_canon_it_is_able-at-canon: 0.1171}
    source: compiled
    evidence: [camera-shop-0-000028#9, camera-shop-0-000044#4, camera-shop-0-000109#5]
  - rule: IF customer come_in_purple, topic sony THEN say not_really_no-at-sony
    support: 49
    probability: 0.1982
    alternatives: {not_available_in_purple-at-sony: 0.1711, available_in_black-at-sony: 0.1162, not_available_in_red-at-sony: 0.1043}
    source: compiled
    evidence: [camera-shop-0-000008#5, camera-shop-0-000032#5, camera-shop-0-000052#14]
  - rule: IF customer idea_yet_or_hard_to_say, topic sony THEN say sony_3-at-sony
    support: 12
    probability: 0.1912
    alternatives: {one_of_our_most_popular_models-at-sony: 0.175, nikon_4-at-sony: 0.1597, not_really_no-at-sony: 0.156}
    source: compiled
    evidence: [camera-shop-0-000190#11, camera-shop-0-000217#10, camera-shop-0-000732#5]
  - rule: IF customer buy, topic sony THEN say ring_you_up_at_the_counter-at-sony
    support: 60
    probability: 0.5158
    alternatives: {excellent_choice_let_s_go-at-sony: 0.4842}
    source: compiled
    evidence: [camera-shop-0-000016#26, camera-shop-0-000133#15, camera-shop-0-000193#5]
  - rule: IF customer one_or_weigh_a_lot, topic sony THEN say not_really_no-at-sony
    support: 41
    probability: 0.1437
    source: compiled
    evidence: [camera-shop-0-000144#14, camera-shop-0-000309#16, camera-shop-0-000511#44]
  - rule: IF customer full_manual_control, topic sony THEN say fully_manual_if_you_want-at-sony
    support: 129
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000013#4, camera-shop-0-000016#10, camera-shop-0-000018#10]
  - rule: IF customer come_in_pink, topic sony THEN say no_it_is_not_available_in_pink-at-sony
    support: 94
    probability: 0.307
    alternatives: {not_really_no-at-sony: 0.2898, available_in_silver-at-sony: 0.1148, not_available_in_purple-at-sony: 0.1048}
    source: compiled
    evidence: [camera-shop-0-000029#9, camera-shop-0-000045#10, camera-shop-0-000247#14]
  - rule: IF customer scene_modes, topic sony THEN say full_of_preset_modes-at-sony
    support: 114
    probability: 0.4706
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.4041, full_of_artistic_modes-at-sony: 0.1212}
    source: compiled
    evidence: [camera-shop-0-000022#23, camera-shop-0-000028#5, camera-shop-0-000076#9]
  - rule: IF customer red, topic sony THEN say not_really_no-at-sony
    support: 38
    probability: 0.2355
    alternatives: {not_available_in_red-at-sony: 0.1737, available_in_black-at-sony: 0.1225, not_available_in_purple-at-sony: 0.1167}
    source: compiled
    evidence: [camera-shop-0-000113#5, camera-shop-0-000134#12, camera-shop-0-000213#10]
  - rule: IF customer come_in_white, topic sony THEN say available_in_white-at-sony
    support: 67
    probability: 0.2179
    alternatives: {not_really_no-at-sony: 0.1559, one_2-at-sony: 0.1371}
    source: compiled
    evidence: [camera-shop-0-000029#11, camera-shop-0-000353#14, camera-shop-0-000444#15]
  - rule: IF customer canon_eos, topic sony THEN say not_really_no-at-sony
    support: 8
    probability: 0.0899
    source: compiled
    evidence: [camera-shop-0-000665#7]
  - rule: IF customer dslr_camera, topic sony THEN say not_really_no-at-sony
    support: 34
    probability: 0.2446
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.1443}
    source: compiled
    evidence: [camera-shop-0-000010#9, camera-shop-0-000052#13, camera-shop-0-000197#4]
  - rule: IF customer modes, topic sony THEN say full_of_preset_modes-at-sony
    support: 42
    probability: 0.1548
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.1304, not_really_no-at-sony: 0.1131}
    source: compiled
    evidence: [camera-shop-0-000202#12, camera-shop-0-000388#21, camera-shop-0-000491#12]
  - rule: IF customer how_much, topic sony THEN say quite_cheap-at-sony
    support: 54
    probability: 0.3691
    alternatives: {not_really_no-at-sony: 0.1847, light_2-at-sony: 0.1247}
    source: compiled
    evidence: [camera-shop-0-000022#25, camera-shop-0-000081#5, camera-shop-0-000144#15]
  - rule: IF customer nikon, topic sony THEN say not_really_no-at-sony
    support: 5
    probability: 0.0742
    source: compiled
    evidence: [camera-shop-0-000495#4, camera-shop-0-000706#5, camera-shop-0-001026#4]
  - rule: IF customer black, topic sony THEN say available_in_black-at-sony
    support: 74
    probability: 0.2659
    alternatives: {should_mention_it_is_available-at-sony: 0.1562, available_fine-at-sony: 0.1214, not_available_in_purple-at-sony: 0.115}
    source: compiled
    evidence: [camera-shop-0-000105#16, camera-shop-0-000144#6, camera-shop-0-000271#6]
  - rule: IF customer pricey, topic sony THEN say one_is_not_on_the_expensive_side-at-sony
    support: 47
    probability: 0.1835
    alternatives: {no_it_is_not_on_the_expensive_side-at-sony: 0.1668, not_really_no-at-sony: 0.1622, no_it_is_not-at-sony: 0.1067}
    source: compiled
    evidence: [camera-shop-0-000101#4, camera-shop-0-000245#8, camera-shop-0-000309#13]
  - rule: IF customer full_frame, topic sony THEN say not_a_full_frame_camera-at-sony
    support: 49
    probability: 0.3185
    alternatives: {not_really_no-at-sony: 0.2714}
    source: compiled
    evidence: [camera-shop-0-000184#10, camera-shop-0-000466#14, camera-shop-0-000541#12]
  - rule: IF customer high_iso, topic sony THEN say not_really_no-at-sony
    support: 26
    probability: 0.4508
    alternatives: {not_great_at_high_iso-at-sony: 0.4036, no_unfortunately_this_one-at-sony: 0.1014}
    source: compiled
    evidence: [camera-shop-0-000005#8, camera-shop-0-000007#7, camera-shop-0-000053#9]
  - rule: IF customer control_manually_on_the_canon, topic sony THEN say fully_manual_if_you_want-at-sony
    support: 52
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000598#26, camera-shop-0-000676#6, camera-shop-0-000955#9]
  - rule: IF customer modes_on_the_nikon, topic sony THEN say full_of_preset_modes-at-sony
    support: 56
    probability: 0.4743
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.4082, full_of_artistic_modes-at-sony: 0.1131}
    source: compiled
    evidence: [camera-shop-0-000070#7, camera-shop-0-000071#7, camera-shop-0-000076#4]
  - rule: IF customer come_in_different_colors, topic sony THEN say not_really_no-at-sony
    support: 15
    probability: 0.2582
    alternatives: {no_not_available_in_lots-at-sony: 0.2214, not_available_in_purple-at-sony: 0.1179, available_in_black-at-sony: 0.101}
    source: compiled
    evidence: [camera-shop-0-000025#3, camera-shop-0-000067#4, camera-shop-0-000098#5]
  - rule: IF customer nikon_a_point_and_shoot, topic sony THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 56
    probability: 0.4924
    alternatives: {not_really_no-at-sony: 0.3275, expensive_side-at-sony: 0.1386}
    source: compiled
    evidence: [camera-shop-0-000101#2, camera-shop-0-000452#2]
  - rule: IF customer iso_on_this_canon, topic sony THEN say not_great_at_high_iso-at-sony
    support: 49
    probability: 0.5105
    alternatives: {not_really_no-at-sony: 0.3496}
    source: compiled
    evidence: [camera-shop-0-000332#5, camera-shop-0-000690#22, camera-shop-0-001791#7]
  - rule: IF customer can_long_exposure_canon, topic sony THEN say able_to_do_long_exposures_2-at-sony
    support: 44
    probability: 0.5912
    alternatives: {which_makes_it_good_or_art_school-at-sony: 0.1371, want_the_canon_it_is_able-at-canon: 0.1096}
    source: compiled
    evidence: [camera-shop-0-000320#6, camera-shop-0-001378#7, camera-shop-0-001799#4]
  - rule: IF customer one, topic sony THEN say full_of_artistic_modes-at-sony
    support: 32
    probability: 0.3239
    alternatives: {full_of_preset_modes-at-sony: 0.2401, full_of_preset_modes_which_makes-at-sony: 0.189, not_really_no-at-sony: 0.1815}
    source: compiled
    evidence: [camera-shop-0-000223#12, camera-shop-0-000353#7, camera-shop-0-000490#11]
  - rule: IF customer light, topic sony THEN say light_2-at-sony
    support: 29
    probability: 0.2391
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-sony: 0.182, not_really_no-at-sony: 0.1557}
    source: compiled
    evidence: [camera-shop-0-000466#13, camera-shop-0-000963#5, camera-shop-0-001064#7]
  - rule: IF customer can_this_do_bulb, topic sony THEN say not_really_no-at-sony
    support: 15
    probability: 0.4603
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.3806, no_not_equipped_with_glamour_retouch-at-sony: 0.1433}
    source: compiled
    evidence: [camera-shop-0-000371#15, camera-shop-0-000412#12, camera-shop-0-000422#13]
  - rule: IF customer iso_on_the_nikon, topic sony THEN say not_great_at_high_iso-at-sony
    support: 40
    probability: 0.4546
    alternatives: {not_really_no-at-sony: 0.4007}
    source: compiled
    evidence: [camera-shop-0-000008#7, camera-shop-0-000073#3, camera-shop-0-000103#8]
  - rule: IF customer how_autofocus_on_the_nikon, topic sony THEN say equipped_with_many_autofocus_points-at-sony
    support: 43
    probability: 0.8745
    alternatives: {expensive_side-at-sony: 0.1175}
    source: compiled
    evidence: [camera-shop-0-000630#4, camera-shop-0-001042#7]
  - rule: IF customer tell_about, topic sony THEN say sony_3-at-sony
    support: 25
    probability: 0.3366
    alternatives: {one_of_our_most_popular_models-at-sony: 0.3005, nikon_4-at-sony: 0.279}
    source: compiled
    evidence: [camera-shop-0-000387#6, camera-shop-0-000520#2, camera-shop-0-000595#11]
  - rule: IF customer what_colors_come, topic sony THEN say not_really_no-at-sony
    support: 17
    probability: 0.1942
    alternatives: {no_not_available_in_lots-at-sony: 0.1184}
    source: compiled
    evidence: [camera-shop-0-000048#6, camera-shop-0-000088#15, camera-shop-0-000105#14]
  - rule: IF customer one_that_is_more_available, topic sony THEN say canon_fully_manual_if_you_want-at-canon
    support: 6
    probability: 0.3018
    alternatives: {available-at-sony: 0.1836, want_the_canon-at-canon: 0.1546, nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.1376}
    source: compiled
    evidence: [camera-shop-0-000025#4, camera-shop-0-000288#13, camera-shop-0-000332#7]
  - rule: IF customer nikon_retouching, topic sony THEN say no_not_equipped_with_glamour_retouch-at-sony
    support: 34
    probability: 0.633
    alternatives: {not_really_no-at-sony: 0.3328}
    source: compiled
    evidence: [camera-shop-0-000556#17, camera-shop-0-000951#12]
  - rule: IF customer full_frame_canon, topic sony THEN say not_a_full_frame_camera-at-sony
    support: 31
    probability: 0.5372
    alternatives: {not_really_no-at-sony: 0.2081, lot-at-sony: 0.1271}
    source: compiled
    evidence: [camera-shop-0-000006#8, camera-shop-0-000033#1, camera-shop-0-000045#7]
  - rule: IF customer canon, topic sony THEN say full_of_artistic_modes-at-sony
    support: 30
    probability: 0.4374
    alternatives: {full_of_preset_modes-at-sony: 0.2204, full_of_preset_modes_which_makes-at-sony: 0.166, not_really_no-at-sony: 0.1585}
    source: compiled
    evidence: [camera-shop-0-000052#5, camera-shop-0-000151#5, camera-shop-0-000252#13]
  - rule: IF customer something_dslr_instead, topic sony THEN say canon_fully_manual_if_you_want-at-canon
    support: 4
    probability: 0.2733
    alternatives: {want_the_canon-at-canon: 0.1637, no_it_is_not_a_dslr-at-sony: 0.1448, nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.1198}
    source: compiled
    evidence: [camera-shop-0-000213#8, camera-shop-0-000809#12, camera-shop-0-001370#8]
  - rule: IF customer nikon_2, topic sony THEN say quite_cheap-at-sony
    support: 27
    probability: 0.5325
    alternatives: {light_2-at-sony: 0.1701, not_really_no-at-sony: 0.1608, light_which_makes_it_good_for_the_outdoors-at-sony: 0.126}
    source: compiled
    evidence: [camera-shop-0-000194#19, camera-shop-0-001462#1]
  - rule: IF customer black_camera, topic sony THEN say available_in_black-at-sony
    support: 21
    probability: 0.1859
    alternatives: {not_really_no-at-sony: 0.1465, not_available_in_red-at-sony: 0.1174, not_available_in_purple-at-sony: 0.1093}
    source: compiled
    evidence: [camera-shop-0-000194#13, camera-shop-0-000257#12, camera-shop-0-000428#6]
  - rule: IF customer canon_easy_to_just_point, topic sony THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 26
    probability: 0.3348
    alternatives: {not_really_no-at-sony: 0.3172, expensive_side-at-sony: 0.1179}
    source: compiled
    evidence: [camera-shop-0-000036#3, camera-shop-0-000111#3, camera-shop-0-000331#10]
  - rule: IF customer bulb_mode, topic sony THEN say not_really_no-at-sony
    support: 11
    probability: 0.2433
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.1556}
    source: compiled
    evidence: [camera-shop-0-000105#10, camera-shop-0-000223#6, camera-shop-0-000309#14]
  - rule: IF customer one_that_is_more_available_2, topic sony THEN say canon_fully_manual_if_you_want-at-canon
    support: 5
    probability: 0.3711
    alternatives: {nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.1561, available-at-sony: 0.1433, want_the_canon_it_is_able-at-canon: 0.1423}
    source: compiled
    evidence: [camera-shop-0-000007#17, camera-shop-0-000049#15, camera-shop-0-000067#8]
  - rule: IF customer camera_mirrorless, topic sony THEN say not_really_no-at-sony
    support: 5
    probability: 0.1004
    source: compiled
    evidence: [camera-shop-0-000511#33, camera-shop-0-001087#7, camera-shop-0-001519#4]
  - rule: IF customer much, topic sony THEN say take_your_fine-at-sony
    support: 3
    probability: 0.315
    alternatives: {thanks_3-at-sony: 0.2701, dslr_2-at-sony: 0.2607, coming-at-sony: 0.1543}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000160#12, camera-shop-0-000166#12]
  - rule: IF customer canon_weigh_a_lot, topic sony THEN say no_unfortunately_this_one_quite_heavy-at-sony
    support: 18
    probability: 0.2057
    alternatives: {not_really_no-at-sony: 0.1888, no_it_is_not_quite_heavy-at-sony: 0.1763, light_2-at-sony: 0.1747}
    source: compiled
    evidence: [camera-shop-0-000641#8]
  - rule: IF customer dslr, topic sony THEN say not_really_no-at-sony
    support: 7
    probability: 0.3443
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.2787, no_unfortunately_this_one-at-sony: 0.1122, not_great_at_high_iso-at-sony: 0.1022}
    source: compiled
    evidence: [camera-shop-0-000101#5, camera-shop-0-000247#10, camera-shop-0-000440#5]
  - rule: IF customer nikon_light, topic sony THEN say light_2-at-sony
    support: 19
    probability: 0.3162
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-sony: 0.2402, no_it_is_not_quite_heavy-at-sony: 0.1125, not_really_no-at-sony: 0.1018}
    source: compiled
    evidence: [camera-shop-0-000117#5, camera-shop-0-000147#9, camera-shop-0-000233#8]
  - rule: IF customer can_long_exposure_2, topic sony THEN say able_to_do_long_exposures_2-at-sony
    support: 19
    probability: 0.5417
    alternatives: {which_makes_it_good_or_art_school-at-sony: 0.1296, not_really_no-at-sony: 0.1291}
    source: compiled
    evidence: [camera-shop-0-000059#7, camera-shop-0-000201#9, camera-shop-0-000382#7]
  - rule: IF customer come_in_silver, topic sony THEN say available_in_silver-at-sony
    support: 19
    probability: 0.4721
    alternatives: {not_really_no-at-sony: 0.1585, one_2-at-sony: 0.1074, no_it_is_not_available_in_pink-at-sony: 0.1069}
    source: compiled
    evidence: [camera-shop-0-000229#16, camera-shop-0-000498#6, camera-shop-0-000582#10]
  - rule: IF customer eos_do_beauty_retouching, topic sony THEN say no_not_equipped_with_glamour_retouch-at-sony
    support: 16
    probability: 0.4629
    alternatives: {not_really_no-at-sony: 0.3843, full_of_preset_modes-at-sony: 0.1236}
    source: compiled
    evidence: [camera-shop-0-000079#15, camera-shop-0-000245#2, camera-shop-0-000335#4]
  - rule: IF customer version, topic sony THEN say anything_else-at-sony
    support: 4
    probability: 0.5532
    alternatives: {not_really_no-at-sony: 0.2411, what_kind_of_photos-at-sony: 0.2057}
    source: compiled
    evidence: [camera-shop-0-000133#13, camera-shop-0-001252#20, camera-shop-0-001348#22]
  - rule: IF customer canon_eos_have_preset_modes, topic sony THEN say full_of_preset_modes-at-sony
    support: 17
    probability: 0.3873
    alternatives: {full_of_preset_modes_which_makes-at-sony: 0.3309, not_really_no-at-sony: 0.1204, full_of_artistic_modes-at-sony: 0.111}
    source: compiled
    evidence: [camera-shop-0-000584#2, camera-shop-0-000730#3]
  - rule: IF customer canon_a_dslr, topic sony THEN say no_it_is_not_a_dslr-at-sony
    support: 22
    probability: 0.4242
    alternatives: {not_really_no-at-sony: 0.2973, no_unfortunately_this_one-at-sony: 0.1339, now-at-sony: 0.1002}
    source: compiled
    evidence: [camera-shop-0-000012#4, camera-shop-0-000053#3, camera-shop-0-000106#5]
  - rule: IF customer weigh_a_lot, topic sony THEN say not_really_no-at-sony
    support: 9
    probability: 0.1877
    source: compiled
    evidence: [camera-shop-0-000282#4, camera-shop-0-000388#11, camera-shop-0-000394#4]
  - rule: IF customer much_2, topic sony THEN say anything_else-at-sony
    support: 7
    probability: 0.5164
    alternatives: {what_kind_of_photos-at-sony: 0.1829, what-at-sony: 0.1597}
    source: compiled
    evidence: [camera-shop-0-000742#20, camera-shop-0-000750#19, camera-shop-0-000911#12]
  - rule: IF customer come_in_different_colors_2, topic sony THEN say not_really_no-at-sony
    support: 8
    probability: 0.1483
    source: compiled
    evidence: [camera-shop-0-000587#11, camera-shop-0-001123#6, camera-shop-0-001206#19]
  - rule: IF customer thank_3, topic sony THEN say take_your_fine-at-sony
    support: 2
    probability: 0.3144
    alternatives: {dslr_2-at-sony: 0.2665, thanks_3-at-sony: 0.2661, coming-at-sony: 0.153}
    source: compiled
    evidence: [camera-shop-0-000031#12, camera-shop-0-000057#10, camera-shop-0-000119#13]
  - rule: IF customer coming_before_a_camera, topic sony THEN say anything_else-at-sony
    support: 2
    probability: 0.1619
    source: compiled
    evidence: [camera-shop-0-001201#4, camera-shop-0-001322#4, camera-shop-0-001547#23]
  - rule: IF customer what_but_nikon, topic sony THEN say sony_3-at-sony
    support: 2
    probability: 0.3557
    alternatives: {one_of_our_most_popular_models-at-sony: 0.3205, nikon_4-at-sony: 0.2962}
    source: compiled
    evidence: [camera-shop-0-000052#1, camera-shop-0-000106#1, camera-shop-0-000194#23]
  - rule: IF customer come_in_red, topic sony THEN say not_really_no-at-sony
    support: 5
    probability: 0.2132
    alternatives: {not_available_in_red-at-sony: 0.2062, available_in_black-at-sony: 0.1353, not_available_in_purple-at-sony: 0.1278}
    source: compiled
    evidence: [camera-shop-0-000182#16, camera-shop-0-000951#13, camera-shop-0-001245#7]
  - rule: IF customer nikon_come_colors, topic sony THEN say no_not_available_in_lots-at-sony
    support: 17
    probability: 0.3378
    alternatives: {not_really_no-at-sony: 0.2266, not_available_in_purple-at-sony: 0.1365, no_know_available-at-sony: 0.1265}
    source: compiled
    evidence: [camera-shop-0-000049#3, camera-shop-0-000214#10, camera-shop-0-000288#7]
  - rule: IF customer art_filters_on_that_one, topic sony THEN say full_of_artistic_modes-at-sony
    support: 14
    probability: 0.3119
    alternatives: {not_really_no-at-sony: 0.1934, full_of_preset_modes-at-sony: 0.1815, full_of_preset_modes_which_makes-at-sony: 0.1382}
    source: compiled
    evidence: [camera-shop-0-000986#5, camera-shop-0-001252#13]
  - rule: IF customer come_in_silver_2, topic sony THEN say available_in_silver-at-sony
    support: 7
    probability: 0.3059
    alternatives: {not_really_no-at-sony: 0.1325}
    source: compiled
    evidence: [camera-shop-0-000285#15, camera-shop-0-000403#10]
  - rule: IF customer coolpix_a_dslr, topic sony THEN say not_really_no-at-sony
    support: 4
    probability: 0.3552
    alternatives: {no_it_is_not_a_dslr-at-sony: 0.331, no_unfortunately_this_one-at-sony: 0.1295}
    source: compiled
    evidence: [camera-shop-0-001586#21]
  - rule: IF customer can_i_get_this_nikon_in_black, topic sony THEN say available_in_black-at-sony
    support: 11
    probability: 0.261
    alternatives: {should_mention_it_is_available-at-sony: 0.1585, available_fine-at-sony: 0.1199, not_available_in_purple-at-sony: 0.1168}
    source: compiled
    evidence: [camera-shop-0-000153#5, camera-shop-0-000160#3, camera-shop-0-000447#5]
  - rule: IF customer one_that_is_more_fully_manual_if_you_want, topic sony THEN say canon_fully_manual_if_you_want-at-canon
    support: 16
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000238#20, camera-shop-0-000506#14, camera-shop-0-000728#13]
  - rule: IF customer able_to_do_long_exposures, topic sony THEN say able_to_do_long_exposures_2-at-sony
    support: 6
    probability: 0.6439
    alternatives: {want_the_canon_it_is_able-at-canon: 0.3325}
    source: compiled
    evidence: [camera-shop-0-000187#13, camera-shop-0-000311#7, camera-shop-0-000519#18]
  - rule: IF customer camera_come_in_silver, topic sony THEN say available_in_silver-at-sony
    support: 12
    probability: 0.5334
    alternatives: {not_really_no-at-sony: 0.1368, no_it_is_not_available_in_pink-at-sony: 0.1184, one_2-at-sony: 0.1139}
    source: compiled
    evidence: [camera-shop-0-001000#4, camera-shop-0-001120#13]
  - rule: IF customer one_that_is_more_quite, topic sony THEN say canon_fully_manual_if_you_want-at-canon
    support: 3
    probability: 0.3946
    alternatives: {nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.1567, want_the_canon_it_is_able-at-canon: 0.142}
    source: compiled
    evidence: [camera-shop-0-000094#8, camera-shop-0-000184#8, camera-shop-0-000213#13]
  - rule: IF customer canon_one_of_those_mirrorless_cameras, topic sony THEN say mirrorless_camera-at-sony
    support: 7
    probability: 0.2284
    alternatives: {not_really_no-at-sony: 0.1571}
    source: compiled
    evidence: [camera-shop-0-000432#4]
  - rule: IF customer can_i_control_everything_manually_coolpix, topic sony THEN say fully_manual_if_you_want-at-sony
    support: 9
    probability: 0.7668
    alternatives: {not_really_no-at-sony: 0.2332}
    source: compiled
    evidence: [camera-shop-0-000464#3, camera-shop-0-000504#5, camera-shop-0-000539#7]
  - rule: IF customer can_could_tell_me_about, topic sony THEN say sony_3-at-sony
    support: 10
    probability: 0.3259
    alternatives: {one_of_our_most_popular_models-at-sony: 0.2905, nikon_4-at-sony: 0.27}
    source: compiled
    evidence: [camera-shop-0-000899#3, camera-shop-0-001023#7, camera-shop-0-001102#12]
  - rule: IF customer purple, topic sony THEN say not_available_in_purple-at-sony
    support: 9
    probability: 0.2071
    alternatives: {not_really_no-at-sony: 0.1734, available_in_black-at-sony: 0.1355, not_available_in_red-at-sony: 0.1193}
    source: compiled
    evidence: [camera-shop-0-000007#41, camera-shop-0-000026#13, camera-shop-0-000112#3]
  - rule: IF customer one_that_is_more_equipped, topic sony THEN say no_not_equipped_with_glamour_retouch-at-sony
    support: 2
    probability: 0.2667
    alternatives: {not_really_no-at-sony: 0.2052, nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.1906, want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon: 0.1167}
    source: compiled
    evidence: [camera-shop-0-000184#13, camera-shop-0-000213#7, camera-shop-0-000424#6]
  - rule: IF customer something_great_at_high_iso_instead, topic sony THEN say not_great_at_high_iso-at-sony
    support: 3
    probability: 0.3859
    alternatives: {canon_is_the_one_that_is_great_at_high_iso-at-canon: 0.2844, not_really_no-at-sony: 0.2561}
    source: compiled
    evidence: [camera-shop-0-000519#21, camera-shop-0-000961#9, camera-shop-0-001332#11]
  - rule: IF customer nikon_have_artistic_modes, topic sony THEN say full_of_artistic_modes-at-sony
    support: 7
    probability: 0.4294
    alternatives: {full_of_preset_modes-at-sony: 0.2156, not_really_no-at-sony: 0.1778, full_of_preset_modes_which_makes-at-sony: 0.1618}
    source: compiled
    evidence: [camera-shop-0-000171#5, camera-shop-0-000178#4, camera-shop-0-000513#9]
  - rule: IF customer nikon_3, topic sony THEN say one_is_not_on_the_expensive_side-at-sony
    support: 5
    probability: 0.1609
    alternatives: {not_really_no-at-sony: 0.1503, no_it_is_not_on_the_expensive_side-at-sony: 0.1458}
    source: compiled
    evidence: [camera-shop-0-000040#4, camera-shop-0-000257#14, camera-shop-0-000440#3]
  - rule: IF customer one_expensive_side, topic sony THEN say one_is_not_on_the_expensive_side-at-sony
    support: 5
    probability: 0.2116
    alternatives: {no_it_is_not_on_the_expensive_side-at-sony: 0.1918, not_really_no-at-sony: 0.174, no_it_is_not-at-sony: 0.1219}
    source: compiled
    evidence: [camera-shop-0-000001#7]
  - rule: IF customer nikon_mirrorless, topic sony THEN say mirrorless_camera-at-sony
    support: 9
    probability: 0.2953
    alternatives: {not_really_no-at-sony: 0.183}
    source: compiled
    evidence: [camera-shop-0-000066#3, camera-shop-0-000082#9, camera-shop-0-000144#28]
  - rule: IF customer camera_heavy, topic sony THEN say not_really_no-at-sony
    support: 3
    probability: 0.1535
    alternatives: {light_2-at-sony: 0.1036}
    source: compiled
    evidence: [camera-shop-0-000388#13, camera-shop-0-000868#12, camera-shop-0-000928#10]
  - rule: IF customer heavy, topic sony THEN say no_unfortunately_this_one_quite_heavy-at-sony
    support: 8
    probability: 0.2165
    alternatives: {not_really_no-at-sony: 0.2157, no_it_is_not_quite_heavy-at-sony: 0.1696, light_2-at-sony: 0.1516}
    source: compiled
    evidence: [camera-shop-0-001819#8, camera-shop-0-001853#14]
  - rule: IF customer how_heavy_is_the_canon, topic sony THEN say light_2-at-sony
    support: 6
    probability: 0.2347
    alternatives: {light_which_makes_it_good_for_the_outdoors-at-sony: 0.1785, not_really_no-at-sony: 0.1587}
    source: compiled
    evidence: [camera-shop-0-000093#11, camera-shop-0-000338#19, camera-shop-0-000664#9]
  - rule: IF customer canon_have_bulb, topic sony THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 9
    probability: 0.6658
    alternatives: {not_really_no-at-sony: 0.3019}
    source: compiled
    evidence: [camera-shop-0-000105#17, camera-shop-0-000194#4, camera-shop-0-000357#3]
  - rule: IF customer thank_i_ll_buy, topic sony THEN say ring_you_up_at_the_counter-at-sony
    support: 4
    probability: 0.5056
    alternatives: {excellent_choice_let_s_go-at-sony: 0.4944}
    source: compiled
    evidence: [camera-shop-0-000093#13, camera-shop-0-000107#12, camera-shop-0-000239#4]
  - rule: IF customer nikon_bulb, topic sony THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 7
    probability: 0.3822
    alternatives: {not_really_no-at-sony: 0.2857, full_of_preset_modes-at-sony: 0.1575, able_to_do_long_exposures_2-at-sony: 0.1573}
    source: compiled
    evidence: [camera-shop-0-000250#5, camera-shop-0-000254#3, camera-shop-0-000319#3]
  - rule: IF customer come, topic sony THEN say available_in_silver-at-sony
    support: 3
    probability: 0.2432
    alternatives: {sony_3-at-sony: 0.1302, one_of_our_most_popular_models-at-sony: 0.1181, nikon_4-at-sony: 0.1086}
    source: compiled
    evidence: [camera-shop-0-000466#16, camera-shop-0-001261#9]
  - rule: IF customer camera_expensive, topic sony THEN say not_really_no-at-sony
    support: 2
    probability: 0.2229
    alternatives: {one_is_not_on_the_expensive_side-at-sony: 0.2133, no_it_is_not_on_the_expensive_side-at-sony: 0.1908, no_it_is_not-at-sony: 0.1223}
    source: compiled
    evidence: [camera-shop-0-000500#6, camera-shop-0-000723#9, camera-shop-0-001368#9]
  - rule: IF customer eos_cheap, topic sony THEN say quite_cheap-at-sony
    support: 5
    probability: 0.681
    alternatives: {light_2-at-sony: 0.1916, one_is_not_on_the_expensive_side-at-sony: 0.1178}
    source: compiled
    evidence: [camera-shop-0-000025#11, camera-shop-0-000429#4, camera-shop-0-000682#8]
  - rule: IF customer can_it_do_bulb_exposures, topic sony THEN say not_really_no-at-sony
    support: 3
    probability: 0.3541
    alternatives: {no_it_is_not_equipped_with_a_bulb_mode-at-sony: 0.2444, no_not_equipped_with_glamour_retouch-at-sony: 0.1058, not_great_at_high_iso-at-sony: 0.1028}
    source: compiled
    evidence: [camera-shop-0-000016#24, camera-shop-0-000359#7, camera-shop-0-000698#4]
  - rule: IF customer nikon_coolpix_come_in_pink, topic sony THEN say no_it_is_not_available_in_pink-at-sony
    support: 8
    probability: 0.6733
    alternatives: {not_really_no-at-sony: 0.3128}
    source: compiled
    evidence: [camera-shop-0-000067#12, camera-shop-0-000308#4, camera-shop-0-000404#3]
  - rule: IF customer sony_heavy, topic sony THEN say not_really_no-at-sony
    support: 3
    probability: 0.1862
    source: compiled
    evidence: [camera-shop-0-000004#7, camera-shop-0-000007#6, camera-shop-0-000105#4]
  - rule: IF customer canon_eos_pricey, topic sony THEN say one_is_not_on_the_expensive_side-at-sony
    support: 6
    probability: 0.2549
    alternatives: {no_it_is_not_on_the_expensive_side-at-sony: 0.2318, not_really_no-at-sony: 0.1816, no_it_is_not-at-sony: 0.1486}
    source: compiled
    evidence: [camera-shop-0-000083#4, camera-shop-0-000105#21, camera-shop-0-000750#5]
  - rule: IF customer something_equipped_with_glamour_retouch_effects, topic sony THEN say no_not_equipped_with_glamour_retouch-at-sony
    support: 2
    probability: 0.4484
    alternatives: {nikon_is_the_one_that_is_equipped_with_glamour-at-nikon: 0.2807, not_really_no-at-sony: 0.2157}
    source: compiled
    evidence: [camera-shop-0-000258#21, camera-shop-0-001556#10, camera-shop-0-001822#9]
  - rule: IF customer white_version_of_the_nikon, topic sony THEN say available_in_white-at-sony
    support: 5
    probability: 0.3942
    alternatives: {one_2-at-sony: 0.2282, not_really_no-at-sony: 0.1904}
    source: compiled
    evidence: [camera-shop-0-001901#9]
  - rule: IF customer say_, topic sony THEN say anything_else-at-sony
    support: 3
    probability: 0.2751
    alternatives: {sony_3-at-sony: 0.187, one_of_our_most_popular_models-at-sony: 0.1668, nikon_4-at-sony: 0.1553}
    source: compiled
    evidence: [camera-shop-0-000221#14]
  - rule: IF customer night_iso, topic sony THEN say not_great_at_high_iso-at-sony
    support: 3
    probability: 0.3055
    alternatives: {not_really_no-at-sony: 0.2389, anything_else-at-sony: 0.2257, not_available_in_red-at-sony: 0.1028}
    source: compiled
    evidence: [camera-shop-0-000757#10]
  - rule: IF customer i_2, topic sony THEN say anything_else-at-sony
    support: 3
    probability: 0.535
    alternatives: {what_kind_of_photos-at-sony: 0.188, able_to_do_long_exposures_2-at-sony: 0.1462, what-at-sony: 0.1204}
    source: compiled
    evidence: [camera-shop-0-000232#4, camera-shop-0-000526#13, camera-shop-0-001324#21]
  - rule: IF customer come_in_fine, topic sony THEN say no_it_is_not_available_in_pink-at-sony
    support: 2
    probability: 0.1373
    alternatives: {not_really_no-at-sony: 0.1212, available_in_black-at-sony: 0.1209, not_available_in_purple-at-sony: 0.1072}
    source: compiled
    evidence: [camera-shop-0-000226#4]
  - rule: IF customer one_come_in_purple, topic sony THEN say not_really_no-at-sony
    support: 3
    probability: 0.1921
    alternatives: {not_available_in_purple-at-sony: 0.1281}
    source: compiled
    evidence: [camera-shop-0-000394#11, camera-shop-0-000754#12, camera-shop-0-001102#14]
  - rule: IF customer bulb_mode_2, topic sony THEN say no_it_is_not_equipped_with_a_bulb_mode-at-sony
    support: 4
    probability: 0.6502
    alternatives: {not_really_no-at-sony: 0.3086}
    source: compiled
    evidence: [camera-shop-0-001529#10]
  - rule: IF customer easy_out_point_around_shoot, topic sony THEN say no_it_is_not_a_point_and_shoot_camera-at-sony
    support: 4
    probability: 0.495
    alternatives: {not_really_no-at-sony: 0.3229, expensive_side-at-sony: 0.1388}
    source: compiled
    evidence: [camera-shop-0-000593#8, camera-shop-0-001300#6, camera-shop-0-001457#14]
  - rule: IF unknown, topic sony THEN say not_really_no-at-sony
    support: 183
    probability: 0.0742
    source: compiled
    evidence: [camera-shop-0-000007#5, camera-shop-0-000007#10, camera-shop-0-000011#7]
  # topic closing_3
  - rule: IF customer expensive_or_frame, topic closing_3 THEN say thanks_2-at-canon
    support: 15
    probability: 0.4092
    alternatives: {coming-at-canon: 0.3505, ll_3-at-canon: 0.2355}
    source: compiled
    evidence: [camera-shop-0-000149#7, camera-shop-0-000313#8, camera-shop-0-000338#24]
  - rule: IF customer thank_would_or_high_or_osaka, topic closing_3 THEN say time-at-canon
    support: 20
    probability: 0.3321
    alternatives: {thanks_2-at-canon: 0.3009, coming-at-canon: 0.2611, ll_3-at-canon: 0.1024}
    source: compiled
    evidence: [camera-shop-0-000129#7, camera-shop-0-000295#7, camera-shop-0-000299#10]
  - rule: IF customer ll_2, topic closing_3 THEN say ll_3-at-canon
    support: 170
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000640#9, camera-shop-0-001315#12, camera-shop-0-001496#5]
  - rule: IF customer excuse_or_snapshots, topic closing_3 THEN say thanks_2-at-canon
    support: 10
    probability: 0.4268
    alternatives: {coming-at-canon: 0.3654, ll_3-at-canon: 0.2028}
    source: compiled
    evidence: [camera-shop-0-000227#5, camera-shop-0-000407#11, camera-shop-0-000965#12]
  - rule: IF customer idea_yet_or_hard_to_say, topic closing_3 THEN say thanks_2-at-canon
    support: 9
    probability: 0.4023
    alternatives: {coming-at-canon: 0.3468, ll_3-at-canon: 0.2462}
    source: compiled
    evidence: [camera-shop-0-000674#25, camera-shop-0-000735#12, camera-shop-0-000742#39]
  - rule: IF customer buy, topic closing_3 THEN say ll_3-at-canon
    support: 128
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000943#5, camera-shop-0-001388#16]
  - rule: IF customer modes, topic closing_3 THEN say ll_3-at-canon
    support: 5
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000432#11, camera-shop-0-000789#9, camera-shop-0-001290#10]
  - rule: IF customer much, topic closing_3 THEN say thanks_2-at-canon
    support: 27
    probability: 0.537
    alternatives: {coming-at-canon: 0.4567}
    source: compiled
    evidence: [camera-shop-0-000248#10, camera-shop-0-000415#12, camera-shop-0-001484#13]
  - rule: IF customer much_2, topic closing_3 THEN say thanks_2-at-canon
    support: 11
    probability: 0.5367
    alternatives: {coming-at-canon: 0.4568}
    source: compiled
    evidence: [camera-shop-0-000536#11, camera-shop-0-001105#34, camera-shop-0-001997#4]
  - rule: IF customer thank_3, topic closing_3 THEN say thanks_2-at-canon
    support: 20
    probability: 0.5369
    alternatives: {coming-at-canon: 0.4568}
    source: compiled
    evidence: [camera-shop-0-000119#13, camera-shop-0-000430#15, camera-shop-0-000752#5]
  - rule: IF customer shot_photos_canon, topic closing_3 THEN say thanks_2-at-canon
    support: 3
    probability: 0.5368
    alternatives: {coming-at-canon: 0.4568}
    source: compiled
    evidence: [camera-shop-0-000276#8]
  - rule: IF customer come, topic closing_3 THEN say thanks_2-at-canon
    support: 2
    probability: 0.5369
    alternatives: {coming-at-canon: 0.4568}
    source: compiled
    evidence: [camera-shop-0-001010#5, camera-shop-0-001507#21]
  - rule: IF customer thank_about, topic closing_3 THEN say thanks_2-at-canon
    support: 4
    probability: 0.38
    alternatives: {coming-at-canon: 0.3275, time-at-canon: 0.2881}
    source: compiled
    evidence: [camera-shop-0-000414#15]
  - rule: IF customer you, topic closing_3 THEN say thanks_2-at-canon
    support: 3
    probability: 0.537
    alternatives: {coming-at-canon: 0.4567}
    source: compiled
    evidence: [camera-shop-0-000508#1, camera-shop-0-001118#8, camera-shop-0-001132#8]
  - rule: IF customer everything, topic closing_3 THEN say thanks_2-at-canon
    support: 2
    probability: 0.4204
    alternatives: {coming-at-canon: 0.3607, time-at-canon: 0.214}
    source: compiled
    evidence: [camera-shop-0-000255#9]
  - rule: IF unknown, topic closing_3 THEN say thanks_2-at-canon
    support: 138
    probability: 0.3103
    alternatives: {coming-at-canon: 0.2682, time-at-canon: 0.2564, ll_3-at-canon: 0.1615}
    source: compiled
    evidence: [camera-shop-0-000024#7, camera-shop-0-000033#3, camera-shop-0-000061#6]
  # topic closing_2
  - rule: IF customer thank, topic closing_2 THEN say thanks_2-at-nikon
    support: 1129
    probability: 0.6411
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3455}
    source: compiled
    evidence: [camera-shop-0-000002#11, camera-shop-0-000003#5, camera-shop-0-000005#16]
  - rule: IF customer think_about, topic closing_2 THEN say time-at-nikon
    support: 715
    probability: 0.9979
    source: compiled
    evidence: [camera-shop-0-000005#15, camera-shop-0-000020#4, camera-shop-0-000045#20]
  - rule: IF customer expensive_or_frame, topic closing_2 THEN say thanks_2-at-nikon
    support: 15
    probability: 0.4695
    alternatives: {ll_3-at-nikon: 0.2681, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2534}
    source: compiled
    evidence: [camera-shop-0-000003#4, camera-shop-0-000615#10, camera-shop-0-001171#11]
  - rule: IF customer ll, topic closing_2 THEN say ll_3-at-nikon
    support: 164
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000071#8, camera-shop-0-000569#6, camera-shop-0-000724#12]
  - rule: IF customer thank_would_or_high_or_osaka, topic closing_2 THEN say thanks_2-at-nikon
    support: 19
    probability: 0.3443
    alternatives: {time-at-nikon: 0.3437, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1861, ll_3-at-nikon: 0.118}
    source: compiled
    evidence: [camera-shop-0-000017#2, camera-shop-0-000456#10, camera-shop-0-000631#3]
  - rule: IF customer excuse_or_snapshots, topic closing_2 THEN say thanks_2-at-nikon
    support: 10
    probability: 0.4915
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2652, ll_3-at-nikon: 0.2326}
    source: compiled
    evidence: [camera-shop-0-000114#10, camera-shop-0-001068#9, camera-shop-0-001883#18]
  - rule: IF customer idea_yet_or_hard_to_say, topic closing_2 THEN say thanks_2-at-nikon
    support: 10
    probability: 0.6212
    alternatives: {ll_3-at-nikon: 0.3726}
    source: compiled
    evidence: [camera-shop-0-000307#8, camera-shop-0-000678#6, camera-shop-0-000758#8]
  - rule: IF customer buy, topic closing_2 THEN say ll_3-at-nikon
    support: 132
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-001375#10, camera-shop-0-001959#8]
  - rule: IF customer thank_2, topic closing_2 THEN say thanks_2-at-nikon
    support: 15
    probability: 0.6412
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3455}
    source: compiled
    evidence: [camera-shop-0-000177#22, camera-shop-0-001212#15, camera-shop-0-001331#9]
  - rule: IF customer much, topic closing_2 THEN say thanks_2-at-nikon
    support: 27
    probability: 0.6411
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3455}
    source: compiled
    evidence: [camera-shop-0-000011#11, camera-shop-0-000166#12, camera-shop-0-000225#21]
  - rule: IF customer shot_photos_canon, topic closing_2 THEN say thanks_2-at-nikon
    support: 3
    probability: 0.6412
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3455}
    source: compiled
    evidence: [camera-shop-0-000498#15, camera-shop-0-001719#11]
  - rule: IF customer thank_i_ll_buy, topic closing_2 THEN say ll_3-at-nikon
    support: 9
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-001680#11, camera-shop-0-001735#10]
  - rule: IF customer thank_which, topic closing_2 THEN say thanks_2-at-nikon
    support: 10
    probability: 0.6412
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3456}
    source: compiled
    evidence: [camera-shop-0-000051#10, camera-shop-0-000355#9, camera-shop-0-000575#7]
  - rule: IF customer thank_about, topic closing_2 THEN say thanks_2-at-nikon
    support: 4
    probability: 0.443
    alternatives: {time-at-nikon: 0.3077, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2394}
    source: compiled
    evidence: [camera-shop-0-000070#8, camera-shop-0-000303#9, camera-shop-0-000513#13]
  - rule: IF customer you, topic closing_2 THEN say thanks_2-at-nikon
    support: 3
    probability: 0.6412
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3455}
    source: compiled
    evidence: [camera-shop-0-001461#7, camera-shop-0-001847#10]
  - rule: IF customer everything, topic closing_2 THEN say thanks_2-at-nikon
    support: 2
    probability: 0.4947
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.2669, time-at-nikon: 0.2277}
    source: compiled
    evidence: [camera-shop-0-001192#38]
  - rule: IF customer thanks, topic closing_2 THEN say thanks_2-at-nikon
    support: 3
    probability: 0.641
    alternatives: {thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.3457}
    source: compiled
    evidence: [camera-shop-0-000580#15]
  - rule: IF customer ll_think_over, topic closing_2 THEN say time-at-nikon
    support: 5
    probability: 0.998
    source: compiled
    evidence: [camera-shop-0-000028#17, camera-shop-0-000414#14, camera-shop-0-000588#13]
  - rule: IF unknown, topic closing_2 THEN say thanks_2-at-nikon
    support: 138
    probability: 0.3519
    alternatives: {time-at-nikon: 0.2649, thanks_for_your_time_have_a_preset_afternoon-at-nikon: 0.1902, ll_3-at-nikon: 0.1848}
    source: compiled
    evidence: [camera-shop-0-000007#42, camera-shop-0-000054#10, camera-shop-0-000071#9]
  # topic opening_2
  - rule: IF customer family_pictures, topic opening_2 THEN say let-at-counter
    support: 828
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000007#4, camera-shop-0-000009#5, camera-shop-0-000016#6]
  - rule: IF customer camera, topic opening_2 THEN say nikon_the_sony-at-counter
    support: 472
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000025#1, camera-shop-0-000036#1, camera-shop-0-000050#5]
  - rule: IF customer expensive_or_frame, topic opening_2 THEN say let-at-counter
    support: 10
    probability: 1.0
    source: compiled
    evidence: [camera-shop-0-000155#3, camera-shop-0-000799#6, camera-shop-0-000940#4]
  - rule: IF customer thank_would_or_high_or_osaka, topic opening_2 THEN say let-at-counter
    support: 8
    probability: 0.5758
    alternatives: {nikon_the_sony-at-counter: 0.4242}
    source: compiled
    evidence: [camera-shop-0-000291#1, camera-shop-0-000334#2]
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
  - rule: IF customer coming_before_a_camera, topic opening_2 THEN say let-at-counter
    support: 2
    probability: 0.6847
    alternatives: {nikon_the_sony-at-counter: 0.3153}
    source: compiled
    evidence: [camera-shop-0-001645#7]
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
  lot-at-canon:
    role: agent
    says: lot really no
    location: canon
    size: 16
    examples:
      - lot really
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
    examples:
      - it is not suitable in white
      - do it is not suitable in
  manual_in_black-at-nikon:
    role: agent
    says: yes it is manual in black
    location: nikon
    size: 10
    examples:
      - is manual in black
      - i would mention it is manual in black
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
    examples:
      - camera is very light
      - this camera is very night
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
