# Conversation tests for star_weather.yaml (STAR's weather domain compiled with --preset human), in words of
# our own, not the corpus's:  cuecard test rules/compiled/star_weather.yaml
# Regression tests of what the compile answers, not a measure (docs/evaluation.md, "On real corpora", is).
cuecard-tests: 1
dialogues:
  - name: a forecast asked for is answered with one (which one is the recording's, not a database's)
    turns:
      - {customer: hello, expect: {says: how can i help}}
      - {customer: what will the weather be like in denver on tuesday, expect: {says: all day on}}
      - {customer: thanks a lot, expect: {says: anything else}}
      - {customer: no that is all, expect: {says: goodbye}}

  - name: a forecast in other words
    turns:
      - {customer: could you tell me the forecast for boston on friday, expect: {says: all day on}}
      - {customer: great that's everything, expect: {says: goodbye}}
