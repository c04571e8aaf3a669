"""Hostile-input probe: every public graspsym callable, every argument, a string payload in several shapes.

Usage (from the repository root; ``make probe-inputs``)::

    python tools/probe_inputs/probe.py [--only SUBSTR] [--json out.json] [--strict]

For each entry point (entry_points.py) a working baseline call is built from POOL (by parameter
name) and OVERRIDES (by qualified name); then each parameter in turn gets the payload
``__import__('probe_marker').hit('<tag>')`` as a string, in a list, nested, in a dict key or value,
a tuple, a set or a matrix.  If anything evaluates it, probe_marker leaves a marker file (in a
private temporary directory) with the graspsym stack that read it.  Every other outcome is
classified: accepted, a graspsym error naming the parameter, a graspsym error that does not name it
("unnamed"), or a "foreign" error from inside Python, SymPy or NumPy.  Entry points whose baseline
fails are not probed (the errors would be the baseline's) and are listed, to get an override.

Exit status 1 if a payload ran, or (``--strict``) if any foreign error remains.
"""
import argparse
import collections
import enum
import inspect
import json
import os
import shutil
import signal
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [HERE, os.path.dirname(os.path.dirname(HERE))]      # probe_marker; the repository's graspsym

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp

import graspsym as gs
from graspsym import errors, models
from graspsym.kinematics.curvature import Surface
from entry_points import entry_points

R = sp.Rational
q1, q2 = sp.symbols("q1 q2")
rpos = sp.Symbol("r", positive=True)
disk = models.disk_two_contacts()
sq4 = models.square_four_fingers()


def _plane_ax():
    return plt.figure().add_subplot()


def _ax3():
    return plt.figure().add_subplot(projection="3d")


# ---------------------------------------------------------------- baseline values by parameter name
POOL = {
    "grasp": lambda: disk, "mu": lambda: R(1, 2), "w_ext": lambda: [0, -1, 0], "lam": lambda: [1, 0, 1, 0],
    "M": lambda: sp.Matrix([[1, 0], [0, 2]]), "A": lambda: sp.Matrix([[1, 0]]), "B": lambda: sp.Matrix([[2, 0]]),
    "point": lambda: (0, 0, 0), "normal": lambda: (1, 0, 0), "r": lambda: 1, "k": lambda: 1, "k1": lambda: 1,
    "k2": lambda: 2, "direction": lambda: (1, 0, 0), "axis": lambda: (0, 0, 1), "theta": lambda: q1,
    "d": lambda: 0, "a": lambda: 1, "alpha": lambda: 0, "T": lambda: sp.eye(4), "R": lambda: sp.eye(3),
    "p": lambda: (0, 0, 0), "c": lambda: (1, 0, 0), "values": lambda: {q1: 1}, "expr": lambda: sp.sin(q1) + 1,
    "symbols": lambda: [q1], "twist": lambda: [0, 0, 1], "K_c": lambda: 10, "K_q": lambda: 2, "K_z": lambda: 1,
    "S": lambda: None, "symbol": lambda: rpos, "hull": lambda: None, "n": lambda: 3, "m": lambda: 8,
    "v": lambda: (1, 0, 0), "u": lambda: (1, 0, 0), "r2": lambda: (1, 0), "p2": lambda: (1, 0), "nu": lambda: [0, 0, 1],
    "KA": lambda: sp.Matrix([[1]]), "KB": lambda: sp.Matrix([[2]]), "answer": lambda: R(1, 3),
    "expected": lambda: R(1, 3), "key": lambda: "08-disk-threshold", "header": lambda: ["a", "b"],
    "rows": lambda: [[1, 2]], "obj": lambda: disk, "mech": lambda: models.four_bar(), "mechanism": lambda: models.four_bar(),
    "hand": lambda: gs.catalogue.paradigmatic_hand(), "finger": lambda: gs.Finger.planar([1], [q1]), "model": lambda: "HF",
    "contact": lambda: disk.contacts[0], "within": lambda: 1e-3, "bodies": lambda: 4,
    "joints": lambda: ["R", "R", "R", "R"], "dh": lambda: [(q1, 0, 1, 0)], "lengths": lambda: [1, 1], "q": lambda: [q1, q2],
    "tip": lambda: (1, 0, 0), "center": lambda: (0, 0, 0), "half": lambda: (1, 2, 3), "radius": lambda: 5,
    "centre": lambda: (0, 0), "ax": lambda: None, "rng": lambda: gs.immobility_range(models.ellipse_pinch(Surface.hollow(rpos)), rpos),
    "system": lambda: models.two_finger_disk(symbolic=True), "text": lambda: "x", "student": lambda: "s1",
    "kind": lambda: "R", "on": lambda: "palm", "fraction": lambda: R(1, 2), "local": lambda: (0, 0), "link": lambda: 1,
    "dq": lambda: [0], "i": lambda: 0, "factors": lambda: None, "zero": lambda: None, "name": lambda: "v",
    "e": lambda: 1, "object_surface": lambda: Surface.flat(), "finger_surface": lambda: Surface.point(),
    "Rm": lambda: sp.eye(3), "planar": lambda: False, "source": lambda: gs.urdf.ALLEGRO_URDF,
    "verdict": lambda: gs.Immobilisation.IMMOBILE if hasattr(gs.Immobilisation, "IMMOBILE") else list(gs.Immobilisation)[0],
    "poses": lambda: None, "approx": lambda: None, "ns": lambda: gs.nullspace(sp.Matrix([[1, 0]])),
    "out": lambda: None, "shape": lambda: (1, 1), "column_widths": lambda: [10], "latex": lambda: "x",
    "y": lambda: None, "value": lambda: R(1, 2), "digits": lambda: 3, "rho": lambda: None, "width": lambda: R(1, 100),
    "plane": lambda: "xz", "sphere": lambda: None, "pose": lambda: (1.6, 0.9, 0.5), "ranges": lambda: None,
}


