"""Figures draw exactly the stored columns, with start-up panels, limits, switch marks and error panels."""

from pathlib import Path

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
import pytest
from typer.testing import CliRunner

from auvbench.cli import app
from auvbench.report import figures
from auvbench.report.cases import figure_context, load_case

#: 220 s: long enough for the start-up panels (> 30 s) and for case 2's switches at 100 s and 200 s.
SHORT = ["--set", "case1.duration=220.0", "--set", "case2.duration=220.0"]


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


def _line(ax, label):
    (line,) = [ln for ln in ax.get_lines() if ln.get_label() in (label, "_" + label)]
    return line


def _rows(fig):
    """The (start-up, main) axes pairs of a time figure, top to bottom."""
    axes = [ax for ax in fig.axes if ax.get_visible()]
    return list(zip(axes[0::2], axes[1::2], strict=True))


def _check_split(pair, t, y):
    """The start-up panel holds t <= T_START, the main panel t >= T_START: together, the stored column."""
    start, main = pair
    early, late = t <= figures.T_START, t >= figures.T_START
    return start, main, early, late


@pytest.mark.parametrize(
    "draw,columns",
    [
        (figures.fig_errors, ("x_e", "y_e", "z_e")),
        (figures.fig_velocities, ("u_r", "v_r", "w_r")),
        (figures.fig_rates, ("q", "r")),
        (figures.fig_inputs, ("X_tau", "M_tau", "N_tau")),
    ],
)
def test_time_figures_plot_the_stored_columns_in_two_panels(case2, draw, columns):
    trajs, ctx = case2
    fig = draw(trajs, "case2", ctx)
    rows = _rows(fig)
    assert len(rows) == len(columns)
    for (start, main), col in zip(rows, columns, strict=True):
        assert start.get_xlim() == (0.0, figures.T_START) and main.get_xlim()[0] == figures.T_START
        assert start.get_ylabel() == figures.LABELS[col] and "$" in start.get_ylabel()  # mathtext, with units
        for m, df in trajs.items():
            t, y = df["t"].to_numpy(), df[col].to_numpy()
            early, late = _line(start, figures.label(m)), _line(main, figures.label(m))
            np.testing.assert_array_equal(early.get_xdata(), t[t <= figures.T_START])
            np.testing.assert_array_equal(early.get_ydata(), y[t <= figures.T_START])
            np.testing.assert_array_equal(late.get_xdata(), t[t >= figures.T_START])
            np.testing.assert_array_equal(late.get_ydata(), y[t >= figures.T_START])
    assert rows[-1][1].get_xlabel() == "t (s)"


def test_inputs_draw_the_vehicles_actuator_limits(case2):
    trajs, ctx = case2
    assert ctx["limits"] == {"X": 59.0, "M": 15.0, "N": 15.0}  # from the vehicle file, through the manifest
    fig = figures.fig_inputs(trajs, "case2", ctx)
    for (start, main), key in zip(_rows(fig), "XMN", strict=True):
        for ax in (start, main):
            levels = sorted(
                ln.get_ydata()[0] for ln in ax.get_lines() if ln.get_label() in ("actuator limit", "_limit")
            )
            assert levels == [-ctx["limits"][key], ctx["limits"][key]]


def test_switch_times_are_marked_where_the_schedules_switch(case2):
    trajs, ctx = case2
    assert ctx["switches"] == [100.0, 200.0]
    fig = figures.fig_errors(trajs, "case2", ctx)
    for _, main in _rows(fig):
        marks = sorted(ln.get_xdata()[0] for ln in main.get_lines() if ln.get_label() in ("schedule switch", "_switch"))
        assert marks == [100.0, 200.0]


def test_disturbance_figure_draws_estimates_truth_and_the_estimation_error(case2):
    trajs, ctx = case2
    fig = figures.fig_disturbances(trajs, "case2", ctx)
    rows = _rows(fig)
    assert len(rows) == 6
    labels = {ln.get_label() for ax in fig.axes for ln in ax.get_lines()}
    assert figures.label("alos-bs") not in labels  # no observer: its estimates are all zero
    df = trajs["ndo-absc"]
    t = df["t"].to_numpy()
    late = t >= figures.T_START
    true_q = _line(rows[1][1], "true")
    np.testing.assert_array_equal(true_q.get_ydata(), trajs["los-ndobs"]["tau_q"].to_numpy()[late])
    error_r = _line(rows[5][1], figures.label("ndo-absc"))
    np.testing.assert_allclose(error_r.get_ydata(), (df["tau_hat_r"] - df["tau_r"]).to_numpy()[late])


