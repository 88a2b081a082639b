"""The SSL protocols' messages: ``.proto`` files written from the protocols' own definitions
(SSL-Vision, the SSL simulation protocol, grSim) and the ``_pb2`` modules the install compiles
from them (workbench/ssl/proto_build.py). Import the generated modules from here."""
