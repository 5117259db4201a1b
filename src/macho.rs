//! The Mach-O edits a darwin64 binary needs after zig's linker: the exported symbols cut down to
//! the FMI functions (zig ignores `-exported_symbols_list`), the install name set per model, the
//! ad-hoc code signature's page hashes brought up to date after those edits (arm64 macOS loads
//! no unsigned code), and the universal (fat) file that holds every architecture.
//!
//! No crate fits: `object` and `goblin` read fat files and export tries but write neither, and
//! `fat-macho` or the `apple-codesign` family would bring a dependency tree each for a few
//! dozen lines.

use ridefmu_core::error::{Error, Result};
use sha2::{Digest, Sha256};

pub const CPU_TYPE_X86_64: u32 = 0x0100_0007;
pub const CPU_TYPE_ARM64: u32 = 0x0100_000c;

const MH_MAGIC_64: u32 = 0xfeed_facf;
const FAT_MAGIC: u32 = 0xcafe_babe;
const HEADER_SIZE: usize = 32;
/// Slices start on 16 KiB boundaries, arm64's page size, as `lipo` aligns them.
const FAT_ALIGN_LOG2: u32 = 14;

const LC_SEGMENT_64: u32 = 0x19;
const LC_ID_DYLIB: u32 = 0xd;
const LC_CODE_SIGNATURE: u32 = 0x1d;
const LC_DYLD_INFO: u32 = 0x22;
const LC_DYLD_INFO_ONLY: u32 = 0x8000_0022;
const LC_DYLD_EXPORTS_TRIE: u32 = 0x8000_0033;
const LC_UUID: u32 = 0x1b;

const CSMAGIC_EMBEDDED_SIGNATURE: u32 = 0xfade_0cc0;
const CSMAGIC_CODEDIRECTORY: u32 = 0xfade_0c02;
const CS_HASHTYPE_SHA256: u8 = 2;

fn u32_le(b: &[u8], at: usize) -> Result<u32> {
    b.get(at..at + 4).map(|s| u32::from_le_bytes(s.try_into().unwrap())).ok_or_else(|| Error::Invalid(format!("truncated at {at}")))
}

fn u32_be(b: &[u8], at: usize) -> Result<u32> {
    b.get(at..at + 4).map(|s| u32::from_be_bytes(s.try_into().unwrap())).ok_or_else(|| Error::Invalid(format!("truncated at {at}")))
}

fn put_u32_le(b: &mut [u8], at: usize, v: u32) {
    b[at..at + 4].copy_from_slice(&v.to_le_bytes());
}

/// One load command: where it starts in the file, its type and its size.
#[derive(Clone, Copy, Debug)]
struct Command {
    at: usize,
    cmd: u32,
    size: usize,
}

/// The load commands of a thin little-endian 64-bit Mach-O image.
fn commands(image: &[u8]) -> Result<Vec<Command>> {
    if u32_le(image, 0)? != MH_MAGIC_64 {
        return Err("not a 64-bit little-endian Mach-O image".into());
    }
    let count = u32_le(image, 16)? as usize;
    let end = HEADER_SIZE + u32_le(image, 20)? as usize;
    let mut at = HEADER_SIZE;
    let mut list = Vec::with_capacity(count);
    for _ in 0..count {
        let (cmd, size) = (u32_le(image, at)?, u32_le(image, at + 4)? as usize);
        if size < 8 || at + size > end {
            return Err(Error::Invalid(format!("load command at {at} overruns the load commands")));
        }
        list.push(Command { at, cmd, size });
        at += size;
    }
    Ok(list)
}

fn find(image: &[u8], wanted: &[u32]) -> Result<Option<Command>> {
    Ok(commands(image)?.into_iter().find(|c| wanted.contains(&c.cmd)))
}

/// CPU type and subtype from a thin image's header.
pub fn cpu(image: &[u8]) -> Result<(u32, u32)> {
    commands(image)?;
    Ok((u32_le(image, 4)?, u32_le(image, 8)?))
}

