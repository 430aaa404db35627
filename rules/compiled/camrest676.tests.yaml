# Conversation tests for camrest676.yaml (CamRest676 compiled with --preset human), in words of our own, not
# the corpus's:  cuecard test rules/compiled/camrest676.yaml
# Regression tests of what the compile answers, not a measure (docs/evaluation.md, "On real corpora", is).
cuecard-tests: 1
dialogues:
  - name: a cuisine asked for gets a restaurant of it; its phone number; goodbye
    turns:
      - {customer: italian food please, expect: {says: italian restaurant}}
      - {customer: what is the phone number, expect: {says: phone number is}}
      - {customer: thank you goodbye, expect: {says: goodbye}}
