"""The report's motion viewer: the beams and rigid bodies at evenly spaced outputs, drawn as SVG by a short inline
script from data embedded in the page as JSON (nothing loaded from elsewhere), with play/pause, a time slider and,
on hover, the beam, arc length s [m] and top-fibre stress σ_top [MPa] at the nearest point.

The data are SI (m, s, Pa); only the page shows MPa. Each beam is coloured by its signed σ_top on the fixed
diverging scale ±max|σ_top| of the whole run (red tension, blue compression), as in the GIF of
``figures.motion_animation`` (written beside the page, not embedded in it). A spatial model's viewer,
``flexmbd.report.viewer3d``, shares the palette, the playback and the figure around the drawing (``SHARED_SCRIPT``,
``figure_html``).
"""

from __future__ import annotations

import json
import math
from html import escape
from typing import TYPE_CHECKING, Any

import numpy as np
from matplotlib import colormaps
from matplotlib.colors import to_hex

from flexmbd.post.extremes import LABEL
from flexmbd.post.stress import OUTER_FIBRES
from flexmbd.report import figures

if TYPE_CHECKING:
    from flexmbd.post.results import SimulationResult
    from flexmbd.post.stress import Method

#: significant digits kept of the extent of a quantity: positions to 1e-6 of the drawing's size, stresses to 1e-6
#: of max|σ_top|, finer than the page shows them; about 8.5 bytes of JSON a number. 100 frames of two beams of 30
#: points (examples/double_pendulum: 6 elements at 5 points each) weigh 152 kB, the seed example's 100 frames of
#: one beam of 40 points and one body 115 kB; the script is under 6 kB.
DIGITS = 6
TIME_DIGITS = 9  # the frame times, few: kept finer than the outputs are apart
PALETTE = [to_hex(c) for c in colormaps["RdBu_r"](np.linspace(0.0, 1.0, 11))]  # the GIF's colour map, sampled


def rounded(values: np.ndarray, extent: float, digits: int = DIGITS) -> list[Any]:
    """Values as nested lists rounded to ``digits`` significant digits of ``extent`` (integers if that leaves no
    decimals), so the JSON holds no more digits than that resolution."""
    decimals = digits - math.ceil(math.log10(extent)) if extent > 0 else digits
    kept = np.round(values, decimals)
    out: list[Any] = (kept.astype(np.int64) if decimals <= 0 else kept).tolist()
    return out


def viewer_data(
    result: SimulationResult, *, frames: int, points_per_element: int, method: Method = "equilibrium"
) -> dict[str, Any]:
    """What the viewer draws, at up to ``frames`` evenly spaced outputs (``figures.evenly_spaced_outputs``): frame
    times ``t`` [s] (``state_t``), per beam its points' arc length ``s`` [m] and per frame their ``x``, ``y`` [m] and
    ``sigma`` σ_top [Pa]; per rigid body ``x``, ``y`` [m] of its centre of mass; the colour ``scale`` max|σ_top|
    [Pa], the drawing's ``bounds`` [m], whether it is ``to_scale`` (``figures.drawn_to_scale``) and the playback
    rate ``fps``."""
    model, indices = result.model, figures.evenly_spaced_outputs(result, frames)
    times = result.state_t[indices]
    beams = {}
    for beam in model.beams:
        points, xy = result.centre_line(beam, points_per_element)
        # the top fibre of the table of both, which the report's figures use too (it is computed once)
        sigma = result.stress_along(beam, points_per_element, OUTER_FIBRES, method=method).stress[indices, :, 0]
        beams[beam] = (points.arc_length, xy[indices], sigma)
    bodies = {body: result.body(body)[indices, :2] for body in model.rigid_bodies}
    every = np.concatenate([xy.reshape(-1, 2) for _, xy, _ in beams.values()] + list(bodies.values()))
    low, high = every.min(axis=0), every.max(axis=0)
    pad = 0.05 * float(max(high - low)) + 1e-9
    size = float(max(high - low)) + 2 * pad
    scale = max((float(np.abs(sigma).max()) for _, _, sigma in beams.values()), default=0.0) or 1.0
    return {
        "t": rounded(times, float(np.abs(times).max()), TIME_DIGITS),
        "fps": round(figures.frame_rate(times), 3),
        "scale": float(f"{scale:.{DIGITS}g}"),
        "to_scale": figures.drawn_to_scale(every),
        "bounds": rounded(np.array([low[0] - pad, high[0] + pad, low[1] - pad, high[1] + pad]), size),
        "palette": PALETTE,
        "beams": [
            {
                "name": beam,
                "s": rounded(s, float(s.max())),
                "x": rounded(xy[..., 0], size),
                "y": rounded(xy[..., 1], size),
                "sigma": rounded(sigma, scale),
            }
            for beam, (s, xy, sigma) in beams.items()
        ],
        "bodies": [
            {"name": body, "x": rounded(xy[:, 0], size), "y": rounded(xy[:, 1], size)} for body, xy in bodies.items()
        ],
    }


