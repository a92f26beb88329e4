// Channel tree grouped as spec 5.1.10 lists output: element kind, then element, then channel.
// A click adds the channel to the active plot; shift+click (or the "+" button) opens it in a new plot.
import { esc } from './plots.js';

export const KIND_LABELS = [['body', 'Bodies'], ['frame', 'Frames'], ['spring', 'Springs'], ['disc', 'Discs'],
  ['facet', 'Facets'], ['muscle', 'Muscles'], ['plane', 'Planes'], ['load', 'Loads'], ['load_cell', 'Load cells']];

export function buildTree(container, channels, onPick) {
  const byKind = new Map();
  for (const c of channels) {
    if (c.kind === 'time' || c.name === 'time') continue; // the x axis of every plot
    const kind = c.kind || 'other';
    if (!byKind.has(kind)) byKind.set(kind, new Map());
    const el = c.element || c.name.split('.')[0];
    const m = byKind.get(kind);
    if (!m.has(el)) m.set(el, []);
    m.get(el).push(c);
  }
  const order = [...KIND_LABELS, ...[...byKind.keys()].filter((k) => !KIND_LABELS.some(([kk]) => kk === k)).map((k) => [k, k])];
  container.innerHTML = `<input type="search" class="tree-filter" placeholder="Filter channels (e.g. Head acc)">
    <div class="tree-help">Click: add to the active plot · Shift+click or +: new plot</div><div class="tree-body"></div>`;
  const body = container.querySelector('.tree-body');
  const leaves = [];
  for (const [kind, label] of order) {
    const els = byKind.get(kind);
    if (!els) continue;
    const kd = document.createElement('details');
    kd.className = 'tree-kind';
    kd.innerHTML = `<summary>${esc(label)} <span class="count">${els.size}</span></summary>`;
    for (const [el, chans] of els) {
      const ed = document.createElement('details');
      ed.className = 'tree-element';
      ed.innerHTML = `<summary>${esc(el)}</summary>`;
      for (const c of chans) {
        const leaf = document.createElement('div');
        leaf.className = 'tree-leaf';
        leaf.dataset.name = c.name;
        leaf.title = c.description || c.name;
        const short = c.name.startsWith(el + '.') ? c.name.slice(el.length + 1) : c.name;
        leaf.innerHTML = `<span class="leaf-name">${esc(short)}</span><span class="unit">${esc(c.unit || '')}</span><button title="Open in a new plot">+</button>`;
        leaf.onclick = (e) => onPick(c.name, e.shiftKey);
        leaf.querySelector('button').onclick = (e) => { e.stopPropagation(); onPick(c.name, true); };
        ed.appendChild(leaf);
        leaves.push({ leaf, ed, kd, text: `${label} ${c.name} ${c.unit || ''} ${c.description || ''}`.toLowerCase() });
      }
      kd.appendChild(ed);
    }
    body.appendChild(kd);
  }
  const filter = container.querySelector('.tree-filter');
  filter.addEventListener('input', () => {
    const terms = filter.value.toLowerCase().split(/\s+/).filter(Boolean);
    const shownE = new Set(), shownK = new Set();
    for (const l of leaves) {
      const ok = terms.every((t) => l.text.includes(t));
      l.leaf.hidden = !ok;
      if (ok) { shownE.add(l.ed); shownK.add(l.kd); }
    }
    for (const l of leaves) {
      l.ed.hidden = !shownE.has(l.ed); l.kd.hidden = !shownK.has(l.kd);
      if (terms.length) { l.ed.open = shownE.has(l.ed); l.kd.open = shownK.has(l.kd); }
    }
  });
}
