cuecard: 1
name: star-weather
description: Compiled by cuecard from build/star_weather.jsonl.
compiled:
  corpus: build/star_weather.jsonl
  corpus_sha256: ef6410bae0d02a6286251da8361bf8694c7092ba8d9d43bcbe237bc287dc8b80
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
    interactions: 222
    turns: 1099
    customer_clusters: 72
    agent_clusters: 69
    customer_clustered: 0.9227
    agent_clustered: 0.9753
    topics: 5
    rules: 351
matcher:
  threshold: 0.2
  keyword_weight: 0.5
  prune: 0.2
  word_threshold: 0.25
actions:
  when_will_it_be_nice_again:
    role: customer
    says: When will it be nice again?
    size: 46
    examples:
      - when will it be nice again
      - when will it be nice?
      - yuck!!! WHen will it be nice again?
      - Gross!! When will it be nice again?
      - When will it be nice out again?
      - Hmm. When will it be nice there?
      - When will it be nice and sunny?
      - Hmm. When will it be nice out?
      - Wow, cold billy. When will it be nice again?
  hello:
    role: customer
    says: Hello
    size: 44
    examples:
      - hello
  can_you_tell_me_when_it_will:
    role: customer
    says: Can you tell me when it will be nice again?
    size: 33
    examples:
      - Can you tell me when it will be nice again?
      - Can you tell me when it will be nice?
      - Hm.. Can you tell me when it will be nice?
      - Hmm. Can you tell me when it will be nice in Chicago?
      - hmm. Can you tell me when it will be sunny?
      - Thanks. Can you tell me when it will be sunny again in Pittsburgh
      - Could you tell me when it will be sunny?
      - Can you tell me when it will be nicer out then?
  when_will_it_be_sunny:
    role: customer
    says: when will it be sunny?
    size: 32
    examples:
      - when will it be sunny
      - Hmm, when will it be sunny in detroit?
      - Hmm, when will it be sunny out again?
      - When will it be sunny again in Los Angeles?
      - When will it be sunny in New York City?
      - Yes but when will it be sunny? what day?
      - How about Saturday? When will it be sunny again?
  thanks:
    role: customer
    says: Thanks
    size: 31
    examples:
      - Thanks
  can_you_tell_me_what_the_weather_will:
    role: customer
    says: Can you tell me what the weather will be like on Thursday?
    size: 31
    examples:
      - Can you tell me what the weather will be like on Thursday?
      - Can you tell me what the weather will be like on Thursday in Chicago?
      - Can you tell me what the weather will be like on Monday.
      - Can you tell me what the weather will be like tomorrow?
      - Hello, can you tell me what the weather will be like on Saturday?
      - Hello, can you tell me what the weather will be like tomorrow?
      - Can you tell me what the weather will be like Wednesday?
      - Can you tell me what the weather will be like in Detroit tomorrow?
      - Can you tell me what the weather will be like tomorrow, Saturday?
      - Can you please tell me what the weather will be like on Tuesday?
      - Can you tell me what the weather will be like in Chicago on Friday?
      - Can you tell me what the weather will be like on Sunday in New York City?
      - Can you tell me what it will be like on Sunday?
      - Can you tell me what the weather will be in Chicago on Wednesday?
  what_will_the_weather_be_like_tomorrow:
    role: customer
    says: What will the weather be like tomorrow?
    size: 29
    examples:
      - What will the weather be like tomorrow?
      - hello, what will the weather be like tomorrow?
      - How will the weather be like tomorrow?
      - What will the weather be like Friday?
      - Hi what will the weather be like tomorrow in Los Angeles?
      - What will the weather be like tomorrow in Los Angeles (Wednesday).
      - What will the weather be like tomorrow? It's tuesday in Chicago
      - What with the weather be like tomorrow?
      - Hello. What will the weather be like Sunday?
      - What will the weather be like Tomorrow? It is sunday and NYC.
  that_is_all_thanks:
    role: customer
    says: That is all. Thanks.
    size: 24
    examples:
      - That is all thanks!!
      - That is all, thanks again.
      - That is all.
      - Thanks that is all
      - Sounds nice. That is all. Thanks
      - No that is all
      - That's all. Thanks
      - Thank you, that is all I need.
  yes_what_will_the_weather:
    role: customer
    says: Yes. What will the weather be like in New York City tomorrow?
    size: 24
    examples:
      - Yes. What will the weather be like in New York City tomorrow?
      - Yes what will the weather be like in new york city compared to Pittsburgh tomorrow?
      - What will the weather be like in New York City on Wednesday?
      - Yes. What is the weather going to be in New York city tomorrow?
      - What will it be like in New York city on monday?
      - Okay, what about weather in New York City tomorrow?
  what_will_the_weather_be_like_tomorrow_2:
    role: customer
    says: What will the weather be like tomorrow in Detroit?
    size: 23
    examples:
      - what will the weather be like tomorrow in Detroit
      - what will the weather be like tomorrow in Chicago
      - What will the weather be like tomorrow in Pittsburgh?
      - what will the weather be like in Detroit tomorrow?
      - what will the weather be like tomorrow in New York
      - What will the weather be like tomorrow in Pittsburg
      - What will the weather be here tomorrow in Detroit?
      - What will the weather be like tomorrow in Chicago? It's Thursday today.
  when_will_the_weather_be_nice:
    role: customer
    says: When will the weather be nice?
    size: 22
    examples:
      - When will the weather be nice?
      - When will the weather be nice again?
      - Yuck. When will the weather be nice again? Sunny and warm?
  thank:
    role: customer
    says: Thank you
    size: 20
    examples:
      - Thank You
  no_thanks_again_have_a_good_day:
    role: customer
    says: No. Thanks again. Have a good day.
    size: 20
    examples:
      - No. Thanks again. Have a good day.
      - Thanks. Have a good day.
  thanks_that_s_all_i_needed:
    role: customer
    says: thanks. that's all i needed.
    size: 20
    examples:
      - thanks. that's all i needed.
      - that's all i needed, thanks.
      - okay, that's all I needed.
      - Great that's all I needed
      - alright thanks, thats all I needed. Bye for now.
      - Awesome. That's all I need. Thanks.
      - Ok great, That's all I need. Thanks
      - Ok thank you. That's all I need today
      - Alright. Thank you. That's all I needed. Goodbye.
  what_is_the_weather_like_tomorrow:
    role: customer
    says: What is the weather like tomorrow?
    size: 20
    examples:
      - What is the weather like tomorrow?
      - Hello, what is the weather like tomorrow?
      - What is the weather like tomorrow in Chicago?
      - What is the weather like for Monday?
      - What is the weather like this Sunday?
  what_s_the_weather_in_chicago_tomorrow:
    role: customer
    says: What's the weather in Chicago tomorrow?
    size: 20
    examples:
      - What's the weather in Chicago tomorrow?
      - What's the weather in Chicago Friday
      - What will the weather be like in Chicago tomorrow
      - Okay and how is the weather in Chicago tomorrow?
  alright_thanks_for_your_help_goodbye:
    role: customer
    says: Alright, thanks for your help. Goodbye
    size: 19
    examples:
      - Alright, thanks for your help. Goodbye
      - Great. Thanks for your help. Goodbye.
  can_you_tell_me_the_weather_tomorrow_please:
    role: customer
    says: Can you tell me the weather tomorrow, please?
    size: 19
    examples:
      - Can you tell me the weather tomorrow, please?
      - Can you tell me the weather tomorrow in Chicago?
      - Can you tell me the weather in NYC tomorrow please?
      - Can you tell me the weather in Pittsburgh?
      - Could you tell me the weather tomorrow?
      - Can you tell me the weather in Chicago tomorrow?
      - Can you tell me the weather tomorrow in New York City please?
  what_s_the_weather_going:
    role: customer
    says: What's the weather going to be like tomorrow?
    size: 18
    examples:
      - What's the weather going to be like tomorrow?
      - Hi, what's the weather going to be like tomorrow?
      - What's the weather going to be like tomorrow in Los Angeles?
      - What the weather going to be in detroit tomorrow
      - What's the weather going to be like tomorrow in the Motor City?
      - What's the weather going to be like on Thursday in Detroit?
      - Hey, what's the weather going to be like in NYC tomorrow?
      - Hi, what's the weather going to be like in Pittsburgh tomorrow (Sunday)
      - Sure, what's the weather going to be in NYC tomorrow?
  hi:
    role: customer
    says: Hi
    size: 18
    examples:
      - Hi.
  can_you_check_the_weather_tomorrow:
    role: customer
    says: Can you check the weather tomorrow?
    size: 18
    examples:
      - Can you check the weather tomorrow?
      - Hello, can you check the weather for me tomorrow
      - Hi! Can you check the weather for tomorrow please?
      - Can you check the weather for Thursday in LA?
  i_d_like_to_know_what_the_weather:
    role: customer
    says: I'd like to know what the weather will be like tomorrow.
    size: 17
    examples:
      - I'd like to know what the weather will be like tomorrow.
      - I'd like to know what the weather will be in Pittsburgh tomorrow.
      - I'd like to know what the weather will be tomorrow in San Francisco.
      - I'll like to know what the weather will be like tomorrow
      - I'll like to know what the weather will be like tomorrow in chicago
      - what the weather will be like tomorrow
      - I would like to know what the weather will be like tomorrow, Saturday, in Los Angeles
      - yes i would like to know what the weather in Chicago will be like tomorrow
  hi_what_s_the_weather_in_pittsburgh_friday:
    role: customer
    says: Hi what's the weather in Pittsburgh Friday
    size: 17
    examples:
      - Hi what's the weather in Pittsburgh Friday
  i_need_the_weather_in_san_francisco_please:
    role: customer
    says: I need the weather in San Francisco, please.
    size: 15
    examples:
      - I need the weather in San Francisco, please.
  gross_do_you_know_when_the_weather_will:
    role: customer
    says: Gross, do you know when the weather will be nicer again?
    size: 14
    examples:
      - Gross, do you know when the weather will be nicer again?
      - Do you know when the weather will be nicer, like sunny weather?
      - Yuck! Do you know when it will be nicer again?
  and_when_is_it_going_to_be_sunny:
    role: customer
    says: And when is it going to be sunny next in Chicago?
    size: 14
    examples:
      - And when is it going to be sunny next in Chicago?
  no_thanks:
    role: customer
    says: No, thanks.
    size: 13
    examples:
      - No, thanks.
      - No, thank you.
      - 'No'
      - No thank you. Goodbye.
  nice_can_you_tell_me_tomorrows_weather:
    role: customer
    says: Nice. Can you tell me tomorrows weather in Pittsburgh too please?
    size: 13
    examples:
      - Nice. Can you tell me tomorrows weather in Pittsburgh too please?
      - Could you tell me tomorrows weather in Pittsburgh, too please?
      - Can you tell me tomorrows weather in Pittsburgh please
      - Nice. Can you tell me tomorrows weather in San Francisco too?
      - Nice. Can you tell me tomorrows weather in New York City, too?
      - Can you tell me tomorrows weather in Detroit?
      - Wait - can you tell me tomorrows weather in San Francisco, too please?
  i_would_like_to_know_the_weather:
    role: customer
    says: I would like to know the weather for Saturday.
    size: 13
    examples:
      - I would like to know the weather for saturday
      - I would like to know the weather for Tuesday
      - I would like to know the weather on Friday in Chicago
      - Hi, I would like to know the weather tomorrow (Wednesday) in Pittsburgh
  monday:
    role: customer
    says: Monday
    size: 12
    examples:
      - Monday
  what_s_the_weather_tomorrow:
    role: customer
    says: What's the weather tomorrow?
    size: 12
    examples:
      - What's the weather tomorrow/
      - What is the weather tomorrow?
      - What's the weather tomorrow in NYC?
      - What's the weather for tomorrow?
  what_will_the_weather_be_like_tomorrow_3:
    role: customer
    says: What will the weather be like tomorrow in San Francisco?
    size: 12
    examples:
      - What will the weather be like Tomorrow in San Francisco?
      - what the weather will be like tomorrow in San Francisco
      - What will the weather be like in San Francisco Tomorrow ?
      - What will the weather be like tomorrow? I'm in San Francisco!
      - What's the weather like tomorrow in San Francisco?
      - What will the weather be like in San Francisco on Tuesday?
  ok_thank:
    role: customer
    says: Ok thank you.
    size: 12
    examples:
      - ok thank you
      - oh ok thank you
      - Ok thanks
  great_thank:
    role: customer
    says: Great thank you
    size: 12
    examples:
      - Great, thank you!!!
      - Great thanks.
      - wow great. thank you
      - Great. Thank you so much. Goodbye.
  please_find_the_weather_for_saturday:
    role: customer
    says: Please find the weather for Saturday.
    size: 12
    examples:
      - Please find the weather for Saturday.
      - Please find the weather for Thursday!
      - Please find the weather for Wednesday
      - Hi, please find the weather for Monday
      - Please find the weather for Sunday in San Francisco
  can_you_compare_tomorrows_weather_in_la:
    role: customer
    says: Can you compare tomorrows weather in LA to the weather in Chicago?
    size: 12
    examples:
      - Can you compare tomorrows weather in LA to the weather in Chicago?
      - Yes, can you compare tomorrow's weather in Pittsburgh to the weather in Chicago tomorrow?
  good_idea:
    role: customer
    says: Good idea.
    size: 12
    examples:
      - Good idea.
  okay_thank:
    role: customer
    says: okay thank you
    size: 11
    examples:
      - Okay, thank you.
      - Okay, thanks!
  show_me_tomorrows_weather_for_detroit:
    role: customer
    says: Show me tomorrows weather for detroit.
    size: 11
    examples:
      - Show me tomorrows weather for detroit.
      - Yeah just show me tomorrows weather for detroit.
      - Show me tomorrows weather for Chicago.
      - Can you show me tomorrows weather?
      - Just show me tomorrow's weather for San Fran.
      - Show me tomorrows weather for pittsburg to compare
  what_about_friday:
    role: customer
    says: What about Friday?
    size: 11
    examples:
      - What about Friday?
      - Thank you, what about Friday?
  what_about_tuesday:
    role: customer
    says: What about Tuesday?
    size: 10
    examples:
      - What about Tuesday?
      - What about Tuesday is it sunny?
      - Gross, snow. What about Tuesday
  i_need_to_know_the_weather_tomorrow:
    role: customer
    says: I need to know the weather tomorrow.
    size: 10
    examples:
      - I need to know the weather tomorrow.
      - I need to know the weather
      - I need to know the weather tomorrow, please.
      - I need to know the weather for Tuesday.
  when_will_the_weather_be_bad:
    role: customer
    says: when will the weather be bad?
    size: 10
    examples:
      - when will the weather be bad?
      - When will the weather be bad again?
      - Thank you. When will the weather be bad next?
      - when will it be bad?
  can_you_compare_tomorrows_weather_in_san:
    role: customer
    says: Can you compare tomorrows weather in San Francisco to the weather in Los Angeles?
    size: 9
    examples:
      - Can you compare tomorrows weather in San Francisco to the weather in Los Angeles?
      - compare tomorrow's weather in Los Angeles to the weather in San Francisco
      - Could you compare tomorrow's weather in San Francisco to the weather in Chicago, please?
      - Please compare Tuesday's weather in San Francisco to the weather in Los Angeles.
      - kindly compare tomorrow's weather in Chicago to the weather in Los Angeles
  tomorrow_please:
    role: customer
    says: Tomorrow please
    size: 9
    examples:
      - Tomorrow please
  can_you_compare_the_weather_tomorrow_in_detroit:
    role: customer
    says: Can you compare the weather tomorrow in Detroit to Chicago?
    size: 9
    examples:
      - Can you compare the weather tomorrow in Detroit to Chicago?
  ok_thanks_and_goodbye:
    role: customer
    says: OK. Thanks and goodbye.
    size: 8
    examples:
      - OK. Thanks and goodbye.
      - Excellent! Thanks and goodbye.
  perfect_thanks_and_bye:
    role: customer
    says: Perfect. Thanks, and bye!
    size: 8
    examples:
      - Perfect. Thanks, and bye!
      - Perfect. Thanks.
      - Okay, great, thanks and bye!
  what_about_wednesday:
    role: customer
    says: What about Wednesday?
    size: 8
    examples:
      - What about Wednesday?
      - How about Wednesday?
  hey_can_you_get_me_the_weather_forecast:
    role: customer
    says: Hey, can you get me the weather forecast?
    size: 8
    examples:
      - Hey, can you get me the weather forecast?
  i_want_tomorrows_weather_in_san_fran:
    role: customer
    says: I want tomorrows weather in San Fran
    size: 8
    examples:
      - I want tomorrows weather in San Fran
  alright_when_will_it_rain:
    role: customer
    says: Alright when will it rain?
    size: 8
    examples:
      - Alright when will it rain?
      - Will it rain tomorrow?
  hi_what_s_the_weather_like_tomorrow_sat:
    role: customer
    says: Hi what's the weather like tomorrow (sat) in LA?
    size: 8
    examples:
      - Hi what's the weather like tomorrow (sat) in LA?
  detroit_please:
    role: customer
    says: Detroit please.
    size: 8
    examples:
      - Detroit please.
      - Monday in Detroit please
  i_need_the_weather_forecast_for_monday:
    role: customer
    says: I need the weather forecast for Monday.
    size: 8
    examples:
      - I need the weather forecast for Monday.
      - I need the weather forecast for Tuesday in Pittsburgh please.
      - need the weather forecast for Tuesday in San Francisco..
  what_would_the_weather_be_like_in_los:
    role: customer
    says: What would the weather be like in Los Angeles tomorrow
    size: 8
    examples:
      - What would the weather be like in Los Angeles tomorrow
      - Hello, what would the weather be like tomorrow in Chicago
      - What will the weather be like here in Los Angeles tomorrow?
      - what will the weather look like in Los Angels tomorrow
  thanks_have_a_great_day:
    role: customer
    says: Thanks. Have a great day
    size: 7
    examples:
      - Thanks. Have a great day
      - Thanks for the information. Have a great day
      - No thanks. Have a great one!
      - Awesome. Thank you so much! Have a great day!
      - Awesome, thanks. That's all I needed. Have a great day!
  oh_wow_what_about_in_chicago:
    role: customer
    says: Oh wow, what about in Chicago on the same day?
    size: 7
    examples:
      - Oh wow, what about in Chicago on the same day?
  i_want_to_know_the_weather_in_detroit:
    role: customer
    says: I want to know the weather in Detroit on Tuesday?
    size: 7
    examples:
      - I want to know the weather in Detroit on Tuesday?
      - I want to know the weather for Tuesday.
      - Hi I want to know the weather
  could_you_compare_the_weather_in_chicago:
    role: customer
    says: Could you compare the weather in Chicago to Detroit?
    size: 7
    examples:
      - Could you compare the weather in Chicago to Detroit?
      - Could you compare the weather to Detroit's weather?
  how_does_tomorrow_s_weather_compare_to_san:
    role: customer
    says: How does tomorrow's weather compare to San Francisco?
    size: 7
    examples:
      - How does tomorrow's weather compare to San Francisco?
  what_will_the_weather_be_there_on_thursday:
    role: customer
    says: What will the weather be there on Thursday?
    size: 7
    examples:
      - What will the weather be there on Thursday?
  hello_what_is_the_weather_going:
    role: customer
    says: Hello. What is the weather going to be like on Monday in Los Angeles?
    size: 7
    examples:
      - Hello. What is the weather going to be like on Monday in Los Angeles?
      - What's the weather going to be like on Tuesday in Los Angeles?
      - What is the weather like on Monday in Detroit?
  omg_pittsburgh_rules_ok_thats_it_for_now:
    role: customer
    says: Omg Pittsburgh rules! Ok thats it for now thanks!
    size: 6
    examples:
      - Omg Pittsburgh rules! Ok thats it for now thanks!
  damn_it_thank_you_for_your_help:
    role: customer
    says: Damn it. Thank you for your help
    size: 6
    examples:
      - Damn it. Thank you for your help
      - Ok, thank you for your help!
  thank_you_very_much:
    role: customer
    says: Thank you very much.
    size: 6
    examples:
      - Thank you very much.
      - Alright. Thank you very much.
  no_thank_you_have_a_nice_day:
    role: customer
    says: No, thank you. Have a nice day.
    size: 6
    examples:
      - No, thank you. Have a nice day.
  oh_my_god_that_s_awful_can:
    role: customer
    says: Oh my god that's awful! Can you see when it will be nice again?
    size: 6
    examples:
      - Oh my god that's awful! Can you see when it will be nice again?
  los_angeles_on_friday_please:
    role: customer
    says: Los Angeles on Friday please.
    size: 6
    examples:
      - Los Angeles on Friday please.
      - Friday please.
  when_is_the_weather_supposed_to_be_nice:
    role: customer
    says: When is the weather supposed to be nice again?
    size: 6
    examples:
      - When is the weather supposed to be nice again?
      - What is the weather supposed to be on Sunday?
  thanks_thats_everything:
    role: customer
    says: Thanks thats everything.
    size: 5
    examples:
      - Thanks thats everything.
  what_s_it_gonna_be_like_tomorrow:
    role: customer
    says: What's it gonna be like tomorrow in LA?
    size: 5
    examples:
      - What's it gonna be like tomorrow in LA?
      - Yeah, what's it gonna be like tomorrow in New York?
  thank_you_and_goodbye:
    role: agent
    says: Thank you and goodbye.
    size: 160
    examples:
      - Thank you and goodbye.
  is_there_anything_else_that_i_can:
    role: agent
    says: Is there anything else that I can do for you?
    size: 142
    examples:
      - Is there anything else that I can do for you?
  hello_how_can_i_help:
    role: agent
    says: Hello, how can I help?
    size: 55
    examples:
      - Hello, how can I help?
  for_what_day_would_you_like_the_weather:
    role: agent
    says: For what day would you like the weather forecast?
    size: 28
    examples:
      - For what day would you like the weather forecast?
  i_am_sorry_i_don_t_quite_understand:
    role: agent
    says: I am sorry, I don't quite understand what you mean. I am only able to tell you the weather.
    size: 27
    examples:
      - I am sorry, I don't quite understand what you mean. I am only able to tell you the weather.
  for_what_location_would_you_like_the_weather:
    role: agent
    says: For what location would you like the weather forecast?
    size: 22
    examples:
      - For what location would you like the weather forecast?
  it_will_be_sunny_all_day_on_sunday:
    role: agent
    says: It will be Sunny all day on Sunday in Chicago, with temperatures of around 21 degrees celsius.
    size: 18
    examples:
      - It will be Sunny all day on Sunday in Chicago, with temperatures of around 21 degrees celsius.
      - It will be Sunny all day on Sunday in Pittsburgh, with temperatures of around 21 degrees celsius.
      - It will be Sunny all day on Sunday in San Francisco, with temperatures of around 21 degrees celsius.
      - It will be Cloudy all day on Monday in Chicago, with temperatures of around 21 degrees celsius.
      - It will be Snowing all day on Sunday in Detroit, with temperatures of around 21 degrees celsius.
      - It will be Raining all day on Saturday in Chicago, with temperatures of around 21 degrees celsius.
      - It will be Sunny all day on Monday in Detroit, with temperatures of around 21 degrees celsius.
      - It will be Sunny all day on Tuesday in Detroit, with temperatures of around 21 degrees celsius.
      - It will be Sunny all day on Thursday in Detroit, with temperatures of around 21 degrees celsius.
      - It will be Snowing all day on Thursday in Detroit, with temperatures of around 21 degrees celsius.
  it_will_be_raining_all_day_on_sunday:
    role: agent
    says: It will be Raining all day on Sunday in Detroit, with temperatures of around 1 degrees celsius.
    size: 17
    examples:
      - It will be Raining all day on Sunday in Detroit, with temperatures of around -1 degrees celsius.
      - It will be Raining all day on Sunday in Chicago, with temperatures of around -1 degrees celsius.
      - It will be Raining all day on Wednesday in Detroit, with temperatures of around -1 degrees celsius.
      - It will be Raining all day on Saturday in Detroit, with temperatures of around -1 degrees celsius.
      - It will be Raining all day on Thursday in Detroit, with temperatures of around 1 degrees celsius.
      - It will be Raining all day on Monday in Pittsburgh, with temperatures of around 1 degrees celsius.
      - It will be Raining all day on Friday in Chicago, with temperatures of around 1 degrees celsius.
      - It will be Raining all day on Saturday in Chicago, with temperatures of around 1 degrees celsius.
      - It will be Sunny all day on Thursday in Detroit, with temperatures of around 1 degrees celsius.
      - It will be Snowing all day on Monday in Detroit, with temperatures of around -1 degrees celsius.
      - It will be Raining all day on Saturday in San Francisco, with temperatures of around 1 degrees celsius.
  it_will_be_cloudy_all_day_on_saturday:
    role: agent
    says: It will be Cloudy all day on Saturday in Detroit, with temperatures of around 3 degrees celsius.
    size: 16
    examples:
      - It will be Cloudy all day on Saturday in Detroit, with temperatures of around 3 degrees celsius.
      - It will be Cloudy all day on Saturday in Chicago, with temperatures of around -3 degrees celsius.
      - It will be Cloudy all day on Tuesday in Detroit, with temperatures of around -3 degrees celsius.
      - It will be Cloudy all day on Wednesday in Detroit, with temperatures of around 3 degrees celsius.
      - It will be Sunny all day on Saturday in Chicago, with temperatures of around 3 degrees celsius.
      - It will be Sunny all day on Tuesday in Detroit, with temperatures of around 3 degrees celsius.
      - It will be Sunny all day on Wednesday in Detroit, with temperatures of around 3 degrees celsius.
      - It will be Raining all day on Monday in Detroit, with temperatures of around 3 degrees celsius.
      - It will be Cloudy all day on Monday in Chicago, with temperatures of around 3 degrees celsius.
      - It will be Cloudy all day on Friday in Chicago, with temperatures of around -3 degrees celsius.
      - It will be Snowing all day on Monday in Detroit, with temperatures of around 3 degrees celsius.
      - It will be Cloudy all day on Friday in Los Angeles, with temperatures of around 3 degrees celsius.
  it_will_be_sunny_all_day_on_sunday_2:
    role: agent
    says: It will be Sunny all day on Sunday in Chicago, with temperatures of around 13 degrees celsius.
    size: 15
    examples:
      - It will be Sunny all day on Sunday in Chicago, with temperatures of around 13 degrees celsius.
      - It will be Snowing all day on Sunday in Detroit, with temperatures of around 13 degrees celsius.
      - It will be Raining all day on Friday in Chicago, with temperatures of around 13 degrees celsius.
      - It will be Raining all day on Wednesday in Chicago, with temperatures of around 13 degrees celsius.
      - It will be Sunny all day on Monday in Pittsburgh, with temperatures of around 13 degrees celsius.
      - It will be Sunny all day on Saturday in Pittsburgh, with temperatures of around 13 degrees celsius.
      - It will be Sunny all day on Monday in San Francisco, with temperatures of around 13 degrees celsius.
      - It will be Sunny all day on Monday in New York City, with temperatures of around 13 degrees celsius.
      - It will be Sunny all day on Friday in New York City, with temperatures of around 13 degrees celsius.
      - It will be Raining all day on Monday in Pittsburgh, with temperatures of around 13 degrees celsius.
      - It will be Partly Cloudy all day on Wednesday in Detroit, with temperatures of around 13 degrees celsius.
  it_will_be_sunny_all_day_on_friday:
    role: agent
    says: It will be Sunny all day on Friday in Detroit, with temperatures of around 25 degrees celsius.
    size: 15
    examples:
      - It will be Sunny all day on Friday in Detroit, with temperatures of around 25 degrees celsius.
      - It will be Sunny all day on Friday in Chicago, with temperatures of around 25 degrees celsius.
      - It will be Sunny all day on Saturday in Detroit, with temperatures of around 25 degrees celsius.
      - It will be Sunny all day on Friday in Los Angeles, with temperatures of around 25 degrees celsius.
      - It will be Sunny all day on Friday in New York City, with temperatures of around 25 degrees celsius.
      - It will be Raining all day on Friday in Chicago, with temperatures of around 25 degrees celsius.
      - It will be Sunny all day on Tuesday in Pittsburgh, with temperatures of around 25 degrees celsius.
      - It will be Partly Cloudy all day on Saturday in Detroit, with temperatures of around 25 degrees celsius.
      - It will be Sunny all day on Wednesday in New York City, with temperatures of around 25 degrees celsius.
      - It will be Sunny all day on Sunday in New York City, with temperatures of around 25 degrees celsius.
      - It will be Cloudy all day on Monday in Los Angeles, with temperatures of around 25 degrees celsius.
      - It will be Cloudy all day on Wednesday in Los Angeles, with temperatures of around 25 degrees celsius.
  it_will_be_sunny_all_day_on_tuesday:
    role: agent
    says: It will be Sunny all day on Tuesday in Detroit, with temperatures of around 15 degrees celsius.
    size: 15
    examples:
      - It will be Sunny all day on Tuesday in Detroit, with temperatures of around 15 degrees celsius.
      - It will be Sunny all day on Monday in Detroit, with temperatures of around 15 degrees celsius.
      - It will be Sunny all day on Wednesday in Detroit, with temperatures of around 15 degrees celsius.
      - It will be Raining all day on Wednesday in Detroit, with temperatures of around 15 degrees celsius.
      - It will be Cloudy all day on Tuesday in San Francisco, with temperatures of around 15 degrees celsius.
      - It will be Sunny all day on Monday in Chicago, with temperatures of around 15 degrees celsius.
      - It will be Partly Cloudy all day on Friday in Detroit, with temperatures of around 15 degrees celsius.
      - It will be Sunny all day on Wednesday in Pittsburgh, with temperatures of around 15 degrees celsius.
      - It will be Sunny all day on Friday in Los Angeles, with temperatures of around 15 degrees celsius.
      - It will be Sunny all day on Wednesday in San Francisco, with temperatures of around 15 degrees celsius.
      - It will be Sunny all day on Thursday in Los Angeles, with temperatures of around 15 degrees celsius.
      - It will be Cloudy all day on Friday in Pittsburgh, with temperatures of around 15 degrees celsius.
      - It will be Snowing all day on Sunday in Chicago, with temperatures of around 15 degrees celsius.
      - It will be Snowing all day on Saturday in Los Angeles, with temperatures of around 15 degrees celsius.
  it_will_be_raining_all_day_on_wednesday:
    role: agent
    says: It will be Raining all day on Wednesday in San Francisco, with temperatures of around 0 degrees celsius.
    size: 15
    examples:
      - It will be Raining all day on Wednesday in San Francisco, with temperatures of around 0 degrees celsius.
      - It will be Raining all day on Monday in San Francisco, with temperatures of around 0 degrees celsius.
      - It will be Raining all day on Sunday in San Francisco, with temperatures of around 0 degrees celsius.
      - It will be Snowing all day on Wednesday in Detroit, with temperatures of around 0 degrees celsius.
      - It will be Cloudy all day on Wednesday in New York City, with temperatures of around 0 degrees celsius.
      - It will be Sunny all day on Saturday in Chicago, with temperatures of around 0 degrees celsius.
      - It will be Sunny all day on Friday in Pittsburgh, with temperatures of around 0 degrees celsius.
      - It will be Partly Cloudy all day on Monday in Pittsburgh, with temperatures of around 0 degrees celsius.
      - It will be Snowing all day on Saturday in Los Angeles, with temperatures of around 0 degrees celsius.
  it_will_be_sunny_all_day_on_friday_2:
    role: agent
    says: It will be Sunny all day on Friday in Detroit, with temperatures of around 18 degrees celsius.
    size: 14
    examples:
      - It will be Sunny all day on Friday in Detroit, with temperatures of around 18 degrees celsius.
      - It will be Sunny all day on Saturday in Detroit, with temperatures of around 18 degrees celsius.
      - It will be Sunny all day on Friday in Los Angeles, with temperatures of around 18 degrees celsius.
      - It will be Snowing all day on Monday in Detroit, with temperatures of around 18 degrees celsius.
      - It will be Sunny all day on Monday in Chicago, with temperatures of around 18 degrees celsius.
      - It will be Sunny all day on Saturday in San Francisco, with temperatures of around 18 degrees celsius.
      - It will be Raining all day on Tuesday in Pittsburgh, with temperatures of around 18 degrees celsius.
      - It will be Raining all day on Tuesday in Chicago, with temperatures of around 18 degrees celsius.
      - It will be Snowing all day on Wednesday in Pittsburgh, with temperatures of around 18 degrees celsius.
      - It will be Cloudy all day on Wednesday in Los Angeles, with temperatures of around 18 degrees celsius.
      - It will be Snowing all day on Saturday in San Francisco, with temperatures of around 18 degrees celsius.
  it_will_be_sunny_all_day_on_sunday_3:
    role: agent
    says: It will be Sunny all day on Sunday in Detroit, with temperatures of around 10 degrees celsius.
    size: 13
    examples:
      - It will be Sunny all day on Sunday in Detroit, with temperatures of around 10 degrees celsius.
      - It will be Cloudy all day on Sunday in Detroit, with temperatures of around 10 degrees celsius.
      - It will be Sunny all day on Wednesday in Detroit, with temperatures of around 10 degrees celsius.
      - It will be Sunny all day on Saturday in Detroit, with temperatures of around 10 degrees celsius.
      - It will be Sunny all day on Monday in Chicago, with temperatures of around 10 degrees celsius.
      - It will be Snowing all day on Thursday in Detroit, with temperatures of around 10 degrees celsius.
      - It will be Snowing all day on Sunday in New York City, with temperatures of around 10 degrees celsius.
      - It will be Snowing all day on Friday in Chicago, with temperatures of around 10 degrees celsius.
  it_will_be_partly_cloudy_all_day:
    role: agent
    says: It will be Partly Cloudy all day on Thursday in New York City, with temperatures of around 7 degrees celsius.
    size: 13
    examples:
      - It will be Partly Cloudy all day on Thursday in New York City, with temperatures of around 7 degrees celsius.
      - It will be Partly Cloudy all day on Thursday in New York City, with temperatures of around 19 degrees celsius.
      - It will be Partly Cloudy all day on Thursday in New York City, with temperatures of around -2 degrees celsius.
      - It will be Partly Cloudy all day on Thursday in New York City, with temperatures of around 25 degrees celsius.
      - It will be Partly Cloudy all day on Thursday in New York City, with temperatures of around 27 degrees celsius.
      - It will be Cloudy all day on Thursday in New York City, with temperatures of around 30 degrees celsius.
      - It will be Cloudy all day on Thursday in New York City, with temperatures of around 17 degrees celsius.
      - It will be Snowing all day on Thursday in New York City, with temperatures of around 3 degrees celsius.
      - It will be Snowing all day on Thursday in New York City, with temperatures of around -4 degrees celsius.
  it_will_be_sunny_all_day_on_saturday:
    role: agent
    says: It will be Sunny all day on Saturday in New York City, with temperatures of around -1 degrees celsius.
    size: 13
    examples:
      - It will be Sunny all day on Saturday in New York City, with temperatures of around -1 degrees celsius.
      - It will be Sunny all day on Saturday in New York City, with temperatures of around -5 degrees celsius.
      - It will be Sunny all day on Saturday in New York City, with temperatures of around 19 degrees celsius.
      - It will be Sunny all day on Saturday in New York City, with temperatures of around 21 degrees celsius.
      - It will be Snowing all day on Saturday in New York City, with temperatures of around 6 degrees celsius.
      - It will be Snowing all day on Saturday in New York City, with temperatures of around 21 degrees celsius.
      - It will be Snowing all day on Saturday in New York City, with temperatures of around 18 degrees celsius.
      - It will be Sunny all day on Friday in New York City, with temperatures of around -4 degrees celsius.
      - It will be Sunny all day on Tuesday in New York City, with temperatures of around 21 degrees celsius.
  it_will_be_raining_all_day_on_tuesday:
    role: agent
    says: It will be Raining all day on Tuesday in New York City, with temperatures of around 9 degrees celsius.
    size: 13
    examples:
      - It will be Raining all day on Tuesday in New York City, with temperatures of around 9 degrees celsius.
      - It will be Snowing all day on Tuesday in New York City, with temperatures of around 9 degrees celsius.
      - It will be Raining all day on Tuesday in Detroit, with temperatures of around 9 degrees celsius.
      - It will be Sunny all day on Monday in New York City, with temperatures of around 9 degrees celsius.
      - It will be Snowing all day on Monday in New York City, with temperatures of around 9 degrees celsius.
      - It will be Raining all day on Monday in Chicago, with temperatures of around 9 degrees celsius.
      - It will be Snowing all day on Tuesday in Chicago, with temperatures of around 9 degrees celsius.
      - It will be Raining all day on Thursday in Pittsburgh, with temperatures of around 9 degrees celsius.
  it_will_be_cloudy_all_day_on_sunday:
    role: agent
    says: It will be Cloudy all day on Sunday in Chicago, with temperatures of around 14 degrees celsius.
    size: 13
    examples:
      - It will be Cloudy all day on Sunday in Chicago, with temperatures of around 14 degrees celsius.
      - It will be Cloudy all day on Sunday in Detroit, with temperatures of around 14 degrees celsius.
      - It will be Partly Cloudy all day on Sunday in San Francisco, with temperatures of around 14 degrees celsius.
      - It will be Sunny all day on Tuesday in Chicago, with temperatures of around 14 degrees celsius.
      - It will be Snowing all day on Saturday in Chicago, with temperatures of around 14 degrees celsius.
      - It will be Raining all day on Sunday in Los Angeles, with temperatures of around 14 degrees celsius.
      - It will be Cloudy all day on Wednesday in San Francisco, with temperatures of around 14 degrees celsius.
      - It will be Sunny all day on Monday in Detroit, with temperatures of around 14 degrees celsius.
      - It will be Sunny all day on Tuesday in Detroit, with temperatures of around 14 degrees celsius.
      - It will be Sunny all day on Friday in Pittsburgh, with temperatures of around 14 degrees celsius.
      - It will be Raining all day on Tuesday in Pittsburgh, with temperatures of around 14 degrees celsius.
      - It will be Raining all day on Saturday in Los Angeles, with temperatures of around 14 degrees celsius.
  it_will_be_cloudy_all_day_on_tuesday:
    role: agent
    says: It will be Cloudy all day on Tuesday in Chicago, with temperatures of around 19 degrees celsius.
    size: 13
    examples:
      - It will be Cloudy all day on Tuesday in Chicago, with temperatures of around 19 degrees celsius.
      - It will be Snowing all day on Tuesday in Chicago, with temperatures of around 19 degrees celsius.
      - It will be Cloudy all day on Tuesday in San Francisco, with temperatures of around 19 degrees celsius.
      - It will be Partly Cloudy all day on Sunday in Chicago, with temperatures of around 19 degrees celsius.
      - It will be Partly Cloudy all day on Wednesday in Chicago, with temperatures of around 19 degrees celsius.
      - It will be Sunny all day on Thursday in Chicago, with temperatures of around 19 degrees celsius.
      - It will be Partly Cloudy all day on Monday in Detroit, with temperatures of around 19 degrees celsius.
      - It will be Sunny all day on Friday in Detroit, with temperatures of around 19 degrees celsius.
      - It will be Snowing all day on Sunday in Detroit, with temperatures of around 19 degrees celsius.
  it_will_be_sunny_all_day_on_monday:
    role: agent
    says: It will be Sunny all day on Monday in Pittsburgh, with temperatures of around 20 degrees celsius.
    size: 13
    examples:
      - It will be Sunny all day on Monday in Pittsburgh, with temperatures of around 20 degrees celsius.
      - It will be Sunny all day on Saturday in Pittsburgh, with temperatures of around 20 degrees celsius.
      - It will be Raining all day on Monday in Detroit, with temperatures of around 20 degrees celsius.
      - It will be Partly Cloudy all day on Monday in Detroit, with temperatures of around 20 degrees celsius.
      - It will be Sunny all day on Friday in Los Angeles, with temperatures of around 20 degrees celsius.
      - It will be Sunny all day on Saturday in Los Angeles, with temperatures of around 20 degrees celsius.
      - It will be Sunny all day on Sunday in San Francisco, with temperatures of around 20 degrees celsius.
      - It will be Sunny all day on Friday in San Francisco, with temperatures of around 20 degrees celsius.
      - It will be Raining all day on Tuesday in Detroit, with temperatures of around 20 degrees celsius.
      - It will be Raining all day on Saturday in Detroit, with temperatures of around 20 degrees celsius.
      - It will be Raining all day on Wednesday in Los Angeles, with temperatures of around 20 degrees celsius.
  it_will_be_sunny_all_day_on_sunday_4:
    role: agent
    says: It will be Sunny all day on Sunday in Pittsburgh, with temperatures of around 17 degrees celsius.
    size: 12
    examples:
      - It will be Sunny all day on Sunday in Pittsburgh, with temperatures of around 17 degrees celsius.
      - It will be Sunny all day on Monday in Pittsburgh, with temperatures of around 17 degrees celsius.
      - It will be Partly Cloudy all day on Sunday in Chicago, with temperatures of around 17 degrees celsius.
      - It will be Cloudy all day on Sunday in Los Angeles, with temperatures of around 17 degrees celsius.
      - It will be Snowing all day on Thursday in Pittsburgh, with temperatures of around 17 degrees celsius.
      - It will be Partly Cloudy all day on Sunday in Los Angeles, with temperatures of around 17 degrees celsius.
      - It will be Sunny all day on Friday in San Francisco, with temperatures of around 17 degrees celsius.
      - It will be Cloudy all day on Tuesday in San Francisco, with temperatures of around 17 degrees celsius.
      - It will be Raining all day on Saturday in San Francisco, with temperatures of around 17 degrees celsius.
  it_will_be_sunny_all_day_on_thursday:
    role: agent
    says: It will be Sunny all day on Thursday in Los Angeles, with temperatures of around 28 degrees celsius.
    size: 12
    examples:
      - It will be Sunny all day on Thursday in Los Angeles, with temperatures of around 28 degrees celsius.
      - It will be Snowing all day on Sunday in Los Angeles, with temperatures of around 28 degrees celsius.
      - It will be Partly Cloudy all day on Sunday in Los Angeles, with temperatures of around 28 degrees celsius.
      - It will be Sunny all day on Sunday in Detroit, with temperatures of around 28 degrees celsius.
      - It will be Raining all day on Tuesday in Detroit, with temperatures of around 28 degrees celsius.
  it_will_be_sunny_all_day_on_friday_3:
    role: agent
    says: It will be Sunny all day on Friday in Detroit, with temperatures of around 16 degrees celsius.
    size: 12
    examples:
      - It will be Sunny all day on Friday in Detroit, with temperatures of around 16 degrees celsius.
      - It will be Partly Cloudy all day on Friday in Detroit, with temperatures of around 16 degrees celsius.
      - It will be Sunny all day on Friday in Chicago, with temperatures of around 16 degrees celsius.
      - It will be Sunny all day on Friday in Pittsburgh, with temperatures of around 16 degrees celsius.
      - It will be Sunny all day on Saturday in Detroit, with temperatures of around 16 degrees celsius.
      - It will be Snowing all day on Friday in Pittsburgh, with temperatures of around 16 degrees celsius.
      - It will be Cloudy all day on Friday in New York City, with temperatures of around 16 degrees celsius.
      - It will be Partly Cloudy all day on Tuesday in Pittsburgh, with temperatures of around 16 degrees celsius.
  it_will_be_sunny_all_day_on_tuesday_2:
    role: agent
    says: It will be Sunny all day on Tuesday in Los Angeles, with temperatures of around 12 degrees celsius.
    size: 12
    examples:
      - It will be Sunny all day on Tuesday in Los Angeles, with temperatures of around 12 degrees celsius.
      - It will be Sunny all day on Saturday in Los Angeles, with temperatures of around 12 degrees celsius.
      - It will be Sunny all day on Wednesday in Los Angeles, with temperatures of around 12 degrees celsius.
      - It will be Raining all day on Monday in Los Angeles, with temperatures of around 12 degrees celsius.
      - It will be Partly Cloudy all day on Monday in Los Angeles, with temperatures of around 12 degrees celsius.
      - It will be Sunny all day on Friday in Detroit, with temperatures of around 12 degrees celsius.
      - It will be Sunny all day on Thursday in Detroit, with temperatures of around 12 degrees celsius.
      - It will be Sunny all day on Thursday in Pittsburgh, with temperatures of around 12 degrees celsius.
      - It will be Raining all day on Sunday in Detroit, with temperatures of around 12 degrees celsius.
      - It will be Partly Cloudy all day on Saturday in Pittsburgh, with temperatures of around 12 degrees celsius.
      - It will be Snowing all day on Saturday in San Francisco, with temperatures of around 12 degrees celsius.
  it_will_be_cloudy_all_day_on_friday:
    role: agent
    says: It will be Cloudy all day on Friday in Los Angeles, with temperatures of around 27 degrees celsius.
    size: 11
    examples:
      - It will be Cloudy all day on Friday in Los Angeles, with temperatures of around 27 degrees celsius.
      - It will be Partly Cloudy all day on Friday in Los Angeles, with temperatures of around 27 degrees celsius.
      - It will be Cloudy all day on Sunday in Los Angeles, with temperatures of around 27 degrees celsius.
      - It will be Cloudy all day on Monday in Detroit, with temperatures of around 27 degrees celsius.
      - It will be Cloudy all day on Thursday in Pittsburgh, with temperatures of around 27 degrees celsius.
      - It will be Cloudy all day on Tuesday in New York City, with temperatures of around 27 degrees celsius.
      - It will be Partly Cloudy all day on Wednesday in Chicago, with temperatures of around 27 degrees celsius.
      - It will be Partly Cloudy all day on Thursday in Chicago, with temperatures of around 27 degrees celsius.
      - It will be Sunny all day on Tuesday in Detroit, with temperatures of around 27 degrees celsius.
  it_will_be_cloudy_all_day_on_saturday_2:
    role: agent
    says: It will be Cloudy all day on Saturday in Detroit, with temperatures of around 24 degrees celsius.
    size: 11
    examples:
      - It will be Cloudy all day on Saturday in Detroit, with temperatures of around 24 degrees celsius.
      - It will be Cloudy all day on Thursday in Detroit, with temperatures of around 24 degrees celsius.
      - It will be Partly Cloudy all day on Saturday in Pittsburgh, with temperatures of around 24 degrees celsius.
      - It will be Partly Cloudy all day on Saturday in San Francisco, with temperatures of around 24 degrees celsius.
      - It will be Sunny all day on Monday in Detroit, with temperatures of around 24 degrees celsius.
      - It will be Raining all day on Saturday in Chicago, with temperatures of around 24 degrees celsius.
      - It will be Cloudy all day on Tuesday in Pittsburgh, with temperatures of around 24 degrees celsius.
      - It will be Partly Cloudy all day on Monday in Chicago, with temperatures of around 24 degrees celsius.
      - It will be Partly Cloudy all day on Friday in Pittsburgh, with temperatures of around 24 degrees celsius.
      - It will be Snowing all day on Friday in Pittsburgh, with temperatures of around 24 degrees celsius.
  it_will_be_cloudy_all_day_on_wednesday:
    role: agent
    says: It will be Cloudy all day on Wednesday in New York City, with temperatures of around 5 degrees celsius.
    size: 11
    examples:
      - It will be Cloudy all day on Wednesday in New York City, with temperatures of around 5 degrees celsius.
      - It will be Partly Cloudy all day on Wednesday in New York City, with temperatures of around 5 degrees celsius.
      - It will be Raining all day on Wednesday in New York City, with temperatures of around -5 degrees celsius.
      - It will be Cloudy all day on Friday in New York City, with temperatures of around 5 degrees celsius.
      - It will be Partly Cloudy all day on Tuesday in New York City, with temperatures of around -5 degrees celsius.
      - It will be Partly Cloudy all day on Sunday in New York City, with temperatures of around 5 degrees celsius.
      - It will be Cloudy all day on Wednesday in New York City, with temperatures of around 28 degrees celsius.
      - It will be partly cloudy all day on Wednesday in San Francisco, with temperatures of around 4 degrees celsius. It will be sunny all day on Wednesday in New York City, with temperatures of around 9 degrees celsius.
  it_will_be_cloudy_all_day_on_monday:
    role: agent
    says: It will be Cloudy all day on Monday in Detroit, with temperatures of around 26 degrees celsius.
    size: 11
    examples:
      - It will be Cloudy all day on Monday in Detroit, with temperatures of around 26 degrees celsius.
      - It will be Cloudy all day on Monday in Pittsburgh, with temperatures of around 26 degrees celsius.
      - It will be Sunny all day on Monday in Pittsburgh, with temperatures of around 26 degrees celsius.
      - It will be Cloudy all day on Friday in Chicago, with temperatures of around 26 degrees celsius.
      - It will be Sunny all day on Monday in Chicago, with temperatures of around 6 degrees celsius. It will be Cloudy all day on Monday in Pittsburgh, with temperatures of around 26 degrees celsius.
      - It will be Sunny all day on Monday in San Francisco, with temperatures of around 26 degrees celsius.
      - It will be Cloudy all day on Saturday in Los Angeles, with temperatures of around 26 degrees celsius.
      - It will be Sunny all day on Saturday in Los Angeles, with temperatures of around 26 degrees celsius.
      - It will be Snowing all day on Thursday in Chicago, with temperatures of around 26 degrees celsius.
      - It will be Raining all day on Sunday in Los Angeles, with temperatures of around 26 degrees celsius.
  it_will_be_sunny_all_day_on_monday_2:
    role: agent
    says: It will be Sunny all day on Monday in Pittsburgh, with temperatures of around -3 degrees celsius.
    size: 11
    examples:
      - It will be Sunny all day on Monday in Pittsburgh, with temperatures of around -3 degrees celsius.
      - It will be Sunny all day on Thursday in Pittsburgh, with temperatures of around -3 degrees celsius.
      - It will be Cloudy all day on Sunday in Pittsburgh, with temperatures of around -3 degrees celsius.
      - It will be Raining all day on Wednesday in Pittsburgh, with temperatures of around 3 degrees celsius.
      - It will be Partly Cloudy all day on Sunday in Pittsburgh, with temperatures of around -3 degrees celsius.
  it_will_be_cloudy_all_day_on_thursday:
    role: agent
    says: It will be Cloudy all day on Thursday in Chicago, with temperatures of around 8 degrees celsius.
    size: 11
    examples:
      - It will be Cloudy all day on Thursday in Chicago, with temperatures of around 8 degrees celsius.
      - It will be Cloudy all day on Saturday in Chicago, with temperatures of around 8 degrees celsius.
      - It will be Raining all day on Friday in Chicago, with temperatures of around 8 degrees celsius.
      - It will be Partly Cloudy all day on Wednesday in Detroit, with temperatures of around 8 degrees celsius.
      - It will be Partly Cloudy all day on Friday in Pittsburgh, with temperatures of around 8 degrees celsius.
      - It will be Partly Cloudy all day on Sunday in Los Angeles, with temperatures of around 8 degrees celsius.
      - It will be Partly Cloudy all day on Friday in New York City, with temperatures of around 8 degrees celsius.
      - It will be Sunny all day on Friday in Los Angeles, with temperatures of around 8 degrees celsius.
  it_will_be_sunny_all_day_on_tuesday_3:
    role: agent
    says: It will be Sunny all day on Tuesday in New York City, with temperatures of around 30 degrees celsius.
    size: 11
    examples:
      - It will be Sunny all day on Tuesday in New York City, with temperatures of around 30 degrees celsius.
      - It will be Raining all day on Tuesday in New York City, with temperatures of around 30 degrees celsius.
      - It will be Sunny all day on Monday in New York City, with temperatures of around 30 degrees celsius.
      - It will be Sunny all day on Saturday in New York City, with temperatures of around 30 degrees celsius.
      - It will be Sunny all day on Tuesday in Detroit, with temperatures of around 30 degrees celsius.
      - It will be Sunny all day on Thursday in Los Angeles, with temperatures of around 30 degrees celsius.
  unfortunately_there_are_no_forecasts_that_match:
    role: agent
    says: Unfortunately there are no forecasts that match your search. Would you like to change any of your criteria?
    size: 10
    examples:
      - Unfortunately there are no forecasts that match your search. Would you like to change any of your criteria?
  it_will_be_snowing_all_day_on_sunday:
    role: agent
    says: It will be Snowing all day on Sunday in San Francisco, with temperatures of around 30 degrees celsius.
    size: 10
    examples:
      - It will be Snowing all day on Sunday in San Francisco, with temperatures of around 30 degrees celsius.
      - It will be Sunny all day on Sunday in San Francisco, with temperatures of around 30 degrees celsius.
      - It will be Snowing all day on Tuesday in San Francisco, with temperatures of around 30 degrees celsius.
      - It will be Raining all day on Wednesday in San Francisco, with temperatures of around 30 degrees celsius.
      - It will be Partly Cloudy all day on Tuesday in San Francisco, with temperatures of around 30 degrees celsius.
      - It will be Partly Cloudy all day on Sunday in Chicago, with temperatures of around 30 degrees celsius.
  it_will_be_snowing_all_day_on_tuesday:
    role: agent
    says: It will be Snowing all day on Tuesday in Los Angeles, with temperatures of around 17 degrees celsius.
    size: 10
    examples:
      - It will be Snowing all day on Tuesday in Los Angeles, with temperatures of around 17 degrees celsius.
      - It will be Snowing all day on Saturday in Los Angeles, with temperatures of around 17 degrees celsius.
      - It will be Snowing all day on Tuesday in Los Angeles, with temperatures of around 3 degrees celsius.
      - It will be Raining all day on Tuesday in Los Angeles, with temperatures of around -1 degrees celsius.
      - It will be Raining all day on Tuesday in Los Angeles, with temperatures of around 13 degrees celsius.
      - It will be Raining all day on Tuesday in Los Angeles, with temperatures of around 29 degrees celsius.
      - It will be Snowing all day on Thursday in Los Angeles, with temperatures of around -3 degrees celsius.
  it_will_be_cloudy_all_day_on_thursday_2:
    role: agent
    says: It will be Cloudy all day on Thursday in Pittsburgh, with temperatures of around 5 degrees celsius.
    size: 10
    examples:
      - It will be Cloudy all day on Thursday in Pittsburgh, with temperatures of around 5 degrees celsius.
      - It will be Partly Cloudy all day on Thursday in Pittsburgh, with temperatures of around 5 degrees celsius.
      - It will be Cloudy all day on Thursday in Detroit, with temperatures of around 5 degrees celsius.
      - It will be Cloudy all day on Monday in Pittsburgh, with temperatures of around -5 degrees celsius.
      - It will be Cloudy all day on Thursday in Los Angeles, with temperatures of around 5 degrees celsius.
      - It will be Cloudy all day on Monday in Chicago, with temperatures of around 5 degrees celsius.
      - It will be Raining all day on Thursday in Los Angeles, with temperatures of around -5 degrees celsius.
      - It will be Cloudy all day on Monday in San Francisco, with temperatures of around 5 degrees celsius.
  it_will_be_sunny_all_day_on_thursday_2:
    role: agent
    says: It will be Sunny all day on Thursday in San Francisco, with temperatures of around 1 degrees celsius.
    size: 10
    examples:
      - It will be Sunny all day on Thursday in San Francisco, with temperatures of around 1 degrees celsius.
      - It will be Sunny all day on Monday in San Francisco, with temperatures of around 1 degrees celsius.
      - It will be Sunny all day on Sunday in San Francisco, with temperatures of around 1 degrees celsius.
      - It will be Cloudy all day on Wednesday in San Francisco, with temperatures of around 1 degrees celsius.
      - It will be Partly Cloudy all day on Tuesday in San Francisco, with temperatures of around 1 degrees celsius.
  it_will_be_partly_cloudy_all_day_2:
    role: agent
    says: It will be Partly Cloudy all day on Thursday in San Francisco, with temperatures of around 11 degrees celsius.
    size: 10
    examples:
      - It will be Partly Cloudy all day on Thursday in San Francisco, with temperatures of around 11 degrees celsius.
      - It will be Partly Cloudy all day on Saturday in San Francisco, with temperatures of around 11 degrees celsius.
      - It will be Partly Cloudy all day on Thursday in Detroit, with temperatures of around 11 degrees celsius.
      - It will be Sunny all day on Sunday in San Francisco, with temperatures of around 11 degrees celsius.
      - It will be Raining all day on Saturday in San Francisco, with temperatures of around 11 degrees celsius.
      - It will be Partly Cloudy all day on Friday in Detroit, with temperatures of around 11 degrees celsius.
      - It will be Sunny all day on Thursday in Detroit, with temperatures of around 11 degrees celsius.
  it_will_be_sunny_all_day_on_sunday_5:
    role: agent
    says: It will be Sunny all day on Sunday in San Francisco, with temperatures of around 8 degrees celsius.
    size: 10
    examples:
      - It will be Sunny all day on Sunday in San Francisco, with temperatures of around 8 degrees celsius.
      - It will be Raining all day on Wednesday in San Francisco, with temperatures of around 8 degrees celsius.
      - It will be Sunny all day on Sunday in San Francisco, with temperatures of around 9 degrees celsius.
      - It will be Cloudy all day on Sunday in San Francisco, with temperatures of around 9 degrees celsius.
      - It will be Raining all day on Sunday in San Francisco, with temperatures of around 25 degrees celsius.
  it_will_be_cloudy_all_day_on_friday_2:
    role: agent
    says: It will be Cloudy all day on Friday in Los Angeles, with temperatures of around 11 degrees celsius.
    size: 10
    examples:
      - It will be Cloudy all day on Friday in Los Angeles, with temperatures of around 11 degrees celsius.
      - It will be Sunny all day on Friday in Los Angeles, with temperatures of around 11 degrees celsius.
      - It will be Partly Cloudy all day on Monday in Los Angeles, with temperatures of around 11 degrees celsius.
      - It will be Cloudy all day on Friday in Los Angeles, with temperatures of around 13 degrees celsius.
  it_will_be_sunny_all_day_on_wednesday:
    role: agent
    says: It will be Sunny all day on Wednesday in New York City, with temperatures of around -1 degrees celsius.
    size: 9
    examples:
      - It will be Sunny all day on Wednesday in New York City, with temperatures of around -1 degrees celsius.
      - It will be Raining all day on Wednesday in New York City, with temperatures of around -1 degrees celsius.
      - It will be Snowing all day on Wednesday in New York City, with temperatures of around 1 degrees celsius.
      - It will be Sunny all day on Wednesday in New York City, with temperatures of around 3 degrees celsius.
      - It will be Sunny all day on Wednesday in New York City, with temperatures of around 6 degrees celsius.
      - It will be Raining all day on Monday in New York City, with temperatures of around -1 degrees celsius.
      - It will be Cloudy all day on Sunday in New York City, with temperatures of around 1 degrees celsius.
  it_will_be_raining_all_day_on_tuesday_2:
    role: agent
    says: It will be Raining all day on Tuesday in New York City, with temperatures of around 19 degrees celsius.
    size: 9
    examples:
      - It will be Raining all day on Tuesday in New York City, with temperatures of around 19 degrees celsius.
      - It will be Raining all day on Sunday in New York City, with temperatures of around 19 degrees celsius.
      - It will be Raining all day on Tuesday in New York City, with temperatures of around 17 degrees celsius.
      - It will be Sunny all day on Tuesday in New York City, with temperatures of around -3 degrees celsius.
      - It will be Sunny all day on Tuesday in New York City, with temperatures of around 11 degrees celsius.
      - It will be Cloudy all day on Tuesday in New York City, with temperatures of around 6 degrees celsius.
      - It will be Partly Cloudy all day on Tuesday in New York City, with temperatures of around -3 degrees celsius.
      - It will be Raining all day on Sunday in New York City, with temperatures of around 6 degrees celsius.
  it_will_be_sunny_all_day_on_monday_3:
    role: agent
    says: It will be Sunny all day on Monday in Chicago, with temperatures of around 6 degrees celsius.
    size: 9
    examples:
      - It will be Sunny all day on Monday in Chicago, with temperatures of around 6 degrees celsius.
      - It will be Sunny all day on Monday in Chicago, with temperatures of around 23 degrees celsius.
      - It will be Cloudy all day on Monday in Chicago, with temperatures of around -4 degrees celsius.
      - It will be Raining all day on Monday in Chicago, with temperatures of around -4 degrees celsius.
  it_will_be_sunny_all_day_on_wednesday_2:
    role: agent
    says: It will be Sunny all day on Wednesday in Los Angeles, with temperatures of around 3 degrees celsius.
    size: 9
    examples:
      - It will be Sunny all day on Wednesday in Los Angeles, with temperatures of around 3 degrees celsius.
      - It will be Partly Cloudy all day on Wednesday in Los Angeles, with temperatures of around -3 degrees celsius.
      - It will be Sunny all day on Wednesday in Los Angeles, with temperatures of around 4 degrees celsius.
      - It will be Raining all day on Monday in Los Angeles, with temperatures of around 3 degrees celsius.
      - It will be Partly Cloudy all day on Wednesday in Los Angeles, with temperatures of around 14 degrees celsius.
  it_will_be_sunny_all_day_on_wednesday_3:
    role: agent
    says: It will be Sunny all day on Wednesday in Detroit, with temperatures of around 22 degrees celsius.
    size: 9
    examples:
      - It will be Sunny all day on Wednesday in Detroit, with temperatures of around 22 degrees celsius.
      - It will be Sunny all day on Wednesday in Pittsburgh, with temperatures of around 22 degrees celsius.
      - It will be Sunny all day on Wednesday in New York City, with temperatures of around 22 degrees celsius.
      - It will be Raining all day on Wednesday in Los Angeles, with temperatures of around 22 degrees celsius.
      - It will be Sunny all day on Friday in Chicago, with temperatures of around 22 degrees celsius.
      - It will be Sunny all day on Monday in Los Angeles, with temperatures of around 22 degrees celsius.
      - It will be Snowing all day on Tuesday in Pittsburgh, with temperatures of around 22 degrees celsius.
      - It will be Snowing all day on Friday in Los Angeles, with temperatures of around 22 degrees celsius.
  you_re_welcome_have_a_good_day_goodbye:
    role: agent
    says: You're welcome. Have a good day. Goodbye.
    size: 8
    examples:
      - You're welcome. Have a good day. Goodbye.
  yes_that_will_be_a_great_idea:
    role: agent
    says: Yes, that will be a great idea. Is there anything else I can help you with?
    size: 8
    examples:
      - Yes, that will be a great idea. Is there anything else I can help you with?
      - Is there anything else I can help you with?
  it_will_be_snowing_all_day_on_sunday_2:
    role: agent
    says: It will be Snowing all day on Sunday in Pittsburgh, with temperatures of around 6 degrees celsius.
    size: 8
    examples:
      - It will be Snowing all day on Sunday in Pittsburgh, with temperatures of around 6 degrees celsius.
      - It will be Sunny all day on Sunday in Pittsburgh, with temperatures of around 6 degrees celsius.
      - It will be Snowing all day on Tuesday in Pittsburgh, with temperatures of around 6 degrees celsius.
      - It will be Snowing all day on Saturday in Pittsburgh, with temperatures of around 6 degrees celsius.
      - It will be Snowing all day on Thursday in Pittsburgh, with temperatures of around 6 degrees celsius.
      - It will be Snowing all day on Saturday in Los Angeles, with temperatures of around 6 degrees celsius.
  it_will_be_snowing_all_day_on_friday:
    role: agent
    says: It will be Snowing all day on Friday in San Francisco, with temperatures of around 23 degrees celsius.
    size: 8
    examples:
      - It will be Snowing all day on Friday in San Francisco, with temperatures of around 23 degrees celsius.
      - It will be Snowing all day on Friday in Chicago, with temperatures of around 23 degrees celsius.
      - It will be Sunny all day on Tuesday in San Francisco, with temperatures of around 23 degrees celsius.
      - It will be Raining all day on Wednesday in San Francisco, with temperatures of around 23 degrees celsius.
      - It will be Snowing all day on Sunday in Chicago, with temperatures of around 23 degrees celsius.
      - It will be Snowing all day on Thursday in Pittsburgh, with temperatures of around 23 degrees celsius.
      - It will be Snowing all day on Tuesday in Los Angeles, with temperatures of around 23 degrees celsius.
      - It will be Raining all day on Saturday in Detroit, with temperatures of around 23 degrees celsius.
  it_will_be_sunny_all_day_on_sunday_6:
    role: agent
    says: It will be Sunny all day on Sunday in Chicago, with temperatures of around 5 degrees celsius.
    size: 8
    examples:
      - It will be Sunny all day on Sunday in Chicago, with temperatures of around 5 degrees celsius.
      - It will be Sunny all day on Saturday in Chicago, with temperatures of around 5 degrees celsius.
      - It will be Sunny all day on Wednesday in Chicago, with temperatures of around -5 degrees celsius.
      - It will be Raining all day on Friday in Chicago, with temperatures of around 5 degrees celsius.
  it_will_be_raining_all_day_on_monday:
    role: agent
    says: It will be Raining all day on Monday in San Francisco, with temperatures of around -4 degrees celsius.
    size: 8
    examples:
      - It will be Raining all day on Monday in San Francisco, with temperatures of around -4 degrees celsius.
      - It will be Sunny all day on Monday in San Francisco, with temperatures of around -4 degrees celsius.
      - It will be Snowing all day on Monday in San Francisco, with temperatures of around 4 degrees celsius.
      - It will be Raining all day on Sunday in San Francisco, with temperatures of around 4 degrees celsius.
      - It will be Raining all day on Thursday in San Francisco, with temperatures of around 4 degrees celsius.
      - It will be Snowing all day on Monday in San Francisco, with temperatures of around -2 degrees celsius.
      - It will be Snowing all day on Monday in San Francisco, with temperatures of around 11 degrees celsius.
  it_will_be_snowing_all_day_on_tuesday_2:
    role: agent
    says: It will be Snowing all day on Tuesday in Detroit, with temperatures of around 4 degrees celsius.
    size: 8
    examples:
      - It will be Snowing all day on Tuesday in Detroit, with temperatures of around 4 degrees celsius.
      - It will be Partly Cloudy all day on Tuesday in Detroit, with temperatures of around -4 degrees celsius.
      - It will be Snowing all day on Friday in Detroit, with temperatures of around -4 degrees celsius.
      - It will be Snowing all day on Saturday in Detroit, with temperatures of around -4 degrees celsius.
      - It will be Snowing all day on Friday in Pittsburgh, with temperatures of around -4 degrees celsius.
      - It will be Sunny all day on Wednesday in Detroit, with temperatures of around -4 degrees celsius.
      - It will be Sunny all day on Thursday in Detroit, with temperatures of around 4 degrees celsius.
      - It will be Partly Cloudy all day on Wednesday in Detroit, with temperatures of around 4 degrees celsius.
  it_will_be_sunny_all_day_on_sunday_7:
    role: agent
    says: It will be Sunny all day on Sunday in San Francisco, with temperatures of around 29 degrees celsius.
    size: 8
    examples:
      - It will be Sunny all day on Sunday in San Francisco, with temperatures of around 29 degrees celsius.
      - It will be Sunny all day on Wednesday in San Francisco, with temperatures of around 29 degrees celsius.
      - It will be Snowing all day on Friday in San Francisco, with temperatures of around 29 degrees celsius.
      - It will be Cloudy all day on Sunday in Chicago, with temperatures of around 29 degrees celsius.
      - It will be Cloudy all day on Sunday in Los Angeles, with temperatures of around 29 degrees celsius.
      - It will be Sunny all day on Monday in Detroit, with temperatures of around 29 degrees celsius.
      - It will be Sunny all day on Monday in Pittsburgh, with temperatures of around 29 degrees celsius.
      - It will be Cloudy all day on Friday in Chicago, with temperatures of around 29 degrees celsius.
  it_will_be_snowing_all_day_on_wednesday:
    role: agent
    says: It will be Snowing all day on Wednesday in New York City, with temperatures of around 14 degrees celsius.
    size: 7
    examples:
      - It will be Snowing all day on Wednesday in New York City, with temperatures of around 14 degrees celsius.
      - It will be Snowing all day on Tuesday in New York City, with temperatures of around 14 degrees celsius.
      - It will be Snowing all day on Wednesday in New York City, with temperatures of around 23 degrees celsius.
      - It will be Snowing all day on Wednesday in New York City, with temperatures of around 29 degrees celsius.
      - It will be Snowing all day on Monday in New York City, with temperatures of around 15 degrees celsius.
      - It will be Snowing all day on Tuesday in New York City, with temperatures of around 20 degrees celsius.
      - It will be Snowing all day on Monday in New York City, with temperatures of around 7 degrees celsius.
  it_will_be_partly_cloudy_all_day_3:
    role: agent
    says: It will be Partly Cloudy all day on Friday in Los Angeles, with temperatures of around 9 degrees celsius.
    size: 7
    examples:
      - It will be Partly Cloudy all day on Friday in Los Angeles, with temperatures of around 9 degrees celsius.
      - It will be Cloudy all day on Tuesday in Los Angeles, with temperatures of around 9 degrees celsius.
      - It will be Cloudy all day on Thursday in Los Angeles, with temperatures of around 9 degrees celsius.
      - It will be Partly Cloudy all day on Saturday in Chicago, with temperatures of around 9 degrees celsius.
      - It will be Partly Cloudy all day on Wednesday in Pittsburgh, with temperatures of around 9 degrees celsius.
  it_will_be_partly_cloudy_all_day_4:
    role: agent
    says: It will be Partly Cloudy all day on Thursday in San Francisco, with temperatures of around 6 degrees celsius.
    size: 7
    examples:
      - It will be Partly Cloudy all day on Thursday in San Francisco, with temperatures of around 6 degrees celsius.
      - It will be Partly Cloudy all day on Wednesday in San Francisco, with temperatures of around 6 degrees celsius.
      - It will be Cloudy all day on Tuesday in San Francisco, with temperatures of around 6 degrees celsius.
      - It will be Partly Cloudy all day on Tuesday in Detroit, with temperatures of around 6 degrees celsius.
      - It will be Partly Cloudy all day on Friday in Pittsburgh, with temperatures of around 6 degrees celsius.
      - It will be Partly Cloudy all day on Wednesday in Chicago, with temperatures of around 6 degrees celsius.
  it_will_be_partly_cloudy_all_day_5:
    role: agent
    says: It will be Partly Cloudy all day on Tuesday in Los Angeles, with temperatures of around 20 degrees celsius.
    size: 7
    examples:
      - It will be Partly Cloudy all day on Tuesday in Los Angeles, with temperatures of around 20 degrees celsius.
      - It will be Partly Cloudy all day on Tuesday in Chicago, with temperatures of around 20 degrees celsius.
      - It will be Partly Cloudy all day on Tuesday in Los Angeles, with temperatures of around 21 degrees celsius.
      - It will be Partly Cloudy all day on Saturday in Los Angeles, with temperatures of around -4 degrees celsius.
      - It will be Partly Cloudy all day on Saturday in Los Angeles, with temperatures of around 16 degrees celsius.
  it_will_be_raining_all_day_on_monday_2:
    role: agent
    says: It will be Raining all day on Monday in Detroit, with temperatures of around 16 degrees celsius.
    size: 7
    examples:
      - It will be Raining all day on Monday in Detroit, with temperatures of around 16 degrees celsius.
      - It will be Partly Cloudy all day on Monday in Detroit, with temperatures of around 16 degrees celsius.
      - It will be Raining all day on Monday in Chicago, with temperatures of around 16 degrees celsius.
      - It will be Raining all day on Monday in Pittsburgh, with temperatures of around 16 degrees celsius.
      - It will be Raining all day on Monday in Los Angeles, with temperatures of around 16 degrees celsius.
  it_will_be_partly_cloudy_all_day_6:
    role: agent
    says: It will be Partly Cloudy all day on Wednesday in Detroit, with temperatures of around 26 degrees celsius.
    size: 7
    examples:
      - It will be Partly Cloudy all day on Wednesday in Detroit, with temperatures of around 26 degrees celsius.
      - It will be Raining all day on Wednesday in Detroit, with temperatures of around 26 degrees celsius.
      - It will be Partly Cloudy all day on Wednesday in Chicago, with temperatures of around 26 degrees celsius.
      - It will be Partly Cloudy all day on Wednesday in New York City, with temperatures of around 26 degrees celsius.
      - It will be Cloudy all day on Wednesday in New York City, with temperatures of around 26 degrees celsius.
      - It will be Cloudy all day on Friday in New York City, with temperatures of around 26 degrees celsius.
  it_will_be_sunny_all_day_on_tuesday_4:
    role: agent
    says: It will be Sunny all day on Tuesday in San Francisco, with temperatures of around -5 degrees celsius.
    size: 7
    examples:
      - It will be Sunny all day on Tuesday in San Francisco, with temperatures of around -5 degrees celsius.
      - It will be Sunny all day on Wednesday in San Francisco, with temperatures of around 5 degrees celsius.
      - It will be Sunny all day on Friday in San Francisco, with temperatures of around 5 degrees celsius.
      - It will be Raining all day on Saturday in San Francisco, with temperatures of around 5 degrees celsius.
      - It will be Raining all day on Thursday in San Francisco, with temperatures of around 5 degrees celsius.
      - It will be Snowing all day on Tuesday in Detroit, with temperatures of around -5 degrees celsius.
  it_will_be_sunny_all_day_on_monday_4:
    role: agent
    says: It will be Sunny all day on Monday in Pittsburgh, with temperatures of around -4 degrees celsius.
    size: 7
    examples:
      - It will be Sunny all day on Monday in Pittsburgh, with temperatures of around -4 degrees celsius.
      - It will be Sunny all day on Saturday in Pittsburgh, with temperatures of around -4 degrees celsius.
      - It will be Sunny all day on Wednesday in Pittsburgh, with temperatures of around -4 degrees celsius.
      - It will be Cloudy all day on Sunday in Pittsburgh, with temperatures of around -4 degrees celsius.
      - It will be Raining all day on Tuesday in Pittsburgh, with temperatures of around -4 degrees celsius.
      - It will be Raining all day on Wednesday in Pittsburgh, with temperatures of around 4 degrees celsius.
      - It will be Snowing all day on Sunday in Pittsburgh, with temperatures of around 4 degrees celsius.
  it_will_be_sunny_all_day_on_sunday_8:
    role: agent
    says: It will be Sunny all day on Sunday in Chicago, with temperatures of around 7 degrees celsius.
    size: 7
    examples:
      - It will be Sunny all day on Sunday in Chicago, with temperatures of around 7 degrees celsius.
      - It will be Sunny all day on Sunday in Pittsburgh, with temperatures of around 7 degrees celsius.
      - It will be Sunny all day on Friday in San Francisco, with temperatures of around 7 degrees celsius.
      - It will be Sunny all day on Thursday in San Francisco, with temperatures of around 7 degrees celsius.
      - It will be Cloudy all day on Monday in Detroit, with temperatures of around 7 degrees celsius.
      - It will be Snowing all day on Friday in Detroit, with temperatures of around 7 degrees celsius.
      - It will be Snowing all day on Saturday in Los Angeles, with temperatures of around 7 degrees celsius.
  it_will_be_snowing_all_day_on_sunday_3:
    role: agent
    says: It will be Snowing all day on Sunday in New York City, with temperatures of around 24 degrees celsius.
    size: 6
    examples:
      - It will be Snowing all day on Sunday in New York City, with temperatures of around 24 degrees celsius.
      - It will be Raining all day on Friday in New York City, with temperatures of around 24 degrees celsius.
      - It will be Cloudy all day on Thursday in New York City, with temperatures of around 24 degrees celsius.
      - It will be Partly Cloudy all day on Tuesday in New York City, with temperatures of around 24 degrees celsius.
      - It will be Sunny all day on Sunday in Los Angeles, with temperatures of around 24 degrees celsius.
  it_will_be_snowing_all_day_on_saturday:
    role: agent
    says: It will be Snowing all day on Saturday in Los Angeles, with temperatures of around 2 degrees celsius.
    size: 6
    examples:
      - It will be Snowing all day on Saturday in Los Angeles, with temperatures of around 2 degrees celsius.
      - It will be Raining all day on Saturday in Los Angeles, with temperatures of around 2 degrees celsius.
      - It will be Snowing all day on Friday in Los Angeles, with temperatures of around -2 degrees celsius.
      - It will be Sunny all day on Sunday in Los Angeles, with temperatures of around -2 degrees celsius.
      - It will be Cloudy all day on Wednesday in Los Angeles, with temperatures of around 2 degrees celsius.
      - It will be Partly Cloudy all day on Tuesday in Los Angeles, with temperatures of around -2 degrees celsius.
  it_will_be_raining_all_day_on_sunday_2:
    role: agent
    says: It will be Raining all day on Sunday in Chicago, with temperatures of around 2 degrees celsius.
    size: 6
    examples:
      - It will be Raining all day on Sunday in Chicago, with temperatures of around 2 degrees celsius.
      - It will be Snowing all day on Sunday in Chicago, with temperatures of around -2 degrees celsius.
      - It will be Raining all day on Monday in Chicago, with temperatures of around 2 degrees celsius.
      - It will be Raining all day on Saturday in Chicago, with temperatures of around 2 degrees celsius.
      - It will be Cloudy all day on Friday in Chicago, with temperatures of around 2 degrees celsius.
  it_will_be_sunny_all_day_on_thursday_3:
    role: agent
    says: It will be Sunny all day on Thursday in Pittsburgh, with temperatures of around -2 degrees celsius.
    size: 6
    examples:
      - It will be Sunny all day on Thursday in Pittsburgh, with temperatures of around -2 degrees celsius.
      - It will be Partly Cloudy all day on Thursday in Pittsburgh, with temperatures of around 2 degrees celsius.
      - It will be Partly Cloudy all day on Monday in Pittsburgh, with temperatures of around 2 degrees celsius.
      - It will be Sunny all day on Monday in Detroit, with temperatures of around -2 degrees celsius.
      - It will be Sunny all day on Tuesday in Detroit, with temperatures of around -2 degrees celsius.
  it_will_be_partly_cloudy_all_day_7:
    role: agent
    says: It will be Partly Cloudy all day on Friday in San Francisco, with temperatures of around 22 degrees celsius.
    size: 6
    examples:
      - It will be Partly Cloudy all day on Friday in San Francisco, with temperatures of around 22 degrees celsius.
      - It will be Sunny all day on Friday in San Francisco, with temperatures of around 22 degrees celsius.
      - It will be Partly Cloudy all day on Sunday in San Francisco, with temperatures of around 22 degrees celsius.
      - It will be Raining all day on Saturday in San Francisco, with temperatures of around 22 degrees celsius.
      - It will be Partly Cloudy all day on Monday in Detroit, with temperatures of around 22 degrees celsius.
      - It will be Raining all day on Thursday in San Francisco, with temperatures of around 22 degrees celsius.
  it_will_be_partly_cloudy_all_day_8:
    role: agent
    says: It will be Partly Cloudy all day on Tuesday in Pittsburgh, with temperatures of around 10 degrees celsius.
    size: 5
    examples:
      - It will be Partly Cloudy all day on Tuesday in Pittsburgh, with temperatures of around 10 degrees celsius.
      - It will be Cloudy all day on Monday in Pittsburgh, with temperatures of around 10 degrees celsius.
      - It will be Cloudy all day on Tuesday in Los Angeles, with temperatures of around 10 degrees celsius.
  it_will_be_sunny_all_day_on_tuesday_5:
    role: agent
    says: It will be Sunny all day on Tuesday in Los Angeles, with temperatures of around 19 degrees celsius.
    size: 5
    examples:
      - It will be Sunny all day on Tuesday in Los Angeles, with temperatures of around 19 degrees celsius.
      - It will be Raining all day on Monday in Los Angeles, with temperatures of around 19 degrees celsius.
      - It will be Raining all day on Saturday in Los Angeles, with temperatures of around 19 degrees celsius.
      - It will be Partly Cloudy all day on Saturday in Los Angeles, with temperatures of around 19 degrees celsius.
  wait:
    role: agent
    says: ''
    motion: wait
