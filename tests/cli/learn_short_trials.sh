#!/usr/bin/env bash
# `locoid learn` on one short procedural trial at 30, 60 and 120 fps (near the minimum record
# length of the seven identifications; 120 fps once aborted with "double free or corruption" in
# dbdsvdx), then `walk` along a line: the only outcomes are a model and a walk, or one clear
# `locoid: error:` line with exit code 1. Never a crash, an internal error or a partial file.
source "$(dirname "$0")/lib.sh" "$1"

printf '{"segments": [{"line": {"length": 10.0}}]}\n' >line.json
for fps in 30 60 120; do
  for seed in 1 2; do
    rc=0
    "$LOCOID" synth walk --fps "$fps" --seed "$seed" -o "w$fps-$seed.bvh" || fail "synth walk at $fps fps"
    "$LOCOID" learn "w$fps-$seed.bvh" -o "m$fps-$seed.h5" >learn.out 2>learn.err || rc=$?
    if [[ $rc -eq 0 ]]; then
      [[ -s "m$fps-$seed.h5" ]] || fail "learn at $fps fps (seed $seed) exited 0 without a model"
      rc=0
      "$LOCOID" walk "m$fps-$seed.h5" --path line.json -o "walk$fps-$seed.bvh" 2>walk.err || rc=$?
      if [[ $rc -ne 0 ]]; then
        [[ $rc -eq 1 && $(wc -l <walk.err) -eq 1 ]] && grep -q '^locoid: error: ' walk.err ||
          fail "walk at $fps fps (seed $seed): exit $rc, $(cat walk.err)"
        [[ ! -e "walk$fps-$seed.bvh" ]] || fail "walk at $fps fps left a partial BVH"
      fi
      echo "ok: $fps fps, seed $seed: learned; walk exit $rc"
    else
      [[ $rc -eq 1 ]] || fail "learn at $fps fps (seed $seed) exited $rc: $(tail -3 learn.err)"
      grep -q 'internal error' learn.err && fail "learn at $fps fps: $(cat learn.err)"
      grep -q '^locoid: error: ' learn.err || fail "learn at $fps fps: no error line: $(cat learn.err)"
      [[ ! -e "m$fps-$seed.h5" ]] || fail "learn at $fps fps left a partial model"
      echo "ok: $fps fps, seed $seed: a data error: $(grep '^locoid: error' learn.err)"
    fi
  done
done

# The walking part (docs/locomotion.md): a capture that stands in its first pose for 2 s before
# it walks is learned from its walk, with a note; one that only stands is refused in one line.
"$LOCOID" synth walk --fps 30 -o walk.bvh || fail "synth walk"
awk '/^Frames:/ { n = $2 } /^Frame Time:/ { print; getline; first = $0; for (i = 0; i < 60; ++i) print first; print first; next } { print }' walk.bvh |
  awk -v extra=60 '/^Frames:/ { print "Frames: " $2 + extra; next } { print }' >stand_walk.bvh
"$LOCOID" learn stand_walk.bvh -o stand_walk.h5 2>learn.err || fail "learn stand_walk: $(cat learn.err)"
grep -q 'note: learn: stand_walk.bvh: learned from its walking part, 1\.[5-9][0-9]-' learn.err ||
  fail "no walking-part note: $(cat learn.err)"
# Stopping for 2 s halfway: two parts, one note line.
awk '/^Frames:/ { n = $2; print "Frames: " n + 60; next } /^Frame Time:/ { motion = 1; print; next }
     motion { ++f; print; if (f == int(n / 2)) for (i = 0; i < 60; ++i) print; next } { print }' walk.bvh >walk_stop_walk.bvh
"$LOCOID" learn walk_stop_walk.bvh -o walk_stop_walk.h5 2>learn.err || fail "learn walk_stop_walk: $(cat learn.err)"
[[ $(grep -c 'note: learn: walk_stop_walk.bvh: learned from its walking parts, 0\.00-[0-9.]*, [0-9.]*-[0-9.]* s of ' learn.err) -eq 1 ]] ||
  fail "no one-line note of two walking parts: $(cat learn.err)"
awk '/^Frames:/ { print "Frames: 240"; next } /^Frame Time:/ { print; getline; for (i = 0; i < 240; ++i) print; exit } { print }' walk.bvh >stand.bvh
rc=0
"$LOCOID" learn stand.bvh -o stand.h5 2>learn.err || rc=$?
[[ $rc -eq 1 && $(wc -l <learn.err) -eq 1 ]] || fail "learn stand.bvh: exit $rc, $(cat learn.err)"
grep -q '^locoid: error: learn: stand.bvh: expected a walk .*got at most 0.00 m/s' learn.err ||
  fail "learn stand.bvh: $(cat learn.err)"
[[ ! -e stand.h5 ]] || fail "learn stand.bvh left a model"
echo "ok: the walking part of a stand then a walk; a stand refused"
finish
