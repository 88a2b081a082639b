"""Skill Workbench: write, test and tune RoboCup SSL robot skills (see the README's Architecture).

Skills import `workbench.api` only; the parts live in model/, config/, sim/, runtime/, plays/,
trials/, recording/ and ui/, each package's docstring saying what it owns.
"""