/// A universal binary of thin images, one per CPU type.
pub fn fat(slices: &[&[u8]]) -> Result<Vec<u8>> {
    let align = 1usize << FAT_ALIGN_LOG2;
    let mut header = Vec::new();
    header.extend_from_slice(&FAT_MAGIC.to_be_bytes());
    header.extend_from_slice(&(slices.len() as u32).to_be_bytes());
    let mut offset = (8 + 20 * slices.len()).next_multiple_of(align);
    let mut seen = Vec::new();
    for slice in slices {
        let (cputype, cpusubtype) = cpu(slice)?;
        if seen.contains(&cputype) {
            return Err(Error::Invalid(format!("two slices for CPU type {cputype:#x}")));
        }
        seen.push(cputype);
        for field in [cputype, cpusubtype, offset as u32, slice.len() as u32, FAT_ALIGN_LOG2] {
            header.extend_from_slice(&field.to_be_bytes());
        }
        offset = (offset + slice.len()).next_multiple_of(align);
    }
    let mut out = header;
    for slice in slices {
        out.resize(out.len().next_multiple_of(align), 0);
        out.extend_from_slice(slice);
    }
    if u32::try_from(out.len()).is_err() {
        return Err("a universal binary over 4 GiB needs the 64-bit fat format".into());
    }
    Ok(out)
}

/// Where the first section's bytes start: the load commands may grow up to there.
fn load_commands_limit(image: &[u8]) -> Result<usize> {
    let mut limit = image.len();
    for c in commands(image)?.into_iter().filter(|c| c.cmd == LC_SEGMENT_64) {
        let sections = u32_le(image, c.at + 64)? as usize;
        for s in 0..sections {
            let offset = u32_le(image, c.at + 72 + 80 * s + 48)? as usize;
            // Zero-fill sections have no bytes in the file.
            if offset != 0 {
                limit = limit.min(offset);
            }
        }
    }
    Ok(limit)
}

/// Sets the install name (`LC_ID_DYLIB`), growing or shrinking the command within the header
/// padding. A signed image must be re-hashed afterwards ([`update_code_signature`]).
pub fn set_install_name(image: &mut [u8], name: &str) -> Result<()> {
    let id = find(image, &[LC_ID_DYLIB])?.ok_or("no LC_ID_DYLIB: not a dynamic library")?;
    let name_at = u32_le(image, id.at + 8)? as usize;
    if !(24..=id.size).contains(&name_at) || name.contains('\0') {
        return Err("malformed LC_ID_DYLIB or install name".into());
    }
    let new_size = (name_at + name.len() + 1).next_multiple_of(8);
    let old_end = HEADER_SIZE + u32_le(image, 20)? as usize;
    let new_end = old_end - id.size + new_size;
    if new_end > load_commands_limit(image)? {
        return Err(Error::Invalid(format!("no room for install name {name:?} in the header (link with -headerpad_max_install_names)")));
    }
    let mut command = image[id.at..id.at + name_at].to_vec();
    command.extend_from_slice(name.as_bytes());
    command.resize(new_size, 0);
    put_u32_le(&mut command, 4, new_size as u32);
    let mut area = image[HEADER_SIZE..id.at].to_vec();
    area.extend_from_slice(&command);
    area.extend_from_slice(&image[id.at + id.size..old_end]);
    area.resize(old_end.max(new_end) - HEADER_SIZE, 0);
    image[HEADER_SIZE..HEADER_SIZE + area.len()].copy_from_slice(&area);
    put_u32_le(image, 20, (new_end - HEADER_SIZE) as u32);
    Ok(())
}

fn uleb(b: &[u8], at: &mut usize) -> Result<u64> {
    let mut value = 0u64;
    for shift in (0..64).step_by(7) {
        let byte = *b.get(*at).ok_or("truncated export trie")?;
        *at += 1;
        value |= u64::from(byte & 0x7f) << shift;
        if byte & 0x80 == 0 {
            return Ok(value);
        }
    }
    Err("overlong ULEB128 in the export trie".into())
}

