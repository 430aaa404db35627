cuecard: 1
name: travel-agent-meaning
description: Compiled by cuecard from build/travel-agent.jsonl.
compiled:
  corpus: build/travel-agent.jsonl
  corpus_sha256: f3c666be0cb94822729d07cd20379e246a600723e506926665af295d3a37427d
  params:
    speech:
      min_cluster_size: 5
      deep_split: 2
      max_mean_distance: 0.85
      max_assign_distance: 0.6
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
    topic_words: true
    word_odds: 5.0
    complete_topics: true
    replayed_triggers: true
    topic_actions: true
    rules: smoothed
    representation: embedding
    min_support: 2
    max_examples: 20
    examples: typical
    max_alternatives: 3
    min_alternative: 0.1
    evidence: 3
  counts:
    interactions: 192
    turns: 2528
    customer_clusters: 159
    agent_clusters: 125
    customer_clustered: 0.9157
    agent_clustered: 0.8877
    topics: 5
    rules: 416
matcher:
  threshold: 0.4
  keyword_weight: 0.5
  prune: 0.2
  word_threshold: 0.25
  representation:
    name: all-MiniLM-L6-v2
    sha256: 53aa51172d142c89d9012cce15ae4d6cc0ca6895895114379cacb4fab128d9db
actions:
  thanks_for_your_help:
    role: customer
    says: thanks for your help
    size: 54
    examples:
      - thanks for your help
  bye:
    role: customer
    says: bye
    size: 45
    examples:
      - bye
  thanks_bye:
    role: customer
    says: thanks bye
    size: 42
    examples:
      - thanks bye
      - thank bye
  oh_nice:
    role: customer
    says: oh nice
    size: 39
    examples:
      - oh nice
  hey:
    role: customer
    says: hey
    size: 38
    examples:
      - hey
  hi:
    role: customer
    says: hi
    size: 34
    examples:
      - hi
  hello:
    role: customer
    says: hello
    size: 32
    examples:
      - hello
  how_long_is_that_trip:
    role: customer
    says: how long is that trip
    size: 32
    examples:
      - how long is that trip
      - how long is london
  thank_you_goodbye:
    role: customer
    says: thank you goodbye
    size: 31
    examples:
      - thank you goodbye
  what_comes_with_that_one:
    role: customer
    says: what comes with that one
    size: 30
    examples:
      - what comes with that one
      - what comes with that
      - what comes with that package
      - what comes with that take
      - what comes with this one
      - what comes oh with that one
      - comes with that package
      - what comes with it
      - what comes
      - what comes with their one
  hello_how:
    role: customer
    says: hello how are you
    size: 28
    examples:
      - hello how are you
  uh_what_s_available:
    role: customer
    says: uh what's available
    size: 28
    examples:
      - uh what's available
  hi_2:
    role: customer
    says: hi there
    size: 27
    examples:
      - hi there
  what_activities:
    role: customer
    says: what activities are there on that
    size: 27
    examples:
      - what activities are there on that
      - what activities are there on that package
      - what activities are there on it
  good_morning:
    role: customer
    says: good morning
    size: 26
    examples:
      - good morning
      - good
  okay_i_guess_i_ll_go:
    role: customer
    says: okay i guess i'll go with the sahara desert
    size: 26
    examples:
      - okay i guess i'll go with the sahara desert trip
      - okay i guess i'll go with
      - okay i guess i'll go with the desert trip
      - okay i guess i'll go with the cruise
      - okay i guess i'll go with the london trips
      - okay i guess i'll go with the london trip
      - okay i guess i'll go with the trip to london
  right:
    role: customer
    says: right
    size: 25
    examples:
      - right
  uh_huh:
    role: customer
    says: uh huh
    size: 25
    examples:
      - uh huh
      - uh huh all
  i_see:
    role: customer
    says: i see
    size: 24
    examples:
      - i see
      - see
  okay_and_how_long_is_the_trip:
    role: customer
    says: okay and how long is the trip
    size: 24
    examples:
      - okay and how long is the trip
      - okay and how long is the desert
      - okay and how long is the desert trip
      - okay and how long is the cruise
      - okay and how long is that trip
      - okay and how long is that trips
  who_would:
    role: customer
    says: who would i be with on that
    size: 24
    examples:
      - who would i be with on that
      - who would i be with on it
      - who would i be with on what one
      - who i be with on that one
      - where would i be with on that group
  what_do_i_get:
    role: customer
    says: what do i get with that
    size: 24
    examples:
      - what do i get with that
      - what do i get with that package
      - what do i get
      - do i get with that package
      - what do i get with it
      - what uh do i get with that
  and_the_length_of_that_one:
    role: customer
    says: and the length of that one
    size: 24
    examples:
      - and the length of that one
      - and the length of that
      - and the length of that package
      - and the length of
      - and the length of it
      - and the length of this package
      - and the length that
  i_want_something_really_adventurous:
    role: customer
    says: i want something really adventurous
    size: 23
    examples:
      - i want something really adventurous
      - is want something really adventurous
      - i and something really adventurous
  how_many_nights_is_that_trip:
    role: customer
    says: how many nights is that trip
    size: 23
    examples:
      - how many nights is that trip
      - how many nights is that
      - how many nights is that package
      - how many nights is that one
      - how many nights is the trip
      - how many nights is antarctica
      - how many nights is this package
      - how many nights is the group
      - how many nights is the starting trip
      - many nights is this one
  who_else_goes_on_that_one:
    role: customer
    says: who else goes on that one
    size: 23
    examples:
      - who else goes on that one
      - who else goes on that
      - who else goes on that make
      - who else goes
      - who else goes on it
      - who else goes on what
  i_ll_come_back_later:
    role: customer
    says: i'll come back later
    size: 23
    examples:
      - i'll come back later
      - come back later
      - i'll come back after
      - i'll back later
      - i'll come
  what_is_included_in_that_one:
    role: customer
    says: what is included in that one
    size: 23
    examples:
      - what is included in that
      - at is included in that one
      - what is includes in that package
      - than is included in that
      - what is included in its
  what_trips:
    role: customer
    says: what trips do you have
    size: 23
    examples:
      - what trips do you have
      - what trips do you
      - do you have
  what_kind_of_packages_do_you_offer:
    role: customer
    says: what kind of packages do you offer
    size: 23
    examples:
      - what kind of packages do you offer
      - that kind of packages do you offer
      - what kind of packages do
      - what a kind of packages do you offer
      - packages do you offer
  what:
    role: customer
    says: what is there to do on that
    size: 23
    examples:
      - what is there to do on that
      - what is there to do on that trip
      - is there to do on that trip
  i_need_some_time_to_decide:
    role: customer
    says: i need some time to decide
    size: 22
    examples:
      - i need some time to decide
      - i need some time to
      - in need some time to decide
      - i need some time
      - i need some time two decide
      - is need some time to because
      - i need some fine to decide
  i_haven_t_decided_anything_yet:
    role: customer
    says: i haven't decided anything yet
    size: 22
    examples:
      - i haven't decided anything yet
  where_exactly:
    role: customer
    says: where exactly is that
    size: 22
    examples:
      - where exactly is that
      - where exactly is it
  can_you_tell_me_more_about_the_sahara:
    role: customer
    says: can you tell me more about the sahara desert
    size: 22
  hmm:
    role: customer
    says: hmm okay
    size: 22
    examples:
      - hmm okay
      - hmm
  i_m_looking_for_a_crazy_vacation:
    role: customer
    says: i'm looking for a crazy vacation
    size: 21
    examples:
      - i'm looking for a crazy vacation
      - i'm morning for a crazy vacation
      - i'm looking for a city vacation
  will_there_be_other_people:
    role: customer
    says: will there be other people on that
    size: 21
    examples:
      - will there be other people on that
      - will there be other people on that package
      - will there be other people on that one
      - will there be other people on it
      - will there be other people that
      - will there be other people in that package
      - will there be offer people on that one
  what_is_the_price_of_that_package:
    role: customer
    says: what is the price of that package
    size: 21
    examples:
      - what is the price of that package
      - what is the price of that
      - what is the price of that one
      - what its the price of that package
      - what is the price of it
      - what is the price of this package
  let_me_think_it_over:
    role: customer
    says: let me think it over
    size: 21
    examples:
      - let me think it over
      - length me think it over
      - let come think it over
  does_that_trip_include_meals:
    role: customer
    says: does that trip include meals
    size: 20
    examples:
      - does that trip include meals
      - does the trip include meals
  my_budget_is_pretty_small:
    role: customer
    says: my budget is pretty small
    size: 19
    examples:
      - my budget is pretty small
      - my budget is pretty many
      - my budget pretty small
  so_where_is_that_one:
    role: customer
    says: so where is that one
    size: 19
    examples:
      - so where is that one
      - so where is that
      - so where is that trip
      - where is that
      - so where is this one
  okay:
    role: customer
    says: okay
    size: 19
    examples:
      - okay
  what_vacations:
    role: customer
    says: what vacations do you have
    size: 18
    examples:
      - what vacations do you have
      - what vacations do you have uh
      - what vacations do you five
      - what vacations do about have
  what_can:
    role: customer
    says: what can i do on that
    size: 18
    examples:
      - what can i do on that
      - what can i do on that one
      - what can i do on it
      - what can i
      - what can i do own that
  so_what_would:
    role: customer
    says: so what would i do on that
    size: 18
    examples:
      - so what would i do on that
      - so what would i do on
      - so what would i do on that one
      - what would i do you on that one
  i_d_like_to_book_the_london_package:
    role: customer
    says: i'd like to book the london package
    size: 18
    examples:
      - i'd like to book
      - i'd like to book the desert package
      - i'd like to book the cruise
      - i'd like to book london
      - i'd like to book the desert the package
  i_m_interested_in_the_desert_trip:
    role: customer
    says: i'm interested in the desert trip
    size: 18
    examples:
      - i'm interested in the desert trip
      - i'm interested in the desert package
      - i'm interested in the sahara desert trip
      - i'm interested in the sahara desert
      - i'm you interested in the desert
      - i'm interested the desert trip
      - i'm you interested in the sahara desert trip
  uh_where_would_that_trip_take:
    role: customer
    says: uh where would that trip take me
    size: 17
    examples:
      - uh where would that trip take me
      - uh where would the trip take me
      - uh where would that take me
      - much where would that trip take make
      - uh where would that one take me
  um_how_long_would_the_trip:
    role: customer
    says: um how long would the trip be
    size: 17
    examples:
      - um how long would the trip be
      - um how long would the london trip be
      - um how long would the trip to london be
      - um how long would the cruise be
  let_s_book_the_sahara:
    role: customer
    says: let's book the sahara
    size: 17
    examples:
      - let's book the sahara
      - let's book the sahara desert
      - let's book the sahara desert trip
      - let's book the cruise
      - let's book the desert trip
  i_m_just_collecting_some_information:
    role: customer
    says: i'm just collecting some information
    size: 16
    examples:
      - i'm just collecting some information
      - i'm just collecting some expedition
  will_there_be_other_people_on_the_trip:
    role: customer
    says: will there be other people on the trip
    size: 15
    examples:
      - will there be other people on the trip
      - will there be other people on the trip to london
      - will there be other people on the london trip
      - will there be other people on the sahara desert trip
      - other people on the desert trip
  so_uh_what_does_that_trip_cost:
    role: customer
    says: so uh what does that trip cost
    size: 15
    examples:
      - so uh what does that trips cost
      - so uh what does that trip cost
      - so uh what does that cost
      - so uh what does that package cost
      - so uh what does it cost
      - so uh what does and the it trip cost
  what_can_i_do_on_the_trip:
    role: customer
    says: what can i do on the trip
    size: 15
    examples:
      - what can i do on the cruise
  tell_me_about_the_antarctic_cruise:
    role: customer
    says: tell me about the antarctic cruise
    size: 15
    examples:
      - tell me about the antarctic cruise
      - what about the antarctic cruise
  and_the_length_of_the_trip:
    role: customer
    says: and the length of the trip
    size: 15
    examples:
      - and the length of the trip
      - and the length of the trip to london
      - and the length of the desert trip
      - and the length of the antarctica trip
      - and the length of the sahara desert trip
      - and the length of the sahara desert
  i_ll_think_about:
    role: customer
    says: i'll think about it
    size: 15
    examples:
      - i'll think about it
      - i'll think about
      - think about it
      - i'll think about fit
  i_m_a_student_so_i_don:
    role: customer
    says: i'm a student so i don't have much money
    size: 14
    examples:
      - i'm a student so i don't have much money
      - i'm at student so i have much money
  where_is_that_again:
    role: customer
    says: where is that again
    size: 14
    examples:
      - where is that again
      - where is that one again
  how_much:
    role: customer
    says: how much is that
    size: 14
    examples:
      - how much is that
      - okay how much is that
      - how much is that trip
      - okay how much is that trip
  what_is_included_in_the_london_trip:
    role: customer
    says: what is included in the london trip
    size: 14
    examples:
      - what is included in the london trip
      - what is included in the trip
  so_um_the_sahara_desert_what:
    role: customer
    says: so um the sahara desert what is that like
    size: 14
    examples:
      - so um the sahara desert what is that like
      - so um the sahara desert trip what is that like
      - so um the sahara what is that like
      - so um the sahara desert trip what
      - so um the desert trip what is that like
  what_about_the_boat_cruise_to_antarctica:
    role: customer
    says: what about the boat cruise to antarctica
    size: 14
    examples:
      - what about the boat cruise to antarctica
      - tell me about the boat cruise to antarctica
      - interested in the boat cruise to antarctica
      - i'm interested in the boat cruise to antarctica
      - so uh what does the boat cruise to antarctica cost
      - what about the boat cruise two information
  i_love_adventure_and_extreme_stuff:
    role: customer
    says: i love adventure and extreme stuff
    size: 13
    examples:
      - i love adventure and extreme stuff
      - i love adventure and extreme
      - i love adventure and these stuff
  uh_where_would_this_package_take:
    role: customer
    says: uh where would this package take me
    size: 13
    examples:
      - uh where would this package take me
      - uh where would the london package take me
      - eh where would it this package take me
  is_it_a_group_trip:
    role: customer
    says: is it a group trip
    size: 13
    examples:
      - is it a group trip
      - a group trip
      - is that a group trip
  okay_how_much_is_the_trip:
    role: customer
    says: okay how much is the trip
    size: 13
    examples:
      - okay how much is the trip
      - okay how much is the cruise
      - how much is the trip to london
      - okay how much is the group
      - okay how much is london
  who_else_goes_on_the_trip:
    role: customer
    says: who else goes on the trip
    size: 13
    examples:
      - who else goes on the trip
  so_uh_what_does_the_trip_cost:
    role: customer
    says: so uh what does the trip cost
    size: 13
    examples:
      - so uh what does the desert trip cost
      - so uh what does the sahara cost
      - so uh what does the sahara desert cost
  what_activities_are_there_on_the_desert_trip:
    role: customer
    says: what activities are there on the desert trip
    size: 13
    examples:
      - what activities are there on the trip
      - what activities are there on the london trip
      - what activities are there on the trip to london
  what_is_the_price_of_the_trip:
    role: customer
    says: what is the price of the trip
    size: 13
    examples:
      - what is the price of the desert trip
      - what is the price of the cruise
  tell_me_about_the_sahara_desert_trip:
    role: customer
    says: tell me about the sahara desert trip
    size: 13
    examples:
      - tell me about the sahara desert trip
      - tell me about the sahara desert
      - tell me about the sahara
  where_does_that_one_go:
    role: customer
    says: where does that one go
    size: 12
    examples:
      - where does that one go
      - where does that go
  where_does_the_trip_go:
    role: customer
    says: where does the trip go
    size: 12
    examples:
      - where does the trip go
      - where does the trip go uh
  where_exactly_is_this_one:
    role: customer
    says: where exactly is this one
    size: 12
    examples:
      - where exactly is this one
      - where exactly is this package
  is_that_package_a_group_trip:
    role: customer
    says: is that package a group trip
    size: 12
    examples:
      - is that package a group trip
      - is this package a group trip
      - is the desert package a group trip
  okay_how_much:
    role: customer
    says: okay how much is it
    size: 12
    examples:
      - okay how much is it
      - how much is it
  who_would_i_be_with_on_the_trip:
    role: customer
    says: who would i be with on the trip
    size: 12
    examples:
      - who would i be with on the trip
      - who would i be with on the trip to london
      - who would i be with on the cruise
      - would i be with on the trip to london
  will_there_be_other_people_on_this_one:
    role: customer
    says: will there be other people on this one
    size: 12
    examples:
      - will there be other people on this one
      - with there be other people on this one
      - will there be other on this
      - all there be a other people on this one
  tell_me_about_the_london_trip:
    role: customer
    says: tell me about the london trip
    size: 12
    examples:
      - tell me about the cruise
  can_you_tell_me_more_about_london:
    role: customer
    says: can you tell me more about london
    size: 12
    examples:
      - can you tell me more about london
      - can you tell me more but london
      - can you you help me more about london
  let_s_book_the_trip_to_london:
    role: customer
    says: let's book the trip to london
    size: 12
    examples:
      - let's book the trip to london
      - let's book the london trip
      - let's booked the trip two london
  what_about_the_city_break_in_london:
    role: customer
    says: what about the city break in london
    size: 12
    examples:
      - what about the city break in london
      - what about the city break in
      - tell me about the city break in london
      - can you tell me more about the city break in london
      - i'm interested in the city break in london
      - let's boat the city break in london
  i_am_looking_for_something_cheap:
    role: customer
    says: i am looking for something cheap i'm a student
    size: 11
    examples:
      - i am looking for something cheap i'm a student
      - am looking for something cheap i'm a student
      - i am looking for something cheap i'm a
      - i am looking more something cheap i'm you a
  where_is_the_trip_again:
    role: customer
    says: where is the trip again
    size: 11
    examples:
      - where is the trip again
      - where is the desert trip again
      - where is the london trip again
  how_long_is_this_package:
    role: customer
    says: how long is this package
    size: 11
    examples:
      - how long is this package
      - how long is this one
  how_much_does_that_cost:
    role: customer
    says: how much does that cost
    size: 11
    examples:
      - how much does that cost
      - how much does that one cost
      - how much does that come
      - much does that one cost
      - how much does it cost
  so_what_would_2:
    role: customer
    says: so what would i do on it
    size: 11
    examples:
      - so what would i do on antarctica
  tell_me_about_london:
    role: customer
    says: tell me about london
    size: 11
    examples:
      - tell me about looking
  i_think_i_ll_take_the_desert_trip:
    role: customer
    says: i think i'll take the desert trip
    size: 11
    examples:
      - i think i'll take the desert trip
      - i think i'll take the sahara desert
      - i think i'll take
      - i think i'll take the sahara
      - i think i'll take the cruise
      - i think i'll take antarctica
  where_does_this_package_go:
    role: customer
    says: where does this package go
    size: 10
    examples:
      - where does this package go
      - these does this package go
      - where comes this package go
  um_how_long_would_that_one:
    role: customer
    says: um how long would that one be
    size: 10
    examples:
      - um how long would that one be
      - um long would that one be
      - um how long would that be
      - um how long would that take
      - us how long would that be
      - um how long only that one be
  who_would_i_be_with_on_this_one:
    role: customer
    says: who would i be with on this one
    size: 10
    examples:
      - who would i be with on this one
      - who would i be with on this package
      - who would is be with on this one
      - who would i bye with on this one
  what_comes_with_the_trip:
    role: customer
    says: what comes with the trip
    size: 10
    examples:
      - what comes with the sahara
      - what comes with the desert trip
      - than comes with the trip
      - what comes with the sahara desert trip
  does_that_package_include_meals:
    role: customer
    says: does that package include meals
    size: 10
    examples:
      - does that package include meals
      - does this package include meals
      - does the london package include meals
  what_do_i_get_with_this_one:
    role: customer
    says: what do i get with this one
    size: 10
    examples:
      - what do i get with this one
      - what do i get with thank one
      - what do i with this one
  what_about_the_sahara_desert:
    role: customer
    says: what about the sahara desert
    size: 10
    examples:
      - what about the sahara desert
      - what about the sahara desert trip
      - what about the sahara
      - what about the sahara oh
  i_m_interested_in_london:
    role: customer
    says: i'm interested in london
    size: 10
    examples:
      - i'm interested in london
      - i'm interested in
      - interested in london
  i_m_not_sure_what_i_want:
    role: customer
    says: i'm not sure what i want
    size: 9
    examples:
      - i'm not sure what i want
      - i'm not sure what
  is_that_one_a_group_trip:
    role: customer
    says: is that one a group trip
    size: 9
    examples:
      - is that one a group trip
      - is one a group trip
      - is this one a group trip
  how_long_is_that_one:
    role: customer
    says: how long is that one
    size: 9
    examples:
      - how long is that one
      - and how long is that one
      - okay and how long is that one
  how_much_is_the_desert_package:
    role: customer
    says: how much is the desert package
    size: 9
    examples:
      - how much is the desert package
      - okay how much is the desert package
      - how much is the desert trip
      - how much is the desert you trip
      - how much is the sahara desert
      - okay how much is the sahara desert
      - okay how much is the sahara desert trip
  what_is_included_in_this_package:
    role: customer
    says: what is included in this package
    size: 9
    examples:
      - what is included in this package
      - what is included in this one
  what_do_i_get_with_the_trip:
    role: customer
    says: what do i get with the trip
    size: 9
    examples:
      - what do i get with the trip
      - what do i get with the london trip
      - what do i get with the cruise
  what_activities_are_there_on_this_one:
    role: customer
    says: what activities are there on this one
    size: 9
    examples:
      - what activities are there on this one
      - what activities are there on what one
      - what activities are there one that
  so_what_would_i_do_on_that_trip:
    role: customer
    says: so what would i do on that trip
    size: 9
    examples:
      - so what would i do on that trip
      - what would i do on that trip
      - so what would i do on activities trip
      - so what would i one that trip
  how_much_is_the_boat_cruise_to_antarctica:
    role: customer
    says: how much is the boat cruise to antarctica
    size: 9
    examples:
      - how much is the boat cruise to antarctica
      - how many nights is the boat cruise to antarctica
      - where is the boat cruise to antarctica again
      - is the boat cruise to antarctica a group trip
  so_um_the_boat_cruise_to_antarctica_what:
    role: customer
    says: so um the boat cruise to antarctica what is that like
    size: 9
    examples:
      - so um the boat cruise to antarctica what is that like
      - so um the boat cruise to antarctica what is so than like
      - so uh he boat cruise to antarctica what is what
      - so um the boat course two antarctica what is that like
      - so um antarctica what is that like
  what_about_the_desert:
    role: customer
    says: what about the desert
    size: 9
    examples:
      - what about the desert trip
      - what about the
  how_much_does_this_package_cost:
    role: customer
    says: how much does this package cost
    size: 8
    examples:
      - how much does this package cost
      - know much does this package cost
      - how much does his package cost
  okay_how_much_is_this_package:
    role: customer
    says: okay how much is this package
    size: 8
    examples:
      - okay how much is this package
      - how much is this package
      - okay how much this package
  who_else_goes_on_this_one:
    role: customer
    says: who else goes on this one
    size: 8
    examples:
      - who else goes on this one
      - who else goes on this package
      - who else goes uh on this one
  so_uh_what_does_that_one_cost:
    role: customer
    says: so uh what does that one cost
    size: 8
    examples:
      - so uh what does that one cost
      - uh what does that one cost
  what_can_i_do_on_that_package:
    role: customer
    says: what can i do on that package
    size: 8
    examples:
      - what can i do on that package
      - can i do on that package
      - what can i do oh on that package
      - what can do on that package
  what_can_i_do_on_this_one:
    role: customer
    says: what can i do on this one
    size: 8
    examples:
      - what can i do on this package
      - what can i do on this package uh
  so_what_would_i_do_on_this_package:
    role: customer
    says: so what would i do on this package
    size: 8
    examples:
      - so what would i do on this package
  so_what_would_i_do_on_the_trip:
    role: customer
    says: so what would i do on the trip
    size: 8
    examples:
      - so what would i do on the london trip
      - so what would i do on the sahara desert trip
  what_about_the_trip_to_london:
    role: customer
    says: what about the trip to london
    size: 8
    examples:
      - what about the trip to london
      - tell me about the trip to london
      - on the trip to london
      - you tell me more so about the trip to london
  i_m_interested_in_the_london_package:
    role: customer
    says: i'm interested in the london package
    size: 8
    examples:
      - i'm interested in the london package
      - interested in the london package
      - i'm interested in the london trip
      - i'm interested in the london price
      - i'm interested in the trip to london
  sure_kind_or_cabin:
    role: customer
    says: sure kind or cabin him
    size: 7
    examples:
      - sure kind or cabin him
  uh_where_would_that_package_take:
    role: customer
    says: uh where would that package take me
    size: 7
    examples:
      - uh where would that price take me
      - uh where would that money take
  so_where_is_that_package:
    role: customer
    says: so where is that package
    size: 7
    examples:
      - so where is that package
      - so where is than package
  so_where:
    role: customer
    says: so where is it
    size: 7
    examples:
      - so where is it
  how_much_does_the_trip_cost:
    role: customer
    says: how much does the trip cost
    size: 7
    examples:
      - how much does the trip cost
      - much does the trip cost
      - how much does the cruise cost
  does_that_one_include_meals:
    role: customer
    says: does that one include meals
    size: 7
    examples:
      - does that one include meals
      - does that one include um meals
      - does this one include meals
  what_is_there_to_do_on_this_one:
    role: customer
    says: what is there to do on this one
    size: 7
    examples:
      - what is there to do on this one
      - what is there to on this one
  what_the_desert_package:
    role: customer
    says: what the desert package
    size: 7
    examples:
      - what the desert package
  so_um_the_london_trip_what:
    role: customer
    says: so um the london trip what is that like
    size: 7
    examples:
      - so um the london trip what is that like
      - so um then london trip what is that
      - so um the trip to london what is that like
  tell_me_about_the_desert_trip:
    role: customer
    says: tell me about the desert trip
    size: 7
    examples:
      - tell me about the desert trip
  what_about_the_london_package:
    role: customer
    says: what about the london package
    size: 7
    examples:
      - what about the london package
      - the london package
      - tell about the london package
      - tell me a about the london package
  what_about_the_antarctica_trip:
    role: customer
    says: what about the antarctica trip
    size: 7
    examples:
      - what about the antarctica trip
      - about the antarctica trip
      - what with the antarctica trip
  how_much_is_the_city_break_in_london:
    role: customer
    says: how much is the city break in london
    size: 7
    examples:
      - how much is the city break in london
      - how long is the city break in london
      - how nights is the city break in london
      - where exactly is the city break in london
      - how many nights is the city break in london
      - where is the city break in london again
      - how much does the city break in london cost
  gear_sahara_trip_includes_later:
    role: customer
    says: gear sahara trip includes later
    size: 6
    examples:
      - gear sahara trip includes later
  is_the_trip_a_group_trip:
    role: customer
    says: is the trip a group trip
    size: 6
    examples:
      - is the sahara desert trip a group trip
  okay_how_much_is_that_package:
    role: customer
    says: okay how much is that package
    size: 6
    examples:
      - okay how much is that package
      - how much is that package
  so_um_the_desert_package_what:
    role: customer
    says: so um the desert package what is that like
    size: 6
    examples:
      - so um the desert package what is that like
      - so um the london package what is that like
  so_um_the_city_break_in_london_what:
    role: customer
    says: so um the city break in london what is that like
    size: 6
    examples:
      - so um the city break in london what is that like
      - break in london what is that like
      - so um london what is that like
  so_um_the_antarctic_cruise_what:
    role: customer
    says: so um the antarctic cruise what is that like
    size: 6
    examples:
      - so um the antarctic cruise what is that like
      - so um the antarctic cruise what is
  who_else_goes_on_the_city_break:
    role: customer
    says: who else goes on the city break in london
    size: 6
    examples:
      - who else goes on the city break in london
      - so what would i do on the city break in london
      - what is there to do on the city break in london
  um:
    role: customer
    says: um
    size: 6
    examples:
      - um
  where_does_it_go:
    role: customer
    says: where does it go
    size: 5
    examples:
      - where does it go
  um_how_long_would_this_package:
    role: customer
    says: um how long would this package be
    size: 5
    examples:
      - um how long would this package be
      - um how long would this one
      - how long would this one be
  okay_and_how:
    role: customer
    says: okay and how is that
    size: 5
    examples:
      - okay and how is that
      - how is that
      - how is that one
  how_much_is_this_one:
    role: customer
    says: how much is this one
    size: 5
    examples:
      - how much is this one
      - okay how much is this one
  okay_how_much_is_that_one:
    role: customer
    says: okay how much is that one
    size: 5
    examples:
      - okay how much is that one
      - how much is that one
  does_the_sahara_desert_include_meals:
    role: customer
    says: does the sahara desert include meals
    size: 5
    examples:
      - does the sahara desert include meals
      - does the sahara desert trip include meals
      - does the sahara include meals
  what_is_her_to_no_on_this_one:
    role: customer
    says: what is her to no on this one
    size: 5
    examples:
      - what is her to no on this one
  so_what_would_i_do_on_the_boat:
    role: customer
    says: so what would i do on the boat cruise to antarctica
    size: 5
    examples:
      - so what would i do on the boat cruise to antarctica
      - what can i do on the boat cruise to antarctica
      - who would i be with on the boat cruise to antarctica
      - who would if by it on the boat cruise to antarctica
  can_you_tell_me_more_about_the_antarctica:
    role: customer
    says: can you tell me more about the antarctica trip
    size: 5
    examples:
      - can you tell me more about the antarctica oh price
  what_about_london:
    role: customer
    says: what about london
    size: 5
    examples:
      - what about london
  let_s_book_the_city_break_in_london:
    role: customer
    says: let's book the city break in london
    size: 5
    examples:
      - let's book the city break in london
      - i'd like to book the city break in london
      - let's book the city break i long
  thanks_for_stopping:
    role: agent
    says: thanks for stopping by
    size: 65
    examples:
      - thanks for stopping by
  thank_you_for_coming_have_a_great_day:
    role: agent
    says: thank you for coming have a great day
    size: 55
    examples:
      - thank you for coming have a great day
  bye_have_a_nice_day:
    role: agent
    says: bye have a nice day
    size: 54
    examples:
      - bye have a nice day
  do_you_have_any_other_questions:
    role: agent
    says: do you have any other questions
    size: 53
    examples:
      - do you have any other questions
  good_morning_what_can:
    role: agent
    says: good morning what can i do for you
    size: 49
    examples:
      - good morning what can i do for you
  you_travel_on_your_own_with_a_city:
    role: agent
    says: you travel on your own with a city guide on the first day
    size: 45
    examples:
      - you travel on your own with a city guide on the first day
      - it is you travel on your own with a city guide on the first day
  is_there_anything_else_you_would:
    role: agent
    says: is there anything else you would like to know
    size: 44
    examples:
      - is there anything else you would like to know
  anything_else:
    role: agent
    says: anything else
    size: 43
    examples:
      - anything else
  hello_welcome_how_can_i_help:
    role: agent
    says: hello welcome how can i help
    size: 41
    examples:
      - hello welcome how can i help
  a_group_of_eight_travelers_with_a_desert:
    role: agent
    says: a group of eight travelers with a desert survival guide
    size: 41
    examples:
      - a group of eight travelers with a desert survival guide
      - it is a group of eight travelers with a desert survival guide
  there_are_three_trips_the_sahara_desert_trip:
    role: agent
    says: there are three trips the sahara desert trip, the london trip and the antarctic cruise
    size: 40
    examples:
      - there are three trips the sahara desert trip, the london trip and the antarctic cruise
      - three trips the sahara desert trip, the london trip and the antarctic cruise
      - there are three trips the sahara desert trip, the london trip and
      - there are three trips the sahara desert trip, london trip and the antarctic cruise
  hi_how_can_i_help:
    role: agent
    says: hi how can i help
    size: 39
    examples:
      - hi how can i help
  there_is_museums_a_west_end_show:
    role: agent
    says: there is museums a west end show and a cruise on the thames
    size: 38
    examples:
      - there is museums a west end show and a cruise on the thames
      - there is museums a west end show and a cruise on the
      - museums a west end show and a cruise on the thames
  okay_that_s_a_great_choice:
    role: agent
    says: okay that's a great choice
    size: 36
    examples:
      - okay that's a great choice
  wonderful_let_s_get_you_booked:
    role: agent
    says: wonderful let's get you booked
    size: 34
    examples:
      - wonderful let's get you booked
  we_have_three_packages_the_sahara_desert_trip:
    role: agent
    says: we have three packages the sahara desert trip, the london trip and the antarctic cruise
    size: 33
    examples:
      - we have three packages the sahara desert trip, the london trip and the antarctic cruise
  i_understand:
    role: agent
    says: i understand
    size: 33
    examples:
      - i understand
  the_antarctic_cruise_takes_you_to_the_antarctic:
    role: agent
    says: the antarctic cruise takes you to the antarctic peninsula sailing from ushuaia
    size: 32
    examples:
      - the antarctic cruise takes you to the antarctic peninsula sailing from ushuaia
      - them antarctic cruise takes you to the antarctic peninsula sailing from ushuaia
  okay_i_see:
    role: agent
    says: okay i see
    size: 32
    examples:
      - okay i see
  hi_there_how_can_i_help_you_today:
    role: agent
    says: hi there how can i help you today
    size: 31
    examples:
      - hi there how can i help you today
  sure_the_london_trip_visits_central_london:
    role: agent
    says: sure the london trip visits central london in england
    size: 30
    examples:
      - sure the london trip visits central london in england
  the_sahara_desert_trip_goes_to_the_sahara:
    role: agent
    says: the sahara desert trip goes to the sahara desert in morocco starting in marrakesh it's a great trip
    size: 29
    examples:
      - the sahara desert trip goes to the sahara desert in morocco starting in marrakesh it's a great trip
  great_let_me_help:
    role: agent
    says: great let me help you with that
    size: 29
    examples:
      - great let me help you with that
  great_choice_i_ll_book:
    role: agent
    says: great choice i'll book it for you
    size: 28
    examples:
      - great choice i'll book it for you
  it_is_about_a_hundred_passengers:
    role: agent
    says: it is about a hundred passengers and a team of naturalist guides
    size: 28
    examples:
      - it is about a hundred passengers and a team of naturalist guides
      - about a hundred passengers and a team of naturalist guides
  the_sahara_desert_trip_takes:
    role: agent
    says: the sahara desert trip takes you to the sahara desert in morocco starting in marrakesh
    size: 27
    examples:
      - the sahara desert trip takes you to the sahara desert in morocco starting in marrakesh
      - desert trip takes you to the sahara desert in morocco starting in marrakesh
      - the sahara desert trip takes you to the sahara desert in morocco
      - the sahara desert trip takes you to the sahara desert in morocco starting marrakesh
      - the ushuaia desert trip takes you to the sahara desert in morocco starting in marrakesh
      - the sahara desert trip takes you to the oh sahara desert in morocco starting in marrakesh
  sure_come_back_any_time:
    role: agent
    says: sure come back any time
    size: 27
    examples:
      - sure come back any time
      - sure come back
      - sure come back any uh time
      - sure come any time
  the_antarctic_peninsula_sailing_from_ushuaia:
    role: agent
    says: the antarctic peninsula sailing from ushuaia
    size: 26
    examples:
      - the antarctic peninsula sailing from ushuaia
      - antarctic peninsula sailing from ushuaia
      - it goes to the antarctic peninsula sailing from ushuaia
      - it goes the antarctic peninsula sailing from ushuaia
      - sailing from ushuaia
      - the antarctic sailing from ushuaia
      - the antarctic peninsula sailing first ushuaia
      - the antarctic cruise thames you to them antarctic peninsula sailing from ushuaia
      - it get to the antarctic peninsula sailing and from ushuaia
      - the um antarctic cruise comes the antarctic peninsula sailing from ushuaia it's am great trips
  sure_the_sahara_desert_trip_visits_the_sahara:
    role: agent
    says: sure the sahara desert trip visits the sahara desert in morocco starting in marrakesh
    size: 26
    examples:
      - sure the sahara desert trip visits the sahara desert in morocco starting in marrakesh
  the_london_trip_goes_to_central_london:
    role: agent
    says: the london trip goes to central london in england it's a great trip
    size: 26
    examples:
      - the london trip goes to central london in england it's a great trip
  sure_no_problem:
    role: agent
    says: sure no problem
    size: 25
    examples:
      - sure no problem
  the_london_trip_takes_you_to_central_london:
    role: agent
    says: the london trip takes you to central london in england
    size: 24
    examples:
      - the london trip takes you to central london in england
      - the london trip takes you
      - the trip takes you to central london england
      - the london trip you to central london in end
  fourteen_nights:
    role: agent
    says: fourteen nights
    size: 24
    examples:
      - fourteen nights
      - fourteen nights a
      - nights
      - that its fourteen nights
  right_now_we_offer_the_sahara_desert_trip:
    role: agent
    says: right now we offer the sahara desert trip, the london trip and the antarctic cruise
    size: 23
    examples:
      - right now we offer the sahara desert trip, the london trip and the antarctic cruise
      - right now we offer the sahara desert the london trip and the antarctic cruise so
      - right now we offer the sahara desert trip, the it london trip and the antarctic guide
      - we offer the sahara desert trip, the london trip and them antarctic cruise
      - right now we the sahara desert trip, the london trip and antarctic cruise
      - right so now we offer the sahara desert all the london trip and the antarctic oh cruise
      - right now we the sahara desert trip, the london trip and the activities course
  it_goes_to_the_sahara_desert_in_morocco:
    role: agent
    says: it goes to the sahara desert in morocco starting in marrakesh
    size: 22
    examples:
      - it goes to the sahara desert in morocco starting in marrakesh
      - its goes to the sahara desert in morocco starting in marrakesh
      - it a goes to the sahara desert in morocco starting in marrakesh
      - it goes to the sahara desert in morocco starting if marrakesh
      - it goes to the sahara desert in morning starting in marrakesh
  of_course_here_is_a_brochure:
    role: agent
    says: of course here is a brochure
    size: 22
    examples:
      - of course here is a brochure
      - of course here is it a brochure
      - of course here his a brochure
      - of comes here is a brochure
  no_problem_take_your_time:
    role: agent
    says: no problem take your time
    size: 21
    examples:
      - no problem take your time
      - go problem take your time
      - no problem take our time
      - no problem your time
  penguin_watching_kayaking_among_icebergs:
    role: agent
    says: penguin watching kayaking among icebergs and zodiac landings
    size: 21
    examples:
      - penguin watching kayaking among icebergs and zodiac landings
      - there is penguin watching kayaking among icebergs and zodiac landings
      - the highlights have penguin watching kayaking among icebergs and zodiac landings
      - penguin watching kayaking among and zodiac landings
      - there is penguin watching kayaking among icebergs and today landings
      - there is penguin watching kayaking among
  sure_the_antarctic_cruise_visits_the_antarctic:
    role: agent
    says: sure the antarctic cruise visits the antarctic peninsula sailing from ushuaia
    size: 20
    examples:
      - sure the antarctic cruise visits the antarctic peninsula sailing from ushuaia
      - sure the antarctic cruise visits the antarctic peninsula
      - are the antarctic cruise visits the antarctic peninsula sailing ushuaia
      - sure the antarctic cruise visits the antarctic peninsula from sahara
      - sure the antarctic cruise visits them antarctic peninsula sailing from
      - sure the antarctic cruise visits the antarctic central sailing the from so ushuaia
  that_is_eight_thousand_dollars:
    role: agent
    says: that is eight thousand dollars
    size: 20
    examples:
      - that is eight thousand dollars
      - that eight thousand dollars
  camel_trekking_sandboarding_and_stargazing:
    role: agent
    says: camel trekking sandboarding and stargazing
    size: 20
    examples:
      - camel trekking sandboarding and stargazing
      - camel trekking sandboarding
      - there i camel trekking sandboarding and stargazing
      - the highlights are camel trekking sandboarding and stargazing
      - camel trekking sandboarding stargazing
      - the highlights more camel trekking sandboarding and stargazing
      - there is camps trekking sandboarding and stargazing
  your_cabin_all_meals_and_the_expedition_gear:
    role: agent
    says: your cabin all meals and the expedition gear are included
    size: 19
    examples:
      - your cabin all meals and the expedition gear are included
      - that includes your cabin all meals and the expedition gear
      - it comes with your cabin all meals and the expedition gear
      - your cabin all meals and the information gear are included
      - city comes with our cabin all meals and the expedition gear
      - your cabin all meals end the expedition gear make included
  it_costs_three_thousand_dollars:
    role: agent
    says: it costs three thousand dollars
    size: 19
    examples:
      - it costs three thousand dollars
      - it costs three thousand dollars i
      - fit costs three thousand dollars
      - it costs three um thousand dollars
  ten_days:
    role: agent
    says: ten days
    size: 19
    examples:
      - ten days
      - ten day
      - it as ten days
  five_nights:
    role: agent
    says: five nights
    size: 19
    examples:
      - five nights
  the_sahara_desert_in_morocco_starting:
    role: agent
    says: the sahara desert in morocco starting in marrakesh
    size: 18
    examples:
      - the sahara desert in morocco starting in marrakesh
      - to the sahara desert in morocco starting in marrakesh
      - the sahara desert in morocco starting in
      - the sahara desert trip thames you go the sahara desert in morocco starting in naturalist
  it_comes_with_flights_the_camel_caravan_tent:
    role: agent
    says: it comes with flights the camel caravan tent camps and all meals
    size: 18
    examples:
      - it comes with flights the camel caravan tent camps and all meals
      - it it comes with flights then camel tent camps and all meals
      - it comes the with flights the camel caravan tent camps and all meals so oh it should first your budget
  you_get_flights_a_central_hotel_and_one:
    role: agent
    says: you get flights a central hotel and one theater ticket
    size: 18
    examples:
      - you get flights a central hotel and one theater ticket
      - flights a central hotel and one theater ticket
      - you get flights a central hotel and one thames ticket
      - you get um flights a central hotel and one theater and like
      - get flights a central hotel uh kind one theater ticket
      - you get flights central hotel and um one theater ticket and
      - you get flights a central hotel kind one theater ticket so it would fit your budget
  that_is_central_london_in_england_2:
    role: agent
    says: that is central london in england so you will get plenty of adventure
    size: 11
    examples:
      - that is central london in england so you will get plenty of adventure
      - central london in england so you will get plenty of adventure
      - it goes to central london in england so you will get plenty of adventure
      - you would be in central london in england so you will get plenty of adventure
  you_will_be_with_a_group_of_eight:
    role: agent
    says: you will be with a group of eight travelers with a desert survival guide
    size: 17
    examples:
      - you will be with a group of eight travelers with a desert survival guide
      - will be with a group of eight travelers with a desert survival guide
      - you will be with a group of eight travelers with a desert survival
  central_london_in_england:
    role: agent
    says: central london in england
    size: 16
    examples:
      - central london in england
      - london in england
  that_is_three_thousand_dollars:
    role: agent
    says: that is three thousand dollars
    size: 16
    examples:
      - that is three thousand dollars
      - that is three thousand
      - three thousand dollars
      - what is three thousand dollars
      - that so is three thousand dollars
      - that i three thousand dollars
  the_trip_is_fourteen_nights:
    role: agent
    says: the trip is fourteen nights
    size: 16
    examples:
      - the trip is fourteen nights
      - them trip is fourteen nights
      - the trip is fourteen eight
  the_antarctic_cruise_goes_to_the_antarctic:
    role: agent
    says: the antarctic cruise goes to the antarctic peninsula sailing from ushuaia it's a great trip
    size: 15
    examples:
      - the antarctic cruise goes to the antarctic peninsula sailing from ushuaia it's a great trip
      - the antarctic cruise to antarctic peninsula sailing from ushuaia it's a great trip
      - antarctic cruise goes to they antarctic central sailing from ushuaia it's a great trip
      - the antarctic goes to the antarctic peninsula sailing from ushuaia it's at great trip
      - the antarctic cruise so goes to the antarctic peninsula sailing from sahara it's a great trip
      - the cruise goes to the antarctic peninsula from ushuaia it's great
      - the antarctic cruise goes to then antarctic peninsula landings from ushuaia it's a get trip
      - the antarctic cruise goes the antarctic peninsula from ushuaia after a great trip
  that_is_three_thousand_dollars_so_it_should:
    role: agent
    says: that is three thousand dollars so it should fit your budget
    size: 10
    examples:
      - that is three thousand dollars so it should fit your budget
      - the price is three thousand dollars so it should fit your budget
      - it costs three thousand dollars so it should fit your budget
  it_lasts_five_nights:
    role: agent
    says: it lasts five nights
    size: 15
    examples:
      - it lasts five nights
      - lasts five nights
  you_can_enjoy_camel_trekking_sandboarding:
    role: agent
    says: you can enjoy camel trekking sandboarding and stargazing which is perfect for an adventurer
    size: 15
    examples:
      - you can enjoy camel trekking sandboarding and stargazing which is perfect for an adventurer
      - camel trekking sandboarding and stargazing which is perfect for an adventurer
      - you can enjoy camel thing sandboarding and stargazing which is pretty an adventurer
  you_would_be_in_the_antarctic_peninsula_sailing:
    role: agent
    says: you would be in the antarctic peninsula sailing from ushuaia so you will get plenty of adventure
    size: 14
    examples:
      - you would be in the antarctic peninsula sailing from ushuaia so you will get plenty of adventure
      - the antarctic peninsula sailing from ushuaia so you will get plenty of adventure
      - you would be in the antarctic peninsula sailing from ushuaia
      - you would be in the antarctic peninsula sailing
      - you would be in the antarctic peninsula sailing from ushuaia which is perfect for an adventurer
  that_includes_flights_the_camel_caravan_tent:
    role: agent
    says: that includes flights the camel caravan tent camps and all meals
    size: 14
    examples:
      - that includes flights the camel caravan tent camps and all meals
      - flights the camel caravan tent camps and all meals are included
      - that includes flights the camel tent camps and all meals
      - that includes eight he camel caravan tent camps and all meals
  that_is_three_thousand_dollars_which_is_good:
    role: agent
    says: that is three thousand dollars which is good value on a student budget
    size: 9
    examples:
      - that is three thousand dollars which is good value on a student budget
      - the price is three thousand dollars which is good value on a student budget
      - it costs three thousand dollars which is good value on a student budget
  that_is_fourteen_nights:
    role: agent
    says: that is fourteen nights
    size: 14
    examples:
      - that is fourteen nights
      - that is fourteen
  there_is_camel_trekking_sandboarding:
    role: agent
    says: there is camel trekking sandboarding and stargazing
    size: 14
    examples:
      - there is camel trekking sandboarding and stargazing
      - there is camel trekking sandboarding and uh stargazing
      - there oh is camel trekking sandboarding and stargazing
      - there is camel sandboarding and stargazing
  flights_the_camel_caravan_tent_camps_and_all:
    role: agent
    says: flights the camel caravan tent camps and all meals are included so it should fit your budget
    size: 13
    examples:
      - flights the camel caravan tent camps and all meals are included so it should fit your budget
      - highlights the camel caravan tent camps and all meals are included so it should fit your budget
      - flights caravan tent camps and all meals are included so it should fit your budget
      - flights the camel it caravan tent camps and all meals are included so it should fit budget
      - that includes flights the camel caravan tent camps and all meals so it should fit your budget
      - you get flights the camel caravan tent camps and all meals so it should fit your budget
      - eight the caravan tent camps and all meals more included so its should fit your budget
      - flights the um camel caravan tent camps and all meals so so city should fit your budget you
      - that includes right the camel caravan tent camps an all meals no it should fit your budget
  the_price_is_twelve_hundred_dollars:
    role: agent
    says: the price is twelve hundred dollars
    size: 13
    examples:
      - the price is twelve hundred dollars
      - the price is twelve hundred days
      - the price is there hundred dollars
  you_will_be_with_you_travel:
    role: agent
    says: you will be with you travel on your own with a city guide on the first day
    size: 13
    examples:
      - you will be with you travel on your own with a city guide on the first day
      - you will be with you travel on our own with a city guide on the first day
      - you will be which you travel on your can with a city guide on the first day just so you can camps
      - you will bye with you travel on your coming with a city guide on he first day
  the_highlights_are_museums_a_west_end_show:
    role: agent
    says: the highlights are museums a west end show and a cruise on the thames
    size: 13
    examples:
      - the highlights are museums a west end show and a cruise on the thames
      - the highlights are museums a west end she and a cruise on the thames
      - the highlights have museums a west end show and a cruise on the thames
      - the highlights are museums a west end know and a cruise on them thames
  there_is_museums_a_west_end_show_2:
    role: agent
    says: there is museums a west end show and a cruise on the thames so you will get plenty of adventure
    size: 13
    examples:
      - there is museums a west end show and a cruise on the thames so you will get plenty of adventure
      - museums a west end show and a cruise on the thames so you will get plenty of adventure
      - the highlights are museums a west end show and a cruise on the thames so you will get plenty of adventure
      - you can enjoy museums a west end show and a cruise on the thames so you will get plenty of adventure
      - here is museums a uh west end show and a cruise it on the thames so you will get plenty of adventure
      - these its museums a end show and a on the thames so you will get plenty of adventure
      - museums a west and end so show and a cruise on the thames so your will get so plenty of adventure
  it_goes_to_central_london_in_england_2:
    role: agent
    says: it goes to central london in england
    size: 12
    examples:
      - it goes to central london in england
      - it goes into central london in england
  flights_a_central_hotel_and_one_theater_ticket:
    role: agent
    says: flights a central hotel and one theater ticket are included
    size: 12
    examples:
      - flights a central hotel and one theater ticket are included
      - flights a central hotel and one theater ticket are included so it should fit your budget
      - flights a total hotel and one theater ticket are included
  that_is_twelve_hundred_dollars:
    role: agent
    says: that is twelve hundred dollars
    size: 12
    examples:
      - that is twelve hundred dollars
      - that is twelve hundred
      - that is twelve a hundred dollars
  it_costs_twelve_hundred_dollars:
    role: agent
    says: it costs twelve hundred dollars
    size: 12
    examples:
      - it costs twelve hundred dollars
      - its costs i twelve hundred dollars
  three_thousand_dollars_in_total:
    role: agent
    says: three thousand dollars in total
    size: 12
    examples:
      - three thousand dollars in total
      - three thousand dollars in
  you_will_be_with_a_group_of_eight_2:
    role: agent
    says: you will be with a group of eight travelers with a desert survival guide just so you can compare
    size: 12
    examples:
      - you will be with a group of eight travelers with a desert survival guide just so you can compare
      - a group of eight travelers with a desert survival guide just so you can compare
      - it is a group of eight travelers with a desert survival guide just so you can compare
      - is am group of eight travelers with a desert survival guide just so you can compare
  the_highlights_are_penguin_watching_kayaking:
    role: agent
    says: the highlights are penguin watching kayaking among icebergs and zodiac landings
    size: 12
    examples:
      - the highlights are penguin watching kayaking among icebergs and zodiac landings
      - the highlights are penguin watching kayaking among icebergs and landings
      - then highlights are penguin watching kayaking among icebergs and zodiac london
  that_is_central_london_in_england:
    role: agent
    says: that is central london in england
    size: 11
    examples:
      - that is central london in england
      - that is central um london in england
  that_includes_flights_a_central_hotel_and_one:
    role: agent
    says: that includes flights a central hotel and one theater ticket
    size: 11
    examples:
      - that includes flights a central hotel and one theater ticket
      - that includes flights a central hotel and one
      - that includes flights um a central hotel and one take
      - flights a central hotel and one ticket make include
  it_comes_with_flights_a_central_hotel:
    role: agent
    says: it comes with flights a central hotel and one theater ticket
    size: 11
    examples:
      - it comes with flights a central hotel and one theater ticket
      - it comes with flights a central hotel and one theater takes
      - it come with nights a central hotel and one their ticket
      - it comes with nights a central hotel and one like
  twelve_hundred_dollars_in_total:
    role: agent
    says: twelve hundred dollars in total
    size: 11
    examples:
      - twelve hundred dollars in total
      - twelve hundred dollars in today
      - twelve hundred dollars total
      - twelve dollars in total
  it_lasts_fourteen_nights_just_so_you_can:
    role: agent
    says: it lasts fourteen nights just so you can compare
    size: 11
    examples:
      - it lasts fourteen nights just so you can compare
      - fourteen nights just so you can compare
      - that is fourteen nights just so you can compare
      - the trip is fourteen nights just so you can compare
      - it lasts course nights just so you can compare
      - fourteen nights just so you than compare
      - that hotel nights just so you can compare
  you_can_enjoy_camel_trekking_sandboarding_2:
    role: agent
    says: you can enjoy camel trekking sandboarding and stargazing
    size: 11
    examples:
      - you can enjoy camel trekking sandboarding and stargazing
      - you can enjoy camel trekking sandboarding end stargazing
  that_is_central_london_in_england_which:
    role: agent
    says: that is central london in england which is perfect for an adventurer
    size: 10
    examples:
      - that is central london in england which is perfect for an adventurer
      - it goes to central london in england which is perfect for an adventurer
      - you would be in central london in england which is perfect for an adventurer
      - you would bye in central london in england which is perfect for an adventurer
      - central london in england which is perfect for can adventurous
  you_get_flights_the_camel_caravan_tent_camps:
    role: agent
    says: you get flights the camel caravan tent camps and all meals
    size: 10
    examples:
      - you get flights the camel caravan tent camps and all meals
      - get flights the camel caravan tent camps and all meals
      - flights the camel caravan tent camps and all meals
      - you get flights the camel caravan tent camel and all meals it which good value own a student budget
  that_includes_flights_the_camel_caravan_tent_2:
    role: agent
    says: that includes flights the camel caravan tent camps and all meals which is good value on a student budget
    size: 10
    examples:
      - that includes flights the camel caravan tent camps and all meals which is good value on a student budget
      - that includes flights the camel caravan tent camps and all meals which is good value
      - you get flights the camel caravan tent camps and all meals which is good value on a student budget
      - it comes with flights the camel caravan tent camps and all meals which is good value on a student budget
      - tent camps and all meals which is good value on a student budget
      - it comes with flights the camel caravan tent camps and all meals which is good value
      - that includes flights he camel caravan tent camps end all meals which good value on a budget so
  that_is_five_nights:
    role: agent
    says: that is five nights
    size: 10
    examples:
      - that is five nights
  it_is_you_travel_on_your_own:
    role: agent
    says: it is you travel on your own with a city guide on the first day if that helps you decide
    size: 10
    examples:
      - it is you travel on your own with a city guide on the first day if that helps you decide
      - you travel on your own with a city guide on the first day if that helps you decide
      - you will be with you travel on your own with a city guide on the first day if that helps you decide
  you_will_be_with_about_a_hundred_passengers:
    role: agent
    says: you will be with about a hundred passengers and a team of naturalist guides
    size: 10
    examples:
      - you will be with about a hundred passengers and a team of naturalist guides
      - you will be about a hundred passengers and a team of naturalist guides
      - you will bye with about as hundred passengers and a team of naturalist guides
  it_is_about_a_hundred_passengers_2:
    role: agent
    says: it is about a hundred passengers and a team of naturalist guides just so you can compare
    size: 10
    examples:
      - it is about a hundred passengers and a team of naturalist guides just so you can compare
      - about a hundred passengers and a team of naturalist guides just so you can compare
      - you will be with about a hundred passengers and a team of naturalist guides just so you can compare
      - about a hundred adventure and a team on naturalist guides just so you can compare
      - you will be and with about a hundred adventure and team naturalist guides just so you can compare
  you_can_enjoy_museums_a_west_end_show:
    role: agent
    says: you can enjoy museums a west end show and a cruise on the thames
    size: 10
    examples:
      - you can enjoy museums a west end show and a cruise on the thames
      - enjoy museums a west end show and a cruise on the thames
  there_is_museums_a_west_end_show_3:
    role: agent
    says: there is museums a west end show and a cruise on the thames which is perfect for an adventurer
    size: 10
    examples:
      - there is museums a west end show and a cruise on the thames which is perfect for an adventurer
      - museums a west end show and a cruise on the thames which is perfect for an adventurer
      - the highlights are museums a west end show and a cruise on the thames which is perfect for an adventurer
      - you can enjoy museums a west end show and a cruise on the thames which is perfect for an adventurer
      - there is museums a west end show the and a cruise on the which is perfect for an adventurer
      - you can oh enjoy museums a west end show and you a cruise on the thames which is perfect an adventurer
      - there museums a west end show and a cruise one thames which is perfect from an the adventurer
      - museums west end she and a cruise on they thames which is perfect for an i adventurer
  you_can_enjoy_penguin_watching_kayaking_among:
    role: agent
    says: you can enjoy penguin watching kayaking among icebergs and zodiac landings
    size: 10
    examples:
      - you can enjoy penguin watching kayaking among icebergs and zodiac landings
      - enjoy penguin watching kayaking among icebergs and zodiac landings
      - you can enjoy penguin watching kayaking among comes zodiac landings
  you_can_enjoy_camel_trekking_sandboarding_3:
    role: agent
    says: you can enjoy camel trekking sandboarding and stargazing so you will get plenty of adventure
    size: 10
    examples:
      - you can enjoy camel trekking sandboarding and stargazing so you will get plenty of adventure
      - camel trekking sandboarding and stargazing so you will get plenty of adventure
      - there is camel trekking sandboarding and stargazing so you will get plenty of adventure
  that_is_the_antarctic_peninsula_sailing:
    role: agent
    says: that is the antarctic peninsula sailing from ushuaia
    size: 9
    examples:
      - that is the antarctic peninsula sailing from ushuaia
      - that is the antarctic peninsula sailing ushuaia
  you_get_your_cabin_all_meals:
    role: agent
    says: you get your cabin all meals and the expedition gear
    size: 9
    examples:
      - you get your cabin all meals and the expedition gear
      - you get your cabin all meals and gear
  it_comes_with_flights_a_central_hotel_2:
    role: agent
    says: it comes with flights a central hotel and one theater ticket which is good value on a student budget
    size: 9
    examples:
      - it comes with flights a central hotel and one theater ticket which is good value on a student budget
      - you get flights a central hotel and one theater ticket which is good value on a student budget
      - that includes flights a central hotel and one theater ticket which is good value on a student budget
      - flights a central hotel and one theater ticket are included which is good value on a student budget
      - it comes with flights a central hotel and money theater ticket which is go value on a tent budget
  it_costs_eight_thousand_dollars:
    role: agent
    says: it costs eight thousand dollars
    size: 9
    examples:
      - it costs eight thousand dollars
      - costs eight thousand dollars
  it_lasts_fourteen_nights:
    role: agent
    says: it lasts fourteen nights
    size: 9
    examples:
      - it lasts fourteen nights
      - it lasts fourteen eight
      - it lasts fourteen nights just no you can compare
  that_is_the_sahara_desert_in_morocco_starting:
    role: agent
    says: that is the sahara desert in morocco starting in marrakesh
    size: 8
    examples:
      - that is the sahara desert in morocco starting in marrakesh
      - that is the sahara desert
  your_cabin_all_meals_and_the_expedition_gear_2:
    role: agent
    says: your cabin all meals and the expedition gear are included so it should fit your budget
    size: 8
    examples:
      - your cabin all meals and the expedition gear are included so it should fit your budget
      - your cabin a all meals and the expedition gear are included so it should fit budget
      - that includes your cabin all meals and the expedition gear so it should fit your budget
      - you get your cabin all meals and the expedition gear so it should fit your budget
      - you yet your cabin all um meals and the expedition gear so it should fit your it budget the
  that_is_twelve_hundred_dollars_so_it_should:
    role: agent
    says: that is twelve hundred dollars so it should fit your budget
    size: 8
    examples:
      - that is twelve hundred dollars so it should fit your budget
      - the price is twelve hundred dollars so it should fit your budget
      - twelve hundred dollars in total so it should fit your budget
  eight_thousand_dollars_in_total:
    role: agent
    says: eight thousand dollars in total
    size: 8
    examples:
      - eight thousand dollars in total
      - eight thousand dollars in today
  that_is_twelve_hundred_dollars_which_is_good:
    role: agent
    says: that is twelve hundred dollars which is good value on a student budget
    size: 8
    examples:
      - that is twelve hundred dollars which is good value on a student budget
      - the price is twelve hundred dollars which is good value on a student budget
      - it costs twelve hundred dollars which is good value on a student budget
      - thank is twelve hundred a does which is good oh value on a student budget
  that_is_ten_days_just_so_you_can:
    role: agent
    says: that is ten days just so you can compare
    size: 8
    examples:
      - that is ten days just so you can compare
      - that his ten days just so you can compare
      - it lasts ten days just so you can compare
      - that is ten days just so could can camps
  that_is_five_nights_if_that_helps:
    role: agent
    says: that is five nights if that helps you decide
    size: 8
    examples:
      - that is five nights if that helps you decide
      - five nights if that helps you decide
      - the trip is five nights if that helps you decide
      - it lasts five nights if that helps you decide
      - five eight if that helps you decide
  three_thousand_dollars_in_total_which_is_good:
    role: agent
    says: three thousand dollars in total which is good value on a student budget
    size: 7
    examples:
      - three thousand dollars in total which is good value on a student budget
      - eight thousand dollars in total which is good value on a student budget
      - twelve hundred dollars in total which is good value on a student budget
      - three thousand dollars in oh total which is good value a student budget
  that_is_ten_days:
    role: agent
    says: that is ten days
    size: 7
    examples:
      - that is ten days
  the_trip_is_ten_days:
    role: agent
    says: the trip is ten days
    size: 7
    examples:
      - the trip is ten days
      - the trip is ten day
      - trip is ten days
  that_is_fourteen_nights_if_that_helps:
    role: agent
    says: that is fourteen nights if that helps you decide
    size: 7
    examples:
      - that is fourteen nights if that helps you decide
      - fourteen nights if that helps you decide
      - the trip is fourteen nights if that helps you decide
      - it lasts fourteen nights if that helps you decide
      - it lasts for nights if that helps you decide
  that_is_ten_days_if_that_helps:
    role: agent
    says: that is ten days if that helps you decide
    size: 7
    examples:
      - that is ten days if that helps you decide
      - ten days if that helps you decide
      - the trip is ten days if that helps you decide
      - it lasts ten days if that helps you decide
      - what its ten days if that helps you decide
  are_penguin_watching_kayaking_among_icebergs:
    role: agent
    says: are penguin watching kayaking among icebergs and zodiac landings which is perfect for an adventurer
    size: 7
    examples:
      - are penguin watching kayaking among icebergs and zodiac landings which is perfect for an adventurer
      - penguin watching kayaking among icebergs and zodiac landings which is perfect for an adventurer
      - the highlights are penguin watching kayaking among icebergs and zodiac landings which is perfect for an adventurer
      - there is penguin watching kayaking among icebergs and zodiac landings which is perfect for an adventurer
      - you can enjoy penguin watching kayaking among icebergs and zodiac landings which is perfect for an adventurer
  the_sahara_desert_in_morocco_starting_2:
    role: agent
    says: the sahara desert in morocco starting in marrakesh which is perfect for an adventurer
    size: 6
    examples:
      - the sahara desert in morocco starting in marrakesh which is perfect for an adventurer
      - it goes to the sahara desert in morocco starting in marrakesh which is perfect for an adventurer
      - you would be in the sahara desert in morocco starting in marrakesh which is perfect for an adventurer
      - that is the sahara desert fine morocco starting in marrakesh which is perfect more an adventurer
  it_comes_with_flights_a_central_hotel_3:
    role: agent
    says: it comes with flights a central hotel and one theater ticket so it should fit your budget
    size: 6
    examples:
      - it comes with flights a central hotel and one theater ticket so it should fit your budget
      - you get flights a central hotel and one theater ticket so it should fit your budget
      - it comes with flights a tent hotel and one theater ticket so it should fit your budget oh
      - group get flights a an tent hotel and come theater ticket so it should fit your budget
  the_trip_is_five_nights:
    role: agent
    says: the trip is five nights
    size: 6
    examples:
      - the trip is five nights
  about_a_hundred_passengers_and_a_team:
    role: agent
    says: about a hundred passengers and a team of naturalist guides if that helps you decide
    size: 6
    examples:
      - about a hundred passengers and a team of naturalist guides if that helps you decide
      - it is about a hundred passengers and a team of naturalist guides if that helps you decide
      - it is about a hundred passengers and a team of naturalist guides if helps decide
  there_is_penguin_watching_kayaking_among:
    role: agent
    says: there is penguin watching kayaking among icebergs and zodiac landings so you will get plenty of adventure
    size: 6
    examples:
      - there is penguin watching kayaking among icebergs and zodiac landings so you will get plenty of adventure
      - penguin watching kayaking among icebergs and zodiac landings so you will get plenty of adventure
      - you can enjoy penguin watching kayaking among icebergs and zodiac landings so you will get plenty of adventure
      - the highlights are penguin watching kayaking among icebergs and zodiac landings so you will get plenty of adventure
  that_includes_your_cabin_all_meals:
    role: agent
    says: that includes your cabin all meals and the expedition gear which is good value on a student budget
    size: 5
    examples:
      - that includes your cabin all meals and the expedition gear which is good value on a student budget
      - it comes with your cabin all meals and the expedition gear which is good value on a student budget
      - your cabin all meals and the expedition gear are included which is good value on a student budget
  the_price_is_eight_thousand_dollars:
    role: agent
    says: the price is eight thousand dollars
    size: 5
    examples:
      - the price is eight thousand dollars
      - the price is eight thousand compare
  it_goes_to_the_sahara_desert_in_morocco_2:
    role: agent
    says: it goes to the sahara desert in morocco starting in marrakesh so you will get plenty of adventure
    size: 6
    examples:
      - it goes to the sahara desert in morocco starting in marrakesh so you will get plenty of adventure
      - it goes to the sahara desert in morocco stargazing in it marrakesh so you will get plenty of adventure
  that_is_eight_thousand_dollars_so_it_should:
    role: agent
    says: that is eight thousand dollars so it should fit your budget
    size: 5
    examples:
      - that is eight thousand dollars so it should fit your budget
      - than is eight thousand dollars so it should fit your budget
      - the price is eight thousand dollars so it should fit your budget
      - it costs eight thousand dollars so it should fit your budget
      - it most eight thousand dollars so it should fit your budget
  that_is_eight_thousand_dollars_which_is_good:
    role: agent
    says: that is eight thousand dollars which is good value on a student budget
    size: 5
    examples:
      - that is eight thousand dollars which is good value on a student budget
      - the price is eight thousand dollars which is good value on a student budget
      - the price is eight thousand which is good value on a student
