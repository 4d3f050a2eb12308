// The graph's own CSV traces against samples decoded by an independent
// reader, seq by seq: shared by the recording's check (check_recording.mjs)
// and the bridge's (tests/live_client). Node's standard library only.
import { readFile } from "node:fs/promises";

export function csv(path) {
  return readFile(path, "utf8").then((text) => {
    const [head, ...rows] = text.trim().split("\n");
    const names = head.split(",");
    return rows.map((r) => Object.fromEntries(r.split(",").map((v, i) => [names[i], v])));
  });
}

// `decoded`: topic -> decoded samples. Counts go to out.compared, the first
// 20 mismatches to out.mismatches.
export async function compare(decoded, traceDir, out) {
  const mismatch = (what) => {
    if (out.mismatches.length < 20) out.mismatches.push(what);
  };
  const plant = await csv(`${traceDir}/plant.csv`);
  for (const side of ["left", "right"]) {
    const states = new Map();
    for (const s of decoded[`ddsbot/wheel/${side}/state`] ?? []) states.set(Number(s.header.seq), s);
    let n = 0;
    for (const row of plant) {
      const s = states.get(Number(row.tick));
      if (!s) continue;
      ++n;
      if (BigInt(s.counts) !== BigInt(row[`${side}_counts`])) {
        mismatch(`${side} state ${row.tick}: counts ${s.counts}, plant trace ${row[`${side}_counts`]}`);
      }
    }
    out.compared[`${side}_states`] = n;
    const controller = await csv(`${traceDir}/controller_${side}.csv`);
    const commands = new Map();
    for (const c of decoded[`ddsbot/wheel/${side}/command`] ?? []) {
      commands.set(Number(c.state_seq ?? c.header.seq), c);
    }
    n = 0;
    for (const row of controller) {
      const c = commands.get(Number(row.state_seq));
      if (!c) continue;
      ++n;
      if (Math.abs(c.voltage_v - Number(row.voltage_v)) > 1e-9 * Math.max(1, Math.abs(c.voltage_v))) {
        mismatch(`${side} command ${row.state_seq}: ${c.voltage_v} V, controller trace ${row.voltage_v}`);
      }
    }
    out.compared[`${side}_commands`] = n;
  }
  const odometry = await csv(`${traceDir}/odometry.csv`);
  const estimates = new Map();
  for (const e of decoded["ddsbot/odometry"] ?? []) estimates.set(Number(e.header.seq), e);
  let n = 0;
  for (const row of odometry) {
    const e = estimates.get(Number(row.seq ?? row.tick));
    if (!e) continue;
    ++n;
    for (const key of ["x_m", "y_m", "phi_rad"]) {
      if (Math.abs(e[key] - Number(row[key])) > 1e-9) {
        mismatch(`odometry ${row.seq ?? row.tick} ${key}: ${e[key]}, trace ${row[key]}`);
      }
    }
  }
  out.compared.odometry = n;
}