# qualified name → full kwargs (callables evaluated lazily)
OVERRIDES = {
    "graspsym.kinematics.contacts.Contact": dict(point=(0, 0, 0), normal=(1, 0, 0), model="HF"),
    "graspsym.kinematics.contacts.Contact.G_tilde": dict(p=(0, 0, 0)),
    "graspsym.kinematics.contacts.Contact.subs": dict(values={q1: 1}),
    "graspsym.kinematics.contacts.Contact.moved": dict(T=sp.eye(4)),
    "graspsym.kinematics.dof.grubler": dict(bodies=4, joints=["R"] * 4, planar=True),
    "graspsym.kinematics.dof.GrublerCount": dict(m=3, N=4, freedoms=[1, 1, 1, 1]),
    "graspsym.kinematics.mechanism.Mechanism.add_body": dict(name="extra"),
    "graspsym.kinematics.mechanism.Mechanism.add_joint": dict(kind="R", a="ground", b="link 1", point=(0, 0)),
    "graspsym.hands.fingers.Finger": dict(dh=[(q1, 0, 1, 0)]),
    "graspsym.hands.fingers.Finger.chain": dict(joints=[("R", q1, sp.eye(4), (0, 0, 1))]),
    "graspsym.hands.fingers.Finger.from_axes": dict(joints=[("R", (0, 0, 1), (0, 0, 0))], q=[q1], tip=(1, 0, 0)),
    "graspsym.hands.fingers.Finger.modified_dh": dict(rows=[(0, 0, 0, q1)], tip=(1, 0, 0, 0)),
    "graspsym.hands.fingers.Finger.planar": dict(lengths=[1, 1], q=[q1, q2], base=(0, 0), base_angle=0),
    "graspsym.hands.fingers.Finger.subs": dict(values={q1: 1}),
    "graspsym.hands.fingers.Finger.moved": dict(T=sp.eye(4)),
    "graspsym.hands.fingers.Finger.shifted": dict(dq=[1, 0]),
    "graspsym.hands.fingers.Finger.link_frame": dict(k=1),
    "graspsym.hands.fingers.Finger.link_point": dict(k=1, local=(0, 0, 0)),
    "graspsym.hands.fingers.Finger.segment": dict(link=1),
    "graspsym.hands.fingers.Finger.point_on": dict(link=1, fraction=R(1, 2)),
    "graspsym.hands.hand.Hand": dict(fingers=[gs.Finger.planar([1], [q1])]),
    "graspsym.hands.hand.Hand.subs": dict(values={}),
    "graspsym.hands.hand.Hand.moved": dict(T=sp.eye(4)),
    "graspsym.hands.hand.Hand.finger_index": dict(key=1),
    "graspsym.hands.hand.Hand.finger": dict(key=1),
    "graspsym.hands.hand.Hand.offset": dict(finger=0),
    "graspsym.hands.hand.Hand.Z": dict(on=(1, 3), c=sp.Matrix([1, 0, 0])),
    "graspsym.hands.hand.Hand.posture": dict(key="open"),
    "graspsym.hands.fingers.dh_transform": dict(theta=q1, d=0, a=1, alpha=0),
    "graspsym.grasping.grasp.Grasp": dict(hand=None, contacts=[gs.Contact((1, 0), (-1, 0), "HF"),
                                                               gs.Contact((-1, 0), (1, 0), "HF")], p=(0, 0)),
    "graspsym.grasping.grasp.Grasp.at": dict(values={}),
    "graspsym.grasping.grasp.Grasp.moved": dict(T=sp.eye(4)),
    "graspsym.grasping.grasp.Grasp.G_tilde_i": dict(i=0), "graspsym.grasping.grasp.Grasp.J_tilde_i": dict(i=0),
    "graspsym.grasping.grasp.Grasp.G_i": dict(i=0), "graspsym.grasping.grasp.Grasp.J_i": dict(i=0),
    "graspsym.algebra.rank.rank": dict(M=sp.Matrix([[q1, 1], [1, q2]])),
    "graspsym.algebra.nullspace.nullspace": dict(M=sp.Matrix([[q1, 1]])),
    "graspsym.numeric.evaluate.numeric_rank": dict(M=sp.Matrix([[1, 0], [0, 1]])),
    "graspsym.printing.display.show": dict(M=sp.Matrix([[q1]]), name="M"),
    "graspsym.printing.display.Shown": dict(M=sp.Matrix([[q1]]), name="M"),
    "graspsym.printing.tables.table": dict(header=["a", "b"], rows=[[1, q1]]),
    "graspsym.printing.tables.Table": dict(header=["a", "b"], rows=[[1, q1]]),
    "graspsym.grasping.analysis.analyze": dict(grasp=disk),
    "graspsym.grasping.analysis.GraspAnalysis": dict(grasp=disk),
    "graspsym.kinematics.mobility.mobility_analysis": dict(mechanism=models.four_bar()),
    "graspsym.kinematics.mobility.MobilityAnalysis": dict(mechanism=models.four_bar()),
    "graspsym.kinematics.mobility.singular_set": dict(M=sp.Matrix([[q1, 1], [1, q2]])),
    "graspsym.grasping.cones.FrictionCone": dict(model="HF", mu=R(1, 2)),
    "graspsym.grasping.cones.FrictionCone.for_contact": dict(contact=disk.contacts[0], mu=R(1, 2)),
    "graspsym.grasping.cones.FrictionCone.inequalities": dict(lam=[1, 0, 0]),
    "graspsym.grasping.cones.FrictionCone.contains": dict(lam=[1, 0, 0]),
    "graspsym.grasping.statics.equilibrium": dict(grasp=disk, w_ext=[0, -1, 0]),
    "graspsym.grasping.statics.joint_torques": dict(grasp=models.two_finger_disk(), lam=[1, 0, 1, 0]),
    "graspsym.grasping.statics.least_squeeze": dict(grasp=disk, w_ext=[0, -1, 0], mu=2),
    "graspsym.grasping.closure.form_closure": dict(grasp=disk),
    "graspsym.grasping.closure.frictional_form_closure": dict(grasp=disk, mu=R(1, 2)),
    "graspsym.grasping.closure.force_closure": dict(grasp=models.two_finger_disk(), mu=R(1, 2)),
    "graspsym.grasping.hand_closure.internal_forces": dict(grasp=models.two_finger_disk()),
    "graspsym.grasping.hand_closure.actuation": dict(grasp=models.two_finger_disk()),
    "graspsym.grasping.friction.friction_threshold": dict(grasp=disk),
    "graspsym.grasping.friction.friction_bounds": dict(grasp=disk),
    "graspsym.grasping.friction.squeeze_to_hold": dict(grasp=disk, w_ext=[0, -1, 0], mu=2),
    "graspsym.hands.urdf.load_urdf": dict(source=gs.urdf.ALLEGRO_URDF),
    "graspsym.hands.mjcf.load_mjcf": dict(source=__import__("graspsym.hands.mjcf").hands.mjcf.ADROIT_MJCF, tips=["thdistal"]),
    "graspsym.grasping.optimal_forces.optimal_forces": dict(grasp=disk, w_ext=[0, -1, 0], mu=2),
    "graspsym.kinematics.curvature.Surface": dict(kind="disk", k=1),
    "graspsym.kinematics.curvature.Surface.disk": dict(r=2), "graspsym.kinematics.curvature.Surface.sphere": dict(r=2),
    "graspsym.kinematics.curvature.Surface.hollow": dict(r=2), "graspsym.kinematics.curvature.Surface.curved": dict(k=-1),
    "graspsym.kinematics.curvature.Surface.cylinder": dict(r=1, axis=(0, 0, 1)),
    "graspsym.kinematics.curvature.Surface.principal_curvatures": dict(k1=1, k2=2, direction=(1, 0, 0)),
    "graspsym.kinematics.curvature.Surface.subs": dict(values={rpos: 1}),
    "graspsym.kinematics.curvature.Surface.moved": dict(Rm=sp.eye(3)),
    "graspsym.kinematics.curvature.Surface.form": dict(n=sp.Matrix([1, 0, 0]), T=sp.Matrix([[0, 0], [1, 0], [0, 1]]), planar=False),
    "graspsym.grasping.immobilisation.immobility": dict(grasp=sq4),
    "graspsym.grasping.design_range.immobility_range": dict(grasp=models.square_four_fingers(rpos), symbol=rpos),
    "graspsym.grasping.second_order.second_order_motion": dict(grasp=sq4, twist=[0, 0, 1]),
    "graspsym.grasping.second_order.SecondOrderMotion.second_order": dict(contact=1),
    "graspsym.kinematics.contacts.ContactModel.parse": dict(value="HF"),
    "graspsym.kinematics.joints.JointKind.parse": dict(value="R"),
    "graspsym.kinematics.linkage.PlanarLinkage.assemble": "skip: needs joints (tests/kinematics/test_linkage.py)",
    "graspsym.numeric.codegen.c_source": dict(M=sp.Matrix([[q1]]), symbols=[q1]),
    "graspsym.numeric.codegen.compile_c": "skip: compiles C (slow); c_source is its front end",
    "graspsym.numeric.codegen.output_array": "skip: internal to compile_c",
    "graspsym.printing.typeset.width": dict(latex="x^2"),
    "graspsym.printing.typeset.matrix_width": dict(column_widths=[10, 20]),
    "graspsym.printing.printers.latex": dict(expr=q1 ** 2),
    "graspsym.kinematics.spatial.skew": dict(r=(1, 2, 3)),
    "graspsym.kinematics.spatial.rot_x": dict(theta=q1), "graspsym.kinematics.spatial.rot_y": dict(theta=q1),
    "graspsym.kinematics.spatial.rot_z": dict(theta=q1),
    "graspsym.kinematics.spatial.rot_axis": dict(axis=(0, 0, 1), theta=q1),
    "graspsym.kinematics.spatial.transform": dict(R=sp.eye(3), p=(1, 2, 3)),
    "graspsym.kinematics.spatial.transform_parts": dict(T=sp.eye(4)),
    "graspsym.kinematics.spatial.apply_transform": dict(T=sp.eye(4), point=(1, 2, 3)),
    "graspsym.kinematics.spatial.P_matrix": dict(c=(1, 0, 0), p=(0, 0, 0)),
    "graspsym.kinematics.spatial.R_bar": dict(R=sp.eye(3)),
    "graspsym.kinematics.spatial.embed_point": dict(p2=(1, 2)),
    "graspsym.kinematics.spatial.perpendicular_pair": dict(u=(0, 0, 1)),
    "graspsym.kinematics.spatial.default_tangent": dict(n=(0, 0, 1)),
    "graspsym.kinematics.spatial.contact_frame": dict(n=(0, 0, 1), t=(1, 0, 0)),
    "graspsym.kinematics.spatial.unit_vector": dict(v=(0, 0, 2), name="v"),
    "graspsym.kinematics.spatial.matmul": ("args", [sp.eye(2), sp.Matrix([[1, 2], [3, 4]])]),
    "graspsym.kinematics.joints.Joint": dict(kind="R", a="ground", b="x", planar=True, point=(0, 0)),
    "graspsym.kinematics.curvature.tangent_forms": dict(object_surface=Surface.disk(1), finger_surface=Surface.point(),
                                                        n=sp.Matrix([1, 0, 0]), R=sp.eye(3), planar=False),
    "graspsym.kinematics.curvature.contact_hessian": dict(contact=sq4.contacts[0], p=(0, 0)),
    "graspsym.kinematics.curvature.screw_acceleration": dict(nu=[0, 0, 1], planar=True),
    "graspsym.kinematics.curvature.relative_curvature": dict(KB=sp.Matrix([[1]]), KA=sp.Matrix([[2]])),
    "graspsym.grasping.second_order.normal_wrenches": dict(grasp=sq4),
    "graspsym.grasping.second_order.hessians": dict(grasp=sq4),
    "graspsym.grasping.second_order.check_outline": dict(grasp=sq4),
    "graspsym.kinematics.dof.joint_freedoms": dict(joint="R"),
    "graspsym.kinematics.linkage.PlanarLinkage": dict(bodies=["a", "b"]),
    "graspsym.kinematics.linkage.PlanarLinkage.add_body": dict(name="c"),
    "graspsym.kinematics.linkage.PlanarLinkage.add_joint": dict(kind="R", a="ground", b="a", at_a=(0, 0), at_b=(0, 0)),
    "graspsym.hands.urdf.to_urdf": dict(hand=gs.catalogue.paradigmatic_hand()),
    "graspsym.hands.urdf.urdf_tag": dict(finger=gs.Finger.planar([1], [q1]), k=0),
    "graspsym.hands.catalogue.barrett_hand": dict(dims=None),
    "graspsym.hands.catalogue.cayley_rotation": dict(R=sp.eye(3)),
    "graspsym.grasping.shapes.Sphere": dict(center=(0, 0, 0), radius=5),
    "graspsym.grasping.shapes.Sphere.through": dict(points=[(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, 0, 1)]),
    "graspsym.grasping.shapes.Sphere.direction": dict(point=(3, 4, 0)), "graspsym.grasping.shapes.Sphere.normal": dict(point=(3, 4, 0)),
    "graspsym.grasping.shapes.Box": dict(center=(0, 0, 0), half=(1, 2, 3)),
    "graspsym.grasping.shapes.Box.direction": dict(point=(R(1, 2), -2, 1)), "graspsym.grasping.shapes.Box.normal": dict(point=(R(1, 2), -2, 1)),
    "graspsym.grasping.shapes.Cylinder": dict(center=(0, 0, 0), axis=(0, 0, 2), radius=5, half_length=4),
    "graspsym.grasping.shapes.Cylinder.direction": dict(point=(5, 0, 1)), "graspsym.grasping.shapes.Cylinder.normal": dict(point=(5, 0, 1)),
    "graspsym.grasping.shapes.AimedAt": dict(center=(0, 0, 0)),
    "graspsym.grasping.shapes.AimedAt.direction": dict(point=(1, 0, 0)), "graspsym.grasping.shapes.AimedAt.normal": dict(point=(1, 0, 0)),
    "graspsym.grasping.shapes.grasp_at_tips": dict(hand=gs.catalogue.paradigmatic_hand(), shape=gs.shapes.AimedAt((-8, 110, -53)), model="HF", posture="curled", symbolic=False, rational=1e-6),
    "graspsym.grasping.shapes.rational_direction": dict(v=(0.6, 0.8, 0), within=1e-6),
    "graspsym.grasping.constraints.world_constraints": dict(grasp=disk),
    "graspsym.grasping.cones.circle_points": dict(m=8),
    "graspsym.grasping.statics.Equilibrium.general": dict(y=None),
    "graspsym.grasping.statics.force_labels": dict(grasp=disk),
    "graspsym.grasping.quality.singular_values": dict(M=sp.Matrix([[1, 0], [0, 2]])),
    "graspsym.grasping.quality.sigma_min": dict(M=sp.Matrix([[1, 0], [0, 2]])),
    "graspsym.grasping.quality.isotropy": dict(M=sp.Matrix([[1, 0], [0, 2]])),
    "graspsym.grasping.quality.ellipsoid_volume": dict(M=sp.Matrix([[1, 0], [0, 2]])),
    "graspsym.grasping.quality.manipulability": dict(grasp=models.two_finger_disk()),
    "graspsym.grasping.quality.ferrari_canny": dict(grasp=disk, mu=R(1, 2)),
    "graspsym.grasping.quality.epsilon": "skip: an alias of ferrari_canny",
    "graspsym.grasping.quality.wrench_space": dict(grasp=disk, mu=R(1, 2)),
    "graspsym.grasping.quality.wrench_space_volume": dict(grasp=disk, mu=R(1, 2)),
    "graspsym.grasping.quality.primitive_wrenches": dict(grasp=disk, mu=R(1, 2)),
    "graspsym.grasping.quality.characteristic_length": dict(grasp=disk),
    "graspsym.grasping.quality.scaled_grasp_matrix": dict(grasp=disk),
    "graspsym.grasping.compliance.contact_stiffness": dict(grasp=models.two_finger_disk(), K_c=10),
    "graspsym.grasping.compliance.joint_stiffness": dict(grasp=models.two_finger_disk(), K_q=2),
    "graspsym.grasping.compliance.grasp_stiffness": dict(grasp=models.two_finger_disk(), K_c=10, K_q=2),
    "graspsym.grasping.compliance.synergy_stiffness": dict(grasp=models.two_finger_disk(), K_q=2, S=sp.Matrix([1, 1, 1, 1]), K_z=1),
    "graspsym.grasping.compliance.object_stiffness": dict(grasp=models.two_finger_disk(), K_c=10, K_q=2),
    "graspsym.grasping.compliance.quasi_static": dict(grasp=models.two_finger_disk(), K_c=10, K_q=2, dq_r=(1, -1, 2, 0), dw=(1, 2, -1)),
    "graspsym.teaching.plotting.curvature.draw_curvature": dict(grasp=models.ellipse_pinch(), outline=None, twist=[0, 0, 1]),
    "graspsym.teaching.plotting.curvature.plot_distances": dict(grasp=sq4, twist=[0, 0, 1]),
    "graspsym.teaching.plotting.curvature.plot_design_range": dict(upper=3),
    "graspsym.teaching.plotting.measures.draw_ellipse": dict(ax=_plane_ax, M=sp.Matrix([[1, 0], [0, 2]]), centre=(0, 0)),
    "graspsym.teaching.plotting.measures.draw_ellipsoid": dict(ax=_ax3, M=sp.Matrix([[1, 0, 0], [0, 2, 0], [0, 0, 3]]), centre=(0, 0, 0)),
    "graspsym.teaching.plotting.mechanisms.draw_mechanism": dict(mech=models.four_bar()),
    "graspsym.teaching.plotting.grasps.draw_grasp": dict(grasp=disk, mu=R(1, 2)),
    "graspsym.teaching.plotting.spatial.draw_spatial": dict(obj=models.three_finger_sphere("HF"), mu=R(1, 2)),
    "graspsym.teaching.plotting.measures.draw_wrench_space": dict(grasp=disk, mu=R(1, 2)),
    "graspsym.teaching.plotting.canvas.figure_grid": dict(n=2),
    "graspsym.teaching.plotting.measures.plot_measure": dict(M=sp.Matrix([[sp.cos(q1), 1]]), q=q1, samples=20),
    "graspsym.teaching.plotting.sections.draw_section": dict(grasp=models.basketball_palming(), points=[("z", (2, 0, 1))]),
    "graspsym.teaching.interactive.explore": "skip: a widget",
    "graspsym.teaching.interactive.reading": dict(system=models.two_finger_disk(symbolic=True), values={}),
    "graspsym.teaching.interactive.frames": dict(n=3),
    "graspsym.teaching.book.core.Exercise": "skip: exercises are defined in the book, not by users",
    "graspsym.teaching.book.core.Exercise.variant": dict(seed=1),
    "graspsym.teaching.book.core.Exercise.ask": dict(seed=None),
    "graspsym.teaching.book.core.Exercise.answer": dict(seed=None),
    "graspsym.teaching.book.core.Exercise.solution": dict(seed=None),
    "graspsym.teaching.book.core.Exercise.residuals": "skip: property exercises only",
    "graspsym.teaching.exercise_book.solution": dict(key="08-disk-threshold"),
    "graspsym.teaching.exercise_book.exercise": dict(key="08-disk-threshold"),
    "graspsym.teaching.exercise_book.variant": dict(key="08-disk-threshold"),
    "graspsym.teaching.book.leaks.leaked_answers": dict(text="x", lecture=8),
    "graspsym.teaching.book.leaks.printed_forms": dict(value=R(1, 3)),
    "graspsym.teaching.book.core.student_seed": dict(student="s1"),
    "graspsym.teaching.book.sheets.notebook_cells": dict(key="08-disk-threshold"),
    "graspsym.teaching.book.number": dict(key="08-disk-threshold"),
    "graspsym.teaching.exercises.check": dict(answer=R(1, 3), expected="08-disk-threshold"),
    "graspsym.teaching.answers.comparing.same_span": dict(A=sp.Matrix([[1, 0]]), B=sp.Matrix([[2, 0]])),
    "graspsym.teaching.exercises.Verdict": dict(ok=True, message="m"),
    "graspsym.numeric.evaluate.numeric_nullspace": dict(M=sp.Matrix([[1, 0]])),
    "graspsym.numeric.evaluate.compile_matrix": dict(M=sp.Matrix([[sp.cos(q1)]])),
    "graspsym.numeric.evaluate.compile_batch": dict(M=sp.Matrix([[sp.cos(q1)]])),
    "graspsym.numeric.evaluate.lambdify_args": dict(M=sp.Matrix([[sp.cos(q1)]]), symbols=[q1]),
    "graspsym.numeric.evaluate.random_configuration": dict(symbols=[q1]),
    "graspsym.numeric.evaluate.svd_crosscheck": dict(M=sp.Matrix([[q1, 1]]), ns=gs.nullspace(sp.Matrix([[q1, 1]]))),
    "graspsym.algebra.fourier.readable_matrix": dict(M=sp.Matrix([[sp.sin(q1) * sp.cos(q2)]])),
    "graspsym.algebra.fourier.sum_of_angles": dict(expr=sp.sin(q1) * sp.cos(q2)),
    "graspsym.algebra.identities.is_zero": dict(expr=sp.sin(q1) ** 2 + sp.cos(q1) ** 2 - 1),
    "graspsym.algebra.identities.reduce_trig": dict(expr=sp.sin(q1) ** 2 + sp.cos(q1) ** 2),
    "graspsym.algebra.fourier.readable": dict(expr=sp.sin(q1) * sp.cos(q2)),
    "graspsym.teaching.answers.reading.parse_answer": dict(text="1/3"),
    "graspsym.teaching.answers.reading.read_answer": dict(answer="1/3", names={}),
    "graspsym.teaching.models.mechanisms.spatial_four_r": dict(),
}
# (the models: their defaults are the baseline)


