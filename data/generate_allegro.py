#!/usr/bin/env python3
"""Write a four-finger, 16-DoF hand with the Allegro Hand's published kinematics (right hand):
data/hands/allegro_right.urdf, in the Allegro description's own conventions (its joint names,
zero pose, axes and limits, no grasp frame), and data/hands/allegro_right.toml, the hand file
that tells matgrasp how to use it (docs/hands.md): the bundled example of a hand brought with
its own URDF.

Usage (from the repository root; the standard library only):

    python3 data/generate_allegro.py                       # writes both files into data/hands/
    python3 data/generate_allegro.py --out /tmp/allegro     # into another folder

One source of truth: the numbers below, each marked with where it comes from. The written files
are the bundled hand; tests/python/planning/test_allegro_hand.py regenerates them and compares
bytes, so edit this script, never the files.

Marks used in the comments:
  [A] the Allegro Hand's ROS description (simlabrobotics/allegro_hand_ros,
      allegro_hand_description/allegro_hand_description_right.urdf, and its v4 xacro in
      simlabrobotics/allegro_hand_ros_v4): finger bases on the palm, joint axes and limits,
      link lengths 16.4 / 54 / 38.4 mm + 26.7 mm to the tip centre (thumb 17.7 / 51.4 + 42.3),
      collision boxes 19.6 x 27.5 mm per link, tip spheres r = 12 mm, the palm box. MuJoCo
      Menagerie's wonik_allegro (derived from it) has the same kinematics. No file was copied;
      only these numbers.
  [E] our choice: the grasp frame and the thumb's held opposition (the hand file), which the
      description does not define.
"""

from __future__ import annotations

import argparse
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from generator.urdf import box, joint, num, vec, write_atomic  # noqa: E402  (data/generator, beside this script)

OUT_DIR = os.path.join(HERE, "hands")
NAME = "allegro_right"

DEG = math.pi / 180.0

PALM_BOX = ((-0.0093, 0.0, -0.0475), (0.0408, 0.113, 0.095))    # centre, size [A]
LINK_SECTION = (0.0196, 0.0275)                                  # x, y of every finger link box [A]
TIP_RADIUS = 0.012                                               # [A]

# finger: (base xyz, base rpy) on the palm [A]; fingers point along the palm's +z, flex toward +x
FINGER_BASES = {
    "index": ((0.0, 0.0435, -0.001542), (-5.0 * DEG, 0.0, 0.0)),
    "middle": ((0.0, 0.0, 0.0007), (0.0, 0.0, 0.0)),
    "ring": ((0.0, -0.0435, -0.001542), (5.0 * DEG, 0.0, 0.0)),
}
FINGER_LINKS = (0.0164, 0.054, 0.0384, 0.0267)                  # joint to joint, then to the tip centre [A]
FINGER_LIMITS = ((-0.47, 0.47), (-0.196, 1.61), (-0.174, 1.709), (-0.227, 1.618))   # j0 (about z), j1-j3 (about y) [A]

THUMB_BASE = ((-0.0182, 0.019333, -0.045987), (0.0, -95.0 * DEG, -90.0 * DEG))     # [A]
THUMB_BASE_BOX = ((-0.0179, 0.009, 0.0145), (0.0358, 0.034, 0.0455))               # [A: the v4 xacro's offset]
THUMB_J13 = (-0.027, 0.005, 0.0399)                              # j13's origin in link 12 [A]
THUMB_LINKS = (0.0177, 0.0514, 0.0423)                           # j13 -> j14 -> j15 -> tip centre [A]
THUMB_LIMITS = ((0.263, 1.396), (-0.105, 1.163), (-0.189, 1.644), (-0.162, 1.719))  # j12 (about -x), j13 (z), j14, j15 (y) [A]

# The hand file [E]: the grasp frame on the palm's front face (+x, where the fingers flex to),
# between the finger bases and the thumb's; the abduction joints held straight; the thumb held
# turned in front of the palm (j12, j13), its two flexion joints closing against the fingers.
# The thumb's (joint_12, joint_13) was chosen on the bundled objects (the development split) by
# how many planned force-closure grasps hold DexGraspBench's six forces in physics (friction 0.6,
# torsional 0.02 m; up to 20 drawn per object, seed 0; 2026-12-25): (1.1, 0.6) 111/160 (69 %);
# (1.396, 0.3) 116/140; (1.396, 0.15) 114/127 (90 %); (1.396, 0) 115/137; (1.3, 0.3) 110/144;
# (1.3, 0.15) 107/136. Turned fully in (joint_12 at its limit), the thumb opposes the fingers
# across the palm rather than pushing the object out along it. It plans fewer force-closure
# grasps (407 against 505 over the 8 objects at the defaults). Before, (1.1, 0.6) was chosen by
# force-closure counts alone.
GRASP_FRAME = (0.0111 + 0.01, 0.0, -0.03)
THUMB_OPPOSITION = (1.396, 0.15)


def finger_chain(name: str, joint_base: int, parent: str = "palm_link") -> list:
    xyz, rpy = FINGER_BASES[name]
    lines = [f"  <!-- {name}: joints {joint_base}-{joint_base + 3}, base at {vec(*(1e3 * v for v in xyz))} mm [A] -->"]
    prev = parent
    for k in range(4):
        link = f"link_{joint_base + k}"
        length = FINGER_LINKS[k]
        lines += [f'  <link name="{link}">']
        lines += box((0.0, 0.0, length / 2), (LINK_SECTION[0], LINK_SECTION[1], length))
        lines += ["  </link>"]
        origin = xyz if k == 0 else (0.0, 0.0, FINGER_LINKS[k - 1])
        lines += joint(f"joint_{joint_base + k}", "revolute", prev, link, origin, rpy=rpy if k == 0 else (0.0, 0.0, 0.0),
                       axis=(0.0, 0.0, 1.0) if k == 0 else (0.0, 1.0, 0.0), limits=FINGER_LIMITS[k])
        prev = link
    tip = f"link_{joint_base + 3}_tip"
    lines += [f'  <link name="{tip}">',
              "    <collision>",
              '      <origin xyz="0 0 0" rpy="0 0 0"/>',
              f'      <geometry><sphere radius="{num(TIP_RADIUS)}"/></geometry>',
              "    </collision>",
              "  </link>"]
    lines += joint(f"joint_{joint_base + 3}_tip", "fixed", prev, tip, (0.0, 0.0, FINGER_LINKS[3]))
    return lines


