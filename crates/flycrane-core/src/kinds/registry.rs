//! The registry's machinery: [`registry!`] turns the list of kinds in [`super`] into the
//! [`SceneFile`](super::SceneFile) enum and its accessors, the loader that picks a file's kind
//! by its `kind` key ([`load_any_str`](super::load_any_str)), the list of keywords
//! ([`KEYWORDS`](super::KEYWORDS)), [`dispatch`](super::dispatch), and
//! [`AnyPlanner`](super::AnyPlanner), a planner made for each kind's space. Nothing here
//! names a kind.

/// The registry of kinds of scene, from [`for_each_kind!`](crate::for_each_kind)'s list.
macro_rules! registry {
    ($( $variant:ident => $problem:ty ),+ $(,)?) => {
        /// A loaded scene file of any kind, as [`load_any_file`] reads it: one variant per
        /// line of the registry, holding that kind's [`Kind::Scene`].
        // Made once per file and unpacked at once: boxing the FlyCrane scene would only cost
        // callers a dereference.
        #[allow(clippy::large_enum_variant)]
        #[derive(Clone, Debug)]
        pub enum SceneFile {
            $(
                #[doc = concat!("A scene of [`", stringify!($problem), "`].")]
                $variant(<$problem as Kind>::Scene),
            )+
        }

        impl SceneFile {
            /// The scene's name.
            pub fn name(&self) -> &str {
                match self {
                    $( SceneFile::$variant(s) => <$problem as Kind>::scene_name(s), )+
                }
            }

            /// What loaded but looks wrong, each naming its file, line and key (only FlyCrane
            /// scenes have keys in degrees).
            pub fn warnings(&self) -> &[SceneError] {
                match self {
                    $( SceneFile::$variant(s) => <$problem as Kind>::scene_warnings(s), )+
                }
            }

            /// Where it came from.
            pub fn source(&self) -> &str {
                match self {
                    $( SceneFile::$variant(s) => <$problem as Kind>::scene_source(s), )+
                }
            }

            /// Its kind's `kind = "..."` value.
            pub fn keyword(&self) -> &'static str {
                match self {
                    $( SceneFile::$variant(_) => <$problem as Kind>::KEYWORD, )+
                }
            }
        }

        /// The `kind` values of the registered kinds, in the registry's order; the first is
        /// the kind of a file without `kind`.
        pub const KEYWORDS: &[&str] = &[$( <$problem as Kind>::KEYWORD ),+];

        /// Loads a scene of any kind from its text: its `kind` key (absent: the registry's
        /// first kind) picks the kind whose [`Kind::load`] reads it; an unknown kind is an
        /// error at that key listing the known ones. `file` names it in errors,
        /// `default_name` is the name where it has none, files it names come from `assets`.
        pub fn load_any_str(
            text: &str,
            file: &str,
            default_name: Option<&str>,
            assets: &dyn AssetSource,
        ) -> Result<SceneFile, SceneError> {
            let keyword = crate::scene::load::kind_keyword(text, file)?;
            let keyword = keyword.as_deref().unwrap_or(KEYWORDS[0]);
            $(
                if keyword == <$problem as Kind>::KEYWORD {
                    return <$problem as Kind>::load(text, file, default_name, assets)
                        .map(SceneFile::$variant);
                }
            )+
            Err(crate::scene::load::kind_error(
                text,
                file,
                format!(
                    "unknown scene kind \"{keyword}\": expected {}",
                    registry::one_of(KEYWORDS)
                ),
            ))
        }

        /// A [`PlannerDef`](crate::planner::registration::PlannerDef) as the list of
        /// planners holds it: its `make` for the space of each kind of scene (one method per
        /// kind, named after it), so that a planner picked by name is made for whichever kind
        /// is open. Every `PlannerDef` is one; nothing else needs to implement it.
        #[allow(non_snake_case)]
        pub trait AnyPlanner: Sync {
            /// Its name, label, doc and whether it is anytime.
            fn planner_info(&self) -> PlannerInfo;
            /// Whether it reads parameter `row`.
            fn reads_row(&self, row: &Parameter) -> bool;
            /// The parameters it declares of its own.
            fn declared_rows(&self) -> &'static [Parameter];
            /// The name a run with `params` is reported under.
            fn name_for(&self, params: &Params) -> String;
            $(
                #[doc = concat!("The planner in the space of [`", stringify!($problem), "`].")]
                fn $variant(
                    &self,
                    space: Arc<<$problem as Problem>::Space>,
                    start: StateOf<$problem>,
                    goal: StateOf<$problem>,
                    params: Params,
                    seed: u64,
                ) -> PlannerMade<$problem>;
            )+
        }

        #[allow(non_snake_case)]
        impl<T: PlannerDef> AnyPlanner for T {
            fn planner_info(&self) -> PlannerInfo {
                PlannerDef::info(self)
            }
            fn reads_row(&self, row: &Parameter) -> bool {
                PlannerDef::reads(self, row)
            }
            fn declared_rows(&self) -> &'static [Parameter] {
                PlannerDef::parameters(self)
            }
            fn name_for(&self, params: &Params) -> String {
                PlannerDef::report_name(self, params)
            }
            $(
                fn $variant(
                    &self,
                    space: Arc<<$problem as Problem>::Space>,
                    start: StateOf<$problem>,
                    goal: StateOf<$problem>,
                    params: Params,
                    seed: u64,
                ) -> PlannerMade<$problem> {
                    PlannerDef::make(self, space, start, goal, params, seed)
                }
            )+
        }

        $(
            impl MakePlanner for $problem {
                fn make_planner(
                    planner: &dyn AnyPlanner,
                    space: Arc<Self::Space>,
                    start: StateOf<Self>,
                    goal: StateOf<Self>,
                    params: Params,
                    seed: u64,
                ) -> PlannerMade<Self> {
                    planner.$variant(space, start, goal, params, seed)
                }
            }
        )+

        /// Hands `scene`'s problem, made by its kind's [`Kind::from_scene`], to `visit`: the
        /// one match on the kind of scene.
        pub fn dispatch<V: Visit>(scene: SceneFile, visit: V) -> Result<V::Output, KindError> {
            Ok(match scene {
                $(
                    SceneFile::$variant(s) => {
                        visit.visit(<$problem as Kind>::from_scene(s)?)
                    }
                )+
            })
        }
    };
}

pub(super) use registry;

/// `"a"`, `"a" or "b"`, `"a", "b" or "c"`: the keywords an unknown kind is told.
pub(super) fn one_of(keywords: &[&str]) -> String {
    let quoted: Vec<String> = keywords.iter().map(|k| format!("\"{k}\"")).collect();
    match quoted.split_last() {
        None => String::new(),
        Some((last, [])) => last.clone(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
    }
}

#[cfg(test)]
mod tests {
    use super::one_of;

    #[test]
    fn one_of_lists_the_keywords_in_words() {
        assert_eq!(one_of(&["a"]), "\"a\"");
        assert_eq!(one_of(&["a", "b"]), "\"a\" or \"b\"");
        assert_eq!(one_of(&["a", "b", "c"]), "\"a\", \"b\" or \"c\"");
    }
}
