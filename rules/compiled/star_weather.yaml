# star-weather: compiled by cuecard from build/star_weather.jsonl (222 interactions, 1099 turns).
# 3 topics (opening, opening_3, opening_2), 25 customer acts, 20 agent acts, 39 rules.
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
    customer_acts: 25
    agent_acts: 29
    customer_clustered: 0.9227
    agent_clustered: 0.9753
    topics: 3
    rules: 39
matcher:
  threshold: 0.2
  keyword_weight: 0.5
  prune: 0.2
  word_threshold: 0.25
topics:
  opening:
    actions:
      - how_can_i_help
      - will_all_day_temperatures_of_around_1_degrees
      - will_all_day_temperatures_of_around_5_degrees
      - will_all_day_los_angeles_with_temperatures
      - will_all_day_new_york_city_cloudy
      - hello
      - want_to_know_the_weather_tuesday
      - hi
      - what_will_the_weather_be_there_on_thursday
    triggers:
      - hello
      - how_can_i_help
      - will_all_day_temperatures_of_around_1_degrees
      - will_all_day_new_york_city_cloudy
      - will_all_day_los_angeles_with_temperatures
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
      - re_welcome_have_a_good_day_goodbye
    triggers:
      - will_all_day_temperatures_of_around_21
      - will_all_day_temperatures_of_around_11
      - re_welcome_have_a_good_day_goodbye
