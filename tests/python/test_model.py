"""glint.read_model, glint.mesh, glint.write_mesh and glint.planet against the CLI."""

import gc

import numpy as np
import pytest

import glint

CUBE_OBJ = """mtllib cube.mtl
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
vt 0 0
vt 1 0
vt 1 1
g bottom
usemtl red
f 1/1 4/2 3/3 2/1
g top
usemtl blue
f 5/1 6/2 7/3 8/1
f 1 2 6 5
"""
CUBE_MTL = "newmtl red\nKd 1 0 0\nNs 20\nnewmtl blue\nKd 0 0 1\nmap_Kd missing.png\n"


@pytest.fixture
def cube(tmp_path):
    (tmp_path / "cube.mtl").write_text(CUBE_MTL)
    path = tmp_path / "cube.obj"
    path.write_text(CUBE_OBJ)
    return path


def test_read_model_arrays_groups_and_materials(cube):
    model = glint.read_model(cube)
    vertices = model.vertices
    assert vertices.dtype == np.float32 and vertices.shape[1] == 3 and len(model) == len(vertices)
    assert not vertices.flags.owndata and isinstance(vertices.base, glint.Model)
    assert model.normals.shape == vertices.shape and model.texcoords.shape == (len(vertices), 2)
    faces = model.faces
    assert faces.shape == (6, 3) and faces.max() < len(vertices)
    assert set(map(tuple, np.round(vertices[faces[:2]].reshape(-1, 3)).astype(int).tolist())) == {
        (0, 0, 0), (0, 1, 0), (1, 1, 0), (1, 0, 0)}
    assert [g["name"] for g in model.groups] == ["bottom", "top"]
    names = [m["name"] for m in model.materials]
    assert names[:2] == ["red", "blue"]
    red = model.materials[0]
    assert red["diffuse"] == (1, 0, 0) and red["shininess"] == 20
    assert model.materials[1]["maps"]["map_Kd"][0].endswith("missing.png")
    assert any("missing.png" in w for w in model.warnings)


def test_model_arrays_outlive_the_model(cube):
    vertices = glint.read_model(cube).vertices
    gc.collect()
    corners = {tuple(v) for v in vertices.tolist()}
    assert corners == {(x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)}


def test_read_model_errors_carry_file_line_column(cli, tmp_path):
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\nf 1 2 x\n")
    done = cli("info", bad, check=False)
    with pytest.raises(ValueError) as raised:
        glint.read_model(bad)
    assert str(raised.value).startswith(f"{bad}:3:")
    assert str(raised.value) in done.stderr
    with pytest.raises(ValueError, match="nothing.obj"):
        glint.read_model(tmp_path / "nothing.obj")


@pytest.mark.parametrize("ext", [".obj", ".ply", ".stl"])
def test_mesh_and_write_mesh_match_cli_bytes(cli, tmp_path, ext):
    (tmp_path / "cli").mkdir()
    (tmp_path / "py").mkdir()
    cli("mesh", "teapot", "--size", "1.5", "-o", tmp_path / "cli" / ("t" + ext))
    teapot = glint.mesh("teapot", size=1.5)
    assert teapot.vertices.shape[1] == 3 and len(teapot.faces) > 100
    glint.write_mesh(tmp_path / "py" / ("t" + ext), teapot)
    for written in (tmp_path / "cli").iterdir():
        assert (tmp_path / "py" / written.name).read_bytes() == written.read_bytes()


def test_mesh_errors_match_cli(cli, tmp_path):
    done = cli("mesh", "sphere", "--slices", "1", "-o", tmp_path / "s.obj", check=False)
    with pytest.raises(ValueError) as raised:
        glint.mesh("sphere", slices=1)
    assert done.stderr.strip() == "glint: --" + str(raised.value)
    with pytest.raises(ValueError, match='unknown object type "blob"'):
        glint.mesh("blob")
    with pytest.raises(ValueError, match="colour: not a parameter of sphere"):
        glint.mesh("sphere", colour=1)
    with pytest.raises(ValueError, match="must end in .obj"):
        glint.write_mesh(tmp_path / "t.dxf", glint.mesh("sphere"))


def test_planet_matches_cli_bytes(cli, tmp_path):
    path = tmp_path / "planet.png"
    cli("planet", "--seed", 3, "--subdivisions", 3, "--size", "48x40", "--samples", 1, "-o", path)
    image = glint.planet(seed=3, subdivisions=3, size=(48, 40), samples=1)
    assert image.shape == (40, 48, 3)
    image.save(tmp_path / "ours.png")
    assert (tmp_path / "ours.png").read_bytes() == path.read_bytes()
    with pytest.raises(ValueError, match="ocean"):
        glint.planet(ocean=2)
