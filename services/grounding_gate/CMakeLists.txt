# grounding_gate
