"""The robot model: a B21-like round base with two 7-joint arms and a pan-tilt camera mast.

The URDF is generated from the dimensions below so that the geometry the controllers
assume (link lengths, finger travel, grasp frame) has one source. `models/b21.urdf` is the
written result; `python -m sim.b21_model` regenerates it and a test keeps the two in sync.

Frames: the base frame is on the floor at the centre of the base, +x forward. There are
no fixed joints (PyBullet steps faster with fewer links): the palm is part of the wrist
roll link, and the grasp frame, between the fingers, is GRASP_DEPTH in front of the palm
(+x the approach direction, +y the closing axis; the fingers slide along y).
"""
from __future__ import annotations

import sys
from pathlib import Path

BASE_RADIUS = 0.26
BASE_HEIGHT = 0.55
SHOULDER = (0.05, 0.22, 1.05)
UPPER_ARM = 0.38
FOREARM = 0.32
PALM = 0.06
FINGER_LENGTH = 0.07
FINGER_TRAVEL = 0.06
GRASP_DEPTH = 0.045
MAST = (-0.12, 0.0, 1.45)
ARM_JOINTS = ("shoulder_pan", "shoulder_lift", "upper_arm_roll", "elbow", "forearm_roll",
              "wrist_pitch", "wrist_roll")
ARM_LIMITS = {"shoulder_pan": (-2.0, 2.0), "shoulder_lift": (-1.9, 1.9), "upper_arm_roll": (-2.9, 2.9),
              "elbow": (-2.5, 3.0), "forearm_roll": (-2.9, 2.9), "wrist_pitch": (-2.1, 2.1),
              "wrist_roll": (-2.9, 2.9)}
ARM_AXES = {"shoulder_pan": "0 0 1", "shoulder_lift": "0 1 0", "upper_arm_roll": "1 0 0",
            "elbow": "0 1 0", "forearm_roll": "1 0 0", "wrist_pitch": "0 1 0", "wrist_roll": "1 0 0"}
CAMERA_PAN = (-2.5, 2.5)
CAMERA_TILT = (-0.4, 1.2)
IDLE = (0.0, -1.45, 0.0, 2.9, 0.0, -2.1, 0.0)


def _inertial(mass: float, size: float = 0.05) -> str:
    inertia = max(mass * size * size / 6.0, 1e-5)
    return (f'<inertial><mass value="{mass}"/>'
            f'<inertia ixx="{inertia}" iyy="{inertia}" izz="{inertia}" ixy="0" ixz="0" iyz="0"/></inertial>')


def _geometry(shape: str) -> str:
    return f"<geometry>{shape}</geometry>"


def _link(name: str, mass: float, shapes: list[tuple[str, str, str]], colour: str = "0.6 0.6 0.65 1") -> str:
    """A link with one visual and one collision element per (shape, xyz, rpy)."""
    parts = [f'<link name="{name}">', _inertial(mass)]
    for shape, xyz, rpy in shapes:
        origin = f'<origin xyz="{xyz}" rpy="{rpy}"/>'
        parts.append(f'<visual>{origin}{_geometry(shape)}<material name="{name}_m"><color rgba="{colour}"/>'
                     f'</material></visual>')
        parts.append(f"<collision>{origin}{_geometry(shape)}</collision>")
    parts.append("</link>")
    return "".join(parts)


def _joint(name: str, kind: str, parent: str, child: str, xyz: str, axis: str = "0 0 1",
           limits: tuple[float, float] | None = None, effort: float = 80.0, velocity: float = 2.0) -> str:
    text = (f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
            f'<origin xyz="{xyz}" rpy="0 0 0"/><axis xyz="{axis}"/>')
    if limits is not None:
        text += f'<limit lower="{limits[0]}" upper="{limits[1]}" effort="{effort}" velocity="{velocity}"/>'
    return text + "</joint>"


