"""A malformed or altered FMU never takes its importer down. fmpy, in a subprocess, instantiates
FMUs whose resources/model.toml was damaged the ways files are (deep nesting, NUL bytes, lines of
megabytes, numbers past f64, duplicated and dropped lines, truncation, nonlinear elements with
tables that break the spec), each on a worker thread with a 256 KiB stack, in both editions:

- with the GUID of the FMU as packaged, each is refused before it is read as a model, because
  the GUID's first half digests the resource file's bytes;
- with a GUID made for the damaged bytes (RFC 9562 version 8 over the name-based SHA-1 digest,
  computed here from the scheme the runtime documents), the file is read, and refused with a
  message about it.

Either way the process survives every case and each refusal is logged."""

import hashlib
import json
import os
import pathlib
import random
import shutil
import subprocess
import sys
import uuid
import zipfile

import pytest

import fmus

WORKER = pathlib.Path(__file__).with_name("malformed_worker.py")


def guid_for(resource):
    """A GUID whose first half fits `resource` (the packaged GUID's scheme: the first 8 bytes of
    the SHA-1 name-based UUID of the bytes, under the URL namespace), its second half fitting
    nothing, with the version 8 and variant bits of RFC 9562."""
    digest = bytearray(hashlib.sha1(uuid.NAMESPACE_URL.bytes + resource).digest()[:8] + bytes(8))
    digest[6] = (digest[6] & 0x0F) | 0x80
    digest[8] = (digest[8] & 0x3F) | 0x80
    return "{" + str(uuid.UUID(bytes=bytes(digest))) + "}"


def mutations(text, rng):
    """The damaged copies of a model file, as bytes, with a name each."""
    lines = text.splitlines()
    at = rng.randrange(len(lines))
    geometry = next(k for k, line in enumerate(lines) if line.startswith("geometry = "))
    tire = next(k for k, line in enumerate(lines) if line.startswith('kind = "tire"'))

    def replaced(k, line):
        return "\n".join(lines[:k] + [line] + lines[k + 1:]) + "\n"

    yield "parentheses 20000 deep", replaced(geometry, 'geometry = { "wheel.z" = "' + "(" * 20000 + "1" + ")" * 20000 + '" }')
    yield "a sign chain 30000 long", replaced(geometry, 'geometry = { "wheel.z" = "' + "-" * 30000 + '1" }')
    yield "parentheses 17 deep", replaced(geometry, 'geometry = { "wheel.z" = "' + "(" * 17 + "1" + ")" * 17 + '" }')
    yield "arrays 5000 deep", text + "x = " + "[" * 5000 + "]" * 5000 + "\n"
    yield "inline tables 3000 deep", text + "x = " + "{a=" * 3000 + "1" + "}" * 3000 + "\n"
    yield "a NUL byte", text[: len(text) // 2] + "\0" + text[len(text) // 2:]
    yield "a line of 300000 characters", replaced(at, lines[at] + " " * 300_000 + "x")
    yield "a number past f64", replaced(geometry, 'geometry = { "wheel.z" = 1e400 }')
    yield "a number of 5000 digits", replaced(geometry, 'geometry = { "wheel.z" = "' + "9" * 5000 + '" }')
    yield "a line repeated", "\n".join(lines[: at + 1] + lines[at:]) + "\n"
    yield "a line dropped", "\n".join(lines[:at] + lines[at + 1:]) + "\n"
    yield "truncated", text[: rng.randrange(len(text))]
    yield "a bump stop with a negative clearance", text + '\n[[elements]]\nname = "stop"\nkind = "bumpstop"\ngeometry = { "wheel.z" = 1 }\nclearance = -0.01\nstiffness = 1e5\n'
    yield "a damper table not through the origin", replaced(tire, 'kind = "tire"\ndamping = { velocity = [-1, 1], force = [-5, 5] }')
    yield "a damper table falling", replaced(tire, 'kind = "tire"\ndamping = { velocity = [-1, 0, 1], force = [5, 0, -5] }')
    yield "lift-off on a suspension", text.replace('kind = "suspension"', 'kind = "suspension"\nliftoff = true', 1)
    points = range(-1000, 1000)
    yield "a table of 2000 points", text + '\n[[elements]]\nname = "long"\nkind = "spring"\ngeometry = { "body.z" = 1 }\nstiffness = { extension = [' + ", ".join(map(str, points)) + "], force = [" + ", ".join(str(1e3 * x) for x in points) + "] }\n"
    for _ in range(8):
        damaged = bytearray(text.encode())
        for _ in range(rng.randrange(1, 4)):
            damaged[rng.randrange(len(damaged))] = rng.randrange(256)
        yield "random bytes", bytes(damaged)


def cases(tmp_path, unit, edition):
    """Each damage of the unit's model file as an unzipped FMU of `edition`, with both GUIDs."""
    packaged = fmus.path(unit) if edition == 2 else fmus.path3(unit)
    unzipped = pathlib.Path(fmus.unzipped(packaged))
    original = (unzipped / "resources" / "model.toml").read_bytes()
    packaged_guid = fmus.description(packaged).guid
    # The scheme, checked on the file as packaged: its GUID's first half is the file's.
    assert guid_for(original)[:19] == packaged_guid[:19]
    rng = random.Random(f"{unit}-{edition}")
    made = []
    for k, (what, damaged) in enumerate(mutations(original.decode(), rng)):
        damaged = damaged.encode() if isinstance(damaged, str) else damaged
        folder = tmp_path / f"{unit}-{edition}-{k}"
        (folder / "resources").mkdir(parents=True)
        (folder / "binaries").symlink_to(unzipped / "binaries")
        (folder / "resources" / "model.toml").write_bytes(damaged)
        for guid, read in [(packaged_guid, False), (guid_for(damaged), True)]:
            made.append({"what": what, "folder": str(folder), "description": packaged, "guid": guid, "read": read, "unchanged": damaged == original})
    return made


@pytest.mark.parametrize("edition", [2, 3])
def test_damaged_resources_are_refused_and_never_crash_the_importer(tmp_path, edition):
    all_cases = [c for unit in ["QuarterCarNonlinear", "FullCar"] for c in cases(tmp_path, unit, edition)]
    done = subprocess.run([sys.executable, str(WORKER)], input="".join(json.dumps(c) + "\n" for c in all_cases),
                          capture_output=True, text=True, cwd=pathlib.Path(__file__).parent, timeout=600)
    results = [json.loads(line) for line in done.stdout.splitlines()]
    assert done.returncode == 0, (
        f"the importer died (status {done.returncode}) at case {len(results)}: "
        f"{all_cases[len(results)]['what']}; stderr: {done.stderr[-2000:]}")
    assert len(results) == len(all_cases)
    for case, result in zip(all_cases, results):
        if case["unchanged"]:
            continue
        assert not result["instantiated"], f"{case['what']} instantiated"
        message = result["messages"][-1] if result["messages"] else ""
        assert len(message) < 3000, f"{case['what']}: a message of {len(message)} characters"
        if case["read"]:
            # Read as a model: refused where it is wrong, or by the whole GUID, naming the file.
            assert "model.toml" in message, f"{case['what']}: {message}"
        else:
            assert "does not match" in message and "the file was altered" in message, f"{case['what']}: {message}"
