/* echoagent 3D avatar: three.js + three-vrm (the EchoThree bundle), shared by replay.html,
 * the live viewer and `echoagent render`. No network: models arrive as bytes.
 *
 *   const stage = new EchoAvatarStage(canvas, skeleton);   // skeleton: the stream's hello
 *   await stage.loadModel(bytes, "default.vrm");            // VRM 1.0 / 0.x or Mixamo GLB
 *   stage.setFrame(root, rotations, face);                  // rotations: (J*4) x, y, z, w
 *   stage.render(dt);
 *
 * Retargeting. Our skeleton's rest pose is a T-pose with identity local rotations, Y up,
 * facing +Z (the hello message's `offsets`). A target rig has its own rest pose: for a
 * VRM the normalized humanoid bones (identity rest, T-pose, but its own bone directions),
 * for a Mixamo rig the raw bones (any rest rotation, often an A-pose). For each target bone
 * b, R_b turns the target's rest bone direction onto ours, B_b is its rest world rotation,
 * and with Q_b our world rotation of the frame the target's world rotation is
 * Q_b * R_b * B_b: every bone then points where ours points. Local rotations follow from
 * the parents' world rotations, top down. VRM 0.x models face -Z in their humanoid
 * space (three-vrm turns the scene): our rotations are conjugated by a half-turn about Y.
 */
"use strict";

