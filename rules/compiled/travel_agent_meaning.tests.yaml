# Conversation tests of rules/compiled/travel_agent_meaning.yaml, the default travel-agent corpus compiled with
# --representation embedding: the paraphrase probes (examples/travel_agent/paraphrase_probes.tests.yaml) it answers
# right, kept as regression tests of matching by meaning.  They are not a measure of it: the whole paraphrase set
# is, run by benchmarks/compile_quality.py on seeds 0-4.  The same corpus compiled with n-grams answers 12 of the 36.
#   cuecard test rules/compiled/travel_agent_meaning.yaml rules/compiled/travel_agent_meaning.tests.yaml
cuecard-tests: 1
dialogues:
- name: single desert destination
  turns:
  - customer: hey
  - customer: i saw an ad for your morocco adventure
  - customer: whereabouts is it exactly
    expect:
      says: the sahara desert in morocco starting in marrakesh
      not:
      - central london in england
      - the antarctic peninsula sailing from ushuaia
- name: switch london->desert destination
  turns:
  - customer: good afternoon
  - customer: the england one caught my eye
  - customer: could i hear about the desert one
  - customer: so where do we end up
    expect:
      says: the sahara desert in morocco starting in marrakesh
      not:
      - central london in england
      - the antarctic peninsula sailing from ushuaia
- name: single desert duration
  turns:
  - customer: hiya
  - customer: that sahra trip looks amazing
  - customer: how long wuold i be gone
    expect:
      says: fourteen nights
      not:
      - five nights
      - ten days
- name: switch antarctica->desert duration
  turns:
  - customer: morning
  - customer: tell me everything about that south pole ship trip
  - customer: i fancy the camel holiday
  - customer: and the length of the trip
    expect:
      says: fourteen nights
      not:
      - five nights
      - ten days
- name: single desert price
  turns:
  - customer: hey
  - customer: could i hear about the desert one
  - customer: is it pricey
    expect:
      says: three thousand dollars
      not:
      - twelve hundred dollars
      - eight thousand dollars
- name: switch antarctica->desert included
  turns:
  - customer: morning
  - customer: i'm curious about the polar voyage
  - customer: that sahra trip looks amazing
  - customer: what do i get for my money
    expect:
      says: flights the camel caravan tent camps and all meals
      not:
      - flights a central hotel and one theater ticket
      - your cabin all meals and the expedition gear
- name: single desert activities
  turns:
  - customer: hey
  - customer: i saw an ad for your morocco adventure
  - customer: how would i spend my days
    expect:
      says: camel trekking sandboarding and stargazing
      not:
      - museums a west end show and a cruise on the thames
      - penguin watching kayaking among icebergs and zodiac landings
- name: switch london->desert activities
  turns:
  - customer: good afternoon
  - customer: the england one caught my eye
  - customer: could i hear about the desert one
  - customer: any fun things planned
    expect:
      says: camel trekking sandboarding and stargazing
      not:
      - museums a west end show and a cruise on the thames
      - penguin watching kayaking among icebergs and zodiac landings
- name: single desert company
  turns:
  - customer: hiya
  - customer: that sahra trip looks amazing
  - customer: how big is the group
    expect:
      says: a group of eight travelers with a desert survival guide
      not:
      - you travel on your own with a city guide on the first day
      - about a hundred passengers and a team of naturalist guides
- name: switch antarctica->desert company
  turns:
  - customer: morning
  - customer: tell me everything about that south pole ship trip
  - customer: i fancy the camel holiday
  - customer: will i be travelling alone
    expect:
      says: a group of eight travelers with a desert survival guide
      not:
      - you travel on your own with a city guide on the first day
      - about a hundred passengers and a team of naturalist guides
- name: single london destination
  turns:
  - customer: hey
  - customer: my wife keeps talking about your london getaway
  - customer: whereabouts is it exactly
    expect:
      says: central london in england
      not:
      - the sahara desert in morocco starting in marrakesh
      - the antarctic peninsula sailing from ushuaia
- name: switch antarctica->london destination
  turns:
  - customer: good afternoon
  - customer: the antartica expedition please
  - customer: what can you say about the lodon package
  - customer: so where do we end up
    expect:
      says: central london in england
      not:
      - the sahara desert in morocco starting in marrakesh
      - the antarctic peninsula sailing from ushuaia
- name: single london duration
  turns:
  - customer: hiya
  - customer: the england one caught my eye
  - customer: how long wuold i be gone
    expect:
      says: five nights
      not:
      - fourteen nights
      - ten days
- name: switch desert->london duration
  turns:
  - customer: morning
  - customer: could i hear about the desert one
  - customer: a few days in london sounds nice
  - customer: and the length of the trip
    expect:
      says: five nights
      not:
      - fourteen nights
      - ten days