fn put_uleb(out: &mut Vec<u8>, mut v: u64) {
    loop {
        let byte = (v & 0x7f) as u8;
        v >>= 7;
        if v == 0 {
            out.push(byte);
            return;
        }
        out.push(byte | 0x80);
    }
}

fn uleb_len(v: u64) -> usize {
    let mut out = Vec::new();
    put_uleb(&mut out, v);
    out.len()
}

/// Every symbol of an export trie with its terminal payload (flags and address), as stored.
pub fn exports(trie: &[u8]) -> Result<Vec<(String, Vec<u8>)>> {
    let mut found = Vec::new();
    // (node offset, name so far). A tree has fewer nodes than the trie has bytes: visiting
    // more means the edges loop.
    let mut pending = vec![(0usize, Vec::<u8>::new())];
    let mut visits = 0;
    while let Some((node, prefix)) = pending.pop() {
        visits += 1;
        if visits > trie.len() {
            return Err("export trie edges form a cycle".into());
        }
        let mut at = node;
        let terminal = uleb(trie, &mut at)? as usize;
        if terminal > 0 {
            let payload = trie.get(at..at + terminal).ok_or("truncated export trie")?;
            found.push((String::from_utf8_lossy(&prefix).into_owned(), payload.to_vec()));
            at += terminal;
        }
        let children = *trie.get(at).ok_or("truncated export trie")?;
        at += 1;
        for _ in 0..children {
            let end = trie[at..].iter().position(|&b| b == 0).ok_or("unterminated edge in the export trie")?;
            let mut name = prefix.clone();
            name.extend_from_slice(&trie[at..at + end]);
            at += end + 1;
            let child = uleb(trie, &mut at)? as usize;
            if child >= trie.len() {
                return Err("export trie edge points outside the trie".into());
            }
            pending.push((child, name));
        }
    }
    found.sort();
    Ok(found)
}

/// A node of the trie being built: its payload if a symbol ends here, and labelled edges.
struct Node {
    payload: Option<Vec<u8>>,
    edges: Vec<(Vec<u8>, usize)>,
}

/// Adds the subtree of `entries` (sorted, all sharing the prefix consumed so far) to `nodes`
/// and returns its index; edges are labelled with the longest prefix their symbols share, so
/// no two edges of a node start alike, as dyld's walk (first matching edge, no backtracking)
/// requires.
fn subtree(entries: &[(&[u8], &[u8])], nodes: &mut Vec<Node>) -> usize {
    let index = nodes.len();
    nodes.push(Node { payload: None, edges: Vec::new() });
    let mut rest = entries;
    if let Some((_, payload)) = rest.first().filter(|(n, _)| n.is_empty()) {
        nodes[index].payload = Some(payload.to_vec());
        rest = &rest[1..];
    }
    while let Some(&(first, _)) = rest.first() {
        let group = rest.iter().take_while(|(n, _)| n[0] == first[0]).count();
        let shared = rest[..group].iter().map(|(n, _)| n.iter().zip(first).take_while(|(a, b)| a == b).count()).min().unwrap();
        let stripped: Vec<(&[u8], &[u8])> = rest[..group].iter().map(|&(n, p)| (&n[shared..], p)).collect();
        let child = subtree(&stripped, nodes);
        nodes[index].edges.push((first[..shared].to_vec(), child));
        rest = &rest[group..];
    }
    index
}

