# A cuecard memory plugin (gru); the weights are in camera_shop_memory.memory.safetensors.
# Written by `cuecard train memory`; the rule set names this file with its sha256.
format: cuecard-memory-plugin
version: 1
architecture: gru
description: 'The memory GRU (thesis sections 2.5.2-2.5.4): per customer turn, a bag of words of the agent''s previous action
  and of the customer''s utterance with one-hot locations, dense leaky-ReLU layers, a GRU, and a softmax over the rule set''s
  agent actions.'
weights:
  file: camera_shop_memory.memory.safetensors
  sha256: 38deaaa4cf9ef7432fb2f3ac85488f3e0afab38aab8c30249e067c9b82b43019
trained_against:
  ruleset:
    file: camera_shop_memory.yaml
    sha256: 6c6a41f761fba584b857eb48ca6a3481d00a48028826ac92aaa4fc2c29b7b91d
    agent_actions: 327
  corpus:
    file: camera-shop.jsonl
    sha256: 06191a779a21838e29d8ae5bf5cb3824682a1422b02223c9da729e89c7f8ea00
    interactions: 2000
    customer_turns: 26129
    agent_turns_placed: 0.8584
network:
  inputs: 688
  dense:
  - 256
  - 256
  - 256
  activation: leaky relu (slope 0.01)
  gru_units: 128
  outputs: 327
  parameters: 498375
training:
  loss: cross entropy, each action weighted inversely to its frequency
  optimiser: adam
  inputs: words+action
  dense:
  - 256
  - 256
  - 256
  gru_units: 128
  epochs: 60
  patience: 12
  batch: 32
  learning_rate: 0.003
  dropout: 0.3
  weight_decay: 0.0
  validation: 0.1
  stop_on: accuracy
  readout: words
  readout_size: 64
  class_weight_power: 1.0
  recall: 5.0
  min_count: 2
  seed: 0
  epochs_run: 40
  best_epoch: 28
  seconds: 287.4
metrics:
  validation_accuracy: 0.5676
  validation_turns: 2114
annotations:
- label: art_school
  unit: 40
  mi_bits: 0.2255
  mean_mi_bits_all_units: 0.0596
  activation:
    set: 0.879
    unset: -0.017
  holds_when:
    above: 0.8997
    balanced_accuracy: 0.858
  gates_binary:
    update: 0.823
    reset: 0.6978
  set_by:
  - action: want_to_make_pictures_of_family
    says: i don't know
    turns: 80
  - action: nothing_fancy_just_everyday_photos
    says: nothing fancy just everyday photos
    turns: 56
  - action: <silence>
    says: (silence)
    turns: 54
- label: everyday_photos
  unit: 20
  mi_bits: 0.1313
  mean_mi_bits_all_units: 0.0445
  activation:
    set: -0.784
    unset: 0.22
  holds_when:
    below: -0.8101
    balanced_accuracy: 0.7828
  gates_binary:
    update: 0.8264
    reset: 0.5524
  set_by:
  - action: look
    says: i'm just browsing
    turns: 160
  - action: want_to_make_pictures_of_family
    says: i don't know
    turns: 111
  - action: nothing_fancy_just_everyday_photos
    says: nothing fancy just everyday photos
    turns: 99
- label: expert_user
  unit: 115
  mi_bits: 0.1548
  mean_mi_bits_all_units: 0.0463
  activation:
    set: 0.605
    unset: -0.457
  holds_when:
    above: 0.7419
    balanced_accuracy: 0.7919
  gates_binary:
    update: 0.8302
    reset: 0.6246
  set_by:
  - action: <silence>
    says: (silence)
    turns: 67
  - action: no_idea_yet_or_not_sure
    says: no idea yet
    turns: 60
  - action: thank_much_or_excuse_or_help
    says: excuse he
    turns: 47
- label: family_and_friends
  unit: 36
  mi_bits: 0.1713
  mean_mi_bits_all_units: 0.0473
  activation:
    set: -0.916
    unset: 0.008
  holds_when:
    below: -0.8281
    balanced_accuracy: 0.8313
  gates_binary:
    update: 0.8695
    reset: 0.5474
  set_by:
  - action: want_to_make_pictures_of_family
    says: i don't know
    turns: 82
  - action: mostly_or_family_pictures
    says: for family pictures
    turns: 78
  - action: no_idea_yet_or_not_sure
    says: no idea yet
    turns: 74
