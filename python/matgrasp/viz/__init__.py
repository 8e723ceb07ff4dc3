"""Pictures: static figures like the paper's (matplotlib, PNG) and interactive 3D views
(plotly, notebooks and standalone HTML)."""

from matgrasp.viz.figures import (candidates_figure, grasp_figure, medial_axis_figure, parameter_grid_figure,
                                  save_figure, new_figure)
from matgrasp.viz.interactive import export_html, interactive_view

__all__ = ["candidates_figure", "grasp_figure", "medial_axis_figure", "parameter_grid_figure", "save_figure",
           "new_figure", "export_html", "interactive_view"]
