// Injury-criteria summary (summary.json as hsm writes it): every criterion's value or its
// "not computed: ..." status with all its other keys, the loads peaks and the limits table.
// Tolerant by design: unknown keys are shown, not dropped.
import { esc } from './plots.js';

const show = (v) => {
  if (v === null || v === undefined) return '';
  if (typeof v === 'number') return Number.isInteger(v) ? String(v) : String(+v.toPrecision(6));
  if (Array.isArray(v)) return v.map(show).join(', ');
  if (typeof v === 'object') return Object.entries(v).map(([k, x]) => `${k}: ${show(x)}`).join('; ');
  return String(v);
};

export function renderCriteria(container, summary) {
  if (!summary) { container.innerHTML = '<p class="muted">No criteria summary in this report.</p>'; return; }
  const parts = [];
  const meta = ['source', 'map', 'partial', 'start_time', 'end_time', 'samples'].filter((k) => k in summary);
  if (meta.length) parts.push(`<p class="criteria-meta">${meta.map((k) => `<b>${esc(k)}</b>: ${esc(show(summary[k]))}`).join(' · ')}</p>`);

  const crit = summary.criteria || {};
  const rows = Object.entries(crit).map(([name, c]) => {
    c = c && typeof c === 'object' ? c : { value: c };
    const computed = c.value !== undefined && c.value !== null;
    const status = c.status ?? (computed ? 'computed' : '');
    const rest = Object.entries(c).filter(([k]) => !['value', 'unit', 'time', 'status'].includes(k));
    return `<tr class="${computed ? 'computed' : 'not-computed'}"><th>${esc(name)}</th>
      <td class="num">${computed ? esc(show(c.value)) : '—'}</td><td>${esc(c.unit ?? '')}</td>
      <td class="num">${c.time !== undefined ? esc(show(c.time)) : ''}</td><td>${esc(status)}</td>
      <td class="details">${rest.map(([k, v]) => `<span><b>${esc(k)}</b>: ${esc(show(v))}</span>`).join('<br>')}</td></tr>`;
  });
  parts.push(`<table class="criteria"><thead><tr><th>Criterion</th><th>Value</th><th>Unit</th><th>Time (s)</th><th>Status</th><th>Details</th></tr></thead>
    <tbody>${rows.join('') || '<tr><td colspan="6">none</td></tr>'}</tbody></table>`);

  // Peak loads: one row per element, one column per quantity (value and its time), so that the
  // levels of the spine can be compared down a column.
  const loads = Object.entries(summary.loads || {});
  const quantities = [...new Set(loads.flatMap(([, qs]) => Object.keys(qs || {})))];
  if (loads.length) {
    const cell = (v) => {
      const o = v && typeof v === 'object' ? v : { value: v };
      if (o.value === undefined || o.value === null) return '<td></td>';
      const t = typeof o.time === 'number' ? ` <span class="muted">@ ${+(1e3 * o.time).toPrecision(4)} ms</span>` : '';
      return `<td class="num">${esc(show(o.value))}${o.unit ? ' ' + esc(o.unit) : ''}${t}</td>`;
    };
    parts.push(`<h3>Peak loads</h3><table class="criteria loads"><thead><tr><th>Element</th>${
      quantities.map((q) => `<th>${esc(q.replace(/_/g, ' '))}</th>`).join('')}</tr></thead><tbody>${
      loads.map(([el, qs]) => `<tr><th>${esc(el)}</th>${quantities.map((q) => cell((qs || {})[q])).join('')}</tr>`).join('')}</tbody></table>`);
  }

  const lim = summary.limits;
  if (lim && typeof lim === 'object') {
    const list = Array.isArray(lim.limits) ? lim.limits : [];
    const cols = [...new Set(list.flatMap((r) => Object.keys(r || {})))];
    parts.push(`<h3>Limits</h3><p>${lim.checked ? 'Checked' : 'Not checked'}; ${esc(show(lim.crossed ?? 0))} crossed.</p>`);
    if (list.length)
      parts.push(`<table class="criteria"><thead><tr>${cols.map((c) => `<th>${esc(c)}</th>`).join('')}</tr></thead><tbody>${
        list.map((r) => `<tr>${cols.map((c) => `<td>${esc(show(r[c]))}</td>`).join('')}</tr>`).join('')}</tbody></table>`);
  }
  container.innerHTML = parts.join('\n');
}
