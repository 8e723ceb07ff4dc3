"""Mesh files written by the tests, in the formats users bring."""

import numpy as np


def write_dae(path, V, F, meter=1.0):
    """COLLADA as exporters write it for ROS: Z up, ``meter`` metres per file unit."""
    pos = " ".join(repr(float(x)) for x in np.asarray(V).ravel())
    idx = " ".join(str(int(i)) for i in np.asarray(F).ravel())
    path.write_text(f"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<asset><unit name="unit" meter="{meter}"/><up_axis>Z_UP</up_axis></asset>
<library_geometries><geometry id="g"><mesh>
<source id="p"><float_array id="pa" count="{len(V) * 3}">{pos}</float_array>
<technique_common><accessor source="#pa" count="{len(V)}" stride="3"><param name="X" type="float"/>
<param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
<vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
<triangles count="{len(F)}"><input semantic="VERTEX" source="#v" offset="0"/><p>{idx}</p></triangles>
</mesh></geometry></library_geometries>
<library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#g"/></node></visual_scene>
</library_visual_scenes><scene><instance_visual_scene url="#s"/></scene></COLLADA>""")
