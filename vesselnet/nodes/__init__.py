"""Node conditions: boundaries, junctions and the catheter tip (see :mod:`.base`)."""

from .base import ENTRY_POINT_GROUP, EndInfo, EndTraces, NodeCondition, node_type, node_types, register

__all__ = ["ENTRY_POINT_GROUP", "EndInfo", "EndTraces", "NodeCondition", "node_type", "node_types",
           "register"]
