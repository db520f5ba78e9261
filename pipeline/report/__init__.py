"""Reports: dataset summaries (``dataset_summary``), score tables and plots."""
