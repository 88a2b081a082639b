"""The skill runtime: Skill and SkillSet (the seed's lifecycle), vision, motion control, and
the Session that runs one frame after another."""