/// An export trie of exactly these symbols.
pub fn export_trie(symbols: &[(String, Vec<u8>)]) -> Vec<u8> {
    let mut sorted: Vec<(&[u8], &[u8])> = symbols.iter().map(|(n, p)| (n.as_bytes(), p.as_slice())).collect();
    sorted.sort();
    sorted.dedup_by(|a, b| a.0 == b.0);
    let mut nodes = Vec::new();
    subtree(&sorted, &mut nodes);
    // Edge offsets are ULEB128 and so change the sizes they depend on: lay out until stable.
    let mut offsets = vec![0usize; nodes.len()];
    loop {
        let mut at = 0;
        let mut changed = false;
        for (i, node) in nodes.iter().enumerate() {
            changed |= offsets[i] != at;
            offsets[i] = at;
            let payload = node.payload.as_ref().map_or(0, Vec::len);
            at += uleb_len(payload as u64) + payload + 1;
            at += node.edges.iter().map(|(label, child)| label.len() + 1 + uleb_len(offsets[*child] as u64)).sum::<usize>();
        }
        if !changed {
            break;
        }
    }
    let mut out = Vec::new();
    for node in &nodes {
        let payload = node.payload.as_deref().unwrap_or_default();
        put_uleb(&mut out, payload.len() as u64);
        out.extend_from_slice(payload);
        out.push(u8::try_from(node.edges.len()).expect("at most one edge per byte value"));
        for (label, child) in &node.edges {
            out.extend_from_slice(label);
            out.push(0);
            put_uleb(&mut out, offsets[*child] as u64);
        }
    }
    out
}

/// Where the export trie lies: the command, and the offsets of its file offset and size fields.
fn trie_location(image: &[u8]) -> Result<(usize, usize)> {
    let command = find(image, &[LC_DYLD_INFO, LC_DYLD_INFO_ONLY, LC_DYLD_EXPORTS_TRIE])?.ok_or("no export trie")?;
    Ok(if command.cmd == LC_DYLD_EXPORTS_TRIE { (command.at + 8, command.at + 12) } else { (command.at + 40, command.at + 44) })
}

/// The symbols an image exports, as dyld resolves them: its export trie.
pub fn exported_symbols(image: &[u8]) -> Result<Vec<String>> {
    let (off, size) = trie_location(image)?;
    let (off, size) = (u32_le(image, off)? as usize, u32_le(image, size)? as usize);
    let trie = image.get(off..off + size).ok_or("export trie outside the file")?;
    Ok(exports(trie)?.into_iter().map(|(name, _)| name).collect())
}

/// Rewrites the export trie in place to hold only the symbols `keep` accepts; returns how many
/// were dropped. A signed image must be re-hashed afterwards.
pub fn keep_exports(image: &mut [u8], keep: impl Fn(&str) -> bool) -> Result<usize> {
    let (off_field, size_field) = trie_location(image)?;
    let (off, size) = (u32_le(image, off_field)? as usize, u32_le(image, size_field)? as usize);
    let all = exports(image.get(off..off + size).ok_or("export trie outside the file")?)?;
    let kept: Vec<(String, Vec<u8>)> = all.iter().filter(|(name, _)| keep(name)).cloned().collect();
    let mut trie = export_trie(&kept);
    // A smaller trie always fits where the old one was; the linker pads it to 8 bytes.
    trie.resize(trie.len().next_multiple_of(8), 0);
    if trie.len() > size {
        return Err("the new export trie is larger than the old one".into());
    }
    image[off..off + size].fill(0);
    image[off..off + trie.len()].copy_from_slice(&trie);
    put_u32_le(image, size_field, trie.len() as u32);
    Ok(all.len() - kept.len())
}

/// Sets the image's UUID from its content, as Apple's linker does and zig's does not (its
/// UUID differs from build to build of the same code): the first 16 bytes of the SHA-256 of the
/// image up to its code signature with the UUID zeroed, marked as a name-based UUID (RFC 4122
/// variant, version 5). The signature is brought up to date afterwards.
pub fn set_content_uuid(image: &mut [u8]) -> Result<()> {
    let Some(command) = find(image, &[LC_UUID])? else { return Ok(()) };
    let at = command.at + 8;
    if command.size < 24 || at + 16 > image.len() {
        return Err("malformed LC_UUID".into());
    }
    image[at..at + 16].fill(0);
    let signed = match find(image, &[LC_CODE_SIGNATURE])? {
        Some(signature) => u32_le(image, signature.at + 8)? as usize,
        None => image.len(),
    };
    let digest = Sha256::digest(&image[..signed.min(image.len())]);
    image[at..at + 16].copy_from_slice(&digest[..16]);
    image[at + 6] = (image[at + 6] & 0x0f) | 0x50;
    image[at + 8] = (image[at + 8] & 0x3f) | 0x80;
    Ok(())
}

