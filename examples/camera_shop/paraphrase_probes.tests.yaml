# Paraphrase probes for the camera shop, written by hand apart from the scenario's templates (other words,
# other constructions, misspellings), kept out of every corpus and every tuning: a measurement only.
# Each dialogue introduces a camera in words no template uses, then asks about one of eight features without
# naming the camera; the reply must say what the scenario's own probes expect (`cuecard simulate --probes`).
#   cuecard test RULES.yaml examples/camera_shop/paraphrase_probes.tests.yaml
cuecard-tests: 1
dialogues:
- name: single nikon point_and_shoot
  turns:
  - customer: hey
  - customer: this little nikon pocket camera looks cute
    at: nikon
  - customer: can a beginner just snap photos with it
    at: nikon
    expect:
      says: is a point and shoot camera
      not:
      - 'no'
- name: switch sony->nikon point_and_shoot
  turns:
  - customer: good afternoon
  - customer: could you show me the sony one
    at: sony
  - customer: i was eyeing that coolpicks
    at: nikon
  - customer: is it simple to use without fiddling with settings
    at: nikon
    expect:
      says: is a point and shoot camera
      not:
      - 'no'
- name: single nikon dslr
  turns:
  - customer: hiya
  - customer: what's the deal with the small nikon
    at: nikon
  - customer: does it have a mirror inside like the pro ones
    at: nikon
    expect:
      says: 'no'
      not:
      - is a dslr
- name: switch canon->nikon dslr
  turns:
  - customer: morning
  - customer: tell me whats good about the eos
    at: canon
  - customer: the compact nikon one please
    at: nikon
  - customer: is it one of those single lens reflex cameras
    at: nikon
    expect:
      says: 'no'
      not:
      - is a dslr
- name: single nikon silver
  turns:
  - customer: hey
  - customer: i was eyeing that coolpicks
    at: nikon
  - customer: is there a silver colour
    at: nikon
    expect:
      says: is available in silver
      not:
      - 'no'
- name: switch sony->nikon silver
  turns:
  - customer: good afternoon
  - customer: what about the sonny
    at: sony
  - customer: this little nikon pocket camera looks cute
    at: nikon
  - customer: does it come in a silver finish
    at: nikon
    expect:
      says: is available in silver
      not:
      - 'no'
- name: single nikon light
  turns:
  - customer: hiya
  - customer: the compact nikon one please
    at: nikon
  - customer: is it lightweight
    at: nikon
    expect:
      says: is very light
      not:
      - 'no'
- name: switch canon->nikon light
  turns:
  - customer: morning
  - customer: the big canon over there
    at: canon
  - customer: what's the deal with the small nikon
    at: nikon
  - customer: light enough to carry around all day
    at: nikon
    expect:
      says: is very light
      not:
      - 'no'
- name: single nikon cheap
  turns:
  - customer: hey
  - customer: this little nikon pocket camera looks cute
    at: nikon
  - customer: would it fit a tight budget
    at: nikon
    expect:
      says: is quite cheap
      not:
      - 'no'
- name: switch sony->nikon cheap
  turns:
  - customer: good afternoon
  - customer: could you show me the sony one
    at: sony
  - customer: i was eyeing that coolpicks
    at: nikon
  - customer: is this one inexpensive
    at: nikon
    expect:
      says: is quite cheap
      not:
      - 'no'
- name: single nikon long_exposure
  turns:
  - customer: hiya
  - customer: what's the deal with the small nikon
    at: nikon
  - customer: good for long exposures at night
    at: nikon
    expect:
      says: 'no'
      not:
      - is able to do long exposures
- name: switch canon->nikon long_exposure
  turns:
  - customer: morning
  - customer: tell me whats good about the eos
    at: canon
  - customer: the compact nikon one please
    at: nikon
  - customer: can i leave the shutter open for night shots
    at: nikon
    expect:
      says: 'no'
      not:
      - is able to do long exposures
- name: single nikon full_frame
  turns:
  - customer: hey
  - customer: i was eyeing that coolpicks
    at: nikon
  - customer: is the sensor full size
    at: nikon
    expect:
      says: 'no'
      not:
      - is a full frame camera
- name: switch sony->nikon full_frame
  turns:
  - customer: good afternoon
  - customer: what about the sonny
    at: sony
  - customer: this little nikon pocket camera looks cute
    at: nikon
  - customer: does it have a full sized sensor
    at: nikon
    expect:
      says: 'no'
      not:
      - is a full frame camera
- name: single nikon high_iso
  turns:
  - customer: hiya
  - customer: the compact nikon one please
    at: nikon
  - customer: how does it do in the dark
    at: nikon
    expect:
      says: 'no'
      not:
      - is great at high iso