def test_heading_shows_each_method_against_its_command_on_one_range_and_the_error(case2):
    trajs, ctx = case2
    fig = figures.fig_heading(trajs, "case2", ctx)
    tops = fig.axes[:4]
    assert len({ax.get_ylim() for ax in tops}) == 1  # the per-method panels share their y-range
    df = trajs["ndo-absc"]
    np.testing.assert_allclose(_line(tops[3], figures.label("ndo-absc")).get_ydata(), np.degrees(df["psi"]))
    command = _line(tops[3], r"command $\psi_d$")
    np.testing.assert_allclose(command.get_ydata(), np.degrees(df["psi_d"]))
    assert command.get_zorder() > _line(tops[3], figures.label("ndo-absc")).get_zorder()  # not hidden
    main = fig.axes[-1]
    err = _line(main, figures.label("ndo-absc")).get_ydata()
    t = df["t"].to_numpy()
    want = np.degrees((df["psi"] - df["psi_d"] + np.pi) % (2 * np.pi) - np.pi).to_numpy()[t >= figures.T_START]
    np.testing.assert_allclose(err, want)


def test_angle_estimates_alos_and_ilos_equivalents(case2):
    trajs, ctx = case2
    fig = figures.fig_angle_estimates(trajs, "case2", ctx)
    (_, top), (_, bottom) = _rows(fig)
    t = trajs["ndo-absc"]["t"].to_numpy()
    late = t >= figures.T_START
    a_hat = _line(top, figures.label("ndo-absc"))
    np.testing.assert_allclose(a_hat.get_ydata(), np.degrees(trajs["ndo-absc"]["alpha_hat"].to_numpy())[late])
    (ref,) = [ln for ln in top.get_lines() if ln.get_label().startswith("true")]
    np.testing.assert_allclose(ref.get_ydata(), -np.degrees(trajs["alos-bs"]["alpha"].to_numpy())[late])
    sigma_y, sigma_z, delta = ctx["ilos"]["ilos-ndobs"]
    assert (sigma_y, sigma_z) == (0.3, 0.3) and delta == pytest.approx(2.5 * 1.71)
    (b_eq,) = [ln for ln in bottom.get_lines() if ln.get_label().startswith(figures.label("ilos-ndobs"))]
    df = trajs["ilos-ndobs"]
    want = np.degrees(np.arctan(0.3 * df["y_i"].to_numpy() / delta))[late]
    np.testing.assert_allclose(b_eq.get_ydata(), want)
    assert not [ln for ln in top.get_lines() if ln.get_label() == figures.label("los-ndobs")]  # LOS has no estimate


def test_path_figures_draw_the_desired_path_and_the_errors_along_it(case2):
    trajs, ctx = case2
    fig = figures.fig_path_projections(trajs, "case2", ctx)
    xy, ye_s, xz, ze_s = fig.axes
    desired = _line(xy, "desired path")
    x, y = desired.get_xdata(), desired.get_ydata()
    np.testing.assert_allclose(y, 50.0 * np.sin(np.pi * x / 50.0), atol=1e-9)  # eq (37)
    df = trajs["ndo-absc"]
    np.testing.assert_array_equal(_line(xz, figures.label("ndo-absc")).get_ydata(), df["z"].to_numpy())
    np.testing.assert_array_equal(_line(ye_s, figures.label("ndo-absc")).get_xdata(), df["s"].to_numpy())
    np.testing.assert_array_equal(_line(ze_s, figures.label("ndo-absc")).get_ydata(), df["z_e"].to_numpy())
    assert figures.fig_path_3d(trajs, "case2", ctx).axes[0].get_zlabel() == "$z$ (m, down)"


def test_a_waypoint_path_is_drawn_with_its_waypoints(case2):
    trajs, ctx = case2
    assert "waypoints" not in ctx or ctx["waypoints"] is None  # an S-curve has none, and none is drawn
    assert not figures.fig_path_projections(trajs, "case2", ctx).axes[0].collections
    points = [[0.0, 0.0, 0.0], [60.0, 20.0, 5.0], [120.0, -10.0, 10.0]]
    fig = figures.fig_path_projections(trajs, "case2", {**ctx, "waypoints": points})
    xy, _, xz, _ = fig.axes
    (marks,) = [c for c in xy.collections if c.get_label() == "waypoints"]
    np.testing.assert_array_equal(marks.get_offsets(), np.array(points)[:, :2])
    np.testing.assert_array_equal(xz.collections[0].get_offsets(), np.array(points)[:, [0, 2]])
    fig3 = figures.fig_path_3d(trajs, "case2", {**ctx, "waypoints": points})
    assert [c.get_label() for c in fig3.axes[0].collections] == ["waypoints"]
    plt.close("all")


