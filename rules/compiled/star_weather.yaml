# star-weather: compiled by cuecard from build/star_weather.jsonl (222 interactions, 1099 turns).
# 3 topics (opening, opening_3, opening_2), 23 customer acts, 17 agent acts, 33 rules.
# Below: the topics (what moves the state to each: its triggers and words), the rules (those without a
# topic, then each topic's), and the acts (what each says, its size, examples).
# `cuecard show FILE` prints the rules as a table; `cuecard show FILE --action ACT` one act.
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
    interactions: 222
    turns: 1099
    customer_acts: 23
    agent_acts: 29
    customer_clustered: 0.9227
    agent_clustered: 0.9753
    topics: 3
    rules: 33
matcher:
  threshold: 0.2
  keyword_weight: 0.5
  prune: 0.2
  word_threshold: 0.25
topics:
  opening:
    actions:
      - hello_how_can_i_help
      - what_would_you_like_the_weather_forecast
      - will_all_day_temperatures_of_around_5_degrees
      - will_all_day_new_york_city
      - hello
      - want_to_know_the_weather_tuesday
      - hi
      - what_will_the_weather_be_there_on_thursday
    triggers:
      - hello
      - hello_how_can_i_help
      - what_would_you_like_the_weather_forecast
      - will_all_day_new_york_city
      - will_all_day_temperatures_of_around_5_degrees
  opening_3:
    actions:
      - will_all_day_new_york_city_tuesday
    triggers:
      - will_all_day_new_york_city_tuesday
  opening_2:
    actions:
      - will_all_day_temperatures_of_around_21
      - will_all_day_temperatures_of_around_11
    triggers:
      - will_all_day_temperatures_of_around_21
      - will_all_day_temperatures_of_around_11