topics:
  opening:
    actions:
      - hello_how_can_i_help
      - for_what_day_would_you_like_the_weather
      - for_what_location_would_you_like_the_weather
      - it_will_be_sunny_all_day_on_tuesday_3
      - it_will_be_cloudy_all_day_on_thursday_2
      - it_will_be_snowing_all_day_on_tuesday
      - it_will_be_cloudy_all_day_on_wednesday
      - it_will_be_sunny_all_day_on_wednesday_2
      - hello
      - i_want_to_know_the_weather_in_detroit
      - hi
      - what_will_the_weather_be_there_on_thursday
    triggers:
      - hello
      - hello_how_can_i_help
      - for_what_day_would_you_like_the_weather
      - for_what_location_would_you_like_the_weather
      - it_will_be_cloudy_all_day_on_wednesday
      - it_will_be_sunny_all_day_on_tuesday_3
      - it_will_be_snowing_all_day_on_tuesday
      - it_will_be_cloudy_all_day_on_thursday_2
      - it_will_be_sunny_all_day_on_wednesday_2
  able:
    actions:
      - it_will_be_snowing_all_day_on_saturday
      - it_will_be_sunny_all_day_on_tuesday_4
      - it_will_be_sunny_all_day_on_tuesday_5
      - could_you_compare_the_weather_in_chicago
      - how_does_tomorrow_s_weather_compare_to_san
    triggers:
      - it_will_be_sunny_all_day_on_tuesday_4
      - it_will_be_snowing_all_day_on_saturday
      - it_will_be_sunny_all_day_on_tuesday_5
  anything:
    actions:
      - it_will_be_raining_all_day_on_monday_2
      - alright_when_will_it_rain
      - it_will_be_partly_cloudy_all_day_7
    triggers:
      - it_will_be_raining_all_day_on_monday_2
      - it_will_be_partly_cloudy_all_day_7
  opening_3:
    actions:
      - it_will_be_raining_all_day_on_tuesday_2
    triggers:
      - it_will_be_raining_all_day_on_tuesday_2
  opening_2:
    actions:
      - it_will_be_partly_cloudy_all_day
      - it_will_be_sunny_all_day_on_sunday_3
      - it_will_be_partly_cloudy_all_day_2
      - you_re_welcome_have_a_good_day_goodbye
      - it_will_be_partly_cloudy_all_day_8
    triggers:
      - it_will_be_sunny_all_day_on_sunday_3
      - it_will_be_partly_cloudy_all_day
      - it_will_be_partly_cloudy_all_day_2
      - you_re_welcome_have_a_good_day_goodbye
      - it_will_be_partly_cloudy_all_day_8