def _instances():
    """Owner class → a way to make a ready instance (for methods)."""
    from graspsym import shapes, statics
    from graspsym.teaching import book
    out = {
        gs.Contact: lambda: disk.contacts[0],
        gs.Finger: lambda: gs.Finger.planar([1, 1], [q1, q2]),
        gs.Hand: lambda: gs.catalogue.paradigmatic_hand(),
        gs.Grasp: lambda: models.two_finger_disk(),
        gs.GraspAnalysis: lambda: gs.analyze(disk),
        gs.FrictionCone: lambda: gs.FrictionCone("HF", R(1, 2)),
        Surface: lambda: Surface.disk(rpos),
        gs.Mechanism: lambda: models.four_bar(),
        gs.Nullspace: lambda: gs.nullspace(sp.Matrix([[q1, 1]])),
        gs.GrublerCount: lambda: gs.grubler(4, ["R"] * 4, planar=True),
        gs.Immobility: lambda: gs.immobility(sq4),
        gs.ImmobilityRange: lambda: gs.immobility_range(models.square_four_fingers(rpos), rpos),
        gs.SecondOrderMotion: lambda: gs.second_order_motion(models.disk_three_fingers(), [0, 0, 1]),
        shapes.Sphere: lambda: shapes.Sphere((0, 0, 0), 5),
        shapes.Box: lambda: shapes.Box((0, 0, 0), (1, 2, 3)),
        shapes.Cylinder: lambda: shapes.Cylinder((0, 0, 0), (0, 0, 2), 5, half_length=4),
        shapes.AimedAt: lambda: shapes.AimedAt((0, 0, 0)),
        statics.Equilibrium: lambda: gs.equilibrium(disk, [0, -1, 0]),
        book.core.Exercise: lambda: book.EXERCISES["08-disk-threshold"],
        gs.kinematics.linkage.PlanarLinkage: lambda: gs.kinematics.linkage.PlanarLinkage(["a", "b"]),
        gs.ContactModel: lambda: gs.HF,
        gs.JointKind: lambda: list(gs.JointKind)[0],
    }
    return out


