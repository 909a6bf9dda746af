# Builds the C bridge (release, a static library) and the OMPL harness against Debian's
# libompl-dev (apt-get install -y libompl-dev; Eigen and Boost come with it).
# CARGO_TARGET_DIR, if set, is where cargo builds the bridge (and where the library is found);
# by default the repository's target/, so that the bridge reuses the dependencies that
# `cargo build --release` compiled for flycrane (the bridge's profile is the main package's).
CARGO_TARGET_DIR ?= $(abspath $(CURDIR)/../target)
export CARGO_TARGET_DIR
BRIDGE := $(CARGO_TARGET_DIR)/release/libflycrane_ompl_bridge.a
CXX ?= g++
CXXFLAGS ?= -O2 -std=c++17 -Wall -Wextra
INCLUDES := -I/usr/include/ompl-1.5 -I/usr/include/eigen3
# What `cargo rustc -- --print native-static-libs` lists for the bridge on Linux.
NATIVE_LIBS := -lgcc_s -lutil -lrt -lpthread -lm -ldl -lc

all: harness

$(BRIDGE): FORCE
	cd bridge && cargo build --release --locked

harness: harness.cpp bridge/flycrane_bridge.h $(BRIDGE)
	$(CXX) $(CXXFLAGS) $(INCLUDES) -o $@ harness.cpp $(BRIDGE) -lompl $(NATIVE_LIBS)

clean:
	rm -f harness

FORCE:
.PHONY: all clean FORCE
