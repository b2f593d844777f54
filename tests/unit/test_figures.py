"""Figures draw exactly the stored columns; every file is written; the report's links resolve."""

import re
from pathlib import Path

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
import pytest
from typer.testing import CliRunner

from auvbench.cli import app
from auvbench.report import figures
from auvbench.report.cases import figure_context, load_case

SHORT = ["--set", "case1.duration=20.0", "--set", "case2.duration=20.0"]


@pytest.fixture(scope="module")
def out(tmp_path_factory):
    out = tmp_path_factory.mktemp("results")
    res = CliRunner().invoke(app, ["run", "all", "--method", "all", "--out", str(out), "--figures", *SHORT])
    assert res.exit_code == 0, res.output
    return out


@pytest.fixture
def case2(out):
    trajs = load_case(out, "case2")
    return trajs, figure_context(out, "case2", trajs)


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def test_agg_backend():
    assert matplotlib.get_backend().lower() == "agg"


def _lines(fig, label):
    return [ln for ax in fig.axes for ln in ax.get_lines() if ln.get_label() == label]


def test_errors_figure_plots_the_stored_columns(case2):
    trajs, ctx = case2
    fig = figures.fig_errors(trajs, "case2", ctx)
    for ax, col in zip(fig.axes, ("x_e", "y_e", "z_e"), strict=True):
        for m, df in trajs.items():
            (line,) = [ln for ln in ax.get_lines() if ln.get_label() == figures.label(m)]
            np.testing.assert_array_equal(line.get_xdata(), df["t"].to_numpy())
            np.testing.assert_array_equal(line.get_ydata(), df[col].to_numpy())
        assert ax.get_ylabel().endswith("(m)")
    assert fig.axes[-1].get_xlabel() == "t (s)"


@pytest.mark.parametrize(
    "draw,columns",
    [
        (figures.fig_velocities, ("u_r", "v_r", "w_r")),
        (figures.fig_rates, ("q", "r")),
        (figures.fig_inputs, ("X_tau", "M_tau", "N_tau")),
    ],
)
def test_time_figures_plot_the_stored_columns(case2, draw, columns):
    trajs, ctx = case2
    fig = draw(trajs, "case2", ctx)
    for ax, col in zip(fig.axes, columns, strict=True):
        for m, df in trajs.items():
            (line,) = [ln for ln in ax.get_lines() if ln.get_label() == figures.label(m)]
            np.testing.assert_array_equal(line.get_ydata(), df[col].to_numpy())


def test_one_style_per_method_across_figures(case2):
    trajs, ctx = case2
    seen = {}
    for name, draw in figures.DRAW.items():
        fig = draw(trajs, "case2", ctx)
        for m in trajs:
            for ln in _lines(fig, figures.label(m)):
                key = (ln.get_color(), ln.get_linestyle())
                assert seen.setdefault(m, key) == key, (name, m)
        plt.close(fig)
    assert len(set(seen.values())) == len(seen)


def test_heading_and_pitch_in_degrees(case2):
    trajs, ctx = case2
    fig = figures.fig_heading(trajs, "case2", ctx)
    ax = fig.axes[3]  # IV NDO-ABSC
    df = trajs["ndo-absc"]
    (psi,) = [ln for ln in ax.get_lines() if ln.get_label() == figures.label("ndo-absc")]
    (psi_d,) = [ln for ln in ax.get_lines() if ln.get_label() == "desired (psi_d)"]
    np.testing.assert_allclose(psi.get_ydata(), np.degrees(df["psi"].to_numpy()))
    np.testing.assert_allclose(psi_d.get_ydata(), np.degrees(df["psi_d"].to_numpy()))
    fig = figures.fig_pitch(trajs, "case2", ctx)
    (theta,) = [ln for ln in fig.axes[0].get_lines() if ln.get_label() == figures.label("alos-bs")]
    np.testing.assert_allclose(theta.get_ydata(), np.degrees(trajs["alos-bs"]["theta"].to_numpy()))


