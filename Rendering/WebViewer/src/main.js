// RapidAnatomy's scene page: the organs of one scene in a browser or a headset, offline. The
// page carries the scene (scene-data.js); this script builds the view, the panel and VR.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { RoomEnvironment } from 'three/addons/environments/RoomEnvironment.js';
import { readEmbeddedScene } from './scene-data.js';
import { describeOrgans, organSummary } from './organs.js';
import { buildPanel, setOpacity, showInfo, syncPanel } from './panel.js';
import { DistanceTool } from './measure.js';
import { setUpXR } from './xr.js';

/**
 * Wet tissue: a thin clear coat over the organ's own roughness gives the moist sheen of viscera.
 * Scenes carry each look's coat (KHR_materials_clearcoat); these are for files without one.
 */
const TISSUE_CLEARCOAT = 0.35;
const TISSUE_CLEARCOAT_ROUGHNESS = 0.3;
/** A click moves the pointer less than this (CSS px); more is a drag of the view. */
const CLICK_SLOP_PX = 5;
/** Keyboard zoom step (OrbitControls dolly scale). */
const KEY_ZOOM = 1.15;
/**
 * The frame a view must keep to feel live (the paper's 20 fps). Where the first frames take
 * longer (a software renderer, a weak GPU), the clear coat goes, and then the view is drawn at
 * half resolution while it moves and sharp again when it stops.
 */
const FRAME_BUDGET_MS = 50;
const MOVING_PIXEL_RATIO = 0.5;
const FRAMES_TIMED = 1;
/** Highlight on a pick in VR: emissive yellow for this long. */
const HIGHLIGHT_MS = 600;

function fail(message) {
  const box = document.getElementById('ra-error');
  box.textContent = message;
  box.hidden = false;
  console.error(message);
}

/** Organs as tissue: the scene's colour, normal map, roughness, coat and opacity. */
function tissueMaterial(source) {
  const coated = source.isMeshPhysicalMaterial && source.clearcoat > 0;
  return new THREE.MeshPhysicalMaterial({
    name: source.name,
    color: source.color,
    map: source.map,
    normalMap: source.normalMap,
    normalScale: source.normalScale,
    roughness: source.roughness,
    roughnessMap: source.roughnessMap,
    metalness: 0,
    clearcoat: coated ? source.clearcoat : TISSUE_CLEARCOAT,
    clearcoatRoughness: coated ? source.clearcoatRoughness : TISSUE_CLEARCOAT_ROUGHNESS,
  });
}

function addLights(scene, renderer, radius) {
  const environment = new THREE.PMREMGenerator(renderer);
  scene.environment = environment.fromScene(new RoomEnvironment(), 0.04).texture;
  scene.environmentIntensity = 0.55;
  environment.dispose();
  const key = new THREE.DirectionalLight(0xfff4e8, 2.2);
  key.position.set(0.6 * radius, 1.4 * radius, 2.2 * radius);
  const fill = new THREE.HemisphereLight(0xdfe8ff, 0x3a2a26, 0.6);
  scene.add(key, fill);
}

