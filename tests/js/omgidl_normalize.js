// One canonical form for a message of an omgidl schema, whether it comes from Foxglove's CDR
// decoder (@foxglove/omgidl-serialization: enums as numbers, 64-bit integers as BigInt, primitive
// sequences as typed arrays, NaN as NaN) or from a `swarm-monitor echo` JSON line (enums as names,
// 64-bit integers as JSON numbers, non-finite doubles as null). Fields come out in schema order,
// 64-bit integers as decimal strings, enums as their names, non-finite numbers as null.
"use strict";

// JSON.parse turns 64-bit integers into doubles and loses digits (stamps in ns are ~1.8e18):
// quote every integer token of 16 digits or more outside strings before parsing (the run's
// configuration travels as a JSON string holding numbers of its own, which must stay untouched).
const kNumber = /-?[0-9]+(\.[0-9]+)?([eE][-+]?[0-9]+)?/y;

function echoLineToObject(line) {
  let out = "";
  let i = 0;
  while (i < line.length) {
    const c = line[i];
    if (c === '"') {
      let j = i + 1;
      while (line[j] !== '"') j += line[j] === "\\" ? 2 : 1;
      out += line.slice(i, j + 1);
      i = j + 1;
    } else if (c === "-" || (c >= "0" && c <= "9")) {
      kNumber.lastIndex = i;
      const token = kNumber.exec(line)[0];
      const digits = token.replace("-", "").length;
      out += /^-?[0-9]+$/.test(token) && digits >= 16 ? `"${token}"` : token;
      i += token.length;
    } else {
      out += c;
      ++i;
    }
  }
  return JSON.parse(out);
}

function enumName(value, enumType, byName) {
  const def = byName.get(enumType);
  const constants = def ? def.definitions.filter((d) => d.isConstant) : [];
  if (typeof value === "string") {
    return constants.some((c) => c.name === value) ? value : `<not in ${enumType}: ${value}>`;
  }
  const found = constants.find((c) => Number(c.value) === Number(value));
  return found ? found.name : `<not in ${enumType}: ${value}>`;
}

function scalar(value, field, byName) {
  if (field.enumType) return enumName(value, field.enumType, byName);
  if (field.isComplex) return struct(value, field.type, byName);
  if (field.type === "int64" || field.type === "uint64") return BigInt(value).toString();
  if (typeof value === "number" && !Number.isFinite(value)) return null;
  return value;
}

function struct(value, typeName, byName) {
  const def = byName.get(typeName);
  if (!def || def.aggregatedKind !== "struct") throw new Error(`no struct ${typeName} in schema`);
  if (value === null || typeof value !== "object") throw new Error(`${typeName}: not an object`);
  const fields = def.definitions.filter((d) => !d.isConstant);
  const names = fields.map((f) => f.name).sort();
  const keys = Object.keys(value).sort();
  if (JSON.stringify(names) !== JSON.stringify(keys)) {
    throw new Error(`${typeName}: fields ${keys} differ from the schema's ${names}`);
  }
  const out = {};
  for (const field of fields) {
    const v = value[field.name];
    out[field.name] = field.isArray ? Array.from(v, (e) => scalar(e, field, byName))
                                    : scalar(v, field, byName);
  }
  return out;
}

const indexes = new WeakMap(); // definitions array -> Map name -> definition

function normalizeMessage(message, rootName, definitions) {
  let byName = indexes.get(definitions);
  if (!byName) {
    byName = new Map(definitions.map((d) => [d.name, d]));
    indexes.set(definitions, byName);
  }
  return struct(message, rootName, byName);
}

module.exports = { normalizeMessage, echoLineToObject };