def _arm(side: str) -> list[str]:
    """Links and joints of one arm, from the shoulder to the finger tips."""
    sign = 1.0 if side == "left" else -1.0
    a = side
    cyl = '<cylinder radius="0.04" length="{:.3f}"/>'
    out = []
    chain = [("base_link", f"{SHOULDER[0]} {sign * SHOULDER[1]} {SHOULDER[2]}")]
    lengths = {"shoulder_pan": 0.0, "shoulder_lift": 0.0, "upper_arm_roll": UPPER_ARM, "elbow": 0.0,
               "forearm_roll": FOREARM, "wrist_pitch": 0.0, "wrist_roll": 0.0}
    offsets = {"shoulder_pan": chain[0][1], "shoulder_lift": "0 0 0", "upper_arm_roll": "0 0 0",
               "elbow": f"{UPPER_ARM} 0 0", "forearm_roll": "0 0 0", "wrist_pitch": f"{FOREARM} 0 0",
               "wrist_roll": "0 0 0"}
    parent = "base_link"
    for joint in ARM_JOINTS:
        link = f"{a}_{joint}_link"
        length = lengths[joint]
        shapes = ([(cyl.format(length), f"{length / 2:.3f} 0 0", "0 1.5708 0")] if length
                  else [('<sphere radius="0.045"/>', "0 0 0", "0 0 0")] if joint in ("shoulder_lift", "elbow")
                  else [(f'<box size="{PALM} 0.16 0.05"/>', f"{PALM / 2} 0 0", "0 0 0")] if joint == "wrist_roll"
                  else [])
        out.append(_link(link, 1.2 if length else 0.4 if joint == "wrist_roll" else 0.3, shapes))
        out.append(_joint(f"{a}_{joint}", "revolute", parent, link, offsets[joint], ARM_AXES[joint],
                          ARM_LIMITS[joint], effort=120.0))
        parent = link
    palm = parent
    for finger, fsign in (("finger_l", 1.0), ("finger_r", -1.0)):
        link = f"{a}_{finger}"
        box = f'<box size="{FINGER_LENGTH} 0.015 0.03"/>'
        out.append(_link(link, 0.08, [(box, f"{FINGER_LENGTH / 2} {fsign * 0.0075} 0", "0 0 0")], "0.2 0.2 0.2 1"))
        out.append(_joint(f"{a}_{finger}_joint", "prismatic", palm, link, f"{PALM} 0 0", f"0 {fsign} 0",
                          (0.0, FINGER_TRAVEL), effort=40.0, velocity=0.2))
    return out


def b21_urdf() -> str:
    """The URDF text of the robot."""
    parts = ['<?xml version="1.0"?>', '<robot name="b21">',
             _link("base_link", 0.0, [(f'<cylinder radius="{BASE_RADIUS}" length="{BASE_HEIGHT}"/>',
                                       f"0 0 {BASE_HEIGHT / 2}", "0 0 0"),
                                      ('<box size="0.24 0.3 0.5"/>', f"0 0 {BASE_HEIGHT + 0.25}", "0 0 0"),
                                      ('<cylinder radius="0.03" length="0.4"/>',
                                       f"{MAST[0]} 0 {MAST[2] - 0.2}", "0 0 0")], "0.7 0.2 0.15 1"),
             _link("camera_pan_link", 0.2, []),
             _joint("camera_pan", "revolute", "base_link", "camera_pan_link", f"{MAST[0]} {MAST[1]} {MAST[2]}",
                    "0 0 1", CAMERA_PAN, effort=10.0, velocity=2.0),
             _link("camera_tilt_link", 0.2, [('<box size="0.06 0.12 0.06"/>', "0.03 0 0.04", "0 0 0")],
                   "0.1 0.1 0.1 1"),
             _joint("camera_tilt", "revolute", "camera_pan_link", "camera_tilt_link", "0 0 0", "0 1 0",
                    CAMERA_TILT, effort=10.0, velocity=2.0),
             ]
    parts += _arm("left") + _arm("right")
    parts.append("</robot>")
    return "\n".join(parts) + "\n"


def main(argv: list[str] | None = None) -> int:
    """Write the URDF to models/b21.urdf (or the path given)."""
    args = sys.argv[1:] if argv is None else argv
    target = Path(args[0]) if args else Path(__file__).resolve().parents[2] / "models" / "b21.urdf"
    target.write_text(b21_urdf())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
