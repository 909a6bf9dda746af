# Builds the C bridge (release, a static library) and the OMPL harness against Debian's
# libompl-dev (apt-get install -y libompl-dev; Eigen and Boost come with it).
# CARGO_TARGET_DIR, if set, is where cargo builds the bridge (and where the library is found);
# by default the repository's target/, so that the bridge reuses the dependencies that
# `cargo build --release` compiled for flycrane (the bridge's profile is the main package's).
#
# `make harness-ompl2` builds the same harness against OMPL 2.0.1 instead (adds TRRTstar and
# ATRRT): its libompl.so from the PyPI wheel and its headers from OMPL's git tag, both put
# into ompl2/ by ./get_ompl2.sh (README, "OMPL 2.0"). The wheel's library is built with the
# old libstdc++ string ABI (manylinux2014), hence -D_GLIBCXX_USE_CXX11_ABI=0; the Boost
# headers OMPL's headers include (concept checks, serialization's access) are the system's.
CARGO_TARGET_DIR ?= $(abspath $(CURDIR)/../target)
export CARGO_TARGET_DIR
BRIDGE := $(CARGO_TARGET_DIR)/release/libflycrane_ompl_bridge.a
CXX ?= g++
CXXFLAGS ?= -O2 -std=c++17 -Wall -Wextra
INCLUDES := -I/usr/include/ompl-1.5 -I/usr/include/eigen3
# What `cargo rustc -- --print native-static-libs` lists for the bridge on Linux.
NATIVE_LIBS := -lgcc_s -lutil -lrt -lpthread -lm -ldl -lc
OMPL2 ?= $(abspath $(CURDIR)/ompl2)
OMPL2_LIB := $(OMPL2)/wheel/ompl

all: harness

$(BRIDGE): FORCE
	cd bridge && cargo build --release --locked

harness: harness.cpp bridge/flycrane_bridge.h $(BRIDGE)
	$(CXX) $(CXXFLAGS) $(INCLUDES) -o $@ harness.cpp $(BRIDGE) -lompl $(NATIVE_LIBS)

harness-ompl2: harness.cpp bridge/flycrane_bridge.h $(BRIDGE) $(OMPL2)/include/ompl/config.h
	$(CXX) $(CXXFLAGS) -D_GLIBCXX_USE_CXX11_ABI=0 -I$(OMPL2)/include -I$(OMPL2)/src -I/usr/include/eigen3 \
	  -o $@ harness.cpp $(BRIDGE) -L$(OMPL2_LIB) -l:libompl.so -Wl,-rpath,$(OMPL2_LIB) $(NATIVE_LIBS)

$(OMPL2)/include/ompl/config.h:
	@echo "ompl/Makefile: no OMPL 2 in $(OMPL2); run ompl/get_ompl2.sh first" >&2; exit 2

clean:
	rm -f harness harness-ompl2

FORCE:
.PHONY: all clean FORCE
