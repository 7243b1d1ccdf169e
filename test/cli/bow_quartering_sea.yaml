# a test sea for test_cli_point_record.py: JONSWAP, bow-quartering, short-crested
hs: 3.0
tp: 10.0
heading_deg: 150
spreading: 4