/// Recomputes the page hashes of every code directory in an image's embedded signature, as
/// `codesign` would after the image changed; an unsigned image is left as it is. Only the
/// hashes change, so an ad-hoc (linker) signature stays what it was.
pub fn update_code_signature(image: &mut [u8]) -> Result<()> {
    let Some(command) = find(image, &[LC_CODE_SIGNATURE])? else { return Ok(()) };
    let base = u32_le(image, command.at + 8)? as usize;
    if u32_be(image, base)? != CSMAGIC_EMBEDDED_SIGNATURE {
        return Err("LC_CODE_SIGNATURE points at no embedded signature".into());
    }
    for blob in 0..u32_be(image, base + 8)? as usize {
        let cd = base + u32_be(image, base + 12 + 8 * blob + 4)? as usize;
        if u32_be(image, cd)? != CSMAGIC_CODEDIRECTORY {
            continue;
        }
        let hash_offset = u32_be(image, cd + 16)? as usize;
        let slots = u32_be(image, cd + 28)? as usize;
        let code_limit = u32_be(image, cd + 32)? as usize;
        let header = image.get(cd + 36..cd + 40).ok_or("truncated code directory")?;
        let (hash_size, hash_type, page_log2) = (header[0] as usize, header[1], header[3] as u32);
        if hash_type != CS_HASHTYPE_SHA256 || hash_size != 32 {
            return Err(Error::Invalid(format!("code directory hash type {hash_type} is not SHA-256")));
        }
        if !(9..=16).contains(&page_log2) || code_limit > base || slots != code_limit.div_ceil(1 << page_log2) {
            return Err("code directory does not cover the image in pages".into());
        }
        if cd + hash_offset + 32 * slots > image.len() {
            return Err("code directory hashes lie outside the file".into());
        }
        for slot in 0..slots {
            let start = slot << page_log2;
            let hash = Sha256::digest(&image[start..code_limit.min(start + (1 << page_log2))]);
            let at = cd + hash_offset + 32 * slot;
            image[at..at + 32].copy_from_slice(&hash);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_uuid_follows_the_content_not_the_uuid_it_had() {
        let with_uuid = |uuid: [u8; 16], text: u8| {
            let mut image = image(0x0100_0007, &[command(LC_UUID, &[], &uuid)], 4096);
            image[4000] = text;
            set_content_uuid(&mut image).unwrap();
            image
        };
        let (a, b) = (with_uuid([1; 16], 7), with_uuid([9; 16], 7));
        assert_eq!(a, b);
        assert_ne!(a, with_uuid([1; 16], 8), "other content, another UUID");
        let uuid = &a[HEADER_SIZE + 8..HEADER_SIZE + 24];
        assert!(uuid[6] >> 4 == 5 && uuid[8] >> 6 == 2 && uuid.iter().any(|&x| x != 0), "{uuid:?}");
    }

    /// A thin image: the header, then `commands`, then zeros up to `size` bytes.
    fn image(cputype: u32, commands: &[Vec<u8>], size: usize) -> Vec<u8> {
        let mut out = Vec::new();
        let body: Vec<u8> = commands.concat();
        for field in [MH_MAGIC_64, cputype, 0, 6, commands.len() as u32, body.len() as u32, 0, 0] {
            out.extend_from_slice(&field.to_le_bytes());
        }
        out.extend_from_slice(&body);
        out.resize(size, 0);
        out
    }

    fn command(cmd: u32, fields: &[u32], tail: &[u8]) -> Vec<u8> {
        let mut out = vec![0; 8];
        for f in fields {
            out.extend_from_slice(&f.to_le_bytes());
        }
        out.extend_from_slice(tail);
        out.resize(out.len().next_multiple_of(8), 0);
        let size = out.len() as u32;
        out[..4].copy_from_slice(&cmd.to_le_bytes());
        out[4..8].copy_from_slice(&size.to_le_bytes());
        out
    }

    /// A __TEXT segment with one section whose bytes start at `offset`.
    fn segment(offset: u32) -> Vec<u8> {
        let mut fields = [0u8; 64];
        fields[..6].copy_from_slice(b"__TEXT");
        fields[56..60].copy_from_slice(&1u32.to_le_bytes());
        let mut section = [0u8; 80];
        section[..6].copy_from_slice(b"__text");
        section[48..52].copy_from_slice(&offset.to_le_bytes());
        let mut out = (LC_SEGMENT_64.to_le_bytes().iter().chain(&(72u32 + 80).to_le_bytes())).copied().collect::<Vec<u8>>();
        out.extend_from_slice(&fields);
        out.extend_from_slice(&section);
        out
    }

    fn dylib_id(name: &str) -> Vec<u8> {
        let mut tail = name.as_bytes().to_vec();
        tail.push(0);
        command(LC_ID_DYLIB, &[24, 2, 0x10000, 0x10000], &tail)
    }

    fn install_name(image: &[u8]) -> String {
        let id = find(image, &[LC_ID_DYLIB]).unwrap().unwrap();
        let name = &image[id.at + 24..id.at + id.size];
        String::from_utf8(name[..name.iter().position(|&b| b == 0).unwrap()].to_vec()).unwrap()
    }

    #[test]
    fn fat_header_lists_each_slice_at_16_kib_boundaries() {
        let x86 = image(CPU_TYPE_X86_64, &[], 100);
        let arm = image(CPU_TYPE_ARM64, &[], 20000);
        let fat = fat(&[&x86, &arm]).unwrap();
        let field = |i: usize| u32_be(&fat, 4 * i).unwrap();
        assert_eq!((field(0), field(1)), (0xcafebabe, 2));
        // cputype, cpusubtype, offset, size, align for each.
        assert_eq!([field(2), field(3), field(4), field(5), field(6)], [CPU_TYPE_X86_64, 0, 16384, 100, 14]);
        assert_eq!([field(7), field(8), field(9), field(10), field(11)], [CPU_TYPE_ARM64, 0, 32768, 20000, 14]);
        assert_eq!(&fat[16384..16484], &x86[..]);
        assert_eq!(&fat[32768..], &arm[..]);
        assert!(fat[16484..32768].iter().all(|&b| b == 0));
    }

    #[test]
    fn fat_refuses_two_slices_of_one_architecture_and_non_mach_o() {
        let arm = image(CPU_TYPE_ARM64, &[], 64);
        assert!(fat(&[&arm, &arm]).unwrap_err().to_string().contains("two slices"));
        assert!(fat(&[b"\x7fELF and so on, long enough for a header"]).is_err());
    }

    #[test]
    fn install_name_grows_into_the_padding_and_keeps_the_other_commands() {
        let uuid = command(0x1b, &[1, 2, 3, 4], &[]);
        let mut img = image(CPU_TYPE_ARM64, &[segment(1024), dylib_id("@rpath/ridefmu.dylib"), uuid.clone()], 2048);
        set_install_name(&mut img, "@rpath/QuarterCar1DOF.dylib").unwrap();
        assert_eq!(install_name(&img), "@rpath/QuarterCar1DOF.dylib");
        let list = commands(&img).unwrap();
        assert_eq!(list.len(), 3);
        assert_eq!(list[1].size, 56);
        assert_eq!(&img[list[2].at..list[2].at + list[2].size], &uuid[..]);
        // Shrinking again clears the bytes the longer name used.
        set_install_name(&mut img, "@rpath/A.dylib").unwrap();
        assert_eq!(install_name(&img), "@rpath/A.dylib");
        let end = HEADER_SIZE + u32_le(&img, 20).unwrap() as usize;
        assert!(img[end..1024].iter().all(|&b| b == 0));
        assert_eq!(&img[end - uuid.len()..end], &uuid[..]);
    }

    #[test]
    fn install_name_that_does_not_fit_before_the_first_section_is_refused() {
        let mut img = image(CPU_TYPE_ARM64, &[segment(256), dylib_id("@rpath/x.dylib")], 512);
        let before = img.clone();
        let long = format!("@rpath/{}.dylib", "M".repeat(100));
        assert!(set_install_name(&mut img, &long).unwrap_err().to_string().contains("no room"));
        assert_eq!(img, before);
    }

    fn payload(address: u64) -> Vec<u8> {
        let mut p = vec![0];
        put_uleb(&mut p, address);
        p
    }

    /// dyld's lookup: follow the first edge that prefixes the rest of the name, never back.
    fn lookup(trie: &[u8], name: &str) -> Option<Vec<u8>> {
        let (mut node, mut rest) = (0usize, name.as_bytes());
        loop {
            let mut at = node;
            let terminal = uleb(trie, &mut at).unwrap() as usize;
            if rest.is_empty() {
                return (terminal > 0).then(|| trie[at..at + terminal].to_vec());
            }
            at += terminal;
            let children = trie[at];
            at += 1;
            let mut next = None;
            for _ in 0..children {
                let end = trie[at..].iter().position(|&b| b == 0).unwrap();
                let label = &trie[at..at + end];
                at += end + 1;
                let child = uleb(trie, &mut at).unwrap() as usize;
                if next.is_none() && rest.starts_with(label) {
                    next = Some((child, label.len()));
                }
            }
            let (child, used) = next?;
            node = child;
            rest = &rest[used..];
        }
    }

    #[test]
    fn export_trie_round_trips_and_dyld_finds_names_that_prefix_each_other() {
        let names = ["_fmi2GetReal", "_fmi2GetRealStatus", "_fmi2GetRealOutputDerivatives", "_fmi2DoStep", "_a", "_fmi2"];
        // Addresses big enough for multi-byte ULEB128 edges and payloads.
        let symbols: Vec<(String, Vec<u8>)> =
            names.iter().enumerate().map(|(i, n)| (n.to_string(), payload(1000 + 40000 * i as u64))).collect();
        let trie = export_trie(&symbols);
        let mut expected = symbols.clone();
        expected.sort();
        assert_eq!(exports(&trie).unwrap(), expected);
        for (name, p) in &symbols {
            assert_eq!(lookup(&trie, name).as_ref(), Some(p), "{name}");
        }
        assert_eq!(lookup(&trie, "_fmi2Get"), None);
        assert_eq!(lookup(&trie, "_fmi2GetRealX"), None);
    }

    #[test]
    fn export_trie_with_many_nodes_lays_out_offsets_over_one_byte() {
        let symbols: Vec<(String, Vec<u8>)> = (0..300).map(|i| (format!("_s{i}_{}", i * 7919 % 1000), payload(i))).collect();
        let trie = export_trie(&symbols);
        assert!(trie.len() > 128);
        for (name, p) in &symbols {
            assert_eq!(lookup(&trie, name).as_ref(), Some(p), "{name}");
        }
    }

    #[test]
    fn malformed_export_tries_are_errors_not_panics() {
        assert!(exports(&[]).is_err());
        assert!(exports(&[0, 1, b'a', 0]).is_err());
        // Edges back to the root: cycles, one of them with an empty label.
        assert!(exports(&[0, 1, b'a', 0, 0]).is_err());
        assert!(exports(&[0, 1, 0, 0]).is_err());
    }

    #[test]
    fn keep_exports_rewrites_the_trie_in_place() {
        let symbols: Vec<(String, Vec<u8>)> = ["_fmi2DoStep", "_rust_eh_personality", "_fmi2GetReal", "__mh_dylib_header"]
            .iter()
            .map(|n| (n.to_string(), payload(0x4000)))
            .collect();
        let trie = export_trie(&symbols);
        let size = trie.len().next_multiple_of(8);
        let info = command(LC_DYLD_INFO_ONLY, &[0, 0, 0, 0, 0, 0, 0, 0, 512, size as u32], &[]);
        let mut img = image(CPU_TYPE_X86_64, &[info], 512 + size);
        img[512..512 + trie.len()].copy_from_slice(&trie);
        assert_eq!(keep_exports(&mut img, |n| n.starts_with("_fmi2")).unwrap(), 2);
        assert_eq!(exported_symbols(&img).unwrap(), ["_fmi2DoStep", "_fmi2GetReal"]);
    }

    /// An image signed like zig's linker does it: a SuperBlob with one SHA-256 code directory.
    fn signed(pages: usize) -> Vec<u8> {
        let code_limit = 4096 * pages - 100;
        let (cd_len, hash_offset) = (88 + 32 * pages, 88);
        let sig_size = 20 + cd_len;
        let sig = command(LC_CODE_SIGNATURE, &[code_limit as u32, sig_size as u32], &[]);
        let mut img = image(CPU_TYPE_ARM64, &[segment(1024), dylib_id("@rpath/ridefmu.dylib"), sig], code_limit + sig_size);
        let mut blob = Vec::new();
        for v in [CSMAGIC_EMBEDDED_SIGNATURE, sig_size as u32, 1, 0, 20] {
            blob.extend_from_slice(&v.to_be_bytes());
        }
        let mut cd = Vec::new();
        for v in [CSMAGIC_CODEDIRECTORY, cd_len as u32, 0x20400, 0x20002, hash_offset as u32, 0, 0, pages as u32, code_limit as u32] {
            cd.extend_from_slice(&v.to_be_bytes());
        }
        cd.extend_from_slice(&[32, CS_HASHTYPE_SHA256, 0, 12]);
        cd.resize(cd_len, 0);
        blob.extend_from_slice(&cd);
        img[code_limit..].copy_from_slice(&blob);
        update_code_signature(&mut img).unwrap();
        img
    }

    fn hashes_match(img: &[u8], pages: usize) -> bool {
        let code_limit = 4096 * pages - 100;
        let cd = code_limit + 20;
        (0..pages).all(|p| {
            let page = &img[4096 * p..code_limit.min(4096 * (p + 1))];
            img[cd + 88 + 32 * p..cd + 120 + 32 * p] == Sha256::digest(page)[..]
        })
    }

    #[test]
    fn code_signature_hashes_follow_the_edits() {
        let mut img = signed(3);
        assert!(hashes_match(&img, 3));
        set_install_name(&mut img, "@rpath/BicycleCar.dylib").unwrap();
        img[8000] ^= 1;
        assert!(!hashes_match(&img, 3));
        update_code_signature(&mut img).unwrap();
        assert!(hashes_match(&img, 3));
        assert_eq!(install_name(&img), "@rpath/BicycleCar.dylib");
    }

    #[test]
    fn unsigned_image_is_left_alone_and_a_foreign_hash_type_refused() {
        let mut plain = image(CPU_TYPE_X86_64, &[dylib_id("@rpath/x.dylib")], 256);
        let before = plain.clone();
        update_code_signature(&mut plain).unwrap();
        assert_eq!(plain, before);
        let mut img = signed(2);
        let cd = 4096 * 2 - 100 + 20;
        img[cd + 37] = 1; // SHA-1
        assert!(update_code_signature(&mut img).unwrap_err().to_string().contains("SHA-256"));
    }
}
