#!/bin/bash
# scripts/check_layers.py fails, naming the file, on each kind of wrong arrow: a lower layer
# including a higher one, a core folder including another core, libs/ including from services/,
# and a cycle. A checker that passed everything would pass the real tree too; this is what keeps
# it honest.
set -u
check=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

component() {  # root folder name [include...]
  local root=$1 folder=$2 name=$3
  shift 3
  mkdir -p "$root/$folder/include/taugait/$name"
  : > "$root/$folder/include/taugait/$name/$name.hpp"
  for inc in "$@"; do echo "#include <taugait/$inc/$inc.hpp>" >> "$root/$folder/include/taugait/$name/$name.hpp"; done
}
base() {  # a tree that passes
  rm -rf "$tmp/t"
  component "$tmp/t" common/robot robot
  component "$tmp/t" common/config config
  component "$tmp/t" idl msg
  component "$tmp/t" evolution evolution config
  component "$tmp/t" sim sim robot config
  component "$tmp/t" libs/dds dds msg
  component "$tmp/t" libs/gait gait evolution sim dds
  component "$tmp/t" services/cli cli gait
}
expect() {  # exit text
  local want=$1 text=$2 out rc
  out=$(python3 "$check" "$tmp/t" 2>&1); rc=$?
  if [ "$rc" != "$want" ] || ! grep -qF -- "$text" <<< "$out"; then
    echo "FAIL: wanted exit $want and '$text', got exit $rc:"; echo "$out"; exit 1
  fi
}
base; expect 0 "no cycle"
base; echo "#include <taugait/dds/dds.hpp>" >> "$tmp/t/common/robot/include/taugait/robot/robot.hpp"
expect 1 "robot (layer 0) includes dds (layer 1)"
base; echo "#include <taugait/evolution/evolution.hpp>" >> "$tmp/t/sim/include/taugait/sim/sim.hpp"
expect 1 "folder sim/ includes evolution from folder evolution/"
base; echo "#include <taugait/cli/cli.hpp>" >> "$tmp/t/libs/gait/include/taugait/gait/gait.hpp"
expect 1 "gait (layer 2) includes cli (layer 4)"
base; component "$tmp/t" services/robot_dds robot_dds dds; component "$tmp/t" libs/experiment experiment robot_dds
expect 1 "folder libs/ includes robot_dds from folder services/"
base; component "$tmp/t" services/topic topic dds; echo "#include <taugait/topic/topic.hpp>" >> "$tmp/t/services/cli/include/taugait/cli/cli.hpp"
expect 0 "no cycle"
echo "the checker passes a good tree and names each wrong arrow"