- name: switch canon->nikon high_iso
  turns:
  - customer: morning
  - customer: the big canon over there
    at: canon
  - customer: what's the deal with the small nikon
    at: nikon
  - customer: can it shoot indoors without a flash
    at: nikon
    expect:
      says: 'no'
      not:
      - is great at high iso
- name: single sony point_and_shoot
  turns:
  - customer: hey
  - customer: that sony mirrorless thing caught my eye
    at: sony
  - customer: can a beginner just snap photos with it
    at: sony
    expect:
      says: 'no'
      not:
      - is a point and shoot camera
- name: switch canon->sony point_and_shoot
  turns:
  - customer: good afternoon
  - customer: i'm interested in the canon slr
    at: canon
  - customer: i read a review of the alfa from sony
    at: sony
  - customer: is it simple to use without fiddling with settings
    at: sony
    expect:
      says: 'no'
      not:
      - is a point and shoot camera
- name: single sony dslr
  turns:
  - customer: hiya
  - customer: could you show me the sony one
    at: sony
  - customer: does it have a mirror inside like the pro ones
    at: sony
    expect:
      says: 'no'
      not:
      - is a dslr
- name: switch nikon->sony dslr
  turns:
  - customer: morning
  - customer: i was eyeing that coolpicks
    at: nikon
  - customer: what about the sonny
    at: sony
  - customer: is it one of those single lens reflex cameras
    at: sony
    expect:
      says: 'no'
      not:
      - is a dslr
- name: single sony silver
  turns:
  - customer: hey
  - customer: i read a review of the alfa from sony
    at: sony
  - customer: is there a silver colour
    at: sony
    expect:
      says: is available in silver
      not:
      - 'no'
- name: switch canon->sony silver
  turns:
  - customer: good afternoon
  - customer: that cannon camera looks serious
    at: canon
  - customer: that sony mirrorless thing caught my eye
    at: sony
  - customer: does it come in a silver finish
    at: sony
    expect:
      says: is available in silver
      not:
      - 'no'
- name: single sony light
  turns:
  - customer: hiya
  - customer: what about the sonny
    at: sony
  - customer: is it lightweight
    at: sony
    expect:
      says: is very light
      not:
      - 'no'
- name: switch nikon->sony light
  turns:
  - customer: morning
  - customer: this little nikon pocket camera looks cute
    at: nikon
  - customer: could you show me the sony one
    at: sony
  - customer: light enough to carry around all day
    at: sony
    expect:
      says: is very light
      not:
      - 'no'
- name: single sony cheap
  turns:
  - customer: hey
  - customer: that sony mirrorless thing caught my eye
    at: sony
  - customer: would it fit a tight budget
    at: sony
    expect:
      says: is quite cheap
      not:
      - 'no'
- name: switch canon->sony cheap
  turns:
  - customer: good afternoon
  - customer: i'm interested in the canon slr
    at: canon
  - customer: i read a review of the alfa from sony
    at: sony
  - customer: is this one inexpensive
    at: sony
    expect:
      says: is quite cheap
      not:
      - 'no'
- name: single sony long_exposure
  turns:
  - customer: hiya
  - customer: could you show me the sony one
    at: sony
  - customer: good for long exposures at night
    at: sony
    expect:
      says: is able to do long exposures
      not:
      - 'no'
- name: switch nikon->sony long_exposure
  turns:
  - customer: morning
  - customer: i was eyeing that coolpicks
    at: nikon
  - customer: what about the sonny
    at: sony
  - customer: can i leave the shutter open for night shots
    at: sony
    expect:
      says: is able to do long exposures
      not:
      - 'no'
- name: single sony full_frame
  turns:
  - customer: hey
  - customer: i read a review of the alfa from sony
    at: sony
  - customer: is the sensor full size
    at: sony
    expect:
      says: 'no'
      not:
      - is a full frame camera
- name: switch canon->sony full_frame
  turns:
  - customer: good afternoon
  - customer: that cannon camera looks serious
    at: canon
  - customer: that sony mirrorless thing caught my eye
    at: sony
  - customer: does it have a full sized sensor
    at: sony
    expect:
      says: 'no'
      not:
      - is a full frame camera
- name: single sony high_iso
  turns:
  - customer: hiya
  - customer: what about the sonny
    at: sony
  - customer: how does it do in the dark
    at: sony
    expect:
      says: 'no'
      not:
      - is great at high iso