STYLE = """
.viewer-controls { display: flex; gap: .8rem; align-items: center; max-width: 640px; }
.viewer-controls input { flex: 1; }
.viewer-controls button { min-width: 4.5rem; }
#viewer-plot { display: block; width: 100%; max-width: 640px; border: 1px solid #ddd; background: #fff; }
#viewer-plot text { font-size: 12px; fill: #444; }
.viewer-bar { max-width: 640px; height: .8rem; margin-top: .4rem; border: 1px solid #999; }
.viewer-ticks { max-width: 640px; display: flex; justify-content: space-between; font-size: .8rem; }
#viewer-readout { max-width: 640px; min-height: 1.3em; margin: .3rem 0; font-size: .9rem; }
"""

# The start of both viewers' scripts (``inline_script``): the page's ``data``; ``rgb(sigma)``, the colour [r, g, b]
# (0–255) of a stress [Pa] on the fixed scale ±data.scale, interpolated between the palette's samples; and
# ``playback(show)``, which makes Play / Pause run the frames at data.fps, looping, and the slider pick one, by
# calling ``show(k)``: that draws frame k and sets the slider to k.
SHARED_SCRIPT = """
  const data = JSON.parse(document.getElementById('viewer-data').textContent);
  function rgb(sigma) {
    const u = Math.min(Math.max((sigma / data.scale + 1) / 2, 0), 1) * (data.palette.length - 1);
    const i = Math.min(Math.floor(u), data.palette.length - 2), f = u - i;
    return [0, 1, 2].map(k => parseInt(data.palette[i].slice(1 + 2 * k, 3 + 2 * k), 16) * (1 - f)
                              + parseInt(data.palette[i + 1].slice(1 + 2 * k, 3 + 2 * k), 16) * f);
  }
  function playback(show) {
    const slider = document.getElementById('viewer-slider'), play = document.getElementById('viewer-play');
    const last = data.t.length - 1, frame = () => Number(slider.value);
    let timer = null;
    function toggle() {
      if (timer) {
        clearInterval(timer);
        timer = null;
      } else {
        if (frame() === last) show(0);
        timer = setInterval(() => show(frame() === last ? 0 : frame() + 1), 1000 / data.fps);
      }
      play.textContent = timer ? 'Pause' : 'Play';
    }
    slider.addEventListener('input', () => show(frame()));
    play.addEventListener('click', toggle);
  }
"""

