"""The shortest-path expert (app.expert): the paper's simulated human."""
