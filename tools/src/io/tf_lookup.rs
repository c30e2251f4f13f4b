//! The transform tree of a bag's `/tf_static` and `/tf` messages, enough to find the laser
//! mounting `base_from_laser`. Static transforms win over dynamic ones; of a dynamic transform
//! the first value is kept.
//!
//! Entry point: [`TfEdges`].

use super::ros_msg::TfMessageMsg;
use octoslam::math::Iso3;
use std::collections::HashMap;

/// Longest frame chain followed (guards against cycles in malformed data).
const MAX_DEPTH: usize = 64;

/// Child frame → (parent frame, parent_from_child, from `/tf_static`).
#[derive(Debug, Default)]
pub(crate) struct TfEdges {
    edges: HashMap<String, (String, Iso3, bool)>,
}

fn frame(name: &str) -> &str {
    name.trim_start_matches('/')
}

impl TfEdges {
    /// Adds the transforms of one message; transforms with an invalid rotation are ignored.
    pub(crate) fn add(&mut self, msg: &TfMessageMsg, is_static: bool) {
        for t in &msg.transforms {
            let Ok(parent_from_child) = t.parent_from_child() else {
                continue;
            };
            let child = frame(&t.child_frame_id).to_owned();
            let keep_old = self.edges.get(&child).is_some_and(|e| e.2 || !is_static);
            if !keep_old {
                let parent = frame(&t.header.frame_id).to_owned();
                self.edges
                    .insert(child, (parent, parent_from_child, is_static));
            }
        }
    }

    /// Number of frames with a parent.
    pub(crate) fn len(&self) -> usize {
        self.edges.len()
    }

    /// `frame` and its ancestors with `ancestor_from_frame`.
    fn chain(&self, start: &str) -> Vec<(String, Iso3)> {
        let mut out = vec![(start.to_owned(), Iso3::identity())];
        while out.len() <= MAX_DEPTH {
            let (cur, cur_from_start) = out[out.len() - 1].clone();
            let Some((parent, parent_from_cur, _)) = self.edges.get(&cur) else {
                break;
            };
            if out.iter().any(|(f, _)| f == parent) {
                break;
            }
            out.push((parent.clone(), parent_from_cur * cur_from_start));
        }
        out
    }

    /// `base_from_laser` through the nearest common ancestor, `None` when the two frames are not
    /// connected.
    pub(crate) fn lookup(&self, base: &str, laser: &str) -> Option<Iso3> {
        let up_from_laser: HashMap<String, Iso3> = self.chain(frame(laser)).into_iter().collect();
        self.chain(frame(base))
            .into_iter()
            .find_map(|(anc, anc_from_base)| {
                up_from_laser
                    .get(&anc)
                    .map(|anc_from_laser| anc_from_base.inverse() * anc_from_laser)
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::iso3_to_pose;
    use crate::io::ros_msg::{Header, TransformStampedMsg};
    use octoslam::math::iso3_from_xyz_rpy;

    fn tf(parent: &str, child: &str, t: Iso3) -> TfMessageMsg {
        let header = Header {
            frame_id: parent.into(),
            ..Default::default()
        };
        let transforms = vec![TransformStampedMsg {
            header,
            child_frame_id: child.into(),
            transform: iso3_to_pose(&t),
        }];
        TfMessageMsg { transforms }
    }

    fn near(a: &Iso3, b: &Iso3) -> bool {
        (a.to_homogeneous() - b.to_homogeneous()).abs().max() < 1e-12
    }

    #[test]
    fn chains_and_common_ancestors() {
        let base_from_mount = iso3_from_xyz_rpy(0.1, 0.0, 0.2, 0.0, 0.0, 0.5);
        let mount_from_laser = iso3_from_xyz_rpy(0.0, 0.05, 0.0, 3.1, 0.0, 0.0);
        let base_from_imu = iso3_from_xyz_rpy(-0.1, 0.0, 0.0, 0.0, 0.0, 0.0);
        let mut e = TfEdges::default();
        e.add(&tf("/base_link", "mount", base_from_mount), true);
        e.add(&tf("mount", "laser", mount_from_laser), true);
        e.add(&tf("base_link", "imu", base_from_imu), true);
        e.add(
            &tf(
                "odom",
                "base_link",
                iso3_from_xyz_rpy(5.0, 0.0, 0.0, 0.0, 0.0, 1.0),
            ),
            false,
        );
        let expect = base_from_mount * mount_from_laser;
        assert!(near(&e.lookup("base_link", "laser").unwrap(), &expect));
        assert!(near(
            &e.lookup("laser", "base_link").unwrap(),
            &expect.inverse()
        ));
        let imu_from_laser = base_from_imu.inverse() * expect;
        assert!(near(&e.lookup("imu", "/laser").unwrap(), &imu_from_laser));
        assert_eq!(e.lookup("base_link", "base_link"), Some(Iso3::identity()));
        assert!(e.lookup("base_link", "camera").is_none());
    }

    #[test]
    fn static_wins_and_cycles_end() {
        let mut e = TfEdges::default();
        let a = iso3_from_xyz_rpy(1.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        let b = iso3_from_xyz_rpy(2.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        e.add(&tf("base", "laser", a), false);
        e.add(&tf("base", "laser", b), true);
        e.add(&tf("base", "laser", a), false);
        assert!(near(&e.lookup("base", "laser").unwrap(), &b));
        e.add(&tf("laser", "x", a), true);
        e.add(&tf("x", "laser", a), true);
        let _ = e.lookup("base", "x");
    }
}
