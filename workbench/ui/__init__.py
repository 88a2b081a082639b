"""The browser workbench: the viser server and its edge (access, direct writes), the field scene,
the panels, the timeline and the typed commands the page sends to the live loop.
"""