(function () {
  const T = window.EchoThree.THREE;

  // For a joint with several children, the child its bone points to.
  const PRIMARY_CHILD = {
    hips: "spine", upperChest: "neck",
    leftHand: "leftMiddleProximal", rightHand: "rightMiddleProximal",
  };
  const FINGER = /(Thumb|Index|Middle|Ring|Little)/;
  const REQUIRED = ["hips", "spine", "head", "leftUpperArm", "leftLowerArm", "leftHand",
    "rightUpperArm", "rightLowerArm", "rightHand", "leftUpperLeg", "leftLowerLeg",
    "rightUpperLeg", "rightLowerLeg"];

  // Mixamo bone names (after the `mixamorig:` prefix) for our joints.
  const MIXAMO = {
    hips: "Hips", spine: "Spine", chest: "Spine1", upperChest: "Spine2", neck: "Neck", head: "Head",
    leftShoulder: "LeftShoulder", leftUpperArm: "LeftArm", leftLowerArm: "LeftForeArm", leftHand: "LeftHand",
    rightShoulder: "RightShoulder", rightUpperArm: "RightArm", rightLowerArm: "RightForeArm", rightHand: "RightHand",
    leftUpperLeg: "LeftUpLeg", leftLowerLeg: "LeftLeg", leftFoot: "LeftFoot", leftToes: "LeftToeBase",
    rightUpperLeg: "RightUpLeg", rightLowerLeg: "RightLeg", rightFoot: "RightFoot", rightToes: "RightToeBase",
  };
  const MIXAMO_FINGER = { Thumb: "HandThumb", Index: "HandIndex", Middle: "HandMiddle", Ring: "HandRing", Little: "HandPinky" };
  const MIXAMO_SEGMENT = { Metacarpal: 1, Proximal: 1, Intermediate: 2, Distal: 3 };
  const MIXAMO_THUMB_SEGMENT = { Metacarpal: 1, Proximal: 2, Distal: 3 };
  function mixamoName(joint) {
    if (MIXAMO[joint]) return MIXAMO[joint];
    const m = /^(left|right)(Thumb|Index|Middle|Ring|Little)(Metacarpal|Proximal|Intermediate|Distal)$/.exec(joint);
    if (!m) return null;
    const seg = m[2] === "Thumb" ? MIXAMO_THUMB_SEGMENT[m[3]] : MIXAMO_SEGMENT[m[3]];
    if (!seg || (m[2] !== "Thumb" && m[3] === "Metacarpal")) return null;
    return (m[1] === "left" ? "Left" : "Right") + MIXAMO_FINGER[m[2]] + seg;
  }

  // ARKit weights -> VRM preset expressions, for models without ARKit-named expressions.
  // Each preset is a clamped linear mix of ARKit weights (by name).
  const PRESET_MIX = {
    aa: { jawOpen: 1.0, mouthFunnel: -0.5, mouthPucker: -0.5 },
    ih: { mouthStretchLeft: 0.5, mouthStretchRight: 0.5, mouthUpperUpLeft: 0.25, mouthUpperUpRight: 0.25 },
    ou: { mouthPucker: 1.0 },
    ee: { mouthSmileLeft: 0.4, mouthSmileRight: 0.4, mouthStretchLeft: 0.3, mouthStretchRight: 0.3 },
    oh: { mouthFunnel: 1.0 },
    blinkLeft: { eyeBlinkLeft: 1.0 },
    blinkRight: { eyeBlinkRight: 1.0 },
    happy: { mouthSmileLeft: 0.5, mouthSmileRight: 0.5 },
    angry: { browDownLeft: 0.5, browDownRight: 0.5 },
    sad: { mouthFrownLeft: 0.35, mouthFrownRight: 0.35, browInnerUp: 0.3 },
    relaxed: { cheekSquintLeft: 0.5, cheekSquintRight: 0.5 },
    surprised: { eyeWideLeft: 0.35, eyeWideRight: 0.35, browOuterUpLeft: 0.15, browOuterUpRight: 0.15 },
  };
  const MOUTH_PRESETS = ["aa", "ih", "ou", "ee", "oh"];

  function lower(s) { return String(s).toLowerCase(); }

  class EchoAvatarStage {
    constructor(canvas, skeleton, options) {
      options = options || {};
      this.canvas = canvas;
      this.names = skeleton.names;
      this.parents = skeleton.parents;
      this.offsets = skeleton.offsets;          // J*3, metres, in the parent's rest frame
      this.blendshapes = skeleton.blendshapes;  // the 52 ARKit names, in stream order
      this.hipsHeight = skeleton.hips_height || 0.95;
      this.index = {};
      this.names.forEach((n, i) => { this.index[n] = i; });
      this.children = this.names.map(() => []);
      this.parents.forEach((p, j) => { if (p >= 0) this.children[p].push(j); });
      this.restDir = this._ourRestDirections();
      this.world = new Float32Array(this.names.length * 4);  // per frame: our world rotations
      this.root = new Float32Array([0, this.hipsHeight, 0]);
      this.rotations = null;
      this.face = null;
      this.model = null;       // {kind, name, object, vrm, bones, ...}
      this.messages = [];      // what the page shows about the model
      this.onMessage = options.onMessage || (() => {});

      // Antialiasing (MSAA) nearly halves the frame rate of a software renderer
      // (SwiftShader, llvmpipe): by default it is on only where a GPU draws.
      this.software = softwareRenderer();
      const antialias = options.antialias === undefined || options.antialias === null
        ? !this.software : !!options.antialias;
      this.renderer = new T.WebGLRenderer({ canvas, antialias, preserveDrawingBuffer: true });
      this.renderer.setPixelRatio(1);
      this.renderer.outputColorSpace = T.SRGBColorSpace;
      this.scene = new T.Scene();
      this.scene.background = new T.Color(0x1b1f25);
      this.camera = new T.PerspectiveCamera(28, 1, 0.05, 60);
      this._lights();
      this.yaw = 0.35; this.pitch = 0.06; this.distance = 5.2;
      this.target = new T.Vector3(0, 1.0, 0);
      this.follow = true;
      this._controls();
      this._q = [new T.Quaternion(), new T.Quaternion(), new T.Quaternion()];
      this._v = [new T.Vector3(), new T.Vector3()];
    }

    _lights() {
      const hemi = new T.HemisphereLight(0xf2f4ff, 0x3a3f47, 1.6);
      const key = new T.DirectionalLight(0xffffff, 2.2);
      key.position.set(1.6, 3.2, 2.6);
      const rim = new T.DirectionalLight(0xbfd4ff, 1.0);
      rim.position.set(-2.0, 2.4, -2.2);
      const floor = new T.Mesh(new T.CircleGeometry(2.5, 64), new T.MeshStandardMaterial({ color: 0x2c323b, roughness: 0.95 }));
      floor.rotation.x = -Math.PI / 2;
      const grid = new T.GridHelper(5, 10, 0x46505c, 0x353c46);
      grid.position.y = 0.002;
      this.scene.add(hemi, key, rim, floor, grid);
    }

    _controls() {
      let dragging = false, lastX = 0, lastY = 0;
      const c = this.canvas;
      c.addEventListener("pointerdown", (e) => { dragging = true; lastX = e.clientX; lastY = e.clientY; });
      window.addEventListener("pointerup", () => { dragging = false; });
      c.addEventListener("pointermove", (e) => {
        if (!dragging) return;
        this.yaw -= (e.clientX - lastX) * 0.01;
        this.pitch = Math.max(-0.6, Math.min(1.3, this.pitch + (e.clientY - lastY) * 0.01));
        lastX = e.clientX; lastY = e.clientY;
      });
      c.addEventListener("wheel", (e) => {
        e.preventDefault();
        this.distance = Math.max(1.0, Math.min(14, this.distance * Math.exp(e.deltaY * 0.001)));
      }, { passive: false });
    }

    resize(width, height) {
      this.renderer.setSize(width, height, false);
      this.camera.aspect = width / height;
      this.camera.updateProjectionMatrix();
    }

    // -- our skeleton ------------------------------------------------------------------
    _primaryChild(j) {
      const kids = this.children[j];
      if (!kids.length) return -1;
      const want = PRIMARY_CHILD[this.names[j]];
      const k = want !== undefined ? this.index[want] : undefined;
      return k !== undefined && kids.includes(k) ? k : kids[0];
    }

    _ourRestDirections() {
      // Rest local rotations are identity, so a child's offset is its rest world direction.
      return this.names.map((_, j) => {
        const c = this._primaryChild(j);
        if (c < 0) return null;
        const o = this.offsets;
        const v = new T.Vector3(o[c * 3], o[c * 3 + 1], o[c * 3 + 2]);
        return v.lengthSq() > 1e-12 ? v.normalize() : null;
      });
    }

    // rotations: Float32Array (J*4), local, x y z w; root: (3) metres; face: (52)
    setFrame(root, rotations, face) {
      this.root = root;
      this.rotations = rotations;
      this.face = face;
    }

    _ourWorldRotations() {
      const r = this.rotations, w = this.world, J = this.names.length;
      const a = this._q[0], b = this._q[1];
      for (let j = 0; j < J; j++) {
        b.set(r[j * 4], r[j * 4 + 1], r[j * 4 + 2], r[j * 4 + 3]);
        const p = this.parents[j];
        if (p >= 0) { a.set(w[p * 4], w[p * 4 + 1], w[p * 4 + 2], w[p * 4 + 3]); b.premultiply(a); }
        b.normalize();
        w[j * 4] = b.x; w[j * 4 + 1] = b.y; w[j * 4 + 2] = b.z; w[j * 4 + 3] = b.w;
      }
    }

    // -- models --------------------------------------------------------------------------
    // Loads a model from bytes. On failure the current model stays and the error is thrown.
    async loadModel(bytes, name) {
      const loader = new window.EchoThree.GLTFLoader();
      loader.register((parser) => new window.EchoThree.VRMLoaderPlugin(parser));
      let gltf;
      try {
        gltf = await loader.parseAsync(bytes, "");
      } catch (err) {
        const why = err && err.message ? err.message : String(err);
        // three-vrm refuses a VRM whose humanoid lacks required bones while parsing it
        const lacks = /humanoid bones are required but not exist: (.*)$/.exec(why);
        if (lacks) {
          const names = lacks[1].split(/,\s*/);
          throw new Error(names.includes("hips") && names.includes("head")
            ? `${name}: the VRM maps no humanoid bones (hips, head, arms and legs are needed)`
            : `${name}: the VRM lacks required humanoid bones: ${lacks[1]}`);
        }
        throw new Error(`${name}: not a readable glTF/VRM file (${why})`);
      }
      const notes = [];
      const model = gltf.userData.vrm ? this._vrmModel(gltf.userData.vrm, name, notes)
        : this._mixamoModel(gltf, name, notes);
      if (this.model) this.scene.remove(this.model.object);
      this.scene.add(model.object);
      this.model = model;
      this.messages = notes;
      for (const n of notes) this.onMessage(n);
      return model;
    }

    _vrmModel(vrm, name, notes) {
      const EchoThree = window.EchoThree;
      const humanoid = vrm.humanoid;
      if (!humanoid) throw new Error(`${name}: the VRM has no humanoid bones`);
      const missing = REQUIRED.filter((b) => !humanoid.getRawBoneNode(b));
      if (missing.length) throw new Error(`${name}: the VRM lacks required humanoid bones: ${missing.join(", ")}`);
      const vrm0 = vrm.meta && vrm.meta.metaVersion === "0";
      EchoThree.VRMUtils.rotateVRM0(vrm);
      vrm.scene.traverse((o) => { o.frustumCulled = false; });
      const space = humanoid.normalizedHumanBonesRoot;
      const bones = {};
      for (const joint of this.names) {
        const node = humanoid.getNormalizedBoneNode(joint);
        if (node) bones[joint] = node;
      }
      const model = { kind: vrm0 ? "vrm0" : "vrm1", name, object: vrm.scene, vrm, space, flip: vrm0 };
      this._setupRetarget(model, bones, notes);
      this._setupVrmFace(model, notes);
      return model;
    }

    _mixamoModel(gltf, name, notes) {
      const byName = {};
      gltf.scene.traverse((o) => {
        const m = /^mixamorig\d*[:_]?(.+)$/.exec(o.name || "");
        if (m) byName[m[1]] = o;
      });
      if (!byName.Hips) {
        throw new Error(`${name}: no humanoid bones (neither a VRM humanoid nor mixamorig:* bones)`);
      }
      const bones = {};
      for (const joint of this.names) {
        const n = mixamoName(joint);
        if (n && byName[n]) bones[joint] = byName[n];
      }
      const missing = REQUIRED.filter((b) => !bones[b] && b !== "spine");
      if (missing.length) throw new Error(`${name}: the Mixamo rig lacks bones for: ${missing.join(", ")}`);
      gltf.scene.traverse((o) => { o.frustumCulled = false; });
      const model = { kind: "mixamo", name, object: gltf.scene, vrm: null, space: gltf.scene, flip: false };
      this._setupRetarget(model, bones, notes);
      this._setupMorphFace(model, gltf.scene, notes);
      return model;
    }

    // Rest-pose data of a target rig, measured in the model's humanoid space (`space`).
    _setupRetarget(model, bones, notes) {
      const space = model.space;
      model.object.updateMatrixWorld(true);
      const spaceInv = new T.Matrix4().copy(space.matrixWorld).invert();
      const spaceRot = new T.Quaternion();
      space.getWorldQuaternion(spaceRot);
      const spaceRotInv = spaceRot.clone().invert();
      const restPos = {}, restRot = {};
      for (const joint in bones) {
        restPos[joint] = bones[joint].getWorldPosition(new T.Vector3()).applyMatrix4(spaceInv);
        restRot[joint] = bones[joint].getWorldQuaternion(new T.Quaternion()).premultiply(spaceRotInv);
      }
      // Joints in our order (parents first), with their alignment rotation R.
      const order = [];
      for (let j = 0; j < this.names.length; j++) {
        const joint = this.names[j];
        const node = bones[joint];
        if (!node) continue;
        let c = this._primaryChild(j);
        while (c >= 0 && !bones[this.names[c]]) c = this._primaryChild(c);  // skip missing joints
        const align = new T.Quaternion();
        const ours = this.restDir[j];
        if (c >= 0 && ours) {
          const theirs = restPos[this.names[c]].clone().sub(restPos[joint]);
          if (theirs.lengthSq() > 1e-12) {
            const d = ours.clone();
            if (model.flip) { d.x = -d.x; d.z = -d.z; }
            align.setFromUnitVectors(theirs.normalize(), d);
          }
        }
        order.push({ j, node, align, rest: restRot[joint], restLocal: node.quaternion.clone(),
          parentInSpace: node.parent });
      }
      model.order = order;
      model.spaceRotInv = spaceRotInv;
      model.hipsRest = restPos.hips.clone();
      model.hipsScale = restPos.hips.y / this.hipsHeight;
      const fingers = this.names.filter((n) => FINGER.test(n));
      const missingFingers = fingers.filter((n) => !bones[n]);
      if (missingFingers.length === fingers.length) notes.push(`${model.name}: the model has no finger bones; its hands stay at rest`);
      else if (missingFingers.length) notes.push(`${model.name}: ${missingFingers.length} finger bones missing (${missingFingers.slice(0, 3).join(", ")}…); those stay at rest`);
      model.boneCount = order.length;
    }

    _applyPose(model) {
      if (!this.rotations) return;
      this._ourWorldRotations();
      const w = this.world, q = this._q[0], parentRot = this._q[1], tmp = this._q[2];
      for (const b of model.order) {
        const j = b.j;
        q.set(w[j * 4], w[j * 4 + 1], w[j * 4 + 2], w[j * 4 + 3]);
        if (model.flip) { q.x = -q.x; q.z = -q.z; }
        q.multiply(b.align).multiply(b.rest);  // target world rotation, in humanoid space
        b.node.parent.updateWorldMatrix(true, false);
        b.node.parent.getWorldQuaternion(parentRot).premultiply(model.spaceRotInv);
        tmp.copy(parentRot).invert().multiply(q);
        b.node.quaternion.copy(tmp);
      }
      // hips translation, scaled by the ratio of hips heights
      const hips = model.order[0];
      if (hips && this.names[hips.j] === "hips") {
        const r = this.root, s = model.hipsScale;
        const d = this._v[0].set(r[0], r[1] - this.hipsHeight, r[2]).multiplyScalar(s);
        if (model.flip) { d.x = -d.x; d.z = -d.z; }
        const p = this._v[1].copy(model.hipsRest).add(d);
        model.space.localToWorld(p);
        hips.node.parent.worldToLocal(p);
        hips.node.position.copy(p);
      }
    }

    // -- faces -----------------------------------------------------------------------------
    _setupVrmFace(model, notes) {
      const em = model.vrm.expressionManager;
      const names = em ? em.expressions.map((e) => e.expressionName) : [];
      const byLower = {};
      for (const n of names) byLower[lower(n)] = n;
      // "perfect sync": ARKit-named custom expressions
      const arkit = this.blendshapes.map((b) => byLower[lower(b)] || null);
      const arkitCount = arkit.filter(Boolean).length;
      model.face = { kind: "none", arkit, presets: [] };
      if (arkitCount >= 26) {
        model.face.kind = "arkit";
        if (arkitCount < this.blendshapes.length) notes.push(`${model.name}: ${this.blendshapes.length - arkitCount} ARKit expressions missing; those stay neutral`);
        return;
      }
      const presets = Object.keys(PRESET_MIX).filter((p) => byLower[lower(p)]);
      if (!presets.includes("blinkLeft") && byLower.blink) presets.push("blink");
      model.face.kind = presets.length ? "presets" : "none";
      model.face.presets = presets;
      const idx = {};
      this.blendshapes.forEach((b, i) => { idx[b] = i; });
      model.face.mix = presets.map((p) => {
        const mix = PRESET_MIX[p] || { eyeBlinkLeft: 0.5, eyeBlinkRight: 0.5 };
        return { name: byLower[lower(p)], terms: Object.keys(mix).filter((k) => idx[k] !== undefined).map((k) => [idx[k], mix[k]]) };
      });
      if (!MOUTH_PRESETS.some((p) => presets.includes(p))) notes.push(`${model.name}: no mouth expressions (aa/ih/ou/ee/oh or ARKit); no lip-sync on this model`);
      if (!presets.length) notes.push(`${model.name}: the model has no expressions; the face stays neutral`);
    }

    _setupMorphFace(model, scene, notes) {
      const targets = [];  // [mesh, morph index, ARKit index]
      const wanted = {};
      this.blendshapes.forEach((b, i) => { wanted[lower(b)] = i; });
      const hit = new Set();
      scene.traverse((o) => {
        if (!o.isMesh || !o.morphTargetDictionary) return;
        for (const key in o.morphTargetDictionary) {
          const k = wanted[lower(key.replace(/^.*[.:]/, ""))];
          if (k !== undefined) { targets.push([o, o.morphTargetDictionary[key], k]); hit.add(k); }
        }
      });
      model.face = { kind: targets.length ? "morphs" : "none", targets };
      if (!targets.length) notes.push(`${model.name}: no ARKit morph targets; the face stays neutral`);
      else if (!hit.has(this.blendshapes.indexOf("jawOpen"))) notes.push(`${model.name}: no jawOpen morph target; lip-sync is partial`);
    }

    _applyFace(model) {
      const f = this.face, face = model.face;
      if (!f || !face) return;
      if (face.kind === "arkit") {
        const em = model.vrm.expressionManager;
        face.arkit.forEach((n, i) => { if (n) em.setValue(n, f[i]); });
      } else if (face.kind === "presets") {
        const em = model.vrm.expressionManager;
        for (const m of face.mix) {
          let v = 0;
          for (const [i, wgt] of m.terms) v += f[i] * wgt;
          em.setValue(m.name, Math.max(0, Math.min(1, v)));
        }
      } else if (face.kind === "morphs") {
        for (const [mesh, k, i] of face.targets) mesh.morphTargetInfluences[k] = f[i];
      }
    }

    // -- frame -------------------------------------------------------------------------------
    render(dt) {
      const model = this.model;
      if (model && this.rotations) {
        this._applyPose(model);
        this._applyFace(model);
        if (model.vrm) model.vrm.update(dt || 0);
      }
      if (this.follow && this.root) {
        const s = model ? model.hipsScale || 1 : 1;
        this.target.set(this.root[0] * s, 1.0 * s, this.root[2] * s);
      }
      const cp = Math.cos(this.pitch), sp = Math.sin(this.pitch);
      this.camera.position.set(
        this.target.x + this.distance * cp * Math.sin(this.yaw),
        this.target.y + this.distance * sp,
        this.target.z + this.distance * cp * Math.cos(this.yaw));
      this.camera.lookAt(this.target);
      this.renderer.render(this.scene, this.camera);
    }

    // A VRM Animation (.vrma, e.g. `echoagent export --format vrma`) on the current VRM,
    // through three-vrm-animation: {duration, seek(t)}. While it is used, do not call
    // render() with stream frames (those pose the same bones).
    async loadAnimation(bytes, name) {
      const E = window.EchoThree;
      const vrm = this.model && this.model.vrm;
      if (!vrm) throw new Error(`${name}: a VRM Animation needs a VRM model (this one is ${this.model ? this.model.kind : "not loaded"})`);
      const loader = new E.GLTFLoader();
      loader.register((parser) => new E.VRMAnimationLoaderPlugin(parser));
      let gltf;
      try {
        gltf = await loader.parseAsync(bytes, "");
      } catch (err) {
        throw new Error(`${name}: not a readable glTF file (${err && err.message ? err.message : err})`);
      }
      const anims = gltf.userData.vrmAnimations;
      if (!anims || !anims.length) throw new Error(`${name}: no VRMC_vrm_animation in it`);
      const clip = E.createVRMAnimationClip(anims[0], vrm);
      const mixer = new T.AnimationMixer(vrm.scene);
      mixer.clipAction(clip).play();
      return {
        duration: clip.duration, tracks: clip.tracks.length,
        seek: (t) => { mixer.setTime(t); vrm.update(0); this.renderer.render(this.scene, this.camera); },
      };
    }

    // For tests and tools: world positions of the rendered model's bones (scene graph).
    boneWorldPositions(joints) {
      const out = {};
      if (!this.model) return out;
      this.model.object.updateMatrixWorld(true);
      for (const b of this.model.order) {
        const n = this.names[b.j];
        if (!joints || joints.includes(n)) {
          const raw = this.model.vrm ? this.model.vrm.humanoid.getRawBoneNode(n) : b.node;
          const p = (raw || b.node).getWorldPosition(new T.Vector3());
          out[n] = [p.x, p.y, p.z];
        }
      }
      return out;
    }

    // For tests: where a bone of the rendered model is on the canvas, in pixels.
    screenPosition(joint) {
      const p = this.boneWorldPositions([joint])[joint];
      if (!p) return null;
      const v = new T.Vector3(p[0], p[1], p[2]).project(this.camera);
      const c = this.renderer.domElement;
      return [(v.x + 1) / 2 * c.width, (1 - v.y) / 2 * c.height];
    }

    // For tests: the morph target weights the GPU gets, per morph target name (summed
    // over meshes; unnamed targets as "#index").
    morphInfluences() {
      const out = {};
      if (!this.model) return out;
      this.model.object.traverse((o) => {
        if (!o.isMesh || !o.morphTargetInfluences) return;
        const names = [];
        for (const k in o.morphTargetDictionary || {}) names[o.morphTargetDictionary[k]] = k;
        o.morphTargetInfluences.forEach((v, i) => {
          const k = names[i] || "#" + i;
          out[k] = (out[k] || 0) + v;
        });
      });
      return out;
    }

    // For tests: the morph target weights the GPU gets, summed per mesh.
    morphWeights() {
      const out = [];
      if (!this.model) return out;
      this.model.object.traverse((o) => {
        if (o.isMesh && o.morphTargetInfluences) out.push(o.morphTargetInfluences.reduce((a, b) => a + b, 0));
      });
      return out;
    }
  }

  // Whether WebGL runs on the CPU here (the renderer string of a throwaway context).
  let software = null;
  function softwareRenderer() {
    if (software !== null) return software;
    software = false;
    try {
      const gl = document.createElement("canvas").getContext("webgl2") || document.createElement("canvas").getContext("webgl");
      if (gl) {
        const info = gl.getExtension("WEBGL_debug_renderer_info");
        const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
        software = /swiftshader|llvmpipe|softpipe|software/i.test(name);
        const lose = gl.getExtension("WEBGL_lose_context");
        if (lose) lose.loseContext();
      }
    } catch (e) { /* no WebGL: the renderer will say so */ }
    return software;
  }

  function decodeBase64(b64) {
    const bin = atob(b64);
    const bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
    return bytes.buffer;
  }

  // The stage's skeleton from a renderer-stream hello message.
  function skeletonOf(hello) {
    const sk = hello.skeleton;
    return { names: sk.joints, parents: sk.parents, offsets: new Float32Array(sk.offsets.flat()),
      blendshapes: hello.blendshapes, hips_height: sk.rest_root[1] };
  }

  // Per joint, normalised lerp of quaternions (x y z w) a[ia..] and a[ib..] into out.
  function nlerp(a, ia, ib, t, out, joints) {
    for (let j = 0; j < joints; j++) {
      const p = ia + j * 4, q = ib + j * 4;
      const dot = a[p] * a[q] + a[p + 1] * a[q + 1] + a[p + 2] * a[q + 2] + a[p + 3] * a[q + 3];
      const s = dot < 0 ? -t : t;  // take the short way round
      let x = a[p] * (1 - t) + a[q] * s, y = a[p + 1] * (1 - t) + a[q + 1] * s;
      let z = a[p + 2] * (1 - t) + a[q + 2] * s, w = a[p + 3] * (1 - t) + a[q + 3] * s;
      const n = Math.hypot(x, y, z, w) || 1;
      out[j * 4] = x / n; out[j * 4 + 1] = y / n; out[j * 4 + 2] = z / n; out[j * 4 + 3] = w / n;
    }
  }

  // One renderer-stream packet (docs/avatar-stream.md): a binary frame (ArrayBuffer) or a
  // parsed JSON packet -> {seq, pts, frames, root, rot (x y z w), face, audio, events}.
  function decodePacket(msg, hello) {
    const J = hello.skeleton.joints.length, B = hello.blendshapes.length;
    if (!(msg instanceof ArrayBuffer)) {
      const pcm = new Int16Array(decodeBase64(msg.audio));
      return { seq: msg.seq, pts: msg.pts, frames: msg.frames, events: msg.events,
        root: new Float32Array(msg.root.flat()), rot: new Float32Array(msg.rot.flat(2)),
        face: new Float32Array(msg.face.flat()), audio: pcm };
    }
    const dv = new DataView(msg);
    const n = dv.getUint32(0, true);
    const h = JSON.parse(new TextDecoder().decode(new Uint8Array(msg, 4, n)));
    if (h.joints !== J) throw new Error(`packet ${h.seq} has ${h.joints} joints, the hello said ${J}`);
    let at = 4 + n; at += (4 - (at % 4)) % 4;
    const F = h.frames;
    const root = new Float32Array(msg.slice(at, at + F * 12)); at += F * 12;
    const qi = new Int16Array(msg, at, F * J * 4); at += F * J * 8;
    const fi = new Uint16Array(msg, at, F * B); at += F * B * 2;
    const audio = new Int16Array(msg, at, h.samples);
    const rot = new Float32Array(qi.length), face = new Float32Array(fi.length);
    for (let i = 0; i < qi.length; i++) rot[i] = qi[i] / 32767;
    for (let i = 0; i < fi.length; i++) face[i] = fi[i] / 65535;
    return { seq: h.seq, pts: h.pts, frames: F, events: h.events, root, rot, face, audio };
  }

  window.EchoAvatarStage = EchoAvatarStage;
  window.echoDecodePacket = decodePacket;
  window.echoSkeletonOf = skeletonOf;
  window.echoNlerp = nlerp;
  window.echoDecodeBase64 = decodeBase64;
  window.echoDecodeF32 = (b64) => new Float32Array(decodeBase64(b64));
})();
