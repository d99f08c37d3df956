"""The report's motion viewer of a spatial model: the beams as tubes and the rigid bodies as small boxes at evenly
spaced outputs, drawn with WebGL by three.js (``vendor/three.bundle.min.js``, copied into the page: nothing is
loaded from elsewhere) from data embedded in the page as JSON, with orbit (drag), zoom (wheel), pan (right drag),
play/pause, a time slider and, on hover, the beam, arc length s [m], the largest stress around the section
σ_max [MPa] and its angle φ at the nearest point.

The data are SI (m, s, Pa, rad); only the page shows MPa and degrees. Each beam is coloured by its largest stress
around the section (``flexmbd.post.extremes``) on the fixed diverging scale ±max|σ_max| of the whole run, the
palette of the planar viewer (``flexmbd.report.viewer``).
"""

from __future__ import annotations

import math
from html import escape
from importlib.resources import files
from typing import TYPE_CHECKING, Any

import numpy as np

from flexmbd.post.extremes import AROUND_EXTREMES, LABEL
from flexmbd.post.stress import largest_stress_angle
from flexmbd.report import figures
from flexmbd.report.viewer import DIGITS, PALETTE, TIME_DIGITS, figure_html, inline_script, rounded

if TYPE_CHECKING:
    from flexmbd.post.results import SimulationResult
    from flexmbd.post.stress import Method

BUNDLE = "three.bundle.min.js"
#: a tube is drawn at least this fraction of the scene's size thick, so that a thin cable is seen; a rigid body's
#: box is this many times that thickness wide
THINNEST_TUBE = 0.006
BOX = 8.0
ANGLE_DIGITS = 4  # of π: about 0.06°


def three_js() -> str:
    """The three.js bundle's text (``vendor/README.md`` says how it is built)."""
    return files("flexmbd.report").joinpath("vendor", BUNDLE).read_text(encoding="utf-8")


def _up(gravity: tuple[float, ...]) -> list[int]:
    """The unit axis against the largest component of gravity (y without gravity): the viewer's up."""
    axis = int(np.argmax(np.abs(gravity))) if any(gravity) else 1
    up = [0, 0, 0]
    up[axis] = -1 if gravity[axis] > 0 else 1
    return up


def viewer3d_data(
    result: SimulationResult, *, frames: int, points_per_element: int, method: Method = "equilibrium"
) -> dict[str, Any]:
    """What the 3D viewer draws, at up to ``frames`` evenly spaced outputs (``figures.evenly_spaced_outputs``): frame
    times ``t`` [s] (``state_t``); per beam its points' arc length ``s`` [m], the drawn tube ``radius`` [m] (its
    section's outer fibre, at least ``THINNEST_TUBE`` of the scene's size) and per frame its points' positions
    ``r`` [x, y, z, x, y, z, …] [m], their largest stress around the section ``sigma`` [Pa] and its angle ``phi``
    [rad]; per rigid body per frame its centre of mass ``r`` [m] and Euler parameters ``p`` (p₀, p₁, p₂, p₃); the
    colour ``scale`` max|σ_max| [Pa], the scene's ``centre`` and ``size`` [m] (its largest extent), the ``up`` axis
    (against gravity) and the ``floor`` [m], the lowest point's coordinate along it (where the grid is drawn), the box
    size ``box`` [m] and the playback rate ``fps``."""
    model, indices = result.model, figures.evenly_spaced_outputs(result, frames)
    times = result.state_t[indices]
    beams = {}
    for beam in model.beams:
        points, r = result.centre_line(beam, points_per_element)
        table = result.stress_along(beam, points_per_element, AROUND_EXTREMES, method=method)
        beams[beam] = (points.arc_length, r[indices], table.stress[indices, :, 0], largest_stress_angle(table)[indices])
    bodies = {body: result.body(body)[indices] for body in model.rigid_bodies}
    every = np.concatenate([r.reshape(-1, 3) for _, r, _, _ in beams.values()] + [q[:, :3] for q in bodies.values()])
    low, high = every.min(axis=0), every.max(axis=0)
    size = float(max(high - low)) or 1.0
    scale = max((float(np.abs(sigma).max()) for _, _, sigma, _ in beams.values()), default=0.0) or 1.0
    thinnest, up = THINNEST_TUBE * size, _up(model.gravity)
    return {
        "t": rounded(times, float(np.abs(times).max()), TIME_DIGITS),
        "fps": round(figures.frame_rate(times), 3),
        "scale": float(f"{scale:.{DIGITS}g}"),
        "palette": PALETTE,
        "centre": rounded((low + high) / 2, size),
        "size": float(f"{size:.{DIGITS}g}"),
        "up": up,
        "floor": float(f"{float((every @ up).min()):.{DIGITS}g}"),
        "box": float(f"{BOX * thinnest:.3g}"),
        "beams": [
            {
                "name": beam,
                "s": rounded(s, float(s.max())),
                "radius": float(f"{max(model.beams[beam].section.fibre_top, thinnest):.3g}"),
                "r": rounded(r.reshape(len(r), -1), size),
                "sigma": rounded(sigma, scale),
                "phi": rounded(phi, math.pi, ANGLE_DIGITS),
            }
            for beam, (s, r, sigma, phi) in beams.items()
        ],
        "bodies": [
            {"name": body, "r": rounded(q[:, :3], size), "p": rounded(q[:, 3:], 1.0)} for body, q in bodies.items()
        ],
    }