def thumb_chain(parent: str = "palm_link") -> list:
    xyz, rpy = THUMB_BASE
    lines = [f"  <!-- thumb: joints 12-15, base at {vec(*(1e3 * v for v in xyz))} mm [A] -->",
             '  <link name="link_12">']
    lines += box(*THUMB_BASE_BOX)
    lines += ["  </link>"]
    lines += joint("joint_12", "revolute", parent, "link_12", xyz, rpy=rpy, axis=(-1.0, 0.0, 0.0), limits=THUMB_LIMITS[0])
    prev, origin = "link_12", THUMB_J13
    for k, axis in zip((13, 14, 15), ((0.0, 0.0, 1.0), (0.0, 1.0, 0.0), (0.0, 1.0, 0.0))):
        length = THUMB_LINKS[k - 13]
        lines += [f'  <link name="link_{k}">']
        lines += box((0.0, 0.0, length / 2), (LINK_SECTION[0], LINK_SECTION[1], length))
        lines += ["  </link>"]
        lines += joint(f"joint_{k}", "revolute", prev, f"link_{k}", origin, axis=axis, limits=THUMB_LIMITS[k - 12])
        prev, origin = f"link_{k}", (0.0, 0.0, length)
    lines += ['  <link name="link_15_tip">',
              "    <collision>",
              '      <origin xyz="0 0 0" rpy="0 0 0"/>',
              f'      <geometry><sphere radius="{num(TIP_RADIUS)}"/></geometry>',
              "    </collision>",
              "  </link>"]
    lines += joint("joint_15_tip", "fixed", prev, "link_15_tip", origin)
    return lines


HEADER = """\
<?xml version="1.0"?>
<!--
  A four-finger, 16-DoF hand with the Allegro Hand's published kinematics (right hand):
  matgrasp's own model, written by data/generate_allegro.py from the numbers of the Allegro
  Hand's ROS description ([A], marked there). No file of Wonik Robotics or SimLab was copied;
  edit the generator, never this file. Units: metres, radians.

  The description's own conventions, kept as they are (this is the bundled example of a hand
  brought with its own URDF; allegro_right.toml beside it says how matgrasp drives it): palm_link
  at the palm's base, the fingers along +z, the palm's front at +x, index at +y. Per finger,
  joint 0 turns it sideways (about its z), joints 1-3 flex it toward +x (about y); the thumb's
  joint 12 turns it in front of the palm (about -x of its base), joint 13 about its own axis,
  joints 14 and 15 flex it. No grasp frame: the hand file puts one on the palm's front.

  Collision geometry [A]: the palm box, a 19.6 x 27.5 mm box per finger link, the thumb base's
  box, a 12 mm sphere per fingertip. Effort and velocity limits are placeholders.
-->
<robot name="allegro_right">
"""


def build_urdf() -> str:
    lines = HEADER.splitlines()
    lines += ["", '  <link name="palm_link">']
    lines += box(*PALM_BOX)
    lines += ["  </link>", ""]
    for base, name in ((0, "index"), (4, "middle"), (8, "ring")):
        lines += finger_chain(name, base)
        lines += [""]
    lines += thumb_chain()
    lines += ["", "</robot>"]
    return "\n".join(lines) + "\n"


def build_hand_file() -> str:
    held = {0: 0.0, 4: 0.0, 8: 0.0, 12: THUMB_OPPOSITION[0], 13: THUMB_OPPOSITION[1]}
    lines = ["# How matgrasp drives data/hands/allegro_right.urdf (written by data/generate_allegro.py;",
             "# keys: docs/hands.md). The grasp frame and the thumb's opposition are matgrasp's choice.",
             f'name = "{NAME}"',
             "",
             "[grasp_frame]",
             'link = "palm_link"',
             f"xyz = [{', '.join(num(v) for v in GRASP_FRAME)}]   # in front of the palm's face",
             "approach = [1, 0, 0]   # the palm's front: the hand moves toward +x onto the object",
             ""]
    for j in range(16):
        lines.append(f"[joints.joint_{j}]")
        if j in held:
            why = "abduction held straight" if j in (0, 4, 8) else "thumb held turned in front of the palm"
            lines += [f"close = 0   # {why}", f"open = {num(held[j])}"]
        else:
            lines += ["close = 1", "open = 0"]
        lines.append("")
    return "\n".join(lines).rstrip("\n") + "\n"


def write(out_dir=OUT_DIR) -> list:
    """Write the URDF and the hand file atomically into ``out_dir``; return their paths."""
    return [write_atomic(build_urdf(), os.path.join(out_dir, f"{NAME}.urdf"), prefix=".allegro-"),
            write_atomic(build_hand_file(), os.path.join(out_dir, f"{NAME}.toml"), prefix=".allegro-", suffix=".toml")]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=OUT_DIR, help="output folder (default: data/hands/)")
    args = ap.parse_args(argv)
    for path in write(args.out):
        print(f"wrote {path} ({os.path.getsize(path)} bytes)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