async function start() {
  const title = document.title;
  const data = readEmbeddedScene(document);
  if (!data) {
    fail('This page holds no scene.');
    return;
  }
  const view = document.getElementById('ra-view');
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ antialias: true });
  } catch (error) {
    fail(`This browser cannot draw the scene (WebGL is not available): ${error.message}`);
    return;
  }
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setSize(view.clientWidth, view.clientHeight);
  renderer.toneMapping = THREE.ACESFilmicToneMapping;
  renderer.localClippingEnabled = false;
  view.append(renderer.domElement);

  const gltf = await new GLTFLoader().parseAsync(data, '');
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x1e2226);
  const root = new THREE.Group();
  root.name = 'patient';
  root.add(gltf.scene);
  scene.add(root);
  const organs = describeOrgans(gltf.scene);
  if (organs.length === 0) {
    fail('The scene holds no organs.');
  }
  for (const organ of organs) {
    // A translucent look (the gallbladder's) arrives as a blended material; the panel starts there.
    organ.lookOpacity = organ.mesh.material.transparent ? organ.mesh.material.opacity : 1;
    organ.mesh.material = tissueMaterial(organ.mesh.material);
    setOpacity(organ, organ.lookOpacity);
  }
  const bounds = new THREE.Box3().setFromObject(gltf.scene);
  const sphere = bounds.getBoundingSphere(new THREE.Sphere());
  const radius = Math.max(sphere.radius, 1e-3);
  addLights(scene, renderer, radius);

  // Looking at the patient's front (glTF +Z is anterior, +Y superior), the whole scene in view.
  const camera = new THREE.PerspectiveCamera(35, view.clientWidth / view.clientHeight, radius / 100, radius * 100);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.listenToKeyEvents(window);
  const resetView = () => {
    const distance = radius / Math.sin(THREE.MathUtils.degToRad(camera.fov / 2));
    controls.target.copy(sphere.center);
    camera.position.copy(sphere.center).add(new THREE.Vector3(0, 0, distance));
    camera.up.set(0, 1, 0);
    controls.update();
  };
  resetView();

  const clipPlane = new THREE.Plane(); // in world coordinates, following the model
  let clipLocal = null; // in the model's frame, or null when nothing is cut
  let presenting = false;
  let pending = false;
  const render = () => {
    if (clipLocal) {
      clipPlane.copy(clipLocal).applyMatrix4(root.matrixWorld);
    }
    renderer.render(scene, camera);
  };
  const requestRender = () => {
    if (presenting || pending) {
      return;
    }
    pending = true;
    requestAnimationFrame(() => {
      pending = false;
      render();
    });
  };
  controls.addEventListener('change', requestRender);
  window.addEventListener('resize', () => {
    camera.aspect = view.clientWidth / view.clientHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(view.clientWidth, view.clientHeight);
    requestRender();
  });

  const raycaster = new THREE.Raycaster();
  /** The nearest visible, unclipped organ surface along \p ray's ray. */
  const pick = (ray) => {
    const meshes = organs.filter((o) => o.mesh.visible && o.opacity > 0).map((o) => o.mesh);
    const hit = ray
      .intersectObjects(meshes, false)
      .find((h) => !clipLocal || clipPlane.distanceToPoint(h.point) >= 0);
    return hit ? { organ: organs.find((o) => o.mesh === hit.object), point: hit.point, distance: hit.distance } : null;
  };

  const distance = new DistanceTool(root, 2 * radius);
  const measureButton = document.getElementById('ra-measure');
  const setMeasuring = (on) => {
    distance.active = on;
    measureButton.setAttribute('aria-pressed', String(on));
    renderer.domElement.style.cursor = on ? 'crosshair' : '';
    if (!on) {
      distance.clear();
    }
    showInfo(on ? ['Distance: click two points on the organs.'] : []);
    requestRender();
  };

  const setVisible = (organ, shown) => {
    organ.mesh.visible = shown;
    syncPanel(organs);
    requestRender();
  };
  const viewer = {
    title,
    renderer,
    scene,
    camera,
    root,
    organs,
    pick,
    render,
    requestRender,
    setVisible,
    resetView,
    showAll() {
      organs.forEach((o) => {
        o.mesh.visible = true;
        setOpacity(o, o.lookOpacity);
      });
      document.querySelectorAll('#ra-organs input[type=range]').forEach((r, i) => {
        r.value = String(organs[i].lookOpacity);
      });
      syncPanel(organs);
      requestRender();
    },
    isolate(organ) {
      organs.forEach((o) => {
        o.mesh.visible = o === organ;
      });
      syncPanel(organs);
      showInfo(organSummary(organ));
      requestRender();
    },
    setClip(axis, fraction, flipped) {
      clipLocal = null;
      if (['x', 'y', 'z'].includes(axis)) {
        // Keeps the side the normal points to: beyond the cut (before it, flipped).
        const normal = new THREE.Vector3().setComponent('xyz'.indexOf(axis), flipped ? -1 : 1);
        const at = bounds.min.clone().lerp(bounds.max, fraction);
        clipLocal = new THREE.Plane().setFromNormalAndCoplanarPoint(normal, at);
      }
      renderer.clippingPlanes = clipLocal ? [clipPlane] : [];
      organs.forEach((o) => {
        o.mesh.material.side = clipLocal ? THREE.DoubleSide : THREE.FrontSide;
        o.mesh.material.needsUpdate = true;
      });
      requestRender();
    },
    toggleMeasure() {
      setMeasuring(!distance.active);
    },
    highlight(organ) {
      const material = organ.mesh.material;
      material.emissive.setRGB(0.35, 0.3, 0);
      setTimeout(() => material.emissive.setRGB(0, 0, 0), HIGHLIGHT_MS);
    },
    onPresentingChange(on) {
      presenting = on;
      if (!on) {
        requestRender();
      }
    },
  };
  buildPanel(organs, viewer);
  const xrState = setUpXR(viewer);

  // A click (not a drag) names the organ under it, or places a point of the distance tool.
  const pointer = new THREE.Vector2();
  let down = null;
  renderer.domElement.addEventListener('pointerdown', (e) => {
    down = { x: e.clientX, y: e.clientY };
  });
  /** The organ surface under CSS pixel (x, y) of the page, or null. */
  const pickAt = (x, y) => {
    const rect = renderer.domElement.getBoundingClientRect();
    pointer.set(((x - rect.left) / rect.width) * 2 - 1, -((y - rect.top) / rect.height) * 2 + 1);
    raycaster.setFromCamera(pointer, camera);
    return pick(raycaster);
  };
  renderer.domElement.addEventListener('pointerup', (e) => {
    if (!down || Math.hypot(e.clientX - down.x, e.clientY - down.y) > CLICK_SLOP_PX) {
      return;
    }
    const hit = pickAt(e.clientX, e.clientY);
    if (distance.active) {
      if (hit) {
        const mm = distance.add(hit.point);
        showInfo([mm === null ? 'Distance: click the second point.' : `Distance: ${mm.toFixed(1)} mm`]);
        requestRender();
      }
      return;
    }
    showInfo(hit ? organSummary(hit.organ) : []);
  });
  window.addEventListener('keydown', (e) => {
    if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement) {
      return;
    }
    if (e.key === '+' || e.key === '=') {
      controls.dollyIn(KEY_ZOOM);
    } else if (e.key === '-') {
      controls.dollyOut(KEY_ZOOM);
    } else if (e.key === 'r' || e.key === 'R') {
      resetView();
    } else if (e.key === 'm' || e.key === 'M') {
      setMeasuring(!distance.active);
    } else if (e.key === 'Escape') {
      setMeasuring(false);
    } else {
      return;
    }
    controls.update();
    requestRender();
  });

  // Quality to fit the frame budget, measured on this device.
  const gl = renderer.getContext();
  const onePixel = new Uint8Array(4);
  const timeRender = (frames) => {
    const t0 = performance.now();
    for (let i = 0; i < frames; ++i) {
      render();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, onePixel); // waits for the frame
    }
    return (performance.now() - t0) / frames;
  };
  const quality = { clearcoat: true, halfWhileMoving: false, msPerFrame: 0 };
  render(); // compiles the shaders, not to be timed
  quality.msPerFrame = timeRender(FRAMES_TIMED);
  if (quality.msPerFrame > FRAME_BUDGET_MS) {
    quality.clearcoat = false;
    organs.forEach((o) => {
      o.mesh.material.clearcoat = 0;
    });
    render();
    quality.msPerFrame = timeRender(FRAMES_TIMED);
    quality.halfWhileMoving = quality.msPerFrame > FRAME_BUDGET_MS;
  }
  const fullPixelRatio = renderer.getPixelRatio();
  controls.addEventListener('start', () => {
    if (quality.halfWhileMoving) {
      renderer.setPixelRatio(fullPixelRatio * MOVING_PIXEL_RATIO);
    }
  });
  controls.addEventListener('end', () => {
    if (quality.halfWhileMoving) {
      renderer.setPixelRatio(fullPixelRatio);
      requestRender();
    }
  });

  render();
  // For scripts driving the page (tests, benchmarks, kiosks): the scene and a few read-outs.
  window.raViewer = {
    ...viewer,
    xr: xrState,
    triangles: organs.reduce((n, o) => n + o.triangles, 0),
    quality,
    /** The name of the organ under CSS pixel (x, y), or null. */
    organAt(x, y) {
      const hit = pickAt(x, y);
      return hit ? hit.organ.name : null;
    },
    /** CSS pixel position of a point of the model's frame (glTF metres). */
    screenPoint(local) {
      const p = root.localToWorld(new THREE.Vector3(...local)).project(camera);
      const rect = renderer.domElement.getBoundingClientRect();
      return { x: rect.left + ((p.x + 1) / 2) * rect.width, y: rect.top + ((1 - p.y) / 2) * rect.height };
    },
    /** The picture as drawn now: width, height and RGBA rows bottom-up, base64. */
    readPixels() {
      render();
      const gl = renderer.getContext();
      const { width, height } = renderer.domElement;
      const pixels = new Uint8Array(width * height * 4);
      gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
      let text = '';
      for (let i = 0; i < pixels.length; i += 0x8000) {
        text += String.fromCharCode(...pixels.subarray(i, i + 0x8000));
      }
      return { width, height, rgba: btoa(text) };
    },
    /** Mean ms per frame over \p frames frames of a turning view at \p pixelRatio, each waited for. */
    timeFrames(frames, pixelRatio = fullPixelRatio) {
      renderer.setPixelRatio(pixelRatio);
      let total = 0;
      for (let i = 0; i < frames; ++i) {
        controls.target.copy(sphere.center);
        camera.position.sub(sphere.center).applyAxisAngle(camera.up, (2 * Math.PI) / frames).add(sphere.center);
        camera.lookAt(sphere.center);
        total += timeRender(1);
      }
      renderer.setPixelRatio(fullPixelRatio);
      return total / frames;
    },
  };
  document.body.dataset.ready = 'true';
}

start().catch((error) => fail(`The scene could not be opened: ${error.message}`));
