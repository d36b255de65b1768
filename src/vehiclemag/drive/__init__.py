"""The drive stage: SUMO scenarios and demand, the ego's run, and the smooth trajectory it gives."""
