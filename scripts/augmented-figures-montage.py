#!/usr/bin/env python3
# Builds docs/images/augmented_figures.png (the augmented-panoramas paper's figures on interior.exr)
# from the committed scenes/augmented_*.json (docs/AUGMENTED.md): still scenes and frames of the
# pan, rotation and hop sequences. Needs a build, scripts/augmented-data.sh's inputs and oiiotool.
# Usage: scripts/augmented-figures-montage.py
import copy, json, subprocess
from figure_montage import ENV, POLYVIEW, ROOT, TMP, compose, label, load

subprocess.run([ROOT + '/scripts/augmented-data.sh', POLYVIEW, ENV['POLYVIEW_DATA']], check=True, env=ENV,
               stdout=subprocess.DEVNULL)
w, h = 320, 240


def frame(name, f):
    """Frame f of scenes/NAME.json at w x h; the PNG's path."""
    s = copy.deepcopy(load(name))
    s['output']['width'], s['output']['height'] = w, h
    path = f'{TMP}/{name}.json'
    json.dump(s, open(path, 'w'))
    out = f'{TMP}/{name}_{f}.png'
    subprocess.run([POLYVIEW, 'render', path, '--frames', str(f), '-o', out], check=True, env=ENV,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return out


panels = [('augmented_desk_bunny', 0, 'bunny OM on the desk, with shadow'),
          ('augmented_two_places', 0, 'a second OM (dragon) on the corridor floor'),
          ('augmented_desk_pan', 0, 'pan sequence: frame 0 (pan -70)'),
          ('augmented_desk_pan', 24, 'pan sequence: frame 24 (pan -40)'),
          ('augmented_desk_rotate', 0, 'rotating the OM: yaw 200'),
          ('augmented_desk_rotate', 24, 'rotating the OM: yaw 320'),
          ('augmented_desk_hop', 0, 'hop: progress 0'),
          ('augmented_desk_hop', 8, 'hop: 0.5, close-up fading in'),
          ('augmented_desk_hop', 16, 'hop: 1, the close-up')]
g = 4
items = []
for i, (n, f, t) in enumerate(panels):
    dark = n == 'augmented_desk_hop' and f > 0  # light text over the dark close-up
    items.append((label(frame(n, f), t, dark=dark), (i % 3) * (w + g), (i // 3) * (h + g)))
compose(items, 3 * w + 2 * g, 3 * h + 2 * g, ROOT + '/docs/images/augmented_figures.png')