def payload(tag):
    return f"__import__('probe_marker').hit({tag!r})"


def shapes_of(value, tag):
    """(shape name, value with the payload in it): the payload in the place of ``value``."""
    P = payload(tag)
    yield "str", P
    yield "tuple1", (P,)                 # strict sympify (and Expr arithmetic) turn a tuple into Tuple(*map(sympify, ...))
    yield "set", {P}
    yield "list-of-tuple", [(P,), 0, 0]
    yield "dict-tuple-value", {q1: (P,)}
    if isinstance(value, (list, tuple)) and value:
        first = value[0]
        if isinstance(first, (list, tuple)) and first:
            yield "nested", type(value)([type(first)([P] + list(first[1:]))] + list(value[1:]))
        yield "list", type(value)([P] + list(value[1:]))
    elif isinstance(value, sp.MatrixBase):
        rows = value.tolist()
        rows[0][0] = P
        yield "matrix-as-lists", rows
        yield "ndarray", np.array(rows, dtype=object)
    elif isinstance(value, dict):
        if value:
            yield "dict-value", {**value, next(iter(value)): P}
        yield "dict-value-q1", {**value, q1: P}
        yield "dict-key", {P: 1}
    elif value is None or isinstance(value, (int, float, sp.Basic)):
        yield "list2", [P, 0]
        yield "list3", [P, 0, 0]
        yield "matrix2", [[P, 0], [0, 1]]
        yield "dict-value-q1", {q1: P}
        yield "dict-key", {P: 1}


