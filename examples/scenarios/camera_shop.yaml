# yaml-language-server: $schema=../../grammars/scenario.schema.json
# The camera shop of the thesis's chapter 2 (appendix tables 2.7-2.9): three
# cameras at their displays (Table 2.9 features), ten customer types with the
# features they prefer (Table 2.8), memory-setting statements of the type and
# memory-dependent answers that append a phrase about it, just-browsing
# customers who are not re-approached, and features not re-introduced.
# Customers differ in how they take part (thesis section 3.6.5): engaged
# ones ask more and say what they are when the agent asks "what sort of
# pictures do you take?"; unengaged ones ask less, are "not sure" or silent.
# The agent asks that at the opening, and later, on a silence or a backchannel
# at a camera, while the customer has not said what they are.
# The thesis simulated 50,000 interactions (619,848 turns).
scenario: 1
name: camera-shop
interactions: 50000
asr: {wer: 0.23}
locations: {door: door, counter: counter, middle: middle}
products:
  nikon:
    names: [the nikon, the coolpix, the nikon coolpix, this nikon]
    location: nikon
    values: {point_and_shoot: true, mirrorless: false, dslr: false, colorful: true, black: true, white: false, silver: true, purple: true, pink: true,
      red: true, light: true, heavy: false, preset_modes: true, glamour_retouch_effects: true, artistic_modes: false, cheap: true, expensive: false,
      autofocus_points: true, long_exposure: false, full_manual_control: false, full_frame: false, high_iso: false, bulb_mode: false}
  sony:
    names: [the sony, the alpha, the sony alpha, this sony]
    location: sony
    values: {point_and_shoot: false, mirrorless: true, dslr: false, colorful: false, black: true, white: true, silver: true, purple: false, pink: false,
      red: false, light: true, heavy: false, preset_modes: true, glamour_retouch_effects: false, artistic_modes: true, cheap: true, expensive: false,
      autofocus_points: true, long_exposure: true, full_manual_control: true, full_frame: false, high_iso: false, bulb_mode: false}
  canon:
    names: [the canon, the eos, the canon eos, this canon]
    location: canon
    values: {point_and_shoot: false, mirrorless: false, dslr: true, colorful: false, black: true, white: false, silver: false, purple: false,
      pink: false, red: false, light: false, heavy: true, preset_modes: false, glamour_retouch_effects: false, artistic_modes: false, cheap: false,
      expensive: true, autofocus_points: false, long_exposure: true, full_manual_control: true, full_frame: true, high_iso: true, bulb_mode: true}
