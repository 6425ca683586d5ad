#!/usr/bin/env python3
"""docker-compose.yml is valid for docker-compose (Debian's package), every profile starts the
services it should, every container runs a program this build makes, and every configuration
file a container reads exists and parses. No Docker engine is needed: `docker-compose config`
only resolves the file.
Usage: compose_test.py SOURCE_DIR BIN_DIR"""
import json, os, subprocess, sys

import yaml

source, bin_dir = sys.argv[1], sys.argv[2]
failures = []

def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)

# Each profile and the containers it must start (one container per service).
common = {"recorder", "planner", "optimizer", "monitor"}
expected = {
    "sim": common | {"localization-sim", "gateway-sim", "rssi-sim"},
    "real": common | {"localization-vicon", "gateway-xbee", "rssi-xbee"},
    "mixed": common | {"localization-vicon", "gateway-xbee", "rssi-sim"},
}

def strip_comments(text):
    """Drops // comments outside strings (the project's JSON files may carry them)."""
    out, in_string, i = [], False, 0
    while i < len(text):
        c = text[i]
        if in_string:
            out.append(c)
            if c == "\\":
                out.append(text[i + 1])
                i += 1
            elif c == '"':
                in_string = False
        elif c == '"':
            in_string = True
            out.append(c)
        elif text.startswith("//", i):
            while i < len(text) and text[i] != "\n":
                i += 1
            continue
        else:
            out.append(c)
        i += 1
    return "".join(out)

def compose_config(profile, files, what):
    """`docker-compose config` of these files for one profile, as a dict (None when it fails)."""
    argv = ["docker-compose", "--project-directory", source]
    for f in files:
        argv += ["-f", os.path.join(source, f)]
    run = subprocess.run(argv + ["--profile", profile, "config"], capture_output=True, text=True)
    check(run.returncode == 0, f"{what}: docker-compose --profile {profile} config exits 0 ({run.stderr.strip()[:200]})")
    return yaml.safe_load(run.stdout) if run.returncode == 0 else None

for profile, services in expected.items():
    resolved = compose_config(profile, ["docker-compose.yml"], profile)
    if resolved is None:
        continue
    in_profile = {name for name, s in resolved["services"].items() if profile in s.get("profiles", [])}
    check(in_profile == services, f"profile {profile} has exactly {sorted(services)} (has {sorted(in_profile)})")
    for name in sorted(in_profile):
        s = resolved["services"][name]
        check(s.get("network_mode") == "host" and s.get("ipc") == "host",
              f"{profile}/{name}: host networking and host IPC (Fast DDS UDP discovery and shared memory)")
        program = s["command"][0]
        check(os.access(os.path.join(bin_dir, program), os.X_OK), f"{profile}/{name}: {program} is built")
        args = s["command"]
        if "--config" in args:
            inside = args[args.index("--config") + 1]
            local = os.path.join(source, os.path.relpath(inside, "/opt/swarm"))
            exists = os.path.isfile(local)
            check(exists, f"{profile}/{name}: config {local} exists")
            if exists:
                try:
                    json.loads(strip_comments(open(local).read()))
                    check(True, f"{profile}/{name}: config parses as JSON")
                except ValueError as e:
                    check(False, f"{profile}/{name}: config parses as JSON ({e})")
        profiles_file = s["environment"]["FASTRTPS_DEFAULT_PROFILES_FILE"]
        check(os.path.isfile(os.path.join(source, os.path.relpath(profiles_file, "/opt/swarm"))),
              f"{profile}/{name}: DDS profiles {profiles_file} exist in the image")

# The secured override: every container of every profile gets its role's secure profile.
role_of = lambda name: name.split("-")[0]
for profile, services in expected.items():
    resolved = compose_config(profile, ["docker-compose.yml", "docker-compose.secure.yml"], "secured " + profile)
    if resolved is None:
        continue
    for name in sorted(services):
        env = resolved["services"][name]["environment"]
        want = f"/opt/swarm/security/profiles/{role_of(name)}.xml"
        check(env.get("FASTRTPS_DEFAULT_PROFILES_FILE") == want, f"secured {profile}/{name}: profiles {want}")
        check(env.get("SWARM_DOMAIN") is not None, f"secured {profile}/{name}: keeps the base environment")
        mounts = resolved["services"][name].get("volumes", [])
        check(any(str(v).endswith("/opt/swarm/security:ro") or (isinstance(v, dict) and v.get("target") == "/opt/swarm/security")
                  for v in mounts), f"secured {profile}/{name}: the security folder is mounted")

# A profile that does not exist starts nothing (a typo must not look like a run).
run = subprocess.run(["docker-compose", "--project-directory", source, "-f",
                      os.path.join(source, "docker-compose.yml"), "--profile", "nosuch", "config"],
                     capture_output=True, text=True)
resolved = yaml.safe_load(run.stdout) if run.returncode == 0 else {"services": {}}
check(not any("nosuch" in s.get("profiles", []) for s in resolved["services"].values()),
      "no container belongs to an unknown profile")
# The Dockerfile the file builds from exists and uses the project's install script.
dockerfile = open(os.path.join(source, "deploy/Dockerfile")).read()
check("FROM debian:12" in dockerfile and "deploy/scripts/install-deps.sh" in dockerfile,
      "deploy/Dockerfile: Debian 12 with the project's install script")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
