# Out-of-tree build of the engine-wear example against an installed libquasifluid:
#   make            (PKG_CONFIG_PATH may point at <prefix>/lib/<arch>/pkgconfig)
#   ./engine-wear duty_cycle.csv wear_profile.csv wear_profile.svg
CC ?= cc
CFLAGS ?= -O2 -std=c11 -Wall -Wextra
PKG_CONFIG ?= pkg-config

engine-wear: engine_wear.c
	$(CC) $(CFLAGS) $< $$($(PKG_CONFIG) --cflags --libs libquasifluid) -lm -o $@

clean:
	rm -f engine-wear wear_profile.csv wear_profile.svg
