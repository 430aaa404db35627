cuecard: 1
name: travel-agent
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
      seeding: communities
      resolution: 0.4
      pairs: agent
    keyword_weight: 0.5
    theta5: 0.6
    theta5_customer: 0.9
    min_trigger_count: 5
    topic_words: true
    complete_topics: true
    min_support: 2
    max_examples: 20
    max_alternatives: 3
    min_alternative: 0.1
    evidence: 3
  counts:
    interactions: 192
    turns: 2528
    customer_clusters: 159
    agent_clusters: 122
    customer_clustered: 0.9157
    agent_clustered: 0.8877
    topics: 5
    rules: 236
actions:
  thanks_for_your_help:
    role: customer
    says: thanks for your help
    size: 54
    examples:
      - thanks for your help
      - can exactly meals helps decide
      - twelve much can helps
      - which help helps coming anything pretty information
      - looking help expedition thanks
      - thanks more course help
      - sahara help
      - for
      - thank up your helps then of and an
      - thanks or your help
      - thanks for course help
      - help
      - thanks for your he
      - thanks for your
      - for your helps
  bye:
    role: customer
    says: bye
    size: 45
    examples:
      - bye
      - bye it
  thanks_bye:
    role: customer
    says: thanks bye
    size: 42
    examples:
      - thanks bye
      - thank group bye
      - thank you bye
      - thanks bye a
  oh_nice:
    role: customer
    says: oh nice
    size: 39
    examples:
      - oh nice
      - travel her city his nice also again year cheap
      - two tent england crazy nice cabin available
      - nice these included tent pretty anything book only
      - guides out she our guess nice among
      - budget exactly cost people he does nice
      - then your nice to an exactly
      - or nice
      - nice among
      - oh
      - nice
      - oh nice so
  hey:
    role: customer
    says: hey
    size: 38
    examples:
      - hey
      - than her also thanks us will kayaking include think hey great
      - hotel team hey takes long ten our sure perfect
      - hey well an year sandboarding travel england
      - book will hey they group group choice desert
      - yet thing if how there say hey over
      - even desert nights london length hey there ten
      - hey really up brochure guess compare huh
      - hey choice yet up will total
      - hey adventurer what brochure from and hotel
      - problem included there hey thank travel
      - hey use cheap book landings
      - hey it the sure who five
      - gear in nights hey welcome
      - guides hey here activities yes
  hi:
    role: customer
    says: hi
    size: 34
    examples:
      - hi
      - his
      - exactly antarctic have hi okay nice camps very fine
      - takes brochure hi where just take adventure costs
      - trips gear his use else hi can
      - like there fit hi guide collecting we
      - interested yet should hi total people
      - no would hi do on london
      - show would hi be on that
      - costs his hi over
      - hi the there
  hello:
    role: customer
    says: hello
    size: 32
    examples:
      - hello
      - pretty today later year crazy camps
      - any among be boat offer today
      - nights great year well twelve in
      - nights not show money thanks cruise use thanks day hello
      - problem camel package travelers team hello something
      - because theater long hello total guides time
      - can extreme problem vacations costs coming hello
      - which new have over hello something is
      - year year wonderful great people hello by
      - need her hello offer among crazy
      - wonderful an she again hello total
      - hello oh
  how_long_is_that_trip:
    role: customer
    says: how long is that trip
    size: 32
    examples:
      - how long is that trip
      - okay and hotel among is that you trip
      - hotel long is the sahara desert you trip
      - how long could the trip me
      - how long is he desert package
      - how oh long is that package
      - how long is theater
      - okay and hotel long is that trip
      - how long is the antarctica trip
      - how long i is that trip and
      - how long is london
      - how long is antarctica
      - okay and so how long is that
      - how long is the sahara desert
      - how long is the london trip
      - okay uh and how long is that trip i
      - how long is the desert trip
      - how long is that package
  thank_you_goodbye:
    role: customer
    says: thank you goodbye
    size: 31
    examples:
      - thank you goodbye
      - nights think stopping they goodbye five these
      - cost as nights theater information goodbye
      - let are her look starting goodbye okay
      - thanks goodbye
      - goodbye
      - you goodbye
  what_comes_with_that_one:
    role: customer
    says: what comes with that one
    size: 30
    examples:
      - what comes with that one
      - city need people like coming
      - at eight comes comes west
      - coming oh this
      - coming time comes with here cheap of group
      - at comes that package
      - at comes these one
      - what comes with desert package
      - what comes with this package
      - what comes with london
      - what comes with their one
      - what comes
      - comes with that package
      - what comes with it
      - what comes oh with that one
      - what comes with this one you
      - what comes with that take
      - what comes with that trip
      - what comes with this one
      - what comes with that
  hello_how_are_you:
    role: customer
    says: hello how are you
    size: 28
    examples:
      - hello how are you
      - hello how make you
      - hello are you
      - hello how are
  uh_what_s_available:
    role: customer
    says: uh what's available
    size: 28
    examples:
      - uh what's available
      - me available break long hotel
      - available
      - what's available
  hi_there:
    role: customer
    says: hi there
    size: 27
    examples:
      - hi there
  what_activities_are_there_on_that:
    role: customer
    says: what activities are there on that
    size: 27
    examples:
      - what activities are there on that
      - what antarctic there on it
      - what antarctic are there on thank package
      - activities
      - what activities are there own than package
      - what activities are there an the sahara desert
      - what activities i are there on it
      - what activities are there it
      - what activities are there on london
      - what activities are there on it
      - what activities are there on that one
      - what activities are there on that package
      - what activities are there on that trip
  good_morning:
    role: customer
    says: good morning
    size: 26
    examples:
      - good morning
      - how and tent vacations comes travelers hey after morning think look
      - fit we today good length
      - morning interested of thing this
      - is after vacation he look morning
      - morning just of are
      - good
  okay_i_guess_i_ll_go:
    role: customer
    says: okay i guess i'll go with the sahara desert
    size: 26
    examples:
      - okay i guess i'll go with the sahara desert
      - okay in guess i'll city the boat course antarctic
      - okay i guess i'll go which the boat cruise antarctica
      - okay i guess i'll go oh with them antarctic cruise
      - okay i guess caravan go with the sahara desert
      - okay i guess i'll go with the boat cruise to antarctica
      - okay i guess i'll go with the interested cruise
      - okay i guess i'll go with antarctica
      - okay i guess i'll go with the trip to london
      - okay i guess i'll go with london
      - okay i guess i'll go with the antarctica trip
      - okay i guess i'll go with the london package
      - okay i guess i'll go with the cruise
      - okay i guess i'll go with the desert trip
      - okay i guess i'll go with
      - okay i guess i'll go with the london trips
      - okay i guess i'll go with the sahara
      - okay i guess i'll go with the sahara desert trip
  right:
    role: customer
    says: right
    size: 25
    examples:
      - right
      - three now booked three antarctic about know right many
      - and fine up right guide pretty know value sorry
      - any there morning icebergs can right understand else also
      - morocco and other trips survival takes right help
      - great right tell questions thank later thank
      - not group about uh morning right
      - else yet my right lasts
  uh_huh:
    role: customer
    says: uh huh
    size: 25
    examples:
      - uh huh
      - hotel budget let people huh
      - landings west huh take antarctica
      - so uh
      - hotel huh is than
      - how huh is this one
      - uh
      - uh huh all
  i_see:
    role: customer
    says: i see
    size: 24
    examples:
      - i see
      - own know go a they come small camel adventure
      - i here
      - i there
      - want today time see know go decided from
      - penguin are have see stuff offer
      - sure see days which
      - i
      - see
  okay_and_how_long_is_the:
    role: customer
    says: okay and how long is the trip
    size: 24
    examples:
      - okay and how long is the trip
      - only and how long his looking
      - okay and how looking is the look trip
      - okay and how long is he group
      - okay and how long is this package
      - okay and how long is the london package
      - okay and how long is the sahara desert trip
      - okay and how long is that package
      - okay and how long is the antarctica trip
      - okay and how long is the desert trip
      - okay and how long is that trip
      - okay and how long is the cruise
      - okay and how long is
      - okay and how long is the sahara
      - okay and how long is this
      - okay and how long is that
      - okay and how long is the desert
  who_would_i_be_with_on:
    role: customer
    says: who would i be with on that
    size: 24
    examples:
      - who would i be with on that
      - who could i by on that
      - who would oh i be with the sahara desert
      - where would be with on that one
      - who would i by with on it
      - who would i be it on that oh trip
      - where would i be with on that group
      - who i be with on that one
      - who would i be with on what one
      - who would i be with on antarctica
      - who would i be with on it
      - who would i be with on that package
      - who would i be with on that trip
  what_do_i_get_with_that:
    role: customer
    says: what do i get with that
    size: 24
    examples:
      - what do i get with that
      - thousand length get thames later pretty his
      - get then student what she thousand welcome
      - get includes your am it
      - what do and in get with that
      - what uh do i get with that
      - what do i get with antarctica
      - what do i get with london
      - what do i get with it
      - do i get with that package
      - what do i get
      - what do i get with that one
      - what do i get with that trip
      - what do i get with that package
  and_the_length_of_that_one:
    role: customer
    says: and the length of that one
    size: 24
    examples:
      - and the length of that one
      - these its museums something coming thames hello at length central
      - are group does length on be anything
      - length comes if great
      - will extreme be would lasts length length
      - hello length lasts central fourteen
      - here city come length
      - of
      - and the length of his make
      - and the length that
      - and the length of this package
      - and the length of it
      - and the length of that package
      - and the length of that trip
      - and the length of
      - and the length of that
  i_want_something_really_adventurous:
    role: customer
    says: i want something really adventurous
    size: 23
    examples:
      - i want something really adventurous
      - offer sorry peninsula that helps london
      - into
      - sorry very fourteen they us two say should
      - what can is do on adventure trip
      - sorry the than adventure get
      - nice adventure my
      - say who flights adventure really adventurer tent um included go could
      - where decided sorry
      - and naturalist into takes adventurer
      - really
      - adventurous
      - i and something really adventurous
      - is want something really adventurous
  how_many_nights_is_that_trip:
    role: customer
    says: how many nights is that trip
    size: 23
    examples:
      - how many nights is that trip
      - nights total and three sandboarding
      - how many eight its that
      - how many nights as the london
      - how oh many nights is the desert trip
      - many nights is this one
      - how many nights is the starting trip
      - how many nights is the group
      - how many nights is antarctica
      - how many nights is this package
      - how many nights is the sahara
      - how many nights is the trip
      - how many nights is that one
      - how many nights is that package
      - how many nights is that
  who_else_goes_on_that_one:
    role: customer
    says: who else goes on that one
    size: 23
    examples:
      - who else goes on that one
      - small else include does think his who
      - who else goes what fine
      - show else goes on package
      - who else goes on than trip
      - who else goes on trip
      - who else goes on london
      - who else goes on what
      - who else goes on it
      - who else goes on that make
      - who else goes
      - who else goes on that package
      - who else goes on that trip
      - who else goes on that
  i_ll_come_back_later:
    role: customer
    says: i'll come back later
    size: 23
    examples:
      - i'll come back later
      - enjoy course um among museums guess comes enjoy
      - many back we naturalist enjoy can eight
      - her is the oh desert back again
      - let's back then desert
      - among look us cost guess i by coming bye enjoy
      - i'll come
      - i'll back later
      - i'll come back after
      - come back later
  what_is_included_in_that_one:
    role: customer
    says: what is included in that one
    size: 23
    examples:
      - what is included in that one
      - on by travel all me camps five thames travelers
      - eight included but sure boat
      - him include all they uh
      - antarctica if us into show included but
      - what his included in it uh
      - includes
      - what is included in package
      - than is included in that
      - what is included in it
      - what is included in that trip
      - what is includes in that package
      - at is included in that one
      - what is included in that
  what_trips_do_you_have:
    role: customer
    says: what trips do you have
    size: 23
    examples:
      - what trips do you have
      - what questions so you have
      - what it trips you have
      - what trips so you have
      - what questions do you have
      - do you have
      - what trips do you
  what_kind_of_packages_do_you:
    role: customer
    says: what kind of packages do you offer
    size: 23
    examples:
      - what kind of packages do you offer
      - five it kind then the package
      - boat kind of oh packages do you for
      - what kind of packages i so you offer
      - packages do you offer
      - what a kind of packages do you offer
      - what kind of packages do
      - that kind of packages do you offer
  what_is_there_to_do_on:
    role: customer
    says: what is there to do on that
    size: 23
    examples:
      - what is there to do on that
      - what his there to go on that one
      - what as here to do an that
      - what
      - what its there to do on that one
      - what is there to do on the sahara desert trip
      - what is there to do on antarctica trip
      - is there to do on that trip
      - what is there to do on the london package
      - what is there to do on the desert package
      - what is there to do on that one
      - what is there to do on it
      - what is there to do on the sahara
      - what is there to do on that package
      - what is there to do on that trip
  i_need_some_time_to_decide:
    role: customer
    says: i need some time to decide
    size: 22
    examples:
      - i need some time to decide
      - time oh thing ticket comes
      - west time adventurous from great
      - time
      - west time landings are
      - i need some fine to decide
      - is need some time to because
      - i need some time two decide
      - i need some time
      - in need some time to decide
      - i need some time to
  i_haven_t_decided_anything_yet:
    role: customer
    says: i haven't decided anything yet
    size: 22
    examples:
      - i haven't decided anything yet
      - them yet long visits flights penguin thames
      - make great package more crazy anything
      - anything they at thanks he meals we vacation
      - decided goes them with adventurer
      - yet thames package then cost
      - decided goes anything small included
      - i haven't anything get
      - i haven't um decided anything tent
  where_exactly_is_that:
    role: customer
    says: where exactly is that
    size: 22
    examples:
      - where exactly is that
      - there exactly is the sahara desert trip
      - here exactly is trip
      - where exactly is his package
      - where exactly is the desert package
      - where exactly is london
      - where exactly is it
      - where exactly is the sahara desert
      - where exactly is that one
      - where exactly is that package
      - where exactly is that trip
      - where exactly is the sahara desert trip
  can_you_tell_me_more_about:
    role: customer
    says: can you tell me more about the sahara desert
    size: 22
    examples:
      - can you tell me more about the sahara desert
      - can you help me are about the desert trip
      - can you tell me are about the the london package
      - an you tell me more um about the desert package
      - can you tell me more about the boat cruise to antarctica
      - you tell me more about the london package
      - can you tell me more about the trip to london
      - can you tell me more about the cruise
      - can you tell me more about the london trip
      - can you tell me more about the desert package
      - can you tell me more about the desert trip
      - can you tell me more about the boat cruise
      - can you tell me more about the london
      - can you tell me more about the sahara
  hmm_okay:
    role: customer
    says: hmm okay
    size: 22
    examples:
      - hmm okay
      - and
      - hmm and
      - hmm
  i_m_looking_for_a_crazy:
    role: customer
    says: i'm looking for a crazy vacation
    size: 21
    examples:
      - i'm looking for a crazy vacation
      - first hotel for that out can my tell
      - a costs any lasts let okay
      - out looking survival course great will
      - make an on looking out interested
      - vacation looking an any
      - know me for us choice out look
      - i'm coming for at crazy vacation
      - i'm uh looking for crazy vacation
      - i'm looking for a city vacation
      - i'm morning for a crazy vacation
  will_there_be_other_people_on:
    role: customer
    says: will there be other people on that
    size: 21
    examples:
      - will there be other people on that
      - well there be other could on the desert package
      - will there other people one that
      - will there be offer people on that one
      - will there be other could on that trip
      - will there be other people in that package
      - will there be other people that
      - will there be other people on london
      - will there be other people on it
      - will there be other people on that one
      - will there be other people on that package
      - will there be other people on that trip
  what_is_the_price_of_that:
    role: customer
    says: what is the price of that package
    size: 21
    examples:
      - what is the price of that package
      - what is you then price if that package
      - what is price of it
      - what is they price of that one
      - what is the price of this package
      - what is the price of it
      - what its the price of that package
      - what is the price of that one
      - what is the price of that trip
      - what is the price of that
  let_me_think_it_over:
    role: customer
    says: let me think it over
    size: 21
    examples:
      - let me think it over
      - yes west takes includes over decided
      - its
      - let come think it over
      - length me think it over
  does_that_trip_include_meals:
    role: customer
    says: does that trip include meals
    size: 20
    examples:
      - does that trip include meals
      - does antarctica include meals
      - does it include meals
      - does that include meals
      - does the trip include meals
      - does the cruise include meals
      - comes it include meals
      - does that this included meals
      - does it include meals you
      - does the antarctic cruise include meals
  my_budget_is_pretty_small:
    role: customer
    says: my budget is pretty small
    size: 19
    examples:
      - ten does even landings course adventurous budget trips
      - my budget is pretty small
      - small i yes compare like
      - boat camps an
      - group naturalist their also very even goodbye bye
      - kayaking small camps included
      - my budget pretty small
      - at ticket coming me takes even budget do
      - even
      - budget just compare use kayaking make adventurer stuff
      - small camps where your this total
      - my budget is pretty many
  so_where_is_that_one:
    role: customer
    says: so where is that one
    size: 19
    examples:
      - so where is that trip
      - so where oh is oh that
      - so where is london
      - so where is that one
      - so where is that
      - so where is
      - so where is antarctica
      - so where is this one
      - where is that
      - so where is this package
  okay:
    role: customer
    says: okay
    size: 19
    examples:
      - okay
  what_vacations_do_you_have:
    role: customer
    says: what vacations do you have
    size: 18
    examples:
      - what vacations do you have
      - what vacations do you five
      - what vacations do about have
      - what vacations do you have uh
  what_can_i_do_on_that:
    role: customer
    says: what can i do on that
    size: 18
    examples:
      - what can i do own that
      - what can i do on that
      - what can i do on antarctica
      - that can i do on that trip
      - what can i
      - what can i do on them trip you
      - what can i do on london
      - what can i do on that one
      - what can i do on trip
      - can days takes include he hmm good
      - offer sandboarding can takes includes dollars choice
      - what can i do on it
  so_what_would_i_do_on:
    role: customer
    says: so what would i do on that
    size: 18
    examples:
      - so what would i do on that package
      - so what would i do on that one
      - so what would i do on that
      - what would i do you on that one
      - so what would i go on that package
  i_d_like_to_book_the:
    role: customer
    says: i'd like to book the london package
    size: 18
    examples:
      - i'd like to book the antarctica trip
      - i'd like um to book the desert package
      - i'd give book he cruise
      - i'd like to book the desert package
      - i'd like to book the london package
      - i'd like to book the sahara
      - i'd like to book the london trip
      - i'd like to book london
      - i'd like to book the cruise
      - i'd like to book
      - i'd like to boat them desert it package
      - i'd like to book the desert the package
  i_m_interested_in_the_desert:
    role: customer
    says: i'm interested in the desert trip
    size: 18
    examples:
      - interested in the cruise
      - group interested in the sahara desert
      - i'm interested in the desert package
      - i'm interested in the desert trip
      - i'm interested the london i package
      - i'm you interested in the desert
      - i'm you interested in the sahara desert trip
      - i'm interested in the sahara desert trip
      - i'm interested in the antarctica price
      - i'm interested in the cruise
      - i'm interested the desert trip
      - i'm interested in the long package
      - does interested in the cruise
      - i'm interested in the sahara desert
  uh_where_would_that_trip_take:
    role: customer
    says: uh where would that trip take me
    size: 17
    examples:
      - uh where would this one take me
      - uh where would that trip take me
      - uh where would the antarctica trip take me
      - uh where would that one take me
      - have sailing should ticket the takes
      - uh the where good that fine take me
      - uh where good antarctica oh takes me
      - uh where would the antarctic cruise take me
      - much where would that trip take make
      - uh where would that take me
      - uh where would the boat cruise to antarctica take me
      - uh where would the trip take me
  um_how_long_would_the_trip:
    role: customer
    says: um how long would the trip be
    size: 17
    examples:
      - um how long would the trip to london be
      - um how long would the trip be
      - um how long would the sahara desert trip be
      - um how long would the cruise be
      - um how long would it be
      - um how long would the desert package be
      - um how long would the london trip be
      - um how the long would it be
      - um how long would the city break in london be
  let_s_book_the_sahara:
    role: customer
    says: let's book the sahara
    size: 17
    examples:
      - its book decide enjoy west by
      - let's book the sahara
      - let's book the sahara desert
      - let
      - let's book the antarctica trip
      - let's book the desert trip
      - let's book the cruise
      - let's book look trip
      - let's book the west trip
      - and its ticket stargazing else book landings west
      - let's book the caravan desert
      - let's book the sahara desert trip
      - to book the sahara i desert trip
      - let's book the so antarctic cruise
  i_m_just_collecting_some_information:
    role: customer
    says: i'm just collecting some information
    size: 16
    examples:
      - just
      - nice watching today pretty thanks information
      - i'm just collecting some information
      - i'm just collecting some expedition
      - make his tell information
      - information
      - any it collecting costs
      - at about the information trip
      - by watching get us information make
      - information way her some my
  will_there_be_other_people_on_2:
    role: customer
    says: will there be other people on the trip
    size: 15
    examples:
      - will there be other people on the boat cruise to antarctica
      - will there be other people on the sahara desert
      - will there be other people on the london trip
      - desert trip by people then
      - will there be other people on the sahara desert trip
      - other people on the desert trip
      - will there be other people on the trip
      - will there be other people on the london package
      - will there be other people on the trip to london
      - be other people on the sahara desert trip
      - who in them to people
  so_uh_what_does_that_trip:
    role: customer
    says: so uh what does that trip cost
    size: 15
    examples:
      - so uh what does this package cost
      - so uh what does it cost
      - so uh what does that trips cost
      - so uh what does that package cost
      - so uh what does that cost
      - so uh what does that trip cost
      - so uh what does london cost
      - so uh what does this one cost
      - so uh what does and the it trip cost
  what_can_i_do_on_the:
    role: customer
    says: what can i do on the trip
    size: 15
    examples:
      - what can i do on the trip
      - what can i do on the sahara
      - what can i do on the cruise
      - can i do on the antarctic cruise
      - what can i do on the london trip
      - what can i do on the antarctica trip
      - what can i do on the sahara desert
      - what can i do on the desert package
      - what can i do on the antarctic cruise
      - what can i do on the the antarctica trip
  tell_me_about_the_antarctic_cruise:
    role: customer
    says: tell me about the antarctic cruise
    size: 15
    examples:
      - eight like to book the antarctic cruise
      - i'm interested in the antarctic cruise
      - i'm antarctic in the antarctic trip uh
      - i'm antarctic in a the desert trip
      - how long is the antarctic cruise
      - length of the antarctic cruise
      - what about the antarctic cruise
  and_the_length_of_the_trip:
    role: customer
    says: and the length of the trip
    size: 15
    examples:
      - and the length of the desert trip
      - and the length of the trip
      - and the length of the sahara desert
      - and the length of the sahara desert trip
      - and then length of the desert this
      - and the length of the antarctica trip
      - and the length of the trip to london
  i_ll_think_about_it:
    role: customer
    says: i'll think about it
    size: 15
    examples:
      - i'll think about it
      - i'll think about
      - think about it
      - our stopping ten museums them
      - decided antarctica museums she eh think
      - i'll think about fit
      - i'll thank about it
  i_m_a_student_so_i:
    role: customer
    says: i'm a student so i don't have much money
    size: 14
    examples:
      - i'm a student so i don't have much money
      - i'm at student so i have much money
      - take money expedition then money
      - money something
      - money packages looking hotel again out
      - bye something money so problem
      - central a student so the i have much money
  where_is_that_again:
    role: customer
    says: where is that again
    size: 14
    examples:
      - where is this package again
      - where is that again
      - again think
      - where is that trip again
      - where is this package vacation
      - where is it again
      - where is that one again
      - where is that package again
  how_much_is_that:
    role: customer
    says: how much is that
    size: 14
    examples:
      - how much i the trip
      - okay how much is that trip
      - how much is that
      - how much is that trip
      - okay how much is that
      - okay how much i theater package
      - how much is he break in london
  what_is_included_in_the_london:
    role: customer
    says: what is included in the london trip
    size: 14
    examples:
      - what is included in the sahara desert trip
      - what is included in the london trip
      - at is included in the london trip and
      - what is included in the
      - what is included in the antarctica trip
      - what is included in the trip
      - what is included in
      - what is included in the london package
      - what is included in the trip to london
  so_um_the_sahara_desert_what:
    role: customer
    says: so um the sahara desert what is that like
    size: 14
    examples:
      - so um the sahara what is that like
      - so um the sahara desert what is that like
      - so um the desert trip what
      - so um the sahara desert trip what is that like
      - do um the uh sahara desert group what as that like
      - so um the desert trip what is that like
      - so um them sahara icebergs what is that
      - so um the sahara desert trip what
  what_about_the_boat_cruise_to:
    role: customer
    says: what about the boat cruise to antarctica
    size: 14
    examples:
      - what about the boat cruise two information
      - how much does the boat cruise to antarctica cost
      - tell me about the boat cruise to antarctica
      - i'm interested in the boat cruise to antarctica
      - interested in the boat cruise to antarctic
      - what about the boat cruise to antarctica
      - interested in the boat cruise to antarctica
      - where does the boat cruise to antarctica go
      - so uh what does the boat cruise to antarctica cost
  i_love_adventure_and_extreme_stuff:
    role: customer
    says: i love adventure and extreme stuff
    size: 13
    examples:
      - included choice love sailing
      - i love adventure and extreme stuff
      - love antarctica
      - i love adventure and extreme
      - does for activities thank me on love
      - even love would about her where adventurer extreme
      - i love adventure and these stuff
  uh_where_would_this_package_take:
    role: customer
    says: uh where would this package take me
    size: 13
    examples:
      - uh where would this package take me
      - takes does
      - eh where would it this package take me
      - uh here then london package take the be
      - uh where would the london package take me
      - uh where would then boat so price to antarctic take me
  is_it_a_group_trip:
    role: customer
    says: is it a group trip
    size: 13
    examples:
      - is london a group trip
      - is it a group trip
      - a group trip
      - is that a group trip
      - is it at group trip
      - is than at group trip
      - group take
      - is antarctica group trip
      - they look to comes could group take ten here
  okay_how_much_is_the_trip:
    role: customer
    says: okay how much is the trip
    size: 13
    examples:
      - okay how much is the group
      - okay how much is the trip
      - okay how much is the london package
      - how much is the trip
      - how much is the trip to london
      - okay how much is london
      - okay how much is the antarctica trip
      - how much is the
      - okay how much is the cruise
  who_else_goes_on_the_trip:
    role: customer
    says: who else goes on the trip
    size: 13
    examples:
      - who else goes on the trip to london
      - who else goes on the antarctica trip
      - who else goes on the trip
      - who else goes on the sahara desert
      - who else goes on the london package
      - who else goes on the desert package
  so_uh_what_does_the_trip:
    role: customer
    says: so uh what does the trip cost
    size: 13
    examples:
      - so uh what does the sahara desert cost
      - so uh what does the trip cost
      - so uh what does the look make cost
      - so uh what does the antarctica trip cost
      - so uh what does the sahara cost
      - so uh what does the london trip cost
      - so uh what does the sahara desert
      - so uh what does the desert trip cost
  what_activities_are_there_on_the:
    role: customer
    says: what activities are there on the desert trip
    size: 13
    examples:
      - what activities are there on the trip to london
      - what activities are there on the desert trip
      - what uh activities are there on the sahara desert trip
      - what activities are there on the london package
      - what activities are there on the trip
      - what activities are on the london trip
      - what activities are there on the london trip
      - what activities are it there on the antarctic cruise
  what_is_the_price_of_the:
    role: customer
    says: what is the price of the trip
    size: 13
    examples:
      - what is the price if the trip
      - what is the price of the desert trip
      - what is the price of the antarctic cruise
      - what is the price of the trip
      - what is the um price the desert trip
      - what is the price of the boat cruise to antarctica
      - what is the price of the cruise
      - what is the price of the sahara desert trip
      - what is the price of the desert package
      - what is the price of the sahara
      - what is the price of the sahara desert
  tell_me_about_the_sahara_desert:
    role: customer
    says: tell me about the sahara desert trip
    size: 13
    examples:
      - and the of they sahara
      - tell me about the sahara desert trip
      - tell me about the sahara
      - so these i the sahara desert
      - does sahara desert trip decide
      - tell me about the sahara desert
      - how long its the sahara desert trip
  where_does_that_one_go:
    role: customer
    says: where does that one go
    size: 12
    examples:
      - where does that go
      - where does that package go
      - where does that trip go
      - where does that one go
  where_does_the_trip_go:
    role: customer
    says: where does the trip go
    size: 12
    examples:
      - where does the desert package go
      - where does the trip go
      - where does the london package go
      - there goes the oh trip go
      - where does the london trip go
      - where does the sahara desert go
      - where does the trip go uh
      - where does the cruise go
  where_exactly_is_this_one:
    role: customer
    says: where exactly is this one
    size: 12
    examples:
      - where exactly is this package
      - where exactly is this one
      - where antarctic is this package
      - where antarctic is he sahara
  is_that_package_a_group_trip:
    role: customer
    says: is that package a group trip
    size: 12
    examples:
      - is that package a group trip
      - is this package a group trip
      - is the desert package a group trip
  okay_how_much_is_it:
    role: customer
    says: okay how much is it
    size: 12
    examples:
      - how much is it
      - something now very
      - now much is um this one
      - okay now much is the break if london
      - okay now much is its
  who_would_i_be_with_on_2:
    role: customer
    says: who would i be with on the trip
    size: 12
    examples:
      - who would i be with on the trip
      - who would i be with on the desert package
      - who would i be with on the cruise
      - would i be with on the trip to london
      - who would be with the on the london back
      - who would i be with on the trip to london
  will_there_be_other_people_on_3:
    role: customer
    says: will there be other people on this one
    size: 12
    examples:
      - will there be other people on this one
      - will there be other people on this package
      - will there be other on this
      - will her be the people in that one
      - all there be a other people on this one
      - with there be other people on this one
  tell_me_about_the_london_trip:
    role: customer
    says: tell me about the london trip
    size: 12
    examples:
      - tell me the london group
      - tell me about the london trip
      - tell me about the cruise
      - tell me about the london package
      - you tell me the course about the at cruise to antarctica
  can_you_tell_me_more_about_2:
    role: customer
    says: can you tell me more about london
    size: 12
    examples:
      - can you tell make about price
      - can you tell me more about london
      - than you oh tell make more about london
      - can you tell me more but london
      - can could tell me more but antarctica
      - can you tell me more about antarctica
      - can you you help me more about london
  let_s_book_the_trip_to:
    role: customer
    says: let's book the trip to london
    size: 12
    examples:
      - book the london this
      - let's book the trip to london
      - let's booked the trip two london
      - let's book the london package
      - let's book the london trip
      - let's book london
  what_about_the_city_break_in:
    role: customer
    says: what about the city break in london
    size: 12
    examples:
      - i'm interested in the city break in london
      - what about the city break in
      - let's boat the city break in london
      - tell me about the city break in london
      - what is included in the city break in london
      - okay um i guess they fit break in london
      - what about the city break in london
      - like to boat the break in london
  i_am_looking_for_something_cheap:
    role: customer
    says: i am looking for something cheap i'm a student
    size: 11
    examples:
      - i am looking more something cheap i'm you a
      - i am looking for something cheap i'm a student
      - i am looking for something cheap i'm a
      - am looking for something cheap i'm a student
  where_is_the_trip_again:
    role: customer
    says: where is the trip again
    size: 11
    examples:
      - so where is the desert trip
      - so where is the sahara
      - so where is the london trip
      - where is the sahara desert again
      - where is the trip again
      - where is the sahara again
      - where is the cruise again
      - where is the london trip again
      - where is the desert trip again
      - where is the desert package again
  how_much_does_that_cost:
    role: customer
    says: how much does that cost
    size: 11
    examples:
      - how much does it cost
      - how much does that trip cost
      - know much does that one cost
      - how much does that one cost
      - much does that one cost
      - how much does that cost
      - how much does that come
      - how much does that package cost
  so_what_would_i_do_on_2:
    role: customer
    says: so what would i do on it
    size: 11
    examples:
      - so what would i do on antarctica
      - so what would i do on it
  tell_me_about_london:
    role: customer
    says: tell me about london
    size: 11
    examples:
      - tell me about antarctica
      - tell me about london
      - tell
      - tell me about looking
  i_think_i_ll_take_the:
    role: customer
    says: i think i'll take the desert trip
    size: 11
    examples:
      - i think i'll take the trip to london
      - i think i'll take the desert package
      - i think i'll take the cruise
      - i think i'll take the city break in london
      - i think i'll take the sahara desert
      - i think i'll take the desert trip
      - i think i'll take antarctica
      - i think the i'll take the looking trip
      - i think i'll take the sahara
      - i think i'll take
  where_does_this_package_go:
    role: customer
    says: where does this package go
    size: 10
    examples:
      - does this
      - where does this one go
      - where does this package go
      - where comes this package go
      - these does this package go
  um_how_long_would_that_one:
    role: customer
    says: um how long would that one be
    size: 10
    examples:
      - us how long would that be
      - um how long would that trip be
      - um how long would that one be
      - um how long would that be
      - how long would that package be
      - um how long would that take
      - um long would that one be
      - um how long only that one be
  who_would_i_be_with_on_3:
    role: customer
    says: who would i be with on this one
    size: 10
    examples:
      - who would i be with on this one
      - who would i be with on this package
      - who would i bye with on this one
      - who would i be city on his one
      - who would is be with on this one
  what_comes_with_the_trip:
    role: customer
    says: what comes with the trip
    size: 10
    examples:
      - than comes with the trip
      - what comes with the sahara
      - what comes with the it
      - what comes with the trip
      - what comes with the sahara desert trip
      - what comes with the cruise
      - what comes with the desert trip
  does_that_package_include_meals:
    role: customer
    says: does that package include meals
    size: 10
    examples:
      - does that package decide meals
      - does the london package include meals
      - does that package include meals
      - does this package include meals
  what_do_i_get_with_this:
    role: customer
    says: what do i get with this one
    size: 10
    examples:
      - what do i get fit this package
      - what do i get with this one
      - what do i get with this package
      - what do i with this one
      - what do i get with thank one
  what_about_the_sahara_desert:
    role: customer
    says: what about the sahara desert
    size: 10
    examples:
      - what about the sahara desert
      - what about the sahara
      - what about the sahara oh
      - at about them sahara desert
      - what about the sahara desert trip
      - what about them desert package
  i_m_interested_in_london:
    role: customer
    says: i'm interested in london
    size: 10
    examples:
      - i'm interested in london
      - interested in london
      - i'm interested in
      - interested in antarctica
      - i'm interested in antarctica
  i_m_not_sure_what_i:
    role: customer
    says: i'm not sure what i want
    size: 9
    examples:
      - not central in
      - to not there
      - i'm not sure what i want
      - will stargazing not
      - about guess let not this
      - i'm not sure what
  is_that_one_a_group_trip:
    role: customer
    says: is that one a group trip
    size: 9
    examples:
      - is this one a group trip
      - is that one a group trip
      - is one a group trip
  how_long_is_that_one:
    role: customer
    says: how long is that one
    size: 9
    examples:
      - how long is that one
      - okay and how long is that one
      - and how long is that one
  how_much_is_the_desert_package:
    role: customer
    says: how much is the desert package
    size: 9
    examples:
      - how much is the desert trip
      - okay how much is the desert package
      - how much is the desert you trip
      - okay how much is the sahara desert trip
      - okay how much is the sahara desert
      - how much is the desert package
      - how much is the sahara desert
  what_is_included_in_this_package:
    role: customer
    says: what is included in this package
    size: 9
    examples:
      - what is included in this package
      - what is included in this one
  what_do_i_get_with_the:
    role: customer
    says: what do i get with the trip
    size: 9
    examples:
      - do i get the sahara desert price
      - what do i get with the city break in london
      - what do i get with the cruise
      - what do i get with the london trip
      - what do i get with the trip
      - what do i get with the sahara desert trip
      - do i get with the trip
      - what do i get with the london package
  what_activities_are_there_on_this:
    role: customer
    says: what activities are there on this one
    size: 9
    examples:
      - what activities are there one that
      - what activities are there on this one
      - than activities are there one that a
      - what activities are there on this package
      - what activities are there on what one
  so_what_would_i_do_on_3:
    role: customer
    says: so what would i do on that trip
    size: 9
    examples:
      - so what would i do on that trip
      - so what would i do on activities trip
      - so uh what would i do on theater trip
      - so what would in do on he desert trip
      - what would i do on that trip
      - so what would i one that trip
  so_um_the_boat_cruise_to:
    role: customer
    says: so um the boat cruise to antarctica what is that like
    size: 9
    examples:
      - so um the boat cruise to antarctica what is that like
      - so um antarctica what is that like
      - so uh he boat cruise to antarctica what is what
      - so um the boat cruise to antarctica what is so than like
      - so uh antarctica what is that like
      - so um antarctica that is that like
      - so um the boat course two antarctica what is that like
  what_about_the_desert:
    role: customer
    says: what about the desert
    size: 9
    examples:
      - what about the cruise
      - what about the desert package
      - what about the desert
      - what about the desert trip
      - what about the city
      - what about the
  how_much_does_this_package_cost:
    role: customer
    says: how much does this package cost
    size: 8
    examples:
      - how much does this package cost
      - how much does his package cost
      - so uh i than days that package cost
      - know much does this package cost
      - so oh than does this package cost
      - how much does this one cost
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
  what_can_i_do_on_that_2:
    role: customer
    says: what can i do on that package
    size: 8
    examples:
      - what can i do oh on that package
      - can i do on that package
      - what can i do on that package
      - what can do on the sahara desert
      - what can do on that package
  what_can_i_do_on_this:
    role: customer
    says: what can i do on this one
    size: 8
    examples:
      - what can i do on this package uh
      - what can i do on this one
      - what can i do on this package
  so_what_would_i_do_on_4:
    role: customer
    says: so what would i do on this package
    size: 8
    examples:
      - so what would i do on this one
      - so what would i do on this package
  what_about_the_trip_to_london:
    role: customer
    says: what about the trip to london
    size: 8
    examples:
      - what do i with the trip to london
      - you tell me more so about the trip to london
      - tell me about the trip to london
      - on the trip to london
      - what about the trip to london
      - tell come about a the trip to london
  i_m_interested_in_the_london:
    role: customer
    says: i'm interested in the london package
    size: 8
    examples:
      - i'm interested in the london trip
      - i'm interested in the london package
      - i'm interested in the trip to london
      - interested in the london package
      - i'm interested in the london price
  uh_where_would_that_package_take:
    role: customer
    says: uh where would that package take me
    size: 7
    examples:
      - uh where would that money take
      - uh where would that package take me
      - where would that packages take come
      - uh where would that price take me
  so_where_is_it:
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
      - how much does the london package cost
      - how much does the cruise cost
      - how much does the trip cost
      - how much does the sahara desert trip cost
      - much does the trip cost
      - how much does the are desert cost
  what_the_desert_package:
    role: customer
    says: what the desert package
    size: 7
    examples:
      - on that package
      - package
      - what here there on that package
      - what the desert package
      - what activities make there on the desert package
      - here do that package go
      - help me boat the desert package
  so_um_the_london_trip_what:
    role: customer
    says: so um the london trip what is that like
    size: 7
    examples:
      - so um the trip to and what is that like
      - so um the trip to london what is that like
      - so um he london trips at is that like
      - so um the london trip what is that like
      - so um then london trip what is that
      - london
  tell_me_about_the_desert_trip:
    role: customer
    says: tell me about the desert trip
    size: 7
    examples:
      - tell me about the desert trip
      - tell me about the desert package
  what_about_the_london_package:
    role: customer
    says: what about the london package
    size: 7
    examples:
      - what about the london package
      - tell me a about the london package
      - tell about the london package
      - what about the london trip
      - the london package
  what_about_the_antarctica_trip:
    role: customer
    says: what about the antarctica trip
    size: 7
    examples:
      - what with the antarctica trip
      - about the antarctica trip
      - what about the antarctica trip
      - what an i do in the antarctica trip
  how_much_is_the_city_break:
    role: customer
    says: how much is the city break in london
    size: 7
    examples:
      - how nights is the city break in london
      - where exactly is the city break in london
      - how long is the city break in london
      - how much is the city break in london
      - how much does the city break in london cost
      - where is the city break in london again
      - how many nights is the city break in london
  gear_sahara_trip_includes_later:
    role: customer
    says: gear sahara trip includes later
    size: 6
    examples:
      - available stuff to gear again
      - other cheap gear
      - gear sahara trip includes later
      - gear tent ushuaia goes does
      - gear exactly
      - yes look this like gear
  is_the_trip_a_group_trip:
    role: customer
    says: is the trip a group trip
    size: 6
    examples:
      - is the sahara desert trip a group trip
      - is the trip a group trip
      - is that trip a group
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
      - so um the london package what is that like
      - so um the desert package what is that like
  so_um_the_city_break_in:
    role: customer
    says: so um the city break in london what is that like
    size: 6
    examples:
      - break in london what is that like
      - so um the city break in london what is that like
      - so um london what is that like
  so_um_the_antarctic_cruise_what:
    role: customer
    says: so um the antarctic cruise what is that like
    size: 6
    examples:
      - so um the antarctic cruise what is that like
      - so um the antarctic cruise what is
      - so um the cruise what i that like
      - so um them cruise what is like
  um:
    role: customer
    says: um
    size: 6
    examples:
      - um
      - okay um
      - cruise um no
      - um theater not give anything just no extreme kayaking
      - what no i um get with it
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
      - how long would this one be
      - um how long would this one
      - um how long would this package be
  okay_and_how_is_that:
    role: customer
    says: okay and how is that
    size: 5
    examples:
      - okay and how is that
      - how is that
      - how is that one
      - okay and how is the sahara desert
      - okay and how i that trip
  does_the_sahara_desert_include_meals:
    role: customer
    says: does the sahara desert include meals
    size: 5
    examples:
      - does the sahara desert include meals
      - does the sahara include meals
      - does the sahara desert trip include meals
  can_you_tell_me_more_about_3:
    role: customer
    says: can you tell me more about the antarctica trip
    size: 5
    examples:
      - can you tell me more about the antarctica oh price
      - can you tell me more about the antarctica trip
  what_about_london:
    role: customer
    says: what about london
    size: 5
    examples:
      - what about london
      - what about antarctica
  let_s_book_the_city_break:
    role: customer
    says: let's book the city break in london
    size: 5
    examples:
      - let's book the city break in london
      - i'd like to book the city break in london
      - let's book the city break i long
  thanks_for_stopping_by:
    role: agent
    says: thanks for stopping by
    size: 65
    examples:
      - thanks for stopping by
      - crazy out included but use where with sure thanks antarctic many me
      - thanks goes peninsula for value that at central oh penguin pretty watching total camel compare many um
      - break right thanks she way come sandboarding booked yes sure survival travel thanks city peninsula
      - thanks if thames back compare end
      - three thank dollars total
      - thanks your see one else which booked total stopping sure survival student cruise
      - choice stopping would meals wonderful it icebergs thanks me
      - thank is eight dollars
      - have total thank budget
      - thanks for looking by
      - thanks for starting by
      - thanks for by
      - thanks for i stopping by
      - thanks for
      - for stopping by
  thank_you_for_coming_have_a:
    role: agent
    says: thank you for coming have a great day
    size: 55
    examples:
      - thank you for coming have a great day
      - sailing out include ushuaia how yes fit perfect have stuff among thank hello um give
      - back in dollars watching team compare later over sorry thank many one more guide great
      - about all good just his peninsula who perfect compare days travel book among thanks budget
      - on highlights thanks travelers days stuff included now is meals thank length yes thanks am
      - thank your for coming have break day
      - you um for have a great day
      - think for coming have um a great day
      - think you for coming have an great day
      - thank group for coming and have a great day
      - thank you for coming have a break day
      - thank you for coming have a get day
      - thank you for coming have am great day
      - thank you for have a great day
      - thank you for coming have
      - thank for coming have a great day
      - you for coming have a great day
      - thank you for coming have a great
      - thank you for coming have a
  bye_have_a_nice_day:
    role: agent
    says: bye have a nice day
    size: 54
    examples:
      - bye have a nice day
      - looking now naturalist but desert bye then two its caravan choice
      - be have an price day
      - out nice meals where
      - but it that thank course bye morning morocco two
      - into england nice day should bye really out comes love perfect great sure tell where ten
      - thames bye then look
      - goodbye have a a and nice day
      - bye a nice say
      - by have nice day
      - bye have price day
      - be have a nice um day
      - bye have at nice day
      - bye give a nice day
      - bye have
      - bye he a nice day
      - bye have a day
      - have a nice day
  do_you_have_any_other_questions:
    role: agent
    says: do you have any other questions
    size: 53
    examples:
      - do you have any other questions
      - even be like flights desert team into how decide oh even enjoy decided into that
      - sure trip value five cheap many kind could goodbye say two value sure icebergs crazy visits
      - hello comes hotel many i he
      - from think any guides decided
      - helps include uh other well well now kind many
      - many questions into stopping survival group
      - brochure any group only later questions one cost tent comes am
      - decided zodiac into extreme five any
      - other good him starting have
      - no you he an other questions
      - do you have an other guess
      - do um you have any offer questions
      - do you have and other questions
      - you have any other vacation
      - does about have any other questions
      - do you have any
      - any other questions
      - do you have any other
      - have any other questions
  good_morning_what_can_i_do:
    role: agent
    says: good morning what can i do for you
    size: 49
    examples:
      - good morning what can i do for you
      - what takes go tent about comes when
      - ushuaia nice morning coming morning yes
      - what is tent days just oh so you can come
      - think for morning
      - good coming what can if do you
      - good morning at can i do or you
      - goodbye morning what cabin i do for you
      - good morning than can i do for group
      - go morning a what can i do for you
      - good looking what can i do for you
      - good coming what can i do for you
      - what can i do for you
      - good morning what can i do for
  you_travel_on_your_own_with:
    role: agent
    says: you travel on your own with a city guide on the first day
    size: 45
    examples:
      - you travel on your own with a city guide on the first day
      - tell is days how starting here expedition even visits cruise travel adventure today us dollars
      - about travel on your with a city guide on they flights day
      - you oh travel on your with a city guide on the first say most so you can compare
      - will me with so you travel on course own with a city guide on the flights day
      - it it is you travel on your own with a fit guides one the first day
      - it is you travel on your i own a with guide on the first day
      - you travel on you own with a city guide on oh the day
      - you travel on your own city a city guide the first
      - you have on your own with a city guide one the first day
      - you you travel on your own with a city guide on he day
      - you on your own with a city guide on the first day oh
      - you travel on your own with a city guide on the first day just so you can compare
      - your own with a city guide on the first day
      - it is you travel on your own with a city guide on the first day
  is_there_anything_else_you_would:
    role: agent
    says: is there anything else you would like to know
    size: 44
    examples:
      - is there anything else you would like to know
      - is there anything use you like to know so
      - as there anything else could only like to know
      - is there think else you would like do know
      - these anything else you would fine to know
      - is a there anything else you would give know
      - is there anything also could would like to know
      - is there anything else about would to know
      - is here anything else you would to know
      - is there anything so else you like to know
      - is there anything else you only to know
      - his there anything else you would five to know
      - is there anything use you would like to know
      - is these anything else you would like to know
      - is there anything else you would
      - is there anything else you would like know
      - is there anything else you would like to
      - there anything else you would like to know
  anything_else:
    role: agent
    says: anything else
    size: 43
    examples:
      - anything else
      - packages his expedition
      - ticket else england enjoy information antarctica look later could us we make own survival end
      - offer an a west morning wonderful really later desert anything fit highlights a interested later
      - thousand else enjoy a activities huh icebergs goes good museums oh highlights hmm he hi
      - five some after expedition else them offer am even cruise
      - do antarctica about theater also else looking see flights trekking vacations england welcome
      - thank also but problem expedition else expedition london meals sure take group
      - guess decided else trip of
      - fit oh sailing else enjoy
      - my starting say else
      - central anything guides ticket hmm adventurous help anything really he its
      - anything later morocco be
      - anything use
      - anything um else
      - anything
  hello_welcome_how_can_i_help:
    role: agent
    says: hello welcome how can i help
    size: 41
    examples:
      - hello welcome how can i help
      - tell welcome hotel can i um help
      - well welcome how the can in help
      - hello how can if help
      - welcome how an i help
      - hello welcome how cabin i help um
      - hello how can in help
      - hello how can i help
      - hello welcome how can help
      - hello welcome how can in help
      - hello welcome how can i
  a_group_of_eight_travelers_with:
    role: agent
    says: a group of eight travelers with a desert survival guide
    size: 41
    examples:
      - a group of eight travelers with a desert survival guide
      - you will by am go of eight travelers with a desert caravan guide
      - it is a group of eight takes with a desert caravan guide
      - you well with a group of flights passengers with a desert survival guide it
      - it is a about of eight travelers with as desert survival guide
      - it as a of eight travelers fit a desert survival guide
      - am group of eight travelers with a west survival guide
      - you will he with a group on eight travelers with a desert survival guide
      - it is a group of eight travelers as desert survival guide
      - at group of so eight travelers with a desert survival guide
      - it is a group of eight travelers with am desert survival guide
      - at is a group of eight travelers a desert survival guide
      - group of and eight travelers with a desert survival guide
      - a from of eight travelers with a desert survival guide
      - it is a group of eight travelers with a desert survival guide if that helps you decide
      - a group on eight travelers with a desert survival guide
      - fit is a group of eight travelers with a desert survival guide
      - it is a group of eight travelers with a desert survival guide
      - a group of eight travelers with a desert survival guide if that helps you decide
  there_are_three_trips_the_sahara:
    role: agent
    says: there are three trips the sahara desert trip, the london trip and the antarctic cruise
    size: 40
    examples:
      - there are three trips the sahara desert trip, the london trip and the antarctic cruise
      - oh trip
      - right now after them are desert trip, the looking trip and the interested cruise
      - we have three packages the ushuaia desert trip, the look trip and then antarctica cruise
      - there are the three it trips the sahara desert trip, london trip end they activities cruise so
      - eight no he offer the are desert trip, the it london trip and the antarctic cruise
      - there are the helps caravan desert trip, the it london um trip and the antarctic cruise
      - are three trips he ushuaia desert trip, the long trip and the antarctic course
      - there are three uh trips the again desert trip, then london and the antarctic cruise
      - there make the sahara desert and trip, the london trip and the antarctic course
      - there are three trips sahara desert trip, the look trip and activities cruise
      - there three this the sahara desert trip, the london it trip and the antarctic cruise
      - there are three trips the sahara adventure the london trip and the so antarctic
      - there three camps sahara desert trip, the london trip and the antarctic cruise
      - trip, the london trip and the antarctic cruise
      - are them trips the sahara desert trip, the london trip and the antarctic cruise
      - there are three trips the sahara desert the london trip and the it antarctic cruise
      - there are three trips he sahara desert trip, the london trip and the antarctic cruise
      - there are three the sahara desert trip, the london trip and the antarctic cruise
      - there are three trips sahara desert trip, the london trip and the antarctic cruise
  hi_how_can_i_help:
    role: agent
    says: hi how can i help
    size: 39
    examples:
      - hi how can i help
      - how of
      - hi there uh how can is help about total
      - him how can help
      - hi how the cabin i help
      - his how can is help
      - hi how i help
      - can i help
      - his how can i help
      - hi how can i help could today
      - how can i help
  there_is_museums_a_west_end:
    role: agent
    says: there is museums a west end show and a cruise on the thames
    size: 38
    examples:
      - there is museums a west end show and a cruise on the thames
      - end come fourteen now days zodiac theater this as five
      - camel cost many okay days museums anything
      - this huh thames not book
      - thames day goodbye these she
      - how days west stopping its now trekking but sorry boat go museums do zodiac
      - show our really make survival book thames
      - here museums
      - there is guess a west end show and as cruise on then thames
      - museums a west end show and at cruise in the thames
      - museums a west show and a cruise on the theater
      - museums a west end show any am cruise on the thames
      - there is museums a west end show and a course on the thames
      - there is museums a west end show kind a cruise on the thames
      - museums a west end show and a cruise on the thames
      - there is museums a west end show and a cruise on the
  okay_that_s_a_great_choice:
    role: agent
    says: okay that's a great choice
    size: 36
    examples:
      - okay that's a great choice
      - okay that's at great choice
      - okay that's great choice
      - okay that's a great
      - that's a great choice
  wonderful_let_s_get_you_booked:
    role: agent
    says: wonderful let's get you booked
    size: 34
    examples:
      - wonderful let's get you booked
      - hundred let's great you
      - wonderful let's budget you good
      - wonderful uh let's yet you booked
      - wonderful sandboarding get you booked
      - wonderful let's you booked
      - wonderful let's get could booked
      - wonderful let's great you booked
      - wonderful let's get about booked
      - wonderful let's
      - wonderful let's get you looking
      - wonderful let's get you
  we_have_three_packages_the_sahara:
    role: agent
    says: we have three packages the sahara desert trip, the london trip and the antarctic cruise
    size: 33
    examples:
      - we have three packages the sahara desert trip, the london trip and the antarctic cruise
      - we have you then packages he sahara icebergs look london trip and the antarctic cruise
      - we have three marrakesh the sahara desert it the london trip and the cruise
      - we have three passengers the sahara desert trip, they london trip and it the antarctic cruise
      - we he three packages the sahara desert the trip and the a antarctic cruise
      - we have three packages the sahara desert trip, he london trip and the activities cruise
      - we have three packages the sahara desert trip, london trip and them antarctic cruise
      - he have three packages the sahara desert trip, the trip and the antarctic cruise
      - three packages the sahara desert the london trip and the antarctic cruise
      - have three packages the sahara desert trip, he london trip and the antarctic
      - we have three packages the sahara desert trip, the london trip and
      - three packages the sahara desert trip, the london trip and the antarctic cruise
  i_understand:
    role: agent
    says: i understand
    size: 33
    examples:
      - i understand
      - bye money survival his understand twelve many packages choice should not look included of brochure twelve perfect that am compare
      - among days goes stopping think comes trekking understand these day sure theater one he information
      - length coming group packages go lasts brochure kayaking help break west it i thanks then understand offer of where lasts
      - because caravan with understand see uh of have money first on
      - travel take understand say total dollars flights decided as how
      - starting yes can own and hey tell understand
      - sahara student their only would are you with like understand
      - understand its fit we about more
      - understand include let come fit
      - i show understand penguin total from
      - understand let does landings
      - that is eight understand dollars
      - i it understand
  the_antarctic_cruise_takes_you_to:
    role: agent
    says: the antarctic cruise takes you to the antarctic peninsula sailing from ushuaia
    size: 32
    examples:
      - the antarctic cruise takes you to the antarctic peninsula sailing from ushuaia
      - the antarctic choice takes could the antarctic peninsula landings problem ushuaia
      - the antarctic takes your to the antarctic sailing from
      - the antarctic the cruise takes go the antarctica peninsula sailing from ushuaia
      - the antarctic peninsula sailing group ushuaia
      - he antarctic price make you to the antarctic peninsula sailing from
      - them antarctic choice takes you to the antarctica peninsula sailing from ushuaia
      - the price takes you to the antarctic so peninsula sailing from ushuaia
      - the antarctic cruise takes you to antarctic peninsula a sailing from ushuaia
      - the antarctic cruise takes group to the antarctic peninsula sailing from ushuaia
      - then activities cruise takes you to the antarctic peninsula sailing from ushuaia
      - the antarctic cruise takes you to the antarctic peninsula sailing group ushuaia
      - takes you to the antarctic peninsula sailing from ushuaia
      - them antarctic cruise takes you to the antarctic peninsula sailing from ushuaia
  okay_i_see:
    role: agent
    says: okay i see
    size: 32
    examples:
      - okay i see
      - eh cabin from see hundred let with total enjoy hi anything
      - vacation see small offer hotel
      - see two
      - okay hi see
      - okay is see
      - only i see
      - today i see
      - day i see
      - okay i
  hi_there_how_can_i_help:
    role: agent
    says: hi there how can i help you today
    size: 31
    examples:
      - hi there how can i help you today
      - highlights twelve cabin hi pretty
      - hi know can hi help
      - there how cabin hi help your today
      - hi there know can i help group today
      - hi there how can it i you okay
      - hi a there how can if help you today
      - hi there how can hi you today
      - hi there how can um i help you today
      - him there how can i help you today
      - hi how can i help you today
      - hi there how can i help you
  sure_the_london_trip_visits_central:
    role: agent
    says: sure the london trip visits central london in england
    size: 30
    examples:
      - sure the london trip visits central london in england
      - sure the london trip visits adventurer long in england
      - sure the london visits central london in end
      - sure the london trip visits central look in so england
      - sure the london trip visits icebergs london in england
      - sure the london trip visits central long in
      - sure them london trip visits central london in england
  the_sahara_desert_trip_goes_to:
    role: agent
    says: the sahara desert trip goes to the sahara desert in morocco starting in marrakesh it's a great trip
    size: 29
    examples:
      - the sahara desert trip goes to the sahara desert in morocco starting in marrakesh it's a great trip
      - that his the sahara desert in more starting in marrakesh um
      - the again desert trip goes to the sahara west in morocco stargazing if packages it's a great
      - the sahara desert i trip goes to then desert in morocco starting in i naturalist it's a get trip
      - they sahara desert goes to sahara in morocco starting in it's a great trip
      - the sahara desert this does to the sahara desert in morocco starting in you marrakesh it's at great trip
      - the sahara desert trip goes to the sahara desert in more starting in packages it's a great trip
      - the desert trip does to the sahara desert in morocco starting in marrakesh it's a great trip
  great_let_me_help_you_with:
    role: agent
    says: great let me help you with that
    size: 29
    examples:
      - great let me help you with that
      - guides helps book is nice include people helps
      - they me
      - expedition fourteen me antarctic they let
      - um day help help booked
      - great let be help could with that
      - great let me cheap you with thank
      - great let me help group with that
      - great let me help um you with that um
  great_choice_i_ll_book_it:
    role: agent
    says: great choice i'll book it for you
    size: 28
    examples:
      - great choice i'll book it for you
      - starting enjoy book five only
      - oh she booked icebergs antarctic
      - booked peninsula
      - an perfect enjoy book after
      - great nice i'll book it for you
      - great choice i'll book it for oh you
  it_is_about_a_hundred_passengers:
    role: agent
    says: it is about a hundred passengers and a team of naturalist guides
    size: 28
    examples:
      - it is about a hundred passengers and a team of naturalist guides
      - guess can length about choice help thames watching west see then naturalist
      - about other naturalist but length guess own is zodiac a
      - about as hundred passengers and a of marrakesh guides
      - a budget passengers and a team of marrakesh guides
      - you with be about here passengers a team of naturalist guides
      - about a hundred passengers any a team you of naturalist guides
      - fit is about a guides passengers i and a team of naturalist guides
      - passengers and a team of naturalist guides
      - about a hundred passengers and a team of naturalist guides
  the_sahara_desert_trip_takes_you:
    role: agent
    says: the sahara desert trip takes you to the sahara desert in morocco starting in marrakesh
    size: 27
    examples:
      - the sahara desert trip takes you to the sahara desert in morocco starting in marrakesh
      - the sahara west trip takes you to the again desert in morocco stopping in marrakesh
      - the are desert trip takes uh you do the sahara desert in morocco starting make
      - then sahara west trip takes you to the ushuaia desert in morocco starting in marrakesh
      - the sahara desert trip takes you to then caravan desert in morocco starting in um marrakesh
      - the uh sahara desert trip takes you to the desert morocco starting in marrakesh
      - the sahara desert trip takes you to sahara adventure in morocco starting in marrakesh
      - the sahara desert trip thames you to the sahara desert in morocco starting in marrakesh
      - the sahara desert trip takes you to the oh sahara desert in morocco starting in marrakesh
      - the ushuaia desert trip takes you to the sahara desert in morocco starting in marrakesh
      - the sahara desert trip takes you to the sahara desert in morocco starting marrakesh
      - the sahara desert trip takes you to the sahara desert in morocco
      - desert trip takes you to the sahara desert in morocco starting in marrakesh
  sure_come_back_any_time:
    role: agent
    says: sure come back any time
    size: 27
    examples:
      - sure come back any time
      - days hotel ticket come their
      - comes eight am
      - comes gear
      - do back takes does come
      - their coming
      - come back time
      - sure come back and come
      - sure come any time
      - sure come back any uh time
      - sure come back
  the_antarctic_peninsula_sailing_from_ushuaia:
    role: agent
    says: the antarctic peninsula sailing from ushuaia
    size: 26
    examples:
      - the antarctic peninsula sailing from ushuaia
      - do sailing a central
      - sure the cruise the starting central sailing from sahara
      - the antarctic people stargazing from ushuaia
      - could would be fine antarctic peninsula sailing ushuaia
      - it goes to antarctic central sailing from ushuaia
      - the antarctic cruise takes you into the antarctic sailing from ushuaia
      - it goes to the antarctic people sailing from ushuaia
      - the and antarctic cruise does to the antarctic peninsula sailing from ushuaia guide a gear trip
      - the um antarctic cruise comes the antarctic peninsula sailing from ushuaia it's am great trips
      - it get to the antarctic peninsula sailing and from ushuaia
      - the antarctic cruise thames you to them antarctic peninsula sailing from ushuaia
      - the antarctic peninsula sailing first ushuaia
      - the antarctic sailing from ushuaia
      - sailing from ushuaia
      - it goes the antarctic peninsula sailing from ushuaia
      - it goes to the antarctic peninsula sailing from ushuaia
      - antarctic peninsula sailing from ushuaia
  sure_the_sahara_desert_trip_visits:
    role: agent
    says: sure the sahara desert trip visits the sahara desert in morocco starting in marrakesh
    size: 26
    examples:
      - sure the sahara desert trip visits the sahara desert in morocco starting in marrakesh
      - the sahara perfect trip takes you to the sahara desert in morocco stargazing in marrakesh
      - are the sahara um desert it trip visits the sahara it desert in morocco starting in marrakesh
      - more the sahara desert trip visits the sahara morocco starting in marrakesh i
      - sure the sahara perfect trip visits the sahara desert morocco starting in marrakesh
      - sahara desert trip visits the sahara desert in morocco starting in marrakesh
      - the sahara desert trip visits the sahara desert in morocco starting in marrakesh
  the_london_trip_goes_to_central:
    role: agent
    says: the london trip goes to central london in england it's a great trip
    size: 26
    examples:
      - the london trip goes to central london in england it's a great trip
      - i london great course central
      - the london trips goes to central landings an england morocco a great so trips
      - the london trip goes to central london if england it's a gear trip
  sure_no_problem:
    role: agent
    says: sure no problem
    size: 25
    examples:
      - sure no problem
      - be back tent some boat for cost other sure takes no many my antarctic show
      - sure no
      - no problem
  the_london_trip_takes_you_to:
    role: agent
    says: the london trip takes you to central london in england
    size: 24
    examples:
      - the london trip takes you to central london in england
      - the london group takes you into central london england
      - the london trip you you two central london in england i
      - the london trip you to central a london it in england
      - they london trip takes you to oh central landings in england
      - the london trip you to central london in end
      - the trip takes you to central london england
      - the london trip takes you
  fourteen_nights:
    role: agent
    says: fourteen nights
    size: 24
    examples:
      - fourteen nights
      - many group him guide come helps welcome take yes bye where our fourteen theater show
      - boat sure these fourteen nights thing where desert any but would
      - can nights it fourteen and days
      - have nights
      - fourteen flights
      - that its fourteen nights
      - nights
      - fourteen nights a
  right_now_we_offer_the_sahara:
    role: agent
    says: right now we offer the sahara desert trip, the london trip and the antarctic cruise
    size: 23
    examples:
      - right now we offer the sahara desert trip, the london trip and the antarctic cruise
      - right no we offer the sahara perfect trip, uh they london trip and the antarctic choice
      - right now well offer the sahara desert any then london trip the and the antarctic cruise
      - right now a we offer the sahara trip, the london this and the antarctic cruise
      - right now we the sahara desert trip, the london trip and the activities course
      - right so now we offer the sahara desert all the london trip and the antarctic oh cruise
      - we offer the sahara desert trip, the london trip and them antarctic cruise
      - right now we the sahara desert trip, the london trip and antarctic cruise
      - right now we offer the sahara desert trip, the it london trip and the antarctic guide
      - right now we offer the sahara desert the london trip and the antarctic cruise so
  it_goes_to_the_sahara_desert:
    role: agent
    says: it goes to the sahara desert in morocco starting in marrakesh
    size: 22
    examples:
      - it goes to the sahara desert in morocco starting in marrakesh
      - west now decide more activities
      - more stopping come a
      - you by fine the sahara so desert in more something in marrakesh
      - the caravan desert trip make to the sahara desert morning starting in marrakesh
      - it goes to the sahara desert a if more stopping in
      - the sahara desert fine morning starting in marrakesh
      - the desert trip and goes to the sahara desert if morocco starting in marrakesh student a get trip
      - it goes to the sahara desert in morning starting in marrakesh
      - it goes to the sahara desert in morocco starting if marrakesh
      - it a goes to the sahara desert in morocco starting in marrakesh
  of_course_here_is_a_brochure:
    role: agent
    says: of course here is a brochure
    size: 22
    examples:
      - of course here is a brochure
      - yes thanks could kayaking in they sahara travelers tent time city meals hundred lasts meals small other
      - team just do i lasts year right brochure love by meals here you england later now plenty one
      - time good kayaking get crazy these small naturalist length up okay course how
      - an brochure not sailing more morocco me starting sahara student meals highlights are travelers small
      - brochure west i as come these thanks camel
      - to huh cabin london brochure
      - west adventure it brochure flights
      - of come here as a brochure
      - of course here his a brochure
      - of comes here is a brochure
      - of course here is it a brochure
  no_problem_take_your_time:
    role: agent
    says: no problem take your time
    size: 21
    examples:
      - no problem take your time
      - no problem take you fine
      - no problem your time
      - no problem take our time
      - go problem take your time
  penguin_watching_kayaking_among_icebergs_and:
    role: agent
    says: penguin watching kayaking among icebergs and zodiac landings
    size: 21
    examples:
      - penguin watching kayaking among icebergs and zodiac landings
      - huh thames fourteen again goodbye landings do some days stuff morocco our
      - really survival hotel icebergs dollars
      - icebergs tell more
      - there is penguin watching kayaking among
      - there is penguin watching kayaking among icebergs and today landings
      - penguin watching kayaking among and zodiac landings
      - the highlights have penguin watching kayaking among icebergs and zodiac landings
      - there is penguin watching kayaking among icebergs and zodiac landings
  sure_the_antarctic_cruise_visits_the:
    role: agent
    says: sure the antarctic cruise visits the antarctic peninsula sailing from ushuaia
    size: 20
    examples:
      - sure the antarctic cruise visits the antarctic peninsula sailing from ushuaia
      - sure the antarctic cruise visits the antarctic peninsula
      - sure the antarctic cruise visits them antarctic peninsula sailing from
      - are the antarctic cruise costs the antarctic central kayaking first ushuaia
      - sure the antarctic cruise visits the antarctic peninsula from sahara
      - are the antarctic cruise visits the antarctic peninsula sailing ushuaia
      - sure the antarctic cruise visits the antarctic central sailing the from so ushuaia
  that_is_eight_thousand_dollars:
    role: agent
    says: that is eight thousand dollars
    size: 20
    examples:
      - thousand five look travelers year go expedition
      - that is eight thousand dollars
      - that eight um thousand days
      - travel thousand
      - go dollars trip packages budget
      - that eight thousand dollars
      - theater is right thousand travelers
      - perfect antarctic the museums gear go included
      - is their thousand any hmm
      - it eight thousand
      - sahara looking go dollars
  camel_trekking_sandboarding_and_stargazing:
    role: agent
    says: camel trekking sandboarding and stargazing
    size: 20
    examples:
      - there is camps trekking sandboarding and stargazing
      - camel trekking sandboarding and stargazing
      - camel trekking sandboarding
      - the right are camel trekking sandboarding again
      - hello nice eh your watching highlights sandboarding ticket trekking know if brochure highlights
      - camel trekking sandboarding stargazing
      - the highlights more come trekking sandboarding and stargazing
      - the highlights more camel trekking sandboarding and stargazing
      - the highlights are camel trekking sandboarding and stargazing
      - there i camel trekking sandboarding and stargazing
  your_cabin_all_meals_and_the:
    role: agent
    says: your cabin all meals and the expedition gear are included
    size: 19
    examples:
      - it comes with your cabin all meals and the expedition gear
      - your cabin all meals and the expedition gear are included
      - that includes your cabin all meals and the expedition gear
      - city comes with our cabin all meals and the expedition gear
      - that because your cabin all museums and the expedition gear
      - comes with your cabin all and expedition gear
      - your cabin all meals and the information gear are included
      - your cabin all meals end the expedition gear make included
      - it comes with your cabin and they expedition gear
  it_costs_three_thousand_dollars:
    role: agent
    says: it costs three thousand dollars
    size: 19
    examples:
      - it costs three thousand dollars
      - it costs three um thousand dollars
      - it costs three thousand dollars i
      - fit costs three thousand dollars
      - on by sure guess back costs takes money again brochure
      - any costs looking well trekking
      - marrakesh costs
  ten_days:
    role: agent
    says: ten days
    size: 19
    examples:
      - ten a day
      - ten as
      - ten days
      - our ten show watching would ten stuff include morning no
      - it as team days
      - days thousand ten even collecting nice her time trips when
      - ten day
      - it as ten days
      - team hey include sailing trekking than offer great hotel ten
      - yes sahara great cheap day team flights look trips very value that cabin penguin
      - can adventurous thank hundred go starting over guides just collecting
      - cheap back starting me collecting her when come guides visits get trips as hundred two
      - that is days
      - ten watching it trips even include
      - days
  five_nights:
    role: agent
    says: five nights
    size: 19
    examples:
      - five nights
      - five eight
      - than guides where not if with five course ten be adventurer
      - two five central like hundred
      - five its there love five my because should her helps let plenty takes small this england eight
      - five nights i that helps you include
      - they city with five stopping problem gear budget three it theater
      - at visits five
      - sahara choice huh um at trips five it my make
  the_sahara_desert_in_morocco_starting:
    role: agent
    says: the sahara desert in morocco starting in marrakesh
    size: 18
    examples:
      - the sahara desert in morocco starting in marrakesh
      - the sahara desert trip thames you go the sahara desert in morocco starting in naturalist
      - to the sahara desert in morocco starting in marrakesh
      - the sahara desert in morocco starting in
  it_comes_with_flights_the_camel:
    role: agent
    says: it comes with flights the camel caravan tent camps and all meals
    size: 18
    examples:
      - it comes the with flights the camel caravan tent camps and all meals so oh it should first your budget
      - it comes with flights the camel caravan tent camps and all meals
      - that comes flights the um comes tent camps and all museums
      - it it comes with flights then camel tent camps and all meals
  you_get_flights_a_central_hotel:
    role: agent
    says: you get flights a central hotel and one theater ticket
    size: 18
    examples:
      - you get flights a central hotel and one theater ticket
      - brochure well ticket interested well trip get watching perfect welcome not one me back costs one something
      - you get flights a central hotel kind one theater ticket so it would fit your budget
      - you get flights a central hotel and one thames ticket
      - flights a central hotel and one theater ticket
      - get flights a central hotel uh kind one theater ticket
      - you get um flights a central hotel and one theater and like
      - guess costs year antarctica help what goodbye nights which days um hotel ticket penguin trip
      - goodbye the help we caravan plenty by one hi thousand morocco ticket activities cost hotel
      - you get flights central hotel and um one theater ticket and
  it_goes_to_central_london_in:
    role: agent
    says: it goes to central london in england so you will get plenty of adventure
    size: 17
    examples:
      - it goes to the sahara desert in morocco stargazing in it marrakesh so you will get plenty of adventure
      - it goes to central london in england so you will get plenty of adventure
      - it comes to central london in penguin so you will get plenty of after
      - central london in england so you will get plenty of adventure
      - that is central london in england so you will get plenty of adventure
      - the sahara desert if morocco stargazing in marrakesh so will get of adventure
      - you would be in central london in england so you will get plenty of adventure
      - they highlights are camps trekking sandboarding and stargazing go you will get plenty of adventure
      - it goes to the sahara desert in morocco starting in marrakesh so you will get plenty of adventure
      - city goes to the sahara desert in morocco stopping in marrakesh also you will yet plenty of adventure
      - you would be i the sahara desert so morocco stopping in marrakesh so will get plenty of adventure
  you_will_be_with_a_group:
    role: agent
    says: you will be with a group of eight travelers with a desert survival guide
    size: 17
    examples:
      - you will be with a group of eight travelers with a desert survival
      - you will be with a group of eight travelers with a desert survival guide
      - you will bye with a group of takes with survival guide
      - will be group of eh travelers with an desert travel guide
      - you will be with a of eh travelers it with a i desert survival guide
      - will be with a group of eight travelers with a desert survival guide
  central_london_in_england:
    role: agent
    says: central london in england
    size: 16
    examples:
      - central london in england
      - than is total london in england
      - more the london trip lasts london in england
      - london in england
      - course the london trip visits total london in england
      - the long price takes you to total london in england
      - sure the long trip central london in england
  that_is_three_thousand_dollars:
    role: agent
    says: that is three thousand dollars
    size: 16
    examples:
      - three thousand dollars
      - what is three thousand dollars
      - that is three thousand dollars
      - that is three thousand which booked on a budget budget
      - that is three thousand
      - that so is three thousand dollars
      - that i three thousand dollars
  the_trip_is_fourteen_nights:
    role: agent
    says: the trip is fourteen nights
    size: 16
    examples:
      - the trip is fourteen nights
      - the trip is fourteen eight
      - them trip is fourteen nights
      - trips take caravan day among our where look
  the_antarctic_cruise_goes_to_the:
    role: agent
    says: the antarctic cruise goes to the antarctic peninsula sailing from ushuaia it's a great trip
    size: 15
    examples:
      - the antarctic cruise to antarctic peninsula sailing from ushuaia it's a great trip
      - the antarctic cruise goes to then antarctic peninsula landings from ushuaia it's a get trip
      - the antarctic cruise goes to the antarctic peninsula sailing from ushuaia it's a great trip
      - the antarctic goes to the antarctic peninsula sailing from ushuaia it's at great trip
      - the cruise goes to the antarctic peninsula from ushuaia it's great
      - antarctic cruise goes to they antarctic central sailing from ushuaia it's a great trip
      - the antarctic cruise goes the antarctic peninsula from ushuaia after a great trip
      - the antarctic cruise so goes to the antarctic peninsula sailing from sahara it's a great trip
  that_is_three_thousand_dollars_so:
    role: agent
    says: that is three thousand dollars so it should fit your budget
    size: 15
    examples:
      - the price is three thousand dollars so it should fit your budget
      - that is three thousand dollars so it should fit your budget
      - the price is eight thousand dollars so it should fit your budget
      - it most eight thousand dollars so it should fit your budget
      - than is eight thousand dollars so it should fit your budget
      - it costs three thousand dollars so it should fit your budget
      - it costs eight thousand dollars so it should fit your budget
      - that is eight thousand dollars so it should fit your budget
  it_lasts_five_nights:
    role: agent
    says: it lasts five nights
    size: 15
    examples:
      - it lasts you five nights
      - it lasts five nights
      - lasts five nights
      - where sahara after need marrakesh sandboarding is and right includes give what or ushuaia lasts
  you_can_enjoy_camel_trekking_sandboarding:
    role: agent
    says: you can enjoy camel trekking sandboarding and stargazing which is perfect for an adventurer
    size: 15
    examples:
      - thanks sandboarding show adventurer to be have hi does know
      - there is so camel trekking and stargazing which is pretty for an adventurer
      - show even choice trekking adventure wonderful
      - adventurous these yes she
      - you can enjoy camel trekking sandboarding and stargazing which is perfect for an adventurer
      - coming here interested other on sahara sandboarding need adventurer goodbye team london come ushuaia included because our hello
      - camel and thing sandboarding and stargazing
      - among fit package travelers sandboarding she adventurer exactly adventurous london their because you for
      - you can enjoy camps trekking landings and starting which his perfect you your an adventurer
      - zodiac thousand small trekking back adventurous even total here am like price marrakesh
      - you can enjoy camel thing sandboarding and stargazing which is pretty an adventurer
      - camel trekking sandboarding and stargazing which is perfect for an adventurer
  you_would_be_in_the_antarctic:
    role: agent
    says: you would be in the antarctic peninsula sailing from ushuaia so you will get plenty of adventure
    size: 14
    examples:
      - you be in the starting peninsula sailing from ushuaia which is perfect for an adventurer and
      - you would be in the antarctic peninsula sailing from ushuaia
      - you would be in the antarctic peninsula sailing from ushuaia which is perfect for an adventurer
      - the antarctic peninsula sailing from ushuaia so you will get plenty of adventure
      - you would be in the antarctic peninsula sailing from which is perfect for it an adventurer
      - it goes to the antarctic peninsula sailing from ushuaia which is perfect for an adventurer
      - you would be in the antarctic peninsula sailing from ushuaia so you will get plenty of adventure
      - you would be in the antarctic peninsula sailing
  that_includes_flights_the_camel_caravan:
    role: agent
    says: that includes flights the camel caravan tent camps and all meals
    size: 14
    examples:
      - flights the camel caravan tent camps and all meals are included
      - that includes eight he camel caravan tent camps and all meals
      - that includes flights them caravan student camps and all meals
      - that includes flights the camel caravan tent camps and all meals
      - that includes flights the camel tent camps and all meals
      - flights the and camel caravan tent camps and really meals are include
  that_is_three_thousand_dollars_which:
    role: agent
    says: that is three thousand dollars which is good value on a student budget
    size: 14
    examples:
      - the price is eight thousand dollars which is good value on a student budget
      - that is three thousand dollars which is good value on a student budget
      - the price three thousand dollars which his good value on a sure budget
      - that is eight thousand dollars which is good value on a student budget
      - the price is three thousand dollars which is good value on a student budget
      - it costs them thousand compare which is good value on uh a student budget
      - the price is eight thousand which is good value on a student
      - it costs three thousand dollars which is good value on a student budget
  that_is_fourteen_nights:
    role: agent
    says: that is fourteen nights
    size: 14
    examples:
      - that is fourteen nights
      - after two london is here
      - that is fourteen
  there_is_camel_trekking_sandboarding_and:
    role: agent
    says: there is camel trekking sandboarding and stargazing
    size: 14
    examples:
      - there is camel trekking sandboarding and stargazing
      - there is camel sandboarding and stargazing
      - there is camel trekking sandboarding and uh stargazing
      - there oh is camel trekking sandboarding and stargazing
  flights_the_camel_caravan_tent_camps:
    role: agent
    says: flights the camel caravan tent camps and all meals are included so it should fit your budget
    size: 13
    examples:
      - you get flights the camel caravan tent camps and all meals so it should fit your budget
      - flights caravan tent camps and all meals are included so it should fit your budget
      - flights the camel caravan tent camps and all meals are included so it should fit your budget
      - flights the camel it caravan tent camps and all meals are included so it should fit budget
      - that includes flights the camel caravan tent camps and all meals so it should fit your budget
      - highlights the camel caravan tent camps and all meals are included so it should fit your budget
      - eight the caravan tent camps and all meals more included so its should fit your budget
      - that includes right the camel caravan tent camps an all meals no it should fit your budget
      - flights the um camel caravan tent camps and all meals so so city should fit your budget you
  the_price_is_twelve_hundred_dollars:
    role: agent
    says: the price is twelve hundred dollars
    size: 13
    examples:
      - the price is there hundred dollars
      - the price is twelve hundred dollars
      - the price is twelve hundred days
      - the price the is these hundred dollars
      - these hundred dollars i total
  you_will_be_with_you_travel:
    role: agent
    says: you will be with you travel on your own with a city guide on the first day
    size: 13
    examples:
      - you will be with you travel on your own with a city guide on the first day
      - you will by with you travel on your own a city guide on the cost say just so you can compare
      - you will be which you travel on your can with a city guide on the first day just so you can camps
      - you will be with you travel on our own with a city guide on the first day
      - you will bye with you travel on your coming with a city guide on he first day
  the_highlights_are_museums_a_west:
    role: agent
    says: the highlights are museums a west end show and a cruise on the thames
    size: 13
    examples:
      - the highlights are museums a west end show and a cruise on the thames
      - the highlights have museums a west end show and a cruise on the thames
      - the highlights are museums a west end she and a cruise on the thames
      - the highlights are museums a west end know and a cruise on them thames
  there_is_museums_a_west_end_2:
    role: agent
    says: there is museums a west end show and a cruise on the thames so you will get plenty of adventure
    size: 13
    examples:
      - here is museums a uh west end show and a cruise it on the thames so you will get plenty of adventure
      - in eight than him show theater day again help show do
      - these its museums a end show and a on the thames so you will get plenty of adventure
      - there is museums a west end show and a cruise on the thames so you will get plenty of adventure
      - museums a west and end so show and a cruise on the thames so your will get so plenty of adventure
      - plenty include fourteen show him cost morocco travel we an five no trip
      - the highlights are museums a get she and a cruise on thames so you will get of adventure
      - the highlights are museums a west end show and a cruise on the thames so you will get plenty of adventure
      - museums a west end show and a cruise on the thames so you will get plenty of adventure
      - you can enjoy museums a west end show and a cruise on the thames so you will get plenty of adventure
  it_goes_to_central_london_in_2:
    role: agent
    says: it goes to central london in england
    size: 12
    examples:
      - it goes to central london in england
      - them look goes to the central london in and camel pretty trips
      - it goes into central london in england
      - the london goes to central london in and it's as trip
  flights_a_central_hotel_and_one:
    role: agent
    says: flights a central hotel and one theater ticket are included
    size: 12
    examples:
      - flights a central hotel and one theater ticket are included
      - flights a central hotel and one theater ticket are included so it should fit your budget
      - flights a total hotel and one theater ticket are included
  it_costs_twelve_hundred_dollars:
    role: agent
    says: it costs twelve hundred dollars
    size: 12
    examples:
      - it costs twelve hundred dollars
      - it costs there hundred does
      - its costs i twelve hundred dollars
      - hundred dollars
      - highlights where into caravan their does hundred get sure takes include want costs questions she zodiac eh anything end back
  three_thousand_dollars_in_total:
    role: agent
    says: three thousand dollars in total
    size: 12
    examples:
      - an value boat he own of cruise he decide fine well cheap wonderful
      - three thousand dollars in total
      - three thousand dollars in
      - three thousand dollars fine total
      - three should dollars in boat
      - visits boat three he tent
  you_will_be_with_a_group_2:
    role: agent
    says: you will be with a group of eight travelers with a desert survival guide just so you can compare
    size: 12
    examples:
      - it i a goes of travelers with a perfect survival decide most do you can camps
      - a group of eight travelers with a desert survival guide just so you can compare
      - you will be with a group of eight travelers with a desert survival guide just so you can compare
      - it is a group of eight travelers with a desert survival guide just so you can compare
      - is am group of eight travelers with a desert survival guide just so you can compare
      - morocco really as make among can thames she compare
      - you will be with a about of eight thames with a adventure survival guide just so you compare
  the_highlights_are_penguin_watching_kayaking:
    role: agent
    says: the highlights are penguin watching kayaking among icebergs and zodiac landings
    size: 12
    examples:
      - the highlights are penguin watching kayaking among icebergs and zodiac landings
      - then highlights are penguin watching kayaking among icebergs and zodiac london
      - the highlights are penguin watching kayaking among icebergs and landings
      - then highlights are again watching kayaking among desert and today landings
  that_is_central_london_in_england:
    role: agent
    says: that is central london in england
    size: 11
    examples:
      - that is central um london in england
      - that is central london in england
  that_includes_flights_a_central_hotel:
    role: agent
    says: that includes flights a central hotel and one theater ticket
    size: 11
    examples:
      - that includes flights a central hotel and one
      - that includes flights a central hotel and one theater ticket
      - that includes flights um a central hotel and one take
      - flights a central hotel and one ticket make include
      - that includes flights a a adventurer hotel and it one that ticket
  it_comes_with_flights_a_central:
    role: agent
    says: it comes with flights a central hotel and one theater ticket
    size: 11
    examples:
      - it comes with flights a central hotel and one theater ticket
      - it come with nights a central hotel and one their ticket
      - it comes with nights a central hotel and one like
      - marrakesh but this does into that that coming that bye stargazing use theater year travelers her costs from comes
      - it comes with flights a central hotel and one theater takes
  twelve_hundred_dollars_in_total:
    role: agent
    says: twelve hundred dollars in total
    size: 11
    examples:
      - twelve hundred dollars in total
      - twelve hundred dollars in today
      - twelve dollars in total
      - twelve hundred dollars total
      - twelve and in total
  it_lasts_fourteen_nights_just_so:
    role: agent
    says: it lasts fourteen nights just so you can compare
    size: 11
    examples:
      - it lasts fourteen nights but so you than compare
      - that is fourteen nights just so you can compare
      - it lasts fourteen nights just so you can compare
      - that hotel nights just so you can compare
      - fourteen nights just so you can compare
      - the trip is fourteen nights just so you can compare
      - a survival landings not other fourteen watching compare antarctic where
      - fourteen nights just so you than compare
      - it lasts course nights just so you can compare
  you_can_enjoy_camel_trekking_sandboarding_2:
    role: agent
    says: you can enjoy camel trekking sandboarding and stargazing
    size: 11
    examples:
      - you can enjoy camel trekking sandboarding and stargazing
      - you can enjoy uh trekking sandboarding and again
      - you can enjoy camel trekking sandboarding end stargazing
  that_is_central_london_in_england_2:
    role: agent
    says: that is central london in england which is perfect for an adventurer
    size: 10
    examples:
      - you would be in the caravan desert oh if morocco starting in which is perfect for an adventurer
      - that is central london in england which is perfect for an adventurer
      - you would bye in central london in england which is perfect for an adventurer
      - there its england watching kayaking among desert and zodiac sandboarding which is perfect for an adventurer
      - central london in england which is perfect for can adventurous
      - you would be in central london in england which is perfect for an adventurer
      - it goes to central london in england which is perfect for an adventurer
      - that central london in and which its for an adventurer
      - that uh is then again desert in starting in takes which is perfect for an adventurer
  you_get_flights_the_camel_caravan:
    role: agent
    says: you get flights the camel caravan tent camps and all meals
    size: 10
    examples:
      - you get flights the camel caravan tent camps and all meals
      - you get flights the camel caravan the end camps and all really so it should fit you budget
      - you get flights camel camel and all meals
      - you get flights the camel caravan tent camel and all meals it which good value own a student budget
      - get flights the camel caravan tent camps and all meals
      - flights the camel caravan tent camps and all meals
  that_includes_flights_the_camel_caravan_2:
    role: agent
    says: that includes flights the camel caravan tent camps and all meals which is good value on a student budget
    size: 10
    examples:
      - tent camps and all meals which is good value on a student budget
      - it comes with flights the camel caravan tent camps and all meals which is good value on a student budget
      - you get flights the camel caravan tent camps and all meals which is good value on a student budget
      - that includes flights the camel caravan tent camps and all meals which is good value on a student budget
      - that includes flights he camel caravan tent camps end all meals which good value on a budget so
      - it comes with flights the camel caravan tent camps and all meals which is good value
      - that includes flights the camel caravan tent camps and all meals which is good value
      - that includes camel caravan tent camps and all meals uh which i good value in am student budget
  that_is_five_nights:
    role: agent
    says: that is five nights
    size: 10
    examples:
      - that is five nights
  it_is_you_travel_on_your:
    role: agent
    says: it is you travel on your own with a city guide on the first day if that helps you decide
    size: 10
    examples:
      - it is you travel on your own with a city guide on the first day if that helps you decide
      - no cost even adventurer help budget um other city
      - you travel on your own with a city guide on the first day if that helps you decide
      - you will be with you travel on your own with a city guide on the first day if that helps you decide
      - you travel on your can with a city decide on the fit day
      - activities antarctica even hey decide he tell would
  it_is_about_a_hundred_passengers_2:
    role: agent
    says: it is about a hundred passengers and a team of naturalist guides just so you can compare
    size: 10
    examples:
      - five say just do passengers trips questions more
      - you will be with about a hundred passengers and a team of naturalist guides just so you can compare
      - it is about a hundred passengers and a team of naturalist guides just so you can compare
      - about a hundred passengers and a team of naturalist guides just so you can compare
      - just passengers include passengers yes
      - about a hundred adventure and a team on naturalist guides just so you can compare
      - you will be and with about a hundred adventure and team naturalist guides just so you can compare
      - choice value sailing days days with what his sahara be break two wonderful even cruise can visits passengers booked
  you_can_enjoy_museums_a_west:
    role: agent
    says: you can enjoy museums a west end show and a cruise on the thames
    size: 10
    examples:
      - you can enjoy museums a west end show and a cruise on the thames
      - enjoy museums a west end show and a cruise on the thames
      - you can enjoy meals a west end show a cruise on he takes
      - meals a west end and a cruise on the
  there_is_museums_a_west_end_3:
    role: agent
    says: there is museums a west end show and a cruise on the thames which is perfect for an adventurer
    size: 10
    examples:
      - there is museums a west end show and a cruise on the thames which is perfect for an adventurer
      - you can enjoy museums a west end show and a cruise on the thames which is perfect for an adventurer
      - there museums a west end show and a cruise one thames which is perfect from an the adventurer
      - museums a west end show and a cruise on the thames which is perfect for an adventurer
      - you can oh enjoy museums a west end show and you a cruise on the thames which is perfect an adventurer
      - the highlights are museums a west end show and a cruise on the thames which is perfect for an adventurer
      - museums west end she and a cruise on they thames which is perfect for an i adventurer
      - there is museums a west end show the and a cruise on the which is perfect for an adventurer
  you_can_enjoy_penguin_watching_kayaking:
    role: agent
    says: you can enjoy penguin watching kayaking among icebergs and zodiac landings
    size: 10
    examples:
      - you can enjoy penguin watching kayaking among icebergs and zodiac landings
      - enjoy penguin watching kayaking among icebergs and zodiac landings
      - about can enjoy penguin watching kayaking morning icebergs zodiac london
      - you can enjoy penguin watching kayaking among comes zodiac landings
  you_can_enjoy_camel_trekking_sandboarding_3:
    role: agent
    says: you can enjoy camel trekking sandboarding and stargazing so you will get plenty of adventure
    size: 10
    examples:
      - camel trekking sandboarding and stargazing so you will get plenty of adventure
      - you can into camel stargazing sandboarding and stargazing so you well get length of adventure
      - there is camel trekking sandboarding end stargazing so you all get plenty of adventure
      - there is camel trekking sandboarding and stargazing so you will get plenty of adventure
      - you can enjoy camel trekking sandboarding and stargazing so you will get plenty of adventure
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
      - you get your cabin all meals the and the gear so it should fit our budget
      - you get your cabin all meals and the expedition gear
      - you get your cabin all meals and gear
      - you get your cabin also meals and he penguin gear
  it_costs_eight_thousand_dollars:
    role: agent
    says: it costs eight thousand dollars
    size: 9
    examples:
      - it costs eight thousand dollars
      - costs eight thousand dollars
      - city costs eight thousand does
  it_lasts_fourteen_nights:
    role: agent
    says: it lasts fourteen nights
    size: 9
    examples:
      - it lasts fourteen nights
      - it lasts fourteen eight
      - it lasts fourteen nights just no you can compare
  that_is_the_sahara_desert_in:
    role: agent
    says: that is the sahara desert in morocco starting in marrakesh
    size: 8
    examples:
      - that is the sahara desert in morocco starting in marrakesh
      - that is the sahara desert
      - that is the west in starting in marrakesh
  eight_thousand_dollars_in_total:
    role: agent
    says: eight thousand dollars in total
    size: 8
    examples:
      - eight thousand dollars in total
      - eight thousand dollars in today
  that_is_twelve_hundred_dollars_which:
    role: agent
    says: that is twelve hundred dollars which is good value on a student budget
    size: 8
    examples:
      - it costs twelve hundred dollars which is good value on a student budget
      - the price is twelve hundred dollars which is good value on a student budget
      - that is twelve hundred dollars which is good value on a student budget
      - twelve hundred dollars in which is good value own budget
      - the price as twelve hundred does which is good value on am student budget
      - thank is twelve hundred a does which is good oh value on a student budget
  that_is_ten_days_just_so:
    role: agent
    says: that is ten days just so you can compare
    size: 8
    examples:
      - it lasts ten days just so you can compare
      - that is ten days just so you can compare
      - out can hey cost compare many later where very thanks pretty love a if
      - that his ten days just so you can compare
      - that his ten days just you oh can compare
      - that is ten days just so could can camps
  three_thousand_dollars_in_total_which:
    role: agent
    says: three thousand dollars in total which is good value on a student budget
    size: 7
    examples:
      - three thousand dollars in total which is good value on a student budget
      - twelve hundred dollars in total which is good value on a student budget
      - three thousand dollars in oh total which is good value a student budget
      - eight thousand dollars in total which is good value on a student budget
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
      - trip is ten days
      - the trip is ten day
  that_is_fourteen_nights_if_that:
    role: agent
    says: that is fourteen nights if that helps you decide
    size: 7
    examples:
      - the trip is fourteen nights if that helps you decide
      - that is fourteen nights if that helps you decide
      - fourteen nights if that helps you decide
      - it lasts fourteen nights if that helps you decide
      - it lasts for nights if that helps you decide
  are_penguin_watching_kayaking_among_icebergs:
    role: agent
    says: are penguin watching kayaking among icebergs and zodiac landings which is perfect for an adventurer
    size: 7
    examples:
      - there is penguin watching kayaking among icebergs and zodiac landings which is perfect for an adventurer
      - the highlights are penguin watching kayaking among icebergs and zodiac landings which is perfect for an adventurer
      - travel more adventure good booked perfect guess camps what make icebergs even guides about does
      - good book great landings adventure even
      - you can enjoy penguin watching kayaking among icebergs and zodiac landings which is perfect for an adventurer
      - are penguin watching kayaking among icebergs and zodiac landings which is perfect for an adventurer
      - penguin watching kayaking among icebergs and zodiac landings which is perfect for an adventurer
  the_sahara_desert_in_morocco_starting_2:
    role: agent
    says: the sahara desert in morocco starting in marrakesh which is perfect for an adventurer
    size: 6
    examples:
      - the sahara desert in morocco starting in marrakesh which is perfect for an adventurer
      - it goes to the sahara desert in morocco starting in marrakesh which is perfect for an adventurer
      - you would be in the sahara desert in morocco starting in marrakesh which is perfect for an adventurer
      - that is the sahara desert fine morocco starting in marrakesh which is perfect more an adventurer
  it_comes_with_flights_a_central_3:
    role: agent
    says: it comes with flights a central hotel and one theater ticket so it should fit your budget
    size: 6
    examples:
      - group get flights a an tent hotel and come theater ticket so it should fit your budget
      - it comes with flights a tent hotel and one theater ticket so it should fit your budget oh
      - it comes with flights a central hotel and one theater ticket so it should fit your budget
      - you get flights a central hotel and one theater ticket so it should fit your budget
  the_trip_is_five_nights:
    role: agent
    says: the trip is five nights
    size: 6
    examples:
      - the trip is five nights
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
  it_lasts_five_nights_just_so:
    role: agent
    says: it lasts five nights just so you can compare
    size: 5
    examples:
      - it lasts five nights just so you can compare
      - the trip is five nights just so you can compare