rules:
  # whatever the topic
  - rule: IF customer when_will THEN say will_all_day_temperatures_of_around_21
    support: 127
    probability: 0.6828
    alternatives: {will_all_day_new_york_city: 0.1129, anything_else_that_i_can: 0.1022}
    source: compiled
    evidence: [star-25#1, star-30#1, star-34#1]
  - rule: IF customer when_will, after will_all_day_temperatures_of_around_24 THEN say anything_else_that_i_can
    support: 21
    probability: 0.4347
    alternatives: {will_all_day_temperatures_of_around_21: 0.4078}
    source: compiled
    evidence: [star-2729#2]
  - rule: IF customer what_weather_be_like_tomorrow THEN say will_all_day_temperatures_of_around_21
    support: 128
    probability: 0.6214
    alternatives: {will_all_day_temperatures_of_around_1_degrees: 0.1796, will_all_day_temperatures_of_around_0_degrees: 0.1262}
    source: compiled
    evidence: [star-25#3, star-28#1, star-28#2]
  - rule: IF customer what_weather_be_like_tomorrow, after will_all_day_temperatures_of_around_11 THEN say will_all_day_temperatures_of_around_11
    support: 132
    probability: 0.8105
    source: compiled
    evidence: [star-3974#1, star-4746#1]
  - rule: IF customer weather THEN say will_all_day_temperatures_of_around_21
    support: 54
    probability: 0.5625
    alternatives: {will_all_day_new_york_city_wednesday: 0.1771}
    source: compiled
    evidence: [star-28#4, star-30#5, star-51#1]
  - rule: IF customer thanks THEN say anything_else_that_i_can
    support: 52
    probability: 0.5474
    alternatives: {thank_you_and_goodbye: 0.3789}
    source: compiled
    evidence: [star-4#2, star-25#2, star-252#4]
  - rule: IF customer thanks, after anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 69
    probability: 0.9211
    source: compiled
    evidence: [star-916#5, star-1105#6, star-1761#5]
  - rule: IF customer thanks, after will_be_partly_cloudy_all_day_temperatures THEN say thank_you_and_goodbye
    support: 38
    probability: 0.8128
    alternatives: {anything_else_that_i_can: 0.1456}
    source: compiled
    evidence: [star-1999#4, star-2623#4]
  - rule: IF customer weather_be_like_tomorrow THEN say will_all_day_temperatures_of_around_21
    support: 37
    probability: 0.5873
    alternatives: {will_all_day_on_monday_in_chicago: 0.1587, will_all_day_temperatures_of_around_1_degrees: 0.127}
    source: compiled
    evidence: [star-55#0, star-261#1, star-276#0]
  - rule: IF customer thanks_2 THEN say thank_you_and_goodbye
    support: 34
    probability: 0.7556
    alternatives: {anything_else_that_i_can: 0.1333}
    source: compiled
    evidence: [star-4#3, star-34#4, star-55#5]
  - rule: IF customer hello THEN say how_can_i_help
    support: 36
    probability: 0.878
    alternatives: {will_all_day_temperatures_of_around_1_degrees: 0.122}
    source: compiled
    evidence: [star-4#0, star-28#0, star-34#0]
  - rule: IF customer thanks_3 THEN say thank_you_and_goodbye
    support: 34
    probability: 0.7907
    alternatives: {anything_else_that_i_can: 0.2093}
    source: compiled
    evidence: [star-30#6, star-252#5, star-281#4]
  - rule: IF customer thanks_3, after will_all_day_temperatures_of_around_5_degrees THEN say anything_else_that_i_can
    support: 10
    probability: 0.6201
    alternatives: {thank_you_and_goodbye: 0.2949}
    source: compiled
    evidence: [star-4137#2, star-4791#3]
  - rule: IF customer thanks_good_day THEN say thank_you_and_goodbye
    support: 16
    probability: 0.6957
    alternatives: {anything_else_that_i_can: 0.2174}
    source: compiled
    evidence: [star-25#4, star-254#4, star-276#4]
  - rule: IF customer hi THEN say how_can_i_help
    support: 12
    probability: 1.0
    source: compiled
    evidence: [star-309#0, star-520#0, star-529#0]
  - rule: IF customer thank THEN say thank_you_and_goodbye
    support: 13
    probability: 0.5652
    alternatives: {anything_else_that_i_can: 0.3043, will_all_day_temperatures_of_around_21: 0.1304}
    source: compiled
    evidence: [star-55#4, star-250#1, star-278#4]
  - rule: IF customer monday THEN say will_all_day_temperatures_of_around_21
    support: 4
    probability: 0.4
    alternatives: {will_all_day_temperatures_of_around_26: 0.4, will_all_day_temperatures_of_around_5_degrees: 0.2}
    source: compiled
    evidence: [star-307#6, star-501#3, star-502#2]
  - rule: IF customer what_about_friday THEN say will_all_day_temperatures_of_around_21
    support: 10
    probability: 0.625
    alternatives: {will_all_day_chicago_with_temperatures_of_around: 0.375}
    source: compiled
    evidence: [star-55#3, star-258#2, star-285#3]
  - rule: IF customer need_to_know_the_weather THEN say will_all_day_temperatures_of_around_1_degrees
    support: 5
    probability: 0.4545
    alternatives: {anything_else_that_i_can: 0.1818, will_all_day_new_york_city_wednesday: 0.1818, will_all_day_temperatures_of_around_21: 0.1818}
    source: compiled
    evidence: [star-254#2, star-283#0, star-305#6]
  - rule: IF customer can_you_compare_the_weather_tomorrow_in_detroit THEN say will_all_day_temperatures_of_around_21
    support: 14
    probability: 0.6667
    alternatives: {will_all_day_chicago_with_temperatures_of_around: 0.2381}
    source: compiled
    evidence: [star-278#3, star-305#2, star-819#4]
  - rule: IF customer perfect_thanks THEN say thank_you_and_goodbye
    support: 8
    probability: 0.8
    alternatives: {anything_else_that_i_can: 0.2}
    source: compiled
    evidence: [star-274#4, star-723#4, star-1173#5]
  - rule: IF customer about_wednesday THEN say will_all_day_temperatures_of_around_24
    support: 7
    probability: 0.3684
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.2105, will_all_day_temperatures_of_around_1_degrees: 0.2105, will_all_day_temperatures_of_around_21: 0.2105}
    source: compiled
    evidence: [star-30#2, star-307#8, star-507#1]
  - rule: IF customer want_tomorrows_weather_in_san_fran THEN say will_all_day_temperatures_of_around_0_degrees
    support: 2
    probability: 0.5
    alternatives: {will_all_day_temperatures_of_around_1_degrees: 0.5}
    source: compiled
    evidence: [star-2623#0, star-3333#0, star-3766#0]
  - rule: IF customer alright_when_will_it_rain THEN say will_be_partly_cloudy_all_day_temperatures
    support: 5
    probability: 0.5
    alternatives: {anything_else_that_i_can: 0.3, will_all_day_new_york_city_tuesday: 0.2}
    source: compiled
    evidence: [star-252#3, star-507#0, star-534#3]
  - rule: IF customer alright_when_will_it_rain, after will_all_day_temperatures_of_around_21 THEN say anything_else_that_i_can
    support: 95
    probability: 0.3581
    alternatives: {will_all_day_new_york_city_wednesday: 0.2573, will_all_day_temperatures_of_around_21: 0.124, thank_you_and_goodbye: 0.118}
    source: compiled
    evidence: [star-534#3, star-2855#2, star-2918#2]
  - rule: IF customer thanks_have_a_great_day THEN say anything_else_that_i_can
    support: 12
    probability: 0.5714
    alternatives: {thank_you_and_goodbye: 0.2857, will_all_day_temperatures_of_around_21: 0.1429}
    source: compiled
    evidence: [star-278#2, star-723#2, star-888#4]
  - rule: IF customer want_to_know_the_weather_tuesday THEN say will_all_day_temperatures_of_around_21
    support: 10
    probability: 0.4348
    alternatives: {will_all_day_temperatures_of_around_1_degrees: 0.1739, will_all_day_new_york_city_cloudy: 0.1304}
    source: compiled
    evidence: [star-4#1, star-25#0, star-303#2]
  - rule: IF customer want_to_know_the_weather_tuesday, after how_can_i_help THEN say will_all_day_temperatures_of_around_1_degrees
    support: 19
    probability: 0.4787
    alternatives: {will_all_day_temperatures_of_around_21: 0.3863}
    source: compiled
    evidence: [star-4#1, star-2997#1, star-4791#1]
  - rule: IF customer what_will_the_weather_be_there_on_thursday THEN say will_all_day_temperatures_of_around_5_degrees
    support: 3
    probability: 0.6
    alternatives: {will_all_day_temperatures_of_around_11: 0.4}
    source: compiled
    evidence: [star-258#3, star-2918#0, star-3563#3]
  - rule: IF customer hello_what_is_the_weather_going THEN say will_all_day_temperatures_of_around_21
    support: 15
    probability: 0.7143
    alternatives: {will_all_day_los_angeles_with_temperatures: 0.1429, will_all_day_new_york_city: 0.1429}
    source: compiled
    evidence: [star-30#0, star-30#3, star-52#3]
  - rule: IF customer no_thank_you_have_a_nice_day THEN say thank_you_and_goodbye
    support: 3
    probability: 0.6
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.4}
    source: compiled
    evidence: [star-501#5, star-1137#2, star-1299#7]
  - rule: IF customer no_thank_you_have_a_nice_day, after will_all_day_temperatures_of_around_21 THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 14
    probability: 0.2974
    alternatives: {thank_you_and_goodbye: 0.24, anything_else_that_i_can: 0.2271, re_welcome_have_a_good_day_goodbye: 0.1081}
    source: compiled
    evidence: [star-501#5, star-1137#2, star-1386#2]
  - rule: IF customer thanks_thats_everything THEN say thank_you_and_goodbye
    support: 4
    probability: 1.0
    source: compiled
    evidence: [star-1516#5, star-2794#4, star-3867#4]
  - rule: IF unknown THEN say anything_else_that_i_can
    support: 5
    probability: 0.4167
    alternatives: {sorry_i_don_t_quite_understand_what_you_mean: 0.25, how_can_i_help: 0.1667, will_all_day_temperatures_of_around_1_degrees: 0.1667}
    source: compiled
    evidence: [star-56#2, star-332#4, star-621#2]
  - rule: IF unknown, after will_all_day_temperatures_of_around_1_degrees THEN say sorry_i_don_t_quite_understand_what_you_mean
    support: 7
    probability: 0.3594
    alternatives: {will_all_day_temperatures_of_around_1_degrees: 0.2151, anything_else_that_i_can: 0.1503, will_all_day_temperatures_of_around_5_degrees: 0.1497}
    source: compiled
    evidence: [star-621#2, star-2595#1, star-3774#2]
  # topic opening
  - rule: IF customer about_wednesday, topic opening THEN say will_all_day_temperatures_of_around_1_degrees
    support: 8
    probability: 0.4159
    alternatives: {will_all_day_new_york_city_cloudy: 0.1421, will_all_day_temperatures_of_around_5_degrees: 0.1141, will_all_day_los_angeles_with_temperatures: 0.1054}
    source: compiled
    evidence: [star-615#3, star-1105#2, star-1105#3]
  - rule: IF customer what_will_the_weather_be_there_on_thursday, topic opening THEN say will_all_day_temperatures_of_around_1_degrees
    support: 3
    probability: 0.3954
    alternatives: {will_all_day_temperatures_of_around_5_degrees: 0.2257, will_all_day_los_angeles_with_temperatures: 0.1428, will_all_day_new_york_city_cloudy: 0.1324}
    source: compiled
    evidence: [star-258#3, star-2918#0, star-3563#3]
  # topic opening_3
  - rule: IF customer alright_when_will_it_rain, topic opening_3 THEN say will_all_day_new_york_city_tuesday
    support: 3
    probability: 0.6795
    alternatives: {anything_else_that_i_can: 0.2131, thank_you_and_goodbye: 0.1074}
    source: compiled
    evidence: [star-682#1, star-2869#4]
  # topic opening_2
  - rule: IF customer need_to_know_the_weather, topic opening_2 THEN say will_all_day_temperatures_of_around_21
    support: 6
    probability: 0.393
    alternatives: {will_all_day_temperatures_of_around_11: 0.1759, anything_else_that_i_can: 0.1074}
    source: compiled
    evidence: [star-254#2, star-283#0, star-615#2]
actions:
  when_will:
    role: customer
    says:
      - When will it be nice again?
      - Can you tell me when it will be nice again?
      - when will it be sunny?
      - Nice. Can you tell me tomorrows weather in Pittsburgh too please?
      - Can you compare tomorrows weather in LA to the weather in Chicago?
    size: 212
    examples:
      - When will the weather be nice again?
      - Hi, what's the weather going to be like tomorrow?
      - Yes, can you compare tomorrow's weather in Pittsburgh to the weather in Chicago tomorrow?
  what_weather_be_like_tomorrow:
    role: customer
    says:
      - Can you tell me what the weather will be like on Thursday?
      - What will the weather be like tomorrow?
      - What is the weather like tomorrow?
      - Can you check the weather tomorrow?
      - I'd like to know what the weather will be like tomorrow.
      - Gross, do you know when the weather will be nicer again?
      - I would like to know the weather for Saturday.
      - What's the weather tomorrow?
      - What will the weather be like tomorrow in San Francisco?
      - when will the weather be bad?
    size: 188
    examples:
      - Can you tell me what the weather will be like in Detroit tomorrow?
      - hello, what will the weather be like tomorrow?
      - Hello, what is the weather like tomorrow?
      - Hi! Can you check the weather for tomorrow please?
      - I'd like to know what the weather will be in Pittsburgh tomorrow.
  weather:
    role: customer
    says:
      - Yes. What will the weather be like in New York City tomorrow?
      - What's the weather in Chicago tomorrow?
      - And when is it going to be sunny next in Chicago?
      - Tomorrow please
      - I need the weather forecast for Monday.
    size: 151
    examples:
      - What will the weather be like in New York City on Wednesday?
      - compare tomorrow's weather in Los Angeles to the weather in San Francisco
      - I need the weather forecast for Tuesday in Pittsburgh please.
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
      - Show me tomorrows weather for detroit.
      - Hey, can you get me the weather forecast?
      - How does tomorrow's weather compare to San Francisco?
    size: 68
    examples:
      - Show me tomorrows weather for Chicago.
      - Can you tell me the weather in NYC tomorrow please?
      - What will the weather be like tomorrow in Pittsburgh?
  thanks_2:
    role: customer
    says:
      - That is all. Thanks.
      - No, thanks.
      - OK. Thanks and goodbye.
    size: 45
    examples:
      - That is all.
      - Excellent! Thanks and goodbye.
      - No that is all
      - No, thank you.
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
  about_wednesday:
    role: customer
    says: What about Wednesday?
    size: 8
    examples:
      - How about Wednesday?
  want_tomorrows_weather_in_san_fran:
    role: customer
    says: I want tomorrows weather in San Fran
    size: 8
  alright_when_will_it_rain:
    role: customer
    says: Alright when will it rain?
    size: 8
  thanks_have_a_great_day:
    role: customer
    says: Thanks. Have a great day
    size: 7
    examples:
      - Thanks for the information. Have a great day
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
  hello_what_is_the_weather_going:
    role: customer
    says: Hello. What is the weather going to be like on Monday in Los Angeles?
    size: 7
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
    size: 403
    examples:
      - It will be Raining all day on Saturday in Chicago, with temperatures of around 21 degrees celsius.
      - It will be Snowing all day on Thursday in Detroit, with temperatures of around 21 degrees celsius.
      - It will be Sunny all day on Sunday in Pittsburgh, with temperatures of around 21 degrees celsius.
      - It will be Sunny all day on Sunday in San Francisco, with temperatures of around 21 degrees celsius.
      - It will be Cloudy all day on Monday in Chicago, with temperatures of around 21 degrees celsius.
      - It will be Snowing all day on Sunday in Detroit, with temperatures of around 21 degrees celsius.
      - It will be Sunny all day on Monday in Detroit, with temperatures of around 21 degrees celsius.
  thank_you_and_goodbye:
    role: agent
    says: Thank you and goodbye.
    size: 160
  anything_else_that_i_can:
    role: agent
    says: Is there anything else that I can do for you?
    size: 142
  will_all_day_temperatures_of_around_1_degrees:
    role: agent
    says:
      - For what day would you like the weather forecast?
      - For what location would you like the weather forecast?
      - It will be Raining all day on Sunday in Detroit, with temperatures of around 1 degrees celsius.
      - It will be Sunny all day on Tuesday in Detroit, with temperatures of around 15 degrees celsius.
    size: 82
    examples:
      - It will be Sunny all day on Thursday in Detroit, with temperatures of around 1 degrees celsius.
      - It will be Sunny all day on Wednesday in San Francisco, with temperatures of around 15 degrees celsius.
      - It will be Raining all day on Saturday in San Francisco, with temperatures of around 1 degrees celsius.
  how_can_i_help:
    role: agent
    says: Hello, how can I help?
    size: 55
    examples:
      - Hello, how can I help you?
      - How can I help
      - How can I help you?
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
      - It will be Partly Cloudy all day on Monday in Pittsburgh, with temperatures of around 0 degrees celsius.
  will_all_day_new_york_city:
    role: agent
    says: It will be Sunny all day on Saturday in New York City, with temperatures of around -1 degrees celsius.
    size: 13
    examples:
      - It will be Sunny all day on Saturday in New York City, with temperatures of around -5 degrees celsius.
      - It will be Sunny all day on Saturday in New York City, with temperatures of around 19 degrees celsius.
      - It will be Sunny all day on Saturday in New York City, with temperatures of around 21 degrees celsius.
      - It will be Snowing all day on Saturday in New York City, with temperatures of around 6 degrees celsius.
      - It will be Snowing all day on Saturday in New York City, with temperatures of around 21 degrees celsius.
      - It will be Snowing all day on Saturday in New York City, with temperatures of around 18 degrees celsius.
      - It will be Sunny all day on Friday in New York City, with temperatures of around -4 degrees celsius.
  will_all_day_new_york_city_cloudy:
    role: agent
    says: It will be Cloudy all day on Wednesday in New York City, with temperatures of around 5 degrees celsius.
    size: 11
    examples:
      - It will be Cloudy all day on Wednesday in New York City, with temperatures of around 28 degrees celsius.
      - It will be Partly Cloudy all day on Wednesday in New York City, with temperatures of around 5 degrees celsius.
      - It will be Raining all day on Wednesday in New York City, with temperatures of around -5 degrees celsius.
      - It will be Cloudy all day on Friday in New York City, with temperatures of around 5 degrees celsius.
      - It will be Partly Cloudy all day on Tuesday in New York City, with temperatures of around -5 degrees celsius.
      - It will be Partly Cloudy all day on Sunday in New York City, with temperatures of around 5 degrees celsius.
      - It will be partly cloudy all day on Wednesday in San Francisco, with temperatures of around 4 degrees celsius. It will be sunny all day on Wednesday in New York City, with temperatures of around 9 degrees celsius.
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
      - It will be Sunny all day on Saturday in Los Angeles, with temperatures of around 26 degrees celsius.
  will_all_day_los_angeles_with_temperatures:
    role: agent
    says: It will be Snowing all day on Tuesday in Los Angeles, with temperatures of around 17 degrees celsius.
    size: 10
    examples:
      - It will be Snowing all day on Saturday in Los Angeles, with temperatures of around 17 degrees celsius.
      - It will be Snowing all day on Tuesday in Los Angeles, with temperatures of around 3 degrees celsius.
      - It will be Raining all day on Tuesday in Los Angeles, with temperatures of around -1 degrees celsius.
      - It will be Raining all day on Tuesday in Los Angeles, with temperatures of around 13 degrees celsius.
      - It will be Raining all day on Tuesday in Los Angeles, with temperatures of around 29 degrees celsius.
      - It will be Snowing all day on Thursday in Los Angeles, with temperatures of around -3 degrees celsius.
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
      - It will be Sunny all day on Thursday in Detroit, with temperatures of around 11 degrees celsius.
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
      - It will be Partly Cloudy all day on Tuesday in New York City, with temperatures of around -3 degrees celsius.
      - It will be Raining all day on Sunday in New York City, with temperatures of around 19 degrees celsius.
      - It will be Raining all day on Tuesday in New York City, with temperatures of around 17 degrees celsius.
      - It will be Sunny all day on Tuesday in New York City, with temperatures of around -3 degrees celsius.
      - It will be Sunny all day on Tuesday in New York City, with temperatures of around 11 degrees celsius.
      - It will be Cloudy all day on Tuesday in New York City, with temperatures of around 6 degrees celsius.
      - It will be Raining all day on Sunday in New York City, with temperatures of around 6 degrees celsius.
  will_all_day_on_monday_in_chicago:
    role: agent
    says: It will be Sunny all day on Monday in Chicago, with temperatures of around 6 degrees celsius.
    size: 9
    examples:
      - It will be Sunny all day on Monday in Chicago, with temperatures of around 23 degrees celsius.
      - It will be Cloudy all day on Monday in Chicago, with temperatures of around -4 degrees celsius.
      - It will be Raining all day on Monday in Chicago, with temperatures of around -4 degrees celsius.
  re_welcome_have_a_good_day_goodbye:
    role: agent
    says: You're welcome. Have a good day. Goodbye.
    size: 8
  will_be_partly_cloudy_all_day_temperatures:
    role: agent
    says: It will be Partly Cloudy all day on Tuesday in Los Angeles, with temperatures of around 20 degrees celsius.
    size: 7
    examples:
      - It will be Partly Cloudy all day on Tuesday in Chicago, with temperatures of around 20 degrees celsius.
      - It will be Partly Cloudy all day on Tuesday in Los Angeles, with temperatures of around 21 degrees celsius.
      - It will be Partly Cloudy all day on Saturday in Los Angeles, with temperatures of around -4 degrees celsius.
      - It will be Partly Cloudy all day on Saturday in Los Angeles, with temperatures of around 16 degrees celsius.
  will_all_day_temperatures_of_around_24:
    role: agent
    says: It will be Snowing all day on Sunday in New York City, with temperatures of around 24 degrees celsius.
    size: 6
    examples:
      - It will be Raining all day on Friday in New York City, with temperatures of around 24 degrees celsius.
      - It will be Cloudy all day on Thursday in New York City, with temperatures of around 24 degrees celsius.
      - It will be Partly Cloudy all day on Tuesday in New York City, with temperatures of around 24 degrees celsius.
      - It will be Sunny all day on Sunday in Los Angeles, with temperatures of around 24 degrees celsius.
  will_all_day_chicago_with_temperatures_of_around:
    role: agent
    says: It will be Raining all day on Sunday in Chicago, with temperatures of around 2 degrees celsius.
    size: 6
    examples:
      - It will be Snowing all day on Sunday in Chicago, with temperatures of around -2 degrees celsius.
      - It will be Raining all day on Monday in Chicago, with temperatures of around 2 degrees celsius.
      - It will be Raining all day on Saturday in Chicago, with temperatures of around 2 degrees celsius.
      - It will be Cloudy all day on Friday in Chicago, with temperatures of around 2 degrees celsius.
