cuecard: 1
name: star-bank
description: Compiled by cuecard from build/star_bank.jsonl.
compiled:
  corpus: build/star_bank.jsonl
  corpus_sha256: 19502c92ce1bcdaa04f917dc0417f3f3b6ecbc11528accad18b085bdcd7a293a
  params:
    speech:
      min_cluster_size: 5
      deep_split: 2
      max_mean_distance: 0.85
      max_assign_distance: 0.8
      sample_size: 8000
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
      seeding: modularity
      resolution: 0.9
      pairs: agent
    keyword_weight: 0.5
    theta5: 0.6
    theta5_customer: 0.9
    min_trigger_count: 5
    topic_words: false
    word_odds: 5.0
    complete_topics: true
    replayed_triggers: true
    topic_actions: true
    rules: smoothed
    after_rules: true
    after_choice: product
    count_as: heard
    answer_families: true
    family_distance: 0.3
    topic_rule_check: true
    min_support: 2
    max_examples: 20
    examples: typical
    max_alternatives: 3
    min_alternative: 0.1
    evidence: 3
  counts:
    interactions: 519
    turns: 3605
    customer_clusters: 179
    agent_clusters: 36
    customer_clustered: 0.8638
    agent_clustered: 0.9796
    topics: 3
    rules: 457
matcher:
  threshold: 0.2
  keyword_weight: 0.5
  prune: 0.2
  word_threshold: 0.25
