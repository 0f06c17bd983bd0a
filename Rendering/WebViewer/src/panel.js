// The organ panel beside the view: show/hide, opacity and isolate per organ, a clipping plane,
// the distance tool and the info box. Organ names only ever reach the page as text nodes.

/** Sets an organ's opacity, switching blending on only where it is needed. */
export function setOpacity(organ, opacity) {
  organ.opacity = opacity;
  const material = organ.mesh.material;
  material.opacity = opacity;
  material.transparent = opacity < 1;
  material.depthWrite = opacity >= 1;
  material.needsUpdate = true;
}

function element(tag, attributes = {}, text = null) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attributes)) {
    node.setAttribute(key, value);
  }
  if (text !== null) {
    node.textContent = text;
  }
  return node;
}

/** Shows \p lines in the info box (one paragraph each). */
export function showInfo(lines) {
  const box = document.getElementById('ra-info');
  box.replaceChildren(...lines.map((line) => element('p', {}, line)));
  box.hidden = lines.length === 0;
}

/**
 * Builds the panel for \p organs. \p viewer supplies setVisible(organ, shown), isolate(organ),
 * showAll(), setClip(axis, fraction, flipped), toggleMeasure() and requestRender().
 */
export function buildPanel(organs, viewer) {
  const list = document.getElementById('ra-organs');
  const rows = organs.map((organ, i) => {
    const row = element('li', { class: 'ra-organ', 'data-organ': String(i) });
    const show = element('input', { type: 'checkbox', 'aria-label': `show ${organ.name}` });
    show.checked = true;
    show.addEventListener('change', () => viewer.setVisible(organ, show.checked));
    const swatch = element('span', { class: 'ra-swatch' });
    swatch.style.background = `#${organ.color.getHexString()}`;
    const name = element('span', { class: 'ra-name', title: organ.name }, organ.name);
    const opacity = element('input', {
      type: 'range',
      min: '0',
      max: '1',
      step: '0.05',
      value: String(organ.opacity),
      'aria-label': `opacity of ${organ.name}`,
    });
    opacity.addEventListener('input', () => {
      setOpacity(organ, Number(opacity.value));
      viewer.requestRender();
    });
    const isolate = element('button', { type: 'button', class: 'ra-isolate', title: `show ${organ.name} alone` }, 'only');
    isolate.addEventListener('click', () => viewer.isolate(organ));
    const label = element('label');
    label.append(show, swatch, name);
    row.append(label, opacity, isolate);
    organ.checkbox = show;
    return row;
  });
  list.replaceChildren(...rows);
  document.getElementById('ra-count').textContent = `${organs.length} organ${organs.length === 1 ? '' : 's'}`;

  document.getElementById('ra-show-all').addEventListener('click', () => viewer.showAll());
  document.getElementById('ra-measure').addEventListener('click', () => viewer.toggleMeasure());
  document.getElementById('ra-reset').addEventListener('click', () => viewer.resetView());

  const axis = document.getElementById('ra-clip-axis');
  const position = document.getElementById('ra-clip-position');
  const flip = document.getElementById('ra-clip-flip');
  const updateClip = () => viewer.setClip(axis.value, Number(position.value) / Number(position.max), flip.checked);
  for (const control of [axis, position, flip]) {
    control.addEventListener('input', updateClip);
    control.addEventListener('change', updateClip);
  }
}

/** Ticks the panel's show boxes to match the organs' visibility. */
export function syncPanel(organs) {
  for (const organ of organs) {
    organ.checkbox.checked = organ.mesh.visible;
  }
}
