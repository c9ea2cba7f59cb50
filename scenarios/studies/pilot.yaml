# A study protocol in the askhelp-study/1 form (see README, "Study sessions").
format: askhelp-study/1
name: pilot                           # recorded with every session; export --study pilot
scenario: ../transfer/stata-fixed.yaml  # relative to this file
episodes: 6                           # drawn with `seed` (or a list of episode ids)
seed: 0
conditions:                           # what decides when the robot asks
  # the console's default: the deploy-tuned gate and nav policy, help in sustained takeovers
  - {name: default, gate: "learned:gate-deploy.pt:greedy:ask=0.98+stop-check", agent: "nav:nav-deploy.pt",
     takeover: "sustained:min=4"}
  - {name: per-step, gate: learned}                 # the paper's gate (lambda_h = 0.5), asked every step
  - {name: manual, gate: always, agent: nav}        # the operator drives every step
blocks: 1                             # each block runs every condition once
order: latin-square                   # Williams design over the participants below
participants: [p01, p02, p03, p04, p05, p06]
questionnaires:                       # what participants say, beside what they did
  - {id: tlx, builtin: nasa-tlx, after: condition}  # raw TLX; add `weighted: true` for the 15 comparisons
  - {id: sus, builtin: sus, after: session}         # the System Usability Scale, once at the end
