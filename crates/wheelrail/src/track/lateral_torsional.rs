//! Lateral/torsional head–web–foot rail model: H22, H24, H44 with the web-bending cut-on (`docs/model/track.md` §3).