# Draws frame k of the data in SVG user units (a 640 × 420 box, the plot inside the margins): grid and axes once,
# then per frame each beam's rim (one path) and its segments coloured by the mean σ_top of their ends, and the
# bodies as squares; the hover readout is the nearest beam point within 12 units of the pointer.
SCRIPT = """
  const svg = document.getElementById('viewer-plot'), slider = document.getElementById('viewer-slider');
  const time = document.getElementById('viewer-time');
  const readout = document.getElementById('viewer-readout'), NS = 'http://www.w3.org/2000/svg';
  const W = 640, H = 420, L = 64, R = 12, T = 12, B = 44;
  const [x0, x1, y0, y1] = data.bounds, shown = (v, digits) => String(Number(v.toPrecision(digits)));
  let sx = (W - L - R) / (x1 - x0), sy = (H - T - B) / (y1 - y0);
  if (data.to_scale) { sx = sy = Math.min(sx, sy); }
  const cx = (L + W - R) / 2, cy = (T + H - B) / 2, mx = (x0 + x1) / 2, my = (y0 + y1) / 2;
  const px = x => cx + (x - mx) * sx, py = y => cy - (y - my) * sy;
  function add(tag, attributes, parent) {
    const element = document.createElementNS(NS, tag);
    for (const [k, v] of Object.entries(attributes)) element.setAttribute(k, v);
    (parent || svg).appendChild(element);
    return element;
  }
  function ticks(lo, hi) {
    const raw = (hi - lo) / 6, p = 10 ** Math.floor(Math.log10(raw));
    const step = [1, 2, 5, 10].map(f => f * p).find(s => s >= raw), out = [];
    for (let i = Math.ceil(lo / step); i * step <= hi; i++) out.push(i * step);  // i × step: no summed error
    return out;
  }
  for (const x of ticks(mx - (cx - L) / sx, mx + (cx - L) / sx)) {
    add('line', {x1: px(x), x2: px(x), y1: T, y2: H - B, stroke: '#e4e4e4'});
    add('text', {x: px(x), y: H - B + 16, 'text-anchor': 'middle'}).textContent = shown(x, 6);
  }
  for (const y of ticks(my - (cy - T) / sy, my + (cy - T) / sy)) {
    add('line', {x1: L, x2: W - R, y1: py(y), y2: py(y), stroke: '#e4e4e4'});
    add('text', {x: L - 6, y: py(y) + 4, 'text-anchor': 'end'}).textContent = shown(y, 6);
  }
  add('rect', {x: L, y: T, width: W - L - R, height: H - T - B, fill: 'none', stroke: '#999'});
  add('text', {x: (L + W - R) / 2, y: H - 6, 'text-anchor': 'middle'}).textContent =
    data.to_scale ? 'x [m]' : 'x [m] (axes not to scale)';
  add('text', {x: 14, y: cy, transform: `rotate(-90 14 ${cy})`, 'text-anchor': 'middle'}).textContent = 'y [m]';
  const beams = data.beams.map(beam => {
    const group = add('g', {'data-beam': beam.name});
    const rim = add('path', {class: 'rim', fill: 'none', stroke: '#595959', 'stroke-width': 5,
                             'stroke-linejoin': 'round'}, group);
    const segments = beam.s.slice(1).map(() => add('line', {'stroke-width': 3, 'stroke-linecap': 'round'}, group));
    return {beam, rim, segments};
  });
  const bodies = data.bodies.map(body => ({body, square: add('rect', {width: 10, height: 10, fill: '#000'})}));
  const marker = add('circle', {r: 5, fill: 'none', stroke: '#000', 'stroke-width': 1.5, visibility: 'hidden'});
  const colour = sigma => `rgb(${rgb(sigma).map(Math.round).join(', ')})`;
  let frame = 0, pointer = null;
  function hover() {
    let best = null;
    if (pointer) {
      for (const {beam} of beams) {
        beam.s.forEach((s, j) => {
          const d = Math.hypot(px(beam.x[frame][j]) - pointer.x, py(beam.y[frame][j]) - pointer.y);
          if (d <= 12 && (!best || d < best.d)) best = {d, beam, j};
        });
      }
    }
    marker.setAttribute('visibility', best ? 'visible' : 'hidden');
    if (!best) { readout.textContent = 'Hover over a beam for the stress at a point.'; return; }
    const {beam, j} = best;
    marker.setAttribute('cx', px(beam.x[frame][j]));
    marker.setAttribute('cy', py(beam.y[frame][j]));
    readout.textContent = `${beam.name}: s = ${shown(beam.s[j], 6)} m, ` +
      `σ_top = ${shown(beam.sigma[frame][j] * 1e-6, 4)} MPa`;
  }
  function show(k) {
    frame = k;
    slider.value = k;
    time.textContent = `t = ${shown(data.t[k], 6)} s`;
    for (const {beam, rim, segments} of beams) {
      const x = beam.x[k].map(px), y = beam.y[k].map(py), sigma = beam.sigma[k];
      rim.setAttribute('d', x.map((v, j) => `${j ? 'L' : 'M'}${v.toFixed(2)} ${y[j].toFixed(2)}`).join(''));
      segments.forEach((line, j) => {
        line.setAttribute('x1', x[j]); line.setAttribute('y1', y[j]);
        line.setAttribute('x2', x[j + 1]); line.setAttribute('y2', y[j + 1]);
        line.setAttribute('stroke', colour((sigma[j] + sigma[j + 1]) / 2));
      });
    }
    for (const {body, square} of bodies) {
      square.setAttribute('x', px(body.x[k]) - 5);
      square.setAttribute('y', py(body.y[k]) - 5);
    }
    hover();
  }
  playback(show);
  svg.addEventListener('mousemove', event => {
    pointer = new DOMPoint(event.clientX, event.clientY).matrixTransform(svg.getScreenCTM().inverse());
    hover();
  });
  svg.addEventListener('mouseleave', () => { pointer = null; hover(); });
  show(0);
"""