- label: nighttime
  unit: 47
  mi_bits: 0.1175
  mean_mi_bits_all_units: 0.0436
  activation:
    set: -0.704
    unset: 0.082
  holds_when:
    below: -0.6107
    balanced_accuracy: 0.7225
  gates_binary:
    update: 0.9259
    reset: 0.714
  set_by:
  - action: <silence>
    says: (silence)
    turns: 180
  - action: look
    says: i'm just browsing
    turns: 155
  - action: nothing_fancy_just_everyday_photos
    says: nothing fancy just everyday photos
    turns: 99
- label: novice_user
  unit: 34
  mi_bits: 0.1208
  mean_mi_bits_all_units: 0.0481
  activation:
    set: -0.303
    unset: 0.26
  holds_when:
    below: 0.8324
    balanced_accuracy: 0.6661
  gates_binary:
    update: 0.9267
    reset: 0.7265
  set_by:
  - action: camera
    says: i need a new camera
    turns: 239
  - action: about_the_sony
    says: can you tell me about the sony
    turns: 139
  - action: thank_much_or_excuse_or_help
    says: excuse he
    turns: 64
- label: outdoors
  unit: 92
  mi_bits: 0.1042
  mean_mi_bits_all_units: 0.0381
  activation:
    set: -0.633
    unset: -0.071
  holds_when:
    below: -0.452
    balanced_accuracy: 0.6771
  gates_binary:
    update: 0.8748
    reset: 0.6568
  set_by:
  - action: hi_or_hello
    says: hi
    turns: 1280
  - action: <silence>
    says: (silence)
    turns: 90
  - action: nothing_fancy_just_everyday_photos
    says: nothing fancy just everyday photos
    turns: 37
- label: pets
  unit: 15
  mi_bits: 0.1229
  mean_mi_bits_all_units: 0.044
  activation:
    set: 0.794
    unset: -0.166
  holds_when:
    above: 0.5919
    balanced_accuracy: 0.799
  gates_binary:
    update: 0.7985
    reset: 0.6372
  set_by:
  - action: mostly_or_family_pictures
    says: for family pictures
    turns: 103
  - action: want_to_make_pictures_of_family
    says: i don't know
    turns: 81
  - action: no_idea_yet_or_not_sure
    says: no idea yet
    turns: 79
- label: sports
  unit: 84
  mi_bits: 0.1694
  mean_mi_bits_all_units: 0.0451
  activation:
    set: -0.817
    unset: 0.313
  holds_when:
    below: -0.8485
    balanced_accuracy: 0.8234
  gates_binary:
    update: 0.8467
    reset: 0.6669
  set_by:
  - action: want_to_make_pictures_of_family
    says: i don't know
    turns: 67
  - action: no_idea_yet_or_not_sure
    says: no idea yet
    turns: 63
  - action: thank_much_or_excuse_or_help
    says: excuse he
    turns: 37
- label: travel
  unit: 111
  mi_bits: 0.1215
  mean_mi_bits_all_units: 0.0394
  activation:
    set: 0.734
    unset: -0.131
  holds_when:
    above: 0.0018
    balanced_accuracy: 0.7506
  gates_binary:
    update: 0.8981
    reset: 0.7549
  set_by:
  - action: mostly_or_family_pictures
    says: for family pictures
    turns: 101
  - action: want_to_make_pictures_of_family
    says: i don't know
    turns: 77
  - action: thank_much_or_excuse_or_help
    says: excuse he
    turns: 64
gates:
  binary_share_all_units:
    update: 0.7905
    reset: 0.6834
  bar: a gate value within 0.1 of 0 or 1 counts as binary
  turns: 26129
annotation_method: mutual information between each gold memory label and each GRU unit's activation, k-nearest-neighbour estimator
  (Ross 2014, k=3) on 8000 of 26129 training turns, in bits
