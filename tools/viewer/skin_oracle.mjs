// Test oracle (tests/test_gltf.py): load a .glb with three.js's GLTFLoader, play its first
// animation to every keyframe with AnimationMixer and print, per keyframe, the world
// positions of the named joint nodes and of every skinned vertex (three.js's own skinning,
// SkinnedMesh.applyBoneTransform), as JSON on stdout.
// Usage: node skin_oracle.mjs motion.glb [joint names...]
import fs from 'node:fs';
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';

const [file, ...names] = process.argv.slice(2);
const bytes = fs.readFileSync(file);
const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
const gltf = await new Promise((resolve, reject) =>
  new GLTFLoader().parse(buffer, '', resolve, reject));
const clip = gltf.animations[0];
const mixer = new THREE.AnimationMixer(gltf.scene);
const action = mixer.clipAction(clip);
action.setLoop(THREE.LoopOnce, 1);  // a looping action wraps the last key back to the first
action.clampWhenFinished = true;
action.play();
let mesh = null;
gltf.scene.traverse((o) => { if (o.isSkinnedMesh) mesh = o; });
const times = Array.from(clip.tracks[0].times);
const out = { times, joints: [], vertices: [] };
const v = new THREE.Vector3();
for (const t of times) {
  mixer.setTime(t);
  gltf.scene.updateMatrixWorld(true);
  mesh.skeleton.update();
  out.joints.push(names.map((n) => {
    gltf.scene.getObjectByName(n).getWorldPosition(v);
    return [v.x, v.y, v.z];
  }));
  const pos = mesh.geometry.attributes.position;
  const verts = new Array(pos.count);
  for (let i = 0; i < pos.count; i++) {
    v.fromBufferAttribute(pos, i);
    mesh.applyBoneTransform(i, v);
    v.applyMatrix4(mesh.matrixWorld);
    verts[i] = [v.x, v.y, v.z];
  }
  out.vertices.push(verts);
}
process.stdout.write(JSON.stringify(out));