def viewer_figure(data: dict[str, Any], *, heading: str, caption: str) -> str:
    """The viewer as a figure of the page: controls, drawing, colour bar, readout, data and script."""
    drawing = f'<svg id="viewer-plot" viewBox="0 0 640 420" role="img" aria-label="{escape(heading)}"></svg>\n'
    return figure_html(data, drawing, LABEL[2], heading=heading, caption=caption, scripts=inline_script(SCRIPT))


def figure_html(data: dict[str, Any], drawing: str, label: str, *, heading: str, caption: str, scripts: str) -> str:
    """A viewer's figure: the controls, its ``drawing``, the colour bar of ``label`` (the stress in words with its
    symbol) on ±``data["scale"]`` in MPa, the readout, the caption, the data as JSON and the ``scripts``."""
    mpa = data["scale"] * figures.MPA
    ticks = "".join(f"<span>{float(f'{v:.3g}'):g}</span>" for v in np.linspace(-mpa, mpa, 5) + 0.0)  # + 0.0: no −0
    payload = json.dumps(data, separators=(",", ":"), allow_nan=False).replace("<", "\\u003c")
    return (
        f'<figure id="motion-viewer"><div class="viewer-controls">'
        f'<button type="button" id="viewer-play">Play</button>'
        f'<input type="range" id="viewer-slider" min="0" max="{len(data["t"]) - 1}" value="0" aria-label="frame">'
        f'<span id="viewer-time"></span></div>\n'
        f"{drawing}"
        f'<div class="viewer-bar" style="background: linear-gradient(to right, {", ".join(PALETTE)})"></div>'
        f'<div class="viewer-ticks">{ticks}</div>'
        f'<div class="viewer-ticks"><span>compression</span><span>{escape(label)} [MPa]</span>'
        f"<span>tension</span></div>\n"
        f'<p id="viewer-readout"></p>\n'
        "<noscript><p>The viewer needs JavaScript; figures/motion.gif beside this page shows the motion.</p>"
        "</noscript>\n"
        f"<figcaption><b>{escape(heading)}.</b> {escape(caption)}</figcaption></figure>\n"
        f'<script type="application/json" id="viewer-data">{payload}</script>\n'
        f"{scripts}"
    )


def inline_script(body: str) -> str:
    """A viewer's script element: its ``body`` after ``SHARED_SCRIPT``, in a function of its own."""
    return f"<script>\n(function () {{{SHARED_SCRIPT}{body}}})();\n</script>\n"
