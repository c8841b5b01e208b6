#!/usr/bin/env python3
"""validate_schema.py SCHEMA --valid PATH... --invalid DIR

Check YAML files against blocksim's JSON Schema (draft 2020-12) with the
jsonschema package (Debian: python3-jsonschema, python3-yaml):
  --valid PATH...   every *.yaml under each PATH (a file or a directory,
                    recursively) must validate
  --invalid DIR     every *.yaml directly in DIR with a line
                    "# schema: invalid" must fail validation, and every
                    other one must validate (its mistake is not a schema's
                    business: it fails later, in the loader) -- so each bad
                    file says which it is, and the schema cannot quietly
                    start or stop catching one
Prints a line per file checked and exits 0 when all are as expected, 1
when not, 3 when a Python module is missing (the caller skips).
"""
import json
import os
import sys

try:
    import jsonschema
    import yaml
except ImportError as e:
    print(f"missing Python module {e.name} (Debian: python3-jsonschema, python3-yaml)")
    sys.exit(3)


def yaml_files(path):
    if os.path.isfile(path):
        yield path
        return
    for root, dirs, files in os.walk(path):
        dirs.sort()
        for name in sorted(files):
            if name.endswith(".yaml"):
                yield os.path.join(root, name)


def errors_of(validator, path):
    with open(path, encoding="utf-8") as f:
        doc = yaml.safe_load(f)
    return sorted(validator.iter_errors(doc), key=lambda e: list(e.absolute_path))


def main(argv):
    schema = json.load(open(argv[1], encoding="utf-8"))
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    valid, invalid, semantic, mode = [], [], [], None
    for arg in argv[2:]:
        if arg in ("--valid", "--invalid"):
            mode = arg
        elif mode == "--valid":
            valid.extend(yaml_files(arg))
        elif mode == "--invalid":
            for name in sorted(os.listdir(arg)):
                path = os.path.join(arg, name)
                if not name.endswith(".yaml"):
                    continue
                if "\n# schema: invalid" in open(path, encoding="utf-8", errors="replace").read():
                    invalid.append(path)
                else:
                    semantic.append(path)
    bad = 0
    for path in valid:
        errs = errors_of(validator, path)
        if errs:
            e = errs[0]
            where = "/".join(str(p) for p in e.absolute_path) or "(top)"
            print(f"FAIL {path}: should validate, but at {where}: {e.message[:300]}")
            bad += 1
        else:
            print(f"valid {path}")
    for path in invalid:
        try:
            errs = errors_of(validator, path)
        except (yaml.YAMLError, UnicodeDecodeError, ValueError) as e:
            errs = [e]
        if errs:
            print(f"invalid {path}")
        else:
            print(f"FAIL {path}: marked '# schema: invalid' but validates")
            bad += 1
    for path in semantic:
        try:
            errs = errors_of(validator, path)
        except (yaml.YAMLError, UnicodeDecodeError, ValueError) as e:
            errs = [e]
        if errs:
            why = getattr(errs[0], "message", str(errs[0]))[:200]
            print(f"FAIL {path}: fails the schema ({why}) but is not marked '# schema: invalid'")
            bad += 1
        else:
            print(f"valid-but-wrong {path}")
    print(f"{len(valid)} models validate, {len(invalid)} bad files fail, "
          f"{len(semantic)} bad files validate (the loader refuses them)"
          if not bad else f"{bad} files not as expected")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