class Timeout(Exception):
    pass


def _alarm(*_):
    raise Timeout()


def call(fn, args=(), kwargs=None, limit=20):
    """(result, None) or (None, the exception or "TIMEOUT")."""
    kwargs = {k: (v() if k == "ax" and callable(v) else v) for k, v in (kwargs or {}).items()}
    signal.alarm(limit)
    try:
        return fn(*args, **kwargs), None
    except Timeout:
        return None, "TIMEOUT"
    except Exception as exc:           # noqa: BLE001 -- classifying every error is the point
        return None, exc
    finally:
        signal.alarm(0)
        plt.close("all")


def baseline_for(qual, fn):
    """A skip reason (str), ("args", [...]) for a *args function, or the keyword arguments of a working call."""
    ov = OVERRIDES.get(qual)
    if isinstance(ov, (str, tuple)):
        return ov
    if isinstance(fn, type) and issubclass(fn, enum.Enum):
        return "skip: an Enum (its functional API is Python's)"
    kw = dict(ov or {})
    for p in inspect.signature(fn).parameters.values():
        if p.name in kw or p.name == "self" or p.name.startswith("_") or p.default is not p.empty \
                or p.kind in (p.VAR_POSITIONAL, p.VAR_KEYWORD):
            continue
        kw[p.name] = POOL[p.name]() if p.name in POOL else None
    return kw


