//! Cost-map scene files (`kind = "costmap"`, the 2-D teaching scenes) → a validated
//! [`CostMapScene`], each failure a [`SceneError`] naming file, line and column, and key, as
//! for FlyCrane scenes. The keys:
//!
//! ```toml
//! kind = "costmap"
//! name = "Ridges"
//! description = "one line"
//!
//! [bounds]
//! x = [0.0, 10.0]                  # lowest < highest, finite
//! y = [0.0, 10.0]
//!
//! [cost]                           # optional; so are all its keys
//! base = 1.0                       # cost where nothing else is (default 1.0)
//! floor = 0.05                     # lowest cost, > 0 as T-RRT needs (default 0.05)
//!
//! [[cost.hills]]                   # any number: base + height · exp(−d² / (2 sigma²))
//! centre = [3.0, 5.0]
//! height = 4.0                     # < 0: a valley
//! sigma = 1.0                      # > 0
//!
//! [cost.heightfield]               # optional: a greyscale PNG added to the landscape
//! image = "../assets/valley.png"   # relative to the scene file
//! scale = 5.0                      # the cost of white (black is 0); default 1.0
//!
//! [[obstacles]]                    # any number
//! shape = "disc"
//! centre = [5.0, 5.0]
//! radius = 0.8
//!
//! [[obstacles]]
//! shape = "polygon"                # simple (edges do not cross), either winding
//! points = [[1.0, 1.0], [2.0, 1.0], [2.0, 2.0]]
//!
//! [start]                          # and [goal]: inside the bounds
//! position = [0.5, 0.5]
//!
//! [planner]                        # the parameter table's keys, as in FlyCrane scenes
//! ```
//!
//! The picture is stretched over the bounds and sampled bilinearly (see
//! [`crate::map2d::HeightField`]). Where `[planner]` sets no `step` (δ) or `edge_resolution`,
//! they follow the map's size rather than the table's FlyCrane defaults (metres of the
//! configuration distance): δ = diagonal / 40 and the resolution δ / 8, each rounded to three
//! significant digits (0.354 and 0.0442 on a 10 × 10 map).

use super::PlannerSettings;
use super::error::SceneError;
use super::load::{AssetSource, Ctx, planner, toml_error};
use super::locate::Locator;
use super::raw::{RawCostMapScene, RawHeightField, RawMapObstacle, RawMapPoint};
use crate::map2d::{CostMap, HeightField, Hill, Polygon};
use crate::planner::parameters::{Settings, parameter};

/// Default δ of a cost map, as a fraction of its diagonal.
pub const STEP_PER_DIAGONAL: f64 = 1.0 / 40.0;

/// Default edge resolution of a cost map, as a fraction of its δ.
pub const RESOLUTION_PER_STEP: f64 = 1.0 / 8.0;

/// Default `[cost] base`.
pub const DEFAULT_BASE: f64 = 1.0;

/// Default `[cost] floor`.
pub const DEFAULT_FLOOR: f64 = 0.05;

/// A loaded, validated cost-map scene.
#[derive(Clone, Debug)]
pub struct CostMapScene {
    /// `name`, or the file's stem.
    pub name: String,
    /// `description` (may be empty).
    pub description: String,
    /// Where it came from, as the user named it.
    pub source: String,
    /// The map: bounds, landscape, obstacles.
    pub map: CostMap,
    /// `[start] position`.
    pub start: [f64; 2],
    /// `[goal] position`.
    pub goal: [f64; 2],
    /// `[planner]`: the keys the scene sets.
    pub planner: PlannerSettings,
}

impl CostMapScene {
    /// The parameter table's defaults, δ and the edge resolution scaled to the map (where the
    /// scene does not set them), then the scene's `[planner]` values.
    pub fn settings(&self) -> Settings {
        let mut s = self.planner.settings();
        let step = self
            .planner
            .get("step")
            .unwrap_or_else(|| clamp_to_table("step", default_step(&self.map)));
        s.params.step = step;
        if self.planner.get("edge_resolution").is_none() {
            s.params.edge_resolution =
                clamp_to_table("edge_resolution", three_digits(step * RESOLUTION_PER_STEP));
        }
        s
    }
}

/// δ for `map` when its scene sets none: its diagonal / 40, to three significant digits.
pub fn default_step(map: &CostMap) -> f64 {
    let (w, h) = (map.max[0] - map.min[0], map.max[1] - map.min[1]);
    three_digits(w.hypot(h) * STEP_PER_DIAGONAL)
}

/// `v` rounded to three significant digits (`v` itself where that is not a finite number).
fn three_digits(v: f64) -> f64 {
    if !v.is_finite() || v <= 0.0 {
        return v;
    }
    let scale = 10f64.powi(2 - v.log10().floor() as i32);
    let r = (v * scale).round() / scale;
    if r.is_finite() && r > 0.0 { r } else { v }
}

/// `v` kept within the table's range for parameter `name`.
fn clamp_to_table(name: &str, v: f64) -> f64 {
    match parameter(name) {
        Some(p) if v.is_finite() => v.clamp(p.min, p.max),
        Some(p) => p.default,
        None => v,
    }
}

