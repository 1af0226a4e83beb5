"""The plugin's server-manager XML (paraview/plugin/SRMesh.xml) against the filters: every filter
has a proxy in the SRMesh menu category, every property's default is the filter's, every range is
the filter's clamp, every enumeration value is accepted, and the input ports match."""
import os
import re
import xml.etree.ElementTree as ET

import srmesh

XML = os.path.join(os.path.dirname(__file__), "..", "..", "paraview", "plugin", "SRMesh.xml")
tree = ET.parse(XML)
proxies = tree.getroot().findall("./ProxyGroup[@name='filters']/SourceProxy")
classes = sorted(c for c in dir(srmesh) if c.startswith("vtkSR"))
assert sorted(p.get("class") for p in proxies) == classes, [p.get("class") for p in proxies]
assert proxies[0].get("class") == "vtkSRRemesher", "vtkSRRemesher must come first"

for p in proxies:
    cls = p.get("class")
    f = getattr(srmesh, cls)()
    # The label gives the paraview.simple name: "SR Mesh Quality" -> SRMeshQuality.
    assert p.get("label") == "SR " + " ".join(re.findall("[A-Z][a-z]+", cls[5:])), cls
    assert p.find("./Hints/ShowInMenu").get("category") == "SRMesh", cls
    inputs = p.findall("InputProperty")
    ports = sorted(int(i.get("port_index", "0")) for i in inputs)
    assert ports == list(range(f.GetNumberOfInputPorts())), (cls, ports)
    for i in inputs:
        port = int(i.get("port_index", "0"))
        optional = f.GetInputPortInformation(port).Get(f.INPUT_IS_OPTIONAL()) == 1
        assert optional == (i.find("./Hints/Optional") is not None), (cls, port)
        assert optional == (i.get("null_on_empty") == "1"), (cls, port)
    for prop in p.findall("IntVectorProperty") + p.findall("DoubleVectorProperty"):
        name = prop.get("name")
        assert prop.get("command") == "Set" + name, (cls, name)
        get = getattr(f, "Get" + name)
        default = float(prop.get("default_values"))
        assert float(get()) == default, (cls, name, get(), default)
        set_ = getattr(f, "Set" + name)
        rng = prop.find("IntRangeDomain")
        if rng is None:
            rng = prop.find("DoubleRangeDomain")
        if rng is not None:
            beyond = {"min": -1e300, "max": 1e300}
            if prop.tag == "IntVectorProperty":
                beyond = {"min": -2**31 + 1, "max": 2**31 - 1}
            for bound in ("min", "max"):
                if rng.get(bound) is not None:
                    set_(beyond[bound])
                    assert float(get()) == float(rng.get(bound)), (cls, name, bound, get())
        enum = prop.find("EnumerationDomain")
        if enum is not None:
            for e in enum.findall("Entry"):
                set_(int(e.get("value")))
                assert get() == int(e.get("value")), (cls, name, e.get("value"))
print("ok: %d proxies" % len(proxies))
