#!/usr/bin/env python3
"""Checks what a .glb holds, from its JSON chunk, as a user's viewer would see it:

  check_glb.py FILE NODE TRIANGLES [--images N] [--no-node NAME]...

TRIANGLES is a number, or another .glb whose meshes' triangles together are
the number (REFERENCE.glb:PREFIX: its meshes whose names start with PREFIX): the meshes in the subtree of the node named NODE must have that
many triangles. --images: the file embeds exactly N images. --no-node: no
node has that name. Exits 1 naming what differs.
"""
import json
import struct
import sys


def load(path):
    data = open(path, 'rb').read()
    magic, _, _ = struct.unpack_from('<4sII', data, 0)
    if magic != b'glTF':
        sys.exit(f'{path}: not a binary glTF')
    length, kind = struct.unpack_from('<I4s', data, 12)
    if kind != b'JSON':
        sys.exit(f'{path}: the first chunk is not JSON')
    return json.loads(data[20:20 + length])


def triangles(doc, mesh):
    count = 0
    for p in doc['meshes'][mesh]['primitives']:
        if 'indices' in p:
            count += doc['accessors'][p['indices']]['count'] // 3
        else:
            count += doc['accessors'][p['attributes']['POSITION']]['count'] // 3
    return count


def subtree(doc, n):
    node = doc['nodes'][n]
    count = triangles(doc, node['mesh']) if 'mesh' in node else 0
    return count + sum(subtree(doc, c) for c in node.get('children', []))


args = sys.argv[1:]
path, name, want = args[0], args[1], args[2]
images = None
absent = []
rest = args[3:]
while rest:
    if rest[0] == '--images':
        images = int(rest[1])
    elif rest[0] == '--no-node':
        absent.append(rest[1])
    else:
        sys.exit(f'check_glb.py: unknown option {rest[0]}')
    rest = rest[2:]
doc = load(path)
if '.glb' in want:
    reference, _, prefix = want.partition('.glb')
    other = load(reference + '.glb')
    prefix = prefix[1:]
    want = sum(triangles(other, m) for m, mesh in enumerate(other.get('meshes', []))
               if mesh.get('name', '').startswith(prefix))
else:
    want = int(want)
nodes = [i for i, n in enumerate(doc['nodes']) if n.get('name') == name]
fail = []
if len(nodes) != 1:
    fail.append(f'{len(nodes)} nodes named {name}')
else:
    got = subtree(doc, nodes[0])
    print(f'{path}: {name} holds {got} triangles (want {want})')
    if got != want:
        fail.append(f'{name} holds {got} triangles, not {want}')
if images is not None:
    got = len(doc.get('images', []))
    print(f'{path}: {got} images (want {images})')
    if got != images:
        fail.append(f'{got} images, not {images}')
for a in absent:
    if any(n.get('name') == a for n in doc['nodes']):
        fail.append(f'a node is named {a}')
for f in fail:
    print(f'{path}: {f}')
sys.exit(1 if fail else 0)