/// Loads a cost-map scene from its text; `file` names it in errors, `default_name` is used
/// when it has no `name`, the height-field picture comes from `assets`.
pub fn load_costmap_str(
    text: &str,
    file: &str,
    default_name: Option<&str>,
    assets: &dyn AssetSource,
) -> Result<CostMapScene, SceneError> {
    let ctx = Ctx {
        file,
        loc: Locator::new(text),
    };
    let raw: RawCostMapScene = toml::from_str(text).map_err(|e| toml_error(&ctx, text, &e))?;
    if raw.kind.as_deref() != Some("costmap") {
        return Err(ctx.err("kind", "a cost-map scene needs kind = \"costmap\""));
    }
    let b = ctx.required("bounds", raw.bounds.as_ref())?;
    let mut min = [0.0; 2];
    let mut max = [0.0; 2];
    for (k, (axis, v)) in [("x", &b.x), ("y", &b.y)].into_iter().enumerate() {
        let key = format!("bounds.{axis}");
        let [lo, hi] = ctx.array::<2>(&key, ctx.required(&key, v.as_ref())?)?;
        if lo >= hi || !(hi - lo).is_finite() {
            return Err(ctx.err(
                &key,
                format!("needs [lowest, highest] with lowest < highest, got [{lo}, {hi}]"),
            ));
        }
        (min[k], max[k]) = (lo, hi);
    }
    let mut map = CostMap {
        min,
        max,
        base: DEFAULT_BASE,
        floor: DEFAULT_FLOOR,
        ..CostMap::default()
    };
    if let Some(c) = &raw.cost {
        if let Some(base) = c.base {
            map.base = ctx.finite("cost.base", base)?;
        }
        if let Some(floor) = c.floor {
            map.floor = ctx.positive("cost.floor", floor)?;
        }
        for (i, h) in c.hills.iter().flatten().enumerate() {
            let key = |k: &str| format!("cost.hills[{i}].{k}");
            let at = format!("cost.hills[{i}]");
            map.hills.push(Hill {
                centre: ctx.array::<2>(
                    &key("centre"),
                    h.centre
                        .as_ref()
                        .ok_or_else(|| ctx.err(&at, "a hill needs the key `centre`"))?,
                )?,
                height: ctx.finite(
                    &key("height"),
                    h.height
                        .ok_or_else(|| ctx.err(&at, "a hill needs the key `height`"))?,
                )?,
                sigma: ctx.positive(
                    &key("sigma"),
                    h.sigma
                        .ok_or_else(|| ctx.err(&at, "a hill needs the key `sigma`"))?,
                )?,
            });
        }
        if let Some(f) = &c.heightfield {
            map.heightfield = Some(heightfield(&ctx, f, assets)?);
        }
        // Each term is finite; their sum must be too, or the planner would meet infinite costs.
        let largest = map.base.abs()
            + map.hills.iter().map(|h| h.height.abs()).sum::<f64>()
            + map.heightfield.as_ref().map_or(0.0, |f| f.scale.abs());
        if !largest.is_finite() {
            return Err(ctx.err(
                "cost",
                "base, hills and height field add up to more than the largest number",
            ));
        }
    }
    for (i, o) in raw.obstacles.iter().flatten().enumerate() {
        obstacle(&ctx, i, o, &mut map)?;
    }
    let start = point(&ctx, "start", raw.start.as_ref(), &map)?;
    let goal = point(&ctx, "goal", raw.goal.as_ref(), &map)?;
    let planner = planner(&ctx, raw.planner.as_ref())?;
    Ok(CostMapScene {
        name: raw
            .name
            .clone()
            .or_else(|| default_name.map(str::to_string))
            .unwrap_or_else(|| "costmap".to_string()),
        description: raw.description.clone().unwrap_or_default(),
        source: file.to_string(),
        map,
        start,
        goal,
        planner,
    })
}

/// `[start]` or `[goal]`: a point inside the bounds (obstacles are `check`'s to report).
fn point(
    ctx: &Ctx,
    table: &str,
    raw: Option<&RawMapPoint>,
    map: &CostMap,
) -> Result<[f64; 2], SceneError> {
    let key = format!("{table}.position");
    let Some(raw) = raw else {
        return Err(ctx.err(table, format!("missing table [{table}]")));
    };
    let p = ctx.array::<2>(&key, ctx.required(&key, raw.position.as_ref())?)?;
    let outside = map.bounds_violations(&p);
    if !outside.is_empty() {
        let why = outside.join("; ");
        return Err(ctx.err(&key, format!("{table} is outside [bounds]: {why}")));
    }
    Ok(p)
}