actions:
  i_can_t_remember:
    role: customer
    says: I can't remember
    size: 75
    examples:
      - I can't remember
      - I can't remember it
  thank:
    role: customer
    says: Thank you
    size: 68
    examples:
      - thank you
  i_lost_my_debit_card_and_before:
    role: customer
    says: I lost my debit card and before I could cancel it, somebody withdrew $300 at an ATM.
    size: 63
    examples:
      - I lost my debit card and before I could cancel it, somebody withdrew $300 at an ATM.
      - Lost my debit card and before I could cancel it, somebody withdrew $300 at an ATM
      - Yes I lost my debit card and before I could cancel it, somebody withdrew $300 at an ATM.
      - I have lost my debit card and before I could cancel it, somebody withdrew $300 at an ATM
      - Please help I have lost my debit card and before i could cancel it, somebody withdrew $300 at an ATM.
  tyler_jones:
    role: customer
    says: Tyler Jones
    size: 61
    examples:
      - Tyler Jones.
  john_smith:
    role: customer
    says: John Smith
    size: 59
    examples:
      - John Smith
  hello:
    role: customer
    says: Hello
    size: 59
    examples:
      - Hello
  jane_doe:
    role: customer
    says: Jane Doe
    size: 59
    examples:
      - Jane Doe
  bye:
    role: customer
    says: bye
    size: 54
    examples:
      - bye
  brian_white:
    role: customer
    says: Brian White
    size: 54
    examples:
      - Brian White
  i_don_t_know_what:
    role: customer
    says: I don't know what it is.
    size: 53
    examples:
      - I don't know what it is.
      - I don't know
      - I don't know, what can you do?
  sarah_brown:
    role: customer
    says: Sarah Brown
    size: 50
    examples:
      - Sarah brown
  i_don_t_remember:
    role: customer
    says: I don't remember it.
    size: 47
    examples:
      - i don't remember it
      - I don't remember.
      - I don't remember it sadly
      - Don't remember!
      - I don't remember it, or my PIN number.
  katarina_miller:
    role: customer
    says: Katarina Miller
    size: 43
    examples:
      - Katarina Miller
  somebody_has_transferred_500_from_my_account:
    role: customer
    says: Somebody has transferred $500 from my account.
    size: 43
    examples:
      - Somebody has transferred $500 from my account
  thanks:
    role: customer
    says: Thanks
    size: 37
    examples:
      - Thanks
  my_mother_s_maiden_name_is_cooper:
    role: customer
    says: My mother's maiden name is Cooper.
    size: 36
    examples:
      - My mother's maiden name is Cooper.
      - Mother's maiden name is Cooper
      - I forgot it, my mother's maiden name is Cooper
      - Poppy. Mother's maiden name is Cooper.
      - My mother's maiden name is Sanchez.
      - My mothers maiden name is Sanders.
      - My mother's maiden name is Sanders.
      - My mother's maiden name was cooper. Winnie Cooper.
      - My mother's maiden name is Miller, if that helps.
      - My mother's maiden name was Wong.
  there_has_been_suspicious_behavior_on_my_account:
    role: customer
    says: There has been suspicious behavior on my account recently, with frequent money transfers of $10 over the past week.
    size: 36
    examples:
      - There has been suspicious behavior on my account recently, with frequent money transfers of $10 over the past week.
      - here has been suspicious behavior on my account recently, with frequent money transfers of $10 over the past week.
      - There has been suspicious behavior on my account recently, with frequent money transfers of $10 over the past week. Please help.
      - Yes, it has been suspicious behavior on my account recently, with frequent money transfers of $10 over the past week
      - There has been suspicious behavior on your account recently, with frequent money transfers of $10 over the past week.
      - Hi There has been suspicious behavior on your account recently, with frequent money transfers of $10 over the past week
      - My name is Jane Doe and I would like to submit a fraud report. There has been suspicious behavior on my account recently, with frequent money transfers of $10 over the past week. My account number is 351531510 and my PIN is 7402.
      - There has been suspicious behavior on my account recently
      - There has been suspicious behavior on my account!
  goodbye:
    role: customer
    says: Goodbye
    size: 32
    examples:
      - Goodbye
  i_need_to_file_a_fraud_report:
    role: customer
    says: I need to file a fraud report!
    size: 32
    examples:
      - I need to file a fraud report!
      - Hi, I need to file a fraud report, please
      - I need to file a fraud report immediately.
      - I want to file a fraud report.
      - Hi i need to file a fraud report ASAP please!
      - Hello. My name is Tyler Jones. I need to file a fraud report
      - I'll like to file a fraud report
      - Help me file a fraud report
      - Can I file a fraud report?
      - HI I need to file a fraud report as there have been money transfers over the past week
      - Hi I need to file a fraud report as there is missing money from my account last week
  i_lost_my_debit_card_and_someone_withdrew:
    role: customer
    says: I lost my debit card and someone withdrew $300 from an ATM
    size: 31
    examples:
      - I lost my debit card and someone withdrew $300 from an ATM
      - Hi. I lost my debit card and someone withdrew $300 from an ATM. Please help!
      - I lost my debit card and someone withdrew $300
      - I lost my debit card and someone withdrew $300 at an ATM. Help!
      - Oh no, I lost my debit card and someone withdrew $300 at an ATM, HELP!
      - I lost my debit card. Someone withdrew 300 from an ATM with it. Can you help me?
      - Hi, I need help! I lost my debit card and someone withdrew $300
      - Please help! I lost my debit card and now it seems someone withdrew $300 from an ATM maybe.
      - someone withdrew $300 from an ATM off my debit card after I lost it
      - Help I lost my debit card, someone withdrew $300
      - I would like to submit a fraud report. I lost my debit card and someone withdrew $300
      - hi i lost my debit card and someone took it and withdrew 300 at an atm
  i_forgot:
    role: customer
    says: I forgot it
    size: 31
    examples:
      - I forgot it.
      - I forgot it, sorry.
      - i forgot it actually
      - for my bank? I forgot it
  someone_transferred_500_from_my_account:
    role: customer
    says: Someone transferred $500 from my account
    size: 30
    examples:
      - Someone transferred $500 from my account!
      - Someone transfered $500 from my account
      - Help! Someone transferred $500 from my account!
      - Someone's transferred $500 from my account. Please help!
      - Oh no! Someone transferred $500 from my account
      - ugh please help! someone transferred 500 from my account
      - I need help because someone transferred $500 from my account
      - Someone transferred $500 from my account! I'm so scared
      - Hi, ugh someone transferred 500 from my account! can you help?
      - Ok I wanted to report that someone transferred $500 from my account.
      - Help! Someone transferred 500 bucks from my account
  why_are_you_contacting:
    role: customer
    says: why are you contacting me?
    size: 30
    examples:
      - why are you contacting me?
  i_am_93_years_old_and_i_forget:
    role: customer
    says: I am 93 years old and I forget a lot of things
    size: 30
    examples:
      - I am 93 years old and I forget a lot of things
  i_need_help:
    role: customer
    says: I need help.
    size: 28
    examples:
      - I need help.
      - Hi i need help
      - I need help please
      - Hello! I need help please
      - Yes, I need help, somebody stole my money and I need help!
  charlie:
    role: customer
    says: Charlie
    size: 27
    examples:
      - Charlie
  i_want_to_report_fraud_on_my_account:
    role: customer
    says: I want to report fraud on my account
    size: 27
    examples:
      - I want to report fraud on my account
      - Hi I want to report fraud on my account
      - I want to report fraud on my account $500
      - I want to report fraud on my account $1p
      - Hello, I want to report fraud on my bank account.
      - I want to report fraud $500 on my account
      - Help! I need to report fraud on my account.
      - I want to report a fraud report
      - I want to report suspicious behavior on my account.
  there_have_been_frequent_money_transfers_of_10:
    role: customer
    says: there have been frequent money transfers of $10 over the past week
    size: 27
    examples:
      - there have been frequent money transfers of $10 over the past week
      - Hi, there have been frequent money transfers of 10 over the past week
      - frequent money transfers of $10 over the past week
      - Hi there has been frequent money transfer of 10 over the past week can you help
      - There have been frequent money transfers of $10 on my account, help!
      - There is suspicious activity on my account! Frequent money transfers of $10 over the past week.
      - HELP frequent money transfers of $10 over the past week. I didn't do this.
      - Someone did frequent money transfers of 10$ over the past week , i need to do a fraud report
      - frequent money transfers of $10 over the past week, I cant believe someone would do this
  i_lost_my_debit_card_and_someone_took:
    role: customer
    says: I lost my debit card and someone took out $300! Can you help
    size: 27
    examples:
      - I lost my debit card and someone took out $300! Can you help
      - I lost my debit card and someone took out $300 from my account. Can you help me?
      - I lost my debit card and someone took out $300 before I could cancel it. Can you help me out?
      - I lost my debit card and someone took money out. Can you help?
      - Please help I lost my debit card and someone took out 300 before I could cancel
      - My PIN was either 7402 or 3941. I lost my debit card and someone took out $300
      - I lost my damn debit card and someone took out $300 at the ATM!
      - Hi. I lost my debit card and someone took $300 from it
      - I lost my debit card and someone took money from me! HELP ME
  thank_you_so_much:
    role: customer
    says: Thank you so much!
    size: 26
    examples:
      - Thank you so much!
      - no, thank you so much
      - thank you so much goodbye!
      - Awesome! Thank you so much :)
      - Thank you so much for your help
      - Thank you so much! Bye bye!
      - thank you so much! You are the best!
      - Thanks so much.
      - Thank you so much! Have a great weekend!
  'no':
    role: customer
    says: 'no'
    size: 26
    examples:
      - No.
  nemo:
    role: customer
    says: Nemo
    size: 24
    examples:
      - Nemo
      - Nemo. Poor nemo. :(
      - That is Nemo
  hello_someone_has_transferred_500:
    role: customer
    says: Hello someone has transferred 500 from my account !
    size: 24
    examples:
      - Hello someone has transferred 500 from my account !
      - someone has transferred 500 from my account !
      - Yes someone has transferred $500 from my account
      - Hello, someone has transferred $500 from my account. Can you quickly help?
      - I need help! Someone has transferred $500 from my account!
      - Hello! someone has taken $500 from my account!
      - Hello, someone just transferred $500 from my account, can you help?
      - gello, someone has transfered 500 from my acount.
  i_forgot_my_account_number:
    role: customer
    says: I forgot my account number.
    size: 24
    examples:
      - i forgot my account number
      - I forgot my account number, my pin is 3941
      - I forgot my account number. My PIN is 5380 though.
      - I forgot my account number buy my pin is 3941
      - Sarah brown my pin is 0314 but I forgot my account number
  '68318931':
    role: customer
    says: '68318931'
    size: 23
    examples:
      - '68318931'
  what_am_i_doing_on_this_chat:
    role: customer
    says: What am I doing on this chat?
    size: 23
    examples:
      - What am I doing on this chat?
      - What am I doing?
  poppy:
    role: customer
    says: Poppy
    size: 22
    examples:
      - Poppy
  i_need_to_check_my_bank_balance:
    role: customer
    says: I need to check my bank balance.
    size: 22
    examples:
      - I need to check my bank balance.
      - Hello, I need to check my bank balance, please.
      - I need to check my bank balance, can you help me?
      - I need to check my balance.
      - I need to check my account balance
      - Hi I need to check my balance
      - Hi, my name is Sarah Brown and I need to check my bank balance.
      - I'm looking to check my bank balance.
      - Hi! My name is Katrine Miller and I need to check my bank balance.
  i_forgot_2:
    role: customer
    says: I forgot.
    size: 22
    examples:
      - I forgot.
      - forgot
      - I forgot that
  i_m_sorry_i_do_not_remember:
    role: customer
    says: I'm sorry I do not remember
    size: 22
    examples:
      - I'm sorry I do not remember
      - I'm sorry. I do not remember what it is.
      - I do not remember
  hi_i_would_like_to_check_my_bank:
    role: customer
    says: Hi, I would like to check my bank balance.
    size: 22
    examples:
      - Hi, I would like to check my bank balance.
      - Hi I would like to check my balance.
      - Hello. I would like to check my bank balance please.
      - Hi! I would like to check my balance please
      - Hello. I would like to check my bank account balance.
      - Hello. I would like to check my balance
      - Hi my name is Brian White and I would like to check my bank balance please?
      - Hi I'm Jane Doe and would like to check my bank balance
      - My name is Brian White, and I would like to check my bank balance please.
      - Hi this is Tyler Jones. I would like to check on my bank balance.
      - This is Sarah Brown. I would like to check my balance.
  '9931939443153':
    role: customer
    says: '9931939443153'
    size: 21
    examples:
      - '9931939443153'
      - It's 9931939443153
  i_forgot_my_pin:
    role: customer
    says: I forgot my PIN
    size: 21
    examples:
      - I forgot my PIN.
      - I forgot my pin number
      - damn, I forgot my pin
      - 93418043810, but I forgot my PIN.
      - My PIN is...oh no, I forgot my PIN.
      - Brian White, 85731890, I forgot my PIN
      - Here's the problem. I forgot my PIN.
  '84318931431':
    role: customer
    says: '84318931431'
    size: 21
    examples:
      - '84318931431'
  hi:
    role: customer
    says: Hi
    size: 21
    examples:
      - Hi
      - Hi THere!
  what_information_do_you_need:
    role: customer
    says: What information do you need?
    size: 21
    examples:
      - What information do you need?
      - Let's see... what information do you need again?
      - What other information do you need?
  wong:
    role: customer
    says: Wong
    size: 20
    examples:
      - Wong?
      - Its Wong
      - It's Wong.
      - It is Wong.
  '5380':
    role: customer
    says: '5380'
    size: 20
    examples:
      - '5380'
  i_can_t_remember_but_my_childhood_pets:
    role: customer
    says: I can't remember but my childhood pets name was Buddy
    size: 20
    examples:
      - I can't remember but my childhood pets name was Buddy
      - I can't remember. But my childhood pet was Charlie.
  someone_took_500_from_my_account:
    role: customer
    says: Someone took $500 from my account!
    size: 20
    examples:
      - Someone took $500 from my account!
      - Someone took $500 from my account, help!
      - Help, someone took $500 from my account.
      - Someone took $500 from my account. Can you help?
      - I need help. Someone took $500 from my account.
      - Somebody took $500 from my account.
      - someone has took $500 from my account
      - hello, Someone took 500 from my bank account.
      - Help, someone took $500 from me!
      - Someone took $500 from me. Help!@
  molly:
    role: customer
    says: Molly
    size: 20
    examples:
      - Molly
  oh_great_thank:
    role: customer
    says: Oh great thank you!
    size: 20
    examples:
      - Oh great thank you!
      - Great. Thank you
      - Great thanks
      - ok, great! thank you
      - Okay great, thank you.
  someone_stole_my_debit_card_and_stole:
    role: customer
    says: Someone stole my debit card and stole my money
    size: 20
    examples:
      - Someone stole my debit card and stole my money
  '153531981':
    role: customer
    says: '153531981'
    size: 19
    examples:
      - '153531981'
      - It's 153531981.
  '95381901':
    role: customer
    says: '95381901'
    size: 19
    examples:
      - '95381901'
      - It's 95381901
  '85731890':
    role: customer
    says: '85731890'
    size: 18
    examples:
      - '85731890'
      - 85731890, 3100
  wait_i_think_i_remember_my_pin:
    role: customer
    says: Wait, I think I remember my PIN. It's either 0314 or 1596.
    size: 18
    examples:
      - Wait, I think I remember my PIN. It's either 0314 or 1596.
      - Oh wait, I remembered my PIN. It's either 0314 or 9503.
      - Oh wait. I think I remember my PIN. It was either 1596 or 0314.
  omg_i_lost_my_debit_card_and_need:
    role: customer
    says: OMG..I lost my debit card and need to cancel it asap
    size: 18
    examples:
      - OMG..I lost my debit card and need to cancel it asap
      - I lost my debit card and need to cancel it.
      - Hello, I lost my debit card and need to cancel it because someone took money from my account.
  someone_took_500_out_of_my_account:
    role: customer
    says: Someone took $500 out of my account
    size: 18
    examples:
      - Someone took 500 out of my account
      - I need help - someone took $500 out of my account
      - Somebody took $500 out of my account!
      - Hi, someone took $500 out of my account. Can you help?
      - Hi. Someone took $500 out of my account. Can you assist me please?
      - Katarina Miller. Someone took $500 right out of my account
      - Don't you need to know what the report is for? It's because someone took $500 out of my account.
  thanks_again:
    role: customer
    says: Thanks again!
    size: 18
    examples:
      - Thanks again
      - That's it! Thanks again!
      - Okay, thanks again. Bye.
      - Goodbye, and thanks again!
  ok:
    role: customer
    says: ok
    size: 17
    examples:
      - ok
  '7402':
    role: customer
    says: '7402'
    size: 17
    examples:
      - '7402'
  i_can_t_remember_it_right_now:
    role: customer
    says: I can't remember it right now.
    size: 17
    examples:
      - I can't remember it right now..
      - I don't remember it right now! I can't think
      - I can't remember it right now, but I have my mother's maiden name, Wong.
      - I can't remember it right now, I might have written it down somewhere...
      - I can't remember my pin right now
  i_d_like_to_check_my_balance_please:
    role: customer
    says: I'd like to check my balance please
    size: 17
    examples:
      - I'd like to check my balance please
      - hello, i'd like to check my balance please
      - My name is John Smith and I'd like to check my balance, please.
      - I'd like to check my bank balance.
      - Hi, I'd like to check my bank balance.
      - I'd like to check my balance, can you help me with that?
      - I'd like to check my bank balance. My name is Sarah Brown
  i_think_my_pin_is_either_0314:
    role: customer
    says: I think my PIN is either 0314 or 9431
    size: 17
    examples:
      - I think my PIN is either 0314 or 9431
      - My PIN is either 0314 or 7402.
      - It was either 0314 or 9431
  that_s_all_thank:
    role: customer
    says: That's all. Thank you
    size: 17
    examples:
      - That's all. Thank you
      - that's all thanks
      - No, that's all. Thanks
      - That's all!
      - thats all
  '93418043810':
    role: customer
    says: '93418043810'
    size: 16
    examples:
      - '93418043810'
      - Its 93418043810
  06_08_1985:
    role: customer
    says: 06/08/1985
    size: 16
    examples:
      - 06/08/1985
      - date of birth is 06/08/1985
  i_don_t_know:
    role: customer
    says: I don't know it
    size: 16
    examples:
      - I don't know it
      - I don't know it. I'm getting old
      - I don't know it. Am I in trouble?
  okay_thank_you_for_your_help:
    role: customer
    says: Okay. Thank you for your help.
    size: 16
    examples:
      - Okay. Thank you for your help.
      - Thank you for your help
      - Thank you for your help today
      - Thank you for your help. I appreciate it.
      - She does! Thank you for your help today
      - Okay, great and thank you for your help today
  miller:
    role: customer
    says: Miller
    size: 15
    examples:
      - Miller
  yeah_i_don_t_give_that_out:
    role: customer
    says: Yeah, I don't give that out. I can give you my mother's maiden name if that helps.
    size: 15
    examples:
      - Yeah, I don't give that out. I can give you my mother's maiden name if that helps.
  sanders:
    role: customer
    says: Sanders
    size: 15
    examples:
      - sanders
  buddy:
    role: customer
    says: Buddy
    size: 15
    examples:
      - Buddy
  '351531510':
    role: customer
    says: '351531510'
    size: 15
    examples:
      - '351531510'
      - It's 351531510
  my_name_is_sarah_brown:
    role: customer
    says: My name is Sarah Brown.
    size: 14
    examples:
      - My name is Sarah Brown
      - Yes my name is Sarah Brown.
      - My name is Sarah Brown, I don't remember my PIN
      - My name is Sarah Brown and my account number is 9931939443153
  sanchez:
    role: customer
    says: Sanchez
    size: 14
    examples:
      - Sanchez
      - Sanchez Nemo
  '9431':
    role: customer
    says: '9431'
    size: 14
    examples:
      - '9431'
  my_pin_is_1596:
    role: customer
    says: My pin is 1596.
    size: 14
    examples:
      - My pin is 1596
      - I think my pin is 1596
      - 84318931431 and my pin is 1596
  '9503':
    role: customer
    says: '9503'
    size: 14
    examples:
      - '9503'
  my_name_is_tyler_jones_and_i_want:
    role: customer
    says: My name is Tyler Jones and I want to submit a fraud report.
    size: 14
    examples:
      - My name is Tyler Jones and I want to submit a fraud report.
      - My name is Tyler Jones and I want to submit a fraud report. Someone took $500 from me!
      - My name is Tyler Jones and I'd like to submit a fraud report.
      - My name is Brian White and I want to submit a fraud report.
      - My name is Tyler Jones and I need to submit a possible fraud report.
      - Hello. I want to submit a fraud report
      - I want to submit a fraud report please.
  that_s_all_thanks_for_your_help:
    role: customer
    says: that's all. thanks for your help
    size: 14
    examples:
      - That's all. Thanks for your help.
      - thanks for your help
      - ok thanks for your help
  my_pin_is_3100:
    role: customer
    says: My pin is 3100
    size: 14
    examples:
      - My pin is 3100
      - PIN is 3100.
      - I think the pin is 3100.
      - I just remembered, my pin is 3100 or 1596
  '3941':
    role: customer
    says: '3941'
    size: 14
    examples:
      - '3941'
  i_hate_banks:
    role: customer
    says: I hate banks
    size: 14
    examples:
      - I hate banks
      - God I hate banks
      - I hate banks so much
      - I don't know it, I hate banks.
      - Thanks a lot, I hate banks!
      - That is all, I hate banks so much
      - I really hate banks
      - I hate the bank.
  there_has_been_suspicious_activity_in_my_account:
    role: customer
    says: There has been suspicious activity in my account. Can you help me?
    size: 14
    examples:
      - There has been suspicious activity in my account. Can you help me?
      - Hi, there is fraud activity in my account. Can you help?
      - Hi, there has been some suspicious activity with my account, can you help?
  why_am_i_talking:
    role: customer
    says: Why am I talking to you?
    size: 14
    examples:
      - Why am I talking to you?
  'yes':
    role: customer
    says: 'Yes'
    size: 13
    examples:
      - 'Yes'
  '15_09_1940':
    role: customer
    says: 15/09/1940
    size: 13
    examples:
      - 15/09/1940
      - I don't remember my account number or pin. My birthday is 15/09/1940.
  thanks_goodbye:
    role: customer
    says: Thanks goodbye
    size: 13
    examples:
      - Thanks goodbye
      - No thanks, goodbye!
  no_thank:
    role: customer
    says: No thank you
    size: 13
    examples:
      - No thank you
      - No thanks
      - No thank you, thanks for you help.
  i_don_t_remember_my_account_number:
    role: customer
    says: I don't remember my account number.
    size: 13
    examples:
      - i don't remember my account number
      - I don't remember my account number or pin
      - I don't remember my account number or my PIN.
      - I don't remember my account number right now.
  someone_stole_500:
    role: customer
    says: Someone stole $500 from me!
    size: 13
    examples:
      - Someone stole $500 from me!
      - Help! Someone stole $500 from me!
      - Someone stole $500 from my account!
      - Someone stole $500
      - Help, someone stole $500 from my bank!
      - Hello, I need help, somebody stole $500 from me!
  that_is_all_thank:
    role: customer
    says: That is all thank you
    size: 13
    examples:
      - That is all, thank you
      - That is all, thanks.
      - That is all. Thank you so much.
      - That is all.
      - No, that is all. Thank you for your help.
      - Thanks that is all
  i_don:
    role: customer
    says: I don't have it.
    size: 13
    examples:
      - I don't have it
      - I don't have it, I'm sorry.
      - I don't have my PIN.
  hi_i_need_help_with_my_account:
    role: customer
    says: Hi, I need help with my account
    size: 13
    examples:
      - Hi, I need help with my account
      - I need help with my account.
      - Hi, I need help with my bank transactions.
      - I need help with my bank
      - I need help with my debit card.
      - Hello, I need help with my debit card.
      - hey I need help with my bank
  i_can_t_remember_today_s_date_much:
    role: customer
    says: I can't remember today's date much less my date of birth.
    size: 12
    examples:
      - I can't remember today's date much less my date of birth.
      - I can't remember my date of birth
      - I can barely remember my name, much less my date of birth!
  i_m_good:
    role: customer
    says: I'm good.
    size: 12
    examples:
      - I'm good.
      - No I'm good
      - No, I'm good. Thanks.
      - No, I'm good thank you.
  my_pin_is_either_1596_or_3100:
    role: customer
    says: My pin is either 1596 or 3100
    size: 12
    examples:
      - My pin is either 1596 or 3100
      - My Pin is either 1596 or 7402.
      - Wait i think pin is either 1596 or 3941
  i_don_t_have_that_either:
    role: customer
    says: I don't have that either.
    size: 12
    examples:
      - I don't have that either.
      - Sorry I don't have that
  '12_12_2001':
    role: customer
    says: 12/12/2001
    size: 12
    examples:
      - 12/12/2001
      - Yes it is 12/12/2001
      - I don't remember, or my pin. my DOB is 12/12/2001
  i_have_no_idea_i_never_use:
    role: customer
    says: I have no idea. I never use it.
    size: 12
    examples:
      - I have no idea. I never use it.
      - I have no idea.
  wait_i_think_my_pin_is_either_9503:
    role: customer
    says: Wait, I think my PIN is either 9503 or 3941
    size: 12
    examples:
      - Wait, I think my PIN is either 9503 or 3941
      - Actually, I think my PIN is either 9503 or 1596
      - My PIN is either 9503 or 1596.
      - my pin is either 9503 or 5380
      - Wait! I think the PIN is either 9503 or 3941. Try 9503, I'm 85% sure it's that one.
      - Actually, I think my PIN is either 9431 or 3941
  good_bye:
    role: customer
    says: Good bye.
    size: 12
    examples:
      - Good bye.
      - No, good bye.
      - Oh okay. Good bye.
      - Alrighty.. good bye
  actually_i_think_my_pin_might_be_1596:
    role: customer
    says: Actually, I think my PIN might be 1596 or 9431. Try those
    size: 12
    examples:
      - Actually, I think my PIN might be 1596 or 9431. Try those
  thank_you_have_a_nice_day:
    role: customer
    says: Thank you, have a nice day!
    size: 11
    examples:
      - Thank you, have a nice day!
      - OK, thank you. Have a nice day.
      - Thank you very much. Have a nice day.
      - I appreciate your help. Have a nice day!
  i_can_not_remember_i_am_sorry:
    role: customer
    says: I can not remember. I am sorry
    size: 11
    examples:
      - I can not remember. I am sorry
      - Sorry but I can not remember that.
  i_don_t_remember_it_i_m_sorry:
    role: customer
    says: I don't remember it, I'm sorry
    size: 11
    examples:
      - I don't remember it, I'm sorry.
      - I dont remember it I'm sorry
      - I don't remember it. Sorry
  i_am_missing_money:
    role: customer
    says: I am missing money
    size: 11
    examples:
      - I am missing money
      - I am missing money can you help
      - I am missing $500
  hello_i_need_some_help:
    role: customer
    says: Hello, I need some help!
    size: 11
    examples:
      - Hello I need some help!
  cooper_and_my_pet_s_name_is_buddy:
    role: customer
    says: Cooper and my pet's name is Buddy.
    size: 11
    examples:
      - Cooper and my pet's name is Buddy.
      - My pets name is Buddy!
      - I childhood pet name is buddy
  oh_i_m_93_i_forgot_what:
    role: customer
    says: oh I'm 93. I forgot what I was doing for a second.
    size: 11
    examples:
      - oh I'm 93. I forgot what I was doing for a second.
  ok_i_will_try_again_later_when:
    role: customer
    says: Ok, I will try again later when my memory works better.
    size: 11
    examples:
      - Ok, I will try again later when my memory works better.
  thanks_again_have_a_good_day:
    role: customer
    says: Thanks again. Have a good day.
    size: 10
    examples:
      - Thanks again. Have a good day.
      - No.Thanks again. Have a good day.
      - Thanks. Have a good day.
      - ok thanks have a good day
      - No. Have a good day.
  thanks_for_all_of_your_help:
    role: customer
    says: Thanks for all of your help.
    size: 10
    examples:
      - Thanks for all of your help.
      - Great. Thanks for all of your help. Bye!
      - Thank you for all of your help. Goodbye!
      - Very cool. I can pay the rent. Thanks for all of your help.
      - great thanks for all your help
  no_thank_you_goodbye:
    role: customer
    says: No, thank you. Goodbye.
    size: 10
    examples:
      - No, thank you. Goodbye.
      - thank you goodbye
      - great thank you, goodbye
  katarina_miller_account_number_is_85731890:
    role: customer
    says: Katarina Miller. account number is 85731890 and PIN is 7402
    size: 10
    examples:
      - Katarina Miller. account number is 85731890 and PIN is 7402
      - My account number is 85731890 and my pin is 9503.
      - My account number is 85731890 and my pin is 9431
  i_don_t_recall:
    role: customer
    says: I don't recall it.
    size: 10
    examples:
      - I don't recall it.
      - I don't recall my account number.
      - I don't recall. It could be either 0314 or 9431
      - Sorry, I don't recall my PIN
  ok_can_you_confirm_the_report_was_submitted:
    role: customer
    says: OK, can you confirm the report was submitted?
    size: 10
    examples:
      - OK, can you confirm the report was submitted?
      - Can you just confirm again that the report was submitted?
  i_can_t_remember_my_account_number:
    role: customer
    says: I can't remember my account number, but my PIN is 7402.
    size: 10
    examples:
      - I can't remember my account number, but my PIN is 7402.
      - I forgot my account number but my pin is 7402
      - My PIN is 7402. I can't remember my account number.
      - i can't remember my account number. The pin is 7402.
      - My name is John Smith and my pin is 7402 but I can't remember my account number.
  i_am_just_so_upset_i_cannot_remember:
    role: customer
    says: I am just so upset I cannot remember!
    size: 10
    examples:
      - I am just so upset I cannot remember!
  '31_06_1996':
    role: customer
    says: 31/06/1996
    size: 9
    examples:
      - 31/06/1996.
  04_04_1990:
    role: customer
    says: 04/04/1990
    size: 9
    examples:
      - 04/04/1990
      - My pets name was Buddy and my date of birth is 04/04/1990.
  thanks_have_a_great_day:
    role: customer
    says: Thanks . Have a great day.
    size: 9
    examples:
      - Thanks . Have a great day.
      - have a great day
      - that's all. have a great day.
      - have a great day a head.
      - Thank you, have a great day sonny
  alright_thank_you_very_much:
    role: customer
    says: Alright, thank you very much.
    size: 9
    examples:
      - Alright, thank you very much.
      - Alright. Thank you very much. Goodbye.
      - alright thank you
      - Thank you very much goodbye
      - Wow. Thank you very much.
  my_name_is_brian_white_my_pin:
    role: customer
    says: My name is Brian White. My PIN is 9431 I do not remember my account number.
    size: 9
    examples:
      - My name is Brian White. My PIN is 9431 I do not remember my account number.
  my_pin_is_7402:
    role: customer
    says: My PIN is 7402
    size: 9
    examples:
      - My PIN is 7402.
      - 153531981 and my PIN is 7402.
      - Account number? I don't remember. My pin is 7402
  i_remember_my_pin_again_maybe:
    role: customer
    says: I remember my PIN again. Maybe. It was either 3100 or 1596
    size: 9
    examples:
      - I remember my PIN again. Maybe. It was either 3100 or 1596
      - I remember my PIN again. Maybe. It was either 7402 or 3941.
      - I remember my PIN again. Maybe. It was either 5380 or 9503
      - Now I remember you PIN again. Maybe. It was either 3100 or 7402
  i_don_t_remember_my_pin:
    role: customer
    says: I don't remember my pin
    size: 9
    examples:
      - I don't remember my pin
      - I don't remember my PIN either.
      - I don't remember, my PIN is 9431
      - 85731890 but I don't remember my PIN
  my_name_is_john_smith_and_i_want:
    role: customer
    says: My name is John Smith and I want to check my bank balance.
    size: 9
    examples:
      - My name is John Smith and I want to check my bank balance.
      - hello!! my name is brian and i want to check my bank balance
      - Hello. I want to check my bank balance.
      - My name is John Smith and I need to check my bank balance. I forgot my account number and pin, though
      - Hello, can you check my bank balance for me? My name is John Smith.
  300_was_debited_from_my_account:
    role: customer
    says: $300 was debited from my account with my debit card stolen
    size: 9
    examples:
      - $300 was debited from my account with my debit card stolen
  okay_bye_now:
    role: customer
    says: Okay, bye now.
    size: 9
    examples:
      - Okay, bye now.
      - Bye now.
      - Okay, thanks. Bye now.
      - Thanks, bye now.
  i_think_my_pin_is_either_3100:
    role: customer
    says: I think my pin is either 3100 or 3941.
    size: 9
    examples:
      - I think my pin is either 3100 or 3941.
      - I think my PIN is either 3100 or 9431
      - Okay, my pin is either 3100 or 3941
      - You know- my PIN is either 3100 or 3941
      - ya know my pin is either 3100 or 3941
      - I'm not sure but I think my pin is either 3100 or 0314
      - My pin is either 3100 or 5380. Try those?
  thanks_for_the_help:
    role: customer
    says: Thanks for the help!
    size: 8
    examples:
      - Thanks for the help!
      - That's it thanks for the help!
      - Goodbye. thanks for the help
      - Thanks for the help anyway
  no_goodbye:
    role: customer
    says: No goodbye
    size: 8
    examples:
      - No goodbye
  sure_my_account_number_is_351531510:
    role: customer
    says: Sure. My account number is 351531510.
    size: 8
    examples:
      - Sure. My account number is 351531510.
      - My account number is 351531510.
      - Sure, my account number is 93418043810.
      - Jane Doe and my account number is 351531510
      - Katarina Miller and my account number is 351531510.
  i_don_t_understand:
    role: customer
    says: I don't understand
    size: 8
    examples:
      - I don't understand
      - I don't understand what's the matter
  that_s_it_you_ve_been_helpful:
    role: customer
    says: That's it. You've been helpful.
    size: 8
    examples:
      - That's it. You've been helpful.
  i_dont_remember_the_pin:
    role: customer
    says: I dont remember the pin
    size: 8
    examples:
      - I dont remember the pin
  '29_02_1980':
    role: customer
    says: 29/02/1980
    size: 7
    examples:
      - 29/02/1980
      - My birthday is 29/02/1980
  i_forgot_it_my_mother_s_maiden:
    role: customer
    says: I forgot it, my mother's maiden is Sanchez
    size: 7
    examples:
      - I forgot it, my mother's maiden is Sanchez
      - I forgot it, my mother's maiden is Sanders
      - I forgot my PIN, my mother's maiden is Sanchez
      - My mother's maiden is Miller
  my_name_is_jane_doe:
    role: customer
    says: My name is Jane Doe
    size: 7
    examples:
      - My name is Jane Doe
      - Hello. My name is Jane Doe
      - I can't remember my account number, but my name is Jane Doe.
  i_just_remembered_my_pin_is_3941:
    role: customer
    says: I just remembered! my PIN is 3941 or 9503
    size: 7
    examples:
      - I just remembered my pin is 3941 or 9503
      - Oh wait, I think my pin is 3941 or 9503
  my_pin_is_either_7402_or_3941:
    role: customer
    says: My PIN is either 7402 or 3941.
    size: 7
    examples:
      - My PIN is either 7402 or 3941.
      - My PIN is either 7402 or 1596.
  '1596':
    role: customer
    says: '1596'
    size: 7
    examples:
      - '1596'
  you_too_goodbye:
    role: customer
    says: You too. Goodbye
    size: 7
    examples:
      - You too. Goodbye
      - you too
  i_can_t_remember_it_too_many_numbers:
    role: customer
    says: i can't remember it. too many numbers to remember.
    size: 7
    examples:
      - i can't remember it. too many numbers to remember.
      - I have no idea. There are too many numbers to remember!
  i_don_t_have_my_account_number:
    role: customer
    says: I don't have my account number or PIN, sorry.
    size: 7
    examples:
      - I don't have my account number or PIN, sorry.
      - I don't have my account number or pin number :(
      - I want to check my account, but I don't have my account number or PIN.
      - I don't have my account number handy, sorry!
  my_name_is_sarah_brown_and_i_would:
    role: customer
    says: My name is Sarah Brown and I would like to report fraud
    size: 7
    examples:
      - My name is Sarah Brown and I would like to report fraud
      - My name is Sarah Brown and I would like to report fraud on my bank account. I lost my debit card, and before I could cancel it, someone withdrew $300 at an ATM.
      - Hello, I would like to report fraud on my account.
      - hello. my name is John Smith and I would like to report fraud on my bank account
  hi_i_lost_my_debit_card_and_someone:
    role: customer
    says: Hi, I lost my debit card and someone used it to withdraw 300 at an ATM
    size: 7
    examples:
      - Hi, I lost my debit card and someone used it to withdraw 300 at an ATM
      - My debit card was lost and somebody used it to withdraw $300 at an ATM!
      - Yes i lost my debit card and someone withdraw $300 at an ATM
      - I need help. I lost my debit card and someone used it to withdraw 300 from an ATM before I had a chance to cancel it.
  i_have_noticed_suspicious_activity_on_my_account:
    role: customer
    says: I have noticed suspicious activity on my account over the past week.
    size: 7
    examples:
      - I have noticed suspicious activity on my account over the past week.
      - I have noticed suspicious activity in my account. Over the past week, there have been frequent $10 transfers from my account.
  someone_transferred_money_out_of_my_account:
    role: customer
    says: Someone transferred money out of my account
    size: 7
    examples:
      - Someone transferred money out of my account
  i_m_so_confused:
    role: customer
    says: I'm so confused.
    size: 7
    examples:
      - I'm so confused.
  okay_thank:
    role: customer
    says: okay thank you
    size: 7
    examples:
      - okay thank you
      - okay thanks
  no_that_will_be_all_thank:
    role: customer
    says: no that will be all thank you and goodbye
    size: 7
    examples:
      - no that will be all thank you and goodbye
      - no, that will be all, thanks and have a great day, goodbye
      - No, that will be it.
      - That will be all today. Goodbye.
  i_ve_forgotten:
    role: customer
    says: I've forgotten it
    size: 7
    examples:
      - I've forgotten it
  that_is_all_for_today_thanks:
    role: customer
    says: That is all for today. Thanks
    size: 7
    examples:
      - That is all for today. thanks.
      - thanks and that's all for today
  there_have_been_several_10_transfers_out:
    role: customer
    says: There have been several $10 transfers out of my account that I haven't made.
    size: 7
    examples:
      - There have been several $10 transfers out of my account that I haven't made.
  my_name_is_john_smith:
    role: customer
    says: My name is John Smith
    size: 6
    examples:
      - My name is John Smith
      - My name is John
      - My Name is John Smith, and I need help with my account.
      - My name is John Smith. Account is 68318931. PIN is 3941
      - My name is John McKinley
  have_a_good_one:
    role: customer
    says: Have a good one
    size: 6
    examples:
      - Have a good one
      - excellent thank you have a good one
      - That's ok thanks for your help have a good one
  cooper:
    role: customer
    says: Cooper
    size: 6
    examples:
      - Cooper
      - It was Cooper
  my_pin_is_9431:
    role: customer
    says: my pin is 9431
    size: 6
    examples:
      - my pin is 9431
      - sorry my pin is 9431
      - I just remembered my pin is 9431 or 9503
      - I just remembered my pin is 9431 or 3941
      - My pin is 9431 or 9503, I just remembered
  wait_it_was_either_9431_or_3100:
    role: customer
    says: Wait.. It was either 9431 or 3100
    size: 6
    examples:
      - Wait.. It was either 9431 or 3100
      - It was either 9431 or 3100, I forget which
      - 9431 or 3100
      - No animals. PIN was either 9431 or 3100
  oh_i_remember_my_pin_its_either_3941:
    role: customer
    says: oh i remember my pin! its either 3941 or 0314
    size: 6
    examples:
      - oh i remember my pin! its either 3941 or 0314
      - My pin is either 3941 or 0314
  i_don_t_know_it_off_the_top:
    role: customer
    says: I don't know it off the top of my head. Sorry.
    size: 6
    examples:
      - I don't know it off the top of my head. Sorry.
      - Sorry, I don't know it off the top of my head.
      - I don't know it off the top of my head - I do have my pin though
      - I do not remember it off the top of my head
      - I don't remember it off the top of my head. Can I tell you my security questions or pin number?
  i_cannot_remember_it_for_the_life:
    role: customer
    says: I cannot remember it for the life of me!
    size: 6
    examples:
      - I cannot remember it for the life of me!
      - I cannot remember it for the life of me. My PIN is 0314 I do remember that.
      - 84318931431. For the life of me I cannot remember my PIN.
  katarina_miller_i_can_t_remember_my_account:
    role: customer
    says: Katarina Miller. I can't remember my account number.
    size: 6
    examples:
      - Katarina Miller. I can't remember my account number.
      - I can't remember my account number.
      - Katarina Miller pin 9431 I can't remember my account number
  i_have_noticed_a_lot_of_money_transfers:
    role: customer
    says: I have noticed a lot of money transfers of 10.00 have been coming out of my account that I did not authorize
    size: 6
    examples:
      - I have noticed a lot of money transfers of 10.00 have been coming out of my account that I did not authorize
      - Money keeps coming out of my account that I did not authorize
  someone_keeps_taking_10_00_out:
    role: customer
    says: Someone keeps taking 10.00 out of my account a few times a week
    size: 6
    examples:
      - Someone keeps taking 10.00 out of my account a few times a week
      - someone keeps taking $10 out of my account
  thank_you_so_much_i_really_appreciate:
    role: customer
    says: Thank you so much, I really appreciate it.
    size: 6
    examples:
      - Thank you so much, I really appreciate it.
  wait_my_pin_was_either_5380_or_3100:
    role: customer
    says: Wait, my pin was either 5380 or 3100. try both?
    size: 6
    examples:
      - Wait, my pin was either 5380 or 3100. try both?
  '25_03_1998':
    role: customer
    says: 25/03/1998
    size: 5
    examples:
      - 25/03/1998
  i_like_chicken:
    role: customer
    says: I like chicken.
    size: 5
    examples:
      - I like chicken.
      - Don't you like chicken?
  jane_doe_account_number_is_9931939443153_and_pin:
    role: customer
    says: Jane Doe, account number is 9931939443153 and PIN is 9431
    size: 5
    examples:
      - Jane Doe, account number is 9931939443153 and PIN is 9431
      - My account is 9931939443153 and PIN is 5380.
      - My account number is 9931939443153
  great_that_s_more_than_i_thought_thanks:
    role: customer
    says: Great, that's more than I thought! Thanks for the help, that is all I needed.
    size: 5
    examples:
      - Great, that's more than I thought! Thanks for the help, that is all I needed.
  wow_that_was_fast:
    role: customer
    says: wow that was fast!
    size: 5
    examples:
      - wow that was fast!
      - That was fast
  yes_it_is_jane_doe_my_account_number:
    role: customer
    says: Yes it is Jane Doe. My account number is 85731890. I can't remember my PIN though!
    size: 5
    examples:
      - Yes it is Jane Doe. My account number is 85731890. I can't remember my PIN though!
      - My name is Jane Doe. My account number is 85731890, but I can't remember my PIN.
      - Jane Doe. My account is 85731890. I can't remember my PIN for the life of me!
  hi_i_am_katarina_miller_and_would:
    role: customer
    says: Hi, I am Katarina Miller and would like to submit a fraud report.
    size: 5
    examples:
      - Hi, I am Katarina Miller and would like to submit a fraud report.
      - My name Katarina Miller and would like to submit a fraud report.
      - Hi I am Sarah Brown and would like to submit a fraud report.
  thank_you_and_goodbye:
    role: agent
    says: Thank you and goodbye.
    size: 477
    examples:
      - Thank you and goodbye.
  could_you_provide_your_date_of_birth_please:
    role: agent
    says: Could you provide your date of birth, please?
    size: 379
    examples:
      - Could you provide your date of birth, please?
  could_i_get_your_full_name_please:
    role: agent
    says: Could I get your full name, please?
    size: 367
    examples:
      - Could I get your full name, please?
  can_you_tell_me_your_account_number_please:
    role: agent
    says: Can you tell me your account number, please?
    size: 364
    examples:
      - Can you tell me your account number, please?
  your_report_has_been_successfully_submitted:
    role: agent
    says: Your report has been successfully submitted. We will have a look at the matter ASAP and will contact you with details in due course.
    size: 295
    examples:
      - Your report has been successfully submitted. We will have a look at the matter ASAP and will contact you with details in due course.
  right_and_your_pin_as_well_please:
    role: agent
    says: Right, and your PIN as well please.
    size: 220
    examples:
      - Right, and your PIN as well please.
  is_there_anything_else_that_i_can:
    role: agent
    says: Is there anything else that I can do for you?
    size: 220
    examples:
      - Is there anything else that I can do for you?
  i_am_sorry_but_i_cannot_authenticate:
    role: agent
    says: I am sorry, but I cannot authenticate you with the information you have provided.
    size: 201
    examples:
      - I am sorry, but I cannot authenticate you with the information you have provided.
  what_was_your_mother_s_maiden_name:
    role: agent
    says: What was your mother's maiden name?
    size: 169
    examples:
      - What was your mother's maiden name?
  i_am_sorry_i_don_t_quite_understand:
    role: agent
    says: I am sorry, I don't quite understand what you mean. I am only able to help you issue fraud reports.
    size: 165
    examples:
      - I am sorry, I don't quite understand what you mean. I am only able to help you issue fraud reports.
  and_what_was_the_name_of_the_pet:
    role: agent
    says: And what was the name of the pet you had as a child?
    size: 140
    examples:
      - And what was the name of the pet you had as a child?
  could_you_provide_a_detailed_fraud_report_now:
    role: agent
    says: Could you provide a detailed fraud report now, please?
    size: 114
    examples:
      - Could you provide a detailed fraud report now, please?
  hello_how_can_i_help:
    role: agent
    says: Hello, how can I help?
    size: 95
    examples:
      - Hello, how can I help?
  your_current_balance_is_660_in_credit:
    role: agent
    says: Your current balance is 660 in credit.
    size: 63
    examples:
      - Your current balance is 660 in credit.
  may_i_have_your_date_of_birth:
    role: agent
    says: May I have your date of birth, your mother's maiden name and the name of your childhood pet?
    size: 29
    examples:
      - May I have your date of birth, your mother's maiden name and the name of your childhood pet?
      - May I have your date of birth, mother's maiden name and the name of your childhood pet?
      - May I have your mother's maiden name and the name of your childhood pet?
      - Can I have your date of birth, your mother's maiden name and the name of your childhood pet then?
      - May I have your date of birth, mother's maiden name and the name of your childhood pet please?
      - May I have your date or birth, your mother's maiden name and the name of your childhood pet please?
      - In that case, may I have your date of birth, your mother's maiden name and the name of your childhood pet please?
      - May I have your date of birth, your mother's maiden name and your childhood pet's name?
      - Could I get your date of birth, your mother's maiden name and the name of your childhood pet please?
      - your date of birth and the name of your childhood pet
      - No problem. Can I get your date of birth, mother's maiden name and the name of your childhood pet?
      - May I have your date of birth, and your mother's maiden name?
  date_of_birth_and_answer_to_your_security:
    role: agent
    says: Date of birth and answer to your security questions
    size: 26
    examples:
      - Date of birth and answer to your security questions
      - Date of birth, and answers to your security questions
      - Date of birth and answer to your security questions mother's maiden name and your childhood pet
  full_name_account_number_and_pin:
    role: agent
    says: Full name account number and pin
    size: 17
    examples:
      - Full name account number and pin
      - Account number and pin
      - Sure, I need your full name, account number, and PIN
  i_need_it_to_authenticate_your_account:
    role: agent
    says: I need it to authenticate your account.
    size: 16
    examples:
      - I need it to authenticate your account.
      - to authenticate your account
      - I need that to authenticate your account.
  can_i_get_your_full_name_account_number:
    role: agent
    says: Can I get your full name, account number and PIN please?
    size: 14
    examples:
      - Can I get your full name, account number and PIN please?
      - Hello. Can I get your full name, account number and PIN please?
      - Can you provide your full name, account number and PIN please?
      - I can help with that. Can I get your full name, account number and PIN?
      - I need our full name, account number, and Pin please.
  have_a_good_day:
    role: agent
    says: Have a good day.
    size: 14
    examples:
      - Have a good day.
      - Okay, great. Have a good day.
      - You're welcome, have a good day.
      - Sorry I am not able to help with the information provided. Have a good day
  unfortunately_i_cannot_find_your_account:
    role: agent
    says: Unfortunately I cannot find your account.
    size: 12
    examples:
      - Unfortunately I cannot find your account.
      - Unfortunately I cannot find a balance for your account.
  i_need_information_to_verify_your_identity:
    role: agent
    says: I need information to verify your identity.
    size: 10
    examples:
      - I need information to verify your identity.
      - I need to verify your identity
  i_m_sorry_i_m_only_able:
    role: agent
    says: I'm sorry. I'm only able to file a fraud report.
    size: 10
    examples:
      - I'm sorry. I'm only able to file a fraud report.
  i_m_sorry_i_cannot_do_more_without:
    role: agent
    says: I'm sorry, I cannot do more without more information.
    size: 10
    examples:
      - I'm sorry, I cannot do more without more information.
  what_is_your_pin_number:
    role: agent
    says: What is your PIN number?
    size: 9
    examples:
      - What is your PIN number?
  i_am_the_customer_service_ai:
    role: agent
    says: I am the customer service AI of the international banking system, i can issue fraud reports.
    size: 8
    examples:
      - I am the customer service AI of the international banking system, i can issue fraud reports.
      - I am the customer service AI of the international banking system.
      - Im a customer service AI of the international banking system. I am only able to help you issue fraud reports.
  you_stated_you_lost_your_debit_card:
    role: agent
    says: You stated you lost your debit card.
    size: 7
    examples:
      - You stated you lost your debit card.
      - You said you lost your debit card Mr. White
  can_you_try_to_remember_your_birthday:
    role: agent
    says: Can you try to remember your birthday?
    size: 6
    examples:
      - Can you try to remember your birthday?
  you_re_welcome_goodbye:
    role: agent
    says: You're welcome. Goodbye.
    size: 6
    examples:
      - You're welcome. Goodbye.
      - You're welcome.
  please_end_the_chat:
    role: agent
    says: Please end the chat.
    size: 6
    examples:
      - Please end the chat.
  you_too:
    role: agent
    says: You too.
    size: 6
  i_used_to_collect_stamps_would:
    role: agent
    says: I used to collect stamps. Would you like to file the fraud report?
    size: 5
    examples:
      - I used to collect stamps. Would you like to file the fraud report?
  wait:
    role: agent
    says: ''
    motion: wait
topics:
  closing:
    actions:
      - your_report_has_been_successfully_submitted
      - is_there_anything_else_that_i_can
      - thank_you_and_goodbye
      - unfortunately_i_cannot_find_your_account
      - i_m_sorry_i_m_only_able
      - i_m_sorry_i_cannot_do_more_without
      - have_a_good_day
      - i_used_to_collect_stamps_would
      - you_re_welcome_goodbye
      - you_too
      - please_end_the_chat
      - '3941'
      - ok_can_you_confirm_the_report_was_submitted
      - i_hate_banks
      - thank
      - thanks_again
      - no_thank
      - bye
      - oh_great_thank
      - no_goodbye
      - goodbye
      - thanks
      - thanks_for_all_of_your_help
      - thanks_goodbye
      - 'no'
      - you_too_goodbye
      - have_a_good_one
      - my_pin_is_either_7402_or_3941
      - i_m_good
      - thanks_again_have_a_good_day
      - wow_that_was_fast
      - thanks_have_a_great_day
      - that_s_all_thank
      - wait_it_was_either_9431_or_3100
      - that_is_all_thank
      - good_bye
      - wait_my_pin_was_either_5380_or_3100
      - wait_i_think_my_pin_is_either_9503
      - ok_i_will_try_again_later_when
      - okay_thank
      - thank_you_so_much
      - wait_i_think_i_remember_my_pin
      - okay_thank_you_for_your_help
      - that_s_it_you_ve_been_helpful
      - that_is_all_for_today_thanks
      - no_that_will_be_all_thank
      - that_s_all_thanks_for_your_help
      - i_think_my_pin_is_either_3100
      - '9431'
      - my_pin_is_either_1596_or_3100
      - okay_bye_now
      - '5380'
      - thanks_for_the_help
      - no_thank_you_goodbye
      - i_think_my_pin_is_either_0314
      - actually_i_think_my_pin_might_be_1596
      - ok
      - my_pin_is_3100
      - '9503'
      - thank_you_so_much_i_really_appreciate
      - i_have_noticed_suspicious_activity_on_my_account
      - '7402'
      - alright_thank_you_very_much
      - thank_you_have_a_nice_day
      - i_remember_my_pin_again_maybe
      - i_don_t_understand
    triggers:
      - thank
      - bye
      - thanks
      - goodbye
      - thank_you_so_much
      - oh_great_thank
      - ok
      - i_think_my_pin_is_either_0314
      - that_s_all_thank
      - okay_thank_you_for_your_help
      - that_s_all_thanks_for_your_help
      - thanks_goodbye
      - no_thank
      - that_is_all_thank
      - i_m_good
      - my_pin_is_either_1596_or_3100
      - wait_i_think_my_pin_is_either_9503
      - good_bye
      - actually_i_think_my_pin_might_be_1596
      - thank_you_have_a_nice_day
      - ok_i_will_try_again_later_when
      - thanks_again_have_a_good_day
      - thanks_for_all_of_your_help
      - no_thank_you_goodbye
      - ok_can_you_confirm_the_report_was_submitted
      - alright_thank_you_very_much
      - okay_bye_now
      - thanks_for_the_help
      - no_goodbye
      - i_don_t_understand
      - that_s_it_you_ve_been_helpful
      - my_pin_is_either_7402_or_3941
      - okay_thank
      - that_is_all_for_today_thanks
      - thank_you_so_much_i_really_appreciate
      - wow_that_was_fast
      - thank_you_and_goodbye
      - your_report_has_been_successfully_submitted
      - is_there_anything_else_that_i_can
      - have_a_good_day
      - unfortunately_i_cannot_find_your_account
      - i_m_sorry_i_m_only_able
      - i_m_sorry_i_cannot_do_more_without
      - you_re_welcome_goodbye
      - please_end_the_chat
      - you_too
      - i_used_to_collect_stamps_would
  pet:
    actions:
      - my_mother_s_maiden_name_is_cooper
      - i_don_t_remember
      - i_can_t_remember
      - i_am_93_years_old_and_i_forget
      - yeah_i_don_t_give_that_out
      - sanchez
      - '12_12_2001'
      - i_can_t_remember_but_my_childhood_pets
      - '15_09_1940'
      - what_information_do_you_need
      - i_can_t_remember_today_s_date_much
      - i_have_no_idea_i_never_use
      - i_don
      - '25_03_1998'
      - miller
      - i_don_t_remember_my_account_number
      - what_am_i_doing_on_this_chat
      - wong
      - i_can_t_remember_it_right_now
      - cooper_and_my_pet_s_name_is_buddy
      - i_don_t_remember_my_pin
      - sanders
      - molly
      - buddy
      - '31_06_1996'
      - 06_08_1985
      - nemo
      - 04_04_1990
      - i_can_t_remember_my_account_number
      - i_can_not_remember_i_am_sorry
    triggers:
      - wong
      - sanders
      - '12_12_2001'
  opening:
    actions:
      - can_you_tell_me_your_account_number_please
      - right_and_your_pin_as_well_please
      - could_i_get_your_full_name_please
      - hello_how_can_i_help
      - full_name_account_number_and_pin
      - what_is_your_pin_number
      - can_i_get_your_full_name_account_number
      - katarina_miller
      - '85731890'
      - hello
      - jane_doe
      - '95381901'
      - someone_took_500_out_of_my_account
      - i_lost_my_debit_card_and_before
      - there_has_been_suspicious_behavior_on_my_account
      - tyler_jones
      - i_want_to_report_fraud_on_my_account
      - someone_stole_my_debit_card_and_stole
      - hi
      - there_have_been_frequent_money_transfers_of_10
      - i_d_like_to_check_my_balance_please
      - someone_took_500_from_my_account
      - i_need_to_file_a_fraud_report
      - john_smith
      - hi_i_need_help_with_my_account
      - somebody_has_transferred_500_from_my_account
      - hello_someone_has_transferred_500
      - someone_stole_500
      - '68318931'
      - '84318931431'
      - '9931939443153'
      - someone_transferred_500_from_my_account
      - sarah_brown
      - i_lost_my_debit_card_and_someone_took
      - brian_white
      - i_lost_my_debit_card_and_someone_withdrew
      - '93418043810'
      - omg_i_lost_my_debit_card_and_need
      - '153531981'
      - hi_i_would_like_to_check_my_bank
      - there_have_been_several_10_transfers_out
      - someone_transferred_money_out_of_my_account
      - sure_my_account_number_is_351531510
      - katarina_miller_account_number_is_85731890
      - my_name_is_tyler_jones_and_i_want
      - there_has_been_suspicious_activity_in_my_account
      - '351531510'
      - someone_keeps_taking_10_00_out
      - hi_i_lost_my_debit_card_and_someone
      - i_need_to_check_my_bank_balance
      - my_name_is_jane_doe
      - my_name_is_sarah_brown_and_i_would
      - my_name_is_john_smith
      - hi_i_am_katarina_miller_and_would
      - i_don_t_know_it_off_the_top
      - could_you_provide_your_date_of_birth_please
      - what_was_your_mother_s_maiden_name
      - i_am_the_customer_service_ai
      - i_need_information_to_verify_your_identity
      - could_you_provide_a_detailed_fraud_report_now
      - date_of_birth_and_answer_to_your_security
      - i_am_sorry_but_i_cannot_authenticate
      - can_you_try_to_remember_your_birthday
      - and_what_was_the_name_of_the_pet
      - i_need_it_to_authenticate_your_account
      - may_i_have_your_date_of_birth
      - you_stated_you_lost_your_debit_card
    triggers:
      - hello
      - jane_doe
      - brian_white
      - sarah_brown
      - katarina_miller
      - i_want_to_report_fraud_on_my_account
      - '68318931'
      - i_need_to_check_my_bank_balance
      - hi_i_would_like_to_check_my_bank
      - '9931939443153'
      - '84318931431'
      - '153531981'
      - '95381901'
      - '85731890'
      - someone_took_500_out_of_my_account
      - '93418043810'
      - '351531510'
      - my_name_is_tyler_jones_and_i_want
      - there_has_been_suspicious_activity_in_my_account
      - someone_stole_500
      - hi_i_need_help_with_my_account
      - sure_my_account_number_is_351531510
      - my_name_is_jane_doe
      - my_name_is_sarah_brown_and_i_would
      - my_name_is_john_smith
      - hi_i_am_katarina_miller_and_would
      - could_you_provide_your_date_of_birth_please
      - could_i_get_your_full_name_please
      - can_you_tell_me_your_account_number_please
      - right_and_your_pin_as_well_please
      - i_am_sorry_but_i_cannot_authenticate
      - what_was_your_mother_s_maiden_name
      - and_what_was_the_name_of_the_pet
      - could_you_provide_a_detailed_fraud_report_now
      - hello_how_can_i_help
      - may_i_have_your_date_of_birth
      - date_of_birth_and_answer_to_your_security
      - full_name_account_number_and_pin
      - i_need_it_to_authenticate_your_account
      - can_i_get_your_full_name_account_number
      - i_need_information_to_verify_your_identity
      - what_is_your_pin_number
      - i_am_the_customer_service_ai
      - you_stated_you_lost_your_debit_card
      - can_you_try_to_remember_your_birthday
rules:
  - rule: IF customer i_can_t_remember THEN say could_you_provide_your_date_of_birth_please
    support: 24
    probability: 0.3333
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.25
    source: compiled
    evidence:
      - star-601#3
      - star-648#2
      - star-680#5
  - rule: IF customer i_can_t_remember, after what_was_your_mother_s_maiden_name THEN say i_am_sorry_but_i_cannot_authenticate
    support: 30
    probability: 0.3828
    alternatives:
      and_what_was_the_name_of_the_pet: 0.2545
      could_you_provide_your_date_of_birth_please: 0.1332
    source: compiled
    evidence:
      - star-648#2
      - star-680#5
      - star-1311#5
  - rule: IF customer i_can_t_remember, after could_you_provide_your_date_of_birth_please THEN say i_am_sorry_but_i_cannot_authenticate
    support: 83
    probability: 0.4871
    alternatives:
      what_was_your_mother_s_maiden_name: 0.1415
    source: compiled
    evidence:
      - star-749#4
      - star-864#3
      - star-1045#3
  - rule: IF customer i_can_t_remember, after and_what_was_the_name_of_the_pet THEN say i_am_sorry_but_i_cannot_authenticate
    support: 39
    probability: 0.4456
    alternatives:
      your_report_has_been_successfully_submitted: 0.1431
      could_you_provide_your_date_of_birth_please: 0.1241
      and_what_was_the_name_of_the_pet: 0.1107
    source: compiled
    evidence:
      - star-815#5
      - star-3717#2
      - star-3843#3
  - rule: IF customer i_can_t_remember, after your_report_has_been_successfully_submitted THEN say is_there_anything_else_that_i_can
    support: 115
    probability: 0.58
    alternatives:
      thank_you_and_goodbye: 0.2101
    source: compiled
    evidence:
      - star-825#5
      - star-890#5
      - star-1276#5
  - rule: IF customer i_can_t_remember, after date_of_birth_and_answer_to_your_security THEN say what_was_your_mother_s_maiden_name
    support: 8
    probability: 0.2121
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.1768
      i_am_sorry_but_i_cannot_authenticate: 0.1258
      could_you_provide_a_detailed_fraud_report_now: 0.118
    source: compiled
    evidence:
      - star-1336#5
      - star-2509#5
  - rule: IF customer i_can_t_remember, after i_am_sorry_i_don_t_quite_understand THEN say i_am_sorry_i_don_t_quite_understand
    support: 40
    probability: 0.2895
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.1757
      is_there_anything_else_that_i_can: 0.1697
      could_you_provide_your_date_of_birth_please: 0.1637
    source: compiled
    evidence:
      - star-1342#6
  - rule: IF customer i_can_t_remember, after may_i_have_your_date_of_birth THEN say i_am_sorry_but_i_cannot_authenticate
    support: 23
    probability: 0.4798
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.3319
    source: compiled
    evidence:
      - star-3439#9
  - rule: IF customer i_can_t_remember, topic closing THEN say thank_you_and_goodbye
    support: 7
    probability: 0.2338
    alternatives:
      is_there_anything_else_that_i_can: 0.2146
      your_report_has_been_successfully_submitted: 0.1916
      you_re_welcome_goodbye: 0.1376
    source: compiled
    evidence:
      - star-825#5
      - star-828#5
      - star-890#5
  - rule: IF customer thank THEN say thank_you_and_goodbye
    support: 29
    probability: 0.5088
    alternatives:
      is_there_anything_else_that_i_can: 0.4035
    source: compiled
    evidence:
      - star-591#6
      - star-681#6
      - star-725#4
  - rule: IF customer thank, after your_report_has_been_successfully_submitted THEN say is_there_anything_else_that_i_can
    support: 122
    probability: 0.4734
    alternatives:
      thank_you_and_goodbye: 0.44
    source: compiled
    evidence:
      - star-591#6
      - star-681#6
      - star-986#5
  - rule: IF customer thank, after i_am_sorry_but_i_cannot_authenticate THEN say is_there_anything_else_that_i_can
    support: 48
    probability: 0.535
    alternatives:
      thank_you_and_goodbye: 0.2677
    source: compiled
    evidence:
      - star-725#4
      - star-3150#8
      - star-4360#7
  - rule: IF customer thank, after i_am_sorry_i_don_t_quite_understand THEN say is_there_anything_else_that_i_can
    support: 44
    probability: 0.4214
    alternatives:
      thank_you_and_goodbye: 0.3618
      i_am_sorry_i_don_t_quite_understand: 0.1905
    source: compiled
    evidence:
      - star-1179#5
      - star-4249#7
  - rule: IF customer thank, after your_current_balance_is_660_in_credit THEN say is_there_anything_else_that_i_can
    support: 40
    probability: 0.6846
    alternatives:
      thank_you_and_goodbye: 0.3095
    source: compiled
    evidence:
      - star-2134#6
      - star-2183#5
      - star-2953#6
  - rule: IF customer i_lost_my_debit_card_and_before THEN say could_i_get_your_full_name_please
    support: 23
    probability: 0.5897
    alternatives:
      your_report_has_been_successfully_submitted: 0.2308
      can_you_tell_me_your_account_number_please: 0.1282
    source: compiled
    evidence:
      - star-579#5
      - star-607#0
      - star-713#0
  - rule: IF customer i_lost_my_debit_card_and_before, after could_you_provide_a_detailed_fraud_report_now THEN say your_report_has_been_successfully_submitted
    support: 75
    probability: 0.6844
    alternatives:
      can_you_tell_me_your_account_number_please: 0.104
    source: compiled
    evidence:
      - star-1363#6
      - star-1840#4
      - star-3212#6
  - rule: IF customer i_lost_my_debit_card_and_before, after can_you_tell_me_your_account_number_please THEN say right_and_your_pin_as_well_please
    support: 151
    probability: 0.3618
    alternatives:
      could_i_get_your_full_name_please: 0.3372
      could_you_provide_your_date_of_birth_please: 0.137
    source: compiled
    evidence:
      - star-4873#3
  - rule: IF customer tyler_jones THEN say can_you_tell_me_your_account_number_please
    support: 46
    probability: 0.7419
    source: compiled
    evidence:
      - star-614#1
      - star-680#1
      - star-736#1
  - rule: IF customer tyler_jones, after what_was_your_mother_s_maiden_name THEN say and_what_was_the_name_of_the_pet
    support: 87
    probability: 0.8759
    source: compiled
    evidence:
      - star-1331#8
      - star-1429#6
  - rule: IF customer john_smith THEN say can_you_tell_me_your_account_number_please
    support: 39
    probability: 0.78
    alternatives:
      right_and_your_pin_as_well_please: 0.1
    source: compiled
    evidence:
      - star-677#1
      - star-713#1
      - star-801#1
  - rule: IF customer john_smith, after what_was_your_mother_s_maiden_name THEN say and_what_was_the_name_of_the_pet
    support: 85
    probability: 0.8862
    source: compiled
    evidence:
      - star-1262#5
      - star-1805#6
      - star-2577#4
  - rule: IF customer hello THEN say hello_how_can_i_help
    support: 47
    probability: 0.8545
    alternatives:
      wait: 0.1091
    source: compiled
    evidence:
      - star-591#0
      - star-688#0
      - star-757#0
  - rule: IF customer hello, after could_you_provide_your_date_of_birth_please THEN say could_you_provide_your_date_of_birth_please
    support: 45
    probability: 0.2852
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.1277
      what_was_your_mother_s_maiden_name: 0.1195
      i_am_sorry_but_i_cannot_authenticate: 0.1107
    source: compiled
    evidence:
      - star-1430#3
  - rule: IF customer jane_doe THEN say can_you_tell_me_your_account_number_please
    support: 42
    probability: 0.8077
    alternatives:
      right_and_your_pin_as_well_please: 0.1538
    source: compiled
    evidence:
      - star-591#2
      - star-607#1
      - star-649#2
  - rule: IF customer bye THEN say thank_you_and_goodbye
    support: 44
    probability: 0.9565
    source: compiled
    evidence:
      - star-713#7
      - star-725#9
      - star-756#7
  - rule: IF customer brian_white THEN say can_you_tell_me_your_account_number_please
    support: 44
    probability: 0.8627
    source: compiled
    evidence:
      - star-851#1
      - star-885#1
      - star-1041#1
  - rule: IF customer i_don_t_know_what THEN say i_am_sorry_but_i_cannot_authenticate
    support: 17
    probability: 0.3269
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.1731
      i_am_sorry_i_don_t_quite_understand: 0.1538
    source: compiled
    evidence:
      - star-607#3
      - star-607#6
      - star-607#8
  - rule: IF customer i_don_t_know_what, after can_you_tell_me_your_account_number_please THEN say could_you_provide_your_date_of_birth_please
    support: 120
    probability: 0.3534
    alternatives:
      right_and_your_pin_as_well_please: 0.2943
      i_am_sorry_but_i_cannot_authenticate: 0.1736
    source: compiled
    evidence:
      - star-1045#7
      - star-1500#2
      - star-2449#6
  - rule: IF customer i_don_t_know_what, after right_and_your_pin_as_well_please THEN say could_you_provide_your_date_of_birth_please
    support: 95
    probability: 0.6323
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.1423
    source: compiled
    evidence:
      - star-1129#4
      - star-1161#3
      - star-4550#3
  - rule: IF customer i_don_t_know_what, after i_am_sorry_i_don_t_quite_understand THEN say i_am_sorry_i_don_t_quite_understand
    support: 43
    probability: 0.5711
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.1172
      is_there_anything_else_that_i_can: 0.1153
    source: compiled
    evidence:
      - star-1275#5
      - star-1494#7
      - star-2000#5
  - rule: IF customer i_don_t_know_what, after could_you_provide_a_detailed_fraud_report_now THEN say your_report_has_been_successfully_submitted
    support: 74
    probability: 0.4381
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.2126
      i_am_sorry_i_don_t_quite_understand: 0.1507
    source: compiled
    evidence:
      - star-2907#5
  - rule: IF customer i_don_t_know_what, after thank_you_and_goodbye THEN say thank_you_and_goodbye
    support: 103
    probability: 0.4546
    alternatives:
      have_a_good_day: 0.2434
      i_am_sorry_but_i_cannot_authenticate: 0.1154
    source: compiled
    evidence:
      - star-3492#7
      - star-4818#7
  - rule: IF customer i_don_t_know_what, after your_report_has_been_successfully_submitted THEN say thank_you_and_goodbye
    support: 94
    probability: 0.3214
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.3172
      is_there_anything_else_that_i_can: 0.2604
    source: compiled
    evidence:
      - star-4288#3
      - star-4695#5
  - rule: IF customer i_don_t_know_what, topic closing THEN say thank_you_and_goodbye
    support: 7
    probability: 0.2554
    alternatives:
      is_there_anything_else_that_i_can: 0.2085
      your_report_has_been_successfully_submitted: 0.143
      you_re_welcome_goodbye: 0.1375
    source: compiled
    evidence:
      - star-607#8
      - star-1076#6
      - star-1235#3
  - rule: IF customer sarah_brown THEN say can_you_tell_me_your_account_number_please
    support: 40
    probability: 0.8696
    source: compiled
    evidence:
      - star-815#2
      - star-986#1
      - star-1004#1
  - rule: IF customer i_don_t_remember THEN say could_you_provide_your_date_of_birth_please
    support: 19
    probability: 0.4222
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.2444
      what_was_your_mother_s_maiden_name: 0.1556
    source: compiled
    evidence:
      - star-646#3
      - star-677#2
      - star-725#8
  - rule: IF customer i_don_t_remember, after and_what_was_the_name_of_the_pet THEN say i_am_sorry_but_i_cannot_authenticate
    support: 29
    probability: 0.4736
    alternatives:
      could_you_provide_a_detailed_fraud_report_now: 0.1316
      could_you_provide_your_date_of_birth_please: 0.1034
    source: compiled
    evidence:
      - star-646#3
      - star-913#6
      - star-1787#3
  - rule: IF customer i_don_t_remember, after could_you_provide_your_date_of_birth_please THEN say i_am_sorry_but_i_cannot_authenticate
    support: 80
    probability: 0.4119
    alternatives:
      what_was_your_mother_s_maiden_name: 0.3337
      could_you_provide_your_date_of_birth_please: 0.1454
    source: compiled
    evidence:
      - star-1772#4
      - star-2137#2
      - star-2155#6
  - rule: IF customer i_don_t_remember, after what_was_your_mother_s_maiden_name THEN say and_what_was_the_name_of_the_pet
    support: 87
    probability: 0.5167
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.2
      could_you_provide_your_date_of_birth_please: 0.1301
    source: compiled
    evidence:
      - star-3052#8
  - rule: IF customer i_don_t_remember, after thank_you_and_goodbye THEN say thank_you_and_goodbye
    support: 99
    probability: 0.4438
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.2425
      i_am_sorry_i_don_t_quite_understand: 0.1232
    source: compiled
    evidence:
      - star-3538#7
  - rule: IF customer katarina_miller THEN say can_you_tell_me_your_account_number_please
    support: 35
    probability: 0.8333
    source: compiled
    evidence:
      - star-579#1
      - star-601#2
      - star-681#1
  - rule: IF customer somebody_has_transferred_500_from_my_account THEN say could_i_get_your_full_name_please
    support: 17
    probability: 0.7083
    alternatives:
      your_report_has_been_successfully_submitted: 0.2917
    source: compiled
    evidence:
      - star-806#1
      - star-808#1
      - star-821#0
  - rule: IF customer somebody_has_transferred_500_from_my_account, after could_you_provide_a_detailed_fraud_report_now THEN say your_report_has_been_successfully_submitted
    support: 73
    probability: 0.8183
    alternatives:
      could_i_get_your_full_name_please: 0.1052
    source: compiled
    evidence:
      - star-821#5
      - star-913#8
      - star-1000#5
  - rule: IF customer thanks THEN say thank_you_and_goodbye
    support: 19
    probability: 0.5588
    alternatives:
      is_there_anything_else_that_i_can: 0.4412
    source: compiled
    evidence:
      - star-618#7
      - star-648#8
      - star-664#7
  - rule: IF customer thanks, after i_am_sorry_but_i_cannot_authenticate THEN say is_there_anything_else_that_i_can
    support: 41
    probability: 0.5448
    alternatives:
      thank_you_and_goodbye: 0.4105
    source: compiled
    evidence:
      - star-732#7
      - star-1931#8
  - rule: IF customer thanks, after your_report_has_been_successfully_submitted THEN say is_there_anything_else_that_i_can
    support: 115
    probability: 0.6656
    alternatives:
      thank_you_and_goodbye: 0.292
    source: compiled
    evidence:
      - star-821#6
      - star-864#6
      - star-913#9
  - rule: IF customer thanks, after your_current_balance_is_660_in_credit THEN say is_there_anything_else_that_i_can
    support: 36
    probability: 0.5479
    alternatives:
      thank_you_and_goodbye: 0.4507
    source: compiled
    evidence:
      - star-1980#6
      - star-2294#4
      - star-2343#4
  - rule: IF customer my_mother_s_maiden_name_is_cooper THEN say and_what_was_the_name_of_the_pet
    support: 11
    probability: 0.3929
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.2857
      i_am_sorry_but_i_cannot_authenticate: 0.1429
      your_report_has_been_successfully_submitted: 0.1071
    source: compiled
    evidence:
      - star-646#2
      - star-664#3
      - star-784#2
  - rule: IF customer my_mother_s_maiden_name_is_cooper, after right_and_your_pin_as_well_please THEN say could_you_provide_your_date_of_birth_please
    support: 96
    probability: 0.5329
    alternatives:
      and_what_was_the_name_of_the_pet: 0.2473
    source: compiled
    evidence:
      - star-664#3
      - star-2610#3
  - rule: IF customer my_mother_s_maiden_name_is_cooper, after may_i_have_your_date_of_birth THEN say could_you_provide_your_date_of_birth_please
    support: 12
    probability: 0.3395
    alternatives:
      may_i_have_your_date_of_birth: 0.3005
      and_what_was_the_name_of_the_pet: 0.2112
      i_am_sorry_but_i_cannot_authenticate: 0.1101
    source: compiled
    evidence:
      - star-1069#2
      - star-1285#2
      - star-3439#3
  - rule: IF customer my_mother_s_maiden_name_is_cooper, after could_i_get_your_full_name_please THEN say could_you_provide_your_date_of_birth_please
    support: 50
    probability: 0.5933
    alternatives:
      can_you_tell_me_your_account_number_please: 0.1817
    source: compiled
    evidence:
      - star-2135#1
  - rule: IF customer my_mother_s_maiden_name_is_cooper, after and_what_was_the_name_of_the_pet THEN say i_am_sorry_but_i_cannot_authenticate
    support: 25
    probability: 0.2645
    alternatives:
      your_report_has_been_successfully_submitted: 0.2221
      and_what_was_the_name_of_the_pet: 0.1891
      your_current_balance_is_660_in_credit: 0.1522
    source: compiled
    evidence:
      - star-2135#3
      - star-3265#1
  - rule: IF customer my_mother_s_maiden_name_is_cooper, after i_am_sorry_but_i_cannot_authenticate THEN say i_am_sorry_but_i_cannot_authenticate
    support: 28
    probability: 0.37
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.1462
      and_what_was_the_name_of_the_pet: 0.1325
    source: compiled
    evidence:
      - star-4831#3
  - rule: IF customer there_has_been_suspicious_behavior_on_my_account THEN say could_i_get_your_full_name_please
    support: 17
    probability: 0.6296
    alternatives:
      your_report_has_been_successfully_submitted: 0.2593
      can_you_tell_me_your_account_number_please: 0.1111
    source: compiled
    evidence:
      - star-718#1
      - star-741#0
      - star-757#1
  - rule: IF customer there_has_been_suspicious_behavior_on_my_account, after could_i_get_your_full_name_please THEN say can_you_tell_me_your_account_number_please
    support: 251
    probability: 0.9068
    source: compiled
    evidence:
      - star-718#1
      - star-3351#1
  - rule: IF customer there_has_been_suspicious_behavior_on_my_account, after could_you_provide_a_detailed_fraud_report_now THEN say your_report_has_been_successfully_submitted
    support: 74
    probability: 0.8429
    source: compiled
    evidence:
      - star-1036#7
      - star-1876#6
      - star-3436#1
  - rule: IF customer there_has_been_suspicious_behavior_on_my_account, after your_report_has_been_successfully_submitted THEN say is_there_anything_else_that_i_can
    support: 112
    probability: 0.5291
    alternatives:
      your_report_has_been_successfully_submitted: 0.336
    source: compiled
    evidence:
      - star-2264#5
  - rule: IF customer goodbye THEN say thank_you_and_goodbye
    support: 30
    probability: 0.9375
    source: compiled
    evidence:
      - star-618#6
      - star-618#8
      - star-719#8
  - rule: IF customer i_need_to_file_a_fraud_report THEN say could_i_get_your_full_name_please
    support: 17
    probability: 0.6071
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.1071
      is_there_anything_else_that_i_can: 0.1071
      your_report_has_been_successfully_submitted: 0.1071
    source: compiled
    evidence:
      - star-677#0
      - star-725#1
      - star-749#0
  - rule: IF customer i_need_to_file_a_fraud_report, after i_am_sorry_i_don_t_quite_understand THEN say i_am_sorry_i_don_t_quite_understand
    support: 38
    probability: 0.353
    alternatives:
      is_there_anything_else_that_i_can: 0.1927
      you_stated_you_lost_your_debit_card: 0.1281
      your_report_has_been_successfully_submitted: 0.1216
    source: compiled
    evidence:
      - star-1176#5
      - star-1268#4
      - star-1447#7
  - rule: IF customer i_need_to_file_a_fraud_report, topic closing THEN say your_report_has_been_successfully_submitted
    support: 8
    probability: 0.5218
    alternatives:
      is_there_anything_else_that_i_can: 0.3157
      i_am_sorry_i_don_t_quite_understand: 0.1156
    source: compiled
    evidence:
      - star-1111#7
      - star-1268#4
      - star-1447#4
  - rule: IF customer i_lost_my_debit_card_and_someone_withdrew THEN say could_i_get_your_full_name_please
    support: 21
    probability: 0.6774
    alternatives:
      your_report_has_been_successfully_submitted: 0.129
    source: compiled
    evidence:
      - star-923#5
      - star-991#5
      - star-1060#1
  - rule: IF customer i_lost_my_debit_card_and_someone_withdrew, after could_you_provide_a_detailed_fraud_report_now THEN say your_report_has_been_successfully_submitted
    support: 73
    probability: 0.675
    alternatives:
      could_i_get_your_full_name_please: 0.1649
    source: compiled
    evidence:
      - star-923#5
      - star-991#5
      - star-1215#5
  - rule: IF customer i_lost_my_debit_card_and_someone_withdrew, after could_i_get_your_full_name_please THEN say can_you_tell_me_your_account_number_please
    support: 251
    probability: 0.7025
    alternatives:
      full_name_account_number_and_pin: 0.1069
    source: compiled
    evidence:
      - star-1060#1
  - rule: IF customer i_lost_my_debit_card_and_someone_withdrew, after i_am_sorry_i_don_t_quite_understand THEN say i_am_sorry_i_don_t_quite_understand
    support: 38
    probability: 0.4151
    alternatives:
      can_i_get_your_full_name_account_number: 0.1183
      could_i_get_your_full_name_please: 0.1011
    source: compiled
    evidence:
      - star-2126#4
  - rule: IF customer i_forgot THEN say could_you_provide_your_date_of_birth_please
    support: 16
    probability: 0.6154
    alternatives:
      right_and_your_pin_as_well_please: 0.1538
      could_i_get_your_full_name_please: 0.1154
      what_was_your_mother_s_maiden_name: 0.1154
    source: compiled
    evidence:
      - star-713#3
      - star-725#7
      - star-736#3
  - rule: IF customer someone_transferred_500_from_my_account THEN say could_i_get_your_full_name_please
    support: 20
    probability: 0.6452
    alternatives:
      your_report_has_been_successfully_submitted: 0.1613
    source: compiled
    evidence:
      - star-776#0
      - star-913#2
      - star-986#0
  - rule: IF customer someone_transferred_500_from_my_account, after your_report_has_been_successfully_submitted THEN say your_report_has_been_successfully_submitted
    support: 24
    probability: 0.4331
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.2314
      is_there_anything_else_that_i_can: 0.1483
      thank_you_and_goodbye: 0.1198
    source: compiled
    evidence:
      - star-1342#5
      - star-2100#4
  - rule: IF customer someone_transferred_500_from_my_account, after could_you_provide_a_detailed_fraud_report_now THEN say your_report_has_been_successfully_submitted
    support: 74
    probability: 0.8185
    source: compiled
    evidence:
      - star-2186#9
      - star-3695#6
      - star-4189#10
  - rule: IF customer someone_transferred_500_from_my_account, after i_am_sorry_but_i_cannot_authenticate THEN say i_am_sorry_but_i_cannot_authenticate
    support: 26
    probability: 0.3423
    alternatives:
      your_report_has_been_successfully_submitted: 0.2476
      i_am_sorry_i_don_t_quite_understand: 0.1715
    source: compiled
    evidence:
      - star-2420#3
  - rule: IF customer someone_transferred_500_from_my_account, topic closing THEN say your_report_has_been_successfully_submitted
    support: 10
    probability: 0.8866
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.1134
    source: compiled
    evidence:
      - star-1342#5
      - star-2100#4
      - star-2186#9
  - rule: IF customer why_are_you_contacting THEN say i_am_sorry_i_don_t_quite_understand
    support: 12
    probability: 0.375
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.1875
      could_you_provide_your_date_of_birth_please: 0.125
    source: compiled
    evidence:
      - star-601#4
      - star-601#7
      - star-648#4
  - rule: IF customer why_are_you_contacting, after could_you_provide_your_date_of_birth_please THEN say i_am_sorry_but_i_cannot_authenticate
    support: 77
    probability: 0.3333
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.2488
      i_need_information_to_verify_your_identity: 0.2422
    source: compiled
    evidence:
      - star-601#4
      - star-1291#3
      - star-2000#3
  - rule: IF customer why_are_you_contacting, after thank_you_and_goodbye THEN say please_end_the_chat
    support: 3
    probability: 0.2736
    alternatives:
      thank_you_and_goodbye: 0.2175
      i_am_sorry_i_don_t_quite_understand: 0.1798
      i_used_to_collect_stamps_would: 0.1558
    source: compiled
    evidence:
      - star-601#7
      - star-2147#6
      - star-2445#8
  - rule: IF customer why_are_you_contacting, after what_was_your_mother_s_maiden_name THEN say i_am_sorry_but_i_cannot_authenticate
    support: 21
    probability: 0.3777
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.3505
    source: compiled
    evidence:
      - star-776#4
      - star-4203#4
  - rule: IF customer why_are_you_contacting, after right_and_your_pin_as_well_please THEN say could_you_provide_your_date_of_birth_please
    support: 92
    probability: 0.4578
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.2917
      i_am_sorry_but_i_cannot_authenticate: 0.1032
    source: compiled
    evidence:
      - star-3196#3
      - star-3492#3
      - star-4273#3
  - rule: IF customer why_are_you_contacting, topic closing THEN say thank_you_and_goodbye
    support: 4
    probability: 0.2536
    alternatives:
      is_there_anything_else_that_i_can: 0.2197
      i_am_sorry_i_don_t_quite_understand: 0.1546
      you_re_welcome_goodbye: 0.1434
    source: compiled
    evidence:
      - star-601#7
      - star-648#4
      - star-1452#4
  - rule: IF customer i_am_93_years_old_and_i_forget THEN say i_am_sorry_but_i_cannot_authenticate
    support: 12
    probability: 0.3077
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.2308
      what_was_your_mother_s_maiden_name: 0.1282
      i_am_sorry_i_don_t_quite_understand: 0.1026
    source: compiled
    evidence:
      - star-579#3
      - star-648#3
      - star-719#4
  - rule: IF customer i_am_93_years_old_and_i_forget, after right_and_your_pin_as_well_please THEN say could_you_provide_your_date_of_birth_please
    support: 95
    probability: 0.5695
    alternatives:
      what_was_your_mother_s_maiden_name: 0.1753
    source: compiled
    evidence:
      - star-579#3
      - star-2647#3
      - star-3117#3
  - rule: IF customer i_am_93_years_old_and_i_forget, after can_you_tell_me_your_account_number_please THEN say could_you_provide_your_date_of_birth_please
    support: 119
    probability: 0.4859
    alternatives:
      right_and_your_pin_as_well_please: 0.2633
    source: compiled
    evidence:
      - star-741#3
      - star-1804#4
      - star-4520#2
  - rule: IF customer i_am_93_years_old_and_i_forget, after could_you_provide_a_detailed_fraud_report_now THEN say your_report_has_been_successfully_submitted
    support: 74
    probability: 0.5145
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.1843
    source: compiled
    evidence:
      - star-1394#5
  - rule: IF customer i_am_93_years_old_and_i_forget, after what_was_your_mother_s_maiden_name THEN say and_what_was_the_name_of_the_pet
    support: 87
    probability: 0.3756
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.2246
    source: compiled
    evidence:
      - star-1429#4
      - star-2603#3
      - star-3154#11
  - rule: IF customer i_am_93_years_old_and_i_forget, after is_there_anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 140
    probability: 0.3852
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.2481
      i_m_sorry_i_cannot_do_more_without: 0.1217
    source: compiled
    evidence:
      - star-1492#6
  - rule: IF customer i_am_93_years_old_and_i_forget, after your_report_has_been_successfully_submitted THEN say is_there_anything_else_that_i_can
    support: 113
    probability: 0.489
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.1838
      thank_you_and_goodbye: 0.1074
    source: compiled
    evidence:
      - star-2130#5
  - rule: IF customer i_need_help THEN say could_i_get_your_full_name_please
    support: 10
    probability: 0.4167
    alternatives:
      hello_how_can_i_help: 0.1667
      i_am_sorry_i_don_t_quite_understand: 0.125
      is_there_anything_else_that_i_can: 0.125
    source: compiled
    evidence:
      - star-771#5
      - star-802#6
      - star-885#0
  - rule: IF customer i_need_help, after i_am_sorry_but_i_cannot_authenticate THEN say i_am_sorry_i_don_t_quite_understand
    support: 26
    probability: 0.3525
    alternatives:
      is_there_anything_else_that_i_can: 0.1996
      i_am_sorry_but_i_cannot_authenticate: 0.1142
    source: compiled
    evidence:
      - star-802#6
      - star-1311#6
      - star-1500#8
  - rule: IF customer i_need_help, after i_m_sorry_i_cannot_do_more_without THEN say unfortunately_i_cannot_find_your_account
    support: 2
    probability: 0.6732
    source: compiled
    evidence:
      - star-3083#6
  - rule: IF customer i_need_help, after your_report_has_been_successfully_submitted THEN say is_there_anything_else_that_i_can
    support: 114
    probability: 0.5837
    alternatives:
      thank_you_and_goodbye: 0.1505
      i_am_sorry_i_don_t_quite_understand: 0.1232
      your_report_has_been_successfully_submitted: 0.1124
    source: compiled
    evidence:
      - star-4831#5
      - star-4831#6
  - rule: IF customer i_need_help, topic closing THEN say thank_you_and_goodbye
    support: 4
    probability: 0.2692
    alternatives:
      is_there_anything_else_that_i_can: 0.2385
      you_re_welcome_goodbye: 0.1551
      have_a_good_day: 0.1384
    source: compiled
    evidence:
      - star-1500#8
      - star-2574#6
      - star-3083#6
  - rule: IF customer charlie THEN say i_am_sorry_but_i_cannot_authenticate
    support: 5
    probability: 0.2273
    alternatives:
      your_current_balance_is_660_in_credit: 0.2273
      your_report_has_been_successfully_submitted: 0.1818
      could_you_provide_a_detailed_fraud_report_now: 0.1364
    source: compiled
    evidence:
      - star-749#6
      - star-808#6
      - star-1176#3
  - rule: IF customer charlie, after and_what_was_the_name_of_the_pet THEN say your_current_balance_is_660_in_credit
    support: 23
    probability: 0.3513
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.1614
      could_you_provide_a_detailed_fraud_report_now: 0.1589
      your_report_has_been_successfully_submitted: 0.1507
    source: compiled
    evidence:
      - star-749#6
      - star-808#6
      - star-1840#3
  - rule: IF customer charlie, after what_was_your_mother_s_maiden_name THEN say and_what_was_the_name_of_the_pet
    support: 85
    probability: 0.3947
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.2662
    source: compiled
    evidence:
      - star-1176#3
      - star-3054#8
  - rule: IF customer i_want_to_report_fraud_on_my_account THEN say could_i_get_your_full_name_please
    support: 21
    probability: 0.6
    source: compiled
    evidence:
      - star-601#5
      - star-618#0
      - star-680#7
  - rule: IF customer i_want_to_report_fraud_on_my_account, after could_you_provide_your_date_of_birth_please THEN say i_am_sorry_but_i_cannot_authenticate
    support: 76
    probability: 0.4488
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.1751
    source: compiled
    evidence:
      - star-1035#3
      - star-4068#4
  - rule: IF customer i_want_to_report_fraud_on_my_account, after your_report_has_been_successfully_submitted THEN say is_there_anything_else_that_i_can
    support: 113
    probability: 0.6718
    alternatives:
      thank_you_and_goodbye: 0.152
    source: compiled
    evidence:
      - star-1497#5
      - star-2577#8
  - rule: IF customer there_have_been_frequent_money_transfers_of_10 THEN say could_i_get_your_full_name_please
    support: 11
    probability: 0.4231
    alternatives:
      your_report_has_been_successfully_submitted: 0.3846
      can_you_tell_me_your_account_number_please: 0.1154
    source: compiled
    evidence:
      - star-649#1
      - star-757#5
      - star-938#5
  - rule: IF customer there_have_been_frequent_money_transfers_of_10, after could_you_provide_a_detailed_fraud_report_now THEN say your_report_has_been_successfully_submitted
    support: 73
    probability: 0.7839
    source: compiled
    evidence:
      - star-757#5
      - star-938#5
      - star-1298#6
  - rule: IF customer there_have_been_frequent_money_transfers_of_10, after your_report_has_been_successfully_submitted THEN say is_there_anything_else_that_i_can
    support: 112
    probability: 0.4673
    alternatives:
      your_report_has_been_successfully_submitted: 0.4053
    source: compiled
    evidence:
      - star-3653#6
  - rule: IF customer there_have_been_frequent_money_transfers_of_10, after can_you_tell_me_your_account_number_please THEN say right_and_your_pin_as_well_please
    support: 151
    probability: 0.4372
    alternatives:
      could_i_get_your_full_name_please: 0.2111
      could_you_provide_your_date_of_birth_please: 0.1752
    source: compiled
    evidence:
      - star-4068#2
  - rule: IF customer i_lost_my_debit_card_and_someone_took THEN say could_i_get_your_full_name_please
    support: 22
    probability: 0.7333
    alternatives:
      your_report_has_been_successfully_submitted: 0.1333
    source: compiled
    evidence:
      - star-825#0
      - star-890#1
      - star-1045#5
  - rule: IF customer i_lost_my_debit_card_and_someone_took, after could_you_provide_a_detailed_fraud_report_now THEN say your_report_has_been_successfully_submitted
    support: 73
    probability: 0.7029
    alternatives:
      could_i_get_your_full_name_please: 0.11
    source: compiled
    evidence:
      - star-1045#5
      - star-1503#8
      - star-3328#4
  - rule: IF customer i_lost_my_debit_card_and_someone_took, after your_report_has_been_successfully_submitted THEN say is_there_anything_else_that_i_can
    support: 113
    probability: 0.6721
    alternatives:
      your_report_has_been_successfully_submitted: 0.1506
    source: compiled
    evidence:
      - star-1086#5
  - rule: IF customer i_lost_my_debit_card_and_someone_took, after i_am_sorry_but_i_cannot_authenticate THEN say i_am_sorry_i_don_t_quite_understand
    support: 26
    probability: 0.2474
    alternatives:
      is_there_anything_else_that_i_can: 0.2289
      your_report_has_been_successfully_submitted: 0.1842
      i_am_sorry_but_i_cannot_authenticate: 0.1289
    source: compiled
    evidence:
      - star-2170#8
  - rule: IF customer thank_you_so_much THEN say thank_you_and_goodbye
    support: 14
    probability: 0.5385
    alternatives:
      is_there_anything_else_that_i_can: 0.4615
    source: compiled
    evidence:
      - star-815#8
      - star-851#7
      - star-1185#10
  - rule: IF customer thank_you_so_much, after your_current_balance_is_660_in_credit THEN say is_there_anything_else_that_i_can
    support: 31
    probability: 0.7558
    alternatives:
      thank_you_and_goodbye: 0.2416
    source: compiled
    evidence:
      - star-2102#2
      - star-4658#7
      - star-4844#7
  - rule: IF customer no THEN say thank_you_and_goodbye
    support: 15
    probability: 0.6522
    source: compiled
    evidence:
      - star-649#0
      - star-649#5
      - star-756#6
  - rule: IF customer no, after can_you_tell_me_your_account_number_please THEN say could_you_provide_your_date_of_birth_please
    support: 113
    probability: 0.4373
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.149
      right_and_your_pin_as_well_please: 0.1007
    source: compiled
    evidence:
      - star-1805#3
      - star-2572#6
  - rule: IF customer no, after could_you_provide_your_date_of_birth_please THEN say i_am_sorry_but_i_cannot_authenticate
    support: 75
    probability: 0.2896
    alternatives:
      what_was_your_mother_s_maiden_name: 0.2235
      could_you_provide_a_detailed_fraud_report_now: 0.1166
      and_what_was_the_name_of_the_pet: 0.1095
    source: compiled
    evidence:
      - star-3538#3
      - star-3863#3
      - star-4257#3
  - rule: IF customer no, topic opening THEN say could_you_provide_your_date_of_birth_please
    support: 4
    probability: 0.1772
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.1438
      what_was_your_mother_s_maiden_name: 0.1306
      could_i_get_your_full_name_please: 0.1175
    source: compiled
    evidence:
      - star-649#0
      - star-1805#3
      - star-2000#4
  - rule: IF customer nemo THEN say your_current_balance_is_660_in_credit
    support: 5
    probability: 0.25
    alternatives:
      could_you_provide_a_detailed_fraud_report_now: 0.2
      could_you_provide_your_date_of_birth_please: 0.15
      i_am_sorry_but_i_cannot_authenticate: 0.15
    source: compiled
    evidence:
      - star-1384#6
      - star-1503#7
      - star-1801#6
  - rule: IF customer nemo, after what_was_your_mother_s_maiden_name THEN say what_was_your_mother_s_maiden_name
    support: 9
    probability: 0.167
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.1605
      could_you_provide_a_detailed_fraud_report_now: 0.1577
      could_you_provide_your_date_of_birth_please: 0.1483
    source: compiled
    evidence:
      - star-1801#6
      - star-3525#3
  - rule: IF customer nemo, after may_i_have_your_date_of_birth THEN say may_i_have_your_date_of_birth
    support: 4
    probability: 0.3396
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.176
      your_current_balance_is_660_in_credit: 0.1508
      could_you_provide_your_date_of_birth_please: 0.1205
    source: compiled
    evidence:
      - star-2491#6
  - rule: IF customer nemo, after could_you_provide_your_date_of_birth_please THEN say what_was_your_mother_s_maiden_name
    support: 82
    probability: 0.3478
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.2087
      could_you_provide_your_date_of_birth_please: 0.1564
      could_you_provide_a_detailed_fraud_report_now: 0.1077
    source: compiled
    evidence:
      - star-3524#3
      - star-3525#4
  - rule: IF customer hello_someone_has_transferred_500 THEN say could_i_get_your_full_name_please
    support: 11
    probability: 0.7857
    alternatives:
      your_report_has_been_successfully_submitted: 0.2143
    source: compiled
    evidence:
      - star-784#0
      - star-1190#6
      - star-1268#5
  - rule: IF customer hello_someone_has_transferred_500, after could_you_provide_a_detailed_fraud_report_now THEN say your_report_has_been_successfully_submitted
    support: 73
    probability: 0.8089
    source: compiled
    evidence:
      - star-1190#6
      - star-1785#7
      - star-2098#4
  - rule: IF customer i_forgot_my_account_number THEN say could_you_provide_your_date_of_birth_please
    support: 19
    probability: 0.9048
    source: compiled
    evidence:
      - star-719#1
      - star-732#1
      - star-741#5
  - rule: IF customer i_forgot_my_account_number, after hello_how_can_i_help THEN say could_i_get_your_full_name_please
    support: 55
    probability: 0.6586
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.1201
    source: compiled
    evidence:
      - star-2987#1
  - rule: IF customer i_forgot_my_account_number, after is_there_anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 140
    probability: 0.6777
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.1553
    source: compiled
    evidence:
      - star-3525#8
  - rule: IF customer 68318931 THEN say right_and_your_pin_as_well_please
    support: 19
    probability: 1.0
    source: compiled
    evidence:
      - star-736#2
      - star-1172#2
      - star-1199#2
  - rule: IF customer what_am_i_doing_on_this_chat THEN say could_you_provide_your_date_of_birth_please
    support: 6
    probability: 0.1765
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.1471
      is_there_anything_else_that_i_can: 0.1176
      thank_you_and_goodbye: 0.1176
    source: compiled
    evidence:
      - star-618#4
      - star-741#7
      - star-851#4
  - rule: IF customer what_am_i_doing_on_this_chat, after could_you_provide_your_date_of_birth_please THEN say i_am_sorry_i_don_t_quite_understand
    support: 18
    probability: 0.191
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.1466
      what_was_your_mother_s_maiden_name: 0.1346
      could_you_provide_your_date_of_birth_please: 0.1125
    source: compiled
    evidence:
      - star-618#4
      - star-948#4
      - star-1110#3
  - rule: IF customer what_am_i_doing_on_this_chat, after i_am_sorry_but_i_cannot_authenticate THEN say i_am_sorry_i_don_t_quite_understand
    support: 30
    probability: 0.173
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.1416
      is_there_anything_else_that_i_can: 0.1311
      i_need_it_to_authenticate_your_account: 0.1273
    source: compiled
    evidence:
      - star-741#7
      - star-851#4
      - star-1410#6
  - rule: IF customer what_am_i_doing_on_this_chat, after is_there_anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 143
    probability: 0.5734
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.183
      your_report_has_been_successfully_submitted: 0.1139
    source: compiled
    evidence:
      - star-2135#6
      - star-3346#5
  - rule: IF customer what_am_i_doing_on_this_chat, after thank_you_and_goodbye THEN say thank_you_and_goodbye
    support: 102
    probability: 0.679
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.119
    source: compiled
    evidence:
      - star-2306#6
  - rule: IF customer what_am_i_doing_on_this_chat, after may_i_have_your_date_of_birth THEN say may_i_have_your_date_of_birth
    support: 6
    probability: 0.5616
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.1444
      i_am_sorry_but_i_cannot_authenticate: 0.1141
    source: compiled
    evidence:
      - star-2491#3
  - rule: IF customer what_am_i_doing_on_this_chat, topic closing THEN say thank_you_and_goodbye
    support: 6
    probability: 0.2667
    alternatives:
      is_there_anything_else_that_i_can: 0.2281
      you_re_welcome_goodbye: 0.1495
      have_a_good_day: 0.137
    source: compiled
    evidence:
      - star-618#4
      - star-741#7
      - star-851#4
  - rule: IF customer poppy THEN say could_you_provide_your_date_of_birth_please
    support: 5
    probability: 0.2381
    alternatives:
      what_was_your_mother_s_maiden_name: 0.1905
      your_current_balance_is_660_in_credit: 0.1905
      could_you_provide_a_detailed_fraud_report_now: 0.1429
    source: compiled
    evidence:
      - star-815#4
      - star-1110#6
      - star-1266#2
  - rule: IF customer poppy, after what_was_your_mother_s_maiden_name THEN say and_what_was_the_name_of_the_pet
    support: 85
    probability: 0.6089
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.1343
    source: compiled
    evidence:
      - star-815#4
      - star-1268#6
      - star-4114#4
  - rule: IF customer poppy, after and_what_was_the_name_of_the_pet THEN say your_current_balance_is_660_in_credit
    support: 23
    probability: 0.374
    alternatives:
      could_you_provide_a_detailed_fraud_report_now: 0.2024
      your_report_has_been_successfully_submitted: 0.1754
      what_was_your_mother_s_maiden_name: 0.164
    source: compiled
    evidence:
      - star-1110#6
      - star-1266#2
      - star-1320#6
  - rule: IF customer poppy, after i_need_it_to_authenticate_your_account THEN say what_was_your_mother_s_maiden_name
    support: 5
    probability: 0.4027
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.2057
      your_report_has_been_successfully_submitted: 0.1555
      and_what_was_the_name_of_the_pet: 0.1044
    source: compiled
    evidence:
      - star-3243#4
  - rule: IF customer i_need_to_check_my_bank_balance THEN say could_i_get_your_full_name_please
    support: 15
    probability: 0.6
    alternatives:
      can_you_tell_me_your_account_number_please: 0.12
      is_there_anything_else_that_i_can: 0.12
    source: compiled
    evidence:
      - star-991#0
      - star-1076#7
      - star-1216#4
  - rule: IF customer i_need_to_check_my_bank_balance, after i_am_sorry_i_don_t_quite_understand THEN say is_there_anything_else_that_i_can
    support: 24
    probability: 0.3857
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.2509
    source: compiled
    evidence:
      - star-1076#7
  - rule: IF customer i_need_to_check_my_bank_balance, after your_report_has_been_successfully_submitted THEN say is_there_anything_else_that_i_can
    support: 114
    probability: 0.8343
    source: compiled
    evidence:
      - star-2135#5
  - rule: IF customer i_need_to_check_my_bank_balance, topic closing THEN say is_there_anything_else_that_i_can
    support: 3
    probability: 0.2696
    alternatives:
      thank_you_and_goodbye: 0.2616
      your_report_has_been_successfully_submitted: 0.2446
      you_re_welcome_goodbye: 0.1691
    source: compiled
    evidence:
      - star-1076#7
      - star-1216#4
      - star-2135#5
  - rule: IF customer i_forgot_2 THEN say could_you_provide_your_date_of_birth_please
    support: 10
    probability: 0.5556
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.1667
      thank_you_and_goodbye: 0.1667
      what_was_your_mother_s_maiden_name: 0.1111
    source: compiled
    evidence:
      - star-607#2
      - star-1000#3
      - star-1216#2
  - rule: IF customer i_forgot_2, after i_am_sorry_i_don_t_quite_understand THEN say thank_you_and_goodbye
    support: 42
    probability: 0.2828
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.2653
      could_you_provide_your_date_of_birth_please: 0.1687
    source: compiled
    evidence:
      - star-1494#8
      - star-1787#6
  - rule: IF customer i_forgot_2, after could_you_provide_your_date_of_birth_please THEN say i_am_sorry_but_i_cannot_authenticate
    support: 76
    probability: 0.3131
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.2396
      what_was_your_mother_s_maiden_name: 0.2012
    source: compiled
    evidence:
      - star-3186#6
      - star-3196#5
  - rule: IF customer i_forgot_2, topic closing THEN say thank_you_and_goodbye
    support: 3
    probability: 0.3179
    alternatives:
      is_there_anything_else_that_i_can: 0.2388
      your_report_has_been_successfully_submitted: 0.1669
      have_a_good_day: 0.1628
    source: compiled
    evidence:
      - star-1787#6
      - star-2548#7
      - star-3196#5
  - rule: IF customer i_m_sorry_i_do_not_remember THEN say could_you_provide_your_date_of_birth_please
    support: 8
    probability: 0.2581
    alternatives:
      and_what_was_the_name_of_the_pet: 0.129
      i_am_sorry_but_i_cannot_authenticate: 0.129
      i_am_sorry_i_don_t_quite_understand: 0.129
    source: compiled
    evidence:
      - star-579#7
      - star-601#8
      - star-851#8
  - rule: IF customer i_m_sorry_i_do_not_remember, after is_there_anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 143
    probability: 0.5885
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.1545
      hello_how_can_i_help: 0.1114
    source: compiled
    evidence:
      - star-579#7
      - star-3843#5
      - star-4355#7
  - rule: IF customer i_m_sorry_i_do_not_remember, after please_end_the_chat THEN say thank_you_and_goodbye
    support: 4
    probability: 0.3202
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.1688
    source: compiled
    evidence:
      - star-601#8
  - rule: IF customer i_m_sorry_i_do_not_remember, after i_need_it_to_authenticate_your_account THEN say is_there_anything_else_that_i_can
    support: 4
    probability: 0.3226
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.1787
      i_am_sorry_but_i_cannot_authenticate: 0.1524
      and_what_was_the_name_of_the_pet: 0.1124
    source: compiled
    evidence:
      - star-851#8
      - star-1390#6
  - rule: IF customer i_m_sorry_i_do_not_remember, after could_you_provide_your_date_of_birth_please THEN say i_am_sorry_but_i_cannot_authenticate
    support: 77
    probability: 0.2838
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.1904
      could_you_provide_your_date_of_birth_please: 0.1406
      and_what_was_the_name_of_the_pet: 0.1374
    source: compiled
    evidence:
      - star-1336#3
      - star-1430#7
      - star-1971#3
  - rule: IF customer i_m_sorry_i_do_not_remember, after can_you_try_to_remember_your_birthday THEN say i_am_sorry_but_i_cannot_authenticate
    support: 4
    probability: 0.287
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.2478
      i_am_sorry_i_don_t_quite_understand: 0.2266
    source: compiled
    evidence:
      - star-1833#6
  - rule: IF customer i_m_sorry_i_do_not_remember, after what_was_your_mother_s_maiden_name THEN say and_what_was_the_name_of_the_pet
    support: 88
    probability: 0.5863
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.1461
    source: compiled
    evidence:
      - star-3367#5
      - star-3426#5
      - star-4360#2
  - rule: IF customer i_m_sorry_i_do_not_remember, topic closing THEN say thank_you_and_goodbye
    support: 6
    probability: 0.2845
    alternatives:
      is_there_anything_else_that_i_can: 0.2379
      you_re_welcome_goodbye: 0.1568
      have_a_good_day: 0.1461
    source: compiled
    evidence:
      - star-579#7
      - star-601#8
      - star-851#8
  - rule: IF customer hi_i_would_like_to_check_my_bank THEN say could_i_get_your_full_name_please
    support: 8
    probability: 0.4444
    alternatives:
      can_you_tell_me_your_account_number_please: 0.3333
      i_am_sorry_i_don_t_quite_understand: 0.1111
      your_current_balance_is_660_in_credit: 0.1111
    source: compiled
    evidence:
      - star-1011#3
      - star-1129#6
      - star-2343#0
  - rule: IF customer hi_i_would_like_to_check_my_bank, after what_was_your_mother_s_maiden_name THEN say i_am_sorry_i_don_t_quite_understand
    support: 7
    probability: 0.229
    alternatives:
      and_what_was_the_name_of_the_pet: 0.1973
      i_am_sorry_but_i_cannot_authenticate: 0.1703
      your_current_balance_is_660_in_credit: 0.1134
    source: compiled
    evidence:
      - star-1129#6
  - rule: IF customer hi_i_would_like_to_check_my_bank, after your_report_has_been_successfully_submitted THEN say i_am_sorry_i_don_t_quite_understand
    support: 22
    probability: 0.493
    alternatives:
      is_there_anything_else_that_i_can: 0.2224
      thank_you_and_goodbye: 0.1796
    source: compiled
    evidence:
      - star-2420#5
  - rule: IF customer 9931939443153 THEN say right_and_your_pin_as_well_please
    support: 17
    probability: 0.85
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.15
    source: compiled
    evidence:
      - star-681#2
      - star-757#3
      - star-821#3
  - rule: IF customer i_forgot_my_pin THEN say could_you_provide_your_date_of_birth_please
    support: 16
    probability: 0.8
    alternatives:
      may_i_have_your_date_of_birth: 0.1
      what_was_your_mother_s_maiden_name: 0.1
    source: compiled
    evidence:
      - star-801#3
      - star-1004#3
      - star-1060#8
  - rule: IF customer 84318931431 THEN say right_and_your_pin_as_well_please
    support: 18
    probability: 1.0
    source: compiled
    evidence:
      - star-756#3
      - star-825#2
      - star-1000#2
  - rule: IF customer hi THEN say hello_how_can_i_help
    support: 14
    probability: 0.875
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.125
    source: compiled
    evidence:
      - star-648#0
      - star-704#0
      - star-725#0
  - rule: IF customer what_information_do_you_need THEN say i_am_sorry_i_don_t_quite_understand
    support: 7
    probability: 0.35
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.15
      i_need_it_to_authenticate_your_account: 0.15
      may_i_have_your_date_of_birth: 0.15
    source: compiled
    evidence:
      - star-718#6
      - star-1185#4
      - star-1320#7
  - rule: IF customer what_information_do_you_need, after could_you_provide_your_date_of_birth_please THEN say i_need_it_to_authenticate_your_account
    support: 5
    probability: 0.278
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.2159
      could_you_provide_a_detailed_fraud_report_now: 0.1293
      i_am_sorry_i_don_t_quite_understand: 0.1266
    source: compiled
    evidence:
      - star-2647#6
      - star-3054#4
      - star-3243#3
  - rule: IF customer what_information_do_you_need, after right_and_your_pin_as_well_please THEN say i_need_it_to_authenticate_your_account
    support: 4
    probability: 0.2965
    alternatives:
      could_you_provide_a_detailed_fraud_report_now: 0.1853
      i_am_sorry_i_don_t_quite_understand: 0.1234
    source: compiled
    evidence:
      - star-3052#3
  - rule: IF customer wong THEN say and_what_was_the_name_of_the_pet
    support: 18
    probability: 1.0
    source: compiled
    evidence:
      - star-1019#2
      - star-1019#3
      - star-1410#4
  - rule: IF customer 5380 THEN say your_report_has_been_successfully_submitted
    support: 3
    probability: 0.6
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.4
    source: compiled
    evidence:
      - star-1023#4
      - star-1500#5
      - star-2460#2
  - rule: IF customer 5380, after right_and_your_pin_as_well_please THEN say could_you_provide_your_date_of_birth_please
    support: 90
    probability: 0.3454
    alternatives:
      your_report_has_been_successfully_submitted: 0.2811
      your_current_balance_is_660_in_credit: 0.2041
    source: compiled
    evidence:
      - star-1023#4
      - star-1500#5
      - star-3089#4
  - rule: IF customer 5380, after can_you_tell_me_your_account_number_please THEN say right_and_your_pin_as_well_please
    support: 151
    probability: 0.5057
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.3463
    source: compiled
    evidence:
      - star-4273#2
  - rule: IF customer i_can_t_remember_but_my_childhood_pets THEN say could_you_provide_your_date_of_birth_please
    support: 3
    probability: 0.2727
    alternatives:
      could_you_provide_a_detailed_fraud_report_now: 0.1818
      i_am_sorry_but_i_cannot_authenticate: 0.1818
      i_am_sorry_i_don_t_quite_understand: 0.1818
    source: compiled
    evidence:
      - star-618#2
      - star-680#4
      - star-1045#4
  - rule: IF customer i_can_t_remember_but_my_childhood_pets, after could_you_provide_your_date_of_birth_please THEN say i_am_sorry_but_i_cannot_authenticate
    support: 74
    probability: 0.3107
    alternatives:
      what_was_your_mother_s_maiden_name: 0.2828
      could_you_provide_your_date_of_birth_please: 0.1559
    source: compiled
    evidence:
      - star-618#2
      - star-1511#3
      - star-1804#5
  - rule: IF customer i_can_t_remember_but_my_childhood_pets, after what_was_your_mother_s_maiden_name THEN say and_what_was_the_name_of_the_pet
    support: 85
    probability: 0.4314
    alternatives:
      could_you_provide_a_detailed_fraud_report_now: 0.2099
      what_was_your_mother_s_maiden_name: 0.1188
    source: compiled
    evidence:
      - star-680#4
      - star-1045#4
      - star-2202#4
  - rule: IF customer i_can_t_remember_but_my_childhood_pets, after i_am_sorry_i_don_t_quite_understand THEN say i_am_sorry_i_don_t_quite_understand
    support: 38
    probability: 0.5576
    source: compiled
    evidence:
      - star-1470#4
      - star-3160#6
      - star-3160#7
  - rule: IF customer i_can_t_remember_but_my_childhood_pets, after i_am_sorry_but_i_cannot_authenticate THEN say can_you_try_to_remember_your_birthday
    support: 2
    probability: 0.2802
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.1991
      i_am_sorry_but_i_cannot_authenticate: 0.1611
    source: compiled
    evidence:
      - star-2603#4
  - rule: IF customer someone_took_500_from_my_account THEN say could_i_get_your_full_name_please
    support: 11
    probability: 0.6875
    alternatives:
      your_report_has_been_successfully_submitted: 0.1875
      can_you_tell_me_your_account_number_please: 0.125
    source: compiled
    evidence:
      - star-664#0
      - star-664#5
      - star-808#7
  - rule: IF customer someone_took_500_from_my_account, after could_you_provide_a_detailed_fraud_report_now THEN say your_report_has_been_successfully_submitted
    support: 73
    probability: 0.8143
    source: compiled
    evidence:
      - star-664#5
      - star-808#7
      - star-4433#5
  - rule: IF customer someone_took_500_from_my_account, after i_am_sorry_i_don_t_quite_understand THEN say i_am_sorry_i_don_t_quite_understand
    support: 38
    probability: 0.4998
    source: compiled
    evidence:
      - star-2597#7
  - rule: IF customer molly THEN say your_current_balance_is_660_in_credit
    support: 4
    probability: 0.2857
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.2143
      what_was_your_mother_s_maiden_name: 0.2143
      i_am_sorry_but_i_cannot_authenticate: 0.1429
    source: compiled
    evidence:
      - star-1107#6
      - star-1185#8
      - star-1331#9
  - rule: IF customer molly, after what_was_your_mother_s_maiden_name THEN say and_what_was_the_name_of_the_pet
    support: 85
    probability: 0.5026
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.1045
    source: compiled
    evidence:
      - star-1185#8
  - rule: IF customer oh_great_thank THEN say is_there_anything_else_that_i_can
    support: 14
    probability: 0.6667
    alternatives:
      thank_you_and_goodbye: 0.3333
    source: compiled
    evidence:
      - star-614#6
      - star-649#4
      - star-885#5
  - rule: IF customer oh_great_thank, after is_there_anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 146
    probability: 0.9085
    source: compiled
    evidence:
      - star-1023#9
  - rule: IF customer someone_stole_my_debit_card_and_stole THEN say could_i_get_your_full_name_please
    support: 7
    probability: 0.5385
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.1538
      is_there_anything_else_that_i_can: 0.1538
      your_report_has_been_successfully_submitted: 0.1538
    source: compiled
    evidence:
      - star-646#0
      - star-646#5
      - star-681#5
  - rule: IF customer someone_stole_my_debit_card_and_stole, after could_you_provide_a_detailed_fraud_report_now THEN say your_report_has_been_successfully_submitted
    support: 73
    probability: 0.728
    source: compiled
    evidence:
      - star-646#5
      - star-681#5
      - star-732#2
  - rule: IF customer someone_stole_my_debit_card_and_stole, after your_report_has_been_successfully_submitted THEN say is_there_anything_else_that_i_can
    support: 113
    probability: 0.7876
    source: compiled
    evidence:
      - star-736#6
  - rule: IF customer someone_stole_my_debit_card_and_stole, after could_you_provide_your_date_of_birth_please THEN say i_am_sorry_but_i_cannot_authenticate
    support: 75
    probability: 0.4639
    alternatives:
      your_report_has_been_successfully_submitted: 0.2115
      what_is_your_pin_number: 0.1001
    source: compiled
    evidence:
      - star-1107#8
  - rule: IF customer someone_stole_my_debit_card_and_stole, after i_am_sorry_i_don_t_quite_understand THEN say is_there_anything_else_that_i_can
    support: 23
    probability: 0.414
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.2001
    source: compiled
    evidence:
      - star-1523#6
      - star-3346#7
  - rule: IF customer 153531981 THEN say right_and_your_pin_as_well_please
    support: 16
    probability: 1.0
    source: compiled
    evidence:
      - star-991#2
      - star-1133#2
      - star-1276#2
  - rule: IF customer 95381901 THEN say right_and_your_pin_as_well_please
    support: 15
    probability: 1.0
    source: compiled
    evidence:
      - star-591#3
      - star-614#2
      - star-664#2
  - rule: IF customer 85731890 THEN say right_and_your_pin_as_well_please
    support: 17
    probability: 1.0
    source: compiled
    evidence:
      - star-579#2
      - star-713#2
      - star-938#2
  - rule: IF customer wait_i_think_i_remember_my_pin THEN say your_report_has_been_successfully_submitted
    support: 19
    probability: 0.76
    alternatives:
      could_you_provide_a_detailed_fraud_report_now: 0.24
    source: compiled
    evidence:
      - star-614#4
      - star-825#4
      - star-885#4
  - rule: IF customer wait_i_think_i_remember_my_pin, after is_there_anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 140
    probability: 0.4869
    alternatives:
      your_report_has_been_successfully_submitted: 0.3914
    source: compiled
    evidence:
      - star-1470#6
  - rule: IF customer omg_i_lost_my_debit_card_and_need THEN say could_i_get_your_full_name_please
    support: 8
    probability: 0.8
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.2
    source: compiled
    evidence:
      - star-825#6
      - star-901#0
      - star-1045#0
  - rule: IF customer omg_i_lost_my_debit_card_and_need, after is_there_anything_else_that_i_can THEN say i_am_sorry_i_don_t_quite_understand
    support: 17
    probability: 0.3963
    alternatives:
      thank_you_and_goodbye: 0.2767
      i_m_sorry_i_m_only_able: 0.1429
      could_i_get_your_full_name_please: 0.1135
    source: compiled
    evidence:
      - star-825#6
  - rule: IF customer omg_i_lost_my_debit_card_and_need, after i_am_sorry_but_i_cannot_authenticate THEN say i_am_sorry_i_don_t_quite_understand
    support: 27
    probability: 0.5098
    alternatives:
      i_m_sorry_i_m_only_able: 0.1213
    source: compiled
    evidence:
      - star-3884#5
  - rule: IF customer someone_took_500_out_of_my_account THEN say could_i_get_your_full_name_please
    support: 10
    probability: 1.0
    source: compiled
    evidence:
      - star-1035#0
      - star-1336#0
      - star-1341#1
  - rule: IF customer someone_took_500_out_of_my_account, after is_there_anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 140
    probability: 0.7091
    alternatives:
      could_i_get_your_full_name_please: 0.1262
    source: compiled
    evidence:
      - star-2645#8
  - rule: IF customer someone_took_500_out_of_my_account, after could_i_get_your_full_name_please THEN say can_you_tell_me_your_account_number_please
    support: 250
    probability: 0.7675
    source: compiled
    evidence:
      - star-3243#1
  - rule: IF customer thanks_again THEN say thank_you_and_goodbye
    support: 11
    probability: 0.7857
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.2143
    source: compiled
    evidence:
      - star-591#7
      - star-649#6
      - star-802#5
  - rule: IF customer thanks_again, after can_you_tell_me_your_account_number_please THEN say could_you_provide_your_date_of_birth_please
    support: 114
    probability: 0.5102
    alternatives:
      i_m_sorry_i_m_only_able: 0.1612
    source: compiled
    evidence:
      - star-1447#3
      - star-1804#3
      - star-4125#3
  - rule: IF customer thanks_again, after could_you_provide_your_date_of_birth_please THEN say could_you_provide_your_date_of_birth_please
    support: 47
    probability: 0.2532
    alternatives:
      i_need_information_to_verify_your_identity: 0.2438
      i_am_sorry_but_i_cannot_authenticate: 0.1898
      i_am_sorry_i_don_t_quite_understand: 0.1318
    source: compiled
    evidence:
      - star-4355#3
      - star-4464#3
  - rule: IF customer thanks_again, topic opening THEN say could_you_provide_your_date_of_birth_please
    support: 4
    probability: 0.2495
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.1855
      what_was_your_mother_s_maiden_name: 0.1619
      may_i_have_your_date_of_birth: 0.113
    source: compiled
    evidence:
      - star-802#5
      - star-1804#3
      - star-3538#5
  - rule: IF customer ok THEN say is_there_anything_else_that_i_can
    support: 6
    probability: 0.3529
    alternatives:
      thank_you_and_goodbye: 0.2941
      could_you_provide_your_date_of_birth_please: 0.1765
      i_am_sorry_i_don_t_quite_understand: 0.1765
    source: compiled
    evidence:
      - star-718#4
      - star-828#6
      - star-1262#7
  - rule: IF customer ok, after could_you_provide_your_date_of_birth_please THEN say could_you_provide_your_date_of_birth_please
    support: 47
    probability: 0.3388
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.1856
      your_report_has_been_successfully_submitted: 0.1638
    source: compiled
    evidence:
      - star-2669#2
  - rule: IF customer ok, after date_of_birth_and_answer_to_your_security THEN say could_you_provide_your_date_of_birth_please
    support: 4
    probability: 0.2249
    alternatives:
      is_there_anything_else_that_i_can: 0.213
      your_report_has_been_successfully_submitted: 0.1746
      i_am_sorry_i_don_t_quite_understand: 0.1369
    source: compiled
    evidence:
      - star-2710#4
  - rule: IF customer ok, topic opening THEN say could_you_provide_your_date_of_birth_please
    support: 4
    probability: 0.2273
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.1608
      what_was_your_mother_s_maiden_name: 0.1483
      could_you_provide_a_detailed_fraud_report_now: 0.1031
    source: compiled
    evidence:
      - star-828#6
      - star-1494#5
      - star-2175#3
  - rule: IF customer 7402 THEN say your_current_balance_is_660_in_credit
    support: 5
    probability: 0.3333
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.2667
      your_report_has_been_successfully_submitted: 0.2667
      can_you_tell_me_your_account_number_please: 0.1333
    source: compiled
    evidence:
      - star-802#2
      - star-1107#3
      - star-1214#5
  - rule: IF customer 7402, after could_you_provide_your_date_of_birth_please THEN say your_report_has_been_successfully_submitted
    support: 61
    probability: 0.4739
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.2387
    source: compiled
    evidence:
      - star-1214#5
  - rule: IF customer 7402, after i_am_sorry_but_i_cannot_authenticate THEN say your_report_has_been_successfully_submitted
    support: 17
    probability: 0.4247
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.1677
    source: compiled
    evidence:
      - star-1435#4
      - star-2849#4
  - rule: IF customer i_can_t_remember_it_right_now THEN say could_you_provide_your_date_of_birth_please
    support: 9
    probability: 0.5294
    alternatives:
      is_there_anything_else_that_i_can: 0.2353
      i_am_sorry_but_i_cannot_authenticate: 0.1176
      your_report_has_been_successfully_submitted: 0.1176
    source: compiled
    evidence:
      - star-719#5
      - star-784#3
      - star-828#7
  - rule: IF customer i_can_t_remember_it_right_now, after could_you_provide_a_detailed_fraud_report_now THEN say your_report_has_been_successfully_submitted
    support: 74
    probability: 0.7547
    source: compiled
    evidence:
      - star-1019#5
  - rule: IF customer i_can_t_remember_it_right_now, after i_am_sorry_but_i_cannot_authenticate THEN say is_there_anything_else_that_i_can
    support: 30
    probability: 0.3984
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.1812
      i_am_sorry_but_i_cannot_authenticate: 0.1651
    source: compiled
    evidence:
      - star-1388#8
  - rule: IF customer i_can_t_remember_it_right_now, after your_report_has_been_successfully_submitted THEN say is_there_anything_else_that_i_can
    support: 115
    probability: 0.7457
    alternatives:
      your_report_has_been_successfully_submitted: 0.1337
    source: compiled
    evidence:
      - star-2308#5
      - star-3117#5
  - rule: IF customer i_d_like_to_check_my_balance_please THEN say could_i_get_your_full_name_please
    support: 6
    probability: 0.6667
    alternatives:
      can_you_tell_me_your_account_number_please: 0.3333
    source: compiled
    evidence:
      - star-718#0
      - star-1179#3
      - star-2102#1
  - rule: IF customer i_d_like_to_check_my_balance_please, after could_you_provide_your_date_of_birth_please THEN say i_am_sorry_i_don_t_quite_understand
    support: 16
    probability: 0.223
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.201
      what_was_your_mother_s_maiden_name: 0.1237
      i_am_sorry_but_i_cannot_authenticate: 0.1145
    source: compiled
    evidence:
      - star-1179#3
  - rule: IF customer i_think_my_pin_is_either_0314 THEN say your_report_has_been_successfully_submitted
    support: 8
    probability: 0.6154
    alternatives:
      could_you_provide_a_detailed_fraud_report_now: 0.2308
      can_you_tell_me_your_account_number_please: 0.1538
    source: compiled
    evidence:
      - star-741#2
      - star-1133#4
      - star-1261#4
  - rule: IF customer i_think_my_pin_is_either_0314, after right_and_your_pin_as_well_please THEN say could_you_provide_a_detailed_fraud_report_now
    support: 18
    probability: 0.3293
    alternatives:
      your_report_has_been_successfully_submitted: 0.2963
      your_current_balance_is_660_in_credit: 0.1485
      can_you_tell_me_your_account_number_please: 0.1439
    source: compiled
    evidence:
      - star-741#2
      - star-1394#4
      - star-2600#4
  - rule: IF customer that_s_all_thank THEN say thank_you_and_goodbye
    support: 20
    probability: 0.9091
    source: compiled
    evidence:
      - star-736#7
      - star-771#7
      - star-825#7
  - rule: IF customer 93418043810 THEN say right_and_your_pin_as_well_please
    support: 13
    probability: 0.7647
    alternatives:
      could_i_get_your_full_name_please: 0.1176
      could_you_provide_your_date_of_birth_please: 0.1176
    source: compiled
    evidence:
      - star-923#2
      - star-999#2
      - star-1086#3
  - rule: IF customer 06_08_1985 THEN say what_was_your_mother_s_maiden_name
    support: 9
    probability: 0.8182
    alternatives:
      date_of_birth_and_answer_to_your_security: 0.1818
    source: compiled
    evidence:
      - star-1487#5
      - star-2234#5
      - star-2461#2
  - rule: IF customer i_don_t_know THEN say could_you_provide_your_date_of_birth_please
    support: 5
    probability: 0.3125
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.3125
      and_what_was_the_name_of_the_pet: 0.125
      i_am_sorry_i_don_t_quite_understand: 0.125
    source: compiled
    evidence:
      - star-741#6
      - star-747#2
      - star-776#5
  - rule: IF customer i_don_t_know, after can_you_tell_me_your_account_number_please THEN say right_and_your_pin_as_well_please
    support: 151
    probability: 0.3551
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.3043
      i_am_sorry_but_i_cannot_authenticate: 0.1071
    source: compiled
    evidence:
      - star-741#6
      - star-948#3
      - star-1235#6
  - rule: IF customer i_don_t_know, after could_you_provide_your_date_of_birth_please THEN say i_am_sorry_but_i_cannot_authenticate
    support: 77
    probability: 0.5065
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.1201
      i_m_sorry_i_cannot_do_more_without: 0.1138
      what_was_your_mother_s_maiden_name: 0.1063
    source: compiled
    evidence:
      - star-747#2
      - star-806#2
      - star-4467#2
  - rule: IF customer i_don_t_know, after i_am_sorry_i_don_t_quite_understand THEN say i_am_sorry_i_don_t_quite_understand
    support: 39
    probability: 0.5035
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.1527
      could_you_provide_your_date_of_birth_please: 0.1111
      is_there_anything_else_that_i_can: 0.106
    source: compiled
    evidence:
      - star-3579#6
  - rule: IF customer okay_thank_you_for_your_help THEN say thank_you_and_goodbye
    support: 12
    probability: 0.6667
    alternatives:
      is_there_anything_else_that_i_can: 0.2222
      you_re_welcome_goodbye: 0.1111
    source: compiled
    evidence:
      - star-828#8
      - star-943#5
      - star-1176#8
  - rule: IF customer miller THEN say and_what_was_the_name_of_the_pet
    support: 10
    probability: 0.7143
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.1429
      your_report_has_been_successfully_submitted: 0.1429
    source: compiled
    evidence:
      - star-913#5
      - star-1036#4
      - star-2574#4
  - rule: IF customer yeah_i_don_t_give_that_out THEN say could_you_provide_your_date_of_birth_please
    support: 4
    probability: 0.3636
    alternatives:
      what_was_your_mother_s_maiden_name: 0.2727
      can_you_tell_me_your_account_number_please: 0.1818
      i_am_sorry_but_i_cannot_authenticate: 0.1818
    source: compiled
    evidence:
      - star-1035#2
      - star-1045#6
      - star-1069#4
  - rule: IF customer yeah_i_don_t_give_that_out, after could_you_provide_your_date_of_birth_please THEN say what_was_your_mother_s_maiden_name
    support: 80
    probability: 0.3925
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.1911
      i_am_sorry_but_i_cannot_authenticate: 0.1795
    source: compiled
    evidence:
      - star-1035#2
      - star-1111#3
      - star-1176#2
  - rule: IF customer yeah_i_don_t_give_that_out, after i_am_sorry_but_i_cannot_authenticate THEN say i_am_sorry_but_i_cannot_authenticate
    support: 26
    probability: 0.2735
    alternatives:
      what_was_your_mother_s_maiden_name: 0.1343
      your_report_has_been_successfully_submitted: 0.1276
      can_you_tell_me_your_account_number_please: 0.1266
    source: compiled
    evidence:
      - star-1045#6
      - star-1069#4
      - star-4347#7
  - rule: IF customer yeah_i_don_t_give_that_out, after is_there_anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 140
    probability: 0.6748
    source: compiled
    evidence:
      - star-2824#7
  - rule: IF customer sanders THEN say and_what_was_the_name_of_the_pet
    support: 13
    probability: 1.0
    source: compiled
    evidence:
      - star-1156#3
      - star-1840#2
      - star-2134#3
  - rule: IF customer buddy THEN say your_current_balance_is_660_in_credit
    support: 4
    probability: 0.4
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.3
      your_report_has_been_successfully_submitted: 0.3
    source: compiled
    evidence:
      - star-776#6
      - star-1262#6
      - star-1488#6
  - rule: IF customer buddy, after thank_you_and_goodbye THEN say thank_you_and_goodbye
    support: 99
    probability: 0.5933
    alternatives:
      your_report_has_been_successfully_submitted: 0.1732
      i_am_sorry_but_i_cannot_authenticate: 0.1005
    source: compiled
    evidence:
      - star-3492#6
  - rule: IF customer 351531510 THEN say right_and_your_pin_as_well_please
    support: 14
    probability: 1.0
    source: compiled
    evidence:
      - star-1190#2
      - star-1214#3
      - star-1830#2
  - rule: IF customer my_name_is_sarah_brown THEN say can_you_tell_me_your_account_number_please
    support: 4
    probability: 0.5714
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.4286
    source: compiled
    evidence:
      - star-1064#2
      - star-1110#1
      - star-1298#1
  - rule: IF customer my_name_is_sarah_brown, after full_name_account_number_and_pin THEN say could_you_provide_your_date_of_birth_please
    support: 9
    probability: 0.6483
    alternatives:
      can_you_tell_me_your_account_number_please: 0.149
    source: compiled
    evidence:
      - star-3723#2
  - rule: IF customer sanchez THEN say and_what_was_the_name_of_the_pet
    support: 10
    probability: 0.8333
    alternatives:
      your_report_has_been_successfully_submitted: 0.1667
    source: compiled
    evidence:
      - star-677#3
      - star-1129#7
      - star-1785#3
  - rule: IF customer 9431 THEN say your_report_has_been_successfully_submitted
    support: 3
    probability: 0.3333
    alternatives:
      can_you_tell_me_your_account_number_please: 0.2222
      what_was_your_mother_s_maiden_name: 0.2222
      your_current_balance_is_660_in_credit: 0.2222
    source: compiled
    evidence:
      - star-591#4
      - star-999#4
      - star-1397#3
  - rule: IF customer 9431, after right_and_your_pin_as_well_please THEN say your_current_balance_is_660_in_credit
    support: 17
    probability: 0.2663
    alternatives:
      your_report_has_been_successfully_submitted: 0.2482
      could_you_provide_your_date_of_birth_please: 0.1558
      what_was_your_mother_s_maiden_name: 0.1326
    source: compiled
    evidence:
      - star-591#4
      - star-999#4
      - star-1397#3
  - rule: IF customer my_pin_is_1596 THEN say could_you_provide_your_date_of_birth_please
    support: 4
    probability: 0.3077
    alternatives:
      your_report_has_been_successfully_submitted: 0.2308
      and_what_was_the_name_of_the_pet: 0.1538
      can_you_tell_me_your_account_number_please: 0.1538
    source: compiled
    evidence:
      - star-901#1
      - star-1363#4
      - star-1363#5
  - rule: IF customer my_pin_is_1596, after and_what_was_the_name_of_the_pet THEN say could_you_provide_a_detailed_fraud_report_now
    support: 21
    probability: 0.3496
    alternatives:
      your_report_has_been_successfully_submitted: 0.2535
      and_what_was_the_name_of_the_pet: 0.1511
    source: compiled
    evidence:
      - star-1363#4
      - star-1363#5
  - rule: IF customer my_pin_is_1596, after could_you_provide_your_date_of_birth_please THEN say your_report_has_been_successfully_submitted
    support: 60
    probability: 0.3479
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.207
      could_you_provide_a_detailed_fraud_report_now: 0.1236
      and_what_was_the_name_of_the_pet: 0.1025
    source: compiled
    evidence:
      - star-2175#4
  - rule: IF customer 9503 THEN say your_report_has_been_successfully_submitted
    support: 6
    probability: 0.6667
    alternatives:
      could_you_provide_a_detailed_fraud_report_now: 0.3333
    source: compiled
    evidence:
      - star-646#4
      - star-704#4
      - star-749#3
  - rule: IF customer 9503, after and_what_was_the_name_of_the_pet THEN say could_you_provide_a_detailed_fraud_report_now
    support: 22
    probability: 0.3683
    alternatives:
      your_report_has_been_successfully_submitted: 0.3391
      your_current_balance_is_660_in_credit: 0.1981
    source: compiled
    evidence:
      - star-864#4
  - rule: IF customer my_name_is_tyler_jones_and_i_want THEN say could_i_get_your_full_name_please
    support: 5
    probability: 0.3333
    alternatives:
      can_you_tell_me_your_account_number_please: 0.2667
      can_i_get_your_full_name_account_number: 0.1333
      could_you_provide_a_detailed_fraud_report_now: 0.1333
    source: compiled
    evidence:
      - star-2041#0
      - star-2098#1
      - star-2173#0
  - rule: IF customer that_s_all_thanks_for_your_help THEN say thank_you_and_goodbye
    support: 9
    probability: 0.75
    alternatives:
      is_there_anything_else_that_i_can: 0.25
    source: compiled
    evidence:
      - star-923#7
      - star-991#6
      - star-2202#6
  - rule: IF customer that_s_all_thanks_for_your_help, after your_report_has_been_successfully_submitted THEN say is_there_anything_else_that_i_can
    support: 114
    probability: 0.517
    alternatives:
      thank_you_and_goodbye: 0.4636
    source: compiled
    evidence:
      - star-991#6
  - rule: IF customer my_pin_is_3100 THEN say could_you_provide_a_detailed_fraud_report_now
    support: 4
    probability: 0.4
    alternatives:
      your_report_has_been_successfully_submitted: 0.4
      can_you_tell_me_your_account_number_please: 0.2
    source: compiled
    evidence:
      - star-1041#4
      - star-1452#3
      - star-1862#4
  - rule: IF customer 3941 THEN say your_current_balance_is_660_in_credit
    support: 4
    probability: 0.6667
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.3333
    source: compiled
    evidence:
      - star-2118#6
      - star-2420#4
      - star-2617#3
  - rule: IF customer 3941, after i_am_sorry_but_i_cannot_authenticate THEN say could_you_provide_a_detailed_fraud_report_now
    support: 8
    probability: 0.2241
    alternatives:
      your_report_has_been_successfully_submitted: 0.2087
      could_you_provide_your_date_of_birth_please: 0.142
    source: compiled
    evidence:
      - star-2118#6
      - star-2420#4
  - rule: IF customer 3941, after could_you_provide_your_date_of_birth_please THEN say could_you_provide_your_date_of_birth_please
    support: 46
    probability: 0.3216
    alternatives:
      your_report_has_been_successfully_submitted: 0.2125
      could_you_provide_a_detailed_fraud_report_now: 0.1323
    source: compiled
    evidence:
      - star-4189#4
  - rule: IF customer 3941, topic closing THEN say your_report_has_been_successfully_submitted
    support: 3
    probability: 0.9711
    source: compiled
    evidence:
      - star-2420#4
  - rule: IF customer i_hate_banks THEN say is_there_anything_else_that_i_can
    support: 6
    probability: 0.5455
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.2727
      could_you_provide_a_detailed_fraud_report_now: 0.1818
    source: compiled
    evidence:
      - star-591#1
      - star-1190#5
      - star-1259#5
  - rule: IF customer i_hate_banks, after hello_how_can_i_help THEN say could_i_get_your_full_name_please
    support: 54
    probability: 0.5915
    alternatives:
      is_there_anything_else_that_i_can: 0.1471
    source: compiled
    evidence:
      - star-591#1
  - rule: IF customer i_hate_banks, after could_you_provide_a_detailed_fraud_report_now THEN say could_you_provide_a_detailed_fraud_report_now
    support: 7
    probability: 0.4183
    alternatives:
      your_report_has_been_successfully_submitted: 0.1926
      i_am_sorry_i_don_t_quite_understand: 0.1901
    source: compiled
    evidence:
      - star-1190#5
      - star-4074#5
  - rule: IF customer i_hate_banks, after could_you_provide_your_date_of_birth_please THEN say i_am_sorry_but_i_cannot_authenticate
    support: 74
    probability: 0.3553
    alternatives:
      could_you_provide_a_detailed_fraud_report_now: 0.1812
      i_am_sorry_i_don_t_quite_understand: 0.1772
    source: compiled
    evidence:
      - star-2186#5
  - rule: IF customer i_hate_banks, after is_there_anything_else_that_i_can THEN say i_am_sorry_i_don_t_quite_understand
    support: 18
    probability: 0.5454
    alternatives:
      thank_you_and_goodbye: 0.2845
    source: compiled
    evidence:
      - star-4768#6
  - rule: IF customer there_has_been_suspicious_activity_in_my_account THEN say could_i_get_your_full_name_please
    support: 12
    probability: 0.7059
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.1765
      i_am_sorry_but_i_cannot_authenticate: 0.1176
    source: compiled
    evidence:
      - star-614#0
      - star-982#5
      - star-1019#0
  - rule: IF customer there_has_been_suspicious_activity_in_my_account, after i_am_sorry_i_don_t_quite_understand THEN say i_am_sorry_i_don_t_quite_understand
    support: 40
    probability: 0.5676
    alternatives:
      i_m_sorry_i_m_only_able: 0.2153
    source: compiled
    evidence:
      - star-982#5
      - star-1179#6
  - rule: IF customer there_has_been_suspicious_activity_in_my_account, after is_there_anything_else_that_i_can THEN say i_am_sorry_i_don_t_quite_understand
    support: 17
    probability: 0.4792
    alternatives:
      thank_you_and_goodbye: 0.1956
      could_i_get_your_full_name_please: 0.1179
      i_m_sorry_i_m_only_able: 0.101
    source: compiled
    evidence:
      - star-1390#7
      - star-3804#6
  - rule: IF customer there_has_been_suspicious_activity_in_my_account, after could_you_provide_your_date_of_birth_please THEN say i_am_sorry_but_i_cannot_authenticate
    support: 75
    probability: 0.5699
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.1805
    source: compiled
    evidence:
      - star-1494#3
  - rule: IF customer why_am_i_talking THEN say i_am_sorry_i_don_t_quite_understand
    support: 6
    probability: 0.6
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.2
      i_am_sorry_but_i_cannot_authenticate: 0.2
    source: compiled
    evidence:
      - star-784#5
      - star-1110#8
      - star-1275#4
  - rule: IF customer why_am_i_talking, after could_you_provide_your_date_of_birth_please THEN say i_am_sorry_but_i_cannot_authenticate
    support: 75
    probability: 0.267
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.2056
      i_am_the_customer_service_ai: 0.157
      i_am_sorry_i_don_t_quite_understand: 0.1455
    source: compiled
    evidence:
      - star-2112#4
      - star-2449#4
      - star-3186#3
  - rule: IF customer yes THEN say could_you_provide_your_date_of_birth_please
    support: 3
    probability: 0.375
    alternatives:
      your_report_has_been_successfully_submitted: 0.375
      i_am_sorry_i_don_t_quite_understand: 0.25
    source: compiled
    evidence:
      - star-982#1
      - star-1261#5
      - star-1447#6
  - rule: IF customer yes, after is_there_anything_else_that_i_can THEN say i_am_sorry_i_don_t_quite_understand
    support: 17
    probability: 0.3173
    alternatives:
      thank_you_and_goodbye: 0.2121
      can_you_try_to_remember_your_birthday: 0.1805
      hello_how_can_i_help: 0.1359
    source: compiled
    evidence:
      - star-1447#6
      - star-3843#6
  - rule: IF customer yes, after i_am_sorry_i_don_t_quite_understand THEN say i_am_sorry_i_don_t_quite_understand
    support: 39
    probability: 0.6475
    source: compiled
    evidence:
      - star-3196#7
  - rule: IF customer yes, topic closing THEN say your_report_has_been_successfully_submitted
    support: 4
    probability: 0.7964
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.1744
    source: compiled
    evidence:
      - star-1261#5
      - star-1447#6
      - star-3196#7
  - rule: IF customer 15_09_1940 THEN say what_was_your_mother_s_maiden_name
    support: 7
    probability: 0.5385
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.1538
      your_current_balance_is_660_in_credit: 0.1538
      your_report_has_been_successfully_submitted: 0.1538
    source: compiled
    evidence:
      - star-718#3
      - star-1129#5
      - star-1840#5
  - rule: IF customer thanks_goodbye THEN say thank_you_and_goodbye
    support: 16
    probability: 1.0
    source: compiled
    evidence:
      - star-648#7
      - star-649#8
      - star-1397#9
  - rule: IF customer no_thank THEN say thank_you_and_goodbye
    support: 16
    probability: 1.0
    source: compiled
    evidence:
      - star-601#6
      - star-648#5
      - star-704#7
  - rule: IF customer i_don_t_remember_my_account_number THEN say could_you_provide_your_date_of_birth_please
    support: 5
    probability: 0.7143
    alternatives:
      could_i_get_your_full_name_please: 0.2857
    source: compiled
    evidence:
      - star-1331#4
      - star-2229#1
      - star-2713#0
  - rule: IF customer someone_stole_500 THEN say could_i_get_your_full_name_please
    support: 10
    probability: 0.6667
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.2
      can_i_get_your_full_name_account_number: 0.1333
    source: compiled
    evidence:
      - star-681#0
      - star-725#6
      - star-736#0
  - rule: IF customer someone_stole_500, after could_you_provide_a_detailed_fraud_report_now THEN say your_report_has_been_successfully_submitted
    support: 73
    probability: 0.5353
    alternatives:
      could_i_get_your_full_name_please: 0.1659
      i_am_sorry_i_don_t_quite_understand: 0.1314
      can_you_tell_me_your_account_number_please: 0.1127
    source: compiled
    evidence:
      - star-725#6
      - star-1537#5
  - rule: IF customer someone_stole_500, after i_need_it_to_authenticate_your_account THEN say i_am_sorry_i_don_t_quite_understand
    support: 3
    probability: 0.3596
    alternatives:
      could_i_get_your_full_name_please: 0.1655
      your_report_has_been_successfully_submitted: 0.1291
    source: compiled
    evidence:
      - star-2647#7
  - rule: IF customer someone_stole_500, after i_am_sorry_i_don_t_quite_understand THEN say i_am_sorry_i_don_t_quite_understand
    support: 40
    probability: 0.6037
    alternatives:
      i_m_sorry_i_m_only_able: 0.1398
    source: compiled
    evidence:
      - star-3160#5
  - rule: IF customer that_is_all_thank THEN say thank_you_and_goodbye
    support: 15
    probability: 0.8824
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.1176
    source: compiled
    evidence:
      - star-771#8
      - star-938#7
      - star-1045#9
  - rule: IF customer that_is_all_thank, after what_was_your_mother_s_maiden_name THEN say date_of_birth_and_answer_to_your_security
    support: 3
    probability: 0.2767
    alternatives:
      thank_you_and_goodbye: 0.2357
      and_what_was_the_name_of_the_pet: 0.185
      i_am_sorry_i_don_t_quite_understand: 0.1294
    source: compiled
    evidence:
      - star-2731#2
  - rule: IF customer i_don THEN say could_you_provide_your_date_of_birth_please
    support: 6
    probability: 0.4615
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.2308
      could_i_get_your_full_name_please: 0.1538
      what_was_your_mother_s_maiden_name: 0.1538
    source: compiled
    evidence:
      - star-815#3
      - star-1111#2
      - star-1311#2
  - rule: IF customer i_don, after and_what_was_the_name_of_the_pet THEN say i_am_sorry_but_i_cannot_authenticate
    support: 24
    probability: 0.3816
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.1451
      your_report_has_been_successfully_submitted: 0.1205
      what_was_your_mother_s_maiden_name: 0.1189
    source: compiled
    evidence:
      - star-2585#5
  - rule: IF customer i_don, after could_you_provide_your_date_of_birth_please THEN say i_am_sorry_but_i_cannot_authenticate
    support: 76
    probability: 0.3381
    alternatives:
      what_was_your_mother_s_maiden_name: 0.2232
      could_you_provide_your_date_of_birth_please: 0.1648
      your_report_has_been_successfully_submitted: 0.1423
    source: compiled
    evidence:
      - star-4368#7
      - star-4768#4
  - rule: IF customer hi_i_need_help_with_my_account THEN say could_i_get_your_full_name_please
    support: 10
    probability: 0.7143
    alternatives:
      hello_how_can_i_help: 0.1429
      is_there_anything_else_that_i_can: 0.1429
    source: compiled
    evidence:
      - star-680#0
      - star-1011#6
      - star-1172#0
  - rule: IF customer hi_i_need_help_with_my_account, after i_am_sorry_i_don_t_quite_understand THEN say i_am_sorry_i_don_t_quite_understand
    support: 38
    probability: 0.2535
    alternatives:
      is_there_anything_else_that_i_can: 0.2217
      i_m_sorry_i_m_only_able: 0.2031
      i_am_the_customer_service_ai: 0.1571
    source: compiled
    evidence:
      - star-1011#6
      - star-1224#6
      - star-1311#7
  - rule: IF customer hi_i_need_help_with_my_account, after i_am_the_customer_service_ai THEN say i_am_the_customer_service_ai
    support: 2
    probability: 0.8787
    source: compiled
    evidence:
      - star-1291#7
  - rule: IF customer i_can_t_remember_today_s_date_much THEN say i_am_sorry_but_i_cannot_authenticate
    support: 7
    probability: 0.7
    alternatives:
      what_was_your_mother_s_maiden_name: 0.3
    source: compiled
    evidence:
      - star-741#4
      - star-1041#3
      - star-1110#5
  - rule: IF customer i_can_t_remember_today_s_date_much, after is_there_anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 140
    probability: 0.6871
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.1465
    source: compiled
    evidence:
      - star-3204#6
  - rule: IF customer i_m_good THEN say thank_you_and_goodbye
    support: 11
    probability: 1.0
    source: compiled
    evidence:
      - star-713#6
      - star-801#6
      - star-806#6
  - rule: IF customer my_pin_is_either_1596_or_3100 THEN say your_report_has_been_successfully_submitted
    support: 7
    probability: 0.7
    alternatives:
      could_you_provide_a_detailed_fraud_report_now: 0.3
    source: compiled
    evidence:
      - star-757#4
      - star-923#4
      - star-1004#4
  - rule: IF customer i_don_t_have_that_either THEN say could_you_provide_your_date_of_birth_please
    support: 6
    probability: 0.6667
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.3333
    source: compiled
    evidence:
      - star-732#6
      - star-1185#6
      - star-2214#2
  - rule: IF customer i_don_t_have_that_either, after could_you_provide_your_date_of_birth_please THEN say i_am_sorry_but_i_cannot_authenticate
    support: 74
    probability: 0.5115
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.2682
    source: compiled
    evidence:
      - star-732#6
      - star-2214#2
      - star-2702#2
  - rule: IF customer 12_12_2001 THEN say what_was_your_mother_s_maiden_name
    support: 10
    probability: 1.0
    source: compiled
    evidence:
      - star-680#3
      - star-808#4
      - star-1262#4
  - rule: IF customer i_have_no_idea_i_never_use THEN say could_you_provide_your_date_of_birth_please
    support: 3
    probability: 0.3
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.3
      and_what_was_the_name_of_the_pet: 0.2
      can_you_tell_me_your_account_number_please: 0.2
    source: compiled
    evidence:
      - star-579#0
      - star-802#4
      - star-828#2
  - rule: IF customer i_have_no_idea_i_never_use, after what_was_your_mother_s_maiden_name THEN say and_what_was_the_name_of_the_pet
    support: 85
    probability: 0.6585
    alternatives:
      unfortunately_i_cannot_find_your_account: 0.1414
      i_am_sorry_but_i_cannot_authenticate: 0.1004
    source: compiled
    evidence:
      - star-1107#5
      - star-3489#7
      - star-4444#6
  - rule: IF customer i_have_no_idea_i_never_use, after could_you_provide_your_date_of_birth_please THEN say i_am_sorry_but_i_cannot_authenticate
    support: 76
    probability: 0.5148
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.1484
    source: compiled
    evidence:
      - star-1390#3
  - rule: IF customer i_have_no_idea_i_never_use, after may_i_have_your_date_of_birth THEN say i_am_sorry_but_i_cannot_authenticate
    support: 8
    probability: 0.4742
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.2625
      and_what_was_the_name_of_the_pet: 0.1288
    source: compiled
    evidence:
      - star-2921#3
  - rule: IF customer wait_i_think_my_pin_is_either_9503 THEN say your_report_has_been_successfully_submitted
    support: 13
    probability: 0.7222
    alternatives:
      could_you_provide_a_detailed_fraud_report_now: 0.1667
      and_what_was_the_name_of_the_pet: 0.1111
    source: compiled
    evidence:
      - star-801#4
      - star-806#4
      - star-890#4
  - rule: IF customer wait_i_think_my_pin_is_either_9503, after what_was_your_mother_s_maiden_name THEN say and_what_was_the_name_of_the_pet
    support: 86
    probability: 0.6134
    alternatives:
      your_report_has_been_successfully_submitted: 0.2739
    source: compiled
    evidence:
      - star-2142#7
  - rule: IF customer good_bye THEN say thank_you_and_goodbye
    support: 13
    probability: 1.0
    source: compiled
    evidence:
      - star-776#8
      - star-890#7
      - star-943#7
  - rule: IF customer actually_i_think_my_pin_might_be_1596 THEN say your_report_has_been_successfully_submitted
    support: 5
    probability: 0.5556
    alternatives:
      could_you_provide_a_detailed_fraud_report_now: 0.4444
    source: compiled
    evidence:
      - star-736#4
      - star-991#4
      - star-1036#6
  - rule: IF customer actually_i_think_my_pin_might_be_1596, after and_what_was_the_name_of_the_pet THEN say could_you_provide_a_detailed_fraud_report_now
    support: 23
    probability: 0.4714
    alternatives:
      your_report_has_been_successfully_submitted: 0.3876
    source: compiled
    evidence:
      - star-991#4
      - star-2976#6
  - rule: IF customer actually_i_think_my_pin_might_be_1596, after right_and_your_pin_as_well_please THEN say could_you_provide_a_detailed_fraud_report_now
    support: 21
    probability: 0.4455
    alternatives:
      your_report_has_been_successfully_submitted: 0.2693
      could_you_provide_your_date_of_birth_please: 0.1942
    source: compiled
    evidence:
      - star-1036#6
  - rule: IF customer thank_you_have_a_nice_day THEN say thank_you_and_goodbye
    support: 8
    probability: 1.0
    source: compiled
    evidence:
      - star-1470#7
      - star-1932#7
      - star-2126#5
  - rule: IF customer thank_you_have_a_nice_day, after could_you_provide_your_date_of_birth_please THEN say could_you_provide_your_date_of_birth_please
    support: 45
    probability: 0.322
    alternatives:
      what_was_your_mother_s_maiden_name: 0.1422
      i_am_sorry_but_i_cannot_authenticate: 0.1316
      your_report_has_been_successfully_submitted: 0.1035
    source: compiled
    evidence:
      - star-3196#4
  - rule: IF customer i_can_not_remember_i_am_sorry THEN say could_you_provide_your_date_of_birth_please
    support: 5
    probability: 0.5
    alternatives:
      what_was_your_mother_s_maiden_name: 0.3
      is_there_anything_else_that_i_can: 0.2
    source: compiled
    evidence:
      - star-1215#3
      - star-1482#5
      - star-1487#4
  - rule: IF customer i_can_not_remember_i_am_sorry, after i_need_it_to_authenticate_your_account THEN say is_there_anything_else_that_i_can
    support: 4
    probability: 0.3093
    alternatives:
      what_was_your_mother_s_maiden_name: 0.2694
      could_you_provide_your_date_of_birth_please: 0.2326
    source: compiled
    evidence:
      - star-1805#8
  - rule: IF customer i_can_not_remember_i_am_sorry, after could_you_provide_your_date_of_birth_please THEN say what_was_your_mother_s_maiden_name
    support: 81
    probability: 0.4746
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.1738
      could_you_provide_your_date_of_birth_please: 0.1435
      date_of_birth_and_answer_to_your_security: 0.1406
    source: compiled
    evidence:
      - star-2614#3
      - star-3367#4
      - star-3380#4
  - rule: IF customer i_don_t_remember_it_i_m_sorry THEN say could_you_provide_your_date_of_birth_please
    support: 4
    probability: 0.6667
    alternatives:
      what_was_your_mother_s_maiden_name: 0.3333
    source: compiled
    evidence:
      - star-1035#5
      - star-1268#7
      - star-1435#3
  - rule: IF customer i_don_t_remember_it_i_m_sorry, after i_need_it_to_authenticate_your_account THEN say what_was_your_mother_s_maiden_name
    support: 3
    probability: 0.333
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.2477
      is_there_anything_else_that_i_can: 0.1611
      i_am_sorry_but_i_cannot_authenticate: 0.1191
    source: compiled
    evidence:
      - star-3426#4
  - rule: IF customer i_don_t_remember_it_i_m_sorry, after i_am_sorry_i_don_t_quite_understand THEN say thank_you_and_goodbye
    support: 40
    probability: 0.3163
    alternatives:
      is_there_anything_else_that_i_can: 0.2098
      could_you_provide_your_date_of_birth_please: 0.1801
    source: compiled
    evidence:
      - star-3763#6
  - rule: IF customer i_am_missing_money THEN say i_am_sorry_i_don_t_quite_understand
    support: 4
    probability: 0.2667
    alternatives:
      your_report_has_been_successfully_submitted: 0.2
      could_i_get_your_full_name_please: 0.1333
      could_you_provide_your_date_of_birth_please: 0.1333
    source: compiled
    evidence:
      - star-591#5
      - star-736#5
      - star-784#6
  - rule: IF customer i_am_missing_money, after could_you_provide_a_detailed_fraud_report_now THEN say your_report_has_been_successfully_submitted
    support: 73
    probability: 0.7501
    source: compiled
    evidence:
      - star-591#5
      - star-736#5
      - star-1500#4
  - rule: IF customer hello_i_need_some_help THEN say hello_how_can_i_help
    support: 3
    probability: 0.25
    alternatives:
      is_there_anything_else_that_i_can: 0.25
      could_i_get_your_full_name_please: 0.1667
      could_you_provide_a_detailed_fraud_report_now: 0.1667
    source: compiled
    evidence:
      - star-601#0
      - star-732#4
      - star-1044#6
  - rule: IF customer hello_i_need_some_help, after i_am_sorry_but_i_cannot_authenticate THEN say i_am_sorry_i_don_t_quite_understand
    support: 27
    probability: 0.2331
    alternatives:
      i_need_it_to_authenticate_your_account: 0.1885
      is_there_anything_else_that_i_can: 0.1871
      i_am_sorry_but_i_cannot_authenticate: 0.145
    source: compiled
    evidence:
      - star-732#4
      - star-1044#6
      - star-2583#5
  - rule: IF customer hello_i_need_some_help, after i_am_sorry_i_don_t_quite_understand THEN say i_am_sorry_i_don_t_quite_understand
    support: 39
    probability: 0.4157
    alternatives:
      is_there_anything_else_that_i_can: 0.2156
      could_you_provide_a_detailed_fraud_report_now: 0.1462
    source: compiled
    evidence:
      - star-1044#7
      - star-3325#4
  - rule: IF customer hello_i_need_some_help, after your_report_has_been_successfully_submitted THEN say is_there_anything_else_that_i_can
    support: 113
    probability: 0.7223
    alternatives:
      your_report_has_been_successfully_submitted: 0.1099
    source: compiled
    evidence:
      - star-1537#6
      - star-2849#5
      - star-4021#5
  - rule: IF customer hello_i_need_some_help, topic closing THEN say is_there_anything_else_that_i_can
    support: 3
    probability: 0.2391
    alternatives:
      thank_you_and_goodbye: 0.2349
      your_report_has_been_successfully_submitted: 0.1613
      you_re_welcome_goodbye: 0.1509
    source: compiled
    evidence:
      - star-601#0
      - star-1537#6
      - star-2849#5
  - rule: IF customer cooper_and_my_pet_s_name_is_buddy THEN say could_you_provide_your_date_of_birth_please
    support: 6
    probability: 0.375
    alternatives:
      what_was_your_mother_s_maiden_name: 0.25
      could_you_provide_a_detailed_fraud_report_now: 0.125
      date_of_birth_and_answer_to_your_security: 0.125
    source: compiled
    evidence:
      - star-732#5
      - star-1215#2
      - star-1772#3
  - rule: IF customer cooper_and_my_pet_s_name_is_buddy, after what_was_your_mother_s_maiden_name THEN say what_was_your_mother_s_maiden_name
    support: 10
    probability: 0.2089
    alternatives:
      date_of_birth_and_answer_to_your_security: 0.1646
      could_you_provide_your_date_of_birth_please: 0.1376
      your_current_balance_is_660_in_credit: 0.1313
    source: compiled
    evidence:
      - star-2234#6
      - star-2343#3
  - rule: IF customer cooper_and_my_pet_s_name_is_buddy, after date_of_birth_and_answer_to_your_security THEN say date_of_birth_and_answer_to_your_security
    support: 3
    probability: 0.3531
    alternatives:
      what_was_your_mother_s_maiden_name: 0.2176
      could_you_provide_a_detailed_fraud_report_now: 0.1807
      your_current_balance_is_660_in_credit: 0.1199
    source: compiled
    evidence:
      - star-2445#2
      - star-3328#3
      - star-4324#5
  - rule: IF customer cooper_and_my_pet_s_name_is_buddy, after and_what_was_the_name_of_the_pet THEN say your_current_balance_is_660_in_credit
    support: 24
    probability: 0.336
    alternatives:
      what_was_your_mother_s_maiden_name: 0.1688
      date_of_birth_and_answer_to_your_security: 0.1536
      could_you_provide_your_date_of_birth_please: 0.1342
    source: compiled
    evidence:
      - star-2505#6
      - star-2597#4
      - star-3061#4
  - rule: IF customer oh_i_m_93_i_forgot_what THEN say could_you_provide_your_date_of_birth_please
    support: 5
    probability: 0.4545
    alternatives:
      is_there_anything_else_that_i_can: 0.3636
      may_i_have_your_date_of_birth: 0.1818
    source: compiled
    evidence:
      - star-618#3
      - star-664#6
      - star-1023#8
  - rule: IF customer oh_i_m_93_i_forgot_what, after your_report_has_been_successfully_submitted THEN say is_there_anything_else_that_i_can
    support: 113
    probability: 0.8686
    source: compiled
    evidence:
      - star-664#6
      - star-1023#8
      - star-4728#5
  - rule: IF customer oh_i_m_93_i_forgot_what, after hello_how_can_i_help THEN say could_i_get_your_full_name_please
    support: 54
    probability: 0.5738
    alternatives:
      is_there_anything_else_that_i_can: 0.1818
    source: compiled
    evidence:
      - star-2126#1
      - star-4355#8
  - rule: IF customer oh_i_m_93_i_forgot_what, topic closing THEN say thank_you_and_goodbye
    support: 3
    probability: 0.2915
    alternatives:
      is_there_anything_else_that_i_can: 0.273
      you_re_welcome_goodbye: 0.1761
      have_a_good_day: 0.1502
    source: compiled
    evidence:
      - star-664#6
      - star-1023#8
      - star-2445#7
  - rule: IF customer ok_i_will_try_again_later_when THEN say thank_you_and_goodbye
    support: 7
    probability: 0.6364
    alternatives:
      is_there_anything_else_that_i_can: 0.3636
    source: compiled
    evidence:
      - star-1045#8
      - star-1336#7
      - star-1447#8
  - rule: IF customer ok_i_will_try_again_later_when, after i_am_sorry_i_don_t_quite_understand THEN say is_there_anything_else_that_i_can
    support: 24
    probability: 0.4106
    alternatives:
      thank_you_and_goodbye: 0.3651
      i_am_sorry_i_don_t_quite_understand: 0.1595
    source: compiled
    evidence:
      - star-1045#8
      - star-1447#8
  - rule: IF customer thanks_again_have_a_good_day THEN say thank_you_and_goodbye
    support: 11
    probability: 1.0
    source: compiled
    evidence:
      - star-718#8
      - star-1199#7
      - star-1336#8
  - rule: IF customer thanks_for_all_of_your_help THEN say is_there_anything_else_that_i_can
    support: 6
    probability: 0.6
    alternatives:
      thank_you_and_goodbye: 0.4
    source: compiled
    evidence:
      - star-646#7
      - star-749#7
      - star-1488#8
  - rule: IF customer thanks_for_all_of_your_help, after thank_you_and_goodbye THEN say thank_you_and_goodbye
    support: 101
    probability: 0.8363
    source: compiled
    evidence:
      - star-2655#7
      - star-3524#8
  - rule: IF customer no_thank_you_goodbye THEN say thank_you_and_goodbye
    support: 10
    probability: 1.0
    source: compiled
    evidence:
      - star-1129#9
      - star-1156#7
      - star-1298#9
  - rule: IF customer katarina_miller_account_number_is_85731890 THEN say right_and_your_pin_as_well_please
    support: 3
    probability: 0.2727
    alternatives:
      could_you_provide_a_detailed_fraud_report_now: 0.1818
      could_you_provide_your_date_of_birth_please: 0.1818
      may_i_have_your_date_of_birth: 0.1818
    source: compiled
    evidence:
      - star-1069#1
      - star-1224#2
      - star-1341#3
  - rule: IF customer katarina_miller_account_number_is_85731890, after full_name_account_number_and_pin THEN say could_you_provide_your_date_of_birth_please
    support: 8
    probability: 0.4441
    alternatives:
      your_current_balance_is_660_in_credit: 0.2529
      right_and_your_pin_as_well_please: 0.1382
    source: compiled
    evidence:
      - star-1341#3
  - rule: IF customer i_don_t_recall THEN say could_you_provide_your_date_of_birth_please
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - star-1285#3
      - star-1537#2
      - star-2439#4
  - rule: IF customer i_don_t_recall, after could_you_provide_your_date_of_birth_please THEN say i_am_sorry_but_i_cannot_authenticate
    support: 74
    probability: 0.389
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.2668
      your_report_has_been_successfully_submitted: 0.1763
    source: compiled
    evidence:
      - star-1285#3
  - rule: IF customer ok_can_you_confirm_the_report_was_submitted THEN say your_report_has_been_successfully_submitted
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - star-1785#6
      - star-2537#7
      - star-3579#7
  - rule: IF customer i_can_t_remember_my_account_number THEN say could_you_provide_your_date_of_birth_please
    support: 7
    probability: 0.7
    alternatives:
      what_was_your_mother_s_maiden_name: 0.3
    source: compiled
    evidence:
      - star-648#1
      - star-680#2
      - star-1110#2
  - rule: IF customer i_am_just_so_upset_i_cannot_remember THEN say i_am_sorry_i_don_t_quite_understand
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - star-1214#4
      - star-1214#6
      - star-1766#5
  - rule: IF customer i_am_just_so_upset_i_cannot_remember, after right_and_your_pin_as_well_please THEN say could_you_provide_your_date_of_birth_please
    support: 89
    probability: 0.5549
    alternatives:
      your_report_has_been_successfully_submitted: 0.1684
    source: compiled
    evidence:
      - star-1214#4
  - rule: IF customer i_am_just_so_upset_i_cannot_remember, after your_report_has_been_successfully_submitted THEN say is_there_anything_else_that_i_can
    support: 112
    probability: 0.4653
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.2406
      your_report_has_been_successfully_submitted: 0.1292
    source: compiled
    evidence:
      - star-1214#6
      - star-1766#5
      - star-3834#5
  - rule: IF customer 31_06_1996 THEN say what_was_your_mother_s_maiden_name
    support: 7
    probability: 0.7778
    alternatives:
      and_what_was_the_name_of_the_pet: 0.2222
    source: compiled
    evidence:
      - star-1470#2
      - star-1876#2
      - star-2264#2
  - rule: IF customer 04_04_1990 THEN say what_was_your_mother_s_maiden_name
    support: 7
    probability: 1.0
    source: compiled
    evidence:
      - star-1980#3
      - star-2772#2
      - star-2843#2
  - rule: IF customer thanks_have_a_great_day THEN say thank_you_and_goodbye
    support: 4
    probability: 0.5714
    alternatives:
      is_there_anything_else_that_i_can: 0.4286
    source: compiled
    evidence:
      - star-719#7
      - star-1069#7
      - star-1275#7
  - rule: IF customer thanks_have_a_great_day, after i_am_sorry_but_i_cannot_authenticate THEN say is_there_anything_else_that_i_can
    support: 29
    probability: 0.3717
    alternatives:
      thank_you_and_goodbye: 0.308
      i_am_sorry_but_i_cannot_authenticate: 0.1133
    source: compiled
    evidence:
      - star-2710#8
      - star-3525#7
  - rule: IF customer thanks_have_a_great_day, after your_current_balance_is_660_in_credit THEN say is_there_anything_else_that_i_can
    support: 24
    probability: 0.6657
    alternatives:
      thank_you_and_goodbye: 0.3133
    source: compiled
    evidence:
      - star-2731#4
  - rule: IF customer thanks_have_a_great_day, after could_you_provide_your_date_of_birth_please THEN say i_am_sorry_but_i_cannot_authenticate
    support: 74
    probability: 0.4215
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.1285
      unfortunately_i_cannot_find_your_account: 0.119
    source: compiled
    evidence:
      - star-4503#5
  - rule: IF customer alright_thank_you_very_much THEN say is_there_anything_else_that_i_can
    support: 4
    probability: 0.5714
    alternatives:
      thank_you_and_goodbye: 0.4286
    source: compiled
    evidence:
      - star-1235#5
      - star-1429#8
      - star-1470#5
  - rule: IF customer my_name_is_brian_white_my_pin THEN say could_you_provide_your_date_of_birth_please
    support: 4
    probability: 0.6667
    alternatives:
      can_you_tell_me_your_account_number_please: 0.3333
    source: compiled
    evidence:
      - star-1176#1
      - star-2556#1
      - star-2702#1
  - rule: IF customer my_name_is_brian_white_my_pin, after could_i_get_your_full_name_please THEN say can_you_tell_me_your_account_number_please
    support: 251
    probability: 0.5158
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.4019
    source: compiled
    evidence:
      - star-1176#1
      - star-2702#1
      - star-3069#1
  - rule: IF customer my_name_is_brian_white_my_pin, after hello_how_can_i_help THEN say can_you_tell_me_your_account_number_please
    support: 12
    probability: 0.3655
    alternatives:
      could_i_get_your_full_name_please: 0.2737
      right_and_your_pin_as_well_please: 0.1322
    source: compiled
    evidence:
      - star-4458#1
      - star-4607#1
  - rule: IF customer my_pin_is_7402 THEN say your_report_has_been_successfully_submitted
    support: 5
    probability: 0.3846
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.2308
      your_current_balance_is_660_in_credit: 0.2308
      could_you_provide_a_detailed_fraud_report_now: 0.1538
    source: compiled
    evidence:
      - star-649#3
      - star-718#7
      - star-776#2
  - rule: IF customer my_pin_is_7402, after can_you_tell_me_your_account_number_please THEN say could_you_provide_your_date_of_birth_please
    support: 114
    probability: 0.4567
    alternatives:
      your_current_balance_is_660_in_credit: 0.145
      your_report_has_been_successfully_submitted: 0.1012
      could_you_provide_a_detailed_fraud_report_now: 0.1004
    source: compiled
    evidence:
      - star-649#3
      - star-1388#6
      - star-2680#1
  - rule: IF customer my_pin_is_7402, after right_and_your_pin_as_well_please THEN say your_current_balance_is_660_in_credit
    support: 19
    probability: 0.3123
    alternatives:
      your_report_has_been_successfully_submitted: 0.2953
      could_you_provide_your_date_of_birth_please: 0.2346
    source: compiled
    evidence:
      - star-718#7
      - star-3104#3
      - star-3659#3
  - rule: IF customer my_pin_is_7402, after full_name_account_number_and_pin THEN say could_you_provide_your_date_of_birth_please
    support: 9
    probability: 0.4177
    alternatives:
      your_current_balance_is_660_in_credit: 0.3373
      your_report_has_been_successfully_submitted: 0.1238
    source: compiled
    evidence:
      - star-776#2
      - star-4806#1
  - rule: IF customer my_pin_is_7402, after i_am_sorry_i_don_t_quite_understand THEN say i_am_the_customer_service_ai
    support: 2
    probability: 0.3191
    alternatives:
      could_you_provide_a_detailed_fraud_report_now: 0.1741
      may_i_have_your_date_of_birth: 0.1012
    source: compiled
    evidence:
      - star-1309#5
      - star-3749#4
  - rule: IF customer i_remember_my_pin_again_maybe THEN say your_report_has_been_successfully_submitted
    support: 6
    probability: 0.75
    alternatives:
      could_you_provide_a_detailed_fraud_report_now: 0.25
    source: compiled
    evidence:
      - star-913#7
      - star-1064#4
      - star-1224#4
  - rule: IF customer i_don_t_remember_my_pin THEN say what_was_your_mother_s_maiden_name
    support: 4
    probability: 0.5714
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.4286
    source: compiled
    evidence:
      - star-1156#2
      - star-1161#5
      - star-1266#4
  - rule: IF customer i_don_t_remember_my_pin, after can_you_tell_me_your_account_number_please THEN say could_you_provide_your_date_of_birth_please
    support: 114
    probability: 0.4929
    alternatives:
      what_was_your_mother_s_maiden_name: 0.3152
    source: compiled
    evidence:
      - star-1156#2
      - star-2597#2
      - star-2849#2
  - rule: IF customer i_don_t_remember_my_pin, after your_report_has_been_successfully_submitted THEN say is_there_anything_else_that_i_can
    support: 112
    probability: 0.6963
    alternatives:
      thank_you_and_goodbye: 0.1161
    source: compiled
    evidence:
      - star-1161#5
  - rule: IF customer i_don_t_remember_my_pin, after could_you_provide_a_detailed_fraud_report_now THEN say your_report_has_been_successfully_submitted
    support: 73
    probability: 0.6593
    source: compiled
    evidence:
      - star-1266#4
  - rule: IF customer i_don_t_remember_my_pin, after right_and_your_pin_as_well_please THEN say could_you_provide_your_date_of_birth_please
    support: 90
    probability: 0.387
    alternatives:
      what_was_your_mother_s_maiden_name: 0.2921
      your_current_balance_is_660_in_credit: 0.1552
    source: compiled
    evidence:
      - star-1932#2
      - star-2360#3
      - star-2908#4
  - rule: IF customer my_name_is_john_smith_and_i_want THEN say can_you_tell_me_your_account_number_please
    support: 2
    probability: 0.5
    alternatives:
      could_i_get_your_full_name_please: 0.5
    source: compiled
    evidence:
      - star-2055#0
      - star-2134#0
      - star-2731#1
  - rule: IF customer 300_was_debited_from_my_account THEN say your_report_has_been_successfully_submitted
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - star-704#5
      - star-864#5
      - star-1041#5
  - rule: IF customer okay_bye_now THEN say thank_you_and_goodbye
    support: 9
    probability: 0.8182
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.1818
    source: compiled
    evidence:
      - star-719#6
      - star-1309#3
      - star-1410#7
  - rule: IF customer okay_bye_now, after could_you_provide_your_date_of_birth_please THEN say could_you_provide_your_date_of_birth_please
    support: 45
    probability: 0.4642
    alternatives:
      what_was_your_mother_s_maiden_name: 0.1109
      i_am_sorry_but_i_cannot_authenticate: 0.1027
    source: compiled
    evidence:
      - star-1309#3
      - star-4560#3
  - rule: IF customer okay_bye_now, topic opening THEN say could_you_provide_your_date_of_birth_please
    support: 2
    probability: 0.6038
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.3962
    source: compiled
    evidence:
      - star-1309#3
      - star-4560#3
  - rule: IF customer i_think_my_pin_is_either_3100 THEN say your_report_has_been_successfully_submitted
    support: 7
    probability: 0.7778
    alternatives:
      could_you_provide_a_detailed_fraud_report_now: 0.2222
    source: compiled
    evidence:
      - star-986#4
      - star-1086#4
      - star-1787#4
  - rule: IF customer thanks_for_the_help THEN say thank_you_and_goodbye
    support: 7
    probability: 0.6364
    alternatives:
      is_there_anything_else_that_i_can: 0.3636
    source: compiled
    evidence:
      - star-614#7
      - star-776#7
      - star-1036#8
  - rule: IF customer thanks_for_the_help, after your_report_has_been_successfully_submitted THEN say is_there_anything_else_that_i_can
    support: 114
    probability: 0.6577
    alternatives:
      thank_you_and_goodbye: 0.3255
    source: compiled
    evidence:
      - star-1036#8
      - star-4575#3
  - rule: IF customer thanks_for_the_help, after i_am_sorry_but_i_cannot_authenticate THEN say is_there_anything_else_that_i_can
    support: 29
    probability: 0.4849
    alternatives:
      thank_you_and_goodbye: 0.4021
    source: compiled
    evidence:
      - star-1898#5
      - star-2603#7
      - star-4500#6
  - rule: IF customer no_goodbye THEN say thank_you_and_goodbye
    support: 7
    probability: 1.0
    source: compiled
    evidence:
      - star-618#5
      - star-732#8
      - star-747#6
  - rule: IF customer sure_my_account_number_is_351531510 THEN say right_and_your_pin_as_well_please
    support: 5
    probability: 0.7143
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.2857
    source: compiled
    evidence:
      - star-913#1
      - star-1019#1
      - star-1036#1
  - rule: IF customer i_don_t_understand THEN say i_am_sorry_i_don_t_quite_understand
    support: 3
    probability: 0.5
    alternatives:
      is_there_anything_else_that_i_can: 0.5
    source: compiled
    evidence:
      - star-680#6
      - star-1420#4
      - star-2170#5
  - rule: IF customer i_don_t_understand, after your_report_has_been_successfully_submitted THEN say is_there_anything_else_that_i_can
    support: 113
    probability: 0.6936
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.1297
    source: compiled
    evidence:
      - star-2439#6
      - star-2537#5
  - rule: IF customer i_don_t_understand, after could_you_provide_your_date_of_birth_please THEN say i_m_sorry_i_cannot_do_more_without
    support: 2
    probability: 0.2406
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.2331
      you_stated_you_lost_your_debit_card: 0.1068
    source: compiled
    evidence:
      - star-4450#2
  - rule: IF customer that_s_it_you_ve_been_helpful THEN say thank_you_and_goodbye
    support: 8
    probability: 1.0
    source: compiled
    evidence:
      - star-802#7
      - star-991#7
      - star-1268#3
  - rule: IF customer i_dont_remember_the_pin THEN say could_you_provide_your_date_of_birth_please
    support: 4
    probability: 0.3333
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.3333
      could_i_get_your_full_name_please: 0.1667
      your_report_has_been_successfully_submitted: 0.1667
    source: compiled
    evidence:
      - star-1199#3
      - star-1410#2
      - star-1410#3
  - rule: IF customer i_dont_remember_the_pin, after could_you_provide_your_date_of_birth_please THEN say i_am_sorry_but_i_cannot_authenticate
    support: 76
    probability: 0.4855
    alternatives:
      what_was_your_mother_s_maiden_name: 0.2001
      could_you_provide_your_date_of_birth_please: 0.1141
      your_report_has_been_successfully_submitted: 0.1003
    source: compiled
    evidence:
      - star-1410#3
      - star-3400#6
      - star-4360#6
  - rule: IF customer i_dont_remember_the_pin, after and_what_was_the_name_of_the_pet THEN say i_am_sorry_but_i_cannot_authenticate
    support: 25
    probability: 0.3953
    alternatives:
      your_report_has_been_successfully_submitted: 0.1691
      could_you_provide_a_detailed_fraud_report_now: 0.1349
      right_and_your_pin_as_well_please: 0.112
    source: compiled
    evidence:
      - star-1410#5
      - star-3351#4
  - rule: IF customer i_dont_remember_the_pin, after your_report_has_been_successfully_submitted THEN say is_there_anything_else_that_i_can
    support: 112
    probability: 0.4896
    alternatives:
      thank_you_and_goodbye: 0.1932
      your_report_has_been_successfully_submitted: 0.1849
    source: compiled
    evidence:
      - star-2276#5
      - star-3204#5
  - rule: IF customer i_dont_remember_the_pin, topic closing THEN say your_report_has_been_successfully_submitted
    support: 5
    probability: 0.2633
    alternatives:
      thank_you_and_goodbye: 0.2115
      is_there_anything_else_that_i_can: 0.1864
      you_re_welcome_goodbye: 0.1198
    source: compiled
    evidence:
      - star-2276#5
      - star-2572#7
      - star-2572#8
  - rule: IF customer 29_02_1980 THEN say what_was_your_mother_s_maiden_name
    support: 6
    probability: 0.75
    alternatives:
      right_and_your_pin_as_well_please: 0.25
    source: compiled
    evidence:
      - star-913#3
      - star-1185#7
      - star-1320#4
  - rule: IF customer i_forgot_it_my_mother_s_maiden THEN say and_what_was_the_name_of_the_pet
    support: 4
    probability: 0.5714
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.4286
    source: compiled
    evidence:
      - star-1862#3
      - star-2118#1
      - star-2249#3
  - rule: IF customer i_forgot_it_my_mother_s_maiden, after right_and_your_pin_as_well_please THEN say could_you_provide_your_date_of_birth_please
    support: 91
    probability: 0.5737
    alternatives:
      and_what_was_the_name_of_the_pet: 0.3179
    source: compiled
    evidence:
      - star-1862#3
      - star-2249#3
      - star-3475#2
  - rule: IF customer i_forgot_it_my_mother_s_maiden, after i_am_sorry_i_don_t_quite_understand THEN say could_you_provide_your_date_of_birth_please
    support: 11
    probability: 0.3309
    alternatives:
      thank_you_and_goodbye: 0.1553
      i_am_sorry_i_don_t_quite_understand: 0.146
    source: compiled
    evidence:
      - star-4801#6
  - rule: IF customer my_name_is_jane_doe THEN say can_you_tell_me_your_account_number_please
    support: 6
    probability: 1.0
    source: compiled
    evidence:
      - star-1394#1
      - star-1452#1
      - star-1772#1
  - rule: IF customer my_name_is_jane_doe, after can_you_tell_me_your_account_number_please THEN say could_you_provide_your_date_of_birth_please
    support: 112
    probability: 0.528
    alternatives:
      right_and_your_pin_as_well_please: 0.2052
    source: compiled
    evidence:
      - star-1833#1
  - rule: IF customer my_name_is_jane_doe, after full_name_account_number_and_pin THEN say date_of_birth_and_answer_to_your_security
    support: 3
    probability: 0.6672
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.1454
      can_you_tell_me_your_account_number_please: 0.1291
    source: compiled
    evidence:
      - star-4510#2
  - rule: IF customer i_just_remembered_my_pin_is_3941 THEN say your_report_has_been_successfully_submitted
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - star-1984#4
      - star-2249#4
      - star-2610#4
  - rule: IF customer my_pin_is_either_7402_or_3941 THEN say your_report_has_been_successfully_submitted
    support: 8
    probability: 1.0
    source: compiled
    evidence:
      - star-579#4
      - star-713#4
      - star-1000#4
  - rule: IF customer 1596 THEN say could_you_provide_a_detailed_fraud_report_now
    support: 3
    probability: 0.5
    alternatives:
      your_report_has_been_successfully_submitted: 0.5
    source: compiled
    evidence:
      - star-677#4
      - star-1918#4
      - star-2360#5
  - rule: IF customer 1596, after could_you_provide_your_date_of_birth_please THEN say your_report_has_been_successfully_submitted
    support: 60
    probability: 0.4522
    alternatives:
      could_you_provide_a_detailed_fraud_report_now: 0.2541
    source: compiled
    evidence:
      - star-1918#4
  - rule: IF customer you_too_goodbye THEN say thank_you_and_goodbye
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - star-680#9
      - star-718#5
      - star-802#3
  - rule: IF customer i_can_t_remember_it_too_many_numbers THEN say could_you_provide_your_date_of_birth_please
    support: 3
    probability: 0.6
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.4
    source: compiled
    evidence:
      - star-1023#2
      - star-1511#2
      - star-2189#2
  - rule: IF customer i_can_t_remember_it_too_many_numbers, after could_you_provide_your_date_of_birth_please THEN say i_am_sorry_but_i_cannot_authenticate
    support: 75
    probability: 0.5079
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.2137
      right_and_your_pin_as_well_please: 0.1082
    source: compiled
    evidence:
      - star-2189#2
      - star-2583#7
  - rule: IF customer i_can_t_remember_it_too_many_numbers, after i_need_it_to_authenticate_your_account THEN say i_am_sorry_but_i_cannot_authenticate
    support: 3
    probability: 0.428
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.3073
    source: compiled
    evidence:
      - star-3083#4
  - rule: IF customer i_don_t_have_my_account_number THEN say could_you_provide_your_date_of_birth_please
    support: 5
    probability: 1.0
    source: compiled
    evidence:
      - star-1805#2
      - star-1980#2
      - star-2196#1
  - rule: IF customer my_name_is_sarah_brown_and_i_would THEN say can_you_tell_me_your_account_number_please
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - star-1840#0
      - star-1876#0
      - star-2461#0
  - rule: IF customer hi_i_lost_my_debit_card_and_someone THEN say could_i_get_your_full_name_please
    support: 7
    probability: 0.7
    alternatives:
      your_report_has_been_successfully_submitted: 0.3
    source: compiled
    evidence:
      - star-677#5
      - star-1320#1
      - star-2505#0
  - rule: IF customer hi_i_lost_my_debit_card_and_someone, after could_you_provide_a_detailed_fraud_report_now THEN say your_report_has_been_successfully_submitted
    support: 73
    probability: 0.7033
    alternatives:
      could_you_provide_a_detailed_fraud_report_now: 0.1098
    source: compiled
    evidence:
      - star-677#5
      - star-3557#5
      - star-3749#5
  - rule: IF customer hi_i_lost_my_debit_card_and_someone, after your_report_has_been_successfully_submitted THEN say thank_you_and_goodbye
    support: 90
    probability: 0.4597
    alternatives:
      your_report_has_been_successfully_submitted: 0.274
      is_there_anything_else_that_i_can: 0.1841
    source: compiled
    evidence:
      - star-3104#4
  - rule: IF customer i_have_noticed_suspicious_activity_on_my_account THEN say could_i_get_your_full_name_please
    support: 6
    probability: 1.0
    source: compiled
    evidence:
      - star-1179#0
      - star-1246#1
      - star-2017#1
  - rule: IF customer i_have_noticed_suspicious_activity_on_my_account, after could_you_provide_a_detailed_fraud_report_now THEN say your_report_has_been_successfully_submitted
    support: 73
    probability: 0.7339
    alternatives:
      could_i_get_your_full_name_please: 0.1463
    source: compiled
    evidence:
      - star-3531#4
  - rule: IF customer someone_transferred_money_out_of_my_account THEN say could_i_get_your_full_name_please
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - star-1430#0
      - star-2734#0
      - star-3328#0
  - rule: IF customer someone_transferred_money_out_of_my_account, after i_am_sorry_i_don_t_quite_understand THEN say could_you_provide_your_date_of_birth_please
    support: 9
    probability: 0.2115
    alternatives:
      thank_you_and_goodbye: 0.1795
      i_am_sorry_i_don_t_quite_understand: 0.1688
    source: compiled
    evidence:
      - star-4347#5
  - rule: IF customer i_m_so_confused THEN say i_am_sorry_but_i_cannot_authenticate
    support: 2
    probability: 0.3333
    alternatives:
      thank_you_and_goodbye: 0.3333
      what_was_your_mother_s_maiden_name: 0.3333
    source: compiled
    evidence:
      - star-725#5
      - star-1309#8
      - star-1342#4
  - rule: IF customer i_m_so_confused, after could_you_provide_your_date_of_birth_please THEN say what_was_your_mother_s_maiden_name
    support: 80
    probability: 0.3959
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.2691
      i_need_information_to_verify_your_identity: 0.1388
    source: compiled
    evidence:
      - star-2017#4
      - star-2583#3
      - star-3154#3
  - rule: IF customer i_m_so_confused, after thank_you_and_goodbye THEN say thank_you_and_goodbye
    support: 100
    probability: 0.7866
    source: compiled
    evidence:
      - star-3445#8
  - rule: IF customer i_m_so_confused, topic closing THEN say thank_you_and_goodbye
    support: 2
    probability: 0.2897
    alternatives:
      is_there_anything_else_that_i_can: 0.2138
      your_report_has_been_successfully_submitted: 0.1634
      have_a_good_day: 0.148
    source: compiled
    evidence:
      - star-1309#8
      - star-1342#4
      - star-3445#8
  - rule: IF customer okay_thank THEN say thank_you_and_goodbye
    support: 6
    probability: 0.6667
    alternatives:
      is_there_anything_else_that_i_can: 0.3333
    source: compiled
    evidence:
      - star-808#8
      - star-1787#5
      - star-2030#6
  - rule: IF customer okay_thank, after your_report_has_been_successfully_submitted THEN say is_there_anything_else_that_i_can
    support: 113
    probability: 0.4896
    alternatives:
      thank_you_and_goodbye: 0.4007
      i_am_sorry_i_don_t_quite_understand: 0.1001
    source: compiled
    evidence:
      - star-808#8
      - star-1787#5
      - star-3273#5
  - rule: IF customer okay_thank, after your_current_balance_is_660_in_credit THEN say is_there_anything_else_that_i_can
    support: 24
    probability: 0.5019
    alternatives:
      thank_you_and_goodbye: 0.4845
    source: compiled
    evidence:
      - star-3601#6
      - star-4679#7
      - star-4745#6
  - rule: IF customer no_that_will_be_all_thank THEN say thank_you_and_goodbye
    support: 9
    probability: 0.6429
    alternatives:
      your_report_has_been_successfully_submitted: 0.2143
      i_am_sorry_i_don_t_quite_understand: 0.1429
    source: compiled
    evidence:
      - star-649#7
      - star-901#8
      - star-943#6
  - rule: IF customer i_ve_forgotten THEN say could_you_provide_your_date_of_birth_please
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - star-802#1
      - star-1086#0
      - star-1172#5
  - rule: IF customer i_ve_forgotten, after could_you_provide_a_detailed_fraud_report_now THEN say your_report_has_been_successfully_submitted
    support: 73
    probability: 0.663
    alternatives:
      could_you_provide_a_detailed_fraud_report_now: 0.1183
    source: compiled
    evidence:
      - star-1172#5
  - rule: IF customer i_ve_forgotten, after i_am_sorry_i_don_t_quite_understand THEN say i_am_sorry_i_don_t_quite_understand
    support: 38
    probability: 0.497
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.1264
    source: compiled
    evidence:
      - star-3503#7
  - rule: IF customer that_is_all_for_today_thanks THEN say thank_you_and_goodbye
    support: 6
    probability: 1.0
    source: compiled
    evidence:
      - star-890#6
      - star-1830#4
      - star-2028#6
  - rule: IF customer there_have_been_several_10_transfers_out THEN say your_report_has_been_successfully_submitted
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - star-614#5
      - star-1199#5
      - star-1971#5
  - rule: IF customer my_name_is_john_smith THEN say can_you_tell_me_your_account_number_please
    support: 5
    probability: 1.0
    source: compiled
    evidence:
      - star-2000#1
      - star-2270#2
      - star-3259#1
  - rule: IF customer have_a_good_one THEN say thank_you_and_goodbye
    support: 4
    probability: 1.0
    source: compiled
    evidence:
      - star-681#7
      - star-1503#9
      - star-3289#6
  - rule: IF customer cooper THEN say and_what_was_the_name_of_the_pet
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - star-1341#5
      - star-1363#3
      - star-1832#5
  - rule: IF customer cooper, after i_am_sorry_but_i_cannot_authenticate THEN say i_am_sorry_but_i_cannot_authenticate
    support: 25
    probability: 0.3662
    alternatives:
      could_you_provide_a_detailed_fraud_report_now: 0.1417
      and_what_was_the_name_of_the_pet: 0.1245
    source: compiled
    evidence:
      - star-2420#2
  - rule: IF customer my_pin_is_9431 THEN say could_you_provide_a_detailed_fraud_report_now
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - star-681#4
      - star-1035#7
      - star-1036#5
  - rule: IF customer my_pin_is_9431, after right_and_your_pin_as_well_please THEN say your_current_balance_is_660_in_credit
    support: 17
    probability: 0.257
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.2134
      could_you_provide_a_detailed_fraud_report_now: 0.2024
      can_you_try_to_remember_your_birthday: 0.183
    source: compiled
    evidence:
      - star-1035#7
      - star-3790#2
  - rule: IF customer wait_it_was_either_9431_or_3100 THEN say your_report_has_been_successfully_submitted
    support: 6
    probability: 1.0
    source: compiled
    evidence:
      - star-756#4
      - star-943#4
      - star-1492#4
  - rule: IF customer oh_i_remember_my_pin_its_either_3941 THEN say could_you_provide_a_detailed_fraud_report_now
    support: 3
    probability: 0.5
    alternatives:
      your_report_has_been_successfully_submitted: 0.5
    source: compiled
    evidence:
      - star-664#4
      - star-821#4
      - star-1497#4
  - rule: IF customer oh_i_remember_my_pin_its_either_3941, after could_you_provide_your_date_of_birth_please THEN say your_report_has_been_successfully_submitted
    support: 60
    probability: 0.3748
    alternatives:
      could_you_provide_a_detailed_fraud_report_now: 0.2883
      i_am_sorry_but_i_cannot_authenticate: 0.2044
    source: compiled
    evidence:
      - star-664#4
      - star-4607#4
  - rule: IF customer i_don_t_know_it_off_the_top THEN say could_you_provide_your_date_of_birth_please
    support: 2
    probability: 0.5
    alternatives:
      right_and_your_pin_as_well_please: 0.5
    source: compiled
    evidence:
      - star-1110#4
      - star-2112#2
      - star-2458#2
  - rule: IF customer i_don_t_know_it_off_the_top, after can_you_tell_me_your_account_number_please THEN say right_and_your_pin_as_well_please
    support: 151
    probability: 0.5038
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.2422
      what_is_your_pin_number: 0.1457
    source: compiled
    evidence:
      - star-2112#2
      - star-2458#2
      - star-3196#2
  - rule: IF customer i_cannot_remember_it_for_the_life THEN say could_you_provide_your_date_of_birth_please
    support: 3
    probability: 0.6
    alternatives:
      what_was_your_mother_s_maiden_name: 0.4
    source: compiled
    evidence:
      - star-614#3
      - star-1187#2
      - star-1363#2
  - rule: IF customer i_cannot_remember_it_for_the_life, after your_report_has_been_successfully_submitted THEN say is_there_anything_else_that_i_can
    support: 112
    probability: 0.6902
    alternatives:
      thank_you_and_goodbye: 0.1149
    source: compiled
    evidence:
      - star-1814#5
  - rule: IF customer i_cannot_remember_it_for_the_life, after could_you_provide_your_date_of_birth_please THEN say what_was_your_mother_s_maiden_name
    support: 81
    probability: 0.48
    alternatives:
      could_you_provide_your_date_of_birth_please: 0.1555
      date_of_birth_and_answer_to_your_security: 0.1173
      your_report_has_been_successfully_submitted: 0.1027
    source: compiled
    evidence:
      - star-2976#4
  - rule: IF customer i_cannot_remember_it_for_the_life, after what_was_your_mother_s_maiden_name THEN say and_what_was_the_name_of_the_pet
    support: 85
    probability: 0.6397
    source: compiled
    evidence:
      - star-3154#4
  - rule: IF customer i_cannot_remember_it_for_the_life, after and_what_was_the_name_of_the_pet THEN say date_of_birth_and_answer_to_your_security
    support: 3
    probability: 0.251
    alternatives:
      your_report_has_been_successfully_submitted: 0.1996
      what_was_your_mother_s_maiden_name: 0.1969
      could_you_provide_your_date_of_birth_please: 0.13
    source: compiled
    evidence:
      - star-3489#3
  - rule: IF customer katarina_miller_i_can_t_remember_my_account THEN say could_you_provide_your_date_of_birth_please
    support: 10
    probability: 1.0
    source: compiled
    evidence:
      - star-618#1
      - star-704#2
      - star-741#1
  - rule: IF customer i_have_noticed_a_lot_of_money_transfers THEN say could_i_get_your_full_name_please
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - star-815#1
      - star-1185#1
      - star-2577#0
  - rule: IF customer i_have_noticed_a_lot_of_money_transfers, after could_you_provide_a_detailed_fraud_report_now THEN say your_report_has_been_successfully_submitted
    support: 73
    probability: 0.8112
    source: compiled
    evidence:
      - star-3239#6
  - rule: IF customer someone_keeps_taking_10_00_out THEN say could_i_get_your_full_name_please
    support: 6
    probability: 0.75
    alternatives:
      your_report_has_been_successfully_submitted: 0.25
    source: compiled
    evidence:
      - star-601#1
      - star-901#4
      - star-901#6
  - rule: IF customer someone_keeps_taking_10_00_out, after i_am_sorry_but_i_cannot_authenticate THEN say i_am_sorry_but_i_cannot_authenticate
    support: 25
    probability: 0.2487
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.1915
      your_report_has_been_successfully_submitted: 0.1233
      thank_you_and_goodbye: 0.112
    source: compiled
    evidence:
      - star-901#4
  - rule: IF customer someone_keeps_taking_10_00_out, after thank_you_and_goodbye THEN say you_too
    support: 3
    probability: 0.4438
    alternatives:
      thank_you_and_goodbye: 0.3309
      i_am_sorry_i_don_t_quite_understand: 0.1107
    source: compiled
    evidence:
      - star-2445#6
      - star-2986#7
      - star-4728#7
  - rule: IF customer someone_keeps_taking_10_00_out, after could_you_provide_a_detailed_fraud_report_now THEN say your_report_has_been_successfully_submitted
    support: 74
    probability: 0.7029
    alternatives:
      what_was_your_mother_s_maiden_name: 0.1002
    source: compiled
    evidence:
      - star-4520#4
      - star-4684#6
  - rule: IF customer someone_keeps_taking_10_00_out, topic closing THEN say your_report_has_been_successfully_submitted
    support: 4
    probability: 0.4137
    alternatives:
      thank_you_and_goodbye: 0.246
      is_there_anything_else_that_i_can: 0.1958
    source: compiled
    evidence:
      - star-1086#6
      - star-1285#6
      - star-2445#6
  - rule: IF customer thank_you_so_much_i_really_appreciate THEN say thank_you_and_goodbye
    support: 3
    probability: 0.6
    alternatives:
      is_there_anything_else_that_i_can: 0.4
    source: compiled
    evidence:
      - star-2021#5
      - star-2030#5
      - star-2509#7
  - rule: IF customer thank_you_so_much_i_really_appreciate, after your_report_has_been_successfully_submitted THEN say is_there_anything_else_that_i_can
    support: 112
    probability: 0.5737
    alternatives:
      thank_you_and_goodbye: 0.398
    source: compiled
    evidence:
      - star-2021#5
      - star-2030#5
      - star-2509#7
  - rule: IF customer thank_you_so_much_i_really_appreciate, after could_you_provide_your_date_of_birth_please THEN say could_you_provide_your_date_of_birth_please
    support: 45
    probability: 0.3269
    alternatives:
      what_was_your_mother_s_maiden_name: 0.1452
      i_am_sorry_but_i_cannot_authenticate: 0.1344
      your_report_has_been_successfully_submitted: 0.1057
    source: compiled
    evidence:
      - star-4503#3
  - rule: IF customer wait_my_pin_was_either_5380_or_3100 THEN say your_report_has_been_successfully_submitted
    support: 7
    probability: 1.0
    source: compiled
    evidence:
      - star-784#4
      - star-1161#4
      - star-1285#4
  - rule: IF customer 25_03_1998 THEN say what_was_your_mother_s_maiden_name
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - star-1347#5
      - star-1832#3
      - star-2556#2
  - rule: IF customer i_like_chicken THEN say i_am_sorry_i_don_t_quite_understand
    support: 4
    probability: 0.6667
    alternatives:
      i_am_the_customer_service_ai: 0.3333
    source: compiled
    evidence:
      - star-1011#5
      - star-1224#5
      - star-1291#4
  - rule: IF customer i_like_chicken, after i_am_the_customer_service_ai THEN say i_am_the_customer_service_ai
    support: 3
    probability: 0.9717
    source: compiled
    evidence:
      - star-1291#6
  - rule: IF customer jane_doe_account_number_is_9931939443153_and_pin THEN say right_and_your_pin_as_well_please
    support: 2
    probability: 1.0
    source: compiled
    evidence:
      - star-3475#1
      - star-3531#2
      - star-3556#1
  - rule: IF customer great_that_s_more_than_i_thought_thanks THEN say is_there_anything_else_that_i_can
    support: 2
    probability: 0.5
    alternatives:
      thank_you_and_goodbye: 0.5
    source: compiled
    evidence:
      - star-2296#3
      - star-2318#5
      - star-2617#4
  - rule: IF customer wow_that_was_fast THEN say is_there_anything_else_that_i_can
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - star-579#6
      - star-719#2
      - star-1076#4
  - rule: IF customer wow_that_was_fast, after thank_you_and_goodbye THEN say thank_you_and_goodbye
    support: 99
    probability: 0.6714
    alternatives:
      is_there_anything_else_that_i_can: 0.1076
    source: compiled
    evidence:
      - star-2276#7
  - rule: IF customer yes_it_is_jane_doe_my_account_number THEN say could_you_provide_your_date_of_birth_please
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - star-646#1
      - star-1285#1
      - star-1787#1
  - rule: IF customer hi_i_am_katarina_miller_and_would THEN say can_you_tell_me_your_account_number_please
    support: 3
    probability: 1.0
    source: compiled
    evidence:
      - star-2100#0
      - star-3471#1
      - star-3486#0
  - rule: IF unknown THEN say is_there_anything_else_that_i_can
    support: 29
    probability: 0.1495
    alternatives:
      thank_you_and_goodbye: 0.1495
      i_am_sorry_i_don_t_quite_understand: 0.134
    source: compiled
    evidence:
      - star-607#4
      - star-607#7
      - star-646#6
  - rule: IF unknown, after i_am_sorry_but_i_cannot_authenticate THEN say thank_you_and_goodbye
    support: 53
    probability: 0.2237
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.1752
      i_am_sorry_i_don_t_quite_understand: 0.1562
      is_there_anything_else_that_i_can: 0.1488
    source: compiled
    evidence:
      - star-607#4
      - star-607#7
      - star-680#8
  - rule: IF unknown, after thank_you_and_goodbye THEN say thank_you_and_goodbye
    support: 124
    probability: 0.5187
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.2072
    source: compiled
    evidence:
      - star-648#6
      - star-747#7
      - star-802#8
  - rule: IF unknown, after could_you_provide_your_date_of_birth_please THEN say what_was_your_mother_s_maiden_name
    support: 89
    probability: 0.3434
    alternatives:
      your_report_has_been_successfully_submitted: 0.139
      i_am_sorry_but_i_cannot_authenticate: 0.1318
    source: compiled
    evidence:
      - star-681#3
      - star-747#4
      - star-776#3
  - rule: IF unknown, after what_was_your_mother_s_maiden_name THEN say and_what_was_the_name_of_the_pet
    support: 89
    probability: 0.6009
    alternatives:
      what_was_your_mother_s_maiden_name: 0.1257
    source: compiled
    evidence:
      - star-749#5
      - star-808#5
      - star-1320#5
  - rule: IF unknown, after i_am_sorry_i_don_t_quite_understand THEN say i_am_sorry_i_don_t_quite_understand
    support: 60
    probability: 0.3243
    alternatives:
      thank_you_and_goodbye: 0.2284
      is_there_anything_else_that_i_can: 0.2004
    source: compiled
    evidence:
      - star-771#4
      - star-885#6
      - star-1044#8
  - rule: IF unknown, after and_what_was_the_name_of_the_pet THEN say your_report_has_been_successfully_submitted
    support: 48
    probability: 0.2633
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.1271
      could_you_provide_a_detailed_fraud_report_now: 0.1231
      and_what_was_the_name_of_the_pet: 0.1062
    source: compiled
    evidence:
      - star-815#6
      - star-1129#8
      - star-1156#5
  - rule: IF unknown, after date_of_birth_and_answer_to_your_security THEN say date_of_birth_and_answer_to_your_security
    support: 4
    probability: 0.1705
    alternatives:
      your_report_has_been_successfully_submitted: 0.1548
      you_re_welcome_goodbye: 0.1455
      what_was_your_mother_s_maiden_name: 0.1352
    source: compiled
    evidence:
      - star-828#4
      - star-1336#4
  - rule: IF unknown, after may_i_have_your_date_of_birth THEN say i_am_sorry_but_i_cannot_authenticate
    support: 21
    probability: 0.2957
    alternatives:
      what_was_your_mother_s_maiden_name: 0.2353
      i_am_sorry_i_don_t_quite_understand: 0.1612
      and_what_was_the_name_of_the_pet: 0.1025
    source: compiled
    evidence:
      - star-1069#3
      - star-2270#3
      - star-2491#7
  - rule: IF unknown, after is_there_anything_else_that_i_can THEN say thank_you_and_goodbye
    support: 164
    probability: 0.5328
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.2774
    source: compiled
    evidence:
      - star-1076#8
      - star-1235#4
      - star-1235#7
  - rule: IF unknown, after can_you_tell_me_your_account_number_please THEN say could_you_provide_your_date_of_birth_please
    support: 120
    probability: 0.253
    alternatives:
      i_am_sorry_i_don_t_quite_understand: 0.1319
      what_was_your_mother_s_maiden_name: 0.1217
    source: compiled
    evidence:
      - star-1185#3
      - star-1246#3
      - star-1246#6
  - rule: IF unknown, after hello_how_can_i_help THEN say full_name_account_number_and_pin
    support: 3
    probability: 0.1557
    alternatives:
      could_i_get_your_full_name_please: 0.133
      is_there_anything_else_that_i_can: 0.1094
      thank_you_and_goodbye: 0.1034
    source: compiled
    evidence:
      - star-1246#4
  - rule: IF unknown, after unfortunately_i_cannot_find_your_account THEN say thank_you_and_goodbye
    support: 33
    probability: 0.3719
    alternatives:
      is_there_anything_else_that_i_can: 0.335
    source: compiled
    evidence:
      - star-3083#7
      - star-4560#8
  - rule: IF unknown, topic opening THEN say could_you_provide_your_date_of_birth_please
    support: 36
    probability: 0.1497
    alternatives:
      i_am_sorry_but_i_cannot_authenticate: 0.1227
      what_was_your_mother_s_maiden_name: 0.1187
    source: compiled
    evidence:
      - star-607#4
      - star-607#7
      - star-680#8
