# Conversation tests for star_bank.yaml (STAR's bank domain compiled with --preset human), in words of our own,
# not the corpus's:  cuecard test rules/compiled/star_bank.yaml
# Regression tests of what the compile answers, not a measure (docs/evaluation.md, "On real corpora", is); they expect
# words of the reply, whichever act says them, so that they hold across the acts a compile names.
cuecard-tests: 1
dialogues:
  - name: authentication, one question after another
    turns:
      - {customer: hi, expect: {says: how can i help}}
      - {customer: my name is carla jones, expect: {says: account number}}
      - {customer: my account number is 12345678, expect: {says: pin}}
      - {customer: my pin is 4321, expect: {says: balance}}
      - {customer: thanks bye, expect: {says: goodbye}}
