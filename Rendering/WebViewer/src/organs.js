// One record per organ of the glTF scene: the name as the scene gives it, its label value, and
// its volume and extent in millimetres, measured on the mesh itself.
import * as THREE from 'three';

export const MM_PER_METRE = 1000;
const ML_PER_CUBIC_METRE = 1e6;

/** Signed volume enclosed by a triangle mesh (divergence theorem), in the mesh's units cubed. */
function enclosedVolume(geometry, matrix) {
  const position = geometry.getAttribute('position');
  const index = geometry.getIndex();
  const count = index ? index.count : position.count;
  const a = new THREE.Vector3();
  const b = new THREE.Vector3();
  const c = new THREE.Vector3();
  let sixTimes = 0;
  for (let i = 0; i < count; i += 3) {
    const [ia, ib, ic] = index ? [index.getX(i), index.getX(i + 1), index.getX(i + 2)] : [i, i + 1, i + 2];
    a.fromBufferAttribute(position, ia).applyMatrix4(matrix);
    b.fromBufferAttribute(position, ib).applyMatrix4(matrix);
    c.fromBufferAttribute(position, ic).applyMatrix4(matrix);
    sixTimes += a.dot(b.cross(c));
  }
  return sixTimes / 6;
}

/**
 * The organs under \p root (the loaded glTF scene, before any transform of its own): every mesh
 * with its display name (the node's extras.name, else the node name), label, colour (extras.color,
 * else the material's), volume in ml,
 * size in mm along the patient's left-right, anterior-posterior and superior-inferior axes
 * (glTF X, Z and Y) and centre in \p root's frame.
 */
export function describeOrgans(root) {
  root.updateMatrixWorld(true);
  const organs = [];
  root.traverse((object) => {
    if (!object.isMesh) {
      return;
    }
    const owner = object.userData && object.userData.name !== undefined ? object : object.parent;
    const extras = (owner && owner.userData) || {};
    const name = String(extras.name ?? object.name ?? `organ ${organs.length + 1}`);
    object.name = name;
    const box = new THREE.Box3().setFromObject(object);
    const size = box.getSize(new THREE.Vector3()).multiplyScalar(MM_PER_METRE);
    const color = new THREE.Color(1, 1, 1);
    if (Array.isArray(extras.color) && extras.color.length === 3) {
      color.setRGB(...extras.color.map(Number), THREE.LinearSRGBColorSpace);
    } else if (object.material && object.material.color) {
      color.copy(object.material.color);
    }
    organs.push({
      name,
      color,
      label: Number.isInteger(extras.label) ? extras.label : null,
      mesh: object,
      volumeMl: Math.abs(enclosedVolume(object.geometry, object.matrixWorld)) * ML_PER_CUBIC_METRE,
      sizeMm: { leftRight: size.x, anteriorPosterior: size.z, superiorInferior: size.y },
      center: box.getCenter(new THREE.Vector3()),
      triangles: (object.geometry.getIndex() ?? object.geometry.getAttribute('position')).count / 3,
    });
  });
  return organs;
}

/** Text lines that describe \p organ for the info panels. */
export function organSummary(organ) {
  const s = organ.sizeMm;
  const lines = [organ.name];
  if (organ.label !== null) {
    lines.push(`label ${organ.label}`);
  }
  lines.push(`volume ${organ.volumeMl.toFixed(1)} ml`);
  lines.push(
    `${s.leftRight.toFixed(1)} × ${s.anteriorPosterior.toFixed(1)} × ${s.superiorInferior.toFixed(1)} mm ` +
      '(left-right × front-back × head-foot)',
  );
  return lines;
}
