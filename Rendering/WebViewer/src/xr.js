// Immersive VR: the patient lying on a table at life size, controller or hand rays to point at
// organs and at the organ list, grab (squeeze, or select on empty space) to turn and move it.
import * as THREE from 'three';
import { VRButton } from 'three/addons/webxr/VRButton.js';
import { organSummary } from './organs.js';

/** An operating table's top (0.7-1.1 m in use): a standing user's working height. */
const TABLE_TOP_M = 0.9;
/** Tissue between the deepest organ and the table: the back's soft tissue, roughly. */
const BACK_TISSUE_M = 0.04;
/** How far in front of the user the patient's middle lies: within arm's reach. */
const PATIENT_DISTANCE_M = 0.55;
const TABLE_SIZE_M = { width: 0.56, thickness: 0.06, length: 1.9 };
const RAY_LENGTH_M = 4;

/** The organ list in VR: a canvas drawn as a panel standing beside the table. */
const MENU = {
  widthPx: 512,
  heightPx: 1024,
  widthM: 0.3,
  headerPx: 190,
  rowPx: 44,
  footerPx: 64,
  position: new THREE.Vector3(-0.6, 1.25, -0.35),
  /** The panel turns to face a user standing where the session starts. */
  facing: new THREE.Vector3(0, 1.25, 0.1),
};
const ROWS_PER_PAGE = Math.floor((MENU.heightPx - MENU.headerPx - MENU.footerPx) / MENU.rowPx);

class OrganMenu {
  constructor(organs, title) {
    this.organs = organs;
    this.title = title;
    this.page = 0;
    this.info = ['Point at an organ and pull the trigger.', 'Squeeze (or pinch on empty space) to grab.'];
    this.canvas = document.createElement('canvas');
    this.canvas.width = MENU.widthPx;
    this.canvas.height = MENU.heightPx;
    this.texture = new THREE.CanvasTexture(this.canvas);
    this.texture.colorSpace = THREE.SRGBColorSpace;
    const heightM = (MENU.widthM * MENU.heightPx) / MENU.widthPx;
    this.mesh = new THREE.Mesh(
      new THREE.PlaneGeometry(MENU.widthM, heightM),
      new THREE.MeshBasicMaterial({ map: this.texture, transparent: true }),
    );
    this.mesh.name = 'organ list';
    this.mesh.position.copy(MENU.position);
    this.mesh.lookAt(MENU.facing);
    this.mesh.visible = false;
    this.draw();
  }

  pages() {
    return Math.max(1, Math.ceil(this.organs.length / ROWS_PER_PAGE));
  }

  draw() {
    const g = this.canvas.getContext('2d');
    g.fillStyle = 'rgba(20, 24, 30, 0.92)';
    g.fillRect(0, 0, MENU.widthPx, MENU.heightPx);
    g.fillStyle = '#ffffff';
    g.font = 'bold 30px sans-serif';
    g.fillText(this.title, 20, 44, MENU.widthPx - 40);
    g.font = '22px sans-serif';
    g.fillStyle = '#ffd400';
    this.info.slice(0, 5).forEach((line, i) => g.fillText(line, 20, 80 + 24 * i, MENU.widthPx - 40));
    const first = this.page * ROWS_PER_PAGE;
    this.organs.slice(first, first + ROWS_PER_PAGE).forEach((organ, i) => {
      const y = MENU.headerPx + i * MENU.rowPx;
      g.fillStyle = organ.mesh.visible ? '#2f3b48' : '#1b2027';
      g.fillRect(12, y + 3, MENU.widthPx - 24, MENU.rowPx - 6);
      g.fillStyle = `#${organ.color.getHexString()}`;
      g.fillRect(22, y + 12, 20, 20);
      g.fillStyle = organ.mesh.visible ? '#ffffff' : '#7d8590';
      g.font = '24px sans-serif';
      g.fillText(organ.name, 54, y + 30, MENU.widthPx - 80);
    });
    g.fillStyle = '#ffffff';
    g.font = 'bold 26px sans-serif';
    const footer = MENU.heightPx - MENU.footerPx / 2 + 9;
    g.fillText('◀ previous', 20, footer);
    g.fillText(`${this.page + 1}/${this.pages()}`, MENU.widthPx / 2 - 20, footer);
    g.fillText('next ▶', MENU.widthPx - 110, footer);
    this.texture.needsUpdate = true;
  }

  /** What a hit at texture coordinates \p uv means: an organ, a page turn, or nothing. */
  hitAt(uv) {
    const y = (1 - uv.y) * MENU.heightPx;
    if (y >= MENU.heightPx - MENU.footerPx) {
      return { turn: uv.x < 0.5 ? -1 : 1 };
    }
    const row = Math.floor((y - MENU.headerPx) / MENU.rowPx);
    const index = this.page * ROWS_PER_PAGE + row;
    return row >= 0 && row < ROWS_PER_PAGE && index < this.organs.length ? { organ: this.organs[index] } : {};
  }

  /** The world position of \p organIndex's row, the page turned to it. */
  rowPoint(organIndex) {
    if (Math.floor(organIndex / ROWS_PER_PAGE) !== this.page) {
      this.page = Math.floor(organIndex / ROWS_PER_PAGE);
      this.draw();
    }
    const yPx = MENU.headerPx + (organIndex % ROWS_PER_PAGE) * MENU.rowPx + MENU.rowPx / 2;
    const heightM = (MENU.widthM * MENU.heightPx) / MENU.widthPx;
    this.mesh.updateMatrixWorld(true);
    return this.mesh.localToWorld(new THREE.Vector3(0, (0.5 - yPx / MENU.heightPx) * heightM, 0));
  }

