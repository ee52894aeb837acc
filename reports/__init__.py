"""The HTML report of `locoid suite`: reads OUT/results.json (results_loader, with
synthesis_records for plots.synthesis), draws the plot families (plot_*) and the 3D player
(synthesis_player, player.js), writes OUT/index.html, the images and OUT/player/ (html_page,
html_tables) through one atomic-write helper (atomic_file). The command is render_report
(reports/README.md)."""