topics:
  closing:
    actions:
      - okay_that_s_a_great_choice
      - wonderful_let_s_get_you_booked
      - thanks_for_stopping
      - great_choice_i_ll_book
      - thank_you_for_coming_have_a_great_day
      - bye_have_a_nice_day
      - no_problem_take_your_time
      - it_comes_with_flights_a_central_hotel_3
      - let_s_book_the_trip_to_london
      - bye
      - thank_you_goodbye
      - i_d_like_to_book_the_london_package
      - thanks_for_your_help
      - okay_i_guess_i_ll_go
      - thanks_bye
      - let_s_book_the_sahara
      - i_think_i_ll_take_the_desert_trip
      - i_ll_think_about
      - i_ll_come_back_later
      - let_me_think_it_over
    triggers:
      - bye
      - thanks_bye
      - okay_i_guess_i_ll_go
      - let_me_think_it_over
      - i_d_like_to_book_the_london_package
      - let_s_book_the_trip_to_london
      - i_think_i_ll_take_the_desert_trip
      - thanks_for_stopping
      - thank_you_for_coming_have_a_great_day
      - bye_have_a_nice_day
      - okay_that_s_a_great_choice
      - wonderful_let_s_get_you_booked
      - great_choice_i_ll_book
      - no_problem_take_your_time
      - it_comes_with_flights_a_central_hotel_3
  london:
    actions:
      - you_travel_on_your_own_with_a_city
      - there_is_museums_a_west_end_show
      - central_london_in_england
      - there_is_museums_a_west_end_show_2
      - it_lasts_five_nights
      - flights_a_central_hotel_and_one_theater_ticket
      - the_price_is_twelve_hundred_dollars
      - it_goes_to_central_london_in_england_2
      - that_is_twelve_hundred_dollars
      - the_highlights_are_museums_a_west_end_show
      - it_comes_with_flights_a_central_hotel
      - it_costs_twelve_hundred_dollars
      - twelve_hundred_dollars_in_total
      - that_includes_flights_a_central_hotel_and_one
      - that_is_five_nights
      - you_can_enjoy_museums_a_west_end_show
      - that_is_twelve_hundred_dollars_which_is_good
      - that_is_twelve_hundred_dollars_so_it_should
      - that_is_five_nights_if_that_helps
      - the_trip_is_five_nights
      - okay_how_much_is_the_trip
      - how_much_is_the_city_break_in_london
      - sure_the_london_trip_visits_central_london
      - what_is_the_price_of_that_package
      - what_can_i_do_on_that_package
      - okay_how_much
      - the_london_trip_takes_you_to_central_london
      - the_london_trip_goes_to_central_london
      - what_activities_are_there_on_the_desert_trip
      - it_is_you_travel_on_your_own
      - it_comes_with_flights_a_central_hotel_2
      - you_will_be_with_you_travel
      - that_is_central_london_in_england_which
      - you_get_flights_a_central_hotel_and_one
      - there_is_museums_a_west_end_show_3
      - that_is_central_london_in_england
      - five_nights
      - that_is_central_london_in_england_2
    triggers:
      - you_travel_on_your_own_with_a_city
      - there_is_museums_a_west_end_show
      - sure_the_london_trip_visits_central_london
      - the_london_trip_goes_to_central_london
      - the_london_trip_takes_you_to_central_london
      - five_nights
      - you_get_flights_a_central_hotel_and_one
      - central_london_in_england
      - it_lasts_five_nights
      - the_price_is_twelve_hundred_dollars
      - you_will_be_with_you_travel
      - the_highlights_are_museums_a_west_end_show
      - there_is_museums_a_west_end_show_2
      - it_goes_to_central_london_in_england_2
      - flights_a_central_hotel_and_one_theater_ticket
      - that_is_twelve_hundred_dollars
      - it_costs_twelve_hundred_dollars
      - that_is_central_london_in_england
      - that_includes_flights_a_central_hotel_and_one
      - it_comes_with_flights_a_central_hotel
      - twelve_hundred_dollars_in_total
      - that_is_central_london_in_england_which
      - that_is_five_nights
      - it_is_you_travel_on_your_own
      - you_can_enjoy_museums_a_west_end_show
      - there_is_museums_a_west_end_show_3
      - it_comes_with_flights_a_central_hotel_2
      - that_is_twelve_hundred_dollars_so_it_should
      - that_is_twelve_hundred_dollars_which_is_good
      - that_is_five_nights_if_that_helps
      - the_trip_is_five_nights
      - that_is_central_london_in_england_2
    words:
      - london
      - city
      - break
  opening:
    actions:
      - there_are_three_trips_the_sahara_desert_trip
      - we_have_three_packages_the_sahara_desert_trip
      - i_understand
      - okay_i_see
      - great_let_me_help
      - good_morning_what_can
      - right_now_we_offer_the_sahara_desert_trip
      - sure_no_problem
      - hello_welcome_how_can_i_help
      - hi_how_can_i_help
      - hi_there_how_can_i_help_you_today
      - good_morning
      - i_haven_t_decided_anything_yet
      - what_vacations
      - i_m_a_student_so_i_don
      - what_trips
      - i_m_not_sure_what_i_want
      - hi
      - i_want_something_really_adventurous
      - hey
      - what_kind_of_packages_do_you_offer
      - i_love_adventure_and_extreme_stuff
      - i_m_just_collecting_some_information
      - uh_what_s_available
      - i_am_looking_for_something_cheap
      - hello_how
      - hi_2
      - hello
      - i_m_looking_for_a_crazy_vacation
    triggers:
      - hello_how
      - uh_what_s_available
      - hi_2
      - what_trips
      - what_kind_of_packages_do_you_offer
      - what_vacations
      - i_am_looking_for_something_cheap
      - good_morning_what_can
      - hello_welcome_how_can_i_help
      - there_are_three_trips_the_sahara_desert_trip
      - hi_how_can_i_help
      - we_have_three_packages_the_sahara_desert_trip
      - i_understand
      - okay_i_see
      - hi_there_how_can_i_help_you_today
      - great_let_me_help
      - sure_no_problem
      - right_now_we_offer_the_sahara_desert_trip
  desert:
    actions:
      - a_group_of_eight_travelers_with_a_desert
      - fourteen_nights
      - it_goes_to_the_sahara_desert_in_morocco
      - camel_trekking_sandboarding_and_stargazing
      - the_sahara_desert_in_morocco_starting
      - it_costs_three_thousand_dollars
      - you_will_be_with_a_group_of_eight
      - it_comes_with_flights_the_camel_caravan_tent
      - the_trip_is_fourteen_nights
      - that_is_three_thousand_dollars
      - there_is_camel_trekking_sandboarding
      - that_includes_flights_the_camel_caravan_tent
      - you_will_be_with_a_group_of_eight_2
      - that_is_fourteen_nights
      - it_lasts_fourteen_nights_just_so_you_can
      - you_get_flights_the_camel_caravan_tent_camps
      - flights_the_camel_caravan_tent_camps_and_all
      - you_can_enjoy_camel_trekking_sandboarding_2
      - that_includes_flights_the_camel_caravan_tent_2
      - you_can_enjoy_camel_trekking_sandboarding_3
      - that_is_the_sahara_desert_in_morocco_starting
      - the_sahara_desert_in_morocco_starting_2
      - the_sahara_desert_trip_goes_to_the_sahara
      - that_is_three_thousand_dollars_which_is_good
      - tell_me_about_the_sahara_desert_trip
      - that_is_three_thousand_dollars_so_it_should
      - where_exactly
      - where_is_the_trip_again
      - what_can_i_do_on_this_one
      - so_what_would_i_do_on_this_package
      - the_sahara_desert_trip_takes
      - so_uh_what_does_that_one_cost
      - what_comes_with_the_trip
      - does_the_sahara_desert_include_meals
      - so_where
      - sure_the_sahara_desert_trip_visits_the_sahara
      - who_else_goes_on_this_one
      - you_can_enjoy_camel_trekking_sandboarding
      - it_lasts_fourteen_nights
      - that_is_fourteen_nights_if_that_helps
      - three_thousand_dollars_in_total
      - it_goes_to_the_sahara_desert_in_morocco_2
    triggers:
      - a_group_of_eight_travelers_with_a_desert
      - the_sahara_desert_trip_goes_to_the_sahara
      - the_sahara_desert_trip_takes
      - sure_the_sahara_desert_trip_visits_the_sahara
      - fourteen_nights
      - it_goes_to_the_sahara_desert_in_morocco
      - camel_trekking_sandboarding_and_stargazing
      - it_costs_three_thousand_dollars
      - the_sahara_desert_in_morocco_starting
      - it_comes_with_flights_the_camel_caravan_tent
      - you_will_be_with_a_group_of_eight
      - that_is_three_thousand_dollars
      - the_trip_is_fourteen_nights
      - that_is_three_thousand_dollars_so_it_should
      - you_can_enjoy_camel_trekking_sandboarding
      - that_includes_flights_the_camel_caravan_tent
      - that_is_three_thousand_dollars_which_is_good
      - that_is_fourteen_nights
      - there_is_camel_trekking_sandboarding
      - flights_the_camel_caravan_tent_camps_and_all
      - three_thousand_dollars_in_total
      - you_will_be_with_a_group_of_eight_2
      - it_lasts_fourteen_nights_just_so_you_can
      - you_can_enjoy_camel_trekking_sandboarding_2
      - you_get_flights_the_camel_caravan_tent_camps
      - that_includes_flights_the_camel_caravan_tent_2
      - you_can_enjoy_camel_trekking_sandboarding_3
      - it_lasts_fourteen_nights
      - that_is_the_sahara_desert_in_morocco_starting
      - that_is_fourteen_nights_if_that_helps
      - the_sahara_desert_in_morocco_starting_2
      - it_goes_to_the_sahara_desert_in_morocco_2
    words:
      - desert
      - sahara
  antarctica:
    actions:
      - it_is_about_a_hundred_passengers
      - the_antarctic_peninsula_sailing_from_ushuaia
      - penguin_watching_kayaking_among_icebergs
      - that_is_eight_thousand_dollars
      - your_cabin_all_meals_and_the_expedition_gear
      - ten_days
      - you_would_be_in_the_antarctic_peninsula_sailing
      - the_highlights_are_penguin_watching_kayaking
      - you_will_be_with_about_a_hundred_passengers
      - you_can_enjoy_penguin_watching_kayaking_among
      - it_is_about_a_hundred_passengers_2
      - you_get_your_cabin_all_meals
      - that_is_the_antarctic_peninsula_sailing
      - eight_thousand_dollars_in_total
      - that_is_ten_days_just_so_you_can
      - that_is_ten_days_if_that_helps
      - the_trip_is_ten_days
      - about_a_hundred_passengers_and_a_team
      - the_price_is_eight_thousand_dollars
      - the_antarctic_cruise_goes_to_the_antarctic
      - how_much_is_the_boat_cruise_to_antarctica
      - how_long_is_that_one
      - your_cabin_all_meals_and_the_expedition_gear_2
      - sure_the_antarctic_cruise_visits_the_antarctic
      - the_antarctic_cruise_takes_you_to_the_antarctic
      - that_is_ten_days
      - that_includes_your_cabin_all_meals
      - it_costs_eight_thousand_dollars
      - there_is_penguin_watching_kayaking_among
      - are_penguin_watching_kayaking_among_icebergs
      - that_is_eight_thousand_dollars_so_it_should
      - that_is_eight_thousand_dollars_which_is_good
    triggers:
      - the_antarctic_cruise_takes_you_to_the_antarctic
      - it_is_about_a_hundred_passengers
      - the_antarctic_peninsula_sailing_from_ushuaia
      - penguin_watching_kayaking_among_icebergs
      - sure_the_antarctic_cruise_visits_the_antarctic
      - that_is_eight_thousand_dollars
      - your_cabin_all_meals_and_the_expedition_gear
      - ten_days
      - the_antarctic_cruise_goes_to_the_antarctic
      - you_would_be_in_the_antarctic_peninsula_sailing
      - the_highlights_are_penguin_watching_kayaking
      - you_will_be_with_about_a_hundred_passengers
      - it_is_about_a_hundred_passengers_2
      - you_can_enjoy_penguin_watching_kayaking_among
      - that_is_the_antarctic_peninsula_sailing
      - you_get_your_cabin_all_meals
      - it_costs_eight_thousand_dollars
      - your_cabin_all_meals_and_the_expedition_gear_2
      - eight_thousand_dollars_in_total
      - that_is_ten_days_just_so_you_can
      - that_is_ten_days
      - the_trip_is_ten_days
      - that_is_ten_days_if_that_helps
      - are_penguin_watching_kayaking_among_icebergs
      - about_a_hundred_passengers_and_a_team
      - there_is_penguin_watching_kayaking_among
      - that_includes_your_cabin_all_meals
      - the_price_is_eight_thousand_dollars
      - that_is_eight_thousand_dollars_so_it_should
      - that_is_eight_thousand_dollars_which_is_good
    words:
      - antarctica
      - cruise
      - boat
      - antarctic