- name: switch nikon->sony high_iso
  turns:
  - customer: morning
  - customer: this little nikon pocket camera looks cute
    at: nikon
  - customer: could you show me the sony one
    at: sony
  - customer: can it shoot indoors without a flash
    at: sony
    expect:
      says: 'no'
      not:
      - is great at high iso
- name: single canon point_and_shoot
  turns:
  - customer: hey
  - customer: the big canon over there
    at: canon
  - customer: can a beginner just snap photos with it
    at: canon
    expect:
      says: 'no'
      not:
      - is a point and shoot camera
- name: switch nikon->canon point_and_shoot
  turns:
  - customer: good afternoon
  - customer: what's the deal with the small nikon
    at: nikon
  - customer: tell me whats good about the eos
    at: canon
  - customer: is it simple to use without fiddling with settings
    at: canon
    expect:
      says: 'no'
      not:
      - is a point and shoot camera
- name: single canon dslr
  turns:
  - customer: hiya
  - customer: i'm interested in the canon slr
    at: canon
  - customer: does it have a mirror inside like the pro ones
    at: canon
    expect:
      says: is a dslr
      not:
      - 'no'
- name: switch sony->canon dslr
  turns:
  - customer: morning
  - customer: i read a review of the alfa from sony
    at: sony
  - customer: that cannon camera looks serious
    at: canon
  - customer: is it one of those single lens reflex cameras
    at: canon
    expect:
      says: is a dslr
      not:
      - 'no'
- name: single canon silver
  turns:
  - customer: hey
  - customer: tell me whats good about the eos
    at: canon
  - customer: is there a silver colour
    at: canon
    expect:
      says: 'no'
      not:
      - is available in silver
- name: switch nikon->canon silver
  turns:
  - customer: good afternoon
  - customer: the compact nikon one please
    at: nikon
  - customer: the big canon over there
    at: canon
  - customer: does it come in a silver finish
    at: canon
    expect:
      says: 'no'
      not:
      - is available in silver
- name: single canon light
  turns:
  - customer: hiya
  - customer: that cannon camera looks serious
    at: canon
  - customer: is it lightweight
    at: canon
    expect:
      says: 'no'
      not:
      - is very light
- name: switch sony->canon light
  turns:
  - customer: morning
  - customer: that sony mirrorless thing caught my eye
    at: sony
  - customer: i'm interested in the canon slr
    at: canon
  - customer: light enough to carry around all day
    at: canon
    expect:
      says: 'no'
      not:
      - is very light
- name: single canon cheap
  turns:
  - customer: hey
  - customer: the big canon over there
    at: canon
  - customer: would it fit a tight budget
    at: canon
    expect:
      says: 'no'
      not:
      - is quite cheap
- name: switch nikon->canon cheap
  turns:
  - customer: good afternoon
  - customer: what's the deal with the small nikon
    at: nikon
  - customer: tell me whats good about the eos
    at: canon
  - customer: is this one inexpensive
    at: canon
    expect:
      says: 'no'
      not:
      - is quite cheap
- name: single canon long_exposure
  turns:
  - customer: hiya
  - customer: i'm interested in the canon slr
    at: canon
  - customer: good for long exposures at night
    at: canon
    expect:
      says: is able to do long exposures
      not:
      - 'no'
- name: switch sony->canon long_exposure
  turns:
  - customer: morning
  - customer: i read a review of the alfa from sony
    at: sony
  - customer: that cannon camera looks serious
    at: canon
  - customer: can i leave the shutter open for night shots
    at: canon
    expect:
      says: is able to do long exposures
      not:
      - 'no'
- name: single canon full_frame
  turns:
  - customer: hey
  - customer: tell me whats good about the eos
    at: canon
  - customer: is the sensor full size
    at: canon
    expect:
      says: is a full frame camera
      not:
      - 'no'
- name: switch nikon->canon full_frame
  turns:
  - customer: good afternoon
  - customer: the compact nikon one please
    at: nikon
  - customer: the big canon over there
    at: canon
  - customer: does it have a full sized sensor
    at: canon
    expect:
      says: is a full frame camera
      not:
      - 'no'
- name: single canon high_iso
  turns:
  - customer: hiya
  - customer: that cannon camera looks serious
    at: canon
  - customer: how does it do in the dark
    at: canon
    expect:
      says: is great at high iso
      not:
      - 'no'
- name: switch sony->canon high_iso
  turns:
  - customer: morning
  - customer: that sony mirrorless thing caught my eye
    at: sony
  - customer: i'm interested in the canon slr
    at: canon
  - customer: can it shoot indoors without a flash
    at: canon
    expect:
      says: is great at high iso
      not:
      - 'no'
