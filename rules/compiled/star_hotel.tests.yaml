# Conversation tests for star_hotel.yaml (STAR's hotel domain compiled with --preset human), in words of our
# own, not the corpus's:  cuecard test rules/compiled/star_hotel.yaml
# Regression tests of what the compile answers, not a measure (docs/evaluation.md, "On real corpora", is).
cuecard-tests: 1
dialogues:
  - name: a booking asks for the name, then the dates; yes books it
    turns:
      - {customer: hello, expect: hello_how_can_i_help}
      - {customer: i need to book a room at the hilton, expect: may_i_have_your_name_please}
      - {customer: my name is carla, expect: when_are_you_arriving}
      - {customer: yes please, expect: {says: successfully completed}}
      - {customer: no thanks goodbye, expect: {says: goodbye}}