  turn(step) {
    this.page = (this.page + step + this.pages()) % this.pages();
    this.draw();
  }
}

/** The pose that lays the model (glTF: Y superior, Z anterior) supine on the table. */
function tablePose(organs) {
  const box = new THREE.Box3();
  for (const organ of organs) {
    box.expandByObject(organ.mesh);
  }
  const center = box.getCenter(new THREE.Vector3());
  // A quarter turn about X takes anterior (+Z) up and superior (+Y) away from the user (-Z).
  const quaternion = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(1, 0, 0), -Math.PI / 2);
  const position = new THREE.Vector3(-center.x, TABLE_TOP_M + BACK_TISSUE_M - box.min.z, center.y - PATIENT_DISTANCE_M);
  return { quaternion, position };
}

function makeTable() {
  const table = new THREE.Mesh(
    new THREE.BoxGeometry(TABLE_SIZE_M.width, TABLE_SIZE_M.thickness, TABLE_SIZE_M.length),
    new THREE.MeshStandardMaterial({ color: 0x5d6b78, roughness: 0.5, metalness: 0.3 }),
  );
  table.name = 'table';
  table.position.set(0, TABLE_TOP_M - TABLE_SIZE_M.thickness / 2, -PATIENT_DISTANCE_M);
  table.visible = false;
  return table;
}

function makeRay() {
  const geometry = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(0, 0, 0), new THREE.Vector3(0, 0, -1)]);
  const ray = new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: 0xffffff }));
  ray.name = 'ray';
  ray.scale.z = RAY_LENGTH_M;
  return ray;
}

/**
 * Adds the Enter VR button (where the browser offers WebXR) and everything a session needs.
 * \p viewer: { renderer, scene, root, organs, title, pick(raycaster), setVisible(organ, shown),
 * highlight(organ), onPresentingChange(presenting), render() }.
 */
export function setUpXR(viewer) {
  const { renderer, scene, root, organs } = viewer;
  renderer.xr.enabled = true;
  renderer.xr.setReferenceSpaceType('local-floor');
  const state = { presenting: false, views: 0, selected: null, grabbedBy: null, menuHits: 0 };
  const menu = new OrganMenu(organs, viewer.title);
  const table = makeTable();
  scene.add(menu.mesh, table);
  state.rowPoint = (index) => menu.rowPoint(index);
  const desktopPose = { position: new THREE.Vector3(), quaternion: new THREE.Quaternion() };

  const raycaster = new THREE.Raycaster();
  const aim = (controller) => {
    controller.updateMatrixWorld(true);
    const rotation = new THREE.Matrix4().extractRotation(controller.matrixWorld);
    raycaster.ray.origin.setFromMatrixPosition(controller.matrixWorld);
    raycaster.ray.direction.set(0, 0, -1).applyMatrix4(rotation).normalize();
    raycaster.far = RAY_LENGTH_M;
    return raycaster;
  };

  const grab = (controller) => {
    state.grabbedBy = controller;
    controller.attach(root);
  };
  const release = (controller) => {
    if (state.grabbedBy === controller) {
      scene.attach(root);
      state.grabbedBy = null;
    }
  };

  const onSelectStart = (event) => {
    const controller = event.target;
    const ray = aim(controller);
    const [menuHit] = ray.intersectObject(menu.mesh, false);
    if (menuHit) {
      state.menuHits += 1;
      const hit = menu.hitAt(menuHit.uv);
      if (hit.turn) {
        menu.turn(hit.turn);
      } else if (hit.organ) {
        viewer.setVisible(hit.organ, !hit.organ.mesh.visible);
        menu.draw();
      }
      return;
    }
    const hit = viewer.pick(ray);
    if (hit) {
      state.selected = hit.organ.name;
      menu.info = organSummary(hit.organ);
      menu.draw();
      viewer.highlight(hit.organ);
      controller.getObjectByName('ray').scale.z = hit.distance;
    } else {
      grab(controller);
    }
  };

  for (let i = 0; i < 2; ++i) {
    const controller = renderer.xr.getController(i);
    controller.add(makeRay());
    controller.addEventListener('selectstart', onSelectStart);
    controller.addEventListener('selectend', () => release(controller));
    controller.addEventListener('squeezestart', () => grab(controller));
    controller.addEventListener('squeezeend', () => release(controller));
    controller.addEventListener('connected', () => {
      controller.getObjectByName('ray').scale.z = RAY_LENGTH_M;
    });
    scene.add(controller);
    scene.add(renderer.xr.getHand(i));
  }

  /** Enters or leaves the VR layout: the model in \p pose, the table and the list shown or not. */
  const present = (on, pose) => {
    root.position.copy(pose.position);
    root.quaternion.copy(pose.quaternion);
    table.visible = on;
    menu.mesh.visible = on;
    state.presenting = on;
    viewer.onPresentingChange(on);
  };
  renderer.xr.addEventListener('sessionstart', () => {
    desktopPose.position.copy(root.position);
    desktopPose.quaternion.copy(root.quaternion);
    present(true, tablePose(organs));
    renderer.setAnimationLoop(() => {
      state.views = renderer.xr.getCamera().cameras.length;
      viewer.render();
    });
  });
  renderer.xr.addEventListener('sessionend', () => {
    renderer.setAnimationLoop(null);
    scene.attach(root);
    state.grabbedBy = null;
    present(false, desktopPose);
  });

  const button = VRButton.createButton(renderer, { optionalFeatures: ['hand-tracking'] });
  document.getElementById('ra-vr').append(button);
  return state;
}
