// The 3D scene: the robot from its URDF (urdf-loader), a ground grid and the torso's trail.
// ROS frames are z-up; three.js is y-up, so everything lives in one z-up `world` group.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import URDFLoader from 'urdf-loader';

const TRAIL_POINTS = 4000;

export class RobotScene {
  constructor(canvas) {
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xf4f5f7);
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.01, 100);
    this.camera.position.set(0.7, 0.55, 0.7);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.target.set(0, 0.1, 0);
    this.dirty = true;  // draw only when something moved: a software-rendered page stays cheap
    this.controls.addEventListener('change', () => { this.dirty = true; });

    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8f99, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(2, 4, 1);
    this.scene.add(sun);

    this.world = new THREE.Group();
    this.world.rotation.x = -Math.PI / 2;  // z-up into y-up
    this.scene.add(this.world);

    const grid = new THREE.GridHelper(10, 100, 0x8a8f99, 0xc9ccd2);  // 10 cm squares
    grid.rotation.x = Math.PI / 2;  // the grid lies in the world's x-y plane
    this.world.add(grid);
    this.world.add(new THREE.AxesHelper(0.15));

    this.trailPositions = new Float32Array(TRAIL_POINTS * 3);
    this.trailCount = 0;
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(this.trailPositions, 3));
    geometry.setDrawRange(0, 0);
    this.trail = new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: 0xd0453a }));
    this.trail.frustumCulled = false;
    this.world.add(this.trail);

    this.robot = null;
    this.followTorso = true;
    this.frames = 0;
  }

  // Parses the URDF text; the robot's links and joints are then this.robot.links / .joints.
  // A URDF without <visual> elements (taugait's has only the collision shapes the simulator
  // uses) is drawn from its <collision> shapes, as RViz does with "Collision Enabled".
  loadUrdf(text) {
    const loader = new URDFLoader();
    loader.parseVisual = true;
    loader.parseCollision = true;
    const robot = loader.parse(text);
    let visuals = 0;
    robot.traverse((o) => { if (o.isURDFVisual) visuals++; });
    this.drawnFrom = visuals > 0 ? 'visual' : 'collision';
    const body = new THREE.MeshStandardMaterial({ color: 0x4f6d8f, roughness: 0.6, metalness: 0.1 });
    const foot = new THREE.MeshStandardMaterial({ color: 0x2b2f36, roughness: 0.8 });
    robot.traverse((o) => {
      if (o.isURDFCollider) o.visible = this.drawnFrom === 'collision';
      if (o.isMesh) o.material = o.geometry.type === 'SphereGeometry' ? foot : body;
    });
    for (const joint of Object.values(robot.joints)) joint.ignoreLimits = true;  // show what was measured
    this.world.add(robot);
    this.robot = robot;
    return robot;
  }

  // For tests and debugging: what is drawn, and from where.
  info() {
    let meshes = 0;
    const box = new THREE.Box3();
    if (this.robot) {
      this.robot.traverse((o) => { if (o.isMesh) meshes++; });
      box.setFromObject(this.robot);
    }
    return { meshes, drawnFrom: this.drawnFrom, robotBox: [box.min.toArray(), box.max.toArray()], camera: this.camera.position.toArray(),
      target: this.controls.target.toArray(), frames: this.frames };
  }

  setJoints(names, positions) {
    if (!this.robot) return;
    for (let i = 0; i < names.length && i < positions.length; i++) {
      const joint = this.robot.joints[names[i]];
      if (joint && positions[i] !== null && joint.setJointValue(positions[i])) this.dirty = true;
    }
  }

  // position [x, y, z] m and orientation [x, y, z, w], both of the URDF's root link in the odom frame.
  setBase(position, orientation) {
    if (!this.robot) return;
    this.robot.position.set(position[0], position[1], position[2]);
    this.robot.quaternion.set(orientation[0], orientation[1], orientation[2], orientation[3]);
    this.addTrailPoint(position);
    this.dirty = true;
  }

  addTrailPoint(p) {
    const n = this.trailCount;
    if (n > 0) {
      const k = ((n - 1) % TRAIL_POINTS) * 3;
      const dx = p[0] - this.trailPositions[k], dy = p[1] - this.trailPositions[k + 1];
      if (dx * dx + dy * dy < 1e-6) return;  // 1 mm apart at least
    }
    if (n >= TRAIL_POINTS) {  // full: keep the newest half
      this.trailPositions.copyWithin(0, (TRAIL_POINTS / 2) * 3);
      this.trailCount = TRAIL_POINTS / 2;
    }
    this.trailPositions.set([p[0], p[1], 0.002], this.trailCount * 3);
    this.trailCount++;
    this.trail.geometry.setDrawRange(0, this.trailCount);
    this.trail.geometry.attributes.position.needsUpdate = true;
  }

  clearTrail() {
    this.trailCount = 0;
    this.trail.geometry.setDrawRange(0, 0);
    this.dirty = true;
  }

  // Draws a frame when something changed since the last one; true when it drew.
  render() {
    const canvas = this.renderer.domElement;
    const w = canvas.clientWidth, h = canvas.clientHeight;
    if (canvas.width !== Math.floor(w * this.renderer.getPixelRatio()) ||
        canvas.height !== Math.floor(h * this.renderer.getPixelRatio())) {
      this.renderer.setSize(w, h, false);
      this.camera.aspect = w / Math.max(h, 1);
      this.camera.updateProjectionMatrix();
      this.dirty = true;
    }
    if (!this.dirty) return false;
    this.dirty = false;
    if (this.robot && this.followTorso) {
      // The camera keeps its offset and follows the torso (world z-up -> scene y-up).
      const p = this.robot.position;
      const target = new THREE.Vector3(p.x, p.z, -p.y);
      const offset = this.camera.position.clone().sub(this.controls.target);
      this.controls.target.copy(target);
      this.camera.position.copy(target).add(offset);
    }
    this.controls.update();
    this.renderer.render(this.scene, this.camera);
    this.frames++;
    return true;
  }
}
