"""SSL networking: vision in and out, robot commands out (see workbench/ssl/link.py)."""