/// One `[[obstacles]]` item, added to `map`.
fn obstacle(ctx: &Ctx, i: usize, o: &RawMapObstacle, map: &mut CostMap) -> Result<(), SceneError> {
    let at = format!("obstacles[{i}]");
    let key = |k: &str| format!("{at}.{k}");
    let kind = ctx.required(&key("shape"), o.shape.as_ref())?;
    let needs: &[&str] = match kind.as_str() {
        "disc" => &["centre", "radius"],
        "polygon" => &["points"],
        other => {
            return Err(ctx.err(
                &key("shape"),
                format!("unknown shape \"{other}\": a cost map takes disc or polygon"),
            ));
        }
    };
    let present = [
        ("centre", o.centre.is_some()),
        ("radius", o.radius.is_some()),
        ("points", o.points.is_some()),
    ];
    for (name, is_set) in present {
        if is_set && !needs.contains(&name) {
            return Err(ctx.err(&key(name), format!("is not a key of shape \"{kind}\"")));
        }
        if !is_set && needs.contains(&name) {
            return Err(ctx.err(&at, format!("shape \"{kind}\" needs the key `{name}`")));
        }
    }
    match (&o.centre, o.radius, &o.points) {
        (Some(centre), Some(radius), None) => {
            let centre = ctx.array::<2>(&key("centre"), centre)?;
            let radius = ctx.positive(&key("radius"), radius)?;
            map.discs.push((centre, radius));
        }
        (None, None, Some(points)) => {
            let k = key("points");
            if points.len() < 3 {
                return Err(ctx.err(
                    &k,
                    format!("a polygon needs at least 3 points, got {}", points.len()),
                ));
            }
            let points = points
                .iter()
                .enumerate()
                .map(|(j, p)| ctx.array::<2>(&format!("{k}[{j}]"), p))
                .collect::<Result<Vec<_>, _>>()?;
            let polygon = Polygon { points };
            if let Some((a, b)) = polygon.self_intersection() {
                return Err(ctx.err(
                    &format!("{k}[{b}]"),
                    format!(
                        "the polygon is not simple: its edge from point {a} crosses or touches its edge from point {b}"
                    ),
                ));
            }
            let area = polygon.doubled_area();
            if area == 0.0 || !area.is_finite() {
                return Err(ctx.err(&k, "the polygon has no area (its points are in a line)"));
            }
            map.polygons.push(polygon);
        }
        // The key checks above leave no other combination.
        _ => return Err(ctx.err(&at, format!("shape \"{kind}\" has the wrong keys"))),
    }
    Ok(())
}

/// A PNG's pixels as grey levels in [0, 1], row by row from the top: grey as stored, colour
/// as its luma (Rec. 709 weights 0.2126, 0.7152, 0.0722, in the picture's own bit depth),
/// alpha ignored; palettes and grey below 8 bits expanded first.
fn grey_levels(bytes: &[u8]) -> Result<(usize, usize, Vec<f64>), png::DecodingError> {
    let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    decoder.set_transformations(png::Transformations::EXPAND);
    let mut reader = decoder.read_info()?;
    let mut buf = vec![0; reader.output_buffer_size().unwrap_or(0)];
    let info = reader.next_frame(&mut buf)?;
    let (color, depth) = (info.color_type, info.bit_depth);
    let samples = color.samples();
    let wide = depth == png::BitDepth::Sixteen;
    let max = if wide {
        f64::from(u16::MAX)
    } else {
        f64::from(u8::MAX)
    };
    let sample = |row: &[u8], k: usize| -> u32 {
        if wide {
            u32::from(u16::from_be_bytes([row[2 * k], row[2 * k + 1]]))
        } else {
            u32::from(row[k])
        }
    };
    let (width, height) = (info.width as usize, info.height as usize);
    let mut levels = Vec::with_capacity(width * height);
    for row in buf[..info.buffer_size()]
        .chunks_exact(info.line_size)
        .take(height)
    {
        for x in 0..width {
            let at = x * samples;
            let grey = if samples >= 3 {
                (2126 * sample(row, at) + 7152 * sample(row, at + 1) + 722 * sample(row, at + 2))
                    / 10000
            } else {
                sample(row, at)
            };
            levels.push(f64::from(grey) / max);
        }
    }
    Ok((width, height, levels))
}

/// `[cost.heightfield]`: the picture, decoded to grey levels.
fn heightfield(
    ctx: &Ctx,
    f: &RawHeightField,
    assets: &dyn AssetSource,
) -> Result<HeightField, SceneError> {
    let key = "cost.heightfield.image";
    let image = f
        .image
        .as_deref()
        .ok_or_else(|| ctx.err("cost.heightfield", "needs the key `image` (a PNG file)"))?;
    let scale = ctx.finite("cost.heightfield.scale", f.scale.unwrap_or(1.0))?;
    let bytes = assets
        .read_bytes(image)
        .map_err(|why| ctx.err(key, format!("height-field picture \"{image}\": {why}")))?;
    let (width, height, levels) = grey_levels(&bytes)
        .map_err(|e| ctx.err(key, format!("height-field picture \"{image}\": {e}")))?;
    if width == 0 || height == 0 {
        return Err(ctx.err(key, format!("height-field picture \"{image}\" is empty")));
    }
    Ok(HeightField {
        width,
        height,
        levels: levels.into(),
        scale,
    })
}
