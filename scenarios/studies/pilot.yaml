# A study protocol in the askhelp-study/1 form (see README, "Study sessions").
format: askhelp-study/1
name: pilot                           # recorded with every session; export --study pilot
scenario: ../transfer/stata-fixed.yaml  # relative to this file
episodes: 6                           # drawn with `seed` (or a list of episode ids)
seed: 0
conditions:                           # what decides when the robot asks
  - {name: learned, gate: learned}                  # the shipped gate, lambda_h = 0.5
  - {name: entropy, gate: "entropy:1.0"}            # explicit uncertainty
  - {name: manual, gate: always, agent: nav}        # the operator drives every step
blocks: 1                             # each block runs every condition once
order: latin-square                   # Williams design over the participants below
participants: [p01, p02, p03, p04, p05, p06]
