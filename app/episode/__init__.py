"""One episode, from reset to its record: the step loop that asks the gate and hands
control between the agent and the helper (``loop``), several episodes stepped in lockstep
so a batch of them shares one forward pass (``lockstep``), the record each episode leaves
(``records``) and the per-step log of who acted (``interventions``).

It may import the roles (agent, gate, helper, takeover), the world and the measures; the
runner, the console and the experiments call it, and it calls none of them."""
