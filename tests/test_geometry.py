"""Tests for aci_cli.geometry: yaws, poses, rotation vectors and the +z alignment quaternion."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pybullet as pb
import pytest

from aci_cli.geometry import pose_matrix, quat_z_to, rotation_vector, wrap_angle, yaw_matrix, yaw_of


@pytest.mark.parametrize("angle", [0.0, 1.0, math.pi, -math.pi + 1e-9, 3 * math.pi / 2, -7.0])
def test_wrap_angle_lands_in_the_half_open_interval(angle):
    wrapped = wrap_angle(angle)
    assert -math.pi < wrapped <= math.pi + 1e-12
    assert math.cos(wrapped) == pytest.approx(math.cos(angle))
    assert math.sin(wrapped) == pytest.approx(math.sin(angle))


def test_yaw_matrix_is_the_rotation_about_z_and_yaw_of_inverts_it():
    R = yaw_matrix(0.7)
    np.testing.assert_allclose(R @ [1.0, 0.0, 0.0], [math.cos(0.7), math.sin(0.7), 0.0], atol=1e-15)
    np.testing.assert_allclose(R @ [0.0, 0.0, 1.0], [0.0, 0.0, 1.0])
    np.testing.assert_allclose(R, pin.exp3(np.array([0.0, 0.0, 0.7])), atol=1e-15)
    assert yaw_of(R) == pytest.approx(0.7)


def test_pose_matrix_places_rotation_and_translation():
    T = pose_matrix([1.0, 2.0, 3.0], yaw_matrix(0.3))
    np.testing.assert_allclose(T @ [1.0, 0.0, 0.0, 1.0], [1.0 + math.cos(0.3), 2.0 + math.sin(0.3), 3.0, 1.0])


def test_rotation_vector_of_a_matrix_and_of_its_quaternion_agree():
    phi = np.array([0.3, -1.1, 0.6])
    R = pin.exp3(phi)
    np.testing.assert_allclose(rotation_vector(R), phi, atol=1e-12)
    quat = pb.getQuaternionFromAxisAngle((phi / np.linalg.norm(phi)).tolist(), float(np.linalg.norm(phi)))
    np.testing.assert_allclose(rotation_vector(quat), phi, atol=1e-7)  # PyBullet's float precision
    np.testing.assert_allclose(rotation_vector(np.eye(3)), np.zeros(3))


def test_rotation_vector_of_a_quaternion_is_the_same_from_a_tuple_a_list_and_an_array():
    quat = pb.getQuaternionFromAxisAngle([0.2, -0.5, 0.84], 2.9)
    expected = pin.log3(pin.Quaternion(np.array(quat)))
    for given in (quat, list(quat), np.array(quat)):
        assert np.array_equal(rotation_vector(given), expected)


@pytest.mark.parametrize("direction", [[1.0, 0.0, 0.0], [0.3, -0.4, 0.5], [0.0, 0.0, 2.0], [0.0, 0.0, -1.0]])
def test_quat_z_to_takes_z_onto_the_direction(direction):
    q = quat_z_to(direction)
    R = np.array(pb.getMatrixFromQuaternion(q)).reshape(3, 3)
    d = np.asarray(direction) / np.linalg.norm(direction)
    np.testing.assert_allclose(R @ [0.0, 0.0, 1.0], d, atol=1e-9)
