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
    interactions: 676
    turns: 2744
    customer_clusters: 189
    agent_clusters: 219
    customer_clustered: 0.9974
    agent_clustered: 0.9909
    topics: 10
    rules: 849
matcher:
  threshold: 0.2
  keyword_weight: 0.5
  prune: 0.2
  word_threshold: 0.25
actions:
  thank_you_goodbye:
    role: customer
    says: Thank you, goodbye.
    size: 289
    examples:
      - Thank you goodbye.
  i_don_t_care:
    role: customer
    says: I don't care.
    size: 94
    examples:
      - I don't care.
  thank_you_good_bye:
    role: customer
    says: Thank you good bye.
    size: 67
    examples:
      - thank you. good bye.
  is_there_anything_else:
    role: customer
    says: Is there anything else?
    size: 57
    examples:
      - Is there anything else?
  thank:
    role: customer
    says: Thank you
    size: 53
    examples:
      - Thank you.
  what_is_the_address_and_phone_number:
    role: customer
    says: What is the address and phone number?
    size: 45
    examples:
      - What is the address and phone number?
  what_is_the_phone_number:
    role: customer
    says: What is the phone number?
    size: 38
    examples:
      - What is the phone number?
  can_i_get_the_address_and_phone_number:
    role: customer
    says: Can I get the address and phone number, please?
    size: 36
    examples:
      - Can I get the address and phone number, please?
      - Can I get the address and phone number?
      - Okay, can I get the address and phone number please?
      - Can I get the phone number, please?
      - Can I get the address and postcode?
      - Can I get the address and postcode, please?
      - Can I get the address, phone number, and postcode?
      - Can I get the address, phone number and postcode, please?
      - Can I get the phone number?
      - Can I get the phone number and postcode, please?
      - Can I get the address and phone number of Charlie Chan, please?
      - Can I get the postcode?
      - Can I get the phone number and price range?
      - Can I get an Italian restaurant? address and phone number please.
      - Can I get the address of one place?
  what_is_the_address:
    role: customer
    says: What is the address?
    size: 36
    examples:
      - What is the address?
  are_there_any_other_restaurants:
    role: customer
    says: Are there any other restaurants?
    size: 30
    examples:
      - Are there any other restaurants?
      - Are there any others?
      - Is there any other restaurant?
      - Are there any other places?
      - Are there any other options?
      - Are there any other restaurants I can choose from?
      - Are there any other restaurants in that price range and part of town?
      - Are there any other expensive french restaurants?
  hello_i_am_looking_for_a_restaurant:
    role: customer
    says: Hello, I am looking for a restaurant that serves African food.
    size: 29
    examples:
      - Hello, I am looking for a restaurant that serves African food.
      - Hello, I am looking for a restaurant that serves vegetarian food.
      - Hello, I am looking for a restaurant that serves Japanese food.
      - Hello, I am looking for a restaurant that serves Mexican food.
      - Hello, I am looking for a restaurant that serves Moroccan food.
      - Hello, I am looking for a restaurant that serves fusion food.
      - Hello, I am looking for a restaurant that serves halal food.
  no_thank_you_goodbye:
    role: customer
    says: No, thank you, goodbye.
    size: 28
    examples:
      - No. Thank you, goodbye.
  i_am_looking_for_a_cheap_restaurant:
    role: customer
    says: I am looking for a cheap restaurant in the north part of town.
    size: 27
    examples:
      - I am looking for a cheap restaurant in the north part of town.
      - I'm looking for a cheap restaurant in the north part of town.
      - I am looking for a cheap restaurant that is in the north part of town.
      - Is there a cheap restaurant in the north part of town?
      - I am looking for a cheap restaurant in the North part of town. I will need their address.
      - I am looking for restaurants in the north part of town
      - I made a mistake. I am looking for a cheap restaurant in the north part of town.
      - I am looking for a cantonese restaurant in the north part of town.
      - I am looking for a cuban restaurant in the north part of town.
      - I am looking for a reasonably priced restaurant in the north part of town.
      - I am looking for Italian food in the north part of town.
      - I am looking for indian food in the north part of town.
      - North Part of Town
  it_doesn_t_matter:
    role: customer
    says: It doesn't matter.
    size: 23
    examples:
      - It doesn't matter.
      - no, it doesn't matter
      - It doesn't matter, just not Gastropub.
      - It doesn't matter. What suggestions do you have?
  thank_you_for_your_help:
    role: customer
    says: Thank you for your help.
    size: 23
    examples:
      - Thank you for your help.
      - OK thank you for your help!
      - Okay, thank you for your help!
      - Thank you for your help. Goodbye!
      - Thank you for your help. Good bye.
      - Wonderful. Thank you for your help.
      - No, that's it. Thank you for your help.
      - No, and thank you for your help. Goodbye.
      - Thank you for your help. That's all I need.
      - Thanks for your help! Goodbye.
      - No, I think that's it. Thank you for your help.
      - I think that's all I need, thank you for your help.
      - Thank you for your help. Have a great evening.
      - No, that takes care of it. Thank you for your help.
  how_about_chinese_food:
    role: customer
    says: How about chinese food?
    size: 23
    examples:
      - How about chinese food?
      - how about chinese?
      - How about Chinese food on the east part of town?
      - How about chinese type of food?
      - chinese food
  i_would_like_a_moderately_priced_restaurant:
    role: customer
    says: I would like a moderately priced restaurant in the north part of town.
    size: 22
    examples:
      - I would like a moderately priced restaurant in the north part of town.
      - a moderately priced restaurant in the north part of town?
      - A moderately priced restaurant in the north part of town, please.
      - I am looking for a moderately priced restaurant in the north part of town.
      - Is there a moderately priced restaurant in the north part of town?
      - I'm looking for a moderately priced restaurant in the north part of town
      - Yes, I am looking for a moderately priced restaurant in the north part of town.
      - Can you recommend me a moderate priced restaurant in the north part of town?
      - Can you recommend me a moderately priced restaurant in the north part of town ?
      - Can you give me the phone number of a moderately priced restaurant in the North part of town?
      - I am looking for a moderately priced restaurant in the north part of town. I would also like the address and phone number.
      - I am looking for a moderately priced restaurant in the north part of town, what do you have available?
  can_you_please_give_me_the_address:
    role: customer
    says: Can you please give me the address and phone number?
    size: 22
    examples:
      - Can you please give me the address and phone number?
      - Can you please give me the address?
      - Great! can you please give me the address and phone number?
      - Thank you, can you please give me the address and phone number?
      - could you please give me the address and phone number ?
      - please give me the address and postcode
      - great, can you please give me its address and phone number?
      - Please give me the address and phone number for Nandos.
      - Can you please give me that phone number?
      - Great! Could you please give me the address and phone number of that restaurant?
  goodbye:
    role: customer
    says: Goodbye.
    size: 21
    examples:
      - Goodbye!
  no_thank_you_that_is_all_i_need:
    role: customer
    says: No, thank you, that is all I need. Goodbye!
    size: 21
    examples:
      - No, thank you, that is all I need. Goodbye!
      - Thank you, that is all I need. Goodbye!
      - No, thank you. That is all I needed.
      - No, thank you. That is all.
      - No thank you. That is all I needed. Bye bye!
      - No, thank you. That's all I need.
      - Thank you that is all.
      - No thank you. That is all the info I needed.
      - no thank you . that's all I need. good bye
  looking_for_a_restaurant_in_the_moderate_price:
    role: customer
    says: looking for a restaurant in the moderate price range
    size: 21
    examples:
      - looking for a restaurant in the moderately priced range
      - looking for a restaurant in the moderate price range
      - In the moderate price range.
      - a restaurant in the moderately priced range, please
      - I am looking for a restaurant in the moderate price range and in the north part of town.
      - I'm looking for a restaurant in the moderate price range in the east part of town
      - I am looking for a restaurant in the moderate price range that serves Indian food.
      - I am looking for a restaurant in the west part of town and is in the moderate price range.
      - I am looking for a restaurant in the moderate price range that serves Lebanese food.
      - Moderate price range
      - I am looking for a restaurant that is in the moderate price range and in the west part of town.
      - Is Bloomsbury restaurant in the moderate price range?
  i_m_looking_for_a_cheap_restaurant:
    role: customer
    says: I'm looking for a cheap restaurant in the south part of town.
    size: 21
    examples:
      - I'm looking for a cheap restaurant in the south part of town.
      - I am looking for a cheap restaurant in the south part of town.
      - A cheap restaurant in the south part of town
      - I would like a cheap restaurant in the south part of town
      - What is a cheap restaurant in the south part of town?
      - I'm looking for a mexican restaurant in the south part of town.
      - The south part of town.
      - I'm looking for a nice expensive restaurant in the south part of town
      - Are there any cheap restaurants in the south part of town?
      - Looking for a restaurant on the South part of town?
      - South part of town.
  i_am_looking_for_a_moderately_priced_restaurant:
    role: customer
    says: I am looking for a moderately priced restaurant in the south part of town.
    size: 21
    examples:
      - I am looking for a moderately priced restaurant in the south part of town.
      - I am looking for a moderately priced restaurant in the south part of town, please.
      - Hello, I am looking for a moderately priced restaurant in the south part of town.
      - Hi, I'm looking for a moderately priced restaurant in the south part of town.
      - I would like a moderately priced restaurant in the south part of town
      - I am looking for a moderate priced restaurant in the south part of town. Could you recommend me three restaurants?
      - I am looking for a danish restaurant in the south part of town.
      - I am looking for the addresses of each of the moderately priced restaurants in the south part of town.
      - A moderately priced restaurant in the south, please.
      - I would like a moderately priced restaurant located in the south part of town.
      - May have the name of a moderately priced restaurant in the south part of town?
  i_am_looking_for_a_german_restaurant:
    role: customer
    says: I am looking for a German restaurant in the west part of town.
    size: 21
    examples:
      - I am looking for a German restaurant in the west part of town.
      - I am looking for a restaurant in the west part of town
      - I am looking for a moderately priced restaurant in the west part of town.
      - Yes. I am looking for a moderately priced restaurant in the west part of town.
      - I am looking for a cheap priced restaurant in the west part of town.
  no_thank:
    role: customer
    says: No, thank you.
    size: 20
    examples:
      - no. thank you
  i_am_looking_for_an_expensive_restaurant:
    role: customer
    says: I am looking for an expensive restaurant in the east part of town.
    size: 20
    examples:
      - I am looking for an expensive restaurant in the east part of town.
      - I'm looking for an expensive restaurant in the east part of town.
      - I am looking for an expensive restaurant that is in the east part of town.
      - I am looking for an expensive restaurant in the east part of town. I would like the name and phone number.
      - I am looking for an international restaurant in the east part of town.
      - I need the address of an expensive restaurant in the east part of town.
      - I am looking for a restaurant that is expensive and is in the east part of town.
  how_about_indian_food:
    role: customer
    says: How about indian food?
    size: 20
    examples:
      - How about Indian food?
      - Yes, how about indian food
      - How about Indian food instead?
      - How about Indian food? Can I have the address and phone number?
      - How about Indian food. Give me their address and phone number.
      - Indian food
      - That's okay! How about Indian food? Could I have the address and phone number of an Indian food restaurant please.
  how_about_asian_oriental_food:
    role: customer
    says: How about asian oriental food?
    size: 20
    examples:
      - How about asian oriental food?
      - how about asian oriental?
      - How about asian oriental type of food?
      - asian oriental
      - How about Asian Oriental food? I would like a phone number and address for any Asian restaurant you find.
      - How abou asian oriental food
  yes_please:
    role: customer
    says: Yes, please.
    size: 20
    examples:
      - Yes please
  no_thank_you_that_s_all_i_need:
    role: customer
    says: No, thank you, that's all I need. Thank you and goodbye!
    size: 19
    examples:
      - No, thank you, that's all I need. Thank you and goodbye!
      - no, that's all I need. thank you and goodbye
      - No, that is all I need. Thank you and goodbye!
      - That's all I need, thank you. Goodbye!
      - That's all I need, Thanks.
      - That is all I needed. Thank you.
      - No, that's all I need, thank you very much.
      - No, thank you, I have everything I need. Thank you and goodbye!
  that_is_all_thank_you_goodbye:
    role: customer
    says: That is all, thank you, goodbye.
    size: 19
    examples:
      - That is all, thank you, goodbye.
      - That is all, thank you.
      - No that is all. Thank you, goodbye.
      - No that is all. Thank you!
      - That's all. Thank you, goodbye!
  i_do_not_care_about_the_price_range:
    role: customer
    says: I do not care about the price range.
    size: 19
    examples:
      - I do not care about the price range.
      - I do not care about the price range or area.
      - I do not care about the price range or location.
      - I do not care about the location.
      - I do not care.
      - I do not care about the type of food.
      - I do not care about the area of town.
      - I do not care about the price range, and would just like one in the west part of town.
      - I do not care about the price range but would like somewhere serving indian food.
  i_am_looking_for_a_cheap_restaurant_2:
    role: customer
    says: I am looking for a cheap restaurant that serves Cuban food.
    size: 19
    examples:
      - I am looking for a cheap restaurant that serves Cuban food.
      - I am looking for a cheap restaurant.
      - I am looking for a cheap restaurant that serves Scandinavian food
      - Looking for a cheap restaurant.
      - I am looking for a cheap restaurant that serves Polish food.
      - Hello, I am looking for a cheap restaurant that serves Malaysian food.
  hello_i_am_looking_for_a_moderately_priced:
    role: customer
    says: Hello, I am looking for a moderately priced restaurant on the east side of town.
    size: 19
    examples:
      - Hello, I am looking for a moderately priced restaurant on the east side of town.
      - Hello, I am looking for a moderately priced restaurant on the east part of town.
      - Hello, I am looking for a moderately priced restaurant on the north side of town.
      - Hello, I am looking for a Hungarian restaurant on the east side of town.
      - Hello, I am looking for an expensive restaurant that is on the east side of town.
      - On the east side of town, please.
      - Looking for a restaurant in the East side of town
      - Hello, I am looking for a thai restaurant on the north side of town.
      - Hello, I am looking for a Malaysian restaurant on the north side of town.
  hello_i_am_looking_for_an_expensive_restaurant:
    role: customer
    says: Hello, I am looking for an expensive restaurant that serves european food.
    size: 18
    examples:
      - Hello, I am looking for an expensive restaurant that serves european food.
      - Hello, I am looking for an expensive restaurant that serves Irish food.
      - Hello, I am looking for an expensive restaurant that serves Lebanese food.
      - Hello, I am looking for an expensive restaurant that serves cantonese food.
      - Hello, I am looking for an expensive restaurant that serves Australian food.
      - I am looking for an expensive restaurant that serves Thai food.
      - Yes, I'm looking for an expensive restaurant serving European Food.
      - I am looking for an expensive restaurant that serves Welsh food.
      - I am looking for an expensive restaurant that serves Indonesian food.
      - I am looking for an expensive restaurant that serves russian food.
      - I'm looking for an expensive restaurant that serves italian food.
  what_is_the_address_phone_number_and_price:
    role: customer
    says: What is the address, phone number, and price range?
    size: 18
    examples:
      - What is the address, phone number, and price range?
      - What is the phone number and price range?
      - What is the address, phone number, and price range of one of them?
      - What is the address and price range?
      - What is the address, phone number, and price range of the grafton hotel restaurant?
      - What is their address, number, and price range?
  i_am_looking_for_a_restaurant_in_any:
    role: customer
    says: I am looking for a restaurant in any area that serves Lebanese food.
    size: 17
    examples:
      - I am looking for a restaurant in any area that serves Lebanese food.
      - Hello, I am looking for a restaurant in any area that serves danish food.
      - I am looking for a restaurant in any area that serves spanish food, what is available?
      - I would like a restaurant in any area that serves scandinavian food
  i_m_looking_for_a_moderately_priced_restaurant:
    role: customer
    says: I'm looking for a moderately priced restaurant in the east part of town.
    size: 17
    examples:
      - I'm looking for a moderately priced restaurant in the east part of town.
      - I am looking for a moderately priced restaurant in the east part of town.
      - A moderately priced restaurant in the east part of town
      - A moderately priced restaurant in the east part of town, please
      - I would like a moderately priced restaurant in the east part of town
      - I am looking for a moderately priced restaurant that is in the east part of town.
      - I'd like a moderately priced restaurant in the east part of town.
      - Yes. I would like a moderately priced restaurant in the east part of town.
      - I need to find a moderately priced restaurant in the east part of town.
  what_is_the_address_phone_number_and_postcode:
    role: customer
    says: What is the address, phone number, and postcode?
    size: 17
    examples:
      - What is the address, phone number, and postcode?
      - What is their address, phone number, and postcode?
  i_would_like_the_phone_number_and_postcode:
    role: customer
    says: I would like the phone number and postcode, please.
    size: 17
    examples:
      - I would like the phone number and postcode, please.
      - Phone number and postcode please
      - I would like a moderately prices restaurant in the East part of town. I would like the phone number and postcode, please.
      - Yes, I would like to have the phone number and postcode please.
      - address, phone number, and postcode, please
      - phone number and postcode
      - Great! Can I have the phone number and postcode please?
  what_is_the_phone_number_and_area:
    role: customer
    says: What is the phone number and area?
    size: 17
    examples:
      - What is the phone number and area?
      - What is the address, phone number, and area?
  can_you_give_me_the_address_and_phone:
    role: customer
    says: Can you give me the address and phone number?
    size: 17
    examples:
      - Can you give me the address and phone number?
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
      - thank you very much!
      - Thank you very much. bye.
      - Thank you very much! Goodbye!
      - Great! Thank you very much.
      - Perfect. Thank you very much!
      - Thank you very much good bye
      - Thank you very much , bye bye
      - Okay, perfect. Thank you very much.
      - That is all, thank you very much. Good bye.
      - No that is all, thank you very much. Good bye.
  is_that_in_the_east_part_of_town:
    role: customer
    says: Is that in the east part of town?
    size: 16
    examples:
      - Is that in the east part of town?
      - East part of town.
      - Yes, in the east part of town.
      - one in the East part of town
      - I need something that's in the east part of town.
  how_about_italian_food:
    role: customer
    says: How about italian food?
    size: 16
    examples:
      - How about Italian food?
      - How about italian?
      - What about Italian food?
      - italian food
      - How about italian type of food?
  what_type_of_food_do_they_serve:
    role: customer
    says: What type of food do they serve?
    size: 16
    examples:
      - What type of food do they serve?
      - Sorry what type of food do they serve?
      - What type of food do they serve and may I have their address?
      - What type of food?
      - What type of food do they serve? And to clarify, this is moderately priced, correct?
  may_i_have_the_address_and_phone_number:
    role: customer
    says: May I have the address and phone number please?
    size: 16
    examples:
      - May I have the address and phone number please?
      - May I have the address and phone number?
      - Yes, may I have the address and phone number please?
      - Perfect, may I have the address and phone number please?
      - May I have the address and phone number of Nandos?
      - That sounds lovely. May I have the address and phone number, please?
      - May I have the address and phone number of the Italian restaurant?
      - That sounds like it will work. May I have the address and phone number, please?
      - May I have the address and phone number of da vinci pizzeria?
  i_m_looking_for_a_restaurant_the_serves:
    role: customer
    says: I'm looking for a restaurant the serves spanish food.
    size: 15
    examples:
      - I'm looking for a restaurant the serves spanish food.
      - I'm looking for a restaurant that serves spanish food
      - I am looking for a restaurant serving Spanish food.
      - I am looking for a restaurant serving spanish food, please.
  how_about_a_restaurant_that_serves_european_food:
    role: customer
    says: How about a restaurant that serves European food?
    size: 15
    examples:
      - How about a restaurant that serves European food?
      - Yes. How about a restaurant that serves European food?
      - How about a restaurant that serves British food?
      - Yes, how about a restaurant that serves modern european food?
  i_need_the_address_and_phone_number:
    role: customer
    says: I need the address and phone number.
    size: 15
    examples:
      - I need the address and phone number.
      - I need the address and phone number, please.
      - I need the address.
      - I need the address and phone number of a restaurant in the south part of town.
      - I need the address and phone number of a restaurant that serves polish.
      - Yes. I need the address please.
      - I need the address, too.
  can_i_have_the_address_and_phone_number:
    role: customer
    says: Can I have the address and phone number please?
    size: 15
    examples:
      - Can I have the address and phone number please?
      - Can I have the address and phone number?
      - Can I have the phone number please?
      - Can I have the address and postcode.
      - can i have the phone and address ?
  yes_i_would_like_the_address_and_phone:
    role: customer
    says: Yes, I would like the address and phone number, please.
    size: 15
    examples:
      - Yes, I would like the address and phone number, please.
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
      - What is their address and phone number?
      - Yes, what is their address and phone number?
      - Excellent. What is their address and phone number?
      - Sounds great, what is their address and phone number?
      - That sounds yummy. What is their address and phone number?
  what_is_their_phone_number:
    role: customer
    says: What is their phone number?
    size: 15
    examples:
      - What is their phone number
      - Okay. What is their phone number?
      - What is their phone number and postcode?
      - Yes, what is their phone number and address?
      - Sound perfect! What is their phone number?
  that_s_it_thank_you_goodbye:
    role: customer
    says: That's it. Thank you, goodbye
    size: 14
    examples:
      - That's it. Thank you, goodbye
      - That's it. Thank you.
  i_am_looking_for_a_restaurant:
    role: customer
    says: I am looking for a restaurant in the north part of town that is in the cheap price range.
    size: 14
    examples:
      - I am looking for a restaurant in the north part of town that is in the cheap price range.
      - I am looking for a restaurant in the south part of town that is in the cheap price range.
      - I am looking for a restaurant in the west part of town that is in the cheap price range.
      - I am looking for a restaurant that is in the south part of town and in the cheap price range.
      - I am looking for a restaurant that is in the cheap price range and in the east part of town.
      - Im looking for a restaurant in the north part of town in the cheap price range
      - I am looking for a restaurant in the cheap price range that serves Italian food.
  i_want_to_find_a_restaurant:
    role: customer
    says: I want to find a restaurant in the centre part of town and serves persian food.
    size: 14
    examples:
      - I want to find a restaurant in the centre part of town and serves persian food.
      - I want to find a restaurant in the centre part of town and serves british food.
      - I want to find a restaurant in the centre part of town and serving Turkish food.
      - I want to find a restaurant in the centre part of town and serves australasian food.
      - I want to find a restaurant in the north part of town and serves international food.
      - I want to find a restaurant in the south part of town and serves scandinavian food.
      - I want to find a restaurant in any part of town and serves malaysian food.
      - I want to find a restaurant in any part of town and serves seafood.
  i_would_like_an_expensive_restaurant:
    role: customer
    says: I would like an expensive restaurant in the south part of town
    size: 14
    examples:
      - I would like an expensive restaurant in the south part of town
      - I would like an expensive restaurant in the south of town.
      - I'd like an expensive restaurant in the south part of town.
      - I would like an expensive restaurant in the east part of town
      - I would like an expensive restaurant in the east part of town, please.
      - i want an expensive restaurant in the south part of town.
  what_is_the_postcode:
    role: customer
    says: What is the postcode?
    size: 14
    examples:
      - What is the postcode?
      - And what is the postcode?
      - What is the postcode please?
      - What is the postcode again?
  what_is_the_price_range:
    role: customer
    says: what is the price range ?
    size: 14
    examples:
      - What is the price range?
      - Yes, what is the price range?
      - What is the price range there?
      - What's the price range?
  i_would_like_a_cheap_restaurant_that_serves:
    role: customer
    says: I would like a cheap restaurant that serves greek food
    size: 14
    examples:
      - I would like a cheap restaurant that serves greek food
      - I would like a cheap restaurant.
      - I would like a cheap restaurant that serves mediterranean food
      - I would like a cheap restaurant that serves vietnamese food
  that_will_be_all_thank:
    role: customer
    says: That will be all, thank you!
    size: 13
    examples:
      - That will be all, thank you!
      - That will be all, thank you. Goodbye.
      - No that will be all. Thank you, goodbye.
      - No, that will be all. Thanks!
      - That will be all. Thank you very much!
      - No, that will be all. Thank you and goodbye!
  i_want_to_find_a_restaurant_that_serves:
    role: customer
    says: I want to find a restaurant that serves european food and I don't care about the price range.
    size: 13
    examples:
      - I want to find a restaurant that serves european food and I don't care about the price range.
      - I want a restaurant serving mediterranean food and I don't care about the price range.
      - I want to find a restaurant serving basque food. I don't care about the price range
      - I don't care about the price range.
      - I want portuguese food and I don't care about the price range. What is the address and phone number?
  any_price_range_will_be_fine:
    role: customer
    says: Any price range will be fine.
    size: 13
    examples:
      - Any price range will be fine.
      - Any price range will do.
      - THAT WILL BE FINE.
      - Any price range would be fine.
      - Any area will be fine.
  i_am_looking_for_a_japanese_restaurant:
    role: customer
    says: I am looking for a Japanese restaurant in the centre of town.
    size: 13
    examples:
      - I am looking for a Japanese restaurant in the centre of town.
      - I'm looking for a japanese restaurant in town.
      - I am looking for a restaurant in the Centre.
      - Hello, I am looking for a Lebanese restaurant in the centre of town.
  i_would_like_a_moderately_priced_restaurant_2:
    role: customer
    says: I would like a moderately priced restaurant in the west part of town
    size: 13
    examples:
      - I would like a moderately priced restaurant in the west part of town
      - I would like to find a moderately priced restaurant in the west part of town.
      - I want a moderate priced restaurant in the west part of town.
      - moderately priced restaurant in the west part of town please
      - Can I have a moderately priced restaurant in the west ?
  yes_please_give_me_their_address_and_phone:
    role: customer
    says: Yes, please give me their address and phone number.
    size: 13
    examples:
      - Yes, please give me their address and phone number.
      - Yes, please give me their address.
      - Can you please give me their address and phone number
      - Yes, please give me their number.
      - Can you give me their address and phone number?
      - vietnamese, please. Give me their address and phone number as well.
      - Could you please give me their address and postcode?
      - A moderately priced restaurant in the west part of town, please. Give me their address and phone number, too.
      - north american, please. Give me their price range and their address and phone number, please.
  is_it_in_the_west_part_of_town:
    role: customer
    says: Is it in the west part of town?
    size: 13
    examples:
      - Is it in the west part of town?
      - west part of town.
      - Yes, in the west part of town please.
      - No, the west part of town
      - malaysian food in the west part of town
  i_would_like_a_restaurant_in_the_centre:
    role: customer
    says: I would like a restaurant in the centre of town that serves thai food
    size: 12
    examples:
      - I would like a restaurant in the centre of town that serves thai food
      - I would like a restaurant in the centre of town that serves caribbean food
      - I am looking for a place in the centre of town that serves Thai food.
      - I would like to find a restaurant in the centre of town that serves irish food
  i_want_to_find_a_cheap_restaurant:
    role: customer
    says: I want to find a cheap restaurant in the north part of town. What is the address and food?
    size: 12
    examples:
      - I want to find a cheap restaurant in the north part of town. What is the address and food?
      - I want to find a cheap restaurant in the north part of town. What is the address and phone number?
      - I want to find a cheap restaurant in the west part of town. What is the address and food?
      - I want to find a cheap restaurant in the north part of town. What is the phone number?
      - I want to find a cheap restaurant in the north part of town.
      - I want to find a cheap restaurant in the east part of town. What is the address and postcode?
      - I want to find a cheap restaurant in the south part of town.
      - I want to find a cheap restaurant in the east part of town.
      - I want a cheap restaurant in the east part of town. What is the address and postcode?
      - I want a cheap restaurant in the west part of town. what is the address and phone number?
  i_would_like_a_restaurant_in_the_north:
    role: customer
    says: I would like a restaurant in the north part of town that serves korean food
    size: 12
    examples:
      - I would like a restaurant in the north part of town that serves korean food
      - I would like a restaurant in the north part of town that serves french food
      - I would like a restaurant in the north part of town that serves australasian food
      - I would like a restaurant in the north part of town that serves canapes food.
      - I would like a restaurant in the east part of town that serves british food
      - I would like a restaurant in the east part of town that serves gastropub food
      - I would like a restaurant in the east part of town that serves indonesian food
  how_about_vietnamese_food:
    role: customer
    says: How about vietnamese food?
    size: 12
    examples:
      - How about vietnamese food?
      - ok, how about Vietnamese food?
      - How about vietnamese food, please?
      - vietnamese food
  what_is_their_address:
    role: customer
    says: What is their address?
    size: 12
    examples:
      - What is their address?
      - What is their address please?
      - What is their address and postcode?
  could_you_tell_me_the_address_and_phone:
    role: customer
    says: Could you tell me the address and phone number please?
    size: 12
    examples:
      - Could you tell me the address and phone number please?
      - Yes, thank you. Could you tell me the address and phone number of that restaurant?
      - Could you tell me the phone number of Graffiti?
      - Yes, please. Could you tell me both the address and phone number?
      - Could you tell me the phone number of Saigon City?
      - Please tell me the address and phone number of the indian restaurant
  i_want_a_restaurant_in_the_north_part:
    role: customer
    says: I want a restaurant in the north part of town and serves austrian food.
    size: 12
    examples:
      - I want a restaurant in the north part of town and serves austrian food.
      - I want a restaurant in the north part of town and serves british food.
      - I want a restaurant in the north part of town.
      - I want a restaurant in the north part of town and serves chinese food. What is the phone number?
  great_thank:
    role: customer
    says: Great, thank you!
    size: 11
    examples:
      - Great, thank you!
      - Nandos sounds great. Thank you.
  i_do_not_have_a_preference:
    role: customer
    says: I do not have a preference.
    size: 11
    examples:
      - I do not have a preference.
  is_there_any_restaurants_that_serve_british_food:
    role: customer
    says: Is there any restaurants that serve british food?
    size: 11
    examples:
      - Is there any restaurants that serve british food?
      - yes please, is there any restaurant serve british food?
      - Is there any restaurants that serve Vietnamese food?
  how_about_mediterranean_food:
    role: customer
    says: How about mediterranean food?
    size: 11
    examples:
      - How about mediterranean food?
      - How about mediterranean?
      - mediterranean food.
  hi_can_you_help_me_find_an_inexpensive:
    role: customer
    says: Hi. Can you help me find an inexpensive restaurant on the West side of town?
    size: 11
    examples:
      - Hi. Can you help me find an inexpensive restaurant on the West side of town?
      - Hi Can you help me find a restauant in the west side of the city?>
  looking_for_a_restaurant_in_the_expensive_price:
    role: customer
    says: looking for a restaurant in the expensive price range
    size: 11
    examples:
      - looking for a restaurant in the expensive price range
      - I am looking for a restaurant in the expensive price range that serves Australasian food.
      - I am looking for a restaurant in the expensive price range that serves Belgian food.
      - I am looking for something in the expensive price range.
      - I am looking for a restaurant that serves Thai food and is in the expensive price range.
      - I am looking for a restaurant that serves Irish food and is in the expensive price range.
      - Hi, I want a French restaurant in the expensive price range.
      - I'm looking for a Swedish restaurant, preferably in the expensive price range.
      - I prefer the expensive price range.
  i_want_to_find_a_cheap_restaurant_serving:
    role: customer
    says: I want to find a cheap restaurant serving hungarian food.
    size: 11
    examples:
      - I want to find a cheap restaurant serving hungarian food.
      - I want to find a cheap restaurant serving swedish food
      - I want to find a cheap restaurant serving italian food. What is the address and phone number?
      - I want to find a cheap restaurant serving international food. What is the address and postcode?
  i_want_to_find_an_expensive_restaurant:
    role: customer
    says: I want to find an expensive restaurant in the east part of town.
    size: 11
    examples:
      - I want to find an expensive restaurant in the east part of town.
      - I would like to find an expensive restaurant in the east part of town.
      - I'd like to find an expensive restaurant in the east part of town.
      - I want to find an expensive restaurant
      - I want to find an expensive restaurant in the east part of town. What is the phone number and type of food?
      - I want to find an expensive restaurant in the south part of town. What is the address?
      - I want to find an expensive restaurant in the south part of town. What is the address and phone number?
      - I would like to find an expensive restaurant in the south part of town.
      - I want to find an expensive restaurant serving christmas food.
  how_about_thai_food:
    role: customer
    says: How about thai food?
    size: 11
    examples:
      - How about Thai food?
      - How about thai?
      - How about thai food instead?
      - How about Thai food in the west part of town?
  how_about_turkish_food:
    role: customer
    says: How about turkish food?
    size: 11
    examples:
      - How about turkish food?
      - Yes, what about Turkish food?
      - Turkish food.
  how_about_portuguese_food:
    role: customer
    says: How about portuguese food?
    size: 11
    examples:
      - How about portuguese food?
      - Yes, how about portuguese food?
      - How about Portuguese food instead?
      - portuguese food
      - alright then. how about portuguese?
  can_i_have_the_phone_number_and_address:
    role: customer
    says: Can I have the phone number and address please?
    size: 11
    examples:
      - Can I have the phone number and address please?
      - could i have the phone number and address please?
      - phone number and address, please.
      - Okay. May I have the phone number and address please?
      - Yes, phone number and address please.
  what_is_the_address_and_phone_number_2:
    role: customer
    says: What is the address and phone number of one of them?
    size: 11
    examples:
      - What is the address and phone number of one of them?
      - What is the phone number of one of them?
      - What are the address and phone number of one of them ?
      - What is the address of one of them?
      - What is the phone number and address of one of them?
      - What is the phone number and food of one of them?
  what_is_their_phone_number_and_post_code:
    role: customer
    says: What is their phone number and post code?
    size: 11
    examples:
      - What is their phone number and post code?
      - What is the address, phone number, and post code?
      - What is the phone number and post code of Pipasha restaurant?
      - Okay, may I have the address, phone number and post code please?
      - What is the address of Backstreet bistro? Phone number and post code?
  no_thank_you_good_bye:
    role: customer
    says: No, thank you. Good bye.
    size: 10
    examples:
      - No, thank you. That is good. Good bye.
  good_bye:
    role: customer
    says: Good bye
    size: 10
    examples:
      - Good bye
      - Thanks, good bye
  i_dont_care:
    role: customer
    says: i dont care.
    size: 10
    examples:
      - I dont care.
      - No, i dont care about the cuisine.
  i_would_like_an_expensive_restaurant_that_serves:
    role: customer
    says: i would like an expensive restaurant that serves irish food
    size: 10
    examples:
      - i would like an expensive restaurant that serves irish food
      - I would like a restaurant that serves irish food
      - I would like an expensive restaurant that serves turkish food
      - I would like an expensive restaurant that serves vegetarian food
      - I would like an expensive restaurant that serves afghan food
  hello_i_am_looking_for_a_cheap_restaurant:
    role: customer
    says: Hello, I am looking for a cheap restaurant on the south side of town.
    size: 10
    examples:
      - Hello, I am looking for a cheap restaurant on the south side of town.
      - Hello, I am looking for a moderately priced restaurant on the south side of town.
      - Hello, I am looking for an expensive restaurant on the south side of town.
      - Hello, I am looking for a restaurant on the south side of town that serves international food.
      - Hello, I am looking for a restaurant on the south side of town that serves christmas food.
      - Hello, I am looking for a restaurant on the south side of town that serves unusual food.
      - Hi, I'm looking for a moderately priced restaurant on the south side of town.
      - restaurant on the south side please
  i_am_looking_for_an_expensive_restaurant_2:
    role: customer
    says: I am looking for an expensive restaurant in the south part of town.
    size: 10
    examples:
      - I am looking for an expensive restaurant in the south part of town.
      - I'm looking for an expensive restaurant in the south part of town
      - Hi, I'm looking for an expensive restaurant in the south part of town.
      - I'm looking for an expensive restaurant in the south.
      - I am looking for an expensive restaurant.
      - looking for an expensive restaurant
      - Hello, I'm looking for an expensive restaurant located in the south part of town.
      - I am looking for an expensive restaurant in the south part of town. I also need the address and type of food they serve.
  i_would_like_a_moderately_priced_restaurant_3:
    role: customer
    says: I would like a moderately priced restaurant that serves creative food.
    size: 10
    examples:
      - I would like a moderately priced restaurant that serves creative food.
      - I would like a moderately priced restaurant that serves lebanese food
      - I would like a moderately priced restaurant that serves mexican food
      - I would like a moderately priced restaurant that serves english food
  how_about_korean_food:
    role: customer
    says: How about korean food?
    size: 10
    examples:
      - How about korean food?
      - How about Korean food in the Centre of town?
      - How about Korean food in the expensive price range?
  how_about_british_food:
    role: customer
    says: How about british food?
    size: 10
    examples:
      - How about british food?
      - How about british?
      - What about British food?
  i_need_a_restaurant_that_serves_turkish_food:
    role: customer
    says: I need a restaurant that serves Turkish food.
    size: 10
    examples:
      - I need a restaurant that serves Turkish food.
      - I need a restaurant
      - I need a restaurant that serves european food please
  what_is_the_phone_number_and_postcode:
    role: customer
    says: What is the phone number and postcode?
    size: 10
    examples:
      - What is the phone number and postcode?
      - What is the phone number and postcode of Curry Prince?
      - Okay what is the phone number and postcode of that mediterranean place?
  i_have_no_preference:
    role: customer
    says: I have no preference.
    size: 10
    examples:
      - I have no preference.
      - No preference
      - I have no preference. Can I get the phone number and address of one?
      - I have no preference. can i please have the address and phone number of one of them ?
  bye:
    role: customer
    says: Bye.
    size: 9
    examples:
      - Bye.
      - Bye bye.
      - thanks, bye bye
  i_don_t_care_either_one_is_fine:
    role: customer
    says: I don't care. Either one is fine.
    size: 9
    examples:
      - I don't care. Either one is fine.
      - Either one is fine.
      - I don't have a preference. Either one is fine.
  i_am_looking_for_a_restaurant_2:
    role: customer
    says: I am looking for a restaurant in the south part of town that serves Jamaican food.
    size: 9
    examples:
      - I am looking for a restaurant in the south part of town that serves Jamaican food.
      - I would like a restaurant in the south part of town that serves jamaican food
      - I am looking for a restaurant in the south part of town that serves Portuguese food.
      - I would like a restaurant in the south part of town that serves italian food
  i_am_looking_for_a_cheap_restaurant_3:
    role: customer
    says: I am looking for a cheap restaurant in the east part of town.
    size: 9
    examples:
      - I am looking for a cheap restaurant in the east part of town.
      - I'm looking for a cheap restaurant in the east part of town.
      - Hello. I'm looking for a cheap restaurant in the east part of town.
      - I'd like a cheap restaurant in the east part of town.
      - Please find a cheap restaurant in the east part of town.
      - I would like to find a cheap restaurant in the east part of town.
      - What is the phone number and postcode of a cheap restaurant in the east part of town?
  i_want_a_moderately_priced_restaurant:
    role: customer
    says: I want a moderately priced restaurant.
    size: 9
    examples:
      - I want a moderately priced restaurant.
      - I want a moderately priced restaurant please.
      - Hi, I want a moderately priced restaurant.
      - Moderately priced restaurant.
      - Hi, I want a moderately priced restaurant located in the south part of town.
      - is there a moderate priced restaurant?
  i_d_like_to_find_a_moderately_priced:
    role: customer
    says: I'd like to find a moderately priced chinese restaurant.
    size: 9
    examples:
      - I'd like to find a moderately priced chinese restaurant.
      - I am looking for a moderately priced chinese restaurant.
      - How about a moderately priced chinese restaurant?
      - I would like the phone number for a moderately priced chinese restaurant.
  can_you_find_me_a_restaurant:
    role: customer
    says: Can you find me a restaurant in the north part of the city?
    size: 9
    examples:
      - Can you find me a restaurant in the north part of the city?
  can_i_have_a_thai_restaurant_instead:
    role: customer
    says: Can i have a thai restaurant instead ?
    size: 9
    examples:
      - Can i have a thai restaurant instead ?
      - can i have a thai food instead?
  is_there_a_chinese_restaurant_in_the_south:
    role: customer
    says: Is there a chinese restaurant in the south part of town?
    size: 9
    examples:
      - Is there a chinese restaurant in the south part of town?
  address_and_phone_number_please:
    role: customer
    says: address and phone number please
    size: 9
    examples:
      - address and phone number, please
      - address and phone number
      - Yes, the address and phone number please.
      - I'd like their address and phone number please.
      - Cheap restaurant in the north. address and phone number, please.
  can_i_have_the_address_please:
    role: customer
    says: Can I have the address please?
    size: 9
    examples:
      - Can I have the address please?
      - Thank you. Can I have the address please?
  do_you_have_a_phone_number:
    role: customer
    says: Do you have a phone number for them?
    size: 9
    examples:
      - Do you have a phone number for them?
  thanks_so_much:
    role: customer
    says: Thanks so much!
    size: 8
    examples:
      - Thanks so much!
      - Thanks so much. Bye bye.
      - Thank you so much.
  no_that_is_it_thank:
    role: customer
    says: No, that is it. Thank you.
    size: 8
    examples:
      - No, that is it. Thank you.
      - That is it. Thank you.
      - No, This is it. Thank you
  thank_you_that_is_all_i_needed:
    role: customer
    says: Thank you. That is all I needed to know. Good bye.
    size: 8
    examples:
      - Thank you. That is all I needed to know. Good bye.
      - Thank you! That is all I needed to know. Good night.
      - Thank you. That is all I needed to know. Bye bye!
      - No, thank you. That is all I wanted to know. Good bye.
      - Thank you, that is all I needed to know. Have a good night.
      - Yes, that is all I needed to know. Thank you.
      - No thank you, that is all I needed to know. Have a good day.
  i_d_like_to_find_an_expensive_restaurant:
    role: customer
    says: I'd like to find an expensive restaurant that serves venetian food.
    size: 8
    examples:
      - I'd like to find an expensive restaurant that serves venetian food.
  i_would_like_a_restaurant_that_serves_portuguese:
    role: customer
    says: I would like a restaurant that serves portuguese food
    size: 8
    examples:
      - I would like a restaurant that serves portuguese food
      - I would like a cheap restaurant that serves portuguese food
      - Yes, I'd like a restaurant that serves portuguese food.
      - I would like a restaurant that serves swiss food
  i_want_a_restaurant_that_is_moderately_priced:
    role: customer
    says: I want a restaurant that is moderately priced.
    size: 8
    examples:
      - I want a restaurant that is moderately priced.
      - I want a restaurant that is moderately priced and located in the south.
      - I am looking for a restaurant that is moderately priced and in the north part of town.
  i_would_like_a_restaurant_in_the_west:
    role: customer
    says: I would like a restaurant in the west part of town.
    size: 8
    examples:
      - I would like a restaurant in the west part of town
      - I would like a cheap restaurant in the west part of town
      - I would like a restaurant in the west part of town that serves international food
      - I would like a European restaurant in the west part of town, please.
  that_sounds_good_thank:
    role: customer
    says: That sounds good. Thank you.
    size: 8
    examples:
      - That sounds good. Thank you.
      - That sounds good. Thank you for your help.
      - Okay, that sounds good. Thank you for your help.
      - Thank you. That sounds good.
  that_sounds_good_what_is_their_phone_number:
    role: customer
    says: That sounds good. What is their phone number?
    size: 8
    examples:
      - That sounds good. What is their phone number?
      - That sounds good. What is their phone number and postcode?
      - That sounds good. What is the address and phone number?
      - Sounds good. What is the phone number?
      - Sounds good. What is the postcode and phone number?
  yes_i_d_like_the_address_and_phone:
    role: customer
    says: Yes, I'd like the address and phone number please.
    size: 8
    examples:
      - Yes, I'd like the address and phone number please.
      - Yes, I'd like the address, phone number and postcode please.
  could_you_give_me_the_phone_number:
    role: customer
    says: could you give me the phone number and postcode ?
    size: 8
    examples:
      - could you give me the phone number and postcode ?
      - Could you give me just the phone number and postcode please?
      - Yes could you give me the phone number for The Nirala?
      - Could you give me the phone number and address of the Nandos in City Center?
      - Could you give me the address and phone number of the one in the north?
  of_course:
    role: customer
    says: Of course!
    size: 8
    examples:
      - Of course!
  thank_you_for_the_information_goodbye:
    role: customer
    says: Thank you for the information. Goodbye.
    size: 7
    examples:
      - Thank you for the information. Goodbye.
      - No, thank you for the information. Goodbye.
      - Okay, thank you for the information.
      - Perfect. Thanks for the information. Goodbye.
      - Thank you for the information. Bye now
      - That's all I'm looking for. Thank you for the information.
  which_part_of_town:
    role: customer
    says: Which part of town it is in ?
    size: 7
    examples:
      - Which part of town it is in ?
  hi_i_m_trying_to_find_a_restaurant:
    role: customer
    says: Hi. I'm trying to find a restaurant that serves Welsh food. Can you help me?
    size: 7
    examples:
      - Hi. I'm trying to find a restaurant that serves Welsh food. Can you help me?
      - Hi. I'm trying to find a restaurant that serves Danish food.
      - Hello. I'm trying to find an inexpensive restaurant that serves Moroccan food. Can you help me?
  i_am_looking_for_a_restaurant_3:
    role: customer
    says: I am looking for a restaurant in the west side of town.
    size: 7
    examples:
      - I am looking for a restaurant in the west side of town.
      - West side of town.
      - Hello, I am looking for a restaurant on the west side of town that serves kosher food.
      - Hello, I am looking for a Scottish restaurant on the west side of town.
  i_want_to_find_a_moderately_priced_restaurant:
    role: customer
    says: I want to find a moderately priced restaurant in the north part of town. What is the phone number?
    size: 7
    examples:
      - I want to find a moderately priced restaurant in the north part of town. What is the phone number?
      - I want to find a moderately priced restaurant in the south part of town. What is the phone number and address?
      - I want to find a moderately priced restaurant in the west part of town. What is the address?
      - I want a moderately priced restaurant in the north part of town. What is the address?
      - I want to find a moderately priced restaurant in the south part of town.
      - I want a moderately priced restaurant in the east part of town. What is the phone number?
  i_am_looking_for_an_expensive_french_restaurant:
    role: customer
    says: I am looking for an expensive French restaurant in town.
    size: 7
    examples:
      - I am looking for an expensive French restaurant in town.
      - I am looking for an expensive French restaurant.
      - Is there an expensive French restaurant in town?
  how_about_european_food_instead:
    role: customer
    says: How about European food instead?
    size: 7
    examples:
      - How about European food instead?
      - Yes, how about european food instead.
      - How about European food?
      - How about European food in any price range?
  how_about_modern_european_food:
    role: customer
    says: How about modern european food?
    size: 7
    examples:
      - How about modern european food?
      - Yes, how about modern European food?
  what_is_the_food_type_of_that_restaurant:
    role: customer
    says: what is the food type of that restaurant ?
    size: 7
    examples:
      - what is the food type of that restaurant ?
      - sorry what is the food type of that restaurant ?
  may_i_have_the_address_for_anatolia:
    role: customer
    says: May I have the address for Anatolia?
    size: 7
    examples:
      - May I have the address for Anatolia?
      - May I have the address of Anatolia?
      - address for anatolia please
      - could i have the address for the anatolia?
  may_i_have_the_phone_number:
    role: customer
    says: May I have the phone number?
    size: 7
    examples:
      - May I have the phone number?
      - May I have the phone number, please?
      - May I have the phone number and postcode?
      - May I have the phone number and address for the south location?
  may_i_have_their_address_and_phone_number:
    role: customer
    says: May I have their address and phone number please?
    size: 7
    examples:
      - May I have their address and phone number please?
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
      - Phone number, please.
      - Their phone number please.
      - Yes. phone number please
      - Phone number?
  could_i_have_the_address_and_phone_number:
    role: customer
    says: could I have the address and phone number please?
    size: 7
    examples:
      - could i have the address and phone number please?
      - could i have the phone number please?
      - Could I have the address and phone number for the British restaurant?
  yes_i_would_like_their_address_and_phone:
    role: customer
    says: Yes, I would like their address and phone number.
    size: 7
    examples:
      - yes I would like their address and phone number
      - Yes. I would like their address and phone number, please.
      - Yes, I would like their address.
      - Yes, I would like their address please.
  i_would_like_to_know_one:
    role: customer
    says: I would like to know one of the address and phone number.
    size: 7
    examples:
      - I would like to know one of the address and phone number.
      - I would like to know the phone number please
  and_also_postcode_please:
    role: customer
    says: and also postcode please?
    size: 7
    examples:
      - and also postcode please?
  nope_that_ll_do_it_thank:
    role: customer
    says: Nope, that'll do it, thank you for your help.
    size: 6
    examples:
      - Nope, that'll do it, thank you for your help.
      - Nope, that'll do it. Thank you very much!
  thank_you_bye_bye:
    role: customer
    says: Thank you bye bye
    size: 6
    examples:
      - Thank you bye bye
      - No thank you. Bye bye!
      - Thank you. Bye.
      - No, that is all I needed. Thank you. Bye bye.
      - Nope, that was all I needed. Thank you. Bye bye.
  ok_thank_you_and_good_bye:
    role: customer
    says: Ok thank you and good bye
    size: 6
    examples:
      - Ok thank you and good bye
      - Thank you and good bye.
      - no, thank you and good bye
      - That's all I need.. Thank you and good bye.
      - No that would be all. Thank you and good bye.
  thank_you_and_goodbye:
    role: customer
    says: Thank you and goodbye!
    size: 6
    examples:
      - Thank you and goodbye.
      - No, thank you, that does it. Thank you and goodbye!
      - No, that does it. Thank you and goodbye!
  you_too:
    role: customer
    says: You too!
    size: 6
    examples:
      - You too!
      - Thanks! You too!
  no_any_price_range_is_fine:
    role: customer
    says: No, any price range is fine.
    size: 6
    examples:
      - No, any price range is fine.
      - Any price range is fine.
      - No, any price range is fine. Can you recommend one of the restaurants?
      - No, any price range is fine. I would just like to know the address and price range of one of the restaurants.
  i_would_like_a_restaurant_that_serves_brazilian:
    role: customer
    says: I would like a restaurant that serves brazilian food
    size: 6
    examples:
      - I would like a restaurant that serves brazilian food
      - I would like a moderately priced restaurant that serves brazilian food
      - I am looking for a restaurant in the north part of town that serves brazilian food.
      - Hello, I am looking for a restaurant in the centre of town that serves Brazilian food.
  i_m_looking_for_a_moderately_priced_restaurant_2:
    role: customer
    says: I'm looking for a moderately priced restaurant.
    size: 6
    examples:
      - I'm looking for a moderately priced restaurant.
      - Hi. I'm looking for a moderately priced restaurant.
      - I am looking for a moderately priced restaurant.
      - I'm looking for a moderately priced restaurant serving cuban food.
      - I'm looking for a moderately priced Japanese restaurant.
      - I'm looking for a moderately priced polish food restaurant.
  is_there_another_one:
    role: customer
    says: is there another one as well?
    size: 6
    examples:
      - is there another one as well?
  what_kind_of_food_do_they_serve:
    role: customer
    says: What kind of food do they serve?
    size: 6
    examples:
      - What kind of food do they serve?
      - Yes. What kind of food do they serve?
      - I do not care what kind of food.
  can_i_please_have_their_address_and_phone:
    role: customer
    says: Can I please have their address and phone number?
    size: 6
    examples:
      - Can I please have their address and phone number?
      - Great, can I please have their address and postcode?
      - Can i please have the phone number and address ?
      - Great! Can I have their address and phone number?
  yes_and_the_address_and_postcode_please:
    role: customer
    says: yes, and the address and postcode please.
    size: 6
    examples:
      - yes, and the address and postcode please.
      - address and postcode please
      - What are the address and postcode, please?
  can_you_tell_me_what_type_of_food:
    role: customer
    says: Can you tell me what type of food they serve?
    size: 6
    examples:
      - Can you tell me what type of food they serve?
      - can you tell me what type of food they serve and give me the phone number?
      - Can you tell me what kind of food they serve?
  thanks_goodbye:
    role: customer
    says: Thanks, goodbye.
    size: 5
    examples:
      - Thanks, goodbye.
      - No thanks. Goodbye.
  ok_thank:
    role: customer
    says: Ok, thank you
    size: 5
    examples:
      - OK, Thank you
      - Ok. Thanks.
  thanks_again:
    role: customer
    says: Thanks again!
    size: 5
    examples:
      - Thanks again!
      - Thanks again. Goodbye!
  thank_you_for_all_your_help:
    role: customer
    says: Thank you for all your help, and have a nice evening.
    size: 5
    examples:
      - Thank you for all your help, and have a nice evening.
  okay_i_think_that_does_it_thanks:
    role: customer
    says: Okay, I think that does it. Thanks for that.
    size: 5
    examples:
      - Okay, I think that does it. Thanks for that.
      - No, I think that does it. Thank you for the info.
  i_do_not_have_a_preference_please_make:
    role: customer
    says: I do not have a preference, please make a suggestion.
    size: 5
    examples:
      - I do not have a preference, please make a suggestion.
      - I don't have a preference, please make a suggestion.
      - I have no preference, please make a suggestion.
      - I do not have a preference of area as long as it's cheap. Please make a suggestion.
  any_type_of_food_will_be_fine:
    role: customer
    says: any type of food will be fine as long as it's moderately priced and in the north part of town.
    size: 5
    examples:
      - any type of food will be fine as long as it's moderately priced and in the north part of town.
      - any type of food will be fine as long as it is moderately priced and in the west part of town.
      - Any kind of food will be fine as long as it is moderately priced and in the north part of town.
      - I don't have a preference as long as it's moderately priced and in the west part of town.
  can_you_find_me_a_corsica_restaurant:
    role: customer
    says: Can you find me a corsica restaurant?
    size: 5
    examples:
      - Can you find me a corsica restaurant?
      - Please find me a corsica restaurant.
  how_about_french_food:
    role: customer
    says: How about french food?
    size: 5
    examples:
      - How about french food?
      - How about french?
      - How about French type food?
      - French food.
  what_is_the_food_type_they_serve:
    role: customer
    says: What is the food type they serve ?
    size: 5
    examples:
      - What is the food type they serve ?
      - what is the food type they are good at ?
  what_is_the_address_phone_number_and_type:
    role: customer
    says: What is the address, phone number, and type of food?
    size: 5
    examples:
      - What is the address, phone number, and type of food?
      - What is the address, phone number, and type of food of one of them?
      - I want to know their address, phone number, and type of food, please
      - Can I have the address, phone number, and type of food served by Restaurant Alimentum?
  yes_please_and_the_address:
    role: customer
    says: Yes please. And the address as well.
    size: 5
    examples:
      - YES PLEASE AND THE ADDRESS AS WELL.
      - Yes, please, and the address and postcode also.
  address_please:
    role: customer
    says: Address, please.
    size: 5
    examples:
      - Address, please.
      - Just their address, please.
  can_i_have_the_address_and_telephone_number:
    role: customer
    says: Can I have the address and telephone number?
    size: 5
    examples:
      - Can I have the address and telephone number?
  yes_i_will_need_their_address_and_phone:
    role: customer
    says: Yes, I will need their address and phone number.
    size: 5
    examples:
      - Yes, I will need their address and phone number.
      - Yes, also I will need their address.
      - I need their address and phone number please
  that_sounds_great_may_i_have_their_address:
    role: customer
    says: That sounds great! May I have their address and postcode, please?
    size: 5
    examples:
      - That sounds great! May I have their address and postcode, please?
      - That sounds great. May I have their address please?
      - That sounds great! May I have their phone number please?
      - That sounds good. may I have their address and postcode, please?
  could_i_have_their_phone_number_and_address:
    role: customer
    says: Could I have their phone number and address?
    size: 5
    examples:
      - Could I have their phone number and address?
      - Yes, could I have their phone number?
      - Can I have their phone number?
      - I'd like to have their phone number and address.
  yes_i_would_like_their_phone_number:
    role: customer
    says: Yes, I would like their phone number and postcode, please.
    size: 5
    examples:
      - Yes, I would like their phone number and postcode, please.
      - Yes, I would like their address, phone number and postcode, please.
      - I would like their phone number, please.
      - I would like their phone number and address, please.
  what_ids_the_address_and_phone_number:
    role: customer
    says: What ids the address and phone number?
    size: 5
    examples:
      - What ids the address and phone number?
  thank_you_goodbye_2:
    role: agent
    says: Thank you, goodbye.
    size: 81
  goodbye_2:
    role: agent
    says: Goodbye.
    size: 77
  you_re_welcome_goodbye:
    role: agent
    says: You're welcome. Goodbye.
    size: 47
    examples:
      - You're welcome, goodbye.
  the_phone_number_is_01223_244955:
    role: agent
    says: The phone number is 01223 244955. Is there anything else I can help you with?
    size: 41
    examples:
      - The phone number is 01223 244955. Is there anything else I can help you with?
      - the phone number is 01223 244955, Is there anything I can help you with?
      - Is there anything else I can help you with?
      - Certainly. The address for Rajmahal is 7 Barnwell Road Fen Ditton and their phone number is 01223 244955. Is there anything else I can help you with today?
      - Is there anything else I can help you with today?
      - Their phone number is 01223 277977. Is there anything else I can help you with?
  thank_2:
    role: agent
    says: Thank you.
    size: 37
  thank_you_good_bye_2:
    role: agent
    says: thank you good bye
    size: 36
  you_re_welcome_good_bye:
    role: agent
    says: You're welcome. Good bye.
    size: 35
    examples:
      - You're welcome. good bye!
  you_re_welcome:
    role: agent
    says: You're welcome.
    size: 31
    examples:
      - You're welcome.
      - You're welcome. Bye.
  thank_you_for_using_our_system_good_bye:
    role: agent
    says: Thank you for using our system. Good bye
    size: 30
    examples:
      - Thank you for using our system. Good bye
  meghna_is_an_indian_restaurant_in_the_west:
    role: agent
    says: Meghna is an indian restaurant in the west part of town and in the moderate price range.
    size: 30
    examples:
      - Meghna is an indian restaurant in the west part of town and in the moderate price range.
      - Meghna is an Indian restaurant in the west part of town and is in the moderate price range.
      - Meghna, is in the west part of town and in the moderate price range.
      - Meghna is an Italian restaurant in the west part of town, and is in the moderate price range.
      - Meghna is an Indian restaurant, it is in the moderate price range, and it is in the west part of town. Would you like the phone number?
      - Meghna is an Indian restaurant, it is in the moderate price range, and it is in the west part of town. The address is 205 Victoria Road Chesterton.
      - Meghna is a nice indian restaurant in the west part of town.
      - Meghna is located in the west part of town.
  have_a_nice_day:
    role: agent
    says: Have a nice day.
    size: 29
    examples:
      - Have a nice day
      - Have a nice day. Goodbye.
      - Thanks, have a nice day.
      - Goodbye, have a nice day.
  thank_you_for_using_the_cambridge_restaurant:
    role: agent
    says: Thank you for using the Cambridge restaurant system. Goodbye.
    size: 29
    examples:
      - Thank you for using the Cambridge restaurant system, goodbye.
  enjoy_your_meal:
    role: agent
    says: enjoy your meal!
    size: 28
    examples:
      - enjoy your meal!
      - enjoy your meal, goodbye.
      - No, enjoy your meal!
      - Thank YOU. Enjoy your meal.
      - Goodbye, and enjoy your meal!
  do_you_have_a_preference_on_the_price:
    role: agent
    says: Do you have a preference on the price?
    size: 26
    examples:
      - Do you have a preference on the price?
      - Do you have a preference on area?
      - Do you have a preference on the type of food?
      - Do you have a preference on type of food?
      - There are 8 listings meeting your criteria. Do you have a preference on the price range?
  good_bye_2:
    role: agent
    says: Good bye.
    size: 25
  you_re_welcome_thank_you_for_calling_goodbye:
    role: agent
    says: You're welcome. Thank you for calling. Goodbye.
    size: 23
    examples:
      - You're welcome, thank you for calling. Goodbye.
      - Thank you for calling. Goodbye.
      - You're welcome and thank you for calling. Goodbye.
      - You're welcome. Thank you for calling us today.
      - your welcome. thank you for calling
      - You're welcome. Thank you for calling us today. Goodbye.
      - You're wecome. Thank you for calling. Goodbye.
      - You're welcome. Thanks for your call! Goodbye.
      - You're welcome and thank you for calling us. Goodbye.
  there_are_several_restaurants_in_the_east_part:
    role: agent
    says: There are several restaurants in the east part of town. Do you have a preference for the type of food or price range?
    size: 23
    examples:
      - There are several restaurants in the east part of town. Do you have a preference for the type of food or price range?
      - There are several good restaurants in the south part of town. Do you have a preference for the type of food or price range?
      - There are several restaurants in the moderate price range. Do you have a preference for the type of food or part of town?
      - There are several restaurants in the north part of town. Do you have a preference of price range or type of food?
  there_are_no_restaurants_matching_your_request:
    role: agent
    says: There are no restaurants matching your request. Would you like a different restaurant?
    size: 22
    examples:
      - There are no restaurants matching your request. Would you like a different restaurant?
      - There are no restaurants matching your request. Would you like a different one?
      - There is not a restaurant matching your request. Would you like a different restaurant?
      - There are no restaurants matching your requests. Would you care for a different restaurant?
      - There are no restaurants matching your request.
      - There are no restaurants matching your requests. Would you like another restaurant?
      - There are no restaurants matching your request. Would you like to find another restaurant?
  the_grafton_hotel_restaurant_serves_british_food:
    role: agent
    says: The grafton hotel restaurant serves british food, is in the east part of town and is in the expensive price range. Would you like their location?
    size: 22
    examples:
      - The grafton hotel restaurant serves british food, is in the east part of town and is in the expensive price range. Would you like their location?
      - The grafton hotel restaurant serves british food in the east part of town and is in the expensive price range.
      - grafton hotel restaurant serves british food, is in the east part of town and in the expensive price range. Their phone number is 01223 241387
      - the grafton hotel restaurant is in the east part of town and in the expensive price range. would you like their information?
      - grafton hotel restaurant serves british food in the expensive price range and in the east part of town. and the phone number is 01223 241387
      - Grafton Hotel Restaurant serves British food, it is on the east side of town, and it is in the expensive price range. Would you like the phone number?
      - Grafton hotel restaurant is an expensive restaurant in the east part of town serving british food. Would you like their location?
      - Grafton Hotel restaurant is in the expensive price range and located in the east part of town.
      - The Grafton Hotel Restaurant is an expensive restaurant in the east part of town that serves British food.
      - grafton hotel restaurant serves british food in the east area.
      - Grafton Hotel Restaurant serves British food in the east part of town. Is there anything else I can help you with?
      - grafton hotel restaurant is a nice restaurant that serves british food and is in the east part of town
  i_m_sorry_there_are_no_restaurants_matching:
    role: agent
    says: I'm sorry, there are no restaurants matching your request. Would you like to try something else?
    size: 21
    examples:
      - I'm sorry, there are no restaurants matching your request. Would you like to try something else?
      - I'm sorry, there is not restaurants matching your request. Would you like to try something else?
      - I'm sorry, there are no restaurants serving catalan food in your price range. Would you like to try something else?
      - I'm sorry, there are no Tuscan restaurants in the expensive price range. Would you like to try something else?
      - I'm sorry, there are no restaurants listed serving catalan food in the north part of town. Would you like to try something else?
      - I'm sorry, there are no international restaurants listed in that area. Would you like to try something else?
      - I'm sorry, there are no fusion restaurants listed in the cheap price range. Would you like to try something else?
      - I'm sorry, there are no Hungarian restaurants listed in the centre part of town. Would you like to try something else?
      - I'm sorry, there are no traditional restaurants listed in the centre part of town. Would you like to try something else?
  thank_you_and_good_bye:
    role: agent
    says: Thank you and good bye
    size: 20
    examples:
      - Thank you and good bye to you as well.
      - thank you and good dbye
  they_serve_italian_food:
    role: agent
    says: They serve italian food.
    size: 20
    examples:
      - They serve italian food.
      - They serve italian food. Can I help you with anything else?
  da_vinci_pizzeria_serves_italian_food:
    role: agent
    says: Da vinci pizzeria serves Italian food in the cheap price range and is in the North part of town.
    size: 20
    examples:
      - Da vinci pizzeria serves Italian food in the cheap price range and is in the North part of town.
      - Da vinci pizzeria serves Italian food in the cheap price range and it is in the North part of town.
      - Da vinci pizzeria serves italian food, is in the north part of town and is in the cheap price range.
      - da vinci pizzeria serves italian food in the cheap price range and in the centre of town, is there anything else i can help you with?
      - Da vinci pizzeria serves is in the north part of town and in the cheap price range. Would you like their location?
      - Da vinci pizzeria is located in the north part of town and in the cheap price range.
      - Da Vinci pizzeria is in the north part of town and in the cheap price range. Would you like their location?
      - da vinci pizzeria is in the north part of town and in the cheap price range. Their phone number is 01223 351707
      - Da Vinci Pizzeria is a restaurant serving Italian food in the north part of town. Would you like any additional information?
  bangkok_city_serves_thai_food_in_the_centre:
    role: agent
    says: bangkok city serves thai food in the centre of town.
    size: 20
    examples:
      - bangkok city serves thai food in the centre of town.
      - Bangkok city serves Thai food in the centre of town. Would you like their phone number or address?
      - Bangkok city serves Thai food and is in the expensive price range.
      - Bangkok City serves Thai food in the centre of town. Would you like an additional information regarding this restaurant?
  the_postcode:
    role: agent
    says: The postcode is C.B. 1 7 D.Y
    size: 20
    examples:
      - The postcode is C.B. 1 7 D.Y
      - Their postcode is C.B. 1 7 D.Y
      - The phone number is 01223 327908 and the postcode is C.B 1, 7 D.Y
      - The postcode is C.B 1, 7 D.Y and the phone number is 01223 412430
      - The postcode is C B 1 7 D Y and the phone number is 01223 400170.
      - The phone number is 01223 412430. The postcode is C.B 1, 7 D.Y
      - The postcode for The Lucky Star is C.B. 1 7 D.Y
      - The postcode for frankie and bennys is C.B. 1 7 D.Y
      - The postcode for dojo noodle bar is C.B. 1 7 D.Y
      - My apologies. The postcode is C.B 1, 7 D.Y. Is there anything else I could help you with today?
      - The phone number for frankie and bennys is 01223 412430 and postcode is C.B 1, 7 D.Y
      - Frankie and Bennys serves Italian food in the south part of town. The phone number is 01223 412430, and the postcode is C.B 1, 7 D.Y.
      - The postcode for Frankie and Bennys is C.B 1, 7 D.Y and the phone number is 01223 412430.
      - The post code is C.B 1, 7 D.Y . Is there anything else I can do for you ?
  curry_prince_is_located_at_451_newmarket_road:
    role: agent
    says: Curry Prince is located at 451 Newmarket Road Fen Ditton; their phone number is 01223566388.
    size: 20
    examples:
      - Curry Prince is located at 451 Newmarket Road Fen Ditton; their phone number is 01223566388.
      - Curry Prince is at 451 Newmarket Road Fen Ditton.
      - curry prince is located at 451 newmarket road fen ditton. Is there anything else I can help you with?
      - Yes, the Curry Prince is located at 451 Newmarket Road Fen Ditton and their phone number is 01223 566388. Can I help you with anything else?
      - The curry prince is located at 451 Newmarket Road Fen Ditton and their phone number is 01223 566388. Can I help you with anything else today?
      - the phone number for the curry prince is 01223 566388 and they are located at 451 Newmarket Road Fen Ditton.
      - 451 Newmarket Road Fen Ditton
      - Curry prince is moderately priced and located at 451 Newmarket Road Fen Ditton 01223 566388.
  curry_prince_is_an_indian_restaurant:
    role: agent
    says: Curry Prince is an Indian restaurant in the East part of town.
    size: 19
    examples:
      - Curry Prince is an Indian restaurant in the East part of town.
      - Curry Prince is an Indian restaurant located in the east part of town in the moderate price range. Would you like any additional information?
  thank_you_for_using_the_cambridge_restaurant_2:
    role: agent
    says: Thank you for using the Cambridge restaurant system. Good bye.
    size: 18
    examples:
      - Thank you for using the Cambridge restaurant system. Good bye.
      - Thank you for using Cambridge restaurant system. Good bye.
      - Thank you for using the system. Good bye.
      - Thank you for using the Cambridge restaurant sytem. Good bye.
      - Good bye. Thank you for using the system.
      - Thank you very much for using the Cambridge Restaurant System.
  there_are_several_chinese_restaurants_in_town:
    role: agent
    says: There are several chinese restaurants in town. Would you prefer something in the cheap, moderate or expensive price range?
    size: 18
    examples:
      - There are several chinese restaurants in town. Would you prefer something in the cheap, moderate or expensive price range?
      - Would you like the cheap, moderate, or expensive price range?
  chiquito_restaurant_bar_is_located_at_2g:
    role: agent
    says: Chiquito restaurant bar is located at 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton and their phone number is 01223 400170.
    size: 18
    examples:
      - Chiquito restaurant bar is located at 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton and their phone number is 01223 400170.
      - Chiquito restaurant bar is at 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton and their phone number is 01223 400170.
      - Chiquito Restaurant Bar is located at 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton. The phone number is 01223 400170.
      - chiquito restaurant bar is located at 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton and can be reached at 01223 400170.
      - The address for the Mexican restaurant chiquito restaurant bar is 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton and their phone number is 01223 400170.
      - Ciquito Restaurant Bar is at 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton. The phone number is 01223 400170.
      - Chiquito restaurant bar is in the south part of town. It's address is 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton, and it's phone number is 01223 400170.
      - Chiquito restaurant bar is located at 2G Cambridge leisure park cherry hinton road cherry hinton. Its phone number is 01223 400170 and the postcode is CB17DY. Is there anything else I can help with?
      - chiquito restaurant bar is located at 2G Cambridge leisure park cherry hinton road cherry hinton. Its phone number is 01223400170. Would you like anything else?
      - Chiquito restaurant bar is at 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton. Do you need the phone number?
      - Chiquito restaurant bar is a mexican restaurant located in the south part of town in the expensive price range. Their phone number is 01223 400170 and their address is 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton.
      - The address is 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton.
      - chiquito restaurant bar serves mexican food and located at 2G cambridge leisure park cherry hinton road cherry hinton. Would you like anything else?
      - chiquito restaurant bar is an expensive restaurant on the south part of town, their address is 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton
      - chiquito restaurant bar serves mexican food in the expensive price range and in south. it is located at 2G cambridge leisure park cherry hinton road cherry hinton. Is there anything else I can help you with?
      - There address is 2G Cambridge Leisure Park Cherry Hinton Road Cherry Hinton, it there anything else I can help you with?
  da_vinci_pizzeria_is_located_at_20_milton:
    role: agent
    says: da vinci pizzeria is located at 20 milton road chesterton and the phone number is 01223 351707.
    size: 17
    examples:
      - da vinci pizzeria is located at 20 milton road chesterton and the phone number is 01223 351707.
      - Da Vinci Pizzeria is at 20 Milton Road Chesterton, and their phone number is 01223 351707.
      - How about Da Vinci Pizzeria? It is located at 20 Milton Road Chesterton and the phone number is 01223 351707.
      - da vinci pizzeria is located at 20 Milton Road Chesterton and their phone number is 01223 351707. May I help you with anything else?
      - The address for Da Vinci Pizzeria is 20 Milton Road Chesterton and the phone number is 01223 351707.
      - da vinci pizzeria is located at 20 Milton Road Chesterton and their phone number is 01223 351707. Can I help you with anything else today?
      - da vinci pizzeria is located at 20 Milton Road Chesterton. Their phone number is 01223 351707. Is there anything else I can help you with?
      - Of course. Da vinci pizzeria is at 20 Milton Road Chesterton, and the number is 01223 351707.
      - da vinci pizzeria is located at 20 milton road chesterton and they can be reached at 01223 351707
      - The address is 20 Milton Road Chesterton and the phone number is 01223 351707.
      - Da Vinci Pizzeria, which is in the north part of town and the cheap price range, is at 20 Milton Road Chesterton and the phone number is 01223 351707.
      - they are located at 20 Milton Road Chesterton
      - The address for Da Vinci Pizzeria is 20 Milton Road Chesterton and its phone number is 01223 351707. Do you need anymore information?
      - I would recommend the Da Vinci Pizzeria. They are located at 20 Milton Road, Chesterton.
      - da vinci pizzeria can be reached at 01223351707 and is located at 20 milton road chesterton
  chiquito_restaurant_bar_is_a_mexican_restaurant:
    role: agent
    says: Chiquito restaurant bar is a Mexican restaurant located in the south part of town and is in the expensive price range.
    size: 17
    examples:
      - Chiquito restaurant bar is a Mexican restaurant located in the south part of town and is in the expensive price range.
      - Chiquito Restaurant Bar is a Mexican restaurant located in the south part of town.
      - Chiquito restaurant bar is a Mexican restaurant located in the south part of town and the price range is expensive. Would you like their address?
      - Chiquito restaurant bar is located in the south part of town and in the expensive price range.
      - The chiquito restaurant bar is in the south part of town and is in the expensive price range. Would you like their location?
      - Chiquito Restaurant Bar is a mexican restaurant in the south part of town an has an expensive price range.
      - Chiquito restaurant bar is a nice restaurant that serves Mexican food in the expensive price range and is in the South part of town.
      - Chiquito restaurant bar is located in the south part of town is in the expensive price range. Would you like additional information?
      - Yes, Chiquito Restaurant Bar is a nice restaurant in the south part of town.
  the_golden_wok_is_located_at_191_histon:
    role: agent
    says: The Golden Wok is located at 191 Histon Road Chesterton. Is there anything else I can help you with today?
    size: 17
    examples:
      - The Golden Wok is located at 191 Histon Road Chesterton. Is there anything else I can help you with today?
      - The golden wok is located at 191 histon road chesterton
      - The Golden Wok's phone number is 01223 350688 and they are located at 191 Histon Road Chesterton. Is there anything else I can help you with today?
      - golden wok is located at 191 histon road chesterton and its phone number is 01223350688. Is there anything else I can help you with?
      - The golden wok is located at 191 Histon Road Chesterton and their phone number is 01223 350688. May I help you with anything else?
      - The Golden Wok is located at 191 histon road Chesterton. It's phone number is 01223350688.
      - The Golden Wok is located at 191 Histon Road Chesterton , and there address is 01223 350688. The Nirala is located at 7 Milton Road Chesterton, and their phone number is 01223 360966. Is there anything else I can help you with?
      - Golden Wok is located 191 Histon Road Chesterton at and their postcode is C.B 4, 3 H.L. Is there anything else I can help you with today?
      - They are located at 191 Histon Road Chesterton
      - golden wok is located at 191 histon road chesterton and its phone number is 01223 350688. The nirala is located at 7 milton road chesterton and its phone number is 01223360966. Is there anything else I can help you with?
  the_phone_number_for_meghna_is_01223_727410:
    role: agent
    says: The phone number for meghna is 01223 727410 and they are located at 205 Victoria Road Chesterton. Can I help you with anything else today?
    size: 17
    examples:
      - The phone number for meghna is 01223 727410 and they are located at 205 Victoria Road Chesterton. Can I help you with anything else today?
      - The phone number for Meghna is 01223 727410 and is located at 205 Victoria Road Chesterton
      - meghna is located at 205 Victoria Road Chesterton. Can I help you with anything else?
      - The phone number for meghna is 01223 727410 and they are located at 205 Victoria Road Chesterton. The postcode is C.B 4, 3 L.F.
      - Okay, Meghna's phone number is 01223 727410 and they are located at 205 Victoria Road Chesterton. Is there anything else I can do for you?
      - The phone number for Meghna is 01223727410. It is located at 205 Victoria Road Chesterton
      - Meghna is located at 205 Victoria Road Chesterton and their number is 01223 727410. Is there anything else I can do for you today?
  thank_you_and_have_a_great_day:
    role: agent
    says: Thank you and have a great day!
    size: 16
    examples:
      - Thank you and have a great day!
      - Thank you, have a great day!
      - You're welcome. Good bye and have a great day!
  what_area_would:
    role: agent
    says: What area would you like?
    size: 16
    examples:
      - What area would you like?
      - What area would you like to look in?
      - What area would you like the restaurant to be in?
  what_type_of_food_are_you_looking:
    role: agent
    says: What type of food are you looking for?
    size: 16
    examples:
      - What type of food are you looking for?
      - What kind of food are you looking for?
      - What food type are you looking for?
  pizza_hut_cherry_hinton_is_in_the_south:
    role: agent
    says: Pizza hut cherry hinton is in the south part of town and in the moderate price range. Would you like their location?
    size: 16
    examples:
      - Pizza hut cherry hinton is in the south part of town and in the moderate price range. Would you like their location?
      - Pizza Hut Cherry Hinton is in the south part of town and in the moderate price range.
      - the pizza hut cherry hinton is moderately priced and in the south part of town. Would you like their location?
      - pizza hut cherry hinton is located in the south part of town and is in the moderate price range. Would you like more information for them?
      - Pizza Hut Cherry Hinton is an Italian restaurant, it is on the south part of town, and it is in the moderate price range. Would you like the address and phone number?
      - Pizza Hut Cherry Hinton is a moderately priced restaurant that's in the south part of town.
      - Pizza Hut Cherry Hinton is an Italian restaurant in the south of town in the moderate price range.
      - The pizza hut cherry hinton is located in the south part of town and is in the moderate price range. Their phone number is 01223 323737. May I help you with anything else?
      - Pizza Hut Cherry Hinton is a nice italian restaurant in the moderate price range and it is in the south.
      - How about Pizza Hut Cherry Hinton. It serves Italian food, is in the moderate price range, and in the south part of town.
      - Pizza Hut cherry hinton is a moderately priced restaurant in the south area. Would you like their information?
      - Pizza Hut Cherry Hinton is the only Italian restaurant in the moderately priced category in the south part of town.
  their_phone_number_is_01223_302010:
    role: agent
    says: Their phone number is 01223 302010.
    size: 16
    examples:
      - Their phone number is 01223 302010.
      - cotto's phone number is 01223 302010.
  nandos_is_located_in_the_south_area_address:
    role: agent
    says: Nandos is located in the south area. Address is Cambridge Leisure Park Clifton Way and phone number is 01223 327908.
    size: 16
    examples:
      - Nandos is located in the south area. Address is Cambridge Leisure Park Clifton Way and phone number is 01223 327908.
      - Nandos' address is Cambridge Leisure Park Clifton Way and their phone number is 01223 327908.
      - Nandos is a portuguese restaurant in the south part of town. Their address is Cambridge Leisure Park Clifton Way and their phone number is 01223 327908
      - Nandos is a cheap Portuguese restaurant in the south area. The phone number is 01223 327908 and the address is Cambridge Leisure Park Clifton Way
      - nandos is a portuguese restaurant in the cheap price range located in the south part of town. The address is cambridge leisure park clifton way and the phone number is 01223 327908
      - Nandos is located on the south side at Cambridge Leisure Park Clifton Way and the phone number is 01223 327908.
      - Nandos's address is Cambridge Leisure Park Clifton Way and the phone number is 01223 327908. Is there anything else I can help you with?
      - The address is Cambridge Leisure Park Clifton Way, and the phone number is 01223 327908. Can I help you with anything else?
      - Nandos is a Portuguese restaurant, it is in the cheap price range, and it is on the south side of town. The address is Cambridge Leisure Park Clifton Way, and the phone number is 01223 327908.
  there_are_no_matching_records_found:
    role: agent
    says: There are no matching records found for that request.
    size: 15
    examples:
      - There are no matching records found for that request.
      - There are no mathcing records found for that request
  what_type_of_food_would:
    role: agent
    says: What type of food would you like?
    size: 15
    examples:
      - What type of food would you like?
      - There are three moderately priced restaurants in the west part of town. What type of food would you like?
      - What type of food do you want?
  the_lucky_star_is_also_a_cheap_restaurant:
    role: agent
    says: The Lucky Star is also a cheap restaurant in the south part of town. It serves Chinese food.
    size: 15
    examples:
      - The Lucky Star is also a cheap restaurant in the south part of town. It serves Chinese food.
  the_missing_sock_is_a_cheap_restaurant:
    role: agent
    says: The missing sock is a cheap restaurant in the east part of town. Would you like their location?
    size: 15
    examples:
      - The Missing Sock is a cheap restaurant in the east part of town. Would you like their location?
      - the missing sock is a cheap restaurant in the east .
      - the missing sock is a nice restaurant in the east part of town in the cheap price range
      - The missing sock is located in the east part of town and in the cheap price range.
      - The Missing Sock serves cheap food in the East part of town.
  thanh_binh_s_address_is_17_magdalene_street:
    role: agent
    says: Thanh binh's address is 17 Magdalene Street City Centre and their phone number is 01223 362456.
    size: 15
    examples:
      - Thanh binh's address is 17 Magdalene Street City Centre and their phone number is 01223 362456.
      - thanh binh's address is 17 Magdalene Street City Centre
      - The address is 17 Magdalene Street City Centre, and the phone number is 01223 362456.
      - its address is 17 Magdalene Street City Centre and the phone number is 01223 362456 .
      - The address for the vietnamese restaurant Thanh Binh is 17 Magdalene Street City Centre and their phone number is 01223 362456.
      - thanh binh is located at 17 Magdalene Street City Centre and phone number is 01223 362456.
      - The address is 17 Magdalene Street City Centre.
      - Yes, the restaurant name is Thanh Binh, the phone number is 01223 362456. The address is 17 Magdalene Street City Centre
      - 17 Magdalene Street City Centre
      - There is thanh binh in the west area at 17 Magdalene Street City Centre, phone number is 01223 362456.
      - Thanh Binh is at 17 Magdalene Street City Centre.
  cote_is_located_on_bridge_street_city_centre:
    role: agent
    says: Cote is located on Bridge Street City Centre, and their phone number is 01223 311053. Is there anything else I can help you with?
    size: 15
    examples:
      - Cote is located on Bridge Street City Centre, and their phone number is 01223 311053. Is there anything else I can help you with?
      - Cote's phone number is 01223 311053 and they are located at Bridge Street City Centre. Is there anything else I can help you with today?
  grafton_hotel_619_newmarket_road_fen_ditton:
    role: agent
    says: Grafton Hotel 619 Newmarket road Fen Ditton. The phone number is 01223 241387.
    size: 15
    examples:
      - Grafton Hotel 619 Newmarket road Fen Ditton. The phone number is 01223 241387.
      - Grafton Hotel 619 Newmarket Road Fen Ditton
      - Their address is Grafton Hotel 619 Newmarket Road Fen Ditton
      - grafton hotel restaurant is located at grafton hotel 619 newmarket road fen ditton and the phone number is 01223 241387. Is there anything else I can help you with?
      - The Grafton Hotel restaurant serves British food. It is located at Grafton Hotel 619 Newmarket Road Fen Ditton, and it's phone number is 01223 241387.
      - grafton hotel restaurant is an expensive british restaurant in the east part of town. Their address is Grafton Hotel 619 Newmarket road Fen Ditton and their phone number is 01223 241387
      - The address of the Grafton Hotel Restaurant is Grafton Hotel 619 Newmarket Road Fen Ditton.
      - grafton hotel restaurant's address is 619 Newmarket Road Fen Ditton their phone number is 01223 241387 and it is listed in the expensive price range
  the_phone_number_for_the_nirala_is_01223:
    role: agent
    says: The phone number for the Nirala is 01223 360966. Is there anything else I can help you with?
    size: 15
    examples:
      - The phone number for the Nirala is 01223 360966. Is there anything else I can help you with?
      - The phone number for the nirala is 01223 360966. Can I help you with anything else today?
      - yes, the nirala is indian restaurant in the moderate price range and in the north. It is located at 7 milton road chesterton and its phone number is 01223 360966. Is there anything else I can help you with?
  the_address_is_cambridge_lodge_hotel_139:
    role: agent
    says: The address is Cambridge Lodge Hotel 139 Huntingdon Road City Centre and the phone number is 01223 355166.
    size: 15
    examples:
      - The address is Cambridge Lodge Hotel 139 Huntingdon Road City Centre and the phone number is 01223 355166.
      - Thier phone number is 01223 355166 and address is Cambridge Lodge Hotel 139 Huntingdon Road City Centre
      - The address of Cambridge Lodge Restaurant is Cambridge Lodge Hotel 139 Huntingdon Road City Centre and the phone number is 01223 355166. May I help you with anything else?
      - Cambridge lodge restaurant serves european food, their phone number is 01223 355166 and address is Cambridge Lodge Hotel 139 Huntingdon Road City Centre
      - Cambridge Lodge Restaurant serves European food and it is in the expensive price range. The phone number is 01223 355166 and the address is Cambridge Lodge Hotel 139 Huntingdon Road City Centre.
      - their address is Hotel 139 Huntingdon Road City Centre and their phone number is 01223 355166.
      - The address is Cambridge Lodge Hotel 139 Huntingdon Road City Centre, postcode C.B 3, 0 d.Q , phone is 01223 355166
  the_golden_wok_is_in_the_north_part:
    role: agent
    says: The Golden Wok is in the north part of town and is in the moderate price range.
    size: 15
    examples:
      - The Golden Wok is in the north part of town and is in the moderate price range.
      - The golden wok is a nice restaurant in the north part of town and is in the moderate price range. Would you like their location?
      - golden wok is in the moderate price range and is in the north area of town.
      - Golden Wok is located in the north part of town, and is moderately priced.
      - Golden Wok is in the north part of town, and is moderately priced. It serves Chinese food.
      - Golden wok is moderately priced restaurant located in the north part of town.
      - The City Stop restaurant is in the north part of town. The Golden Wok is also located in the north part of town.
  the_cambridge_lodge_restaurant_serves_european:
    role: agent
    says: The cambridge lodge restaurant serves european food in the west part of town
    size: 15
    examples:
      - The cambridge lodge restaurant serves european food in the west part of town
      - cambridge lodge restaurant serves european food in the expensive price range.
      - Cambridge Lodge Restaurant is in the west part of town, and it serves European food.
      - The Cambridge lodge restaurant is in the cheap price range and in the west part of town.
      - Cambridge Lodge Restaurant serves European food and is the expensive price range.
      - Cambridge Lodge Restaurant serves European food. Is there anything else I can help you with?
      - cambridge lodge restaurant is in the west part of town and it is serving european food. Is there anything else I can help you with?
      - cambridge lodge restaurant is a nice restaurant in the west part of town
  you_are_welcome_goodbye:
    role: agent
    says: you are welcome goodbye
    size: 14
    examples:
      - you are welcome, goodbye
      - You are welcome
      - you are welcome, bye
      - You are welcome. Good bye.
  thank_you_for_using_this_system_goodbye:
    role: agent
    says: Thank you for using this system. Goodbye.
    size: 14
    examples:
      - Thank you for using this system. Goodbye.
      - Thank you for using this system
      - You're welcome, thank you for using this system. Goodbye.
      - You're welcome and thank you for using this system. Goodbye.
      - You're welcome. Thank you for using this system.
      - Thank you for using this system and please call again. Goodbye.
      - Thank you for calling this system. Goodbye.
      - Thank you for using this system and please call us again. Goodbye.
      - Thanks for using this system and enjoy your meal! Goodbye!
  there_are_no_restaurants_serving_vegetarian_food:
    role: agent
    says: There are no restaurants serving vegetarian food.
    size: 14
    examples:
      - There are no restaurants serving vegetarian food.
  what_price_range_are_you_looking:
    role: agent
    says: What price range are you looking for?
    size: 14
    examples:
      - What price range are you looking for?
      - Which price range are you looking for?
      - There are many Chinese restaurants. What price range are you looking for?
      - There are two Indian restaurants in the north part of town. What price range are you looking for?
      - There are two Spanish restaurants in the city centre. What price range are you looking for?
      - Which price range are you looking in?
      - There are 3 restaurants that serve mediterranean food. What price range are you looking for?
  the_phone_number_for_dojo_noodle_bar:
    role: agent
    says: The phone number for Dojo Noodle Bar is 01223 363471. Can I help you with anything else?
    size: 14
    examples:
      - The phone number for Dojo Noodle Bar is 01223 363471. Can I help you with anything else?
      - The phone number for dojo noodle bar is 01223 363471. Would you like any other information?
  it_is_located_in_the_centre_part:
    role: agent
    says: it is located in the centre part of town
    size: 14
    examples:
      - it is located in the centre part of town
      - It is in the centre part of town.
      - La tasca is located in the Centre part of town.
      - There are several cheap restaurants located in the centre part of town.
  cote_is_a_french_restaurant_in_the_city:
    role: agent
    says: Cote is a French restaurant in the city centre and is in the expensive price range.
    size: 14
    examples:
      - Cote is a French restaurant in the city centre and is in the expensive price range.
      - Cote is a French restaurant in the city centre in the expensive price range.
      - Cote is a French restaurant in the centre part of town, and it is in the expensive price range. Is that price range okay for you?
      - Cote is an expensive French restaurant in the city centre.
      - Cote is a French restaurant located in the centre part of town and is in the expensive price range. Is there anything else I can help you with today?
  thanh_binh_is_a_vietnamese_restaurant:
    role: agent
    says: Thanh Binh is a Vietnamese restaurant in the west of town, and is in the cheap price range.
    size: 14
    examples:
      - Thanh Binh is a Vietnamese restaurant in the west of town, and is in the cheap price range.
      - Thanh Binh is a Vietnamese restaurant in the west of town and is in the cheap price range. The phone number is 01223 362456.
      - Thanh binh is a vietnamese restaurant in the west part of town. Would you like their location?
      - Thanh Binh is a good vietnamese restaurant in the cheap price range
      - Thanh binh is located in the west part of town and is in the cheap price range. Would you like their information?
      - Thanh Binh is a Vietnamese restaurant, it is in the cheap price range, and it is on the west side of town. Would you like the address and phone number?
      - Thanh binh is a nice restaurant that serves Vietnamese food and is in the cheap price range.
      - Yes, there is a Vietnamese restaurant in the west called Thanh Binh.
      - Thanh binh is in the cheap price range and serves Vietnamese food.
  restaurant_two_two_serves_french_food:
    role: agent
    says: Restaurant Two Two serves French food, and is located in the north part of town.
    size: 14
    examples:
      - Restaurant Two Two serves French food, and is located in the north part of town.
      - Restaurant Two Two serves French food. Would you like the location information?
      - Restaurant two two is a nice place that serves French food in the expensive price range and is in the North part of town.
  the_address_for_the_missing_sock_is_finders:
    role: agent
    says: The address for the Missing Sock is Finders Corner Newmarket Road and the phone number is 01223 812660.
    size: 14
    examples:
      - The address for the Missing Sock is Finders Corner Newmarket Road and the phone number is 01223 812660.
      - the address of the missing sock is Finders Corner Newmarket Road and phone number is 01223 812660
      - The address of The Missing Sock is Finders Corner Newmarket Road and the phone number is 01223 812660. May I help you with anything else today?
      - the missing sock is located at Finders Corner Newmarket Road and their phone number is 01223 812660.
      - The address for The Missing Sock is Finders Corner Newmarket Road. Would you like their phone number or postcode?
      - The phone number is 01223 812660 and the address is Finders Corner Newmarket Road.
      - Their phone number is 01223 812660 and their address is Finders Corner Newmarket Road.
      - The Missing Sock serves International food and is located at Finders Corner Newmarket Road. The phone number is 01223 812660.
      - They are at Finders Corner Newmarket Road, and their number is 01223 812660 .
      - Their address is Finders Corner Newmarket Road.
  bangkok_city_is_located_in_24_green_street:
    role: agent
    says: Bangkok City is located in 24 Green Street City Centre and their phone number is 01223 354382.
    size: 14
    examples:
      - Bangkok City is located in 24 Green Street City Centre and their phone number is 01223 354382.
      - bangkok city's address is 24 Green Street City Centre and their phone number is 01223 354382
      - Bangkok City is at 24 Green street city and phone number is 01223 354382.
      - The address is 24 Green Street City Centre, and the phone number is 01223 354382.
      - Sure, bangkok city is located at 24 green street city centre and its phone number is 01223 354382. Is there anything else I can help you with?
      - Bangkok City is at 24 Green Street City Centre, and the phone number is 01223 354382. Can I help you with anything else?
      - Bangkok city is a thai restaurant. It's address is 24 green street city centre and phone number is 01223 354382
      - their phone number is 01223 354382 and address is 24 Green Street City Centre.
      - The phone number for Bangkok city is 01223 354382 and the address is 24 Green Street City Centre.
      - The address for Bangkok city is 24 Green Street City Centr, and the phone number is 01223 354382 . Is there anything else I can help you with?
      - bangkok city restaurant is located at 24 green street city centre and its phone number is 01223 354382. Is there anything else I can help you with?
  restaurant_alimentum_is_located_at_152_154_hills:
    role: agent
    says: restaurant Alimentum is located at 152 - 154 Hills Road and the phone number is 01223 413000.
    size: 14
    examples:
      - restaurant Alimentum is located at 152 - 154 Hills Road and the phone number is 01223 413000.
      - 152 - 154 Hills Road
      - They serve modern European food and are located at 152 - 154 Hills Road. Their number is 01223 413000.
      - restaurant alimentum is a moderately price restaurant in the south area of town. their phone number is 01223 413000 and their address is 152 - 154 Hills Road.
      - The phone number for Restaurant Alimentum is 01223 413000 and the address is 152 - 154 Hills Road. Anything else I can help you find today?
      - Their phone number is 01223413000 and they are located at 152-154 Hills Road.
  you_re_welcome_have_a_good_day:
    role: agent
    says: you're welcome, have a good day.
    size: 13
    examples:
      - You're welcome. Have a good day!
      - Your welcome, Have a good day
      - Have a good day.
      - Thank you, have a good day!
      - Have a good day! Goodbye.
      - Thank you, and have a good day.
      - You're very welcome. Thank you and have a good day. Goodbye.
  thank_you_for_choosing_our_system_good_bye:
    role: agent
    says: Thank you for choosing our system. Good bye
    size: 13
    examples:
      - Thank you for choosing our system. Good bye
      - Thank you for choosing our system. Goodbye
  i_m_sorry_there_are_no_restaurants:
    role: agent
    says: I'm sorry. There are no restaurants that serve fusion food in your area.
    size: 13
    examples:
      - I'm sorry. There are no restaurants that serve fusion food in your area.
  yu_garden_is_a_chinese_restaurant:
    role: agent
    says: Yu Garden is a Chinese restaurant in the east part of town.
    size: 13
    examples:
      - Yu Garden is a Chinese restaurant in the east part of town.
      - yu garden is a chinese restaurant in the east of town.
      - Yu Garden is a chinese restaurant in the east area.
      - Yu Garden is a Chinese restaurant located in the east part of town and is in the expensive price range. Would you like their address?
      - Yes, yu garden is in the east part of town.
  it_is_located_in_the_north_part:
    role: agent
    says: it is located in the north part of town
    size: 13
    examples:
      - it is located in the north part of town
      - it is located in the south part of town
      - The nirala is located in the north part of town and in the moderate price range.
  royal_spice_is_an_indian_restaurant:
    role: agent
    says: Royal Spice is an Indian restaurant in the north part of town. It is in the cheap price range.
    size: 13
    examples:
      - Royal Spice is an Indian restaurant in the north part of town. It is in the cheap price range.
      - Royal Spice is an Indian restaurant in the north of town, and is in the cheap price range.
      - Royal Spice is an Indian restaurant located in the north part of town and is in the cheap price range. Would you like their address?
      - Royal Spice is in the north part of town and is in the cheap price range.
      - Royal Spice is an Indian restaurant, it is in the cheap price range, and it is on the north side of town. The phone number is 01223 351707.
      - royal spice serves indian food in the cheap price range and is in the North part of town.
      - Royal Spice is an Indian restaurant on the North part of town and it is in the cheap price range. The phone number is 01733 553355 and the address is Victoria Avenue Chesterton.
  nandos_is_a_cheap_restaurant_in_the_south:
    role: agent
    says: Nandos is a cheap restaurant in the south part of town, serving Portuguese food.
    size: 13
    examples:
      - Nandos is a cheap restaurant in the south part of town, serving Portuguese food.
      - Nandos is cheap restaurant in the south part of town serving Portuguese food. Would you like their phone number?
      - Nandos is a nice restaurant in the South part of town. It is in the cheap price range and serves Portuguese food.
      - Nandos is located in the south part of town, is in the cheap price range and serves Portuguese food.
  there_are_three_restaurants_serving_turkish_food:
    role: agent
    says: There are three restaurants serving Turkish food in the center of town. What price range would you like?
    size: 13
    examples:
      - There are three restaurants serving Turkish food in the center of town. What price range would you like?
      - There are three restaurants that serve Turkish food in the center of town. What price range would you like?
      - Yes, there are three restaurants serving Turkish food in the center of town.
      - Yes there are three restaurants serving Turkish food in the center of town in the moderate and expensive price range. Which price range would you prefer?
  little_seoul_is_located_at_108_regent_street:
    role: agent
    says: Little Seoul is located at 108 Regent Street City Centre.
    size: 13
    examples:
      - Little Seoul is located at 108 Regent Street City Centre.
      - little seoul is at 108 Regent Street City Centre
      - Little seoul is located at 108 Regent Street City Centre. May I help you with anything else today?
      - Little Seoul is located at 108 Regent Street City Centre. Is there anything else I can do for you today?
      - Little Seoul is located at 108 Regent Street City Centre and their telephone number is 01223 308681.
      - The phone number for Little Seoul is 01223 308681 and is located at 108 Regent Street City Centre
      - Little Seoul is located in the centre of town and the address is 108 Regent Street City Centre.
      - The address for Little Seoul is 108 Regent Street City Centre.
      - Little Seoul is at 108 Regent Street City Centre and is an expensive restaurant. Do you want the phone number?
      - The Little Seoul fits fits your price request. It is located at 108 Regent Street City Centre.
      - Sure, Little seoul is located at 108 Regent street City Centre. Its phone number is 01223 308681 and the postcode is CB21DP. Is there anything I can help you with?
      - Little Seoul is a nice restaurant that serves Korean food. The address is 108 Regent Street City Centre.
      - Little Seoul's address is 108 Regent Street City Centre. Their phone number is 01223 308681.
  their_phone_number_is_01223_368786_may:
    role: agent
    says: Their phone number is 01223 368786. May I help you with anything else?
    size: 13
    examples:
      - Their phone number is 01223 368786. May I help you with anything else?
  pizza_hut_cherry_hinton_is_at_g4_cambridge:
    role: agent
    says: pizza hut cherry hinton is at G4 Cambridge Leisure Park Clifton Way Cherry Hinton and phone number is 01223 323737.
    size: 13
    examples:
      - pizza hut cherry hinton is at G4 Cambridge Leisure Park Clifton Way Cherry Hinton and phone number is 01223 323737.
      - Pizza hut cherry hinton is at G4 Cambridge Leisure Park Clifton Way Cherry Hinton and its number is 01223 323737.
      - Pizza Hut cherry hinton is at G4 Cambridge Leisure Park Clifton Way Cherry Hinton with phone number 01223 323737
      - The address for pizza hut cherry hinton is G4 Cambridge Leisure Park Clifton Way Cherry Hinton and the phone number is 01223 323737
      - The address of Pizza Hut Cherry Hinton is G4 Cambridge Leisure Park Clifton Way Cherry Hinton and the phone number is 01223 323737.
      - The phone number for pizza hut cherry hinton is 01223 323737 and they are located at G4 Cambridge Leisure Park Clifton Way Cherry Hinton.
      - pizza hut cherry hinton is located in the south part of town and is in the moderate price range. Their phone number is 01223 323737 and they are located at G4 Cambridge Leisure Park Clifton Way Cherry Hinton.
      - sure, pizza hut cherry hinton is located at G4 cambridge leisure park clifton way cherry hinton and the phone number is 01223 413000. Is there anything else I can help you with?
      - The phone number for pizza hut cherry hinton 01223 323737 and they are located at G4 Cambridge Leisure Park Clifton Way Cherry Hinton. The postcode is C.B 1, 7 D.Y
      - Pizza Hut Cherry Hinton is phone number is 01223 323737.
      - That would be the Pizza Hut Cherry Hinton at G4 Cambridge Leisure Park Clifton Way Cherry Hinton, and they can be reached at 01223 323737. Can I help you with anything else today?
      - The address for Pizza Hut Cherry Hinton is G4 Cambridge Leisure Park Clifton Way Cherry Hinton and the address for Restaurant Alimentum is 152 - 154 Hills Road.
  darrys_cookhouse_and_wine_shop:
    role: agent
    says: Darrys cookhouse and Wine Shop is in the centre of town and serves modern european food.
    size: 13
    examples:
      - Darrys cookhouse and Wine Shop is in the centre of town and serves modern european food.
      - darrys Cookhouse and Wine Shop is the most expensive modern European restaurant.
      - There's darrys cookhouse and wine shop, located in the centre of town. Would you like their information?
  you_re_welcome_enjoy_your_food:
    role: agent
    says: You're welcome, enjoy your food.
    size: 12
    examples:
      - You're welcome, enjoy your food.
      - you're welcome, enjoy!
      - You're welcome. Enjoy your meal!
      - You're welcome. Enjoy your dining experience.
  there_are_no_jamaican_restaurants_would_you_care:
    role: agent
    says: There are no jamaican restaurants, would you care for another type of food?
    size: 12
    examples:
      - There are no jamaican restaurants, would you care for another type of food?
  there_are_two_restaurants_serving_italian_food:
    role: agent
    says: There are two restaurants serving Italian food in the south of town. What price range would you like?
    size: 12
    examples:
      - There are two restaurants serving Italian food in the south of town. What price range would you like?
      - There are two restaurants serving Indian food in the North part of town. What price range do you want?
  their_address_is_thompsons_lane_fen_ditton:
    role: agent
    says: Their address is Thompsons Lane Fen Ditton and their phone number is 01223 362525.
    size: 12
    examples:
      - Their address is Thompsons Lane Fen Ditton and their phone number is 01223 362525.
      - La mimosa serves Mediterranean food. Their phone number is 01223 362525, their address is Thompsons Lane Fen Ditton and their postcode is C.B 5, 8 A.Q.
      - There is an expensive restaurant that serves mediterranean food located at Thompsons Lane Fen Ditton. Their phone number is 01223 362525.
      - La Mimosa's address is Thompsons Lane Fen Ditton, phone number 01223362525.
  the_cow_pizza_kitchen_and_bar:
    role: agent
    says: the cow pizza kitchen and bar is a moderately priced gastropub in the centre of town. It's located on Corn Exchange Street, and the phone number is 01223 308871.
    size: 12
    examples:
      - the cow pizza kitchen and bar is a moderately priced gastropub in the centre of town. It's located on Corn Exchange Street, and the phone number is 01223 308871.
      - The Cow Pizza Kitchen and Bar is a moderately priced gastropub in the centre area. Would you like their address and phone number?
      - The Cow Pizza Kitchen and Bar is located in the city centre on Corn Exchange Street and the number there is 01223 308871. How else may I help you?
      - The cow pizza kitchen and bar serves gastropub food, is located in the centre part of town and is in the moderate price range. Their phone number is 01223 308871. The address is Corn Exchange Street and the postcode is C.B 2, 3QF
      - The phone number for the cow pizza kitchen and bar is 01223 308871 and they are located at the Corn Exchange Street. Can I help you with anything else?
  there_are_two_moderately_priced_restaurants:
    role: agent
    says: There are two moderately priced restaurants in the north, an Italian restaurant and a Chinese restaurant. Would you like more information?
    size: 12
    examples:
      - There are two moderately priced restaurants in the north, an Italian restaurant and a Chinese restaurant. Would you like more information?
  the_address_is_15_magdalene_street_city_centre:
    role: agent
    says: The address is 15 Magdalene Street City Centre and the phone number is 01223 315232.
    size: 12
    examples:
      - The address is 15 Magdalene Street City Centre and the phone number is 01223 315232.
      - Thanh Binh is located at 15 Magdalene Street City Centre and the phone number is 01223 315232.
      - la margherita is located at 15 magdalene street city centre and the phone number is 01223 315232. Is there anything else I can help you with?
      - La Margherita's address is 15 Magdalene Street City Centre and their phone number is 01223 315232. Is there any additional info I can help you find?
      - La Margherita is an Italian restaurant. It is located at 15 Magdalene Street City Centre. Phone number is 01223 315232.
  anatolia_is_located_at_30_bridge_street_city:
    role: agent
    says: Anatolia is located at 30 bridge street city centre. Is there anything else I can help you with?
    size: 12
    examples:
      - anatolia is located at 30 bridge street city centre. Is there anything else I can help you with?
      - Anatolia is located at 30 Bridge Street City Centre.
      - Anatolia is located at 30 Bridge Street City Centre, phone number is 01223 362372
      - the anatolia is located at 30 Bridge Street City Centre. Is there any other information you need?
      - Anatolia is in the moderate price range and is located at 30 Bridge Street City Centre.
      - anatolia is a turkish restaurant in the moderate price range and in the centre. It is located at 30 bridge street city centre and its phone number is 01223 362372. Is there anything else I can help you with?
  peking_restaurant_is_a_chinese_food_restaurant:
    role: agent
    says: Peking Restaurant is a Chinese food restaurant located at 10 Homerton Street City Centre. Their phone number is 01223 354755.
    size: 12
    examples:
      - Peking Restaurant is a Chinese food restaurant located at 10 Homerton Street City Centre. Their phone number is 01223 354755.
      - The peking restaurant is located at 10 Homerton Street City Centre, and the phone number is 01223 354755.
      - Okay, Peking Restaurant's number is 01223 354755 and they are located at 10 Homerton Street City Centre. Is there anything else I can do for you?
  the_address_is_14_16_bridge_street:
    role: agent
    says: The address is 14 - 16 Bridge Street, the postcode is CB21UF, and the phone number is 01223 464630.
    size: 12
    examples:
      - The address is 14 - 16 Bridge Street, the postcode is CB21UF, and the phone number is 01223 464630.
      - Their phone number is 01223 464630, their address is 14 -16 Bridge Street and their postcode is C.B 2, 1 U.F.
      - Their address is 14 -16 Bridge Street in the Centre area. Their phone number is 01223 464630. Can I help with anything else?
  the_lucky_star_is_located_at_cambridge_leisure:
    role: agent
    says: The Lucky Star is located at Cambridge Leisure Park Clifton Way Cherry Hinton. Is there anything else I can help you with today?
    size: 12
    examples:
      - The Lucky Star is located at Cambridge Leisure Park Clifton Way Cherry Hinton. Is there anything else I can help you with today?
      - The lucky star is located at cambridge leisure park clifton way cherry hinton. Is there anything else I can help you with?
      - The Lucky Star is located at Cambridge Leisure Park Clifton Way Cherry Hinton.
      - The address of the lucky star is, Cambridge Leisure Park Clifton Way Cherry Hinton. Is there anything else I can help you with?
      - The lucky star is located at Cambridge Leisure Park Clifton Way Cherry Hinton. Can I help you with anything else?
      - Nandos is located at Cambridge Leisure Park Clifton Way. Is there anything else I can help you with today?
      - Their address is Cambridge Leisure Park Clifton Way Cherry Hinton. Can I help you with anything else?
  which_area_would:
    role: agent
    says: which area would you like?
    size: 11
    examples:
      - which area would you like?
      - In which area would you like to look?
  there_are_two_restaurants_in_the_cheap_category:
    role: agent
    says: There are two restaurants in the cheap category in that area. Would you prefer Italian or Indian?
    size: 11
    examples:
      - There are two restaurants in the cheap category in that area. Would you prefer Italian or Indian?
      - There are two cheap restaurants in the north part of town. Would you prefer italian or indian?
  there_are_two_portuguese_restaurants_would:
    role: agent
    says: There are two portuguese restaurants. Would you prefer the south or centre part of town?
    size: 11
    examples:
      - There are two portuguese restaurants. Would you prefer the south or centre part of town?
      - I found two portuguese restaurants. Would you prefer the south or centre part of town?
  la_margherita_is_an_italian_restaurant:
    role: agent
    says: la margherita is an italian restaurant in the area of west in the cheap price range.
    size: 11
    examples:
      - la margherita is an italian restaurant in the area of west in the cheap price range.
      - Prezzo is an italian restaurant in the area of west in the moderate price range.
      - La Margherita is an Italian restaurant located in the west part of town in the cheap price range.
      - la margherita is an italian restaurant in the west part of town. Would you like their location?
  bloomsbury_restaurant_is_an_international:
    role: agent
    says: bloomsbury restaurant is an international restaurant in the centre area.
    size: 11
    examples:
      - bloomsbury restaurant is an international restaurant in the centre area.
      - May I recommend Bloomsbury Restaurant which is an International restaurant in the centre and is moderately priced?
      - There is an international restaurant in the moderate range called The Varsity Restaurant in the centre area of town.
  prezzo_s_address_is_21_24_northampton_road:
    role: agent
    says: prezzo's address is 21 - 24 Northampton Road, their phone number is 01799 521260.
    size: 11
    examples:
      - prezzo's address is 21 - 24 Northampton Road, their phone number is 01799 521260.
      - Their phone number is 01799 521260 and their address is 21 - 24 Northampton Road.
      - Thier address is 21 - 24 Northampton Road and phone number is 01799 521260
      - Prezzo is an Italian restaurant in the west of town, and is in the moderate price range. The address is 21 - 24 Northampton Road and the phone number is 01799 521260.
      - there is prezzo which is italian at 21 - 24 Northampton Road, phone number is 01799 521260.
  their_postcode:
    role: agent
    says: Their postcode is C.B 2, 1 U.J.
    size: 11
    examples:
      - Their postcode is C.B 2, 1 U.J.
      - The postcode is C.B 2, 1 U.J.
      - The postcode is Anatolia is C.B 2, 1 U.J.
      - The postcode of the nirala is C.B 2, 1 U.J.
      - The postcode of grafton hotel restaurant is C.B 2, 1 U.J.
  their_address_is_529_newmarket_road_fen_ditton:
    role: agent
    says: Their address is 529 Newmarket Road Fen Ditton, their phone number is 01223 248882 and their postcode is C.B 5, 8 P.A.
    size: 11
    examples:
      - Their address is 529 Newmarket Road Fen Ditton, their phone number is 01223 248882 and their postcode is C.B 5, 8 P.A.
      - The address is 529 Newmarket Road Fen Ditton, the postcode is C.B 5, 8 P.A and the phone number is 01223 248882.
      - Yu Garden is a Chinese restaurant in the east part of town. Their address is 529 Newmarket Road Fen Ditton, phone number 01223 248882 and postcode C.B 5, 8 P.A.
      - 01223 248882, and the postcode is C.B 5, 8 P A
      - Phone is 01223 248882, address and postcode are 529 Newmarket Road Fen Ditton C.B 5, 8 P.A
      - Yu Garden is at 529 Newmarket Road Fen Ditton, postcode C.B 5, 8 P.A. The phone number is 01223 248882.
      - Yu Garden is located at 529 Newmarket Road Fen Ditton and their number is 01223 248882. Also, their postcode is C.B 5, 8 P.A. Is there anything else I can help you with?
      - Yu Garden is located at 529 Newmarket Road Fen Ditton, C.B 5, 8 P.A, and the number is 01223 248882.
      - How about Pipasha restaurant, they serve indian food, and their phone number is 01223 577786. Their address is Newmarket Road Fen Ditton and their postcode is C.B 5, 8 P.A
      - yu garden chinese east expensive 01223 248882 529 Newmarket Road Fen Ditton C.B 5, 8 P.A
  there_is_pizza_hut_fen_ditton_their_phone:
    role: agent
    says: There is Pizza Hut Fen Ditton, their phone number is Cambridge Retail Park Newmarket Road Fen Ditton and postal code is C.B 5, 8 W.R.
    size: 11
    examples:
      - There is Pizza Hut Fen Ditton, their phone number is Cambridge Retail Park Newmarket Road Fen Ditton and postal code is C.B 5, 8 W.R.
  i_m_sorry_there_are_no_expensive_restaurants:
    role: agent
    says: I'm sorry, there are no expensive restaurants that serve indonesian food. Can I help you with something else?
    size: 11
    examples:
      - I'm sorry, there are no expensive restaurants that serve indonesian food. Can I help you with something else?
      - Im sorry, there are no restaurants that serve world food. Can I help you with something else?
  the_cambridge_lodge_restaurant_is_located:
    role: agent
    says: the cambridge lodge restaurant is located at Cambridge Lodge Hotel 139 Huntingdon Road City Centre and their phone number is 01223 355166.
    size: 11
    examples:
      - the cambridge lodge restaurant is located at Cambridge Lodge Hotel 139 Huntingdon Road City Centre and their phone number is 01223 355166.
      - Cambridge Lodge restaurant is located at Cambridge Lodge Hotel 139 Huntingdon Road City Centre and their phone number is 01223 355166.
      - Cambridge Lodge Restaurant is in the west part of town, at Cambridge Lodge Hotel 139 Huntingdon Road City Centre. Their phone number is 01223 355166.
      - The Cambridge Lodge Restaurant is located at Cambridge Lodge Hotel 139 Huntingdon Road City Centre. Their number is 01223 355166. Is there anything else I can find for you?
      - Cambridge Lodge Restaurant serves European food and is located at Cambridge Lodge Hotel 139 Huntingdon Road City Centre.
      - The Cambridge Lodge Restaurant is located is the west part of town at Cambridge Lodge Hotel 139 Huntingdon Road City Centre. Is there anything else you need?
  there_are_no_cheap_belgian_restaurants_would:
    role: agent
    says: There are no cheap Belgian restaurants. Would you like to change your query?
    size: 10
    examples:
      - There are no cheap Belgian restaurants. Would you like to change your query?
      - There is no Swedish restaurant. Would you like to change your query?
      - There are no moderately priced steakhouse restaurants. Would you like to change your query?
      - There are no results matching your query. Would you like to change your query?
  saigon_city_serves_asian_oriental_food:
    role: agent
    says: Saigon city serves asian oriental food and is located in the north part of town. Would you like their location?
    size: 10
    examples:
      - Saigon city serves asian oriental food and is located in the north part of town. Would you like their location?
      - Saigon City serves Asian Oriental food and is in the north part of town. Would you like the address and phone number?
      - Saigon City is located in the north part of town and serves Asian Oriental food. Would you like their address?
      - Saigon city serves Asian oriental food as is in the north part of town.
      - Saigon city serves Asian oriental food, is in the north part of town and in the expensive price range.
  dojo_noodle_bar_is_an_asian_oriental_restaurant:
    role: agent
    says: Dojo Noodle Bar is an Asian Oriental restaurant in the centre of town.
    size: 10
    examples:
      - Dojo Noodle Bar is an Asian Oriental restaurant in the centre of town.
      - Dojo Noodle Bar serves Asian Oriental food in the centre of town. Would you like their number?
  the_river_bar_steakhouse_and_grill:
    role: agent
    says: The River Bar Steakhouse and Grill is in the cheap price range and features a modern European menu.
    size: 10
    examples:
      - The River Bar Steakhouse and Grill is in the cheap price range and features a modern European menu.
      - The the river bar steakhouse and grill is cheap and serves modern european food
  the_nirala_is_a_moderately_priced_restaurant:
    role: agent
    says: the nirala is a moderately priced restaurant in the north part of town.
    size: 10
    examples:
      - the nirala is a moderately priced restaurant in the north part of town.
      - The Nirala is a moderately priced restaurant in the north of town, and it serves Indian food. Would you like the phone number?
      - The Nirala is moderately priced restaurant in the north of town as well.
  frankie_and_bennys_is_an_expensive_italian:
    role: agent
    says: Frankie and Bennys is an expensive Italian restaurant in the south part of town. Would you like their address?
    size: 10
    examples:
      - Frankie and Bennys is an expensive Italian restaurant in the south part of town. Would you like their address?
      - Frankie and Bennys is an expensive Italian restaurant in the south part of town.
      - frankie and bennys is an italian restaurant in the south part of town. Would you like their location?
      - Frankie and Bennys is an Italian restaurant in the south part of town and is in the expensive price range.
      - frankie and bennys is in the south part of town.
      - Frankie and Bennys is an expensive Italian eatery in the south part of town. Would you like any additional information about this restaurant?
  saint_johns_chop_house_serves_british_food:
    role: agent
    says: saint johns chop house serves british food, is in the west area of town and is in the moderate price range
    size: 10
    examples:
      - saint johns chop house serves british food, is in the west area of town and is in the moderate price range
      - Saint johns chop house serves british food in the west part of town and is in the moderate price range. Would you like their location?
      - Saint Johns Chop House serves british food .
      - saint johns chop house ?
  the_gardenia_is_located_at_2_rose_crescent:
    role: agent
    says: The Gardenia is located at 2 Rose Crescent City Centre and their phone number is 01223 356354.
    size: 10
    examples:
      - The Gardenia is located at 2 Rose Crescent City Centre and their phone number is 01223 356354.
      - Certainly, The Gardenia is located at 2 Rose Crescent City Centre and can be reached at 01223 356354. May I be of further assistance?
  they_are_in_the_cheap_price_range:
    role: agent
    says: They are in the cheap price range.
    size: 10
    examples:
      - They are in the cheap price range.
      - They are in the expensive price range.
      - Nandos is in the cheap price range.
      - nandos city centre serves portuguese food. They are in the centre of town and are in the cheap price range.
  you_re_very_welcome_good_bye:
    role: agent
    says: You're very welcome. Good bye.
    size: 9
    examples:
      - You're very welcome. Good bye.
      - You're very welcome.
      - You are very welcome. Good bye.
  i_am_sorry_there_is_no_restaurant_serving:
    role: agent
    says: I am sorry, there is no restaurant serving fusion food in the moderate price range. Would you like any other type of food or different price range?
    size: 9
    examples:
      - I am sorry, there is no restaurant serving fusion food in the moderate price range. Would you like any other type of food or different price range?
  there_are_no_danish_restaurants_in_the_south:
    role: agent
    says: There are no Danish restaurants in the south.
    size: 9
    examples:
      - There are no Danish restaurants in the south.
      - Unfortunately, there are no danish restaurants listed in the south part of town. Would you like something else?
  what_type_of_cuisine_would_you_prefer:
    role: agent
    says: What type of cuisine would you prefer?
    size: 9
    examples:
      - What type of cuisine would you prefer?
      - What type of cuisine or price range would you prefer?
  curry_prince_is_an_indian_restaurant_2:
    role: agent
    says: Curry prince is an indian restaurant, in the moderate price range and in the east. Do you want the address and phone number?
    size: 9
    examples:
      - Curry prince is an indian restaurant, in the moderate price range and in the east. Do you want the address and phone number?
      - Kohinoor is an indian restaurant, in the cheap price range and in the centre. Do you want the address and phone number?
  i_have_found_two_they_are_da_vinci:
    role: agent
    says: I have found two. They are Da Vinci pizzeria and Royal Spice.
    size: 9
    examples:
      - I have found two. They are Da Vinci pizzeria and Royal Spice.
      - The two restaurants are Da Vinci Pizzeria and Royal Spice.
  la_mimosa_is_an_expensive_mediterranean:
    role: agent
    says: La mimosa is an expensive mediterranean restaurant in the centre part of town. Would you like their location?
    size: 9
    examples:
      - La mimosa is an expensive mediterranean restaurant in the centre part of town. Would you like their location?
      - la mimosa is a nice Mediterranean restaurant in the centre.
  gourmet_burger_kitchen_is_a_restaurant_serving:
    role: agent
    says: Gourmet Burger Kitchen is a restaurant serving North American food and in the Expensive price range. The phone number is 01223 312598 and the address is Regent Street City Centre.
    size: 9
    examples:
      - Gourmet Burger Kitchen is a restaurant serving North American food and in the Expensive price range. The phone number is 01223 312598 and the address is Regent Street City Centre.
      - gourmet burger kitchen is in the expensive price range their phone number is 01223 312598 and their address is Regent Street City Centre
  would_you_prefer_british_indian_or_italian_food:
    role: agent
    says: Would you prefer British, Indian, or Italian food?
    size: 9
    examples:
      - Would you prefer British, Indian, or Italian food?
      - Would you prefer British, Indian, or Chinese food, or a gastropub?
  their_address_is_36_saint_andrews_street:
    role: agent
    says: Their address is 36 Saint Andrews Street and their phone number is 01223 462354.
    size: 9
    examples:
      - Their address is 36 Saint Andrews Street and their phone number is 01223 462354.
      - Their phone number is 01223 462354 and their address is 36 Saint Andrews Street.
      - its address is 36 Saint Andrews Street and phone number is 01223 462354
  the_royal_standard_is_located_at_290_mill:
    role: agent
    says: The Royal Standard is located at 290 Mill Road City.
    size: 9
    examples:
      - The Royal Standard is located at 290 Mill Road City.
      - How about the Royal Standard at 290 Mill Road City Centre?
      - The Royal Standard is locdated at 290 Mill Road City Centre. How else may I assist you?
      - the royal standard is located in city centre
  little_seoul_is_an_expensive_restaurant:
    role: agent
    says: Little Seoul is an expensive restaurant that serves Korean food.
    size: 9
    examples:
      - Little Seoul is an expensive restaurant that serves Korean food.
      - Little Seoul serves Korean food. It's an expensive restaurant that is located in the city centre.
      - little seoul is in the centre and serves korean food
      - Little Seoul is an expensive restaurant in the Centre area. Would you like the address?
  it_s_address_is_victoria_avenue_chesterton:
    role: agent
    says: it's address is Victoria Avenue Chesterton, and phone number is 01733 553355.
    size: 9
    examples:
      - it's address is Victoria Avenue Chesterton, and phone number is 01733 553355.
      - Their phone number is 01733 553355 and their address is Victoria Avenue Chesterton C.B 4, 1 E.H
  the_address_for_saigon_city_is_169_high:
    role: agent
    says: The address for Saigon City is 169 High Street Chesterton Chesterton and the phone number is 01223 356555.
    size: 9
    examples:
      - The address for Saigon City is 169 High Street Chesterton Chesterton and the phone number is 01223 356555.
      - the address for saigon city is 169 High Street Chesterton Chesterton
      - The address is 169 High Street Chesterton Chesterton and the phone number is 01223 356555.
      - Saigon City's address is 169 High Street Chesterton Chesterton and its phone number is 01223 356555
      - The phone number for saigon city is 01223 356555 and their address is 169 High Street Chesterton Chesterton. Would you like anything else?
      - there is saigon city at 169 High Street Chesterton Chesterton, phone 01223 356555.
      - Saigon City has an address of 169 High Street Chesterton, their phone number is 01223 356555.
  their_number_is_01223_400170_is_there_anything:
    role: agent
    says: Their number is 01223 400170. Is there anything else I can do for you?
    size: 9
    examples:
      - Their number is 01223 400170. Is there anything else I can do for you?
      - Is there anything else I can do for you?
  their_number_is_01223_311911_will:
    role: agent
    says: Their number is 01223 311911. Will that be all today?
    size: 9
    examples:
      - Their number is 01223 311911. Will that be all today?
  there_are_a_lot_of_restaurants_that_serve:
    role: agent
    says: There are a lot of restaurants that serve British food. Do you have a specific area or price range in mind?
    size: 9
    examples:
      - There are a lot of restaurants that serve British food. Do you have a specific area or price range in mind?
      - I found 10 restaurants. Do you have a specific area or price range in mind?
  there_is_restaurant_alimentum_which_is_a_modern:
    role: agent
    says: There is restaurant alimentum which is a modern european restaurant located in the south part of town and is in the moderate price range.
    size: 9
    examples:
      - There is restaurant alimentum which is a modern european restaurant located in the south part of town and is in the moderate price range.
      - Restaurant Alimentum serves modern European food and is located in the south part of town and is in the moderate price range.
      - Restaurant Alimentum is also located in the south part of town and is in the moderate price range.
  thank_you_have_a_nice_day:
    role: agent
    says: Thank you, have a nice day!
    size: 8
    examples:
      - Thank you, have a nice day!
  thank_you_and_goodbye_2:
    role: agent
    says: Thank you and goodbye!
    size: 8
    examples:
      - You're welcome. Thank you and goodbye.
  unfortunately_there_are_no_persian_restaurants:
    role: agent
    says: Unfortunately there are no Persian restaurants in the city. Would you like to try a different cuisine?
    size: 8
    examples:
      - Unfortunately there are no Persian restaurants in the city. Would you like to try a different cuisine?
  sitar_tandoori_is_an_expensive_indian_restaurant:
    role: agent
    says: Sitar Tandoori is an expensive indian restaurant in the east part of town.
    size: 8
    examples:
      - Sitar Tandoori is an expensive indian restaurant in the east part of town.
  there_are_three_restaurants_that_serve_chinese:
    role: agent
    says: There are three restaurants that serve Chinese food in the south part of town. What price range would you like?
    size: 8
    examples:
      - There are three restaurants that serve Chinese food in the south part of town. What price range would you like?
      - There are three restaurants in the south part of town that serve Chinese food. What price range would you like?
      - There are three Chinese restaurants in the north part of town. What price range would you like?
      - There are three restaurants that serve Chinese food in the north part of town. Would you like me to list them?
  there_are_two_spanish_restaurants_in_total_what:
    role: agent
    says: there are two spanish restaurants in total, what price range do you want ?
    size: 8
    examples:
      - there are two spanish restaurants in total, what price range do you want ?
  da_vinci_pizzeria_is_in_the_north_part:
    role: agent
    says: Da Vinci Pizzeria is in the north part of town. The address is 20 Milton Road Chesterton.
    size: 8
    examples:
      - Da Vinci Pizzeria is in the north part of town. The address is 20 Milton Road Chesterton.
      - da vinci pizzeria is in the north part of town their address is 20 Milton Road Chesterton.
      - The address of Da Vinci Pizzeria is 20 Milton Road Chesterton.
      - Da Vinci Pizzeria is a cheap Italian restaurant in the north. It's address is 20 Milton Road, Chesterton.
      - their address is 20 Milton Road Chesterton
      - The address for Da Vinci Pizzeria is 20 Milton Road Chesterton. Would you like any additional information?
  would_you_prefer_italian_or_modern_european_food:
    role: agent
    says: Would you prefer Italian or Modern european food?
    size: 8
    examples:
      - Would you prefer italian or modern european food?
      - I found two moderately priced restaurants in the south part of town. Would you prefer Italian or Modern European food?
      - There are two moderately priced restaurants in the south. Would you prefer Italian or Modern European?
      - Would you prefer European or modern European food?
  there_are_three_moderately_priced_restaurants:
    role: agent
    says: There are three moderately priced restaurants in the west part of town. Do you prefer indian, italian, or british?
    size: 8
    examples:
      - There are three moderately priced restaurants in the west part of town. Do you prefer indian, italian, or british?
      - There are three, moderately priced restaurants in the west part of town. Do you have a preference of cuisine?
      - There are three, moderately priced restaurants in the east part of town. Do you have a cuisine preference?
  graffiti_is_an_expensive_british_restaurant:
    role: agent
    says: Graffiti is an expensive British restaurant in the west. Would you like more information?
    size: 8
    examples:
      - Graffiti is an expensive British restaurant in the west. Would you like more information?
      - Graffiti is an expensive restaurant serving british food in the west. Would you like the phone number, address, or postcode?
  golden_wok_is_a_moderately_priced_restaurant:
    role: agent
    says: Golden Wok is a moderately priced restaurant in the north part of town, that serves Chinese food.
    size: 8
    examples:
      - Golden Wok is a moderately priced restaurant in the north part of town, that serves Chinese food.
      - golden wok is a moderately priced restaurant in the north part of town
      - Golden Wok is a moderately priced restaurant in the north side of town.
      - Golden wok is a chinese restaurant in the north part of town in the moderate price range.
      - Golden Wok is a moderately priced Chinese food restaurant in the north part of town. Their number is 01223 350688.
      - Golden Wok is a moderately priced Chinese restaurant in North.
  the_lucky_star_serves_chinese_food_is_located:
    role: agent
    says: the lucky star serves chinese food, is located in the south part of town and is in the cheap price range. Would you like more information for them?
    size: 8
    examples:
      - the lucky star serves chinese food, is located in the south part of town and is in the cheap price range. Would you like more information for them?
      - Yes, the lucky star serves chinese food, is located in the south part of town and is in the cheap price range. Would you like their location?
      - la raza serves spanish food, is located in the centre part of town and is in the cheap price range. Would you like more information for them?
  restaurant_two_two_s_address_is_22_chesterton:
    role: agent
    says: restaurant two two's Address is 22 Chesterton Road Chesterton, their postcode is C.B 4, 3 A.X
    size: 8
    examples:
      - restaurant two two's Address is 22 Chesterton Road Chesterton, their postcode is C.B 4, 3 A.X
  little_seoul_is_a_korean_restaurant:
    role: agent
    says: Little Seoul is a Korean restaurant in the epensive price range. It is located in the centre area.
    size: 8
    examples:
      - Little Seoul is a Korean restaurant in the epensive price range. It is located in the centre area.
      - Little Seoul is a Korean restaurant.
      - Yes, Little Seoul is a Korean restaurant in the expensive price range.
      - Little Seoul is a korean restaurant in the centre of town. Would you like their phone number?
  the_gardenia_s_phone_number_is_01223_356354:
    role: agent
    says: the Gardenia's phone number is 01223 356354 and the postcode is C.B 2, 3 L.L. Is there anything else I can help you with?
    size: 8
    examples:
      - the Gardenia's phone number is 01223 356354 and the postcode is C.B 2, 3 L.L. Is there anything else I can help you with?
      - The Gardenia is in the postcode C.B 2, 3 L.L. Their phone number is 01223 356354.
      - Of course! Their number is 01223 464550 and their postcode is C.B 2, 3 L.L. Is there anything else I can do for you?
  golden_wok_is_in_the_north_area:
    role: agent
    says: golden wok is in the north area, its phone number is 01223 350688. Their address is 191 Histon Road Chesterton
    size: 8
    examples:
      - golden wok is in the north area, its phone number is 01223 350688. Their address is 191 Histon Road Chesterton
      - their phone number is 01223 350688 and their address is 191 Histon Road Chesterton
      - The address for Golden Wok is 191 Histon Road Chesterton and the phone number is 01223 350688.
      - Golden Wok is located in the north part of town and is the moderate price range. Their address is 191 Histon Road Chesterton.
      - the golden wok address is 191 histon road chesterton and the phone number is 01223 350688. is there anything else I can help you with?
      - The Golden Wok is a Chinese restaurant in the north part of town. The address is 191 Histon Road Chesterton.
  the_address_is_cambridge_leisure_park_clifton:
    role: agent
    says: The address is Cambridge Leisure Park Clifton Way Cherry Hinton and the phone number is 01223 412430.
    size: 8
    examples:
      - The address is Cambridge Leisure Park Clifton Way Cherry Hinton and the phone number is 01223 412430.
      - The address is Cambridge Leisure Park Clifton Way Cherry Hinton. The phone number is 01223 412430.
      - Their address is Cambridge Leisure Park Clifton Way Cherry Hinton and phone number is 01223 412430
      - The address is Cambridge Leisure Park Clifton Way Cherry Hinton, the postcode is CB17DY, and the phone number is 01223 412430.
      - frankie and bennys address is Cambridge Leisure Park Clifton Way Cherry Hinton. Their phone number is 01223 412430
      - Frankie and bennys is located in the south part of town and in the expensive price range. Their address is Cambridge Leisure Park Clifton Way Cherry Hinton and their phone number is 01223 412430.
  it_is_at_20_milton_road_chesterton:
    role: agent
    says: It is at 20 Milton Road Chesterton. Do you need any other information.
    size: 8
    examples:
      - It is at 20 Milton Road Chesterton. Do you need any other information.
      - Royal spice is located at Victoria Avenue Chesterton. Do you need any other information?
  fitzbillies_restaurant_serves_british_food:
    role: agent
    says: fitzbillies restaurant serves British food, is located in the centre of town and is in the expensive price range.
    size: 8
    examples:
      - fitzbillies restaurant serves British food, is located in the centre of town and is in the expensive price range.
      - Fitzbillies restaurant serves British food, is located in the center of town and is in the expensive price range.
  nandos_is_a_portuguese_restaurant_in_the_south:
    role: agent
    says: Nandos is a Portuguese restaurant in the south part of town.
    size: 8
    examples:
      - Nandos is a Portuguese restaurant in the south part of town.
      - Nandos is a Portuguese restaurant in the south of town and is in the cheap price range.
      - Nandos is a portuguese restaurant in the south side of town with a cheap price range.
      - Nandos is a Portuguese restaurant in South. Is this OK?
      - Nandos is a Portuguese restaurant, it is in the cheap price range, and is on the south part of town. Would you like the phone number?
  the_address_is_cambridge_leisure_park_clifton_2:
    role: agent
    says: The address is Cambridge Leisure Park Clifton Way Cherry Hinton.
    size: 8
    examples:
      - The address is Cambridge Leisure Park Clifton Way Cherry Hinton.
      - Cambridge Leisure Park Clifton Way Cherry Hinton
      - The address is Cambridge Leisure Park Clifton Way.
      - Cambridge Leisure Park Clifton Way Cherry Hinton 01223 244277
  thank_you_for_using_our_system:
    role: agent
    says: Thank you for using our system! Have a great day!
    size: 7
    examples:
      - Thank you for using our system! Have a great day!
      - Thank you for using our system and have a great day!
      - Thank you for using our service. Have a great day!
      - Have a great day. Thank you for using the services
  have_a_good_evening:
    role: agent
    says: Have a good evening.
    size: 7
    examples:
      - Have a good evening.
      - Thank you, and have a good evening!
  thank_you_for_using_the_cambridge_restaurant_3:
    role: agent
    says: Thank you for using the Cambridge Restaurant Phone System. Enjoy your meal!
    size: 7
    examples:
      - Thank you for using the Cambridge Restaurant Phone System. Enjoy your meal!
      - Thank you for using Cambridge restaurant system. Enjoy your meal!
      - Thank you for using the Cambridge Restaurant System Phone Line. Enjoy your meal!
  there_is_not_a_caribbean_restaurant:
    role: agent
    says: There is not a Caribbean restaurant in the moderate price range. Would you like a different restaurant?
    size: 7
    examples:
      - There is not a Caribbean restaurant in the moderate price range. Would you like a different restaurant?
  what_is_the_price_range_you_would_prefer:
    role: agent
    says: What is the price range you would prefer today?
    size: 7
    examples:
      - What is the price range you would prefer today?
      - what is the price range you are looking for?
  la_raza_is_a_spanish_restaurant:
    role: agent
    says: la raza is a Spanish restaurant in the city centre that is in the cheap price range.
    size: 7
    examples:
      - la raza is a Spanish restaurant in the city centre that is in the cheap price range.
      - la raza is a spanish restaurant, in the cheap price range and in the centre part of town.
      - La Raza is a Spanish restaurant, it is in the cheap price range, and it is located in the centre part of town. Would you like the phone number?
      - La Raza is a cheap Spanish restaurant in the centre of town.
  yes_la_tasca_is_a_nice_spanish_restaurant:
    role: agent
    says: yes. la tasca is a nice spanish restaurant in the moderate price range.
    size: 7
    examples:
      - yes. la tasca is a nice spanish restaurant in the moderate price range.
      - La Tasca is a moderately priced Spanish restaurant in Centre.
  curry_prince_is_a_moderately_priced_restaurant:
    role: agent
    says: Curry Prince is a moderately priced restaurant in the east of town that serves Indian food.
    size: 7
    examples:
      - Curry Prince is a moderately priced restaurant in the east of town that serves Indian food.
      - Curry Prince is a moderately priced restaurant in the east part of town that serves Indian food. Would you like the phone number?
      - Curry prince is a moderately priced restaurant serving indian food and located in the east part of town.
  royal_spice_is_a_cheap_indian_restaurant:
    role: agent
    says: royal spice is a cheap indian restaurant in the north.
    size: 7
    examples:
      - royal spice is a cheap indian restaurant in the north.
      - The Royal Spice is a cheap Indian restaurant in the south. Would you like more information?
      - There are three cheap Indian restaurants in the centre part of town, or Royal spice is a cheap Indian restaurant in the north. Do any of these interest you?
      - Royal Spice is a cheap Indian restaurant in the north. It's phone number is 017-335-3355
      - May I suggest Royal Spice, a cheap Indian restaurant in the north?
  anatolia_is_in_the_moderate_price_range:
    role: agent
    says: Anatolia is in the moderate price range.
    size: 7
    examples:
      - Anatolia is in the moderate price range
  chiquito_restaurant_bar_serves_mexican_food:
    role: agent
    says: chiquito restaurant bar serves mexican food, in the expensive price range and in the south part of town
    size: 7
    examples:
      - chiquito restaurant bar serves mexican food, in the expensive price range and in the south part of town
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
    examples:
      - anatolia and efes restaurant are moderately priced, while meze bar restaurant is expensive.
  ali_baba_is_a_lebanese_restaurant:
    role: agent
    says: Ali baba is a lebanese restaurant in the moderate price range in the Centre part of town.
    size: 7
    examples:
      - Ali baba is a lebanese restaurant in the moderate price range in the Centre part of town.
      - There is a Lebanese restaurant in the centre of town called Ali Baba. Would you like their address?
  the_phone_number_is_01223_312598_and_postcode:
    role: agent
    says: the phone number is 01223 312598 and postcode is C.B 2, 1 A.B
    size: 7
    examples:
      - the phone number is 01223 312598 and postcode is C.B 2, 1 A.B
      - phone number is 01223 312598, postcode is C.B 2, 1 A.B.
      - 'Postcode: C.B 2, 1 A.B, phone number is 01223 312598'
      - Gourmet Burger Kitchen's phone number is 01223 312598 and the postcode is C.B 2, 1 A.B. May I help you with anything else?
  backstreet_bistro_is_at_2_sturton_street_city:
    role: agent
    says: Backstreet Bistro is at 2 Sturton Street City Centre, post code C.B 1, 2 Q.A. The phone number is 01223 306306.
    size: 7
    examples:
      - Backstreet Bistro is at 2 Sturton Street City Centre, post code C.B 1, 2 Q.A. The phone number is 01223 306306.
      - Backstreet Bistro is located at 2 Sturton Street City Centre and their phone number is 01223 306306.
      - The Backstreet Bistro's address is 2 Sturton Street City Centre, postcode is C.B 1, 2 Q.A and the phone number is 01223 306306. Anything else I can help you with?
      - The address is 2 Sturton street city centre , C.B 1,2 Q.A.
  the_phone_number_is_01223_362456:
    role: agent
    says: The phone number is 01223 362456.
    size: 7
    examples:
      - The phone number is 01223 362456.
      - thanh binh's phone number is 01223 362456
  sala_thong_is_an_expensive_restaurant_located:
    role: agent
    says: Sala Thong is an expensive restaurant located at 35 Newnham Road Newnham. Their number is 01223 323178. Is there anything else I can help you with?
    size: 7
    examples:
      - Sala Thong is an expensive restaurant located at 35 Newnham Road Newnham. Their number is 01223 323178. Is there anything else I can help you with?
      - Sala thong is an expensive restaurant located at 35 Newnham Road Newnham. The phone number is 01223 323178.
      - Sala Thong is located at 35 Newnham Road Newnham and their phone number is 01223 323178. Is there anything else I can do for you today?
      - Sala Thong is quite expensive. The address is 35 Newnham Road Newnham and phone number is 01223 323178. Can I help you with anything else?
  enjoy:
    role: agent
    says: enjoy!
    size: 6
    examples:
      - Enjoy!
      - Thanks, enjoy!
  have_a_great_day_and_enjoy_your_food:
    role: agent
    says: Have a great day and enjoy your food.
    size: 6
    examples:
      - Have a great day and enjoy your food.
      - Thank you, have a great day and enjoy your food.
      - Have a wonderful day and enjoy your food.
  i_found_several_restaurants_meeting:
    role: agent
    says: I found several restaurants meeting your criteria. Would you prefer indian, italian or british food?
    size: 6
    examples:
      - I found several restaurants meeting your criteria. Would you prefer indian, italian or british food?
  thanh_binh_serves_vietnamese_food_and_is_located:
    role: agent
    says: Thanh Binh serves Vietnamese food and is located in the west part of town. Would you like more info on it?
    size: 6
    examples:
      - Thanh Binh serves Vietnamese food and is located in the west part of town. Would you like more info on it?
      - Yes thanh binh serves vietnamese food and it is in the west part of town can i help you with anything else?
  there_are_two_restaurants:
    role: agent
    says: There are two restaurants that are in the cheap price range and in the south part of town. Would you like Portuguese or Chinese food?
    size: 6
    examples:
      - There are two restaurants that are in the cheap price range and in the south part of town. Would you like Portuguese or Chinese food?
      - I'm sorry, but Ask is not in the south part of town. There are 2 restaurants in the south part of town and in the cheap price range. Would you like Portuguese or Chinese food?
  there_are_two_restaurants_serving_portuguese:
    role: agent
    says: There are two restaurants serving portuguese food. Nandos in the South and Nandos in City Center. Would you like further information on either of those?
    size: 6
    examples:
      - There are two restaurants serving portuguese food. Nandos in the South and Nandos in City Center. Would you like further information on either of those?
  does_the_price_range_matter:
    role: agent
    says: Does the price range matter to you?
    size: 6
    examples:
      - Does the price range matter to you?
      - Does the price range matter?
  the_missing_sock_fits_your_criteria:
    role: agent
    says: The Missing Sock fits your criteria. It is on Finders Corner Newmarket Road, Postode isC.B 25, 9 A.Q
    size: 6
    examples:
      - The Missing Sock fits your criteria. It is on Finders Corner Newmarket Road, Postode isC.B 25, 9 A.Q
  saint_johns_chop_house_is_a_british_restaurant:
    role: agent
    says: Saint Johns Chop House is a British restaurant located at 21 - 24 Northampton Street.
    size: 6
    examples:
      - Saint Johns Chop House is a British restaurant located at 21 - 24 Northampton Street.
      - saint johns chop house phone number is 01223 353110 and is located at 21 - 24 Northampton Street
      - Saint Johns Chop House is a British restaurant in the west which is moderately priced.
      - saint johns chop house is located at 21-24 northampton street. Its phone number is 01223 353110 and the postcode is CB30AD, Is there anything else I can help you with?
      - Saint johns chop house serves british food, is located in the west part of town and is in the moderate price range. their phone number is 01223 353110 and they are located at 21 - 24 Northampton Street
  their_address_is_59_hills_road_city_centre:
    role: agent
    says: Their address is 59 Hills Road City Centre and their phone number is 01462 432565.
    size: 6
    examples:
      - Their address is 59 Hills Road City Centre and their phone number is 01462 432565.
      - Address is 59 Hills Road City Centre and phone number is 01462 432565
      - Ali Baba is located at 59 Hills Road City Centre and the phone number is 01462 432565.
      - The phone number for ali baba is 01462 432565 and their address is 59 Hills Road City Centre. Can I help you with anything else today?
      - Ali Baba is a Lebanese restaurant in the Centre area. Its address is 59 Hills Road City. Phone number is 01462 432565
      - there is ali baba at 59 Hills Road City Centre, phone number is 01462 432565.
  cocum_is_located_at_71_castle_street_city:
    role: agent
    says: Cocum is located at 71 castle street city centre. Is there anything else I can help you with?
    size: 6
    examples:
      - Cocum is located at 71 castle street city centre. Is there anything else I can help you with?
      - Cocum's address is 71 Castle Street City Centre. Is there anything else I can help you with today?
      - Cocum is located at 71 Castle Street City Centre and their phone number is 01223 366668. Their price range is expensive.
      - Cocum is an Indian restaurant located at 71 Castle Street City Centre, and it's phone number is 01223 366668.
      - cocum serves indian food. its address is 71 castle street city centre and the phone number is 01223 366668, is there anything else I can help you with?
  the_address_is_40428_king_street_city_centre:
    role: agent
    says: The address is 40428 King Street City Centre and the phone number is 01223 518111.
    size: 6
    examples:
      - The address is 40428 King Street City Centre and the phone number is 01223 518111.
      - Yippee Noodle Bar's phone number is 01223 518111. Their address is 40428 King Street City Centre
  nandos_s_address_is_cambridge_leisure_park:
    role: agent
    says: Nandos's address is Cambridge Leisure Park Clifton Way C.B 1, 7 D.Y
    size: 6
    examples:
      - Nandos's address is Cambridge Leisure Park Clifton Way C.B 1, 7 D.Y
      - The address is Cambridge Leisure Park Clifton Way, C.B 1, 7 D.Y.
      - Nandos address is Cambridge Leisure Park Clifton Way and thier post code is C.B 1, 7 D.Y
      - Post code is C.B 1, 7 D.Y , phone number is 01223 323737, and address is G4 Cambridge Leisure Park Clifton Way Cherry Hinton.
      - Pizza hut cherry hinton is located at G4 Cambridge Leisure Park Clifton Way Cherry Hinton, postcode C.B 1, 7 D.Y.
  the_phone_number_is_01223_566388:
    role: agent
    says: The phone number is 01223 566388.
    size: 6
    examples:
      - The phone number is 01223 566388.
      - Their phone number is 01223 566388.
      - The phone number is 01223 566388 and the postcode is CB58JJ.
      - The phone number for Curry Prince is 01223 566388.
  yu_garden_s_address_is_529_newmarket_road:
    role: agent
    says: Yu Garden's address is 529 Newmarket Road Fen Ditton. Is there anything else I can help you with today?
    size: 6
    examples:
      - Yu Garden's address is 529 Newmarket Road Fen Ditton. Is there anything else I can help you with today?
  the_phone_number_for_kymmoy_is_01223_311911:
    role: agent
    says: The phone number for Kymmoy is 01223 311911. Would you like any additional information?
    size: 6
    examples:
      - The phone number for Kymmoy is 01223 311911. Would you like any additional information?
      - The phone number for kymmoy is 01223 311911 and they are located in the centre of town.
  their_address_is_g4_cambridge_leisure_park:
    role: agent
    says: Their address is G4 Cambridge Leisure Park Clifton Way Cherry Hinton.
    size: 6
    examples:
      - Their address is G4 Cambridge Leisure Park Clifton Way Cherry Hinton.
      - They serve Italian food. The address is G4 Cambridge Leisure Park Clifton Way Cherry Hinton.
      - The address is G4 Cambridge Leisure Park Clifton Way Cherry Hinton. The phone number is 01223 323737.
      - It's phone number is 01223 323737 and its address is G4 Cambridge Leisure Park Clifton Way Cherry Hinton.
      - Restaurant Alimentum's address is G4 Cambridge Leisure Park Clifton Way Cherry Hinton. May I help you with anything else?
      - I recommend Pizza Hut Cherry Hinton. its phone number is 01223 323737, and their address is G4 Cambridge Leisure Park Clifton Way Cherry Hinton.
  the_address_is_hotel_felix_whitehouse_lane:
    role: agent
    says: the address is Hotel Felix Whitehouse Lane Huntingdon Road and the phone number is 01223 277977
    size: 6
    examples:
      - the address is Hotel Felix Whitehouse Lane Huntingdon Road and the phone number is 01223 277977
      - The address is Hotel Felix Whitehouse Lane Huntingdon Road
      - The address is Hotel Felix Whitehouse Lane Huntingdon Road, and the phone number is 01223 277977. Can I find any further information for you?
      - Certainly. The phone number for Graffiti is 01223 277977 and address is hotel felix whitehouse lane huntingdon road .
      - Graffiti is located at Hotel Felix Whitehouse Lane Huntingdon Road, and you can phone them at 01223 277977. Do you need additional information?
  thank_you_have_a_wonderful_day:
    role: agent
    says: Thank you, have a wonderful day!
    size: 5
    examples:
      - Thank you, have a wonderful day!
      - Thank you and have a wonderful day!
      - Have a wonderful day! Good bye!
  you_re_welcome_have_a_good_evening:
    role: agent
    says: You're welcome. Have a good evening.
    size: 5
    examples:
      - You're welcome. Have a good evening.
      - You're welcome. Have a good evening and enjoy.
      - You're very welcome. Have a good evening.
  good_day:
    role: agent
    says: Good day!
    size: 5
    examples:
      - Good day!
      - Thank you. Good day!
  thank_you_for_using_our_system_goodbye:
    role: agent
    says: Thank you for using our system. Goodbye.
    size: 5
    examples:
      - Thank you for using our system. Goodbye.
  my_pleasure_goodbye:
    role: agent
    says: My pleasure. Goodbye.
    size: 5
    examples:
      - My pleasure. Goodbye.
  what_about_la_margherita_they_serve_italian:
    role: agent
    says: What about La Margherita? They serve Italian.
    size: 5
    examples:
      - What about La Margherita? They serve Italian.
      - How about La Margherita?
  what_part_of_town_would:
    role: agent
    says: What part of town would you like?
    size: 5
    examples:
      - what part of town would you like?
      - In what part of town?
      - What part of town would you like to dine in?
      - There are four restaurants that serve European food. What part of town would you like?
  do_you_have_any_particular_food_type:
    role: agent
    says: Do you have any particular food type in mind ?
    size: 5
    examples:
      - Do you have any particular food type in mind ?
      - Do you have a particular food type in mind today?
  there_are_three_mediterranean_restaurants:
    role: agent
    says: There are three Mediterranean restaurants in the centre of town. Would you prefer an expensive or a cheap restaurant?
    size: 5
    examples:
      - There are three Mediterranean restaurants in the centre of town. Would you prefer an expensive or a cheap restaurant?
  the_phone_number_for_the_lucky_star:
    role: agent
    says: The phone number for The Lucky Star is 01223 244277. May I help you with anything else?
    size: 5
    examples:
      - The phone number for The Lucky Star is 01223 244277. May I help you with anything else?
      - The phone number for the Lucky Star is 01223 244277. Is there anything I can help you with?
      - The phone number of The Lucky Star is 01223 244277.
  bloomsbury_restaurant_is_located_at_crowne_plaza:
    role: agent
    says: Bloomsbury restaurant is located at Crowne Plaza Hotel 20 Downing Street and their phone number is 0871 942 9180. May I help you with anything else?
    size: 5
    examples:
      - Bloomsbury restaurant is located at Crowne Plaza Hotel 20 Downing Street and their phone number is 0871 942 9180. May I help you with anything else?
      - bloomsbury restaurant serves international food and is located at Crowne Plaza Hotel 20 Downing Street. Their phone number is 0871 942 9180. Can I help you with anything else?
      - The address for Bloomsbury restaurant is Crowne Plaza Hotel 20 Downing Street and the phone number is 0871 942 9180. Can I help you with anything else?
      - Bloomsbury restaurant address is Crowne Plaza Hotel 20 Downing Street.
  prezzo_is_a_moderately_priced_italian_restaurant:
    role: agent
    says: Prezzo is a moderately priced Italian restaurant in the west side of town. The phone number is 01799 521260.
    size: 5
    examples:
      - Prezzo is a moderately priced Italian restaurant in the west side of town. The phone number is 01799 521260.
      - Prezzo is an Italian restaurant in the west part of town, their phone number is 01799 521260.
  the_address_is_3_34_saint_andrews_street:
    role: agent
    says: The address is 3-34 Saint Andrews Street, and the phone number is 01223 327908. Do you need anything else?
    size: 5
    examples:
      - The address is 3-34 Saint Andrews Street, and the phone number is 01223 327908. Do you need anything else?
  how_about_caffe_uno:
    role: agent
    says: How about Caffe Uno, they are in the centre area. Their address is 32 Bridge Street City Centre and their phone number is 01223 448620.
    size: 5
    examples:
      - How about Caffe Uno, they are in the centre area. Their address is 32 Bridge Street City Centre and their phone number is 01223 448620.
      - Caffe Uno is located at 32 Bridge Street City Centre and their phone number is 01223 448620.
      - Caffe Uno's telephone number is 01223 448620 and the address is 32 Bridge Street City Centre.
  their_address_is_quayside_off_bridge_street:
    role: agent
    says: their address is Quayside Off Bridge Street and their phone number is 01223 307030
    size: 5
    examples:
      - their address is Quayside Off Bridge Street and their phone number is 01223 307030
  the_address_is_regent_street_city_centre:
    role: agent
    says: The address is Regent Street City Centre, postcode C.B 2, 1 D.B, and the phone number is 01223 361763
    size: 5
    examples:
      - The address is Regent Street City Centre, postcode C.B 2, 1 D.B, and the phone number is 01223 361763
  golden_wok_s_phone_number_is_01223_350688:
    role: agent
    says: golden wok's phone number is 01223 350688
    size: 5
    examples:
      - golden wok's phone number is 01223 350688
      - The Golden Wok's phone number is 01223 350688. Is there anything else I can help you with?
      - golden wok's number is 01223 350688
      - Their phone number is 01223 350688.
topics:
  pizzeria:
    actions:
      - da_vinci_pizzeria_serves_italian_food
      - da_vinci_pizzeria_is_located_at_20_milton
      - royal_spice_is_an_indian_restaurant
      - it_s_address_is_victoria_avenue_chesterton
      - da_vinci_pizzeria_is_in_the_north_part
      - i_want_to_find_a_cheap_restaurant
      - royal_spice_is_a_cheap_indian_restaurant
      - the_royal_standard_is_located_at_290_mill
      - bloomsbury_restaurant_is_located_at_crowne_plaza
      - i_have_found_two_they_are_da_vinci
    triggers:
      - da_vinci_pizzeria_serves_italian_food
      - da_vinci_pizzeria_is_located_at_20_milton
      - royal_spice_is_an_indian_restaurant
      - i_have_found_two_they_are_da_vinci
      - the_royal_standard_is_located_at_290_mill
      - it_s_address_is_victoria_avenue_chesterton
      - da_vinci_pizzeria_is_in_the_north_part
      - royal_spice_is_a_cheap_indian_restaurant
      - bloomsbury_restaurant_is_located_at_crowne_plaza
  bangkok:
    actions:
      - bangkok_city_serves_thai_food_in_the_centre
      - bangkok_city_is_located_in_24_green_street
      - sala_thong_is_an_expensive_restaurant_located
      - can_i_have_a_thai_restaurant_instead
      - how_about_thai_food
    triggers:
      - bangkok_city_serves_thai_food_in_the_centre
      - bangkok_city_is_located_in_24_green_street
      - sala_thong_is_an_expensive_restaurant_located
  bennys:
    actions:
      - frankie_and_bennys_is_an_expensive_italian
      - the_address_is_cambridge_leisure_park_clifton
      - i_would_like_the_phone_number_and_postcode
      - what_is_the_postcode
    triggers:
      - frankie_and_bennys_is_an_expensive_italian
      - the_address_is_cambridge_leisure_park_clifton
  curry:
    actions:
      - curry_prince_is_located_at_451_newmarket_road
      - curry_prince_is_an_indian_restaurant
      - curry_prince_is_a_moderately_priced_restaurant
      - i_m_looking_for_a_moderately_priced_restaurant
      - the_phone_number_is_01223_566388
      - yu_garden_s_address_is_529_newmarket_road
      - yu_garden_is_a_chinese_restaurant
      - their_address_is_529_newmarket_road_fen_ditton
      - there_are_three_moderately_priced_restaurants
      - their_address_is_thompsons_lane_fen_ditton
      - the_grafton_hotel_restaurant_serves_british_food
      - grafton_hotel_619_newmarket_road_fen_ditton
      - there_is_pizza_hut_fen_ditton_their_phone
      - the_missing_sock_is_a_cheap_restaurant
      - the_address_for_the_missing_sock_is_finders
      - their_number_is_01223_311911_will
    triggers:
      - the_grafton_hotel_restaurant_serves_british_food
      - curry_prince_is_located_at_451_newmarket_road
      - curry_prince_is_an_indian_restaurant
      - the_missing_sock_is_a_cheap_restaurant
      - grafton_hotel_619_newmarket_road_fen_ditton
      - the_address_for_the_missing_sock_is_finders
      - yu_garden_is_a_chinese_restaurant
      - their_address_is_thompsons_lane_fen_ditton
      - their_address_is_529_newmarket_road_fen_ditton
      - there_is_pizza_hut_fen_ditton_their_phone
      - their_number_is_01223_311911_will
      - there_are_three_moderately_priced_restaurants
      - curry_prince_is_a_moderately_priced_restaurant
      - the_phone_number_is_01223_566388
      - yu_garden_s_address_is_529_newmarket_road
  chiquito:
    actions:
      - chiquito_restaurant_bar_is_located_at_2g
      - chiquito_restaurant_bar_is_a_mexican_restaurant
      - chiquito_restaurant_bar_serves_mexican_food
    triggers:
      - chiquito_restaurant_bar_is_located_at_2g
      - chiquito_restaurant_bar_is_a_mexican_restaurant
      - chiquito_restaurant_bar_serves_mexican_food
  hut:
    actions:
      - pizza_hut_cherry_hinton_is_in_the_south
      - pizza_hut_cherry_hinton_is_at_g4_cambridge
      - their_address_is_g4_cambridge_leisure_park
      - i_am_looking_for_a_moderately_priced_restaurant
      - would_you_prefer_italian_or_modern_european_food
      - nandos_s_address_is_cambridge_leisure_park
      - the_cow_pizza_kitchen_and_bar
      - the_cambridge_lodge_restaurant_serves_european
      - restaurant_alimentum_is_located_at_152_154_hills
      - the_river_bar_steakhouse_and_grill
      - darrys_cookhouse_and_wine_shop
      - the_address_is_cambridge_lodge_hotel_139
      - you_re_welcome_have_a_good_evening
      - their_address_is_quayside_off_bridge_street
    triggers:
      - pizza_hut_cherry_hinton_is_in_the_south
      - the_address_is_cambridge_lodge_hotel_139
      - the_cambridge_lodge_restaurant_serves_european
      - restaurant_alimentum_is_located_at_152_154_hills
      - pizza_hut_cherry_hinton_is_at_g4_cambridge
      - darrys_cookhouse_and_wine_shop
      - the_cow_pizza_kitchen_and_bar
      - the_river_bar_steakhouse_and_grill
      - would_you_prefer_italian_or_modern_european_food
      - nandos_s_address_is_cambridge_leisure_park
      - their_address_is_g4_cambridge_leisure_park
      - you_re_welcome_have_a_good_evening
      - their_address_is_quayside_off_bridge_street
  lucky:
    actions:
      - the_lucky_star_is_also_a_cheap_restaurant
      - the_lucky_star_is_located_at_cambridge_leisure
      - the_address_is_cambridge_leisure_park_clifton_2
      - nandos_is_a_cheap_restaurant_in_the_south
      - there_are_two_restaurants_serving_portuguese
      - nandos_is_located_in_the_south_area_address
      - nandos_is_a_portuguese_restaurant_in_the_south
      - the_phone_number_for_the_lucky_star
    triggers:
      - nandos_is_located_in_the_south_area_address
      - the_lucky_star_is_also_a_cheap_restaurant
      - nandos_is_a_cheap_restaurant_in_the_south
      - the_lucky_star_is_located_at_cambridge_leisure
      - nandos_is_a_portuguese_restaurant_in_the_south
      - the_address_is_cambridge_leisure_park_clifton_2
      - there_are_two_restaurants_serving_portuguese
      - the_phone_number_for_the_lucky_star
  binh:
    actions:
      - thanh_binh_is_a_vietnamese_restaurant
      - thanh_binh_s_address_is_17_magdalene_street
      - thanh_binh_serves_vietnamese_food_and_is_located
      - how_about_vietnamese_food
      - the_address_is_15_magdalene_street_city_centre
      - the_phone_number_is_01223_362456
    triggers:
      - thanh_binh_s_address_is_17_magdalene_street
      - thanh_binh_is_a_vietnamese_restaurant
      - the_address_is_15_magdalene_street_city_centre
      - the_phone_number_is_01223_362456
      - thanh_binh_serves_vietnamese_food_and_is_located
  nirala:
    actions:
      - the_phone_number_for_the_nirala_is_01223
      - the_golden_wok_is_in_the_north_part
      - the_nirala_is_a_moderately_priced_restaurant
      - there_are_two_moderately_priced_restaurants
      - golden_wok_is_a_moderately_priced_restaurant
      - the_golden_wok_is_located_at_191_histon
      - golden_wok_is_in_the_north_area
      - golden_wok_s_phone_number_is_01223_350688
    triggers:
      - the_golden_wok_is_located_at_191_histon
      - the_phone_number_for_the_nirala_is_01223
      - the_golden_wok_is_in_the_north_part
      - there_are_two_moderately_priced_restaurants
      - the_nirala_is_a_moderately_priced_restaurant
      - golden_wok_is_a_moderately_priced_restaurant
      - golden_wok_is_in_the_north_area
      - golden_wok_s_phone_number_is_01223_350688
  chop:
    actions:
      - saint_johns_chop_house_serves_british_food
      - prezzo_s_address_is_21_24_northampton_road
      - saint_johns_chop_house_is_a_british_restaurant
      - meghna_is_an_indian_restaurant_in_the_west
      - their_address_is_36_saint_andrews_street
      - the_address_is_3_34_saint_andrews_street
      - prezzo_is_a_moderately_priced_italian_restaurant
      - the_phone_number_for_meghna_is_01223_727410
    triggers:
      - meghna_is_an_indian_restaurant_in_the_west
      - the_phone_number_for_meghna_is_01223_727410
      - prezzo_s_address_is_21_24_northampton_road
      - saint_johns_chop_house_serves_british_food
      - their_address_is_36_saint_andrews_street
      - saint_johns_chop_house_is_a_british_restaurant
      - prezzo_is_a_moderately_priced_italian_restaurant
      - the_address_is_3_34_saint_andrews_street
rules:
  - rule: IF customer thank_you_goodbye THEN say thank_you_for_using_the_cambridge_restaurant
    support: 45
    probability: 0.1573
    alternatives:
      thank_you_goodbye_2: 0.1224
      goodbye_2: 0.1084
    source: compiled
    evidence:
      - camrest-train-7#3
      - camrest-train-11#4
      - camrest-train-12#4
  - rule: IF customer thank_you_goodbye, after the_phone_number_is_01223_566388 THEN say you_re_welcome_goodbye
    support: 21
    probability: 0.5913
    alternatives:
      you_re_welcome_have_a_good_evening: 0.184
    source: compiled
    evidence:
      - camrest-train-7#3
      - camrest-train-269#3
  - rule: IF customer thank_you_goodbye, after meghna_is_an_indian_restaurant_in_the_west THEN say goodbye_2
    support: 32
    probability: 0.3774
    alternatives:
      enjoy_your_meal: 0.1497
      have_a_good_evening: 0.1442
      you_re_welcome_good_bye: 0.1415
    source: compiled
    evidence:
      - camrest-train-11#4
  - rule: IF customer thank_you_goodbye, after curry_prince_is_an_indian_restaurant_2 THEN say have_a_nice_day
    support: 12
    probability: 0.3762
    alternatives:
      thank_you_goodbye_2: 0.3249
    source: compiled
    evidence:
      - camrest-train-12#4
  - rule: IF customer thank_you_goodbye, after thanh_binh_s_address_is_17_magdalene_street THEN say thank_you_goodbye_2
    support: 36
    probability: 0.1995
    alternatives:
      thank_you_for_using_the_cambridge_restaurant: 0.1967
      you_re_welcome_thank_you_for_calling_goodbye: 0.1464
      thank_you_and_good_bye: 0.1264
    source: compiled
    evidence:
      - camrest-train-13#3
      - camrest-train-247#3
      - camrest-val-490#2
  - rule: IF customer thank_you_goodbye, after the_phone_number_is_01223_312598_and_postcode THEN say thank_you_for_using_our_system_good_bye
    support: 46
    probability: 0.4995
    alternatives:
      you_re_welcome_goodbye: 0.2183
      thank_2: 0.1043
    source: compiled
    evidence:
      - camrest-train-15#3
  - rule: IF customer thank_you_goodbye, after their_address_is_529_newmarket_road_fen_ditton THEN say you_re_welcome_goodbye
    support: 23
    probability: 0.2767
    alternatives:
      thank_you_goodbye_2: 0.2081
      good_bye_2: 0.1541
      thank_you_for_using_the_cambridge_restaurant: 0.1422
    source: compiled
    evidence:
      - camrest-train-16#3
      - camrest-train-161#3
      - camrest-train-252#3
  - rule: IF customer thank_you_goodbye, after it_is_located_in_the_north_part THEN say goodbye_2
    support: 33
    probability: 0.3186
    alternatives:
      have_a_nice_day: 0.3089
      thank_you_goodbye_2: 0.2528
    source: compiled
    evidence:
      - camrest-train-19#6
      - camrest-train-88#3
      - camrest-train-242#5
  - rule: IF customer thank_you_goodbye, after little_seoul_is_located_at_108_regent_street THEN say have_a_nice_day
    support: 12
    probability: 0.2188
    alternatives:
      enjoy: 0.139
      thank_you_goodbye_2: 0.1179
      you_re_welcome_goodbye: 0.1166
    source: compiled
    evidence:
      - camrest-train-20#3
      - camrest-train-42#3
      - camrest-train-191#2
  - rule: IF customer thank_you_goodbye, after the_address_is_15_magdalene_street_city_centre THEN say thank_you_goodbye_2
    support: 37
    probability: 0.3198
    alternatives:
      thank_you_for_using_our_system: 0.2059
      goodbye_2: 0.154
      thank_2: 0.1183
    source: compiled
    evidence:
      - camrest-train-23#3
      - camrest-train-165#2
      - camrest-train-338#1
  - rule: IF customer thank_you_goodbye, after bangkok_city_is_located_in_24_green_street THEN say thank_you_for_using_our_system_good_bye
    support: 46
    probability: 0.2857
    alternatives:
      enjoy: 0.1444
      thank_you_and_have_a_great_day: 0.1235
      thank_you_goodbye_2: 0.1219
    source: compiled
    evidence:
      - camrest-train-25#2
      - camrest-train-154#2
      - camrest-train-280#2
  - rule: IF customer thank_you_goodbye, after da_vinci_pizzeria_is_located_at_20_milton THEN say thank_you_for_using_our_system_good_bye
    support: 46
    probability: 0.3368
    alternatives:
      enjoy_your_meal: 0.1401
      thank_you_goodbye_2: 0.1258
      goodbye_2: 0.1013
    source: compiled
    evidence:
      - camrest-train-26#3
      - camrest-train-31#1
      - camrest-train-36#2
  - rule: IF customer thank_you_goodbye, after the_address_is_cambridge_leisure_park_clifton THEN say you_re_welcome_goodbye
    support: 21
    probability: 0.3453
    alternatives:
      thank_you_goodbye_2: 0.1796
      thank_you_for_using_our_system_good_bye: 0.1794
      goodbye_2: 0.1712
    source: compiled
    evidence:
      - camrest-train-27#3
      - camrest-train-92#4
      - camrest-train-184#2
  - rule: IF customer thank_you_goodbye, after it_is_located_in_the_centre_part THEN say thank_you_and_good_bye
    support: 9
    probability: 0.3161
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.2473
      you_re_welcome: 0.2198
    source: compiled
    evidence:
      - camrest-train-29#2
      - camrest-val-518#6
  - rule: IF customer thank_you_goodbye, after yu_garden_s_address_is_529_newmarket_road THEN say goodbye_2
    support: 31
    probability: 0.4229
    alternatives:
      thank_you_for_using_the_cambridge_restaurant: 0.2324
      thank_you_and_good_bye: 0.2229
    source: compiled
    evidence:
      - camrest-train-33#3
      - camrest-train-43#3
      - camrest-train-383#3
  - rule: IF customer thank_you_goodbye, after their_phone_number_is_01223_368786_may THEN say thank_you_good_bye_2
    support: 15
    probability: 0.1628
    alternatives:
      have_a_nice_day: 0.1612
      you_re_welcome_have_a_good_day: 0.1531
      enjoy: 0.1301
    source: compiled
    evidence:
      - camrest-train-34#3
      - camrest-train-202#2
      - camrest-train-265#3
  - rule: IF customer thank_you_goodbye, after their_address_is_thompsons_lane_fen_ditton THEN say you_re_welcome_goodbye
    support: 21
    probability: 0.3361
    alternatives:
      thank_you_for_using_this_system_goodbye: 0.3354
    source: compiled
    evidence:
      - camrest-train-37#2
      - camrest-train-70#3
      - camrest-test-557#3
  - rule: IF customer thank_you_goodbye, after anatolia_is_in_the_moderate_price_range THEN say thank_you_and_have_a_great_day
    support: 14
    probability: 0.2804
    alternatives:
      thank_you_and_good_bye: 0.2637
      goodbye_2: 0.261
    source: compiled
    evidence:
      - camrest-train-44#3
      - camrest-train-107#5
      - camrest-train-207#5
  - rule: IF customer thank_you_goodbye, after sala_thong_is_an_expensive_restaurant_located THEN say thank_you_for_using_our_system_good_bye
    support: 45
    probability: 0.3851
    alternatives:
      enjoy_your_meal: 0.2238
      thank_you_and_good_bye: 0.1957
    source: compiled
    evidence:
      - camrest-train-51#3
      - camrest-train-186#5
      - camrest-val-498#3
  - rule: IF customer thank_you_goodbye, after the_cow_pizza_kitchen_and_bar THEN say thank_you_and_good_bye
    support: 9
    probability: 0.1812
    alternatives:
      goodbye_2: 0.1796
      have_a_nice_day: 0.174
      good_day: 0.1664
    source: compiled
    evidence:
      - camrest-train-54#3
      - camrest-train-401#4
      - camrest-val-532#4
  - rule: IF customer thank_you_goodbye, after da_vinci_pizzeria_is_in_the_north_part THEN say thank_you_goodbye_2
    support: 36
    probability: 0.3548
    alternatives:
      you_re_welcome_thank_you_for_calling_goodbye: 0.2422
      thank_you_and_have_a_great_day: 0.1486
      you_re_welcome_goodbye: 0.1419
    source: compiled
    evidence:
      - camrest-train-61#1
      - camrest-train-229#3
  - rule: IF customer thank_you_goodbye, after saint_johns_chop_house_is_a_british_restaurant THEN say thank_you_goodbye_2
    support: 35
    probability: 0.2552
    alternatives:
      you_re_welcome_goodbye: 0.2513
      thank_you_and_have_a_great_day: 0.1759
      thank_you_for_using_our_system_good_bye: 0.1716
    source: compiled
    evidence:
      - camrest-train-67#2
      - camrest-test-629#4
  - rule: IF customer thank_you_goodbye, after the_lucky_star_is_located_at_cambridge_leisure THEN say thank_you_for_choosing_our_system_good_bye
    support: 47
    probability: 0.3555
    alternatives:
      thank_you_goodbye_2: 0.1856
      enjoy_your_meal: 0.1244
      you_re_welcome_good_bye: 0.1212
    source: compiled
    evidence:
      - camrest-train-73#4
      - camrest-train-169#2
      - camrest-val-429#4
  - rule: IF customer thank_you_goodbye, after cote_is_located_on_bridge_street_city_centre THEN say you_re_welcome_goodbye
    support: 22
    probability: 0.1976
    alternatives:
      goodbye_2: 0.1882
      thank_you_for_using_the_cambridge_restaurant: 0.1385
      you_re_welcome_have_a_good_day: 0.1248
    source: compiled
    evidence:
      - camrest-train-77#2
      - camrest-train-98#3
      - camrest-train-404#3
  - rule: IF customer thank_you_goodbye, after the_address_is_14_16_bridge_street THEN say thank_you_for_choosing_our_system_good_bye
    support: 46
    probability: 0.2823
    alternatives:
      thank_you_goodbye_2: 0.1892
      you_are_welcome_goodbye: 0.1598
      you_re_welcome_goodbye: 0.1097
    source: compiled
    evidence:
      - camrest-train-82#3
      - camrest-train-157#4
      - camrest-train-382#3
  - rule: IF customer thank_you_goodbye, after anatolia_is_located_at_30_bridge_street_city THEN say you_re_welcome_goodbye
    support: 21
    probability: 0.3299
    alternatives:
      thank_you_goodbye_2: 0.2578
      thank_you_good_bye_2: 0.1606
    source: compiled
    evidence:
      - camrest-train-91#2
      - camrest-train-230#2
      - camrest-train-292#4
  - rule: IF customer thank_you_goodbye, after they_serve_italian_food THEN say thank_you_for_choosing_our_system_good_bye
    support: 46
    probability: 0.3836
    alternatives:
      goodbye_2: 0.1137
      you_re_welcome_good_bye: 0.1097
      my_pleasure_goodbye: 0.107
    source: compiled
    evidence:
      - camrest-train-93#3
      - camrest-train-139#5
      - camrest-train-284#5
  - rule: IF customer thank_you_goodbye, after prezzo_is_a_moderately_priced_italian_restaurant THEN say thank_you_goodbye_2
    support: 35
    probability: 0.3648
    alternatives:
      thank_you_good_bye_2: 0.348
      you_re_welcome_goodbye: 0.1877
    source: compiled
    evidence:
      - camrest-train-102#1
      - camrest-train-323#3
      - camrest-train-388#5
  - rule: IF customer thank_you_goodbye, after there_are_two_restaurants_serving_portuguese THEN say thank_you_goodbye_2
    support: 35
    probability: 0.4174
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.326
    source: compiled
    evidence:
      - camrest-train-105#2
  - rule: IF customer thank_you_goodbye, after their_number_is_01223_311911_will THEN say thank_you_have_a_nice_day
    support: 15
    probability: 0.3235
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.2133
      you_re_welcome: 0.125
      thank_you_good_bye_2: 0.1043
    source: compiled
    evidence:
      - camrest-train-109#2
  - rule: IF customer thank_you_goodbye, after grafton_hotel_619_newmarket_road_fen_ditton THEN say you_re_welcome_goodbye
    support: 22
    probability: 0.1989
    alternatives:
      thank_you_for_using_our_system: 0.1702
      have_a_nice_day: 0.131
      you_are_welcome_goodbye: 0.1216
    source: compiled
    evidence:
      - camrest-train-111#2
      - camrest-train-214#4
      - camrest-train-259#3
  - rule: IF customer thank_you_goodbye, after restaurant_alimentum_is_located_at_152_154_hills THEN say thank_you_goodbye_2
    support: 36
    probability: 0.2235
    alternatives:
      you_re_welcome_thank_you_for_calling_goodbye: 0.1567
      thank_you_and_have_a_great_day: 0.1506
      you_re_welcome_have_a_good_evening: 0.1325
    source: compiled
    evidence:
      - camrest-train-115#3
      - camrest-train-205#1
      - camrest-train-319#2
  - rule: IF customer thank_you_goodbye, after bloomsbury_restaurant_is_located_at_crowne_plaza THEN say thank_you_have_a_wonderful_day
    support: 14
    probability: 0.2837
    alternatives:
      you_re_welcome_good_bye: 0.2502
      thank_2: 0.1713
      you_re_welcome: 0.1113
    source: compiled
    evidence:
      - camrest-train-134#3
      - camrest-train-294#4
      - camrest-val-500#2
  - rule: IF customer thank_you_goodbye, after thank_2 THEN say thank_you_good_bye_2
    support: 15
    probability: 0.3053
    alternatives:
      thank_you_for_using_the_cambridge_restaurant_2: 0.1641
      goodbye_2: 0.1518
      good_day: 0.1415
    source: compiled
    evidence:
      - camrest-train-134#4
      - camrest-train-325#5
      - camrest-train-333#4
  - rule: IF customer thank_you_goodbye, after backstreet_bistro_is_at_2_sturton_street_city THEN say thank_you_for_using_the_cambridge_restaurant_3
    support: 5
    probability: 0.3262
    alternatives:
      goodbye_2: 0.2379
      thank_you_for_using_our_system_good_bye: 0.1667
      have_a_nice_day: 0.1466
    source: compiled
    evidence:
      - camrest-train-140#3
      - camrest-test-653#2
  - rule: IF customer thank_you_goodbye, after the_nirala_is_a_moderately_priced_restaurant THEN say thank_you_goodbye_2
    support: 35
    probability: 0.7159
    source: compiled
    evidence:
      - camrest-train-141#2
      - camrest-train-307#2
  - rule: IF customer thank_you_goodbye, after chiquito_restaurant_bar_is_located_at_2g THEN say you_re_welcome_good_bye
    support: 14
    probability: 0.2079
    alternatives:
      you_re_welcome_thank_you_for_calling_goodbye: 0.1694
      thank_you_goodbye_2: 0.1123
      goodbye_2: 0.1087
    source: compiled
    evidence:
      - camrest-train-148#2
      - camrest-train-210#3
      - camrest-train-246#2
  - rule: IF customer thank_you_goodbye, after the_royal_standard_is_located_at_290_mill THEN say thank_you_have_a_wonderful_day
    support: 15
    probability: 0.5159
    alternatives:
      goodbye_2: 0.284
    source: compiled
    evidence:
      - camrest-train-150#2
      - camrest-val-458#1
  - rule: IF customer thank_you_goodbye, after nandos_is_located_in_the_south_area_address THEN say you_re_welcome_goodbye
    support: 22
    probability: 0.1465
    alternatives:
      goodbye_2: 0.1399
      thank_you_and_have_a_great_day: 0.1066
      thank_you_for_using_our_system_good_bye: 0.1054
    source: compiled
    evidence:
      - camrest-train-153#2
      - camrest-train-315#1
      - camrest-train-364#3
  - rule: IF customer thank_you_goodbye, after their_postcode THEN say thank_you_goodbye_2
    support: 37
    probability: 0.3142
    alternatives:
      thank_you_good_bye_2: 0.2271
      you_re_welcome_thank_you_for_calling_goodbye: 0.1857
      you_re_welcome_goodbye: 0.1616
    source: compiled
    evidence:
      - camrest-train-156#4
      - camrest-val-457#4
      - camrest-test-660#2
  - rule: IF customer thank_you_goodbye, after the_phone_number_for_the_nirala_is_01223 THEN say enjoy_your_meal
    support: 13
    probability: 0.2044
    alternatives:
      goodbye_2: 0.202
      thank_you_for_using_our_system_good_bye: 0.1916
      thank_you_for_using_the_cambridge_restaurant_3: 0.1047
    source: compiled
    evidence:
      - camrest-train-160#4
      - camrest-val-449#4
      - camrest-test-603#4
  - rule: IF customer thank_you_goodbye, after the_address_for_saigon_city_is_169_high THEN say thank_you_for_using_the_cambridge_restaurant_3
    support: 5
    probability: 0.2472
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.2142
      you_re_welcome_thank_you_for_calling_goodbye: 0.205
      thank_you_and_good_bye: 0.1869
    source: compiled
    evidence:
      - camrest-train-173#3
      - camrest-train-225#3
      - camrest-test-619#3
  - rule: IF customer thank_you_goodbye, after ali_baba_is_a_lebanese_restaurant THEN say you_re_welcome
    support: 8
    probability: 0.3682
    alternatives:
      the_phone_number_is_01223_244955: 0.106
    source: compiled
    evidence:
      - camrest-train-179#1
  - rule: IF customer thank_you_goodbye, after you_re_welcome THEN say goodbye_2
    support: 32
    probability: 0.4451
    alternatives:
      thank_you_goodbye_2: 0.2916
    source: compiled
    evidence:
      - camrest-train-179#2
      - camrest-train-274#4
  - rule: IF customer thank_you_goodbye, after you_re_welcome_enjoy_your_food THEN say thank_you_for_choosing_our_system_good_bye
    support: 45
    probability: 0.7252
    source: compiled
    evidence:
      - camrest-train-182#4
      - camrest-test-661#3
  - rule: IF customer thank_you_goodbye, after they_are_in_the_cheap_price_range THEN say you_re_welcome_thank_you_for_calling_goodbye
    support: 12
    probability: 0.3183
    alternatives:
      thank_you_for_choosing_our_system_good_bye: 0.2977
      thank_you_and_good_bye: 0.2017
    source: compiled
    evidence:
      - camrest-train-185#6
      - camrest-val-423#5
  - rule: IF customer thank_you_goodbye, after it_s_address_is_victoria_avenue_chesterton THEN say thank_you_goodbye_2
    support: 36
    probability: 0.2342
    alternatives:
      thank_you_for_using_the_cambridge_restaurant_3: 0.1992
      good_bye_2: 0.1266
      enjoy: 0.114
    source: compiled
    evidence:
      - camrest-train-188#4
      - camrest-train-324#5
      - camrest-val-406#4
  - rule: IF customer thank_you_goodbye, after thank_you_and_have_a_great_day THEN say goodbye_2
    support: 31
    probability: 0.3831
    alternatives:
      good_bye_2: 0.1866
      thank_2: 0.1474
    source: compiled
    evidence:
      - camrest-train-194#5
  - rule: IF customer thank_you_goodbye, after you_are_welcome_goodbye THEN say you_are_welcome_goodbye
    support: 5
    probability: 0.4665
    source: compiled
    evidence:
      - camrest-train-196#6
  - rule: IF customer thank_you_goodbye, after prezzo_s_address_is_21_24_northampton_road THEN say thank_you_for_using_our_system_good_bye
    support: 47
    probability: 0.376
    alternatives:
      thank_you_goodbye_2: 0.1858
      enjoy_your_meal: 0.1753
      saint_johns_chop_house_serves_british_food: 0.1186
    source: compiled
    evidence:
      - camrest-train-208#3
      - camrest-val-441#4
      - camrest-test-625#5
  - rule: IF customer thank_you_goodbye, after the_gardenia_is_located_at_2_rose_crescent THEN say thank_you_for_using_this_system_goodbye
    support: 47
    probability: 0.3275
    alternatives:
      good_bye_2: 0.1858
      you_re_welcome_goodbye: 0.1767
      you_re_welcome_good_bye: 0.1577
    source: compiled
    evidence:
      - camrest-train-220#2
      - camrest-train-267#3
      - camrest-val-484#3
  - rule: IF customer thank_you_goodbye, after frankie_and_bennys_is_an_expensive_italian THEN say good_bye_2
    support: 7
    probability: 0.4135
    source: compiled
    evidence:
      - camrest-train-222#3
  - rule: IF customer thank_you_goodbye, after cote_is_a_french_restaurant_in_the_city THEN say goodbye_2
    support: 31
    probability: 0.3251
    alternatives:
      you_re_welcome_goodbye: 0.2473
      you_re_welcome_have_a_good_day: 0.2007
    source: compiled
    evidence:
      - camrest-train-248#3
  - rule: IF customer thank_you_goodbye, after their_address_is_36_saint_andrews_street THEN say goodbye_2
    support: 32
    probability: 0.2804
    alternatives:
      you_re_welcome: 0.1458
      thank_you_for_using_our_system_good_bye: 0.1133
      you_re_welcome_goodbye: 0.1109
    source: compiled
    evidence:
      - camrest-train-264#1
      - camrest-train-345#2
  - rule: IF customer thank_you_goodbye, after the_address_is_40428_king_street_city_centre THEN say thank_you_for_using_our_system
    support: 5
    probability: 0.3046
    alternatives:
      you_re_welcome_thank_you_for_calling_goodbye: 0.2482
      you_re_welcome: 0.1632
      thank_you_for_using_our_system_good_bye: 0.1563
    source: compiled
    evidence:
      - camrest-train-270#3
      - camrest-val-508#4
      - camrest-val-516#1
  - rule: IF customer thank_you_goodbye, after the_address_is_cambridge_lodge_hotel_139 THEN say thank_you_have_a_nice_day
    support: 15
    probability: 0.1766
    alternatives:
      thank_you_goodbye_2: 0.1696
      you_re_welcome_thank_you_for_calling_goodbye: 0.1269
      you_re_welcome_goodbye: 0.1205
    source: compiled
    evidence:
      - camrest-train-289#5
      - camrest-train-347#4
      - camrest-val-445#6
  - rule: IF customer thank_you_goodbye, after the_cambridge_lodge_restaurant_is_located THEN say have_a_great_day_and_enjoy_your_food
    support: 3
    probability: 0.3267
    alternatives:
      thank_you_for_using_the_cambridge_restaurant: 0.3081
      thank_you_and_have_a_great_day: 0.1645
    source: compiled
    evidence:
      - camrest-train-295#4
      - camrest-train-381#2
      - camrest-val-420#4
  - rule: IF customer thank_you_goodbye, after pizza_hut_cherry_hinton_is_at_g4_cambridge THEN say thank_you_goodbye_2
    support: 35
    probability: 0.3295
    alternatives:
      thank_you_have_a_wonderful_day: 0.174
      thank_you_and_good_bye: 0.1652
      have_a_nice_day: 0.1587
    source: compiled
    evidence:
      - camrest-train-303#2
      - camrest-val-451#2
      - camrest-test-567#4
  - rule: IF customer thank_you_goodbye, after gourmet_burger_kitchen_is_a_restaurant_serving THEN say thank_you_for_using_the_cambridge_restaurant_3
    support: 5
    probability: 0.3745
    alternatives:
      you_re_welcome_good_bye: 0.255
      thank_you_for_using_our_system_good_bye: 0.1998
    source: compiled
    evidence:
      - camrest-train-309#1
      - camrest-val-529#2
  - rule: IF customer thank_you_goodbye, after royal_spice_is_an_indian_restaurant THEN say you_re_welcome_good_bye
    support: 14
    probability: 0.3674
    alternatives:
      thank_you_and_good_bye: 0.3028
    source: compiled
    evidence:
      - camrest-train-314#2
  - rule: IF customer thank_you_goodbye, after thanh_binh_is_a_vietnamese_restaurant THEN say goodbye_2
    support: 31
    probability: 0.3603
    alternatives:
      have_a_good_evening: 0.3448
    source: compiled
    evidence:
      - camrest-train-317#1
      - camrest-val-510#3
  - rule: IF customer thank_you_goodbye, after the_postcode THEN say thank_you_good_bye_2
    support: 15
    probability: 0.1756
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.1546
      goodbye_2: 0.1202
      thank_you_for_using_our_system: 0.1097
    source: compiled
    evidence:
      - camrest-train-325#4
      - camrest-train-335#4
      - camrest-train-341#4
  - rule: IF customer thank_you_goodbye, after there_are_three_restaurants_serving_turkish_food THEN say thank_you_for_using_the_cambridge_restaurant_2
    support: 45
    probability: 0.5578
    source: compiled
    evidence:
      - camrest-train-363#5
  - rule: IF customer thank_you_goodbye, after curry_prince_is_located_at_451_newmarket_road THEN say thank_you_goodbye_2
    support: 37
    probability: 0.1762
    alternatives:
      goodbye_2: 0.168
      you_re_welcome_thank_you_for_calling_goodbye: 0.1057
      thank_you_have_a_nice_day: 0.1027
    source: compiled
    evidence:
      - camrest-train-365#6
      - camrest-val-422#4
      - camrest-val-452#4
  - rule: IF customer thank_you_goodbye, after their_number_is_01223_400170_is_there_anything THEN say thank_you_for_using_our_system_good_bye
    support: 46
    probability: 0.408
    alternatives:
      you_re_welcome: 0.1793
    source: compiled
    evidence:
      - camrest-train-371#2
      - camrest-train-387#5
      - camrest-val-512#2
  - rule: IF customer thank_you_goodbye, after thank_you_for_using_our_system_good_bye THEN say thank_you_for_using_our_system
    support: 5
    probability: 0.3576
    alternatives:
      goodbye_2: 0.3184
      have_a_nice_day: 0.1609
    source: compiled
    evidence:
      - camrest-train-393#3
  - rule: IF customer thank_you_goodbye, after you_re_welcome_goodbye THEN say good_day
    support: 2
    probability: 0.2502
    alternatives:
      good_bye_2: 0.2265
      enjoy_your_meal: 0.1777
    source: compiled
    evidence:
      - camrest-val-418#2
  - rule: IF customer thank_you_goodbye, after thank_you_for_using_this_system_goodbye THEN say goodbye_2
    support: 31
    probability: 0.3584
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.2884
      thank_2: 0.1349
    source: compiled
    evidence:
      - camrest-val-443#5
  - rule: IF customer thank_you_goodbye, after the_phone_number_is_01223_362456 THEN say have_a_nice_day
    support: 12
    probability: 0.249
    alternatives:
      my_pleasure_goodbye: 0.2368
      thank_you_goodbye_2: 0.1887
      thank_you_for_using_our_system_good_bye: 0.1884
    source: compiled
    evidence:
      - camrest-val-455#2
      - camrest-val-488#3
  - rule: IF customer thank_you_goodbye, after the_phone_number_for_kymmoy_is_01223_311911 THEN say you_re_welcome_thank_you_for_calling_goodbye
    support: 13
    probability: 0.4715
    alternatives:
      enjoy_your_meal: 0.2476
      good_bye_2: 0.107
    source: compiled
    evidence:
      - camrest-val-466#3
      - camrest-val-509#4
  - rule: IF customer thank_you_goodbye, after their_address_is_quayside_off_bridge_street THEN say enjoy_your_meal
    support: 12
    probability: 0.267
    alternatives:
      you_re_welcome_good_bye: 0.1664
      my_pleasure_goodbye: 0.1578
      you_re_welcome_have_a_good_evening: 0.1578
    source: compiled
    evidence:
      - camrest-val-477#3
  - rule: IF customer thank_you_goodbye, after the_missing_sock_fits_your_criteria THEN say good_bye_2
    support: 7
    probability: 0.2456
    alternatives:
      you_re_welcome: 0.2341
      thank_2: 0.2102
    source: compiled
    evidence:
      - camrest-val-480#1
      - camrest-test-569#1
      - camrest-test-575#1
  - rule: IF customer thank_you_goodbye, after saint_johns_chop_house_serves_british_food THEN say thank_you_for_using_this_system_goodbye
    support: 45
    probability: 0.5624
    source: compiled
    evidence:
      - camrest-val-485#3
  - rule: IF customer thank_you_goodbye, after da_vinci_pizzeria_serves_italian_food THEN say enjoy
    support: 4
    probability: 0.4569
    alternatives:
      you_re_welcome_goodbye: 0.2639
    source: compiled
    evidence:
      - camrest-val-495#1
  - rule: IF customer thank_you_goodbye, after the_address_is_regent_street_city_centre THEN say enjoy_your_meal
    support: 12
    probability: 0.275
    alternatives:
      thank_you_goodbye_2: 0.2028
      thank_2: 0.1835
      you_re_welcome_good_bye: 0.174
    source: compiled
    evidence:
      - camrest-val-524#3
  - rule: IF customer thank_you_goodbye, after the_address_is_hotel_felix_whitehouse_lane THEN say you_re_welcome_goodbye
    support: 21
    probability: 0.2841
    alternatives:
      goodbye_2: 0.2732
      thank_you_good_bye_2: 0.2666
    source: compiled
    evidence:
      - camrest-val-525#5
      - camrest-test-545#5
      - camrest-test-555#3
  - rule: IF customer thank_you_goodbye, after thank_you_good_bye_2 THEN say thank_you_goodbye_2
    support: 35
    probability: 0.2849
    alternatives:
      you_re_welcome: 0.1944
      goodbye_2: 0.1867
      enjoy_your_meal: 0.183
    source: compiled
    evidence:
      - camrest-val-526#2
      - camrest-test-548#4
  - rule: IF customer thank_you_goodbye, after i_am_sorry_there_is_no_restaurant_serving THEN say you_are_welcome_goodbye
    support: 5
    probability: 0.4611
    source: compiled
    evidence:
      - camrest-test-583#1
  - rule: IF customer thank_you_goodbye, after the_river_bar_steakhouse_and_grill THEN say you_re_welcome
    support: 8
    probability: 0.3997
    source: compiled
    evidence:
      - camrest-test-638#3
  - rule: IF customer thank_you_goodbye, after pizza_hut_cherry_hinton_is_in_the_south THEN say goodbye_2
    support: 31
    probability: 0.5261
    source: compiled
    evidence:
      - camrest-test-643#2
  - rule: IF customer thank_you_goodbye, after peking_restaurant_is_a_chinese_food_restaurant THEN say thank_you_have_a_wonderful_day
    support: 14
    probability: 0.2233
    alternatives:
      thank_you_goodbye_2: 0.1293
      you_re_welcome_goodbye: 0.1264
      thank_you_and_good_bye: 0.1215
    source: compiled
    evidence:
      - camrest-test-649#1
  - rule: IF customer i_don_t_care THEN say chiquito_restaurant_bar_is_a_mexican_restaurant
    support: 6
    probability: 0.1132
    source: compiled
    evidence:
      - camrest-train-0#1
      - camrest-train-7#1
      - camrest-train-19#1
  - rule: IF customer i_don_t_care, after there_are_several_chinese_restaurants_in_town THEN say the_phone_number_for_dojo_noodle_bar
    support: 2
    probability: 0.1591
    alternatives:
      the_golden_wok_is_in_the_north_part: 0.1502
      graffiti_is_an_expensive_british_restaurant: 0.1415
      the_grafton_hotel_restaurant_serves_british_food: 0.1058
    source: compiled
    evidence:
      - camrest-train-28#2
      - camrest-train-186#1
      - camrest-val-460#3
  - rule: IF customer i_don_t_care, after anatolia_is_in_the_moderate_price_range THEN say the_phone_number_is_01223_244955
    support: 4
    probability: 0.4254
    source: compiled
    evidence:
      - camrest-train-44#1
  - rule: IF customer i_don_t_care, after what_is_the_price_range_you_would_prefer THEN say bangkok_city_serves_thai_food_in_the_centre
    support: 3
    probability: 0.2664
    alternatives:
      i_m_sorry_there_are_no_restaurants: 0.174
      the_postcode: 0.1416
    source: compiled
    evidence:
      - camrest-train-45#1
      - camrest-train-405#1
      - camrest-test-598#2
  - rule: IF customer i_don_t_care, after restaurant_two_two_serves_french_food THEN say restaurant_two_two_s_address_is_22_chesterton
    support: 7
    probability: 0.8577
    source: compiled
    evidence:
      - camrest-train-52#3
  - rule: IF customer i_don_t_care, after there_are_two_moderately_priced_restaurants THEN say bloomsbury_restaurant_is_an_international
    support: 3
    probability: 0.3925
    alternatives:
      the_golden_wok_is_in_the_north_part: 0.1426
      the_golden_wok_is_located_at_191_histon: 0.1327
    source: compiled
    evidence:
      - camrest-train-78#2
  - rule: IF customer i_don_t_care, after do_you_have_a_preference_on_the_price THEN say the_cambridge_lodge_restaurant_is_located
    support: 4
    probability: 0.1933
    alternatives:
      darrys_cookhouse_and_wine_shop: 0.1729
      curry_prince_is_an_indian_restaurant_2: 0.1683
      restaurant_two_two_s_address_is_22_chesterton: 0.1208
    source: compiled
    evidence:
      - camrest-train-84#2
      - camrest-train-84#3
      - camrest-train-213#1
  - rule: IF customer i_don_t_care, after what_type_of_food_are_you_looking THEN say the_grafton_hotel_restaurant_serves_british_food
    support: 4
    probability: 0.1899
    alternatives:
      chiquito_restaurant_bar_is_a_mexican_restaurant: 0.1401
      what_price_range_are_you_looking: 0.136
    source: compiled
    evidence:
      - camrest-train-86#1
      - camrest-train-139#1
      - camrest-train-234#1
  - rule: IF customer i_don_t_care, after what_price_range_are_you_looking THEN say la_raza_is_a_spanish_restaurant
    support: 3
    probability: 0.2069
    alternatives:
      sitar_tandoori_is_an_expensive_indian_restaurant: 0.1882
      there_are_no_danish_restaurants_in_the_south: 0.1762
      the_golden_wok_is_in_the_north_part: 0.1145
    source: compiled
    evidence:
      - camrest-train-190#1
      - camrest-train-192#2
      - camrest-test-602#1
  - rule: IF customer i_don_t_care, after bangkok_city_serves_thai_food_in_the_centre THEN say bangkok_city_serves_thai_food_in_the_centre
    support: 5
    probability: 0.7215
    source: compiled
    evidence:
      - camrest-train-196#2
  - rule: IF customer i_don_t_care, after there_are_no_restaurants_matching_your_request THEN say frankie_and_bennys_is_an_expensive_italian
    support: 2
    probability: 0.2566
    alternatives:
      the_phone_number_for_dojo_noodle_bar: 0.1197
      sitar_tandoori_is_an_expensive_indian_restaurant: 0.1038
    source: compiled
    evidence:
      - camrest-train-285#1
  - rule: IF customer i_don_t_care, after which_area_would THEN say bloomsbury_restaurant_is_an_international
    support: 3
    probability: 0.3863
    alternatives:
      there_are_two_restaurants_serving_portuguese: 0.1797
      i_am_sorry_there_is_no_restaurant_serving: 0.1211
    source: compiled
    evidence:
      - camrest-train-294#2
  - rule: IF customer i_don_t_care, after what_area_would THEN say the_cambridge_lodge_restaurant_is_located
    support: 3
    probability: 0.325
    alternatives:
      i_am_sorry_there_is_no_restaurant_serving: 0.1824
      the_golden_wok_is_in_the_north_part: 0.1143
    source: compiled
    evidence:
      - camrest-train-295#2
      - camrest-train-367#1
  - rule: IF customer i_don_t_care, after there_are_three_moderately_priced_restaurants THEN say they_serve_italian_food
    support: 3
    probability: 0.238
    alternatives:
      curry_prince_is_an_indian_restaurant: 0.1904
      there_is_pizza_hut_fen_ditton_their_phone: 0.1738
    source: compiled
    evidence:
      - camrest-train-322#1
      - camrest-train-351#1
      - camrest-train-379#2
  - rule: IF customer i_don_t_care, topic bangkok THEN say bangkok_city_serves_thai_food_in_the_centre
    support: 11
    probability: 0.6833
    alternatives:
      bangkok_city_is_located_in_24_green_street: 0.1868
      sala_thong_is_an_expensive_restaurant_located: 0.1299
    source: compiled
    evidence:
      - camrest-train-48#1
      - camrest-train-196#2
      - camrest-test-598#2
  - rule: IF customer i_don_t_care, topic curry THEN say the_grafton_hotel_restaurant_serves_british_food
    support: 18
    probability: 0.1082
    source: compiled
    evidence:
      - camrest-train-7#1
      - camrest-train-59#2
      - camrest-train-86#1
  - rule: IF customer thank_you_good_bye THEN say thank_you_good_bye_2
    support: 9
    probability: 0.1552
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.1379
      you_re_welcome_goodbye: 0.1379
      thank_you_goodbye_2: 0.1207
    source: compiled
    evidence:
      - camrest-train-3#3
      - camrest-train-5#3
      - camrest-train-10#5
  - rule: IF customer thank_you_good_bye, after their_phone_number_is_01223_302010 THEN say thank_you_goodbye_2
    support: 9
    probability: 0.2828
    alternatives:
      you_re_welcome_goodbye: 0.2175
      thank_you_good_bye_2: 0.1927
    source: compiled
    evidence:
      - camrest-train-3#3
      - camrest-train-203#2
  - rule: IF customer thank_you_good_bye, after the_phone_number_for_dojo_noodle_bar THEN say good_bye_2
    support: 4
    probability: 0.2623
    alternatives:
      you_re_welcome_goodbye: 0.1892
      thank_you_for_using_our_system_good_bye: 0.1676
      enjoy_your_meal: 0.116
    source: compiled
    evidence:
      - camrest-train-5#3
  - rule: IF customer thank_you_good_bye, after the_address_is_14_16_bridge_street THEN say you_re_welcome_goodbye
    support: 8
    probability: 0.289
    alternatives:
      you_are_welcome_goodbye: 0.2349
      thank_you_for_using_our_system_good_bye: 0.1754
      thank_you_goodbye_2: 0.1075
    source: compiled
    evidence:
      - camrest-train-14#3
  - rule: IF customer thank_you_good_bye, after you_re_welcome_good_bye THEN say thank_you_goodbye_2
    support: 9
    probability: 0.3608
    alternatives:
      good_bye_2: 0.3216
      enjoy_your_meal: 0.1113
    source: compiled
    evidence:
      - camrest-train-38#3
  - rule: IF customer thank_you_good_bye, after their_address_is_36_saint_andrews_street THEN say you_are_welcome_goodbye
    support: 3
    probability: 0.2874
    alternatives:
      you_re_welcome_goodbye: 0.2544
      you_re_welcome_have_a_good_day: 0.1535
    source: compiled
    evidence:
      - camrest-train-56#2
      - camrest-train-60#4
      - camrest-val-492#2
  - rule: IF customer thank_you_good_bye, after the_address_is_regent_street_city_centre THEN say thank_2
    support: 7
    probability: 0.5265
    alternatives:
      enjoy_your_meal: 0.1472
      thank_you_goodbye_2: 0.1302
    source: compiled
    evidence:
      - camrest-train-57#2
  - rule: IF customer thank_you_good_bye, after the_phone_number_is_01223_362456 THEN say thank_you_goodbye_2
    support: 7
    probability: 0.3711
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.2495
      have_a_nice_day: 0.1057
    source: compiled
    evidence:
      - camrest-train-100#3
  - rule: IF customer thank_you_good_bye, after it_s_address_is_victoria_avenue_chesterton THEN say you_re_welcome_goodbye
    support: 8
    probability: 0.2642
    alternatives:
      thank_you_goodbye_2: 0.1759
      thank_2: 0.1624
      good_bye_2: 0.157
    source: compiled
    evidence:
      - camrest-train-104#2
  - rule: IF customer thank_you_good_bye, after thank_you_for_using_this_system_goodbye THEN say thank_2
    support: 6
    probability: 0.4855
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.2034
      goodbye_2: 0.1049
    source: compiled
    evidence:
      - camrest-train-119#3
  - rule: IF customer thank_you_good_bye, after da_vinci_pizzeria_is_located_at_20_milton THEN say thank_you_goodbye_2
    support: 9
    probability: 0.2047
    alternatives:
      enjoy_your_meal: 0.1797
      you_re_welcome_goodbye: 0.1629
      thank_you_for_using_our_system_good_bye: 0.1453
    source: compiled
    evidence:
      - camrest-train-198#3
      - camrest-train-296#3
      - camrest-train-394#3
  - rule: IF customer thank_you_good_bye, after their_number_is_01223_311911_will THEN say thank_you_and_have_a_great_day
    support: 4
    probability: 0.295
    alternatives:
      thank_you_good_bye_2: 0.2534
      thank_2: 0.1653
      thank_you_for_using_our_system_good_bye: 0.1562
    source: compiled
    evidence:
      - camrest-train-223#3
  - rule: IF customer thank_you_good_bye, after their_address_is_529_newmarket_road_fen_ditton THEN say you_re_welcome_goodbye
    support: 10
    probability: 0.4278
    alternatives:
      good_bye_2: 0.2101
      thank_you_goodbye_2: 0.1203
      thank_2: 0.1111
    source: compiled
    evidence:
      - camrest-train-233#3
  - rule: IF customer thank_you_good_bye, after bangkok_city_is_located_in_24_green_street THEN say thank_you_for_using_our_system_goodbye
    support: 10
    probability: 0.3464
    alternatives:
      you_are_welcome_goodbye: 0.2353
      thank_you_and_have_a_great_day: 0.1177
      thank_you_goodbye_2: 0.1076
    source: compiled
    evidence:
      - camrest-train-239#2
  - rule: IF customer thank_you_good_bye, after their_address_is_quayside_off_bridge_street THEN say you_re_welcome_have_a_good_evening
    support: 2
    probability: 0.5633
    alternatives:
      enjoy_your_meal: 0.1335
      you_re_welcome_enjoy_your_food: 0.1014
    source: compiled
    evidence:
      - camrest-train-271#2
  - rule: IF customer thank_you_good_bye, after thanh_binh_s_address_is_17_magdalene_street THEN say you_are_welcome_goodbye
    support: 3
    probability: 0.2599
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.2152
      thank_you_goodbye_2: 0.1511
      thank_you_and_goodbye_2: 0.1025
    source: compiled
    evidence:
      - camrest-train-272#4
      - camrest-test-616#3
  - rule: IF customer thank_you_good_bye, after the_phone_number_for_the_nirala_is_01223 THEN say enjoy_your_meal
    support: 4
    probability: 0.3145
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.2408
      you_re_very_welcome_good_bye: 0.1148
    source: compiled
    evidence:
      - camrest-train-366#2
  - rule: IF customer thank_you_good_bye, after yu_garden_is_a_chinese_restaurant THEN say thank_2
    support: 6
    probability: 0.605
    source: compiled
    evidence:
      - camrest-val-428#3
  - rule: IF customer thank_you_good_bye, after the_golden_wok_is_located_at_191_histon THEN say you_re_welcome_goodbye
    support: 9
    probability: 0.2825
    alternatives:
      good_bye_2: 0.1739
      thank_you_good_bye_2: 0.1538
      you_re_welcome_good_bye: 0.1467
    source: compiled
    evidence:
      - camrest-val-437#2
      - camrest-val-527#2
      - camrest-test-604#1
  - rule: IF customer thank_you_good_bye, after it_is_located_in_the_north_part THEN say thank_2
    support: 6
    probability: 0.3291
    alternatives:
      thank_you_goodbye_2: 0.2579
      goodbye_2: 0.1743
      have_a_nice_day: 0.1014
    source: compiled
    evidence:
      - camrest-val-474#6
  - rule: IF customer thank_you_good_bye, after thank_you_and_have_a_great_day THEN say good_bye_2
    support: 4
    probability: 0.4049
    alternatives:
      thank_2: 0.3249
    source: compiled
    evidence:
      - camrest-val-483#6
  - rule: IF customer thank_you_good_bye, after peking_restaurant_is_a_chinese_food_restaurant THEN say enjoy_your_meal
    support: 3
    probability: 0.1939
    alternatives:
      you_re_welcome_goodbye: 0.168
      thank_2: 0.1575
      you_re_very_welcome_good_bye: 0.1032
    source: compiled
    evidence:
      - camrest-val-503#4
  - rule: IF customer thank_you_good_bye, after it_is_located_in_the_centre_part THEN say thank_you_for_using_this_system_goodbye
    support: 8
    probability: 0.3935
    alternatives:
      thank_you_and_good_bye: 0.1801
    source: compiled
    evidence:
      - camrest-val-521#4
  - rule: IF customer thank_you_good_bye, after gourmet_burger_kitchen_is_a_restaurant_serving THEN say thank_you_for_using_the_cambridge_restaurant
    support: 8
    probability: 0.3942
    alternatives:
      you_re_welcome_good_bye: 0.2108
    source: compiled
    evidence:
      - camrest-test-580#4
  - rule: IF customer thank_you_good_bye, after i_have_found_two_they_are_da_vinci THEN say thank_2
    support: 6
    probability: 0.6174
    source: compiled
    evidence:
      - camrest-test-590#3
  - rule: IF customer thank_you_good_bye, after da_vinci_pizzeria_is_in_the_north_part THEN say you_re_welcome_goodbye
    support: 8
    probability: 0.3613
    alternatives:
      thank_you_goodbye_2: 0.2744
      thank_you_and_have_a_great_day: 0.1604
    source: compiled
    evidence:
      - camrest-test-614#3
  - rule: IF customer thank_you_good_bye, after the_phone_number_is_01223_312598_and_postcode THEN say thank_2
    support: 6
    probability: 0.3219
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.3088
      you_re_welcome_goodbye: 0.2546
    source: compiled
    evidence:
      - camrest-test-635#3
      - camrest-test-664#5
  - rule: IF customer thank_you_good_bye, after golden_wok_s_phone_number_is_01223_350688 THEN say thank_you_for_using_the_cambridge_restaurant
    support: 8
    probability: 0.3528
    alternatives:
      enjoy_your_meal: 0.3323
    source: compiled
    evidence:
      - camrest-test-657#3
  - rule: IF customer is_there_anything_else THEN say the_lucky_star_is_also_a_cheap_restaurant
    support: 4
    probability: 0.1818
    alternatives:
      the_grafton_hotel_restaurant_serves_british_food: 0.1364
      the_nirala_is_a_moderately_priced_restaurant: 0.1364
    source: compiled
    evidence:
      - camrest-train-26#1
      - camrest-train-65#1
      - camrest-train-69#2
  - rule: IF customer is_there_anything_else, after there_is_restaurant_alimentum_which_is_a_modern THEN say pizza_hut_cherry_hinton_is_at_g4_cambridge
    support: 2
    probability: 0.4967
    alternatives:
      peking_restaurant_is_a_chinese_food_restaurant: 0.2216
    source: compiled
    evidence:
      - camrest-train-69#2
  - rule: IF customer is_there_anything_else, after chiquito_restaurant_bar_is_a_mexican_restaurant THEN say peking_restaurant_is_a_chinese_food_restaurant
    support: 3
    probability: 0.3016
    alternatives:
      the_lucky_star_is_also_a_cheap_restaurant: 0.234
      the_lucky_star_serves_chinese_food_is_located: 0.1925
      there_are_two_portuguese_restaurants_would: 0.1589
    source: compiled
    evidence:
      - camrest-train-73#2
      - camrest-val-448#1
  - rule: IF customer is_there_anything_else, after grafton_hotel_619_newmarket_road_fen_ditton THEN say the_grafton_hotel_restaurant_serves_british_food
    support: 3
    probability: 0.5777
    source: compiled
    evidence:
      - camrest-train-75#2
  - rule: IF customer is_there_anything_else, after la_mimosa_is_an_expensive_mediterranean THEN say their_number_is_01223_311911_will
    support: 2
    probability: 0.502
    alternatives:
      la_mimosa_is_an_expensive_mediterranean: 0.2944
    source: compiled
    evidence:
      - camrest-train-109#1
      - camrest-train-258#1
  - rule: IF customer is_there_anything_else, after the_phone_number_for_dojo_noodle_bar THEN say enjoy_your_meal
    support: 2
    probability: 0.4379
    source: compiled
    evidence:
      - camrest-train-128#3
  - rule: IF customer is_there_anything_else, after da_vinci_pizzeria_serves_italian_food THEN say royal_spice_is_an_indian_restaurant
    support: 3
    probability: 0.6236
    alternatives:
      the_golden_wok_is_in_the_north_part: 0.1612
    source: compiled
    evidence:
      - camrest-train-188#1
      - camrest-train-310#1
  - rule: IF customer is_there_anything_else, after the_golden_wok_is_in_the_north_part THEN say the_nirala_is_a_moderately_priced_restaurant
    support: 5
    probability: 0.6359
    alternatives:
      royal_spice_is_an_indian_restaurant: 0.1362
      restaurant_two_two_serves_french_food: 0.102
    source: compiled
    evidence:
      - camrest-train-188#2
      - camrest-val-449#2
      - camrest-test-612#1
  - rule: IF customer is_there_anything_else, after royal_spice_is_an_indian_restaurant THEN say da_vinci_pizzeria_serves_italian_food
    support: 4
    probability: 0.5745
    alternatives:
      royal_spice_is_an_indian_restaurant: 0.2492
    source: compiled
    evidence:
      - camrest-train-198#1
  - rule: IF customer is_there_anything_else, after what_type_of_food_would THEN say the_grafton_hotel_restaurant_serves_british_food
    support: 3
    probability: 0.3006
    alternatives:
      unfortunately_there_are_no_persian_restaurants: 0.1877
      i_have_found_two_they_are_da_vinci: 0.1674
    source: compiled
    evidence:
      - camrest-train-260#2
  - rule: IF customer is_there_anything_else, after meghna_is_an_indian_restaurant_in_the_west THEN say the_phone_number_for_meghna_is_01223_727410
    support: 10
    probability: 0.6628
    source: compiled
    evidence:
      - camrest-val-441#1
  - rule: IF customer is_there_anything_else, after the_phone_number_is_01223_566388 THEN say their_number_is_01223_311911_will
    support: 2
    probability: 0.7057
    source: compiled
    evidence:
      - camrest-val-482#2
  - rule: IF customer is_there_anything_else, after bangkok_city_serves_thai_food_in_the_centre THEN say bangkok_city_serves_thai_food_in_the_centre
    support: 3
    probability: 0.5305
    alternatives:
      it_is_located_in_the_centre_part: 0.114
    source: compiled
    evidence:
      - camrest-val-498#1
  - rule: IF customer is_there_anything_else, topic pizzeria THEN say da_vinci_pizzeria_serves_italian_food
    support: 7
    probability: 0.1795
    alternatives:
      royal_spice_is_an_indian_restaurant: 0.1417
      i_have_found_two_they_are_da_vinci: 0.1159
      da_vinci_pizzeria_is_located_at_20_milton: 0.1041
    source: compiled
    evidence:
      - camrest-train-26#1
      - camrest-train-185#1
      - camrest-train-188#2
  - rule: IF customer is_there_anything_else, topic bangkok THEN say bangkok_city_serves_thai_food_in_the_centre
    support: 4
    probability: 0.5656
    alternatives:
      bangkok_city_is_located_in_24_green_street: 0.2199
      sala_thong_is_an_expensive_restaurant_located: 0.1725
    source: compiled
    evidence:
      - camrest-val-498#1
  - rule: IF customer is_there_anything_else, topic curry THEN say the_grafton_hotel_restaurant_serves_british_food
    support: 8
    probability: 0.0913
    source: compiled
    evidence:
      - camrest-train-75#2
      - camrest-train-109#1
      - camrest-train-199#1
  - rule: IF customer is_there_anything_else, topic hut THEN say pizza_hut_cherry_hinton_is_in_the_south
    support: 8
    probability: 0.1076
    source: compiled
    evidence:
      - camrest-train-69#2
      - camrest-train-181#1
      - camrest-val-409#2
  - rule: IF customer thank THEN say thank_you_goodbye_2
    support: 10
    probability: 0.2174
    alternatives:
      you_re_welcome: 0.1957
      the_phone_number_is_01223_244955: 0.1304
      thank_you_good_bye_2: 0.1087
    source: compiled
    evidence:
      - camrest-train-17#3
      - camrest-train-30#2
      - camrest-train-38#2
  - rule: IF customer thank, after have_a_great_day_and_enjoy_your_food THEN say you_re_welcome_enjoy_your_food
    support: 2
    probability: 0.675
    source: compiled
    evidence:
      - camrest-train-17#3
  - rule: IF customer thank, after prezzo_s_address_is_21_24_northampton_road THEN say the_phone_number_is_01223_244955
    support: 6
    probability: 0.3386
    alternatives:
      thank_you_goodbye_2: 0.2238
      thank_2: 0.1825
      thank_you_for_using_our_system_good_bye: 0.1004
    source: compiled
    evidence:
      - camrest-train-30#2
  - rule: IF customer thank, after restaurant_two_two_s_address_is_22_chesterton THEN say thank_you_good_bye_2
    support: 6
    probability: 0.5332
    alternatives:
      good_bye_2: 0.1302
      you_are_welcome_goodbye: 0.1143
    source: compiled
    evidence:
      - camrest-train-52#4
  - rule: IF customer thank, after their_address_is_thompsons_lane_fen_ditton THEN say the_phone_number_is_01223_244955
    support: 6
    probability: 0.295
    alternatives:
      thank_you_goodbye_2: 0.2746
      you_re_welcome_have_a_good_day: 0.2118
    source: compiled
    evidence:
      - camrest-train-59#4
      - camrest-train-266#2
  - rule: IF customer thank, after cocum_is_located_at_71_castle_street_city THEN say you_re_welcome
    support: 9
    probability: 0.5985
    alternatives:
      thank_you_goodbye_2: 0.2366
    source: compiled
    evidence:
      - camrest-train-94#4
  - rule: IF customer thank, after their_number_is_01223_311911_will THEN say you_re_welcome
    support: 10
    probability: 0.5796
    alternatives:
      thank_you_good_bye_2: 0.2072
    source: compiled
    evidence:
      - camrest-train-132#3
      - camrest-train-351#3
  - rule: IF customer thank, after peking_restaurant_is_a_chinese_food_restaurant THEN say you_re_welcome_have_a_good_day
    support: 2
    probability: 0.2835
    alternatives:
      thank_you_goodbye_2: 0.1739
      thank_2: 0.1419
      you_re_very_welcome_good_bye: 0.1387
    source: compiled
    evidence:
      - camrest-train-162#2
  - rule: IF customer thank, after restaurant_alimentum_is_located_at_152_154_hills THEN say you_re_very_welcome_good_bye
    support: 2
    probability: 0.3028
    alternatives:
      thank_you_goodbye_2: 0.2505
      you_re_welcome_enjoy_your_food: 0.1602
      the_phone_number_is_01223_244955: 0.1482
    source: compiled
    evidence:
      - camrest-train-172#3
  - rule: IF customer thank, after the_cow_pizza_kitchen_and_bar THEN say you_re_welcome
    support: 9
    probability: 0.3856
    alternatives:
      the_phone_number_is_01223_244955: 0.2393
      their_number_is_01223_311911_will: 0.1124
      thank_you_and_good_bye: 0.1033
    source: compiled
    evidence:
      - camrest-train-204#3
      - camrest-val-414#1
  - rule: IF customer thank, after they_serve_italian_food THEN say have_a_nice_day
    support: 3
    probability: 0.2213
    alternatives:
      thank_you_goodbye_2: 0.2199
      the_phone_number_is_01223_244955: 0.1512
      thank_2: 0.1114
    source: compiled
    evidence:
      - camrest-train-213#4
      - camrest-val-436#3
  - rule: IF customer thank, after anatolia_is_located_at_30_bridge_street_city THEN say thank_2
    support: 4
    probability: 0.422
    alternatives:
      thank_you_goodbye_2: 0.3023
      thank_you_good_bye_2: 0.1685
    source: compiled
    evidence:
      - camrest-train-221#3
      - camrest-test-593#3
  - rule: IF customer thank, after the_golden_wok_is_located_at_191_histon THEN say you_re_welcome
    support: 11
    probability: 0.6738
    alternatives:
      you_re_welcome_enjoy_your_food: 0.1525
    source: compiled
    evidence:
      - camrest-train-231#2
      - camrest-train-262#2
      - camrest-test-661#2
  - rule: IF customer thank, after the_gardenia_s_phone_number_is_01223_356354 THEN say you_re_welcome
    support: 9
    probability: 0.5276
    alternatives:
      have_a_nice_day: 0.2092
      thank_you_for_using_the_cambridge_restaurant: 0.1472
    source: compiled
    evidence:
      - camrest-train-249#2
      - camrest-train-274#3
  - rule: IF customer thank, after curry_prince_is_located_at_451_newmarket_road THEN say the_phone_number_is_01223_244955
    support: 6
    probability: 0.3366
    alternatives:
      thank_you_goodbye_2: 0.218
      thank_you_good_bye_2: 0.1607
    source: compiled
    evidence:
      - camrest-train-308#3
      - camrest-test-622#3
  - rule: IF customer thank, after royal_spice_is_an_indian_restaurant THEN say thank_you_and_good_bye
    support: 2
    probability: 0.4714
    alternatives:
      you_re_welcome_good_bye: 0.1166
    source: compiled
    evidence:
      - camrest-train-310#2
  - rule: IF customer thank, after the_address_is_15_magdalene_street_city_centre THEN say you_re_welcome
    support: 9
    probability: 0.3972
    alternatives:
      thank_you_goodbye_2: 0.3913
      thank_2: 0.1165
    source: compiled
    evidence:
      - camrest-train-360#3
  - rule: IF customer thank, after the_address_is_cambridge_leisure_park_clifton THEN say you_re_welcome
    support: 9
    probability: 0.5943
    alternatives:
      thank_you_goodbye_2: 0.2346
    source: compiled
    evidence:
      - camrest-train-395#2
  - rule: IF customer thank, after grafton_hotel_619_newmarket_road_fen_ditton THEN say you_re_welcome_have_a_good_day
    support: 2
    probability: 0.2832
    alternatives:
      you_re_welcome_enjoy_your_food: 0.2078
      thank_you_goodbye_2: 0.1737
    source: compiled
    evidence:
      - camrest-val-456#2
  - rule: IF customer thank, after little_seoul_is_located_at_108_regent_street THEN say thank_you_good_bye_2
    support: 6
    probability: 0.4033
    alternatives:
      you_re_welcome_have_a_good_day: 0.1713
      have_a_nice_day: 0.1562
      thank_you_goodbye_2: 0.1547
    source: compiled
    evidence:
      - camrest-val-526#1
  - rule: IF customer thank, after thank_you_goodbye_2 THEN say you_re_welcome
    support: 9
    probability: 0.7783
    source: compiled
    evidence:
      - camrest-test-562#4
  - rule: IF customer thank, after the_address_for_the_missing_sock_is_finders THEN say thank_2
    support: 4
    probability: 0.414
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.1778
    source: compiled
    evidence:
      - camrest-test-570#4
  - rule: IF customer thank, after the_address_is_cambridge_leisure_park_clifton_2 THEN say thank_you_good_bye_2
    support: 5
    probability: 0.5641
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.1401
    source: compiled
    evidence:
      - camrest-test-592#3
  - rule: IF customer what_is_the_address_and_phone_number THEN say bangkok_city_is_located_in_24_green_street
    support: 4
    probability: 0.1818
    source: compiled
    evidence:
      - camrest-train-5#2
      - camrest-train-26#2
      - camrest-train-54#2
  - rule: IF customer what_is_the_address_and_phone_number, after da_vinci_pizzeria_serves_italian_food THEN say da_vinci_pizzeria_is_located_at_20_milton
    support: 10
    probability: 0.9443
    source: compiled
    evidence:
      - camrest-train-26#2
      - camrest-train-211#3
  - rule: IF customer what_is_the_address_and_phone_number, after the_cow_pizza_kitchen_and_bar THEN say the_cow_pizza_kitchen_and_bar
    support: 3
    probability: 0.7644
    source: compiled
    evidence:
      - camrest-train-54#2
  - rule: IF customer what_is_the_address_and_phone_number, after it_is_located_in_the_north_part THEN say the_phone_number_for_the_nirala_is_01223
    support: 2
    probability: 0.6336
    source: compiled
    evidence:
      - camrest-train-68#1
  - rule: IF customer what_is_the_address_and_phone_number, after the_grafton_hotel_restaurant_serves_british_food THEN say curry_prince_is_located_at_451_newmarket_road
    support: 2
    probability: 0.5398
    source: compiled
    evidence:
      - camrest-train-75#3
  - rule: IF customer what_is_the_address_and_phone_number, after cote_is_a_french_restaurant_in_the_city THEN say cote_is_located_on_bridge_street_city_centre
    support: 4
    probability: 0.8336
    source: compiled
    evidence:
      - camrest-train-77#1
  - rule: IF customer what_is_the_address_and_phone_number, after the_missing_sock_is_a_cheap_restaurant THEN say the_address_for_the_missing_sock_is_finders
    support: 10
    probability: 0.9563
    source: compiled
    evidence:
      - camrest-train-106#1
      - camrest-train-336#1
  - rule: IF customer what_is_the_address_and_phone_number, after it_is_located_in_the_centre_part THEN say their_address_is_36_saint_andrews_street
    support: 4
    probability: 0.479
    alternatives:
      bangkok_city_is_located_in_24_green_street: 0.2523
      cote_is_located_on_bridge_street_city_centre: 0.1188
    source: compiled
    evidence:
      - camrest-train-217#1
  - rule: IF customer what_is_the_address_and_phone_number, after thanh_binh_is_a_vietnamese_restaurant THEN say thanh_binh_s_address_is_17_magdalene_street
    support: 7
    probability: 0.9322
    source: compiled
    evidence:
      - camrest-train-247#2
      - camrest-val-490#1
  - rule: IF customer what_is_the_address_and_phone_number, after pizza_hut_cherry_hinton_is_in_the_south THEN say their_address_is_g4_cambridge_leisure_park
    support: 4
    probability: 0.6226
    alternatives:
      pizza_hut_cherry_hinton_is_at_g4_cambridge: 0.3112
    source: compiled
    evidence:
      - camrest-train-254#3
  - rule: IF customer what_is_the_address_and_phone_number, after la_mimosa_is_an_expensive_mediterranean THEN say cote_is_located_on_bridge_street_city_centre
    support: 2
    probability: 0.6531
    source: compiled
    evidence:
      - camrest-train-258#2
  - rule: IF customer what_is_the_address_and_phone_number, after there_are_three_mediterranean_restaurants THEN say the_gardenia_is_located_at_2_rose_crescent
    support: 2
    probability: 0.7493
    source: compiled
    evidence:
      - camrest-train-267#2
  - rule: IF customer what_is_the_address_and_phone_number, after dojo_noodle_bar_is_an_asian_oriental_restaurant THEN say the_address_is_40428_king_street_city_centre
    support: 2
    probability: 0.4841
    alternatives:
      the_phone_number_for_dojo_noodle_bar: 0.4272
    source: compiled
    evidence:
      - camrest-train-270#2
  - rule: IF customer what_is_the_address_and_phone_number, after the_river_bar_steakhouse_and_grill THEN say their_address_is_quayside_off_bridge_street
    support: 5
    probability: 0.8613
    source: compiled
    evidence:
      - camrest-train-271#1
  - rule: IF customer what_is_the_address_and_phone_number, after frankie_and_bennys_is_an_expensive_italian THEN say the_address_is_cambridge_leisure_park_clifton
    support: 5
    probability: 0.8961
    source: compiled
    evidence:
      - camrest-train-395#1
  - rule: IF customer what_is_the_address_and_phone_number, after ali_baba_is_a_lebanese_restaurant THEN say their_address_is_59_hills_road_city_centre
    support: 4
    probability: 0.9551
    source: compiled
    evidence:
      - camrest-train-400#1
      - camrest-test-601#1
  - rule: IF customer what_is_the_address_and_phone_number, after saint_johns_chop_house_serves_british_food THEN say prezzo_s_address_is_21_24_northampton_road
    support: 3
    probability: 0.7935
    source: compiled
    evidence:
      - camrest-val-441#3
  - rule: IF customer what_is_the_address_and_phone_number, after graffiti_is_an_expensive_british_restaurant THEN say the_address_is_hotel_felix_whitehouse_lane
    support: 5
    probability: 0.9227
    source: compiled
    evidence:
      - camrest-test-545#4
  - rule: IF customer what_is_the_address_and_phone_number, after there_are_two_moderately_priced_restaurants THEN say the_phone_number_for_the_nirala_is_01223
    support: 4
    probability: 0.6811
    alternatives:
      cote_is_located_on_bridge_street_city_centre: 0.2003
    source: compiled
    evidence:
      - camrest-test-613#1
  - rule: IF customer what_is_the_address_and_phone_number, after chiquito_restaurant_bar_is_a_mexican_restaurant THEN say chiquito_restaurant_bar_is_located_at_2g
    support: 7
    probability: 0.8923
    source: compiled
    evidence:
      - camrest-test-630#2
  - rule: IF customer what_is_the_address_and_phone_number, topic pizzeria THEN say da_vinci_pizzeria_is_located_at_20_milton
    support: 20
    probability: 0.2589
    alternatives:
      it_s_address_is_victoria_avenue_chesterton: 0.1875
      bloomsbury_restaurant_is_located_at_crowne_plaza: 0.1834
      da_vinci_pizzeria_is_in_the_north_part: 0.1487
    source: compiled
    evidence:
      - camrest-train-26#2
      - camrest-train-187#5
      - camrest-train-211#3
  - rule: IF customer what_is_the_address_and_phone_number, topic bennys THEN say the_address_is_cambridge_leisure_park_clifton
    support: 13
    probability: 0.7652
    alternatives:
      the_postcode: 0.2348
    source: compiled
    evidence:
      - camrest-train-395#1
  - rule: IF customer what_is_the_address_and_phone_number, topic curry THEN say curry_prince_is_located_at_451_newmarket_road
    support: 22
    probability: 0.1626
    alternatives:
      the_address_for_the_missing_sock_is_finders: 0.1563
      grafton_hotel_619_newmarket_road_fen_ditton: 0.1516
      their_address_is_thompsons_lane_fen_ditton: 0.1274
    source: compiled
    evidence:
      - camrest-train-75#3
      - camrest-train-106#1
      - camrest-train-336#1
  - rule: IF customer what_is_the_address_and_phone_number, topic chiquito THEN say chiquito_restaurant_bar_is_located_at_2g
    support: 21
    probability: 0.7788
    alternatives:
      peking_restaurant_is_a_chinese_food_restaurant: 0.1042
    source: compiled
    evidence:
      - camrest-train-279#2
      - camrest-test-630#2
  - rule: IF customer what_is_the_address_and_phone_number, topic binh THEN say thanh_binh_s_address_is_17_magdalene_street
    support: 20
    probability: 0.4065
    alternatives:
      the_address_is_15_magdalene_street_city_centre: 0.3496
      the_phone_number_is_01223_362456: 0.2173
    source: compiled
    evidence:
      - camrest-train-247#2
      - camrest-val-490#1
  - rule: IF customer what_is_the_phone_number THEN say their_phone_number_is_01223_302010
    support: 5
    probability: 0.1852
    alternatives:
      sitar_tandoori_is_an_expensive_indian_restaurant: 0.1111
      the_phone_number_for_dojo_noodle_bar: 0.1111
      the_phone_number_is_01223_244955: 0.1111
    source: compiled
    evidence:
      - camrest-train-6#2
      - camrest-train-50#3
      - camrest-train-119#1
  - rule: IF customer what_is_the_phone_number, after da_vinci_pizzeria_is_in_the_north_part THEN say da_vinci_pizzeria_serves_italian_food
    support: 2
    probability: 0.5863
    source: compiled
    evidence:
      - camrest-train-6#2
  - rule: IF customer what_is_the_phone_number, after curry_prince_is_an_indian_restaurant THEN say the_phone_number_is_01223_566388
    support: 4
    probability: 0.5229
    alternatives:
      their_phone_number_is_01223_302010: 0.2199
      the_phone_number_is_01223_244955: 0.1457
    source: compiled
    evidence:
      - camrest-train-50#3
      - camrest-train-362#2
      - camrest-val-482#1
  - rule: IF customer what_is_the_phone_number, after meghna_is_an_indian_restaurant_in_the_west THEN say the_phone_number_for_meghna_is_01223_727410
    support: 10
    probability: 0.5357
    alternatives:
      prezzo_is_a_moderately_priced_italian_restaurant: 0.3848
    source: compiled
    evidence:
      - camrest-train-119#1
      - camrest-train-388#4
  - rule: IF customer what_is_the_phone_number, after i_m_sorry_there_are_no_restaurants_matching THEN say sitar_tandoori_is_an_expensive_indian_restaurant
    support: 3
    probability: 0.6771
    alternatives:
      da_vinci_pizzeria_serves_italian_food: 0.1619
    source: compiled
    evidence:
      - camrest-train-130#1
  - rule: IF customer what_is_the_phone_number, after da_vinci_pizzeria_is_located_at_20_milton THEN say da_vinci_pizzeria_serves_italian_food
    support: 2
    probability: 0.4287
    alternatives:
      the_phone_number_is_01223_244955: 0.2581
    source: compiled
    evidence:
      - camrest-train-139#2
  - rule: IF customer what_is_the_phone_number, after i_have_found_two_they_are_da_vinci THEN say i_have_found_two_they_are_da_vinci
    support: 4
    probability: 0.7115
    alternatives:
      it_is_at_20_milton_road_chesterton: 0.1761
    source: compiled
    evidence:
      - camrest-train-185#3
  - rule: IF customer what_is_the_phone_number, after the_address_is_cambridge_leisure_park_clifton_2 THEN say the_phone_number_for_the_lucky_star
    support: 2
    probability: 0.8403
    source: compiled
    evidence:
      - camrest-train-195#3
  - rule: IF customer what_is_the_phone_number, after yu_garden_is_a_chinese_restaurant THEN say their_phone_number_is_01223_368786_may
    support: 3
    probability: 0.7406
    source: compiled
    evidence:
      - camrest-train-236#4
  - rule: IF customer what_is_the_phone_number, after they_serve_italian_food THEN say the_phone_number_is_01223_244955
    support: 3
    probability: 0.2948
    alternatives:
      their_number_is_01223_311911_will: 0.2902
      the_golden_wok_is_located_at_191_histon: 0.1581
    source: compiled
    evidence:
      - camrest-train-253#3
  - rule: IF customer what_is_the_phone_number, after darrys_cookhouse_and_wine_shop THEN say their_phone_number_is_01223_368786_may
    support: 3
    probability: 0.4211
    alternatives:
      the_phone_number_is_01223_244955: 0.2158
      their_number_is_01223_400170_is_there_anything: 0.1592
    source: compiled
    evidence:
      - camrest-train-276#2
  - rule: IF customer what_is_the_phone_number, after sitar_tandoori_is_an_expensive_indian_restaurant THEN say sitar_tandoori_is_an_expensive_indian_restaurant
    support: 3
    probability: 0.8323
    source: compiled
    evidence:
      - camrest-train-304#2
  - rule: IF customer what_is_the_phone_number, after dojo_noodle_bar_is_an_asian_oriental_restaurant THEN say the_phone_number_for_dojo_noodle_bar
    support: 5
    probability: 0.8839
    source: compiled
    evidence:
      - camrest-train-306#2
      - camrest-test-546#3
      - camrest-test-581#2
  - rule: IF customer what_is_the_phone_number, after la_margherita_is_an_italian_restaurant THEN say prezzo_is_a_moderately_priced_italian_restaurant
    support: 3
    probability: 0.6042
    alternatives:
      the_address_is_15_magdalene_street_city_centre: 0.2494
    source: compiled
    evidence:
      - camrest-train-323#2
      - camrest-train-360#2
  - rule: IF customer what_is_the_phone_number, after nandos_is_a_cheap_restaurant_in_the_south THEN say nandos_is_located_in_the_south_area_address
    support: 4
    probability: 0.7348
    alternatives:
      the_lucky_star_is_also_a_cheap_restaurant: 0.118
    source: compiled
    evidence:
      - camrest-train-364#2
  - rule: IF customer what_is_the_phone_number, after the_golden_wok_is_in_the_north_part THEN say golden_wok_s_phone_number_is_01223_350688
    support: 2
    probability: 0.4442
    alternatives:
      their_phone_number_is_01223_302010: 0.3713
      the_golden_wok_is_located_at_191_histon: 0.1097
    source: compiled
    evidence:
      - camrest-train-374#2
      - camrest-val-518#4
  - rule: IF customer what_is_the_phone_number, after the_lucky_star_is_also_a_cheap_restaurant THEN say the_phone_number_for_the_lucky_star
    support: 2
    probability: 0.6691
    alternatives:
      the_lucky_star_is_also_a_cheap_restaurant: 0.198
    source: compiled
    evidence:
      - camrest-val-459#3
  - rule: IF customer what_is_the_phone_number, after it_is_located_in_the_north_part THEN say sitar_tandoori_is_an_expensive_indian_restaurant
    support: 3
    probability: 0.6209
    alternatives:
      their_number_is_01223_400170_is_there_anything: 0.1592
    source: compiled
    evidence:
      - camrest-val-528#2
  - rule: IF customer what_is_the_phone_number, after nandos_is_a_portuguese_restaurant_in_the_south THEN say nandos_is_located_in_the_south_area_address
    support: 2
    probability: 0.5075
    alternatives:
      the_lucky_star_is_also_a_cheap_restaurant: 0.2246
    source: compiled
    evidence:
      - camrest-val-533#1
  - rule: IF customer what_is_the_phone_number, after curry_prince_is_located_at_451_newmarket_road THEN say the_phone_number_is_01223_566388
    support: 2
    probability: 0.4634
    alternatives:
      their_phone_number_is_01223_368786_may: 0.2618
      the_phone_number_is_01223_244955: 0.1711
    source: compiled
    evidence:
      - camrest-test-568#2
  - rule: IF customer what_is_the_phone_number, after their_phone_number_is_01223_302010 THEN say their_phone_number_is_01223_368786_may
    support: 3
    probability: 0.4827
    alternatives:
      the_phone_number_for_dojo_noodle_bar: 0.3647
    source: compiled
    evidence:
      - camrest-test-615#3
  - rule: IF customer what_is_the_phone_number, topic lucky THEN say nandos_is_located_in_the_south_area_address
    support: 12
    probability: 0.2512
    alternatives:
      the_lucky_star_is_located_at_cambridge_leisure: 0.1818
      the_address_is_cambridge_leisure_park_clifton_2: 0.1778
      the_phone_number_for_the_lucky_star: 0.1626
    source: compiled
    evidence:
      - camrest-train-195#3
      - camrest-train-218#1
      - camrest-train-364#2
  - rule: IF customer what_is_the_phone_number, topic chop THEN say the_phone_number_for_meghna_is_01223_727410
    support: 12
    probability: 0.2154
    alternatives:
      their_address_is_36_saint_andrews_street: 0.1759
      prezzo_s_address_is_21_24_northampton_road: 0.1631
      the_address_is_3_34_saint_andrews_street: 0.136
    source: compiled
    evidence:
      - camrest-train-119#1
      - camrest-train-323#2
      - camrest-train-388#4
  - rule: IF customer can_i_get_the_address_and_phone_number THEN say cote_is_located_on_bridge_street_city_centre
    support: 3
    probability: 0.3333
    alternatives:
      how_about_caffe_uno: 0.2222
      little_seoul_is_located_at_108_regent_street: 0.2222
      the_gardenia_s_phone_number_is_01223_356354: 0.2222
    source: compiled
    evidence:
      - camrest-train-20#2
      - camrest-train-41#0
      - camrest-train-47#3
  - rule: IF customer can_i_get_the_address_and_phone_number, after little_seoul_is_an_expensive_restaurant THEN say little_seoul_is_located_at_108_regent_street
    support: 6
    probability: 0.7737
    alternatives:
      little_seoul_is_an_expensive_restaurant: 0.1002
    source: compiled
    evidence:
      - camrest-train-20#2
  - rule: IF customer can_i_get_the_address_and_phone_number, after restaurant_two_two_serves_french_food THEN say restaurant_two_two_serves_french_food
    support: 2
    probability: 0.5418
    alternatives:
      their_phone_number_is_01223_302010: 0.2012
    source: compiled
    evidence:
      - camrest-train-47#3
  - rule: IF customer can_i_get_the_address_and_phone_number, after bloomsbury_restaurant_is_an_international THEN say the_gardenia_s_phone_number_is_01223_356354
    support: 2
    probability: 0.5594
    alternatives:
      their_address_is_36_saint_andrews_street: 0.2972
    source: compiled
    evidence:
      - camrest-train-60#3
      - camrest-train-263#3
  - rule: IF customer can_i_get_the_address_and_phone_number, after the_grafton_hotel_restaurant_serves_british_food THEN say grafton_hotel_619_newmarket_road_fen_ditton
    support: 12
    probability: 0.8059
    source: compiled
    evidence:
      - camrest-train-120#2
  - rule: IF customer can_i_get_the_address_and_phone_number, after anatolia_is_in_the_moderate_price_range THEN say the_gardenia_s_phone_number_is_01223_356354
    support: 2
    probability: 0.7926
    source: compiled
    evidence:
      - camrest-train-187#4
  - rule: IF customer can_i_get_the_address_and_phone_number, after little_seoul_is_located_at_108_regent_street THEN say little_seoul_is_located_at_108_regent_street
    support: 2
    probability: 0.6828
    source: compiled
    evidence:
      - camrest-train-191#1
  - rule: IF customer can_i_get_the_address_and_phone_number, after meghna_is_an_indian_restaurant_in_the_west THEN say prezzo_s_address_is_21_24_northampton_road
    support: 3
    probability: 0.5585
    alternatives:
      saint_johns_chop_house_serves_british_food: 0.1731
    source: compiled
    evidence:
      - camrest-train-208#2
  - rule: IF customer can_i_get_the_address_and_phone_number, after pizza_hut_cherry_hinton_is_at_g4_cambridge THEN say the_postcode
    support: 3
    probability: 0.5469
    alternatives:
      restaurant_alimentum_is_located_at_152_154_hills: 0.2177
    source: compiled
    evidence:
      - camrest-train-245#4
  - rule: IF customer can_i_get_the_address_and_phone_number, after thanh_binh_is_a_vietnamese_restaurant THEN say their_phone_number_is_01223_368786_may
    support: 2
    probability: 0.6764
    source: compiled
    evidence:
      - camrest-train-318#3
  - rule: IF customer can_i_get_the_address_and_phone_number, after the_river_bar_steakhouse_and_grill THEN say their_address_is_quayside_off_bridge_street
    support: 5
    probability: 0.8999
    source: compiled
    evidence:
      - camrest-train-370#3
  - rule: IF customer can_i_get_the_address_and_phone_number, after yu_garden_is_a_chinese_restaurant THEN say their_address_is_529_newmarket_road_fen_ditton
    support: 7
    probability: 0.8263
    source: compiled
    evidence:
      - camrest-val-439#3
  - rule: IF customer can_i_get_the_address_and_phone_number, after restaurant_alimentum_is_located_at_152_154_hills THEN say restaurant_alimentum_is_located_at_152_154_hills
    support: 2
    probability: 0.5234
    alternatives:
      pizza_hut_cherry_hinton_is_at_g4_cambridge: 0.235
    source: compiled
    evidence:
      - camrest-test-552#3
  - rule: IF customer can_i_get_the_address_and_phone_number, after pizza_hut_cherry_hinton_is_in_the_south THEN say pizza_hut_cherry_hinton_is_at_g4_cambridge
    support: 5
    probability: 0.767
    source: compiled
    evidence:
      - camrest-test-567#3
  - rule: IF customer can_i_get_the_address_and_phone_number, after the_missing_sock_is_a_cheap_restaurant THEN say the_address_for_the_missing_sock_is_finders
    support: 10
    probability: 0.8054
    alternatives:
      their_phone_number_is_01223_302010: 0.127
    source: compiled
    evidence:
      - camrest-test-570#3
  - rule: IF customer can_i_get_the_address_and_phone_number, after bangkok_city_serves_thai_food_in_the_centre THEN say bangkok_city_is_located_in_24_green_street
    support: 9
    probability: 0.6947
    alternatives:
      the_gardenia_s_phone_number_is_01223_356354: 0.2333
    source: compiled
    evidence:
      - camrest-test-598#3
  - rule: IF customer can_i_get_the_address_and_phone_number, after prezzo_s_address_is_21_24_northampton_road THEN say saint_johns_chop_house_serves_british_food
    support: 2
    probability: 0.7463
    source: compiled
    evidence:
      - camrest-test-629#2
  - rule: IF customer can_i_get_the_address_and_phone_number, after curry_prince_is_an_indian_restaurant THEN say curry_prince_is_located_at_451_newmarket_road
    support: 6
    probability: 0.7044
    alternatives:
      their_phone_number_is_01223_302010: 0.1299
    source: compiled
    evidence:
      - camrest-test-632#1
  - rule: IF customer can_i_get_the_address_and_phone_number, topic bangkok THEN say bangkok_city_is_located_in_24_green_street
    support: 14
    probability: 0.6207
    alternatives:
      sala_thong_is_an_expensive_restaurant_located: 0.3793
    source: compiled
    evidence:
      - camrest-test-598#3
  - rule: IF customer can_i_get_the_address_and_phone_number, topic curry THEN say curry_prince_is_located_at_451_newmarket_road
    support: 14
    probability: 0.1588
    alternatives:
      the_address_for_the_missing_sock_is_finders: 0.1524
      grafton_hotel_619_newmarket_road_fen_ditton: 0.1496
      their_address_is_thompsons_lane_fen_ditton: 0.1265
    source: compiled
    evidence:
      - camrest-train-120#2
      - camrest-val-439#3
      - camrest-test-570#3
  - rule: IF customer what_is_the_address THEN say da_vinci_pizzeria_is_in_the_north_part
    support: 3
    probability: 0.1429
    alternatives:
      grafton_hotel_619_newmarket_road_fen_ditton: 0.1429
      the_address_is_cambridge_leisure_park_clifton_2: 0.1429
    source: compiled
    evidence:
      - camrest-train-4#2
      - camrest-train-13#2
      - camrest-train-19#4
  - rule: IF customer what_is_the_address, after thanh_binh_serves_vietnamese_food_and_is_located THEN say thanh_binh_s_address_is_17_magdalene_street
    support: 4
    probability: 0.8566
    source: compiled
    evidence:
      - camrest-train-13#2
  - rule: IF customer what_is_the_address, after pizza_hut_cherry_hinton_is_in_the_south THEN say their_address_is_g4_cambridge_leisure_park
    support: 4
    probability: 0.7128
    alternatives:
      nandos_s_address_is_cambridge_leisure_park: 0.1568
    source: compiled
    evidence:
      - camrest-train-19#4
  - rule: IF customer what_is_the_address, after what_area_would THEN say bangkok_city_is_located_in_24_green_street
    support: 2
    probability: 0.433
    alternatives:
      their_postcode: 0.2181
      anatolia_is_located_at_30_bridge_street_city: 0.1367
    source: compiled
    evidence:
      - camrest-train-80#1
  - rule: IF customer what_is_the_address, after which_area_would THEN say bangkok_city_is_located_in_24_green_street
    support: 2
    probability: 0.3834
    alternatives:
      the_golden_wok_is_located_at_191_histon: 0.2428
      anatolia_is_located_at_30_bridge_street_city: 0.1168
      da_vinci_pizzeria_serves_italian_food: 0.1059
    source: compiled
    evidence:
      - camrest-train-121#2
  - rule: IF customer what_is_the_address, after the_grafton_hotel_restaurant_serves_british_food THEN say grafton_hotel_619_newmarket_road_fen_ditton
    support: 12
    probability: 0.9025
    source: compiled
    evidence:
      - camrest-train-176#2
      - camrest-train-260#3
      - camrest-train-330#2
  - rule: IF customer what_is_the_address, after the_address_for_the_missing_sock_is_finders THEN say the_address_for_the_missing_sock_is_finders
    support: 3
    probability: 0.7001
    alternatives:
      the_postcode: 0.1117
    source: compiled
    evidence:
      - camrest-train-180#2
  - rule: IF customer what_is_the_address, after the_lucky_star_is_also_a_cheap_restaurant THEN say the_address_is_cambridge_leisure_park_clifton_2
    support: 7
    probability: 0.6793
    alternatives:
      the_lucky_star_is_located_at_cambridge_leisure: 0.2971
    source: compiled
    evidence:
      - camrest-train-195#2
      - camrest-val-536#3
  - rule: IF customer what_is_the_address, after royal_spice_is_an_indian_restaurant THEN say da_vinci_pizzeria_serves_italian_food
    support: 3
    probability: 0.4735
    alternatives:
      restaurant_two_two_s_address_is_22_chesterton: 0.3128
    source: compiled
    evidence:
      - camrest-train-211#2
  - rule: IF customer what_is_the_address, after yu_garden_is_a_chinese_restaurant THEN say yu_garden_s_address_is_529_newmarket_road
    support: 3
    probability: 0.861
    source: compiled
    evidence:
      - camrest-train-216#2
  - rule: IF customer what_is_the_address, after la_margherita_is_an_italian_restaurant THEN say prezzo_s_address_is_21_24_northampton_road
    support: 3
    probability: 0.8258
    source: compiled
    evidence:
      - camrest-train-256#2
  - rule: IF customer what_is_the_address, after nandos_is_a_portuguese_restaurant_in_the_south THEN say the_address_is_cambridge_leisure_park_clifton_2
    support: 3
    probability: 0.4826
    alternatives:
      the_lucky_star_is_located_at_cambridge_leisure: 0.4391
    source: compiled
    evidence:
      - camrest-train-286#2
      - camrest-val-434#2
  - rule: IF customer what_is_the_address, after the_phone_number_is_01223_566388 THEN say curry_prince_is_located_at_451_newmarket_road
    support: 2
    probability: 0.6068
    source: compiled
    evidence:
      - camrest-train-365#5
  - rule: IF customer what_is_the_address, after la_raza_is_a_spanish_restaurant THEN say the_gardenia_is_located_at_2_rose_crescent
    support: 5
    probability: 0.8815
    source: compiled
    evidence:
      - camrest-train-369#1
  - rule: IF customer what_is_the_address, after restaurant_two_two_serves_french_food THEN say restaurant_two_two_s_address_is_22_chesterton
    support: 6
    probability: 0.9057
    source: compiled
    evidence:
      - camrest-train-373#2
  - rule: IF customer what_is_the_address, after darrys_cookhouse_and_wine_shop THEN say darrys_cookhouse_and_wine_shop
    support: 3
    probability: 0.7503
    source: compiled
    evidence:
      - camrest-val-440#2
  - rule: IF customer what_is_the_address, after there_is_pizza_hut_fen_ditton_their_phone THEN say there_is_pizza_hut_fen_ditton_their_phone
    support: 3
    probability: 0.7048
    alternatives:
      curry_prince_is_located_at_451_newmarket_road: 0.1178
    source: compiled
    evidence:
      - camrest-val-464#2
  - rule: IF customer what_is_the_address, after the_missing_sock_is_a_cheap_restaurant THEN say the_address_for_the_missing_sock_is_finders
    support: 11
    probability: 0.9522
    source: compiled
    evidence:
      - camrest-val-468#2
  - rule: IF customer what_is_the_address, after there_is_restaurant_alimentum_which_is_a_modern THEN say restaurant_alimentum_is_located_at_152_154_hills
    support: 5
    probability: 0.635
    alternatives:
      their_address_is_g4_cambridge_leisure_park: 0.2517
    source: compiled
    evidence:
      - camrest-test-552#2
  - rule: IF customer what_is_the_address, after thanh_binh_is_a_vietnamese_restaurant THEN say thanh_binh_s_address_is_17_magdalene_street
    support: 8
    probability: 0.9259
    source: compiled
    evidence:
      - camrest-test-616#2
  - rule: IF customer what_is_the_address, after saint_johns_chop_house_serves_british_food THEN say prezzo_s_address_is_21_24_northampton_road
    support: 4
    probability: 0.8845
    source: compiled
    evidence:
      - camrest-test-629#1
  - rule: IF customer what_is_the_address, after there_are_two_moderately_priced_restaurants THEN say the_golden_wok_is_located_at_191_histon
    support: 3
    probability: 0.6594
    alternatives:
      anatolia_is_located_at_30_bridge_street_city: 0.1389
    source: compiled
    evidence:
      - camrest-test-661#1
  - rule: IF customer what_is_the_address, topic curry THEN say curry_prince_is_located_at_451_newmarket_road
    support: 16
    probability: 0.1531
    alternatives:
      the_address_for_the_missing_sock_is_finders: 0.1498
      grafton_hotel_619_newmarket_road_fen_ditton: 0.1472
      their_address_is_thompsons_lane_fen_ditton: 0.1187
    source: compiled
    evidence:
      - camrest-train-176#2
      - camrest-train-180#2
      - camrest-train-216#2
  - rule: IF customer what_is_the_address, topic lucky THEN say the_lucky_star_is_located_at_cambridge_leisure
    support: 14
    probability: 0.301
    alternatives:
      the_address_is_cambridge_leisure_park_clifton_2: 0.2766
      nandos_is_located_in_the_south_area_address: 0.2716
      the_phone_number_for_the_lucky_star: 0.1113
    source: compiled
    evidence:
      - camrest-train-195#2
      - camrest-train-286#2
      - camrest-val-434#2
  - rule: IF customer what_is_the_address, topic binh THEN say thanh_binh_s_address_is_17_magdalene_street
    support: 16
    probability: 0.4214
    alternatives:
      the_address_is_15_magdalene_street_city_centre: 0.3394
      the_phone_number_is_01223_362456: 0.2059
    source: compiled
    evidence:
      - camrest-train-13#2
      - camrest-train-42#2
      - camrest-test-616#2
  - rule: IF customer what_is_the_address, topic nirala THEN say the_golden_wok_is_located_at_191_histon
    support: 14
    probability: 0.2468
    alternatives:
      the_phone_number_for_the_nirala_is_01223: 0.2045
      golden_wok_is_in_the_north_area: 0.1878
      golden_wok_s_phone_number_is_01223_350688: 0.1316
    source: compiled
    evidence:
      - camrest-train-4#2
      - camrest-test-661#1
  - rule: IF customer are_there_any_other_restaurants THEN say da_vinci_pizzeria_serves_italian_food
    support: 2
    probability: 0.2
    alternatives:
      restaurant_two_two_serves_french_food: 0.2
      saint_johns_chop_house_serves_british_food: 0.2
      there_is_pizza_hut_fen_ditton_their_phone: 0.2
    source: compiled
    evidence:
      - camrest-train-11#3
      - camrest-train-14#1
      - camrest-train-48#2
  - rule: IF customer are_there_any_other_restaurants, after the_phone_number_for_meghna_is_01223_727410 THEN say saint_johns_chop_house_serves_british_food
    support: 2
    probability: 0.5561
    alternatives:
      meghna_is_an_indian_restaurant_in_the_west: 0.1687
    source: compiled
    evidence:
      - camrest-train-11#3
      - camrest-val-441#2
  - rule: IF customer are_there_any_other_restaurants, after bangkok_city_serves_thai_food_in_the_centre THEN say sala_thong_is_an_expensive_restaurant_located
    support: 4
    probability: 0.8737
    source: compiled
    evidence:
      - camrest-train-48#2
  - rule: IF customer are_there_any_other_restaurants, after cote_is_a_french_restaurant_in_the_city THEN say restaurant_two_two_serves_french_food
    support: 3
    probability: 0.8649
    source: compiled
    evidence:
      - camrest-train-137#3
      - camrest-train-291#2
  - rule: IF customer are_there_any_other_restaurants, after pizza_hut_cherry_hinton_is_in_the_south THEN say there_is_restaurant_alimentum_which_is_a_modern
    support: 2
    probability: 0.7384
    source: compiled
    evidence:
      - camrest-train-172#1
  - rule: IF customer are_there_any_other_restaurants, after meghna_is_an_indian_restaurant_in_the_west THEN say saint_johns_chop_house_serves_british_food
    support: 2
    probability: 0.4237
    alternatives:
      curry_prince_is_an_indian_restaurant_2: 0.1859
      meghna_is_an_indian_restaurant_in_the_west: 0.174
    source: compiled
    evidence:
      - camrest-train-194#2
  - rule: IF customer are_there_any_other_restaurants, after curry_prince_is_an_indian_restaurant THEN say there_is_pizza_hut_fen_ditton_their_phone
    support: 2
    probability: 0.5748
    alternatives:
      what_type_of_food_would: 0.1926
    source: compiled
    evidence:
      - camrest-val-464#1
  - rule: IF customer are_there_any_other_restaurants, after there_are_three_restaurants_serving_turkish_food THEN say anatolia_is_in_the_moderate_price_range
    support: 2
    probability: 0.7269
    source: compiled
    evidence:
      - camrest-val-508#2
  - rule: IF customer are_there_any_other_restaurants, after what_type_of_cuisine_would_you_prefer THEN say there_is_pizza_hut_fen_ditton_their_phone
    support: 2
    probability: 0.5661
    alternatives:
      chiquito_restaurant_bar_is_a_mexican_restaurant: 0.1586
    source: compiled
    evidence:
      - camrest-test-553#2
  - rule: IF customer are_there_any_other_restaurants, after da_vinci_pizzeria_serves_italian_food THEN say royal_spice_is_an_indian_restaurant
    support: 2
    probability: 0.6594
    source: compiled
    evidence:
      - camrest-test-561#2
  - rule: IF customer are_there_any_other_restaurants, after the_golden_wok_is_in_the_north_part THEN say the_nirala_is_a_moderately_priced_restaurant
    support: 4
    probability: 0.611
    alternatives:
      restaurant_two_two_serves_french_food: 0.1886
      royal_spice_is_an_indian_restaurant: 0.1025
    source: compiled
    evidence:
      - camrest-test-603#2
  - rule: IF customer are_there_any_other_restaurants, after i_m_sorry_there_are_no_expensive_restaurants THEN say what_type_of_food_would
    support: 2
    probability: 0.3451
    alternatives:
      nandos_is_a_cheap_restaurant_in_the_south: 0.1751
      meghna_is_an_indian_restaurant_in_the_west: 0.1265
      you_re_welcome_good_bye: 0.1103
    source: compiled
    evidence:
      - camrest-test-669#2
  - rule: IF customer are_there_any_other_restaurants, topic chop THEN say meghna_is_an_indian_restaurant_in_the_west
    support: 5
    probability: 0.3417
    alternatives:
      saint_johns_chop_house_serves_british_food: 0.1924
    source: compiled
    evidence:
      - camrest-train-11#3
      - camrest-train-194#2
      - camrest-val-441#2
  - rule: IF customer hello_i_am_looking_for_a_restaurant THEN say i_m_sorry_there_are_no_restaurants_matching
    support: 3
    probability: 0.2
    alternatives:
      there_are_no_restaurants_serving_vegetarian_food: 0.2
      what_area_would: 0.2
      chiquito_restaurant_bar_serves_mexican_food: 0.1333
    source: compiled
    evidence:
      - camrest-train-15#0
      - camrest-train-47#1
      - camrest-train-48#0
  - rule: IF customer no_thank_you_goodbye THEN say goodbye_2
    support: 3
    probability: 0.1304
    alternatives:
      have_a_nice_day: 0.1304
      thank_you_goodbye_2: 0.1304
      you_re_welcome_good_bye: 0.1304
    source: compiled
    evidence:
      - camrest-train-41#2
      - camrest-train-76#2
      - camrest-train-81#3
  - rule: IF customer no_thank_you_goodbye, after cocum_is_located_at_71_castle_street_city THEN say you_re_welcome_good_bye
    support: 3
    probability: 0.5019
    alternatives:
      thank_you_goodbye_2: 0.284
    source: compiled
    evidence:
      - camrest-train-41#2
      - camrest-train-167#3
  - rule: IF customer no_thank_you_goodbye, after i_m_sorry_there_are_no_expensive_restaurants THEN say you_re_welcome_good_bye
    support: 3
    probability: 0.6269
    source: compiled
    evidence:
      - camrest-train-76#2
  - rule: IF customer no_thank_you_goodbye, after the_gardenia_is_located_at_2_rose_crescent THEN say you_re_welcome_goodbye
    support: 4
    probability: 0.3644
    alternatives:
      you_re_welcome_good_bye: 0.186
      good_bye_2: 0.1709
      thank_you_for_using_our_system_good_bye: 0.129
    source: compiled
    evidence:
      - camrest-train-81#3
  - rule: IF customer no_thank_you_goodbye, after the_phone_number_is_01223_244955 THEN say have_a_nice_day
    support: 3
    probability: 0.2637
    alternatives:
      thank_you_goodbye_2: 0.1639
      you_re_welcome_good_bye: 0.1618
      you_re_welcome_goodbye: 0.1097
    source: compiled
    evidence:
      - camrest-train-83#2
      - camrest-train-83#3
      - camrest-train-193#4
  - rule: IF customer no_thank_you_goodbye, after prezzo_s_address_is_21_24_northampton_road THEN say thank_2
    support: 2
    probability: 0.2659
    alternatives:
      enjoy_your_meal: 0.2259
      thank_you_for_using_our_system_good_bye: 0.1894
      thank_you_goodbye_2: 0.131
    source: compiled
    evidence:
      - camrest-train-149#3
  - rule: IF customer no_thank_you_goodbye, after it_is_at_20_milton_road_chesterton THEN say thank_you_have_a_nice_day
    support: 2
    probability: 0.3361
    alternatives:
      enjoy_your_meal: 0.2611
      goodbye_2: 0.2412
    source: compiled
    evidence:
      - camrest-train-166#4
      - camrest-train-361#4
  - rule: IF customer no_thank_you_goodbye, after peking_restaurant_is_a_chinese_food_restaurant THEN say thank_you_goodbye_2
    support: 3
    probability: 0.2129
    alternatives:
      enjoy_your_meal: 0.2104
      you_re_welcome_goodbye: 0.1949
      thank_2: 0.1631
    source: compiled
    evidence:
      - camrest-train-353#3
  - rule: IF customer no_thank_you_goodbye, after the_golden_wok_is_located_at_191_histon THEN say have_a_great_day_and_enjoy_your_food
    support: 2
    probability: 0.4482
    alternatives:
      you_re_welcome_goodbye: 0.2309
      you_re_welcome_good_bye: 0.1946
    source: compiled
    evidence:
      - camrest-train-372#4
      - camrest-val-505#3
  - rule: IF customer no_thank_you_goodbye, after sala_thong_is_an_expensive_restaurant_located THEN say enjoy_your_meal
    support: 3
    probability: 0.6507
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.1654
    source: compiled
    evidence:
      - camrest-test-644#2
  - rule: IF customer i_am_looking_for_a_cheap_restaurant THEN say da_vinci_pizzeria_serves_italian_food
    support: 4
    probability: 0.16
    alternatives:
      there_are_two_restaurants_in_the_cheap_category: 0.16
      royal_spice_is_an_indian_restaurant: 0.12
    source: compiled
    evidence:
      - camrest-train-6#0
      - camrest-train-10#4
      - camrest-train-26#0
  - rule: IF customer i_am_looking_for_a_cheap_restaurant, after i_have_found_two_they_are_da_vinci THEN say i_have_found_two_they_are_da_vinci
    support: 5
    probability: 0.7676
    alternatives:
      it_is_at_20_milton_road_chesterton: 0.1812
    source: compiled
    evidence:
      - camrest-train-301#2
      - camrest-train-327#2
  - rule: IF customer i_am_looking_for_a_cheap_restaurant, after there_are_no_matching_records_found THEN say royal_spice_is_an_indian_restaurant
    support: 3
    probability: 0.5273
    alternatives:
      what_price_range_are_you_looking: 0.1512
      there_are_three_restaurants_serving_turkish_food: 0.1213
    source: compiled
    evidence:
      - camrest-val-406#2
  - rule: IF customer it_doesn_t_matter THEN say do_you_have_a_preference_on_the_price
    support: 3
    probability: 0.016
    source: compiled
    evidence:
      - camrest-train-94#2
      - camrest-train-115#1
      - camrest-train-214#2
  - rule: IF customer thank_you_for_your_help THEN say thank_you_for_using_our_system_good_bye
    support: 4
    probability: 0.2857
    alternatives:
      thank_you_goodbye_2: 0.2857
      goodbye_2: 0.1429
      you_re_welcome: 0.1429
    source: compiled
    evidence:
      - camrest-train-1#4
      - camrest-train-47#5
      - camrest-train-49#2
  - rule: IF customer thank_you_for_your_help, after it_is_located_in_the_north_part THEN say thank_you_goodbye_2
    support: 5
    probability: 0.4671
    alternatives:
      goodbye_2: 0.388
    source: compiled
    evidence:
      - camrest-train-1#4
      - camrest-train-47#5
  - rule: IF customer thank_you_for_your_help, after the_gardenia_is_located_at_2_rose_crescent THEN say thank_you_for_using_our_system_goodbye
    support: 6
    probability: 0.6091
    alternatives:
      thank_you_goodbye_2: 0.2473
    source: compiled
    evidence:
      - camrest-train-49#2
  - rule: IF customer thank_you_for_your_help, after their_postcode THEN say thank_you_goodbye_2
    support: 6
    probability: 0.4585
    alternatives:
      you_re_welcome_thank_you_for_calling_goodbye: 0.2986
      you_re_welcome: 0.1631
    source: compiled
    evidence:
      - camrest-train-175#4
      - camrest-train-238#5
  - rule: IF customer thank_you_for_your_help, after da_vinci_pizzeria_is_located_at_20_milton THEN say you_re_welcome_enjoy_your_food
    support: 3
    probability: 0.4177
    alternatives:
      thank_you_goodbye_2: 0.2416
      thank_you_for_using_our_system_good_bye: 0.1589
      thank_you_and_goodbye_2: 0.1263
    source: compiled
    evidence:
      - camrest-train-389#3
      - camrest-val-425#4
  - rule: IF customer thank_you_for_your_help, after the_address_for_the_missing_sock_is_finders THEN say thank_you_for_using_the_cambridge_restaurant_2
    support: 6
    probability: 0.3949
    alternatives:
      thank_you_and_goodbye_2: 0.3172
      you_re_welcome_thank_you_for_calling_goodbye: 0.1164
    source: compiled
    evidence:
      - camrest-val-435#2
  - rule: IF customer thank_you_for_your_help, after what_area_would THEN say you_re_welcome
    support: 2
    probability: 0.4527
    alternatives:
      you_re_welcome_thank_you_for_calling_goodbye: 0.2436
    source: compiled
    evidence:
      - camrest-test-550#3
  - rule: IF customer how_about_chinese_food THEN say yu_garden_is_a_chinese_restaurant
    support: 4
    probability: 0.3077
    alternatives:
      there_are_three_restaurants_that_serve_chinese: 0.2308
      cote_is_a_french_restaurant_in_the_city: 0.1538
      there_are_several_chinese_restaurants_in_town: 0.1538
    source: compiled
    evidence:
      - camrest-train-1#1
      - camrest-train-16#1
      - camrest-train-43#1
  - rule: IF customer how_about_chinese_food, after meghna_is_an_indian_restaurant_in_the_west THEN say cote_is_a_french_restaurant_in_the_city
    support: 2
    probability: 0.5807
    source: compiled
    evidence:
      - camrest-train-353#1
  - rule: IF customer how_about_chinese_food, after the_phone_number_is_01223_244955 THEN say there_are_several_chinese_restaurants_in_town
    support: 2
    probability: 0.5673
    source: compiled
    evidence:
      - camrest-val-504#1
  - rule: IF customer how_about_chinese_food, after there_are_two_restaurants THEN say the_phone_number_for_the_lucky_star
    support: 2
    probability: 0.8063
    alternatives:
      the_lucky_star_is_also_a_cheap_restaurant: 0.1242
    source: compiled
    evidence:
      - camrest-test-573#1
  - rule: IF customer i_would_like_a_moderately_priced_restaurant THEN say there_are_two_moderately_priced_restaurants
    support: 5
    probability: 0.2632
    alternatives:
      there_are_two_restaurants_in_the_cheap_category: 0.2105
      golden_wok_is_a_moderately_priced_restaurant: 0.1579
      the_golden_wok_is_in_the_north_part: 0.1579
    source: compiled
    evidence:
      - camrest-train-4#0
      - camrest-train-65#0
      - camrest-train-68#0
  - rule: IF customer i_would_like_a_moderately_priced_restaurant, after the_golden_wok_is_in_the_north_part THEN say the_nirala_is_a_moderately_priced_restaurant
    support: 5
    probability: 0.442
    alternatives:
      the_golden_wok_is_in_the_north_part: 0.198
      golden_wok_s_phone_number_is_01223_350688: 0.1793
      the_golden_wok_is_located_at_191_histon: 0.1073
    source: compiled
    evidence:
      - camrest-train-160#2
      - camrest-val-449#1
  - rule: IF customer can_you_please_give_me_the_address THEN say the_phone_number_for_meghna_is_01223_727410
    support: 3
    probability: 0.4286
    alternatives:
      the_gardenia_is_located_at_2_rose_crescent: 0.2857
      the_phone_number_is_01223_244955: 0.2857
    source: compiled
    evidence:
      - camrest-train-11#2
      - camrest-train-22#3
      - camrest-train-22#5
  - rule: IF customer can_you_please_give_me_the_address, after they_serve_italian_food THEN say cocum_is_located_at_71_castle_street_city
    support: 3
    probability: 0.6307
    alternatives:
      the_phone_number_is_01223_244955: 0.1688
    source: compiled
    evidence:
      - camrest-train-22#5
  - rule: IF customer can_you_please_give_me_the_address, after da_vinci_pizzeria_serves_italian_food THEN say da_vinci_pizzeria_is_located_at_20_milton
    support: 10
    probability: 0.9276
    source: compiled
    evidence:
      - camrest-train-296#2
  - rule: IF customer can_you_please_give_me_the_address, after la_raza_is_a_spanish_restaurant THEN say the_gardenia_is_located_at_2_rose_crescent
    support: 5
    probability: 0.9687
    source: compiled
    evidence:
      - camrest-train-356#1
      - camrest-val-521#2
  - rule: IF customer can_you_please_give_me_the_address, after frankie_and_bennys_is_an_expensive_italian THEN say the_address_is_cambridge_leisure_park_clifton
    support: 5
    probability: 0.9374
    source: compiled
    evidence:
      - camrest-train-380#3
  - rule: IF customer can_you_please_give_me_the_address, after the_phone_number_for_the_lucky_star THEN say the_lucky_star_is_located_at_cambridge_leisure
    support: 2
    probability: 0.8164
    source: compiled
    evidence:
      - camrest-val-444#2
  - rule: IF customer can_you_please_give_me_the_address, after bangkok_city_serves_thai_food_in_the_centre THEN say bangkok_city_is_located_in_24_green_street
    support: 9
    probability: 0.9286
    source: compiled
    evidence:
      - camrest-val-497#2
  - rule: IF customer can_you_please_give_me_the_address, after the_cow_pizza_kitchen_and_bar THEN say the_cow_pizza_kitchen_and_bar
    support: 3
    probability: 0.7391
    alternatives:
      the_phone_number_is_01223_244955: 0.1371
    source: compiled
    evidence:
      - camrest-test-558#2
  - rule: IF customer can_you_please_give_me_the_address, after chiquito_restaurant_bar_is_a_mexican_restaurant THEN say chiquito_restaurant_bar_is_located_at_2g
    support: 6
    probability: 0.7855
    alternatives:
      the_phone_number_is_01223_244955: 0.1092
    source: compiled
    evidence:
      - camrest-test-605#2
  - rule: IF customer can_you_please_give_me_the_address, topic pizzeria THEN say da_vinci_pizzeria_is_located_at_20_milton
    support: 8
    probability: 0.2343
    alternatives:
      it_s_address_is_victoria_avenue_chesterton: 0.1655
      bloomsbury_restaurant_is_located_at_crowne_plaza: 0.162
      da_vinci_pizzeria_is_in_the_north_part: 0.1353
    source: compiled
    evidence:
      - camrest-train-296#2
  - rule: IF customer can_you_please_give_me_the_address, topic bangkok THEN say bangkok_city_is_located_in_24_green_street
    support: 9
    probability: 0.6239
    alternatives:
      sala_thong_is_an_expensive_restaurant_located: 0.3761
    source: compiled
    evidence:
      - camrest-val-497#2
  - rule: IF customer can_you_please_give_me_the_address, topic bennys THEN say the_address_is_cambridge_leisure_park_clifton
    support: 7
    probability: 0.7759
    alternatives:
      the_postcode: 0.2241
    source: compiled
    evidence:
      - camrest-train-380#3
  - rule: IF customer can_you_please_give_me_the_address, topic chiquito THEN say chiquito_restaurant_bar_is_located_at_2g
    support: 9
    probability: 0.7555
    alternatives:
      peking_restaurant_is_a_chinese_food_restaurant: 0.1132
    source: compiled
    evidence:
      - camrest-test-605#2
  - rule: IF customer goodbye THEN say goodbye_2
    support: 8
    probability: 0.4444
    alternatives:
      good_bye_2: 0.2222
      enjoy_your_meal: 0.1111
      have_a_nice_day: 0.1111
    source: compiled
    evidence:
      - camrest-train-90#4
      - camrest-train-217#2
      - camrest-train-239#3
  - rule: IF customer goodbye, after thank_you_for_using_our_system_goodbye THEN say thank_2
    support: 2
    probability: 0.6482
    alternatives:
      goodbye_2: 0.1398
    source: compiled
    evidence:
      - camrest-train-239#3
  - rule: IF customer goodbye, after you_re_welcome_goodbye THEN say good_bye_2
    support: 4
    probability: 0.4159
    alternatives:
      good_day: 0.1738
      you_re_welcome_enjoy_your_food: 0.1409
      enjoy_your_meal: 0.1324
    source: compiled
    evidence:
      - camrest-train-388#6
      - camrest-train-392#2
      - camrest-val-431#3
  - rule: IF customer goodbye, after thank_2 THEN say good_day
    support: 2
    probability: 0.3713
    alternatives:
      goodbye_2: 0.2413
      good_bye_2: 0.2404
      enjoy_your_meal: 0.1329
    source: compiled
    evidence:
      - camrest-train-405#4
      - camrest-test-597#4
      - camrest-test-607#4
  - rule: IF customer goodbye, after goodbye_2 THEN say good_bye_2
    support: 4
    probability: 0.5824
    alternatives:
      goodbye_2: 0.3504
    source: compiled
    evidence:
      - camrest-val-475#3
  - rule: IF customer no_thank_you_that_is_all_i_need THEN say thank_2
    support: 3
    probability: 0.3
    alternatives:
      thank_you_goodbye_2: 0.3
      good_bye_2: 0.2
      thank_you_for_using_our_system_good_bye: 0.2
    source: compiled
    evidence:
      - camrest-train-22#6
      - camrest-train-46#4
      - camrest-train-63#3
  - rule: IF customer no_thank_you_that_is_all_i_need, after you_re_welcome_good_bye THEN say good_bye_2
    support: 3
    probability: 0.4701
    alternatives:
      thank_you_goodbye_2: 0.2772
      you_re_welcome_have_a_good_day: 0.1826
    source: compiled
    evidence:
      - camrest-train-169#3
  - rule: IF customer no_thank_you_that_is_all_i_need, after curry_prince_is_an_indian_restaurant_2 THEN say thank_you_goodbye_2
    support: 3
    probability: 0.5297
    source: compiled
    evidence:
      - camrest-train-216#4
  - rule: IF customer no_thank_you_that_is_all_i_need, after the_phone_number_is_01223_244955 THEN say thank_you_for_using_the_cambridge_restaurant_2
    support: 7
    probability: 0.2719
    alternatives:
      thank_you_goodbye_2: 0.2332
      you_re_welcome_good_bye: 0.1348
      thank_2: 0.1281
    source: compiled
    evidence:
      - camrest-train-253#4
  - rule: IF customer no_thank_you_that_is_all_i_need, after their_address_is_529_newmarket_road_fen_ditton THEN say good_bye_2
    support: 3
    probability: 0.3917
    alternatives:
      thank_2: 0.1591
      thank_you_goodbye_2: 0.1501
      you_re_welcome_goodbye: 0.1282
    source: compiled
    evidence:
      - camrest-val-439#4
  - rule: IF customer no_thank_you_that_is_all_i_need, after cote_is_located_on_bridge_street_city_centre THEN say thank_you_goodbye_2
    support: 3
    probability: 0.1734
    alternatives:
      thank_2: 0.1635
      you_re_welcome_enjoy_your_food: 0.1607
      you_re_welcome_have_a_good_day: 0.1489
    source: compiled
    evidence:
      - camrest-val-538#3
  - rule: IF customer no_thank_you_that_is_all_i_need, after their_number_is_01223_311911_will THEN say you_re_welcome
    support: 2
    probability: 0.3305
    alternatives:
      thank_2: 0.3025
      thank_you_for_using_our_system_good_bye: 0.1518
      you_re_welcome_good_bye: 0.1106
    source: compiled
    evidence:
      - camrest-test-628#2
  - rule: IF customer looking_for_a_restaurant_in_the_moderate_price THEN say do_you_have_a_preference_on_the_price
    support: 3
    probability: 0.6
    alternatives:
      i_m_sorry_there_are_no_restaurants_matching: 0.4
    source: compiled
    evidence:
      - camrest-train-14#0
      - camrest-train-60#0
      - camrest-train-116#0
  - rule: IF customer looking_for_a_restaurant_in_the_moderate_price, after there_are_three_restaurants_serving_turkish_food THEN say anatolia_and_efes_restaurant_are_moderately
    support: 2
    probability: 0.4734
    alternatives:
      anatolia_is_in_the_moderate_price_range: 0.3825
    source: compiled
    evidence:
      - camrest-train-363#2
  - rule: IF customer i_m_looking_for_a_cheap_restaurant THEN say nandos_is_a_portuguese_restaurant_in_the_south
    support: 4
    probability: 0.3333
    alternatives:
      there_are_two_restaurants: 0.3333
      chiquito_restaurant_bar_is_a_mexican_restaurant: 0.1667
      the_lucky_star_is_also_a_cheap_restaurant: 0.1667
    source: compiled
    evidence:
      - camrest-train-35#0
      - camrest-train-87#0
      - camrest-train-170#1
  - rule: IF customer i_m_looking_for_a_cheap_restaurant, after the_lucky_star_is_also_a_cheap_restaurant THEN say the_lucky_star_is_also_a_cheap_restaurant
    support: 3
    probability: 0.5629
    alternatives:
      nandos_is_a_cheap_restaurant_in_the_south: 0.344
    source: compiled
    evidence:
      - camrest-train-195#1
  - rule: IF customer i_m_looking_for_a_cheap_restaurant, after there_are_several_chinese_restaurants_in_town THEN say the_lucky_star_is_also_a_cheap_restaurant
    support: 3
    probability: 0.701
    source: compiled
    evidence:
      - camrest-val-453#1
  - rule: IF customer i_m_looking_for_a_cheap_restaurant, after the_phone_number_is_01223_244955 THEN say there_are_two_restaurants
    support: 4
    probability: 0.873
    source: compiled
    evidence:
      - camrest-val-470#2
  - rule: IF customer i_m_looking_for_a_cheap_restaurant, topic lucky THEN say the_lucky_star_is_also_a_cheap_restaurant
    support: 4
    probability: 0.3539
    alternatives:
      nandos_is_a_portuguese_restaurant_in_the_south: 0.2902
      nandos_is_a_cheap_restaurant_in_the_south: 0.2615
    source: compiled
    evidence:
      - camrest-train-195#1
      - camrest-train-219#0
      - camrest-train-337#0
  - rule: IF customer i_am_looking_for_a_moderately_priced_restaurant THEN say pizza_hut_cherry_hinton_is_in_the_south
    support: 5
    probability: 0.2778
    alternatives:
      would_you_prefer_italian_or_modern_european_food: 0.2778
      restaurant_alimentum_is_located_at_152_154_hills: 0.1111
      there_are_no_danish_restaurants_in_the_south: 0.1111
    source: compiled
    evidence:
      - camrest-train-69#0
      - camrest-train-88#0
      - camrest-train-115#0
  - rule: IF customer i_am_looking_for_a_german_restaurant THEN say la_margherita_is_an_italian_restaurant
    support: 3
    probability: 0.6
    alternatives:
      there_are_no_cheap_belgian_restaurants_would: 0.4
    source: compiled
    evidence:
      - camrest-train-30#0
      - camrest-train-32#0
      - camrest-train-39#0
  - rule: IF customer no_thank THEN say thank_2
    support: 4
    probability: 0.3333
    alternatives:
      goodbye_2: 0.25
      thank_you_for_using_our_system_good_bye: 0.25
      you_re_welcome: 0.1667
    source: compiled
    evidence:
      - camrest-train-8#3
      - camrest-train-32#3
      - camrest-train-39#1
  - rule: IF customer no_thank, after the_phone_number_for_meghna_is_01223_727410 THEN say goodbye_2
    support: 4
    probability: 0.3026
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.2276
    source: compiled
    evidence:
      - camrest-train-32#3
  - rule: IF customer no_thank, after the_phone_number_is_01223_244955 THEN say thank_you_for_using_our_system_good_bye
    support: 7
    probability: 0.2656
    alternatives:
      thank_you_for_using_our_system: 0.1732
      goodbye_2: 0.1598
      you_re_welcome: 0.1176
    source: compiled
    evidence:
      - camrest-train-53#2
      - camrest-train-72#2
      - camrest-train-204#4
  - rule: IF customer no_thank, after restaurant_two_two_s_address_is_22_chesterton THEN say thank_you_good_bye_2
    support: 2
    probability: 0.4035
    alternatives:
      enjoy_your_meal: 0.2017
      thank_you_for_using_our_system_good_bye: 0.1801
    source: compiled
    evidence:
      - camrest-train-137#5
  - rule: IF customer no_thank, after the_gardenia_is_located_at_2_rose_crescent THEN say thank_you_for_using_our_system_good_bye
    support: 5
    probability: 0.5492
    alternatives:
      you_re_welcome_good_bye: 0.1578
    source: compiled
    evidence:
      - camrest-train-369#2
  - rule: IF customer no_thank, after thanh_binh_s_address_is_17_magdalene_street THEN say thank_you_and_good_bye
    support: 2
    probability: 0.3284
    alternatives:
      goodbye_2: 0.1915
      thank_you_for_using_our_system_good_bye: 0.15
      you_re_welcome_thank_you_for_calling_goodbye: 0.1096
    source: compiled
    evidence:
      - camrest-val-475#2
      - camrest-test-631#5
  - rule: IF customer no_thank, after chiquito_restaurant_bar_is_located_at_2g THEN say you_re_welcome_thank_you_for_calling_goodbye
    support: 2
    probability: 0.2662
    alternatives:
      you_re_welcome: 0.2586
      you_re_welcome_good_bye: 0.1189
      thank_you_and_good_bye: 0.1018
    source: compiled
    evidence:
      - camrest-val-479#2
  - rule: IF customer i_am_looking_for_an_expensive_restaurant THEN say the_grafton_hotel_restaurant_serves_british_food
    support: 5
    probability: 0.5556
    alternatives:
      would_you_prefer_british_indian_or_italian_food: 0.4444
    source: compiled
    evidence:
      - camrest-train-10#1
      - camrest-train-75#0
      - camrest-train-111#0
  - rule: IF customer how_about_indian_food THEN say cocum_is_located_at_71_castle_street_city
    support: 2
    probability: 0.2
    alternatives:
      curry_prince_is_an_indian_restaurant: 0.2
      royal_spice_is_a_cheap_indian_restaurant: 0.2
      royal_spice_is_an_indian_restaurant: 0.2
    source: compiled
    evidence:
      - camrest-train-41#1
      - camrest-train-118#1
      - camrest-train-141#1
  - rule: IF customer how_about_indian_food, after i_m_sorry_there_are_no_restaurants_matching THEN say they_serve_italian_food
    support: 2
    probability: 0.3092
    alternatives:
      sitar_tandoori_is_an_expensive_indian_restaurant: 0.2661
      anatolia_is_located_at_30_bridge_street_city: 0.2412
    source: compiled
    evidence:
      - camrest-train-167#1
  - rule: IF customer how_about_indian_food, after curry_prince_is_an_indian_restaurant_2 THEN say curry_prince_is_an_indian_restaurant
    support: 2
    probability: 0.6224
    alternatives:
      meghna_is_an_indian_restaurant_in_the_west: 0.178
    source: compiled
    evidence:
      - camrest-train-403#2
  - rule: IF customer how_about_asian_oriental_food THEN say dojo_noodle_bar_is_an_asian_oriental_restaurant
    support: 8
    probability: 0.4444
    alternatives:
      saigon_city_serves_asian_oriental_food: 0.4444
      the_phone_number_for_dojo_noodle_bar: 0.1111
    source: compiled
    evidence:
      - camrest-train-5#1
      - camrest-train-55#1
      - camrest-train-128#1
  - rule: IF customer how_about_asian_oriental_food, after cote_is_located_on_bridge_street_city_centre THEN say the_phone_number_for_dojo_noodle_bar
    support: 2
    probability: 0.7248
    source: compiled
    evidence:
      - camrest-train-243#3
  - rule: IF customer yes_please THEN say it_is_at_20_milton_road_chesterton
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-75#1
      - camrest-train-99#2
      - camrest-train-116#3
  - rule: IF customer yes_please, after the_grafton_hotel_restaurant_serves_british_food THEN say grafton_hotel_619_newmarket_road_fen_ditton
    support: 12
    probability: 0.7555
    alternatives:
      it_is_at_20_milton_road_chesterton: 0.2061
    source: compiled
    evidence:
      - camrest-train-75#1
  - rule: IF customer yes_please, after meghna_is_an_indian_restaurant_in_the_west THEN say meghna_is_an_indian_restaurant_in_the_west
    support: 3
    probability: 0.4944
    alternatives:
      bangkok_city_serves_thai_food_in_the_centre: 0.2018
    source: compiled
    evidence:
      - camrest-train-116#3
  - rule: IF customer yes_please, after i_have_found_two_they_are_da_vinci THEN say i_have_found_two_they_are_da_vinci
    support: 4
    probability: 0.585
    alternatives:
      it_is_at_20_milton_road_chesterton: 0.2783
    source: compiled
    evidence:
      - camrest-train-185#2
  - rule: IF customer yes_please, after cote_is_a_french_restaurant_in_the_city THEN say peking_restaurant_is_a_chinese_food_restaurant
    support: 2
    probability: 0.4652
    alternatives:
      their_phone_number_is_01223_302010: 0.4236
    source: compiled
    evidence:
      - camrest-train-209#3
  - rule: IF customer yes_please, after la_raza_is_a_spanish_restaurant THEN say the_gardenia_is_located_at_2_rose_crescent
    support: 5
    probability: 0.9345
    source: compiled
    evidence:
      - camrest-train-220#1
  - rule: IF customer yes_please, after pizza_hut_cherry_hinton_is_in_the_south THEN say pizza_hut_cherry_hinton_is_at_g4_cambridge
    support: 5
    probability: 0.8861
    source: compiled
    evidence:
      - camrest-train-245#3
  - rule: IF customer yes_please, after there_are_several_chinese_restaurants_in_town THEN say the_lucky_star_is_also_a_cheap_restaurant
    support: 2
    probability: 0.5985
    alternatives:
      the_grafton_hotel_restaurant_serves_british_food: 0.1798
    source: compiled
    evidence:
      - camrest-train-375#3
  - rule: IF customer yes_please, after bangkok_city_serves_thai_food_in_the_centre THEN say bangkok_city_serves_thai_food_in_the_centre
    support: 3
    probability: 0.6633
    alternatives:
      thank_2: 0.1121
    source: compiled
    evidence:
      - camrest-test-588#2
  - rule: IF customer yes_please, after da_vinci_pizzeria_serves_italian_food THEN say da_vinci_pizzeria_is_located_at_20_milton
    support: 10
    probability: 0.9297
    source: compiled
    evidence:
      - camrest-test-642#1
  - rule: IF customer yes_please, after the_golden_wok_is_in_the_north_part THEN say the_golden_wok_is_located_at_191_histon
    support: 2
    probability: 0.5465
    alternatives:
      their_phone_number_is_01223_302010: 0.2449
    source: compiled
    evidence:
      - camrest-test-657#1
  - rule: IF customer yes_please, topic pizzeria THEN say da_vinci_pizzeria_is_located_at_20_milton
    support: 5
    probability: 0.1625
    alternatives:
      it_s_address_is_victoria_avenue_chesterton: 0.1164
      i_have_found_two_they_are_da_vinci: 0.1131
      da_vinci_pizzeria_serves_italian_food: 0.1097
    source: compiled
    evidence:
      - camrest-train-185#2
      - camrest-train-396#3
      - camrest-test-642#1
  - rule: IF customer yes_please, topic chiquito THEN say chiquito_restaurant_bar_is_located_at_2g
    support: 6
    probability: 0.4106
    alternatives:
      chiquito_restaurant_bar_is_a_mexican_restaurant: 0.2261
      chiquito_restaurant_bar_serves_mexican_food: 0.1353
    source: compiled
    evidence:
      - camrest-train-170#2
      - camrest-train-170#3
  - rule: IF customer yes_please, topic nirala THEN say the_golden_wok_is_located_at_191_histon
    support: 5
    probability: 0.1665
    alternatives:
      the_phone_number_for_the_nirala_is_01223: 0.1418
      golden_wok_is_in_the_north_area: 0.1249
    source: compiled
    evidence:
      - camrest-test-657#1
  - rule: IF customer no_thank_you_that_s_all_i_need THEN say thank_you_for_using_this_system_goodbye
    support: 6
    probability: 0.375
    alternatives:
      goodbye_2: 0.1875
      you_re_welcome_thank_you_for_calling_goodbye: 0.1875
      you_re_welcome: 0.125
    source: compiled
    evidence:
      - camrest-train-4#3
      - camrest-train-80#3
      - camrest-train-84#4
  - rule: IF customer no_thank_you_that_s_all_i_need, after the_golden_wok_is_located_at_191_histon THEN say you_re_welcome
    support: 5
    probability: 0.6178
    alternatives:
      you_re_welcome_goodbye: 0.1813
      thank_you_for_using_our_system_good_bye: 0.1337
    source: compiled
    evidence:
      - camrest-train-4#3
  - rule: IF customer no_thank_you_that_s_all_i_need, after cote_is_located_on_bridge_street_city_centre THEN say goodbye_2
    support: 4
    probability: 0.2936
    alternatives:
      you_re_welcome_goodbye: 0.2148
      you_re_welcome: 0.1627
      thank_you_for_using_our_system_good_bye: 0.1584
    source: compiled
    evidence:
      - camrest-train-84#4
  - rule: IF customer no_thank_you_that_s_all_i_need, after the_address_for_the_missing_sock_is_finders THEN say thank_you_for_using_our_system_good_bye
    support: 8
    probability: 0.43
    alternatives:
      you_re_welcome_thank_you_for_calling_goodbye: 0.2625
      you_re_welcome_goodbye: 0.1752
    source: compiled
    evidence:
      - camrest-train-106#2
      - camrest-train-336#2
  - rule: IF customer no_thank_you_that_s_all_i_need, after their_postcode THEN say you_re_welcome_thank_you_for_calling_goodbye
    support: 4
    probability: 0.625
    alternatives:
      you_re_welcome: 0.1387
    source: compiled
    evidence:
      - camrest-train-268#4
  - rule: IF customer no_thank_you_that_s_all_i_need, after the_phone_number_for_kymmoy_is_01223_311911 THEN say you_re_welcome_thank_you_for_calling_goodbye
    support: 4
    probability: 0.8918
    source: compiled
    evidence:
      - camrest-train-355#3
  - rule: IF customer no_thank_you_that_s_all_i_need, after the_cow_pizza_kitchen_and_bar THEN say you_re_welcome_thank_you_for_calling_goodbye
    support: 3
    probability: 0.4763
    alternatives:
      you_re_welcome: 0.1961
      goodbye_2: 0.1302
      have_a_nice_day: 0.1069
    source: compiled
    evidence:
      - camrest-val-442#2
  - rule: IF customer no_thank_you_that_s_all_i_need, after the_phone_number_for_the_nirala_is_01223 THEN say thank_you_for_choosing_our_system_good_bye
    support: 7
    probability: 0.5766
    alternatives:
      goodbye_2: 0.1967
      you_re_welcome: 0.1579
    source: compiled
    evidence:
      - camrest-val-462#2
      - camrest-test-612#3
  - rule: IF customer no_thank_you_that_s_all_i_need, after meghna_is_an_indian_restaurant_in_the_west THEN say goodbye_2
    support: 4
    probability: 0.5679
    alternatives:
      the_phone_number_for_meghna_is_01223_727410: 0.1007
    source: compiled
    evidence:
      - camrest-val-491#4
  - rule: IF customer no_thank_you_that_s_all_i_need, after the_address_is_15_magdalene_street_city_centre THEN say goodbye_2
    support: 4
    probability: 0.427
    alternatives:
      you_re_welcome: 0.2697
      thank_you_goodbye_2: 0.1718
    source: compiled
    evidence:
      - camrest-val-520#3
  - rule: IF customer no_thank_you_that_s_all_i_need, after their_address_is_59_hills_road_city_centre THEN say thank_you_for_using_the_cambridge_restaurant_2
    support: 6
    probability: 0.7181
    source: compiled
    evidence:
      - camrest-test-663#3
  - rule: IF customer that_is_all_thank_you_goodbye THEN say goodbye_2
    support: 3
    probability: 0.3333
    alternatives:
      have_a_nice_day: 0.2222
      thank_you_for_using_our_system_goodbye: 0.2222
      you_re_welcome: 0.2222
    source: compiled
    evidence:
      - camrest-train-79#4
      - camrest-train-117#3
      - camrest-train-121#6
  - rule: IF customer that_is_all_thank_you_goodbye, after bloomsbury_restaurant_is_located_at_crowne_plaza THEN say you_re_welcome
    support: 2
    probability: 0.4665
    alternatives:
      thank_you_and_have_a_great_day: 0.2049
      you_re_welcome_good_bye: 0.1733
    source: compiled
    evidence:
      - camrest-train-187#6
  - rule: IF customer that_is_all_thank_you_goodbye, after nandos_is_located_in_the_south_area_address THEN say have_a_nice_day
    support: 3
    probability: 0.3836
    alternatives:
      goodbye_2: 0.1759
    source: compiled
    evidence:
      - camrest-train-337#2
  - rule: IF customer that_is_all_thank_you_goodbye, after chiquito_restaurant_bar_is_located_at_2g THEN say you_re_welcome
    support: 3
    probability: 0.3593
    alternatives:
      you_re_welcome_thank_you_for_calling_goodbye: 0.182
      you_are_welcome_goodbye: 0.1478
      you_re_welcome_good_bye: 0.1234
    source: compiled
    evidence:
      - camrest-train-377#2
  - rule: IF customer that_is_all_thank_you_goodbye, after sitar_tandoori_is_an_expensive_indian_restaurant THEN say thank_you_for_using_the_cambridge_restaurant
    support: 3
    probability: 0.5082
    alternatives:
      thank_you_goodbye_2: 0.1531
    source: compiled
    evidence:
      - camrest-val-528#3
  - rule: IF customer that_is_all_thank_you_goodbye, after backstreet_bistro_is_at_2_sturton_street_city THEN say have_a_nice_day
    support: 2
    probability: 0.4848
    alternatives:
      goodbye_2: 0.246
      thank_you_for_using_our_system_good_bye: 0.128
    source: compiled
    evidence:
      - camrest-test-617#5
  - rule: IF customer i_do_not_care_about_the_price_range THEN say bloomsbury_restaurant_is_an_international
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-3#1
      - camrest-train-21#2
      - camrest-train-46#1
  - rule: IF customer i_do_not_care_about_the_price_range, after there_are_three_restaurants_serving_turkish_food THEN say anatolia_is_in_the_moderate_price_range
    support: 2
    probability: 0.5551
    alternatives:
      anatolia_is_located_at_30_bridge_street_city: 0.3653
    source: compiled
    evidence:
      - camrest-train-91#1
      - camrest-train-292#2
  - rule: IF customer i_do_not_care_about_the_price_range, topic hut THEN say the_cambridge_lodge_restaurant_serves_european
    support: 3
    probability: 0.1378
    alternatives:
      pizza_hut_cherry_hinton_is_in_the_south: 0.131
      would_you_prefer_italian_or_modern_european_food: 0.1097
      the_river_bar_steakhouse_and_grill: 0.1027
    source: compiled
    evidence:
      - camrest-val-409#1
      - camrest-val-445#4
  - rule: IF customer i_am_looking_for_a_cheap_restaurant_2 THEN say there_is_not_a_caribbean_restaurant
    support: 2
    probability: 0.5
    alternatives:
      what_type_of_cuisine_would_you_prefer: 0.5
    source: compiled
    evidence:
      - camrest-train-54#0
      - camrest-train-97#0
      - camrest-train-128#2
  - rule: IF customer i_am_looking_for_a_cheap_restaurant_2, after the_phone_number_for_dojo_noodle_bar THEN say the_phone_number_for_dojo_noodle_bar
    support: 3
    probability: 0.8227
    source: compiled
    evidence:
      - camrest-train-128#2
  - rule: IF customer hello_i_am_looking_for_a_moderately_priced THEN say curry_prince_is_an_indian_restaurant
    support: 3
    probability: 0.4286
    alternatives:
      golden_wok_is_a_moderately_priced_restaurant: 0.2857
      there_are_several_restaurants_in_the_east_part: 0.2857
    source: compiled
    evidence:
      - camrest-train-50#2
      - camrest-train-166#0
      - camrest-train-189#0
  - rule: IF customer hello_i_am_looking_for_an_expensive_restaurant THEN say i_m_sorry_there_are_no_expensive_restaurants
    support: 3
    probability: 0.4286
    alternatives:
      i_m_sorry_there_are_no_restaurants_matching: 0.2857
      there_are_no_restaurants_matching_your_request: 0.2857
    source: compiled
    evidence:
      - camrest-train-2#0
      - camrest-train-46#0
      - camrest-train-66#0
  - rule: IF customer what_is_the_address_phone_number_and_price THEN say sala_thong_is_an_expensive_restaurant_located
    support: 4
    probability: 0.6667
    alternatives:
      the_phone_number_is_01223_244955: 0.3333
    source: compiled
    evidence:
      - camrest-train-51#2
      - camrest-train-78#3
      - camrest-train-80#2
  - rule: IF customer what_is_the_address_phone_number_and_price, after bangkok_city_is_located_in_24_green_street THEN say the_phone_number_is_01223_244955
    support: 2
    probability: 0.5508
    source: compiled
    evidence:
      - camrest-train-80#2
  - rule: IF customer what_is_the_address_phone_number_and_price, after the_grafton_hotel_restaurant_serves_british_food THEN say grafton_hotel_619_newmarket_road_fen_ditton
    support: 12
    probability: 0.8741
    source: compiled
    evidence:
      - camrest-train-111#1
  - rule: IF customer what_is_the_address_phone_number_and_price, after the_missing_sock_is_a_cheap_restaurant THEN say their_phone_number_is_01223_302010
    support: 2
    probability: 0.4336
    alternatives:
      their_number_is_01223_400170_is_there_anything: 0.3014
      the_phone_number_is_01223_244955: 0.1429
    source: compiled
    evidence:
      - camrest-train-203#1
  - rule: IF customer what_is_the_address_phone_number_and_price, after sitar_tandoori_is_an_expensive_indian_restaurant THEN say chiquito_restaurant_bar_is_located_at_2g
    support: 2
    probability: 0.7524
    source: compiled
    evidence:
      - camrest-train-246#1
  - rule: IF customer what_is_the_address_phone_number_and_price, after royal_spice_is_an_indian_restaurant THEN say it_s_address_is_victoria_avenue_chesterton
    support: 5
    probability: 0.6623
    alternatives:
      royal_spice_is_an_indian_restaurant: 0.1657
      restaurant_two_two_s_address_is_22_chesterton: 0.1315
    source: compiled
    evidence:
      - camrest-train-314#1
      - camrest-train-324#4
  - rule: IF customer what_is_the_address_phone_number_and_price, after little_seoul_is_an_expensive_restaurant THEN say little_seoul_is_located_at_108_regent_street
    support: 5
    probability: 0.9177
    source: compiled
    evidence:
      - camrest-train-391#2
  - rule: IF customer what_is_the_address_phone_number_and_price, after restaurant_two_two_serves_french_food THEN say restaurant_two_two_s_address_is_22_chesterton
    support: 6
    probability: 0.796
    alternatives:
      their_number_is_01223_400170_is_there_anything: 0.1061
    source: compiled
    evidence:
      - camrest-test-549#1
  - rule: IF customer i_am_looking_for_a_restaurant_in_any THEN say ali_baba_is_a_lebanese_restaurant
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-79#2
      - camrest-train-83#0
      - camrest-train-136#0
  - rule: IF customer i_m_looking_for_a_moderately_priced_restaurant THEN say there_are_three_moderately_priced_restaurants
    support: 4
    probability: 0.4444
    alternatives:
      curry_prince_is_an_indian_restaurant: 0.3333
      curry_prince_is_a_moderately_priced_restaurant: 0.2222
    source: compiled
    evidence:
      - camrest-train-18#0
      - camrest-train-89#0
      - camrest-train-199#0
  - rule: IF customer what_is_the_address_phone_number_and_postcode THEN say their_address_is_529_newmarket_road_fen_ditton
    support: 4
    probability: 0.5
    alternatives:
      the_address_is_14_16_bridge_street: 0.25
      the_phone_number_is_01223_312598_and_postcode: 0.25
    source: compiled
    evidence:
      - camrest-train-14#2
      - camrest-train-15#1
      - camrest-train-15#2
  - rule: IF customer what_is_the_address_phone_number_and_postcode, after yes_la_tasca_is_a_nice_spanish_restaurant THEN say the_address_is_14_16_bridge_street
    support: 6
    probability: 0.9806
    source: compiled
    evidence:
      - camrest-train-14#2
      - camrest-train-82#2
  - rule: IF customer what_is_the_address_phone_number_and_postcode, after gourmet_burger_kitchen_is_a_restaurant_serving THEN say the_phone_number_is_01223_312598_and_postcode
    support: 5
    probability: 0.8996
    source: compiled
    evidence:
      - camrest-train-15#2
  - rule: IF customer what_is_the_address_phone_number_and_postcode, after it_is_located_in_the_centre_part THEN say their_address_is_36_saint_andrews_street
    support: 4
    probability: 0.714
    alternatives:
      the_address_is_14_16_bridge_street: 0.2365
    source: compiled
    evidence:
      - camrest-train-38#1
  - rule: IF customer what_is_the_address_phone_number_and_postcode, after saint_johns_chop_house_serves_british_food THEN say saint_johns_chop_house_is_a_british_restaurant
    support: 3
    probability: 0.9431
    source: compiled
    evidence:
      - camrest-train-194#3
  - rule: IF customer what_is_the_address_phone_number_and_postcode, after little_seoul_is_a_korean_restaurant THEN say the_address_is_regent_street_city_centre
    support: 2
    probability: 0.9268
    source: compiled
    evidence:
      - camrest-val-478#1
  - rule: IF customer what_is_the_address_phone_number_and_postcode, topic chiquito THEN say chiquito_restaurant_bar_is_located_at_2g
    support: 5
    probability: 0.694
    alternatives:
      the_postcode: 0.1563
    source: compiled
    evidence:
      - camrest-train-340#1
  - rule: IF customer i_would_like_the_phone_number_and_postcode THEN say the_postcode
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-62#1
      - camrest-train-100#2
      - camrest-train-325#3
  - rule: IF customer i_would_like_the_phone_number_and_postcode, after thanh_binh_is_a_vietnamese_restaurant THEN say the_phone_number_is_01223_362456
    support: 3
    probability: 0.9315
    source: compiled
    evidence:
      - camrest-train-100#2
  - rule: IF customer i_would_like_the_phone_number_and_postcode, after yu_garden_is_a_chinese_restaurant THEN say their_address_is_529_newmarket_road_fen_ditton
    support: 7
    probability: 0.9649
    source: compiled
    evidence:
      - camrest-test-597#2
  - rule: IF customer i_would_like_the_phone_number_and_postcode, after the_nirala_is_a_moderately_priced_restaurant THEN say the_phone_number_for_the_nirala_is_01223
    support: 6
    probability: 0.9528
    source: compiled
    evidence:
      - camrest-test-612#2
  - rule: IF customer i_would_like_the_phone_number_and_postcode, topic binh THEN say the_phone_number_is_01223_362456
    support: 3
    probability: 0.3651
    alternatives:
      the_address_is_15_magdalene_street_city_centre: 0.3152
      thanh_binh_s_address_is_17_magdalene_street: 0.2858
    source: compiled
    evidence:
      - camrest-train-100#2
  - rule: IF customer i_would_like_the_phone_number_and_postcode, topic nirala THEN say the_phone_number_for_the_nirala_is_01223
    support: 3
    probability: 0.301
    alternatives:
      the_golden_wok_is_located_at_191_histon: 0.2188
      golden_wok_s_phone_number_is_01223_350688: 0.185
      golden_wok_is_in_the_north_area: 0.1766
    source: compiled
    evidence:
      - camrest-test-612#2
  - rule: IF customer what_is_the_phone_number_and_area THEN say it_is_located_in_the_north_part
    support: 6
    probability: 0.75
    alternatives:
      the_phone_number_for_kymmoy_is_01223_311911: 0.25
    source: compiled
    evidence:
      - camrest-train-1#3
      - camrest-train-19#5
      - camrest-train-47#4
  - rule: IF customer what_is_the_phone_number_and_area, after the_phone_number_is_01223_362456 THEN say it_is_located_in_the_centre_part
    support: 6
    probability: 0.907
    source: compiled
    evidence:
      - camrest-train-121#4
  - rule: IF customer what_is_the_phone_number_and_area, after the_cambridge_lodge_restaurant_serves_european THEN say the_cambridge_lodge_restaurant_is_located
    support: 3
    probability: 0.8659
    source: compiled
    evidence:
      - camrest-train-181#2
  - rule: IF customer what_is_the_phone_number_and_area, after dojo_noodle_bar_is_an_asian_oriental_restaurant THEN say the_phone_number_for_kymmoy_is_01223_311911
    support: 2
    probability: 0.9543
    source: compiled
    evidence:
      - camrest-train-355#2
      - camrest-val-466#2
  - rule: IF customer what_is_the_phone_number_and_area, after the_gardenia_is_located_at_2_rose_crescent THEN say it_is_located_in_the_centre_part
    support: 6
    probability: 0.8841
    source: compiled
    evidence:
      - camrest-val-521#3
  - rule: IF customer what_is_the_phone_number_and_area, after yes_la_tasca_is_a_nice_spanish_restaurant THEN say the_address_is_14_16_bridge_street
    support: 6
    probability: 0.9531
    source: compiled
    evidence:
      - camrest-test-618#1
  - rule: IF customer what_is_the_phone_number_and_area, after la_margherita_is_an_italian_restaurant THEN say prezzo_s_address_is_21_24_northampton_road
    support: 2
    probability: 0.8306
    source: compiled
    evidence:
      - camrest-test-669#4
  - rule: IF customer can_you_give_me_the_address_and_phone THEN say curry_prince_is_located_at_451_newmarket_road
    support: 2
    probability: 0.3333
    alternatives:
      the_lucky_star_is_located_at_cambridge_leisure: 0.3333
      their_phone_number_is_01223_368786_may: 0.3333
    source: compiled
    evidence:
      - camrest-train-6#1
      - camrest-train-9#1
      - camrest-train-12#2
  - rule: IF customer can_you_give_me_the_address_and_phone, after do_you_have_a_preference_on_the_price THEN say curry_prince_is_an_indian_restaurant_2
    support: 2
    probability: 0.6388
    alternatives:
      thanh_binh_is_a_vietnamese_restaurant: 0.1808
    source: compiled
    evidence:
      - camrest-train-12#2
  - rule: IF customer can_you_give_me_the_address_and_phone, after there_are_three_restaurants_serving_turkish_food THEN say anatolia_is_located_at_30_bridge_street_city
    support: 3
    probability: 0.5399
    alternatives:
      i_m_sorry_there_are_no_expensive_restaurants: 0.3315
    source: compiled
    evidence:
      - camrest-train-76#1
      - camrest-train-107#3
  - rule: IF customer can_you_give_me_the_address_and_phone, after the_lucky_star_is_also_a_cheap_restaurant THEN say the_lucky_star_is_located_at_cambridge_leisure
    support: 4
    probability: 0.9422
    source: compiled
    evidence:
      - camrest-train-219#2
      - camrest-val-417#2
  - rule: IF customer can_you_give_me_the_address_and_phone, after their_phone_number_is_01223_368786_may THEN say thanh_binh_s_address_is_17_magdalene_street
    support: 2
    probability: 0.7427
    source: compiled
    evidence:
      - camrest-val-530#2
  - rule: IF customer can_you_give_me_the_address_and_phone, after little_seoul_is_a_korean_restaurant THEN say little_seoul_is_located_at_108_regent_street
    support: 3
    probability: 0.8606
    source: compiled
    evidence:
      - camrest-test-667#2
  - rule: IF customer can_you_give_me_the_address_and_phone, topic lucky THEN say the_lucky_star_is_located_at_cambridge_leisure
    support: 6
    probability: 0.2563
    alternatives:
      nandos_is_located_in_the_south_area_address: 0.2302
      the_address_is_cambridge_leisure_park_clifton_2: 0.2192
    source: compiled
    evidence:
      - camrest-train-219#2
      - camrest-val-417#2
  - rule: IF customer can_you_give_me_the_address_and_phone, topic nirala THEN say the_golden_wok_is_located_at_191_histon
    support: 6
    probability: 0.1943
    alternatives:
      the_phone_number_for_the_nirala_is_01223: 0.1616
      golden_wok_is_in_the_north_area: 0.1474
      golden_wok_s_phone_number_is_01223_350688: 0.1079
    source: compiled
    evidence:
      - camrest-train-9#1
  - rule: IF customer thank_you_very_much THEN say thank_you_goodbye_2
    support: 5
    probability: 0.5556
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.2222
      you_re_very_welcome_good_bye: 0.2222
    source: compiled
    evidence:
      - camrest-train-9#2
      - camrest-train-18#2
      - camrest-train-48#3
  - rule: IF customer thank_you_very_much, after the_golden_wok_is_located_at_191_histon THEN say you_re_welcome_good_bye
    support: 2
    probability: 0.4277
    alternatives:
      thank_you_good_bye_2: 0.1694
      thank_you_for_using_our_system_good_bye: 0.13
    source: compiled
    evidence:
      - camrest-train-9#2
  - rule: IF customer thank_you_very_much, after sala_thong_is_an_expensive_restaurant_located THEN say enjoy_your_meal
    support: 2
    probability: 0.3995
    alternatives:
      you_are_welcome_goodbye: 0.3011
      thank_you_for_using_our_system_good_bye: 0.178
    source: compiled
    evidence:
      - camrest-train-48#3
  - rule: IF customer thank_you_very_much, after restaurant_alimentum_is_located_at_152_154_hills THEN say you_re_very_welcome_good_bye
    support: 3
    probability: 0.6227
    alternatives:
      thank_you_goodbye_2: 0.2464
    source: compiled
    evidence:
      - camrest-train-103#2
      - camrest-val-515#3
  - rule: IF customer thank_you_very_much, after their_number_is_01223_311911_will THEN say thank_you_for_using_the_cambridge_restaurant
    support: 3
    probability: 0.3268
    alternatives:
      you_re_welcome_good_bye: 0.1719
      thank_you_good_bye_2: 0.1677
      thank_2: 0.1637
    source: compiled
    evidence:
      - camrest-train-234#3
  - rule: IF customer is_that_in_the_east_part_of_town THEN say there_are_several_restaurants_in_the_east_part
    support: 2
    probability: 0.3333
    alternatives:
      there_are_two_restaurants_serving_italian_food: 0.3333
      yu_garden_is_a_chinese_restaurant: 0.3333
    source: compiled
    evidence:
      - camrest-train-118#3
      - camrest-train-161#1
      - camrest-train-176#0
  - rule: IF customer is_that_in_the_east_part_of_town, after cocum_is_located_at_71_castle_street_city THEN say meghna_is_an_indian_restaurant_in_the_west
    support: 2
    probability: 0.6574
    source: compiled
    evidence:
      - camrest-train-118#3
  - rule: IF customer is_that_in_the_east_part_of_town, after their_address_is_529_newmarket_road_fen_ditton THEN say yu_garden_is_a_chinese_restaurant
    support: 2
    probability: 0.7714
    source: compiled
    evidence:
      - camrest-val-428#2
  - rule: IF customer how_about_italian_food THEN say frankie_and_bennys_is_an_expensive_italian
    support: 4
    probability: 0.3333
    alternatives:
      da_vinci_pizzeria_serves_italian_food: 0.25
      la_margherita_is_an_italian_restaurant: 0.25
      what_area_would: 0.1667
    source: compiled
    evidence:
      - camrest-train-27#1
      - camrest-train-45#2
      - camrest-train-147#2
  - rule: IF customer how_about_italian_food, after what_type_of_food_would THEN say la_margherita_is_an_italian_restaurant
    support: 3
    probability: 0.7141
    alternatives:
      what_area_would: 0.1773
    source: compiled
    evidence:
      - camrest-test-669#3
  - rule: IF customer how_about_italian_food, topic hut THEN say pizza_hut_cherry_hinton_is_in_the_south
    support: 3
    probability: 0.1499
    alternatives:
      the_cambridge_lodge_restaurant_serves_european: 0.1215
      would_you_prefer_italian_or_modern_european_food: 0.1158
      the_river_bar_steakhouse_and_grill: 0.1054
    source: compiled
    evidence:
      - camrest-test-567#1
  - rule: IF customer what_type_of_food_do_they_serve THEN say they_serve_italian_food
    support: 5
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-4#1
      - camrest-train-62#2
      - camrest-train-66#3
  - rule: IF customer what_type_of_food_do_they_serve, after there_are_several_restaurants_in_the_east_part THEN say chiquito_restaurant_bar_is_a_mexican_restaurant
    support: 2
    probability: 0.4009
    alternatives:
      fitzbillies_restaurant_serves_british_food: 0.3237
      the_golden_wok_is_in_the_north_part: 0.1143
    source: compiled
    evidence:
      - camrest-train-73#1
  - rule: IF customer what_type_of_food_do_they_serve, after the_missing_sock_is_a_cheap_restaurant THEN say the_address_for_the_missing_sock_is_finders
    support: 10
    probability: 0.9515
    source: compiled
    evidence:
      - camrest-train-180#1
  - rule: IF customer what_type_of_food_do_they_serve, after chiquito_restaurant_bar_is_a_mexican_restaurant THEN say chiquito_restaurant_bar_is_located_at_2g
    support: 6
    probability: 0.8801
    source: compiled
    evidence:
      - camrest-train-377#1
  - rule: IF customer what_type_of_food_do_they_serve, after saint_johns_chop_house_serves_british_food THEN say saint_johns_chop_house_is_a_british_restaurant
    support: 3
    probability: 0.9311
    source: compiled
    evidence:
      - camrest-test-629#3
  - rule: IF customer what_type_of_food_do_they_serve, topic bangkok THEN say bangkok_city_serves_thai_food_in_the_centre
    support: 2
    probability: 0.6137
    alternatives:
      bangkok_city_is_located_in_24_green_street: 0.2364
      sala_thong_is_an_expensive_restaurant_located: 0.1498
    source: compiled
    evidence:
      - camrest-train-66#3
  - rule: IF customer may_i_have_the_address_and_phone_number THEN say da_vinci_pizzeria_is_located_at_20_milton
    support: 2
    probability: 0.5
    alternatives:
      pizza_hut_cherry_hinton_is_at_g4_cambridge: 0.5
    source: compiled
    evidence:
      - camrest-train-36#1
      - camrest-train-85#2
      - camrest-train-192#3
  - rule: IF customer may_i_have_the_address_and_phone_number, after they_are_in_the_cheap_price_range THEN say nandos_is_located_in_the_south_area_address
    support: 3
    probability: 0.5967
    alternatives:
      da_vinci_pizzeria_is_located_at_20_milton: 0.3197
    source: compiled
    evidence:
      - camrest-train-85#2
  - rule: IF customer may_i_have_the_address_and_phone_number, after la_raza_is_a_spanish_restaurant THEN say the_gardenia_s_phone_number_is_01223_356354
    support: 2
    probability: 0.8945
    source: compiled
    evidence:
      - camrest-train-192#3
  - rule: IF customer may_i_have_the_address_and_phone_number, after la_margherita_is_an_italian_restaurant THEN say the_address_is_15_magdalene_street_city_centre
    support: 3
    probability: 0.8795
    source: compiled
    evidence:
      - camrest-train-316#1
  - rule: IF customer may_i_have_the_address_and_phone_number, after the_grafton_hotel_restaurant_serves_british_food THEN say grafton_hotel_619_newmarket_road_fen_ditton
    support: 12
    probability: 0.9092
    source: compiled
    evidence:
      - camrest-train-321#2
  - rule: IF customer may_i_have_the_address_and_phone_number, after bangkok_city_serves_thai_food_in_the_centre THEN say sala_thong_is_an_expensive_restaurant_located
    support: 4
    probability: 0.7874
    alternatives:
      the_gardenia_s_phone_number_is_01223_356354: 0.1544
    source: compiled
    evidence:
      - camrest-val-498#2
  - rule: IF customer may_i_have_the_address_and_phone_number, after curry_prince_is_an_indian_restaurant THEN say curry_prince_is_located_at_451_newmarket_road
    support: 6
    probability: 0.8815
    source: compiled
    evidence:
      - camrest-test-611#2
  - rule: IF customer may_i_have_the_address_and_phone_number, after there_is_restaurant_alimentum_which_is_a_modern THEN say pizza_hut_cherry_hinton_is_at_g4_cambridge
    support: 3
    probability: 0.9081
    source: compiled
    evidence:
      - camrest-test-668#1
  - rule: IF customer may_i_have_the_address_and_phone_number, topic curry THEN say curry_prince_is_located_at_451_newmarket_road
    support: 7
    probability: 0.1601
    alternatives:
      the_address_for_the_missing_sock_is_finders: 0.1531
      grafton_hotel_619_newmarket_road_fen_ditton: 0.1509
      their_address_is_thompsons_lane_fen_ditton: 0.1274
    source: compiled
    evidence:
      - camrest-train-321#2
      - camrest-test-611#2
  - rule: IF customer i_m_looking_for_a_restaurant_the_serves THEN say la_raza_is_a_spanish_restaurant
    support: 4
    probability: 0.5
    alternatives:
      yes_la_tasca_is_a_nice_spanish_restaurant: 0.5
    source: compiled
    evidence:
      - camrest-train-17#0
      - camrest-train-81#0
      - camrest-train-157#2
  - rule: IF customer i_m_looking_for_a_restaurant_the_serves, after i_m_sorry_there_are_no_restaurants_matching THEN say yes_la_tasca_is_a_nice_spanish_restaurant
    support: 4
    probability: 0.8287
    source: compiled
    evidence:
      - camrest-train-157#2
  - rule: IF customer how_about_a_restaurant_that_serves_european_food THEN say the_cambridge_lodge_restaurant_serves_european
    support: 2
    probability: 0.5
    alternatives:
      the_river_bar_steakhouse_and_grill: 0.5
    source: compiled
    evidence:
      - camrest-train-49#1
      - camrest-train-85#1
      - camrest-train-113#2
  - rule: IF customer how_about_a_restaurant_that_serves_european_food, after there_are_no_cheap_belgian_restaurants_would THEN say the_river_bar_steakhouse_and_grill
    support: 2
    probability: 0.7499
    alternatives:
      do_you_have_a_preference_on_the_price: 0.1354
    source: compiled
    evidence:
      - camrest-train-123#1
  - rule: IF customer i_need_the_address_and_phone_number THEN say the_address_is_hotel_felix_whitehouse_lane
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-19#0
      - camrest-train-32#2
      - camrest-train-73#3
  - rule: IF customer i_need_the_address_and_phone_number, after meghna_is_an_indian_restaurant_in_the_west THEN say the_phone_number_for_meghna_is_01223_727410
    support: 10
    probability: 0.9133
    source: compiled
    evidence:
      - camrest-train-32#2
  - rule: IF customer i_need_the_address_and_phone_number, after their_phone_number_is_01223_368786_may THEN say thanh_binh_s_address_is_17_magdalene_street
    support: 2
    probability: 0.7619
    source: compiled
    evidence:
      - camrest-train-136#3
  - rule: IF customer i_need_the_address_and_phone_number, after the_cambridge_lodge_restaurant_serves_european THEN say the_address_is_cambridge_lodge_hotel_139
    support: 7
    probability: 0.9251
    source: compiled
    evidence:
      - camrest-train-343#3
  - rule: IF customer i_need_the_address_and_phone_number, after peking_restaurant_is_a_chinese_food_restaurant THEN say peking_restaurant_is_a_chinese_food_restaurant
    support: 2
    probability: 0.8094
    source: compiled
    evidence:
      - camrest-val-448#2
  - rule: IF customer i_need_the_address_and_phone_number, topic hut THEN say the_address_is_cambridge_lodge_hotel_139
    support: 5
    probability: 0.135
    alternatives:
      pizza_hut_cherry_hinton_is_at_g4_cambridge: 0.1242
      restaurant_alimentum_is_located_at_152_154_hills: 0.1064
    source: compiled
    evidence:
      - camrest-train-343#3
      - camrest-val-414#0
  - rule: IF customer i_need_the_address_and_phone_number, topic binh THEN say thanh_binh_s_address_is_17_magdalene_street
    support: 5
    probability: 0.4065
    alternatives:
      the_address_is_15_magdalene_street_city_centre: 0.3405
      the_phone_number_is_01223_362456: 0.2163
    source: compiled
    evidence:
      - camrest-train-136#3
  - rule: IF customer i_need_the_address_and_phone_number, topic chop THEN say the_phone_number_for_meghna_is_01223_727410
    support: 5
    probability: 0.198
    alternatives:
      their_address_is_36_saint_andrews_street: 0.1745
      prezzo_s_address_is_21_24_northampton_road: 0.1617
      the_address_is_3_34_saint_andrews_street: 0.1375
    source: compiled
    evidence:
      - camrest-train-32#2
      - camrest-train-264#0
  - rule: IF customer can_i_have_the_address_and_phone_number THEN say the_phone_number_is_01223_244955
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-87#3
      - camrest-train-183#1
      - camrest-train-213#2
  - rule: IF customer can_i_have_the_address_and_phone_number, after the_lucky_star_is_also_a_cheap_restaurant THEN say the_address_is_cambridge_leisure_park_clifton_2
    support: 5
    probability: 0.9399
    source: compiled
    evidence:
      - camrest-train-87#3
  - rule: IF customer can_i_have_the_address_and_phone_number, after the_cambridge_lodge_restaurant_is_located THEN say the_cambridge_lodge_restaurant_is_located
    support: 2
    probability: 0.6591
    alternatives:
      the_address_is_cambridge_lodge_hotel_139: 0.2135
    source: compiled
    evidence:
      - camrest-train-213#2
  - rule: IF customer can_i_have_the_address_and_phone_number, after the_missing_sock_is_a_cheap_restaurant THEN say the_address_for_the_missing_sock_is_finders
    support: 10
    probability: 0.7401
    alternatives:
      the_phone_number_is_01223_244955: 0.132
      their_number_is_01223_400170_is_there_anything: 0.1027
    source: compiled
    evidence:
      - camrest-val-435#1
      - camrest-test-610#2
  - rule: IF customer can_i_have_the_address_and_phone_number, after the_cambridge_lodge_restaurant_serves_european THEN say the_address_is_cambridge_lodge_hotel_139
    support: 7
    probability: 0.6398
    alternatives:
      the_cambridge_lodge_restaurant_is_located: 0.3194
    source: compiled
    evidence:
      - camrest-val-445#5
  - rule: IF customer can_i_have_the_address_and_phone_number, after royal_spice_is_an_indian_restaurant THEN say da_vinci_pizzeria_serves_italian_food
    support: 3
    probability: 0.791
    source: compiled
    evidence:
      - camrest-test-614#1
  - rule: IF customer can_i_have_the_address_and_phone_number, after backstreet_bistro_is_at_2_sturton_street_city THEN say backstreet_bistro_is_at_2_sturton_street_city
    support: 2
    probability: 0.8944
    source: compiled
    evidence:
      - camrest-test-653#1
  - rule: IF customer can_i_have_the_address_and_phone_number, topic hut THEN say the_address_is_cambridge_lodge_hotel_139
    support: 5
    probability: 0.1618
    alternatives:
      pizza_hut_cherry_hinton_is_at_g4_cambridge: 0.1481
      restaurant_alimentum_is_located_at_152_154_hills: 0.123
      the_cow_pizza_kitchen_and_bar: 0.1073
    source: compiled
    evidence:
      - camrest-train-401#3
      - camrest-val-445#5
  - rule: IF customer yes_i_would_like_the_address_and_phone THEN say pizza_hut_cherry_hinton_is_at_g4_cambridge
    support: 2
    probability: 0.25
    alternatives:
      the_address_is_cambridge_lodge_hotel_139: 0.25
      the_gardenia_is_located_at_2_rose_crescent: 0.25
      their_phone_number_is_01223_368786_may: 0.25
    source: compiled
    evidence:
      - camrest-train-8#2
      - camrest-train-23#2
      - camrest-train-81#2
  - rule: IF customer yes_i_would_like_the_address_and_phone, after thanh_binh_serves_vietnamese_food_and_is_located THEN say the_address_is_15_magdalene_street_city_centre
    support: 2
    probability: 0.788
    source: compiled
    evidence:
      - camrest-train-23#2
  - rule: IF customer yes_i_would_like_the_address_and_phone, after it_is_located_in_the_centre_part THEN say the_gardenia_is_located_at_2_rose_crescent
    support: 2
    probability: 0.7789
    source: compiled
    evidence:
      - camrest-train-81#2
  - rule: IF customer yes_i_would_like_the_address_and_phone, after thanh_binh_is_a_vietnamese_restaurant THEN say their_phone_number_is_01223_368786_may
    support: 3
    probability: 0.8435
    source: compiled
    evidence:
      - camrest-train-136#2
  - rule: IF customer yes_i_would_like_the_address_and_phone, after restaurant_two_two_serves_french_food THEN say restaurant_two_two_s_address_is_22_chesterton
    support: 6
    probability: 0.9334
    source: compiled
    evidence:
      - camrest-train-137#4
  - rule: IF customer yes_i_would_like_the_address_and_phone, after saint_johns_chop_house_serves_british_food THEN say saint_johns_chop_house_is_a_british_restaurant
    support: 3
    probability: 0.9116
    source: compiled
    evidence:
      - camrest-train-146#3
  - rule: IF customer yes_i_would_like_the_address_and_phone, after there_are_two_moderately_priced_restaurants THEN say the_phone_number_for_the_nirala_is_01223
    support: 3
    probability: 0.3955
    alternatives:
      the_golden_wok_is_located_at_191_histon: 0.2688
      saint_johns_chop_house_is_a_british_restaurant: 0.2565
    source: compiled
    evidence:
      - camrest-train-175#1
      - camrest-train-262#1
  - rule: IF customer yes_i_would_like_the_address_and_phone, after the_phone_number_for_the_nirala_is_01223 THEN say their_phone_number_is_01223_368786_may
    support: 2
    probability: 0.5804
    alternatives:
      the_phone_number_for_the_nirala_is_01223: 0.2162
    source: compiled
    evidence:
      - camrest-train-175#2
  - rule: IF customer yes_i_would_like_the_address_and_phone, after darrys_cookhouse_and_wine_shop THEN say darrys_cookhouse_and_wine_shop
    support: 3
    probability: 0.4212
    alternatives:
      the_address_is_cambridge_lodge_hotel_139: 0.2804
      their_phone_number_is_01223_368786_may: 0.2261
    source: compiled
    evidence:
      - camrest-train-193#2
      - camrest-test-541#2
  - rule: IF customer yes_i_would_like_the_address_and_phone, after da_vinci_pizzeria_serves_italian_food THEN say da_vinci_pizzeria_is_located_at_20_milton
    support: 10
    probability: 0.9184
    source: compiled
    evidence:
      - camrest-train-198#2
  - rule: IF customer yes_i_would_like_the_address_and_phone, after curry_prince_is_an_indian_restaurant_2 THEN say the_address_is_cambridge_lodge_hotel_139
    support: 2
    probability: 0.7306
    source: compiled
    evidence:
      - camrest-train-289#4
  - rule: IF customer yes_i_would_like_the_address_and_phone, after la_raza_is_a_spanish_restaurant THEN say the_gardenia_is_located_at_2_rose_crescent
    support: 6
    probability: 0.9598
    source: compiled
    evidence:
      - camrest-val-484#2
  - rule: IF customer yes_i_would_like_the_address_and_phone, after ali_baba_is_a_lebanese_restaurant THEN say their_address_is_59_hills_road_city_centre
    support: 4
    probability: 0.9365
    source: compiled
    evidence:
      - camrest-test-663#2
  - rule: IF customer yes_i_would_like_the_address_and_phone, topic pizzeria THEN say da_vinci_pizzeria_is_located_at_20_milton
    support: 10
    probability: 0.222
    alternatives:
      it_s_address_is_victoria_avenue_chesterton: 0.1572
      bloomsbury_restaurant_is_located_at_crowne_plaza: 0.1516
      da_vinci_pizzeria_is_in_the_north_part: 0.1252
    source: compiled
    evidence:
      - camrest-train-198#2
  - rule: IF customer yes_i_would_like_the_address_and_phone, topic chiquito THEN say chiquito_restaurant_bar_is_located_at_2g
    support: 11
    probability: 0.754
    alternatives:
      peking_restaurant_is_a_chinese_food_restaurant: 0.1136
    source: compiled
    evidence:
      - camrest-test-626#2
  - rule: IF customer yes_i_would_like_the_address_and_phone, topic nirala THEN say the_golden_wok_is_located_at_191_histon
    support: 8
    probability: 0.2521
    alternatives:
      the_phone_number_for_the_nirala_is_01223: 0.25
      golden_wok_is_in_the_north_area: 0.2056
      golden_wok_s_phone_number_is_01223_350688: 0.1667
    source: compiled
    evidence:
      - camrest-train-175#1
      - camrest-train-175#2
      - camrest-train-262#1
  - rule: IF customer what_is_their_address_and_phone_number THEN say nandos_is_located_in_the_south_area_address
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-56#1
      - camrest-train-118#2
      - camrest-train-149#2
  - rule: IF customer what_is_their_address_and_phone_number, after it_is_located_in_the_centre_part THEN say their_address_is_36_saint_andrews_street
    support: 4
    probability: 0.9264
    source: compiled
    evidence:
      - camrest-train-56#1
  - rule: IF customer what_is_their_address_and_phone_number, after they_serve_italian_food THEN say cocum_is_located_at_71_castle_street_city
    support: 3
    probability: 0.7807
    source: compiled
    evidence:
      - camrest-train-118#2
  - rule: IF customer what_is_their_address_and_phone_number, after saint_johns_chop_house_serves_british_food THEN say prezzo_s_address_is_21_24_northampton_road
    support: 3
    probability: 0.9063
    source: compiled
    evidence:
      - camrest-train-149#2
  - rule: IF customer what_is_their_address_and_phone_number, after bloomsbury_restaurant_is_an_international THEN say bloomsbury_restaurant_is_located_at_crowne_plaza
    support: 3
    probability: 0.7502
    alternatives:
      their_address_is_36_saint_andrews_street: 0.1246
    source: compiled
    evidence:
      - camrest-train-187#2
  - rule: IF customer what_is_their_address_and_phone_number, after thanh_binh_is_a_vietnamese_restaurant THEN say thanh_binh_s_address_is_17_magdalene_street
    support: 7
    probability: 0.9372
    source: compiled
    evidence:
      - camrest-train-386#1
  - rule: IF customer what_is_their_address_and_phone_number, after da_vinci_pizzeria_serves_italian_food THEN say da_vinci_pizzeria_is_located_at_20_milton
    support: 10
    probability: 0.9472
    source: compiled
    evidence:
      - camrest-val-425#3
  - rule: IF customer what_is_their_address_and_phone_number, after little_seoul_is_a_korean_restaurant THEN say little_seoul_is_located_at_108_regent_street
    support: 3
    probability: 0.8925
    source: compiled
    evidence:
      - camrest-val-433#1
  - rule: IF customer what_is_their_address_and_phone_number, topic pizzeria THEN say da_vinci_pizzeria_is_located_at_20_milton
    support: 6
    probability: 0.2573
    alternatives:
      bloomsbury_restaurant_is_located_at_crowne_plaza: 0.1887
      it_s_address_is_victoria_avenue_chesterton: 0.1818
      da_vinci_pizzeria_is_in_the_north_part: 0.1519
    source: compiled
    evidence:
      - camrest-train-187#2
      - camrest-val-425#3
  - rule: IF customer what_is_their_address_and_phone_number, topic curry THEN say curry_prince_is_located_at_451_newmarket_road
    support: 7
    probability: 0.1613
    alternatives:
      the_address_for_the_missing_sock_is_finders: 0.1541
      grafton_hotel_619_newmarket_road_fen_ditton: 0.1501
      their_address_is_thompsons_lane_fen_ditton: 0.1295
    source: compiled
    evidence:
      - camrest-val-422#3
      - camrest-val-494#1
  - rule: IF customer what_is_their_address_and_phone_number, topic binh THEN say thanh_binh_s_address_is_17_magdalene_street
    support: 6
    probability: 0.4102
    alternatives:
      the_address_is_15_magdalene_street_city_centre: 0.3488
      the_phone_number_is_01223_362456: 0.2157
    source: compiled
    evidence:
      - camrest-train-386#1
  - rule: IF customer what_is_their_phone_number THEN say their_number_is_01223_400170_is_there_anything
    support: 3
    probability: 0.6
    alternatives:
      the_phone_number_for_the_nirala_is_01223: 0.4
    source: compiled
    evidence:
      - camrest-train-42#1
      - camrest-train-65#3
      - camrest-train-112#1
  - rule: IF customer what_is_their_phone_number, after the_nirala_is_a_moderately_priced_restaurant THEN say the_phone_number_for_the_nirala_is_01223
    support: 6
    probability: 0.972
    source: compiled
    evidence:
      - camrest-train-65#3
      - camrest-val-449#3
  - rule: IF customer what_is_their_phone_number, after the_lucky_star_is_also_a_cheap_restaurant THEN say the_address_is_cambridge_leisure_park_clifton_2
    support: 5
    probability: 0.8135
    alternatives:
      the_address_is_cambridge_leisure_park_clifton: 0.1462
    source: compiled
    evidence:
      - camrest-val-453#2
  - rule: IF customer what_is_their_phone_number, after frankie_and_bennys_is_an_expensive_italian THEN say the_address_is_cambridge_leisure_park_clifton
    support: 5
    probability: 0.9566
    source: compiled
    evidence:
      - camrest-val-523#2
  - rule: IF customer what_is_their_phone_number, after i_have_found_two_they_are_da_vinci THEN say i_have_found_two_they_are_da_vinci
    support: 4
    probability: 0.9403
    source: compiled
    evidence:
      - camrest-test-590#2
  - rule: IF customer what_is_their_phone_number, after gourmet_burger_kitchen_is_a_restaurant_serving THEN say the_phone_number_is_01223_312598_and_postcode
    support: 4
    probability: 0.9522
    source: compiled
    evidence:
      - camrest-test-664#2
  - rule: IF customer what_is_their_phone_number, topic bennys THEN say the_address_is_cambridge_leisure_park_clifton
    support: 4
    probability: 0.6902
    alternatives:
      the_postcode: 0.3098
    source: compiled
    evidence:
      - camrest-val-523#2
  - rule: IF customer what_is_their_phone_number, topic nirala THEN say the_phone_number_for_the_nirala_is_01223
    support: 6
    probability: 0.2884
    alternatives:
      the_golden_wok_is_located_at_191_histon: 0.2178
      golden_wok_s_phone_number_is_01223_350688: 0.1857
      golden_wok_is_in_the_north_area: 0.184
    source: compiled
    evidence:
      - camrest-train-65#3
      - camrest-val-449#3
  - rule: IF customer that_s_it_thank_you_goodbye THEN say thank_you_for_using_the_cambridge_restaurant
    support: 5
    probability: 0.5
    alternatives:
      you_re_welcome_good_bye: 0.3
      you_are_welcome_goodbye: 0.2
    source: compiled
    evidence:
      - camrest-train-55#3
      - camrest-train-125#4
      - camrest-train-133#3
  - rule: IF customer that_s_it_thank_you_goodbye, after their_number_is_01223_311911_will THEN say thank_you_for_using_the_cambridge_restaurant_2
    support: 6
    probability: 0.5182
    alternatives:
      you_re_welcome_good_bye: 0.3793
    source: compiled
    evidence:
      - camrest-train-133#3
  - rule: IF customer that_s_it_thank_you_goodbye, after their_address_is_thompsons_lane_fen_ditton THEN say thank_you_for_using_the_cambridge_restaurant_2
    support: 7
    probability: 0.5145
    alternatives:
      you_re_welcome_good_bye: 0.2585
      you_re_welcome_goodbye: 0.1338
    source: compiled
    evidence:
      - camrest-train-158#4
  - rule: IF customer that_s_it_thank_you_goodbye, after the_address_is_cambridge_lodge_hotel_139 THEN say you_re_welcome_good_bye
    support: 3
    probability: 0.433
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.2102
      thank_you_goodbye_2: 0.1119
    source: compiled
    evidence:
      - camrest-train-273#2
  - rule: IF customer that_s_it_thank_you_goodbye, after cote_is_located_on_bridge_street_city_centre THEN say you_are_welcome_goodbye
    support: 2
    probability: 0.3833
    alternatives:
      you_re_welcome_good_bye: 0.1883
      you_re_welcome_goodbye: 0.1808
      thank_you_for_using_our_system_good_bye: 0.1157
    source: compiled
    evidence:
      - camrest-train-291#5
      - camrest-train-305#2
  - rule: IF customer that_s_it_thank_you_goodbye, after their_address_is_quayside_off_bridge_street THEN say you_re_welcome_good_bye
    support: 3
    probability: 0.7741
    source: compiled
    evidence:
      - camrest-train-370#4
  - rule: IF customer that_s_it_thank_you_goodbye, after curry_prince_is_located_at_451_newmarket_road THEN say goodbye_2
    support: 3
    probability: 0.3157
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.2764
      thank_you_goodbye_2: 0.2155
    source: compiled
    evidence:
      - camrest-test-611#3
  - rule: IF customer that_s_it_thank_you_goodbye, after prezzo_s_address_is_21_24_northampton_road THEN say thank_you_for_using_our_system_good_bye
    support: 7
    probability: 0.7998
    source: compiled
    evidence:
      - camrest-test-666#2
  - rule: IF customer i_am_looking_for_a_restaurant THEN say royal_spice_is_an_indian_restaurant
    support: 2
    probability: 0.5
    alternatives:
      the_lucky_star_is_also_a_cheap_restaurant: 0.5
    source: compiled
    evidence:
      - camrest-train-87#2
      - camrest-train-98#0
      - camrest-train-253#0
  - rule: IF customer i_am_looking_for_a_restaurant, after do_you_have_a_preference_on_the_price THEN say the_lucky_star_is_also_a_cheap_restaurant
    support: 2
    probability: 0.4407
    alternatives:
      there_are_no_danish_restaurants_in_the_south: 0.2892
      there_are_several_restaurants_in_the_east_part: 0.119
    source: compiled
    evidence:
      - camrest-train-87#2
  - rule: IF customer i_want_to_find_a_restaurant THEN say i_m_sorry_there_are_no_restaurants_matching
    support: 3
    probability: 0.375
    alternatives:
      there_are_no_restaurants_serving_vegetarian_food: 0.375
      there_are_three_restaurants_serving_turkish_food: 0.25
    source: compiled
    evidence:
      - camrest-train-47#0
      - camrest-train-76#0
      - camrest-train-91#0
  - rule: IF customer i_would_like_an_expensive_restaurant THEN say chiquito_restaurant_bar_is_a_mexican_restaurant
    support: 3
    probability: 0.2308
    alternatives:
      do_you_have_any_particular_food_type: 0.2308
      the_royal_standard_is_located_at_290_mill: 0.2308
      what_type_of_food_are_you_looking: 0.1538
    source: compiled
    evidence:
      - camrest-train-73#0
      - camrest-train-86#0
      - camrest-train-92#0
  - rule: IF customer what_is_the_postcode THEN say the_postcode
    support: 6
    probability: 0.5
    alternatives:
      their_postcode: 0.5
    source: compiled
    evidence:
      - camrest-train-57#1
      - camrest-train-69#3
      - camrest-train-156#3
  - rule: IF customer what_is_the_postcode, after anatolia_is_located_at_30_bridge_street_city THEN say their_postcode
    support: 6
    probability: 0.9447
    source: compiled
    evidence:
      - camrest-train-156#3
  - rule: IF customer what_is_the_postcode, after the_grafton_hotel_restaurant_serves_british_food THEN say their_postcode
    support: 6
    probability: 0.9222
    source: compiled
    evidence:
      - camrest-train-166#1
  - rule: IF customer what_is_the_postcode, after their_phone_number_is_01223_368786_may THEN say their_postcode
    support: 6
    probability: 0.9424
    source: compiled
    evidence:
      - camrest-train-175#3
  - rule: IF customer what_is_the_postcode, after i_have_found_two_they_are_da_vinci THEN say their_postcode
    support: 6
    probability: 0.9539
    source: compiled
    evidence:
      - camrest-train-185#4
  - rule: IF customer what_is_the_postcode, after sala_thong_is_an_expensive_restaurant_located THEN say their_postcode
    support: 6
    probability: 0.9589
    source: compiled
    evidence:
      - camrest-train-201#3
  - rule: IF customer what_is_the_postcode, after the_address_is_cambridge_leisure_park_clifton_2 THEN say their_postcode
    support: 6
    probability: 0.7663
    alternatives:
      nandos_s_address_is_cambridge_leisure_park: 0.2061
    source: compiled
    evidence:
      - camrest-train-218#3
  - rule: IF customer what_is_the_price_range THEN say they_are_in_the_cheap_price_range
    support: 5
    probability: 0.7143
    alternatives:
      cote_is_a_french_restaurant_in_the_city: 0.2857
    source: compiled
    evidence:
      - camrest-train-19#3
      - camrest-train-21#4
      - camrest-train-34#1
  - rule: IF customer what_is_the_price_range, after the_address_is_hotel_felix_whitehouse_lane THEN say cote_is_a_french_restaurant_in_the_city
    support: 2
    probability: 0.7702
    source: compiled
    evidence:
      - camrest-train-21#4
  - rule: IF customer what_is_the_price_range, after there_are_three_restaurants_serving_turkish_food THEN say anatolia_and_efes_restaurant_are_moderately
    support: 2
    probability: 0.5152
    alternatives:
      anatolia_is_in_the_moderate_price_range: 0.4243
    source: compiled
    evidence:
      - camrest-train-143#3
  - rule: IF customer what_is_the_price_range, after anatolia_is_located_at_30_bridge_street_city THEN say anatolia_is_in_the_moderate_price_range
    support: 2
    probability: 0.6088
    alternatives:
      it_is_at_20_milton_road_chesterton: 0.3156
    source: compiled
    evidence:
      - camrest-train-207#4
      - camrest-val-415#3
  - rule: IF customer what_is_the_price_range, after have_a_nice_day THEN say cote_is_a_french_restaurant_in_the_city
    support: 2
    probability: 0.8237
    source: compiled
    evidence:
      - camrest-train-248#2
  - rule: IF customer i_would_like_a_cheap_restaurant_that_serves THEN say i_m_sorry_there_are_no_restaurants_matching
    support: 2
    probability: 0.5
    alternatives:
      what_part_of_town_would: 0.5
    source: compiled
    evidence:
      - camrest-train-93#0
      - camrest-train-157#1
      - camrest-train-220#0
  - rule: IF customer that_will_be_all_thank THEN say thank_you_and_good_bye
    support: 3
    probability: 0.375
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.375
      thank_you_and_have_a_great_day: 0.25
    source: compiled
    evidence:
      - camrest-train-6#3
      - camrest-train-127#2
      - camrest-train-129#2
  - rule: IF customer that_will_be_all_thank, after sitar_tandoori_is_an_expensive_indian_restaurant THEN say thank_you_for_using_our_system_good_bye
    support: 4
    probability: 0.6277
    alternatives:
      thank_you_goodbye_2: 0.1354
    source: compiled
    evidence:
      - camrest-train-130#2
  - rule: IF customer that_will_be_all_thank, after the_postcode THEN say thank_you_and_have_a_great_day
    support: 2
    probability: 0.5414
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.2422
    source: compiled
    evidence:
      - camrest-train-245#5
      - camrest-train-359#6
  - rule: IF customer that_will_be_all_thank, after da_vinci_pizzeria_is_located_at_20_milton THEN say thank_you_for_using_the_cambridge_restaurant
    support: 6
    probability: 0.3979
    alternatives:
      thank_you_and_goodbye_2: 0.3203
      thank_you_goodbye_2: 0.1112
    source: compiled
    evidence:
      - camrest-train-261#2
  - rule: IF customer that_will_be_all_thank, after their_number_is_01223_400170_is_there_anything THEN say you_re_welcome
    support: 2
    probability: 0.3245
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.313
      thank_you_and_have_a_great_day: 0.2484
    source: compiled
    evidence:
      - camrest-train-311#2
  - rule: IF customer that_will_be_all_thank, after the_gardenia_s_phone_number_is_01223_356354 THEN say thank_you_for_using_this_system_goodbye
    support: 4
    probability: 0.5452
    alternatives:
      you_re_welcome: 0.2534
    source: compiled
    evidence:
      - camrest-test-578#2
  - rule: IF customer i_want_to_find_a_restaurant_that_serves THEN say the_cambridge_lodge_restaurant_serves_european
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-71#0
      - camrest-train-79#1
      - camrest-train-107#2
  - rule: IF customer i_want_to_find_a_restaurant_that_serves, after there_are_no_matching_records_found THEN say which_area_would
    support: 2
    probability: 0.358
    alternatives:
      thanh_binh_is_a_vietnamese_restaurant: 0.2519
      what_price_range_are_you_looking: 0.1416
      there_are_three_restaurants_serving_turkish_food: 0.1143
    source: compiled
    evidence:
      - camrest-train-79#1
  - rule: IF customer i_want_to_find_a_restaurant_that_serves, after there_are_three_restaurants_serving_turkish_food THEN say there_are_three_restaurants_serving_turkish_food
    support: 2
    probability: 0.4644
    alternatives:
      what_price_range_are_you_looking: 0.2381
    source: compiled
    evidence:
      - camrest-train-107#2
  - rule: IF customer i_want_to_find_a_restaurant_that_serves, after you_re_welcome_good_bye THEN say thank_you_goodbye_2
    support: 3
    probability: 0.5925
    source: compiled
    evidence:
      - camrest-train-267#4
  - rule: IF customer any_price_range_will_be_fine THEN say da_vinci_pizzeria_serves_italian_food
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-158#1
      - camrest-train-209#1
      - camrest-train-289#2
  - rule: IF customer any_price_range_will_be_fine, after chiquito_restaurant_bar_is_located_at_2g THEN say you_re_welcome_goodbye
    support: 2
    probability: 0.5151
    source: compiled
    evidence:
      - camrest-train-385#3
  - rule: IF customer i_am_looking_for_a_japanese_restaurant THEN say it_is_located_in_the_centre_part
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-20#0
      - camrest-train-56#0
      - camrest-train-191#0
  - rule: IF customer i_would_like_a_moderately_priced_restaurant_2 THEN say i_found_several_restaurants_meeting
    support: 2
    probability: 0.5
    alternatives:
      meghna_is_an_indian_restaurant_in_the_west: 0.5
    source: compiled
    evidence:
      - camrest-train-11#0
      - camrest-train-119#0
      - camrest-train-174#0
  - rule: IF customer yes_please_give_me_their_address_and_phone THEN say thanh_binh_s_address_is_17_magdalene_street
    support: 2
    probability: 0.5
    alternatives:
      their_phone_number_is_01223_302010: 0.5
    source: compiled
    evidence:
      - camrest-train-127#0
      - camrest-train-164#0
      - camrest-train-259#2
  - rule: IF customer yes_please_give_me_their_address_and_phone, after the_grafton_hotel_restaurant_serves_british_food THEN say grafton_hotel_619_newmarket_road_fen_ditton
    support: 12
    probability: 0.9543
    source: compiled
    evidence:
      - camrest-train-259#2
  - rule: IF customer yes_please_give_me_their_address_and_phone, after there_is_restaurant_alimentum_which_is_a_modern THEN say restaurant_alimentum_is_located_at_152_154_hills
    support: 5
    probability: 0.9235
    source: compiled
    evidence:
      - camrest-train-319#1
  - rule: IF customer yes_please_give_me_their_address_and_phone, after yu_garden_is_a_chinese_restaurant THEN say yu_garden_s_address_is_529_newmarket_road
    support: 3
    probability: 0.9259
    source: compiled
    evidence:
      - camrest-train-383#2
  - rule: IF customer yes_please_give_me_their_address_and_phone, after the_phone_number_for_dojo_noodle_bar THEN say their_phone_number_is_01223_302010
    support: 2
    probability: 0.7489
    source: compiled
    evidence:
      - camrest-val-460#4
  - rule: IF customer yes_please_give_me_their_address_and_phone, after the_golden_wok_is_in_the_north_part THEN say the_golden_wok_is_located_at_191_histon
    support: 2
    probability: 0.4658
    alternatives:
      their_phone_number_is_01223_302010: 0.3973
    source: compiled
    evidence:
      - camrest-val-506#1
  - rule: IF customer yes_please_give_me_their_address_and_phone, after graffiti_is_an_expensive_british_restaurant THEN say the_address_is_hotel_felix_whitehouse_lane
    support: 5
    probability: 0.943
    source: compiled
    evidence:
      - camrest-val-525#3
  - rule: IF customer yes_please_give_me_their_address_and_phone, after nandos_is_located_in_the_south_area_address THEN say the_phone_number_is_01223_244955
    support: 2
    probability: 0.5484
    source: compiled
    evidence:
      - camrest-test-620#4
  - rule: IF customer yes_please_give_me_their_address_and_phone, topic nirala THEN say the_golden_wok_is_located_at_191_histon
    support: 5
    probability: 0.2011
    alternatives:
      the_phone_number_for_the_nirala_is_01223: 0.1831
      golden_wok_is_in_the_north_area: 0.1568
      golden_wok_s_phone_number_is_01223_350688: 0.1282
    source: compiled
    evidence:
      - camrest-val-506#1
  - rule: IF customer is_it_in_the_west_part_of_town THEN say meghna_is_an_indian_restaurant_in_the_west
    support: 8
    probability: 0.8
    alternatives:
      what_about_la_margherita_they_serve_italian: 0.2
    source: compiled
    evidence:
      - camrest-train-11#1
      - camrest-train-22#1
      - camrest-train-67#1
  - rule: IF customer is_it_in_the_west_part_of_town, after do_you_have_a_preference_on_the_price THEN say do_you_have_a_preference_on_the_price
    support: 2
    probability: 0.5857
    source: compiled
    evidence:
      - camrest-train-146#1
  - rule: IF customer i_would_like_a_restaurant_in_the_centre THEN say there_are_three_restaurants_serving_turkish_food
    support: 3
    probability: 0.4286
    alternatives:
      bangkok_city_serves_thai_food_in_the_centre: 0.2857
      there_are_no_restaurants_matching_your_request: 0.2857
    source: compiled
    evidence:
      - camrest-train-25#0
      - camrest-train-80#0
      - camrest-train-107#0
  - rule: IF customer i_want_to_find_a_cheap_restaurant THEN say da_vinci_pizzeria_is_located_at_20_milton
    support: 2
    probability: 0.25
    alternatives:
      da_vinci_pizzeria_serves_italian_food: 0.25
      the_address_is_15_magdalene_street_city_centre: 0.25
      the_missing_sock_fits_your_criteria: 0.25
    source: compiled
    evidence:
      - camrest-train-31#0
      - camrest-train-106#0
      - camrest-train-114#0
  - rule: IF customer i_would_like_a_restaurant_in_the_north THEN say the_royal_standard_is_located_at_290_mill
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-173#0
      - camrest-train-242#0
      - camrest-train-324#2
  - rule: IF customer how_about_vietnamese_food THEN say thanh_binh_is_a_vietnamese_restaurant
    support: 5
    probability: 0.5556
    alternatives:
      thanh_binh_s_address_is_17_magdalene_street: 0.2222
      thanh_binh_serves_vietnamese_food_and_is_located: 0.2222
    source: compiled
    evidence:
      - camrest-train-100#1
      - camrest-train-124#1
      - camrest-train-238#2
  - rule: IF customer what_is_their_address THEN say da_vinci_pizzeria_is_located_at_20_milton
    support: 4
    probability: 0.0319
    source: compiled
    evidence:
      - camrest-train-0#2
      - camrest-train-16#2
      - camrest-train-93#1
  - rule: IF customer what_is_their_address, after chiquito_restaurant_bar_is_a_mexican_restaurant THEN say chiquito_restaurant_bar_is_located_at_2g
    support: 6
    probability: 0.8516
    source: compiled
    evidence:
      - camrest-train-0#2
  - rule: IF customer what_is_their_address, after yu_garden_is_a_chinese_restaurant THEN say their_address_is_529_newmarket_road_fen_ditton
    support: 7
    probability: 0.955
    source: compiled
    evidence:
      - camrest-train-16#2
  - rule: IF customer what_is_their_address, after da_vinci_pizzeria_serves_italian_food THEN say da_vinci_pizzeria_is_in_the_north_part
    support: 3
    probability: 0.8938
    source: compiled
    evidence:
      - camrest-train-93#1
  - rule: IF customer what_is_their_address, after bloomsbury_restaurant_is_an_international THEN say bloomsbury_restaurant_is_located_at_crowne_plaza
    support: 3
    probability: 0.9494
    source: compiled
    evidence:
      - camrest-train-134#2
  - rule: IF customer what_is_their_address, after nandos_is_a_portuguese_restaurant_in_the_south THEN say the_lucky_star_is_located_at_cambridge_leisure
    support: 2
    probability: 0.3857
    alternatives:
      the_address_is_3_34_saint_andrews_street: 0.3487
      the_address_is_cambridge_leisure_park_clifton_2: 0.2203
    source: compiled
    evidence:
      - camrest-train-169#1
  - rule: IF customer what_is_their_address, after the_lucky_star_is_also_a_cheap_restaurant THEN say the_address_is_cambridge_leisure_park_clifton_2
    support: 5
    probability: 0.6641
    alternatives:
      the_lucky_star_is_located_at_cambridge_leisure: 0.3087
    source: compiled
    evidence:
      - camrest-train-218#2
  - rule: IF customer what_is_their_address, after little_seoul_is_a_korean_restaurant THEN say little_seoul_is_located_at_108_regent_street
    support: 3
    probability: 0.8263
    source: compiled
    evidence:
      - camrest-train-250#2
  - rule: IF customer what_is_their_address, after there_is_pizza_hut_fen_ditton_their_phone THEN say there_is_pizza_hut_fen_ditton_their_phone
    support: 3
    probability: 0.9004
    source: compiled
    evidence:
      - camrest-test-554#1
  - rule: IF customer what_is_their_address, after pizza_hut_cherry_hinton_is_in_the_south THEN say their_address_is_g4_cambridge_leisure_park
    support: 4
    probability: 0.943
    source: compiled
    evidence:
      - camrest-test-640#1
  - rule: IF customer what_is_their_address, topic chiquito THEN say chiquito_restaurant_bar_is_located_at_2g
    support: 6
    probability: 0.7705
    alternatives:
      peking_restaurant_is_a_chinese_food_restaurant: 0.1208
    source: compiled
    evidence:
      - camrest-train-0#2
  - rule: IF customer what_is_their_address, topic lucky THEN say the_lucky_star_is_located_at_cambridge_leisure
    support: 5
    probability: 0.3062
    alternatives:
      the_address_is_cambridge_leisure_park_clifton_2: 0.2797
      nandos_is_located_in_the_south_area_address: 0.2717
      the_phone_number_for_the_lucky_star: 0.1069
    source: compiled
    evidence:
      - camrest-train-169#1
      - camrest-train-218#2
  - rule: IF customer what_is_their_address, topic nirala THEN say the_golden_wok_is_located_at_191_histon
    support: 5
    probability: 0.2781
    alternatives:
      the_phone_number_for_the_nirala_is_01223: 0.2299
      golden_wok_is_in_the_north_area: 0.2119
      golden_wok_s_phone_number_is_01223_350688: 0.1471
    source: compiled
    evidence:
      - camrest-val-527#1
  - rule: IF customer could_you_tell_me_the_address_and_phone THEN say the_address_for_saigon_city_is_169_high
    support: 2
    probability: 0.5
    alternatives:
      the_phone_number_for_the_nirala_is_01223: 0.5
    source: compiled
    evidence:
      - camrest-train-33#0
      - camrest-train-55#2
      - camrest-train-92#2
  - rule: IF customer could_you_tell_me_the_address_and_phone, after ali_baba_is_a_lebanese_restaurant THEN say their_address_is_59_hills_road_city_centre
    support: 4
    probability: 0.9613
    source: compiled
    evidence:
      - camrest-test-544#1
  - rule: IF customer could_you_tell_me_the_address_and_phone, after graffiti_is_an_expensive_british_restaurant THEN say the_address_is_hotel_felix_whitehouse_lane
    support: 5
    probability: 0.9687
    source: compiled
    evidence:
      - camrest-test-555#2
  - rule: IF customer could_you_tell_me_the_address_and_phone, after there_are_three_mediterranean_restaurants THEN say the_gardenia_is_located_at_2_rose_crescent
    support: 2
    probability: 0.8846
    source: compiled
    evidence:
      - camrest-test-564#1
  - rule: IF customer could_you_tell_me_the_address_and_phone, after there_are_no_restaurants_matching_your_request THEN say the_phone_number_for_the_nirala_is_01223
    support: 2
    probability: 0.7252
    source: compiled
    evidence:
      - camrest-test-584#3
  - rule: IF customer could_you_tell_me_the_address_and_phone, after little_seoul_is_an_expensive_restaurant THEN say little_seoul_is_located_at_108_regent_street
    support: 5
    probability: 0.9324
    source: compiled
    evidence:
      - camrest-test-623#1
  - rule: IF customer could_you_tell_me_the_address_and_phone, after the_missing_sock_is_a_cheap_restaurant THEN say the_address_for_the_missing_sock_is_finders
    support: 10
    probability: 0.96
    source: compiled
    evidence:
      - camrest-test-665#1
  - rule: IF customer i_want_a_restaurant_in_the_north_part THEN say there_are_no_restaurants_matching_your_request
    support: 3
    probability: 0.022
    source: compiled
    evidence:
      - camrest-train-49#0
      - camrest-train-53#0
      - camrest-train-62#0
  - rule: IF customer great_thank THEN say thank_you_and_have_a_great_day
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-108#2
      - camrest-train-166#3
      - camrest-train-235#4
  - rule: IF customer great_thank, after da_vinci_pizzeria_serves_italian_food THEN say da_vinci_pizzeria_is_located_at_20_milton
    support: 10
    probability: 0.9312
    source: compiled
    evidence:
      - camrest-test-562#2
  - rule: IF customer i_do_not_have_a_preference THEN say the_grafton_hotel_restaurant_serves_british_food
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-87#1
      - camrest-train-235#2
      - camrest-train-256#1
  - rule: IF customer i_do_not_have_a_preference, after do_you_have_a_preference_on_the_price THEN say la_margherita_is_an_italian_restaurant
    support: 2
    probability: 0.5713
    alternatives:
      do_you_have_a_preference_on_the_price: 0.2116
    source: compiled
    evidence:
      - camrest-train-256#1
  - rule: IF customer i_do_not_have_a_preference, after there_are_two_restaurants THEN say the_phone_number_for_the_lucky_star
    support: 2
    probability: 0.9518
    source: compiled
    evidence:
      - camrest-val-444#1
  - rule: IF customer is_there_any_restaurants_that_serve_british_food THEN say gourmet_burger_kitchen_is_a_restaurant_serving
    support: 2
    probability: 0.2
    alternatives:
      there_are_a_lot_of_restaurants_that_serve: 0.2
      there_are_no_jamaican_restaurants_would_you_care: 0.2
      what_area_would: 0.2
    source: compiled
    evidence:
      - camrest-train-13#1
      - camrest-train-21#1
      - camrest-train-28#4
  - rule: IF customer is_there_any_restaurants_that_serve_british_food, after do_you_have_a_preference_on_the_price THEN say there_are_a_lot_of_restaurants_that_serve
    support: 2
    probability: 0.5461
    alternatives:
      do_you_have_a_preference_on_the_price: 0.1649
      thanh_binh_is_a_vietnamese_restaurant: 0.1502
    source: compiled
    evidence:
      - camrest-train-21#1
  - rule: IF customer is_there_any_restaurants_that_serve_british_food, after there_are_three_restaurants_serving_turkish_food THEN say what_price_range_are_you_looking
    support: 2
    probability: 0.6378
    source: compiled
    evidence:
      - camrest-train-192#1
  - rule: IF customer is_there_any_restaurants_that_serve_british_food, after there_is_not_a_caribbean_restaurant THEN say what_area_would
    support: 2
    probability: 0.4372
    alternatives:
      the_missing_sock_is_a_cheap_restaurant: 0.396
    source: compiled
    evidence:
      - camrest-train-235#1
      - camrest-test-610#1
  - rule: IF customer how_about_mediterranean_food THEN say la_mimosa_is_an_expensive_mediterranean
    support: 3
    probability: 0.5
    alternatives:
      there_are_three_mediterranean_restaurants: 0.5
    source: compiled
    evidence:
      - camrest-train-37#0
      - camrest-train-70#1
      - camrest-train-97#2
  - rule: IF customer how_about_mediterranean_food, after bloomsbury_restaurant_is_an_international THEN say there_are_three_mediterranean_restaurants
    support: 3
    probability: 0.9597
    source: compiled
    evidence:
      - camrest-train-228#2
  - rule: IF customer hi_can_you_help_me_find_an_inexpensive THEN say what_type_of_cuisine_would_you_prefer
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-178#0
      - camrest-train-252#0
      - camrest-train-252#1
  - rule: IF customer looking_for_a_restaurant_in_the_expensive_price THEN say there_are_no_restaurants_matching_your_request
    support: 2
    probability: 0.0218
    source: compiled
    evidence:
      - camrest-train-27#0
      - camrest-train-59#0
      - camrest-train-70#0
  - rule: IF customer i_want_to_find_a_cheap_restaurant_serving THEN say there_are_no_matching_records_found
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-5#0
      - camrest-train-142#0
      - camrest-train-147#0
  - rule: IF customer i_want_to_find_an_expensive_restaurant THEN say what_type_of_food_are_you_looking
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-0#0
      - camrest-train-170#0
      - camrest-train-213#0
  - rule: IF customer how_about_thai_food THEN say bangkok_city_serves_thai_food_in_the_centre
    support: 4
    probability: 0.6667
    alternatives:
      gourmet_burger_kitchen_is_a_restaurant_serving: 0.3333
    source: compiled
    evidence:
      - camrest-train-51#1
      - camrest-train-54#1
      - camrest-train-186#3
  - rule: IF customer how_about_thai_food, after the_phone_number_is_01223_244955 THEN say gourmet_burger_kitchen_is_a_restaurant_serving
    support: 2
    probability: 0.7444
    source: compiled
    evidence:
      - camrest-test-633#1
  - rule: IF customer how_about_turkish_food THEN say anatolia_and_efes_restaurant_are_moderately
    support: 3
    probability: 0.6
    alternatives:
      there_are_three_restaurants_serving_turkish_food: 0.4
    source: compiled
    evidence:
      - camrest-train-44#2
      - camrest-train-143#0
      - camrest-train-207#1
  - rule: IF customer how_about_turkish_food, after i_m_sorry_there_are_no_restaurants_matching THEN say there_are_three_restaurants_serving_turkish_food
    support: 2
    probability: 0.3963
    alternatives:
      anatolia_is_located_at_30_bridge_street_city: 0.3635
    source: compiled
    evidence:
      - camrest-train-207#1
      - camrest-val-415#2
  - rule: IF customer how_about_portuguese_food THEN say there_are_two_restaurants_serving_portuguese
    support: 3
    probability: 0.4286
    alternatives:
      nandos_is_a_cheap_restaurant_in_the_south: 0.2857
      there_are_two_portuguese_restaurants_would: 0.2857
    source: compiled
    evidence:
      - camrest-train-286#0
      - camrest-train-364#1
      - camrest-train-399#1
  - rule: IF customer how_about_portuguese_food, after i_m_sorry_there_are_no_expensive_restaurants THEN say nandos_is_a_cheap_restaurant_in_the_south
    support: 2
    probability: 0.7615
    source: compiled
    evidence:
      - camrest-train-364#1
  - rule: IF customer can_i_have_the_phone_number_and_address THEN say the_cambridge_lodge_restaurant_is_located
    support: 2
    probability: 0.5
    alternatives:
      the_lucky_star_is_located_at_cambridge_leisure: 0.5
    source: compiled
    evidence:
      - camrest-train-25#1
      - camrest-train-101#1
      - camrest-train-145#1
  - rule: IF customer can_i_have_the_phone_number_and_address, after bangkok_city_serves_thai_food_in_the_centre THEN say bangkok_city_is_located_in_24_green_street
    support: 9
    probability: 0.9512
    source: compiled
    evidence:
      - camrest-train-25#1
  - rule: IF customer can_i_have_the_phone_number_and_address, after the_missing_sock_is_a_cheap_restaurant THEN say the_address_for_the_missing_sock_is_finders
    support: 10
    probability: 0.9664
    source: compiled
    evidence:
      - camrest-train-101#1
  - rule: IF customer can_i_have_the_phone_number_and_address, after pizza_hut_cherry_hinton_is_in_the_south THEN say their_address_is_g4_cambridge_leisure_park
    support: 4
    probability: 0.9476
    source: compiled
    evidence:
      - camrest-train-145#1
  - rule: IF customer can_i_have_the_phone_number_and_address, after cote_is_a_french_restaurant_in_the_city THEN say cote_is_located_on_bridge_street_city_centre
    support: 3
    probability: 0.8543
    source: compiled
    evidence:
      - camrest-train-333#2
  - rule: IF customer can_i_have_the_phone_number_and_address, after there_are_two_restaurants_serving_portuguese THEN say the_lucky_star_is_located_at_cambridge_leisure
    support: 2
    probability: 0.8773
    source: compiled
    evidence:
      - camrest-val-450#2
  - rule: IF customer can_i_have_the_phone_number_and_address, after meghna_is_an_indian_restaurant_in_the_west THEN say the_phone_number_for_meghna_is_01223_727410
    support: 10
    probability: 0.925
    source: compiled
    evidence:
      - camrest-test-595#2
  - rule: IF customer can_i_have_the_phone_number_and_address, after sitar_tandoori_is_an_expensive_indian_restaurant THEN say chiquito_restaurant_bar_is_located_at_2g
    support: 2
    probability: 0.8114
    source: compiled
    evidence:
      - camrest-test-602#2
  - rule: IF customer can_i_have_the_phone_number_and_address, after nandos_is_a_cheap_restaurant_in_the_south THEN say the_lucky_star_is_located_at_cambridge_leisure
    support: 2
    probability: 0.8369
    source: compiled
    evidence:
      - camrest-test-607#2
  - rule: IF customer can_i_have_the_phone_number_and_address, topic bangkok THEN say bangkok_city_is_located_in_24_green_street
    support: 6
    probability: 0.6338
    alternatives:
      sala_thong_is_an_expensive_restaurant_located: 0.3662
    source: compiled
    evidence:
      - camrest-train-25#1
  - rule: IF customer can_i_have_the_phone_number_and_address, topic lucky THEN say the_lucky_star_is_located_at_cambridge_leisure
    support: 5
    probability: 0.3128
    alternatives:
      nandos_is_located_in_the_south_area_address: 0.2826
      the_address_is_cambridge_leisure_park_clifton_2: 0.2662
      the_phone_number_for_the_lucky_star: 0.1113
    source: compiled
    evidence:
      - camrest-val-450#2
      - camrest-test-607#2
  - rule: IF customer can_i_have_the_phone_number_and_address, topic chop THEN say the_phone_number_for_meghna_is_01223_727410
    support: 5
    probability: 0.2243
    alternatives:
      their_address_is_36_saint_andrews_street: 0.2004
      prezzo_s_address_is_21_24_northampton_road: 0.1947
      the_address_is_3_34_saint_andrews_street: 0.1631
    source: compiled
    evidence:
      - camrest-test-595#2
  - rule: IF customer what_is_the_address_and_phone_number_2 THEN say curry_prince_is_located_at_451_newmarket_road
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-240#3
      - camrest-train-261#1
      - camrest-train-293#1
  - rule: IF customer what_is_the_address_and_phone_number_2, after chiquito_restaurant_bar_is_a_mexican_restaurant THEN say peking_restaurant_is_a_chinese_food_restaurant
    support: 3
    probability: 0.855
    source: compiled
    evidence:
      - camrest-train-240#3
  - rule: IF customer what_is_the_address_and_phone_number_2, after the_cambridge_lodge_restaurant_serves_european THEN say the_address_is_cambridge_lodge_hotel_139
    support: 7
    probability: 0.9341
    source: compiled
    evidence:
      - camrest-train-293#1
  - rule: IF customer what_is_the_address_and_phone_number_2, after thanh_binh_serves_vietnamese_food_and_is_located THEN say the_address_is_15_magdalene_street_city_centre
    support: 2
    probability: 0.865
    source: compiled
    evidence:
      - camrest-train-300#3
  - rule: IF customer what_is_the_address_and_phone_number_2, after there_are_several_chinese_restaurants_in_town THEN say it_is_located_in_the_north_part
    support: 2
    probability: 0.645
    source: compiled
    evidence:
      - camrest-train-387#3
  - rule: IF customer what_is_the_address_and_phone_number_2, after la_margherita_is_an_italian_restaurant THEN say prezzo_is_a_moderately_priced_italian_restaurant
    support: 2
    probability: 0.6214
    alternatives:
      the_address_is_15_magdalene_street_city_centre: 0.3367
    source: compiled
    evidence:
      - camrest-val-540#2
  - rule: IF customer what_is_the_address_and_phone_number_2, after la_mimosa_is_an_expensive_mediterranean THEN say their_address_is_thompsons_lane_fen_ditton
    support: 4
    probability: 0.9224
    source: compiled
    evidence:
      - camrest-test-557#2
  - rule: IF customer what_is_the_address_and_phone_number_2, topic pizzeria THEN say da_vinci_pizzeria_is_located_at_20_milton
    support: 5
    probability: 0.2144
    alternatives:
      it_s_address_is_victoria_avenue_chesterton: 0.1481
      bloomsbury_restaurant_is_located_at_crowne_plaza: 0.1426
      da_vinci_pizzeria_is_in_the_north_part: 0.1218
    source: compiled
    evidence:
      - camrest-train-261#1
  - rule: IF customer what_is_the_address_and_phone_number_2, topic hut THEN say the_address_is_cambridge_lodge_hotel_139
    support: 6
    probability: 0.1837
    alternatives:
      pizza_hut_cherry_hinton_is_at_g4_cambridge: 0.1737
      restaurant_alimentum_is_located_at_152_154_hills: 0.1325
      their_address_is_g4_cambridge_leisure_park: 0.1117
    source: compiled
    evidence:
      - camrest-train-293#1
      - camrest-train-303#1
  - rule: IF customer what_is_the_address_and_phone_number_2, topic chop THEN say the_phone_number_for_meghna_is_01223_727410
    support: 5
    probability: 0.2248
    alternatives:
      their_address_is_36_saint_andrews_street: 0.1929
      prezzo_s_address_is_21_24_northampton_road: 0.183
      the_address_is_3_34_saint_andrews_street: 0.1531
    source: compiled
    evidence:
      - camrest-train-344#1
      - camrest-val-540#2
  - rule: IF customer what_is_their_phone_number_and_post_code THEN say grafton_hotel_619_newmarket_road_fen_ditton
    support: 2
    probability: 0.5
    alternatives:
      their_address_is_529_newmarket_road_fen_ditton: 0.5
    source: compiled
    evidence:
      - camrest-train-33#2
      - camrest-train-35#1
      - camrest-train-86#2
  - rule: IF customer what_is_their_phone_number_and_post_code, after la_mimosa_is_an_expensive_mediterranean THEN say their_address_is_thompsons_lane_fen_ditton
    support: 4
    probability: 0.9313
    source: compiled
    evidence:
      - camrest-train-158#3
  - rule: IF customer what_is_their_phone_number_and_post_code, after yes_la_tasca_is_a_nice_spanish_restaurant THEN say the_address_is_14_16_bridge_street
    support: 6
    probability: 0.9651
    source: compiled
    evidence:
      - camrest-train-348#2
  - rule: IF customer what_is_their_phone_number_and_post_code, after yu_garden_is_a_chinese_restaurant THEN say their_address_is_529_newmarket_road_fen_ditton
    support: 8
    probability: 0.7359
    alternatives:
      yu_garden_s_address_is_529_newmarket_road: 0.2538
    source: compiled
    evidence:
      - camrest-test-551#3
  - rule: IF customer no_thank_you_good_bye THEN say thank_you_for_using_our_system_good_bye
    support: 5
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-75#4
      - camrest-train-177#2
      - camrest-train-201#4
  - rule: IF customer no_thank_you_good_bye, after curry_prince_is_located_at_451_newmarket_road THEN say thank_you_goodbye_2
    support: 3
    probability: 0.2734
    alternatives:
      thank_you_good_bye_2: 0.25
      thank_you_for_using_our_system_good_bye: 0.234
      thank_2: 0.1259
    source: compiled
    evidence:
      - camrest-train-75#4
  - rule: IF customer no_thank_you_good_bye, after the_lucky_star_is_located_at_cambridge_leisure THEN say thank_you_for_choosing_our_system_good_bye
    support: 8
    probability: 0.6899
    alternatives:
      thank_2: 0.1784
    source: compiled
    evidence:
      - camrest-val-444#3
  - rule: IF customer no_thank_you_good_bye, after the_phone_number_for_dojo_noodle_bar THEN say thank_you_for_using_this_system_goodbye
    support: 6
    probability: 0.727
    source: compiled
    evidence:
      - camrest-test-581#3
  - rule: IF customer no_thank_you_good_bye, after little_seoul_is_located_at_108_regent_street THEN say thank_you_good_bye_2
    support: 2
    probability: 0.4477
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.334
    source: compiled
    evidence:
      - camrest-test-667#3
  - rule: IF customer good_bye THEN say good_bye_2
    support: 2
    probability: 0.5
    alternatives:
      goodbye_2: 0.5
    source: compiled
    evidence:
      - camrest-train-65#5
      - camrest-train-71#3
      - camrest-train-71#4
  - rule: IF customer good_bye, after thank_you_for_using_our_system_good_bye THEN say goodbye_2
    support: 3
    probability: 0.5525
    alternatives:
      have_a_nice_day: 0.2965
    source: compiled
    evidence:
      - camrest-train-65#5
  - rule: IF customer good_bye, after thank_2 THEN say good_day
    support: 2
    probability: 0.5929
    alternatives:
      good_bye_2: 0.2937
    source: compiled
    evidence:
      - camrest-train-71#3
      - camrest-train-365#7
  - rule: IF customer good_bye, after the_royal_standard_is_located_at_290_mill THEN say thank_you_and_have_a_great_day
    support: 2
    probability: 0.5923
    alternatives:
      goodbye_2: 0.2135
    source: compiled
    evidence:
      - camrest-train-131#1
  - rule: IF customer i_dont_care THEN say meghna_is_an_indian_restaurant_in_the_west
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-30#1
      - camrest-train-32#1
      - camrest-train-162#1
  - rule: IF customer i_would_like_an_expensive_restaurant_that_serves THEN say there_are_no_restaurants_matching_your_request
    support: 3
    probability: 0.0245
    source: compiled
    evidence:
      - camrest-train-156#0
      - camrest-train-193#0
      - camrest-train-334#0
  - rule: IF customer hello_i_am_looking_for_a_cheap_restaurant THEN say there_are_no_restaurants_matching_your_request
    support: 2
    probability: 0.021
    source: compiled
    evidence:
      - camrest-train-208#0
      - camrest-train-284#0
      - camrest-train-395#0
  - rule: IF customer i_am_looking_for_an_expensive_restaurant_2 THEN say there_are_no_restaurants_matching_your_request
    support: 3
    probability: 0.021
    source: compiled
    evidence:
      - camrest-train-22#2
      - camrest-train-137#0
      - camrest-train-155#0
  - rule: IF customer i_am_looking_for_an_expensive_restaurant_2, after meghna_is_an_indian_restaurant_in_the_west THEN say meghna_is_an_indian_restaurant_in_the_west
    support: 3
    probability: 0.6257
    source: compiled
    evidence:
      - camrest-train-22#2
  - rule: IF customer i_am_looking_for_an_expensive_restaurant_2, topic chop THEN say meghna_is_an_indian_restaurant_in_the_west
    support: 3
    probability: 0.3031
    alternatives:
      the_phone_number_for_meghna_is_01223_727410: 0.1294
      saint_johns_chop_house_serves_british_food: 0.1136
      their_address_is_36_saint_andrews_street: 0.1065
    source: compiled
    evidence:
      - camrest-train-22#2
  - rule: IF customer i_would_like_a_moderately_priced_restaurant_3 THEN say there_are_no_cheap_belgian_restaurants_would
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-12#0
      - camrest-train-40#0
      - camrest-train-82#1
  - rule: IF customer how_about_korean_food THEN say little_seoul_is_a_korean_restaurant
    support: 4
    probability: 0.5
    alternatives:
      little_seoul_is_an_expensive_restaurant: 0.5
    source: compiled
    evidence:
      - camrest-train-20#1
      - camrest-train-46#2
      - camrest-train-99#1
  - rule: IF customer how_about_korean_food, after there_are_several_restaurants_in_the_east_part THEN say little_seoul_is_an_expensive_restaurant
    support: 4
    probability: 0.9114
    source: compiled
    evidence:
      - camrest-train-20#1
  - rule: IF customer how_about_british_food THEN say graffiti_is_an_expensive_british_restaurant
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-2#1
      - camrest-train-12#1
      - camrest-train-125#1
  - rule: IF customer i_need_a_restaurant_that_serves_turkish_food THEN say what_area_would
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-10#0
      - camrest-train-105#0
      - camrest-train-298#0
  - rule: IF customer what_is_the_phone_number_and_postcode THEN say the_gardenia_s_phone_number_is_01223_356354
    support: 2
    probability: 0.3333
    alternatives:
      the_missing_sock_fits_your_criteria: 0.3333
      the_postcode: 0.3333
    source: compiled
    evidence:
      - camrest-train-17#1
      - camrest-train-133#1
      - camrest-train-249#1
  - rule: IF customer what_is_the_phone_number_and_postcode, after the_address_for_the_missing_sock_is_finders THEN say the_missing_sock_fits_your_criteria
    support: 2
    probability: 0.8598
    alternatives:
      the_postcode: 0.1086
    source: compiled
    evidence:
      - camrest-train-133#1
      - camrest-train-390#1
  - rule: IF customer what_is_the_phone_number_and_postcode, after curry_prince_is_an_indian_restaurant THEN say the_phone_number_is_01223_566388
    support: 3
    probability: 0.9288
    source: compiled
    evidence:
      - camrest-train-269#2
  - rule: IF customer what_is_the_phone_number_and_postcode, after frankie_and_bennys_is_an_expensive_italian THEN say the_postcode
    support: 4
    probability: 0.9294
    source: compiled
    evidence:
      - camrest-train-335#3
  - rule: IF customer what_is_the_phone_number_and_postcode, after la_mimosa_is_an_expensive_mediterranean THEN say their_address_is_thompsons_lane_fen_ditton
    support: 4
    probability: 0.9399
    source: compiled
    evidence:
      - camrest-train-393#1
  - rule: IF customer what_is_the_phone_number_and_postcode, after chiquito_restaurant_bar_is_a_mexican_restaurant THEN say the_postcode
    support: 2
    probability: 0.7373
    source: compiled
    evidence:
      - camrest-val-534#2
  - rule: IF customer what_is_the_phone_number_and_postcode, after restaurant_two_two_serves_french_food THEN say restaurant_two_two_s_address_is_22_chesterton
    support: 6
    probability: 0.9653
    source: compiled
    evidence:
      - camrest-test-571#2
  - rule: IF customer i_have_no_preference, after there_are_several_chinese_restaurants_in_town THEN say it_is_located_in_the_centre_part
    support: 2
    probability: 0.5568
    alternatives:
      there_are_three_restaurants_serving_turkish_food: 0.1993
    source: compiled
    evidence:
      - camrest-train-81#1
  - rule: IF customer i_have_no_preference, after there_are_three_restaurants_serving_turkish_food THEN say there_are_three_restaurants_serving_turkish_food
    support: 2
    probability: 0.6689
    source: compiled
    evidence:
      - camrest-train-207#2
  - rule: IF customer i_have_no_preference, topic pizzeria THEN say da_vinci_pizzeria_is_located_at_20_milton
    support: 2
    probability: 0.1611
    alternatives:
      i_have_found_two_they_are_da_vinci: 0.134
      da_vinci_pizzeria_serves_italian_food: 0.1283
      it_s_address_is_victoria_avenue_chesterton: 0.1053
    source: compiled
    evidence:
      - camrest-train-110#1
      - camrest-train-301#1
  - rule: IF customer i_have_no_preference, topic hut THEN say the_address_is_cambridge_lodge_hotel_139
    support: 2
    probability: 0.1062
    alternatives:
      pizza_hut_cherry_hinton_is_in_the_south: 0.1023
    source: compiled
    evidence:
      - camrest-train-122#1
      - camrest-train-254#2
  - rule: IF customer bye THEN say goodbye_2
    support: 2
    probability: 0.5
    alternatives:
      thank_you_for_using_the_cambridge_restaurant_2: 0.5
    source: compiled
    evidence:
      - camrest-train-157#5
      - camrest-train-178#4
      - camrest-train-330#4
  - rule: IF customer i_am_looking_for_a_restaurant_2 THEN say there_are_no_restaurants_matching_your_request
    support: 2
    probability: 0.0204
    source: compiled
    evidence:
      - camrest-train-97#1
      - camrest-train-151#0
      - camrest-train-152#0
  - rule: IF customer i_am_looking_for_a_cheap_restaurant_3 THEN say the_missing_sock_is_a_cheap_restaurant
    support: 7
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-72#0
      - camrest-train-101#0
      - camrest-train-133#0
  - rule: IF customer i_want_a_moderately_priced_restaurant THEN say curry_prince_is_an_indian_restaurant
    support: 2
    probability: 0.5
    alternatives:
      there_are_several_restaurants_in_the_east_part: 0.5
    source: compiled
    evidence:
      - camrest-train-28#0
      - camrest-train-29#0
      - camrest-train-99#0
  - rule: IF customer i_want_a_moderately_priced_restaurant, after what_price_range_are_you_looking THEN say there_are_several_restaurants_in_the_east_part
    support: 2
    probability: 0.5352
    alternatives:
      i_m_sorry_there_are_no_restaurants_matching: 0.2466
    source: compiled
    evidence:
      - camrest-test-625#2
  - rule: IF customer i_d_like_to_find_a_moderately_priced THEN say the_golden_wok_is_in_the_north_part
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-9#0
      - camrest-train-374#1
      - camrest-val-506#0
  - rule: IF customer can_you_find_me_a_restaurant THEN say there_are_two_spanish_restaurants_in_total_what
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-55#0
      - camrest-train-158#2
      - camrest-train-372#0
  - rule: IF customer can_i_have_a_thai_restaurant_instead THEN say bangkok_city_serves_thai_food_in_the_centre
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-66#1
      - camrest-train-212#1
      - camrest-train-343#2
  - rule: IF customer is_there_a_chinese_restaurant_in_the_south THEN say yu_garden_is_a_chinese_restaurant
    support: 3
    probability: 0.6
    alternatives:
      there_are_several_chinese_restaurants_in_town: 0.4
    source: compiled
    evidence:
      - camrest-train-28#1
      - camrest-train-233#1
      - camrest-train-274#0
  - rule: IF customer address_and_phone_number_please THEN say bangkok_city_is_located_in_24_green_street
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-10#2
      - camrest-train-21#3
      - camrest-train-27#2
  - rule: IF customer address_and_phone_number_please, after graffiti_is_an_expensive_british_restaurant THEN say the_address_is_hotel_felix_whitehouse_lane
    support: 5
    probability: 0.9667
    source: compiled
    evidence:
      - camrest-train-21#3
  - rule: IF customer address_and_phone_number_please, after frankie_and_bennys_is_an_expensive_italian THEN say the_address_is_cambridge_leisure_park_clifton
    support: 5
    probability: 0.9517
    source: compiled
    evidence:
      - camrest-train-27#2
  - rule: IF customer address_and_phone_number_please, after anatolia_and_efes_restaurant_are_moderately THEN say anatolia_is_located_at_30_bridge_street_city
    support: 4
    probability: 0.8896
    source: compiled
    evidence:
      - camrest-train-156#2
  - rule: IF customer address_and_phone_number_please, after royal_spice_is_an_indian_restaurant THEN say it_s_address_is_victoria_avenue_chesterton
    support: 5
    probability: 0.9381
    source: compiled
    evidence:
      - camrest-train-188#3
  - rule: IF customer address_and_phone_number_please, after curry_prince_is_an_indian_restaurant THEN say curry_prince_is_located_at_451_newmarket_road
    support: 6
    probability: 0.8772
    source: compiled
    evidence:
      - camrest-train-199#2
  - rule: IF customer address_and_phone_number_please, after the_cambridge_lodge_restaurant_is_located THEN say the_cambridge_lodge_restaurant_is_located
    support: 2
    probability: 0.8277
    source: compiled
    evidence:
      - camrest-train-295#3
  - rule: IF customer address_and_phone_number_please, after da_vinci_pizzeria_serves_italian_food THEN say da_vinci_pizzeria_is_located_at_20_milton
    support: 10
    probability: 0.9422
    source: compiled
    evidence:
      - camrest-train-394#2
  - rule: IF customer address_and_phone_number_please, after the_grafton_hotel_restaurant_serves_british_food THEN say grafton_hotel_619_newmarket_road_fen_ditton
    support: 12
    probability: 0.9074
    source: compiled
    evidence:
      - camrest-val-431#1
  - rule: IF customer address_and_phone_number_please, after the_missing_sock_is_a_cheap_restaurant THEN say the_address_for_the_missing_sock_is_finders
    support: 10
    probability: 0.9578
    source: compiled
    evidence:
      - camrest-test-652#1
  - rule: IF customer address_and_phone_number_please, topic pizzeria THEN say da_vinci_pizzeria_is_located_at_20_milton
    support: 7
    probability: 0.2251
    alternatives:
      it_s_address_is_victoria_avenue_chesterton: 0.1688
      bloomsbury_restaurant_is_located_at_crowne_plaza: 0.1564
      da_vinci_pizzeria_is_in_the_north_part: 0.1298
    source: compiled
    evidence:
      - camrest-train-188#3
      - camrest-train-394#2
  - rule: IF customer address_and_phone_number_please, topic bennys THEN say the_address_is_cambridge_leisure_park_clifton
    support: 5
    probability: 0.7928
    alternatives:
      the_postcode: 0.2072
    source: compiled
    evidence:
      - camrest-train-27#2
  - rule: IF customer address_and_phone_number_please, topic curry THEN say curry_prince_is_located_at_451_newmarket_road
    support: 7
    probability: 0.1624
    alternatives:
      the_address_for_the_missing_sock_is_finders: 0.1564
      grafton_hotel_619_newmarket_road_fen_ditton: 0.1527
      their_address_is_thompsons_lane_fen_ditton: 0.1256
    source: compiled
    evidence:
      - camrest-train-10#2
      - camrest-train-199#2
      - camrest-val-431#1
  - rule: IF customer can_i_have_the_address_please THEN say the_address_is_cambridge_lodge_hotel_139
    support: 5
    probability: 0.0202
    source: compiled
    evidence:
      - camrest-train-124#2
      - camrest-train-177#1
      - camrest-train-226#4
  - rule: IF customer can_i_have_the_address_please, after thanh_binh_is_a_vietnamese_restaurant THEN say thanh_binh_s_address_is_17_magdalene_street
    support: 7
    probability: 0.9435
    source: compiled
    evidence:
      - camrest-train-124#2
  - rule: IF customer can_i_have_the_address_please, after bloomsbury_restaurant_is_an_international THEN say bloomsbury_restaurant_is_located_at_crowne_plaza
    support: 3
    probability: 0.9546
    source: compiled
    evidence:
      - camrest-train-294#3
  - rule: IF customer can_i_have_the_address_please, after little_seoul_is_an_expensive_restaurant THEN say little_seoul_is_located_at_108_regent_street
    support: 5
    probability: 0.9435
    source: compiled
    evidence:
      - camrest-train-398#3
  - rule: IF customer can_i_have_the_address_please, after there_is_pizza_hut_fen_ditton_their_phone THEN say there_is_pizza_hut_fen_ditton_their_phone
    support: 3
    probability: 0.9106
    source: compiled
    evidence:
      - camrest-test-553#3
  - rule: IF customer can_i_have_the_address_please, after the_lucky_star_is_also_a_cheap_restaurant THEN say the_address_is_cambridge_leisure_park_clifton_2
    support: 5
    probability: 0.952
    source: compiled
    evidence:
      - camrest-test-592#2
  - rule: IF customer can_i_have_the_address_please, topic binh THEN say thanh_binh_s_address_is_17_magdalene_street
    support: 5
    probability: 0.4219
    alternatives:
      the_address_is_15_magdalene_street_city_centre: 0.3429
      the_phone_number_is_01223_362456: 0.2121
    source: compiled
    evidence:
      - camrest-train-124#2
  - rule: IF customer thanks_so_much THEN say thank_you_good_bye_2
    support: 2
    probability: 0.5
    alternatives:
      the_phone_number_is_01223_244955: 0.5
    source: compiled
    evidence:
      - camrest-train-72#1
      - camrest-train-120#4
      - camrest-train-125#3
  - rule: IF customer thanks_so_much, after the_missing_sock_fits_your_criteria THEN say the_phone_number_is_01223_244955
    support: 2
    probability: 0.7631
    source: compiled
    evidence:
      - camrest-train-72#1
  - rule: IF customer no_that_is_it_thank THEN say thank_you_for_choosing_our_system_good_bye
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-40#3
      - camrest-train-69#4
      - camrest-train-155#2
  - rule: IF customer no_that_is_it_thank, after their_postcode THEN say thank_you_good_bye_2
    support: 2
    probability: 0.7084
    source: compiled
    evidence:
      - camrest-train-40#3
  - rule: IF customer no_that_is_it_thank, after it_is_at_20_milton_road_chesterton THEN say thank_you_have_a_nice_day
    support: 2
    probability: 0.6307
    alternatives:
      thank_you_good_bye_2: 0.2286
    source: compiled
    evidence:
      - camrest-val-415#4
  - rule: IF customer thank_you_that_is_all_i_needed THEN say thank_you_for_using_our_system_good_bye
    support: 4
    probability: 0.3636
    alternatives:
      you_re_welcome_good_bye: 0.2727
      goodbye_2: 0.1818
      thank_2: 0.1818
    source: compiled
    evidence:
      - camrest-train-21#5
      - camrest-train-57#0
      - camrest-train-200#2
  - rule: IF customer thank_you_that_is_all_i_needed, after the_address_is_40428_king_street_city_centre THEN say thank_you_for_using_our_system_goodbye
    support: 4
    probability: 0.639
    source: compiled
    evidence:
      - camrest-train-243#5
  - rule: IF customer thank_you_that_is_all_i_needed, after prezzo_s_address_is_21_24_northampton_road THEN say thank_you_for_using_the_cambridge_restaurant_2
    support: 6
    probability: 0.6251
    alternatives:
      thank_2: 0.2585
    source: compiled
    evidence:
      - camrest-train-256#3
  - rule: IF customer thank_you_that_is_all_i_needed, after meghna_is_an_indian_restaurant_in_the_west THEN say you_re_welcome_good_bye
    support: 3
    probability: 0.4753
    alternatives:
      goodbye_2: 0.2457
    source: compiled
    evidence:
      - camrest-val-408#3
  - rule: IF customer thank_you_that_is_all_i_needed, after thank_2 THEN say goodbye_2
    support: 3
    probability: 0.489
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.3092
    source: compiled
    evidence:
      - camrest-val-428#4
  - rule: IF customer thank_you_that_is_all_i_needed, after cote_is_located_on_bridge_street_city_centre THEN say you_re_welcome_good_bye
    support: 3
    probability: 0.3247
    alternatives:
      you_re_welcome_have_a_good_day: 0.2023
      thank_2: 0.1497
      goodbye_2: 0.1494
    source: compiled
    evidence:
      - camrest-test-559#3
  - rule: IF customer i_d_like_to_find_an_expensive_restaurant THEN say there_are_no_restaurants_matching_your_request
    support: 2
    probability: 0.0231
    source: compiled
    evidence:
      - camrest-train-13#0
      - camrest-train-16#0
      - camrest-train-128#0
  - rule: IF customer i_would_like_a_restaurant_that_serves_portuguese THEN say nandos_is_a_cheap_restaurant_in_the_south
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-169#0
      - camrest-train-177#0
      - camrest-val-423#0
  - rule: IF customer i_want_a_restaurant_that_is_moderately_priced THEN say the_golden_wok_is_in_the_north_part
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-1#0
      - camrest-train-40#1
      - camrest-train-67#0
  - rule: IF customer i_would_like_a_restaurant_in_the_west, topic hut THEN say the_cambridge_lodge_restaurant_serves_european
    support: 2
    probability: 0.1641
    alternatives:
      pizza_hut_cherry_hinton_is_in_the_south: 0.1355
      would_you_prefer_italian_or_modern_european_food: 0.1175
      the_river_bar_steakhouse_and_grill: 0.102
    source: compiled
    evidence:
      - camrest-train-381#0
  - rule: IF customer i_would_like_a_restaurant_in_the_west, topic chop THEN say meghna_is_an_indian_restaurant_in_the_west
    support: 3
    probability: 0.4188
    alternatives:
      saint_johns_chop_house_serves_british_food: 0.1621
      the_phone_number_for_meghna_is_01223_727410: 0.1053
    source: compiled
    evidence:
      - camrest-train-102#0
      - camrest-train-397#0
  - rule: IF customer that_sounds_good_thank THEN say what_area_would
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-78#4
      - camrest-train-121#5
      - camrest-train-228#4
  - rule: IF customer that_sounds_good_thank, after the_gardenia_is_located_at_2_rose_crescent THEN say good_bye_2
    support: 2
    probability: 0.5916
    alternatives:
      you_re_welcome_good_bye: 0.1893
    source: compiled
    evidence:
      - camrest-test-564#2
  - rule: IF customer that_sounds_good_what_is_their_phone_number THEN say the_phone_number_for_the_nirala_is_01223
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-3#2
      - camrest-train-135#3
      - camrest-train-146#2
  - rule: IF customer that_sounds_good_what_is_their_phone_number, after cote_is_a_french_restaurant_in_the_city THEN say their_phone_number_is_01223_302010
    support: 3
    probability: 0.8652
    source: compiled
    evidence:
      - camrest-train-3#2
  - rule: IF customer that_sounds_good_what_is_their_phone_number, after there_are_three_mediterranean_restaurants THEN say the_gardenia_s_phone_number_is_01223_356354
    support: 2
    probability: 0.9379
    source: compiled
    evidence:
      - camrest-train-274#2
  - rule: IF customer that_sounds_good_what_is_their_phone_number, after curry_prince_is_an_indian_restaurant THEN say curry_prince_is_located_at_451_newmarket_road
    support: 6
    probability: 0.7829
    alternatives:
      their_phone_number_is_01223_302010: 0.1465
    source: compiled
    evidence:
      - camrest-train-379#3
  - rule: IF customer that_sounds_good_what_is_their_phone_number, after la_margherita_is_an_italian_restaurant THEN say the_address_is_15_magdalene_street_city_centre
    support: 3
    probability: 0.9104
    source: compiled
    evidence:
      - camrest-val-520#2
  - rule: IF customer that_sounds_good_what_is_their_phone_number, topic curry THEN say curry_prince_is_located_at_451_newmarket_road
    support: 3
    probability: 0.1518
    alternatives:
      the_address_for_the_missing_sock_is_finders: 0.1452
      grafton_hotel_619_newmarket_road_fen_ditton: 0.1425
      their_address_is_thompsons_lane_fen_ditton: 0.1306
    source: compiled
    evidence:
      - camrest-train-379#3
  - rule: IF customer yes_i_d_like_the_address_and_phone THEN say curry_prince_is_located_at_451_newmarket_road
    support: 3
    probability: 0.0242
    source: compiled
    evidence:
      - camrest-train-37#1
      - camrest-train-184#1
      - camrest-train-281#1
  - rule: IF customer yes_i_d_like_the_address_and_phone, after la_mimosa_is_an_expensive_mediterranean THEN say their_address_is_thompsons_lane_fen_ditton
    support: 4
    probability: 0.9394
    source: compiled
    evidence:
      - camrest-train-37#1
  - rule: IF customer could_you_give_me_the_phone_number THEN say the_phone_number_for_the_nirala_is_01223
    support: 4
    probability: 0.0257
    source: compiled
    evidence:
      - camrest-train-7#2
      - camrest-train-79#3
      - camrest-train-83#1
  - rule: IF customer could_you_give_me_the_phone_number, after ali_baba_is_a_lebanese_restaurant THEN say the_phone_number_is_01223_244955
    support: 2
    probability: 0.6773
    source: compiled
    evidence:
      - camrest-train-83#1
  - rule: IF customer could_you_give_me_the_phone_number, after the_grafton_hotel_restaurant_serves_british_food THEN say grafton_hotel_619_newmarket_road_fen_ditton
    support: 12
    probability: 0.96
    source: compiled
    evidence:
      - camrest-train-214#3
  - rule: IF customer could_you_give_me_the_phone_number, after restaurant_two_two_serves_french_food THEN say restaurant_two_two_serves_french_food
    support: 2
    probability: 0.7943
    source: compiled
    evidence:
      - camrest-test-659#2
  - rule: IF customer could_you_give_me_the_phone_number, after gourmet_burger_kitchen_is_a_restaurant_serving THEN say the_phone_number_is_01223_312598_and_postcode
    support: 4
    probability: 0.9546
    source: compiled
    evidence:
      - camrest-test-664#4
  - rule: IF customer of_course THEN say their_address_is_quayside_off_bridge_street
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-63#2
      - camrest-train-154#1
      - camrest-train-173#2
  - rule: IF customer of_course, after bangkok_city_serves_thai_food_in_the_centre THEN say bangkok_city_is_located_in_24_green_street
    support: 9
    probability: 0.9607
    source: compiled
    evidence:
      - camrest-train-154#1
  - rule: IF customer of_course, after royal_spice_is_an_indian_restaurant THEN say it_s_address_is_victoria_avenue_chesterton
    support: 5
    probability: 0.9597
    source: compiled
    evidence:
      - camrest-train-281#2
  - rule: IF customer of_course, topic bangkok THEN say bangkok_city_is_located_in_24_green_street
    support: 3
    probability: 0.6404
    alternatives:
      sala_thong_is_an_expensive_restaurant_located: 0.3596
    source: compiled
    evidence:
      - camrest-train-154#1
  - rule: IF customer thank_you_for_the_information_goodbye THEN say you_re_welcome_goodbye
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-190#4
      - camrest-train-206#2
      - camrest-train-306#3
  - rule: IF customer thank_you_for_the_information_goodbye, after the_phone_number_for_meghna_is_01223_727410 THEN say thank_you_for_choosing_our_system_good_bye
    support: 3
    probability: 0.2419
    alternatives:
      you_re_welcome_goodbye: 0.2065
      enjoy_your_meal: 0.1691
      thank_you_and_have_a_great_day: 0.1638
    source: compiled
    evidence:
      - camrest-val-467#2
  - rule: IF customer which_part_of_town THEN say it_is_located_in_the_north_part
    support: 5
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-52#1
      - camrest-train-88#2
      - camrest-train-242#4
  - rule: IF customer which_part_of_town, after their_phone_number_is_01223_302010 THEN say it_is_located_in_the_centre_part
    support: 5
    probability: 0.8754
    source: compiled
    evidence:
      - camrest-val-518#5
  - rule: IF customer hi_i_m_trying_to_find_a_restaurant THEN say there_are_no_restaurants_matching_your_request
    support: 3
    probability: 0.0251
    source: compiled
    evidence:
      - camrest-train-79#0
      - camrest-train-196#0
      - camrest-train-212#0
  - rule: IF customer i_am_looking_for_a_restaurant_3 THEN say there_are_no_restaurants_matching_your_request
    support: 2
    probability: 0.0236
    source: compiled
    evidence:
      - camrest-train-22#0
      - camrest-train-94#1
      - camrest-train-272#0
  - rule: IF customer i_want_to_find_a_moderately_priced_restaurant THEN say there_are_no_restaurants_matching_your_request
    support: 2
    probability: 0.0161
    source: compiled
    evidence:
      - camrest-train-7#0
      - camrest-train-50#0
      - camrest-train-64#0
  - rule: IF customer i_am_looking_for_an_expensive_french_restaurant THEN say restaurant_two_two_serves_french_food
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-52#0
      - camrest-train-95#0
      - camrest-train-291#0
  - rule: IF customer how_about_european_food_instead THEN say the_river_bar_steakhouse_and_grill
    support: 2
    probability: 0.0467
    source: compiled
    evidence:
      - camrest-train-313#1
      - camrest-train-347#1
      - camrest-val-443#1
  - rule: IF customer how_about_european_food_instead, after do_you_have_a_preference_on_the_price THEN say darrys_cookhouse_and_wine_shop
    support: 2
    probability: 0.3978
    alternatives:
      there_are_a_lot_of_restaurants_that_serve: 0.2211
      do_you_have_a_preference_on_the_price: 0.1589
      the_cambridge_lodge_restaurant_serves_european: 0.1355
    source: compiled
    evidence:
      - camrest-test-541#1
  - rule: IF customer how_about_modern_european_food THEN say darrys_cookhouse_and_wine_shop
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-193#1
      - camrest-train-255#1
      - camrest-train-276#1
  - rule: IF customer what_is_the_food_type_of_that_restaurant THEN say they_serve_italian_food
    support: 5
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-241#2
      - camrest-train-284#4
      - camrest-train-299#2
  - rule: IF customer what_is_the_food_type_of_that_restaurant, topic binh THEN say thanh_binh_serves_vietnamese_food_and_is_located
    support: 2
    probability: 0.5071
    alternatives:
      thanh_binh_is_a_vietnamese_restaurant: 0.4929
    source: compiled
    evidence:
      - camrest-val-423#3
  - rule: IF customer may_i_have_the_address_for_anatolia THEN say anatolia_is_located_at_30_bridge_street_city
    support: 5
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-143#5
      - camrest-train-207#3
      - camrest-train-230#1
  - rule: IF customer may_i_have_the_phone_number THEN say the_phone_number_is_01223_244955
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-12#3
      - camrest-train-180#3
      - camrest-train-197#3
  - rule: IF customer may_i_have_the_phone_number, after the_address_for_the_missing_sock_is_finders THEN say the_address_for_the_missing_sock_is_finders
    support: 2
    probability: 0.8062
    source: compiled
    evidence:
      - camrest-train-180#3
  - rule: IF customer may_i_have_the_phone_number, after the_phone_number_for_dojo_noodle_bar THEN say the_phone_number_for_dojo_noodle_bar
    support: 3
    probability: 0.8654
    source: compiled
    evidence:
      - camrest-train-197#3
  - rule: IF customer may_i_have_the_phone_number, after curry_prince_is_an_indian_restaurant THEN say the_phone_number_is_01223_566388
    support: 3
    probability: 0.6389
    alternatives:
      the_phone_number_is_01223_244955: 0.1984
      their_number_is_01223_311911_will: 0.1257
    source: compiled
    evidence:
      - camrest-train-365#4
      - camrest-train-403#3
  - rule: IF customer may_i_have_the_phone_number, after darrys_cookhouse_and_wine_shop THEN say darrys_cookhouse_and_wine_shop
    support: 3
    probability: 0.6764
    alternatives:
      the_phone_number_is_01223_244955: 0.2583
    source: compiled
    evidence:
      - camrest-val-443#3
  - rule: IF customer may_i_have_the_phone_number, topic lucky THEN say nandos_is_located_in_the_south_area_address
    support: 3
    probability: 0.2715
    alternatives:
      the_lucky_star_is_located_at_cambridge_leisure: 0.2156
      the_address_is_cambridge_leisure_park_clifton_2: 0.2099
      the_phone_number_for_the_lucky_star: 0.1365
    source: compiled
    evidence:
      - camrest-test-608#2
  - rule: IF customer may_i_have_their_address_and_phone_number THEN say curry_prince_is_located_at_451_newmarket_road
    support: 2
    probability: 0.0511
    source: compiled
    evidence:
      - camrest-train-90#1
      - camrest-train-115#2
      - camrest-train-117#2
  - rule: IF customer may_i_have_their_address_and_phone_number, after there_is_restaurant_alimentum_which_is_a_modern THEN say restaurant_alimentum_is_located_at_152_154_hills
    support: 5
    probability: 0.956
    source: compiled
    evidence:
      - camrest-train-115#2
  - rule: IF customer may_i_have_their_address_and_phone_number, after the_cambridge_lodge_restaurant_serves_european THEN say the_address_is_cambridge_lodge_hotel_139
    support: 7
    probability: 0.9529
    source: compiled
    evidence:
      - camrest-train-347#3
  - rule: IF customer may_i_have_their_address_and_phone_number, topic chiquito THEN say chiquito_restaurant_bar_is_located_at_2g
    support: 3
    probability: 0.6264
    alternatives:
      chiquito_restaurant_bar_is_a_mexican_restaurant: 0.1875
    source: compiled
    evidence:
      - camrest-train-210#2
  - rule: IF customer may_i_have_their_address_and_phone_number, topic hut THEN say the_address_is_cambridge_lodge_hotel_139
    support: 3
    probability: 0.1628
    alternatives:
      pizza_hut_cherry_hinton_is_at_g4_cambridge: 0.15
      restaurant_alimentum_is_located_at_152_154_hills: 0.1404
      their_address_is_g4_cambridge_leisure_park: 0.1029
    source: compiled
    evidence:
      - camrest-train-115#2
      - camrest-train-347#3
  - rule: IF customer phone_number_please THEN say golden_wok_s_phone_number_is_01223_350688
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-1#2
      - camrest-train-189#2
      - camrest-train-287#1
  - rule: IF customer phone_number_please, after backstreet_bistro_is_at_2_sturton_street_city THEN say backstreet_bistro_is_at_2_sturton_street_city
    support: 2
    probability: 0.9329
    source: compiled
    evidence:
      - camrest-train-287#1
  - rule: IF customer phone_number_please, after pizza_hut_cherry_hinton_is_in_the_south THEN say pizza_hut_cherry_hinton_is_at_g4_cambridge
    support: 5
    probability: 0.9283
    source: compiled
    evidence:
      - camrest-test-587#1
  - rule: IF customer phone_number_please, after meghna_is_an_indian_restaurant_in_the_west THEN say the_phone_number_for_meghna_is_01223_727410
    support: 10
    probability: 0.932
    source: compiled
    evidence:
      - camrest-test-641#2
  - rule: IF customer phone_number_please, topic chop THEN say the_phone_number_for_meghna_is_01223_727410
    support: 3
    probability: 0.2426
    alternatives:
      their_address_is_36_saint_andrews_street: 0.1856
      prezzo_s_address_is_21_24_northampton_road: 0.1671
      the_address_is_3_34_saint_andrews_street: 0.1483
    source: compiled
    evidence:
      - camrest-test-641#2
  - rule: IF customer could_i_have_the_address_and_phone_number THEN say the_phone_number_is_01223_362456
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-95#3
      - camrest-train-157#3
      - camrest-val-410#2
  - rule: IF customer could_i_have_the_address_and_phone_number, after cote_is_a_french_restaurant_in_the_city THEN say their_phone_number_is_01223_302010
    support: 3
    probability: 0.8404
    source: compiled
    evidence:
      - camrest-train-95#3
  - rule: IF customer could_i_have_the_address_and_phone_number, after yes_la_tasca_is_a_nice_spanish_restaurant THEN say the_address_is_14_16_bridge_street
    support: 6
    probability: 0.9617
    source: compiled
    evidence:
      - camrest-train-157#3
  - rule: IF customer could_i_have_the_address_and_phone_number, after pizza_hut_cherry_hinton_is_in_the_south THEN say pizza_hut_cherry_hinton_is_at_g4_cambridge
    support: 5
    probability: 0.8295
    alternatives:
      the_postcode: 0.1003
    source: compiled
    evidence:
      - camrest-val-410#2
  - rule: IF customer could_i_have_the_address_and_phone_number, after thanh_binh_serves_vietnamese_food_and_is_located THEN say thanh_binh_s_address_is_17_magdalene_street
    support: 3
    probability: 0.8978
    source: compiled
    evidence:
      - camrest-val-423#2
  - rule: IF customer could_i_have_the_address_and_phone_number, after chiquito_restaurant_bar_is_a_mexican_restaurant THEN say chiquito_restaurant_bar_is_located_at_2g
    support: 6
    probability: 0.7205
    alternatives:
      their_phone_number_is_01223_302010: 0.1204
    source: compiled
    evidence:
      - camrest-test-566#1
  - rule: IF customer could_i_have_the_address_and_phone_number, topic curry THEN say curry_prince_is_located_at_451_newmarket_road
    support: 5
    probability: 0.1564
    alternatives:
      the_address_for_the_missing_sock_is_finders: 0.1496
      grafton_hotel_619_newmarket_road_fen_ditton: 0.1481
      their_address_is_thompsons_lane_fen_ditton: 0.1273
    source: compiled
    evidence:
      - camrest-test-622#2
  - rule: IF customer could_i_have_the_address_and_phone_number, topic chiquito THEN say chiquito_restaurant_bar_is_located_at_2g
    support: 5
    probability: 0.7194
    source: compiled
    evidence:
      - camrest-test-566#1
  - rule: IF customer yes_i_would_like_their_address_and_phone THEN say the_address_for_saigon_city_is_169_high
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-46#3
      - camrest-train-98#2
      - camrest-train-238#3
  - rule: IF customer yes_i_would_like_their_address_and_phone, after little_seoul_is_a_korean_restaurant THEN say the_address_is_regent_street_city_centre
    support: 2
    probability: 0.6473
    alternatives:
      little_seoul_is_located_at_108_regent_street: 0.3268
    source: compiled
    evidence:
      - camrest-train-46#3
  - rule: IF customer yes_i_would_like_their_address_and_phone, after thanh_binh_serves_vietnamese_food_and_is_located THEN say thanh_binh_s_address_is_17_magdalene_street
    support: 3
    probability: 0.918
    source: compiled
    evidence:
      - camrest-train-238#3
  - rule: IF customer yes_i_would_like_their_address_and_phone, after peking_restaurant_is_a_chinese_food_restaurant THEN say peking_restaurant_is_a_chinese_food_restaurant
    support: 2
    probability: 0.8557
    source: compiled
    evidence:
      - camrest-train-284#3
  - rule: IF customer yes_i_would_like_their_address_and_phone, after little_seoul_is_an_expensive_restaurant THEN say little_seoul_is_located_at_108_regent_street
    support: 5
    probability: 0.9511
    source: compiled
    evidence:
      - camrest-test-579#2
  - rule: IF customer yes_i_would_like_their_address_and_phone, topic binh THEN say thanh_binh_s_address_is_17_magdalene_street
    support: 4
    probability: 0.4181
    alternatives:
      the_address_is_15_magdalene_street_city_centre: 0.3437
      the_phone_number_is_01223_362456: 0.2138
    source: compiled
    evidence:
      - camrest-train-238#3
  - rule: IF customer yes_i_would_like_their_address_and_phone, topic nirala THEN say the_golden_wok_is_located_at_191_histon
    support: 4
    probability: 0.2759
    alternatives:
      the_phone_number_for_the_nirala_is_01223: 0.2362
      golden_wok_is_in_the_north_area: 0.2113
      golden_wok_s_phone_number_is_01223_350688: 0.1595
    source: compiled
    evidence:
      - camrest-val-505#2
  - rule: IF customer i_would_like_to_know_one THEN say curry_prince_is_located_at_451_newmarket_road
    support: 4
    probability: 0.0554
    source: compiled
    evidence:
      - camrest-train-35#2
      - camrest-train-104#1
      - camrest-train-165#1
  - rule: IF customer i_would_like_to_know_one, after the_lucky_star_is_also_a_cheap_restaurant THEN say the_lucky_star_is_located_at_cambridge_leisure
    support: 4
    probability: 0.9186
    source: compiled
    evidence:
      - camrest-val-429#3
  - rule: IF customer i_would_like_to_know_one, topic lucky THEN say the_lucky_star_is_located_at_cambridge_leisure
    support: 3
    probability: 0.2922
    alternatives:
      nandos_is_located_in_the_south_area_address: 0.2856
      the_address_is_cambridge_leisure_park_clifton_2: 0.2517
      the_phone_number_for_the_lucky_star: 0.1259
    source: compiled
    evidence:
      - camrest-val-429#3
  - rule: IF customer and_also_postcode_please THEN say their_postcode
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-238#4
      - camrest-train-268#3
      - camrest-val-446#3
  - rule: IF customer nope_that_ll_do_it_thank THEN say thank_you_for_using_our_system_good_bye
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-0#4
      - camrest-train-122#2
      - camrest-train-194#4
  - rule: IF customer nope_that_ll_do_it_thank, after they_serve_italian_food THEN say thank_you_for_using_the_cambridge_restaurant_2
    support: 5
    probability: 0.5004
    alternatives:
      have_a_nice_day: 0.3602
    source: compiled
    evidence:
      - camrest-train-0#4
  - rule: IF customer thank_you_bye_bye THEN say you_re_welcome_goodbye
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-263#4
      - camrest-train-299#5
      - camrest-val-410#3
  - rule: IF customer thank_you_bye_bye, after the_gardenia_s_phone_number_is_01223_356354 THEN say have_a_nice_day
    support: 2
    probability: 0.7979
    source: compiled
    evidence:
      - camrest-train-263#4
  - rule: IF customer ok_thank_you_and_good_bye THEN say thank_you_for_using_the_cambridge_restaurant
    support: 2
    probability: 0.5
    alternatives:
      you_re_welcome_goodbye: 0.5
    source: compiled
    evidence:
      - camrest-train-199#3
      - camrest-train-209#4
      - camrest-train-219#3
  - rule: IF customer ok_thank_you_and_good_bye, after curry_prince_is_located_at_451_newmarket_road THEN say goodbye_2
    support: 3
    probability: 0.4862
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.2057
    source: compiled
    evidence:
      - camrest-train-199#3
  - rule: IF customer ok_thank_you_and_good_bye, after peking_restaurant_is_a_chinese_food_restaurant THEN say you_re_welcome_goodbye
    support: 2
    probability: 0.6711
    source: compiled
    evidence:
      - camrest-train-209#4
  - rule: IF customer ok_thank_you_and_good_bye, after grafton_hotel_619_newmarket_road_fen_ditton THEN say you_re_welcome_goodbye
    support: 3
    probability: 0.5456
    alternatives:
      you_re_welcome_good_bye: 0.2449
    source: compiled
    evidence:
      - camrest-train-330#3
      - camrest-val-431#2
  - rule: IF customer thank_you_and_goodbye THEN say goodbye_2
    support: 3
    probability: 0.6
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.4
    source: compiled
    evidence:
      - camrest-train-96#3
      - camrest-train-316#2
      - camrest-train-343#4
  - rule: IF customer thank_you_and_goodbye, after the_golden_wok_is_located_at_191_histon THEN say you_re_welcome
    support: 4
    probability: 0.749
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.1153
    source: compiled
    evidence:
      - camrest-train-96#3
  - rule: IF customer thank_you_and_goodbye, after the_address_for_saigon_city_is_169_high THEN say thank_you_for_using_this_system_goodbye
    support: 3
    probability: 0.7079
    source: compiled
    evidence:
      - camrest-test-596#3
  - rule: IF customer you_too THEN say goodbye_2
    support: 3
    probability: 0.0314
    source: compiled
    evidence:
      - camrest-train-166#5
      - camrest-train-359#4
      - camrest-train-359#7
  - rule: IF customer you_too, after the_phone_number_for_dojo_noodle_bar THEN say the_phone_number_for_dojo_noodle_bar
    support: 3
    probability: 0.7309
    alternatives:
      good_bye_2: 0.1263
    source: compiled
    evidence:
      - camrest-train-359#4
  - rule: IF customer i_would_like_a_restaurant_that_serves_brazilian THEN say there_are_no_restaurants_matching_your_request
    support: 3
    probability: 0.0259
    source: compiled
    evidence:
      - camrest-train-84#0
      - camrest-train-140#0
      - camrest-train-265#0
  - rule: IF customer i_m_looking_for_a_moderately_priced_restaurant_2 THEN say i_am_sorry_there_is_no_restaurant_serving
    support: 2
    probability: 0.5
    alternatives:
      there_are_no_restaurants_matching_your_request: 0.5
    source: compiled
    evidence:
      - camrest-train-182#0
      - camrest-train-221#0
      - camrest-train-348#0
  - rule: IF customer can_i_please_have_their_address_and_phone THEN say the_phone_number_for_meghna_is_01223_727410
    support: 3
    probability: 0.1382
    source: compiled
    evidence:
      - camrest-train-58#0
      - camrest-train-345#1
      - camrest-val-512#1
  - rule: IF customer can_i_please_have_their_address_and_phone, after it_is_located_in_the_centre_part THEN say their_address_is_36_saint_andrews_street
    support: 4
    probability: 0.9526
    source: compiled
    evidence:
      - camrest-train-345#1
  - rule: IF customer yes_and_the_address_and_postcode_please THEN say the_postcode
    support: 3
    probability: 0.0341
    source: compiled
    evidence:
      - camrest-train-97#3
      - camrest-train-123#2
      - camrest-train-378#1
  - rule: IF customer yes_and_the_address_and_postcode_please, after there_are_three_mediterranean_restaurants THEN say the_gardenia_s_phone_number_is_01223_356354
    support: 2
    probability: 0.9379
    source: compiled
    evidence:
      - camrest-train-97#3
  - rule: IF customer yes_and_the_address_and_postcode_please, after yes_la_tasca_is_a_nice_spanish_restaurant THEN say the_address_is_14_16_bridge_street
    support: 6
    probability: 0.9742
    source: compiled
    evidence:
      - camrest-train-378#1
  - rule: IF customer yes_and_the_address_and_postcode_please, after meghna_is_an_indian_restaurant_in_the_west THEN say the_phone_number_for_meghna_is_01223_727410
    support: 10
    probability: 0.8727
    source: compiled
    evidence:
      - camrest-val-467#1
  - rule: IF customer yes_and_the_address_and_postcode_please, after dojo_noodle_bar_is_an_asian_oriental_restaurant THEN say the_phone_number_for_dojo_noodle_bar
    support: 5
    probability: 0.9478
    source: compiled
    evidence:
      - camrest-test-594#2
  - rule: IF customer yes_and_the_address_and_postcode_please, topic chop THEN say the_phone_number_for_meghna_is_01223_727410
    support: 3
    probability: 0.2254
    alternatives:
      their_address_is_36_saint_andrews_street: 0.1946
      prezzo_s_address_is_21_24_northampton_road: 0.1752
      the_address_is_3_34_saint_andrews_street: 0.146
    source: compiled
    evidence:
      - camrest-val-467#1
  - rule: IF customer thanks_goodbye THEN say thank_you_goodbye_2
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-2#3
      - camrest-train-35#3
      - camrest-train-189#3
  - rule: IF customer thanks_goodbye, after the_gardenia_is_located_at_2_rose_crescent THEN say you_re_welcome_goodbye
    support: 2
    probability: 0.3793
    alternatives:
      thank_you_for_using_our_system_good_bye: 0.2108
      you_re_welcome_good_bye: 0.1936
      thank_you_goodbye_2: 0.1823
    source: compiled
    evidence:
      - camrest-train-392#1
  - rule: IF customer ok_thank THEN say goodbye_2
    support: 3
    probability: 0.0833
    source: compiled
    evidence:
      - camrest-train-151#1
      - camrest-train-183#2
      - camrest-train-357#1
  - rule: IF customer ok_thank, after nandos_is_located_in_the_south_area_address THEN say the_phone_number_is_01223_244955
    support: 2
    probability: 0.5197
    alternatives:
      goodbye_2: 0.2501
    source: compiled
    evidence:
      - camrest-train-151#1
  - rule: IF customer thanks_again THEN say goodbye_2
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-94#5
      - camrest-train-192#5
      - camrest-test-576#5
  - rule: IF customer thank_you_for_all_your_help THEN say goodbye_2
    support: 3
    probability: 0.1075
    source: compiled
    evidence:
      - camrest-train-145#2
      - camrest-train-379#5
      - camrest-test-572#3
  - rule: IF customer okay_i_think_that_does_it_thanks THEN say thank_you_goodbye_2
    support: 3
    probability: 0.0254
    source: compiled
    evidence:
      - camrest-train-95#4
      - camrest-train-253#1
      - camrest-train-260#4
  - rule: IF customer okay_i_think_that_does_it_thanks, after the_address_is_cambridge_leisure_park_clifton_2 THEN say thank_you_for_choosing_our_system_good_bye
    support: 2
    probability: 0.577
    source: compiled
    evidence:
      - camrest-val-453#3
  - rule: IF customer any_type_of_food_will_be_fine THEN say meghna_is_an_indian_restaurant_in_the_west
    support: 2
    probability: 0.5
    alternatives:
      the_golden_wok_is_in_the_north_part: 0.5
    source: compiled
    evidence:
      - camrest-train-160#1
      - camrest-val-454#3
      - camrest-test-585#1
  - rule: IF customer how_about_french_food THEN say cote_is_a_french_restaurant_in_the_city
    support: 3
    probability: 0.6
    alternatives:
      restaurant_two_two_serves_french_food: 0.4
    source: compiled
    evidence:
      - camrest-train-47#2
      - camrest-train-137#1
      - camrest-train-189#1
  - rule: IF customer how_about_french_food, after i_m_sorry_there_are_no_restaurants_matching THEN say restaurant_two_two_serves_french_food
    support: 2
    probability: 0.651
    alternatives:
      there_are_several_restaurants_in_the_east_part: 0.1783
    source: compiled
    evidence:
      - camrest-train-47#2
  - rule: IF customer what_is_the_food_type_they_serve THEN say they_serve_italian_food
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-0#3
      - camrest-train-22#4
      - camrest-train-52#2
  - rule: IF customer what_is_the_address_phone_number_and_type THEN say grafton_hotel_619_newmarket_road_fen_ditton
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-166#2
      - camrest-train-172#2
      - camrest-train-223#2
  - rule: IF customer what_is_the_address_phone_number_and_type, after there_is_restaurant_alimentum_which_is_a_modern THEN say restaurant_alimentum_is_located_at_152_154_hills
    support: 5
    probability: 0.9602
    source: compiled
    evidence:
      - camrest-train-172#2
  - rule: IF customer what_is_the_address_phone_number_and_type, after the_missing_sock_is_a_cheap_restaurant THEN say the_address_for_the_missing_sock_is_finders
    support: 10
    probability: 0.9773
    source: compiled
    evidence:
      - camrest-train-384#1
  - rule: IF customer yes_please_and_the_address THEN say the_phone_number_for_meghna_is_01223_727410
    support: 3
    probability: 0.0623
    source: compiled
    evidence:
      - camrest-train-43#2
      - camrest-train-215#2
      - camrest-train-243#4
  - rule: IF customer yes_please_and_the_address, after yu_garden_is_a_chinese_restaurant THEN say yu_garden_s_address_is_529_newmarket_road
    support: 3
    probability: 0.9524
    source: compiled
    evidence:
      - camrest-train-43#2
  - rule: IF customer yes_please_and_the_address, after thanh_binh_is_a_vietnamese_restaurant THEN say thanh_binh_s_address_is_17_magdalene_street
    support: 7
    probability: 0.9592
    source: compiled
    evidence:
      - camrest-train-272#3
  - rule: IF customer yes_please_and_the_address, after the_cambridge_lodge_restaurant_serves_european THEN say the_address_is_cambridge_lodge_hotel_139
    support: 7
    probability: 0.9561
    source: compiled
    evidence:
      - camrest-val-489#3
  - rule: IF customer yes_please_and_the_address, topic hut THEN say the_address_is_cambridge_lodge_hotel_139
    support: 3
    probability: 0.1945
    alternatives:
      pizza_hut_cherry_hinton_is_at_g4_cambridge: 0.1753
      restaurant_alimentum_is_located_at_152_154_hills: 0.1387
      their_address_is_g4_cambridge_leisure_park: 0.1206
    source: compiled
    evidence:
      - camrest-val-489#3
  - rule: IF customer yes_please_and_the_address, topic binh THEN say thanh_binh_s_address_is_17_magdalene_street
    support: 3
    probability: 0.4191
    alternatives:
      the_address_is_15_magdalene_street_city_centre: 0.3442
      the_phone_number_is_01223_362456: 0.2126
    source: compiled
    evidence:
      - camrest-train-272#3
  - rule: IF customer address_please THEN say curry_prince_is_located_at_451_newmarket_road
    support: 2
    probability: 0.054
    source: compiled
    evidence:
      - camrest-train-89#1
      - camrest-train-292#3
      - camrest-train-353#2
  - rule: IF customer address_please, after cote_is_a_french_restaurant_in_the_city THEN say peking_restaurant_is_a_chinese_food_restaurant
    support: 2
    probability: 0.8642
    source: compiled
    evidence:
      - camrest-train-353#2
  - rule: IF customer address_please, after the_phone_number_for_the_lucky_star THEN say the_lucky_star_is_located_at_cambridge_leisure
    support: 2
    probability: 0.9339
    source: compiled
    evidence:
      - camrest-test-573#2
  - rule: IF customer address_please, topic lucky THEN say the_lucky_star_is_located_at_cambridge_leisure
    support: 2
    probability: 0.3061
    alternatives:
      the_address_is_cambridge_leisure_park_clifton_2: 0.2546
      nandos_is_located_in_the_south_area_address: 0.2471
    source: compiled
    evidence:
      - camrest-test-573#2
  - rule: IF customer yes_i_will_need_their_address_and_phone THEN say bangkok_city_is_located_in_24_green_street
    support: 3
    probability: 0.035
    source: compiled
    evidence:
      - camrest-train-196#4
      - camrest-train-235#3
      - camrest-val-522#0
  - rule: IF customer yes_i_will_need_their_address_and_phone, after the_phone_number_is_01223_566388 THEN say curry_prince_is_located_at_451_newmarket_road
    support: 2
    probability: 0.8861
    source: compiled
    evidence:
      - camrest-test-582#4
  - rule: IF customer yes_i_will_need_their_address_and_phone, after nandos_is_a_cheap_restaurant_in_the_south THEN say nandos_is_located_in_the_south_area_address
    support: 3
    probability: 0.8981
    source: compiled
    evidence:
      - camrest-test-620#3
  - rule: IF customer yes_i_will_need_their_address_and_phone, topic curry THEN say curry_prince_is_located_at_451_newmarket_road
    support: 3
    probability: 0.1651
    alternatives:
      the_address_for_the_missing_sock_is_finders: 0.1573
      grafton_hotel_619_newmarket_road_fen_ditton: 0.1515
      their_address_is_thompsons_lane_fen_ditton: 0.1275
    source: compiled
    evidence:
      - camrest-test-582#4
  - rule: IF customer yes_i_will_need_their_address_and_phone, topic lucky THEN say nandos_is_located_in_the_south_area_address
    support: 2
    probability: 0.2997
    alternatives:
      the_lucky_star_is_located_at_cambridge_leisure: 0.2514
      the_address_is_cambridge_leisure_park_clifton_2: 0.2285
      the_phone_number_for_the_lucky_star: 0.1151
    source: compiled
    evidence:
      - camrest-test-620#3
  - rule: IF customer could_i_have_their_phone_number_and_address THEN say their_phone_number_is_01223_302010
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-74#1
      - camrest-train-182#2
      - camrest-train-290#1
  - rule: IF customer could_i_have_their_phone_number_and_address, after the_cambridge_lodge_restaurant_serves_european THEN say the_cambridge_lodge_restaurant_is_located
    support: 3
    probability: 0.9124
    source: compiled
    evidence:
      - camrest-test-647#2
  - rule: IF customer yes_i_would_like_their_phone_number THEN say the_phone_number_for_the_nirala_is_01223
    support: 3
    probability: 0.0625
    source: compiled
    evidence:
      - camrest-train-28#3
      - camrest-val-406#3
      - camrest-val-463#3
  - rule: IF customer yes_i_would_like_their_phone_number, after the_golden_wok_is_in_the_north_part THEN say golden_wok_s_phone_number_is_01223_350688
    support: 2
    probability: 0.9303
    source: compiled
    evidence:
      - camrest-train-28#3
  - rule: IF customer yes_i_would_like_their_phone_number, after royal_spice_is_an_indian_restaurant THEN say it_s_address_is_victoria_avenue_chesterton
    support: 5
    probability: 0.9623
    source: compiled
    evidence:
      - camrest-val-406#3
  - rule: IF customer yes_i_would_like_their_phone_number, after yu_garden_is_a_chinese_restaurant THEN say their_address_is_529_newmarket_road_fen_ditton
    support: 7
    probability: 0.9721
    source: compiled
    evidence:
      - camrest-val-463#3
  - rule: IF customer yes_i_would_like_their_phone_number, after gourmet_burger_kitchen_is_a_restaurant_serving THEN say the_phone_number_is_01223_312598_and_postcode
    support: 4
    probability: 0.971
    source: compiled
    evidence:
      - camrest-test-633#2
  - rule: IF customer yes_i_would_like_their_phone_number, topic hut THEN say the_address_is_cambridge_lodge_hotel_139
    support: 2
    probability: 0.187
    alternatives:
      pizza_hut_cherry_hinton_is_at_g4_cambridge: 0.1716
      restaurant_alimentum_is_located_at_152_154_hills: 0.1321
      their_address_is_g4_cambridge_leisure_park: 0.1128
    source: compiled
    evidence:
      - camrest-test-646#2
  - rule: IF unknown THEN say what_is_the_price_range_you_would_prefer
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camrest-train-45#0
      - camrest-train-96#2
      - camrest-train-118#4
  - rule: IF unknown, after the_cow_pizza_kitchen_and_bar THEN say the_cow_pizza_kitchen_and_bar
    support: 3
    probability: 0.8879
    source: compiled
    evidence:
      - camrest-val-442#1
  - rule: IF customer what_ids_the_address_and_phone_number, after the_cambridge_lodge_restaurant_serves_european THEN say the_address_is_cambridge_lodge_hotel_139
    support: 7
    probability: 0.9725
    source: compiled
    evidence:
      - camrest-train-71#1
  - rule: IF customer no_any_price_range_is_fine, after anatolia_is_located_at_30_bridge_street_city THEN say anatolia_is_in_the_moderate_price_range
    support: 2
    probability: 0.9082
    source: compiled
    evidence:
      - camrest-train-107#4
  - rule: IF customer no_any_price_range_is_fine, after do_you_have_a_preference_on_the_price THEN say the_cambridge_lodge_restaurant_is_located
    support: 2
    probability: 0.6365
    alternatives:
      the_cambridge_lodge_restaurant_serves_european: 0.205
    source: compiled
    evidence:
      - camrest-val-539#1
  - rule: IF customer do_you_have_a_phone_number, after dojo_noodle_bar_is_an_asian_oriental_restaurant THEN say the_phone_number_for_dojo_noodle_bar
    support: 5
    probability: 0.6956
    alternatives:
      does_the_price_range_matter: 0.2798
    source: compiled
    evidence:
      - camrest-train-197#2
  - rule: IF customer what_kind_of_food_do_they_serve, after there_is_restaurant_alimentum_which_is_a_modern THEN say restaurant_alimentum_is_located_at_152_154_hills
    support: 5
    probability: 0.9687
    source: compiled
    evidence:
      - camrest-train-227#1
  - rule: IF customer i_do_not_have_a_preference_please_make, after do_you_have_a_preference_on_the_price THEN say la_margherita_is_an_italian_restaurant
    support: 2
    probability: 0.8009
    source: compiled
    evidence:
      - camrest-train-251#2
  - rule: IF customer can_you_tell_me_what_type_of_food, after frankie_and_bennys_is_an_expensive_italian THEN say the_address_is_cambridge_leisure_park_clifton
    support: 5
    probability: 0.9764
    source: compiled
    evidence:
      - camrest-train-285#2
  - rule: IF customer can_you_tell_me_what_type_of_food, after restaurant_alimentum_is_located_at_152_154_hills THEN say restaurant_alimentum_is_located_at_152_154_hills
    support: 2
    probability: 0.8534
    source: compiled
    evidence:
      - camrest-test-654#1
  - rule: IF customer that_sounds_great_may_i_have_their_address, after restaurant_two_two_serves_french_food THEN say restaurant_two_two_s_address_is_22_chesterton
    support: 6
    probability: 0.9736
    source: compiled
    evidence:
      - camrest-train-291#3
  - rule: IF customer that_sounds_great_may_i_have_their_address, after thanh_binh_is_a_vietnamese_restaurant THEN say the_phone_number_is_01223_362456
    support: 3
    probability: 0.7324
    alternatives:
      their_phone_number_is_01223_368786_may: 0.2346
    source: compiled
    evidence:
      - camrest-train-350#2
  - rule: IF customer that_sounds_great_may_i_have_their_address, after the_river_bar_steakhouse_and_grill THEN say their_address_is_quayside_off_bridge_street
    support: 5
    probability: 0.985
    source: compiled
    evidence:
      - camrest-val-477#2
  - rule: IF customer that_sounds_great_may_i_have_their_address, after royal_spice_is_an_indian_restaurant THEN say it_s_address_is_victoria_avenue_chesterton
    support: 5
    probability: 0.8122
    alternatives:
      restaurant_two_two_s_address_is_22_chesterton: 0.1638
    source: compiled
    evidence:
      - camrest-test-561#3
  - rule: IF customer can_i_have_the_address_and_telephone_number, after chiquito_restaurant_bar_is_a_mexican_restaurant THEN say chiquito_restaurant_bar_is_located_at_2g
    support: 6
    probability: 0.9443
    source: compiled
    evidence:
      - camrest-train-385#2
  - rule: IF customer i_don_t_care_either_one_is_fine, after there_are_three_moderately_priced_restaurants THEN say curry_prince_is_an_indian_restaurant
    support: 2
    probability: 0.8907
    source: compiled
    evidence:
      - camrest-val-447#1
  - rule: IF customer is_there_another_one, after pizza_hut_cherry_hinton_is_in_the_south THEN say there_is_restaurant_alimentum_which_is_a_modern
    support: 2
    probability: 0.8769
    source: compiled
    evidence:
      - camrest-test-552#1
  - rule: IF customer can_you_find_me_a_corsica_restaurant, after cote_is_a_french_restaurant_in_the_city THEN say restaurant_two_two_serves_french_food
    support: 3
    probability: 0.9028
    source: compiled
    evidence:
      - camrest-test-571#1
