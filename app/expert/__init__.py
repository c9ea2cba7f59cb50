"""Geodesic planning on an occupancy grid, and the shortest-path expert built on it."""

from app.expert.navgrid import GeodesicField, NavGrid, navgrid_for
from app.expert.shortest_path import ShortestPathExpert

__all__ = ["GeodesicField", "NavGrid", "ShortestPathExpert", "navgrid_for"]