def classify(err, param):
    if err is None:
        return "accepted"
    if err == "TIMEOUT":
        return "timeout"
    if isinstance(err, errors.GraspsymError):
        return type(err).__name__ + ("" if param in str(err) else " (param not named)")
    return "foreign:" + type(err).__name__


def probe(qual, target, baseline, where, counter):
    """The record of one entry point: its probes, each {param, shape, outcome, msg[, stack]}."""
    if isinstance(baseline, tuple):                      # a *args function: probe each position
        args, kwargs = baseline[1], {}
        slots = [(f"*{i}", v) for i, v in enumerate(args)]
    else:
        args, kwargs = [], baseline
        slots = [(k, v) for k, v in kwargs.items() if k != "ax"]
        slots += [(p.name, None) for p in inspect.signature(target).parameters.values()
                  if p.name not in kwargs and p.name != "self" and not p.name.startswith("_")
                  and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)]
    _, err = call(target, args, kwargs)
    if err is not None:
        return dict(qual=qual, status=f"baseline failed: {err!r}"[:300])
    rec = dict(qual=qual, probes=[])
    for pname, value in slots:
        for shape, _ in list(shapes_of(value, "")):
            tag = str(next(counter))
            bad = dict(shapes_of(value, tag))[shape]
            if pname.startswith("*"):
                i = int(pname[1:])
                _, err = call(target, args[:i] + [bad] + args[i + 1:])
            else:
                _, err = call(target, (), {**kwargs, pname: bad})
            hit = os.path.join(where, f"hit_{tag}.json")
            p = dict(param=pname, shape=shape, outcome=classify(err, pname.lstrip("*")), msg=str(err)[:160])
            if os.path.exists(hit):
                p["outcome"] = "PAYLOAD RAN"
                p["stack"] = json.load(open(hit))
            rec["probes"].append(p)
    return rec


