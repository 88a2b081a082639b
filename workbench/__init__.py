"""Skill Workbench: write, test and tune RoboCup SSL robot skills (see the README's Architecture).

Skills import `workbench.api` only; the parts live in model/, config/, sim/, runtime/, plays/,
trials/, recording/ and ui/, each package's docstring saying what it owns. Importing the package
makes Enum member reads plain class-attribute reads on Python 3.11, as 3.12 does
(:mod:`workbench.enum_access`).
"""

from workbench import enum_access as _enum_access  # noqa: F401 - imported for its effect