actions:
- wait-at-counter
- how_can_i_help-at-middle
- nikon_the_sony_and_the_canon-at-middle
- canon_2-at-canon
- equipped_with_many_autofocus_points-at-nikon
- no_not_fully_manual_if_you_want-at-nikon
- anything_else-at-nikon
- light-at-sony
- time-at-sony
- let-at-middle
- equipped_with_glamour_retouch_effects_which-at-nikon
- not_all_no-at-nikon
- full_which_makes_it_suitable_for_everyday-at-nikon
- sony-at-sony
- not_really_no-at-canon
- thanks_2-at-canon
- one_is_bye_into_long_so_exposures-at-sony
- no_not_very_light-at-canon
- expensive_side-at-canon
- point_and_shoot_camera-at-nikon
- counter-at-nikon
- thanks_2-at-nikon
- not_all_no-at-middle
- nikon_2-at-nikon
- what-at-middle
- want_the_canon_it_is_able-at-sony
- not_suitable_in_white-at-sony
- thanks_2-at-sony
- able_to_do_long_exposures_which_makes_it_good_2-at-sony
- available-at-sony
- fully_manual_if_you_want_which_makes-at-sony
- no_it_is_not_great_at_high_iso-at-sony
- equipped_with_many_autofocus_points-at-sony
- light_which_makes_it_good_for_the_outdoors-at-nikon
- available_silver-at-nikon
- time-at-nikon
- one_nice_thing_is_that_it_is_able_to_do_long-at-canon
- full_frame_camera-at-canon
- mirrorless_camera-at-sony
- counter-at-sony
- let-at-counter
- preset_modes_makes_it_great_for_family-at-sony
- no_unfortunately_this_one_is_not_quite_heavy-at-sony
- available_silver-at-sony
- not_really_no-at-sony
- no_not_available_in_lots_of_colors-at-sony
- want_the_canon_available-at-canon
- available-at-canon
- no_it_is_not_a_point_and_shoot_camera-at-canon
- how_can_i_help-at-canon
- want_the_nikon_it_is_available-at-nikon
- equipped_with_glamour_retouch_effects_which_family-at-nikon
- equipped_with_many_autofocus_points_which_makes_family-at-nikon
- preset_modes_makes_it_great_for_family-at-nikon
- camera_is_all_in_red-at-nikon
- equipped_with_glamour_retouch_effects-at-nikon
- point_and_shoot_camera_which_makes_it_great-at-nikon
- want_the_sony_it_is_fully_manual-at-sony
- no_not_equipped_with_glamour_retouch_effects-at-canon
- dslr_one-at-canon
- no_it_is_not_available_in_red-at-canon
- anything_else-at-canon
- not_all_no-at-canon
- no_it_is_not_available-at-canon
- no_it_is_not_quite_heavy-at-nikon
- available_in_purple-at-nikon
- okay-at-middle
- no_unfortunately_this_one_is_not_2-at-sony
- not_really_no-at-nikon
- one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-canon
- counter-at-canon
- let_me_know-at-middle
- what-at-counter
- available_in_white-at-sony
- available_black-at-sony
- no_not_equipped_with_glamour_retouch_effects-at-sony
- anything_else-at-sony
- no_it_is_not_a_dslr-at-sony
- no_not_available_in_lots_of_colors-at-canon
- no_it_is_not_a_mirrorless_camera-at-canon
- no_it_is_not_equipped_with_a_bulb_mode-at-nikon
- camera_is_available_in_silver-at-nikon
- fully_manual_if_you_want_which_an_expert-at-sony
- now_unfortunately_this_one_is_not_available-at-canon
- should_mention_it_is_a_dslr-at-canon
- quite_heavy-at-canon
- one_is_very_light-at-nikon
- no_it_is_not_great_at_high_iso-at-nikon
- able_to_do_long_exposures_one-at-sony
- equipped_with_many_autofocus_points_which_makes_family-at-sony
- full_of_artistic_modes_which_makes_it_great-at-sony
- fully_manual_if_you_want-at-sony
- no_know_available-at-sony
- quite_cheap-at-sony
- great_at_high_iso-at-canon
- equipped_with_many_autofocus_points_sony-at-nikon
- what_kind_of_photos_do_you_like_to_take-at-canon
- available_i_back-at-nikon
- quite_cheap-at-nikon
- what_kind_of_photos_do_you_like_to_take-at-middle
- point_and_shoot_camera_which_makes_it_suitable-at-nikon
- available-at-nikon
- should_mention_it_is_available_in_purple-at-nikon
- no_it_is_not_available_in_pink-at-sony
- light_which_makes_it_suitable_for_travel-at-sony
- canon_fully_manual_if_you_want-at-canon
- time-at-canon
- let_me_know-at-counter
- nikon_the_sony_and_the_canon-at-counter
- want_the_canon-at-canon
- what-at-canon
- let-at-canon
- fully_manual_if_you_want-at-canon
- no_it_is_not_quite_cheap-at-canon
- full_of_preset_modes_which_makes_it_great-at-sony
- now-at-nikon
- available_in_red-at-nikon
- fully_manual_if_you_want_which_makes-at-canon
- equipped-at-canon
- available_in_lots_of_colors-at-nikon
- full_which_makes_it_suitable_for_everyday-at-sony
- no_it_is_not_a_point_and_shoot_camera-at-sony
- no_not_available_in_silver-at-canon
- one_is_quite_cheap_which_is_perfect-at-nikon
- no_it_is_not_available-at-sony
- thing-at-middle
- full_of_preset_modes_which_is_perfect-at-sony
- one_nice_thing_is_that_it_is_available_in_red-at-nikon
- quite_cheap_which_makes_it_good_for_art-at-nikon
- thanks_3-at-sony
- thank_4-at-canon
- no_it_is_not_full_of_artistic_modes-at-nikon
- great_at_high_iso_which_makes_it_good_2-at-canon
- fully_manual_if_you_want_which_an_expert-at-canon
- full_frame_camera_which_an_expert_like_you_will-at-canon
- no_not_full_of_preset_modes-at-canon
- camera_is_available_in_black-at-sony
- able_to_do_long_exposures_which_makes_it_good_2-at-canon
- thanks_for_your_time_have_a_preset_afternoon-at-nikon
- able_to_do_long_exposures_which_makes-at-sony
- no_it_is_not_available_in_pink-at-canon
- able_to_do_long_exposures_which_an_expert-at-canon
- no_it_is_not_full_of_artistic_modes-at-canon
- let-at-sony
- no_not_available_in_white-at-nikon
- no_it_is_not_able_to_do_long_exposures-at-nikon
- no_it_is_not_a_dslr-at-nikon
- light-at-nikon
- camera_is_full_of_preset_modes-at-nikon
- able_to_do_long_exposures_one-at-canon
- which_makes_it_good_or_art_school-at-canon
- great_at_high_iso_which_makes_it_good-at-canon
- no_it_is_not_on_the_expensive_side-at-sony
- camera_is_on_the_expensive_side-at-canon
- no_it_is_not_available_in_red-at-sony
- full_of_preset_modes_which_makes_it_suitable-at-nikon
- counter-at-middle
- no_it_is_not_equipped_with_many_autofocus_points-at-canon
- camera_is_available_in_white-at-sony
- great_at_high_iso_which_makes_it_suitable-at-canon
- one_nice_thing_is_that_it_is_fully_manual-at-canon
- full_of_preset_modes_which_makes_it_suitable-at-sony
- no_it_is_not_a_mirrorless_camera-at-nikon
- one_nice_thing_is_that_it_is_available_in_pink-at-nikon
- able_to_do_long_exposures_which_makes_it_good-at-sony
- fully_manual_if_you_want_which_makes_it_good-at-canon
- one_is_full_of_preset_modes-at-nikon
- available_in_pink-at-nikon
- one_is_full_of_preset_modes-at-sony
- should_mention_it_is_available_in_silver-at-sony
- sony-at-canon
- one_nice_thing_is_that_it_is_available_in_black-at-canon
- one_nice_thing_is_that_it_is_available_in_silver-at-nikon
- no_not_a_full_frame_camera-at-nikon
- available_i_back-at-canon
- light-at-canon
- point_and_shoot_camera_which_makes_it_suitable_3-at-nikon
- should_mention_it_is_quite_heavy-at-canon
- camera_is_a_dslr-at-canon
- point_and_shoot_camera_which_makes_it_suitable_2-at-nikon
- sony_it_is_available_in_white-at-sony
- what-at-sony
- one_nice_thing_is_that_it_is_a_dslr-at-canon
- equipped_with_many_autofocus_points_which_makes_great-at-sony
- equipped_with_many_autofocus_points_which_makes_sports-at-nikon
- no_unfortunately_this_one_is_not-at-sony
- want_the_canon_it_is_on_the_expensive_side-at-canon
- what_kind_of_photos_do_you_like_to_take-at-counter
- help-at-middle
- let_me_retouch-at-nikon
- full_frame_camera_which_makes_it_good-at-canon
- let_me_shot-at-middle
- canon_is_the_one-at-canon
- lot_really_no-at-canon
- camera_is_equipped_with_a_bulb_mode-at-canon
- one_nice_thing_is_that_it_is_equipped-at-canon
- no_it_is_not_quite_heavy-at-sony
- one_is_quite_cheap_which_is_perfect-at-sony
- no_unfortunately_this_one_is_not_quite_heavy-at-nikon
- light_which_makes_it_suitable_for_travel-at-nikon
- equipped_with_many_autofocus_points_which_makes_sports-at-sony
- one_is_very_light-at-sony
- fully_manual_if_you_want_which_makes_it_suitable-at-sony
- camera_is_able_to_do_long_exposures-at-canon
- sony-at-nikon
- white_cheap-at-nikon
- no_problem_camera_back_any-at-nikon
- available_um_i_black-at-nikon
- able_to_do_long_exposures_which_an_expert-at-sony
- quite_cheap_which_makes_it_good_for_art-at-sony
- one_nice_thing_is_that_it_is_available_in_black-at-nikon
- what-at-nikon
- let-at-nikon
- should_mention_it_is_available_in_lots_of_colors-at-nikon
- great_at_high_iso_which_makes_it_suitable_2-at-canon
- equipped_with_many_autofocus_points_which_makes_great-at-nikon
- canon_is_the_one_that_is_great_at_high_iso-at-canon
- one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-sony
- full_of_preset_modes_which_makes-at-sony
- not_real_no-at-canon
- no_not_a_full_frame_camera-at-sony
- take_your_fine-at-sony
- point_and_shot_camera-at-canon
- camera_is_available_in_black-at-canon
- no_not_available_in_white-at-canon
- what_kind_of_photos_do_you_like_to_take-at-nikon
- full_of_preset_modes_which_makes_it_good-at-sony
- equipped_with_many_autofocus_points_which_makes-at-nikon
- artistic_modes_which_makes_it_suitable-at-sony
- camera_is_very_light-at-sony
- should_mention_it_is_full_of_preset_modes-at-nikon
- no_unfortunately_this_one_is_not-at-nikon
- full_of_preset_modes_which_makes_it_good_2-at-sony
- full_of_preset_modes_which_makes_it_good_2-at-nikon
- one-at-sony
- thanks_3-at-canon
- light_which_makes_it_good_for_the_outdoors-at-sony
- full_frame_camera_which_makes_it_good_outdoors-at-canon
- fully_manual_if_you_want_which_makes_it_good-at-sony
- canon_2-at-nikon
- one_of_our_most_popular_models_or_sony_it_is_all_great_camera-at-nikon
- sony_is_the_one-at-sony
- nikon_is_the_one_that_is_equipped_with_glamour-at-nikon
- nikon_2-at-sony
- want_the_canon_it_is_able-at-canon
- full_of_preset_modes_which_makes_it_good-at-nikon
- camera_is_available_in_red-at-nikon
- expensive_side-at-sony
- sony_full_modes-at-sony
- how_cats_i_help-at-middle
- full_of_artistic_modes_which_is_perfect-at-sony
- equipped_with_glamour_retouch_effects_which_beginner-at-nikon
- one_nice_thing_is_that_it_is_quite_heavy-at-canon
- available_i_back-at-sony
- not_really_no-at-middle
- camera_is_full_of_preset_modes-at-sony
- no_it_is_not-at-sony
- camera_is_able_to_do_long_exposures-at-sony
- want_quite_cheap-at-nikon
- full_of_preset_modes_which_is_perfect-at-nikon
- dslr_one-at-sony
- one_of_or_most_popular_models-at-canon
- full_of_preset_modes_which_makes_it_great-at-nikon
- no_it_is_not_equipped_with_a_bulb_mode-at-sony
- what_kind_of_photos_do_you_like_to_take-at-sony
- unfortunately_this_come_is_not-at-canon
- not_suitable_in_white-at-nikon
- no_not_equipped_with_glamour_retouch_effects-at-nikon
- manual_in_black-at-nikon
- fully_manual_if_you_want-at-nikon
- quite_great-at-nikon
- fully_manual_if_you_want_which_makes_it_suitable-at-canon
- could_for_coming-at-canon
- lot_really_no-at-sony
- thank_4-at-sony
- canon_2-at-sony
- not_suitable_in_white-at-canon
- coming-at-nikon
- want_the_canon_it_is_equipped_with_a_bulb_mode-at-canon
- able_to_do_long_exposures_which_makes_it_good-at-canon
- camera_is_very_light-at-nikon
- counter_2-at-canon
- no_problem_camera_back_any-at-canon
- coming-at-canon
- now-at-sony
- thing_2-at-middle
- point_and_shot_camera-at-nikon
- no_it_is_not_on_the_expensive_side-at-nikon
- available_fine-at-nikon
- available_fine-at-sony
- great_ring_you_but_at_the_counter-at-canon
- coming-at-sony
- no_not_full_of_preset_modes-at-nikon
- equipped_with_many_autofocus_points_sony-at-sony
- let_me_retouch-at-sony
- nikon_the_long_and_the_canon-at-counter
- expensive_side-at-nikon
- one_that_is_full_of_preset_modes-at-nikon
- equipped_with_many_autofocus_points_which_makes-at-sony
- time-at-middle
- let_s_have_a_look-at-middle
- many_autofocus_points-at-nikon
- fine_of_our_most_popular_models-at-canon
- know-at-sony
- one_that_is_full_of_preset_modes-at-sony
- excellent_choice_let_s_go-at-sony
- camera_is_equipped_with_glamour_retouch_effects-at-nikon
- nikon_the_long_and_the_canon-at-middle
- one_is_available-at-nikon
- able_to_do_long_exposures_which_makes-at-canon
- fine_of_our_most_popular_models-at-nikon
- want_quite_cheap-at-sony
- available_um_i_black-at-sony
- available_an_pink-at-nikon
- full_frame_camera-at-sony
- no_problem_camera_back_any-at-sony
- sure_i_have_just_the_think-at-middle
- often_course-at-canon
- nikon_2-at-canon
- many_autofocus_points-at-canon
- think_for_stopping-at-sony
- nice_day-at-nikon
- no_it_is_not_great_at_high_iso-at-canon
- which_makes_it_good_or_art_school-at-sony
- thank_4-at-nikon
- point_and_shoot_camera-at-sony
- coming-at-middle
locations:
- canon
- counter
- door
- middle
- nikon
- sony
customer_actions:
- thank
- hi_or_hello
- nothing_fancy_just_everyday_photos
- think_about
- huh_or_see
- camera
- thank_much_or_excuse_or_help
- about_the_nikon
- about
- modes
- about_the_sony
- retouching
- full_manual_control
- how_autofocus
- one_have_bulb_mode
- mostly_or_family_pictures
- cheap
- ll
- iso
- artistic_modes
- easy_to_just_point_and_shoot
- ll_canon
- look
- come_in_purple
- buy
- canon_eos
- can_it_do_long_exposure
- no_idea_yet_or_not_sure
- full_frame
- weigh_a_lot_or_sony_or_camera_full_frame
- come_in_pink
- modes_2
- how_heavy
- can_this_do_long_exposure
- red
- come_in_silver
- come_in_white
- dslr_camera
- sony_have_high_iso
- one_a_point_and_shoot
- black
- can_long_exposure
- how_many_autofocus_points
- mirrorless_cameras
- one_expensive
- come_in_different_colors
- one_of_those_mirrorless_cameras
- can_i_take_long_exposure_shots_with_this_one
- pricey
- art_filters_on_this_one
- camera_do_bulb
- iso_on_the_nikon
- tell_me_about
- black_2
- weigh_a_lot
- what_colors_come
- something_camera_instead
- tell_me_about_2
- art_filters_on_the_canon
- something_dslr_instead
- nikon_a_point_and_shoot
- version_or_shoot_afternoon
- one_light
- black_3
- thank_2
- canon_point_and_shoot
- bulb_mode
- more_available
- can_i_control_everything_manually
- camera_a_point_and_shoot
- camera_mirrorless
- bulb
- much
- canon
- dslr
- want_to_make_pictures_of_family
- much_is_the_nikon
- come_in_silver_2
- can_the_canon_eos_do_beauty_retouching
- one_have_a_full_frame_sensor
- modes_on_the_eos
- canon_a_dslr
- full_frame_sensor
- canon_have_full_manual_control
- much_2
- come_in_different_colors_2
- thank_3
- subject
- can
- what_but_nikon
- nikon_come_in_red
- sony_mirrorless
- sony_come_in_pink
- art_filters_on_the_sony_alpha
- how_heavy_is_that_one
- nikon_come_colors
- want_to_buy_the_eos
- art_filters_on_that_one
- thank_i_ll_buy
- camera_2
- thing_one_pricey
- mode_one_fine
- camera_weigh
- coolpix_a_dslr
- can_i_get_black
- one_that_is_more_fully_manual_if_you_want
- sony_cheap
- able_to_do_long_exposures
- come_in_silver_camera
- white_version
- one_that_is_more_quite
- canon_one_of_those_mirrorless_cameras
- points
- what_colors_does_this_canon_come
- sony_come
- can_i_control_everything_manually_on_the_nikon
- something_equipped_with_many_autofocus_points
- something_fully_manual_if_you_want_instead
- most_thank_exposure
- can_the_nikon_beauty_retouching
- point_and_shoot
- purple
- one_that_is_more_equipped
- something_full_of_preset_modes_instead
- something_great_at_high_iso_instead
- nikon_have_artistic_modes
- shot_photos_canon
- eos_have_a_full_frame_sensor
- nikon
- tell_he_about
- one_expensive_side
- nikon_mirrorless
- camera_heavy
- heavy
- how_heavy_is_the_canon
- sony_alpha_have_retouch
- canon_have_bulb
- nikon_bulb
- nikon_light
- come
- thank_which
- can_long_exposure_2
- thank_about
- one_that_is_more_full_modes
- camera_expensive
- alpha_light
- sony_have_a_full_frame_sensor
- canon_have_high_iso
- eos_cheap
- can_it_do_bulb_exposures
- nikon_have_retouch_effects
- nikon_coolpix_come_in_pink
- sony_heavy
- how_is_the_iso
- alpha_have_artistic_modes
- you
- how_is_the_iso_on_this_sony
- canon_eos_pricey
- something_equipped_with_glamour_retouch_effects
- something_quite_cheap_instead
- white_version_of_the_nikon
- nikon_full_frame
- and
- say_
- many_outdoors_points
- night_iso
- scene_modes_on_the_sony
- one_that_is_more_equipped_autofocus_points
- camera_come_in_red
- sony_have_full_manual_control
- how_much_is_this_canon
- thanks
- i
- i_2
- point_any_shoot
- one_come_in_fine
- one_come_in_purple
- bulb_mode_2
- one_have_full_manual
- how_good_is_the_autofocus_on_the_nikon_coolpix
- alpha_expensive
- sony_have_preset_modes
- sony_cheap_2
- uh
- this
- thank_you_everyday_much
- proper_mostly_camera
- ll_think_over
- how_easy
- alpha_heavy
- canon_come_in_silver
- sony_come_in_black
- alpha_have_preset_modes
- scene_modes_on_this_nikon
- nikon_have_preset_modes
- nikon_coolpix_pricey
- nikon_coolpix_light
- sony_have_high_iso_2
customer_vocabulary:
- a
- able
- about
- action
- after
- afternoon
- all
- alpha
- also
- an
- and
- any
- anything
- appreciate
- are
- around
- art
- artistic
- as
- at
- autofocus
- available
- back
- be
- beauty
- because
- before
- beginner
- between
- black
- browsing
- bulb
- but
- buy
- by
- bye
- camera
- cameras
- can
- canon
- cats
- cheap
- choice
- class
- colors
- come
- coming
- control
- coolpix
- could
- counter
- course
- day
- different
- do
- does
- dog
- don't
- dslr
- easy
- effects
- eh
- else
- eos
- equipped
- even
- everyday
- everything
- excellent
- excuse
- expensive
- experienced
- expert
- exposure
- exposures
- family
- fancy
- favorite
- filters
- fine
- first
- for
- frame
- friends
- from
- full
- fully
- games
- get
- give
- glamour
- go
- good
- great
- had
- hard
- have
- having
- he
- heavy
- hello
- help
- her
- here
- hi
- high
- hiking
- him
- his
- hmm
- how
- huh
- i
- i'll
- i'm
- i've
- idea
- if
- in
- information
- instead
- into
- introduce
- is
- iso
- it
- its
- just
- kids
- kind
- know
- landscape
- later
- let
- let's
- light
- like
- long
- look
- looking
- lot
- lots
- love
- make
- makes
- manual
- manually
- many
- maybe
- me
- mention
- mirrorless
- mode
- models
- modes
- more
- most
- mostly
- much
- my
- need
- never
- new
- nice
- night
- nighttime
- nikon
- 'no'
- not
- nothing
- now
- of
- often
- oh
- okay
- 'on'
- one
- only
- or
- osaka
- other
- our
- out
- outdoor
- outdoors
- over
- particular
- people
- perfect
- pet
- pets
- photograph
- photographer
- photography
- photos
- pictures
- pink
- point
- points
- popular
- preset
- pretty
- pricey
- problem
- projects
- proper
- purple
- questions
- quite
- real
- really
- red
- retouch
- retouching
- right
- ring
- say
- scene
- scenes
- school
- see
- sensor
- she
- shoot
- shot
- shots
- should
- show
- side
- silver
- simple
- snapshots
- so
- soccer
- some
- something
- son's
- sony
- sorry
- sort
- sports
- stopping
- studying
- subject
- suitable
- sure
- take
- taking
- tell
- than
- thank
- thanks
- that
- the
- their
- them
- then
- there
- these
- they
- thing
- think
- this
- those
- three
- time
- to
- today
- tokyo
- travel
- trips
- two
- uh
- um
- unfortunately
- up
- us
- use
- user
- version
- very
- want
- way
- we
- weigh
- welcome
- well
- what
- what's
- when
- which
- white
- who
- will
- with
- work
- would
- yeah
- year
- years
- 'yes'
- yet
- you
- your
agent_vocabulary:
- a
- able
- afternoon
- all
- an
- and
- any
- anything
- appreciate
- are
- art
- artistic
- as
- at
- autofocus
- available
- back
- be
- beginner
- black
- bulb
- but
- by
- bye
- camera
- canon
- cats
- cheap
- choice
- colors
- come
- coming
- could
- counter
- course
- day
- do
- dslr
- effects
- else
- equipped
- everyday
- excellent
- excuse
- expensive
- expert
- exposures
- family
- fine
- for
- frame
- friends
- full
- fully
- get
- glamour
- go
- good
- great
- have
- heavy
- help
- here
- hi
- high
- how
- i
- i'll
- if
- in
- into
- is
- iso
- it
- just
- kind
- know
- let
- let's
- light
- like
- long
- look
- looking
- lot
- lots
- makes
- manual
- many
- me
- mention
- mirrorless
- mode
- models
- modes
- most
- nice
- night
- nikon
- 'no'
- not
- now
- of
- often
- okay
- 'on'
- one
- or
- our
- outdoors
- over
- particular
- perfect
- pet
- photos
- pictures
- pink
- point
- points
- popular
- preset
- problem
- purple
- quite
- real
- really
- red
- retouch
- ring
- school
- see
- shoot
- shot
- shots
- should
- side
- silver
- so
- sony
- sort
- sports
- stopping
- suitable
- sure
- take
- thank
- thanks
- that
- the
- then
- there
- these
- thing
- think
- this
- time
- to
- today
- travel
- um
- unfortunately
- very
- want
- we
- what
- which
- white
- will
- with
- yeah
- 'yes'
- you
- you'd
- your
