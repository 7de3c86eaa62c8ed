# freshness_gate