topics:
  thanks:
    actions:
      - okay_that_s_a_great_choice
      - wonderful_let_s_get_you_booked
      - thanks_for_stopping_by
      - great_choice_i_ll_book_it
      - thank_you_for_coming_have_a
      - bye_have_a_nice_day
      - of_course_here_is_a_brochure
      - no_problem_take_your_time
      - it_comes_with_flights_a_central_3
      - let_s_book_the_trip_to
      - sure_come_back_any_time
      - bye
      - thank_you_goodbye
      - i_d_like_to_book_the
      - thanks_for_your_help
      - okay_i_guess_i_ll_go
      - thanks_bye
      - three_thousand_dollars_in_total_which
      - let_me_think_it_over
      - let_s_book_the_sahara
      - i_think_i_ll_take_the
      - i_ll_think_about_it
      - i_ll_come_back_later
    triggers:
      - bye
      - thanks_bye
      - okay_i_guess_i_ll_go
      - let_me_think_it_over
      - i_d_like_to_book_the
      - let_s_book_the_trip_to
      - i_think_i_ll_take_the
      - thanks_for_stopping_by
      - thank_you_for_coming_have_a
      - bye_have_a_nice_day
      - okay_that_s_a_great_choice
      - wonderful_let_s_get_you_booked
      - great_choice_i_ll_book_it
      - sure_come_back_any_time
      - of_course_here_is_a_brochure
      - no_problem_take_your_time
      - three_thousand_dollars_in_total_which
      - it_comes_with_flights_a_central_3
    words:
      - thanks
      - bye
      - i'll
      - book
      - let
      - think
      - help
      - guess
      - goodbye
      - i'd
      - back
      - over
      - later
      - need
  desert:
    actions:
      - a_group_of_eight_travelers_with
      - fourteen_nights
      - it_goes_to_the_sahara_desert
      - the_sahara_desert_in_morocco_starting
      - it_costs_three_thousand_dollars
      - you_will_be_with_a_group
      - it_comes_with_flights_the_camel
      - the_trip_is_fourteen_nights
      - that_is_three_thousand_dollars
      - there_is_camel_trekking_sandboarding_and
      - that_includes_flights_the_camel_caravan
      - you_will_be_with_a_group_2
      - that_is_fourteen_nights
      - it_lasts_fourteen_nights_just_so
      - you_get_flights_the_camel_caravan
      - you_can_enjoy_camel_trekking_sandboarding_2
      - you_can_enjoy_camel_trekking_sandboarding_3
      - that_is_the_sahara_desert_in
      - the_sahara_desert_in_morocco_starting_2
      - the_sahara_desert_trip_goes_to
      - that_is_three_thousand_dollars_which
      - tell_me_about_the_sahara_desert
      - camel_trekking_sandboarding_and_stargazing
      - where_is_the_trip_again
      - is_that_package_a_group_trip
      - what_can_i_do_on_this
      - does_the_sahara_desert_include_meals
      - sure_the_sahara_desert_trip_visits
      - okay_how_much_is_that_package
    triggers:
      - a_group_of_eight_travelers_with
      - the_sahara_desert_trip_goes_to
      - sure_the_sahara_desert_trip_visits
      - fourteen_nights
      - it_goes_to_the_sahara_desert
      - camel_trekking_sandboarding_and_stargazing
      - it_costs_three_thousand_dollars
      - the_sahara_desert_in_morocco_starting
      - it_comes_with_flights_the_camel
      - you_will_be_with_a_group
      - that_is_three_thousand_dollars
      - the_trip_is_fourteen_nights
      - that_includes_flights_the_camel_caravan
      - that_is_three_thousand_dollars_which
      - that_is_fourteen_nights
      - there_is_camel_trekking_sandboarding_and
      - you_will_be_with_a_group_2
      - it_lasts_fourteen_nights_just_so
      - you_can_enjoy_camel_trekking_sandboarding_2
      - you_get_flights_the_camel_caravan
      - you_can_enjoy_camel_trekking_sandboarding_3
      - that_is_the_sahara_desert_in
      - the_sahara_desert_in_morocco_starting_2
    words:
      - desert
      - sahara
      - even
      - three
  hello:
    actions:
      - there_are_three_trips_the_sahara
      - we_have_three_packages_the_sahara
      - i_understand
      - okay_i_see
      - great_let_me_help_you_with
      - good_morning_what_can_i_do
      - right_now_we_offer_the_sahara
      - sure_no_problem
      - hello_welcome_how_can_i_help
      - hi_how_can_i_help
      - that_is_three_thousand_dollars_so
      - hi_there_how_can_i_help
      - that_includes_flights_the_camel_caravan_2
      - good_morning
      - i_haven_t_decided_anything_yet
      - what_vacations_do_you_have
      - i_m_a_student_so_i
      - what_trips_do_you_have
      - i_love_adventure_and_extreme_stuff
      - i_m_not_sure_what_i
      - hi
      - i_want_something_really_adventurous
      - hey
      - what_kind_of_packages_do_you
      - gear_sahara_trip_includes_later
      - uh_what_s_available
      - i_am_looking_for_something_cheap
      - hello_how_are_you
      - hi_there
      - hello
      - i_m_looking_for_a_crazy
    triggers:
      - hello_how_are_you
      - hi_there
      - what_trips_do_you_have
      - what_kind_of_packages_do_you
      - what_vacations_do_you_have
      - i_am_looking_for_something_cheap
      - good_morning_what_can_i_do
      - hello_welcome_how_can_i_help
      - there_are_three_trips_the_sahara
      - hi_how_can_i_help
      - we_have_three_packages_the_sahara
      - i_understand
      - okay_i_see
      - hi_there_how_can_i_help
      - great_let_me_help_you_with
      - sure_no_problem
      - right_now_we_offer_the_sahara
      - that_is_three_thousand_dollars_so
      - that_includes_flights_the_camel_caravan_2
    words:
      - hello
      - hi
      - vacations
      - hey
      - adventurous
      - something
      - good
      - kind
      - student
      - available
      - morning
      - offer
      - want
      - crazy
      - anything
      - haven't
      - small
      - sure
      - money
      - pretty
      - don't
      - love
      - stuff
  london:
    actions:
      - you_travel_on_your_own_with
      - there_is_museums_a_west_end
      - it_goes_to_central_london_in
      - central_london_in_england
      - there_is_museums_a_west_end_2
      - it_lasts_five_nights
      - flights_a_central_hotel_and_one
      - the_price_is_twelve_hundred_dollars
      - it_goes_to_central_london_in_2
      - it_comes_with_flights_a_central
      - it_costs_twelve_hundred_dollars
      - twelve_hundred_dollars_in_total
      - that_includes_flights_a_central_hotel
      - that_is_five_nights
      - you_can_enjoy_museums_a_west
      - it_is_you_travel_on_your
      - the_trip_is_five_nights
      - it_lasts_five_nights_just_so
      - how_much_is_the_city_break
      - that_is_twelve_hundred_dollars_which
      - the_highlights_are_museums_a_west
      - what_do_i_get_with_the
      - and_the_length_of_that_one
      - the_london_trip_takes_you_to
      - the_london_trip_goes_to_central
      - that_is_central_london_in_england
      - what_activities_are_there_on_the
    triggers:
      - how_much_is_the_city_break
      - you_travel_on_your_own_with
      - there_is_museums_a_west_end
      - the_london_trip_goes_to_central
      - the_london_trip_takes_you_to
      - it_goes_to_central_london_in
      - central_london_in_england
      - it_lasts_five_nights
      - the_price_is_twelve_hundred_dollars
      - the_highlights_are_museums_a_west
      - there_is_museums_a_west_end_2
      - it_goes_to_central_london_in_2
      - flights_a_central_hotel_and_one
      - it_costs_twelve_hundred_dollars
      - that_is_central_london_in_england
      - that_includes_flights_a_central_hotel
      - it_comes_with_flights_a_central
      - twelve_hundred_dollars_in_total
      - that_is_five_nights
      - it_is_you_travel_on_your
      - you_can_enjoy_museums_a_west
      - that_is_twelve_hundred_dollars_which
      - the_trip_is_five_nights
      - it_lasts_five_nights_just_so
    words:
      - london
      - city
      - break
      - survival
  antarctica:
    actions:
      - it_is_about_a_hundred_passengers
      - the_antarctic_peninsula_sailing_from_ushuaia
      - penguin_watching_kayaking_among_icebergs_and
      - that_is_eight_thousand_dollars
      - your_cabin_all_meals_and_the
      - ten_days
      - you_would_be_in_the_antarctic
      - the_highlights_are_penguin_watching_kayaking
      - you_can_enjoy_penguin_watching_kayaking
      - it_is_about_a_hundred_passengers_2
      - you_get_your_cabin_all_meals
      - that_is_the_antarctic_peninsula_sailing
      - it_costs_eight_thousand_dollars
      - eight_thousand_dollars_in_total
      - that_is_ten_days_just_so
      - the_trip_is_ten_days
      - are_penguin_watching_kayaking_among_icebergs
      - the_price_is_eight_thousand_dollars
      - the_antarctic_cruise_goes_to_the
      - sure_the_antarctic_cruise_visits_the
      - how_long_is_that_one
      - five_nights
      - what_about_the_boat_cruise_to
    triggers:
      - what_about_the_boat_cruise_to
      - it_is_about_a_hundred_passengers
      - the_antarctic_peninsula_sailing_from_ushuaia
      - penguin_watching_kayaking_among_icebergs_and
      - sure_the_antarctic_cruise_visits_the
      - that_is_eight_thousand_dollars
      - your_cabin_all_meals_and_the
      - ten_days
      - five_nights
      - the_antarctic_cruise_goes_to_the
      - you_would_be_in_the_antarctic
      - the_highlights_are_penguin_watching_kayaking
      - it_is_about_a_hundred_passengers_2
      - you_can_enjoy_penguin_watching_kayaking
      - that_is_the_antarctic_peninsula_sailing
      - you_get_your_cabin_all_meals
      - it_costs_eight_thousand_dollars
      - eight_thousand_dollars_in_total
      - that_is_ten_days_just_so
      - the_trip_is_ten_days
      - are_penguin_watching_kayaking_among_icebergs
      - the_price_is_eight_thousand_dollars
    words:
      - antarctica
      - cruise
      - boat
      - all
      - icebergs
