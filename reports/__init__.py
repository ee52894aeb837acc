"""The HTML report of `locoid suite`: reads OUT/results.json (results_loader), draws the plot
families (plot_*), writes OUT/index.html and the images (html_page, html_tables) through one
atomic-write helper (atomic_file). The command is render_report (reports/README.md)."""