rules:
  - rule: IF customer thanks_for_your_help THEN say bye_have_a_nice_day
    support: 13
    probability: 0.3714
    alternatives:
      thank_you_for_coming_have_a_great_day: 0.3143
      thanks_for_stopping: 0.3143
    source: compiled
    evidence:
      - travel-agent-0-000003#8
      - travel-agent-0-000008#9
      - travel-agent-0-000009#8
  - rule: IF customer bye THEN say thank_you_for_coming_have_a_great_day
    support: 15
    probability: 0.375
    alternatives:
      thanks_for_stopping: 0.375
      bye_have_a_nice_day: 0.25
    source: compiled
    evidence:
      - travel-agent-0-000001#39
      - travel-agent-0-000006#6
      - travel-agent-0-000011#9
  - rule: IF customer thanks_bye THEN say thank_you_for_coming_have_a_great_day
    support: 14
    probability: 0.3784
    alternatives:
      bye_have_a_nice_day: 0.3514
      thanks_for_stopping: 0.2703
    source: compiled
    evidence:
      - travel-agent-0-000005#7
      - travel-agent-0-000007#11
      - travel-agent-0-000010#11
  - rule: IF customer oh_nice THEN say is_there_anything_else_you_would
    support: 10
    probability: 0.3704
    alternatives:
      do_you_have_any_other_questions: 0.3333
      anything_else: 0.1481
    source: compiled
    evidence:
      - travel-agent-0-000001#22
      - travel-agent-0-000001#34
      - travel-agent-0-000001#35
  - rule: IF customer oh_nice, topic closing THEN say wonderful_let_s_get_you_booked
    support: 3
    probability: 0.3201
    alternatives:
      okay_that_s_a_great_choice: 0.3163
      great_choice_i_ll_book: 0.2958
    source: compiled
    evidence:
      - travel-agent-0-000004#14
      - travel-agent-0-000067#11
      - travel-agent-0-000090#13
  - rule: IF customer oh_nice, topic opening THEN say great_let_me_help
    support: 2
    probability: 0.8456
    alternatives:
      anything_else: 0.1544
    source: compiled
    evidence:
      - travel-agent-0-000019#4
      - travel-agent-0-000059#0
      - travel-agent-0-000089#5
  - rule: IF customer hey THEN say good_morning_what_can
    support: 8
    probability: 0.3333
    alternatives:
      hello_welcome_how_can_i_help: 0.25
      hi_how_can_i_help: 0.1667
    source: compiled
    evidence:
      - travel-agent-0-000005#0
      - travel-agent-0-000013#0
      - travel-agent-0-000014#0
  - rule: IF customer hey, topic london THEN say the_london_trip_goes_to_central_london
    support: 2
    probability: 0.2686
    alternatives:
      sure_the_london_trip_visits_central_london: 0.2595
      the_london_trip_takes_you_to_central_london: 0.2362
      that_is_twelve_hundred_dollars: 0.1635
    source: compiled
    evidence:
      - travel-agent-0-000076#5
      - travel-agent-0-000139#9
      - travel-agent-0-000170#9
  - rule: IF customer hey, topic desert THEN say the_sahara_desert_trip_goes_to_the_sahara
    support: 3
    probability: 0.3372
    alternatives:
      the_sahara_desert_trip_takes: 0.2946
      sure_the_sahara_desert_trip_visits_the_sahara: 0.2918
    source: compiled
    evidence:
      - travel-agent-0-000031#2
      - travel-agent-0-000096#3
      - travel-agent-0-000179#31
  - rule: IF customer hey, topic antarctica THEN say the_antarctic_cruise_takes_you_to_the_antarctic
    support: 2
    probability: 0.2323
    alternatives:
      sure_the_antarctic_cruise_visits_the_antarctic: 0.2244
      the_antarctic_cruise_goes_to_the_antarctic: 0.2097
      ten_days: 0.1482
    source: compiled
    evidence:
      - travel-agent-0-000020#4
      - travel-agent-0-000130#0
      - travel-agent-0-000136#3
  - rule: IF customer hi THEN say hi_how_can_i_help
    support: 7
    probability: 0.3333
    alternatives:
      hello_welcome_how_can_i_help: 0.2857
      hi_there_how_can_i_help_you_today: 0.2381
      good_morning_what_can: 0.1429
    source: compiled
    evidence:
      - travel-agent-0-000003#0
      - travel-agent-0-000017#0
      - travel-agent-0-000018#0
  - rule: IF customer hi, topic london THEN say it_costs_twelve_hundred_dollars
    support: 3
    probability: 0.1615
    alternatives:
      that_is_twelve_hundred_dollars: 0.1493
      that_is_twelve_hundred_dollars_which_is_good: 0.1456
      that_is_twelve_hundred_dollars_so_it_should: 0.1373
    source: compiled
    evidence:
      - travel-agent-0-000040#10
      - travel-agent-0-000137#6
      - travel-agent-0-000138#8
  - rule: IF customer hi, topic antarctica THEN say ten_days
    support: 2
    probability: 0.2762
    alternatives:
      that_is_eight_thousand_dollars: 0.2609
      eight_thousand_dollars_in_total: 0.2453
      that_is_eight_thousand_dollars_so_it_should: 0.2176
    source: compiled
    evidence:
      - travel-agent-0-000022#3
  - rule: IF customer hello THEN say hi_there_how_can_i_help_you_today
    support: 7
    probability: 0.3182
    alternatives:
      good_morning_what_can: 0.2273
      hello_welcome_how_can_i_help: 0.2273
      hi_how_can_i_help: 0.1364
    source: compiled
    evidence:
      - travel-agent-0-000012#14
      - travel-agent-0-000023#0
      - travel-agent-0-000025#0
  - rule: IF customer hello, topic london THEN say five_nights
    support: 4
    probability: 0.2553
    alternatives:
      that_is_five_nights_if_that_helps: 0.217
      that_is_five_nights: 0.2045
      it_lasts_five_nights: 0.1993
    source: compiled
    evidence:
      - travel-agent-0-000012#14
      - travel-agent-0-000046#3
      - travel-agent-0-000093#12
  - rule: IF customer hello, topic desert THEN say the_trip_is_fourteen_nights
    support: 3
    probability: 0.1571
    alternatives:
      that_is_fourteen_nights: 0.1508
      fourteen_nights: 0.1493
      it_lasts_fourteen_nights: 0.1393
    source: compiled
    evidence:
      - travel-agent-0-000030#0
      - travel-agent-0-000125#4
      - travel-agent-0-000169#2
  - rule: IF customer hello, topic antarctica THEN say ten_days
    support: 3
    probability: 0.2039
    alternatives:
      that_is_ten_days_just_so_you_can: 0.1777
      the_trip_is_ten_days: 0.1722
      that_is_ten_days_if_that_helps: 0.1608
    source: compiled
    evidence:
      - travel-agent-0-000092#3
      - travel-agent-0-000117#6
      - travel-agent-0-000121#14
  - rule: IF customer how_long_is_that_trip THEN say that_is_fourteen_nights_if_that_helps
    support: 3
    probability: 0.1364
    alternatives:
      the_trip_is_fourteen_nights: 0.1364
    source: compiled
    evidence:
      - travel-agent-0-000001#27
      - travel-agent-0-000001#29
      - travel-agent-0-000013#3
  - rule: IF customer how_long_is_that_trip, topic london THEN say five_nights
    support: 13
    probability: 0.1685
    alternatives:
      that_is_five_nights_if_that_helps: 0.159
      it_lasts_five_nights: 0.1476
      that_is_five_nights: 0.1443
    source: compiled
    evidence:
      - travel-agent-0-000033#3
      - travel-agent-0-000056#14
      - travel-agent-0-000074#13
  - rule: IF customer how_long_is_that_trip, topic antarctica THEN say ten_days
    support: 14
    probability: 0.1642
    alternatives:
      that_is_ten_days_just_so_you_can: 0.1599
      the_trip_is_ten_days: 0.1584
      that_is_ten_days: 0.1429
    source: compiled
    evidence:
      - travel-agent-0-000013#3
      - travel-agent-0-000022#12
      - travel-agent-0-000043#10
  - rule: IF customer thank_you_goodbye THEN say thanks_for_stopping
    support: 9
    probability: 0.4091
    alternatives:
      bye_have_a_nice_day: 0.3182
      thank_you_for_coming_have_a_great_day: 0.2727
    source: compiled
    evidence:
      - travel-agent-0-000002#0
      - travel-agent-0-000004#15
      - travel-agent-0-000026#11
  - rule: IF customer what_comes_with_that_one THEN say that_includes_flights_a_central_hotel_and_one
    support: 4
    probability: 0.2857
    alternatives:
      that_includes_flights_the_camel_caravan_tent: 0.2143
      that_includes_flights_the_camel_caravan_tent_2: 0.2143
      it_comes_with_flights_a_central_hotel: 0.1429
    source: compiled
    evidence:
      - travel-agent-0-000008#6
      - travel-agent-0-000016#7
      - travel-agent-0-000021#9
  - rule: IF customer what_comes_with_that_one, topic closing THEN say it_comes_with_flights_a_central_hotel_3
    support: 7
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000049#7
      - travel-agent-0-000105#7
  - rule: IF customer what_comes_with_that_one, topic london THEN say you_get_flights_a_central_hotel_and_one
    support: 11
    probability: 0.164
    alternatives:
      it_comes_with_flights_a_central_hotel_2: 0.152
      that_includes_flights_a_central_hotel_and_one: 0.1386
      flights_a_central_hotel_and_one_theater_ticket: 0.1357
    source: compiled
    evidence:
      - travel-agent-0-000047#4
      - travel-agent-0-000056#17
      - travel-agent-0-000121#12
  - rule: IF customer what_comes_with_that_one, topic desert THEN say it_comes_with_flights_the_camel_caravan_tent
    support: 11
    probability: 0.1536
    alternatives:
      that_includes_flights_the_camel_caravan_tent: 0.1472
      flights_the_camel_caravan_tent_camps_and_all: 0.1449
      that_includes_flights_the_camel_caravan_tent_2: 0.1426
    source: compiled
    evidence:
      - travel-agent-0-000008#6
      - travel-agent-0-000016#7
      - travel-agent-0-000040#21
  - rule: IF customer what_comes_with_that_one, topic antarctica THEN say your_cabin_all_meals_and_the_expedition_gear
    support: 10
    probability: 0.213
    alternatives:
      your_cabin_all_meals_and_the_expedition_gear_2: 0.1787
      you_get_your_cabin_all_meals: 0.1708
      that_includes_your_cabin_all_meals: 0.1284
    source: compiled
    evidence:
      - travel-agent-0-000021#9
      - travel-agent-0-000037#7
      - travel-agent-0-000095#6
  - rule: IF customer hello_how THEN say good_morning_what_can
    support: 10
    probability: 0.5
    alternatives:
      hello_welcome_how_can_i_help: 0.3
      hi_there_how_can_i_help_you_today: 0.2
    source: compiled
    evidence:
      - travel-agent-0-000019#0
      - travel-agent-0-000028#0
      - travel-agent-0-000037#0
  - rule: IF customer uh_what_s_available THEN say there_are_three_trips_the_sahara_desert_trip
    support: 9
    probability: 0.5
    alternatives:
      we_have_three_packages_the_sahara_desert_trip: 0.2778
      right_now_we_offer_the_sahara_desert_trip: 0.2222
    source: compiled
    evidence:
      - travel-agent-0-000005#2
      - travel-agent-0-000016#1
      - travel-agent-0-000019#2
  - rule: IF customer hi_2 THEN say hi_how_can_i_help
    support: 6
    probability: 0.3
    alternatives:
      hello_welcome_how_can_i_help: 0.25
      hi_there_how_can_i_help_you_today: 0.25
      good_morning_what_can: 0.2
    source: compiled
    evidence:
      - travel-agent-0-000020#0
      - travel-agent-0-000024#0
      - travel-agent-0-000034#0
  - rule: IF customer what_activities THEN say the_highlights_are_museums_a_west_end_show
    support: 6
    probability: 0.375
    alternatives:
      camel_trekking_sandboarding_and_stargazing: 0.25
      there_is_museums_a_west_end_show: 0.125
      there_is_museums_a_west_end_show_3: 0.125
    source: compiled
    evidence:
      - travel-agent-0-000002#4
      - travel-agent-0-000016#10
      - travel-agent-0-000019#8
  - rule: IF customer what_activities, topic opening THEN say i_understand
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000182#22
  - rule: IF customer what_activities, topic desert THEN say camel_trekking_sandboarding_and_stargazing
    support: 17
    probability: 0.2134
    alternatives:
      you_can_enjoy_camel_trekking_sandboarding_2: 0.2092
      you_can_enjoy_camel_trekking_sandboarding_3: 0.2013
      there_is_camel_trekking_sandboarding: 0.1881
    source: compiled
    evidence:
      - travel-agent-0-000016#10
      - travel-agent-0-000038#4
      - travel-agent-0-000066#13
  - rule: IF customer what_activities, topic antarctica THEN say penguin_watching_kayaking_among_icebergs
    support: 13
    probability: 0.2292
    alternatives:
      you_can_enjoy_penguin_watching_kayaking_among: 0.2159
      the_highlights_are_penguin_watching_kayaking: 0.2108
      there_is_penguin_watching_kayaking_among: 0.1907
    source: compiled
    evidence:
      - travel-agent-0-000019#8
      - travel-agent-0-000073#7
      - travel-agent-0-000117#5
  - rule: IF customer good_morning THEN say hello_welcome_how_can_i_help
    support: 7
    probability: 0.35
    alternatives:
      hi_how_can_i_help: 0.35
      good_morning_what_can: 0.15
      hi_there_how_can_i_help_you_today: 0.15
    source: compiled
    evidence:
      - travel-agent-0-000000#0
      - travel-agent-0-000007#7
      - travel-agent-0-000011#0
  - rule: IF customer okay_i_guess_i_ll_go THEN say okay_that_s_a_great_choice
    support: 8
    probability: 0.4
    alternatives:
      wonderful_let_s_get_you_booked: 0.4
      great_choice_i_ll_book: 0.2
    source: compiled
    evidence:
      - travel-agent-0-000005#6
      - travel-agent-0-000007#10
      - travel-agent-0-000009#7
  - rule: IF customer right THEN say is_there_anything_else_you_would
    support: 6
    probability: 0.4286
    alternatives:
      anything_else: 0.3571
      do_you_have_any_other_questions: 0.2143
    source: compiled
    evidence:
      - travel-agent-0-000001#13
      - travel-agent-0-000031#6
      - travel-agent-0-000044#5
  - rule: IF customer uh_huh THEN say is_there_anything_else_you_would
    support: 6
    probability: 0.4
    alternatives:
      anything_else: 0.3333
      do_you_have_any_other_questions: 0.1333
      okay_i_see: 0.1333
    source: compiled
    evidence:
      - travel-agent-0-000008#0
      - travel-agent-0-000011#6
      - travel-agent-0-000018#12
  - rule: IF customer uh_huh, topic opening THEN say okay_i_see
    support: 2
    probability: 0.3943
    alternatives:
      i_understand: 0.3045
      there_are_three_trips_the_sahara_desert_trip: 0.2523
    source: compiled
    evidence:
      - travel-agent-0-000008#0
      - travel-agent-0-000031#1
      - travel-agent-0-000104#0
  - rule: IF customer i_see THEN say do_you_have_any_other_questions
    support: 5
    probability: 0.3846
    alternatives:
      anything_else: 0.3077
      is_there_anything_else_you_would: 0.3077
    source: compiled
    evidence:
      - travel-agent-0-000012#15
      - travel-agent-0-000019#18
      - travel-agent-0-000026#6
  - rule: IF customer okay_and_how_long_is_the_trip THEN say that_is_ten_days
    support: 4
    probability: 0.3333
    alternatives:
      fourteen_nights: 0.1667
      it_lasts_fourteen_nights_just_so_you_can: 0.1667
      ten_days: 0.1667
    source: compiled
    evidence:
      - travel-agent-0-000006#4
      - travel-agent-0-000015#8
      - travel-agent-0-000024#11
  - rule: IF customer okay_and_how_long_is_the_trip, topic london THEN say five_nights
    support: 11
    probability: 0.1886
    alternatives:
      that_is_five_nights_if_that_helps: 0.1794
      it_lasts_five_nights: 0.1683
      that_is_five_nights: 0.1617
    source: compiled
    evidence:
      - travel-agent-0-000015#8
      - travel-agent-0-000054#12
      - travel-agent-0-000120#22
  - rule: IF customer okay_and_how_long_is_the_trip, topic desert THEN say the_trip_is_fourteen_nights
    support: 13
    probability: 0.1698
    alternatives:
      fourteen_nights: 0.1654
      that_is_fourteen_nights: 0.1642
      it_lasts_fourteen_nights: 0.1482
    source: compiled
    evidence:
      - travel-agent-0-000024#11
      - travel-agent-0-000069#3
      - travel-agent-0-000078#28
  - rule: IF customer who_would THEN say a_group_of_eight_travelers_with_a_desert
    support: 5
    probability: 0.3571
    alternatives:
      it_is_about_a_hundred_passengers: 0.2857
      it_is_about_a_hundred_passengers_2: 0.2143
      you_will_be_with_a_group_of_eight: 0.1429
    source: compiled
    evidence:
      - travel-agent-0-000001#11
      - travel-agent-0-000001#23
      - travel-agent-0-000019#5
  - rule: IF customer who_would, topic london THEN say you_travel_on_your_own_with_a_city
    support: 11
    probability: 0.2622
    alternatives:
      it_is_you_travel_on_your_own: 0.2143
      you_will_be_with_you_travel: 0.1877
    source: compiled
    evidence:
      - travel-agent-0-000054#3
      - travel-agent-0-000083#7
      - travel-agent-0-000120#16
  - rule: IF customer who_would, topic antarctica THEN say it_is_about_a_hundred_passengers
    support: 13
    probability: 0.232
    alternatives:
      you_will_be_with_about_a_hundred_passengers: 0.1786
      it_is_about_a_hundred_passengers_2: 0.1773
    source: compiled
    evidence:
      - travel-agent-0-000019#5
      - travel-agent-0-000023#3
      - travel-agent-0-000028#3
  - rule: IF customer what_do_i_get THEN say flights_the_camel_caravan_tent_camps_and_all
    support: 3
    probability: 0.3
    alternatives:
      you_get_flights_a_central_hotel_and_one: 0.3
      it_comes_with_flights_a_central_hotel: 0.2
      your_cabin_all_meals_and_the_expedition_gear: 0.2
    source: compiled
    evidence:
      - travel-agent-0-000001#24
      - travel-agent-0-000002#1
      - travel-agent-0-000004#6
  - rule: IF customer what_do_i_get, topic london THEN say you_get_flights_a_central_hotel_and_one
    support: 10
    probability: 0.2097
    alternatives:
      it_comes_with_flights_a_central_hotel_2: 0.1907
      flights_a_central_hotel_and_one_theater_ticket: 0.173
      that_includes_flights_a_central_hotel_and_one: 0.1635
    source: compiled
    evidence:
      - travel-agent-0-000040#16
      - travel-agent-0-000112#11
      - travel-agent-0-000139#7
  - rule: IF customer what_do_i_get, topic desert THEN say it_comes_with_flights_the_camel_caravan_tent
    support: 9
    probability: 0.1961
    alternatives:
      flights_the_camel_caravan_tent_camps_and_all: 0.1917
      that_includes_flights_the_camel_caravan_tent: 0.1875
      that_includes_flights_the_camel_caravan_tent_2: 0.1724
    source: compiled
    evidence:
      - travel-agent-0-000001#24
      - travel-agent-0-000004#6
      - travel-agent-0-000039#6
  - rule: IF customer what_do_i_get, topic antarctica THEN say your_cabin_all_meals_and_the_expedition_gear
    support: 9
    probability: 0.2798
    alternatives:
      your_cabin_all_meals_and_the_expedition_gear_2: 0.2261
      you_get_your_cabin_all_meals: 0.215
      that_includes_your_cabin_all_meals: 0.1786
    source: compiled
    evidence:
      - travel-agent-0-000008#4
      - travel-agent-0-000062#8
      - travel-agent-0-000094#6
  - rule: IF customer and_the_length_of_that_one THEN say it_lasts_five_nights
    support: 2
    probability: 0.25
    alternatives:
      that_is_five_nights: 0.25
      that_is_fourteen_nights_if_that_helps: 0.25
      the_trip_is_five_nights: 0.25
    source: compiled
    evidence:
      - travel-agent-0-000023#6
      - travel-agent-0-000037#11
      - travel-agent-0-000040#5
  - rule: IF customer and_the_length_of_that_one, topic london THEN say five_nights
    support: 7
    probability: 0.1393
    alternatives:
      that_is_five_nights_if_that_helps: 0.128
      that_is_five_nights: 0.1217
      it_lasts_five_nights: 0.1172
    source: compiled
    evidence:
      - travel-agent-0-000048#10
      - travel-agent-0-000055#6
      - travel-agent-0-000056#16
  - rule: IF customer and_the_length_of_that_one, topic desert THEN say the_trip_is_fourteen_nights
    support: 7
    probability: 0.1365
    alternatives:
      that_is_fourteen_nights: 0.1319
      fourteen_nights: 0.1295
      it_lasts_fourteen_nights: 0.1212
    source: compiled
    evidence:
      - travel-agent-0-000037#11
      - travel-agent-0-000056#3
      - travel-agent-0-000116#13
  - rule: IF customer and_the_length_of_that_one, topic antarctica THEN say ten_days
    support: 7
    probability: 0.1306
    alternatives:
      that_is_ten_days_just_so_you_can: 0.1201
      the_trip_is_ten_days: 0.1181
      that_is_ten_days_if_that_helps: 0.1121
    source: compiled
    evidence:
      - travel-agent-0-000023#6
      - travel-agent-0-000054#4
      - travel-agent-0-000059#3
  - rule: IF customer i_want_something_really_adventurous THEN say i_understand
    support: 3
    probability: 0.3
    alternatives:
      sure_no_problem: 0.3
      great_let_me_help: 0.2
      okay_i_see: 0.2
    source: compiled
    evidence:
      - travel-agent-0-000004#2
      - travel-agent-0-000012#0
      - travel-agent-0-000017#1
  - rule: IF customer i_want_something_really_adventurous, topic london THEN say the_london_trip_goes_to_central_london
    support: 3
    probability: 0.1381
    alternatives:
      sure_the_london_trip_visits_central_london: 0.1313
      the_london_trip_takes_you_to_central_london: 0.1274
    source: compiled
    evidence:
      - travel-agent-0-000024#8
      - travel-agent-0-000050#4
      - travel-agent-0-000100#9
  - rule: IF customer i_want_something_really_adventurous, topic opening THEN say sure_no_problem
    support: 6
    probability: 0.191
    alternatives:
      great_let_me_help: 0.1866
      okay_i_see: 0.1842
      i_understand: 0.1615
    source: compiled
    evidence:
      - travel-agent-0-000004#2
      - travel-agent-0-000012#0
      - travel-agent-0-000017#1
  - rule: IF customer i_want_something_really_adventurous, topic desert THEN say the_sahara_desert_trip_goes_to_the_sahara
    support: 2
    probability: 0.1305
    alternatives:
      sure_the_sahara_desert_trip_visits_the_sahara: 0.1185
      the_sahara_desert_trip_takes: 0.1157
    source: compiled
    evidence:
      - travel-agent-0-000160#4
  - rule: IF customer i_want_something_really_adventurous, topic antarctica THEN say the_antarctic_cruise_takes_you_to_the_antarctic
    support: 2
    probability: 0.1627
    alternatives:
      sure_the_antarctic_cruise_visits_the_antarctic: 0.1549
      the_antarctic_cruise_goes_to_the_antarctic: 0.1487
    source: compiled
    evidence:
      - travel-agent-0-000182#2
  - rule: IF customer how_many_nights_is_that_trip THEN say that_is_fourteen_nights
    support: 4
    probability: 0.3636
    alternatives:
      it_lasts_five_nights: 0.2727
      fourteen_nights: 0.1818
      it_lasts_fourteen_nights: 0.1818
    source: compiled
    evidence:
      - travel-agent-0-000010#8
      - travel-agent-0-000012#12
      - travel-agent-0-000016#9
  - rule: IF customer how_many_nights_is_that_trip, topic london THEN say five_nights
    support: 10
    probability: 0.1876
    alternatives:
      that_is_five_nights_if_that_helps: 0.1814
      it_lasts_five_nights: 0.1745
      that_is_five_nights: 0.1614
    source: compiled
    evidence:
      - travel-agent-0-000019#12
      - travel-agent-0-000047#5
      - travel-agent-0-000111#18
  - rule: IF customer how_many_nights_is_that_trip, topic antarctica THEN say ten_days
    support: 10
    probability: 0.1829
    alternatives:
      that_is_ten_days_just_so_you_can: 0.1805
      the_trip_is_ten_days: 0.1788
      that_is_ten_days_if_that_helps: 0.1616
    source: compiled
    evidence:
      - travel-agent-0-000023#17
      - travel-agent-0-000102#8
      - travel-agent-0-000153#7
  - rule: IF customer who_else_goes_on_that_one THEN say a_group_of_eight_travelers_with_a_desert
    support: 5
    probability: 0.3333
    alternatives:
      you_travel_on_your_own_with_a_city: 0.3333
      you_will_be_with_you_travel: 0.2
      it_is_about_a_hundred_passengers: 0.1333
    source: compiled
    evidence:
      - travel-agent-0-000002#9
      - travel-agent-0-000010#2
      - travel-agent-0-000024#9
  - rule: IF customer who_else_goes_on_that_one, topic london THEN say you_travel_on_your_own_with_a_city
    support: 13
    probability: 0.3536
    alternatives:
      it_is_you_travel_on_your_own: 0.2882
      you_will_be_with_you_travel: 0.2538
    source: compiled
    evidence:
      - travel-agent-0-000010#2
      - travel-agent-0-000038#5
      - travel-agent-0-000062#10
  - rule: IF customer who_else_goes_on_that_one, topic antarctica THEN say it_is_about_a_hundred_passengers
    support: 12
    probability: 0.3231
    alternatives:
      you_will_be_with_about_a_hundred_passengers: 0.2462
      it_is_about_a_hundred_passengers_2: 0.2269
      about_a_hundred_passengers_and_a_team: 0.1218
    source: compiled
    evidence:
      - travel-agent-0-000002#9
      - travel-agent-0-000039#4
      - travel-agent-0-000078#17
  - rule: IF customer i_ll_come_back_later THEN say of_course_here_is_a_brochure
    support: 6
    probability: 0.4
    alternatives:
      sure_come_back_any_time: 0.3333
      no_problem_take_your_time: 0.2667
    source: compiled
    evidence:
      - travel-agent-0-000001#38
      - travel-agent-0-000003#7
      - travel-agent-0-000044#7
  - rule: IF customer i_ll_come_back_later, topic closing THEN say no_problem_take_your_time
    support: 12
    probability: 0.4232
    alternatives:
      okay_that_s_a_great_choice: 0.133
      wonderful_let_s_get_you_booked: 0.1322
      great_choice_i_ll_book: 0.1284
    source: compiled
    evidence:
      - travel-agent-0-000072#14
      - travel-agent-0-000112#12
      - travel-agent-0-000135#11
  - rule: IF customer what_is_included_in_that_one THEN say it_comes_with_flights_the_camel_caravan_tent
    support: 3
    probability: 0.2308
    alternatives:
      it_costs_eight_thousand_dollars: 0.1538
      that_includes_flights_a_central_hotel_and_one: 0.1538
      you_get_your_cabin_all_meals: 0.1538
    source: compiled
    evidence:
      - travel-agent-0-000002#5
      - travel-agent-0-000007#1
      - travel-agent-0-000018#11
  - rule: IF customer what_is_included_in_that_one, topic london THEN say you_get_flights_a_central_hotel_and_one
    support: 8
    probability: 0.19
    alternatives:
      it_comes_with_flights_a_central_hotel_2: 0.1859
      flights_a_central_hotel_and_one_theater_ticket: 0.1745
      that_includes_flights_a_central_hotel_and_one: 0.1598
    source: compiled
    evidence:
      - travel-agent-0-000002#5
      - travel-agent-0-000180#8
      - travel-agent-0-000191#5
  - rule: IF customer what_is_included_in_that_one, topic antarctica THEN say your_cabin_all_meals_and_the_expedition_gear
    support: 10
    probability: 0.2005
    alternatives:
      your_cabin_all_meals_and_the_expedition_gear_2: 0.1705
      you_get_your_cabin_all_meals: 0.1622
      that_includes_your_cabin_all_meals: 0.1187
    source: compiled
    evidence:
      - travel-agent-0-000018#11
      - travel-agent-0-000075#4
      - travel-agent-0-000088#7
  - rule: IF customer what_trips THEN say we_have_three_packages_the_sahara_desert_trip
    support: 9
    probability: 0.4286
    alternatives:
      right_now_we_offer_the_sahara_desert_trip: 0.3333
      there_are_three_trips_the_sahara_desert_trip: 0.2381
    source: compiled
    evidence:
      - travel-agent-0-000001#2
      - travel-agent-0-000006#1
      - travel-agent-0-000009#2
  - rule: IF customer what_kind_of_packages_do_you_offer THEN say there_are_three_trips_the_sahara_desert_trip
    support: 8
    probability: 0.4444
    alternatives:
      we_have_three_packages_the_sahara_desert_trip: 0.3333
      right_now_we_offer_the_sahara_desert_trip: 0.2222
    source: compiled
    evidence:
      - travel-agent-0-000007#2
      - travel-agent-0-000012#2
      - travel-agent-0-000054#2
  - rule: IF customer what THEN say there_is_museums_a_west_end_show
    support: 4
    probability: 0.4
    alternatives:
      camel_trekking_sandboarding_and_stargazing: 0.2
      penguin_watching_kayaking_among_icebergs: 0.2
      there_is_museums_a_west_end_show_3: 0.2
    source: compiled
    evidence:
      - travel-agent-0-000015#5
      - travel-agent-0-000042#6
      - travel-agent-0-000050#2
  - rule: IF customer what, topic desert THEN say camel_trekking_sandboarding_and_stargazing
    support: 11
    probability: 0.197
    alternatives:
      you_can_enjoy_camel_trekking_sandboarding_2: 0.1934
      you_can_enjoy_camel_trekking_sandboarding_3: 0.1867
      there_is_camel_trekking_sandboarding: 0.177
    source: compiled
    evidence:
      - travel-agent-0-000072#7
      - travel-agent-0-000102#5
      - travel-agent-0-000116#10
  - rule: IF customer what, topic antarctica THEN say penguin_watching_kayaking_among_icebergs
    support: 10
    probability: 0.2195
    alternatives:
      you_can_enjoy_penguin_watching_kayaking_among: 0.202
      the_highlights_are_penguin_watching_kayaking: 0.1948
      there_is_penguin_watching_kayaking_among: 0.1785
    source: compiled
    evidence:
      - travel-agent-0-000050#2
      - travel-agent-0-000102#9
      - travel-agent-0-000121#7
  - rule: IF customer i_need_some_time_to_decide THEN say sure_come_back_any_time
    support: 6
    probability: 0.6
    alternatives:
      no_problem_take_your_time: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000001#0
      - travel-agent-0-000011#8
      - travel-agent-0-000024#6
  - rule: IF customer i_need_some_time_to_decide, topic closing THEN say no_problem_take_your_time
    support: 10
    probability: 0.7146
    alternatives:
      sure_come_back_any_time: 0.1926
    source: compiled
    evidence:
      - travel-agent-0-000011#8
      - travel-agent-0-000103#12
      - travel-agent-0-000109#11
  - rule: IF customer i_need_some_time_to_decide, topic opening THEN say hello_welcome_how_can_i_help
    support: 3
    probability: 0.255
    alternatives:
      hi_there_how_can_i_help_you_today: 0.2359
      good_morning_what_can: 0.2286
      hi_how_can_i_help: 0.2082
    source: compiled
    evidence:
      - travel-agent-0-000001#0
      - travel-agent-0-000058#0
      - travel-agent-0-000082#6
  - rule: IF customer i_haven_t_decided_anything_yet THEN say great_let_me_help
    support: 5
    probability: 0.4167
    alternatives:
      sure_no_problem: 0.4167
      i_understand: 0.1667
    source: compiled
    evidence:
      - travel-agent-0-000000#1
      - travel-agent-0-000015#1
      - travel-agent-0-000022#20
  - rule: IF customer where_exactly THEN say that_is_the_sahara_desert_in_morocco_starting
    support: 3
    probability: 0.2308
    alternatives:
      central_london_in_england: 0.1538
      the_sahara_desert_in_morocco_starting: 0.1538
      the_sahara_desert_in_morocco_starting_2: 0.1538
    source: compiled
    evidence:
      - travel-agent-0-000001#21
      - travel-agent-0-000012#3
      - travel-agent-0-000019#13
  - rule: IF customer where_exactly, topic london THEN say central_london_in_england
    support: 9
    probability: 0.1818
    alternatives:
      that_is_central_london_in_england_2: 0.1715
      that_is_central_london_in_england: 0.1648
      it_goes_to_central_london_in_england_2: 0.1634
    source: compiled
    evidence:
      - travel-agent-0-000111#13
      - travel-agent-0-000120#25
      - travel-agent-0-000136#2
  - rule: IF customer where_exactly, topic desert THEN say the_sahara_desert_in_morocco_starting
    support: 9
    probability: 0.2031
    alternatives:
      it_goes_to_the_sahara_desert_in_morocco: 0.1987
      the_sahara_desert_in_morocco_starting_2: 0.1843
      that_is_the_sahara_desert_in_morocco_starting: 0.1502
    source: compiled
    evidence:
      - travel-agent-0-000001#21
      - travel-agent-0-000012#3
      - travel-agent-0-000019#13
  - rule: IF customer where_exactly, topic antarctica THEN say the_antarctic_peninsula_sailing_from_ushuaia
    support: 9
    probability: 0.3517
    alternatives:
      you_would_be_in_the_antarctic_peninsula_sailing: 0.328
      that_is_the_antarctic_peninsula_sailing: 0.3069
    source: compiled
    evidence:
      - travel-agent-0-000021#10
      - travel-agent-0-000023#7
      - travel-agent-0-000146#6
  - rule: IF customer can_you_tell_me_more_about_the_sahara THEN say the_sahara_desert_trip_takes
    support: 6
    probability: 0.4286
    alternatives:
      sure_the_sahara_desert_trip_visits_the_sahara: 0.2143
      the_london_trip_goes_to_central_london: 0.2143
      the_sahara_desert_trip_goes_to_the_sahara: 0.1429
    source: compiled
    evidence:
      - travel-agent-0-000002#6
      - travel-agent-0-000011#3
      - travel-agent-0-000013#1
  - rule: IF customer can_you_tell_me_more_about_the_sahara, topic closing THEN say thank_you_for_coming_have_a_great_day
    support: 2
    probability: 0.3345
    alternatives:
      thanks_for_stopping: 0.3345
      bye_have_a_nice_day: 0.331
    source: compiled
    evidence:
      - travel-agent-0-000058#4
      - travel-agent-0-000181#2
  - rule: IF customer can_you_tell_me_more_about_the_sahara, topic london THEN say the_london_trip_goes_to_central_london
    support: 12
    probability: 0.2857
    alternatives:
      sure_the_london_trip_visits_central_london: 0.2774
      the_london_trip_takes_you_to_central_london: 0.2608
    source: compiled
    evidence:
      - travel-agent-0-000026#8
      - travel-agent-0-000060#4
      - travel-agent-0-000062#9
  - rule: IF customer can_you_tell_me_more_about_the_sahara, topic antarctica THEN say the_antarctic_cruise_takes_you_to_the_antarctic
    support: 11
    probability: 0.311
    alternatives:
      sure_the_antarctic_cruise_visits_the_antarctic: 0.2858
      the_antarctic_cruise_goes_to_the_antarctic: 0.2725
    source: compiled
    evidence:
      - travel-agent-0-000002#6
  - rule: IF customer hmm THEN say do_you_have_any_other_questions
    support: 8
    probability: 0.4706
    alternatives:
      anything_else: 0.2941
      is_there_anything_else_you_would: 0.2353
    source: compiled
    evidence:
      - travel-agent-0-000007#5
      - travel-agent-0-000009#4
      - travel-agent-0-000014#5
  - rule: IF customer i_m_looking_for_a_crazy_vacation THEN say okay_i_see
    support: 6
    probability: 0.4286
    alternatives:
      i_understand: 0.2857
      great_let_me_help: 0.1429
      sure_no_problem: 0.1429
    source: compiled
    evidence:
      - travel-agent-0-000025#1
      - travel-agent-0-000027#1
      - travel-agent-0-000040#1
  - rule: IF customer i_m_looking_for_a_crazy_vacation, topic london THEN say there_is_museums_a_west_end_show
    support: 2
    probability: 0.2278
    alternatives:
      you_can_enjoy_museums_a_west_end_show: 0.1758
      there_is_museums_a_west_end_show_3: 0.1752
      there_is_museums_a_west_end_show_2: 0.1703
    source: compiled
    evidence:
      - travel-agent-0-000044#1
      - travel-agent-0-000170#7
  - rule: IF customer i_m_looking_for_a_crazy_vacation, topic antarctica THEN say penguin_watching_kayaking_among_icebergs
    support: 2
    probability: 0.2361
    alternatives:
      you_can_enjoy_penguin_watching_kayaking_among: 0.2101
      the_highlights_are_penguin_watching_kayaking: 0.2033
      there_is_penguin_watching_kayaking_among: 0.1865
    source: compiled
    evidence:
      - travel-agent-0-000141#4
  - rule: IF customer will_there_be_other_people THEN say it_is_about_a_hundred_passengers
    support: 5
    probability: 0.3846
    alternatives:
      you_travel_on_your_own_with_a_city: 0.3846
      you_will_be_with_a_group_of_eight: 0.2308
    source: compiled
    evidence:
      - travel-agent-0-000000#4
      - travel-agent-0-000022#11
      - travel-agent-0-000023#15
  - rule: IF customer will_there_be_other_people, topic london THEN say you_travel_on_your_own_with_a_city
    support: 13
    probability: 0.3828
    alternatives:
      it_is_you_travel_on_your_own: 0.3089
      you_will_be_with_you_travel: 0.2567
    source: compiled
    evidence:
      - travel-agent-0-000041#5
      - travel-agent-0-000056#19
      - travel-agent-0-000117#2
  - rule: IF customer will_there_be_other_people, topic desert THEN say a_group_of_eight_travelers_with_a_desert
    support: 12
    probability: 0.3901
    alternatives:
      you_will_be_with_a_group_of_eight: 0.3472
      you_will_be_with_a_group_of_eight_2: 0.2627
    source: compiled
    evidence:
      - travel-agent-0-000082#3
      - travel-agent-0-000090#11
      - travel-agent-0-000164#3
  - rule: IF customer what_is_the_price_of_that_package THEN say the_price_is_twelve_hundred_dollars
    support: 3
    probability: 0.2727
    alternatives:
      that_is_eight_thousand_dollars_which_is_good: 0.1818
      that_is_three_thousand_dollars_so_it_should: 0.1818
      that_is_three_thousand_dollars_which_is_good: 0.1818
    source: compiled
    evidence:
      - travel-agent-0-000010#4
      - travel-agent-0-000022#8
      - travel-agent-0-000024#10
  - rule: IF customer what_is_the_price_of_that_package, topic desert THEN say that_is_three_thousand_dollars_so_it_should
    support: 11
    probability: 0.18
    alternatives:
      it_costs_three_thousand_dollars: 0.1602
      that_is_three_thousand_dollars_which_is_good: 0.1534
      that_is_three_thousand_dollars: 0.1533
    source: compiled
    evidence:
      - travel-agent-0-000048#8
      - travel-agent-0-000055#11
      - travel-agent-0-000090#10
  - rule: IF customer what_is_the_price_of_that_package, topic antarctica THEN say eight_thousand_dollars_in_total
    support: 10
    probability: 0.1666
    alternatives:
      that_is_eight_thousand_dollars: 0.1585
      it_costs_eight_thousand_dollars: 0.1515
      that_is_eight_thousand_dollars_so_it_should: 0.1453
    source: compiled
    evidence:
      - travel-agent-0-000022#8
      - travel-agent-0-000079#4
      - travel-agent-0-000097#5
  - rule: IF customer let_me_think_it_over THEN say sure_come_back_any_time
    support: 6
    probability: 0.375
    alternatives:
      no_problem_take_your_time: 0.3125
      of_course_here_is_a_brochure: 0.1875
      do_you_have_any_other_questions: 0.125
    source: compiled
    evidence:
      - travel-agent-0-000008#8
      - travel-agent-0-000054#7
      - travel-agent-0-000058#17
  - rule: IF customer let_me_think_it_over, topic closing THEN say no_problem_take_your_time
    support: 12
    probability: 0.4288
    alternatives:
      wonderful_let_s_get_you_booked: 0.1306
      great_choice_i_ll_book: 0.1305
      okay_that_s_a_great_choice: 0.1302
    source: compiled
    evidence:
      - travel-agent-0-000008#8
      - travel-agent-0-000058#17
      - travel-agent-0-000080#8
  - rule: IF customer does_that_trip_include_meals THEN say your_cabin_all_meals_and_the_expedition_gear
    support: 4
    probability: 0.2667
    alternatives:
      you_get_your_cabin_all_meals: 0.2
      flights_a_central_hotel_and_one_theater_ticket: 0.1333
      it_comes_with_flights_the_camel_caravan_tent: 0.1333
    source: compiled
    evidence:
      - travel-agent-0-000001#26
      - travel-agent-0-000013#2
      - travel-agent-0-000040#24
  - rule: IF customer does_that_trip_include_meals, topic closing THEN say it_comes_with_flights_a_central_hotel_3
    support: 9
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000114#5
  - rule: IF customer does_that_trip_include_meals, topic london THEN say you_get_flights_a_central_hotel_and_one
    support: 11
    probability: 0.2333
    alternatives:
      it_comes_with_flights_a_central_hotel_2: 0.2244
      flights_a_central_hotel_and_one_theater_ticket: 0.2157
      that_includes_flights_a_central_hotel_and_one: 0.1816
    source: compiled
    evidence:
      - travel-agent-0-000055#7
      - travel-agent-0-000056#12
      - travel-agent-0-000072#5
  - rule: IF customer does_that_trip_include_meals, topic desert THEN say it_comes_with_flights_the_camel_caravan_tent
    support: 13
    probability: 0.2299
    alternatives:
      that_includes_flights_the_camel_caravan_tent_2: 0.2044
      you_get_flights_the_camel_caravan_tent_camps: 0.1958
      flights_the_camel_caravan_tent_camps_and_all: 0.1872
    source: compiled
    evidence:
      - travel-agent-0-000001#26
      - travel-agent-0-000131#3
      - travel-agent-0-000142#12
  - rule: IF customer my_budget_is_pretty_small THEN say great_let_me_help
    support: 3
    probability: 0.375
    alternatives:
      okay_i_see: 0.375
      sure_no_problem: 0.25
    source: compiled
    evidence:
      - travel-agent-0-000011#4
      - travel-agent-0-000032#1
      - travel-agent-0-000055#0
  - rule: IF customer so_where_is_that_one THEN say the_sahara_desert_in_morocco_starting
    support: 4
    probability: 0.3636
    alternatives:
      the_antarctic_peninsula_sailing_from_ushuaia: 0.2727
      that_is_central_london_in_england_2: 0.1818
      that_is_central_london_in_england_which: 0.1818
    source: compiled
    evidence:
      - travel-agent-0-000024#1
      - travel-agent-0-000025#3
      - travel-agent-0-000038#3
  - rule: IF customer so_where_is_that_one, topic london THEN say central_london_in_england
    support: 8
    probability: 0.1806
    alternatives:
      that_is_central_london_in_england_2: 0.1781
      that_is_central_london_in_england_which: 0.1682
      it_goes_to_central_london_in_england_2: 0.1682
    source: compiled
    evidence:
      - travel-agent-0-000025#3
      - travel-agent-0-000038#7
      - travel-agent-0-000040#12
  - rule: IF customer so_where_is_that_one, topic antarctica THEN say the_antarctic_peninsula_sailing_from_ushuaia
    support: 9
    probability: 0.3828
    alternatives:
      you_would_be_in_the_antarctic_peninsula_sailing: 0.313
      that_is_the_antarctic_peninsula_sailing: 0.3041
    source: compiled
    evidence:
      - travel-agent-0-000024#1
      - travel-agent-0-000071#8
      - travel-agent-0-000078#7
  - rule: IF customer okay THEN say anything_else
    support: 7
    probability: 0.3889
    alternatives:
      do_you_have_any_other_questions: 0.3333
      is_there_anything_else_you_would: 0.2778
    source: compiled
    evidence:
      - travel-agent-0-000001#17
      - travel-agent-0-000002#8
      - travel-agent-0-000016#5
  - rule: IF customer what_vacations THEN say there_are_three_trips_the_sahara_desert_trip
    support: 8
    probability: 0.4706
    alternatives:
      we_have_three_packages_the_sahara_desert_trip: 0.2941
      right_now_we_offer_the_sahara_desert_trip: 0.2353
    source: compiled
    evidence:
      - travel-agent-0-000000#2
      - travel-agent-0-000021#2
      - travel-agent-0-000033#1
  - rule: IF customer what_can THEN say penguin_watching_kayaking_among_icebergs
    support: 3
    probability: 0.2727
    alternatives:
      are_penguin_watching_kayaking_among_icebergs: 0.1818
      there_is_museums_a_west_end_show_2: 0.1818
      you_can_enjoy_camel_trekking_sandboarding_3: 0.1818
    source: compiled
    evidence:
      - travel-agent-0-000012#11
      - travel-agent-0-000015#13
      - travel-agent-0-000018#8
  - rule: IF customer what_can, topic london THEN say there_is_museums_a_west_end_show
    support: 11
    probability: 0.2221
    alternatives:
      you_can_enjoy_museums_a_west_end_show: 0.1783
      there_is_museums_a_west_end_show_3: 0.1756
      there_is_museums_a_west_end_show_2: 0.1719
    source: compiled
    evidence:
      - travel-agent-0-000053#12
      - travel-agent-0-000096#9
      - travel-agent-0-000120#29
  - rule: IF customer what_can, topic desert THEN say camel_trekking_sandboarding_and_stargazing
    support: 12
    probability: 0.18
    alternatives:
      you_can_enjoy_camel_trekking_sandboarding_2: 0.1766
      you_can_enjoy_camel_trekking_sandboarding_3: 0.1718
      there_is_camel_trekking_sandboarding: 0.1642
    source: compiled
    evidence:
      - travel-agent-0-000012#11
      - travel-agent-0-000051#12
      - travel-agent-0-000114#14
  - rule: IF customer so_what_would THEN say there_is_museums_a_west_end_show
    support: 5
    probability: 0.4545
    alternatives:
      penguin_watching_kayaking_among_icebergs: 0.1818
      you_can_enjoy_camel_trekking_sandboarding_2: 0.1818
      you_can_enjoy_penguin_watching_kayaking_among: 0.1818
    source: compiled
    evidence:
      - travel-agent-0-000022#4
      - travel-agent-0-000024#4
      - travel-agent-0-000034#4
  - rule: IF customer so_what_would, topic desert THEN say camel_trekking_sandboarding_and_stargazing
    support: 11
    probability: 0.2106
    alternatives:
      you_can_enjoy_camel_trekking_sandboarding_2: 0.2091
      you_can_enjoy_camel_trekking_sandboarding_3: 0.2007
      there_is_camel_trekking_sandboarding: 0.1921
    source: compiled
    evidence:
      - travel-agent-0-000037#15
      - travel-agent-0-000078#23
      - travel-agent-0-000111#7
  - rule: IF customer so_what_would, topic antarctica THEN say penguin_watching_kayaking_among_icebergs
    support: 10
    probability: 0.2291
    alternatives:
      you_can_enjoy_penguin_watching_kayaking_among: 0.2176
      the_highlights_are_penguin_watching_kayaking: 0.2084
      there_is_penguin_watching_kayaking_among: 0.1925
    source: compiled
    evidence:
      - travel-agent-0-000022#4
      - travel-agent-0-000058#16
      - travel-agent-0-000095#5
  - rule: IF customer i_d_like_to_book_the_london_package THEN say wonderful_let_s_get_you_booked
    support: 7
    probability: 0.4375
    alternatives:
      great_choice_i_ll_book: 0.3125
      okay_that_s_a_great_choice: 0.25
    source: compiled
    evidence:
      - travel-agent-0-000002#10
      - travel-agent-0-000019#17
      - travel-agent-0-000031#7
  - rule: IF customer i_m_interested_in_the_desert_trip THEN say sure_the_sahara_desert_trip_visits_the_sahara
    support: 7
    probability: 0.5385
    alternatives:
      the_sahara_desert_trip_goes_to_the_sahara: 0.3077
      the_antarctic_cruise_goes_to_the_antarctic: 0.1538
    source: compiled
    evidence:
      - travel-agent-0-000009#5
      - travel-agent-0-000015#2
      - travel-agent-0-000022#15
  - rule: IF customer i_m_interested_in_the_desert_trip, topic london THEN say the_london_trip_goes_to_central_london
    support: 11
    probability: 0.3213
    alternatives:
      sure_the_london_trip_visits_central_london: 0.3176
      the_london_trip_takes_you_to_central_london: 0.297
    source: compiled
    evidence:
      - travel-agent-0-000100#8
  - rule: IF customer i_m_interested_in_the_desert_trip, topic antarctica THEN say the_antarctic_cruise_takes_you_to_the_antarctic
    support: 12
    probability: 0.3276
    alternatives:
      sure_the_antarctic_cruise_visits_the_antarctic: 0.299
      the_antarctic_cruise_goes_to_the_antarctic: 0.2908
    source: compiled
    evidence:
      - travel-agent-0-000009#5
      - travel-agent-0-000126#2
      - travel-agent-0-000153#3
  - rule: IF customer uh_where_would_that_trip_take THEN say you_would_be_in_the_antarctic_peninsula_sailing
    support: 3
    probability: 0.6
    alternatives:
      that_is_central_london_in_england_which: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000040#23
      - travel-agent-0-000051#5
      - travel-agent-0-000060#6
  - rule: IF customer uh_where_would_that_trip_take, topic london THEN say central_london_in_england
    support: 5
    probability: 0.129
    alternatives:
      that_is_central_london_in_england_which: 0.1226
      that_is_central_london_in_england: 0.122
      that_is_central_london_in_england_2: 0.1195
    source: compiled
    evidence:
      - travel-agent-0-000051#5
      - travel-agent-0-000112#7
      - travel-agent-0-000120#27
  - rule: IF customer uh_where_would_that_trip_take, topic desert THEN say it_goes_to_the_sahara_desert_in_morocco
    support: 5
    probability: 0.1306
    alternatives:
      the_sahara_desert_in_morocco_starting: 0.13
      the_sahara_desert_in_morocco_starting_2: 0.1152
    source: compiled
    evidence:
      - travel-agent-0-000060#6
      - travel-agent-0-000072#13
      - travel-agent-0-000117#9
  - rule: IF customer uh_where_would_that_trip_take, topic antarctica THEN say the_antarctic_peninsula_sailing_from_ushuaia
    support: 5
    probability: 0.2131
    alternatives:
      you_would_be_in_the_antarctic_peninsula_sailing: 0.2073
      that_is_the_antarctic_peninsula_sailing: 0.1844
    source: compiled
    evidence:
      - travel-agent-0-000040#23
      - travel-agent-0-000088#3
      - travel-agent-0-000092#2
  - rule: IF customer um_how_long_would_the_trip THEN say five_nights
    support: 2
    probability: 0.25
    alternatives:
      it_lasts_five_nights: 0.25
      that_is_five_nights: 0.25
      the_trip_is_fourteen_nights: 0.25
    source: compiled
    evidence:
      - travel-agent-0-000002#2
      - travel-agent-0-000015#3
      - travel-agent-0-000018#3
  - rule: IF customer um_how_long_would_the_trip, topic desert THEN say the_trip_is_fourteen_nights
    support: 9
    probability: 0.1696
    alternatives:
      fourteen_nights: 0.1643
      that_is_fourteen_nights: 0.1641
      it_lasts_fourteen_nights: 0.1493
    source: compiled
    evidence:
      - travel-agent-0-000015#3
      - travel-agent-0-000018#3
      - travel-agent-0-000067#3
  - rule: IF customer um_how_long_would_the_trip, topic antarctica THEN say ten_days
    support: 8
    probability: 0.181
    alternatives:
      that_is_ten_days_just_so_you_can: 0.172
      the_trip_is_ten_days: 0.1697
      that_is_ten_days_if_that_helps: 0.1569
    source: compiled
    evidence:
      - travel-agent-0-000028#8
      - travel-agent-0-000062#6
  - rule: IF customer let_s_book_the_sahara THEN say great_choice_i_ll_book
    support: 4
    probability: 0.4
    alternatives:
      okay_that_s_a_great_choice: 0.3
      wonderful_let_s_get_you_booked: 0.3
    source: compiled
    evidence:
      - travel-agent-0-000009#1
      - travel-agent-0-000010#10
      - travel-agent-0-000020#9
  - rule: IF customer i_m_just_collecting_some_information THEN say i_understand
    support: 3
    probability: 0.6
    alternatives:
      okay_i_see: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000001#16
      - travel-agent-0-000015#0
      - travel-agent-0-000040#11
  - rule: IF customer i_m_just_collecting_some_information, topic opening THEN say okay_i_see
    support: 3
    probability: 0.2079
    alternatives:
      i_understand: 0.1914
      sure_no_problem: 0.1686
      great_let_me_help: 0.161
    source: compiled
    evidence:
      - travel-agent-0-000052#1
      - travel-agent-0-000056#1
      - travel-agent-0-000093#1
  - rule: IF customer will_there_be_other_people_on_the_trip THEN say a_group_of_eight_travelers_with_a_desert
    support: 5
    probability: 0.5556
    alternatives:
      you_travel_on_your_own_with_a_city: 0.4444
    source: compiled
    evidence:
      - travel-agent-0-000001#4
      - travel-agent-0-000033#4
      - travel-agent-0-000087#5
  - rule: IF customer will_there_be_other_people_on_the_trip, topic london THEN say you_travel_on_your_own_with_a_city
    support: 9
    probability: 0.3785
    alternatives:
      it_is_you_travel_on_your_own: 0.3059
      you_will_be_with_you_travel: 0.26
    source: compiled
    evidence:
      - travel-agent-0-000112#8
      - travel-agent-0-000142#2
      - travel-agent-0-000155#6
  - rule: IF customer will_there_be_other_people_on_the_trip, topic antarctica THEN say it_is_about_a_hundred_passengers
    support: 8
    probability: 0.3088
    alternatives:
      you_will_be_with_about_a_hundred_passengers: 0.2442
      it_is_about_a_hundred_passengers_2: 0.2189
      about_a_hundred_passengers_and_a_team: 0.1246
    source: compiled
    evidence:
      - travel-agent-0-000001#4
      - travel-agent-0-000087#5
  - rule: IF customer so_uh_what_does_that_trip_cost THEN say it_costs_twelve_hundred_dollars
    support: 2
    probability: 0.25
    alternatives:
      that_is_eight_thousand_dollars: 0.25
      that_is_three_thousand_dollars: 0.25
      twelve_hundred_dollars_in_total: 0.25
    source: compiled
    evidence:
      - travel-agent-0-000001#28
      - travel-agent-0-000018#10
      - travel-agent-0-000036#4
  - rule: IF customer so_uh_what_does_that_trip_cost, topic desert THEN say that_is_three_thousand_dollars
    support: 8
    probability: 0.1884
    alternatives:
      that_is_three_thousand_dollars_so_it_should: 0.1822
      three_thousand_dollars_in_total: 0.1696
      it_costs_three_thousand_dollars: 0.1603
    source: compiled
    evidence:
      - travel-agent-0-000001#28
      - travel-agent-0-000052#6
      - travel-agent-0-000066#10
  - rule: IF customer so_uh_what_does_that_trip_cost, topic antarctica THEN say that_is_eight_thousand_dollars
    support: 8
    probability: 0.2066
    alternatives:
      eight_thousand_dollars_in_total: 0.1832
      that_is_eight_thousand_dollars_so_it_should: 0.1635
      it_costs_eight_thousand_dollars: 0.1566
    source: compiled
    evidence:
      - travel-agent-0-000018#10
      - travel-agent-0-000089#8
      - travel-agent-0-000094#12
  - rule: IF customer what_can_i_do_on_the_trip THEN say the_highlights_are_penguin_watching_kayaking
    support: 3
    probability: 0.4286
    alternatives:
      there_is_camel_trekking_sandboarding: 0.2857
      there_is_museums_a_west_end_show_2: 0.2857
    source: compiled
    evidence:
      - travel-agent-0-000001#36
      - travel-agent-0-000008#5
      - travel-agent-0-000029#11
  - rule: IF customer what_can_i_do_on_the_trip, topic london THEN say there_is_museums_a_west_end_show
    support: 7
    probability: 0.245
    alternatives:
      you_can_enjoy_museums_a_west_end_show: 0.1979
      there_is_museums_a_west_end_show_3: 0.1932
      there_is_museums_a_west_end_show_2: 0.1908
    source: compiled
    evidence:
      - travel-agent-0-000001#36
      - travel-agent-0-000122#3
      - travel-agent-0-000157#3
  - rule: IF customer what_can_i_do_on_the_trip, topic desert THEN say camel_trekking_sandboarding_and_stargazing
    support: 8
    probability: 0.2112
    alternatives:
      you_can_enjoy_camel_trekking_sandboarding_2: 0.2081
      you_can_enjoy_camel_trekking_sandboarding_3: 0.2012
      there_is_camel_trekking_sandboarding: 0.1938
    source: compiled
    evidence:
      - travel-agent-0-000008#5
      - travel-agent-0-000029#11
      - travel-agent-0-000152#1
  - rule: IF customer tell_me_about_the_antarctic_cruise THEN say the_antarctic_cruise_goes_to_the_antarctic
    support: 3
    probability: 0.5
    alternatives:
      the_antarctic_cruise_takes_you_to_the_antarctic: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000006#5
      - travel-agent-0-000017#3
      - travel-agent-0-000023#2
  - rule: IF customer tell_me_about_the_antarctic_cruise, topic london THEN say the_london_trip_goes_to_central_london
    support: 5
    probability: 0.2022
    alternatives:
      sure_the_london_trip_visits_central_london: 0.2002
      the_london_trip_takes_you_to_central_london: 0.1842
    source: compiled
    evidence:
      - travel-agent-0-000006#5
      - travel-agent-0-000017#3
      - travel-agent-0-000023#2
  - rule: IF customer tell_me_about_the_antarctic_cruise, topic desert THEN say the_sahara_desert_trip_goes_to_the_sahara
    support: 6
    probability: 0.1851
    alternatives:
      sure_the_sahara_desert_trip_visits_the_sahara: 0.1681
      the_sahara_desert_trip_takes: 0.1597
    source: compiled
    evidence:
      - travel-agent-0-000081#2
  - rule: IF customer and_the_length_of_the_trip THEN say five_nights
    support: 2
    probability: 0.25
    alternatives:
      it_lasts_fourteen_nights: 0.25
      that_is_fourteen_nights: 0.25
      the_trip_is_fourteen_nights: 0.25
    source: compiled
    evidence:
      - travel-agent-0-000008#7
      - travel-agent-0-000060#8
      - travel-agent-0-000072#12
  - rule: IF customer and_the_length_of_the_trip, topic desert THEN say the_trip_is_fourteen_nights
    support: 8
    probability: 0.1689
    alternatives:
      that_is_fourteen_nights: 0.1647
      fourteen_nights: 0.1614
      it_lasts_fourteen_nights: 0.1506
    source: compiled
    evidence:
      - travel-agent-0-000008#7
      - travel-agent-0-000060#8
      - travel-agent-0-000072#12
  - rule: IF customer and_the_length_of_the_trip, topic antarctica THEN say ten_days
    support: 7
    probability: 0.1968
    alternatives:
      that_is_ten_days_just_so_you_can: 0.1853
      the_trip_is_ten_days: 0.1829
      that_is_ten_days_if_that_helps: 0.1678
    source: compiled
    evidence:
      - travel-agent-0-000095#3
  - rule: IF customer i_ll_think_about THEN say no_problem_take_your_time
    support: 5
    probability: 0.4167
    alternatives:
      sure_come_back_any_time: 0.3333
      of_course_here_is_a_brochure: 0.25
    source: compiled
    evidence:
      - travel-agent-0-000017#10
      - travel-agent-0-000026#10
      - travel-agent-0-000033#6
  - rule: IF customer i_m_a_student_so_i_don THEN say okay_i_see
    support: 5
    probability: 0.5556
    alternatives:
      i_understand: 0.2222
      sure_no_problem: 0.2222
    source: compiled
    evidence:
      - travel-agent-0-000001#1
      - travel-agent-0-000004#1
      - travel-agent-0-000007#6
  - rule: IF customer where_is_that_again THEN say the_antarctic_peninsula_sailing_from_ushuaia
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000019#6
      - travel-agent-0-000040#20
      - travel-agent-0-000054#15
  - rule: IF customer where_is_that_again, topic london THEN say central_london_in_england
    support: 5
    probability: 0.1784
    alternatives:
      it_goes_to_central_london_in_england_2: 0.1741
      that_is_central_london_in_england_2: 0.1738
      that_is_central_london_in_england: 0.1696
    source: compiled
    evidence:
      - travel-agent-0-000121#13
      - travel-agent-0-000129#15
      - travel-agent-0-000175#7
  - rule: IF customer where_is_that_again, topic desert THEN say the_sahara_desert_in_morocco_starting
    support: 6
    probability: 0.21
    alternatives:
      it_goes_to_the_sahara_desert_in_morocco: 0.2081
      the_sahara_desert_in_morocco_starting_2: 0.1845
      that_is_the_sahara_desert_in_morocco_starting: 0.1434
    source: compiled
    evidence:
      - travel-agent-0-000040#20
      - travel-agent-0-000100#6
      - travel-agent-0-000154#10
  - rule: IF customer how_much THEN say it_costs_three_thousand_dollars
    support: 2
    probability: 0.5
    alternatives:
      that_is_three_thousand_dollars_so_it_should: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000022#16
      - travel-agent-0-000040#19
      - travel-agent-0-000049#6
  - rule: IF customer how_much, topic london THEN say it_costs_twelve_hundred_dollars
    support: 5
    probability: 0.1544
    alternatives:
      that_is_twelve_hundred_dollars_which_is_good: 0.15
      the_price_is_twelve_hundred_dollars: 0.1444
      that_is_twelve_hundred_dollars: 0.1435
    source: compiled
    evidence:
      - travel-agent-0-000072#4
      - travel-agent-0-000072#9
      - travel-agent-0-000082#4
  - rule: IF customer how_much, topic antarctica THEN say that_is_eight_thousand_dollars
    support: 5
    probability: 0.1602
    alternatives:
      eight_thousand_dollars_in_total: 0.1591
      it_costs_eight_thousand_dollars: 0.1457
      that_is_eight_thousand_dollars_so_it_should: 0.1379
    source: compiled
    evidence:
      - travel-agent-0-000058#13
      - travel-agent-0-000075#2
  - rule: IF customer what_is_included_in_the_london_trip THEN say flights_a_central_hotel_and_one_theater_ticket
    support: 2
    probability: 0.3333
    alternatives:
      you_get_flights_a_central_hotel_and_one: 0.3333
      your_cabin_all_meals_and_the_expedition_gear: 0.3333
    source: compiled
    evidence:
      - travel-agent-0-000023#19
      - travel-agent-0-000030#3
      - travel-agent-0-000064#2
  - rule: IF customer what_is_included_in_the_london_trip, topic closing THEN say it_comes_with_flights_a_central_hotel_3
    support: 6
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000183#30
  - rule: IF customer what_is_included_in_the_london_trip, topic desert THEN say it_comes_with_flights_the_camel_caravan_tent
    support: 8
    probability: 0.1951
    alternatives:
      that_includes_flights_the_camel_caravan_tent_2: 0.1724
      you_get_flights_the_camel_caravan_tent_camps: 0.161
      flights_the_camel_caravan_tent_camps_and_all: 0.1585
    source: compiled
    evidence:
      - travel-agent-0-000023#19
      - travel-agent-0-000149#3
  - rule: IF customer what_is_included_in_the_london_trip, topic antarctica THEN say your_cabin_all_meals_and_the_expedition_gear
    support: 8
    probability: 0.2644
    alternatives:
      your_cabin_all_meals_and_the_expedition_gear_2: 0.2199
      you_get_your_cabin_all_meals: 0.2042
      that_includes_your_cabin_all_meals: 0.1597
    source: compiled
    evidence:
      - travel-agent-0-000104#4
      - travel-agent-0-000108#2
      - travel-agent-0-000117#4
  - rule: IF customer so_um_the_sahara_desert_what THEN say the_sahara_desert_trip_takes
    support: 6
    probability: 0.5455
    alternatives:
      the_sahara_desert_trip_goes_to_the_sahara: 0.4545
    source: compiled
    evidence:
      - travel-agent-0-000001#8
      - travel-agent-0-000009#3
      - travel-agent-0-000021#13
  - rule: IF customer so_um_the_sahara_desert_what, topic london THEN say the_london_trip_goes_to_central_london
    support: 8
    probability: 0.3227
    alternatives:
      sure_the_london_trip_visits_central_london: 0.3144
      the_london_trip_takes_you_to_central_london: 0.2922
    source: compiled
    evidence:
      - travel-agent-0-000001#8
      - travel-agent-0-000009#3
      - travel-agent-0-000021#13
  - rule: IF customer so_um_the_sahara_desert_what, topic antarctica THEN say the_antarctic_cruise_takes_you_to_the_antarctic
    support: 8
    probability: 0.3282
    alternatives:
      sure_the_antarctic_cruise_visits_the_antarctic: 0.3012
      the_antarctic_cruise_goes_to_the_antarctic: 0.2897
    source: compiled
    evidence:
      - travel-agent-0-000001#8
      - travel-agent-0-000009#3
      - travel-agent-0-000021#13
  - rule: IF customer what_about_the_boat_cruise_to_antarctica THEN say the_antarctic_cruise_takes_you_to_the_antarctic
    support: 4
    probability: 0.4444
    alternatives:
      sure_the_antarctic_cruise_visits_the_antarctic: 0.3333
      the_antarctic_peninsula_sailing_from_ushuaia: 0.2222
    source: compiled
    evidence:
      - travel-agent-0-000034#7
      - travel-agent-0-000047#8
      - travel-agent-0-000058#8
  - rule: IF customer what_about_the_boat_cruise_to_antarctica, topic london THEN say the_london_trip_goes_to_central_london
    support: 5
    probability: 0.169
    alternatives:
      sure_the_london_trip_visits_central_london: 0.1666
      the_london_trip_takes_you_to_central_london: 0.154
    source: compiled
    evidence:
      - travel-agent-0-000034#7
      - travel-agent-0-000047#8
      - travel-agent-0-000058#8
  - rule: IF customer what_about_the_boat_cruise_to_antarctica, topic desert THEN say the_sahara_desert_trip_goes_to_the_sahara
    support: 6
    probability: 0.1638
    alternatives:
      sure_the_sahara_desert_trip_visits_the_sahara: 0.1495
      the_sahara_desert_trip_takes: 0.1436
    source: compiled
    evidence:
      - travel-agent-0-000034#7
      - travel-agent-0-000047#8
      - travel-agent-0-000058#8
  - rule: IF customer i_love_adventure_and_extreme_stuff THEN say i_understand
    support: 3
    probability: 0.6
    alternatives:
      okay_i_see: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000001#15
      - travel-agent-0-000011#1
      - travel-agent-0-000012#1
  - rule: IF customer i_love_adventure_and_extreme_stuff, topic opening THEN say okay_i_see
    support: 4
    probability: 0.2682
    alternatives:
      sure_no_problem: 0.2504
      great_let_me_help: 0.2448
      i_understand: 0.2366
    source: compiled
    evidence:
      - travel-agent-0-000011#1
      - travel-agent-0-000012#1
      - travel-agent-0-000050#1
  - rule: IF customer uh_where_would_this_package_take THEN say that_is_central_london_in_england_2
    support: 3
    probability: 0.6
    alternatives:
      that_is_the_antarctic_peninsula_sailing: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000012#9
      - travel-agent-0-000023#14
      - travel-agent-0-000026#9
  - rule: IF customer uh_where_would_this_package_take, topic desert THEN say the_sahara_desert_in_morocco_starting
    support: 5
    probability: 0.1849
    alternatives:
      it_goes_to_the_sahara_desert_in_morocco: 0.1824
      the_sahara_desert_in_morocco_starting_2: 0.1639
      that_is_the_sahara_desert_in_morocco_starting: 0.1371
    source: compiled
    evidence:
      - travel-agent-0-000012#9
      - travel-agent-0-000179#21
  - rule: IF customer uh_where_would_this_package_take, topic antarctica THEN say the_antarctic_peninsula_sailing_from_ushuaia
    support: 5
    probability: 0.3079
    alternatives:
      you_would_be_in_the_antarctic_peninsula_sailing: 0.2823
      that_is_the_antarctic_peninsula_sailing: 0.2775
    source: compiled
    evidence:
      - travel-agent-0-000023#14
      - travel-agent-0-000141#7
      - travel-agent-0-000188#3
  - rule: IF customer is_it_a_group_trip THEN say a_group_of_eight_travelers_with_a_desert
    support: 3
    probability: 0.3333
    alternatives:
      it_is_about_a_hundred_passengers: 0.3333
      you_travel_on_your_own_with_a_city: 0.3333
    source: compiled
    evidence:
      - travel-agent-0-000002#3
      - travel-agent-0-000016#4
      - travel-agent-0-000034#3
  - rule: IF customer is_it_a_group_trip, topic london THEN say you_travel_on_your_own_with_a_city
    support: 8
    probability: 0.36
    alternatives:
      it_is_you_travel_on_your_own: 0.2914
      you_will_be_with_you_travel: 0.2488
    source: compiled
    evidence:
      - travel-agent-0-000002#3
      - travel-agent-0-000034#3
      - travel-agent-0-000181#18
  - rule: IF customer is_it_a_group_trip, topic antarctica THEN say it_is_about_a_hundred_passengers
    support: 7
    probability: 0.3159
    alternatives:
      you_will_be_with_about_a_hundred_passengers: 0.2394
      it_is_about_a_hundred_passengers_2: 0.2202
      about_a_hundred_passengers_and_a_team: 0.1185
    source: compiled
    evidence:
      - travel-agent-0-000095#4
      - travel-agent-0-000117#8
      - travel-agent-0-000172#3
  - rule: IF customer okay_how_much_is_the_trip THEN say it_costs_twelve_hundred_dollars
    support: 3
    probability: 0.4286
    alternatives:
      that_is_twelve_hundred_dollars_which_is_good: 0.2857
      three_thousand_dollars_in_total_which_is_good: 0.2857
    source: compiled
    evidence:
      - travel-agent-0-000001#18
      - travel-agent-0-000001#19
      - travel-agent-0-000053#5
  - rule: IF customer okay_how_much_is_the_trip, topic desert THEN say that_is_three_thousand_dollars_so_it_should
    support: 7
    probability: 0.1583
    alternatives:
      it_costs_three_thousand_dollars: 0.1543
      three_thousand_dollars_in_total: 0.1383
      that_is_three_thousand_dollars: 0.1345
    source: compiled
    evidence:
      - travel-agent-0-000001#18
      - travel-agent-0-000001#19
  - rule: IF customer okay_how_much_is_the_trip, topic antarctica THEN say that_is_eight_thousand_dollars
    support: 6
    probability: 0.1798
    alternatives:
      eight_thousand_dollars_in_total: 0.1734
      it_costs_eight_thousand_dollars: 0.1529
      that_is_eight_thousand_dollars_so_it_should: 0.1524
    source: compiled
    evidence:
      - travel-agent-0-000162#5
      - travel-agent-0-000169#7
      - travel-agent-0-000173#5
  - rule: IF customer who_else_goes_on_the_trip THEN say you_travel_on_your_own_with_a_city
    support: 3
    probability: 0.2727
    alternatives:
      a_group_of_eight_travelers_with_a_desert: 0.1818
      it_is_about_a_hundred_passengers: 0.1818
      it_is_you_travel_on_your_own: 0.1818
    source: compiled
    evidence:
      - travel-agent-0-000000#7
      - travel-agent-0-000015#4
      - travel-agent-0-000035#4
  - rule: IF customer who_else_goes_on_the_trip, topic desert THEN say a_group_of_eight_travelers_with_a_desert
    support: 9
    probability: 0.3899
    alternatives:
      you_will_be_with_a_group_of_eight: 0.3427
      you_will_be_with_a_group_of_eight_2: 0.2674
    source: compiled
    evidence:
      - travel-agent-0-000049#4
      - travel-agent-0-000051#14
      - travel-agent-0-000055#12
  - rule: IF customer who_else_goes_on_the_trip, topic antarctica THEN say it_is_about_a_hundred_passengers
    support: 9
    probability: 0.3511
    alternatives:
      you_will_be_with_about_a_hundred_passengers: 0.2685
      it_is_about_a_hundred_passengers_2: 0.2434
      about_a_hundred_passengers_and_a_team: 0.137
    source: compiled
    evidence:
      - travel-agent-0-000035#4
      - travel-agent-0-000049#3
  - rule: IF customer so_uh_what_does_the_trip_cost THEN say that_is_three_thousand_dollars
    support: 3
    probability: 0.6
    alternatives:
      eight_thousand_dollars_in_total: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000010#6
      - travel-agent-0-000034#6
      - travel-agent-0-000043#8
  - rule: IF customer so_uh_what_does_the_trip_cost, topic london THEN say it_costs_twelve_hundred_dollars
    support: 5
    probability: 0.146
    alternatives:
      twelve_hundred_dollars_in_total: 0.1343
      that_is_twelve_hundred_dollars: 0.1329
      that_is_twelve_hundred_dollars_which_is_good: 0.1304
    source: compiled
    evidence:
      - travel-agent-0-000056#13
      - travel-agent-0-000067#7
      - travel-agent-0-000111#17
  - rule: IF customer so_uh_what_does_the_trip_cost, topic antarctica THEN say that_is_eight_thousand_dollars
    support: 7
    probability: 0.186
    alternatives:
      eight_thousand_dollars_in_total: 0.1733
      that_is_eight_thousand_dollars_so_it_should: 0.1503
      it_costs_eight_thousand_dollars: 0.1482
    source: compiled
    evidence:
      - travel-agent-0-000043#8
      - travel-agent-0-000117#3
      - travel-agent-0-000134#8
  - rule: IF customer what_activities_are_there_on_the_desert_trip THEN say there_is_museums_a_west_end_show
    support: 4
    probability: 0.6667
    alternatives:
      you_can_enjoy_museums_a_west_end_show: 0.3333
    source: compiled
    evidence:
      - travel-agent-0-000051#6
      - travel-agent-0-000055#9
      - travel-agent-0-000076#3
  - rule: IF customer what_activities_are_there_on_the_desert_trip, topic desert THEN say camel_trekking_sandboarding_and_stargazing
    support: 8
    probability: 0.2114
    alternatives:
      you_can_enjoy_camel_trekking_sandboarding_2: 0.2089
      you_can_enjoy_camel_trekking_sandboarding_3: 0.2012
      there_is_camel_trekking_sandboarding: 0.1904
    source: compiled
    evidence:
      - travel-agent-0-000055#9
      - travel-agent-0-000076#3
      - travel-agent-0-000078#27
  - rule: IF customer what_activities_are_there_on_the_desert_trip, topic antarctica THEN say penguin_watching_kayaking_among_icebergs
    support: 7
    probability: 0.2282
    alternatives:
      you_can_enjoy_penguin_watching_kayaking_among: 0.217
      the_highlights_are_penguin_watching_kayaking: 0.2096
      there_is_penguin_watching_kayaking_among: 0.1921
    source: compiled
    evidence:
      - travel-agent-0-000167#6
  - rule: IF customer what_is_the_price_of_the_trip THEN say it_costs_three_thousand_dollars
    support: 2
    probability: 0.25
    alternatives:
      that_is_three_thousand_dollars_so_it_should: 0.25
      that_is_three_thousand_dollars_which_is_good: 0.25
      the_price_is_eight_thousand_dollars: 0.25
    source: compiled
    evidence:
      - travel-agent-0-000012#8
      - travel-agent-0-000016#8
      - travel-agent-0-000023#9
  - rule: IF customer what_is_the_price_of_the_trip, topic london THEN say that_is_twelve_hundred_dollars_which_is_good
    support: 7
    probability: 0.1525
    alternatives:
      the_price_is_twelve_hundred_dollars: 0.1522
      it_costs_twelve_hundred_dollars: 0.151
      that_is_twelve_hundred_dollars: 0.1403
    source: compiled
    evidence:
      - travel-agent-0-000074#12
  - rule: IF customer what_is_the_price_of_the_trip, topic antarctica THEN say eight_thousand_dollars_in_total
    support: 7
    probability: 0.1805
    alternatives:
      that_is_eight_thousand_dollars: 0.1672
      it_costs_eight_thousand_dollars: 0.1647
      that_is_eight_thousand_dollars_so_it_should: 0.1542
    source: compiled
    evidence:
      - travel-agent-0-000023#9
      - travel-agent-0-000078#13
      - travel-agent-0-000125#7
  - rule: IF customer tell_me_about_the_sahara_desert_trip THEN say sure_the_sahara_desert_trip_visits_the_sahara
    support: 3
    probability: 0.5
    alternatives:
      the_sahara_desert_trip_goes_to_the_sahara: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000001#12
      - travel-agent-0-000003#4
      - travel-agent-0-000023#18
  - rule: IF customer tell_me_about_the_sahara_desert_trip, topic london THEN say the_london_trip_goes_to_central_london
    support: 4
    probability: 0.1604
    alternatives:
      sure_the_london_trip_visits_central_london: 0.1574
      the_london_trip_takes_you_to_central_london: 0.1455
    source: compiled
    evidence:
      - travel-agent-0-000001#12
      - travel-agent-0-000003#4
      - travel-agent-0-000023#18
  - rule: IF customer tell_me_about_the_sahara_desert_trip, topic antarctica THEN say the_antarctic_cruise_takes_you_to_the_antarctic
    support: 4
    probability: 0.1721
    alternatives:
      sure_the_antarctic_cruise_visits_the_antarctic: 0.1566
      the_antarctic_cruise_goes_to_the_antarctic: 0.1525
    source: compiled
    evidence:
      - travel-agent-0-000001#12
      - travel-agent-0-000003#4
      - travel-agent-0-000023#18
  - rule: IF customer where_does_that_one_go THEN say it_goes_to_the_sahara_desert_in_morocco
    support: 2
    probability: 0.5
    alternatives:
      the_sahara_desert_in_morocco_starting: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000010#7
      - travel-agent-0-000022#13
      - travel-agent-0-000054#11
  - rule: IF customer where_does_that_one_go, topic london THEN say central_london_in_england
    support: 6
    probability: 0.1828
    alternatives:
      it_goes_to_central_london_in_england_2: 0.1721
      that_is_central_london_in_england_2: 0.171
      that_is_central_london_in_england: 0.1658
    source: compiled
    evidence:
      - travel-agent-0-000054#11
      - travel-agent-0-000074#11
      - travel-agent-0-000130#3
  - rule: IF customer where_does_that_one_go, topic antarctica THEN say the_antarctic_peninsula_sailing_from_ushuaia
    support: 6
    probability: 0.3665
    alternatives:
      you_would_be_in_the_antarctic_peninsula_sailing: 0.3238
      that_is_the_antarctic_peninsula_sailing: 0.3097
    source: compiled
    evidence:
      - travel-agent-0-000022#13
      - travel-agent-0-000151#15
      - travel-agent-0-000181#11
  - rule: IF customer where_does_the_trip_go THEN say that_is_central_london_in_england
    support: 3
    probability: 0.6
    alternatives:
      it_goes_to_central_london_in_england_2: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000043#9
      - travel-agent-0-000053#6
      - travel-agent-0-000067#10
  - rule: IF customer where_does_the_trip_go, topic desert THEN say it_goes_to_the_sahara_desert_in_morocco
    support: 4
    probability: 0.2027
    alternatives:
      the_sahara_desert_in_morocco_starting: 0.2013
      the_sahara_desert_in_morocco_starting_2: 0.182
      that_is_the_sahara_desert_in_morocco_starting: 0.1514
    source: compiled
    evidence:
      - travel-agent-0-000082#2
      - travel-agent-0-000133#3
  - rule: IF customer where_does_the_trip_go, topic antarctica THEN say the_antarctic_peninsula_sailing_from_ushuaia
    support: 4
    probability: 0.3555
    alternatives:
      you_would_be_in_the_antarctic_peninsula_sailing: 0.3272
      that_is_the_antarctic_peninsula_sailing: 0.3173
    source: compiled
    evidence:
      - travel-agent-0-000043#9
      - travel-agent-0-000191#12
  - rule: IF customer where_exactly_is_this_one THEN say that_is_the_antarctic_peninsula_sailing
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000001#7
      - travel-agent-0-000040#6
      - travel-agent-0-000121#3
  - rule: IF customer where_exactly_is_this_one, topic london THEN say that_is_central_london_in_england_2
    support: 3
    probability: 0.1778
    alternatives:
      central_london_in_england: 0.1751
      that_is_central_london_in_england_which: 0.1705
      that_is_central_london_in_england: 0.1676
    source: compiled
    evidence:
      - travel-agent-0-000040#6
      - travel-agent-0-000126#10
  - rule: IF customer where_exactly_is_this_one, topic desert THEN say it_goes_to_the_sahara_desert_in_morocco
    support: 3
    probability: 0.2029
    alternatives:
      the_sahara_desert_in_morocco_starting: 0.2008
      the_sahara_desert_in_morocco_starting_2: 0.1826
      that_is_the_sahara_desert_in_morocco_starting: 0.1493
    source: compiled
    evidence:
      - travel-agent-0-000121#3
      - travel-agent-0-000183#22
  - rule: IF customer where_exactly_is_this_one, topic antarctica THEN say the_antarctic_peninsula_sailing_from_ushuaia
    support: 3
    probability: 0.3434
    alternatives:
      that_is_the_antarctic_peninsula_sailing: 0.3284
      you_would_be_in_the_antarctic_peninsula_sailing: 0.3282
    source: compiled
    evidence:
      - travel-agent-0-000001#7
      - travel-agent-0-000173#4
  - rule: IF customer is_that_package_a_group_trip THEN say a_group_of_eight_travelers_with_a_desert
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000007#4
      - travel-agent-0-000026#5
      - travel-agent-0-000040#8
  - rule: IF customer is_that_package_a_group_trip, topic london THEN say you_travel_on_your_own_with_a_city
    support: 5
    probability: 0.3935
    alternatives:
      it_is_you_travel_on_your_own: 0.3217
      you_will_be_with_you_travel: 0.2848
    source: compiled
    evidence:
      - travel-agent-0-000040#8
  - rule: IF customer is_that_package_a_group_trip, topic antarctica THEN say it_is_about_a_hundred_passengers
    support: 5
    probability: 0.3129
    alternatives:
      you_will_be_with_about_a_hundred_passengers: 0.2544
      it_is_about_a_hundred_passengers_2: 0.2212
      about_a_hundred_passengers_and_a_team: 0.1466
    source: compiled
    evidence:
      - travel-agent-0-000078#14
      - travel-agent-0-000143#11
  - rule: IF customer okay_how_much THEN say twelve_hundred_dollars_in_total
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000017#9
      - travel-agent-0-000020#6
      - travel-agent-0-000081#6
  - rule: IF customer okay_how_much, topic desert THEN say that_is_three_thousand_dollars_so_it_should
    support: 5
    probability: 0.1765
    alternatives:
      that_is_three_thousand_dollars: 0.17
      it_costs_three_thousand_dollars: 0.1647
      three_thousand_dollars_in_total: 0.1596
    source: compiled
    evidence:
      - travel-agent-0-000017#9
      - travel-agent-0-000161#10
      - travel-agent-0-000183#20
  - rule: IF customer okay_how_much, topic antarctica THEN say that_is_eight_thousand_dollars
    support: 6
    probability: 0.204
    alternatives:
      eight_thousand_dollars_in_total: 0.1843
      that_is_eight_thousand_dollars_so_it_should: 0.1627
      it_costs_eight_thousand_dollars: 0.1598
    source: compiled
    evidence:
      - travel-agent-0-000020#6
  - rule: IF customer who_would_i_be_with_on_the_trip THEN say a_group_of_eight_travelers_with_a_desert
    support: 3
    probability: 0.3
    alternatives:
      you_travel_on_your_own_with_a_city: 0.3
      it_is_about_a_hundred_passengers: 0.2
      you_will_be_with_a_group_of_eight: 0.2
    source: compiled
    evidence:
      - travel-agent-0-000001#25
      - travel-agent-0-000001#33
      - travel-agent-0-000006#2
  - rule: IF customer who_would_i_be_with_on_the_trip, topic london THEN say you_travel_on_your_own_with_a_city
    support: 8
    probability: 0.4013
    alternatives:
      it_is_you_travel_on_your_own: 0.3246
      you_will_be_with_you_travel: 0.2741
    source: compiled
    evidence:
      - travel-agent-0-000001#33
      - travel-agent-0-000105#4
      - travel-agent-0-000190#6
  - rule: IF customer who_would_i_be_with_on_the_trip, topic antarctica THEN say it_is_about_a_hundred_passengers
    support: 8
    probability: 0.3283
    alternatives:
      you_will_be_with_about_a_hundred_passengers: 0.2521
      it_is_about_a_hundred_passengers_2: 0.2307
      about_a_hundred_passengers_and_a_team: 0.1266
    source: compiled
    evidence:
      - travel-agent-0-000026#1
      - travel-agent-0-000086#8
  - rule: IF customer will_there_be_other_people_on_this_one THEN say you_travel_on_your_own_with_a_city
    support: 3
    probability: 0.6
    alternatives:
      you_will_be_with_a_group_of_eight: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000015#14
      - travel-agent-0-000037#12
      - travel-agent-0-000056#7
  - rule: IF customer will_there_be_other_people_on_this_one, topic desert THEN say a_group_of_eight_travelers_with_a_desert
    support: 7
    probability: 0.3889
    alternatives:
      you_will_be_with_a_group_of_eight: 0.343
      you_will_be_with_a_group_of_eight_2: 0.2681
    source: compiled
    evidence:
      - travel-agent-0-000037#12
      - travel-agent-0-000078#19
      - travel-agent-0-000100#5
  - rule: IF customer will_there_be_other_people_on_this_one, topic antarctica THEN say it_is_about_a_hundred_passengers
    support: 7
    probability: 0.3397
    alternatives:
      you_will_be_with_about_a_hundred_passengers: 0.268
      it_is_about_a_hundred_passengers_2: 0.2346
      about_a_hundred_passengers_and_a_team: 0.1577
    source: compiled
    evidence:
      - travel-agent-0-000015#14
      - travel-agent-0-000134#6
  - rule: IF customer tell_me_about_the_london_trip THEN say sure_the_london_trip_visits_central_london
    support: 5
    probability: 0.5
    alternatives:
      the_antarctic_cruise_takes_you_to_the_antarctic: 0.3
      the_london_trip_goes_to_central_london: 0.2
    source: compiled
    evidence:
      - travel-agent-0-000042#4
      - travel-agent-0-000048#9
      - travel-agent-0-000053#2
  - rule: IF customer tell_me_about_the_london_trip, topic desert THEN say the_sahara_desert_trip_goes_to_the_sahara
    support: 8
    probability: 0.3588
    alternatives:
      sure_the_sahara_desert_trip_visits_the_sahara: 0.3352
      the_sahara_desert_trip_takes: 0.306
    source: compiled
    evidence:
      - travel-agent-0-000042#4
      - travel-agent-0-000048#9
      - travel-agent-0-000053#2
  - rule: IF customer tell_me_about_the_london_trip, topic antarctica THEN say the_antarctic_cruise_takes_you_to_the_antarctic
    support: 9
    probability: 0.3301
    alternatives:
      sure_the_antarctic_cruise_visits_the_antarctic: 0.2972
      the_antarctic_cruise_goes_to_the_antarctic: 0.2856
    source: compiled
    evidence:
      - travel-agent-0-000056#5
      - travel-agent-0-000099#3
      - travel-agent-0-000120#11
  - rule: IF customer can_you_tell_me_more_about_london THEN say central_london_in_england
    support: 3
    probability: 0.3333
    alternatives:
      sure_the_antarctic_cruise_visits_the_antarctic: 0.2222
      the_antarctic_cruise_takes_you_to_the_antarctic: 0.2222
      the_london_trip_goes_to_central_london: 0.2222
    source: compiled
    evidence:
      - travel-agent-0-000025#2
      - travel-agent-0-000028#9
      - travel-agent-0-000057#4
  - rule: IF customer can_you_tell_me_more_about_london, topic london THEN say the_london_trip_goes_to_central_london
    support: 6
    probability: 0.2
    alternatives:
      sure_the_london_trip_visits_central_london: 0.1939
      the_london_trip_takes_you_to_central_london: 0.1821
    source: compiled
    evidence:
      - travel-agent-0-000028#9
      - travel-agent-0-000057#4
      - travel-agent-0-000065#4
  - rule: IF customer can_you_tell_me_more_about_london, topic desert THEN say the_sahara_desert_trip_goes_to_the_sahara
    support: 5
    probability: 0.1957
    alternatives:
      sure_the_sahara_desert_trip_visits_the_sahara: 0.1806
      the_sahara_desert_trip_takes: 0.172
    source: compiled
    evidence:
      - travel-agent-0-000025#2
      - travel-agent-0-000028#9
      - travel-agent-0-000057#4
  - rule: IF customer can_you_tell_me_more_about_london, topic antarctica THEN say the_antarctic_cruise_takes_you_to_the_antarctic
    support: 6
    probability: 0.261
    alternatives:
      sure_the_antarctic_cruise_visits_the_antarctic: 0.2398
      the_antarctic_cruise_goes_to_the_antarctic: 0.2272
      the_antarctic_peninsula_sailing_from_ushuaia: 0.1158
    source: compiled
    evidence:
      - travel-agent-0-000025#2
      - travel-agent-0-000090#7
      - travel-agent-0-000135#2
  - rule: IF customer let_s_book_the_trip_to_london THEN say wonderful_let_s_get_you_booked
    support: 6
    probability: 0.5455
    alternatives:
      okay_that_s_a_great_choice: 0.2727
      great_choice_i_ll_book: 0.1818
    source: compiled
    evidence:
      - travel-agent-0-000000#8
      - travel-agent-0-000025#4
      - travel-agent-0-000028#12
  - rule: IF customer what_about_the_city_break_in_london THEN say sure_the_london_trip_visits_central_london
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000029#2
      - travel-agent-0-000036#6
      - travel-agent-0-000044#3
  - rule: IF customer what_about_the_city_break_in_london, topic desert THEN say the_sahara_desert_trip_goes_to_the_sahara
    support: 3
    probability: 0.2478
    alternatives:
      sure_the_sahara_desert_trip_visits_the_sahara: 0.2322
      the_sahara_desert_trip_takes: 0.2058
    source: compiled
    evidence:
      - travel-agent-0-000029#2
      - travel-agent-0-000036#6
      - travel-agent-0-000044#3
  - rule: IF customer what_about_the_city_break_in_london, topic antarctica THEN say the_antarctic_cruise_takes_you_to_the_antarctic
    support: 4
    probability: 0.2743
    alternatives:
      sure_the_antarctic_cruise_visits_the_antarctic: 0.247
      the_antarctic_cruise_goes_to_the_antarctic: 0.2408
    source: compiled
    evidence:
      - travel-agent-0-000036#6
  - rule: IF customer i_am_looking_for_something_cheap THEN say great_let_me_help
    support: 5
    probability: 0.625
    alternatives:
      okay_i_see: 0.375
    source: compiled
    evidence:
      - travel-agent-0-000018#1
      - travel-agent-0-000059#1
      - travel-agent-0-000073#1
  - rule: IF customer where_is_the_trip_again THEN say the_sahara_desert_in_morocco_starting
    support: 3
    probability: 0.6
    alternatives:
      it_goes_to_the_sahara_desert_in_morocco: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000004#4
      - travel-agent-0-000030#6
      - travel-agent-0-000043#3
  - rule: IF customer where_is_the_trip_again, topic london THEN say central_london_in_england
    support: 5
    probability: 0.1769
    alternatives:
      it_goes_to_central_london_in_england_2: 0.1676
      that_is_central_london_in_england_2: 0.1666
      that_is_central_london_in_england: 0.1579
    source: compiled
    evidence:
      - travel-agent-0-000043#3
      - travel-agent-0-000056#8
  - rule: IF customer where_is_the_trip_again, topic antarctica THEN say the_antarctic_peninsula_sailing_from_ushuaia
    support: 5
    probability: 0.386
    alternatives:
      you_would_be_in_the_antarctic_peninsula_sailing: 0.313
      that_is_the_antarctic_peninsula_sailing: 0.301
    source: compiled
    evidence:
      - travel-agent-0-000129#9
  - rule: IF customer how_long_is_this_package THEN say the_trip_is_fourteen_nights
    support: 6
    probability: 0.0642
    source: compiled
    evidence:
      - travel-agent-0-000002#7
      - travel-agent-0-000010#5
      - travel-agent-0-000066#5
  - rule: IF customer how_long_is_this_package, topic london THEN say five_nights
    support: 6
    probability: 0.1911
    alternatives:
      that_is_five_nights_if_that_helps: 0.1783
      it_lasts_five_nights: 0.1672
      that_is_five_nights: 0.1662
    source: compiled
    evidence:
      - travel-agent-0-000010#5
      - travel-agent-0-000140#6
      - travel-agent-0-000176#18
  - rule: IF customer how_long_is_this_package, topic antarctica THEN say ten_days
    support: 6
    probability: 0.1809
    alternatives:
      that_is_ten_days_just_so_you_can: 0.1737
      the_trip_is_ten_days: 0.1722
      that_is_ten_days_if_that_helps: 0.1577
    source: compiled
    evidence:
      - travel-agent-0-000002#7
      - travel-agent-0-000074#9
      - travel-agent-0-000094#10
  - rule: IF customer how_much_does_that_cost THEN say it_costs_eight_thousand_dollars
    support: 2
    probability: 0.25
    alternatives:
      that_is_eight_thousand_dollars: 0.25
      that_is_three_thousand_dollars: 0.25
      the_price_is_twelve_hundred_dollars: 0.25
    source: compiled
    evidence:
      - travel-agent-0-000012#16
      - travel-agent-0-000023#5
      - travel-agent-0-000037#14
  - rule: IF customer how_much_does_that_cost, topic london THEN say it_costs_twelve_hundred_dollars
    support: 5
    probability: 0.1561
    alternatives:
      that_is_twelve_hundred_dollars_which_is_good: 0.1449
      that_is_twelve_hundred_dollars: 0.1444
      the_price_is_twelve_hundred_dollars: 0.1426
    source: compiled
    evidence:
      - travel-agent-0-000012#16
      - travel-agent-0-000051#3
      - travel-agent-0-000056#9
  - rule: IF customer how_much_does_that_cost, topic desert THEN say that_is_three_thousand_dollars_so_it_should
    support: 6
    probability: 0.1728
    alternatives:
      that_is_three_thousand_dollars: 0.1688
      it_costs_three_thousand_dollars: 0.1515
      three_thousand_dollars_in_total: 0.1505
    source: compiled
    evidence:
      - travel-agent-0-000037#14
      - travel-agent-0-000182#12
  - rule: IF customer how_much_does_that_cost, topic antarctica THEN say that_is_eight_thousand_dollars
    support: 6
    probability: 0.1958
    alternatives:
      eight_thousand_dollars_in_total: 0.1838
      it_costs_eight_thousand_dollars: 0.168
      that_is_eight_thousand_dollars_so_it_should: 0.1588
    source: compiled
    evidence:
      - travel-agent-0-000023#5
      - travel-agent-0-000104#7
      - travel-agent-0-000153#6
  - rule: IF customer so_what_would_2 THEN say there_is_museums_a_west_end_show
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000075#1
      - travel-agent-0-000126#3
      - travel-agent-0-000144#7
  - rule: IF customer so_what_would_2, topic desert THEN say camel_trekking_sandboarding_and_stargazing
    support: 5
    probability: 0.1678
    alternatives:
      you_can_enjoy_camel_trekking_sandboarding_2: 0.1664
      you_can_enjoy_camel_trekking_sandboarding_3: 0.1603
      there_is_camel_trekking_sandboarding: 0.1537
    source: compiled
    evidence:
      - travel-agent-0-000144#13
  - rule: IF customer so_what_would_2, topic antarctica THEN say penguin_watching_kayaking_among_icebergs
    support: 5
    probability: 0.185
    alternatives:
      you_can_enjoy_penguin_watching_kayaking_among: 0.1754
      the_highlights_are_penguin_watching_kayaking: 0.1662
      there_is_penguin_watching_kayaking_among: 0.1554
    source: compiled
    evidence:
      - travel-agent-0-000075#1
      - travel-agent-0-000126#3
      - travel-agent-0-000181#12
  - rule: IF customer tell_me_about_london THEN say sure_the_london_trip_visits_central_london
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000000#3
      - travel-agent-0-000006#3
      - travel-agent-0-000021#3
  - rule: IF customer tell_me_about_london, topic desert THEN say the_sahara_desert_trip_goes_to_the_sahara
    support: 6
    probability: 0.3068
    alternatives:
      sure_the_sahara_desert_trip_visits_the_sahara: 0.2863
      the_sahara_desert_trip_takes: 0.2602
    source: compiled
    evidence:
      - travel-agent-0-000000#3
      - travel-agent-0-000006#3
      - travel-agent-0-000021#3
  - rule: IF customer tell_me_about_london, topic antarctica THEN say the_antarctic_cruise_takes_you_to_the_antarctic
    support: 7
    probability: 0.3172
    alternatives:
      sure_the_antarctic_cruise_visits_the_antarctic: 0.2873
      the_antarctic_cruise_goes_to_the_antarctic: 0.2778
      the_antarctic_peninsula_sailing_from_ushuaia: 0.1177
    source: compiled
    evidence:
      - travel-agent-0-000000#3
      - travel-agent-0-000006#3
      - travel-agent-0-000118#8
  - rule: IF customer i_think_i_ll_take_the_desert_trip THEN say okay_that_s_a_great_choice
    support: 4
    probability: 0.5
    alternatives:
      wonderful_let_s_get_you_booked: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000016#13
      - travel-agent-0-000022#22
      - travel-agent-0-000027#6
  - rule: IF customer where_does_this_package_go THEN say the_antarctic_peninsula_sailing_from_ushuaia
    support: 3
    probability: 0.6
    alternatives:
      it_goes_to_the_sahara_desert_in_morocco: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000021#5
      - travel-agent-0-000043#11
      - travel-agent-0-000062#7
  - rule: IF customer where_does_this_package_go, topic london THEN say central_london_in_england
    support: 5
    probability: 0.1556
    alternatives:
      it_goes_to_central_london_in_england_2: 0.143
      that_is_central_london_in_england_2: 0.1405
      that_is_central_london_in_england: 0.1394
    source: compiled
    evidence:
      - travel-agent-0-000021#5
      - travel-agent-0-000170#8
      - travel-agent-0-000181#15
  - rule: IF customer where_does_this_package_go, topic desert THEN say it_goes_to_the_sahara_desert_in_morocco
    support: 6
    probability: 0.1985
    alternatives:
      the_sahara_desert_in_morocco_starting: 0.1908
      the_sahara_desert_in_morocco_starting_2: 0.169
      that_is_the_sahara_desert_in_morocco_starting: 0.1364
    source: compiled
    evidence:
      - travel-agent-0-000133#9
      - travel-agent-0-000171#7
  - rule: IF customer um_how_long_would_that_one THEN say five_nights
    support: 2
    probability: 0.5
    alternatives:
      that_is_five_nights: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000024#5
      - travel-agent-0-000035#5
      - travel-agent-0-000103#8
  - rule: IF customer um_how_long_would_that_one, topic desert THEN say the_trip_is_fourteen_nights
    support: 6
    probability: 0.1704
    alternatives:
      fourteen_nights: 0.1664
      that_is_fourteen_nights: 0.1645
      it_lasts_fourteen_nights: 0.149
    source: compiled
    evidence:
      - travel-agent-0-000111#5
      - travel-agent-0-000118#3
      - travel-agent-0-000190#3
  - rule: IF customer um_how_long_would_that_one, topic antarctica THEN say ten_days
    support: 5
    probability: 0.1876
    alternatives:
      that_is_ten_days_just_so_you_can: 0.1795
      the_trip_is_ten_days: 0.1773
      that_is_ten_days: 0.1646
    source: compiled
    evidence:
      - travel-agent-0-000035#5
  - rule: IF customer who_would_i_be_with_on_this_one THEN say you_travel_on_your_own_with_a_city
    support: 3
    probability: 0.6
    alternatives:
      a_group_of_eight_travelers_with_a_desert: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000012#7
      - travel-agent-0-000053#4
      - travel-agent-0-000058#10
  - rule: IF customer who_would_i_be_with_on_this_one, topic desert THEN say a_group_of_eight_travelers_with_a_desert
    support: 7
    probability: 0.303
    alternatives:
      you_will_be_with_a_group_of_eight: 0.2649
      you_will_be_with_a_group_of_eight_2: 0.2061
    source: compiled
    evidence:
      - travel-agent-0-000012#7
      - travel-agent-0-000066#9
      - travel-agent-0-000111#3
  - rule: IF customer who_would_i_be_with_on_this_one, topic antarctica THEN say it_is_about_a_hundred_passengers
    support: 6
    probability: 0.2981
    alternatives:
      you_will_be_with_about_a_hundred_passengers: 0.2295
      it_is_about_a_hundred_passengers_2: 0.2108
      about_a_hundred_passengers_and_a_team: 0.1146
    source: compiled
    evidence:
      - travel-agent-0-000058#10
      - travel-agent-0-000094#8
  - rule: IF customer what_comes_with_the_trip THEN say flights_the_camel_caravan_tent_camps_and_all
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000014#4
      - travel-agent-0-000045#1
      - travel-agent-0-000046#9
  - rule: IF customer what_comes_with_the_trip, topic closing THEN say it_comes_with_flights_a_central_hotel_3
    support: 2
    probability: 0.84
    alternatives:
      do_you_have_any_other_questions: 0.16
    source: compiled
    evidence:
      - travel-agent-0-000014#4
      - travel-agent-0-000045#1
      - travel-agent-0-000046#9
  - rule: IF customer what_comes_with_the_trip, topic london THEN say you_get_flights_a_central_hotel_and_one
    support: 4
    probability: 0.2153
    alternatives:
      it_comes_with_flights_a_central_hotel_2: 0.1907
      it_comes_with_flights_a_central_hotel: 0.1858
      that_includes_flights_a_central_hotel_and_one: 0.1744
    source: compiled
    evidence:
      - travel-agent-0-000014#4
  - rule: IF customer what_comes_with_the_trip, topic antarctica THEN say your_cabin_all_meals_and_the_expedition_gear
    support: 4
    probability: 0.2878
    alternatives:
      your_cabin_all_meals_and_the_expedition_gear_2: 0.2319
      you_get_your_cabin_all_meals: 0.2249
      that_includes_your_cabin_all_meals: 0.1798
    source: compiled
    evidence:
      - travel-agent-0-000110#11
  - rule: IF customer does_that_package_include_meals THEN say you_get_flights_a_central_hotel_and_one
    support: 3
    probability: 0.6
    alternatives:
      that_includes_your_cabin_all_meals: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000045#3
      - travel-agent-0-000079#7
      - travel-agent-0-000082#5
  - rule: IF customer does_that_package_include_meals, topic closing THEN say it_comes_with_flights_a_central_hotel_3
    support: 5
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000079#7
  - rule: IF customer does_that_package_include_meals, topic desert THEN say it_comes_with_flights_the_camel_caravan_tent
    support: 6
    probability: 0.2242
    alternatives:
      flights_the_camel_caravan_tent_camps_and_all: 0.2021
      that_includes_flights_the_camel_caravan_tent: 0.1942
      that_includes_flights_the_camel_caravan_tent_2: 0.193
    source: compiled
    evidence:
      - travel-agent-0-000166#9
      - travel-agent-0-000171#4
  - rule: IF customer does_that_package_include_meals, topic antarctica THEN say your_cabin_all_meals_and_the_expedition_gear
    support: 5
    probability: 0.3033
    alternatives:
      your_cabin_all_meals_and_the_expedition_gear_2: 0.247
      you_get_your_cabin_all_meals: 0.2407
      that_includes_your_cabin_all_meals: 0.209
    source: compiled
    evidence:
      - travel-agent-0-000166#3
      - travel-agent-0-000176#4
  - rule: IF customer what_do_i_get_with_this_one THEN say it_comes_with_flights_a_central_hotel_3
    support: 2
    probability: 0.5
    alternatives:
      that_includes_flights_the_camel_caravan_tent: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000023#8
      - travel-agent-0-000051#9
      - travel-agent-0-000066#6
  - rule: IF customer what_do_i_get_with_this_one, topic london THEN say you_get_flights_a_central_hotel_and_one
    support: 4
    probability: 0.2198
    alternatives:
      it_comes_with_flights_a_central_hotel_2: 0.2063
      flights_a_central_hotel_and_one_theater_ticket: 0.1919
      that_includes_flights_a_central_hotel_and_one: 0.1724
    source: compiled
    evidence:
      - travel-agent-0-000023#8
      - travel-agent-0-000051#9
      - travel-agent-0-000066#6
  - rule: IF customer what_do_i_get_with_this_one, topic desert THEN say it_comes_with_flights_the_camel_caravan_tent
    support: 5
    probability: 0.2191
    alternatives:
      that_includes_flights_the_camel_caravan_tent: 0.1999
      that_includes_flights_the_camel_caravan_tent_2: 0.1973
      flights_the_camel_caravan_tent_camps_and_all: 0.1926
    source: compiled
    evidence:
      - travel-agent-0-000051#9
      - travel-agent-0-000066#6
      - travel-agent-0-000134#17
  - rule: IF customer what_do_i_get_with_this_one, topic antarctica THEN say your_cabin_all_meals_and_the_expedition_gear
    support: 4
    probability: 0.3078
    alternatives:
      you_get_your_cabin_all_meals: 0.2531
      your_cabin_all_meals_and_the_expedition_gear_2: 0.2529
      that_includes_your_cabin_all_meals: 0.1862
    source: compiled
    evidence:
      - travel-agent-0-000023#8
      - travel-agent-0-000078#10
  - rule: IF customer what_about_the_sahara_desert THEN say sure_the_sahara_desert_trip_visits_the_sahara
    support: 3
    probability: 0.4286
    alternatives:
      the_sahara_desert_trip_goes_to_the_sahara: 0.2857
      the_sahara_desert_trip_takes: 0.2857
    source: compiled
    evidence:
      - travel-agent-0-000000#5
      - travel-agent-0-000029#8
      - travel-agent-0-000030#4
  - rule: IF customer what_about_the_sahara_desert, topic london THEN say the_london_trip_goes_to_central_london
    support: 5
    probability: 0.2169
    alternatives:
      sure_the_london_trip_visits_central_london: 0.2116
      the_london_trip_takes_you_to_central_london: 0.1975
    source: compiled
    evidence:
      - travel-agent-0-000000#5
      - travel-agent-0-000029#8
      - travel-agent-0-000030#4
  - rule: IF customer what_about_the_sahara_desert, topic antarctica THEN say the_antarctic_cruise_takes_you_to_the_antarctic
    support: 5
    probability: 0.2693
    alternatives:
      sure_the_antarctic_cruise_visits_the_antarctic: 0.2434
      the_antarctic_cruise_goes_to_the_antarctic: 0.2354
      the_antarctic_peninsula_sailing_from_ushuaia: 0.1233
    source: compiled
    evidence:
      - travel-agent-0-000000#5
      - travel-agent-0-000029#8
      - travel-agent-0-000030#4
  - rule: IF customer i_m_interested_in_london THEN say sure_the_london_trip_visits_central_london
    support: 3
    probability: 0.4286
    alternatives:
      the_antarctic_cruise_takes_you_to_the_antarctic: 0.2857
      the_london_trip_takes_you_to_central_london: 0.2857
    source: compiled
    evidence:
      - travel-agent-0-000003#2
      - travel-agent-0-000032#2
      - travel-agent-0-000087#3
  - rule: IF customer i_m_interested_in_london, topic desert THEN say the_sahara_desert_trip_goes_to_the_sahara
    support: 5
    probability: 0.3053
    alternatives:
      sure_the_sahara_desert_trip_visits_the_sahara: 0.287
      the_sahara_desert_trip_takes: 0.2591
    source: compiled
    evidence:
      - travel-agent-0-000003#2
      - travel-agent-0-000032#2
      - travel-agent-0-000087#3
  - rule: IF customer i_m_interested_in_london, topic antarctica THEN say the_antarctic_cruise_takes_you_to_the_antarctic
    support: 6
    probability: 0.3231
    alternatives:
      sure_the_antarctic_cruise_visits_the_antarctic: 0.2887
      the_antarctic_cruise_goes_to_the_antarctic: 0.2789
      the_antarctic_peninsula_sailing_from_ushuaia: 0.1093
    source: compiled
    evidence:
      - travel-agent-0-000122#6
      - travel-agent-0-000159#3
  - rule: IF customer i_m_not_sure_what_i_want THEN say great_let_me_help
    support: 3
    probability: 0.4286
    alternatives:
      bye_have_a_nice_day: 0.2857
      sure_no_problem: 0.2857
    source: compiled
    evidence:
      - travel-agent-0-000002#11
      - travel-agent-0-000069#14
      - travel-agent-0-000084#1
  - rule: IF customer is_that_one_a_group_trip THEN say you_travel_on_your_own_with_a_city
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000040#13
      - travel-agent-0-000056#15
      - travel-agent-0-000086#5
  - rule: IF customer is_that_one_a_group_trip, topic desert THEN say a_group_of_eight_travelers_with_a_desert
    support: 6
    probability: 0.3909
    alternatives:
      you_will_be_with_a_group_of_eight: 0.3444
      you_will_be_with_a_group_of_eight_2: 0.2647
    source: compiled
    evidence:
      - travel-agent-0-000086#5
      - travel-agent-0-000129#6
  - rule: IF customer is_that_one_a_group_trip, topic antarctica THEN say it_is_about_a_hundred_passengers
    support: 6
    probability: 0.3189
    alternatives:
      you_will_be_with_about_a_hundred_passengers: 0.2542
      it_is_about_a_hundred_passengers_2: 0.2344
      about_a_hundred_passengers_and_a_team: 0.1285
    source: compiled
    evidence:
      - travel-agent-0-000143#8
      - travel-agent-0-000174#2
  - rule: IF customer how_long_is_that_one THEN say that_is_ten_days_just_so_you_can
    support: 2
    probability: 0.5
    alternatives:
      the_trip_is_fourteen_nights: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000022#14
      - travel-agent-0-000036#5
      - travel-agent-0-000037#3
  - rule: IF customer how_long_is_that_one, topic london THEN say five_nights
    support: 4
    probability: 0.1976
    alternatives:
      that_is_five_nights_if_that_helps: 0.1866
      it_lasts_five_nights: 0.1739
      that_is_five_nights: 0.1728
    source: compiled
    evidence:
      - travel-agent-0-000036#5
  - rule: IF customer how_long_is_that_one, topic desert THEN say the_trip_is_fourteen_nights
    support: 6
    probability: 0.1771
    alternatives:
      fourteen_nights: 0.1716
      that_is_fourteen_nights: 0.1687
      it_lasts_fourteen_nights: 0.1521
    source: compiled
    evidence:
      - travel-agent-0-000078#20
      - travel-agent-0-000179#28
  - rule: IF customer how_much_is_the_desert_package THEN say it_costs_three_thousand_dollars
    support: 2
    probability: 0.5
    alternatives:
      three_thousand_dollars_in_total: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000028#1
      - travel-agent-0-000078#24
      - travel-agent-0-000080#6
  - rule: IF customer how_much_is_the_desert_package, topic london THEN say it_costs_twelve_hundred_dollars
    support: 3
    probability: 0.123
    alternatives:
      that_is_twelve_hundred_dollars_which_is_good: 0.1173
      that_is_twelve_hundred_dollars: 0.1107
      the_price_is_twelve_hundred_dollars: 0.1104
    source: compiled
    evidence:
      - travel-agent-0-000091#4
  - rule: IF customer how_much_is_the_desert_package, topic antarctica THEN say eight_thousand_dollars_in_total
    support: 3
    probability: 0.1372
    alternatives:
      that_is_eight_thousand_dollars: 0.1359
      that_is_eight_thousand_dollars_so_it_should: 0.1205
      it_costs_eight_thousand_dollars: 0.1197
    source: compiled
    evidence:
      - travel-agent-0-000028#1
      - travel-agent-0-000078#24
      - travel-agent-0-000080#6
  - rule: IF customer what_is_included_in_this_package THEN say flights_a_central_hotel_and_one_theater_ticket
    support: 3
    probability: 0.5
    alternatives:
      your_cabin_all_meals_and_the_expedition_gear: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000015#7
      - travel-agent-0-000019#16
      - travel-agent-0-000022#2
  - rule: IF customer what_is_included_in_this_package, topic closing THEN say it_comes_with_flights_a_central_hotel_3
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000015#7
      - travel-agent-0-000019#16
      - travel-agent-0-000022#2
  - rule: IF customer what_is_included_in_this_package, topic desert THEN say it_comes_with_flights_the_camel_caravan_tent
    support: 6
    probability: 0.2336
    alternatives:
      that_includes_flights_the_camel_caravan_tent_2: 0.2009
      that_includes_flights_the_camel_caravan_tent: 0.1898
      you_get_flights_the_camel_caravan_tent_camps: 0.188
    source: compiled
    evidence:
      - travel-agent-0-000019#16
      - travel-agent-0-000120#4
  - rule: IF customer what_is_included_in_this_package, topic antarctica THEN say your_cabin_all_meals_and_the_expedition_gear
    support: 6
    probability: 0.3198
    alternatives:
      your_cabin_all_meals_and_the_expedition_gear_2: 0.2564
      you_get_your_cabin_all_meals: 0.2358
      that_includes_your_cabin_all_meals: 0.188
    source: compiled
    evidence:
      - travel-agent-0-000022#2
      - travel-agent-0-000042#3
      - travel-agent-0-000173#3
  - rule: IF customer what_do_i_get_with_the_trip THEN say it_comes_with_flights_a_central_hotel
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000004#11
      - travel-agent-0-000016#11
      - travel-agent-0-000073#6
  - rule: IF customer what_do_i_get_with_the_trip, topic closing THEN say it_comes_with_flights_a_central_hotel_3
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000004#11
      - travel-agent-0-000016#11
      - travel-agent-0-000073#6
  - rule: IF customer what_do_i_get_with_the_trip, topic london THEN say you_get_flights_a_central_hotel_and_one
    support: 4
    probability: 0.1788
    alternatives:
      it_comes_with_flights_a_central_hotel_2: 0.1591
      flights_a_central_hotel_and_one_theater_ticket: 0.1455
      it_comes_with_flights_a_central_hotel: 0.142
    source: compiled
    evidence:
      - travel-agent-0-000016#11
      - travel-agent-0-000074#14
      - travel-agent-0-000085#4
  - rule: IF customer what_do_i_get_with_the_trip, topic desert THEN say it_comes_with_flights_the_camel_caravan_tent
    support: 4
    probability: 0.1653
    alternatives:
      flights_the_camel_caravan_tent_camps_and_all: 0.1592
      that_includes_flights_the_camel_caravan_tent: 0.1534
      that_includes_flights_the_camel_caravan_tent_2: 0.1423
    source: compiled
    evidence:
      - travel-agent-0-000004#11
      - travel-agent-0-000154#5
      - travel-agent-0-000169#9
  - rule: IF customer what_do_i_get_with_the_trip, topic antarctica THEN say your_cabin_all_meals_and_the_expedition_gear
    support: 3
    probability: 0.2203
    alternatives:
      your_cabin_all_meals_and_the_expedition_gear_2: 0.1788
      you_get_your_cabin_all_meals: 0.1721
      that_includes_your_cabin_all_meals: 0.1481
    source: compiled
    evidence:
      - travel-agent-0-000073#6
  - rule: IF customer what_activities_are_there_on_this_one THEN say the_highlights_are_penguin_watching_kayaking
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000019#14
      - travel-agent-0-000030#5
      - travel-agent-0-000037#9
  - rule: IF customer what_activities_are_there_on_this_one, topic london THEN say there_is_museums_a_west_end_show
    support: 6
    probability: 0.2426
    alternatives:
      you_can_enjoy_museums_a_west_end_show: 0.1989
      there_is_museums_a_west_end_show_3: 0.1981
      the_highlights_are_museums_a_west_end_show: 0.1812
    source: compiled
    evidence:
      - travel-agent-0-000038#6
      - travel-agent-0-000053#11
  - rule: IF customer what_activities_are_there_on_this_one, topic desert THEN say camel_trekking_sandboarding_and_stargazing
    support: 6
    probability: 0.2119
    alternatives:
      you_can_enjoy_camel_trekking_sandboarding_2: 0.2091
      you_can_enjoy_camel_trekking_sandboarding_3: 0.2007
      there_is_camel_trekking_sandboarding: 0.1896
    source: compiled
    evidence:
      - travel-agent-0-000019#14
      - travel-agent-0-000066#8
      - travel-agent-0-000078#29
  - rule: IF customer so_what_would_i_do_on_that_trip THEN say the_highlights_are_penguin_watching_kayaking
    support: 2
    probability: 0.5
    alternatives:
      there_is_camel_trekking_sandboarding: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000078#3
      - travel-agent-0-000083#3
      - travel-agent-0-000110#10
  - rule: IF customer so_what_would_i_do_on_that_trip, topic london THEN say there_is_museums_a_west_end_show
    support: 4
    probability: 0.1754
    alternatives:
      you_can_enjoy_museums_a_west_end_show: 0.1371
      there_is_museums_a_west_end_show_3: 0.1354
      there_is_museums_a_west_end_show_2: 0.134
    source: compiled
    evidence:
      - travel-agent-0-000083#3
      - travel-agent-0-000146#14
  - rule: IF customer so_what_would_i_do_on_that_trip, topic desert THEN say camel_trekking_sandboarding_and_stargazing
    support: 4
    probability: 0.1405
    alternatives:
      you_can_enjoy_camel_trekking_sandboarding_2: 0.1395
      you_can_enjoy_camel_trekking_sandboarding_3: 0.1355
      there_is_camel_trekking_sandboarding: 0.1312
    source: compiled
    evidence:
      - travel-agent-0-000110#10
      - travel-agent-0-000148#3
      - travel-agent-0-000178#11
  - rule: IF customer how_much_is_the_boat_cruise_to_antarctica THEN say ten_days
    support: 3
    probability: 0.0834
    source: compiled
    evidence:
      - travel-agent-0-000019#7
      - travel-agent-0-000066#1
      - travel-agent-0-000080#7
  - rule: IF customer how_much_is_the_boat_cruise_to_antarctica, topic london THEN say five_nights
    support: 2
    probability: 0.1077
    alternatives:
      that_is_five_nights_if_that_helps: 0.1032
      it_lasts_five_nights: 0.1006
    source: compiled
    evidence:
      - travel-agent-0-000019#7
      - travel-agent-0-000066#1
      - travel-agent-0-000080#7
  - rule: IF customer how_much_is_the_boat_cruise_to_antarctica, topic desert THEN say the_trip_is_fourteen_nights
    support: 3
    probability: 0.1213
    alternatives:
      fourteen_nights: 0.1174
      that_is_fourteen_nights: 0.1166
      it_lasts_fourteen_nights: 0.1046
    source: compiled
    evidence:
      - travel-agent-0-000179#15
  - rule: IF customer so_um_the_boat_cruise_to_antarctica_what THEN say sure_the_antarctic_cruise_visits_the_antarctic
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000027#5
      - travel-agent-0-000049#2
      - travel-agent-0-000052#2
  - rule: IF customer so_um_the_boat_cruise_to_antarctica_what, topic london THEN say the_london_trip_goes_to_central_london
    support: 3
    probability: 0.2414
    alternatives:
      sure_the_london_trip_visits_central_london: 0.2343
      the_london_trip_takes_you_to_central_london: 0.2244
    source: compiled
    evidence:
      - travel-agent-0-000027#5
      - travel-agent-0-000049#2
      - travel-agent-0-000052#2
  - rule: IF customer so_um_the_boat_cruise_to_antarctica_what, topic desert THEN say the_sahara_desert_trip_goes_to_the_sahara
    support: 3
    probability: 0.2245
    alternatives:
      sure_the_sahara_desert_trip_visits_the_sahara: 0.2036
      the_sahara_desert_trip_takes: 0.2032
    source: compiled
    evidence:
      - travel-agent-0-000027#5
      - travel-agent-0-000049#2
      - travel-agent-0-000052#2
  - rule: IF customer what_about_the_desert THEN say sure_the_sahara_desert_trip_visits_the_sahara
    support: 3
    probability: 0.6
    alternatives:
      the_london_trip_takes_you_to_central_london: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000036#2
      - travel-agent-0-000052#5
      - travel-agent-0-000063#2
  - rule: IF customer what_about_the_desert, topic london THEN say the_london_trip_goes_to_central_london
    support: 6
    probability: 0.3199
    alternatives:
      sure_the_london_trip_visits_central_london: 0.3149
      the_london_trip_takes_you_to_central_london: 0.3033
    source: compiled
    evidence:
      - travel-agent-0-000099#2
      - travel-agent-0-000158#1
      - travel-agent-0-000184#1
  - rule: IF customer what_about_the_desert, topic antarctica THEN say the_antarctic_cruise_takes_you_to_the_antarctic
    support: 6
    probability: 0.3272
    alternatives:
      sure_the_antarctic_cruise_visits_the_antarctic: 0.3023
      the_antarctic_cruise_goes_to_the_antarctic: 0.291
    source: compiled
    evidence:
      - travel-agent-0-000036#2
      - travel-agent-0-000162#3
  - rule: IF customer how_much_does_this_package_cost THEN say it_costs_twelve_hundred_dollars
    support: 2
    probability: 0.5
    alternatives:
      that_is_three_thousand_dollars: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000001#32
      - travel-agent-0-000040#9
      - travel-agent-0-000071#9
  - rule: IF customer how_much_does_this_package_cost, topic desert THEN say that_is_three_thousand_dollars
    support: 5
    probability: 0.1898
    alternatives:
      that_is_three_thousand_dollars_so_it_should: 0.1829
      three_thousand_dollars_in_total: 0.169
      it_costs_three_thousand_dollars: 0.1629
    source: compiled
    evidence:
      - travel-agent-0-000109#4
      - travel-agent-0-000130#10
      - travel-agent-0-000158#9
  - rule: IF customer how_much_does_this_package_cost, topic antarctica THEN say that_is_eight_thousand_dollars
    support: 5
    probability: 0.2031
    alternatives:
      eight_thousand_dollars_in_total: 0.1865
      that_is_eight_thousand_dollars_so_it_should: 0.1631
      it_costs_eight_thousand_dollars: 0.1601
    source: compiled
    evidence:
      - travel-agent-0-000071#9
  - rule: IF customer okay_how_much_is_this_package THEN say three_thousand_dollars_in_total
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000028#4
      - travel-agent-0-000054#13
      - travel-agent-0-000057#5
  - rule: IF customer okay_how_much_is_this_package, topic london THEN say it_costs_twelve_hundred_dollars
    support: 3
    probability: 0.1558
    alternatives:
      that_is_twelve_hundred_dollars_which_is_good: 0.1518
      that_is_twelve_hundred_dollars: 0.1473
      the_price_is_twelve_hundred_dollars: 0.1396
    source: compiled
    evidence:
      - travel-agent-0-000054#13
      - travel-agent-0-000057#5
      - travel-agent-0-000183#32
  - rule: IF customer okay_how_much_is_this_package, topic desert THEN say that_is_three_thousand_dollars_so_it_should
    support: 4
    probability: 0.149
    alternatives:
      it_costs_three_thousand_dollars: 0.143
      three_thousand_dollars_in_total: 0.1392
      that_is_three_thousand_dollars: 0.126
    source: compiled
    evidence:
      - travel-agent-0-000121#5
      - travel-agent-0-000191#19
  - rule: IF customer okay_how_much_is_this_package, topic antarctica THEN say eight_thousand_dollars_in_total
    support: 4
    probability: 0.1672
    alternatives:
      that_is_eight_thousand_dollars: 0.1613
      it_costs_eight_thousand_dollars: 0.1454
      that_is_eight_thousand_dollars_so_it_should: 0.1424
    source: compiled
    evidence:
      - travel-agent-0-000028#4
      - travel-agent-0-000179#17
  - rule: IF customer who_else_goes_on_this_one THEN say a_group_of_eight_travelers_with_a_desert
    support: 3
    probability: 0.6
    alternatives:
      it_is_you_travel_on_your_own: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000047#3
      - travel-agent-0-000067#8
      - travel-agent-0-000072#11
  - rule: IF customer who_else_goes_on_this_one, topic london THEN say you_travel_on_your_own_with_a_city
    support: 5
    probability: 0.3936
    alternatives:
      it_is_you_travel_on_your_own: 0.3275
      you_will_be_with_you_travel: 0.2789
    source: compiled
    evidence:
      - travel-agent-0-000047#3
      - travel-agent-0-000067#8
      - travel-agent-0-000116#5
  - rule: IF customer who_else_goes_on_this_one, topic antarctica THEN say it_is_about_a_hundred_passengers
    support: 4
    probability: 0.3544
    alternatives:
      you_will_be_with_about_a_hundred_passengers: 0.2685
      it_is_about_a_hundred_passengers_2: 0.242
      about_a_hundred_passengers_and_a_team: 0.1351
    source: compiled
    evidence:
      - travel-agent-0-000047#3
      - travel-agent-0-000067#8
      - travel-agent-0-000072#11
  - rule: IF customer so_uh_what_does_that_one_cost THEN say that_is_three_thousand_dollars
    support: 2
    probability: 0.0341
    source: compiled
    evidence:
      - travel-agent-0-000012#10
      - travel-agent-0-000059#4
      - travel-agent-0-000060#5
  - rule: IF customer so_uh_what_does_that_one_cost, topic antarctica THEN say that_is_eight_thousand_dollars
    support: 3
    probability: 0.1467
    alternatives:
      eight_thousand_dollars_in_total: 0.127
      that_is_eight_thousand_dollars_so_it_should: 0.1153
      it_costs_eight_thousand_dollars: 0.1082
    source: compiled
    evidence:
      - travel-agent-0-000059#4
      - travel-agent-0-000117#14
  - rule: IF customer what_can_i_do_on_that_package THEN say there_is_museums_a_west_end_show
    support: 3
    probability: 0.6
    alternatives:
      camel_trekking_sandboarding_and_stargazing: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000015#10
      - travel-agent-0-000015#11
      - travel-agent-0-000053#10
  - rule: IF customer what_can_i_do_on_that_package, topic desert THEN say camel_trekking_sandboarding_and_stargazing
    support: 5
    probability: 0.2139
    alternatives:
      you_can_enjoy_camel_trekking_sandboarding_2: 0.2086
      you_can_enjoy_camel_trekking_sandboarding_3: 0.2019
      there_is_camel_trekking_sandboarding: 0.1901
    source: compiled
    evidence:
      - travel-agent-0-000162#8
      - travel-agent-0-000183#10
  - rule: IF customer what_can_i_do_on_that_package, topic antarctica THEN say penguin_watching_kayaking_among_icebergs
    support: 4
    probability: 0.2207
    alternatives:
      you_can_enjoy_penguin_watching_kayaking_among: 0.2046
      the_highlights_are_penguin_watching_kayaking: 0.198
      there_is_penguin_watching_kayaking_among: 0.1803
    source: compiled
    evidence:
      - travel-agent-0-000015#10
      - travel-agent-0-000015#11
      - travel-agent-0-000053#10
  - rule: IF customer what_can_i_do_on_this_one THEN say camel_trekking_sandboarding_and_stargazing
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000004#7
      - travel-agent-0-000007#9
      - travel-agent-0-000171#9
  - rule: IF customer what_can_i_do_on_this_one, topic london THEN say there_is_museums_a_west_end_show
    support: 4
    probability: 0.2305
    alternatives:
      you_can_enjoy_museums_a_west_end_show: 0.1856
      there_is_museums_a_west_end_show_3: 0.1823
      there_is_museums_a_west_end_show_2: 0.1766
    source: compiled
    evidence:
      - travel-agent-0-000176#19
  - rule: IF customer what_can_i_do_on_this_one, topic antarctica THEN say penguin_watching_kayaking_among_icebergs
    support: 4
    probability: 0.2235
    alternatives:
      you_can_enjoy_penguin_watching_kayaking_among: 0.2037
      the_highlights_are_penguin_watching_kayaking: 0.1978
      there_is_penguin_watching_kayaking_among: 0.178
    source: compiled
    evidence:
      - travel-agent-0-000007#9
  - rule: IF customer so_what_would_i_do_on_this_package THEN say camel_trekking_sandboarding_and_stargazing
    support: 2
    probability: 0.3333
    alternatives:
      there_is_camel_trekking_sandboarding: 0.3333
      you_can_enjoy_camel_trekking_sandboarding_3: 0.3333
    source: compiled
    evidence:
      - travel-agent-0-000010#9
      - travel-agent-0-000017#7
      - travel-agent-0-000096#4
  - rule: IF customer so_what_would_i_do_on_this_package, topic london THEN say there_is_museums_a_west_end_show
    support: 5
    probability: 0.2454
    alternatives:
      you_can_enjoy_museums_a_west_end_show: 0.1973
      there_is_museums_a_west_end_show_3: 0.1941
      there_is_museums_a_west_end_show_2: 0.1881
    source: compiled
    evidence:
      - travel-agent-0-000010#9
      - travel-agent-0-000017#7
      - travel-agent-0-000096#4
  - rule: IF customer so_what_would_i_do_on_this_package, topic antarctica THEN say penguin_watching_kayaking_among_icebergs
    support: 4
    probability: 0.2316
    alternatives:
      you_can_enjoy_penguin_watching_kayaking_among: 0.216
      the_highlights_are_penguin_watching_kayaking: 0.2097
      there_is_penguin_watching_kayaking_among: 0.1891
    source: compiled
    evidence:
      - travel-agent-0-000010#9
      - travel-agent-0-000017#7
      - travel-agent-0-000096#4
  - rule: IF customer so_what_would_i_do_on_the_trip THEN say penguin_watching_kayaking_among_icebergs
    support: 3
    probability: 0.0526
    source: compiled
    evidence:
      - travel-agent-0-000054#5
      - travel-agent-0-000058#15
      - travel-agent-0-000067#2
  - rule: IF customer so_what_would_i_do_on_the_trip, topic london THEN say there_is_museums_a_west_end_show
    support: 3
    probability: 0.1431
    alternatives:
      there_is_museums_a_west_end_show_2: 0.11
      you_can_enjoy_museums_a_west_end_show: 0.1098
      there_is_museums_a_west_end_show_3: 0.1082
    source: compiled
    evidence:
      - travel-agent-0-000096#7
      - travel-agent-0-000161#5
  - rule: IF customer so_what_would_i_do_on_the_trip, topic desert THEN say camel_trekking_sandboarding_and_stargazing
    support: 3
    probability: 0.115
    alternatives:
      you_can_enjoy_camel_trekking_sandboarding_2: 0.1147
      you_can_enjoy_camel_trekking_sandboarding_3: 0.1104
      there_is_camel_trekking_sandboarding: 0.1069
    source: compiled
    evidence:
      - travel-agent-0-000054#5
  - rule: IF customer what_about_the_trip_to_london THEN say the_london_trip_goes_to_central_london
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000001#31
      - travel-agent-0-000005#3
      - travel-agent-0-000066#15
  - rule: IF customer what_about_the_trip_to_london, topic desert THEN say the_sahara_desert_trip_goes_to_the_sahara
    support: 3
    probability: 0.123
    alternatives:
      sure_the_sahara_desert_trip_visits_the_sahara: 0.1122
      the_sahara_desert_trip_takes: 0.1088
    source: compiled
    evidence:
      - travel-agent-0-000005#3
  - rule: IF customer what_about_the_trip_to_london, topic antarctica THEN say the_antarctic_cruise_takes_you_to_the_antarctic
    support: 3
    probability: 0.1576
    alternatives:
      sure_the_antarctic_cruise_visits_the_antarctic: 0.1445
      the_antarctic_cruise_goes_to_the_antarctic: 0.1374
    source: compiled
    evidence:
      - travel-agent-0-000001#31
      - travel-agent-0-000005#3
      - travel-agent-0-000066#15
  - rule: IF customer i_m_interested_in_the_london_package THEN say the_london_trip_takes_you_to_central_london
    support: 3
    probability: 0.6
    alternatives:
      the_london_trip_goes_to_central_london: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000039#3
      - travel-agent-0-000051#2
      - travel-agent-0-000056#6
  - rule: IF customer i_m_interested_in_the_london_package, topic desert THEN say the_sahara_desert_trip_goes_to_the_sahara
    support: 4
    probability: 0.2443
    alternatives:
      sure_the_sahara_desert_trip_visits_the_sahara: 0.2308
      the_sahara_desert_trip_takes: 0.2082
    source: compiled
    evidence:
      - travel-agent-0-000107#4
  - rule: IF customer i_m_interested_in_the_london_package, topic antarctica THEN say the_antarctic_cruise_takes_you_to_the_antarctic
    support: 4
    probability: 0.3003
    alternatives:
      sure_the_antarctic_cruise_visits_the_antarctic: 0.2747
      the_antarctic_cruise_goes_to_the_antarctic: 0.2634
    source: compiled
    evidence:
      - travel-agent-0-000039#3
      - travel-agent-0-000051#2
      - travel-agent-0-000056#6
  - rule: IF customer sure_kind_or_cabin THEN say camel_trekking_sandboarding_and_stargazing
    support: 2
    probability: 0.0494
    source: compiled
    evidence:
      - travel-agent-0-000004#0
      - travel-agent-0-000026#7
      - travel-agent-0-000100#7
  - rule: IF customer sure_kind_or_cabin, topic london THEN say there_is_museums_a_west_end_show
    support: 2
    probability: 0.1184
    source: compiled
    evidence:
      - travel-agent-0-000156#3
      - travel-agent-0-000179#2
  - rule: IF customer uh_where_would_that_package_take THEN say you_would_be_in_the_antarctic_peninsula_sailing
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000011#5
      - travel-agent-0-000042#5
      - travel-agent-0-000094#3
  - rule: IF customer uh_where_would_that_package_take, topic london THEN say central_london_in_england
    support: 4
    probability: 0.1818
    alternatives:
      it_goes_to_central_london_in_england_2: 0.1718
      that_is_central_london_in_england_2: 0.1697
      that_is_central_london_in_england_which: 0.1691
    source: compiled
    evidence:
      - travel-agent-0-000011#5
      - travel-agent-0-000042#5
      - travel-agent-0-000103#5
  - rule: IF customer uh_where_would_that_package_take, topic desert THEN say it_goes_to_the_sahara_desert_in_morocco
    support: 4
    probability: 0.2072
    alternatives:
      the_sahara_desert_in_morocco_starting: 0.2019
      the_sahara_desert_in_morocco_starting_2: 0.1803
      that_is_the_sahara_desert_in_morocco_starting: 0.1536
    source: compiled
    evidence:
      - travel-agent-0-000094#3
      - travel-agent-0-000162#9
  - rule: IF customer so_where_is_that_package THEN say central_london_in_england
    support: 3
    probability: 0.0814
    source: compiled
    evidence:
      - travel-agent-0-000055#8
      - travel-agent-0-000128#9
      - travel-agent-0-000138#10
  - rule: IF customer so_where_is_that_package, topic desert THEN say the_sahara_desert_in_morocco_starting
    support: 2
    probability: 0.2048
    alternatives:
      it_goes_to_the_sahara_desert_in_morocco: 0.1988
      the_sahara_desert_in_morocco_starting_2: 0.1876
      that_is_the_sahara_desert_in_morocco_starting: 0.146
    source: compiled
    evidence:
      - travel-agent-0-000128#9
      - travel-agent-0-000142#9
  - rule: IF customer so_where_is_that_package, topic antarctica THEN say the_antarctic_peninsula_sailing_from_ushuaia
    support: 2
    probability: 0.361
    alternatives:
      you_would_be_in_the_antarctic_peninsula_sailing: 0.3269
      that_is_the_antarctic_peninsula_sailing: 0.3121
    source: compiled
    evidence:
      - travel-agent-0-000055#8
      - travel-agent-0-000128#9
      - travel-agent-0-000138#10
  - rule: IF customer so_where THEN say it_goes_to_the_sahara_desert_in_morocco
    support: 2
    probability: 0.5
    alternatives:
      it_goes_to_the_sahara_desert_in_morocco_2: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000022#7
      - travel-agent-0-000024#7
      - travel-agent-0-000065#3
  - rule: IF customer so_where, topic london THEN say it_goes_to_central_london_in_england_2
    support: 4
    probability: 0.1802
    alternatives:
      central_london_in_england: 0.1761
      that_is_central_london_in_england_2: 0.1743
      that_is_central_london_in_england_which: 0.168
    source: compiled
    evidence:
      - travel-agent-0-000024#7
  - rule: IF customer so_where, topic antarctica THEN say the_antarctic_peninsula_sailing_from_ushuaia
    support: 4
    probability: 0.3865
    alternatives:
      you_would_be_in_the_antarctic_peninsula_sailing: 0.3137
      that_is_the_antarctic_peninsula_sailing: 0.2998
    source: compiled
    evidence:
      - travel-agent-0-000022#7
  - rule: IF customer how_much_does_the_trip_cost THEN say that_is_eight_thousand_dollars
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000007#3
      - travel-agent-0-000023#16
      - travel-agent-0-000040#25
  - rule: IF customer how_much_does_the_trip_cost, topic london THEN say it_costs_twelve_hundred_dollars
    support: 3
    probability: 0.1681
    alternatives:
      twelve_hundred_dollars_in_total: 0.1539
      that_is_twelve_hundred_dollars_which_is_good: 0.148
      that_is_twelve_hundred_dollars_so_it_should: 0.1468
    source: compiled
    evidence:
      - travel-agent-0-000007#3
      - travel-agent-0-000103#4
  - rule: IF customer how_much_does_the_trip_cost, topic desert THEN say that_is_three_thousand_dollars_so_it_should
    support: 3
    probability: 0.1841
    alternatives:
      that_is_three_thousand_dollars: 0.1824
      it_costs_three_thousand_dollars: 0.1693
      three_thousand_dollars_in_total: 0.1661
    source: compiled
    evidence:
      - travel-agent-0-000059#6
      - travel-agent-0-000145#2
  - rule: IF customer does_that_one_include_meals THEN say you_get_flights_a_central_hotel_and_one
    support: 3
    probability: 0.0827
    source: compiled
    evidence:
      - travel-agent-0-000012#6
      - travel-agent-0-000029#6
      - travel-agent-0-000106#4
  - rule: IF customer does_that_one_include_meals, topic closing THEN say it_comes_with_flights_a_central_hotel_3
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000012#6
      - travel-agent-0-000029#6
      - travel-agent-0-000106#4
  - rule: IF customer does_that_one_include_meals, topic desert THEN say it_comes_with_flights_the_camel_caravan_tent
    support: 3
    probability: 0.2258
    alternatives:
      that_includes_flights_the_camel_caravan_tent_2: 0.2028
      flights_the_camel_caravan_tent_camps_and_all: 0.1924
      that_includes_flights_the_camel_caravan_tent: 0.1908
    source: compiled
    evidence:
      - travel-agent-0-000012#6
      - travel-agent-0-000108#5
  - rule: IF customer does_that_one_include_meals, topic antarctica THEN say your_cabin_all_meals_and_the_expedition_gear
    support: 3
    probability: 0.3077
    alternatives:
      your_cabin_all_meals_and_the_expedition_gear_2: 0.2546
      you_get_your_cabin_all_meals: 0.2452
      that_includes_your_cabin_all_meals: 0.1925
    source: compiled
    evidence:
      - travel-agent-0-000012#6
      - travel-agent-0-000029#6
      - travel-agent-0-000106#4
  - rule: IF customer what_is_there_to_do_on_this_one THEN say there_is_museums_a_west_end_show
    support: 4
    probability: 0.067
    source: compiled
    evidence:
      - travel-agent-0-000017#4
      - travel-agent-0-000058#9
      - travel-agent-0-000061#5
  - rule: IF customer what_is_there_to_do_on_this_one, topic desert THEN say camel_trekking_sandboarding_and_stargazing
    support: 4
    probability: 0.1991
    alternatives:
      you_can_enjoy_camel_trekking_sandboarding_2: 0.1952
      you_can_enjoy_camel_trekking_sandboarding_3: 0.1889
      there_is_camel_trekking_sandboarding: 0.177
    source: compiled
    evidence:
      - travel-agent-0-000101#11
      - travel-agent-0-000131#6
  - rule: IF customer what_is_there_to_do_on_this_one, topic antarctica THEN say penguin_watching_kayaking_among_icebergs
    support: 3
    probability: 0.223
    alternatives:
      you_can_enjoy_penguin_watching_kayaking_among: 0.2046
      the_highlights_are_penguin_watching_kayaking: 0.1993
      there_is_penguin_watching_kayaking_among: 0.1811
    source: compiled
    evidence:
      - travel-agent-0-000017#4
      - travel-agent-0-000058#9
  - rule: IF customer what_the_desert_package THEN say you_can_enjoy_camel_trekking_sandboarding
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000007#8
      - travel-agent-0-000048#4
      - travel-agent-0-000085#5
  - rule: IF customer what_the_desert_package, topic london THEN say there_is_museums_a_west_end_show
    support: 2
    probability: 0.1048
    source: compiled
    evidence:
      - travel-agent-0-000085#5
  - rule: IF customer so_um_the_london_trip_what THEN say the_london_trip_goes_to_central_london
    support: 3
    probability: 0.6
    alternatives:
      sure_the_london_trip_visits_central_london: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000012#13
      - travel-agent-0-000019#9
      - travel-agent-0-000061#4
  - rule: IF customer so_um_the_london_trip_what, topic desert THEN say the_sahara_desert_trip_goes_to_the_sahara
    support: 3
    probability: 0.2162
    alternatives:
      sure_the_sahara_desert_trip_visits_the_sahara: 0.2002
      the_sahara_desert_trip_takes: 0.1851
    source: compiled
    evidence:
      - travel-agent-0-000012#13
      - travel-agent-0-000019#9
      - travel-agent-0-000061#4
  - rule: IF customer so_um_the_london_trip_what, topic antarctica THEN say the_antarctic_cruise_takes_you_to_the_antarctic
    support: 4
    probability: 0.2448
    alternatives:
      sure_the_antarctic_cruise_visits_the_antarctic: 0.221
      the_antarctic_cruise_goes_to_the_antarctic: 0.2126
    source: compiled
    evidence:
      - travel-agent-0-000092#4
  - rule: IF customer tell_me_about_the_desert_trip THEN say the_sahara_desert_trip_goes_to_the_sahara
    support: 3
    probability: 0.6
    alternatives:
      sure_the_sahara_desert_trip_visits_the_sahara: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000086#4
      - travel-agent-0-000122#7
      - travel-agent-0-000127#3
  - rule: IF customer tell_me_about_the_desert_trip, topic london THEN say the_london_trip_goes_to_central_london
    support: 4
    probability: 0.2374
    alternatives:
      sure_the_london_trip_visits_central_london: 0.2347
      the_london_trip_takes_you_to_central_london: 0.2163
    source: compiled
    evidence:
      - travel-agent-0-000086#4
      - travel-agent-0-000122#7
      - travel-agent-0-000127#3
  - rule: IF customer tell_me_about_the_desert_trip, topic antarctica THEN say the_antarctic_cruise_takes_you_to_the_antarctic
    support: 4
    probability: 0.2773
    alternatives:
      sure_the_antarctic_cruise_visits_the_antarctic: 0.2498
      the_antarctic_cruise_goes_to_the_antarctic: 0.244
      the_antarctic_peninsula_sailing_from_ushuaia: 0.1146
    source: compiled
    evidence:
      - travel-agent-0-000086#4
      - travel-agent-0-000122#7
      - travel-agent-0-000127#3
  - rule: IF customer what_about_the_london_package THEN say the_london_trip_goes_to_central_london
    support: 3
    probability: 0.6
    alternatives:
      the_london_trip_takes_you_to_central_london: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000076#4
      - travel-agent-0-000085#2
      - travel-agent-0-000091#3
  - rule: IF customer what_about_the_london_package, topic desert THEN say the_sahara_desert_trip_goes_to_the_sahara
    support: 4
    probability: 0.2689
    alternatives:
      sure_the_sahara_desert_trip_visits_the_sahara: 0.2525
      the_sahara_desert_trip_takes: 0.2323
    source: compiled
    evidence:
      - travel-agent-0-000076#4
      - travel-agent-0-000085#2
      - travel-agent-0-000091#3
  - rule: IF customer what_about_the_london_package, topic antarctica THEN say the_antarctic_cruise_takes_you_to_the_antarctic
    support: 4
    probability: 0.3196
    alternatives:
      sure_the_antarctic_cruise_visits_the_antarctic: 0.2893
      the_antarctic_cruise_goes_to_the_antarctic: 0.2768
      the_antarctic_peninsula_sailing_from_ushuaia: 0.1143
    source: compiled
    evidence:
      - travel-agent-0-000076#4
      - travel-agent-0-000085#2
      - travel-agent-0-000091#3
  - rule: IF customer what_about_the_antarctica_trip THEN say the_antarctic_cruise_takes_you_to_the_antarctic
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000001#3
      - travel-agent-0-000022#1
      - travel-agent-0-000033#5
  - rule: IF customer what_about_the_antarctica_trip, topic london THEN say the_london_trip_goes_to_central_london
    support: 3
    probability: 0.1792
    alternatives:
      sure_the_london_trip_visits_central_london: 0.1755
      the_london_trip_takes_you_to_central_london: 0.1636
    source: compiled
    evidence:
      - travel-agent-0-000043#5
  - rule: IF customer what_about_the_antarctica_trip, topic desert THEN say the_sahara_desert_trip_goes_to_the_sahara
    support: 3
    probability: 0.1833
    alternatives:
      sure_the_sahara_desert_trip_visits_the_sahara: 0.167
      the_sahara_desert_trip_takes: 0.1629
    source: compiled
    evidence:
      - travel-agent-0-000001#3
      - travel-agent-0-000022#1
      - travel-agent-0-000033#5
  - rule: IF customer how_much_is_the_city_break_in_london THEN say it_lasts_five_nights
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000001#30
      - travel-agent-0-000027#2
      - travel-agent-0-000075#5
  - rule: IF customer gear_sahara_trip_includes_later THEN say we_have_three_packages_the_sahara_desert_trip
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000011#2
      - travel-agent-0-000035#2
      - travel-agent-0-000058#11
  - rule: IF customer is_the_trip_a_group_trip THEN say you_will_be_with_a_group_of_eight_2
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000052#8
      - travel-agent-0-000086#3
      - travel-agent-0-000125#5
  - rule: IF customer is_the_trip_a_group_trip, topic london THEN say you_travel_on_your_own_with_a_city
    support: 3
    probability: 0.3899
    alternatives:
      it_is_you_travel_on_your_own: 0.321
      you_will_be_with_you_travel: 0.2891
    source: compiled
    evidence:
      - travel-agent-0-000086#3
      - travel-agent-0-000129#17
  - rule: IF customer is_the_trip_a_group_trip, topic antarctica THEN say it_is_about_a_hundred_passengers
    support: 3
    probability: 0.353
    alternatives:
      you_will_be_with_about_a_hundred_passengers: 0.2692
      it_is_about_a_hundred_passengers_2: 0.2387
      about_a_hundred_passengers_and_a_team: 0.1392
    source: compiled
    evidence:
      - travel-agent-0-000052#8
      - travel-agent-0-000086#3
      - travel-agent-0-000125#5
  - rule: IF customer okay_how_much_is_that_package THEN say it_costs_three_thousand_dollars
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000051#11
      - travel-agent-0-000073#4
      - travel-agent-0-000089#3
  - rule: IF customer okay_how_much_is_that_package, topic london THEN say it_costs_twelve_hundred_dollars
    support: 2
    probability: 0.1138
    alternatives:
      that_is_twelve_hundred_dollars_which_is_good: 0.1079
      the_price_is_twelve_hundred_dollars: 0.1053
      that_is_twelve_hundred_dollars: 0.1015
    source: compiled
    evidence:
      - travel-agent-0-000112#9
  - rule: IF customer okay_how_much_is_that_package, topic antarctica THEN say that_is_eight_thousand_dollars
    support: 2
    probability: 0.1211
    alternatives:
      eight_thousand_dollars_in_total: 0.1204
      that_is_eight_thousand_dollars_so_it_should: 0.1096
      it_costs_eight_thousand_dollars: 0.1058
    source: compiled
    evidence:
      - travel-agent-0-000073#4
      - travel-agent-0-000166#5
  - rule: IF customer so_um_the_desert_package_what THEN say the_sahara_desert_trip_goes_to_the_sahara
    support: 2
    probability: 0.5
    alternatives:
      the_sahara_desert_trip_takes: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000004#13
      - travel-agent-0-000019#10
      - travel-agent-0-000050#3
  - rule: IF customer so_um_the_desert_package_what, topic london THEN say the_london_trip_goes_to_central_london
    support: 4
    probability: 0.321
    alternatives:
      sure_the_london_trip_visits_central_london: 0.3164
      the_london_trip_takes_you_to_central_london: 0.2961
    source: compiled
    evidence:
      - travel-agent-0-000004#13
      - travel-agent-0-000137#3
  - rule: IF customer so_um_the_desert_package_what, topic antarctica THEN say the_antarctic_cruise_takes_you_to_the_antarctic
    support: 4
    probability: 0.3283
    alternatives:
      sure_the_antarctic_cruise_visits_the_antarctic: 0.3001
      the_antarctic_cruise_goes_to_the_antarctic: 0.2896
    source: compiled
    evidence:
      - travel-agent-0-000004#13
      - travel-agent-0-000019#10
      - travel-agent-0-000050#3
  - rule: IF customer so_um_the_city_break_in_london_what THEN say sure_the_london_trip_visits_central_london
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000000#6
      - travel-agent-0-000035#6
      - travel-agent-0-000078#30
  - rule: IF customer so_um_the_city_break_in_london_what, topic desert THEN say the_sahara_desert_trip_goes_to_the_sahara
    support: 2
    probability: 0.36
    alternatives:
      sure_the_sahara_desert_trip_visits_the_sahara: 0.3368
      the_sahara_desert_trip_takes: 0.3033
    source: compiled
    evidence:
      - travel-agent-0-000000#6
      - travel-agent-0-000035#6
      - travel-agent-0-000078#30
  - rule: IF customer so_um_the_city_break_in_london_what, topic antarctica THEN say the_antarctic_cruise_takes_you_to_the_antarctic
    support: 2
    probability: 0.3295
    alternatives:
      sure_the_antarctic_cruise_visits_the_antarctic: 0.294
      the_antarctic_cruise_goes_to_the_antarctic: 0.2856
    source: compiled
    evidence:
      - travel-agent-0-000000#6
      - travel-agent-0-000035#6
      - travel-agent-0-000078#30
  - rule: IF customer so_um_the_antarctic_cruise_what THEN say the_antarctic_cruise_goes_to_the_antarctic
    support: 3
    probability: 0.5
    alternatives:
      the_antarctic_cruise_takes_you_to_the_antarctic: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000021#7
      - travel-agent-0-000078#1
      - travel-agent-0-000085#1
  - rule: IF customer so_um_the_antarctic_cruise_what, topic london THEN say sure_the_london_trip_visits_central_london
    support: 4
    probability: 0.3207
    alternatives:
      the_london_trip_goes_to_central_london: 0.3201
      the_london_trip_takes_you_to_central_london: 0.296
    source: compiled
    evidence:
      - travel-agent-0-000021#7
      - travel-agent-0-000078#1
      - travel-agent-0-000085#1
  - rule: IF customer so_um_the_antarctic_cruise_what, topic desert THEN say the_sahara_desert_trip_goes_to_the_sahara
    support: 4
    probability: 0.3592
    alternatives:
      sure_the_sahara_desert_trip_visits_the_sahara: 0.3314
      the_sahara_desert_trip_takes: 0.3094
    source: compiled
    evidence:
      - travel-agent-0-000021#7
      - travel-agent-0-000078#1
      - travel-agent-0-000085#1
  - rule: IF customer who_else_goes_on_the_city_break THEN say there_is_museums_a_west_end_show
    support: 2
    probability: 0.099
    source: compiled
    evidence:
      - travel-agent-0-000003#3
      - travel-agent-0-000055#4
      - travel-agent-0-000138#3
  - rule: IF customer um THEN say hi_how_can_i_help
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000022#0
      - travel-agent-0-000051#10
      - travel-agent-0-000055#14
  - rule: IF customer where_does_it_go THEN say it_goes_to_the_sahara_desert_in_morocco
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000009#6
      - travel-agent-0-000096#11
      - travel-agent-0-000108#7
  - rule: IF customer where_does_it_go, topic london THEN say central_london_in_england
    support: 2
    probability: 0.1776
    alternatives:
      that_is_central_london_in_england_which: 0.1724
      that_is_central_london_in_england_2: 0.1715
      it_goes_to_central_london_in_england_2: 0.1688
    source: compiled
    evidence:
      - travel-agent-0-000096#11
  - rule: IF customer where_does_it_go, topic antarctica THEN say the_antarctic_peninsula_sailing_from_ushuaia
    support: 3
    probability: 0.3548
    alternatives:
      you_would_be_in_the_antarctic_peninsula_sailing: 0.3371
      that_is_the_antarctic_peninsula_sailing: 0.3081
    source: compiled
    evidence:
      - travel-agent-0-000009#6
  - rule: IF customer um_how_long_would_this_package THEN say fourteen_nights
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000070#6
      - travel-agent-0-000097#8
      - travel-agent-0-000144#12
  - rule: IF customer um_how_long_would_this_package, topic london THEN say five_nights
    support: 3
    probability: 0.213
    alternatives:
      that_is_five_nights_if_that_helps: 0.1953
      it_lasts_five_nights: 0.1825
      that_is_five_nights: 0.1808
    source: compiled
    evidence:
      - travel-agent-0-000097#8
  - rule: IF customer um_how_long_would_this_package, topic antarctica THEN say ten_days
    support: 2
    probability: 0.1993
    alternatives:
      that_is_ten_days_just_so_you_can: 0.1991
      the_trip_is_ten_days: 0.1958
      that_is_ten_days: 0.1759
    source: compiled
    evidence:
      - travel-agent-0-000151#17
  - rule: IF customer okay_and_how THEN say it_lasts_five_nights
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000056#10
      - travel-agent-0-000121#11
      - travel-agent-0-000179#5
  - rule: IF customer how_much_is_this_one THEN say that_is_three_thousand_dollars_so_it_should
    support: 2
    probability: 0.0486
    source: compiled
    evidence:
      - travel-agent-0-000001#6
      - travel-agent-0-000078#9
      - travel-agent-0-000129#7
  - rule: IF customer how_much_is_this_one, topic antarctica THEN say eight_thousand_dollars_in_total
    support: 2
    probability: 0.157
    alternatives:
      that_is_eight_thousand_dollars: 0.1545
      it_costs_eight_thousand_dollars: 0.1416
      that_is_eight_thousand_dollars_so_it_should: 0.1391
    source: compiled
    evidence:
      - travel-agent-0-000001#6
  - rule: IF customer okay_how_much_is_that_one THEN say that_is_three_thousand_dollars_so_it_should
    support: 3
    probability: 0.0605
    source: compiled
    evidence:
      - travel-agent-0-000004#12
      - travel-agent-0-000037#8
      - travel-agent-0-000133#10
  - rule: IF customer okay_how_much_is_that_one, topic london THEN say the_price_is_twelve_hundred_dollars
    support: 3
    probability: 0.1548
    alternatives:
      that_is_twelve_hundred_dollars_which_is_good: 0.1519
      it_costs_twelve_hundred_dollars: 0.1497
      that_is_twelve_hundred_dollars: 0.1401
    source: compiled
    evidence:
      - travel-agent-0-000148#15
  - rule: IF customer okay_how_much_is_that_one, topic antarctica THEN say eight_thousand_dollars_in_total
    support: 3
    probability: 0.1667
    alternatives:
      that_is_eight_thousand_dollars: 0.1559
      it_costs_eight_thousand_dollars: 0.1492
      that_is_eight_thousand_dollars_so_it_should: 0.1427
    source: compiled
    evidence:
      - travel-agent-0-000037#8
  - rule: IF customer does_the_sahara_desert_include_meals THEN say you_get_flights_the_camel_caravan_tent_camps
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000021#14
      - travel-agent-0-000090#9
      - travel-agent-0-000114#13
  - rule: IF customer does_the_sahara_desert_include_meals, topic london THEN say you_get_flights_a_central_hotel_and_one
    support: 2
    probability: 0.2321
    alternatives:
      it_comes_with_flights_a_central_hotel_2: 0.2178
      flights_a_central_hotel_and_one_theater_ticket: 0.1996
      that_includes_flights_a_central_hotel_and_one: 0.1883
    source: compiled
    evidence:
      - travel-agent-0-000021#14
      - travel-agent-0-000090#9
      - travel-agent-0-000114#13
  - rule: IF customer does_the_sahara_desert_include_meals, topic desert THEN say it_comes_with_flights_the_camel_caravan_tent
    support: 3
    probability: 0.215
    alternatives:
      that_includes_flights_the_camel_caravan_tent_2: 0.2033
      you_get_flights_the_camel_caravan_tent_camps: 0.2017
      that_includes_flights_the_camel_caravan_tent: 0.1924
    source: compiled
    evidence:
      - travel-agent-0-000021#14
      - travel-agent-0-000090#9
      - travel-agent-0-000114#13
  - rule: IF customer does_the_sahara_desert_include_meals, topic antarctica THEN say your_cabin_all_meals_and_the_expedition_gear
    support: 2
    probability: 0.3055
    alternatives:
      your_cabin_all_meals_and_the_expedition_gear_2: 0.2581
      you_get_your_cabin_all_meals: 0.2536
      that_includes_your_cabin_all_meals: 0.1827
    source: compiled
    evidence:
      - travel-agent-0-000021#14
      - travel-agent-0-000090#9
      - travel-agent-0-000114#13
  - rule: IF customer what_is_her_to_no_on_this_one THEN say there_is_museums_a_west_end_show
    support: 3
    probability: 0.0934
    source: compiled
    evidence:
      - travel-agent-0-000043#2
      - travel-agent-0-000069#6
      - travel-agent-0-000084#0
  - rule: IF customer what_is_her_to_no_on_this_one, topic desert THEN say camel_trekking_sandboarding_and_stargazing
    support: 3
    probability: 0.2038
    alternatives:
      you_can_enjoy_camel_trekking_sandboarding_2: 0.2003
      you_can_enjoy_camel_trekking_sandboarding_3: 0.1934
      there_is_camel_trekking_sandboarding: 0.1839
    source: compiled
    evidence:
      - travel-agent-0-000128#7
  - rule: IF customer what_is_her_to_no_on_this_one, topic antarctica THEN say penguin_watching_kayaking_among_icebergs
    support: 2
    probability: 0.2197
    alternatives:
      you_can_enjoy_penguin_watching_kayaking_among: 0.2038
      the_highlights_are_penguin_watching_kayaking: 0.1994
      there_is_penguin_watching_kayaking_among: 0.1806
    source: compiled
    evidence:
      - travel-agent-0-000043#2
      - travel-agent-0-000069#6
      - travel-agent-0-000084#0
  - rule: IF customer so_what_would_i_do_on_the_boat THEN say penguin_watching_kayaking_among_icebergs
    support: 2
    probability: 0.1239
    source: compiled
    evidence:
      - travel-agent-0-000001#5
      - travel-agent-0-000023#13
      - travel-agent-0-000061#3
  - rule: IF customer can_you_tell_me_more_about_the_antarctica THEN say the_antarctic_cruise_takes_you_to_the_antarctic
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000015#12
      - travel-agent-0-000086#7
      - travel-agent-0-000093#8
  - rule: IF customer can_you_tell_me_more_about_the_antarctica, topic london THEN say the_london_trip_goes_to_central_london
    support: 3
    probability: 0.3199
    alternatives:
      sure_the_london_trip_visits_central_london: 0.3194
      the_london_trip_takes_you_to_central_london: 0.2921
    source: compiled
    evidence:
      - travel-agent-0-000015#12
      - travel-agent-0-000086#7
      - travel-agent-0-000093#8
  - rule: IF customer can_you_tell_me_more_about_the_antarctica, topic desert THEN say the_sahara_desert_trip_goes_to_the_sahara
    support: 3
    probability: 0.3574
    alternatives:
      sure_the_sahara_desert_trip_visits_the_sahara: 0.3312
      the_sahara_desert_trip_takes: 0.3113
    source: compiled
    evidence:
      - travel-agent-0-000015#12
      - travel-agent-0-000086#7
      - travel-agent-0-000093#8
  - rule: IF customer what_about_london THEN say the_london_trip_takes_you_to_central_london
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000024#3
      - travel-agent-0-000032#7
      - travel-agent-0-000063#4
  - rule: IF customer what_about_london, topic desert THEN say the_sahara_desert_trip_goes_to_the_sahara
    support: 3
    probability: 0.3557
    alternatives:
      sure_the_sahara_desert_trip_visits_the_sahara: 0.3377
      the_sahara_desert_trip_takes: 0.3066
    source: compiled
    evidence:
      - travel-agent-0-000024#3
      - travel-agent-0-000032#7
      - travel-agent-0-000063#4
  - rule: IF customer what_about_london, topic antarctica THEN say the_antarctic_cruise_takes_you_to_the_antarctic
    support: 4
    probability: 0.3307
    alternatives:
      sure_the_antarctic_cruise_visits_the_antarctic: 0.3015
      the_antarctic_cruise_goes_to_the_antarctic: 0.2882
    source: compiled
    evidence:
      - travel-agent-0-000032#7
  - rule: IF customer let_s_book_the_city_break_in_london THEN say okay_that_s_a_great_choice
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000068#5
      - travel-agent-0-000079#8
      - travel-agent-0-000145#8
  - rule: IF unknown THEN say do_you_have_any_other_questions
    support: 8
    probability: 0.0559
    source: compiled
    evidence:
      - travel-agent-0-000001#9
      - travel-agent-0-000001#14
      - travel-agent-0-000001#20
  - rule: IF unknown, topic closing THEN say wonderful_let_s_get_you_booked
    support: 11
    probability: 0.1804
    alternatives:
      okay_that_s_a_great_choice: 0.1777
      great_choice_i_ll_book: 0.1672
      thanks_for_stopping: 0.1398
    source: compiled
    evidence:
      - travel-agent-0-000030#7
      - travel-agent-0-000055#13
      - travel-agent-0-000061#6
  - rule: IF unknown, topic london THEN say there_is_museums_a_west_end_show
    support: 23
    probability: 0.0557
    source: compiled
    evidence:
      - travel-agent-0-000008#1
      - travel-agent-0-000008#2
      - travel-agent-0-000010#1
  - rule: IF unknown, topic opening THEN say hello_welcome_how_can_i_help
    support: 10
    probability: 0.1196
    alternatives:
      hi_there_how_can_i_help_you_today: 0.1098
      we_have_three_packages_the_sahara_desert_trip: 0.1072
      there_are_three_trips_the_sahara_desert_trip: 0.1068
    source: compiled
    evidence:
      - travel-agent-0-000006#0
      - travel-agent-0-000018#2
      - travel-agent-0-000020#1
  - rule: IF unknown, topic desert THEN say a_group_of_eight_travelers_with_a_desert
    support: 19
    probability: 0.044
    source: compiled
    evidence:
      - travel-agent-0-000001#9
      - travel-agent-0-000001#14
      - travel-agent-0-000001#20
  - rule: IF unknown, topic antarctica THEN say penguin_watching_kayaking_among_icebergs
    support: 20
    probability: 0.0504
    source: compiled
    evidence:
      - travel-agent-0-000004#3
      - travel-agent-0-000005#1
      - travel-agent-0-000011#7