def test_one_style_per_method_across_figures_and_twelve_distinct_styles(case2):
    trajs, ctx = case2
    seen = {}
    for name, draw in figures.DRAW.items():
        fig = draw(trajs, "case2", ctx)
        for m in trajs:
            for ln in (ln for ax in fig.axes for ln in ax.get_lines() if ln.get_label() == figures.label(m)):
                key = (ln.get_color(), str(ln.get_linestyle()))
                assert seen.setdefault(m, key) == key, (name, m)
        plt.close(fig)
    twelve = [*figures.style.__globals__["METHOD_STYLE"], *[f"user-{i}" for i in range(8)]]
    st = figures.styles(twelve)
    assert len({s["color"] for s in st.values()}) == 12 and len({str(s["linestyle"]) for s in st.values()}) == 12
    assert "#F0E442" not in {s["color"] for s in st.values()}  # no yellow on white
    assert list(figures.styles(["mine", "ndo-absc", "alos-bs"])) == ["alos-bs", "ndo-absc", "mine"]  # I-IV first


def test_monte_carlo_medians_are_black():
    import pandas as pd

    df = pd.DataFrame({"method": ["alos-bs", "ndo-absc"] * 5, "y_e_rmse": np.arange(10.0), "diverged": False})
    fig = figures.fig_mc_boxes(df, ["y_e_rmse"], ["alos-bs", "ndo-absc"], "t")
    medians = [ln for ln in fig.axes[0].get_lines() if ln.get_gid() == "median"]
    assert len(medians) == 2 and all(ln.get_color() == "black" for ln in medians)  # visible on coloured boxes


def test_box_plots_count_the_survivors_and_mark_a_method_that_failed_every_run():
    import pandas as pd

    df = pd.DataFrame({"method": ["alos-bs", "ndo-absc", "los-ndobs"] * 4, "y_e_rmse": np.arange(12.0)})
    df["diverged"] = [False, True, False, True, True, False, False, True, False, False, True, False]
    fig = figures.fig_mc_boxes(df, ["y_e_rmse"], ["alos-bs", "ndo-absc", "los-ndobs"], "t")
    ax = fig.axes[0]
    assert [t.get_text() for t in ax.get_xticklabels()] == ["I\n3/4", "IV\n0/4", "II\n4/4"]
    assert [t.get_text() for t in ax.texts] == ["all failed"]
    assert "under each box: its runs that did not fail" in fig._suptitle.get_text()
    plt.close(fig)


def test_a_sweep_names_a_method_that_failed_every_run():
    import pandas as pd

    df = pd.DataFrame({"method": ["alos-bs", "ndo-absc"] * 2, "p": [1.0, 1.0, 2.0, 2.0], "y_e_rmse": [1.0] * 4})
    df["diverged"] = [False, True, False, True]
    fig = figures.fig_sweep(df, ["y_e_rmse"], ["alos-bs", "ndo-absc"], "p", "t", band=False)
    names = [t.get_text() for t in fig.legends[0].get_texts()]
    assert names == ["I ALOS+BS", "IV NDO-ABSC (failed every run)"]
    plt.close(fig)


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


def test_figure_table_maps_every_drawing():
    assert set(figures.FIGURES) == set(figures.DRAW)
    assert Path(figures.__file__).parent.name == "figures"


def test_fin_inputs_are_window_means_with_their_range_and_the_propeller_axis_starts_at_zero():
    """A fin that chatters between its limits at the control rate is drawn, after the start-up, as 2-s means
    (here 0) inside a band of their range (here the limits); the propeller's axis has no negative half."""
    import pandas as pd

    t = np.round(np.arange(0.0, 50.0 + 1e-9, 0.1), 10)
    chatter = np.where(np.arange(t.size) % 2 == 0, 0.26, -0.26)
    df = pd.DataFrame({"t": t, "n_prop": np.full(t.size, 1000.0), "delta_s": chatter, "delta_r": chatter})
    ctx = {"fins": {"n_prop": 1525.0, "delta_s": 0.26, "delta_r": 0.26}}
    fig = figures.fig_inputs({"ndo-absc": df}, "c", ctx)
    rows = _rows(fig)
    (_, prop), (_, stern) = rows[0], rows[1]
    assert prop.get_ylim()[0] == 0.0
    assert [ln.get_ydata()[0] for ln in prop.get_lines() if ln.get_label() in ("actuator limit", "_limit")] == [1525.0]
    mean = next(ln for ln in stern.get_lines() if ln.get_label() == "IV NDO-ABSC")
    assert np.allclose(mean.get_ydata(), 0.0, atol=0.03) and len(mean.get_ydata()) == 20  # 40 s in 2-s windows
    band = stern.collections[0].get_paths()[0].vertices[:, 1]
    assert band.min() == pytest.approx(-0.26) and band.max() == pytest.approx(0.26)
    assert "2-s means" in fig._suptitle.get_text()
    plt.close(fig)