pronouns: [it, this one, that one, this camera, that camera, this]
attributes:
  point_and_shoot:
    ask: ['is {it} a point and shoot', 'is {it} easy to just point and shoot', 'um is {it} a point and shoot', 'and is {it} easy to just point
        and shoot']
    answer: [yes it is a point and shoot camera, yeah this one is a point and shoot camera, it is a point and shoot camera]
    answer_no: [no it is not a point and shoot camera, no unfortunately this one is not a point and shoot camera, not really no]
    introduce: [this camera is a point and shoot camera, i should mention it is a point and shoot camera, one nice thing is that it is a point
        and shoot camera]
    more: [do you have one that is more point and shoot camera, 'is there something point and shoot camera instead of {it}']
    most: ['{product} is the one that is a point and shoot camera', 'then you want {product} it is a point and shoot camera']
  mirrorless:
    ask: ['is {it} mirrorless', 'is {it} one of those mirrorless cameras', 'um is {it} mirrorless', 'and is {it} one of those mirrorless cameras']
    answer: [yes it is a mirrorless camera, yeah this one is a mirrorless camera, it is a mirrorless camera]
    answer_no: [no it is not a mirrorless camera, no unfortunately this one is not a mirrorless camera, not really no]
    introduce: [this camera is a mirrorless camera, i should mention it is a mirrorless camera, one nice thing is that it is a mirrorless camera]
    more: [do you have one that is more mirrorless camera, 'is there something mirrorless camera instead of {it}']
    most: ['{product} is the one that is a mirrorless camera', 'then you want {product} it is a mirrorless camera']
  dslr:
    ask: ['is {it} a dslr', 'is {it} a proper dslr camera', 'um is {it} a dslr', 'and is {it} a proper dslr camera']
    answer: [yes it is a dslr, yeah this one is a dslr, it is a dslr]
    answer_no: [no it is not a dslr, no unfortunately this one is not a dslr, not really no]
    introduce: [this camera is a dslr, i should mention it is a dslr, one nice thing is that it is a dslr]
    more: [do you have one that is more dslr, 'is there something dslr instead of {it}']
    most: ['{product} is the one that is a dslr', 'then you want {product} it is a dslr']
  colorful:
    ask: ['does {it} come in different colors', 'what colors does {it} come in', 'um does {it} come in different colors', 'and what colors does
        {it} come in']
    answer: [yes it is available in lots of colors, yeah this one is available in lots of colors, it is available in lots of colors]
    answer_no: [no it is not available in lots of colors, no unfortunately this one is not available in lots of colors, not really no]
    introduce: [this camera is available in lots of colors, i should mention it is available in lots of colors, one nice thing is that it is available
        in lots of colors]
    more: [do you have one that is more available in lots of colors, 'is there something available in lots of colors instead of {it}']
    most: ['{product} is the one that is available in lots of colors', 'then you want {product} it is available in lots of colors']
  black:
    ask: ['does {it} come in black', 'can i get {it} in black', 'um does {it} come in black', 'and can i get {it} in black']
    answer: [yes it is available in black, yeah this one is available in black, it is available in black]
    answer_no: [no it is not available in black, no unfortunately this one is not available in black, not really no]
    introduce: [this camera is available in black, i should mention it is available in black, one nice thing is that it is available in black]
    more: [do you have one that is more available in black, 'is there something available in black instead of {it}']
    most: ['{product} is the one that is available in black', 'then you want {product} it is available in black']
  white:
    ask: ['does {it} come in white', 'is there a white version of {it}', 'um does {it} come in white', 'and is there a white version of {it}']
    answer: [yes it is available in white, yeah this one is available in white, it is available in white]
    answer_no: [no it is not available in white, no unfortunately this one is not available in white, not really no]
    introduce: [this camera is available in white, i should mention it is available in white, one nice thing is that it is available in white]
    more: [do you have one that is more available in white, 'is there something available in white instead of {it}']
    most: ['{product} is the one that is available in white', 'then you want {product} it is available in white']
  silver:
    ask: ['does {it} come in silver', is there a silver one, 'um does {it} come in silver', and is there a silver one]
    answer: [yes it is available in silver, yeah this one is available in silver, it is available in silver]
    answer_no: [no it is not available in silver, no unfortunately this one is not available in silver, not really no]
    introduce: [this camera is available in silver, i should mention it is available in silver, one nice thing is that it is available in silver]
    more: [do you have one that is more available in silver, 'is there something available in silver instead of {it}']
    most: ['{product} is the one that is available in silver', 'then you want {product} it is available in silver']
  purple:
    ask: ['does {it} come in purple', 'can i get {it} in purple', 'um does {it} come in purple', 'and can i get {it} in purple']
    answer: [yes it is available in purple, yeah this one is available in purple, it is available in purple]
    answer_no: [no it is not available in purple, no unfortunately this one is not available in purple, not really no]
    introduce: [this camera is available in purple, i should mention it is available in purple, one nice thing is that it is available in purple]
    more: [do you have one that is more available in purple, 'is there something available in purple instead of {it}']
    most: ['{product} is the one that is available in purple', 'then you want {product} it is available in purple']
  pink:
    ask: ['does {it} come in pink', is there a pink one, 'um does {it} come in pink', and is there a pink one]
    answer: [yes it is available in pink, yeah this one is available in pink, it is available in pink]
    answer_no: [no it is not available in pink, no unfortunately this one is not available in pink, not really no]
    introduce: [this camera is available in pink, i should mention it is available in pink, one nice thing is that it is available in pink]
    more: [do you have one that is more available in pink, 'is there something available in pink instead of {it}']
    most: ['{product} is the one that is available in pink', 'then you want {product} it is available in pink']
  red:
    ask: ['does {it} come in red', 'can i get {it} in red', 'um does {it} come in red', 'and can i get {it} in red']
    answer: [yes it is available in red, yeah this one is available in red, it is available in red]
    answer_no: [no it is not available in red, no unfortunately this one is not available in red, not really no]
    introduce: [this camera is available in red, i should mention it is available in red, one nice thing is that it is available in red]
    more: [do you have one that is more available in red, 'is there something available in red instead of {it}']
    most: ['{product} is the one that is available in red', 'then you want {product} it is available in red']
  light:
    ask: ['is {it} light', 'how heavy is {it}', 'um is {it} light', 'and how heavy is {it}']
    answer: [yes it is very light, yeah this one is very light, it is very light]
    answer_no: [no it is not very light, no unfortunately this one is not very light, not really no]
    introduce: [this camera is very light, i should mention it is very light, one nice thing is that it is very light]
    more: [do you have one that is more very light, 'is there something very light instead of {it}']
    most: ['{product} is the one that is very light', 'then you want {product} it is very light']
  heavy:
    ask: ['is {it} heavy', 'does {it} weigh a lot', 'um is {it} heavy', 'and does {it} weigh a lot']
    answer: [yes it is quite heavy, yeah this one is quite heavy, it is quite heavy]
    answer_no: [no it is not quite heavy, no unfortunately this one is not quite heavy, not really no]
    introduce: [this camera is quite heavy, i should mention it is quite heavy, one nice thing is that it is quite heavy]
    more: [do you have one that is more quite heavy, 'is there something quite heavy instead of {it}']
    most: ['{product} is the one that is quite heavy', 'then you want {product} it is quite heavy']
  preset_modes:
    ask: ['does {it} have preset modes', 'are there scene modes on {it}', 'um does {it} have preset modes', 'and are there scene modes on {it}']
    answer: [yes it is full of preset modes, yeah this one is full of preset modes, it is full of preset modes]
    answer_no: [no it is not full of preset modes, no unfortunately this one is not full of preset modes, not really no]
    introduce: [this camera is full of preset modes, i should mention it is full of preset modes, one nice thing is that it is full of preset
        modes]
    more: [do you have one that is more full of preset modes, 'is there something full of preset modes instead of {it}']
    most: ['{product} is the one that is full of preset modes', 'then you want {product} it is full of preset modes']
  glamour_retouch_effects:
    ask: ['does {it} have retouch effects', 'can {it} do beauty retouching', 'um does {it} have retouch effects', 'and can {it} do beauty retouching']
    answer: [yes it is equipped with glamour retouch effects, yeah this one is equipped with glamour retouch effects, it is equipped with glamour
        retouch effects]
    answer_no: [no it is not equipped with glamour retouch effects, no unfortunately this one is not equipped with glamour retouch effects, not
        really no]
    introduce: [this camera is equipped with glamour retouch effects, i should mention it is equipped with glamour retouch effects, one nice thing
        is that it is equipped with glamour retouch effects]
    more: [do you have one that is more equipped with glamour retouch effects, 'is there something equipped with glamour retouch effects instead
        of {it}']
    most: ['{product} is the one that is equipped with glamour retouch effects', 'then you want {product} it is equipped with glamour retouch
        effects']
  artistic_modes:
    ask: ['does {it} have artistic modes', 'are there art filters on {it}', 'um does {it} have artistic modes', 'and are there art filters on
        {it}']
    answer: [yes it is full of artistic modes, yeah this one is full of artistic modes, it is full of artistic modes]
    answer_no: [no it is not full of artistic modes, no unfortunately this one is not full of artistic modes, not really no]
    introduce: [this camera is full of artistic modes, i should mention it is full of artistic modes, one nice thing is that it is full of artistic
        modes]
    more: [do you have one that is more full of artistic modes, 'is there something full of artistic modes instead of {it}']
    most: ['{product} is the one that is full of artistic modes', 'then you want {product} it is full of artistic modes']
  cheap:
    ask: ['is {it} cheap', 'how much is {it}', 'um is {it} cheap', 'and how much is {it}']
    answer: [yes it is quite cheap, yeah this one is quite cheap, it is quite cheap]
    answer_no: [no it is not quite cheap, no unfortunately this one is not quite cheap, not really no]
    introduce: [this camera is quite cheap, i should mention it is quite cheap, one nice thing is that it is quite cheap]
    more: [do you have one that is more quite cheap, 'is there something quite cheap instead of {it}']
    most: ['{product} is the one that is quite cheap', 'then you want {product} it is quite cheap']
  expensive:
    ask: ['is {it} expensive', 'is {it} pricey', 'um is {it} expensive', 'and is {it} pricey']
    answer: [yes it is on the expensive side, yeah this one is on the expensive side, it is on the expensive side]
    answer_no: [no it is not on the expensive side, no unfortunately this one is not on the expensive side, not really no]
    introduce: [this camera is on the expensive side, i should mention it is on the expensive side, one nice thing is that it is on the expensive
        side]
    more: [do you have one that is more on the expensive side, 'is there something on the expensive side instead of {it}']
    most: ['{product} is the one that is on the expensive side', 'then you want {product} it is on the expensive side']
  autofocus_points:
    ask: ['how many autofocus points does {it} have', 'how good is the autofocus on {it}', 'um how many autofocus points does {it} have', 'and
        how good is the autofocus on {it}']
    answer: [yes it is equipped with many autofocus points, yeah this one is equipped with many autofocus points, it is equipped with many autofocus
        points]
    answer_no: [no it is not equipped with many autofocus points, no unfortunately this one is not equipped with many autofocus points, not really
        no]
    introduce: [this camera is equipped with many autofocus points, i should mention it is equipped with many autofocus points, one nice thing
        is that it is equipped with many autofocus points]
    more: [do you have one that is more equipped with many autofocus points, 'is there something equipped with many autofocus points instead of
        {it}']
    most: ['{product} is the one that is equipped with many autofocus points', 'then you want {product} it is equipped with many autofocus points']
  long_exposure:
    ask: ['can {it} do long exposure', 'can i take long exposure shots with {it}', 'um can {it} do long exposure', 'and can i take long exposure
        shots with {it}']
    answer: [yes it is able to do long exposures, yeah this one is able to do long exposures, it is able to do long exposures]
    answer_no: [no it is not able to do long exposures, no unfortunately this one is not able to do long exposures, not really no]
    introduce: [this camera is able to do long exposures, i should mention it is able to do long exposures, one nice thing is that it is able
        to do long exposures]
    more: [do you have one that is more able to do long exposures, 'is there something able to do long exposures instead of {it}']
    most: ['{product} is the one that is able to do long exposures', 'then you want {product} it is able to do long exposures']
  full_manual_control:
    ask: ['does {it} have full manual control', 'can i control everything manually on {it}', 'um does {it} have full manual control', 'and can
        i control everything manually on {it}']
    answer: [yes it is fully manual if you want, yeah this one is fully manual if you want, it is fully manual if you want]
    answer_no: [no it is not fully manual if you want, no unfortunately this one is not fully manual if you want, not really no]
    introduce: [this camera is fully manual if you want, i should mention it is fully manual if you want, one nice thing is that it is fully manual
        if you want]
    more: [do you have one that is more fully manual if you want, 'is there something fully manual if you want instead of {it}']
    most: ['{product} is the one that is fully manual if you want', 'then you want {product} it is fully manual if you want']
  full_frame:
    ask: ['is {it} full frame', 'does {it} have a full frame sensor', 'um is {it} full frame', 'and does {it} have a full frame sensor']
    answer: [yes it is a full frame camera, yeah this one is a full frame camera, it is a full frame camera]
    answer_no: [no it is not a full frame camera, no unfortunately this one is not a full frame camera, not really no]
    introduce: [this camera is a full frame camera, i should mention it is a full frame camera, one nice thing is that it is a full frame camera]
    more: [do you have one that is more full frame camera, 'is there something full frame camera instead of {it}']
    most: ['{product} is the one that is a full frame camera', 'then you want {product} it is a full frame camera']
  high_iso:
    ask: ['how is the iso on {it}', 'does {it} have high iso', 'um how is the iso on {it}', 'and does {it} have high iso']
    answer: [yes it is great at high iso, yeah this one is great at high iso, it is great at high iso]
    answer_no: [no it is not great at high iso, no unfortunately this one is not great at high iso, not really no]
    introduce: [this camera is great at high iso, i should mention it is great at high iso, one nice thing is that it is great at high iso]
    more: [do you have one that is more great at high iso, 'is there something great at high iso instead of {it}']
    most: ['{product} is the one that is great at high iso', 'then you want {product} it is great at high iso']
  bulb_mode:
    ask: ['does {it} have bulb mode', 'can {it} do bulb exposures', 'um does {it} have bulb mode', 'and can {it} do bulb exposures']
    answer: [yes it is equipped with a bulb mode, yeah this one is equipped with a bulb mode, it is equipped with a bulb mode]
    answer_no: [no it is not equipped with a bulb mode, no unfortunately this one is not equipped with a bulb mode, not really no]
    introduce: [this camera is equipped with a bulb mode, i should mention it is equipped with a bulb mode, one nice thing is that it is equipped
        with a bulb mode]
    more: [do you have one that is more equipped with bulb mode, 'is there something equipped with bulb mode instead of {it}']
    most: ['{product} is the one that is equipped with a bulb mode', 'then you want {product} it is equipped with a bulb mode']
customer_types:
  art_school:
    weight: 1
    reveal: [i'm studying photography at art school, i go to art school and need a camera for class, for my art school projects]
    prefers: [preset_modes, cheap, long_exposure, full_manual_control, full_frame, high_iso]
    memory_phrase: [which makes it good for art school]
  everyday_photos:
    weight: 1
    reveal: [i just want to take simple everyday pictures, nothing fancy just everyday photos, mostly simple snapshots]
    prefers: [point_and_shoot, preset_modes, glamour_retouch_effects, artistic_modes, autofocus_points]
    memory_phrase: [which makes it suitable for everyday pictures]
  expert_user:
    weight: 1
    reveal: [i'm a pretty experienced photographer, i know cameras well i've shot for years, i'm an expert user]
    prefers: [long_exposure, full_manual_control, full_frame, high_iso]
    memory_phrase: [which an expert like you will appreciate]
  family_and_friends:
    weight: 1
    reveal: [i want to take pictures of my family and friends, mostly photos of my kids and friends, for family pictures]
    prefers: [point_and_shoot, preset_modes, glamour_retouch_effects, artistic_modes, autofocus_points]
    memory_phrase: [which makes it great for family and friends]
  nighttime:
    weight: 1
    reveal: [i like taking pictures at night, i shoot a lot of night scenes, mostly nighttime photography]
    prefers: [long_exposure, high_iso]
    memory_phrase: [which makes it suitable for night shots]
  novice_user:
    weight: 1
    reveal: [i'm a beginner with cameras, i've never had a real camera before, i don't know much about cameras]
    prefers: [point_and_shoot, preset_modes, glamour_retouch_effects, artistic_modes, cheap]
    memory_phrase: [which is perfect for a beginner]
  outdoors:
    weight: 1
    reveal: [i take a lot of pictures outdoors, mostly hiking and landscape pictures, i love outdoor photography]
    prefers: [light, preset_modes, long_exposure, full_manual_control, full_frame, high_iso]
    memory_phrase: [which makes it good for the outdoors]
  pets:
    weight: 1
    reveal: [i want to take pictures of my dog, mostly photos of my pets, my cats are my favorite subject]
    prefers: [preset_modes, glamour_retouch_effects, artistic_modes, autofocus_points]
    memory_phrase: [which makes it great for pet pictures]
  sports:
    weight: 1
    reveal: [i want to photograph sports, i shoot my son's soccer games, mostly sports and action]
    prefers: [point_and_shoot, autofocus_points, full_manual_control, high_iso]
    memory_phrase: [which makes it suitable for sports]
  travel:
    weight: 1
    reveal: [i travel a lot for work, i want a camera for my trips, i often travel between tokyo and osaka]
    prefers: [point_and_shoot, light, preset_modes]
    memory_phrase: [which makes it suitable for travel]
dispositions:
  engaged: {weight: 1, questions: 1.5, answers: 0.9, silent: 0.2, silence: 0.15}
  unengaged: {weight: 1, questions: 0.5, answers: 0.2, silent: 0.5, silence: 0.45}
phrases:
  ask_type:
    agent: [what sort of pictures do you take, what kind of photos do you like to take, what will you mostly use the camera for]
  not_sure:
    customer: [not sure really, i don't know, hmm hard to say, no idea yet]
  greet:
    customer: [hello, hi, hi there, good afternoon, excuse me]
    agent: [good afternoon how can i help today, hello can i help you, hi are you looking for anything in particular, welcome how can i help]
  acknowledge:
    agent: [okay let me show you, sure i have just the thing, great let's have a look, okay i see]
  overview:
    customer: [i'm looking for a camera, what cameras do you have, i need a new camera, can you show me some cameras]
    agent: ['we have three cameras {products}', 'over here we have {products}']
  tell_me_about:
    customer: ['tell me about {product}', 'what about {product}', 'can you tell me about {product}', 'what''s {product} like']
  introduce:
    agent: ['this is {product} it is a great camera', '{product} is one of our most popular models', 'let me introduce {product}']
  backchannel:
    customer: [okay, i see, huh, okay let's see, right, uh huh]
  anything_else:
    agent: [anything else i can help with, is there anything else you'd like to know, any other questions]
  just_browsing:
    customer: [i'm just browsing, just looking thanks, i'm just having a look around]
    agent: [okay let me know if you need help, sure take your time let me know if you have questions, no problem i'll be at the counter]
  decide:
    customer: ['i''ll take {product}', 'okay i think i''ll buy {product}', 'i want to buy {product}']
    agent: [great i'll ring you up at the counter, excellent choice let's go to the counter, thank you i'll get one for you]
  think_over:
    customer: [i'll think it over, let me think about it, i need to think about it, maybe i'll come back later]
    agent: [sure take your time, no problem come back any time, of course]
  goodbye:
    customer: [okay thanks for the information, thank you, thanks bye, thank you very much]
    agent: [great thanks for your time have a great afternoon, thank you for coming, have a nice day, thanks for stopping by]
flow:
  greet: 0.8
  reveal_type: 0.6
  overview: 0.4
  products: [1, 3]
  tell_me_about: 0.4
  follow_ups: 2.5
  ambiguous: 0.8
  prefer_weight: 4
  backchannel: 0.1
  silence: 0.25
  more: 0.05
  just_browsing: 0.1
  decide: 0.4
  ask_type: 0.5
  ask_type_later: 0.3
