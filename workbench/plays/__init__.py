"""Skill plays: the play file (world set-up and skill assignment), validations, and the
opponents' scripted behaviours."""
