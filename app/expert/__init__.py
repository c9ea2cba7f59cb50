"""The shortest-path expert (the paper's simulated human), planning on the scene's
geodesic grid (:mod:`app.scenarios.navgrid`)."""

from app.expert.shortest_path import ShortestPathExpert

__all__ = ["ShortestPathExpert"]