def summary(results) -> dict:
    """Counts over all entry points, and the foreign / unnamed / payload-run outcomes by entry point."""
    total = collections.Counter()
    by_entry = {}
    for rec in results:
        probes = rec.get("probes")
        if probes is None:
            total["skipped" if rec["status"].startswith("skip") else "baseline failed"] += 1
            continue
        total["entry points"] += 1
        total["probes"] += len(probes)
        kinds = collections.Counter("payloads run" if p["outcome"] == "PAYLOAD RAN" else
                                    "foreign" if p["outcome"].startswith("foreign") else
                                    "unnamed" if "not named" in p["outcome"] else
                                    "timeouts" if p["outcome"] == "timeout" else "ok" for p in probes)
        total.update({k: v for k, v in kinds.items() if k != "ok"})
        bad = {k: v for k, v in kinds.items() if k != "ok"}
        if bad:
            by_entry[rec["qual"].removeprefix("graspsym.")] = bad
    return dict(total=dict(total), by_entry=by_entry)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--only", default="", help="probe only the entry points whose name contains this")
    ap.add_argument("--json", help="write every record here")
    ap.add_argument("--strict", action="store_true", help="exit 1 also when a foreign error remains")
    a = ap.parse_args()
    where = tempfile.mkdtemp(prefix="graspsym-probe-")
    os.environ["GRASPSYM_PROBE_DIR"] = where
    signal.signal(signal.SIGALRM, _alarm)
    instances, counter, results = _instances(), iter(range(10 ** 9)), []
    try:
        for qual, fn, owner, kind in entry_points():
            if a.only not in qual:
                continue
            baseline = baseline_for(qual, fn)
            if isinstance(baseline, str):
                results.append(dict(qual=qual, status=baseline))
                continue
            target = fn
            if kind == "method":
                obj, err = call(instances[owner]) if owner in instances else (None, "no instance")
                if err is not None:
                    results.append(dict(qual=qual, status=f"baseline failed: instance: {err}"[:300]))
                    continue
                target = getattr(obj, fn.__name__)
            results.append(probe(qual, target, baseline, where, counter))
    finally:
        shutil.rmtree(where, ignore_errors=True)
    if a.json:
        with open(a.json, "w") as fh:
            json.dump(results, fh, indent=1, default=str)
    s = summary(results)
    for qual, bad in sorted(s["by_entry"].items()):
        print(f"  {qual}: " + ", ".join(f"{v} {k}" for k, v in sorted(bad.items())))
    for rec in results:
        if rec.get("status", "").startswith("baseline failed"):
            print(f"  not probed, {rec['qual']}: {rec['status']}")
    for rec in results:
        for p in rec.get("probes", []):
            if p["outcome"] == "PAYLOAD RAN":
                print(f"  PAYLOAD RAN: {rec['qual']}({p['param']}={p['shape']}) via {' > '.join(p['stack'])}")
    print(", ".join(f"{k}: {v}" for k, v in s["total"].items()))
    t = s["total"]
    return 1 if t.get("payloads run") or (a.strict and t.get("foreign")) else 0


if __name__ == "__main__":
    sys.exit(main())
