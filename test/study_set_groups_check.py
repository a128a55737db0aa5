#!/usr/bin/python3
"""scripts/study.py's Set Groups: a case's and a sweep's Uses expand to the groups' sets, in the
order named, before the case's own Sets; an unknown group and a group entry that is not PATH=VALUE
are refused, naming the study file and the place. Exits non-zero on a miss."""
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import study  # noqa: E402

scene = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples", "cylinder_entry", "circle.xml")
ok = True


def study_file(groups, cases):
    f = tempfile.NamedTemporaryFile("w", suffix=".study.xml", delete=False)
    f.write(f'<ParameterList name="Study"><ParameterList name="Set Groups">{groups}</ParameterList>'
            f'<ParameterList name="Cases">{cases}</ParameterList>'
            f'<ParameterList name="Sweeps"><ParameterList name="dx"><Parameter name="Scene" type="string" value="{scene}"/>'
            '<Parameter name="Uses" type="string" value="b"/><Parameter name="Parameter" type="string" value="P/Q"/>'
            '<Parameter name="Values" type="string" value="1 2"/></ParameterList></ParameterList></ParameterList>')
    f.close()
    return f.name


def check(what, good, detail):
    global ok
    print(f"{what}: {detail}: {'PASS' if good else 'FAIL'}")
    ok = ok and good


groups = ('<ParameterList name="a"><Parameter name="1" type="string" value="A/X=1"/>'
          '<Parameter name="2" type="string" value="A/Y=2"/></ParameterList>'
          '<ParameterList name="b"><Parameter name="1" type="string" value="B/Z=3"/></ParameterList>')
case = (f'<ParameterList name="c"><Parameter name="Scene" type="string" value="{scene}"/>'
        '<Parameter name="Uses" type="string" value="b a"/>'
        '<ParameterList name="Sets"><Parameter name="own" type="string" value="C/W=4"/></ParameterList></ParameterList>')
path = study_file(groups, case)
_, _, cases, _ = study.read_study(path)
sets = {name: s for name, _, s in cases}
check("a case's Uses", sets["c"] == ["B/Z=3", "A/X=1", "A/Y=2", "C/W=4"], sets["c"])
check("a sweep's Uses", sets["dx_1"] == ["B/Z=3", "P/Q=1"] and sets["dx_2"] == ["B/Z=3", "P/Q=2"], sets["dx_1"])
os.remove(path)

for what, g, c, want in (
        ("an unknown group", groups, case.replace('value="b a"', 'value="b tank"'),
         "Cases/c/Uses: no Set Group 'tank' (the study has: a, b)"),
        ("a group entry without '='", groups.replace("B/Z=3", "B/Z"), case, "Set Groups/b: 'B/Z' is not PATH=VALUE")):
    path = study_file(g, c)
    try:
        study.read_study(path)
        message = "accepted"
    except study.StudyError as e:
        message = str(e)
    check(what + " refused", message == f"{path}: {want}", message)
    os.remove(path)
sys.exit(0 if ok else 1)
