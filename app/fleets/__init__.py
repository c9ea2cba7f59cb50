"""How a fleet of robots is shared between operators, apart from any robot or web page:
allocation policies for the help queue (``allocation``), dealing robots to operators
(``dealing``) and operator names (``operator_names``).

It imports nothing else of ``app``: the console's desk, the studies and the fleet
simulations use the same rules."""
