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
    max_examples: 20
    examples: typical
    max_alternatives: 3
    min_alternative: 0.1
    evidence: 3
  counts:
    interactions: 635
    turns: 3860
    customer_clusters: 223
    agent_clusters: 122
    customer_clustered: 0.9145
    agent_clustered: 0.9963
    topics: 5
    rules: 1129
matcher:
  threshold: 0.2
  keyword_weight: 0.5
  prune: 0.2
  word_threshold: 0.25
actions:
  hello:
    role: customer
    says: Hello
    size: 155
    examples:
      - Hello
  yes_i_don_t_really_want_to_go:
    role: customer
    says: Yes. I don't really want to go to London because my partner's brother is a bit of a show-off, but obviously I'll be going to the wedding.
    size: 111
    examples:
      - Yes. I don't really want to go to London because my partner's brother is a bit of a show-off, but obviously I'll be going to the wedding.
      - I don't really want to go to London because my partner's brother is a bit of a show-off, but obviously I'll be going to the wedding.
      - Hyatt. I don't really want to go to London because my partner's brother is a bit of a show-off, but obviously I'll be going to the wedding
      - Yes, please. I don't really want to go to London because my partner's brother is a bit of a show-off, but obviously I'll be going to the wedding.
      - Please try again. I don't really want to go to London because my partner's brother is a bit of a show-off, but obviously I'll be going to the wedding.
      - Thanks.... I don't really want to go to London because my partner's brother is a bit of a show-off but obviously I'll be going to the wedding. Thanks for your help.
      - Can you please try again? I don't really want to go to London because my partner's brother is a bit of a show-off, but obviously I'll be going to the wedding.
      - I don't really want to go to London because my partner's brother is a bit of a show-off, but obviously I'll be going to the wedding. So yes please book that for me
      - i don't really want to go to London because my partner's brother is a bit of a show-off, but obviously im be going to the wedding.
      - I don't want to go to London because my partner's brother is a bit of a show-off
      - I really don't want to go to London because my partner's brother is a bit of a show-off, but I'm obviously going to the wedding.
      - I dont really want to go to London. my partner's brother is a bit of a show-off, but I'll be going to the wedding.
      - Yes. There is this great travel blog that I rely on and that it has never let me down on my journeys. I don't really want to go to London because my partner's brother is a bit of a show-off, but obviously I'll be going to the wedding.
      - I really don't want to go to London. My partner's brother is such a show-off! But obviously I'll be going to the wedding.
  there_is_this_great_travel_blog:
    role: customer
    says: There is this great travel blog that I rely on and it has never let me down on my journeys.
    size: 84
    examples:
      - There is this great travel blog that I rely on and it has never let me down on my journeys.
      - There's this great travel blog that I rely on and that it has never let me down on my journeys.
      - I use a great travel blog that I rely on and it has never let me down on my journeys
      - Yes please. There is this great travel blog that I rely on. It has never let me down on my journeys.
      - There's this great travel blog that I rely on and that its never let me down on my journeys
      - That's this great travel blog that I rely on and that its never let me down on my journeys.
      - Yes. There's this great travel blog that I rely on and that its never let me down on my journeys.
      - There is this great travel blog that I rely on and that its never let my down on my journeys.
      - There is this great travel blog that I rely on and that its never let you down on my journeys.
      - I have this great travel blog I rely on. It has never let me down on my journeys.
      - There's this great travel blog that I rely on. It has never let me down.
  well_now_i_just_got_a_text:
    role: customer
    says: Well now I just got a text from my partner saying his brother invited us to his wedding in London on the 30th and he booked a flight! I guess we will have to change the reservation to the 12th-21st of the following month.
    size: 55
    examples:
      - Well now I just got a text from my partner saying his brother invited us to his wedding in London on the 30th and he booked a flight! I guess we will have to change the reservation to the 12th-21st of the following month.
  yes_please:
    role: customer
    says: Yes please.
    size: 47
    examples:
      - Yes, please.
  'no':
    role: customer
    says: 'no'
    size: 44
    examples:
      - 'No'
      - oh no
  thank:
    role: customer
    says: Thank you
    size: 43
    examples:
      - Thank you!
  what_about_the_old_town_inn:
    role: customer
    says: What about the Old Town Inn in the East part of town
    size: 41
    examples:
      - What about the Old Town Inn in the East part of town
      - What about the Old Town Inn in the East?
      - What about the Old Town Inn in the Center?
      - Old Town Inn in the Center part of town
      - rating of the Old Town Inn in the Center part of town?
  oh_i_remebered_a_friend_stayed:
    role: customer
    says: Oh I remebered a friend stayed at the Old Town Inn before, how is the rating for that?
    size: 38
    examples:
      - Oh I remebered a friend stayed at the Old Town Inn before, how is the rating for that?
  what_is_the_rating_of_the_shadyside_inn:
    role: customer
    says: What is the rating of the Shadyside Inn in the West part of town?
    size: 37
    examples:
      - What is the rating of the Shadyside Inn in the West part of town?
      - Shadyside Inn in the West part of town
      - What is the rating of Old Town Inn in the West part of town?
      - what's the rating of the Old Town Inn in the West part of town
      - Is there a Shadyside Inn in the West part of town?
      - Old Town Inn in the West part of town
      - Is there a Shadyside Inn in the West part of town and what is its rating?
  i_read_in_a_blog_the_west:
    role: customer
    says: I read in a blog the West of town is trendy. Is there a Hyatt Hotel there?
    size: 36
    examples:
      - I read in a blog the West of town is trendy. Is there a Hyatt Hotel there?
      - I read in a blog the west is the most trendy. Is there a Hilton there?
      - I read in a blog the West of town is very trendy. can you check to see if there is Shadyside Inn there?
  no_omg_i_just_got_a_text:
    role: customer
    says: No, omg I just got a text. The wedding in London has been moved. I need to change my reservation to June 11th through the 16th.
    size: 34
    examples:
      - No, omg I just got a text. The wedding in London has been moved. I need to change my reservation to June 11th through the 16th.
      - No, omg I just got a text. The wedding in London has been moved. I need to change my reservation to June 12th through the 22nd.
      - omg I just got a text. The wedding in London has been moved. I need to change my reservation to June 2nd through the 20th.
  mark:
    role: customer
    says: Mark
    size: 32
    examples:
      - Mark
  hi:
    role: customer
    says: Hi
    size: 32
    examples:
      - Hi
  hi_i_need_to_make_a_reservation:
    role: customer
    says: Hi I need to make a reservation at Shadyside Inn.
    size: 32
    examples:
      - Hi, I need to make a reservation at Shadyside Inn
      - Hi. I need to make a reservation at the Hyatt.
      - Hi, I need to make a reservation at the Hilton
      - I need to make a reservation at the Shadyside Inn.
      - Hello, I'm Alexis. I need to make a reservation at Shadyside Inn
      - I need to make a reservation at the Hilton.
      - I need to make a reservation at Hyatt Hotel.
      - HI, I'm Ben. I need to make a reservation at Old Town Inn.
      - Hi, I want to make a reservation at the Hyatt.
  i_would_like_to_request_extra_towels_please:
    role: customer
    says: I would like to request extra towels please.
    size: 31
    examples:
      - I would like to request extra towels please.
      - I would like to have extra towels please.
      - Ok, well I was going to request extra towels
  i_want_to_reserve_a_room:
    role: customer
    says: I want to reserve a room at the Shadyside Inn from May 9th to 18th.
    size: 31
    examples:
      - I want to reserve a room at the Shadyside Inn from May 9th to 18th.
      - I want to reserve a room at the Shadyside Inn from May 9th to 18th. I want a balcony.
      - I want to reserve a room at the Shadyside Inn.
      - I want to reserve a room at the Shadyside Inn from May 9th-19th. My name is Angela
      - My name is Alexis. I want to reserve a room at the Old Town Inn from May 9th to 22nd.
      - I want to reserve a room at the Shadyside Inn from May 11th to 17th
      - want to reserve a room at the Old Town Inn from May 8th to 18th.
      - Hey, I want to reserve a room at the Shadyside Inn from May 11th to 26th.
      - My name is Alexis, I want to reserve a room at the Old Town Inn from May 9th-29th
      - I want to reserve a room at the Old Town Inn
      - I want to reserve a room
  what_about_the_one_in_the_east:
    role: customer
    says: What about the one in the East?
    size: 31
    examples:
      - What about the one in the East?
      - Thanks. What about the one in the East?
      - What about the one in the west
      - what about the one in the south?
      - Nice. What about the one in the center?
      - Sweet. What about the one in the south?
      - Yikes. How about the one in the east?
      - What about the one in the North? I heard it's very trendy.
      - What about the one in the center, i just read about it on a blog
  hyatt:
    role: customer
    says: Hyatt
    size: 31
    examples:
      - Hyatt
      - the hyatt
      - Hyatt hotel
  what_about_the_rating_of_the_hilton_hotel:
    role: customer
    says: What about the rating of the Hilton Hotel in the South part of town?
    size: 30
    examples:
      - What about the rating of the Hilton Hotel in the South part of town?
      - Hilton Hotel in the South part of town?
      - Rating of the Hyatt Hotel in the South part of town?
      - What is the rating of the Hilton Hotel near the South part of town?
      - I need to know the rating of the Hilton Hotel near the south part of town please.
      - what about the south part of town Old Town
  alexis:
    role: customer
    says: Alexis
    size: 29
    examples:
      - Alexis
      - I'm Alexis
  okay_thanks_for_your_help:
    role: customer
    says: Okay, thanks for your help.
    size: 29
    examples:
      - Okay, thanks for your help.
      - Thanks for your help
      - Thanks for your help goodbye!
      - no thanks for your help
      - Okay thanks for your help then. Good bye
      - Great that's all thanks for your help.
      - Thanks for your help, bye now!
  no_wait_i_remember_my_friend_stayed:
    role: customer
    says: No, wait. I remember my friend stayed at a Hilton in another town, but I read on a blog that Shadyside Inn is the most authentic. Let's look at that one.
    size: 29
    examples:
      - No, wait. I remember my friend stayed at a Hilton in another town, but I read on a blog that Shadyside Inn is the most authentic. Let's look at that one.
  ben:
    role: customer
    says: Ben
    size: 28
    examples:
      - Ben
  john:
    role: customer
    says: John
    size: 27
    examples:
      - John
      - yes John
      - John here
      - It is John.
  can_you_tell_me_the_rating:
    role: customer
    says: Can you tell me the rating of the Hilton Hotel in the north part of town?
    size: 27
    examples:
      - Can you tell me the rating of the Hilton Hotel in the north part of town?
      - Now Can you tell me the rating of the Hilton Hotel in the center part of town?
      - Can you tell me the rating of the Hyatt Hotel near the North part of town.
      - Hello? Can you tell me the rating of the Shadyside Inn in the North?
      - Can you tell me the Hilton Hotel in the West part of towns rating, please?
      - Yes, I have a friend staying at the Shadyside. Can you tell me the rating of the Shadyside Inn in the North part of town?
      - Hello? Can you tell me the rating of the Shadyside Inn?
      - Can you tell me the rating of Shadyside Inn in the center part of town?
      - Can you tell me the rating of Old Town Inn in the West?
  i_would_like_to_change_my_reservation:
    role: customer
    says: I would like to change my reservation to 9th-26th the following month.
    size: 26
    examples:
      - I would like to change my reservation to 9th-26th the following month.
      - I would like to change my reservation to 9th-30th the following month.
      - I would like to change my reservation to 10th-26th the following month.
      - I would like to change my reservation to 10th-29th the following month
      - I would like to change my reservation to 12th-22nd the following month.
      - I would like to change my reservation to 4th-22nd the following month
  ok_thanks_anyway:
    role: customer
    says: ok. Thanks anyway.
    size: 26
    examples:
      - Ok. Thanks anyway.
      - ok thanks anyways
      - ok, thanks anyway. Goodbye
      - thanks anyway
      - OK. Thanks anyway for your help. Goodbye
      - Ok, Thank you anyway.
  it_s_alright_i_read_on_a_blog:
    role: customer
    says: It's alright. I read on a blog that the Hilton Hotel is better. I'd like to stay there instead.
    size: 26
    examples:
      - It's alright. I read on a blog that the Hilton Hotel is better. I'd like to stay there instead.
  i_just_remembered_the_north_is_noisy:
    role: customer
    says: I just remembered the North is noisy. Is there one in the South?
    size: 25
    examples:
      - I just remembered the North is noisy. Is there one in the South?
      - I just remembered the Center is noisy. Is there a Shadyside Inn in the North?
  please_compare_the_rating_of_the_shadyside_inn:
    role: customer
    says: Please compare the rating of the Shadyside Inn to that of the Hyatt Hotel in the Center part of town
    size: 25
    examples:
      - Please compare the rating of the Shadyside Inn to that of the Hyatt Hotel in the Center part of town
      - compare the rating of the Old Town Inn to that of the Hyatt Hotel in the Center part of town
      - Compare the rating of the Shadyside Inn to that of the Hyatt Hotel in the West part of town.
      - compare the rating of the Shadyside Inn to that of the Hyatt Hotel in the East part of town.
      - I want to compare the rating of the Old Town Inn to that of the Hyatt Hotel in the Center part of town.
      - compare the rating of the Shadyside Inn to that of the Hilton Hotel in the West part of town
      - compare the rating of the Hilton Hotel to that of the Shadyside Inn in the Center part of town
      - Please compare the rating of the Hilton Hotel to that of the Shadyside Inn in the South part of town.
      - What is the rating of the Hyatt Hotel compared to that of the Old Town Inn in the Center part of town?
      - compare the rating of the Old Town Inn to that of the Hilton Hotel in the South part of town
      - compare the rating of the Hyatt Hotel to that of the Old Town Inn in the North part of town
      - Compare the rating of the Hyatt Hotel to that of the Old Town Inn in the East part of town.
      - kindly compare the rating of the Old Town Inn to that of the Shadyside Inn in the West part of town
      - can you compare the rating of the Old Town Inn to that of the Hilton Hotel in the East part of town?
  that_sounds_good:
    role: customer
    says: That sounds good.
    size: 25
    examples:
      - That sounds good!
      - sounds good
      - That sounds good to me!
      - Ok that sounds good, thank you
      - Alright, that sounds good. Thank you!
      - Yeah, sounds good.
  oh_okay_can_you_also_search:
    role: customer
    says: Oh okay can you also search for the Shadyside Inn on the west side?
    size: 25
    examples:
      - Oh okay can you also search for the Shadyside Inn on the west side?
  i_am_in_the_shadyside_inn:
    role: customer
    says: I am in the shadyside Inn
    size: 25
    examples:
      - I am in the shadyside Inn
  thanks:
    role: customer
    says: thanks
    size: 24
    examples:
      - Thanks
  i_would_love_to_have_a_balcony_please:
    role: customer
    says: I would love to have a balcony, please!
    size: 24
    examples:
      - I would love to have a balcony, please!
      - I would love to have two beds.
      - I would love a balcony
  angela:
    role: customer
    says: Angela
    size: 23
    examples:
      - Angela
      - It's Angela.
      - Angela here!
  ben_you_know_what_i_just_remembered:
    role: customer
    says: Ben. You know what I just remembered my friend recommended the hilton. Can I look there instead?
    size: 23
    examples:
      - Ben. You know what I just remembered my friend recommended the hilton. Can I look there instead?
      - Ben. You know what I just remembered my friend recommended the hyatt. Can I look there instead?
      - You know what, I just remembered my friend recommended the Hyatt. Can you look there?
      - you know what I just remembered my friend recommended the old town inn. can i make a reservation there instead
      - I just remembered my friend recommending the Hilton Hotel.
  hi_i_need_a_hotel_reservation:
    role: customer
    says: Hi. I need a hotel reservation.
    size: 23
    examples:
      - Hi. I need a hotel reservation.
      - Hi i need a hotel
      - Hi i need a reservation
      - I need a hotel reservation. Can you help?
      - Hi i need a hotel in the West part please
  what_is_the_rating_of_the_hyatt_hotel:
    role: customer
    says: What is the rating of the Hyatt Hotel in the East part of town?
    size: 22
    examples:
      - What is the rating of the Hyatt Hotel in the East part of town.
      - What is the rating of a Hyatt Hotel in the East part of town?
      - What is the rating of a Hilton Hotel in the East part of town?
      - what's the rating of the Hyatt Hotel in the North part of town.
      - What's the rating of the Hyatt Hotel in the Center part of town?
      - What about Hyatt Hotel in the East part of town
      - Rating of the Hyatt Hotel in the Center part of town?
      - What is the rating of a Hilton Hotel in the Center part of town?
  the_hilton_hotel:
    role: customer
    says: The Hilton Hotel.
    size: 22
    examples:
      - The Hilton Hotel
      - Hilton Hotel
      - The Hilton.
  my_partner_is_not_a_fan:
    role: customer
    says: My partner is not a fan of the franchise. Can you check the Hilton Hotel in the West?
    size: 22
    examples:
      - My partner is not a fan of the franchise. Can you check the Hilton Hotel in the West?
      - My partner is not a fan of the franchise. Can you check Old Town Inn in the West?
      - I just remember my partner is not a fan of the Hyatt franchise. She had a very bad experience there. Can you check the rating of the Hilton Hotel in the South part of town?
  no_thank_you_goodbye:
    role: customer
    says: No thank you. Goodbye.
    size: 20
    examples:
      - No, thank you. Goodbye.
      - thank you goodbye
      - Okay. Thank you! Goodbye!
      - Ok thank you, goodbye
      - Great, thank you. Goodbye.
  actually_my_friend_recommended_the_hyatt_book:
    role: customer
    says: Actually, my friend recommended the Hyatt, book that instead
    size: 20
    examples:
      - Actually, my friend recommended the Hyatt, book that instead
      - Actually my friend recommends the Hilton instead.
  hi_i_would_like_to_make_a_reservation:
    role: customer
    says: HI I would like to make a reservation at the Hilton
    size: 20
    examples:
      - HI I would like to make a reservation at the Hilton
      - Hi. I would like to make a reservation at Old Town Inn
      - I would like to make a reservation
      - I would like to make a reservation at Hilton Hotel
      - hi i'd like to make a reservation at the shadyside inn
      - Hello I would like to make a reservation please.
      - Hi! I would like to make a reservation at the Hyatt Hotel for May 2nd through the 24th please.
      - Hi, I would like to make a reservation for the Hilton hotel for May 10th to 30th
      - Hi, I'd like to make a reservation.
      - HI I would like to make a reservation for the Hyatt from the 11th to 27th
  that_s_too_bad_i_don_t_even:
    role: customer
    says: That's too bad. I don't even want to go to London for this wedding, my girlfriends brother is such a show off, but we have to be there. Well, let me talk to my girlfriend and I will contact you later about making new reservations. Thanks
    size: 20
    examples:
      - That's too bad. I don't even want to go to London for this wedding, my girlfriends brother is such a show off, but we have to be there. Well, let me talk to my girlfriend and I will contact you later about making new reservations. Thanks
      - That's too bad. I don't even want to go to London for this wedding, my boyfriends brother is such a show off, but we have to be there. Well, let me talk to my boyfriend and I will contact you later about making new reservations. Thanks
      - Yes please book it, I don't even want to go to London for this wedding, my girlfriends brother is such a show off, but we both have to be there. You know how that is. Well, let me talk to my girlfriend and I will contact you later about making new reservations. Thanks
      - Oh no! I don't even want to go to this wedding in London. My girlfriends brother is such a show off, but obviously we have to be there. Ok let me talk to my girlfriend and I will contact you later about the reservation. Thanks
  hi_what_is_the_rating_of_the_old:
    role: customer
    says: hi what is the rating of the old town inn in center
    size: 20
    examples:
      - hi what is the rating of the old town inn in center
      - hi, what is the rating of the hilton in center
      - yeah what is the rating of the old town inn in north
  that_is_all_thanks:
    role: customer
    says: That is all thanks.
    size: 19
    examples:
      - that is all thanks.
      - That is all. Thank you.
      - That is all.
      - Thanks. That is all I needed.
  no_thank:
    role: customer
    says: No thank you
    size: 19
    examples:
      - No thank you.
      - no thanks
      - No, thank you though
      - No, thank you though. Goodbye!
  thank_you_so_much:
    role: customer
    says: Thank you so much!
    size: 19
    examples:
      - thank you so much!
      - Great, thank you so much!
      - Thank you so much. Goodbye.
      - Oh okay. Thank you so much!
      - Ah great! Thank you so much!
      - Fantastic, thank you so much!
      - Ah okay. That is great. Thank you so much!
      - Thats it sonic! Thank you so much.
      - Thank you so much. Your are the best!
      - Thank you so much and have a great day!
      - Great. Thank you so much. Have a nice day.
      - Thank you so much, have a great day! goodbye
  i_ve_changed_my_mind_and_want:
    role: customer
    says: I've changed my mind and want to stay at Shadyside Inn.
    size: 19
    examples:
      - I've changed my mind and want to stay at Shadyside Inn.
      - I change my mind and want to stay at Shadyside Inn.
      - I've changed my mind and want to stay at the Hyatt.
      - I've changed my mind and want to stay at Old Town Inn.
      - I've changed my mind and want to stay at Hyatt Hotel
      - I've changed my mind and want to stay at Hilton Hotel.
      - I've changed your mind and want to stay at Shadyside Inn.
      - I changed my mind and want to stay at Hilton Hotel.
      - I've changed my mind and want to stay at the Old Town Inn instead. My name is Alexis.
      - No. I changed my mind and want to stay at the Old Town Inn.
      - I've changed your mind and want to stay at Old Town Inn.
      - I've changed your mind and want to stay at Hyatt Hotel.
  i_want_to_stay_at_the_hilton_instead:
    role: customer
    says: I want to stay at the Hilton instead.
    size: 19
    examples:
      - I want to stay at the Hilton instead.
      - Actually I want to stay at the Hilton
      - I want to stay at Shadyside Inn instead.
      - I want to stay at Old Town Inn instead.
      - Actually I want to stay at the Hyatt hotel.
  hi_i_would_like_to_book_a_room:
    role: customer
    says: Hi I would like to book a room at the Hyatt Hotel from May 9th to 25th
    size: 18
    examples:
      - Hi I would like to book a room at the Hyatt Hotel from May 9th to 25th
      - Hi, I would like to book a room at the Shadyside Inn. I need it from May 9th to the 18 please.
      - I would like to book a room at the Shadyside inn
  no_thanks_bye:
    role: customer
    says: No thanks, bye!
    size: 17
    examples:
      - No thanks, bye!
      - thanks, bye
  goodbye:
    role: customer
    says: goodbye
    size: 17
    examples:
      - Goodbye
      - Okay. Goodbye
      - ok, goodbye
      - Goodbye then.
  thanks_so_much:
    role: customer
    says: Thanks so much!
    size: 17
    examples:
      - Thanks so much.
      - okay thanks so much
      - Thanks so much! Goodbye!
      - perfect thanks so much!
      - Cool thanks so much!
      - Okay thanks so much. Goodbye!
      - Awesome, thanks so much. Goodbye!
  hi_i_need_to_find_a_moderate_hotel:
    role: customer
    says: Hi I need to find a moderate hotel with a rating higher than 2.
    size: 17
    examples:
      - Hi I need to find a moderate hotel with a rating higher than 2.
      - hi I want to find a moderate hotel with a rating higher than 5
      - I need a Moderate hotel with a rating higher than 4 please
      - I don't care I only need a moderate hotel with a rating higher than 5
  i_d_like_to_order_a_medium_rare:
    role: customer
    says: I'd like to order a medium-rare steak and glass of red wine
    size: 17
    examples:
      - I'd like to order a medium-rare steak and glass of red wine..
      - I'd like to order a medium-rare steak and glass of red wine for 4PM
      - I would like to order a medium rare steak and a glass of red wine
      - Order a medium-rare steak and glass of red wine at 8pm
      - I'd like to order a medium-rare steak and a glass of red mine
      - So I cannot order a medium-rare steak and a glass of red wine?
      - I want to order medium rare steak and a glass of red wine
      - I need a medium rare steak and a glass of red wine, please.
      - I want to order a medium-rare steak and one glass of red wine. It's a solo party!
      - I would like a medium rare steak and a glass of red wine for 7 am please.
      - I would like to make it for 7pm and I need a medium-rare steak and a glass of red wine.
      - Oh, I'd like to get a medium-rare steak and some red wine.
      - I have a service request. I would like to order a medium-rare steak and a glass or re wine
      - Steak Medium Rare and a glass of red wine please
  i_d_like_to_reserve_a_room:
    role: customer
    says: I'd like to reserve a room at the Old Town Inn.
    size: 17
    examples:
      - I'd like to reserve a room at the Old Town Inn.
      - I'd like to reserve a room at the Hilton Hotel.
      - Hi, I'd like to reserve a room at Old Town Inn
      - I would like to reserve a room at the Old Town Inn please.
      - hi, i'd like to reserve a room at the hilton
      - I'd like to reserve a room at the Hyatt, please.
      - Hello, I'd like to reserve a room at the Hyatt Hotel.
      - Hi, this is John. I'd like to reserve a room at the Shadyside Inn
      - Hi! I'd like to reserve a room at Old Town Inn from May 12-20.
  actually_now_that_i_think_about:
    role: customer
    says: Actually now that I think about it, my friend stayed at Old Town Inn - can I stay there instead?
    size: 17
    examples:
      - Actually now that I think about it, my friend stayed at Old Town Inn - can I stay there instead?
  i_want_to_make_a_reservation_at_old:
    role: customer
    says: I want to make a reservation at Old Town Inn from May 5th to 25th.
    size: 17
    examples:
      - I want to make a reservation at Old Town Inn from May 5th to 25th.
      - My name is Alexis and I want to make a reservation at Old Town Inn from May 5th to 30th.
      - hellO! i want to make a reservation at OLd Town INn
      - I'm John! I want to make a reservation at Old Town Inn from May 8th to 22nd.
  what_s_the_rating_for_the_hilton:
    role: customer
    says: What's the rating for the Hilton in the West?
    size: 17
    examples:
      - What's the rating for the Hilton in the West?
      - What about the Hilton in the West?
  i_just_remembered_my_friend_stayed:
    role: customer
    says: I just remembered my friend stayed at the Hyatt before. What is the rating of the Hyatt in the North?
    size: 17
    examples:
      - I just remembered my friend stayed at the Hyatt before. What is the rating of the Hyatt in the North?
  and_the_hilton_in_the_east:
    role: customer
    says: and the Hilton in the East?
    size: 16
    examples:
      - and the Hilton in the East?
      - How about the Hilton in the East?
      - In the east?
  i_need_to_make_a_service_request:
    role: customer
    says: I need to make a service request.
    size: 16
    examples:
      - I need to make a service request.
      - I need to make a service request. Can you help?
      - Hi, I need to make a service request. Can you help me please?
      - Hi I need to make a service request if I could please.
      - Hi, I need to make a service request1
  my_name_is_ben_i_want_to_reserve:
    role: customer
    says: My name is Ben. I want to reserve a room at the Hilton Hotel from May 1st to 18th.
    size: 16
    examples:
      - My name is Ben. I want to reserve a room at the Hilton Hotel from May 1st to 18th.
      - My name is John and I want to reserve a room at the Hilton Hotel from May 1st to 30th.
  no_that_s_it_thanks:
    role: customer
    says: No that's it. Thanks
    size: 16
    examples:
      - No that's it. Thanks
      - No thats it thanks! Bye!
      - No, that's it
      - No, that's it. Thank you. Goodbye
      - That's it thank you!
      - No, that's it. Bye
      - no that is it thanks
  i_see:
    role: customer
    says: I see.
    size: 16
    examples:
      - I see.
  hi_there_i_am_looking_for_a_hilton:
    role: customer
    says: Hi there! I am looking for a Hilton Hotel near the west part of town.
    size: 16
    examples:
      - Hi there! I am looking for a Hilton Hotel near the west part of town.
      - Hello, I am looking for a Hilton hotel near the west part of town
      - Hi there I am looking for a hotel
      - Hi there I am looking for a hotel, can you help?
      - I need to look for a Hilton Hotel on the West part of town
  ah_i_just_remembered_west_is_a_bit:
    role: customer
    says: Ah i just remembered west is a bit noisy can you check the center of the town please
    size: 16
    examples:
      - Ah i just remembered west is a bit noisy can you check the center of the town please
  'yes':
    role: customer
    says: 'yes'
    size: 15
    examples:
      - 'Yes'
  that_s_all_thanks:
    role: customer
    says: That's all. thanks!
    size: 15
    examples:
      - That's all. Thanks
      - That's all, thank you!
      - That's all, thank you! Goodbye
      - That's all. Thanks for trying.
      - thats all
      - that's all
  what_s_it_s_rating:
    role: customer
    says: What's it's rating?
    size: 15
    examples:
      - What's it rated?
      - What's it's rating?
  i_want_to_know_the_rating:
    role: customer
    says: I want to know the rating of the one on the center
    size: 15
    examples:
      - I want to know the rating of the one on the center
      - I want to know the rating.
      - I wanted to know the rating of the Hilton Hotel
  check_whether_there_is_a_shadyside_inn:
    role: customer
    says: check whether there is a Shadyside Inn in the North part of town and note down its rating
    size: 15
    examples:
      - check whether there is a Shadyside Inn in the North part of town and note down its rating
      - check whether there is a Shadyside Inn in the West part of town and note down its rating.
      - check whether there is a Old Town Inn in the South part of town and note down its rating
      - check whether there is a Hyatt Hotel in the South part of town and note down its rating
      - check whether there is a Hyatt Hotel in the West part of town and note down its rating
      - I remember reading on a blog that the North of town is very trendy at the moment, check whether there is a Old Town Inn in the North part of town and note down its rating
      - South of town is typically very noisy. Can you check whether there is a Old Town Inn in the West part of town and note down its rating?
      - I remember reading on a blog that the North of town is very trendy at the moment, check whether there is a Hilton Hotel in the North part of town and note down its rating.
      - Great! Is there is a Shadyside Inn in the North part of town and what its rating
  search_for_hyatt_hotel_near_the_west_part:
    role: customer
    says: Search for Hyatt Hotel near the West part of town and note its rating
    size: 15
    examples:
      - Search for Hyatt Hotel near the West part of town and note its rating
      - Search for Hyatt Hotel near the Center part of town and note its rating
      - Search for Hyatt Hotel near the East part of town and note its rating
      - Search for Hilton Hotel near the East part of town and note its rating
      - Search for Old Town Inn near the Center part of town and note its rating
      - Search for Shadyside Inn near the Center part of town and note its rating.
      - hello. i want to search Hilton Hotel near the North part of town and note its rating
      - I want to search for Shadyside Inn near the south part of town and note its rating
      - I want to search for Old Town Inn near the East part of town and note its rating.
      - Hi. I want to search for Old Town Inn near the South part of town and note its rating.
  yes_please_book:
    role: customer
    says: Yes, please book it.
    size: 15
    examples:
      - Yes, please book it.
      - Yes, please book it up. Thanks.
      - Yes please book that for me.
      - Oh yes! Please book it honey bun.
  my_name_is_ben:
    role: customer
    says: My name is Ben.
    size: 15
    examples:
      - My name is Ben
      - Yeah, my name is Ben.
      - Yes my name is Ben. Thank you.
      - My name is Ben. How are you?
  great_i_really_don_t_wont_to_go:
    role: customer
    says: great! i really don't wont to go to this wedding but i guess since he is my brother
    size: 15
    examples:
      - great! i really don't wont to go to this wedding but i guess since he is my brother
  i_need_to_find_a_hotel_can:
    role: customer
    says: I need to find a hotel can you help me?
    size: 15
    examples:
      - I need to find a hotel can you help me?
      - I need to find a hotel.
      - I need to find out the rating of a hotel can you help me?
  actually_i_need_to_change:
    role: customer
    says: Actually I need to change it to the 11th-22nd
    size: 15
    examples:
      - Actually I need to change it to the 11th-22nd
  what_about_the_shadyside_inn_in_the_center:
    role: customer
    says: What about the Shadyside Inn in the Center part of town
    size: 15
    examples:
      - What about the Shadyside Inn in the Center part of town
      - What about the Shadyside Inn in the North part of town and its rating
      - what about the Shadyside Inn near the west part of town
  no_that_will_be_all:
    role: customer
    says: no that will be all
    size: 14
    examples:
      - no that will be all
      - No, that will be all today.
      - No that will be all. Thanks again.
      - That will be all thanks.
      - Okay that will be all
      - No, that will be all today. Thanks again.
      - No, that will be all. Thanks and have a good day
  okay:
    role: customer
    says: okay
    size: 14
    examples:
      - okay,
      - That's okay
  my_partner_doesn_t_like_the_franchise:
    role: customer
    says: My partner doesn't like the franchise that the Hyatt belongs to. What's the rating of the Shadyside Inn in the East?
    size: 14
    examples:
      - My partner doesn't like the franchise that the Hyatt belongs to. What's the rating of the Shadyside Inn in the East?
  i_need_more_towels_please:
    role: customer
    says: I need more towels, please.
    size: 14
    examples:
      - I need more towels, please.
      - I need more towels
      - So I need more towels.
      - I need more towels, thanks.
      - I am going for a swim so I need more towels please.
      - Hello. I need more towels in room 351
  rating_of_hilton_hotel_in_the_center_part:
    role: customer
    says: Rating of Hilton Hotel in the Center part of town?
    size: 14
    examples:
      - Rating of Hilton Hotel in the Center part of town?
      - Hilton Hotel. In the Center part of town.
      - rating of Hilton Hotel in the North part of town?
      - How about the Hilton Hotel in the Center part of town?
      - I want to know the rating of the hilton hotel in the center part of town
      - I would like to know the rating of the Hilton Hotel in the Center part of town.
  i_need_to_make_a_reservation:
    role: customer
    says: I need to make a reservation for a hotel
    size: 14
    examples:
      - I need to make a reservation for a hotel
      - I need to make a reservation.
      - I need to make a reservation for Hyatt Hotel
      - Hello. I need to make a reservation.
      - I need to make a reservation at Hilton Hotel.
      - Hello, I need to make a reservation at Hilton Hotel.
  may_3rd_to_16th:
    role: customer
    says: May 3rd to 16th
    size: 14
    examples:
      - May 3rd to 16th
      - May 3rd
  what_about_in_the_north_i_hear:
    role: customer
    says: What about in the North? I hear that part is very trendy these days
    size: 14
    examples:
      - What about in the North? I hear that part is very trendy these days
      - What about in the South? I hear that part is very trendy these days
  what_is_the_rating_for_hyatt_hotel_near:
    role: customer
    says: What is the rating for Hyatt Hotel near the North part of town?
    size: 14
    examples:
      - What is the rating for Hyatt Hotel near the North part of town?
      - What is the rating of Shadyside Inn near the North part of town?
      - I need a Hilton Hotel near the North part of town.
  ok_can_we_try_old_town_inn_instead:
    role: customer
    says: OK, can we try Old Town Inn instead then?
    size: 14
    examples:
      - OK, can we try Old Town Inn instead then?
  ok_great_thanks:
    role: customer
    says: ok great, thanks
    size: 13
    examples:
      - ok great, thanks
      - ok great! thank you
      - Ok great
      - ok great thanks so much
      - great, thanks
      - Ok great. Thank you for the assistance!
      - great, thank you
  great_thanks_for_all_your_help:
    role: customer
    says: Great, thanks for all your help.
    size: 13
    examples:
      - Great thanks for all your help
      - That's great. Thank you for all your help.
      - That's it! Thank you for all your help!
      - Nope I'm good! Thanks for all your help!
      - Thank you for all your help. That is all I needed.
  hi_is_there_an_old_town_inn:
    role: customer
    says: Hi, Is there an Old Town Inn in the south part of town?
    size: 13
    examples:
      - Hi, Is there an Old Town Inn in the south part of town?
      - Is there an Old Town Inn in the South part of town? What is its rating?
      - Is there an Old Town Inn near the South part of Town?
      - is there an old town inn in south?
      - Is there an Old Town Inn in the Center part of town? What is its rating?
  that_s_too_bad_thanks_anyways:
    role: customer
    says: That's too bad. Thanks anyways
    size: 13
    examples:
      - That's too bad. Thanks anyways
      - That's too bad.
      - No? That's too bad
  is_there_a_shadyside_inn_in_the_east:
    role: customer
    says: Is there a Shadyside Inn in the East part of town?
    size: 13
    examples:
      - Is there a Shadyside Inn in the East part of town?
      - HI, what's the rating for Shadyside Inn in the East part of town?
      - yes, the east part of town
  what_can_you_tell_me_about_the_old:
    role: customer
    says: What can you tell me about the Old Town Inn in the East?
    size: 13
    examples:
      - What can you tell me about the Old Town Inn in the East?
      - What can you tell me about the Hilton in the East?
      - What can you tell me about the Old Town Inn? I don't like the Shadyside Inn franchise.
      - Can you tell me about the Old Town Inn in the West? I've heard the East is noisy.
      - Hi, can you tell me about the Hyatt?
      - Can you tell me about old town inn on the east part of town
  i_want_to_make_a_reservation_at_shadyside:
    role: customer
    says: i want to make a reservation at Shadyside Inn from May 15th to 22nd.
    size: 13
    examples:
      - i want to make a reservation at Shadyside Inn from May 15th to 22nd.
      - Hello. I'd like to make a reservation at Shadyside Inn from May 9th to 22nd.
  i_d_like_to_book_a_room:
    role: customer
    says: I'd like to book a room at at Old Town Inn from May 5th to 21st.
    size: 13
    examples:
      - I'd like to book a room at at Old Town Inn from May 5th to 21st.
  ok_thats_fine_goodbye:
    role: customer
    says: ok thats fine. goodbye
    size: 13
    examples:
      - ok thats fine. goodbye
      - Ok that's fine
      - Oh, ok that's fine
      - thats fine.
  it_s_ben_i_would_like_to_stay:
    role: customer
    says: It's Ben. I would like to stay at the Hilton Hotel.
    size: 13
    examples:
      - It's Ben. I would like to stay at the Hilton Hotel.
  i_would_like_to_search_for_hyatt_hotel:
    role: customer
    says: I would like to search for Hyatt Hotel near the West part of town and get its rating
    size: 13
    examples:
      - I would like to search for Hyatt Hotel near the West part of town and get its rating
      - '*I would like to search for Hyatt Hotel near the East part of town'
      - I would like to search for the Hilton Hotel near the West part of town please.
      - Yes i would like to search for the Hyatt Hotel near the Center part of town and would like to now its rating
      - I would like to search for a Hyatt Hotel near the Center part of town. What is its rating?
  i_want_to_book_a_room:
    role: customer
    says: I want to book a room at the Hyatt Hotel
    size: 13
    examples:
      - I want to book a room at the Hyatt Hotel
      - I want to book a room
      - hi I want to book a room at the shadyside inn from may 14-24
  ugh_ok_my_boyfriend_just_told:
    role: customer
    says: ugh ok my boyfriend just told me he hates hiltons. is the shadyside inn in north a good option?
    size: 13
    examples:
      - ugh ok my boyfriend just told me he hates hiltons. is the shadyside inn in north a good option?
  oh_wow_ok_is_there_any_other_hilton:
    role: customer
    says: Oh wow, ok, is there any other Hilton in the west part with a higher rating than 4?
    size: 12
    examples:
      - Oh wow, ok, is there any other Hilton in the west part with a higher rating than 4?
  i_heard_the_west_part_of_town:
    role: customer
    says: I heard the West part of town is quite trendy right now, is there a Hyatt there and what's its rating?
    size: 12
    examples:
      - I heard the West part of town is quite trendy right now, is there a Hyatt there and what's its rating?
  what_is_the_rating_of_old_town_inn:
    role: customer
    says: What is the rating of Old Town Inn near the South part of town?
    size: 12
    examples:
      - What is the rating of Old Town Inn near the South part of town?
      - What is the rating of Old Town Inn near the East?
      - I want to know the rating of Old Town Inn near the South part of town
      - I'd like to know the rating of Old Town Inn near the south part of town
      - I need the rating of Old Town Inn on the South part of town
      - I was thinking the Old Town Inn near the South part of town.
  i_would_like_to_order_a_cheeseburger_fries:
    role: customer
    says: I would like to order a cheeseburger, fries and two beers.
    size: 12
    examples:
      - I would like to order a cheeseburger, fries and two beers.
      - I'd like to order a cheeseburger, fries and two beers.
      - I would like to order a cheeseburger, fries, and two beers to my room at the Hilton Hotel.
      - My name is Alexis and I am staying in room 483. At 11pm I would like to order a cheeseburger, fries and two beers.
      - Its one cheeseburger, fries and two beers please
      - I need to order a cheeseburger, fries and 2 beers for the service please.
  i_need_to_reserve_a_room:
    role: customer
    says: I need to reserve a room at the Old Town Inn.
    size: 12
    examples:
      - I need to reserve a room at the Old Town Inn.
      - Hi, I need to reserve a room at the Old Town Inn for May.
      - Hello, I need to reserve a room at the Shadyside Inn.
      - Hi I need to reserve a room.
      - Yeah, I need to reserve a room please
      - I need to reserve a room at the Hyatt May 11th -22nd
      - Hey I need to reserve a room at the Old Town Inn from May 11th through May 25th. Can you help me?
  my_name_is_angela:
    role: customer
    says: My name is Angela.
    size: 12
    examples:
      - My name is Angela.
      - Hi, my name is Angela.
      - Sure my name is Angela.
      - Yes, robot. My name is Angela.
      - My name is Angela im at the Old town Inn
  okay_thank:
    role: customer
    says: okay, thank you
    size: 12
    examples:
      - okay, thank you
      - okay thanks
  i_would_like_to_change:
    role: customer
    says: I would like to change that to the Old Town Inn please
    size: 12
    examples:
      - I would like to change that to the Old Town Inn please
      - i would like to change that to the shadyside inn
      - Angela and i would like to change the hotel to the Old Town Inn
  i_m_not_the_biggest_fan_of_hilton:
    role: customer
    says: I'm not the biggest fan of Hilton. Is there a Hyatt on the East and its rating?
    size: 12
    examples:
      - I'm not the biggest fan of Hilton. Is there a Hyatt on the East and its rating?
  yes_i_would_like_two_beds_please:
    role: customer
    says: Yes I would like two beds please
    size: 12
    examples:
      - Yes I would like two beds please
      - Yes I would like two beds
      - yes please. I would like two beds
  ugh_i_just_remembered_my_boyfriend_doesn:
    role: customer
    says: ugh I just remembered my boyfriend doesn't like the old town inns. How about the hyatt in north
    size: 12
    examples:
      - ugh I just remembered my boyfriend doesn't like the old town inns. How about the hyatt in north
      - Ugh I just remembered my boyfriend doesn't like the old town inns. What is the rating of the hilton hotel in south?
      - ugh I just remembered my boyfriend doesn't like that franchise. what is the rating of the hyatt in south
  my_name_is_mark_i_want_to_reserve:
    role: customer
    says: My name is Mark I want to reserve a room at the Shadyside Inn from May 13th to the 16th
    size: 12
    examples:
      - My name is Mark I want to reserve a room at the Shadyside Inn from May 13th to the 16th
      - My name is Mark I want to reserve a room at the Hilton Hotel May 13th to the 29th
      - Hello. My name is Mark. I want to reserve a room at the Shadyside Inn from May 2nd to 29th.
      - Hello. My name is Mark I would like to stay at the Shadyside inn from May 13th-16th.
      - I want to reserve a room at the Shadyside in from May 13th to 15th please
  okay_what_about_the_15th_to_the_23rd:
    role: customer
    says: okay what about the 15th to the 23rd I have to go to a wedding
    size: 12
    examples:
      - okay what about the 15th to the 23rd I have to go to a wedding
  north_part_of_town_is_noisy_what_about:
    role: customer
    says: North part of town is noisy, what about the east side?
    size: 12
    examples:
      - North part of town is noisy, what about the east side?
      - Actually this part of town is noisy. What about the Old Town Inn in the north?
  my_name_is_mark:
    role: customer
    says: My name is Mark.
    size: 11
    examples:
      - My name is Mark.
  ok:
    role: customer
    says: ok
    size: 11
    examples:
      - ok
  nope_thank:
    role: customer
    says: Nope, thank you.
    size: 11
    examples:
      - Nope, thank you.
      - Nope
  thank_you_have_a_great_day:
    role: customer
    says: Thank you, have a great day!
    size: 11
    examples:
      - Thank you, have a great day!
      - Great, thank you! Have a great day
      - Ok, thanks! Have a great day
      - That's all. Have a great day
  thanks_so_much_for_your_help:
    role: customer
    says: Thanks so much for your help!
    size: 11
    examples:
      - Thanks so much for your help!
      - Great, thanks so much for your help!
      - Thanks so much for your help. Goodbye!
      - Great , thank you so much for your help
      - Thank you so much for your help. Goodbye.
  thank_you_for_your_help:
    role: customer
    says: Thank you for your help.
    size: 11
    examples:
      - Thank you for your help
      - Okay, thank you for your help.
      - Ok thank you for your help
      - Great. Thank you for your help.
  perfect_thanks:
    role: customer
    says: perfect thanks
    size: 11
    examples:
      - perfect..thanks
      - Perfect, thank you!
      - oh that's perfect. thanks
  try_to_find_another_hotel_in_the_same:
    role: customer
    says: try to find another hotel in the same part of town, but with higher rating.
    size: 11
    examples:
      - try to find another hotel in the same part of town, but with higher rating.
      - Can you find another hotel in the same part of town, but with higher rating?
      - Can we try to find a hotel in the same part of town but with a higher rating, please!
      - Hmm Idk about this one. Can you try to find another hotel in the same part of town with a higher rating?
      - I would like to search for another hotel in the same part of town with a higher rating.
  i_am_at_the_hilton_in_room_301:
    role: customer
    says: I am at the Hilton in room 301
    size: 11
    examples:
      - I am at the Hilton in room 301
      - The Hilton Hotel in room 301
      - I am staying in room 301.
  hi_i_need_help_looking_for_a_hotel:
    role: customer
    says: Hi, I need help looking for a hotel.
    size: 11
    examples:
      - Hi, I need help looking for a hotel.
  i_would_like_to_make_a_service_request:
    role: customer
    says: I would like to make a service request for 3 pm.
    size: 11
    examples:
      - I would like to make a service request for 3 pm.
      - I would like to make a service request for 10pm
      - I would like to make a service request for more towels.
      - I would like to make a service request for 6 am
  i_want_a_room_at_the_hilton:
    role: customer
    says: I want a room at the Hilton.
    size: 11
    examples:
      - I want a room at the Hilton.
      - I want a room at the Shadyside.
      - I'm Alexis and I want a room at the Hilton Hotel.
      - I want a room at the Old Town Inn. I'm John
  the_ac_isn_t_working_in_my_room:
    role: customer
    says: The AC isn't working in my room. I need it fixed immediately!.
    size: 11
    examples:
      - The AC isn't working in my room. I need it fixed immediately!.
      - I need help. The AC isn't working in my room. I need it fixed immediately!
      - The AC isn't working in my room and i need it fixed immediately
      - I wanted to report that the AC isn't working in my room. I need it fixed immediately!.
      - I need it fixed immediately!
      - The AC isn't working in my room. I need it fixed ASAP. Iwould like to request a service call for 2 pm.
  sure_it_s_mark:
    role: customer
    says: Sure, it's Mark.
    size: 11
    examples:
      - Sure, it's Mark
  that_s_okay_thanks_for_trying_goodbye:
    role: customer
    says: That's okay, thanks for trying. Goodbye
    size: 11
    examples:
      - That's okay, thanks for trying. Goodbye
      - That is okay Thanks for trying. Goodbye.
      - okay, thanks for trying
      - Okay then. Thanks for trying. Goodbye.
  awesome_thanks:
    role: customer
    says: awesome thanks!
    size: 11
    examples:
      - awesome thanks!
      - Awesome.
      - ok awesome. thanks for your help
  i_would_like_to_request_a_rating:
    role: customer
    says: I would like to request a rating for the Hyatt hotel on the south side of town
    size: 11
    examples:
      - I would like to request a rating for the Hyatt hotel on the south side of town
  can_you_compare_the_shadyside_inn:
    role: customer
    says: Can you compare the Shadyside Inn in the west part of town to the Hilton in the west? My friend stayed at the Shadyside.
    size: 11
    examples:
      - Can you compare the Shadyside Inn in the west part of town to the Hilton in the west? My friend stayed at the Shadyside.
      - Would you compare the Shadyside Inn to Hilton Hotel in the West? My friend stayed at the Shadyside Inn and said it was nice.
  i_m_at_the_shadyside_inn_room_359:
    role: customer
    says: I'm at the Shadyside Inn, room 359.
    size: 11
    examples:
      - I'm at the Shadyside Inn, room 359.
      - I'm at the Shadyside Inn
  hi_i_m_looking_for_a_moderate_hotel:
    role: customer
    says: Hi, I'm looking for a moderate hotel here in town.
    size: 11
    examples:
      - Hi, I'm looking for a moderate hotel here in town.
  hi_i_need_a_room_at_the_hyatt:
    role: customer
    says: Hi. I need a room at the Hyatt from 5/15 to 5/17 please
    size: 11
    examples:
      - Hi. I need a room at the Hyatt from 5/15 to 5/17 please
  5_pm_please:
    role: customer
    says: 5 pm please.
    size: 10
    examples:
      - 5 pm please.
  well_i_follow_this_dope_travel_blog:
    role: customer
    says: Well I follow this dope travel blog and it said to check out the Hilton Hotel
    size: 10
    examples:
      - Well I follow this dope travel blog and it said to check out the Hilton Hotel
      - I use this dope blog and it said to check out Old Town Inn.
  sorry_i_changed_my_mind_get_me_hilton:
    role: customer
    says: Sorry I changed my mind get me Hilton hotel
    size: 10
    examples:
      - Sorry I changed my mind get me Hilton hotel
      - I've changed my mind get me Hilton hotel
  my_partner_actually_doesn_t_like_hilton_what:
    role: customer
    says: My partner actually doesn't like Hilton. what about Old Town Inn in the West?
    size: 10
    examples:
      - My partner actually doesn't like Hilton. what about Old Town Inn in the West?
  now_can_you_get_the_rating:
    role: customer
    says: now can you get the rating for the Old Town Inn near the north part of town
    size: 10
    examples:
      - now can you get the rating for the Old Town Inn near the north part of town
      - now can you get the rating for the Old Town Inn near the south part of town
      - now can you get the rating for the Hilton Hotel near the north part of town
      - can you get the rating for the Old Town Inn near the Center part of town
      - Can I get the rating for the Hyatt Hotel near the North part of town
      - Can I get the rating of the Shadyside Inn near the North part of town
  can_i_get_the_rating_of_the_shadyside:
    role: customer
    says: Can I get the rating of the Shadyside inn in the north now?
    size: 10
    examples:
      - Can I get the rating of the Shadyside inn in the north now?
      - Can you check the Shadyside Inn in the north now
  my_name_is_ben_i_would:
    role: customer
    says: My name is Ben, I would like to request a two bed room from May 7th-19th.
    size: 10
    examples:
      - My name is Ben, I would like to request a two bed room from May 7th-19th.
      - My name is Angela, I would like to request a two bed room at the Shadyside Inn May 12th-24th
  my_name_is_angela_and_i_am_staying:
    role: customer
    says: My name is Angela and I am staying in room 351. the AC is not working.
    size: 10
    examples:
      - My name is Angela and I am staying in room 351. the AC is not working.
      - My name is Mark I am staying in room 351 at the Shadyside Inn, I want a request for 4pm the AC is not working
  may_12th_and_leaving_on_may_20th:
    role: customer
    says: May 12th and leaving on May 20th.
    size: 10
    examples:
      - May 12th and leaving on May 20th.
  actually_it_was_an_old_town:
    role: customer
    says: actually, it was an old town in in a different city, i whant Hyatt hotel its more authentic
    size: 10
    examples:
      - actually, it was an old town in in a different city, i whant Hyatt hotel its more authentic
  i_wanna_book_a_hotel_please:
    role: customer
    says: I wanna book a hotel please
    size: 10
    examples:
      - I wanna book a hotel please
      - I'd like to book a hotel please
  okay_great:
    role: customer
    says: okay great
    size: 10
    examples:
      - okay great
      - Okay, great, thanks!
      - Great.
  hi_can_you_help_me_reserve_a_room:
    role: customer
    says: Hi can you help me reserve a room?
    size: 9
    examples:
      - Hi can you help me reserve a room?
      - Hi, can you help me reserve a room at Old town Inn?
      - Can you help me reserve a room at the Old Town Inn.
      - Hi! Can you help me please?
      - Hi can you help me book a room?
      - Hi! Cna you help me reserve a room at the Shadyside?
  thanks_have_a_good_day:
    role: customer
    says: Thanks. Have a good day.
    size: 9
    examples:
      - Thanks. Have a good day.
      - thank you have a good day
      - that's okay, have a good day
      - Thanks again. Have a good day.
      - No, that's all. Have a good day
  thanks_for_all_the_help_that_s_all:
    role: customer
    says: Thanks for all the help, that's all I need!
    size: 9
    examples:
      - Thanks for all the help, that's all I need!
      - Thanks for all the help!
      - Okay. Thanks for your help, that's all I needed.
      - Okay, well, thanks for all your help. That's all I needed today.
      - Great, thanks for your help! That's all I need to know.
      - Thank you for all the help. Goodbye!
  actually_i_just_remembered_my_friend_was_raving:
    role: customer
    says: Actually, I just remembered my friend was raving about Shadyside Inn. How about we try that one?
    size: 9
    examples:
      - Actually, I just remembered my friend was raving about Shadyside Inn. How about we try that one?
  shadyside_inn_near_the_south_part_of_town:
    role: customer
    says: Shadyside Inn near the south part of town and please let me know the rating.
    size: 9
    examples:
      - Shadyside Inn near the south part of town and please let me know the rating.
      - The Hyatt Hotel near the Center of town and please let me know the rating.
  i_would_like_to_search_for_hilton_hotel:
    role: customer
    says: I would like to search for Hilton Hotel on the East Side
    size: 9
    examples:
      - I would like to search for Hilton Hotel on the East Side
      - I'd like to search for Hilton Hotel
  hi_my_name_is_ben:
    role: customer
    says: Hi, my name is Ben and I'm staying in room 483 of the Hilton Hotel.
    size: 9
    examples:
      - Hi, my name is Ben and I'm staying in room 483 of the Hilton Hotel.
      - I am staying in room 483 of the Shadyside Inn.
  that_won_t_do_i_ve_heard_good:
    role: customer
    says: That won't do. I've heard good things about the North side of town. Is there a Hyatt up there?
    size: 9
    examples:
      - That won't do. I've heard good things about the North side of town. Is there a Hyatt up there?
  may_30th:
    role: customer
    says: May 30th
    size: 9
    examples:
      - May 30th
      - May3rd to May 30th.
  ah_yes_from_may_14th_to_17th:
    role: customer
    says: Ah, yes from May 14th to 17th
    size: 9
    examples:
      - Ah, yes from May 14th to 17th
  why:
    role: customer
    says: Why
    size: 8
    examples:
      - Why
  hello_can_you_help_me_find_a_hotel:
    role: customer
    says: Hello, can you help me find a hotel?
    size: 8
    examples:
      - Hello, can you help me find a hotel?
      - hello? can you help me?
      - Hello can you help me at the Hyatt Hotel?
  yeah_i_don_t_even_wanna_go:
    role: customer
    says: Yeah. I don't even wanna go to this stupid wedding. But yeah, book it please.
    size: 8
    examples:
      - Yeah. I don't even wanna go to this stupid wedding. But yeah, book it please.
      - Yeah. I don't even wanna go to this damn wedding but whatever. Book please
      - I don't even wanna go to London! yeah book that please
  thank_you_that_s_all_i_needed_goodbye:
    role: customer
    says: Thank you! That's all I needed. Goodbye--
    size: 8
    examples:
      - Thank you! That's all I needed. Goodbye--
      - No, thank you. That's all I needed. Goodbye.
      - Thank you. That's all I need!
      - Thank you that's all I needed for now! Goodbye.
      - Ok well thank you that's all I needed then!
      - Perfect. Thank you! That's all I needed today.
  no_that_s_all_thanks:
    role: customer
    says: No, that's all. Thanks
    size: 8
    examples:
      - No that's all thanks!
      - No, that's all. Thank you!
      - No thats all!
      - No, that's all. Thanks for asking
      - No. That's all. Goodbye.
  thanks_and_goodbye:
    role: customer
    says: Thanks and goodbye
    size: 8
    examples:
      - Thanks and goodbye
      - No. Thanks and goodbye.
      - That's all, thanks and goodbye.
      - Alright thanks and goodbye
      - That's the one! Thanks and goodbye!
  great_thanks_a_lot:
    role: customer
    says: Great! Thanks a lot.
    size: 8
    examples:
      - Great! Thanks a lot.
      - Ok great thanks a lot
      - Thanks a lot!
      - thanks a lot for your help
  thanks_for_the_help_bye:
    role: customer
    says: Thanks for the help. Bye
    size: 8
    examples:
      - Thanks for the help. Bye
      - Thanks for all the help! Bye bye!
      - No, thanks for the help!
      - That's fine. Thanks for the help.
  actually_i_change_my_mind_i_want:
    role: customer
    says: Actually, I change my mind, I want to stay at the Hilton Hotel.
    size: 8
    examples:
      - Actually, I change my mind, I want to stay at the Hilton Hotel.
      - Actually I change my mind... I want to stay at Shadyside Inn
      - Actually, I've changed my mind. I want to stay at Hyatt Hotel.
      - I change my mind I want Shadyside
      - I changed my mind, I want the Hyatt!
      - Angela. I changed my mind, I want to stay at the Hyatt based off my friends recommendation.
  i_just_remembered_that_center_is_kind:
    role: customer
    says: I just remembered that Center is kind of a noisy location. Is there a Hyatt in the East?
    size: 8
    examples:
      - I just remembered that Center is kind of a noisy location. Is there a Hyatt in the East?
  what_part_of_town:
    role: customer
    says: what part of town is it in?
    size: 8
    examples:
      - What part of town is it in
      - What part of the town is it in?
      - Sure that works. What part of town is it in?
      - What area of town is it in?
  i_m_staying_in_room_450_at_old:
    role: customer
    says: I'm staying in room 450 at Old Town Inn.
    size: 8
    examples:
      - I'm staying in room 450 at Old Town Inn.
  i_m_looking_for_the_hyatt_hotel_near:
    role: customer
    says: I'm looking for the Hyatt hotel near the center of town.
    size: 8
    examples:
      - I'm looking for the Hyatt hotel near the center of town.
  hey_i_need_a_rating_for_a_hotel:
    role: customer
    says: Hey I need a rating for a hotel please!
    size: 8
    examples:
      - Hey I need a rating for a hotel please!
  wait_i_just_remembered_a_friend_recommended:
    role: customer
    says: Wait I just remembered a friend recommended the Old Town Inn. I want to stay there.
    size: 8
    examples:
      - Wait I just remembered a friend recommended the Old Town Inn. I want to stay there.
  actually_my_wife_hates_old_town_inns_how:
    role: customer
    says: Actually my wife hates Old Town Inns, how is th Hyatt hotel in the west side
    size: 8
    examples:
      - Actually my wife hates Old Town Inns, how is th Hyatt hotel in the west side
  hilton_hotel_near_the_east_part_of_town:
    role: customer
    says: Hilton Hotel near the East part of town. I also need to know the rating please.
    size: 8
    examples:
      - Hilton Hotel near the East part of town. I also need to know the rating please.
      - In the west part of town. I also need to know its rating, please
  i_just_remembered_that_the_west_part:
    role: customer
    says: I just remembered that the West part of town is pretty noisy. Can you check and see if there is a Hyatt Hotel in the East part of town and let me know what its rating is?
    size: 8
    examples:
      - I just remembered that the West part of town is pretty noisy. Can you check and see if there is a Hyatt Hotel in the East part of town and let me know what its rating is?
  hi_i_d_like_to_reserve_a_room:
    role: customer
    says: Hi I'd like to reserve a room at Hyatt Hotel from May 4th to 31st.
    size: 8
    examples:
      - Hi I'd like to reserve a room at Hyatt Hotel from May 4th to 31st.
      - I'm ben. I'll like to reserve a room at the Hyatt Hotel from May 4th to 31st
      - I'll like to reserve a room at the Hilton Hotel from May 4th to 19th
      - My name is Mark. I want to reserve a room at the Hyatt Hotel from May 4th to 17th.
  starting_on_may_6th_to_the_29th:
    role: customer
    says: starting on May 6th to the 29th
    size: 8
    examples:
      - starting on May 6th to the 29th
  yes_go_ahead:
    role: customer
    says: yes go ahead.
    size: 7
    examples:
      - Yes, go ahead.
      - Yes yes go ahead please
      - okay great yes go ahead an book
  yes_perfect_that_would_be_great:
    role: customer
    says: Yes perfect! That would be great.
    size: 7
    examples:
      - Yes perfect! That would be great.
      - Yes please, that would be great.
  my_name_is_alexis:
    role: customer
    says: My name is Alexis
    size: 7
    examples:
      - My name is Alexis
      - I would like a reservation for Old Town Inn, My name is Alexis
  my_name_is_john:
    role: customer
    says: My name is John.
    size: 7
    examples:
      - My name is John.
      - Sure. My name is John.
  my_name_is_angela_i_will:
    role: customer
    says: My name is Angela. I will be there May 12-20th
    size: 7
    examples:
      - My name is Angela. I will be there May 12-20th
  thank_you_for_your_help_goodbye:
    role: customer
    says: Thank you for your help. Goodbye.
    size: 7
    examples:
      - Thank you for your help. Goodbye
      - Lovely, thank you for your help. Goodbye!
      - That is okay. Thank you for your help. Goodbye.
  thanks_so_much_take_care:
    role: customer
    says: Thanks so much! Take care
    size: 7
    examples:
      - Thanks so much! Take care
      - Perfect. Thanks so much! Take care
      - Lovely. Thanks so much, take care.
      - Take care!
  i_m_trying_to_find_the_rating:
    role: customer
    says: I'm trying to find the rating for a hotel.
    size: 7
    examples:
      - I'm trying to find the rating for a hotel.
  my_name_s_angela_but_you_know_what:
    role: customer
    says: My name's Angela. But you know what, actually, I think I'd rather stay at the Hilton.
    size: 7
    examples:
      - My name's Angela. But you know what, actually, I think I'd rather stay at the Hilton.
  i_need_to_search_for_a_hilton:
    role: customer
    says: I need to search for a hilton in the north part of town
    size: 7
    examples:
      - I need to search for a hilton in the north part of town
      - I need to search for the Shadyside in the North part of town, what is the rating?
      - I need to search for the Hilton in the North. Tell me its rating.
  no_thank_you_have_a_nice_day:
    role: customer
    says: No. Thank you. Have a nice day!
    size: 7
    examples:
      - No. Thank you. Have a nice day!
  thats_okay_thanks_anyway_goodbye:
    role: customer
    says: Thats okay. Thanks anyway. Goodbye.
    size: 7
    examples:
      - Thats okay. Thanks anyway. Goodbye.
      - Okay. Thanks anyway. Goodbye.
      - Thats okay. Thanks anyway.
      - Well thanks anyways. Goodbye.
      - Oh, okay. Well thanks anyway. Goodbye.
  may_5th_and_i_ll_be_staying_till:
    role: customer
    says: May 5th and I'll be staying till the 19th.
    size: 7
    examples:
      - May 5th and I'll be staying till the 19th.
  yo:
    role: customer
    says: Yo
    size: 6
    examples:
      - yo
  no_2:
    role: customer
    says: No, that was it.
    size: 6
    examples:
      - No, that was it.
      - No, that was it. Bye bye.
      - No, that was all
  no_that_s_all_i_needed:
    role: customer
    says: No, that's all I needed
    size: 6
    examples:
      - No, that's all I needed
      - No, that's all I need.
      - No, that's all I needed. Goodbye robot!
      - Thanks. That's all I need. Goodbye!
      - Great, that's all I need to know.
      - Oh well. That's all I needed. Goodbye.
  thank_you_very_much:
    role: customer
    says: Thank you very much.
    size: 6
    examples:
      - Thank you very much.
      - Thank you very much. Goodbye.
      - Thank you very much! That's it.
      - Thanks very much!
  okay_great_thanks_for_your_help:
    role: customer
    says: okay great! Thanks for your help
    size: 6
    examples:
      - okay great! Thanks for your help
      - Great! Thanks for your help.
      - okay, great! thanks for your help today
      - ok great thanks for your help
      - Sounds great! Thanks for your help!
      - That sounds great. Thanks for your help!
  okay_cool_thanks_for_the_help:
    role: customer
    says: Okay cool. Thanks for the help.
    size: 6
    examples:
      - Okay cool. Thanks for the help.
      - cool thanks for your help
      - Cool thanks
  alright_thanks:
    role: customer
    says: Alright thanks
    size: 6
    examples:
      - Alright thanks
      - alright. Thank you
  actually_the_west_of_town_is_trendy_search:
    role: customer
    says: Actually the west of town is trendy. Search there
    size: 6
    examples:
      - Actually the west of town is trendy. Search there
      - I just remembered the North part of town is trendy, search there.
  oh_man_i_just_remember_from_a_previous:
    role: customer
    says: OH man, I just remember from a previous visit that the Center of town is typically very noisy. Make sure to check whether there is a Hilton Hotel in the East part of town and tell me its raiting
    size: 6
    examples:
      - OH man, I just remember from a previous visit that the Center of town is typically very noisy. Make sure to check whether there is a Hilton Hotel in the East part of town and tell me its raiting
      - I remember from a previous visit that the East of town is typically very noisy. Could you check whether there is a Hilton Hotel in the West and tell me its rating?
      - just remember from a previous visit that the South of town is typically very noisy. Is there an Old Town Inn in the Center part of town and what the rating
  i_would_like_to_search_for_shadyside_inn:
    role: customer
    says: I would like to search for Shadyside Inn near the Center part of town and get the rating
    size: 6
    examples:
      - I would like to search for Shadyside Inn near the Center part of town and get the rating
      - I like to search for Old Town Inn near the Center part of town
      - I would like to search Shadyside Inn near the South part of town and its rating
  can_you_give_me_rating_of_hilton_hotel:
    role: customer
    says: can you give me rating of Hilton Hotel in the West my friend likes it there
    size: 6
    examples:
      - can you give me rating of Hilton Hotel in the West my friend likes it there
  hi_i_m_looking_for_the_rating:
    role: customer
    says: Hi, I'm looking for the rating of a hotel in the south part of town.
    size: 6
    examples:
      - Hi, I'm looking for the rating of a hotel in the south part of town.
      - Hi, I am looking for the rating of a hotel.
  hello_my_name_is_angela_and_i_would:
    role: customer
    says: Hello my name is Angela and i would like to make a reservation at Hilton Hotel from May 1st to 20th
    size: 6
    examples:
      - Hello my name is Angela and i would like to make a reservation at Hilton Hotel from May 1st to 20th
      - Hello, my name is Angela and I would like to make a reservation at the Old Town Inn from May 10th to 22nd.
  my_name_is_john_i_want_a_reservation:
    role: customer
    says: My name is John. I want a reservation at Hilton from May 2nd - 27th.
    size: 6
    examples:
      - My name is John. I want a reservation at Hilton from May 2nd - 27th.
  ok_then_nevermind_good_bye:
    role: customer
    says: OK, then nevermind. Good bye
    size: 6
    examples:
      - OK, then nevermind. Good bye
  ah_good_thats_it_for_now_thanks:
    role: customer
    says: Ah good, thats it for now thanks for the info
    size: 6
    examples:
      - Ah good, thats it for now thanks for the info
  hi_can_you_help_me_make_a_reservation:
    role: customer
    says: Hi, can you help me make a reservation?
    size: 5
    examples:
      - Hi, can you help me make a reservation?
      - Hi, can you help me make a hotel reservation?
      - Can you help me make a reservation at Shadyside Inn?
      - Hello, can you help me make a reservation at the Hyatt Hotel?
      - Hello, can you help me make a reservation at the Old Town Inn? My name is John.
  no_thanks_goodbye:
    role: customer
    says: No thanks. Goodbye!
    size: 5
    examples:
      - no thanks goodbye
      - Thanks. Goodbye
  oh_that_s_bad_thank_you_for_all:
    role: customer
    says: Oh that's bad. Thank you for all the information!
    size: 5
    examples:
      - Oh that's bad. Thank you for all the information!
  that_s_it_i_appreciate:
    role: customer
    says: That's it! I appreciate it.
    size: 5
    examples:
      - That's it! I appreciate it.
      - Yes. I appreciate it.
  that_s_fine_i_ve_just_read:
    role: customer
    says: That's fine, I've just read on a blog that Shayside Inn is the place to stay! I want to stay there on the same dates.
    size: 5
    examples:
      - That's fine, I've just read on a blog that Shayside Inn is the place to stay! I want to stay there on the same dates.
  may_5th_actually_a_friend_recommended:
    role: customer
    says: May 5th. Actually a friend recommended the Shadyside Inn, let me do that one instead.
    size: 5
    examples:
      - May 5th. Actually a friend recommended the Shadyside Inn, let me do that one instead.
      - May 15th. Actually a friend recommended the Old Town Inn, let me do that one instead.
      - May 10th. Actually a friend recommended the Hilton Hotel, let me do that one instead.
  old_town_inn_room_351:
    role: customer
    says: Old Town Inn room 351
    size: 5
    examples:
      - Old Town Inn room 351
      - We are at the Old Town Inn room 351
      - Old Town Inn room 359
      - Old Town Inn room 450
  4_okay_nice_i_just_remembered_my_partner:
    role: customer
    says: 4 okay nice. I just remembered my partner isn't a fan of that franchise - what's the ratting of the hilton hotel in the west part?
    size: 5
    examples:
      - 4 okay nice. I just remembered my partner isn't a fan of that franchise - what's the ratting of the hilton hotel in the west part?
  i_m_looking_for_a_hilton_hotel:
    role: customer
    says: I'm looking for a Hilton Hotel in the East part of town. Can you tell me its rating?
    size: 5
    examples:
      - I'm looking for a Hilton Hotel in the East part of town. Can you tell me its rating?
      - Shadyside Inn near the North part of town. Can you tell me it's rating?
  let_s_move_to_to_june_4th:
    role: customer
    says: Let's move to to June 4th to 27th
    size: 5
    examples:
      - Let's move to to June 4th to 27th
  may_23rd:
    role: customer
    says: May 23rd
    size: 5
    examples:
      - May 23rd
  is_there_anything_else_that_i_can:
    role: agent
    says: Is there anything else that I can do for you?
    size: 323
    examples:
      - Is there anything else that I can do for you?
  thank_you_and_goodbye:
    role: agent
    says: Thank you and goodbye.
    size: 254
    examples:
      - Thank you and goodbye.
  may_i_have_your_name_please:
    role: agent
    says: May I have your name, please?
    size: 200
    examples:
      - May I have your name, please?
  hello_how_can_i_help:
    role: agent
    says: Hello, how can I help?
    size: 193
    examples:
      - Hello, how can I help?
  goodbye_2:
    role: agent
    says: Goodbye!
    size: 169
  ok_i_ve_successfully_completed_this_hotel:
    role: agent
    says: OK, I've successfully completed this Hotel booking for you!
    size: 148
    examples:
      - OK, I've successfully completed this Hotel booking for you!
  when_are_you_arriving:
    role: agent
    says: When are you arriving?
    size: 117
    examples:
      - When are you arriving?
  i_m_sorry_but_your_booking_request_failed:
    role: agent
    says: I'm sorry, but your booking request failed.
    size: 90
    examples:
      - I'm sorry, but your booking request failed.
  i_m_very_sorry_but_there_is_no:
    role: agent
    says: I'm very sorry, but there is no room available at the Old Town Inn for your requested dates.
    size: 81
    examples:
      - I'm very sorry, but there is no room available at the Old Town Inn for your requested dates.
  what_hotel_would_you_like_to_stay:
    role: agent
    says: What hotel would you like to stay at?
    size: 80
    examples:
      - What hotel would you like to stay at?
  alright_the_old_town_inn_ticks_all:
    role: agent
    says: Alright, the Old Town Inn ticks all of your boxes, can I book this room for you?
    size: 80
    examples:
      - Alright, the Old Town Inn ticks all of your boxes, can I book this room for you?
  i_m_very_sorry_but_there_is_no_2:
    role: agent
    says: I'm very sorry, but there is no room available at the Hyatt Hotel for your requested dates.
    size: 80
    examples:
      - I'm very sorry, but there is no room available at the Hyatt Hotel for your requested dates.
  would_you_like_to_search_for_any_more:
    role: agent
    says: Would you like to search for any more hotels?
    size: 76
    examples:
      - Would you like to search for any more hotels?
  alright_the_hyatt_hotel_ticks_all:
    role: agent
    says: Alright, the Hyatt Hotel ticks all of your boxes, can I book this room for you?
    size: 76
    examples:
      - Alright, the Hyatt Hotel ticks all of your boxes, can I book this room for you?
  alright_the_hilton_hotel_ticks_all:
    role: agent
    says: Alright, the Hilton Hotel ticks all of your boxes, can I book this room for you?
    size: 73
    examples:
      - Alright, the Hilton Hotel ticks all of your boxes, can I book this room for you?
  alright_the_shadyside_inn_ticks_all:
    role: agent
    says: Alright, the Shadyside Inn ticks all of your boxes, can I book this room for you?
    size: 70
    examples:
      - Alright, the Shadyside Inn ticks all of your boxes, can I book this room for you?
  i_m_very_sorry_but_there_is_no_3:
    role: agent
    says: I'm very sorry, but there is no room available at the Shadyside Inn for your requested dates.
    size: 68
    examples:
      - I'm very sorry, but there is no room available at the Shadyside Inn for your requested dates.
  i_m_very_sorry_but_there_is_no_4:
    role: agent
    says: I'm very sorry, but there is no room available at the Hilton Hotel for your requested dates.
    size: 62
    examples:
      - I'm very sorry, but there is no room available at the Hilton Hotel for your requested dates.
  at_what_hotel_are_you_currently_staying:
    role: agent
    says: At what hotel are you currently staying?
    size: 42
    examples:
      - At what hotel are you currently staying?
  when_will_you_be_leaving_again:
    role: agent
    says: When will you be leaving again?
    size: 40
    examples:
      - When will you be leaving again?
  the_old_town_inn_has_an_average_rating:
    role: agent
    says: The 'Old Town Inn' has an average rating of 1
    size: 37
    examples:
      - The 'Old Town Inn' has an average rating of 1
  i_am_sorry_i_don_t_quite_understand:
    role: agent
    says: I am sorry, I don't quite understand what you mean. I am only able to help you search for hotels.
    size: 35
    examples:
      - I am sorry, I don't quite understand what you mean. I am only able to help you search for hotels.
  at_what_time_would:
    role: agent
    says: At what time would you like us to provide the service?
    size: 35
    examples:
      - At what time would you like us to provide the service?
  the_shadyside_inn_has_an_average_rating:
    role: agent
    says: The 'Shadyside Inn' has an average rating of 5
    size: 32
    examples:
      - The 'Shadyside Inn' has an average rating of 5
  could_i_get_your_name_please:
    role: agent
    says: Could I get your name, please?
    size: 31
    examples:
      - Could I get your name, please?
  the_shadyside_inn_has_an_average_rating_2:
    role: agent
    says: The 'Shadyside Inn' has an average rating of 2
    size: 31
    examples:
      - The 'Shadyside Inn' has an average rating of 2
  the_hilton_hotel_has_an_average_rating:
    role: agent
    says: The 'Hilton Hotel' has an average rating of 4
    size: 30
    examples:
      - The 'Hilton Hotel' has an average rating of 4
  the_old_town_inn_has_an_average_rating_2:
    role: agent
    says: The 'Old Town Inn' has an average rating of 5
    size: 30
    examples:
      - The 'Old Town Inn' has an average rating of 5
  the_old_town_inn_has_an_average_rating_3:
    role: agent
    says: The 'Old Town Inn' has an average rating of 4
    size: 28
    examples:
      - The 'Old Town Inn' has an average rating of 4
  right_please_let_us_know_your_request_now:
    role: agent
    says: Right, please let us know your request now.
    size: 24
    examples:
      - Right, please let us know your request now.
  do_you_have_any_special_requests:
    role: agent
    says: Do you have any special requests?
    size: 24
    examples:
      - Do you have any special requests?
      - Do you have any special requests for your room?
      - Do you have any special requests for the room?
      - No problem. Do you have any special requests?
      - Do you have any special room requests?
      - Do you have any special preferences?
      - Old Town Inn it is. Do you have any special requests?
  the_hilton_hotel_has_an_average_rating_2:
    role: agent
    says: The 'Hilton Hotel' has an average rating of 5
    size: 24
    examples:
      - The 'Hilton Hotel' has an average rating of 5
  the_hyatt_hotel_has_an_average_rating:
    role: agent
    says: The 'Hyatt Hotel' has an average rating of 1
    size: 24
    examples:
      - The 'Hyatt Hotel' has an average rating of 1
  the_old_town_inn_has_an_average_rating_4:
    role: agent
    says: The 'Old Town Inn' has an average rating of 3
    size: 24
    examples:
      - The 'Old Town Inn' has an average rating of 3
  the_shadyside_inn_has_an_average_rating_3:
    role: agent
    says: The 'Shadyside Inn' has an average rating of 3
    size: 24
    examples:
      - The 'Shadyside Inn' has an average rating of 3
  the_room_is_available_would:
    role: agent
    says: The room is available. Would you like me to book it?
    size: 23
    examples:
      - The room is available. Would you like me to book it?
      - Your room is available. Would you like me to book it for you?
      - The Hyatt is available. Would you like me to book it?
      - Available would you like me to book
      - OK it is available, would you like me to book it for you?
      - Would you like me to book it?
      - Alright. The Hyatt Hotel is available. Would you like me to book that for you?
      - Would you like me to book anything?
  the_hilton_hotel_has_an_average_rating_3:
    role: agent
    says: The 'Hilton Hotel' has an average rating of 1
    size: 23
    examples:
      - The 'Hilton Hotel' has an average rating of 1
  the_hyatt_hotel_has_an_average_rating_2:
    role: agent
    says: The 'Hyatt Hotel' has an average rating of 2
    size: 23
    examples:
      - The 'Hyatt Hotel' has an average rating of 2
  the_shadyside_inn_has_an_average_rating_4:
    role: agent
    says: The 'Shadyside Inn' has an average rating of 1
    size: 23
    examples:
      - The 'Shadyside Inn' has an average rating of 1
  the_hilton_hotel_has_an_average_rating_4:
    role: agent
    says: The 'Hilton Hotel' has an average rating of 2
    size: 22
    examples:
      - The 'Hilton Hotel' has an average rating of 2
  i_am_sorry_to_inform:
    role: agent
    says: I am sorry to inform you that your request could not be processed at this time.
    size: 21
    examples:
      - I am sorry to inform you that your request could not be processed at this time.
  the_hyatt_hotel_has_an_average_rating_3:
    role: agent
    says: The 'Hyatt Hotel' has an average rating of 3
    size: 21
    examples:
      - The 'Hyatt Hotel' has an average rating of 3
      - It has an average rating of 3.
  i_can_narrow_the_search_down_by_name:
    role: agent
    says: I can narrow the search down by name of the hotel, its location, price or rating.
    size: 21
    examples:
      - I can narrow the search down by name of the hotel, its location, price or rating.
  i_am_sorry_i_don_t_quite_understand_2:
    role: agent
    says: I am sorry, I don't quite understand what you mean. I am only able to help you reserve a hotel room.
    size: 20
    examples:
      - I am sorry, I don't quite understand what you mean. I am only able to help you reserve a hotel room.
  the_hyatt_hotel_has_an_average_rating_4:
    role: agent
    says: The 'Hyatt Hotel' has an average rating of 5
    size: 20
    examples:
      - The 'Hyatt Hotel' has an average rating of 5
  what_price_range_are_you_looking:
    role: agent
    says: What price range are you looking for?
    size: 19
    examples:
      - What price range are you looking for?
  ok_i_have_found_the_hyatt_hotel_located:
    role: agent
    says: OK, I have found the 'Hyatt Hotel', located Center. It is in the Cheap price category and has an average rating of 1.
    size: 19
    examples:
      - OK, I have found the 'Hyatt Hotel', located Center. It is in the Cheap price category and has an average rating of 1.
      - OK, I have found the 'Hyatt Hotel', located Center. It is in the Cheap price category and has an average rating of 5.
      - OK, I have found the 'Hyatt Hotel', located Center. It is in the Cheap price category and has an average rating of 2.
      - OK, I have found the 'Hyatt Hotel', located Center. It is in the Cheap price category and has an average rating of 4.
      - OK, I have found the 'Hyatt Hotel', located Center. It is in the Cheap price category and has an average rating of 3.
      - OK, I have found the 'Hilton Hotel', located Center. It is in the Cheap price category and has an average rating of 1.
      - OK, I have found the 'Hilton Hotel', located Center. It is in the Cheap price category and has an average rating of 2.
      - OK, I have found the 'Hilton Hotel', located Center. It is in the Cheap price category and has an average rating of 4.
  the_hilton_hotel_has_an_average_rating_5:
    role: agent
    says: The 'Hilton Hotel' has an average rating of 3
    size: 19
    examples:
      - The 'Hilton Hotel' has an average rating of 3
  any_particular_location_you_would_like_to_stay:
    role: agent
    says: Any particular location you would like to stay at?
    size: 18
    examples:
      - Any particular location you would like to stay at?
  ok_i_have_found_the_hilton_hotel_located:
    role: agent
    says: OK, I have found the 'Hilton Hotel', located West. It is in the Expensive price category and has an average rating of 5.
    size: 18
    examples:
      - OK, I have found the 'Hilton Hotel', located West. It is in the Expensive price category and has an average rating of 5.
      - OK, I have found the 'Hilton Hotel', located West. It is in the Expensive price category and has an average rating of 4.
      - OK, I have found the 'Hilton Hotel', located West. It is in the Expensive price category and has an average rating of 3.
      - OK, I have found the 'Hyatt Hotel', located West. It is in the Expensive price category and has an average rating of 5.
      - OK, I have found the 'Hyatt Hotel', located West. It is in the Expensive price category and has an average rating of 2.
      - OK, I have found the 'Hyatt Hotel', located West. It is in the Expensive price category and has an average rating of 3.
      - OK, I have found the 'Shadyside Inn', located West. It is in the Expensive price category and has an average rating of 1.
      - OK, I have found the 'Shadyside Inn', located West. It is in the Expensive price category and has an average rating of 2.
      - OK, I have found the 'Shadyside Inn', located West. It is in the Expensive price category and has an average rating of 4.
      - OK, I have found the 'Old Town Inn', located West. It is in the Expensive price category and has an average rating of 4.
  the_hyatt_hotel_has_an_average_rating_5:
    role: agent
    says: The 'Hyatt Hotel' has an average rating of 4
    size: 18
    examples:
      - The 'Hyatt Hotel' has an average rating of 4
  the_old_town_inn_has_an_average_rating_5:
    role: agent
    says: The 'Old Town Inn' has an average rating of 2
    size: 18
    examples:
      - The 'Old Town Inn' has an average rating of 2
  is_there_anything_else_i_can:
    role: agent
    says: Is there anything else I can do for you?
    size: 17
    examples:
      - Is there anything else I can do for you?
      - anything else I can do?
      - Great! Is there anything else I can do for you?
      - Is there anything else I can do for you today?
      - Thats unfortunate, is there anything else i can do for you?
      - That's nice. Is there anything else I can do for you?
      - I have not. Is there anything else I can do for you?
      - Sounds fun.. Is there anything else I can do for you?
      - Sounds good. Is there anything else I can do for you?
      - Sounds like fun, anything else I can do for you?
  ok_i_have_found_the_hyatt_hotel_located_2:
    role: agent
    says: OK, I have found the 'Hyatt Hotel', located North. It is in the Cheap price category and has an average rating of 4.
    size: 17
    examples:
      - OK, I have found the 'Hyatt Hotel', located North. It is in the Cheap price category and has an average rating of 4.
      - OK, I have found the 'Hyatt Hotel', located North. It is in the Cheap price category and has an average rating of 5.
      - OK, I have found the 'Hyatt Hotel', located North. It is in the Cheap price category and has an average rating of 1.
      - OK, I have found the 'Hyatt Hotel', located North. It is in the Cheap price category and has an average rating of 2.
      - OK, I have found the 'Hilton Hotel', located North. It is in the Cheap price category and has an average rating of 4.
      - OK, I have found the 'Hilton Hotel', located North. It is in the Cheap price category and has an average rating of 5.
      - OK, I have found the 'Hilton Hotel', located North. It is in the Cheap price category and has an average rating of 1.
      - OK, I have found the 'Hilton Hotel', located North. It is in the Cheap price category and has an average rating of 2.
      - OK, I have found the 'Hilton Hotel', located North. It is in the Cheap price category and has an average rating of 3.
  the_shadyside_inn_has_an_average_rating_5:
    role: agent
    says: The 'Shadyside Inn' has an average rating of 4
    size: 17
    examples:
      - The 'Shadyside Inn' has an average rating of 4
  ok_i_have_found_the_hyatt_hotel_located_3:
    role: agent
    says: OK, I have found the 'Hyatt Hotel', located South. It is in the Cheap price category and has an average rating of 3.
    size: 16
    examples:
      - OK, I have found the 'Hyatt Hotel', located South. It is in the Cheap price category and has an average rating of 3.
      - OK, I have found the 'Hyatt Hotel', located South. It is in the Cheap price category and has an average rating of 5.
      - OK, I have found the 'Hyatt Hotel', located South. It is in the Cheap price category and has an average rating of 2.
      - OK, I have found the 'Hyatt Hotel', located South. It is in the Cheap price category and has an average rating of 4.
      - OK, I have found the 'Hilton Hotel', located South. It is in the Cheap price category and has an average rating of 3.
      - OK, I have found the 'Hilton Hotel', located South. It is in the Cheap price category and has an average rating of 5.
      - OK, I have found the 'Hilton Hotel', located South. It is in the Cheap price category and has an average rating of 1.
      - OK, I have found the 'Hilton Hotel', located South. It is in the Cheap price category and has an average rating of 2.
      - OK, I have found the 'Hilton Hotel', located South. It is in the Cheap price category and has an average rating of 4.
  the_hyatt_has_a_rating:
    role: agent
    says: The Hyatt has a rating of 4.
    size: 16
    examples:
      - The Hyatt has a rating of 4.
      - Hyatt has a rating of 1
  the_hyatt_in_the_east_is_rated:
    role: agent
    says: The Hyatt in the East is rated a 4
    size: 16
    examples:
      - The Hyatt in the East is rated a 4
      - The Shadyside Inn in the East is rated a 5
      - Hyatt in the East is rated on average a 5.
  unfortunately_there_are_no_hotels_that_match:
    role: agent
    says: Unfortunately there are no hotels that match your search. Would you like to change any of your criteria?
    size: 15
    examples:
      - Unfortunately there are no hotels that match your search. Would you like to change any of your criteria?
  ok_i_have_found_the_hyatt_hotel_located_4:
    role: agent
    says: OK, I have found the 'Hyatt Hotel', located Center. It is in the Expensive price category and has an average rating of 4.
    size: 15
    examples:
      - OK, I have found the 'Hyatt Hotel', located Center. It is in the Expensive price category and has an average rating of 4.
      - OK, I have found the 'Hyatt Hotel', located Center. It is in the Expensive price category and has an average rating of 5.
      - OK, I have found the 'Hyatt Hotel', located Center. It is in the Expensive price category and has an average rating of 1.
      - OK, I have found the 'Hyatt Hotel', located Center. It is in the Expensive price category and has an average rating of 3.
      - OK, I have found the 'Hilton Hotel', located Center. It is in the Expensive price category and has an average rating of 4.
      - OK, I have found the 'Hilton Hotel', located Center. It is in the Expensive price category and has an average rating of 5.
      - OK, I have found the 'Hilton Hotel', located Center. It is in the Expensive price category and has an average rating of 1.
      - OK, I have found the 'Hilton Hotel', located Center. It is in the Expensive price category and has an average rating of 3.
  your_request_has_been_submitted_successfully:
    role: agent
    says: Your request has been submitted successfully. A member of the service team will knock on the door of room 351 at 6 am!
    size: 15
    examples:
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 351 at 6 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 351 at 6 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 351 at 5 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 351 at 9 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 351 at 3 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 351 at 8 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 351 at 4 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 351 at 12 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 351 at 7 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 351 at 2 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 351 at 10 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 351 at 11 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 351 at 7 pm!
  hello_can_i_have_your_name_please:
    role: agent
    says: Hello, can I have your name please?
    size: 14
    examples:
      - Hello. Can I have your name please?
      - Can I have your name, please.
      - OK, can I have your name please?
      - Sure, can I have your name please?
      - Hi, Can I have your name please?
  any_special_requests:
    role: agent
    says: Any special requests?
    size: 14
    examples:
      - Any special requests?
      - Any special request ?
      - special request?
      - Are there any special requests?
      - Would you like to add any special requests
  ok_i_have_found_the_hyatt_hotel_located_5:
    role: agent
    says: OK, I have found the 'Hyatt Hotel', located East. It is in the Moderate price category and has an average rating of 2.
    size: 14
    examples:
      - OK, I have found the 'Hyatt Hotel', located East. It is in the Moderate price category and has an average rating of 2.
      - OK, I have found the 'Hyatt Hotel', located East. It is in the Moderate price category and has an average rating of 5.
      - OK, I have found the 'Hyatt Hotel', located East. It is in the Moderate price category and has an average rating of 1.
      - OK, I have found the 'Hyatt Hotel', located East. It is in the Moderate price category and has an average rating of 4.
      - OK, I have found the 'Hyatt Hotel', located East. It is in the Moderate price category and has an average rating of 3.
      - OK, I have found the 'Hilton Hotel', located East. It is in the Moderate price category and has an average rating of 5.
      - OK, I have found the 'Hilton Hotel', located East. It is in the Moderate price category and has an average rating of 1.
      - OK, I have found the 'Hilton Hotel', located East. It is in the Moderate price category and has an average rating of 4.
      - OK, I have found the 'Hilton Hotel', located East. It is in the Moderate price category and has an average rating of 3.
  ok_i_have_found_the_hilton_hotel_located_2:
    role: agent
    says: OK, I have found the 'Hilton Hotel', located North. It is in the Moderate price category and has an average rating of 5.
    size: 14
    examples:
      - OK, I have found the 'Hilton Hotel', located North. It is in the Moderate price category and has an average rating of 5.
      - OK, I have found the 'Hilton Hotel', located North. It is in the Moderate price category and has an average rating of 1.
      - OK, I have found the 'Hilton Hotel', located North. It is in the Moderate price category and has an average rating of 2.
      - OK, I have found the 'Shadyside Inn', located North. It is in the Moderate price category and has an average rating of 5.
      - OK, I have found the 'Hyatt Hotel', located North. It is in the Moderate price category and has an average rating of 4.
      - OK, I have found the 'Hyatt Hotel', located North. It is in the Moderate price category and has an average rating of 3.
      - OK, I have found the 'Shadyside Inn', located North. It is in the Moderate price category and has an average rating of 2.
      - OK, I have found the 'Old Town Inn', located North. It is in the Moderate price category and has an average rating of 3.
  yes_2:
    role: agent
    says: 'Yes'
    size: 13
  do_you_have_any_requests:
    role: agent
    says: Do you have any requests?
    size: 13
    examples:
      - Do you have any requests?
      - Do you have any requests for your room?
      - any requests
      - And do you have any requests for this reservation?
      - Do you have any requests you would like to add?
  you_re_welcome_is_there_anything_else:
    role: agent
    says: You're welcome. Is there anything else I can help you with?
    size: 13
    examples:
      - You're welcome. Is there anything else I can help you with?
      - Sounds fun! You're welcome. Is there anything else I can help you with?
      - Is there anything else I can help you with?
      - Anything else I can help you with?
      - Thank you. Is there anything else I can help you with?
      - How nice! Is there anything else I can help you with?
  the_hotel_is_south:
    role: agent
    says: The hotel is South
    size: 13
    examples:
      - The hotel is South
  your_request_has_been_submitted_successfully_2:
    role: agent
    says: Your request has been submitted successfully. A member of the service team will knock on the door of room 450 at 5 pm!
    size: 13
    examples:
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 450 at 5 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 450 at 1 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 450 at 6 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 450 at 9 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 450 at 1 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 450 at 4 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 450 at 3 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 450 at 2 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 450 at 6 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 450 at 9 am!
  that_sounds_fun_enjoy:
    role: agent
    says: that sounds fun, enjoy!
    size: 12
    examples:
      - that sounds fun, enjoy!
      - That sounds fun!
      - Sounds fun! Enjoy it.
  do_you_have_any_special_requests_2:
    role: agent
    says: Do you have any special requests that you want to let the hotel know about?
    size: 12
    examples:
      - Do you have any special requests that you want to let the hotel know about?
  you_re_welcome_can_i_help:
    role: agent
    says: You're welcome. Can I help you with anything else?
    size: 12
    examples:
      - You're welcome. Can I help you with anything else?
      - Can I help you with anything else?
      - Reservation confirmed. Can I help you with anything else?
  ok_i_have_found_the_hilton_hotel_located_3:
    role: agent
    says: OK, I have found the 'Hilton Hotel', located East. It is in the Expensive price category and has an average rating of 3.
    size: 12
    examples:
      - OK, I have found the 'Hilton Hotel', located East. It is in the Expensive price category and has an average rating of 3.
      - OK, I have found the 'Hilton Hotel', located East. It is in the Expensive price category and has an average rating of 5.
      - OK, I have found the 'Hilton Hotel', located East. It is in the Expensive price category and has an average rating of 1.
      - OK, I have found the 'Hilton Hotel', located East. It is in the Expensive price category and has an average rating of 4.
      - OK, I have found the 'Hyatt Hotel', located East. It is in the Expensive price category and has an average rating of 3.
      - OK, I have found the 'Hyatt Hotel', located East. It is in the Expensive price category and has an average rating of 1.
      - OK, I have found the 'Hyatt Hotel', located East. It is in the Expensive price category and has an average rating of 4.
  yes_what_dates_do_you_want_to_book:
    role: agent
    says: Yes, what dates do you want to book?
    size: 11
    examples:
      - Yes, what dates do you want to book?
      - Hyatt is available for those dates, do you want to book?
  do_you_have_any_customer_requests:
    role: agent
    says: Do you have any customer requests?
    size: 11
    examples:
      - Do you have any customer request?
      - Do you have any customer requests?
      - Do you have any particular customer requests?
      - Do you have any specific customer requests?
  the_hyatt_is_available_then_should_i_book:
    role: agent
    says: The Hyatt is available then. Should I book it for you?
    size: 11
    examples:
      - The Hyatt is available then. Should I book it for you?
      - Shadyside Inn is available to book, should I book it for you?
      - It is available should I book it?
  ok_i_have_found_the_shadyside_inn_located:
    role: agent
    says: OK, I have found the 'Shadyside Inn', located East. It is in the Cheap price category and has an average rating of 2.
    size: 11
    examples:
      - OK, I have found the 'Shadyside Inn', located East. It is in the Cheap price category and has an average rating of 2.
      - OK, I have found the 'Shadyside Inn', located East. It is in the Cheap price category and has an average rating of 5.
      - OK, I have found the 'Shadyside Inn', located East. It is in the Cheap price category and has an average rating of 1.
      - OK, I have found the 'Shadyside Inn', located East. It is in the Cheap price category and has an average rating of 3.
      - OK, I have found the 'Old Town Inn', located East. It is in the Cheap price category and has an average rating of 2.
      - OK, I have found the 'Old Town Inn', located East. It is in the Cheap price category and has an average rating of 5.
      - OK, I have found the 'Old Town Inn', located East. It is in the Cheap price category and has an average rating of 1.
      - OK, I have found the 'Old Town Inn', located East. It is in the Cheap price category and has an average rating of 3.
  ok_i_have_found_the_hyatt_hotel_located_6:
    role: agent
    says: OK, I have found the 'Hyatt Hotel', located South. It is in the Expensive price category and has an average rating of 5.
    size: 11
    examples:
      - OK, I have found the 'Hyatt Hotel', located South. It is in the Expensive price category and has an average rating of 5.
      - OK, I have found the 'Hyatt Hotel', located South. It is in the Expensive price category and has an average rating of 1.
      - OK, I have found the 'Hyatt Hotel', located South. It is in the Expensive price category and has an average rating of 2.
      - OK, I have found the 'Hilton Hotel', located South. It is in the Expensive price category and has an average rating of 1.
      - OK, I have found the 'Hilton Hotel', located South. It is in the Expensive price category and has an average rating of 2.
      - OK, I have found the 'Hilton Hotel', located South. It is in the Expensive price category and has an average rating of 3.
  ok_i_have_found_the_hyatt_hotel_located_7:
    role: agent
    says: OK, I have found the 'Hyatt Hotel', located Center. It is in the Moderate price category and has an average rating of 1.
    size: 11
    examples:
      - OK, I have found the 'Hyatt Hotel', located Center. It is in the Moderate price category and has an average rating of 1.
      - OK, I have found the 'Hyatt Hotel', located Center. It is in the Moderate price category and has an average rating of 5.
      - OK, I have found the 'Hyatt Hotel', located Center. It is in the Moderate price category and has an average rating of 2.
      - OK, I have found the 'Hyatt Hotel', located Center. It is in the Moderate price category and has an average rating of 3.
      - OK, I have found the 'Hilton Hotel', located Center. It is in the Moderate price category and has an average rating of 1.
      - OK, I have found the 'Hilton Hotel', located Center. It is in the Moderate price category and has an average rating of 4.
      - OK, I have found the 'Hilton Hotel', located Center. It is in the Moderate price category and has an average rating of 3.
  ok_i_have_found_the_shadyside_inn_located_2:
    role: agent
    says: OK, I have found the 'Shadyside Inn', located North. It is in the Expensive price category and has an average rating of 2.
    size: 11
    examples:
      - OK, I have found the 'Shadyside Inn', located North. It is in the Expensive price category and has an average rating of 2.
      - OK, I have found the 'Shadyside Inn', located North. It is in the Expensive price category and has an average rating of 1.
      - OK, I have found the 'Shadyside Inn', located North. It is in the Expensive price category and has an average rating of 4.
      - OK, I have found the 'Shadyside Inn', located North. It is in the Expensive price category and has an average rating of 3.
      - OK, I have found the 'Old Town Inn', located North. It is in the Expensive price category and has an average rating of 2.
      - OK, I have found the 'Old Town Inn', located North. It is in the Expensive price category and has an average rating of 1.
      - OK, I have found the 'Old Town Inn', located North. It is in the Expensive price category and has an average rating of 3.
  you_re_welcome_have_a_good_day_goodbye:
    role: agent
    says: You're welcome. Have a good day. Goodbye.
    size: 10
    examples:
      - You're welcome. Have a good day. Goodbye.
      - You're welcome. Have a good trip. Goodbye.
      - You're welcome. Have a great day
  start_and_end_dates:
    role: agent
    says: start and end dates
    size: 10
    examples:
      - Start and end date?
      - start and end dates
      - Start and end day
      - Start and end day please
  could_you_provide_your_room_number_please:
    role: agent
    says: Could you provide your room number, please?
    size: 10
    examples:
      - Could you provide your room number, please?
  do_you_have_any_preferences_ratingwise:
    role: agent
    says: Do you have any preferences ratingwise?
    size: 10
    examples:
      - Do you have any preferences ratingwise?
  the_old_town_inn_is_in_the_cheap:
    role: agent
    says: The 'Old Town Inn' is in the Cheap price range
    size: 10
    examples:
      - The 'Old Town Inn' is in the Cheap price range
      - The 'Shadyside Inn' is in the Cheap price range
      - The 'Old Town Inn' is in the Cheap price range, and has an average rating of 1.
      - The 'Hilton Hotel' is in the Cheap price range
  ok_i_have_found_the_shadyside_inn_located_3:
    role: agent
    says: OK, I have found the 'Shadyside Inn', located Center. It is in the Expensive price category and has an average rating of 4.
    size: 10
    examples:
      - OK, I have found the 'Shadyside Inn', located Center. It is in the Expensive price category and has an average rating of 4.
      - OK, I have found the 'Shadyside Inn', located Center. It is in the Expensive price category and has an average rating of 1.
      - OK, I have found the 'Shadyside Inn', located Center. It is in the Expensive price category and has an average rating of 2.
      - OK, I have found the 'Old Town Inn', located Center. It is in the Expensive price category and has an average rating of 4.
      - OK, I have found the 'Old Town Inn', located Center. It is in the Expensive price category and has an average rating of 2.
      - OK, I have found the 'Old Town Inn', located Center. It is in the Expensive price category and has an average rating of 3.
  your_request_has_been_submitted_successfully_3:
    role: agent
    says: Your request has been submitted successfully. A member of the service team will knock on the door of room 483 at 3 am!
    size: 10
    examples:
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 483 at 3 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 483 at 3 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 483 at 4 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 483 at 1 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 483 at 8 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 483 at 7 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 483 at 8 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 483 at 11 pm!
  your_request_has_been_submitted_successfully_4:
    role: agent
    says: Your request has been submitted successfully. A member of the service team will knock on the door of room 301 at 1 pm!
    size: 10
    examples:
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 301 at 1 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 301 at 3 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 301 at 12 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 301 at 8 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 301 at 10 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 301 at 5 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 301 at 11 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 483 at 10 pm!
  your_request_has_been_submitted_successfully_5:
    role: agent
    says: Your request has been submitted successfully. A member of the service team will knock on the door of room 359 at 6 pm!
    size: 10
    examples:
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 359 at 6 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 359 at 6 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 359 at 3 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 359 at 1 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 359 at 2 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 359 at 9 pm!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 359 at 4 am!
      - Your request has been submitted successfully. A member of the service team will knock on the door of room 359 at 11 am!
  would_you_like_to_try_a_different_hotel:
    role: agent
    says: Would you like to try a different hotel?
    size: 9
    examples:
      - Would you like to try a different hotel?
      - Would you like to try a different date?
      - Would you like to try a different location?
      - Would you like me to try a different time?
      - Would you like to try different dates?
  the_old_town_inn_is_in_the_moderate:
    role: agent
    says: The 'Old Town Inn' is in the Moderate price range
    size: 9
    examples:
      - The 'Old Town Inn' is in the Moderate price range
      - The 'Shadyside Inn' is in the Moderate price range
      - The 'Hilton Hotel' is in the Moderate price range
      - The 'Hyatt Hotel' is in the Moderate price range
  ok_i_have_found_the_hyatt_hotel_located_8:
    role: agent
    says: OK, I have found the 'Hyatt Hotel', located West. It is in the Moderate price category and has an average rating of 2.
    size: 9
    examples:
      - OK, I have found the 'Hyatt Hotel', located West. It is in the Moderate price category and has an average rating of 2.
      - OK, I have found the 'Hyatt Hotel', located West. It is in the Moderate price category and has an average rating of 5.
      - OK, I have found the 'Hyatt Hotel', located West. It is in the Moderate price category and has an average rating of 4.
      - OK, I have found the 'Hyatt Hotel', located West. It is in the Moderate price category and has an average rating of 3.
      - OK, I have found the 'Hilton Hotel', located West. It is in the Moderate price category and has an average rating of 2.
      - OK, I have found the 'Hilton Hotel', located West. It is in the Moderate price category and has an average rating of 3.
  ok_i_have_found_the_shadyside_inn_located_4:
    role: agent
    says: OK, I have found the 'Shadyside Inn', located West. It is in the Moderate price category and has an average rating of 2.
    size: 9
    examples:
      - OK, I have found the 'Shadyside Inn', located West. It is in the Moderate price category and has an average rating of 2.
      - OK, I have found the 'Shadyside Inn', located West. It is in the Moderate price category and has an average rating of 4.
      - OK, I have found the 'Shadyside Inn', located West. It is in the Moderate price category and has an average rating of 3.
      - OK, I have found the 'Old Town Inn', located West. It is in the Moderate price category and has an average rating of 5.
      - OK, I have found the 'Old Town Inn', located West. It is in the Moderate price category and has an average rating of 4.
      - OK, I have found the 'Old Town Inn', located West. It is in the Moderate price category and has an average rating of 3.
  ok_i_have_found_the_old_town_inn:
    role: agent
    says: OK, I have found the 'Old Town Inn', located West. It is in the Cheap price category and has an average rating of 5.
    size: 9
    examples:
      - OK, I have found the 'Old Town Inn', located West. It is in the Cheap price category and has an average rating of 5.
      - OK, I have found the 'Old Town Inn', located West. It is in the Cheap price category and has an average rating of 2.
      - OK, I have found the 'Old Town Inn', located West. It is in the Cheap price category and has an average rating of 3.
      - OK, I have found the 'Shadyside Inn', located West. It is in the Cheap price category and has an average rating of 1.
      - OK, I have found the 'Shadyside Inn', located West. It is in the Cheap price category and has an average rating of 2.
      - OK, I have found the 'Shadyside Inn', located West. It is in the Cheap price category and has an average rating of 3.
  ok_i_have_found_the_hilton_hotel_located_4:
    role: agent
    says: OK, I have found the 'Hilton Hotel', located East. It is in the Cheap price category and has an average rating of 3.
    size: 9
    examples:
      - OK, I have found the 'Hilton Hotel', located East. It is in the Cheap price category and has an average rating of 3.
      - OK, I have found the 'Hilton Hotel', located East. It is in the Cheap price category and has an average rating of 5.
      - OK, I have found the 'Hilton Hotel', located East. It is in the Cheap price category and has an average rating of 2.
      - OK, I have found the 'Hyatt Hotel', located East. It is in the Cheap price category and has an average rating of 3.
      - OK, I have found the 'Hyatt Hotel', located East. It is in the Cheap price category and has an average rating of 1.
      - OK, I have found the 'Hyatt Hotel', located East. It is in the Cheap price category and has an average rating of 4.
  ok_i_have_found_the_old_town_inn_2:
    role: agent
    says: OK, I have found the 'Old Town Inn', located Center. It is in the Moderate price category and has an average rating of 4.
    size: 9
    examples:
      - OK, I have found the 'Old Town Inn', located Center. It is in the Moderate price category and has an average rating of 4.
      - OK, I have found the 'Old Town Inn', located Center. It is in the Moderate price category and has an average rating of 2.
      - OK, I have found the 'Old Town Inn', located Center. It is in the Moderate price category and has an average rating of 3.
      - OK, I have found the 'Shadyside Inn', located Center. It is in the Moderate price category and has an average rating of 4.
      - OK, I have found the 'Shadyside Inn', located Center. It is in the Moderate price category and has an average rating of 5.
      - OK, I have found the 'Shadyside Inn', located Center. It is in the Moderate price category and has an average rating of 2.
  do_you_have_any_other_requests:
    role: agent
    says: Do you have any other requests?
    size: 8
    examples:
      - Do you have any other requests?
      - Any other requests?
      - Of course. Do you have any other requests?
  ok_i_have_found_the_hilton_hotel_located_5:
    role: agent
    says: OK, I have found the 'Hilton Hotel', located West. It is in the Cheap price category and has an average rating of 3.
    size: 8
    examples:
      - OK, I have found the 'Hilton Hotel', located West. It is in the Cheap price category and has an average rating of 3.
      - OK, I have found the 'Hilton Hotel', located West. It is in the Cheap price category and has an average rating of 5.
      - OK, I have found the 'Hilton Hotel', located West. It is in the Cheap price category and has an average rating of 1.
      - OK, I have found the 'Hyatt Hotel', located West. It is in the Cheap price category and has an average rating of 5.
      - OK, I have found the 'Hyatt Hotel', located West. It is in the Cheap price category and has an average rating of 1.
      - OK, I have found the 'Hyatt Hotel', located West. It is in the Cheap price category and has an average rating of 4.
  ok_i_have_found_the_shadyside_inn_located_5:
    role: agent
    says: OK, I have found the 'Shadyside Inn', located East. It is in the Moderate price category and has an average rating of 5.
    size: 8
    examples:
      - OK, I have found the 'Shadyside Inn', located East. It is in the Moderate price category and has an average rating of 5.
      - OK, I have found the 'Shadyside Inn', located East. It is in the Moderate price category and has an average rating of 2.
      - OK, I have found the 'Old Town Inn', located East. It is in the Moderate price category and has an average rating of 1.
      - OK, I have found the 'Old Town Inn', located East. It is in the Moderate price category and has an average rating of 2.
      - OK, I have found the 'Old Town Inn', located East. It is in the Moderate price category and has an average rating of 4.
      - OK, I have found the 'Old Town Inn', located East. It is in the Moderate price category and has an average rating of 3.
  ok_i_have_found_the_hilton_hotel_located_6:
    role: agent
    says: OK, I have found the 'Hilton Hotel', located South. It is in the Moderate price category and has an average rating of 5.
    size: 8
    examples:
      - OK, I have found the 'Hilton Hotel', located South. It is in the Moderate price category and has an average rating of 5.
      - OK, I have found the 'Hilton Hotel', located South. It is in the Moderate price category and has an average rating of 3.
      - OK, I have found the 'Hyatt Hotel', located South. It is in the Moderate price category and has an average rating of 2.
      - OK, I have found the 'Hyatt Hotel', located South. It is in the Moderate price category and has an average rating of 3.
  ok_i_have_found_the_shadyside_inn_located_6:
    role: agent
    says: OK, I have found the 'Shadyside Inn', located South. It is in the Moderate price category and has an average rating of 1.
    size: 8
    examples:
      - OK, I have found the 'Shadyside Inn', located South. It is in the Moderate price category and has an average rating of 1.
      - OK, I have found the 'Shadyside Inn', located South. It is in the Moderate price category and has an average rating of 5.
      - OK, I have found the 'Shadyside Inn', located South. It is in the Moderate price category and has an average rating of 3.
      - OK, I have found the 'Old Town Inn', located South. It is in the Moderate price category and has an average rating of 1.
      - OK, I have found the 'Old Town Inn', located South. It is in the Moderate price category and has an average rating of 2.
  ok_i_have_found_the_shadyside_inn_located_7:
    role: agent
    says: OK, I have found the 'Shadyside Inn', located South. It is in the Expensive price category and has an average rating of 5.
    size: 8
    examples:
      - OK, I have found the 'Shadyside Inn', located South. It is in the Expensive price category and has an average rating of 5.
      - OK, I have found the 'Shadyside Inn', located South. It is in the Expensive price category and has an average rating of 2.
      - OK, I have found the 'Shadyside Inn', located South. It is in the Expensive price category and has an average rating of 3.
      - OK, I have found the 'Old Town Inn', located South. It is in the Expensive price category and has an average rating of 5.
      - OK, I have found the 'Old Town Inn', located South. It is in the Expensive price category and has an average rating of 1.
  ok_i_have_found_the_shadyside_inn_located_8:
    role: agent
    says: OK, I have found the 'Shadyside Inn', located South. It is in the Cheap price category and has an average rating of 1.
    size: 8
    examples:
      - OK, I have found the 'Shadyside Inn', located South. It is in the Cheap price category and has an average rating of 1.
      - OK, I have found the 'Shadyside Inn', located South. It is in the Cheap price category and has an average rating of 4.
      - OK, I have found the 'Shadyside Inn', located South. It is in the Cheap price category and has an average rating of 3.
      - OK, I have found the 'Old Town Inn', located South. It is in the Cheap price category and has an average rating of 5.
      - OK, I have found the 'Old Town Inn', located South. It is in the Cheap price category and has an average rating of 2.
      - OK, I have found the 'Old Town Inn', located South. It is in the Cheap price category and has an average rating of 3.
  ok_i_have_found_the_hyatt_hotel_located_9:
    role: agent
    says: OK, I have found the 'Hyatt Hotel', located North. It is in the Expensive price category and has an average rating of 5.
    size: 8
    examples:
      - OK, I have found the 'Hyatt Hotel', located North. It is in the Expensive price category and has an average rating of 5.
      - OK, I have found the 'Hyatt Hotel', located North. It is in the Expensive price category and has an average rating of 1.
      - OK, I have found the 'Hyatt Hotel', located North. It is in the Expensive price category and has an average rating of 3.
      - OK, I have found the 'Hilton Hotel', located North. It is in the Expensive price category and has an average rating of 5.
      - OK, I have found the 'Hilton Hotel', located North. It is in the Expensive price category and has an average rating of 1.
      - OK, I have found the 'Hilton Hotel', located North. It is in the Expensive price category and has an average rating of 3.
  ok_i_have_found_the_shadyside_inn_located_9:
    role: agent
    says: OK, I have found the 'Shadyside Inn', located North. It is in the Cheap price category and has an average rating of 5.
    size: 8
    examples:
      - OK, I have found the 'Shadyside Inn', located North. It is in the Cheap price category and has an average rating of 5.
      - OK, I have found the 'Shadyside Inn', located North. It is in the Cheap price category and has an average rating of 2.
      - OK, I have found the 'Shadyside Inn', located North. It is in the Cheap price category and has an average rating of 4.
      - OK, I have found the 'Old Town Inn', located North. It is in the Cheap price category and has an average rating of 5.
      - OK, I have found the 'Old Town Inn', located North. It is in the Cheap price category and has an average rating of 1.
      - OK, I have found the 'Old Town Inn', located North. It is in the Cheap price category and has an average rating of 4.
  the_hyatt_in_the_north_has_an_average:
    role: agent
    says: The Hyatt in the north has an average rating of 1. Can I look up anything else?
    size: 8
    examples:
      - The Hyatt in the north has an average rating of 1. Can I look up anything else?
  the_hyatt_hotel_in_the_center_of_town:
    role: agent
    says: The Hyatt Hotel in the center of town has a rating of 5
    size: 8
    examples:
      - The Hyatt Hotel in the center of town has a rating of 5
      - The rating of the Hyatt Hotel in the Center of town is a 5 also.
  hi_what_is_your_name:
    role: agent
    says: Hi, What is your name?
    size: 7
    examples:
      - Hi, What is your name?
      - Hello, What is your name?
  ok_i_have_found_the_shadyside_inn_located_10:
    role: agent
    says: OK, I have found the 'Shadyside Inn', located East. It is in the Expensive price category and has an average rating of 1.
    size: 7
    examples:
      - OK, I have found the 'Shadyside Inn', located East. It is in the Expensive price category and has an average rating of 1.
      - OK, I have found the 'Shadyside Inn', located East. It is in the Expensive price category and has an average rating of 5.
      - OK, I have found the 'Old Town Inn', located East. It is in the Expensive price category and has an average rating of 1.
      - OK, I have found the 'Old Town Inn', located East. It is in the Expensive price category and has an average rating of 5.
  ok_i_have_found_the_old_town_inn_3:
    role: agent
    says: OK, I have found the 'Old Town Inn', located Center. It is in the Cheap price category and has an average rating of 2.
    size: 7
    examples:
      - OK, I have found the 'Old Town Inn', located Center. It is in the Cheap price category and has an average rating of 2.
      - OK, I have found the 'Old Town Inn', located Center. It is in the Cheap price category and has an average rating of 4.
      - OK, I have found the 'Shadyside Inn', located Center. It is in the Cheap price category and has an average rating of 2.
      - OK, I have found the 'Shadyside Inn', located Center. It is in the Cheap price category and has an average rating of 4.
      - OK, I have found the 'Shadyside Inn', located Center. It is in the Cheap price category and has an average rating of 3.
  the_hyatt_hotel_in_the_west:
    role: agent
    says: The Hyatt Hotel in the West has an average rating of 5.
    size: 7
    examples:
      - The Hyatt Hotel in the West has an average rating of 5.
      - The Hyatt Hotel in the West has a 5 rating.
      - The Hyatt West has an average rating of 5.
  name_location_cost_rating:
    role: agent
    says: Name, location cost rating?
    size: 7
    examples:
      - Name, location cost rating?
  there_are_a_lot_of_great_amenities:
    role: agent
    says: There are a lot of great amenities in the area.
    size: 6
    examples:
      - There are a lot of great amenities in the area.
  good_bye:
    role: agent
    says: Good bye.
    size: 6
    examples:
      - Good bye.
      - Good bye and thank you
      - You're welcome. Good bye.
  unfortunately_there_are_no_services_available:
    role: agent
    says: Unfortunately there are no services available that match your search. Would you like to change any of your criteria?
    size: 6
    examples:
      - Unfortunately there are no services available that match your search. Would you like to change any of your criteria?
  hello_those_dates_are_available_shall_i_book:
    role: agent
    says: Hello. Those dates are available. Shall I book this for you?
    size: 6
    examples:
      - Hello. Those dates are available. Shall I book this for you?
      - Those dates are available at Old Town Inn. Shall I book this for you?
      - Great, those dates are available. Shall I book the reservation for you?
      - Shall I book this?
  the_hilton_is_available_for_those_dates:
    role: agent
    says: The Hilton is available for those dates
    size: 6
    examples:
      - The Hilton is available for those dates
      - The Hilton is available for those dates. Can I book that for you?
  the_old_town_inn_is_available:
    role: agent
    says: The Old Town Inn is available for the updated dates. Sould i go ahead and book?
    size: 5
    examples:
      - The Old Town Inn is available for the updated dates. Sould i go ahead and book?
  the_hotel_is_called_old_town_inn:
    role: agent
    says: The hotel is called 'Old Town Inn'.
    size: 5
    examples:
      - The hotel is called 'Old Town Inn'.
      - The hotel is called 'Shadyside Inn'.
      - The hotel is called 'Hyatt Hotel'.
  wait:
    role: agent
    says: ''
    motion: wait
topics:
  rated:
    actions:
      - goodbye_2
      - i_am_sorry_i_don_t_quite_understand
      - the_old_town_inn_has_an_average_rating
      - the_shadyside_inn_has_an_average_rating_2
      - the_shadyside_inn_has_an_average_rating
      - the_old_town_inn_has_an_average_rating_3
      - the_hyatt_hotel_has_an_average_rating_2
      - the_hyatt_hotel_has_an_average_rating
      - the_shadyside_inn_has_an_average_rating_3
      - the_hilton_hotel_has_an_average_rating_2
      - the_hilton_hotel_has_an_average_rating_4
      - the_hilton_hotel_has_an_average_rating_5
      - the_hyatt_hotel_has_an_average_rating_3
      - the_old_town_inn_has_an_average_rating_5
      - the_hyatt_has_a_rating
      - the_hyatt_in_the_east_is_rated
      - thank_you_for_your_help_goodbye
      - what_s_it_s_rating
      - thanks_so_much
      - no_thanks_goodbye
      - okay_thanks_for_your_help
      - rating_of_hilton_hotel_in_the_center_part
      - the_hyatt_hotel_has_an_average_rating_4
      - can_i_get_the_rating_of_the_shadyside
      - what_s_the_rating_for_the_hilton
      - what_about_the_one_in_the_east
      - can_you_tell_me_the_rating
      - what_can_you_tell_me_about_the_old
      - the_hilton_hotel_has_an_average_rating_3
      - what_about_the_rating_of_the_hilton_hotel
      - my_partner_is_not_a_fan
      - thanks_for_all_the_help_that_s_all
      - no_that_s_all_i_needed
      - what_is_the_rating_of_the_hyatt_hotel
      - the_shadyside_inn_has_an_average_rating_5
      - my_partner_doesn_t_like_the_franchise
      - i_just_remembered_my_friend_stayed
      - the_shadyside_inn_has_an_average_rating_4
      - the_old_town_inn_is_in_the_moderate
      - what_is_the_rating_of_old_town_inn
      - the_old_town_inn_has_an_average_rating_2
      - please_compare_the_rating_of_the_shadyside_inn
      - hi_what_is_the_rating_of_the_old
      - can_you_compare_the_shadyside_inn
      - what_is_the_rating_for_hyatt_hotel_near
      - the_hilton_hotel_has_an_average_rating
      - the_old_town_inn_has_an_average_rating_4
      - what_about_the_shadyside_inn_in_the_center
      - ah_i_just_remembered_west_is_a_bit
      - the_hyatt_hotel_has_an_average_rating_5
      - great_thanks_for_all_your_help
      - the_hotel_is_south
      - what_is_the_rating_of_the_shadyside_inn
      - hilton_hotel_near_the_east_part_of_town
      - i_want_to_know_the_rating
      - actually_my_wife_hates_old_town_inns_how
      - i_heard_the_west_part_of_town
      - what_about_in_the_north_i_hear
      - i_would_like_to_request_a_rating
      - north_part_of_town_is_noisy_what_about
      - my_partner_actually_doesn_t_like_hilton_what
      - thank_you_for_your_help
      - thanks_so_much_for_your_help
      - the_hyatt_hotel_in_the_west
      - that_sounds_fun_enjoy
      - is_there_a_shadyside_inn_in_the_east
      - i_just_remembered_that_the_west_part
      - now_can_you_get_the_rating
      - there_are_a_lot_of_great_amenities
      - the_hyatt_hotel_in_the_center_of_town
    triggers:
      - goodbye_2
      - the_old_town_inn_has_an_average_rating
      - i_am_sorry_i_don_t_quite_understand
      - the_shadyside_inn_has_an_average_rating
      - the_shadyside_inn_has_an_average_rating_2
      - the_hilton_hotel_has_an_average_rating
      - the_old_town_inn_has_an_average_rating_2
      - the_old_town_inn_has_an_average_rating_3
      - the_hilton_hotel_has_an_average_rating_2
      - the_hyatt_hotel_has_an_average_rating
      - the_old_town_inn_has_an_average_rating_4
      - the_shadyside_inn_has_an_average_rating_3
      - the_hilton_hotel_has_an_average_rating_3
      - the_hyatt_hotel_has_an_average_rating_2
      - the_shadyside_inn_has_an_average_rating_4
      - the_hilton_hotel_has_an_average_rating_4
      - the_hyatt_hotel_has_an_average_rating_3
      - the_hyatt_hotel_has_an_average_rating_4
      - the_hilton_hotel_has_an_average_rating_5
      - the_hyatt_hotel_has_an_average_rating_5
      - the_old_town_inn_has_an_average_rating_5
      - the_shadyside_inn_has_an_average_rating_5
      - the_hyatt_has_a_rating
      - the_hyatt_in_the_east_is_rated
      - the_hotel_is_south
      - that_sounds_fun_enjoy
      - the_old_town_inn_is_in_the_moderate
      - the_hyatt_hotel_in_the_center_of_town
      - the_hyatt_hotel_in_the_west
      - there_are_a_lot_of_great_amenities
  closing:
    actions:
      - ok_i_ve_successfully_completed_this_hotel
      - thank_you_and_goodbye
      - alright_the_old_town_inn_ticks_all
      - i_m_sorry_but_your_booking_request_failed
      - i_m_very_sorry_but_there_is_no_2
      - alright_the_hyatt_hotel_ticks_all
      - alright_the_hilton_hotel_ticks_all
      - i_m_very_sorry_but_there_is_no_3
      - i_m_very_sorry_but_there_is_no_4
      - is_there_anything_else_i_can
      - i_am_sorry_i_don_t_quite_understand_2
      - unfortunately_there_are_no_hotels_that_match
      - do_you_have_any_special_requests_2
      - would_you_like_to_try_a_different_hotel
      - actually_it_was_an_old_town
      - that_s_okay_thanks_for_trying_goodbye
      - thank
      - yes_please
      - nope_thank
      - ok_thanks_anyway
      - thank_you_so_much
      - yes_i_would_like_two_beds_please
      - no_2
      - may_23rd
      - i_m_very_sorry_but_there_is_no
      - starting_on_may_6th_to_the_29th
      - alright_the_shadyside_inn_ticks_all
      - yes_go_ahead
      - 'yes'
      - goodbye
      - i_would_like_to_request_extra_towels_please
      - 'no'
      - no_that_will_be_all
      - ok_thats_fine_goodbye
      - sure_it_s_mark
      - no_thank_you_goodbye
      - thanks_and_goodbye
      - yes_please_book
      - i_would_love_to_have_a_balcony_please
      - thats_okay_thanks_anyway_goodbye
      - no_thank_you_have_a_nice_day
      - ben_you_know_what_i_just_remembered
      - thanks_have_a_good_day
      - there_is_this_great_travel_blog
      - well_now_i_just_got_a_text
      - i_ve_changed_my_mind_and_want
      - i_would_like_to_change_my_reservation
      - yes_i_don_t_really_want_to_go
      - i_want_to_stay_at_the_hilton_instead
      - no_omg_i_just_got_a_text
      - no_that_s_it_thanks
      - no_wait_i_remember_my_friend_stayed
      - ok_can_we_try_old_town_inn_instead
      - that_s_too_bad_i_don_t_even
      - wait_i_just_remembered_a_friend_recommended
      - my_name_is_angela_i_will
      - it_s_alright_i_read_on_a_blog
      - i_would_like_to_change
      - actually_i_need_to_change
      - actually_i_change_my_mind_i_want
      - ah_yes_from_may_14th_to_17th
      - sorry_i_changed_my_mind_get_me_hilton
      - actually_my_friend_recommended_the_hyatt_book
      - okay
      - may_30th
      - yeah_i_don_t_even_wanna_go
      - that_s_it_i_appreciate
      - thank_you_have_a_great_day
      - great_i_really_don_t_wont_to_go
      - that_s_too_bad_thanks_anyways
      - perfect_thanks
      - ok_then_nevermind_good_bye
      - the_room_is_available_would
      - hello_those_dates_are_available_shall_i_book
      - the_hyatt_is_available_then_should_i_book
      - you_re_welcome_can_i_help
      - the_old_town_inn_is_available
      - good_bye
    triggers:
      - well_now_i_just_got_a_text
      - no_omg_i_just_got_a_text
      - no_wait_i_remember_my_friend_stayed
      - ok_thanks_anyway
      - goodbye
      - 'yes'
      - great_i_really_don_t_wont_to_go
      - ok_can_we_try_old_town_inn_instead
      - actually_it_was_an_old_town
      - yeah_i_don_t_even_wanna_go
      - yes_go_ahead
      - thats_okay_thanks_anyway_goodbye
      - ok_then_nevermind_good_bye
      - thank_you_and_goodbye
      - ok_i_ve_successfully_completed_this_hotel
      - i_m_sorry_but_your_booking_request_failed
      - i_m_very_sorry_but_there_is_no
      - alright_the_old_town_inn_ticks_all
      - i_m_very_sorry_but_there_is_no_2
      - alright_the_hyatt_hotel_ticks_all
      - alright_the_hilton_hotel_ticks_all
      - alright_the_shadyside_inn_ticks_all
      - i_m_very_sorry_but_there_is_no_3
      - i_m_very_sorry_but_there_is_no_4
      - the_room_is_available_would
      - i_am_sorry_i_don_t_quite_understand_2
      - is_there_anything_else_i_can
      - unfortunately_there_are_no_hotels_that_match
      - your_request_has_been_submitted_successfully
      - your_request_has_been_submitted_successfully_2
      - do_you_have_any_special_requests_2
      - you_re_welcome_can_i_help
      - the_hyatt_is_available_then_should_i_book
      - your_request_has_been_submitted_successfully_4
      - would_you_like_to_try_a_different_hotel
      - good_bye
      - hello_those_dates_are_available_shall_i_book
      - the_old_town_inn_is_available
  opening:
    actions:
      - may_i_have_your_name_please
      - when_are_you_arriving
      - hello_how_can_i_help
      - what_hotel_would_you_like_to_stay
      - when_will_you_be_leaving_again
      - do_you_have_any_special_requests
      - ok_i_have_found_the_hilton_hotel_located
      - any_particular_location_you_would_like_to_stay
      - do_you_have_any_requests
      - hello
      - my_name_is_john
      - hi
      - i_need_to_reserve_a_room
      - i_d_like_to_book_a_room
      - i_d_like_to_reserve_a_room
      - i_need_to_make_a_reservation
      - hi_i_would_like_to_make_a_reservation
      - my_name_is_john_i_want_a_reservation
      - i_want_to_reserve_a_room
      - i_want_to_make_a_reservation_at_shadyside
      - i_want_to_book_a_room
      - hi_i_need_to_make_a_reservation
      - hi_i_need_a_hotel_reservation
      - hello_can_you_help_me_find_a_hotel
      - hi_can_you_help_me_reserve_a_room
      - hi_i_d_like_to_reserve_a_room
      - i_wanna_book_a_hotel_please
      - well_i_follow_this_dope_travel_blog
      - i_want_to_make_a_reservation_at_old
      - hello_my_name_is_angela_and_i_would
      - hi_i_need_a_room_at_the_hyatt
      - yo
      - hi_i_would_like_to_book_a_room
      - i_want_a_room_at_the_hilton
      - hey_i_need_a_rating_for_a_hotel
      - hi_i_need_to_find_a_moderate_hotel
      - may_5th_actually_a_friend_recommended
      - hi_what_is_your_name
      - do_you_have_any_other_requests
      - do_you_have_any_customer_requests
      - hello_can_i_have_your_name_please
      - start_and_end_dates
      - ok_i_have_found_the_shadyside_inn_located_6
      - the_hotel_is_called_old_town_inn
    triggers:
      - hello
      - hi_i_need_a_hotel_reservation
      - i_need_to_reserve_a_room
      - i_want_a_room_at_the_hilton
      - hello_can_you_help_me_find_a_hotel
      - hey_i_need_a_rating_for_a_hotel
      - yo
      - may_i_have_your_name_please
      - hello_how_can_i_help
      - when_are_you_arriving
      - what_hotel_would_you_like_to_stay
      - when_will_you_be_leaving_again
      - do_you_have_any_special_requests
      - any_particular_location_you_would_like_to_stay
      - ok_i_have_found_the_hilton_hotel_located
      - hello_can_i_have_your_name_please
      - do_you_have_any_requests
      - do_you_have_any_customer_requests
      - start_and_end_dates
      - do_you_have_any_other_requests
      - ok_i_have_found_the_shadyside_inn_located_6
      - hi_what_is_your_name
      - the_hotel_is_called_old_town_inn
  category:
    actions:
      - ok_i_have_found_the_hyatt_hotel_located_2
      - ok_i_have_found_the_hilton_hotel_located_2
      - ok_i_have_found_the_shadyside_inn_located_2
      - ok_i_have_found_the_shadyside_inn_located_8
      - ok_i_have_found_the_old_town_inn
      - ok_i_have_found_the_shadyside_inn_located_9
      - okay_great
      - okay_great_thanks_for_your_help
    triggers:
      - ok_i_have_found_the_hyatt_hotel_located_2
      - ok_i_have_found_the_hilton_hotel_located_2
      - ok_i_have_found_the_shadyside_inn_located_2
      - ok_i_have_found_the_old_town_inn
      - ok_i_have_found_the_shadyside_inn_located_8
      - ok_i_have_found_the_shadyside_inn_located_9
  door:
    actions:
      - at_what_hotel_are_you_currently_staying
      - at_what_time_would
      - could_i_get_your_name_please
      - right_please_let_us_know_your_request_now
      - i_am_sorry_to_inform
      - your_request_has_been_submitted_successfully_2
      - your_request_has_been_submitted_successfully
      - could_you_provide_your_room_number_please
      - your_request_has_been_submitted_successfully_3
      - your_request_has_been_submitted_successfully_4
      - i_need_to_make_a_service_request
      - i_am_at_the_hilton_in_room_301
      - i_d_like_to_order_a_medium_rare
      - the_ac_isn_t_working_in_my_room
      - i_would_like_to_make_a_service_request
      - i_need_more_towels_please
      - my_name_is_angela_and_i_am_staying
      - i_m_at_the_shadyside_inn_room_359
      - i_m_staying_in_room_450_at_old
      - 5_pm_please
      - i_would_like_to_order_a_cheeseburger_fries
      - hi_my_name_is_ben
      - old_town_inn_room_351
      - your_request_has_been_submitted_successfully_5
      - unfortunately_there_are_no_services_available
    triggers:
      - i_d_like_to_order_a_medium_rare
      - i_would_like_to_make_a_service_request
      - at_what_hotel_are_you_currently_staying
      - at_what_time_would
      - could_i_get_your_name_please
      - right_please_let_us_know_your_request_now
      - i_am_sorry_to_inform
      - could_you_provide_your_room_number_please
      - your_request_has_been_submitted_successfully_3
      - your_request_has_been_submitted_successfully_5
      - unfortunately_there_are_no_services_available
rules:
  - rule: IF customer hello THEN say hello_how_can_i_help
    support: 139
    probability: 0.9026
    source: compiled
    evidence:
      - star-7#0
      - star-35#0
      - star-68#0
  - rule: IF customer yes_i_don_t_really_want_to_go THEN say ok_i_ve_successfully_completed_this_hotel
    support: 25
    probability: 0.2101
    alternatives:
      is_there_anything_else_that_i_can: 0.1933
      thank_you_and_goodbye: 0.1681
      i_m_sorry_but_your_booking_request_failed: 0.1176
    source: compiled
    evidence:
      - star-584#5
      - star-587#6
      - star-594#6
  - rule: IF customer yes_i_don_t_really_want_to_go, after the_shadyside_inn_has_an_average_rating_4 THEN say is_there_anything_else_that_i_can
    support: 26
    probability: 0.4808
    alternatives:
      ok_i_ve_successfully_completed_this_hotel: 0.247
      would_you_like_to_search_for_any_more: 0.1249
    source: compiled
    evidence:
      - star-584#5
  - rule: IF customer yes_i_don_t_really_want_to_go, after i_m_very_sorry_but_there_is_no_4 THEN say thank_you_and_goodbye
    support: 34
    probability: 0.3085
    alternatives:
      is_there_anything_else_that_i_can: 0.1569
      i_am_sorry_i_don_t_quite_understand_2: 0.134
      alright_the_hilton_hotel_ticks_all: 0.1083
    source: compiled
    evidence:
      - star-587#6
      - star-958#6
      - star-1136#6
  - rule: IF customer yes_i_don_t_really_want_to_go, after when_are_you_arriving THEN say alright_the_hilton_hotel_ticks_all
    support: 27
    probability: 0.4036
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.1631
    source: compiled
    evidence:
      - star-594#6
      - star-1400#6
  - rule: IF customer yes_i_don_t_really_want_to_go, after ok_i_have_found_the_shadyside_inn_located_2 THEN say would_you_like_to_search_for_any_more
    support: 8
    probability: 0.4378
    alternatives:
      is_there_anything_else_that_i_can: 0.3105
    source: compiled
    evidence:
      - star-652#5
  - rule: IF customer yes_i_don_t_really_want_to_go, after i_m_very_sorry_but_there_is_no_2 THEN say is_there_anything_else_that_i_can
    support: 41
    probability: 0.3744
    alternatives:
      thank_you_and_goodbye: 0.2812
    source: compiled
    evidence:
      - star-675#6
      - star-1134#8
      - star-1163#6
  - rule: IF customer yes_i_don_t_really_want_to_go, after ok_i_ve_successfully_completed_this_hotel THEN say thank_you_and_goodbye
    support: 67
    probability: 0.3991
    alternatives:
      is_there_anything_else_that_i_can: 0.1818
      ok_i_ve_successfully_completed_this_hotel: 0.1202
    source: compiled
    evidence:
      - star-716#6
      - star-859#6
      - star-978#6
  - rule: IF customer yes_i_don_t_really_want_to_go, after the_hyatt_hotel_has_an_average_rating_4 THEN say is_there_anything_else_that_i_can
    support: 25
    probability: 0.4443
    alternatives:
      unfortunately_there_are_no_hotels_that_match: 0.1956
      would_you_like_to_search_for_any_more: 0.1463
    source: compiled
    evidence:
      - star-740#5
  - rule: IF customer yes_i_don_t_really_want_to_go, after i_m_very_sorry_but_there_is_no_3 THEN say is_there_anything_else_that_i_can
    support: 35
    probability: 0.3565
    alternatives:
      i_am_sorry_i_don_t_quite_understand_2: 0.143
      thank_you_and_goodbye: 0.1427
      is_there_anything_else_i_can: 0.1004
    source: compiled
    evidence:
      - star-763#6
      - star-772#6
      - star-787#6
  - rule: IF customer yes_i_don_t_really_want_to_go, after ok_i_have_found_the_hyatt_hotel_located_7 THEN say would_you_like_to_search_for_any_more
    support: 7
    probability: 0.2838
    alternatives:
      unfortunately_there_are_no_hotels_that_match: 0.258
      is_there_anything_else_that_i_can: 0.1935
    source: compiled
    evidence:
      - star-855#5
  - rule: IF customer yes_i_don_t_really_want_to_go, after i_m_sorry_but_your_booking_request_failed THEN say thank_you_and_goodbye
    support: 47
    probability: 0.3446
    alternatives:
      i_m_sorry_but_your_booking_request_failed: 0.2056
      ok_i_ve_successfully_completed_this_hotel: 0.1255
      is_there_anything_else_that_i_can: 0.1202
    source: compiled
    evidence:
      - star-1021#6
      - star-1891#6
      - star-3876#6
  - rule: IF customer yes_i_don_t_really_want_to_go, after i_m_very_sorry_but_there_is_no THEN say is_there_anything_else_that_i_can
    support: 44
    probability: 0.3111
    alternatives:
      thank_you_and_goodbye: 0.2518
      ok_i_ve_successfully_completed_this_hotel: 0.1307
    source: compiled
    evidence:
      - star-1483#6
      - star-1486#6
      - star-1778#6
  - rule: IF customer yes_i_don_t_really_want_to_go, after ok_i_have_found_the_old_town_inn_2 THEN say is_there_anything_else_i_can
    support: 3
    probability: 0.3315
    alternatives:
      would_you_like_to_search_for_any_more: 0.2596
      is_there_anything_else_that_i_can: 0.2324
    source: compiled
    evidence:
      - star-2277#5
  - rule: IF customer yes_i_don_t_really_want_to_go, after ok_i_have_found_the_hyatt_hotel_located_5 THEN say is_there_anything_else_that_i_can
    support: 27
    probability: 0.4488
    alternatives:
      would_you_like_to_search_for_any_more: 0.2636
      is_there_anything_else_i_can: 0.1655
    source: compiled
    evidence:
      - star-2565#5
  - rule: IF customer yes_i_don_t_really_want_to_go, after ok_i_have_found_the_shadyside_inn_located_3 THEN say would_you_like_to_search_for_any_more
    support: 8
    probability: 0.4879
    alternatives:
      is_there_anything_else_that_i_can: 0.2085
    source: compiled
    evidence:
      - star-3756#5
  - rule: IF customer yes_i_don_t_really_want_to_go, after ok_i_have_found_the_shadyside_inn_located_8 THEN say would_you_like_to_search_for_any_more
    support: 7
    probability: 0.4311
    alternatives:
      ok_i_ve_successfully_completed_this_hotel: 0.1086
      is_there_anything_else_that_i_can: 0.1009
    source: compiled
    evidence:
      - star-4026#5
  - rule: IF customer yes_i_don_t_really_want_to_go, after ok_i_have_found_the_shadyside_inn_located_6 THEN say would_you_like_to_search_for_any_more
    support: 8
    probability: 0.5788
    source: compiled
    evidence:
      - star-4040#5
  - rule: IF customer yes_i_don_t_really_want_to_go, after the_shadyside_inn_has_an_average_rating_5 THEN say would_you_like_to_search_for_any_more
    support: 8
    probability: 0.3463
    alternatives:
      is_there_anything_else_i_can: 0.2367
      is_there_anything_else_that_i_can: 0.2285
    source: compiled
    evidence:
      - star-4314#5
  - rule: IF customer yes_i_don_t_really_want_to_go, topic opening THEN say may_i_have_your_name_please
    support: 7
    probability: 0.1994
    alternatives:
      when_are_you_arriving: 0.1882
      what_hotel_would_you_like_to_stay: 0.1465
      do_you_have_any_special_requests: 0.1134
    source: compiled
    evidence:
      - star-812#6
      - star-1400#5
      - star-3151#6
  - rule: IF customer there_is_this_great_travel_blog THEN say is_there_anything_else_that_i_can
    support: 20
    probability: 0.2299
    alternatives:
      alright_the_hyatt_hotel_ticks_all: 0.1839
    source: compiled
    evidence:
      - star-583#5
      - star-587#4
      - star-651#4
  - rule: IF customer there_is_this_great_travel_blog, after alright_the_hyatt_hotel_ticks_all THEN say alright_the_hyatt_hotel_ticks_all
    support: 30
    probability: 0.2528
    alternatives:
      ok_i_ve_successfully_completed_this_hotel: 0.2086
      i_am_sorry_i_don_t_quite_understand_2: 0.1374
      i_m_sorry_but_your_booking_request_failed: 0.1119
    source: compiled
    evidence:
      - star-583#5
      - star-716#4
      - star-1108#4
  - rule: IF customer there_is_this_great_travel_blog, after alright_the_hilton_hotel_ticks_all THEN say i_m_sorry_but_your_booking_request_failed
    support: 18
    probability: 0.2667
    alternatives:
      the_room_is_available_would: 0.2025
      alright_the_hilton_hotel_ticks_all: 0.1631
      is_there_anything_else_that_i_can: 0.1431
    source: compiled
    evidence:
      - star-587#4
      - star-958#4
      - star-971#4
  - rule: IF customer there_is_this_great_travel_blog, after ok_i_ve_successfully_completed_this_hotel THEN say ok_i_ve_successfully_completed_this_hotel
    support: 20
    probability: 0.2516
    alternatives:
      i_am_sorry_i_don_t_quite_understand_2: 0.1731
      is_there_anything_else_that_i_can: 0.1542
      thank_you_and_goodbye: 0.1082
    source: compiled
    evidence:
      - star-651#4
      - star-1021#4
      - star-1147#4
  - rule: IF customer there_is_this_great_travel_blog, after alright_the_old_town_inn_ticks_all THEN say ok_i_ve_successfully_completed_this_hotel
    support: 29
    probability: 0.2453
    alternatives:
      i_m_sorry_but_your_booking_request_failed: 0.1763
      alright_the_old_town_inn_ticks_all: 0.1392
      is_there_anything_else_that_i_can: 0.1245
    source: compiled
    evidence:
      - star-663#4
      - star-1800#4
      - star-2064#4
  - rule: IF customer there_is_this_great_travel_blog, after alright_the_shadyside_inn_ticks_all THEN say alright_the_shadyside_inn_ticks_all
    support: 31
    probability: 0.3222
    alternatives:
      i_m_sorry_but_your_booking_request_failed: 0.1905
      ok_i_ve_successfully_completed_this_hotel: 0.1716
      that_sounds_fun_enjoy: 0.1079
    source: compiled
    evidence:
      - star-772#4
      - star-1277#4
      - star-1794#4
  - rule: IF customer there_is_this_great_travel_blog, after what_hotel_would_you_like_to_stay THEN say when_are_you_arriving
    support: 28
    probability: 0.4507
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.1573
    source: compiled
    evidence:
      - star-989#4
      - star-1418#4
  - rule: IF customer there_is_this_great_travel_blog, after may_i_have_your_name_please THEN say alright_the_hyatt_hotel_ticks_all
    support: 59
    probability: 0.4093
    alternatives:
      what_hotel_would_you_like_to_stay: 0.1681
      when_are_you_arriving: 0.1415
    source: compiled
    evidence:
      - star-1196#4
  - rule: IF customer there_is_this_great_travel_blog, after when_will_you_be_leaving_again THEN say alright_the_hyatt_hotel_ticks_all
    support: 22
    probability: 0.2042
    alternatives:
      the_room_is_available_would: 0.2034
      do_you_have_any_special_requests: 0.1451
      hi_what_is_your_name: 0.1191
    source: compiled
    evidence:
      - star-1308#4
      - star-1378#4
      - star-2414#5
  - rule: IF customer there_is_this_great_travel_blog, after the_hyatt_is_available_then_should_i_book THEN say alright_the_shadyside_inn_ticks_all
    support: 17
    probability: 0.3938
    alternatives:
      do_you_have_any_special_requests_2: 0.1989
      ok_i_ve_successfully_completed_this_hotel: 0.1527
    source: compiled
    evidence:
      - star-2742#6
  - rule: IF customer there_is_this_great_travel_blog, after when_are_you_arriving THEN say when_will_you_be_leaving_again
    support: 27
    probability: 0.3654
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.1703
    source: compiled
    evidence:
      - star-3142#4
      - star-3876#4
      - star-4778#4
  - rule: IF customer there_is_this_great_travel_blog, topic opening THEN say may_i_have_your_name_please
    support: 8
    probability: 0.1554
    alternatives:
      when_are_you_arriving: 0.1549
      what_hotel_would_you_like_to_stay: 0.1191
    source: compiled
    evidence:
      - star-925#4
      - star-989#4
      - star-1308#4
  - rule: IF customer well_now_i_just_got_a_text THEN say i_m_very_sorry_but_there_is_no_2
    support: 16
    probability: 0.3404
    alternatives:
      alright_the_shadyside_inn_ticks_all: 0.3191
      ok_i_ve_successfully_completed_this_hotel: 0.1915
    source: compiled
    evidence:
      - star-583#6
      - star-651#5
      - star-716#5
  - rule: IF customer well_now_i_just_got_a_text, after is_there_anything_else_that_i_can THEN say alright_the_hilton_hotel_ticks_all
    support: 28
    probability: 0.3404
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.335
      ok_i_ve_successfully_completed_this_hotel: 0.1865
    source: compiled
    evidence:
      - star-651#5
      - star-859#5
      - star-958#5
  - rule: IF customer well_now_i_just_got_a_text, after ok_i_ve_successfully_completed_this_hotel THEN say ok_i_ve_successfully_completed_this_hotel
    support: 23
    probability: 0.4341
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2168
      alright_the_old_town_inn_ticks_all: 0.1414
    source: compiled
    evidence:
      - star-716#5
      - star-2785#5
  - rule: IF customer well_now_i_just_got_a_text, after alright_the_shadyside_inn_ticks_all THEN say i_m_very_sorry_but_there_is_no_3
    support: 23
    probability: 0.3599
    alternatives:
      ok_i_ve_successfully_completed_this_hotel: 0.3183
      alright_the_old_town_inn_ticks_all: 0.2092
    source: compiled
    evidence:
      - star-772#5
      - star-1277#5
      - star-2984#5
  - rule: IF customer well_now_i_just_got_a_text, after i_m_sorry_but_your_booking_request_failed THEN say i_m_very_sorry_but_there_is_no_3
    support: 25
    probability: 0.3344
    alternatives:
      alright_the_hyatt_hotel_ticks_all: 0.2689
      ok_i_ve_successfully_completed_this_hotel: 0.1597
      unfortunately_there_are_no_hotels_that_match: 0.1311
    source: compiled
    evidence:
      - star-965#5
      - star-1247#5
      - star-2141#5
  - rule: IF customer well_now_i_just_got_a_text, after alright_the_hilton_hotel_ticks_all THEN say ok_i_ve_successfully_completed_this_hotel
    support: 28
    probability: 0.3903
    alternatives:
      alright_the_hilton_hotel_ticks_all: 0.3024
      i_m_very_sorry_but_there_is_no: 0.1705
      i_m_sorry_but_your_booking_request_failed: 0.1281
    source: compiled
    evidence:
      - star-1289#5
      - star-4827#5
  - rule: IF customer well_now_i_just_got_a_text, after is_there_anything_else_i_can THEN say ok_i_ve_successfully_completed_this_hotel
    support: 10
    probability: 0.4235
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.3003
      i_m_very_sorry_but_there_is_no: 0.1895
    source: compiled
    evidence:
      - star-1477#5
  - rule: IF customer well_now_i_just_got_a_text, after the_hyatt_is_available_then_should_i_book THEN say alright_the_old_town_inn_ticks_all
    support: 16
    probability: 0.5434
    alternatives:
      ok_i_ve_successfully_completed_this_hotel: 0.2726
    source: compiled
    evidence:
      - star-1769#5
  - rule: IF customer well_now_i_just_got_a_text, after what_hotel_would_you_like_to_stay THEN say i_m_very_sorry_but_there_is_no
    support: 21
    probability: 0.3495
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.282
      ok_i_ve_successfully_completed_this_hotel: 0.1843
    source: compiled
    evidence:
      - star-1853#5
      - star-3572#5
  - rule: IF customer well_now_i_just_got_a_text, after i_m_very_sorry_but_there_is_no THEN say alright_the_old_town_inn_ticks_all
    support: 30
    probability: 0.5116
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.3194
    source: compiled
    evidence:
      - star-2040#5
  - rule: IF customer well_now_i_just_got_a_text, topic opening THEN say may_i_have_your_name_please
    support: 9
    probability: 0.166
    alternatives:
      when_are_you_arriving: 0.1526
      what_hotel_would_you_like_to_stay: 0.1122
    source: compiled
    evidence:
      - star-729#5
      - star-812#5
      - star-1343#5
  - rule: IF customer yes_please THEN say ok_i_ve_successfully_completed_this_hotel
    support: 24
    probability: 0.5854
    alternatives:
      i_m_sorry_but_your_booking_request_failed: 0.2927
    source: compiled
    evidence:
      - star-70#4
      - star-226#5
      - star-399#4
  - rule: IF customer yes_please, after at_what_time_would THEN say your_request_has_been_submitted_successfully
    support: 18
    probability: 0.8403
    alternatives:
      unfortunately_there_are_no_services_available: 0.1077
    source: compiled
    evidence:
      - star-70#4
      - star-535#5
      - star-2635#3
  - rule: IF customer yes_please, after is_there_anything_else_that_i_can THEN say the_hyatt_hotel_has_an_average_rating_3
    support: 71
    probability: 0.3164
    alternatives:
      ok_i_ve_successfully_completed_this_hotel: 0.2681
      i_m_sorry_but_your_booking_request_failed: 0.2169
    source: compiled
    evidence:
      - star-1375#6
      - star-1996#1
  - rule: IF customer no THEN say i_m_very_sorry_but_there_is_no
    support: 9
    probability: 0.2368
    alternatives:
      thank_you_and_goodbye: 0.2105
      goodbye_2: 0.1316
      is_there_anything_else_that_i_can: 0.1053
    source: compiled
    evidence:
      - star-35#5
      - star-115#6
      - star-194#5
  - rule: IF customer no, after i_am_sorry_i_don_t_quite_understand THEN say would_you_like_to_try_a_different_hotel
    support: 3
    probability: 0.5111
    alternatives:
      goodbye_2: 0.1234
      ok_i_have_found_the_hyatt_hotel_located: 0.1084
    source: compiled
    evidence:
      - star-35#5
  - rule: IF customer no, after is_there_anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 65
    probability: 0.51
    alternatives:
      goodbye_2: 0.3078
    source: compiled
    evidence:
      - star-194#5
      - star-289#7
      - star-763#7
  - rule: IF customer no, after i_am_sorry_to_inform THEN say would_you_like_to_try_a_different_hotel
    support: 3
    probability: 0.567
    alternatives:
      is_there_anything_else_that_i_can: 0.1697
      thank_you_and_goodbye: 0.156
    source: compiled
    evidence:
      - star-434#5
      - star-2954#7
  - rule: IF customer no, after the_shadyside_inn_has_an_average_rating_2 THEN say is_there_anything_else_that_i_can
    support: 12
    probability: 0.3777
    alternatives:
      goodbye_2: 0.3587
    source: compiled
    evidence:
      - star-1802#7
  - rule: IF customer no, after do_you_have_any_preferences_ratingwise THEN say ok_i_have_found_the_hyatt_hotel_located_6
    support: 7
    probability: 0.6147
    source: compiled
    evidence:
      - star-1871#2
  - rule: IF customer no, after ok_i_have_found_the_hyatt_hotel_located_4 THEN say ok_i_have_found_the_hilton_hotel_located_6
    support: 10
    probability: 0.5442
    alternatives:
      goodbye_2: 0.1149
      is_there_anything_else_that_i_can: 0.101
    source: compiled
    evidence:
      - star-2684#1
  - rule: IF customer no, after any_particular_location_you_would_like_to_stay THEN say ok_i_have_found_the_shadyside_inn_located_6
    support: 3
    probability: 0.4155
    alternatives:
      ok_i_have_found_the_shadyside_inn_located: 0.3801
    source: compiled
    evidence:
      - star-2732#2
      - star-3220#2
  - rule: IF customer no, after unfortunately_there_are_no_hotels_that_match THEN say thank_you_and_goodbye
    support: 12
    probability: 0.3987
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2484
      unfortunately_there_are_no_hotels_that_match: 0.122
    source: compiled
    evidence:
      - star-2984#7
  - rule: IF customer no, after i_m_sorry_but_your_booking_request_failed THEN say thank_you_and_goodbye
    support: 36
    probability: 0.4769
    alternatives:
      unfortunately_there_are_no_hotels_that_match: 0.1673
      i_m_very_sorry_but_there_is_no: 0.15
      is_there_anything_else_that_i_can: 0.1031
    source: compiled
    evidence:
      - star-3077#5
      - star-3241#2
  - rule: IF customer no, after i_m_very_sorry_but_there_is_no_2 THEN say would_you_like_to_try_a_different_hotel
    support: 3
    probability: 0.2603
    alternatives:
      thank_you_and_goodbye: 0.2352
      i_m_very_sorry_but_there_is_no: 0.2319
      is_there_anything_else_that_i_can: 0.1604
    source: compiled
    evidence:
      - star-3899#2
  - rule: IF customer no, after what_price_range_are_you_looking THEN say ok_i_have_found_the_old_town_inn_2
    support: 8
    probability: 0.6198
    source: compiled
    evidence:
      - star-4089#4
  - rule: IF customer no, after would_you_like_to_search_for_any_more THEN say goodbye_2
    support: 18
    probability: 0.5179
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.2637
    source: compiled
    evidence:
      - star-4235#2
  - rule: IF customer no, after is_there_anything_else_i_can THEN say thank_you_and_goodbye
    support: 11
    probability: 0.4583
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.173
      i_m_very_sorry_but_there_is_no: 0.1149
    source: compiled
    evidence:
      - star-4869#6
  - rule: IF customer no, topic rated THEN say goodbye_2
    support: 14
    probability: 0.1274
    source: compiled
    evidence:
      - star-998#8
      - star-1141#4
      - star-1303#1
  - rule: IF customer no, topic closing THEN say thank_you_and_goodbye
    support: 15
    probability: 0.1175
    source: compiled
    evidence:
      - star-35#5
      - star-115#6
      - star-194#5
  - rule: IF customer thank THEN say is_there_anything_else_that_i_can
    support: 12
    probability: 0.3529
    alternatives:
      thank_you_and_goodbye: 0.3235
      goodbye_2: 0.2059
    source: compiled
    evidence:
      - star-68#4
      - star-160#5
      - star-216#5
  - rule: IF customer thank, after your_request_has_been_submitted_successfully_5 THEN say thank_you_and_goodbye
    support: 13
    probability: 0.4447
    alternatives:
      is_there_anything_else_that_i_can: 0.4032
    source: compiled
    evidence:
      - star-160#5
      - star-2626#3
  - rule: IF customer thank, after your_request_has_been_submitted_successfully_3 THEN say thank_you_and_goodbye
    support: 14
    probability: 0.6184
    alternatives:
      is_there_anything_else_that_i_can: 0.2541
    source: compiled
    evidence:
      - star-216#5
  - rule: IF customer thank, after ok_i_ve_successfully_completed_this_hotel THEN say thank_you_and_goodbye
    support: 60
    probability: 0.6387
    alternatives:
      is_there_anything_else_that_i_can: 0.1381
    source: compiled
    evidence:
      - star-456#6
      - star-461#5
      - star-1277#9
  - rule: IF customer thank, after your_request_has_been_submitted_successfully THEN say thank_you_and_goodbye
    support: 13
    probability: 0.4992
    alternatives:
      is_there_anything_else_that_i_can: 0.425
    source: compiled
    evidence:
      - star-537#5
      - star-544#5
  - rule: IF customer thank, after your_request_has_been_submitted_successfully_2 THEN say thank_you_and_goodbye
    support: 16
    probability: 0.6142
    alternatives:
      is_there_anything_else_that_i_can: 0.3305
    source: compiled
    evidence:
      - star-539#5
      - star-3656#6
  - rule: IF customer thank, after the_old_town_inn_has_an_average_rating_2 THEN say goodbye_2
    support: 12
    probability: 0.5202
    alternatives:
      is_there_anything_else_that_i_can: 0.3628
    source: compiled
    evidence:
      - star-1362#1
      - star-2494#7
  - rule: IF customer thank, after the_shadyside_inn_has_an_average_rating_4 THEN say goodbye_2
    support: 9
    probability: 0.4151
    alternatives:
      is_there_anything_else_that_i_can: 0.4006
    source: compiled
    evidence:
      - star-1362#7
  - rule: IF customer thank, after the_hyatt_hotel_has_an_average_rating_3 THEN say goodbye_2
    support: 10
    probability: 0.4887
    alternatives:
      is_there_anything_else_that_i_can: 0.375
    source: compiled
    evidence:
      - star-2481#5
  - rule: IF customer thank, after ok_i_have_found_the_shadyside_inn_located_2 THEN say goodbye_2
    support: 8
    probability: 0.4285
    alternatives:
      is_there_anything_else_that_i_can: 0.3312
      would_you_like_to_search_for_any_more: 0.108
    source: compiled
    evidence:
      - star-3484#1
  - rule: IF customer thank, after alright_the_old_town_inn_ticks_all THEN say ok_i_ve_successfully_completed_this_hotel
    support: 23
    probability: 0.3993
    alternatives:
      i_m_sorry_but_your_booking_request_failed: 0.1187
      do_you_have_any_special_requests_2: 0.1155
      you_re_welcome_can_i_help: 0.1155
    source: compiled
    evidence:
      - star-3572#2
      - star-4069#3
  - rule: IF customer thank, after i_am_sorry_i_don_t_quite_understand THEN say goodbye_2
    support: 9
    probability: 0.4551
    alternatives:
      is_there_anything_else_that_i_can: 0.3482
    source: compiled
    evidence:
      - star-4079#4
  - rule: IF customer thank, topic rated THEN say goodbye_2
    support: 21
    probability: 0.5304
    alternatives:
      is_there_anything_else_that_i_can: 0.389
    source: compiled
    evidence:
      - star-1362#1
      - star-1362#7
      - star-1874#1
  - rule: IF customer thank, topic closing THEN say thank_you_and_goodbye
    support: 24
    probability: 0.2279
    alternatives:
      is_there_anything_else_that_i_can: 0.1109
    source: compiled
    evidence:
      - star-160#5
      - star-216#5
      - star-456#6
  - rule: IF customer what_about_the_old_town_inn THEN say the_old_town_inn_has_an_average_rating
    support: 15
    probability: 0.5
    alternatives:
      ok_i_have_found_the_shadyside_inn_located_3: 0.2
      alright_the_old_town_inn_ticks_all: 0.1667
    source: compiled
    evidence:
      - star-127#3
      - star-692#2
      - star-746#4
  - rule: IF customer what_about_the_old_town_inn, after the_hyatt_hotel_has_an_average_rating_4 THEN say the_old_town_inn_has_an_average_rating_3
    support: 19
    probability: 0.62
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.2022
    source: compiled
    evidence:
      - star-998#4
  - rule: IF customer what_about_the_old_town_inn, after do_you_have_any_customer_requests THEN say alright_the_old_town_inn_ticks_all
    support: 10
    probability: 0.7154
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1103
    source: compiled
    evidence:
      - star-1134#3
  - rule: IF customer what_about_the_old_town_inn, after the_hilton_hotel_has_an_average_rating THEN say the_old_town_inn_has_an_average_rating_4
    support: 26
    probability: 0.715
    source: compiled
    evidence:
      - star-1228#4
      - star-1303#4
  - rule: IF customer what_about_the_old_town_inn, after would_you_like_to_search_for_any_more THEN say the_old_town_inn_has_an_average_rating_4
    support: 33
    probability: 0.3457
    alternatives:
      ok_i_have_found_the_old_town_inn_2: 0.3188
      ok_i_have_found_the_shadyside_inn_located_9: 0.2102
    source: compiled
    evidence:
      - star-1471#7
      - star-2684#6
      - star-4003#2
  - rule: IF customer what_about_the_old_town_inn, after the_hilton_hotel_has_an_average_rating_2 THEN say the_old_town_inn_has_an_average_rating_2
    support: 24
    probability: 0.7179
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1271
      is_there_anything_else_that_i_can: 0.1036
    source: compiled
    evidence:
      - star-1802#4
  - rule: IF customer what_about_the_old_town_inn, after ok_i_have_found_the_shadyside_inn_located_10 THEN say ok_i_have_found_the_shadyside_inn_located_5
    support: 6
    probability: 0.4498
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1913
      is_there_anything_else_that_i_can: 0.1
    source: compiled
    evidence:
      - star-2553#4
  - rule: IF customer what_about_the_old_town_inn, after i_m_very_sorry_but_there_is_no_2 THEN say alright_the_old_town_inn_ticks_all
    support: 12
    probability: 0.3622
    alternatives:
      is_there_anything_else_that_i_can: 0.3148
    source: compiled
    evidence:
      - star-2673#3
  - rule: IF customer what_about_the_old_town_inn, after at_what_hotel_are_you_currently_staying THEN say at_what_time_would
    support: 9
    probability: 0.4064
    alternatives:
      could_i_get_your_name_please: 0.4059
    source: compiled
    evidence:
      - star-2807#3
      - star-2901#5
  - rule: IF customer what_about_the_old_town_inn, after the_hyatt_hotel_has_an_average_rating_3 THEN say the_old_town_inn_has_an_average_rating_3
    support: 23
    probability: 0.8245
    source: compiled
    evidence:
      - star-3517#4
  - rule: IF customer what_about_the_old_town_inn, after ok_i_have_found_the_hyatt_hotel_located THEN say ok_i_have_found_the_shadyside_inn_located_3
    support: 10
    probability: 0.4557
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.3384
    source: compiled
    evidence:
      - star-3756#4
  - rule: IF customer what_about_the_old_town_inn, after i_m_very_sorry_but_there_is_no_3 THEN say alright_the_old_town_inn_ticks_all
    support: 13
    probability: 0.5244
    alternatives:
      is_there_anything_else_that_i_can: 0.2494
    source: compiled
    evidence:
      - star-4144#2
      - star-4178#3
  - rule: IF customer what_about_the_old_town_inn, after the_old_town_inn_has_an_average_rating THEN say the_old_town_inn_has_an_average_rating_5
    support: 32
    probability: 0.8007
    source: compiled
    evidence:
      - star-4300#3
  - rule: IF customer what_about_the_old_town_inn, after is_there_anything_else_that_i_can THEN say the_old_town_inn_has_an_average_rating_4
    support: 85
    probability: 0.6607
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1153
    source: compiled
    evidence:
      - star-4387#2
  - rule: IF customer what_about_the_old_town_inn, after ok_i_have_found_the_shadyside_inn_located_3 THEN say ok_i_have_found_the_shadyside_inn_located_3
    support: 9
    probability: 0.6282
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1419
    source: compiled
    evidence:
      - star-4476#4
  - rule: IF customer what_about_the_old_town_inn, after ok_i_have_found_the_hilton_hotel_located_5 THEN say ok_i_have_found_the_shadyside_inn_located_4
    support: 7
    probability: 0.3855
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.281
      the_old_town_inn_has_an_average_rating: 0.2245
    source: compiled
    evidence:
      - star-4766#4
  - rule: IF customer what_about_the_old_town_inn, topic closing THEN say alright_the_old_town_inn_ticks_all
    support: 9
    probability: 0.1506
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.1457
      alright_the_shadyside_inn_ticks_all: 0.1081
      i_m_very_sorry_but_there_is_no_3: 0.1056
    source: compiled
    evidence:
      - star-1126#7
      - star-1134#3
      - star-2673#3
  - rule: IF customer what_about_the_old_town_inn, topic category THEN say ok_i_have_found_the_shadyside_inn_located_2
    support: 7
    probability: 0.1799
    alternatives:
      ok_i_have_found_the_hilton_hotel_located_2: 0.1655
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1433
      ok_i_have_found_the_shadyside_inn_located_9: 0.1351
    source: compiled
    evidence:
      - star-692#2
      - star-1471#7
      - star-2553#4
  - rule: IF customer what_about_the_old_town_inn, topic door THEN say at_what_time_would
    support: 3
    probability: 0.3027
    alternatives:
      could_i_get_your_name_please: 0.2665
      right_please_let_us_know_your_request_now: 0.2526
      could_you_provide_your_room_number_please: 0.1656
    source: compiled
    evidence:
      - star-2807#3
      - star-2901#5
  - rule: IF customer oh_i_remebered_a_friend_stayed THEN say the_hyatt_hotel_has_an_average_rating
    support: 6
    probability: 0.75
    alternatives:
      ok_i_have_found_the_shadyside_inn_located_10: 0.25
    source: compiled
    evidence:
      - star-1101#6
      - star-1150#7
      - star-2565#6
  - rule: IF customer oh_i_remebered_a_friend_stayed, after goodbye_2 THEN say the_old_town_inn_has_an_average_rating_5
    support: 13
    probability: 0.9
    source: compiled
    evidence:
      - star-1101#6
  - rule: IF customer oh_i_remebered_a_friend_stayed, after is_there_anything_else_that_i_can THEN say the_old_town_inn_has_an_average_rating_2
    support: 76
    probability: 0.5926
    alternatives:
      ok_i_have_found_the_shadyside_inn_located_10: 0.1659
      the_hyatt_in_the_east_is_rated: 0.1119
    source: compiled
    evidence:
      - star-2565#6
      - star-3010#6
      - star-3779#7
  - rule: IF customer oh_i_remebered_a_friend_stayed, after is_there_anything_else_i_can THEN say the_old_town_inn_has_an_average_rating_2
    support: 9
    probability: 0.5804
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.2793
    source: compiled
    evidence:
      - star-3189#6
  - rule: IF customer oh_i_remebered_a_friend_stayed, after you_re_welcome_can_i_help THEN say the_shadyside_inn_has_an_average_rating
    support: 7
    probability: 0.6775
    alternatives:
      is_there_anything_else_that_i_can: 0.1032
    source: compiled
    evidence:
      - star-3989#6
  - rule: IF customer oh_i_remebered_a_friend_stayed, after ok_i_have_found_the_hilton_hotel_located_4 THEN say ok_i_have_found_the_shadyside_inn_located_10
    support: 4
    probability: 0.6146
    alternatives:
      is_there_anything_else_that_i_can: 0.1567
      the_old_town_inn_has_an_average_rating: 0.1272
    source: compiled
    evidence:
      - star-4166#6
  - rule: IF customer what_is_the_rating_of_the_shadyside_inn THEN say the_old_town_inn_has_an_average_rating
    support: 12
    probability: 0.5455
    alternatives:
      ok_i_have_found_the_shadyside_inn_located_4: 0.2727
      ok_i_have_found_the_hilton_hotel_located: 0.1818
    source: compiled
    evidence:
      - star-626#6
      - star-855#2
      - star-1273#4
  - rule: IF customer what_is_the_rating_of_the_shadyside_inn, after is_there_anything_else_that_i_can THEN say the_old_town_inn_has_an_average_rating_3
    support: 81
    probability: 0.6294
    alternatives:
      ok_i_have_found_the_shadyside_inn_located_4: 0.2647
    source: compiled
    evidence:
      - star-626#6
      - star-855#2
      - star-2563#2
  - rule: IF customer what_is_the_rating_of_the_shadyside_inn, after the_shadyside_inn_has_an_average_rating_3 THEN say the_old_town_inn_has_an_average_rating_5
    support: 21
    probability: 0.9119
    source: compiled
    evidence:
      - star-1273#4
      - star-2065#2
  - rule: IF customer what_is_the_rating_of_the_shadyside_inn, after any_particular_location_you_would_like_to_stay THEN say ok_i_have_found_the_hilton_hotel_located
    support: 6
    probability: 0.4922
    alternatives:
      the_hyatt_hotel_has_an_average_rating_3: 0.1864
      the_hotel_is_called_old_town_inn: 0.176
      ok_i_have_found_the_hyatt_hotel_located: 0.1374
    source: compiled
    evidence:
      - star-2074#2
      - star-2421#3
  - rule: IF customer what_is_the_rating_of_the_shadyside_inn, after i_am_sorry_i_don_t_quite_understand THEN say the_shadyside_inn_has_an_average_rating_4
    support: 23
    probability: 0.5512
    alternatives:
      ok_i_have_found_the_hilton_hotel_located: 0.2286
      ok_i_have_found_the_hyatt_hotel_located: 0.1827
    source: compiled
    evidence:
      - star-2494#4
  - rule: IF customer what_is_the_rating_of_the_shadyside_inn, after would_you_like_to_search_for_any_more THEN say ok_i_have_found_the_shadyside_inn_located_4
    support: 18
    probability: 0.416
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.4096
      ok_i_have_found_the_hilton_hotel_located: 0.1309
    source: compiled
    evidence:
      - star-3192#4
  - rule: IF customer what_is_the_rating_of_the_shadyside_inn, after the_hyatt_is_available_then_should_i_book THEN say the_hyatt_is_available_then_should_i_book
    support: 2
    probability: 0.7555
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1502
    source: compiled
    evidence:
      - star-3389#4
  - rule: IF customer what_is_the_rating_of_the_shadyside_inn, after goodbye_2 THEN say the_shadyside_inn_has_an_average_rating_2
    support: 19
    probability: 0.4997
    alternatives:
      ok_i_have_found_the_hilton_hotel_located: 0.297
      yes_what_dates_do_you_want_to_book: 0.1732
    source: compiled
    evidence:
      - star-3484#2
  - rule: IF customer what_is_the_rating_of_the_shadyside_inn, after hello_how_can_i_help THEN say ok_i_have_found_the_hilton_hotel_located
    support: 8
    probability: 0.494
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.2985
    source: compiled
    evidence:
      - star-3756#1
  - rule: IF customer what_is_the_rating_of_the_shadyside_inn, after ok_i_have_found_the_old_town_inn_2 THEN say ok_i_have_found_the_hilton_hotel_located
    support: 5
    probability: 0.8405
    source: compiled
    evidence:
      - star-4003#3
  - rule: IF customer what_is_the_rating_of_the_shadyside_inn, after ok_i_have_found_the_hilton_hotel_located THEN say ok_i_have_found_the_shadyside_inn_located_4
    support: 11
    probability: 0.7042
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.22
    source: compiled
    evidence:
      - star-4003#4
  - rule: IF customer what_is_the_rating_of_the_shadyside_inn, after the_hilton_hotel_has_an_average_rating_4 THEN say the_hilton_hotel_has_an_average_rating_4
    support: 24
    probability: 0.766
    alternatives:
      the_hyatt_is_available_then_should_i_book: 0.1812
    source: compiled
    evidence:
      - star-4133#2
  - rule: IF customer what_is_the_rating_of_the_shadyside_inn, after the_old_town_inn_has_an_average_rating THEN say the_shadyside_inn_has_an_average_rating
    support: 29
    probability: 0.8806
    source: compiled
    evidence:
      - star-4387#4
  - rule: IF customer what_is_the_rating_of_the_shadyside_inn, topic opening THEN say ok_i_have_found_the_hilton_hotel_located
    support: 9
    probability: 0.2006
    alternatives:
      when_are_you_arriving: 0.1597
      any_particular_location_you_would_like_to_stay: 0.1053
    source: compiled
    evidence:
      - star-2074#2
      - star-3756#1
      - star-3865#0
  - rule: IF customer i_read_in_a_blog_the_west THEN say the_hilton_hotel_has_an_average_rating_3
    support: 13
    probability: 0.619
    alternatives:
      ok_i_have_found_the_hilton_hotel_located_4: 0.2857
    source: compiled
    evidence:
      - star-711#3
      - star-812#4
      - star-840#3
  - rule: IF customer i_read_in_a_blog_the_west, after the_shadyside_inn_has_an_average_rating_3 THEN say the_shadyside_inn_has_an_average_rating
    support: 21
    probability: 0.6376
    alternatives:
      the_hyatt_hotel_in_the_center_of_town: 0.1683
      i_am_sorry_i_don_t_quite_understand: 0.152
    source: compiled
    evidence:
      - star-711#3
      - star-2494#3
      - star-2782#3
  - rule: IF customer i_read_in_a_blog_the_west, after when_are_you_arriving THEN say when_will_you_be_leaving_again
    support: 27
    probability: 0.6331
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.1241
    source: compiled
    evidence:
      - star-812#4
  - rule: IF customer i_read_in_a_blog_the_west, after the_hilton_hotel_has_an_average_rating THEN say the_hilton_hotel_has_an_average_rating
    support: 24
    probability: 0.7862
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1123
    source: compiled
    evidence:
      - star-840#3
      - star-1303#3
  - rule: IF customer i_read_in_a_blog_the_west, after ok_i_have_found_the_hyatt_hotel_located_4 THEN say ok_i_have_found_the_hilton_hotel_located_4
    support: 12
    probability: 0.7259
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.212
    source: compiled
    evidence:
      - star-1126#3
  - rule: IF customer i_read_in_a_blog_the_west, after alright_the_old_town_inn_ticks_all THEN say you_re_welcome_can_i_help
    support: 2
    probability: 0.3139
    alternatives:
      alright_the_hilton_hotel_ticks_all: 0.3135
    source: compiled
    evidence:
      - star-1134#4
      - star-1153#4
      - star-1483#4
  - rule: IF customer i_read_in_a_blog_the_west, after the_hilton_hotel_has_an_average_rating_4 THEN say the_hilton_hotel_has_an_average_rating_5
    support: 25
    probability: 0.9261
    source: compiled
    evidence:
      - star-1141#3
  - rule: IF customer i_read_in_a_blog_the_west, after the_old_town_inn_has_an_average_rating_4 THEN say the_old_town_inn_has_an_average_rating_5
    support: 22
    probability: 0.8912
    source: compiled
    evidence:
      - star-1301#3
  - rule: IF customer i_read_in_a_blog_the_west, after the_hyatt_hotel_has_an_average_rating_5 THEN say the_hyatt_hotel_has_an_average_rating
    support: 21
    probability: 0.6056
    alternatives:
      the_hyatt_hotel_in_the_center_of_town: 0.3341
    source: compiled
    evidence:
      - star-1407#3
      - star-2179#3
  - rule: IF customer i_read_in_a_blog_the_west, after yes_2 THEN say the_hyatt_hotel_has_an_average_rating_3
    support: 15
    probability: 0.6251
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.203
    source: compiled
    evidence:
      - star-1994#4
  - rule: IF customer i_read_in_a_blog_the_west, after ok_i_have_found_the_hyatt_hotel_located_6 THEN say ok_i_have_found_the_hilton_hotel_located_5
    support: 8
    probability: 0.4566
    alternatives:
      ok_i_have_found_the_hilton_hotel_located: 0.2396
      the_old_town_inn_has_an_average_rating: 0.1722
    source: compiled
    evidence:
      - star-2803#3
      - star-3170#3
  - rule: IF customer i_read_in_a_blog_the_west, after ok_i_have_found_the_shadyside_inn_located_5 THEN say ok_i_have_found_the_shadyside_inn_located_7
    support: 8
    probability: 0.7487
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1188
    source: compiled
    evidence:
      - star-3621#3
  - rule: IF customer i_read_in_a_blog_the_west, after the_old_town_inn_has_an_average_rating_5 THEN say the_old_town_inn_has_an_average_rating_5
    support: 21
    probability: 0.7963
    source: compiled
    evidence:
      - star-3802#3
  - rule: IF customer i_read_in_a_blog_the_west, after ok_i_have_found_the_shadyside_inn_located_7 THEN say ok_i_have_found_the_shadyside_inn_located
    support: 9
    probability: 0.6905
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1584
    source: compiled
    evidence:
      - star-3865#3
  - rule: IF customer i_read_in_a_blog_the_west, topic closing THEN say alright_the_hyatt_hotel_ticks_all
    support: 3
    probability: 0.0988
    source: compiled
    evidence:
      - star-1134#4
      - star-1153#4
      - star-1483#4
  - rule: IF customer no_omg_i_just_got_a_text THEN say alright_the_hilton_hotel_ticks_all
    support: 11
    probability: 0.4783
    alternatives:
      i_m_very_sorry_but_there_is_no_4: 0.4348
    source: compiled
    evidence:
      - star-594#5
      - star-975#5
      - star-1032#3
  - rule: IF customer no_omg_i_just_got_a_text, after is_there_anything_else_that_i_can THEN say i_m_very_sorry_but_there_is_no_3
    support: 28
    probability: 0.3734
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.2188
      the_hilton_hotel_has_an_average_rating: 0.1452
    source: compiled
    evidence:
      - star-594#5
      - star-1186#7
      - star-1234#6
  - rule: IF customer no_omg_i_just_got_a_text, after alright_the_hyatt_hotel_ticks_all THEN say i_m_very_sorry_but_there_is_no_2
    support: 22
    probability: 0.3688
    alternatives:
      alright_the_hyatt_hotel_ticks_all: 0.3546
      ok_i_ve_successfully_completed_this_hotel: 0.113
    source: compiled
    evidence:
      - star-1196#5
      - star-1378#5
      - star-3812#5
  - rule: IF customer no_omg_i_just_got_a_text, after do_you_have_any_customer_requests THEN say alright_the_shadyside_inn_ticks_all
    support: 16
    probability: 0.675
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2892
    source: compiled
    evidence:
      - star-1451#5
  - rule: IF customer no_omg_i_just_got_a_text, after you_re_welcome_can_i_help THEN say i_m_very_sorry_but_there_is_no
    support: 11
    probability: 0.6436
    alternatives:
      ok_i_ve_successfully_completed_this_hotel: 0.1151
    source: compiled
    evidence:
      - star-1483#5
  - rule: IF customer no_omg_i_just_got_a_text, after ok_i_ve_successfully_completed_this_hotel THEN say i_m_very_sorry_but_there_is_no_2
    support: 15
    probability: 0.247
    alternatives:
      ok_i_ve_successfully_completed_this_hotel: 0.2453
      alright_the_old_town_inn_ticks_all: 0.2025
      i_am_sorry_i_don_t_quite_understand_2: 0.1117
    source: compiled
    evidence:
      - star-1892#5
      - star-2665#5
  - rule: IF customer no_omg_i_just_got_a_text, after is_there_anything_else_i_can THEN say alright_the_old_town_inn_ticks_all
    support: 12
    probability: 0.4915
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2164
      ok_i_ve_successfully_completed_this_hotel: 0.143
    source: compiled
    evidence:
      - star-4628#5
  - rule: IF customer no_omg_i_just_got_a_text, topic closing THEN say i_m_very_sorry_but_there_is_no_2
    support: 10
    probability: 0.0913
    source: compiled
    evidence:
      - star-975#5
      - star-1032#3
      - star-1163#5
  - rule: IF customer mark THEN say alright_the_hilton_hotel_ticks_all
    support: 7
    probability: 0.25
    alternatives:
      at_what_hotel_are_you_currently_staying: 0.1786
      when_are_you_arriving: 0.1786
      what_hotel_would_you_like_to_stay: 0.1429
    source: compiled
    evidence:
      - star-220#2
      - star-262#2
      - star-434#4
  - rule: IF customer mark, after may_i_have_your_name_please THEN say when_are_you_arriving
    support: 40
    probability: 0.2519
    alternatives:
      alright_the_hilton_hotel_ticks_all: 0.2468
      what_hotel_would_you_like_to_stay: 0.2168
      i_m_very_sorry_but_there_is_no: 0.1178
    source: compiled
    evidence:
      - star-220#2
      - star-461#2
      - star-594#2
  - rule: IF customer mark, after could_i_get_your_name_please THEN say at_what_hotel_are_you_currently_staying
    support: 14
    probability: 0.5503
    alternatives:
      i_am_sorry_to_inform: 0.1629
      unfortunately_there_are_no_services_available: 0.1003
    source: compiled
    evidence:
      - star-262#2
      - star-434#4
      - star-544#4
  - rule: IF customer mark, topic door THEN say at_what_hotel_are_you_currently_staying
    support: 9
    probability: 0.2016
    alternatives:
      at_what_time_would: 0.1093
      right_please_let_us_know_your_request_now: 0.1064
      your_request_has_been_submitted_successfully: 0.1007
    source: compiled
    evidence:
      - star-262#2
      - star-434#4
      - star-544#4
  - rule: IF customer hi THEN say hello_how_can_i_help
    support: 25
    probability: 1.0
    source: compiled
    evidence:
      - star-75#0
      - star-129#0
      - star-232#0
  - rule: IF customer hi_i_need_to_make_a_reservation THEN say may_i_have_your_name_please
    support: 16
    probability: 0.6667
    alternatives:
      when_are_you_arriving: 0.25
    source: compiled
    evidence:
      - star-364#1
      - star-456#1
      - star-965#0
  - rule: IF customer i_would_like_to_request_extra_towels_please THEN say alright_the_old_town_inn_ticks_all
    support: 10
    probability: 0.5882
    alternatives:
      i_m_very_sorry_but_there_is_no_2: 0.2353
      i_m_sorry_but_your_booking_request_failed: 0.1765
    source: compiled
    evidence:
      - star-190#4
      - star-194#3
      - star-232#4
  - rule: IF customer i_would_like_to_request_extra_towels_please, after when_will_you_be_leaving_again THEN say alright_the_shadyside_inn_ticks_all
    support: 16
    probability: 0.3631
    alternatives:
      i_m_very_sorry_but_there_is_no_2: 0.2007
      unfortunately_there_are_no_hotels_that_match: 0.1542
      the_room_is_available_would: 0.1013
    source: compiled
    evidence:
      - star-232#4
      - star-3697#2
      - star-4589#5
  - rule: IF customer i_would_like_to_request_extra_towels_please, after alright_the_hilton_hotel_ticks_all THEN say alright_the_hyatt_hotel_ticks_all
    support: 26
    probability: 0.38
    alternatives:
      i_m_sorry_but_your_booking_request_failed: 0.2571
      is_there_anything_else_i_can: 0.1135
    source: compiled
    evidence:
      - star-1477#4
      - star-2508#2
  - rule: IF customer i_would_like_to_request_extra_towels_please, after may_i_have_your_name_please THEN say alright_the_hilton_hotel_ticks_all
    support: 52
    probability: 0.6385
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.1767
    source: compiled
    evidence:
      - star-1778#1
      - star-4470#3
  - rule: IF customer i_would_like_to_request_extra_towels_please, after alright_the_old_town_inn_ticks_all THEN say i_m_sorry_but_your_booking_request_failed
    support: 16
    probability: 0.3755
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.291
      ok_i_ve_successfully_completed_this_hotel: 0.1088
    source: compiled
    evidence:
      - star-2625#1
  - rule: IF customer i_want_to_reserve_a_room THEN say may_i_have_your_name_please
    support: 18
    probability: 0.5625
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.1562
      i_m_very_sorry_but_there_is_no_3: 0.125
    source: compiled
    evidence:
      - star-129#1
      - star-362#1
      - star-471#1
  - rule: IF customer what_about_the_one_in_the_east THEN say the_hilton_hotel_has_an_average_rating_4
    support: 22
    probability: 0.6471
    alternatives:
      ok_i_have_found_the_shadyside_inn_located_3: 0.1176
    source: compiled
    evidence:
      - star-626#2
      - star-626#3
      - star-690#1
  - rule: IF customer what_about_the_one_in_the_east, after the_hilton_hotel_has_an_average_rating_2 THEN say the_hilton_hotel_has_an_average_rating_5
    support: 31
    probability: 0.8067
    source: compiled
    evidence:
      - star-626#2
  - rule: IF customer what_about_the_one_in_the_east, after the_hilton_hotel_has_an_average_rating_5 THEN say the_hilton_hotel_has_an_average_rating_2
    support: 28
    probability: 0.866
    source: compiled
    evidence:
      - star-626#3
      - star-4278#2
  - rule: IF customer what_about_the_one_in_the_east, after ok_i_have_found_the_shadyside_inn_located_7 THEN say ok_i_have_found_the_shadyside_inn_located_3
    support: 7
    probability: 0.4801
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.2898
      the_old_town_inn_has_an_average_rating: 0.1312
    source: compiled
    evidence:
      - star-690#1
  - rule: IF customer what_about_the_one_in_the_east, after ok_i_have_found_the_shadyside_inn_located_8 THEN say ok_i_have_found_the_shadyside_inn_located_2
    support: 4
    probability: 0.4462
    alternatives:
      ok_i_have_found_the_shadyside_inn_located: 0.2585
      i_am_sorry_i_don_t_quite_understand: 0.1178
      the_old_town_inn_has_an_average_rating: 0.1111
    source: compiled
    evidence:
      - star-690#3
      - star-2203#3
  - rule: IF customer what_about_the_one_in_the_east, after the_old_town_inn_has_an_average_rating_4 THEN say the_old_town_inn_has_an_average_rating_2
    support: 31
    probability: 0.8978
    source: compiled
    evidence:
      - star-754#3
  - rule: IF customer what_about_the_one_in_the_east, after ok_i_have_found_the_hilton_hotel_located_4 THEN say ok_i_have_found_the_hilton_hotel_located
    support: 2
    probability: 0.447
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.2945
      the_old_town_inn_has_an_average_rating: 0.1296
    source: compiled
    evidence:
      - star-760#4
  - rule: IF customer what_about_the_one_in_the_east, after i_m_very_sorry_but_there_is_no_4 THEN say alright_the_hyatt_hotel_ticks_all
    support: 11
    probability: 0.305
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.1977
      the_old_town_inn_has_an_average_rating: 0.1939
      is_there_anything_else_that_i_can: 0.1748
    source: compiled
    evidence:
      - star-843#6
  - rule: IF customer what_about_the_one_in_the_east, after ok_i_have_found_the_shadyside_inn_located_4 THEN say ok_i_have_found_the_shadyside_inn_located_3
    support: 6
    probability: 0.4148
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.164
      i_am_sorry_i_don_t_quite_understand: 0.1513
      the_old_town_inn_has_an_average_rating: 0.1426
    source: compiled
    evidence:
      - star-855#3
  - rule: IF customer what_about_the_one_in_the_east, after is_there_anything_else_that_i_can THEN say the_hyatt_hotel_has_an_average_rating_5
    support: 90
    probability: 0.8167
    source: compiled
    evidence:
      - star-879#6
      - star-1407#6
      - star-1863#2
  - rule: IF customer what_about_the_one_in_the_east, after the_old_town_inn_has_an_average_rating THEN say the_old_town_inn_has_an_average_rating_5
    support: 39
    probability: 0.8411
    source: compiled
    evidence:
      - star-897#2
  - rule: IF customer what_about_the_one_in_the_east, after the_hotel_is_south THEN say the_old_town_inn_has_an_average_rating
    support: 26
    probability: 0.8157
    source: compiled
    evidence:
      - star-974#3
  - rule: IF customer what_about_the_one_in_the_east, after the_hyatt_hotel_has_an_average_rating_5 THEN say the_hyatt_hotel_has_an_average_rating_4
    support: 30
    probability: 0.743
    alternatives:
      the_hyatt_hotel_in_the_center_of_town: 0.1886
    source: compiled
    evidence:
      - star-998#3
  - rule: IF customer what_about_the_one_in_the_east, after the_old_town_inn_has_an_average_rating_5 THEN say the_old_town_inn_has_an_average_rating
    support: 29
    probability: 0.7726
    alternatives:
      ok_i_have_found_the_hilton_hotel_located_2: 0.1244
    source: compiled
    evidence:
      - star-1112#1
      - star-1127#4
      - star-2005#4
  - rule: IF customer what_about_the_one_in_the_east, after alright_the_hyatt_hotel_ticks_all THEN say alright_the_hyatt_hotel_ticks_all
    support: 18
    probability: 0.3715
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2374
      yes_2: 0.1607
    source: compiled
    evidence:
      - star-1134#6
  - rule: IF customer what_about_the_one_in_the_east, after i_m_very_sorry_but_there_is_no_2 THEN say i_m_very_sorry_but_there_is_no_2
    support: 15
    probability: 0.2764
    alternatives:
      yes_2: 0.249
      is_there_anything_else_that_i_can: 0.1625
      the_old_town_inn_has_an_average_rating: 0.1186
    source: compiled
    evidence:
      - star-1167#4
  - rule: IF customer what_about_the_one_in_the_east, after the_shadyside_inn_has_an_average_rating_2 THEN say the_shadyside_inn_has_an_average_rating_5
    support: 32
    probability: 0.8135
    source: compiled
    evidence:
      - star-1186#3
  - rule: IF customer what_about_the_one_in_the_east, after ok_i_have_found_the_hyatt_hotel_located_5 THEN say ok_i_have_found_the_hilton_hotel_located
    support: 2
    probability: 0.3897
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.2778
      ok_i_have_found_the_hyatt_hotel_located: 0.1715
    source: compiled
    evidence:
      - star-1438#2
  - rule: IF customer what_about_the_one_in_the_east, after ok_i_have_found_the_hilton_hotel_located THEN say the_shadyside_inn_has_an_average_rating_2
    support: 23
    probability: 0.3834
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.3101
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1573
    source: compiled
    evidence:
      - star-1456#2
  - rule: IF customer what_about_the_one_in_the_east, after the_shadyside_inn_has_an_average_rating_4 THEN say the_hyatt_hotel_has_an_average_rating
    support: 29
    probability: 0.9006
    source: compiled
    evidence:
      - star-1456#4
      - star-4476#2
      - star-4632#3
  - rule: IF customer what_about_the_one_in_the_east, after any_particular_location_you_would_like_to_stay THEN say the_shadyside_inn_has_an_average_rating_5
    support: 25
    probability: 0.3728
    alternatives:
      ok_i_have_found_the_hilton_hotel_located: 0.3234
      ok_i_have_found_the_old_town_inn_2: 0.2302
    source: compiled
    evidence:
      - star-2005#1
      - star-4378#2
  - rule: IF customer what_about_the_one_in_the_east, after the_shadyside_inn_has_an_average_rating_5 THEN say the_shadyside_inn_has_an_average_rating
    support: 27
    probability: 0.8406
    source: compiled
    evidence:
      - star-4378#3
  - rule: IF customer what_about_the_one_in_the_east, topic closing THEN say i_m_very_sorry_but_there_is_no_2
    support: 4
    probability: 0.1195
    alternatives:
      alright_the_hyatt_hotel_ticks_all: 0.1177
      i_m_very_sorry_but_there_is_no: 0.115
      alright_the_old_town_inn_ticks_all: 0.1087
    source: compiled
    evidence:
      - star-843#6
      - star-1134#6
      - star-1167#4
  - rule: IF customer what_about_the_one_in_the_east, topic category THEN say ok_i_have_found_the_hilton_hotel_located_2
    support: 6
    probability: 0.184
    alternatives:
      ok_i_have_found_the_shadyside_inn_located_2: 0.179
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1654
      ok_i_have_found_the_shadyside_inn_located_9: 0.1233
    source: compiled
    evidence:
      - star-690#3
      - star-855#3
      - star-2005#4
  - rule: IF customer hyatt THEN say i_m_very_sorry_but_there_is_no_2
    support: 5
    probability: 0.2083
    alternatives:
      when_are_you_arriving: 0.2083
      alright_the_hyatt_hotel_ticks_all: 0.1667
      ok_i_have_found_the_hilton_hotel_located_6: 0.1667
    source: compiled
    evidence:
      - star-190#2
      - star-430#3
      - star-539#2
  - rule: IF customer hyatt, after what_hotel_would_you_like_to_stay THEN say when_are_you_arriving
    support: 27
    probability: 0.5232
    source: compiled
    evidence:
      - star-190#2
      - star-430#3
      - star-927#1
  - rule: IF customer hyatt, after at_what_hotel_are_you_currently_staying THEN say at_what_time_would
    support: 9
    probability: 0.5095
    alternatives:
      could_i_get_your_name_please: 0.2585
    source: compiled
    evidence:
      - star-539#2
      - star-2823#1
      - star-3765#2
  - rule: IF customer hyatt, after do_you_have_any_customer_requests THEN say do_you_have_any_customer_requests
    support: 3
    probability: 0.3524
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.3196
      i_m_very_sorry_but_there_is_no: 0.2128
    source: compiled
    evidence:
      - star-675#4
  - rule: IF customer hyatt, after the_shadyside_inn_has_an_average_rating_3 THEN say the_hyatt_hotel_has_an_average_rating_4
    support: 12
    probability: 0.3698
    alternatives:
      the_hotel_is_south: 0.3568
    source: compiled
    evidence:
      - star-740#4
  - rule: IF customer hyatt, after would_you_like_to_search_for_any_more THEN say ok_i_have_found_the_hyatt_hotel_located
    support: 16
    probability: 0.3313
    alternatives:
      yes_2: 0.2276
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1496
      the_hyatt_has_a_rating: 0.1179
    source: compiled
    evidence:
      - star-855#6
      - star-2684#3
  - rule: IF customer hyatt, after ok_i_have_found_the_shadyside_inn_located_9 THEN say ok_i_have_found_the_hilton_hotel_located_2
    support: 3
    probability: 0.3353
    alternatives:
      the_hyatt_has_a_rating: 0.3178
      ok_i_have_found_the_hyatt_hotel_located: 0.1268
    source: compiled
    evidence:
      - star-1096#4
  - rule: IF customer hyatt, after alright_the_shadyside_inn_ticks_all THEN say alright_the_hyatt_hotel_ticks_all
    support: 21
    probability: 0.4802
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2767
      yes_2: 0.1147
    source: compiled
    evidence:
      - star-1891#3
  - rule: IF customer hyatt, after i_m_very_sorry_but_there_is_no THEN say alright_the_hyatt_hotel_ticks_all
    support: 19
    probability: 0.4079
    alternatives:
      i_m_very_sorry_but_there_is_no_2: 0.3671
    source: compiled
    evidence:
      - star-2082#2
      - star-4716#3
  - rule: IF customer hyatt, after ok_i_have_found_the_hyatt_hotel_located_5 THEN say ok_i_have_found_the_hyatt_hotel_located_5
    support: 5
    probability: 0.4777
    source: compiled
    evidence:
      - star-2565#4
  - rule: IF customer hyatt, after when_are_you_arriving THEN say do_you_have_any_special_requests
    support: 16
    probability: 0.3349
    alternatives:
      when_are_you_arriving: 0.2918
      i_m_very_sorry_but_there_is_no: 0.1405
      alright_the_old_town_inn_ticks_all: 0.1309
    source: compiled
    evidence:
      - star-2820#1
  - rule: IF customer hyatt, after you_re_welcome_is_there_anything_else THEN say ok_i_have_found_the_hilton_hotel_located_6
    support: 6
    probability: 0.5148
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.1615
    source: compiled
    evidence:
      - star-3376#2
  - rule: IF customer hyatt, after what_price_range_are_you_looking THEN say ok_i_have_found_the_hyatt_hotel_located_7
    support: 8
    probability: 0.5566
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1464
    source: compiled
    evidence:
      - star-4343#1
  - rule: IF customer hyatt, topic rated THEN say the_old_town_inn_has_an_average_rating
    support: 3
    probability: 0.0454
    source: compiled
    evidence:
      - star-740#4
      - star-2565#4
      - star-3779#5
  - rule: IF customer hyatt, topic category THEN say ok_i_have_found_the_hyatt_hotel_located_2
    support: 3
    probability: 0.2074
    alternatives:
      ok_i_have_found_the_hilton_hotel_located_2: 0.2036
      ok_i_have_found_the_shadyside_inn_located_2: 0.1674
      ok_i_have_found_the_shadyside_inn_located_9: 0.1164
    source: compiled
    evidence:
      - star-855#6
      - star-1096#4
      - star-3376#2
  - rule: IF customer hyatt, topic door THEN say at_what_time_would
    support: 5
    probability: 0.1999
    alternatives:
      at_what_hotel_are_you_currently_staying: 0.174
      right_please_let_us_know_your_request_now: 0.1664
      could_i_get_your_name_please: 0.1489
    source: compiled
    evidence:
      - star-539#2
      - star-2823#1
      - star-3765#2
  - rule: IF customer what_about_the_rating_of_the_hilton_hotel THEN say the_hilton_hotel_has_an_average_rating
    support: 17
    probability: 0.4722
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_3: 0.3333
    source: compiled
    evidence:
      - star-652#1
      - star-652#2
      - star-699#3
  - rule: IF customer what_about_the_rating_of_the_hilton_hotel, after i_can_narrow_the_search_down_by_name THEN say ok_i_have_found_the_hyatt_hotel_located_3
    support: 22
    probability: 0.7444
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1327
    source: compiled
    evidence:
      - star-652#1
      - star-2369#1
  - rule: IF customer what_about_the_rating_of_the_hilton_hotel, after ok_i_have_found_the_hyatt_hotel_located_3 THEN say ok_i_have_found_the_hilton_hotel_located_4
    support: 13
    probability: 0.4614
    alternatives:
      ok_i_have_found_the_hilton_hotel_located: 0.2
      the_old_town_inn_has_an_average_rating_2: 0.1686
      is_there_anything_else_that_i_can: 0.1139
    source: compiled
    evidence:
      - star-652#2
      - star-699#4
      - star-766#6
  - rule: IF customer what_about_the_rating_of_the_hilton_hotel, after ok_i_have_found_the_hyatt_hotel_located_5 THEN say ok_i_have_found_the_hyatt_hotel_located_3
    support: 13
    probability: 0.4205
    alternatives:
      ok_i_have_found_the_hilton_hotel_located: 0.298
      the_old_town_inn_has_an_average_rating: 0.1447
      is_there_anything_else_that_i_can: 0.1003
    source: compiled
    evidence:
      - star-699#3
  - rule: IF customer what_about_the_rating_of_the_hilton_hotel, after ok_i_have_found_the_hyatt_hotel_located_9 THEN say ok_i_have_found_the_hyatt_hotel_located_6
    support: 13
    probability: 0.6312
    alternatives:
      the_old_town_inn_is_in_the_cheap: 0.2481
    source: compiled
    evidence:
      - star-766#4
      - star-3500#3
  - rule: IF customer what_about_the_rating_of_the_hilton_hotel, after is_there_anything_else_that_i_can THEN say the_hyatt_hotel_has_an_average_rating_3
    support: 84
    probability: 0.7457
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1615
    source: compiled
    evidence:
      - star-952#2
      - star-974#6
      - star-1043#6
  - rule: IF customer what_about_the_rating_of_the_hilton_hotel, after the_old_town_inn_has_an_average_rating_2 THEN say the_old_town_inn_has_an_average_rating_3
    support: 31
    probability: 0.7752
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1368
    source: compiled
    evidence:
      - star-1043#3
      - star-1279#3
  - rule: IF customer what_about_the_rating_of_the_hilton_hotel, after any_particular_location_you_would_like_to_stay THEN say ok_i_have_found_the_shadyside_inn_located_6
    support: 5
    probability: 0.3876
    alternatives:
      ok_i_have_found_the_hilton_hotel_located_6: 0.3494
      the_old_town_inn_has_an_average_rating: 0.1422
    source: compiled
    evidence:
      - star-1096#2
      - star-1471#2
  - rule: IF customer what_about_the_rating_of_the_hilton_hotel, after would_you_like_to_search_for_any_more THEN say the_old_town_inn_has_an_average_rating_2
    support: 35
    probability: 0.3329
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.2778
      ok_i_have_found_the_shadyside_inn_located_8: 0.1417
      what_price_range_are_you_looking: 0.1149
    source: compiled
    evidence:
      - star-1532#2
      - star-4379#2
  - rule: IF customer what_about_the_rating_of_the_hilton_hotel, after hello_how_can_i_help THEN say ok_i_have_found_the_shadyside_inn_located_6
    support: 7
    probability: 0.231
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.2117
      any_particular_location_you_would_like_to_stay: 0.1817
      what_price_range_are_you_looking: 0.1615
    source: compiled
    evidence:
      - star-2806#1
      - star-3220#1
      - star-3530#1
  - rule: IF customer what_about_the_rating_of_the_hilton_hotel, after ok_i_have_found_the_hyatt_hotel_located_4 THEN say ok_i_have_found_the_hyatt_hotel_located_6
    support: 18
    probability: 0.7862
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1534
    source: compiled
    evidence:
      - star-4158#2
  - rule: IF customer alexis THEN say when_are_you_arriving
    support: 7
    probability: 0.4118
    alternatives:
      alright_the_shadyside_inn_ticks_all: 0.2941
      i_m_very_sorry_but_there_is_no: 0.1765
      what_hotel_would_you_like_to_stay: 0.1176
    source: compiled
    evidence:
      - star-373#1
      - star-430#2
      - star-539#3
  - rule: IF customer alexis, after could_i_get_your_name_please THEN say could_you_provide_your_room_number_please
    support: 3
    probability: 0.5998
    alternatives:
      your_request_has_been_submitted_successfully: 0.2426
    source: compiled
    evidence:
      - star-539#3
      - star-3765#4
  - rule: IF customer okay_thanks_for_your_help THEN say goodbye_2
    support: 15
    probability: 0.5769
    alternatives:
      is_there_anything_else_that_i_can: 0.2308
      thank_you_and_goodbye: 0.1923
    source: compiled
    evidence:
      - star-129#4
      - star-430#7
      - star-650#7
  - rule: IF customer okay_thanks_for_your_help, after i_m_very_sorry_but_there_is_no THEN say is_there_anything_else_that_i_can
    support: 29
    probability: 0.6027
    alternatives:
      thank_you_and_goodbye: 0.3171
    source: compiled
    evidence:
      - star-129#4
  - rule: IF customer okay_thanks_for_your_help, after i_m_sorry_but_your_booking_request_failed THEN say thank_you_and_goodbye
    support: 32
    probability: 0.5749
    alternatives:
      is_there_anything_else_that_i_can: 0.2428
      unfortunately_there_are_no_hotels_that_match: 0.1361
    source: compiled
    evidence:
      - star-430#7
      - star-975#7
  - rule: IF customer okay_thanks_for_your_help, after i_m_very_sorry_but_there_is_no_4 THEN say thank_you_and_goodbye
    support: 20
    probability: 0.4846
    alternatives:
      is_there_anything_else_that_i_can: 0.4422
    source: compiled
    evidence:
      - star-1026#6
      - star-4050#2
  - rule: IF customer okay_thanks_for_your_help, after the_old_town_inn_has_an_average_rating_3 THEN say is_there_anything_else_that_i_can
    support: 11
    probability: 0.4874
    alternatives:
      goodbye_2: 0.4347
    source: compiled
    evidence:
      - star-1438#8
      - star-4133#7
  - rule: IF customer okay_thanks_for_your_help, topic closing THEN say thank_you_and_goodbye
    support: 20
    probability: 0.4525
    alternatives:
      is_there_anything_else_that_i_can: 0.1982
      good_bye: 0.1169
    source: compiled
    evidence:
      - star-129#4
      - star-430#7
      - star-975#7
  - rule: IF customer no_wait_i_remember_my_friend_stayed THEN say alright_the_hyatt_hotel_ticks_all
    support: 17
    probability: 0.425
    alternatives:
      i_m_very_sorry_but_there_is_no_3: 0.375
    source: compiled
    evidence:
      - star-583#4
      - star-641#4
      - star-716#3
  - rule: IF customer no_wait_i_remember_my_friend_stayed, after alright_the_hilton_hotel_ticks_all THEN say alright_the_shadyside_inn_ticks_all
    support: 32
    probability: 0.4348
    alternatives:
      i_m_very_sorry_but_there_is_no_3: 0.3317
      ok_i_ve_successfully_completed_this_hotel: 0.1257
      i_m_sorry_but_your_booking_request_failed: 0.1027
    source: compiled
    evidence:
      - star-641#4
      - star-791#3
      - star-1277#3
  - rule: IF customer no_wait_i_remember_my_friend_stayed, after i_m_very_sorry_but_there_is_no_4 THEN say alright_the_shadyside_inn_ticks_all
    support: 26
    probability: 0.5039
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.3388
    source: compiled
    evidence:
      - star-772#3
  - rule: IF customer no_wait_i_remember_my_friend_stayed, after alright_the_hyatt_hotel_ticks_all THEN say i_m_very_sorry_but_there_is_no
    support: 27
    probability: 0.3441
    alternatives:
      alright_the_hilton_hotel_ticks_all: 0.3393
      i_m_sorry_but_your_booking_request_failed: 0.1531
      ok_i_ve_successfully_completed_this_hotel: 0.1039
    source: compiled
    evidence:
      - star-787#3
      - star-2040#3
      - star-2871#4
  - rule: IF customer no_wait_i_remember_my_friend_stayed, after ok_i_ve_successfully_completed_this_hotel THEN say i_m_very_sorry_but_there_is_no_3
    support: 19
    probability: 0.2843
    alternatives:
      ok_i_ve_successfully_completed_this_hotel: 0.2801
      alright_the_old_town_inn_ticks_all: 0.1925
      i_m_sorry_but_your_booking_request_failed: 0.1206
    source: compiled
    evidence:
      - star-859#3
      - star-978#4
      - star-1021#3
  - rule: IF customer no_wait_i_remember_my_friend_stayed, after i_m_very_sorry_but_there_is_no_2 THEN say alright_the_hilton_hotel_ticks_all
    support: 23
    probability: 0.4418
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.4285
    source: compiled
    evidence:
      - star-965#3
      - star-4819#3
  - rule: IF customer no_wait_i_remember_my_friend_stayed, after i_am_sorry_i_don_t_quite_understand THEN say i_m_very_sorry_but_there_is_no_3
    support: 15
    probability: 0.5277
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.1356
    source: compiled
    evidence:
      - star-1247#3
  - rule: IF customer no_wait_i_remember_my_friend_stayed, after when_are_you_arriving THEN say when_will_you_be_leaving_again
    support: 28
    probability: 0.5677
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.2304
      i_m_very_sorry_but_there_is_no: 0.1784
    source: compiled
    evidence:
      - star-1343#4
      - star-3030#4
  - rule: IF customer no_wait_i_remember_my_friend_stayed, after i_m_sorry_but_your_booking_request_failed THEN say i_m_very_sorry_but_there_is_no_3
    support: 25
    probability: 0.3729
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.2401
      ok_i_ve_successfully_completed_this_hotel: 0.1639
      i_am_sorry_i_don_t_quite_understand_2: 0.1281
    source: compiled
    evidence:
      - star-1486#3
      - star-1778#3
      - star-3798#3
  - rule: IF customer no_wait_i_remember_my_friend_stayed, after is_there_anything_else_that_i_can THEN say i_m_very_sorry_but_there_is_no_2
    support: 33
    probability: 0.4701
    alternatives:
      alright_the_hyatt_hotel_ticks_all: 0.3739
    source: compiled
    evidence:
      - star-2674#3
      - star-3982#3
      - star-4045#3
  - rule: IF customer no_wait_i_remember_my_friend_stayed, after do_you_have_any_special_requests THEN say i_m_very_sorry_but_there_is_no
    support: 26
    probability: 0.5312
    alternatives:
      alright_the_shadyside_inn_ticks_all: 0.4572
    source: compiled
    evidence:
      - star-2984#4
      - star-4628#3
  - rule: IF customer no_wait_i_remember_my_friend_stayed, after do_you_have_any_other_requests THEN say i_m_very_sorry_but_there_is_no
    support: 19
    probability: 0.7706
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.1931
    source: compiled
    evidence:
      - star-3546#3
  - rule: IF customer no_wait_i_remember_my_friend_stayed, after i_m_very_sorry_but_there_is_no THEN say alright_the_hilton_hotel_ticks_all
    support: 32
    probability: 0.5869
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.3129
    source: compiled
    evidence:
      - star-3812#3
  - rule: IF customer ben THEN say what_hotel_would_you_like_to_stay
    support: 6
    probability: 0.25
    alternatives:
      alright_the_hyatt_hotel_ticks_all: 0.2083
      at_what_hotel_are_you_currently_staying: 0.1667
      i_m_very_sorry_but_there_is_no_2: 0.1667
    source: compiled
    evidence:
      - star-75#2
      - star-160#1
      - star-289#2
  - rule: IF customer ben, after could_i_get_your_name_please THEN say at_what_hotel_are_you_currently_staying
    support: 12
    probability: 0.7902
    alternatives:
      at_what_time_would: 0.1467
    source: compiled
    evidence:
      - star-160#1
      - star-289#2
      - star-1777#1
  - rule: IF customer ben, topic door THEN say at_what_hotel_are_you_currently_staying
    support: 8
    probability: 0.2303
    alternatives:
      at_what_time_would: 0.1467
      right_please_let_us_know_your_request_now: 0.1232
      your_request_has_been_submitted_successfully: 0.1031
    source: compiled
    evidence:
      - star-160#1
      - star-289#2
      - star-1777#1
  - rule: IF customer john THEN say what_hotel_would_you_like_to_stay
    support: 6
    probability: 0.3158
    alternatives:
      alright_the_hilton_hotel_ticks_all: 0.2105
      i_m_very_sorry_but_there_is_no_3: 0.2105
      when_are_you_arriving: 0.1579
    source: compiled
    evidence:
      - star-7#2
      - star-83#2
      - star-194#2
  - rule: IF customer can_you_tell_me_the_rating THEN say the_hilton_hotel_has_an_average_rating
    support: 21
    probability: 0.8077
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_8: 0.1154
    source: compiled
    evidence:
      - star-626#4
      - star-961#0
      - star-1101#0
  - rule: IF customer can_you_tell_me_the_rating, after the_hilton_hotel_has_an_average_rating_3 THEN say the_shadyside_inn_has_an_average_rating
    support: 31
    probability: 0.7572
    alternatives:
      the_hyatt_hotel_in_the_center_of_town: 0.167
    source: compiled
    evidence:
      - star-1101#4
  - rule: IF customer can_you_tell_me_the_rating, after i_can_narrow_the_search_down_by_name THEN say the_hilton_hotel_has_an_average_rating_2
    support: 24
    probability: 0.3724
    alternatives:
      ok_i_have_found_the_shadyside_inn_located_7: 0.3568
      name_location_cost_rating: 0.2071
    source: compiled
    evidence:
      - star-1126#1
      - star-4141#2
  - rule: IF customer can_you_tell_me_the_rating, after ok_i_have_found_the_hilton_hotel_located_5 THEN say ok_i_have_found_the_hilton_hotel_located_2
    support: 3
    probability: 0.4108
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.3536
      ok_i_have_found_the_hyatt_hotel_located: 0.175
    source: compiled
    evidence:
      - star-1188#2
  - rule: IF customer can_you_tell_me_the_rating, after hello_how_can_i_help THEN say the_hilton_hotel_has_an_average_rating_2
    support: 40
    probability: 0.5889
    alternatives:
      may_i_have_your_name_please: 0.1461
      ok_i_have_found_the_hyatt_hotel_located_8: 0.1052
    source: compiled
    evidence:
      - star-1236#1
      - star-3389#1
      - star-4278#1
  - rule: IF customer can_you_tell_me_the_rating, after the_shadyside_inn_has_an_average_rating_4 THEN say the_shadyside_inn_has_an_average_rating_4
    support: 30
    probability: 0.9175
    source: compiled
    evidence:
      - star-3016#1
  - rule: IF customer can_you_tell_me_the_rating, after the_shadyside_inn_has_an_average_rating THEN say the_hyatt_hotel_has_an_average_rating_5
    support: 28
    probability: 0.7577
    alternatives:
      the_hyatt_has_a_rating: 0.1149
    source: compiled
    evidence:
      - star-3016#4
  - rule: IF customer can_you_tell_me_the_rating, after the_hyatt_is_available_then_should_i_book THEN say the_hyatt_is_available_then_should_i_book
    support: 2
    probability: 0.6901
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.2318
    source: compiled
    evidence:
      - star-3029#6
  - rule: IF customer can_you_tell_me_the_rating, after the_hilton_hotel_has_an_average_rating_5 THEN say the_hilton_hotel_has_an_average_rating_4
    support: 28
    probability: 0.9346
    source: compiled
    evidence:
      - star-3038#3
  - rule: IF customer can_you_tell_me_the_rating, after there_are_a_lot_of_great_amenities THEN say the_hyatt_hotel_has_an_average_rating
    support: 23
    probability: 0.906
    source: compiled
    evidence:
      - star-3386#6
  - rule: IF customer can_you_tell_me_the_rating, after ok_i_have_found_the_shadyside_inn_located THEN say the_hilton_hotel_has_an_average_rating_5
    support: 22
    probability: 0.6137
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.3025
    source: compiled
    evidence:
      - star-4509#4
  - rule: IF customer can_you_tell_me_the_rating, topic category THEN say ok_i_have_found_the_hilton_hotel_located_2
    support: 6
    probability: 0.1922
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1835
      ok_i_have_found_the_shadyside_inn_located_2: 0.1748
      ok_i_have_found_the_shadyside_inn_located_9: 0.131
    source: compiled
    evidence:
      - star-1188#2
      - star-2074#6
      - star-2472#6
  - rule: IF customer i_would_like_to_change_my_reservation THEN say i_m_very_sorry_but_there_is_no_3
    support: 15
    probability: 0.5769
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.2308
      ok_i_ve_successfully_completed_this_hotel: 0.1154
    source: compiled
    evidence:
      - star-587#5
      - star-641#6
      - star-734#5
  - rule: IF customer i_would_like_to_change_my_reservation, after alright_the_hyatt_hotel_ticks_all THEN say i_m_very_sorry_but_there_is_no_2
    support: 27
    probability: 0.5316
    alternatives:
      ok_i_ve_successfully_completed_this_hotel: 0.1885
      alright_the_old_town_inn_ticks_all: 0.1785
    source: compiled
    evidence:
      - star-1134#7
      - star-4682#5
  - rule: IF customer i_would_like_to_change_my_reservation, after alright_the_hilton_hotel_ticks_all THEN say i_m_very_sorry_but_there_is_no_4
    support: 26
    probability: 0.4647
    alternatives:
      ok_i_ve_successfully_completed_this_hotel: 0.2489
      alright_the_old_town_inn_ticks_all: 0.2123
    source: compiled
    evidence:
      - star-1519#5
  - rule: IF customer i_would_like_to_change_my_reservation, after ok_i_ve_successfully_completed_this_hotel THEN say alright_the_old_town_inn_ticks_all
    support: 11
    probability: 0.2777
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2371
      ok_i_ve_successfully_completed_this_hotel: 0.2305
      you_re_welcome_is_there_anything_else: 0.111
    source: compiled
    evidence:
      - star-3558#5
      - star-4526#5
  - rule: IF customer ok_thanks_anyway THEN say is_there_anything_else_that_i_can
    support: 14
    probability: 0.5
    alternatives:
      thank_you_and_goodbye: 0.5
    source: compiled
    evidence:
      - star-7#6
      - star-122#7
      - star-194#4
  - rule: IF customer ok_thanks_anyway, after unfortunately_there_are_no_hotels_that_match THEN say thank_you_and_goodbye
    support: 18
    probability: 0.813
    alternatives:
      is_there_anything_else_that_i_can: 0.1522
    source: compiled
    evidence:
      - star-122#7
  - rule: IF customer ok_thanks_anyway, after is_there_anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 75
    probability: 0.9096
    source: compiled
    evidence:
      - star-589#7
  - rule: IF customer ok_thanks_anyway, after i_m_sorry_but_your_booking_request_failed THEN say thank_you_and_goodbye
    support: 39
    probability: 0.5853
    alternatives:
      is_there_anything_else_that_i_can: 0.4026
    source: compiled
    evidence:
      - star-843#8
      - star-1090#6
      - star-1451#7
  - rule: IF customer ok_thanks_anyway, after i_m_very_sorry_but_there_is_no_4 THEN say thank_you_and_goodbye
    support: 27
    probability: 0.639
    alternatives:
      is_there_anything_else_that_i_can: 0.3051
    source: compiled
    evidence:
      - star-2936#6
      - star-3005#5
      - star-4682#2
  - rule: IF customer ok_thanks_anyway, topic closing THEN say thank_you_and_goodbye
    support: 23
    probability: 0.4255
    alternatives:
      is_there_anything_else_that_i_can: 0.2174
      good_bye: 0.1083
    source: compiled
    evidence:
      - star-7#6
      - star-122#7
      - star-194#4
  - rule: IF customer it_s_alright_i_read_on_a_blog THEN say alright_the_hilton_hotel_ticks_all
    support: 6
    probability: 0.4286
    alternatives:
      i_m_very_sorry_but_there_is_no_4: 0.2143
      ok_i_ve_successfully_completed_this_hotel: 0.2143
      the_hilton_hotel_has_an_average_rating: 0.1429
    source: compiled
    evidence:
      - star-651#3
      - star-952#4
      - star-958#3
  - rule: IF customer it_s_alright_i_read_on_a_blog, after ok_i_ve_successfully_completed_this_hotel THEN say ok_i_ve_successfully_completed_this_hotel
    support: 17
    probability: 0.5186
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.206
    source: compiled
    evidence:
      - star-651#3
  - rule: IF customer it_s_alright_i_read_on_a_blog, after would_you_like_to_search_for_any_more THEN say the_hilton_hotel_has_an_average_rating
    support: 20
    probability: 0.5283
    source: compiled
    evidence:
      - star-952#4
  - rule: IF customer it_s_alright_i_read_on_a_blog, after is_there_anything_else_that_i_can THEN say the_shadyside_inn_has_an_average_rating_2
    support: 72
    probability: 0.3269
    alternatives:
      alright_the_hilton_hotel_ticks_all: 0.3199
      i_m_very_sorry_but_there_is_no: 0.1506
    source: compiled
    evidence:
      - star-958#3
      - star-1552#6
  - rule: IF customer it_s_alright_i_read_on_a_blog, after i_m_sorry_but_your_booking_request_failed THEN say ok_i_ve_successfully_completed_this_hotel
    support: 10
    probability: 0.3702
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.2833
      i_m_very_sorry_but_there_is_no: 0.2088
    source: compiled
    evidence:
      - star-1913#3
  - rule: IF customer it_s_alright_i_read_on_a_blog, after i_m_very_sorry_but_there_is_no_3 THEN say i_m_very_sorry_but_there_is_no_4
    support: 13
    probability: 0.4153
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.3841
    source: compiled
    evidence:
      - star-2874#3
      - star-3682#4
  - rule: IF customer it_s_alright_i_read_on_a_blog, after thank_you_and_goodbye THEN say alright_the_hyatt_hotel_ticks_all
    support: 7
    probability: 0.4391
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2676
      ok_i_ve_successfully_completed_this_hotel: 0.1755
    source: compiled
    evidence:
      - star-4682#3
  - rule: IF customer it_s_alright_i_read_on_a_blog, topic rated THEN say the_hilton_hotel_has_an_average_rating
    support: 3
    probability: 0.0478
    source: compiled
    evidence:
      - star-952#4
      - star-1505#7
      - star-1552#6
  - rule: IF customer it_s_alright_i_read_on_a_blog, topic opening THEN say when_are_you_arriving
    support: 4
    probability: 0.161
    alternatives:
      may_i_have_your_name_please: 0.1533
      what_hotel_would_you_like_to_stay: 0.1121
    source: compiled
    evidence:
      - star-1378#3
      - star-3142#3
      - star-4827#3
  - rule: IF customer i_just_remembered_the_north_is_noisy THEN say the_hilton_hotel_has_an_average_rating_3
    support: 16
    probability: 0.5714
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.2857
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1429
    source: compiled
    evidence:
      - star-698#4
      - star-711#2
      - star-760#2
  - rule: IF customer i_just_remembered_the_north_is_noisy, after the_shadyside_inn_has_an_average_rating_3 THEN say the_hyatt_hotel_has_an_average_rating_2
    support: 26
    probability: 0.9196
    source: compiled
    evidence:
      - star-698#4
  - rule: IF customer i_just_remembered_the_north_is_noisy, after the_hyatt_in_the_east_is_rated THEN say the_shadyside_inn_has_an_average_rating_3
    support: 16
    probability: 0.4166
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.3908
    source: compiled
    evidence:
      - star-711#2
  - rule: IF customer i_just_remembered_the_north_is_noisy, after would_you_like_to_search_for_any_more THEN say ok_i_have_found_the_hyatt_hotel_located_3
    support: 19
    probability: 0.3182
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.2991
      ok_i_have_found_the_hilton_hotel_located_2: 0.2832
    source: compiled
    evidence:
      - star-760#2
      - star-2889#2
      - star-2999#2
  - rule: IF customer i_just_remembered_the_north_is_noisy, after the_old_town_inn_has_an_average_rating_3 THEN say the_old_town_inn_has_an_average_rating
    support: 26
    probability: 0.8228
    source: compiled
    evidence:
      - star-879#2
  - rule: IF customer i_just_remembered_the_north_is_noisy, after ok_i_have_found_the_hyatt_hotel_located_8 THEN say ok_i_have_found_the_hyatt_hotel_located_2
    support: 5
    probability: 0.5093
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.2954
    source: compiled
    evidence:
      - star-1236#2
  - rule: IF customer i_just_remembered_the_north_is_noisy, after ok_i_have_found_the_hyatt_hotel_located_7 THEN say ok_i_have_found_the_hyatt_hotel_located_5
    support: 11
    probability: 0.5302
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.2586
      the_old_town_inn_has_an_average_rating: 0.1461
    source: compiled
    evidence:
      - star-1271#3
      - star-4343#2
  - rule: IF customer i_just_remembered_the_north_is_noisy, after ok_i_have_found_the_hilton_hotel_located THEN say ok_i_have_found_the_hyatt_hotel_located
    support: 13
    probability: 0.5612
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.2412
      the_old_town_inn_has_an_average_rating: 0.1684
    source: compiled
    evidence:
      - star-1438#3
  - rule: IF customer i_just_remembered_the_north_is_noisy, after the_shadyside_inn_has_an_average_rating_2 THEN say the_shadyside_inn_has_an_average_rating_4
    support: 26
    probability: 0.7689
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1149
    source: compiled
    evidence:
      - star-1456#3
  - rule: IF customer i_just_remembered_the_north_is_noisy, after goodbye_2 THEN say the_hyatt_hotel_has_an_average_rating
    support: 23
    probability: 0.8301
    alternatives:
      ok_i_have_found_the_hilton_hotel_located: 0.1046
    source: compiled
    evidence:
      - star-1764#2
  - rule: IF customer i_just_remembered_the_north_is_noisy, after the_hyatt_hotel_has_an_average_rating_3 THEN say the_shadyside_inn_has_an_average_rating
    support: 24
    probability: 0.879
    source: compiled
    evidence:
      - star-1996#2
  - rule: IF customer i_just_remembered_the_north_is_noisy, after ok_i_have_found_the_old_town_inn_2 THEN say ok_i_have_found_the_old_town_inn
    support: 4
    probability: 0.3271
    alternatives:
      ok_i_have_found_the_hilton_hotel_located: 0.288
      ok_i_have_found_the_hyatt_hotel_located: 0.1792
      would_you_like_to_search_for_any_more: 0.1081
    source: compiled
    evidence:
      - star-2005#2
  - rule: IF customer i_just_remembered_the_north_is_noisy, after ok_i_have_found_the_hyatt_hotel_located_4 THEN say ok_i_have_found_the_hyatt_hotel_located_6
    support: 13
    probability: 0.7362
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1759
    source: compiled
    evidence:
      - star-2277#4
      - star-3170#2
  - rule: IF customer i_just_remembered_the_north_is_noisy, after the_hyatt_hotel_has_an_average_rating_5 THEN say the_hyatt_hotel_has_an_average_rating_5
    support: 24
    probability: 0.9166
    source: compiled
    evidence:
      - star-2363#2
  - rule: IF customer i_just_remembered_the_north_is_noisy, after the_shadyside_inn_has_an_average_rating_5 THEN say the_shadyside_inn_has_an_average_rating_3
    support: 20
    probability: 0.7423
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1297
    source: compiled
    evidence:
      - star-2494#2
      - star-2782#2
  - rule: IF customer please_compare_the_rating_of_the_shadyside_inn THEN say the_hyatt_hotel_has_an_average_rating
    support: 17
    probability: 0.6071
    alternatives:
      ok_i_have_found_the_hilton_hotel_located_5: 0.2143
      the_hyatt_in_the_east_is_rated: 0.1071
    source: compiled
    evidence:
      - star-699#6
      - star-754#6
      - star-760#6
  - rule: IF customer please_compare_the_rating_of_the_shadyside_inn, after is_there_anything_else_that_i_can THEN say the_hilton_hotel_has_an_average_rating_3
    support: 82
    probability: 0.5981
    alternatives:
      ok_i_have_found_the_hilton_hotel_located_6: 0.1513
    source: compiled
    evidence:
      - star-699#6
      - star-754#6
      - star-889#6
  - rule: IF customer please_compare_the_rating_of_the_shadyside_inn, after ok_i_have_found_the_hilton_hotel_located_5 THEN say ok_i_have_found_the_shadyside_inn_located_4
    support: 7
    probability: 0.45
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.3086
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1784
    source: compiled
    evidence:
      - star-760#6
  - rule: IF customer please_compare_the_rating_of_the_shadyside_inn, after the_old_town_inn_has_an_average_rating_3 THEN say the_shadyside_inn_has_an_average_rating_3
    support: 27
    probability: 0.5889
    alternatives:
      the_hyatt_in_the_east_is_rated: 0.2313
      i_am_sorry_i_don_t_quite_understand: 0.1092
    source: compiled
    evidence:
      - star-998#6
  - rule: IF customer please_compare_the_rating_of_the_shadyside_inn, after is_there_anything_else_i_can THEN say the_old_town_inn_has_an_average_rating_3
    support: 20
    probability: 0.5627
    alternatives:
      ok_i_have_found_the_shadyside_inn_located_5: 0.3677
    source: compiled
    evidence:
      - star-1126#6
      - star-2421#6
  - rule: IF customer please_compare_the_rating_of_the_shadyside_inn, after you_re_welcome_is_there_anything_else THEN say the_hyatt_in_the_east_is_rated
    support: 3
    probability: 0.524
    alternatives:
      ok_i_have_found_the_hilton_hotel_located_5: 0.3078
      the_old_town_inn_has_an_average_rating: 0.1339
    source: compiled
    evidence:
      - star-1236#6
      - star-4003#6
  - rule: IF customer please_compare_the_rating_of_the_shadyside_inn, after there_are_a_lot_of_great_amenities THEN say the_shadyside_inn_has_an_average_rating_5
    support: 19
    probability: 0.8753
    source: compiled
    evidence:
      - star-2519#6
  - rule: IF customer please_compare_the_rating_of_the_shadyside_inn, after would_you_like_to_search_for_any_more THEN say the_old_town_inn_has_an_average_rating_2
    support: 34
    probability: 0.4997
    alternatives:
      the_hyatt_has_a_rating: 0.203
      ok_i_have_found_the_hyatt_hotel_located: 0.1967
    source: compiled
    evidence:
      - star-2553#6
      - star-4026#6
      - star-4314#6
  - rule: IF customer please_compare_the_rating_of_the_shadyside_inn, after the_hilton_hotel_has_an_average_rating THEN say the_shadyside_inn_has_an_average_rating_4
    support: 29
    probability: 0.6901
    alternatives:
      the_hyatt_has_a_rating: 0.1588
    source: compiled
    evidence:
      - star-3911#6
  - rule: IF customer please_compare_the_rating_of_the_shadyside_inn, after yes_2 THEN say the_hyatt_in_the_east_is_rated
    support: 3
    probability: 0.5539
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.312
    source: compiled
    evidence:
      - star-4632#6
  - rule: IF customer that_sounds_good THEN say is_there_anything_else_that_i_can
    support: 11
    probability: 0.5789
    alternatives:
      would_you_like_to_search_for_any_more: 0.3158
      goodbye_2: 0.1053
    source: compiled
    evidence:
      - star-86#0
      - star-419#2
      - star-760#1
  - rule: IF customer that_sounds_good, after what_hotel_would_you_like_to_stay THEN say when_are_you_arriving
    support: 27
    probability: 0.6486
    source: compiled
    evidence:
      - star-419#2
  - rule: IF customer that_sounds_good, after ok_i_have_found_the_hyatt_hotel_located_2 THEN say would_you_like_to_search_for_any_more
    support: 8
    probability: 0.6867
    source: compiled
    evidence:
      - star-760#1
      - star-4854#3
  - rule: IF customer that_sounds_good, after is_there_anything_else_that_i_can THEN say goodbye_2
    support: 41
    probability: 0.3982
    alternatives:
      thank_you_and_goodbye: 0.1899
      the_old_town_inn_has_an_average_rating: 0.1384
    source: compiled
    evidence:
      - star-950#8
  - rule: IF customer that_sounds_good, after alright_the_old_town_inn_ticks_all THEN say ok_i_ve_successfully_completed_this_hotel
    support: 23
    probability: 0.4397
    alternatives:
      is_there_anything_else_that_i_can: 0.2257
      alright_the_old_town_inn_ticks_all: 0.1247
    source: compiled
    evidence:
      - star-1993#2
  - rule: IF customer that_sounds_good, after ok_i_have_found_the_shadyside_inn_located_2 THEN say would_you_like_to_search_for_any_more
    support: 7
    probability: 0.5382
    alternatives:
      is_there_anything_else_that_i_can: 0.2272
    source: compiled
    evidence:
      - star-3621#1
  - rule: IF customer that_sounds_good, after the_shadyside_inn_has_an_average_rating_5 THEN say would_you_like_to_search_for_any_more
    support: 7
    probability: 0.4863
    alternatives:
      is_there_anything_else_that_i_can: 0.2009
      is_there_anything_else_i_can: 0.1443
    source: compiled
    evidence:
      - star-3802#5
  - rule: IF customer that_sounds_good, topic closing THEN say thank_you_and_goodbye
    support: 10
    probability: 0.1913
    alternatives:
      is_there_anything_else_that_i_can: 0.144
    source: compiled
    evidence:
      - star-1993#2
      - star-2989#5
      - star-4178#5
  - rule: IF customer oh_okay_can_you_also_search THEN say the_shadyside_inn_has_an_average_rating
    support: 7
    probability: 0.7
    alternatives:
      ok_i_have_found_the_old_town_inn: 0.3
    source: compiled
    evidence:
      - star-650#0
      - star-650#2
      - star-698#0
  - rule: IF customer oh_okay_can_you_also_search, after ok_i_have_found_the_hyatt_hotel_located_8 THEN say ok_i_have_found_the_old_town_inn
    support: 4
    probability: 0.7282
    source: compiled
    evidence:
      - star-1150#4
  - rule: IF customer oh_okay_can_you_also_search, after would_you_like_to_search_for_any_more THEN say ok_i_have_found_the_old_town_inn
    support: 12
    probability: 0.4041
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.2044
      what_price_range_are_you_looking: 0.1099
      yes_2: 0.1063
    source: compiled
    evidence:
      - star-1150#6
  - rule: IF customer oh_okay_can_you_also_search, after i_am_sorry_i_don_t_quite_understand THEN say the_shadyside_inn_has_an_average_rating_3
    support: 18
    probability: 0.4402
    alternatives:
      the_old_town_inn_is_in_the_moderate: 0.2079
      ok_i_have_found_the_old_town_inn: 0.1749
    source: compiled
    evidence:
      - star-2260#6
      - star-4766#6
  - rule: IF customer oh_okay_can_you_also_search, after ok_i_have_found_the_hyatt_hotel_located THEN say the_old_town_inn_has_an_average_rating_3
    support: 10
    probability: 0.4613
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.2587
      ok_i_have_found_the_hyatt_hotel_located: 0.1657
    source: compiled
    evidence:
      - star-3158#2
  - rule: IF customer oh_okay_can_you_also_search, after the_hilton_hotel_has_an_average_rating_4 THEN say the_hilton_hotel_has_an_average_rating
    support: 19
    probability: 0.8934
    source: compiled
    evidence:
      - star-3364#2
  - rule: IF customer oh_okay_can_you_also_search, topic category THEN say ok_i_have_found_the_old_town_inn
    support: 5
    probability: 0.1884
    alternatives:
      ok_i_have_found_the_shadyside_inn_located_2: 0.1699
      ok_i_have_found_the_hilton_hotel_located_2: 0.1628
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1501
    source: compiled
    evidence:
      - star-1150#4
      - star-1150#6
      - star-4766#6
  - rule: IF customer i_am_in_the_shadyside_inn THEN say at_what_time_would
    support: 3
    probability: 0.2143
    alternatives:
      is_there_anything_else_that_i_can: 0.2143
      could_i_get_your_name_please: 0.1429
      i_m_very_sorry_but_there_is_no_3: 0.1429
    source: compiled
    evidence:
      - star-35#2
      - star-75#3
      - star-122#2
  - rule: IF customer i_am_in_the_shadyside_inn, after what_hotel_would_you_like_to_stay THEN say when_are_you_arriving
    support: 27
    probability: 0.647
    source: compiled
    evidence:
      - star-75#3
      - star-122#2
  - rule: IF customer i_am_in_the_shadyside_inn, after alright_the_shadyside_inn_ticks_all THEN say i_m_very_sorry_but_there_is_no_3
    support: 11
    probability: 0.4976
    alternatives:
      ok_i_ve_successfully_completed_this_hotel: 0.1446
      alright_the_old_town_inn_ticks_all: 0.1146
    source: compiled
    evidence:
      - star-641#5
  - rule: IF customer i_am_in_the_shadyside_inn, after the_old_town_inn_has_an_average_rating_2 THEN say the_shadyside_inn_has_an_average_rating_2
    support: 16
    probability: 0.4167
    alternatives:
      is_there_anything_else_that_i_can: 0.3657
    source: compiled
    evidence:
      - star-699#5
      - star-4776#7
  - rule: IF customer i_am_in_the_shadyside_inn, after at_what_time_would THEN say your_request_has_been_submitted_successfully_3
    support: 18
    probability: 0.5712
    alternatives:
      at_what_time_would: 0.1918
      could_i_get_your_name_please: 0.1291
    source: compiled
    evidence:
      - star-2014#4
      - star-3921#6
      - star-3946#5
  - rule: IF customer i_am_in_the_shadyside_inn, after ok_i_have_found_the_shadyside_inn_located_4 THEN say is_there_anything_else_that_i_can
    support: 4
    probability: 0.4812
    source: compiled
    evidence:
      - star-3484#5
  - rule: IF customer i_am_in_the_shadyside_inn, after what_price_range_are_you_looking THEN say do_you_have_any_preferences_ratingwise
    support: 3
    probability: 0.8642
    source: compiled
    evidence:
      - star-4267#1
  - rule: IF customer i_am_in_the_shadyside_inn, after the_shadyside_inn_has_an_average_rating THEN say is_there_anything_else_that_i_can
    support: 9
    probability: 0.5634
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1726
    source: compiled
    evidence:
      - star-4387#5
  - rule: IF customer i_am_in_the_shadyside_inn, after when_are_you_arriving THEN say when_will_you_be_leaving_again
    support: 27
    probability: 0.5225
    alternatives:
      do_you_have_any_special_requests: 0.1752
      when_are_you_arriving: 0.1691
    source: compiled
    evidence:
      - star-4589#4
  - rule: IF customer i_am_in_the_shadyside_inn, topic closing THEN say i_m_very_sorry_but_there_is_no_3
    support: 4
    probability: 0.0899
    source: compiled
    evidence:
      - star-641#5
      - star-734#1
  - rule: IF customer thanks THEN say is_there_anything_else_that_i_can
    support: 9
    probability: 0.6429
    alternatives:
      thank_you_and_goodbye: 0.2143
      goodbye_2: 0.1429
    source: compiled
    evidence:
      - star-321#5
      - star-597#1
      - star-699#7
  - rule: IF customer thanks, after ok_i_ve_successfully_completed_this_hotel THEN say thank_you_and_goodbye
    support: 56
    probability: 0.4966
    alternatives:
      is_there_anything_else_that_i_can: 0.244
      you_re_welcome_have_a_good_day_goodbye: 0.2016
    source: compiled
    evidence:
      - star-2508#7
      - star-4827#7
  - rule: IF customer thanks, after do_you_have_any_special_requests THEN say do_you_have_any_special_requests
    support: 2
    probability: 0.4818
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.1584
      is_there_anything_else_that_i_can: 0.1206
      alright_the_old_town_inn_ticks_all: 0.1202
    source: compiled
    evidence:
      - star-4243#1
  - rule: IF customer i_would_love_to_have_a_balcony_please THEN say alright_the_hyatt_hotel_ticks_all
    support: 7
    probability: 0.5
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2143
      i_m_sorry_but_your_booking_request_failed: 0.1429
      yes_2: 0.1429
    source: compiled
    evidence:
      - star-220#5
      - star-373#5
      - star-409#1
  - rule: IF customer i_would_love_to_have_a_balcony_please, after ok_i_ve_successfully_completed_this_hotel THEN say thank_you_and_goodbye
    support: 54
    probability: 0.3504
    alternatives:
      yes_2: 0.2314
      alright_the_old_town_inn_ticks_all: 0.1714
      i_m_sorry_but_your_booking_request_failed: 0.113
    source: compiled
    evidence:
      - star-373#5
      - star-1247#7
  - rule: IF customer i_would_love_to_have_a_balcony_please, after do_you_have_any_other_requests THEN say i_m_very_sorry_but_there_is_no
    support: 7
    probability: 0.6093
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.2849
    source: compiled
    evidence:
      - star-409#1
  - rule: IF customer i_would_love_to_have_a_balcony_please, after do_you_have_any_customer_requests THEN say alright_the_shadyside_inn_ticks_all
    support: 12
    probability: 0.7758
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.1701
    source: compiled
    evidence:
      - star-1032#2
  - rule: IF customer angela THEN say i_m_very_sorry_but_there_is_no_2
    support: 5
    probability: 0.2778
    alternatives:
      what_hotel_would_you_like_to_stay: 0.2222
      when_are_you_arriving: 0.2222
      alright_the_shadyside_inn_ticks_all: 0.1667
    source: compiled
    evidence:
      - star-115#2
      - star-166#3
      - star-232#2
  - rule: IF customer angela, after may_i_have_your_name_please THEN say what_hotel_would_you_like_to_stay
    support: 33
    probability: 0.2518
    alternatives:
      when_are_you_arriving: 0.2327
      i_m_very_sorry_but_there_is_no_2: 0.2161
      alright_the_shadyside_inn_ticks_all: 0.1351
    source: compiled
    evidence:
      - star-115#2
      - star-232#2
      - star-459#2
  - rule: IF customer angela, after could_i_get_your_name_please THEN say at_what_hotel_are_you_currently_staying
    support: 12
    probability: 0.4963
    alternatives:
      at_what_time_would: 0.2075
      do_you_have_any_preferences_ratingwise: 0.14
    source: compiled
    evidence:
      - star-166#3
      - star-535#2
  - rule: IF customer angela, topic door THEN say at_what_hotel_are_you_currently_staying
    support: 4
    probability: 0.2304
    alternatives:
      at_what_time_would: 0.1746
      right_please_let_us_know_your_request_now: 0.1495
      could_i_get_your_name_please: 0.1194
    source: compiled
    evidence:
      - star-166#3
      - star-535#2
  - rule: IF customer ben_you_know_what_i_just_remembered THEN say alright_the_shadyside_inn_ticks_all
    support: 9
    probability: 0.4737
    alternatives:
      i_m_very_sorry_but_there_is_no_3: 0.3684
      do_you_have_any_special_requests: 0.1579
    source: compiled
    evidence:
      - star-430#5
      - star-641#3
      - star-859#1
  - rule: IF customer ben_you_know_what_i_just_remembered, after alright_the_hyatt_hotel_ticks_all THEN say alright_the_hilton_hotel_ticks_all
    support: 25
    probability: 0.4669
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2561
      i_am_sorry_i_don_t_quite_understand_2: 0.2284
    source: compiled
    evidence:
      - star-430#5
      - star-1277#2
  - rule: IF customer ben_you_know_what_i_just_remembered, after alright_the_old_town_inn_ticks_all THEN say alright_the_hilton_hotel_ticks_all
    support: 22
    probability: 0.5106
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2488
      i_am_sorry_i_don_t_quite_understand: 0.1129
    source: compiled
    evidence:
      - star-641#3
      - star-1247#2
  - rule: IF customer ben_you_know_what_i_just_remembered, after when_are_you_arriving THEN say do_you_have_any_special_requests
    support: 17
    probability: 0.2925
    alternatives:
      when_will_you_be_leaving_again: 0.2624
      alright_the_old_town_inn_ticks_all: 0.1669
      when_are_you_arriving: 0.1158
    source: compiled
    evidence:
      - star-965#1
      - star-1196#1
      - star-2473#1
  - rule: IF customer ben_you_know_what_i_just_remembered, after may_i_have_your_name_please THEN say i_m_very_sorry_but_there_is_no_4
    support: 42
    probability: 0.3233
    alternatives:
      alright_the_hyatt_hotel_ticks_all: 0.2799
      do_you_have_any_customer_requests: 0.1736
    source: compiled
    evidence:
      - star-1234#1
      - star-1343#2
      - star-2874#2
  - rule: IF customer ben_you_know_what_i_just_remembered, after i_m_very_sorry_but_there_is_no_3 THEN say alright_the_old_town_inn_ticks_all
    support: 18
    probability: 0.374
    alternatives:
      i_m_very_sorry_but_there_is_no_4: 0.363
    source: compiled
    evidence:
      - star-3982#1
      - star-4804#1
  - rule: IF customer hi_i_need_a_hotel_reservation THEN say may_i_have_your_name_please
    support: 10
    probability: 0.4545
    alternatives:
      what_hotel_would_you_like_to_stay: 0.2273
      i_can_narrow_the_search_down_by_name: 0.1364
    source: compiled
    evidence:
      - star-160#0
      - star-430#1
      - star-998#0
  - rule: IF customer what_is_the_rating_of_the_hyatt_hotel THEN say the_hyatt_hotel_has_an_average_rating_2
    support: 10
    probability: 0.5556
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_5: 0.3333
      the_hyatt_in_the_east_is_rated: 0.1111
    source: compiled
    evidence:
      - star-699#2
      - star-855#4
      - star-889#2
  - rule: IF customer what_is_the_rating_of_the_hyatt_hotel, after is_there_anything_else_that_i_can THEN say the_hyatt_hotel_has_an_average_rating_5
    support: 80
    probability: 0.569
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_5: 0.3002
    source: compiled
    evidence:
      - star-699#2
      - star-889#2
      - star-2993#2
  - rule: IF customer what_is_the_rating_of_the_hyatt_hotel, after ok_i_have_found_the_shadyside_inn_located_3 THEN say ok_i_have_found_the_hyatt_hotel_located_7
    support: 9
    probability: 0.7766
    source: compiled
    evidence:
      - star-855#4
  - rule: IF customer what_is_the_rating_of_the_hyatt_hotel, after the_old_town_inn_has_an_average_rating_2 THEN say the_old_town_inn_has_an_average_rating_2
    support: 25
    probability: 0.8192
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1387
    source: compiled
    evidence:
      - star-1279#2
  - rule: IF customer what_is_the_rating_of_the_hyatt_hotel, after the_shadyside_inn_has_an_average_rating THEN say the_hilton_hotel_has_an_average_rating_5
    support: 16
    probability: 0.7074
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1983
    source: compiled
    evidence:
      - star-1983#4
      - star-2604#4
  - rule: IF customer what_is_the_rating_of_the_hyatt_hotel, after ok_i_have_found_the_hyatt_hotel_located_2 THEN say ok_i_have_found_the_hyatt_hotel_located_4
    support: 9
    probability: 0.6919
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1588
    source: compiled
    evidence:
      - star-2472#3
  - rule: IF customer what_is_the_rating_of_the_hyatt_hotel, after the_shadyside_inn_has_an_average_rating_4 THEN say the_hyatt_hotel_has_an_average_rating_3
    support: 19
    probability: 0.8168
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.121
    source: compiled
    evidence:
      - star-2481#4
  - rule: IF customer what_is_the_rating_of_the_hyatt_hotel, after goodbye_2 THEN say the_hilton_hotel_has_an_average_rating_4
    support: 17
    probability: 0.9101
    source: compiled
    evidence:
      - star-2481#6
  - rule: IF customer what_is_the_rating_of_the_hyatt_hotel, after ok_i_have_found_the_hyatt_hotel_located_7 THEN say ok_i_have_found_the_hilton_hotel_located_3
    support: 9
    probability: 0.7001
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1679
    source: compiled
    evidence:
      - star-2993#3
  - rule: IF customer what_is_the_rating_of_the_hyatt_hotel, after would_you_like_to_search_for_any_more THEN say ok_i_have_found_the_hyatt_hotel_located_5
    support: 18
    probability: 0.4443
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.3748
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1452
    source: compiled
    evidence:
      - star-3158#6
  - rule: IF customer what_is_the_rating_of_the_hyatt_hotel, after the_hyatt_hotel_in_the_west THEN say the_hyatt_in_the_east_is_rated
    support: 2
    probability: 0.8183
    source: compiled
    evidence:
      - star-3522#3
  - rule: IF customer the_hilton_hotel THEN say when_are_you_arriving
    support: 6
    probability: 0.3333
    alternatives:
      i_m_very_sorry_but_there_is_no_4: 0.2778
      the_hilton_hotel_has_an_average_rating: 0.1667
      alright_the_hilton_hotel_ticks_all: 0.1111
    source: compiled
    evidence:
      - star-424#1
      - star-487#4
      - star-663#0
  - rule: IF customer the_hilton_hotel, after hello_how_can_i_help THEN say do_you_have_any_other_requests
    support: 7
    probability: 0.1985
    alternatives:
      any_particular_location_you_would_like_to_stay: 0.1911
      may_i_have_your_name_please: 0.178
    source: compiled
    evidence:
      - star-424#1
  - rule: IF customer the_hilton_hotel, after do_you_have_any_special_requests THEN say i_m_very_sorry_but_there_is_no_4
    support: 16
    probability: 0.5938
    alternatives:
      do_you_have_any_special_requests: 0.1686
      alright_the_old_town_inn_ticks_all: 0.1649
    source: compiled
    evidence:
      - star-772#2
  - rule: IF customer the_hilton_hotel, after i_m_very_sorry_but_there_is_no_2 THEN say i_m_very_sorry_but_there_is_no_4
    support: 17
    probability: 0.5949
    alternatives:
      is_there_anything_else_that_i_can: 0.1659
      alright_the_old_town_inn_ticks_all: 0.108
    source: compiled
    evidence:
      - star-1026#3
      - star-2064#2
  - rule: IF customer the_hilton_hotel, after is_there_anything_else_that_i_can THEN say the_hilton_hotel_has_an_average_rating_4
    support: 73
    probability: 0.3939
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2164
    source: compiled
    evidence:
      - star-1141#2
  - rule: IF customer the_hilton_hotel, after would_you_like_to_search_for_any_more THEN say the_hilton_hotel_has_an_average_rating_2
    support: 21
    probability: 0.3361
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.2775
      any_particular_location_you_would_like_to_stay: 0.1951
    source: compiled
    evidence:
      - star-1532#6
  - rule: IF customer the_hilton_hotel, after ok_i_have_found_the_shadyside_inn_located_9 THEN say ok_i_have_found_the_hyatt_hotel_located_2
    support: 3
    probability: 0.5734
    source: compiled
    evidence:
      - star-2203#6
  - rule: IF customer the_hilton_hotel, after ok_i_have_found_the_hilton_hotel_located_6 THEN say would_you_like_to_search_for_any_more
    support: 2
    probability: 0.4281
    alternatives:
      is_there_anything_else_that_i_can: 0.1182
    source: compiled
    evidence:
      - star-2337#1
  - rule: IF customer the_hilton_hotel, after at_what_hotel_are_you_currently_staying THEN say at_what_time_would
    support: 9
    probability: 0.6262
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.1237
      when_are_you_arriving: 0.12
    source: compiled
    evidence:
      - star-3930#2
  - rule: IF customer the_hilton_hotel, after alright_the_old_town_inn_ticks_all THEN say i_m_very_sorry_but_there_is_no_4
    support: 14
    probability: 0.5026
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.2467
    source: compiled
    evidence:
      - star-4144#3
  - rule: IF customer the_hilton_hotel, topic rated THEN say the_hilton_hotel_has_an_average_rating
    support: 4
    probability: 0.0454
    source: compiled
    evidence:
      - star-1141#2
      - star-1532#6
      - star-3098#2
  - rule: IF customer the_hilton_hotel, topic closing THEN say i_m_very_sorry_but_there_is_no_4
    support: 9
    probability: 0.1046
    alternatives:
      alright_the_hilton_hotel_ticks_all: 0.1029
    source: compiled
    evidence:
      - star-487#4
      - star-772#2
      - star-859#0
  - rule: IF customer the_hilton_hotel, topic category THEN say ok_i_have_found_the_hyatt_hotel_located_2
    support: 3
    probability: 0.2539
    alternatives:
      ok_i_have_found_the_hilton_hotel_located_2: 0.2023
      ok_i_have_found_the_shadyside_inn_located_2: 0.1746
      ok_i_have_found_the_shadyside_inn_located_9: 0.1215
    source: compiled
    evidence:
      - star-2203#6
  - rule: IF customer the_hilton_hotel, topic door THEN say at_what_time_would
    support: 3
    probability: 0.2045
    alternatives:
      at_what_hotel_are_you_currently_staying: 0.2027
      right_please_let_us_know_your_request_now: 0.1869
      could_i_get_your_name_please: 0.1453
    source: compiled
    evidence:
      - star-3930#2
  - rule: IF customer my_partner_is_not_a_fan THEN say the_old_town_inn_has_an_average_rating
    support: 13
    probability: 0.4643
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_3: 0.2857
      ok_i_have_found_the_old_town_inn: 0.1786
    source: compiled
    evidence:
      - star-652#4
      - star-760#5
      - star-766#5
  - rule: IF customer my_partner_is_not_a_fan, after ok_i_have_found_the_hilton_hotel_located THEN say ok_i_have_found_the_hilton_hotel_located_5
    support: 13
    probability: 0.4887
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.2588
      the_old_town_inn_has_an_average_rating: 0.2023
    source: compiled
    evidence:
      - star-760#5
      - star-3170#4
  - rule: IF customer my_partner_is_not_a_fan, after ok_i_have_found_the_hyatt_hotel_located_6 THEN say ok_i_have_found_the_hyatt_hotel_located_3
    support: 9
    probability: 0.5
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.2125
      the_old_town_inn_has_an_average_rating: 0.1166
      ok_i_have_found_the_hilton_hotel_located: 0.1058
    source: compiled
    evidence:
      - star-766#5
      - star-3500#4
  - rule: IF customer my_partner_is_not_a_fan, after the_hilton_hotel_has_an_average_rating_4 THEN say the_hyatt_hotel_has_an_average_rating_5
    support: 25
    probability: 0.8608
    source: compiled
    evidence:
      - star-840#4
  - rule: IF customer my_partner_is_not_a_fan, after the_hilton_hotel_has_an_average_rating_2 THEN say the_hyatt_hotel_has_an_average_rating
    support: 21
    probability: 0.7019
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.164
      is_there_anything_else_that_i_can: 0.1014
    source: compiled
    evidence:
      - star-961#4
      - star-4314#4
  - rule: IF customer my_partner_is_not_a_fan, after ok_i_have_found_the_hilton_hotel_located_4 THEN say ok_i_have_found_the_shadyside_inn_located_10
    support: 10
    probability: 0.625
    alternatives:
      ok_i_have_found_the_hilton_hotel_located: 0.1695
    source: compiled
    evidence:
      - star-1126#4
  - rule: IF customer my_partner_is_not_a_fan, after the_hyatt_hotel_has_an_average_rating_2 THEN say the_old_town_inn_has_an_average_rating_4
    support: 15
    probability: 0.3489
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.3425
      is_there_anything_else_that_i_can: 0.2502
    source: compiled
    evidence:
      - star-1141#5
      - star-4318#4
  - rule: IF customer my_partner_is_not_a_fan, after is_there_anything_else_that_i_can THEN say the_hilton_hotel_has_an_average_rating_2
    support: 83
    probability: 0.5922
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_8: 0.2391
    source: compiled
    evidence:
      - star-1375#4
      - star-4343#4
  - rule: IF customer my_partner_is_not_a_fan, after ok_i_have_found_the_shadyside_inn_located_2 THEN say ok_i_have_found_the_hilton_hotel_located_2
    support: 6
    probability: 0.5558
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.2138
      ok_i_have_found_the_hyatt_hotel_located: 0.1477
    source: compiled
    evidence:
      - star-1405#4
  - rule: IF customer my_partner_is_not_a_fan, after the_shadyside_inn_has_an_average_rating_2 THEN say the_hilton_hotel_has_an_average_rating_3
    support: 23
    probability: 0.6708
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1492
      is_there_anything_else_that_i_can: 0.1275
    source: compiled
    evidence:
      - star-1446#4
  - rule: IF customer my_partner_is_not_a_fan, after the_hyatt_hotel_has_an_average_rating_4 THEN say the_old_town_inn_has_an_average_rating_4
    support: 17
    probability: 0.5691
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.2764
    source: compiled
    evidence:
      - star-1764#4
  - rule: IF customer my_partner_is_not_a_fan, after the_old_town_inn_has_an_average_rating_2 THEN say the_hilton_hotel_has_an_average_rating_5
    support: 28
    probability: 0.7817
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1354
    source: compiled
    evidence:
      - star-1808#4
  - rule: IF customer my_partner_is_not_a_fan, after the_old_town_inn_has_an_average_rating_4 THEN say the_hyatt_hotel_has_an_average_rating_2
    support: 22
    probability: 0.8037
    alternatives:
      is_there_anything_else_that_i_can: 0.1169
    source: compiled
    evidence:
      - star-1874#4
  - rule: IF customer my_partner_is_not_a_fan, after the_hyatt_hotel_has_an_average_rating_3 THEN say the_shadyside_inn_has_an_average_rating_2
    support: 21
    probability: 0.7513
    alternatives:
      is_there_anything_else_that_i_can: 0.1665
    source: compiled
    evidence:
      - star-1994#5
      - star-3406#5
  - rule: IF customer my_partner_is_not_a_fan, after ok_i_have_found_the_old_town_inn THEN say ok_i_have_found_the_old_town_inn
    support: 6
    probability: 0.6703
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1656
    source: compiled
    evidence:
      - star-2317#4
  - rule: IF customer my_partner_is_not_a_fan, after would_you_like_to_try_a_different_hotel THEN say i_m_very_sorry_but_there_is_no
    support: 3
    probability: 0.3233
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.2576
      ok_i_have_found_the_hyatt_hotel_located: 0.1562
    source: compiled
    evidence:
      - star-2607#3
  - rule: IF customer my_partner_is_not_a_fan, after ok_i_have_found_the_hilton_hotel_located_5 THEN say ok_i_have_found_the_old_town_inn
    support: 6
    probability: 0.5627
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.2677
      the_old_town_inn_has_an_average_rating: 0.1349
    source: compiled
    evidence:
      - star-2803#4
  - rule: IF customer my_partner_is_not_a_fan, after ok_i_have_found_the_shadyside_inn_located_7 THEN say ok_i_have_found_the_shadyside_inn_located_8
    support: 6
    probability: 0.4889
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.4246
    source: compiled
    evidence:
      - star-3491#4
  - rule: IF customer my_partner_is_not_a_fan, after the_old_town_inn_has_an_average_rating_5 THEN say the_shadyside_inn_has_an_average_rating_5
    support: 21
    probability: 0.6917
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1866
    source: compiled
    evidence:
      - star-3802#4
  - rule: IF customer my_partner_is_not_a_fan, after ok_i_have_found_the_shadyside_inn_located THEN say ok_i_have_found_the_shadyside_inn_located
    support: 11
    probability: 0.6615
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.2459
    source: compiled
    evidence:
      - star-3865#4
  - rule: IF customer my_partner_is_not_a_fan, after i_can_narrow_the_search_down_by_name THEN say ok_i_have_found_the_hilton_hotel_located_4
    support: 19
    probability: 0.6815
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1556
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1004
    source: compiled
    evidence:
      - star-4166#5
  - rule: IF customer my_partner_is_not_a_fan, topic closing THEN say i_m_very_sorry_but_there_is_no
    support: 3
    probability: 0.1227
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.116
      i_m_very_sorry_but_there_is_no_2: 0.1045
      alright_the_shadyside_inn_ticks_all: 0.104
    source: compiled
    evidence:
      - star-2607#3
  - rule: IF customer my_partner_is_not_a_fan, topic category THEN say ok_i_have_found_the_hilton_hotel_located_2
    support: 5
    probability: 0.1739
    alternatives:
      ok_i_have_found_the_shadyside_inn_located_2: 0.1699
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1556
      ok_i_have_found_the_old_town_inn: 0.1144
    source: compiled
    evidence:
      - star-652#4
      - star-1405#4
      - star-2317#4
  - rule: IF customer no_thank_you_goodbye THEN say thank_you_and_goodbye
    support: 8
    probability: 0.6154
    alternatives:
      goodbye_2: 0.3846
    source: compiled
    evidence:
      - star-262#9
      - star-373#7
      - star-459#3
  - rule: IF customer no_thank_you_goodbye, after i_m_very_sorry_but_there_is_no_3 THEN say would_you_like_to_try_a_different_hotel
    support: 3
    probability: 0.5404
    alternatives:
      thank_you_and_goodbye: 0.2756
      is_there_anything_else_that_i_can: 0.1017
    source: compiled
    evidence:
      - star-459#3
  - rule: IF customer no_thank_you_goodbye, after ok_i_have_found_the_hilton_hotel_located THEN say goodbye_2
    support: 7
    probability: 0.4627
    alternatives:
      you_re_welcome_have_a_good_day_goodbye: 0.3836
    source: compiled
    evidence:
      - star-1456#9
  - rule: IF customer no_thank_you_goodbye, after the_hyatt_hotel_has_an_average_rating THEN say goodbye_2
    support: 10
    probability: 0.6024
    alternatives:
      you_re_welcome_have_a_good_day_goodbye: 0.2732
    source: compiled
    evidence:
      - star-2993#7
  - rule: IF customer no_thank_you_goodbye, after would_you_like_to_search_for_any_more THEN say goodbye_2
    support: 18
    probability: 0.8432
    source: compiled
    evidence:
      - star-4193#4
  - rule: IF customer no_thank_you_goodbye, topic rated THEN say goodbye_2
    support: 12
    probability: 0.6207
    alternatives:
      is_there_anything_else_that_i_can: 0.3118
    source: compiled
    evidence:
      - star-1456#9
      - star-2208#2
      - star-2993#7
  - rule: IF customer actually_my_friend_recommended_the_hyatt_book THEN say i_m_very_sorry_but_there_is_no_3
    support: 8
    probability: 0.4
    alternatives:
      alright_the_hilton_hotel_ticks_all: 0.25
      when_are_you_arriving: 0.15
      do_you_have_any_customer_requests: 0.1
    source: compiled
    evidence:
      - star-675#3
      - star-1093#1
      - star-1211#1
  - rule: IF customer actually_my_friend_recommended_the_hyatt_book, after when_are_you_arriving THEN say when_will_you_be_leaving_again
    support: 27
    probability: 0.2414
    alternatives:
      when_are_you_arriving: 0.2336
      i_m_very_sorry_but_there_is_no_3: 0.1895
      do_you_have_any_special_requests: 0.137
    source: compiled
    evidence:
      - star-1093#1
      - star-2414#2
      - star-2848#1
  - rule: IF customer actually_my_friend_recommended_the_hyatt_book, after ok_i_ve_successfully_completed_this_hotel THEN say alright_the_hilton_hotel_ticks_all
    support: 11
    probability: 0.2577
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2404
      i_m_sorry_but_your_booking_request_failed: 0.1665
      ok_i_ve_successfully_completed_this_hotel: 0.1602
    source: compiled
    evidence:
      - star-1421#4
      - star-1486#2
  - rule: IF customer actually_my_friend_recommended_the_hyatt_book, after alright_the_hilton_hotel_ticks_all THEN say alright_the_old_town_inn_ticks_all
    support: 21
    probability: 0.363
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.3094
      i_m_sorry_but_your_booking_request_failed: 0.1629
      ok_i_ve_successfully_completed_this_hotel: 0.1413
    source: compiled
    evidence:
      - star-1892#1
  - rule: IF customer actually_my_friend_recommended_the_hyatt_book, after alright_the_shadyside_inn_ticks_all THEN say i_m_very_sorry_but_there_is_no_2
    support: 17
    probability: 0.3189
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.2529
      the_old_town_inn_is_available: 0.1546
      ok_i_ve_successfully_completed_this_hotel: 0.1426
    source: compiled
    evidence:
      - star-2269#3
  - rule: IF customer actually_my_friend_recommended_the_hyatt_book, after i_m_very_sorry_but_there_is_no_2 THEN say i_m_very_sorry_but_there_is_no_4
    support: 21
    probability: 0.5861
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.1836
    source: compiled
    evidence:
      - star-2312#2
      - star-3937#3
  - rule: IF customer actually_my_friend_recommended_the_hyatt_book, after i_m_very_sorry_but_there_is_no_3 THEN say i_m_very_sorry_but_there_is_no_4
    support: 19
    probability: 0.5485
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.2404
    source: compiled
    evidence:
      - star-2945#2
  - rule: IF customer actually_my_friend_recommended_the_hyatt_book, after i_m_very_sorry_but_there_is_no THEN say alright_the_shadyside_inn_ticks_all
    support: 20
    probability: 0.4574
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.4065
    source: compiled
    evidence:
      - star-4366#3
  - rule: IF customer hi_i_would_like_to_make_a_reservation THEN say may_i_have_your_name_please
    support: 16
    probability: 0.8
    alternatives:
      alright_the_hilton_hotel_ticks_all: 0.1
      could_i_get_your_name_please: 0.1
    source: compiled
    evidence:
      - star-127#1
      - star-220#1
      - star-262#1
  - rule: IF customer that_s_too_bad_i_don_t_even THEN say i_m_very_sorry_but_there_is_no_4
    support: 3
    probability: 0.2727
    alternatives:
      is_there_anything_else_that_i_can: 0.2727
      ok_i_ve_successfully_completed_this_hotel: 0.2727
      thank_you_and_goodbye: 0.1818
    source: compiled
    evidence:
      - star-1277#6
      - star-1859#6
      - star-2742#7
  - rule: IF customer that_s_too_bad_i_don_t_even, after i_m_very_sorry_but_there_is_no_3 THEN say is_there_anything_else_that_i_can
    support: 19
    probability: 0.4421
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2736
      thank_you_and_goodbye: 0.1106
    source: compiled
    evidence:
      - star-1277#6
  - rule: IF customer that_s_too_bad_i_don_t_even, after i_m_very_sorry_but_there_is_no_4 THEN say thank_you_and_goodbye
    support: 16
    probability: 0.3799
    alternatives:
      is_there_anything_else_that_i_can: 0.3233
      i_m_very_sorry_but_there_is_no: 0.1643
    source: compiled
    evidence:
      - star-3359#6
      - star-3697#6
      - star-3812#6
  - rule: IF customer that_s_too_bad_i_don_t_even, after alright_the_hilton_hotel_ticks_all THEN say ok_i_ve_successfully_completed_this_hotel
    support: 21
    probability: 0.5989
    alternatives:
      i_m_sorry_but_your_booking_request_failed: 0.1862
      i_m_very_sorry_but_there_is_no: 0.1426
    source: compiled
    evidence:
      - star-3378#6
      - star-3952#6
  - rule: IF customer that_s_too_bad_i_don_t_even, after i_m_very_sorry_but_there_is_no THEN say is_there_anything_else_that_i_can
    support: 26
    probability: 0.4694
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.1934
      thank_you_and_goodbye: 0.1925
    source: compiled
    evidence:
      - star-3725#6
  - rule: IF customer that_s_too_bad_i_don_t_even, after alright_the_old_town_inn_ticks_all THEN say ok_i_ve_successfully_completed_this_hotel
    support: 25
    probability: 0.6042
    alternatives:
      i_m_sorry_but_your_booking_request_failed: 0.1798
      i_m_very_sorry_but_there_is_no: 0.1236
    source: compiled
    evidence:
      - star-4628#6
  - rule: IF customer that_s_too_bad_i_don_t_even, topic closing THEN say ok_i_ve_successfully_completed_this_hotel
    support: 4
    probability: 0.1162
    alternatives:
      i_m_sorry_but_your_booking_request_failed: 0.1096
    source: compiled
    evidence:
      - star-1277#6
      - star-2742#7
      - star-3359#6
  - rule: IF customer hi_what_is_the_rating_of_the_old THEN say the_old_town_inn_has_an_average_rating
    support: 13
    probability: 0.8125
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1875
    source: compiled
    evidence:
      - star-766#8
      - star-1188#7
      - star-1207#0
  - rule: IF customer hi_what_is_the_rating_of_the_old, after is_there_anything_else_that_i_can THEN say the_old_town_inn_has_an_average_rating_2
    support: 82
    probability: 0.822
    source: compiled
    evidence:
      - star-1207#6
      - star-3386#2
  - rule: IF customer hi_what_is_the_rating_of_the_old, after the_old_town_inn_has_an_average_rating_2 THEN say the_old_town_inn_has_an_average_rating_2
    support: 27
    probability: 0.8905
    source: compiled
    evidence:
      - star-1964#3
      - star-4026#7
  - rule: IF customer hi_what_is_the_rating_of_the_old, after the_hyatt_hotel_has_an_average_rating THEN say the_shadyside_inn_has_an_average_rating
    support: 21
    probability: 0.8763
    source: compiled
    evidence:
      - star-3517#1
  - rule: IF customer hi_what_is_the_rating_of_the_old, after would_you_like_to_search_for_any_more THEN say the_old_town_inn_has_an_average_rating_2
    support: 31
    probability: 0.6004
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1955
      ok_i_have_found_the_hyatt_hotel_located_2: 0.154
    source: compiled
    evidence:
      - star-4776#6
  - rule: IF customer that_is_all_thanks THEN say thank_you_and_goodbye
    support: 9
    probability: 0.6
    alternatives:
      goodbye_2: 0.4
    source: compiled
    evidence:
      - star-7#7
      - star-266#5
      - star-288#6
  - rule: IF customer that_is_all_thanks, after would_you_like_to_search_for_any_more THEN say goodbye_2
    support: 19
    probability: 0.8484
    source: compiled
    evidence:
      - star-1871#4
  - rule: IF customer that_is_all_thanks, after ok_i_have_found_the_hyatt_hotel_located_3 THEN say goodbye_2
    support: 7
    probability: 0.6243
    alternatives:
      would_you_like_to_search_for_any_more: 0.1037
    source: compiled
    evidence:
      - star-3169#7
  - rule: IF customer that_is_all_thanks, after ok_i_have_found_the_shadyside_inn_located_2 THEN say goodbye_2
    support: 7
    probability: 0.6066
    alternatives:
      would_you_like_to_search_for_any_more: 0.1916
    source: compiled
    evidence:
      - star-4158#7
  - rule: IF customer that_is_all_thanks, topic rated THEN say goodbye_2
    support: 13
    probability: 0.6153
    alternatives:
      is_there_anything_else_that_i_can: 0.3098
    source: compiled
    evidence:
      - star-952#3
      - star-1871#4
      - star-2305#8
  - rule: IF customer no_thank THEN say goodbye_2
    support: 7
    probability: 0.4118
    alternatives:
      thank_you_and_goodbye: 0.3529
      alright_the_shadyside_inn_ticks_all: 0.1176
      i_am_sorry_to_inform: 0.1176
    source: compiled
    evidence:
      - star-226#8
      - star-434#6
      - star-539#6
  - rule: IF customer no_thank, after would_you_like_to_try_a_different_hotel THEN say i_am_sorry_to_inform
    support: 3
    probability: 0.6611
    alternatives:
      thank_you_and_goodbye: 0.2548
    source: compiled
    evidence:
      - star-226#8
      - star-434#6
  - rule: IF customer no_thank, after is_there_anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 63
    probability: 0.5126
    alternatives:
      goodbye_2: 0.4264
    source: compiled
    evidence:
      - star-539#6
      - star-1112#8
      - star-2945#7
  - rule: IF customer no_thank, after do_you_have_any_customer_requests THEN say alright_the_shadyside_inn_ticks_all
    support: 7
    probability: 0.6065
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.1617
    source: compiled
    evidence:
      - star-1234#2
  - rule: IF customer no_thank, topic closing THEN say thank_you_and_goodbye
    support: 11
    probability: 0.3061
    source: compiled
    evidence:
      - star-434#6
      - star-539#6
      - star-1234#2
  - rule: IF customer thank_you_so_much THEN say thank_you_and_goodbye
    support: 9
    probability: 0.4091
    alternatives:
      goodbye_2: 0.2727
      is_there_anything_else_that_i_can: 0.2273
    source: compiled
    evidence:
      - star-78#5
      - star-399#5
      - star-487#3
  - rule: IF customer thank_you_so_much, after ok_i_have_found_the_hilton_hotel_located_4 THEN say goodbye_2
    support: 7
    probability: 0.5966
    alternatives:
      is_there_anything_else_that_i_can: 0.2514
    source: compiled
    evidence:
      - star-946#7
  - rule: IF customer thank_you_so_much, after the_hyatt_hotel_has_an_average_rating_4 THEN say goodbye_2
    support: 9
    probability: 0.6587
    alternatives:
      is_there_anything_else_that_i_can: 0.2098
    source: compiled
    evidence:
      - star-1303#7
  - rule: IF customer thank_you_so_much, after ok_i_have_found_the_old_town_inn_2 THEN say is_there_anything_else_that_i_can
    support: 6
    probability: 0.5762
    alternatives:
      thank_you_and_goodbye: 0.145
    source: compiled
    evidence:
      - star-2472#7
  - rule: IF customer thank_you_so_much, after the_shadyside_inn_has_an_average_rating_5 THEN say goodbye_2
    support: 7
    probability: 0.5602
    alternatives:
      is_there_anything_else_that_i_can: 0.2333
    source: compiled
    evidence:
      - star-2803#7
  - rule: IF customer thank_you_so_much, after ok_i_have_found_the_hyatt_hotel_located_5 THEN say is_there_anything_else_that_i_can
    support: 9
    probability: 0.7346
    source: compiled
    evidence:
      - star-3158#7
  - rule: IF customer thank_you_so_much, after alright_the_old_town_inn_ticks_all THEN say ok_i_ve_successfully_completed_this_hotel
    support: 23
    probability: 0.5434
    alternatives:
      is_there_anything_else_that_i_can: 0.139
      thank_you_and_goodbye: 0.1183
    source: compiled
    evidence:
      - star-3507#4
  - rule: IF customer thank_you_so_much, topic rated THEN say goodbye_2
    support: 15
    probability: 0.5756
    alternatives:
      is_there_anything_else_that_i_can: 0.3533
    source: compiled
    evidence:
      - star-946#7
      - star-1303#7
      - star-1552#8
  - rule: IF customer i_ve_changed_my_mind_and_want THEN say i_m_very_sorry_but_there_is_no
    support: 7
    probability: 0.4118
    alternatives:
      alright_the_hilton_hotel_ticks_all: 0.3529
      do_you_have_any_special_requests: 0.1176
      when_are_you_arriving: 0.1176
    source: compiled
    evidence:
      - star-587#3
      - star-868#1
      - star-868#3
  - rule: IF customer i_ve_changed_my_mind_and_want, after is_there_anything_else_that_i_can THEN say i_m_very_sorry_but_there_is_no_3
    support: 25
    probability: 0.4479
    alternatives:
      alright_the_hilton_hotel_ticks_all: 0.3622
    source: compiled
    evidence:
      - star-587#3
      - star-925#3
      - star-2058#3
  - rule: IF customer i_ve_changed_my_mind_and_want, after i_m_very_sorry_but_there_is_no THEN say i_m_very_sorry_but_there_is_no_3
    support: 17
    probability: 0.4592
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.447
    source: compiled
    evidence:
      - star-868#3
  - rule: IF customer i_ve_changed_my_mind_and_want, after alright_the_old_town_inn_ticks_all THEN say alright_the_shadyside_inn_ticks_all
    support: 19
    probability: 0.4772
    alternatives:
      i_m_very_sorry_but_there_is_no_2: 0.4204
    source: compiled
    evidence:
      - star-925#1
      - star-1136#1
  - rule: IF customer i_ve_changed_my_mind_and_want, after ok_i_ve_successfully_completed_this_hotel THEN say alright_the_hilton_hotel_ticks_all
    support: 12
    probability: 0.3965
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.3131
      thank_you_and_goodbye: 0.1367
    source: compiled
    evidence:
      - star-1136#3
  - rule: IF customer i_ve_changed_my_mind_and_want, after may_i_have_your_name_please THEN say when_are_you_arriving
    support: 41
    probability: 0.3135
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2933
      alright_the_old_town_inn_ticks_all: 0.2859
    source: compiled
    evidence:
      - star-1533#1
  - rule: IF customer i_ve_changed_my_mind_and_want, after alright_the_hilton_hotel_ticks_all THEN say alright_the_hyatt_hotel_ticks_all
    support: 22
    probability: 0.4966
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.4325
    source: compiled
    evidence:
      - star-2058#1
      - star-2665#3
  - rule: IF customer i_ve_changed_my_mind_and_want, after what_hotel_would_you_like_to_stay THEN say when_are_you_arriving
    support: 28
    probability: 0.5701
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.1552
      alright_the_old_town_inn_ticks_all: 0.1515
    source: compiled
    evidence:
      - star-3876#2
  - rule: IF customer i_ve_changed_my_mind_and_want, topic opening THEN say when_are_you_arriving
    support: 7
    probability: 0.1673
    alternatives:
      may_i_have_your_name_please: 0.1646
      what_hotel_would_you_like_to_stay: 0.1129
    source: compiled
    evidence:
      - star-868#1
      - star-1533#1
      - star-2743#1
  - rule: IF customer i_want_to_stay_at_the_hilton_instead THEN say i_m_very_sorry_but_there_is_no
    support: 6
    probability: 0.2308
    alternatives:
      alright_the_hilton_hotel_ticks_all: 0.1538
      is_there_anything_else_that_i_can: 0.1154
      may_i_have_your_name_please: 0.1154
    source: compiled
    evidence:
      - star-594#4
      - star-663#2
      - star-711#5
  - rule: IF customer i_want_to_stay_at_the_hilton_instead, after when_are_you_arriving THEN say when_will_you_be_leaving_again
    support: 28
    probability: 0.3818
    alternatives:
      do_you_have_any_requests: 0.1962
      may_i_have_your_name_please: 0.1135
      when_are_you_arriving: 0.1048
    source: compiled
    evidence:
      - star-663#2
      - star-3590#1
      - star-3876#3
  - rule: IF customer i_want_to_stay_at_the_hilton_instead, after the_hilton_hotel_has_an_average_rating_4 THEN say is_there_anything_else_that_i_can
    support: 7
    probability: 0.497
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1255
      goodbye_2: 0.1134
    source: compiled
    evidence:
      - star-711#5
  - rule: IF customer i_want_to_stay_at_the_hilton_instead, after is_there_anything_else_i_can THEN say alright_the_hilton_hotel_ticks_all
    support: 5
    probability: 0.3205
    alternatives:
      ok_i_ve_successfully_completed_this_hotel: 0.2126
      i_m_very_sorry_but_there_is_no: 0.1978
    source: compiled
    evidence:
      - star-818#2
  - rule: IF customer i_want_to_stay_at_the_hilton_instead, after alright_the_hilton_hotel_ticks_all THEN say i_m_very_sorry_but_there_is_no_3
    support: 17
    probability: 0.3018
    alternatives:
      ok_i_ve_successfully_completed_this_hotel: 0.2325
      the_room_is_available_would: 0.2078
      alright_the_old_town_inn_ticks_all: 0.1984
    source: compiled
    evidence:
      - star-818#3
  - rule: IF customer i_want_to_stay_at_the_hilton_instead, after i_m_very_sorry_but_there_is_no_3 THEN say i_m_very_sorry_but_there_is_no_4
    support: 17
    probability: 0.3451
    alternatives:
      is_there_anything_else_that_i_can: 0.178
      alright_the_old_town_inn_ticks_all: 0.1471
    source: compiled
    evidence:
      - star-843#3
      - star-1859#1
  - rule: IF customer i_want_to_stay_at_the_hilton_instead, after hello_how_can_i_help THEN say may_i_have_your_name_please
    support: 64
    probability: 0.3897
    alternatives:
      any_particular_location_you_would_like_to_stay: 0.3369
    source: compiled
    evidence:
      - star-1096#1
      - star-3508#1
  - rule: IF customer i_want_to_stay_at_the_hilton_instead, after ok_i_ve_successfully_completed_this_hotel THEN say ok_i_ve_successfully_completed_this_hotel
    support: 16
    probability: 0.3591
    alternatives:
      is_there_anything_else_that_i_can: 0.1819
      i_m_very_sorry_but_there_is_no: 0.1666
      alright_the_old_town_inn_ticks_all: 0.1292
    source: compiled
    evidence:
      - star-1147#3
  - rule: IF customer i_want_to_stay_at_the_hilton_instead, after is_there_anything_else_that_i_can THEN say i_m_very_sorry_but_there_is_no_2
    support: 25
    probability: 0.3316
    alternatives:
      goodbye_2: 0.1613
      alright_the_old_town_inn_ticks_all: 0.1418
      the_room_is_available_would: 0.1338
    source: compiled
    evidence:
      - star-1859#3
      - star-3558#3
  - rule: IF customer i_want_to_stay_at_the_hilton_instead, after the_old_town_inn_has_an_average_rating THEN say any_particular_location_you_would_like_to_stay
    support: 2
    probability: 0.4621
    alternatives:
      is_there_anything_else_that_i_can: 0.2877
    source: compiled
    evidence:
      - star-4378#5
  - rule: IF customer i_want_to_stay_at_the_hilton_instead, topic opening THEN say may_i_have_your_name_please
    support: 7
    probability: 0.1724
    alternatives:
      when_are_you_arriving: 0.1436
      what_hotel_would_you_like_to_stay: 0.1038
    source: compiled
    evidence:
      - star-663#2
      - star-791#1
      - star-843#3
  - rule: IF customer hi_i_would_like_to_book_a_room THEN say may_i_have_your_name_please
    support: 10
    probability: 1.0
    source: compiled
    evidence:
      - star-413#1
      - star-1308#1
      - star-1418#2
  - rule: IF customer hi_i_would_like_to_book_a_room, after ok_i_ve_successfully_completed_this_hotel THEN say i_m_sorry_but_your_booking_request_failed
    support: 5
    probability: 0.2956
    alternatives:
      thank_you_and_goodbye: 0.2276
      alright_the_old_town_inn_ticks_all: 0.1106
    source: compiled
    evidence:
      - star-2414#8
  - rule: IF customer hi_i_would_like_to_book_a_room, topic closing THEN say i_m_very_sorry_but_there_is_no
    support: 4
    probability: 0.12
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.1139
      i_m_very_sorry_but_there_is_no_2: 0.1046
      i_m_very_sorry_but_there_is_no_3: 0.1002
    source: compiled
    evidence:
      - star-1769#3
      - star-1769#6
      - star-2414#8
  - rule: IF customer no_thanks_bye THEN say thank_you_and_goodbye
    support: 6
    probability: 0.6
    alternatives:
      goodbye_2: 0.4
    source: compiled
    evidence:
      - star-86#7
      - star-840#8
      - star-989#8
  - rule: IF customer no_thanks_bye, after the_shadyside_inn_has_an_average_rating THEN say goodbye_2
    support: 8
    probability: 0.7605
    source: compiled
    evidence:
      - star-1375#7
  - rule: IF customer no_thanks_bye, topic rated THEN say goodbye_2
    support: 9
    probability: 0.6401
    alternatives:
      is_there_anything_else_that_i_can: 0.2931
    source: compiled
    evidence:
      - star-840#8
      - star-1188#9
      - star-1375#7
  - rule: IF customer goodbye THEN say thank_you_and_goodbye
    support: 14
    probability: 0.8235
    alternatives:
      is_there_anything_else_that_i_can: 0.1765
    source: compiled
    evidence:
      - star-166#6
      - star-220#6
      - star-226#6
  - rule: IF customer thanks_so_much THEN say goodbye_2
    support: 5
    probability: 0.3571
    alternatives:
      is_there_anything_else_that_i_can: 0.3571
      thank_you_and_goodbye: 0.2857
    source: compiled
    evidence:
      - star-166#5
      - star-535#6
      - star-836#7
  - rule: IF customer thanks_so_much, after your_request_has_been_submitted_successfully_4 THEN say thank_you_and_goodbye
    support: 7
    probability: 0.7092
    alternatives:
      is_there_anything_else_that_i_can: 0.2424
    source: compiled
    evidence:
      - star-166#5
      - star-535#6
  - rule: IF customer thanks_so_much, after ok_i_ve_successfully_completed_this_hotel THEN say thank_you_and_goodbye
    support: 56
    probability: 0.7567
    alternatives:
      is_there_anything_else_that_i_can: 0.1541
    source: compiled
    evidence:
      - star-2160#7
      - star-4226#4
  - rule: IF customer thanks_so_much, after the_shadyside_inn_has_an_average_rating_2 THEN say is_there_anything_else_that_i_can
    support: 13
    probability: 0.4227
    alternatives:
      goodbye_2: 0.3384
      that_sounds_fun_enjoy: 0.1804
    source: compiled
    evidence:
      - star-2305#7
  - rule: IF customer thanks_so_much, after ok_i_have_found_the_hilton_hotel_located_6 THEN say is_there_anything_else_that_i_can
    support: 6
    probability: 0.6801
    source: compiled
    evidence:
      - star-2806#3
  - rule: IF customer thanks_so_much, after the_old_town_inn_has_an_average_rating THEN say is_there_anything_else_that_i_can
    support: 12
    probability: 0.6645
    alternatives:
      goodbye_2: 0.1529
    source: compiled
    evidence:
      - star-3038#7
  - rule: IF customer thanks_so_much, after the_hilton_hotel_has_an_average_rating THEN say is_there_anything_else_that_i_can
    support: 12
    probability: 0.56
    alternatives:
      goodbye_2: 0.3302
    source: compiled
    evidence:
      - star-4496#7
  - rule: IF customer thanks_so_much, topic closing THEN say thank_you_and_goodbye
    support: 10
    probability: 0.4606
    alternatives:
      is_there_anything_else_that_i_can: 0.221
      good_bye: 0.1183
    source: compiled
    evidence:
      - star-166#5
      - star-535#6
      - star-2160#7
  - rule: IF customer hi_i_need_to_find_a_moderate_hotel THEN say ok_i_have_found_the_hilton_hotel_located
    support: 4
    probability: 0.3077
    alternatives:
      ok_i_have_found_the_hilton_hotel_located_6: 0.3077
      i_can_narrow_the_search_down_by_name: 0.2308
      any_particular_location_you_would_like_to_stay: 0.1538
    source: compiled
    evidence:
      - star-1938#1
      - star-2558#1
      - star-2558#3
  - rule: IF customer hi_i_need_to_find_a_moderate_hotel, after ok_i_have_found_the_shadyside_inn_located_6 THEN say ok_i_have_found_the_hilton_hotel_located_6
    support: 6
    probability: 0.7933
    source: compiled
    evidence:
      - star-2806#2
  - rule: IF customer hi_i_need_to_find_a_moderate_hotel, after i_can_narrow_the_search_down_by_name THEN say ok_i_have_found_the_hyatt_hotel_located_8
    support: 14
    probability: 0.5262
    alternatives:
      ok_i_have_found_the_hilton_hotel_located: 0.2299
      i_can_narrow_the_search_down_by_name: 0.2123
    source: compiled
    evidence:
      - star-3206#1
      - star-4099#1
  - rule: IF customer hi_i_need_to_find_a_moderate_hotel, after do_you_have_any_preferences_ratingwise THEN say ok_i_have_found_the_hyatt_hotel_located_5
    support: 7
    probability: 0.8047
    source: compiled
    evidence:
      - star-4869#4
  - rule: IF customer i_d_like_to_order_a_medium_rare THEN say your_request_has_been_submitted_successfully_5
    support: 6
    probability: 0.4286
    alternatives:
      at_what_hotel_are_you_currently_staying: 0.2143
      at_what_time_would: 0.2143
      unfortunately_there_are_no_services_available: 0.1429
    source: compiled
    evidence:
      - star-7#4
      - star-39#1
      - star-205#2
  - rule: IF customer i_d_like_to_order_a_medium_rare, after hello_how_can_i_help THEN say at_what_hotel_are_you_currently_staying
    support: 13
    probability: 0.4296
    alternatives:
      your_request_has_been_submitted_successfully_2: 0.2111
      could_i_get_your_name_please: 0.1597
    source: compiled
    evidence:
      - star-39#1
      - star-539#1
      - star-2807#1
  - rule: IF customer i_d_like_to_order_a_medium_rare, after ok_i_have_found_the_old_town_inn THEN say would_you_like_to_search_for_any_more
    support: 2
    probability: 0.5352
    alternatives:
      your_request_has_been_submitted_successfully: 0.1157
    source: compiled
    evidence:
      - star-1150#5
  - rule: IF customer i_d_like_to_order_a_medium_rare, after at_what_time_would THEN say your_request_has_been_submitted_successfully_3
    support: 23
    probability: 0.7292
    alternatives:
      unfortunately_there_are_no_services_available: 0.1137
    source: compiled
    evidence:
      - star-3930#3
  - rule: IF customer i_d_like_to_reserve_a_room THEN say may_i_have_your_name_please
    support: 10
    probability: 0.625
    alternatives:
      when_are_you_arriving: 0.25
      i_m_very_sorry_but_there_is_no_3: 0.125
    source: compiled
    evidence:
      - star-78#1
      - star-417#1
      - star-459#1
  - rule: IF customer i_d_like_to_reserve_a_room, after at_what_time_would THEN say your_request_has_been_submitted_successfully_4
    support: 18
    probability: 0.5604
    alternatives:
      could_i_get_your_name_please: 0.2286
    source: compiled
    evidence:
      - star-1777#4
      - star-3765#3
  - rule: IF customer i_d_like_to_reserve_a_room, after what_hotel_would_you_like_to_stay THEN say when_are_you_arriving
    support: 30
    probability: 0.7438
    alternatives:
      may_i_have_your_name_please: 0.1392
    source: compiled
    evidence:
      - star-2279#1
  - rule: IF customer i_d_like_to_reserve_a_room, topic closing THEN say i_m_very_sorry_but_there_is_no
    support: 5
    probability: 0.1245
    alternatives:
      i_m_very_sorry_but_there_is_no_3: 0.1209
      alright_the_old_town_inn_ticks_all: 0.1192
      alright_the_shadyside_inn_ticks_all: 0.1159
    source: compiled
    evidence:
      - star-3662#2
      - star-3982#0
      - star-4367#1
  - rule: IF customer i_d_like_to_reserve_a_room, topic door THEN say could_i_get_your_name_please
    support: 5
    probability: 0.195
    alternatives:
      at_what_time_would: 0.1823
      right_please_let_us_know_your_request_now: 0.1773
      at_what_hotel_are_you_currently_staying: 0.1485
    source: compiled
    evidence:
      - star-1777#4
      - star-1821#1
      - star-3765#3
  - rule: IF customer actually_now_that_i_think_about THEN say alright_the_old_town_inn_ticks_all
    support: 6
    probability: 0.4286
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.3571
      the_old_town_inn_has_an_average_rating_3: 0.2143
    source: compiled
    evidence:
      - star-739#2
      - star-902#4
      - star-927#3
  - rule: IF customer actually_now_that_i_think_about, after the_hilton_hotel_has_an_average_rating_5 THEN say the_old_town_inn_has_an_average_rating_3
    support: 10
    probability: 0.5255
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.2133
    source: compiled
    evidence:
      - star-902#4
  - rule: IF customer actually_now_that_i_think_about, after what_hotel_would_you_like_to_stay THEN say when_are_you_arriving
    support: 27
    probability: 0.4093
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.188
      i_m_very_sorry_but_there_is_no: 0.1404
      do_you_have_any_special_requests_2: 0.1023
    source: compiled
    evidence:
      - star-1289#2
  - rule: IF customer actually_now_that_i_think_about, after i_m_very_sorry_but_there_is_no_2 THEN say i_m_very_sorry_but_there_is_no
    support: 18
    probability: 0.4088
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.3029
      you_re_welcome_can_i_help: 0.1053
    source: compiled
    evidence:
      - star-1853#3
      - star-1982#3
  - rule: IF customer actually_now_that_i_think_about, after you_re_welcome_is_there_anything_else THEN say ok_i_have_found_the_shadyside_inn_located_7
    support: 3
    probability: 0.287
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.251
      thank_you_and_goodbye: 0.1202
      the_old_town_inn_has_an_average_rating: 0.1192
    source: compiled
    evidence:
      - star-3500#6
  - rule: IF customer actually_now_that_i_think_about, after ok_i_have_found_the_hyatt_hotel_located_2 THEN say i_am_sorry_i_don_t_quite_understand
    support: 2
    probability: 0.4361
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1913
      ok_i_have_found_the_hyatt_hotel_located: 0.1469
    source: compiled
    evidence:
      - star-4141#5
  - rule: IF customer actually_now_that_i_think_about, after i_m_very_sorry_but_there_is_no_4 THEN say i_m_very_sorry_but_there_is_no_3
    support: 13
    probability: 0.3457
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.3263
      you_re_welcome_can_i_help: 0.1264
      thank_you_and_goodbye: 0.1257
    source: compiled
    evidence:
      - star-4178#2
  - rule: IF customer actually_now_that_i_think_about, after ok_i_ve_successfully_completed_this_hotel THEN say thank_you_and_goodbye
    support: 54
    probability: 0.3771
    alternatives:
      you_re_welcome_can_i_help: 0.1716
      alright_the_old_town_inn_ticks_all: 0.1588
      i_m_very_sorry_but_there_is_no: 0.1186
    source: compiled
    evidence:
      - star-4472#5
  - rule: IF customer actually_now_that_i_think_about, topic rated THEN say the_old_town_inn_has_an_average_rating
    support: 4
    probability: 0.0521
    source: compiled
    evidence:
      - star-739#2
      - star-902#4
      - star-1301#2
  - rule: IF customer i_want_to_make_a_reservation_at_old THEN say may_i_have_your_name_please
    support: 10
    probability: 0.5263
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.2632
      i_m_very_sorry_but_there_is_no: 0.2105
    source: compiled
    evidence:
      - star-194#1
      - star-472#1
      - star-641#0
  - rule: IF customer what_s_the_rating_for_the_hilton THEN say the_hilton_hotel_has_an_average_rating_2
    support: 9
    probability: 0.75
    alternatives:
      ok_i_have_found_the_hilton_hotel_located_5: 0.25
    source: compiled
    evidence:
      - star-626#1
      - star-690#4
      - star-946#2
  - rule: IF customer what_s_the_rating_for_the_hilton, after ok_i_have_found_the_shadyside_inn_located_6 THEN say ok_i_have_found_the_shadyside_inn_located_4
    support: 5
    probability: 0.6024
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1762
      the_old_town_inn_has_an_average_rating: 0.1252
    source: compiled
    evidence:
      - star-950#2
  - rule: IF customer what_s_the_rating_for_the_hilton, after is_there_anything_else_that_i_can THEN say the_shadyside_inn_has_an_average_rating_4
    support: 79
    probability: 0.6249
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_4: 0.1761
    source: compiled
    evidence:
      - star-1141#6
      - star-4476#6
  - rule: IF customer what_s_the_rating_for_the_hilton, after i_am_sorry_i_don_t_quite_understand THEN say the_hilton_hotel_has_an_average_rating
    support: 20
    probability: 0.6551
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1532
    source: compiled
    evidence:
      - star-1273#6
  - rule: IF customer what_s_the_rating_for_the_hilton, after the_hyatt_is_available_then_should_i_book THEN say the_hilton_hotel_has_an_average_rating_4
    support: 9
    probability: 0.6113
    source: compiled
    evidence:
      - star-2317#6
  - rule: IF customer what_s_the_rating_for_the_hilton, after the_shadyside_inn_has_an_average_rating_4 THEN say the_hyatt_hotel_has_an_average_rating
    support: 18
    probability: 0.8462
    source: compiled
    evidence:
      - star-3386#3
  - rule: IF customer what_s_the_rating_for_the_hilton, after the_hyatt_hotel_has_an_average_rating THEN say the_hilton_hotel_has_an_average_rating_5
    support: 17
    probability: 0.8261
    source: compiled
    evidence:
      - star-3386#4
  - rule: IF customer what_s_the_rating_for_the_hilton, after the_hyatt_in_the_north_has_an_average THEN say the_hyatt_hotel_in_the_west
    support: 11
    probability: 0.8124
    source: compiled
    evidence:
      - star-3522#2
  - rule: IF customer what_s_the_rating_for_the_hilton, topic category THEN say ok_i_have_found_the_hyatt_hotel_located_2
    support: 4
    probability: 0.2153
    alternatives:
      ok_i_have_found_the_hilton_hotel_located_2: 0.191
      ok_i_have_found_the_shadyside_inn_located_2: 0.1744
      ok_i_have_found_the_shadyside_inn_located_9: 0.1204
    source: compiled
    evidence:
      - star-690#4
  - rule: IF customer i_just_remembered_my_friend_stayed THEN say the_hyatt_hotel_has_an_average_rating
    support: 12
    probability: 0.6316
    alternatives:
      ok_i_have_found_the_hilton_hotel_located_4: 0.2632
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1053
    source: compiled
    evidence:
      - star-597#2
      - star-652#6
      - star-690#6
  - rule: IF customer i_just_remembered_my_friend_stayed, after would_you_like_to_search_for_any_more THEN say the_hyatt_hotel_has_an_average_rating_3
    support: 28
    probability: 0.4511
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.2901
      ok_i_have_found_the_hyatt_hotel_located_8: 0.2384
    source: compiled
    evidence:
      - star-652#6
      - star-1303#6
      - star-2889#6
  - rule: IF customer i_just_remembered_my_friend_stayed, after i_can_narrow_the_search_down_by_name THEN say ok_i_have_found_the_hyatt_hotel_located
    support: 16
    probability: 0.5511
    alternatives:
      name_location_cost_rating: 0.2163
      the_old_town_inn_has_an_average_rating: 0.1763
    source: compiled
    evidence:
      - star-739#6
  - rule: IF customer i_just_remembered_my_friend_stayed, after goodbye_2 THEN say the_hilton_hotel_has_an_average_rating_2
    support: 19
    probability: 0.9277
    source: compiled
    evidence:
      - star-1764#6
  - rule: IF customer i_just_remembered_my_friend_stayed, after hello_how_can_i_help THEN say the_hilton_hotel_has_an_average_rating_5
    support: 33
    probability: 0.6238
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1457
    source: compiled
    evidence:
      - star-1994#7
  - rule: IF customer i_just_remembered_my_friend_stayed, after ok_i_have_found_the_hilton_hotel_located_2 THEN say the_hyatt_hotel_has_an_average_rating_3
    support: 14
    probability: 0.4545
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.3757
      ok_i_have_found_the_hyatt_hotel_located: 0.1253
    source: compiled
    evidence:
      - star-3406#4
  - rule: IF customer i_just_remembered_my_friend_stayed, after ok_i_have_found_the_shadyside_inn_located_7 THEN say ok_i_have_found_the_hyatt_hotel_located_6
    support: 8
    probability: 0.596
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.3048
    source: compiled
    evidence:
      - star-3621#4
  - rule: IF customer i_just_remembered_my_friend_stayed, after the_hilton_hotel_has_an_average_rating_3 THEN say the_hyatt_hotel_has_an_average_rating_2
    support: 22
    probability: 0.8162
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1397
    source: compiled
    evidence:
      - star-4176#7
  - rule: IF customer i_just_remembered_my_friend_stayed, topic category THEN say ok_i_have_found_the_hyatt_hotel_located_2
    support: 6
    probability: 0.2357
    alternatives:
      ok_i_have_found_the_hilton_hotel_located_2: 0.19
      ok_i_have_found_the_shadyside_inn_located_2: 0.1718
      ok_i_have_found_the_shadyside_inn_located_9: 0.118
    source: compiled
    evidence:
      - star-652#6
      - star-2999#6
      - star-3621#4
  - rule: IF customer and_the_hilton_in_the_east THEN say the_hilton_hotel_has_an_average_rating_2
    support: 10
    probability: 0.5
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_5: 0.4
      the_hyatt_in_the_east_is_rated: 0.1
    source: compiled
    evidence:
      - star-640#2
      - star-740#3
      - star-740#6
  - rule: IF customer and_the_hilton_in_the_east, after the_shadyside_inn_has_an_average_rating_4 THEN say the_shadyside_inn_has_an_average_rating_3
    support: 19
    probability: 0.7813
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1518
    source: compiled
    evidence:
      - star-740#3
  - rule: IF customer and_the_hilton_in_the_east, after is_there_anything_else_that_i_can THEN say the_hilton_hotel_has_an_average_rating_3
    support: 80
    probability: 0.5306
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_6: 0.2549
      start_and_end_dates: 0.1071
    source: compiled
    evidence:
      - star-740#6
      - star-2803#2
      - star-3376#6
  - rule: IF customer and_the_hilton_in_the_east, after the_old_town_inn_has_an_average_rating_5 THEN say the_hilton_hotel_has_an_average_rating_4
    support: 17
    probability: 0.8945
    source: compiled
    evidence:
      - star-897#3
      - star-4300#4
  - rule: IF customer and_the_hilton_in_the_east, after ok_i_have_found_the_hilton_hotel_located THEN say ok_i_have_found_the_hilton_hotel_located_3
    support: 13
    probability: 0.7837
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1587
    source: compiled
    evidence:
      - star-946#3
  - rule: IF customer and_the_hilton_in_the_east, after i_can_narrow_the_search_down_by_name THEN say ok_i_have_found_the_hilton_hotel_located_4
    support: 18
    probability: 0.8425
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1389
    source: compiled
    evidence:
      - star-946#6
      - star-1438#1
  - rule: IF customer and_the_hilton_in_the_east, after would_you_like_to_search_for_any_more THEN say the_hilton_hotel_has_an_average_rating
    support: 28
    probability: 0.4223
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.4121
      yes_2: 0.1238
    source: compiled
    evidence:
      - star-1303#2
  - rule: IF customer and_the_hilton_in_the_east, after the_old_town_inn_has_an_average_rating_2 THEN say the_hilton_hotel_has_an_average_rating_3
    support: 25
    probability: 0.7817
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1735
    source: compiled
    evidence:
      - star-1964#4
  - rule: IF customer and_the_hilton_in_the_east, after the_hyatt_hotel_has_an_average_rating_5 THEN say the_hyatt_hotel_has_an_average_rating
    support: 18
    probability: 0.8853
    source: compiled
    evidence:
      - star-2363#3
  - rule: IF customer and_the_hilton_in_the_east, after the_hilton_hotel_has_an_average_rating THEN say the_hilton_hotel_has_an_average_rating_5
    support: 22
    probability: 0.6267
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.3224
    source: compiled
    evidence:
      - star-2565#3
      - star-3511#2
      - star-4390#3
  - rule: IF customer i_need_to_make_a_service_request THEN say could_i_get_your_name_please
    support: 5
    probability: 0.7143
    alternatives:
      right_please_let_us_know_your_request_now: 0.2857
    source: compiled
    evidence:
      - star-7#1
      - star-289#1
      - star-535#1
  - rule: IF customer i_need_to_make_a_service_request, after i_am_sorry_i_don_t_quite_understand THEN say right_please_let_us_know_your_request_now
    support: 2
    probability: 0.6362
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1027
    source: compiled
    evidence:
      - star-3921#2
  - rule: IF customer my_name_is_ben_i_want_to_reserve THEN say i_m_very_sorry_but_there_is_no_4
    support: 5
    probability: 0.3846
    alternatives:
      may_i_have_your_name_please: 0.3077
      alright_the_hyatt_hotel_ticks_all: 0.1538
      do_you_have_any_requests: 0.1538
    source: compiled
    evidence:
      - star-461#1
      - star-868#0
      - star-1800#0
  - rule: IF customer my_name_is_ben_i_want_to_reserve, after hello_how_can_i_help THEN say may_i_have_your_name_please
    support: 62
    probability: 0.7634
    source: compiled
    evidence:
      - star-461#1
      - star-2086#1
      - star-2966#1
  - rule: IF customer my_name_is_ben_i_want_to_reserve, topic opening THEN say may_i_have_your_name_please
    support: 6
    probability: 0.1973
    alternatives:
      when_are_you_arriving: 0.1398
    source: compiled
    evidence:
      - star-461#1
      - star-868#0
      - star-1800#0
  - rule: IF customer no_that_s_it_thanks THEN say thank_you_and_goodbye
    support: 9
    probability: 0.5
    alternatives:
      goodbye_2: 0.3889
      i_m_very_sorry_but_there_is_no_4: 0.1111
    source: compiled
    evidence:
      - star-399#2
      - star-413#2
      - star-417#6
  - rule: IF customer no_that_s_it_thanks, after do_you_have_any_other_requests THEN say i_m_very_sorry_but_there_is_no_4
    support: 5
    probability: 0.5646
    alternatives:
      may_i_have_your_name_please: 0.1483
      thank_you_and_goodbye: 0.1133
    source: compiled
    evidence:
      - star-399#2
      - star-413#2
      - star-424#2
  - rule: IF customer no_that_s_it_thanks, after is_there_anything_else_that_i_can THEN say goodbye_2
    support: 41
    probability: 0.5173
    alternatives:
      thank_you_and_goodbye: 0.3738
    source: compiled
    evidence:
      - star-417#6
      - star-640#7
      - star-961#8
  - rule: IF customer no_that_s_it_thanks, after would_you_like_to_search_for_any_more THEN say goodbye_2
    support: 20
    probability: 0.8699
    source: compiled
    evidence:
      - star-690#8
  - rule: IF customer no_that_s_it_thanks, topic rated THEN say goodbye_2
    support: 14
    probability: 0.6419
    alternatives:
      is_there_anything_else_that_i_can: 0.2936
    source: compiled
    evidence:
      - star-640#7
      - star-690#8
      - star-961#8
  - rule: IF customer i_see THEN say is_there_anything_else_that_i_can
    support: 16
    probability: 0.7619
    alternatives:
      would_you_like_to_search_for_any_more: 0.1429
    source: compiled
    evidence:
      - star-288#5
      - star-587#2
      - star-818#1
  - rule: IF customer i_see, after what_price_range_are_you_looking THEN say ok_i_have_found_the_hilton_hotel_located_2
    support: 2
    probability: 0.4291
    alternatives:
      is_there_anything_else_that_i_can: 0.2132
    source: compiled
    evidence:
      - star-3406#3
  - rule: IF customer hi_there_i_am_looking_for_a_hilton THEN say i_can_narrow_the_search_down_by_name
    support: 2
    probability: 0.0325
    source: compiled
    evidence:
      - star-950#0
      - star-1188#0
      - star-1316#1
  - rule: IF customer hi_there_i_am_looking_for_a_hilton, after hello_how_can_i_help THEN say the_hyatt_in_the_north_has_an_average
    support: 2
    probability: 0.1566
    alternatives:
      the_old_town_inn_is_in_the_cheap: 0.1398
      any_particular_location_you_would_like_to_stay: 0.134
      may_i_have_your_name_please: 0.1248
    source: compiled
    evidence:
      - star-1316#1
      - star-2363#1
      - star-2553#1
  - rule: IF customer hi_there_i_am_looking_for_a_hilton, after the_old_town_inn_has_an_average_rating THEN say i_am_sorry_i_don_t_quite_understand
    support: 2
    probability: 0.315
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.227
      any_particular_location_you_would_like_to_stay: 0.2134
    source: compiled
    evidence:
      - star-1456#7
  - rule: IF customer hi_there_i_am_looking_for_a_hilton, after the_shadyside_inn_has_an_average_rating_2 THEN say would_you_like_to_search_for_any_more
    support: 2
    probability: 0.269
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.2269
      i_am_sorry_i_don_t_quite_understand: 0.1833
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1035
    source: compiled
    evidence:
      - star-4278#5
  - rule: IF customer ah_i_just_remembered_west_is_a_bit THEN say the_hilton_hotel_has_an_average_rating_3
    support: 3
    probability: 0.6
    alternatives:
      ok_i_have_found_the_hilton_hotel_located_3: 0.4
    source: compiled
    evidence:
      - star-879#3
      - star-1126#2
      - star-1446#6
  - rule: IF customer ah_i_just_remembered_west_is_a_bit, after the_old_town_inn_has_an_average_rating THEN say the_old_town_inn_has_an_average_rating_3
    support: 20
    probability: 0.7886
    source: compiled
    evidence:
      - star-879#3
  - rule: IF customer ah_i_just_remembered_west_is_a_bit, after ok_i_have_found_the_hilton_hotel_located_6 THEN say ok_i_have_found_the_hilton_hotel_located_3
    support: 3
    probability: 0.6377
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1049
    source: compiled
    evidence:
      - star-1471#3
  - rule: IF customer yes THEN say i_m_sorry_but_your_booking_request_failed
    support: 7
    probability: 0.4667
    alternatives:
      ok_i_ve_successfully_completed_this_hotel: 0.4
      your_request_has_been_submitted_successfully_3: 0.1333
    source: compiled
    evidence:
      - star-127#6
      - star-160#4
      - star-262#8
  - rule: IF customer yes, after your_request_has_been_submitted_successfully_5 THEN say your_request_has_been_submitted_successfully_5
    support: 3
    probability: 0.6724
    alternatives:
      thank_you_and_goodbye: 0.1366
    source: compiled
    evidence:
      - star-160#4
  - rule: IF customer yes, after alright_the_shadyside_inn_ticks_all THEN say ok_i_ve_successfully_completed_this_hotel
    support: 28
    probability: 0.4483
    alternatives:
      i_m_sorry_but_your_booking_request_failed: 0.4437
    source: compiled
    evidence:
      - star-975#6
      - star-4367#3
  - rule: IF customer that_s_all_thanks THEN say goodbye_2
    support: 8
    probability: 0.5714
    alternatives:
      thank_you_and_goodbye: 0.4286
    source: compiled
    evidence:
      - star-584#8
      - star-1127#9
      - star-1134#9
  - rule: IF customer that_s_all_thanks, after ok_i_ve_successfully_completed_this_hotel THEN say thank_you_and_goodbye
    support: 58
    probability: 0.7946
    source: compiled
    evidence:
      - star-1400#8
      - star-1872#7
  - rule: IF customer that_s_all_thanks, topic closing THEN say thank_you_and_goodbye
    support: 13
    probability: 0.4937
    alternatives:
      is_there_anything_else_that_i_can: 0.1758
      good_bye: 0.1274
    source: compiled
    evidence:
      - star-1134#9
      - star-1400#8
      - star-1872#7
  - rule: IF customer what_s_it_s_rating THEN say the_hyatt_hotel_has_an_average_rating_4
    support: 10
    probability: 0.8333
    alternatives:
      ok_i_have_found_the_hilton_hotel_located_4: 0.1667
    source: compiled
    evidence:
      - star-122#6
      - star-698#1
      - star-1271#1
  - rule: IF customer what_s_it_s_rating, after i_m_sorry_but_your_booking_request_failed THEN say unfortunately_there_are_no_hotels_that_match
    support: 3
    probability: 0.6521
    alternatives:
      thank_you_and_goodbye: 0.1043
    source: compiled
    evidence:
      - star-122#6
  - rule: IF customer what_s_it_s_rating, after yes_2 THEN say the_hilton_hotel_has_an_average_rating
    support: 11
    probability: 0.7764
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1076
    source: compiled
    evidence:
      - star-698#1
      - star-2452#2
  - rule: IF customer what_s_it_s_rating, after the_old_town_inn_is_in_the_cheap THEN say the_old_town_inn_has_an_average_rating
    support: 13
    probability: 0.9284
    source: compiled
    evidence:
      - star-1456#6
      - star-2481#1
  - rule: IF customer what_s_it_s_rating, after the_hyatt_in_the_north_has_an_average THEN say the_old_town_inn_has_an_average_rating_3
    support: 12
    probability: 0.8814
    source: compiled
    evidence:
      - star-4176#3
  - rule: IF customer i_want_to_know_the_rating THEN say the_old_town_inn_has_an_average_rating
    support: 10
    probability: 0.8333
    alternatives:
      any_particular_location_you_would_like_to_stay: 0.1667
    source: compiled
    evidence:
      - star-1112#0
      - star-1112#3
      - star-1186#2
  - rule: IF customer i_want_to_know_the_rating, after what_price_range_are_you_looking THEN say the_shadyside_inn_has_an_average_rating_2
    support: 11
    probability: 0.6783
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.2095
    source: compiled
    evidence:
      - star-1186#2
      - star-1983#2
  - rule: IF customer i_want_to_know_the_rating, after the_old_town_inn_is_in_the_cheap THEN say the_hilton_hotel_has_an_average_rating
    support: 14
    probability: 0.9136
    source: compiled
    evidence:
      - star-1228#1
  - rule: IF customer i_want_to_know_the_rating, after hello_how_can_i_help THEN say any_particular_location_you_would_like_to_stay
    support: 7
    probability: 0.5291
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.2314
      i_can_narrow_the_search_down_by_name: 0.1241
    source: compiled
    evidence:
      - star-1471#1
      - star-4141#1
      - star-4378#1
  - rule: IF customer i_want_to_know_the_rating, after the_old_town_inn_has_an_average_rating THEN say the_old_town_inn_has_an_average_rating_5
    support: 27
    probability: 0.7556
    alternatives:
      any_particular_location_you_would_like_to_stay: 0.1907
    source: compiled
    evidence:
      - star-1757#3
  - rule: IF customer i_want_to_know_the_rating, after do_you_have_any_preferences_ratingwise THEN say the_old_town_inn_has_an_average_rating_2
    support: 10
    probability: 0.5376
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.3286
    source: compiled
    evidence:
      - star-1808#1
  - rule: IF customer check_whether_there_is_a_shadyside_inn THEN say the_hilton_hotel_has_an_average_rating_2
    support: 7
    probability: 0.7
    alternatives:
      ok_i_have_found_the_shadyside_inn_located_2: 0.3
    source: compiled
    evidence:
      - star-754#2
      - star-1405#2
      - star-1405#3
  - rule: IF customer check_whether_there_is_a_shadyside_inn, after is_there_anything_else_that_i_can THEN say the_old_town_inn_has_an_average_rating_4
    support: 77
    probability: 0.7303
    source: compiled
    evidence:
      - star-754#2
  - rule: IF customer check_whether_there_is_a_shadyside_inn, after would_you_like_to_search_for_any_more THEN say ok_i_have_found_the_shadyside_inn_located_8
    support: 12
    probability: 0.4803
    alternatives:
      the_hyatt_hotel_has_an_average_rating_5: 0.4171
    source: compiled
    evidence:
      - star-1405#2
      - star-2519#2
      - star-2604#2
  - rule: IF customer check_whether_there_is_a_shadyside_inn, after ok_i_have_found_the_shadyside_inn_located_8 THEN say ok_i_have_found_the_shadyside_inn_located_2
    support: 4
    probability: 0.8634
    source: compiled
    evidence:
      - star-1405#3
      - star-4379#3
  - rule: IF customer check_whether_there_is_a_shadyside_inn, after the_hyatt_hotel_has_an_average_rating_5 THEN say the_hyatt_hotel_has_an_average_rating_4
    support: 15
    probability: 0.9007
    source: compiled
    evidence:
      - star-2519#3
  - rule: IF customer check_whether_there_is_a_shadyside_inn, after the_shadyside_inn_has_an_average_rating_2 THEN say the_shadyside_inn_has_an_average_rating
    support: 17
    probability: 0.7254
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1768
    source: compiled
    evidence:
      - star-2604#3
  - rule: IF customer check_whether_there_is_a_shadyside_inn, topic category THEN say ok_i_have_found_the_shadyside_inn_located_2
    support: 4
    probability: 0.2092
    alternatives:
      ok_i_have_found_the_hilton_hotel_located_2: 0.1819
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1653
      ok_i_have_found_the_shadyside_inn_located_9: 0.1276
    source: compiled
    evidence:
      - star-1405#2
      - star-1405#3
      - star-3491#3
  - rule: IF customer search_for_hyatt_hotel_near_the_west_part THEN say the_hilton_hotel_has_an_average_rating_3
    support: 5
    probability: 0.625
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_8: 0.375
    source: compiled
    evidence:
      - star-699#0
      - star-760#0
      - star-1228#0
  - rule: IF customer search_for_hyatt_hotel_near_the_west_part, after hello_how_can_i_help THEN say the_shadyside_inn_has_an_average_rating_2
    support: 26
    probability: 0.3017
    alternatives:
      the_old_town_inn_is_in_the_cheap: 0.1725
      ok_i_have_found_the_hyatt_hotel_located_8: 0.1664
    source: compiled
    evidence:
      - star-3396#1
      - star-4040#1
  - rule: IF customer yes_please_book THEN say ok_i_ve_successfully_completed_this_hotel
    support: 11
    probability: 0.6875
    alternatives:
      i_m_sorry_but_your_booking_request_failed: 0.3125
    source: compiled
    evidence:
      - star-364#5
      - star-812#8
      - star-859#2
  - rule: IF customer my_name_is_ben THEN say when_are_you_arriving
    support: 4
    probability: 0.3636
    alternatives:
      at_what_hotel_are_you_currently_staying: 0.2727
      alright_the_old_town_inn_ticks_all: 0.1818
      i_m_very_sorry_but_there_is_no_2: 0.1818
    source: compiled
    evidence:
      - star-86#2
      - star-321#2
      - star-663#1
  - rule: IF customer my_name_is_ben, after could_i_get_your_name_please THEN say at_what_hotel_are_you_currently_staying
    support: 13
    probability: 0.615
    alternatives:
      could_you_provide_your_room_number_please: 0.2358
      your_request_has_been_submitted_successfully_2: 0.1221
    source: compiled
    evidence:
      - star-321#2
      - star-2014#1
      - star-2901#6
  - rule: IF customer my_name_is_ben, topic door THEN say at_what_hotel_are_you_currently_staying
    support: 5
    probability: 0.2299
    alternatives:
      at_what_time_would: 0.1228
      right_please_let_us_know_your_request_now: 0.1169
      your_request_has_been_submitted_successfully: 0.1032
    source: compiled
    evidence:
      - star-86#2
      - star-321#2
      - star-2014#1
  - rule: IF customer great_i_really_don_t_wont_to_go THEN say is_there_anything_else_that_i_can
    support: 3
    probability: 0.4286
    alternatives:
      i_m_sorry_but_your_booking_request_failed: 0.2857
      thank_you_and_goodbye: 0.2857
    source: compiled
    evidence:
      - star-1108#6
      - star-1378#6
      - star-1451#6
  - rule: IF customer great_i_really_don_t_wont_to_go, after alright_the_shadyside_inn_ticks_all THEN say i_m_sorry_but_your_booking_request_failed
    support: 13
    probability: 0.6886
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.1791
    source: compiled
    evidence:
      - star-1451#6
  - rule: IF customer great_i_really_don_t_wont_to_go, after ok_i_ve_successfully_completed_this_hotel THEN say thank_you_and_goodbye
    support: 55
    probability: 0.5372
    alternatives:
      i_am_sorry_i_don_t_quite_understand_2: 0.139
      is_there_anything_else_that_i_can: 0.1367
      i_m_sorry_but_your_booking_request_failed: 0.1078
    source: compiled
    evidence:
      - star-1477#6
  - rule: IF customer great_i_really_don_t_wont_to_go, after what_hotel_would_you_like_to_stay THEN say i_m_sorry_but_your_booking_request_failed
    support: 2
    probability: 0.2335
    alternatives:
      when_are_you_arriving: 0.1916
      alright_the_old_town_inn_ticks_all: 0.1863
    source: compiled
    evidence:
      - star-3854#6
  - rule: IF customer great_i_really_don_t_wont_to_go, after the_old_town_inn_has_an_average_rating_4 THEN say would_you_like_to_search_for_any_more
    support: 4
    probability: 0.4373
    alternatives:
      is_there_anything_else_that_i_can: 0.3974
    source: compiled
    evidence:
      - star-4318#5
  - rule: IF customer i_need_to_find_a_hotel_can THEN say ok_i_have_found_the_hyatt_hotel_located_5
    support: 4
    probability: 0.25
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.1875
      i_can_narrow_the_search_down_by_name: 0.1875
      do_you_have_any_preferences_ratingwise: 0.125
    source: compiled
    evidence:
      - star-652#0
      - star-690#5
      - star-739#0
  - rule: IF customer i_need_to_find_a_hotel_can, after ok_i_have_found_the_hyatt_hotel_located_2 THEN say i_am_sorry_i_don_t_quite_understand
    support: 4
    probability: 0.5807
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.2403
    source: compiled
    evidence:
      - star-690#5
  - rule: IF customer i_need_to_find_a_hotel_can, after the_old_town_inn_is_in_the_cheap THEN say i_am_sorry_i_don_t_quite_understand
    support: 4
    probability: 0.7717
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1153
    source: compiled
    evidence:
      - star-746#5
  - rule: IF customer i_need_to_find_a_hotel_can, after hello_how_can_i_help THEN say what_hotel_would_you_like_to_stay
    support: 8
    probability: 0.242
    alternatives:
      i_can_narrow_the_search_down_by_name: 0.2363
      ok_i_have_found_the_hyatt_hotel_located: 0.1036
    source: compiled
    evidence:
      - star-4490#1
  - rule: IF customer i_need_to_find_a_hotel_can, after what_hotel_would_you_like_to_stay THEN say do_you_have_any_preferences_ratingwise
    support: 2
    probability: 0.4602
    alternatives:
      what_hotel_would_you_like_to_stay: 0.1478
      ok_i_have_found_the_hyatt_hotel_located: 0.1211
    source: compiled
    evidence:
      - star-4869#3
  - rule: IF customer i_need_to_find_a_hotel_can, topic opening THEN say what_hotel_would_you_like_to_stay
    support: 3
    probability: 0.1394
    alternatives:
      when_are_you_arriving: 0.126
      may_i_have_your_name_please: 0.1237
    source: compiled
    evidence:
      - star-1127#0
      - star-3098#0
      - star-4490#1
  - rule: IF customer actually_i_need_to_change THEN say i_m_very_sorry_but_there_is_no_2
    support: 10
    probability: 0.5263
    alternatives:
      alright_the_hyatt_hotel_ticks_all: 0.2632
      may_i_have_your_name_please: 0.1053
      ok_i_ve_successfully_completed_this_hotel: 0.1053
    source: compiled
    evidence:
      - star-791#5
      - star-1093#5
      - star-1147#1
  - rule: IF customer actually_i_need_to_change, after i_m_very_sorry_but_there_is_no_3 THEN say i_m_very_sorry_but_there_is_no_3
    support: 21
    probability: 0.5366
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.189
      hello_those_dates_are_available_shall_i_book: 0.1709
    source: compiled
    evidence:
      - star-791#5
  - rule: IF customer actually_i_need_to_change, after thank_you_and_goodbye THEN say i_m_very_sorry_but_there_is_no_4
    support: 12
    probability: 0.6424
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.197
    source: compiled
    evidence:
      - star-1913#5
  - rule: IF customer actually_i_need_to_change, after alright_the_old_town_inn_ticks_all THEN say i_m_very_sorry_but_there_is_no
    support: 19
    probability: 0.3402
    alternatives:
      ok_i_ve_successfully_completed_this_hotel: 0.2314
      alright_the_old_town_inn_ticks_all: 0.1747
      i_m_sorry_but_your_booking_request_failed: 0.118
    source: compiled
    evidence:
      - star-1982#5
  - rule: IF customer actually_i_need_to_change, after alright_the_hyatt_hotel_ticks_all THEN say alright_the_hyatt_hotel_ticks_all
    support: 20
    probability: 0.3698
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.3323
      ok_i_ve_successfully_completed_this_hotel: 0.1747
      i_m_sorry_but_your_booking_request_failed: 0.1055
    source: compiled
    evidence:
      - star-2156#5
      - star-4363#5
  - rule: IF customer actually_i_need_to_change, after ok_i_have_found_the_hyatt_hotel_located_4 THEN say the_hilton_hotel_has_an_average_rating
    support: 2
    probability: 0.2299
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2136
      ok_i_have_found_the_hyatt_hotel_located: 0.1497
      alright_the_old_town_inn_ticks_all: 0.1109
    source: compiled
    evidence:
      - star-2565#2
  - rule: IF customer actually_i_need_to_change, after alright_the_shadyside_inn_ticks_all THEN say alright_the_hyatt_hotel_ticks_all
    support: 22
    probability: 0.3394
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2775
      ok_i_ve_successfully_completed_this_hotel: 0.2576
      i_m_sorry_but_your_booking_request_failed: 0.1128
    source: compiled
    evidence:
      - star-2871#3
  - rule: IF customer actually_i_need_to_change, after ok_i_ve_successfully_completed_this_hotel THEN say ok_i_ve_successfully_completed_this_hotel
    support: 16
    probability: 0.2822
    alternatives:
      hello_those_dates_are_available_shall_i_book: 0.2329
      i_m_very_sorry_but_there_is_no: 0.2011
      alright_the_old_town_inn_ticks_all: 0.1177
    source: compiled
    evidence:
      - star-2978#5
      - star-3359#3
  - rule: IF customer what_about_the_shadyside_inn_in_the_center THEN say the_hyatt_hotel_has_an_average_rating_2
    support: 14
    probability: 0.7778
    alternatives:
      ok_i_have_found_the_old_town_inn_3: 0.2222
    source: compiled
    evidence:
      - star-584#4
      - star-584#6
      - star-597#3
  - rule: IF customer what_about_the_shadyside_inn_in_the_center, after is_there_anything_else_that_i_can THEN say the_hilton_hotel_has_an_average_rating_4
    support: 82
    probability: 0.8056
    source: compiled
    evidence:
      - star-584#4
      - star-584#6
      - star-3890#2
  - rule: IF customer what_about_the_shadyside_inn_in_the_center, after the_hyatt_hotel_has_an_average_rating THEN say the_hyatt_hotel_has_an_average_rating_4
    support: 22
    probability: 0.8357
    source: compiled
    evidence:
      - star-597#3
  - rule: IF customer what_about_the_shadyside_inn_in_the_center, after the_shadyside_inn_has_an_average_rating_3 THEN say the_shadyside_inn_has_an_average_rating_2
    support: 23
    probability: 0.7273
    alternatives:
      the_hyatt_hotel_in_the_center_of_town: 0.2077
    source: compiled
    evidence:
      - star-698#2
      - star-4632#2
  - rule: IF customer what_about_the_shadyside_inn_in_the_center, after ok_i_have_found_the_old_town_inn_3 THEN say ok_i_have_found_the_shadyside_inn_located_3
    support: 6
    probability: 0.5861
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.141
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1306
    source: compiled
    evidence:
      - star-950#4
  - rule: IF customer what_about_the_shadyside_inn_in_the_center, after the_old_town_inn_has_an_average_rating THEN say the_shadyside_inn_has_an_average_rating_3
    support: 31
    probability: 0.8604
    source: compiled
    evidence:
      - star-1112#4
  - rule: IF customer what_about_the_shadyside_inn_in_the_center, after when_are_you_arriving THEN say when_will_you_be_leaving_again
    support: 27
    probability: 0.7084
    alternatives:
      the_hyatt_hotel_in_the_center_of_town: 0.1108
    source: compiled
    evidence:
      - star-1451#3
  - rule: IF customer what_about_the_shadyside_inn_in_the_center, after the_hyatt_hotel_has_an_average_rating_3 THEN say the_shadyside_inn_has_an_average_rating_5
    support: 22
    probability: 0.8775
    source: compiled
    evidence:
      - star-2421#4
  - rule: IF customer what_about_the_shadyside_inn_in_the_center, after ok_i_have_found_the_hyatt_hotel_located_4 THEN say ok_i_have_found_the_old_town_inn_3
    support: 10
    probability: 0.6278
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.2825
    source: compiled
    evidence:
      - star-2472#4
  - rule: IF customer what_about_the_shadyside_inn_in_the_center, after i_am_sorry_to_inform THEN say the_shadyside_inn_has_an_average_rating_3
    support: 14
    probability: 0.4585
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1965
      is_there_anything_else_that_i_can: 0.1469
    source: compiled
    evidence:
      - star-2490#6
  - rule: IF customer what_about_the_shadyside_inn_in_the_center, after you_re_welcome_can_i_help THEN say the_shadyside_inn_has_an_average_rating
    support: 15
    probability: 0.7149
    source: compiled
    evidence:
      - star-3511#4
  - rule: IF customer what_about_the_shadyside_inn_in_the_center, after the_shadyside_inn_has_an_average_rating THEN say the_hyatt_hotel_has_an_average_rating_3
    support: 21
    probability: 0.733
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1166
    source: compiled
    evidence:
      - star-3517#2
  - rule: IF customer what_about_the_shadyside_inn_in_the_center, after the_hilton_hotel_has_an_average_rating_4 THEN say the_shadyside_inn_has_an_average_rating_2
    support: 26
    probability: 0.9116
    source: compiled
    evidence:
      - star-4278#4
  - rule: IF customer no_that_will_be_all THEN say thank_you_and_goodbye
    support: 9
    probability: 0.6923
    alternatives:
      goodbye_2: 0.3077
    source: compiled
    evidence:
      - star-205#4
      - star-897#5
      - star-1112#5
  - rule: IF customer no_that_will_be_all, after would_you_like_to_search_for_any_more THEN say goodbye_2
    support: 16
    probability: 0.7461
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1318
    source: compiled
    evidence:
      - star-2895#4
      - star-4509#8
  - rule: IF customer no_that_will_be_all, after when_are_you_arriving THEN say alright_the_hilton_hotel_ticks_all
    support: 20
    probability: 0.4419
    alternatives:
      when_will_you_be_leaving_again: 0.1303
    source: compiled
    evidence:
      - star-3077#3
  - rule: IF customer no_that_will_be_all, topic rated THEN say goodbye_2
    support: 11
    probability: 0.578
    alternatives:
      is_there_anything_else_that_i_can: 0.3014
    source: compiled
    evidence:
      - star-897#5
      - star-1112#5
      - star-1938#3
  - rule: IF customer okay THEN say is_there_anything_else_that_i_can
    support: 7
    probability: 0.7778
    alternatives:
      thank_you_and_goodbye: 0.2222
    source: compiled
    evidence:
      - star-1135#6
      - star-1757#4
      - star-1765#4
  - rule: IF customer okay, after alright_the_shadyside_inn_ticks_all THEN say i_m_sorry_but_your_booking_request_failed
    support: 12
    probability: 0.507
    alternatives:
      that_sounds_fun_enjoy: 0.2378
    source: compiled
    evidence:
      - star-2961#7
  - rule: IF customer my_partner_doesn_t_like_the_franchise THEN say the_hilton_hotel_has_an_average_rating_4
    support: 6
    probability: 1.0
    source: compiled
    evidence:
      - star-640#4
      - star-711#4
      - star-879#4
  - rule: IF customer my_partner_doesn_t_like_the_franchise, after the_hilton_hotel_has_an_average_rating_3 THEN say the_shadyside_inn_has_an_average_rating_2
    support: 16
    probability: 0.8449
    source: compiled
    evidence:
      - star-640#4
  - rule: IF customer my_partner_doesn_t_like_the_franchise, after the_old_town_inn_has_an_average_rating_3 THEN say the_hilton_hotel_has_an_average_rating_5
    support: 16
    probability: 0.8374
    source: compiled
    evidence:
      - star-879#4
  - rule: IF customer my_partner_doesn_t_like_the_franchise, after ok_i_have_found_the_hyatt_hotel_located_2 THEN say ok_i_have_found_the_shadyside_inn_located_2
    support: 2
    probability: 0.4458
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.2724
    source: compiled
    evidence:
      - star-1271#4
  - rule: IF customer my_partner_doesn_t_like_the_franchise, after the_old_town_inn_has_an_average_rating_2 THEN say the_hyatt_hotel_has_an_average_rating_2
    support: 21
    probability: 0.8777
    source: compiled
    evidence:
      - star-2305#4
  - rule: IF customer my_partner_doesn_t_like_the_franchise, after ok_i_have_found_the_shadyside_inn_located_4 THEN say ok_i_have_found_the_hilton_hotel_located_5
    support: 3
    probability: 0.4128
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.2852
      the_old_town_inn_has_an_average_rating: 0.1397
    source: compiled
    evidence:
      - star-3192#5
  - rule: IF customer my_partner_doesn_t_like_the_franchise, after ok_i_have_found_the_hyatt_hotel_located_7 THEN say the_old_town_inn_has_an_average_rating_3
    support: 6
    probability: 0.3545
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.3107
      ok_i_have_found_the_hyatt_hotel_located_2: 0.2108
    source: compiled
    evidence:
      - star-4490#4
  - rule: IF customer my_partner_doesn_t_like_the_franchise, topic category THEN say ok_i_have_found_the_shadyside_inn_located_2
    support: 2
    probability: 0.1976
    alternatives:
      ok_i_have_found_the_hilton_hotel_located_2: 0.1925
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1867
      ok_i_have_found_the_shadyside_inn_located_9: 0.1273
    source: compiled
    evidence:
      - star-1271#4
  - rule: IF customer i_need_more_towels_please THEN say your_request_has_been_submitted_successfully_4
    support: 5
    probability: 0.5
    alternatives:
      at_what_hotel_are_you_currently_staying: 0.3
      at_what_time_would: 0.2
    source: compiled
    evidence:
      - star-35#4
      - star-289#5
      - star-289#6
  - rule: IF customer i_need_more_towels_please, after right_please_let_us_know_your_request_now THEN say your_request_has_been_submitted_successfully
    support: 11
    probability: 0.5482
    alternatives:
      at_what_time_would: 0.1356
      i_am_sorry_to_inform: 0.1283
    source: compiled
    evidence:
      - star-35#4
      - star-289#5
      - star-2247#4
  - rule: IF customer i_need_more_towels_please, after ok_i_have_found_the_hyatt_hotel_located THEN say ok_i_have_found_the_hilton_hotel_located_3
    support: 5
    probability: 0.3635
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.2654
    source: compiled
    evidence:
      - star-746#1
  - rule: IF customer i_need_more_towels_please, after at_what_time_would THEN say your_request_has_been_submitted_successfully_2
    support: 21
    probability: 0.7912
    alternatives:
      at_what_time_would: 0.1251
    source: compiled
    evidence:
      - star-1828#1
      - star-2014#5
      - star-3634#2
  - rule: IF customer i_need_more_towels_please, after could_you_provide_your_room_number_please THEN say at_what_time_would
    support: 5
    probability: 0.4756
    alternatives:
      your_request_has_been_submitted_successfully: 0.2955
      at_what_hotel_are_you_currently_staying: 0.1248
    source: compiled
    evidence:
      - star-1914#2
  - rule: IF customer i_need_more_towels_please, after hello_how_can_i_help THEN say at_what_hotel_are_you_currently_staying
    support: 14
    probability: 0.4047
    alternatives:
      may_i_have_your_name_please: 0.1364
      your_request_has_been_submitted_successfully: 0.1307
      what_hotel_would_you_like_to_stay: 0.1193
    source: compiled
    evidence:
      - star-2635#1
      - star-4167#1
  - rule: IF customer rating_of_hilton_hotel_in_the_center_part THEN say the_hilton_hotel_has_an_average_rating_3
    support: 8
    probability: 0.5714
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.2857
      there_are_a_lot_of_great_amenities: 0.1429
    source: compiled
    evidence:
      - star-584#2
      - star-640#5
      - star-889#4
  - rule: IF customer rating_of_hilton_hotel_in_the_center_part, after the_hyatt_hotel_has_an_average_rating THEN say the_hyatt_hotel_has_an_average_rating_4
    support: 16
    probability: 0.7894
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1078
    source: compiled
    evidence:
      - star-584#2
  - rule: IF customer rating_of_hilton_hotel_in_the_center_part, after the_hyatt_hotel_has_an_average_rating_2 THEN say the_hilton_hotel_has_an_average_rating_2
    support: 10
    probability: 0.3987
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.3235
      i_am_sorry_i_don_t_quite_understand: 0.1511
    source: compiled
    evidence:
      - star-889#4
  - rule: IF customer rating_of_hilton_hotel_in_the_center_part, after the_hilton_hotel_has_an_average_rating_3 THEN say the_hilton_hotel_has_an_average_rating
    support: 18
    probability: 0.7736
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1559
    source: compiled
    evidence:
      - star-1228#3
  - rule: IF customer rating_of_hilton_hotel_in_the_center_part, after ok_i_have_found_the_shadyside_inn_located_3 THEN say ok_i_have_found_the_hyatt_hotel_located_4
    support: 7
    probability: 0.7837
    source: compiled
    evidence:
      - star-1330#4
  - rule: IF customer rating_of_hilton_hotel_in_the_center_part, after i_can_narrow_the_search_down_by_name THEN say ok_i_have_found_the_hyatt_hotel_located
    support: 15
    probability: 0.6882
    alternatives:
      the_hilton_hotel_has_an_average_rating_3: 0.2789
    source: compiled
    evidence:
      - star-3158#1
      - star-4595#1
  - rule: IF customer rating_of_hilton_hotel_in_the_center_part, after ok_i_have_found_the_hyatt_hotel_located_2 THEN say ok_i_have_found_the_hyatt_hotel_located
    support: 7
    probability: 0.5302
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.3074
    source: compiled
    evidence:
      - star-3756#3
  - rule: IF customer rating_of_hilton_hotel_in_the_center_part, after any_particular_location_you_would_like_to_stay THEN say ok_i_have_found_the_hyatt_hotel_located_4
    support: 8
    probability: 0.435
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.259
      the_hotel_is_south: 0.2541
    source: compiled
    evidence:
      - star-3756#7
  - rule: IF customer rating_of_hilton_hotel_in_the_center_part, after the_hyatt_hotel_has_an_average_rating_4 THEN say there_are_a_lot_of_great_amenities
    support: 2
    probability: 0.6381
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1599
    source: compiled
    evidence:
      - star-4430#3
  - rule: IF customer rating_of_hilton_hotel_in_the_center_part, after there_are_a_lot_of_great_amenities THEN say there_are_a_lot_of_great_amenities
    support: 2
    probability: 0.834
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1402
    source: compiled
    evidence:
      - star-4430#4
  - rule: IF customer i_need_to_make_a_reservation THEN say may_i_have_your_name_please
    support: 10
    probability: 1.0
    source: compiled
    evidence:
      - star-86#1
      - star-122#0
      - star-190#1
  - rule: IF customer i_need_to_make_a_reservation, after ok_i_have_found_the_hyatt_hotel_located_2 THEN say goodbye_2
    support: 2
    probability: 0.3301
    alternatives:
      may_i_have_your_name_please: 0.1995
    source: compiled
    evidence:
      - star-652#7
  - rule: IF customer i_need_to_make_a_reservation, after alright_the_old_town_inn_ticks_all THEN say i_m_very_sorry_but_there_is_no
    support: 10
    probability: 0.3328
    alternatives:
      ok_i_ve_successfully_completed_this_hotel: 0.1484
    source: compiled
    evidence:
      - star-2312#5
  - rule: IF customer i_need_to_make_a_reservation, topic closing THEN say i_m_very_sorry_but_there_is_no
    support: 4
    probability: 0.1288
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.1203
      i_m_very_sorry_but_there_is_no_2: 0.1157
      alright_the_shadyside_inn_ticks_all: 0.1117
    source: compiled
    evidence:
      - star-2312#5
  - rule: IF customer may_3rd_to_16th THEN say alright_the_hyatt_hotel_ticks_all
    support: 5
    probability: 0.4545
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2727
      may_i_have_your_name_please: 0.2727
    source: compiled
    evidence:
      - star-86#3
      - star-220#4
      - star-364#3
  - rule: IF customer may_3rd_to_16th, after what_hotel_would_you_like_to_stay THEN say alright_the_old_town_inn_ticks_all
    support: 10
    probability: 0.2837
    alternatives:
      when_are_you_arriving: 0.2827
      i_m_very_sorry_but_there_is_no: 0.1497
      may_i_have_your_name_please: 0.1407
    source: compiled
    evidence:
      - star-220#4
      - star-1163#2
      - star-1875#1
  - rule: IF customer what_about_in_the_north_i_hear THEN say the_shadyside_inn_has_an_average_rating_3
    support: 9
    probability: 0.6
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_3: 0.2667
      ok_i_have_found_the_old_town_inn: 0.1333
    source: compiled
    evidence:
      - star-902#3
      - star-998#2
      - star-1186#4
  - rule: IF customer what_about_in_the_north_i_hear, after the_hilton_hotel_has_an_average_rating_3 THEN say the_hilton_hotel_has_an_average_rating_5
    support: 19
    probability: 0.5646
    alternatives:
      the_hyatt_hotel_in_the_center_of_town: 0.2665
    source: compiled
    evidence:
      - star-902#3
  - rule: IF customer what_about_in_the_north_i_hear, after the_hyatt_hotel_has_an_average_rating_3 THEN say the_hyatt_hotel_has_an_average_rating_4
    support: 16
    probability: 0.8216
    alternatives:
      goodbye_2: 0.1062
    source: compiled
    evidence:
      - star-998#2
      - star-3189#3
  - rule: IF customer what_about_in_the_north_i_hear, after the_old_town_inn_has_an_average_rating_3 THEN say the_old_town_inn_has_an_average_rating
    support: 19
    probability: 0.7971
    source: compiled
    evidence:
      - star-1863#3
  - rule: IF customer what_about_in_the_north_i_hear, after ok_i_have_found_the_hilton_hotel_located_3 THEN say ok_i_have_found_the_hyatt_hotel_located_3
    support: 9
    probability: 0.6979
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.2324
    source: compiled
    evidence:
      - star-2277#3
      - star-4026#3
  - rule: IF customer what_about_in_the_north_i_hear, after the_old_town_inn_has_an_average_rating THEN say the_old_town_inn_has_an_average_rating_2
    support: 26
    probability: 0.8169
    source: compiled
    evidence:
      - star-2305#3
  - rule: IF customer what_about_in_the_north_i_hear, after ok_i_have_found_the_hyatt_hotel_located_7 THEN say ok_i_have_found_the_hyatt_hotel_located_3
    support: 7
    probability: 0.56
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1819
      the_old_town_inn_has_an_average_rating: 0.172
    source: compiled
    evidence:
      - star-4040#3
  - rule: IF customer what_is_the_rating_for_hyatt_hotel_near THEN say the_hilton_hotel_has_an_average_rating_5
    support: 7
    probability: 0.7
    alternatives:
      ok_i_have_found_the_shadyside_inn_located_2: 0.3
    source: compiled
    evidence:
      - star-840#0
      - star-889#0
      - star-1301#4
  - rule: IF customer what_is_the_rating_for_hyatt_hotel_near, after the_old_town_inn_has_an_average_rating_5 THEN say the_hilton_hotel_has_an_average_rating_2
    support: 15
    probability: 0.715
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.2099
    source: compiled
    evidence:
      - star-1301#4
  - rule: IF customer what_is_the_rating_for_hyatt_hotel_near, after the_hilton_hotel_has_an_average_rating_5 THEN say the_old_town_inn_has_an_average_rating
    support: 14
    probability: 0.8581
    source: compiled
    evidence:
      - star-1552#1
  - rule: IF customer what_is_the_rating_for_hyatt_hotel_near, after ok_i_have_found_the_hilton_hotel_located_2 THEN say ok_i_have_found_the_hyatt_hotel_located_2
    support: 5
    probability: 0.6873
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.2359
    source: compiled
    evidence:
      - star-4141#4
  - rule: IF customer what_is_the_rating_for_hyatt_hotel_near, topic category THEN say ok_i_have_found_the_hyatt_hotel_located_2
    support: 4
    probability: 0.2057
    alternatives:
      ok_i_have_found_the_shadyside_inn_located_2: 0.205
      ok_i_have_found_the_hilton_hotel_located_2: 0.2
      ok_i_have_found_the_shadyside_inn_located_9: 0.1272
    source: compiled
    evidence:
      - star-3484#0
      - star-3491#2
      - star-4141#4
  - rule: IF customer ok_can_we_try_old_town_inn_instead THEN say alright_the_old_town_inn_ticks_all
    support: 7
    probability: 0.6364
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.3636
    source: compiled
    evidence:
      - star-663#3
      - star-946#4
      - star-1277#7
  - rule: IF customer ok_can_we_try_old_town_inn_instead, after ok_i_have_found_the_hilton_hotel_located_3 THEN say ok_i_have_found_the_shadyside_inn_located_5
    support: 7
    probability: 0.6547
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.1224
    source: compiled
    evidence:
      - star-946#4
  - rule: IF customer ok_can_we_try_old_town_inn_instead, after yes_2 THEN say alright_the_hyatt_hotel_ticks_all
    support: 7
    probability: 0.3628
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2835
      ok_i_ve_successfully_completed_this_hotel: 0.1399
    source: compiled
    evidence:
      - star-1533#5
  - rule: IF customer ok_can_we_try_old_town_inn_instead, after i_m_very_sorry_but_there_is_no_2 THEN say i_m_very_sorry_but_there_is_no
    support: 15
    probability: 0.506
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.2637
      the_hyatt_is_available_then_should_i_book: 0.119
    source: compiled
    evidence:
      - star-2742#4
      - star-2820#3
      - star-4809#2
  - rule: IF customer ok_can_we_try_old_town_inn_instead, after i_m_very_sorry_but_there_is_no THEN say alright_the_hilton_hotel_ticks_all
    support: 22
    probability: 0.5786
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2061
      the_hyatt_is_available_then_should_i_book: 0.1126
    source: compiled
    evidence:
      - star-4809#3
  - rule: IF customer ok_great_thanks THEN say is_there_anything_else_that_i_can
    support: 8
    probability: 0.6667
    alternatives:
      thank_you_and_goodbye: 0.1667
      would_you_like_to_search_for_any_more: 0.1667
    source: compiled
    evidence:
      - star-127#7
      - star-584#7
      - star-1757#1
  - rule: IF customer ok_great_thanks, after ok_i_ve_successfully_completed_this_hotel THEN say thank_you_and_goodbye
    support: 54
    probability: 0.5309
    alternatives:
      is_there_anything_else_that_i_can: 0.2747
      you_re_welcome_is_there_anything_else: 0.1153
    source: compiled
    evidence:
      - star-127#7
      - star-3378#7
  - rule: IF customer ok_great_thanks, after ok_i_have_found_the_old_town_inn_2 THEN say would_you_like_to_search_for_any_more
    support: 3
    probability: 0.4789
    alternatives:
      is_there_anything_else_that_i_can: 0.4223
    source: compiled
    evidence:
      - star-2999#1
  - rule: IF customer ok_great_thanks, after ok_i_have_found_the_hyatt_hotel_located_3 THEN say you_re_welcome_is_there_anything_else
    support: 2
    probability: 0.5557
    alternatives:
      is_there_anything_else_that_i_can: 0.2627
    source: compiled
    evidence:
      - star-3500#5
  - rule: IF customer ok_great_thanks, after would_you_like_to_search_for_any_more THEN say goodbye_2
    support: 14
    probability: 0.5028
    alternatives:
      would_you_like_to_search_for_any_more: 0.1218
      the_old_town_inn_has_an_average_rating: 0.1025
    source: compiled
    evidence:
      - star-3924#3
  - rule: IF customer ok_great_thanks, after ok_i_have_found_the_shadyside_inn_located_6 THEN say would_you_like_to_search_for_any_more
    support: 3
    probability: 0.6795
    alternatives:
      is_there_anything_else_that_i_can: 0.1112
    source: compiled
    evidence:
      - star-4166#1
  - rule: IF customer great_thanks_for_all_your_help THEN say goodbye_2
    support: 5
    probability: 0.4167
    alternatives:
      is_there_anything_else_that_i_can: 0.4167
      thank_you_and_goodbye: 0.1667
    source: compiled
    evidence:
      - star-927#7
      - star-927#8
      - star-1271#7
  - rule: IF customer great_thanks_for_all_your_help, after is_there_anything_else_i_can THEN say thank_you_and_goodbye
    support: 5
    probability: 0.56
    source: compiled
    evidence:
      - star-927#8
  - rule: IF customer great_thanks_for_all_your_help, after ok_i_have_found_the_hyatt_hotel_located_4 THEN say is_there_anything_else_that_i_can
    support: 6
    probability: 0.3466
    alternatives:
      would_you_like_to_search_for_any_more: 0.2801
      goodbye_2: 0.2443
    source: compiled
    evidence:
      - star-1330#7
      - star-3756#8
  - rule: IF customer great_thanks_for_all_your_help, after the_old_town_inn_has_an_average_rating_5 THEN say is_there_anything_else_that_i_can
    support: 8
    probability: 0.496
    alternatives:
      goodbye_2: 0.3744
    source: compiled
    evidence:
      - star-2344#7
  - rule: IF customer great_thanks_for_all_your_help, after your_request_has_been_submitted_successfully_2 THEN say thank_you_and_goodbye
    support: 7
    probability: 0.4961
    alternatives:
      is_there_anything_else_that_i_can: 0.4004
    source: compiled
    evidence:
      - star-2901#7
  - rule: IF customer great_thanks_for_all_your_help, after the_hilton_hotel_has_an_average_rating_5 THEN say is_there_anything_else_that_i_can
    support: 7
    probability: 0.4089
    alternatives:
      goodbye_2: 0.3799
    source: compiled
    evidence:
      - star-4318#7
  - rule: IF customer great_thanks_for_all_your_help, after the_shadyside_inn_has_an_average_rating_2 THEN say is_there_anything_else_that_i_can
    support: 13
    probability: 0.4729
    alternatives:
      goodbye_2: 0.3896
    source: compiled
    evidence:
      - star-4776#8
  - rule: IF customer great_thanks_for_all_your_help, topic closing THEN say thank_you_and_goodbye
    support: 9
    probability: 0.43
    alternatives:
      is_there_anything_else_that_i_can: 0.2277
      good_bye: 0.1114
    source: compiled
    evidence:
      - star-927#7
      - star-927#8
      - star-2901#7
  - rule: IF customer hi_is_there_an_old_town_inn THEN say the_old_town_inn_has_an_average_rating_2
    support: 11
    probability: 1.0
    source: compiled
    evidence:
      - star-692#3
      - star-861#3
      - star-1350#2
  - rule: IF customer hi_is_there_an_old_town_inn, after alright_the_hilton_hotel_ticks_all THEN say i_m_very_sorry_but_there_is_no
    support: 12
    probability: 0.4206
    alternatives:
      ok_i_ve_successfully_completed_this_hotel: 0.1476
      alright_the_old_town_inn_ticks_all: 0.1271
      i_m_sorry_but_your_booking_request_failed: 0.1105
    source: compiled
    evidence:
      - star-861#3
  - rule: IF customer hi_is_there_an_old_town_inn, after the_old_town_inn_has_an_average_rating_2 THEN say the_old_town_inn_has_an_average_rating
    support: 25
    probability: 0.9269
    source: compiled
    evidence:
      - star-1350#3
      - star-2716#3
  - rule: IF customer hi_is_there_an_old_town_inn, after the_old_town_inn_has_an_average_rating_4 THEN say the_old_town_inn_has_an_average_rating
    support: 20
    probability: 0.9085
    source: compiled
    evidence:
      - star-1362#3
  - rule: IF customer hi_is_there_an_old_town_inn, after the_shadyside_inn_has_an_average_rating_2 THEN say the_shadyside_inn_has_an_average_rating_4
    support: 21
    probability: 0.857
    source: compiled
    evidence:
      - star-2481#3
  - rule: IF customer hi_is_there_an_old_town_inn, after ok_i_have_found_the_shadyside_inn_located_5 THEN say ok_i_have_found_the_old_town_inn_3
    support: 3
    probability: 0.457
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.2783
    source: compiled
    evidence:
      - star-2490#3
  - rule: IF customer hi_is_there_an_old_town_inn, topic closing THEN say i_m_very_sorry_but_there_is_no
    support: 3
    probability: 0.4574
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.4406
    source: compiled
    evidence:
      - star-861#3
  - rule: IF customer that_s_too_bad_thanks_anyways THEN say is_there_anything_else_that_i_can
    support: 5
    probability: 0.625
    alternatives:
      would_you_like_to_search_for_any_more: 0.375
    source: compiled
    evidence:
      - star-362#3
      - star-650#5
      - star-740#2
  - rule: IF customer that_s_too_bad_thanks_anyways, after ok_i_have_found_the_hyatt_hotel_located_5 THEN say would_you_like_to_search_for_any_more
    support: 5
    probability: 0.5747
    alternatives:
      is_there_anything_else_that_i_can: 0.3482
    source: compiled
    evidence:
      - star-1150#1
  - rule: IF customer that_s_too_bad_thanks_anyways, after the_old_town_inn_has_an_average_rating_4 THEN say would_you_like_to_search_for_any_more
    support: 6
    probability: 0.5588
    alternatives:
      is_there_anything_else_that_i_can: 0.3016
    source: compiled
    evidence:
      - star-1303#5
  - rule: IF customer that_s_too_bad_thanks_anyways, after the_hyatt_in_the_north_has_an_average THEN say would_you_like_to_search_for_any_more
    support: 3
    probability: 0.463
    alternatives:
      is_there_anything_else_that_i_can: 0.3373
      the_old_town_inn_has_an_average_rating: 0.1005
    source: compiled
    evidence:
      - star-1532#1
  - rule: IF customer is_there_a_shadyside_inn_in_the_east THEN say ok_i_have_found_the_shadyside_inn_located
    support: 9
    probability: 0.4737
    alternatives:
      the_shadyside_inn_has_an_average_rating: 0.4211
      the_old_town_inn_is_in_the_cheap: 0.1053
    source: compiled
    evidence:
      - star-739#1
      - star-754#4
      - star-760#3
  - rule: IF customer is_there_a_shadyside_inn_in_the_east, after the_old_town_inn_has_an_average_rating_2 THEN say the_shadyside_inn_has_an_average_rating
    support: 23
    probability: 0.7076
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.2139
    source: compiled
    evidence:
      - star-754#4
  - rule: IF customer is_there_a_shadyside_inn_in_the_east, after would_you_like_to_search_for_any_more THEN say ok_i_have_found_the_hilton_hotel_located_4
    support: 20
    probability: 0.5395
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.2172
      the_old_town_inn_is_in_the_cheap: 0.1291
    source: compiled
    evidence:
      - star-760#3
      - star-3621#2
  - rule: IF customer is_there_a_shadyside_inn_in_the_east, after is_there_anything_else_that_i_can THEN say the_hilton_hotel_has_an_average_rating_4
    support: 77
    probability: 0.5913
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.23
    source: compiled
    evidence:
      - star-1101#2
      - star-4300#6
  - rule: IF customer is_there_a_shadyside_inn_in_the_east, after the_old_town_inn_has_an_average_rating_5 THEN say the_old_town_inn_has_an_average_rating_3
    support: 16
    probability: 0.8078
    source: compiled
    evidence:
      - star-1894#2
  - rule: IF customer is_there_a_shadyside_inn_in_the_east, after the_shadyside_inn_has_an_average_rating_2 THEN say the_shadyside_inn_has_an_average_rating
    support: 18
    probability: 0.7541
    alternatives:
      is_there_anything_else_that_i_can: 0.1351
    source: compiled
    evidence:
      - star-1983#3
  - rule: IF customer is_there_a_shadyside_inn_in_the_east, after the_hotel_is_south THEN say the_hyatt_hotel_has_an_average_rating_4
    support: 12
    probability: 0.7705
    source: compiled
    evidence:
      - star-2065#4
  - rule: IF customer is_there_a_shadyside_inn_in_the_east, after do_you_have_any_preferences_ratingwise THEN say the_old_town_inn_is_in_the_cheap
    support: 2
    probability: 0.5187
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.3975
    source: compiled
    evidence:
      - star-3098#1
  - rule: IF customer is_there_a_shadyside_inn_in_the_east, after ok_i_have_found_the_hyatt_hotel_located_2 THEN say ok_i_have_found_the_hilton_hotel_located_3
    support: 12
    probability: 0.8402
    source: compiled
    evidence:
      - star-4026#2
  - rule: IF customer is_there_a_shadyside_inn_in_the_east, after ok_i_have_found_the_shadyside_inn_located THEN say ok_i_have_found_the_hilton_hotel_located_5
    support: 12
    probability: 0.7683
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.165
    source: compiled
    evidence:
      - star-4193#2
  - rule: IF customer is_there_a_shadyside_inn_in_the_east, after what_hotel_would_you_like_to_stay THEN say the_hilton_hotel_has_an_average_rating
    support: 16
    probability: 0.4308
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.293
    source: compiled
    evidence:
      - star-4496#6
  - rule: IF customer is_there_a_shadyside_inn_in_the_east, topic rated THEN say the_old_town_inn_has_an_average_rating
    support: 6
    probability: 0.0472
    source: compiled
    evidence:
      - star-754#4
      - star-974#2
      - star-1101#2
  - rule: IF customer what_can_you_tell_me_about_the_old THEN say the_old_town_inn_has_an_average_rating
    support: 6
    probability: 0.75
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.25
    source: compiled
    evidence:
      - star-640#0
      - star-710#4
      - star-710#6
  - rule: IF customer what_can_you_tell_me_about_the_old, after ok_i_have_found_the_shadyside_inn_located THEN say ok_i_have_found_the_hyatt_hotel_located
    support: 4
    probability: 0.4286
    alternatives:
      i_can_narrow_the_search_down_by_name: 0.2835
      the_old_town_inn_has_an_average_rating: 0.2002
    source: compiled
    evidence:
      - star-710#4
      - star-2203#4
  - rule: IF customer what_can_you_tell_me_about_the_old, after hello_how_can_i_help THEN say the_shadyside_inn_has_an_average_rating_4
    support: 27
    probability: 0.3237
    alternatives:
      the_old_town_inn_is_in_the_cheap: 0.1562
      the_hilton_is_available_for_those_dates: 0.1297
    source: compiled
    evidence:
      - star-4408#1
  - rule: IF customer what_can_you_tell_me_about_the_old, topic category THEN say ok_i_have_found_the_shadyside_inn_located_2
    support: 3
    probability: 0.1808
    alternatives:
      ok_i_have_found_the_hilton_hotel_located_2: 0.177
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1635
      ok_i_have_found_the_shadyside_inn_located_9: 0.1484
    source: compiled
    evidence:
      - star-2203#4
      - star-2203#5
  - rule: IF customer i_want_to_make_a_reservation_at_shadyside THEN say may_i_have_your_name_please
    support: 7
    probability: 0.7778
    alternatives:
      i_m_very_sorry_but_there_is_no_2: 0.2222
    source: compiled
    evidence:
      - star-127#4
      - star-1477#1
      - star-1853#1
  - rule: IF customer i_d_like_to_book_a_room THEN say do_you_have_any_customer_requests
    support: 2
    probability: 0.5
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.5
    source: compiled
    evidence:
      - star-75#6
      - star-399#1
      - star-1108#0
  - rule: IF customer ok_thats_fine_goodbye THEN say thank_you_and_goodbye
    support: 6
    probability: 0.4615
    alternatives:
      is_there_anything_else_that_i_can: 0.3846
      your_request_has_been_submitted_successfully_3: 0.1538
    source: compiled
    evidence:
      - star-216#4
      - star-409#2
      - star-1940#6
  - rule: IF customer ok_thats_fine_goodbye, after i_m_very_sorry_but_there_is_no THEN say is_there_anything_else_that_i_can
    support: 27
    probability: 0.4397
    alternatives:
      thank_you_and_goodbye: 0.4003
    source: compiled
    evidence:
      - star-409#2
      - star-1940#6
      - star-3536#2
  - rule: IF customer ok_thats_fine_goodbye, after i_m_very_sorry_but_there_is_no_3 THEN say is_there_anything_else_that_i_can
    support: 21
    probability: 0.5581
    alternatives:
      thank_you_and_goodbye: 0.2521
    source: compiled
    evidence:
      - star-2019#2
  - rule: IF customer ok_thats_fine_goodbye, after i_m_very_sorry_but_there_is_no_2 THEN say is_there_anything_else_that_i_can
    support: 27
    probability: 0.4945
    alternatives:
      thank_you_and_goodbye: 0.3668
    source: compiled
    evidence:
      - star-3854#4
  - rule: IF customer ok_thats_fine_goodbye, after ok_i_have_found_the_hyatt_hotel_located_5 THEN say is_there_anything_else_that_i_can
    support: 9
    probability: 0.7902
    source: compiled
    evidence:
      - star-4343#3
  - rule: IF customer ok_thats_fine_goodbye, topic door THEN say your_request_has_been_submitted_successfully_3
    support: 2
    probability: 0.7509
    alternatives:
      is_there_anything_else_that_i_can: 0.2491
    source: compiled
    evidence:
      - star-216#4
      - star-4043#4
  - rule: IF customer it_s_ben_i_would_like_to_stay THEN say i_m_very_sorry_but_there_is_no_2
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - star-226#1
      - star-640#1
      - star-812#1
  - rule: IF customer it_s_ben_i_would_like_to_stay, after hello_how_can_i_help THEN say may_i_have_your_name_please
    support: 62
    probability: 0.5045
    alternatives:
      what_hotel_would_you_like_to_stay: 0.1943
    source: compiled
    evidence:
      - star-226#1
      - star-812#1
  - rule: IF customer it_s_ben_i_would_like_to_stay, after do_you_have_any_customer_requests THEN say i_m_very_sorry_but_there_is_no_4
    support: 4
    probability: 0.6352
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.1637
    source: compiled
    evidence:
      - star-4526#1
  - rule: IF customer it_s_ben_i_would_like_to_stay, after may_i_have_your_name_please THEN say when_are_you_arriving
    support: 40
    probability: 0.3521
    alternatives:
      what_hotel_would_you_like_to_stay: 0.3018
      i_m_very_sorry_but_there_is_no: 0.2072
    source: compiled
    evidence:
      - star-4707#1
  - rule: IF customer it_s_ben_i_would_like_to_stay, after ok_i_ve_successfully_completed_this_hotel THEN say ok_i_ve_successfully_completed_this_hotel
    support: 15
    probability: 0.4443
    alternatives:
      thank_you_and_goodbye: 0.2039
      i_m_very_sorry_but_there_is_no: 0.1505
    source: compiled
    evidence:
      - star-4787#3
  - rule: IF customer i_would_like_to_search_for_hyatt_hotel THEN say the_hyatt_hotel_has_an_average_rating_3
    support: 7
    probability: 0.5385
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.3077
      what_price_range_are_you_looking: 0.1538
    source: compiled
    evidence:
      - star-584#1
      - star-1994#0
      - star-2352#0
  - rule: IF customer i_would_like_to_search_for_hyatt_hotel, after hello_how_can_i_help THEN say the_hilton_hotel_has_an_average_rating_3
    support: 25
    probability: 0.433
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1901
      what_price_range_are_you_looking: 0.1823
    source: compiled
    evidence:
      - star-584#1
      - star-2395#1
      - star-3121#1
  - rule: IF customer i_want_to_book_a_room THEN say may_i_have_your_name_please
    support: 7
    probability: 0.7778
    alternatives:
      is_there_anything_else_that_i_can: 0.2222
    source: compiled
    evidence:
      - star-216#0
      - star-787#1
      - star-1093#0
  - rule: IF customer i_want_to_book_a_room, after the_hyatt_hotel_in_the_west THEN say is_there_anything_else_that_i_can
    support: 2
    probability: 0.3761
    alternatives:
      may_i_have_your_name_please: 0.2536
    source: compiled
    evidence:
      - star-1552#5
  - rule: IF customer i_want_to_book_a_room, after the_shadyside_inn_has_an_average_rating_2 THEN say is_there_anything_else_that_i_can
    support: 10
    probability: 0.6443
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1187
    source: compiled
    evidence:
      - star-1552#7
  - rule: IF customer ugh_ok_my_boyfriend_just_told THEN say the_shadyside_inn_has_an_average_rating_2
    support: 3
    probability: 0.6
    alternatives:
      ok_i_have_found_the_hilton_hotel_located_2: 0.4
    source: compiled
    evidence:
      - star-1186#5
      - star-1207#4
      - star-1271#6
  - rule: IF customer ugh_ok_my_boyfriend_just_told, after the_shadyside_inn_has_an_average_rating_3 THEN say the_hilton_hotel_has_an_average_rating
    support: 13
    probability: 0.8006
    source: compiled
    evidence:
      - star-1186#5
  - rule: IF customer ugh_ok_my_boyfriend_just_told, after ok_i_have_found_the_hyatt_hotel_located_2 THEN say ok_i_have_found_the_shadyside_inn_located_9
    support: 3
    probability: 0.7182
    source: compiled
    evidence:
      - star-3029#4
  - rule: IF customer oh_wow_ok_is_there_any_other_hilton THEN say ok_i_have_found_the_hilton_hotel_located_5
    support: 2
    probability: 0.5
    alternatives:
      would_you_like_to_search_for_any_more: 0.5
    source: compiled
    evidence:
      - star-950#6
      - star-1188#1
      - star-1894#5
  - rule: IF customer oh_wow_ok_is_there_any_other_hilton, after the_shadyside_inn_has_an_average_rating THEN say would_you_like_to_search_for_any_more
    support: 5
    probability: 0.6141
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1326
      ok_i_have_found_the_hyatt_hotel_located: 0.1141
    source: compiled
    evidence:
      - star-2413#2
  - rule: IF customer i_heard_the_west_part_of_town THEN say the_hilton_hotel_has_an_average_rating
    support: 10
    probability: 0.7692
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_3: 0.2308
    source: compiled
    evidence:
      - star-640#3
      - star-739#3
      - star-754#1
  - rule: IF customer i_heard_the_west_part_of_town, after the_hilton_hotel_has_an_average_rating_2 THEN say the_hilton_hotel_has_an_average_rating_3
    support: 19
    probability: 0.7665
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.105
    source: compiled
    evidence:
      - star-640#3
  - rule: IF customer i_heard_the_west_part_of_town, after the_shadyside_inn_has_an_average_rating_4 THEN say the_shadyside_inn_has_an_average_rating_4
    support: 19
    probability: 0.7959
    source: compiled
    evidence:
      - star-739#3
  - rule: IF customer i_heard_the_west_part_of_town, after the_old_town_inn_has_an_average_rating_4 THEN say the_old_town_inn_has_an_average_rating_2
    support: 19
    probability: 0.7238
    alternatives:
      would_you_like_to_search_for_any_more: 0.1639
    source: compiled
    evidence:
      - star-836#3
  - rule: IF customer i_heard_the_west_part_of_town, after ok_i_have_found_the_hyatt_hotel_located_4 THEN say ok_i_have_found_the_hyatt_hotel_located_8
    support: 9
    probability: 0.5673
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.2379
      would_you_like_to_search_for_any_more: 0.127
    source: compiled
    evidence:
      - star-1150#3
  - rule: IF customer i_heard_the_west_part_of_town, after the_shadyside_inn_has_an_average_rating_2 THEN say the_shadyside_inn_has_an_average_rating_2
    support: 20
    probability: 0.7573
    alternatives:
      is_there_anything_else_that_i_can: 0.1102
    source: compiled
    evidence:
      - star-1446#3
  - rule: IF customer i_heard_the_west_part_of_town, after the_hyatt_hotel_has_an_average_rating THEN say the_hyatt_hotel_has_an_average_rating_4
    support: 18
    probability: 0.6285
    alternatives:
      the_hyatt_is_available_then_should_i_book: 0.2425
    source: compiled
    evidence:
      - star-1764#3
  - rule: IF customer i_heard_the_west_part_of_town, after ok_i_have_found_the_hilton_hotel_located_4 THEN say ok_i_have_found_the_hyatt_hotel_located_3
    support: 5
    probability: 0.6365
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1474
      is_there_anything_else_that_i_can: 0.1133
    source: compiled
    evidence:
      - star-2520#3
  - rule: IF customer i_heard_the_west_part_of_town, after ok_i_have_found_the_shadyside_inn_located_8 THEN say ok_i_have_found_the_shadyside_inn_located_10
    support: 4
    probability: 0.5136
    alternatives:
      would_you_like_to_search_for_any_more: 0.1888
      the_old_town_inn_has_an_average_rating: 0.1645
    source: compiled
    evidence:
      - star-2553#3
  - rule: IF customer i_heard_the_west_part_of_town, after the_hyatt_in_the_north_has_an_average THEN say the_hyatt_hotel_has_an_average_rating_5
    support: 12
    probability: 0.712
    alternatives:
      would_you_like_to_search_for_any_more: 0.126
    source: compiled
    evidence:
      - star-3989#3
  - rule: IF customer what_is_the_rating_of_old_town_inn THEN say the_old_town_inn_has_an_average_rating_3
    support: 8
    probability: 0.8
    alternatives:
      what_price_range_are_you_looking: 0.2
    source: compiled
    evidence:
      - star-754#0
      - star-879#1
      - star-897#1
  - rule: IF customer what_is_the_rating_of_old_town_inn, after hello_how_can_i_help THEN say the_old_town_inn_has_an_average_rating
    support: 28
    probability: 0.3583
    alternatives:
      what_price_range_are_you_looking: 0.2471
      may_i_have_your_name_please: 0.2027
      wait: 0.1172
    source: compiled
    evidence:
      - star-879#1
      - star-897#1
      - star-979#1
  - rule: IF customer what_is_the_rating_of_old_town_inn, after what_hotel_would_you_like_to_stay THEN say what_price_range_are_you_looking
    support: 3
    probability: 0.4848
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.3074
    source: compiled
    evidence:
      - star-4117#1
  - rule: IF customer i_would_like_to_order_a_cheeseburger_fries THEN say your_request_has_been_submitted_successfully
    support: 6
    probability: 1.0
    source: compiled
    evidence:
      - star-160#3
      - star-246#1
      - star-247#1
  - rule: IF customer i_would_like_to_order_a_cheeseburger_fries, after right_please_let_us_know_your_request_now THEN say your_request_has_been_submitted_successfully_4
    support: 12
    probability: 0.52
    alternatives:
      unfortunately_there_are_no_services_available: 0.2967
    source: compiled
    evidence:
      - star-160#3
      - star-434#3
      - star-1897#3
  - rule: IF customer i_would_like_to_order_a_cheeseburger_fries, after hello_how_can_i_help THEN say your_request_has_been_submitted_successfully_4
    support: 9
    probability: 0.2854
    alternatives:
      may_i_have_your_name_please: 0.2579
      could_i_get_your_name_please: 0.1352
      could_you_provide_your_room_number_please: 0.1229
    source: compiled
    evidence:
      - star-246#1
      - star-247#1
      - star-266#1
  - rule: IF customer i_need_to_reserve_a_room THEN say may_i_have_your_name_please
    support: 11
    probability: 1.0
    source: compiled
    evidence:
      - star-75#1
      - star-115#1
      - star-662#0
  - rule: IF customer my_name_is_angela THEN say i_m_very_sorry_but_there_is_no
    support: 5
    probability: 0.3333
    alternatives:
      what_hotel_would_you_like_to_stay: 0.3333
      alright_the_shadyside_inn_ticks_all: 0.2
      when_are_you_arriving: 0.1333
    source: compiled
    evidence:
      - star-122#1
      - star-471#2
      - star-1358#1
  - rule: IF customer my_name_is_angela, after may_i_have_your_name_please THEN say what_hotel_would_you_like_to_stay
    support: 35
    probability: 0.4042
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.3354
      when_are_you_arriving: 0.1389
      alright_the_shadyside_inn_ticks_all: 0.1105
    source: compiled
    evidence:
      - star-122#1
      - star-471#2
      - star-1358#1
  - rule: IF customer my_name_is_angela, after could_i_get_your_name_please THEN say could_you_provide_your_room_number_please
    support: 3
    probability: 0.7135
    alternatives:
      what_hotel_would_you_like_to_stay: 0.1437
    source: compiled
    evidence:
      - star-1914#1
  - rule: IF customer okay_thank THEN say is_there_anything_else_that_i_can
    support: 6
    probability: 0.4615
    alternatives:
      would_you_like_to_search_for_any_more: 0.2308
      goodbye_2: 0.1538
      thank_you_and_goodbye: 0.1538
    source: compiled
    evidence:
      - star-710#7
      - star-879#7
      - star-2201#4
  - rule: IF customer okay_thank, after ok_i_have_found_the_hyatt_hotel_located_4 THEN say would_you_like_to_search_for_any_more
    support: 4
    probability: 0.5495
    alternatives:
      is_there_anything_else_that_i_can: 0.2578
    source: compiled
    evidence:
      - star-4499#1
  - rule: IF customer okay_thank, after ok_i_ve_successfully_completed_this_hotel THEN say thank_you_and_goodbye
    support: 55
    probability: 0.5837
    alternatives:
      is_there_anything_else_that_i_can: 0.2833
    source: compiled
    evidence:
      - star-4530#4
  - rule: IF customer okay_thank, topic closing THEN say thank_you_and_goodbye
    support: 8
    probability: 0.4255
    alternatives:
      is_there_anything_else_that_i_can: 0.2691
      good_bye: 0.1094
    source: compiled
    evidence:
      - star-3854#7
      - star-4144#8
      - star-4530#4
  - rule: IF customer i_would_like_to_change THEN say alright_the_old_town_inn_ticks_all
    support: 5
    probability: 0.5
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.3
      may_i_have_your_name_please: 0.2
    source: compiled
    evidence:
      - star-763#3
      - star-1118#2
      - star-1477#2
  - rule: IF customer i_would_like_to_change, after when_are_you_arriving THEN say when_will_you_be_leaving_again
    support: 27
    probability: 0.4232
    alternatives:
      do_you_have_any_requests: 0.2213
      alright_the_old_town_inn_ticks_all: 0.1755
    source: compiled
    evidence:
      - star-1872#2
      - star-3952#1
  - rule: IF customer i_would_like_to_change, after i_m_sorry_but_your_booking_request_failed THEN say alright_the_hilton_hotel_ticks_all
    support: 12
    probability: 0.3734
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.3368
      ok_i_ve_successfully_completed_this_hotel: 0.1266
    source: compiled
    evidence:
      - star-2785#1
      - star-4841#3
  - rule: IF customer i_would_like_to_change, after ok_i_ve_successfully_completed_this_hotel THEN say ok_i_ve_successfully_completed_this_hotel
    support: 15
    probability: 0.3128
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.2414
      i_m_very_sorry_but_there_is_no: 0.1343
      thank_you_and_goodbye: 0.1281
    source: compiled
    evidence:
      - star-2785#3
  - rule: IF customer i_m_not_the_biggest_fan_of_hilton THEN say the_hyatt_hotel_has_an_average_rating_4
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - star-692#5
      - star-897#4
      - star-1150#2
  - rule: IF customer i_m_not_the_biggest_fan_of_hilton, after the_hilton_hotel_has_an_average_rating THEN say the_hyatt_hotel_has_an_average_rating_5
    support: 14
    probability: 0.5781
    alternatives:
      is_there_anything_else_that_i_can: 0.2475
    source: compiled
    evidence:
      - star-2044#4
  - rule: IF customer yes_i_would_like_two_beds_please THEN say alright_the_hilton_hotel_ticks_all
    support: 4
    probability: 0.4
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.4
      may_i_have_your_name_please: 0.2
    source: compiled
    evidence:
      - star-86#4
      - star-86#5
      - star-965#2
  - rule: IF customer yes_i_would_like_two_beds_please, after do_you_have_any_special_requests THEN say i_m_very_sorry_but_there_is_no
    support: 14
    probability: 0.6306
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.3433
    source: compiled
    evidence:
      - star-965#2
      - star-3378#2
  - rule: IF customer yes_i_would_like_two_beds_please, after alright_the_hyatt_hotel_ticks_all THEN say alright_the_hyatt_hotel_ticks_all
    support: 20
    probability: 0.3717
    alternatives:
      i_am_sorry_i_don_t_quite_understand_2: 0.3167
      i_m_very_sorry_but_there_is_no: 0.2445
    source: compiled
    evidence:
      - star-1765#2
      - star-3737#2
  - rule: IF customer yes_i_would_like_two_beds_please, after when_will_you_be_leaving_again THEN say may_i_have_your_name_please
    support: 8
    probability: 0.2685
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2545
      alright_the_old_town_inn_ticks_all: 0.2486
      any_special_requests: 0.1698
    source: compiled
    evidence:
      - star-3590#2
  - rule: IF customer ugh_i_just_remembered_my_boyfriend_doesn THEN say the_hyatt_hotel_has_an_average_rating_5
    support: 5
    probability: 0.7143
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.2857
    source: compiled
    evidence:
      - star-1043#4
      - star-1316#4
      - star-1456#5
  - rule: IF customer ugh_i_just_remembered_my_boyfriend_doesn, after the_hilton_hotel_has_an_average_rating_3 THEN say the_old_town_inn_has_an_average_rating_4
    support: 15
    probability: 0.8758
    source: compiled
    evidence:
      - star-1316#4
  - rule: IF customer ugh_i_just_remembered_my_boyfriend_doesn, after ok_i_have_found_the_hilton_hotel_located_2 THEN say ok_i_have_found_the_hyatt_hotel_located_2
    support: 4
    probability: 0.6709
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.2505
    source: compiled
    evidence:
      - star-1471#5
  - rule: IF customer ugh_i_just_remembered_my_boyfriend_doesn, after ok_i_have_found_the_shadyside_inn_located_9 THEN say ok_i_have_found_the_hyatt_hotel_located_2
    support: 4
    probability: 0.8714
    source: compiled
    evidence:
      - star-2999#4
  - rule: IF customer ugh_i_just_remembered_my_boyfriend_doesn, after the_hilton_hotel_has_an_average_rating THEN say the_hyatt_hotel_has_an_average_rating_2
    support: 17
    probability: 0.8632
    source: compiled
    evidence:
      - star-4133#4
  - rule: IF customer ugh_i_just_remembered_my_boyfriend_doesn, topic category THEN say ok_i_have_found_the_hyatt_hotel_located_2
    support: 3
    probability: 0.258
    alternatives:
      ok_i_have_found_the_hilton_hotel_located_2: 0.1939
      ok_i_have_found_the_shadyside_inn_located_2: 0.1765
      ok_i_have_found_the_shadyside_inn_located_9: 0.1169
    source: compiled
    evidence:
      - star-1471#5
      - star-2999#4
  - rule: IF customer my_name_is_mark_i_want_to_reserve THEN say may_i_have_your_name_please
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - star-83#1
      - star-1856#0
      - star-2820#0
  - rule: IF customer my_name_is_mark_i_want_to_reserve, after when_are_you_arriving THEN say when_will_you_be_leaving_again
    support: 27
    probability: 0.4823
    alternatives:
      do_you_have_any_special_requests: 0.1619
      may_i_have_your_name_please: 0.1566
    source: compiled
    evidence:
      - star-4226#1
      - star-4508#4
  - rule: IF customer okay_what_about_the_15th_to_the_23rd THEN say alright_the_hilton_hotel_ticks_all
    support: 7
    probability: 0.5
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.5
    source: compiled
    evidence:
      - star-640#6
      - star-663#5
      - star-975#2
  - rule: IF customer okay_what_about_the_15th_to_the_23rd, after i_m_very_sorry_but_there_is_no_2 THEN say i_m_very_sorry_but_there_is_no_2
    support: 19
    probability: 0.5278
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.2053
      i_am_sorry_i_don_t_quite_understand_2: 0.1029
      is_there_anything_else_that_i_can: 0.102
    source: compiled
    evidence:
      - star-975#2
      - star-1167#5
  - rule: IF customer okay_what_about_the_15th_to_the_23rd, after the_shadyside_inn_has_an_average_rating THEN say goodbye_2
    support: 5
    probability: 0.3661
    alternatives:
      is_there_anything_else_that_i_can: 0.2383
    source: compiled
    evidence:
      - star-1101#5
  - rule: IF customer okay_what_about_the_15th_to_the_23rd, after ok_i_ve_successfully_completed_this_hotel THEN say i_m_very_sorry_but_there_is_no
    support: 12
    probability: 0.2504
    alternatives:
      ok_i_ve_successfully_completed_this_hotel: 0.2098
      alright_the_old_town_inn_ticks_all: 0.1887
      i_am_sorry_i_don_t_quite_understand_2: 0.1604
    source: compiled
    evidence:
      - star-1118#5
      - star-1800#5
  - rule: IF customer okay_what_about_the_15th_to_the_23rd, after unfortunately_there_are_no_hotels_that_match THEN say i_m_very_sorry_but_there_is_no_2
    support: 10
    probability: 0.6552
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.1744
    source: compiled
    evidence:
      - star-1526#5
  - rule: IF customer okay_what_about_the_15th_to_the_23rd, after i_m_very_sorry_but_there_is_no THEN say alright_the_old_town_inn_ticks_all
    support: 22
    probability: 0.4326
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2434
      that_sounds_fun_enjoy: 0.1439
    source: compiled
    evidence:
      - star-1539#5
  - rule: IF customer okay_what_about_the_15th_to_the_23rd, after alright_the_hyatt_hotel_ticks_all THEN say i_m_very_sorry_but_there_is_no_2
    support: 20
    probability: 0.3667
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.325
      i_am_sorry_i_don_t_quite_understand_2: 0.1562
      ok_i_ve_successfully_completed_this_hotel: 0.1109
    source: compiled
    evidence:
      - star-1875#6
  - rule: IF customer okay_what_about_the_15th_to_the_23rd, after is_there_anything_else_that_i_can THEN say i_m_very_sorry_but_there_is_no
    support: 26
    probability: 0.3533
    alternatives:
      alright_the_hilton_hotel_ticks_all: 0.3078
      goodbye_2: 0.1516
    source: compiled
    evidence:
      - star-2820#5
      - star-3952#5
  - rule: IF customer okay_what_about_the_15th_to_the_23rd, after alright_the_shadyside_inn_ticks_all THEN say alright_the_shadyside_inn_ticks_all
    support: 24
    probability: 0.4945
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2337
      ok_i_ve_successfully_completed_this_hotel: 0.166
    source: compiled
    evidence:
      - star-2961#6
  - rule: IF customer okay_what_about_the_15th_to_the_23rd, topic opening THEN say may_i_have_your_name_please
    support: 4
    probability: 0.1529
    alternatives:
      when_are_you_arriving: 0.137
    source: compiled
    evidence:
      - star-1153#1
      - star-1994#6
      - star-2857#4
  - rule: IF customer north_part_of_town_is_noisy_what_about THEN say the_hilton_hotel_has_an_average_rating
    support: 11
    probability: 1.0
    source: compiled
    evidence:
      - star-650#3
      - star-840#2
      - star-961#2
  - rule: IF customer north_part_of_town_is_noisy_what_about, after the_shadyside_inn_has_an_average_rating THEN say the_shadyside_inn_has_an_average_rating_2
    support: 18
    probability: 0.5034
    alternatives:
      the_hotel_is_south: 0.4093
    source: compiled
    evidence:
      - star-650#3
      - star-2065#3
  - rule: IF customer north_part_of_town_is_noisy_what_about, after the_old_town_inn_is_in_the_cheap THEN say the_shadyside_inn_has_an_average_rating
    support: 15
    probability: 0.6333
    alternatives:
      the_hotel_is_south: 0.325
    source: compiled
    evidence:
      - star-1273#2
  - rule: IF customer north_part_of_town_is_noisy_what_about, after would_you_like_to_search_for_any_more THEN say the_hilton_hotel_has_an_average_rating_2
    support: 28
    probability: 0.6824
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1827
    source: compiled
    evidence:
      - star-1505#2
      - star-4776#2
  - rule: IF customer north_part_of_town_is_noisy_what_about, after is_there_anything_else_that_i_can THEN say the_hilton_hotel_has_an_average_rating_4
    support: 79
    probability: 0.8367
    source: compiled
    evidence:
      - star-2044#2
      - star-3038#2
      - star-3802#2
  - rule: IF customer north_part_of_town_is_noisy_what_about, after the_shadyside_inn_has_an_average_rating_4 THEN say the_shadyside_inn_has_an_average_rating_3
    support: 20
    probability: 0.7327
    alternatives:
      the_hotel_is_south: 0.2039
    source: compiled
    evidence:
      - star-3016#2
  - rule: IF customer north_part_of_town_is_noisy_what_about, after the_hyatt_hotel_has_an_average_rating_3 THEN say the_hyatt_hotel_has_an_average_rating_3
    support: 19
    probability: 0.9186
    source: compiled
    evidence:
      - star-3189#2
  - rule: IF customer my_name_is_mark THEN say when_are_you_arriving
    support: 5
    probability: 0.5
    alternatives:
      at_what_hotel_are_you_currently_staying: 0.3
      alright_the_old_town_inn_ticks_all: 0.2
    source: compiled
    evidence:
      - star-78#2
      - star-129#2
      - star-364#2
  - rule: IF customer my_name_is_mark, after could_i_get_your_name_please THEN say at_what_hotel_are_you_currently_staying
    support: 13
    probability: 0.8965
    source: compiled
    evidence:
      - star-537#2
      - star-2807#2
  - rule: IF customer my_name_is_mark, topic door THEN say at_what_hotel_are_you_currently_staying
    support: 5
    probability: 0.2254
    alternatives:
      at_what_time_would: 0.1139
      right_please_let_us_know_your_request_now: 0.1091
    source: compiled
    evidence:
      - star-129#2
      - star-537#2
      - star-2372#0
  - rule: IF customer ok THEN say is_there_anything_else_that_i_can
    support: 9
    probability: 1.0
    source: compiled
    evidence:
      - star-584#3
      - star-855#1
      - star-1207#5
  - rule: IF customer nope_thank THEN say thank_you_and_goodbye
    support: 5
    probability: 0.4545
    alternatives:
      goodbye_2: 0.3636
      alright_the_hilton_hotel_ticks_all: 0.1818
    source: compiled
    evidence:
      - star-75#7
      - star-129#5
      - star-226#4
  - rule: IF customer nope_thank, topic rated THEN say goodbye_2
    support: 8
    probability: 0.6432
    alternatives:
      is_there_anything_else_that_i_can: 0.2924
    source: compiled
    evidence:
      - star-1273#8
      - star-3010#8
      - star-4089#6
  - rule: IF customer thank_you_have_a_great_day THEN say thank_you_and_goodbye
    support: 7
    probability: 1.0
    source: compiled
    evidence:
      - star-651#6
      - star-787#7
      - star-1108#8
  - rule: IF customer thanks_so_much_for_your_help THEN say goodbye_2
    support: 6
    probability: 0.75
    alternatives:
      is_there_anything_else_that_i_can: 0.25
    source: compiled
    evidence:
      - star-1350#7
      - star-1471#8
      - star-1938#2
  - rule: IF customer thanks_so_much_for_your_help, after ok_i_have_found_the_hyatt_hotel_located_6 THEN say would_you_like_to_search_for_any_more
    support: 3
    probability: 0.599
    alternatives:
      is_there_anything_else_that_i_can: 0.2056
    source: compiled
    evidence:
      - star-3621#7
  - rule: IF customer thank_you_for_your_help THEN say goodbye_2
    support: 7
    probability: 0.5
    alternatives:
      is_there_anything_else_that_i_can: 0.5
    source: compiled
    evidence:
      - star-86#6
      - star-1279#7
      - star-1316#7
  - rule: IF customer thank_you_for_your_help, after i_m_very_sorry_but_there_is_no_2 THEN say is_there_anything_else_that_i_can
    support: 29
    probability: 0.8615
    source: compiled
    evidence:
      - star-86#6
  - rule: IF customer thank_you_for_your_help, after ok_i_ve_successfully_completed_this_hotel THEN say is_there_anything_else_that_i_can
    support: 19
    probability: 0.6093
    alternatives:
      goodbye_2: 0.1267
    source: compiled
    evidence:
      - star-1934#2
      - star-4069#4
  - rule: IF customer thank_you_for_your_help, after i_m_very_sorry_but_there_is_no_3 THEN say is_there_anything_else_that_i_can
    support: 23
    probability: 0.8217
    source: compiled
    evidence:
      - star-2049#4
  - rule: IF customer thank_you_for_your_help, after yes_2 THEN say is_there_anything_else_that_i_can
    support: 8
    probability: 0.6979
    alternatives:
      goodbye_2: 0.1025
    source: compiled
    evidence:
      - star-2413#4
  - rule: IF customer thank_you_for_your_help, after i_m_sorry_but_your_booking_request_failed THEN say is_there_anything_else_that_i_can
    support: 24
    probability: 0.7544
    source: compiled
    evidence:
      - star-3018#2
  - rule: IF customer perfect_thanks THEN say is_there_anything_else_that_i_can
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - star-266#4
      - star-517#4
      - star-544#3
  - rule: IF customer perfect_thanks, after at_what_time_would THEN say could_i_get_your_name_please
    support: 3
    probability: 0.636
    alternatives:
      your_request_has_been_submitted_successfully: 0.1255
      is_there_anything_else_that_i_can: 0.1038
    source: compiled
    evidence:
      - star-544#3
  - rule: IF customer perfect_thanks, after alright_the_old_town_inn_ticks_all THEN say ok_i_ve_successfully_completed_this_hotel
    support: 23
    probability: 0.5251
    alternatives:
      is_there_anything_else_that_i_can: 0.1087
      the_room_is_available_would: 0.1072
    source: compiled
    evidence:
      - star-1539#6
  - rule: IF customer perfect_thanks, after ok_i_have_found_the_hyatt_hotel_located_8 THEN say would_you_like_to_search_for_any_more
    support: 2
    probability: 0.3594
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.2763
      is_there_anything_else_that_i_can: 0.1719
    source: compiled
    evidence:
      - star-3206#2
  - rule: IF customer perfect_thanks, after the_hyatt_hotel_has_an_average_rating_4 THEN say i_am_sorry_i_don_t_quite_understand
    support: 2
    probability: 0.4069
    alternatives:
      is_there_anything_else_that_i_can: 0.242
      goodbye_2: 0.1575
    source: compiled
    evidence:
      - star-4582#5
  - rule: IF customer perfect_thanks, topic closing THEN say thank_you_and_goodbye
    support: 5
    probability: 0.2298
    alternatives:
      is_there_anything_else_that_i_can: 0.144
      ok_i_ve_successfully_completed_this_hotel: 0.1139
      i_m_sorry_but_your_booking_request_failed: 0.1093
    source: compiled
    evidence:
      - star-517#4
      - star-1167#7
      - star-1539#6
  - rule: IF customer try_to_find_another_hotel_in_the_same THEN say the_hyatt_hotel_has_an_average_rating_4
    support: 4
    probability: 0.4444
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.3333
      what_price_range_are_you_looking: 0.2222
    source: compiled
    evidence:
      - star-2005#6
      - star-3121#2
      - star-3434#2
  - rule: IF customer try_to_find_another_hotel_in_the_same, after is_there_anything_else_that_i_can THEN say the_shadyside_inn_has_an_average_rating_2
    support: 74
    probability: 0.5351
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.158
      the_old_town_inn_is_in_the_moderate: 0.1495
    source: compiled
    evidence:
      - star-2005#6
  - rule: IF customer try_to_find_another_hotel_in_the_same, after ok_i_have_found_the_hyatt_hotel_located THEN say ok_i_have_found_the_hyatt_hotel_located
    support: 6
    probability: 0.6362
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.2478
    source: compiled
    evidence:
      - star-3121#2
      - star-4089#1
  - rule: IF customer try_to_find_another_hotel_in_the_same, after ok_i_have_found_the_shadyside_inn_located_5 THEN say ok_i_have_found_the_hyatt_hotel_located_5
    support: 5
    probability: 0.7463
    source: compiled
    evidence:
      - star-3458#1
  - rule: IF customer try_to_find_another_hotel_in_the_same, after would_you_like_to_search_for_any_more THEN say what_price_range_are_you_looking
    support: 4
    probability: 0.474
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.2469
      the_old_town_inn_has_an_average_rating: 0.219
    source: compiled
    evidence:
      - star-4089#3
  - rule: IF customer try_to_find_another_hotel_in_the_same, after the_shadyside_inn_has_an_average_rating_5 THEN say what_price_range_are_you_looking
    support: 2
    probability: 0.5679
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.2723
    source: compiled
    evidence:
      - star-4582#2
  - rule: IF customer i_am_at_the_hilton_in_room_301 THEN say right_please_let_us_know_your_request_now
    support: 3
    probability: 0.4286
    alternatives:
      at_what_hotel_are_you_currently_staying: 0.2857
      at_what_time_would: 0.2857
    source: compiled
    evidence:
      - star-7#3
      - star-166#0
      - star-166#2
  - rule: IF customer hi_i_need_help_looking_for_a_hotel THEN say any_particular_location_you_would_like_to_stay
    support: 2
    probability: 0.5
    alternatives:
      hi_what_is_your_name: 0.5
    source: compiled
    evidence:
      - star-675#0
      - star-766#0
      - star-3169#0
  - rule: IF customer i_would_like_to_make_a_service_request THEN say at_what_hotel_are_you_currently_staying
    support: 6
    probability: 0.4
    alternatives:
      could_i_get_your_name_please: 0.2667
      your_request_has_been_submitted_successfully_3: 0.2
      right_please_let_us_know_your_request_now: 0.1333
    source: compiled
    evidence:
      - star-35#1
      - star-70#1
      - star-205#1
  - rule: IF customer i_want_a_room_at_the_hilton THEN say may_i_have_your_name_please
    support: 5
    probability: 0.625
    alternatives:
      when_are_you_arriving: 0.375
    source: compiled
    evidence:
      - star-1072#1
      - star-1090#1
      - star-1421#0
  - rule: IF customer i_want_a_room_at_the_hilton, after may_i_have_your_name_please THEN say when_are_you_arriving
    support: 42
    probability: 0.5975
    alternatives:
      alright_the_hyatt_hotel_ticks_all: 0.1813
      may_i_have_your_name_please: 0.1557
    source: compiled
    evidence:
      - star-2156#4
      - star-2414#1
  - rule: IF customer i_want_a_room_at_the_hilton, after ok_i_have_found_the_hyatt_hotel_located_8 THEN say ok_i_have_found_the_old_town_inn_3
    support: 2
    probability: 0.4322
    alternatives:
      may_i_have_your_name_please: 0.1694
      when_are_you_arriving: 0.1012
    source: compiled
    evidence:
      - star-2240#1
  - rule: IF customer i_want_a_room_at_the_hilton, after when_are_you_arriving THEN say when_are_you_arriving
    support: 17
    probability: 0.5033
    alternatives:
      may_i_have_your_name_please: 0.3059
    source: compiled
    evidence:
      - star-2961#3
  - rule: IF customer the_ac_isn_t_working_in_my_room THEN say at_what_time_would
    support: 3
    probability: 0.4286
    alternatives:
      at_what_hotel_are_you_currently_staying: 0.2857
      your_request_has_been_submitted_successfully: 0.2857
    source: compiled
    evidence:
      - star-7#5
      - star-68#2
      - star-321#4
  - rule: IF customer the_ac_isn_t_working_in_my_room, after hello_how_can_i_help THEN say at_what_hotel_are_you_currently_staying
    support: 13
    probability: 0.379
    alternatives:
      may_i_have_your_name_please: 0.1865
      at_what_time_would: 0.1329
      the_room_is_available_would: 0.1065
    source: compiled
    evidence:
      - star-487#2
      - star-3765#1
  - rule: IF customer sure_it_s_mark THEN say alright_the_old_town_inn_ticks_all
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - star-399#3
      - star-1136#2
      - star-2674#4
  - rule: IF customer sure_it_s_mark, after alright_the_shadyside_inn_ticks_all THEN say ok_i_ve_successfully_completed_this_hotel
    support: 23
    probability: 0.4024
    alternatives:
      i_m_sorry_but_your_booking_request_failed: 0.2507
      alright_the_old_town_inn_ticks_all: 0.2449
    source: compiled
    evidence:
      - star-1136#2
  - rule: IF customer sure_it_s_mark, after alright_the_hyatt_hotel_ticks_all THEN say i_m_sorry_but_your_booking_request_failed
    support: 13
    probability: 0.3288
    alternatives:
      ok_i_ve_successfully_completed_this_hotel: 0.2142
      alright_the_old_town_inn_ticks_all: 0.203
      you_re_welcome_can_i_help: 0.1256
    source: compiled
    evidence:
      - star-2674#4
  - rule: IF customer sure_it_s_mark, after alright_the_old_town_inn_ticks_all THEN say you_re_welcome_can_i_help
    support: 2
    probability: 0.3022
    alternatives:
      ok_i_ve_successfully_completed_this_hotel: 0.2315
      i_m_sorry_but_your_booking_request_failed: 0.217
      alright_the_old_town_inn_ticks_all: 0.1424
    source: compiled
    evidence:
      - star-3043#2
  - rule: IF customer sure_it_s_mark, topic closing THEN say ok_i_ve_successfully_completed_this_hotel
    support: 2
    probability: 0.1193
    alternatives:
      i_m_sorry_but_your_booking_request_failed: 0.113
    source: compiled
    evidence:
      - star-399#3
      - star-1136#2
      - star-2674#4
  - rule: IF customer that_s_okay_thanks_for_trying_goodbye THEN say thank_you_and_goodbye
    support: 9
    probability: 0.6923
    alternatives:
      is_there_anything_else_that_i_can: 0.3077
    source: compiled
    evidence:
      - star-35#7
      - star-115#7
      - star-246#3
  - rule: IF customer that_s_okay_thanks_for_trying_goodbye, after i_m_very_sorry_but_there_is_no_3 THEN say is_there_anything_else_that_i_can
    support: 19
    probability: 0.515
    alternatives:
      thank_you_and_goodbye: 0.3398
    source: compiled
    evidence:
      - star-1769#8
      - star-4676#4
  - rule: IF customer awesome_thanks THEN say is_there_anything_else_that_i_can
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - star-83#3
      - star-974#5
      - star-1401#4
  - rule: IF customer awesome_thanks, after ok_i_ve_successfully_completed_this_hotel THEN say thank_you_and_goodbye
    support: 54
    probability: 0.5031
    alternatives:
      is_there_anything_else_that_i_can: 0.2858
    source: compiled
    evidence:
      - star-83#3
  - rule: IF customer awesome_thanks, after alright_the_shadyside_inn_ticks_all THEN say i_m_sorry_but_your_booking_request_failed
    support: 12
    probability: 0.663
    alternatives:
      ok_i_ve_successfully_completed_this_hotel: 0.1147
    source: compiled
    evidence:
      - star-1401#4
  - rule: IF customer i_would_like_to_request_a_rating THEN say the_hyatt_hotel_has_an_average_rating_2
    support: 4
    probability: 0.4444
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_3: 0.3333
      ok_i_have_found_the_hilton_hotel_located: 0.2222
    source: compiled
    evidence:
      - star-950#1
      - star-1236#3
      - star-1757#5
  - rule: IF customer i_would_like_to_request_a_rating, after ok_i_have_found_the_hyatt_hotel_located_2 THEN say ok_i_have_found_the_hyatt_hotel_located_3
    support: 6
    probability: 0.7223
    source: compiled
    evidence:
      - star-1236#3
  - rule: IF customer i_would_like_to_request_a_rating, after is_there_anything_else_that_i_can THEN say the_shadyside_inn_has_an_average_rating
    support: 74
    probability: 0.4467
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.2126
      the_hyatt_has_a_rating: 0.1042
    source: compiled
    evidence:
      - star-1757#5
      - star-4496#2
  - rule: IF customer i_would_like_to_request_a_rating, after the_shadyside_inn_has_an_average_rating THEN say the_shadyside_inn_has_an_average_rating_2
    support: 11
    probability: 0.4374
    alternatives:
      the_hyatt_has_a_rating: 0.2783
      ok_i_have_found_the_hyatt_hotel_located: 0.152
    source: compiled
    evidence:
      - star-2481#2
  - rule: IF customer can_you_compare_the_shadyside_inn THEN say the_shadyside_inn_has_an_average_rating_2
    support: 10
    probability: 0.8333
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_3: 0.1667
    source: compiled
    evidence:
      - star-766#7
      - star-836#6
      - star-1188#6
  - rule: IF customer can_you_compare_the_shadyside_inn, after is_there_anything_else_that_i_can THEN say the_hilton_hotel_has_an_average_rating
    support: 76
    probability: 0.6632
    alternatives:
      the_old_town_inn_is_in_the_moderate: 0.113
      the_hyatt_has_a_rating: 0.105
    source: compiled
    evidence:
      - star-766#7
      - star-1808#6
      - star-2179#6
  - rule: IF customer can_you_compare_the_shadyside_inn, after would_you_like_to_search_for_any_more THEN say the_hyatt_hotel_has_an_average_rating
    support: 28
    probability: 0.4351
    alternatives:
      what_price_range_are_you_looking: 0.2152
      ok_i_have_found_the_hyatt_hotel_located_6: 0.1992
      the_hyatt_has_a_rating: 0.1093
    source: compiled
    evidence:
      - star-836#6
      - star-3389#6
      - star-3621#6
  - rule: IF customer can_you_compare_the_shadyside_inn, after alright_the_shadyside_inn_ticks_all THEN say alright_the_hyatt_hotel_ticks_all
    support: 18
    probability: 0.5317
    alternatives:
      ok_i_ve_successfully_completed_this_hotel: 0.1556
    source: compiled
    evidence:
      - star-1875#4
  - rule: IF customer i_m_at_the_shadyside_inn_room_359 THEN say i_m_very_sorry_but_there_is_no_2
    support: 2
    probability: 0.25
    alternatives:
      right_please_let_us_know_your_request_now: 0.25
      when_are_you_arriving: 0.25
      your_request_has_been_submitted_successfully: 0.25
    source: compiled
    evidence:
      - star-39#2
      - star-1451#4
      - star-1828#0
  - rule: IF customer i_m_at_the_shadyside_inn_room_359, after at_what_hotel_are_you_currently_staying THEN say right_please_let_us_know_your_request_now
    support: 9
    probability: 0.4239
    alternatives:
      could_you_provide_your_room_number_please: 0.1827
      could_i_get_your_name_please: 0.1693
      at_what_time_would: 0.1027
    source: compiled
    evidence:
      - star-39#2
      - star-2014#2
      - star-2129#2
  - rule: IF customer i_m_at_the_shadyside_inn_room_359, after when_will_you_be_leaving_again THEN say do_you_have_any_customer_requests
    support: 6
    probability: 0.4723
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.1977
      when_are_you_arriving: 0.1298
    source: compiled
    evidence:
      - star-1451#4
  - rule: IF customer i_m_at_the_shadyside_inn_room_359, after alright_the_shadyside_inn_ticks_all THEN say ok_i_ve_successfully_completed_this_hotel
    support: 23
    probability: 0.5948
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2287
    source: compiled
    evidence:
      - star-2176#3
  - rule: IF customer i_m_at_the_shadyside_inn_room_359, after what_hotel_would_you_like_to_stay THEN say when_are_you_arriving
    support: 27
    probability: 0.7665
    source: compiled
    evidence:
      - star-2725#2
      - star-3599#3
  - rule: IF customer i_m_at_the_shadyside_inn_room_359, after would_you_like_to_try_a_different_hotel THEN say i_m_very_sorry_but_there_is_no_3
    support: 4
    probability: 0.5797
    source: compiled
    evidence:
      - star-3899#3
  - rule: IF customer i_m_at_the_shadyside_inn_room_359, topic opening THEN say when_are_you_arriving
    support: 4
    probability: 0.1664
    alternatives:
      may_i_have_your_name_please: 0.1616
      what_hotel_would_you_like_to_stay: 0.1161
    source: compiled
    evidence:
      - star-1451#4
      - star-2725#2
      - star-3599#3
  - rule: IF customer i_m_at_the_shadyside_inn_room_359, topic door THEN say right_please_let_us_know_your_request_now
    support: 4
    probability: 0.1392
    alternatives:
      at_what_time_would: 0.1391
      at_what_hotel_are_you_currently_staying: 0.1244
      could_i_get_your_name_please: 0.1157
    source: compiled
    evidence:
      - star-39#2
      - star-1828#0
      - star-2014#2
  - rule: IF customer hi_i_m_looking_for_a_moderate_hotel THEN say what_hotel_would_you_like_to_stay
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - star-626#0
      - star-2065#0
      - star-3621#0
  - rule: IF customer hi_i_need_a_room_at_the_hyatt THEN say may_i_have_your_name_please
    support: 5
    probability: 1.0
    source: compiled
    evidence:
      - star-958#0
      - star-971#0
      - star-1234#0
  - rule: IF customer 5_pm_please THEN say your_request_has_been_submitted_successfully_2
    support: 5
    probability: 0.7143
    alternatives:
      right_please_let_us_know_your_request_now: 0.2857
    source: compiled
    evidence:
      - star-166#4
      - star-1897#2
      - star-2247#3
  - rule: IF customer 5_pm_please, after at_what_time_would THEN say your_request_has_been_submitted_successfully_4
    support: 19
    probability: 0.6447
    alternatives:
      right_please_let_us_know_your_request_now: 0.1796
    source: compiled
    evidence:
      - star-166#4
      - star-1897#2
      - star-2247#3
  - rule: IF customer 5_pm_please, after ok_i_have_found_the_old_town_inn_3 THEN say ok_i_have_found_the_hyatt_hotel_located_7
    support: 3
    probability: 0.5153
    alternatives:
      your_request_has_been_submitted_successfully: 0.1407
    source: compiled
    evidence:
      - star-4031#3
  - rule: IF customer well_i_follow_this_dope_travel_blog THEN say is_there_anything_else_that_i_can
    support: 8
    probability: 0.4444
    alternatives:
      when_are_you_arriving: 0.2778
      i_am_sorry_i_don_t_quite_understand: 0.1667
      ok_i_have_found_the_hyatt_hotel_located: 0.1111
    source: compiled
    evidence:
      - star-589#3
      - star-589#4
      - star-650#4
  - rule: IF customer well_i_follow_this_dope_travel_blog, after what_hotel_would_you_like_to_stay THEN say when_are_you_arriving
    support: 30
    probability: 0.7704
    alternatives:
      when_will_you_be_leaving_again: 0.1183
    source: compiled
    evidence:
      - star-589#3
      - star-2828#3
      - star-2857#3
  - rule: IF customer well_i_follow_this_dope_travel_blog, after when_are_you_arriving THEN say when_are_you_arriving
    support: 18
    probability: 0.5027
    alternatives:
      when_will_you_be_leaving_again: 0.3583
    source: compiled
    evidence:
      - star-589#4
      - star-3999#4
  - rule: IF customer well_i_follow_this_dope_travel_blog, after the_hyatt_in_the_east_is_rated THEN say i_am_sorry_i_don_t_quite_understand
    support: 3
    probability: 0.4465
    alternatives:
      is_there_anything_else_that_i_can: 0.3521
      that_sounds_fun_enjoy: 0.1413
    source: compiled
    evidence:
      - star-2993#5
      - star-3010#5
      - star-3522#5
  - rule: IF customer well_i_follow_this_dope_travel_blog, after ok_i_have_found_the_shadyside_inn_located_7 THEN say ok_i_have_found_the_hyatt_hotel_located_3
    support: 5
    probability: 0.4534
    alternatives:
      is_there_anything_else_that_i_can: 0.289
    source: compiled
    evidence:
      - star-3169#4
  - rule: IF customer well_i_follow_this_dope_travel_blog, after ok_i_have_found_the_shadyside_inn_located_4 THEN say i_am_sorry_i_don_t_quite_understand
    support: 3
    probability: 0.3991
    alternatives:
      is_there_anything_else_that_i_can: 0.2137
      i_am_sorry_i_don_t_quite_understand_2: 0.1783
      ok_i_have_found_the_hyatt_hotel_located: 0.1205
    source: compiled
    evidence:
      - star-4766#5
  - rule: IF customer well_i_follow_this_dope_travel_blog, after at_what_hotel_are_you_currently_staying THEN say when_are_you_arriving
    support: 5
    probability: 0.3773
    source: compiled
    evidence:
      - star-4778#3
  - rule: IF customer well_i_follow_this_dope_travel_blog, after alright_the_hilton_hotel_ticks_all THEN say ok_i_ve_successfully_completed_this_hotel
    support: 20
    probability: 0.3115
    alternatives:
      i_m_sorry_but_your_booking_request_failed: 0.2544
      is_there_anything_else_that_i_can: 0.1209
      alright_the_old_town_inn_ticks_all: 0.1095
    source: compiled
    evidence:
      - star-4819#4
  - rule: IF customer well_i_follow_this_dope_travel_blog, topic opening THEN say when_are_you_arriving
    support: 6
    probability: 0.1671
    alternatives:
      may_i_have_your_name_please: 0.1469
      what_hotel_would_you_like_to_stay: 0.1129
    source: compiled
    evidence:
      - star-589#3
      - star-589#4
      - star-2828#3
  - rule: IF customer sorry_i_changed_my_mind_get_me_hilton THEN say alright_the_hilton_hotel_ticks_all
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - star-861#2
      - star-2231#3
      - star-4040#8
  - rule: IF customer sorry_i_changed_my_mind_get_me_hilton, after ok_i_have_found_the_old_town_inn_2 THEN say ok_i_have_found_the_shadyside_inn_located_6
    support: 2
    probability: 0.871
    source: compiled
    evidence:
      - star-4040#8
  - rule: IF customer my_partner_actually_doesn_t_like_hilton_what THEN say the_old_town_inn_has_an_average_rating
    support: 5
    probability: 1.0
    source: compiled
    evidence:
      - star-1539#4
      - star-1863#4
      - star-1996#4
  - rule: IF customer my_partner_actually_doesn_t_like_hilton_what, after i_m_very_sorry_but_there_is_no_3 THEN say i_m_very_sorry_but_there_is_no
    support: 12
    probability: 0.4636
    alternatives:
      is_there_anything_else_that_i_can: 0.144
    source: compiled
    evidence:
      - star-1539#4
  - rule: IF customer my_partner_actually_doesn_t_like_hilton_what, after the_old_town_inn_has_an_average_rating THEN say the_hyatt_hotel_has_an_average_rating_2
    support: 21
    probability: 0.7155
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.1578
    source: compiled
    evidence:
      - star-1863#4
      - star-2889#3
  - rule: IF customer my_partner_actually_doesn_t_like_hilton_what, after the_hotel_is_south THEN say the_old_town_inn_has_an_average_rating_3
    support: 9
    probability: 0.62
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.2568
    source: compiled
    evidence:
      - star-4496#4
  - rule: IF customer now_can_you_get_the_rating THEN say the_old_town_inn_has_an_average_rating_2
    support: 7
    probability: 1.0
    source: compiled
    evidence:
      - star-262#6
      - star-746#0
      - star-974#0
  - rule: IF customer now_can_you_get_the_rating, after i_am_sorry_to_inform THEN say at_what_time_would
    support: 2
    probability: 0.5519
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1915
    source: compiled
    evidence:
      - star-262#6
  - rule: IF customer now_can_you_get_the_rating, after i_m_sorry_but_your_booking_request_failed THEN say ok_i_ve_successfully_completed_this_hotel
    support: 8
    probability: 0.4123
    alternatives:
      thank_you_and_goodbye: 0.1857
      is_there_anything_else_that_i_can: 0.1166
    source: compiled
    evidence:
      - star-1289#8
  - rule: IF customer now_can_you_get_the_rating, after hello_how_can_i_help THEN say the_old_town_inn_has_an_average_rating_3
    support: 27
    probability: 0.4006
    alternatives:
      ok_i_have_found_the_hilton_hotel_located: 0.219
      wait: 0.1333
    source: compiled
    evidence:
      - star-1456#1
      - star-3911#1
      - star-4303#1
  - rule: IF customer now_can_you_get_the_rating, after the_old_town_inn_has_an_average_rating_2 THEN say the_hilton_hotel_has_an_average_rating_5
    support: 22
    probability: 0.8846
    source: compiled
    evidence:
      - star-3911#4
  - rule: IF customer can_i_get_the_rating_of_the_shadyside THEN say the_hilton_hotel_has_an_average_rating_2
    support: 4
    probability: 0.5
    alternatives:
      ok_i_have_found_the_hilton_hotel_located_2: 0.25
      ok_i_have_found_the_hilton_hotel_located_3: 0.25
    source: compiled
    evidence:
      - star-597#4
      - star-597#6
      - star-698#5
  - rule: IF customer can_i_get_the_rating_of_the_shadyside, after the_hyatt_hotel_has_an_average_rating_4 THEN say the_shadyside_inn_has_an_average_rating_3
    support: 8
    probability: 0.3895
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.3446
      ok_i_have_found_the_hyatt_hotel_located: 0.1392
    source: compiled
    evidence:
      - star-597#4
  - rule: IF customer can_i_get_the_rating_of_the_shadyside, after ok_i_have_found_the_hilton_hotel_located_3 THEN say ok_i_have_found_the_hilton_hotel_located_3
    support: 7
    probability: 0.4628
    alternatives:
      the_hyatt_has_a_rating: 0.244
      ok_i_have_found_the_hyatt_hotel_located_2: 0.2436
    source: compiled
    evidence:
      - star-746#2
      - star-746#3
  - rule: IF customer can_i_get_the_rating_of_the_shadyside, after is_there_anything_else_that_i_can THEN say the_shadyside_inn_has_an_average_rating_2
    support: 74
    probability: 0.3575
    alternatives:
      the_hyatt_has_a_rating: 0.1535
      i_m_very_sorry_but_there_is_no_4: 0.1125
      ok_i_have_found_the_hilton_hotel_located_2: 0.1124
    source: compiled
    evidence:
      - star-1026#5
      - star-1096#6
      - star-1416#2
  - rule: IF customer my_name_is_ben_i_would THEN say i_m_very_sorry_but_there_is_no
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - star-1289#3
      - star-2082#3
      - star-3032#1
  - rule: IF customer my_name_is_ben_i_would, after alright_the_hyatt_hotel_ticks_all THEN say i_m_very_sorry_but_there_is_no_4
    support: 17
    probability: 0.742
    source: compiled
    evidence:
      - star-2082#3
  - rule: IF customer my_name_is_ben_i_would, after may_i_have_your_name_please THEN say what_hotel_would_you_like_to_stay
    support: 33
    probability: 0.4029
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.3944
    source: compiled
    evidence:
      - star-3032#1
  - rule: IF customer my_name_is_angela_and_i_am_staying THEN say at_what_hotel_are_you_currently_staying
    support: 2
    probability: 0.5
    alternatives:
      your_request_has_been_submitted_successfully: 0.5
    source: compiled
    evidence:
      - star-39#0
      - star-68#1
      - star-443#1
  - rule: IF customer my_name_is_angela_and_i_am_staying, after at_what_hotel_are_you_currently_staying THEN say could_you_provide_your_room_number_please
    support: 3
    probability: 0.4095
    alternatives:
      right_please_let_us_know_your_request_now: 0.4051
    source: compiled
    evidence:
      - star-2989#1
  - rule: IF customer may_12th_and_leaving_on_may_20th THEN say alright_the_old_town_inn_ticks_all
    support: 4
    probability: 0.3333
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.25
      when_will_you_be_leaving_again: 0.25
      do_you_have_any_requests: 0.1667
    source: compiled
    evidence:
      - star-127#5
      - star-232#3
      - star-419#3
  - rule: IF customer may_12th_and_leaving_on_may_20th, after when_are_you_arriving THEN say when_will_you_be_leaving_again
    support: 27
    probability: 0.4627
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.2453
      do_you_have_any_requests: 0.1345
      i_m_very_sorry_but_there_is_no: 0.1306
    source: compiled
    evidence:
      - star-127#5
      - star-232#3
      - star-419#3
  - rule: IF customer may_12th_and_leaving_on_may_20th, after when_will_you_be_leaving_again THEN say do_you_have_any_special_requests
    support: 7
    probability: 0.324
    alternatives:
      when_will_you_be_leaving_again: 0.2494
      i_m_very_sorry_but_there_is_no_2: 0.1751
      alright_the_old_town_inn_ticks_all: 0.1161
    source: compiled
    evidence:
      - star-419#4
      - star-4327#3
  - rule: IF customer actually_it_was_an_old_town THEN say alright_the_hilton_hotel_ticks_all
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - star-1163#3
      - star-1400#3
      - star-2064#3
  - rule: IF customer actually_it_was_an_old_town, after alright_the_old_town_inn_ticks_all THEN say alright_the_hyatt_hotel_ticks_all
    support: 16
    probability: 0.442
    alternatives:
      the_hyatt_is_available_then_should_i_book: 0.2057
      i_m_very_sorry_but_there_is_no_2: 0.1915
    source: compiled
    evidence:
      - star-1163#3
      - star-3618#5
  - rule: IF customer actually_it_was_an_old_town, after i_m_very_sorry_but_there_is_no_4 THEN say alright_the_old_town_inn_ticks_all
    support: 12
    probability: 0.5794
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.1843
    source: compiled
    evidence:
      - star-2064#3
  - rule: IF customer i_wanna_book_a_hotel_please THEN say may_i_have_your_name_please
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - star-589#1
      - star-989#2
      - star-2414#0
  - rule: IF customer okay_great THEN say is_there_anything_else_that_i_can
    support: 6
    probability: 0.5455
    alternatives:
      would_you_like_to_search_for_any_more: 0.2727
      ok_i_ve_successfully_completed_this_hotel: 0.1818
    source: compiled
    evidence:
      - star-373#6
      - star-889#7
      - star-952#1
  - rule: IF customer okay_great, after alright_the_hilton_hotel_ticks_all THEN say ok_i_ve_successfully_completed_this_hotel
    support: 21
    probability: 0.7065
    alternatives:
      is_there_anything_else_that_i_can: 0.1399
    source: compiled
    evidence:
      - star-2785#2
  - rule: IF customer okay_great, after ok_i_have_found_the_shadyside_inn_located_10 THEN say would_you_like_to_search_for_any_more
    support: 4
    probability: 0.5921
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.1829
      is_there_anything_else_that_i_can: 0.1653
    source: compiled
    evidence:
      - star-4379#1
  - rule: IF customer hi_can_you_help_me_reserve_a_room THEN say may_i_have_your_name_please
    support: 3
    probability: 0.5
    alternatives:
      what_hotel_would_you_like_to_stay: 0.5
    source: compiled
    evidence:
      - star-232#1
      - star-288#0
      - star-594#1
  - rule: IF customer thanks_have_a_good_day THEN say thank_you_and_goodbye
    support: 6
    probability: 0.5
    alternatives:
      goodbye_2: 0.3333
      would_you_like_to_search_for_any_more: 0.1667
    source: compiled
    evidence:
      - star-487#5
      - star-1874#6
      - star-1983#7
  - rule: IF customer thanks_have_a_good_day, after the_hyatt_hotel_has_an_average_rating_3 THEN say goodbye_2
    support: 7
    probability: 0.6032
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1557
      would_you_like_to_search_for_any_more: 0.1475
    source: compiled
    evidence:
      - star-1983#7
  - rule: IF customer thanks_have_a_good_day, after the_shadyside_inn_has_an_average_rating_2 THEN say goodbye_2
    support: 8
    probability: 0.5565
    alternatives:
      would_you_like_to_search_for_any_more: 0.2071
      the_old_town_inn_has_an_average_rating: 0.1381
    source: compiled
    evidence:
      - star-2044#7
  - rule: IF customer thanks_have_a_good_day, after the_hilton_hotel_has_an_average_rating THEN say goodbye_2
    support: 6
    probability: 0.4892
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.2244
      would_you_like_to_search_for_any_more: 0.1503
    source: compiled
    evidence:
      - star-2065#7
  - rule: IF customer thanks_have_a_good_day, after ok_i_have_found_the_shadyside_inn_located_7 THEN say goodbye_2
    support: 4
    probability: 0.5943
    alternatives:
      thank_you_and_goodbye: 0.136
    source: compiled
    evidence:
      - star-2520#7
  - rule: IF customer thanks_have_a_good_day, after ok_i_have_found_the_hyatt_hotel_located_5 THEN say would_you_like_to_search_for_any_more
    support: 4
    probability: 0.746
    source: compiled
    evidence:
      - star-2684#5
  - rule: IF customer thanks_have_a_good_day, after ok_i_have_found_the_hyatt_hotel_located_9 THEN say would_you_like_to_search_for_any_more
    support: 2
    probability: 0.4304
    alternatives:
      goodbye_2: 0.3407
    source: compiled
    evidence:
      - star-4509#7
  - rule: IF customer thanks_have_a_good_day, topic rated THEN say goodbye_2
    support: 9
    probability: 0.566
    alternatives:
      is_there_anything_else_that_i_can: 0.2794
    source: compiled
    evidence:
      - star-1874#6
      - star-1983#7
      - star-2044#7
  - rule: IF customer thanks_for_all_the_help_that_s_all THEN say goodbye_2
    support: 6
    probability: 0.5455
    alternatives:
      thank_you_and_goodbye: 0.2727
      is_there_anything_else_that_i_can: 0.1818
    source: compiled
    evidence:
      - star-594#8
      - star-766#9
      - star-1289#9
  - rule: IF customer thanks_for_all_the_help_that_s_all, after ok_i_ve_successfully_completed_this_hotel THEN say thank_you_and_goodbye
    support: 55
    probability: 0.656
    alternatives:
      is_there_anything_else_that_i_can: 0.1531
    source: compiled
    evidence:
      - star-594#8
      - star-1289#9
      - star-2312#8
  - rule: IF customer thanks_for_all_the_help_that_s_all, topic closing THEN say thank_you_and_goodbye
    support: 8
    probability: 0.4599
    alternatives:
      is_there_anything_else_that_i_can: 0.1907
      good_bye: 0.1189
    source: compiled
    evidence:
      - star-594#8
      - star-1289#9
      - star-1996#5
  - rule: IF customer shadyside_inn_near_the_south_part_of_town THEN say the_hyatt_hotel_has_an_average_rating_4
    support: 5
    probability: 0.5556
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_3: 0.4444
    source: compiled
    evidence:
      - star-766#1
      - star-766#3
      - star-1127#7
  - rule: IF customer shadyside_inn_near_the_south_part_of_town, after ok_i_have_found_the_hilton_hotel_located_3 THEN say ok_i_have_found_the_hyatt_hotel_located_9
    support: 10
    probability: 0.773
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1554
    source: compiled
    evidence:
      - star-766#3
  - rule: IF customer shadyside_inn_near_the_south_part_of_town, after is_there_anything_else_that_i_can THEN say the_shadyside_inn_has_an_average_rating_5
    support: 75
    probability: 0.5179
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_3: 0.2494
    source: compiled
    evidence:
      - star-1127#7
      - star-3169#6
  - rule: IF customer shadyside_inn_near_the_south_part_of_town, after i_m_sorry_but_your_booking_request_failed THEN say ok_i_ve_successfully_completed_this_hotel
    support: 8
    probability: 0.4124
    alternatives:
      thank_you_and_goodbye: 0.1857
      is_there_anything_else_that_i_can: 0.1166
    source: compiled
    evidence:
      - star-2674#5
  - rule: IF customer shadyside_inn_near_the_south_part_of_town, after the_shadyside_inn_has_an_average_rating_2 THEN say the_shadyside_inn_has_an_average_rating_3
    support: 15
    probability: 0.7391
    source: compiled
    evidence:
      - star-3396#2
  - rule: IF customer i_would_like_to_search_for_hilton_hotel THEN say the_hilton_hotel_has_an_average_rating
    support: 3
    probability: 0.6
    alternatives:
      ok_i_have_found_the_hilton_hotel_located_3: 0.4
    source: compiled
    evidence:
      - star-692#6
      - star-1141#0
      - star-1416#0
  - rule: IF customer i_would_like_to_search_for_hilton_hotel, after is_there_anything_else_that_i_can THEN say the_hyatt_hotel_has_an_average_rating_3
    support: 73
    probability: 0.4914
    alternatives:
      the_hyatt_has_a_rating: 0.1464
      ok_i_have_found_the_hyatt_hotel_located: 0.1261
    source: compiled
    evidence:
      - star-692#6
  - rule: IF customer i_would_like_to_search_for_hilton_hotel, after the_shadyside_inn_has_an_average_rating THEN say the_hotel_is_south
    support: 2
    probability: 0.5166
    alternatives:
      the_hyatt_has_a_rating: 0.1757
      the_old_town_inn_has_an_average_rating: 0.1717
    source: compiled
    evidence:
      - star-4496#3
  - rule: IF customer hi_my_name_is_ben THEN say right_please_let_us_know_your_request_now
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - star-262#3
      - star-321#3
      - star-487#1
  - rule: IF customer hi_my_name_is_ben, after could_you_provide_your_room_number_please THEN say at_what_time_would
    support: 4
    probability: 0.7348
    alternatives:
      your_request_has_been_submitted_successfully: 0.205
    source: compiled
    evidence:
      - star-2014#3
  - rule: IF customer that_won_t_do_i_ve_heard_good THEN say the_shadyside_inn_has_an_average_rating_3
    support: 4
    probability: 0.5714
    alternatives:
      would_you_like_to_search_for_any_more: 0.4286
    source: compiled
    evidence:
      - star-698#3
      - star-946#1
      - star-1477#3
  - rule: IF customer that_won_t_do_i_ve_heard_good, after alright_the_old_town_inn_ticks_all THEN say alright_the_hilton_hotel_ticks_all
    support: 14
    probability: 0.3775
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.1339
      ok_i_ve_successfully_completed_this_hotel: 0.1293
    source: compiled
    evidence:
      - star-1477#3
  - rule: IF customer that_won_t_do_i_ve_heard_good, after ok_i_have_found_the_hyatt_hotel_located_6 THEN say would_you_like_to_search_for_any_more
    support: 5
    probability: 0.7483
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1036
    source: compiled
    evidence:
      - star-1871#3
  - rule: IF customer that_won_t_do_i_ve_heard_good, after the_hyatt_hotel_has_an_average_rating THEN say the_hyatt_hotel_has_an_average_rating_3
    support: 12
    probability: 0.7375
    source: compiled
    evidence:
      - star-2260#3
  - rule: IF customer that_won_t_do_i_ve_heard_good, after the_hyatt_hotel_has_an_average_rating_3 THEN say the_hilton_hotel_has_an_average_rating_5
    support: 12
    probability: 0.4392
    alternatives:
      yes_2: 0.3062
      would_you_like_to_search_for_any_more: 0.1725
    source: compiled
    evidence:
      - star-2260#4
  - rule: IF customer that_won_t_do_i_ve_heard_good, after would_you_like_to_search_for_any_more THEN say yes_2
    support: 2
    probability: 0.3133
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.2597
      the_hyatt_has_a_rating: 0.1817
      ok_i_have_found_the_hyatt_hotel_located: 0.1138
    source: compiled
    evidence:
      - star-2413#3
  - rule: IF customer that_won_t_do_i_ve_heard_good, after the_shadyside_inn_has_an_average_rating THEN say would_you_like_to_search_for_any_more
    support: 6
    probability: 0.5193
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.2078
      the_hyatt_has_a_rating: 0.1669
    source: compiled
    evidence:
      - star-2889#5
  - rule: IF customer that_won_t_do_i_ve_heard_good, after ok_i_have_found_the_old_town_inn THEN say would_you_like_to_search_for_any_more
    support: 4
    probability: 0.7487
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1185
    source: compiled
    evidence:
      - star-4499#5
  - rule: IF customer may_30th THEN say i_m_very_sorry_but_there_is_no
    support: 4
    probability: 0.6667
    alternatives:
      alright_the_hilton_hotel_ticks_all: 0.3333
    source: compiled
    evidence:
      - star-129#3
      - star-190#3
      - star-843#2
  - rule: IF customer may_30th, after when_are_you_arriving THEN say i_m_very_sorry_but_there_is_no_3
    support: 20
    probability: 0.4066
    alternatives:
      alright_the_hilton_hotel_ticks_all: 0.2847
      hi_what_is_your_name: 0.1798
    source: compiled
    evidence:
      - star-843#2
      - star-1090#4
  - rule: IF customer ah_yes_from_may_14th_to_17th THEN say do_you_have_any_customer_requests
    support: 3
    probability: 0.4286
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2857
      may_i_have_your_name_please: 0.2857
    source: compiled
    evidence:
      - star-417#3
      - star-1533#2
      - star-1821#2
  - rule: IF customer ah_yes_from_may_14th_to_17th, after at_what_hotel_are_you_currently_staying THEN say i_m_very_sorry_but_there_is_no_2
    support: 4
    probability: 0.3487
    alternatives:
      may_i_have_your_name_please: 0.1271
      at_what_time_would: 0.1098
      right_please_let_us_know_your_request_now: 0.1096
    source: compiled
    evidence:
      - star-2742#3
  - rule: IF customer ah_yes_from_may_14th_to_17th, after when_will_you_be_leaving_again THEN say do_you_have_any_special_requests
    support: 8
    probability: 0.6074
    alternatives:
      the_room_is_available_would: 0.1409
      may_i_have_your_name_please: 0.1201
    source: compiled
    evidence:
      - star-4628#2
  - rule: IF customer hello_can_you_help_me_find_a_hotel THEN say hello_how_can_i_help
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - star-246#0
      - star-2661#0
      - star-2673#0
  - rule: IF customer yeah_i_don_t_even_wanna_go THEN say ok_i_ve_successfully_completed_this_hotel
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - star-1118#6
      - star-1418#6
      - star-2828#6
  - rule: IF customer yeah_i_don_t_even_wanna_go, after do_you_have_any_special_requests THEN say alright_the_old_town_inn_ticks_all
    support: 9
    probability: 0.6233
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.1965
    source: compiled
    evidence:
      - star-2828#6
  - rule: IF customer yeah_i_don_t_even_wanna_go, after i_m_very_sorry_but_there_is_no THEN say would_you_like_to_try_a_different_hotel
    support: 3
    probability: 0.5314
    alternatives:
      is_there_anything_else_that_i_can: 0.2254
      alright_the_old_town_inn_ticks_all: 0.1007
    source: compiled
    evidence:
      - star-3508#6
      - star-3781#6
  - rule: IF customer thank_you_that_s_all_i_needed_goodbye THEN say goodbye_2
    support: 3
    probability: 0.375
    alternatives:
      thank_you_and_goodbye: 0.375
      is_there_anything_else_that_i_can: 0.25
    source: compiled
    evidence:
      - star-739#8
      - star-1043#7
      - star-1533#7
  - rule: IF customer thank_you_that_s_all_i_needed_goodbye, after ok_i_ve_successfully_completed_this_hotel THEN say thank_you_and_goodbye
    support: 55
    probability: 0.803
    source: compiled
    evidence:
      - star-1533#7
      - star-3952#7
  - rule: IF customer thank_you_that_s_all_i_needed_goodbye, after is_there_anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 64
    probability: 0.5006
    alternatives:
      goodbye_2: 0.3841
    source: compiled
    evidence:
      - star-3385#5
  - rule: IF customer thank_you_that_s_all_i_needed_goodbye, topic closing THEN say thank_you_and_goodbye
    support: 6
    probability: 0.4742
    alternatives:
      is_there_anything_else_that_i_can: 0.2018
      good_bye: 0.1217
    source: compiled
    evidence:
      - star-1533#7
      - star-3385#5
      - star-3952#7
  - rule: IF customer no_that_s_all_thanks THEN say thank_you_and_goodbye
    support: 4
    probability: 0.6667
    alternatives:
      goodbye_2: 0.3333
    source: compiled
    evidence:
      - star-39#4
      - star-1330#8
      - star-1358#7
  - rule: IF customer no_that_s_all_thanks, topic rated THEN say goodbye_2
    support: 5
    probability: 0.6371
    alternatives:
      is_there_anything_else_that_i_can: 0.298
    source: compiled
    evidence:
      - star-1330#8
      - star-4176#9
  - rule: IF customer thanks_and_goodbye THEN say thank_you_and_goodbye
    support: 4
    probability: 0.5714
    alternatives:
      goodbye_2: 0.4286
    source: compiled
    evidence:
      - star-362#4
      - star-594#9
      - star-861#6
  - rule: IF customer thanks_and_goodbye, after ok_i_have_found_the_hyatt_hotel_located_2 THEN say goodbye_2
    support: 4
    probability: 0.617
    source: compiled
    evidence:
      - star-1405#7
  - rule: IF customer thanks_and_goodbye, after the_hilton_hotel_has_an_average_rating_3 THEN say goodbye_2
    support: 5
    probability: 0.6355
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1344
    source: compiled
    evidence:
      - star-4387#7
  - rule: IF customer thanks_and_goodbye, after the_old_town_inn_has_an_average_rating_2 THEN say goodbye_2
    support: 8
    probability: 0.7211
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1151
      is_there_anything_else_that_i_can: 0.1033
    source: compiled
    evidence:
      - star-4390#7
  - rule: IF customer thanks_and_goodbye, topic rated THEN say goodbye_2
    support: 6
    probability: 0.613
    alternatives:
      is_there_anything_else_that_i_can: 0.3199
    source: compiled
    evidence:
      - star-1273#7
      - star-1405#7
      - star-4387#7
  - rule: IF customer great_thanks_a_lot THEN say thank_you_and_goodbye
    support: 3
    probability: 0.6
    alternatives:
      is_there_anything_else_that_i_can: 0.4
    source: compiled
    evidence:
      - star-729#8
      - star-760#7
      - star-961#7
  - rule: IF customer great_thanks_a_lot, after ok_i_have_found_the_shadyside_inn_located_4 THEN say is_there_anything_else_that_i_can
    support: 3
    probability: 0.5428
    alternatives:
      thank_you_and_goodbye: 0.1079
      ok_i_have_found_the_hyatt_hotel_located: 0.106
    source: compiled
    evidence:
      - star-760#7
  - rule: IF customer great_thanks_a_lot, after the_shadyside_inn_has_an_average_rating THEN say is_there_anything_else_that_i_can
    support: 8
    probability: 0.3733
    alternatives:
      would_you_like_to_search_for_any_more: 0.301
      goodbye_2: 0.1914
    source: compiled
    evidence:
      - star-961#7
  - rule: IF customer great_thanks_a_lot, after the_shadyside_inn_has_an_average_rating_3 THEN say goodbye_2
    support: 5
    probability: 0.4627
    alternatives:
      is_there_anything_else_that_i_can: 0.2529
      the_old_town_inn_has_an_average_rating: 0.1494
    source: compiled
    evidence:
      - star-2260#7
  - rule: IF customer great_thanks_a_lot, after the_old_town_inn_has_an_average_rating_4 THEN say would_you_like_to_search_for_any_more
    support: 4
    probability: 0.4467
    alternatives:
      is_there_anything_else_that_i_can: 0.2888
      goodbye_2: 0.1395
    source: compiled
    evidence:
      - star-4278#7
  - rule: IF customer great_thanks_a_lot, topic rated THEN say goodbye_2
    support: 5
    probability: 0.5228
    alternatives:
      is_there_anything_else_that_i_can: 0.3806
    source: compiled
    evidence:
      - star-961#7
      - star-2260#7
      - star-4278#7
  - rule: IF customer thanks_for_the_help_bye THEN say goodbye_2
    support: 4
    probability: 0.5714
    alternatives:
      thank_you_and_goodbye: 0.4286
    source: compiled
    evidence:
      - star-597#7
      - star-1153#7
      - star-1186#8
  - rule: IF customer thanks_for_the_help_bye, after ok_i_ve_successfully_completed_this_hotel THEN say thank_you_and_goodbye
    support: 55
    probability: 0.8243
    source: compiled
    evidence:
      - star-1153#7
      - star-4146#3
  - rule: IF customer thanks_for_the_help_bye, after ok_i_have_found_the_hilton_hotel_located_5 THEN say would_you_like_to_search_for_any_more
    support: 2
    probability: 0.6304
    source: compiled
    evidence:
      - star-4193#3
  - rule: IF customer thanks_for_the_help_bye, after is_there_anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 64
    probability: 0.4518
    alternatives:
      goodbye_2: 0.4435
    source: compiled
    evidence:
      - star-4694#7
  - rule: IF customer thanks_for_the_help_bye, topic closing THEN say thank_you_and_goodbye
    support: 7
    probability: 0.4826
    alternatives:
      is_there_anything_else_that_i_can: 0.192
      good_bye: 0.1244
    source: compiled
    evidence:
      - star-1153#7
      - star-4146#3
      - star-4485#1
  - rule: IF customer actually_i_change_my_mind_i_want THEN say alright_the_hyatt_hotel_ticks_all
    support: 7
    probability: 0.5
    alternatives:
      i_m_very_sorry_but_there_is_no_2: 0.2143
      hello_can_i_have_your_name_please: 0.1429
      when_are_you_arriving: 0.1429
    source: compiled
    evidence:
      - star-594#3
      - star-651#1
      - star-812#3
  - rule: IF customer actually_i_change_my_mind_i_want, after alright_the_hilton_hotel_ticks_all THEN say alright_the_shadyside_inn_ticks_all
    support: 23
    probability: 0.4574
    alternatives:
      i_m_very_sorry_but_there_is_no_2: 0.2042
      yes_what_dates_do_you_want_to_book: 0.1597
      ok_i_ve_successfully_completed_this_hotel: 0.144
    source: compiled
    evidence:
      - star-651#1
      - star-1526#3
      - star-4363#3
  - rule: IF customer actually_i_change_my_mind_i_want, after i_m_very_sorry_but_there_is_no_2 THEN say alright_the_shadyside_inn_ticks_all
    support: 14
    probability: 0.4229
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2673
      yes_what_dates_do_you_want_to_book: 0.1498
    source: compiled
    evidence:
      - star-1404#1
  - rule: IF customer actually_i_change_my_mind_i_want, after i_m_very_sorry_but_there_is_no THEN say alright_the_hilton_hotel_ticks_all
    support: 22
    probability: 0.6756
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.1907
    source: compiled
    evidence:
      - star-3378#3
  - rule: IF customer i_just_remembered_that_center_is_kind THEN say ok_i_have_found_the_hilton_hotel_located_3
    support: 3
    probability: 0.6
    alternatives:
      the_hyatt_hotel_has_an_average_rating_3: 0.4
    source: compiled
    evidence:
      - star-1271#2
      - star-1994#2
      - star-2277#2
  - rule: IF customer i_just_remembered_that_center_is_kind, after ok_i_have_found_the_shadyside_inn_located_9 THEN say ok_i_have_found_the_old_town_inn_3
    support: 3
    probability: 0.6002
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1027
    source: compiled
    evidence:
      - star-2317#2
  - rule: IF customer i_just_remembered_that_center_is_kind, after would_you_like_to_search_for_any_more THEN say what_price_range_are_you_looking
    support: 3
    probability: 0.374
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.3606
      the_old_town_inn_has_an_average_rating: 0.1821
    source: compiled
    evidence:
      - star-3406#2
  - rule: IF customer i_just_remembered_that_center_is_kind, after the_hyatt_hotel_has_an_average_rating_3 THEN say the_hyatt_hotel_has_an_average_rating_3
    support: 10
    probability: 0.7151
    source: compiled
    evidence:
      - star-3517#3
  - rule: IF customer what_part_of_town THEN say the_hotel_is_south
    support: 5
    probability: 1.0
    source: compiled
    evidence:
      - star-2661#3
      - star-2793#3
      - star-2895#2
  - rule: IF customer i_m_staying_in_room_450_at_old THEN say at_what_time_would
    support: 3
    probability: 0.6
    alternatives:
      could_i_get_your_name_please: 0.4
    source: compiled
    evidence:
      - star-70#2
      - star-539#4
      - star-2178#0
  - rule: IF customer i_m_looking_for_the_hyatt_hotel_near THEN say ok_i_have_found_the_shadyside_inn_located_3
    support: 6
    probability: 1.0
    source: compiled
    evidence:
      - star-597#0
      - star-950#3
      - star-1330#3
  - rule: IF customer i_m_looking_for_the_hyatt_hotel_near, after ok_i_have_found_the_shadyside_inn_located_4 THEN say ok_i_have_found_the_old_town_inn_3
    support: 8
    probability: 0.7822
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1242
    source: compiled
    evidence:
      - star-950#3
  - rule: IF customer i_m_looking_for_the_hyatt_hotel_near, after hello_how_can_i_help THEN say ok_i_have_found_the_hyatt_hotel_located_4
    support: 10
    probability: 0.3105
    alternatives:
      any_particular_location_you_would_like_to_stay: 0.3052
      what_price_range_are_you_looking: 0.1247
    source: compiled
    evidence:
      - star-1813#1
      - star-3170#1
  - rule: IF customer hey_i_need_a_rating_for_a_hotel THEN say what_hotel_would_you_like_to_stay
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - star-2413#0
      - star-2684#0
      - star-2886#0
  - rule: IF customer wait_i_just_remembered_a_friend_recommended THEN say alright_the_old_town_inn_ticks_all
    support: 5
    probability: 0.5
    alternatives:
      when_are_you_arriving: 0.3
      is_there_anything_else_that_i_can: 0.2
    source: compiled
    evidence:
      - star-729#1
      - star-889#5
      - star-1093#3
  - rule: IF customer wait_i_just_remembered_a_friend_recommended, after what_hotel_would_you_like_to_stay THEN say when_are_you_arriving
    support: 29
    probability: 0.7683
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.1233
    source: compiled
    evidence:
      - star-729#1
  - rule: IF customer wait_i_just_remembered_a_friend_recommended, after the_hilton_hotel_has_an_average_rating_2 THEN say is_there_anything_else_that_i_can
    support: 8
    probability: 0.6017
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1271
    source: compiled
    evidence:
      - star-889#5
  - rule: IF customer wait_i_just_remembered_a_friend_recommended, after alright_the_old_town_inn_ticks_all THEN say alright_the_hilton_hotel_ticks_all
    support: 18
    probability: 0.3458
    alternatives:
      ok_i_ve_successfully_completed_this_hotel: 0.1836
      i_m_sorry_but_your_booking_request_failed: 0.1722
      hello_those_dates_are_available_shall_i_book: 0.1664
    source: compiled
    evidence:
      - star-1118#3
  - rule: IF customer wait_i_just_remembered_a_friend_recommended, after may_i_have_your_name_please THEN say when_are_you_arriving
    support: 42
    probability: 0.5036
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.3108
      hello_can_i_have_your_name_please: 0.1141
    source: compiled
    evidence:
      - star-1769#1
      - star-3142#2
  - rule: IF customer wait_i_just_remembered_a_friend_recommended, after i_m_very_sorry_but_there_is_no_4 THEN say alright_the_shadyside_inn_ticks_all
    support: 14
    probability: 0.5302
    alternatives:
      is_there_anything_else_that_i_can: 0.271
    source: compiled
    evidence:
      - star-1794#3
  - rule: IF customer wait_i_just_remembered_a_friend_recommended, after the_old_town_inn_has_an_average_rating_2 THEN say is_there_anything_else_that_i_can
    support: 5
    probability: 0.4319
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.2228
    source: compiled
    evidence:
      - star-1802#5
  - rule: IF customer wait_i_just_remembered_a_friend_recommended, after ok_i_ve_successfully_completed_this_hotel THEN say ok_i_ve_successfully_completed_this_hotel
    support: 15
    probability: 0.2268
    alternatives:
      hello_those_dates_are_available_shall_i_book: 0.1984
      i_m_sorry_but_your_booking_request_failed: 0.1578
      alright_the_old_town_inn_ticks_all: 0.1561
    source: compiled
    evidence:
      - star-2085#3
      - star-3572#3
  - rule: IF customer wait_i_just_remembered_a_friend_recommended, after when_are_you_arriving THEN say when_are_you_arriving
    support: 17
    probability: 0.4492
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.3225
    source: compiled
    evidence:
      - star-3030#3
  - rule: IF customer wait_i_just_remembered_a_friend_recommended, topic opening THEN say when_are_you_arriving
    support: 5
    probability: 0.1682
    alternatives:
      may_i_have_your_name_please: 0.1562
      what_hotel_would_you_like_to_stay: 0.1152
    source: compiled
    evidence:
      - star-729#1
      - star-1769#1
      - star-3030#3
  - rule: IF customer actually_my_wife_hates_old_town_inns_how THEN say the_hilton_hotel_has_an_average_rating_4
    support: 5
    probability: 0.7143
    alternatives:
      ok_i_have_found_the_hilton_hotel_located_4: 0.2857
    source: compiled
    evidence:
      - star-692#4
      - star-836#4
      - star-1127#5
  - rule: IF customer actually_my_wife_hates_old_town_inns_how, after the_old_town_inn_has_an_average_rating_2 THEN say the_shadyside_inn_has_an_average_rating_4
    support: 20
    probability: 0.7677
    alternatives:
      ok_i_have_found_the_hilton_hotel_located_4: 0.1724
    source: compiled
    evidence:
      - star-692#4
      - star-836#4
  - rule: IF customer actually_my_wife_hates_old_town_inns_how, after the_old_town_inn_has_an_average_rating_5 THEN say the_hyatt_hotel_in_the_west
    support: 13
    probability: 0.8866
    source: compiled
    evidence:
      - star-1532#4
  - rule: IF customer actually_my_wife_hates_old_town_inns_how, after the_hyatt_hotel_has_an_average_rating_5 THEN say the_shadyside_inn_has_an_average_rating_3
    support: 13
    probability: 0.8874
    source: compiled
    evidence:
      - star-2352#4
  - rule: IF customer actually_my_wife_hates_old_town_inns_how, after ok_i_have_found_the_old_town_inn_3 THEN say ok_i_have_found_the_hyatt_hotel_located_4
    support: 4
    probability: 0.7522
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1364
    source: compiled
    evidence:
      - star-2490#4
  - rule: IF customer actually_my_wife_hates_old_town_inns_how, after the_old_town_inn_has_an_average_rating_3 THEN say the_shadyside_inn_has_an_average_rating
    support: 15
    probability: 0.8068
    source: compiled
    evidence:
      - star-2889#4
  - rule: IF customer hilton_hotel_near_the_east_part_of_town THEN say the_hilton_hotel_has_an_average_rating_4
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - star-998#1
      - star-1279#1
      - star-2472#1
  - rule: IF customer hilton_hotel_near_the_east_part_of_town, after the_hotel_is_south THEN say the_old_town_inn_has_an_average_rating_2
    support: 7
    probability: 0.7991
    source: compiled
    evidence:
      - star-1279#1
  - rule: IF customer hilton_hotel_near_the_east_part_of_town, after what_price_range_are_you_looking THEN say ok_i_have_found_the_hilton_hotel_located_3
    support: 5
    probability: 0.4953
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.3381
    source: compiled
    evidence:
      - star-2472#1
  - rule: IF customer i_just_remembered_that_the_west_part THEN say the_hyatt_hotel_has_an_average_rating_2
    support: 8
    probability: 0.8
    alternatives:
      ok_i_have_found_the_shadyside_inn_located_8: 0.2
    source: compiled
    evidence:
      - star-690#2
      - star-710#2
      - star-1316#2
  - rule: IF customer i_just_remembered_that_the_west_part, after ok_i_have_found_the_shadyside_inn_located_3 THEN say ok_i_have_found_the_shadyside_inn_located_8
    support: 2
    probability: 0.3768
    alternatives:
      would_you_like_to_search_for_any_more: 0.2561
      ok_i_have_found_the_hyatt_hotel_located: 0.2194
    source: compiled
    evidence:
      - star-690#2
  - rule: IF customer i_just_remembered_that_the_west_part, after the_shadyside_inn_has_an_average_rating_5 THEN say the_shadyside_inn_has_an_average_rating_2
    support: 12
    probability: 0.7371
    alternatives:
      would_you_like_to_search_for_any_more: 0.1492
    source: compiled
    evidence:
      - star-710#2
      - star-1446#2
  - rule: IF customer i_just_remembered_that_the_west_part, after the_old_town_inn_is_in_the_cheap THEN say the_hilton_hotel_has_an_average_rating_3
    support: 12
    probability: 0.8851
    source: compiled
    evidence:
      - star-1316#2
  - rule: IF customer i_just_remembered_that_the_west_part, after is_there_anything_else_that_i_can THEN say the_hilton_hotel_has_an_average_rating
    support: 77
    probability: 0.7845
    source: compiled
    evidence:
      - star-2352#2
      - star-3647#2
  - rule: IF customer i_just_remembered_that_the_west_part, after ok_i_have_found_the_old_town_inn THEN say ok_i_have_found_the_shadyside_inn_located_8
    support: 3
    probability: 0.536
    alternatives:
      would_you_like_to_search_for_any_more: 0.2077
      the_old_town_inn_has_an_average_rating: 0.1964
    source: compiled
    evidence:
      - star-2553#2
  - rule: IF customer i_just_remembered_that_the_west_part, after ok_i_have_found_the_hilton_hotel_located_6 THEN say would_you_like_to_search_for_any_more
    support: 2
    probability: 0.5138
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1927
      the_old_town_inn_has_an_average_rating: 0.1566
    source: compiled
    evidence:
      - star-2684#2
  - rule: IF customer i_just_remembered_that_the_west_part, after the_hyatt_hotel_has_an_average_rating_5 THEN say the_hyatt_hotel_has_an_average_rating
    support: 16
    probability: 0.9047
    source: compiled
    evidence:
      - star-4318#2
  - rule: IF customer i_just_remembered_that_the_west_part, topic category THEN say ok_i_have_found_the_hyatt_hotel_located_2
    support: 2
    probability: 0.1685
    alternatives:
      ok_i_have_found_the_hilton_hotel_located_2: 0.16
      ok_i_have_found_the_shadyside_inn_located_2: 0.1598
      ok_i_have_found_the_shadyside_inn_located_8: 0.1413
    source: compiled
    evidence:
      - star-690#2
      - star-2553#2
  - rule: IF customer hi_i_d_like_to_reserve_a_room THEN say may_i_have_your_name_please
    support: 3
    probability: 0.6
    alternatives:
      do_you_have_any_special_requests: 0.4
    source: compiled
    evidence:
      - star-78#3
      - star-587#0
      - star-641#1
  - rule: IF customer hi_i_d_like_to_reserve_a_room, after when_are_you_arriving THEN say when_will_you_be_leaving_again
    support: 27
    probability: 0.3911
    alternatives:
      do_you_have_any_special_requests: 0.3233
      may_i_have_your_name_please: 0.16
    source: compiled
    evidence:
      - star-78#3
      - star-641#1
      - star-2279#2
  - rule: IF customer starting_on_may_6th_to_the_29th THEN say alright_the_hilton_hotel_ticks_all
    support: 2
    probability: 0.5
    alternatives:
      i_m_sorry_but_your_booking_request_failed: 0.5
    source: compiled
    evidence:
      - star-122#3
      - star-226#3
      - star-1292#5
  - rule: IF customer starting_on_may_6th_to_the_29th, after when_are_you_arriving THEN say when_will_you_be_leaving_again
    support: 27
    probability: 0.4835
    alternatives:
      do_you_have_any_special_requests: 0.242
      alright_the_hilton_hotel_ticks_all: 0.17
    source: compiled
    evidence:
      - star-122#3
      - star-2936#3
      - star-3378#1
  - rule: IF customer starting_on_may_6th_to_the_29th, after i_m_sorry_but_your_booking_request_failed THEN say i_m_sorry_but_your_booking_request_failed
    support: 6
    probability: 0.4705
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.2113
      thank_you_and_goodbye: 0.1202
    source: compiled
    evidence:
      - star-1292#5
  - rule: IF customer starting_on_may_6th_to_the_29th, after is_there_anything_else_that_i_can THEN say i_m_sorry_but_your_booking_request_failed
    support: 5
    probability: 0.248
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.2254
      the_old_town_inn_has_an_average_rating: 0.1511
      thank_you_and_goodbye: 0.1315
    source: compiled
    evidence:
      - star-3340#6
  - rule: IF customer yes_go_ahead THEN say i_m_sorry_but_your_booking_request_failed
    support: 3
    probability: 0.5
    alternatives:
      ok_i_ve_successfully_completed_this_hotel: 0.5
    source: compiled
    evidence:
      - star-122#5
      - star-651#2
      - star-1400#7
  - rule: IF customer yes_go_ahead, after alright_the_shadyside_inn_ticks_all THEN say ok_i_ve_successfully_completed_this_hotel
    support: 25
    probability: 0.5138
    alternatives:
      i_m_sorry_but_your_booking_request_failed: 0.4445
    source: compiled
    evidence:
      - star-122#5
      - star-651#2
  - rule: IF customer yes_go_ahead, after the_shadyside_inn_has_an_average_rating_2 THEN say is_there_anything_else_that_i_can
    support: 9
    probability: 0.5616
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.172
    source: compiled
    evidence:
      - star-1808#7
  - rule: IF customer yes_go_ahead, after what_hotel_would_you_like_to_stay THEN say ok_i_ve_successfully_completed_this_hotel
    support: 4
    probability: 0.3157
    alternatives:
      i_m_sorry_but_your_booking_request_failed: 0.1839
      when_are_you_arriving: 0.1678
    source: compiled
    evidence:
      - star-4487#2
  - rule: IF customer yes_perfect_that_would_be_great THEN say is_there_anything_else_that_i_can
    support: 2
    probability: 0.3333
    alternatives:
      ok_i_ve_successfully_completed_this_hotel: 0.3333
      your_request_has_been_submitted_successfully_5: 0.3333
    source: compiled
    evidence:
      - star-266#3
      - star-965#4
      - star-2044#0
  - rule: IF customer yes_perfect_that_would_be_great, after at_what_time_would THEN say your_request_has_been_submitted_successfully_5
    support: 18
    probability: 0.9561
    source: compiled
    evidence:
      - star-266#3
      - star-3997#3
  - rule: IF customer yes_perfect_that_would_be_great, after alright_the_shadyside_inn_ticks_all THEN say ok_i_ve_successfully_completed_this_hotel
    support: 24
    probability: 0.6052
    alternatives:
      i_m_sorry_but_your_booking_request_failed: 0.3118
    source: compiled
    evidence:
      - star-965#4
      - star-4338#2
  - rule: IF customer yes_perfect_that_would_be_great, after alright_the_old_town_inn_ticks_all THEN say ok_i_ve_successfully_completed_this_hotel
    support: 24
    probability: 0.6079
    alternatives:
      i_m_sorry_but_your_booking_request_failed: 0.2637
    source: compiled
    evidence:
      - star-2312#7
  - rule: IF customer yes_perfect_that_would_be_great, topic closing THEN say ok_i_ve_successfully_completed_this_hotel
    support: 3
    probability: 0.1791
    alternatives:
      i_m_sorry_but_your_booking_request_failed: 0.1691
    source: compiled
    evidence:
      - star-965#4
      - star-2312#7
      - star-4338#2
  - rule: IF customer yes_perfect_that_would_be_great, topic door THEN say your_request_has_been_submitted_successfully_5
    support: 2
    probability: 0.2797
    alternatives:
      at_what_hotel_are_you_currently_staying: 0.1305
      unfortunately_there_are_no_services_available: 0.1199
    source: compiled
    evidence:
      - star-266#3
      - star-3997#3
  - rule: IF customer my_name_is_alexis THEN say when_are_you_arriving
    support: 4
    probability: 0.5
    alternatives:
      i_m_very_sorry_but_there_is_no_4: 0.25
      what_hotel_would_you_like_to_stay: 0.25
    source: compiled
    evidence:
      - star-1526#0
      - star-1982#1
      - star-2040#1
  - rule: IF customer my_name_is_alexis, after could_i_get_your_name_please THEN say what_hotel_would_you_like_to_stay
    support: 2
    probability: 0.3945
    alternatives:
      at_what_hotel_are_you_currently_staying: 0.1639
      i_m_very_sorry_but_there_is_no: 0.1178
    source: compiled
    evidence:
      - star-3507#2
  - rule: IF customer my_name_is_john THEN say what_hotel_would_you_like_to_stay
    support: 3
    probability: 0.6
    alternatives:
      when_are_you_arriving: 0.4
    source: compiled
    evidence:
      - star-35#3
      - star-70#3
      - star-127#2
  - rule: IF customer my_name_is_john, after hello_how_can_i_help THEN say at_what_hotel_are_you_currently_staying
    support: 12
    probability: 0.3106
    alternatives:
      what_hotel_would_you_like_to_stay: 0.2
      right_please_let_us_know_your_request_now: 0.1569
    source: compiled
    evidence:
      - star-3656#1
  - rule: IF customer thank_you_for_your_help_goodbye THEN say goodbye_2
    support: 5
    probability: 0.7143
    alternatives:
      is_there_anything_else_that_i_can: 0.2857
    source: compiled
    evidence:
      - star-70#5
      - star-190#5
      - star-754#7
  - rule: IF customer thank_you_for_your_help_goodbye, after your_request_has_been_submitted_successfully_2 THEN say thank_you_and_goodbye
    support: 6
    probability: 0.5244
    alternatives:
      is_there_anything_else_that_i_can: 0.335
    source: compiled
    evidence:
      - star-70#5
  - rule: IF customer thank_you_for_your_help_goodbye, after i_m_very_sorry_but_there_is_no_2 THEN say is_there_anything_else_that_i_can
    support: 24
    probability: 0.5996
    alternatives:
      thank_you_and_goodbye: 0.2176
    source: compiled
    evidence:
      - star-190#5
  - rule: IF customer thank_you_for_your_help_goodbye, after i_m_very_sorry_but_there_is_no THEN say is_there_anything_else_that_i_can
    support: 25
    probability: 0.6132
    alternatives:
      thank_you_and_goodbye: 0.2142
    source: compiled
    evidence:
      - star-3129#2
  - rule: IF customer thank_you_for_your_help_goodbye, topic closing THEN say thank_you_and_goodbye
    support: 6
    probability: 0.4691
    alternatives:
      is_there_anything_else_that_i_can: 0.2134
      good_bye: 0.1212
    source: compiled
    evidence:
      - star-70#5
      - star-190#5
      - star-3129#2
  - rule: IF customer thanks_so_much_take_care THEN say thank_you_and_goodbye
    support: 3
    probability: 0.6
    alternatives:
      goodbye_2: 0.4
    source: compiled
    evidence:
      - star-626#7
      - star-746#7
      - star-1032#7
  - rule: IF customer thanks_so_much_take_care, after the_old_town_inn_has_an_average_rating_3 THEN say goodbye_2
    support: 3
    probability: 0.4582
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1907
      is_there_anything_else_that_i_can: 0.1215
    source: compiled
    evidence:
      - star-626#7
  - rule: IF customer thanks_so_much_take_care, after ok_i_have_found_the_hyatt_hotel_located_3 THEN say you_re_welcome_is_there_anything_else
    support: 2
    probability: 0.777
    alternatives:
      goodbye_2: 0.1268
    source: compiled
    evidence:
      - star-1236#5
  - rule: IF customer thanks_so_much_take_care, after alright_the_old_town_inn_ticks_all THEN say i_m_sorry_but_your_booking_request_failed
    support: 14
    probability: 0.6529
    source: compiled
    evidence:
      - star-2874#8
  - rule: IF customer thanks_so_much_take_care, topic rated THEN say goodbye_2
    support: 4
    probability: 0.6319
    alternatives:
      is_there_anything_else_that_i_can: 0.3042
    source: compiled
    evidence:
      - star-626#7
      - star-746#7
  - rule: IF customer my_name_s_angela_but_you_know_what THEN say when_are_you_arriving
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - star-1757#6
      - star-2490#2
      - star-2961#1
  - rule: IF customer i_need_to_search_for_a_hilton THEN say the_hilton_hotel_has_an_average_rating_5
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - star-698#6
      - star-740#1
      - star-946#0
  - rule: IF customer i_need_to_search_for_a_hilton, after ok_i_have_found_the_shadyside_inn_located_7 THEN say ok_i_have_found_the_hilton_hotel_located_2
    support: 2
    probability: 0.5084
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.3205
    source: compiled
    evidence:
      - star-4141#3
  - rule: IF customer no_thank_you_have_a_nice_day THEN say thank_you_and_goodbye
    support: 4
    probability: 0.3636
    alternatives:
      would_you_like_to_search_for_any_more: 0.2727
      is_there_anything_else_i_can: 0.1818
      is_there_anything_else_that_i_can: 0.1818
    source: compiled
    evidence:
      - star-424#3
      - star-652#3
      - star-711#7
  - rule: IF customer no_thank_you_have_a_nice_day, after the_hyatt_hotel_has_an_average_rating_5 THEN say is_there_anything_else_that_i_can
    support: 5
    probability: 0.4464
    alternatives:
      goodbye_2: 0.172
      the_old_town_inn_has_an_average_rating: 0.1346
    source: compiled
    evidence:
      - star-840#5
  - rule: IF customer no_thank_you_have_a_nice_day, after the_old_town_inn_has_an_average_rating_3 THEN say i_am_sorry_i_don_t_quite_understand
    support: 3
    probability: 0.4328
    alternatives:
      is_there_anything_else_that_i_can: 0.2089
      would_you_like_to_search_for_any_more: 0.1684
    source: compiled
    evidence:
      - star-1350#1
  - rule: IF customer no_thank_you_have_a_nice_day, after the_hyatt_hotel_in_the_west THEN say would_you_like_to_search_for_any_more
    support: 3
    probability: 0.5412
    alternatives:
      goodbye_2: 0.161
      is_there_anything_else_that_i_can: 0.1069
    source: compiled
    evidence:
      - star-1532#5
  - rule: IF customer no_thank_you_have_a_nice_day, after the_shadyside_inn_has_an_average_rating_5 THEN say is_there_anything_else_i_can
    support: 2
    probability: 0.5034
    alternatives:
      would_you_like_to_search_for_any_more: 0.2903
    source: compiled
    evidence:
      - star-2421#5
  - rule: IF customer no_thank_you_have_a_nice_day, after ok_i_have_found_the_hilton_hotel_located_5 THEN say would_you_like_to_search_for_any_more
    support: 4
    probability: 0.6304
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.2135
    source: compiled
    evidence:
      - star-3192#6
  - rule: IF customer no_thank_you_have_a_nice_day, after ok_i_have_found_the_hilton_hotel_located_3 THEN say would_you_like_to_search_for_any_more
    support: 3
    probability: 0.4642
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_2: 0.2821
    source: compiled
    evidence:
      - star-4235#1
  - rule: IF customer no_thank_you_have_a_nice_day, topic rated THEN say goodbye_2
    support: 6
    probability: 0.4547
    alternatives:
      is_there_anything_else_that_i_can: 0.3368
    source: compiled
    evidence:
      - star-711#7
      - star-840#5
      - star-1350#1
  - rule: IF customer thats_okay_thanks_anyway_goodbye THEN say thank_you_and_goodbye
    support: 8
    probability: 0.7273
    alternatives:
      is_there_anything_else_that_i_can: 0.2727
    source: compiled
    evidence:
      - star-75#8
      - star-419#5
      - star-1821#7
  - rule: IF customer may_5th_and_i_ll_be_staying_till THEN say alright_the_shadyside_inn_ticks_all
    support: 5
    probability: 0.7143
    alternatives:
      when_will_you_be_leaving_again: 0.2857
    source: compiled
    evidence:
      - star-75#4
      - star-75#5
      - star-1093#2
  - rule: IF customer may_5th_and_i_ll_be_staying_till, after when_are_you_arriving THEN say when_will_you_be_leaving_again
    support: 27
    probability: 0.4567
    alternatives:
      alright_the_shadyside_inn_ticks_all: 0.2074
      do_you_have_any_special_requests: 0.1294
    source: compiled
    evidence:
      - star-75#4
      - star-75#5
      - star-2269#2
  - rule: IF customer may_5th_and_i_ll_be_staying_till, after may_i_have_your_name_please THEN say alright_the_hyatt_hotel_ticks_all
    support: 48
    probability: 0.4633
    alternatives:
      when_are_you_arriving: 0.184
      any_special_requests: 0.136
    source: compiled
    evidence:
      - star-3340#2
  - rule: IF customer may_5th_and_i_ll_be_staying_till, after alright_the_old_town_inn_ticks_all THEN say alright_the_old_town_inn_ticks_all
    support: 18
    probability: 0.5922
    alternatives:
      any_special_requests: 0.1431
    source: compiled
    evidence:
      - star-4153#5
  - rule: IF customer yo THEN say hello_how_can_i_help
    support: 5
    probability: 1.0
    source: compiled
    evidence:
      - star-989#0
      - star-2828#0
      - star-2857#0
  - rule: IF customer no_2 THEN say thank_you_and_goodbye
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - star-456#7
      - star-3005#3
      - star-4386#4
  - rule: IF customer no_2, after may_i_have_your_name_please THEN say may_i_have_your_name_please
    support: 13
    probability: 0.3095
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.1591
      when_are_you_arriving: 0.1439
      i_m_very_sorry_but_there_is_no: 0.1375
    source: compiled
    evidence:
      - star-3005#3
  - rule: IF customer no_that_s_all_i_needed THEN say goodbye_2
    support: 6
    probability: 0.75
    alternatives:
      thank_you_and_goodbye: 0.25
    source: compiled
    evidence:
      - star-663#7
      - star-690#7
      - star-840#7
  - rule: IF customer no_that_s_all_i_needed, after i_m_sorry_but_your_booking_request_failed THEN say thank_you_and_goodbye
    support: 30
    probability: 0.7803
    source: compiled
    evidence:
      - star-663#7
  - rule: IF customer no_that_s_all_i_needed, after your_request_has_been_submitted_successfully_2 THEN say thank_you_and_goodbye
    support: 7
    probability: 0.7855
    source: compiled
    evidence:
      - star-2605#5
  - rule: IF customer no_that_s_all_i_needed, topic closing THEN say thank_you_and_goodbye
    support: 7
    probability: 0.4921
    alternatives:
      is_there_anything_else_that_i_can: 0.1788
      good_bye: 0.1275
    source: compiled
    evidence:
      - star-663#7
      - star-2605#5
  - rule: IF customer thank_you_very_much THEN say is_there_anything_else_that_i_can
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - star-39#3
      - star-216#2
      - star-998#5
  - rule: IF customer okay_great_thanks_for_your_help THEN say goodbye_2
    support: 3
    probability: 0.5
    alternatives:
      would_you_like_to_search_for_any_more: 0.5
    source: compiled
    evidence:
      - star-698#7
      - star-1813#2
      - star-2421#7
  - rule: IF customer okay_great_thanks_for_your_help, after the_hotel_is_south THEN say would_you_like_to_search_for_any_more
    support: 4
    probability: 0.6243
    alternatives:
      goodbye_2: 0.2636
    source: compiled
    evidence:
      - star-2895#3
  - rule: IF customer okay_great_thanks_for_your_help, after ok_i_have_found_the_old_town_inn_2 THEN say would_you_like_to_search_for_any_more
    support: 4
    probability: 0.8035
    source: compiled
    evidence:
      - star-3121#3
  - rule: IF customer okay_great_thanks_for_your_help, after your_request_has_been_submitted_successfully_4 THEN say thank_you_and_goodbye
    support: 5
    probability: 0.6335
    alternatives:
      is_there_anything_else_that_i_can: 0.2068
    source: compiled
    evidence:
      - star-3905#4
  - rule: IF customer okay_great_thanks_for_your_help, after ok_i_have_found_the_hyatt_hotel_located_8 THEN say would_you_like_to_search_for_any_more
    support: 4
    probability: 0.7193
    alternatives:
      goodbye_2: 0.1706
    source: compiled
    evidence:
      - star-4499#7
  - rule: IF customer okay_great_thanks_for_your_help, topic closing THEN say thank_you_and_goodbye
    support: 4
    probability: 0.4548
    alternatives:
      is_there_anything_else_that_i_can: 0.2305
      good_bye: 0.1182
    source: compiled
    evidence:
      - star-3905#4
  - rule: IF customer okay_cool_thanks_for_the_help THEN say is_there_anything_else_that_i_can
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - star-597#5
      - star-1207#7
      - star-1505#1
  - rule: IF customer okay_cool_thanks_for_the_help, topic closing THEN say thank_you_and_goodbye
    support: 4
    probability: 0.4022
    alternatives:
      is_there_anything_else_that_i_can: 0.2513
      good_bye: 0.1033
    source: compiled
    evidence:
      - star-2954#9
  - rule: IF customer alright_thanks THEN say is_there_anything_else_that_i_can
    support: 3
    probability: 0.6
    alternatives:
      thank_you_and_goodbye: 0.4
    source: compiled
    evidence:
      - star-861#4
      - star-2179#1
      - star-2179#7
  - rule: IF customer alright_thanks, after i_m_very_sorry_but_there_is_no_4 THEN say thank_you_and_goodbye
    support: 17
    probability: 0.4766
    alternatives:
      is_there_anything_else_that_i_can: 0.4203
    source: compiled
    evidence:
      - star-3375#2
  - rule: IF customer alright_thanks, topic closing THEN say thank_you_and_goodbye
    support: 4
    probability: 0.4168
    alternatives:
      is_there_anything_else_that_i_can: 0.2352
      good_bye: 0.1061
    source: compiled
    evidence:
      - star-861#4
      - star-2247#5
      - star-3375#2
  - rule: IF customer actually_the_west_of_town_is_trendy_search THEN say the_hilton_hotel_has_an_average_rating_4
    support: 3
    probability: 0.6
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located_6: 0.4
    source: compiled
    evidence:
      - star-1505#3
      - star-1532#3
      - star-2352#3
  - rule: IF customer actually_the_west_of_town_is_trendy_search, after the_old_town_inn_has_an_average_rating_2 THEN say the_old_town_inn_has_an_average_rating_5
    support: 18
    probability: 0.7707
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.137
    source: compiled
    evidence:
      - star-1532#3
  - rule: IF customer actually_the_west_of_town_is_trendy_search, after the_hyatt_hotel_has_an_average_rating_2 THEN say ok_i_have_found_the_hyatt_hotel_located_6
    support: 4
    probability: 0.4347
    alternatives:
      the_hyatt_hotel_has_an_average_rating_5: 0.3483
      is_there_anything_else_that_i_can: 0.1082
    source: compiled
    evidence:
      - star-2352#3
      - star-4776#3
  - rule: IF customer actually_the_west_of_town_is_trendy_search, after ok_i_have_found_the_hilton_hotel_located THEN say ok_i_have_found_the_shadyside_inn_located
    support: 7
    probability: 0.7005
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.174
    source: compiled
    evidence:
      - star-4166#3
  - rule: IF customer oh_man_i_just_remember_from_a_previous THEN say ok_i_have_found_the_hyatt_hotel_located_7
    support: 3
    probability: 0.6
    alternatives:
      the_hilton_hotel_has_an_average_rating_2: 0.4
    source: compiled
    evidence:
      - star-1802#2
      - star-3500#2
      - star-4267#2
  - rule: IF customer oh_man_i_just_remember_from_a_previous, after the_hotel_is_called_old_town_inn THEN say the_hilton_hotel_has_an_average_rating_2
    support: 4
    probability: 0.7594
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1461
    source: compiled
    evidence:
      - star-1802#2
  - rule: IF customer oh_man_i_just_remember_from_a_previous, after ok_i_have_found_the_hyatt_hotel_located_7 THEN say ok_i_have_found_the_hyatt_hotel_located_9
    support: 6
    probability: 0.8098
    source: compiled
    evidence:
      - star-3500#2
  - rule: IF customer oh_man_i_just_remember_from_a_previous, after the_hilton_hotel_has_an_average_rating_3 THEN say the_hilton_hotel_has_an_average_rating_2
    support: 12
    probability: 0.5966
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.2892
    source: compiled
    evidence:
      - star-4314#2
  - rule: IF customer oh_man_i_just_remember_from_a_previous, after what_price_range_are_you_looking THEN say ok_i_have_found_the_shadyside_inn_located_3
    support: 7
    probability: 0.7422
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1536
    source: compiled
    evidence:
      - star-4509#2
  - rule: IF customer i_would_like_to_search_for_shadyside_inn THEN say the_shadyside_inn_has_an_average_rating_5
    support: 5
    probability: 1.0
    source: compiled
    evidence:
      - star-710#1
      - star-711#0
      - star-1894#1
  - rule: IF customer can_you_give_me_rating_of_hilton_hotel THEN say the_hilton_hotel_has_an_average_rating
    support: 5
    probability: 1.0
    source: compiled
    evidence:
      - star-840#6
      - star-897#6
      - star-1456#8
  - rule: IF customer can_you_give_me_rating_of_hilton_hotel, after is_there_anything_else_that_i_can THEN say the_old_town_inn_has_an_average_rating_4
    support: 75
    probability: 0.7579
    source: compiled
    evidence:
      - star-840#6
  - rule: IF customer can_you_give_me_rating_of_hilton_hotel, after ok_i_have_found_the_hyatt_hotel_located THEN say the_hilton_hotel_has_an_average_rating_3
    support: 8
    probability: 0.7218
    source: compiled
    evidence:
      - star-897#6
  - rule: IF customer hi_i_m_looking_for_the_rating THEN say the_hyatt_hotel_has_an_average_rating_2
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - star-952#0
      - star-1279#4
      - star-3135#0
  - rule: IF customer hi_i_m_looking_for_the_rating, after hello_how_can_i_help THEN say any_particular_location_you_would_like_to_stay
    support: 7
    probability: 0.4798
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1178
    source: compiled
    evidence:
      - star-4854#1
  - rule: IF customer hello_my_name_is_angela_and_i_would THEN say alright_the_hilton_hotel_ticks_all
    support: 2
    probability: 0.3333
    alternatives:
      do_you_have_any_other_requests: 0.3333
      i_m_sorry_but_your_booking_request_failed: 0.3333
    source: compiled
    evidence:
      - star-409#0
      - star-651#0
      - star-734#0
  - rule: IF customer hello_my_name_is_angela_and_i_would, after when_are_you_arriving THEN say when_will_you_be_leaving_again
    support: 27
    probability: 0.4942
    alternatives:
      do_you_have_any_special_requests: 0.3162
    source: compiled
    evidence:
      - star-1196#2
  - rule: IF customer my_name_is_john_i_want_a_reservation THEN say alright_the_hilton_hotel_ticks_all
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - star-1796#2
      - star-3899#0
      - star-4385#2
  - rule: IF customer my_name_is_john_i_want_a_reservation, after when_are_you_arriving THEN say alright_the_old_town_inn_ticks_all
    support: 21
    probability: 0.4704
    alternatives:
      i_m_very_sorry_but_there_is_no_2: 0.2789
    source: compiled
    evidence:
      - star-1796#2
      - star-4385#2
  - rule: IF customer ok_then_nevermind_good_bye THEN say thank_you_and_goodbye
    support: 5
    probability: 1.0
    source: compiled
    evidence:
      - star-1378#7
      - star-1539#7
      - star-3044#2
  - rule: IF customer ah_good_thats_it_for_now_thanks THEN say goodbye_2
    support: 2
    probability: 0.3333
    alternatives:
      is_there_anything_else_that_i_can: 0.3333
      thank_you_and_goodbye: 0.3333
    source: compiled
    evidence:
      - star-692#7
      - star-971#8
      - star-998#7
  - rule: IF customer ah_good_thats_it_for_now_thanks, after i_m_sorry_but_your_booking_request_failed THEN say thank_you_and_goodbye
    support: 30
    probability: 0.6185
    alternatives:
      is_there_anything_else_that_i_can: 0.2706
    source: compiled
    evidence:
      - star-971#8
  - rule: IF customer ah_good_thats_it_for_now_thanks, after is_there_anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 63
    probability: 0.4686
    alternatives:
      goodbye_2: 0.3489
    source: compiled
    evidence:
      - star-2247#6
  - rule: IF customer ah_good_thats_it_for_now_thanks, topic closing THEN say thank_you_and_goodbye
    support: 5
    probability: 0.4641
    alternatives:
      is_there_anything_else_that_i_can: 0.2151
      good_bye: 0.1191
    source: compiled
    evidence:
      - star-971#8
      - star-2247#6
  - rule: IF customer hi_can_you_help_me_make_a_reservation THEN say may_i_have_your_name_please
    support: 2
    probability: 0.5
    alternatives:
      when_are_you_arriving: 0.5
    source: compiled
    evidence:
      - star-791#0
      - star-1153#0
      - star-2064#0
  - rule: IF customer no_thanks_goodbye THEN say goodbye_2
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - star-226#7
      - star-855#8
      - star-2369#3
  - rule: IF customer no_thanks_goodbye, after i_m_very_sorry_but_there_is_no THEN say would_you_like_to_try_a_different_hotel
    support: 3
    probability: 0.7838
    source: compiled
    evidence:
      - star-226#7
  - rule: IF customer oh_that_s_bad_thank_you_for_all THEN say goodbye_2
    support: 2
    probability: 0.5
    alternatives:
      is_there_anything_else_that_i_can: 0.5
    source: compiled
    evidence:
      - star-1211#6
      - star-3189#7
      - star-3192#8
  - rule: IF customer oh_that_s_bad_thank_you_for_all, after i_m_very_sorry_but_there_is_no_3 THEN say would_you_like_to_try_a_different_hotel
    support: 3
    probability: 0.6686
    alternatives:
      is_there_anything_else_that_i_can: 0.2227
    source: compiled
    evidence:
      - star-1211#6
  - rule: IF customer oh_that_s_bad_thank_you_for_all, after the_old_town_inn_is_in_the_cheap THEN say is_there_anything_else_that_i_can
    support: 3
    probability: 0.5807
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1982
    source: compiled
    evidence:
      - star-3192#8
  - rule: IF customer that_s_it_i_appreciate THEN say thank_you_and_goodbye
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - star-1108#7
      - star-3634#3
      - star-3921#7
  - rule: IF customer that_s_it_i_appreciate, after alright_the_hyatt_hotel_ticks_all THEN say ok_i_ve_successfully_completed_this_hotel
    support: 18
    probability: 0.6365
    source: compiled
    evidence:
      - star-1108#7
  - rule: IF customer that_s_fine_i_ve_just_read THEN say i_m_very_sorry_but_there_is_no
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - star-843#4
      - star-1358#4
      - star-1769#4
  - rule: IF customer that_s_fine_i_ve_just_read, after what_hotel_would_you_like_to_stay THEN say when_are_you_arriving
    support: 27
    probability: 0.5033
    alternatives:
      you_re_welcome_is_there_anything_else: 0.2083
    source: compiled
    evidence:
      - star-843#4
      - star-3999#3
  - rule: IF customer that_s_fine_i_ve_just_read, after i_m_very_sorry_but_there_is_no THEN say i_m_very_sorry_but_there_is_no_3
    support: 12
    probability: 0.2957
    alternatives:
      is_there_anything_else_that_i_can: 0.2364
      the_hyatt_is_available_then_should_i_book: 0.206
      alright_the_old_town_inn_ticks_all: 0.1676
    source: compiled
    evidence:
      - star-2160#3
  - rule: IF customer that_s_fine_i_ve_just_read, topic opening THEN say may_i_have_your_name_please
    support: 2
    probability: 0.1748
    alternatives:
      when_are_you_arriving: 0.1498
    source: compiled
    evidence:
      - star-843#4
      - star-3999#3
      - star-4259#3
  - rule: IF customer may_5th_actually_a_friend_recommended THEN say when_will_you_be_leaving_again
    support: 5
    probability: 1.0
    source: compiled
    evidence:
      - star-729#3
      - star-971#2
      - star-2473#3
  - rule: IF customer old_town_inn_room_351 THEN say at_what_time_would
    support: 4
    probability: 0.3333
    alternatives:
      right_please_let_us_know_your_request_now: 0.25
      when_are_you_arriving: 0.25
      could_i_get_your_name_please: 0.1667
    source: compiled
    evidence:
      - star-115#3
      - star-220#3
      - star-266#2
  - rule: IF customer old_town_inn_room_351, after what_hotel_would_you_like_to_stay THEN say when_are_you_arriving
    support: 27
    probability: 0.6585
    alternatives:
      when_will_you_be_leaving_again: 0.1142
    source: compiled
    evidence:
      - star-115#3
      - star-220#3
      - star-373#3
  - rule: IF customer old_town_inn_room_351, after at_what_hotel_are_you_currently_staying THEN say right_please_let_us_know_your_request_now
    support: 9
    probability: 0.3726
    alternatives:
      at_what_time_would: 0.3555
      could_i_get_your_name_please: 0.1511
      could_you_provide_your_room_number_please: 0.1107
    source: compiled
    evidence:
      - star-289#3
      - star-434#2
      - star-537#3
  - rule: IF customer old_town_inn_room_351, after i_m_sorry_but_your_booking_request_failed THEN say i_m_sorry_but_your_booking_request_failed
    support: 5
    probability: 0.326
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.1442
      thank_you_and_goodbye: 0.1411
      what_hotel_would_you_like_to_stay: 0.1075
    source: compiled
    evidence:
      - star-1404#3
  - rule: IF customer old_town_inn_room_351, topic opening THEN say when_are_you_arriving
    support: 6
    probability: 0.1663
    alternatives:
      may_i_have_your_name_please: 0.1607
      what_hotel_would_you_like_to_stay: 0.1232
    source: compiled
    evidence:
      - star-115#3
      - star-220#3
      - star-373#3
  - rule: IF customer 4_okay_nice_i_just_remembered_my_partner THEN say the_hilton_hotel_has_an_average_rating_2
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - star-2074#4
      - star-2179#4
      - star-3010#4
  - rule: IF customer 4_okay_nice_i_just_remembered_my_partner, after ok_i_have_found_the_hilton_hotel_located_2 THEN say ok_i_have_found_the_hilton_hotel_located_2
    support: 3
    probability: 0.6044
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1995
    source: compiled
    evidence:
      - star-2074#4
  - rule: IF customer 4_okay_nice_i_just_remembered_my_partner, after the_hyatt_hotel_has_an_average_rating_4 THEN say the_hilton_hotel_has_an_average_rating_3
    support: 6
    probability: 0.5145
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1943
    source: compiled
    evidence:
      - star-3189#4
  - rule: IF customer i_m_looking_for_a_hilton_hotel THEN say the_hilton_hotel_has_an_average_rating_2
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - star-739#5
      - star-1150#0
      - star-1894#3
  - rule: IF customer i_m_looking_for_a_hilton_hotel, after the_old_town_inn_has_an_average_rating_3 THEN say the_old_town_inn_has_an_average_rating
    support: 13
    probability: 0.7581
    source: compiled
    evidence:
      - star-1894#3
  - rule: IF customer i_m_looking_for_a_hilton_hotel, after what_hotel_would_you_like_to_stay THEN say the_shadyside_inn_has_an_average_rating
    support: 11
    probability: 0.4433
    alternatives:
      when_are_you_arriving: 0.1752
    source: compiled
    evidence:
      - star-2413#1
  - rule: IF customer let_s_move_to_to_june_4th THEN say i_m_very_sorry_but_there_is_no
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - star-1915#6
      - star-2828#5
      - star-3508#5
  - rule: IF customer let_s_move_to_to_june_4th, after is_there_anything_else_that_i_can THEN say i_m_very_sorry_but_there_is_no_2
    support: 21
    probability: 0.4
    alternatives:
      the_old_town_inn_has_an_average_rating: 0.1728
      thank_you_and_goodbye: 0.1504
    source: compiled
    evidence:
      - star-1915#6
  - rule: IF customer let_s_move_to_to_june_4th, after when_are_you_arriving THEN say do_you_have_any_special_requests
    support: 15
    probability: 0.5741
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2377
    source: compiled
    evidence:
      - star-2828#5
  - rule: IF customer may_23rd THEN say may_i_have_your_name_please
    support: 3
    probability: 0.3333
    alternatives:
      i_m_sorry_but_your_booking_request_failed: 0.2222
      i_m_very_sorry_but_there_is_no_3: 0.2222
      ok_i_ve_successfully_completed_this_hotel: 0.2222
    source: compiled
    evidence:
      - star-78#4
      - star-115#5
      - star-122#4
  - rule: IF customer may_23rd, after when_will_you_be_leaving_again THEN say do_you_have_any_special_requests
    support: 6
    probability: 0.2468
    alternatives:
      may_i_have_your_name_please: 0.2391
      ok_i_ve_successfully_completed_this_hotel: 0.1764
      i_m_very_sorry_but_there_is_no_3: 0.158
    source: compiled
    evidence:
      - star-78#4
      - star-115#5
      - star-122#4
  - rule: IF customer may_23rd, after is_there_anything_else_that_i_can THEN say i_m_sorry_but_your_booking_request_failed
    support: 5
    probability: 0.2073
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.2002
      the_old_town_inn_has_an_average_rating: 0.112
    source: compiled
    evidence:
      - star-1404#5
  - rule: IF unknown THEN say is_there_anything_else_that_i_can
    support: 31
    probability: 0.246
    alternatives:
      i_m_very_sorry_but_there_is_no_2: 0.119
    source: compiled
    evidence:
      - star-115#4
      - star-166#1
      - star-205#3
  - rule: IF unknown, after when_are_you_arriving THEN say when_will_you_be_leaving_again
    support: 28
    probability: 0.3127
    alternatives:
      i_m_very_sorry_but_there_is_no_2: 0.1975
      do_you_have_any_other_requests: 0.1884
    source: compiled
    evidence:
      - star-115#4
      - star-373#2
      - star-589#5
  - rule: IF unknown, after i_am_sorry_to_inform THEN say i_am_sorry_to_inform
    support: 6
    probability: 0.5131
    alternatives:
      is_there_anything_else_that_i_can: 0.2055
    source: compiled
    evidence:
      - star-205#3
      - star-3905#2
  - rule: IF unknown, after at_what_time_would THEN say your_request_has_been_submitted_successfully_2
    support: 20
    probability: 0.5539
    alternatives:
      i_am_sorry_to_inform: 0.1749
      yes_what_dates_do_you_want_to_book: 0.1055
    source: compiled
    evidence:
      - star-262#5
      - star-262#7
      - star-289#4
  - rule: IF unknown, after could_i_get_your_name_please THEN say your_request_has_been_submitted_successfully
    support: 9
    probability: 0.3178
    alternatives:
      i_am_sorry_to_inform: 0.2479
      at_what_hotel_are_you_currently_staying: 0.1546
      do_you_have_any_preferences_ratingwise: 0.1042
    source: compiled
    evidence:
      - star-288#3
  - rule: IF unknown, after is_there_anything_else_that_i_can THEN say alright_the_hyatt_hotel_ticks_all
    support: 24
    probability: 0.2248
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.14
      is_there_anything_else_that_i_can: 0.1075
      thank_you_and_goodbye: 0.1062
    source: compiled
    evidence:
      - star-650#6
      - star-2160#5
      - star-4716#5
  - rule: IF unknown, after do_you_have_any_customer_requests THEN say i_m_very_sorry_but_there_is_no_2
    support: 17
    probability: 0.3432
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.2835
      do_you_have_any_special_requests: 0.1607
    source: compiled
    evidence:
      - star-675#5
  - rule: IF unknown, after when_will_you_be_leaving_again THEN say may_i_have_your_name_please
    support: 7
    probability: 0.2445
    alternatives:
      i_m_very_sorry_but_there_is_no_2: 0.2222
      do_you_have_any_special_requests: 0.133
      the_room_is_available_would: 0.1029
    source: compiled
    evidence:
      - star-729#4
      - star-2156#3
      - star-2857#5
  - rule: IF unknown, after thank_you_and_goodbye THEN say i_m_very_sorry_but_there_is_no
    support: 17
    probability: 0.3032
    alternatives:
      good_bye: 0.2085
      thank_you_and_goodbye: 0.1694
    source: compiled
    evidence:
      - star-861#5
      - star-2014#11
  - rule: IF unknown, after alright_the_hilton_hotel_ticks_all THEN say i_m_sorry_but_your_booking_request_failed
    support: 18
    probability: 0.2443
    alternatives:
      alright_the_hilton_hotel_ticks_all: 0.2104
      ok_i_ve_successfully_completed_this_hotel: 0.1649
      i_m_very_sorry_but_there_is_no: 0.1523
    source: compiled
    evidence:
      - star-971#7
      - star-1032#5
  - rule: IF unknown, after hello_how_can_i_help THEN say hello_how_can_i_help
    support: 5
    probability: 0.1643
    alternatives:
      may_i_have_your_name_please: 0.1394
      the_hilton_is_available_for_those_dates: 0.1017
    source: compiled
    evidence:
      - star-989#1
      - star-1418#1
      - star-1483#2
  - rule: IF unknown, after alright_the_old_town_inn_ticks_all THEN say ok_i_ve_successfully_completed_this_hotel
    support: 27
    probability: 0.2962
    alternatives:
      i_m_sorry_but_your_booking_request_failed: 0.2523
      i_m_very_sorry_but_there_is_no: 0.1435
      alright_the_old_town_inn_ticks_all: 0.1182
    source: compiled
    evidence:
      - star-989#7
      - star-2725#6
  - rule: IF unknown, after is_there_anything_else_i_can THEN say thank_you_and_goodbye
    support: 6
    probability: 0.1936
    alternatives:
      ok_i_ve_successfully_completed_this_hotel: 0.1391
      alright_the_old_town_inn_ticks_all: 0.1357
      i_m_very_sorry_but_there_is_no: 0.1317
    source: compiled
    evidence:
      - star-1168#2
  - rule: IF unknown, after what_price_range_are_you_looking THEN say do_you_have_any_preferences_ratingwise
    support: 3
    probability: 0.3792
    alternatives:
      the_hotel_is_called_old_town_inn: 0.1637
      wait: 0.1336
    source: compiled
    evidence:
      - star-1174#1
      - star-2203#2
      - star-3029#1
  - rule: IF unknown, after ok_i_have_found_the_hyatt_hotel_located_2 THEN say would_you_like_to_search_for_any_more
    support: 11
    probability: 0.4049
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.254
    source: compiled
    evidence:
      - star-1471#6
  - rule: IF unknown, after the_hilton_hotel_has_an_average_rating_3 THEN say the_hotel_is_called_old_town_inn
    support: 2
    probability: 0.3349
    alternatives:
      is_there_anything_else_that_i_can: 0.1503
      is_there_anything_else_i_can: 0.1162
    source: compiled
    evidence:
      - star-1802#1
      - star-3189#5
      - star-4031#2
  - rule: IF unknown, after alright_the_hyatt_hotel_ticks_all THEN say ok_i_ve_successfully_completed_this_hotel
    support: 22
    probability: 0.2207
    alternatives:
      alright_the_hyatt_hotel_ticks_all: 0.2
      i_m_very_sorry_but_there_is_no: 0.1712
      i_m_sorry_but_your_booking_request_failed: 0.1352
    source: compiled
    evidence:
      - star-1875#5
      - star-2966#5
      - star-2978#4
  - rule: IF unknown, after unfortunately_there_are_no_hotels_that_match THEN say i_m_very_sorry_but_there_is_no
    support: 18
    probability: 0.4335
    alternatives:
      is_there_anything_else_that_i_can: 0.2045
      thank_you_and_goodbye: 0.1035
    source: compiled
    evidence:
      - star-1940#5
  - rule: IF unknown, after do_you_have_any_preferences_ratingwise THEN say what_price_range_are_you_looking
    support: 2
    probability: 0.4778
    source: compiled
    evidence:
      - star-1969#2
      - star-2203#1
  - rule: IF unknown, after your_request_has_been_submitted_successfully_3 THEN say i_am_sorry_to_inform
    support: 5
    probability: 0.3844
    alternatives:
      is_there_anything_else_that_i_can: 0.2809
      your_request_has_been_submitted_successfully: 0.1123
    source: compiled
    evidence:
      - star-2014#8
  - rule: IF unknown, after the_hyatt_hotel_has_an_average_rating_4 THEN say i_am_sorry_i_don_t_quite_understand
    support: 7
    probability: 0.3622
    alternatives:
      is_there_anything_else_that_i_can: 0.2554
    source: compiled
    evidence:
      - star-2065#5
  - rule: IF unknown, after alright_the_shadyside_inn_ticks_all THEN say ok_i_ve_successfully_completed_this_hotel
    support: 26
    probability: 0.4113
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.1736
      i_m_sorry_but_your_booking_request_failed: 0.1666
      i_m_very_sorry_but_there_is_no: 0.1649
    source: compiled
    evidence:
      - star-2160#6
      - star-4131#4
  - rule: IF unknown, after ok_i_have_found_the_shadyside_inn_located_10 THEN say would_you_like_to_search_for_any_more
    support: 9
    probability: 0.3631
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.2198
      is_there_anything_else_that_i_can: 0.1681
    source: compiled
    evidence:
      - star-2684#7
  - rule: IF unknown, after ok_i_have_found_the_shadyside_inn_located_3 THEN say would_you_like_to_search_for_any_more
    support: 9
    probability: 0.419
    alternatives:
      is_there_anything_else_that_i_can: 0.2026
    source: compiled
    evidence:
      - star-3010#1
  - rule: IF unknown, after ok_i_have_found_the_shadyside_inn_located_8 THEN say i_am_sorry_i_don_t_quite_understand
    support: 6
    probability: 0.2887
    alternatives:
      i_am_sorry_to_inform: 0.2693
      would_you_like_to_search_for_any_more: 0.1282
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1053
    source: compiled
    evidence:
      - star-3491#5
  - rule: IF unknown, after ok_i_have_found_the_hyatt_hotel_located_6 THEN say would_you_like_to_search_for_any_more
    support: 10
    probability: 0.472
    alternatives:
      is_there_anything_else_that_i_can: 0.2717
    source: compiled
    evidence:
      - star-3621#5
  - rule: IF unknown, after any_particular_location_you_would_like_to_stay THEN say the_hotel_is_called_old_town_inn
    support: 2
    probability: 0.4066
    alternatives:
      do_you_have_any_preferences_ratingwise: 0.1632
      ok_i_have_found_the_old_town_inn_2: 0.1494
    source: compiled
    evidence:
      - star-4015#1
      - star-4040#7
  - rule: IF unknown, topic opening THEN say may_i_have_your_name_please
    support: 12
    probability: 0.1548
    alternatives:
      when_are_you_arriving: 0.1394
      what_hotel_would_you_like_to_stay: 0.1074
    source: compiled
    evidence:
      - star-115#4
      - star-373#2
      - star-729#4
  - rule: IF unknown, topic door THEN say at_what_hotel_are_you_currently_staying
    support: 6
    probability: 0.1549
    alternatives:
      i_am_sorry_to_inform: 0.1408
      at_what_time_would: 0.1381
      right_please_let_us_know_your_request_now: 0.1256
    source: compiled
    evidence:
      - star-166#1
      - star-205#3
      - star-262#5
  - rule: IF customer actually_i_just_remembered_my_friend_was_raving, after would_you_like_to_try_a_different_hotel THEN say i_am_sorry_to_inform
    support: 2
    probability: 0.7843
    alternatives:
      i_m_very_sorry_but_there_is_no: 0.1119
    source: compiled
    evidence:
      - star-35#6
  - rule: IF customer actually_i_just_remembered_my_friend_was_raving, after i_m_very_sorry_but_there_is_no_4 THEN say alright_the_shadyside_inn_ticks_all
    support: 10
    probability: 0.2903
    alternatives:
      is_there_anything_else_that_i_can: 0.2801
      i_m_very_sorry_but_there_is_no: 0.1836
    source: compiled
    evidence:
      - star-583#3
  - rule: IF customer actually_i_just_remembered_my_friend_was_raving, after may_i_have_your_name_please THEN say i_m_very_sorry_but_there_is_no_3
    support: 38
    probability: 0.318
    alternatives:
      alright_the_old_town_inn_ticks_all: 0.2662
      may_i_have_your_name_please: 0.1857
    source: compiled
    evidence:
      - star-958#1
      - star-1108#1
  - rule: IF customer actually_i_just_remembered_my_friend_was_raving, after the_old_town_inn_has_an_average_rating THEN say the_shadyside_inn_has_an_average_rating_4
    support: 18
    probability: 0.4928
    alternatives:
      is_there_anything_else_that_i_can: 0.2403
      ok_i_have_found_the_hyatt_hotel_located_2: 0.1145
    source: compiled
    evidence:
      - star-1350#4
  - rule: IF customer actually_i_just_remembered_my_friend_was_raving, after ok_i_have_found_the_hilton_hotel_located_3 THEN say ok_i_have_found_the_hilton_hotel_located_2
    support: 2
    probability: 0.5962
    alternatives:
      ok_i_have_found_the_hyatt_hotel_located: 0.1411
    source: compiled
    evidence:
      - star-1471#4
  - rule: IF customer i_m_trying_to_find_the_rating, after hello_how_can_i_help THEN say i_can_narrow_the_search_down_by_name
    support: 2
    probability: 0.2657
    alternatives:
      what_hotel_would_you_like_to_stay: 0.1728
      may_i_have_your_name_please: 0.1427
      the_old_town_inn_has_an_average_rating: 0.1325
    source: compiled
    evidence:
      - star-692#1
  - rule: IF customer i_m_trying_to_find_the_rating, after ok_i_have_found_the_hyatt_hotel_located_2 THEN say would_you_like_to_search_for_any_more
    support: 4
    probability: 0.7017
    source: compiled
    evidence:
      - star-2999#5
  - rule: IF customer my_name_is_angela_i_will, after when_are_you_arriving THEN say when_will_you_be_leaving_again
    support: 27
    probability: 0.6844
    alternatives:
      do_you_have_any_special_requests_2: 0.1559
    source: compiled
    evidence:
      - star-729#2
      - star-4386#1
  - rule: IF customer my_name_is_angela_i_will, after may_i_have_your_name_please THEN say alright_the_old_town_inn_ticks_all
    support: 44
    probability: 0.3743
    alternatives:
      wait: 0.1435
      do_you_have_any_special_requests_2: 0.1213
    source: compiled
    evidence:
      - star-4145#1
      - star-4528#1
  - rule: IF customer why, after i_m_very_sorry_but_there_is_no_3 THEN say would_you_like_to_try_a_different_hotel
    support: 3
    probability: 0.63
    alternatives:
      alright_the_hilton_hotel_ticks_all: 0.1612
    source: compiled
    evidence:
      - star-787#4
      - star-1167#2
  - rule: IF customer why, after i_m_sorry_but_your_booking_request_failed THEN say i_m_very_sorry_but_there_is_no
    support: 11
    probability: 0.2951
    alternatives:
      what_hotel_would_you_like_to_stay: 0.1974
      alright_the_old_town_inn_ticks_all: 0.1531
      thank_you_and_goodbye: 0.1498
    source: compiled
    evidence:
      - star-1404#6
      - star-1404#9
