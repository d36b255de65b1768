"""The vehicle: its description (components, circuits, mounts), materials and the phone's mount."""
