"""The sensing stage: the Earth field, disturbances, sensor models and the log a phone records."""