rules:
  # whatever the topic
  - rule: IF customer what_the_weather THEN say will_all_day_temperatures_of_around_21
    support: 160
    probability: 0.6695
    alternatives: {will_all_day_temperatures_of_around_26: 0.1213}
    source: compiled
    evidence: [star-25#3, star-28#1, star-28#3]
  - rule: IF customer what_the_weather, after will_all_day_temperatures_of_around_11 THEN say will_all_day_temperatures_of_around_11
    support: 164
    probability: 0.8036
    source: compiled
    evidence: [star-3974#1, star-4746#1]
  - rule: IF customer when_will_it_be_nice THEN say will_all_day_temperatures_of_around_21
    support: 119
    probability: 0.7256
    source: compiled
    evidence: [star-25#1, star-28#2, star-30#1]
  - rule: IF customer weather THEN say will_all_day_temperatures_of_around_21
    support: 73
    probability: 0.553
    alternatives: {will_all_day_temperatures_of_around_0_degrees: 0.2348}
    source: compiled
    evidence: [star-28#4, star-30#3, star-51#1]
  - rule: IF customer thanks THEN say anything_else_that_i_can
    support: 54
    probability: 0.5567
    alternatives: {thank_you_and_goodbye: 0.3711}
    source: compiled
    evidence: [star-4#2, star-25#2, star-252#4]
  - rule: IF customer thanks, after anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 69
    probability: 0.9206
    source: compiled
    evidence: [star-916#5, star-1105#6, star-1761#5]
  - rule: IF customer thanks, after will_be_partly_cloudy_all_day_temperatures THEN say thank_you_and_goodbye
    support: 38
    probability: 0.8082
    alternatives: {anything_else_that_i_can: 0.1501}
    source: compiled
    evidence: [star-1999#4, star-2623#4]
  - rule: IF customer weather_be_like_tomorrow THEN say will_all_day_temperatures_of_around_21
    support: 50
    probability: 0.6173
    alternatives: {will_all_day_on_monday_in_chicago: 0.1728}
    source: compiled
    evidence: [star-34#3, star-55#0, star-261#1]
  - rule: IF customer thanks_2 THEN say thank_you_and_goodbye
    support: 30
    probability: 0.75
    alternatives: {anything_else_that_i_can: 0.125}
    source: compiled
    evidence: [star-4#3, star-34#4, star-55#5]
  - rule: IF customer hello THEN say hello_how_can_i_help
    support: 36
    probability: 0.878
    alternatives: {what_would_you_like_the_weather_forecast: 0.122}
    source: compiled
    evidence: [star-4#0, star-28#0, star-34#0]
  - rule: IF customer thanks_3 THEN say thank_you_and_goodbye
    support: 37
    probability: 0.7872
    alternatives: {anything_else_that_i_can: 0.2128}
    source: compiled
    evidence: [star-30#6, star-281#4, star-281#5]
  - rule: IF customer thanks_3, after will_all_day_temperatures_of_around_5_degrees THEN say anything_else_that_i_can
    support: 11
    probability: 0.627
    alternatives: {thank_you_and_goodbye: 0.2947}
    source: compiled
    evidence: [star-4137#2, star-4791#3]
  - rule: IF customer thanks_good_day THEN say thank_you_and_goodbye
    support: 15
    probability: 0.7143
    alternatives: {anything_else_that_i_can: 0.1429, will_all_day_temperatures_of_around_21: 0.1429}
    source: compiled
    evidence: [star-25#4, star-254#4, star-276#4]
  - rule: IF customer hi THEN say hello_how_can_i_help
    support: 12
    probability: 1.0
    source: compiled
    evidence: [star-309#0, star-520#0, star-529#0]
  - rule: IF customer thank THEN say thank_you_and_goodbye
    support: 13
    probability: 0.65
    alternatives: {anything_else_that_i_can: 0.35}
    source: compiled
    evidence: [star-55#4, star-250#1, star-278#4]
  - rule: IF customer monday THEN say will_all_day_temperatures_of_around_21
    support: 5
    probability: 0.5
    alternatives: {will_all_day_temperatures_of_around_5_degrees: 0.3, will_all_day_on_monday_in_chicago: 0.2}
    source: compiled
    evidence: [star-307#6, star-501#3, star-502#2]
  - rule: IF customer what_about_friday THEN say will_all_day_temperatures_of_around_21
    support: 6
    probability: 0.5
    alternatives: {will_all_day_chicago_with_temperatures_of_around: 0.3333, sorry_i_don_t_quite_understand_what_you_mean: 0.1667}
    source: compiled
    evidence: [star-258#2, star-285#3, star-307#5]
  - rule: IF customer need_to_know_the_weather THEN say what_would_you_like_the_weather_forecast
    support: 4
    probability: 0.5
    alternatives: {anything_else_that_i_can: 0.25, will_all_day_new_york_city_wednesday: 0.25}
    source: compiled
    evidence: [star-254#2, star-283#0, star-305#6]
  - rule: IF customer can_you_compare_the_weather_tomorrow_in_detroit THEN say will_all_day_temperatures_of_around_21
    support: 10
    probability: 0.7692
    alternatives: {will_all_day_temperatures_of_around_26: 0.2308}
    source: compiled
    evidence: [star-278#3, star-332#3, star-819#4]
  - rule: IF customer perfect_thanks THEN say thank_you_and_goodbye
    support: 9
    probability: 0.75
    alternatives: {anything_else_that_i_can: 0.25}
    source: compiled
    evidence: [star-274#4, star-530#4, star-723#4]
  - rule: IF customer will_it_rain THEN say will_be_partly_cloudy_all_day_temperatures
    support: 5
    probability: 0.5556
    alternatives: {anything_else_that_i_can: 0.2222, will_all_day_new_york_city_tuesday: 0.2222}
    source: compiled
    evidence: [star-252#3, star-507#0, star-534#3]
  - rule: IF customer will_it_rain, after will_all_day_temperatures_of_around_21 THEN say will_all_day_new_york_city_wednesday
    support: 43
    probability: 0.297
    alternatives: {anything_else_that_i_can: 0.2901, will_all_day_temperatures_of_around_21: 0.1492, sorry_i_don_t_quite_understand_what_you_mean: 0.131}
    source: compiled
    evidence: [star-534#3, star-819#3, star-2855#2]
  - rule: IF customer thanks_have_a_great_day THEN say anything_else_that_i_can
    support: 12
    probability: 0.6316
    alternatives: {thank_you_and_goodbye: 0.2632, sorry_i_don_t_quite_understand_what_you_mean: 0.1053}
    source: compiled
    evidence: [star-723#2, star-888#4, star-1399#2]
  - rule: IF customer want_to_know_the_weather_tuesday THEN say will_all_day_temperatures_of_around_21
    support: 8
    probability: 0.4706
    alternatives: {what_would_you_like_the_weather_forecast: 0.2353, anything_else_that_i_can: 0.1765, sorry_i_don_t_quite_understand_what_you_mean: 0.1176}
    source: compiled
    evidence: [star-4#1, star-25#0, star-303#2]
  - rule: IF customer want_to_know_the_weather_tuesday, after hello_how_can_i_help THEN say what_would_you_like_the_weather_forecast
    support: 15
    probability: 0.5638
    alternatives: {will_all_day_temperatures_of_around_21: 0.3651}
    source: compiled
    evidence: [star-4#1, star-2997#1, star-4791#1]
  - rule: IF customer want_to_know_the_weather_tuesday, after will_all_day_temperatures_of_around_21 THEN say anything_else_that_i_can
    support: 101
    probability: 0.3466
    alternatives: {will_all_day_temperatures_of_around_21: 0.3289, sorry_i_don_t_quite_understand_what_you_mean: 0.1565}
    source: compiled
    evidence: [star-303#2, star-1165#2, star-1387#2]
  - rule: IF customer what_will_the_weather_be_there_on_thursday THEN say will_all_day_temperatures_of_around_5_degrees
    support: 3
    probability: 1.0
    source: compiled
    evidence: [star-2918#0, star-3563#3, star-4124#0]
  - rule: IF customer what_is_the_weather_going_los_angeles THEN say will_all_day_temperatures_of_around_21
    support: 8
    probability: 0.6667
    alternatives: {will_all_day_temperatures_of_around_26: 0.3333}
    source: compiled
    evidence: [star-323#3, star-580#3, star-888#3]
  - rule: IF customer no_thank_you_have_a_nice_day THEN say thank_you_and_goodbye
    support: 3
    probability: 1.0
    source: compiled
    evidence: [star-501#5, star-1299#7, star-1386#2]
  - rule: IF customer thanks_thats_everything THEN say thank_you_and_goodbye
    support: 4
    probability: 1.0
    source: compiled
    evidence: [star-1516#5, star-2794#4, star-3867#4]
  - rule: IF unknown THEN say anything_else_that_i_can
    support: 3
    probability: 0.3333
    alternatives: {anything_else_i_can_help: 0.2222, hello_how_can_i_help: 0.2222, will_all_day_new_york_city: 0.2222}
    source: compiled
    evidence: [star-30#2, star-56#2, star-332#4]
  - rule: IF unknown, after what_would_you_like_the_weather_forecast THEN say will_all_day_new_york_city
    support: 6
    probability: 0.5224
    alternatives: {will_all_day_temperatures_of_around_21: 0.2442, sorry_i_don_t_quite_understand_what_you_mean: 0.1134}
    source: compiled
    evidence: [star-2115#2, star-2595#1, star-4678#4]
  # topic opening_3
  - rule: IF customer will_it_rain, topic opening_3 THEN say will_all_day_new_york_city_tuesday
    support: 3
    probability: 0.7969
    alternatives: {anything_else_that_i_can: 0.1476}
    source: compiled
    evidence: [star-682#1, star-2869#4]
actions:
  what_the_weather:
    role: customer
    says:
      - Can you tell me what the weather will be like on Thursday?
      - What will the weather be like tomorrow?
      - What is the weather like tomorrow?
      - What's the weather going to be like tomorrow?
      - Can you check the weather tomorrow?
      - I'd like to know what the weather will be like tomorrow.
      - Hi what's the weather in Pittsburgh Friday
      - Gross, do you know when the weather will be nicer again?
      - And when is it going to be sunny next in Chicago?
      - I would like to know the weather for Saturday.
      - What's the weather tomorrow?
      - What will the weather be like tomorrow in San Francisco?
      - Please find the weather for Saturday.
      - Can you compare tomorrows weather in LA to the weather in Chicago?
    size: 239
    examples:
      - Can you tell me what the weather will be like on Thursday in Chicago?
      - hello, what will the weather be like tomorrow?
      - Hello, what is the weather like tomorrow?
      - Hi, what's the weather going to be like tomorrow?
      - Hello, can you check the weather for me tomorrow
      - I'd like to know what the weather will be in Pittsburgh tomorrow.
      - Do you know when the weather will be nicer, like sunny weather?
  when_will_it_be_nice:
    role: customer
    says:
      - When will it be nice again?
      - Can you tell me when it will be nice again?
      - when will it be sunny?
      - When will the weather be nice?
      - Nice. Can you tell me tomorrows weather in Pittsburgh too please?
      - when will the weather be bad?
    size: 175
    examples:
      - Can you tell me when it will be nice?
      - Could you tell me tomorrows weather in Pittsburgh, too please?
      - When will the weather be bad again?
      - Hm.. Can you tell me when it will be nice?
  weather:
    role: customer
    says:
      - Yes. What will the weather be like in New York City tomorrow?
      - What's the weather in Chicago tomorrow?
      - I need the weather in San Francisco, please.
      - What about Tuesday?
      - Can you compare tomorrows weather in San Francisco to the weather in Los Angeles?
      - Tomorrow please
      - What about Wednesday?
      - Hi what's the weather like tomorrow (sat) in LA?
      - Detroit please.
      - I need the weather forecast for Monday.
    size: 145
    examples:
      - Yes what will the weather be like in new york city compared to Pittsburgh tomorrow?
      - What's the weather in Chicago Friday
      - What about Tuesday is it sunny?
      - compare tomorrow's weather in Los Angeles to the weather in San Francisco
      - Monday in Detroit please
      - I need the weather forecast for Tuesday in Pittsburgh please.
      - What will the weather be like in New York City on Wednesday?
  thanks:
    role: customer
    says:
      - Thanks
      - Thank you
      - Ok thank you.
      - Great thank you
      - Good idea.
      - Damn it. Thank you for your help
      - Thank you very much.
    size: 99
    examples:
      - Ok, thank you for your help!
      - Alright. Thank you very much.
  weather_be_like_tomorrow:
    role: customer
    says:
      - What will the weather be like tomorrow in Detroit?
      - Can you tell me the weather tomorrow, please?
      - Show me tomorrows weather for detroit.
      - Hey, can you get me the weather forecast?
      - I want tomorrows weather in San Fran
      - How does tomorrow's weather compare to San Francisco?
    size: 76
    examples:
      - Can you tell me the weather tomorrow in Chicago?
      - Yeah just show me tomorrows weather for detroit.
      - what will the weather be like tomorrow in Chicago
      - Can you tell me the weather in NYC tomorrow please?
  thanks_2:
    role: customer
    says:
      - That is all. Thanks.
      - No, thanks.
      - OK. Thanks and goodbye.
    size: 45
    examples:
      - Excellent! Thanks and goodbye.
      - No, thank you.
      - That is all, thanks again.
  hello:
    role: customer
    says: Hello
    size: 44
  thanks_3:
    role: customer
    says:
      - thanks. that's all i needed.
      - Alright, thanks for your help. Goodbye
    size: 39
    examples:
      - that's all i needed, thanks.
      - Great. Thanks for your help. Goodbye.
      - okay, that's all I needed.
      - Great that's all I needed
      - alright thanks, thats all I needed. Bye for now.
  thanks_good_day:
    role: customer
    says: No. Thanks again. Have a good day.
    size: 20
    examples:
      - Thanks. Have a good day.
  hi:
    role: customer
    says: Hi
    size: 18
  thank:
    role: customer
    says:
      - okay thank you
      - Omg Pittsburgh rules! Ok thats it for now thanks!
    size: 17
    examples:
      - Okay, thanks!
  monday:
    role: customer
    says: Monday
    size: 12
  what_about_friday:
    role: customer
    says: What about Friday?
    size: 11
    examples:
      - Thank you, what about Friday?
  need_to_know_the_weather:
    role: customer
    says: I need to know the weather tomorrow.
    size: 10
    examples:
      - I need to know the weather
      - I need to know the weather tomorrow, please.
      - I need to know the weather for Tuesday.
  can_you_compare_the_weather_tomorrow_in_detroit:
    role: customer
    says: Can you compare the weather tomorrow in Detroit to Chicago?
    size: 9
  perfect_thanks:
    role: customer
    says: Perfect. Thanks, and bye!
    size: 8
    examples:
      - Perfect. Thanks.
      - Okay, great, thanks and bye!
  will_it_rain:
    role: customer
    says: Alright when will it rain?
    size: 8
    examples:
      - Will it rain tomorrow?
  thanks_have_a_great_day:
    role: customer
    says: Thanks. Have a great day
    size: 7
    examples:
      - Thanks for the information. Have a great day
      - No thanks. Have a great one!
      - Awesome. Thank you so much! Have a great day!
      - Awesome, thanks. That's all I needed. Have a great day!
  want_to_know_the_weather_tuesday:
    role: customer
    says: I want to know the weather in Detroit on Tuesday?
    size: 7
    examples:
      - I want to know the weather for Tuesday.
      - Hi I want to know the weather
  what_will_the_weather_be_there_on_thursday:
    role: customer
    says: What will the weather be there on Thursday?
    size: 7
  what_is_the_weather_going_los_angeles:
    role: customer
    says: Hello. What is the weather going to be like on Monday in Los Angeles?
    size: 7
    examples:
      - What's the weather going to be like on Tuesday in Los Angeles?
      - What is the weather like on Monday in Detroit?
  no_thank_you_have_a_nice_day:
    role: customer
    says: No, thank you. Have a nice day.
    size: 6
  thanks_thats_everything:
    role: customer
    says: Thanks thats everything.
    size: 5
  will_all_day_temperatures_of_around_21:
    role: agent
    says: It will be Sunny all day on Sunday in Chicago, with temperatures of around 21 degrees celsius.
    size: 435
    examples:
      - It will be Sunny all day on Sunday in Pittsburgh, with temperatures of around 21 degrees celsius.
      - It will be Sunny all day on Sunday in San Francisco, with temperatures of around 21 degrees celsius.
      - It will be Cloudy all day on Monday in Chicago, with temperatures of around 21 degrees celsius.
      - It will be Snowing all day on Sunday in Detroit, with temperatures of around 21 degrees celsius.
      - It will be Raining all day on Saturday in Chicago, with temperatures of around 21 degrees celsius.
  thank_you_and_goodbye:
    role: agent
    says: Thank you and goodbye.
    size: 160
  anything_else_that_i_can:
    role: agent
    says: Is there anything else that I can do for you?
    size: 142
  hello_how_can_i_help:
    role: agent
    says: Hello, how can I help?
    size: 55
  what_would_you_like_the_weather_forecast:
    role: agent
    says:
      - For what day would you like the weather forecast?
      - For what location would you like the weather forecast?
    size: 50
  sorry_i_don_t_quite_understand_what_you_mean:
    role: agent
    says: I am sorry, I don't quite understand what you mean. I am only able to tell you the weather.
    size: 27
  will_all_day_temperatures_of_around_0_degrees:
    role: agent
    says: It will be Raining all day on Wednesday in San Francisco, with temperatures of around 0 degrees celsius.
    size: 15
    examples:
      - It will be Raining all day on Monday in San Francisco, with temperatures of around 0 degrees celsius.
      - It will be Raining all day on Sunday in San Francisco, with temperatures of around 0 degrees celsius.
      - It will be Snowing all day on Wednesday in Detroit, with temperatures of around 0 degrees celsius.
      - It will be Cloudy all day on Wednesday in New York City, with temperatures of around 0 degrees celsius.
      - It will be Sunny all day on Saturday in Chicago, with temperatures of around 0 degrees celsius.
      - It will be Sunny all day on Friday in Pittsburgh, with temperatures of around 0 degrees celsius.
  will_all_day_new_york_city:
    role: agent
    says: It will be Cloudy all day on Wednesday in New York City, with temperatures of around 5 degrees celsius.
    size: 11
    examples:
      - It will be Partly Cloudy all day on Wednesday in New York City, with temperatures of around 5 degrees celsius.
      - It will be Raining all day on Wednesday in New York City, with temperatures of around -5 degrees celsius.
      - It will be Cloudy all day on Friday in New York City, with temperatures of around 5 degrees celsius.
      - It will be Partly Cloudy all day on Tuesday in New York City, with temperatures of around -5 degrees celsius.
      - It will be Partly Cloudy all day on Sunday in New York City, with temperatures of around 5 degrees celsius.
      - It will be Cloudy all day on Wednesday in New York City, with temperatures of around 28 degrees celsius.
  will_all_day_temperatures_of_around_26:
    role: agent
    says: It will be Cloudy all day on Monday in Detroit, with temperatures of around 26 degrees celsius.
    size: 11
    examples:
      - It will be Cloudy all day on Monday in Pittsburgh, with temperatures of around 26 degrees celsius.
      - It will be Sunny all day on Monday in Pittsburgh, with temperatures of around 26 degrees celsius.
      - It will be Cloudy all day on Friday in Chicago, with temperatures of around 26 degrees celsius.
      - It will be Sunny all day on Monday in Chicago, with temperatures of around 6 degrees celsius. It will be Cloudy all day on Monday in Pittsburgh, with temperatures of around 26 degrees celsius.
      - It will be Sunny all day on Monday in San Francisco, with temperatures of around 26 degrees celsius.
      - It will be Cloudy all day on Saturday in Los Angeles, with temperatures of around 26 degrees celsius.
  will_all_day_temperatures_of_around_5_degrees:
    role: agent
    says: It will be Cloudy all day on Thursday in Pittsburgh, with temperatures of around 5 degrees celsius.
    size: 10
    examples:
      - It will be Partly Cloudy all day on Thursday in Pittsburgh, with temperatures of around 5 degrees celsius.
      - It will be Cloudy all day on Thursday in Detroit, with temperatures of around 5 degrees celsius.
      - It will be Cloudy all day on Monday in Pittsburgh, with temperatures of around -5 degrees celsius.
      - It will be Cloudy all day on Thursday in Los Angeles, with temperatures of around 5 degrees celsius.
      - It will be Cloudy all day on Monday in Chicago, with temperatures of around 5 degrees celsius.
      - It will be Raining all day on Thursday in Los Angeles, with temperatures of around -5 degrees celsius.
      - It will be Cloudy all day on Monday in San Francisco, with temperatures of around 5 degrees celsius.
  will_all_day_temperatures_of_around_11:
    role: agent
    says: It will be Partly Cloudy all day on Thursday in San Francisco, with temperatures of around 11 degrees celsius.
    size: 10
    examples:
      - It will be Partly Cloudy all day on Saturday in San Francisco, with temperatures of around 11 degrees celsius.
      - It will be Partly Cloudy all day on Thursday in Detroit, with temperatures of around 11 degrees celsius.
      - It will be Sunny all day on Sunday in San Francisco, with temperatures of around 11 degrees celsius.
      - It will be Raining all day on Saturday in San Francisco, with temperatures of around 11 degrees celsius.
      - It will be Partly Cloudy all day on Friday in Detroit, with temperatures of around 11 degrees celsius.
  will_all_day_new_york_city_wednesday:
    role: agent
    says: It will be Sunny all day on Wednesday in New York City, with temperatures of around -1 degrees celsius.
    size: 9
    examples:
      - It will be Raining all day on Wednesday in New York City, with temperatures of around -1 degrees celsius.
      - It will be Snowing all day on Wednesday in New York City, with temperatures of around 1 degrees celsius.
      - It will be Sunny all day on Wednesday in New York City, with temperatures of around 3 degrees celsius.
      - It will be Sunny all day on Wednesday in New York City, with temperatures of around 6 degrees celsius.
      - It will be Raining all day on Monday in New York City, with temperatures of around -1 degrees celsius.
      - It will be Cloudy all day on Sunday in New York City, with temperatures of around 1 degrees celsius.
  will_all_day_new_york_city_tuesday:
    role: agent
    says: It will be Raining all day on Tuesday in New York City, with temperatures of around 19 degrees celsius.
    size: 9
    examples:
      - It will be Raining all day on Sunday in New York City, with temperatures of around 19 degrees celsius.
      - It will be Raining all day on Tuesday in New York City, with temperatures of around 17 degrees celsius.
      - It will be Sunny all day on Tuesday in New York City, with temperatures of around -3 degrees celsius.
      - It will be Sunny all day on Tuesday in New York City, with temperatures of around 11 degrees celsius.
      - It will be Cloudy all day on Tuesday in New York City, with temperatures of around 6 degrees celsius.
      - It will be Partly Cloudy all day on Tuesday in New York City, with temperatures of around -3 degrees celsius.
  will_all_day_on_monday_in_chicago:
    role: agent
    says: It will be Sunny all day on Monday in Chicago, with temperatures of around 6 degrees celsius.
    size: 9
    examples:
      - It will be Sunny all day on Monday in Chicago, with temperatures of around 23 degrees celsius.
      - It will be Cloudy all day on Monday in Chicago, with temperatures of around -4 degrees celsius.
      - It will be Raining all day on Monday in Chicago, with temperatures of around -4 degrees celsius.
  anything_else_i_can_help:
    role: agent
    says: Yes, that will be a great idea. Is there anything else I can help you with?
    size: 8
    examples:
      - Is there anything else I can help you with?
  will_be_partly_cloudy_all_day_temperatures:
    role: agent
    says: It will be Partly Cloudy all day on Tuesday in Los Angeles, with temperatures of around 20 degrees celsius.
    size: 7
    examples:
      - It will be Partly Cloudy all day on Tuesday in Chicago, with temperatures of around 20 degrees celsius.
      - It will be Partly Cloudy all day on Tuesday in Los Angeles, with temperatures of around 21 degrees celsius.
      - It will be Partly Cloudy all day on Saturday in Los Angeles, with temperatures of around -4 degrees celsius.
      - It will be Partly Cloudy all day on Saturday in Los Angeles, with temperatures of around 16 degrees celsius.
  will_all_day_chicago_with_temperatures_of_around:
    role: agent
    says: It will be Raining all day on Sunday in Chicago, with temperatures of around 2 degrees celsius.
    size: 6
    examples:
      - It will be Snowing all day on Sunday in Chicago, with temperatures of around -2 degrees celsius.
      - It will be Raining all day on Monday in Chicago, with temperatures of around 2 degrees celsius.
      - It will be Raining all day on Saturday in Chicago, with temperatures of around 2 degrees celsius.
      - It will be Cloudy all day on Friday in Chicago, with temperatures of around 2 degrees celsius.
