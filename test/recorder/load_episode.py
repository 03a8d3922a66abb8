"""Reads ace-rt episodes the way ACT's EpisodicDataset does (h5py) and prints one summary line
per file for test/recorder/python_test.cpp to compare.
Usage: load_episode.py <episode.hdf5>..."""
import sys

import h5py


def summary(path):
    with h5py.File(path, "r") as root:
        is_sim = root.attrs["sim"]
        compressed = root.attrs.get("compress", False)
        episode_len = root["/action"].shape[0]
        start_ts = episode_len // 2
        qpos = root["/observations/qpos"][start_ts]
        qvel = root["/observations/qvel"][start_ts]
        action = root["/action"][start_ts:]
        cams = sorted(root["/observations/images"].keys())
        image = root[f"/observations/images/{cams[0]}"][1]
        stamps = root["/timestamps/control"][()]
        fields = [
            f"sim={int(is_sim)}",
            f"compress={int(compressed)}",
            f"len={episode_len}",
            f"qpos={qpos[0]:.3f}",
            f"qvel={qvel[1]:.3f}",
            f"action={action.shape[0]}x{action.shape[1]}",
            f"cams={','.join(cams)}",
            f"image={'x'.join(str(d) for d in image.shape)}:{image.dtype}",
            f"jpeg={int(compressed and image[0] == 0xFF and image[1] == 0xD8)}",
            f"task={root.attrs['task']}",
            f"outcome={root.attrs['outcome']}",
            f"complete={int(root.attrs['complete'])}",
            f"dt_ns={int(stamps[1] - stamps[0])}",
        ]
        return " ".join(fields)


for episode in sys.argv[1:]:
    print(summary(episode))
