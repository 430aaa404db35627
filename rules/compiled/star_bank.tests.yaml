# Conversation tests for star_bank.yaml (STAR's bank domain compiled with --preset human), in words of our own,
# not the corpus's:  cuecard test rules/compiled/star_bank.yaml
# Regression tests of what the compile answers, not a measure (the README's "On real corpora" is).
cuecard-tests: 1
dialogues:
  - name: authentication, one question after another
    turns:
      - {customer: hi, expect: hello_how_can_i_help}
      - {customer: my name is carla jones, expect: can_you_tell_me_your_account_number_please}
      - {customer: my account number is 12345678, expect: right_and_your_pin_as_well_please}
      - {customer: thanks bye, expect: thank_you_and_goodbye}
