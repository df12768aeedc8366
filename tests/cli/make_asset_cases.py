#!/usr/bin/env python3
"""Writes the asset-confinement cases of tests/cli into OUT (emptied first):

  OUT/scenes/a/b/c/d/      the scene folder: one scene per case, each naming
                           its own pole mesh (render.assets.pole)
  OUT/scenes/etc/passwd    a decoy that ../../../../etc/passwd from the scene
                           folder reaches: valid triangle data, so a loader that
                           followed the URI would render without complaint
  OUT/outside/             a folder outside the scene's: a valid mesh and its data
  OUT/scenes/a/b/c/d/link  a symbolic link to OUT/outside

Each .glb is one triangle whose buffer (or image) URI is the case's.
"""
import base64
import json
import os
import pathlib
import shutil
import struct
import sys
import zlib

out = pathlib.Path(sys.argv[1]).resolve()
shutil.rmtree(out, ignore_errors=True)
folder = out / 'scenes' / 'a' / 'b' / 'c' / 'd'
folder.mkdir(parents=True)
(out / 'scenes' / 'etc').mkdir()
(out / 'outside').mkdir()

# One triangle (0,0,0) (1,0,0) (0,1,0): 36 bytes of float32.
tri = struct.pack('<9f', 0, 0, 0, 1, 0, 0, 0, 1, 0)


def png(width, height, rgb=(188, 0, 0)):
    """An 8-bit RGB PNG; when huge, only its header (what a decoder checks first) is real."""
    def chunk(kind, data):
        return struct.pack('>I', len(data)) + kind + data + struct.pack('>I', zlib.crc32(kind + data))
    header = chunk(b'IHDR', struct.pack('>IIBBBBB', width, height, 8, 2, 0, 0, 0))
    if width * height > 1 << 16:
        rows = b'\0' * 64  # not the image's data: the decoder must stop at the header
    else:
        rows = b''.join(b'\0' + bytes(rgb) * width for _ in range(height))
    return b'\x89PNG\r\n\x1a\n' + header + chunk(b'IDAT', zlib.compress(rows)) + chunk(b'IEND', b'')


def gltf(buffer, byte_length=36, image=None):
    doc = {
        'asset': {'version': '2.0'},
        'scene': 0, 'scenes': [{'nodes': [0]}], 'nodes': [{'mesh': 0}],
        'meshes': [{'primitives': [{'attributes': {'POSITION': 0}, 'material': 0}]}],
        'materials': [{'pbrMetallicRoughness': {'baseColorFactor': [1, 0, 0, 1]}}],
        'accessors': [{'bufferView': 0, 'componentType': 5126, 'count': 3, 'type': 'VEC3',
                       'min': [0, 0, 0], 'max': [1, 1, 0]}],
        'bufferViews': [{'buffer': 0, 'byteLength': 36}],
        'buffers': [dict(buffer, byteLength=byte_length)],
    }
    if image is not None:
        doc['meshes'][0]['primitives'][0]['attributes']['TEXCOORD_0'] = 1
        doc['accessors'].append({'bufferView': 1, 'componentType': 5126, 'count': 3, 'type': 'VEC2'})
        doc['bufferViews'].append({'buffer': 1, 'byteLength': 24})
        doc['buffers'].append({'byteLength': 24, 'uri': 'data:application/octet-stream;base64,' +
                               base64.b64encode(struct.pack('<6f', 0, 0, 1, 0, 0, 1)).decode()})
        doc['materials'][0]['pbrMetallicRoughness']['baseColorTexture'] = {'index': 0}
        doc['textures'] = [{'source': 0}]
        doc['images'] = [image]
    return doc


def glb(path, doc):
    text = json.dumps(doc).encode()
    text += b' ' * (-len(text) % 4)
    body = struct.pack('<I4s', len(text), b'JSON') + text
    path.write_bytes(struct.pack('<4sII', b'glTF', 2, 12 + len(body)) + body)


data_uri = 'data:application/octet-stream;base64,' + base64.b64encode(tri).decode()
(out / 'scenes' / 'etc' / 'passwd').write_bytes(tri)
(out / 'outside' / 'tri.bin').write_bytes(tri)
glb(out / 'outside' / 'pole.glb', gltf({'uri': data_uri}))
os.symlink(out / 'outside', folder / 'link')
(folder / 'tri.bin').write_bytes(tri)
(folder / 'red.png').write_bytes(png(2, 2))

cases = {
    'passwd': gltf({'uri': '../../../../etc/passwd'}),
    'symlink': gltf({'uri': 'link/tri.bin'}),
    'absolute': gltf({'uri': str(out / 'outside' / 'tri.bin')}),
    'http': gltf({'uri': 'http://example.com/tri.bin'}),
    'byte_length': gltf({'uri': data_uri}, byte_length=10**12),
    'image_size': gltf({'uri': data_uri}, image={
        'uri': 'data:image/png;base64,' + base64.b64encode(png(100000, 100000)).decode()}),
    'image_escape': gltf({'uri': data_uri}, image={'uri': '../../../../etc/passwd'}),
    'inside': gltf({'uri': 'tri.bin'}, image={'uri': 'red.png'}),
}
tiny = {
    'poles': [{'x': -0.25, 'y': 0, 'height': 1.5, 'radius': 0.2}, {'x': 0.25, 'y': 0, 'height': 1.5, 'radius': 0.2},
              {'x': -0.25, 'y': -1, 'height': 1.0, 'radius': 0.2}, {'x': 0.25, 'y': -1, 'height': 1.0, 'radius': 0.2}],
    'start': [0, 1, 2, 3], 'goal': [0, 1, 2, 3],
}
for name, doc in cases.items():
    glb(folder / f'{name}.glb', doc)
    scene = dict(tiny, name=name, render={'width': 32, 'height': 32, 'samples': 1,
                                          'assets': {'pole': f'{name}.glb'}})
    (folder / f'{name}.json').write_text(json.dumps(scene))
# The scene's own asset paths: outside its folder, and through the link.
for name, pole in {'scene_outside': '../../../../../outside/pole.glb', 'scene_link': 'link/pole.glb',
                   'scene_absolute': str(out / 'outside' / 'pole.glb')}.items():
    scene = dict(tiny, name=name, render={'width': 32, 'height': 32, 'samples': 1, 'assets': {'pole': pole}})
    (folder / f'{name}.json').write_text(json.dumps(scene))
