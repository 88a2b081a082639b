"""Value types every layer shares: the field's geometry, the world's state, plane geometry,
the Destination (a robot's command) and the system constants."""
