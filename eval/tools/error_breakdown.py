#!/usr/bin/env python3
"""Where a trajectory's relation error comes from.

    error_breakdown.py TRAJ.tum RELATIONS [--reference REF.tum] [--block-s 300]

Prints the relations' mean translational error grouped by the time blocks of their two stamps
(short relations apart from the long ones that span a loop), and with --reference (another
trajectory of the same log, e.g. `map --method odometry`) the heading TRAJ has gained over the
reference along the run and the frames where it gained most. Standard library only.
"""
import argparse
import collections
import math


def load_tum(path):
    poses = {}
    with open(path) as f:
        for line in f:
            fields = line.split()
            if len(fields) < 8 or fields[0].startswith("#"):
                continue
            qz, qw = float(fields[6]), float(fields[7])
            poses[round(float(fields[0]), 6)] = (float(fields[1]), float(fields[2]), 2.0 * math.atan2(qz, qw))
    return poses


def wrap(angle):
    return math.atan2(math.sin(angle), math.cos(angle))


def between(a, b):
    """Pose b in the frame of pose a."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    c, s = math.cos(a[2]), math.sin(a[2])
    return (c * dx + s * dy, -s * dx + c * dy, wrap(b[2] - a[2]))


def relation_errors(poses, relations_path):
    errors = []  # (t1, t2, translational error m, rotational error rad)
    with open(relations_path) as f:
        for line in f:
            fields = line.split()
            if len(fields) < 8 or fields[0].startswith("#"):
                continue
            t1, t2 = round(float(fields[0]), 6), round(float(fields[1]), 6)
            if t1 not in poses or t2 not in poses:
                continue
            estimate = between(poses[t1], poses[t2])
            truth = (float(fields[2]), float(fields[3]), float(fields[7]))
            error = between(truth, estimate)
            errors.append((t1, t2, math.hypot(error[0], error[1]), error[2]))
    return errors


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("trajectory")
    parser.add_argument("relations")
    parser.add_argument("--reference", help="a second TUM trajectory of the same log")
    parser.add_argument("--block-s", type=float, default=300.0, help="length of a time block, s")
    parser.add_argument("--jumps", type=int, default=10, help="frames of largest heading gain to list")
    args = parser.parse_args()

    poses = load_tum(args.trajectory)
    errors = relation_errors(poses, args.relations)
    if not errors:
        raise SystemExit(f"{args.relations}: no relation matches a stamp of {args.trajectory}")
    start = min(e[0] for e in errors)
    total = sum(e[2] for e in errors)
    print(f"{len(errors)} relations, mean {total / len(errors):.4f} m")
    blocks = collections.defaultdict(list)
    for e in errors:
        blocks[(int((e[0] - start) // args.block_s), int((e[1] - start) // args.block_s))].append(e)
    print(f"by time block of the two stamps ({args.block_s:.0f} s): count, mean and max error, share of the total")
    for key in sorted(blocks):
        group = blocks[key]
        share = sum(e[2] for e in group) / total
        print(f"  {key[0]:3d} -> {key[1]:3d}: {len(group):5d}  {sum(e[2] for e in group) / len(group):8.3f} m"
              f"  {max(e[2] for e in group):8.3f} m  {share:6.1%}"
              f"  rotation {math.degrees(sum(e[3] for e in group) / len(group)):7.2f} deg")

    if args.reference:
        reference = load_tum(args.reference)
        stamps = sorted(set(poses) & set(reference))
        gained, travel, gains = 0.0, 0.0, []
        print("heading gained over the reference (deg) by the reference's travel:")
        next_report = 0.0
        for previous, stamp in zip(stamps, stamps[1:]):
            ours = wrap(poses[stamp][2] - poses[previous][2])
            theirs = wrap(reference[stamp][2] - reference[previous][2])
            gained += ours - theirs
            travel += math.hypot(reference[stamp][0] - reference[previous][0],
                                 reference[stamp][1] - reference[previous][1])
            gains.append((abs(ours - theirs), stamp, ours - theirs, theirs))
            if travel >= next_report:
                print(f"  {travel:7.0f} m  t = {stamp - stamps[0]:7.0f} s  {math.degrees(gained):7.2f}")
                next_report += 100.0
        print(f"  {travel:7.0f} m  t = {stamps[-1] - stamps[0]:7.0f} s  {math.degrees(gained):7.2f} (end)")
        print(f"the {args.jumps} frames of largest gain: t (s), gain (deg), the reference's turn (deg)")
        for _, stamp, gain, turn in sorted(gains, reverse=True)[: args.jumps]:
            print(f"  {stamp - stamps[0]:8.1f}  {math.degrees(gain):7.2f}  {math.degrees(turn):7.2f}")


if __name__ == "__main__":
    main()
