#!/bin/sh
# A peer that never answers (tests/hil): it reads nothing and writes nothing until it is killed.
exec sleep 600
