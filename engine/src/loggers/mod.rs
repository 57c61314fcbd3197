//! Watching a tree from outside (BT.CPP's `loggers/`): the tree as XML with uids, `.btlog`
//! files, the blackboards as JSON, and the Groot2 server.

pub mod blackboard_json;
pub mod btlog;
pub mod groot2;
pub mod tree_xml;
