"""Learning: networks, returns and losses for the robots (MA-POCA) and the fire agent (PPO)."""