STYLE = """
#viewer3d { display: block; width: 100%; max-width: 640px; height: 420px; border: 1px solid #ddd; background: #fff;
            touch-action: none; }
"""

# The scene: beams as tubes of SIDES faces round their centre lines (their rings turned along the line by parallel
# transport), coloured per vertex by σ_max and lit by an ambient light and one from the camera whose sum is 1 (a
# face towards the camera has the palette's colour, its flanks are darker, so a tube at low stress shows on the white
# background); rigid bodies as boxes turned by their Euler parameters; a grid normal to the up axis at the floor,
# axes (x red, y green, z blue) at the origin, a camera orbiting the scene's centre. The hover readout is the nearest
# point of the tube the pointer is over. ``canvas.scene`` keeps the three.js objects for scripts that inspect the
# drawing.
SCRIPT = """
  const canvas = document.getElementById('viewer3d'), slider = document.getElementById('viewer-slider');
  const time = document.getElementById('viewer-time'), readout = document.getElementById('viewer-readout');
  const shown = (v, digits) => String(Number(v.toPrecision(digits))), SIDES = 10;
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({canvas, antialias: true, preserveDrawingBuffer: true});
  } catch (error) {
    readout.textContent = 'This browser gives the page no WebGL; figures/motion.gif beside it shows the motion.';
    return;
  }
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setSize(canvas.clientWidth, canvas.clientHeight, false);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color('#ffffff');
  const up = new THREE.Vector3(...data.up), centre = new THREE.Vector3(...data.centre);
  const camera = new THREE.PerspectiveCamera(35, canvas.clientWidth / canvas.clientHeight, data.size / 1e3,
                                             data.size * 1e3);
  camera.up.copy(up);
  const side = Math.abs(up.x) > 0.5 ? new THREE.Vector3(0, 1, 0) : new THREE.Vector3(1, 0, 0);
  const across = new THREE.Vector3().crossVectors(up, side);
  camera.position.copy(centre).addScaledVector(side, data.size).addScaledVector(across, data.size)
    .addScaledVector(up, 0.7 * data.size);
  const controls = new THREE.OrbitControls(camera, canvas);
  controls.target.copy(centre);
  controls.update();
  const grid = new THREE.GridHelper(2 * data.size, 20, '#bbbbbb', '#e4e4e4');
  grid.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), up);
  grid.position.copy(centre).addScaledVector(up, data.floor - up.dot(centre));
  const light = new THREE.DirectionalLight('#ffffff', 0.55);
  camera.add(light);
  scene.add(grid, new THREE.AxesHelper(0.3 * data.size), new THREE.AmbientLight('#ffffff', 0.45), camera);
  const tubes = data.beams.map(beam => {
    const n = beam.s.length, geometry = new THREE.BufferGeometry(), index = [];
    for (let j = 0; j + 1 < n; j++) {
      for (let k = 0; k < SIDES; k++) {
        const a = j * SIDES + k, b = j * SIDES + (k + 1) % SIDES;
        index.push(a, b, a + SIDES, b, b + SIDES, a + SIDES);
      }
    }
    geometry.setIndex(index);
    geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * SIDES * n), 3));
    geometry.setAttribute('color', new THREE.BufferAttribute(new Float32Array(3 * SIDES * n), 3));
    const mesh = new THREE.Mesh(geometry, new THREE.MeshLambertMaterial({vertexColors: true}));
    mesh.userData = {beam};
    scene.add(mesh);
    return mesh;
  });
  const boxes = data.bodies.map(body => {
    const box = new THREE.Mesh(new THREE.BoxGeometry(data.box, data.box, data.box),
                               new THREE.MeshLambertMaterial({color: '#555555'}));
    box.userData = {body};
    scene.add(box);
    return box;
  });
  const marker = new THREE.Mesh(new THREE.SphereGeometry(1, 16, 8), new THREE.MeshBasicMaterial({color: '#000000'}));
  marker.visible = false;
  scene.add(marker);
  const colour = new THREE.Color();
  function tube(mesh, k) {
    const {beam} = mesh.userData, r = beam.r[k], n = beam.s.length;
    const position = mesh.geometry.attributes.position, paint = mesh.geometry.attributes.color;
    const point = j => new THREE.Vector3(r[3 * j], r[3 * j + 1], r[3 * j + 2]);
    let normal = null;
    for (let j = 0; j < n; j++) {
      const tangent = point(Math.min(j + 1, n - 1)).sub(point(Math.max(j - 1, 0))).normalize();
      if (normal === null) {  // any normal to start with, then carried along without twist
        normal = new THREE.Vector3().crossVectors(tangent, Math.abs(tangent.x) < 0.9 ? new THREE.Vector3(1, 0, 0)
                                                                                     : new THREE.Vector3(0, 1, 0));
      }
      normal.addScaledVector(tangent, -normal.dot(tangent)).normalize();
      const binormal = new THREE.Vector3().crossVectors(tangent, normal), p = point(j);
      colour.setRGB(...rgb(beam.sigma[k][j]).map(v => v / 255), THREE.SRGBColorSpace);
      for (let m = 0; m < SIDES; m++) {
        const a = 2 * Math.PI * m / SIDES;
        const v = p.clone().addScaledVector(normal, beam.radius * Math.cos(a))
          .addScaledVector(binormal, beam.radius * Math.sin(a));
        position.setXYZ(j * SIDES + m, v.x, v.y, v.z);
        paint.setXYZ(j * SIDES + m, colour.r, colour.g, colour.b);
      }
    }
    position.needsUpdate = paint.needsUpdate = true;
    mesh.geometry.computeBoundingSphere();
  }
  const raycaster = new THREE.Raycaster(), pointer = new THREE.Vector2();
  let frame = 0, over = false;
  function hover() {
    const hit = over ? (raycaster.setFromCamera(pointer, camera), raycaster.intersectObjects(tubes)[0]) : undefined;
    marker.visible = Boolean(hit);
    if (!hit) {
      readout.textContent = 'Hover over a beam for the stress at a point; drag to turn, wheel to zoom.';
      return;
    }
    const {beam} = hit.object.userData, r = beam.r[frame], segment = Math.floor(hit.faceIndex / (2 * SIDES));
    const distance = j => hit.point.distanceTo(new THREE.Vector3(r[3 * j], r[3 * j + 1], r[3 * j + 2]));
    const j = distance(segment) <= distance(segment + 1) ? segment : segment + 1;
    marker.position.set(r[3 * j], r[3 * j + 1], r[3 * j + 2]);
    marker.scale.setScalar(1.6 * beam.radius);
    const phi = ((beam.phi[frame][j] * 180 / Math.PI) % 360 + 360) % 360;
    readout.textContent = `${beam.name}: s = ${shown(beam.s[j], 6)} m, ` +
      `σ_max = ${shown(beam.sigma[frame][j] * 1e-6, 4)} MPa at φ = ${phi.toFixed(0)}°`;
  }
  function render() {
    hover();
    renderer.render(scene, camera);
  }
  function show(k) {
    frame = k;
    slider.value = k;
    time.textContent = `t = ${shown(data.t[k], 6)} s`;
    tubes.forEach(mesh => tube(mesh, k));
    boxes.forEach(box => {
      const {r, p} = box.userData.body;
      box.position.set(...r[k]);
      box.quaternion.set(p[k][1], p[k][2], p[k][3], p[k][0]);
    });
    render();
  }
  controls.addEventListener('change', render);
  canvas.addEventListener('pointermove', event => {
    const box = canvas.getBoundingClientRect();
    pointer.set((event.clientX - box.left) / box.width * 2 - 1, 1 - (event.clientY - box.top) / box.height * 2);
    over = true;
    render();
  });
  canvas.addEventListener('pointerleave', () => { over = false; render(); });
  canvas.scene = {scene, camera, controls, tubes, boxes, sides: SIDES};
  playback(show);
  show(0);
"""


def viewer3d_figure(data: dict[str, Any], *, heading: str, caption: str) -> str:
    """The 3D viewer as a figure of the page: controls, canvas, colour bar, readout, data, three.js and script."""
    drawing = f'<canvas id="viewer3d" role="img" aria-label="{escape(heading)}"></canvas>\n'
    scripts = f"<script>\n{three_js()}\n</script>\n{inline_script(SCRIPT)}"
    return figure_html(data, drawing, LABEL[3], heading=heading, caption=caption, scripts=scripts)
