#!/usr/bin/env bash
# Puts OMPL 2.0.1 where `make -C ompl harness-ompl2` looks for it, ompl/ompl2/ (ignored by
# git): the library from OMPL's PyPI wheel (`pip download`: the wheel ships libompl.so and its
# Boost.Serialization, but no headers) and the headers from OMPL's git repository at the
# wheel's tag, with the config.h that OMPL's CMake would write.
#
#   ompl/get_ompl2.sh                          # clones github.com/ompl/ompl at the tag
#   OMPL_GIT=/path/to/ompl-clone ompl/get_ompl2.sh   # or archives the tag from a clone
set -euo pipefail
cd "$(dirname "$0")"
VERSION=${OMPL2_VERSION:-2.0.1}
DIR=ompl2
rm -rf "$DIR"
mkdir -p "$DIR/download"
python3 -m pip download --no-deps --only-binary=:all: "ompl==$VERSION" -d "$DIR/download"
python3 -m zipfile -e "$DIR"/download/ompl-"$VERSION"-*.whl "$DIR/wheel"
if [ -z "${OMPL_GIT:-}" ]; then
  git clone --quiet --depth 1 --branch "$VERSION" https://github.com/ompl/ompl "$DIR/git"
  OMPL_GIT=$DIR/git
fi
git -C "$OMPL_GIT" archive "$VERSION" src/ompl | tar -x -C "$DIR"
mkdir -p "$DIR/include/ompl"
IFS=. read -r major minor patch <<<"$VERSION"
sed -e "s/@PROJECT_VERSION@/$VERSION/; s/@PROJECT_VERSION_MAJOR@/$major/" \
    -e "s/@PROJECT_VERSION_MINOR@/$minor/; s/@PROJECT_VERSION_PATCH@/$patch/" \
    -e 's/#cmakedefine01 \([A-Z_]*\)/#define \1 0/' \
    "$DIR/src/ompl/config.h.in" >"$DIR/include/ompl/config.h"
ls "$DIR/wheel/ompl/libompl.so" "$DIR/src/ompl/geometric/planners/rrt/TRRTstar.h" \
   "$DIR/src/ompl/geometric/planners/rrt/ATRRT.h" >/dev/null
echo "OMPL $VERSION in ompl/$DIR: make -C ompl harness-ompl2"
