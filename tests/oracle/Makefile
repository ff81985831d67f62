# glscript: OpenGL (Mesa llvmpipe via OSMesa) oracle for baft.  See README.md.
#   make          -> build/glscript
#   make check    -> renders the proof scripts and compares them byte for byte
#                    with the reference PNGs in $(REF_OUT)
#   make clean
CC      ?= cc
CFLAGS  ?= -O2 -g -Wall -Wextra -std=gnu11
# -lOSMesa must come before -lGLU so GLU's gl* calls resolve to OSMesa.
LDLIBS  = -lOSMesa -lGLU -lpng -lm
REF_OUT ?= /work/shared/reference/out
CHECKS  = cube_t0 floor_mipmap wrap_modes quad_fakesphere floor_nearest floor_linear \
          floor_mandrill_mipmap sphere_modulate cylinder_wrap spheremap_env \
          cubemap_reflect shadow_planar shadow_map

build/glscript: glscript.c | build
	$(CC) $(CFLAGS) $< -o $@ $(LDLIBS)

build:
	mkdir -p build

check: build/glscript
	@set -e; for s in $(CHECKS); do \
	  ./build/glscript scripts/$$s.gl build/$$s.png; \
	  if cmp -s build/$$s.png $(REF_OUT)/$$s.png; then echo "identical  $$s"; \
	  else echo "DIFFERENT  $$s"; exit 1; fi; \
	done

clean:
	rm -rf build

.PHONY: check clean
