// The distance tool: two picks on the organs' surfaces, the segment between them drawn and its
// length given in millimetres of the patient (the model's own frame, whatever the view).
import * as THREE from 'three';
import { MM_PER_METRE } from './organs.js';

/** Marker radius as a fraction of the scene's size: visible at any zoom, small beside organs. */
const MARKER_FRACTION = 0.006;

export class DistanceTool {
  /** \p root: the model's frame (markers live in it); \p sceneSize: its bounding diagonal. */
  constructor(root, sceneSize) {
    this.root = root;
    this.active = false;
    this.points = [];
    this.group = new THREE.Group();
    this.group.name = 'distance tool';
    this.group.renderOrder = 10;
    root.add(this.group);
    this.markerGeometry = new THREE.SphereGeometry(MARKER_FRACTION * sceneSize, 16, 12);
    this.material = new THREE.MeshBasicMaterial({ color: 0xffd400, depthTest: false });
    this.lineMaterial = new THREE.LineBasicMaterial({ color: 0xffd400, depthTest: false });
  }

  clear() {
    this.points = [];
    this.group.clear();
  }

  /** Adds a picked point (world coordinates); returns the distance in mm once there are two. */
  add(worldPoint) {
    if (this.points.length === 2) {
      this.clear();
    }
    const local = this.root.worldToLocal(worldPoint.clone());
    this.points.push(local);
    const marker = new THREE.Mesh(this.markerGeometry, this.material);
    marker.position.copy(local);
    marker.renderOrder = 10;
    this.group.add(marker);
    if (this.points.length < 2) {
      return null;
    }
    const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(this.points), this.lineMaterial);
    line.renderOrder = 10;
    this.group.add(line);
    return this.points[0].distanceTo(this.points[1]) * MM_PER_METRE;
  }
}
