//! Two-point contact: per-point low-spin law with spin as longitudinal creepage offsets (`docs/model/contact.md` §5).