def test_angle_estimates_alos_and_ilos_equivalents(case2):
    trajs, ctx = case2
    fig = figures.fig_angle_estimates(trajs, "case2", ctx)
    top, bottom = fig.axes
    (a_hat,) = [ln for ln in top.get_lines() if ln.get_label() == figures.label("ndo-absc")]
    np.testing.assert_allclose(a_hat.get_ydata(), np.degrees(trajs["ndo-absc"]["alpha_hat"].to_numpy()))
    (ref,) = [ln for ln in top.get_lines() if ln.get_label().startswith("true")]
    np.testing.assert_allclose(ref.get_ydata(), -np.degrees(trajs["alos-bs"]["alpha"].to_numpy()))
    sigma_y, sigma_z, delta = ctx["ilos"]["ilos-ndobs"]
    assert (sigma_y, sigma_z) == (0.3, 0.3) and delta == pytest.approx(2.5 * 1.71)
    (b_eq,) = [ln for ln in bottom.get_lines() if ln.get_label().startswith(figures.label("ilos-ndobs"))]
    df = trajs["ilos-ndobs"]
    np.testing.assert_allclose(b_eq.get_ydata(), np.degrees(np.arctan(0.3 * df["y_i"].to_numpy() / delta)))
    assert "sign slip" in top.get_title(loc="left")
    assert not [ln for ln in top.get_lines() if ln.get_label() == figures.label("los-ndobs")]  # LOS has no estimate


def test_disturbance_figure_shows_observer_methods_against_the_truth(case2):
    trajs, ctx = case2
    fig = figures.fig_disturbances(trajs, "case2", ctx)
    labels = {ln.get_label() for ln in fig.axes[0].get_lines()}
    assert figures.label("alos-bs") not in labels  # no observer: its estimates are all zero
    (true_q,) = [ln for ln in fig.axes[1].get_lines() if ln.get_label() == "true"]
    np.testing.assert_array_equal(true_q.get_ydata(), trajs["ilos-ndobs"]["tau_q"].to_numpy())


def test_path_figures_draw_the_desired_path(case2):
    trajs, ctx = case2
    fig = figures.fig_path_projections(trajs, "case2", ctx)
    (desired,) = [ln for ln in fig.axes[0].get_lines() if ln.get_label() == "desired path"]
    x, y = desired.get_xdata(), desired.get_ydata()
    np.testing.assert_allclose(y, 50.0 * np.sin(np.pi * x / 50.0), atol=1e-9)  # eq (37)
    df = trajs["ndo-absc"]
    (iv,) = [ln for ln in fig.axes[1].get_lines() if ln.get_label() == figures.label("ndo-absc")]
    np.testing.assert_array_equal(iv.get_ydata(), df["z"].to_numpy())
    fig3 = figures.fig_path_3d(trajs, "case2", ctx)
    assert fig3.axes[0].get_zlabel() == "z (m, down)"


def test_every_figure_file_is_written(out):
    for case in ("case1", "case2"):
        folder = out / case / "figures"
        assert sorted(p.stem for p in folder.glob("*.png")) == sorted(figures.FIGURES)
    assert plt.get_fignums() == []  # draw_case closes what it drew


def test_plot_command_formats_and_methods(out):
    res = CliRunner().invoke(
        app, ["plot", "case1", "--method", "ndo-absc,alos-bs", "--out", str(out), "--format", "pdf", "--format", "svg"]
    )
    assert res.exit_code == 0, res.output
    for name in figures.FIGURES:
        assert (out / "case1" / "figures" / f"{name}.pdf").read_bytes().startswith(b"%PDF")
        assert b"<svg" in (out / "case1" / "figures" / f"{name}.svg").read_bytes()[:500]


@pytest.mark.parametrize(
    "args,message",
    [
        (["plot", "case7"], "error: {out}: no stored runs for case 'case7'"),
        (["plot", "case1", "--method", "pid"], "error: {out}/case1: no stored run of method 'pid'"),
        (["plot", "case1", "--format", "jpg"], "error: --format: expected png, pdf or svg, got 'jpg'"),
    ],
)
def test_plot_errors(out, args, message):
    res = CliRunner().invoke(app, [*args, "--out", str(out)])
    assert res.exit_code == 2 and res.output.startswith(message.format(out=out)), res.output


def test_report_links_resolve_and_html_embeds_images(out):
    res = CliRunner().invoke(app, ["report", "--out", str(out)])
    assert res.exit_code == 0, res.output
    md = (out / "report.md").read_text()
    links = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", md)
    assert len(links) == 2 * len(figures.FIGURES)
    for link in links:
        assert (out / link).is_file(), link
    assert "Which of the paper's claims held" in md and "(paper 0.0753, " in md
    assert "config hash" in md and "standard" in md
    html = (out / "report.html").read_text()
    assert html.count("data:image/png;base64,") == len(links)
    assert 'src="case' not in html  # self-contained: no file references


def test_report_without_results(tmp_path):
    res = CliRunner().invoke(app, ["report", "--out", str(tmp_path)])
    assert res.exit_code == 2 and "no results found" in res.output


def test_figure_table_maps_every_drawing():
    assert set(figures.FIGURES) == set(figures.DRAW)
    assert Path(figures.__file__).name == "figures.py"
