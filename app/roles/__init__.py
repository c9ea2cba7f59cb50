"""The roles an episode is played by, and how each is named and built: the protocols an
agent, a gate and a helper keep (``protocols``), their builders from a spec string
(``agents``, ``gates``, ``helpers``, with plugins found through entry points by
``tools.registry``), the rule that hands control back (``takeover``), the online
threshold an adaptive gate moves (``online_threshold``), success targets and what
the robot senses of its own progress (``recent_progress``); the shipped defaults live
beside the policies (``policies.defaults``).

It may import the world, the scenes, the expert and the tools; it knows nothing of an
episode's loop, the runner or the console, so a new role never needs them."""