rules:
  - rule: IF customer when_will_it_be_nice_again THEN say it_will_be_sunny_all_day_on_sunday
    support: 33
    probability: 0.8462
    source: compiled
    evidence:
      - star-51#2
      - star-52#2
      - star-52#4
  - rule: IF customer when_will_it_be_nice_again, after it_will_be_sunny_all_day_on_sunday THEN say it_will_be_sunny_all_day_on_monday_3
    support: 39
    probability: 0.8694
    source: compiled
    evidence:
      - star-51#2
      - star-2894#1
  - rule: IF customer when_will_it_be_nice_again, after it_will_be_cloudy_all_day_on_tuesday THEN say it_will_be_cloudy_all_day_on_sunday
    support: 35
    probability: 0.8245
    source: compiled
    evidence:
      - star-276#2
      - star-497#1
      - star-523#1
  - rule: IF customer when_will_it_be_nice_again, after it_will_be_sunny_all_day_on_wednesday THEN say it_will_be_sunny_all_day_on_sunday_4
    support: 33
    probability: 0.7163
    alternatives:
      is_there_anything_else_that_i_can: 0.1309
    source: compiled
    evidence:
      - star-303#1
  - rule: IF customer when_will_it_be_nice_again, after it_will_be_partly_cloudy_all_day_6 THEN say it_will_be_cloudy_all_day_on_tuesday
    support: 34
    probability: 0.7436
    alternatives:
      is_there_anything_else_that_i_can: 0.1826
    source: compiled
    evidence:
      - star-323#1
  - rule: IF customer when_will_it_be_nice_again, after it_will_be_sunny_all_day_on_sunday_3 THEN say it_will_be_sunny_all_day_on_sunday_2
    support: 36
    probability: 0.7982
    alternatives:
      is_there_anything_else_that_i_can: 0.1054
    source: compiled
    evidence:
      - star-327#5
  - rule: IF customer when_will_it_be_nice_again, after it_will_be_snowing_all_day_on_tuesday_2 THEN say it_will_be_sunny_all_day_on_friday
    support: 34
    probability: 0.8516
    source: compiled
    evidence:
      - star-530#2
      - star-1479#1
  - rule: IF customer when_will_it_be_nice_again, after it_will_be_sunny_all_day_on_tuesday THEN say it_will_be_sunny_all_day_on_monday
    support: 36
    probability: 0.6236
    alternatives:
      it_will_be_sunny_all_day_on_tuesday_4: 0.1451
    source: compiled
    evidence:
      - star-627#1
  - rule: IF customer when_will_it_be_nice_again, after it_will_be_sunny_all_day_on_wednesday_2 THEN say it_will_be_cloudy_all_day_on_sunday
    support: 35
    probability: 0.6712
    source: compiled
    evidence:
      - star-1459#1
  - rule: IF customer when_will_it_be_nice_again, after it_will_be_raining_all_day_on_monday THEN say it_will_be_sunny_all_day_on_friday_2
    support: 34
    probability: 0.8044
    source: compiled
    evidence:
      - star-1999#1
  - rule: IF customer when_will_it_be_nice_again, after it_will_be_sunny_all_day_on_thursday THEN say it_will_be_snowing_all_day_on_friday
    support: 37
    probability: 0.8316
    source: compiled
    evidence:
      - star-2194#2
  - rule: IF customer when_will_it_be_nice_again, after it_will_be_raining_all_day_on_wednesday THEN say it_will_be_sunny_all_day_on_sunday_2
    support: 39
    probability: 0.8265
    source: compiled
    evidence:
      - star-2623#1
  - rule: IF customer when_will_it_be_nice_again, after it_will_be_sunny_all_day_on_monday THEN say it_will_be_sunny_all_day_on_friday_2
    support: 36
    probability: 0.7448
    alternatives:
      is_there_anything_else_that_i_can: 0.124
    source: compiled
    evidence:
      - star-2859#1
  - rule: IF customer when_will_it_be_nice_again, after it_will_be_cloudy_all_day_on_monday THEN say it_will_be_cloudy_all_day_on_saturday
    support: 36
    probability: 0.7971
    source: compiled
    evidence:
      - star-3288#1
      - star-3581#1
  - rule: IF customer when_will_it_be_nice_again, after it_will_be_raining_all_day_on_sunday THEN say it_will_be_sunny_all_day_on_sunday_7
    support: 38
    probability: 0.7723
    source: compiled
    evidence:
      - star-3412#1
  - rule: IF customer when_will_it_be_nice_again, after it_will_be_snowing_all_day_on_saturday THEN say it_will_be_sunny_all_day_on_friday
    support: 34
    probability: 0.7901
    alternatives:
      is_there_anything_else_that_i_can: 0.1117
    source: compiled
    evidence:
      - star-3822#4
  - rule: IF customer when_will_it_be_nice_again, after it_will_be_cloudy_all_day_on_friday THEN say it_will_be_cloudy_all_day_on_sunday
    support: 35
    probability: 0.7829
    alternatives:
      is_there_anything_else_that_i_can: 0.1229
    source: compiled
    evidence:
      - star-3932#2
  - rule: IF customer when_will_it_be_nice_again, after it_will_be_cloudy_all_day_on_saturday_2 THEN say it_will_be_sunny_all_day_on_sunday_4
    support: 38
    probability: 0.8898
    source: compiled
    evidence:
      - star-4539#1
  - rule: IF customer when_will_it_be_nice_again, after it_will_be_sunny_all_day_on_monday_2 THEN say it_will_be_sunny_all_day_on_monday_2
    support: 35
    probability: 0.6114
    alternatives:
      wait: 0.2819
    source: compiled
    evidence:
      - star-4660#1
  - rule: IF customer when_will_it_be_nice_again, after it_will_be_sunny_all_day_on_friday_2 THEN say it_will_be_sunny_all_day_on_tuesday
    support: 36
    probability: 0.736
    alternatives:
      is_there_anything_else_that_i_can: 0.1224
    source: compiled
    evidence:
      - star-4688#1
  - rule: IF customer when_will_it_be_nice_again, after it_will_be_sunny_all_day_on_sunday_6 THEN say it_will_be_cloudy_all_day_on_tuesday
    support: 34
    probability: 0.6967
    alternatives:
      it_will_be_sunny_all_day_on_tuesday_4: 0.1265
    source: compiled
    evidence:
      - star-4697#1
  - rule: IF customer when_will_it_be_nice_again, after it_will_be_raining_all_day_on_tuesday THEN say it_will_be_cloudy_all_day_on_saturday_2
    support: 38
    probability: 0.8533
    source: compiled
    evidence:
      - star-4811#1
  - rule: IF customer hello THEN say hello_how_can_i_help
    support: 36
    probability: 0.9
    alternatives:
      for_what_day_would_you_like_the_weather: 0.1
    source: compiled
    evidence:
      - star-4#0
      - star-28#0
      - star-34#0
  - rule: IF customer can_you_tell_me_when_it_will THEN say it_will_be_sunny_all_day_on_tuesday_2
    support: 26
    probability: 0.8667
    source: compiled
    evidence:
      - star-25#1
      - star-261#2
      - star-274#2
  - rule: IF customer can_you_tell_me_when_it_will, after it_will_be_sunny_all_day_on_thursday THEN say it_will_be_sunny_all_day_on_sunday
    support: 30
    probability: 0.6783
    alternatives:
      you_re_welcome_have_a_good_day_goodbye: 0.1843
    source: compiled
    evidence:
      - star-25#1
  - rule: IF customer can_you_tell_me_when_it_will, after it_will_be_cloudy_all_day_on_saturday_2 THEN say it_will_be_sunny_all_day_on_sunday_2
    support: 31
    probability: 0.749
    alternatives:
      unfortunately_there_are_no_forecasts_that_match: 0.1477
    source: compiled
    evidence:
      - star-274#2
  - rule: IF customer can_you_tell_me_when_it_will, after it_will_be_sunny_all_day_on_tuesday THEN say it_will_be_cloudy_all_day_on_sunday
    support: 27
    probability: 0.5441
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.1495
      it_will_be_sunny_all_day_on_sunday_3: 0.1283
      it_will_be_sunny_all_day_on_tuesday_4: 0.1121
    source: compiled
    evidence:
      - star-1105#4
      - star-1930#2
      - star-2955#2
  - rule: IF customer can_you_tell_me_when_it_will, after it_will_be_sunny_all_day_on_monday THEN say it_will_be_sunny_all_day_on_friday_3
    support: 29
    probability: 0.6843
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.1425
    source: compiled
    evidence:
      - star-1387#1
  - rule: IF customer can_you_tell_me_when_it_will, after it_will_be_snowing_all_day_on_tuesday THEN say it_will_be_partly_cloudy_all_day_3
    support: 28
    probability: 0.7497
    alternatives:
      is_there_anything_else_that_i_can: 0.1161
    source: compiled
    evidence:
      - star-2131#1
  - rule: IF customer can_you_tell_me_when_it_will, after it_will_be_snowing_all_day_on_sunday THEN say it_will_be_cloudy_all_day_on_sunday
    support: 28
    probability: 0.851
    source: compiled
    evidence:
      - star-2524#3
      - star-3668#1
  - rule: IF customer can_you_tell_me_when_it_will, after it_will_be_cloudy_all_day_on_thursday_2 THEN say it_will_be_sunny_all_day_on_friday_2
    support: 28
    probability: 0.7079
    alternatives:
      it_will_be_partly_cloudy_all_day: 0.1268
    source: compiled
    evidence:
      - star-2524#5
  - rule: IF customer can_you_tell_me_when_it_will, after it_will_be_raining_all_day_on_tuesday THEN say it_will_be_sunny_all_day_on_wednesday
    support: 31
    probability: 0.756
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.1208
    source: compiled
    evidence:
      - star-2756#1
  - rule: IF customer can_you_tell_me_when_it_will, after it_will_be_snowing_all_day_on_friday THEN say it_will_be_sunny_all_day_on_sunday_4
    support: 27
    probability: 0.6542
    alternatives:
      it_will_be_partly_cloudy_all_day: 0.1432
    source: compiled
    evidence:
      - star-2794#1
  - rule: IF customer can_you_tell_me_when_it_will, after it_will_be_raining_all_day_on_monday THEN say it_will_be_sunny_all_day_on_thursday_2
    support: 27
    probability: 0.5358
    alternatives:
      unfortunately_there_are_no_forecasts_that_match: 0.1946
      i_am_sorry_i_don_t_quite_understand: 0.1575
    source: compiled
    evidence:
      - star-2948#1
  - rule: IF customer can_you_tell_me_when_it_will, after it_will_be_sunny_all_day_on_sunday_2 THEN say it_will_be_sunny_all_day_on_friday
    support: 29
    probability: 0.5989
    alternatives:
      it_will_be_partly_cloudy_all_day_7: 0.1776
    source: compiled
    evidence:
      - star-3333#3
      - star-3768#1
  - rule: IF customer can_you_tell_me_when_it_will, after it_will_be_cloudy_all_day_on_saturday THEN say it_will_be_sunny_all_day_on_sunday_5
    support: 29
    probability: 0.6527
    alternatives:
      it_will_be_sunny_all_day_on_sunday_3: 0.1815
    source: compiled
    evidence:
      - star-3677#1
      - star-4717#1
  - rule: IF customer can_you_tell_me_when_it_will, after it_will_be_sunny_all_day_on_tuesday_4 THEN say it_will_be_sunny_all_day_on_sunday_2
    support: 28
    probability: 0.8282
    source: compiled
    evidence:
      - star-3689#1
  - rule: IF customer can_you_tell_me_when_it_will, after it_will_be_sunny_all_day_on_sunday_3 THEN say it_will_be_cloudy_all_day_on_tuesday
    support: 29
    probability: 0.5054
    alternatives:
      it_will_be_partly_cloudy_all_day_7: 0.2013
      i_am_sorry_i_don_t_quite_understand: 0.1847
    source: compiled
    evidence:
      - star-3746#1
      - star-4626#1
  - rule: IF customer can_you_tell_me_when_it_will, after it_will_be_partly_cloudy_all_day_3 THEN say it_will_be_cloudy_all_day_on_saturday_2
    support: 29
    probability: 0.8721
    source: compiled
    evidence:
      - star-3766#1
  - rule: IF customer can_you_tell_me_when_it_will, after it_will_be_sunny_all_day_on_sunday_7 THEN say it_will_be_snowing_all_day_on_tuesday_2
    support: 28
    probability: 0.6887
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.1711
    source: compiled
    evidence:
      - star-3768#4
  - rule: IF customer can_you_tell_me_when_it_will, after it_will_be_sunny_all_day_on_monday_4 THEN say it_will_be_sunny_all_day_on_monday_4
    support: 28
    probability: 0.7979
    source: compiled
    evidence:
      - star-3881#1
  - rule: IF customer can_you_tell_me_when_it_will, after it_will_be_sunny_all_day_on_sunday_5 THEN say it_will_be_raining_all_day_on_monday
    support: 29
    probability: 0.8168
    source: compiled
    evidence:
      - star-4039#1
  - rule: IF customer when_will_it_be_sunny THEN say it_will_be_cloudy_all_day_on_friday_2
    support: 15
    probability: 0.6
    alternatives:
      it_will_be_sunny_all_day_on_tuesday_3: 0.2
      is_there_anything_else_that_i_can: 0.12
    source: compiled
    evidence:
      - star-258#4
      - star-281#2
      - star-325#3
  - rule: IF customer when_will_it_be_sunny, after it_will_be_snowing_all_day_on_sunday_2 THEN say it_will_be_sunny_all_day_on_monday_2
    support: 17
    probability: 0.6192
    alternatives:
      is_there_anything_else_that_i_can: 0.1919
    source: compiled
    evidence:
      - star-325#3
  - rule: IF customer when_will_it_be_sunny, after it_will_be_sunny_all_day_on_sunday_8 THEN say it_will_be_raining_all_day_on_sunday
    support: 15
    probability: 0.3726
    alternatives:
      it_will_be_cloudy_all_day_on_wednesday: 0.3073
      i_am_sorry_i_don_t_quite_understand: 0.1135
      is_there_anything_else_that_i_can: 0.1036
    source: compiled
    evidence:
      - star-520#3
  - rule: IF customer when_will_it_be_sunny, after it_will_be_sunny_all_day_on_tuesday_2 THEN say it_will_be_sunny_all_day_on_sunday_7
    support: 17
    probability: 0.492
    alternatives:
      is_there_anything_else_that_i_can: 0.3646
    source: compiled
    evidence:
      - star-529#2
  - rule: IF customer when_will_it_be_sunny, after it_will_be_cloudy_all_day_on_thursday THEN say it_will_be_sunny_all_day_on_friday_3
    support: 18
    probability: 0.4942
    alternatives:
      it_will_be_sunny_all_day_on_tuesday_4: 0.2247
      is_there_anything_else_that_i_can: 0.1691
    source: compiled
    evidence:
      - star-723#1
  - rule: IF customer when_will_it_be_sunny, after it_will_be_cloudy_all_day_on_friday_2 THEN say it_will_be_sunny_all_day_on_friday
    support: 18
    probability: 0.6139
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.109
    source: compiled
    evidence:
      - star-945#1
  - rule: IF customer when_will_it_be_sunny, after it_will_be_cloudy_all_day_on_sunday THEN say is_there_anything_else_that_i_can
    support: 9
    probability: 0.4035
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.299
      it_will_be_sunny_all_day_on_tuesday_4: 0.1985
    source: compiled
    evidence:
      - star-1459#2
  - rule: IF customer when_will_it_be_sunny, after it_will_be_sunny_all_day_on_wednesday_2 THEN say it_will_be_sunny_all_day_on_tuesday
    support: 17
    probability: 0.3795
    alternatives:
      it_will_be_sunny_all_day_on_tuesday_5: 0.28
      it_will_be_cloudy_all_day_on_wednesday: 0.1992
    source: compiled
    evidence:
      - star-1462#1
      - star-3607#1
  - rule: IF customer when_will_it_be_sunny, after it_will_be_cloudy_all_day_on_saturday_2 THEN say it_will_be_sunny_all_day_on_monday_4
    support: 20
    probability: 0.6092
    alternatives:
      unfortunately_there_are_no_forecasts_that_match: 0.1907
    source: compiled
    evidence:
      - star-1758#1
  - rule: IF customer when_will_it_be_sunny, after it_will_be_snowing_all_day_on_saturday THEN say it_will_be_sunny_all_day_on_sunday_7
    support: 16
    probability: 0.5108
    alternatives:
      is_there_anything_else_that_i_can: 0.1887
      i_am_sorry_i_don_t_quite_understand: 0.129
    source: compiled
    evidence:
      - star-1976#1
  - rule: IF customer when_will_it_be_sunny, after it_will_be_sunny_all_day_on_sunday_7 THEN say it_will_be_sunny_all_day_on_thursday_2
    support: 17
    probability: 0.474
    alternatives:
      it_will_be_cloudy_all_day_on_wednesday: 0.2576
    source: compiled
    evidence:
      - star-2219#2
  - rule: IF customer when_will_it_be_sunny, after it_will_be_snowing_all_day_on_friday THEN say it_will_be_sunny_all_day_on_thursday
    support: 16
    probability: 0.4486
    alternatives:
      is_there_anything_else_that_i_can: 0.2258
      it_will_be_partly_cloudy_all_day_2: 0.1661
    source: compiled
    evidence:
      - star-2869#1
      - star-3563#2
  - rule: IF customer when_will_it_be_sunny, after it_will_be_sunny_all_day_on_wednesday_3 THEN say it_will_be_sunny_all_day_on_wednesday_2
    support: 5
    probability: 0.3547
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.317
      is_there_anything_else_that_i_can: 0.1425
    source: compiled
    evidence:
      - star-3744#1
  - rule: IF customer thanks THEN say is_there_anything_else_that_i_can
    support: 16
    probability: 0.6667
    alternatives:
      thank_you_and_goodbye: 0.3333
    source: compiled
    evidence:
      - star-335#5
      - star-823#4
      - star-945#4
  - rule: IF customer thanks, after it_will_be_sunny_all_day_on_monday_2 THEN say thank_you_and_goodbye
    support: 10
    probability: 0.5201
    alternatives:
      is_there_anything_else_that_i_can: 0.4088
    source: compiled
    evidence:
      - star-945#4
  - rule: IF customer thanks, after is_there_anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 45
    probability: 0.8692
    source: compiled
    evidence:
      - star-1761#5
      - star-3679#2
  - rule: IF customer thanks, after it_will_be_partly_cloudy_all_day_3 THEN say thank_you_and_goodbye
    support: 8
    probability: 0.5202
    alternatives:
      is_there_anything_else_that_i_can: 0.3495
      it_will_be_sunny_all_day_on_sunday: 0.1304
    source: compiled
    evidence:
      - star-1791#1
  - rule: IF customer thanks, after it_will_be_partly_cloudy_all_day_5 THEN say thank_you_and_goodbye
    support: 11
    probability: 0.7418
    alternatives:
      is_there_anything_else_that_i_can: 0.195
    source: compiled
    evidence:
      - star-1999#4
  - rule: IF customer thanks, after it_will_be_snowing_all_day_on_tuesday_2 THEN say thank_you_and_goodbye
    support: 11
    probability: 0.5835
    alternatives:
      is_there_anything_else_that_i_can: 0.3703
    source: compiled
    evidence:
      - star-4645#4
  - rule: IF customer can_you_tell_me_what_the_weather_will THEN say it_will_be_raining_all_day_on_sunday
    support: 20
    probability: 0.7692
    source: compiled
    evidence:
      - star-30#4
      - star-51#0
      - star-281#0
  - rule: IF customer can_you_tell_me_what_the_weather_will, after is_there_anything_else_that_i_can THEN say it_will_be_cloudy_all_day_on_friday
    support: 67
    probability: 0.7909
    source: compiled
    evidence:
      - star-1758#3
      - star-2894#3
  - rule: IF customer can_you_tell_me_what_the_weather_will, after it_will_be_cloudy_all_day_on_saturday_2 THEN say it_will_be_sunny_all_day_on_sunday_2
    support: 25
    probability: 0.8388
    source: compiled
    evidence:
      - star-2524#1
  - rule: IF customer can_you_tell_me_what_the_weather_will, after it_will_be_sunny_all_day_on_monday_3 THEN say it_will_be_snowing_all_day_on_wednesday
    support: 23
    probability: 0.724
    alternatives:
      it_will_be_partly_cloudy_all_day: 0.1387
    source: compiled
    evidence:
      - star-2524#7
  - rule: IF customer can_you_tell_me_what_the_weather_will, after i_am_sorry_i_don_t_quite_understand THEN say it_will_be_snowing_all_day_on_sunday_3
    support: 36
    probability: 0.8558
    source: compiled
    evidence:
      - star-3746#2
      - star-4746#3
  - rule: IF customer what_will_the_weather_be_like_tomorrow THEN say it_will_be_cloudy_all_day_on_friday_2
    support: 13
    probability: 0.8125
    alternatives:
      for_what_location_would_you_like_the_weather: 0.1875
    source: compiled
    evidence:
      - star-285#4
      - star-303#0
      - star-325#2
  - rule: IF customer what_will_the_weather_be_like_tomorrow, after it_will_be_sunny_all_day_on_sunday_5 THEN say it_will_be_snowing_all_day_on_sunday_2
    support: 16
    probability: 0.7751
    source: compiled
    evidence:
      - star-325#2
  - rule: IF customer what_will_the_weather_be_like_tomorrow, after it_will_be_sunny_all_day_on_wednesday_2 THEN say it_will_be_raining_all_day_on_wednesday
    support: 15
    probability: 0.5788
    alternatives:
      it_will_be_sunny_all_day_on_tuesday_4: 0.1906
    source: compiled
    evidence:
      - star-507#3
  - rule: IF customer that_is_all_thanks THEN say thank_you_and_goodbye
    support: 20
    probability: 1.0
    source: compiled
    evidence:
      - star-4#3
      - star-55#5
      - star-252#5
  - rule: IF customer yes_what_will_the_weather THEN say it_will_be_sunny_all_day_on_wednesday
    support: 15
    probability: 0.7143
    alternatives:
      it_will_be_partly_cloudy_all_day: 0.1905
    source: compiled
    evidence:
      - star-28#4
      - star-303#4
      - star-307#9
  - rule: IF customer yes_what_will_the_weather, after is_there_anything_else_that_i_can THEN say it_will_be_cloudy_all_day_on_friday
    support: 59
    probability: 0.8484
    source: compiled
    evidence:
      - star-28#4
      - star-1951#3
      - star-2729#3
  - rule: IF customer yes_what_will_the_weather, after it_will_be_cloudy_all_day_on_tuesday THEN say it_will_be_sunny_all_day_on_friday_3
    support: 19
    probability: 0.7982
    source: compiled
    evidence:
      - star-307#9
  - rule: IF customer yes_what_will_the_weather, after for_what_location_would_you_like_the_weather THEN say it_will_be_snowing_all_day_on_sunday_3
    support: 26
    probability: 0.605
    alternatives:
      for_what_day_would_you_like_the_weather: 0.1924
      it_will_be_partly_cloudy_all_day: 0.1735
    source: compiled
    evidence:
      - star-327#2
      - star-2105#2
      - star-2569#1
  - rule: IF customer yes_what_will_the_weather, after it_will_be_partly_cloudy_all_day_5 THEN say it_will_be_sunny_all_day_on_sunday_3
    support: 4
    probability: 0.4403
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.4384
    source: compiled
    evidence:
      - star-534#4
  - rule: IF customer yes_what_will_the_weather, after for_what_day_would_you_like_the_weather THEN say it_will_be_raining_all_day_on_tuesday
    support: 33
    probability: 0.6906
    alternatives:
      it_will_be_partly_cloudy_all_day: 0.1747
      for_what_day_would_you_like_the_weather: 0.1126
    source: compiled
    evidence:
      - star-1242#1
  - rule: IF customer yes_what_will_the_weather, after i_am_sorry_i_don_t_quite_understand THEN say it_will_be_sunny_all_day_on_saturday
    support: 32
    probability: 0.7853
    alternatives:
      it_will_be_partly_cloudy_all_day: 0.1154
    source: compiled
    evidence:
      - star-1286#3
  - rule: IF customer yes_what_will_the_weather, after it_will_be_sunny_all_day_on_saturday THEN say it_will_be_cloudy_all_day_on_friday_2
    support: 21
    probability: 0.6804
    alternatives:
      it_will_be_raining_all_day_on_tuesday_2: 0.2129
    source: compiled
    evidence:
      - star-1286#4
  - rule: IF customer yes_what_will_the_weather, after it_will_be_raining_all_day_on_tuesday THEN say it_will_be_sunny_all_day_on_sunday_6
    support: 20
    probability: 0.8175
    source: compiled
    evidence:
      - star-2968#3
  - rule: IF customer yes_what_will_the_weather, after it_will_be_sunny_all_day_on_friday_2 THEN say it_will_be_sunny_all_day_on_saturday
    support: 18
    probability: 0.7324
    source: compiled
    evidence:
      - star-3746#3
  - rule: IF customer what_will_the_weather_be_like_tomorrow_2 THEN say it_will_be_cloudy_all_day_on_saturday
    support: 12
    probability: 0.8571
    alternatives:
      for_what_day_would_you_like_the_weather: 0.1429
    source: compiled
    evidence:
      - star-276#0
      - star-285#1
      - star-323#0
  - rule: IF customer what_will_the_weather_be_like_tomorrow_2, after hello_how_can_i_help THEN say it_will_be_snowing_all_day_on_tuesday_2
    support: 40
    probability: 0.5373
    alternatives:
      for_what_day_would_you_like_the_weather: 0.2872
      it_will_be_partly_cloudy_all_day: 0.1566
    source: compiled
    evidence:
      - star-285#1
      - star-819#1
  - rule: IF customer what_will_the_weather_be_like_tomorrow_2, after unfortunately_there_are_no_forecasts_that_match THEN say unfortunately_there_are_no_forecasts_that_match
    support: 2
    probability: 0.588
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.2233
    source: compiled
    evidence:
      - star-325#6
  - rule: IF customer what_will_the_weather_be_like_tomorrow_2, after is_there_anything_else_that_i_can THEN say it_will_be_raining_all_day_on_sunday
    support: 58
    probability: 0.7886
    source: compiled
    evidence:
      - star-3309#3
      - star-3412#3
      - star-4548#3
  - rule: IF customer when_will_the_weather_be_nice THEN say it_will_be_sunny_all_day_on_saturday
    support: 12
    probability: 1.0
    source: compiled
    evidence:
      - star-30#1
      - star-285#2
      - star-939#1
  - rule: IF customer when_will_the_weather_be_nice, after it_will_be_partly_cloudy_all_day THEN say it_will_be_snowing_all_day_on_sunday
    support: 16
    probability: 0.6736
    alternatives:
      is_there_anything_else_that_i_can: 0.1157
    source: compiled
    evidence:
      - star-285#2
  - rule: IF customer when_will_the_weather_be_nice, after it_will_be_cloudy_all_day_on_saturday_2 THEN say it_will_be_sunny_all_day_on_sunday_7
    support: 17
    probability: 0.7927
    source: compiled
    evidence:
      - star-1889#2
  - rule: IF customer when_will_the_weather_be_nice, after it_will_be_partly_cloudy_all_day_3 THEN say it_will_be_sunny_all_day_on_sunday_6
    support: 15
    probability: 0.8175
    source: compiled
    evidence:
      - star-2131#2
  - rule: IF customer when_will_the_weather_be_nice, after it_will_be_sunny_all_day_on_friday_3 THEN say it_will_be_cloudy_all_day_on_saturday
    support: 16
    probability: 0.6962
    source: compiled
    evidence:
      - star-2225#2
  - rule: IF customer when_will_the_weather_be_nice, after it_will_be_sunny_all_day_on_friday THEN say it_will_be_partly_cloudy_all_day_3
    support: 18
    probability: 0.7001
    alternatives:
      it_will_be_sunny_all_day_on_tuesday_4: 0.1139
    source: compiled
    evidence:
      - star-2729#1
      - star-3718#1
  - rule: IF customer when_will_the_weather_be_nice, after it_will_be_snowing_all_day_on_tuesday THEN say it_will_be_cloudy_all_day_on_friday_2
    support: 14
    probability: 0.6003
    alternatives:
      is_there_anything_else_that_i_can: 0.1781
    source: compiled
    evidence:
      - star-2975#2
  - rule: IF customer when_will_the_weather_be_nice, after it_will_be_sunny_all_day_on_thursday_2 THEN say it_will_be_snowing_all_day_on_friday
    support: 15
    probability: 0.6648
    alternatives:
      it_will_be_partly_cloudy_all_day: 0.1068
    source: compiled
    evidence:
      - star-3563#1
  - rule: IF customer when_will_the_weather_be_nice, after it_will_be_raining_all_day_on_sunday THEN say it_will_be_sunny_all_day_on_thursday_3
    support: 17
    probability: 0.6604
    alternatives:
      is_there_anything_else_that_i_can: 0.1264
    source: compiled
    evidence:
      - star-4705#1
  - rule: IF customer when_will_the_weather_be_nice, after it_will_be_cloudy_all_day_on_monday THEN say it_will_be_sunny_all_day_on_thursday_3
    support: 16
    probability: 0.6322
    alternatives:
      it_will_be_sunny_all_day_on_tuesday_4: 0.1636
      is_there_anything_else_that_i_can: 0.1075
    source: compiled
    evidence:
      - star-4829#4
  - rule: IF customer thank THEN say is_there_anything_else_that_i_can
    support: 11
    probability: 0.6111
    alternatives:
      thank_you_and_goodbye: 0.3889
    source: compiled
    evidence:
      - star-4#2
      - star-252#4
      - star-621#4
  - rule: IF customer thank, after it_will_be_sunny_all_day_on_monday_3 THEN say thank_you_and_goodbye
    support: 8
    probability: 0.4885
    alternatives:
      is_there_anything_else_that_i_can: 0.4082
    source: compiled
    evidence:
      - star-2835#4
  - rule: IF customer thank, after it_will_be_sunny_all_day_on_tuesday THEN say thank_you_and_goodbye
    support: 9
    probability: 0.4494
    alternatives:
      is_there_anything_else_that_i_can: 0.4321
    source: compiled
    evidence:
      - star-3581#4
  - rule: IF customer thank, after is_there_anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 45
    probability: 0.8497
    source: compiled
    evidence:
      - star-4791#4
  - rule: IF customer no_thanks_again_have_a_good_day THEN say thank_you_and_goodbye
    support: 15
    probability: 0.7143
    alternatives:
      is_there_anything_else_that_i_can: 0.1905
    source: compiled
    evidence:
      - star-25#4
      - star-254#4
      - star-276#4
  - rule: IF customer no_thanks_again_have_a_good_day, after it_will_be_raining_all_day_on_sunday THEN say i_am_sorry_i_don_t_quite_understand
    support: 4
    probability: 0.3952
    alternatives:
      thank_you_and_goodbye: 0.3341
      is_there_anything_else_that_i_can: 0.1892
    source: compiled
    evidence:
      - star-307#2
  - rule: IF customer thanks_that_s_all_i_needed THEN say thank_you_and_goodbye
    support: 20
    probability: 0.8696
    alternatives:
      is_there_anything_else_that_i_can: 0.1304
    source: compiled
    evidence:
      - star-250#4
      - star-281#5
      - star-621#1
  - rule: IF customer thanks_that_s_all_i_needed, after hello_how_can_i_help THEN say for_what_location_would_you_like_the_weather
    support: 13
    probability: 0.5446
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.2024
      thank_you_and_goodbye: 0.1345
    source: compiled
    evidence:
      - star-621#1
  - rule: IF customer thanks_that_s_all_i_needed, after it_will_be_partly_cloudy_all_day_6 THEN say is_there_anything_else_that_i_can
    support: 6
    probability: 0.5156
    alternatives:
      thank_you_and_goodbye: 0.3418
    source: compiled
    evidence:
      - star-1299#6
  - rule: IF customer thanks_that_s_all_i_needed, after it_will_be_cloudy_all_day_on_thursday_2 THEN say is_there_anything_else_that_i_can
    support: 5
    probability: 0.4191
    alternatives:
      thank_you_and_goodbye: 0.3363
      for_what_day_would_you_like_the_weather: 0.1057
    source: compiled
    evidence:
      - star-4137#2
  - rule: IF customer what_is_the_weather_like_tomorrow THEN say it_will_be_sunny_all_day_on_friday_2
    support: 14
    probability: 0.7368
    alternatives:
      it_will_be_partly_cloudy_all_day_2: 0.1579
      for_what_day_would_you_like_the_weather: 0.1053
    source: compiled
    evidence:
      - star-502#3
      - star-526#7
      - star-1173#0
  - rule: IF customer what_is_the_weather_like_tomorrow, after hello_how_can_i_help THEN say it_will_be_snowing_all_day_on_friday
    support: 41
    probability: 0.5228
    alternatives:
      for_what_day_would_you_like_the_weather: 0.2046
      it_will_be_partly_cloudy_all_day: 0.1399
      it_will_be_sunny_all_day_on_tuesday_3: 0.1293
    source: compiled
    evidence:
      - star-2540#1
      - star-2855#1
      - star-4492#1
  - rule: IF customer what_s_the_weather_in_chicago_tomorrow THEN say it_will_be_cloudy_all_day_on_monday
    support: 11
    probability: 0.8462
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.1538
    source: compiled
    evidence:
      - star-250#3
      - star-283#3
      - star-307#3
  - rule: IF customer what_s_the_weather_in_chicago_tomorrow, after it_will_be_sunny_all_day_on_sunday_2 THEN say it_will_be_partly_cloudy_all_day_4
    support: 14
    probability: 0.6243
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.2021
    source: compiled
    evidence:
      - star-250#3
      - star-2524#2
  - rule: IF customer what_s_the_weather_in_chicago_tomorrow, after it_will_be_raining_all_day_on_tuesday_2 THEN say it_will_be_raining_all_day_on_tuesday
    support: 13
    probability: 0.7278
    source: compiled
    evidence:
      - star-283#3
  - rule: IF customer what_s_the_weather_in_chicago_tomorrow, after is_there_anything_else_that_i_can THEN say it_will_be_snowing_all_day_on_sunday
    support: 58
    probability: 0.6328
    alternatives:
      it_will_be_raining_all_day_on_monday_2: 0.2273
    source: compiled
    evidence:
      - star-1173#4
      - star-1399#3
      - star-1479#3
  - rule: IF customer what_s_the_weather_in_chicago_tomorrow, after it_will_be_partly_cloudy_all_day_8 THEN say it_will_be_raining_all_day_on_sunday_2
    support: 12
    probability: 0.67
    alternatives:
      for_what_day_would_you_like_the_weather: 0.1502
    source: compiled
    evidence:
      - star-1295#3
  - rule: IF customer what_s_the_weather_in_chicago_tomorrow, after hello_how_can_i_help THEN say it_will_be_sunny_all_day_on_friday
    support: 39
    probability: 0.6589
    alternatives:
      for_what_day_would_you_like_the_weather: 0.2135
    source: compiled
    evidence:
      - star-2495#1
  - rule: IF customer alright_thanks_for_your_help_goodbye THEN say thank_you_and_goodbye
    support: 13
    probability: 0.7647
    alternatives:
      is_there_anything_else_that_i_can: 0.2353
    source: compiled
    evidence:
      - star-30#6
      - star-281#4
      - star-520#5
  - rule: IF customer alright_thanks_for_your_help_goodbye, after it_will_be_sunny_all_day_on_sunday_6 THEN say is_there_anything_else_that_i_can
    support: 5
    probability: 0.4944
    alternatives:
      thank_you_and_goodbye: 0.2959
    source: compiled
    evidence:
      - star-281#4
  - rule: IF customer alright_thanks_for_your_help_goodbye, after it_will_be_cloudy_all_day_on_thursday_2 THEN say is_there_anything_else_that_i_can
    support: 6
    probability: 0.5771
    alternatives:
      thank_you_and_goodbye: 0.2592
    source: compiled
    evidence:
      - star-4791#3
  - rule: IF customer can_you_tell_me_the_weather_tomorrow_please THEN say it_will_be_sunny_all_day_on_monday_3
    support: 17
    probability: 0.7727
    alternatives:
      it_will_be_sunny_all_day_on_tuesday_3: 0.1364
    source: compiled
    evidence:
      - star-34#3
      - star-261#1
      - star-335#1
  - rule: IF customer can_you_tell_me_the_weather_tomorrow_please, after is_there_anything_else_that_i_can THEN say it_will_be_cloudy_all_day_on_friday
    support: 64
    probability: 0.6149
    alternatives:
      it_will_be_cloudy_all_day_on_wednesday: 0.1617
      it_will_be_snowing_all_day_on_saturday: 0.1
    source: compiled
    evidence:
      - star-335#1
      - star-1082#3
      - star-1387#3
  - rule: IF customer can_you_tell_me_the_weather_tomorrow_please, after it_will_be_raining_all_day_on_tuesday_2 THEN say it_will_be_sunny_all_day_on_wednesday
    support: 19
    probability: 0.7072
    alternatives:
      it_will_be_partly_cloudy_all_day: 0.1011
    source: compiled
    evidence:
      - star-580#1
  - rule: IF customer can_you_tell_me_the_weather_tomorrow_please, after it_will_be_sunny_all_day_on_monday_3 THEN say it_will_be_sunny_all_day_on_sunday_7
    support: 20
    probability: 0.7591
    source: compiled
    evidence:
      - star-2219#1
  - rule: IF customer can_you_tell_me_the_weather_tomorrow_please, after it_will_be_snowing_all_day_on_tuesday THEN say it_will_be_sunny_all_day_on_monday_4
    support: 19
    probability: 0.6389
    alternatives:
      it_will_be_cloudy_all_day_on_wednesday: 0.2041
    source: compiled
    evidence:
      - star-2910#3
  - rule: IF customer can_you_tell_me_the_weather_tomorrow_please, after it_will_be_partly_cloudy_all_day THEN say it_will_be_sunny_all_day_on_saturday
    support: 21
    probability: 0.7589
    source: compiled
    evidence:
      - star-3702#1
  - rule: IF customer can_you_tell_me_the_weather_tomorrow_please, after unfortunately_there_are_no_forecasts_that_match THEN say unfortunately_there_are_no_forecasts_that_match
    support: 2
    probability: 0.4777
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.2349
      it_will_be_cloudy_all_day_on_wednesday: 0.1419
    source: compiled
    evidence:
      - star-3805#4
  - rule: IF customer can_you_tell_me_the_weather_tomorrow_please, after it_will_be_partly_cloudy_all_day_4 THEN say it_will_be_sunny_all_day_on_tuesday
    support: 18
    probability: 0.6126
    alternatives:
      it_will_be_sunny_all_day_on_tuesday_4: 0.1997
    source: compiled
    evidence:
      - star-3847#4
  - rule: IF customer what_s_the_weather_going THEN say it_will_be_sunny_all_day_on_sunday
    support: 15
    probability: 0.75
    alternatives:
      is_there_anything_else_that_i_can: 0.15
      thank_you_and_goodbye: 0.1
    source: compiled
    evidence:
      - star-30#0
      - star-30#5
      - star-34#1
  - rule: IF customer what_s_the_weather_going, after it_will_be_sunny_all_day_on_sunday_4 THEN say it_will_be_sunny_all_day_on_thursday_3
    support: 20
    probability: 0.5072
    alternatives:
      it_will_be_raining_all_day_on_monday_2: 0.3002
      is_there_anything_else_that_i_can: 0.1345
    source: compiled
    evidence:
      - star-30#5
      - star-2358#4
  - rule: IF customer what_s_the_weather_going, after hello_how_can_i_help THEN say it_will_be_snowing_all_day_on_sunday_2
    support: 43
    probability: 0.6894
    alternatives:
      for_what_location_would_you_like_the_weather: 0.2582
    source: compiled
    evidence:
      - star-34#1
      - star-2105#1
  - rule: IF customer what_s_the_weather_going, after it_will_be_sunny_all_day_on_sunday THEN say it_will_be_cloudy_all_day_on_thursday
    support: 22
    probability: 0.6435
    alternatives:
      is_there_anything_else_that_i_can: 0.1819
      thank_you_and_goodbye: 0.1287
    source: compiled
    evidence:
      - star-52#3
      - star-4792#4
  - rule: IF customer what_s_the_weather_going, after it_will_be_cloudy_all_day_on_friday_2 THEN say it_will_be_cloudy_all_day_on_monday
    support: 18
    probability: 0.6628
    alternatives:
      thank_you_and_goodbye: 0.1632
      is_there_anything_else_that_i_can: 0.1088
    source: compiled
    evidence:
      - star-252#2
  - rule: IF customer what_s_the_weather_going, after it_will_be_cloudy_all_day_on_sunday THEN say is_there_anything_else_that_i_can
    support: 9
    probability: 0.4434
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.3372
      it_will_be_sunny_all_day_on_tuesday_4: 0.1164
    source: compiled
    evidence:
      - star-278#2
  - rule: IF customer what_s_the_weather_going, after is_there_anything_else_that_i_can THEN say it_will_be_sunny_all_day_on_friday_2
    support: 62
    probability: 0.5977
    alternatives:
      thank_you_and_goodbye: 0.24
      it_will_be_raining_all_day_on_monday_2: 0.107
    source: compiled
    evidence:
      - star-723#3
      - star-1299#3
      - star-1493#5
  - rule: IF customer what_s_the_weather_going, after i_am_sorry_i_don_t_quite_understand THEN say it_will_be_sunny_all_day_on_sunday_2
    support: 32
    probability: 0.8338
    source: compiled
    evidence:
      - star-1386#3
  - rule: IF customer what_s_the_weather_going, after it_will_be_sunny_all_day_on_thursday_2 THEN say it_will_be_sunny_all_day_on_sunday_8
    support: 18
    probability: 0.6489
    alternatives:
      is_there_anything_else_that_i_can: 0.1701
      thank_you_and_goodbye: 0.1167
    source: compiled
    evidence:
      - star-2595#3
  - rule: IF customer hi THEN say hello_how_can_i_help
    support: 12
    probability: 1.0
    source: compiled
    evidence:
      - star-309#0
      - star-520#0
      - star-529#0
  - rule: IF customer can_you_check_the_weather_tomorrow THEN say it_will_be_sunny_all_day_on_saturday
    support: 10
    probability: 0.8333
    alternatives:
      for_what_day_would_you_like_the_weather: 0.1667
    source: compiled
    evidence:
      - star-55#2
      - star-252#1
      - star-258#1
  - rule: IF customer can_you_check_the_weather_tomorrow, after hello_how_can_i_help THEN say it_will_be_cloudy_all_day_on_friday_2
    support: 37
    probability: 0.5169
    alternatives:
      for_what_day_would_you_like_the_weather: 0.2673
      it_will_be_cloudy_all_day_on_thursday_2: 0.1454
    source: compiled
    evidence:
      - star-252#1
      - star-258#1
      - star-2934#1
  - rule: IF customer can_you_check_the_weather_tomorrow, after is_there_anything_else_that_i_can THEN say it_will_be_sunny_all_day_on_monday
    support: 58
    probability: 0.7504
    source: compiled
    evidence:
      - star-916#3
  - rule: IF customer i_d_like_to_know_what_the_weather THEN say it_will_be_cloudy_all_day_on_saturday
    support: 9
    probability: 0.5
    alternatives:
      for_what_day_would_you_like_the_weather: 0.2222
      it_will_be_partly_cloudy_all_day_8: 0.1667
      it_will_be_sunny_all_day_on_tuesday_3: 0.1111
    source: compiled
    evidence:
      - star-25#3
      - star-28#1
      - star-298#5
  - rule: IF customer i_d_like_to_know_what_the_weather, after is_there_anything_else_that_i_can THEN say it_will_be_sunny_all_day_on_friday_2
    support: 57
    probability: 0.5895
    alternatives:
      it_will_be_sunny_all_day_on_wednesday_2: 0.1979
    source: compiled
    evidence:
      - star-25#3
      - star-523#3
  - rule: IF customer i_d_like_to_know_what_the_weather, after hello_how_can_i_help THEN say for_what_location_would_you_like_the_weather
    support: 16
    probability: 0.3859
    alternatives:
      it_will_be_cloudy_all_day_on_sunday: 0.3497
      it_will_be_partly_cloudy_all_day_8: 0.1848
    source: compiled
    evidence:
      - star-28#1
      - star-501#1
      - star-659#1
  - rule: IF customer i_d_like_to_know_what_the_weather, after it_will_be_cloudy_all_day_on_thursday_2 THEN say for_what_day_would_you_like_the_weather
    support: 4
    probability: 0.3601
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.3175
      it_will_be_partly_cloudy_all_day: 0.239
    source: compiled
    evidence:
      - star-298#5
  - rule: IF customer i_d_like_to_know_what_the_weather, after it_will_be_sunny_all_day_on_sunday THEN say yes_that_will_be_a_great_idea
    support: 2
    probability: 0.501
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.3745
    source: compiled
    evidence:
      - star-303#3
  - rule: IF customer hi_what_s_the_weather_in_pittsburgh_friday THEN say it_will_be_cloudy_all_day_on_friday
    support: 4
    probability: 0.6667
    alternatives:
      it_will_be_partly_cloudy_all_day_8: 0.3333
    source: compiled
    evidence:
      - star-1479#0
      - star-3689#3
      - star-3847#1
  - rule: IF customer hi_what_s_the_weather_in_pittsburgh_friday, after unfortunately_there_are_no_forecasts_that_match THEN say it_will_be_partly_cloudy_all_day_8
    support: 2
    probability: 0.4728
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.2524
      thank_you_and_goodbye: 0.1048
    source: compiled
    evidence:
      - star-4811#3
  - rule: IF customer i_need_the_weather_in_san_francisco_please THEN say it_will_be_partly_cloudy_all_day
    support: 2
    probability: 0.5
    alternatives:
      it_will_be_partly_cloudy_all_day_4: 0.5
    source: compiled
    evidence:
      - star-55#1
      - star-2378#1
      - star-2430#2
  - rule: IF customer i_need_the_weather_in_san_francisco_please, after it_will_be_sunny_all_day_on_friday_3 THEN say it_will_be_partly_cloudy_all_day_4
    support: 6
    probability: 0.599
    alternatives:
      thank_you_and_goodbye: 0.1756
    source: compiled
    evidence:
      - star-2430#2
  - rule: IF customer i_need_the_weather_in_san_francisco_please, after it_will_be_sunny_all_day_on_monday_2 THEN say it_will_be_snowing_all_day_on_sunday_2
    support: 4
    probability: 0.5516
    alternatives:
      thank_you_and_goodbye: 0.1739
      it_will_be_partly_cloudy_all_day: 0.1017
    source: compiled
    evidence:
      - star-3847#2
  - rule: IF customer gross_do_you_know_when_the_weather_will THEN say it_will_be_cloudy_all_day_on_saturday_2
    support: 6
    probability: 0.5
    alternatives:
      is_there_anything_else_that_i_can: 0.1667
      it_will_be_partly_cloudy_all_day: 0.1667
      it_will_be_sunny_all_day_on_tuesday_5: 0.1667
    source: compiled
    evidence:
      - star-254#1
      - star-1165#1
      - star-1479#2
  - rule: IF customer gross_do_you_know_when_the_weather_will, after it_will_be_sunny_all_day_on_sunday_6 THEN say it_will_be_sunny_all_day_on_tuesday_5
    support: 2
    probability: 0.4724
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.2216
      is_there_anything_else_that_i_can: 0.1517
    source: compiled
    evidence:
      - star-2131#3
  - rule: IF customer gross_do_you_know_when_the_weather_will, after it_will_be_partly_cloudy_all_day_8 THEN say it_will_be_sunny_all_day_on_monday_2
    support: 7
    probability: 0.4986
    alternatives:
      is_there_anything_else_that_i_can: 0.1743
      for_what_day_would_you_like_the_weather: 0.1701
    source: compiled
    evidence:
      - star-2370#1
  - rule: IF customer gross_do_you_know_when_the_weather_will, after it_will_be_snowing_all_day_on_sunday THEN say it_will_be_sunny_all_day_on_sunday
    support: 9
    probability: 0.6536
    source: compiled
    evidence:
      - star-2934#2
  - rule: IF customer gross_do_you_know_when_the_weather_will, after it_will_be_sunny_all_day_on_sunday_4 THEN say it_will_be_sunny_all_day_on_tuesday
    support: 11
    probability: 0.6088
    alternatives:
      is_there_anything_else_that_i_can: 0.2503
    source: compiled
    evidence:
      - star-3774#1
  - rule: IF customer gross_do_you_know_when_the_weather_will, after it_will_be_partly_cloudy_all_day_2 THEN say it_will_be_partly_cloudy_all_day_2
    support: 3
    probability: 0.4623
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.3409
    source: compiled
    evidence:
      - star-3974#1
  - rule: IF customer gross_do_you_know_when_the_weather_will, after it_will_be_cloudy_all_day_on_thursday THEN say it_will_be_sunny_all_day_on_tuesday_5
    support: 2
    probability: 0.4362
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.2958
      is_there_anything_else_that_i_can: 0.1889
    source: compiled
    evidence:
      - star-4802#1
  - rule: IF customer and_when_is_it_going_to_be_sunny THEN say it_will_be_raining_all_day_on_wednesday
    support: 12
    probability: 0.8571
    alternatives:
      it_will_be_sunny_all_day_on_tuesday_4: 0.1429
    source: compiled
    evidence:
      - star-283#4
      - star-305#3
      - star-644#1
  - rule: IF customer and_when_is_it_going_to_be_sunny, after it_will_be_raining_all_day_on_tuesday THEN say it_will_be_cloudy_all_day_on_friday_2
    support: 17
    probability: 0.7746
    alternatives:
      is_there_anything_else_that_i_can: 0.1192
    source: compiled
    evidence:
      - star-283#4
  - rule: IF customer and_when_is_it_going_to_be_sunny, after it_will_be_sunny_all_day_on_friday THEN say it_will_be_cloudy_all_day_on_saturday
    support: 18
    probability: 0.6927
    alternatives:
      it_will_be_sunny_all_day_on_tuesday_4: 0.2159
    source: compiled
    evidence:
      - star-1137#4
      - star-3440#1
  - rule: IF customer and_when_is_it_going_to_be_sunny, after it_will_be_raining_all_day_on_tuesday_2 THEN say it_will_be_partly_cloudy_all_day_6
    support: 14
    probability: 0.4795
    alternatives:
      it_will_be_raining_all_day_on_tuesday_2: 0.3004
    source: compiled
    evidence:
      - star-1299#5
  - rule: IF customer and_when_is_it_going_to_be_sunny, after it_will_be_partly_cloudy_all_day_4 THEN say it_will_be_sunny_all_day_on_tuesday_4
    support: 2
    probability: 0.4635
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.3745
    source: compiled
    evidence:
      - star-1357#2
  - rule: IF customer and_when_is_it_going_to_be_sunny, after it_will_be_cloudy_all_day_on_friday_2 THEN say it_will_be_sunny_all_day_on_tuesday_2
    support: 15
    probability: 0.759
    source: compiled
    evidence:
      - star-1774#1
  - rule: IF customer and_when_is_it_going_to_be_sunny, after it_will_be_cloudy_all_day_on_sunday THEN say it_will_be_cloudy_all_day_on_friday
    support: 14
    probability: 0.4506
    alternatives:
      it_will_be_sunny_all_day_on_tuesday_4: 0.2892
      is_there_anything_else_that_i_can: 0.2067
    source: compiled
    evidence:
      - star-1868#1
  - rule: IF customer and_when_is_it_going_to_be_sunny, after it_will_be_cloudy_all_day_on_saturday THEN say it_will_be_sunny_all_day_on_friday_2
    support: 15
    probability: 0.6393
    alternatives:
      is_there_anything_else_that_i_can: 0.1609
      it_will_be_partly_cloudy_all_day: 0.102
    source: compiled
    evidence:
      - star-1951#1
  - rule: IF customer and_when_is_it_going_to_be_sunny, after it_will_be_partly_cloudy_all_day_3 THEN say it_will_be_sunny_all_day_on_wednesday_3
    support: 15
    probability: 0.8525
    source: compiled
    evidence:
      - star-3805#1
  - rule: IF customer and_when_is_it_going_to_be_sunny, after it_will_be_sunny_all_day_on_tuesday_4 THEN say it_will_be_raining_all_day_on_monday
    support: 14
    probability: 0.7871
    source: compiled
    evidence:
      - star-4441#1
  - rule: IF customer and_when_is_it_going_to_be_sunny, after i_am_sorry_i_don_t_quite_understand THEN say it_will_be_sunny_all_day_on_sunday
    support: 29
    probability: 0.8562
    source: compiled
    evidence:
      - star-4792#3
  - rule: IF customer no_thanks THEN say thank_you_and_goodbye
    support: 12
    probability: 0.8
    alternatives:
      is_there_anything_else_that_i_can: 0.2
    source: compiled
    evidence:
      - star-501#6
      - star-526#2
      - star-529#5
  - rule: IF customer nice_can_you_tell_me_tomorrows_weather THEN say it_will_be_cloudy_all_day_on_saturday
    support: 11
    probability: 1.0
    source: compiled
    evidence:
      - star-56#1
      - star-261#3
      - star-274#1
  - rule: IF customer nice_can_you_tell_me_tomorrows_weather, after hello_how_can_i_help THEN say it_will_be_cloudy_all_day_on_saturday_2
    support: 37
    probability: 0.8045
    alternatives:
      it_will_be_partly_cloudy_all_day_7: 0.1163
    source: compiled
    evidence:
      - star-56#1
      - star-274#1
      - star-530#1
  - rule: IF customer nice_can_you_tell_me_tomorrows_weather, after it_will_be_sunny_all_day_on_saturday THEN say it_will_be_sunny_all_day_on_thursday_2
    support: 17
    probability: 0.8771
    source: compiled
    evidence:
      - star-261#3
  - rule: IF customer nice_can_you_tell_me_tomorrows_weather, after it_will_be_sunny_all_day_on_friday THEN say it_will_be_partly_cloudy_all_day_6
    support: 18
    probability: 0.8742
    source: compiled
    evidence:
      - star-530#3
  - rule: IF customer nice_can_you_tell_me_tomorrows_weather, after it_will_be_sunny_all_day_on_thursday_2 THEN say it_will_be_sunny_all_day_on_tuesday_2
    support: 14
    probability: 0.4996
    alternatives:
      it_will_be_partly_cloudy_all_day_7: 0.4163
    source: compiled
    evidence:
      - star-2219#3
  - rule: IF customer i_would_like_to_know_the_weather THEN say it_will_be_cloudy_all_day_on_monday
    support: 9
    probability: 0.8182
    alternatives:
      for_what_day_would_you_like_the_weather: 0.1818
    source: compiled
    evidence:
      - star-298#1
      - star-298#2
      - star-307#1
  - rule: IF customer i_would_like_to_know_the_weather, after hello_how_can_i_help THEN say it_will_be_raining_all_day_on_sunday
    support: 36
    probability: 0.4648
    alternatives:
      for_what_day_would_you_like_the_weather: 0.4011
    source: compiled
    evidence:
      - star-298#1
      - star-307#1
      - star-529#1
  - rule: IF customer i_would_like_to_know_the_weather, after for_what_day_would_you_like_the_weather THEN say it_will_be_raining_all_day_on_monday
    support: 27
    probability: 0.6812
    alternatives:
      for_what_day_would_you_like_the_weather: 0.1702
    source: compiled
    evidence:
      - star-298#2
  - rule: IF customer i_would_like_to_know_the_weather, after i_am_sorry_i_don_t_quite_understand THEN say it_will_be_sunny_all_day_on_wednesday
    support: 26
    probability: 0.799
    source: compiled
    evidence:
      - star-1286#1
  - rule: IF customer monday THEN say it_will_be_cloudy_all_day_on_monday
    support: 7
    probability: 0.7
    alternatives:
      it_will_be_cloudy_all_day_on_thursday_2: 0.3
    source: compiled
    evidence:
      - star-307#6
      - star-501#3
      - star-502#2
  - rule: IF customer monday, after it_will_be_raining_all_day_on_sunday_2 THEN say it_will_be_sunny_all_day_on_monday_3
    support: 9
    probability: 0.689
    alternatives:
      is_there_anything_else_that_i_can: 0.115
    source: compiled
    evidence:
      - star-307#6
  - rule: IF customer monday, after it_will_be_sunny_all_day_on_sunday_3 THEN say it_will_be_snowing_all_day_on_wednesday
    support: 10
    probability: 0.5249
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.169
      is_there_anything_else_that_i_can: 0.1543
    source: compiled
    evidence:
      - star-1173#1
  - rule: IF customer monday, after it_will_be_sunny_all_day_on_monday THEN say it_will_be_sunny_all_day_on_monday
    support: 10
    probability: 0.4039
    alternatives:
      it_will_be_cloudy_all_day_on_thursday_2: 0.2922
      is_there_anything_else_that_i_can: 0.1451
      i_am_sorry_i_don_t_quite_understand: 0.1248
    source: compiled
    evidence:
      - star-1493#2
      - star-1493#3
  - rule: IF customer monday, after it_will_be_snowing_all_day_on_sunday THEN say it_will_be_cloudy_all_day_on_thursday_2
    support: 4
    probability: 0.5313
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.3737
    source: compiled
    evidence:
      - star-2524#4
  - rule: IF customer what_s_the_weather_tomorrow THEN say it_will_be_raining_all_day_on_sunday
    support: 4
    probability: 0.6667
    alternatives:
      for_what_day_would_you_like_the_weather: 0.3333
    source: compiled
    evidence:
      - star-305#1
      - star-520#1
      - star-1459#0
  - rule: IF customer what_s_the_weather_tomorrow, after hello_how_can_i_help THEN say for_what_day_would_you_like_the_weather
    support: 13
    probability: 0.5823
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.2872
      it_will_be_cloudy_all_day_on_wednesday: 0.1065
    source: compiled
    evidence:
      - star-305#1
      - star-520#1
  - rule: IF customer what_s_the_weather_tomorrow, after i_am_sorry_i_don_t_quite_understand THEN say it_will_be_sunny_all_day_on_thursday_2
    support: 21
    probability: 0.7305
    alternatives:
      for_what_day_would_you_like_the_weather: 0.1332
    source: compiled
    evidence:
      - star-2595#2
  - rule: IF customer what_s_the_weather_tomorrow, topic opening THEN say for_what_day_would_you_like_the_weather
    support: 3
    probability: 0.1431
    alternatives:
      for_what_location_would_you_like_the_weather: 0.1336
    source: compiled
    evidence:
      - star-305#1
      - star-520#1
      - star-1459#0
  - rule: IF customer what_will_the_weather_be_like_tomorrow_3 THEN say it_will_be_sunny_all_day_on_sunday_5
    support: 23
    probability: 0.92
    source: compiled
    evidence:
      - star-28#3
      - star-52#1
      - star-254#3
  - rule: IF customer what_will_the_weather_be_like_tomorrow_3, after hello_how_can_i_help THEN say it_will_be_cloudy_all_day_on_monday
    support: 49
    probability: 0.7727
    alternatives:
      for_what_day_would_you_like_the_weather: 0.1067
    source: compiled
    evidence:
      - star-52#1
      - star-1966#1
      - star-3744#3
  - rule: IF customer what_will_the_weather_be_like_tomorrow_3, after it_will_be_partly_cloudy_all_day_4 THEN say it_will_be_sunny_all_day_on_tuesday_2
    support: 24
    probability: 0.7518
    alternatives:
      is_there_anything_else_that_i_can: 0.1474
    source: compiled
    evidence:
      - star-254#3
  - rule: IF customer what_will_the_weather_be_like_tomorrow_3, after it_will_be_sunny_all_day_on_saturday THEN say it_will_be_cloudy_all_day_on_tuesday
    support: 29
    probability: 0.8667
    source: compiled
    evidence:
      - star-335#4
  - rule: IF customer what_will_the_weather_be_like_tomorrow_3, after it_will_be_partly_cloudy_all_day_6 THEN say it_will_be_snowing_all_day_on_sunday
    support: 24
    probability: 0.7033
    alternatives:
      is_there_anything_else_that_i_can: 0.2392
    source: compiled
    evidence:
      - star-497#2
  - rule: IF customer what_will_the_weather_be_like_tomorrow_3, after it_will_be_cloudy_all_day_on_friday THEN say it_will_be_raining_all_day_on_wednesday
    support: 25
    probability: 0.7468
    alternatives:
      is_there_anything_else_that_i_can: 0.1627
    source: compiled
    evidence:
      - star-615#1
  - rule: IF customer what_will_the_weather_be_like_tomorrow_3, after it_will_be_snowing_all_day_on_sunday_2 THEN say it_will_be_partly_cloudy_all_day_4
    support: 25
    probability: 0.8079
    alternatives:
      is_there_anything_else_that_i_can: 0.1293
    source: compiled
    evidence:
      - star-644#3
  - rule: IF customer what_will_the_weather_be_like_tomorrow_3, after it_will_be_cloudy_all_day_on_thursday THEN say it_will_be_sunny_all_day_on_tuesday
    support: 26
    probability: 0.7843
    alternatives:
      is_there_anything_else_that_i_can: 0.1443
    source: compiled
    evidence:
      - star-753#3
  - rule: IF customer what_will_the_weather_be_like_tomorrow_3, after is_there_anything_else_that_i_can THEN say it_will_be_raining_all_day_on_wednesday
    support: 70
    probability: 0.9005
    source: compiled
    evidence:
      - star-3607#3
      - star-4839#3
  - rule: IF customer what_will_the_weather_be_like_tomorrow_3, after it_will_be_partly_cloudy_all_day_2 THEN say it_will_be_raining_all_day_on_monday
    support: 26
    probability: 0.7563
    alternatives:
      it_will_be_partly_cloudy_all_day: 0.1284
    source: compiled
    evidence:
      - star-4746#1
  - rule: IF customer ok_thank THEN say is_there_anything_else_that_i_can
    support: 6
    probability: 0.5455
    alternatives:
      thank_you_and_goodbye: 0.4545
    source: compiled
    evidence:
      - star-261#4
      - star-327#7
      - star-502#4
  - rule: IF customer ok_thank, after it_will_be_sunny_all_day_on_thursday_2 THEN say thank_you_and_goodbye
    support: 6
    probability: 0.4158
    alternatives:
      is_there_anything_else_that_i_can: 0.4115
      it_will_be_sunny_all_day_on_sunday: 0.1386
    source: compiled
    evidence:
      - star-261#4
  - rule: IF customer ok_thank, after it_will_be_partly_cloudy_all_day_5 THEN say thank_you_and_goodbye
    support: 8
    probability: 0.7486
    alternatives:
      is_there_anything_else_that_i_can: 0.1199
      it_will_be_sunny_all_day_on_sunday: 0.1101
    source: compiled
    evidence:
      - star-2623#4
  - rule: IF customer ok_thank, after i_am_sorry_i_don_t_quite_understand THEN say it_will_be_raining_all_day_on_wednesday
    support: 18
    probability: 0.4411
    alternatives:
      is_there_anything_else_that_i_can: 0.3197
      thank_you_and_goodbye: 0.1605
    source: compiled
    evidence:
      - star-3805#8
  - rule: IF customer great_thank THEN say is_there_anything_else_that_i_can
    support: 9
    probability: 0.5625
    alternatives:
      thank_you_and_goodbye: 0.4375
    source: compiled
    evidence:
      - star-25#2
      - star-283#5
      - star-309#4
  - rule: IF customer great_thank, after it_will_be_cloudy_all_day_on_friday_2 THEN say thank_you_and_goodbye
    support: 9
    probability: 0.5853
    alternatives:
      is_there_anything_else_that_i_can: 0.3083
    source: compiled
    evidence:
      - star-283#5
  - rule: IF customer great_thank, after it_will_be_sunny_all_day_on_tuesday THEN say thank_you_and_goodbye
    support: 9
    probability: 0.4812
    alternatives:
      is_there_anything_else_that_i_can: 0.3898
    source: compiled
    evidence:
      - star-753#4
  - rule: IF customer great_thank, after it_will_be_cloudy_all_day_on_friday THEN say thank_you_and_goodbye
    support: 10
    probability: 0.506
    alternatives:
      is_there_anything_else_that_i_can: 0.4501
    source: compiled
    evidence:
      - star-1812#2
  - rule: IF customer great_thank, after it_will_be_cloudy_all_day_on_tuesday THEN say thank_you_and_goodbye
    support: 9
    probability: 0.5018
    alternatives:
      is_there_anything_else_that_i_can: 0.4104
    source: compiled
    evidence:
      - star-2540#4
  - rule: IF customer please_find_the_weather_for_saturday THEN say it_will_be_cloudy_all_day_on_monday
    support: 10
    probability: 1.0
    source: compiled
    evidence:
      - star-1868#0
      - star-1889#1
      - star-1909#0
  - rule: IF customer please_find_the_weather_for_saturday, after hello_how_can_i_help THEN say it_will_be_cloudy_all_day_on_saturday_2
    support: 36
    probability: 0.8966
    source: compiled
    evidence:
      - star-1889#1
      - star-2844#1
      - star-4297#1
  - rule: IF customer please_find_the_weather_for_saturday, after it_will_be_sunny_all_day_on_friday_2 THEN say it_will_be_snowing_all_day_on_sunday
    support: 13
    probability: 0.7543
    alternatives:
      thank_you_and_goodbye: 0.1112
    source: compiled
    evidence:
      - star-1999#2
  - rule: IF customer can_you_compare_tomorrows_weather_in_la THEN say it_will_be_sunny_all_day_on_monday_2
    support: 11
    probability: 0.7333
    alternatives:
      it_will_be_raining_all_day_on_monday_2: 0.1333
      unfortunately_there_are_no_forecasts_that_match: 0.1333
    source: compiled
    evidence:
      - star-325#5
      - star-332#3
      - star-501#4
  - rule: IF customer can_you_compare_tomorrows_weather_in_la, after yes_that_will_be_a_great_idea THEN say it_will_be_raining_all_day_on_monday_2
    support: 2
    probability: 0.4584
    alternatives:
      unfortunately_there_are_no_forecasts_that_match: 0.3512
      it_will_be_sunny_all_day_on_sunday: 0.1467
    source: compiled
    evidence:
      - star-325#5
      - star-3906#3
  - rule: IF customer can_you_compare_tomorrows_weather_in_la, after is_there_anything_else_that_i_can THEN say it_will_be_sunny_all_day_on_thursday
    support: 55
    probability: 0.5291
    alternatives:
      it_will_be_raining_all_day_on_monday_2: 0.2109
    source: compiled
    evidence:
      - star-332#3
      - star-682#3
      - star-823#3
  - rule: IF customer can_you_compare_tomorrows_weather_in_la, after thank_you_and_goodbye THEN say it_will_be_cloudy_all_day_on_tuesday
    support: 14
    probability: 0.8345
    source: compiled
    evidence:
      - star-3867#3
  - rule: IF customer good_idea THEN say is_there_anything_else_that_i_can
    support: 4
    probability: 0.6667
    alternatives:
      thank_you_and_goodbye: 0.3333
    source: compiled
    evidence:
      - star-298#4
      - star-305#0
      - star-329#3
  - rule: IF customer good_idea, after it_will_be_sunny_all_day_on_sunday_7 THEN say thank_you_and_goodbye
    support: 3
    probability: 0.2581
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.2574
      is_there_anything_else_that_i_can: 0.2024
      it_will_be_sunny_all_day_on_sunday: 0.1309
    source: compiled
    evidence:
      - star-1976#2
      - star-2358#6
  - rule: IF customer okay_thank THEN say thank_you_and_goodbye
    support: 7
    probability: 0.6364
    alternatives:
      is_there_anything_else_that_i_can: 0.3636
    source: compiled
    evidence:
      - star-250#1
      - star-580#4
      - star-1462#5
  - rule: IF customer okay_thank, after it_will_be_cloudy_all_day_on_saturday THEN say is_there_anything_else_that_i_can
    support: 7
    probability: 0.4592
    alternatives:
      thank_you_and_goodbye: 0.4098
      it_will_be_sunny_all_day_on_sunday: 0.1033
    source: compiled
    evidence:
      - star-2194#5
      - star-2677#3
  - rule: IF customer okay_thank, after it_will_be_cloudy_all_day_on_thursday THEN say is_there_anything_else_that_i_can
    support: 5
    probability: 0.5003
    alternatives:
      thank_you_and_goodbye: 0.3689
      it_will_be_sunny_all_day_on_sunday: 0.1167
    source: compiled
    evidence:
      - star-4639#4
      - star-4735#2
  - rule: IF customer show_me_tomorrows_weather_for_detroit THEN say it_will_be_raining_all_day_on_tuesday
    support: 7
    probability: 0.7778
    alternatives:
      it_will_be_sunny_all_day_on_sunday_3: 0.2222
    source: compiled
    evidence:
      - star-2756#0
      - star-2756#3
      - star-2794#3
  - rule: IF customer show_me_tomorrows_weather_for_detroit, after is_there_anything_else_that_i_can THEN say it_will_be_snowing_all_day_on_sunday
    support: 51
    probability: 0.8138
    source: compiled
    evidence:
      - star-2756#3
      - star-2794#3
      - star-3651#3
  - rule: IF customer what_about_friday THEN say it_will_be_sunny_all_day_on_friday_3
    support: 6
    probability: 1.0
    source: compiled
    evidence:
      - star-258#2
      - star-307#5
      - star-627#3
  - rule: IF customer what_about_friday, after it_will_be_cloudy_all_day_on_thursday_2 THEN say it_will_be_partly_cloudy_all_day_3
    support: 8
    probability: 0.6254
    alternatives:
      it_will_be_partly_cloudy_all_day: 0.2051
      is_there_anything_else_that_i_can: 0.1012
    source: compiled
    evidence:
      - star-258#2
  - rule: IF customer what_about_friday, after it_will_be_raining_all_day_on_sunday THEN say it_will_be_raining_all_day_on_sunday_2
    support: 11
    probability: 0.6373
    alternatives:
      it_will_be_partly_cloudy_all_day: 0.1331
    source: compiled
    evidence:
      - star-307#5
  - rule: IF customer what_about_friday, after it_will_be_cloudy_all_day_on_monday THEN say it_will_be_sunny_all_day_on_monday_3
    support: 10
    probability: 0.7541
    source: compiled
    evidence:
      - star-4744#2
  - rule: IF customer what_about_friday, topic opening_2 THEN say it_will_be_sunny_all_day_on_sunday_3
    support: 2
    probability: 0.3315
    alternatives:
      it_will_be_partly_cloudy_all_day: 0.2064
      it_will_be_partly_cloudy_all_day_2: 0.1746
    source: compiled
    evidence:
      - star-1103#2
  - rule: IF customer what_about_tuesday THEN say it_will_be_cloudy_all_day_on_tuesday
    support: 5
    probability: 1.0
    source: compiled
    evidence:
      - star-307#7
      - star-615#2
      - star-621#3
  - rule: IF customer what_about_tuesday, after it_will_be_raining_all_day_on_wednesday THEN say it_will_be_sunny_all_day_on_thursday
    support: 11
    probability: 0.5855
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.1659
      it_will_be_cloudy_all_day_on_wednesday: 0.1062
    source: compiled
    evidence:
      - star-615#2
  - rule: IF customer what_about_tuesday, after for_what_day_would_you_like_the_weather THEN say it_will_be_sunny_all_day_on_friday_3
    support: 23
    probability: 0.6504
    alternatives:
      it_will_be_snowing_all_day_on_tuesday: 0.1789
      it_will_be_partly_cloudy_all_day: 0.112
    source: compiled
    evidence:
      - star-621#3
      - star-2430#1
  - rule: IF customer what_about_tuesday, after it_will_be_raining_all_day_on_tuesday THEN say it_will_be_snowing_all_day_on_wednesday
    support: 10
    probability: 0.6117
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.196
    source: compiled
    evidence:
      - star-1242#2
  - rule: IF customer what_about_tuesday, after it_will_be_sunny_all_day_on_saturday THEN say it_will_be_sunny_all_day_on_sunday_2
    support: 11
    probability: 0.5112
    alternatives:
      it_will_be_raining_all_day_on_tuesday_2: 0.3622
    source: compiled
    evidence:
      - star-3333#2
  - rule: IF customer i_need_to_know_the_weather_tomorrow THEN say for_what_location_would_you_like_the_weather
    support: 3
    probability: 0.375
    alternatives:
      it_will_be_partly_cloudy_all_day_4: 0.375
      is_there_anything_else_that_i_can: 0.25
    source: compiled
    evidence:
      - star-254#2
      - star-283#0
      - star-305#6
  - rule: IF customer i_need_to_know_the_weather_tomorrow, after it_will_be_cloudy_all_day_on_saturday_2 THEN say it_will_be_partly_cloudy_all_day_4
    support: 8
    probability: 0.5173
    alternatives:
      thank_you_and_goodbye: 0.1933
      is_there_anything_else_that_i_can: 0.1473
    source: compiled
    evidence:
      - star-254#2
  - rule: IF customer i_need_to_know_the_weather_tomorrow, after hello_how_can_i_help THEN say for_what_day_would_you_like_the_weather
    support: 14
    probability: 0.7207
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.2219
    source: compiled
    evidence:
      - star-309#1
      - star-327#1
  - rule: IF customer i_need_to_know_the_weather_tomorrow, after it_will_be_raining_all_day_on_sunday THEN say i_am_sorry_i_don_t_quite_understand
    support: 3
    probability: 0.3783
    alternatives:
      it_will_be_sunny_all_day_on_wednesday_3: 0.2875
      is_there_anything_else_that_i_can: 0.1978
    source: compiled
    evidence:
      - star-520#4
      - star-4451#2
  - rule: IF customer i_need_to_know_the_weather_tomorrow, after it_will_be_sunny_all_day_on_tuesday_5 THEN say is_there_anything_else_that_i_can
    support: 3
    probability: 0.3559
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.2493
      it_will_be_sunny_all_day_on_sunday: 0.2458
    source: compiled
    evidence:
      - star-1462#2
  - rule: IF customer i_need_to_know_the_weather_tomorrow, after it_will_be_sunny_all_day_on_sunday THEN say yes_that_will_be_a_great_idea
    support: 2
    probability: 0.5317
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.1872
      is_there_anything_else_that_i_can: 0.1459
    source: compiled
    evidence:
      - star-2934#4
  - rule: IF customer when_will_the_weather_be_bad THEN say it_will_be_cloudy_all_day_on_sunday
    support: 6
    probability: 1.0
    source: compiled
    evidence:
      - star-28#2
      - star-250#2
      - star-278#1
  - rule: IF customer when_will_the_weather_be_bad, after it_will_be_sunny_all_day_on_sunday_4 THEN say it_will_be_snowing_all_day_on_friday
    support: 11
    probability: 0.7762
    source: compiled
    evidence:
      - star-28#2
  - rule: IF customer when_will_the_weather_be_bad, after it_will_be_sunny_all_day_on_monday_4 THEN say it_will_be_sunny_all_day_on_sunday_2
    support: 8
    probability: 0.7131
    source: compiled
    evidence:
      - star-250#2
  - rule: IF customer when_will_the_weather_be_bad, after it_will_be_sunny_all_day_on_thursday_3 THEN say it_will_be_raining_all_day_on_sunday
    support: 6
    probability: 0.4801
    alternatives:
      it_will_be_sunny_all_day_on_tuesday_3: 0.2977
    source: compiled
    evidence:
      - star-823#1
      - star-4548#1
  - rule: IF customer when_will_the_weather_be_bad, after it_will_be_cloudy_all_day_on_thursday_2 THEN say it_will_be_raining_all_day_on_tuesday
    support: 8
    probability: 0.6239
    alternatives:
      for_what_day_would_you_like_the_weather: 0.1797
      is_there_anything_else_that_i_can: 0.1009
    source: compiled
    evidence:
      - star-2918#1
  - rule: IF customer when_will_the_weather_be_bad, after it_will_be_partly_cloudy_all_day THEN say it_will_be_snowing_all_day_on_sunday_3
    support: 10
    probability: 0.7142
    source: compiled
    evidence:
      - star-4645#1
  - rule: IF customer can_you_compare_tomorrows_weather_in_san THEN say it_will_be_cloudy_all_day_on_friday
    support: 10
    probability: 1.0
    source: compiled
    evidence:
      - star-329#4
      - star-1459#3
      - star-1966#3
  - rule: IF customer can_you_compare_tomorrows_weather_in_san, after is_there_anything_else_that_i_can THEN say it_will_be_cloudy_all_day_on_thursday
    support: 54
    probability: 0.8135
    source: compiled
    evidence:
      - star-329#4
      - star-1459#3
      - star-2835#3
  - rule: IF customer can_you_compare_tomorrows_weather_in_san, after it_will_be_sunny_all_day_on_tuesday_4 THEN say it_will_be_raining_all_day_on_tuesday
    support: 12
    probability: 0.8489
    source: compiled
    evidence:
      - star-1966#3
  - rule: IF customer can_you_compare_tomorrows_weather_in_san, after it_will_be_snowing_all_day_on_sunday THEN say it_will_be_partly_cloudy_all_day_5
    support: 13
    probability: 0.7044
    alternatives:
      it_will_be_cloudy_all_day_on_wednesday: 0.2085
    source: compiled
    evidence:
      - star-1999#3
  - rule: IF customer tomorrow_please THEN say it_will_be_cloudy_all_day_on_friday_2
    support: 6
    probability: 1.0
    source: compiled
    evidence:
      - star-51#1
      - star-298#6
      - star-327#3
  - rule: IF customer tomorrow_please, after for_what_location_would_you_like_the_weather THEN say it_will_be_sunny_all_day_on_sunday
    support: 18
    probability: 0.6566
    alternatives:
      for_what_day_would_you_like_the_weather: 0.1714
      i_am_sorry_i_don_t_quite_understand: 0.1009
    source: compiled
    evidence:
      - star-51#1
  - rule: IF customer tomorrow_please, after for_what_day_would_you_like_the_weather THEN say it_will_be_cloudy_all_day_on_saturday
    support: 21
    probability: 0.7674
    alternatives:
      for_what_day_would_you_like_the_weather: 0.1755
    source: compiled
    evidence:
      - star-298#6
      - star-327#3
      - star-1493#1
  - rule: IF customer can_you_compare_the_weather_tomorrow_in_detroit THEN say it_will_be_cloudy_all_day_on_saturday
    support: 5
    probability: 1.0
    source: compiled
    evidence:
      - star-30#3
      - star-278#3
      - star-1137#3
  - rule: IF customer can_you_compare_the_weather_tomorrow_in_detroit, after is_there_anything_else_that_i_can THEN say it_will_be_snowing_all_day_on_friday
    support: 53
    probability: 0.5093
    alternatives:
      unfortunately_there_are_no_forecasts_that_match: 0.196
      it_will_be_cloudy_all_day_on_thursday_2: 0.1611
      thank_you_and_goodbye: 0.103
    source: compiled
    evidence:
      - star-278#3
      - star-4735#3
      - star-4753#3
  - rule: IF customer can_you_compare_the_weather_tomorrow_in_detroit, after it_will_be_sunny_all_day_on_friday THEN say it_will_be_sunny_all_day_on_sunday
    support: 12
    probability: 0.6647
    alternatives:
      it_will_be_cloudy_all_day_on_wednesday: 0.2008
    source: compiled
    evidence:
      - star-3333#4
  - rule: IF customer ok_thanks_and_goodbye THEN say thank_you_and_goodbye
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - star-34#4
      - star-507#5
      - star-1479#4
  - rule: IF customer perfect_thanks_and_bye THEN say thank_you_and_goodbye
    support: 11
    probability: 0.7857
    alternatives:
      is_there_anything_else_that_i_can: 0.2143
    source: compiled
    evidence:
      - star-274#4
      - star-530#4
      - star-723#4
  - rule: IF customer perfect_thanks_and_bye, after it_will_be_partly_cloudy_all_day_6 THEN say is_there_anything_else_that_i_can
    support: 6
    probability: 0.6386
    alternatives:
      thank_you_and_goodbye: 0.2496
    source: compiled
    evidence:
      - star-530#4
  - rule: IF customer perfect_thanks_and_bye, after it_will_be_sunny_all_day_on_sunday THEN say is_there_anything_else_that_i_can
    support: 6
    probability: 0.4426
    alternatives:
      thank_you_and_goodbye: 0.3749
      it_will_be_sunny_all_day_on_sunday: 0.1393
    source: compiled
    evidence:
      - star-4823#2
  - rule: IF customer what_about_wednesday THEN say it_will_be_snowing_all_day_on_sunday_3
    support: 10
    probability: 0.7692
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.2308
    source: compiled
    evidence:
      - star-30#2
      - star-307#8
      - star-507#1
  - rule: IF customer what_about_wednesday, after it_will_be_cloudy_all_day_on_tuesday THEN say it_will_be_cloudy_all_day_on_tuesday
    support: 14
    probability: 0.7775
    source: compiled
    evidence:
      - star-307#8
  - rule: IF customer what_about_wednesday, after it_will_be_partly_cloudy_all_day_5 THEN say it_will_be_sunny_all_day_on_friday
    support: 11
    probability: 0.702
    alternatives:
      thank_you_and_goodbye: 0.1248
    source: compiled
    evidence:
      - star-507#1
  - rule: IF customer what_about_wednesday, after it_will_be_sunny_all_day_on_thursday THEN say it_will_be_sunny_all_day_on_tuesday
    support: 14
    probability: 0.7649
    source: compiled
    evidence:
      - star-615#3
  - rule: IF customer what_about_wednesday, after it_will_be_raining_all_day_on_wednesday THEN say it_will_be_sunny_all_day_on_tuesday
    support: 16
    probability: 0.6118
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.2865
    source: compiled
    evidence:
      - star-1105#3
  - rule: IF customer what_about_wednesday, after it_will_be_snowing_all_day_on_wednesday THEN say it_will_be_sunny_all_day_on_wednesday_3
    support: 11
    probability: 0.6858
    source: compiled
    evidence:
      - star-1242#3
  - rule: IF customer what_about_wednesday, after it_will_be_sunny_all_day_on_wednesday THEN say i_am_sorry_i_don_t_quite_understand
    support: 3
    probability: 0.5492
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.2907
    source: compiled
    evidence:
      - star-1286#2
  - rule: IF customer what_about_wednesday, after i_am_sorry_i_don_t_quite_understand THEN say it_will_be_sunny_all_day_on_saturday
    support: 27
    probability: 0.5894
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.347
    source: compiled
    evidence:
      - star-1516#3
  - rule: IF customer what_about_wednesday, after it_will_be_sunny_all_day_on_tuesday_5 THEN say i_am_sorry_i_don_t_quite_understand
    support: 3
    probability: 0.5436
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.3765
    source: compiled
    evidence:
      - star-2131#4
  - rule: IF customer what_about_wednesday, after it_will_be_sunny_all_day_on_friday_2 THEN say it_will_be_sunny_all_day_on_monday_3
    support: 13
    probability: 0.6981
    alternatives:
      thank_you_and_goodbye: 0.1018
    source: compiled
    evidence:
      - star-2524#6
  - rule: IF customer what_about_wednesday, after unfortunately_there_are_no_forecasts_that_match THEN say i_am_sorry_i_don_t_quite_understand
    support: 3
    probability: 0.5302
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.2787
    source: compiled
    evidence:
      - star-3805#5
  - rule: IF customer what_about_wednesday, after it_will_be_snowing_all_day_on_sunday_2 THEN say it_will_be_partly_cloudy_all_day_4
    support: 12
    probability: 0.7688
    source: compiled
    evidence:
      - star-3847#3
  - rule: IF customer hey_can_you_get_me_the_weather_forecast THEN say hello_how_can_i_help
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - star-55#0
      - star-2495#0
      - star-3744#2
  - rule: IF customer hey_can_you_get_me_the_weather_forecast, after it_will_be_sunny_all_day_on_tuesday THEN say i_am_sorry_i_don_t_quite_understand
    support: 2
    probability: 0.4887
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.1888
    source: compiled
    evidence:
      - star-3774#2
  - rule: IF customer i_want_tomorrows_weather_in_san_fran THEN say it_will_be_partly_cloudy_all_day_3
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - star-2623#0
      - star-3333#0
      - star-3766#0
  - rule: IF customer alright_when_will_it_rain THEN say it_will_be_partly_cloudy_all_day_5
    support: 8
    probability: 0.6667
    alternatives:
      is_there_anything_else_that_i_can: 0.1667
      it_will_be_raining_all_day_on_tuesday_2: 0.1667
    source: compiled
    evidence:
      - star-252#3
      - star-507#0
      - star-534#3
  - rule: IF customer alright_when_will_it_rain, after it_will_be_cloudy_all_day_on_monday THEN say it_will_be_cloudy_all_day_on_monday
    support: 12
    probability: 0.6289
    alternatives:
      is_there_anything_else_that_i_can: 0.238
    source: compiled
    evidence:
      - star-252#3
  - rule: IF customer alright_when_will_it_rain, after it_will_be_sunny_all_day_on_sunday THEN say it_will_be_cloudy_all_day_on_thursday
    support: 14
    probability: 0.6398
    alternatives:
      is_there_anything_else_that_i_can: 0.1882
      i_am_sorry_i_don_t_quite_understand: 0.1011
    source: compiled
    evidence:
      - star-534#3
      - star-4735#1
  - rule: IF customer alright_when_will_it_rain, after it_will_be_raining_all_day_on_tuesday_2 THEN say it_will_be_raining_all_day_on_tuesday_2
    support: 2
    probability: 0.5931
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.2383
      is_there_anything_else_that_i_can: 0.106
    source: compiled
    evidence:
      - star-682#1
  - rule: IF customer alright_when_will_it_rain, after it_will_be_sunny_all_day_on_saturday THEN say it_will_be_raining_all_day_on_tuesday_2
    support: 2
    probability: 0.4706
    alternatives:
      it_will_be_partly_cloudy_all_day_5: 0.408
    source: compiled
    evidence:
      - star-2358#2
      - star-2869#4
  - rule: IF customer alright_when_will_it_rain, after it_will_be_cloudy_all_day_on_saturday THEN say it_will_be_raining_all_day_on_tuesday
    support: 11
    probability: 0.5178
    alternatives:
      is_there_anything_else_that_i_can: 0.2792
    source: compiled
    evidence:
      - star-2968#2
  - rule: IF customer alright_when_will_it_rain, after it_will_be_sunny_all_day_on_sunday_6 THEN say it_will_be_sunny_all_day_on_wednesday
    support: 9
    probability: 0.4381
    alternatives:
      is_there_anything_else_that_i_can: 0.1911
      i_am_sorry_i_don_t_quite_understand: 0.1798
      for_what_day_would_you_like_the_weather: 0.1165
    source: compiled
    evidence:
      - star-2968#4
  - rule: IF customer alright_when_will_it_rain, after it_will_be_sunny_all_day_on_friday_3 THEN say it_will_be_raining_all_day_on_sunday
    support: 12
    probability: 0.6473
    alternatives:
      is_there_anything_else_that_i_can: 0.179
    source: compiled
    evidence:
      - star-4451#1
  - rule: IF customer alright_when_will_it_rain, topic opening_3 THEN say it_will_be_raining_all_day_on_tuesday_2
    support: 3
    probability: 0.8063
    alternatives:
      is_there_anything_else_that_i_can: 0.1073
    source: compiled
    evidence:
      - star-682#1
      - star-2869#4
  - rule: IF customer hi_what_s_the_weather_like_tomorrow_sat THEN say it_will_be_partly_cloudy_all_day_3
    support: 6
    probability: 0.6667
    alternatives:
      it_will_be_snowing_all_day_on_tuesday: 0.3333
    source: compiled
    evidence:
      - star-278#0
      - star-529#3
      - star-621#2
  - rule: IF customer hi_what_s_the_weather_like_tomorrow_sat, after it_will_be_sunny_all_day_on_sunday_7 THEN say it_will_be_snowing_all_day_on_tuesday
    support: 3
    probability: 0.4278
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.3867
    source: compiled
    evidence:
      - star-529#3
  - rule: IF customer hi_what_s_the_weather_like_tomorrow_sat, after for_what_day_would_you_like_the_weather THEN say it_will_be_sunny_all_day_on_sunday_4
    support: 24
    probability: 0.6334
    alternatives:
      it_will_be_cloudy_all_day_on_wednesday: 0.2101
      for_what_day_would_you_like_the_weather: 0.1179
    source: compiled
    evidence:
      - star-2940#1
  - rule: IF customer detroit_please THEN say it_will_be_partly_cloudy_all_day_6
    support: 5
    probability: 1.0
    source: compiled
    evidence:
      - star-305#2
      - star-520#2
      - star-1105#1
  - rule: IF customer detroit_please, after for_what_location_would_you_like_the_weather THEN say it_will_be_raining_all_day_on_wednesday
    support: 15
    probability: 0.6871
    alternatives:
      for_what_day_would_you_like_the_weather: 0.2345
    source: compiled
    evidence:
      - star-305#2
      - star-1105#1
      - star-3657#2
  - rule: IF customer detroit_please, after for_what_day_would_you_like_the_weather THEN say it_will_be_sunny_all_day_on_sunday_8
    support: 23
    probability: 0.7589
    alternatives:
      for_what_day_would_you_like_the_weather: 0.1653
    source: compiled
    evidence:
      - star-520#2
  - rule: IF customer i_need_the_weather_forecast_for_monday THEN say it_will_be_raining_all_day_on_tuesday
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - star-1930#1
      - star-1930#4
      - star-2464#0
  - rule: IF customer i_need_the_weather_forecast_for_monday, after hello_how_can_i_help THEN say it_will_be_sunny_all_day_on_tuesday
    support: 31
    probability: 0.4236
    alternatives:
      it_will_be_partly_cloudy_all_day_7: 0.2551
      it_will_be_sunny_all_day_on_sunday_3: 0.2295
    source: compiled
    evidence:
      - star-1930#1
      - star-2839#1
      - star-3013#1
  - rule: IF customer i_need_the_weather_forecast_for_monday, after is_there_anything_else_that_i_can THEN say it_will_be_sunny_all_day_on_friday_3
    support: 51
    probability: 0.6628
    alternatives:
      thank_you_and_goodbye: 0.1885
    source: compiled
    evidence:
      - star-1930#4
  - rule: IF customer what_would_the_weather_be_like_in_los THEN say it_will_be_cloudy_all_day_on_friday
    support: 13
    probability: 0.8125
    alternatives:
      it_will_be_sunny_all_day_on_wednesday_2: 0.1875
    source: compiled
    evidence:
      - star-323#3
      - star-644#2
      - star-659#4
  - rule: IF customer what_would_the_weather_be_like_in_los, after it_will_be_partly_cloudy_all_day THEN say it_will_be_snowing_all_day_on_sunday_2
    support: 17
    probability: 0.8228
    source: compiled
    evidence:
      - star-644#2
  - rule: IF customer what_would_the_weather_be_like_in_los, after is_there_anything_else_that_i_can THEN say it_will_be_cloudy_all_day_on_thursday
    support: 61
    probability: 0.7448
    alternatives:
      it_will_be_cloudy_all_day_on_wednesday: 0.1578
    source: compiled
    evidence:
      - star-659#4
  - rule: IF customer what_would_the_weather_be_like_in_los, after it_will_be_cloudy_all_day_on_saturday THEN say it_will_be_cloudy_all_day_on_monday
    support: 16
    probability: 0.7869
    source: compiled
    evidence:
      - star-2225#3
  - rule: IF customer what_would_the_weather_be_like_in_los, after it_will_be_partly_cloudy_all_day_5 THEN say it_will_be_sunny_all_day_on_sunday_4
    support: 14
    probability: 0.7812
    alternatives:
      thank_you_and_goodbye: 0.1132
    source: compiled
    evidence:
      - star-2358#3
  - rule: IF customer what_would_the_weather_be_like_in_los, after it_will_be_sunny_all_day_on_wednesday_3 THEN say it_will_be_sunny_all_day_on_tuesday_2
    support: 14
    probability: 0.5938
    alternatives:
      it_will_be_cloudy_all_day_on_wednesday: 0.2927
    source: compiled
    evidence:
      - star-3657#3
  - rule: IF customer what_would_the_weather_be_like_in_los, after i_am_sorry_i_don_t_quite_understand THEN say it_will_be_partly_cloudy_all_day_4
    support: 30
    probability: 0.9154
    source: compiled
    evidence:
      - star-3832#3
  - rule: IF customer what_would_the_weather_be_like_in_los, after it_will_be_sunny_all_day_on_sunday THEN say it_will_be_sunny_all_day_on_sunday_6
    support: 20
    probability: 0.8596
    source: compiled
    evidence:
      - star-4829#1
  - rule: IF customer thanks_have_a_great_day THEN say is_there_anything_else_that_i_can
    support: 11
    probability: 0.5789
    alternatives:
      thank_you_and_goodbye: 0.2105
      i_am_sorry_i_don_t_quite_understand: 0.1053
      it_will_be_cloudy_all_day_on_saturday: 0.1053
    source: compiled
    evidence:
      - star-723#2
      - star-888#4
      - star-1387#2
  - rule: IF customer thanks_have_a_great_day, after it_will_be_cloudy_all_day_on_saturday_2 THEN say thank_you_and_goodbye
    support: 6
    probability: 0.2938
    alternatives:
      unfortunately_there_are_no_forecasts_that_match: 0.2908
      is_there_anything_else_that_i_can: 0.2586
      it_will_be_sunny_all_day_on_sunday: 0.1381
    source: compiled
    evidence:
      - star-888#4
      - star-4811#2
  - rule: IF customer thanks_have_a_great_day, after i_am_sorry_i_don_t_quite_understand THEN say i_am_sorry_i_don_t_quite_understand
    support: 4
    probability: 0.3648
    alternatives:
      is_there_anything_else_that_i_can: 0.2433
      it_will_be_sunny_all_day_on_sunday: 0.1997
      unfortunately_there_are_no_forecasts_that_match: 0.1219
    source: compiled
    evidence:
      - star-4688#3
  - rule: IF customer oh_wow_what_about_in_chicago THEN say it_will_be_cloudy_all_day_on_saturday_2
    support: 3
    probability: 0.6
    alternatives:
      is_there_anything_else_that_i_can: 0.4
    source: compiled
    evidence:
      - star-309#3
      - star-888#3
      - star-916#2
  - rule: IF customer oh_wow_what_about_in_chicago, after it_will_be_sunny_all_day_on_sunday_5 THEN say it_will_be_sunny_all_day_on_sunday_2
    support: 6
    probability: 0.5303
    alternatives:
      is_there_anything_else_that_i_can: 0.3214
      thank_you_and_goodbye: 0.1125
    source: compiled
    evidence:
      - star-309#3
  - rule: IF customer oh_wow_what_about_in_chicago, after it_will_be_sunny_all_day_on_sunday THEN say it_will_be_sunny_all_day_on_sunday
    support: 10
    probability: 0.5381
    alternatives:
      is_there_anything_else_that_i_can: 0.3485
    source: compiled
    evidence:
      - star-2934#3
  - rule: IF customer oh_wow_what_about_in_chicago, after it_will_be_sunny_all_day_on_thursday_3 THEN say is_there_anything_else_that_i_can
    support: 3
    probability: 0.5243
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.3066
    source: compiled
    evidence:
      - star-4705#2
  - rule: IF customer i_want_to_know_the_weather_in_detroit THEN say it_will_be_cloudy_all_day_on_saturday
    support: 5
    probability: 0.3125
    alternatives:
      for_what_day_would_you_like_the_weather: 0.25
      is_there_anything_else_that_i_can: 0.1875
      i_am_sorry_i_don_t_quite_understand: 0.125
    source: compiled
    evidence:
      - star-4#1
      - star-25#0
      - star-303#2
  - rule: IF customer i_want_to_know_the_weather_in_detroit, after hello_how_can_i_help THEN say for_what_location_would_you_like_the_weather
    support: 15
    probability: 0.5741
    alternatives:
      it_will_be_sunny_all_day_on_tuesday_3: 0.1796
      it_will_be_sunny_all_day_on_sunday: 0.1779
    source: compiled
    evidence:
      - star-4#1
      - star-2997#1
      - star-4791#1
  - rule: IF customer i_want_to_know_the_weather_in_detroit, after it_will_be_sunny_all_day_on_sunday_4 THEN say it_will_be_sunny_all_day_on_sunday
    support: 10
    probability: 0.4992
    alternatives:
      is_there_anything_else_that_i_can: 0.309
    source: compiled
    evidence:
      - star-303#2
  - rule: IF customer i_want_to_know_the_weather_in_detroit, after it_will_be_cloudy_all_day_on_sunday THEN say is_there_anything_else_that_i_can
    support: 8
    probability: 0.6005
    alternatives:
      it_will_be_partly_cloudy_all_day_5: 0.256
    source: compiled
    evidence:
      - star-523#2
      - star-1462#4
      - star-1930#3
  - rule: IF customer i_want_to_know_the_weather_in_detroit, after it_will_be_partly_cloudy_all_day THEN say i_am_sorry_i_don_t_quite_understand
    support: 2
    probability: 0.3084
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.2689
      is_there_anything_else_that_i_can: 0.2318
    source: compiled
    evidence:
      - star-1165#2
  - rule: IF customer i_want_to_know_the_weather_in_detroit, topic opening THEN say for_what_day_would_you_like_the_weather
    support: 5
    probability: 0.1314
    alternatives:
      for_what_location_would_you_like_the_weather: 0.1221
    source: compiled
    evidence:
      - star-4#1
      - star-1930#3
      - star-2061#3
  - rule: IF customer i_want_to_know_the_weather_in_detroit, topic opening_2 THEN say it_will_be_sunny_all_day_on_sunday_3
    support: 3
    probability: 0.1965
    alternatives:
      it_will_be_partly_cloudy_all_day: 0.1542
      it_will_be_partly_cloudy_all_day_2: 0.1448
      is_there_anything_else_that_i_can: 0.1246
    source: compiled
    evidence:
      - star-1165#2
      - star-4753#1
  - rule: IF customer could_you_compare_the_weather_in_chicago THEN say it_will_be_cloudy_all_day_on_friday
    support: 7
    probability: 1.0
    source: compiled
    evidence:
      - star-819#4
      - star-1462#3
      - star-1976#3
  - rule: IF customer could_you_compare_the_weather_in_chicago, after is_there_anything_else_that_i_can THEN say it_will_be_cloudy_all_day_on_sunday
    support: 53
    probability: 0.7758
    alternatives:
      thank_you_and_goodbye: 0.1017
    source: compiled
    evidence:
      - star-1462#3
      - star-3677#3
      - star-4639#3
  - rule: IF customer could_you_compare_the_weather_in_chicago, after thank_you_and_goodbye THEN say it_will_be_cloudy_all_day_on_tuesday
    support: 10
    probability: 0.8341
    source: compiled
    evidence:
      - star-2540#3
  - rule: IF customer could_you_compare_the_weather_in_chicago, after it_will_be_sunny_all_day_on_monday THEN say it_will_be_cloudy_all_day_on_saturday_2
    support: 10
    probability: 0.5046
    alternatives:
      is_there_anything_else_that_i_can: 0.1873
      i_am_sorry_i_don_t_quite_understand: 0.1611
      it_will_be_cloudy_all_day_on_wednesday: 0.1031
    source: compiled
    evidence:
      - star-2771#3
  - rule: IF customer how_does_tomorrow_s_weather_compare_to_san THEN say it_will_be_sunny_all_day_on_sunday_7
    support: 7
    probability: 1.0
    source: compiled
    evidence:
      - star-2358#5
      - star-2975#3
      - star-3288#3
  - rule: IF customer how_does_tomorrow_s_weather_compare_to_san, after it_will_be_cloudy_all_day_on_friday_2 THEN say it_will_be_raining_all_day_on_sunday_2
    support: 10
    probability: 0.7723
    source: compiled
    evidence:
      - star-2975#3
  - rule: IF customer how_does_tomorrow_s_weather_compare_to_san, after is_there_anything_else_that_i_can THEN say it_will_be_sunny_all_day_on_monday
    support: 54
    probability: 0.7066
    alternatives:
      it_will_be_sunny_all_day_on_tuesday_4: 0.1467
      thank_you_and_goodbye: 0.1031
    source: compiled
    evidence:
      - star-3592#3
      - star-3668#3
      - star-4539#3
  - rule: IF customer what_will_the_weather_be_there_on_thursday THEN say it_will_be_raining_all_day_on_sunday
    support: 4
    probability: 0.5714
    alternatives:
      it_will_be_cloudy_all_day_on_thursday_2: 0.4286
    source: compiled
    evidence:
      - star-55#3
      - star-258#3
      - star-2826#3
  - rule: IF customer what_will_the_weather_be_there_on_thursday, after it_will_be_sunny_all_day_on_saturday THEN say it_will_be_snowing_all_day_on_tuesday_2
    support: 10
    probability: 0.7293
    source: compiled
    evidence:
      - star-55#3
  - rule: IF customer what_will_the_weather_be_there_on_thursday, after it_will_be_partly_cloudy_all_day_2 THEN say it_will_be_snowing_all_day_on_tuesday
    support: 3
    probability: 0.3873
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.3068
      it_will_be_partly_cloudy_all_day: 0.2401
    source: compiled
    evidence:
      - star-3563#3
  - rule: IF customer what_will_the_weather_be_there_on_thursday, after it_will_be_sunny_all_day_on_friday_2 THEN say it_will_be_cloudy_all_day_on_thursday_2
    support: 3
    probability: 0.4247
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.3455
      thank_you_and_goodbye: 0.1138
    source: compiled
    evidence:
      - star-4864#2
  - rule: IF customer hello_what_is_the_weather_going THEN say it_will_be_cloudy_all_day_on_friday
    support: 4
    probability: 0.6667
    alternatives:
      it_will_be_snowing_all_day_on_tuesday: 0.3333
    source: compiled
    evidence:
      - star-580#3
      - star-916#4
      - star-1462#0
  - rule: IF customer hello_what_is_the_weather_going, after is_there_anything_else_that_i_can THEN say it_will_be_snowing_all_day_on_tuesday_2
    support: 52
    probability: 0.4649
    alternatives:
      it_will_be_raining_all_day_on_monday_2: 0.2496
      it_will_be_cloudy_all_day_on_wednesday: 0.1527
      thank_you_and_goodbye: 0.1034
    source: compiled
    evidence:
      - star-580#3
  - rule: IF customer omg_pittsburgh_rules_ok_thats_it_for_now THEN say is_there_anything_else_that_i_can
    support: 2
    probability: 0.5
    alternatives:
      thank_you_and_goodbye: 0.5
    source: compiled
    evidence:
      - star-278#4
      - star-529#4
      - star-644#4
  - rule: IF customer damn_it_thank_you_for_your_help THEN say thank_you_and_goodbye
    support: 6
    probability: 0.5455
    alternatives:
      is_there_anything_else_that_i_can: 0.4545
    source: compiled
    evidence:
      - star-848#4
      - star-916#5
      - star-1105#0
  - rule: IF customer damn_it_thank_you_for_your_help, after it_will_be_snowing_all_day_on_saturday THEN say is_there_anything_else_that_i_can
    support: 6
    probability: 0.5495
    alternatives:
      thank_you_and_goodbye: 0.3181
    source: compiled
    evidence:
      - star-848#4
  - rule: IF customer damn_it_thank_you_for_your_help, after it_will_be_snowing_all_day_on_sunday_2 THEN say is_there_anything_else_that_i_can
    support: 6
    probability: 0.5508
    alternatives:
      thank_you_and_goodbye: 0.3189
      it_will_be_sunny_all_day_on_sunday: 0.1054
    source: compiled
    evidence:
      - star-1105#5
  - rule: IF customer damn_it_thank_you_for_your_help, after it_will_be_sunny_all_day_on_monday THEN say is_there_anything_else_that_i_can
    support: 8
    probability: 0.5773
    alternatives:
      thank_you_and_goodbye: 0.303
    source: compiled
    evidence:
      - star-2370#4
  - rule: IF customer damn_it_thank_you_for_your_help, after it_will_be_snowing_all_day_on_wednesday THEN say is_there_anything_else_that_i_can
    support: 5
    probability: 0.4229
    alternatives:
      thank_you_and_goodbye: 0.3688
    source: compiled
    evidence:
      - star-3701#1
  - rule: IF customer thank_you_very_much THEN say is_there_anything_else_that_i_can
    support: 3
    probability: 0.5
    alternatives:
      thank_you_and_goodbye: 0.5
    source: compiled
    evidence:
      - star-497#4
      - star-523#4
      - star-526#5
  - rule: IF customer thank_you_very_much, after it_will_be_sunny_all_day_on_wednesday_2 THEN say thank_you_and_goodbye
    support: 4
    probability: 0.5144
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.1602
      is_there_anything_else_that_i_can: 0.1125
    source: compiled
    evidence:
      - star-523#4
  - rule: IF customer thank_you_very_much, after is_there_anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 41
    probability: 0.6423
    alternatives:
      you_re_welcome_have_a_good_day_goodbye: 0.1565
      it_will_be_sunny_all_day_on_sunday: 0.1415
    source: compiled
    evidence:
      - star-1105#6
  - rule: IF customer no_thank_you_have_a_nice_day THEN say thank_you_and_goodbye
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - star-501#5
      - star-1299#7
      - star-1386#2
  - rule: IF customer no_thank_you_have_a_nice_day, after it_will_be_cloudy_all_day_on_saturday THEN say is_there_anything_else_that_i_can
    support: 4
    probability: 0.384
    alternatives:
      thank_you_and_goodbye: 0.3453
      it_will_be_sunny_all_day_on_sunday: 0.1557
    source: compiled
    evidence:
      - star-501#5
  - rule: IF customer oh_my_god_that_s_awful_can THEN say it_will_be_raining_all_day_on_wednesday
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - star-534#2
      - star-1082#1
      - star-1516#1
  - rule: IF customer oh_my_god_that_s_awful_can, after it_will_be_raining_all_day_on_sunday THEN say it_will_be_sunny_all_day_on_sunday
    support: 8
    probability: 0.4914
    alternatives:
      is_there_anything_else_that_i_can: 0.2423
      thank_you_and_goodbye: 0.1331
    source: compiled
    evidence:
      - star-534#2
  - rule: IF customer oh_my_god_that_s_awful_can, after it_will_be_sunny_all_day_on_tuesday THEN say it_will_be_snowing_all_day_on_saturday
    support: 2
    probability: 0.4884
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.2161
      thank_you_and_goodbye: 0.1295
    source: compiled
    evidence:
      - star-1516#1
  - rule: IF customer oh_my_god_that_s_awful_can, after it_will_be_partly_cloudy_all_day_2 THEN say it_will_be_sunny_all_day_on_friday
    support: 6
    probability: 0.5811
    alternatives:
      is_there_anything_else_that_i_can: 0.1398
    source: compiled
    evidence:
      - star-3633#3
  - rule: IF customer oh_my_god_that_s_awful_can, after it_will_be_cloudy_all_day_on_sunday THEN say is_there_anything_else_that_i_can
    support: 7
    probability: 0.4276
    alternatives:
      it_will_be_sunny_all_day_on_tuesday_4: 0.245
      it_will_be_sunny_all_day_on_sunday: 0.2149
      thank_you_and_goodbye: 0.1125
    source: compiled
    evidence:
      - star-3668#2
  - rule: IF customer los_angeles_on_friday_please THEN say it_will_be_cloudy_all_day_on_friday_2
    support: 5
    probability: 1.0
    source: compiled
    evidence:
      - star-325#1
      - star-327#4
      - star-659#2
  - rule: IF customer los_angeles_on_friday_please, after it_will_be_sunny_all_day_on_friday_3 THEN say it_will_be_sunny_all_day_on_sunday_5
    support: 9
    probability: 0.63
    alternatives:
      it_will_be_cloudy_all_day_on_wednesday: 0.1478
      thank_you_and_goodbye: 0.1089
    source: compiled
    evidence:
      - star-325#1
  - rule: IF customer los_angeles_on_friday_please, after for_what_day_would_you_like_the_weather THEN say it_will_be_sunny_all_day_on_sunday_8
    support: 23
    probability: 0.6565
    alternatives:
      it_will_be_sunny_all_day_on_sunday_3: 0.1966
    source: compiled
    evidence:
      - star-327#4
      - star-4798#1
  - rule: IF customer los_angeles_on_friday_please, after it_will_be_cloudy_all_day_on_sunday THEN say it_will_be_sunny_all_day_on_sunday_2
    support: 7
    probability: 0.4433
    alternatives:
      it_will_be_sunny_all_day_on_tuesday_4: 0.2904
      is_there_anything_else_that_i_can: 0.159
    source: compiled
    evidence:
      - star-659#2
  - rule: IF customer los_angeles_on_friday_please, after it_will_be_sunny_all_day_on_saturday THEN say it_will_be_sunny_all_day_on_thursday_3
    support: 11
    probability: 0.5654
    alternatives:
      it_will_be_snowing_all_day_on_saturday: 0.3081
    source: compiled
    evidence:
      - star-848#3
      - star-4802#4
  - rule: IF customer when_is_the_weather_supposed_to_be_nice THEN say it_will_be_raining_all_day_on_sunday
    support: 3
    probability: 0.6
    alternatives:
      is_there_anything_else_that_i_can: 0.4
    source: compiled
    evidence:
      - star-298#3
      - star-819#2
      - star-1082#2
  - rule: IF customer when_is_the_weather_supposed_to_be_nice, after it_will_be_raining_all_day_on_wednesday THEN say it_will_be_sunny_all_day_on_sunday_6
    support: 9
    probability: 0.508
    alternatives:
      is_there_anything_else_that_i_can: 0.3715
    source: compiled
    evidence:
      - star-1082#2
      - star-4859#1
  - rule: IF customer when_is_the_weather_supposed_to_be_nice, after hello_how_can_i_help THEN say it_will_be_sunny_all_day_on_tuesday_2
    support: 31
    probability: 0.7402
    alternatives:
      for_what_day_would_you_like_the_weather: 0.1169
    source: compiled
    evidence:
      - star-4843#1
  - rule: IF customer thanks_thats_everything THEN say thank_you_and_goodbye
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - star-1516#5
      - star-2794#4
      - star-3867#4
  - rule: IF unknown THEN say is_there_anything_else_that_i_can
    support: 16
    probability: 0.4706
    alternatives:
      it_will_be_raining_all_day_on_sunday: 0.1765
    source: compiled
    evidence:
      - star-55#4
      - star-56#2
      - star-276#1
  - rule: IF unknown, after it_will_be_sunny_all_day_on_monday_2 THEN say yes_that_will_be_a_great_idea
    support: 2
    probability: 0.3313
    alternatives:
      wait: 0.2799
      is_there_anything_else_that_i_can: 0.1831
    source: compiled
    evidence:
      - star-56#2
      - star-325#4
  - rule: IF unknown, after for_what_day_would_you_like_the_weather THEN say it_will_be_raining_all_day_on_sunday
    support: 21
    probability: 0.6341
    alternatives:
      it_will_be_cloudy_all_day_on_wednesday: 0.1349
    source: compiled
    evidence:
      - star-276#1
      - star-307#4
      - star-1105#2
  - rule: IF unknown, after it_will_be_snowing_all_day_on_sunday THEN say yes_that_will_be_a_great_idea
    support: 2
    probability: 0.4406
    alternatives:
      it_will_be_cloudy_all_day_on_wednesday: 0.1881
      it_will_be_sunny_all_day_on_sunday: 0.1423
      is_there_anything_else_that_i_can: 0.1029
    source: compiled
    evidence:
      - star-285#3
  - rule: IF unknown, after for_what_location_would_you_like_the_weather THEN say it_will_be_cloudy_all_day_on_thursday_2
    support: 5
    probability: 0.4044
    alternatives:
      it_will_be_sunny_all_day_on_sunday: 0.245
      i_am_sorry_i_don_t_quite_understand: 0.1595
    source: compiled
    evidence:
      - star-2115#2
      - star-2595#1
      - star-4791#2
  - rule: IF customer what_s_it_gonna_be_like_tomorrow, after i_am_sorry_i_don_t_quite_understand THEN say it_will_be_cloudy_all_day_on_friday
    support: 18
    probability: 0.6488
    alternatives:
      it_will_be_partly_cloudy_all_day: 0.1411
    source: compiled
    evidence:
      - star-4451#3
