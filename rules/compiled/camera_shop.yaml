cuecard: 1
name: camera-shop
description: Compiled by cuecard from build/camera-shop.jsonl.
compiled:
  corpus: build/camera-shop.jsonl
  corpus_sha256: 4a8876bf38abf68be6d83616babb08c3ff7d93ccc1a4ce3a9fad1e7f251c4686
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
      pairs: all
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
    interactions: 2000
    turns: 24946
    customer_clusters: 782
    agent_clusters: 444
    customer_clustered: 0.8993
    agent_clustered: 0.8492
    topics: 9
    rules: 1024
locations:
  - counter
  - middle
  - nikon
  - canon
  - sony
actions:
  thank_you:
    role: customer
    says: thank you
    size: 358
    examples:
      - thank you
      - thank you everyday much
      - thank you over retouch
      - thank um you
      - thanks you bye
      - thank you uh
      - thank you over much
      - thank you you
      - thank a you
  thanks_bye:
    role: customer
    says: thanks bye
    size: 345
    examples:
      - thanks bye
      - thank autofocus bye mirrorless silver
      - thanks um bye
      - thanks bye oh
      - thanks bye a
  okay_thanks_for_the_information:
    role: customer
    says: okay thanks for the information
    size: 334
    examples:
      - okay thanks for the information
      - only than or the information
      - day thanks for he information
      - okay thanks before the information
      - thanks for then information
      - okay thanks or the information
      - thanks um for the information
      - okay thanks for them information
      - okay thanks for they information
      - okay thanks for it the information
      - okay thanks it for the information
      - only thanks for the information
      - okay than or the information a
      - okay um thanks for the information
      - only thanks for he information
      - day thanks for the information
      - okay thanks for he information
      - okay thanks for the information uh
      - okay thanks for the information um
      - okay thanks for the information the
  hi:
    role: customer
    says: hi
    size: 311
    examples:
      - hi
      - alpha proper about photography expert how unfortunately pricey hi out
      - sensor models pictures hi dslr back all thank now autofocus
      - about any pictures simple want control tokyo hi today
      - equipped most models which also alpha hi show and
      - want even hi night new other then help
      - user hi high looking family what photography subject
      - artistic help maybe cheap hi autofocus sports is
      - dog does think hi ring popular not this
      - manual hi dog buy alpha information white equipped
      - thanks dog perfect nice what let their hi
      - exposure suitable taking hi just coming are sony kids
      - who hi expensive class if get he friends
      - do beauty let silver filters or never but hi
      - with snapshots be available coolpix photography know hi
      - photography back people sports everything hi scene
      - could hi point iso suitable come over
      - that hi light introduce canon pricey work
      - bye be osaka preset up hi control
      - there like by thing if hi never but back
  thank_you_very_much:
    role: customer
    says: thank you very much
    size: 304
    examples:
      - thank you very much
      - thank very the much
      - thanks you so very much oh
      - thank you oh very much
      - thank you a very much
      - thank very much
      - thank you very and much
      - thank so you very much
      - thank i you very much
      - thank the you very much
      - thank you very much it
  excuse_me:
    role: customer
    says: excuse me
    size: 297
    examples:
      - excuse me
      - exposure expensive filters but excuse now bye trips people
      - browsing thanks photography excuse and or also dog us appreciate
      - this counter perfect excuse some years after dslr
      - excuse over else action silver here just over them
      - them be nikon time control excuse today questions
      - him well glamour excuse sports shoot counter take
      - excuse heavy really points photographer day are eh
      - art excuse thing mention easy its red
      - scenes look looking counter nice excuse
      - excellent excuse heavy ring thanks well can
      - dog easy two excuse you counter
      - this particular mode excuse appreciate make
      - a any does sony scenes excuse class
      - osaka very night excuse control mostly
      - sensor bye excuse show like pretty
      - up high family everything excuse
      - really take exposure those at excuse browsing
      - mode the point control pretty excuse
  hello:
    role: customer
    says: hello
    size: 279
    examples:
      - hello
      - high hello or weigh unfortunately nothing questions very when
      - hello any hmm an her know subject huh dslr
      - other everyday afternoon hello mostly looking fully manual
      - show fine into glamour lots sony hello fully
      - autofocus who unfortunately give like mostly hello does
      - often eh now shoot something hello sensor
      - anything soccer hello problem modes pets shot
      - in manual how way scenes everything hello filters
      - then hello thing studying about they points subject
      - side need mirrorless studying hello know she
      - red alpha my say pricey show hello
      - school retouch him cameras problem games hello
      - hello questions travel dog able get
      - nighttime landscape excuse hello osaka go
      - manually hello mode when to travel retouch
      - some you at taking hello beginner expert
      - when preset point preset hello make
      - purple scenes time information hello proper
      - should cameras hello he real landscape
  good_afternoon:
    role: customer
    says: good afternoon
    size: 279
    examples:
      - good afternoon
      - is afternoon thing him makes which way huh ring
      - scenes even her outdoors weigh good
      - any want afternoon before alpha great be
      - coolpix everything art photograph exposures can so afternoon
      - the that lot afternoon red white glamour camera
      - weigh afternoon by ring the taking three
      - coming afternoon this maybe silver give make
      - afternoon give they quite counter let
      - as that their quite snapshots afternoon preset
      - one afternoon simple we sorry photography
      - yeah afternoon thing art able lots iso
      - that had tell good eos
      - afternoon information some um him the
      - before other afternoon this when maybe
      - they do point had good
      - pricey even good good family who
      - by filters afternoon weigh
      - afternoon retouching black
  hi_there:
    role: customer
    says: hi there
    size: 237
    examples:
      - hi there
      - hi there the
      - hi there um
  maybe_i_ll_come_back_later:
    role: customer
    says: maybe i'll come back later
    size: 233
    examples:
      - maybe i'll come back later
      - first my so fancy later here stopping
      - later maybe everyday to exposure colors silver i
      - maybe i'll some thank counter
      - maybe some fancy later
      - make i'll come beauty later
      - are i'll come black later
      - maybe i'll choice back later
      - i'll back later
      - maybe i'll some back later
      - maybe back later
      - maybe i'll camera back later
      - are i'll come back a later
      - maybe i'll come fancy later
      - maybe travel come back later
      - maybe version come back later
      - maybe simple come back later
      - bulb come back later
      - maybe i'll come i later
      - i'll it come back later
  i_need_to_think_about_it:
    role: customer
    says: i need to think about it
    size: 215
    examples:
      - i need to think about it
      - i need and two think about oh it
      - i never to think about if
      - in need to think out at
      - i new to think about i
      - i need into think about if
      - i and see to think about it
      - if need two think about it
      - i need to pink about it
      - i need do think about it
      - i to think about
      - need think about it
      - hi need to think about at
      - need to think it
      - i need to it think about it
      - i so need to think about its
      - i see to think about it
  let_me_think_about_it:
    role: customer
    says: let me think about it
    size: 206
    examples:
      - let me think about it
      - thing about perfect outdoor
      - let think glamour it um
      - let come think about at
      - let me thing about it oh
      - let me think uh around
      - let make think about it
      - let uh he think about it
      - let be think about it you
      - get come think about it
      - let me a think about it
      - let me think i about it
      - let think about it
      - let the me think about it
      - let me think it
      - let he think about it
      - let me think about oh it
      - let me think glamour it
      - let me think about the it
  i_ll_think_it_over:
    role: customer
    says: i'll think it over
    size: 190
    examples:
      - i'll think it over
      - i'll it think over
      - i'll think if over
      - i'll think i over
      - i'll think uh it over and
      - i'll and think it it over
      - i'll think it never
      - i'll think it even
      - i'll think it uh over um
      - i'll think over
      - i'll think its her
      - i'll think it a
      - i'll think it
  i_need_a_new_camera:
    role: customer
    says: i need a new camera
    size: 177
    examples:
      - i need a new camera
      - proper well new exposures really use no
      - easy new projects snapshots anything
      - frame do into need mode
      - exposures new those alpha dog
      - sony yes hi from and side because new favorite sure new
      - want new points very snapshots take
      - need more
      - what new there
      - i need an need camera
      - need frame
      - i need all new and camera
      - i need at camera
      - i need a now camera
      - if need an new camera
      - new exposures
      - hi need new camera
      - i need a know camera
      - i need as new camera
      - i red a new cameras
  right:
    role: customer
    says: right
    size: 172
    examples:
      - right
      - eh right use quite it time with out modes could who
      - point any first come equipped and subject friends with outdoors right
      - because lot good need right him lots stopping tell way
      - stopping travel right welcome pictures studying alpha manually sports
      - studying art simple friends trips in my full right there
      - never problem is retouching an need frame like right landscape
      - manually very different photographer also bye need right which
      - right time everyday family studying for version kids
      - perfect way when autofocus excellent it right artistic
      - before right you most should anything sure information
      - great very way about real right after cats
      - right need anything how hello let real before
      - there are thanks just right frame in and not unfortunately
      - okay even artistic what art easy right counter
      - right eos shot landscape back hmm silver travel
      - way good it love silver iso right excuse
      - problem because side really think an modes right
      - say very pictures which simple right only
      - full excuse should them right would will
  huh:
    role: customer
    says: huh
    size: 166
    examples:
      - huh
      - these huh frame two long scenes black expert
      - huh look come expensive not projects good to
      - really not coming huh well give shots nothing
      - make go anything outdoor family huh good
      - huh long yeah nice but dog easy coolpix
      - red huh beauty modes at in trips colors
      - black nothing games stopping huh full your
      - can think long photos for trips huh okay
      - cats anything work makes fancy huh
      - many photos retouch huh come preset pictures
      - mode maybe some look simple huh sony
      - coming night them retouch looking huh of
      - he sony huh nice excellent be
      - filters excellent taking huh which
      - after her huh as so beauty
      - we is one nice huh long available
      - people he maybe hi huh
      - huh able expert subject
      - huh suitable night pretty
  i_m_looking_for_a_camera:
    role: customer
    says: i'm looking for a camera
    size: 160
    examples:
      - i'm looking for a camera
      - i'm before a camera
      - everything long for a camera
      - glamour looking for a come
      - i'm uh looking for camera
      - i'm looking more a camera
      - i'm looking or a camera
      - i'm coming for a camera
      - i'm looking from a camera
      - looking for a later
      - i'm looking for oh camera
      - i'm looking for an cameras
      - i'm for a camera
      - colors looking for a camera
      - i'm looking for a games
      - i'm you looking for a camera
      - i'm looking for camera
      - i'm looking for a come
      - i'm looking for
      - looking for a camera
  what_cameras_do_you_have:
    role: customer
    says: what cameras do you have
    size: 155
    examples:
      - what cameras do you have
      - what cameras does would had
      - what cameras dog you give
      - what cameras go you have
      - cameras do it have
      - had cameras do you had
      - what cameras you have
      - what cameras does you
      - what cameras do your have
      - white cameras do you have
      - what cameras
      - what camera do would have
      - what cameras do have
      - what cameras do you give
  i_see:
    role: customer
    says: i see
    size: 142
    examples:
      - i see
      - pet lots exposures to tell get see lots modes
      - really these frame cameras show him school think colors see
      - photography see your some us one after
      - good having see as scenes love they
      - can frame do see bye had like
      - so unfortunately retouch see our their
      - see lots want by cheap are
      - long particular okay see
      - work have point see
      - its retouch see mirrorless
      - okay uh see
      - if see
      - i and see
      - okay see
      - i see the
      - see
  okay_let_s_see:
    role: customer
    says: okay let's see
    size: 138
    examples:
      - okay let's see
      - to you let its get because up hello
      - filters most let he welcome back
      - browsing most okay can over back let let there his
      - let what
      - okay you let's
      - do let
      - okay let retouching as
      - easy think let see
      - okay let's scene
      - okay let's here
      - only let's see
      - day let's see
      - okay a let's see
      - let
      - okay let's
      - okay let's see um
      - let's see
  can_you_show_me_some_cameras:
    role: customer
    says: can you show me some cameras
    size: 135
    examples:
      - can you show me some cameras
      - school show sensor eh me
      - before or show nice as eos some introduce browsing
      - can you me this sony
      - can would show some games
      - can you shots he some
      - can you oh show make me cameras
      - can could show me come cameras
      - can
      - many show come some cameras
      - cats you show i make some cameras
      - can you show love cameras
      - an you show me the cameras
      - can you me the control
      - can you some cameras
      - can um you show me come
      - can you how me some cameras
      - cats you show me cameras
      - can you show um me some and cameras
  uh_huh:
    role: customer
    says: uh huh
    size: 123
    examples:
      - uh huh
      - huh he uh an who coolpix nighttime
      - huh it
      - huh the
      - uh so huh
      - uh a huh
      - uh and huh
      - uh huh you
      - uh huh the
      - uh huh it
  okay:
    role: customer
    says: okay
    size: 123
    examples:
      - okay
      - okay thanks
  and_is_there_a_silver_one:
    role: customer
    says: and is there a silver one
    size: 97
    examples:
      - and is there a silver one
      - as there a one
      - an is there as silver one
      - is there silver one
      - and a is there a silver come
      - is there a
      - is there a uh silver one
      - and iso there a silver one
      - and as there a silver one
      - and is um there a silver one
      - and its there a silver one
      - and is there a silver long
      - and is there a one
      - and is there a silver on
      - and there a silver one
      - is there a silver
      - is there a silver come
      - and is there a
      - there a silver one
      - and is there a silver
  is_there_a_pink_one:
    role: customer
    says: is there a pink one
    size: 86
    examples:
      - is there a pink one
      - friends pink fine class we sure sony
      - scenes travel pink you purple sensor
      - and is here as pink fine
      - and iso there all pink one
      - and is here a pink um one
      - and is there at pink one
      - there pink one
      - is um there a pink
      - many is a pink one
      - is her a pink one
      - is there a a pink
      - and is there a pink long
      - and is here a i pink one
      - there a pink
      - and is here a pink one
      - many is there a pink one
      - is a pink one
      - a pink one
      - and is there a pink
  i_m_just_browsing:
    role: customer
    says: i'm just browsing
    size: 76
    examples:
      - i'm just browsing
      - trips control us browsing lot before this is available year
      - photographer thing light like around other everyday but browsing
      - eh of projects cameras uh their excellent mostly you browsing
      - dslr sports browsing projects photograph he not
      - other browsing expert the subject information at
      - two them pets eos my long browsing she
      - soccer instead often looking browsing not
      - point as us pictures is work browsing coming
      - lot browsing to favorite control retouching
      - sensor proper mirrorless browsing course
      - autofocus browsing cameras be friends photos
      - browsing black expensive photographer back
      - now browsing alpha problem the
      - glamour but browsing new later
      - like manual studying photograph they browsing
      - she hiking you excellent thank browsing
      - shots just there browsing heavy exposure go
      - expensive cheap hiking browsing my
      - browsing appreciate day ring browsing kids
  and_can_i_take_long_exposure:
    role: customer
    says: and can i take long exposure shots with this one
    size: 70
    examples:
      - and can i take long exposure shots with this one
      - and many i take long exposure photos which that one
      - can take long exposure shots weigh this mention
      - and can in take long exposure shots which the alpha
      - can hi take long exposure shots with the could
      - and can if take long exposure shots with camera the
      - can i make long exposure shots with this
      - can i have long exposure shots with this
      - can i take long exposure photos with this one
      - long exposure shots with this camera
      - and can i take long exposure uh shots with this camera
      - and can take long exposures shots with this
      - and can in take long exposure shots with this
      - can hi take long exposure shots with this one
      - many i take long exposures shots with this one
      - an i take long exposure shots with this one
      - can i take long exposure shots with this camera
      - and can i take long exposure shots with this nikon
  i_often_travel_between_tokyo_and:
    role: customer
    says: i often travel between tokyo and osaka
    size: 67
    examples:
      - i often travel between tokyo and osaka
      - lot often easy the huh nighttime projects makes
      - to retouch most around no often a shot
      - pink purple often help not pretty
      - nikon choice that year between point yeah family
      - often night heavy games scene introduce
      - tokyo sensor come black eh iso well long
      - often him my appreciate studying two the
      - back something tokyo than bulb red family
      - most proper projects between here welcome
      - quite one between control long need
      - about high tokyo browsing or then cameras of
      - tokyo some how experienced new
      - soccer everything between buy she
      - landscape tokyo buy take scenes
      - between eos than dslr eos
      - it very my as between work really
      - friends easy dslr tokyo long
      - here camera tokyo let user
      - does shots class between
  just_looking_thanks:
    role: customer
    says: just looking thanks
    size: 58
    examples:
      - just looking thanks
      - pictures from kids class is look their fancy
      - just fancy an does photography than eos look
      - look what
      - but looking thanks
      - just um looking thanks
      - just looking
      - looking thanks
      - just looking thanks a
  are_there_scene_modes_on_this:
    role: customer
    says: are there scene modes on this
    size: 54
    examples:
      - are there scene modes on this
      - and are there scene models on this
      - any there scene modes on oh the could
      - there scene modes an this can
      - and are there scene modes in this camera
      - are there scene modes on so this long
      - many are there scene modes on at
      - and are there scene mode an this camera it
      - are it there scene modes on this
      - are there scene modes on if
      - and are there scene modes on
      - and are there scene modes on this camera
      - there scene modes on this
      - are there scene modes on
      - and are there scene modes on this
      - are there scene modes on this camera
  i_m_just_having_a_look:
    role: customer
    says: i'm just having a look around
    size: 53
    examples:
      - i'm just having a look around
      - i'm most having look around you
      - i'm but having a look
      - i'm just having the a around
      - look around
      - i'm just having a good around
      - i'm just having a long around
      - i'm just having a the look around
      - having a look around
  tell_make_about_the:
    role: customer
    says: tell make about the
    size: 52
    examples:
      - tell make about the
      - makes great also long stopping with see with get other
      - excuse travel heavy make way mostly use manually
      - art colors real much models let their does make
      - outdoors retouching make beginner which mode on nighttime
      - everything me osaka iso make thanks okay fine art
      - pet weigh two equipped make come
      - makes out its eh show hi
      - some something makes manually dslr
      - shots make studying i lot
      - um modes this later have artistic makes
      - tell from browsing then makes their canon user red before snapshots
      - does easy in autofocus need models make
      - us makes landscape travel have
      - what good photography make
      - well out makes great unfortunately points shoot let
      - two give she makes pink thanks
      - i'll so make the action
      - and are see makes on it
      - family stopping makes into with
  i_m_an_expert_user:
    role: customer
    says: i'm an expert user
    size: 49
    examples:
      - i'm an expert user
      - right them user tell some red hiking buy need
      - of be and know user experienced canon
      - coolpix glamour pink your user really
      - him user scenes over sensor
      - than just buy right these i user uh iso
      - anything they us user an are long
      - user have okay there how it
      - suitable need hiking like user long
      - user after to know today
      - mostly colors two school user user
      - us its photography user
      - sensor user expensive mode this
      - an
      - i'm a an experienced user
      - i'm any expert a user
      - i user
      - i'm an
      - expert user
      - but an expert user
  i_want_to_buy_the_canon:
    role: customer
    says: i want to buy the canon
    size: 49
    examples:
      - i want to buy the canon
      - want the to buy his sony
      - want to buy then canon eos
      - is want to buy canon eos
      - i want the to buy them canon
      - i um want to buy the
      - i want to i buy the canon
      - i want to buy the easy
      - i want to
      - i want to buy
      - i want to buy the
      - i want to buy the canon eos
      - want to buy the canon
  for_my_art_school_projects:
    role: customer
    says: for my art school projects
    size: 48
    examples:
      - for my art school projects
      - first art or art school osaka lots
      - before my art school pets
      - for my art so shots projects
      - for my are school projects
      - for my art
      - more my art school pets
      - for my art school
  i_ve_never_had_a_real:
    role: customer
    says: i've never had a real camera before
    size: 47
    examples:
      - i've never had a real camera before
      - really get need travel before white people
      - problem before an very hmm your artistic time
      - only before way have more
      - he around before everything can
      - before and full sony mode at
      - come artistic after before hi mirrorless okay
      - then its popular often cameras before cameras than hi
      - there before those get alpha
      - before between us i sorry never
      - high the scenes lot before before this
      - that before need about everything two
      - before sensor everything information mirrorless artistic by
      - to does before white can have having will
      - before information
      - also are but when before before
      - before white get first
      - only before the into
      - before that
      - manual never had a tell camera before
  i_love_outdoor_photography:
    role: customer
    says: i love outdoor photography
    size: 46
    examples:
      - i love outdoor photography
      - okay sorry love here excellent hmm information um
      - great choice thing love get
      - from love taking do long snapshots
      - now information points love unfortunately
      - expert our we love or its thanks
      - uh love heavy kids
      - love its retouch very about
      - very of only love exposure appreciate if outdoor tell
      - what's sony love
      - never pet having pricey how outdoors love
      - love here now one all
      - manually thanks her love get filters
      - i love taking pictures light
      - tell point go outdoor love my photography
      - i love other photography
      - i love outdoor photograph
      - love outdoor
  tell_me_about_the_canon:
    role: customer
    says: tell me about the canon
    size: 46
    examples:
      - tell me about the canon
      - tell me about thing canon
      - tell me about and canon
      - can would tell me about the canon
      - you tell me about the canon eos
      - tell me about the canon eos
  mostly_photos_of_my_kids_and:
    role: customer
    says: mostly photos of my kids and friends
    size: 45
    examples:
      - mostly photos of my kids and friends
      - mostly photos if my any friends
      - photos of um my its and friends
      - most pets of my kids uh and
      - manually photograph of my kids and you friends
      - mostly of my kids and points
      - most photos my kids and it friends
      - mostly photos of many kids and friends
      - mostly photos of my and friends
      - mostly photos if my kids and friends
      - mostly photos of my its and friends
      - mostly photos of my kids any friends
      - mostly photos my kids and friends
  i_want_a_camera_for_my:
    role: customer
    says: i want a camera for my trips
    size: 45
    examples:
      - i want a camera for my trips
      - okay silver choice frame pets trips real
      - does fully so many version trips cats
      - trips good nothing tell
      - full trips most does me
      - trips go its on
      - modes i art trips
      - trips stopping
      - version other pet trips
      - quite stopping trips cats mostly
      - manually trips
      - hi trips
      - i want a you camera for my friends
      - i want a camera or my trips
      - i want a camera for many trips
      - i want a camera for by trips
      - i want a camera for trips
      - camera for my trips
  mostly_simple_snapshots:
    role: customer
    says: mostly simple snapshots
    size: 44
    examples:
      - mostly simple snapshots
      - my mode simple to buy retouch let new
      - expert eos point simple around makes
      - then simple come art an can pets her
      - course later snapshots are maybe everything
      - retouch frame snapshots sorry is
      - does that camera uh come in simple
      - there his snapshots those information her having
      - retouching red art models point simple
      - mostly show hiking simple like here all
      - snapshots let or so
      - buy had really snapshots
      - point his simple
      - simple camera often there be snapshots expert silver
      - simple would
      - snapshots sorry most really course maybe
      - snapshots your
      - point my as simple coming his
      - mostly simple perfect first
  for_family_pictures:
    role: customer
    says: for family pictures
    size: 44
    examples:
      - for family pictures
      - osaka can snapshots information want silver family buy also
      - long white ring all black family most into
      - family welcome night thanks what tell
      - for they should sony questions most cheap family very
      - lots family lots dslr snapshots
      - over canon black mostly family let for on
      - family shots nikon trips thank
      - let if coolpix do family good
      - choice an school photos family do today sony pictures
      - for manually pictures um
      - dslr family buy or
      - family are for taking thank
      - is this pictures
      - welcome with family lots effects i
      - family shot if how
      - for pictures
      - for family um pictures
      - from family pictures
      - for family
  i_don_t_know_much_about:
    role: customer
    says: i don't know much about cameras
    size: 44
    examples:
      - i don't know much about cameras
      - know thing retouch equipped action years perfect eos
      - purple now know most have he
      - eos know good thanks those
      - who them much mostly stopping their lot know
      - like points their do we know
      - thing one his lots know modes if
      - coming purple do know thank
      - i don't new which but
      - know thing filters point
      - really come know
      - i don't now about cheap
      - i because know much cameras
      - i don't know uh around cameras
      - i lots know much about cameras
      - i don't know much about cats
      - is don't know much about cameras
  how_is_the_iso_on_this:
    role: customer
    says: how is the iso on this
    size: 43
    examples:
      - how is the iso on this
      - iso come of those cameras
      - excellent dslr manual iso those iso
      - how is them iso this camera
      - iso
      - manual iso
      - how is the iso that fine
      - um how is the it iso on this
      - um how is the iso on these camera
      - how is the iso on his sony
      - how is the iso on his camera
      - is the iso on this camera
      - how is the iso on this control
      - how is the iso
      - um how is the iso on this camera
      - how is the iso on
      - um how is the iso on this
      - how is the iso on this camera
  and_are_there_art_filters_on:
    role: customer
    says: and are there art filters on this camera
    size: 41
    examples:
      - and are there art filters on this camera
      - and are here art on the coolpix
      - are there i art filters oh on this
      - around here there art filters on this canon
      - are here art filters on the
      - are there art on this camera
      - are there art filters on their camera
      - art filters on this
      - around are here art filters on this camera
      - and are here art filters on camera
      - are there art filters on this canon
      - are there art filters on
      - there art filters on this
      - are there art filters on this
      - and are there art filters on this
      - are there art filters on this camera
  tell_me_about_this_nikon:
    role: customer
    says: tell me about this nikon
    size: 41
    examples:
      - tell me about this nikon
      - can about tell me the alpha
      - can the you tell me about this in
      - can about tell me about they nikon
      - me about this
      - tell me about this in
      - can about tell me about this nikon
      - tell me about this
      - me about this nikon
  can_you_tell_me_about_the:
    role: customer
    says: can you tell me about the canon eos
    size: 41
    examples:
      - can you tell me about the canon eos
      - can you tell oh me about the canon easy
      - can you tell i me about the canon i eos
      - can oh you tell me about the canon
      - can you tell me about the canon
  use_me:
    role: customer
    says: use me
    size: 40
    examples:
      - use me
      - who dog photography year pictures i cameras use us
      - time nothing proper expensive use want our most
      - look how them of first like available use sports
      - fully use landscape we my she look before as
      - counter but use after time his pets
      - information use even very photos information preset
      - class use anything all pictures subject
      - yeah all nikon use they well quite him shot
      - by pet available do hmm use many you canon um
      - have action use years how all pricey
      - use different if by maybe particular as want
      - camera yes our have camera exposure today well use him
      - pets black use us thank need everyday
      - landscape light those thank use dog be
      - red his popular use silver make
      - studying love pictures beginner use
      - that it use say lots equipped
  how_good_is_the_autofocus_on:
    role: customer
    says: how good is the autofocus on this one
    size: 39
    examples:
      - how good is the autofocus on this one
      - good is the on this nikon
      - many shot good is the autofocus on this
      - how good i is the autofocus on this
      - how good is the on this one
      - how good is the autofocus on this sony
      - how good is the autofocus on this camera
      - how good is the on this
      - how good is the autofocus on this
      - how good is the autofocus on this nikon
  okay_i_think_i_ll_buy:
    role: customer
    says: okay i think i'll buy the canon
    size: 39
    examples:
      - okay i think i'll buy the canon
      - okay if think i'll he else
      - okay think i'll so buy the canon
      - say i think i'll buy the canon eos um
      - okay if think i'll buy the canon
      - okay and i think i'll buy the canon eos
      - think i'll buy the canon
      - i think i'll buy the canon
      - okay i think i'll buy the canon eos
  can_you_tell_me_about_the_2:
    role: customer
    says: can you tell me about the nikon
    size: 39
    examples:
      - can you tell me about the nikon
      - tell me about oh the nikon colors
      - can you tell glamour the nikon coolpix
      - can you tell me about oh the nikon coolpix
      - can you tell me about the nikon coolpix
  i_m_a_beginner_with_cameras:
    role: customer
    says: i'm a beginner with cameras
    size: 38
    examples:
      - i'm a beginner with cameras
      - between a beginner cats
      - really beginner with cheap
      - i'm a because with cameras it
      - i'm beginner uh cameras
      - i'm all beginner with cameras
      - i'm a beginner with cheap
      - beginner with cameras
      - i'm a beginner with
      - i'm a because with cameras
  um_does_this_have_preset_modes:
    role: customer
    says: um does this have preset modes
    size: 38
    examples:
      - um does this have preset modes
      - having expert everything photos preset stopping than show
      - uh are show purple at preset
      - day red okay scene preset mode games modes
      - have a us preset or for
      - have
      - he as preset modes
      - does the else have preset modes
      - preset
      - um does his in have preset modes
      - does his have preset modes
      - do this have preset modes the
      - have preset modes
      - this have preset modes
      - does this have preset modes
  and_can_i_control_everything_manually:
    role: customer
    says: and can i control everything manually on this sony
    size: 38
    examples:
      - and can the i control manual on this canon
      - and can i control manually on they coolpix
      - can i control manually on this sony and
      - can i control manually on it
  can_you_tell_me_about_the_3:
    role: customer
    says: can you tell me about the sony
    size: 38
    examples:
      - can you tell me about the sony
      - can a you tell me about the sony
      - can you tell me about the sony alpha
  mostly_hiking_and_landscape_pictures:
    role: customer
    says: mostly hiking and landscape pictures
    size: 36
    examples:
      - mostly hiking and landscape pictures
      - outdoors easy information colors like landscape there
      - than landscape exposures anything of that nothing
      - expert landscape there between our filters
      - different experienced pictures hiking landscape shots with fine say
      - landscape exposures instead today points
      - mostly looking landscape pictures
      - mostly hiking um and landscape because
      - mostly hiking and manual pictures
      - mostly hiking and pictures
      - models hiking and landscape pictures
      - mostly hiking and landscape because
      - mostly hiking and landscape filters
  what_s_this_nikon_like:
    role: customer
    says: what's this nikon like
    size: 36
    examples:
      - what's this nikon like
      - what's the in like
      - what's this fine
      - what this um nikon
      - what's this like
      - what's he nikon like
      - what's this in like
      - what's this nikon give
  thanks:
    role: customer
    says: thanks
    size: 35
    examples:
      - thanks
      - huh autofocus it thanks as questions photograph
      - available thank hi choice but
      - okay thanks and the action
      - thank something a buy thanks
      - thank the your
      - thank and you
      - thanks the into
      - thanks as
      - but thanks
      - thanks but
      - thank your much
      - thank your
      - thank your very uh
  tell_me_about_the_sony_alpha:
    role: customer
    says: tell me about the sony alpha
    size: 35
    examples:
      - tell me the canon eos
      - can you tell me the about the sony
      - tell me a about the sony
      - tell me about the a sony
      - tell me the sony alpha
      - can it tell me about the sony
      - tell me about the sony
      - tell me the sony
  what_s_the_sony_like:
    role: customer
    says: what's the sony like
    size: 35
    examples:
      - what's the sony like
      - the like
      - what's their sony like
      - like
      - look the sony like
      - the sony like
  i_want_to_buy_the_nikon:
    role: customer
    says: i want to buy the nikon
    size: 35
    examples:
      - i want to buy the nikon
      - want
      - i to buy nikon
      - i want the nikon
      - i want to but this nikon
      - i want to buy his nikon
      - in want to buy nikon
      - i want to buy a the nikon
      - i so want to buy the nikon coolpix
      - if want to buy the nikon colors
      - i want to buy nikon
      - i want to buy the nikon coolpix
      - want to buy the nikon
  i_just_want_to_take_simple:
    role: customer
    says: i just want to take simple everyday pictures
    size: 35
    examples:
      - i just want to take simple everyday pictures
      - i just want take everything pictures
      - i the just to take simple
      - i just want to a take side everyday pictures
      - i want to take simple even pictures
      - i just want to are simple everyday because
      - i just want
      - i just want to make simple everyday pictures
      - i just want to and take simple everyday pictures
      - i just want take simple everyday pictures
      - just want to take simple everyday pictures
  mostly_sports_and_action:
    role: customer
    says: mostly sports and action
    size: 34
    examples:
      - mostly sports and action
      - there sure think other many sports more
      - sports landscape tell who mirrorless
      - pets control stopping sports um many
      - our nice most action particular version
      - landscape pretty had their sports think
      - on sports
      - models shots and action
      - of many sports thanks
      - mostly shots and action
      - sports
      - mostly so sports and action
      - mostly sports and oh action
      - manually sports and action
      - mostly sports and
  i_travel_a_lot_for_work:
    role: customer
    says: i travel a lot for work
    size: 34
    examples:
      - i travel a lot for work
      - travel years how looking family suitable get nothing
      - travel could scenes take a how
      - looking does we travel
      - travel scene autofocus weigh
      - pink a school lot have work them
      - games i travel year want
      - know travel looking just lot
      - if it travel
      - i all a lot or work oh
      - i take a let for work
      - i travel and a lot and for work
      - i travel a long for work
      - i travel a lot oh for work
      - travel a let for work
      - i travel a lot work
      - i travel a lot for or
  is_there_a_white_version_of:
    role: customer
    says: is there a white version of this one
    size: 34
    examples:
      - is there a white version of this one
      - is there white the version of this camera
      - is there a version of this one
      - a white version of this nikon
      - and is there a white version of this canon
      - a white version of this camera
      - is there a white version of this sony
      - and is there a white version of this camera
      - and is there a white version of this nikon
      - is there a white version of this
      - and is there a white version of this
      - is there a white version of this camera
      - and is there a white version of this one
      - is there a white version of this canon
  what_s_the_canon_like:
    role: customer
    says: what's the canon like
    size: 34
    examples:
      - what's the canon like
      - what's canon eos love
      - what's canon uh eos like
      - outdoor the canon like
      - what's canon like
      - what's the canon coolpix
      - what's the canon does like
      - what canon
  i_want_to_take_pictures_of:
    role: customer
    says: i want to take pictures of my family and friends
    size: 34
    examples:
      - i want to take pictures of my family and friends
      - i want to make pictures of by
      - i want to take because my family any friends
      - i want to have pictures of my fully and friends
      - i want into take pictures on my family and friends
      - i an to take you of my family and friends
      - i want to make pictures of my family i and friends
      - i want to make pictures of my family and points
      - i want two take pictures of my family and friends
      - i want to oh take pictures of my family and friends um
      - i want to take pictures of my family many friends
      - i want to take pictures of the my family and friends
      - i to take pictures of my family and friends
      - i want to take pictures of my family
      - i i want to take pictures of my family and friends
  think_her_which:
    role: customer
    says: think her which
    size: 33
    examples:
      - think her which
      - perfect canon course control travel which after sony yes black
      - after at time maybe which before appreciate frame fully
      - show only shoot up two games which out as
      - also manual full which by could at this filters
      - we friends studying glamour which tell some
      - which have out dog expert around do
      - that now which often pricey filters at
      - she glamour class coming would if which
      - which models need fancy having
      - which cheap very as nighttime
      - by there friends class from which
      - around an which manually having
      - by introduce on is which
      - which their i only is
      - pink which bulb have
      - its retouch out which nikon
      - equipped him which tell by points
      - mode exposures i maybe which
      - from he does mirrorless which
  nothing_fancy_just_everyday_photos:
    role: customer
    says: nothing fancy just everyday photos
    size: 33
    examples:
      - nothing fancy just everyday photos
      - studying between everyday fancy eos their make
      - counter nothing this first fancy had
      - or welcome love kids everyday fancy
      - fancy had
      - nothing fancy just pets
      - nothing fancy just everything photos
      - nothing fancy just everyday lots
  is_this_one_easy_to_just:
    role: customer
    says: is this one easy to just point and shoot
    size: 33
    examples:
      - is this one easy to just point and shoot
      - this it easy to just counter and
      - and is these easy to just counter shoot
      - and is this one easy out point and shoot
      - um is this one easy
      - is this one easy to just point an show
      - is this one easy to just counter and shoot
      - is this one easy to just point and
      - and is this one easy to just point and shoot
  tell_me_about_the_nikon:
    role: customer
    says: tell me about the nikon
    size: 33
    examples:
      - tell me about the nikon
      - tell
      - tell me about i then nikon
      - can your tell me about the nikon
      - tell me about
      - tell me about the nikon stopping
      - can tell me about the nikon
      - you tell me about the nikon
  what_s_the_coolpix_like:
    role: customer
    says: what's the coolpix like
    size: 33
    examples:
      - what's the coolpix like
      - coolpix
      - what's the mention coolpix like
      - light the coolpix like
      - what's the coolpix make
      - camera the coolpix like
      - those the coolpix like
      - what's the the coolpix like
  i_take_a_lot_of_pictures:
    role: customer
    says: i take a lot of pictures outdoors
    size: 32
    examples:
      - i take a lot of pictures outdoors
      - by she red pictures lots
      - lot but he those pictures so
      - i take a it long if pictures you outdoors
      - is take all lot oh of pictures outdoors
      - i makes a lot of pictures colors
      - i have a of pictures outdoors
      - i so take a lot of mirrorless outdoors
      - i take a so lot if pictures outdoors
      - i take a lot because outdoors
      - in take an lot of pictures outdoors
      - i take a lot of exposures outdoors
      - i take a of pictures outdoors
      - i take a you lot of pictures outdoors
      - i take a lot of
      - i take a lot of pictures
  i_like_taking_pictures_at_night:
    role: customer
    says: i like taking pictures at night
    size: 32
    examples:
      - i like taking pictures at night
      - anything black night pictures mirrorless models maybe
      - i like thing mirrorless at night
      - i taking pictures at nighttime
      - i like taking because at night
      - i like having pictures at night
      - i like taking pictures at high
      - i like taking pictures
      - like taking pictures at night
  i_go_to_art_school_and:
    role: customer
    says: i go to art school and need a camera for class
    size: 32
    examples:
      - i go to art school and need a camera for class
      - art school be scenes our go
      - i to art and new a camera for and class
      - i no into art school any need a camera for class
      - in go go school and need a camera for cats
      - go to art school and um new a camera class
      - i go to art school and you red a camera for
      - i go to at school and need a camera for class
      - i go to art school many need a camera for class
      - school and need a camera for class
      - i go to art school need a camera for class
      - go to art school and need a camera for class
  i_want_to_photograph_sports:
    role: customer
    says: i want to photograph sports
    size: 32
    examples:
      - i want to photograph sports
      - sorry having need trips sports
      - user sports trips how photograph sure his
      - i and to photograph sports
      - i want to photograph shots
      - i want to photograph points
      - want to photograph sports
  nighttime:
    role: customer
    says: nighttime
    size: 31
    examples:
      - nighttime
      - well nighttime beauty mostly also often course when friends
      - retouch alpha experienced great full more hmm outdoor nighttime
      - nighttime trips beauty counter modes great sensor kids
      - who would appreciate here what will nighttime by
      - are modes we nighttime experienced thing would iso
      - would think nighttime they experienced choice snapshots
      - about want shots canon outdoors nighttime scenes point
      - will or exposure available we come mode nighttime
      - make not really nighttime exposures your could
      - expert and nighttime some look later what
      - just school when or he makes nighttime
      - shot with nighttime have retouching had having welcome
      - nighttime think at then out us more
      - those or family show modes do nighttime
      - nighttime one cameras control three think
      - shot perfect say nighttime having
      - beginner nighttime from family preset
      - friends when your nighttime bye
      - nighttime think scene around point
  how_many_autofocus_points_does_this:
    role: customer
    says: how many autofocus points does this have
    size: 31
    examples:
      - how many autofocus points does this have
      - have many she many if later everything
      - um this a oh point many show
      - i'll this many
      - many autofocus points modes the canon have
      - how fancy autofocus points does this give
      - now many autofocus points does i are
      - um show many autofocus i points does this have
      - um now many autofocus points does this a nikon have
      - um how um many autofocus points does this canon have
      - how many autofocus points modes this have
      - um how autofocus points does this have
      - us now many autofocus points does this have
      - now many autofocus points does camera have
      - how many autofocus points does this canon have
      - um many autofocus points does this canon have
      - many autofocus points does this have
  i_ll_take_the_sony:
    role: customer
    says: i'll take the sony
    size: 31
    examples:
      - i'll take the sony
      - is they sony alpha
      - i'll take then sony alpha and
      - i'll take they sony alpha
      - take the sony
      - i'll take the sony alpha
  thank_would_very_much:
    role: customer
    says: thank would very much
    size: 30
    examples:
      - sorry work nikon artistic glamour more would of that in
      - would people over dog here on alpha cheap travel
      - would mirrorless there welcome they anything first go
      - everyday browsing would problem hiking is able
      - would pictures effects high autofocus back models her
      - snapshots an dslr expensive questions would soccer
      - just go frame photographer would artistic back
      - eos well bulb would instead me more of
      - a night like would for know full
      - would well also our everyday then sony
      - you fully would i hmm kids
      - would then come able bye pets
      - would dslr as sensor red
      - coming everything would only soccer
      - would her fancy problem side
      - so nighttime would pictures fine those over an
      - retouching an cheap they would
      - to effects modes would the
      - make then would manually
  i_shoot_a_lot_of_night:
    role: customer
    says: i shoot a lot of night scenes
    size: 30
    examples:
      - i shoot a lot of night scenes
      - school want available kids this three night
      - night him available purple well yeah school us a
      - night
      - i shoot lot of night pictures
      - i shots a lot of night
  can_i_control_everything_manually_on:
    role: customer
    says: can i control everything manually on this camera
    size: 30
    examples:
      - can i control everything manually on this camera
      - an can i control everything manually on them nikon coolpix
      - i control everything manually on this it camera
      - control everything manually on this one
      - everything manually on this camera
      - and can i control everything manually on this nikon
      - can i control everything manually on this one
      - can i control everything manually on this
      - i control everything manually on this one
      - can i control everything manually on this nikon
  does_this_have_full_manual_control:
    role: customer
    says: does this have full manual control
    size: 30
    examples:
      - does this have full manual control
      - their alpha control
      - give control
      - what control manual maybe or full bye
      - control this
      - um does this sorry have full and manual control
      - um does that had full manual control
      - um does this had full manual control
      - eos this have full manual control
      - have full manual control
      - um does this have full manual control
  i_want_to_take_pictures_of_2:
    role: customer
    says: i want to take pictures of my dog
    size: 30
    examples:
      - i want to take pictures of my dog
      - i want so to pictures coming
      - i want go are pictures the of my do
      - in want to take of maybe
      - i want to make mirrorless of my dog
      - i a want two take the pictures of my dog
      - i want to take pictures um of many dog
      - i want to take exposures of my dog
      - i want to take pictures and or my dog
      - i want to take pictures of by dog
      - want take pictures of my dog
      - i want to take pictures of
      - i it want to take pictures of my dog
      - if want to take pictures of my dog
      - i want to take pictures of my dog oh
      - i want to take pictures of my
  does_this_one_have_retouch_expert:
    role: customer
    says: does this one have retouch expert
    size: 30
    examples:
      - nighttime models very know projects bye never expert
      - she need an his colors some expert on here photography out
      - colors popular action weigh expert often
      - exposure expert give outdoor eos great
      - and a can i make long expert with thing
      - way heavy us shot expert camera with
      - need know outdoors artistic expert heavy having
      - expert something think than
      - is introduce projects expert expert perfect sensor
      - an our expert well scene
      - friends expert on information need come
      - expert of do photography
      - there expert alpha okay there
      - great expert browsing bulb
      - projects know buy suitable expert
      - shots expert buy okay nice from
      - fully expert
      - up can this canon i do long expert
      - never expert often huh glamour friends popular
  um_does_that_one_have_preset:
    role: customer
    says: um does that one have preset modes
    size: 30
    examples:
      - um does that one have preset modes
      - do if had preset modes a
      - does that one have pretty modes
      - but does that one had preset modes
      - uh does that one have preset mode
      - that one have preset modes
      - um does that one have preset
      - does that one have preset modes
  mostly_nighttime_photography:
    role: customer
    says: mostly nighttime photography
    size: 29
    examples:
      - mostly nighttime photography
      - mostly nighttime today
  i_ll_take_the_canon_eos:
    role: customer
    says: i'll take the canon eos
    size: 29
    examples:
      - i'll take the canon eos
      - i'll take the canon um
      - take the canon eos
      - i'll take the canon
  and_can_i_get_this_in:
    role: customer
    says: and can i get this in purple
    size: 29
    examples:
      - and can i get this in purple
      - about pictures get pets autofocus
      - well just pictures high get proper take retouch get photos
      - often about retouching of get so
      - and cats i this canon in purple
      - cats i get these fine purple
      - and it can is get um this an purple
      - can i it get his one in purple
      - and i get he can in purple
      - and can i get this canon fine red
      - can i get this if purple
      - many can i get this in black
      - can i get this canon in purple
      - and can you if get this in purple
      - and can i get this in look
      - and can i get this in black
      - i get this in purple
      - can i get this in purple
  can_you_tell_me_about_this:
    role: customer
    says: can you tell me about this nikon
    size: 29
    examples:
      - can you tell me about this nikon
      - many you tell me about this many
      - can you so tell me about this
      - can you tell me about this can
      - can you tell me about this nikon you
      - can you tell me about this
  mostly_photos_of_my_pets:
    role: customer
    says: mostly photos of my pets
    size: 28
    examples:
      - mostly photos of my pets
      - models photos uh of my pets
      - models of my pets
      - most photos of me pets
      - mostly photos my pets
      - mostly photos you of my pets
      - only photos of my pets
      - mostly uh photos of my pets
      - mostly the photos of my pets
      - mostly photos of my
  i_shoot_my_son_s_soccer:
    role: customer
    says: i shoot my son's soccer games
    size: 28
    examples:
      - i shoot my son's soccer games
      - an work the makes bulb experienced soccer easy fine so
      - soccer white two taking mention eh
      - and photography exposure soccer sony instead
      - effects mostly soccer experienced my like are fancy
      - pink before heavy these photograph instead school games soccer
      - it retouching are soccer
      - two soccer at photos all say
      - sony work two now cameras soccer
      - love two which sports soccer
      - kids soccer taking
      - other full soccer photography
      - soccer lot
      - soccer thing photography
      - think soccer
      - i my son's soccer cameras
      - shoot me son's soccer games
      - i shoot uh my son's soccer games
      - i shoot my son's soccer cameras
  how_good_is_the_autofocus_on_2:
    role: customer
    says: how good is the autofocus on it
    size: 28
    examples:
      - how good is the autofocus on it
      - shot good iso autofocus on so i
      - and show good autofocus on it you
      - and how good is the long this camera
      - how is the autofocus an it
      - how good is then autofocus this camera
      - know good is the autofocus an this
      - how good is the outdoors on it
      - how is and the autofocus on it
      - how good is the autofocus in that one
      - and how good is the
      - and how good is the autofocus an this camera
      - how good is the autofocus in this
      - and how good is the autofocus on these
      - how good is the autofocus
      - and how good is the autofocus
      - how good is the autofocus on
      - and how good is the autofocus on it
  and_can_i_control_everything_manually_2:
    role: customer
    says: and can i control everything manually on it
    size: 28
    examples:
      - and can i control everything manually on it
      - and can the in counter everything manually on thing
      - canon is control everything manually in it
      - can i control everything an this the one
      - can i control um everything manually on um i
      - can i control so everything manually on oh it
      - and an i control everything manually in
      - and can i control everything many on it
      - and can i control everything an its
      - and can i control everything manually one it
      - many i control everything manually on it
      - and can i control everything manually on one
      - can i control everything manually on it
  i_ll_take_the_nikon:
    role: customer
    says: i'll take the nikon
    size: 28
    examples:
      - i'll take the nikon
      - two take nikon
      - i'll take nikon coolpix
      - i'll take the nikon stopping
      - i'll take the nikon coolpix
  what_about_the_canon:
    role: customer
    says: what about the canon
    size: 28
    examples:
      - what about the canon
      - what about their canon
      - what about canon
      - what about the canon lots
      - what about the canon does
  what_about_this_sony:
    role: customer
    says: what about this sony
    size: 28
    examples:
      - what about this sony
  i_m_studying_photography_at_art:
    role: customer
    says: i'm studying photography at art school
    size: 28
    examples:
      - i'm studying photography at art school
      - studying um photography art art school
      - i'm studying today at art school
      - i'm studying photos at art school
      - i'm studying i photography at art
      - i'm studying photography at school
      - let studying photography at art school
      - studying photography at art school
      - i'm studying photography at art
  good_action:
    role: customer
    says: good action
    size: 27
    examples:
      - good action
      - shoot pictures if action silver subject friends beginner other
      - version sensor you action weigh just camera how want later
      - suitable particular action problem two travel
      - dog to new be our scenes introduce action
      - give action tell photographer purple frame
      - scenes um look do all from if action
      - action from us be love new
      - tell around pets action are
      - action your later tokyo to
      - action easy is uh frame him
      - ring be looking action then
      - if purple one action with
      - only for the uh action
      - one his action about here
      - action problem modes most modes
      - then action give
      - over red yeah action your
      - shoot action tell i
      - have games action then
  is_this_a_point_and_shoot:
    role: customer
    says: is this a point and shoot
    size: 27
    examples:
      - is this a point and shoot
      - um is this action a and shoot
      - is this to just point around shoot
      - is the long a point and
      - as that a point and
      - up this a point many shoot
      - iso this a point and oh
      - is this a and shoot
      - its this a point and you shoot
      - um is this a point around shoot
      - is this a point and school
      - um is this a point
      - um is this a point and shoot
      - is this a point around shoot
  is_it_expensive:
    role: customer
    says: is it expensive
    size: 27
    examples:
      - is it expensive
      - that suitable expensive new studying come models many to a
      - expensive sorry effects class fancy side by think
      - studying up pets class let expensive
      - back your from way say manual expensive
      - looking purple she frame expensive artistic over
      - think expensive then more side work
      - photograph you just way um shots expensive
      - expensive what effects filters okay
      - manually exposure expensive fancy
      - expensive kids lots hmm
      - to expensive pictures had your they their
      - well but expensive afternoon
      - expensive shoot
      - if expensive
      - is the expensive
      - expensive you
      - manually expensive
      - expensive
      - um is it expensive
  does_this_have_artistic_modes:
    role: customer
    says: does this have artistic modes
    size: 27
    examples:
      - does this have artistic modes
      - artistic because
      - does this give artistic i modes
      - does that have artistic
      - does games have artistic modes
      - um does his artistic i modes
      - artistic
      - um so does this have it artistic modes
      - us does his have artistic mode
      - does than have artistic modes
      - um does this have artistic the modes
      - modes this have artistic
      - have artistic modes
      - does this have artistic
      - um does this have artistic modes
  does_this_one_have_preset_modes:
    role: customer
    says: does this one have preset modes
    size: 27
    examples:
      - does this one have preset modes
      - us modes this one have preset modes
      - does one have preset modes
      - um does this one have preset modes
  and_are_there_scene_modes_on:
    role: customer
    says: and are there scene modes on that one
    size: 27
    examples:
      - and are there scene modes on that one
      - are these scene modes an
      - are these scene modes on he canon eos
      - around are these scene modes on that one
      - and are these scene modes on this many
      - and are scene modes on that one
      - are there scene modes on that one
  exposures:
    role: customer
    says: exposures
    size: 27
    examples:
      - exposures
      - exposures later manual if i simple autofocus
      - do our and heavy scene exposures iso
      - and cats the oh alpha do but exposures
      - these what him exposures scenes maybe
      - into point exposures later two
      - and can this come do could exposures
      - red exposure iso over
      - can this on do full exposures
      - exposure purple thank
      - control those exposures
      - its this come exposure
      - and i an this do but exposures
      - um the do exposure
      - my their exposure exposure
      - it do exposures
      - exposures we
      - exposure me
  do_you_have_one_that_is:
    role: customer
    says: do you have one that is more available in pink
    size: 27
    examples:
      - do you have one that is more available in pink
      - do do
      - in
      - do your have one that is more purple with bulb come
      - do in
      - do about have one that is more available in real
      - do you are one that is more available in
      - do you give one that is more available in pink
      - you have one that is more available in black
      - do you have one that is more available in white
      - do you have one that is more available in red
      - do you have one that is more available in purple
      - do you have one that is more available in
      - do you have one that is more available in black
  what_s_the_eos_like:
    role: customer
    says: what's the eos like
    size: 27
    examples:
      - what's the eos like
      - travel something afternoon do eos
      - that the eos
      - eos
      - eos like
      - the eos like
  my_cats_are_my_favorite_subject:
    role: customer
    says: my cats are my favorite subject
    size: 27
    examples:
      - my cats are my favorite subject
      - um sensor subject cats year kids sensor we
      - cats are my um about perfect
      - my
      - my cats
      - many cats are my favorite sure
      - my cats are my appreciate
      - my cats are maybe favorite subject
      - my cats are favorite subject
      - at are my favorite subject
      - my cats are my favorite projects
  i_want_to_buy_the_sony:
    role: customer
    says: i want to buy the sony
    size: 27
    examples:
      - i want to buy the sony
      - i art to buy the canon eos
      - i art to buy the sony alpha
      - in want to buy the sony
      - is want to buy the sony
      - i want to buy the sony alpha
      - i art to buy the sony
  okay_i_think_i_ll_buy_2:
    role: customer
    says: okay i think i'll buy the nikon
    size: 27
    examples:
      - okay i think i'll buy the nikon
      - okay i think i'll bulb nikon
      - okay i think popular buy the nikon
      - okay i think there buy the nikon coolpix
      - okay and in think i'll buy the nikon coolpix
      - okay i think i'll buy then nikon colors
      - okay i think i'll buy they nikon colors
      - okay i think buy the nikon
      - okay i think i'll but the nikon coolpix
      - okay i think i'll buy they nikon coolpix
      - okay i think i'll buy the nikon coolpix
      - i think i'll buy the nikon
  can_you_tell_me_about_this_2:
    role: customer
    says: can you tell me about this canon
    size: 26
    examples:
      - tell me this sorry
      - can you uh tell me about you the eos
      - cats you tell me this any
      - cats you tell me about them canon eos
      - can you tell me about then canon lots
      - tell me this canon
      - canon you tell me about this control
      - can you uh tell me about this canon
  tell_me_about_the_alpha:
    role: customer
    says: tell me about the alpha
    size: 26
    examples:
      - tell me about the alpha
      - what about he
      - what about alpha
      - tell me about he canon
      - tell me about alpha
      - tell me about he alpha
      - me about the alpha i
  tell_me_around_the_eos:
    role: customer
    says: tell me around the eos
    size: 26
    examples:
      - tell me around the eos
      - excellent show around who snapshots often shoot
      - around this bye yes need great dslr everything
      - have something autofocus around equipped you favorite
      - up around stopping into her kids
      - sony and filters have effects iso around
      - two think something around excellent use from
      - coming around want her photos everything
      - as heavy know around tell one some her
      - had around who yeah anything our silver at
      - what around this sony
      - shoot me around favorite modes black at
      - uh point who see around stopping
      - around i to have something preset
      - me around they in coolpix
      - hello me around this can
      - had around the canon
      - that around this and
      - what around the nikon
      - tell he around the eos
  i_want_to_buy_this_sony:
    role: customer
    says: i want to buy this sony
    size: 26
    examples:
      - pictures hmm buy want fine
      - i and want to buy sony
      - want to buy sony
  i_m_a_pretty_experienced_photographer:
    role: customer
    says: i'm a pretty experienced photographer
    size: 25
    examples:
      - i'm a pretty experienced photographer
      - purple will like pretty simple side way experienced other
      - weigh sensor experienced photographer all real hello two
      - i'm a pets excellent photographer
      - i'm at pretty experienced
      - i'm a experienced photographer
      - i'm a pets experienced photographer
      - i'm a pretty experienced photography
      - i'm um a pretty experienced photographer
      - pretty experienced photographer
  does_it_have_preset_modes:
    role: customer
    says: does it have preset modes
    size: 25
    examples:
      - does it have preset modes
      - um it have the preset modes
      - modes it have preset so modes
      - um does it have preset modes
  is_this_camera_full_frame:
    role: customer
    says: is this camera full frame
    size: 25
    examples:
      - is this camera full frame
      - points full
      - full a
      - is this and camera full
      - full
      - is thank camera full frame
      - um is oh this camera full frame
      - um is this camera full frame
  what_about_the_canon_eos:
    role: customer
    says: what about the canon eos
    size: 25
    examples:
      - what about the canon eos
      - cats the canon eos
  um_does_this_camera_have_preset:
    role: customer
    says: um does this camera have preset modes
    size: 25
    examples:
      - um does this camera have preset modes
      - um does this camera have pet modes
      - does this camera have
      - um eos this camera have preset modes
      - does this camera have preset
      - does this camera have preset modes
  tell_me_out_this_sony:
    role: customer
    says: tell me out this sony
    size: 24
    examples:
      - tell me out this sony
      - say thanks out as have models go point retouch high
      - nothing just from two its more year out
      - white canon eos show good quite there out
      - eos shoot go out coming these eos into
      - how some out our simple thanks so
      - dslr sony an go love up preset be out than
      - at go even sorry out
      - let me and thank out it
      - out sony by everything heavy
      - kids out
      - taking years out tokyo
      - what out the sony
      - out out points sony outdoor coming
      - hello me out the eos
      - out see
      - your out
      - out then
      - tell you me out the alpha
      - tell come out the sony alpha
  and_how_much_is_this_camera:
    role: customer
    says: and how much is this camera
    size: 24
    examples:
      - and how much is this camera
      - and how much its that fine
      - and how much is at one
      - and how much is oh that
      - much is this
      - how much is this sony
      - how much is this canon
      - how much is this
      - how much is this camera
      - and how much is this canon
      - and how much is this
  and_is_this_pricey:
    role: customer
    says: and is this pricey
    size: 24
    examples:
      - and is this pricey
      - an trips class beauty scene do years pricey
      - could your trips let pricey around fancy
      - pricey canon white who people will
      - welcome modes our pricey than to mostly well
      - models their photos pricey okay beauty is
      - need good pricey with preset
      - models pricey tell anything
      - is thing canon pricey
      - and his at pricey
      - our pricey
      - pricey canon
      - and is the canon pricey
      - and is this control pricey
      - and this pricey
      - and is this canon pricey
      - is this pricey
  um_is_this_camera_a_point:
    role: customer
    says: um is this camera a point and shoot
    size: 24
    examples:
      - um is this camera a point and shoot
      - um is this camera a point
      - this camera a point and shoot
      - is this camera a point and shoot
  is_it_a_point_and_shoot:
    role: customer
    says: is it a point and shoot
    size: 24
    examples:
      - is it a point and shoot
      - over perfect high equipped full shoot
      - over be in artistic other look shoot
      - my scene my shoot over on
      - three look shoot perfect
      - um is um that come a point and shoot
      - is the control a point and shoot
      - up is it a point and a shoot
      - um is it a point and shoot
  and_are_there_scene_modes_on_2:
    role: customer
    says: and are there scene modes on the nikon coolpix
    size: 24
    examples:
      - and are there scene modes on the nikon coolpix
      - are there see modes on this
      - are other scene modes the nikon
      - and are the there scene modes in the nikon the
      - are here scene on the nikon coolpix
      - and are there scene modes on the a nikon
      - and are there see modes on canon eos
      - and so are there scene modes on the nikon coolpix
      - are there see modes on the nikon coolpix
      - are there scene modes on the nikon
      - and are there scene modes on the nikon
      - are there scene mode on the nikon coolpix
  does_this_have_a_full_frame:
    role: customer
    says: does this have a full frame sensor
    size: 24
    examples:
      - does this have a full frame sensor
      - huh are instead eh our sensor sensor show photography art
      - up artistic choice frame black full is i perfect sensor
      - mode sensor
      - and does this heavy all full frame sensor
      - and dog the sony are a full frame sensor
      - does the action a full frame sensor
      - does this a full frame sensor
      - and does this have a frame sensor
      - and does this have a full frame sensor
  what_colors_does_this_come_in:
    role: customer
    says: what colors does this come in
    size: 24
    examples:
      - what colors does this come in
      - does these come in friends
      - um does the does come in between colors
      - what colors does these come
      - um does these come in what
      - around that colors does this come in
      - does a this come in between colors
      - and what colors does this sony come in
      - white colors does this come in
      - and what colors does this come in
      - what colors does this come
      - what colors does this sony come in
  can_you_tell_me_about_the_4:
    role: customer
    says: can you tell me about the coolpix
    size: 24
    examples:
      - can you tell me about the coolpix
      - tell me about them sony
      - can the you tell me about them nikon the coolpix
      - can you tell me you about the coolpix
      - can you tell me about the in coolpix
      - can you tell me about them nikon coolpix
      - can so you tell me about the coolpix
      - can you tell me about the in
  what_s_this_canon_like:
    role: customer
    says: what's this canon like
    size: 24
    examples:
      - what's this canon like
      - this canon
      - this canon like
      - what's this canon like a
  thank_could_very_much:
    role: customer
    says: thank could very much
    size: 24
    examples:
      - points her many could beauty class glamour even
      - look artistic night you should could equipped
      - tell control like pink tokyo could cameras uh
      - could stopping and pretty iso uh
      - up could pricey glamour years
      - counter soccer could makes
      - heavy photograph some could
      - could nothing love it
      - your tell do could then coolpix
      - thank dslr their photograph more could them
      - on could for who glamour
      - of much could equipped what photographer
      - could looking your
      - very could no counter
      - those had could
      - tell control right pink else could
      - could night
      - could love
      - could much
  what_s_the_nikon_like:
    role: customer
    says: what's the nikon like
    size: 24
    examples:
      - what's the nikon like
      - what's the nikon love
      - shots the nikon like
      - what's the nikon
      - the nikon like
  is_this_cheap:
    role: customer
    says: is this cheap
    size: 23
    examples:
      - is this cheap
      - anything mostly soccer cheap before manually sports thing she
      - cheap shot photograph friends to canon work glamour
      - easy maybe him cheap eh good work
      - nighttime suitable course coming cheap effects
      - like nighttime about scene cheap some she much
      - iso appreciate later that cheap
      - eos as soccer cheap time
      - them work buy cheap
      - coming cheap glamour quite
      - really cheap some those let
      - glamour cheap shot like stopping
      - want cheap
      - is this on cheap
      - um iso this cheap
      - cheap
      - um is this cheap
  does_this_one_have_high_iso:
    role: customer
    says: does this one have high iso
    size: 23
    examples:
      - does this one have high iso
      - does their canon had high iso
      - dog one heavy high iso
      - does this one had high iso
      - and does this had high iso
      - do than one have high iso
      - does this one have high i iso
      - eos this one have high iso
      - one have high iso
      - and does this one have high iso
  are_there_art_filters_on_this:
    role: customer
    says: are there art filters on this one
    size: 23
    examples:
      - are there art filters on this one
      - there art long this one
      - are there art after on this one
      - art there art filters in this one
      - are there art colors on this one
      - are there art filters long it
      - are there art filters in that one
      - and are there art filters on you this one
      - are there art filters long this one
      - and are there art filters on this one
  can_i_control_everything_manually_on_2:
    role: customer
    says: can i control everything manually on the alpha
    size: 23
    examples:
      - the yes
      - everything yes well artistic pet
      - can hi control everything fully on that it later
      - and many hi control everything manually on so the action
      - and can hi control everything manually so on this camera
      - and cats i control everything manually on then sony alpha
      - can hi control everything manually on the any
      - and cats i control everything manually on the eos i
      - and can is control everything manually on the alpha
      - cats i control everything manually on the nikon
      - cats i control everything manually on the alpha
  and_can_i_take_long_exposure_2:
    role: customer
    says: and can i take long exposure shots with the eos
    size: 23
    examples:
      - and can i take long exposure shots with the eos
      - and can i have long excuse shots which the does
      - can i makes long excuse shots with the could
      - can i take long shots which the eos
      - and can i take long exposure the shots which that
      - can i take long excuse shots with this camera
      - and can i take long exposure shots a with he eos
      - and cats i take long exposure shots with the canon eos
      - i take long excuse shots with the sorry
      - can i take long exposure shots with the canon
      - cats i take long exposure shots with the canon
      - and can i take long exposure shots with the
      - and can i take long exposure shots with the canon eos
      - and can i take long exposure shots with the canon
      - can i take long exposure shots with the eos
  do_you_have_one_that_is_2:
    role: customer
    says: do you have one that is more full of preset modes
    size: 23
    examples:
      - do you have one that is more full of preset modes
      - in more landscape modes work introduce some
      - but mode more nikon hmm is frame
      - modes their in more between how
      - do you have one than as before full frame camera
      - mode more
      - you are one that is more full artistic modes
      - do you have one that is more full frame camera
      - do you have one that is more full of pretty modes
      - do you have one that is more full of art modes
      - do you have come that is more full of preset modes
      - do you have one that is more full of artistic modes
      - do you have one is more full of preset modes
  what_about_this_nikon:
    role: customer
    says: what about this nikon
    size: 23
    examples:
      - what about this nikon
      - about this nikon
      - what about this
  i_need_go_think_about_it:
    role: customer
    says: i need go think about it
    size: 23
    examples:
      - three use go retouch here be buy scene well often thing problem
      - everything his in around sorry go three weigh night
      - available my long white go something
      - go lots they could filters them
      - go nothing only more
      - see go counter subject
      - mode go camera yeah does travel
      - can thing go buy exposures
      - go different are
      - this your lot go around most travel
      - go after
      - be two go something
      - mostly go
      - in need go thank but it
      - go afternoon
      - effects see go yeah
      - go sony
      - from go
  okay_i_think_i_ll_buy_3:
    role: customer
    says: okay i think i'll buy the sony
    size: 23
    examples:
      - okay i think i'll buy the sony
      - only hi think i'll buy the sony
      - i think i'll buy the sony alpha
      - okay i think i'll buy the sony alpha
  okay_i_think_i_ll_buy_4:
    role: customer
    says: okay i think i'll buy the alpha
    size: 23
    examples:
      - okay i think i'll buy the alpha
      - shot buy think black
      - okay i think i'll beauty this action
      - okay i think i'll by he alpha
      - okay i think
      - okay i think i'll buy the in
      - okay i think i'll
      - okay i think i'll buy
      - okay i think i'll buy the
  i_ll_thank_it_over:
    role: customer
    says: i'll thank it over
    size: 23
    examples:
      - i'll thank it over
      - over about see exposure information outdoor take had
      - i'll thing its other
      - around year really at over
      - me many well see um silver over and
      - dog good frame one thanks over
      - over as
      - think thanks over
      - think at over
      - i'll it over oh
      - over had
      - it over
      - i'll thing it over
      - over
      - thank it over
      - i'll it over
      - i'll thank it
  i_know_cameras_well_i_ve:
    role: customer
    says: i know cameras well i've shot for years
    size: 23
    examples:
      - i know cameras well i've shot for years
      - i know cameras the i've shot for yeah
      - i know cameras well i've shoot for years
      - i know cameras well i've shot more years
      - new cameras well i've shot for years
      - cameras well i've shot for years
  okay_thanks_for_the:
    role: customer
    says: okay thanks for the
    size: 23
    examples:
      - okay thanks for the
      - thanks for the mention
      - okay thanks for uh the
      - okay thanks for the unfortunately
      - today thanks for the into
      - okay thanks for the into
      - today thanks for the
      - thanks for the
      - okay thanks for
  does_that_camera_have_preset_modes:
    role: customer
    says: does that camera have preset modes
    size: 23
    examples:
      - does that camera have preset modes
      - um does that camera oh have preset oh modes
      - does that camera have great modes
      - does that camera have buy mode
      - does that uh camera have preset modes
      - does that camera have
      - um does that camera have preset modes
  thanks_able:
    role: customer
    says: thanks able
    size: 22
    examples:
      - thanks able
      - sure no able red modes points any
      - having because able cats not
      - family many and able mirrorless in
      - browsing popular able are maybe
      - know him excuse able expensive
      - now able black scenes me
      - able photos really or because
      - everything pretty family able huh mode thank
      - user able red me we
      - something purple like able about
      - or able good hiking
      - snapshots preset autofocus able able fancy cameras in new
      - she what able these about
      - point real because able bulb
      - having popular able coolpix photos
      - able frame
      - able lot
      - see him shoot thank able information soccer
      - able
  does_this_canon_a_come_in:
    role: customer
    says: does this canon a come in silver
    size: 22
    examples:
      - silver her afternoon outdoor um counter modes
      - he as beauty that silver proper they do scene
      - iso iso silver more heavy
      - come trips appreciate but beauty osaka silver
      - okay silver see
      - and silver point outdoor
      - does the sony silver
      - colors have silver by outdoor afternoon
      - us does that one camera in silver
      - scenes silver
      - buy silver
      - full silver
      - take silver more
      - the eos camera in silver
      - does the canon camera in silver
      - silver
  and_does_this_have_high_iso:
    role: customer
    says: and does this have high iso
    size: 22
    examples:
      - and does this have high iso
      - dog the eos have high also
      - and does uh this sony are high also
      - and the in have high iso
      - does at have high iso
      - and this have high also
      - and does this you have high iso
      - does this have high iso
  are_there_scene_modes_on_it:
    role: customer
    says: are there scene modes on it
    size: 22
    examples:
      - are at
      - school not modes iso photographer there scene good
      - i scene
      - are
      - and are there scene modes the sony
      - scenes
      - and are there scene modes that on
      - are there scene modes the canon
      - and are there scene modes
  what_about_the_nikon_coolpix:
    role: customer
    says: what about the nikon coolpix
    size: 22
    examples:
      - what about the nikon coolpix
      - what about the nikon i coolpix
      - about the nikon coolpix
  i_want_to_buy_the_coolpix:
    role: customer
    says: i want to buy the coolpix
    size: 22
    examples:
      - i want to buy the coolpix
      - i want two they alpha
      - i want buy the and canon
      - i two buy the coolpix
      - is want to buy he nikon coolpix
      - i want two buy the nikon coolpix
      - i want to buy he coolpix
      - i want to buy you the coolpix
      - i want buy the coolpix
      - i want buy the sony
      - i want to buy the coolpix so
      - i want to buy he
  i_want_to_buy_the_alpha:
    role: customer
    says: i want to buy the alpha
    size: 22
    examples:
      - i want to buy the alpha
      - i want do buy them any alpha
      - i into buy the alpha
      - hi want do buy the alpha
      - i want to buy them alpha
      - i want to buy the alpha a
      - want to buy the alpha
  um_is_that_camera_full_frame:
    role: customer
    says: um is that camera full frame
    size: 22
    examples:
      - um is that camera full frame
      - um is that games full frame
      - is that camera frame
      - its that camera full frame
      - um is that camera full
      - is that camera full frame
  i_ll_take_the_coolpix:
    role: customer
    says: i'll take the coolpix
    size: 22
    examples:
      - i'll take the coolpix
      - i'll take the the stopping
      - sure take the coolpix
      - i'll take the control
      - i'll take the in
      - i'll take the stopping
  is_there_something_available_in_pink:
    role: customer
    says: is there something available in pink instead of this
    size: 21
    examples:
      - is there something available in pink instead of this
      - available by control sensor of
      - is there something available if great into of it
      - is there something available fine fine instead of the this camera
      - is there something available i think instead of thing
      - is there something available in purple into of that one
      - is something available in give instead of this
      - is there something available in white instead of that one
      - as these something available in pink instead often that camera
      - is there something available in fine instead of that camera
      - is there something available in purple instead of it
      - is there something available in instead of this camera
      - is there something available in white
      - is there something available pink instead of this
      - is there something available in purple instead of that one
      - is there something available in purple instead of this camera
      - is there something available in pink instead of this one
      - is there something available in purple instead of this
      - is there something available in pink instead of
  how_heavy_is_this:
    role: customer
    says: how heavy is this
    size: 21
    examples:
      - how heavy is this
      - show heavy is camera
      - how i heavy is this
      - how heavy is this you nikon
      - how heavy is this later
      - how heavy is this long
      - how heavy is this sony
      - how heavy is this canon
      - how heavy is this camera
  is_that_one_light:
    role: customer
    says: is that one light
    size: 21
    examples:
      - is that one light
      - is that one more
      - does that one light iso
      - is that one
      - um is that one light
  is_this_light:
    role: customer
    says: is this light
    size: 21
    examples:
      - is this light
      - stopping light control when expensive which right
      - it manual retouch light cameras before expert pet
      - kids light black your iso projects autofocus
      - appreciate light proper shoot long today
      - light stopping ring pet you your had
      - fancy retouching me pet light dslr an from to
      - his light kids an sony
      - exposure stopping light huh heavy
      - control cheap retouching light proper and
      - their light than shoot
      - is than one i light
      - is this long light it
      - you light
      - is the stopping light
      - um is i light
      - light
      - um is this light
  does_that_one_have_high_iso:
    role: customer
    says: does that one have high iso
    size: 21
    examples:
      - does that one have high iso
      - can everything then having iso equipped
      - and eos that one have iso
      - many does that come have high iso
      - many does that one have iso
      - and does that one have high iso
  um_does_this_camera_have_full:
    role: customer
    says: um does this camera have full manual control
    size: 21
    examples:
      - um does this camera have full manual control
      - modes this camera have full many control
      - um does this camera have full manual control so
      - this camera have full manual control
      - does this camera have full manual control
  does_the_canon_eos_come_in:
    role: customer
    says: does the canon eos come in red
    size: 21
    examples:
      - does the canon eos come in red
      - does you the canon eos come in white
      - does the canon eos come in black you
      - what cameras does the canon eos come in
      - um does the canon eos come in pink
      - does the canon eos come in silver
      - does the canon eos come in purple
      - um does the canon eos come in white
      - but does the canon eos come in red
      - does the canon eos come in black
      - um does the canon eos come in red
      - um does the canon eos come in silver
      - does the canon eos come in pink
  does_it_have_retouch_effects:
    role: customer
    says: does it have retouch effects
    size: 21
    examples:
      - does it have retouch effects
      - um does at later have retouch effects
      - does thing have retouch effects
      - um thank have retouch effects
      - does it have you retouch effects um
      - does have retouch effects
      - it have retouch effects
      - um does it have retouch effects
  what_about_the_eos:
    role: customer
    says: what about the eos
    size: 21
    examples:
      - what about the eos
      - about the eos
  what_about_the_sony:
    role: customer
    says: what about the sony
    size: 21
    examples:
      - what about the sony
      - what about sony
  what_s_this_sony_like:
    role: customer
    says: what's this sony like
    size: 21
    examples:
      - what's this sony like
      - fully this sony like
      - what this sony
  um_how_is_the_iso_on:
    role: customer
    says: um how is the iso on it
    size: 21
    examples:
      - um how is the iso on it
      - um shot the iso on it
      - um how a is the iso on it
      - the iso on it
      - how is the iso on it
  how_much_is_it:
    role: customer
    says: how much is it
    size: 20
    examples:
      - how much is it
      - and how much is it
      - but how
      - and shot much is their one
      - shot much is it
      - and how uh is it
      - show much is it
      - how
  is_this_a_dslr:
    role: customer
    says: is this a dslr
    size: 20
    examples:
      - its this many a dslr
      - is this a dslr
      - photographer kids black points dslr our thanks
      - different stopping does nikon photographer easy mode action dslr mention
      - dslr outdoors
      - um is this a dslr
      - want dslr photos today see models
      - or long sony dslr one dslr models people
      - out proper action dslr our stopping beauty
      - dslr
  and_does_it_have_high_iso:
    role: customer
    says: and does it have high iso
    size: 20
    examples:
      - and does it have high iso
      - does it have high iso
      - it have high iso
  um_does_that_camera_have_full:
    role: customer
    says: um does that camera have full manual control
    size: 20
    examples:
      - does the alpha give full manual canon
      - um does that camera have full manual control
      - does that camera have full manual control
      - does that camera have full manual
      - us does give full manual control
      - um does that camera give full manual control
      - does that camera full manual
      - um does that camera have full manual counter
  i_ll_take_the_eos:
    role: customer
    says: i'll take the eos
    size: 20
    examples:
      - i'll have the eos
      - i'll take and the eos
      - i'll are this nikon
      - i'll take um the control eos
      - us does the control eos come fine pink
      - i'll are the eos
  can_this_do_beauty_retouching:
    role: customer
    says: can this do beauty retouching
    size: 20
    examples:
      - can this do beauty retouching
      - and can this do beauty retouching
      - can this mention do beauty retouching
      - can at do beauty retouching
      - does something retouch beauty can artistic as by
      - and can their do beauty retouching
  does_this_camera_have_retouch_effects:
    role: customer
    says: does this camera have retouch effects
    size: 20
    examples:
      - um does this camera have retouch effects
      - does this camera have retouch effects
      - um does this camera give retouch effects
  does_this_have_retouch_effects:
    role: customer
    says: does this have retouch effects
    size: 20
    examples:
      - does this have retouch effects
      - does this hiking have retouch effects
      - um does this have retouch
      - um does this have retouch effects
      - this have retouching effects
      - this have retouch effects
      - um does this have retouch effects and
  do_you_have_one_that_is_3:
    role: customer
    says: do you have one that is more dslr
    size: 20
    examples:
      - do you have one that is
      - do you have one that is more very light
      - do you have one that is more dslr
      - do you have one that is more point and shoot camera
      - do you have one that is mode dslr
      - do you have thank is more all an red
      - do you have one that is more of artistic modes um
      - do you have one that is more user
      - do you have one that is are full of artistic modes
      - do you have one that is more on the
      - do you have one that is more oh on the expensive side
  what_about_the_nikon:
    role: customer
    says: what about the nikon
    size: 20
    examples:
      - what about the nikon
  tell_me_about_the_eos:
    role: customer
    says: tell me about the eos
    size: 20
    examples:
      - tell me about the eos
      - cats tell me about the eos
      - you tell me about the eos
  what_s_the_alpha_like:
    role: customer
    says: what's the alpha like
    size: 20
    examples:
      - what's the alpha like
      - what's then alpha like
      - what the alpha
      - the alpha like
      - alpha like
  is_that_camera_a_point_and:
    role: customer
    says: is that camera a point and shoot
    size: 20
    examples:
      - um is that camera a point and shoot
      - is that camera a point and shoot
      - um as that camera a oh point and school
      - dog you have come that his modes point and shoot camera
      - up is that camera a point and
      - its camera a point and shoot
  high:
    role: customer
    says: high
    size: 20
    examples:
      - high if uh their like mode i
      - or just high uh think
      - manual high
      - high her or landscape
      - uh high
      - high there
      - high
      - high them
      - by dog stopping high today but help
      - of yeah this stopping high
      - high outdoor
      - high shoot
      - any high
  and_how_good_is_the_autofocus:
    role: customer
    says: and how good is the autofocus on the canon
    size: 19
    examples:
      - how good is the autofocus on the canon eos
      - how shoot is the autofocus on this camera
      - and how good is the autofocus on the canon eos
      - and how good is the autofocus on the canon
      - autofocus on the canon
      - and how good is the autofocus on the you canon eos
      - know good is the autofocus on the and canon lots
      - how good is the about on the canon
      - shoot is the autofocus on the canon
      - and how good is the about on the canon
      - how shoot is the autofocus on this
  how_is_the_iso_on_that:
    role: customer
    says: how is the iso on that camera
    size: 19
    examples:
      - um how is the iso on that camera
      - um how his the iso an that camera
      - how is the iso on that camera
      - how um is the iso on that on
      - how his he iso long this
      - um how is the iso on that
      - how is and that camera
      - how his iso an that camera
      - how is they into on that camera
      - how is the iso on that come
      - um how his the iso in the coolpix
  and_is_that_one_easy_to:
    role: customer
    says: and is that one easy to just point and shoot
    size: 19
    examples:
      - is that one easy to just point and shoot
      - iso that one easy to just point and shoot
      - is that one easy to just point any shot
      - and is that one easy to just point and shoot
      - any is that one easy to just an shoot
      - and is that one easy to just points and shoot
      - many is that one easy to just points and shoot
  are_there_scene_modes_on_this_2:
    role: customer
    says: are there scene modes on this one
    size: 19
    examples:
      - are there scene modes on this one
      - and are there scene modes this one
      - and are there scene modes on this one
      - are there scene modes on one
      - are there scene does on this control
      - art there scenes does one that camera
      - are there scene modes on thank one
  and_are_there_art_filters_on_2:
    role: customer
    says: and are there art filters on the sony alpha
    size: 19
    examples:
      - and are there art filters on the alpha
      - and are there art filters on the sony alpha
      - are there art filters on the sony alpha
      - are there art filters on the alpha
      - are there at filters on the sony
      - and are there art filters on the sony
      - and there at filters on thing
      - are there art filters and on the sony
      - are i there art filters on the sony
      - are there art filters on the sony
  um_does_this_canon_have_full:
    role: customer
    says: um does this canon have full manual control
    size: 19
    examples:
      - does this canon have full manual control
      - um does this canon have full manual control
      - um does this canon have manual control
      - does this canon full manual control
      - does them canon have full manual control
      - um does canon have full manual control
      - does this canon the have full manual control
      - um does the canon have full manual
      - um does the canon have full manual control
      - does this canon heavy full manual control
      - um so does canon have full manual control
  i_ll_take_this_nikon:
    role: customer
    says: i'll take this nikon
    size: 19
    examples:
      - i'll take this nikon
      - i'll take this
  um_does_the_sony_alpha_come:
    role: customer
    says: um does the sony alpha come in silver
    size: 19
    examples:
      - um does the sony alpha come
      - does the sony alpha come in silver
      - does the sony alpha come in different colors
      - um does the sony alpha come in pink
      - does the sony alpha come if red
      - does the sony alpha come in white
      - does the sony alpha come in red
      - does the sony alpha come in pink
      - um does the sony alpha come in different colors
      - um does the sony alpha come in purple
      - um does the sony alpha come in silver
      - does the sony alpha come in black
  um_does_the_alpha_come_in:
    role: customer
    says: um does the alpha come in pink
    size: 19
    examples:
      - um does the alpha come in white
      - um does he alpha come if pink and
      - um does the alpha come in silver
      - does the alpha come in black
      - does the alpha come in pink
      - does the alpha come if pink
      - does the alpha come in white
      - um does the long alpha come in white
      - um does the alpha come in pink
      - um does the alpha come in purple
      - alpha come in red
      - um does he alpha come in the red
      - does the alpha come in silver
      - um does oh the alpha come in pink
      - um does the alpha come in red
  does_the_nikon_coolpix_come_in:
    role: customer
    says: does the nikon coolpix come in pink
    size: 19
    examples:
      - does the nikon coolpix come in purple
      - does the nikon coolpix come in red
      - um does the nikon coolpix come in pink
      - does the nikon coolpix come in black
      - um does the nikon coolpix come in red
      - does the nikon coolpix come in white
      - does the nikon coolpix come in pink
      - um does the nikon coolpix come in sure
      - um does the nikon coolpix come in purple
      - up does the nikon coolpix come in white
      - um does the nikon coolpix come in white
  um_does_this_canon_come_in:
    role: customer
    says: um does this canon come in black
    size: 19
    examples:
      - um does this canon come in black
      - um does this canon come in white
      - um does this canon come in pink
      - eos this canon come in never
      - does this canon come in black
      - um does this canon come in silver
      - does this canon come in white
      - does this canon come in
      - um does this canon come in over
      - does this canon come in red you
      - does this canon come in red
      - um does this canon come in
      - um does come in never
  can_this_one_do_beauty_retouching:
    role: customer
    says: can this one do beauty retouching
    size: 19
    examples:
      - and can this one do beauty retouching
      - can this one do beauty retouching
      - can the colors do buy stopping
      - and can this nikon beauty stopping
      - this one beauty retouching
      - and can this one do buy stopping
      - and can one i do beauty retouching
      - one beauty year sorry
  and_can_this_sony_do_beauty:
    role: customer
    says: and can this sony do beauty retouching
    size: 19
    examples:
      - and can this sony do beauty retouching
      - can this sony do beauty retouching
      - beauty thanks have lots
      - beauty
      - and cats this sony do beauty studying
      - cats this sony do beauty retouch
      - how beauty as this sony
      - beauty than
  can_this_camera_do_long_exposure:
    role: customer
    says: can this camera do long exposure
    size: 19
    examples:
      - can this hiking do long exposure
      - can this camera do long exposure
      - um can this camera do long exposure
      - camera do long exposure
      - um can this camera do long exposure the
      - can you camera do long exposure
  tell_me_about_the_nikon_coolpix:
    role: customer
    says: tell me about the nikon coolpix
    size: 19
    examples:
      - you tell me about the nikon coolpix
      - tell me about the nikon coolpix
      - tell me about the nikon coolpix a
      - cats you tell me about the nikon coolpix
  what_s_the_canon_eos_like:
    role: customer
    says: what's the canon eos like
    size: 19
    examples:
      - what's the canon eos it like
      - the canon eos like
      - what's the canon eos like
      - a eos from white is
      - have he canon a eos
  how_is_the_iso_on_the:
    role: customer
    says: how is the iso on the sony alpha
    size: 19
    examples:
      - how is the iso on the sony alpha
      - how is the also on the sony alpha a
      - um how is the iso on the sony alpha
      - how is the iso on the sony
      - how his the iso on the sony alpha
      - how is the iso an the sony alpha
      - um i how is the iso on the sony alpha
      - um how is the iso on the sony
      - is the iso on the sony alpha
  nothing:
    role: customer
    says: nothing
    size: 18
    examples:
      - nothing day anything sports everyday
      - bye coolpix manually nothing does most artistic
      - i'm just nothing
      - long osaka snapshots nothing
      - as her nothing over maybe day his give today
      - beginner work manually nothing say expert
      - come points her nothing me
      - we mirrorless nothing black sensor real
      - some autofocus use canon dslr will shot nothing snapshots
      - preset be nothing snapshots manual
      - nothing of
      - landscape nothing
      - maybe mirrorless nothing even photography
      - nothing
      - nothing exposures
      - nothing having manual later buy
      - photographer nothing over to have browsing
  does_this_weigh_a_lot:
    role: customer
    says: does this weigh a lot
    size: 18
    examples:
      - and does this weigh a lot
      - does this weigh a lot
      - does that weigh a lot
      - does the alpha weigh a lot
      - at coming me weigh point
      - does a this weigh a lot
      - which snapshots weigh can something bye weigh see
      - their looking they silver coming manually weigh
      - many does the alpha weigh a lot
  how_is_the_iso_on_this_2:
    role: customer
    says: how is the iso on this one
    size: 18
    examples:
      - um how is the iso on this one
      - um how is you the iso on this um one you
      - how is the iso on this one
      - how its the iso on that
      - how its the iso on this one
      - is the iso on this one
      - um a how its the iso on oh the sony alpha
      - how is the iso on this the one
      - how is the um iso an this one
      - is the iso one this
      - how is the i iso on this one
  is_it_pricey:
    role: customer
    says: is it pricey
    size: 18
    examples:
      - is it pricey
      - its appreciate go give pricey soccer
      - and is it pricey
      - pricey high modes soccer me
      - as pricey
      - you information pricey her coming soccer excuse year coolpix
  does_this_have_bulb_mode:
    role: customer
    says: does this have bulb mode
    size: 18
    examples:
      - um does this have bulb mode
      - does this canon have bulb mode
      - does this have bulb mode
      - um does this so mention have bulb modes
      - um dog this have bulb modes
      - um does this nikon have bulb mode
      - does the canon have bulb
      - does what have bulb mode
      - does this nikon have bulb mode
  um_does_this_long_have_modes:
    role: customer
    says: um does this long have modes
    size: 18
    examples:
      - had mode
      - mode
      - mode our
      - say modes iso modes course any
      - them photos easy them night mode modes filters these
      - modes manually
      - um modes this one have action modes
      - most at mode filters be
      - modes
      - um does have but modes
      - do their canon have modes
      - and are here modes an this uh
      - that modes does easy modes two
      - do camera have modes
      - does the canon had modes
      - point iso modes stopping point look
      - nikon modes manual modes cats me
      - um does this long have modes
  does_that_one_have_a_full:
    role: customer
    says: does that one have a full frame sensor
    size: 18
    examples:
      - does that one have a full frame sensor
      - and does that one have a full frame sensor
      - does that one have a full frame version
      - and eos that one have a the full frame sensor
      - any does that one have a full frame sensor
      - does that one as full frame sensor
  does_it_have_a_full_frame:
    role: customer
    says: does it have a full frame sensor
    size: 18
    examples:
      - does it have a full frame sensor
      - does it have i a full frame afternoon
      - around does it have a full frame sensor
      - and does it have a full frame sensor
      - does this canon heavy a full frame afternoon
      - and does it have a bulb frame sensor
      - it have a full frame sensor
  and_can_i_control_everything_manually_3:
    role: customer
    says: and can i control everything manually on that camera
    size: 18
    examples:
      - and can i control everything manually on that camera
      - and can i control everything manually on that
      - can i control everything manually on that camera
      - and is control everything manually an thank camera
      - can i control everything manually on that camera i
      - and can i colors everything manually on than camera
      - can i colors everything on that it camera
  can_this_camera_do_beauty_retouching:
    role: customer
    says: can this camera do beauty retouching
    size: 18
    examples:
      - can this camera do beauty retouching
      - and can this camera do beauty retouching
      - camera do beauty retouching
      - can this camera do beauty
      - and can camera do beauty retouching
      - can this camera do beauty stopping
      - can these camera do beauty retouching
  can_it_do_beauty_retouching:
    role: customer
    says: can it do beauty retouching
    size: 18
    examples:
      - can it do beauty retouching
      - and can it do beauty retouching
      - and can it do retouching
  does_this_one_have_retouch_effects:
    role: customer
    says: does this one have retouch effects
    size: 18
    examples:
      - um does this one have retouch effects
      - does this one have retouch effects
      - this one have retouch effects
      - does what one have retouch effects
      - um does their one have retouch effects
      - does this one have retouch
  can_i_get_this_in_red:
    role: customer
    says: can i get this in red
    size: 18
    examples:
      - can i if get the alpha um in red
      - i get this long in black
      - can i get this long in red
      - can i get this in red
      - and can i get this in red
      - many can i get this in red
      - can in get on an red
      - can in get this in red
      - can get this in oh red
      - can in get that camera red
  and_can_is_the_canon_in:
    role: customer
    says: and can is the canon in red
    size: 18
    examples:
      - think very red eos
      - coming much osaka mode something red
      - she cats they dslr red
      - we him action red
      - information his red mode much
      - sony action red show dog hello red
      - cats how red let this than be all
      - at red
      - models proper thank red manually
      - new thank red night he photos equipped
      - red
      - red pricey
      - um does they action come in red
      - red camera
  can_this_one_do_long_exposure:
    role: customer
    says: can this one do long exposure
    size: 18
    examples:
      - um can this one do long exposure
      - um can this one no long exposure
      - um can their one does long exposure you
      - up can this one do long exposure
      - can this one do long exposure
      - us can thing one does long exposure
  um_can_that_one_do_long:
    role: customer
    says: um can that one do long exposure
    size: 18
    examples:
      - um can that one do long exposure
      - can that one do long exposure
      - um can that one do
      - can that one do
      - um can that one
      - um can that one do long
  what_about_this_canon:
    role: customer
    says: what about this canon
    size: 18
    examples:
      - what about this canon
      - about this canon
  tell_me_about_the_coolpix:
    role: customer
    says: tell me about the coolpix
    size: 18
    examples:
      - tell me about the coolpix
      - you tell me about the coolpix
      - tell me about coolpix
  can_you_tell_me_about_the_5:
    role: customer
    says: can you tell me about the eos
    size: 18
    examples:
      - can you tell me about the eos
      - can you tell me so the many
      - can you tell me about the
  what_s_the_nikon_coolpix_like:
    role: customer
    says: what's the nikon coolpix like
    size: 18
    examples:
      - what's the nikon coolpix like
      - the nikon coolpix like
      - what's the nikon coolpix um like
  what_s_the_sony_alpha_like:
    role: customer
    says: what's the sony alpha like
    size: 18
    examples:
      - what's the sony alpha like
      - use the sony alpha like
      - what's the sony alpha
      - what the sony alpha
  okay_i_think_i_ll_buy_5:
    role: customer
    says: okay i think i'll buy the coolpix
    size: 18
    examples:
      - okay i think i'll buy the coolpix
      - okay i i'll buy the nikon coolpix
      - okay i i'll buy the coolpix
      - i think i'll buy the coolpix
      - okay i i'll buy the canon eos
  okay_i_think_i_ll_buy_6:
    role: customer
    says: okay i think i'll buy the eos
    size: 18
    examples:
      - okay i think i'll buy the eos
  um_does_this_camera_have_artistic:
    role: customer
    says: um does this camera have artistic modes
    size: 18
    examples:
      - um this camera have artistic modes
      - does this camera have artistic modes
      - um modes this and camera have artistic modes
      - um does this camera have artistic modes
      - um does this camera have artistic
      - um dog this camera a have artistic modes
      - um does this camera artistic modes
  um_is_the_alpha_light:
    role: customer
    says: um is the alpha light
    size: 18
    examples:
      - um is the alpha light
      - is the alpha light
      - iso it and light
      - light the alpha red she
      - is the sorry alpha light
      - um is the i alpha so light
      - um is the sony alpha light
      - light the over expensive
      - um is this sony light
      - eos the alpha have light iso
      - um is the sony light
  there:
    role: customer
    says: there
    size: 17
    examples:
      - there
      - him there
      - stopping say kids there something
      - kids there
  is_this_heavy:
    role: customer
    says: is this heavy
    size: 17
    examples:
      - is this the heavy
      - is the control heavy
      - full equipped time let lot heavy could
      - is this heavy
      - is the does heavy
      - light lot heavy
      - is heavy
      - heavy
      - could this heavy no new canon
      - control instead about heavy really exposure beauty
      - heavy you
      - heavy new
      - um is this heavy
      - if your beauty for those heavy
  and_how_heavy_is_the_canon:
    role: customer
    says: and how heavy is the canon eos
    size: 17
    examples:
      - and how heavy is the canon eos
      - and how heavy is the eos
      - eos the canon eos um heavy a full frame mention
      - how heavy is the canon
      - and how heavy is the canon
      - how heavy is the eos
      - the eos heavy
      - how heavy is the canon eos
      - is the eos heavy
      - does the eos heavy a tell sensor
  um_how_many_autofocus_points_does:
    role: customer
    says: um how many autofocus points does the
    size: 17
    examples:
      - how many autofocus points does the also have
      - um how many autofocus points does the canon have
      - um how many autofocus dog it have
      - um how many autofocus points eos this hiking have
      - um how many autofocus points
      - um how many action points do this um camera it give
      - um how many autofocus points does the canon
      - but how autofocus points eos this
      - um how many autofocus points does the
      - how many autofocus points does the have
      - how many autofocus points does the
      - um how many autofocus points thing have
      - um how many autofocus points does
      - um how many autofocus dog he coolpix have
  um_how_many_autofocus_points_does_2:
    role: customer
    says: um how many autofocus points does this one have
    size: 17
    examples:
      - um how many autofocus points does this one have
      - how many autofocus points does this one have
      - um how many autofocus points does you these one have
      - how many autofocus points that one have
      - how many autofocus points and does this one have
      - how many autofocus its does this one oh have
  how_good_is_the_autofocus_on_3:
    role: customer
    says: how good is the autofocus on that one
    size: 17
    examples:
      - how is the so on that one
      - and how could is the autofocus on that
      - is the so on and this canon
      - and how go is the so autofocus on i eos
  and_how_good_is_the_autofocus_2:
    role: customer
    says: and how good is the autofocus on this canon
    size: 17
    examples:
      - and how good is they on this
      - and how good is the autofocus on this one
      - and how good is the autofocus on this canon
      - and how good is the autofocus on this camera
      - how good is the autofocus this canon
      - how good is the autofocus on this canon
      - and how good is the autofocus on this
      - and how good is the autofocus on this long
  how_much_is_that_camera:
    role: customer
    says: how much is that camera
    size: 17
    examples:
      - how much is that camera
      - much is that camera
      - how much is that later
      - and how much is that camera
      - how much is camera
      - how much is that
  is_this_camera_easy_to_just:
    role: customer
    says: is this camera easy to just point and shoot
    size: 17
    examples:
      - and is this camera easy to just point and shoot
      - is this camera easy to just point and shoot
      - camera easy to just point and shoot
      - this camera as to just point and shoot
      - is these camera easy to just point and shoot
  and_is_it_easy_to_just:
    role: customer
    says: and is it easy to just point and shoot
    size: 17
    examples:
      - and and his it easy to just point and shoot
      - is it easy to just point and shoot
      - and is it easy to just point and shoot
      - it easy to just point and shoot
      - and is it easy to just point and
      - is it easy to just and shots
      - is it easy to just coming shoot
  um_is_this_canon_a_point:
    role: customer
    says: um is this canon a point and shoot
    size: 17
    examples:
      - um is this at point and shoot
      - is this canon a point and shoot
      - this canon a point and shoot
      - is a point and shot
      - is them alpha a point and shots
      - um is this canon a point and shoot
      - um is this canon at point and shots
      - as canon a point shoot
  and_is_this_a_proper_dslr:
    role: customer
    says: and is this a proper dslr camera
    size: 17
    examples:
      - is this a proper dslr camera
      - his this a proper dslr cameras
      - and is this a proper dslr camera
      - its this a proper dslr
      - and its this proper
      - and is this a proper models later
      - proper
      - and his this a proper dslr camera
      - browsing is proper
      - and is that games a proper models camera
  and_does_this_camera_have_high:
    role: customer
    says: and does this camera have high iso
    size: 17
    examples:
      - and does this camera have high iso
      - does this camera have high iso
      - and does thank camera have high iso
      - does this camera have high
  are_there_art_filters_on_that:
    role: customer
    says: are there art filters on that camera
    size: 17
    examples:
      - are there filters on this
      - able there filters on that camera
      - are there art filters on that camera
      - and are there art filters you on that camera
      - there art filters on that camera
      - and are there art filters on that camera
      - and are other art filters on then long all
      - have other art filters on it
      - able other art filters on that camera
  does_this_camera_have_a_full:
    role: customer
    says: does this camera have a full frame sensor
    size: 17
    examples:
      - does this camera have a full frame sensor
      - does these camera are a oh full frame sensor
      - and does this camera have a full frame sensor
      - which control sensor able here retouching camera or there his
      - that and camera have a full frame
      - and does camera have a full frame
      - does this um camera have frame sensor
      - and does this camera have a full frame beginner
  um_does_this_one_have_full:
    role: customer
    says: um does this one have full manual control
    size: 17
    examples:
      - um modes this one have full manual control
      - um does this one have full manual control
      - does this one have full control
      - does this one have full manual control
      - um modes the canon have full control
      - does than are full an control
      - do this one have full manual control
      - um does this one have full an control
  maybe_i_ll_come_back:
    role: customer
    says: maybe i'll come back
    size: 17
    examples:
      - maybe i'll come back
      - maybe i'll come back after
      - maybe i'll uh come back
      - maybe i'll come back camera
      - maybe i'll come back cameras
      - back good can
      - back
      - maybe i'll come back counter
      - time back
  does_this_come_in_different_colors:
    role: customer
    says: does this come in different colors
    size: 17
    examples:
      - um does this come in different colors
      - um does it come in different colors
      - um does this come in you different colors
      - um does oh this camera come different colors
      - does it come in different colors
      - does this come in different colors
      - does they nikon stopping come in different colors
      - does the mention could come in different colors
      - does this canon in different colors
      - does this come different colors
      - does so the canon in different colors a
      - in different colors
  can_i_take_long_exposure_shots:
    role: customer
    says: can i take long exposure shots with it
    size: 17
    examples:
      - can i take long exposure shots
      - can i take long exposure shots with it
      - and can i take long exposure shots with it
      - can i take long exposure shots with than camera
      - can i long exposure shots with it
      - and can i take long exposure shots
      - and can i take long exposure
  can_this_camera_do_bulb_exposures:
    role: customer
    says: can this camera do bulb exposures
    size: 17
    examples:
      - and can this camera do bulb exposures
      - can this camera do bulb exposures
      - can this camera do bulb
      - and this camera do bulb exposures
  what_about_the_sony_alpha:
    role: customer
    says: what about the sony alpha
    size: 17
    examples:
      - what about the sony alpha
      - about the sony
      - about the sony alpha
      - are the sony alpha
      - what about um the sony alpha
  can_you_tell_me_about_this_3:
    role: customer
    says: can you tell me about this sony
    size: 17
    examples:
      - can you tell me about this sony
      - can you tell me um about this sony
  i_want_to_buy_this_canon:
    role: customer
    says: i want to buy this canon
    size: 17
    examples:
      - i want to buy this canon
  think_it_over:
    role: customer
    says: think it over
    size: 17
    examples:
      - think it over
      - think it
      - new think it over
      - three think it over
      - how think it over
      - would think it over
      - think
      - autofocus think it over
      - not think it over
  okay_for_the_information:
    role: customer
    says: okay for the information
    size: 16
    examples:
      - okay think for the information
      - information one look so think
      - okay for the information
      - now favorite come information looking no coolpix preset
      - information travel
      - for the information
      - information silver
      - think back them nikon information
      - information look shots
      - information
  you_very_much:
    role: customer
    says: you very much
    size: 16
    examples:
      - you very much
      - than you very much
      - you very much so
      - very much
      - that you very much
  does_this_camera_weigh_a_lot:
    role: customer
    says: does this camera weigh a lot
    size: 16
    examples:
      - and does this i camera weigh a
      - lots weigh thank who coming if okay be introduce
      - lots weigh thanks hiking into hello camera cheap
      - and does that camera weigh a lot
      - does that camera weigh a lot
      - and does this camera weigh a lot
      - does this camera high a lot
      - does this camera weigh a lot
      - this camera weigh a lot
  is_there_a_white_version_of_2:
    role: customer
    says: is there a white version of the coolpix
    size: 16
    examples:
      - and is there a white afternoon of thing sony
      - is there a white version of the alpha
      - and is there a so quite version of the coolpix
      - and its there a white version the coolpix
      - a white version of the alpha
      - is there a white version of the nikon
      - and is there a white version of the coolpix
      - is there a white version of the coolpix
      - and is there a white version on the nikon coolpix
      - is there a white version of the nikon coolpix
      - and is there a white afternoon of the coolpix
  i_ll_pink_it_over:
    role: customer
    says: i'll pink it over
    size: 16
    examples:
      - i'll pink it
      - artistic thank want pink can osaka
      - want pink those night in no points
      - pink outdoor
      - um is this a pink and shoot
      - pink cheap
      - i'll pink it her
      - is it a pink and school
      - i'll pink it over
      - i'll pink over
      - pink
      - is that a one a pink and shoot
      - i'll pink if over
  and_how_heavy_is_this:
    role: customer
    says: and how heavy is this
    size: 16
    examples:
      - and how heavy is this
      - and how heavy is this camera
      - and how heavy is camera
      - and how heavy is one
      - and
      - and how heavy is i
      - and how heavy than camera
  how_many_autofocus_points_does_it:
    role: customer
    says: how many autofocus points does it have
    size: 16
    examples:
      - how many autofocus points does it have
      - many how have its it
      - um how many autofocus points does it have
  is_this_one_pricey:
    role: customer
    says: is this one pricey
    size: 16
    examples:
      - is this one pricey
      - and is this one pricey
      - is that one pricey
      - could had any problem him them stopping cats so pricey camera
      - and is that one pricey
      - photographer thanks no pricey black if problem one cats
  is_that_camera_easy_to_just:
    role: customer
    says: is that camera easy to just point and shoot
    size: 16
    examples:
      - is that camera easy to just point and shoot
      - and is that camera easy to just point and shoot
      - and is that camera easy to just
      - is that camera easy just point and shoot oh
      - as that camera easy to just point and shoot
  um_is_the_nikon_coolpix_a:
    role: customer
    says: um is the nikon coolpix a point and shoot
    size: 16
    examples:
      - is the nikon coolpix a point and shoot
      - is the coolpix a point
      - um is the a coolpix a point and shoot
      - um is the nikon coolpix a point and shoot
      - um is the coolpix a point and shoot
      - um is a point and shoot
      - is the coolpix a point and shoot
      - um is the coolpix as points and shoot
      - um is a the coolpix a point and shoot it
      - um is the coolpix a point and shoot and
  is_this_one_a_proper_dslr:
    role: customer
    says: is this one a proper dslr camera
    size: 16
    examples:
      - is you this one a proper dslr camera
      - as this one a proper dslr camera
      - and is this one a proper dslr camera
      - one a proper dslr camera
      - is this one a proper dslr camera
      - around this one a proper dslr camera uh
      - is this one a i proper dslr camera
      - is what one a proper dslr camera
      - is this one a proper dslr later
  is_this_mirrorless:
    role: customer
    says: is this mirrorless
    size: 16
    examples:
      - is this mirrorless
      - um is this mirrorless
      - mirrorless
      - preset he than mirrorless
      - he mirrorless we red uh
      - its this mirrorless
      - well how show mirrorless shots
      - mirrorless beauty
      - mirrorless scene would their love
      - looking mirrorless shots come around way would equipped filters
      - first everyday pets filters hmm shot only does if mirrorless soccer
      - it take mirrorless soccer autofocus will maybe does back
      - appreciate mirrorless scene from
  does_that_camera_have_bulb_mode:
    role: customer
    says: does that camera have bulb mode
    size: 16
    examples:
      - um does that camera have bulb mode
      - does that camera have bulb mode
      - that cameras have bulb mode
      - um does this camera have bulb mode
      - does this camera have bulb mode
  does_that_one_have_artistic_modes:
    role: customer
    says: does that one have artistic modes
    size: 16
    examples:
      - does that one have artistic modes
      - um does that one have artistic modes
      - us does that one have artistic modes
  does_it_have_artistic_modes:
    role: customer
    says: does it have artistic modes
    size: 16
    examples:
      - does it have artistic modes
      - um does it have artistic modes
      - does it have artistic
      - um does it have artistic
      - um does it are artistic modes
      - it have artistic modes
  and_are_there_scene_modes_on_3:
    role: customer
    says: and are there scene modes on that camera
    size: 16
    examples:
      - are there scene modes on that camera
      - and are there scene modes on that camera
      - are there scene on that camera
      - and are there scene it modes on that camera
  um_is_this_full_frame:
    role: customer
    says: um is this full frame
    size: 16
    examples:
      - um is this full and frame
      - um is this full frame
      - is this full frame
      - uh is this full frame
      - frame points bulb me afternoon
      - just fully frame point expert he modes red
      - is i full frame
  and_can_i_control_everything_manually_4:
    role: customer
    says: and can i control everything manually on the nikon
    size: 16
    examples:
      - and can i control everything manually on the coolpix
      - and can i control everything manually on the nikon coolpix
      - and can i control everything manually on the nikon and
      - can i canon everything manually on the nikon coolpix
      - can i control everything manually on the nikon
      - and can i control everything manually on the nikon
      - and can oh i colors anything manually on the eos
      - and can control anything manually on the nikon coolpix
      - can i control everything manually on the coolpix
  can_i_control_everything_manually_on_3:
    role: customer
    says: can i control everything manually on that one
    size: 16
    examples:
      - and can i control everything manually on that one
      - can i control everything manually on that one
      - control everything manually on that one
  i_ll_take_this_sony:
    role: customer
    says: i'll take this sony
    size: 16
    examples:
      - i'll take this sony
      - i'll so take this sony
  does_the_nikon_come_in_red:
    role: customer
    says: does the nikon come in red
    size: 16
    examples:
      - um does the nikon come in red
      - does the nikon come in silver
      - does the nikon come in red
      - does the nikon come in pink
      - nikon come
      - does the nikon come in black
      - um does the nikon come in black
      - does the nikon come in purple
      - um does the nikon come in purple
      - does the nikon come in
  um_does_this_nikon_come_in:
    role: customer
    says: um does this nikon come in black
    size: 16
    examples:
      - um does this nikon come if white
      - does this nikon come in pink
      - um does this nikon come in red
      - does this nikon come in silver
      - um does this nikon come in black
      - dog this nikon come in black
      - does this nikon come in black
      - um does this nikon come in white
      - um does nikon come in pink
      - um does this nikon come in silver
      - does this nikon come in red
      - um does this nikon come pink
      - um does nikon come in black
  um_can_that_camera_do_long:
    role: customer
    says: um can that camera do long exposure
    size: 16
    examples:
      - can that camera do long exposure
      - um can that camera do long exposure
      - um that camera do long exposure
      - um can that fine do long exposure
  can_it_do_long_exposure:
    role: customer
    says: can it do long exposure
    size: 16
    examples:
      - many it do long i exposure
      - can it do long exposure
      - can do long exposure
      - um can it do long exposure
      - can it do long
      - um can it long exposure
      - um cats it do long exposure
  tell_me_about_this_canon:
    role: customer
    says: tell me about this canon
    size: 16
    examples:
      - tell me about this canon
      - me about this canon
  i_want_to_buy_this_nikon:
    role: customer
    says: i want to buy this nikon
    size: 16
    examples:
      - i want to buy this nikon
      - is want you to buy this nikon
      - to buy this nikon
      - hi want to buy um this nikon
      - nikon buy
      - if to buy they nikon coolpix
      - i buy this nikon
  okay_i_think_i_ll_buy_7:
    role: customer
    says: okay i think i'll buy this sony
    size: 16
    examples:
      - okay i think i'll buy this sony
      - okay i think coolpix this sony
      - okay i think i'll buy their sony
      - only i thing i'll buy this sony
      - okay i think should buy this sony
      - okay is think i'll buy these sony
      - okay i think i'll buy this in
  than_bye:
    role: customer
    says: than bye
    size: 16
    examples:
      - take bye
      - than bye
      - think bye
      - bye
      - think bye so
      - if bye
  on_hiking:
    role: customer
    says: on hiking
    size: 16
    examples:
      - much hiking
      - on hiking
      - then hiking
      - hiking never
      - lots hiking thing counter
      - so hiking do uh travel
      - what glamour the hiking coolpix
      - um does the hiking come in what
      - us manually points school perfect hiking soccer
      - is he hiking one of cameras
      - about expensive hmm everyday to hiking
      - exposure hiking good of
      - hiking soccer for suitable their
      - bye long experienced need points hiking thing soccer
      - eh or coming to hiking
  um_is_that_camera_heavy:
    role: customer
    says: um is that camera heavy
    size: 16
    examples:
      - is that camera heavy
      - is that camera
      - um is that camera heavy
      - is that camera help
      - um is that the fine heavy
      - how is that camera
      - um is that camera
      - many heavy is that camera
  and_does_that_camera_have_a:
    role: customer
    says: and does that camera have a full frame sensor
    size: 16
    examples:
      - and does that camera have a full frame sensor
      - does that camera have a frame version
      - does that camera have a full frame sensor
      - and does that have a full frame sensor
      - does that camera have a tell sensor
  is_there_something_dslr_instead_of:
    role: customer
    says: is there something dslr instead of this
    size: 15
    examples:
      - pricey that coming travel dslr to something
      - is there something dslr instead of this
      - real appreciate maybe do dslr something bulb think three only
      - something him
      - something mention something about mostly manually
      - is there something dslr instead of it
      - something about choice night out help
      - is there something dslr instead of this camera
      - is there something dslr instead of their camera
      - is there something dslr instead of that one
      - buy anything retouching mirrorless dslr something by thank should experienced
      - by love for something our
  um_is_this_camera_heavy:
    role: customer
    says: um is this camera heavy
    size: 15
    examples:
      - um is this camera heavy
      - is this camera heavy
      - is camera heavy
  is_that_one_a_point_and:
    role: customer
    says: is that one a point and shoot
    size: 15
    examples:
      - um is that one a point and shoot
      - is that one a point and shoot
      - that one a point and shoot
      - is and that one a point and shoot
  um_is_this_one_a_point:
    role: customer
    says: um is this one a point and shoot
    size: 15
    examples:
      - is this one a point and shoot
      - um is this one a point and shoot
      - one a point and shoot
  and_this_one_do_easy_nothing:
    role: customer
    says: and this one do easy nothing
    size: 15
    examples:
      - iso them canon easy a dslr
      - i'll the canon easy
      - easy around
      - photos easy one love just if than exposure effects
      - and as the nikon easy do but point and
      - easy
      - as easy
      - kids a exposure easy
      - can this one do easy retouching
      - can this one so do easy retouching
      - show autofocus to easy had get
      - and this one do easy nothing
      - thanks lot outdoors then easy had projects show lots fancy
  and_is_it_one_of_those:
    role: customer
    says: and is it one of those mirrorless cameras
    size: 15
    examples:
      - and is it one of those mirrorless cameras
      - it one of those mirrorless cameras
      - and is it one of those mirrorless
      - is it one of those mirrorless cameras
      - and is it one oh of those mirrorless cameras
  um_is_this_camera_light:
    role: customer
    says: um is this camera light
    size: 15
    examples:
      - um is this camera light
      - is this camera light
      - um the is this camera light uh
  is_it_light:
    role: customer
    says: is it light
    size: 15
    examples:
      - um is it light
      - is it light
      - but as it light
      - his it light
  are_there_scene_modes_on_the:
    role: customer
    says: are there scene modes on the sony alpha
    size: 15
    examples:
      - and are there scene modes on the sony alpha
      - are there scene modes on the sony alpha
      - are there scene modes on the sony
      - are there scene modes on sony alpha
      - and are there scene modes on the sony
      - scene modes on the sony alpha
      - are oh there scene modes on the sony alpha
  are_there_scene_modes_on_the_2:
    role: customer
    says: are there scene modes on the alpha
    size: 15
    examples:
      - are there scene modes on the alpha
      - are there scene modes on the many
      - and are there scene modes on the alpha
      - are there come modes i on it
      - are there scene modes on he alpha
      - and are there scene modes on the
      - an are there scenes modes on the sorry alpha
      - are there come modes on the could
      - are there scene modes on the
  are_there_scene_modes_on_the_3:
    role: customer
    says: are there scene modes on the canon
    size: 15
    examples:
      - able there scene modes on the canon
      - and are there scene modes on the canon
      - are there scene modes on the canon
      - are there scene modes on the canon eos
      - and are there scene modes on the canon eos
      - and have there scene modes on that long
      - able there scene modes i on the sony
      - and have there scene oh modes long that
      - and have there scene modes on the canon eos
  um_is_this_one_full_frame:
    role: customer
    says: um is this one full frame
    size: 15
    examples:
      - um is this one full frame
      - is this one full frame
      - is this one full uh frame
      - um is what one full frame
      - this one full frame
  um_is_it_full_frame:
    role: customer
    says: um is it full frame
    size: 15
    examples:
      - um is the it colors full frame
      - um is it full frame a
      - up is it full frame
      - um is it full frame
      - is it full frame
      - um its at full frame
      - it full frame
      - um it is you it full frame
      - its it full frame
  and_can_i_control_everything_manually_5:
    role: customer
    says: and can i control everything manually on the sony alpha
    size: 15
    examples:
      - and can i control everything manually on the sony
      - and can i control something manually on thing one so
      - and can i control everything manually on the sony alpha
      - and can i control everything manually an the sony alpha
      - can i control everything manually on the sony
      - and can i control something manually on the sony alpha
      - can i control it everything manually on the sony alpha
      - can i control everything manually on the sony alpha
  does_that_one_come_in_red:
    role: customer
    says: does that one come in red
    size: 15
    examples:
      - does that one come in red
      - does that one come in over
      - does that one come in friends
      - um does that one come in red
      - does that one come in
  um_does_that_one_come_in:
    role: customer
    says: um does that one come in black
    size: 15
    examples:
      - does that one come in black
      - um does at one come in different lots
      - um does that one come in black
      - um does at one come in black
  does_it_come_in_red:
    role: customer
    says: does it come in red
    size: 15
    examples:
      - uh it come in
      - does it come in red
      - does it come
      - um does it come oh in purple
      - it come in
      - does it come in
      - um does it come in black
      - does it come in purple
      - many what course eos it come in
      - does it come in black
      - um does it come in purple
  does_the_canon_lots_come_i:
    role: customer
    says: does the canon lots come i white
    size: 15
    examples:
      - modes that and one come i white
      - black retouch never white exposure silver art information
      - sony lot full okay white about
      - does the canon lots come i white
      - into iso dslr get white
      - um a then canon in white
      - their white
      - does it this can come an white
      - white about i them sony alpha
      - everything white
      - if her them white
      - like information retouch white problem
  can_i_get_that_one_in:
    role: customer
    says: can i get that one in purple
    size: 15
    examples:
      - and can i get that one in red
      - and can i get that one in purple
      - can i get that one in purple
      - can i get that one in red
      - many i get that one in purple
      - around can i get that one fine purple
      - around can i get that one in red
  can_i_get_this_camera_in:
    role: customer
    says: can i get this camera in purple
    size: 15
    examples:
      - can i get this camera in purple
      - and can i get this camera in purple
      - can i get this camera in black
      - and can i get this camera in black
      - day will get cameras later everything
      - can i get this camera in
      - can i get this camera
      - and can i get this camera purple
  okay_i_think_i_ll_buy_8:
    role: customer
    says: okay i think i'll buy this canon
    size: 15
    examples:
      - i you think i'll buy this canon
      - okay i think i'll buy this canon
      - i'll buy this canon
  well:
    role: customer
    says: well
    size: 15
    examples:
      - well
      - well could proper sensor
      - okay well
      - landscape well tell work well
      - need well want you
      - i exposures well good
      - that is need well manually
  can_i_get_this_one_in:
    role: customer
    says: can i get this one in black
    size: 15
    examples:
      - can i get this one in black
      - eos this one if pink
      - and can i get their one in black
      - and it can i get this one if black
      - an i get this one if thank
      - and can i get this one in black
      - up does this one in black
  of_up_us_sports_excellent:
    role: customer
    says: of up us sports excellent
    size: 14
    examples:
      - excellent can this white
      - soccer pets nighttime excellent dog
      - of up us sports excellent
      - excellent points eos counter
      - an subject filters excellent never these maybe
      - available excellent our for an
      - excellent yes sensor easy their an
      - his photos excellent iso
      - excellent
      - stopping okay up colors excellent
      - who excellent pink an eos
      - shot pricey her it excellent
      - of they having expensive excellent
      - excellent many effects love lots excuse look nighttime
  having_everyday:
    role: customer
    says: having everyday
    size: 14
    examples:
      - available everyday does back cameras
      - everyday be kids know like
      - retouching from everyday by
      - then long have camera are here everyday
      - everyday
      - sony everyday this between full
      - snapshots and everyday sports
      - later sony eos everyday
      - having everyday
      - everyday colors you
      - your family everyday
      - of alpha everyday me
      - beginner manual everyday pink get way outdoor retouching
      - new black and everyday that thing
  how_heavy_is_it:
    role: customer
    says: how heavy is it
    size: 14
    examples:
      - and how heavy is it
      - how heavy is it
      - how heavy is it and
      - how heavy is
  how_many_autofocus_points_does_that:
    role: customer
    says: how many autofocus points does that one have
    size: 14
    examples:
      - how many autofocus points does that one have
      - um how many autofocus into does that one have
      - um how an autofocus points does that one have
      - know many about points does his long have
      - how many about points do that one
      - how many autofocus points does that the one have
      - um how many autofocus points does that one have
      - autofocus points does that one have
      - how autofocus does that one have
  how_many_autofocus_points_does_this_2:
    role: customer
    says: how many autofocus points does this camera have
    size: 14
    examples:
      - um how many autofocus points does this camera have
      - how many autofocus points does this camera have
      - how many points does camera have
      - many autofocus points does this camera have
      - how many points does this on
  is_that_camera_pricey:
    role: customer
    says: is that camera pricey
    size: 14
    examples:
      - and is that camera pricey
      - any is that camera pricey
      - is that camera pricey
  is_the_sony_easy_to_just:
    role: customer
    says: is the sony easy to just point and shoot
    size: 14
    examples:
      - and is the sony easy to just point and shoot
      - is the sony easy to just point and shoot
      - is this sony easy two just point and shoot
      - is this sony easy to just point and shoot
      - and is this sony easy to just point and shoot
  and_is_this_canon_easy_to:
    role: customer
    says: and is this canon easy to just point and shoot
    size: 14
    examples:
      - is this canon easy to just point and shoot
      - is the canon easy to just point um and a shoot
      - and is the canon easy to just point and shoot
      - and is this canon easy to just point and shoot
      - and is this canon easy to just point and
      - is then canon easy to just point and shoot
      - iso this canon easy to just point and shoot
      - many is this um canon easy to just point and shoot
      - is the canon easy to just point and shoot
      - is canon easy to just point and shoot
  um_is_that_camera_mirrorless:
    role: customer
    says: um is that camera mirrorless
    size: 14
    examples:
      - um is that camera mirrorless
      - is that camera mirrorless
      - that uh camera mirrorless a
      - um is that camera mirrorless it
      - that camera mirrorless
  is_the_canon_light:
    role: customer
    says: is the canon light
    size: 14
    examples:
      - um is this canon light
      - is this canon light
      - um is the eos light
      - is the canon eos light
      - um is the canon light
      - canon unfortunately do some stopping light
      - um his this canon light
      - is the canon light
      - is the eos light
  does_that_camera_have_artistic_modes:
    role: customer
    says: does that camera have artistic modes
    size: 14
    examples:
      - does that camera have artistic modes
      - um does that camera have artistic modes
  does_the_nikon_coolpix_have_preset:
    role: customer
    says: does the nikon coolpix have preset modes
    size: 14
    examples:
      - does the nikon coolpix have preset modes
      - um does the nikon coolpix have
      - um does the nikon coolpix have preset modes
      - does the nikon coolpix have
  um_does_the_eos_have_preset:
    role: customer
    says: um does the eos have preset modes
    size: 14
    examples:
      - um does the eos have preset modes
      - does the eos have preset modes
  are_there_art_filters_on_that_2:
    role: customer
    says: are there art filters on that one
    size: 14
    examples:
      - and are other art silver on that one
      - are there art filters on that one
      - art there art filters on that one
      - and are there art filters on that one
      - are there art silver on the control
      - and are there art silver on sony alpha
  is_this_canon_full_frame:
    role: customer
    says: is this canon full frame
    size: 14
    examples:
      - is the canon full frame
      - his this canon frame
      - um is this canon full frame
      - is canon full come
      - is this canon full frame
      - um as the canon full frame
      - frame our
      - is canon full frame
      - um is the canon full frame
  does_this_one_have_a_full:
    role: customer
    says: does this one have a full frame sensor
    size: 14
    examples:
      - and does this one have a full frame sensor
      - does this one have a full frame
      - does this one have a full frame sensor
  does_the_sony_alpha_have_a:
    role: customer
    says: does the sony alpha have a full frame sensor
    size: 14
    examples:
      - does alpha have a full frame sensor
      - does the sony alpha have a full frame sensor
      - does the alpha have a full frame sensor
      - does the alpha a and full frame sensor
      - and does the alpha have a full frame sensor
      - alpha have a full frame sensor
      - does the coolpix have an full frame sensor
      - and does the sony alpha have a full frame sensor
      - and does the sony alpha have an full frame sensor
  and_does_the_coolpix_have_a:
    role: customer
    says: and does the coolpix have a full frame sensor
    size: 14
    examples:
      - and does the nikon coolpix have a full frame sensor
      - and does the coolpix have a full frame sensor
      - modes it sensor coolpix
      - does the nikon coolpix have a full frame sensor
      - do they nikon coolpix have a full frame sensor
      - does the coolpix have a full frame sensor
      - and does he coolpix have a full frame sensor
  i_ll_take_this_canon:
    role: customer
    says: i'll take this canon
    size: 14
    examples:
      - i'll take this canon
      - i'll take these canon
      - i'll take canon
      - new take this canon
  and_what_colors_does_that_one:
    role: customer
    says: and what colors does that one come in
    size: 14
    examples:
      - and what colors does that one come in
      - and and what colors does that come come
      - what colors does that one come in
      - and what colors does that long come in
      - what colors does and that one come in
  um_does_the_coolpix_come_in:
    role: customer
    says: um does the coolpix come in pink
    size: 14
    examples:
      - does the coolpix come in white
      - does the coolpix come in red
      - um does the coolpix come in back
      - does the coolpix come in black
      - um does the coolpix come in black
      - um does the coolpix come in pink
      - does the coolpix come in pink
      - um does the coolpix come in white
      - um does the coolpix come it in silver i
      - what cameras does the the coolpix come in
      - um does the coolpix come in red
  um_does_that_camera_come_in:
    role: customer
    says: um does that camera come in red
    size: 14
    examples:
      - does that come in red
      - does that camera come in red
      - um does that camera come in red
      - um does that come come in black
      - what lots does that camera come in
  um_does_this_camera_come_in:
    role: customer
    says: um does this camera come in purple
    size: 14
    examples:
      - um does this camera come in purple
      - um does this camera come
      - um does this camera come in
      - does this camera come
      - does this camera come in purple
      - um does this camera come in class
      - um does this camera come in it never
  are_the_colors:
    role: customer
    says: are the colors
    size: 14
    examples:
      - colors fine nighttime does
      - time make so colors fine buy
      - as preset coolpix colors artistic experienced perfect
      - colors kids colors even scenes artistic fine questions
      - um does the colors have effects
      - side as in who everything coolpix colors
      - yeah here as dog uh colors white here
      - colors
      - browsing from glamour coming should sony his colors white
      - what's the colors
      - are the colors
      - the colors pretty
      - the colors you favorite
      - us points we colors white
  and_can_i_get_the_canon:
    role: customer
    says: and can i get the canon eos in black
    size: 14
    examples:
      - can i get oh the canon eos in purple
      - can i get the canon eos in black
      - can i get the canon uh eos in black
      - and can i get the canon eos in red
      - can i get the canon eos
      - and can i get the canon eos in black
      - an can i get they canon eos in black
      - can i get the canon eos in purple
      - can get the action eos in black
      - and can i get the canon eos in purple
  can_i_take_long_exposure_shots_2:
    role: customer
    says: can i take long exposure shots with that camera
    size: 14
    examples:
      - can i take long exposure shots with that camera
      - can you hi take long exposure so shots with their camera
      - and can i take long exposure shots with that camera
      - can i take long exposure with that camera
  um_can_this_do_long_exposure:
    role: customer
    says: um can this do long exposure
    size: 14
    examples:
      - um can this do long exposure
      - can this do long exposure
      - um can this do
      - and can this do
  what_about_the:
    role: customer
    says: what about the
    size: 14
    examples:
      - can you me about the stopping
      - what about the stopping
      - what about
      - what's the stopping like
      - about
      - about me
      - what about the control
      - about nikon
  tell_me_about_this_sony:
    role: customer
    says: tell me about this sony
    size: 14
    examples:
      - tell me about this sony
      - cats you tell me about this sony
      - canon you tell me about this sony
  me_think_about_it:
    role: customer
    says: me think about it
    size: 14
    examples:
      - lots me think about it
      - get me i think about it
      - me think about it
      - their or
      - its want about iso or
      - lot me think about the it
      - lot me think about it
      - get me think about uh it
  and_does_the_coolpix_have_high:
    role: customer
    says: and does the coolpix have high iso
    size: 14
    examples:
      - does the coolpix have high so
      - does the coolpix have high iso
      - and does the coolpix have high iso
      - does the coolpix have high
      - does the coolpix have night iso
      - and does the have high iso
      - and does the have high
  and_does_that_camera_have_high:
    role: customer
    says: and does that camera have high iso
    size: 14
    examples:
      - does that camera have high iso
      - and does that camera have high iso
      - and does that camera have
      - and does that camera high iso
  does_the_eos_come_in_red:
    role: customer
    says: does the eos come in red
    size: 14
    examples:
      - does the eos come in red
      - um does the eos come in purple
      - um does the eos come in red
      - modes the eos come in white
      - do the eos come in red
      - does the mention eos come in
      - um eos come in red
      - us does the eos come in think
      - does the eos come in purple
      - does the eos come in people
  do_you_have_one_that_is_4:
    role: customer
    says: do you have one that is more quite heavy
    size: 14
    examples:
      - do you have one that is more quite heavy
      - do you have one that is more quite cheap
      - with can is more quite
      - have one that is more quite heavy
      - go you have one that is more quite
      - you give one that is more quite heavy
  can_you_tell_me_about_the_6:
    role: customer
    says: can you tell me about the alpha
    size: 14
    examples:
      - can you tell me about the sorry alpha
      - can you tell me about the alpha
  on_photography_having:
    role: customer
    says: on photography having
    size: 13
    examples:
      - with photography
      - photography many scene let think because
      - at those back could well can photography photos
      - so photography really can
      - photography taking do want everyday
      - scene photos from trips by photography year
      - of photography them everything trips
      - at photography
      - alpha exposures photography think
      - on photography having
      - as photography you if
      - work photography taking no of manually by popular
      - photography many
  um_is_the_nikon_heavy:
    role: customer
    says: um is the nikon heavy
    size: 13
    examples:
      - um is the nikon coolpix heavy
      - um is the coolpix heavy
      - his the nikon heavy
      - is this nikon heavy
      - um is this nikon heavy
      - um is the nikon heavy
      - is the coolpix heavy
  and_how_heavy_is_that_one:
    role: customer
    says: and how heavy is that one
    size: 13
    examples:
      - and how heavy that one
      - how heavy that games
  how_many_autofocus_points_does_the:
    role: customer
    says: how many autofocus points does the alpha have
    size: 13
    examples:
      - how many autofocus point do the sony alpha have
      - how many autofocus points does the alpha have
      - how many autofocus points does the sony alpha have
      - um how many autofocus points does the alpha have
      - how many uh points does the alpha have
      - know many autofocus points do this later have
      - many autofocus points do their have
  how_many_autofocus_points_does_the_2:
    role: customer
    says: how many autofocus points does the canon eos have
    size: 13
    examples:
      - how many autofocus points does the canon eos have
      - um how many autofocus points does the canon eos have
      - how many autofocus points does canon eos have
      - um how many autofocus points does the eos have
      - how many autofocus points does canon have
      - how many autofocus points does the eos have
  um_how_is_the_iso_on_2:
    role: customer
    says: um how is the iso on the coolpix
    size: 13
    examples:
      - how is the iso on the
      - um how is he iso on their sony
      - um how is the iso on the coolpix
      - how is the iso on the coolpix
      - um how is the iso on the
      - how iso the coolpix
      - how iso then nikon
      - um how is he iso on the coolpix
  is_the_sony_alpha_easy_to:
    role: customer
    says: is the sony alpha easy to just point and shoot
    size: 13
    examples:
      - is the sony alpha easy to just point and shoot
      - and is the sony alpha easy to just point and shoot
      - is then alpha easy to just so point the and shoot
      - his the alpha easy two most point and shoot
      - is the alpha easy to just point and shoot
      - and you the sony alpha easy to a just point and shoot
      - the sony alpha easy to just point and shoot
      - is the sony alpha i easy to just point and shoot
      - and is oh the alpha easy to just point and shoot
  um_is_this_nikon_a_point:
    role: customer
    says: um is this nikon a point and shoot
    size: 13
    examples:
      - um is the nikon a point and shoot
      - um is this nikon a point and shoot
      - is they nikon a point and shoot
      - is this nikon a point and shoot
      - um is it a point any shoot
      - is this nikon easy to out point any shoot
      - um is this nikon a points any shoot
      - his this camera a point any shoot
  is_this_expensive:
    role: customer
    says: is this expensive
    size: 13
    examples:
      - is this expensive
      - is the canon expensive
      - is this canon expensive
      - um is this expensive
      - um is this canon expensive
  um_is_the_nikon_coolpix_mirrorless:
    role: customer
    says: um is the nikon coolpix mirrorless
    size: 13
    examples:
      - is the nikon coolpix mirrorless
      - is they coolpix oh mirrorless
      - up is the coolpix uh mirrorless
      - um is the nikon coolpix mirrorless
      - is the coolpix mirrorless
      - um is the nikon mirrorless
      - um is them nikon mirrorless
      - um the is the nikon mirrorless
      - is the nikon mirrorless
      - the coolpix there mirrorless cameras
  is_this_camera_cheap:
    role: customer
    says: is this camera cheap
    size: 13
    examples:
      - um is this camera so cheap
      - um is camera cheap
      - is this camera cheap
      - this information cheap cameras only
      - information cheap photography welcome projects
      - um is this camera cheap
  is_that_camera_cheap:
    role: customer
    says: is that camera cheap
    size: 13
    examples:
      - is that camera cheap
      - um is that camera cheap
  um_is_the_coolpix_cheap:
    role: customer
    says: um is the coolpix cheap
    size: 13
    examples:
      - is the coolpix cheap
      - um is the coolpix cheap
      - is the nikon coolpix cheap
      - um is the nikon coolpix cheap
      - um is the can cheap
  um_is_this_one_light:
    role: customer
    says: um is this one light
    size: 13
    examples:
      - um is this one light
      - as camera um light
      - is this one light
      - back who appreciate models white one two photograph those light up eos
      - one let proper between her light
      - um you is one light
      - us its this one light
      - is so this one um light
  does_this_one_have_bulb_mode:
    role: customer
    says: does this one have bulb mode
    size: 13
    examples:
      - does this one have bulb mode
      - um does this one have bulb mode
      - does than one have bulb mode
      - um does this one have bulb mode and
  um_does_the_sony_have_artistic:
    role: customer
    says: um does the sony have artistic modes
    size: 13
    examples:
      - does the sony have artistic modes
      - um modes the stopping have artistic modes
      - um does the sony have artistic modes
      - um does the stopping have artistic modes
  does_this_one_have_artistic_modes:
    role: customer
    says: does this one have artistic modes
    size: 13
    examples:
      - does this one have artistic modes
      - um does this one have artistic modes
      - um does one have artistic modes
  um_does_the_sony_alpha_have:
    role: customer
    says: um does the sony alpha have preset modes
    size: 13
    examples:
      - um does the sony alpha have preset modes
      - does the sony alpha have preset modes
      - does this sony are preset modes
      - does the sony alpha are preset modes
      - um eos the sony alpha a have preset modes
      - does the sony alpha have preset
  are_there_art_filters_on_the:
    role: customer
    says: are there art filters on the coolpix
    size: 13
    examples:
      - and are there art filters on the coolpix
      - and are there art filters on the nikon
      - are there art filters on the coolpix
      - her art filters on the coolpix
      - are there art filters on the nikon
      - and are these art filters on the coolpix
      - are there art filters an the coolpix
      - are there art filters on the nikon coolpix
      - and are there art filters on the nikon coolpix
  and_are_there_art_filters_on_3:
    role: customer
    says: and are there art filters on it
    size: 13
    examples:
      - are there art filters on it
      - and are there art filters on it
      - there art filters on it
      - preset time art more photographer filters
      - manually filters mirrorless sorry art well
  um_is_the_sony_alpha_full:
    role: customer
    says: um is the sony alpha full frame
    size: 13
    examples:
      - is a the any alpha full frame
      - is the sony alpha full frame
      - um is the sony alpha full frame
      - um is then sony alpha full frame
      - is the sony alpha full
      - the alpha full frame
      - um is the alpha full frame
  does_that_one_have_full_manual:
    role: customer
    says: does that one have full manual control
    size: 13
    examples:
      - does that one have full manual course
      - does that one are full manual control
      - does that one have full manual control
      - um does that one have full manual control
      - does their one have full i manual control
      - that one have full manual control
      - does that it one have full manual course
  does_the_canon_eos_have_full:
    role: customer
    says: does the canon eos have full manual control
    size: 13
    examples:
      - um does the eos had full control
      - does the canon eos have full manual control
      - does the eos have full manual control
      - eos the canon eos have full manual control
      - does the canon eos have full manual canon
      - does they eos have full manual control
      - um does the canon eos have full manual control
      - does the canon eos have full manual colors
      - um does the eos have full manual control
  i_ll_take_the_alpha:
    role: customer
    says: i'll take the alpha
    size: 13
    examples:
      - i'll take the alpha
      - i'll the take lots
      - i'll the alpha
  what_colors_does_that_camera_come:
    role: customer
    says: what colors does that camera come in
    size: 13
    examples:
      - what colors does that camera come in
      - and what colors does that camera come in
      - at colors does that camera come in
  and_what_colors_does_it_come:
    role: customer
    says: and what colors does it come in
    size: 13
    examples:
      - what colors does it come in
      - and what colors does it come in
      - and what colors does um this action come in
      - what colors does it come if
      - and what colors does it come uh in
  um_does_this_come_in_purple:
    role: customer
    says: um does this come in purple
    size: 13
    examples:
      - does this come in purple
      - um does this come in purple
      - um does he also come in purple
      - um does the come in purple
      - purple sensor purple just say
      - um does this come purple
      - does thing come in purple a
  coming:
    role: customer
    says: coming
    size: 13
    examples:
      - does the a many come i silver
      - many coming
      - coming
      - coming we
      - everything we
      - coming we scene when photos having
      - come does
      - does their come in
      - we
      - coming him from there
      - hmm coming
      - coming sensor there very cheap like coming
  can_the_canon_eos_do_beauty:
    role: customer
    says: can the canon eos do beauty retouching
    size: 13
    examples:
      - can the canon eos do beauty retouching
      - and can the eos do beauty retouching
      - and can the canon um eos do beauty retouching
      - and can the canon eos do beauty retouching
      - and can the canon eos do beauty nothing
      - can the eos do beauty retouching
  can_the_nikon_do_beauty_retouching:
    role: customer
    says: can the nikon do beauty retouching
    size: 13
    examples:
      - and can the nikon do beauty retouching
      - can the nikon do beauty retouching
      - an then nikon do beauty studying
      - can uh the nikon no beauty retouching
      - can the nikon do beauty studying
      - and can fine do beauty studying
  um_does_that_one_have_retouch:
    role: customer
    says: um does that one have retouch effects
    size: 13
    examples:
      - um does his one um have retouch effects
      - um does that one have retouch effects
      - does that one have retouch effects
      - um that one have retouch effects
      - that one so have retouch effects
  um_does_that_camera_have_retouch:
    role: customer
    says: um does that camera have retouch effects
    size: 13
    examples:
      - does that camera have retouch effects
      - um does that camera have retouch effects
  can_i_take_long_exposure_shots_3:
    role: customer
    says: can i take long exposure shots with that one
    size: 13
    examples:
      - and can i take long exposure shots with that one
      - can i take long exposure shots with that one
      - can i take exposure shots with the canon eos
      - can i take exposure shots with that one
  and_can_i_take_long_exposure_3:
    role: customer
    says: and can i take long exposure shots with this sony
    size: 13
    examples:
      - can i take long exposure shots with this sony
      - and can i take long exposure shots with this sony
      - i take long exposure shots with this sony
      - can i take exposure um shots with this and sony
  can_the_canon_do_long_exposure:
    role: customer
    says: can the canon do long exposure
    size: 13
    examples:
      - um can this canon do long exposure
      - can then canon do long exposure
      - can the canon do long exposure
      - um can the canon do long exposure
      - canon their canon do long oh exposure
      - many their canon do long exposure
  um_is_the_alpha_a_point:
    role: customer
    says: um is the alpha a point and shoot
    size: 13
    examples:
      - um is the alpha a point and shoot
      - up is the nikon an point and school
      - is the alpha a point and shoot
      - is this canon an point and shoot
      - is i them alpha a point and shoot
      - um the is the any alpha a point and shoot
      - is the alpha an point and
  um_does_the_canon_eos_have:
    role: customer
    says: um does the canon eos have preset modes
    size: 13
    examples:
      - um does the canon eos have preset modes
      - um does they eos have pricey modes so
      - um does the canon have pricey modes you
      - does the canon eos have preset modes
      - us does them canon eos have preset models
      - its the canon oh eos pricey
  he:
    role: customer
    says: he
    size: 12
    examples:
      - he there
      - is he eos cheap
      - he
      - and is he eos pricey
      - tell me he eos
  is_there_something_equipped_with_many:
    role: customer
    says: is there something equipped with many autofocus points instead of this
    size: 12
    examples:
      - is there something equipped with many autofocus points instead of this
      - is there something equipped with many i autofocus point instead of you it
      - is there something equipped with many autofocus points instead of it
      - is there something equipped with many a autofocus points instead of that
      - is there something equipped you many autofocus introduce of thing
      - is there something equipped with many autofocus points instead of that one
      - is these coming equipped with many autofocus oh points instead of its
      - is there something equipped with many autofocus points instead of this camera
      - is there something equipped with many autofocus points instead of that camera
  is_this_one_heavy:
    role: customer
    says: is this one heavy
    size: 12
    examples:
      - um is this one heavy
      - does this one heavy preset does
      - is this one heavy
      - is this one heavy go just point and shoot
      - is thing one heavy
      - is this one heavy to just point and shoot
      - this one heavy
  um_is_it_heavy:
    role: customer
    says: um is it heavy
    size: 12
    examples:
      - um is it heavy
      - is it heavy
  and_how_good_is_the_autofocus_3:
    role: customer
    says: and how good is the autofocus on the alpha
    size: 12
    examples:
      - how good is the autofocus on the alpha
      - many how good is the autofocus on they alpha
      - and how good is the action on them canon
      - and how good is the autofocus on the alpha
      - around how good is the autofocus on the alpha
      - how good is the action on the alpha
  and_how_good_is_the_autofocus_4:
    role: customer
    says: and how good is the autofocus on the sony alpha
    size: 12
    examples:
      - and how good is the autofocus on the sony alpha
      - how good is the autofocus on the sony alpha
      - how good is the autofocus on the sony
      - how good a is them autofocus on the sony
      - and you how good is i the autofocus on he sony alpha
      - and how good and is them autofocus on the sony
  and_how_good_is_the_autofocus_5:
    role: customer
    says: and how good is the autofocus on the eos
    size: 12
    examples:
      - how is the autofocus on the control eos
      - and how good the autofocus that one
      - how good is the autofocus on the eos
      - how good the autofocus on the
      - and how good it is the autofocus on the eos
      - and how good is the autofocus one the eos
      - and how good is the autofocus on the eos
      - how look is the autofocus on the eos
  um_how_is_the_iso_on_3:
    role: customer
    says: um how is the iso on that one
    size: 12
    examples:
      - is the iso on that one
      - the iso on that one
      - how is the iso on that one
      - uh show is the iso on that one
      - um how is the iso on that one
      - um show his the iso on the
      - um how is then iso on that one
  um_is_it_a_dslr:
    role: customer
    says: um is it a dslr
    size: 12
    examples:
      - um is it a dslr
      - um is it a
      - is it a dslr
      - um is it
      - his it a the dslr
  is_the_alpha_a_dslr:
    role: customer
    says: is the alpha a dslr
    size: 12
    examples:
      - is the alpha a dslr
      - the sony alpha a dslr
      - is they alpha a dslr
      - um as the alpha a dslr
      - is the sony alpha a dslr
      - up is the alpha a dslr
      - um is the alpha a dslr
      - is they alpha at dslr
  and_does_the_sony_alpha_have:
    role: customer
    says: and does the sony alpha have high iso
    size: 12
    examples:
      - does the sony alpha have high iso
      - and does the sony alpha have high iso
      - what's sony alpha give
      - and does the sony alpha
      - his the sony alpha the cheap
      - and does the sony alpha give high iso
  um_does_the_nikon_coolpix_have:
    role: customer
    says: um does the nikon coolpix have bulb mode
    size: 12
    examples:
      - um does the nikon coolpix have bulb mode
      - um does the coolpix have bulb mode
      - um does the uh coolpix have bulb
      - want do bulb the coolpix
      - does the nikon coolpix have bulb mode
      - does coolpix have bulb
      - does the coolpix have bulb mode
  does_it_have_full_manual_control:
    role: customer
    says: does it have full manual control
    size: 12
    examples:
      - does it have full manual control
      - um does it have full manual control
      - um does it full manual colors
      - does its have full manual colors
      - um dog it have full manual control
  does_the_nikon_have_full_manual:
    role: customer
    says: does the nikon have full manual control
    size: 12
    examples:
      - um does the nikon have full manual control
      - the nikon have full manual control
      - does the nikon have full manual control
      - um do the nikon have tell an control
      - does the nikon have full
      - does the nikon have full manual course
      - um does the nikon have art
  does_the_coolpix_come_in_different:
    role: customer
    says: does the coolpix come in different colors
    size: 12
    examples:
      - does the nikon coolpix come in different colors
      - does the coolpix come in different colors
      - um does the coolpix come in different colors
      - um does the nikon coolpix come in different colors
      - does the nikon coolpix come in different cameras
      - what's then nikon coolpix love
      - modes then nikon coolpix come if different colors
  um_does_the_canon_come_in:
    role: customer
    says: um does the canon come in black
    size: 12
    examples:
      - does the canon come in silver
      - does the canon come
      - um i does the canon come in white
      - um does the canon come in red
      - um does the canon come in black
      - does the canon come in black
      - um does the canon come in pink
      - um thing canon come in black
      - um does the canon come in white
  um_does_this_camera_come_in_2:
    role: customer
    says: um does this camera come in silver
    size: 12
    examples:
      - um does that camera come in silver
      - um does this camera come in silver
      - does this camera come in silver
      - does that camera come in silver
  does_it_come_in_white:
    role: customer
    says: does it come in white
    size: 12
    examples:
      - does it come in white
      - um does it come in white
      - um modes it come in so white
  does_it_come_in_silver:
    role: customer
    says: does it come in silver
    size: 12
    examples:
      - uh does it come in silver
      - does it come in silver
      - um does it come in silver
      - does its come in silver
  does_it_come_in_pink:
    role: customer
    says: does it come in pink
    size: 12
    examples:
      - does it come in pink
      - do it come in pink
      - um does it come in pink
  and_can_i_get_the_nikon:
    role: customer
    says: and can i get the nikon coolpix in red
    size: 12
    examples:
      - and can i get the nikon coolpix in red
      - and can i get the nikon coolpix in black
      - can i get the nikon coolpix in red
      - can i get the nikon coolpix in purple
      - and can i get
      - and can i get the nikon coolpix in purple
      - and can i get the nikon
  and_can_i_get_that_camera:
    role: customer
    says: and can i get that camera in purple
    size: 12
    examples:
      - and can i get that camera in purple
      - can i get that camera in purple
      - canon i and get camera in need
      - cats is get that camera in
      - can i get that fine in um purple
      - can i get that in purple
  and_can_i_take_long_exposure_4:
    role: customer
    says: and can i take long exposure shots with the sony alpha
    size: 12
    examples:
      - and can i take long exposure shots with the sony alpha
      - can i take long exposure shots with the sony
      - and can i take long exposure shots with the sony
      - can i take long exposure shots with the sony alpha
  can_the_nikon_do_long_exposure:
    role: customer
    says: can the nikon do long exposure
    size: 12
    examples:
      - um can the nikon do long exposure
      - can the nikon do long exposure
      - um can the nikon do long um exposure
      - can the many no could exposures
  and_can_this_do_bulb_exposures:
    role: customer
    says: and can this do bulb exposures
    size: 12
    examples:
      - and can this do bulb exposures
      - can this do bulb exposures
      - and can this do bulb excuse
      - and can this do bulb expert
      - and can this later do oh bulb exposures
  and_can_this_one_do_bulb:
    role: customer
    says: and can this one do bulb exposures
    size: 12
    examples:
      - and can this one do bulb exposures
      - can this one do bulb exposures
      - and can that one do bulb exposures
      - can this one do um bulb exposures
      - can that one do bulb exposures
      - this one do bulb exposures
  what_about_the_alpha:
    role: customer
    says: what about the alpha
    size: 12
    examples:
      - what about the alpha
      - what about the many alpha
      - what the about the many alpha
      - about the alpha
  instead:
    role: customer
    says: instead
    size: 12
    examples:
      - year we up the instead
      - huh instead
      - instead sony
      - instead want some his than
      - want snapshots unfortunately some most thanks there it instead
      - year instead
      - instead trips
      - trips instead choice sony manual year counter
      - and shoot version shot instead iso
      - shots instead suitable the mention time
      - instead
      - pretty instead
  how_heavy_is_the_alpha:
    role: customer
    says: how heavy is the alpha
    size: 12
    examples:
      - is the alpha heavy
      - how heavy is the alpha
      - how heavy is the thank games
      - around how heavy is the any alpha
      - and i how heavy is the alpha
      - how heavy is the oh mention
      - does the alpha heavy a tell frame sensor
      - um is the alpha heavy
      - and how heavy is the alpha
  um_is_this_camera_a_dslr:
    role: customer
    says: um is this camera a dslr
    size: 12
    examples:
      - is this camera a dslr
      - um is this camera a dslr
      - any is this many a people dslr camera
      - camera a dslr
      - is this camera it all dslr
      - mode a dslr out cameras about browsing
      - um is this camera uh a dslr so
      - um is this camera a you mostly
  um_is_that_camera_light:
    role: customer
    says: um is that camera light
    size: 12
    examples:
      - um is that camera light
      - um is thing camera light
      - um is these light
      - um is these camera
      - um is that camera light a
      - is that camera light
      - artistic these light ring scenes
      - that camera light
  um_is_the_canon_eos_heavy:
    role: customer
    says: um is the canon eos heavy
    size: 12
    examples:
      - is the canon eos cheap
      - how is the canon eos
      - um is the canon eos heavy
      - is the canon eos pricey
      - is the canon
      - is the canon eos heavy
      - um is the canon can
      - um is the canon eos experienced
      - is the canon great
      - and is the canon eos pricey
  uh:
    role: customer
    says: uh
    size: 11
    examples:
      - uh having you
      - uh
      - uh uh
      - thank uh
  you:
    role: customer
    says: you
    size: 11
    examples:
      - you
  and_does_this_one_weigh_a:
    role: customer
    says: and does this one weigh a lot
    size: 11
    examples:
      - and does this one weigh a lot
      - does that one weigh a lot
      - does this one weigh a lot
      - that one weigh a lot
      - and does his one weigh a lot
      - does this one weigh at lot
      - and does that one weigh a lot
  is_there_a_white_version_of_3:
    role: customer
    says: is there a white version of that one
    size: 11
    examples:
      - is there a white version of that one
      - and is there a white version of that one
      - is there a white version or that one
      - is there a white version that one
  um_is_that_one_heavy:
    role: customer
    says: um is that one heavy
    size: 11
    examples:
      - is that one heavy
      - um his that one heavy
      - its that one heavy
      - um is that one heavy
      - um that one heavy bulb mode
      - and does that one heavy a full so from sensor
  um_how_many_autofocus_points_does_3:
    role: customer
    says: um how many autofocus points does this nikon have
    size: 11
    examples:
      - how many autofocus points does this nikon
      - um how many autofocus points does this nikon have
      - but how many autofocus points does this nikon have
      - how many autofocus points does this nikon have
      - um and how many autofocus points does this nikon have
  how_good_is_the_autofocus_on_4:
    role: customer
    says: how good is the autofocus on that camera
    size: 11
    examples:
      - how good is the autofocus on that camera
      - and how good is the autofocus on that camera
      - good is the autofocus on that camera
      - and how good its he autofocus on that camera
  how_is_the_iso_on_the_2:
    role: customer
    says: how is the iso on the alpha
    size: 11
    examples:
      - um how is they iso on the alpha
      - how is the iso on the alpha
      - how it as they iso on this
      - um how is the iso on the alpha
  how_much_is_this_one:
    role: customer
    says: how much is this one
    size: 11
    examples:
      - and how much is this one
      - how much is this one
      - how much is one
  is_the_canon_eos_easy_to:
    role: customer
    says: is the canon eos easy to just point and shoot
    size: 11
    examples:
      - is the eos easy to just point and shoot
      - is the canon eos easy to just point and shoot
      - and is the eos easy to just point and shoot
      - canon eos easy to just point and shoot
      - an as the eos easy to just point and shoot
      - iso the canon eos easy to just point and shoot and
      - the canon eos easy to just point and shoot
      - and is then eos easy to just point and shoot
  and_is_the_coolpix_easy_to:
    role: customer
    says: and is the coolpix easy to just point and shoot
    size: 11
    examples:
      - and is the nikon coolpix easy to just point and shoot
      - is the coolpix easy to just point and shoot
      - an is the nikon coolpix easy to us point and shoot
      - and is the coolpix easy to just point and shoot
      - is the nikon coolpix easy to just point and shoot
      - and is the nikon coolpix easy to just point and i shoot
      - and is the coolpix easy to just point and you shot
  um_is_the_sony_a_point:
    role: customer
    says: um is the sony a point and shoot
    size: 11
    examples:
      - um is the sony a point and shoot
      - is the sony a point and shoot
      - is this sony a point and shoot
      - um is this sony a point and shoot
  and_is_that_one_a_proper:
    role: customer
    says: and is that one a proper dslr camera
    size: 11
    examples:
      - is that one a proper dslr camera
      - and is that one a proper dslr camera
  is_it_a_proper_dslr_camera:
    role: customer
    says: is it a proper dslr camera
    size: 11
    examples:
      - is it a proper dslr camera
      - and is it a proper dslr camera
      - and is the sony alpha a proper dslr camera
      - is the a proper dslr camera
      - is the alpha a proper dslr camera
  and_is_the_coolpix_a_proper:
    role: customer
    says: and is the coolpix a proper dslr camera
    size: 11
    examples:
      - is the nikon a proper dslr camera
      - and is the coolpix a proper dslr camera
      - and is the nikon a proper dslr camera
      - is the coolpix a proper dslr camera
      - and is the nikon coolpix a proper dslr camera
      - and is this nikon a proper dslr camera
  um_is_that_camera_expensive:
    role: customer
    says: um is that camera expensive
    size: 11
    examples:
      - um is that camera expensive
      - is that camera expensive
      - um its that camera expensive
      - us is it that camera expensive
  is_the_nikon:
    role: customer
    says: is the nikon
    size: 11
    examples:
      - nikon
      - can the nikon
      - how retouch is the nikon
      - okay i think by but the nikon
      - what but the nikon
      - white but the nikon
      - is the nikon
      - is the nikon a colors
      - the nikon you like
      - the nikon
  is_the_canon_mirrorless:
    role: customer
    says: is the canon mirrorless
    size: 11
    examples:
      - is the canon mirrorless
      - its the canon eos mirrorless
      - um as the canon eos mirrorless
      - canon eos mirrorless
      - is this canon mirrorless
      - canon mirrorless
      - um is the canon mirrorless
      - um is the canon eos mirrorless
  um_is_that_one_cheap:
    role: customer
    says: um is that one cheap
    size: 11
    examples:
      - um is that one cheap
      - is that one cheap
  um_is_this_one_cheap:
    role: customer
    says: um is this one cheap
    size: 11
    examples:
      - is this one cheap
      - um is i this one cheap
      - um is this one cheap
  um_is_it_cheap:
    role: customer
    says: um is it cheap
    size: 11
    examples:
      - is it cheap
      - um is it cheap
      - um and is it cheap
  does_the_coolpix_have_preset_modes:
    role: customer
    says: does the coolpix have preset modes
    size: 11
    examples:
      - does the coolpix have preset modes
      - does have preset i modes
      - um does the coolpix have preset modes
      - but does the coolpix have preset modes
      - does the coolpix have preset i modes
  does_this_sony_have_preset_modes:
    role: customer
    says: does this sony have preset modes
    size: 11
    examples:
      - does this sony have preset modes
      - does this sony have manual the control
      - does this sony have mode
      - um does this sony have preset
      - does this sony have introduce effects
      - does this a sony have preset modes
      - um does this sony have preset modes
  are_there_scene_modes_on_the_4:
    role: customer
    says: are there scene modes on the coolpix
    size: 11
    examples:
      - are there scene modes on the coolpix
      - are there scene an the coolpix
      - and are there scene modes on the coolpix
      - are there scene modes on the coolpix you
      - are there scene modes on coolpix
  are_there_art_filters_on_this_2:
    role: customer
    says: are there art filters on this sony
    size: 11
    examples:
      - around are there art filters on this the
      - are there art filters on this sony
      - and are there art filters on this sony
      - around are there art filters on the sony all
  is_that_one_full_frame:
    role: customer
    says: is that one full frame
    size: 11
    examples:
      - is that one full frame
      - um is that one full frame
      - is that a one full frame
      - that one full frame
  um_does_the_sony_come_in:
    role: customer
    says: um does the sony come in pink
    size: 11
    examples:
      - um does the sony come in pink
      - does the sony come in purple
      - um does the sony come in with
      - uh does the sony come in black
      - does the sony come in black
      - um does the sony come in purple
      - does the sony come in different course
      - um does the sony come in white
  um_does_this_one_come_in:
    role: customer
    says: um does this one come in silver
    size: 11
    examples:
      - um does that one come in silver
      - um does this one come in silver
      - does this one come in silver
      - this one come in silver
  does_this_come_in_red:
    role: customer
    says: does this come in red
    size: 11
    examples:
      - um modes this camera come in fine
      - does this come in fine
      - does this come in with
      - does this come in red
      - does this come in
  does_this_come_in_white:
    role: customer
    says: does this come in white
    size: 11
    examples:
      - does this come in white
      - um does this come in white
      - this fine in white
  um_does_that_camera_come_in_2:
    role: customer
    says: um does that camera come in purple
    size: 11
    examples:
      - um does that camera come in quite
      - does that camera come in purple
      - um does that camera come in purple
  can_the_nikon_coolpix_do_beauty:
    role: customer
    says: can the nikon coolpix do beauty retouching
    size: 11
    examples:
      - the nikon coolpix do beauty retouching
      - can the nikon coolpix do you beauty retouching
      - and can the nikon coolpix do beauty retouching
      - can the nikon coolpix do beauty retouching
      - canon the and coolpix do beauty retouching
      - an can the nikon coolpix do beauty
  does_the_alpha_have_retouch_effects:
    role: customer
    says: does the alpha have retouch effects
    size: 11
    examples:
      - does the alpha have retouch effects
      - um does the alpha have retouch effects
      - does the alpha have retouching effects
      - dog this games had retouch effects
      - um does the alpha had retouch effects
      - does they hiking coolpix had retouch effects
  and_can_i_get_the_sony:
    role: customer
    says: and can i get the sony alpha in purple
    size: 11
    examples:
      - can i get the sony alpha in black
      - can i get the sony alpha in purple
      - and can i get the sony alpha in red
      - and can i get them sony alpha in purple
      - and can i get the sony alpha in black
      - canon i get the sony alpha fine black
      - and can i get the sony alpha in purple
      - get fine have just three
      - can get fine black
  and_can_i_get_this_nikon:
    role: customer
    says: and can i get this nikon in red
    size: 11
    examples:
      - the nikon in red
      - and can i get the nikon in red
      - and can i get this nikon in red
      - can i get this nikon in red
      - can i get the nikon in red
      - and uh can i let the nikon in red
  and_can_i_get_the_sony_2:
    role: customer
    says: and can i get the sony in red
    size: 11
    examples:
      - and can i get the sony in red
      - i get the sony i
      - can i get the sony in black
      - can i get the sony in red
      - and can i get the action in red
  and_can_it_do_bulb_exposures:
    role: customer
    says: and can it do bulb exposures
    size: 11
    examples:
      - can it do bulb exposures
      - and can what do bulb exposures
      - and can it do bulb exposures
      - any can it that on do bulb exposures
      - and can it do bulb
  i_want_to_buy_the_eos:
    role: customer
    says: i want to buy the eos
    size: 11
    examples:
      - i want to buy the eos
      - i want to the eos
      - i want to the stopping
      - want to buy the eos
  okay_i_think_i_ll_buy_9:
    role: customer
    says: okay i think i'll buy this nikon
    size: 11
    examples:
      - okay i think i'll buy this nikon
      - okay i think i'll uh buy them nikon
      - i think i'll buy this nikon
  thank_you_very:
    role: customer
    says: thank you very
    size: 10
    examples:
      - thank you very
      - thank you very uh much
      - thank you very uh
  and_does_the_nikon_weigh_a:
    role: customer
    says: and does the nikon weigh a lot
    size: 10
    examples:
      - and does the nikon weigh a lot
      - and does this nikon weigh a lot
      - does the nikon weigh a lot
      - and does this nikon weigh a let
      - does this nikon weigh a lot
      - and does the nikon coolpix weigh a lot
  and_does_this_canon_weigh_a:
    role: customer
    says: and does this canon weigh a lot
    size: 10
    examples:
      - and it does this canon have weigh iso
      - need camera give coolpix for weigh iso autofocus
      - and does this canon weigh a lot
      - does i that long have weigh iso
      - and does this canon weigh
      - does this canon weigh a lot
      - and does else have weigh iso
  and_does_the_eos_weigh_a:
    role: customer
    says: and does the eos weigh a lot
    size: 10
    examples:
      - does the eos weigh a lot
      - and does the canon eos weigh a lot
      - and does the eos weigh a lot
      - does the canon eos weigh a lot
      - and eos the canon eos weigh a lot
  then:
    role: customer
    says: then
    size: 10
    examples:
      - her then bye shoot in quite
      - instead landscape available quite fully
      - then
      - frame to shoot then landscape
      - eh travel taking then much afternoon
      - let take then eos
      - instead quite coming hmm maybe landscape
      - then much
  is_there_something_point_and_shoot:
    role: customer
    says: is there something point and shoot camera instead of this one
    size: 10
    examples:
      - his there something point shoot camera instead of the that one
      - is there something point and shoot camera instead of this one
      - its there something in pink instead or this one
      - is there something the suitable in silver or this one
      - is there something point and school camera instead of this
      - is there something instead or this
      - is there something point and shoot games instead or this one
      - is there something point and shoot camera instead of
      - is there something point and shoot camera instead of that camera
  how_many_autofocus_points_does_the_3:
    role: customer
    says: how many autofocus points does the coolpix have
    size: 10
    examples:
      - um how many autofocus points does the coolpix have
      - how many autofocus points does and the coolpix have
      - how many autofocus points does the coolpix have
      - um how many outdoors points does the in coolpix have
  um_how_many_autofocus_points_does_4:
    role: customer
    says: um how many autofocus points does that camera have
    size: 10
    examples:
      - how many autofocus points does that camera have
      - um how many autofocus points does that camera have
      - um know many autofocus you points does that camera have
  how_good_is_the_autofocus_on_5:
    role: customer
    says: how good is the autofocus on the nikon
    size: 10
    examples:
      - and how good is the autofocus on the nikon coolpix
      - how the good is the autofocus on the nikon coolpix
      - how good is the autofocus on the nikon
      - how good is the autofocus on the nikon coolpix
      - and how good is the autofocus on the nikon
      - how good is the autofocus so on the nikon and coolpix
  and_is_this_camera_pricey:
    role: customer
    says: and is this camera pricey
    size: 10
    examples:
      - is this camera pricey
      - is this cameras pricey
      - will pricey easy equipped purple then cameras afternoon
      - and is this camera pricey
      - how control cameras pricey coolpix
  and_is_the_sony_pricey:
    role: customer
    says: and is the sony pricey
    size: 10
    examples:
      - is the sony pricey
      - and is the sony the pricey
      - and is this sony pricey
      - and is the sony pricey
      - is this sony pricey
      - the sony pricey
  and_is_this_nikon_easy_to:
    role: customer
    says: and is this nikon easy to just point and shoot
    size: 10
    examples:
      - is this nikon easy to just point and shoot
      - and is this nikon easy to just point and shoot
      - and is this nikon any to just point and shoot
  and_is_the_nikon_easy_to:
    role: customer
    says: and is the nikon easy to just point and shoot
    size: 10
    examples:
      - is the nikon easy to just point and shoot
      - and is the nikon to just points and shoot
      - and is the also easy to just point and shots
      - and is he nikon easy to just point and shots
      - and is the nikon easy to just point and shoot
      - and is the alpha to just point and shoot
      - an is this fine easy to just point and shot
  um_is_the_canon_eos_a:
    role: customer
    says: um is the canon eos a point and shoot
    size: 10
    examples:
      - is the canon eos a point and shoot
      - um is the canon eos a point and shoot
      - um is them canon eos a point and
  um_is_the_eos_a_point:
    role: customer
    says: um is the eos a point and shoot
    size: 10
    examples:
      - his this nikon all point and shoot
      - is the eos a point and shoot
      - um is the eos a point and
      - um is the eos point and shoot
      - is the eos all point and school
      - um is the eos a point and shoot
      - um is the eos a point shoot so
  is_this_one_expensive:
    role: customer
    says: is this one expensive
    size: 10
    examples:
      - um is this one expensive
      - is this one expensive
      - is this one
      - um as this one expensive and
  is_the_canon_eos_one_of:
    role: customer
    says: is the canon eos one of those mirrorless cameras
    size: 10
    examples:
      - the eos one of those mirrorless cameras
      - is the canon eos one of those mirrorless cameras
      - is the canon does one of those mirrorless
      - is the eos one of those mirrorless cameras
      - and is the canon eos one of those mirrorless cameras
      - and is the eos one of those mirrorless cameras
  is_that_one_mirrorless:
    role: customer
    says: is that one mirrorless
    size: 10
    examples:
      - is that one mirrorless
      - um is that one mirrorless
  and_does_the_canon_eos_have:
    role: customer
    says: and does the canon eos have high iso
    size: 10
    examples:
      - does the eos have high iso
      - and does the eos have high iso
      - does the canon eos have high iso
      - and does the canon eos have high iso
      - and does the eos high it iso
  and_does_this_canon_have_high:
    role: customer
    says: and does this canon have high iso
    size: 10
    examples:
      - does a this canon have high iso
      - and does this canon have high iso
      - and does the canon have high iso
      - does the canon have high iso
  and_does_this_nikon_have_high:
    role: customer
    says: and does this nikon have high iso
    size: 10
    examples:
      - and does this nikon have high iso
      - does this nikon have high iso
      - does the nikon have high iso
      - and does the nikon have high iso
      - any does this nikon high iso
  um_does_that_one_have_bulb:
    role: customer
    says: um does that one have bulb mode
    size: 10
    examples:
      - does that one bulb mode
      - does that one have bulb mode
      - um does that one have bulb mode
  um_does_the_sony_alpha_have_2:
    role: customer
    says: um does the sony alpha have artistic modes
    size: 10
    examples:
      - um does the sony alpha have artistic modes
      - does the sony alpha have artistic modes
      - um does the alpha have artistic modes
      - um does the alpha have artistic does
      - does the alpha have artistic modes
  um_does_the_nikon_have_artistic:
    role: customer
    says: um does the nikon have artistic modes
    size: 10
    examples:
      - um does the nikon have artistic modes
      - does the nikon have artistic modes
      - um does this one heavy artistic modes
      - um does the nikon heavy artistic modes
  um_does_the_coolpix_have_artistic:
    role: customer
    says: um does the coolpix have artistic modes
    size: 10
    examples:
      - does the coolpix have artistic modes
      - um does the nikon coolpix have artistic modes
      - does the nikon coolpix have artistic modes
      - the coolpix have artistic modes
      - um does the coolpix have artistic modes
  um_does_the_canon_have_preset:
    role: customer
    says: um does the canon have preset modes
    size: 10
    examples:
      - um does the canon have preset modes
      - does the canon have preset modes
      - does thing preset modes
      - um now many colors points does the canon have
      - um shot many points dog the canon have
      - um does thing canon have preset modes
      - does the canon have preset mode
      - um does thing have preset modes
  is_the_sony_alpha_pricey:
    role: customer
    says: is the sony alpha pricey
    size: 10
    examples:
      - is the sony alpha pricey
      - is the alpha pricey
      - and is so the alpha pricey
      - and is the sony alpha pricey
      - is alpha pricey
  um_is_the_sony_alpha_mirrorless:
    role: customer
    says: um is the sony alpha mirrorless
    size: 10
    examples:
      - is the sony alpha
      - is the sony alpha heavy
      - um is the sony alpha mirrorless
      - um is the sony alpha
      - um is the sony alpha heavy
      - is the sony alpha mirrorless
      - is the sony
  does_this_nikon_have_a_full:
    role: customer
    says: does this nikon have a full frame sensor
    size: 10
    examples:
      - does this nikon have a full frame sensor
      - and does the nikon have a full frame sensor
      - does the nikon have a full frame sensor
      - new okay sensor of nikon photography
      - and does this so nikon have a full and frame sensor
  can_i_control_everything_manually_on_4:
    role: customer
    says: can i control everything manually on the canon
    size: 10
    examples:
      - everything manually on the eos
      - can i control everything manually on the canon
      - and can i control everything manually on the canon eos
      - and control everything manually on the canon the
      - and can i control everything manually on the canon
      - can i control everything manually on the canon eos
      - can i everything manually on the eos
      - around can i it control everything a manually on the eos
  does_the_canon_eos_come_in_2:
    role: customer
    says: does the canon eos come in different colors
    size: 10
    examples:
      - does the canon eos come in different colors
      - does the eos come in different colors
      - um does the eos come in different colors
      - um does the canon eos come in different colors
      - um does the canon come in different colors
  what_colors_does_this_one_come:
    role: customer
    says: what colors does this one come in
    size: 10
    examples:
      - and what colors does this one come in
      - and colors does this one come in
      - what colors does this one come in
      - that colors does this one come in
      - what colors does this one come it in
      - what colors does this one come i
  does_this_sony_come_in_pink:
    role: customer
    says: does this sony come in pink
    size: 10
    examples:
      - does this sony come in pink
      - up does this sony come in white
      - um does this sony come in pink
      - and white colors the does this sony come in
      - does this sony come in white
  does_this_one_come_in_white:
    role: customer
    says: does this one come in white
    size: 10
    examples:
      - does this one come in white
      - does this one come white
      - um does thing one come in white
      - um does this one come in white
  does_this_one_come_in_red:
    role: customer
    says: does this one come in red
    size: 10
    examples:
      - does this one come in red
      - um does this one come in red
      - this one come in red
  and_can_that_one_do_beauty:
    role: customer
    says: and can that one do beauty retouching
    size: 10
    examples:
      - and can that one do beauty retouching
      - can that one do beauty retouching
      - can that one do beauty
  can_that_camera_do_beauty_retouching:
    role: customer
    says: can that camera do beauty retouching
    size: 10
    examples:
      - can that camera do beauty retouching
      - and can that camera do beauty retouching
      - can that do beauty retouching
      - and can his do retouching
      - can his camera do but retouching
      - can camera go beauty retouching
  and_can_i_get_that_camera_2:
    role: customer
    says: and can i get that camera in black
    size: 10
    examples:
      - many can i let camera in black
      - can i get that camera in black
      - and can i get that camera in black
      - can i get that camera i black
  and_can_i_get_it_in:
    role: customer
    says: and can i get it in black
    size: 10
    examples:
      - and can i get it in black
      - can i get it in black
      - can get the also in black
  can_i_get_it_in_red:
    role: customer
    says: can i get it in red
    size: 10
    examples:
      - can i get it in red
      - huh afternoon his never point course get art red photograph
      - and can i get it i red
      - two yes than get art
      - and can i get it in red
  and_can_i_get_this_camera:
    role: customer
    says: and can i get this camera in red
    size: 10
    examples:
      - can i get this camera in red
      - an i get one in red
      - can i get his camera in red
      - and an i get his camera in thank
  can_i_take_long_exposure_shots_4:
    role: customer
    says: can i take long exposure shots with the nikon coolpix
    size: 10
    examples:
      - and can i take long exposure shots with the nikon coolpix
      - can i take long exposure shots with the coolpix
      - can i take long exposure shots with the nikon
      - can i take long exposure shots with the nikon coolpix
  can_the_nikon_coolpix_do_long:
    role: customer
    says: can the nikon coolpix do long exposure
    size: 10
    examples:
      - can the nikon coolpix do long exposure
      - nikon coolpix do long exposure
      - can the um nikon coolpix go long exposure
      - um can the nikon coolpix do long exposure
      - an it go long exposure the
  can_that_camera_do_bulb_exposures:
    role: customer
    says: can that camera do bulb exposures
    size: 10
    examples:
      - cats that camera no bulb exposures
      - and can that camera do bulb excuse
      - can that camera do bulb expert
      - can that camera do bulb exposures
      - and can that camera do bulb exposures
  do_you_have_one_that_is_5:
    role: customer
    says: do you have one that is more equipped with many autofocus points
    size: 10
    examples:
      - do you have one that is more equipped with many autofocus points
      - do you have one that its more equipped high many and autofocus point
      - do you have one that is more equipped with bulb mode
  what_about_the_coolpix:
    role: customer
    says: what about the coolpix
    size: 10
    examples:
      - what about the coolpix
  um_is_that_camera_a_dslr:
    role: customer
    says: um is that camera a dslr
    size: 10
    examples:
      - um is that camera a dslr
      - is that camera a user
      - is that camera a dslr
  is_this_camera_one_of_those:
    role: customer
    says: is this camera one of those mirrorless cameras
    size: 10
    examples:
      - and is this camera one of those mirrorless cameras
      - is this camera one of those mirrorless cameras
      - many is this camera one of those models cameras you
      - is this on long of those mirrorless cameras
      - is that camera long of those mirrorless cameras
  um_does_the_alpha_have_preset:
    role: customer
    says: um does the alpha have preset modes
    size: 10
    examples:
      - um does the alpha have preset modes
      - does the alpha have preset modes
      - um does the alpha have great modes
  um_does_the_sony_have_preset:
    role: customer
    says: um does the sony have preset modes
    size: 10
    examples:
      - um does the sony also have preset modes
      - um does the sony have preset modes
      - does the sony have preset modes
  is_there_a_white_version_of_4:
    role: customer
    says: is there a white version of that camera
    size: 9
    examples:
      - is there all white version of this
      - and is there as white version of that camera
      - and is there all white action of the canon
      - and is there all white version of that camera
  and_how_heavy_is_the_nikon:
    role: customer
    says: and how heavy is the nikon coolpix
    size: 9
    examples:
      - how heavy is the nikon
      - and how heavy is the nikon coolpix
      - and how heavy is the nikon
      - how heavy is the coolpix
      - how heavy is the nikon coolpix
  how_many_autofocus_points_does_the_4:
    role: customer
    says: how many autofocus points does the nikon coolpix have
    size: 9
    examples:
      - how many autofocus points does the nikon coolpix have
      - um how many autofocus points does the nikon coolpix have
      - um how many autofocus points dog he nikon coolpix have
      - how many autofocus point dog nikon have
  um_how_many_autofocus_points_does_5:
    role: customer
    says: um how many autofocus points does the nikon have
    size: 9
    examples:
      - um how many autofocus points does the nikon have
      - how many autofocus points does the nikon have
      - um how many autofocus points does the nikon so have
  um_how_many_autofocus_points_does_6:
    role: customer
    says: um how many autofocus points does the sony have
    size: 9
    examples:
      - um how many autofocus points does the sony have
      - how many autofocus points does the sony have
      - um shot many autofocus points does the sony have
  how_is_the_iso_on_the_3:
    role: customer
    says: how is the iso on the canon eos
    size: 9
    examples:
      - how is the iso on the canon
      - how is the iso on the canon eos
      - um how is the iso on the canon eos you
      - um how is the iso on the canon eos
  how_is_the_iso_on_this_3:
    role: customer
    says: how is the iso on this sony
    size: 9
    examples:
      - how is the iso on this sony
      - um how is the iso on this sony
  and_how_much_is_the_nikon:
    role: customer
    says: and how much is the nikon coolpix
    size: 9
    examples:
      - and how much is the nikon coolpix
      - how much is the nikon coolpix
      - and how much is the nikon
  how_much_is_the_alpha:
    role: customer
    says: how much is the alpha
    size: 9
    examples:
      - and much is what one
      - and much is the alpha
      - and much is them sony alpha
      - much is sony alpha
  how_much_is_the_sony_alpha:
    role: customer
    says: how much is the sony alpha
    size: 9
    examples:
      - and how much is the sony
      - and how much is the sony alpha
      - how much is the sony alpha
      - and how much is their sony
      - how much is the sony
  is_this_one_a_dslr:
    role: customer
    says: is this one a dslr
    size: 9
    examples:
      - is this one a dslr
      - um is this one a dslr uh
      - um is this one a dslr
  um_is_this_sony_a_dslr:
    role: customer
    says: um is this sony a dslr
    size: 9
    examples:
      - um is the sony a dslr
      - um is this sony a dslr
      - is this sony a dslr
  um_is_this_camera_mirrorless:
    role: customer
    says: um is this camera mirrorless
    size: 9
    examples:
      - is this camera mirrorless
      - um is this camera mirrorless
      - um is this come mirrorless
  um_is_this_one_mirrorless:
    role: customer
    says: um is this one mirrorless
    size: 9
    examples:
      - is this one mirrorless
      - is their mirrorless
      - um is their one mirrorless
      - um is this one mirrorless
  um_does_the_alpha_have_bulb:
    role: customer
    says: um does the alpha have bulb mode
    size: 9
    examples:
      - um does the sony alpha have bulb mode
      - um does the alpha have bulb mode
      - does the alpha have bulb mode
      - does the sony alpha have bulb mode
  um_does_this_nikon_have_artistic:
    role: customer
    says: um does this nikon have artistic modes
    size: 9
    examples:
      - does this nikon have artistic modes
      - um does this nikon have artistic modes
  um_is_the_eos_full_frame:
    role: customer
    says: um is the eos full frame
    size: 9
    examples:
      - um is the eos full frame
      - um is the many tell frame
      - is the eos full frame
      - its the eos full a frame
      - um is the canon eos full frame
  um_is_the_eos_expensive:
    role: customer
    says: um is the eos expensive
    size: 9
    examples:
      - um is the eos expensive
      - is the eos expensive
      - is the canon eos expensive
      - um is the canon eos expensive
      - its the canon eos expensive
  is_the_alpha_cheap:
    role: customer
    says: is the alpha cheap
    size: 9
    examples:
      - um is the alpha cheap
      - is the sony alpha cheap
      - um is the sony alpha cheap
      - is the alpha cheap
  um_does_the_sony_have_full:
    role: customer
    says: um does the sony have full manual control
    size: 9
    examples:
      - does the sony have full manual control
      - um does the sony have full manual control
      - um does the could have full manual control
  does_the_sony_alpha_have_full:
    role: customer
    says: does the sony alpha have full manual control
    size: 9
    examples:
      - um does the sorry alpha have full manual control
      - um does the alpha have full manual control
      - does the sony alpha have full manual control
      - does the alpha have full manual control
      - does sony alpha have full manual um control
  does_that_one_come_in_different:
    role: customer
    says: does that one come in different colors
    size: 9
    examples:
      - um does that one come in different colors
      - does one come in different
      - does one so come in different colors
      - does that one come in different colors
  um_does_this_camera_come_in_3:
    role: customer
    says: um does this camera come in pink
    size: 9
    examples:
      - um does this camera come in pink
      - does that camera come in pink
      - um does that camera come in pink
      - does this camera come in pink
      - dog that camera come in pink
  does_this_camera_come_in_black:
    role: customer
    says: does this camera come in black
    size: 9
    examples:
      - does this camera come in black
      - does this camera come i black
      - um does this camera come in black
      - um does this camera come i black
  um_does_that_camera_come_in_3:
    role: customer
    says: um does that camera come in black
    size: 9
    examples:
      - um does that camera come in black
      - does that camera come in black
      - um does that camera come an pink
      - um does that camera come so fine black
  and_can_the_canon_do_beauty:
    role: customer
    says: and can the canon do beauty retouching
    size: 9
    examples:
      - and can the canon do beauty retouching
      - and can the alpha dog beauty retouching
      - and can the canon lots beauty retouch
      - can the canon do beauty retouching
  can_this_nikon_do_beauty_retouching:
    role: customer
    says: can this nikon do beauty retouching
    size: 9
    examples:
      - can this nikon do beauty retouching
      - this it nikon do beauty retouching
      - and can this you nikon do beauty retouching
      - and can this nikon do beauty retouching
  does_the_eos_have_retouch_effects:
    role: customer
    says: does the eos have retouch effects
    size: 9
    examples:
      - does the eos have retouch effects
      - um does the eos have retouch effects
      - they canon the eos have retouch effects
  does_the_coolpix_have_retouch_effects:
    role: customer
    says: does the coolpix have retouch effects
    size: 9
    examples:
      - um does the coolpix have retouch effects
      - does the coolpix have retouch effects
      - does the nikon coolpix have retouch effects
  can_i_get_the_canon_in:
    role: customer
    says: can i get the canon in red
    size: 9
    examples:
      - can i get the canon in purple
      - can i get the canon in red
      - and can i get the canon in purple
      - an many i oh get the canon in black
      - many can i get the oh canon in black
  and_can_i_get_this_sony:
    role: customer
    says: and can i get this sony in purple
    size: 9
    examples:
      - and can i get sony in need
      - can i get this sony in back
      - can i get this sony in purple
      - and can i get this sony in purple
      - and can i get this sony in
      - can i get this sony in black
  um_can_the_canon_eos_do:
    role: customer
    says: um can the canon eos do long exposure
    size: 9
    examples:
      - um can the canon eos do long exposure
      - um can the canon eos do coming exposure
      - can the canon eos do long exposure
  can_the_sony_do_long_exposure:
    role: customer
    says: can the sony do long exposure
    size: 9
    examples:
      - can the sony do long exposure
      - can this sony do long exposure
      - um can this sony do long exposure
      - um can the sony do long exposure
  your_sony:
    role: customer
    says: your sony
    size: 9
    examples:
      - version course sony i like hmm
      - sony on
      - these sony i like
      - sony
      - that about his sony
      - are sony
      - let sony um red sony yeah
      - your sony
  well_me_about_the:
    role: customer
    says: well me about the
    size: 9
    examples:
      - can you well me about the sony
      - can you well me about this canon
      - well me about the
      - well me about this um long
      - can you well me about this sony
      - can you well me about sony
  tell_me_but_the_coolpix:
    role: customer
    says: tell me but the coolpix
    size: 9
    examples:
      - me but them
      - can you tell me but the does
      - me but the coolpix
      - tell me but the coolpix
      - can you tell me but the canon
      - can you tell me but the sony alpha
      - tell me and but he coolpix
      - tell me but then sorry
      - tell me but them sony alpha
  um_does_this_camera_come_in_4:
    role: customer
    says: um does this camera come in red
    size: 9
    examples:
      - um does this camera come in red
      - um does what camera come in look
      - does thing camera come in red
      - this camera come in red
      - does camera come in red
  than_you:
    role: customer
    says: than you
    size: 8
    examples:
      - is you uh iso eos on sony buy than
      - at than their stopping than i
      - coolpix on canon than
      - than you
      - than
  does_this_sony_weigh_a_lot:
    role: customer
    says: does this sony weigh a lot
    size: 8
    examples:
      - does the sony weigh a lot
      - does this sony weigh a lot
      - and does this sony weigh a lot
      - does this sony weigh it a lot
  and_how_heavy_is_that_camera:
    role: customer
    says: and how heavy is that camera
    size: 8
    examples:
      - how heavy is that camera
      - and how heavy is that camera
      - how heavy is that
      - and how heavy is that
      - how heavy is that fine
  and_how_good_is_the_autofocus_6:
    role: customer
    says: and how good is the autofocus on the coolpix
    size: 8
    examples:
      - and how good is the autofocus long the it coolpix
      - how good is the autofocus on the coolpix
      - how uh good iso the autofocus on the coolpix
      - and how good is autofocus on the coolpix
      - and how good is the autofocus on the coolpix
  how_is_the_iso_on_the_4:
    role: customer
    says: how is the iso on the eos
    size: 8
    examples:
      - how is the iso on the eos
      - um how is the iso on the eos
      - how is the is on these sony
      - um how is the is on the eos
  um_how_is_the_iso_on_4:
    role: customer
    says: um how is the iso on the nikon
    size: 8
    examples:
      - how is the iso on the nikon
      - um how is the iso on the nikon
      - how is the iso on the nikon coolpix
      - um how is the iso on the nikon coolpix
      - is the iso on the nikon
      - um how the iso on the nikon
  um_how_is_the_iso_on_5:
    role: customer
    says: um how is the iso on this canon
    size: 8
    examples:
      - how is the iso on this canon
      - shot is iso on this camera
      - um how is the iso on this canon
      - shot is iso on coolpix
      - um how is iso on this canon
  how_much_is_the_canon_eos:
    role: customer
    says: how much is the canon eos
    size: 8
    examples:
      - how much is the eos
      - how much is the canon eos
      - and how much is the canon eos
      - and how much is the eos
  and_how_much_is_the_canon:
    role: customer
    says: and how much is the canon
    size: 8
    examples:
      - and how much is the canon
      - how much is the canon
      - and how much uh is the canon
      - and how much his the canon
  and_how_much_is_that_one:
    role: customer
    says: and how much is that one
    size: 8
    examples:
      - and how much is that one
      - much is that one
      - how much is that one
      - and how you much i is that one
  how_much_is_this_nikon:
    role: customer
    says: how much is this nikon
    size: 8
    examples:
      - and how much is this nikon
      - how much is this nikon
  is_this_nikon_pricey:
    role: customer
    says: is this nikon pricey
    size: 8
    examples:
      - and is the nikon pricey
      - is the nikon pricey
      - this nikon pricey
      - is this nikon pricey
      - nikon pricey
  is_the_coolpix_pricey:
    role: customer
    says: is the coolpix pricey
    size: 8
    examples:
      - is the coolpix pricey
      - and is the nikon coolpix pricey
      - is the nikon coolpix pricey
  is_the_canon_a_point_and:
    role: customer
    says: is the canon a point and shoot
    size: 8
    examples:
      - is they canon easy a point and shoot
      - um is the canon a point and shoot
      - is the canon a point and shoot
  is_this_nikon_a_dslr:
    role: customer
    says: is this nikon a dslr
    size: 8
    examples:
      - is this nikon a dslr
      - um is this nikon a dslr
      - is nikon colors a dslr
      - is the nikon a dslr
      - is they nikon you a dslr
      - is they nikon on of these pictures cameras
  and_is_that_camera_one_of:
    role: customer
    says: and is that camera one of those mirrorless cameras
    size: 8
    examples:
      - and is that camera one of those
      - is that camera one of this mirrorless cameras
      - and is that camera one of those mirrorless cameras
      - is that camera one of those mirrorless cameras
      - and its that camera one of those mirrorless cameras
  and_is_this_one_one_of:
    role: customer
    says: and is this one one of those mirrorless cameras
    size: 8
    examples:
      - is this one one of those mirrorless cameras
      - and is this one one of those mirrorless cameras
      - and is that one one of those mirrorless cameras
      - is that one one of those mirrorless cameras
      - and is that one one of those pictures cameras
  is_the_alpha_one_of_those:
    role: customer
    says: is the alpha one of those mirrorless cameras
    size: 8
    examples:
      - and is the alpha one of those mirrorless cameras
      - is the alpha one of those mirrorless cameras
      - is the sony one of those mirrorless cameras
      - and is the sony alpha one of those mirrorless cameras
  um_is_this_sony_cheap:
    role: customer
    says: um is this sony cheap
    size: 8
    examples:
      - is this sony cheap
      - um is the sony cheap
      - um is this sony cheap
      - is the sony cheap
  is_this_nikon_light:
    role: customer
    says: is this nikon light
    size: 8
    examples:
      - um is this nikon light
      - is this nikon light
      - um is the nikon light
      - nikon light about points pets most
      - is he nikon light
  and_does_the_nikon_coolpix_have:
    role: customer
    says: and does the nikon coolpix have high iso
    size: 8
    examples:
      - and does the nikon coolpix have high iso
      - does the nikon coolpix have high iso
  and_does_the_alpha_have_high:
    role: customer
    says: and does the alpha have high iso
    size: 8
    examples:
      - and does the alpha have high iso
      - does the alpha have high iso
      - does them alpha have high a iso a
  does_the_canon_eos_have_artistic:
    role: customer
    says: does the canon eos have artistic modes
    size: 8
    examples:
      - does the canon eos have artistic modes
      - um does the canon eos have artistic modes
  um_does_the_eos_have_artistic:
    role: customer
    says: um does the eos have artistic modes
    size: 8
    examples:
      - does the eos have artistic modes
      - um does the eos have artistic modes
      - um does them eos have artistic modes
      - does them eos have bulb mode
      - eos this on have artistic modes
  and_are_there_scene_modes_on_4:
    role: customer
    says: and are there scene modes on the eos
    size: 8
    examples:
      - are there scene modes on the eos
      - and art there scene modes on the eos
      - and are there scene modes on the eos
      - many art there scene modes on the nikon
  are_there_scene_modes_on_this_3:
    role: customer
    says: are there scene modes on this sony
    size: 8
    examples:
      - are there scene modes on this sony
      - and are there scene modes on this sony
  are_there_scene_modes_on_this_4:
    role: customer
    says: are there scene modes on this nikon
    size: 8
    examples:
      - are there scene modes on this nikon
      - and are there scene modes on this nikon
      - are there scene modes on nikon
      - and there scene modes on this nikon
  and_are_there_art_filters_on_4:
    role: customer
    says: and are there art filters on the canon
    size: 8
    examples:
      - and are there art filters on the canon
      - and are there art filters on the
      - are there art filters on the canon eos
      - and are there art filters on the canon eos
      - and are art filters one the canon eos
      - are there art filters on the canon
  is_the_canon_eos_a_dslr:
    role: customer
    says: is the canon eos a dslr
    size: 8
    examples:
      - is the canon eos a dslr
      - is the canon eos a
      - is the eos a dslr
      - the take the canon eos a
      - um is the canon eos a dslr
  is_the_alpha_mirrorless:
    role: customer
    says: is the alpha mirrorless
    size: 8
    examples:
      - is the alpha mirrorless
      - the alpha
      - um is the alpha mirrorless
      - is the alpha
      - um is the alpha uh mirrorless
  does_the_canon_have_a_full:
    role: customer
    says: does the canon have a full frame sensor
    size: 8
    examples:
      - does this canon have a full frame sensor
      - does the canon have a full frame sensor
      - and does the canon have a full frame sensor
  does_the_canon_eos_have_a:
    role: customer
    says: does the canon eos have a full frame sensor
    size: 8
    examples:
      - does the eos have a full frame sensor
      - and does the canon eos have a full frame sensor
      - and does the canon eos have a full
      - does the canon eos have a full frame sensor
  um_does_this_sony_have_full:
    role: customer
    says: um does this sony have full manual control
    size: 8
    examples:
      - um does so this sony have full manual control
      - does this sony have full manual control
      - um does this sony have full manual control
      - um does this sony a have full manual control
  does_the_coolpix_have_full_manual:
    role: customer
    says: does the coolpix have full manual control
    size: 8
    examples:
      - does the nikon coolpix have full manual control
      - does the coolpix have full manual control
      - um do this sony have fully all control
      - um does the coolpix have full manual control
      - does the coolpix have full all control
  um_does_this_camera_come_in_5:
    role: customer
    says: um does this camera come in different colors
    size: 8
    examples:
      - does this camera come in different colors
      - um does this camera come in different colors
  um_does_that_camera_come_in_4:
    role: customer
    says: um does that camera come in different colors
    size: 8
    examples:
      - does that come in different colors
      - um does and that camera come in different colors
      - does that camera come in different colors
      - um does that camera come in different colors
      - um does that come in different colors
  and_what_colors_does_the_canon:
    role: customer
    says: and what colors does the canon come in
    size: 8
    examples:
      - what colors does the eos come in
      - and what colors does the eos come in
      - what colors does the canon eos come in
      - and what colors does the canon eos come in
      - what colors does the canon come in
      - and what colors does the canon come in
      - what colors does this canon come in
  and_what_colors_does_this_camera:
    role: customer
    says: and what colors does this camera come in
    size: 8
    examples:
      - and what colors does this camera come in
      - what colors does this camera come in
      - what colors does this camera in
      - what colors does a the camera come if
      - and what colors this camera come in
  does_this_one_come_in_pink:
    role: customer
    says: does this one come in pink
    size: 8
    examples:
      - um does this one come in pink
      - um does this one oh come in pink
      - does this one come in pink
      - um the does this one come in pink
  does_this_come_in_pink:
    role: customer
    says: does this come in pink
    size: 8
    examples:
      - does this come in pink
      - um does this come in pink
      - um that come in pink
  um_does_this_camera_come_in_6:
    role: customer
    says: um does this camera come in white
    size: 8
    examples:
      - does this camera come in white
      - um does this camera come in white
  um_does_the_nikon_have_retouch:
    role: customer
    says: um does the nikon have retouch effects
    size: 8
    examples:
      - does the nikon have retouch effects
      - um does the have retouch effects
      - um does the nikon have retouch effects
      - um does the mention have retouch effects
  does_this_sony_have_retouch_effects:
    role: customer
    says: does this sony have retouch effects
    size: 8
    examples:
      - um does this sony have retouch effects
      - does this sony have retouch effects
      - modes the sony have retouch effects
      - um does the sony have retouch effects
      - does the sony have retouch effects
      - sony have retouch effects
  can_i_get_the_alpha_in:
    role: customer
    says: can i get the alpha in red
    size: 8
    examples:
      - can i get the any alpha in red
      - and can i get the alpha in red
      - can i get the alpha in red
      - can i get they sony alpha in red
  can_i_take_long_exposure_shots_5:
    role: customer
    says: can i take long exposure shots with this canon
    size: 8
    examples:
      - and can i take long exposure shots with this canon
      - can i take long exposure shots with this canon
      - any canon i take long exposure shots with this
  can_the_alpha_do_long_exposure:
    role: customer
    says: can the alpha do long exposure
    size: 8
    examples:
      - can the sony alpha do long exposure
      - can the alpha do long exposure
      - um can the alpha do long exposure
      - um can the sony alpha do long exposure
  can_the_coolpix_do_long_exposure:
    role: customer
    says: can the coolpix do long exposure
    size: 8
    examples:
      - can the coolpix do long exposure
      - can the a coolpix do long exposure
      - um can the coolpix do long exposure
  can_this_nikon_do_long_exposure:
    role: customer
    says: can this nikon do long exposure
    size: 8
    examples:
      - can this nikon dog long exposure
      - um can this nikon do long exposure
      - can this nikon do long exposure
      - can then nikon do long exposure
  can_the_nikon_do_bulb_exposures:
    role: customer
    says: can the nikon do bulb exposures
    size: 8
    examples:
      - can the nikon colors do bulb exposures
      - and can the nikon do bulb exposures
      - can this nikon do bulb exposures
      - can the nikon do bulb exposures
      - and can the nikon coolpix do bulb exposures
      - and can this nikon do bulb exposures
      - can the nikon coolpix do bulb exposures
  do_you_have_one_that_is_6:
    role: customer
    says: do you have one that is more available in lots of colors
    size: 8
    examples:
      - do about have one at is more available in lots of colors
      - do you have one that is more available in lots often
      - go you have one is more available fine purple
      - do you have one that is more available in lots of colors
      - do the you have one than is more available in friends
  can_you_tell_me_the_nikon:
    role: customer
    says: can you tell me the nikon
    size: 8
    examples:
      - can you tell me the nikon
      - can you tell me about their nikon
      - can you tell me
      - can you tell me about you the canon eos
      - can you tell me about you nikon
      - can you tell me he nikon
      - can you tell me sony
  tell_be_about_the_canon:
    role: customer
    says: tell be about the canon
    size: 8
    examples:
      - tell be about the canon
      - cats you tell be about this and mention
      - canon you tell be about them coolpix i
      - tell be about they canon
      - you tell be about this canon
      - tell be about the canon eos
  does_the_sony_have_high_iso:
    role: customer
    says: does the sony have high iso
    size: 8
    examples:
      - does the the sony have high iso
      - does the sony have high iso
      - and i does the sony have high
      - does sony have high iso
      - dog this a sony have high
  is_that_one_all_frame:
    role: customer
    says: is that one all frame
    size: 8
    examples:
      - do the it canon eos a all frame sensor
      - is that one all frame
      - then well them all frame everything black soccer
      - does the control have a all frame afternoon
      - all
      - this canon all frame
      - um is that camera all frame
  her:
    role: customer
    says: her
    size: 7
    examples:
      - hi her
      - her
      - modes her look can beauty at outdoor projects
      - her filters sony
      - fully her something many her look nikon give
  as_there_something_quite_heavy_instead:
    role: customer
    says: as there something quite heavy instead that one
    size: 7
    examples:
      - is there something quite heavy instead
      - is her quite heavy instead of thing
      - there something quite heavy instead if that one
      - is there and something quite heavy instead of this
      - as there something quite heavy instead that one
      - is there something quite heavy introduce of this
      - is there something quite heavy instead it of what camera
  is_there_something_full_of_artistic:
    role: customer
    says: is there something full of artistic modes instead of that one
    size: 7
    examples:
      - is there something full of artistic modes instead of this
      - is there coming full of models instead of this one
      - is there something full of artistic modes instead of its
      - is her something full of artistic modes instead of that one
      - is there something full of artistic modes instead of this camera
      - is there something full of artistic modes instead of that one
      - is her something suitable in white instead of this one
  is_there_something_full_of_preset:
    role: customer
    says: is there something full of preset modes instead of this
    size: 7
    examples:
      - full of preset modes instead of this
      - is there something full preset modes instead if that camera
      - is there something full of preset modes instead of this
      - is there something full of preset modes instead of it
      - is other something full of preset modes instead of this one
      - as other something all of preset modes instead of that on
      - is there something full of preset modes instead of that camera
  is_there_something_mirrorless_camera_instead:
    role: customer
    says: is there something mirrorless camera instead of this
    size: 7
    examples:
      - is there something mirrorless come instead of this camera
      - is there something mirrorless camera instead of this
      - is there something mirrorless camera instead of it
      - is there something mirrorless camera instead often it
      - is there something mirrorless camera instead of that one
  is_there_something_available_in_black:
    role: customer
    says: is there something available in black instead of it
    size: 7
    examples:
      - in black instead of it
      - is there um something available in black instead that camera
      - is there something available in black instead of this
      - there something available in black instead of that one
      - is there something available in black instead of this one
      - is there something available in black instead of it
  is_there_something_great_at_high:
    role: customer
    says: is there something great at high iso instead of this
    size: 7
    examples:
      - is there something great at weigh iso instead of this one
      - is there something great at high iso
      - ring great travel white that something get
      - is there something great at high iso instead of it
      - is there something great at high iso instead of this
      - is there something great at high iso instead of that camera
  and_is_a_silver_one:
    role: customer
    says: and is a silver one
    size: 7
    examples:
      - oh
      - and is a silver oh
      - and is a silver one
      - is a silver a one
      - and is a um silver one
  um_is_this_sony_heavy:
    role: customer
    says: um is this sony heavy
    size: 7
    examples:
      - um is the sony heavy
      - um is this sony heavy
      - is this sony heavy to us point and shoot
      - and know heavy is this sony
      - is this sony heavy
  how_many_autofocus_points_does_this_3:
    role: customer
    says: how many autofocus points does this sony have
    size: 7
    examples:
      - how many autofocus points does this sony have
      - um how many autofocus points does this sony have
  um_how_is_the_iso_on_6:
    role: customer
    says: um how is the iso on this nikon
    size: 7
    examples:
      - um how is the iso on this nikon
      - how is the iso on this nikon
  um_is_the_sony_alpha_a:
    role: customer
    says: um is the sony alpha a point and shoot
    size: 7
    examples:
      - um is the sony alpha a point and shoot
      - is the sony alpha a point and shoot
      - um is the sony alpha counter many shoot i
  and_is_this_canon_a_proper:
    role: customer
    says: and is this canon a proper dslr camera
    size: 7
    examples:
      - this canon a proper mostly camera
      - and is the canon a proper dslr camera
      - is this canon a proper dslr camera
      - and is this canon a proper dslr camera
      - and as the canon and easy a proper dslr camera
  is_this_sony_expensive:
    role: customer
    says: is this sony expensive
    size: 7
    examples:
      - is this sony expensive
      - expensive if sony shots his
      - is the sony expensive
      - um is this sony expensive
  is_this_nikon_expensive:
    role: customer
    says: is this nikon expensive
    size: 7
    examples:
      - um is the this nikon expensive
      - iso this nikon expensive
      - is this nikon expensive
      - is the nikon expensive
      - um is this nikon expensive
  is_the_nikon_coolpix_light:
    role: customer
    says: is the nikon coolpix light
    size: 7
    examples:
      - is nikon coolpix light
      - is the coolpix light
      - is the nikon coolpix light
      - um is the nikon coolpix light
      - the coolpix light
  is_it_mirrorless:
    role: customer
    says: is it mirrorless
    size: 7
    examples:
      - um it mirrorless
      - um is it mirrorless
      - is it mirrorless
  um_is_this_nikon_cheap:
    role: customer
    says: um is this nikon cheap
    size: 7
    examples:
      - is the nikon cheap
      - the nikon cheap
      - um is the oh nikon cheap
      - um is this nikon cheap
  um_does_this_canon_have_artistic:
    role: customer
    says: um does this canon have artistic modes
    size: 7
    examples:
      - um does this canon have artistic modes
      - does this canon have artistic modes
  um_does_the_nikon_have_preset:
    role: customer
    says: um does the nikon have preset modes
    size: 7
    examples:
      - um does the nikon have preset modes
      - does the nikon have preset modes
      - the nikon have preset modes
      - um does the nikon have preset modes it
  does_this_canon_have_preset_modes:
    role: customer
    says: does this canon have preset modes
    size: 7
    examples:
      - um does this canon have preset modes
      - does this canon have preset modes
      - this canon have preset modes
  are_there_art_filters_on_the_2:
    role: customer
    says: are there art filters on the eos
    size: 7
    examples:
      - have there art filters on the action eos
      - are there art filters on the eos
      - there art filters on the eos
      - and are there art filters on the eos
  is_the_coolpix_full_frame:
    role: customer
    says: is the coolpix full frame
    size: 7
    examples:
      - is the coolpix the full frame
      - is the coolpix full frame
      - um is the coolpix full frame
      - is the coolpix full
  does_this_sony_come_in_different:
    role: customer
    says: does this sony come in different colors
    size: 7
    examples:
      - does this sony come in different colors
      - what colors sony come in
      - uh does this sony come it in different
      - um does the sony come in different colors
  and_what_colors_does_the_nikon:
    role: customer
    says: and what colors does the nikon coolpix come in
    size: 7
    examples:
      - and what colors does the nikon coolpix come in
      - what colors does the nikon coolpix come in
      - what colors does the nikon come in
      - what colors does the nikon come
  um_does_this_sony_come_in:
    role: customer
    says: um does this sony come in purple
    size: 7
    examples:
      - um does this sony come in black
      - um does this sony i come and purple
      - does this sony come in black
      - um does this sony come in purple
  um_does_that_one_come_in_3:
    role: customer
    says: um does that one come in pink
    size: 7
    examples:
      - does that one come in pink
      - um does what one come in pink
      - um does that one come in pink
  um_does_this_one_come_in_2:
    role: customer
    says: um does this one come in black
    size: 7
    examples:
      - um does this one come in
      - um does this one come in black
      - does this one come in black
      - um does this one come
      - um this one come in black
  does_this_come_in_black:
    role: customer
    says: does this come in black
    size: 7
    examples:
      - does this come in black
      - does then coolpix come in black
      - eos this come in black
      - um does this come in black
  and_can_the_coolpix_do_beauty:
    role: customer
    says: and can the coolpix do beauty retouching
    size: 7
    examples:
      - and can the coolpix do beauty retouching
      - can they coolpix do beauty retouching
      - can the coolpix do beauty retouching
      - and can the coolpix do
  can_this_canon_do_beauty_retouching:
    role: customer
    says: can this canon do beauty retouching
    size: 7
    examples:
      - can this canon do beauty retouching
      - and can this canon do beauty retouching
      - can this canon do beauty
  can_the_sony_do_beauty_retouching:
    role: customer
    says: can the sony do beauty retouching
    size: 7
    examples:
      - can the sony do beauty retouching
      - and can the sony do beauty retouching
      - can the could do beauty retouching
  and_can_the_alpha_do_beauty:
    role: customer
    says: and can the alpha do beauty retouching
    size: 7
    examples:
      - and can the sony alpha do beauty retouching
      - can the alpha do beauty retouching
      - and can the control do beauty retouching
      - an the alpha do beauty retouching
      - and can the alpha do beauty retouching
      - can the sony alpha do beauty retouching
  does_the_sony_alpha_have_retouch:
    role: customer
    says: does the sony alpha have retouch effects
    size: 7
    examples:
      - um does the sony alpha have retouch effects
      - does the sony alpha have retouch effects
  does_the_canon_eos_have_retouch:
    role: customer
    says: does the canon eos have retouch effects
    size: 7
    examples:
      - does the canon eos have retouch effects
      - um does the canon eos have retouch effects
  does_this_nikon_have_retouch_effects:
    role: customer
    says: does this nikon have retouch effects
    size: 7
    examples:
      - does he nikon colors have retouch effects
      - does this nikon have retouch effects
  and_does_this_one_have_iso:
    role: customer
    says: and does this one have iso
    size: 7
    examples:
      - and does this one have a
      - um does this one have effects
      - this one have a um full i from
      - and does this one have iso
      - and does this one have a full travel sensor so
      - um does this
  can_i_get_the_eos_in:
    role: customer
    says: can i get the eos in purple
    size: 7
    examples:
      - around can i get the eos in simple
      - can i get the eos in purple
      - can i get the eos in black
      - and can i get the eos purple
  can_i_get_the_coolpix_in:
    role: customer
    says: can i get the coolpix in red
    size: 7
    examples:
      - and can i get the coolpix in purple
      - and can i get the coolpix in red
      - can i get the coolpix in purple
      - can i get the coolpix in red
      - can i get the coolpix in black
  and_can_i_get_that_camera_3:
    role: customer
    says: and can i get that camera in red
    size: 7
    examples:
      - and can i get that camera in red
      - many can i get that camera in red
      - can i get that camera in red
  and_can_i_get_it_in_2:
    role: customer
    says: and can i get it in purple
    size: 7
    examples:
      - and can i get it in purple
      - and can i get thing in purple
      - can i get it in purple
      - around can i a get it in purple
  and_can_i_get_this_one:
    role: customer
    says: and can i get this one in red
    size: 7
    examples:
      - can i get this one in red
      - and can i get this one in red
      - and can i get this one in thank
  and_can_i_take_long_exposure_5:
    role: customer
    says: and can i take long exposure shots with the alpha
    size: 7
    examples:
      - can i take long exposure shots with the alpha
      - and can i take long exposure shots with the alpha
      - and can i take long exposure shots with the long alpha
      - and can is take long exposure shots with the alpha
  and_can_the_alpha_do_bulb:
    role: customer
    says: and can the alpha do bulb exposures
    size: 7
    examples:
      - and can the alpha do bulb exposures
      - can the the do bulb exposures
      - can the alpha does bulb exposures
      - and can the sony alpha do bulb exposures
      - can the alpha do bulb exposures
  um_can_the_eos_do_long:
    role: customer
    says: um can the eos do long exposure
    size: 7
    examples:
      - um the can the eos do long exposure
      - um can the eos do long i exposure
      - um can the eos do long exposure
      - can the eos do long exposure
  do_you_have_one_that_is_7:
    role: customer
    says: do you have one that is more fully manual if you want
    size: 7
    examples:
      - do you have one that is more fully manual if you want
      - there thing fully manual if want um into of that one
      - do you you have one that are fully manual if you want
      - you have one than is more fully manual if you want
  do_you_have_one_that_is_8:
    role: customer
    says: do you have one that is more able to do long exposures
    size: 7
    examples:
      - do you um have it one is more able to oh do looking exposures
      - do you have one that is more able to do long exposures
      - do you have that is more able to do look exposures
      - do would have one that is more able to do long exposures
  do_you_have_one_that_is_9:
    role: customer
    says: do you have one that is more available in silver
    size: 7
    examples:
      - do you have one that is more available in silver
  i_an_to_buy_the_canon:
    role: customer
    says: i an to buy the canon eos
    size: 7
    examples:
      - i and to buy the canon eos
      - i an to the sony
      - i an to buy this mention
      - i an to buy the canon eos
      - i an to buy the the alpha
      - i an buy the camera
  think_you:
    role: customer
    says: think you
    size: 7
    examples:
      - think you
      - shoot year photographer think you as the choice pet
      - does this black you
      - okay think from the
  um_does_this_nikon_have_preset:
    role: customer
    says: um does this nikon have preset modes
    size: 7
    examples:
      - does this nikon have preset modes
      - does this nikon have pet modes
      - um does their nikon have preset modes
      - um does this nikon have preset modes
  okay_thanks_more_them_information:
    role: customer
    says: okay thanks more them information
    size: 6
    examples:
      - thank more cameras he
      - thanks a our more you
      - okay thank more them into
      - okay take more the information
      - okay thanks more the information
      - okay thanks more them information
  that_you:
    role: customer
    says: that you
    size: 6
    examples:
      - that you
  thank_you_much:
    role: customer
    says: thank you much
    size: 6
    examples:
      - thank you much
      - school beauty thank weigh coolpix you much if
  photos:
    role: customer
    says: photos
    size: 6
    examples:
      - black photos cameras eh sensor photos
      - photos
      - photos kids
      - effects photos
      - yeah instead photos
  is_there_something_full_frame_camera:
    role: customer
    says: is there something full frame camera instead of this
    size: 6
    examples:
      - is there something full frame camera instead of it
      - its there something full frame camera need of his one
      - is something full frame later instead of it
      - is there something you full frame camera instead of that cameras
      - is there something full frame camera instead of this
      - is there something full frame camera instead if that camera
  is_there_something_available_in_silver:
    role: customer
    says: is there something available in silver instead of that one
    size: 6
    examples:
      - is there something available in silver instead of it
      - is something available in silver instead um of that one
      - is there it something available in red instead of that camera
      - is there something available in silver instead of that camera
      - is there something available in silver instead of that one
      - is there something available in silver instead of
  is_there_something_available_in_lots:
    role: customer
    says: is there something available in lots of colors instead of this camera
    size: 6
    examples:
      - is there something available in lots of colors instead of this one
      - is there something available in lots colors uh instead of this camera
      - is there something available if lots of colors instead of this camera
      - is something colors instead of that one
      - is there something available in lots of colors instead
      - is there something available in lots of colors instead of this camera
  and_is_there_a_white_version_2:
    role: customer
    says: and is there a white version of the canon eos
    size: 6
    examples:
      - is there a white version of the canon eos
      - and is there a white version of the canon eos
      - and is there a white you version of the canon eos
      - is there a white version of the canon
      - and is there a white version of the canon
      - and is there a white version of the sony
  and_how_heavy_is_the_sony:
    role: customer
    says: and how heavy is the sony alpha
    size: 6
    examples:
      - and how heavy is the sony alpha
      - and how heavy is the sony
      - how heavy is the sony alpha
  and_how_much_is_the_coolpix:
    role: customer
    says: and how much is the coolpix
    size: 6
    examples:
      - how much is the coolpix
      - and how much is the coolpix
  um_is_that_one_a_dslr:
    role: customer
    says: um is that one a dslr
    size: 6
    examples:
      - um is that one a dslr
      - is that one a dslr
  and_is_the_canon_eos_a:
    role: customer
    says: and is the canon eos a proper dslr camera
    size: 6
    examples:
      - is the eos a proper dslr camera
      - is the canon eos a proper dslr camera
      - and is the eos a proper dslr camera
      - and is the canon eos a proper dslr camera
  and_is_this_sony_a_proper:
    role: customer
    says: and is this sony a proper dslr camera
    size: 6
    examples:
      - and is this sony a proper dslr camera
      - is this sony a proper dslr camera
      - is the sony um alpha as proper dslr camera
      - and its this sony a proper dslr
      - and is the sony a proper dslr camera
  um_is_the_sony_mirrorless:
    role: customer
    says: um is the sony mirrorless
    size: 6
    examples:
      - um is the sony mirrorless
      - is this sony mirrorless
      - is the sony mirrorless
  is_the_canon_cheap:
    role: customer
    says: is the canon cheap
    size: 6
    examples:
      - is the canon cheap
      - but is the canon cheap
      - um is the canon cheap
      - is this canon cheap
  um_does_it_have_bulb_mode:
    role: customer
    says: um does it have bulb mode
    size: 6
    examples:
      - um does it have bulb mode
      - um does it bulb mode
  um_does_this_sony_have_artistic:
    role: customer
    says: um does this sony have artistic modes
    size: 6
    examples:
      - um does this sony have artistic modes
      - does this sony have artistic
      - does this sony have artistic modes
  does_the_canon_have_artistic_modes:
    role: customer
    says: does the canon have artistic modes
    size: 6
    examples:
      - does the canon have artistic modes
      - canon have artistic modes
      - um does the canon have artistic modes
      - does the does have artistic modes
  and_are_there_scene_modes_on_5:
    role: customer
    says: and are there scene modes on this canon
    size: 6
    examples:
      - and are there scene modes on this canon
      - are there scene modes on this canon
  are_there_art_filters_on_this_3:
    role: customer
    says: are there art filters on this nikon
    size: 6
    examples:
      - are there art filters on this nikon
      - and are there art filters on this nikon
  um_is_the_sony_full_frame:
    role: customer
    says: um is the sony full frame
    size: 6
    examples:
      - um i is the sony full frame
      - um is the sony full frame
      - this sony full frame
      - is the sony full frame
      - as the sony full frame
  um_is_the_sony_alpha_expensive:
    role: customer
    says: um is the sony alpha expensive
    size: 6
    examples:
      - um is the sony alpha expensive
      - is the alpha expensive
      - is the sony alpha expensive
      - um is the alpha expensive
      - um iso the sony alpha expensive
  um_is_the_nikon_coolpix_full:
    role: customer
    says: um is the nikon coolpix full frame
    size: 6
    examples:
      - um is the nikon uh coolpix full frame
      - is the nikon coolpix full frame
      - um is the nikon coolpix full frame
      - is the nikon coolpix full
  is_the_nikon_full_frame:
    role: customer
    says: is the nikon full frame
    size: 6
    examples:
      - um is the nikon full frame
      - us is the nikon full frame
      - is this nikon full frame
      - is the nikon full frame
  does_this_sony_have_a_full:
    role: customer
    says: does this sony have a full frame sensor
    size: 6
    examples:
      - does this sony have a full frame sensor
      - does the sony have a full frame sensor
      - and does this sony have a full frame sensor
      - does this sony have a full sensor
  does_this_nikon_have_full_manual:
    role: customer
    says: does this nikon have full manual control
    size: 6
    examples:
      - um does this nikon have full manual control
      - does this nikon have full manual control
      - this nikon have full manual
  really:
    role: customer
    says: really
    size: 6
    examples:
      - over really
      - full really
      - full the really your high
      - really
      - coolpix really full excellent because they nothing him
  thanks_maybe:
    role: customer
    says: thanks maybe
    size: 6
    examples:
      - thanks maybe
      - for maybe from having
      - take maybe
      - maybe very cats all maybe over years
      - taking maybe photography which say glamour think
  and_what_colors_does_the_alpha:
    role: customer
    says: and what colors does the alpha come in
    size: 6
    examples:
      - and what colors does the sony alpha come in
      - what i colors does the it alpha come in
      - and what colors does the alpha come in
  and_what_colors_does_this_nikon:
    role: customer
    says: and what colors does this nikon come in
    size: 6
    examples:
      - and what colors does this nikon come in
      - what colors does this nikon come in
  does_this_sony_come_in_red:
    role: customer
    says: does this sony come in red
    size: 6
    examples:
      - does this sony come in red
      - does the sony come in red
      - um does the sony come in red
  does_this_canon_come_in_purple:
    role: customer
    says: does this canon come in purple
    size: 6
    examples:
      - does this canon come in purple
      - does the canon come in purple
      - does this canon come so in purple
      - um does the canon come in purple
  does_this_canon_have_retouch_effects:
    role: customer
    says: does this canon have retouch effects
    size: 6
    examples:
      - does this canon have retouch effects
      - um does this canon have retouch effects
  does_the_canon_have_retouch_effects:
    role: customer
    says: does the canon have retouch effects
    size: 6
    examples:
      - does the canon have retouch effects
      - um does the canon have retouch effects
  can_i_get_that_one_in_2:
    role: customer
    says: can i get that one in black
    size: 6
    examples:
      - and an i get that one in black
      - can i get that one in black
      - can in get that one in black
      - get that one in black
      - and can i get that one in black
  can_i_get_this_sony_in:
    role: customer
    says: can i get this sony in red
    size: 6
    examples:
      - and can i get this sony in red
      - can i get this sony in red
  and_can_i_get_the_sony_3:
    role: customer
    says: and can i get the sony in purple
    size: 6
    examples:
      - and can i get the sony in purple
      - many can i get the sony alpha i in purple
      - can i get the sony in purple
  and_can_this_canon_do_bulb:
    role: customer
    says: and can this canon do bulb exposures
    size: 6
    examples:
      - and can this canon do bulb exposures
      - can the canon do bulb exposures
      - can this canon do bulb exposures
      - and can the canon do bulb exposures
  and_can_the_eos_do_bulb:
    role: customer
    says: and can the eos do bulb exposures
    size: 6
    examples:
      - can the eos do bulb exposures
      - can mention eos do bulb exposures
      - and can the eos do bulb exposures
      - and can the canon eos do bulb exposures
  is_there_something_fully_manual_if:
    role: customer
    says: is there something fully manual if you want instead of this camera
    size: 6
    examples:
      - is there something fully manual if you want instead of this camera
      - his there something fully manual if you instead of camera
      - fully manual if you want instead of that camera
      - is there something manual if you and instead of that camera
      - is there something fully manual if want instead that camera
      - is there something fully manual you want instead of this camera
  is_there_something_able_to_do:
    role: customer
    says: is there something able to do long exposures instead of that one
    size: 6
    examples:
      - is there something able to do long exposures instead of it
      - is there something able to do long exposures um instead often this camera
      - is there something able to do long exposures instead of that one
      - is there something able to do long exposures instead of that camera
      - is there something able to do long exposures need of this
  do_you_have_one_that_is_10:
    role: customer
    says: do you have one that is more equipped with glamour retouch effects
    size: 6
    examples:
      - do you it have one that is equipped with glamour retouch effects
      - do you have one that is more equipped with glamour retouch effects
  do_you_have_one_that_is_11:
    role: customer
    says: do you have one that is more mirrorless camera
    size: 6
    examples:
      - do you have one that is more mirrorless camera
      - have one that is more mirrorless camera
  full_me_about_they_nikon:
    role: customer
    says: full me about they nikon
    size: 6
    examples:
      - full me about they nikon
      - full me about the eos
      - full me glamour this nikon
      - full me about the nikon coolpix
  had_about_the_canon_i:
    role: customer
    says: had about the canon i
    size: 6
    examples:
      - about this a canon
      - had canon
      - i an by this canon and
      - had about the canon i
      - had about the canon
  i:
    role: customer
    says: i
    size: 6
    examples:
      - i
  okay_i_thank_i_ll_buy:
    role: customer
    says: okay i thank i'll buy the eos
    size: 6
    examples:
      - okay i thank i'll buy this canon
      - okay i thanks i'll buy this nikon
      - okay i thank i'll buy the sony
      - only i thanks i'll buy the nikon
      - okay i thank i'll buy the eos
      - okay in thanks i'll buy the eos
  let_me_think_around_it:
    role: customer
    says: let me think around it
    size: 6
    examples:
      - i need to and think around it
      - let me think around it
      - i need uh to think around it
      - pet me think around
      - hi need to think around at
      - lots be think around it
  can_i_get_the_eos_in_2:
    role: customer
    says: can i get the eos in red
    size: 6
    examples:
      - can i get the eos in red
      - can i great the eos in red
      - can i get the eos in red it
      - and can i get the eos in red
  um_does_the_eos_have_retouch:
    role: customer
    says: um does the eos have retouch projects
    size: 6
    examples:
      - um does the eos have retouch projects
      - does them eos have retouch projects
      - uh does this canon have retouch the projects
      - um does than camera have retouch projects
      - projects
      - white any give glamour retouch projects
  just_thanks:
    role: customer
    says: just thanks
    size: 5
    examples:
      - just thanks
      - and just thank everything
  okay_thanks_for_information:
    role: customer
    says: okay thanks for information
    size: 5
    examples:
      - okay thanks for information
      - okay thank for information
  okay_thanks_the_information:
    role: customer
    says: okay thanks the information
    size: 5
    examples:
      - okay thanks the information
      - okay thanks the mention
      - only thanks the information
  can_you_all_me_about_the:
    role: customer
    says: can you all me about the nikon
    size: 5
    examples:
      - all me about the alpha
      - all me about this sony
      - can all me about the canon eos
      - can you all me but this canon
      - can you all me about the nikon
  is_there_something_quite_cheap_instead:
    role: customer
    says: is there something quite cheap instead of that one
    size: 5
    examples:
      - is there something quite cheap instead of that one
      - is there something quite cheap instead of it
      - is there something quite cheap instead of that camera
      - as there something white cheap instead of it
  is_there_something_equipped_with_bulb:
    role: customer
    says: is there something equipped with bulb mode instead of that camera
    size: 5
    examples:
      - is there something equipped with bulb mode instead of that camera
      - is you there something equipped with bulb mode instead of that camera
      - is there something equipped with bulb mode instead of it
      - as there something equipped with bulb mode instead of it
  is_there_something_equipped_with_glamour:
    role: customer
    says: is there something equipped with glamour retouch effects instead of it
    size: 5
    examples:
      - is there something equipped with glamour retouch effects instead of it
      - is there something equipped with glamour retouch effects instead of this
      - is something equipped with glamour retouch effects instead of it
  is_there_something_very_light_instead:
    role: customer
    says: is there something very light instead of it
    size: 5
    examples:
      - is there something very light instead of this
      - is there something very light instead of that one
      - is there something very light instead of it
  is_there_something_on_the_expensive:
    role: customer
    says: is there something on the expensive side instead of this one
    size: 5
    examples:
      - is there something on the expensive side instead of this
      - his there on the expensive side instead of this fine
      - is there something on the expensive side instead of that camera
      - is there something on the expensive side instead of this one
      - is there something on the expensive instead of it
  how_as_the_iso_it:
    role: customer
    says: how as the iso it
    size: 5
    examples:
      - um how as the iso on the eos
      - how as this
      - how as the iso on the nikon
      - how as the iso it
      - how as the on this camera
  uh_much:
    role: customer
    says: uh much
    size: 5
    examples:
      - uh much
  is_this_canon_a_dslr:
    role: customer
    says: is this canon a dslr
    size: 5
    examples:
      - um is this canon a dslr
      - is this canon a dslr
      - canon a dslr
      - um is the canon a dslr
  um_is_the_nikon_coolpix_expensive:
    role: customer
    says: um is the nikon coolpix expensive
    size: 5
    examples:
      - um is the nikon coolpix expensive
      - is the nikon coolpix expensive
      - um is the coolpix expensive
  and_does_this_sony_have_high:
    role: customer
    says: and does this sony have high iso
    size: 5
    examples:
      - and does this sony have high iso
      - does this sony have high
      - does this sony have high iso
  um_does_the_sony_have_bulb:
    role: customer
    says: um does the sony have bulb mode
    size: 5
    examples:
      - does the sony have bulb modes
      - dog the sony have bulb mode
      - um does the sony have bulb mode
      - um does this sony have bulb mode
  does_this_nikon_come_in_different:
    role: customer
    says: does this nikon come in different colors
    size: 5
    examples:
      - does this nikon come in different colors
      - does the nikon come in different colors
      - um does this nikon come in different colors
  does_this_sony_come_in_silver:
    role: customer
    says: does this sony come in silver
    size: 5
    examples:
      - um does this sony come in silver
      - does the sony come in silver
      - does this sony come in silver
  um_does_the_coolpix_come_in_2:
    role: customer
    says: um does the coolpix come in purple
    size: 5
    examples:
      - does the coolpix come in purple
      - us does the coolpix come in purple
      - um does the coolpix come in purple
  does_that_one_come_in_white:
    role: customer
    says: does that one come in white
    size: 5
    examples:
      - um does that one come in white
      - does that one come in white
  and_can_i_get_this_nikon_2:
    role: customer
    says: and can i get this nikon in black
    size: 5
    examples:
      - and i get this nikon in black
      - and can i get this nikon in black
      - can i get this nikon in black
  can_this_sony_do_bulb_exposures:
    role: customer
    says: can this sony do bulb exposures
    size: 5
    examples:
      - can this sony do bulb exposures
      - can the sony do bulb exposures
      - and can this sony do bulb exposures
      - this i sony do bulb exposures
  what_do_you_have:
    role: customer
    says: what do you have
    size: 5
    examples:
      - what do have
      - what do you had
      - what do you have
  what_s_the_sony_camera_like:
    role: customer
    says: what's the sony camera like
    size: 5
    examples:
      - and is the sony camera pricey
      - what's they sony camera like
      - what's the sony camera like
      - is the sony camera cameras
      - many can the sony camera beauty retouching
  about_the_canon:
    role: customer
    says: about the canon
    size: 5
    examples:
      - about the canon eos
      - about the canon
      - me about the canon
      - me about the canon eos
  can_could_tell_me_about_the:
    role: customer
    says: can could tell me about the sony
    size: 5
    examples:
      - can could tell me about the coolpix
      - can could tell me about the alpha
      - can could tell me about the sony
      - can could tell be out the sony
      - can could tell me about this nikon
  tell_about_the_nikon:
    role: customer
    says: tell about the nikon
    size: 5
    examples:
      - tell about the sony
      - tell about this nikon
      - can you tell about the nikon
      - tell about the nikon
      - can you tell about the long also
  can_you_tell_he_about_the:
    role: customer
    says: can you tell he about the sony
    size: 5
    examples:
      - can your tell he about the sony alpha
      - can you tell he about this canon
      - can tell he about nikon uh
      - can you tell he about the sony
      - tell he about the eos
  i_need_to_thank_about_it:
    role: customer
    says: i need to thank about it
    size: 5
    examples:
      - i need to thank about if
      - i need to thanks about it
      - i need uh to thanks about it
      - is new to thank about it
      - i need to thank about it
  wait-at-counter:
    role: agent
    says: ''
    motion: wait
    location: counter
  good_afternoon_how_can_i_help-at-middle:
    role: agent
    says: good afternoon how can i help today
    location: middle
    size: 277
    examples:
      - good afternoon how can i help today
      - welcome how can i the help
      - good action how can i he today
      - good how can i hello today
      - shoot afternoon how can i her today
      - could afternoon how can i a help today
      - afternoon how can i help uh today uh
      - go afternoon how can i help
      - i help today
      - afternoon how can help today
      - good afternoon how can hi help today
      - afternoon how can i help i today
      - good afternoon oh how can i help today
      - good afternoon how can is help today
      - good afternoon uh how can i help today
      - good afternoon how can i and help today
      - good afternoon how can i if help today
      - good afternoon how can i help the today
      - good afternoon how can i the help today
      - could afternoon how can i help
  sure_i_have_just_the_thing-at-middle:
    role: agent
    says: sure i have just the thing
    location: middle
    size: 235
    examples:
      - sure i have just the thing
      - just sure white silver
      - sure in just he thing
      - i have just taking
      - sure i have most the anything
      - sure is have but the thing
      - exposure i have just they thing
      - sure hi have just thing
      - sure i had most the thing
      - sure i heavy just the a thing
      - sure i just thing
      - i have just then thing
      - sure i have but them thing
      - sure in have just the
      - sure have um just the thing
      - sure a i have just the
      - sure i had just he thing
      - sure if have just they thing
      - sure i have the thing
      - sure is have just the thing
  yes_it_is_equipped_with_many_4-at-nikon:
    role: agent
    says: yes it is equipped with many autofocus points which makes it suitable for sports
    location: nikon
    size: 24
    examples:
      - yes it is equipped with many autofocus points which makes it suitable for sports
      - would suitable yes
      - time by many suitable
      - which preset suitable yes particular by
      - yes is equipped with many autofocus i points which makes it suitable from sports
      - many autofocus points which makes it suitable for sports
      - i should mention it is equipped with many autofocus points which makes it suitable for sports
      - yeah this one is equipped with many autofocus points which makes it suitable for sports
      - this camera is equipped with many autofocus points which makes it suitable for sports
      - it is equipped with many autofocus points which makes it suitable for sports
  not_really_no-at-canon:
    role: agent
    says: not really no
    location: canon
    size: 968
    examples:
      - not really no
      - really um no
      - not oh really no
      - not really oh no
      - not really uh no
      - not um really no
      - not really and no
      - not and really no
      - not really it no
      - not it really no
      - not really no oh
      - not really no so
      - not really no uh
      - not really no um
      - not really no a
      - not really no you
      - not really no it
      - not really um no
  no_problem_come_back_any_time-at-canon:
    role: agent
    says: no problem come back any time
    location: canon
    size: 298
    examples:
      - no problem come back any time
      - coming okay like time from hi problem
      - now problem some back an time
      - no problem coming an one great an counter first outdoors canon
      - not problem camera back many time
      - no problem black any come
      - no come back and time
      - no you problem come beauty any time
      - now problem come thank any time
      - problem come fancy any time
      - no problem back any you time
      - no problem any time
      - no problem choice back an time
      - no problem come and time
      - no problem come back so an fine
      - no problem come black any time
      - no problem thank any time
      - no problem some back any time it
      - no problem camera back any time
      - no problem it back any time
  okay_i_see-at-counter:
    role: agent
    says: okay i see
    location: counter
    size: 260
    examples:
      - okay i see
      - retouch thing suitable see before models at they appreciate these there my to way tell
      - eos autofocus around see show new exposures manual love landscape
      - everyday see filters yes us art here nighttime like this great yes this get nikon
      - thanks autofocus favorite should people manual those would see yes manual
      - here never see user come red uh those those let perfect mention than
      - perfect questions photos see which help nothing often
      - canon over see long time but as night purple
      - see but shoot more right who well she
      - most he mode when instead everyday see
      - user often perfect problem thank mirrorless the mostly see make
      - hi unfortunately makes see will about for my
      - real see questions side let many with
      - fine want heavy do if autofocus at see
      - tell see here only than what way
      - expensive hmm see make need like red
      - having for us see stopping red welcome not uh
      - if see mode love good family
      - i mention introduce great bye camera lot see
      - equipped camera our appreciate ring see
  over_here_we_have_the_nikon-at-counter:
    role: agent
    says: over here we have the nikon, the sony and the canon
    location: counter
    size: 295
    examples:
      - over here we have the nikon, the sony and the canon
      - let me around the canon
      - we have three cameras them canon the sony and they canon
      - over here heavy the cats the and the canon
      - her are well have the nikon, the and
      - even here we have you the appreciate the sony and the control
      - over these we give the nikon, the sony the can
      - never her we have the nikon, them any and the canon
      - over here oh we have the side the sony around canon
      - over here me have the nikon, they many the canon
      - over here we have the the are the long around the canon
      - over here he are the nikon, a the sony and the mention
      - never here we have they nikon, the sony the canon
      - her there we have the nikon, he sony and the oh canon
      - over here me heavy the nikon, the sony an the canon
      - over we are the nikon, the sony so the canon
      - over here the have the camera the sony and they canon
      - over here he have the nikon, the sony the action
      - over here well have the real the sony and the canon
      - over here the we have the nikon, oh the sony many the canon
  the_canon_is_one_of_our-at-sony:
    role: agent
    says: the canon is one of our most popular models
    location: sony
    size: 127
    examples:
      - the canon is one of our most popular models
      - then is one of our eos popular does
      - his on of course most popular models
      - the sony is fine of our i most popular models
      - the canon is one our just could models
      - the canon is on of or just popular models
      - the nikon is one of our eos could models
      - then canon is one or our most popular uh does
      - the sony oh is one of our most popular makes
      - them canon is and fine of our most popular models
      - the canon one of our most popular um
      - the canon is one of our could models
      - the canon is one if or most popular models
      - the canon is one of our a most it popular models
      - they canon its one of our most popular models
      - the canon is fine of our most popular models
      - the canon iso one of our most popular models
      - the canon is one of course most popular models
      - the sony is one of our eos popular models
      - he canon is one of our most popular makes
  yes_it_is_equipped_with_many_2-at-sony:
    role: agent
    says: yes it is equipped with many autofocus points which makes it suitable for everyday pictures
    location: sony
    size: 31
    examples:
      - yes it is equipped with many autofocus points which makes it suitable for everyday pictures
      - at is with many autofocus points high take it suitable for pictures
      - if is equipped with many and autofocus points which makes it suitable for everyday exposures
      - yeah oh this one is equipped many autofocus points which makes it suitable for everyday pictures
      - yeah this come is equipped many autofocus point which makes it suitable for everyday pictures
      - yeah this one is so equipped with many autofocus points which makes it suitable for everyday pictures
      - one nice thing is than it is equipped with many autofocus points which makes it suitable for everyday pictures
      - yes it is equipped with many points which makes it suitable for everyday pictures
      - yeah this is equipped with many autofocus points which makes it suitable for everyday pictures
      - many autofocus points which makes it suitable for everyday pictures
      - i should mention it is equipped with many autofocus points which makes it suitable for everyday pictures
      - yeah this one is equipped with many autofocus points which makes it suitable for everyday pictures
      - this camera is equipped with many autofocus points which makes it suitable for everyday pictures
      - it is equipped with many autofocus points which makes it suitable for everyday pictures
      - camera is equipped with many autofocus points which makes it suitable for everyday pictures
  yeah_this_one_is_available_in-at-nikon:
    role: agent
    says: yeah this one is available in black
    location: nikon
    size: 70
    examples:
      - yeah this one is available in black
      - yeah this one available in lots on cameras
      - eh this one is available
      - yeah his one available in black
      - yeah this one available in red
      - yeah this one is available in look
      - yeah this one is so available in black
      - yeah this one is a available in black
      - yeah their one is available in black
      - this one available in black
      - yeah his one is available in black
      - yeah this one available in white
      - yeah one is available in black
      - yeah this one is available
      - yeah this one is available in
      - eh this one is available in
  great_i_ll_ring_you_up-at-nikon:
    role: agent
    says: great i'll ring you up at the counter
    location: nikon
    size: 207
    examples:
      - great i'll ring you up at the counter
      - ring there um come to popular when
      - experienced around like nighttime love have great up time
      - white eh need fully up glamour up
      - my ring fully
      - help come um ring so your nice be
      - even up time there
      - ring ring i had shot
      - great also ring you but at he counter
      - great thing could up at the come
      - great never ring you uh the counter
      - great i'll fine you but at the counter
      - great i'll browsing you up a the counter
      - great i'll thing you up the counter
      - great i'll ring um you at he counter
      - great i'll you uh at the counter
      - preset i'll ring you at counter
      - great i'll ring you uh they counter
      - get i'll ring would up at the counter
      - great i'll ring could at the counter
  thanks_for_stopping_by-at-nikon:
    role: agent
    says: thanks for stopping by
    location: nikon
    size: 338
    examples:
      - thanks for stopping by
      - thanks before stopping by
      - thanks more stopping by
      - thanks so for you stopping by
      - thanks or stopping by
      - thanks for the stopping by
      - thanks you for stopping by um
      - thanks a for stopping by
      - thanks so for stopping by
  sure_take_your_time_let_me-at-counter:
    role: agent
    says: sure take your time let me know if you have questions
    location: counter
    size: 44
    examples:
      - sure take your time let me know if you have questions
      - today let make know if you red help
      - take your time lots make know if you action
      - are take your time let be if about have questions
      - sure take your you time let me now if you heavy questions
      - sure take you come let uh know if you have questions
      - sure take your time let a he i you have questions
      - sure take your time let me if you have action
      - sure it take for come let me know if you have questions
      - sure take your time let uh me know if you have questions
      - sure take your time let me know if you questions
      - time let me know if you have questions
      - take your time let me know if you have questions
  yeah_this_one_is_able_to-at-sony:
    role: agent
    says: yeah this one is able to do long exposures
    location: sony
    size: 49
    examples:
      - yeah this one is able to do long exposures
      - this games is able in purple
      - the mention is the one that is to do long expert
      - yeah this one is bye into long so exposures
      - yeah one is able in back
      - year this long its able to do long expert
      - this camera is are to do long exposures
      - no unfortunately his one is lot able to do long exposures i
      - yeah this one is able in silver
      - real this one is to do long expert
      - yeah oh this one as able to do long exposures
      - yeah this one is able uh to do long
      - yeah it this one is able to do long expert
      - yeah this one is able it to do long
      - yeah this long is able to do long exposures
      - yeah this one able to do long exposures
      - no unfortunately his one is able to do long exposures
      - yeah this one is are to do long exposures
      - yes it is are to do long exposures
      - this one is able to do long exposures
  no_unfortunately_this_one_is_not_20-at-canon:
    role: agent
    says: no unfortunately this one is not very light
    location: canon
    size: 25
    examples:
      - no unfortunately this one is not very light
      - no unfortunately their come its not very um light
      - no unfortunately this come is not very light um
      - do unfortunately his one is not very light
      - no unfortunately the this one is not very light
  let_me_introduce_the-at-canon:
    role: agent
    says: let me introduce the
    location: canon
    size: 29
    examples:
      - let me introduce the
      - because many introduce do user expensive makes later hmm
      - questions introduce expensive sure red us mention pink
      - how modes than problem expensive introduce um
      - thanks him subject introduce expensive
      - let introduce you the can
      - let so me introduce the sorry
      - let me introduce uh the sony
      - let me introduce he sony
      - let me introduce then sony
      - let me introduce you the canon
      - let me introduce many
      - let me introduce then canon
      - let me introduce the hiking
      - let me introduce the sorry
      - let me introduce the mention
      - let me introduce the any
      - let me introduce the long
      - let me introduce the can
      - let me introduce
  the_nikon_is_one_of_our-at-nikon:
    role: agent
    says: the nikon is one of our most popular models
    location: nikon
    size: 144
    examples:
      - the nikon is one of our most popular models
      - years if most she soccer a camera what user mostly
      - then into most
      - most a these it
      - the long is one of and or most popular makes
      - the action is one of most models
      - the nikon his one of your most popular modes
      - the canon and is one of our lot popular models
      - the canon is on of our most popular does
      - the nikon is so on of our most popular modes
      - the nikon is long of our most popular makes
      - the long is one you of our most popular models
      - the canon as of our most popular models
      - the nikon his one of our mostly popular um models
      - the nikon is come of our lot popular models
      - the nikon is one of our popular i models
      - the nikon is one of out most popular models
      - the nikon is one of our models
      - the any is one of our most popular models
      - the nikon is one on our most popular models
  sure_take_your_time-at-nikon:
    role: agent
    says: sure take your time
    location: nikon
    size: 264
    examples:
      - sure take your time
      - many who take point time full camera me manually
      - much silver time sure cats
      - here time her
      - take our time pet me know i have mention
      - are your time
      - sure have your time
      - here your time
      - time
      - are take our time
      - sure take you time
      - sure take oh your time
      - sure take the your time
      - sure take time
      - sure take your time let know are questions
      - course take your time
      - exposure take your time
      - take your time um
      - sure uh take your time
      - sure and take your time
  let_me_introduce_the_sony-at-sony:
    role: agent
    says: let me introduce the sony
    location: sony
    size: 115
    examples:
      - let me introduce the sony
      - let make introduce the canon
      - let introduce the nikon
      - let be introduce the sony
      - let me so introduce the sony
      - introduce the sony
      - let introduce the sony
      - let me introduce the sony uh
      - let make introduce the sony
      - me introduce the sony
  the_canon_is_one_of_our-at-canon:
    role: agent
    says: the canon is one of our most popular models
    location: canon
    size: 127
  this_is_the_nikon_it_is-at-nikon:
    role: agent
    says: this is the nikon it is a great camera
    location: nikon
    size: 161
    examples:
      - this is the nikon it is a great camera
      - this his canon at is a and pretty camera
      - cameras them um come able having nikon full
      - is action it is a preset camera
      - this is the canon i as a get camera
      - there nikon this
      - this is the nikon at is as pretty
      - this is the many it is a camera
      - this is it is a pretty camera
      - this is the action it is uh a great camera
      - this is the you i is um a great camera
      - this is the canon iso a great camera
      - this is he any it is a great camera
      - this is the sorry it the is a great camera
      - this as them nikon is a great camera um
      - this its nikon it is as great camera
      - this is the
      - this its the um nikon a it is a great camera
      - this is the nikon it its a preset
      - this is and the nikon if is a great camera
  no_it_is_not_great_at-at-nikon:
    role: agent
    says: no it is not great at high iso
    location: nikon
    size: 95
    examples:
      - no it is not great at high iso
      - no it its not quite heavy
      - no it its not great at iso
      - no counter this fine is um not great at high iso
      - no it its not a dslr
      - no counter this one its not great at high iso
      - do it his not great at high iso
      - no unfortunately these one is not great at high iso um
      - no it is not great high iso
      - no before one is not great at high iso
      - no it is not great at high uh iso
      - no it is it not great at high iso
      - no it is not great at iso
      - no it is not great at high so
      - not it is not great at high iso um
      - no and it is not great at high iso
      - no i is not great at high iso
      - no it is not great at
      - it not great at high iso
      - no it not great at iso
  no_unfortunately_this_one_is_not_2-at-nikon:
    role: agent
    says: no unfortunately this one is not a full frame camera
    location: nikon
    size: 84
    examples:
      - no unfortunately this one is not a full frame camera
      - i should mention it is a bulb frame camera
      - yeah this one i is a full frame games
      - no unfortunately their one is now as full frame camera
      - no it lot a full frame camera
      - no their one is not full frame camera it
      - year this one iso a bulb frame camera
      - do unfortunately this one is not a full camera um
      - no it its not a bulb frame camera
      - no so unfortunately this one is not a full frame games
      - no unfortunately their come is not a full frame camera
      - no unfortunately this one is not a full from camera
      - no unfortunately this one is lot a full frame camera
      - no before this one is not a full frame camera
      - no unfortunately this one is not um a full frame camera
      - no unfortunately their one is not a full frame cameras
      - no unfortunately this one is not a bulb frame camera
      - no this one is not a full frame camera
      - no unfortunately this one is not a full
      - no unfortunately this one is not a full frame
  welcome_how_can_i_help-at-middle:
    role: agent
    says: welcome how can i help
    location: middle
    size: 321
    examples:
      - welcome how can i help
      - welcome now if help
      - good afternoon how can in help modes
      - welcome how a can i he
      - welcome now can i help
      - welcome how can hi her
      - good afternoon how can you i help mode
      - welcome can i help
      - welcome i how can i help uh
      - welcome how can help oh
      - welcome how can i it her
      - welcome how can in
      - welcome and how can i help
      - welcome oh how can i help
      - welcome how
      - welcome how can i a help
      - welcome how can i hello
      - welcome how can i cheap
      - welcome how can i he
      - welcome how can you i help
  great_let_s_have_a_look-at-middle:
    role: agent
    says: great let's have a look
    location: middle
    size: 186
    examples:
      - great let's have a look
      - have high look with pictures studying available
      - great landscape have at look
      - great taking have looking
      - great now had a look
      - preset let's are a looking
      - get let's have a good
      - great eh have a look
      - let's a look
      - us have a look
      - great let's had a look
      - great let's have all looking
      - let's have at look
      - great let's have an look
      - a look
      - great have a look
      - great let's have you a look
      - great let's have look
      - get let's have a look
      - great let's are a look
  yeah_this_one_is_available_in_4-at-nikon:
    role: agent
    says: yeah this one is available in lots of colors
    location: nikon
    size: 20
    examples:
      - yeah this one is available in lots of colors
      - years this one is available in lots of course
      - years this one is available in lots of colors
      - yeah this is available in lots of colors
      - yeah this one is available in uh lots colors
  yes_it_is_able_to_do_4-at-sony:
    role: agent
    says: yes it is able to do long exposures which makes it good for the outdoors
    location: sony
    size: 32
    examples:
      - yes it is able to do long exposures which makes it good for the outdoors
      - get their no real fancy outdoor up exposures
      - retouch can exposures because instead or coming outdoors
      - yeah his one his be to do coming exposures high makes it good for they outdoors
      - yes it is able long expensive which makes it good the outdoors
      - if is able to does long exposures so which makes it good for them outdoors
      - it is able two do long exposures white it good for the outdoors
      - yes it is able to do long exposures weigh makes it good for they outdoors
      - it is able two do oh long exposures which makes it good for the outdoors
      - real come is able to do long exposures which makes it good for the colors
      - yeah i this one is able to do long exposures which makes good for the outdoors
      - it is able to do long exposures which makes it good before the outdoors
      - yes it is able to do long exposure which i good for the outdoors
      - one nice thing is that it is able to do long exposures which makes it good for the outdoors
      - i should mention it is able to do long exposures which makes it good for the outdoors
      - yeah this one is able to do long exposures which makes it good for the outdoors
      - this camera is able to do long exposures which makes it good for the outdoors
      - it is able to do long exposures which makes it good for the outdoors
  no_unfortunately_this_one_is_not_8-at-nikon:
    role: agent
    says: no unfortunately this one is not quite heavy
    location: nikon
    size: 46
    examples:
      - no unfortunately this one is not quite heavy
      - no unfortunately this fine is not quite heavy
      - no unfortunately his one is not quite heavy
      - no this one is not quite heavy
      - unfortunately this one is not quite
      - one is not quite heavy
      - unfortunately this one is not quite heavy
  no_it_is_not_a_mirrorless-at-nikon:
    role: agent
    says: no it is not a mirrorless camera
    location: nikon
    size: 47
    examples:
      - no it is not a mirrorless camera
      - no uh it is not a dslr
      - it i is a mirrorless camera
      - no it is now a mirrorless camera
      - no it i is not a mirrorless camera
      - no uh its is not a mirrorless camera
      - no it not a mirrorless camera
      - it is not a mirrorless
  not_really_no-at-nikon:
    role: agent
    says: not really no
    location: nikon
    size: 968
  yes_it_is_very_light_which-at-nikon:
    role: agent
    says: yes it is very light which makes it good for the outdoors
    location: nikon
    size: 34
    examples:
      - yes it is very light which makes it good for the outdoors
      - this camera is very light which makes it
      - it is very light which makes it good for then outdoors
      - yes it is very light which makes
      - yes it is very light which makes it good for the it outdoors
      - light which makes it good for the outdoors
      - i should mention it is very light which makes it good for the outdoors
      - yeah this one is very light which makes it good for the outdoors
      - this camera is very light which makes it good for the outdoors
      - yes it is very light which makes it good
      - it is very light which makes it
      - it is very light which makes it good for the outdoors
  yes_it_is_equipped_with_many-at-nikon:
    role: agent
    says: yes it is equipped with many autofocus points
    location: nikon
    size: 127
    examples:
      - yes it is equipped with many autofocus points
      - yeah their one is purple with autofocus points
      - it is experienced which many autofocus its
      - yes its its experienced with many outdoors points
      - yeah it this long is equipped with many outdoors points high makes it um great for exposures
      - no if is uh not equipped with many points
      - the sony is the one thank is equipped with many points
      - then your want the in it is purple with many autofocus points
      - go unfortunately one not equipped with many autofocus lots
      - no it not equipped so with many autofocus oh points
      - if is equipped with many autofocus lots which the it for pictures
      - this camera is so equipped with many and autofocus points
      - yes i his equipped with many points
      - is equipped you with so many autofocus points
      - no it is so purple with many autofocus points
      - the sony is the long that its equipped with many autofocus points
      - yes um it is equipped with many autofocus the lots
      - yes it as equipped with many autofocus a points
      - yeah his on is equipped with many autofocus oh points
      - i could mention i is equipped with many autofocus points
  excellent_choice_let_s_go_to-at-nikon:
    role: agent
    says: excellent choice let's go to the counter
    location: nikon
    size: 220
    examples:
      - excellent choice let's go to the counter
      - people go uh could make easy
      - his go weigh day um models
      - give than excellent modes come
      - are excellent very the which
      - excellent go camera one only
      - if camera great for excellent choice weigh school full
      - expert nice people go to the after
      - excellent nice glamour go then counter
      - excellent come here go two the counter
      - experienced choice appreciate no to the counter
      - okay his go
      - excellent nice let's go do they counter
      - excellent let's go it to he counter
      - excellent those let's go into the counter
      - excellent choice let's good to the control
      - excellent choice let's do to the come
      - excellent the choice let's no to the counter
      - between choice as go to the counter
      - excellent choice let's two the counter
  great_thanks_for_your_time_have-at-nikon:
    role: agent
    says: great thanks for your time have a great afternoon
    location: nikon
    size: 367
    examples:
      - great thanks for your time have a great afternoon
      - real thanks for time have preset
      - great thanks from your give afternoon
      - great thanks or your come have a pretty afternoon
      - pretty thanks for your time oh have the a real afternoon
      - great thanks your have an afternoon
      - pretty thanks more your time heavy a great afternoon
      - thanks for it your give heavy a great afternoon
      - pretty thanks for your give had a great afternoon
      - great thanks for time have you a great after
      - great take for your time have get afternoon
      - great for your time heavy as great afternoon
      - great thanks or your time have a um great version
      - great thanks for your a preset afternoon oh
      - great thanks for our time had an great afternoon
      - great thanks from your fine have a great often
      - real thanks the for your time have at great afternoon
      - get thanks for your are a great afternoon
      - pretty take for your time have a great after
      - great it thanks more your time have a great action
  sure_i_have_just_the_thing-at-counter:
    role: agent
    says: sure i have just the thing
    location: counter
    size: 235
  is_there_anything_else_you_d-at-sony:
    role: agent
    says: is there anything else you'd like to know
    location: sony
    size: 226
    examples:
      - is there anything else you'd like to know
      - is other anything else like to now
      - iso there something else you'd love to know
      - is there anything eos you'd give to a know
      - his there anything excuse you'd like know
      - iso there thing else you'd like two know
      - is there um anything else like know
      - is anything else think like to know
      - is there else stopping like to know
      - is there anything excuse instead like to know
      - is these eos you'd like to know
      - is uh anything else you'd make to know
      - is there anything easy you'd like know
      - is anything you'd like know
      - is there something else you'd like into know
      - there excuse you'd like to know
      - is here anything else you'd like to how
      - is and there anything you'd like to know
      - is here thing else you'd like to know
      - there something else you'd fine to know
  no_it_is_not_full_of-at-nikon:
    role: agent
    says: no it is not full of artistic modes
    location: nikon
    size: 78
    examples:
      - no it is not full of artistic modes
      - no unfortunately this come iso not full if artistic modes
      - no at is it not of artistic modes
      - no unfortunately it this i on is no full of artistic modes
      - no if is of artistic modes
      - i is full if artistic modes
      - no i unfortunately this one is no full of artistic modes
      - no it is know full of artistic modes
      - do it is the not full of artistic modes
      - no if is not full of artistic
      - no it is uh not full of artistic modes
      - no it is no full of artistic modes
      - no it is not full if artistic modes
      - no and it is not full of artistic modes
      - do it is not full of artistic modes
      - not it is not full of artistic modes
      - this one is not full of artistic modes
      - no it is not full of artistic modes the
      - is not full of artistic modes
  no_it_is_not_on_the-at-nikon:
    role: agent
    says: no it is not on the expensive side
    location: nikon
    size: 49
    examples:
      - no it is not on the expensive side
      - no before this one the is on the expert side
      - not this side a
      - his camera is on them expensive side
      - no it is not them expensive it side
      - no a it is not on them expensive like
      - no it as not in the expensive side
      - yes it iso on the expert side
      - go it is not so on the expensive side
      - no it not on the i expensive side
      - no it not on the expert side
      - it iso on the expensive side
      - no appreciate come is not on the expensive side
      - no it is not on the oh expensive side
      - no it iso not on the expensive side
      - no it is not on the expensive
      - one is not on the expensive side
      - it is not on the expensive side
      - is not on the expensive side
  no_problem_come_back_any_time-at-nikon:
    role: agent
    says: no problem come back any time
    location: nikon
    size: 298
  no_problem_i_ll_be_at-at-middle:
    role: agent
    says: no problem i'll be at the counter
    location: middle
    size: 69
    examples:
      - no problem i'll be at the counter
      - no and able can
      - she love um counter afternoon colors school never bye have now
      - counter afternoon hmm problem need long be into
      - no problem there able at counter
      - now problem i'll by at then counter
      - no problem many be at the come
      - no problem i'll able at the after
      - no problem i'll bye an the counter
      - no able i'll be at counter
      - no i'll by at the counter
      - no problem fancy be at the counter
      - no problem be at the counter
      - no problem i'll be as the counter
      - be at the counter
      - no problem i'll be the counter
      - no problem i'll be at he counter
      - no problem i'll by at the counter
      - no problem i'll be at the control
      - no problem i'll be at the course
  we_have_three_cameras_the_nikon-at-counter:
    role: agent
    says: we have three cameras the nikon, the sony and the canon
    location: counter
    size: 278
    examples:
      - we have three cameras the nikon, the sony and the canon
      - have three cheap the nikon, the many and control
      - we have three he mirrorless the sony and he can
      - we have them cameras the nikon, sony any canon
      - we have it cameras the nikon, then sorry and the canon
      - me three games the coming the sony and the canon
      - we are three cameras the the sony and then can
      - we heavy three cameras the nikon, the sorry many the canon
      - we three cameras then nikon, the sony um the canon
      - me have three cameras so the nikon, the sorry and the canon
      - we have three cameras the night the any and the canon
      - we have three cameras the snapshots the sony and action
      - we have three cameras the nice them long and the canon
      - we are three cameras the nikon, any and the canon
      - we had three cameras the nikon, sony and the can
      - we have three cats the nikon, sony and the canon
      - we have three cameras the nikon, then sony an the can
      - give three cameras he nikon, the sony and the canon
      - we heavy three cameras the nikon, the sony around the canon
      - well have three cameras the sony then sony and the canon
  this_is_the_canon_it_is-at-canon:
    role: agent
    says: this is the canon it is a great camera
    location: canon
    size: 122
    examples:
      - this is the canon it is a great camera
      - this is then canon it is a great come
      - this uh as the canon it is a i great camera
      - this the canon it is a camera
      - this is the canon it is so a great uh camera
      - is the canon at is a great camera
      - this is the canon uh it is a great camera
      - thing is the canon it is a i great camera
      - this is the canon it is a great games
      - his the canon it is a great camera
      - this is the canon is a great cameras
      - this the canon it is a great camera
      - his is the canon it is a great camera
      - this is then canon it is a great camera
      - this is the canon it is a
      - canon it is a great camera
      - the canon it is a great camera
      - is the canon it is a great camera
      - this is the canon at is a great camera
  yes_it_is_able_to_do-at-canon:
    role: agent
    says: yes it is able to do long exposures
    location: canon
    size: 104
    examples:
      - yes it is able to do long exposures
      - scenes many able time come that a time of
      - exposure new make their glamour modes lot
      - iso your its exposure make
      - them exposures friends
      - exposures into he glamour
      - buy could able time great you so
      - its exposure exposures glamour use not nighttime
      - it his able um into do dog exposures
      - yes it is able do look
      - the you want the canon it is able to do dog exposures
      - yes i it his able to do long exposures it which makes it good for the outdoors
      - it his able to you do long exposures
      - does it is able to do long exposures which so makes it night photos
      - it is able to do long exposures which can expert like you full preset
      - is able do do long exposures
      - yeah this one is able to do exposures
      - i should it able to do dog exposures
      - does it is able to do dog
      - it his able to do long uh exposures
  yes_it_is_great_at_high-at-canon:
    role: agent
    says: yes it is great at high iso
    location: canon
    size: 63
    examples:
      - yes it is great at high iso
      - iso different suitable this love our welcome over
      - eh day just up iso coming
      - on uh really even artistic his not maybe looking around models suitable effects iso iso one
      - what iso give anything because and more light around go like high cheap photography its
      - frame appreciate love stopping preset iso iso
      - hi shots iso come
      - no unfortunately this one his no great an high iso i
      - yeah this one its great at high also
      - yes it is great an high iso which makes it good for the colors
      - yes its is great at light also
      - no it as not great an high iso
      - not it is lot great at high iso
      - one nice is that it is great an high iso
      - it is great at high a iso
      - it is great at high also
      - at high iso
      - yes is great at high iso
      - yes it it is great at high iso
      - no it is great at high iso
  okay_let_me_show_you-at-middle:
    role: agent
    says: okay let me show you
    location: middle
    size: 215
    examples:
      - okay let me show you
      - excellent modes between there able also is show
      - show mostly anything taking else the does outdoors
      - look nice real great show later me more
      - else show canon pricey beginner
      - hi show by makes most show photography
      - long show this
      - go that okay if show
      - great show really
      - okay you pet be show you
      - else show i he
      - okay let come show would
      - day let he show you
      - okay make show you
      - okay you let be show your
      - only pet me show you
      - today lots me show you
      - today let me show could
      - okay and let me show would
      - okay let show you
  no_unfortunately_this_one_is_not_16-at-sony:
    role: agent
    says: no unfortunately this one is not available in red
    location: sony
    size: 35
    examples:
      - no unfortunately this one is not available in red
      - no i unfortunately this one is not available in um shots of colors
      - no appreciate this you one is not available in red
      - no unfortunately their is not available in red
      - no i unfortunately this is not available in red
      - this one is not available in red
  no_unfortunately_this_one_is_not_4-at-sony:
    role: agent
    says: no unfortunately this one is not equipped with glamour retouch effects
    location: sony
    size: 72
    examples:
      - no unfortunately this one is not equipped with glamour retouch effects
      - this camera is um experienced with glamour retouch effects
      - no unfortunately this on his not equipped which glamour retouch effects
      - no unfortunately this one is no equipped with glamour oh retouch effects
      - no it is no experienced with glamour retouch effects
      - no unfortunately on is not equipped with glamour retouch and effects
      - no its is not equipped with glamour retouch pets
      - no this one is not the equipped with glamour retouch effects
      - no unfortunately this one is not experienced with glamour retouch effects
      - no unfortunately this one not equipped which glamour retouch effects
      - no unfortunately this one the is not equipped with glamour retouch effects you
      - no unfortunately this one is not um equipped with glamour retouch effects
      - no unfortunately this one is not i equipped with glamour retouch effects
      - unfortunately this one is not equipped with glamour retouch perfect
      - no unfortunately this one a is not equipped with glamour retouch effects
      - no unfortunately this one not equipped with glamour retouch effects
      - no unfortunately this one is not equipped with glamour retouch pets
      - unfortunately this one is not equipped with glamour retouch effects
  no_unfortunately_this_one_is_not_6-at-sony:
    role: agent
    says: no unfortunately this one is not a dslr
    location: sony
    size: 49
    examples:
      - no unfortunately this one is not a dslr
      - go it is not dslr
      - no unfortunately one not dslr
      - no unfortunately this not dslr
      - no unfortunately this one is not a fully cameras
      - no unfortunately this one is no a dslr
      - no unfortunately this one is not a colors
      - no unfortunately this one is not and a dslr
      - no unfortunately this and one is not a dslr
      - no unfortunately this one is
      - no this one is not a dslr
      - no unfortunately this one is not a
      - this one is not a dslr
      - no unfortunately this one is not
  anything_else_i_can_help_with-at-sony:
    role: agent
    says: anything else i can help with
    location: sony
    size: 284
    examples:
      - anything else i can help with
      - sure afternoon subject pet proper else just introduce a help anything
      - thing eos i help with
      - help anything mostly
      - anything i can her which
      - anything else uh in can high
      - nothing else i a help with
      - something else i help with so
      - anything else i many hello with
      - for with help are help anything
      - anything else is can help high
      - everything else i can with
      - anything else i an her with
      - anything so else and hi can help with
      - anything else in can and help with
      - anything else i canon hello with
      - anything i can help white
      - anything else i cats help with
      - anything else i the can help weigh
      - anything oh also i can help with
  no_unfortunately_this_one_is_not_10-at-nikon:
    role: agent
    says: no unfortunately this one is not fully manual if you want
    location: nikon
    size: 40
    examples:
      - no unfortunately this one is not fully manual if you want
      - now unfortunately this fine is not manually manual if your want
      - no unfortunately this one is not fully manual if your art
      - no appreciate this one is not fully manual if you want
      - no unfortunately this come is not fully manual if you want
      - no unfortunately so this one is not fully manual if you want
      - no unfortunately this one is not fully manual
      - this one is not fully manual if you want
      - unfortunately this one is not fully manual if you want
  no_unfortunately_this_one_is_not_11-at-nikon:
    role: agent
    says: no unfortunately this one is not equipped with a bulb mode
    location: nikon
    size: 39
    examples:
      - no unfortunately this one is not equipped with a bulb mode
      - i could mention it is equipped with a buy mode
      - yes oh it is with as bulb mode
      - no the unfortunately this one is not purple with an but mode
      - no counter this one is not with as bulb oh mode
      - no it a is not purple with a bulb mode
      - no it as not equipped with a uh bulb mode
      - no unfortunately this is not with a bulb mode
      - no unfortunately this one is not equipped with a buy mode
      - no unfortunately this one is not quite with a bulb mode
      - no unfortunately this not equipped with a bulb mode
      - no unfortunately this one is not equipped with a uh bulb mode
      - no it is equipped with a buy mode
      - no this one is not equipped with a bulb mode
  thank_you_for_coming-at-nikon:
    role: agent
    says: thank you for coming
    location: nikon
    size: 337
    examples:
      - thank you for coming
      - good your thank iso
      - coming nothing appreciate what cheap bulb coming around thank is yeah good your
      - for the coming by
      - thank your or coming i
      - thank about for coming
      - thanks the for coming by
      - thank you or coming
      - thank you and for coming
      - thank you a for coming
      - thank you it for coming
      - thanks for the coming bye
      - thank for coming
      - thank you for i coming
      - thank you the for coming
      - thank you for a coming
      - thank a you for coming
      - thank you for the coming
      - thank you for coming so
      - thank you for coming oh
  it_is_full_of_preset_modes-at-nikon:
    role: agent
    says: it is full of preset modes
    location: nikon
    size: 105
    examples:
      - it is full of preset modes
      - i is full preset modes high is before a beginner
      - yes it is full preset makes
      - yes it its full preset modes
      - yes it is full of preset and modes which makes it great for favorite friends
      - it is full of preset modes i which games it available for everyday filters
      - it is of preset modes a
      - then you oh art the sony is full of preset modes
      - no unfortunately this one is full preset modes
      - years it its full of preset modes
      - yeah this one its full of preset modes
      - years it uh is full of preset modes
      - it is full of it preset modes
      - yes it is full of preset uh modes
      - this camera its full of preset modes
      - it is full of preset models
      - yes it um is full of preset modes
      - it is full of preset and modes
      - yes at is full of preset modes
      - yes i is full of preset modes
  anything_else_i_can_help_with-at-nikon:
    role: agent
    says: anything else i can help with
    location: nikon
    size: 284
  no_it_is_not_available_in_2-at-sony:
    role: agent
    says: no it is not available in pink
    location: sony
    size: 40
    examples:
      - no it is not available in pink
      - no it is not available i pink
      - no if not available in pink
      - it uh is not available in pink
      - do it is not available in pink
      - one is not available in pink
      - is not available in pink
  not_really_no-at-sony:
    role: agent
    says: not really no
    location: sony
    size: 968
  it_is_quite_cheap-at-sony:
    role: agent
    says: it is quite cheap
    location: sony
    size: 113
    examples:
      - it is quite cheap
      - but here um high shoot effects pictures problem for quite up cheap like i particular
      - the sorry iso the it one that is quite cameras
      - quite by which of
      - long cheap lots
      - with quite are having
      - no i is quite can
      - to in cheap
      - at is quite great
      - quite our
      - cheap quite excellent
      - lots cheap
      - yes it is you quite cheap
      - no unfortunately it come is quite cheap
      - it is quite cameras
      - then you any the sorry it is quite cheap
      - i it is quite so cheap
      - yes it uh is quite cheap
      - yes at is quite cheap
      - yes it is quite can
  no_it_is_not_a_dslr-at-sony:
    role: agent
    says: no it is not a dslr
    location: sony
    size: 33
    examples:
      - no it is not a dslr
      - go it iso not as dslr
      - it is as dslr
      - no is not a you dslr
      - no if as not as dslr
      - no unfortunately these fine is not a dslr
      - no it not as dslr
      - do it is not a dslr
      - no it it is not a dslr
      - it is not a dslr
  yeah_this_one_is_full_of-at-sony:
    role: agent
    says: yeah this one is full of preset modes
    location: sony
    size: 64
    examples:
      - yeah this one is full of preset modes
      - it full of pet weigh perfect for a beginner the
      - these camera its full um of particular modes
      - it is uh full great modes
      - yes it is full if preset modes white is perfect for a between
      - yeah these one full of artistic modes
      - one thing as at it is full of great modes
      - yeah these one is of preset modes which makes it great from family an
      - this it camera its full of pet modes
      - yeah this one is full of great modes which games i look for art school
      - yeah a this one is full if preset makes
      - yeah these one is full of particular modes
      - yeah this one is full if preset modes which makes at good for the outdoors
      - yeah his one is so full of preset modes
      - no this one is full of pet modes
      - yeah this come is full of preset modes
      - real his one is full of preset modes
      - yeah this on is full of preset modes
      - yeah this one full of preset modes
      - yeah this oh one is full of preset modes
  no_unfortunately_this_one_is_not_11-at-sony:
    role: agent
    says: no unfortunately this one is not equipped with a bulb mode
    location: sony
    size: 39
  yeah_this_one_is_on_the-at-canon:
    role: agent
    says: yeah this one is on the expensive side
    location: canon
    size: 28
    examples:
      - yeah this one is on the expensive side
      - no unfortunately this one its not the excuse side
      - yeah this on iso on then expensive side
      - it is one the excuse side
      - yeah this one is on the excuse side
      - yeah this is on the expensive side
      - this is on the expensive side
  sure_take_your_time-at-canon:
    role: agent
    says: sure take your time
    location: canon
    size: 264
  thank_you_for_coming-at-canon:
    role: agent
    says: thank you for coming
    location: canon
    size: 337
  hello_can_i_help_you-at-middle:
    role: agent
    says: hello can i help you
    location: middle
    size: 283
    examples:
      - hello can i help you
      - hello an i cheap you
      - really can hi help you
      - hello i hello you
      - well can is help you
      - hello um can i you
      - hello uh can in help you
      - hello and can help you
      - hello can hello you
      - hello canon i help you
      - hello can i he you
      - hello hi help you
      - hello can uh i help you
      - hello can the i help you
      - hello i help you
      - hello an i help you
      - hello can help you
      - hello can i help um you
      - hello it can i help you
      - hello the can i help you
  we_have_three_cameras_the_nikon-at-middle:
    role: agent
    says: we have three cameras the nikon, the sony and the canon
    location: middle
    size: 278
  the_canon_is_the_one_that_2-at-canon:
    role: agent
    says: the canon is the one that is quite heavy
    location: canon
    size: 6
    examples:
      - the one that is quite heavy
      - the canon is the one that is quite heavy
      - the canon is one that so is quite heavy
  any_other_questions-at-canon:
    role: agent
    says: any other questions
    location: canon
    size: 203
    examples:
      - any other questions
      - any other questions and
  it_is_on_the_expensive_side-at-canon:
    role: agent
    says: it is on the expensive side
    location: canon
    size: 53
    examples:
      - it is on the expensive side
      - have of modes give pets side snapshots
      - expensive welcome hello by would its popular
      - expensive popular ring afternoon outdoor
      - retouch can like expensive preset
      - action family your side side like mostly pet him landscape
      - they expensive how this before equipped would on
      - artistic thank side
      - come from side
      - side pets white modes
      - pictures be she he expensive welcome
      - side very they
      - night preset pets side have
      - side expensive dslr that
      - if should mention is it on expensive side
      - their later is on the expensive so
      - the canon is the one is on the expensive fine
      - yes it is on expensive side a
      - at is on the expensive
      - it is on the
  it_is_available_in_red-at-nikon:
    role: agent
    says: it is available in red
    location: nikon
    size: 40
    examples:
      - it is available in red
      - red show more of up time new my
      - then you want them nikon it uh is available in red
      - it is available in oh red
      - if is available in red
      - is that it is available in red
      - yes it is available in red
      - is available in red
  yeah_this_one_is_available_in_5-at-nikon:
    role: agent
    says: yeah this one is available in pink
    location: nikon
    size: 20
    examples:
      - yeah this one is available in pink
      - yeah these one is available in pink
      - yeah uh this one is available in pink i
      - one is available in pink
  yes_it_is_equipped_with_many-at-canon:
    role: agent
    says: yes it is equipped with many autofocus points
    location: canon
    size: 127
  it_is_quite_heavy-at-canon:
    role: agent
    says: it is quite heavy
    location: canon
    size: 47
    examples:
      - it is quite heavy
      - love mirrorless maybe year night by heavy black other cheap light
      - heavy ring fancy other retouching mirrorless light heavy
      - if is quite cheap
      - real this on as quite heavy
      - it his quite heavy
      - it as quite heavy uh
      - it its quite heavy
      - yeah thing come is quite heavy
      - no it the is quite heavy
      - yes it um is quite heavy
      - i should version it is quite heavy
      - it i is quite heavy
      - this come is quite heavy
      - if is quite heavy
      - that it is quite heavy
      - yes it is quite heavy
  excellent_choice_let_s_go_to-at-canon:
    role: agent
    says: excellent choice let's go to the counter
    location: canon
    size: 220
  great_thanks_for_your_time_have-at-canon:
    role: agent
    says: great thanks for your time have a great afternoon
    location: canon
    size: 367
  yes_it_is_fully_manual_if_2-at-sony:
    role: agent
    says: yes it is fully manual if you want which an expert like you will appreciate
    location: sony
    size: 29
    examples:
      - yes it is fully manual if you want which an expert like you will appreciate
      - yeah this one is fully manual if want an like would will appreciate
      - it is fully manual and if want the which an expert like would will appreciate
      - yes it is fully manual if you want which i an expert make could will appreciate
      - i should mention it is fully manual if could and with an expert like you will appreciate
      - it is fully manual if you a want which you an expert like you will appreciate
      - yes it is fully manual if your art which an expert like you will appreciate
      - it is fully manual if you want which an expert like about will appreciate
      - it is fully manual if you which an expert like you will
      - one nice thing iso that and it is fully manual if you want which an expert like you will appreciate
      - it is full manual if you want which an expert like you will appreciate
      - one nice thing is that it is fully manual if you want which an expert like you will appreciate
      - i should mention it is fully manual if you want which an expert like you will appreciate
      - yeah this one is fully manual if you want which an expert like you will appreciate
      - this camera is fully manual if you want which an expert like you will appreciate
      - it is fully manual if you want which an expert like you will appreciate
  no_unfortunately_this_one_is_not_2-at-sony:
    role: agent
    says: no unfortunately this one is not a full frame camera
    location: sony
    size: 84
  any_other_questions-at-sony:
    role: agent
    says: any other questions
    location: sony
    size: 203
  no_it_is_not_available_in_5-at-sony:
    role: agent
    says: no it is not available in lots of colors
    location: sony
    size: 33
    examples:
      - no it is not available in lots of colors
      - no it is not available fine problem
      - no is not available if lots of
      - not it its not available fine lots of colors
      - no if is not available in lots often colors
      - no it is not available in lots oh of colors
      - now it is not available in lots of colors
      - it is not available if lots of colors
      - go it is not available in lots of colors
      - no it is not available in lots of
      - it is not available in lots of colors
  yes_it_is_able_to_do_5-at-sony:
    role: agent
    says: yes it is able to do long exposures which an expert like you will appreciate
    location: sony
    size: 27
    examples:
      - yes it is able to do long exposures which an expert like you will appreciate
      - excellent exposures easy your an will
      - it is able to go long exposures which makes it look for art should
      - yes it is able to go long exposures which an expert love you all appreciate
      - yes it is able to long expert which an expert like you tell appreciate
      - iso able to do you long exposures which an expert like you tell appreciate
      - this games is able to do long exposures which uh any expert like you will appreciate
      - it is able to go long exposures which an expert you will appreciate
      - year this one is able to do long exposures which i an expert like you will appreciate
      - yeah this one is able into do long exposures which an expert like you will appreciate
      - it is able to do long exposures which an expert like i you will appreciate
      - one nice thing is that it is able to do long exposures which an expert like you will appreciate
      - yeah this one is able to do long exposures which an expert like you will appreciate
      - it is able to do long exposures which an expert like you will appreciate
  yes_it_is_equipped_with_many-at-sony:
    role: agent
    says: yes it is equipped with many autofocus points
    location: sony
    size: 127
  have_a_nice_day-at-canon:
    role: agent
    says: have a nice day
    location: canon
    size: 327
    examples:
      - have a nice day
      - get day three fancy of different those most everything
      - choice choice day photos other
      - looking day three retouch instead excellent having
      - time uh day way
      - have all nice
      - have a uh day
      - have a choice day
      - have a day
      - have a oh nice day
      - have a you nice day
      - have a it nice day
      - choice day thank
      - have a nice you day
      - have a nice day um
      - have a nice day i
      - have all nice day
  no_it_is_not_a_point-at-sony:
    role: agent
    says: no it is not a point and shoot camera
    location: sony
    size: 87
    examples:
      - no it is not a point and shoot camera
      - come nice thing that it is a around shoot camera
      - yes i a counter and shoot camera which makes it great for family and uh
      - it its a point many shoot camera
      - i should mention it is at counter and shoot camera
      - no is not an counter and shoot camera
      - i should mention it its a point around shoot camera
      - no it is not a counter and shoot camera
      - no it is now a point and shoot camera
      - before this fine is not a point and shoot camera
      - no i unfortunately this one is not a point many shoot camera
      - no it is not a point and um shoot camera
      - no it is not a point um and shoot camera
      - no it is not point and shoot camera
      - no as not a point and shoot camera
      - no counter one is not a point many shoot camera
      - no it is not a point around shoot camera
      - go it is not a point many shoot camera
      - no it you is not a point and shoot camera
      - no this fine is not a point and shoot camera
  it_is_full_of_artistic_modes-at-sony:
    role: agent
    says: it is full of artistic modes
    location: sony
    size: 48
    examples:
      - it is full of artistic modes
      - time our excellent proper artistic but most to exposures
      - no it is not all of artistic models
      - no unfortunately his one iso not full of artistic makes
      - it is full it of artistic makes
      - the sony is them one than is it full of artistic modes
      - yes it full of artistic makes
      - its is full of artistic models
      - yes it is full of artistic
      - full of artistic modes
      - it is full of artistic
      - yes it is full of artistic modes
      - is full of artistic modes
  yeah_this_one_is_quite_heavy-at-canon:
    role: agent
    says: yeah this one is quite heavy
    location: canon
    size: 30
    examples:
      - yeah this one is quite heavy
      - yeah this one quite heavy
  no_it_is_not_available_in_4-at-canon:
    role: agent
    says: no it is not available in red
    location: canon
    size: 35
    examples:
      - no it is not available in red
      - no it is not manual in red
      - go it is not available in red
      - no is not available in red
  no_it_is_not_equipped_with_2-at-canon:
    role: agent
    says: no it is not equipped with many autofocus points
    location: canon
    size: 46
    examples:
      - no it is not equipped with many autofocus points
      - does it is purple high many colors points
      - nice thing is that i is equipped with many colors points
      - no it is not equipped a mode
      - it is equipped which many autofocus point
      - no it is not equipped with and autofocus its
      - now it is not equipped with many colors points and
      - it is the equipped with many colors points
      - no it uh is not equipped with many autofocus points
      - no it um is not equipped with many autofocus points
      - no i is not equipped with many autofocus points
      - no it is not equipped which many autofocus points
      - no it is not equipped with many
      - no it is not equipped with many autofocus
      - is not equipped with many autofocus points
      - it is not equipped with many autofocus points
  this_is_the_sony_it_is-at-sony:
    role: agent
    says: this is the sony it is a great camera
    location: sony
    size: 114
    examples:
      - this is the sony it is a great camera
      - from welcome sony
      - this iso the it canon at is great camera
      - sony their great
      - this is sony if iso as great camera
      - this is the canon it as a uh great camera
      - this iso the sony it oh is a great
      - this the sony it is all great camera
      - this is uh the sony it as a great camera
      - iso the sony it is a it great camera
      - his iso sony it is a great camera
      - this is sony if is a great camera
      - this i is the sony it is a great come
      - is then sony it is a great camera
      - these is the sony it a great camera
      - this the sony it is a great camera i
      - this is the sony it is a you great camera
      - this is the sony it
      - these is the sony it is a great
      - this is the sony if is a great cameras
  sure_take_your_time-at-sony:
    role: agent
    says: sure take your time
    location: sony
    size: 264
  great_let_s_have_a_look-at-counter:
    role: agent
    says: great let's have a look
    location: counter
    size: 186
  the_sony_is_the_one_that_3-at-sony:
    role: agent
    says: the sony is the one that is a mirrorless camera
    location: sony
    size: 6
    examples:
      - the sony is the one that is a mirrorless camera
      - the long is the one that and is a mirrorless camera
      - the one that is a mirrorless camera
  yeah_this_one_is_fully_manual-at-sony:
    role: agent
    says: yeah this one is fully manual if you want
    location: sony
    size: 50
    examples:
      - yeah this one is fully manual if you want
      - then you then canon if is full manual if you want
      - yeah this one is manually manual if you want weigh an expert like you will appreciate
      - no unfortunately this one is and no manually manual if you want
      - yeah this one is full manual if you any
      - yeah this one is fully manual it could art
      - this camera is full manual if you want
      - yeah this one is manually manual if you want
  no_unfortunately_this_one_is_not_5-at-nikon:
    role: agent
    says: no unfortunately this one is not full of artistic modes
    location: nikon
    size: 71
    examples:
      - no unfortunately this one is not full of artistic modes
      - one nice thing is that it is full you or artistic modes
      - yeah this one iso full artistic modes
      - go it is not tell of artistic modes
      - appreciate this one is not full of the artistic a makes
      - yeah this one um is full artistic modes
      - it is full or artistic modes
      - no appreciate this one is it not full of artistic modes
      - go unfortunately these one is not full of artistic modes
      - do unfortunately this one is not full or artistic modes
      - no unfortunately this long is not full of artistic modes
      - no unfortunately this one is not full artistic modes
      - no unfortunately this one its not full of artistic mode
      - no unfortunately this one and is not full of artistic modes
      - no unfortunately this one is not full of artistic does
      - no unfortunately this one is not tell of artistic modes
      - no unfortunately these one is not full of artistic modes
      - this one is not full or artistic modes
      - it is not tell of artistic mode
      - no unfortunately this one is not full of artistic
  then_you_want_the_sony_it-at-sony:
    role: agent
    says: then you want the sony it is available in white
    location: sony
    size: 21
    examples:
      - then you want the sony it is available in white
      - yes it iso very light
      - then you the want the sony it his very light
      - want the sony it is very light
      - then you want the sony it iso very light
      - then you want the sony it is a mirrorless camera
      - then you want the sony it is quite cheap
      - then you want the sony it is in
      - then you want the sony it is available in silver
      - then you want the sony it is available in black
      - then you want the sony it is very
      - then you want the sony it is very light
  of_course-at-sony:
    role: agent
    says: of course
    location: sony
    size: 367
    examples:
      - of course
      - make coming are appreciate my autofocus else fine
      - everyday go but lots control unfortunately come really
      - manually counter before travel my autofocus when mostly black action mention
      - retouching these trips have our travel need maybe nikon course anything having are night able studying
      - frame course get they great let right everything really school could projects lot thing friends
      - course more any experienced information mode outdoors class than want red
      - black when me course shots preset use an great nothing kids
      - pets pet course weigh want expert later had games make
      - thing manual many preset um photographer use friends they course these
      - hmm games look iso having this outdoors could course popular able
      - as thing course as family hello afternoon sony high scene this
      - my one family not there two course tokyo family
      - fine course eos hmm who hi stopping you models
      - an black very is course she point pictures about eh from
      - nikon uh makes cheap coming particular pictures particular course
      - people artistic retouch course all pictures give okay
      - photos later projects else does experienced course
      - soccer and course but okay taking colors shoot lot
      - nighttime course had about camera to makes you particular
  over_here_we_have_the_nikon-at-middle:
    role: agent
    says: over here we have the nikon, the sony and the canon
    location: middle
    size: 295
  no_it_is_not_full_of_2-at-canon:
    role: agent
    says: no it is not full of preset modes
    location: canon
    size: 56
    examples:
      - no it is not full of preset modes
      - not unfortunately on is lot full and of i artistic modes
      - years this one is full um of preset does
      - yes it is full of preset does which modes it good for it art school
      - unfortunately this is not full and of artistic modes
      - it is full and of preset modes
      - no appreciate this one is not full of preset does
      - no i is not full of preset does
      - no it is not full and of preset
      - no it is not full of preset the modes
      - no is not full of preset mode
      - not it is not full of preset modes
      - no it is not full of preset
      - it is not full of preset modes
  i_should_mention_it_is_quite-at-canon:
    role: agent
    says: i should mention it is quite heavy
    location: canon
    size: 34
    examples:
      - i should mention it is quite heavy
      - heavy night mention go do after
      - yes it is heavy
      - i should mention is available in white
      - i mention it is quite cheap
      - i should mention is very light
      - if should mention is quite heavy
      - i should it mention it is quite heavy
      - i should mention it is heavy
      - i mention it is quite heavy
      - if should mention it is quite heavy
      - mention it is quite heavy
      - i should mention is quite heavy
  no_unfortunately_this_one_is_not_9-at-canon:
    role: agent
    says: no unfortunately this one is not available in lots of colors
    location: canon
    size: 42
    examples:
      - no unfortunately this one is not available in lots of colors
      - no before this one is you not available in lots of lots
      - go appreciate this one is not available in lots of colors
      - no unfortunately this one is not available in lots if colors
      - no unfortunately this one is not available in so lots of colors
      - no before this one is not available in lots of colors
      - no unfortunately this long is not available in lots of colors
      - no unfortunately this one not available in lots of colors
      - no unfortunately this one is not available in lots of colors a
      - no unfortunately this one is not available in lots of
  no_it_is_not_full_of-at-canon:
    role: agent
    says: no it is not full of artistic modes
    location: canon
    size: 78
  i_should_mention_it_is_equipped_2-at-canon:
    role: agent
    says: i should mention it is equipped with a bulb mode
    location: canon
    size: 22
    examples:
      - i should mention it is equipped with a bulb mode
      - i should it is experienced with bulb
      - no if is not equipped with a but mode
      - i should its white a bulb mode
      - i should mention it is equipped with an bulb mode
      - this camera is equipped with a but mode
      - i should mention it is equipped with a but mode
      - it is equipped with a but mode
      - should mention it is equipped with a bulb mode
  anything_else_i_can_help_with-at-canon:
    role: agent
    says: anything else i can help with
    location: canon
    size: 284
  yes_it_is_fully_manual_if_3-at-canon:
    role: agent
    says: yes it is fully manual if you want which makes it good for the outdoors
    location: canon
    size: 27
    examples:
      - yes it is fully manual if you want which makes it good for the outdoors
      - it is fully the manual in you any which makes it suitable pets
      - yeah this one is fully manual if you an makes it good for the colors
      - yes it is fully manual if you any which it good for then outdoors
      - this camera is fully manual if you want which makes it good for should
      - it is fully manual if you want which makes it the outdoors
      - it is really manual if you want which makes it good for the outdoors
      - yeah this one is fully manual if you want which makes it good for the does
      - manual if you want which makes it good for the outdoors
      - i should mention it is fully manual if you want which makes it good for the outdoors
      - yeah this one is fully manual if you want which makes it good for the outdoors
      - this camera is fully manual if you want which makes it good for the outdoors
      - it is fully manual if you want which makes it good for the outdoors
  hi_are_you_looking_for_anything-at-middle:
    role: agent
    says: hi are you looking for anything in particular
    location: middle
    size: 325
    examples:
      - hi are you looking for anything in particular
      - outdoors hi long scene really an makes mostly red afternoon mention
      - by show suitable very with go else hi pets
      - there are
      - as hi manually
      - retouching user buy okay hi look hello unfortunately more at hi looking high retouching
      - by hi else hi its more landscape heavy
      - is go hi
      - sony and hi looking artistic be else
      - retouch hi thank looking
      - his you for anything fine particular
      - hi able could coming for anything in pricey
      - outdoors hi manual points make also artistic back full
      - hi art you looking a for anything it i pricey
      - hi are you a hiking for something in particular um
      - he are you looking for nothing in
      - he have you coming for anything in particular
      - hi are for anything if particular
      - hi are could coming for the anything fine particular
      - hi are you for thing in particular
  let_me_introduce_the_nikon-at-nikon:
    role: agent
    says: let me introduce the nikon
    location: nikon
    size: 122
    examples:
      - let me introduce the nikon
      - let me retouch the nikon
      - pet me introduce the sony
      - let me introduce um the nikon
      - let me um introduce the nikon
      - let me and introduce the nikon
      - let me introduce the the nikon
      - introduce the nikon
      - pet me introduce the nikon
      - me introduce the nikon
  no_unfortunately_this_one_is_not_14-at-canon:
    role: agent
    says: no unfortunately this one is not available in purple
    location: canon
    size: 37
    examples:
      - no unfortunately this one is not available in purple
      - no unfortunately this on is now quite
      - do appreciate this one as not available in red
      - now unfortunately come not available it in purple
      - no unfortunately this on is not full preset
      - no unfortunately these come is not available in purple
      - no unfortunately this one as not available in purple
      - no unfortunately this on is not available in purple
  excellent_choice_let_s_go_to-at-sony:
    role: agent
    says: excellent choice let's go to the counter
    location: sony
    size: 220
  thank_you_for_coming-at-sony:
    role: agent
    says: thank you for coming
    location: sony
    size: 337
  no_unfortunately_this_one_is_not-at-sony:
    role: agent
    says: no unfortunately this one is not a point and shoot camera
    location: sony
    size: 92
    examples:
      - no unfortunately this one is not a point and shoot camera
      - yes it is point and oh show camera
      - i should mention it is a point and shoot games which is perfect for a counter
      - no unfortunately you this come is not as point and oh shoot camera
      - no unfortunately this fine is not a you point any shoot camera
      - no unfortunately one his not a point and show camera
      - yeah this one iso a point and shoot games
      - no unfortunately this one is know at point and shoot and games
      - no this one is so not a and shoot camera
      - no unfortunately this one um point uh and shoot camera
      - no unfortunately this one is lot a point and shoot um later
      - unfortunately these one is not a point shoot camera
      - not is not a point any shoot camera
      - no unfortunately this one is you not an point and shoot camera
      - no unfortunately one is not a point and shoot games
      - no unfortunately uh thing one is not a point and shoot camera
      - no unfortunately this one not a point and show camera
      - no appreciate this one is not a point and shoot camera
      - no unfortunately this one is not a point
      - no unfortunately this one is not an point and shoot camera
  have_a_nice_day-at-sony:
    role: agent
    says: have a nice day
    location: sony
    size: 327
  no_it_is_not_very_light-at-canon:
    role: agent
    says: no it is not very light
    location: canon
    size: 27
    examples:
      - no it is not very light
      - no it is not very nighttime
      - no before this is not very light
      - no uh it is not very light
  no_unfortunately_this_one_is_not_4-at-canon:
    role: agent
    says: no unfortunately this one is not equipped with glamour retouch effects
    location: canon
    size: 72
  yes_it_is_very_light_which_2-at-sony:
    role: agent
    says: yes it is very light which makes it suitable for travel
    location: sony
    size: 18
    examples:
      - it is very light white makes it suitable for travel
      - yeah this one is very light which makes it suitable for travel
      - yes it is very light which makes it suitable for travel
      - it is i very light which makes at suitable frame
      - it is very light which makes it suitable for travel
  no_it_is_not_a_full-at-sony:
    role: agent
    says: no it is not a full frame camera
    location: sony
    size: 80
    examples:
      - no it is not a full frame camera
      - yeah this one is as full travel camera
      - it as a full come camera
      - go its his not a fully frame cameras
      - no it iso no full frame i cameras
      - no it not a full are come
      - this later is as full frame camera
      - yes it is a full travel camera an expert like appreciate
      - no i is not as full frame camera
      - no unfortunately this fine is not uh a full frame camera
      - no it is not a fully frame come
      - now unfortunately one is not a full come cameras
      - no it is not a full travel camera
      - it his not a full frame
      - no information one is not a full frame camera
      - it iso not a full frame camera
      - no at not a full frame camera
      - no it is not uh a full frame come
      - no it not a fully frame camera
      - it is not a full frame come
  this_camera_is_available_in_black-at-sony:
    role: agent
    says: this camera is available in black
    location: sony
    size: 52
    examples:
      - this camera is available in black
      - this camera available in lots colors
      - this uh camera available in black
      - this camera available in white
      - this camera is available in you black
      - camera available in black
      - this camera is available in black uh
      - camera is available in black
  no_problem_come_back_any_time-at-sony:
    role: agent
    says: no problem come back any time
    location: sony
    size: 298
  they_you_want_then_canon_it-at-canon:
    role: agent
    says: they you want then canon it is on the expensive kids
    location: canon
    size: 5
    examples:
      - you want they canon it is quite really
      - then you want then canon it is so quite
      - they you want then canon it is on the expensive kids
      - then canon it is the expensive kids
      - then you want then canon it is dslr
  no_unfortunately_this_one_is_not_5-at-canon:
    role: agent
    says: no unfortunately this one is not full of artistic modes
    location: canon
    size: 71
  no_unfortunately_this_one_is_not_7-at-canon:
    role: agent
    says: no unfortunately this one is not full of preset modes
    location: canon
    size: 48
    examples:
      - no unfortunately this one is not full of preset modes
      - no you unfortunately a this come is lot full of preset modes
      - no if is not full of art modes
      - no unfortunately um this one iso lot full of preset modes
      - no unfortunately this one is you know full of preset modes
      - no unfortunately long is not full of preset modes
      - no unfortunately this one so not full of preset modes i
      - no unfortunately these one is not full of art modes
      - no unfortunately this is not full of preset modes
      - no this one is not full of preset modes
      - no unfortunately this one is not full of
      - one is not full of preset modes
      - unfortunately this one is not full of preset modes
      - this one is not full of preset modes
  it_is_a_full_frame_camera-at-canon:
    role: agent
    says: it is a full frame camera
    location: canon
    size: 47
    examples:
      - it is a full frame camera
      - yes i its a all frame camera
      - it is a so full and frame camera
      - yes it is all full frame camera
      - yeah this one his a full frame camera
      - it is a you full frame camera
      - it is a full frame later
      - i should version it is a full frame camera
      - this camera his a full frame camera
      - yes it his a full frame camera
      - yes i is a full frame camera
      - pets it is a full frame camera
      - a full frame camera
      - it is a full frame
      - yes it is a full frame camera
  of_course-at-canon:
    role: agent
    says: of course
    location: canon
    size: 367
  thanks_for_stopping_by-at-canon:
    role: agent
    says: thanks for stopping by
    location: canon
    size: 338
  no_it_is_not_a_mirrorless-at-canon:
    role: agent
    says: no it is not a mirrorless camera
    location: canon
    size: 47
  okay_i_see-at-middle:
    role: agent
    says: okay i see
    location: middle
    size: 260
  yes_it_is_available_in_purple-at-nikon:
    role: agent
    says: yes it is available in purple
    location: nikon
    size: 50
    examples:
      - yes it is available in purple
      - then nikon is then one thank is available i purple
      - yes it is i available in with
      - yes is available in silver
      - yes it available i purple
      - it is available in it purple you
      - yes its is available purple i
      - yes is available in purple
      - it is i available in purple
      - no it is available in purple
      - it is available in purple
  no_really_no-at-nikon:
    role: agent
    says: no really no
    location: nikon
    size: 12
    examples:
      - 'no'
      - no really no
      - no really do
  it_is_available_in_silver-at-sony:
    role: agent
    says: it is available in silver
    location: sony
    size: 81
    examples:
      - it is available in silver
      - we long shoot back these it him silver
      - effects available other silver tokyo most popular
      - it is the manual if silver
      - yes it available in silver
      - yes if is available in silver
      - yeah this is available in silver
      - yes i it is available in silver
      - if is available in silver
      - available in silver
      - it available in silver
      - this is available in silver
      - yes it is available in silver
      - is available in silver
  great_thanks_for_your_time_have-at-sony:
    role: agent
    says: great thanks for your time have a great afternoon
    location: sony
    size: 367
  yes_it_is_able_to_do_2-at-canon:
    role: agent
    says: yes it is able to do long exposures which makes it good for art school
    location: canon
    size: 40
    examples:
      - yes it is able to do long exposures which makes it good for art school
      - yeah thing one is able does dog exposures which makes it good for art shoot
      - eh these fine iso able to do exposures which makes i good for art school
      - yes it is be to do coming exposure which makes its good or art school
      - yes it so as all to do long expensive which makes it good for art school
      - it is able to dog exposures which modes it it good for art school
      - yeah their one is able to do coming exposures white makes it good for art school
      - this camera is bye to do long exposures makes it good for art school
      - eh this one is able to does long exposures which makes it good for art shot
      - yeah this one is able oh to do long exposures which makes it go for art school
      - yeah this one is able to do long it exposures which makes at good for art school
      - it is to do long exposures which makes good for art school
      - yeah it is able to does long exposures which makes it good for the
      - it is able um to do long exposures which makes it good for art school a
      - yes it is able to does long exposures which makes it good for art school
      - i should mention it is able to do long exposures which makes it good for art school
      - yeah this one is able to do long exposures which makes it good for art school
      - this camera is able to do long exposures which makes it good for art school
      - it is able to do long exposures which makes it good for art school
  yes_it_is_great_at_high_2-at-canon:
    role: agent
    says: yes it is great at high iso which makes it good for art school
    location: canon
    size: 24
    examples:
      - yes it is great at high iso which makes it good for art school
      - real this one is great at light iso which makes it good the for the art school
      - it is great at high is which it look for art school
      - yes if is great at high iso weigh makes it good for school
      - it is great at high iso which it go for art school
      - yeah this one is great a high iso which makes it good for art school
      - yes it is great at high iso weigh makes it good for art school
      - one nice thing is that it is great at high iso which makes it good for art school
      - i should mention it is great at high iso which makes it good for art school
      - yeah this one is great at high iso which makes it good for art school
      - this camera is great at high iso which makes it good for art school
      - great at high iso which makes it good for art school
      - it is great at high iso which makes it good for art school
  no_it_is_not_available_in-at-canon:
    role: agent
    says: no it is not available in purple
    location: canon
    size: 49
    examples:
      - no it is not available in purple
      - no is not so manual in purple
      - no it its not available in red so
      - no it not available in in
      - no it is no available in purple
      - not it is available in purple
      - no it is not available so in purple
      - no it is not available in oh purple
      - no it not available in purple
      - not its is not available in purple
      - is not available in purple
  it_is_equipped_with_a_bulb-at-canon:
    role: agent
    says: it is equipped with a bulb mode
    location: canon
    size: 50
    examples:
      - it is equipped with a bulb mode
      - it is purple with a could come
      - no unfortunately this on is not equipped high a could mode
      - this camera his equipped with at bulb mode
      - the canon is the on that is equipped with uh a bulb mode
      - it is equipped with a could mode
      - it is a bulb mode uh
      - it his equipped uh with a bulb mode
      - yes it is equipped a bulb mode
      - no if its equipped with a bulb mode
      - the canon is the one that is equipped with a bulb mode
      - this later is equipped with a bulb mode
      - this games is equipped with a bulb mode
      - yes it is equipped with at bulb mode
      - at is equipped with a bulb mode
      - yes it is equipped with a bulb
      - equipped with a bulb mode
      - yes it is equipped with a bulb mode
      - is equipped with a bulb mode
  no_it_is_not_available_in_4-at-sony:
    role: agent
    says: no it is not available in red
    location: sony
    size: 35
  no_unfortunately_this_one_is_not_12-at-sony:
    role: agent
    says: no unfortunately this one is not on the expensive side
    location: sony
    size: 38
    examples:
      - no unfortunately this one is not on the expensive side
      - no unfortunately on is one the um expensive side
      - no information this one as not on the expensive side and
      - no unfortunately this one as not the expensive side
      - no unfortunately this one is on and the expensive side
      - no unfortunately this one is in the expensive side
      - unfortunately this one is the not on the expensive
      - no unfortunately this one is not on the expensive fine
  yeah_this_one_is_very_light-at-sony:
    role: agent
    says: yeah this one is very light
    location: sony
    size: 30
    examples:
      - yeah this one is very light
      - yeah his one is very light
      - do unfortunately this one is very light
      - yeah one is very light
      - yeah this one is very
      - one is very light
      - this one is very light
  no_unfortunately_this_one_is_not_13-at-canon:
    role: agent
    says: no unfortunately this one is not available in white
    location: canon
    size: 38
    examples:
      - no unfortunately this one is not available in white
      - no it is not white heavy
      - no unfortunately this one is not white cheap
      - no unfortunately this come is oh not available in white
      - no this one is so not available in white
      - no unfortunately this one is not available it an white
      - no unfortunately this one so not available in white
      - no unfortunately this one is not available in white oh
  then_you_want_the_canon_it_2-at-canon:
    role: agent
    says: then you want the canon it is quite heavy
    location: canon
    size: 8
    examples:
      - then you want the canon it is quite heavy
      - then you want canon it is quite heavy
      - they you and the canon it is quite heavy
  the_nikon_is_the_one_that-at-nikon:
    role: agent
    says: the nikon is the one that is available in silver
    location: nikon
    size: 21
    examples:
      - the nikon is the one that is available in silver
      - the nikon is the he one that oh available in fine
      - the nikon as the one that available in silver
      - they nikon is the one that is available in black
      - the nikon is the one that is available in lots of colors
      - the nikon is the one that is available in need
      - the nikon is the one that is available in pink
      - the nikon is the one that is available in red
      - the nikon is the one that is available in purple
      - the one that is available in silver
      - the nikon is the one that is available in black
  it_is_equipped_with_glamour_retouch-at-nikon:
    role: agent
    says: it is equipped with glamour retouch effects
    location: nikon
    size: 62
    examples:
      - it is equipped with glamour retouch effects
      - modes she effects many as
      - here come retouch very my
      - its is effects very
      - retouching i the
      - retouching canon my my
      - have effects
      - i is with retouch effects
      - one a nice taking is than it is equipped with retouch effects
      - then would art the uh nikon you it is equipped with glamour retouch effects
      - it is equipped the with glamour retouch effects it
      - it iso equipped with glamour retouch effects
      - one like is it is equipped with glamour retouch effects
      - i could mention it is equipped with glamour retouch effects
      - not equipped with glamour retouch effects
      - it is equipped with glamour retouch
      - equipped with glamour retouch effects
      - yes it is equipped with glamour retouch effects
  yeah_this_one_is_equipped_with_3-at-canon:
    role: agent
    says: yeah this one is equipped with a bulb mode
    location: canon
    size: 25
    examples:
      - yeah this one is equipped with a bulb mode
      - now it is not a equipped with all bulb mode
      - i the should canon as equipped weigh a bulb mode
      - yeah his one is purple weigh a bulb mode you
      - yeah this one is equipped weigh a bulb mode
      - yeah this one is equipped with all bulb mode
      - yeah these one is equipped with a bulb mode
      - no it is not equipped with all bulb mode
      - yeah this one is equipped with a bulb
  yeah_this_one_is_available_in-at-canon:
    role: agent
    says: yeah this one is available in black
    location: canon
    size: 70
  great_i_ll_ring_you_up-at-canon:
    role: agent
    says: great i'll ring you up at the counter
    location: canon
    size: 207
  yeah_this_one_is_very_light-at-nikon:
    role: agent
    says: yeah this one is very light
    location: nikon
    size: 30
  no_it_is_not_able_to-at-nikon:
    role: agent
    says: no it is not able to do long exposures
    location: nikon
    size: 39
    examples:
      - no it is not able to do long exposures
      - his camera is you able go do long expert
      - pets at is able do long exposures makes it you shoot for the outdoors
      - unfortunately this one not able go long exposures
      - no it as not able to do coming expert
      - no it not able do long
      - no so it is not to do long exposures
      - no it is not able go do long exposures
      - go it as not able to do long exposures
      - no it is not able to do coming exposures
      - no it is not able you to do long exposures
      - no it is not able to do long expert
      - not able to do long exposures
      - one is not able to do long exposures
  yeah_this_one_is_equipped_with_2-at-nikon:
    role: agent
    says: yeah this one is equipped with glamour retouch effects
    location: nikon
    size: 35
    examples:
      - yeah this one is equipped with glamour retouch effects
      - taking effects one manual
      - this is equipped which glamour much effects
      - no counter this on is not equipped with glamour introduce effects
      - no unfortunately i this one is equipped with retouch pets
      - yeah this it one is i equipped with glamour retouch pets
      - it is equipped which glamour introduce effects
      - yeah their one is equipped with glamour retouch projects
      - yeah this one is equipped glamour much effects
      - yeah this long is equipped with glamour retouch effects
      - yeah this one as equipped with glamour retouch effects
      - yeah this one is so equipped with glamour retouch effects
      - no unfortunately this one is equipped with glamour retouch projects
      - yeah one is equipped with glamour retouch effects
  it_is_very_light-at-nikon:
    role: agent
    says: it is very light
    location: nikon
    size: 97
    examples:
      - it is very light
      - they your high light years pictures school back excuse
      - light counter camera nikon to between excuse she then is
      - us nighttime photographer over light cheap
      - three light cameras pricey one into not
      - nikon excuse light cheap not an shot be years light more snapshots does
      - black proper high light
      - the sony is the one than over light oh
      - yes i iso her light
      - three those light
      - then suitable light
      - it um is and very light white makes it suitable frame
      - yes is very
      - it is here light i
      - it over light
      - very you light
      - yes it is very light white makes i shoot for the autofocus
      - i should version is very light
      - then could want he sony it is very light
      - yes it is a very light
  yeah_this_one_is_a_mirrorless-at-sony:
    role: agent
    says: yeah this one is a mirrorless camera
    location: sony
    size: 21
    examples:
      - yeah this one is a mirrorless camera
      - yeah this a one is available never
      - no it as not an mirrorless camera
      - i is a mirrorless games
      - yeah this one is an mirrorless camera
      - yeah this a one is a mirrorless you camera
      - yeah this one is a a mirrorless games
      - yeah this one is a mirrorless come
      - year this one is a mirrorless camera
      - yeah this one is a mirrorless games
  is_there_anything_else_you_d-at-canon:
    role: agent
    says: is there anything else you'd like to know
    location: canon
    size: 226
  yes_it_is_fully_manual_if_2-at-canon:
    role: agent
    says: yes it is fully manual if you want which an expert like you will appreciate
    location: canon
    size: 29
  yes_it_is_able_to_do_5-at-canon:
    role: agent
    says: yes it is able to do long exposures which an expert like you will appreciate
    location: canon
    size: 27
  yeah_this_one_is_full_of_3-at-sony:
    role: agent
    says: yeah this one is full of artistic modes
    location: sony
    size: 26
    examples:
      - yeah this one is full of artistic modes
      - i could it is of you artistic modes
      - no it is not and full on artistic modes
      - real this uh one is of artistic modes
      - no counter this one is now full of artistic modes
      - yeah this one is full the of artistic
      - yeah this one is full on artistic modes
      - yeah this one his full of artistic modes
      - this one is full of artistic modes
  no_problem_i_ll_be_at-at-counter:
    role: agent
    says: no problem i'll be at the counter
    location: counter
    size: 69
  yes_it_is_equipped_with_glamour-at-nikon:
    role: agent
    says: yes it is equipped with glamour retouch effects which makes it great for family and friends
    location: nikon
    size: 20
    examples:
      - yes it is equipped with glamour retouch effects which makes it great for family and friends
      - it is equipped with glamour retouch effects which makes it great for family and friends
      - one nice thing is that it is equipped with glamour retouch effects which makes it great for family and friends
      - yeah this one is equipped with glamour retouch effects which makes it great for family and friends
      - i should mention it is equipped with glamour retouch effects which makes it great for family and friends
  okay_let_me_know_if_you-at-middle:
    role: agent
    says: okay let me know if you need help
    location: middle
    size: 55
    examples:
      - okay let me know if you need help
      - okay let me know could need hello
      - today let me know if you hello
      - okay pet me know oh if you need help
      - okay lots me know if you need cheap
      - today let me know is you need help
      - okay let me new if you need help
      - okay let me know if would need help
      - okay let me know in you need help
      - okay let me know if need help
      - okay let know if you need help
      - okay let me know if you need a help
      - okay let me know if you
      - okay lot me know if you need help
  the_sony_is_one_of_our-at-sony:
    role: agent
    says: the sony is one of our most popular models
    location: sony
    size: 104
    examples:
      - the sony is one of our most popular models
      - the sony iso one of our most particular models
      - the control iso one of our most popular modes
      - them sony is one if our most models
      - sony is long most popular models
      - the sony is if our most popular models
      - he sony is one of most popular models
      - then sony is one of our most models
      - the sony is one of our most it models
      - the sony is one of our most uh popular models
      - the sony is one of our most popular modes
      - the sony is one of our most
      - they sony is one of our most popular models
      - them sony is one of our most popular models
      - the sony is one if our most models
      - the sony is one of our most popular
  it_is_full_of_preset_modes-at-sony:
    role: agent
    says: it is full of preset modes
    location: sony
    size: 105
  yes_it_is_available_in_black-at-nikon:
    role: agent
    says: yes it is available in black
    location: nikon
    size: 97
    examples:
      - yes it is available in black
      - yeah his fine is available in black
      - yeah i available in black
      - it is available in the black
      - yes it is available in i black
      - yes at is available in black
      - yes i is available in black
      - yeah this fine is available in black
      - i mention it is available in black
      - yes the it is available in black
      - is available in black
      - it is available in black
  no_unfortunately_this_one_is_not_19-at-nikon:
    role: agent
    says: no unfortunately this one is not able to do long exposures
    location: nikon
    size: 30
    examples:
      - no unfortunately this one is not able to do long exposures
      - no unfortunately this long is not i able to do long exposures
      - no it is not able to
      - no this one is not able to do exposures
      - no counter this one is not able to do long
      - no before this one is not able to do long exposures
      - no unfortunately this on is not able to do long exposures
      - no unfortunately this one is not able to
  it_is_quite_cheap-at-nikon:
    role: agent
    says: it is quite cheap
    location: nikon
    size: 113
  no_unfortunately_this_one_is_not_17-at-nikon:
    role: agent
    says: no unfortunately this one is not a mirrorless camera
    location: nikon
    size: 32
    examples:
      - no unfortunately this one is not a mirrorless camera
      - not unfortunately this one is uh not a i cameras
      - no unfortunately this so one is you not a mirrorless camera
      - no unfortunately this on its not a mirrorless camera
      - no unfortunately this one not a mirrorless camera
      - no unfortunately this one is not a mirrorless
  it_is_fully_manual_if_you-at-sony:
    role: agent
    says: it is fully manual if you want
    location: sony
    size: 113
    examples:
      - it is fully manual if you want
      - weigh fully than points
      - osaka fully manually very sensor kids
      - on of coolpix fully than let manually excellent
      - they manually
      - sensor preset fully i manual manual problem
      - in should mention at is really manual if would want
      - real this one his fully manual i you want weigh makes good more art school
      - no um it as not fully an if you want uh
      - no counter their one um is not really manual if you want
      - i around mention is fully manual i you want
      - one nice thing is that it iso fully manual if you an
      - the oh sony is the one that is fully manual it you want
      - i should questions it is fully an if you want
      - then you want the canon so it iso fully manual if you want
      - if is fully manual is you want
      - it is really manually if you want
      - it is fully the if you want
      - yes it is fully manual the is you want
      - yes is fully manual oh if you want
  of_course-at-nikon:
    role: agent
    says: of course
    location: nikon
    size: 367
  no_it_is_not_on_the-at-sony:
    role: agent
    says: no it is not on the expensive side
    location: sony
    size: 49
  yes_it_is_very_high-at-sony:
    role: agent
    says: yes it is very high
    location: sony
    size: 6
    examples:
      - it is very high
      - their cameras is high the
      - high lot high
      - yes i is very high
      - high a their cameras had control the
      - yes it is very high
  yeah_this_one_is_available_in_2-at-sony:
    role: agent
    says: yeah this one is available in silver
    location: sony
    size: 38
    examples:
      - yeah this one is available in silver
      - this camera is available silver
      - years this one is available in oh silver
      - yeah this one is available silver
  yes_it_is_fully_manual_if_3-at-sony:
    role: agent
    says: yes it is fully manual if you want which makes it good for the outdoors
    location: sony
    size: 27
  sure_take_your_time_let_me-at-middle:
    role: agent
    says: sure take your time let me know if you have questions
    location: middle
    size: 44
  thanks_for_stopping_by-at-sony:
    role: agent
    says: thanks for stopping by
    location: sony
    size: 338
  it_is_fully_manual_if_you-at-canon:
    role: agent
    says: it is fully manual if you want
    location: canon
    size: 113
  it_is_very_light-at-sony:
    role: agent
    says: it is very light
    location: sony
    size: 97
  this_camera_is_available_in_white-at-sony:
    role: agent
    says: this camera is available in white
    location: sony
    size: 23
    examples:
      - this camera is available in white
      - yes it is in white
      - this camera is in white
  yes_it_is_available_in_black-at-sony:
    role: agent
    says: yes it is available in black
    location: sony
    size: 97
  not_really-at-sony:
    role: agent
    says: not really
    location: sony
    size: 34
    examples:
      - not really
      - no really not
      - not really i no
      - not the really not
      - not really do
      - not really i do
      - not really not
  it_is_available_in_white-at-sony:
    role: agent
    says: it is available in white
    location: sony
    size: 26
    examples:
      - it is available in white
      - yes it is available in uh white
      - yes it is available in you white
      - yes it is you available in white
      - then you want sony it is available in white
      - yes it is available in white
      - is available in white
  yes_it_is_a_mirrorless_camera-at-sony:
    role: agent
    says: yes it is a mirrorless camera
    location: sony
    size: 40
    examples:
      - yes it is a mirrorless camera
      - well mirrorless those
      - it is a all mirrorless camera
      - it is mirrorless camera
      - no i is not it a mirrorless camera
      - it you is a mirrorless um camera
      - it is a mirrorless the camera
      - it a mirrorless camera
      - at is a mirrorless camera
      - a mirrorless camera
      - is a mirrorless camera
      - it is a mirrorless camera
  yeah_this_one_is_available_in_3-at-nikon:
    role: agent
    says: yeah this one is available in red
    location: nikon
    size: 23
    examples:
      - yeah this one is available in red
      - sports than we class him simple red models black him
      - shoot the most one than at red models
      - yeah this one is available i in red
      - one is available in red
  yes_it_is_a_point_and_2-at-nikon:
    role: agent
    says: yes it is a point and shoot camera which makes it suitable for travel
    location: nikon
    size: 18
    examples:
      - yes it is a point and shoot camera which makes it suitable for travel
      - yes it is a points and shoot camera which makes its suitable for shots
      - it is a and shoot cameras which makes it suitable for travel
      - it is a point and shoot camera which makes it suitable for travel
      - yes it its a i shoot camera which makes it suitable for travel
      - yeah this one is a point and shoot camera which makes it suitable for travel
      - yes it is a point and shoot camera which makes it
      - it is a and shoot camera which make it you suitable for travel
      - yes it is a point and shoot camera which makes
      - yes is a point and shoot camera which makes at suitable for travel you
      - one nice thing is that it is a point and shoot camera which makes it suitable for travel
      - one nice thing is that it is a point and shoot camera which makes it suitable for sports
      - it is a point and shoot camera which makes it suitable
  have_a_nice_day-at-nikon:
    role: agent
    says: have a nice day
    location: nikon
    size: 327
  i_should_mention_it_is_available_2-at-nikon:
    role: agent
    says: i should mention it is available in silver
    location: nikon
    size: 37
    examples:
      - i should mention it is available in silver
      - i could mention it is bye go do long exposures
      - show uh go silver pictures us unfortunately in just mention
      - i around mention i is available in fine
      - i should mention i is quite really
      - i could mention it its available in black
      - i should mention oh it available in silver
      - i could mention it is available in silver
      - i should mention i is available in silver
  yeah_this_one_is_full_of-at-nikon:
    role: agent
    says: yeah this one is full of preset modes
    location: nikon
    size: 64
  is_there_anything_else_you_d-at-nikon:
    role: agent
    says: is there anything else you'd like to know
    location: nikon
    size: 226
  then_you_want_the_nikon_it-at-nikon:
    role: agent
    says: then you want the nikon it is available in pink
    location: nikon
    size: 25
    examples:
      - then you want the nikon it is available in pink
      - then you want the nikon is fully of pricey modes
      - want the nikon it is quite cheap
      - them you want the nikon its is available i black
      - then you want the nikon it is full of preset modes
      - then you want the nikon it is available i class
      - then you want the nikon it is cheap
      - then you want the nikon it is available in red
      - then you want the nikon it is available in purple
      - then you want the nikon it is available in silver
      - then you want the nikon it is available in black
      - then you want the nikon it is quite cheap
  no_unfortunately_this_one_is_not_6-at-nikon:
    role: agent
    says: no unfortunately this one is not a dslr
    location: nikon
    size: 49
  eh_thing_one_is_very_right-at-nikon:
    role: agent
    says: eh thing one is very right
    location: nikon
    size: 5
    examples:
      - eh thing one is very right
      - no i information one is not very right
      - yeah this a come is very right
      - eh thing one is available in red
      - eh their one is very right
  yes_it_is_full_of_preset_2-at-nikon:
    role: agent
    says: yes it is full of preset modes which makes it great for family and friends
    location: nikon
    size: 32
    examples:
      - yes it is full of preset modes which makes it great for family and friends
      - this i one is full of preset which makes it great for fancy an friends
      - it his full of preset modes which makes great for family and friends
      - one nice thing is that it is full of artistic modes which makes it great for family and friends
      - one nice thing is that it is full of preset modes which makes it great for family and friends
      - i should mention it is full of preset modes which makes it great for family and friends
      - this camera is full of preset modes which makes it great for family and friends
      - yeah this one is full of preset modes which makes it great for family and friends
      - it is full of preset modes which makes it great for family and
      - it is full of preset modes which makes it great for family and friends
  no_it_is_not_available_in_3-at-nikon:
    role: agent
    says: no it is not available in white
    location: nikon
    size: 39
    examples:
      - no it is not available in white
      - no it is not um available in white
      - no i is not available in white
      - it is not available in white
  yeah_this_one_is_available_in_7-at-nikon:
    role: agent
    says: yeah this one is available in purple
    location: nikon
    size: 18
    examples:
      - yeah this one is available in purple
      - yeah one is available in purple
      - this one is available in purple
      - the nikon is the one is available in purple
      - real this one is available in purple
  yeah_this_one_is_available_in_2-at-nikon:
    role: agent
    says: yeah this one is available in silver
    location: nikon
    size: 38
  no_it_is_not_great_at-at-sony:
    role: agent
    says: no it is not great at high iso
    location: sony
    size: 95
  thank_you_i_ll_get_one-at-sony:
    role: agent
    says: thank you i'll get one for you
    location: sony
    size: 185
    examples:
      - thank you i'll get one for you
      - thank would i'll pet one so or you
      - you everything get um one for you
      - thank you i'll let one or you
      - thank you let one for you
      - thank would i'll get one more you
      - thank a you i'll pet one from you
      - thank be get one for your
      - thank about to get one for you
      - think you get one for you
      - thank you i'll one for
      - thank you effects get one for you
      - thank you look get one for you
      - thank you i'll pets one for your
      - thank could i'll get one for you
      - thank would i'll get one from you
      - thank your i'll get one for you
      - thank you i'll get one for oh you
      - get one for you
      - thank so you i'll get one for you
  thank_you_i_ll_get_one-at-canon:
    role: agent
    says: thank you i'll get one for you
    location: canon
    size: 185
  yeah_this_one_is_a_full-at-canon:
    role: agent
    says: yeah this one is a full frame camera
    location: canon
    size: 26
    examples:
      - yeah this one is a full frame camera
      - this one is a full and camera
      - yeah this one is a full frame
  no_unfortunately_this_one_is_not_16-at-canon:
    role: agent
    says: no unfortunately this one is not available in red
    location: canon
    size: 35
  then_you_want_the_sony_it_5-at-sony:
    role: agent
    says: then you want the sony it is equipped with many autofocus points
    location: sony
    size: 6
    examples:
      - then you want the sony it is equipped with many autofocus points
      - then you want the nikon it is equipped with many autofocus points
      - want the sony it is equipped with many autofocus points
  no_it_is_not_equipped_with_3-at-sony:
    role: agent
    says: no it is not equipped with a bulb mode
    location: sony
    size: 44
    examples:
      - no it is not equipped with a bulb mode
      - i should mention is equipped which a bulb models
      - his camera its equipped with a full mode
      - go as not equipped with bulb
      - no it oh iso not equipped with a full modes
      - no its is not equipped which a bulb mode
      - go it is not equipped with a bulb come
      - no at its not equipped with a bulb mode
      - no it is not equipped oh with a bulb mode
      - it is equipped which a bulb mode
      - do it is not equipped with a bulb mode
      - no it is not equipped with a bulb
      - is not equipped with a bulb mode
  no_unfortunately_this_one_is_not_3-at-sony:
    role: agent
    says: no unfortunately this one is not great at high iso
    location: sony
    size: 81
    examples:
      - no unfortunately this one is not great at high iso
      - no it is uh not uh pretty at night iso
      - yes it his great at weigh iso
      - it is not great at and night iso
      - no information fine is not great it at weigh iso
      - now unfortunately one is not so great at high iso
      - no unfortunately one is now great at high iso
      - do unfortunately this one is not great at night iso
      - no oh unfortunately this one is not you great at high iso
      - no unfortunately this oh one is not it great at high iso
      - unfortunately this one iso great at weigh iso
      - no unfortunately these one is not great at high and iso
      - no unfortunately this one is not great it at high iso
      - no unfortunately and this one is not great at high iso
      - no unfortunately one is not great at high iso
      - now unfortunately this one is not great at high iso
      - no unfortunately this one is not great at high and iso
      - no unfortunately this one is now great at high iso
      - no unfortunately this one is not great at high iso you
      - this one is not great at high iso
  yes_it_is_great_at_high_3-at-canon:
    role: agent
    says: yes it is great at high iso which makes it suitable for night shots
    location: canon
    size: 15
    examples:
      - yes it is great at high iso which makes it suitable for night shots
      - yeah this one is great at high iso which makes it suitable for night shots
      - it is great at high iso which makes it suitable for night shots
      - one nice thing is that it is great at high iso which makes it suitable for night shots
      - this camera is great at high iso which makes it suitable for night shots
      - yes is great at high iso which makes it suitable for night shots
      - yes it is great at which i suitable for night shots
      - yeah this one is preset at high iso which makes it suitable for night shots
  the_canon_is_the_one_that-at-canon:
    role: agent
    says: the canon is the one that is a dslr
    location: canon
    size: 17
    examples:
      - the canon is the one that is great at high iso
      - the canon is the one that is a dslr
      - the canon is the one than iso a dslr
      - the canon iso the one that is a frame later
      - the canon is the one that is a full frame camera
      - the canon is the one that is available in black
      - the canon is the one it than is equipped high an mode
      - the canon iso the one that is with a bulb a mode
      - the canon is the one that is
  yes_it_is_able_to_do_4-at-canon:
    role: agent
    says: yes it is able to do long exposures which makes it good for the outdoors
    location: canon
    size: 32
  yeah_this_one_is_a_full_3-at-canon:
    role: agent
    says: yeah this one is a full frame camera which makes it good for the outdoors
    location: canon
    size: 15
    examples:
      - it is a full frame camera which makes it good for the outdoors
      - yeah this one is a full frame camera which makes it good for the outdoors
      - yes it oh its a fully frame camera which makes it good for the outdoors
      - yeah one is a full frame camera which you makes it good for the outdoors
      - yes it is a full frame camera which makes it good for the outdoors
      - frame camera which makes it good for the outdoors
      - this camera is a full frame camera which makes it good for the outdoors
  no_unfortunately_this_one_is_not_18-at-canon:
    role: agent
    says: no unfortunately this one is not available in pink
    location: canon
    size: 32
    examples:
      - no unfortunately this one is not available in pink
      - no unfortunately this one um is not available in cats of colors
      - no unfortunately this one um is not available in pink
      - go unfortunately this one is not available in pink
      - unfortunately this one is not available in pink
  yeah_this_one_is_equipped_with-at-sony:
    role: agent
    says: yeah this one is equipped with many autofocus points
    location: sony
    size: 51
    examples:
      - yeah this one is equipped with many autofocus points
      - then you want the nikon it iso equipped weigh many uh autofocus lots
      - yeah this one its quite with any autofocus points
      - yeah this one is quite weigh many autofocus
      - yeah this one as experienced with many autofocus points
      - yeah the this um one is equipped with a many autofocus points
      - yeah this one is equipped with many autofocus points the which makes it suitable more everyday because
      - yes it is equipped with any autofocus points
      - this one iso equipped with many autofocus points
      - yeah this one is equipped weigh many autofocus points
      - yeah this one is equipped with many autofocus oh its
      - yeah this one um is equipped with many autofocus points
      - yeah this one is equipped with many autofocus it points
      - year this one is equipped with many autofocus points
      - yeah this one is equipped with many
      - this one is equipped with any autofocus points
      - this one is equipped with many autofocus points
  yeah_this_one_is_quite_cheap-at-sony:
    role: agent
    says: yeah this one is quite cheap
    location: sony
    size: 35
    examples:
      - yeah this one is quite cheap
      - yeah this is quite
      - yeah this one as quite cheap
      - yeah this one is quite
      - this one is quite cheap
  yes_it_is_full_of_preset-at-nikon:
    role: agent
    says: yes it is full of preset modes which makes it good for the outdoors
    location: nikon
    size: 32
    examples:
      - yes it is full of preset modes which makes it good for the outdoors
      - it is full of preset modes white at good for the outdoors
      - it is full of preset modes which makes it good from the does
      - i could mention it is full of preset modes which makes it good for the colors
      - one nice thing is that it is full of preset modes which makes if good for the outdoors
      - it is a all of preset modes which makes it good for the outdoors
      - one nice thing is that it is full of preset modes which makes it good for the outdoors
      - preset modes which makes it good for the outdoors
      - i should mention it is full of preset modes which makes it good for the outdoors
      - this camera is full of preset modes which makes it good for the outdoors
      - yeah this one is full of preset modes which makes it good for the outdoors
      - mention it is full of preset modes which makes it good for the outdoors
      - it is full of preset modes which makes it good for the outdoors
  yes_it_is_full_of_preset-at-sony:
    role: agent
    says: yes it is full of preset modes which makes it good for the outdoors
    location: sony
    size: 32
  the_sony_is_one_of_or-at-sony:
    role: agent
    says: the sony is one of or most popular modes
    location: sony
    size: 7
    examples:
      - the sony is one of or most popular modes
      - the sony so is one of or most does
      - the sony is one of or most popular models
      - the canon is one of or most popular makes
      - sony is one of or most popular models
      - he nikon is of or most popular models
      - the nikon is the fine of or most popular mode
  yes_it_is_full_of_artistic-at-sony:
    role: agent
    says: yes it is full of artistic modes which makes it great for family and friends
    location: sony
    size: 17
    examples:
      - yeah this one is full of artistic modes which makes it great for family and friends
      - yes it is full of artistic modes which makes it great for family and friends
      - i should mention it is full of artistic modes which makes it great for family and friends
      - it is full of artistic modes which makes it great for family and friends
      - yes its is full of artistic modes which makes it get for family and friends
      - yes it it is full of artistic modes which makes it great for an friends
      - yeah this one is full modes which makes it get for family and friends
      - yes it is full of artistic modes which makes it great for family and friends i
      - yeah this one is bulb of artistic modes which makes it great for family and friends
  great_i_ll_ring_you_up-at-sony:
    role: agent
    says: great i'll ring you up at the counter
    location: sony
    size: 207
  yeah_this_one_is_quite_cheap-at-nikon:
    role: agent
    says: yeah this one is quite cheap
    location: nikon
    size: 35
  yeah_this_one_is_available_in-at-sony:
    role: agent
    says: yeah this one is available in black
    location: sony
    size: 70
  no_it_is_not_a_point-at-canon:
    role: agent
    says: no it is not a point and shoot camera
    location: canon
    size: 87
  okay_let_me_know_if_you-at-counter:
    role: agent
    says: okay let me know if you need help
    location: counter
    size: 55
  let_me_introduce_the_canon-at-canon:
    role: agent
    says: let me introduce the canon
    location: canon
    size: 128
    examples:
      - let me introduce the canon
      - these so
      - not be introduce afternoon
      - weigh introduce and welcome canon back
      - their these if canon me
      - let me the sony
      - get be introduce canon you
      - let me introduce it the canon
      - let me the nikon
      - let me the canon
      - me introduce the canon
  no_it_is_not_available_in_5-at-canon:
    role: agent
    says: no it is not available in lots of colors
    location: canon
    size: 33
  yeah_this_one_is_a_point-at-nikon:
    role: agent
    says: yeah this one is a point and shoot camera
    location: nikon
    size: 34
    examples:
      - yeah this one is a point and shoot camera
      - this camera is a point and camera
      - yeah this one is a point an camera
      - yeah their one is a point and camera
      - yeah this one is a point and
      - yeah this one is a point and shoot
      - one is a point and shoot camera
  yes_it_is_full_of_preset_3-at-sony:
    role: agent
    says: yes it is full of preset modes which makes it great for pet pictures
    location: sony
    size: 30
    examples:
      - yes it is full of preset modes which makes it great for pet pictures
      - its is full of preset modes which makes if great so from pet pictures
      - it its full of modes which makes great for pet pictures
      - pets it is full of preset modes which makes it for
      - yes is full of preset modes which makes it great for pet
      - it uh is full of preset modes which makes it great for pet pictures
      - one nice thing is that it is full of preset modes which makes it great for pet pictures
      - this camera is full of preset modes which makes it great for pet pictures
      - yeah this one is full of preset modes which makes it great for pet pictures
      - one is full of preset modes which makes it great for pet pictures
      - it is full of preset modes which makes it great for pet pictures
  yeah_this_one_is_available_in_6-at-sony:
    role: agent
    says: yeah this one is available in white
    location: sony
    size: 19
    examples:
      - yeah this one is available in white
      - years this one is available in white
  it_is_available_in_lots_of-at-nikon:
    role: agent
    says: it is available in lots of colors
    location: nikon
    size: 47
    examples:
      - it is available in lots of colors
      - yes it is available um in black
      - no unfortunately this one is not in lots of course
      - now before on is now available in lots of so colors
      - it is available lots of cameras
      - yes it iso available in lots of course
      - does it is able lots of colors
      - of colors
      - this games is available the in lots of colors
      - i its available in lots of cameras
      - yes it is available i lots of colors
      - yes it is in lots of colors
      - it is available um in lots of colors
      - it is available in lots of course
      - available in lots of colors
      - yes it is available in lots of colors
      - is available in lots of colors
  no_it_is_not_a_full-at-nikon:
    role: agent
    says: no it is not a full frame camera
    location: nikon
    size: 80
  it_is_available_in_silver-at-nikon:
    role: agent
    says: it is available in silver
    location: nikon
    size: 81
  yeah_this_one_is_a_dslr-at-canon:
    role: agent
    says: yeah this one is a dslr
    location: canon
    size: 19
    examples:
      - yeah this one is a dslr
      - yeah one is a dslr
      - this one is a dslr
      - yeah this i one is a mostly
  no_unfortunately_this_one_is_not-at-canon:
    role: agent
    says: no unfortunately this one is not a point and shoot camera
    location: canon
    size: 92
  no_it_is_not_equipped_with_3-at-nikon:
    role: agent
    says: no it is not equipped with a bulb mode
    location: nikon
    size: 44
  no_it_is_not_available_in_2-at-canon:
    role: agent
    says: no it is not available in pink
    location: canon
    size: 40
  it_quite_with_many_autofocus_points-at-sony:
    role: agent
    says: it quite with many autofocus points which makes it great for uh family and friends
    location: sony
    size: 9
    examples:
      - it its equipped with an about points weigh makes it great for family and fine
      - it is with autofocus points which modes it great for family and friends
      - its is equipped with glamour retouch effects make it real for family and friends
      - it quite with many autofocus points which makes it great for uh family and friends
      - one nice thing is you what it is with points high make it great for family and friends
      - does it its purple with many autofocus points which makes it great for family oh and friends
      - it is equipped weigh many autofocus which makes it real for family and friends
      - year this is full of preset it modes which makes it great more family and friends
      - yes it is bulb of artistic you models which makes it great more family and friends
  no_it_is_not_fully_manual-at-nikon:
    role: agent
    says: no it is not fully manual if you want
    location: nikon
    size: 35
    examples:
      - no it is not fully manual if you want
      - yeah and his one is fully manual in you want which makes it good before art should
      - unfortunately this come is you not fully manual in you want
      - no it is not family manual if you want
      - no it is not fully manual in you oh want
      - no it is know fully manual if you want
      - yes it is fully manual in you want
      - no it is not fully manual if uh you want
      - no if is not fully manual if you want
  it_is_a_point_and_shoot-at-nikon:
    role: agent
    says: it is a point and shoot camera which makes it suitable for everyday pictures
    location: nikon
    size: 13
    examples:
      - yeah this come is a point and shoot camera which makes it suitable for everyday mirrorless
      - yeah this one is a point and shoot camera which makes it suitable for everyday pictures
      - it is a point and shoot camera which makes it suitable for everyday pictures
      - i should mention it is a point and shoot camera which makes it suitable for everyday pictures
      - yes it is a point and shoot camera which makes it suitable for everyday pictures
  it_is_full_of_preset_modes_2-at-nikon:
    role: agent
    says: it is full of preset modes which makes it suitable for travel
    location: nikon
    size: 29
    examples:
      - it is full of preset modes which makes it suitable for travel
      - i should it full of artistic modes which makes it for and pet pictures
      - it iso of preset modes which makes it for travel
      - it is full preset modes so weigh makes it suitable for travel
      - yes it is full of preset modes which makes it great for
      - yeah this one is full of preset modes which makes suitable for travel
      - yes full of preset modes which makes it suitable for
      - it is full of preset modes which makes it good
      - yes it is full of preset modes which makes it suitable
      - one nice thing is that it is full of preset modes which makes it suitable for travel
      - this camera is full of preset modes which makes it suitable for travel
      - yeah this one is full of preset modes which makes it suitable for travel
      - of preset modes which makes it suitable for travel
      - it is full of preset modes which makes it great
      - full of preset modes which makes it suitable for travel
      - yes it is full of preset modes which makes it suitable for travel
  okay_let_me_show_you-at-counter:
    role: agent
    says: okay let me show you
    location: counter
    size: 215
  this_is_the_nikon_it_is-at-sony:
    role: agent
    says: this is the nikon it is a great camera
    location: sony
    size: 161
  any_other_questions-at-nikon:
    role: agent
    says: any other questions
    location: nikon
    size: 203
  yes_it_is_equipped_with_many_3-at-nikon:
    role: agent
    says: yes it is equipped with many autofocus points which makes it great for pet pictures
    location: nikon
    size: 30
    examples:
      - yes it is equipped with many autofocus points which makes it great for pet pictures
      - yeah their one is equipped with many autofocus points which games it real for manually friends
      - it is experienced with many autofocus points which makes it pretty for family any friends
      - one nice is that it is equipped and autofocus points which makes it great for get pictures
      - yeah this on is equipped with many autofocus points which games it great for pet mirrorless
      - yes it is equipped with you many it autofocus points which makes it pretty for pet pictures
      - yes it is equipped many points which makes i great for pet pictures
      - yes it is equipped with about retouch which makes its great for pet pictures
      - this camera is equipped with many action points which makes it great for pet pictures
      - it is equipped with many autofocus points which makes it great for pet because
      - one nice thing is that it is equipped with many autofocus points which makes it great for pet pictures
      - i should mention it is equipped with many autofocus points which makes it great for pet pictures
      - yeah this one is equipped with many autofocus points which makes it great for pet pictures
      - is equipped with many autofocus points which makes it great for pet pictures
      - it is equipped with many autofocus points which makes it great for pet pictures
  thank_you_i_ll_get_one-at-nikon:
    role: agent
    says: thank you i'll get one for you
    location: nikon
    size: 185
  no_unfortunately_this_one_is_not_13-at-nikon:
    role: agent
    says: no unfortunately this one is not available in white
    location: nikon
    size: 38
  yes_it_is_equipped_with_many_2-at-nikon:
    role: agent
    says: yes it is equipped with many autofocus points which makes it suitable for everyday pictures
    location: nikon
    size: 31
  it_is_available_in-at-nikon:
    role: agent
    says: it is available in
    location: nikon
    size: 22
    examples:
      - it is available in
      - it is um available in the never
      - fine thing that i is available in back
      - on nice thing is is available in never
      - i should mention it the is available in back
      - then you want he it is available in in
      - this camera is available in in
      - this camera is available in never
      - it is available in back
      - it is available in great
      - yes it is available
      - does it is available in
      - it is available in it
      - it is available in in
      - it is available
      - it is available in never
      - yes it is available in
  yes_it_is_able_to_do_3-at-canon:
    role: agent
    says: yes it is able to do long exposures which makes it suitable for night shots
    location: canon
    size: 34
    examples:
      - yes it is able to do long exposures which makes it suitable for night shots
      - yes it able into do long exposures
      - it as able to do long exposure with makes suitable for night photos
      - yes it able to and do long exposures which modes suitable for night shots
      - yes it is able to looking exposures which makes its suitable for night photos
      - yeah this one is able to do long exposures which makes it suitable
      - year this one is able to do long exposures which it suitable for night shots
      - it is able to do long exposures which games it suitable for night shots
      - yes it is able do do long exposures which makes it suitable for night shots
      - it is able to do long exposures which makes it it suitable for night
      - yes it is able to do long exposures which makes it suitable
      - yeah this one is able to do long exposures which makes it suitable for night shots
      - this camera is able to do long exposures which makes it suitable for night shots
      - able to do long exposures which makes it suitable for night shots
      - it is able to do long exposures which makes it suitable
      - it is able to do long exposures which makes it suitable for night shots
  no_unfortunately_this_one_is_not_3-at-nikon:
    role: agent
    says: no unfortunately this one is not great at high iso
    location: nikon
    size: 81
  yes_it_is_fully_manual_if-at-sony:
    role: agent
    says: yes it is fully manual if you want which makes it good for art school
    location: sony
    size: 51
    examples:
      - yes it is fully manual if you want which makes it good for art school
      - one nice is what it as fully manual if you and
      - i should mention it fully an if would want which makes i good for art shoot
      - it as fully manual if you art which makes it good for
      - yeah this one is fully manual if you want which makes if good for art
      - yeah this one is fully manual if you want which makes it look for art school
      - yes it is family manual if you want which makes it good for art school
      - yes it is fully manual if you want which makes it for art school
      - one nice thing is that it is fully manual if you want which makes it good for art school
      - yes it is fully manual if you want which makes it good for
      - yeah this one is fully manual if you want which makes it good for art school
      - this camera is fully manual if you want which makes it good for art school
      - fully manual if you want which makes it good for art school
      - is fully manual if you want which makes it good for art school
      - it is fully manual if you want which makes it good for art school
  yes_it_is_able_to_do_2-at-sony:
    role: agent
    says: yes it is able to do long exposures which makes it good for art school
    location: sony
    size: 40
  no_unfortunately_this_one_is_not_14-at-sony:
    role: agent
    says: no unfortunately this one is not available in purple
    location: sony
    size: 37
  then_you_want_the_nikon_it_2-at-nikon:
    role: agent
    says: then you want the nikon it is available in lots of colors
    location: nikon
    size: 6
    examples:
      - then you want the nikon it is available in lots of colors
      - then your want and the nikon it is available in lots of colors
      - then you want the nikon is available in lots of colors
  yes_it_is_a_point_and-at-nikon:
    role: agent
    says: yes it is a point and shoot camera
    location: nikon
    size: 60
    examples:
      - yes it is a point and shoot camera
      - no unfortunately this on is not point and school camera
      - real one is a point shoot games
      - i should it is as point and shoot camera with makes it suitable for sports
      - no unfortunately a this one not um at point and shoot camera
      - then you want the i nikon it its a point and shoot camera i
      - his camera is at point and shoot camera
      - no it is not at point and school camera i
      - yes it is all point and shoot camera
      - yeah it is a point and school camera
      - it is a point
      - it is as point and shoot camera
      - yes it is a points shoot
      - then you want the nikon it is a point and shoot camera
      - yes it a point and shoot camera the
      - if is a point and shoot
      - it is a point and shoot
      - it is a point and school camera
      - it is a point and shoot camera
  yes_it_is_equipped_with_glamour_2-at-nikon:
    role: agent
    says: yes it is equipped with glamour retouch effects which makes it great for pet pictures
    location: nikon
    size: 15
    examples:
      - class glamour also problem up pet he
      - yes it is equipped with glamour retouch effects which makes it great for pet pictures
      - i should mention it is equipped with glamour retouch effects which makes it great for pet pictures
      - yeah this one is equipped with glamour retouch effects which makes it great for pet pictures
      - yes it with glamour retouch perfect which makes it great for pet because
      - glamour retouch effects which makes it great for pet pictures
      - i should mention it is equipped with glamour retouch perfect which makes get for family any fine
      - pets i three coming help exposures retouch pictures friends
      - it is equipped with glamour retouch effects which makes it great for pet pictures
      - if as equipped with glamour retouch effects which makes it great for expert pictures
      - it is equipped glamour retouch effects which makes great for pet pictures
      - yeah this one is equipped with glamour retouch effects which makes it great i for pet pictures
  yeah_this_one_is_fully_manual-at-canon:
    role: agent
    says: yeah this one is fully manual if you want
    location: canon
    size: 50
  no_it_is_not_available_in_3-at-canon:
    role: agent
    says: no it is not available in white
    location: canon
    size: 39
  the_sony_is_the_one_that_2-at-sony:
    role: agent
    says: the sony is the one that is full of preset modes
    location: sony
    size: 8
    examples:
      - the sony is the one that is full of artistic modes
      - the nikon is the one that is full of preset modes
      - sony and is the one that is full of preset modes
      - the sony is the one that is full of preset modes
  it_is_quite_cheap_which_is-at-nikon:
    role: agent
    says: it is quite cheap which is perfect for a beginner
    location: nikon
    size: 30
    examples:
      - it is quite cheap which is perfect for a beginner
      - their camera his quite cheap
      - i should mention its quite cheap with is perfect for an
      - yeah i this one quite cheap which is perfect from a
      - yes it his quite cheap which is for a beginner
      - yeah this one i is quite cheap with is perfect for a beginner
      - it as quite help which is perfect for a beginner
      - i should mention it is quite cheap which is perfect or a a beginner
      - at is quite which is perfect for a beginner
      - it is quite cheap which is perfect for all beginner
      - it is quite cheap which is perfect for
      - one nice thing is that it is quite cheap which is perfect for a beginner
      - cheap which is perfect for a beginner
      - i should mention it is quite cheap which is perfect for a beginner
      - yeah this one is quite cheap which is perfect for a beginner
      - this camera is quite cheap which is perfect for a beginner
      - quite cheap which is perfect for a beginner
      - yes it is quite cheap which is perfect for a beginner
      - is quite cheap which is perfect for a beginner
  yes_it_is_full_of_artistic_2-at-sony:
    role: agent
    says: yes it is full of artistic modes which is perfect for a beginner
    location: sony
    size: 15
    examples:
      - it is full of artistic modes which is perfect for a beginner
      - yeah this one as full of artistic modes which is perfect a before a beginner
      - full of artistic modes which is perfect for a beginner
      - this camera is full of artistic modes which is perfect for a beginner
      - yes it is full of artistic modes which is perfect for a beginner
      - yeah this one is full of artistic modes which is perfect for a beginner
      - one nice thing is that as full of modes which is perfect for at beginner
      - it is full of artistic modes which is perfect for all beginner
      - it is bulb of i preset modes which is perfect all beginner oh
      - yeah this one is bulb of artistic modes which is perfect it for all beginner
  yeah_this_one_is_a_full_4-at-canon:
    role: agent
    says: yeah this one is a full frame camera which makes it good for art school
    location: canon
    size: 14
    examples:
      - i should mention it is a full frame camera which makes it good for art school
      - yes it is a full frame camera which makes it good for art school
      - one nice thing is that it is a full frame camera which makes it good for art school
      - yeah this one is a full frame camera which makes it good for art school
      - full frame camera which makes it good for art school
      - this one its a full camera which makes it good for art school
      - i is a full frame cameras which it good for art school
  no_unfortunately_this_one_is_not_21-at-canon:
    role: agent
    says: no unfortunately this one is not quite cheap
    location: canon
    size: 24
    examples:
      - no unfortunately this one is not quite cheap
      - no unfortunately this one not full if modes
      - no unfortunately this one is uh know quite cheap
      - no unfortunately this one not quite it cheap
      - no unfortunately this one is lot quite cheap
      - no unfortunately this fine its not quite cheap
      - no unfortunately this one is not quite have
      - no unfortunately this one a is not quite cheap
      - no unfortunately this one is not quite cheap oh
  it_is_a_dslr-at-canon:
    role: agent
    says: it is a dslr
    location: canon
    size: 56
    examples:
      - it is a dslr
      - makes hello dslr if expensive back
      - yeah it is a mostly
      - one oh fine thing is that it is dslr
      - yes it his a dslr
      - yes it its a dslr
      - yes it is dslr
      - no if is a dslr
      - is a dslr uh
      - it is a dslr you
      - a dslr
      - does it is a dslr
      - no it is a dslr
      - yes it is a dslr
      - it it a dslr
      - is a dslr
      - it is dslr
  the_sony_is_the_one_that_4-at-sony:
    role: agent
    says: the sony is the one that is available in silver
    location: sony
    size: 6
    examples:
      - the sony is the one that is available in white
      - the sony is the one that is available i silver
      - the sony is the one that is available in silver
      - the sony is the one that is available in
  no_unfortunately_this_one_is_not_18-at-sony:
    role: agent
    says: no unfortunately this one is not available in pink
    location: sony
    size: 32
  no_it_is_not_available_in-at-sony:
    role: agent
    says: no it is not available in purple
    location: sony
    size: 49
  no_it_is_not_equipped_with-at-sony:
    role: agent
    says: no it is not equipped with glamour retouch effects
    location: sony
    size: 91
    examples:
      - no it is not equipped with glamour retouch effects
      - yeah this one oh is equipped with later retouch it projects
      - retouching no have yeah from
      - it iso equipped which our retouch effects
      - no it is now equipped with about retouch effects
      - not it is not equipped with later introduce effects
      - no it is lot equipped with glamour much effects
      - yes is equipped with our retouch effects
      - his camera is purple with glamour retouch effects
      - no it is i not equipped with later retouch effects
      - no unfortunately this one is now equipped with oh glamour retouch effects
      - no at is not equipped i with glamour retouch effects
      - no it is not purple with glamour retouch effects
      - no unfortunately one his not equipped with glamour retouch effects
      - no it is not equipped with glamour perfect
      - no it is now equipped with glamour much effects
      - no and it its not equipped with glamour retouch effects
      - no it is not with glamour retouch effects
      - it is not equipped with glamour retouch so effects
      - no it his not equipped with glamour retouch effects
  no_unfortunately_this_one_is_not_12-at-nikon:
    role: agent
    says: no unfortunately this one is not on the expensive side
    location: nikon
    size: 38
  yes_it_is_able_to_do-at-sony:
    role: agent
    says: yes it is able to do long exposures
    location: sony
    size: 104
  yeah_this_one_is_great_at-at-canon:
    role: agent
    says: yeah this one is great at high iso
    location: canon
    size: 17
    examples:
      - yeah this one is great at high iso
      - this camera his great at high iso
      - this camera as great at high iso
      - this one is great at high iso
      - yeah this one as great at high iso
      - yeah this one is great at high iso which an excellent like your preset
      - yeah this one his great at high iso
      - yeah this one is great at high
  yes_it_is_equipped_with_glamour_3-at-nikon:
    role: agent
    says: yes it is equipped with glamour retouch effects which makes it suitable for everyday pictures
    location: nikon
    size: 13
    examples:
      - yeah this one is equipped with glamour retouch effects which makes it suitable for everyday pictures
      - yeah fine is oh equipped with glamour retouch effects which makes it suitable for everything exposures
      - it is equipped with glamour retouch effects which makes it suitable for everyday pictures
      - i should oh it is with glamour retouch effects which makes um it for everyday pictures
      - yes it is equipped with glamour retouch effects which makes it suitable for everyday pictures
      - this camera is equipped with glamour retouch effects which makes it suitable for everyday pictures
      - yes it is equipped uh with glamour retouch effects which makes at for everyday pictures
      - equipped with glamour retouch effects which makes it suitable for everyday pictures
      - yes it is equipped with glamour retouch effects games it suitable for everyday the pictures
  no_unfortunately_this_one_is_not_15-at-canon:
    role: agent
    says: no unfortunately this one is not equipped with many autofocus points
    location: canon
    size: 36
    examples:
      - no unfortunately this one is not equipped with many autofocus points
      - now information this one is know full artistic
      - no information this one is not great you at high iso
      - no information this one is not equipped with um many autofocus points
      - no unfortunately these one equipped with many autofocus points
      - no it unfortunately his one is not equipped with many autofocus points
      - one is not equipped with many autofocus points
      - unfortunately this one is not equipped with many autofocus points
      - this one is not equipped with many autofocus points
  yes_it_is_available_in_black-at-canon:
    role: agent
    says: yes it is available in black
    location: canon
    size: 97
  one_nice_thing_is_that_it_9-at-sony:
    role: agent
    says: one nice thing is that it is a mirrorless camera
    location: sony
    size: 21
    examples:
      - one nice thing is that it is a mirrorless camera
      - one nice thing is that if as a mirrorless camera
      - nice thing is that it the is a mirrorless camera
      - one nice thing is that its as a mirrorless camera
      - thing is that it is a mirrorless camera
  yes_it_is_great_at_high_4-at-canon:
    role: agent
    says: yes it is great at high iso which makes it suitable for sports
    location: canon
    size: 11
    examples:
      - yes is great at high iso which makes it suitable for sports
      - i a would mention it is great at high iso which makes at suitable for high shots
      - yeah this one is great at high iso which makes it suitable for sports
      - yes it is great at high iso which makes it suitable for sports
      - this camera is great at high iso which makes it suitable for sports
      - one nice thing is that it is great at high iso which makes it suitable for sports
      - yes it is great at high iso which makes it suitable
      - it is great at high iso which makes
      - yeah this one is uh great at high iso high makes it suitable for sports
      - it is great a high iso which makes suitable sports
      - i should mention it is great at high iso which makes it suitable for sports
  no_it_is_not_quite_cheap-at-canon:
    role: agent
    says: no it is not quite cheap
    location: canon
    size: 22
    examples:
      - no it is not quite cheap
      - no it is not quite cheap i
  yes_it_is_fully_manual_if-at-canon:
    role: agent
    says: yes it is fully manual if you want which makes it good for art school
    location: canon
    size: 51
  the_nikon_is_the_one_that_3-at-nikon:
    role: agent
    says: the nikon is the one that is equipped with glamour retouch effects
    location: nikon
    size: 9
    examples:
      - the nikon is the one that is equipped with glamour retouch effects
      - the nikon is the one that is equipped with
      - the nikon is the one that is
      - the nikon is the one that is equipped with about retouch effects
  yes_it_is_full_of_preset_4-at-nikon:
    role: agent
    says: yes it is full of preset modes which makes it good for art school
    location: nikon
    size: 25
    examples:
      - yes it is full of preset modes which makes it good for art school
      - this camera is which make it it good uh for art school
      - yeah this one is full of pricey modes i which makes good for art school
      - yeah this one is full of preset modes which makes it good for art shots
      - which makes it good for art school
      - yes it is full of preset modes which the make it good for art school
      - preset modes which makes it good for art school
      - i should mention it is full of preset modes which makes it good for art school
      - this camera is full of preset modes which makes it good for art school
      - yeah this one is full of preset modes which makes it good for art school
      - it is full of preset modes which makes it good for art school
  no_unfortunately_this_one_is_not_17-at-canon:
    role: agent
    says: no unfortunately this one is not a mirrorless camera
    location: canon
    size: 32
  no_it_is_not_available_in_6-at-canon:
    role: agent
    says: no it is not available in silver
    location: canon
    size: 20
    examples:
      - no it is not available in silver
      - no it his not available in silver
      - is not available in silver
  yes_it_is_full_of_artistic_4-at-sony:
    role: agent
    says: yes it is full of artistic modes which makes it suitable for everyday pictures
    location: sony
    size: 12
    examples:
      - it is you full of artistic makes weigh makes it quite for everyday pictures
      - artistic modes which makes it suitable for everyday pictures
      - this camera is full of artistic modes which makes it suitable for everyday pictures
      - yes it is full of artistic modes which makes it suitable for everyday pictures
      - i questions it is full of artistic does which makes it suitable for everyday pictures
      - yeah this one is full of artistic modes which makes it suitable for everyday pictures
      - it is full of artistic modes which makes it suitable for everyday pictures
  yeah_this_one_is_full_of_2-at-sony:
    role: agent
    says: yeah this one is full of preset modes which makes it suitable for everyday pictures
    location: sony
    size: 29
    examples:
      - yeah this one is full of preset modes which makes it suitable for everyday pictures
      - mode its able you black shot everyday
      - yes it is um full of modes uh which makes it able for everyday exposures
      - this camera full of preset modes weigh makes it suitable for everyday because
      - yeah their one is full of pricey makes weigh makes its suitable for everyday pictures
      - it is the full of modes which makes it suitable for everyday pictures
      - i should mention is full of it preset modes which makes it suitable for everyday pictures
      - yeah this one is full of preset modes which makes if suitable for everyday pictures
      - i should mention it is full of preset modes which makes it suitable for everyday pictures
      - this camera is full of preset modes which makes it suitable for everyday pictures
      - yes it is full of preset modes which makes it suitable for everyday pictures
      - is full of preset modes which makes it suitable for everyday pictures
      - it is full of preset modes which makes it suitable for everyday pictures
  the_sony_is_the_one_that_5-at-sony:
    role: agent
    says: the sony is the one that is quite cheap
    location: sony
    size: 5
    examples:
      - then sorry is the one that is quite cheap
      - the sony is the one that is quite cheap
      - the nikon is the one that is quite cheap
  then_you_want_the_canon_it_4-at-canon:
    role: agent
    says: then you want the canon it is great at high iso
    location: canon
    size: 5
    examples:
      - then you want the canon it is great at high iso
      - then you want the canon it is great
  no_it_is_not_equipped_with-at-canon:
    role: agent
    says: no it is not equipped with glamour retouch effects
    location: canon
    size: 91
  lots_me_introduce_the_nikon-at-nikon:
    role: agent
    says: lots me introduce the nikon
    location: nikon
    size: 8
    examples:
      - lots me introduce the canon
      - lot me introduce he nikon
      - lot me introduce the nikon
      - lots me introduce the control
      - lots me introduce the nikon
      - lot me introduce sony
      - lots me introduce they nikon
  no_unfortunately_this_one_is_not_9-at-sony:
    role: agent
    says: no unfortunately this one is not available in lots of colors
    location: sony
    size: 42
  yes_it_is_equipped_with_many_5-at-sony:
    role: agent
    says: yes it is equipped with many autofocus points which makes it great for family and friends
    location: sony
    size: 22
    examples:
      - yes it is equipped with many autofocus points which makes it great for family and friends
      - i should mention it is so equipped with many autofocus points which makes it great for family and
      - one nice thing is that it is equipped with many autofocus points which makes it great for family and friends
      - yeah this one is equipped with many autofocus points which makes it great for family and friends
      - it is equipped with many autofocus points which makes it great for family and friends
  yes_it_is_full_of_preset_2-at-sony:
    role: agent
    says: yes it is full of preset modes which makes it great for family and friends
    location: sony
    size: 32
  one_nice_thing_is_that_it_23-at-nikon:
    role: agent
    says: one nice thing is that it is equipped with glamour retouch effects
    location: nikon
    size: 10
    examples:
      - one nice thing is that it is equipped with glamour retouch oh effects
      - one nice thing is at it is equipped white glamour retouch effects
      - one nice thing is that it is equipped with about retouch effects
      - one nice thing is that it is equipped with glamour retouch effects
      - one nice thing is that it is equipped white glamour effects
      - this camera is equipped white glamour retouch effects high modes it great for pet pictures
  yeah_this_one_is_able_to-at-canon:
    role: agent
    says: yeah this one is able to do long exposures
    location: canon
    size: 49
  then_you_want_the_sony_it_2-at-sony:
    role: agent
    says: then you want the sony it is able to do long exposures
    location: sony
    size: 10
    examples:
      - then you want the the canon it is able to do long expert
      - then you want the sony it is able to do long exposures
      - then want the sony it is able to do you long exposures
      - then you want canon it is able to do long
      - then could want the sony it a is available the fine black
      - then could want the sony its iso able to do long exposures a
      - excellent able then full
  no_it_is_not_a_point-at-nikon:
    role: agent
    says: no it is not a point and shoot camera
    location: nikon
    size: 87
  the_nikon_is_the_one_that_2-at-nikon:
    role: agent
    says: the nikon is the one that is a point and shoot camera
    location: nikon
    size: 11
    examples:
      - the nikon is the one that is a point and shoot camera
      - the nikon is the one that is a pink and show come
      - the its the one that is a and shoot camera
      - nikon is the one that is a point and shoot camera
  yeah_this_one_is_equipped_with-at-nikon:
    role: agent
    says: yeah this one is equipped with many autofocus points
    location: nikon
    size: 51
  no_it_is_not_quite_heavy-at-sony:
    role: agent
    says: no it is not quite heavy
    location: sony
    size: 30
    examples:
      - no it is not quite heavy
      - no it as not quite heavy
      - no i is not quite heavy
      - no it is not quite
  it_is_quite_cheap_which_is-at-sony:
    role: agent
    says: it is quite cheap which is perfect for a beginner
    location: sony
    size: 30
  the_sony_is_the_one_that_2-at-nikon:
    role: agent
    says: the sony is the one that is full of preset modes
    location: nikon
    size: 8
  no_it_is_not_a_dslr-at-nikon:
    role: agent
    says: no it is not a dslr
    location: nikon
    size: 33
  it_is_full_of_preset_modes_2-at-sony:
    role: agent
    says: it is full of preset modes which makes it suitable for travel
    location: sony
    size: 29
  the_sony_is_the_one_that-at-sony:
    role: agent
    says: the sony is the one that is able to do long exposures
    location: sony
    size: 8
    examples:
      - the sony is the one that is able to do long exposures
      - the canon is the one that is able to do long exposures
      - the sony is then one that is the able to do long exposures
      - excellent canon exposure
  me_choice_the_sony-at-sony:
    role: agent
    says: me choice the sony
    location: sony
    size: 8
    examples:
      - let me choice the sony
      - the sony
      - me choice the sony
      - this is the sony is a real camera
      - is the sony is a camera
      - into very the sony
  yeah_this_one_is_full_of_2-at-nikon:
    role: agent
    says: yeah this one is full of preset modes which makes it suitable for everyday pictures
    location: nikon
    size: 29
  yes_it_is_full_of_preset_3-at-nikon:
    role: agent
    says: yes it is full of preset modes which makes it great for pet pictures
    location: nikon
    size: 30
  it_is_available_in_pink-at-nikon:
    role: agent
    says: it is available in pink
    location: nikon
    size: 42
    examples:
      - it is available in pink
      - do lot they available or
      - at pink sports does up photographer your
      - no counter one it is lot available in purple
      - do iso know available in pink
      - i is available and in pink
      - yes it is available pink
      - his camera its available in pink
      - yes it is and available in pink
      - yes his available in pink
      - it is lot available in pink
      - i should it is available in pink
      - yes it is available in pink
      - is available in pink
  then_you_want_the_sony_it_4-at-sony:
    role: agent
    says: then you want the sony it is fully manual if you want
    location: sony
    size: 6
    examples:
      - then you want the sony it is fully manual if you want
      - then your want the canon it is fully manual if you want
      - then you want the sony it is fully oh manual if you want
      - then you want the
      - then you want the canon it is fully manual if you want
  then_you_want_the_sony_it_3-at-sony:
    role: agent
    says: then you want the sony it is full of artistic modes
    location: sony
    size: 7
    examples:
      - then you want the sony it is full of artistic modes
      - then you want the sony it is full of preset modes
  this_is_the_nikon_it_is-at-canon:
    role: agent
    says: this is the nikon it is a great camera
    location: canon
    size: 161
  no_it_is_not_quite_heavy-at-nikon:
    role: agent
    says: no it is not quite heavy
    location: nikon
    size: 30
  yes_it_is_full_of_artistic_3-at-sony:
    role: agent
    says: yes it is full of artistic modes which makes it great for pet pictures
    location: sony
    size: 14
    examples:
      - is full of artistic modes which makes it great for pet pictures
      - yes it is full of artistic modes which makes it great for pet pictures
      - it is full of artistic modes which makes it great for pet pictures
      - yeah this one is full of artistic modes which makes it great for pet pictures
      - i should mention it is full of artistic modes which makes it great for pet pictures
      - it is full of artistic which makes it great for pet pictures
      - yes it is full of artistic modes which makes uh it great for pet pictures
      - yeah this one its full of artistic modes which makes it oh great for pet pictures
  no_unfortunately_this_one_is_not_8-at-sony:
    role: agent
    says: no unfortunately this one is not quite heavy
    location: sony
    size: 46
  yes_it_is_full_of_preset_5-at-sony:
    role: agent
    says: yes it is full of preset modes which is perfect for a beginner
    location: sony
    size: 24
    examples:
      - yes it is full of preset modes which is perfect for a beginner
      - it is full of preset modes which is perfect or a beginner
      - yes it is full of preset modes which is perfect a beginner
      - it is of preset modes which is perfect for a beginner
      - one nice thing is that it is full of preset modes which is perfect for a beginner
      - yeah one is full of preset modes which is perfect for a beginner
      - i should mention it is full of preset modes which is perfect for a beginner
      - yeah this one is full of preset modes which is perfect for a beginner
      - is full of preset modes which is perfect for a beginner
      - it is full of preset modes which is perfect for a beginner
  no_unfortunately_this_one_is_not_22-at-canon:
    role: agent
    says: no unfortunately this one is not available in
    location: canon
    size: 16
    examples:
      - no unfortunately this one is not available an pink
      - no unfortunately this is not available in need
      - now unfortunately this one is not available in
      - no unfortunately this one is not available if people
      - no unfortunately this one is not available
      - no unfortunately this one is not available in
      - no unfortunately this fine is not available an pink
      - no unfortunately this one its no in um friends
      - no unfortunately this one is not available in think
      - no unfortunately this one is not available in quite
      - no unfortunately this fine is not available an white
      - his available in need
      - no it is not available an white
  thank_you_i_ll_get_for-at-sony:
    role: agent
    says: thank you i'll get for you
    location: sony
    size: 18
    examples:
      - thank you i'll get long for you
      - than you i'll get for would
      - thank you i'll get one before you
      - thank you i'll get one
      - thank you i'll get fine for you um
      - thank you i'll get so come for you
      - thank i'll get one you for you
      - thank you i'll get
      - thank i'll get one you
      - thank you i'll get oh one for
      - thank your i'll get fine for you
      - thank you i'll get come for you
      - thank you i'll get for you
  yeah_this_one_is_a_full_2-at-canon:
    role: agent
    says: yeah this one is a full frame camera which an expert like you will appreciate
    location: canon
    size: 15
    examples:
      - year this one is a full frame camera a which an expert like and you will appreciate
      - yeah this one is a full frame camera which an expert like you will appreciate
      - yes it is a full frame camera which an expert like you will appreciate
      - these camera is a full frame which an expert like you will appreciate
      - one nice thing is that it is a full frame camera which an expert like you will appreciate
      - yeah this one is a full frame camera which an expert like
      - i should mention it is a full frame camera which an expert like you will appreciate
      - does it is a full frame later which an expert like you will appreciate
      - it is a full frame cameras which an expert like you will appreciate
      - it is a full frame cameras which an expert love you will
      - yeah this one is a full frame camera which an expert like you
  yes_it_is_very_light_which-at-sony:
    role: agent
    says: yes it is very light which makes it good for the outdoors
    location: sony
    size: 34
  thank_you_i_ll_get_for-at-nikon:
    role: agent
    says: thank you i'll get for you
    location: nikon
    size: 18
  then_you_want_the_canon_it_3-at-canon:
    role: agent
    says: then you want the canon it is a full frame camera
    location: canon
    size: 6
    examples:
      - then you want the canon it is a full frame camera
  yes_it_is_very_light_which_2-at-nikon:
    role: agent
    says: yes it is very light which makes it suitable for travel
    location: nikon
    size: 18
  then_you_want_the_canon_it-at-canon:
    role: agent
    says: then you want the canon it is a dslr
    location: canon
    size: 13
    examples:
      - then you want the canon it is equipped with a bulb mode
      - then you want the canon it is available in black
      - then you want the canon it is equipped with a but mode
      - then you want the canon it is a dslr
      - then you want them canon it is a dslr
      - then you want he canon it is a dslr
      - you an the canon it is a dslr
  yeah_this_one_is_a_any-at-nikon:
    role: agent
    says: yeah this one is a any shoot camera which makes if suitable for sports
    location: nikon
    size: 6
    examples:
      - yes it is a and shoot which makes it it suitable for
      - yeah this one is fully many if you which makes it suitable for sports
      - it is all coming and shot camera which makes it suitable more sports the
      - yeah this one is a any shoot camera which makes if suitable for sports
      - yeah so this one is equipped with an points take at suitable for sports
      - it is fully is you which makes it suitable for sports
  then_you_want_the_nikon_it_3-at-nikon:
    role: agent
    says: then you want the nikon it is equipped with glamour retouch effects
    location: nikon
    size: 5
    examples:
      - then you want the nikon it is equipped with glamour retouch effects
topics:
  buy:
    actions:
      - excellent_choice_let_s_go_to-at-nikon
      - great_i_ll_ring_you_up-at-nikon
      - excellent_choice_let_s_go_to-at-sony
      - thank_you_i_ll_get_one-at-nikon
      - great_i_ll_ring_you_up-at-sony
      - thank_you_i_ll_get_one-at-sony
      - i_want_to_buy_the_nikon
      - i_ll_take_the_sony
      - i_ll_take_the_nikon
      - i_want_to_buy_the_sony
      - i_want_to_buy_this_sony
      - okay_i_think_i_ll_buy_3
      - i_want_to_buy_the_alpha
      - i_ll_take_the_coolpix
      - i_ll_take_this_nikon
      - okay_i_think_i_ll_buy_5
      - okay_i_think_i_ll_buy_9
      - no_unfortunately_this_one_is_not_4-at-sony
      - okay_i_think_i_ll_buy_2
      - okay_i_think_i_ll_buy_4
      - i_want_to_buy_this_nikon
      - i_want_to_buy_the_coolpix
      - i_ll_take_this_sony
      - i_ll_take_the_alpha
      - okay_i_think_i_ll_buy_7
      - yeah_this_one_is_a_mirrorless-at-sony
      - i_an_to_buy_the_canon
    triggers:
      - i_want_to_buy_the_nikon
      - i_ll_take_the_sony
      - i_ll_take_the_nikon
      - i_want_to_buy_the_sony
      - okay_i_think_i_ll_buy_2
      - i_want_to_buy_this_sony
      - okay_i_think_i_ll_buy_3
      - i_want_to_buy_the_alpha
      - i_ll_take_the_coolpix
      - i_ll_take_this_nikon
      - okay_i_think_i_ll_buy_5
      - i_ll_take_this_sony
      - i_want_to_buy_this_nikon
      - okay_i_think_i_ll_buy_7
      - i_ll_take_the_alpha
      - okay_i_think_i_ll_buy_9
      - great_i_ll_ring_you_up-at-nikon
      - excellent_choice_let_s_go_to-at-nikon
      - no_unfortunately_this_one_is_not_4-at-sony
      - excellent_choice_let_s_go_to-at-sony
      - yeah_this_one_is_a_mirrorless-at-sony
      - thank_you_i_ll_get_one-at-sony
      - great_i_ll_ring_you_up-at-sony
      - thank_you_i_ll_get_one-at-nikon
    words:
      - buy
  camera:
    actions:
      - over_here_we_have_the_nikon-at-middle
      - we_have_three_cameras_the_nikon-at-middle
      - sure_i_have_just_the_thing-at-middle
      - okay_i_see-at-middle
      - okay_let_me_show_you-at-middle
      - i_need_a_new_camera
      - i_m_looking_for_a_camera
      - what_cameras_do_you_have
      - great_let_s_have_a_look-at-middle
      - can_you_show_me_some_cameras
      - over_here_we_have_the_nikon-at-counter
      - we_have_three_cameras_the_nikon-at-counter
      - good_afternoon_how_can_i_help-at-middle
      - mostly_sports_and_action
      - i_don_t_know_much_about
      - okay_i_see-at-counter
      - welcome_how_can_i_help-at-middle
      - i_m_a_pretty_experienced_photographer
      - wait-at-counter
      - i_ve_never_had_a_real
      - hello_can_i_help_you-at-middle
      - i_often_travel_between_tokyo_and
      - i_want_a_camera_for_my
      - nothing_fancy_just_everyday_photos
      - mostly_hiking_and_landscape_pictures
      - mostly_simple_snapshots
      - hi_are_you_looking_for_anything-at-middle
      - i_m_studying_photography_at_art
      - for_family_pictures
      - i_travel_a_lot_for_work
      - i_want_to_photograph_sports
      - i_m_a_beginner_with_cameras
      - i_want_to_take_pictures_of_2
      - i_shoot_a_lot_of_night
      - mostly_nighttime_photography
      - i_like_taking_pictures_at_night
      - i_want_to_take_pictures_of
      - mostly_photos_of_my_pets
      - i_know_cameras_well_i_ve
      - i_go_to_art_school_and
      - great_let_s_have_a_look-at-counter
      - my_cats_are_my_favorite_subject
      - i_love_outdoor_photography
      - i_just_want_to_take_simple
      - mostly_photos_of_my_kids_and
      - for_my_art_school_projects
      - sure_i_have_just_the_thing-at-counter
      - i_take_a_lot_of_pictures
      - okay_let_me_show_you-at-counter
      - i_m_an_expert_user
    triggers:
      - i_need_a_new_camera
      - i_m_looking_for_a_camera
      - what_cameras_do_you_have
      - can_you_show_me_some_cameras
      - i_m_an_expert_user
      - for_my_art_school_projects
      - mostly_photos_of_my_kids_and
      - for_family_pictures
      - i_m_a_beginner_with_cameras
      - mostly_hiking_and_landscape_pictures
      - i_just_want_to_take_simple
      - mostly_sports_and_action
      - i_want_to_take_pictures_of
      - nothing_fancy_just_everyday_photos
      - i_take_a_lot_of_pictures
      - i_like_taking_pictures_at_night
      - i_go_to_art_school_and
      - i_want_to_photograph_sports
      - i_shoot_a_lot_of_night
      - i_want_to_take_pictures_of_2
      - mostly_nighttime_photography
      - mostly_photos_of_my_pets
      - i_m_studying_photography_at_art
      - my_cats_are_my_favorite_subject
      - i_m_a_pretty_experienced_photographer
      - i_know_cameras_well_i_ve
      - wait-at-counter
      - good_afternoon_how_can_i_help-at-middle
      - sure_i_have_just_the_thing-at-middle
      - okay_i_see-at-counter
      - over_here_we_have_the_nikon-at-counter
      - welcome_how_can_i_help-at-middle
      - great_let_s_have_a_look-at-middle
      - sure_i_have_just_the_thing-at-counter
      - we_have_three_cameras_the_nikon-at-counter
      - okay_let_me_show_you-at-middle
      - hello_can_i_help_you-at-middle
      - we_have_three_cameras_the_nikon-at-middle
      - great_let_s_have_a_look-at-counter
      - over_here_we_have_the_nikon-at-middle
      - hi_are_you_looking_for_anything-at-middle
      - okay_i_see-at-middle
      - okay_let_me_show_you-at-counter
    words:
      - camera
      - hi
      - excuse
      - good
      - afternoon
      - i'm
      - hello
      - pictures
      - mostly
      - new
      - show
      - some
      - school
      - art
      - photos
      - photography
      - friends
      - photograph
      - outdoor
      - family
      - simple
      - know
      - night
      - travel
      - everyday
      - sports
      - projects
      - go
      - i've
      - kids
      - beginner
      - hiking
      - much
      - trips
      - nothing
      - expert
      - landscape
      - love
      - studying
      - before
      - between
      - class
      - fancy
      - osaka
      - real
      - user
      - don't
      - experienced
      - often
      - tokyo
      - snapshots
      - because
      - favorite
      - games
      - son's
  huh:
    actions:
      - not_really_no-at-nikon
      - right
      - huh
      - i_see
      - okay_let_s_see
      - okay
      - uh_huh
      - anything_else_i_can_help_with-at-nikon
      - anything_else_i_can_help_with-at-canon
      - anything_else_i_can_help_with-at-sony
      - any_other_questions-at-nikon
      - is_there_anything_else_you_d-at-sony
      - is_there_anything_else_you_d-at-nikon
      - is_there_anything_else_you_d-at-canon
      - and_can_i_take_long_exposure
      - yes_it_is_equipped_with_many-at-nikon
      - any_other_questions-at-canon
      - any_other_questions-at-sony
      - no_it_is_not_able_to-at-nikon
      - no_it_is_not_on_the-at-sony
      - um_how_is_the_iso_on
      - can_this_one_do_long_exposure
      - can_the_nikon_do_long_exposure
      - high
      - uh
      - no_unfortunately_this_one_is_not_17-at-nikon
      - um_how_many_autofocus_points_does_2
      - how_many_autofocus_points_does_this_2
      - yeah_this_one_is_available_in_4-at-nikon
      - it_is_a_dslr-at-canon
      - yeah_this_one_is_fully_manual-at-sony
      - how_many_autofocus_points_does_this
      - and_does_the_coolpix_have_a
      - one_nice_thing_is_that_it_23-at-nikon
      - how_good_is_the_autofocus_on_3
      - no_unfortunately_this_one_is_not_12-at-nikon
      - can_i_take_long_exposure_shots_4
      - yes_it_is_full_of_artistic_4-at-sony
      - and_does_this_have_high_iso
      - can_it_do_long_exposure
      - yeah_this_one_is_full_of_2-at-nikon
      - uh_much
    triggers:
      - right
      - huh
      - i_see
      - okay_let_s_see
      - uh_huh
      - okay
      - and_does_the_coolpix_have_a
      - can_the_nikon_do_long_exposure
      - uh
      - can_i_take_long_exposure_shots_4
      - uh_much
      - yeah_this_one_is_available_in_4-at-nikon
      - not_really_no-at-nikon
      - yes_it_is_equipped_with_many-at-nikon
      - is_there_anything_else_you_d-at-sony
      - anything_else_i_can_help_with-at-sony
      - anything_else_i_can_help_with-at-nikon
      - any_other_questions-at-canon
      - yeah_this_one_is_available_in_5-at-nikon
      - any_other_questions-at-sony
      - yeah_this_one_is_fully_manual-at-sony
      - no_it_is_not_able_to-at-nikon
      - no_unfortunately_this_one_is_not_17-at-nikon
      - no_it_is_not_on_the-at-sony
      - is_there_anything_else_you_d-at-nikon
      - it_is_available_in_silver-at-nikon
      - any_other_questions-at-nikon
      - it_is_a_dslr-at-canon
      - no_unfortunately_this_one_is_not_12-at-nikon
      - yes_it_is_full_of_artistic_4-at-sony
      - one_nice_thing_is_that_it_23-at-nikon
      - yeah_this_one_is_full_of_2-at-nikon
    words:
      - huh
      - see
      - right
      - dslr
      - pricey
  silver:
    actions:
      - and_is_there_a_silver_one
      - it_is_available_in_silver-at-nikon
      - it_is_available_in_silver-at-sony
      - yeah_this_one_is_available_in_2-at-nikon
      - no_it_is_not_available_in_6-at-canon
      - does_it_come_in_silver
      - um_does_this_camera_come_in_2
      - um_does_this_one_come_in
    triggers:
      - and_is_there_a_silver_one
      - um_does_this_camera_come_in_2
      - does_it_come_in_silver
      - um_does_this_one_come_in
      - it_is_available_in_silver-at-sony
      - yeah_this_one_is_available_in_2-at-nikon
  pink:
    actions:
      - let_me_introduce_the_sony-at-sony
      - this_is_the_sony_it_is-at-sony
      - the_sony_is_one_of_our-at-sony
      - is_there_a_pink_one
      - yes_it_is_able_to_do-at-canon
      - yes_it_is_equipped_with_many-at-sony
      - yes_it_is_great_at_high-at-canon
      - how_is_the_iso_on_this
      - how_good_is_the_autofocus_on
      - it_is_available_in_pink-at-nikon
      - can_you_tell_me_about_the_3
      - tell_me_about_the_sony_alpha
      - what_s_the_sony_like
      - what_about_this_sony
      - no_it_is_not_available_in_2-at-sony
      - and_can_i_take_long_exposure_2
      - yeah_this_one_is_available_in_5-at-nikon
      - what_s_the_alpha_like
      - no_unfortunately_this_one_is_not_18-at-canon
      - no_it_is_not_available_in_2-at-canon
      - can_you_tell_me_about_the_6
      - can_the_canon_do_long_exposure
      - what_about_the_sony_alpha
      - can_you_tell_me_about_this_3
      - what_about_the_alpha
      - does_it_come_in_pink
      - what_about_the_sony
      - and_does_the_canon_eos_have
      - what_s_this_sony_like
      - tell_me_about_this_sony
      - and_how_good_is_the_autofocus_4
      - tell_me_about_the_alpha
      - can_could_tell_me_about_the
      - yes_it_is_able_to_do_2-at-sony
      - yeah_this_one_is_quite_heavy-at-canon
      - how_is_the_iso_on_this_2
      - what_s_the_sony_alpha_like
    triggers:
      - is_there_a_pink_one
      - can_you_tell_me_about_the_3
      - tell_me_about_the_sony_alpha
      - what_s_the_sony_like
      - what_about_this_sony
      - tell_me_about_the_alpha
      - what_about_the_sony
      - what_s_this_sony_like
      - what_s_the_alpha_like
      - what_s_the_sony_alpha_like
      - what_about_the_sony_alpha
      - can_you_tell_me_about_this_3
      - tell_me_about_this_sony
      - can_you_tell_me_about_the_6
      - and_how_good_is_the_autofocus_4
      - does_it_come_in_pink
      - what_about_the_alpha
      - and_does_the_canon_eos_have
      - let_me_introduce_the_sony-at-sony
      - yes_it_is_able_to_do-at-canon
      - yes_it_is_great_at_high-at-canon
      - no_it_is_not_available_in_2-at-sony
      - yes_it_is_equipped_with_many-at-sony
      - yeah_this_one_is_quite_heavy-at-canon
      - this_is_the_sony_it_is-at-sony
      - the_sony_is_one_of_our-at-sony
      - no_unfortunately_this_one_is_not_18-at-canon
      - no_it_is_not_available_in_2-at-canon
      - yes_it_is_able_to_do_2-at-sony
      - it_is_available_in_pink-at-nikon
    words:
      - pink
  problem:
    actions:
      - i_m_just_browsing
      - no_problem_i_ll_be_at-at-middle
      - just_looking_thanks
      - i_m_just_having_a_look
      - okay_let_me_know_if_you-at-middle
      - sure_take_your_time_let_me-at-middle
    triggers:
      - just_looking_thanks
      - i_m_just_having_a_look
      - no_problem_i_ll_be_at-at-middle
      - okay_let_me_know_if_you-at-middle
      - sure_take_your_time_let_me-at-middle
  think:
    actions:
      - thank_you
      - thanks_bye
      - okay_thanks_for_the_information
      - maybe_i_ll_come_back_later
      - thank_you_very_much
      - i_need_to_think_about_it
      - let_me_think_about_it
      - i_ll_think_it_over
      - of_course-at-canon
      - of_course-at-nikon
      - no_problem_come_back_any_time-at-nikon
      - no_problem_come_back_any_time-at-sony
      - of_course-at-sony
      - sure_take_your_time-at-canon
      - no_problem_come_back_any_time-at-canon
      - sure_take_your_time-at-nikon
      - sure_take_your_time-at-sony
      - great_i_ll_ring_you_up-at-canon
      - excellent_choice_let_s_go_to-at-canon
      - thank_you_i_ll_get_one-at-canon
      - i_want_to_buy_the_canon
      - okay_i_think_i_ll_buy
      - i_ll_take_the_canon_eos
      - okay_i_think_i_ll_buy_6
      - it_is_quite_heavy-at-canon
      - no_it_is_not_a_mirrorless-at-canon
      - okay_i_think_i_ll_buy_8
      - i_ll_take_the_eos
      - yes_it_is_a_point_and_2-at-nikon
      - i_want_to_buy_this_canon
      - yes_it_is_great_at_high_3-at-canon
      - i_ll_take_this_canon
      - yeah_this_one_is_a_full_3-at-canon
      - i_ll_pink_it_over
      - i_should_mention_it_is_quite-at-canon
      - i_ll_thank_it_over
      - no_unfortunately_this_one_is_not_13-at-nikon
      - i_want_to_buy_the_eos
      - yes_it_is_fully_manual_if-at-canon
      - maybe_i_ll_come_back
      - no_it_is_not_full_of_2-at-canon
      - exposures
      - yeah_this_one_is_equipped_with_3-at-canon
      - me_think_about_it
      - think_it_over
      - yeah_this_one_is_a_dslr-at-canon
      - no_it_is_not_full_of-at-canon
      - let_me_think_around_it
      - yes_it_is_very_light_which-at-sony
      - no_it_is_not_available_in-at-canon
      - yes_it_is_able_to_do_2-at-canon
      - yes_it_is_great_at_high_4-at-canon
    triggers:
      - maybe_i_ll_come_back_later
      - i_need_to_think_about_it
      - let_me_think_about_it
      - i_ll_think_it_over
      - okay_i_think_i_ll_buy
      - i_ll_take_the_canon_eos
      - i_ll_take_the_eos
      - okay_i_think_i_ll_buy_6
      - maybe_i_ll_come_back
      - i_want_to_buy_this_canon
      - think_it_over
      - okay_i_think_i_ll_buy_8
      - i_ll_take_this_canon
      - me_think_about_it
      - let_me_think_around_it
      - no_problem_come_back_any_time-at-canon
      - sure_take_your_time-at-nikon
      - no_problem_come_back_any_time-at-nikon
      - sure_take_your_time-at-canon
      - it_is_quite_heavy-at-canon
      - excellent_choice_let_s_go_to-at-canon
      - sure_take_your_time-at-sony
      - of_course-at-sony
      - no_it_is_not_full_of_2-at-canon
      - i_should_mention_it_is_quite-at-canon
      - no_it_is_not_full_of-at-canon
      - anything_else_i_can_help_with-at-canon
      - no_problem_come_back_any_time-at-sony
      - of_course-at-canon
      - no_it_is_not_a_mirrorless-at-canon
      - yes_it_is_able_to_do_2-at-canon
      - no_it_is_not_available_in-at-canon
      - yeah_this_one_is_equipped_with_3-at-canon
      - great_i_ll_ring_you_up-at-canon
      - is_there_anything_else_you_d-at-canon
      - of_course-at-nikon
      - yes_it_is_a_point_and_2-at-nikon
      - thank_you_i_ll_get_one-at-canon
      - yes_it_is_great_at_high_3-at-canon
      - yeah_this_one_is_a_full_3-at-canon
      - yeah_this_one_is_a_dslr-at-canon
      - no_unfortunately_this_one_is_not_13-at-nikon
      - yes_it_is_great_at_high_4-at-canon
      - yes_it_is_fully_manual_if-at-canon
      - no_it_is_not_available_in_6-at-canon
      - yes_it_is_very_light_which-at-sony
    words:
      - think
      - i'll
      - back
      - maybe
      - later
      - let
      - over
      - purple
  popular:
    actions:
      - let_me_introduce_the_canon-at-canon
      - the_canon_is_one_of_our-at-canon
      - this_is_the_canon_it_is-at-canon
      - tell_me_about_the_canon
      - can_you_tell_me_about_the
      - what_s_the_canon_like
      - what_about_the_canon
      - can_you_tell_me_about_this_2
      - what_s_the_eos_like
      - what_about_the_canon_eos
      - what_s_this_canon_like
      - tell_me_about_the_eos
      - what_s_the_canon_eos_like
      - can_you_tell_me_about_the_5
      - what_about_this_canon
      - tell_me_about_this_canon
      - what_about_the_eos
      - tell_be_about_the_canon
    triggers:
      - tell_me_about_the_canon
      - can_you_tell_me_about_the
      - what_s_the_canon_like
      - what_about_the_canon
      - what_s_the_eos_like
      - what_about_the_canon_eos
      - what_s_this_canon_like
      - what_about_the_eos
      - tell_me_about_the_eos
      - what_s_the_canon_eos_like
      - what_about_this_canon
      - can_you_tell_me_about_the_5
      - tell_me_about_this_canon
      - the_canon_is_one_of_our-at-canon
      - this_is_the_canon_it_is-at-canon
      - let_me_introduce_the_canon-at-canon
  most:
    actions:
      - this_is_the_nikon_it_is-at-nikon
      - the_nikon_is_one_of_our-at-nikon
      - let_me_introduce_the_nikon-at-nikon
      - tell_me_about_this_nikon
      - can_you_tell_me_about_the_2
      - what_s_this_nikon_like
      - what_s_the_coolpix_like
      - tell_me_about_the_nikon
      - can_you_tell_me_about_this
      - can_you_tell_me_about_the_4
      - what_s_the_nikon_like
      - what_about_this_nikon
      - what_about_the_nikon_coolpix
      - what_about_the_nikon
      - tell_me_about_the_coolpix
      - what_about_the_coolpix
      - what_s_the_nikon_coolpix_like
      - tell_me_about_the_nikon_coolpix
      - can_you_tell_me_the_nikon
    triggers:
      - can_you_tell_me_about_the_2
      - what_s_this_nikon_like
      - tell_me_about_the_nikon
      - what_s_the_coolpix_like
      - can_you_tell_me_about_the_4
      - what_s_the_nikon_like
      - what_about_this_nikon
      - what_about_the_nikon_coolpix
      - what_about_the_nikon
      - tell_me_about_the_nikon_coolpix
      - tell_me_about_the_coolpix
      - what_s_the_nikon_coolpix_like
      - what_about_the_coolpix
      - the_nikon_is_one_of_our-at-nikon
      - this_is_the_nikon_it_is-at-nikon
      - let_me_introduce_the_nikon-at-nikon
rules:
  - rule: IF customer thank_you THEN say great_thanks_for_your_time_have-at-canon
    support: 30
    probability: 0.1045
    source: compiled
    evidence:
      - camera-shop-0-000008#13
      - camera-shop-0-000011#23
      - camera-shop-0-000014#11
  - rule: IF customer thank_you, topic buy THEN say great_thanks_for_your_time_have-at-sony
    support: 10
    probability: 0.1695
    alternatives:
      thank_you_for_coming-at-nikon: 0.1695
      great_thanks_for_your_time_have-at-nikon: 0.1186
      thank_you_for_coming-at-sony: 0.1186
    source: compiled
    evidence:
      - camera-shop-0-000008#13
      - camera-shop-0-000076#8
      - camera-shop-0-000095#6
  - rule: IF customer thank_you, topic camera THEN say thank_you_for_coming-at-sony
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000231#11
      - camera-shop-0-000448#6
      - camera-shop-0-000718#5
  - rule: IF customer thank_you, topic huh THEN say thank_you_for_coming-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000307#15
      - camera-shop-0-000318#10
      - camera-shop-0-001099#8
  - rule: IF customer thanks_bye THEN say great_thanks_for_your_time_have-at-canon
    support: 28
    probability: 0.1057
    source: compiled
    evidence:
      - camera-shop-0-000003#10
      - camera-shop-0-000005#14
      - camera-shop-0-000020#5
  - rule: IF customer thanks_bye, topic buy THEN say great_thanks_for_your_time_have-at-nikon
    support: 10
    probability: 0.1613
    alternatives:
      thank_you_for_coming-at-nikon: 0.1613
      great_thanks_for_your_time_have-at-sony: 0.129
      thank_you_for_coming-at-sony: 0.129
    source: compiled
    evidence:
      - camera-shop-0-000005#14
      - camera-shop-0-000021#10
      - camera-shop-0-000029#9
  - rule: IF customer thanks_bye, topic camera THEN say have_a_nice_day-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000232#7
      - camera-shop-0-000299#11
      - camera-shop-0-000955#8
  - rule: IF customer okay_thanks_for_the_information THEN say thanks_for_stopping_by-at-sony
    support: 28
    probability: 0.1102
    source: compiled
    evidence:
      - camera-shop-0-000009#4
      - camera-shop-0-000013#25
      - camera-shop-0-000019#17
  - rule: IF customer okay_thanks_for_the_information, topic think THEN say great_thanks_for_your_time_have-at-sony
    support: 21
    probability: 0.118
    alternatives:
      great_thanks_for_your_time_have-at-canon: 0.1124
      thank_you_for_coming-at-canon: 0.1011
    source: compiled
    evidence:
      - camera-shop-0-000009#4
      - camera-shop-0-000013#25
      - camera-shop-0-000019#17
  - rule: IF customer hi THEN say hello_can_i_help_you-at-middle
    support: 59
    probability: 0.2611
    alternatives:
      hi_are_you_looking_for_anything-at-middle: 0.2301
      good_afternoon_how_can_i_help-at-middle: 0.1991
      welcome_how_can_i_help-at-middle: 0.1991
    source: compiled
    evidence:
      - camera-shop-0-000008#9
      - camera-shop-0-000013#1
      - camera-shop-0-000020#1
  - rule: IF customer thank_you_very_much THEN say great_thanks_for_your_time_have-at-canon
    support: 25
    probability: 0.1064
    alternatives:
      have_a_nice_day-at-canon: 0.1021
      thank_you_for_coming-at-canon: 0.1021
      thanks_for_stopping_by-at-nikon: 0.1021
    source: compiled
    evidence:
      - camera-shop-0-000018#5
      - camera-shop-0-000039#15
      - camera-shop-0-000041#16
  - rule: IF customer excuse_me THEN say good_afternoon_how_can_i_help-at-middle
    support: 55
    probability: 0.2466
    alternatives:
      welcome_how_can_i_help-at-middle: 0.2287
      hello_can_i_help_you-at-middle: 0.2197
      hi_are_you_looking_for_anything-at-middle: 0.2152
    source: compiled
    evidence:
      - camera-shop-0-000005#1
      - camera-shop-0-000010#1
      - camera-shop-0-000014#1
  - rule: IF customer hello THEN say hi_are_you_looking_for_anything-at-middle
    support: 49
    probability: 0.2526
    alternatives:
      welcome_how_can_i_help-at-middle: 0.2423
      hello_can_i_help_you-at-middle: 0.1856
      good_afternoon_how_can_i_help-at-middle: 0.1598
    source: compiled
    evidence:
      - camera-shop-0-000015#1
      - camera-shop-0-000044#1
      - camera-shop-0-000049#1
  - rule: IF customer hello, topic pink THEN say let_me_introduce_the_sony-at-sony
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000185#2
      - camera-shop-0-001255#3
      - camera-shop-0-001418#2
  - rule: IF customer hello, topic think THEN say sure_take_your_time-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000375#4
      - camera-shop-0-000519#14
      - camera-shop-0-000881#3
  - rule: IF customer good_afternoon THEN say welcome_how_can_i_help-at-middle
    support: 52
    probability: 0.2364
    alternatives:
      good_afternoon_how_can_i_help-at-middle: 0.2227
      hi_are_you_looking_for_anything-at-middle: 0.2182
      hello_can_i_help_you-at-middle: 0.1773
    source: compiled
    evidence:
      - camera-shop-0-000000#1
      - camera-shop-0-000011#1
      - camera-shop-0-000016#1
  - rule: IF customer hi_there THEN say hi_are_you_looking_for_anything-at-middle
    support: 52
    probability: 0.2667
    alternatives:
      welcome_how_can_i_help-at-middle: 0.241
      hello_can_i_help_you-at-middle: 0.2205
      good_afternoon_how_can_i_help-at-middle: 0.1744
    source: compiled
    evidence:
      - camera-shop-0-000012#1
      - camera-shop-0-000018#1
      - camera-shop-0-000021#1
  - rule: IF customer maybe_i_ll_come_back_later THEN say of_course-at-canon
    support: 24
    probability: 0.1257
    alternatives:
      of_course-at-nikon: 0.1257
      no_problem_come_back_any_time-at-nikon: 0.1152
      sure_take_your_time-at-sony: 0.1099
    source: compiled
    evidence:
      - camera-shop-0-000004#4
      - camera-shop-0-000006#7
      - camera-shop-0-000010#13
  - rule: IF customer i_need_to_think_about_it THEN say of_course-at-canon
    support: 29
    probability: 0.1726
    alternatives:
      of_course-at-nikon: 0.125
      sure_take_your_time-at-canon: 0.125
      no_problem_come_back_any_time-at-sony: 0.119
    source: compiled
    evidence:
      - camera-shop-0-000011#22
      - camera-shop-0-000019#16
      - camera-shop-0-000038#13
  - rule: IF customer let_me_think_about_it THEN say of_course-at-nikon
    support: 23
    probability: 0.1447
    alternatives:
      of_course-at-canon: 0.1384
      no_problem_come_back_any_time-at-canon: 0.1258
      no_problem_come_back_any_time-at-sony: 0.1258
    source: compiled
    evidence:
      - camera-shop-0-000024#17
      - camera-shop-0-000027#4
      - camera-shop-0-000028#4
  - rule: IF customer i_ll_think_it_over THEN say of_course-at-nikon
    support: 20
    probability: 0.1389
    alternatives:
      no_problem_come_back_any_time-at-nikon: 0.125
      no_problem_come_back_any_time-at-sony: 0.125
      of_course-at-canon: 0.1042
    source: compiled
    evidence:
      - camera-shop-0-000009#3
      - camera-shop-0-000017#10
      - camera-shop-0-000020#4
  - rule: IF customer i_need_a_new_camera THEN say over_here_we_have_the_nikon-at-middle
    support: 46
    probability: 0.3511
    alternatives:
      we_have_three_cameras_the_nikon-at-middle: 0.2977
      over_here_we_have_the_nikon-at-counter: 0.1832
      we_have_three_cameras_the_nikon-at-counter: 0.1298
    source: compiled
    evidence:
      - camera-shop-0-000075#2
      - camera-shop-0-000099#2
      - camera-shop-0-000113#2
  - rule: IF customer right THEN say is_there_anything_else_you_d-at-canon
    support: 14
    probability: 0.1333
    alternatives:
      is_there_anything_else_you_d-at-nikon: 0.1238
      anything_else_i_can_help_with-at-canon: 0.1048
      anything_else_i_can_help_with-at-nikon: 0.1048
    source: compiled
    evidence:
      - camera-shop-0-000013#11
      - camera-shop-0-000021#3
      - camera-shop-0-000038#6
  - rule: IF customer huh THEN say anything_else_i_can_help_with-at-sony
    support: 17
    probability: 0.1589
    alternatives:
      anything_else_i_can_help_with-at-nikon: 0.1495
      is_there_anything_else_you_d-at-sony: 0.1308
      any_other_questions-at-nikon: 0.1215
    source: compiled
    evidence:
      - camera-shop-0-000011#6
      - camera-shop-0-000012#8
      - camera-shop-0-000013#16
  - rule: IF customer i_m_looking_for_a_camera THEN say we_have_three_cameras_the_nikon-at-middle
    support: 49
    probability: 0.3828
    alternatives:
      over_here_we_have_the_nikon-at-middle: 0.3594
      we_have_three_cameras_the_nikon-at-counter: 0.1172
    source: compiled
    evidence:
      - camera-shop-0-000001#2
      - camera-shop-0-000012#2
      - camera-shop-0-000022#2
  - rule: IF customer what_cameras_do_you_have THEN say over_here_we_have_the_nikon-at-middle
    support: 48
    probability: 0.3902
    alternatives:
      we_have_three_cameras_the_nikon-at-middle: 0.3415
      we_have_three_cameras_the_nikon-at-counter: 0.1301
      over_here_we_have_the_nikon-at-counter: 0.122
    source: compiled
    evidence:
      - camera-shop-0-000008#1
      - camera-shop-0-000054#3
      - camera-shop-0-000067#2
  - rule: IF customer i_see THEN say anything_else_i_can_help_with-at-nikon
    support: 15
    probability: 0.1531
    alternatives:
      any_other_questions-at-canon: 0.1224
      anything_else_i_can_help_with-at-canon: 0.1224
      is_there_anything_else_you_d-at-canon: 0.1224
    source: compiled
    evidence:
      - camera-shop-0-000021#4
      - camera-shop-0-000024#14
      - camera-shop-0-000047#10
  - rule: IF customer okay_let_s_see THEN say any_other_questions-at-nikon
    support: 18
    probability: 0.1651
    alternatives:
      anything_else_i_can_help_with-at-canon: 0.1468
      is_there_anything_else_you_d-at-nikon: 0.1193
      anything_else_i_can_help_with-at-nikon: 0.1101
    source: compiled
    evidence:
      - camera-shop-0-000006#3
      - camera-shop-0-000013#6
      - camera-shop-0-000039#4
  - rule: IF customer can_you_show_me_some_cameras THEN say we_have_three_cameras_the_nikon-at-middle
    support: 40
    probability: 0.396
    alternatives:
      over_here_we_have_the_nikon-at-middle: 0.3069
      over_here_we_have_the_nikon-at-counter: 0.198
    source: compiled
    evidence:
      - camera-shop-0-000019#3
      - camera-shop-0-000032#3
      - camera-shop-0-000047#2
  - rule: IF customer uh_huh THEN say anything_else_i_can_help_with-at-canon
    support: 14
    probability: 0.14
    alternatives:
      is_there_anything_else_you_d-at-sony: 0.14
      anything_else_i_can_help_with-at-sony: 0.11
      anything_else_i_can_help_with-at-nikon: 0.1
    source: compiled
    evidence:
      - camera-shop-0-000012#4
      - camera-shop-0-000019#12
      - camera-shop-0-000023#9
  - rule: IF customer okay THEN say anything_else_i_can_help_with-at-canon
    support: 14
    probability: 0.1538
    alternatives:
      anything_else_i_can_help_with-at-sony: 0.1429
      is_there_anything_else_you_d-at-nikon: 0.1209
    source: compiled
    evidence:
      - camera-shop-0-000013#18
      - camera-shop-0-000032#12
      - camera-shop-0-000041#4
  - rule: IF customer and_is_there_a_silver_one THEN say it_is_available_in_silver-at-nikon
    support: 16
    probability: 0.2254
    alternatives:
      it_is_available_in_silver-at-sony: 0.1831
      no_it_is_not_available_in_6-at-canon: 0.1408
      yeah_this_one_is_available_in_2-at-nikon: 0.1127
    source: compiled
    evidence:
      - camera-shop-0-000102#11
      - camera-shop-0-000112#4
      - camera-shop-0-000126#4
  - rule: IF customer and_is_there_a_silver_one, topic pink THEN say yeah_this_one_is_available_in_5-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000757#3
      - camera-shop-0-000985#7
      - camera-shop-0-001798#18
  - rule: IF customer is_there_a_pink_one THEN say it_is_available_in_pink-at-nikon
    support: 11
    probability: 0.1618
    alternatives:
      no_it_is_not_available_in_2-at-canon: 0.1618
      no_unfortunately_this_one_is_not_18-at-canon: 0.1618
      yeah_this_one_is_available_in_5-at-nikon: 0.1176
    source: compiled
    evidence:
      - camera-shop-0-000015#3
      - camera-shop-0-000053#4
      - camera-shop-0-000079#7
  - rule: IF customer i_m_just_browsing THEN say okay_let_me_know_if_you-at-middle
    support: 12
    probability: 0.2791
    alternatives:
      no_problem_i_ll_be_at-at-middle: 0.2326
      sure_take_your_time_let_me-at-middle: 0.186
      sure_take_your_time_let_me-at-counter: 0.1163
    source: compiled
    evidence:
      - camera-shop-0-000002#1
      - camera-shop-0-000007#2
      - camera-shop-0-000032#22
  - rule: IF customer i_m_just_browsing, topic camera THEN say sure_take_your_time_let_me-at-counter
    support: 5
    probability: 0.4545
    alternatives:
      no_problem_i_ll_be_at-at-counter: 0.3636
      okay_let_me_know_if_you-at-counter: 0.1818
    source: compiled
    evidence:
      - camera-shop-0-000002#1
      - camera-shop-0-000032#22
      - camera-shop-0-000084#1
  - rule: IF customer i_m_just_browsing, topic popular THEN say this_is_the_canon_it_is-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000342#11
      - camera-shop-0-000966#5
      - camera-shop-0-001251#16
  - rule: IF customer and_can_i_take_long_exposure THEN say no_it_is_not_able_to-at-nikon
    support: 8
    probability: 0.1818
    alternatives:
      not_really_no-at-nikon: 0.1364
      yes_it_is_able_to_do-at-sony: 0.1364
      yes_it_is_able_to_do-at-canon: 0.1136
    source: compiled
    evidence:
      - camera-shop-0-000008#6
      - camera-shop-0-000057#2
      - camera-shop-0-000077#5
  - rule: IF customer and_can_i_take_long_exposure, topic camera THEN say yes_it_is_able_to_do_4-at-canon
    support: 4
    probability: 0.4
    alternatives:
      yeah_this_one_is_able_to-at-canon: 0.2
      yeah_this_one_is_able_to-at-sony: 0.2
      yes_it_is_able_to_do-at-sony: 0.2
    source: compiled
    evidence:
      - camera-shop-0-000162#7
      - camera-shop-0-000236#6
      - camera-shop-0-000279#18
  - rule: IF customer and_can_i_take_long_exposure, topic pink THEN say yes_it_is_able_to_do-at-canon
    support: 5
    probability: 0.625
    alternatives:
      yes_it_is_able_to_do_2-at-sony: 0.375
    source: compiled
    evidence:
      - camera-shop-0-000008#6
      - camera-shop-0-000077#5
      - camera-shop-0-000113#7
  - rule: IF customer and_can_i_take_long_exposure, topic think THEN say yes_it_is_able_to_do_2-at-canon
    support: 3
    probability: 0.6
    alternatives:
      yes_it_is_able_to_do_3-at-canon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000112#9
      - camera-shop-0-000359#7
      - camera-shop-0-000403#6
  - rule: IF customer i_often_travel_between_tokyo_and THEN say great_let_s_have_a_look-at-middle
    support: 5
    probability: 0.1724
    alternatives:
      okay_i_see-at-middle: 0.1379
      okay_let_me_show_you-at-middle: 0.1379
      okay_i_see-at-counter: 0.1034
    source: compiled
    evidence:
      - camera-shop-0-000012#22
      - camera-shop-0-000023#1
      - camera-shop-0-000023#3
  - rule: IF customer i_often_travel_between_tokyo_and, topic pink THEN say let_me_introduce_the_sony-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000313#8
      - camera-shop-0-001559#11
      - camera-shop-0-001682#6
  - rule: IF customer just_looking_thanks THEN say no_problem_i_ll_be_at-at-middle
    support: 16
    probability: 0.32
    alternatives:
      okay_let_me_know_if_you-at-middle: 0.26
      sure_take_your_time_let_me-at-middle: 0.2
      okay_let_me_know_if_you-at-counter: 0.12
    source: compiled
    evidence:
      - camera-shop-0-000027#1
      - camera-shop-0-000040#1
      - camera-shop-0-000062#2
  - rule: IF customer are_there_scene_modes_on_this THEN say not_really_no-at-canon
    support: 7
    probability: 0.2333
    alternatives:
      no_it_is_not_full_of_2-at-canon: 0.2
      it_is_full_of_preset_modes-at-sony: 0.1667
      no_unfortunately_this_one_is_not_7-at-canon: 0.1667
    source: compiled
    evidence:
      - camera-shop-0-000022#9
      - camera-shop-0-000052#7
      - camera-shop-0-000053#2
  - rule: IF customer are_there_scene_modes_on_this, topic huh THEN say yes_it_is_full_of_preset_4-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000166#13
      - camera-shop-0-000190#7
      - camera-shop-0-000845#17
  - rule: IF customer are_there_scene_modes_on_this, topic think THEN say no_it_is_not_full_of_2-at-canon
    support: 6
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000639#12
      - camera-shop-0-001066#13
      - camera-shop-0-001282#14
  - rule: IF customer i_m_just_having_a_look THEN say no_problem_i_ll_be_at-at-middle
    support: 18
    probability: 0.45
    alternatives:
      okay_let_me_know_if_you-at-middle: 0.225
      sure_take_your_time_let_me-at-middle: 0.225
    source: compiled
    evidence:
      - camera-shop-0-000102#2
      - camera-shop-0-000161#2
      - camera-shop-0-000175#2
  - rule: IF customer i_m_just_having_a_look, topic camera THEN say no_problem_i_ll_be_at-at-counter
    support: 2
    probability: 0.5
    alternatives:
      sure_take_your_time_let_me-at-counter: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000317#2
      - camera-shop-0-000636#1
      - camera-shop-0-001054#1
  - rule: IF customer tell_make_about_the THEN say it_is_full_of_artistic_modes-at-sony
    support: 3
    probability: 0.1765
    alternatives:
      is_there_anything_else_you_d-at-nikon: 0.1176
      no_problem_come_back_any_time-at-sony: 0.1176
      no_unfortunately_this_one_is_not_5-at-canon: 0.1176
    source: compiled
    evidence:
      - camera-shop-0-000014#4
      - camera-shop-0-000024#2
      - camera-shop-0-000050#4
  - rule: IF customer tell_make_about_the, topic camera THEN say okay_i_see-at-counter
    support: 2
    probability: 0.5
    alternatives:
      welcome_how_can_i_help-at-middle: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000050#4
      - camera-shop-0-000052#13
      - camera-shop-0-000081#11
  - rule: IF customer tell_make_about_the, topic huh THEN say is_there_anything_else_you_d-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000108#16
      - camera-shop-0-000258#3
      - camera-shop-0-000496#19
  - rule: IF customer tell_make_about_the, topic think THEN say no_problem_come_back_any_time-at-sony
    support: 2
    probability: 0.5
    alternatives:
      thank_you_i_ll_get_one-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000014#4
      - camera-shop-0-000203#4
      - camera-shop-0-000323#5
  - rule: IF customer tell_make_about_the, topic most THEN say this_is_the_nikon_it_is-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000024#2
      - camera-shop-0-000845#3
  - rule: IF customer i_m_an_expert_user THEN say sure_i_have_just_the_thing-at-middle
    support: 8
    probability: 0.2759
    alternatives:
      okay_i_see-at-middle: 0.2069
      okay_i_see-at-counter: 0.1379
      great_let_s_have_a_look-at-middle: 0.1034
    source: compiled
    evidence:
      - camera-shop-0-000104#5
      - camera-shop-0-000249#1
      - camera-shop-0-000260#1
  - rule: IF customer i_want_to_buy_the_canon THEN say excellent_choice_let_s_go_to-at-canon
    support: 12
    probability: 0.375
    alternatives:
      thank_you_i_ll_get_one-at-canon: 0.3125
      great_i_ll_ring_you_up-at-canon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000057#8
      - camera-shop-0-000058#6
      - camera-shop-0-000176#20
  - rule: IF customer i_want_to_buy_the_canon, topic buy THEN say excellent_choice_let_s_go_to-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000057#8
      - camera-shop-0-000254#5
      - camera-shop-0-000692#14
  - rule: IF customer for_my_art_school_projects THEN say great_let_s_have_a_look-at-counter
    support: 8
    probability: 0.2162
    alternatives:
      sure_i_have_just_the_thing-at-middle: 0.1892
      great_let_s_have_a_look-at-middle: 0.1622
      okay_i_see-at-middle: 0.1622
    source: compiled
    evidence:
      - camera-shop-0-000113#1
      - camera-shop-0-000190#2
      - camera-shop-0-000203#1
  - rule: IF customer i_ve_never_had_a_real THEN say okay_i_see-at-middle
    support: 8
    probability: 0.3077
    alternatives:
      okay_let_me_show_you-at-middle: 0.2308
      sure_i_have_just_the_thing-at-middle: 0.2308
    source: compiled
    evidence:
      - camera-shop-0-000010#2
      - camera-shop-0-000058#2
      - camera-shop-0-000244#10
  - rule: IF customer i_love_outdoor_photography THEN say great_let_s_have_a_look-at-middle
    support: 6
    probability: 0.2222
    alternatives:
      okay_let_me_show_you-at-middle: 0.2222
      okay_i_see-at-middle: 0.1852
      okay_i_see-at-counter: 0.1481
    source: compiled
    evidence:
      - camera-shop-0-000123#4
      - camera-shop-0-000135#2
      - camera-shop-0-000213#7
  - rule: IF customer tell_me_about_the_canon THEN say this_is_the_canon_it_is-at-canon
    support: 14
    probability: 0.3684
    alternatives:
      the_canon_is_one_of_our-at-canon: 0.3421
      let_me_introduce_the_canon-at-canon: 0.2368
    source: compiled
    evidence:
      - camera-shop-0-000018#3
      - camera-shop-0-000056#8
      - camera-shop-0-000069#3
  - rule: IF customer mostly_photos_of_my_kids_and THEN say okay_let_me_show_you-at-middle
    support: 11
    probability: 0.3143
    alternatives:
      great_let_s_have_a_look-at-middle: 0.2
      okay_i_see-at-middle: 0.1429
      sure_i_have_just_the_thing-at-middle: 0.1143
    source: compiled
    evidence:
      - camera-shop-0-000098#1
      - camera-shop-0-000159#2
      - camera-shop-0-000186#2
  - rule: IF customer i_want_a_camera_for_my THEN say okay_let_me_show_you-at-middle
    support: 7
    probability: 0.2692
    alternatives:
      great_let_s_have_a_look-at-middle: 0.1923
      okay_i_see-at-middle: 0.1538
      okay_let_me_show_you-at-counter: 0.1154
    source: compiled
    evidence:
      - camera-shop-0-000015#2
      - camera-shop-0-000104#1
      - camera-shop-0-000180#1
  - rule: IF customer mostly_simple_snapshots THEN say great_let_s_have_a_look-at-middle
    support: 4
    probability: 0.1905
    alternatives:
      sure_i_have_just_the_thing-at-middle: 0.1905
      not_really_no-at-canon: 0.1429
      okay_let_me_show_you-at-counter: 0.1429
    source: compiled
    evidence:
      - camera-shop-0-000005#6
      - camera-shop-0-000028#2
      - camera-shop-0-000100#2
  - rule: IF customer for_family_pictures THEN say great_let_s_have_a_look-at-middle
    support: 6
    probability: 0.25
    alternatives:
      okay_let_me_show_you-at-middle: 0.25
      okay_i_see-at-middle: 0.2083
      sure_i_have_just_the_thing-at-middle: 0.2083
    source: compiled
    evidence:
      - camera-shop-0-000019#15
      - camera-shop-0-000041#2
      - camera-shop-0-000436#2
  - rule: IF customer i_don_t_know_much_about THEN say okay_i_see-at-middle
    support: 7
    probability: 0.25
    alternatives:
      okay_let_me_show_you-at-middle: 0.25
      great_let_s_have_a_look-at-counter: 0.1429
      great_let_s_have_a_look-at-middle: 0.1429
    source: compiled
    evidence:
      - camera-shop-0-000000#5
      - camera-shop-0-000033#2
      - camera-shop-0-000081#2
  - rule: IF customer how_is_the_iso_on_this THEN say yes_it_is_great_at_high-at-canon
    support: 8
    probability: 0.2963
    alternatives:
      no_unfortunately_this_one_is_not_3-at-sony: 0.2222
      not_really_no-at-sony: 0.1852
      no_it_is_not_great_at-at-nikon: 0.1111
    source: compiled
    evidence:
      - camera-shop-0-000039#14
      - camera-shop-0-000176#10
      - camera-shop-0-000182#10
  - rule: IF customer how_is_the_iso_on_this, topic camera THEN say not_really_no-at-sony
    support: 4
    probability: 0.3636
    alternatives:
      no_unfortunately_this_one_is_not_3-at-sony: 0.2727
      no_it_is_not_great_at-at-nikon: 0.1818
      no_unfortunately_this_one_is_not_3-at-nikon: 0.1818
    source: compiled
    evidence:
      - camera-shop-0-000365#14
      - camera-shop-0-000481#4
      - camera-shop-0-000491#12
  - rule: IF customer how_is_the_iso_on_this, topic huh THEN say not_really_no-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000039#14
      - camera-shop-0-000176#10
      - camera-shop-0-000746#8
  - rule: IF customer and_are_there_art_filters_on THEN say no_unfortunately_this_one_is_not_5-at-canon
    support: 5
    probability: 0.1667
    alternatives:
      not_really_no-at-canon: 0.1333
      yeah_this_one_is_full_of_3-at-sony: 0.1333
      it_is_full_of_artistic_modes-at-sony: 0.1
    source: compiled
    evidence:
      - camera-shop-0-000077#4
      - camera-shop-0-000202#5
      - camera-shop-0-000230#6
  - rule: IF customer and_are_there_art_filters_on, topic huh THEN say yes_it_is_full_of_artistic_4-at-sony
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000202#5
      - camera-shop-0-000801#5
      - camera-shop-0-001458#6
  - rule: IF customer and_are_there_art_filters_on, topic think THEN say no_it_is_not_full_of-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001187#11
      - camera-shop-0-001398#11
      - camera-shop-0-001912#12
  - rule: IF customer tell_me_about_this_nikon THEN say let_me_introduce_the_nikon-at-nikon
    support: 10
    probability: 0.303
    alternatives:
      the_nikon_is_one_of_our-at-nikon: 0.303
      this_is_the_nikon_it_is-at-nikon: 0.2727
    source: compiled
    evidence:
      - camera-shop-0-000074#3
      - camera-shop-0-000239#5
      - camera-shop-0-000241#5
  - rule: IF customer tell_me_about_this_nikon, topic popular THEN say the_canon_is_one_of_our-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000239#5
      - camera-shop-0-000584#4
      - camera-shop-0-000701#2
  - rule: IF customer can_you_tell_me_about_the THEN say the_canon_is_one_of_our-at-canon
    support: 11
    probability: 0.3235
    alternatives:
      this_is_the_canon_it_is-at-canon: 0.3235
      let_me_introduce_the_canon-at-canon: 0.2353
    source: compiled
    evidence:
      - camera-shop-0-000014#6
      - camera-shop-0-000141#3
      - camera-shop-0-000158#7
  - rule: IF customer use_me THEN say hi_are_you_looking_for_anything-at-middle
    support: 2
    probability: 0.5
    alternatives:
      welcome_how_can_i_help-at-middle: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000091#9
      - camera-shop-0-000170#7
      - camera-shop-0-000239#9
  - rule: IF customer how_good_is_the_autofocus_on THEN say yes_it_is_equipped_with_many-at-sony
    support: 7
    probability: 0.25
    alternatives:
      yes_it_is_equipped_with_many-at-nikon: 0.1786
      no_it_is_not_equipped_with_2-at-canon: 0.1071
      yeah_this_one_is_equipped_with-at-nikon: 0.1071
    source: compiled
    evidence:
      - camera-shop-0-000014#9
      - camera-shop-0-000033#8
      - camera-shop-0-000098#5
  - rule: IF customer how_good_is_the_autofocus_on, topic camera THEN say no_it_is_not_equipped_with_2-at-canon
    support: 3
    probability: 0.1875
    alternatives:
      yeah_this_one_is_equipped_with-at-nikon: 0.1875
      it_quite_with_many_autofocus_points-at-sony: 0.125
      yeah_this_one_is_equipped_with-at-sony: 0.125
    source: compiled
    evidence:
      - camera-shop-0-000014#9
      - camera-shop-0-000098#5
      - camera-shop-0-000150#3
  - rule: IF customer how_good_is_the_autofocus_on, topic huh THEN say yes_it_is_equipped_with_many-at-nikon
    support: 5
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000310#6
      - camera-shop-0-000336#15
      - camera-shop-0-000697#4
  - rule: IF customer okay_i_think_i_ll_buy THEN say great_i_ll_ring_you_up-at-canon
    support: 13
    probability: 0.3421
    alternatives:
      thank_you_i_ll_get_one-at-canon: 0.3158
      excellent_choice_let_s_go_to-at-canon: 0.2895
    source: compiled
    evidence:
      - camera-shop-0-000067#8
      - camera-shop-0-000075#8
      - camera-shop-0-000109#11
  - rule: IF customer can_you_tell_me_about_the_2 THEN say let_me_introduce_the_nikon-at-nikon
    support: 11
    probability: 0.3793
    alternatives:
      this_is_the_nikon_it_is-at-nikon: 0.3448
      the_nikon_is_one_of_our-at-nikon: 0.2759
    source: compiled
    evidence:
      - camera-shop-0-000134#2
      - camera-shop-0-000256#3
      - camera-shop-0-000261#3
  - rule: IF customer i_m_a_beginner_with_cameras THEN say okay_let_me_show_you-at-middle
    support: 9
    probability: 0.3
    alternatives:
      okay_i_see-at-middle: 0.2
      sure_i_have_just_the_thing-at-middle: 0.1667
      great_let_s_have_a_look-at-counter: 0.1333
    source: compiled
    evidence:
      - camera-shop-0-000048#2
      - camera-shop-0-000120#2
      - camera-shop-0-000142#2
  - rule: IF customer um_does_this_have_preset_modes THEN say not_really_no-at-canon
    support: 6
    probability: 0.5455
    alternatives:
      it_is_full_of_preset_modes-at-nikon: 0.2727
      yeah_this_one_is_full_of-at-nikon: 0.1818
    source: compiled
    evidence:
      - camera-shop-0-000139#3
      - camera-shop-0-000162#13
      - camera-shop-0-000176#18
  - rule: IF customer and_can_i_control_everything_manually THEN say no_unfortunately_this_one_is_not_10-at-nikon
    support: 4
    probability: 0.1905
    alternatives:
      it_is_fully_manual_if_you-at-canon: 0.1429
      it_is_fully_manual_if_you-at-sony: 0.1429
      yes_it_is_fully_manual_if-at-sony: 0.1429
    source: compiled
    evidence:
      - camera-shop-0-000063#8
      - camera-shop-0-000105#3
      - camera-shop-0-000190#11
  - rule: IF customer and_can_i_control_everything_manually, topic camera THEN say it_is_fully_manual_if_you-at-canon
    support: 2
    probability: 0.3333
    alternatives:
      it_is_fully_manual_if_you-at-sony: 0.3333
      yes_it_is_fully_manual_if-at-sony: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000063#8
      - camera-shop-0-000190#11
      - camera-shop-0-000297#16
  - rule: IF customer and_can_i_control_everything_manually, topic think THEN say yes_it_is_fully_manual_if-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000953#14
      - camera-shop-0-001251#12
      - camera-shop-0-001481#5
  - rule: IF customer can_you_tell_me_about_the_3 THEN say let_me_introduce_the_sony-at-sony
    support: 9
    probability: 0.3
    alternatives:
      this_is_the_sony_it_is-at-sony: 0.3
      the_sony_is_one_of_our-at-sony: 0.2667
    source: compiled
    evidence:
      - camera-shop-0-000032#13
      - camera-shop-0-000110#3
      - camera-shop-0-000136#2
  - rule: IF customer mostly_hiking_and_landscape_pictures THEN say sure_i_have_just_the_thing-at-middle
    support: 8
    probability: 0.4
    alternatives:
      okay_i_see-at-middle: 0.2
      great_let_s_have_a_look-at-middle: 0.15
      okay_let_me_show_you-at-middle: 0.15
    source: compiled
    evidence:
      - camera-shop-0-000027#2
      - camera-shop-0-000069#2
      - camera-shop-0-000147#2
  - rule: IF customer what_s_this_nikon_like THEN say the_nikon_is_one_of_our-at-nikon
    support: 12
    probability: 0.4615
    alternatives:
      this_is_the_nikon_it_is-at-nikon: 0.2692
      let_me_introduce_the_nikon-at-nikon: 0.1923
    source: compiled
    evidence:
      - camera-shop-0-000010#8
      - camera-shop-0-000055#1
      - camera-shop-0-000067#5
  - rule: IF customer thanks THEN say have_a_nice_day-at-canon
    support: 3
    probability: 0.15
    alternatives:
      thanks_for_stopping_by-at-nikon: 0.15
      good_afternoon_how_can_i_help-at-middle: 0.1
      great_thanks_for_your_time_have-at-nikon: 0.1
    source: compiled
    evidence:
      - camera-shop-0-000066#2
      - camera-shop-0-000241#8
      - camera-shop-0-000267#1
  - rule: IF customer thanks, topic buy THEN say great_thanks_for_your_time_have-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000500#4
      - camera-shop-0-000537#10
      - camera-shop-0-000545#4
  - rule: IF customer thanks, topic camera THEN say good_afternoon_how_can_i_help-at-middle
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000267#1
      - camera-shop-0-000656#1
      - camera-shop-0-000943#3
  - rule: IF customer tell_me_about_the_sony_alpha THEN say the_sony_is_one_of_our-at-sony
    support: 12
    probability: 0.4444
    alternatives:
      this_is_the_sony_it_is-at-sony: 0.3333
      let_me_introduce_the_sony-at-sony: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000220#5
      - camera-shop-0-000288#5
      - camera-shop-0-000338#2
  - rule: IF customer what_s_the_sony_like THEN say this_is_the_sony_it_is-at-sony
    support: 11
    probability: 0.3793
    alternatives:
      the_sony_is_one_of_our-at-sony: 0.3103
      let_me_introduce_the_sony-at-sony: 0.1724
    source: compiled
    evidence:
      - camera-shop-0-000035#3
      - camera-shop-0-000147#4
      - camera-shop-0-000235#3
  - rule: IF customer i_want_to_buy_the_nikon THEN say excellent_choice_let_s_go_to-at-nikon
    support: 13
    probability: 0.4483
    alternatives:
      great_i_ll_ring_you_up-at-nikon: 0.3103
      thank_you_i_ll_get_one-at-nikon: 0.1724
    source: compiled
    evidence:
      - camera-shop-0-000001#7
      - camera-shop-0-000008#12
      - camera-shop-0-000043#8
  - rule: IF customer i_just_want_to_take_simple THEN say sure_i_have_just_the_thing-at-middle
    support: 8
    probability: 0.3636
    alternatives:
      great_let_s_have_a_look-at-middle: 0.2273
      okay_i_see-at-counter: 0.1818
      okay_let_me_show_you-at-middle: 0.1364
    source: compiled
    evidence:
      - camera-shop-0-000180#2
      - camera-shop-0-000239#1
      - camera-shop-0-000515#1
  - rule: IF customer mostly_sports_and_action THEN say okay_i_see-at-middle
    support: 7
    probability: 0.3333
    alternatives:
      great_let_s_have_a_look-at-middle: 0.2381
      sure_i_have_just_the_thing-at-middle: 0.2381
    source: compiled
    evidence:
      - camera-shop-0-000000#2
      - camera-shop-0-000078#2
      - camera-shop-0-000216#2
  - rule: IF customer i_travel_a_lot_for_work THEN say sure_i_have_just_the_thing-at-middle
    support: 5
    probability: 0.3125
    alternatives:
      great_let_s_have_a_look-at-middle: 0.1875
      okay_i_see-at-middle: 0.1875
      okay_let_me_show_you-at-middle: 0.1875
    source: compiled
    evidence:
      - camera-shop-0-000002#5
      - camera-shop-0-000042#2
      - camera-shop-0-000086#2
  - rule: IF customer is_there_a_white_version_of THEN say it_is_available_in_white-at-sony
    support: 9
    probability: 0.4286
    alternatives:
      not_really_no-at-canon: 0.1905
      not_really_no-at-nikon: 0.1905
    source: compiled
    evidence:
      - camera-shop-0-000032#21
      - camera-shop-0-000062#12
      - camera-shop-0-000119#8
  - rule: IF customer is_there_a_white_version_of, topic huh THEN say not_really_no-at-nikon
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000620#7
      - camera-shop-0-000968#7
      - camera-shop-0-001489#7
  - rule: IF customer what_s_the_canon_like THEN say let_me_introduce_the_canon-at-canon
    support: 13
    probability: 0.5417
    alternatives:
      this_is_the_canon_it_is-at-canon: 0.25
      the_canon_is_one_of_our-at-canon: 0.2083
    source: compiled
    evidence:
      - camera-shop-0-000055#7
      - camera-shop-0-000119#3
      - camera-shop-0-000205#4
  - rule: IF customer i_want_to_take_pictures_of THEN say sure_i_have_just_the_thing-at-middle
    support: 6
    probability: 0.2222
    alternatives:
      okay_i_see-at-middle: 0.1852
      okay_let_me_show_you-at-middle: 0.1852
      great_let_s_have_a_look-at-middle: 0.1481
    source: compiled
    evidence:
      - camera-shop-0-000071#2
      - camera-shop-0-000131#2
      - camera-shop-0-000172#2
  - rule: IF customer think_her_which THEN say let_me_introduce_the_nikon-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      thank_you_for_coming-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000173#10
      - camera-shop-0-000182#2
      - camera-shop-0-000215#1
  - rule: IF customer think_her_which, topic think THEN say thank_you_for_coming-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000241#12
      - camera-shop-0-000311#10
      - camera-shop-0-000965#10
  - rule: IF customer nothing_fancy_just_everyday_photos THEN say sure_i_have_just_the_thing-at-middle
    support: 8
    probability: 0.3636
    alternatives:
      okay_i_see-at-counter: 0.1818
      okay_let_me_show_you-at-middle: 0.1818
      great_let_s_have_a_look-at-middle: 0.1364
    source: compiled
    evidence:
      - camera-shop-0-000001#1
      - camera-shop-0-000018#2
      - camera-shop-0-000079#2
  - rule: IF customer is_this_one_easy_to_just THEN say no_unfortunately_this_one_is_not-at-canon
    support: 5
    probability: 0.2174
    alternatives:
      not_really_no-at-canon: 0.1304
      yeah_this_one_is_a_point-at-nikon: 0.1304
    source: compiled
    evidence:
      - camera-shop-0-000052#8
      - camera-shop-0-000125#7
      - camera-shop-0-000131#5
  - rule: IF customer is_this_one_easy_to_just, topic pink THEN say no_unfortunately_this_one_is_not-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000408#5
      - camera-shop-0-000548#12
      - camera-shop-0-000667#8
  - rule: IF customer is_this_one_easy_to_just, topic think THEN say not_really_no-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000201#7
      - camera-shop-0-000720#9
      - camera-shop-0-001113#16
  - rule: IF customer tell_me_about_the_nikon THEN say this_is_the_nikon_it_is-at-nikon
    support: 10
    probability: 0.3846
    alternatives:
      the_nikon_is_one_of_our-at-nikon: 0.3462
      let_me_introduce_the_nikon-at-nikon: 0.2692
    source: compiled
    evidence:
      - camera-shop-0-000013#22
      - camera-shop-0-000075#3
      - camera-shop-0-000141#13
  - rule: IF customer what_s_the_coolpix_like THEN say this_is_the_nikon_it_is-at-nikon
    support: 10
    probability: 0.4348
    alternatives:
      let_me_introduce_the_nikon-at-nikon: 0.3913
      the_nikon_is_one_of_our-at-nikon: 0.1739
    source: compiled
    evidence:
      - camera-shop-0-000107#3
      - camera-shop-0-000109#5
      - camera-shop-0-000193#1
  - rule: IF customer i_take_a_lot_of_pictures THEN say okay_let_me_show_you-at-middle
    support: 6
    probability: 0.2727
    alternatives:
      great_let_s_have_a_look-at-middle: 0.1818
      sure_i_have_just_the_thing-at-middle: 0.1818
    source: compiled
    evidence:
      - camera-shop-0-000106#1
      - camera-shop-0-000157#5
      - camera-shop-0-000236#2
  - rule: IF customer i_like_taking_pictures_at_night THEN say okay_let_me_show_you-at-middle
    support: 7
    probability: 0.3043
    alternatives:
      sure_i_have_just_the_thing-at-counter: 0.2174
      sure_i_have_just_the_thing-at-middle: 0.1304
    source: compiled
    evidence:
      - camera-shop-0-000065#2
      - camera-shop-0-000156#1
      - camera-shop-0-000181#2
  - rule: IF customer i_go_to_art_school_and THEN say okay_i_see-at-middle
    support: 6
    probability: 0.25
    alternatives:
      okay_let_me_show_you-at-middle: 0.25
      great_let_s_have_a_look-at-middle: 0.1667
    source: compiled
    evidence:
      - camera-shop-0-000091#2
      - camera-shop-0-000127#2
      - camera-shop-0-000162#1
  - rule: IF customer i_want_to_photograph_sports THEN say okay_i_see-at-middle
    support: 10
    probability: 0.4167
    alternatives:
      sure_i_have_just_the_thing-at-middle: 0.2083
      okay_let_me_show_you-at-middle: 0.125
    source: compiled
    evidence:
      - camera-shop-0-000046#2
      - camera-shop-0-000111#2
      - camera-shop-0-000145#1
  - rule: IF customer nighttime THEN say any_other_questions-at-nikon
    support: 2
    probability: 0.3333
    alternatives:
      let_me_introduce_the_canon-at-canon: 0.3333
      yes_it_is_equipped_with_many-at-sony: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000061#4
      - camera-shop-0-000252#4
      - camera-shop-0-000291#9
  - rule: IF customer nighttime, topic pink THEN say yes_it_is_equipped_with_many-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000602#9
      - camera-shop-0-000871#2
      - camera-shop-0-001194#5
  - rule: IF customer nighttime, topic popular THEN say let_me_introduce_the_canon-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000252#4
      - camera-shop-0-001079#2
      - camera-shop-0-001830#5
  - rule: IF customer how_many_autofocus_points_does_this THEN say yes_it_is_equipped_with_many-at-nikon
    support: 5
    probability: 0.2778
    alternatives:
      no_it_is_not_equipped_with_2-at-canon: 0.2222
      no_unfortunately_this_one_is_not_15-at-canon: 0.1667
      not_really_no-at-canon: 0.1111
    source: compiled
    evidence:
      - camera-shop-0-000060#16
      - camera-shop-0-000128#6
      - camera-shop-0-000273#7
  - rule: IF customer how_many_autofocus_points_does_this, topic camera THEN say no_it_is_not_equipped_with_2-at-canon
    support: 3
    probability: 0.6
    alternatives:
      yeah_this_one_is_equipped_with-at-sony: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000415#11
      - camera-shop-0-000425#7
      - camera-shop-0-000590#4
  - rule: IF customer how_many_autofocus_points_does_this, topic pink THEN say yes_it_is_equipped_with_many-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000273#7
      - camera-shop-0-000297#15
      - camera-shop-0-000990#4
  - rule: IF customer i_ll_take_the_sony THEN say thank_you_i_ll_get_one-at-sony
    support: 8
    probability: 0.3478
    alternatives:
      excellent_choice_let_s_go_to-at-sony: 0.3043
      great_i_ll_ring_you_up-at-sony: 0.2609
    source: compiled
    evidence:
      - camera-shop-0-000063#34
      - camera-shop-0-000087#7
      - camera-shop-0-000211#8
  - rule: IF customer i_ll_take_the_sony, topic think THEN say thank_you_i_ll_get_for-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001266#6
      - camera-shop-0-001491#8
  - rule: IF customer thank_would_very_much THEN say not_really_no-at-sony
    support: 2
    probability: 0.5
    alternatives:
      thank_you_for_coming-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000202#4
      - camera-shop-0-000236#11
      - camera-shop-0-000301#2
  - rule: IF customer i_shoot_a_lot_of_night THEN say great_let_s_have_a_look-at-middle
    support: 6
    probability: 0.2609
    alternatives:
      okay_let_me_show_you-at-middle: 0.2174
      okay_i_see-at-middle: 0.1739
      okay_i_see-at-counter: 0.1304
    source: compiled
    evidence:
      - camera-shop-0-000061#2
      - camera-shop-0-000132#2
      - camera-shop-0-000491#2
  - rule: IF customer can_i_control_everything_manually_on THEN say no_unfortunately_this_one_is_not_10-at-nikon
    support: 5
    probability: 0.2632
    alternatives:
      no_it_is_not_fully_manual-at-nikon: 0.2105
      not_really_no-at-nikon: 0.2105
      it_is_fully_manual_if_you-at-canon: 0.1579
    source: compiled
    evidence:
      - camera-shop-0-000010#9
      - camera-shop-0-000013#4
      - camera-shop-0-000162#16
  - rule: IF customer can_i_control_everything_manually_on, topic camera THEN say it_is_fully_manual_if_you-at-canon
    support: 2
    probability: 0.3333
    alternatives:
      no_unfortunately_this_one_is_not_10-at-nikon: 0.3333
      yes_it_is_fully_manual_if-at-sony: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000013#4
      - camera-shop-0-000162#16
      - camera-shop-0-000350#3
  - rule: IF customer can_i_control_everything_manually_on, topic huh THEN say not_really_no-at-nikon
    support: 4
    probability: 0.6667
    alternatives:
      no_it_is_not_fully_manual-at-nikon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000380#5
      - camera-shop-0-000505#6
      - camera-shop-0-000572#17
  - rule: IF customer does_this_have_full_manual_control THEN say it_is_fully_manual_if_you-at-canon
    support: 7
    probability: 0.4667
    alternatives:
      any_other_questions-at-sony: 0.1333
      it_is_fully_manual_if_you-at-sony: 0.1333
      no_it_is_not_fully_manual-at-nikon: 0.1333
    source: compiled
    evidence:
      - camera-shop-0-000138#4
      - camera-shop-0-000198#5
      - camera-shop-0-000208#11
  - rule: IF customer does_this_have_full_manual_control, topic camera THEN say no_it_is_not_fully_manual-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000138#4
      - camera-shop-0-001210#7
      - camera-shop-0-001419#1
  - rule: IF customer does_this_have_full_manual_control, topic huh THEN say any_other_questions-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000230#8
      - camera-shop-0-000336#6
      - camera-shop-0-000414#5
  - rule: IF customer i_want_to_take_pictures_of_2 THEN say sure_i_have_just_the_thing-at-middle
    support: 9
    probability: 0.5
    alternatives:
      okay_let_me_show_you-at-middle: 0.2778
      okay_i_see-at-middle: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000006#1
      - camera-shop-0-000060#2
      - camera-shop-0-000095#2
  - rule: IF customer does_this_one_have_retouch_expert THEN say great_let_s_have_a_look-at-middle
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000157#10
      - camera-shop-0-000227#11
      - camera-shop-0-000246#6
  - rule: IF customer um_does_that_one_have_preset THEN say no_unfortunately_this_one_is_not_7-at-canon
    support: 5
    probability: 0.3125
    alternatives:
      not_really_no-at-canon: 0.1875
      it_is_full_of_preset_modes-at-sony: 0.125
      no_it_is_not_full_of_2-at-canon: 0.125
    source: compiled
    evidence:
      - camera-shop-0-000188#6
      - camera-shop-0-000276#5
      - camera-shop-0-000278#13
  - rule: IF customer um_does_that_one_have_preset, topic popular THEN say not_really_no-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000461#7
      - camera-shop-0-001131#21
      - camera-shop-0-001152#4
  - rule: IF customer um_does_that_one_have_preset, topic most THEN say yes_it_is_full_of_preset-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001107#5
      - camera-shop-0-001885#9
  - rule: IF customer mostly_nighttime_photography THEN say okay_i_see-at-middle
    support: 5
    probability: 0.25
    alternatives:
      okay_let_me_show_you-at-middle: 0.25
      sure_i_have_just_the_thing-at-middle: 0.2
      great_let_s_have_a_look-at-middle: 0.15
    source: compiled
    evidence:
      - camera-shop-0-000063#2
      - camera-shop-0-000261#1
      - camera-shop-0-000306#2
  - rule: IF customer i_ll_take_the_canon_eos THEN say excellent_choice_let_s_go_to-at-canon
    support: 7
    probability: 0.3333
    alternatives:
      great_i_ll_ring_you_up-at-canon: 0.3333
      thank_you_i_ll_get_one-at-canon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000127#15
      - camera-shop-0-000134#6
      - camera-shop-0-000240#9
  - rule: IF customer and_can_i_get_this_in THEN say not_really_no-at-canon
    support: 6
    probability: 0.375
    alternatives:
      no_it_is_not_available_in-at-canon: 0.1875
      yeah_this_one_is_available_in_7-at-nikon: 0.1875
      yes_it_is_available_in_black-at-nikon: 0.125
    source: compiled
    evidence:
      - camera-shop-0-000002#8
      - camera-shop-0-000059#4
      - camera-shop-0-000112#8
  - rule: IF customer and_can_i_get_this_in, topic camera THEN say yes_it_is_available_in_black-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000002#8
      - camera-shop-0-000449#3
      - camera-shop-0-000967#4
  - rule: IF customer can_you_tell_me_about_this THEN say the_nikon_is_one_of_our-at-nikon
    support: 11
    probability: 0.5
    alternatives:
      let_me_introduce_the_nikon-at-nikon: 0.3636
      this_is_the_nikon_it_is-at-nikon: 0.1364
    source: compiled
    evidence:
      - camera-shop-0-000088#12
      - camera-shop-0-000113#26
      - camera-shop-0-000192#3
  - rule: IF customer mostly_photos_of_my_pets THEN say great_let_s_have_a_look-at-middle
    support: 6
    probability: 0.24
    alternatives:
      okay_i_see-at-middle: 0.24
      okay_i_see-at-counter: 0.12
      okay_let_me_show_you-at-middle: 0.12
    source: compiled
    evidence:
      - camera-shop-0-000077#2
      - camera-shop-0-000202#2
      - camera-shop-0-000275#1
  - rule: IF customer i_shoot_my_son_s_soccer THEN say okay_let_me_show_you-at-middle
    support: 4
    probability: 0.5
    alternatives:
      okay_i_see-at-middle: 0.25
      sure_i_have_just_the_thing-at-middle: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000114#5
      - camera-shop-0-000116#2
      - camera-shop-0-000128#12
  - rule: IF customer how_good_is_the_autofocus_on_2 THEN say no_unfortunately_this_one_is_not_15-at-canon
    support: 5
    probability: 0.2632
    alternatives:
      yeah_this_one_is_equipped_with-at-nikon: 0.2105
      yes_it_is_equipped_with_many-at-nikon: 0.1579
      yes_it_is_equipped_with_many_4-at-nikon: 0.1579
    source: compiled
    evidence:
      - camera-shop-0-000068#7
      - camera-shop-0-000188#5
      - camera-shop-0-000225#10
  - rule: IF customer how_good_is_the_autofocus_on_2, topic huh THEN say yes_it_is_equipped_with_many-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001314#8
      - camera-shop-0-001638#8
      - camera-shop-0-001704#5
  - rule: IF customer and_can_i_control_everything_manually_2 THEN say it_is_fully_manual_if_you-at-sony
    support: 4
    probability: 0.2105
    alternatives:
      no_unfortunately_this_one_is_not_10-at-nikon: 0.1579
      yeah_this_one_is_fully_manual-at-canon: 0.1579
      yeah_this_one_is_fully_manual-at-sony: 0.1579
    source: compiled
    evidence:
      - camera-shop-0-000019#13
      - camera-shop-0-000191#5
      - camera-shop-0-000538#4
  - rule: IF customer and_can_i_control_everything_manually_2, topic huh THEN say yeah_this_one_is_fully_manual-at-sony
    support: 3
    probability: 0.4286
    alternatives:
      it_is_fully_manual_if_you-at-sony: 0.2857
      not_really_no-at-nikon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000761#13
      - camera-shop-0-000843#12
      - camera-shop-0-000906#10
  - rule: IF customer i_ll_take_the_nikon THEN say great_i_ll_ring_you_up-at-nikon
    support: 9
    probability: 0.36
    alternatives:
      excellent_choice_let_s_go_to-at-nikon: 0.32
      thank_you_i_ll_get_one-at-nikon: 0.32
    source: compiled
    evidence:
      - camera-shop-0-000128#14
      - camera-shop-0-000144#11
      - camera-shop-0-000150#4
  - rule: IF customer what_about_the_canon THEN say this_is_the_canon_it_is-at-canon
    support: 12
    probability: 0.6
    alternatives:
      let_me_introduce_the_canon-at-canon: 0.15
      the_canon_is_one_of_our-at-canon: 0.15
      let_me_introduce_the-at-canon: 0.1
    source: compiled
    evidence:
      - camera-shop-0-000057#7
      - camera-shop-0-000129#3
      - camera-shop-0-000149#4
  - rule: IF customer what_about_this_sony THEN say this_is_the_sony_it_is-at-sony
    support: 7
    probability: 0.35
    alternatives:
      the_sony_is_one_of_our-at-sony: 0.3
      let_me_introduce_the_sony-at-sony: 0.25
      the_canon_is_one_of_our-at-sony: 0.1
    source: compiled
    evidence:
      - camera-shop-0-000001#3
      - camera-shop-0-000013#3
      - camera-shop-0-000121#3
  - rule: IF customer i_m_studying_photography_at_art THEN say okay_i_see-at-middle
    support: 6
    probability: 0.2857
    alternatives:
      okay_let_me_show_you-at-counter: 0.1905
      sure_i_have_just_the_thing-at-middle: 0.1905
      okay_let_me_show_you-at-middle: 0.1429
    source: compiled
    evidence:
      - camera-shop-0-000031#2
      - camera-shop-0-000032#2
      - camera-shop-0-000366#2
  - rule: IF customer good_action THEN say hello_can_i_help_you-at-middle
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000092#4
      - camera-shop-0-000101#2
      - camera-shop-0-000183#23
  - rule: IF customer is_this_a_point_and_shoot THEN say no_it_is_not_a_point-at-sony
    support: 4
    probability: 0.2105
    alternatives:
      yes_it_is_a_point_and-at-nikon: 0.2105
      no_it_is_not_a_point-at-canon: 0.1579
      it_is_a_point_and_shoot-at-nikon: 0.1053
    source: compiled
    evidence:
      - camera-shop-0-000203#10
      - camera-shop-0-000352#10
      - camera-shop-0-000464#3
  - rule: IF customer is_it_expensive THEN say it_is_on_the_expensive_side-at-canon
    support: 2
    probability: 0.5
    alternatives:
      no_unfortunately_this_one_is_not_12-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000077#8
      - camera-shop-0-000291#13
      - camera-shop-0-000333#13
  - rule: IF customer is_it_expensive, topic huh THEN say no_unfortunately_this_one_is_not_12-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000291#13
      - camera-shop-0-000625#18
      - camera-shop-0-000882#20
  - rule: IF customer does_this_have_artistic_modes THEN say no_it_is_not_full_of-at-canon
    support: 3
    probability: 0.25
    alternatives:
      no_it_is_not_full_of-at-nikon: 0.25
      it_is_full_of_artistic_modes-at-sony: 0.1667
      not_really_no-at-nikon: 0.1667
    source: compiled
    evidence:
      - camera-shop-0-000011#19
      - camera-shop-0-000076#6
      - camera-shop-0-000211#5
  - rule: IF customer does_this_have_artistic_modes, topic camera THEN say yes_it_is_full_of_artistic_2-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000597#15
      - camera-shop-0-000750#5
      - camera-shop-0-000810#3
  - rule: IF customer does_this_have_artistic_modes, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000011#19
      - camera-shop-0-000076#6
      - camera-shop-0-000211#5
  - rule: IF customer does_this_have_artistic_modes, topic most THEN say no_it_is_not_full_of-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000222#5
      - camera-shop-0-001697#7
  - rule: IF customer does_this_one_have_preset_modes THEN say it_is_full_of_preset_modes-at-nikon
    support: 4
    probability: 0.2105
    alternatives:
      it_is_full_of_preset_modes-at-sony: 0.1579
      no_it_is_not_full_of_2-at-canon: 0.1579
      yes_it_is_full_of_preset_2-at-nikon: 0.1579
    source: compiled
    evidence:
      - camera-shop-0-000125#5
      - camera-shop-0-000177#9
      - camera-shop-0-000246#4
  - rule: IF customer does_this_one_have_preset_modes, topic huh THEN say yeah_this_one_is_full_of-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      yes_it_is_full_of_preset_2-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000125#5
      - camera-shop-0-000581#12
      - camera-shop-0-000833#10
  - rule: IF customer does_this_one_have_preset_modes, topic think THEN say no_it_is_not_full_of_2-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000688#11
      - camera-shop-0-001602#5
      - camera-shop-0-001900#4
  - rule: IF customer and_are_there_scene_modes_on THEN say it_is_full_of_preset_modes-at-sony
    support: 6
    probability: 0.3333
    alternatives:
      no_unfortunately_this_one_is_not_7-at-canon: 0.1667
      yes_it_is_full_of_preset-at-sony: 0.1667
      no_it_is_not_full_of_2-at-canon: 0.1111
    source: compiled
    evidence:
      - camera-shop-0-000011#4
      - camera-shop-0-000032#6
      - camera-shop-0-000122#4
  - rule: IF customer and_are_there_scene_modes_on, topic think THEN say no_it_is_not_full_of_2-at-canon
    support: 2
    probability: 0.5
    alternatives:
      no_unfortunately_this_one_is_not_7-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000032#6
      - camera-shop-0-000287#8
      - camera-shop-0-000548#9
  - rule: IF customer exposures THEN say welcome_how_can_i_help-at-middle
    support: 3
    probability: 0.4286
    alternatives:
      good_afternoon_how_can_i_help-at-middle: 0.2857
      no_unfortunately_this_one_is_not_11-at-nikon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000180#5
      - camera-shop-0-000386#1
      - camera-shop-0-000666#1
  - rule: IF customer do_you_have_one_that_is THEN say then_you_want_the_nikon_it-at-nikon
    support: 7
    probability: 0.5
    alternatives:
      the_nikon_is_the_one_that-at-nikon: 0.3571
      then_you_want_the_sony_it-at-sony: 0.1429
    source: compiled
    evidence:
      - camera-shop-0-000069#8
      - camera-shop-0-000120#7
      - camera-shop-0-000128#7
  - rule: IF customer do_you_have_one_that_is, topic think THEN say the_nikon_is_the_one_that-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000120#7
      - camera-shop-0-000540#8
      - camera-shop-0-000933#11
  - rule: IF customer what_s_the_eos_like THEN say let_me_introduce_the_canon-at-canon
    support: 8
    probability: 0.4444
    alternatives:
      this_is_the_canon_it_is-at-canon: 0.3889
      the_canon_is_one_of_our-at-canon: 0.1667
    source: compiled
    evidence:
      - camera-shop-0-000091#7
      - camera-shop-0-000208#7
      - camera-shop-0-000251#2
  - rule: IF customer my_cats_are_my_favorite_subject THEN say sure_i_have_just_the_thing-at-middle
    support: 5
    probability: 0.3571
    alternatives:
      great_let_s_have_a_look-at-middle: 0.2143
      okay_i_see-at-counter: 0.1429
      okay_i_see-at-middle: 0.1429
    source: compiled
    evidence:
      - camera-shop-0-000118#2
      - camera-shop-0-000283#2
      - camera-shop-0-000364#2
  - rule: IF customer i_want_to_buy_the_sony THEN say great_i_ll_ring_you_up-at-sony
    support: 8
    probability: 0.4211
    alternatives:
      excellent_choice_let_s_go_to-at-sony: 0.3684
      thank_you_i_ll_get_one-at-sony: 0.2105
    source: compiled
    evidence:
      - camera-shop-0-000061#6
      - camera-shop-0-000160#9
      - camera-shop-0-000472#4
  - rule: IF customer okay_i_think_i_ll_buy_2 THEN say excellent_choice_let_s_go_to-at-nikon
    support: 6
    probability: 0.3
    alternatives:
      great_i_ll_ring_you_up-at-nikon: 0.3
      thank_you_i_ll_get_one-at-nikon: 0.3
      thank_you_i_ll_get_for-at-nikon: 0.1
    source: compiled
    evidence:
      - camera-shop-0-000064#4
      - camera-shop-0-000114#10
      - camera-shop-0-000141#17
  - rule: IF customer can_you_tell_me_about_this_2 THEN say the_canon_is_one_of_our-at-canon
    support: 9
    probability: 0.6
    alternatives:
      let_me_introduce_the_canon-at-canon: 0.2667
      this_is_the_canon_it_is-at-canon: 0.1333
    source: compiled
    evidence:
      - camera-shop-0-000279#2
      - camera-shop-0-000313#2
      - camera-shop-0-000328#2
  - rule: IF customer tell_me_about_the_alpha THEN say let_me_introduce_the_sony-at-sony
    support: 6
    probability: 0.3158
    alternatives:
      the_sony_is_one_of_our-at-sony: 0.3158
      this_is_the_sony_it_is-at-sony: 0.2632
      this_is_the_nikon_it_is-at-sony: 0.1053
    source: compiled
    evidence:
      - camera-shop-0-000207#12
      - camera-shop-0-000213#3
      - camera-shop-0-000468#4
  - rule: IF customer tell_me_around_the_eos THEN say let_me_introduce_the_nikon-at-nikon
    support: 2
    probability: 0.25
    alternatives:
      the_canon_is_one_of_our-at-canon: 0.25
      the_nikon_is_one_of_our-at-nikon: 0.25
      this_is_the_canon_it_is-at-canon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000011#3
      - camera-shop-0-000146#6
      - camera-shop-0-000222#7
  - rule: IF customer tell_me_around_the_eos, topic popular THEN say the_canon_is_one_of_our-at-canon
    support: 2
    probability: 0.5
    alternatives:
      this_is_the_canon_it_is-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000525#3
      - camera-shop-0-000877#1
      - camera-shop-0-001152#3
  - rule: IF customer i_want_to_buy_this_sony THEN say great_i_ll_ring_you_up-at-sony
    support: 8
    probability: 0.4211
    alternatives:
      excellent_choice_let_s_go_to-at-sony: 0.3158
      thank_you_i_ll_get_one-at-sony: 0.2632
    source: compiled
    evidence:
      - camera-shop-0-000097#10
      - camera-shop-0-000330#10
      - camera-shop-0-000516#8
  - rule: IF customer i_m_a_pretty_experienced_photographer THEN say great_let_s_have_a_look-at-middle
    support: 5
    probability: 0.2778
    alternatives:
      okay_i_see-at-middle: 0.2222
      okay_let_me_show_you-at-middle: 0.2222
      sure_i_have_just_the_thing-at-counter: 0.1667
    source: compiled
    evidence:
      - camera-shop-0-000004#2
      - camera-shop-0-000039#2
      - camera-shop-0-000109#2
  - rule: IF customer does_it_have_preset_modes THEN say yeah_this_one_is_full_of-at-sony
    support: 3
    probability: 0.2727
    alternatives:
      it_is_full_of_preset_modes-at-nikon: 0.1818
      no_it_is_not_full_of_2-at-canon: 0.1818
      no_unfortunately_this_one_is_not_7-at-canon: 0.1818
    source: compiled
    evidence:
      - camera-shop-0-000173#22
      - camera-shop-0-000365#6
      - camera-shop-0-000612#4
  - rule: IF customer does_it_have_preset_modes, topic think THEN say no_it_is_not_full_of_2-at-canon
    support: 2
    probability: 0.5
    alternatives:
      no_unfortunately_this_one_is_not_7-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000612#4
      - camera-shop-0-000643#7
      - camera-shop-0-000751#4
  - rule: IF customer is_this_camera_full_frame THEN say it_is_a_full_frame_camera-at-canon
    support: 3
    probability: 0.1875
    alternatives:
      yeah_this_one_is_a_full-at-canon: 0.1875
      no_it_is_not_a_full-at-nikon: 0.125
      no_it_is_not_a_full-at-sony: 0.125
    source: compiled
    evidence:
      - camera-shop-0-000225#9
      - camera-shop-0-000227#5
      - camera-shop-0-000333#14
  - rule: IF customer what_about_the_canon_eos THEN say this_is_the_canon_it_is-at-canon
    support: 7
    probability: 0.3684
    alternatives:
      let_me_introduce_the_canon-at-canon: 0.3158
      the_canon_is_one_of_our-at-canon: 0.3158
    source: compiled
    evidence:
      - camera-shop-0-000012#19
      - camera-shop-0-000074#5
      - camera-shop-0-000083#12
  - rule: IF customer um_does_this_camera_have_preset THEN say yes_it_is_full_of_preset_2-at-sony
    support: 4
    probability: 0.4
    alternatives:
      yeah_this_one_is_full_of-at-sony: 0.2
      yeah_this_one_is_full_of_2-at-sony: 0.2
      yes_it_is_full_of_preset_3-at-nikon: 0.2
    source: compiled
    evidence:
      - camera-shop-0-000081#9
      - camera-shop-0-000173#7
      - camera-shop-0-000268#6
  - rule: IF customer tell_me_out_this_sony THEN say let_me_introduce_the_sony-at-sony
    support: 3
    probability: 0.5
    alternatives:
      this_is_the_nikon_it_is-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000063#15
      - camera-shop-0-000130#1
      - camera-shop-0-000614#7
  - rule: IF customer tell_me_out_this_sony, topic most THEN say this_is_the_nikon_it_is-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000887#9
      - camera-shop-0-000917#2
      - camera-shop-0-001323#2
  - rule: IF customer and_how_much_is_this_camera THEN say it_is_quite_cheap-at-nikon
    support: 3
    probability: 0.25
    alternatives:
      no_it_is_not_quite_cheap-at-canon: 0.25
      not_really_no-at-canon: 0.1667
      yeah_this_one_is_quite_cheap-at-sony: 0.1667
    source: compiled
    evidence:
      - camera-shop-0-000060#10
      - camera-shop-0-000145#3
      - camera-shop-0-000231#7
  - rule: IF customer and_is_this_pricey THEN say yeah_this_one_is_on_the-at-canon
    support: 5
    probability: 0.7143
    alternatives:
      no_it_is_not_on_the-at-sony: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000053#3
      - camera-shop-0-000076#5
      - camera-shop-0-000131#8
  - rule: IF customer um_is_this_camera_a_point THEN say not_really_no-at-sony
    support: 4
    probability: 0.3333
    alternatives:
      no_it_is_not_a_point-at-canon: 0.25
      yes_it_is_a_point_and-at-nikon: 0.25
      yes_it_is_a_point_and_2-at-nikon: 0.1667
    source: compiled
    evidence:
      - camera-shop-0-000103#5
      - camera-shop-0-000193#17
      - camera-shop-0-000250#9
  - rule: IF customer um_is_this_camera_a_point, topic think THEN say yes_it_is_a_point_and_2-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000103#5
      - camera-shop-0-000455#4
  - rule: IF customer is_it_a_point_and_shoot THEN say yes_it_is_a_point_and-at-nikon
    support: 3
    probability: 0.2727
    alternatives:
      no_it_is_not_a_point-at-canon: 0.1818
      no_unfortunately_this_one_is_not-at-canon: 0.1818
      no_unfortunately_this_one_is_not-at-sony: 0.1818
    source: compiled
    evidence:
      - camera-shop-0-000059#6
      - camera-shop-0-000503#8
      - camera-shop-0-000510#9
  - rule: IF customer is_it_a_point_and_shoot, topic think THEN say no_unfortunately_this_one_is_not-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000510#9
      - camera-shop-0-001223#8
      - camera-shop-0-001357#11
  - rule: IF customer and_are_there_scene_modes_on_2 THEN say it_is_full_of_preset_modes_2-at-nikon
    support: 5
    probability: 0.3846
    alternatives:
      it_is_full_of_preset_modes-at-nikon: 0.2308
      yeah_this_one_is_full_of_2-at-nikon: 0.2308
      yes_it_is_full_of_preset_2-at-nikon: 0.1538
    source: compiled
    evidence:
      - camera-shop-0-000277#6
      - camera-shop-0-000398#3
      - camera-shop-0-000424#5
  - rule: IF customer and_are_there_scene_modes_on_2, topic huh THEN say it_is_full_of_preset_modes-at-nikon
    support: 3
    probability: 0.5
    alternatives:
      yeah_this_one_is_full_of_2-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000277#6
      - camera-shop-0-000424#5
      - camera-shop-0-000792#9
  - rule: IF customer does_this_have_a_full_frame THEN say yeah_this_one_is_a_full-at-canon
    support: 4
    probability: 0.3077
    alternatives:
      no_unfortunately_this_one_is_not_2-at-sony: 0.2308
      no_it_is_not_a_full-at-sony: 0.1538
      no_unfortunately_this_one_is_not_2-at-nikon: 0.1538
    source: compiled
    evidence:
      - camera-shop-0-000029#4
      - camera-shop-0-000169#8
      - camera-shop-0-000204#6
  - rule: IF customer does_this_have_a_full_frame, topic camera THEN say no_unfortunately_this_one_is_not_2-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000204#6
      - camera-shop-0-000379#3
      - camera-shop-0-000745#6
  - rule: IF customer does_this_have_a_full_frame, topic think THEN say yeah_this_one_is_a_full_3-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000169#8
      - camera-shop-0-000453#6
      - camera-shop-0-001107#12
  - rule: IF customer what_colors_does_this_come_in THEN say no_unfortunately_this_one_is_not_9-at-sony
    support: 4
    probability: 0.2353
    alternatives:
      it_is_available_in_lots_of-at-nikon: 0.1765
      not_really_no-at-canon: 0.1765
      yeah_this_one_is_available_in_4-at-nikon: 0.1765
    source: compiled
    evidence:
      - camera-shop-0-000146#8
      - camera-shop-0-000158#5
      - camera-shop-0-000275#8
  - rule: IF customer what_colors_does_this_come_in, topic huh THEN say yeah_this_one_is_available_in_4-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000158#5
      - camera-shop-0-001214#10
      - camera-shop-0-001703#9
  - rule: IF customer can_you_tell_me_about_the_4 THEN say the_nikon_is_one_of_our-at-nikon
    support: 8
    probability: 0.4211
    alternatives:
      this_is_the_nikon_it_is-at-nikon: 0.3684
      let_me_introduce_the_nikon-at-nikon: 0.2105
    source: compiled
    evidence:
      - camera-shop-0-000095#3
      - camera-shop-0-000108#3
      - camera-shop-0-000162#2
  - rule: IF customer what_s_this_canon_like THEN say the_canon_is_one_of_our-at-canon
    support: 7
    probability: 0.4118
    alternatives:
      let_me_introduce_the_canon-at-canon: 0.2941
      this_is_the_canon_it_is-at-canon: 0.2941
    source: compiled
    evidence:
      - camera-shop-0-000003#3
      - camera-shop-0-000044#7
      - camera-shop-0-000086#4
  - rule: IF customer thank_could_very_much THEN say thank_you_for_coming-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000025#1
      - camera-shop-0-000326#1
      - camera-shop-0-000419#13
  - rule: IF customer what_s_the_nikon_like THEN say the_nikon_is_one_of_our-at-nikon
    support: 7
    probability: 0.4375
    alternatives:
      let_me_introduce_the_nikon-at-nikon: 0.3125
      this_is_the_nikon_it_is-at-nikon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000125#2
      - camera-shop-0-000194#12
      - camera-shop-0-000234#1
  - rule: IF customer is_this_cheap THEN say it_is_quite_cheap-at-sony
    support: 2
    probability: 0.5
    alternatives:
      not_really_no-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000060#3
      - camera-shop-0-000063#21
      - camera-shop-0-000079#10
  - rule: IF customer does_this_one_have_high_iso THEN say not_really_no-at-sony
    support: 3
    probability: 0.2308
    alternatives:
      no_it_is_not_great_at-at-sony: 0.1538
      no_unfortunately_this_one_is_not_3-at-nikon: 0.1538
      not_really_no-at-nikon: 0.1538
    source: compiled
    evidence:
      - camera-shop-0-000113#22
      - camera-shop-0-000162#14
      - camera-shop-0-000201#9
  - rule: IF customer does_this_one_have_high_iso, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      not_really_no-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000113#22
      - camera-shop-0-000162#14
      - camera-shop-0-000638#13
  - rule: IF customer does_this_one_have_high_iso, topic pink THEN say yes_it_is_great_at_high-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000292#4
      - camera-shop-0-000705#4
      - camera-shop-0-001329#6
  - rule: IF customer are_there_art_filters_on_this THEN say it_is_full_of_artistic_modes-at-sony
    support: 4
    probability: 0.3333
    alternatives:
      no_it_is_not_full_of-at-nikon: 0.1667
      yes_it_is_full_of_artistic-at-sony: 0.1667
      yes_it_is_full_of_artistic_3-at-sony: 0.1667
    source: compiled
    evidence:
      - camera-shop-0-000098#6
      - camera-shop-0-000126#9
      - camera-shop-0-000172#9
  - rule: IF customer are_there_art_filters_on_this, topic huh THEN say yes_it_is_full_of_artistic_4-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001087#14
      - camera-shop-0-001276#5
      - camera-shop-0-001771#6
  - rule: IF customer can_i_control_everything_manually_on_2 THEN say it_is_fully_manual_if_you-at-sony
    support: 4
    probability: 0.4
    alternatives:
      yes_it_is_fully_manual_if-at-sony: 0.2
      yes_it_is_fully_manual_if_3-at-canon: 0.2
      yes_it_is_fully_manual_if_3-at-sony: 0.2
    source: compiled
    evidence:
      - camera-shop-0-000044#6
      - camera-shop-0-000281#17
      - camera-shop-0-000305#3
  - rule: IF customer and_can_i_take_long_exposure_2 THEN say yes_it_is_able_to_do-at-canon
    support: 7
    probability: 0.5385
    alternatives:
      yeah_this_one_is_able_to-at-canon: 0.2308
      yes_it_is_able_to_do_2-at-canon: 0.2308
    source: compiled
    evidence:
      - camera-shop-0-000044#3
      - camera-shop-0-000053#6
      - camera-shop-0-000145#4
  - rule: IF customer and_can_i_take_long_exposure_2, topic camera THEN say yeah_this_one_is_able_to-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000044#3
      - camera-shop-0-000263#5
      - camera-shop-0-001377#2
  - rule: IF customer and_can_i_take_long_exposure_2, topic think THEN say yes_it_is_able_to_do_2-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000399#9
      - camera-shop-0-000604#8
      - camera-shop-0-000845#10
  - rule: IF customer do_you_have_one_that_is_2 THEN say the_sony_is_the_one_that_2-at-sony
    support: 3
    probability: 0.2727
    alternatives:
      the_canon_is_the_one_that-at-canon: 0.1818
      the_sony_is_the_one_that_2-at-nikon: 0.1818
      then_you_want_the_canon_it_3-at-canon: 0.1818
    source: compiled
    evidence:
      - camera-shop-0-000119#14
      - camera-shop-0-000208#3
      - camera-shop-0-000208#16
  - rule: IF customer do_you_have_one_that_is_2, topic camera THEN say the_canon_is_the_one_that-at-canon
    support: 2
    probability: 0.5
    alternatives:
      then_you_want_the_canon_it_3-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000119#14
      - camera-shop-0-000319#3
      - camera-shop-0-000706#17
  - rule: IF customer what_about_this_nikon THEN say this_is_the_nikon_it_is-at-nikon
    support: 9
    probability: 0.5
    alternatives:
      let_me_introduce_the_nikon-at-nikon: 0.3333
      the_nikon_is_one_of_our-at-nikon: 0.1667
    source: compiled
    evidence:
      - camera-shop-0-000056#9
      - camera-shop-0-000172#3
      - camera-shop-0-000209#2
  - rule: IF customer i_need_go_think_about_it THEN say good_afternoon_how_can_i_help-at-middle
    support: 2
    probability: 0.5
    alternatives:
      hello_can_i_help_you-at-middle: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000091#8
      - camera-shop-0-000149#1
      - camera-shop-0-000207#14
  - rule: IF customer okay_i_think_i_ll_buy_3 THEN say thank_you_i_ll_get_one-at-sony
    support: 9
    probability: 0.4286
    alternatives:
      great_i_ll_ring_you_up-at-sony: 0.381
      excellent_choice_let_s_go_to-at-sony: 0.1905
    source: compiled
    evidence:
      - camera-shop-0-000130#7
      - camera-shop-0-000224#3
      - camera-shop-0-000333#16
  - rule: IF customer okay_i_think_i_ll_buy_4 THEN say excellent_choice_let_s_go_to-at-sony
    support: 6
    probability: 0.3333
    alternatives:
      great_i_ll_ring_you_up-at-sony: 0.2222
      excellent_choice_let_s_go_to-at-canon: 0.1111
      thank_you_i_ll_get_for-at-sony: 0.1111
    source: compiled
    evidence:
      - camera-shop-0-000071#7
      - camera-shop-0-000243#19
      - camera-shop-0-000371#7
  - rule: IF customer okay_i_think_i_ll_buy_4, topic think THEN say excellent_choice_let_s_go_to-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000243#19
      - camera-shop-0-000608#4
      - camera-shop-0-001912#10
  - rule: IF customer i_ll_thank_it_over THEN say no_problem_come_back_any_time-at-nikon
    support: 3
    probability: 0.375
    alternatives:
      sure_take_your_time-at-nikon: 0.375
      of_course-at-canon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000105#4
      - camera-shop-0-000119#5
      - camera-shop-0-000137#7
  - rule: IF customer i_know_cameras_well_i_ve THEN say sure_i_have_just_the_thing-at-middle
    support: 6
    probability: 0.3529
    alternatives:
      okay_i_see-at-middle: 0.2353
      okay_let_me_show_you-at-middle: 0.1765
      great_let_s_have_a_look-at-counter: 0.1176
    source: compiled
    evidence:
      - camera-shop-0-000080#2
      - camera-shop-0-000114#2
      - camera-shop-0-000169#2
  - rule: IF customer okay_thanks_for_the THEN say thanks_for_stopping_by-at-canon
    support: 4
    probability: 0.2353
    alternatives:
      great_thanks_for_your_time_have-at-nikon: 0.1765
      great_thanks_for_your_time_have-at-sony: 0.1176
      have_a_nice_day-at-canon: 0.1176
    source: compiled
    evidence:
      - camera-shop-0-000032#24
      - camera-shop-0-000082#5
      - camera-shop-0-000141#18
  - rule: IF customer okay_thanks_for_the, topic buy THEN say great_thanks_for_your_time_have-at-nikon
    support: 2
    probability: 0.3333
    alternatives:
      great_thanks_for_your_time_have-at-sony: 0.3333
      have_a_nice_day-at-nikon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000141#18
      - camera-shop-0-000177#13
      - camera-shop-0-000781#11
  - rule: IF customer does_that_camera_have_preset_modes THEN say no_it_is_not_full_of_2-at-canon
    support: 2
    probability: 0.3333
    alternatives:
      not_really_no-at-canon: 0.3333
      yes_it_is_full_of_preset_5-at-sony: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000035#8
      - camera-shop-0-000055#5
      - camera-shop-0-000057#5
  - rule: IF customer does_that_camera_have_preset_modes, topic camera THEN say not_really_no-at-canon
    support: 2
    probability: 0.5
    alternatives:
      yes_it_is_full_of_preset_5-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000035#8
      - camera-shop-0-000055#5
      - camera-shop-0-000057#5
  - rule: IF customer thanks_able THEN say thank_you_for_coming-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000033#6
      - camera-shop-0-000160#3
      - camera-shop-0-000269#1
  - rule: IF customer does_this_canon_a_come_in THEN say it_is_available_in_silver-at-sony
    support: 3
    probability: 0.4286
    alternatives:
      have_a_nice_day-at-canon: 0.2857
      not_really_no-at-canon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000131#14
      - camera-shop-0-000134#7
      - camera-shop-0-000396#3
  - rule: IF customer and_does_this_have_high_iso THEN say not_really_no-at-nikon
    support: 3
    probability: 0.25
    alternatives:
      not_really_no-at-sony: 0.25
      no_it_is_not_great_at-at-sony: 0.1667
      yes_it_is_great_at_high-at-canon: 0.1667
    source: compiled
    evidence:
      - camera-shop-0-000013#7
      - camera-shop-0-000113#5
      - camera-shop-0-000249#14
  - rule: IF customer and_does_this_have_high_iso, topic camera THEN say no_it_is_not_great_at-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000249#14
      - camera-shop-0-000719#16
  - rule: IF customer and_does_this_have_high_iso, topic pink THEN say not_really_no-at-sony
    support: 2
    probability: 0.5
    alternatives:
      yes_it_is_great_at_high-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000113#5
      - camera-shop-0-001188#15
      - camera-shop-0-001522#5
  - rule: IF customer and_does_this_have_high_iso, topic think THEN say yes_it_is_great_at_high_3-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000542#11
      - camera-shop-0-001390#8
      - camera-shop-0-001684#5
  - rule: IF customer are_there_scene_modes_on_it THEN say no_unfortunately_this_one_is_not_7-at-canon
    support: 3
    probability: 0.2308
    alternatives:
      anything_else_i_can_help_with-at-sony: 0.1538
      it_is_full_of_preset_modes-at-nikon: 0.1538
      it_is_full_of_preset_modes-at-sony: 0.1538
    source: compiled
    evidence:
      - camera-shop-0-000012#23
      - camera-shop-0-000116#4
      - camera-shop-0-000144#1
  - rule: IF customer are_there_scene_modes_on_it, topic huh THEN say anything_else_i_can_help_with-at-sony
    support: 2
    probability: 0.5
    alternatives:
      it_is_full_of_preset_modes-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000245#7
      - camera-shop-0-000650#12
      - camera-shop-0-000773#7
  - rule: IF customer are_there_scene_modes_on_it, topic think THEN say no_it_is_not_full_of_2-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000012#23
      - camera-shop-0-001425#5
      - camera-shop-0-001733#13
  - rule: IF customer what_about_the_nikon_coolpix THEN say this_is_the_nikon_it_is-at-nikon
    support: 8
    probability: 0.5
    alternatives:
      let_me_introduce_the_nikon-at-nikon: 0.3125
      the_nikon_is_one_of_our-at-nikon: 0.1875
    source: compiled
    evidence:
      - camera-shop-0-000020#3
      - camera-shop-0-000022#3
      - camera-shop-0-000177#11
  - rule: IF customer i_want_to_buy_the_coolpix THEN say thank_you_i_ll_get_one-at-nikon
    support: 6
    probability: 0.4
    alternatives:
      excellent_choice_let_s_go_to-at-nikon: 0.3333
      great_i_ll_ring_you_up-at-nikon: 0.2667
    source: compiled
    evidence:
      - camera-shop-0-000145#12
      - camera-shop-0-000257#4
      - camera-shop-0-000362#26
  - rule: IF customer i_want_to_buy_the_alpha THEN say excellent_choice_let_s_go_to-at-sony
    support: 8
    probability: 0.4211
    alternatives:
      thank_you_i_ll_get_one-at-sony: 0.3158
      great_i_ll_ring_you_up-at-sony: 0.2632
    source: compiled
    evidence:
      - camera-shop-0-000029#8
      - camera-shop-0-000216#8
      - camera-shop-0-000258#7
  - rule: IF customer um_is_that_camera_full_frame THEN say no_it_is_not_a_full-at-nikon
    support: 3
    probability: 0.25
    alternatives:
      no_it_is_not_a_full-at-sony: 0.25
      it_is_a_full_frame_camera-at-canon: 0.1667
      no_unfortunately_this_one_is_not_2-at-sony: 0.1667
    source: compiled
    evidence:
      - camera-shop-0-000003#8
      - camera-shop-0-000049#11
      - camera-shop-0-000119#11
  - rule: IF customer i_ll_take_the_coolpix THEN say thank_you_i_ll_get_one-at-nikon
    support: 10
    probability: 0.5263
    alternatives:
      great_i_ll_ring_you_up-at-nikon: 0.2632
      excellent_choice_let_s_go_to-at-nikon: 0.2105
    source: compiled
    evidence:
      - camera-shop-0-000255#4
      - camera-shop-0-000384#10
      - camera-shop-0-000481#14
  - rule: IF customer is_there_something_available_in_pink THEN say then_you_want_the_nikon_it-at-nikon
    support: 5
    probability: 0.5556
    alternatives:
      the_nikon_is_the_one_that-at-nikon: 0.4444
    source: compiled
    evidence:
      - camera-shop-0-000103#7
      - camera-shop-0-000260#11
      - camera-shop-0-000633#3
  - rule: IF customer is_there_something_available_in_pink, topic camera THEN say the_nikon_is_the_one_that-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000633#3
      - camera-shop-0-000656#10
      - camera-shop-0-001750#3
  - rule: IF customer is_there_something_available_in_pink, topic pink THEN say the_nikon_is_the_one_that-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001194#6
      - camera-shop-0-001320#3
      - camera-shop-0-001694#4
  - rule: IF customer how_heavy_is_this THEN say it_is_very_light-at-nikon
    support: 4
    probability: 0.25
    alternatives:
      it_is_very_light-at-sony: 0.1875
      not_really_no-at-canon: 0.1875
      no_it_is_not_very_light-at-canon: 0.125
    source: compiled
    evidence:
      - camera-shop-0-000237#11
      - camera-shop-0-000278#7
      - camera-shop-0-000304#11
  - rule: IF customer how_heavy_is_this, topic popular THEN say no_unfortunately_this_one_is_not_20-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000330#3
      - camera-shop-0-001678#5
  - rule: IF customer is_that_one_light THEN say it_is_very_light-at-nikon
    support: 3
    probability: 0.3333
    alternatives:
      no_unfortunately_this_one_is_not_20-at-canon: 0.3333
      yeah_this_one_is_very_light-at-nikon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000038#11
      - camera-shop-0-000157#12
      - camera-shop-0-000208#14
  - rule: IF customer is_that_one_light, topic huh THEN say yeah_this_one_is_very_light-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000157#12
      - camera-shop-0-000360#13
      - camera-shop-0-000470#6
  - rule: IF customer is_that_one_light, topic think THEN say no_unfortunately_this_one_is_not_20-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000558#7
      - camera-shop-0-001357#9
  - rule: IF customer is_this_light THEN say it_is_very_light-at-nikon
    support: 2
    probability: 0.3333
    alternatives:
      not_really_no-at-canon: 0.3333
      yeah_this_one_is_very_light-at-sony: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000017#1
      - camera-shop-0-000207#8
      - camera-shop-0-000312#2
  - rule: IF customer is_this_light, topic camera THEN say yeah_this_one_is_very_light-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000017#1
      - camera-shop-0-000312#2
      - camera-shop-0-000459#4
  - rule: IF customer does_that_one_have_high_iso THEN say yes_it_is_great_at_high-at-canon
    support: 4
    probability: 0.5
    alternatives:
      no_unfortunately_this_one_is_not_3-at-sony: 0.25
      not_really_no-at-nikon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000010#11
      - camera-shop-0-000012#7
      - camera-shop-0-000112#14
  - rule: IF customer does_that_one_have_high_iso, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000010#11
      - camera-shop-0-001191#12
  - rule: IF customer um_does_this_camera_have_full THEN say it_is_fully_manual_if_you-at-canon
    support: 3
    probability: 0.3333
    alternatives:
      not_really_no-at-nikon: 0.2222
      yeah_this_one_is_fully_manual-at-sony: 0.2222
      yes_it_is_fully_manual_if-at-sony: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000005#11
      - camera-shop-0-000091#6
      - camera-shop-0-000501#9
  - rule: IF customer um_does_this_camera_have_full, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      yeah_this_one_is_fully_manual-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000005#11
      - camera-shop-0-000091#6
      - camera-shop-0-001051#8
  - rule: IF customer does_the_canon_eos_come_in THEN say not_really_no-at-canon
    support: 9
    probability: 0.6923
    alternatives:
      no_unfortunately_this_one_is_not_14-at-canon: 0.1538
      no_unfortunately_this_one_is_not_22-at-canon: 0.1538
    source: compiled
    evidence:
      - camera-shop-0-000288#4
      - camera-shop-0-000319#2
      - camera-shop-0-000438#5
  - rule: IF customer does_the_canon_eos_come_in, topic think THEN say no_unfortunately_this_one_is_not_14-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000920#10
      - camera-shop-0-001942#6
  - rule: IF customer does_it_have_retouch_effects THEN say no_it_is_not_equipped_with-at-canon
    support: 3
    probability: 0.3
    alternatives:
      no_it_is_not_equipped_with-at-sony: 0.3
      no_unfortunately_this_one_is_not_4-at-sony: 0.2
      yeah_this_one_is_equipped_with_2-at-nikon: 0.2
    source: compiled
    evidence:
      - camera-shop-0-000052#12
      - camera-shop-0-000087#6
      - camera-shop-0-000188#9
  - rule: IF customer does_it_have_retouch_effects, topic buy THEN say no_unfortunately_this_one_is_not_4-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000087#6
      - camera-shop-0-000695#18
  - rule: IF customer what_about_the_eos THEN say the_canon_is_one_of_our-at-canon
    support: 5
    probability: 0.5
    alternatives:
      this_is_the_canon_it_is-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000146#19
      - camera-shop-0-000293#5
      - camera-shop-0-000402#3
  - rule: IF customer what_about_the_sony THEN say let_me_introduce_the_sony-at-sony
    support: 4
    probability: 0.2857
    alternatives:
      the_sony_is_one_of_our-at-sony: 0.2857
      this_is_the_sony_it_is-at-sony: 0.2857
      the_sony_is_one_of_or-at-sony: 0.1429
    source: compiled
    evidence:
      - camera-shop-0-000071#3
      - camera-shop-0-000132#5
      - camera-shop-0-000145#2
  - rule: IF customer what_s_this_sony_like THEN say let_me_introduce_the_sony-at-sony
    support: 6
    probability: 0.4615
    alternatives:
      the_sony_is_one_of_our-at-sony: 0.3846
      me_choice_the_sony-at-sony: 0.1538
    source: compiled
    evidence:
      - camera-shop-0-000154#1
      - camera-shop-0-000262#4
      - camera-shop-0-000360#20
  - rule: IF customer um_how_is_the_iso_on THEN say no_it_is_not_great_at-at-nikon
    support: 3
    probability: 0.5
    alternatives:
      not_really_no-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000083#9
      - camera-shop-0-000174#9
      - camera-shop-0-000219#9
  - rule: IF customer um_how_is_the_iso_on, topic huh THEN say not_really_no-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000174#9
      - camera-shop-0-000804#4
      - camera-shop-0-000938#2
  - rule: IF customer how_much_is_it THEN say it_is_quite_cheap-at-nikon
    support: 3
    probability: 0.3333
    alternatives:
      it_is_quite_cheap-at-sony: 0.2222
      it_is_quite_cheap_which_is-at-sony: 0.2222
      no_it_is_not_quite_cheap-at-canon: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000044#4
      - camera-shop-0-000313#13
      - camera-shop-0-000336#16
  - rule: IF customer is_this_a_dslr THEN say it_is_a_dslr-at-canon
    support: 3
    probability: 0.5
    alternatives:
      not_really_no-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000082#3
      - camera-shop-0-000415#9
      - camera-shop-0-000459#8
  - rule: IF customer and_does_it_have_high_iso THEN say no_it_is_not_great_at-at-sony
    support: 3
    probability: 0.2727
    alternatives:
      no_unfortunately_this_one_is_not_3-at-nikon: 0.1818
      no_unfortunately_this_one_is_not_3-at-sony: 0.1818
      yeah_this_one_is_great_at-at-canon: 0.1818
    source: compiled
    evidence:
      - camera-shop-0-000133#11
      - camera-shop-0-000137#10
      - camera-shop-0-000164#3
  - rule: IF customer and_does_it_have_high_iso, topic camera THEN say no_unfortunately_this_one_is_not_3-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      no_unfortunately_this_one_is_not_3-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000133#11
      - camera-shop-0-000237#8
      - camera-shop-0-000405#10
  - rule: IF customer um_does_that_camera_have_full THEN say it_is_fully_manual_if_you-at-sony
    support: 3
    probability: 0.25
    alternatives:
      not_really_no-at-nikon: 0.25
      no_it_is_not_fully_manual-at-nikon: 0.1667
      yeah_this_one_is_fully_manual-at-canon: 0.1667
    source: compiled
    evidence:
      - camera-shop-0-000226#3
      - camera-shop-0-000240#5
      - camera-shop-0-000397#7
  - rule: IF customer um_does_that_camera_have_full, topic huh THEN say not_really_no-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000240#5
      - camera-shop-0-000397#7
      - camera-shop-0-000411#10
  - rule: IF customer i_ll_take_the_eos THEN say excellent_choice_let_s_go_to-at-canon
    support: 5
    probability: 0.3333
    alternatives:
      great_i_ll_ring_you_up-at-canon: 0.3333
      thank_you_i_ll_get_one-at-canon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000048#7
      - camera-shop-0-000092#6
      - camera-shop-0-000151#3
  - rule: IF customer can_this_do_beauty_retouching THEN say no_it_is_not_equipped_with-at-canon
    support: 4
    probability: 0.3333
    alternatives:
      not_really_no-at-canon: 0.25
      yeah_this_one_is_equipped_with_2-at-nikon: 0.25
      no_it_is_not_equipped_with-at-sony: 0.1667
    source: compiled
    evidence:
      - camera-shop-0-000183#17
      - camera-shop-0-000314#10
      - camera-shop-0-000339#6
  - rule: IF customer can_this_do_beauty_retouching, topic camera THEN say not_really_no-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000663#4
      - camera-shop-0-000820#10
      - camera-shop-0-001214#7
  - rule: IF customer can_this_do_beauty_retouching, topic most THEN say yeah_this_one_is_equipped_with_2-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000508#13
      - camera-shop-0-000595#4
      - camera-shop-0-001940#8
  - rule: IF customer does_this_camera_have_retouch_effects THEN say no_it_is_not_equipped_with-at-sony
    support: 4
    probability: 0.4
    alternatives:
      it_is_equipped_with_glamour_retouch-at-nikon: 0.2
      no_it_is_not_equipped_with-at-canon: 0.2
      not_really_no-at-sony: 0.2
    source: compiled
    evidence:
      - camera-shop-0-000171#8
      - camera-shop-0-000405#6
      - camera-shop-0-000501#3
  - rule: IF customer does_this_have_retouch_effects THEN say no_it_is_not_equipped_with-at-sony
    support: 3
    probability: 0.25
    alternatives:
      no_unfortunately_this_one_is_not_4-at-sony: 0.25
      it_is_equipped_with_glamour_retouch-at-nikon: 0.1667
      no_unfortunately_this_one_is_not_4-at-canon: 0.1667
    source: compiled
    evidence:
      - camera-shop-0-000119#7
      - camera-shop-0-000210#8
      - camera-shop-0-000244#8
  - rule: IF customer does_this_have_retouch_effects, topic buy THEN say no_unfortunately_this_one_is_not_4-at-sony
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001189#8
      - camera-shop-0-001361#4
      - camera-shop-0-001485#6
  - rule: IF customer does_this_have_retouch_effects, topic camera THEN say not_really_no-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000210#8
      - camera-shop-0-000294#4
      - camera-shop-0-000352#6
  - rule: IF customer do_you_have_one_that_is_3 THEN say the_canon_is_the_one_that-at-canon
    support: 4
    probability: 0.3333
    alternatives:
      the_nikon_is_the_one_that_2-at-nikon: 0.25
      then_you_want_the_sony_it-at-sony: 0.25
      then_you_want_the_sony_it_3-at-sony: 0.1667
    source: compiled
    evidence:
      - camera-shop-0-000197#9
      - camera-shop-0-000231#4
      - camera-shop-0-000322#10
  - rule: IF customer do_you_have_one_that_is_3, topic camera THEN say the_nikon_is_the_one_that_2-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000520#10
      - camera-shop-0-000744#6
      - camera-shop-0-000782#9
  - rule: IF customer what_about_the_nikon THEN say let_me_introduce_the_nikon-at-nikon
    support: 7
    probability: 0.4667
    alternatives:
      this_is_the_nikon_it_is-at-nikon: 0.3333
      the_nikon_is_one_of_our-at-nikon: 0.2
    source: compiled
    evidence:
      - camera-shop-0-000197#12
      - camera-shop-0-000205#6
      - camera-shop-0-000330#6
  - rule: IF customer tell_me_about_the_eos THEN say this_is_the_canon_it_is-at-canon
    support: 7
    probability: 0.4118
    alternatives:
      let_me_introduce_the_canon-at-canon: 0.2941
      the_canon_is_one_of_our-at-canon: 0.2941
    source: compiled
    evidence:
      - camera-shop-0-000162#17
      - camera-shop-0-000210#3
      - camera-shop-0-000229#2
  - rule: IF customer what_s_the_alpha_like THEN say let_me_introduce_the_sony-at-sony
    support: 7
    probability: 0.4667
    alternatives:
      the_sony_is_one_of_our-at-sony: 0.3333
      this_is_the_sony_it_is-at-sony: 0.2
    source: compiled
    evidence:
      - camera-shop-0-000101#5
      - camera-shop-0-000106#6
      - camera-shop-0-000496#5
  - rule: IF customer is_that_camera_a_point_and THEN say no_unfortunately_this_one_is_not-at-canon
    support: 3
    probability: 0.3333
    alternatives:
      no_it_is_not_a_point-at-canon: 0.2222
      no_unfortunately_this_one_is_not-at-sony: 0.2222
      yes_it_is_a_point_and-at-nikon: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000056#5
      - camera-shop-0-000360#4
      - camera-shop-0-000625#21
  - rule: IF customer high THEN say hi_are_you_looking_for_anything-at-middle
    support: 3
    probability: 0.6
    alternatives:
      good_afternoon_how_can_i_help-at-middle: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000103#3
      - camera-shop-0-000108#2
      - camera-shop-0-000127#1
  - rule: IF customer and_how_good_is_the_autofocus THEN say no_it_is_not_equipped_with_2-at-canon
    support: 6
    probability: 0.4286
    alternatives:
      no_unfortunately_this_one_is_not_15-at-canon: 0.2857
      not_really_no-at-canon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000132#3
      - camera-shop-0-000173#5
      - camera-shop-0-000550#3
  - rule: IF customer how_is_the_iso_on_that THEN say no_it_is_not_great_at-at-nikon
    support: 3
    probability: 0.3333
    alternatives:
      no_it_is_not_great_at-at-sony: 0.2222
      not_really_no-at-nikon: 0.2222
      yes_it_is_great_at_high-at-canon: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000089#4
      - camera-shop-0-000124#7
      - camera-shop-0-000428#11
  - rule: IF customer how_is_the_iso_on_that, topic camera THEN say no_it_is_not_great_at-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000124#7
      - camera-shop-0-000428#11
      - camera-shop-0-001066#10
  - rule: IF customer how_is_the_iso_on_that, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000089#4
      - camera-shop-0-001182#10
      - camera-shop-0-001959#12
  - rule: IF customer how_is_the_iso_on_that, topic pink THEN say yes_it_is_great_at_high-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000956#4
      - camera-shop-0-001453#11
  - rule: IF customer and_is_that_one_easy_to THEN say no_unfortunately_this_one_is_not-at-sony
    support: 3
    probability: 0.3333
    alternatives:
      no_it_is_not_a_point-at-canon: 0.2222
      no_it_is_not_a_point-at-sony: 0.2222
      yes_it_is_a_point_and-at-nikon: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000122#9
      - camera-shop-0-000220#6
      - camera-shop-0-000302#3
  - rule: IF customer are_there_scene_modes_on_this_2 THEN say it_is_full_of_preset_modes-at-sony
    support: 3
    probability: 0.375
    alternatives:
      not_really_no-at-canon: 0.375
      yes_it_is_full_of_preset-at-sony: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000062#13
      - camera-shop-0-000281#5
      - camera-shop-0-000325#9
  - rule: IF customer are_there_scene_modes_on_this_2, topic think THEN say yes_it_is_full_of_preset-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000671#10
      - camera-shop-0-001205#9
      - camera-shop-0-001550#7
  - rule: IF customer and_are_there_art_filters_on_2 THEN say it_is_full_of_artistic_modes-at-sony
    support: 6
    probability: 0.6667
    alternatives:
      yes_it_is_full_of_artistic-at-sony: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000166#12
      - camera-shop-0-000194#4
      - camera-shop-0-000225#3
  - rule: IF customer um_does_this_canon_have_full THEN say it_is_fully_manual_if_you-at-canon
    support: 4
    probability: 0.3636
    alternatives:
      yes_it_is_fully_manual_if-at-canon: 0.2727
      yeah_this_one_is_fully_manual-at-canon: 0.1818
      yes_it_is_fully_manual_if_3-at-canon: 0.1818
    source: compiled
    evidence:
      - camera-shop-0-000051#4
      - camera-shop-0-000367#8
      - camera-shop-0-000711#4
  - rule: IF customer um_does_this_canon_have_full, topic think THEN say yes_it_is_fully_manual_if-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000367#8
      - camera-shop-0-001282#16
      - camera-shop-0-001630#3
  - rule: IF customer i_ll_take_this_nikon THEN say excellent_choice_let_s_go_to-at-nikon
    support: 7
    probability: 0.4375
    alternatives:
      great_i_ll_ring_you_up-at-nikon: 0.4375
      thank_you_i_ll_get_one-at-nikon: 0.125
    source: compiled
    evidence:
      - camera-shop-0-000136#5
      - camera-shop-0-000173#23
      - camera-shop-0-000187#10
  - rule: IF customer um_does_the_sony_alpha_come THEN say it_is_available_in_silver-at-sony
    support: 2
    probability: 0.3333
    alternatives:
      no_it_is_not_available_in_5-at-sony: 0.3333
      not_really_no-at-sony: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000113#10
      - camera-shop-0-000149#3
      - camera-shop-0-000378#8
  - rule: IF customer um_does_the_alpha_come_in THEN say it_is_available_in_silver-at-sony
    support: 3
    probability: 0.375
    alternatives:
      not_really_no-at-sony: 0.375
      yeah_this_one_is_available_in-at-sony: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000013#12
      - camera-shop-0-000052#11
      - camera-shop-0-000069#11
  - rule: IF customer um_does_the_alpha_come_in, topic camera THEN say yeah_this_one_is_available_in-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000558#10
      - camera-shop-0-001320#2
  - rule: IF customer um_does_the_alpha_come_in, topic think THEN say not_really_no-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001065#4
      - camera-shop-0-001602#7
  - rule: IF customer does_the_nikon_coolpix_come_in THEN say yes_it_is_available_in_purple-at-nikon
    support: 4
    probability: 0.6667
    alternatives:
      no_it_is_not_available_in_3-at-nikon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000028#3
      - camera-shop-0-000054#6
      - camera-shop-0-000060#19
  - rule: IF customer does_the_nikon_coolpix_come_in, topic camera THEN say no_it_is_not_available_in_3-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000467#4
      - camera-shop-0-000594#6
      - camera-shop-0-000923#3
  - rule: IF customer um_does_this_canon_come_in THEN say no_it_is_not_available_in_3-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000243#9
      - camera-shop-0-000252#5
      - camera-shop-0-000413#6
  - rule: IF customer can_this_one_do_beauty_retouching THEN say not_really_no-at-sony
    support: 3
    probability: 0.375
    alternatives:
      yeah_this_one_is_equipped_with_2-at-nikon: 0.375
      no_unfortunately_this_one_is_not_4-at-canon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000146#9
      - camera-shop-0-000371#5
      - camera-shop-0-000482#21
  - rule: IF customer and_can_this_sony_do_beauty THEN say no_it_is_not_equipped_with-at-sony
    support: 5
    probability: 0.3846
    alternatives:
      no_unfortunately_this_one_is_not_4-at-sony: 0.3846
      not_really_no-at-sony: 0.2308
    source: compiled
    evidence:
      - camera-shop-0-000122#11
      - camera-shop-0-000279#7
      - camera-shop-0-000437#9
  - rule: IF customer and_can_this_sony_do_beauty, topic buy THEN say no_unfortunately_this_one_is_not_4-at-sony
    support: 5
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000522#8
      - camera-shop-0-001681#4
      - camera-shop-0-001758#3
  - rule: IF customer can_this_camera_do_long_exposure THEN say yes_it_is_able_to_do-at-canon
    support: 3
    probability: 0.3
    alternatives:
      yes_it_is_able_to_do_3-at-canon: 0.3
      not_really_no-at-nikon: 0.2
      yes_it_is_able_to_do_2-at-canon: 0.2
    source: compiled
    evidence:
      - camera-shop-0-000133#3
      - camera-shop-0-000156#6
      - camera-shop-0-000159#5
  - rule: IF customer can_this_camera_do_long_exposure, topic camera THEN say yes_it_is_able_to_do_3-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000156#6
      - camera-shop-0-000159#5
      - camera-shop-0-000430#10
  - rule: IF customer can_this_camera_do_long_exposure, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000133#3
      - camera-shop-0-001462#5
      - camera-shop-0-001979#16
  - rule: IF customer can_this_camera_do_long_exposure, topic think THEN say yes_it_is_able_to_do_2-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000203#3
      - camera-shop-0-001208#5
  - rule: IF customer tell_me_about_the_nikon_coolpix THEN say this_is_the_nikon_it_is-at-nikon
    support: 6
    probability: 0.5455
    alternatives:
      let_me_introduce_the_nikon-at-nikon: 0.2727
      the_nikon_is_one_of_our-at-nikon: 0.1818
    source: compiled
    evidence:
      - camera-shop-0-000217#3
      - camera-shop-0-000298#10
      - camera-shop-0-000339#3
  - rule: IF customer what_s_the_canon_eos_like THEN say let_me_introduce_the_canon-at-canon
    support: 7
    probability: 0.5385
    alternatives:
      the_canon_is_one_of_our-at-canon: 0.2308
      this_is_the_canon_it_is-at-canon: 0.2308
    source: compiled
    evidence:
      - camera-shop-0-000156#8
      - camera-shop-0-000240#6
      - camera-shop-0-000424#2
  - rule: IF customer how_is_the_iso_on_the THEN say no_it_is_not_great_at-at-sony
    support: 6
    probability: 0.6
    alternatives:
      not_really_no-at-sony: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000182#5
      - camera-shop-0-000271#6
      - camera-shop-0-000405#16
  - rule: IF customer nothing THEN say over_here_we_have_the_nikon-at-middle
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000002#11
      - camera-shop-0-000044#2
      - camera-shop-0-000049#2
  - rule: IF customer does_this_weigh_a_lot THEN say not_really_no-at-sony
    support: 4
    probability: 0.5
    alternatives:
      it_is_quite_heavy-at-canon: 0.25
      no_it_is_not_quite_heavy-at-nikon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000024#10
      - camera-shop-0-000088#8
      - camera-shop-0-000137#9
  - rule: IF customer does_this_weigh_a_lot, topic think THEN say it_is_quite_heavy-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000137#9
      - camera-shop-0-000457#3
      - camera-shop-0-001081#8
  - rule: IF customer how_is_the_iso_on_this_2 THEN say yes_it_is_great_at_high-at-canon
    support: 5
    probability: 0.4545
    alternatives:
      no_it_is_not_great_at-at-sony: 0.1818
      no_unfortunately_this_one_is_not_3-at-sony: 0.1818
      yes_it_is_great_at_high_2-at-canon: 0.1818
    source: compiled
    evidence:
      - camera-shop-0-000127#7
      - camera-shop-0-000463#6
      - camera-shop-0-000548#15
  - rule: IF customer is_it_pricey THEN say it_is_on_the_expensive_side-at-canon
    support: 3
    probability: 0.3
    alternatives:
      no_it_is_not_on_the-at-sony: 0.3
      no_unfortunately_this_one_is_not_12-at-sony: 0.2
      not_really_no-at-nikon: 0.2
    source: compiled
    evidence:
      - camera-shop-0-000036#8
      - camera-shop-0-000200#7
      - camera-shop-0-000648#8
  - rule: IF customer does_this_have_bulb_mode THEN say no_unfortunately_this_one_is_not_11-at-nikon
    support: 5
    probability: 0.3846
    alternatives:
      yeah_this_one_is_equipped_with_3-at-canon: 0.3077
      it_is_equipped_with_a_bulb-at-canon: 0.1538
      not_really_no-at-nikon: 0.1538
    source: compiled
    evidence:
      - camera-shop-0-000010#12
      - camera-shop-0-000035#6
      - camera-shop-0-000079#5
  - rule: IF customer does_this_have_bulb_mode, topic think THEN say yeah_this_one_is_equipped_with_3-at-canon
    support: 4
    probability: 0.6667
    alternatives:
      it_is_equipped_with_a_bulb-at-canon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000035#6
      - camera-shop-0-000079#5
      - camera-shop-0-000864#12
  - rule: IF customer um_does_this_long_have_modes THEN say no_unfortunately_this_one_is_not_5-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000278#19
      - camera-shop-0-000302#15
      - camera-shop-0-000603#9
  - rule: IF customer does_that_one_have_a_full THEN say no_it_is_not_a_full-at-nikon
    support: 3
    probability: 0.6
    alternatives:
      no_it_is_not_a_full-at-sony: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000063#7
      - camera-shop-0-000206#10
      - camera-shop-0-000312#7
  - rule: IF customer does_that_one_have_a_full, topic camera THEN say no_it_is_not_a_full-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000206#10
      - camera-shop-0-000374#6
      - camera-shop-0-000621#6
  - rule: IF customer does_it_have_a_full_frame THEN say it_is_a_full_frame_camera-at-canon
    support: 4
    probability: 0.3333
    alternatives:
      no_unfortunately_this_one_is_not_2-at-sony: 0.3333
      no_unfortunately_this_one_is_not_2-at-nikon: 0.1667
      not_really_no-at-nikon: 0.1667
    source: compiled
    evidence:
      - camera-shop-0-000126#5
      - camera-shop-0-000139#4
      - camera-shop-0-000144#9
  - rule: IF customer does_it_have_a_full_frame, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000144#9
      - camera-shop-0-000675#8
      - camera-shop-0-001592#10
  - rule: IF customer and_can_i_control_everything_manually_3 THEN say yes_it_is_fully_manual_if-at-canon
    support: 3
    probability: 0.4286
    alternatives:
      no_unfortunately_this_one_is_not_10-at-nikon: 0.2857
      yes_it_is_fully_manual_if_3-at-canon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000139#8
      - camera-shop-0-000206#12
      - camera-shop-0-000353#7
  - rule: IF customer and_can_i_control_everything_manually_3, topic camera THEN say yes_it_is_fully_manual_if_3-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000139#8
      - camera-shop-0-000519#5
      - camera-shop-0-000741#4
  - rule: IF customer can_this_camera_do_beauty_retouching THEN say it_is_equipped_with_glamour_retouch-at-nikon
    support: 4
    probability: 0.4444
    alternatives:
      no_it_is_not_equipped_with-at-canon: 0.3333
      not_really_no-at-canon: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000155#5
      - camera-shop-0-000162#6
      - camera-shop-0-000379#7
  - rule: IF customer can_it_do_beauty_retouching THEN say no_it_is_not_equipped_with-at-canon
    support: 3
    probability: 0.3
    alternatives:
      not_really_no-at-sony: 0.3
      it_is_equipped_with_glamour_retouch-at-nikon: 0.2
      yes_it_is_equipped_with_glamour_3-at-nikon: 0.2
    source: compiled
    evidence:
      - camera-shop-0-000013#20
      - camera-shop-0-000036#7
      - camera-shop-0-000144#10
  - rule: IF customer can_it_do_beauty_retouching, topic think THEN say not_really_no-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001578#23
      - camera-shop-0-001995#3
  - rule: IF customer does_this_one_have_retouch_effects THEN say no_it_is_not_equipped_with-at-canon
    support: 2
    probability: 0.5
    alternatives:
      no_unfortunately_this_one_is_not_4-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000088#5
      - camera-shop-0-000519#4
      - camera-shop-0-000650#8
  - rule: IF customer does_this_one_have_retouch_effects, topic buy THEN say no_unfortunately_this_one_is_not_4-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000929#11
      - camera-shop-0-001114#9
  - rule: IF customer can_i_get_this_in_red THEN say it_is_available_in_red-at-nikon
    support: 2
    probability: 0.3333
    alternatives:
      no_it_is_not_available_in_4-at-canon: 0.3333
      not_really_no-at-canon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000010#4
      - camera-shop-0-000260#10
      - camera-shop-0-000270#5
  - rule: IF customer and_can_is_the_canon_in THEN say no_it_is_not_available_in_4-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000108#11
      - camera-shop-0-000147#7
      - camera-shop-0-000188#18
  - rule: IF customer can_this_one_do_long_exposure THEN say not_really_no-at-nikon
    support: 5
    probability: 0.5556
    alternatives:
      yes_it_is_able_to_do-at-canon: 0.4444
    source: compiled
    evidence:
      - camera-shop-0-000069#4
      - camera-shop-0-000091#4
      - camera-shop-0-000153#4
  - rule: IF customer can_this_one_do_long_exposure, topic pink THEN say yes_it_is_able_to_do-at-canon
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000551#7
      - camera-shop-0-000571#6
      - camera-shop-0-001055#4
  - rule: IF customer um_can_that_one_do_long THEN say yes_it_is_able_to_do-at-sony
    support: 3
    probability: 0.3333
    alternatives:
      not_really_no-at-nikon: 0.2222
      yeah_this_one_is_able_to-at-canon: 0.2222
      yes_it_is_able_to_do_2-at-canon: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000005#9
      - camera-shop-0-000176#11
      - camera-shop-0-000352#3
  - rule: IF customer um_can_that_one_do_long, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000005#9
      - camera-shop-0-000176#11
      - camera-shop-0-000352#3
  - rule: IF customer um_can_that_one_do_long, topic think THEN say yes_it_is_able_to_do_2-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000812#13
      - camera-shop-0-001142#6
  - rule: IF customer what_about_this_canon THEN say let_me_introduce_the_canon-at-canon
    support: 6
    probability: 0.375
    alternatives:
      this_is_the_canon_it_is-at-canon: 0.375
      the_canon_is_one_of_our-at-canon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000029#2
      - camera-shop-0-000219#7
      - camera-shop-0-000287#9
  - rule: IF customer tell_me_about_the_coolpix THEN say this_is_the_nikon_it_is-at-nikon
    support: 7
    probability: 0.4667
    alternatives:
      the_nikon_is_one_of_our-at-nikon: 0.2667
      let_me_introduce_the_nikon-at-nikon: 0.1333
      lots_me_introduce_the_nikon-at-nikon: 0.1333
    source: compiled
    evidence:
      - camera-shop-0-000171#11
      - camera-shop-0-000332#6
      - camera-shop-0-000335#7
  - rule: IF customer can_you_tell_me_about_the_5 THEN say the_canon_is_one_of_our-at-canon
    support: 7
    probability: 0.7
    alternatives:
      let_me_introduce_the_canon-at-canon: 0.3
    source: compiled
    evidence:
      - camera-shop-0-000041#13
      - camera-shop-0-000252#2
      - camera-shop-0-000342#8
  - rule: IF customer what_s_the_nikon_coolpix_like THEN say let_me_introduce_the_nikon-at-nikon
    support: 6
    probability: 0.4286
    alternatives:
      the_nikon_is_one_of_our-at-nikon: 0.3571
      this_is_the_nikon_it_is-at-nikon: 0.2143
    source: compiled
    evidence:
      - camera-shop-0-000030#7
      - camera-shop-0-000188#7
      - camera-shop-0-000418#7
  - rule: IF customer what_s_the_sony_alpha_like THEN say let_me_introduce_the_sony-at-sony
    support: 4
    probability: 0.3333
    alternatives:
      the_sony_is_one_of_our-at-sony: 0.3333
      this_is_the_sony_it_is-at-sony: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000176#2
      - camera-shop-0-000342#4
      - camera-shop-0-000729#4
  - rule: IF customer okay_i_think_i_ll_buy_5 THEN say great_i_ll_ring_you_up-at-nikon
    support: 8
    probability: 0.5333
    alternatives:
      thank_you_i_ll_get_one-at-nikon: 0.2667
      excellent_choice_let_s_go_to-at-nikon: 0.2
    source: compiled
    evidence:
      - camera-shop-0-000079#11
      - camera-shop-0-000095#5
      - camera-shop-0-000199#4
  - rule: IF customer okay_i_think_i_ll_buy_6 THEN say great_i_ll_ring_you_up-at-canon
    support: 7
    probability: 0.4667
    alternatives:
      thank_you_i_ll_get_one-at-canon: 0.3333
      excellent_choice_let_s_go_to-at-canon: 0.2
    source: compiled
    evidence:
      - camera-shop-0-000170#10
      - camera-shop-0-000198#7
      - camera-shop-0-000262#10
  - rule: IF customer um_does_this_camera_have_artistic THEN say no_it_is_not_full_of-at-canon
    support: 3
    probability: 0.25
    alternatives:
      no_it_is_not_full_of-at-nikon: 0.25
      no_unfortunately_this_one_is_not_5-at-canon: 0.25
      not_really_no-at-canon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000339#9
      - camera-shop-0-000342#13
      - camera-shop-0-000626#3
  - rule: IF customer um_does_this_camera_have_artistic, topic camera THEN say no_it_is_not_full_of-at-nikon
    support: 3
    probability: 0.3333
    alternatives:
      no_unfortunately_this_one_is_not_5-at-canon: 0.3333
      not_really_no-at-canon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000339#9
      - camera-shop-0-000342#13
      - camera-shop-0-000626#3
  - rule: IF customer um_is_the_alpha_light THEN say it_is_very_light-at-sony
    support: 4
    probability: 0.3333
    alternatives:
      yeah_this_one_is_very_light-at-sony: 0.25
      yes_it_is_very_light_which-at-sony: 0.25
      yes_it_is_very_high-at-sony: 0.1667
    source: compiled
    evidence:
      - camera-shop-0-000032#17
      - camera-shop-0-000047#3
      - camera-shop-0-000052#6
  - rule: IF customer um_is_the_alpha_light, topic think THEN say yes_it_is_very_light_which-at-sony
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000824#8
      - camera-shop-0-000890#11
      - camera-shop-0-001802#6
  - rule: IF customer there THEN say welcome_how_can_i_help-at-middle
    support: 6
    probability: 0.4
    alternatives:
      hi_are_you_looking_for_anything-at-middle: 0.2
      good_afternoon_how_can_i_help-at-middle: 0.1333
      have_a_nice_day-at-canon: 0.1333
    source: compiled
    evidence:
      - camera-shop-0-000161#1
      - camera-shop-0-000307#1
      - camera-shop-0-000379#13
  - rule: IF customer is_this_heavy THEN say yeah_this_one_is_quite_heavy-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000103#6
      - camera-shop-0-000120#4
      - camera-shop-0-000289#3
  - rule: IF customer and_how_heavy_is_the_canon THEN say no_it_is_not_very_light-at-canon
    support: 5
    probability: 0.625
    alternatives:
      no_unfortunately_this_one_is_not_20-at-canon: 0.375
    source: compiled
    evidence:
      - camera-shop-0-000023#5
      - camera-shop-0-000035#7
      - camera-shop-0-000139#2
  - rule: IF customer and_how_heavy_is_the_canon, topic camera THEN say no_unfortunately_this_one_is_not_20-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000139#2
      - camera-shop-0-000227#4
      - camera-shop-0-000397#2
  - rule: IF customer um_how_many_autofocus_points_does THEN say not_really_no-at-canon
    support: 4
    probability: 0.5714
    alternatives:
      no_unfortunately_this_one_is_not_15-at-canon: 0.4286
    source: compiled
    evidence:
      - camera-shop-0-000188#8
      - camera-shop-0-000230#3
      - camera-shop-0-000314#6
  - rule: IF customer um_how_many_autofocus_points_does_2 THEN say yeah_this_one_is_equipped_with-at-nikon
    support: 3
    probability: 0.25
    alternatives:
      yes_it_is_equipped_with_many-at-nikon: 0.25
      not_really_no-at-canon: 0.1667
      yes_it_is_equipped_with_many-at-canon: 0.1667
    source: compiled
    evidence:
      - camera-shop-0-000174#4
      - camera-shop-0-000304#22
      - camera-shop-0-000430#6
  - rule: IF customer um_how_many_autofocus_points_does_2, topic huh THEN say yes_it_is_equipped_with_many-at-nikon
    support: 3
    probability: 0.6
    alternatives:
      yes_it_is_equipped_with_many-at-canon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000304#22
      - camera-shop-0-000430#6
      - camera-shop-0-000604#12
  - rule: IF customer um_how_many_autofocus_points_does_2, topic pink THEN say yes_it_is_equipped_with_many-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000174#4
      - camera-shop-0-000706#2
      - camera-shop-0-000844#4
  - rule: IF customer how_good_is_the_autofocus_on_3 THEN say yes_it_is_equipped_with_many-at-nikon
    support: 4
    probability: 0.5714
    alternatives:
      no_it_is_not_equipped_with_2-at-canon: 0.4286
    source: compiled
    evidence:
      - camera-shop-0-000086#5
      - camera-shop-0-000411#7
      - camera-shop-0-000419#9
  - rule: IF customer how_good_is_the_autofocus_on_3, topic camera THEN say no_it_is_not_equipped_with_2-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000425#11
      - camera-shop-0-001209#3
      - camera-shop-0-001278#11
  - rule: IF customer and_how_good_is_the_autofocus_2 THEN say no_it_is_not_equipped_with_2-at-canon
    support: 3
    probability: 0.375
    alternatives:
      not_really_no-at-canon: 0.375
      yes_it_is_equipped_with_many-at-nikon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000127#14
      - camera-shop-0-000229#4
      - camera-shop-0-000317#10
  - rule: IF customer and_how_good_is_the_autofocus_2, topic huh THEN say yes_it_is_equipped_with_many-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001648#6
      - camera-shop-0-001841#7
  - rule: IF customer how_much_is_that_camera THEN say it_is_quite_cheap-at-nikon
    support: 4
    probability: 0.4
    alternatives:
      it_is_quite_cheap-at-sony: 0.2
      no_it_is_not_quite_cheap-at-canon: 0.2
      no_unfortunately_this_one_is_not_21-at-canon: 0.2
    source: compiled
    evidence:
      - camera-shop-0-000089#5
      - camera-shop-0-000129#6
      - camera-shop-0-000149#5
  - rule: IF customer is_this_camera_easy_to_just THEN say yeah_this_one_is_a_point-at-nikon
    support: 4
    probability: 0.5
    alternatives:
      no_unfortunately_this_one_is_not-at-canon: 0.25
      not_really_no-at-canon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000217#4
      - camera-shop-0-000246#5
      - camera-shop-0-000314#12
  - rule: IF customer and_is_it_easy_to_just THEN say not_really_no-at-canon
    support: 3
    probability: 0.6
    alternatives:
      no_it_is_not_a_point-at-sony: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000022#10
      - camera-shop-0-000054#7
      - camera-shop-0-000113#25
  - rule: IF customer um_is_this_canon_a_point THEN say no_unfortunately_this_one_is_not-at-canon
    support: 4
    probability: 0.4444
    alternatives:
      no_it_is_not_a_point-at-canon: 0.3333
      not_really_no-at-canon: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000098#4
      - camera-shop-0-000372#3
      - camera-shop-0-000466#9
  - rule: IF customer um_is_this_canon_a_point, topic camera THEN say no_it_is_not_a_point-at-canon
    support: 2
    probability: 0.3333
    alternatives:
      no_unfortunately_this_one_is_not-at-canon: 0.3333
      not_really_no-at-canon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000372#3
      - camera-shop-0-000859#3
      - camera-shop-0-000957#3
  - rule: IF customer and_is_this_a_proper_dslr THEN say it_is_a_dslr-at-canon
    support: 2
    probability: 0.3333
    alternatives:
      no_unfortunately_this_one_is_not_6-at-nikon: 0.3333
      not_really_no-at-nikon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000023#13
      - camera-shop-0-000113#19
      - camera-shop-0-000141#5
  - rule: IF customer and_does_this_camera_have_high THEN say no_unfortunately_this_one_is_not_3-at-nikon
    support: 4
    probability: 0.4444
    alternatives:
      yes_it_is_great_at_high-at-canon: 0.3333
      not_really_no-at-sony: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000051#5
      - camera-shop-0-000305#15
      - camera-shop-0-000413#4
  - rule: IF customer and_does_this_camera_have_high, topic pink THEN say yes_it_is_great_at_high-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000051#5
      - camera-shop-0-001203#11
      - camera-shop-0-001235#13
  - rule: IF customer are_there_art_filters_on_that THEN say it_is_full_of_artistic_modes-at-sony
    support: 2
    probability: 0.25
    alternatives:
      no_it_is_not_full_of-at-nikon: 0.25
      no_unfortunately_this_one_is_not_5-at-nikon: 0.25
      not_really_no-at-canon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000087#3
      - camera-shop-0-000394#14
      - camera-shop-0-000507#8
  - rule: IF customer are_there_art_filters_on_that, topic camera THEN say no_it_is_not_full_of-at-nikon
    support: 2
    probability: 0.3333
    alternatives:
      no_unfortunately_this_one_is_not_5-at-nikon: 0.3333
      not_really_no-at-canon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000507#8
      - camera-shop-0-000509#3
      - camera-shop-0-000805#10
  - rule: IF customer does_this_camera_have_a_full THEN say it_is_a_full_frame_camera-at-canon
    support: 2
    probability: 0.25
    alternatives:
      no_unfortunately_this_one_is_not_2-at-sony: 0.25
      not_really_no-at-sony: 0.25
      yeah_this_one_is_a_full-at-canon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000140#6
      - camera-shop-0-000190#12
      - camera-shop-0-000392#4
  - rule: IF customer um_does_this_one_have_full THEN say it_is_fully_manual_if_you-at-canon
    support: 3
    probability: 0.3
    alternatives:
      no_it_is_not_fully_manual-at-nikon: 0.3
      no_unfortunately_this_one_is_not_10-at-nikon: 0.2
      yeah_this_one_is_fully_manual-at-canon: 0.2
    source: compiled
    evidence:
      - camera-shop-0-000167#3
      - camera-shop-0-000170#5
      - camera-shop-0-000184#4
  - rule: IF customer maybe_i_ll_come_back THEN say no_problem_come_back_any_time-at-nikon
    support: 3
    probability: 0.375
    alternatives:
      of_course-at-canon: 0.375
      sure_take_your_time-at-canon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000157#13
      - camera-shop-0-000402#9
      - camera-shop-0-000460#3
  - rule: IF customer does_this_come_in_different_colors THEN say it_is_available_in_lots_of-at-nikon
    support: 4
    probability: 0.3636
    alternatives:
      no_it_is_not_available_in_5-at-canon: 0.2727
      no_unfortunately_this_one_is_not_9-at-sony: 0.1818
      yeah_this_one_is_available_in_4-at-nikon: 0.1818
    source: compiled
    evidence:
      - camera-shop-0-000129#4
      - camera-shop-0-000172#8
      - camera-shop-0-000183#7
  - rule: IF customer does_this_come_in_different_colors, topic huh THEN say yeah_this_one_is_available_in_4-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000183#7
      - camera-shop-0-000277#7
      - camera-shop-0-000511#5
  - rule: IF customer can_i_take_long_exposure_shots THEN say no_it_is_not_able_to-at-nikon
    support: 2
    probability: 0.3333
    alternatives:
      yes_it_is_able_to_do_2-at-canon: 0.3333
      yes_it_is_able_to_do_5-at-canon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000011#11
      - camera-shop-0-000074#8
      - camera-shop-0-000279#10
  - rule: IF customer can_i_take_long_exposure_shots, topic think THEN say yes_it_is_able_to_do_2-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000811#10
      - camera-shop-0-001272#14
      - camera-shop-0-001378#8
  - rule: IF customer can_this_camera_do_bulb_exposures THEN say it_is_equipped_with_a_bulb-at-canon
    support: 3
    probability: 0.3
    alternatives:
      no_it_is_not_equipped_with_3-at-sony: 0.3
      no_unfortunately_this_one_is_not_11-at-sony: 0.2
      not_really_no-at-sony: 0.2
    source: compiled
    evidence:
      - camera-shop-0-000063#31
      - camera-shop-0-000095#4
      - camera-shop-0-000128#3
  - rule: IF customer what_about_the_sony_alpha THEN say let_me_introduce_the_sony-at-sony
    support: 6
    probability: 0.5
    alternatives:
      the_sony_is_one_of_our-at-sony: 0.25
      this_is_the_sony_it_is-at-sony: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000060#25
      - camera-shop-0-000193#18
      - camera-shop-0-000208#2
  - rule: IF customer can_you_tell_me_about_this_3 THEN say the_sony_is_one_of_our-at-sony
    support: 5
    probability: 0.3846
    alternatives:
      let_me_introduce_the_sony-at-sony: 0.3077
      this_is_the_sony_it_is-at-sony: 0.3077
    source: compiled
    evidence:
      - camera-shop-0-000087#2
      - camera-shop-0-000241#4
      - camera-shop-0-000431#2
  - rule: IF customer i_want_to_buy_this_canon THEN say excellent_choice_let_s_go_to-at-canon
    support: 5
    probability: 0.3846
    alternatives:
      great_i_ll_ring_you_up-at-canon: 0.3077
      thank_you_i_ll_get_one-at-canon: 0.3077
    source: compiled
    evidence:
      - camera-shop-0-000062#19
      - camera-shop-0-000073#6
      - camera-shop-0-000169#15
  - rule: IF customer think_it_over THEN say of_course-at-nikon
    support: 3
    probability: 0.3333
    alternatives:
      no_problem_come_back_any_time-at-nikon: 0.2222
      of_course-at-canon: 0.2222
      of_course-at-sony: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000241#11
      - camera-shop-0-000471#15
      - camera-shop-0-000524#5
  - rule: IF customer okay_for_the_information THEN say great_thanks_for_your_time_have-at-nikon
    support: 2
    probability: 0.3333
    alternatives:
      have_a_nice_day-at-nikon: 0.3333
      thanks_for_stopping_by-at-canon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000025#4
      - camera-shop-0-000049#6
      - camera-shop-0-000484#6
  - rule: IF customer okay_for_the_information, topic think THEN say thanks_for_stopping_by-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000025#4
      - camera-shop-0-000539#7
      - camera-shop-0-000998#11
  - rule: IF customer you_very_much THEN say thank_you_for_coming-at-nikon
    support: 3
    probability: 0.6
    alternatives:
      thanks_for_stopping_by-at-nikon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000004#5
      - camera-shop-0-000150#5
      - camera-shop-0-000456#9
  - rule: IF customer does_this_camera_weigh_a_lot THEN say it_is_quite_heavy-at-canon
    support: 4
    probability: 0.5
    alternatives:
      yeah_this_one_is_quite_heavy-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000012#21
      - camera-shop-0-000077#3
      - camera-shop-0-000335#4
  - rule: IF customer does_this_camera_weigh_a_lot, topic pink THEN say yeah_this_one_is_quite_heavy-at-canon
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000695#5
      - camera-shop-0-001273#7
      - camera-shop-0-001307#4
  - rule: IF customer is_there_a_white_version_of_2 THEN say no_it_is_not_available_in_3-at-nikon
    support: 3
    probability: 0.2727
    alternatives:
      it_is_available_in_white-at-sony: 0.1818
      no_unfortunately_this_one_is_not_13-at-nikon: 0.1818
      not_really_no-at-nikon: 0.1818
    source: compiled
    evidence:
      - camera-shop-0-000146#3
      - camera-shop-0-000253#4
      - camera-shop-0-000305#11
  - rule: IF customer is_there_a_white_version_of_2, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000305#11
      - camera-shop-0-000322#4
      - camera-shop-0-001360#13
  - rule: IF customer is_there_a_white_version_of_2, topic think THEN say no_unfortunately_this_one_is_not_13-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000597#6
      - camera-shop-0-000863#11
  - rule: IF customer i_ll_pink_it_over THEN say no_problem_come_back_any_time-at-nikon
    support: 3
    probability: 0.4286
    alternatives:
      good_afternoon_how_can_i_help-at-middle: 0.2857
      of_course-at-canon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000099#6
      - camera-shop-0-000189#3
      - camera-shop-0-000292#10
  - rule: IF customer i_ll_pink_it_over, topic camera THEN say good_afternoon_how_can_i_help-at-middle
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000508#1
      - camera-shop-0-000996#1
      - camera-shop-0-001036#1
  - rule: IF customer and_how_heavy_is_this THEN say no_it_is_not_very_light-at-canon
    support: 5
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000278#20
      - camera-shop-0-000312#6
      - camera-shop-0-000403#4
  - rule: IF customer how_many_autofocus_points_does_it THEN say no_it_is_not_equipped_with_2-at-canon
    support: 3
    probability: 0.3
    alternatives:
      no_unfortunately_this_one_is_not_15-at-canon: 0.3
      yes_it_is_equipped_with_many-at-nikon: 0.2
      yes_it_is_equipped_with_many-at-sony: 0.2
    source: compiled
    evidence:
      - camera-shop-0-000145#5
      - camera-shop-0-000171#12
      - camera-shop-0-000223#5
  - rule: IF customer how_many_autofocus_points_does_it, topic camera THEN say no_unfortunately_this_one_is_not_15-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000305#9
      - camera-shop-0-000525#9
  - rule: IF customer how_many_autofocus_points_does_it, topic huh THEN say yes_it_is_equipped_with_many-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000882#7
      - camera-shop-0-001468#9
      - camera-shop-0-001479#11
  - rule: IF customer how_many_autofocus_points_does_it, topic pink THEN say yes_it_is_equipped_with_many-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000145#5
      - camera-shop-0-000223#5
      - camera-shop-0-000250#8
  - rule: IF customer is_this_one_pricey THEN say not_really_no-at-nikon
    support: 4
    probability: 0.5
    alternatives:
      no_it_is_not_on_the-at-nikon: 0.25
      yeah_this_one_is_on_the-at-canon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000304#12
      - camera-shop-0-000480#4
      - camera-shop-0-000604#11
  - rule: IF customer is_that_camera_easy_to_just THEN say no_it_is_not_a_point-at-sony
    support: 3
    probability: 0.375
    alternatives:
      not_really_no-at-canon: 0.375
      no_it_is_not_a_point-at-canon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000104#6
      - camera-shop-0-000108#14
      - camera-shop-0-000302#8
  - rule: IF customer um_is_the_nikon_coolpix_a THEN say yes_it_is_a_point_and-at-nikon
    support: 4
    probability: 0.3636
    alternatives:
      yes_it_is_a_point_and_2-at-nikon: 0.2727
      yeah_this_one_is_a_any-at-nikon: 0.1818
      yeah_this_one_is_a_point-at-nikon: 0.1818
    source: compiled
    evidence:
      - camera-shop-0-000333#4
      - camera-shop-0-000558#2
      - camera-shop-0-000567#10
  - rule: IF customer um_is_the_nikon_coolpix_a, topic think THEN say yes_it_is_a_point_and_2-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000558#2
      - camera-shop-0-001089#9
      - camera-shop-0-001602#3
  - rule: IF customer is_this_one_a_proper_dslr THEN say no_unfortunately_this_one_is_not_6-at-nikon
    support: 3
    probability: 0.4286
    alternatives:
      it_is_a_dslr-at-canon: 0.2857
      no_it_is_not_a_dslr-at-nikon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000314#18
      - camera-shop-0-000722#6
      - camera-shop-0-000822#12
  - rule: IF customer is_this_one_a_proper_dslr, topic huh THEN say it_is_a_dslr-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001081#7
      - camera-shop-0-001357#12
      - camera-shop-0-001415#21
  - rule: IF customer is_this_mirrorless THEN say no_it_is_not_a_mirrorless-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000063#10
      - camera-shop-0-000119#9
      - camera-shop-0-000122#10
  - rule: IF customer does_that_camera_have_bulb_mode THEN say no_it_is_not_equipped_with_3-at-nikon
    support: 3
    probability: 0.2308
    alternatives:
      it_is_equipped_with_a_bulb-at-canon: 0.1538
      no_it_is_not_equipped_with_3-at-sony: 0.1538
      no_unfortunately_this_one_is_not_11-at-nikon: 0.1538
    source: compiled
    evidence:
      - camera-shop-0-000317#7
      - camera-shop-0-000350#4
      - camera-shop-0-000886#12
  - rule: IF customer does_that_one_have_artistic_modes THEN say yes_it_is_full_of_artistic_3-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000238#4
      - camera-shop-0-000514#9
      - camera-shop-0-000605#9
  - rule: IF customer does_it_have_artistic_modes THEN say no_unfortunately_this_one_is_not_5-at-nikon
    support: 3
    probability: 0.4286
    alternatives:
      no_it_is_not_full_of-at-nikon: 0.2857
      not_really_no-at-canon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000139#14
      - camera-shop-0-000208#12
      - camera-shop-0-000322#7
  - rule: IF customer does_it_have_artistic_modes, topic huh THEN say no_it_is_not_full_of-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000322#7
      - camera-shop-0-000799#6
      - camera-shop-0-000819#9
  - rule: IF customer and_are_there_scene_modes_on_3 THEN say it_is_full_of_preset_modes-at-nikon
    support: 2
    probability: 0.25
    alternatives:
      no_it_is_not_full_of_2-at-canon: 0.25
      not_really_no-at-canon: 0.25
      yeah_this_one_is_full_of-at-nikon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000113#14
      - camera-shop-0-000180#4
      - camera-shop-0-000528#4
  - rule: IF customer and_are_there_scene_modes_on_3, topic think THEN say no_it_is_not_full_of_2-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000180#4
      - camera-shop-0-001971#14
  - rule: IF customer um_is_this_full_frame THEN say it_is_a_full_frame_camera-at-canon
    support: 4
    probability: 0.6667
    alternatives:
      not_really_no-at-nikon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000008#10
      - camera-shop-0-000163#6
      - camera-shop-0-000298#8
  - rule: IF customer um_is_this_full_frame, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000008#10
      - camera-shop-0-000845#16
      - camera-shop-0-001699#4
  - rule: IF customer and_can_i_control_everything_manually_4 THEN say no_it_is_not_fully_manual-at-nikon
    support: 5
    probability: 0.625
    alternatives:
      not_really_no-at-nikon: 0.375
    source: compiled
    evidence:
      - camera-shop-0-000117#3
      - camera-shop-0-000394#18
      - camera-shop-0-000430#3
  - rule: IF customer and_can_i_control_everything_manually_4, topic huh THEN say not_really_no-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000117#3
      - camera-shop-0-001057#4
      - camera-shop-0-001483#7
  - rule: IF customer can_i_control_everything_manually_on_3 THEN say not_really_no-at-nikon
    support: 3
    probability: 0.6
    alternatives:
      it_is_fully_manual_if_you-at-sony: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000169#9
      - camera-shop-0-000308#3
      - camera-shop-0-000404#13
  - rule: IF customer i_ll_take_this_sony THEN say excellent_choice_let_s_go_to-at-sony
    support: 6
    probability: 0.5455
    alternatives:
      thank_you_i_ll_get_one-at-sony: 0.2727
      great_i_ll_ring_you_up-at-sony: 0.1818
    source: compiled
    evidence:
      - camera-shop-0-000290#7
      - camera-shop-0-000359#14
      - camera-shop-0-000458#6
  - rule: IF customer does_the_nikon_come_in_red THEN say it_is_available_in_pink-at-nikon
    support: 3
    probability: 0.2727
    alternatives:
      it_is_available_in_red-at-nikon: 0.2727
      yes_it_is_available_in_black-at-nikon: 0.2727
      yes_it_is_available_in_purple-at-nikon: 0.1818
    source: compiled
    evidence:
      - camera-shop-0-000200#2
      - camera-shop-0-000362#25
      - camera-shop-0-000693#8
  - rule: IF customer does_the_nikon_come_in_red, topic camera THEN say yes_it_is_available_in_black-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000200#2
      - camera-shop-0-001251#4
      - camera-shop-0-001392#2
  - rule: IF customer does_the_nikon_come_in_red, topic think THEN say yes_it_is_available_in_purple-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001288#11
      - camera-shop-0-001372#9
      - camera-shop-0-001800#3
  - rule: IF customer um_does_this_nikon_come_in THEN say it_is_available_in_red-at-nikon
    support: 2
    probability: 0.1667
    alternatives:
      it_is_available_in_silver-at-nikon: 0.1667
      not_really_no-at-nikon: 0.1667
      yeah_this_one_is_available_in-at-nikon: 0.1667
    source: compiled
    evidence:
      - camera-shop-0-000041#8
      - camera-shop-0-000259#3
      - camera-shop-0-000302#2
  - rule: IF customer um_does_this_nikon_come_in, topic camera THEN say yes_it_is_available_in_black-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000302#2
      - camera-shop-0-000497#12
      - camera-shop-0-001183#5
  - rule: IF customer um_does_this_nikon_come_in, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000041#8
      - camera-shop-0-001198#9
      - camera-shop-0-001524#10
  - rule: IF customer um_does_this_nikon_come_in, topic silver THEN say it_is_available_in_silver-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001745#6
      - camera-shop-0-001964#3
  - rule: IF customer um_does_this_nikon_come_in, topic pink THEN say yeah_this_one_is_available_in_5-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000259#3
      - camera-shop-0-001251#13
      - camera-shop-0-001621#3
  - rule: IF customer um_can_that_camera_do_long THEN say not_really_no-at-nikon
    support: 2
    probability: 0.3333
    alternatives:
      yes_it_is_able_to_do-at-canon: 0.3333
      yes_it_is_able_to_do-at-sony: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000008#11
      - camera-shop-0-000129#28
      - camera-shop-0-000133#10
  - rule: IF customer um_can_that_camera_do_long, topic camera THEN say yes_it_is_able_to_do-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000129#28
      - camera-shop-0-000133#10
      - camera-shop-0-000182#16
  - rule: IF customer um_can_that_camera_do_long, topic pink THEN say yes_it_is_able_to_do-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000725#6
      - camera-shop-0-001566#6
      - camera-shop-0-001816#3
  - rule: IF customer can_it_do_long_exposure THEN say no_it_is_not_able_to-at-nikon
    support: 3
    probability: 0.3333
    alternatives:
      no_unfortunately_this_one_is_not_19-at-nikon: 0.2222
      not_really_no-at-nikon: 0.2222
      yes_it_is_able_to_do-at-canon: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000673#4
      - camera-shop-0-000818#5
      - camera-shop-0-000845#12
  - rule: IF customer can_it_do_long_exposure, topic pink THEN say yes_it_is_able_to_do-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000845#12
      - camera-shop-0-000863#3
      - camera-shop-0-001068#9
  - rule: IF customer tell_me_about_this_canon THEN say let_me_introduce_the_canon-at-canon
    support: 6
    probability: 0.4286
    alternatives:
      the_canon_is_one_of_our-at-canon: 0.4286
      this_is_the_canon_it_is-at-canon: 0.1429
    source: compiled
    evidence:
      - camera-shop-0-000127#5
      - camera-shop-0-000190#4
      - camera-shop-0-000330#2
  - rule: IF customer i_want_to_buy_this_nikon THEN say excellent_choice_let_s_go_to-at-nikon
    support: 6
    probability: 0.5455
    alternatives:
      great_i_ll_ring_you_up-at-nikon: 0.2727
      thank_you_i_ll_get_one-at-nikon: 0.1818
    source: compiled
    evidence:
      - camera-shop-0-000124#9
      - camera-shop-0-000125#9
      - camera-shop-0-000278#24
  - rule: IF customer okay_i_think_i_ll_buy_7 THEN say thank_you_i_ll_get_one-at-sony
    support: 6
    probability: 0.5
    alternatives:
      excellent_choice_let_s_go_to-at-sony: 0.25
      great_i_ll_ring_you_up-at-sony: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000033#9
      - camera-shop-0-000495#9
      - camera-shop-0-000663#9
  - rule: IF customer than_bye THEN say thank_you_for_coming-at-canon
    support: 3
    probability: 0.375
    alternatives:
      thank_you_for_coming-at-sony: 0.375
      great_thanks_for_your_time_have-at-sony: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000024#18
      - camera-shop-0-000027#5
      - camera-shop-0-000218#8
  - rule: IF customer on_hiking THEN say let_me_introduce_the_nikon-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      thanks_for_stopping_by-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000117#7
      - camera-shop-0-000586#1
      - camera-shop-0-000604#15
  - rule: IF customer on_hiking, topic camera THEN say thanks_for_stopping_by-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000117#7
      - camera-shop-0-000586#1
      - camera-shop-0-000604#15
  - rule: IF customer um_is_that_camera_heavy THEN say it_is_quite_heavy-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000011#13
      - camera-shop-0-000243#8
      - camera-shop-0-000748#5
  - rule: IF customer and_does_that_camera_have_a THEN say no_it_is_not_a_full-at-nikon
    support: 3
    probability: 0.4286
    alternatives:
      no_it_is_not_a_full-at-sony: 0.2857
      no_unfortunately_this_one_is_not_2-at-nikon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000108#8
      - camera-shop-0-000160#7
      - camera-shop-0-000208#4
  - rule: IF customer is_there_something_dslr_instead_of THEN say then_you_want_the_canon_it-at-canon
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000113#13
      - camera-shop-0-000452#12
      - camera-shop-0-000527#3
  - rule: IF customer um_is_this_camera_heavy THEN say it_is_quite_heavy-at-canon
    support: 3
    probability: 0.375
    alternatives:
      yeah_this_one_is_quite_heavy-at-canon: 0.375
      not_really_no-at-nikon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000014#7
      - camera-shop-0-000406#13
      - camera-shop-0-001154#8
  - rule: IF customer um_is_this_camera_heavy, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000406#13
      - camera-shop-0-001376#7
  - rule: IF customer um_is_this_camera_heavy, topic pink THEN say yeah_this_one_is_quite_heavy-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000014#7
      - camera-shop-0-001712#8
      - camera-shop-0-001735#6
  - rule: IF customer is_that_one_a_point_and THEN say not_really_no-at-canon
    support: 3
    probability: 0.4286
    alternatives:
      no_it_is_not_a_point-at-sony: 0.2857
      yes_it_is_a_point_and-at-nikon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000452#5
      - camera-shop-0-000531#3
      - camera-shop-0-000581#13
  - rule: IF customer um_is_this_one_a_point THEN say not_really_no-at-sony
    support: 3
    probability: 0.4286
    alternatives:
      no_it_is_not_a_point-at-canon: 0.2857
      yes_it_is_a_point_and-at-nikon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000110#6
      - camera-shop-0-000322#14
      - camera-shop-0-000398#4
  - rule: IF customer and_this_one_do_easy_nothing THEN say welcome_how_can_i_help-at-middle
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000093#3
      - camera-shop-0-000129#32
      - camera-shop-0-000420#1
  - rule: IF customer and_is_it_one_of_those THEN say not_really_no-at-nikon
    support: 4
    probability: 0.5
    alternatives:
      no_unfortunately_this_one_is_not_17-at-nikon: 0.25
      not_really_no-at-canon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000362#12
      - camera-shop-0-000805#6
      - camera-shop-0-001036#23
  - rule: IF customer and_is_it_one_of_those, topic camera THEN say not_really_no-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000362#12
      - camera-shop-0-000805#6
      - camera-shop-0-001036#23
  - rule: IF customer um_is_this_camera_light THEN say it_is_very_light-at-sony
    support: 4
    probability: 0.3636
    alternatives:
      it_is_very_light-at-nikon: 0.2727
      yeah_this_one_is_very_light-at-nikon: 0.1818
      yes_it_is_very_light_which-at-sony: 0.1818
    source: compiled
    evidence:
      - camera-shop-0-000005#10
      - camera-shop-0-000360#19
      - camera-shop-0-000433#7
  - rule: IF customer um_is_this_camera_light, topic think THEN say yes_it_is_very_light_which-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000481#9
      - camera-shop-0-001371#6
  - rule: IF customer is_it_light THEN say it_is_very_light-at-nikon
    support: 2
    probability: 0.3333
    alternatives:
      it_is_very_light-at-sony: 0.3333
      yes_it_is_very_light_which-at-nikon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000548#5
      - camera-shop-0-000595#20
      - camera-shop-0-000746#6
  - rule: IF customer is_it_light, topic camera THEN say yes_it_is_very_light_which-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000595#20
      - camera-shop-0-000814#3
      - camera-shop-0-000919#8
  - rule: IF customer are_there_scene_modes_on_the THEN say it_is_full_of_preset_modes-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000261#6
      - camera-shop-0-000508#5
      - camera-shop-0-000599#5
  - rule: IF customer are_there_scene_modes_on_the_2 THEN say yes_it_is_full_of_preset_3-at-sony
    support: 3
    probability: 0.2727
    alternatives:
      it_is_full_of_preset_modes-at-nikon: 0.1818
      it_is_full_of_preset_modes-at-sony: 0.1818
      yeah_this_one_is_full_of-at-sony: 0.1818
    source: compiled
    evidence:
      - camera-shop-0-000086#3
      - camera-shop-0-000480#2
      - camera-shop-0-000496#7
  - rule: IF customer are_there_scene_modes_on_the_2, topic huh THEN say it_is_full_of_preset_modes-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000531#7
      - camera-shop-0-000918#10
      - camera-shop-0-001275#8
  - rule: IF customer are_there_scene_modes_on_the_2, topic popular THEN say it_is_full_of_preset_modes-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000480#2
      - camera-shop-0-000733#4
  - rule: IF customer are_there_scene_modes_on_the_3 THEN say no_it_is_not_full_of_2-at-canon
    support: 3
    probability: 0.6
    alternatives:
      no_unfortunately_this_one_is_not_7-at-canon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000079#3
      - camera-shop-0-000165#7
      - camera-shop-0-000268#15
  - rule: IF customer um_is_this_one_full_frame THEN say no_unfortunately_this_one_is_not_2-at-nikon
    support: 3
    probability: 0.4286
    alternatives:
      it_is_a_full_frame_camera-at-canon: 0.2857
      yeah_this_one_is_a_full_4-at-canon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000023#10
      - camera-shop-0-000113#4
      - camera-shop-0-000243#18
  - rule: IF customer um_is_this_one_full_frame, topic think THEN say yeah_this_one_is_a_full_4-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000482#9
      - camera-shop-0-000920#7
      - camera-shop-0-001136#7
  - rule: IF customer um_is_it_full_frame THEN say not_really_no-at-sony
    support: 3
    probability: 0.6
    alternatives:
      no_unfortunately_this_one_is_not_2-at-nikon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000073#4
      - camera-shop-0-000141#16
      - camera-shop-0-000158#9
  - rule: IF customer and_can_i_control_everything_manually_5 THEN say it_is_fully_manual_if_you-at-sony
    support: 4
    probability: 0.3333
    alternatives:
      yeah_this_one_is_fully_manual-at-sony: 0.25
      yes_it_is_fully_manual_if-at-sony: 0.25
      yes_it_is_fully_manual_if_2-at-sony: 0.1667
    source: compiled
    evidence:
      - camera-shop-0-000024#7
      - camera-shop-0-000113#6
      - camera-shop-0-000201#3
  - rule: IF customer and_can_i_control_everything_manually_5, topic huh THEN say yeah_this_one_is_fully_manual-at-sony
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000024#7
      - camera-shop-0-001852#3
      - camera-shop-0-001876#2
  - rule: IF customer does_that_one_come_in_red THEN say it_is_available_in-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      not_really_no-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000546#4
      - camera-shop-0-000605#7
      - camera-shop-0-000680#2
  - rule: IF customer does_that_one_come_in_red, topic camera THEN say not_really_no-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000546#4
      - camera-shop-0-000605#7
      - camera-shop-0-000680#2
  - rule: IF customer um_does_that_one_come_in THEN say yeah_this_one_is_available_in-at-nikon
    support: 3
    probability: 0.6
    alternatives:
      yeah_this_one_is_available_in-at-sony: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000081#5
      - camera-shop-0-000122#14
      - camera-shop-0-000172#4
  - rule: IF customer um_does_that_one_come_in, topic huh THEN say yeah_this_one_is_available_in-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000081#5
      - camera-shop-0-000122#14
      - camera-shop-0-001635#13
  - rule: IF customer does_it_come_in_red THEN say not_really_no-at-canon
    support: 2
    probability: 0.5
    alternatives:
      not_really_no-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000096#5
      - camera-shop-0-000241#10
      - camera-shop-0-000542#12
  - rule: IF customer does_the_canon_lots_come_i THEN say no_it_is_not_available_in_3-at-canon
    support: 3
    probability: 0.6
    alternatives:
      not_really_no-at-canon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000109#10
      - camera-shop-0-000146#10
      - camera-shop-0-000184#5
  - rule: IF customer can_i_get_that_one_in THEN say yes_it_is_available_in_purple-at-nikon
    support: 5
    probability: 0.625
    alternatives:
      not_really_no-at-sony: 0.375
    source: compiled
    evidence:
      - camera-shop-0-000060#20
      - camera-shop-0-000112#17
      - camera-shop-0-000297#8
  - rule: IF customer can_i_get_this_camera_in THEN say no_unfortunately_this_one_is_not_14-at-sony
    support: 3
    probability: 0.4286
    alternatives:
      yeah_this_one_is_available_in-at-nikon: 0.2857
      yes_it_is_available_in_black-at-canon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000193#16
      - camera-shop-0-000394#3
      - camera-shop-0-000496#15
  - rule: IF customer okay_i_think_i_ll_buy_8 THEN say great_i_ll_ring_you_up-at-canon
    support: 5
    probability: 0.4167
    alternatives:
      excellent_choice_let_s_go_to-at-canon: 0.3333
      thank_you_i_ll_get_one-at-canon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000035#11
      - camera-shop-0-000408#7
      - camera-shop-0-000479#7
  - rule: IF customer well THEN say good_afternoon_how_can_i_help-at-middle
    support: 3
    probability: 0.375
    alternatives:
      welcome_how_can_i_help-at-middle: 0.375
      hi_are_you_looking_for_anything-at-middle: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000353#1
      - camera-shop-0-000477#8
      - camera-shop-0-000532#1
  - rule: IF customer can_i_get_this_one_in THEN say yes_it_is_available_in_black-at-sony
    support: 4
    probability: 0.6667
    alternatives:
      yeah_this_one_is_available_in-at-nikon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000035#9
      - camera-shop-0-000277#13
      - camera-shop-0-000520#12
  - rule: IF customer can_i_get_this_one_in, topic camera THEN say yeah_this_one_is_available_in-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000035#9
      - camera-shop-0-001526#6
      - camera-shop-0-001820#15
  - rule: IF customer of_up_us_sports_excellent THEN say this_is_the_canon_it_is-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000078#8
      - camera-shop-0-000151#4
      - camera-shop-0-000233#3
  - rule: IF customer having_everyday THEN say thank_you_for_coming-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      thanks_for_stopping_by-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000142#7
      - camera-shop-0-000345#6
      - camera-shop-0-000660#11
  - rule: IF customer having_everyday, topic camera THEN say thanks_for_stopping_by-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000345#6
      - camera-shop-0-000660#11
      - camera-shop-0-000724#4
  - rule: IF customer how_heavy_is_it THEN say no_unfortunately_this_one_is_not_20-at-canon
    support: 4
    probability: 0.6667
    alternatives:
      it_is_very_light-at-nikon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000266#4
      - camera-shop-0-000499#8
      - camera-shop-0-000581#22
  - rule: IF customer how_many_autofocus_points_does_that THEN say yes_it_is_equipped_with_many-at-sony
    support: 4
    probability: 0.5714
    alternatives:
      yes_it_is_equipped_with_many-at-nikon: 0.4286
    source: compiled
    evidence:
      - camera-shop-0-000335#5
      - camera-shop-0-000335#8
      - camera-shop-0-000546#6
  - rule: IF customer how_many_autofocus_points_does_that, topic huh THEN say yes_it_is_equipped_with_many-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000708#4
      - camera-shop-0-001385#8
      - camera-shop-0-001387#6
  - rule: IF customer how_many_autofocus_points_does_this_2 THEN say yes_it_is_equipped_with_many-at-nikon
    support: 4
    probability: 0.5
    alternatives:
      yes_it_is_equipped_with_many-at-sony: 0.25
      yes_it_is_equipped_with_many_3-at-nikon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000140#4
      - camera-shop-0-000174#8
      - camera-shop-0-000271#5
  - rule: IF customer how_many_autofocus_points_does_this_2, topic camera THEN say yes_it_is_equipped_with_many_3-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000140#4
      - camera-shop-0-000331#10
      - camera-shop-0-000705#8
  - rule: IF customer how_many_autofocus_points_does_this_2, topic pink THEN say yes_it_is_equipped_with_many-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000271#5
      - camera-shop-0-001803#6
  - rule: IF customer is_that_camera_pricey THEN say no_it_is_not_on_the-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000137#6
      - camera-shop-0-000278#8
      - camera-shop-0-000405#12
  - rule: IF customer is_the_sony_easy_to_just THEN say no_it_is_not_a_point-at-sony
    support: 4
    probability: 0.4444
    alternatives:
      not_really_no-at-sony: 0.3333
      no_unfortunately_this_one_is_not-at-sony: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000346#2
      - camera-shop-0-000399#4
      - camera-shop-0-000483#2
  - rule: IF customer is_the_sony_easy_to_just, topic camera THEN say no_unfortunately_this_one_is_not-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000346#2
      - camera-shop-0-000399#4
      - camera-shop-0-000483#2
  - rule: IF customer and_is_this_canon_easy_to THEN say no_unfortunately_this_one_is_not-at-canon
    support: 5
    probability: 0.4545
    alternatives:
      no_it_is_not_a_point-at-canon: 0.2727
      not_really_no-at-canon: 0.2727
    source: compiled
    evidence:
      - camera-shop-0-000625#7
      - camera-shop-0-000658#12
      - camera-shop-0-000740#4
  - rule: IF customer and_is_this_canon_easy_to, topic camera THEN say not_really_no-at-canon
    support: 3
    probability: 0.4286
    alternatives:
      no_it_is_not_a_point-at-canon: 0.2857
      no_unfortunately_this_one_is_not-at-canon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000625#7
      - camera-shop-0-000740#4
      - camera-shop-0-000953#12
  - rule: IF customer um_is_that_camera_mirrorless THEN say no_it_is_not_a_mirrorless-at-canon
    support: 4
    probability: 0.4444
    alternatives:
      yes_it_is_a_mirrorless_camera-at-sony: 0.3333
      no_it_is_not_a_mirrorless-at-nikon: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000313#4
      - camera-shop-0-000372#5
      - camera-shop-0-000482#22
  - rule: IF customer um_is_that_camera_mirrorless, topic camera THEN say yes_it_is_a_mirrorless_camera-at-sony
    support: 3
    probability: 0.6
    alternatives:
      no_it_is_not_a_mirrorless-at-nikon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000313#4
      - camera-shop-0-000689#5
      - camera-shop-0-000986#5
  - rule: IF customer is_the_canon_light THEN say not_really_no-at-canon
    support: 6
    probability: 0.6667
    alternatives:
      no_it_is_not_very_light-at-canon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000002#7
      - camera-shop-0-000144#5
      - camera-shop-0-000404#16
  - rule: IF customer does_that_camera_have_artistic_modes THEN say no_it_is_not_full_of-at-canon
    support: 3
    probability: 0.4286
    alternatives:
      it_is_full_of_artistic_modes-at-sony: 0.2857
      no_unfortunately_this_one_is_not_5-at-nikon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000060#9
      - camera-shop-0-000122#3
      - camera-shop-0-000420#8
  - rule: IF customer does_that_camera_have_artistic_modes, topic camera THEN say it_is_full_of_artistic_modes-at-sony
    support: 2
    probability: 0.5
    alternatives:
      no_unfortunately_this_one_is_not_5-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000060#9
      - camera-shop-0-000420#8
      - camera-shop-0-000613#7
  - rule: IF customer does_the_nikon_coolpix_have_preset THEN say it_is_full_of_preset_modes-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      yes_it_is_full_of_preset_2-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000069#12
      - camera-shop-0-000207#3
      - camera-shop-0-000211#4
  - rule: IF customer does_the_nikon_coolpix_have_preset, topic camera THEN say yes_it_is_full_of_preset_2-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000207#3
      - camera-shop-0-000393#4
      - camera-shop-0-001497#4
  - rule: IF customer um_does_the_eos_have_preset THEN say not_really_no-at-canon
    support: 6
    probability: 0.5
    alternatives:
      no_it_is_not_full_of_2-at-canon: 0.3333
      no_unfortunately_this_one_is_not_7-at-canon: 0.1667
    source: compiled
    evidence:
      - camera-shop-0-000253#6
      - camera-shop-0-000559#2
      - camera-shop-0-000738#2
  - rule: IF customer um_does_the_eos_have_preset, topic think THEN say no_it_is_not_full_of_2-at-canon
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000559#2
      - camera-shop-0-001226#7
      - camera-shop-0-001691#7
  - rule: IF customer are_there_art_filters_on_that_2 THEN say it_is_full_of_artistic_modes-at-sony
    support: 3
    probability: 0.4286
    alternatives:
      no_unfortunately_this_one_is_not_5-at-canon: 0.2857
      not_really_no-at-nikon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000047#4
      - camera-shop-0-000188#13
      - camera-shop-0-000195#3
  - rule: IF customer are_there_art_filters_on_that_2, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000195#3
      - camera-shop-0-000248#8
  - rule: IF customer is_this_canon_full_frame THEN say it_is_a_full_frame_camera-at-canon
    support: 3
    probability: 0.5
    alternatives:
      yeah_this_one_is_a_full-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000048#3
      - camera-shop-0-000196#4
      - camera-shop-0-000220#4
  - rule: IF customer does_this_one_have_a_full THEN say no_unfortunately_this_one_is_not_2-at-nikon
    support: 2
    probability: 0.3333
    alternatives:
      not_really_no-at-nikon: 0.3333
      not_really_no-at-sony: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000114#7
      - camera-shop-0-000173#8
      - camera-shop-0-000464#5
  - rule: IF customer does_this_one_have_a_full, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000464#5
      - camera-shop-0-000935#9
      - camera-shop-0-001440#10
  - rule: IF customer does_the_sony_alpha_have_a THEN say no_unfortunately_this_one_is_not_2-at-sony
    support: 5
    probability: 0.4545
    alternatives:
      no_it_is_not_a_full-at-sony: 0.2727
      not_really_no-at-sony: 0.2727
    source: compiled
    evidence:
      - camera-shop-0-000380#3
      - camera-shop-0-000413#3
      - camera-shop-0-000725#5
  - rule: IF customer and_does_the_coolpix_have_a THEN say no_it_is_not_a_full-at-nikon
    support: 7
    probability: 0.5833
    alternatives:
      not_really_no-at-nikon: 0.4167
    source: compiled
    evidence:
      - camera-shop-0-000336#11
      - camera-shop-0-000495#3
      - camera-shop-0-000571#4
  - rule: IF customer i_ll_take_this_canon THEN say excellent_choice_let_s_go_to-at-canon
    support: 4
    probability: 0.5
    alternatives:
      great_i_ll_ring_you_up-at-canon: 0.25
      thank_you_i_ll_get_one-at-canon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000065#8
      - camera-shop-0-000737#9
      - camera-shop-0-000786#12
  - rule: IF customer and_what_colors_does_that_one THEN say yeah_this_one_is_available_in_4-at-nikon
    support: 3
    probability: 0.3333
    alternatives:
      it_is_available_in_lots_of-at-nikon: 0.2222
      no_it_is_not_available_in_5-at-canon: 0.2222
      not_really_no-at-canon: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000236#9
      - camera-shop-0-000322#17
      - camera-shop-0-000882#14
  - rule: IF customer and_what_colors_does_that_one, topic think THEN say no_it_is_not_available_in_5-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000322#17
      - camera-shop-0-001923#10
  - rule: IF customer um_does_the_coolpix_come_in THEN say it_is_available_in_pink-at-nikon
    support: 2
    probability: 0.3333
    alternatives:
      it_is_available_in_red-at-nikon: 0.3333
      no_it_is_not_available_in_3-at-nikon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000089#3
      - camera-shop-0-000160#2
      - camera-shop-0-000173#19
  - rule: IF customer um_does_that_camera_come_in THEN say it_is_available_in_red-at-nikon
    support: 3
    probability: 0.5
    alternatives:
      no_it_is_not_available_in_4-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000014#8
      - camera-shop-0-000063#25
      - camera-shop-0-000282#2
  - rule: IF customer um_does_this_camera_come_in THEN say no_it_is_not_available_in-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000032#7
      - camera-shop-0-000083#13
      - camera-shop-0-000348#9
  - rule: IF customer are_the_colors THEN say the_nikon_is_one_of_our-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000043#6
      - camera-shop-0-000436#6
      - camera-shop-0-000466#12
  - rule: IF customer and_can_i_get_the_canon THEN say yeah_this_one_is_available_in-at-canon
    support: 4
    probability: 0.6667
    alternatives:
      not_really_no-at-canon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000167#5
      - camera-shop-0-000208#15
      - camera-shop-0-000212#3
  - rule: IF customer can_i_take_long_exposure_shots_2 THEN say no_it_is_not_able_to-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000132#4
      - camera-shop-0-000379#6
      - camera-shop-0-001191#11
  - rule: IF customer um_can_this_do_long_exposure THEN say yes_it_is_able_to_do-at-canon
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000190#8
      - camera-shop-0-000512#9
      - camera-shop-0-000719#7
  - rule: IF customer what_about_the THEN say this_is_the_nikon_it_is-at-nikon
    support: 3
    probability: 0.4286
    alternatives:
      good_afternoon_how_can_i_help-at-middle: 0.2857
      the_canon_is_one_of_our-at-canon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000071#6
      - camera-shop-0-000188#2
      - camera-shop-0-000599#3
  - rule: IF customer what_about_the, topic camera THEN say good_afternoon_how_can_i_help-at-middle
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001484#1
      - camera-shop-0-001648#1
  - rule: IF customer what_about_the, topic popular THEN say the_canon_is_one_of_our-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000188#2
      - camera-shop-0-000703#5
      - camera-shop-0-000877#4
  - rule: IF customer tell_me_about_this_sony THEN say this_is_the_sony_it_is-at-sony
    support: 6
    probability: 0.5455
    alternatives:
      the_sony_is_one_of_our-at-sony: 0.4545
    source: compiled
    evidence:
      - camera-shop-0-000165#14
      - camera-shop-0-000395#3
      - camera-shop-0-000464#13
  - rule: IF customer me_think_about_it THEN say no_problem_come_back_any_time-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      sure_take_your_time-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000239#8
      - camera-shop-0-000245#9
      - camera-shop-0-000250#10
  - rule: IF customer and_does_the_coolpix_have_high THEN say no_it_is_not_great_at-at-nikon
    support: 6
    probability: 0.6667
    alternatives:
      no_unfortunately_this_one_is_not_3-at-nikon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000012#14
      - camera-shop-0-000307#3
      - camera-shop-0-000697#6
  - rule: IF customer and_does_that_camera_have_high THEN say yes_it_is_great_at_high_2-at-canon
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000032#9
      - camera-shop-0-000248#10
      - camera-shop-0-000279#16
  - rule: IF customer does_the_eos_come_in_red THEN say no_it_is_not_available_in-at-canon
    support: 2
    probability: 0.5
    alternatives:
      not_really_no-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000072#2
      - camera-shop-0-000176#17
      - camera-shop-0-000492#2
  - rule: IF customer do_you_have_one_that_is_4 THEN say then_you_want_the_canon_it_2-at-canon
    support: 5
    probability: 0.4167
    alternatives:
      the_canon_is_the_one_that_2-at-canon: 0.25
      then_you_want_the_nikon_it-at-nikon: 0.1667
      they_you_want_then_canon_it-at-canon: 0.1667
    source: compiled
    evidence:
      - camera-shop-0-000024#8
      - camera-shop-0-000033#7
      - camera-shop-0-000119#17
  - rule: IF customer do_you_have_one_that_is_4, topic camera THEN say the_canon_is_the_one_that_2-at-canon
    support: 3
    probability: 0.6
    alternatives:
      then_you_want_the_nikon_it-at-nikon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000119#17
      - camera-shop-0-000219#4
      - camera-shop-0-000273#15
  - rule: IF customer can_you_tell_me_about_the_6 THEN say let_me_introduce_the_sony-at-sony
    support: 6
    probability: 0.5
    alternatives:
      this_is_the_sony_it_is-at-sony: 0.3333
      the_sony_is_one_of_our-at-sony: 0.1667
    source: compiled
    evidence:
      - camera-shop-0-000024#16
      - camera-shop-0-000130#2
      - camera-shop-0-000578#9
  - rule: IF customer on_photography_having THEN say thanks_for_stopping_by-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000354#9
      - camera-shop-0-000468#3
      - camera-shop-0-000487#15
  - rule: IF customer um_is_the_nikon_heavy THEN say no_it_is_not_quite_heavy-at-nikon
    support: 4
    probability: 0.4444
    alternatives:
      not_really_no-at-nikon: 0.3333
      no_unfortunately_this_one_is_not_8-at-nikon: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000134#3
      - camera-shop-0-000142#3
      - camera-shop-0-000393#3
  - rule: IF customer um_is_the_nikon_heavy, topic huh THEN say not_really_no-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000134#3
      - camera-shop-0-000475#3
      - camera-shop-0-001200#8
  - rule: IF customer and_how_heavy_is_that_one THEN say it_is_very_light-at-nikon
    support: 2
    probability: 0.3333
    alternatives:
      no_it_is_not_very_light-at-canon: 0.3333
      not_really_no-at-canon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000187#5
      - camera-shop-0-000761#6
      - camera-shop-0-000863#6
  - rule: IF customer and_how_heavy_is_that_one, topic camera THEN say not_really_no-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000863#6
      - camera-shop-0-000992#6
      - camera-shop-0-001087#19
  - rule: IF customer how_many_autofocus_points_does_the THEN say yes_it_is_equipped_with_many_2-at-sony
    support: 4
    probability: 0.5714
    alternatives:
      yeah_this_one_is_equipped_with-at-sony: 0.4286
    source: compiled
    evidence:
      - camera-shop-0-000069#9
      - camera-shop-0-000401#4
      - camera-shop-0-000458#4
  - rule: IF customer how_many_autofocus_points_does_the_2 THEN say no_it_is_not_equipped_with_2-at-canon
    support: 4
    probability: 0.4444
    alternatives:
      no_unfortunately_this_one_is_not_15-at-canon: 0.3333
      not_really_no-at-canon: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000002#9
      - camera-shop-0-000012#20
      - camera-shop-0-000129#10
  - rule: IF customer how_many_autofocus_points_does_the_2, topic camera THEN say no_unfortunately_this_one_is_not_15-at-canon
    support: 2
    probability: 0.5
    alternatives:
      not_really_no-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000002#9
      - camera-shop-0-000129#10
      - camera-shop-0-000662#2
  - rule: IF customer um_how_is_the_iso_on_2 THEN say no_unfortunately_this_one_is_not_3-at-nikon
    support: 4
    probability: 0.4444
    alternatives:
      no_it_is_not_great_at-at-sony: 0.3333
      no_it_is_not_great_at-at-nikon: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000178#2
      - camera-shop-0-000406#7
      - camera-shop-0-000497#13
  - rule: IF customer um_how_is_the_iso_on_2, topic camera THEN say no_it_is_not_great_at-at-sony
    support: 3
    probability: 0.6
    alternatives:
      no_it_is_not_great_at-at-nikon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000178#2
      - camera-shop-0-000406#7
      - camera-shop-0-000497#13
  - rule: IF customer is_the_sony_alpha_easy_to THEN say no_unfortunately_this_one_is_not-at-sony
    support: 4
    probability: 0.3636
    alternatives:
      not_really_no-at-sony: 0.3636
      no_it_is_not_a_point-at-sony: 0.2727
    source: compiled
    evidence:
      - camera-shop-0-000109#3
      - camera-shop-0-000120#15
      - camera-shop-0-000273#5
  - rule: IF customer is_the_sony_alpha_easy_to, topic camera THEN say no_it_is_not_a_point-at-sony
    support: 2
    probability: 0.3333
    alternatives:
      no_unfortunately_this_one_is_not-at-sony: 0.3333
      not_really_no-at-sony: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000109#3
      - camera-shop-0-000505#7
      - camera-shop-0-000518#2
  - rule: IF customer um_is_this_nikon_a_point THEN say yes_it_is_a_point_and-at-nikon
    support: 3
    probability: 0.6
    alternatives:
      yeah_this_one_is_a_point-at-nikon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000248#6
      - camera-shop-0-000759#6
      - camera-shop-0-000797#19
  - rule: IF customer um_is_this_nikon_a_point, topic camera THEN say yeah_this_one_is_a_point-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      yes_it_is_a_point_and-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-001112#3
      - camera-shop-0-001351#2
      - camera-shop-0-001468#6
  - rule: IF customer is_this_expensive THEN say yeah_this_one_is_on_the-at-canon
    support: 5
    probability: 0.625
    alternatives:
      it_is_on_the_expensive_side-at-canon: 0.375
    source: compiled
    evidence:
      - camera-shop-0-000059#7
      - camera-shop-0-000062#14
      - camera-shop-0-000079#6
  - rule: IF customer is_this_expensive, topic camera THEN say it_is_on_the_expensive_side-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000622#5
      - camera-shop-0-001420#5
      - camera-shop-0-001578#3
  - rule: IF customer um_is_the_nikon_coolpix_mirrorless THEN say no_it_is_not_a_mirrorless-at-nikon
    support: 4
    probability: 0.5
    alternatives:
      not_really_no-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000337#5
      - camera-shop-0-000360#8
      - camera-shop-0-000443#3
  - rule: IF customer um_is_the_nikon_coolpix_mirrorless, topic huh THEN say not_really_no-at-nikon
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000337#5
      - camera-shop-0-000526#4
      - camera-shop-0-000823#3
  - rule: IF customer is_this_camera_cheap THEN say it_is_quite_cheap-at-nikon
    support: 4
    probability: 0.4444
    alternatives:
      it_is_quite_cheap-at-sony: 0.3333
      not_really_no-at-canon: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000011#14
      - camera-shop-0-000075#6
      - camera-shop-0-000212#4
  - rule: IF customer is_that_camera_cheap THEN say it_is_quite_cheap-at-nikon
    support: 3
    probability: 0.5
    alternatives:
      no_unfortunately_this_one_is_not_21-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000714#8
      - camera-shop-0-000738#3
      - camera-shop-0-000800#6
  - rule: IF customer um_is_the_coolpix_cheap THEN say it_is_quite_cheap-at-nikon
    support: 4
    probability: 0.5
    alternatives:
      it_is_quite_cheap_which_is-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000049#10
      - camera-shop-0-000120#11
      - camera-shop-0-000325#5
  - rule: IF customer um_is_the_coolpix_cheap, topic huh THEN say it_is_quite_cheap_which_is-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001188#21
      - camera-shop-0-001257#14
  - rule: IF customer um_is_this_one_light THEN say it_is_very_light-at-sony
    support: 3
    probability: 0.6
    alternatives:
      no_unfortunately_this_one_is_not_20-at-canon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000113#11
      - camera-shop-0-000208#18
      - camera-shop-0-000587#3
  - rule: IF customer does_this_one_have_bulb_mode THEN say it_is_equipped_with_a_bulb-at-canon
    support: 4
    probability: 0.4444
    alternatives:
      no_it_is_not_equipped_with_3-at-nikon: 0.3333
      no_it_is_not_equipped_with_3-at-sony: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000032#10
      - camera-shop-0-000279#4
      - camera-shop-0-000620#14
  - rule: IF customer um_does_the_sony_have_artistic THEN say yes_it_is_full_of_artistic_2-at-sony
    support: 3
    probability: 0.4286
    alternatives:
      it_is_full_of_artistic_modes-at-sony: 0.2857
      yeah_this_one_is_full_of_3-at-sony: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000214#3
      - camera-shop-0-000739#2
      - camera-shop-0-001177#6
  - rule: IF customer does_this_one_have_artistic_modes THEN say no_it_is_not_full_of-at-canon
    support: 2
    probability: 0.3333
    alternatives:
      no_unfortunately_this_one_is_not_5-at-canon: 0.3333
      not_really_no-at-nikon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000022#7
      - camera-shop-0-000024#11
      - camera-shop-0-000036#11
  - rule: IF customer does_this_one_have_artistic_modes, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000022#7
      - camera-shop-0-000024#11
      - camera-shop-0-000160#4
  - rule: IF customer um_does_the_sony_alpha_have THEN say it_is_full_of_preset_modes_2-at-sony
    support: 2
    probability: 0.5
    alternatives:
      yes_it_is_full_of_preset_2-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000277#11
      - camera-shop-0-000404#5
      - camera-shop-0-000427#2
  - rule: IF customer um_does_the_sony_alpha_have, topic camera THEN say yes_it_is_full_of_preset_2-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000404#5
      - camera-shop-0-000427#2
      - camera-shop-0-000509#5
  - rule: IF customer are_there_art_filters_on_the THEN say no_unfortunately_this_one_is_not_5-at-nikon
    support: 4
    probability: 0.5714
    alternatives:
      no_it_is_not_full_of-at-nikon: 0.4286
    source: compiled
    evidence:
      - camera-shop-0-000017#7
      - camera-shop-0-000304#23
      - camera-shop-0-000395#7
  - rule: IF customer and_are_there_art_filters_on_3 THEN say no_unfortunately_this_one_is_not_5-at-canon
    support: 2
    probability: 0.5
    alternatives:
      not_really_no-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000362#15
      - camera-shop-0-000404#17
      - camera-shop-0-000842#6
  - rule: IF customer and_are_there_art_filters_on_3, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000362#15
      - camera-shop-0-000842#6
  - rule: IF customer um_is_the_sony_alpha_full THEN say no_it_is_not_a_full-at-sony
    support: 4
    probability: 0.5
    alternatives:
      no_unfortunately_this_one_is_not_2-at-sony: 0.25
      not_really_no-at-sony: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000088#7
      - camera-shop-0-000443#4
      - camera-shop-0-001104#6
  - rule: IF customer does_that_one_have_full_manual THEN say it_is_fully_manual_if_you-at-canon
    support: 2
    probability: 0.25
    alternatives:
      it_is_fully_manual_if_you-at-sony: 0.25
      no_unfortunately_this_one_is_not_10-at-nikon: 0.25
      yeah_this_one_is_fully_manual-at-canon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000060#21
      - camera-shop-0-000298#7
      - camera-shop-0-000403#3
  - rule: IF customer does_that_one_have_full_manual, topic camera THEN say it_is_fully_manual_if_you-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000298#7
      - camera-shop-0-000726#4
      - camera-shop-0-000822#20
  - rule: IF customer does_the_canon_eos_have_full THEN say it_is_fully_manual_if_you-at-canon
    support: 5
    probability: 0.5556
    alternatives:
      yeah_this_one_is_fully_manual-at-canon: 0.2222
      yes_it_is_fully_manual_if-at-canon: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000037#7
      - camera-shop-0-000117#5
      - camera-shop-0-000171#10
  - rule: IF customer does_the_canon_eos_have_full, topic think THEN say yes_it_is_fully_manual_if-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000845#4
      - camera-shop-0-001210#17
  - rule: IF customer i_ll_take_the_alpha THEN say thank_you_i_ll_get_one-at-sony
    support: 4
    probability: 0.4444
    alternatives:
      excellent_choice_let_s_go_to-at-sony: 0.3333
      great_i_ll_ring_you_up-at-sony: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000319#8
      - camera-shop-0-000542#14
      - camera-shop-0-000545#3
  - rule: IF customer what_colors_does_that_camera_come THEN say it_is_available_in_lots_of-at-nikon
    support: 2
    probability: 0.25
    alternatives:
      no_it_is_not_available_in_5-at-canon: 0.25
      no_it_is_not_available_in_5-at-sony: 0.25
      no_unfortunately_this_one_is_not_9-at-canon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000013#15
      - camera-shop-0-000494#4
      - camera-shop-0-000999#7
  - rule: IF customer and_what_colors_does_it_come THEN say no_unfortunately_this_one_is_not_9-at-canon
    support: 4
    probability: 0.4
    alternatives:
      not_really_no-at-sony: 0.4
      not_really_no-at-canon: 0.2
    source: compiled
    evidence:
      - camera-shop-0-000271#11
      - camera-shop-0-000297#14
      - camera-shop-0-000362#6
  - rule: IF customer and_what_colors_does_it_come, topic huh THEN say not_really_no-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000271#11
      - camera-shop-0-000503#7
  - rule: IF customer and_what_colors_does_it_come, topic pink THEN say not_really_no-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000297#14
      - camera-shop-0-001468#2
      - camera-shop-0-001712#6
  - rule: IF customer um_does_this_come_in_purple THEN say no_it_is_not_available_in-at-canon
    support: 2
    probability: 0.5
    alternatives:
      not_really_no-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000145#8
      - camera-shop-0-000169#4
      - camera-shop-0-000411#13
  - rule: IF customer coming THEN say hello_can_i_help_you-at-middle
    support: 2
    probability: 0.3333
    alternatives:
      hi_are_you_looking_for_anything-at-middle: 0.3333
      yeah_this_one_is_available_in_2-at-sony: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000202#3
      - camera-shop-0-000320#1
      - camera-shop-0-000399#1
  - rule: IF customer can_the_canon_eos_do_beauty THEN say no_it_is_not_equipped_with-at-canon
    support: 8
    probability: 0.6667
    alternatives:
      no_unfortunately_this_one_is_not_4-at-canon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000129#12
      - camera-shop-0-000146#21
      - camera-shop-0-000511#6
  - rule: IF customer can_the_canon_eos_do_beauty, topic huh THEN say no_unfortunately_this_one_is_not_4-at-canon
    support: 3
    probability: 0.6
    alternatives:
      no_it_is_not_equipped_with-at-canon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000146#21
      - camera-shop-0-000511#6
      - camera-shop-0-001356#5
  - rule: IF customer can_the_nikon_do_beauty_retouching THEN say it_is_equipped_with_glamour_retouch-at-nikon
    support: 4
    probability: 0.5714
    alternatives:
      yeah_this_one_is_equipped_with_2-at-nikon: 0.4286
    source: compiled
    evidence:
      - camera-shop-0-000104#7
      - camera-shop-0-000122#5
      - camera-shop-0-000200#3
  - rule: IF customer can_the_nikon_do_beauty_retouching, topic huh THEN say yeah_this_one_is_equipped_with_2-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000122#5
      - camera-shop-0-001035#14
      - camera-shop-0-001104#5
  - rule: IF customer um_does_that_one_have_retouch THEN say it_is_equipped_with_glamour_retouch-at-nikon
    support: 3
    probability: 0.6
    alternatives:
      yes_it_is_equipped_with_glamour-at-nikon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000035#5
      - camera-shop-0-000442#6
      - camera-shop-0-000493#12
  - rule: IF customer um_does_that_camera_have_retouch THEN say no_unfortunately_this_one_is_not_4-at-canon
    support: 3
    probability: 0.6
    alternatives:
      no_it_is_not_equipped_with-at-sony: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000060#14
      - camera-shop-0-000268#4
      - camera-shop-0-000372#4
  - rule: IF customer can_i_take_long_exposure_shots_3 THEN say no_it_is_not_able_to-at-nikon
    support: 2
    probability: 0.3333
    alternatives:
      yes_it_is_able_to_do-at-canon: 0.3333
      yes_it_is_able_to_do_3-at-canon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000428#15
      - camera-shop-0-000508#2
      - camera-shop-0-000761#3
  - rule: IF customer can_i_take_long_exposure_shots_3, topic camera THEN say yes_it_is_able_to_do_3-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000805#16
      - camera-shop-0-001326#4
      - camera-shop-0-001650#8
  - rule: IF customer can_i_take_long_exposure_shots_3, topic pink THEN say yes_it_is_able_to_do-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001203#9
      - camera-shop-0-001206#4
  - rule: IF customer and_can_i_take_long_exposure_3 THEN say yes_it_is_able_to_do-at-sony
    support: 4
    probability: 0.5714
    alternatives:
      yeah_this_one_is_able_to-at-sony: 0.4286
    source: compiled
    evidence:
      - camera-shop-0-000378#5
      - camera-shop-0-000457#7
      - camera-shop-0-000538#2
  - rule: IF customer can_the_canon_do_long_exposure THEN say yes_it_is_able_to_do-at-canon
    support: 5
    probability: 0.5556
    alternatives:
      yeah_this_one_is_able_to-at-canon: 0.2222
      yes_it_is_able_to_do_2-at-canon: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000035#10
      - camera-shop-0-000099#3
      - camera-shop-0-000201#6
  - rule: IF customer can_the_canon_do_long_exposure, topic think THEN say yes_it_is_able_to_do_2-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000201#6
      - camera-shop-0-001980#7
  - rule: IF customer um_is_the_alpha_a_point THEN say no_it_is_not_a_point-at-sony
    support: 3
    probability: 0.375
    alternatives:
      not_really_no-at-sony: 0.375
      no_unfortunately_this_one_is_not-at-sony: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000177#6
      - camera-shop-0-000244#7
      - camera-shop-0-000272#2
  - rule: IF customer um_is_the_alpha_a_point, topic huh THEN say not_really_no-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000244#7
      - camera-shop-0-000354#3
      - camera-shop-0-001895#6
  - rule: IF customer um_does_the_canon_eos_have THEN say not_really_no-at-canon
    support: 4
    probability: 0.4444
    alternatives:
      no_unfortunately_this_one_is_not_7-at-canon: 0.3333
      no_it_is_not_full_of_2-at-canon: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000365#10
      - camera-shop-0-000452#2
      - camera-shop-0-000470#11
  - rule: IF customer um_does_the_canon_eos_have, topic think THEN say no_it_is_not_full_of_2-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000470#11
      - camera-shop-0-001296#10
      - camera-shop-0-001893#4
  - rule: IF customer he THEN say good_afternoon_how_can_i_help-at-middle
    support: 2
    probability: 0.5
    alternatives:
      hello_can_i_help_you-at-middle: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000193#14
      - camera-shop-0-001150#1
      - camera-shop-0-001674#1
  - rule: IF customer is_there_something_equipped_with_many THEN say then_you_want_the_sony_it_5-at-sony
    support: 2
    probability: 0.5
    alternatives:
      yes_it_is_equipped_with_many-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000505#3
      - camera-shop-0-001287#5
      - camera-shop-0-001332#4
  - rule: IF customer is_there_something_equipped_with_many, topic huh THEN say yes_it_is_equipped_with_many-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000505#3
      - camera-shop-0-001287#5
      - camera-shop-0-001638#3
  - rule: IF customer is_this_one_heavy THEN say no_unfortunately_this_one_is_not_8-at-sony
    support: 3
    probability: 0.6
    alternatives:
      not_really_no-at-nikon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000334#4
      - camera-shop-0-000489#10
      - camera-shop-0-001209#10
  - rule: IF customer is_this_one_heavy, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001209#10
      - camera-shop-0-001360#4
      - camera-shop-0-001792#5
  - rule: IF customer um_is_it_heavy THEN say no_it_is_not_quite_heavy-at-sony
    support: 2
    probability: 0.25
    alternatives:
      no_unfortunately_this_one_is_not_8-at-nikon: 0.25
      no_unfortunately_this_one_is_not_8-at-sony: 0.25
      not_really_no-at-sony: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000113#8
      - camera-shop-0-000506#8
      - camera-shop-0-000746#17
  - rule: IF customer um_is_it_heavy, topic huh THEN say no_unfortunately_this_one_is_not_8-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000506#8
      - camera-shop-0-000746#17
      - camera-shop-0-001276#7
  - rule: IF customer and_how_good_is_the_autofocus_3 THEN say yes_it_is_equipped_with_many-at-sony
    support: 4
    probability: 0.4444
    alternatives:
      yeah_this_one_is_equipped_with-at-sony: 0.3333
      yes_it_is_equipped_with_many_5-at-sony: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000115#3
      - camera-shop-0-000204#4
      - camera-shop-0-000456#1
  - rule: IF customer and_how_good_is_the_autofocus_3, topic camera THEN say yeah_this_one_is_equipped_with-at-sony
    support: 3
    probability: 0.6
    alternatives:
      yes_it_is_equipped_with_many_5-at-sony: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000204#4
      - camera-shop-0-000456#1
      - camera-shop-0-000519#12
  - rule: IF customer and_how_good_is_the_autofocus_4 THEN say yes_it_is_equipped_with_many-at-sony
    support: 5
    probability: 0.5556
    alternatives:
      yes_it_is_equipped_with_many_2-at-sony: 0.2222
      yes_it_is_equipped_with_many_5-at-sony: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000190#9
      - camera-shop-0-000344#3
      - camera-shop-0-000353#17
  - rule: IF customer and_how_good_is_the_autofocus_4, topic camera THEN say yes_it_is_equipped_with_many_2-at-sony
    support: 2
    probability: 0.5
    alternatives:
      yes_it_is_equipped_with_many_5-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000344#3
      - camera-shop-0-000372#6
      - camera-shop-0-001246#7
  - rule: IF customer and_how_good_is_the_autofocus_5 THEN say no_it_is_not_equipped_with_2-at-canon
    support: 4
    probability: 0.5
    alternatives:
      not_really_no-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000000#4
      - camera-shop-0-000088#9
      - camera-shop-0-000206#9
  - rule: IF customer um_how_is_the_iso_on_3 THEN say no_it_is_not_great_at-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      no_unfortunately_this_one_is_not_3-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000225#5
      - camera-shop-0-000376#8
      - camera-shop-0-000404#10
  - rule: IF customer um_is_it_a_dslr THEN say it_is_a_dslr-at-canon
    support: 4
    probability: 0.6667
    alternatives:
      no_unfortunately_this_one_is_not_6-at-sony: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000130#5
      - camera-shop-0-000494#6
      - camera-shop-0-000506#11
  - rule: IF customer is_the_alpha_a_dslr THEN say no_unfortunately_this_one_is_not_6-at-sony
    support: 5
    probability: 0.5556
    alternatives:
      no_it_is_not_a_dslr-at-sony: 0.2222
      not_really_no-at-sony: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000156#2
      - camera-shop-0-000309#7
      - camera-shop-0-000335#6
  - rule: IF customer and_does_the_sony_alpha_have THEN say no_unfortunately_this_one_is_not_3-at-sony
    support: 5
    probability: 0.7143
    alternatives:
      not_really_no-at-sony: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000021#8
      - camera-shop-0-000065#6
      - camera-shop-0-000113#3
  - rule: IF customer um_does_the_nikon_coolpix_have THEN say not_really_no-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000147#9
      - camera-shop-0-000406#16
      - camera-shop-0-000692#6
  - rule: IF customer does_it_have_full_manual_control THEN say yes_it_is_fully_manual_if-at-canon
    support: 2
    probability: 0.5
    alternatives:
      yes_it_is_fully_manual_if_2-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000109#4
      - camera-shop-0-000259#4
      - camera-shop-0-000353#14
  - rule: IF customer does_the_nikon_have_full_manual THEN say not_really_no-at-nikon
    support: 4
    probability: 0.4
    alternatives:
      no_it_is_not_fully_manual-at-nikon: 0.3
      no_unfortunately_this_one_is_not_10-at-nikon: 0.3
    source: compiled
    evidence:
      - camera-shop-0-000047#8
      - camera-shop-0-000158#2
      - camera-shop-0-000233#4
  - rule: IF customer does_the_nikon_have_full_manual, topic camera THEN say no_unfortunately_this_one_is_not_10-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000347#3
      - camera-shop-0-000359#3
      - camera-shop-0-000791#8
  - rule: IF customer does_the_coolpix_come_in_different THEN say yeah_this_one_is_available_in_4-at-nikon
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000004#3
      - camera-shop-0-000039#12
      - camera-shop-0-000424#3
  - rule: IF customer um_does_the_canon_come_in THEN say not_really_no-at-canon
    support: 2
    probability: 0.5
    alternatives:
      yes_it_is_available_in_black-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000129#7
      - camera-shop-0-000167#2
      - camera-shop-0-000203#2
  - rule: IF customer um_does_this_camera_come_in_2 THEN say it_is_available_in_silver-at-nikon
    support: 4
    probability: 0.5714
    alternatives:
      yeah_this_one_is_available_in_2-at-nikon: 0.4286
    source: compiled
    evidence:
      - camera-shop-0-000113#12
      - camera-shop-0-000120#9
      - camera-shop-0-000268#8
  - rule: IF customer does_it_come_in_white THEN say no_it_is_not_available_in_3-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      no_unfortunately_this_one_is_not_13-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000336#5
      - camera-shop-0-000565#4
      - camera-shop-0-000824#5
  - rule: IF customer does_it_come_in_white, topic think THEN say no_unfortunately_this_one_is_not_13-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000336#5
      - camera-shop-0-001338#19
  - rule: IF customer does_it_come_in_silver THEN say it_is_available_in_silver-at-nikon
    support: 3
    probability: 0.6
    alternatives:
      not_really_no-at-canon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000060#24
      - camera-shop-0-000284#4
      - camera-shop-0-000525#18
  - rule: IF customer does_it_come_in_pink THEN say it_is_available_in_pink-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000131#7
      - camera-shop-0-000183#20
      - camera-shop-0-000273#10
  - rule: IF customer and_can_i_get_the_nikon THEN say it_is_available_in_red-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000078#3
      - camera-shop-0-000376#7
      - camera-shop-0-000674#2
  - rule: IF customer and_can_i_get_that_camera THEN say yes_it_is_available_in_purple-at-nikon
    support: 5
    probability: 0.625
    alternatives:
      yeah_this_one_is_available_in_7-at-nikon: 0.375
    source: compiled
    evidence:
      - camera-shop-0-000124#6
      - camera-shop-0-000138#6
      - camera-shop-0-000314#7
  - rule: IF customer and_can_i_take_long_exposure_4 THEN say yes_it_is_able_to_do-at-sony
    support: 3
    probability: 0.4286
    alternatives:
      yeah_this_one_is_able_to-at-sony: 0.2857
      yes_it_is_able_to_do_2-at-sony: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000002#6
      - camera-shop-0-000013#17
      - camera-shop-0-000291#5
  - rule: IF customer and_can_i_take_long_exposure_4, topic pink THEN say yes_it_is_able_to_do_2-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000291#5
      - camera-shop-0-000481#6
      - camera-shop-0-001751#3
  - rule: IF customer can_the_nikon_do_long_exposure THEN say no_unfortunately_this_one_is_not_19-at-nikon
    support: 4
    probability: 0.4444
    alternatives:
      no_it_is_not_able_to-at-nikon: 0.3333
      not_really_no-at-nikon: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000065#3
      - camera-shop-0-000092#2
      - camera-shop-0-000237#5
  - rule: IF customer and_can_this_do_bulb_exposures THEN say it_is_equipped_with_a_bulb-at-canon
    support: 3
    probability: 0.4286
    alternatives:
      no_unfortunately_this_one_is_not_11-at-sony: 0.2857
      not_really_no-at-nikon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000011#20
      - camera-shop-0-000333#6
      - camera-shop-0-000405#14
  - rule: IF customer and_can_this_do_bulb_exposures, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000011#20
      - camera-shop-0-000405#14
      - camera-shop-0-001411#18
  - rule: IF customer and_can_this_one_do_bulb THEN say it_is_equipped_with_a_bulb-at-canon
    support: 3
    probability: 0.4286
    alternatives:
      not_really_no-at-nikon: 0.2857
      yeah_this_one_is_equipped_with_3-at-canon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000278#18
      - camera-shop-0-000411#12
      - camera-shop-0-000504#10
  - rule: IF customer and_can_this_one_do_bulb, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000411#12
      - camera-shop-0-001859#5
  - rule: IF customer what_about_the_alpha THEN say the_sony_is_one_of_our-at-sony
    support: 4
    probability: 0.4444
    alternatives:
      let_me_introduce_the_sony-at-sony: 0.3333
      this_is_the_sony_it_is-at-sony: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000097#8
      - camera-shop-0-000537#2
      - camera-shop-0-000677#3
  - rule: IF customer instead THEN say good_afternoon_how_can_i_help-at-middle
    support: 2
    probability: 0.5
    alternatives:
      welcome_how_can_i_help-at-middle: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000013#10
      - camera-shop-0-000120#1
      - camera-shop-0-000222#1
  - rule: IF customer how_heavy_is_the_alpha THEN say it_is_very_light-at-sony
    support: 5
    probability: 0.5556
    alternatives:
      not_really_no-at-sony: 0.2222
      yes_it_is_very_light_which-at-sony: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000055#6
      - camera-shop-0-000076#3
      - camera-shop-0-000428#10
  - rule: IF customer how_heavy_is_the_alpha, topic think THEN say yes_it_is_very_light_which-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000994#5
      - camera-shop-0-001581#3
  - rule: IF customer um_is_this_camera_a_dslr THEN say no_unfortunately_this_one_is_not_6-at-sony
    support: 3
    probability: 0.4286
    alternatives:
      no_it_is_not_a_dslr-at-sony: 0.2857
      not_really_no-at-sony: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000010#6
      - camera-shop-0-000133#6
      - camera-shop-0-000158#8
  - rule: IF customer um_is_this_camera_a_dslr, topic camera THEN say not_really_no-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000507#9
      - camera-shop-0-000663#3
      - camera-shop-0-001821#15
  - rule: IF customer um_is_that_camera_light THEN say it_is_very_light-at-nikon
    support: 3
    probability: 0.4286
    alternatives:
      no_it_is_not_very_light-at-canon: 0.2857
      no_unfortunately_this_one_is_not_20-at-canon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000692#10
      - camera-shop-0-000890#8
      - camera-shop-0-000926#7
  - rule: IF customer um_is_the_canon_eos_heavy THEN say no_unfortunately_this_one_is_not_21-at-canon
    support: 3
    probability: 0.4286
    alternatives:
      it_is_on_the_expensive_side-at-canon: 0.2857
      not_really_no-at-canon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000127#11
      - camera-shop-0-000341#3
      - camera-shop-0-000429#3
  - rule: IF customer um_is_the_canon_eos_heavy, topic camera THEN say not_really_no-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000341#3
      - camera-shop-0-000429#3
      - camera-shop-0-001382#4
  - rule: IF customer uh THEN say anything_else_i_can_help_with-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000129#5
      - camera-shop-0-000139#11
      - camera-shop-0-000207#7
  - rule: IF customer you THEN say great_thanks_for_your_time_have-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      have_a_nice_day-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000145#13
      - camera-shop-0-000265#8
      - camera-shop-0-000735#6
  - rule: IF customer you, topic think THEN say have_a_nice_day-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000265#8
      - camera-shop-0-000735#6
      - camera-shop-0-001029#7
  - rule: IF customer and_does_this_one_weigh_a THEN say it_is_quite_heavy-at-canon
    support: 4
    probability: 0.5
    alternatives:
      not_really_no-at-sony: 0.25
      yeah_this_one_is_quite_heavy-at-canon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000128#11
      - camera-shop-0-000714#12
      - camera-shop-0-000899#7
  - rule: IF customer and_does_this_one_weigh_a, topic pink THEN say yeah_this_one_is_quite_heavy-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000128#11
      - camera-shop-0-000899#7
      - camera-shop-0-001906#2
  - rule: IF customer is_there_a_white_version_of_3 THEN say no_it_is_not_available_in_3-at-nikon
    support: 2
    probability: 0.3333
    alternatives:
      no_unfortunately_this_one_is_not_13-at-canon: 0.3333
      not_really_no-at-canon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000039#6
      - camera-shop-0-000083#11
      - camera-shop-0-000088#11
  - rule: IF customer is_there_a_white_version_of_3, topic think THEN say no_unfortunately_this_one_is_not_13-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000039#6
      - camera-shop-0-000083#11
      - camera-shop-0-000139#13
  - rule: IF customer um_is_that_one_heavy THEN say no_it_is_not_quite_heavy-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      no_it_is_not_quite_heavy-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000360#14
      - camera-shop-0-000428#14
      - camera-shop-0-000833#9
  - rule: IF customer um_how_many_autofocus_points_does_3 THEN say yes_it_is_equipped_with_many_3-at-nikon
    support: 3
    probability: 0.4286
    alternatives:
      yes_it_is_equipped_with_many-at-nikon: 0.2857
      yes_it_is_equipped_with_many_4-at-nikon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000000#3
      - camera-shop-0-000118#3
      - camera-shop-0-000461#5
  - rule: IF customer um_how_many_autofocus_points_does_3, topic huh THEN say yes_it_is_equipped_with_many-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000929#5
      - camera-shop-0-001492#7
      - camera-shop-0-001914#4
  - rule: IF customer how_good_is_the_autofocus_on_4 THEN say yeah_this_one_is_equipped_with-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000005#12
      - camera-shop-0-000173#12
      - camera-shop-0-000182#4
  - rule: IF customer how_is_the_iso_on_the_2 THEN say no_it_is_not_great_at-at-sony
    support: 4
    probability: 0.5
    alternatives:
      no_unfortunately_this_one_is_not_3-at-sony: 0.25
      not_really_no-at-sony: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000387#14
      - camera-shop-0-000447#2
      - camera-shop-0-000853#9
  - rule: IF customer how_much_is_this_one THEN say it_is_quite_cheap_which_is-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000217#6
      - camera-shop-0-000425#8
      - camera-shop-0-000705#7
  - rule: IF customer is_the_canon_eos_easy_to THEN say not_really_no-at-canon
    support: 4
    probability: 0.4444
    alternatives:
      no_it_is_not_a_point-at-canon: 0.3333
      no_unfortunately_this_one_is_not-at-canon: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000017#2
      - camera-shop-0-000274#4
      - camera-shop-0-000428#5
  - rule: IF customer is_the_canon_eos_easy_to, topic camera THEN say no_it_is_not_a_point-at-canon
    support: 2
    probability: 0.5
    alternatives:
      not_really_no-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000017#2
      - camera-shop-0-000561#2
      - camera-shop-0-000952#4
  - rule: IF customer and_is_the_coolpix_easy_to THEN say yeah_this_one_is_a_point-at-nikon
    support: 4
    probability: 0.5
    alternatives:
      no_it_is_not_a_point-at-nikon: 0.25
      yes_it_is_a_point_and_2-at-nikon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000187#7
      - camera-shop-0-000352#4
      - camera-shop-0-000419#3
  - rule: IF customer and_is_the_coolpix_easy_to, topic think THEN say yes_it_is_a_point_and_2-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000600#3
      - camera-shop-0-000822#5
  - rule: IF customer um_is_the_sony_a_point THEN say no_unfortunately_this_one_is_not-at-sony
    support: 5
    probability: 0.625
    alternatives:
      no_it_is_not_a_point-at-sony: 0.375
    source: compiled
    evidence:
      - camera-shop-0-000014#3
      - camera-shop-0-000087#4
      - camera-shop-0-000234#4
  - rule: IF customer um_is_the_sony_a_point, topic camera THEN say no_it_is_not_a_point-at-sony
    support: 2
    probability: 0.5
    alternatives:
      no_unfortunately_this_one_is_not-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000014#3
      - camera-shop-0-000497#11
      - camera-shop-0-001257#3
  - rule: IF customer and_is_that_one_a_proper THEN say it_is_a_dslr-at-canon
    support: 3
    probability: 0.3333
    alternatives:
      no_it_is_not_a_dslr-at-nikon: 0.2222
      not_really_no-at-nikon: 0.2222
      not_really_no-at-sony: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000032#11
      - camera-shop-0-000334#7
      - camera-shop-0-000363#15
  - rule: IF customer is_it_a_proper_dslr_camera THEN say it_is_a_dslr-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000043#3
      - camera-shop-0-000387#8
      - camera-shop-0-000715#4
  - rule: IF customer and_is_the_coolpix_a_proper THEN say not_really_no-at-nikon
    support: 4
    probability: 0.4444
    alternatives:
      no_unfortunately_this_one_is_not_6-at-nikon: 0.3333
      no_it_is_not_a_dslr-at-nikon: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000079#8
      - camera-shop-0-000334#8
      - camera-shop-0-000493#8
  - rule: IF customer and_is_the_coolpix_a_proper, topic camera THEN say no_it_is_not_a_dslr-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      no_unfortunately_this_one_is_not_6-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000493#8
      - camera-shop-0-000666#2
      - camera-shop-0-001066#6
  - rule: IF customer um_is_that_camera_expensive THEN say it_is_on_the_expensive_side-at-canon
    support: 3
    probability: 0.4286
    alternatives:
      no_it_is_not_on_the-at-nikon: 0.2857
      not_really_no-at-nikon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000230#4
      - camera-shop-0-000365#11
      - camera-shop-0-000487#9
  - rule: IF customer um_is_that_camera_expensive, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001384#4
      - camera-shop-0-001796#17
  - rule: IF customer is_the_nikon THEN say let_me_introduce_the_nikon-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000074#1
      - camera-shop-0-000206#8
      - camera-shop-0-000474#3
  - rule: IF customer is_the_canon_mirrorless THEN say no_unfortunately_this_one_is_not_17-at-canon
    support: 5
    probability: 0.5
    alternatives:
      not_really_no-at-canon: 0.3
      no_it_is_not_a_mirrorless-at-canon: 0.2
    source: compiled
    evidence:
      - camera-shop-0-000044#5
      - camera-shop-0-000169#14
      - camera-shop-0-000278#17
  - rule: IF customer is_the_canon_mirrorless, topic think THEN say no_it_is_not_a_mirrorless-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000169#14
      - camera-shop-0-000278#17
      - camera-shop-0-001714#2
  - rule: IF customer um_is_that_one_cheap THEN say it_is_quite_cheap-at-sony
    support: 4
    probability: 0.5714
    alternatives:
      it_is_quite_cheap-at-nikon: 0.4286
    source: compiled
    evidence:
      - camera-shop-0-000069#10
      - camera-shop-0-000188#12
      - camera-shop-0-000327#3
  - rule: IF customer um_is_this_one_cheap THEN say not_really_no-at-canon
    support: 3
    probability: 0.6
    alternatives:
      it_is_quite_cheap-at-nikon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000132#6
      - camera-shop-0-000459#3
      - camera-shop-0-000487#18
  - rule: IF customer um_is_it_cheap THEN say no_it_is_not_quite_cheap-at-canon
    support: 2
    probability: 0.5
    alternatives:
      yeah_this_one_is_quite_cheap-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000130#3
      - camera-shop-0-000207#10
      - camera-shop-0-000287#6
  - rule: IF customer does_the_coolpix_have_preset_modes THEN say yeah_this_one_is_full_of-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      yes_it_is_full_of_preset_4-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000085#3
      - camera-shop-0-000391#5
      - camera-shop-0-000947#4
  - rule: IF customer does_the_coolpix_have_preset_modes, topic camera THEN say yes_it_is_full_of_preset_4-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000085#3
      - camera-shop-0-001461#4
      - camera-shop-0-001529#4
  - rule: IF customer does_this_sony_have_preset_modes THEN say it_is_full_of_preset_modes-at-sony
    support: 2
    probability: 0.5
    alternatives:
      yes_it_is_full_of_preset_5-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000014#5
      - camera-shop-0-000047#6
      - camera-shop-0-000111#4
  - rule: IF customer are_there_scene_modes_on_the_4 THEN say it_is_full_of_preset_modes-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      yeah_this_one_is_full_of_2-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000307#6
      - camera-shop-0-000449#4
      - camera-shop-0-000731#4
  - rule: IF customer are_there_scene_modes_on_the_4, topic huh THEN say yeah_this_one_is_full_of_2-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000449#4
      - camera-shop-0-000731#4
      - camera-shop-0-000817#13
  - rule: IF customer are_there_art_filters_on_this_2 THEN say it_is_full_of_artistic_modes-at-sony
    support: 6
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000216#7
      - camera-shop-0-000245#5
      - camera-shop-0-000452#11
  - rule: IF customer is_that_one_full_frame THEN say no_it_is_not_a_full-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000069#5
      - camera-shop-0-000089#7
      - camera-shop-0-000271#12
  - rule: IF customer um_does_the_sony_come_in THEN say not_really_no-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000387#15
      - camera-shop-0-000458#5
      - camera-shop-0-000500#2
  - rule: IF customer um_does_this_one_come_in THEN say it_is_available_in_silver-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000218#5
      - camera-shop-0-000488#6
      - camera-shop-0-000567#6
  - rule: IF customer does_this_come_in_red THEN say no_unfortunately_this_one_is_not_16-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000663#8
      - camera-shop-0-000746#22
      - camera-shop-0-001379#7
  - rule: IF customer does_this_come_in_white THEN say no_unfortunately_this_one_is_not_13-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000184#10
      - camera-shop-0-000194#5
      - camera-shop-0-000259#5
  - rule: IF customer um_does_that_camera_come_in_2 THEN say not_really_no-at-sony
    support: 3
    probability: 0.6
    alternatives:
      no_it_is_not_available_in-at-canon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000065#5
      - camera-shop-0-000120#6
      - camera-shop-0-000312#5
  - rule: IF customer um_does_that_camera_come_in_2, topic think THEN say no_it_is_not_available_in-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000120#6
      - camera-shop-0-001923#11
  - rule: IF customer can_the_nikon_coolpix_do_beauty THEN say it_is_equipped_with_glamour_retouch-at-nikon
    support: 3
    probability: 0.5
    alternatives:
      yeah_this_one_is_equipped_with_2-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000204#5
      - camera-shop-0-000281#13
      - camera-shop-0-000496#14
  - rule: IF customer can_the_nikon_coolpix_do_beauty, topic camera THEN say yeah_this_one_is_equipped_with_2-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000204#5
      - camera-shop-0-000496#14
      - camera-shop-0-000893#2
  - rule: IF customer does_the_alpha_have_retouch_effects THEN say not_really_no-at-sony
    support: 4
    probability: 0.6667
    alternatives:
      no_it_is_not_equipped_with-at-sony: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000260#9
      - camera-shop-0-000589#6
      - camera-shop-0-000879#7
  - rule: IF customer and_can_i_get_the_sony THEN say yes_it_is_available_in_black-at-sony
    support: 4
    probability: 0.6667
    alternatives:
      no_it_is_not_available_in-at-sony: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000063#20
      - camera-shop-0-000129#18
      - camera-shop-0-000405#18
  - rule: IF customer and_can_i_get_the_sony, topic think THEN say no_it_is_not_available_in-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000129#18
      - camera-shop-0-000428#7
      - camera-shop-0-000865#7
  - rule: IF customer and_can_i_get_this_nikon THEN say it_is_available_in_red-at-nikon
    support: 4
    probability: 0.5714
    alternatives:
      yeah_this_one_is_available_in_3-at-nikon: 0.4286
    source: compiled
    evidence:
      - camera-shop-0-000114#4
      - camera-shop-0-000131#4
      - camera-shop-0-000184#7
  - rule: IF customer and_can_i_get_this_nikon, topic popular THEN say yeah_this_one_is_available_in_3-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000331#8
      - camera-shop-0-000877#3
  - rule: IF customer and_can_i_get_the_sony_2 THEN say no_it_is_not_available_in_4-at-sony
    support: 2
    probability: 0.3333
    alternatives:
      not_really_no-at-sony: 0.3333
      yeah_this_one_is_available_in-at-sony: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000133#5
      - camera-shop-0-000210#4
      - camera-shop-0-000391#15
  - rule: IF customer and_can_it_do_bulb_exposures THEN say yeah_this_one_is_equipped_with_3-at-canon
    support: 4
    probability: 0.4
    alternatives:
      it_is_equipped_with_a_bulb-at-canon: 0.2
      no_it_is_not_equipped_with_3-at-sony: 0.2
      not_really_no-at-nikon: 0.2
    source: compiled
    evidence:
      - camera-shop-0-000184#14
      - camera-shop-0-000442#13
      - camera-shop-0-000509#4
  - rule: IF customer and_can_it_do_bulb_exposures, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000442#13
      - camera-shop-0-000633#6
      - camera-shop-0-001249#16
  - rule: IF customer i_want_to_buy_the_eos THEN say thank_you_i_ll_get_one-at-canon
    support: 4
    probability: 0.6667
    alternatives:
      excellent_choice_let_s_go_to-at-canon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000131#13
      - camera-shop-0-000156#9
      - camera-shop-0-000184#15
  - rule: IF customer okay_i_think_i_ll_buy_9 THEN say excellent_choice_let_s_go_to-at-nikon
    support: 5
    probability: 0.5
    alternatives:
      great_i_ll_ring_you_up-at-nikon: 0.3
      thank_you_i_ll_get_one-at-nikon: 0.2
    source: compiled
    evidence:
      - camera-shop-0-000005#13
      - camera-shop-0-000177#12
      - camera-shop-0-000196#11
  - rule: IF customer thank_you_very THEN say great_thanks_for_your_time_have-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000057#9
      - camera-shop-0-000283#7
      - camera-shop-0-000584#13
  - rule: IF customer and_does_the_nikon_weigh_a THEN say no_unfortunately_this_one_is_not_8-at-nikon
    support: 5
    probability: 0.7143
    alternatives:
      not_really_no-at-nikon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000176#6
      - camera-shop-0-000613#5
      - camera-shop-0-000859#6
  - rule: IF customer and_does_the_nikon_weigh_a, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000613#5
      - camera-shop-0-001773#10
      - camera-shop-0-001986#4
  - rule: IF customer and_does_this_canon_weigh_a THEN say it_is_quite_heavy-at-canon
    support: 4
    probability: 0.6667
    alternatives:
      yeah_this_one_is_quite_heavy-at-canon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000039#13
      - camera-shop-0-000083#15
      - camera-shop-0-000112#5
  - rule: IF customer and_does_this_canon_weigh_a, topic pink THEN say yeah_this_one_is_quite_heavy-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000083#15
      - camera-shop-0-000920#9
  - rule: IF customer and_does_the_eos_weigh_a THEN say it_is_quite_heavy-at-canon
    support: 3
    probability: 0.5
    alternatives:
      yeah_this_one_is_quite_heavy-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000093#8
      - camera-shop-0-000516#3
      - camera-shop-0-000965#3
  - rule: IF customer and_does_the_eos_weigh_a, topic pink THEN say yeah_this_one_is_quite_heavy-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000093#8
      - camera-shop-0-000516#3
      - camera-shop-0-001398#6
  - rule: IF customer then THEN say okay_i_see-at-middle
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000259#2
      - camera-shop-0-000289#2
      - camera-shop-0-000494#1
  - rule: IF customer is_there_something_point_and_shoot THEN say the_nikon_is_the_one_that_2-at-nikon
    support: 5
    probability: 0.7143
    alternatives:
      yes_it_is_a_point_and-at-nikon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000402#7
      - camera-shop-0-000437#15
      - camera-shop-0-000504#13
  - rule: IF customer how_many_autofocus_points_does_the_3 THEN say yeah_this_one_is_equipped_with-at-nikon
    support: 3
    probability: 0.6
    alternatives:
      yes_it_is_equipped_with_many_2-at-nikon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000166#14
      - camera-shop-0-000499#13
      - camera-shop-0-000581#9
  - rule: IF customer um_how_many_autofocus_points_does_4 THEN say yes_it_is_equipped_with_many-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000482#20
      - camera-shop-0-000634#3
      - camera-shop-0-000761#9
  - rule: IF customer how_good_is_the_autofocus_on_5 THEN say yes_it_is_equipped_with_many-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000131#9
      - camera-shop-0-000273#2
      - camera-shop-0-000352#5
  - rule: IF customer and_is_this_camera_pricey THEN say no_unfortunately_this_one_is_not_12-at-sony
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000032#16
      - camera-shop-0-000038#10
      - camera-shop-0-000080#6
  - rule: IF customer and_is_the_sony_pricey THEN say not_really_no-at-sony
    support: 4
    probability: 0.6667
    alternatives:
      no_it_is_not_on_the-at-sony: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000012#3
      - camera-shop-0-000046#3
      - camera-shop-0-001506#7
  - rule: IF customer and_is_this_nikon_easy_to THEN say yes_it_is_a_point_and-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000060#13
      - camera-shop-0-000085#2
      - camera-shop-0-000954#8
  - rule: IF customer and_is_the_nikon_easy_to THEN say yes_it_is_a_point_and-at-nikon
    support: 3
    probability: 0.6
    alternatives:
      not_really_no-at-sony: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000247#3
      - camera-shop-0-000526#3
      - camera-shop-0-000581#5
  - rule: IF customer and_is_the_nikon_easy_to, topic huh THEN say not_really_no-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000581#5
      - camera-shop-0-000929#8
  - rule: IF customer um_is_the_canon_eos_a THEN say no_unfortunately_this_one_is_not-at-canon
    support: 4
    probability: 0.5714
    alternatives:
      no_it_is_not_a_point-at-canon: 0.4286
    source: compiled
    evidence:
      - camera-shop-0-000062#16
      - camera-shop-0-000081#12
      - camera-shop-0-000286#4
  - rule: IF customer um_is_the_eos_a_point THEN say no_unfortunately_this_one_is_not-at-canon
    support: 3
    probability: 0.6
    alternatives:
      no_it_is_not_a_point-at-canon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000210#11
      - camera-shop-0-000230#2
      - camera-shop-0-000459#2
  - rule: IF customer is_this_one_expensive THEN say no_it_is_not_on_the-at-nikon
    support: 2
    probability: 0.3333
    alternatives:
      no_it_is_not_on_the-at-sony: 0.3333
      yeah_this_one_is_on_the-at-canon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000278#16
      - camera-shop-0-000298#5
      - camera-shop-0-000746#7
  - rule: IF customer is_this_one_expensive, topic pink THEN say yeah_this_one_is_on_the-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000278#16
      - camera-shop-0-000901#4
      - camera-shop-0-001203#10
  - rule: IF customer is_the_canon_eos_one_of THEN say no_it_is_not_a_mirrorless-at-canon
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000026#2
      - camera-shop-0-000203#6
      - camera-shop-0-000395#9
  - rule: IF customer is_that_one_mirrorless THEN say no_it_is_not_a_mirrorless-at-nikon
    support: 3
    probability: 0.6
    alternatives:
      not_really_no-at-nikon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000120#14
      - camera-shop-0-000304#13
      - camera-shop-0-000318#6
  - rule: IF customer is_that_one_mirrorless, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000120#14
      - camera-shop-0-000304#13
      - camera-shop-0-001257#17
  - rule: IF customer and_does_the_canon_eos_have THEN say yes_it_is_great_at_high-at-canon
    support: 5
    probability: 0.7143
    alternatives:
      yeah_this_one_is_great_at-at-canon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000153#2
      - camera-shop-0-000522#11
      - camera-shop-0-000540#3
  - rule: IF customer and_does_this_canon_have_high THEN say yes_it_is_great_at_high-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000009#2
      - camera-shop-0-000320#2
      - camera-shop-0-000532#5
  - rule: IF customer and_does_this_nikon_have_high THEN say no_unfortunately_this_one_is_not_3-at-nikon
    support: 4
    probability: 0.6667
    alternatives:
      not_really_no-at-nikon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000127#4
      - camera-shop-0-000350#1
      - camera-shop-0-000466#3
  - rule: IF customer and_does_this_nikon_have_high, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000879#3
      - camera-shop-0-001121#8
  - rule: IF customer um_does_that_one_have_bulb THEN say it_is_equipped_with_a_bulb-at-canon
    support: 2
    probability: 0.3333
    alternatives:
      no_it_is_not_equipped_with_3-at-nikon: 0.3333
      no_unfortunately_this_one_is_not_11-at-nikon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000041#10
      - camera-shop-0-000474#4
      - camera-shop-0-000625#19
  - rule: IF customer um_does_that_one_have_bulb, topic camera THEN say no_unfortunately_this_one_is_not_11-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000474#4
      - camera-shop-0-000688#9
      - camera-shop-0-001500#6
  - rule: IF customer um_does_the_sony_alpha_have_2 THEN say it_is_full_of_artistic_modes-at-sony
    support: 3
    probability: 0.4286
    alternatives:
      yeah_this_one_is_full_of_3-at-sony: 0.2857
      yes_it_is_full_of_artistic-at-sony: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000244#9
      - camera-shop-0-000456#6
      - camera-shop-0-000611#2
  - rule: IF customer um_does_the_sony_alpha_have_2, topic camera THEN say yeah_this_one_is_full_of_3-at-sony
    support: 2
    probability: 0.5
    alternatives:
      yes_it_is_full_of_artistic-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000611#2
      - camera-shop-0-000718#3
      - camera-shop-0-001231#4
  - rule: IF customer um_does_the_nikon_have_artistic THEN say no_it_is_not_full_of-at-nikon
    support: 5
    probability: 0.7143
    alternatives:
      no_unfortunately_this_one_is_not_5-at-nikon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000006#4
      - camera-shop-0-000265#6
      - camera-shop-0-000721#3
  - rule: IF customer um_does_the_coolpix_have_artistic THEN say no_it_is_not_full_of-at-nikon
    support: 3
    probability: 0.375
    alternatives:
      no_unfortunately_this_one_is_not_5-at-nikon: 0.375
      not_really_no-at-nikon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000058#4
      - camera-shop-0-000137#5
      - camera-shop-0-000404#14
  - rule: IF customer um_does_the_coolpix_have_artistic, topic camera THEN say no_unfortunately_this_one_is_not_5-at-nikon
    support: 3
    probability: 0.6
    alternatives:
      no_it_is_not_full_of-at-nikon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000058#4
      - camera-shop-0-000820#8
      - camera-shop-0-000904#3
  - rule: IF customer um_does_the_coolpix_have_artistic, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000137#5
      - camera-shop-0-000404#14
      - camera-shop-0-001566#7
  - rule: IF customer um_does_the_canon_have_preset THEN say no_it_is_not_full_of_2-at-canon
    support: 3
    probability: 0.6
    alternatives:
      no_unfortunately_this_one_is_not_7-at-canon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000067#6
      - camera-shop-0-000277#5
      - camera-shop-0-000391#13
  - rule: IF customer um_does_the_canon_have_preset, topic camera THEN say no_unfortunately_this_one_is_not_7-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000998#7
      - camera-shop-0-001069#3
      - camera-shop-0-001140#3
  - rule: IF customer is_the_sony_alpha_pricey THEN say no_unfortunately_this_one_is_not_12-at-sony
    support: 4
    probability: 0.4444
    alternatives:
      no_it_is_not_on_the-at-sony: 0.3333
      not_really_no-at-sony: 0.2222
    source: compiled
    evidence:
      - camera-shop-0-000354#2
      - camera-shop-0-000906#9
      - camera-shop-0-001010#2
  - rule: IF customer um_is_the_sony_alpha_mirrorless THEN say yes_it_is_a_mirrorless_camera-at-sony
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000103#8
      - camera-shop-0-000520#8
      - camera-shop-0-000954#4
  - rule: IF customer does_this_nikon_have_a_full THEN say no_it_is_not_a_full-at-nikon
    support: 3
    probability: 0.375
    alternatives:
      no_unfortunately_this_one_is_not_2-at-nikon: 0.375
      not_really_no-at-nikon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000081#7
      - camera-shop-0-000308#8
      - camera-shop-0-000411#6
  - rule: IF customer does_this_nikon_have_a_full, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000081#7
      - camera-shop-0-000411#6
      - camera-shop-0-000470#4
  - rule: IF customer can_i_control_everything_manually_on_4 THEN say it_is_fully_manual_if_you-at-canon
    support: 2
    probability: 0.5
    alternatives:
      yes_it_is_fully_manual_if_2-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000039#5
      - camera-shop-0-000352#13
      - camera-shop-0-000453#7
  - rule: IF customer can_i_control_everything_manually_on_4, topic think THEN say yes_it_is_fully_manual_if_2-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000039#5
      - camera-shop-0-000453#7
      - camera-shop-0-000848#9
  - rule: IF customer does_the_canon_eos_come_in_2 THEN say no_it_is_not_available_in_5-at-canon
    support: 4
    probability: 0.5714
    alternatives:
      no_unfortunately_this_one_is_not_9-at-canon: 0.4286
    source: compiled
    evidence:
      - camera-shop-0-000281#3
      - camera-shop-0-000489#4
      - camera-shop-0-000567#16
  - rule: IF customer does_the_canon_eos_come_in_2, topic camera THEN say no_unfortunately_this_one_is_not_9-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000281#3
      - camera-shop-0-001267#4
      - camera-shop-0-001655#7
  - rule: IF customer what_colors_does_this_one_come THEN say yeah_this_one_is_available_in_4-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000019#7
      - camera-shop-0-000176#8
      - camera-shop-0-000567#11
  - rule: IF customer does_this_sony_come_in_pink THEN say it_is_available_in_white-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000128#10
      - camera-shop-0-000426#6
      - camera-shop-0-000482#14
  - rule: IF customer does_this_one_come_in_white THEN say it_is_available_in_white-at-sony
    support: 2
    probability: 0.3333
    alternatives:
      no_it_is_not_available_in_3-at-nikon: 0.3333
      not_really_no-at-nikon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000118#5
      - camera-shop-0-000943#9
      - camera-shop-0-001352#6
  - rule: IF customer does_this_one_come_in_white, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001352#6
      - camera-shop-0-001465#5
      - camera-shop-0-001578#13
  - rule: IF customer does_this_one_come_in_red THEN say it_is_available_in_red-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000120#13
      - camera-shop-0-000182#17
      - camera-shop-0-000325#6
  - rule: IF customer and_can_that_one_do_beauty THEN say it_is_equipped_with_glamour_retouch-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000362#9
      - camera-shop-0-000791#9
      - camera-shop-0-000961#8
  - rule: IF customer can_that_camera_do_beauty_retouching THEN say it_is_equipped_with_glamour_retouch-at-nikon
    support: 3
    probability: 0.6
    alternatives:
      no_unfortunately_this_one_is_not_4-at-sony: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000139#6
      - camera-shop-0-000650#23
      - camera-shop-0-001699#7
  - rule: IF customer can_that_camera_do_beauty_retouching, topic buy THEN say no_unfortunately_this_one_is_not_4-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001711#8
      - camera-shop-0-001872#13
  - rule: IF customer and_can_i_get_that_camera_2 THEN say yes_it_is_available_in_black-at-nikon
    support: 4
    probability: 0.6667
    alternatives:
      yeah_this_one_is_available_in-at-sony: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000141#4
      - camera-shop-0-000650#5
      - camera-shop-0-000822#9
  - rule: IF customer and_can_i_get_it_in THEN say yes_it_is_available_in_black-at-canon
    support: 2
    probability: 0.5
    alternatives:
      yes_it_is_available_in_black-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000452#7
      - camera-shop-0-000661#7
      - camera-shop-0-000709#6
  - rule: IF customer and_can_i_get_it_in, topic camera THEN say yes_it_is_available_in_black-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000709#6
      - camera-shop-0-001144#4
      - camera-shop-0-001617#3
  - rule: IF customer can_i_get_it_in_red THEN say no_it_is_not_available_in_4-at-canon
    support: 2
    probability: 0.5
    alternatives:
      no_it_is_not_available_in_4-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000497#5
      - camera-shop-0-000502#3
      - camera-shop-0-000642#9
  - rule: IF customer and_can_i_get_this_camera THEN say it_is_available_in_red-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000314#13
      - camera-shop-0-000415#10
      - camera-shop-0-000456#5
  - rule: IF customer can_i_take_long_exposure_shots_4 THEN say no_it_is_not_able_to-at-nikon
    support: 4
    probability: 0.5
    alternatives:
      no_unfortunately_this_one_is_not_19-at-nikon: 0.25
      not_really_no-at-nikon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000483#7
      - camera-shop-0-000759#2
      - camera-shop-0-001081#5
  - rule: IF customer can_the_nikon_coolpix_do_long THEN say no_unfortunately_this_one_is_not_19-at-nikon
    support: 3
    probability: 0.6
    alternatives:
      not_really_no-at-nikon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000036#3
      - camera-shop-0-000425#13
      - camera-shop-0-001226#3
  - rule: IF customer can_the_nikon_coolpix_do_long, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000036#3
      - camera-shop-0-000425#13
      - camera-shop-0-001329#14
  - rule: IF customer can_that_camera_do_bulb_exposures THEN say it_is_equipped_with_a_bulb-at-canon
    support: 3
    probability: 0.375
    alternatives:
      not_really_no-at-nikon: 0.375
      no_unfortunately_this_one_is_not_11-at-sony: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000108#9
      - camera-shop-0-000260#5
      - camera-shop-0-000558#4
  - rule: IF customer can_that_camera_do_bulb_exposures, topic huh THEN say not_really_no-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000108#9
      - camera-shop-0-000658#5
      - camera-shop-0-001477#10
  - rule: IF customer do_you_have_one_that_is_5 THEN say yes_it_is_equipped_with_many-at-sony
    support: 3
    probability: 0.4286
    alternatives:
      then_you_want_the_canon_it-at-canon: 0.2857
      then_you_want_the_sony_it_5-at-sony: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000063#29
      - camera-shop-0-000232#4
      - camera-shop-0-000360#17
  - rule: IF customer what_about_the_coolpix THEN say the_nikon_is_one_of_our-at-nikon
    support: 7
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000150#2
      - camera-shop-0-000295#8
      - camera-shop-0-000491#4
  - rule: IF customer um_is_that_camera_a_dslr THEN say it_is_a_dslr-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000503#4
      - camera-shop-0-000767#10
      - camera-shop-0-000997#6
  - rule: IF customer is_this_camera_one_of_those THEN say no_it_is_not_a_mirrorless-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      no_unfortunately_this_one_is_not_17-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000060#12
      - camera-shop-0-000424#7
      - camera-shop-0-000795#9
  - rule: IF customer is_this_camera_one_of_those, topic huh THEN say no_unfortunately_this_one_is_not_17-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001331#9
      - camera-shop-0-001874#4
  - rule: IF customer um_does_the_alpha_have_preset THEN say it_is_full_of_preset_modes-at-sony
    support: 2
    probability: 0.5
    alternatives:
      yes_it_is_full_of_preset_2-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000119#16
      - camera-shop-0-000293#6
      - camera-shop-0-000631#2
  - rule: IF customer um_does_the_alpha_have_preset, topic camera THEN say yes_it_is_full_of_preset_2-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000119#16
      - camera-shop-0-000631#2
      - camera-shop-0-000949#4
  - rule: IF customer um_does_the_sony_have_preset THEN say yeah_this_one_is_full_of-at-sony
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000568#2
      - camera-shop-0-000570#3
      - camera-shop-0-000846#7
  - rule: IF customer is_there_a_white_version_of_4 THEN say no_unfortunately_this_one_is_not_13-at-nikon
    support: 3
    probability: 0.4286
    alternatives:
      not_really_no-at-canon: 0.2857
      yeah_this_one_is_available_in_6-at-sony: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000030#6
      - camera-shop-0-000193#12
      - camera-shop-0-000478#7
  - rule: IF customer is_there_a_white_version_of_4, topic camera THEN say yeah_this_one_is_available_in_6-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000478#7
      - camera-shop-0-000950#3
      - camera-shop-0-001148#6
  - rule: IF customer and_how_heavy_is_the_nikon THEN say it_is_very_light-at-nikon
    support: 3
    probability: 0.4286
    alternatives:
      eh_thing_one_is_very_right-at-nikon: 0.2857
      yeah_this_one_is_very_light-at-nikon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000060#7
      - camera-shop-0-000163#5
      - camera-shop-0-000650#19
  - rule: IF customer how_many_autofocus_points_does_the_4 THEN say yeah_this_one_is_equipped_with-at-nikon
    support: 3
    probability: 0.375
    alternatives:
      yes_it_is_equipped_with_many-at-nikon: 0.375
      yes_it_is_equipped_with_many_3-at-nikon: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000097#1
      - camera-shop-0-000254#2
      - camera-shop-0-000379#2
  - rule: IF customer how_many_autofocus_points_does_the_4, topic huh THEN say yes_it_is_equipped_with_many-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000097#1
      - camera-shop-0-001108#3
      - camera-shop-0-001908#8
  - rule: IF customer um_how_many_autofocus_points_does_5 THEN say yes_it_is_equipped_with_many-at-nikon
    support: 3
    probability: 0.6
    alternatives:
      yeah_this_one_is_equipped_with-at-nikon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000105#2
      - camera-shop-0-000106#9
      - camera-shop-0-000155#3
  - rule: IF customer um_how_many_autofocus_points_does_6 THEN say yeah_this_one_is_equipped_with-at-sony
    support: 2
    probability: 0.5
    alternatives:
      yes_it_is_equipped_with_many-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000126#10
      - camera-shop-0-000450#2
      - camera-shop-0-000904#4
  - rule: IF customer um_how_many_autofocus_points_does_6, topic pink THEN say yes_it_is_equipped_with_many-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000126#10
      - camera-shop-0-000450#2
  - rule: IF customer how_is_the_iso_on_the_3 THEN say yes_it_is_great_at_high-at-canon
    support: 3
    probability: 0.4286
    alternatives:
      yeah_this_one_is_great_at-at-canon: 0.2857
      yes_it_is_great_at_high_2-at-canon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000059#2
      - camera-shop-0-000359#10
      - camera-shop-0-000414#6
  - rule: IF customer how_is_the_iso_on_the_3, topic camera THEN say yes_it_is_great_at_high_2-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000059#2
      - camera-shop-0-000359#10
      - camera-shop-0-001118#6
  - rule: IF customer how_is_the_iso_on_this_3 THEN say no_it_is_not_great_at-at-sony
    support: 3
    probability: 0.5
    alternatives:
      no_unfortunately_this_one_is_not_3-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000604#3
      - camera-shop-0-001195#3
      - camera-shop-0-001334#13
  - rule: IF customer how_is_the_iso_on_this_3, topic camera THEN say no_unfortunately_this_one_is_not_3-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000604#3
      - camera-shop-0-001195#3
      - camera-shop-0-001593#4
  - rule: IF customer and_how_much_is_the_nikon THEN say it_is_quite_cheap-at-nikon
    support: 8
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000136#3
      - camera-shop-0-000638#9
      - camera-shop-0-000657#3
  - rule: IF customer how_much_is_the_alpha THEN say it_is_quite_cheap-at-sony
    support: 5
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000176#12
      - camera-shop-0-000193#20
      - camera-shop-0-000300#4
  - rule: IF customer how_much_is_the_sony_alpha THEN say it_is_quite_cheap-at-sony
    support: 3
    probability: 0.5
    alternatives:
      yeah_this_one_is_quite_cheap-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000050#6
      - camera-shop-0-000378#6
      - camera-shop-0-000391#16
  - rule: IF customer is_this_one_a_dslr THEN say it_is_a_dslr-at-canon
    support: 5
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000473#14
      - camera-shop-0-000536#4
      - camera-shop-0-000802#14
  - rule: IF customer um_is_this_sony_a_dslr THEN say no_unfortunately_this_one_is_not_6-at-sony
    support: 3
    probability: 0.4286
    alternatives:
      no_it_is_not_a_dslr-at-sony: 0.2857
      not_really_no-at-sony: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000011#18
      - camera-shop-0-000249#6
      - camera-shop-0-000445#2
  - rule: IF customer um_is_this_camera_mirrorless THEN say no_it_is_not_a_mirrorless-at-canon
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000129#27
      - camera-shop-0-000361#6
      - camera-shop-0-000489#15
  - rule: IF customer um_is_this_one_mirrorless THEN say no_unfortunately_this_one_is_not_17-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000225#4
      - camera-shop-0-000373#9
      - camera-shop-0-000482#12
  - rule: IF customer um_does_the_alpha_have_bulb THEN say no_it_is_not_equipped_with_3-at-sony
    support: 4
    probability: 0.6667
    alternatives:
      not_really_no-at-sony: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000553#3
      - camera-shop-0-000659#16
      - camera-shop-0-000693#7
  - rule: IF customer um_does_this_nikon_have_artistic THEN say no_it_is_not_full_of-at-nikon
    support: 2
    probability: 0.3333
    alternatives:
      no_really_no-at-nikon: 0.3333
      no_unfortunately_this_one_is_not_5-at-nikon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000029#3
      - camera-shop-0-000121#7
      - camera-shop-0-000210#9
  - rule: IF customer um_is_the_eos_full_frame THEN say it_is_a_full_frame_camera-at-canon
    support: 3
    probability: 0.6
    alternatives:
      yeah_this_one_is_a_full_2-at-canon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000228#2
      - camera-shop-0-000520#17
      - camera-shop-0-000694#3
  - rule: IF customer um_is_the_eos_expensive THEN say it_is_on_the_expensive_side-at-canon
    support: 4
    probability: 0.6667
    alternatives:
      yeah_this_one_is_on_the-at-canon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000011#21
      - camera-shop-0-000351#4
      - camera-shop-0-000679#12
  - rule: IF customer is_the_alpha_cheap THEN say it_is_quite_cheap-at-sony
    support: 3
    probability: 0.6
    alternatives:
      yeah_this_one_is_quite_cheap-at-sony: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000247#4
      - camera-shop-0-000844#2
      - camera-shop-0-000897#2
  - rule: IF customer um_does_the_sony_have_full THEN say it_is_fully_manual_if_you-at-sony
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000008#2
      - camera-shop-0-000231#9
      - camera-shop-0-000386#10
  - rule: IF customer does_the_sony_alpha_have_full THEN say it_is_fully_manual_if_you-at-sony
    support: 3
    probability: 0.375
    alternatives:
      yes_it_is_fully_manual_if-at-sony: 0.375
      yeah_this_one_is_fully_manual-at-sony: 0.25
    source: compiled
    evidence:
      - camera-shop-0-000017#6
      - camera-shop-0-000110#4
      - camera-shop-0-000278#10
  - rule: IF customer does_the_sony_alpha_have_full, topic camera THEN say yes_it_is_fully_manual_if-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001239#4
      - camera-shop-0-001839#5
      - camera-shop-0-001960#2
  - rule: IF customer does_the_sony_alpha_have_full, topic huh THEN say yeah_this_one_is_fully_manual-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000017#6
      - camera-shop-0-000688#5
      - camera-shop-0-001221#4
  - rule: IF customer does_that_one_come_in_different THEN say not_really_no-at-canon
    support: 3
    probability: 0.6
    alternatives:
      it_is_available_in_lots_of-at-nikon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000437#5
      - camera-shop-0-000906#6
      - camera-shop-0-001006#5
  - rule: IF customer um_does_this_camera_come_in_3 THEN say it_is_available_in_pink-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000012#17
      - camera-shop-0-000518#3
      - camera-shop-0-000584#10
  - rule: IF customer does_this_camera_come_in_black THEN say yeah_this_one_is_available_in-at-nikon
    support: 3
    probability: 0.5
    alternatives:
      yes_it_is_available_in_black-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000052#10
      - camera-shop-0-000271#8
      - camera-shop-0-000279#15
  - rule: IF customer um_does_that_camera_come_in_3 THEN say yeah_this_one_is_available_in-at-sony
    support: 2
    probability: 0.5
    alternatives:
      yes_it_is_available_in_black-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000535#11
      - camera-shop-0-000874#8
      - camera-shop-0-001326#8
  - rule: IF customer and_can_the_canon_do_beauty THEN say not_really_no-at-canon
    support: 3
    probability: 0.4286
    alternatives:
      no_it_is_not_equipped_with-at-canon: 0.2857
      no_unfortunately_this_one_is_not_4-at-canon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000033#3
      - camera-shop-0-000369#3
      - camera-shop-0-000374#3
  - rule: IF customer can_this_nikon_do_beauty_retouching THEN say yeah_this_one_is_equipped_with_2-at-nikon
    support: 3
    probability: 0.6
    alternatives:
      it_is_equipped_with_glamour_retouch-at-nikon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000475#4
      - camera-shop-0-000770#2
      - camera-shop-0-001279#4
  - rule: IF customer does_the_eos_have_retouch_effects THEN say no_it_is_not_equipped_with-at-canon
    support: 3
    probability: 0.6
    alternatives:
      no_unfortunately_this_one_is_not_4-at-canon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000867#4
      - camera-shop-0-001372#8
      - camera-shop-0-001511#4
  - rule: IF customer does_the_eos_have_retouch_effects, topic camera THEN say no_unfortunately_this_one_is_not_4-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000867#4
      - camera-shop-0-001511#4
      - camera-shop-0-001577#11
  - rule: IF customer does_the_coolpix_have_retouch_effects THEN say it_is_equipped_with_glamour_retouch-at-nikon
    support: 4
    probability: 0.5714
    alternatives:
      yes_it_is_equipped_with_glamour-at-nikon: 0.4286
    source: compiled
    evidence:
      - camera-shop-0-000138#3
      - camera-shop-0-000276#3
      - camera-shop-0-000587#6
  - rule: IF customer can_i_get_the_canon_in THEN say not_really_no-at-canon
    support: 2
    probability: 0.5
    alternatives:
      yes_it_is_available_in_black-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000262#7
      - camera-shop-0-000364#3
      - camera-shop-0-000482#15
  - rule: IF customer and_can_i_get_this_sony THEN say no_unfortunately_this_one_is_not_14-at-sony
    support: 3
    probability: 0.5
    alternatives:
      yes_it_is_available_in_black-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000184#8
      - camera-shop-0-000295#3
      - camera-shop-0-000441#2
  - rule: IF customer and_can_i_get_this_sony, topic camera THEN say yes_it_is_available_in_black-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000811#14
      - camera-shop-0-001693#20
      - camera-shop-0-001881#7
  - rule: IF customer um_can_the_canon_eos_do THEN say yes_it_is_able_to_do-at-canon
    support: 4
    probability: 0.5714
    alternatives:
      yeah_this_one_is_able_to-at-canon: 0.4286
    source: compiled
    evidence:
      - camera-shop-0-000012#12
      - camera-shop-0-000237#2
      - camera-shop-0-000332#3
  - rule: IF customer can_the_sony_do_long_exposure THEN say yes_it_is_able_to_do-at-sony
    support: 4
    probability: 0.6667
    alternatives:
      yes_it_is_able_to_do_2-at-sony: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000263#1
      - camera-shop-0-000953#7
      - camera-shop-0-000993#25
  - rule: IF customer can_the_sony_do_long_exposure, topic pink THEN say yes_it_is_able_to_do_2-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000953#7
      - camera-shop-0-001916#2
  - rule: IF customer your_sony THEN say thanks_for_stopping_by-at-sony
    support: 2
    probability: 0.5
    alternatives:
      this_is_the_sony_it_is-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000068#4
      - camera-shop-0-000224#4
      - camera-shop-0-000230#5
  - rule: IF customer your_sony, topic pink THEN say this_is_the_sony_it_is-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000230#5
      - camera-shop-0-000533#3
      - camera-shop-0-001087#3
  - rule: IF customer well_me_about_the THEN say the_sony_is_one_of_our-at-sony
    support: 2
    probability: 0.5
    alternatives:
      this_is_the_sony_it_is-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000015#5
      - camera-shop-0-000238#3
      - camera-shop-0-000313#6
  - rule: IF customer tell_me_but_the_coolpix THEN say let_me_introduce_the_nikon-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000002#10
      - camera-shop-0-000170#2
      - camera-shop-0-000648#4
  - rule: IF customer um_does_this_camera_come_in_4 THEN say not_really_no-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000640#3
      - camera-shop-0-000808#6
      - camera-shop-0-001139#5
  - rule: IF customer than_you THEN say thank_you_for_coming-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000595#17
      - camera-shop-0-001307#12
      - camera-shop-0-001376#12
  - rule: IF customer does_this_sony_weigh_a_lot THEN say not_really_no-at-sony
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000194#3
      - camera-shop-0-000833#2
      - camera-shop-0-001493#11
  - rule: IF customer and_how_heavy_is_that_camera THEN say not_really_no-at-canon
    support: 2
    probability: 0.5
    alternatives:
      yes_it_is_very_light_which-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000302#10
      - camera-shop-0-000479#6
      - camera-shop-0-000908#3
  - rule: IF customer and_how_good_is_the_autofocus_6 THEN say yes_it_is_equipped_with_many-at-nikon
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000108#10
      - camera-shop-0-000168#4
      - camera-shop-0-000524#3
  - rule: IF customer how_is_the_iso_on_the_4 THEN say yes_it_is_great_at_high-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000174#5
      - camera-shop-0-000471#13
      - camera-shop-0-000767#4
  - rule: IF customer um_how_is_the_iso_on_4 THEN say no_it_is_not_great_at-at-nikon
    support: 3
    probability: 0.6
    alternatives:
      no_unfortunately_this_one_is_not_3-at-nikon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000781#5
      - camera-shop-0-000888#5
      - camera-shop-0-001341#5
  - rule: IF customer um_how_is_the_iso_on_5 THEN say yes_it_is_great_at_high_4-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000065#7
      - camera-shop-0-000145#7
      - camera-shop-0-000362#13
  - rule: IF customer how_much_is_the_canon_eos THEN say no_unfortunately_this_one_is_not_21-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000383#4
      - camera-shop-0-000511#3
      - camera-shop-0-000931#3
  - rule: IF customer and_how_much_is_the_canon THEN say no_unfortunately_this_one_is_not_21-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000583#2
      - camera-shop-0-000966#4
      - camera-shop-0-001473#11
  - rule: IF customer and_how_much_is_that_one THEN say not_really_no-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000165#3
      - camera-shop-0-000506#12
      - camera-shop-0-000528#3
  - rule: IF customer how_much_is_this_nikon THEN say it_is_quite_cheap-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000245#2
      - camera-shop-0-000462#4
      - camera-shop-0-000675#7
  - rule: IF customer is_this_nikon_pricey THEN say not_really_no-at-nikon
    support: 4
    probability: 0.5714
    alternatives:
      no_unfortunately_this_one_is_not_12-at-nikon: 0.4286
    source: compiled
    evidence:
      - camera-shop-0-000053#8
      - camera-shop-0-000703#4
      - camera-shop-0-000785#1
  - rule: IF customer is_the_coolpix_pricey THEN say no_it_is_not_on_the-at-nikon
    support: 3
    probability: 0.4286
    alternatives:
      no_unfortunately_this_one_is_not_12-at-nikon: 0.2857
      not_really_no-at-nikon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000057#3
      - camera-shop-0-000210#7
      - camera-shop-0-000273#4
  - rule: IF customer is_the_canon_a_point_and THEN say no_unfortunately_this_one_is_not-at-canon
    support: 2
    probability: 0.5
    alternatives:
      not_really_no-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-001165#5
      - camera-shop-0-001174#2
      - camera-shop-0-001183#8
  - rule: IF customer is_this_nikon_a_dslr THEN say not_really_no-at-nikon
    support: 3
    probability: 0.6
    alternatives:
      no_unfortunately_this_one_is_not_6-at-nikon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000245#3
      - camera-shop-0-000752#8
      - camera-shop-0-001097#3
  - rule: IF customer and_is_that_camera_one_of THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000005#7
      - camera-shop-0-000708#6
      - camera-shop-0-000793#16
  - rule: IF customer and_is_this_one_one_of THEN say no_unfortunately_this_one_is_not_17-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000158#3
      - camera-shop-0-000686#9
      - camera-shop-0-001158#10
  - rule: IF customer is_the_alpha_one_of_those THEN say yes_it_is_a_mirrorless_camera-at-sony
    support: 4
    probability: 0.6667
    alternatives:
      yeah_this_one_is_a_mirrorless-at-sony: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000956#5
      - camera-shop-0-001153#8
      - camera-shop-0-001311#3
  - rule: IF customer is_the_alpha_one_of_those, topic buy THEN say yeah_this_one_is_a_mirrorless-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000956#5
      - camera-shop-0-001491#4
  - rule: IF customer um_is_this_sony_cheap THEN say it_is_quite_cheap-at-sony
    support: 2
    probability: 0.3333
    alternatives:
      it_is_quite_cheap_which_is-at-sony: 0.3333
      yeah_this_one_is_quite_cheap-at-sony: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000365#12
      - camera-shop-0-000484#3
      - camera-shop-0-000543#7
  - rule: IF customer is_this_nikon_light THEN say it_is_very_light-at-nikon
    support: 2
    probability: 0.3333
    alternatives:
      yeah_this_one_is_very_light-at-nikon: 0.3333
      yes_it_is_very_light_which_2-at-nikon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000038#2
      - camera-shop-0-000520#11
      - camera-shop-0-000575#9
  - rule: IF customer and_does_the_nikon_coolpix_have THEN say no_it_is_not_great_at-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      no_unfortunately_this_one_is_not_3-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000260#3
      - camera-shop-0-000406#11
      - camera-shop-0-000539#2
  - rule: IF customer and_does_the_nikon_coolpix_have, topic camera THEN say no_unfortunately_this_one_is_not_3-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000260#3
      - camera-shop-0-000406#11
      - camera-shop-0-000539#2
  - rule: IF customer and_does_the_alpha_have_high THEN say no_unfortunately_this_one_is_not_3-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000362#2
      - camera-shop-0-000633#2
      - camera-shop-0-000790#2
  - rule: IF customer does_the_canon_eos_have_artistic THEN say no_it_is_not_full_of-at-canon
    support: 2
    probability: 0.5
    alternatives:
      not_really_no-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000197#7
      - camera-shop-0-000783#3
      - camera-shop-0-000886#7
  - rule: IF customer um_does_the_eos_have_artistic THEN say no_unfortunately_this_one_is_not_5-at-canon
    support: 2
    probability: 0.5
    alternatives:
      not_really_no-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000297#10
      - camera-shop-0-000933#8
      - camera-shop-0-001252#7
  - rule: IF customer and_are_there_scene_modes_on_4 THEN say no_it_is_not_full_of_2-at-canon
    support: 3
    probability: 0.5
    alternatives:
      not_really_no-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000024#12
      - camera-shop-0-000129#23
      - camera-shop-0-000601#7
  - rule: IF customer and_are_there_scene_modes_on_4, topic camera THEN say not_really_no-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001082#2
      - camera-shop-0-001427#6
      - camera-shop-0-001877#13
  - rule: IF customer are_there_scene_modes_on_this_3 THEN say it_is_full_of_preset_modes-at-sony
    support: 2
    probability: 0.5
    alternatives:
      yeah_this_one_is_full_of-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000152#2
      - camera-shop-0-000347#5
      - camera-shop-0-000641#2
  - rule: IF customer are_there_scene_modes_on_this_4 THEN say it_is_full_of_preset_modes-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000099#4
      - camera-shop-0-000120#3
      - camera-shop-0-000274#3
  - rule: IF customer and_are_there_art_filters_on_4 THEN say no_unfortunately_this_one_is_not_5-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000488#2
      - camera-shop-0-001498#5
      - camera-shop-0-001692#4
  - rule: IF customer is_the_canon_eos_a_dslr THEN say it_is_a_dslr-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000755#3
      - camera-shop-0-000806#5
      - camera-shop-0-000866#10
  - rule: IF customer is_the_alpha_mirrorless THEN say yes_it_is_a_mirrorless_camera-at-sony
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000536#7
      - camera-shop-0-001031#2
      - camera-shop-0-001109#11
  - rule: IF customer does_the_canon_have_a_full THEN say yeah_this_one_is_a_full_2-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000019#8
      - camera-shop-0-000051#3
      - camera-shop-0-000614#5
  - rule: IF customer does_the_canon_eos_have_a THEN say it_is_a_full_frame_camera-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000348#3
      - camera-shop-0-000405#8
      - camera-shop-0-000629#9
  - rule: IF customer um_does_this_sony_have_full THEN say it_is_fully_manual_if_you-at-sony
    support: 2
    probability: 0.5
    alternatives:
      yeah_this_one_is_fully_manual-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000236#3
      - camera-shop-0-000391#11
      - camera-shop-0-000546#7
  - rule: IF customer um_does_this_sony_have_full, topic huh THEN say yeah_this_one_is_fully_manual-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000391#11
      - camera-shop-0-001055#2
  - rule: IF customer does_the_coolpix_have_full_manual THEN say no_unfortunately_this_one_is_not_10-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000567#8
      - camera-shop-0-000968#6
      - camera-shop-0-001153#3
  - rule: IF customer um_does_this_camera_come_in_5 THEN say it_is_available_in_lots_of-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      not_really_no-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000008#8
      - camera-shop-0-000406#8
      - camera-shop-0-000537#8
  - rule: IF customer um_does_that_camera_come_in_4 THEN say it_is_available_in_lots_of-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      no_unfortunately_this_one_is_not_9-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000190#10
      - camera-shop-0-000998#9
      - camera-shop-0-001048#13
  - rule: IF customer and_what_colors_does_the_canon THEN say no_unfortunately_this_one_is_not_9-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000288#3
      - camera-shop-0-000960#3
      - camera-shop-0-001032#3
  - rule: IF customer and_what_colors_does_this_camera THEN say it_is_available_in_lots_of-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001048#11
      - camera-shop-0-001082#11
      - camera-shop-0-001230#3
  - rule: IF customer does_this_one_come_in_pink THEN say no_it_is_not_available_in_2-at-sony
    support: 2
    probability: 0.5
    alternatives:
      no_unfortunately_this_one_is_not_18-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000291#18
      - camera-shop-0-000297#13
      - camera-shop-0-000496#10
  - rule: IF customer does_this_come_in_pink THEN say not_really_no-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000279#13
      - camera-shop-0-000442#8
      - camera-shop-0-000468#8
  - rule: IF customer um_does_this_camera_come_in_6 THEN say it_is_available_in_white-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000572#5
      - camera-shop-0-000882#5
      - camera-shop-0-001060#16
  - rule: IF customer um_does_the_nikon_have_retouch THEN say it_is_equipped_with_glamour_retouch-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000199#3
      - camera-shop-0-000589#2
      - camera-shop-0-001070#13
  - rule: IF customer does_this_sony_have_retouch_effects THEN say no_it_is_not_equipped_with-at-sony
    support: 2
    probability: 0.5
    alternatives:
      not_really_no-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000059#3
      - camera-shop-0-000182#18
      - camera-shop-0-000870#2
  - rule: IF customer does_this_sony_have_retouch_effects, topic camera THEN say not_really_no-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000059#3
      - camera-shop-0-000182#18
      - camera-shop-0-000870#2
  - rule: IF customer can_i_get_the_alpha_in THEN say no_it_is_not_available_in_4-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000112#19
      - camera-shop-0-000221#2
      - camera-shop-0-000668#4
  - rule: IF customer can_i_take_long_exposure_shots_5 THEN say yes_it_is_able_to_do-at-canon
    support: 3
    probability: 0.6
    alternatives:
      yes_it_is_able_to_do_2-at-canon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000548#3
      - camera-shop-0-000677#2
      - camera-shop-0-000977#3
  - rule: IF customer can_i_take_long_exposure_shots_5, topic think THEN say yes_it_is_able_to_do_2-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001349#10
      - camera-shop-0-001373#12
  - rule: IF customer can_the_alpha_do_long_exposure THEN say yes_it_is_able_to_do-at-sony
    support: 3
    probability: 0.6
    alternatives:
      yes_it_is_able_to_do_5-at-sony: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000205#5
      - camera-shop-0-000359#13
      - camera-shop-0-000497#7
  - rule: IF customer can_the_coolpix_do_long_exposure THEN say no_unfortunately_this_one_is_not_19-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      not_really_no-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000073#3
      - camera-shop-0-000797#13
      - camera-shop-0-000926#9
  - rule: IF customer can_the_coolpix_do_long_exposure, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001180#3
      - camera-shop-0-001958#6
  - rule: IF customer can_this_nikon_do_long_exposure THEN say no_it_is_not_able_to-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      no_unfortunately_this_one_is_not_19-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000147#8
      - camera-shop-0-000834#5
      - camera-shop-0-001219#3
  - rule: IF customer can_this_nikon_do_long_exposure, topic camera THEN say no_unfortunately_this_one_is_not_19-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000147#8
      - camera-shop-0-000834#5
  - rule: IF customer can_the_nikon_do_bulb_exposures THEN say not_really_no-at-nikon
    support: 3
    probability: 0.6
    alternatives:
      no_it_is_not_equipped_with_3-at-nikon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000144#6
      - camera-shop-0-000498#7
      - camera-shop-0-000882#11
  - rule: IF customer do_you_have_one_that_is_6 THEN say then_you_want_the_nikon_it_2-at-nikon
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000113#17
      - camera-shop-0-000206#5
      - camera-shop-0-000464#7
  - rule: IF customer can_you_tell_me_the_nikon THEN say the_nikon_is_one_of_our-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000765#3
      - camera-shop-0-001059#3
      - camera-shop-0-001119#6
  - rule: IF customer tell_be_about_the_canon THEN say the_canon_is_one_of_our-at-canon
    support: 2
    probability: 0.5
    alternatives:
      this_is_the_nikon_it_is-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000739#4
      - camera-shop-0-000892#3
      - camera-shop-0-001045#5
  - rule: IF customer tell_be_about_the_canon, topic camera THEN say this_is_the_nikon_it_is-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000892#3
      - camera-shop-0-001207#3
  - rule: IF customer does_the_sony_have_high_iso THEN say no_unfortunately_this_one_is_not_3-at-sony
    support: 4
    probability: 0.6667
    alternatives:
      no_it_is_not_great_at-at-sony: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000221#3
      - camera-shop-0-000238#7
      - camera-shop-0-001115#5
  - rule: IF customer is_that_one_all_frame THEN say it_is_a_full_frame_camera-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000025#2
      - camera-shop-0-000452#9
      - camera-shop-0-000817#3
  - rule: IF customer her THEN say hi_are_you_looking_for_anything-at-middle
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000094#1
      - camera-shop-0-000352#1
      - camera-shop-0-000650#7
  - rule: IF customer as_there_something_quite_heavy_instead THEN say the_canon_is_the_one_that_2-at-canon
    support: 3
    probability: 0.6
    alternatives:
      then_you_want_the_canon_it_2-at-canon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000012#5
      - camera-shop-0-000785#7
      - camera-shop-0-000812#11
  - rule: IF customer is_there_something_full_of_artistic THEN say the_sony_is_the_one_that_2-at-sony
    support: 2
    probability: 0.5
    alternatives:
      then_you_want_the_sony_it_3-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000400#5
      - camera-shop-0-000464#6
      - camera-shop-0-000901#7
  - rule: IF customer is_there_something_full_of_preset THEN say then_you_want_the_nikon_it-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000060#4
      - camera-shop-0-000554#5
      - camera-shop-0-000572#13
  - rule: IF customer is_there_something_mirrorless_camera_instead THEN say the_sony_is_the_one_that_3-at-sony
    support: 2
    probability: 0.5
    alternatives:
      then_you_want_the_sony_it-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000024#6
      - camera-shop-0-000063#11
      - camera-shop-0-000588#6
  - rule: IF customer is_there_something_available_in_black THEN say then_you_want_the_nikon_it-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000361#4
      - camera-shop-0-000425#10
      - camera-shop-0-000853#10
  - rule: IF customer is_there_something_great_at_high THEN say then_you_want_the_canon_it_4-at-canon
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000170#9
      - camera-shop-0-000703#3
      - camera-shop-0-000707#6
  - rule: IF customer and_is_a_silver_one THEN say it_is_available_in_silver-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      welcome_how_can_i_help-at-middle: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000584#1
      - camera-shop-0-001088#11
      - camera-shop-0-001295#1
  - rule: IF customer and_is_a_silver_one, topic camera THEN say welcome_how_can_i_help-at-middle
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000584#1
      - camera-shop-0-001295#1
  - rule: IF customer um_is_this_sony_heavy THEN say no_it_is_not_quite_heavy-at-sony
    support: 2
    probability: 0.5
    alternatives:
      no_unfortunately_this_one_is_not_8-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000403#7
      - camera-shop-0-000672#5
      - camera-shop-0-000699#2
  - rule: IF customer how_many_autofocus_points_does_this_3 THEN say yes_it_is_equipped_with_many-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000001#4
      - camera-shop-0-000194#2
      - camera-shop-0-001095#5
  - rule: IF customer um_how_is_the_iso_on_6 THEN say no_it_is_not_great_at-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      not_really_no-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000075#4
      - camera-shop-0-000158#6
      - camera-shop-0-000321#2
  - rule: IF customer um_how_is_the_iso_on_6, topic huh THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000158#6
      - camera-shop-0-000665#3
      - camera-shop-0-001479#14
  - rule: IF customer um_is_the_sony_alpha_a THEN say no_unfortunately_this_one_is_not-at-sony
    support: 3
    probability: 0.6
    alternatives:
      not_really_no-at-sony: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000126#8
      - camera-shop-0-000558#15
      - camera-shop-0-000562#6
  - rule: IF customer and_is_this_canon_a_proper THEN say it_is_a_dslr-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000368#4
      - camera-shop-0-000508#3
      - camera-shop-0-001340#5
  - rule: IF customer is_this_sony_expensive THEN say not_really_no-at-sony
    support: 3
    probability: 0.6
    alternatives:
      no_it_is_not_on_the-at-sony: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000067#4
      - camera-shop-0-000835#2
      - camera-shop-0-001175#4
  - rule: IF customer is_this_sony_expensive, topic huh THEN say no_it_is_not_on_the-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000835#2
      - camera-shop-0-001175#4
      - camera-shop-0-001463#2
  - rule: IF customer is_this_nikon_expensive THEN say not_really_no-at-nikon
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000581#7
      - camera-shop-0-001022#1
      - camera-shop-0-001060#15
  - rule: IF customer is_the_nikon_coolpix_light THEN say it_is_very_light-at-nikon
    support: 5
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000068#6
      - camera-shop-0-000282#3
      - camera-shop-0-001199#9
  - rule: IF customer is_it_mirrorless THEN say yeah_this_one_is_a_mirrorless-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000108#5
      - camera-shop-0-000169#6
      - camera-shop-0-001303#3
  - rule: IF customer um_is_this_nikon_cheap THEN say it_is_quite_cheap-at-nikon
    support: 3
    probability: 0.6
    alternatives:
      yeah_this_one_is_quite_cheap-at-nikon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000581#8
      - camera-shop-0-000628#4
      - camera-shop-0-000709#9
  - rule: IF customer um_does_this_canon_have_artistic THEN say no_it_is_not_full_of-at-canon
    support: 3
    probability: 0.4286
    alternatives:
      no_unfortunately_this_one_is_not_5-at-canon: 0.2857
      not_really_no-at-canon: 0.2857
    source: compiled
    evidence:
      - camera-shop-0-000341#5
      - camera-shop-0-000408#6
      - camera-shop-0-000624#2
  - rule: IF customer um_does_the_nikon_have_preset THEN say it_is_full_of_preset_modes-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000010#10
      - camera-shop-0-000355#3
      - camera-shop-0-000856#3
  - rule: IF customer does_this_canon_have_preset_modes THEN say no_unfortunately_this_one_is_not_7-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000380#2
      - camera-shop-0-000695#3
      - camera-shop-0-001188#6
  - rule: IF customer are_there_art_filters_on_the_2 THEN say no_unfortunately_this_one_is_not_5-at-canon
    support: 3
    probability: 0.5
    alternatives:
      not_really_no-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000603#5
      - camera-shop-0-000621#15
      - camera-shop-0-001487#4
  - rule: IF customer is_the_coolpix_full_frame THEN say no_unfortunately_this_one_is_not_2-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000162#4
      - camera-shop-0-000607#3
      - camera-shop-0-000651#9
  - rule: IF customer does_this_sony_come_in_different THEN say not_really_no-at-sony
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000238#8
      - camera-shop-0-000450#4
      - camera-shop-0-000681#8
  - rule: IF customer and_what_colors_does_the_nikon THEN say it_is_available_in_lots_of-at-nikon
    support: 3
    probability: 0.6
    alternatives:
      yeah_this_one_is_available_in_4-at-nikon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000036#1
      - camera-shop-0-000680#10
      - camera-shop-0-001447#17
  - rule: IF customer um_does_this_sony_come_in THEN say no_unfortunately_this_one_is_not_14-at-sony
    support: 2
    probability: 0.3333
    alternatives:
      not_really_no-at-sony: 0.3333
      yes_it_is_available_in_black-at-sony: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000860#6
      - camera-shop-0-001278#6
      - camera-shop-0-001357#4
  - rule: IF customer um_does_this_sony_come_in, topic camera THEN say yes_it_is_available_in_black-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001278#6
      - camera-shop-0-001393#4
  - rule: IF customer um_does_that_one_come_in_3 THEN say it_is_available_in_pink-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      not_really_no-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000146#13
      - camera-shop-0-000359#11
      - camera-shop-0-000385#4
  - rule: IF customer um_does_this_one_come_in_2 THEN say yes_it_is_available_in_black-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000088#10
      - camera-shop-0-000311#6
      - camera-shop-0-000386#13
  - rule: IF customer does_this_come_in_black THEN say yes_it_is_available_in_black-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000819#4
      - camera-shop-0-000979#6
      - camera-shop-0-001004#7
  - rule: IF customer and_can_the_coolpix_do_beauty THEN say it_is_equipped_with_glamour_retouch-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000403#14
      - camera-shop-0-000467#3
      - camera-shop-0-000482#5
  - rule: IF customer can_this_canon_do_beauty_retouching THEN say no_unfortunately_this_one_is_not_4-at-canon
    support: 2
    probability: 0.5
    alternatives:
      not_really_no-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000250#4
      - camera-shop-0-000279#5
      - camera-shop-0-001369#7
  - rule: IF customer can_the_sony_do_beauty_retouching THEN say not_really_no-at-sony
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000191#3
      - camera-shop-0-000584#2
      - camera-shop-0-000928#4
  - rule: IF customer and_can_the_alpha_do_beauty THEN say no_unfortunately_this_one_is_not_4-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000248#2
      - camera-shop-0-000250#2
      - camera-shop-0-000554#3
  - rule: IF customer does_the_sony_alpha_have_retouch THEN say no_unfortunately_this_one_is_not_4-at-sony
    support: 2
    probability: 0.5
    alternatives:
      not_really_no-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000034#2
      - camera-shop-0-000511#15
      - camera-shop-0-000579#3
  - rule: IF customer does_the_sony_alpha_have_retouch, topic camera THEN say not_really_no-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000579#3
      - camera-shop-0-000781#2
      - camera-shop-0-001183#3
  - rule: IF customer does_the_canon_eos_have_retouch THEN say no_unfortunately_this_one_is_not_4-at-canon
    support: 3
    probability: 0.6
    alternatives:
      not_really_no-at-canon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000297#11
      - camera-shop-0-000639#7
      - camera-shop-0-000860#7
  - rule: IF customer does_this_nikon_have_retouch_effects THEN say yeah_this_one_is_equipped_with_2-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      yes_it_is_equipped_with_glamour_2-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000395#4
      - camera-shop-0-000980#3
      - camera-shop-0-001596#9
  - rule: IF customer does_this_nikon_have_retouch_effects, topic camera THEN say yes_it_is_equipped_with_glamour_2-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000980#3
      - camera-shop-0-001596#9
      - camera-shop-0-001869#3
  - rule: IF customer and_does_this_one_have_iso THEN say not_really_no-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000041#9
      - camera-shop-0-000495#6
      - camera-shop-0-000514#11
  - rule: IF customer can_i_get_the_eos_in THEN say no_it_is_not_available_in-at-canon
    support: 2
    probability: 0.5
    alternatives:
      no_unfortunately_this_one_is_not_14-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000021#5
      - camera-shop-0-000080#8
      - camera-shop-0-000083#10
  - rule: IF customer can_i_get_the_coolpix_in THEN say yes_it_is_available_in_purple-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000512#3
      - camera-shop-0-000627#3
      - camera-shop-0-000783#7
  - rule: IF customer and_can_i_get_that_camera_3 THEN say no_it_is_not_available_in_4-at-sony
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000032#14
      - camera-shop-0-000176#13
      - camera-shop-0-000182#11
  - rule: IF customer and_can_i_get_it_in_2 THEN say not_really_no-at-canon
    support: 2
    probability: 0.5
    alternatives:
      yes_it_is_available_in_purple-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000119#19
      - camera-shop-0-001151#5
      - camera-shop-0-001246#4
  - rule: IF customer and_can_i_get_this_one THEN say yeah_this_one_is_available_in_3-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000327#2
      - camera-shop-0-000360#21
      - camera-shop-0-001537#20
  - rule: IF customer and_can_i_take_long_exposure_5 THEN say yes_it_is_able_to_do_4-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000005#3
      - camera-shop-0-000557#3
      - camera-shop-0-001507#9
  - rule: IF customer and_can_the_alpha_do_bulb THEN say not_really_no-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000299#3
      - camera-shop-0-001089#3
      - camera-shop-0-001378#18
  - rule: IF customer um_can_the_eos_do_long THEN say yes_it_is_able_to_do_4-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000032#4
      - camera-shop-0-000093#5
      - camera-shop-0-000219#5
  - rule: IF customer do_you_have_one_that_is_7 THEN say then_you_want_the_sony_it_4-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000298#3
      - camera-shop-0-000604#6
      - camera-shop-0-001153#4
  - rule: IF customer do_you_have_one_that_is_8 THEN say then_you_want_the_sony_it_2-at-sony
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000182#6
      - camera-shop-0-000308#9
      - camera-shop-0-000535#10
  - rule: IF customer do_you_have_one_that_is_9 THEN say the_nikon_is_the_one_that-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      the_sony_is_the_one_that_4-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000184#9
      - camera-shop-0-000363#16
      - camera-shop-0-001006#10
  - rule: IF customer do_you_have_one_that_is_9, topic huh THEN say the_sony_is_the_one_that_4-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000184#9
      - camera-shop-0-000363#16
      - camera-shop-0-001654#3
  - rule: IF customer i_an_to_buy_the_canon THEN say excellent_choice_let_s_go_to-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000989#6
      - camera-shop-0-001232#5
      - camera-shop-0-001458#8
  - rule: IF customer think_you THEN say thank_you_for_coming-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000340#8
      - camera-shop-0-000560#12
      - camera-shop-0-000991#3
  - rule: IF customer um_does_this_nikon_have_preset THEN say it_is_full_of_preset_modes-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      yeah_this_one_is_full_of-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000210#6
      - camera-shop-0-001037#2
      - camera-shop-0-001159#12
  - rule: IF customer okay_thanks_more_them_information THEN say great_thanks_for_your_time_have-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000070#6
      - camera-shop-0-000193#21
      - camera-shop-0-000238#11
  - rule: IF customer that_you THEN say great_thanks_for_your_time_have-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000226#7
      - camera-shop-0-000359#15
      - camera-shop-0-000535#13
  - rule: IF customer thank_you_much THEN say great_thanks_for_your_time_have-at-canon
    support: 2
    probability: 0.5
    alternatives:
      have_a_nice_day-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000622#10
      - camera-shop-0-001495#14
      - camera-shop-0-001748#7
  - rule: IF customer photos THEN say welcome_how_can_i_help-at-middle
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000111#5
      - camera-shop-0-000394#1
      - camera-shop-0-000605#1
  - rule: IF customer is_there_something_full_frame_camera THEN say then_you_want_the_canon_it_3-at-canon
    support: 4
    probability: 0.6667
    alternatives:
      the_canon_is_the_one_that-at-canon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000518#6
      - camera-shop-0-000687#3
      - camera-shop-0-000723#7
  - rule: IF customer is_there_something_available_in_silver THEN say the_nikon_is_the_one_that-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000203#12
      - camera-shop-0-000878#7
      - camera-shop-0-001174#11
  - rule: IF customer is_there_something_available_in_lots THEN say the_nikon_is_the_one_that-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      then_you_want_the_nikon_it_2-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000291#23
      - camera-shop-0-000603#8
      - camera-shop-0-000946#4
  - rule: IF customer and_is_there_a_white_version_2 THEN say no_unfortunately_this_one_is_not_13-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000108#15
      - camera-shop-0-000581#14
      - camera-shop-0-001070#16
  - rule: IF customer and_how_heavy_is_the_sony THEN say it_is_very_light-at-sony
    support: 2
    probability: 0.5
    alternatives:
      yes_it_is_very_light_which_2-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000023#8
      - camera-shop-0-000217#7
      - camera-shop-0-000223#8
  - rule: IF customer and_how_heavy_is_the_sony, topic camera THEN say yes_it_is_very_light_which_2-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000023#8
      - camera-shop-0-000217#7
      - camera-shop-0-000806#4
  - rule: IF customer and_how_much_is_the_coolpix THEN say yeah_this_one_is_quite_cheap-at-nikon
    support: 3
    probability: 0.6
    alternatives:
      it_is_quite_cheap-at-nikon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000083#16
      - camera-shop-0-000405#11
      - camera-shop-0-000525#20
  - rule: IF customer um_is_that_one_a_dslr THEN say no_it_is_not_a_dslr-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000781#7
      - camera-shop-0-001154#5
      - camera-shop-0-001524#12
  - rule: IF customer and_is_the_canon_eos_a THEN say yeah_this_one_is_a_dslr-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000444#4
      - camera-shop-0-000942#5
      - camera-shop-0-000962#4
  - rule: IF customer and_is_this_sony_a_proper THEN say not_really_no-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001087#4
      - camera-shop-0-001277#10
      - camera-shop-0-001380#3
  - rule: IF customer um_is_the_sony_mirrorless THEN say yes_it_is_a_mirrorless_camera-at-sony
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000771#6
      - camera-shop-0-001115#10
      - camera-shop-0-001191#7
  - rule: IF customer is_the_canon_cheap THEN say not_really_no-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000457#2
      - camera-shop-0-000826#4
      - camera-shop-0-000862#5
  - rule: IF customer um_does_it_have_bulb_mode THEN say not_really_no-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000360#12
      - camera-shop-0-000487#13
      - camera-shop-0-000679#9
  - rule: IF customer um_does_this_sony_have_artistic THEN say yeah_this_one_is_full_of_3-at-sony
    support: 2
    probability: 0.5
    alternatives:
      yes_it_is_full_of_artistic_3-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000302#13
      - camera-shop-0-000363#3
      - camera-shop-0-000581#3
  - rule: IF customer um_does_this_sony_have_artistic, topic camera THEN say yes_it_is_full_of_artistic_3-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000302#13
      - camera-shop-0-000363#3
      - camera-shop-0-000581#3
  - rule: IF customer does_the_canon_have_artistic_modes THEN say not_really_no-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000306#4
      - camera-shop-0-000502#2
      - camera-shop-0-000699#4
  - rule: IF customer and_are_there_scene_modes_on_5 THEN say no_it_is_not_full_of_2-at-canon
    support: 2
    probability: 0.3333
    alternatives:
      no_unfortunately_this_one_is_not_7-at-canon: 0.3333
      not_really_no-at-canon: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000716#2
      - camera-shop-0-000773#14
      - camera-shop-0-000890#3
  - rule: IF customer and_are_there_scene_modes_on_5, topic camera THEN say no_unfortunately_this_one_is_not_7-at-canon
    support: 2
    probability: 0.5
    alternatives:
      not_really_no-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000890#3
      - camera-shop-0-001054#5
      - camera-shop-0-001605#2
  - rule: IF customer are_there_art_filters_on_this_3 THEN say no_unfortunately_this_one_is_not_5-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000225#6
      - camera-shop-0-000436#4
      - camera-shop-0-000683#5
  - rule: IF customer um_is_the_sony_full_frame THEN say no_unfortunately_this_one_is_not_2-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000562#4
      - camera-shop-0-000820#4
      - camera-shop-0-001221#5
  - rule: IF customer um_is_the_sony_alpha_expensive THEN say not_really_no-at-sony
    support: 3
    probability: 0.6
    alternatives:
      no_it_is_not_on_the-at-sony: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000374#4
      - camera-shop-0-001005#1
      - camera-shop-0-001031#8
  - rule: IF customer um_is_the_sony_alpha_expensive, topic huh THEN say no_it_is_not_on_the-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001005#1
      - camera-shop-0-001862#3
  - rule: IF customer um_is_the_nikon_coolpix_full THEN say not_really_no-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000159#4
      - camera-shop-0-001122#7
      - camera-shop-0-001326#11
  - rule: IF customer is_the_nikon_full_frame THEN say no_it_is_not_a_full-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000419#2
      - camera-shop-0-001406#7
      - camera-shop-0-001493#5
  - rule: IF customer does_this_sony_have_a_full THEN say no_it_is_not_a_full-at-sony
    support: 3
    probability: 0.6
    alternatives:
      no_unfortunately_this_one_is_not_2-at-sony: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000546#3
      - camera-shop-0-000685#9
      - camera-shop-0-001477#11
  - rule: IF customer does_this_nikon_have_full_manual THEN say no_it_is_not_fully_manual-at-nikon
    support: 3
    probability: 0.6
    alternatives:
      no_unfortunately_this_one_is_not_10-at-nikon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000137#2
      - camera-shop-0-000174#6
      - camera-shop-0-000412#4
  - rule: IF customer really THEN say hi_are_you_looking_for_anything-at-middle
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000029#1
      - camera-shop-0-000635#3
      - camera-shop-0-000918#1
  - rule: IF customer thanks_maybe THEN say thank_you_for_coming-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000045#4
      - camera-shop-0-000102#9
      - camera-shop-0-000184#16
  - rule: IF customer and_what_colors_does_the_alpha THEN say no_unfortunately_this_one_is_not_9-at-sony
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000287#14
      - camera-shop-0-000370#2
      - camera-shop-0-000747#7
  - rule: IF customer and_what_colors_does_this_nikon THEN say it_is_available_in_lots_of-at-nikon
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000846#5
      - camera-shop-0-001001#3
      - camera-shop-0-001446#3
  - rule: IF customer does_this_sony_come_in_red THEN say no_unfortunately_this_one_is_not_16-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000059#5
      - camera-shop-0-000692#8
      - camera-shop-0-000879#4
  - rule: IF customer does_this_canon_come_in_purple THEN say no_unfortunately_this_one_is_not_14-at-canon
    support: 3
    probability: 0.6
    alternatives:
      not_really_no-at-canon: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000427#11
      - camera-shop-0-001017#2
      - camera-shop-0-001428#4
  - rule: IF customer does_this_canon_have_retouch_effects THEN say no_unfortunately_this_one_is_not_4-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000499#4
      - camera-shop-0-000646#4
      - camera-shop-0-001008#3
  - rule: IF customer does_the_canon_have_retouch_effects THEN say no_it_is_not_equipped_with-at-canon
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000030#5
      - camera-shop-0-000696#3
      - camera-shop-0-001218#3
  - rule: IF customer can_i_get_that_one_in_2 THEN say yeah_this_one_is_available_in-at-canon
    support: 2
    probability: 0.5
    alternatives:
      yes_it_is_available_in_black-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000249#18
      - camera-shop-0-000291#6
      - camera-shop-0-000581#20
  - rule: IF customer can_i_get_this_sony_in THEN say no_unfortunately_this_one_is_not_16-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000169#11
      - camera-shop-0-000432#5
      - camera-shop-0-000774#2
  - rule: IF customer and_can_i_get_the_sony_3 THEN say no_it_is_not_available_in-at-sony
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001043#6
      - camera-shop-0-001480#5
      - camera-shop-0-001485#3
  - rule: IF customer and_can_this_canon_do_bulb THEN say it_is_equipped_with_a_bulb-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000216#3
      - camera-shop-0-000283#4
      - camera-shop-0-000705#11
  - rule: IF customer and_can_the_eos_do_bulb THEN say it_is_equipped_with_a_bulb-at-canon
    support: 6
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000928#3
      - camera-shop-0-001019#8
      - camera-shop-0-001417#4
  - rule: IF customer is_there_something_fully_manual_if THEN say it_is_fully_manual_if_you-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001129#5
      - camera-shop-0-001199#12
      - camera-shop-0-001380#5
  - rule: IF customer is_there_something_able_to_do THEN say the_sony_is_the_one_that-at-sony
    support: 2
    probability: 0.5
    alternatives:
      then_you_want_the_sony_it_2-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000186#6
      - camera-shop-0-000207#9
      - camera-shop-0-000267#4
  - rule: IF customer is_there_something_able_to_do, topic camera THEN say then_you_want_the_sony_it_2-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000186#6
      - camera-shop-0-000207#9
      - camera-shop-0-000384#9
  - rule: IF customer do_you_have_one_that_is_10 THEN say the_nikon_is_the_one_that_3-at-nikon
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000153#3
      - camera-shop-0-000972#6
      - camera-shop-0-001297#6
  - rule: IF customer do_you_have_one_that_is_11 THEN say the_sony_is_the_one_that_3-at-sony
    support: 4
    probability: 0.6667
    alternatives:
      then_you_want_the_sony_it-at-sony: 0.3333
    source: compiled
    evidence:
      - camera-shop-0-000017#5
      - camera-shop-0-000193#15
      - camera-shop-0-000658#10
  - rule: IF customer full_me_about_they_nikon THEN say this_is_the_nikon_it_is-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001032#8
      - camera-shop-0-001611#5
      - camera-shop-0-001696#4
  - rule: IF customer had_about_the_canon_i THEN say let_me_introduce_the_canon-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000097#5
      - camera-shop-0-000209#1
      - camera-shop-0-000760#2
  - rule: IF customer i THEN say is_there_anything_else_you_d-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000281#8
      - camera-shop-0-000454#4
      - camera-shop-0-000710#1
  - rule: IF customer okay_i_thank_i_ll_buy THEN say great_i_ll_ring_you_up-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000093#10
      - camera-shop-0-000543#9
      - camera-shop-0-000907#17
  - rule: IF customer let_me_think_around_it THEN say of_course-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000368#5
      - camera-shop-0-000574#13
      - camera-shop-0-000764#6
  - rule: IF customer can_i_get_the_eos_in_2 THEN say no_unfortunately_this_one_is_not_16-at-canon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000024#4
      - camera-shop-0-000702#2
      - camera-shop-0-000780#14
  - rule: IF customer um_does_the_eos_have_retouch THEN say no_it_is_not_equipped_with-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000023#6
      - camera-shop-0-000793#18
      - camera-shop-0-001035#2
  - rule: IF customer just_thanks THEN say no_problem_i_ll_be_at-at-middle
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000050#2
      - camera-shop-0-000469#2
      - camera-shop-0-001040#2
  - rule: IF customer okay_thanks_for_information THEN say great_thanks_for_your_time_have-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000006#8
      - camera-shop-0-000424#11
      - camera-shop-0-000593#6
  - rule: IF customer okay_thanks_the_information THEN say have_a_nice_day-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000731#7
      - camera-shop-0-001353#27
      - camera-shop-0-001625#16
  - rule: IF customer can_you_all_me_about_the THEN say this_is_the_canon_it_is-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000206#3
      - camera-shop-0-000463#7
      - camera-shop-0-000640#4
  - rule: IF customer is_there_something_quite_cheap_instead THEN say the_sony_is_the_one_that_5-at-sony
    support: 2
    probability: 0.5
    alternatives:
      then_you_want_the_sony_it-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000170#8
      - camera-shop-0-000348#5
      - camera-shop-0-001381#7
  - rule: IF customer is_there_something_equipped_with_bulb THEN say it_is_equipped_with_a_bulb-at-canon
    support: 2
    probability: 0.5
    alternatives:
      the_canon_is_the_one_that-at-canon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000036#10
      - camera-shop-0-000901#6
      - camera-shop-0-000943#20
  - rule: IF customer is_there_something_equipped_with_glamour THEN say then_you_want_the_nikon_it_3-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000112#11
      - camera-shop-0-000525#10
      - camera-shop-0-001314#3
  - rule: IF customer is_there_something_very_light_instead THEN say it_is_very_light-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000162#8
      - camera-shop-0-000511#11
      - camera-shop-0-000959#5
  - rule: IF customer is_there_something_on_the_expensive THEN say it_is_on_the_expensive_side-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000063#22
      - camera-shop-0-000548#13
      - camera-shop-0-001201#6
  - rule: IF customer how_as_the_iso_it THEN say no_it_is_not_great_at-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000923#8
      - camera-shop-0-001104#4
      - camera-shop-0-001128#8
  - rule: IF customer uh_much THEN say anything_else_i_can_help_with-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000910#6
      - camera-shop-0-000953#15
      - camera-shop-0-001087#10
  - rule: IF customer is_this_canon_a_dslr THEN say it_is_a_dslr-at-canon
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000819#7
      - camera-shop-0-000960#6
      - camera-shop-0-001359#2
  - rule: IF customer um_is_the_nikon_coolpix_expensive THEN say no_it_is_not_on_the-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      no_unfortunately_this_one_is_not_12-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000506#23
      - camera-shop-0-000525#25
      - camera-shop-0-000862#4
  - rule: IF customer um_is_the_nikon_coolpix_expensive, topic huh THEN say no_unfortunately_this_one_is_not_12-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000525#25
      - camera-shop-0-000862#4
      - camera-shop-0-001066#2
  - rule: IF customer and_does_this_sony_have_high THEN say no_it_is_not_great_at-at-sony
    support: 2
    probability: 0.5
    alternatives:
      not_really-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000061#5
      - camera-shop-0-000675#5
      - camera-shop-0-000746#21
  - rule: IF customer um_does_the_sony_have_bulb THEN say no_it_is_not_equipped_with_3-at-sony
    support: 2
    probability: 0.5
    alternatives:
      not_really_no-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000051#2
      - camera-shop-0-000674#8
      - camera-shop-0-001339#3
  - rule: IF customer does_this_nikon_come_in_different THEN say it_is_available_in_lots_of-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000108#6
      - camera-shop-0-001273#3
      - camera-shop-0-001297#1
  - rule: IF customer does_this_sony_come_in_silver THEN say it_is_available_in_silver-at-sony
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000361#3
      - camera-shop-0-000719#13
      - camera-shop-0-000749#4
  - rule: IF customer um_does_the_coolpix_come_in_2 THEN say yes_it_is_available_in_purple-at-nikon
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000548#16
      - camera-shop-0-000556#3
      - camera-shop-0-001570#9
  - rule: IF customer does_that_one_come_in_white THEN say yeah_this_one_is_available_in_6-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000060#18
      - camera-shop-0-000303#2
      - camera-shop-0-000861#5
  - rule: IF customer and_can_i_get_this_nikon_2 THEN say yeah_this_one_is_available_in-at-nikon
    support: 2
    probability: 0.5
    alternatives:
      yes_it_is_available_in_black-at-nikon: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000001#6
      - camera-shop-0-000436#7
      - camera-shop-0-000540#6
  - rule: IF customer can_this_sony_do_bulb_exposures THEN say not_really_no-at-sony
    support: 3
    probability: 0.6
    alternatives:
      no_unfortunately_this_one_is_not_11-at-sony: 0.4
    source: compiled
    evidence:
      - camera-shop-0-000906#5
      - camera-shop-0-001146#2
      - camera-shop-0-001174#6
  - rule: IF customer what_do_you_have THEN say we_have_three_cameras_the_nikon-at-middle
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000470#3
      - camera-shop-0-000477#2
      - camera-shop-0-000798#3
  - rule: IF customer what_s_the_sony_camera_like THEN say this_is_the_sony_it_is-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000211#7
      - camera-shop-0-000229#5
      - camera-shop-0-001019#14
  - rule: IF customer about_the_canon THEN say this_is_the_canon_it_is-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000165#2
      - camera-shop-0-000480#1
      - camera-shop-0-000686#12
  - rule: IF customer can_could_tell_me_about_the THEN say this_is_the_sony_it_is-at-sony
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000223#2
      - camera-shop-0-000491#7
      - camera-shop-0-000899#2
  - rule: IF customer tell_about_the_nikon THEN say this_is_the_nikon_it_is-at-nikon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-001072#2
      - camera-shop-0-001133#5
      - camera-shop-0-001456#7
  - rule: IF customer can_you_tell_he_about_the THEN say let_me_introduce_the_canon-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000171#3
      - camera-shop-0-000595#3
      - camera-shop-0-001023#7
  - rule: IF customer i_need_to_thank_about_it THEN say sure_take_your_time-at-canon
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - camera-shop-0-000320#4
      - camera-shop-0-000830#15
      - camera-shop-0-001468#25
  - rule: IF silence THEN say wait-at-counter
    support: 4413
    probability: 0.706
    source: compiled
    evidence:
      - camera-shop-0-000000#0
      - camera-shop-0-000000#7
      - camera-shop-0-000001#0
  - rule: IF silence, topic buy THEN say one_nice_thing_is_that_it_9-at-sony
    support: 2
    probability: 0.5
    alternatives:
      this_camera_is_available_in_black-at-sony: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000038#4
      - camera-shop-0-000038#5
      - camera-shop-0-000131#6
  - rule: IF silence, topic huh THEN say one_nice_thing_is_that_it_23-at-nikon
    support: 10
    probability: 0.0279
    source: compiled
    evidence:
      - camera-shop-0-000006#5
      - camera-shop-0-000011#5
      - camera-shop-0-000011#9
  - rule: IF silence, topic pink THEN say this_camera_is_available_in_white-at-sony
    support: 6
    probability: 0.0345
    source: compiled
    evidence:
      - camera-shop-0-000001#5
      - camera-shop-0-000012#16
      - camera-shop-0-000051#6
  - rule: IF silence, topic think THEN say i_should_mention_it_is_quite-at-canon
    support: 29
    probability: 0.0887
    source: compiled
    evidence:
      - camera-shop-0-000017#3
      - camera-shop-0-000019#6
      - camera-shop-0-000019#10
  - rule: IF silence, topic popular THEN say i_should_mention_it_is_equipped_2-at-canon
    support: 5
    probability: 0.0704
    source: compiled
    evidence:
      - camera-shop-0-000008#4
      - camera-shop-0-000008#5
      - camera-shop-0-000041#14
  - rule: IF silence, topic most THEN say i_should_mention_it_is_available_2-at-nikon
    support: 6
    probability: 0.0857
    source: compiled
    evidence:
      - camera-shop-0-000003#6
      - camera-shop-0-000024#3
      - camera-shop-0-000024#5
  - rule: IF unknown THEN say not_really_no-at-canon
    support: 49
    probability: 0.0355
    source: compiled
    evidence:
      - camera-shop-0-000003#2
      - camera-shop-0-000003#7
      - camera-shop-0-000005#8
  - rule: IF unknown, topic buy THEN say great_i_ll_ring_you_up-at-sony
    support: 11
    probability: 0.1833
    alternatives:
      thank_you_i_ll_get_one-at-nikon: 0.15
      excellent_choice_let_s_go_to-at-nikon: 0.1333
      excellent_choice_let_s_go_to-at-sony: 0.1333
    source: compiled
    evidence:
      - camera-shop-0-000021#9
      - camera-shop-0-000038#3
      - camera-shop-0-000064#5
  - rule: IF unknown, topic huh THEN say not_really_no-at-nikon
    support: 39
    probability: 0.312
    source: compiled
    evidence:
      - camera-shop-0-000010#7
      - camera-shop-0-000041#7
      - camera-shop-0-000052#15
  - rule: IF unknown, topic silver THEN say it_is_available_in_silver-at-sony
    support: 9
    probability: 0.6
    alternatives:
      no_it_is_not_available_in_6-at-canon: 0.2667
      it_is_available_in_silver-at-nikon: 0.1333
    source: compiled
    evidence:
      - camera-shop-0-000030#3
      - camera-shop-0-000173#3
      - camera-shop-0-000206#4
  - rule: IF unknown, topic pink THEN say let_me_introduce_the_sony-at-sony
    support: 18
    probability: 0.2338
    alternatives:
      this_is_the_sony_it_is-at-sony: 0.1558
      the_sony_is_one_of_our-at-sony: 0.1169
    source: compiled
    evidence:
      - camera-shop-0-000003#2
      - camera-shop-0-000011#10
      - camera-shop-0-000012#13
  - rule: IF unknown, topic problem THEN say no_problem_i_ll_be_at-at-middle
    support: 4
    probability: 0.5
    alternatives:
      sure_take_your_time_let_me-at-middle: 0.5
    source: compiled
    evidence:
      - camera-shop-0-000157#2
      - camera-shop-0-000717#2
      - camera-shop-0-000898#9
  - rule: IF unknown, topic think THEN say sure_take_your_time-at-canon
    support: 16
    probability: 0.0705
    source: compiled
    evidence:
      - camera-shop-0-000010#14
      - camera-shop-0-000019#5
      - camera-shop-0-000019#9
  - rule: IF unknown, topic popular THEN say let_me_introduce_the_canon-at-canon
    support: 14
    probability: 0.3784
    alternatives:
      this_is_the_canon_it_is-at-canon: 0.3243
      the_canon_is_one_of_our-at-canon: 0.2973
    source: compiled
    evidence:
      - camera-shop-0-000008#3
      - camera-shop-0-000137#8
      - camera-shop-0-000322#18
  - rule: IF unknown, topic most THEN say this_is_the_nikon_it_is-at-nikon
    support: 14
    probability: 0.3684
    alternatives:
      let_me_introduce_the_nikon-at-nikon: 0.2895
      the_nikon_is_one_of_our-at-nikon: 0.2895
    source: compiled
    evidence:
      - camera-shop-0-000043#7
      - camera-shop-0-000045#2
      - camera-shop-0-000096#7