- name: single london price
  turns:
  - customer: hey
  - customer: what can you say about the lodon package
  - customer: is it pricey
    expect:
      says: twelve hundred dollars
      not:
      - three thousand dollars
      - eight thousand dollars
- name: switch desert->london included
  turns:
  - customer: morning
  - customer: i saw an ad for your morocco adventure
  - customer: the england one caught my eye
  - customer: what do i get for my money
    expect:
      says: flights a central hotel and one theater ticket
      not:
      - flights the camel caravan tent camps and all meals
      - your cabin all meals and the expedition gear
- name: single london activities
  turns:
  - customer: hey
  - customer: my wife keeps talking about your london getaway
  - customer: how would i spend my days
    expect:
      says: museums a west end show and a cruise on the thames
      not:
      - camel trekking sandboarding and stargazing
      - penguin watching kayaking among icebergs and zodiac landings
- name: switch antarctica->london activities
  turns:
  - customer: good afternoon
  - customer: the antartica expedition please
  - customer: what can you say about the lodon package
  - customer: any fun things planned
    expect:
      says: museums a west end show and a cruise on the thames
      not:
      - camel trekking sandboarding and stargazing
      - penguin watching kayaking among icebergs and zodiac landings
- name: single london company
  turns:
  - customer: hiya
  - customer: the england one caught my eye
  - customer: how big is the group
    expect:
      says: you travel on your own with a city guide on the first day
      not:
      - a group of eight travelers with a desert survival guide
      - about a hundred passengers and a team of naturalist guides
- name: switch desert->london company
  turns:
  - customer: morning
  - customer: could i hear about the desert one
  - customer: a few days in london sounds nice
  - customer: will i be travelling alone
    expect:
      says: you travel on your own with a city guide on the first day
      not:
      - a group of eight travelers with a desert survival guide
      - about a hundred passengers and a team of naturalist guides
- name: single antarctica destination
  turns:
  - customer: hey
  - customer: i'm curious about the polar voyage
  - customer: whereabouts is it exactly
    expect:
      says: the antarctic peninsula sailing from ushuaia
      not:
      - the sahara desert in morocco starting in marrakesh
      - central london in england
- name: switch desert->antarctica destination
  turns:
  - customer: good afternoon
  - customer: that sahra trip looks amazing
  - customer: tell me everything about that south pole ship trip
  - customer: so where do we end up
    expect:
      says: the antarctic peninsula sailing from ushuaia
      not:
      - the sahara desert in morocco starting in marrakesh
      - central london in england
- name: single antarctica duration
  turns:
  - customer: hiya
  - customer: the antartica expedition please
  - customer: how long wuold i be gone
    expect:
      says: ten days
      not:
      - fourteen nights
      - five nights
- name: switch london->antarctica duration
  turns:
  - customer: morning
  - customer: what can you say about the lodon package
  - customer: i've always wanted to see the ice down south
  - customer: and the length of the trip
    expect:
      says: ten days
      not:
      - fourteen nights
      - five nights
- name: single antarctica price
  turns:
  - customer: hey
  - customer: tell me everything about that south pole ship trip
  - customer: is it pricey
    expect:
      says: eight thousand dollars
      not:
      - three thousand dollars
      - twelve hundred dollars
- name: switch london->antarctica included
  turns:
  - customer: morning
  - customer: my wife keeps talking about your london getaway
  - customer: the antartica expedition please
  - customer: what do i get for my money
    expect:
      says: your cabin all meals and the expedition gear
      not:
      - flights the camel caravan tent camps and all meals
      - flights a central hotel and one theater ticket
- name: single antarctica activities
  turns:
  - customer: hey
  - customer: i'm curious about the polar voyage
  - customer: how would i spend my days
    expect:
      says: penguin watching kayaking among icebergs and zodiac landings
      not:
      - camel trekking sandboarding and stargazing
      - museums a west end show and a cruise on the thames
- name: switch desert->antarctica activities
  turns:
  - customer: good afternoon
  - customer: that sahra trip looks amazing
  - customer: tell me everything about that south pole ship trip
  - customer: any fun things planned
    expect:
      says: penguin watching kayaking among icebergs and zodiac landings
      not:
      - camel trekking sandboarding and stargazing
      - museums a west end show and a cruise on the thames
- name: single antarctica company
  turns:
  - customer: hiya
  - customer: the antartica expedition please
  - customer: how big is the group
    expect:
      says: about a hundred passengers and a team of naturalist guides
      not:
      - a group of eight travelers with a desert survival guide
      - you travel on your own with a city guide on the first day
- name: switch london->antarctica company
  turns:
  - customer: morning
  - customer: what can you say about the lodon package
  - customer: i've always wanted to see the ice down south
  - customer: will i be travelling alone
    expect:
      says: about a hundred passengers and a team of naturalist guides
      not:
      - a group of eight travelers with a desert survival guide
      - you travel on your own with a city guide on the first day
