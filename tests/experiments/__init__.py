"""The tables and simulations of app.experiments, on tiny budgets."""
