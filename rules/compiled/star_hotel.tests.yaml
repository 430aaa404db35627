# Conversation tests for star_hotel.yaml (STAR's hotel domain compiled with --preset human), in words of our
# own, not the corpus's:  cuecard test rules/compiled/star_hotel.yaml
# Regression tests of what the compile answers, not a measure (docs/evaluation.md, "On real corpora", is); they expect
# words of the reply, whichever act says them, so that they hold across the acts a compile names.
cuecard-tests: 1
dialogues:
  - name: a booking asks for the name, then the dates; yes books it
    turns:
      - {customer: hello, expect: {says: how can i help}}
      - {customer: i need to book a room at the hilton, expect: {says: your name}}
      - {customer: my name is carla, expect: {says: arriving}}
      - {customer: yes please, expect: {says: successfully completed}}
      - {customer: no thanks goodbye, expect: {says: goodbye}}