rules:
  - rule: IF customer thanks_for_your_help THEN say bye_have_a_nice_day
    support: 13
    probability: 0.3714
    alternatives:
      thank_you_for_coming_have_a: 0.3143
      thanks_for_stopping_by: 0.3143
    source: compiled
    evidence:
      - travel-agent-0-000003#8
      - travel-agent-0-000008#9
      - travel-agent-0-000009#8
  - rule: IF customer bye THEN say thank_you_for_coming_have_a
    support: 15
    probability: 0.375
    alternatives:
      thanks_for_stopping_by: 0.375
      bye_have_a_nice_day: 0.25
    source: compiled
    evidence:
      - travel-agent-0-000001#39
      - travel-agent-0-000006#6
      - travel-agent-0-000011#9
  - rule: IF customer thanks_bye THEN say thank_you_for_coming_have_a
    support: 14
    probability: 0.3784
    alternatives:
      bye_have_a_nice_day: 0.3514
      thanks_for_stopping_by: 0.2703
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
  - rule: IF customer oh_nice, topic thanks THEN say okay_that_s_a_great_choice
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000004#14
      - travel-agent-0-000017#5
      - travel-agent-0-000067#11
  - rule: IF customer oh_nice, topic hello THEN say great_let_me_help_you_with
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000019#4
      - travel-agent-0-000059#0
      - travel-agent-0-000089#5
  - rule: IF customer oh_nice, topic london THEN say do_you_have_any_other_questions
    support: 4
    probability: 0.5
    alternatives:
      is_there_anything_else_you_would: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000001#34
      - travel-agent-0-000001#35
      - travel-agent-0-000021#4
  - rule: IF customer hey THEN say good_morning_what_can_i_do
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
  - rule: IF customer hey, topic thanks THEN say of_course_here_is_a_brochure
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000128#10
      - travel-agent-0-000139#9
      - travel-agent-0-000179#31
  - rule: IF customer hey, topic desert THEN say the_sahara_desert_trip_goes_to
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000031#2
      - travel-agent-0-000096#3
  - rule: IF customer hi THEN say hi_how_can_i_help
    support: 7
    probability: 0.3333
    alternatives:
      hello_welcome_how_can_i_help: 0.2857
      hi_there_how_can_i_help: 0.2381
      good_morning_what_can_i_do: 0.1429
    source: compiled
    evidence:
      - travel-agent-0-000003#0
      - travel-agent-0-000017#0
      - travel-agent-0-000018#0
  - rule: IF customer hello THEN say hi_there_how_can_i_help
    support: 7
    probability: 0.3182
    alternatives:
      good_morning_what_can_i_do: 0.2273
      hello_welcome_how_can_i_help: 0.2273
      hi_how_can_i_help: 0.1364
    source: compiled
    evidence:
      - travel-agent-0-000012#14
      - travel-agent-0-000023#0
      - travel-agent-0-000025#0
  - rule: IF customer hello, topic antarctica THEN say five_nights
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000012#14
      - travel-agent-0-000092#3
      - travel-agent-0-000093#12
  - rule: IF customer how_long_is_that_trip THEN say that_is_fourteen_nights_if_that
    support: 3
    probability: 0.1364
    alternatives:
      the_trip_is_fourteen_nights: 0.1364
    source: compiled
    evidence:
      - travel-agent-0-000001#27
      - travel-agent-0-000001#29
      - travel-agent-0-000013#3
  - rule: IF customer how_long_is_that_trip, topic thanks THEN say sure_come_back_any_time
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000043#10
      - travel-agent-0-000179#8
  - rule: IF customer how_long_is_that_trip, topic london THEN say it_lasts_five_nights_just_so
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000033#3
      - travel-agent-0-000056#14
      - travel-agent-0-000074#13
  - rule: IF customer how_long_is_that_trip, topic antarctica THEN say ten_days
    support: 2
    probability: 0.3333
    alternatives:
      that_is_ten_days_just_so: 0.3333
      the_trip_is_ten_days: 0.3333
    source: compiled
    evidence:
      - travel-agent-0-000013#3
      - travel-agent-0-000022#12
      - travel-agent-0-000095#1
  - rule: IF customer thank_you_goodbye THEN say thanks_for_stopping_by
    support: 9
    probability: 0.4091
    alternatives:
      bye_have_a_nice_day: 0.3182
      thank_you_for_coming_have_a: 0.2727
    source: compiled
    evidence:
      - travel-agent-0-000002#0
      - travel-agent-0-000004#15
      - travel-agent-0-000026#11
  - rule: IF customer what_comes_with_that_one THEN say that_includes_flights_a_central_hotel
    support: 4
    probability: 0.2857
    alternatives:
      that_includes_flights_the_camel_caravan: 0.2143
      that_includes_flights_the_camel_caravan_2: 0.2143
      it_comes_with_flights_a_central: 0.1429
    source: compiled
    evidence:
      - travel-agent-0-000008#6
      - travel-agent-0-000016#7
      - travel-agent-0-000021#9
  - rule: IF customer what_comes_with_that_one, topic desert THEN say that_includes_flights_the_camel_caravan
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000008#6
      - travel-agent-0-000016#7
      - travel-agent-0-000040#21
  - rule: IF customer what_comes_with_that_one, topic hello THEN say that_includes_flights_the_camel_caravan_2
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000100#4
      - travel-agent-0-000102#4
      - travel-agent-0-000146#4
  - rule: IF customer hello_how_are_you THEN say good_morning_what_can_i_do
    support: 10
    probability: 0.5
    alternatives:
      hello_welcome_how_can_i_help: 0.3
      hi_there_how_can_i_help: 0.2
    source: compiled
    evidence:
      - travel-agent-0-000019#0
      - travel-agent-0-000028#0
      - travel-agent-0-000037#0
  - rule: IF customer uh_what_s_available THEN say there_are_three_trips_the_sahara
    support: 9
    probability: 0.5
    alternatives:
      we_have_three_packages_the_sahara: 0.2778
      right_now_we_offer_the_sahara: 0.2222
    source: compiled
    evidence:
      - travel-agent-0-000005#2
      - travel-agent-0-000016#1
      - travel-agent-0-000019#2
  - rule: IF customer hi_there THEN say hi_how_can_i_help
    support: 6
    probability: 0.3
    alternatives:
      hello_welcome_how_can_i_help: 0.25
      hi_there_how_can_i_help: 0.25
      good_morning_what_can_i_do: 0.2
    source: compiled
    evidence:
      - travel-agent-0-000020#0
      - travel-agent-0-000024#0
      - travel-agent-0-000034#0
  - rule: IF customer what_activities_are_there_on_that THEN say the_highlights_are_museums_a_west
    support: 6
    probability: 0.375
    alternatives:
      camel_trekking_sandboarding_and_stargazing: 0.25
      there_is_museums_a_west_end: 0.125
      there_is_museums_a_west_end_3: 0.125
    source: compiled
    evidence:
      - travel-agent-0-000002#4
      - travel-agent-0-000016#10
      - travel-agent-0-000019#8
  - rule: IF customer what_activities_are_there_on_that, topic desert THEN say camel_trekking_sandboarding_and_stargazing
    support: 4
    probability: 0.6667
    alternatives:
      you_can_enjoy_camel_trekking_sandboarding_2: 0.3333
    source: compiled
    evidence:
      - travel-agent-0-000016#10
      - travel-agent-0-000038#4
      - travel-agent-0-000066#13
  - rule: IF customer good_morning THEN say hello_welcome_how_can_i_help
    support: 7
    probability: 0.35
    alternatives:
      hi_how_can_i_help: 0.35
      good_morning_what_can_i_do: 0.15
      hi_there_how_can_i_help: 0.15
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
      great_choice_i_ll_book_it: 0.2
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
  - rule: IF customer right, topic desert THEN say anything_else
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000001#13
      - travel-agent-0-000044#5
      - travel-agent-0-000136#5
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
  - rule: IF customer uh_huh, topic hello THEN say okay_i_see
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000008#0
      - travel-agent-0-000011#6
      - travel-agent-0-000031#1
  - rule: IF customer uh_huh, topic antarctica THEN say anything_else
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000018#12
      - travel-agent-0-000088#4
      - travel-agent-0-000104#8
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
  - rule: IF customer i_see, topic desert THEN say anything_else
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000026#6
      - travel-agent-0-000029#10
      - travel-agent-0-000032#6
  - rule: IF customer okay_and_how_long_is_the THEN say that_is_ten_days
    support: 4
    probability: 0.3333
    alternatives:
      fourteen_nights: 0.1667
      it_lasts_fourteen_nights_just_so: 0.1667
      ten_days: 0.1667
    source: compiled
    evidence:
      - travel-agent-0-000006#4
      - travel-agent-0-000015#8
      - travel-agent-0-000024#11
  - rule: IF customer okay_and_how_long_is_the, topic desert THEN say fourteen_nights
    support: 2
    probability: 0.3333
    alternatives:
      it_lasts_fourteen_nights_just_so: 0.3333
      that_is_fourteen_nights: 0.3333
    source: compiled
    evidence:
      - travel-agent-0-000024#11
      - travel-agent-0-000069#3
      - travel-agent-0-000078#28
  - rule: IF customer who_would_i_be_with_on THEN say a_group_of_eight_travelers_with
    support: 5
    probability: 0.3571
    alternatives:
      it_is_about_a_hundred_passengers: 0.2857
      it_is_about_a_hundred_passengers_2: 0.2143
      you_will_be_with_a_group: 0.1429
    source: compiled
    evidence:
      - travel-agent-0-000001#11
      - travel-agent-0-000001#23
      - travel-agent-0-000019#5
  - rule: IF customer who_would_i_be_with_on, topic antarctica THEN say it_is_about_a_hundred_passengers
    support: 4
    probability: 0.5714
    alternatives:
      it_is_about_a_hundred_passengers_2: 0.4286
    source: compiled
    evidence:
      - travel-agent-0-000019#5
      - travel-agent-0-000023#3
      - travel-agent-0-000028#3
  - rule: IF customer what_do_i_get_with_that THEN say flights_the_camel_caravan_tent_camps
    support: 3
    probability: 0.3
    alternatives:
      you_get_flights_a_central_hotel: 0.3
      it_comes_with_flights_a_central: 0.2
      your_cabin_all_meals_and_the: 0.2
    source: compiled
    evidence:
      - travel-agent-0-000001#24
      - travel-agent-0-000002#1
      - travel-agent-0-000004#6
  - rule: IF customer what_do_i_get_with_that, topic london THEN say it_comes_with_flights_a_central
    support: 2
    probability: 0.5
    alternatives:
      you_get_flights_a_central_hotel: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000040#16
      - travel-agent-0-000139#7
      - travel-agent-0-000144#9
  - rule: IF customer what_do_i_get_with_that, topic antarctica THEN say your_cabin_all_meals_and_the
    support: 2
    probability: 1.0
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
      that_is_fourteen_nights_if_that: 0.25
      the_trip_is_five_nights: 0.25
    source: compiled
    evidence:
      - travel-agent-0-000023#6
      - travel-agent-0-000037#11
      - travel-agent-0-000040#5
  - rule: IF customer and_the_length_of_that_one, topic desert THEN say that_is_fourteen_nights_if_that
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000037#11
      - travel-agent-0-000056#3
      - travel-agent-0-000094#5
  - rule: IF customer i_want_something_really_adventurous THEN say i_understand
    support: 3
    probability: 0.3
    alternatives:
      sure_no_problem: 0.3
      great_let_me_help_you_with: 0.2
      okay_i_see: 0.2
    source: compiled
    evidence:
      - travel-agent-0-000004#2
      - travel-agent-0-000012#0
      - travel-agent-0-000017#1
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
  - rule: IF customer how_many_nights_is_that_trip, topic london THEN say it_lasts_five_nights
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000019#12
      - travel-agent-0-000047#5
      - travel-agent-0-000111#18
  - rule: IF customer who_else_goes_on_that_one THEN say a_group_of_eight_travelers_with
    support: 5
    probability: 0.3333
    alternatives:
      you_travel_on_your_own_with: 0.3333
      you_will_be_with_you_travel: 0.2
      it_is_about_a_hundred_passengers: 0.1333
    source: compiled
    evidence:
      - travel-agent-0-000002#9
      - travel-agent-0-000010#2
      - travel-agent-0-000024#9
  - rule: IF customer who_else_goes_on_that_one, topic london THEN say you_travel_on_your_own_with
    support: 5
    probability: 0.7143
    alternatives:
      you_will_be_with_you_travel: 0.2857
    source: compiled
    evidence:
      - travel-agent-0-000010#2
      - travel-agent-0-000024#9
      - travel-agent-0-000038#5
  - rule: IF customer who_else_goes_on_that_one, topic antarctica THEN say it_is_about_a_hundred_passengers
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000002#9
      - travel-agent-0-000078#17
      - travel-agent-0-000176#6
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
  - rule: IF customer what_is_included_in_that_one THEN say it_comes_with_flights_the_camel
    support: 3
    probability: 0.2308
    alternatives:
      it_costs_eight_thousand_dollars: 0.1538
      that_includes_flights_a_central_hotel: 0.1538
      you_get_your_cabin_all_meals: 0.1538
    source: compiled
    evidence:
      - travel-agent-0-000002#5
      - travel-agent-0-000007#1
      - travel-agent-0-000018#11
  - rule: IF customer what_is_included_in_that_one, topic london THEN say that_includes_flights_a_central_hotel
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000002#5
      - travel-agent-0-000180#8
      - travel-agent-0-000191#5
  - rule: IF customer what_is_included_in_that_one, topic antarctica THEN say it_costs_eight_thousand_dollars
    support: 2
    probability: 0.3333
    alternatives:
      you_get_your_cabin_all_meals: 0.3333
      your_cabin_all_meals_and_the: 0.3333
    source: compiled
    evidence:
      - travel-agent-0-000018#11
      - travel-agent-0-000075#4
      - travel-agent-0-000088#7
  - rule: IF customer what_trips_do_you_have THEN say we_have_three_packages_the_sahara
    support: 9
    probability: 0.4286
    alternatives:
      right_now_we_offer_the_sahara: 0.3333
      there_are_three_trips_the_sahara: 0.2381
    source: compiled
    evidence:
      - travel-agent-0-000001#2
      - travel-agent-0-000006#1
      - travel-agent-0-000009#2
  - rule: IF customer what_kind_of_packages_do_you THEN say there_are_three_trips_the_sahara
    support: 8
    probability: 0.4444
    alternatives:
      we_have_three_packages_the_sahara: 0.3333
      right_now_we_offer_the_sahara: 0.2222
    source: compiled
    evidence:
      - travel-agent-0-000007#2
      - travel-agent-0-000012#2
      - travel-agent-0-000054#2
  - rule: IF customer what_is_there_to_do_on THEN say there_is_museums_a_west_end
    support: 4
    probability: 0.4
    alternatives:
      camel_trekking_sandboarding_and_stargazing: 0.2
      penguin_watching_kayaking_among_icebergs_and: 0.2
      there_is_museums_a_west_end_3: 0.2
    source: compiled
    evidence:
      - travel-agent-0-000015#5
      - travel-agent-0-000042#6
      - travel-agent-0-000050#2
  - rule: IF customer what_is_there_to_do_on, topic desert THEN say camel_trekking_sandboarding_and_stargazing
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000072#7
      - travel-agent-0-000102#5
      - travel-agent-0-000116#10
  - rule: IF customer what_is_there_to_do_on, topic antarctica THEN say penguin_watching_kayaking_among_icebergs_and
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000102#9
      - travel-agent-0-000121#7
      - travel-agent-0-000161#4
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
  - rule: IF customer i_haven_t_decided_anything_yet THEN say great_let_me_help_you_with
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
  - rule: IF customer where_exactly_is_that THEN say that_is_the_sahara_desert_in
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
  - rule: IF customer where_exactly_is_that, topic london THEN say central_london_in_england
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000111#13
      - travel-agent-0-000120#25
      - travel-agent-0-000136#2
  - rule: IF customer where_exactly_is_that, topic antarctica THEN say you_would_be_in_the_antarctic
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000021#10
      - travel-agent-0-000023#7
      - travel-agent-0-000146#6
  - rule: IF customer can_you_tell_me_more_about THEN say the_sahara_desert_trip_takes_you
    support: 6
    probability: 0.4286
    alternatives:
      sure_the_sahara_desert_trip_visits: 0.2143
      the_london_trip_goes_to_central: 0.2143
      the_sahara_desert_trip_goes_to: 0.1429
    source: compiled
    evidence:
      - travel-agent-0-000002#6
      - travel-agent-0-000011#3
      - travel-agent-0-000013#1
  - rule: IF customer can_you_tell_me_more_about, topic london THEN say the_london_trip_goes_to_central
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000026#8
      - travel-agent-0-000060#4
      - travel-agent-0-000062#9
  - rule: IF customer hmm_okay THEN say do_you_have_any_other_questions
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
  - rule: IF customer hmm_okay, topic london THEN say anything_else
    support: 3
    probability: 0.375
    alternatives:
      do_you_have_any_other_questions: 0.375
      is_there_anything_else_you_would: 0.25
    source: compiled
    evidence:
      - travel-agent-0-000014#5
      - travel-agent-0-000046#4
      - travel-agent-0-000051#7
  - rule: IF customer hmm_okay, topic antarctica THEN say is_there_anything_else_you_would
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000078#2
      - travel-agent-0-000078#5
      - travel-agent-0-000095#2
  - rule: IF customer i_m_looking_for_a_crazy THEN say okay_i_see
    support: 6
    probability: 0.4286
    alternatives:
      i_understand: 0.2857
      great_let_me_help_you_with: 0.1429
      sure_no_problem: 0.1429
    source: compiled
    evidence:
      - travel-agent-0-000025#1
      - travel-agent-0-000027#1
      - travel-agent-0-000040#1
  - rule: IF customer will_there_be_other_people_on THEN say it_is_about_a_hundred_passengers
    support: 5
    probability: 0.3846
    alternatives:
      you_travel_on_your_own_with: 0.3846
      you_will_be_with_a_group: 0.2308
    source: compiled
    evidence:
      - travel-agent-0-000000#4
      - travel-agent-0-000022#11
      - travel-agent-0-000023#15
  - rule: IF customer will_there_be_other_people_on, topic desert THEN say you_will_be_with_a_group
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000082#3
      - travel-agent-0-000090#11
      - travel-agent-0-000164#3
  - rule: IF customer will_there_be_other_people_on, topic london THEN say you_travel_on_your_own_with
    support: 5
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000056#19
      - travel-agent-0-000117#2
      - travel-agent-0-000140#8
  - rule: IF customer what_is_the_price_of_that THEN say that_is_three_thousand_dollars_which
    support: 4
    probability: 0.3333
    alternatives:
      that_is_three_thousand_dollars_so: 0.25
      the_price_is_twelve_hundred_dollars: 0.25
      that_is_twelve_hundred_dollars_which: 0.1667
    source: compiled
    evidence:
      - travel-agent-0-000010#4
      - travel-agent-0-000022#8
      - travel-agent-0-000024#10
  - rule: IF customer what_is_the_price_of_that, topic hello THEN say that_is_three_thousand_dollars_so
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000024#10
      - travel-agent-0-000055#11
      - travel-agent-0-000097#5
  - rule: IF customer what_is_the_price_of_that, topic london THEN say the_price_is_twelve_hundred_dollars
    support: 3
    probability: 0.6
    alternatives:
      that_is_twelve_hundred_dollars_which: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000010#4
      - travel-agent-0-000050#6
      - travel-agent-0-000142#6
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
  - rule: IF customer does_that_trip_include_meals THEN say your_cabin_all_meals_and_the
    support: 4
    probability: 0.2667
    alternatives:
      you_get_your_cabin_all_meals: 0.2
      flights_a_central_hotel_and_one: 0.1333
      it_comes_with_flights_the_camel: 0.1333
    source: compiled
    evidence:
      - travel-agent-0-000001#26
      - travel-agent-0-000013#2
      - travel-agent-0-000040#24
  - rule: IF customer does_that_trip_include_meals, topic desert THEN say it_comes_with_flights_the_camel
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000001#26
      - travel-agent-0-000142#12
      - travel-agent-0-000173#10
  - rule: IF customer does_that_trip_include_meals, topic london THEN say flights_a_central_hotel_and_one
    support: 2
    probability: 0.5
    alternatives:
      you_get_flights_a_central_hotel: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000055#7
      - travel-agent-0-000056#12
      - travel-agent-0-000072#5
  - rule: IF customer my_budget_is_pretty_small THEN say great_let_me_help_you_with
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
      it_goes_to_central_london_in: 0.1818
      that_is_central_london_in_england_2: 0.1818
    source: compiled
    evidence:
      - travel-agent-0-000024#1
      - travel-agent-0-000025#3
      - travel-agent-0-000038#3
  - rule: IF customer so_where_is_that_one, topic london THEN say it_goes_to_central_london_in
    support: 2
    probability: 0.5
    alternatives:
      that_is_central_london_in_england_2: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000025#3
      - travel-agent-0-000038#7
      - travel-agent-0-000040#12
  - rule: IF customer so_where_is_that_one, topic antarctica THEN say the_antarctic_peninsula_sailing_from_ushuaia
    support: 3
    probability: 1.0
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
  - rule: IF customer okay, topic desert THEN say do_you_have_any_other_questions
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000016#5
      - travel-agent-0-000046#6
      - travel-agent-0-000182#6
  - rule: IF customer what_vacations_do_you_have THEN say there_are_three_trips_the_sahara
    support: 8
    probability: 0.4706
    alternatives:
      we_have_three_packages_the_sahara: 0.2941
      right_now_we_offer_the_sahara: 0.2353
    source: compiled
    evidence:
      - travel-agent-0-000000#2
      - travel-agent-0-000021#2
      - travel-agent-0-000033#1
  - rule: IF customer what_can_i_do_on_that THEN say penguin_watching_kayaking_among_icebergs_and
    support: 3
    probability: 0.2727
    alternatives:
      are_penguin_watching_kayaking_among_icebergs: 0.1818
      there_is_museums_a_west_end_2: 0.1818
      you_can_enjoy_camel_trekking_sandboarding_3: 0.1818
    source: compiled
    evidence:
      - travel-agent-0-000012#11
      - travel-agent-0-000015#13
      - travel-agent-0-000018#8
  - rule: IF customer what_can_i_do_on_that, topic desert THEN say you_can_enjoy_camel_trekking_sandboarding_3
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000012#11
      - travel-agent-0-000051#12
      - travel-agent-0-000114#14
  - rule: IF customer what_can_i_do_on_that, topic london THEN say there_is_museums_a_west_end_2
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000053#12
      - travel-agent-0-000096#9
      - travel-agent-0-000120#29
  - rule: IF customer so_what_would_i_do_on THEN say there_is_museums_a_west_end
    support: 5
    probability: 0.4545
    alternatives:
      penguin_watching_kayaking_among_icebergs_and: 0.1818
      you_can_enjoy_camel_trekking_sandboarding_2: 0.1818
      you_can_enjoy_penguin_watching_kayaking: 0.1818
    source: compiled
    evidence:
      - travel-agent-0-000022#4
      - travel-agent-0-000024#4
      - travel-agent-0-000034#4
  - rule: IF customer so_what_would_i_do_on, topic desert THEN say you_can_enjoy_camel_trekking_sandboarding_2
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000037#15
      - travel-agent-0-000078#23
      - travel-agent-0-000111#7
  - rule: IF customer so_what_would_i_do_on, topic antarctica THEN say penguin_watching_kayaking_among_icebergs_and
    support: 2
    probability: 0.5
    alternatives:
      you_can_enjoy_penguin_watching_kayaking: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000022#4
      - travel-agent-0-000095#5
      - travel-agent-0-000115#10
  - rule: IF customer i_d_like_to_book_the THEN say wonderful_let_s_get_you_booked
    support: 7
    probability: 0.4375
    alternatives:
      great_choice_i_ll_book_it: 0.3125
      okay_that_s_a_great_choice: 0.25
    source: compiled
    evidence:
      - travel-agent-0-000002#10
      - travel-agent-0-000019#17
      - travel-agent-0-000031#7
  - rule: IF customer i_m_interested_in_the_desert THEN say sure_the_sahara_desert_trip_visits
    support: 7
    probability: 0.5385
    alternatives:
      the_sahara_desert_trip_goes_to: 0.3077
      the_antarctic_cruise_goes_to_the: 0.1538
    source: compiled
    evidence:
      - travel-agent-0-000009#5
      - travel-agent-0-000015#2
      - travel-agent-0-000022#15
  - rule: IF customer i_m_interested_in_the_desert, topic antarctica THEN say the_antarctic_cruise_goes_to_the
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000009#5
      - travel-agent-0-000126#2
      - travel-agent-0-000153#3
  - rule: IF customer uh_where_would_that_trip_take THEN say you_would_be_in_the_antarctic
    support: 3
    probability: 0.6
    alternatives:
      that_is_central_london_in_england_2: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000040#23
      - travel-agent-0-000051#5
      - travel-agent-0-000060#6
  - rule: IF customer uh_where_would_that_trip_take, topic london THEN say that_is_central_london_in_england_2
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000051#5
      - travel-agent-0-000112#7
      - travel-agent-0-000120#27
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
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000015#3
      - travel-agent-0-000018#3
      - travel-agent-0-000067#3
  - rule: IF customer um_how_long_would_the_trip, topic london THEN say it_lasts_five_nights
    support: 2
    probability: 0.5
    alternatives:
      that_is_five_nights: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000002#2
      - travel-agent-0-000053#8
      - travel-agent-0-000126#6
  - rule: IF customer let_s_book_the_sahara THEN say great_choice_i_ll_book_it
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
  - rule: IF customer will_there_be_other_people_on_2 THEN say a_group_of_eight_travelers_with
    support: 5
    probability: 0.5556
    alternatives:
      you_travel_on_your_own_with: 0.4444
    source: compiled
    evidence:
      - travel-agent-0-000001#4
      - travel-agent-0-000033#4
      - travel-agent-0-000087#5
  - rule: IF customer will_there_be_other_people_on_2, topic london THEN say you_travel_on_your_own_with
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000112#8
      - travel-agent-0-000142#2
      - travel-agent-0-000155#6
  - rule: IF customer so_uh_what_does_that_trip THEN say it_costs_twelve_hundred_dollars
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
  - rule: IF customer so_uh_what_does_that_trip, topic desert THEN say that_is_three_thousand_dollars
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000001#28
      - travel-agent-0-000066#10
      - travel-agent-0-000111#8
  - rule: IF customer so_uh_what_does_that_trip, topic antarctica THEN say that_is_eight_thousand_dollars
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000089#8
      - travel-agent-0-000094#12
  - rule: IF customer what_can_i_do_on_the THEN say the_highlights_are_penguin_watching_kayaking
    support: 3
    probability: 0.4286
    alternatives:
      there_is_camel_trekking_sandboarding_and: 0.2857
      there_is_museums_a_west_end_2: 0.2857
    source: compiled
    evidence:
      - travel-agent-0-000001#36
      - travel-agent-0-000008#5
      - travel-agent-0-000029#11
  - rule: IF customer what_can_i_do_on_the, topic desert THEN say there_is_camel_trekking_sandboarding_and
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000008#5
      - travel-agent-0-000029#11
      - travel-agent-0-000152#1
  - rule: IF customer what_can_i_do_on_the, topic london THEN say there_is_museums_a_west_end_2
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000001#36
      - travel-agent-0-000122#3
      - travel-agent-0-000157#3
  - rule: IF customer tell_me_about_the_antarctic_cruise THEN say the_antarctic_cruise_goes_to_the
    support: 3
    probability: 0.5
    alternatives:
      the_antarctic_cruise_takes_you_to: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000006#5
      - travel-agent-0-000017#3
      - travel-agent-0-000023#2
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
  - rule: IF customer and_the_length_of_the_trip, topic desert THEN say it_lasts_fourteen_nights
    support: 2
    probability: 0.3333
    alternatives:
      that_is_fourteen_nights: 0.3333
      the_trip_is_fourteen_nights: 0.3333
    source: compiled
    evidence:
      - travel-agent-0-000008#7
      - travel-agent-0-000060#8
      - travel-agent-0-000072#12
  - rule: IF customer i_ll_think_about_it THEN say no_problem_take_your_time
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
  - rule: IF customer i_m_a_student_so_i THEN say okay_i_see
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
  - rule: IF customer how_much_is_that THEN say it_costs_three_thousand_dollars
    support: 2
    probability: 0.5
    alternatives:
      that_is_three_thousand_dollars_so: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000022#16
      - travel-agent-0-000040#19
      - travel-agent-0-000049#6
  - rule: IF customer how_much_is_that, topic hello THEN say that_is_three_thousand_dollars_so
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000114#10
      - travel-agent-0-000137#8
  - rule: IF customer what_is_included_in_the_london THEN say flights_a_central_hotel_and_one
    support: 2
    probability: 0.3333
    alternatives:
      you_get_flights_a_central_hotel: 0.3333
      your_cabin_all_meals_and_the: 0.3333
    source: compiled
    evidence:
      - travel-agent-0-000023#19
      - travel-agent-0-000030#3
      - travel-agent-0-000064#2
  - rule: IF customer what_is_included_in_the_london, topic antarctica THEN say your_cabin_all_meals_and_the
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000104#4
      - travel-agent-0-000108#2
      - travel-agent-0-000117#4
  - rule: IF customer so_um_the_sahara_desert_what THEN say the_sahara_desert_trip_takes_you
    support: 6
    probability: 0.5455
    alternatives:
      the_sahara_desert_trip_goes_to: 0.4545
    source: compiled
    evidence:
      - travel-agent-0-000001#8
      - travel-agent-0-000009#3
      - travel-agent-0-000021#13
  - rule: IF customer so_um_the_sahara_desert_what, topic desert THEN say the_sahara_desert_trip_goes_to
    support: 5
    probability: 0.5
    alternatives:
      the_sahara_desert_trip_takes_you: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000001#8
      - travel-agent-0-000009#3
      - travel-agent-0-000021#13
  - rule: IF customer what_about_the_boat_cruise_to THEN say the_antarctic_cruise_takes_you_to
    support: 4
    probability: 0.4444
    alternatives:
      sure_the_antarctic_cruise_visits_the: 0.3333
      the_antarctic_peninsula_sailing_from_ushuaia: 0.2222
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
  - rule: IF customer uh_where_would_this_package_take THEN say it_goes_to_central_london_in
    support: 4
    probability: 0.6667
    alternatives:
      that_is_the_antarctic_peninsula_sailing: 0.3333
    source: compiled
    evidence:
      - travel-agent-0-000012#9
      - travel-agent-0-000023#14
      - travel-agent-0-000026#9
  - rule: IF customer uh_where_would_this_package_take, topic antarctica THEN say that_is_the_antarctic_peninsula_sailing
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000023#14
      - travel-agent-0-000141#7
      - travel-agent-0-000188#3
  - rule: IF customer is_it_a_group_trip THEN say a_group_of_eight_travelers_with
    support: 3
    probability: 0.3333
    alternatives:
      it_is_about_a_hundred_passengers: 0.3333
      you_travel_on_your_own_with: 0.3333
    source: compiled
    evidence:
      - travel-agent-0-000002#3
      - travel-agent-0-000016#4
      - travel-agent-0-000034#3
  - rule: IF customer is_it_a_group_trip, topic london THEN say you_travel_on_your_own_with
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000002#3
      - travel-agent-0-000034#3
      - travel-agent-0-000173#8
  - rule: IF customer is_it_a_group_trip, topic antarctica THEN say it_is_about_a_hundred_passengers
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000095#4
      - travel-agent-0-000117#8
      - travel-agent-0-000172#3
  - rule: IF customer okay_how_much_is_the_trip THEN say it_costs_twelve_hundred_dollars
    support: 3
    probability: 0.3333
    alternatives:
      that_is_three_thousand_dollars_so: 0.2222
      that_is_twelve_hundred_dollars_which: 0.2222
      three_thousand_dollars_in_total_which: 0.2222
    source: compiled
    evidence:
      - travel-agent-0-000001#18
      - travel-agent-0-000001#19
      - travel-agent-0-000053#5
  - rule: IF customer okay_how_much_is_the_trip, topic thanks THEN say three_thousand_dollars_in_total_which
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000001#19
      - travel-agent-0-000176#3
  - rule: IF customer okay_how_much_is_the_trip, topic hello THEN say that_is_three_thousand_dollars_so
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000001#18
      - travel-agent-0-000162#5
  - rule: IF customer who_else_goes_on_the_trip THEN say you_travel_on_your_own_with
    support: 3
    probability: 0.2727
    alternatives:
      a_group_of_eight_travelers_with: 0.1818
      it_is_about_a_hundred_passengers: 0.1818
      it_is_you_travel_on_your: 0.1818
    source: compiled
    evidence:
      - travel-agent-0-000000#7
      - travel-agent-0-000015#4
      - travel-agent-0-000035#4
  - rule: IF customer who_else_goes_on_the_trip, topic desert THEN say a_group_of_eight_travelers_with
    support: 2
    probability: 0.5
    alternatives:
      you_will_be_with_a_group: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000049#4
      - travel-agent-0-000051#14
      - travel-agent-0-000055#12
  - rule: IF customer who_else_goes_on_the_trip, topic antarctica THEN say it_is_about_a_hundred_passengers
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000035#4
      - travel-agent-0-000049#3
  - rule: IF customer so_uh_what_does_the_trip THEN say that_is_three_thousand_dollars
    support: 3
    probability: 0.6
    alternatives:
      eight_thousand_dollars_in_total: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000010#6
      - travel-agent-0-000034#6
      - travel-agent-0-000043#8
  - rule: IF customer so_uh_what_does_the_trip, topic antarctica THEN say eight_thousand_dollars_in_total
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000043#8
      - travel-agent-0-000117#3
      - travel-agent-0-000134#8
  - rule: IF customer what_activities_are_there_on_the THEN say there_is_museums_a_west_end
    support: 4
    probability: 0.6667
    alternatives:
      you_can_enjoy_museums_a_west: 0.3333
    source: compiled
    evidence:
      - travel-agent-0-000051#6
      - travel-agent-0-000055#9
      - travel-agent-0-000076#3
  - rule: IF customer what_is_the_price_of_the THEN say it_costs_three_thousand_dollars
    support: 2
    probability: 0.25
    alternatives:
      that_is_three_thousand_dollars_so: 0.25
      that_is_three_thousand_dollars_which: 0.25
      the_price_is_eight_thousand_dollars: 0.25
    source: compiled
    evidence:
      - travel-agent-0-000012#8
      - travel-agent-0-000016#8
      - travel-agent-0-000023#9
  - rule: IF customer what_is_the_price_of_the, topic hello THEN say that_is_three_thousand_dollars_so
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000146#2
      - travel-agent-0-000176#10
  - rule: IF customer what_is_the_price_of_the, topic antarctica THEN say the_price_is_eight_thousand_dollars
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000023#9
      - travel-agent-0-000078#13
      - travel-agent-0-000125#7
  - rule: IF customer tell_me_about_the_sahara_desert THEN say sure_the_sahara_desert_trip_visits
    support: 3
    probability: 0.5
    alternatives:
      the_sahara_desert_trip_goes_to: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000001#12
      - travel-agent-0-000003#4
      - travel-agent-0-000023#18
  - rule: IF customer where_does_that_one_go THEN say it_goes_to_the_sahara_desert
    support: 2
    probability: 0.5
    alternatives:
      the_sahara_desert_in_morocco_starting: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000010#7
      - travel-agent-0-000022#13
      - travel-agent-0-000054#11
  - rule: IF customer where_does_the_trip_go THEN say that_is_central_london_in_england
    support: 3
    probability: 0.6
    alternatives:
      it_goes_to_central_london_in_2: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000043#9
      - travel-agent-0-000053#6
      - travel-agent-0-000067#10
  - rule: IF customer where_exactly_is_this_one THEN say that_is_the_antarctic_peninsula_sailing
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000001#7
      - travel-agent-0-000040#6
      - travel-agent-0-000121#3
  - rule: IF customer is_that_package_a_group_trip THEN say a_group_of_eight_travelers_with
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000007#4
      - travel-agent-0-000026#5
      - travel-agent-0-000040#8
  - rule: IF customer okay_how_much_is_it THEN say twelve_hundred_dollars_in_total
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000017#9
      - travel-agent-0-000020#6
      - travel-agent-0-000081#6
  - rule: IF customer who_would_i_be_with_on_2 THEN say a_group_of_eight_travelers_with
    support: 3
    probability: 0.3
    alternatives:
      you_travel_on_your_own_with: 0.3
      it_is_about_a_hundred_passengers: 0.2
      you_will_be_with_a_group: 0.2
    source: compiled
    evidence:
      - travel-agent-0-000001#25
      - travel-agent-0-000001#33
      - travel-agent-0-000006#2
  - rule: IF customer who_would_i_be_with_on_2, topic london THEN say you_travel_on_your_own_with
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000001#33
      - travel-agent-0-000105#4
      - travel-agent-0-000190#6
  - rule: IF customer who_would_i_be_with_on_2, topic antarctica THEN say it_is_about_a_hundred_passengers
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000026#1
      - travel-agent-0-000086#8
  - rule: IF customer will_there_be_other_people_on_3 THEN say you_travel_on_your_own_with
    support: 3
    probability: 0.6
    alternatives:
      you_will_be_with_a_group: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000015#14
      - travel-agent-0-000037#12
      - travel-agent-0-000056#7
  - rule: IF customer will_there_be_other_people_on_3, topic desert THEN say you_will_be_with_a_group
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000037#12
      - travel-agent-0-000078#19
      - travel-agent-0-000100#5
  - rule: IF customer tell_me_about_the_london_trip THEN say sure_the_london_trip_visits_central
    support: 5
    probability: 0.5
    alternatives:
      the_antarctic_cruise_takes_you_to: 0.3
      the_london_trip_goes_to_central: 0.2
    source: compiled
    evidence:
      - travel-agent-0-000042#4
      - travel-agent-0-000048#9
      - travel-agent-0-000053#2
  - rule: IF customer tell_me_about_the_london_trip, topic antarctica THEN say the_antarctic_cruise_takes_you_to
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000056#5
      - travel-agent-0-000099#3
      - travel-agent-0-000120#11
  - rule: IF customer can_you_tell_me_more_about_2 THEN say central_london_in_england
    support: 3
    probability: 0.3333
    alternatives:
      sure_the_antarctic_cruise_visits_the: 0.2222
      the_antarctic_cruise_takes_you_to: 0.2222
      the_london_trip_goes_to_central: 0.2222
    source: compiled
    evidence:
      - travel-agent-0-000025#2
      - travel-agent-0-000028#9
      - travel-agent-0-000057#4
  - rule: IF customer can_you_tell_me_more_about_2, topic antarctica THEN say sure_the_antarctic_cruise_visits_the
    support: 2
    probability: 0.5
    alternatives:
      the_antarctic_cruise_takes_you_to: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000025#2
      - travel-agent-0-000090#7
      - travel-agent-0-000135#2
  - rule: IF customer let_s_book_the_trip_to THEN say wonderful_let_s_get_you_booked
    support: 6
    probability: 0.5455
    alternatives:
      okay_that_s_a_great_choice: 0.2727
      great_choice_i_ll_book_it: 0.1818
    source: compiled
    evidence:
      - travel-agent-0-000000#8
      - travel-agent-0-000025#4
      - travel-agent-0-000028#12
  - rule: IF customer what_about_the_city_break_in THEN say sure_the_london_trip_visits_central
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000029#2
      - travel-agent-0-000036#6
      - travel-agent-0-000044#3
  - rule: IF customer i_am_looking_for_something_cheap THEN say great_let_me_help_you_with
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
      it_goes_to_the_sahara_desert: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000004#4
      - travel-agent-0-000030#6
      - travel-agent-0-000043#3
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
  - rule: IF customer how_much_does_that_cost, topic desert THEN say that_is_three_thousand_dollars
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000037#14
      - travel-agent-0-000182#12
  - rule: IF customer how_much_does_that_cost, topic london THEN say the_price_is_twelve_hundred_dollars
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000012#16
      - travel-agent-0-000051#3
      - travel-agent-0-000056#9
  - rule: IF customer so_what_would_i_do_on_2 THEN say there_is_museums_a_west_end
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000075#1
      - travel-agent-0-000126#3
      - travel-agent-0-000144#7
  - rule: IF customer tell_me_about_london THEN say sure_the_london_trip_visits_central
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000000#3
      - travel-agent-0-000006#3
      - travel-agent-0-000021#3
  - rule: IF customer i_think_i_ll_take_the THEN say okay_that_s_a_great_choice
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
      it_goes_to_the_sahara_desert: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000021#5
      - travel-agent-0-000043#11
      - travel-agent-0-000062#7
  - rule: IF customer where_does_this_package_go, topic desert THEN say it_goes_to_the_sahara_desert
    support: 2
    probability: 1.0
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
  - rule: IF customer um_how_long_would_that_one, topic london THEN say that_is_five_nights
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000103#8
      - travel-agent-0-000151#8
      - travel-agent-0-000181#17
  - rule: IF customer who_would_i_be_with_on_3 THEN say you_travel_on_your_own_with
    support: 3
    probability: 0.6
    alternatives:
      a_group_of_eight_travelers_with: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000012#7
      - travel-agent-0-000053#4
      - travel-agent-0-000058#10
  - rule: IF customer who_would_i_be_with_on_3, topic desert THEN say a_group_of_eight_travelers_with
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000012#7
      - travel-agent-0-000066#9
      - travel-agent-0-000111#3
  - rule: IF customer what_comes_with_the_trip THEN say flights_the_camel_caravan_tent_camps
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000014#4
      - travel-agent-0-000045#1
      - travel-agent-0-000046#9
  - rule: IF customer does_that_package_include_meals THEN say you_get_flights_a_central_hotel
    support: 3
    probability: 0.6
    alternatives:
      that_includes_your_cabin_all_meals: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000045#3
      - travel-agent-0-000079#7
      - travel-agent-0-000082#5
  - rule: IF customer what_do_i_get_with_this THEN say it_comes_with_flights_a_central_3
    support: 2
    probability: 0.5
    alternatives:
      that_includes_flights_the_camel_caravan: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000023#8
      - travel-agent-0-000051#9
      - travel-agent-0-000066#6
  - rule: IF customer what_do_i_get_with_this, topic desert THEN say that_includes_flights_the_camel_caravan
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000051#9
      - travel-agent-0-000066#6
      - travel-agent-0-000134#17
  - rule: IF customer what_about_the_sahara_desert THEN say sure_the_sahara_desert_trip_visits
    support: 3
    probability: 0.4286
    alternatives:
      the_sahara_desert_trip_goes_to: 0.2857
      the_sahara_desert_trip_takes_you: 0.2857
    source: compiled
    evidence:
      - travel-agent-0-000000#5
      - travel-agent-0-000029#8
      - travel-agent-0-000030#4
  - rule: IF customer i_m_interested_in_london THEN say sure_the_london_trip_visits_central
    support: 3
    probability: 0.4286
    alternatives:
      the_antarctic_cruise_takes_you_to: 0.2857
      the_london_trip_takes_you_to: 0.2857
    source: compiled
    evidence:
      - travel-agent-0-000003#2
      - travel-agent-0-000032#2
      - travel-agent-0-000087#3
  - rule: IF customer i_m_interested_in_london, topic antarctica THEN say the_antarctic_cruise_takes_you_to
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000122#6
      - travel-agent-0-000159#3
  - rule: IF customer i_m_not_sure_what_i THEN say great_let_me_help_you_with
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
  - rule: IF customer i_m_not_sure_what_i, topic thanks THEN say bye_have_a_nice_day
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000002#11
      - travel-agent-0-000069#14
      - travel-agent-0-000123#7
  - rule: IF customer is_that_one_a_group_trip THEN say you_travel_on_your_own_with
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000040#13
      - travel-agent-0-000056#15
      - travel-agent-0-000086#5
  - rule: IF customer how_long_is_that_one THEN say that_is_ten_days_just_so
    support: 2
    probability: 0.5
    alternatives:
      the_trip_is_fourteen_nights: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000022#14
      - travel-agent-0-000036#5
      - travel-agent-0-000037#3
  - rule: IF customer how_long_is_that_one, topic desert THEN say the_trip_is_fourteen_nights
    support: 2
    probability: 1.0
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
  - rule: IF customer what_is_included_in_this_package THEN say flights_a_central_hotel_and_one
    support: 3
    probability: 0.5
    alternatives:
      your_cabin_all_meals_and_the: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000015#7
      - travel-agent-0-000019#16
      - travel-agent-0-000022#2
  - rule: IF customer what_is_included_in_this_package, topic antarctica THEN say your_cabin_all_meals_and_the
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000022#2
      - travel-agent-0-000042#3
      - travel-agent-0-000173#3
  - rule: IF customer what_do_i_get_with_the THEN say it_comes_with_flights_a_central
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000004#11
      - travel-agent-0-000016#11
      - travel-agent-0-000073#6
  - rule: IF customer what_activities_are_there_on_this THEN say the_highlights_are_penguin_watching_kayaking
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000019#14
      - travel-agent-0-000030#5
      - travel-agent-0-000037#9
  - rule: IF customer so_what_would_i_do_on_3 THEN say the_highlights_are_penguin_watching_kayaking
    support: 2
    probability: 0.5
    alternatives:
      there_is_camel_trekking_sandboarding_and: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000078#3
      - travel-agent-0-000083#3
      - travel-agent-0-000110#10
  - rule: IF customer so_what_would_i_do_on_3, topic desert THEN say there_is_camel_trekking_sandboarding_and
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000110#10
      - travel-agent-0-000148#3
      - travel-agent-0-000178#11
  - rule: IF customer so_um_the_boat_cruise_to THEN say sure_the_antarctic_cruise_visits_the
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000027#5
      - travel-agent-0-000049#2
      - travel-agent-0-000052#2
  - rule: IF customer what_about_the_desert THEN say sure_the_sahara_desert_trip_visits
    support: 3
    probability: 0.6
    alternatives:
      the_london_trip_takes_you_to: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000036#2
      - travel-agent-0-000052#5
      - travel-agent-0-000063#2
  - rule: IF customer what_about_the_desert, topic london THEN say the_london_trip_takes_you_to
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000099#2
      - travel-agent-0-000184#1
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
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000109#4
      - travel-agent-0-000130#10
      - travel-agent-0-000158#9
  - rule: IF customer okay_how_much_is_this_package THEN say three_thousand_dollars_in_total
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000028#4
      - travel-agent-0-000054#13
      - travel-agent-0-000057#5
  - rule: IF customer who_else_goes_on_this_one THEN say a_group_of_eight_travelers_with
    support: 3
    probability: 0.6
    alternatives:
      it_is_you_travel_on_your: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000047#3
      - travel-agent-0-000067#8
      - travel-agent-0-000072#11
  - rule: IF customer who_else_goes_on_this_one, topic london THEN say it_is_you_travel_on_your
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000047#3
      - travel-agent-0-000067#8
      - travel-agent-0-000116#5
  - rule: IF customer what_can_i_do_on_that_2 THEN say there_is_museums_a_west_end
    support: 3
    probability: 0.6
    alternatives:
      camel_trekking_sandboarding_and_stargazing: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000015#10
      - travel-agent-0-000015#11
      - travel-agent-0-000053#10
  - rule: IF customer what_can_i_do_on_that_2, topic desert THEN say camel_trekking_sandboarding_and_stargazing
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000162#8
      - travel-agent-0-000183#10
  - rule: IF customer what_can_i_do_on_this THEN say camel_trekking_sandboarding_and_stargazing
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000004#7
      - travel-agent-0-000007#9
      - travel-agent-0-000171#9
  - rule: IF customer so_what_would_i_do_on_4 THEN say camel_trekking_sandboarding_and_stargazing
    support: 2
    probability: 0.3333
    alternatives:
      there_is_camel_trekking_sandboarding_and: 0.3333
      you_can_enjoy_camel_trekking_sandboarding_3: 0.3333
    source: compiled
    evidence:
      - travel-agent-0-000010#9
      - travel-agent-0-000017#7
      - travel-agent-0-000096#4
  - rule: IF customer what_about_the_trip_to_london THEN say the_london_trip_goes_to_central
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000001#31
      - travel-agent-0-000005#3
      - travel-agent-0-000066#15
  - rule: IF customer i_m_interested_in_the_london THEN say the_london_trip_takes_you_to
    support: 3
    probability: 0.6
    alternatives:
      the_london_trip_goes_to_central: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000039#3
      - travel-agent-0-000051#2
      - travel-agent-0-000056#6
  - rule: IF customer uh_where_would_that_package_take THEN say you_would_be_in_the_antarctic
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000011#5
      - travel-agent-0-000042#5
      - travel-agent-0-000094#3
  - rule: IF customer so_where_is_it THEN say it_goes_to_central_london_in
    support: 2
    probability: 0.5
    alternatives:
      it_goes_to_the_sahara_desert: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000022#7
      - travel-agent-0-000024#7
      - travel-agent-0-000065#3
  - rule: IF customer so_where_is_it, topic desert THEN say it_goes_to_the_sahara_desert
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000131#5
      - travel-agent-0-000169#3
      - travel-agent-0-000180#5
  - rule: IF customer how_much_does_the_trip_cost THEN say that_is_eight_thousand_dollars
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000007#3
      - travel-agent-0-000023#16
      - travel-agent-0-000040#25
  - rule: IF customer what_the_desert_package THEN say you_can_enjoy_camel_trekking_sandboarding
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000007#8
      - travel-agent-0-000048#4
      - travel-agent-0-000085#5
  - rule: IF customer so_um_the_london_trip_what THEN say the_london_trip_goes_to_central
    support: 3
    probability: 0.6
    alternatives:
      sure_the_london_trip_visits_central: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000012#13
      - travel-agent-0-000019#9
      - travel-agent-0-000061#4
  - rule: IF customer tell_me_about_the_desert_trip THEN say the_sahara_desert_trip_goes_to
    support: 3
    probability: 0.6
    alternatives:
      sure_the_sahara_desert_trip_visits: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000086#4
      - travel-agent-0-000122#7
      - travel-agent-0-000127#3
  - rule: IF customer what_about_the_london_package THEN say the_london_trip_goes_to_central
    support: 3
    probability: 0.6
    alternatives:
      the_london_trip_takes_you_to: 0.4
    source: compiled
    evidence:
      - travel-agent-0-000076#4
      - travel-agent-0-000085#2
      - travel-agent-0-000091#3
  - rule: IF customer what_about_the_antarctica_trip THEN say the_antarctic_cruise_takes_you_to
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000001#3
      - travel-agent-0-000022#1
      - travel-agent-0-000033#5
  - rule: IF customer how_much_is_the_city_break THEN say it_lasts_five_nights
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000001#30
      - travel-agent-0-000027#2
      - travel-agent-0-000075#5
  - rule: IF customer gear_sahara_trip_includes_later THEN say we_have_three_packages_the_sahara
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000011#2
      - travel-agent-0-000035#2
      - travel-agent-0-000058#11
  - rule: IF customer is_the_trip_a_group_trip THEN say you_will_be_with_a_group_2
    support: 2
    probability: 1.0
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
  - rule: IF customer so_um_the_desert_package_what THEN say the_sahara_desert_trip_goes_to
    support: 2
    probability: 0.5
    alternatives:
      the_sahara_desert_trip_takes_you: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000004#13
      - travel-agent-0-000019#10
      - travel-agent-0-000050#3
  - rule: IF customer so_um_the_city_break_in THEN say sure_the_london_trip_visits_central
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000000#6
      - travel-agent-0-000035#6
      - travel-agent-0-000078#30
  - rule: IF customer so_um_the_antarctic_cruise_what THEN say the_antarctic_cruise_goes_to_the
    support: 3
    probability: 0.5
    alternatives:
      the_antarctic_cruise_takes_you_to: 0.5
    source: compiled
    evidence:
      - travel-agent-0-000021#7
      - travel-agent-0-000078#1
      - travel-agent-0-000085#1
  - rule: IF customer um THEN say hi_how_can_i_help
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000022#0
      - travel-agent-0-000051#10
      - travel-agent-0-000055#14
  - rule: IF customer where_does_it_go THEN say it_goes_to_the_sahara_desert
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000009#6
      - travel-agent-0-000096#11
      - travel-agent-0-000108#7
  - rule: IF customer um_how_long_would_this_package THEN say fourteen_nights
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000070#6
      - travel-agent-0-000097#8
      - travel-agent-0-000144#12
  - rule: IF customer okay_and_how_is_that THEN say it_lasts_five_nights
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000056#10
      - travel-agent-0-000121#11
      - travel-agent-0-000179#5
  - rule: IF customer does_the_sahara_desert_include_meals THEN say you_get_flights_the_camel_caravan
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000021#14
      - travel-agent-0-000090#9
      - travel-agent-0-000114#13
  - rule: IF customer can_you_tell_me_more_about_3 THEN say the_antarctic_cruise_takes_you_to
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000015#12
      - travel-agent-0-000086#7
      - travel-agent-0-000093#8
  - rule: IF customer what_about_london THEN say the_london_trip_takes_you_to
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000024#3
      - travel-agent-0-000032#7
      - travel-agent-0-000063#4
  - rule: IF customer let_s_book_the_city_break THEN say okay_that_s_a_great_choice
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - travel-agent-0-000068#5
      - travel-agent-0-000079#8
      - travel-agent-0-000145#8
  - rule: IF unknown THEN say do_you_have_any_other_questions
    support: 8
    probability: 0.0552
    source: compiled
    evidence:
      - travel-agent-0-000001#9
      - travel-agent-0-000001#14
      - travel-agent-0-000001#20
  - rule: IF unknown, topic thanks THEN say thanks_for_stopping_by
    support: 5
    probability: 0.3125
    alternatives:
      great_choice_i_ll_book_it: 0.25
      okay_that_s_a_great_choice: 0.25
      wonderful_let_s_get_you_booked: 0.1875
    source: compiled
    evidence:
      - travel-agent-0-000007#0
      - travel-agent-0-000030#7
      - travel-agent-0-000033#7
  - rule: IF unknown, topic desert THEN say fourteen_nights
    support: 6
    probability: 0.1538
    alternatives:
      camel_trekking_sandboarding_and_stargazing: 0.1026
    source: compiled
    evidence:
      - travel-agent-0-000001#14
      - travel-agent-0-000001#20
      - travel-agent-0-000012#5
  - rule: IF unknown, topic hello THEN say good_morning_what_can_i_do
    support: 6
    probability: 0.1667
    alternatives:
      hi_how_can_i_help: 0.1111
      there_are_three_trips_the_sahara: 0.1111
      we_have_three_packages_the_sahara: 0.1111
    source: compiled
    evidence:
      - travel-agent-0-000001#9
      - travel-agent-0-000006#0
      - travel-agent-0-000008#1
  - rule: IF unknown, topic london THEN say there_is_museums_a_west_end
    support: 6
    probability: 0.25
    alternatives:
      you_travel_on_your_own_with: 0.1667
      do_you_have_any_other_questions: 0.125
      you_will_be_with_you_travel: 0.125
    source: compiled
    evidence:
      - travel-agent-0-000010#1
      - travel-agent-0-000014#6
      - travel-agent-0-000015#6
  - rule: IF unknown, topic antarctica THEN say it_is_about_a_hundred_passengers
    support: 4
    probability: 0.2857
    alternatives:
      penguin_watching_kayaking_among_icebergs_and: 0.2857
      it_is_about_a_hundred_passengers_2: 0.1429
      sure_the_antarctic_cruise_visits_the: 0.1429
    source: compiled
    evidence:
      - travel-agent-0-000004#3
      - travel-agent-0-000005#1
      - travel-agent-0-000018#9
