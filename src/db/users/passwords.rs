//! Passwords: argon2id hashes in PHC strings, made and checked in each hashing thread's kept
//! memory; the strength rule for a password a person chooses; generated passwords.

use argon2::password_hash::{self, Output, ParamsString, PasswordHash, SaltString};
use argon2::{Algorithm, Argon2, Params, Version};
use rand::Rng;
use rand::rngs::OsRng;

use crate::error::{Error, Result};

thread_local! {
    /// argon2's working memory (19 MiB at the default cost), kept by each thread that hashes
    /// and reused. Allocated and freed for every hash, glibc's allocator kept most of each:
    /// ten logins in a row took a server to 200 MB, where with the memory kept it stays at
    /// one block per hashing thread (`web::hashing` runs them on a few threads).
    static BLOCKS: std::cell::RefCell<Vec<argon2::Block>> =
        const { std::cell::RefCell::new(Vec::new()) };
}

/// Runs argon2 (`hasher`) on `password` and `salt` into `out`, in this thread's kept memory.
fn argon2_into(
    hasher: &Argon2<'_>,
    password: &[u8],
    salt: &[u8],
    out: &mut [u8],
    params: &Params,
) -> argon2::Result<()> {
    BLOCKS.with_borrow_mut(|blocks| {
        let needed = params.block_count();
        if blocks.len() < needed {
            blocks.resize(needed, argon2::Block::new());
        }
        hasher.hash_password_into_with_memory(password, salt, out, &mut blocks[..needed])
    })
}

/// Hashes a password with argon2id and a fresh random salt (PHC string format). Slow on
/// purpose (tens of milliseconds): call it off the async worker threads.
pub fn hash_password(password: &str) -> Result<String> {
    let failed =
        |e: &dyn std::fmt::Display| Error::Invalid(format!("cannot hash the password: {e}"));
    let salt = SaltString::generate(&mut OsRng);
    let params = Params::default();
    let hasher = Argon2::default();
    let mut salt_bytes = [0u8; 64];
    let salt_bytes = salt.decode_b64(&mut salt_bytes).map_err(|e| failed(&e))?;
    let hash = Output::init_with(Params::DEFAULT_OUTPUT_LEN, |out| {
        argon2_into(&hasher, password.as_bytes(), salt_bytes, out, &params)
            .map_err(password_hash::Error::from)
    })
    .map_err(|e| failed(&e))?;
    let phc = PasswordHash {
        algorithm: Algorithm::Argon2id.ident(),
        version: Some(Version::V0x13.into()),
        params: ParamsString::try_from(&params).map_err(|e| failed(&e))?,
        salt: Some(salt.as_salt()),
        hash: Some(hash),
    };
    Ok(phc.to_string())
}

/// Whether `password` matches a hash made by [`hash_password`] (or any argon2 PHC string).
/// As slow as hashing; the comparison takes the same time wherever the hashes differ.
pub fn verify_password(hash: &str, password: &str) -> bool {
    let check = || -> Option<bool> {
        let parsed = PasswordHash::new(hash).ok()?;
        let expected = parsed.hash?;
        let algorithm = Algorithm::try_from(parsed.algorithm).ok()?;
        let version = parsed
            .version
            .map_or(Some(Version::default()), |v| Version::try_from(v).ok())?;
        let params = Params::try_from(&parsed).ok()?;
        let hasher = Argon2::new(algorithm, version, params.clone());
        let mut salt = [0u8; 64];
        let salt = parsed.salt?.decode_b64(&mut salt).ok()?;
        let computed = Output::init_with(expected.len(), |out| {
            argon2_into(&hasher, password.as_bytes(), salt, out, &params)
                .map_err(password_hash::Error::from)
        })
        .ok()?;
        // `Output`'s equality is constant-time.
        Some(computed == expected)
    };
    check().unwrap_or(false)
}

/// The fewest characters a password has.
pub const SHORTEST_PASSWORD: usize = 10;

/// Checks a password chosen by a person: at least [`SHORTEST_PASSWORD`] characters.
pub fn check_password_strength(password: &str) -> Result<()> {
    if password.chars().count() < SHORTEST_PASSWORD {
        return Err(Error::Invalid(format!(
            "a password has at least {SHORTEST_PASSWORD} characters"
        )));
    }
    Ok(())
}

/// A random password of 20 letters and digits (about 115 bits), without look-alikes such as
/// `l`, `1`, `O` and `0`, so that it can be read out and typed on a phone.
pub fn generate_password() -> String {
    const ALPHABET: &[u8] = b"abcdefghijkmnpqrstuvwxyzABCDEFGHJKLMNPQRSTUVWXYZ23456789";
    let mut rng = OsRng;
    (0..20)
        .map(|_| char::from(ALPHABET[rng.gen_range(0..ALPHABET.len())]))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_hashed_password_verifies_and_a_different_one_does_not() {
        let hash = hash_password("correct horse battery").expect("hash");
        assert!(hash.starts_with("$argon2id$"), "{hash}");
        assert!(verify_password(&hash, "correct horse battery"));
        assert!(!verify_password(&hash, "correct horse battery "));
        assert!(!verify_password("not a hash", "correct horse battery"));
    }

    #[test]
    fn hashes_stored_before_the_kept_memory_verify_and_ours_read_as_the_crates() {
        use argon2::password_hash::{PasswordHasher, PasswordVerifier};
        let salt = SaltString::generate(&mut OsRng);
        let theirs = Argon2::default()
            .hash_password(b"correct horse battery", &salt)
            .expect("hash")
            .to_string();
        assert!(verify_password(&theirs, "correct horse battery"));
        assert!(!verify_password(&theirs, "correct horse batter"));
        let ours = hash_password("correct horse battery").expect("hash");
        let parsed = PasswordHash::new(&ours).expect("PHC");
        assert!(
            Argon2::default()
                .verify_password(b"correct horse battery", &parsed)
                .is_ok()
        );
    }

    #[test]
    fn generated_passwords_are_long_differ_and_pass_the_strength_check() {
        let (a, b) = (generate_password(), generate_password());
        assert_ne!(a, b);
        assert_eq!(a.chars().count(), 20);
        assert!(check_password_strength(&a).is_ok());
        assert!(check_password_strength("short").is_err());
    }
}
