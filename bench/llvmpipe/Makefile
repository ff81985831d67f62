# bench: baft's benchmark scenes drawn by Mesa llvmpipe through OSMesa.
#   make          -> build/bench
#   make clean
# Needs libosmesa6-dev, libglu1-mesa-dev and libpng-dev (Debian).
CC      ?= cc
CFLAGS  ?= -O2 -g -Wall -Wextra -std=gnu11
# OSMesa first: GLU's own gl* calls must bind to OSMesa's GL, not to GLVND's libGL.
LDLIBS  = -lOSMesa -lGLU -lpng -lm

build/bench: bench.c | build
	$(CC) $(CFLAGS) $< -o $@ $(LDLIBS)

build:
	mkdir -p build

clean:
	rm -rf build

.PHONY: clean
